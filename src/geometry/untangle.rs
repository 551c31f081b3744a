//! Frame repair (beyond the paper): the hairline crossings between neighbouring fronts of one
//! frame put back, as geometry on rings whose fixed vertices are marked.

use super::polygon::{
    crossing_pairs_within, nearest_on_segment, rounding_tolerance, segments_cross, EdgeRef,
};
use super::{Point, Ring};

/// How far, in spacings, a vertex of an in-between frame may lie from a neighbouring front's
/// edge for [`untangle`] to put it back on that edge (or its corner).
pub(crate) const UNTANGLE_REACH: f64 = 0.5;

/// How many passes [`untangle`] makes over a frame before it gives up.
const UNTANGLE_PASSES: usize = 8;

/// Removes the hairline crossings between neighbouring fronts from the rings of one frame
/// (beyond the paper).
///
/// Where a part is cut apart, or two pieces of the core nearly touch, the fronts on the two
/// sides slide along one line, each with its own vertices. Their chords cut the line's bends
/// from either side and cross by a fraction of the spacing, though each side keeps to its own
/// piece. For each crossing pair of edges, the moving vertex nearest the other edge, if it is
/// at most `reach` from that edge, is put on it; where it sits in the corner the edge makes
/// with the next, it goes to that corner instead, which can be farther than `reach`. Vertices
/// marked `fixed` (those that never move) are left alone. Every vertex bunched
/// with the moved one moves with it, so no edge of the old position is left. The result is
/// checked again, at most eight times.
pub(crate) fn untangle(rings: &mut [Ring], fixed: &[Vec<bool>], reach: f64) {
    let tol = rounding_tolerance(rings.iter().flatten());
    for pass in 0..UNTANGLE_PASSES {
        // The first pass sees the rings `tol` was measured on; moves can change their span.
        let pass_tol = if pass == 0 {
            tol
        } else {
            rounding_tolerance(rings.iter().flatten())
        };
        let pairs = crossing_pairs_within(rings, pass_tol, usize::MAX);
        if pairs.is_empty() {
            return;
        }
        let mut moved = false;
        for (a, b) in pairs {
            let seg = |e: EdgeRef, rings: &[Ring]| (rings[e.ring][e.from], rings[e.ring][e.to]);
            let ((p1, p2), (q1, q2)) = (seg(a, rings), seg(b, rings));
            if !segments_cross(p1, p2, q1, q2) {
                continue; // an earlier move in this pass undid it
            }
            // (distance, ring and vertex to move, the edge it goes onto, where on it)
            let mut best: Option<(f64, usize, usize, EdgeRef, Point)> = None;
            for (e, other) in [(a, b), (b, a)] {
                let (s1, s2) = seg(other, rings);
                for v in [e.from, e.to] {
                    if fixed[e.ring][v] {
                        continue;
                    }
                    let p = rings[e.ring][v];
                    let on = nearest_on_segment(p, s1, s2);
                    let d = p.distance(on);
                    if d <= reach && best.is_none_or(|(bd, ..)| d < bd) {
                        best = Some((d, e.ring, v, other, on));
                    }
                }
            }
            let Some((_, r, v, other, on)) = best else {
                continue;
            };
            let bunch = bunch(&rings[r], v, tol);
            if bunch.iter().any(|&i| fixed[r][i]) {
                continue;
            }
            // The bunch's neighbours along its ring, and the edges either side of `other`.
            let n = rings[r].len();
            let (before, after) = (
                rings[r][(bunch[0] + n - 1) % n],
                rings[r][(bunch[bunch.len() - 1] + 1) % n],
            );
            let ring = &rings[other.ring];
            let m = ring.len();
            let (s0, s1, s2, s3) = (
                ring[(other.from + m - 1) % m],
                ring[other.from],
                ring[other.to],
                ring[(other.to + 1) % m],
            );
            let crosses = |x: Point, c1: Point, c2: Point| {
                segments_cross(before, x, c1, c2) || segments_cross(x, after, c1, c2)
            };
            let to = if crosses(on, s0, s1) {
                s1
            } else if crosses(on, s2, s3) {
                s2
            } else {
                on
            };
            for i in bunch {
                rings[r][i] = to;
            }
            moved = true;
        }
        if !moved {
            return;
        }
    }
}

/// Vertex `v` of `ring` with the vertices on either side of it that sit at its position
/// (within `tol`), in ring order.
fn bunch(ring: &Ring, v: usize, tol: f64) -> Vec<usize> {
    let n = ring.len();
    let at = ring[v];
    let mut back = 0;
    while back + 1 < n && ring[(v + n - back - 1) % n].distance(at) <= tol {
        back += 1;
    }
    let mut ahead = 0;
    while back + ahead + 1 < n && ring[(v + ahead + 1) % n].distance(at) <= tol {
        ahead += 1;
    }
    (0..=back + ahead).map(|k| (v + n - back + k) % n).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::polygon::crossings;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    /// A fixed square, and a neighbour on its right whose vertex 3 pokes 0.2 into it (with a
    /// second vertex bunched on it), as fronts on the two sides of a cut do.
    fn poking(moving: bool) -> (Vec<Ring>, Vec<Vec<bool>>) {
        let square = vec![p(0.0, 0.0), p(10.0, 0.0), p(10.0, 10.0), p(0.0, 10.0)];
        let next = vec![
            p(20.0, 0.0),
            p(20.0, 10.0),
            p(12.0, 10.0),
            p(9.8, 5.0),
            p(9.8, 5.0),
            p(12.0, 0.0),
        ];
        let mut next_fixed = vec![true; next.len()];
        if moving {
            for index in [3, 4] {
                next_fixed[index] = false;
            }
        }
        let tracks = vec![vec![true; square.len()], next_fixed];
        (vec![square, next], tracks)
    }

    #[test]
    fn a_hairline_crossing_is_put_back_on_the_neighbours_edge() {
        let (mut rings, tracks) = poking(true);
        assert_eq!(crossings(&rings), 2);
        let square = rings[0].clone();
        untangle(&mut rings, &tracks, 0.5);
        assert_eq!(crossings(&rings), 0);
        assert_eq!(rings[0], square, "the fixed ring stays");
        assert_eq!(rings[1][3], p(10.0, 5.0));
        assert_eq!(
            rings[1][4],
            p(10.0, 5.0),
            "the bunched vertex moves with it"
        );
    }

    #[test]
    fn deep_crossings_and_fixed_vertices_are_left_alone() {
        let (mut rings, tracks) = poking(true);
        let before = rings.clone();
        untangle(&mut rings, &tracks, 0.1);
        assert_eq!(rings, before, "0.2 deep is beyond a reach of 0.1");
        let (mut rings, tracks) = poking(false);
        untangle(&mut rings, &tracks, 0.5);
        assert_eq!(rings, before, "no vertex of either ring moves");
    }
}
