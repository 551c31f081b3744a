//! Points well inside a region: its centroid, and its poles (centres of its widest inscribed
//! circles), where shapes that do not overlap are put on each other.

use super::polygon::cross;
use super::{Point, Region};

/// How deep, as a share of the deepest, a point of a region may be and still count as a pole.
const POLE_DEPTH: f64 = 0.9;

/// A pole of a region nearest to `near`: of the centres of the circles inscribed in the
/// triangles of its triangulation (holes respected), those at least 90 % as wide as
/// the widest, the nearest. A point well inside the region; `None` for a region with no area.
pub(crate) fn pole(r: &Region, near: Point) -> Option<Point> {
    let mut circles: Vec<(f64, Point)> = Vec::new();
    for component in r {
        let mut pts: Vec<Point> = Vec::new();
        let mut holes: Vec<u32> = Vec::new();
        for (i, ring) in component.iter().enumerate() {
            if i > 0 {
                holes.push(pts.len() as u32);
            }
            pts.extend_from_slice(ring);
        }
        let mut idx: Vec<u32> = Vec::new();
        earcut::Earcut::new().earcut(pts.iter().map(|p| [p.x, p.y]), &holes, &mut idx);
        for t in idx.chunks_exact(3) {
            let [a, b, c] = [t[0], t[1], t[2]].map(|i| pts[i as usize]);
            let (la, lb, lc) = (b.distance(c), c.distance(a), a.distance(b));
            let per = la + lb + lc;
            if per > 0.0 {
                // (Not `polygon::incircle`: that divides, this multiplies by the reciprocal,
                // as kurbo's Vec2 does; poles, and the offsets they give, differ in the last
                // bit between the two.)
                let centre = (a.to_vec2() * la + b.to_vec2() * lb + c.to_vec2() * lc) / per;
                circles.push((cross(a, b, c).abs() / per, centre.to_point()));
            }
        }
    }
    let widest = circles.iter().map(|c| c.0).fold(0.0, f64::max);
    circles
        .into_iter()
        .filter(|&(radius, _)| widest > 0.0 && radius >= POLE_DEPTH * widest)
        .map(|(_, centre)| centre)
        .min_by(|p, q| p.distance(near).total_cmp(&q.distance(near)))
}

/// Area-weighted centroid of a region (holes subtract).
pub(crate) fn centroid(r: &Region) -> Point {
    let (mut a, mut cx, mut cy) = (0.0, 0.0, 0.0);
    for ring in r.iter().flatten() {
        let n = ring.len();
        for i in 0..n {
            let (p, q) = (ring[i], ring[(i + 1) % n]);
            let c = p.x * q.y - q.x * p.y;
            a += c;
            cx += (p.x + q.x) * c;
            cy += (p.y + q.y) * c;
        }
    }
    if a.abs() < 1e-300 {
        return r
            .first()
            .and_then(|s| s.first())
            .and_then(|ring| ring.first())
            .copied()
            .unwrap_or(Point::ZERO);
    }
    Point::new(cx / (3.0 * a), cy / (3.0 * a))
}
