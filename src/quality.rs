//! The quality measures of a morph (design notes, "Quality measures"), over keyframes.

use crate::geometry::polygon::{crossings, region_area};
use crate::geometry::{Region, Ring};
use crate::overlap::{boolean, boolean_area};
use crate::Morph;
use i_overlay::core::overlay_rule::OverlayRule;

/// The measures of one morph, over its keyframes.
#[derive(Clone, Debug, PartialEq)]
pub struct Measures {
    /// Keyframes measured.
    pub frames: usize,
    /// Vertices of the outline (the same in every keyframe, by construction).
    pub vertices: usize,
    /// Whether every keyframe had the same number of vertices per ring.
    pub constant_structure: bool,
    /// area(M(0) xor A) / area(A).
    pub start_error: f64,
    /// area(M(1) xor B) / area(B).
    pub end_error: f64,
    /// Keyframes whose outline crosses itself.
    pub self_intersecting: usize,
    /// Smallest area(M(t) ∩ C) / area(C).
    pub min_core_coverage: f64,
    /// Largest area(M(t) − (A ∪ B)) / area(A ∪ B).
    pub max_outside: f64,
    /// Largest step backwards of growth: a drop of area(M ∩ Q) / area(Q), or a rise of
    /// area(M ∩ P) / area(P), between consecutive keyframes.
    pub max_regression: f64,
}

fn as_region(rings: &[Ring]) -> Region {
    rings.iter().map(|r| vec![r.clone()]).collect()
}

fn area_with(m: &Region, r: &Region, rule: OverlayRule) -> f64 {
    if r.is_empty() {
        0.0
    } else {
        boolean_area(m, r, rule)
    }
}

/// Measures a morph at `frames` evenly spaced instants of morph time.
pub fn measure(morph: &Morph, frames: usize) -> Measures {
    let frames = frames.max(2);
    let c = &morph.overlap.core;
    let (p, q) = (&morph.overlap.absorbed, &morph.overlap.grown);
    let union = boolean(&morph.a, &morph.b, OverlayRule::Union);
    let (ac, ap, aq, au) = (region_area(c), region_area(p), region_area(q), region_area(&union));
    let mut m = Measures {
        frames,
        vertices: morph.vertex_count(),
        constant_structure: true,
        start_error: 0.0,
        end_error: 0.0,
        self_intersecting: 0,
        min_core_coverage: 1.0,
        max_outside: 0.0,
        max_regression: 0.0,
    };
    let lens: Vec<usize> = morph.rings_at(0.0).iter().map(|r| r.len()).collect();
    let mut last: Option<(f64, f64)> = None;
    for i in 0..frames {
        let t = i as f64 / (frames - 1) as f64;
        let rings = morph.rings_at(t);
        if rings.iter().map(|r| r.len()).collect::<Vec<_>>() != lens {
            m.constant_structure = false;
        }
        if crossings(&rings) > 0 {
            m.self_intersecting += 1;
        }
        let mr = as_region(&rings);
        if i == 0 {
            m.start_error = area_with(&mr, &morph.a, OverlayRule::Xor) / region_area(&morph.a);
        }
        if i == frames - 1 {
            m.end_error = area_with(&mr, &morph.b, OverlayRule::Xor) / region_area(&morph.b);
        }
        if ac > 0.0 {
            m.min_core_coverage = m.min_core_coverage.min(area_with(&mr, c, OverlayRule::Intersect) / ac);
        }
        m.max_outside = m.max_outside.max(area_with(&mr, &union, OverlayRule::Difference) / au);
        let in_p = if ap > 0.0 { area_with(&mr, p, OverlayRule::Intersect) / ap } else { 0.0 };
        let in_q = if aq > 0.0 { area_with(&mr, q, OverlayRule::Intersect) / aq } else { 0.0 };
        if let Some((lp, lq)) = last {
            m.max_regression = m.max_regression.max(in_p - lp).max(lq - in_q);
        }
        last = Some((in_p, in_q));
    }
    m
}
