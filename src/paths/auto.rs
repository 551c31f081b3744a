//! Choosing a method per part (the paper's conclusion asks for it).
//!
//! `auto` builds every candidate for a part — Perimeter with taut and with boundary paths,
//! Projection in the variant of the paper's side test, and Midpoint — and keeps the one with the
//! lowest [`score`]: the part's own outline is sampled at ten instants and each crossing counts
//! one, while the largest share of the part's area that the outline leaves (a bite into the core
//! or a bulge out of A ∪ B) and the largest step backwards of its growth count ten times their
//! size. Ties go to the earlier candidate in that order, so the choice is deterministic.

use super::{midpoint, perimeter, projection, Method, PartPaths, PathShape, Used};
use crate::chains::{Part, PartKind};
use crate::distance::{part_ring, Split};
use crate::geometry::polygon::{crossings, signed_area};
use crate::geometry::Point;
use crate::overlap::boolean_areas;
use i_overlay::core::overlay_rule::OverlayRule;

/// Why a part got its paths.
#[derive(Clone, Debug)]
pub struct Choice {
    /// The rule used.
    pub used: Used,
    /// Each candidate considered, with its score (lower is better).
    pub scores: Vec<(Used, f64)>,
    /// Area of the part.
    pub area: f64,
    /// The deepest level of the part: the largest distance inside it from C_out to C_in.
    pub depth: f64,
}

/// Builds a part's paths by `method` (Perimeter paths by `shape`), its sides split by `split`
/// (see [`crate::distance::split_by_geodesic`]).
pub fn build(part: &Part, split: Split, method: Method, shape: PathShape) -> (PartPaths, Choice) {
    let mm = perimeter::Matching::new(part, split);
    let depth = mm.levels.iter().fold(0.0f64, |m, l| m.max(l.abs()));
    let area = signed_area(&part_ring(part)).abs();
    let candidates: Vec<Box<dyn Fn() -> PartPaths + '_>> = match method {
        Method::Perimeter => match shape {
            PathShape::Auto => vec![
                Box::new(|| perimeter::taut_paths(part, &mm)),
                Box::new(|| perimeter::boundary_paths(part, &mm)),
            ],
            PathShape::Taut => vec![Box::new(|| perimeter::taut_paths(part, &mm))],
            PathShape::Boundary => vec![Box::new(|| perimeter::boundary_paths(part, &mm))],
        },
        Method::Midpoint => vec![Box::new(|| midpoint::midpoint_on(part, &mm))],
        Method::Projection => vec![Box::new(|| projection(part, projection::side_test(part)))],
        Method::Auto => vec![
            Box::new(|| perimeter::taut_paths(part, &mm)),
            Box::new(|| perimeter::boundary_paths(part, &mm)),
            Box::new(|| projection(part, projection::side_test(part))),
            Box::new(|| midpoint::midpoint_on(part, &mm)),
        ],
    };
    let mut best: Option<(f64, PartPaths)> = None;
    let mut scores = Vec::new();
    for make in candidates {
        let p = make();
        let s = if method == Method::Auto
            || (method == Method::Perimeter && shape == PathShape::Auto)
        {
            score(&p, part)
        } else {
            f64::NAN
        };
        scores.push((p.used, s));
        if best.as_ref().is_none_or(|(b, _)| s < *b - 1e-9) {
            best = Some((s, p));
        }
    }
    let (_, paths) = best.expect("at least one candidate");
    let choice = Choice {
        used: paths.used,
        scores,
        area,
        depth,
    };
    (paths, choice)
}

/// A part's score: crossings of its outline at ten instants, plus ten times the largest share
/// of its area that the outline leaves, plus ten times the largest step backwards of its
/// growth. Lower is better; 0 is a simple outline that stays inside and grows monotonically.
pub fn score(paths: &PartPaths, part: &Part) -> f64 {
    let outline = part_ring(part);
    let area = signed_area(&outline).abs().max(1e-12);
    let region = vec![vec![outline]];
    let back: Vec<Point> = part.c_in[1..part.c_in.len() - 1]
        .iter()
        .rev()
        .copied()
        .collect();
    let mut cross = 0usize;
    let (mut worst_out, mut worst_back) = (0.0f64, 0.0f64);
    let mut last: Option<f64> = None;
    for s in 0..10 {
        let u = 0.05 + 0.1 * s as f64;
        let t = match paths.kind {
            PartKind::Absorbed => u,
            PartKind::Grown => 1.0 - u,
        };
        let mut ring = paths.section_at(t);
        ring.extend(&back);
        cross += crossings(std::slice::from_ref(&ring));
        let m = vec![vec![ring]];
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
    }
    cross as f64 + 10.0 * worst_out + 10.0 * worst_back
}
