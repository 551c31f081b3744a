//! Midpoint growing (the paper's §3.3, also called Half-line growing).
//!
//! The extracted text of the paper loses the exact rule; what survives: paths run through the
//! midpoints m_k of the segments joining the two vertices of equal distance k, one on each side
//! of the part, so along its spine; every C_out vertex has the same number of path elements;
//! the growing top is less flat than Perimeter's; unequal counts are handled as in Perimeter.
//!
//! svgmorph's rule. The part is matched as in Perimeter ([`Matching`]: the same targets, the
//! same extras when C_in has more vertices). A C_out vertex o at level λ (its depth inside the
//! part, as Perimeter measures it) has as partner the point of the other side's C_out at the same level,
//! and its path has exactly two elements: the half-line from o to the midpoint m(λ) of o and its
//! partner, then from m(λ) to its target on C_in. Timing is Perimeter's front: the vertex waits
//! until the front reaches its level, then travels its path while the front goes down to its
//! target's level. So the vertices of one level pair meet on the spine as the front passes them,
//! and the part's top closes towards its spine instead of being cut straight across.
//!
//! Worked example: a 4 × 4 square part standing on its base (0,0)–(4,0), C_out up the left
//! side, across the top and down the right side, resampled at spacing 1. The vertex (0,3) is at
//! level 3; its partner at level 3 on the other side is (4,3); its path is (0,3) → (2,3) → its
//! target on the base. The top corners (0,4) and (4,4), level 4, meet at (2,4) first, then the
//! pairs at levels 3, 2, 1 meet on the spine x = 2 in turn: the square closes like a zip from the
//! top down, with a pointed top, and each pair then drops to its targets on the base.

use super::{PartPaths, Used, VertexPath};
use crate::chains::Part;
use crate::distance::Matching;
use crate::geometry::Point;

/// A side's C_out from its intersection vertex outwards, with non-decreasing levels.
struct SideChain {
    points: Vec<Point>,
    level: Vec<f64>,
}

impl SideChain {
    fn new(ids: impl Iterator<Item = usize>, ring: &[Point], lvl: &[f64]) -> SideChain {
        let mut run = 0.0f64;
        let (points, level) = ids
            .map(|i| {
                run = run.max(lvl[i]);
                (ring[i], run)
            })
            .unzip();
        SideChain { points, level }
    }

    /// The first point at level `l` (the top if the side never gets that deep).
    fn at(&self, l: f64) -> Point {
        let i = self.level.partition_point(|&x| x < l);
        if i >= self.points.len() {
            return self.points[self.points.len() - 1];
        }
        if i == 0 {
            return self.points[0];
        }
        let (l0, l1) = (self.level[i - 1], self.level[i]);
        let f = if l1 > l0 { (l - l0) / (l1 - l0) } else { 1.0 };
        self.points[i - 1].lerp(self.points[i], f)
    }
}

#[cfg(test)]
/// Midpoint paths for one resampled part.
pub(crate) fn midpoint(part: &Part, split: crate::distance::Split) -> PartPaths {
    midpoint_on(part, &Matching::new(part, split))
}

/// Midpoint paths on a matching already built.
pub(crate) fn midpoint_on(part: &Part, mm: &Matching) -> PartPaths {
    let lvl = &mm.levels;
    let k = mm.k0 + mm.k1;
    let side0 = SideChain::new(0..=mm.k0, &mm.ring, lvl);
    let side1 = SideChain::new((mm.k0 + 1..=k + 1).rev(), &mm.ring, lvl);
    let top = lvl.iter().copied().fold(0.0f64, f64::max);
    let bottom = lvl.iter().copied().fold(0.0f64, f64::min);
    let span = (top - bottom).max(1e-12);
    let paths = (1..=k)
        .map(|i| {
            let (o, a) = (mm.ring[i], lvl[i].max(0.0));
            let partner = if mm.on_first_side(i) {
                side1.at(a)
            } else {
                side0.at(a)
            };
            let target = mm.targets[i - 1];
            let mut points = vec![o, o.midpoint(partner), mm.ring[target]];
            points.dedup();
            let (ua, ub) = ((top - a) / span, (top - lvl[target].min(0.0)) / span);
            VertexPath::new(
                points,
                &[(0.0, 0.0), (ua, 0.0), (ub.max(ua), 1.0), (1.0, 1.0)],
            )
        })
        .collect();
    mm.part_paths(part, paths, Used::Midpoint)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chains::PartKind;

    /// The worked example: a 4 × 4 square on its base, resampled at spacing 1.
    fn square_part() -> Part {
        let p = |x: f64, y: f64| Point::new(x, y);
        let mut c_out = vec![p(0.0, 0.0)];
        c_out.extend((1..=4).map(|y| p(0.0, y as f64)));
        c_out.extend((1..=3).map(|x| p(x as f64, 4.0)));
        c_out.extend((0..=4).rev().map(|y| p(4.0, y as f64)));
        let c_in = (0..=4).map(|x| p(x as f64, 0.0)).collect();
        Part {
            kind: PartKind::Absorbed,
            c_out,
            c_in,
        }
    }

    #[test]
    fn pairs_of_one_level_meet_on_the_spine() {
        let part = square_part();
        let split = crate::distance::split_by_geodesic(&part);
        let p = midpoint(&part, split);
        // The vertex (0,3): level 3, partner (4,3), midpoint (2,3).
        let i = part
            .c_out
            .iter()
            .position(|&q| q == Point::new(0.0, 3.0))
            .unwrap();
        let path = &p.vertex_paths().unwrap()[i - 1];
        assert!(
            (path.points()[1] - Point::new(2.0, 3.0)).hypot() < 0.05,
            "{:?}",
            path.points()
        );
        // Every path has at most two elements.
        assert!(p
            .vertex_paths()
            .unwrap()
            .iter()
            .all(|q| q.points().len() <= 3));
        // The ends are exact.
        let mut end = p.section_at(1.0);
        end.dedup();
        assert_eq!(end, part.c_in);
        assert_eq!(p.section_at(0.0)[1..12], part.c_out[1..12]);
    }
}
