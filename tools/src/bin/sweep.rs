//! Morphs random pairs of SVG files with the command line's defaults and measures what a
//! player plays of each written animation (rounded numbers, straight lines between keyframes,
//! four instants per keyframe interval).
//!
//! `cargo run --release -p svgmorph-tools --bin sweep -- [--pairs N] [--seed S] [--list] [--model] [--keyframes N] [--even]
//!  [--method M] [--write-sample FILE] [--from-file FILE]
//!  FOLDER...`
//!
//! Each pair draws its two folders at random (pairs within and across folders), then a file of
//! each (every `.svg` under the folder). Prints, per measure, the mean, median, 90th percentile
//! and worst over the pairs that morph, and how many pass the threshold; then the refusals
//! grouped by message, and the slowest pair. `--list` prints every pair's measures;
//! `--write-sample FILE` writes the pairs, one `A B` line each, for `tests/sweep.rs`; `--model`
//! also measures the morph itself at the same instants; `--keyframes N` and `--even` change
//! the animation's keyframes from the command line's defaults.

use rayon::prelude::*;
use std::collections::BTreeMap;
use std::path::PathBuf;

#[path = "../../../tests/common/files.rs"]
mod files;
#[path = "../../../tests/common/sweep.rs"]
mod sweep;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let value = |flag: &str| {
        args.iter()
            .position(|a| a == flag)
            .and_then(|i| args.get(i + 1))
            .cloned()
    };
    let n: usize = value("--pairs").map_or(Ok(300), |v| v.parse())?;
    let seed: u64 = value("--seed").map_or(Ok(1), |v| v.parse())?;
    let list = args.iter().any(|a| a == "--list");
    let even = args.iter().any(|a| a == "--even");
    let model = args.iter().any(|a| a == "--model");
    let keyframes: Option<usize> = value("--keyframes").map(|v| v.parse()).transpose()?;
    let method: svgmorph::Method =
        value("--method").map_or(Ok(Default::default()), |v| v.parse())?;
    let options = svgmorph::Options::default().with_method(method);
    let with_value = [
        "--pairs",
        "--seed",
        "--write-sample",
        "--keyframes",
        "--method",
    ];
    let folders: Vec<Vec<PathBuf>> = args
        .iter()
        .enumerate()
        .filter(|&(i, a)| {
            !a.starts_with("--") && (i == 0 || !with_value.contains(&args[i - 1].as_str()))
        })
        .map(|(_, a)| files::svg_files(std::path::Path::new(a)))
        .collect();
    if folders.iter().all(|f| f.is_empty()) && value("--from-file").is_none() {
        return Err("give one or more folders of SVG files".into());
    }
    // `--from-file F`: the pairs of F (two paths a line, as --write-sample writes them).
    let pairs = match value("--from-file") {
        Some(f) => std::fs::read_to_string(&f)?
            .lines()
            .filter_map(|l| l.split_once(' '))
            .map(|(a, b)| (PathBuf::from(a), PathBuf::from(b.trim())))
            .collect(),
        None => sweep::random_pairs(&folders, n, seed),
    };
    if let Some(file) = value("--write-sample") {
        let text: String = pairs
            .iter()
            .map(|(a, b)| format!("{} {}\n", a.display(), b.display()))
            .collect();
        std::fs::write(&file, text)?;
    }
    let outcomes: Vec<sweep::Outcome> = pairs
        .par_iter()
        .with_max_len(1)
        .map(|(a, b)| {
            sweep::run_with(a, b, &options, model, |anim| {
                if let Some(k) = keyframes {
                    anim.keyframes = k;
                }
                if even {
                    anim.placement = svgmorph::output::smil::Placement::Even;
                }
            })
        })
        .collect();
    report(&outcomes, list, model);
    Ok(())
}

fn name(o: &sweep::Outcome) -> String {
    let short = |p: &std::path::Path| {
        let parent = p
            .parent()
            .and_then(|d| d.file_name())
            .map_or(String::new(), |d| format!("{}/", d.to_string_lossy()));
        format!(
            "{parent}{}",
            p.file_name().unwrap_or_default().to_string_lossy()
        )
    };
    format!("{} -> {}", short(&o.a), short(&o.b))
}

fn report(outcomes: &[sweep::Outcome], list: bool, model: bool) {
    let morphed: Vec<(&sweep::Outcome, &svgmorph::quality::Measures)> = outcomes
        .iter()
        .filter_map(|o| o.played.as_ref().ok().map(|m| (o, m)))
        .collect();
    let overlapping = outcomes.iter().filter(|o| o.overlapping).count();
    println!(
        "{} pairs ({} overlapping), {} morph; measured as played ({} instants per keyframe interval)",
        outcomes.len(),
        overlapping,
        morphed.len(),
        sweep::PER_INTERVAL
    );
    println!();
    table(&morphed.iter().map(|(_, m)| *m).collect::<Vec<_>>());
    let times: Vec<f64> = outcomes.iter().map(|o| o.seconds).collect();
    let [mean, median, p90, worst] = sweep::stats(&times, true);
    println!(
        "| seconds per pair | {mean:.3} | {median:.3} | {p90:.3} | {worst:.3} | {} (> 1) |",
        times.iter().filter(|&&t| t > 1.0).count()
    );
    let cov: Vec<f64> = morphed.iter().map(|(_, m)| m.min_core_coverage).collect();
    println!(
        "\ncore coverage >= 0.97 in {} of {}",
        cov.iter().filter(|&&c| c >= 0.97).count(),
        cov.len()
    );
    if model {
        println!("\nThe morph itself at the same instants (no rounding, no straight lines):\n");
        let ms: Vec<&svgmorph::quality::Measures> =
            outcomes.iter().filter_map(|o| o.model.as_ref()).collect();
        table(&ms);
    }
    let mut refusals: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for o in outcomes {
        if let Err(e) = &o.played {
            let tag = if o.overlapping {
                ""
            } else {
                " (not overlapping)"
            };
            refusals
                .entry(format!("{}{tag}", sweep::message_kind(e)))
                .or_default()
                .push(name(o));
        }
    }
    println!("\nrefused: {}", outcomes.len() - morphed.len());
    for (kind, names) in &refusals {
        println!("{:>5}  {kind}", names.len());
        for n in names.iter().take(if list { usize::MAX } else { 3 }) {
            println!("         {n}");
        }
    }
    if let Some(slow) = outcomes
        .iter()
        .max_by(|a, b| a.seconds.total_cmp(&b.seconds))
    {
        println!("\nslowest: {} ({:.2} s)", name(slow), slow.seconds);
    }
    if list {
        println!();
        for (o, m) in &morphed {
            let line = |m: &svgmorph::quality::Measures| {
                format!(
                    "crossings {}/{}, core {:.4}, back {:.4}, fold {:.5}, perimeter {:.3}, end {:.5}, outside {:.5}",
                    m.proper_crossing_frames,
                    m.frames,
                    m.min_core_coverage,
                    m.max_regression,
                    m.max_fold,
                    m.max_perimeter_excess,
                    m.start_error.max(m.end_error),
                    m.max_outside,
                )
            };
            println!("{}: {}, {:.2} s", name(o), line(m), o.seconds);
            if let (true, Some(mm)) = (model, &o.model) {
                println!("    model: {}", line(mm));
            }
        }
    }
}

/// One row per measure: mean, median, 90th percentile, worst, and how many pass the threshold.
fn table(ms: &[&svgmorph::quality::Measures]) {
    println!("| measure | mean | median | 90th pct | worst | pairs past threshold |");
    println!("| --- | --- | --- | --- | --- | --- |");
    for c in sweep::columns() {
        let values: Vec<f64> = ms.iter().map(|m| (c.value)(m)).collect();
        let [mean, median, p90, worst] = sweep::stats(&values, c.higher_is_worse);
        let past = values
            .iter()
            .filter(|&&v| {
                if c.higher_is_worse {
                    v > c.threshold
                } else {
                    v < c.threshold
                }
            })
            .count();
        let cmp = if c.higher_is_worse { ">" } else { "<" };
        println!(
            "| {} | {mean:.4} | {median:.4} | {p90:.4} | {worst:.4} | {past} ({cmp} {}) |",
            c.name, c.threshold
        );
    }
}
