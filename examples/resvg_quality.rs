//! The quality measures over resvg's test files, each morphed into a disc (as
//! `tests/robustness.rs` pairs them): shapes the corpus pairs were not tuned on.
//!
//! `cargo run --release --example resvg_quality -- [KEYFRAMES] [--list]`
//!
//! Prints how many morph, how many of those have a self-crossing keyframe, let the core
//! coverage fall under 0.99 or leave more than 1 % of the area outside A ∪ B, and with `--list`
//! the files behind each count.

use rayon::prelude::*;
use std::path::{Path, PathBuf};
use svgmorph::quality::measure;
use svgmorph::{input, Morph, Options};

fn svg_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            svg_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "svg") {
            out.push(p);
        }
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let list = args.iter().any(|a| a == "--list");
    let keyframes: usize = args
        .iter()
        .find(|a| !a.starts_with("--"))
        .map_or(Ok(10), |a| a.parse())?;
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let disc = input::load(&root.join("tests/data/disc.svg"))?;
    let mut files = Vec::new();
    svg_files(&root.join("../shared/corpus/resvg-tests"), &mut files);
    files.sort();
    let results: Vec<(PathBuf, Option<svgmorph::quality::Measures>)> = files
        .par_iter()
        .map(|f| {
            let m = (|| {
                let a = input::load(f).ok()?;
                let mut b = disc.clone();
                input::place(&a, &mut b);
                let m = Morph::new(&a.region, &b.region, &Options::default()).ok()?;
                Some(measure(&m, keyframes))
            })();
            (f.clone(), m)
        })
        .collect();
    let morphed: Vec<_> = results
        .iter()
        .filter_map(|(f, m)| m.as_ref().map(|m| (f, m)))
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
        "{} files, {} morph ({} keyframes each)",
        files.len(),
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
    Ok(())
}
