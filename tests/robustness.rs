//! Robustness: every SVG of resvg's test suite, paired with a disc, either morphs (exact end
//! frames, one command structure in every keyframe) or fails with a one-line message; never a
//! panic, never a hang (each run gets 20 seconds).

mod common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const LIMIT: Duration = Duration::from_secs(20);

enum Outcome {
    Morphed(String),
    Failed(String),
    Broken(String),
}

fn run(file: &Path, disc: &Path) -> Outcome {
    let mut child = Command::new(env!("CARGO_BIN_EXE_svgmorph"))
        .args([
            file.as_os_str(),
            disc.as_os_str(),
            "-o".as_ref(),
            "-".as_ref(),
            "-q".as_ref(),
            "--keyframes".as_ref(),
            "8".as_ref(),
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("runs");
    let start = Instant::now();
    // Read output on threads so a full pipe cannot stall the child.
    let mut so = child.stdout.take().unwrap();
    let mut se = child.stderr.take().unwrap();
    let t_out = std::thread::spawn(move || {
        let mut s = String::new();
        std::io::Read::read_to_string(&mut so, &mut s).ok();
        s
    });
    let t_err = std::thread::spawn(move || {
        let mut s = String::new();
        std::io::Read::read_to_string(&mut se, &mut s).ok();
        s
    });
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break Some(s);
        }
        if start.elapsed() > LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let (out, err) = (t_out.join().unwrap(), t_err.join().unwrap());
    match status.and_then(|s| s.code()) {
        None => Outcome::Broken(format!("hung or killed after {:?}", start.elapsed())),
        Some(0) => Outcome::Morphed(out),
        Some(1) if err.trim_end().lines().count() == 1 && err.starts_with("svgmorph: ") => {
            Outcome::Failed(err)
        }
        Some(c) => Outcome::Broken(format!("exit {c}: {err}")),
    }
}

/// The command letters of a path's data.
fn commands(d: &str) -> String {
    d.chars().filter(|c| c.is_ascii_alphabetic()).collect()
}

fn check_animation(svg: &str) -> Result<(), String> {
    if svg.contains("NaN") || svg.contains("inf") {
        return Err("a number is not finite".into());
    }
    let doc = usvg::roxmltree::Document::parse(svg).map_err(|e| e.to_string())?;
    for anim in doc
        .descendants()
        .filter(|n| n.attribute("attributeName") == Some("d"))
    {
        let values: Vec<&str> = anim.attribute("values").unwrap_or("").split(';').collect();
        let first = commands(values[0]);
        if values.iter().any(|v| commands(v) != first) {
            return Err("keyframes differ in structure".into());
        }
    }
    Ok(())
}

#[test]
fn every_resvg_test_file_morphs_or_fails_cleanly() {
    let files = common::files::svg_files(&common::corpus().join("resvg-tests"));
    assert!(
        files.len() > 1700,
        "the resvg corpus is missing ({} files)",
        files.len()
    );
    let disc = common::data("tests/data/disc.svg");
    let start = Instant::now();
    let chunks: Vec<Vec<PathBuf>> = files
        .chunks(files.len().div_ceil(2))
        .map(|c| c.to_vec())
        .collect();
    let results: Vec<(PathBuf, Outcome)> = std::thread::scope(|s| {
        let handles: Vec<_> = chunks
            .iter()
            .map(|chunk| {
                s.spawn(|| {
                    chunk
                        .iter()
                        .map(|f| (f.clone(), run(f, &disc)))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect()
    });
    let mut reasons: BTreeMap<String, usize> = BTreeMap::new();
    let mut broken = Vec::new();
    let mut morphed = 0;
    for (file, outcome) in &results {
        match outcome {
            Outcome::Morphed(svg) => {
                morphed += 1;
                if let Err(e) = check_animation(svg) {
                    broken.push(format!("{}: {e}", file.display()));
                }
            }
            Outcome::Failed(msg) => {
                let reason = msg.rsplit(": ").next().unwrap_or("").trim().to_string();
                let reason: String = reason
                    .chars()
                    .map(|c| if c.is_ascii_digit() { 'N' } else { c })
                    .collect();
                *reasons.entry(reason).or_default() += 1;
            }
            Outcome::Broken(e) => broken.push(format!("{}: {e}", file.display())),
        }
    }
    eprintln!(
        "{} files in {:.1?}: {morphed} morph, {} fail cleanly",
        results.len(),
        start.elapsed(),
        results.len() - morphed - broken.len()
    );
    for (r, n) in &reasons {
        eprintln!("  {n:5}  {r}");
    }
    assert!(broken.is_empty(), "\n{}", broken.join("\n"));
}

#[test]
fn morphed_resvg_files_have_exact_end_frames() {
    // In-process, on every tenth file: the library's own measures.
    let files = common::files::svg_files(&common::corpus().join("resvg-tests"));
    let disc = svgmorph::input::load(&common::data("tests/data/disc.svg")).unwrap();
    let (mut checked, mut bad) = (0, Vec::new());
    for f in files.iter().step_by(10) {
        let Ok(a) = svgmorph::input::load(f) else {
            continue;
        };
        let mut b = disc.clone();
        svgmorph::input::place(&a, &mut b);
        let Ok(m) = svgmorph::Morph::new(&a.region, &b.region, &svgmorph::Options::default())
        else {
            continue;
        };
        let s =
            svgmorph::quality::summarize(&m, &svgmorph::quality::frames_at(&m, &[0.0, 0.5, 1.0]));
        assert!(s.constant_structure, "{}", f.display());
        // Exact up to resampling: small details under the default 500 points lose a little.
        if s.start_error > 0.01 || s.end_error > 0.01 {
            bad.push(format!(
                "{}: start {:.4}, end {:.4}",
                f.display(),
                s.start_error,
                s.end_error
            ));
        }
        checked += 1;
    }
    assert!(bad.is_empty(), "\n{}", bad.join("\n"));
    assert!(checked > 50, "only {checked} files morphed");
}
