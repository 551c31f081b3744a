//! The quality measures of a morph (design notes, "Quality measures"), over keyframes of the
//! model, or over what a player plays of the written animation ([`played`]).
//!
//! Shapes moved to overlap (see [`crate::Options::offset`]) are measured where the morph
//! happens: core, parts and A ∪ B with the destination moved, each frame with its share of the
//! move undone; the end frames are compared with A and B where they are drawn.

pub mod played;

pub use crate::geometry::crossing_depth;

use crate::geometry::boolean::{boolean, boolean_area, filled_on_grid};
use crate::geometry::polygon::{bbox, crossing_pairs, region_area, ring_length, signed_area};
use crate::geometry::{Region, Ring};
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
    /// Keyframes with a proper crossing (an X deeper than [`PROPER_DEPTH`] of the diagonal).
    pub proper_crossing_frames: usize,
    /// The deepest crossing of any frame, as a share of the diagonal.
    pub deepest_crossing: f64,
    /// Largest fold area / area(A ∪ B).
    pub max_fold: f64,
    /// Largest perimeter excess (see [`Frame::perimeter_excess`]).
    pub max_perimeter_excess: f64,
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

/// The length of the outline of what `region` draws (nonzero fill): of the boundary between
/// filled and unfilled, so an edge that runs out and back along itself (a part lying flat on
/// the core, a slit of no width) or that two rings share counts for nothing.
/// Rings of the outline thinner than 10⁻⁵ of the drawing's diagonal on average (twice the
/// area over the length) draw nothing and count for nothing either: the overlay
/// leaves such rings of no area where two rings share an edge split at different points.
/// The outline is resolved on a grid of 10⁻⁶ of the diagonal (`OUTLINE_GRID`), so rings
/// that run along each other closer than that share an outline there.
pub fn drawn_perimeter(region: &Region) -> f64 {
    let Some(bb) = bbox(region.iter().flatten().flatten()) else {
        return 0.0;
    };
    let diag = bb.width().hypot(bb.height());
    let width = UNSEEN_WIDTH * diag;
    filled_on_grid(region, OUTLINE_GRID * diag)
        .iter()
        .flatten()
        .map(|ring| (ring_length(ring), signed_area(ring).abs()))
        .filter(|&(length, area)| 2.0 * area > width * length)
        .map(|(length, _)| length)
        .sum()
}

/// The grid, as a share of the drawing's diagonal, the outline is resolved on: a hundredth of
/// the precision coordinates are written at ([`crate::output::PRECISION`]). Two rings that run
/// along each other closer than that (pieces of a part side by side, their shared edge split
/// at other points and rounded apart by 10⁻⁷ of the diagonal) are one outline there, as they
/// are to the eye and to a renderer, instead of two each counted along the whole stretch.
const OUTLINE_GRID: f64 = 1e-6;

/// Mean width, as a share of the drawing's diagonal, under which an outline ring is unseen
/// (a hundredth of a pixel at 1,000 pixels).
const UNSEEN_WIDTH: f64 = 1e-5;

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
    /// Pairs of edges that cross deeper than [`PROPER_DEPTH`] of the drawing's diagonal.
    pub proper_crossings: usize,
    /// How deep the deepest crossing cuts ([`crossing_depth`]), as a share of the diagonal.
    pub deepest_crossing: f64,
    /// Area folded over (winding number neither 0 nor the fill's sign) / area(A ∪ B).
    pub fold: f64,
    /// perimeter(M) / ((1 − t) perimeter(A) + t perimeter(B)), each the outline of what is
    /// drawn ([`drawn_perimeter`]).
    pub perimeter_excess: f64,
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
    let reference = Reference::new(morph);
    ts.iter()
        .map(|&t| reference.frame(t, &morph.rings_at(t), End::at(t)))
        .collect()
}

/// Which input a measured frame is compared with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum End {
    /// The source (the frame is the first).
    Source,
    /// The destination (the frame is the last).
    Destination,
    /// Neither: an in-between.
    Between,
}

impl End {
    /// The end that morph time `t` is, if it is 0 or 1.
    pub fn at(t: f64) -> End {
        if t == 0.0 {
            End::Source
        } else if t == 1.0 {
            End::Destination
        } else {
            End::Between
        }
    }
}

/// What frames of one morph are measured against: core, parts and A ∪ B where the morph
/// happens, with their areas.
pub struct Reference<'a> {
    morph: &'a Morph,
    union: Region,
    areas: [f64; 4],
    /// Perimeters of A and B (for the perimeter excess).
    perimeters: (f64, f64),
    /// How deep an X must be to count as a proper crossing: [`PROPER_DEPTH`] of the diagonal
    /// of A ∪ B.
    depth: f64,
    diag: f64,
}

/// Share of the area of A ∪ B under which the absorbed or the grown parts together count as
/// none: their share left or grown (and so the step back of growth) is not measured. Writing
/// every vertex within 1/10,000 of the diagonal can move an outline's area by more than this.
pub const NEGLIGIBLE_PART: f64 = 1e-5;

/// How deep, as a share of the drawing's diagonal, two edges must cross to count as a proper
/// crossing (an X beyond rounding).
pub const PROPER_DEPTH: f64 = 2e-4;

impl<'a> Reference<'a> {
    /// The reference of `morph`.
    pub fn new(morph: &'a Morph) -> Reference<'a> {
        let c = &morph.overlap.core;
        let (p, q) = (&morph.overlap.absorbed, &morph.overlap.grown);
        // A morph of shapes moved to overlap happens where they were put (the destination
        // moved by the offset), and the move is undone over time: core, parts and A ∪ B are
        // measured there, against the frame with its share of the move taken back out.
        let placed = morph.placed_destination();
        let union = boolean(&morph.a, &placed, OverlayRule::Union);
        let au = region_area(&union);
        // Parts of no area to speak of (slivers left where a moved shape lands almost exactly
        // on the other) are not measured: their growth is rounding.
        let part = |r: &Region| {
            let a = region_area(r);
            if a > NEGLIGIBLE_PART * au {
                a
            } else {
                0.0
            }
        };
        let areas = [region_area(c), part(p), part(q), au];
        let diag =
            bbox(union.iter().flatten().flatten()).map_or(0.0, |b| b.width().hypot(b.height()));
        Reference {
            morph,
            union,
            areas,
            perimeters: (drawn_perimeter(&morph.a), drawn_perimeter(&morph.b)),
            depth: PROPER_DEPTH * diag,
            diag: if diag > 0.0 { diag } else { 1.0 },
        }
    }

    /// The measures of the frame `rings` shown at morph time `t`.
    pub fn frame(&self, t: f64, rings: &[Ring], end: End) -> Frame {
        let morph = self.morph;
        let [ac, ap, aq, au] = self.areas;
        let mr = as_region(rings);
        let here = morph.unmoved(t, &mr);
        let end_error = match end {
            End::Source => area_with(&mr, &morph.a, OverlayRule::Xor) / region_area(&morph.a),
            End::Destination => area_with(&mr, &morph.b, OverlayRule::Xor) / region_area(&morph.b),
            End::Between => 0.0,
        };
        let pairs = crossing_pairs(rings);
        let depths: Vec<f64> = pairs
            .iter()
            .map(|(e, f)| crossing_depth(rings, e, f))
            .collect();
        let proper = depths.iter().filter(|&&d| d > self.depth).count();
        let blend = (1.0 - t) * self.perimeters.0 + t * self.perimeters.1;
        let perimeter = drawn_perimeter(&mr);
        Frame {
            t,
            ring_lengths: rings.iter().map(|r| r.len()).collect(),
            crossings: pairs.len(),
            proper_crossings: proper,
            deepest_crossing: depths.iter().fold(0.0, |a: f64, &d| a.max(d)) / self.diag,
            fold: if au > 0.0 { fold_area(rings) / au } else { 0.0 },
            perimeter_excess: if blend > 0.0 { perimeter / blend } else { 1.0 },
            core_coverage: if ac > 0.0 {
                area_with(&here, &morph.overlap.core, OverlayRule::Intersect) / ac
            } else {
                1.0
            },
            outside: area_with(&here, &self.union, OverlayRule::Difference) / au,
            absorbed_left: if ap > 0.0 {
                area_with(&here, &morph.overlap.absorbed, OverlayRule::Intersect) / ap
            } else {
                0.0
            },
            grown_so_far: if aq > 0.0 {
                area_with(&here, &morph.overlap.grown, OverlayRule::Intersect) / aq
            } else {
                0.0
            },
            end_error: end_error.max(0.0),
        }
    }
}

/// Area where the rings' winding number is neither 0 nor the sign of their total area (folds:
/// a region covered twice, or covered the wrong way round), a region covered k times the
/// fill's way counted k − 1 times. Exact, from the rings' signed area and the areas i_overlay
/// fills with a positive and with a negative winding: a fold as thin as rounding makes it
/// counts by its own area, whichever way it lies.
pub fn fold_area(rings: &[Ring]) -> f64 {
    crate::geometry::boolean::fold_area(rings)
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
        proper_crossing_frames: fs.iter().filter(|f| f.proper_crossings > 0).count(),
        deepest_crossing: fs.iter().map(|f| f.deepest_crossing).fold(0.0, f64::max),
        max_fold: fs.iter().map(|f| f.fold).fold(0.0, f64::max),
        max_perimeter_excess: fs.iter().map(|f| f.perimeter_excess).fold(0.0, f64::max),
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Point;

    fn square(x: f64, y: f64, s: f64) -> Ring {
        vec![
            Point::new(x, y),
            Point::new(x + s, y),
            Point::new(x + s, y + s),
            Point::new(x, y + s),
        ]
    }

    #[test]
    fn the_drawn_perimeter_is_the_outline_of_what_is_filled() {
        // Lengths agree to the outline grid's rounding (10⁻⁶ of the diagonal a coordinate).
        let near = |region: &Region, want: f64| {
            let got = drawn_perimeter(region);
            assert!((got - want).abs() < 1e-4, "{got} against {want}");
        };
        // Two squares side by side, each its own ring: the edge they share is no outline.
        near(
            &vec![vec![square(0.0, 0.0, 2.0)], vec![square(2.0, 0.0, 2.0)]],
            12.0,
        );
        // The same edge split at other points on the two sides.
        let mut right = square(2.0, 0.0, 2.0);
        right.push(Point::new(2.0, 1.3));
        let mut left = square(0.0, 0.0, 2.0);
        left.insert(2, Point::new(2.0, 0.4));
        near(&vec![vec![left.clone()], vec![right]], 12.0);
        // And with the right square's side a hair (10⁻⁹) off the left's: still no outline.
        let mut right = square(2.0 + 1e-9, 0.0, 2.0);
        right.push(Point::new(2.0 + 1e-9, 1.3));
        near(&vec![vec![left], vec![right]], 12.0);
        // A part lying flat on the square (out and back along a line) draws nothing.
        let mut flat = square(0.0, 0.0, 2.0);
        flat.splice(
            2..2,
            [(2.0, 1.0), (3.0, 1.0), (2.0, 1.0)].map(|(x, y)| Point::new(x, y)),
        );
        near(&vec![vec![flat]], 8.0);
        // A crack that can be seen is outline: a gap of 0.1 between the squares.
        near(
            &vec![vec![square(0.0, 0.0, 2.0)], vec![square(2.1, 0.0, 2.0)]],
            16.0,
        );
    }

    #[test]
    fn fold_area_is_where_rings_cover_twice_or_backwards() {
        // Apart: no fold. Overlapping the same way round: the overlap is covered twice.
        assert_eq!(
            fold_area(&[square(0.0, 0.0, 2.0), square(3.0, 0.0, 2.0)]),
            0.0
        );
        let twice = fold_area(&[square(0.0, 0.0, 2.0), square(1.0, 0.0, 2.0)]);
        assert!((twice - 2.0).abs() < 0.01, "{twice}");
        // A hole (the other way round) inside is no fold; sticking out of its outline it is.
        let mut hole = square(0.5, 0.5, 1.0);
        hole.reverse();
        assert_eq!(fold_area(&[square(0.0, 0.0, 2.0), hole.clone()]), 0.0);
        let mut out = square(1.5, 0.5, 1.0);
        out.reverse();
        let wrong = fold_area(&[square(0.0, 0.0, 2.0), out]);
        assert!((wrong - 0.5).abs() < 0.01, "{wrong}");
        // A bow tie: one loop each way round; the smaller-signed one is the fold.
        let bow = vec![
            Point::new(0.0, 0.0),
            Point::new(2.0, 2.0),
            Point::new(2.0, 0.0),
            Point::new(0.0, 2.0),
        ];
        assert!(fold_area(&[bow]) > 0.9);
    }

    #[test]
    fn a_fold_thinner_than_rounding_counts_by_its_own_area() {
        // Two bars 100 long overlapping by 0.0005 along their length (area 0.05): measured
        // along 1,024 rows across their box (each about 0.002 high), lying it counted as 0
        // or 0.2 by where a row's centre fell; standing it was exact.
        let bar = |x0: f64, y0: f64, w: f64, h: f64| {
            vec![
                Point::new(x0, y0),
                Point::new(x0 + w, y0),
                Point::new(x0 + w, y0 + h),
                Point::new(x0, y0 + h),
            ]
        };
        for (lo, hi) in [(0.99975, 1.00025), (0.9995, 1.0), (1.0, 1.0005)] {
            let (h0, h1) = (hi, 2.0 - lo);
            let lying = fold_area(&[bar(0.0, 0.0, 100.0, h0), bar(0.0, lo, 100.0, h1)]);
            assert!((lying - 0.05).abs() < 0.005, "{lying}");
            let standing = fold_area(&[bar(0.0, 0.0, h0, 100.0), bar(lo, 0.0, h1, 100.0)]);
            assert!((standing - 0.05).abs() < 0.005, "{standing}");
        }
    }

    #[test]
    fn crossings_near_an_end_are_shallow() {
        let ring = |tip: f64| {
            vec![vec![
                Point::new(0.0, 0.0),
                Point::new(10.0, 0.0),
                Point::new(10.0, 10.0),
                Point::new(5.0, -tip),
                Point::new(0.0, 10.0),
            ]]
        };
        for (tip, depth) in [(0.001, 0.001), (2.0, 2.0)] {
            let rings = ring(tip);
            let pairs = crossing_pairs(&rings);
            assert_eq!(pairs.len(), 2, "{tip}");
            let d = crossing_depth(&rings, &pairs[0].0, &pairs[0].1);
            assert!((d - depth).abs() < 1e-9, "{tip}: {d}");
        }
    }
}
