//! Random pairs of SVG files morphed as the command line does by default, and what a player
//! plays of each measured: shared by `tests/sweep.rs` and the `sweep` tool
//! (`tools/src/bin/sweep.rs`), which include this file by path.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::time::Instant;
use svgmorph::output::smil;
use svgmorph::quality::{played, Measures};
use svgmorph::{input, Morph, Options};

/// Instants a player is sampled at in every keyframe interval.
pub const PER_INTERVAL: usize = 4;

/// A reproducible stream of numbers (splitmix64): the sweep's pairs depend on the seed alone.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }
    pub fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// `n` random ordered pairs of different files: each pair draws its two folders at random
/// (so about one pair in k is within a folder, for k folders), then a file of each.
pub fn random_pairs(folders: &[Vec<PathBuf>], n: usize, seed: u64) -> Vec<(PathBuf, PathBuf)> {
    let folders: Vec<&Vec<PathBuf>> = folders.iter().filter(|f| !f.is_empty()).collect();
    let mut rng = Rng::new(seed);
    let mut out = Vec::with_capacity(n);
    while out.len() < n && !folders.is_empty() {
        let fa = folders[rng.below(folders.len())];
        let fb = folders[rng.below(folders.len())];
        let (a, b) = (&fa[rng.below(fa.len())], &fb[rng.below(fb.len())]);
        if a != b {
            out.push((a.clone(), b.clone()));
        }
    }
    out
}

/// What became of one pair.
pub struct Outcome {
    pub a: PathBuf,
    pub b: PathBuf,
    /// Whether the shapes overlap where they are placed.
    pub overlapping: bool,
    /// The measures of what is played, or the error the command line would print.
    pub played: Result<Measures, String>,
    /// The measures of the morph itself at the same instants (unrounded, no straight lines),
    /// where asked for.
    pub model: Option<Measures>,
    /// Seconds to load, morph and write.
    pub seconds: f64,
}

/// Morphs `a` into `b` with the command line's defaults, writes the animation as the command
/// line does, and measures what a player plays of it (not the model: [`Outcome::model`] is
/// `None`).
pub fn run(a: &Path, b: &Path) -> Outcome {
    run_with(a, b, &Options::default(), false, |_| {})
}

/// [`run`] with these morph options, the model measured too where `with_model`, and the
/// animation's settings changed by `tune` first.
pub fn run_with(
    a: &Path,
    b: &Path,
    options: &Options,
    with_model: bool,
    tune: impl Fn(&mut smil::Animation),
) -> Outcome {
    let start = Instant::now();
    let mut overlapping = false;
    let mut morph_time = 0.0;
    let mut model = None;
    let played = (|| -> Result<Measures, String> {
        let da = input::load(a).map_err(|e| e.to_string())?;
        let mut db = input::load(b).map_err(|e| e.to_string())?;
        let view_box = input::place(&da, &mut db);
        overlapping = svgmorph::geometry::boolean_area(
            &da.region,
            &db.region,
            i_overlay::core::overlay_rule::OverlayRule::Intersect,
        ) > 0.0;
        let m = Morph::new(&da.region, &db.region, options).map_err(|e| e.to_string())?;
        let mut anim = smil::Animation::default_for(view_box);
        tune(&mut anim);
        let svg = smil::animated_svg_layers(&[(&m, (da.fill, db.fill))], view_box, &anim);
        morph_time = start.elapsed().as_secs_f64();
        let tracks = played::read(&svg)?;
        let mut ms = played::measure_tracks(&[&m], &tracks, anim.easing, PER_INTERVAL)?;
        if !with_model {
            return Ok(ms.remove(0));
        }
        let ts: Vec<f64> = tracks[0]
            .instants(PER_INTERVAL)
            .iter()
            .map(|&x| anim.easing.apply(x))
            .collect();
        model = Some(svgmorph::quality::summarize(
            &m,
            &svgmorph::quality::frames_at(&m, &ts),
        ));
        Ok(ms.remove(0))
    })();
    Outcome {
        a: a.to_path_buf(),
        b: b.to_path_buf(),
        overlapping,
        seconds: if played.is_ok() {
            morph_time
        } else {
            start.elapsed().as_secs_f64()
        },
        played,
        model,
    }
}

/// A refusal's message with its numbers and file names taken out, to group alike ones.
pub fn message_kind(e: &str) -> String {
    let e = e.rsplit(": ").next().unwrap_or(e);
    let mut out = String::new();
    let mut in_number = false;
    for c in e.chars() {
        if c.is_ascii_digit() || (in_number && c == '.') {
            if !in_number {
                out.push('N');
            }
            in_number = true;
        } else {
            in_number = false;
            out.push(c);
        }
    }
    out
}

/// The measures a sweep reports, each with its name, how a pair's value is read, whether a
/// larger value is worse, and the threshold a pair must not pass.
pub struct Column {
    pub name: &'static str,
    pub value: fn(&Measures) -> f64,
    pub threshold: f64,
    pub higher_is_worse: bool,
}

/// The sweep's measures (issue targets: proper crossings, core coverage, monotone growth, fold
/// area, perimeter excess, end error; and outside A ∪ B).
pub fn columns() -> Vec<Column> {
    vec![
        Column {
            name: "proper-crossing frames",
            value: |m| m.proper_crossing_frames as f64,
            threshold: 0.0,
            higher_is_worse: true,
        },
        Column {
            name: "deepest crossing / diagonal",
            value: |m| m.deepest_crossing,
            threshold: svgmorph::quality::PROPER_DEPTH,
            higher_is_worse: true,
        },
        Column {
            name: "core coverage",
            value: |m| m.min_core_coverage,
            threshold: 0.99,
            higher_is_worse: false,
        },
        Column {
            name: "growth step back",
            value: |m| m.max_regression,
            threshold: 0.001,
            higher_is_worse: true,
        },
        Column {
            name: "fold area",
            value: |m| m.max_fold,
            threshold: 0.001,
            higher_is_worse: true,
        },
        Column {
            name: "perimeter excess",
            value: |m| m.max_perimeter_excess,
            threshold: 1.80,
            higher_is_worse: true,
        },
        Column {
            name: "end error",
            value: |m| m.start_error.max(m.end_error),
            threshold: 0.01,
            higher_is_worse: true,
        },
        Column {
            name: "outside A ∪ B",
            value: |m| m.max_outside,
            threshold: 0.01,
            higher_is_worse: true,
        },
    ]
}

/// Mean, median, 90th percentile (of the worse end) and worst of `values`.
pub fn stats(values: &[f64], higher_is_worse: bool) -> [f64; 4] {
    if values.is_empty() {
        return [f64::NAN; 4];
    }
    let mut v = values.to_vec();
    v.sort_by(|a, b| a.total_cmp(b));
    if !higher_is_worse {
        v.reverse();
    }
    let q = |p: f64| v[((v.len() - 1) as f64 * p).round() as usize];
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    [mean, q(0.5), q(0.9), v[v.len() - 1]]
}
