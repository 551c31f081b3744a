//! Equidistant resampling (paper step 3): the spacing, the vertices resampling keeps, and the
//! resampled chains of the layout.
//!
//! The paper resamples every chain at one spacing. svgmorph keeps the flattened vertices where
//! outlines run closer than the spacing (pins), and resamples each side of a part to equal
//! counts on C_out and C_in ([`equal_sides`]; which side a vertex is on is step 4's,
//! `distance::sides`). The chain primitives are [`crate::geometry::resample`].

use crate::chains::{Border, Layout, Outline, Part};
use crate::error::{Error, Result};
use crate::geometry::polygon::{chain_length, ring_length};
use crate::geometry::resample::{
    crowded_vertices, resample_chain_pinned as resample_chain,
    resample_chain_to_pinned as resample_chain_to, Pins,
};
use crate::geometry::untangle::UNTANGLE_REACH;
use crate::geometry::{Point, Region};

/// Resampling density.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Density {
    /// Vertices about this far apart, in user units.
    Spacing(f64),
    /// About this many vertices on the longer of the two outlines.
    Points(usize),
}

/// How a morph is sampled: handed from resampling to the stages after it.
#[derive(Clone, Debug)]
pub(crate) struct Sampling {
    /// The distance between neighbouring vertices, in user units.
    pub spacing: f64,
    /// How near an edge [`crate::geometry::untangle`] takes a vertex of an in-between frame
    /// to be.
    pub reach: f64,
    /// The flattened vertices resampling keeps (see [`crowded`]).
    pub pins: Pins,
}

impl Sampling {
    /// The sampling of `layout` at `spacing` (from [`spacing`]).
    pub(crate) fn new(layout: &Layout, spacing: f64) -> Sampling {
        Sampling {
            spacing,
            reach: UNTANGLE_REACH * spacing,
            pins: crowded(layout, spacing),
        }
    }

    /// `chain` resampled at the spacing, pins kept.
    pub(crate) fn chain(&self, chain: &[Point]) -> Vec<Point> {
        resample_chain(chain, self.spacing, &self.pins)
    }

    /// A part's chains resampled at the spacing, pins kept.
    pub(crate) fn part(&self, part: &Part) -> Part {
        Part {
            kind: part.kind,
            c_out: self.chain(&part.c_out),
            c_in: self.chain(&part.c_in),
        }
    }
}

/// The spacing a density asks for on regions `a` and `b`: an error names a spacing that is
/// not a positive number. Never more than a million vertices, whatever was asked.
pub(crate) fn spacing(a: &Region, b: &Region, density: Density) -> Result<f64> {
    let longest = |r: &Region| {
        r.iter()
            .flatten()
            .map(|ring| ring_length(ring))
            .sum::<f64>()
    };
    let len = longest(a).max(longest(b));
    let s = match density {
        Density::Spacing(s) => s,
        Density::Points(n) => len / n.max(8) as f64,
    };
    if !(s.is_finite() && s > 0.0) {
        return Err(Error::Invalid {
            setting: "spacing",
            message: format!("spacing must be a positive number, got {s}"),
        });
    }
    Ok(s.max(len / 1.0e6))
}

/// Sides whose chains differ in length by more than this factor keep the paper's count rules.
const MAX_EQUALIZED_RATIO: f64 = 3.0;

/// A part (given as flattened chains) resampled so that each of its two sides has as many
/// vertices on C_out as on C_in, the sides ending at the flattened vertices nearest `out` on
/// C_out and `inner` on C_in: then the matching counted from each intersection vertex pairs
/// the k-th vertex of one chain with the k-th of the other all the way up (the paper's
/// unequal-count rules, stacked extras and surplus vertices sent to the intersection vertex,
/// bunch vertices at the corners of a part whose chains differ in length). Returns the
/// resampled part and the last index of the first side on each chain, or `None` where the
/// chains of a side differ in length by more than [`MAX_EQUALIZED_RATIO`] (the paper's rules
/// are kept there) or a side would be empty.
pub(crate) fn equal_sides(
    part: &Part,
    out: Point,
    inner: Point,
    sampling: &Sampling,
) -> Option<(Part, usize, usize)> {
    let nearest = |chain: &[Point], p: Point| {
        (1..chain.len() - 1).min_by(|&a, &b| chain[a].distance(p).total_cmp(&chain[b].distance(p)))
    };
    let (ho, hi) = (nearest(&part.c_out, out)?, nearest(&part.c_in, inner)?);
    let spacing = sampling.spacing;
    let pieces = |chain: &[Point]| ((chain_length(chain) / spacing).round() as usize).max(1);
    let (o0, i0) = (pieces(&part.c_out[..=ho]), pieces(&part.c_in[..=hi]));
    let (o1, i1) = (pieces(&part.c_out[ho..]), pieces(&part.c_in[hi..]));
    // A narrow base under a long part (a tentacle) keeps the paper's rule: crowding the base
    // with as many vertices as the part's sides makes its front fold.
    let ratio = |a: usize, b: usize| a.max(b) as f64 / a.min(b) as f64;
    if ratio(o0, i0) > MAX_EQUALIZED_RATIO || ratio(o1, i1) > MAX_EQUALIZED_RATIO {
        return None;
    }
    let (n0, n1) = (o0.max(i0), o1.max(i1));
    // Corners can take more pieces than asked: the split is wherever the first side ends.
    let join = |chain: &[Point], at: usize| {
        let mut a = resample_chain_to(&chain[..=at], n0, &sampling.pins);
        let first = a.len() - 1;
        let b = resample_chain_to(&chain[at..], n1, &sampling.pins);
        a.extend(&b[1..]);
        (a, first)
    };
    let (c_out, out) = join(&part.c_out, ho);
    let (c_in, inner) = join(&part.c_in, hi);
    let resampled = Part {
        kind: part.kind,
        c_out,
        c_in,
    };
    Some((resampled, out, inner))
}

/// The flattened vertices resampling keeps: those within half a spacing of another chain of
/// the layout (see [`crowded_vertices`]), so that outlines running closer than the spacing
/// (cracks, the two sides of a cut) keep the overlay's own simple polylines there.
fn crowded(layout: &Layout, spacing: f64) -> Pins {
    let mut chains: Vec<(&[Point], bool)> = Vec::new();
    for outline in &layout.rings {
        if let Outline::Core(runs) = outline {
            for run in runs.iter().filter(|r| r.border == Border::Shared) {
                chains.push((&run.chain, false));
            }
        }
    }
    for part in &layout.parts {
        chains.push((&part.c_out, false));
        chains.push((&part.c_in, false));
    }
    for island in &layout.islands {
        chains.push((&island.ring, true));
    }
    crowded_vertices(&chains, 0.5 * spacing)
}

/// Resamples the core's shared runs and the islands of `layout` (the parts are resampled side
/// by side, by `distance::sides`).
pub(crate) fn resample_outlines(layout: &mut Layout, sampling: &Sampling) {
    for outline in layout.rings.iter_mut() {
        if let Outline::Core(runs) = outline {
            for run in runs.iter_mut().filter(|r| r.border == Border::Shared) {
                run.chain = sampling.chain(&run.chain);
            }
        }
    }
    for island in layout.islands.iter_mut() {
        let mut chain = island.ring.clone();
        chain.push(island.ring[0]);
        let mut r = sampling.chain(&chain);
        r.pop();
        if r.len() >= 3 {
            island.ring = r;
        }
    }
}
