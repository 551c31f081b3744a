//! Alignment, before the paper's step 1 (its future work: "a framework that would integrate
//! our growth-like morphing with the traditional approaches"): the similarity (rotation,
//! uniform scale, translation) that best lays the destination onto the source, and whether the
//! morph should be that motion rather than growth.
//!
//! How it is found:
//! 1. The moments of both regions ([`Moments`]) give the scale (the square root of the areas'
//!    ratio), the translation (centroid onto centroid) and, for shapes with a principal axis,
//!    two candidate turns (axis onto axis, both ways round). Shapes whose scale-free moments
//!    differ by more than a little ([`plausibly_similar`]) are not similar, and [`Motion::Auto`]
//!    stops there, at the cost of two passes over the vertices.
//! 2. Besides the axis candidates, turns every 15° (shapes with no principal axis, a plus, a
//!    gear, have several equally good turns) are scored by intersection over union of the
//!    regions with their vertices thinned to at most [`COARSE_VERTICES`].
//! 3. The best [`REFINED`] candidates are refined by a compass search over turn, log scale and
//!    translation on the thinned regions, and the winner again on the regions thinned to
//!    [`FINE_VERTICES`] (an icon's whole outline), to a hundredth of a degree.
//!
//! Of equally good turns (within [`TIE`] of intersection over union) the smallest is taken: a
//! plus becomes an x by an eighth of a turn, not three.
//!
//! What it costs: some 26 overlays of the thinned regions for the candidates and one to two
//! hundred for the refinement (each some tens of microseconds at icon size), then a few dozen
//! on the finer regions; `svgmorph --explain` prints the count. The cost does not grow with
//! `--points`: alignment works on the flattened outlines, not the resampled ones.

use crate::geometry::polygon::region_area;
use crate::geometry::similarity::{Moments, Similarity};
use crate::geometry::{Point, Region};
use i_overlay::core::overlay_rule::OverlayRule;
use kurbo::Vec2;
use std::f64::consts::PI;
use std::str::FromStr;

/// Whether a morph may move the destination onto the source.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Motion {
    /// Move when the aligned shapes nearly coincide ([`MOTION_IOU`]) and aligning takes away
    /// most of what differs as drawn ([`MOTION_GAIN`]); grow otherwise.
    #[default]
    Auto,
    /// Never move: grow the shapes as drawn.
    Off,
    /// Always align, and grow what still differs in the carried frame.
    Rigid,
}

impl FromStr for Motion {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "auto" => Ok(Motion::Auto),
            "off" => Ok(Motion::Off),
            "rigid" => Ok(Motion::Rigid),
            _ => Err(format!("unknown motion '{s}' (auto, off, rigid)")),
        }
    }
}

/// The intersection over union that aligned shapes must reach to count as similar: their
/// symmetric difference is at most a tenth of their union.
pub const MOTION_IOU: f64 = 0.9;

/// The share of the symmetric difference as drawn that aligning must take away for
/// [`Motion::Auto`] to move the shapes: shapes that already nearly coincide (a circle into
/// a circle with a check cut out) grow in place rather than turn to line up their details.
pub const MOTION_GAIN: f64 = 0.5;

/// At most this many vertices in the thinned regions that candidates are scored on.
pub const COARSE_VERTICES: usize = 600;

/// At most this many vertices in the regions the winner is refined on (all of an icon's).
pub const FINE_VERTICES: usize = 5_000;

/// How many of the best candidate turns are refined.
pub const REFINED: usize = 3;

/// Turns whose intersection over union differs by less than this are equally good.
pub const TIE: f64 = 2e-3;

/// The similarity found, and how well it lays the destination onto the source.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Alignment {
    /// Carries the destination onto the source.
    pub onto_source: Similarity,
    /// Intersection over union of the shapes as drawn.
    pub iou_drawn: f64,
    /// Intersection over union of the source and the carried destination.
    pub iou_aligned: f64,
    /// How many overlays the search took.
    pub evaluations: usize,
}

impl Alignment {
    /// Whether [`Motion::Auto`] moves the shapes: they nearly coincide when aligned, and
    /// aligning takes away at least [`MOTION_GAIN`] of their symmetric difference as drawn
    /// (`1 − IoU` is the symmetric difference's share of the union).
    pub fn is_similar(&self) -> bool {
        self.iou_aligned >= MOTION_IOU
            && 1.0 - self.iou_aligned <= (1.0 - MOTION_GAIN) * (1.0 - self.iou_drawn)
    }
}

/// Whether two regions' scale-free moments are close enough for them to be similar: the
/// spread ([`Moments::spread`]) within 15 % and the elongation within 0.15. (Necessary, not
/// sufficient: the overlap decides.)
pub fn plausibly_similar(a: &Moments, b: &Moments) -> bool {
    let (sa, sb) = (a.spread(), b.spread());
    a.area > 0.0
        && b.area > 0.0
        && (sa / sb).ln().abs() <= 0.15
        && (a.elongation() - b.elongation()).abs() <= 0.15
}

/// The motion a morph of `a` into `b` uses under `mode`: `Some` alignment when the morph
/// moves, `None` when it grows the shapes as drawn.
pub fn decide(mode: Motion, a: &Region, b: &Region) -> Option<Alignment> {
    match mode {
        Motion::Off => None,
        Motion::Rigid => align(a, b),
        Motion::Auto => {
            let (ma, mb) = (Moments::of(a), Moments::of(b));
            if !plausibly_similar(&ma, &mb) {
                return None;
            }
            align_with(a, b, &ma, &mb).filter(Alignment::is_similar)
        }
    }
}

/// The similarity that best lays `b` onto `a` (the largest intersection over union), or
/// `None` if either has no area.
pub fn align(a: &Region, b: &Region) -> Option<Alignment> {
    align_with(a, b, &Moments::of(a), &Moments::of(b))
}

/// A candidate: turn, log of the scale's correction, and the move of the centroid.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Pose {
    angle: f64,
    log_scale: f64,
    shift: Vec2,
}

/// Intersection over union of `a` and `b` carried by poses, counting the overlays.
struct Scorer<'r> {
    a: &'r Region,
    b: &'r Region,
    area_a: f64,
    area_b: f64,
    from: Point,
    to: Point,
    scale: f64,
    evaluations: usize,
}

impl Scorer<'_> {
    fn similarity(&self, p: &Pose) -> Similarity {
        Similarity {
            pivot: self.from,
            to: self.to + p.shift,
            angle: p.angle,
            scale: self.scale * p.log_scale.exp(),
        }
    }

    fn iou(&mut self, p: &Pose) -> f64 {
        self.evaluations += 1;
        let s = self.similarity(p);
        let inter = crate::overlap::boolean_area(self.a, &s.region(self.b), OverlayRule::Intersect);
        let union = self.area_a + s.scale * s.scale * self.area_b - inter;
        if union > 0.0 {
            inter / union
        } else {
            0.0
        }
    }

    /// Compass search from `start` (with its score) until the turn's step is below
    /// `min_turn`; steps double after a move and halve after a round without one.
    fn refine(&mut self, start: (Pose, f64), size: f64, min_turn: f64) -> (Pose, f64) {
        let (mut best, mut score) = start;
        let mut steps = [7.5f64.to_radians(), 0.05, 0.05 * size, 0.05 * size];
        let first = steps;
        while steps[0] >= min_turn {
            let mut moved = false;
            for k in 0..4 {
                for sign in [1.0, -1.0] {
                    let mut p = best;
                    let d = sign * steps[k];
                    match k {
                        0 => p.angle += d,
                        1 => p.log_scale += d,
                        2 => p.shift.x += d,
                        _ => p.shift.y += d,
                    }
                    let s = self.iou(&p);
                    if s > score {
                        (best, score, moved) = (p, s, true);
                        steps[k] = (2.0 * steps[k]).min(first[k]);
                        break;
                    }
                }
            }
            if !moved {
                for s in &mut steps {
                    *s *= 0.5;
                }
            }
        }
        (best, score)
    }
}

/// The angle in (−π, π].
fn wrap(angle: f64) -> f64 {
    let a = angle.rem_euclid(2.0 * PI);
    if a > PI {
        a - 2.0 * PI
    } else {
        a
    }
}

/// `r` with its rings thinned to every k-th vertex, at most about `max` vertices in all
/// (rings too small to thin are kept).
fn thinned(r: &Region, max: usize) -> Region {
    let total: usize = r.iter().flatten().map(Vec::len).sum();
    let k = total.div_ceil(max.max(1)).max(1);
    if k == 1 {
        return r.clone();
    }
    r.iter()
        .map(|s| {
            s.iter()
                .map(|ring| {
                    if ring.len() < 3 * k {
                        ring.clone()
                    } else {
                        ring.iter().step_by(k).copied().collect()
                    }
                })
                .collect()
        })
        .collect()
}

fn align_with(a: &Region, b: &Region, ma: &Moments, mb: &Moments) -> Option<Alignment> {
    if ma.area <= 0.0 || mb.area <= 0.0 {
        return None;
    }
    let (ca, cb) = (thinned(a, COARSE_VERTICES), thinned(b, COARSE_VERTICES));
    let mut coarse = Scorer {
        a: &ca,
        b: &cb,
        area_a: region_area(&ca),
        area_b: region_area(&cb),
        from: mb.centroid,
        to: ma.centroid,
        scale: (ma.area / mb.area).sqrt(),
        evaluations: 0,
    };
    let size = ma.area.sqrt();
    let pose = |angle: f64| Pose {
        angle: wrap(angle),
        log_scale: 0.0,
        shift: Vec2::ZERO,
    };
    let mut candidates: Vec<Pose> = (0..24).map(|k| pose(k as f64 * PI / 12.0)).collect();
    if ma.elongation() > 0.05 && mb.elongation() > 0.05 {
        let turn = ma.axis() - mb.axis();
        candidates.extend([pose(turn), pose(turn + PI)]);
    }
    let mut scored: Vec<(Pose, f64)> = candidates
        .into_iter()
        .map(|p| {
            let s = coarse.iou(&p);
            (p, s)
        })
        .collect();
    scored.sort_by(|x, y| y.1.total_cmp(&x.1));
    // The best few whose turns differ by more than the grid's half step.
    let mut seeds: Vec<(Pose, f64)> = Vec::new();
    for c in scored {
        if seeds.len() == REFINED {
            break;
        }
        if seeds
            .iter()
            .all(|s| wrap(s.0.angle - c.0.angle).abs() > PI / 24.0)
        {
            seeds.push(c);
        }
    }
    let mut refined: Vec<(Pose, f64)> = seeds
        .into_iter()
        .map(|s| coarse.refine(s, size, 0.25f64.to_radians()))
        .collect();
    let best = refined.iter().map(|r| r.1).fold(0.0, f64::max);
    // Of the equally good, the smallest turn.
    refined.retain(|r| r.1 >= best - TIE);
    let (start, _) = refined
        .into_iter()
        .min_by(|x, y| x.0.angle.abs().total_cmp(&y.0.angle.abs()))?;
    let (fa, fb) = (thinned(a, FINE_VERTICES), thinned(b, FINE_VERTICES));
    let mut full = Scorer {
        a: &fa,
        b: &fb,
        area_a: region_area(&fa),
        area_b: region_area(&fb),
        evaluations: coarse.evaluations,
        ..coarse
    };
    let start_score = full.iou(&start);
    let (pose, iou_aligned) = full.refine((start, start_score), size, 0.01f64.to_radians());
    let inter = crate::overlap::boolean_area(&fa, &fb, OverlayRule::Intersect);
    let iou_drawn = inter / (full.area_a + full.area_b - inter).max(f64::MIN_POSITIVE);
    let mut onto_source = full.similarity(&pose);
    onto_source.angle = wrap(onto_source.angle);
    Some(Alignment {
        onto_source,
        iou_drawn,
        iou_aligned,
        evaluations: full.evaluations + 1,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::rectangle;

    /// An L: no symmetry, a principal axis.
    fn ell() -> Region {
        let p = |x, y| Point::new(x, y);
        vec![vec![vec![
            p(0.0, 0.0),
            p(6.0, 0.0),
            p(6.0, 1.5),
            p(1.5, 1.5),
            p(1.5, 4.0),
            p(0.0, 4.0),
        ]]]
    }

    #[test]
    fn a_turned_scaled_moved_copy_is_found() {
        let a = ell();
        let carry = Similarity {
            pivot: Point::new(2.0, 1.0),
            to: Point::new(30.0, 12.0),
            angle: 2.1,
            scale: 0.6,
        };
        let b = carry.region(&a);
        let found = decide(Motion::Auto, &a, &b).expect("similar");
        assert!(found.iou_aligned > 0.995, "{found:?}");
        assert!(found.iou_drawn == 0.0);
        let back = found.onto_source;
        assert!((back.angle + 2.1).abs() < 1e-3, "{back:?}");
        assert!((back.scale - 1.0 / 0.6).abs() < 1e-3, "{back:?}");
        for p in &a[0][0] {
            assert!(back.apply(carry.apply(*p)).distance(*p) < 0.01, "{p:?}");
        }
    }

    #[test]
    fn the_smallest_of_equal_turns_is_taken() {
        // A plus turned by 80°: the same as turned by −10°.
        let plus: Region = vec![vec![vec![
            Point::new(2.0, 0.0),
            Point::new(4.0, 0.0),
            Point::new(4.0, 2.0),
            Point::new(6.0, 2.0),
            Point::new(6.0, 4.0),
            Point::new(4.0, 4.0),
            Point::new(4.0, 6.0),
            Point::new(2.0, 6.0),
            Point::new(2.0, 4.0),
            Point::new(0.0, 4.0),
            Point::new(0.0, 2.0),
            Point::new(2.0, 2.0),
        ]]];
        let turned = Similarity {
            pivot: Point::new(3.0, 3.0),
            to: Point::new(3.0, 3.0),
            angle: 80f64.to_radians(),
            scale: 1.0,
        }
        .region(&plus);
        let found = align(&plus, &turned).unwrap();
        assert!(found.iou_aligned > 0.995, "{found:?}");
        assert!(
            (found.onto_source.angle.to_degrees() - 10.0).abs() < 0.1,
            "{found:?}"
        );
    }

    #[test]
    fn dissimilar_shapes_grow_and_coinciding_ones_too() {
        let square = rectangle(0.0, 0.0, 4.0, 4.0);
        assert!(decide(Motion::Auto, &square, &ell()).is_none());
        assert!(decide(Motion::Auto, &square, &square).is_none());
        assert!(decide(Motion::Off, &ell(), &ell()).is_none());
        // Rigid aligns whatever the shapes.
        let r = decide(Motion::Rigid, &square, &ell()).unwrap();
        assert!(r.iou_aligned < MOTION_IOU && r.iou_aligned > 0.5, "{r:?}");
    }
}
