//! Choosing a method per part (the paper's conclusion asks for it).
//!
//! `auto` builds every candidate for a part — Depth (a front at one depth inside the part),
//! Perimeter with taut and with boundary paths, Projection in the variant of the paper's side
//! test, and Midpoint — and keeps the one with the lowest [`score`]: the part's moving
//! stretch (what is drawn of it, its hairline crossings untangled as the morph's frames are)
//! is sampled at ten instants and where Perimeter's front passes v_I, and each crossing counts
//! one, while the largest share of the part's area that the outline leaves (a bite into the
//! core or a bulge out of A ∪ B) and the largest step backwards of its growth, measured at
//! forty more instants between the ten as well, count ten times their size. Ties go to the
//! earlier candidate in that order, so the choice is deterministic. The winner's growth is
//! then looked at 400 times, on the area its outline encloses alone; where it steps back
//! between the instants scored, every candidate is built and charged its own step back.
//! Where Depth wins but folds over itself, Depth with each vertex timed by the depth of the
//! points it passes takes its place if it folds less and scores no worse
//! ([`by_level_where_length_folds`]).

use super::{depth, midpoint, perimeter, projection, Method, PartPaths, PathShape, Used};
use crate::chains::{Part, PartKind};
use crate::distance::{part_ring, Matching};
use crate::geometry::boolean::{boolean_areas, fold_area};
use crate::geometry::polygon::{chain_length, open_crossings_up_to, signed_area};
use crate::geometry::untangle::{untangle, UNTANGLE_REACH};
use crate::geometry::Point;
use i_overlay::core::overlay_rule::OverlayRule;
use std::cell::RefCell;
use std::rc::Rc;

/// Why a part got its paths.
#[derive(Clone, Debug)]
pub struct Choice {
    /// The rule used.
    pub used: Used,
    /// Each candidate considered, with its score (lower is better).
    pub scores: Vec<(Used, f64)>,
    /// Candidates not built at all, because one before them scored within `TIE` (10⁻⁹) of 0 and no
    /// later one could beat it.
    pub untried: usize,
    /// Area of the part.
    pub area: f64,
    /// The deepest level of the part: the largest distance inside it from C_out to C_in.
    pub depth: f64,
}

/// Builds a part's paths by `method` (Perimeter paths by `shape`) on its matching `mm` (step 4,
/// see [`Matching`]).
pub(crate) fn build(
    part: &Part,
    mm: &Matching,
    method: Method,
    shape: PathShape,
) -> (PartPaths, Choice) {
    let depth = mm.levels.iter().fold(0.0f64, |m, l| m.max(l.abs()));
    let area = signed_area(&part_ring(part)).abs();
    let level: Rc<RefCell<Option<Vec<Option<depth::Knots>>>>> = Rc::default();
    let candidates = candidates(part, mm, method, shape, &level);
    let instants = score_instants(&mm.levels);
    let scored =
        method == Method::Auto || (method == Method::Perimeter && shape == PathShape::Auto);
    // Every candidate built, with its score, in order; those left unbuilt by a perfect score.
    let mut built: Vec<(f64, PartPaths)> = Vec::new();
    let mut unbuilt = Vec::new();
    let mut best_score = f64::INFINITY;
    for make in candidates {
        // Scores are never negative and a later candidate must win by more than `TIE`: once
        // one scores within `TIE` of 0, the rest cannot change the choice.
        if scored && best_score <= TIE {
            unbuilt.push(make);
            continue;
        }
        // (Taut paths over their budget are no candidate, nor paths whose ends do not trace
        // the part: Projection on a part its base line does not see whole.)
        let Some(p) = make().filter(|p| ends_trace_the_part(p, part, area)) else {
            continue;
        };
        let s = if scored {
            score_at(&p, part, best_score, &instants)
        } else {
            f64::NAN
        };
        if s < best_score - TIE || built.is_empty() {
            best_score = best_score.min(s);
        }
        built.push((s, p));
    }
    if scored {
        by_level_where_length_folds(&mut built, level.borrow_mut().take(), part, &instants);
    }
    let mut untried = unbuilt.len();
    // A step back of the winner's growth between the instants scored (a front that doubles
    // back for a few thousandths of the morph) is looked for at many more instants, on the
    // area its outline encloses alone; where there is one, every candidate is built and
    // charged its own, ten times its size, as the scored step back is.
    let winner = pick(&built);
    if scored && winner.is_some_and(|w| fine_step_back(&built[w].1, part) > FINE_STEP_BACK) {
        for make in unbuilt {
            if let Some(p) = make().filter(|p| ends_trace_the_part(p, part, area)) {
                built.push((f64::INFINITY, p));
            }
        }
        untried = 0;
        // Scores cut short at the bound of their time are lower bounds: scored in full here.
        for (s, p) in built.iter_mut() {
            *s = score_at(p, part, f64::INFINITY, &instants) + 10.0 * fine_step_back(p, part);
        }
    }
    let scores: Vec<(Used, f64)> = built.iter().map(|(s, p)| (p.used, *s)).collect();
    let paths = match pick(&built) {
        Some(i) => built.swap_remove(i).1,
        // Boundary paths run along the part's own outline: their ends are exact.
        None => perimeter::boundary_paths(part, mm),
    };
    let choice = Choice {
        used: paths.used,
        scores,
        untried,
        area,
        depth,
    };
    (paths, choice)
}

/// A candidate's paths, built on demand (`None` where it has none for the part).
type Candidate<'a> = Box<dyn Fn() -> Option<PartPaths> + 'a>;

/// The candidates `method` (Perimeter paths by `shape`) tries for a part, in order.
fn candidates<'a>(
    part: &'a Part,
    mm: &'a Matching,
    method: Method,
    shape: PathShape,
    level: &Rc<RefCell<Option<Vec<Option<depth::Knots>>>>>,
) -> Vec<Candidate<'a>> {
    match method {
        Method::Perimeter => match shape {
            PathShape::Auto => vec![
                Box::new(|| perimeter::taut_paths(part, mm)),
                Box::new(|| Some(perimeter::boundary_paths(part, mm))),
            ],
            PathShape::Taut => vec![Box::new(|| {
                perimeter::taut_paths(part, mm)
                    .or_else(|| Some(perimeter::boundary_paths(part, mm)))
            })],
            PathShape::Boundary => vec![Box::new(|| Some(perimeter::boundary_paths(part, mm)))],
        },
        Method::Midpoint => vec![Box::new(|| Some(midpoint::midpoint_on(part, mm)))],
        Method::Depth => vec![Box::new(|| depth::depth(part, same_ring(mm, part)))],
        Method::Projection => vec![Box::new(|| {
            Some(projection(part, projection::side_test(part)))
        })],
        Method::Auto => {
            // Depth timed by length; timed by the depth it passes kept aside from the same
            // build, for where the first folds ([`by_level_where_length_folds`]).
            let keep = Rc::clone(level);
            vec![
                Box::new(move || {
                    let (by_length, by_level) = depth::depth_both(part, same_ring(mm, part))
                        .map_or((None, None), |(l, d)| (Some(l), d));
                    *keep.borrow_mut() = by_level;
                    by_length
                }),
                Box::new(|| perimeter::taut_paths(part, mm)),
                Box::new(|| Some(perimeter::boundary_paths(part, mm))),
                Box::new(|| Some(projection(part, projection::side_test(part)))),
                Box::new(|| Some(midpoint::midpoint_on(part, mm))),
            ]
        }
    }
}

/// The morph time at which a part has made progress `u`: an absorbed part sinks as the morph
/// goes, a grown one grows out of the core, its paths run from C_out at t = 1 back to C_in.
fn time_at(kind: PartKind, u: f64) -> f64 {
    match kind {
        PartKind::Absorbed => u,
        PartKind::Grown => 1.0 - u,
    }
}

/// C_in's inner vertices from its end back to its start: what closes the moving stretch into
/// the outline of what is left of the part ([`left_at`]).
fn c_in_back(part: &Part) -> Vec<Point> {
    part.c_in[1..part.c_in.len() - 1]
        .iter()
        .rev()
        .copied()
        .collect()
}

/// The outline of what is left of the part at progress `u`: its moving stretch, closed back
/// along C_in (`back`, from [`c_in_back`]).
fn left_at(paths: &PartPaths, back: &[Point], u: f64) -> Vec<Point> {
    let mut ring = paths.section_at(time_at(paths.kind, u));
    ring.extend(back);
    ring
}

/// Fold, as a share of the part's area, above which Depth timed by length gives way to Depth
/// timed by the depth it passes where that folds less.
const FOLDS: f64 = 1e-3;

/// The largest fold of the area enclosed by the part's moving stretch and C_in (as a share of
/// the part's area) at the instants whose crossings count.
fn part_fold(paths: &PartPaths, part: &Part, instants: &[(f64, bool)]) -> f64 {
    let back = c_in_back(part);
    let area = signed_area(&part_ring(part)).abs().max(1e-300);
    instants
        .iter()
        .filter(|&&(_, counted)| counted)
        .map(|&(u, _)| fold_area(&[left_at(paths, &back, u)]) / area)
        .fold(0.0, f64::max)
}

/// Where Depth timed by length wins but folds over itself by more than [`FOLDS`] (a vertex
/// whose path hugs a hole or a bend passes its corner before the front does, through the
/// vertices still waiting there), and Depth timed by the depth it passes (its knots
/// `by_level`, from the same build) folds less and scores no worse: the latter, in its place. Timing by the depth passed is not
/// taken everywhere: a part whose deepest points lie far from the rest keeps more outline so
/// timed (a square sinking into a dot at its middle stays whole, then rounds), and its timing
/// parts from that of the parts beside it (notches where a grown part meets an absorbed one).
fn by_level_where_length_folds(
    built: &mut [(f64, PartPaths)],
    by_level: Option<Vec<Option<depth::Knots>>>,
    part: &Part,
    instants: &[(f64, bool)],
) {
    let (Some(w), Some(by_level)) = (pick(built), by_level) else {
        return;
    };
    if built[w].1.used != Used::Depth {
        return;
    }
    let folds = part_fold(&built[w].1, part, instants);
    if folds <= FOLDS {
        return;
    }
    let by_level = depth::retimed(&built[w].1, &by_level);
    if part_fold(&by_level, part, instants) >= folds {
        return;
    }
    let s = score_at(&by_level, part, f64::INFINITY, instants);
    if s <= built[w].0 + TIE {
        built[w] = (s, by_level);
    }
}

/// The candidate with the lowest score (an earlier one keeps a tie within [`TIE`]; unscored
/// candidates, NaN, go to the first).
fn pick(built: &[(f64, PartPaths)]) -> Option<usize> {
    let mut best: Option<(f64, usize)> = None;
    for (i, (s, _)) in built.iter().enumerate() {
        if best.is_none_or(|(b, _)| *s < b - TIE) {
            best = Some((*s, i));
        }
    }
    best.map(|(_, i)| i)
}

/// Instants of the part's progress at which [`fine_step_back`] measures the enclosed area.
const FINE_INSTANTS: usize = 400;

/// A step back (as a share of the part's area) above which the winner is looked at again.
const FINE_STEP_BACK: f64 = 1e-3;

/// The largest step back of the area enclosed by the part's moving stretch and C_in (as a share
/// of the part's area), at [`FINE_INSTANTS`] instants of its progress: the part still there
/// should only shrink as it sinks (and only grow as it grows).
fn fine_step_back(paths: &PartPaths, part: &Part) -> f64 {
    let back = c_in_back(part);
    let enclosed = |u: f64| signed_area(&left_at(paths, &back, u));
    let full = enclosed(0.0);
    if full == 0.0 {
        return 0.0;
    }
    let mut worst = 0.0f64;
    let mut last = 1.0;
    for k in 1..=FINE_INSTANTS {
        let left = enclosed(k as f64 / FINE_INSTANTS as f64) / full;
        worst = worst.max(left - last);
        last = left;
    }
    worst
}

/// The matching's triangulation where its ring is the part's own (no extra starts).
fn same_ring<'a>(
    mm: &'a crate::distance::Matching,
    part: &Part,
) -> Option<&'a crate::geometry::geodesic::Triangulation> {
    (mm.ring.len() + 2 == part.c_out.len() + part.c_in.len())
        .then_some(())
        .and(mm.tri.as_deref())
}

/// How much lower a later candidate's score must be to win: closer scores are a tie, and the
/// earlier candidate keeps it.
const TIE: f64 = 1e-9;

/// Share of a part's area by which its paths' ends may miss its outline (rounding).
const END_SLACK: f64 = 1e-4;

/// Whether the part's stretch traces C_out at progress 0 and C_in at progress 1: the area
/// between each end stretch and its chain is within [`END_SLACK`] of the part's `area`.
fn ends_trace_the_part(paths: &PartPaths, part: &Part, area: f64) -> bool {
    [(0.0, &part.c_out), (1.0, &part.c_in)]
        .iter()
        .all(|&(u, chain)| {
            let mut ring = chain.clone();
            ring.extend(
                paths
                    .section_at(time_at(paths.kind, u))
                    .iter()
                    .rev()
                    .skip(1),
            );
            signed_area(&ring).abs() <= END_SLACK * area.max(1e-300)
        })
}

#[cfg(test)]
/// A part's score: crossings of its moving stretch at ten instants (after untangling), plus ten
/// times the largest share of its area that the outline leaves, plus ten times the largest
/// step backwards of its growth. Lower is better; 0 is a simple outline that stays inside and grows monotonically.
pub(crate) fn score(paths: &PartPaths, part: &Part) -> f64 {
    score_below(paths, part, f64::INFINITY)
}

/// Vertices beyond which a ring's areas are measured on every k-th vertex only: overlaying
/// outlines of many thousand vertices, bunched and doubled back as in-betweens are, costs far
/// more than the shares of area it tells (crossings are still counted on every vertex).
const AREA_VERTICES: usize = 4096;

fn thin(ring: &[Point]) -> Vec<Point> {
    if ring.len() <= AREA_VERTICES {
        return ring.to_vec();
    }
    let k = ring.len().div_ceil(AREA_VERTICES);
    ring.iter().step_by(k).copied().collect()
}

/// Crossings beyond which a candidate is scored by its crossings alone: the areas of an outline
/// that tangled cannot save it, and overlaying it would cost time quadratic in its size.
const TANGLED: usize = 100;

/// The instants of the part's own progress u a candidate is scored at, each with whether its
/// crossings count: ten spread evenly, whose crossings count, forty more between them for the
/// areas only ([`even_instants`]), and the moment Perimeter's front passes v_I with the moment
/// after it. There every vertex still on its way to C_in waits at v_I, and the outline runs
/// straight across from v_I0 to v_I1: a part attached round a whole ring of the core (v_I0 =
/// v_I1) leaves that ring bare then, briefly enough to fall between the ten.
fn score_instants(levels: &[f64]) -> Vec<(f64, bool)> {
    let mut us = even_instants();
    let top = levels.iter().copied().fold(0.0f64, f64::max);
    let bottom = levels.iter().copied().fold(0.0f64, f64::min);
    if top - bottom > 0.0 {
        let at = top / (top - bottom);
        us.extend(
            [at, (at + 0.01).min(1.0)]
                .into_iter()
                .filter(|&u| u > 0.0 && u < 1.0)
                .map(|u| (u, true)),
        );
        us.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    us
}

#[cfg(test)]
/// [`score`], or a lower bound of it once that bound comes within `TIE` (10⁻⁹) of `bound` (the
/// candidate cannot win then), or once the crossings pass 100 (`TANGLED`).
pub(crate) fn score_below(paths: &PartPaths, part: &Part, bound: f64) -> f64 {
    score_at(paths, part, bound, &even_instants())
}

/// Instants between the ten whose crossings count at which only the areas are measured (the
/// largest bite into the core or bulge, the largest step back), in every interval of the
/// ten: a front that runs straight across the core, or steps back, for a few thousandths of
/// the morph (a grown ring round a piece of core, its Perimeter front passing v_I) falls
/// between the ten. Crossings are counted at the ten alone, so that their weight against the
/// areas stays as it was.
const AREA_INSTANTS: usize = 4;

/// Ten instants of the part's progress in the middle of ten equal steps, whose crossings
/// count, and [`AREA_INSTANTS`] more in each step for the areas alone, increasing.
fn even_instants() -> Vec<(f64, bool)> {
    let per = AREA_INSTANTS + 1;
    let fine = 10 * per;
    let mut us: Vec<(f64, bool)> = (0..10).map(|s| (0.05 + 0.1 * s as f64, true)).collect();
    us.extend(
        (0..fine)
            .filter(|s| s % per != per / 2)
            .map(|s| ((s as f64 + 0.5) / fine as f64, false)),
    );
    us.sort_by(|a, b| a.0.total_cmp(&b.0));
    us
}

/// [`score_below`] at the given instants of the part's progress (increasing).
fn score_at(paths: &PartPaths, part: &Part, bound: f64, instants: &[(f64, bool)]) -> f64 {
    let outline = part_ring(part);
    let area = signed_area(&outline).abs().max(1e-12);
    let region = vec![vec![thin(&outline)]];
    let back = c_in_back(part);
    // The spacing the part was resampled at, about.
    let spacing = chain_length(&part.c_out) / (part.c_out.len().max(2) - 1) as f64;
    let reach = UNTANGLE_REACH * spacing;
    let mut cross = 0usize;
    let (mut worst_out, mut worst_back) = (0.0f64, 0.0f64);
    let mut last: Option<f64> = None;
    for &(u, counted) in instants {
        let mut ring = left_at(paths, &back, u);
        let moving = ring.len() - back.len();
        // As the morph draws it: hairline crossings untangled (see `untangle`), the moving
        // stretch's vertices free to move, v_I0, v_I1 and C_in fixed.
        let fixed: Vec<bool> = (0..ring.len())
            .map(|index| !(index > 0 && index + 1 < moving))
            .collect();
        untangle(
            std::slice::from_mut(&mut ring),
            std::slice::from_ref(&fixed),
            reach,
        );
        // Crossings of the moving stretch itself, the part of the outline that is drawn. A
        // front that dips into the core (or bulges out) shows in the areas below; counting
        // crossings with C_in too would count every vertex that slides along C_in and cuts
        // one of its corners, which at fine spacing is most of them.
        if counted {
            cross += open_crossings_up_to(&ring[..moving], TANGLED + 1);
        }

        if cross as f64 >= bound - TIE || cross > TANGLED {
            return cross as f64 + 10.0 * worst_out + 10.0 * worst_back;
        }
        let m = vec![vec![thin(&ring)]];
        let [out, inside] = boolean_areas(
            &m,
            &region,
            [OverlayRule::Difference, OverlayRule::Intersect],
        );
        worst_out = worst_out.max(out / area);
        // The part's share still there at progress u: it should only shrink.
        let left = inside / area;
        if let Some(prev) = last {
            worst_back = worst_back.max(left - prev);
        }
        last = Some(left);
        // Every term only grows: a candidate already past the bound cannot win.
        let so_far = cross as f64 + 10.0 * worst_out + 10.0 * worst_back;
        if so_far >= bound - TIE {
            return so_far;
        }
    }
    cross as f64 + 10.0 * worst_out + 10.0 * worst_back
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A lobe grown on a disc of radius 50, between angles ±0.3: C_in along the disc, C_out
    /// out, along radius 60 and back in, `n` vertices on each arc (finely sampled, as at high
    /// resolution).
    fn lobe(n: usize) -> Part {
        let arc = |r: f64, k: usize| -> Vec<Point> {
            (0..=k)
                .map(|i| {
                    let a = -0.3 + 0.6 * i as f64 / k as f64;
                    Point::new(r * a.cos(), r * a.sin())
                })
                .collect()
        };
        let c_in = arc(50.0, n);
        let mut c_out = vec![c_in[0]];
        let steps = n / 3;
        for s in 1..steps {
            c_out.push(c_in[0].lerp(arc(60.0, n)[0], s as f64 / steps as f64));
        }
        c_out.extend(arc(60.0, n));
        for s in 1..steps {
            c_out.push(arc(60.0, n)[n].lerp(c_in[n], s as f64 / steps as f64));
        }
        c_out.push(c_in[n]);
        Part {
            kind: PartKind::Grown,
            c_out,
            c_in,
        }
    }

    #[test]
    fn a_perfect_score_leaves_the_later_candidates_untried() {
        // The lobe is simple: depth paths score 0, and nothing after them can win.
        let part = lobe(100);
        let split = crate::distance::split_by_count(&part);
        let mm = Matching::new(&part, split);
        let (paths, choice) = build(&part, &mm, Method::Auto, PathShape::Auto);
        assert_eq!(choice.scores.len(), 1, "{:?}", choice.scores);
        assert!(choice.scores[0].1 <= TIE, "{:?}", choice.scores);
        assert_eq!(choice.untried, 4);
        assert_eq!(paths.used, Used::Depth);
        assert_eq!(paths.used, choice.scores[0].0);
    }

    #[test]
    fn vertices_sliding_along_c_in_are_no_crossings() {
        // Boundary paths slide vertices along C_in: each pair of neighbours that straddles a
        // C_in vertex cuts its corner. The drawn outline stays simple, so the score must not
        // count those as crossings of the part's outline.
        for n in [100, 1000] {
            let part = lobe(n);
            let split = crate::distance::split_by_count(&part);
            let paths = perimeter::perimeter(&part, split, PathShape::Boundary);
            let s = score(&paths, &part);
            assert!(s < 1.0, "{n} vertices per arc: score {s}");
        }
    }
}
