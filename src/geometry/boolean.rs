//! Boolean operations on regions (i_overlay, nonzero fill, output simplified): the overlay
//! the alignment scores, the end-frame check and the quality measures share.

use super::polygon::region_area;
use super::{region_from_xy, region_to_xy, Region};
use i_overlay::core::extract::BooleanExtractionBuffer;
use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::core::solver::Solver;
use i_overlay::float::overlay::{FloatOverlay, OverlayOptions};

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
pub(crate) fn boolean_areas<const N: usize>(
    a: &Region,
    b: &Region,
    rules: [OverlayRule; N],
) -> [f64; N] {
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
