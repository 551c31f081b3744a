//! The quality measures of a morph (design notes, "Quality measures"), over keyframes.
//!
//! Shapes moved to overlap (see [`crate::Options::offset`]) are measured where the morph
//! happens: core, parts and A ∪ B with the destination moved, each frame with its share of the
//! move undone; the end frames are compared with A and B where they are drawn.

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

/// The measures of one keyframe.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// Morph time.
    pub t: f64,
    /// Vertices per ring.
    pub ring_lengths: Vec<usize>,
    /// Pairs of edges that cross.
    pub crossings: usize,
    /// area(M ∩ C) / area(C) (1 without a core).
    pub core_coverage: f64,
    /// area(M − (A ∪ B)) / area(A ∪ B).
    pub outside: f64,
    /// area(M ∩ P) / area(P) (0 without absorbed parts).
    pub absorbed_left: f64,
    /// area(M ∩ Q) / area(Q) (0 without grown parts).
    pub grown_so_far: f64,
    /// area(M xor A) / area(A) at t = 0, area(M xor B) / area(B) at t = 1, else 0.
    pub end_error: f64,
}

/// Measures every one of `frames` evenly spaced instants of morph time.
pub fn frames(morph: &Morph, frames: usize) -> Vec<Frame> {
    let frames = frames.max(2);
    let ts: Vec<f64> = (0..frames)
        .map(|i| i as f64 / (frames - 1) as f64)
        .collect();
    frames_at(morph, &ts)
}

/// Measures the morph at the given instants of morph time (the first is compared with A when
/// it is 0, the last with B when it is 1).
pub fn frames_at(morph: &Morph, ts: &[f64]) -> Vec<Frame> {
    let c = &morph.overlap.core;
    let (p, q) = (&morph.overlap.absorbed, &morph.overlap.grown);
    // A morph of shapes moved to overlap happens where they were put (the destination moved
    // by the offset), and the move is undone over time: core, parts and A ∪ B are measured
    // there, against the frame with its share of the move taken back out.
    let placed = crate::morph::translated(&morph.b, morph.offset);
    let union = boolean(&morph.a, &placed, OverlayRule::Union);
    let (ac, ap, aq, au) = (
        region_area(c),
        region_area(p),
        region_area(q),
        region_area(&union),
    );
    ts.iter()
        .map(|&t| {
            let rings = morph.rings_at(t);
            let mr = as_region(&rings);
            let here = if morph.offset == kurbo::Vec2::ZERO {
                mr.clone()
            } else {
                crate::morph::translated(&mr, morph.offset * t)
            };
            let end_error = if t == 0.0 {
                area_with(&mr, &morph.a, OverlayRule::Xor) / region_area(&morph.a)
            } else if t == 1.0 {
                area_with(&mr, &morph.b, OverlayRule::Xor) / region_area(&morph.b)
            } else {
                0.0
            };
            Frame {
                t,
                ring_lengths: rings.iter().map(|r| r.len()).collect(),
                crossings: crossings(&rings),
                core_coverage: if ac > 0.0 {
                    area_with(&here, c, OverlayRule::Intersect) / ac
                } else {
                    1.0
                },
                outside: area_with(&here, &union, OverlayRule::Difference) / au,
                absorbed_left: if ap > 0.0 {
                    area_with(&here, p, OverlayRule::Intersect) / ap
                } else {
                    0.0
                },
                grown_so_far: if aq > 0.0 {
                    area_with(&here, q, OverlayRule::Intersect) / aq
                } else {
                    0.0
                },
                end_error: end_error.max(0.0),
            }
        })
        .collect()
}

/// Measures a morph at `frames` evenly spaced instants of morph time.
pub fn measure(morph: &Morph, n: usize) -> Measures {
    summarize(morph, &frames(morph, n))
}

/// Sums up per-frame measures (in time order) into one line.
pub fn summarize(morph: &Morph, fs: &[Frame]) -> Measures {
    let last = fs.len() - 1;
    Measures {
        frames: fs.len(),
        vertices: morph.vertex_count(),
        constant_structure: fs.iter().all(|f| f.ring_lengths == fs[0].ring_lengths),
        start_error: fs[0].end_error,
        end_error: fs[last].end_error,
        self_intersecting: fs.iter().filter(|f| f.crossings > 0).count(),
        min_core_coverage: fs.iter().map(|f| f.core_coverage).fold(1.0, f64::min),
        max_outside: fs.iter().map(|f| f.outside).fold(0.0, f64::max),
        max_regression: fs
            .windows(2)
            .map(|w| {
                (w[1].absorbed_left - w[0].absorbed_left).max(w[0].grown_so_far - w[1].grown_so_far)
            })
            .fold(0.0, f64::max),
    }
}
