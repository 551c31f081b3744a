//! The whole pipeline for two regions: overlap, chains, resampling, paths, merge.

use crate::chains::Part;
use crate::chains::{self, Border, Layout};
use crate::error::{Error, Result};
use crate::geometry::polygon::ring_length;
use crate::geometry::resample::resample_chain;
use crate::geometry::{Region, Ring};
use crate::merge::{self, Track};
use crate::overlap::{overlap, Overlap};
use crate::paths::{self, Choice, Method, PartPaths, PathShape};

/// The vertex count a morph aims at when neither spacing nor count is given.
pub const DEFAULT_POINTS: usize = 500;

/// How to build a morph.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Resampling density: a spacing in user units, or a target vertex count.
    pub density: Density,
    /// The path method for every part (see [`Morph::with_methods`] to choose per part).
    pub method: Method,
    /// How Perimeter paths run.
    pub shape: PathShape,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            density: Density::Points(DEFAULT_POINTS),
            method: Method::Auto,
            shape: PathShape::Auto,
        }
    }
}

/// Resampling density.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Density {
    /// Vertices about this far apart, in user units.
    Spacing(f64),
    /// About this many vertices on the longer of the two outlines.
    Points(usize),
}

/// A morph from region A to region B: a ring whose every vertex has a path.
#[derive(Clone, Debug)]
pub struct Morph {
    /// The source region.
    pub a: Region,
    /// The destination region.
    pub b: Region,
    /// Core and parts, as computed from the flattened outlines.
    pub overlap: Overlap,
    /// The resampled chains.
    pub layout: Layout,
    /// Paths of every part, indexed like `layout.parts`.
    pub parts: Vec<PartPaths>,
    /// How each part's paths were chosen, indexed like `layout.parts`.
    pub choices: Vec<Choice>,
    tracks: Vec<Track>,
}

impl Morph {
    /// Builds the morph of `a` into `b`.
    pub fn new(a: &Region, b: &Region, options: &Options) -> Result<Morph> {
        Morph::with_methods(a, b, options, |_, _| options.method)
    }

    /// Builds the morph of `a` into `b`, asking `choose` for the method of each part (given
    /// its index and its resampled chains).
    pub fn with_methods(
        a: &Region,
        b: &Region,
        options: &Options,
        choose: impl Fn(usize, &Part) -> Method,
    ) -> Result<Morph> {
        let ov = overlap(a, b);
        let mut layout = chains::layout(&ov)?;
        let spacing = spacing(a, b, options.density)?;
        resample(&mut layout, spacing);
        let (parts, choices): (Vec<PartPaths>, Vec<Choice>) = layout
            .parts
            .iter()
            .enumerate()
            .map(|(i, p)| paths::build(p, choose(i, p), options.shape))
            .unzip();
        let tracks = merge::merge(&layout, &parts);
        Ok(Morph {
            a: a.clone(),
            b: b.clone(),
            overlap: ov,
            layout,
            parts,
            choices,
            tracks,
        })
    }

    /// The shape at morph time `t` in [0, 1], as rings (one per outline).
    pub fn rings_at(&self, t: f64) -> Vec<Ring> {
        vec![merge::ring_at(&self.tracks, &self.parts, t.clamp(0.0, 1.0))]
    }

    /// Number of vertices of the morphing outline (the same at every t).
    pub fn vertex_count(&self) -> usize {
        self.tracks.len()
    }
}

fn spacing(a: &Region, b: &Region, density: Density) -> Result<f64> {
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
        return Err(Error::Usage(format!(
            "spacing must be a positive number, got {s}"
        )));
    }
    // Never more than a million vertices, whatever was asked.
    Ok(s.max(len / 1.0e6))
}

fn resample(layout: &mut Layout, spacing: f64) {
    for run in layout.runs.iter_mut() {
        if run.border == Border::Shared {
            run.chain = resample_chain(&run.chain, spacing);
        }
    }
    for part in layout.parts.iter_mut() {
        part.c_out = resample_chain(&part.c_out, spacing);
        part.c_in = resample_chain(&part.c_in, spacing);
    }
}
