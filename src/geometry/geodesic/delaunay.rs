//! Lawson's edge flips of a triangulation towards the constrained Delaunay one.

use super::*;

/// Whether `d` lies strictly inside the circumcircle of the counter-clockwise triangle (a, b, c).
fn in_circle(a: Point, b: Point, c: Point, d: Point) -> bool {
    let (ax, ay) = (a.x - d.x, a.y - d.y);
    let (bx, by) = (b.x - d.x, b.y - d.y);
    let (cx, cy) = (c.x - d.x, c.y - d.y);
    let det = (ax * ax + ay * ay) * (bx * cy - cx * by) - (bx * bx + by * by) * (ax * cy - cx * ay)
        + (cx * cx + cy * cy) * (ax * by - bx * ay);
    let scale = (ax * ax + ay * ay)
        .max(bx * bx + by * by)
        .max(cx * cx + cy * cy);
    det > 1e-9 * scale * scale
}

/// Lawson's edge flips towards the constrained Delaunay triangulation: earcut's fans of thin
/// triangles make distances along edges zigzag; Delaunay triangles keep them within a few per
/// cent of the geodesic. Boundary edges are never flipped.
pub(super) fn delaunay_flips(pts: &[Point], tris: &mut [[usize; 3]], nbr: &mut [[usize; 3]]) {
    let mut stack: Vec<(usize, usize)> = (0..tris.len())
        .flat_map(|t| (0..3).map(move |e| (t, e)))
        .collect();
    let mut budget = 20 * tris.len() + 100;
    while let Some((t, e)) = stack.pop() {
        let u = nbr[t][e];
        if u == NONE || budget == 0 {
            continue;
        }
        let [p, q, r] = [tris[t][e], tris[t][(e + 1) % 3], tris[t][(e + 2) % 3]];
        let Some(f) = (0..3).find(|&f| tris[u][f] == q && tris[u][(f + 1) % 3] == p) else {
            continue;
        };
        let s = tris[u][(f + 2) % 3];
        if !in_circle(pts[p], pts[q], pts[r], pts[s]) {
            continue;
        }
        // Only a convex quad can be flipped: p and q on opposite sides of r–s.
        let (cp, cq) = (cross(pts[r], pts[s], pts[p]), cross(pts[r], pts[s], pts[q]));
        if !(cp < 0.0 && cq > 0.0 || cp > 0.0 && cq < 0.0) {
            continue;
        }
        budget -= 1;
        let (a, b) = (nbr[t][(e + 1) % 3], nbr[t][(e + 2) % 3]); // across q–r, r–p
        let (c, d) = (nbr[u][(f + 1) % 3], nbr[u][(f + 2) % 3]); // across p–s, s–q
        tris[t] = [p, s, r];
        nbr[t] = [c, u, b];
        tris[u] = [s, q, r];
        nbr[u] = [d, a, t];
        for (x, old, new) in [(a, t, u), (c, u, t)] {
            if x != NONE {
                for slot in nbr[x].iter_mut().filter(|s| **s == old) {
                    *slot = new;
                }
            }
        }
        stack.extend([(t, 0), (t, 2), (u, 0), (u, 1)]);
    }
}

#[cfg(test)]
mod delaunay_tests {
    use super::*;

    #[test]
    fn flips_keep_the_area_and_straighten_distances() {
        // A long resampled rectangle: earcut cuts it into slivers, Delaunay into fair triangles.
        let ring = super::tests::unit_rectangle(100, 20);
        let t = Triangulation::new(&ring).unwrap();
        let area: f64 = t
            .tris
            .iter()
            .map(|x| 0.5 * cross(ring[x[0]], ring[x[1]], ring[x[2]]))
            .sum();
        assert!((area - 2000.0).abs() < 1e-6);
        assert!(t
            .tris
            .iter()
            .all(|x| cross(ring[x[0]], ring[x[1]], ring[x[2]]) > 0.0));
        // From (30, 0) across to (70, 20): the segment is √2000 ≈ 44.7 long.
        let d = t.distances(30)[100 + 20 + 30];
        assert!(d < 1.08 * 2000f64.sqrt(), "{d}");
    }
}
