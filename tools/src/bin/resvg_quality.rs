//! The quality measures over resvg's test files, each morphed into a disc (as
//! `tests/robustness.rs` pairs them): shapes the corpus pairs were not tuned on.
//!
//! `cargo run --release -p svgmorph-tools --bin resvg_quality -- [KEYFRAMES] [--list] [--pairs DIR]`
//!
//! With `--pairs DIR`, every ordered pair of the SVG files in DIR instead (for example the
//! corpus's icon folders, far more pairs than pairs.json names). Prints how many morph, how many of those have a self-crossing keyframe, let the core
//! coverage fall under 0.99 or leave more than 1 % of the area outside A ∪ B, and with `--list`
//! the files behind each count.

use rayon::prelude::*;
use std::path::{Path, PathBuf};
use svgmorph::quality::measure;
use svgmorph::{input, Morph, Options};

#[path = "../../../tests/common/files.rs"]
mod files;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let list = args.iter().any(|a| a == "--list");
    let keyframes: usize = args
        .iter()
        .enumerate()
        .find(|&(i, a)| !a.starts_with("--") && (i == 0 || args[i - 1] != "--pairs"))
        .map_or(Ok(10), |(_, a)| a.parse())?;
    // Run from the project's root (as `cargo run` from there is).
    let root = std::env::current_dir()?;
    let pairs_dir = args
        .iter()
        .position(|a| a == "--pairs")
        .and_then(|i| args.get(i + 1));
    // Each job: the source file, and the destination file.
    let jobs: Vec<(PathBuf, PathBuf)> = match pairs_dir {
        Some(dir) => {
            let files = files::svg_files(Path::new(dir));
            files
                .iter()
                .flat_map(|a| {
                    files
                        .iter()
                        .filter(move |b| *b != a)
                        .map(move |b| (a.clone(), b.clone()))
                })
                .collect()
        }
        None => {
            let files = files::svg_files(&root.join("tests/corpus/resvg-tests"));
            let disc = root.join("tests/data/disc.svg");
            files.iter().map(|f| (f.clone(), disc.clone())).collect()
        }
    };
    type Outcome = Result<svgmorph::quality::Measures, String>;
    let results: Vec<(PathBuf, Outcome)> = jobs
        .par_iter()
        .map(|(fa, fb)| {
            let m = (|| -> svgmorph::Result<svgmorph::quality::Measures> {
                let a = input::load(fa)?;
                let mut b = input::load(fb)?;
                input::place(&a, &mut b);
                let m = Morph::new(&a.region, &b.region, &Options::default())?;
                Ok(measure(&m, keyframes))
            })()
            .map_err(|e| e.to_string());
            let name = if pairs_dir.is_some() {
                PathBuf::from(format!(
                    "{} -> {}",
                    fa.file_name().unwrap_or_default().to_string_lossy(),
                    fb.file_name().unwrap_or_default().to_string_lossy()
                ))
            } else {
                fa.clone()
            };
            (name, m)
        })
        .collect();
    let morphed: Vec<_> = results
        .iter()
        .filter_map(|(f, m)| m.as_ref().ok().map(|m| (f, m)))
        .collect();
    type Test = Box<dyn Fn(&svgmorph::quality::Measures) -> bool>;
    let rows: [(&str, Test); 3] = [
        (
            "a self-crossing keyframe",
            Box::new(|m| m.self_intersecting > 0),
        ),
        (
            "core coverage under 0.99",
            Box::new(|m| m.min_core_coverage < 0.99),
        ),
        ("over 1 % outside A ∪ B", Box::new(|m| m.max_outside > 0.01)),
    ];
    println!(
        "{} {}, {} morph ({} keyframes each)",
        jobs.len(),
        if pairs_dir.is_some() {
            "pairs"
        } else {
            "files"
        },
        morphed.len(),
        keyframes
    );
    for (name, bad) in &rows {
        let hits: Vec<_> = morphed.iter().filter(|(_, m)| bad(m)).collect();
        println!("{:>6}  {name}", hits.len());
        if list {
            for (f, m) in hits {
                println!(
                    "        {} (selfx {}/{}, core {:.4}, outside {:.4})",
                    f.strip_prefix(&root).unwrap_or(f).display(),
                    m.self_intersecting,
                    m.frames,
                    m.min_core_coverage,
                    m.max_outside
                );
            }
        }
    }
    if list {
        println!("refused:");
        for (f, m) in &results {
            if let Err(e) = m {
                println!(
                    "        {}: {e}",
                    f.strip_prefix(&root).unwrap_or(f).display()
                );
            }
        }
    }
    Ok(())
}
