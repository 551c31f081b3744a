//! Vertex paths (paper step 5): where each moving vertex travels, and when.
//!
//! Every moving vertex of a part gets a [`VertexPath`]: a polyline from its position on C_out
//! (u = 0) to its end on C_in (u = 1), with a timing that says how far along the polyline it is
//! at each u. u is the part's own progress of absorption: an absorbed part runs u = t, a grown
//! part u = 1 − t (growing is absorbing played backwards).

pub(crate) mod auto;
pub(crate) mod depth;
pub(crate) mod island;
pub(crate) mod midpoint;
pub(crate) mod perimeter;
pub(crate) mod projection;

use crate::chains::PartKind;
use crate::geometry::polygon::segment_gap;
use crate::geometry::resample::{cumulative_lengths, point_at};
use crate::geometry::Point;

pub(crate) use auto::build;
pub use auto::Choice;
#[cfg(test)]
pub(crate) use midpoint::midpoint;
#[cfg(test)]
pub(crate) use perimeter::perimeter;
pub(crate) use projection::projection;

/// The paper's three ways to give vertices paths, and the automatic choice between them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Method {
    /// Along the part's perimeter (best for curled and spiral parts).
    Perimeter,
    /// Through the midpoints of vertex pairs of equal level (the part's spine).
    Midpoint,
    /// By orthogonal projection onto the base line (best for convex parts).
    Projection,
    /// As the level sets of depth inside the part: the front at every instant is the set of
    /// points equally far (inside the part) from the core.
    Depth,
    /// Per part, the method that scores best on the quality measures.
    #[default]
    Auto,
}

impl std::str::FromStr for Method {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "perimeter" => Ok(Method::Perimeter),
            "midpoint" => Ok(Method::Midpoint),
            "projection" => Ok(Method::Projection),
            "depth" => Ok(Method::Depth),
            "auto" => Ok(Method::Auto),
            _ => Err(format!(
                "unknown method '{s}' (perimeter, midpoint, projection, depth, auto)"
            )),
        }
    }
}

/// The concrete rule a part's paths were built with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Used {
    /// Perimeter growing with this path shape (never `Auto`).
    Perimeter(PathShape),
    /// Midpoint growing.
    Midpoint,
    /// Projection growing in this variant.
    Projection(projection::Variant),
    /// Depth growing, each vertex timed by what is left of its path.
    Depth,
    /// Depth growing, each vertex timed by the depth of the points it passes.
    DepthByLevel,
}

impl std::fmt::Display for Used {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Used::Perimeter(PathShape::Boundary) => write!(f, "perimeter (along the boundary)"),
            Used::Perimeter(_) => write!(f, "perimeter (taut)"),
            Used::Midpoint => write!(f, "midpoint"),
            Used::Depth => write!(f, "depth"),
            Used::DepthByLevel => write!(f, "depth (timed by the depth it passes)"),
            Used::Projection(projection::Variant::Direct) => write!(f, "projection (direct)"),
            Used::Projection(projection::Variant::ThroughBase) => {
                write!(f, "projection (through the base line)")
            }
        }
    }
}

/// How Perimeter paths run between a vertex's start and its end.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum PathShape {
    /// Along the part's boundary, through the intersection vertex, as in the paper.
    Boundary,
    /// The boundary path pulled taut inside the part (the shortest path between the same
    /// two points): no sliding along a wide base, so the core is not bitten.
    Taut,
    /// Per part, whichever of the two scores better on the quality measures.
    #[default]
    Auto,
}

/// The path of one moving vertex.
#[derive(Clone, Debug)]
pub(crate) struct VertexPath {
    points: Vec<Point>,
    cum: Vec<f64>,
    /// Knots (u, arc length along the path), u increasing from 0 to 1; linear in between.
    timing: Vec<(f64, f64)>,
}

impl VertexPath {
    /// A path through `points` with the given timing knots (u, fraction of the length).
    pub(crate) fn new(points: Vec<Point>, knots: &[(f64, f64)]) -> VertexPath {
        let cum = cumulative_lengths(&points);
        let len = cum[cum.len() - 1];
        let timing = knots
            .iter()
            .map(|&(u, f)| (u.clamp(0.0, 1.0), f.clamp(0.0, 1.0) * len))
            .collect();
        VertexPath {
            points,
            cum,
            timing,
        }
    }

    #[cfg(test)]
    /// The polyline, start first.
    pub(crate) fn points(&self) -> &[Point] {
        &self.points
    }

    /// Where the vertex is at progress `u` in [0, 1].
    pub(crate) fn at(&self, u: f64) -> Point {
        let s = interpolate(&self.timing, u);
        point_at(&self.points, &self.cum, s)
    }
}

fn interpolate(knots: &[(f64, f64)], u: f64) -> f64 {
    // The first knot strictly after u; ties resolve to the furthest knot at u.
    match knots.partition_point(|&(k, _)| k <= u) {
        i if i == knots.len() => knots.last().map_or(0.0, |k| k.1),
        0 => knots[0].1,
        i => {
            let (u0, s0) = knots[i - 1];
            let (u1, s1) = knots[i];
            s0 + (s1 - s0) * (u - u0) / (u1 - u0)
        }
    }
}

/// How the moving vertices of a part travel.
#[derive(Clone, Debug)]
pub(crate) enum Motion {
    /// A polyline and a timing per vertex.
    Each(Vec<VertexPath>),
    /// Along the part's own ring behind one front (Perimeter paths along the boundary): the
    /// paths are stretches of one ring, so they are stored once and evaluated all together.
    Front(std::sync::Arc<perimeter::Front>),
}

/// The moving vertices of one part, in ring order from v_I0 to v_I1 (both excluded).
#[derive(Clone, Debug)]
pub(crate) struct PartPaths {
    /// Absorbed or grown.
    pub kind: PartKind,
    /// v_I0, fixed.
    pub v0: Point,
    /// v_I1, fixed.
    pub v1: Point,
    /// Where the moving vertices travel.
    pub motion: Motion,
    /// The rule the paths were built with.
    pub used: Used,
    /// Moving vertices on the v_I0 side (the first `k0` of `paths`).
    pub k0: usize,
    /// The part's triangulation, to bend fronts inside it.
    pub inside: Option<std::sync::Arc<crate::geometry::geodesic::Triangulation>>,
}

impl PartPaths {
    /// The number of moving vertices.
    pub(crate) fn moving(&self) -> usize {
        match &self.motion {
            Motion::Each(paths) => paths.len(),
            Motion::Front(front) => front.moving(),
        }
    }

    #[cfg(test)]
    /// The path of each moving vertex, where they are stored one by one.
    pub(crate) fn vertex_paths(&self) -> Option<&[VertexPath]> {
        match &self.motion {
            Motion::Each(paths) => Some(paths),
            Motion::Front(_) => None,
        }
    }

    /// Where the vertices still under way on each side wait bunched at their side's front, and
    /// the straight line between the two fronts would leave the part (round a curl, or across
    /// the core), the bunched vertices are spread along the shortest path between the fronts
    /// inside the part instead.
    fn bend_front(&self, out: &mut [Point]) {
        let Some(tri) = &self.inside else { return };
        let n = out.len();
        let (i0, i1) = (self.k0, self.k0 + 1);
        if i1 >= n || out[i0] == out[i1] {
            return;
        }
        let scale = self.v0.distance(self.v1).max(out[i0].distance(out[i1]));
        let same = |p: Point, q: Point| p.distance(q) <= 1e-9 * scale;
        let (f0, f1) = (out[i0], out[i1]);
        let mut a = i0;
        while a > 1 && same(out[a - 1], f0) {
            a -= 1;
        }
        let mut b = i1;
        while b + 2 < n && same(out[b + 1], f1) {
            b += 1;
        }
        if b - a < 2 {
            return;
        }
        let Some(path) = tri.shortest_path_between(f0, f1) else {
            return;
        };
        if path.len() <= 2 {
            return;
        }
        let cum = crate::geometry::resample::cumulative_lengths(&path);
        let len = cum[cum.len() - 1];
        for (j, p) in out[a + 1..b].iter_mut().enumerate() {
            *p = point_at(&path, &cum, len * (j + 1) as f64 / (b - a) as f64);
        }
        out[a] = f0;
        out[b] = f1;
    }

    /// The part's stretch of the morphing ring at time `t`, from v_I0 to v_I1 inclusive.
    ///
    /// A front that folds over itself across a few vertices (where paths of the two sides meet,
    /// or round a tight curl) is cut at its crossing, so the stretch stays simple; the loops cut
    /// span at most a third of the stretch.
    pub(crate) fn section_at(&self, t: f64) -> Vec<Point> {
        let u = match self.kind {
            PartKind::Absorbed => t,
            PartKind::Grown => 1.0 - t,
        };
        let mut out = self.positions_at(u);
        // The end frames are exact by construction; only in-betweens are mended.
        if u > 0.0 && u < 1.0 {
            self.bend_front(&mut out);
            let span = (out.len() / 3).max(3);
            // A lobe the outline hangs on a point it passes twice is no loop to cut: its
            // edges already meet there at the start (worked out where a loop is found).
            let start = std::cell::OnceCell::new();
            let touched = |i: usize, j: usize| {
                let start = start.get_or_init(|| self.positions_at(0.0));
                let (a, b) = (start[i], start[i + 1]);
                let (c, d) = (start[j], start[j + 1]);
                segment_gap(a, b, c, d) <= 1e-9 * a.distance(b).max(c.distance(d))
            };
            crate::geometry::polygon::cut_loops(&mut out, span, touched);
        }
        out
    }

    /// v_I0, the moving vertices at progress `u` (0 on C_out, 1 on C_in), and v_I1, unmended.
    fn positions_at(&self, u: f64) -> Vec<Point> {
        let mut out = Vec::with_capacity(self.moving() + 2);
        out.push(self.v0);
        match &self.motion {
            Motion::Each(paths) => out.extend(paths.iter().map(|p| p.at(u))),
            Motion::Front(front) => front.positions_at(u, &mut out),
        }
        out.push(self.v1);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn timing_holds_then_moves_then_holds() {
        let p = VertexPath::new(
            vec![Point::new(0.0, 0.0), Point::new(10.0, 0.0)],
            &[(0.0, 0.0), (0.5, 0.0), (0.75, 1.0), (1.0, 1.0)],
        );
        assert_eq!(p.at(0.25), Point::new(0.0, 0.0));
        assert_eq!(p.at(0.625), Point::new(5.0, 0.0));
        assert_eq!(p.at(0.9), Point::new(10.0, 0.0));
        assert_eq!(p.at(1.0), Point::new(10.0, 0.0));
    }
}
