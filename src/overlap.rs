//! Core and parts (paper step 2): C = A ∩ B, P = A − C, Q = B − C.
//!
//! All three come from one i_overlay graph built with the exact (i64) engine and with collinear
//! points kept, so a vertex shared by the core and a part is the same `f64` pair in both.

use crate::error::Error;
use crate::geometry::centre::{centroid, pole};
use crate::geometry::polygon::shape_area;
use crate::geometry::translated;
use crate::geometry::Point;
use crate::geometry::{region_from_xy, region_to_xy, Region};
use i_overlay::core::extract::BooleanExtractionBuffer;
use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay::ShapeType;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::overlay::{FloatOverlay, OverlayOptions};
use i_overlay::i_float::adapter::FloatPointAdapter;
use kurbo::Vec2;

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

/// Which components of A ∩ B are the core that never moves.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum CoreChoice {
    /// Every component: no overlap moves.
    #[default]
    All,
    /// The component of this size rank, 1 the largest (by area).
    Rank(usize),
    /// The component that contains this point.
    At(Point),
}

impl std::str::FromStr for CoreChoice {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        if s == "all" {
            return Ok(CoreChoice::All);
        }
        if let Some((x, y)) = s.split_once(',') {
            let num = |v: &str| v.trim().parse::<f64>().ok().filter(|v| v.is_finite());
            return match (num(x), num(y)) {
                (Some(x), Some(y)) => Ok(CoreChoice::At(Point::new(x, y))),
                _ => Err(format!("'{s}' is not a point X,Y")),
            };
        }
        match s.parse::<usize>() {
            Ok(n) if n >= 1 => Ok(CoreChoice::Rank(n)),
            _ => Err(format!(
                "'{s}' is not a core choice (all, a size rank N from 1, or a point X,Y)"
            )),
        }
    }
}

/// Computes core, absorbed and grown parts of `a` morphing into `b`.
pub fn overlap(a: &Region, b: &Region) -> Overlap {
    overlap_with_core(a, b, CoreChoice::All).expect("every overlap has all its components")
}

/// The overlap of `a` with `b` moved by `offset`, and that offset. Where they do not overlap
/// and `search` says the caller left the placement free, `b` is moved centroid on centroid
/// instead, and where that does not overlap either, pole on pole (see
/// [`crate::geometry::centre::pole`]). An error names a core choice that picks no component.
pub(crate) fn meet(
    a: &Region,
    b: &Region,
    offset: Vec2,
    search: bool,
    core: CoreChoice,
) -> Result<(Overlap, Vec2), Error> {
    let overlap = |offset: Vec2| {
        overlap_with_core(a, &translated(b, offset), core).map_err(|message| Error::Invalid {
            setting: "core",
            message,
        })
    };
    let mut ov = overlap(offset)?;
    let mut offset = offset;
    if ov.core.is_empty() && !a.is_empty() && !b.is_empty() && search {
        offset = centroid(a) - centroid(b);
        ov = overlap(offset)?;
        // Centroids can fall outside their shapes (a ring round the other shape, say);
        // poles never do, so pole on pole always overlaps.
        if ov.core.is_empty() {
            // Of the poles, the ones nearest each other: the least move.
            if let Some(pa) = pole(a, centroid(b)) {
                if let Some(pb) = pole(b, pa) {
                    offset = pa - pb;
                    ov = overlap(offset)?;
                }
            }
        }
    }
    Ok((ov, offset))
}

/// Like [`overlap`], with the core chosen among the components of A ∩ B: the parts are then
/// A − K and B − K for the chosen component K, so the other components of the overlap belong
/// to parts on both sides. They come from overlays that share the first one's integer grid,
/// so K's vertices are the same `f64` pairs in the core and in the parts. An error names a
/// choice that picks no component.
pub(crate) fn overlap_with_core(
    a: &Region,
    b: &Region,
    choice: CoreChoice,
) -> Result<Overlap, String> {
    let (a, b) = (region_to_xy(a), region_to_xy(b));
    let empty = Overlap {
        core: Vec::new(),
        absorbed: Vec::new(),
        grown: Vec::new(),
    };
    let points = a.iter().chain(b.iter()).flatten().flatten();
    if points.clone().next().is_none() {
        return Ok(empty);
    }
    let adapter = FloatPointAdapter::<[f64; 2], i64>::with_iter_conservative(points.clone());
    let overlay = |subj: &Vec<Vec<Vec<[f64; 2]>>>, clip: &Vec<Vec<Vec<[f64; 2]>>>| {
        let n = subj.iter().chain(clip).flatten().map(Vec::len).sum();
        FloatOverlay::new_custom(
            adapter.clone(),
            options(),
            crate::geometry::boolean::solver(),
            n,
        )
        .unsafe_add_source(subj, ShapeType::Subject)
        .unsafe_add_source(clip, ShapeType::Clip)
    };
    let mut ov = overlay(&a, &b);
    let Some(graph) = ov.build_graph_view(FillRule::NonZero) else {
        return Ok(empty);
    };
    let mut buf = BooleanExtractionBuffer::default();
    let core = graph.extract_shapes(OverlayRule::Intersect, &mut buf);
    let mut get = |rule| region_from_xy(graph.extract_shapes(rule, &mut buf));
    let all = Overlap {
        core: without_repeats(region_from_xy(core.clone())),
        absorbed: without_repeats(get(OverlayRule::Difference)),
        grown: without_repeats(get(OverlayRule::InverseDifference)),
    };
    let k = match choice {
        CoreChoice::All => return Ok(all),
        CoreChoice::Rank(n) => {
            let areas: Vec<f64> = all.core.iter().map(|shape| shape_area(shape)).collect();
            let mut order: Vec<usize> = (0..all.core.len()).collect();
            order.sort_by(|&x, &y| areas[y].total_cmp(&areas[x]));
            *order.get(n - 1).ok_or_else(|| {
                format!(
                    "--core {n}: the overlap has {} component{}",
                    all.core.len(),
                    if all.core.len() == 1 { "" } else { "s" }
                )
            })?
        }
        CoreChoice::At(p) => all
            .core
            .iter()
            .position(|shape| contains(shape, p))
            .ok_or_else(|| {
                format!(
                    "--core {},{}: no component of the overlap contains that point",
                    p.x, p.y
                )
            })?,
    };
    if all.core.len() == 1 {
        return Ok(all);
    }
    let chosen = vec![core[k].clone()];
    let minus = |subj: &Vec<Vec<Vec<[f64; 2]>>>| {
        let mut ov = overlay(subj, &chosen);
        let mut region = region_from_xy(ov.overlay(OverlayRule::Difference, FillRule::NonZero));
        // Where an edge of K runs along the subject's own outline, the difference keeps it as
        // a spike of no width (collinear points are preserved): the part does not border K
        // there.
        for ring in region.iter_mut().flatten() {
            remove_spikes(ring);
        }
        region.retain(|shape| shape.first().is_some_and(|r| r.len() >= 3));
        region
    };
    let (absorbed, grown) = (minus(&a), minus(&b));
    Ok(Overlap {
        core: vec![all.core[k].clone()],
        absorbed,
        grown,
    })
}

/// `region` with every vertex equal to the one before it left out: an edge of no length
/// (which the overlay can give where two input points round to one) would be an edge of the
/// core and of a part at once with no direction, and the part's C_out could then be walked
/// the wrong way round, along its C_in.
fn without_repeats(mut region: crate::geometry::Region) -> crate::geometry::Region {
    for ring in region.iter_mut().flatten() {
        ring.dedup();
        while ring.len() > 1 && ring.first() == ring.last() {
            ring.pop();
        }
    }
    region
}

/// Removes the vertices where a ring turns straight back along itself (a spike of no width),
/// until none is left.
fn remove_spikes(ring: &mut crate::geometry::Ring) {
    use crate::geometry::polygon::cross;
    loop {
        let n = ring.len();
        if n < 3 {
            return;
        }
        let back = (0..n).find(|&i| {
            let (a, b, c) = (ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]);
            let (u, v) = (b - a, c - b);
            b == c || (cross(a, b, c).abs() <= 1e-12 * u.hypot2().max(v.hypot2()) && u.dot(v) < 0.0)
        });
        match back {
            Some(i) => {
                ring.remove(i);
            }
            None => return,
        }
    }
}

/// Whether `p` lies inside a shape (its outer ring, not in a hole), by the even-odd count
/// over all its rings.
fn contains(shape: &[crate::geometry::Ring], p: Point) -> bool {
    let mut inside = false;
    for ring in shape {
        let n = ring.len();
        for i in 0..n {
            let (u, v) = (ring[i], ring[(i + 1) % n]);
            if (u.y > p.y) != (v.y > p.y) && p.x < u.x + (p.y - u.y) / (v.y - u.y) * (v.x - u.x) {
                inside = !inside;
            }
        }
    }
    inside
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::geometry::boolean::{boolean_area, boolean_areas};
    use crate::geometry::polygon::region_area;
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

    /// A disc and two bars that cross it: the overlap has two components, the left one larger.
    fn disc_and_bars() -> (Region, Region) {
        let disc: Region = vec![vec![(0..64)
            .map(|i| {
                let a = i as f64 / 64.0 * std::f64::consts::TAU;
                Point::new(10.0 * a.cos(), 10.0 * a.sin())
            })
            .collect()]];
        let mut bars = rect(-12.0, -3.0, -4.0, 30.0);
        bars.extend(rect(5.0, -3.0, 12.0, 30.0));
        (disc, bars)
    }

    #[test]
    fn a_chosen_core_component_shares_its_vertices_with_the_parts() {
        let (a, b) = disc_and_bars();
        let all = overlap(&a, &b);
        assert_eq!(all.core.len(), 2);
        let area = |s: &Vec<crate::geometry::Ring>| region_area(&vec![s.clone()]);
        let largest = area(&all.core[0]).max(area(&all.core[1]));
        let one = overlap_with_core(&a, &b, CoreChoice::Rank(1)).unwrap();
        assert_eq!(one.core.len(), 1);
        assert!((region_area(&one.core) - largest).abs() < 1e-9);
        // The parts are A − K and B − K: the other component belongs to both.
        assert!((region_area(&one.absorbed) - (region_area(&a) - largest)).abs() < 1e-6);
        assert!((region_area(&one.grown) - (region_area(&b) - largest)).abs() < 1e-6);
        // Every vertex of K is a vertex of a part, bit for bit, and no part has a spike.
        let bits = |p: &Point| (p.x.to_bits(), p.y.to_bits());
        let parts: rustc_hash::FxHashSet<_> = one
            .absorbed
            .iter()
            .chain(&one.grown)
            .flatten()
            .flatten()
            .map(bits)
            .collect();
        assert!(one.core[0][0].iter().all(|p| parts.contains(&bits(p))));
        for ring in one.absorbed.iter().chain(&one.grown).flatten() {
            let mut r = ring.clone();
            remove_spikes(&mut r);
            assert_eq!(&r, ring);
        }
        // The smaller component, chosen by rank or by a point in it.
        let two = overlap_with_core(&a, &b, CoreChoice::Rank(2)).unwrap();
        let at = overlap_with_core(&a, &b, CoreChoice::At(Point::new(7.0, 0.0))).unwrap();
        assert!(region_area(&two.core) < largest);
        assert_eq!(two.core, at.core);
        assert!(overlap_with_core(&a, &b, CoreChoice::Rank(3)).is_err());
        assert!(overlap_with_core(&a, &b, CoreChoice::At(Point::new(0.0, 0.0))).is_err());
    }

    #[test]
    fn core_choices_parse() {
        assert_eq!("all".parse(), Ok(CoreChoice::All));
        assert_eq!("2".parse(), Ok(CoreChoice::Rank(2)));
        assert_eq!("-1.5, 3".parse(), Ok(CoreChoice::At(Point::new(-1.5, 3.0))));
        assert!("0".parse::<CoreChoice>().is_err());
        assert!("x,1".parse::<CoreChoice>().is_err());
        assert!("largest".parse::<CoreChoice>().is_err());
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
