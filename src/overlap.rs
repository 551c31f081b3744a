//! Core and parts (paper step 2): C = A ∩ B, P = A − C, Q = B − C.
//!
//! All three come from one i_overlay graph built with the exact (i64) engine and with collinear
//! points kept, so a vertex shared by the core and a part is the same `f64` pair in both.

use crate::geometry::polygon::region_area;
use crate::geometry::{region_from_xy, region_to_xy, Region};
use i_overlay::core::extract::BooleanExtractionBuffer;
use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::core::solver::Solver;
use i_overlay::float::overlay::{FloatOverlay, OverlayOptions};

/// The overlap of two regions and what lies outside it.
#[derive(Clone, Debug)]
pub struct Overlap {
    /// C = A ∩ B: never moves.
    pub core: Region,
    /// The components of A − C: absorbed into the core.
    pub absorbed: Region,
    /// The components of B − C: grown out of the core.
    pub grown: Region,
}

/// Overlay options that keep every input vertex (resampled straight edges stay resampled).
fn options() -> OverlayOptions<f64, i64> {
    let mut o = OverlayOptions::default();
    o.preserve_input_collinear = true;
    o.preserve_output_collinear = true;
    o
}

/// Computes core, absorbed and grown parts of `a` morphing into `b`.
pub fn overlap(a: &Region, b: &Region) -> Overlap {
    let (a, b) = (region_to_xy(a), region_to_xy(b));
    let mut ov = FloatOverlay::<[f64; 2], i64>::from_subj_and_clip_custom(
        &a,
        &b,
        options(),
        Solver::default(),
    );
    let Some(graph) = ov.build_graph_view(FillRule::NonZero) else {
        return Overlap {
            core: Vec::new(),
            absorbed: Vec::new(),
            grown: Vec::new(),
        };
    };
    let mut buf = BooleanExtractionBuffer::default();
    let mut get = |rule| region_from_xy(graph.extract_shapes(rule, &mut buf));
    Overlap {
        core: get(OverlayRule::Intersect),
        absorbed: get(OverlayRule::Difference),
        grown: get(OverlayRule::InverseDifference),
    }
}

/// Applies one boolean operation to two regions (used by the quality measures).
pub fn boolean(a: &Region, b: &Region, rule: OverlayRule) -> Region {
    region_from_xy(plain_overlay(a, b).overlay(rule, FillRule::NonZero))
}

/// An overlay of two regions with i_overlay's default options (output simplified).
fn plain_overlay(a: &Region, b: &Region) -> FloatOverlay<[f64; 2], i64> {
    let (a, b) = (region_to_xy(a), region_to_xy(b));
    FloatOverlay::<[f64; 2], i64>::from_subj_and_clip_custom(
        &a,
        &b,
        OverlayOptions::default(),
        Solver::default(),
    )
}

/// Areas of several boolean combinations of the same two regions, from one overlay graph (the
/// costly part, splitting segments at their crossings, is done once).
pub fn boolean_areas<const N: usize>(a: &Region, b: &Region, rules: [OverlayRule; N]) -> [f64; N] {
    let mut ov = plain_overlay(a, b);
    let Some(graph) = ov.build_graph_view(FillRule::NonZero) else {
        return [0.0; N];
    };
    let mut buffer = BooleanExtractionBuffer::default();
    rules.map(|rule| region_area(&region_from_xy(graph.extract_shapes(rule, &mut buffer))))
}

/// Area of the boolean combination of two regions.
pub fn boolean_area(a: &Region, b: &Region, rule: OverlayRule) -> f64 {
    region_area(&boolean(a, b, rule))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Point;

    use crate::geometry::rectangle as rect;

    #[test]
    fn core_and_parts_add_up_to_the_inputs() {
        let a = rect(0.0, 0.0, 4.0, 4.0);
        let b = rect(2.0, 1.0, 7.0, 3.0);
        let o = overlap(&a, &b);
        let (c, p, q) = (
            region_area(&o.core),
            region_area(&o.absorbed),
            region_area(&o.grown),
        );
        assert!((c - 4.0).abs() < 1e-9);
        assert!((c + p - 16.0).abs() < 1e-9);
        assert!((c + q - 10.0).abs() < 1e-9);
        assert_eq!(o.absorbed.len(), 1);
        assert_eq!(o.grown.len(), 1);
    }

    #[test]
    fn areas_from_one_graph_match_separate_booleans() {
        let a = rect(0.0, 0.0, 4.0, 4.0);
        let b = rect(2.0, 1.0, 7.0, 3.0);
        let rules = [
            OverlayRule::Difference,
            OverlayRule::Intersect,
            OverlayRule::Union,
        ];
        let both = boolean_areas(&a, &b, rules);
        for (rule, area) in rules.into_iter().zip(both) {
            assert!((boolean_area(&a, &b, rule) - area).abs() < 1e-9, "{rule:?}");
        }
        assert!((both[0] - 12.0).abs() < 1e-9 && (both[1] - 4.0).abs() < 1e-9);
    }

    #[test]
    fn shared_vertices_are_bit_exact() {
        let a = rect(0.0, 0.0, 4.0, 4.0);
        let b = rect(2.0, 1.0, 7.0, 3.0);
        let o = overlap(&a, &b);
        let core: Vec<Point> = o.core[0][0].clone();
        let crossing = Point::new(4.0, 1.0);
        assert!(core.contains(&crossing));
        assert!(o.grown[0][0].contains(&crossing));
        assert!(o.absorbed[0][0].contains(&crossing));
    }
}
