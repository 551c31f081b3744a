//! Geometry helpers: flattening, resampling, polygon measures, triangulated shortest paths
//! and frame repair.
//!
//! Everything here works on plain polylines of [`kurbo::Point`]. A *ring* is a closed polyline
//! whose last point is *not* a repeat of the first; a *chain* is an open polyline whose two end
//! points are both kept.

pub(crate) mod boolean;
pub(crate) mod centre;
pub(crate) mod flatten;
pub(crate) mod geodesic;
pub(crate) mod grid;
pub(crate) mod polygon;
pub(crate) mod resample;
pub(crate) mod similarity;
pub(crate) mod untangle;

pub use boolean::{boolean, boolean_area};
pub use kurbo::Point;
pub use polygon::{crossing_depth, crossing_pairs, region_area, signed_area, EdgeRef};
pub use resample::resample_chain_to;
pub use similarity::Similarity;

/// A point as the bits of its coordinates, for hashing: the same point of two rings that an
/// overlay computed once is the same key (+0.0 and −0.0 too).
pub(crate) fn point_key(p: Point) -> (u64, u64) {
    ((p.x + 0.0).to_bits(), (p.y + 0.0).to_bits())
}

/// A closed polyline; the closing edge from the last point to the first is implied.
pub type Ring = Vec<Point>;

/// A region: a list of shapes, each an outer ring followed by its holes (i_overlay's layout).
pub type Region = Vec<Vec<Ring>>;

/// Rings with vertices in one-to-one correspondence, every vertex the share `s` of the way
/// from its place in `a` to its place in `b`: what a player draws between two keyframes.
pub(crate) fn lerp_rings(a: &[Ring], b: &[Ring], s: f64) -> Vec<Ring> {
    a.iter()
        .zip(b)
        .map(|(ra, rb)| ra.iter().zip(rb).map(|(&p, &q)| p.lerp(q, s)).collect())
        .collect()
}

/// An axis-aligned rectangle as a region (handy for tests and examples).
pub fn rectangle(x0: f64, y0: f64, x1: f64, y1: f64) -> Region {
    vec![vec![vec![
        Point::new(x0, y0),
        Point::new(x1, y0),
        Point::new(x1, y1),
        Point::new(x0, y1),
    ]]]
}

/// `r` moved by `d`.
pub(crate) fn translated(r: &Region, d: kurbo::Vec2) -> Region {
    r.iter()
        .map(|s| {
            s.iter()
                .map(|ring| ring.iter().map(|&p| p + d).collect())
                .collect()
        })
        .collect()
}

/// Converts a point into the array form that i_overlay takes.
pub(crate) fn to_xy(p: Point) -> [f64; 2] {
    [p.x, p.y]
}

/// Converts i_overlay's array form into a point.
pub(crate) fn from_xy(p: [f64; 2]) -> Point {
    Point::new(p[0], p[1])
}

/// Converts a region into i_overlay's nested arrays.
pub(crate) fn region_to_xy(region: &Region) -> Vec<Vec<Vec<[f64; 2]>>> {
    region
        .iter()
        .map(|shape| {
            shape
                .iter()
                .map(|r| r.iter().copied().map(to_xy).collect())
                .collect()
        })
        .collect()
}

/// Converts i_overlay's nested arrays into a region.
pub(crate) fn region_from_xy(shapes: Vec<Vec<Vec<[f64; 2]>>>) -> Region {
    shapes
        .into_iter()
        .map(|shape| {
            shape
                .into_iter()
                .map(|r| r.into_iter().map(from_xy).collect())
                .collect()
        })
        .collect()
}
