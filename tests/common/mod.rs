//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod files;
pub mod motion;

use std::path::PathBuf;
use svgmorph::{input, Morph, Options};

/// The project's root, found at run time (cargo sets `CARGO_MANIFEST_DIR` for the tests it
/// runs; a test binary run by hand from the root finds it as the current folder).
pub fn root() -> PathBuf {
    std::env::var_os("CARGO_MANIFEST_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| std::env::current_dir().expect("a current folder"))
}

/// A file or folder the tests read, under the project's root; a missing one is named.
pub fn data(rel: &str) -> PathBuf {
    let p = root().join(rel);
    assert!(
        p.exists(),
        "test data missing: {} (the tests read it from the repository)",
        p.display()
    );
    p
}

/// The corpus of shapes the tests morph, `tests/corpus` (copied with its licences; see its
/// README).
pub fn corpus() -> PathBuf {
    data("tests/corpus")
}

/// One pair of pairs.json.
pub struct Pair {
    pub a: String,
    pub b: String,
    pub category: String,
    pub needs: Vec<String>,
}

impl Pair {
    pub fn name(&self) -> String {
        format!("{} -> {}", self.a, self.b)
    }
}

/// Every pair of pairs.json.
pub fn pairs() -> Vec<Pair> {
    let text = std::fs::read_to_string(corpus().join("pairs.json")).expect("pairs.json");
    let json: serde_json::Value = serde_json::from_str(&text).expect("pairs.json is JSON");
    json["pairs"]
        .as_array()
        .expect("pairs")
        .iter()
        .map(|p| Pair {
            a: p["a"].as_str().unwrap().to_string(),
            b: p["b"].as_str().unwrap().to_string(),
            category: p["category"].as_str().unwrap().to_string(),
            needs: p["needs"]
                .as_array()
                .unwrap()
                .iter()
                .map(|n| n.as_str().unwrap().to_string())
                .collect(),
        })
        .collect()
}

/// Loads and places a pair, as the command line does.
pub fn load(pair: &Pair) -> (input::Document, input::Document, kurbo::Rect) {
    let a = input::load(&corpus().join(&pair.a)).expect("source loads");
    let mut b = input::load(&corpus().join(&pair.b)).expect("destination loads");
    let vb = input::place(&a, &mut b);
    (a, b, vb)
}

/// The morph of a pair with default options.
pub fn morph(
    pair: &Pair,
) -> svgmorph::Result<(Morph, input::Document, input::Document, kurbo::Rect)> {
    let a = input::load(&corpus().join(&pair.a))?;
    let mut b = input::load(&corpus().join(&pair.b))?;
    let vb = input::place(&a, &mut b);
    let m = Morph::new(&a.region, &b.region, &Options::default())?;
    Ok((m, a, b, vb))
}
