//! Polygon measures: area, length, bounding box and self-intersection.

use super::{Point, Region, Ring};
use kurbo::{Rect, Vec2};

/// Twice the signed area of the triangle (a, b, c): positive when c lies left of a→b in a y-up frame.
pub fn cross(a: Point, b: Point, c: Point) -> f64 {
    (b - a).cross(c - a)
}

/// Signed area of a ring by the shoelace formula (positive for counter-clockwise in a y-up frame,
/// which is clockwise on screen).
pub fn signed_area(ring: &[Point]) -> f64 {
    let n = ring.len();
    if n < 3 {
        return 0.0;
    }
    let mut sum = 0.0;
    for i in 0..n {
        let a = ring[i];
        let b = ring[(i + 1) % n];
        sum += a.x * b.y - b.x * a.y;
    }
    0.5 * sum
}

/// Area of a region: outer rings count positive, holes negative, whatever their orientation.
pub fn region_area(region: &Region) -> f64 {
    region
        .iter()
        .map(|shape| {
            shape
                .iter()
                .enumerate()
                .map(|(i, r)| {
                    let a = signed_area(r).abs();
                    if i == 0 {
                        a
                    } else {
                        -a
                    }
                })
                .sum::<f64>()
        })
        .sum()
}

/// Length of an open chain.
pub fn chain_length(chain: &[Point]) -> f64 {
    chain.windows(2).map(|w| w[0].distance(w[1])).sum()
}

/// Length of a closed ring, closing edge included.
pub fn ring_length(ring: &[Point]) -> f64 {
    if ring.len() < 2 {
        return 0.0;
    }
    chain_length(ring) + ring[ring.len() - 1].distance(ring[0])
}

/// Bounding box of a set of points (`None` when empty).
pub fn bbox<'a>(points: impl IntoIterator<Item = &'a Point>) -> Option<Rect> {
    let mut it = points.into_iter();
    let first = *it.next()?;
    let mut r = Rect::from_points(first, first);
    for p in it {
        r = r.union_pt(*p);
    }
    Some(r)
}

/// Whether the open segments p1–p2 and q1–q2 cross at a single interior point of both.
///
/// Touching at an end point, or overlapping collinearly, does not count: rings that touch
/// themselves without crossing are not self-intersecting for a renderer.
pub fn segments_cross(p1: Point, p2: Point, q1: Point, q2: Point) -> bool {
    let scale = (p2 - p1).hypot().max((q2 - q1).hypot());
    let eps = 1e-9 * scale * scale;
    let d1 = cross(q1, q2, p1);
    let d2 = cross(q1, q2, p2);
    let d3 = cross(p1, p2, q1);
    let d4 = cross(p1, p2, q2);
    ((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps))
        && ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps))
}

/// Removes consecutive repeated points (and a last point equal to the first) from a ring.
pub fn dedup_ring(ring: &[Point], tol: f64) -> Ring {
    let mut out: Ring = Vec::with_capacity(ring.len());
    for &p in ring {
        if out.last().is_none_or(|q: &Point| q.distance(p) > tol) {
            out.push(p);
        }
    }
    while out.len() > 1 && out[0].distance(out[out.len() - 1]) <= tol {
        out.pop();
    }
    out
}

/// Number of pairs of edges of the rings that cross each other (a ring with itself included).
///
/// Edges are compared in a sweep over x, so the cost is close to linear for well-spread rings.
pub fn crossings(rings: &[Ring]) -> usize {
    let mut edges: Vec<(Point, Point, usize, usize, usize)> = Vec::new();
    for (ri, ring) in rings.iter().enumerate() {
        let r = dedup_ring(ring, 0.0);
        let n = r.len();
        if n < 3 {
            continue;
        }
        for i in 0..n {
            edges.push((r[i], r[(i + 1) % n], ri, i, n));
        }
    }
    edges.sort_by(|a, b| a.0.x.min(a.1.x).total_cmp(&b.0.x.min(b.1.x)));
    let mut count = 0;
    for i in 0..edges.len() {
        let (a1, a2, ra, ia, na) = edges[i];
        let max_x = a1.x.max(a2.x);
        for e in &edges[i + 1..] {
            let (b1, b2, rb, ib, _) = *e;
            if b1.x.min(b2.x) > max_x {
                break;
            }
            if ra == rb && (ia + 1) % na == ib || (ib + 1) % na == ia && ra == rb {
                continue;
            }
            if a1.y.max(a2.y) < b1.y.min(b2.y) || b1.y.max(b2.y) < a1.y.min(a2.y) {
                continue;
            }
            if segments_cross(a1, a2, b1, b2) {
                count += 1;
            }
        }
    }
    count
}

/// Turning angle at `b` between the edges a→b and b→c, in radians within [0, π].
pub fn turn_angle(a: Point, b: Point, c: Point) -> f64 {
    let u: Vec2 = b - a;
    let v: Vec2 = c - b;
    if u.hypot2() == 0.0 || v.hypot2() == 0.0 {
        return 0.0;
    }
    u.cross(v).atan2(u.dot(v)).abs()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Ring {
        vec![
            Point::new(0.0, 0.0),
            Point::new(2.0, 0.0),
            Point::new(2.0, 2.0),
            Point::new(0.0, 2.0),
        ]
    }

    #[test]
    fn area_sign_follows_orientation() {
        let mut r = square();
        assert_eq!(signed_area(&r), 4.0);
        r.reverse();
        assert_eq!(signed_area(&r), -4.0);
    }

    #[test]
    fn bowtie_crosses_itself_once_and_square_never() {
        let bowtie = vec![
            Point::new(0.0, 0.0),
            Point::new(2.0, 2.0),
            Point::new(2.0, 0.0),
            Point::new(0.0, 2.0),
        ];
        assert_eq!(crossings(&[bowtie]), 1);
        assert_eq!(crossings(&[square()]), 0);
    }

    #[test]
    fn touching_is_not_crossing() {
        // Two squares sharing a corner vertex, traced as one ring through that vertex.
        let ring = vec![
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(2.0, 1.0),
            Point::new(2.0, 2.0),
            Point::new(1.0, 2.0),
            Point::new(1.0, 1.0),
            Point::new(0.0, 1.0),
        ];
        assert_eq!(crossings(&[ring]), 0);
    }
}
