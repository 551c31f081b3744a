//! Similarities (rotation, uniform scale and translation) and the area moments that guess them.

use super::{Point, Region};
use kurbo::Vec2;

/// A similarity of the plane: `p ↦ to + scale · R(angle) · (p − pivot)`, turning by `angle`
/// radians (positive turns +x towards +y) and scaling by `scale` about `pivot`, which lands on
/// `to`. A mirror is not a similarity here.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Similarity {
    /// The point the rotation and scaling are about.
    pub pivot: Point,
    /// Where the pivot goes.
    pub to: Point,
    /// The turn, in radians.
    pub angle: f64,
    /// The uniform scale (positive).
    pub scale: f64,
}

impl Similarity {
    /// The identity, about `pivot`.
    pub fn identity(pivot: Point) -> Similarity {
        Similarity {
            pivot,
            to: pivot,
            angle: 0.0,
            scale: 1.0,
        }
    }

    /// Where `p` goes.
    pub fn apply(&self, p: Point) -> Point {
        let (sin, cos) = self.angle.sin_cos();
        let d = p - self.pivot;
        let r = Vec2::new(cos * d.x - sin * d.y, sin * d.x + cos * d.y);
        self.to + r * self.scale
    }

    /// The similarity that undoes this one (about `to`, landing on `pivot`).
    pub fn inverse(&self) -> Similarity {
        Similarity {
            pivot: self.to,
            to: self.pivot,
            angle: -self.angle,
            scale: 1.0 / self.scale,
        }
    }

    /// The share `t` in [0, 1] of the way from the identity to this similarity: the angle
    /// linearly, the scale geometrically, the pivot along a straight line. At `t = 0` the
    /// identity, at `t = 1` this similarity.
    pub fn at(&self, t: f64) -> Similarity {
        Similarity {
            pivot: self.pivot,
            to: self.pivot.lerp(self.to, t),
            angle: self.angle * t,
            scale: self.scale.powf(t),
        }
    }

    /// `r` carried by this similarity.
    pub fn region(&self, r: &Region) -> Region {
        r.iter()
            .map(|s| {
                s.iter()
                    .map(|ring| ring.iter().map(|&p| self.apply(p)).collect())
                    .collect()
            })
            .collect()
    }

    /// The angle in degrees, the scale and the move of the pivot, for people.
    pub fn describe(&self) -> String {
        let d = self.to - self.pivot;
        format!(
            "turn {:.2}°, scale {:.4}, move ({:.3}, {:.3})",
            self.angle.to_degrees(),
            self.scale,
            d.x,
            d.y
        )
    }
}

/// The area moments of a region up to the second order: area, centroid and central second
/// moments (holes subtract, whatever the rings' orientation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Moments {
    /// Area.
    pub area: f64,
    /// Area-weighted centroid.
    pub centroid: Point,
    /// ∫ (x − cx)² dA.
    pub xx: f64,
    /// ∫ (y − cy)² dA.
    pub yy: f64,
    /// ∫ (x − cx)(y − cy) dA.
    pub xy: f64,
}

impl Moments {
    /// The moments of `r` (all zero for a region without area).
    pub(crate) fn of(r: &Region) -> Moments {
        // Sums taken about a point of the region, for precision far from the origin.
        let o = r
            .iter()
            .flatten()
            .flatten()
            .next()
            .copied()
            .unwrap_or(Point::ZERO);
        let (mut a, mut sx, mut sy, mut sxx, mut syy, mut sxy) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        for shape in r {
            for (i, ring) in shape.iter().enumerate() {
                let signed = super::polygon::signed_area(ring);
                // Outer rings count positive, holes negative.
                let sign = if (i == 0) == (signed >= 0.0) {
                    1.0
                } else {
                    -1.0
                };
                let n = ring.len();
                for k in 0..n {
                    let (p, q) = (ring[k] - o, ring[(k + 1) % n] - o);
                    let c = sign * (p.x * q.y - q.x * p.y);
                    a += c;
                    sx += (p.x + q.x) * c;
                    sy += (p.y + q.y) * c;
                    sxx += (p.x * p.x + p.x * q.x + q.x * q.x) * c;
                    syy += (p.y * p.y + p.y * q.y + q.y * q.y) * c;
                    sxy += (p.x * q.y + 2.0 * p.x * p.y + 2.0 * q.x * q.y + q.x * p.y) * c;
                }
            }
        }
        let area = a / 2.0;
        if area.abs() < 1e-300 {
            return Moments {
                area: 0.0,
                centroid: o,
                xx: 0.0,
                yy: 0.0,
                xy: 0.0,
            };
        }
        let (cx, cy) = (sx / (6.0 * area), sy / (6.0 * area));
        Moments {
            area,
            centroid: o + Vec2::new(cx, cy),
            xx: sxx / 12.0 - area * cx * cx,
            yy: syy / 12.0 - area * cy * cy,
            xy: sxy / 24.0 - area * cx * cy,
        }
    }

    /// The angle of the principal axis, the direction along which the region spreads most,
    /// in radians in (−π/2, π/2].
    pub(crate) fn axis(&self) -> f64 {
        0.5 * (2.0 * self.xy).atan2(self.xx - self.yy)
    }

    /// How elongated the region is, from 0 (no principal axis: a disc, a square, a plus) to 1
    /// (a segment).
    pub(crate) fn elongation(&self) -> f64 {
        let polar = self.xx + self.yy;
        if polar <= 0.0 {
            return 0.0;
        }
        ((self.xx - self.yy).powi(2) + 4.0 * self.xy * self.xy).sqrt() / polar
    }

    /// The polar moment divided by the area squared: the same for a shape and every similar
    /// copy of it (1/2π ≈ 0.159 for a disc, the least of all shapes).
    pub(crate) fn spread(&self) -> f64 {
        if self.area <= 0.0 {
            return 0.0;
        }
        (self.xx + self.yy) / (self.area * self.area)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::rectangle;

    #[test]
    fn a_rectangle_has_its_textbook_moments() {
        let m = Moments::of(&rectangle(1.0, 2.0, 5.0, 4.0));
        assert!((m.area - 8.0).abs() < 1e-12);
        assert!(m.centroid.distance(Point::new(3.0, 3.0)) < 1e-12);
        // w³h/12 and wh³/12 for w = 4, h = 2.
        assert!((m.xx - 64.0 * 2.0 / 12.0).abs() < 1e-9, "{m:?}");
        assert!((m.yy - 4.0 * 8.0 / 12.0).abs() < 1e-9, "{m:?}");
        assert!(m.xy.abs() < 1e-9);
        assert!(m.axis().abs() < 1e-12);
        assert!((m.elongation() - 0.6).abs() < 1e-12);
    }

    #[test]
    fn moments_follow_a_similarity() {
        let r = rectangle(0.0, 0.0, 4.0, 1.0);
        let s = Similarity {
            pivot: Point::new(2.0, 0.5),
            to: Point::new(10.0, -3.0),
            angle: 0.7,
            scale: 2.5,
        };
        let (m, n) = (Moments::of(&r), Moments::of(&s.region(&r)));
        assert!((n.area - 2.5 * 2.5 * m.area).abs() < 1e-9);
        assert!(n.centroid.distance(Point::new(10.0, -3.0)) < 1e-9);
        assert!((n.axis() - 0.7).abs() < 1e-9, "{}", n.axis());
        assert!((n.spread() - m.spread()).abs() < 1e-12);
        assert!((n.elongation() - m.elongation()).abs() < 1e-12);
    }

    #[test]
    fn a_hole_subtracts_whatever_its_orientation() {
        let mut r = rectangle(0.0, 0.0, 4.0, 4.0);
        let hole = rectangle(1.0, 1.0, 2.0, 2.0).remove(0).remove(0);
        r[0].push(hole.clone());
        let m = Moments::of(&r);
        r[0][1] = hole.into_iter().rev().collect();
        let n = Moments::of(&r);
        assert!((m.area - 15.0).abs() < 1e-12);
        assert_eq!(m, n);
    }

    #[test]
    fn halfway_is_half_the_turn_and_the_geometric_mean_scale() {
        let s = Similarity {
            pivot: Point::new(1.0, 1.0),
            to: Point::new(3.0, 1.0),
            angle: 1.0,
            scale: 4.0,
        };
        let h = s.at(0.5);
        assert_eq!(h.to, Point::new(2.0, 1.0));
        assert!((h.angle - 0.5).abs() < 1e-15 && (h.scale - 2.0).abs() < 1e-15);
        assert_eq!(s.at(0.0).apply(Point::new(7.0, 5.0)), Point::new(7.0, 5.0));
        let p = Point::new(-2.0, 9.0);
        assert!(s.inverse().apply(s.apply(p)).distance(p) < 1e-12);
    }
}
