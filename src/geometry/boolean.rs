//! Boolean operations on regions (i_overlay, nonzero fill, output simplified): the overlay
//! the alignment scores, the end-frame check and the quality measures share.

use super::polygon::{bbox, region_area};
use super::{region_from_xy, region_to_xy, Region};
use i_overlay::core::extract::BooleanExtractionBuffer;
use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::core::solver::{Precision, Solver};
use i_overlay::float::overlay::{FloatOverlay, OverlayOptions};

/// Applies one boolean operation to two regions (used by the quality measures).
pub fn boolean(a: &Region, b: &Region, rule: OverlayRule) -> Region {
    region_from_xy(plain_overlay(a, b).overlay(rule, FillRule::NonZero))
}

/// The region filled by `region`'s rings (nonzero winding), resolved on a grid of `cell`: every
/// coordinate is rounded to it before the overlay, so outlines that run closer than about a
/// cell apart are one outline there. Without a grid (`cell` not positive, or too fine for the
/// integer engine) it is [`boolean`] with no clip.
pub(crate) fn filled_on_grid(region: &Region, cell: f64) -> Region {
    use i_overlay::core::overlay::ShapeType;
    use i_overlay::i_float::adapter::FloatPointAdapter;
    use i_overlay::i_float::float::rect::FloatRect;
    let xy = region_to_xy(region);
    let adapter = (cell > 0.0)
        .then(|| {
            FloatRect::with_iter(xy.iter().flatten().flatten())
                .ok()
                .flatten()
        })
        .flatten()
        .and_then(|rect| FloatPointAdapter::<[f64; 2], i64>::try_with_scale(rect, 1.0 / cell).ok());
    let Some(adapter) = adapter else {
        return boolean(region, &Region::new(), OverlayRule::Subject);
    };
    let n = xy.iter().flatten().map(Vec::len).sum();
    let shapes = FloatOverlay::new_custom(adapter, OverlayOptions::default(), solver(), n)
        .unsafe_add_source(&xy, ShapeType::Subject)
        .overlay(OverlayRule::Subject, FillRule::NonZero);
    region_from_xy(shapes)
}

/// An overlay of two regions with i_overlay's default options (output simplified).
fn plain_overlay(a: &Region, b: &Region) -> FloatOverlay<[f64; 2], i64> {
    overlay_of(&region_to_xy(a), &region_to_xy(b))
}

/// The overlay of two regions given as i_overlay's nested arrays, default options and
/// [`solver`].
fn overlay_of(a: &XyRegion, b: &XyRegion) -> FloatOverlay<[f64; 2], i64> {
    FloatOverlay::<[f64; 2], i64>::from_subj_and_clip_custom(
        a,
        b,
        OverlayOptions::default(),
        solver(),
    )
}

/// How every overlay splits segments where they cross: i_overlay's default, but widening its
/// snapping radius three steps a round (`Precision::LOW`) instead of one. Where segments must
/// be split again and again (an outline running along another, as auto's Perimeter candidate
/// along C_in for Heroicons `cursor-arrow-rays` -> `document-plus`), the default took
/// seconds an overlay and that morph minutes, its memory growing by gigabytes; this takes
/// milliseconds. An overlay that splits once is the same either way.
pub(crate) fn solver() -> Solver {
    Solver {
        precision: Precision::LOW,
        ..Solver::default()
    }
}

/// A region as i_overlay's nested arrays: shapes, their rings, their points.
type XyRegion = Vec<Vec<Vec<[f64; 2]>>>;

/// Share of the drawing's diagonal within which consecutive points of a ring are one: the
/// exact (i64) engine takes many seconds over a ring with an edge 10⁻¹⁴ long (a taut path's
/// vertices that meet), and such an edge bounds no area.
const DUPLICATE: f64 = 1e-12;

/// `region` with every point within `eps` of the ring's last point kept left out.
fn without_duplicates(mut region: XyRegion, eps: f64) -> XyRegion {
    for ring in region.iter_mut().flatten() {
        let mut kept: Vec<[f64; 2]> = Vec::with_capacity(ring.len());
        for &p in ring.iter() {
            if kept
                .last()
                .is_none_or(|q| (q[0] - p[0]).hypot(q[1] - p[1]) > eps)
            {
                kept.push(p);
            }
        }
        *ring = kept;
    }
    region
}

/// Areas of several boolean combinations of the same two regions, from one overlay graph (the
/// costly part, splitting segments at their crossings, is done once).
pub(crate) fn boolean_areas<const N: usize>(
    a: &Region,
    b: &Region,
    rules: [OverlayRule; N],
) -> [f64; N] {
    let eps = DUPLICATE
        * bbox(a.iter().chain(b).flatten().flatten()).map_or(0.0, |r| r.width().hypot(r.height()));
    let (a, b) = (
        without_duplicates(region_to_xy(a), eps),
        without_duplicates(region_to_xy(b), eps),
    );
    let mut ov = overlay_of(&a, &b);
    let Some(graph) = ov.build_graph_view(FillRule::NonZero) else {
        return [0.0; N];
    };
    let mut buffer = BooleanExtractionBuffer::default();
    rules.map(|rule| region_area(&region_from_xy(graph.extract_shapes(rule, &mut buffer))))
}

/// Areas where the winding number of `rings` (one set of rings, self-crossings and overlaps
/// allowed) is positive and where it is negative, in [`super::polygon::signed_area`]'s sense
/// of positive.
pub(crate) fn winding_areas(rings: &[super::Ring]) -> (f64, f64) {
    let region: Region = vec![rings.to_vec()];
    let eps = DUPLICATE * bbox(rings.iter().flatten()).map_or(0.0, |r| r.width().hypot(r.height()));
    let subject = without_duplicates(region_to_xy(&region), eps);
    let mut ov = overlay_of(&subject, &Vec::new());
    let mut area = |rule| {
        ov.build_graph_view(rule).map_or(0.0, |graph| {
            region_area(&region_from_xy(graph.extract_shapes(
                OverlayRule::Subject,
                &mut BooleanExtractionBuffer::default(),
            )))
        })
    };
    (area(FillRule::Positive), area(FillRule::Negative))
}

/// Area where the rings' winding number is neither 0 nor the sign of their total area (a
/// region covered k times the fill's way counted k − 1 times), from their signed area and
/// [`winding_areas`]; see `quality::fold_area`.
pub(crate) fn fold_area(rings: &[super::Ring]) -> f64 {
    let total: f64 = rings.iter().map(|r| super::signed_area(r)).sum();
    let (positive, negative) = winding_areas(rings);
    let (along, against) = if total >= 0.0 {
        (positive, negative)
    } else {
        (negative, positive)
    };
    // ∫ |w| over the fill's side is |total| + against; what the fill draws once is `along`.
    (total.abs() + 2.0 * against - along).max(0.0)
}

/// Area of the boolean combination of two regions.
pub fn boolean_area(a: &Region, b: &Region, rule: OverlayRule) -> f64 {
    region_area(&boolean(a, b, rule))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The two rings of `tests/data/overlay-along-c-in.txt`.
    fn along_c_in() -> (Region, Region) {
        let text = include_str!("../../tests/data/overlay-along-c-in.txt");
        let mut rings = text.lines().filter(|l| !l.starts_with('#')).map(|l| {
            let ring: super::super::Ring = l
                .split_whitespace()
                .map(|xy| {
                    let (x, y) = xy.split_once(',').unwrap();
                    super::super::Point::new(x.parse().unwrap(), y.parse().unwrap())
                })
                .collect();
            vec![vec![ring]]
        });
        (rings.next().unwrap(), rings.next().unwrap())
    }

    #[test]
    fn the_faster_widening_snapping_keeps_the_areas() {
        // Two rings auto scored for Heroicons `cursor-arrow-rays` -> `document-plus`, an
        // outline running along another, where the default precision split segments round
        // after round (9 s an overlay). [`solver`] widens the snapping faster: the areas it
        // finds agree with i_overlay's 32-bit engine, whichever way the zero-length edges are
        // taken (`boolean` keeps them, `boolean_areas` drops them).
        let (a, b) = along_c_in();
        let coarse = |rule| {
            let r = FloatOverlay::<[f64; 2], i32>::from_subj_and_clip_custom(
                &region_to_xy(&a),
                &region_to_xy(&b),
                OverlayOptions::default(),
                Solver::default(),
            )
            .overlay(rule, FillRule::NonZero);
            region_area(&region_from_xy(r))
        };
        let whole = region_area(&a).abs();
        let rules = [OverlayRule::Difference, OverlayRule::Intersect];
        let both = boolean_areas(&a, &b, rules);
        for (rule, got) in rules.into_iter().zip(both) {
            let want = coarse(rule);
            assert!(
                (got - want).abs() <= 1e-6 * whole,
                "{rule:?}: {got} against {want}"
            );
            let one = boolean_area(&a, &b, rule);
            assert!(
                (one - want).abs() <= 1e-6 * whole,
                "{rule:?}: {one} against {want}"
            );
        }
        assert!(both[1] > 0.5 * whole, "{} of {whole}", both[1]);
    }

    #[test]
    fn winding_areas_split_by_the_sign_of_the_winding() {
        let sq = |x: f64, s: f64| -> super::super::Ring {
            [(x, 0.0), (x + s, 0.0), (x + s, s), (x, s)]
                .iter()
                .map(|&(x, y)| kurbo::Point::new(x, y))
                .collect()
        };
        let a = sq(0.0, 2.0);
        assert!(super::super::polygon::signed_area(&a) > 0.0);
        let (p, n) = winding_areas(std::slice::from_ref(&a));
        assert!((p - 4.0).abs() < 1e-9 && n.abs() < 1e-9, "{p} {n}");
        // Twice over one unit square counts once; a ring the other way round is negative.
        let mut b = sq(1.0, 1.0);
        let (p, _) = winding_areas(&[a.clone(), b.clone()]);
        assert!((p - 4.0).abs() < 1e-9, "{p}");
        b.reverse();
        let (p, n) = winding_areas(&[sq(5.0, 1.0), b]);
        assert!((p - 1.0).abs() < 1e-9 && (n - 1.0).abs() < 1e-9, "{p} {n}");
    }

    #[test]
    fn points_within_a_hair_of_the_last_kept_are_left_out() {
        let ring = vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1e-14], [1.0, 1.0], [0.0, 1.0]];
        let out = without_duplicates(vec![vec![ring.clone()]], 1e-12);
        assert_eq!(out[0][0], vec![ring[0], ring[1], ring[3], ring[4]]);
        // Areas measured over the cleaned rings are those of the rings as given.
        let square = vec![vec![ring
            .iter()
            .map(|&[x, y]| kurbo::Point::new(x, y))
            .collect()]];
        let [area] = boolean_areas(&square, &Region::new(), [OverlayRule::Subject]);
        assert!((area - 1.0).abs() < 1e-12, "area {area}");
    }
}
