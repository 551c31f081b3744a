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
//! 2. Unless both shapes are clearly elongated ([`AXIAL`]), turns every 5° ([`GRID`]) are candidates
//!    besides the axis ones (shapes with no principal axis, a plus, a gear, have several
//!    equally good turns); candidates are scored by intersection over union of the regions
//!    with their vertices thinned to at most [`COARSE_VERTICES`].
//! 3. The best [`REFINED`] candidates (within [`SEED_MARGIN`] of the best) are refined by
//!    iterative closest points both ways between the outlines (thinned to [`FINE_VERTICES`]),
//!    each round the least-squares similarity of the nearest pairs in closed form; each result
//!    is scored by intersection over union. Fitting outlines is not quite laying areas best
//!    when the shapes are not exact copies, so a winner under [`POLISH_BELOW`] is polished by
//!    a compass search on the intersection over union (turn, log scale, move) to 0.05°.
//!
//! Of equally good turns (within [`TIE`] of intersection over union) the smallest is taken: a
//! plus becomes an x by an eighth of a turn, not three.
//!
//! What it costs: for an exact copy, a few overlays of icon-sized outlines and a few hundred
//! nearest-point queries a round (0.6 ms for a fish turned by 90°); for a near copy or a round
//! icon that needs polishing, one to two hundred overlays more (some 20 ms for a plus into a
//! shorter-armed x). The search works on the flattened outlines, not the resampled ones, so
//! `--points` does not change it; `svgmorph --explain` prints the overlay count. Dissimilar
//! shapes stop at step 1 (microseconds).

use crate::geometry::polygon::region_area;
use crate::geometry::similarity::{Moments, Similarity};
use crate::geometry::{Point, Region};
use i_overlay::core::overlay_rule::OverlayRule;
use kurbo::Vec2;
use rstar::primitives::Line;
use rstar::RTree;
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

/// Shapes whose symmetric difference as drawn is at most this share of their union coincide
/// already: they grow in place, as without motion.
pub(crate) const COINCIDE: f64 = 1e-3;

/// At most this many vertices in the thinned regions that candidates are scored on.
pub(crate) const COARSE_VERTICES: usize = 200;

/// At most this many vertices in the regions the winner is refined on (all of an icon's).
pub(crate) const FINE_VERTICES: usize = 5_000;

/// Shapes both at least this elongated ([`Moments::elongation`]) have a principal axis clear
/// enough that only the turns laying axis onto axis are candidates.
pub(crate) const AXIAL: f64 = 0.2;

/// How many turns, evenly spread, are candidates for shapes without a clear principal axis:
/// every 5°, since a gear's overlap peaks within a few degrees of each tooth's alignment.
pub(crate) const GRID: usize = 72;

/// How many of the best candidate turns are refined.
pub(crate) const REFINED: usize = 3;

/// Candidates whose intersection over union (thinned) is this far below the best one's are
/// not refined.
pub(crate) const SEED_MARGIN: f64 = 0.1;

/// Turns whose intersection over union differs by less than this are equally good.
pub(crate) const TIE: f64 = 2e-3;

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
        let (aligned, drawn) = (1.0 - self.iou_aligned, 1.0 - self.iou_drawn);
        self.iou_aligned >= MOTION_IOU && drawn > COINCIDE && aligned <= (1.0 - MOTION_GAIN) * drawn
    }
}

/// Whether two regions' scale-free moments are close enough for them to be similar: the
/// spread ([`Moments::spread`]) within 15 % and the elongation within 0.15. (Necessary, not
/// sufficient: the overlap decides.)
pub(crate) fn plausibly_similar(a: &Moments, b: &Moments) -> bool {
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
///
/// ```
/// use svgmorph::stages::align;
/// use svgmorph::geometry::{rectangle, Point, Similarity};
/// let bar = rectangle(0.0, 0.0, 8.0, 2.0);
/// // The bar stood up, twice as big, somewhere else.
/// let stood = Similarity { pivot: Point::new(4.0, 1.0), to: Point::new(30.0, 30.0),
///     angle: std::f64::consts::FRAC_PI_2, scale: 2.0 };
/// let found = align(&bar, &stood.region(&bar)).unwrap();
/// assert!(found.iou_aligned > 0.999);
/// assert!((found.onto_source.scale - 0.5).abs() < 1e-3);
/// // Laid back onto the bar: a quarter turn one way or the other.
/// assert!((found.onto_source.angle.abs() - std::f64::consts::FRAC_PI_2).abs() < 1e-3);
/// ```
pub fn align(a: &Region, b: &Region) -> Option<Alignment> {
    align_with(a, b, &Moments::of(a), &Moments::of(b))
}

/// Intersection over union of `a` and `b` carried by `s`, given their areas.
fn iou_of(a: &Region, b: &Region, areas: (f64, f64), s: &Similarity) -> f64 {
    let inter = crate::geometry::boolean::boolean_area(a, &s.region(b), OverlayRule::Intersect);
    let union = areas.0 + s.scale * s.scale * areas.1 - inter;
    if union > 0.0 {
        inter / union
    } else {
        0.0
    }
}

/// A region's outline for nearest-point queries, and points spread evenly along it.
struct Outline {
    tree: RTree<Line<[f64; 2]>>,
    samples: Vec<Point>,
}

impl Outline {
    fn new(r: &Region, samples: usize) -> Outline {
        let mut lines = Vec::new();
        for ring in r.iter().flatten() {
            for k in 0..ring.len() {
                let (p, q) = (ring[k], ring[(k + 1) % ring.len()]);
                if p != q {
                    lines.push(Line::new([p.x, p.y], [q.x, q.y]));
                }
            }
        }
        let total: f64 = lines.iter().map(length).sum();
        let step = total / samples.max(1) as f64;
        let mut points = Vec::with_capacity(samples + 1);
        let mut carry = 0.0;
        for l in &lines {
            let len = length(l);
            while carry < len && step > 0.0 {
                let u = carry / len;
                points.push(Point::new(
                    l.from[0] + u * (l.to[0] - l.from[0]),
                    l.from[1] + u * (l.to[1] - l.from[1]),
                ));
                carry += step;
            }
            carry -= len;
        }
        Outline {
            tree: RTree::bulk_load(lines),
            samples: points,
        }
    }

    /// The nearest point of the outline to `p`, and the unit normal of its edge.
    fn nearest(&self, p: Point) -> Option<(Point, Vec2)> {
        let q = [p.x, p.y];
        let l = self.tree.nearest_neighbor(&q)?;
        let n = l.nearest_point(&q);
        let d = Vec2::new(l.to[0] - l.from[0], l.to[1] - l.from[1]);
        Some((Point::new(n[0], n[1]), Vec2::new(-d.y, d.x) / d.hypot()))
    }
}

fn length(l: &Line<[f64; 2]>) -> f64 {
    (l.to[0] - l.from[0]).hypot(l.to[1] - l.from[1])
}

/// The similarity `s`, about `pivot`, that best fits pairs `(p, q, n)` in the least-squares
/// sense: `s(p) − q` along the normal `n` of the outline at `q` (point to line, which lets
/// outlines slide along each other and converges fast), plus a tenth of it in full (point to
/// point, which keeps a circle's turn defined). With `s(p) = to + [[a, −b], [b, a]] (p −
/// pivot)` both are linear in `(a, b, to)`: four normal equations.
fn fit(pairs: &[(Point, Point, Vec2)], pivot: Point) -> Option<Similarity> {
    const POINT_WEIGHT: f64 = 0.1;
    let mut m = [[0.0f64; 5]; 4];
    let mut add = |row: [f64; 4], rhs: f64, w: f64| {
        for i in 0..4 {
            for j in 0..4 {
                m[i][j] += w * row[i] * row[j];
            }
            m[i][4] += w * row[i] * rhs;
        }
    };
    for &(p, q, n) in pairs {
        let d = p - pivot;
        add(
            [d.x * n.x + d.y * n.y, d.x * n.y - d.y * n.x, n.x, n.y],
            q.x * n.x + q.y * n.y,
            1.0,
        );
        add([d.x, -d.y, 1.0, 0.0], q.x, POINT_WEIGHT);
        add([d.y, d.x, 0.0, 1.0], q.y, POINT_WEIGHT);
    }
    // Gaussian elimination with partial pivoting.
    for c in 0..4 {
        let r = (c..4).max_by(|&i, &j| m[i][c].abs().total_cmp(&m[j][c].abs()))?;
        m.swap(c, r);
        if m[c][c].abs() < 1e-300 {
            return None;
        }
        let pivot_row = m[c];
        for (r, row) in m.iter_mut().enumerate() {
            if r != c {
                let f = row[c] / pivot_row[c];
                for (x, p) in row.iter_mut().zip(pivot_row).skip(c) {
                    *x -= f * p;
                }
            }
        }
    }
    let x: Vec<f64> = (0..4).map(|i| m[i][4] / m[i][i]).collect();
    let scale = x[0].hypot(x[1]);
    (scale.is_finite() && scale > 0.0 && x[2].is_finite() && x[3].is_finite()).then(|| Similarity {
        pivot,
        to: Point::new(x[2], x[3]),
        angle: x[1].atan2(x[0]),
        scale,
    })
}

/// Iterative closest points, both ways: the points spread on `b`'s outline carried by the
/// similarity are paired with their nearest points on `a`'s, and `a`'s with the nearest on
/// `b`'s carried outline; the similarity that fits the pairs best ([`fit`], the farthest
/// sixth of the pairs left out, for what does not match) is the next guess, until it stops
/// moving or the pairs stop coming nearer.
fn icp(a: &Outline, b: &Outline, start: Similarity, size: f64) -> Similarity {
    let mut s = start;
    let mut last_mean = f64::INFINITY;
    for _ in 0..ICP_ROUNDS {
        let back = s.inverse();
        let (sin, cos) = s.angle.sin_cos();
        let turned = |n: Vec2| Vec2::new(cos * n.x - sin * n.y, sin * n.x + cos * n.y);
        let mut pairs: Vec<(f64, Point, Point, Vec2)> = Vec::new();
        for &p in &b.samples {
            let sp = s.apply(p);
            if let Some((q, n)) = a.nearest(sp) {
                pairs.push((q.distance(sp), p, q, n));
            }
        }
        for &q in &a.samples {
            if let Some((p, n)) = b.nearest(back.apply(q)) {
                pairs.push((q.distance(s.apply(p)), p, q, turned(n)));
            }
        }
        pairs.sort_by(|x, y| x.0.total_cmp(&y.0));
        pairs.truncate(pairs.len() - pairs.len() / 6);
        // Stalled: the pairs are as near as they get.
        let mean = pairs.iter().map(|p| p.0).sum::<f64>() / pairs.len().max(1) as f64;
        if mean > (1.0 - ICP_STALL) * last_mean {
            break;
        }
        last_mean = mean;
        let kept: Vec<(Point, Point, Vec2)> =
            pairs.into_iter().map(|(_, p, q, n)| (p, q, n)).collect();
        let Some(next) = fit(&kept, s.pivot) else {
            break;
        };
        let moved = (next.to - s.to).hypot() / size
            + (next.angle - s.angle).abs()
            + (next.scale / s.scale).ln().abs();
        s = next;
        if moved < ICP_TOLERANCE {
            break;
        }
    }
    s
}

/// At most this many rounds of [`icp`].
const ICP_ROUNDS: usize = 40;

/// [`icp`] stops when the similarity moves by less than this (turn in radians, plus log
/// scale, plus move over the size).
const ICP_TOLERANCE: f64 = 1e-6;

/// [`icp`] stops when a round brings the pairs nearer by less than this share.
const ICP_STALL: f64 = 1e-4;

/// Below this intersection over union, the outlines' fit is polished on the areas
/// (by a compass search): for shapes that are not exact copies, fitting outlines is not quite laying
/// areas best.
pub(crate) const POLISH_BELOW: f64 = 0.995;

/// Compass search on intersection over union from `start` (with its score): turn, log scale
/// and move, each tried both ways with the first `steps`; a step doubles (up to its first)
/// after a move and all halve after a round without one, until the turn's step is below
/// `min_turn`. Returns the result and the overlays it took.
fn polish(
    a: &Region,
    b: &Region,
    areas: (f64, f64),
    start: (Similarity, f64),
    mut steps: [f64; 4],
    min_turn: f64,
) -> ((Similarity, f64), usize) {
    let (mut best, mut score) = start;
    let first = steps;
    let mut overlays = 0;
    while steps[0] >= min_turn {
        let mut moved = false;
        for k in 0..4 {
            for sign in [1.0, -1.0] {
                let mut s = best;
                let d = sign * steps[k];
                match k {
                    0 => s.angle += d,
                    1 => s.scale *= d.exp(),
                    2 => s.to.x += d,
                    _ => s.to.y += d,
                }
                overlays += 1;
                let v = iou_of(a, b, areas, &s);
                if v > score {
                    (best, score, moved) = (s, v, true);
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
    ((best, score), overlays)
}

/// Points spread on each outline for [`icp`].
const ICP_SAMPLES: usize = 128;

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

/// The turns worth refining, scored on coarse outlines, and how many overlays that took: the
/// principal axes laid on each other (one way or the other) and, for shapes without a clear
/// axis, every step of the grid; the best few whose turns differ by more than half the grid's
/// step, and that score within [`SEED_MARGIN`] of the best.
fn seeds(a: &Region, b: &Region, ma: &Moments, mb: &Moments) -> (Vec<Similarity>, usize) {
    let (ca, cb) = (thinned(a, COARSE_VERTICES), thinned(b, COARSE_VERTICES));
    let coarse_areas = (region_area(&ca), region_area(&cb));
    let scale = (ma.area / mb.area).sqrt();
    let turn = |angle: f64| Similarity {
        pivot: mb.centroid,
        to: ma.centroid,
        angle: wrap(angle),
        scale,
    };
    // Shapes with a clear principal axis turn axis onto axis (one way or the other); others
    // try every 5° as well.
    let axial = ma.elongation() > AXIAL && mb.elongation() > AXIAL;
    let mut candidates: Vec<Similarity> = if axial {
        Vec::new()
    } else {
        (0..GRID)
            .map(|k| turn(2.0 * PI * k as f64 / GRID as f64))
            .collect()
    };
    if ma.elongation() > 0.05 && mb.elongation() > 0.05 {
        let axes = ma.axis() - mb.axis();
        candidates.extend([turn(axes), turn(axes + PI)]);
    }
    let evaluations = candidates.len();
    let mut scored: Vec<(Similarity, f64)> = candidates
        .into_iter()
        .map(|c| (c, iou_of(&ca, &cb, coarse_areas, &c)))
        .collect();
    scored.sort_by(|x, y| y.1.total_cmp(&x.1));
    let top = scored.first().map_or(0.0, |s| s.1);
    let mut seeds: Vec<Similarity> = Vec::new();
    for (c, score) in scored {
        if seeds.len() == REFINED || score < top - SEED_MARGIN {
            break;
        }
        if seeds
            .iter()
            .all(|s| wrap(s.angle - c.angle).abs() > PI / GRID as f64)
        {
            seeds.push(c);
        }
    }
    (seeds, evaluations)
}

fn align_with(a: &Region, b: &Region, ma: &Moments, mb: &Moments) -> Option<Alignment> {
    if ma.area <= 0.0 || mb.area <= 0.0 {
        return None;
    }
    let (seeds, mut evaluations) = seeds(a, b, ma, mb);
    let (fa, fb) = (thinned(a, FINE_VERTICES), thinned(b, FINE_VERTICES));
    let areas = (region_area(&fa), region_area(&fb));
    let (oa, ob) = (
        Outline::new(&fa, ICP_SAMPLES),
        Outline::new(&fb, ICP_SAMPLES),
    );
    let size = ma.area.sqrt();
    let mut refined: Vec<(Similarity, f64)> = seeds
        .into_iter()
        .map(|seed| {
            let mut s = icp(&oa, &ob, seed, size);
            s.angle = wrap(s.angle);
            evaluations += 1;
            (s, iou_of(&fa, &fb, areas, &s))
        })
        .collect();
    let best = refined.iter().map(|r| r.1).fold(0.0, f64::max);
    // Of the equally good, the smallest turn.
    refined.retain(|r| r.1 >= best - TIE);
    let mut winner = refined
        .into_iter()
        .min_by(|x, y| x.0.angle.abs().total_cmp(&y.0.angle.abs()))?;
    if winner.1 < POLISH_BELOW {
        let steps = [0.5f64.to_radians(), 0.005, 0.005 * size, 0.005 * size];
        let overlays;
        (winner, overlays) = polish(&fa, &fb, areas, winner, steps, 0.05f64.to_radians());
        evaluations += overlays;
    }
    let (mut onto_source, iou_aligned) = winner;
    onto_source.angle = wrap(onto_source.angle);
    let inter = crate::geometry::boolean::boolean_area(&fa, &fb, OverlayRule::Intersect);
    evaluations += 1;
    let iou_drawn = inter / (areas.0 + areas.1 - inter).max(f64::MIN_POSITIVE);
    Some(Alignment {
        onto_source,
        iou_drawn,
        iou_aligned,
        evaluations,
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
