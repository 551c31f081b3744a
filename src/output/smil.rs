//! The animated SVG: one `<path>` per output shape with SMIL `<animate>` keyframes.

use super::{number, path_data};
use crate::geometry::{lerp_rings, Ring};
use crate::input::Paint;
use crate::timeline::{key_times, Easing};
use crate::Morph;
use kurbo::Rect;
use rayon::prelude::*;
use svg::node::element::{Animate, Path};
use svg::Document;

/// How many times the animation plays.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Repeat {
    /// This many times, then the last frame stays.
    Count(f64),
    /// Forever.
    Indefinite,
}

/// Settings of the written animation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Animation {
    /// The keyframes placed for the motion, both ends included (≥ 2); adaptive placement
    /// adds at most as many again where a player's straight lines would cross an outline.
    /// See [`Placement`].
    pub keyframes: usize,
    /// Where the keyframes go.
    pub placement: Placement,
    /// Seconds from source to destination.
    pub duration: f64,
    /// How often it plays.
    pub repeat: Repeat,
    /// Wall time to morph time.
    pub easing: Easing,
    /// Decimals of written coordinates; `None`: every vertex within 1/10,000 of the drawing's
    /// diagonal ([`super::PRECISION`]), and more where rounding to that would make an
    /// outline cross itself (the decimals are raised until it does not).
    pub decimals: Option<usize>,
    /// Write every keyframe as cubic Béziers with one command structure (the same break
    /// vertices in every keyframe, corners kept) instead of the polyline, within the
    /// precision's bound of it:
    /// [`super::PRECISION`] of the drawing's diagonal, or what `decimals` rounds to where
    /// that is coarser.
    pub curves: bool,
}

/// Where the keyframes of an animation are placed in time.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Placement {
    /// Half of them evenly, the rest one by one where a player's straight line between two
    /// keyframes strays farthest from the morph (each at the middle of its interval), while
    /// it strays by more than the precision; where the morph jumps, two keyframes at one
    /// instant; then up to as many again where a straight line would still cross an outline
    /// or bare a core ([`keyframes`]).
    #[default]
    Adaptive,
    /// All of them evenly in wall-clock time.
    Even,
}

/// The most keyframes written by default.
pub const DEFAULT_KEYFRAMES: usize = 60;

impl Animation {
    /// What the command line writes by default: at most 60 keyframes placed adaptively over
    /// 2 seconds, played once, eased in and out, at the automatic precision.
    pub fn default_for(view_box: Rect) -> Animation {
        let _ = view_box;
        Animation {
            keyframes: DEFAULT_KEYFRAMES,
            placement: Placement::Adaptive,
            duration: 2.0,
            repeat: Repeat::Count(1.0),
            easing: Easing::EaseInOut,
            decimals: None,
            curves: false,
        }
    }
}

fn colour(p: Paint) -> String {
    format!("#{:02x}{:02x}{:02x}", p.rgb[0], p.rgb[1], p.rgb[2])
}

fn mix(a: Paint, b: Paint, t: f64) -> Paint {
    let m = |x: u8, y: u8| {
        (x as f64 + (y as f64 - x as f64) * t)
            .round()
            .clamp(0.0, 255.0) as u8
    };
    Paint {
        rgb: [
            m(a.rgb[0], b.rgb[0]),
            m(a.rgb[1], b.rgb[1]),
            m(a.rgb[2], b.rgb[2]),
        ],
        opacity: a.opacity + (b.opacity - a.opacity) * t,
    }
}

/// The fill at morph time `t` between the two documents' paints.
pub(crate) fn fill_at(a: Paint, b: Paint, t: f64) -> Paint {
    mix(a, b, t)
}

fn animate(attr: &str, values: Vec<String>, times: &str, anim: &Animation) -> Animate {
    let repeat = match anim.repeat {
        Repeat::Count(n) => number(n, 3),
        Repeat::Indefinite => "indefinite".into(),
    };
    Animate::new()
        .set("attributeName", attr)
        .set("dur", format!("{}s", number(anim.duration, 3)))
        .set("repeatCount", repeat)
        .set("fill", "freeze")
        .set("calcMode", "linear")
        .set("keyTimes", times)
        .set("values", values.join(";"))
}

/// One morph and its paints at t = 0 and t = 1: a `<path>` of the output.
pub type Layer<'a> = (&'a Morph, (Paint, Paint));

/// Writes the animated SVG document of a morph.
pub fn animated_svg(
    morph: &Morph,
    view_box: Rect,
    fills: (Paint, Paint),
    anim: &Animation,
) -> String {
    animated_svg_layers(&[(morph, fills)], view_box, anim)
}

/// The keyframes of an animation as they are written: placed as the animation asks
/// ([`keyframes`]), with the decimals they are written at.
pub(crate) struct Written {
    /// The keyframes.
    pub keys: Keyframes,
    /// How far a fitted curve may stray from the polyline, when keyframes are written as
    /// curves.
    pub curves: Option<f64>,
    /// Decimals of written coordinates: the animation's, or the drawing's default made safe
    /// ([`safe_decimals`]).
    pub decimals: usize,
}

impl Written {
    /// Places the keyframes of `layers` and chooses their decimals.
    pub(crate) fn new(layers: &[Layer], view_box: Rect, anim: &Animation) -> Written {
        let morphs: Vec<&Morph> = layers.iter().map(|l| l.0).collect();
        let keys = keyframes(&morphs, view_box, anim);
        let decimals = anim
            .decimals
            .unwrap_or_else(|| safe_decimals(&keys.frames, super::decimals_for(view_box)));
        let diag = view_box.width().hypot(view_box.height());
        // The precision's bound: what the drawing's diagonal allows, or what the decimals asked
        // for round to where that is coarser.
        let curves = anim
            .curves
            .then_some((super::PRECISION * diag).max(super::rounding_error(decimals)));
        Written {
            keys,
            curves,
            decimals,
        }
    }

    /// The path data of layer `layer` at every keyframe (on all cores).
    pub(crate) fn path_data(&self, layer: usize) -> Vec<String> {
        let Some(tol) = self.curves else {
            return self
                .keys
                .frames
                .par_iter()
                .map(|f| path_data(&f[layer], self.decimals))
                .collect();
        };
        let rings = self.keys.frames[0][layer].len();
        let fitted: Vec<super::curves::Fitted> = (0..rings)
            .into_par_iter()
            .map(|r| {
                let frames: Vec<&Ring> = self.keys.frames.iter().map(|f| &f[layer][r]).collect();
                let fitted = super::curves::fit_ring(&frames, tol);
                let n = frames[0].len();
                if fitted.breaks.len() < n
                    && super::curves_are_shorter(&frames, &fitted, self.decimals)
                {
                    fitted
                } else {
                    super::curves::Fitted::polyline(n, frames.len())
                }
            })
            .collect();
        (0..self.keys.frames.len())
            .into_par_iter()
            .map(|k| super::curve_data(&self.keys.frames[k][layer], &fitted, k, self.decimals))
            .collect()
    }
}

/// Writes the animated SVG document of several morphs, one `<path>` each, in order.
pub fn animated_svg_layers(layers: &[Layer], view_box: Rect, anim: &Animation) -> String {
    let written = Written::new(layers, view_box, anim);
    let keys = &written.keys;
    let ts: Vec<f64> = keys.times.iter().map(|&x| anim.easing.apply(x)).collect();
    let key_times = keys
        .times
        .iter()
        .map(|&x| number(x, KEY_TIME_DECIMALS))
        .collect::<Vec<_>>()
        .join(";");
    let mut doc = document(view_box);
    for (i, &(_, fills)) in layers.iter().enumerate() {
        let ds = written.path_data(i);
        let first = ds[0].clone();
        let mut path = Path::new()
            .set("d", first)
            .set("fill", colour(fills.0))
            .set("fill-rule", "nonzero")
            .add(animate("d", ds, &key_times, anim));
        if fills.0.opacity != 1.0 || fills.1.opacity != 1.0 {
            path = path.set("fill-opacity", number(fills.0.opacity, 3));
        }
        if fills.0.rgb != fills.1.rgb {
            let cs = ts
                .iter()
                .map(|&t| colour(fill_at(fills.0, fills.1, t)))
                .collect();
            path = path.add(animate("fill", cs, &key_times, anim));
        }
        if fills.0.opacity != fills.1.opacity {
            let os = ts
                .iter()
                .map(|&t| number(fill_at(fills.0, fills.1, t).opacity, 3))
                .collect();
            path = path.add(animate("fill-opacity", os, &key_times, anim));
        }
        doc = doc.add(path);
    }
    doc.to_string()
}

/// Decimals of written key times: adaptive keyframes halve intervals of the even ones.
const KEY_TIME_DECIMALS: usize = 6;

/// The keyframes of an animation: wall-clock instants and, at each, the rings of every layer.
pub struct Keyframes {
    /// Wall-clock instants from 0 to 1, increasing.
    pub times: Vec<f64>,
    /// The rings of every morph at each instant (at morph time `easing(x)`).
    pub frames: Vec<Vec<Vec<Ring>>>,
}

/// Places the keyframes of `morphs` as `anim` asks ([`Placement`]).
///
/// Adaptive placement starts from ⌈n/2⌉ even keyframes. A player moves every vertex in a
/// straight line between two keyframes; half way through each interval that line is
/// compared with the morph, and the interval that strays farthest (the
/// largest distance of a vertex from its place) gets a keyframe at its middle, until `n`
/// keyframes are placed or no interval strays by more than the rounding error of the
/// precision. Where paths bend (round the core, along a curled part) that is where the
/// straight lines would cut across the core. Once `n` are placed, up to `n` more go to
/// intervals whose straight line crosses an outline where the morph does not (a front
/// sliding along a bent neighbour cuts its corners), or half way covers less of a core than
/// the morph does by 0.3 % of it, farthest straying first. One shorter
/// than a display frame at 60 frames a second that still crosses becomes a step (two
/// keyframes at its middle, copies of its ends), which a player shows as at most one frame
/// of the one and then the other.
pub fn keyframes(morphs: &[&Morph], view_box: Rect, anim: &Animation) -> Keyframes {
    let n = anim.keyframes.max(2);
    let at = |x: f64| -> Frame {
        let t = anim.easing.apply(x);
        morphs.iter().map(|m| m.rings_at(t)).collect()
    };
    let even = match anim.placement {
        Placement::Even => n,
        Placement::Adaptive => n.div_ceil(2).max(2),
    };
    let times = key_times(even);
    let frames: Vec<Frame> = times.par_iter().map(|&x| at(x)).collect();
    if even >= n {
        return Keyframes { times, frames };
    }
    let decimals = anim
        .decimals
        .unwrap_or_else(|| super::decimals_for(view_box));
    let cores = Cores::of(morphs, anim.easing);
    let mut placer = Adaptive {
        at: &at,
        tol: super::rounding_error(decimals),
        pts: times.into_iter().zip(frames).collect(),
        cores: None,
    };
    let mut intervals: Vec<Interval> = (0..placer.pts.len() - 1)
        .collect::<Vec<_>>()
        .par_iter()
        .map(|&i| placer.interval(placer.pts[i].0, placer.pts[i + 1].0, i, i + 1))
        .collect();
    // Past `n`, up to as many again go only where a straight line would cross.
    let cap = 2 * n;
    while placer.pts.len() < cap {
        let open = placer.pts.len() < n;
        if !open && placer.cores.is_none() {
            // Past the budget, intervals whose straight line bares the core are found too.
            placer.cores = Some(&cores);
            intervals.par_iter_mut().for_each(|iv| {
                iv.bares = placer.bares(iv);
            });
        }
        let Some((worst, _)) = intervals
            .iter()
            .enumerate()
            .filter(|(_, iv)| {
                iv.stray > placer.tol
                    && iv.x1 - iv.x0 > MIN_INTERVAL
                    && (open || iv.crosses || iv.bares)
            })
            .max_by(|a, b| a.1.stray.total_cmp(&b.1.stray))
        else {
            break;
        };
        let iv = intervals.swap_remove(worst);
        // A player at 60 frames a second shows at most one frame of an interval shorter than
        // a frame: where its straight line would still cross, the animation steps there
        // instead (holds the first keyframe, then shows the second), which no one sees as
        // motion and which never crosses.
        let most = if iv.crosses || iv.bares { cap } else { n };
        if iv.crosses && (iv.x1 - iv.x0) * anim.duration < DISPLAY_FRAME {
            if placer.pts.len() + 2 > most {
                break;
            }
            placer.step(&iv);
            continue;
        }
        let halves = placer.split(iv, most);
        intervals.extend(halves);
    }
    // Stable: of two keyframes at one instant (a jump), the one before the jump stays first.
    let mut pts = placer.pts;
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (times, frames) = pts.into_iter().unzip();
    Keyframes { times, frames }
}

/// An interval between two keyframes of adaptive placement: its ends (instants, and indices
/// into the keyframes), the morph at its middle, and how far the straight line strays from
/// the morph there.
struct Interval {
    x0: f64,
    x1: f64,
    f0: usize,
    f1: usize,
    mid: Frame,
    stray: f64,
    crosses: bool,
    /// Whether the straight line half way covers less of a core than the morph does
    /// ([`BARE_SHARE`]); found only once the budget is placed.
    bares: bool,
}

/// A straight line between keyframes that covers this share of a core less than the morph
/// does half way bares it: such an interval gets keyframes past the budget.
const BARE_SHARE: f64 = 0.003;

/// The core of every layer (after its motion is undone), with its area, and the easing that
/// turns wall time into morph time: what a frame is checked against for a bare core.
struct Cores<'a> {
    morphs: &'a [&'a Morph],
    areas: Vec<f64>,
    easing: Easing,
}

impl<'a> Cores<'a> {
    fn of(morphs: &'a [&'a Morph], easing: Easing) -> Cores<'a> {
        let areas = morphs
            .iter()
            .map(|m| crate::geometry::region_area(&m.overlap.core))
            .collect();
        Cores {
            morphs,
            areas,
            easing,
        }
    }

    /// The share of its core layer `layer`'s `rings`, shown at wall time `x`, cover (1 for a
    /// layer without a core).
    fn covered(&self, layer: usize, x: f64, rings: &[Ring]) -> f64 {
        use i_overlay::core::overlay_rule::OverlayRule;
        let (m, area) = (self.morphs[layer], self.areas[layer]);
        if area <= 0.0 {
            return 1.0;
        }
        let region: crate::geometry::Region = rings.iter().map(|r| vec![r.clone()]).collect();
        let here = m.unmoved(self.easing.apply(x), &region);
        crate::geometry::boolean_area(&here, &m.overlap.core, OverlayRule::Intersect) / area
    }
}

/// About the area between two outlines with vertices in one-to-one correspondence: each edge
/// sweeps its mean length times the mean distance its ends lie apart.
fn between(a: &[Ring], b: &[Ring]) -> f64 {
    let mut sum = 0.0;
    for (ra, rb) in a.iter().zip(b) {
        let n = ra.len().min(rb.len());
        for i in 0..n {
            let j = (i + 1) % n;
            let apart = 0.5 * (ra[i].distance(rb[i]) + ra[j].distance(rb[j]));
            sum += apart * 0.5 * (ra[i].distance(ra[j]) + rb[i].distance(rb[j]));
        }
    }
    sum
}

/// Adaptive placement under way: the morph at an instant, the rounding error, the
/// keyframes placed so far (in the order placed), and the cores once lines are checked for
/// baring them.
struct Adaptive<'a, F> {
    at: &'a F,
    tol: f64,
    pts: Vec<(f64, Frame)>,
    cores: Option<&'a Cores<'a>>,
}

impl<F: Fn(f64) -> Frame + Sync> Adaptive<'_, F> {
    /// The interval from keyframe `f0` at `x0` to keyframe `f1` at `x1`, measured.
    fn interval(&self, x0: f64, x1: f64, f0: usize, f1: usize) -> Interval {
        let mid = (self.at)(0.5 * (x0 + x1));
        let (a, b) = (&self.pts[f0].1, &self.pts[f1].1);
        let stray = stray(a, b, 0.5, &mid);
        // A straight line that crosses an outline where the morph does not (a front sliding
        // along a bent neighbour cuts its corners) gets keyframes past the budget.
        let crosses = stray > self.tol && played_crosses(a, b, &mid, self.tol);
        let mut iv = Interval {
            x0,
            x1,
            f0,
            f1,
            mid,
            stray,
            crosses,
            bares: false,
        };
        iv.bares = self.bares(&iv);
        iv
    }

    /// Whether the straight line of `iv` half way covers a core less than the morph does by
    /// more than [`BARE_SHARE`] (false before the cores are checked).
    fn bares(&self, iv: &Interval) -> bool {
        let Some(cores) = self.cores else {
            return false;
        };
        // A line that crosses gets keyframes past the budget already.
        if iv.stray <= self.tol || iv.crosses {
            return false;
        }
        let (a, b) = (&self.pts[iv.f0].1, &self.pts[iv.f1].1);
        let xm = 0.5 * (iv.x0 + iv.x1);
        (0..a.len()).any(|layer| {
            let line = lerp_rings(&a[layer], &b[layer], 0.5);
            let mid = &iv.mid[layer];
            // The line can uncover no more of the core than lies between it and the morph.
            if between(&line, mid) < BARE_SHARE * cores.areas[layer] {
                return false;
            }
            let played = cores.covered(layer, xm, &line);
            played < 1.0 - BARE_SHARE
                && played < cores.covered(layer, xm, mid).min(1.0) - BARE_SHARE
        })
    }

    /// Makes `iv` a step: two keyframes at its middle, the first a copy of its first
    /// keyframe, the second of its last, so that a player holds one and then the other.
    fn step(&mut self, iv: &Interval) {
        let xm = 0.5 * (iv.x0 + iv.x1);
        let (before, after) = (self.pts[iv.f0].1.clone(), self.pts[iv.f1].1.clone());
        self.pts.push((xm, before));
        self.pts.push((xm, after));
    }

    /// Places a keyframe in the middle of `iv` (and two at a jump in either half, while fewer
    /// than `n` are placed): the intervals it leaves.
    fn split(&mut self, iv: Interval, n: usize) -> Vec<Interval> {
        let xm = 0.5 * (iv.x0 + iv.x1);
        self.pts.push((xm, iv.mid));
        let fm = self.pts.len() - 1;
        let (a, b) = rayon::join(
            || self.interval(iv.x0, xm, iv.f0, fm),
            || self.interval(xm, iv.x1, fm, iv.f1),
        );
        // A smooth motion strays a quarter as far over half the time; one that strays as far
        // over either half as over the whole may jump (a vertex that leaps, where the morph
        // mends a fold): a jump gets two keyframes at one instant, so that no straight line
        // is drawn across it.
        let mut kept = Vec::with_capacity(3);
        for h in [a, b] {
            if h.stray > JUMP_SHARE * iv.stray && self.pts.len() + 2 <= n {
                let ends = (&self.pts[h.f0].1, &self.pts[h.f1].1);
                if let Some((xj, before, after)) = find_jump(self.at, (h.x0, h.x1), ends, self.tol)
                {
                    self.pts.push((xj, before));
                    self.pts.push((xj, after));
                    let (fb, fa) = (self.pts.len() - 2, self.pts.len() - 1);
                    let (l, r) = rayon::join(
                        || self.interval(h.x0, xj, h.f0, fb),
                        || self.interval(xj, h.x1, fa, h.f1),
                    );
                    kept.push(l);
                    kept.push(r);
                    continue;
                }
            }
            kept.push(h);
        }
        kept
    }
}

/// Whether the straight line from keyframe `a` to keyframe `b`, half way, a quarter or three
/// quarters of the way (a player samples an interval at many instants), crosses itself more
/// often than the morph `m` does half way, counting only crossings deeper than `depth` (an X
/// shallower than rounding is not one).
fn played_crosses(a: &[Vec<Ring>], b: &[Vec<Ring>], m: &[Vec<Ring>], depth: f64) -> bool {
    use crate::geometry::{crossing_depth, crossing_pairs};
    let deep = |rings: &[Ring]| {
        crossing_pairs(rings)
            .iter()
            .filter(|(e, f)| crossing_depth(rings, e, f) > depth)
            .count()
    };
    a.iter().zip(b).zip(m).any(|((la, lb), lm)| {
        // The morph's own crossings are counted only where a line has some (most have none).
        let mut own = None;
        [0.5, 0.25, 0.75].iter().any(|&s| {
            let here = deep(&lerp_rings(la, lb, s));
            here > 0 && here > *own.get_or_insert_with(|| deep(lm))
        })
    })
}

/// The shortest keyframe interval adaptive placement halves (key times are written with six
/// decimals).
const MIN_INTERVAL: f64 = 1e-5;

/// Seconds a player at 60 frames a second shows one frame: a keyframe interval shorter than
/// this whose straight line crosses becomes a step.
const DISPLAY_FRAME: f64 = 1.0 / 60.0;

/// The rings of every layer at one instant.
type Frame = Vec<Vec<Ring>>;

/// A half interval that strays more than this share of its whole is searched for a jump.
const JUMP_SHARE: f64 = 0.45;

/// Bisection steps of a jump search: the instant is found to 2^−24 of the interval (key times
/// are written to 10^−6).
const JUMP_STEPS: usize = 24;

/// Where the morph `at` jumps inside [x0, x1], whose keyframes are `f0` and `f1`: the instant,
/// and the frames just before and just after it. The interval is halved towards the half
/// whose ends lie farther apart (the largest distance a vertex moves between them) until it
/// is 2^−24 as wide; if the frames on either side still lie more than `tol` apart, that is a
/// jump. Once the ends lie within `tol` there is none: the search stops.
fn find_jump(
    at: &(impl Fn(f64) -> Vec<Vec<Ring>> + Sync),
    (x0, x1): (f64, f64),
    (f0, f1): (&Frame, &Frame),
    tol: f64,
) -> Option<(f64, Frame, Frame)> {
    let (mut lo, mut hi) = (x0, x1);
    let (mut flo, mut fhi) = (f0.clone(), f1.clone());
    // Each halving needs the morph at the middle, one after the other: the middle of the
    // half the last step kept is worked out beside it, on the other core, and is the next
    // middle whenever the jump lies on the same side again.
    let mut ahead: Option<(f64, Frame)> = None;
    let mut kept_low = true;
    for step in 0..JUMP_STEPS {
        // Ends already within the tolerance hold no jump worth two keyframes.
        if apart(&flo, &fhi) <= tol {
            return None;
        }
        let mid = 0.5 * (lo + hi);
        let fm = match ahead.take() {
            Some((x, f)) if x == mid => f,
            _ if step + 1 < JUMP_STEPS => {
                let next = if kept_low {
                    0.5 * (lo + mid)
                } else {
                    0.5 * (mid + hi)
                };
                let (fm, fnext) = rayon::join(|| at(mid), || at(next));
                ahead = Some((next, fnext));
                fm
            }
            _ => at(mid),
        };
        kept_low = apart(&flo, &fm) >= apart(&fm, &fhi);
        if kept_low {
            (hi, fhi) = (mid, fm);
        } else {
            (lo, flo) = (mid, fm);
        }
    }
    (apart(&flo, &fhi) > tol).then_some((0.5 * (lo + hi), flo, fhi))
}

/// The largest distance a vertex lies apart in frames `a` and `b`.
fn apart(a: &[Vec<Ring>], b: &[Vec<Ring>]) -> f64 {
    let pairs = a.iter().zip(b).flat_map(|(la, lb)| la.iter().zip(lb));
    pairs
        .flat_map(|(ra, rb)| ra.iter().zip(rb).map(|(p, q)| p.distance(*q)))
        .fold(0.0, f64::max)
}

/// How far the straight line from keyframe `a` to keyframe `b`, a share `s` of the way,
/// lies from the morph `m` there: the largest distance of a vertex from its place.
fn stray(a: &[Vec<Ring>], b: &[Vec<Ring>], s: f64, m: &[Vec<Ring>]) -> f64 {
    let mut worst: f64 = 0.0;
    for ((la, lb), lm) in a.iter().zip(b).zip(m) {
        for ((ra, rb), rm) in la.iter().zip(lb).zip(lm) {
            for ((&p, &q), &r) in ra.iter().zip(rb).zip(rm) {
                worst = worst.max(p.lerp(q, s).distance(r));
            }
        }
    }
    worst
}

/// The most decimals [`safe_decimals`] adds.
const MAX_EXTRA_DECIMALS: usize = 2;

/// `decimals`, or more where rounding to it makes an outline of a keyframe cross itself more
/// often than the morph's does (nearly touching fronts, slits), up to two more.
pub(crate) fn safe_decimals(frames: &[Vec<Vec<Ring>>], decimals: usize) -> usize {
    use crate::geometry::polygon::crossings;
    let base: Vec<Vec<usize>> = frames
        .par_iter()
        .map(|f| f.iter().map(|rings| crossings(rings)).collect())
        .collect();
    let mut d = decimals;
    while d < (decimals + MAX_EXTRA_DECIMALS).min(super::MAX_DECIMALS) {
        let worse = frames.par_iter().zip(&base).any(|(f, counts)| {
            f.iter()
                .zip(counts)
                .any(|(rings, &c)| crossings(&super::round_rings(rings, d)) > c)
        });
        if !worse {
            break;
        }
        d += 1;
    }
    d
}

/// A static SVG of the morph at morph time `t` (what a frame shows).
pub fn static_svg(
    morph: &Morph,
    view_box: Rect,
    fills: (Paint, Paint),
    t: f64,
    decimals: usize,
) -> String {
    static_svg_layers(&[(morph, fills)], view_box, t, decimals)
}

/// A static SVG of several morphs at morph time `t`.
pub fn static_svg_layers(layers: &[Layer], view_box: Rect, t: f64, decimals: usize) -> String {
    let mut doc = document(view_box);
    for &(morph, fills) in layers {
        let p = fill_at(fills.0, fills.1, t);
        let path = Path::new()
            .set("d", path_data(&morph.rings_at(t), decimals))
            .set("fill", colour(p))
            .set("fill-opacity", number(p.opacity, 3))
            .set("fill-rule", "nonzero");
        doc = doc.add(path);
    }
    doc.to_string()
}

fn document(vb: Rect) -> Document {
    Document::new()
        .set("viewBox", super::view_box_attr(vb))
        .set("width", number(vb.width(), 4))
        .set("height", number(vb.height(), 4))
}
