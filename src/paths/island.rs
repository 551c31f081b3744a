//! Islands: outlines that grow from, or shrink to, a point inside them.
//!
//! An island of B (a component that does not touch the core), or a hole of B inside A, appears
//! from a point; an island of A, or a hole of A that B fills, disappears into one. The point is
//! the centre of the largest inscribed circle of the island's triangles (a cheap pole of
//! inaccessibility); every vertex travels the shortest path inside the island from it, and at
//! presence s the vertex is s·L_max along its path (or at its end): a front that spreads from
//! the point at constant speed, clipped by the outline.

use super::VertexPath;
use crate::geometry::geodesic::Triangulation;
use crate::geometry::polygon::incircle;
use crate::geometry::{Point, Ring};

/// The paths of one island.
#[derive(Clone, Debug)]
pub(crate) struct IslandPaths {
    /// The point it grows from or shrinks to.
    #[cfg_attr(not(test), allow(dead_code))]
    pub pole: Point,
    /// One path per vertex, from the pole to the vertex.
    pub paths: Vec<VertexPath>,
    /// Whole at t = 0 (and a point at t = 1), or the other way round.
    pub present_at_start: bool,
}

impl IslandPaths {
    /// Builds the paths of a (resampled) island outline.
    pub(crate) fn new(ring: &Ring, present_at_start: bool) -> IslandPaths {
        let tri = Triangulation::new(ring);
        let pole = tri
            .as_ref()
            .and_then(|t| far_from_slits(t, ring).or_else(|| t.pole()))
            .unwrap_or_else(|| centroid(ring));
        // Paths to each vertex by its own triangles (the two passes along a slit are reached
        // from their own sides), all from one shortest-path tree.
        let mut tree = tri
            .as_ref()
            .and_then(|t| Some(t.shortest_paths_from(pole, t.locate(pole)?)));
        let walks: Vec<Vec<Point>> = ring
            .iter()
            .enumerate()
            .map(|(i, &v)| {
                tree.as_mut()
                    .and_then(|paths| paths[i].take())
                    .filter(|w| w.len() >= 2)
                    .unwrap_or_else(|| vec![pole, v])
            })
            .collect();
        let lens: Vec<f64> = walks
            .iter()
            .map(|w| crate::geometry::polygon::chain_length(w))
            .collect();
        let lmax = lens.iter().copied().fold(0.0f64, f64::max).max(1e-300);
        let paths = walks
            .into_iter()
            .zip(&lens)
            .map(|(w, &l)| VertexPath::new(w, &[(0.0, 0.0), (l / lmax, 1.0), (1.0, 1.0)]))
            .collect();
        IslandPaths {
            pole,
            paths,
            present_at_start,
        }
    }

    /// The outline at morph time `t`.
    pub(crate) fn ring_at(&self, t: f64) -> Ring {
        let s = if self.present_at_start { 1.0 - t } else { t };
        self.paths.iter().map(|p| p.at(s)).collect()
    }
}

/// For an island whose holes are joined to its outline by slits (its ring passes the slits'
/// ends twice): the point inside it farthest from the slits, along it. Shrinking to a point
/// elsewhere, the front would spread along the band both ways round a hole and the ring,
/// whose order is fixed, would jump across the hole between the two branches; shrinking to
/// this point, the two branches meet at the slit, where the ring itself turns from the outline
/// to the hole. `None` for an island without slits.
fn far_from_slits(tri: &Triangulation, ring: &Ring) -> Option<Point> {
    let slits: Vec<usize> = passed_twice(ring).into_iter().collect();
    if slits.is_empty() {
        return None;
    }
    let d = tri.distances_from(&slits);
    let far = (0..ring.len())
        .filter(|&i| d[i].is_finite())
        .max_by(|&a, &b| d[a].total_cmp(&d[b]))?;
    // The incentre of the roundest triangle at that vertex: inside the island, near it.
    tri.triangles_at(far)
        .map(incircle)
        .max_by(|x, y| x.0.total_cmp(&y.0))
        .map(|(_, c)| c)
}

/// The vertices of a ring at a point the ring passes more than once (the ends of slits).
fn passed_twice(ring: &Ring) -> std::collections::BTreeSet<usize> {
    let mut seen: rustc_hash::FxHashMap<_, Vec<usize>> = rustc_hash::FxHashMap::default();
    for (i, p) in ring.iter().enumerate() {
        seen.entry(crate::geometry::point_key(*p))
            .or_default()
            .push(i);
    }
    seen.into_values()
        .filter(|v| v.len() > 1)
        .flatten()
        .collect()
}

fn centroid(ring: &Ring) -> Point {
    let n = ring.len().max(1) as f64;
    let (x, y) = ring.iter().fold((0.0, 0.0), |(x, y), p| (x + p.x, y + p.y));
    Point::new(x / n, y / n)
}

impl Triangulation {
    /// The incentre of the triangle with the largest inscribed circle.
    pub(crate) fn pole(&self) -> Option<Point> {
        self.triangles()
            .map(incircle)
            .max_by(|x, y| x.0.total_cmp(&y.0))
            .map(|(_, c)| c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_square_island_grows_from_its_centre() {
        let ring: Ring = [(0.0, 0.0), (2.0, 0.0), (4.0, 0.0), (4.0, 4.0), (0.0, 4.0)]
            .iter()
            .map(|&(x, y)| Point::new(x, y))
            .collect();
        let island = IslandPaths::new(&ring, false);
        // The pole lies well inside.
        assert!(
            island.pole.x > 0.5
                && island.pole.x < 3.5
                && island.pole.y > 0.5
                && island.pole.y < 3.5
        );
        assert!(island.ring_at(0.0).iter().all(|p| *p == island.pole));
        assert_eq!(island.ring_at(1.0), ring);
        let half = island.ring_at(0.5);
        assert!(half
            .iter()
            .all(|p| p.x >= -1e-9 && p.x <= 4.0 + 1e-9 && p.y >= -1e-9 && p.y <= 4.0 + 1e-9));
    }
}
