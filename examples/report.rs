//! Prints the quality measures of every pair of the corpus (../shared/corpus/pairs.json).
//!
//! `cargo run --release --example report -- [CORPUS_DIR] [--paths boundary|taut|auto] [--all]`
//!
//! Without `--all` only the pairs whose `needs` is empty are morphed.

use svgmorph::quality::measure;
use svgmorph::{input, Morph, Options, PathShape};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let corpus = args
        .iter()
        .find(|a| !a.starts_with("--") && !["boundary", "taut", "auto"].contains(&a.as_str()))
        .cloned()
        .unwrap_or_else(|| "../shared/corpus".into());
    let all = args.iter().any(|a| a == "--all");
    let shape = match args
        .iter()
        .position(|a| a == "--paths")
        .and_then(|i| args.get(i + 1))
        .map(String::as_str)
    {
        Some("boundary") => PathShape::Boundary,
        Some("taut") => PathShape::Taut,
        _ => PathShape::Auto,
    };
    let text = std::fs::read_to_string(format!("{corpus}/pairs.json"))?;
    let json: serde_json::Value = serde_json::from_str(&text)?;
    println!(
        "{:<52} {:>10} {:>5} {:>9} {:>9} {:>6} {:>7} {:>8} {:>8}",
        "pair", "category", "verts", "start_err", "end_err", "selfx", "core", "outside", "regress"
    );
    for p in json["pairs"].as_array().ok_or("no pairs")? {
        let needs = p["needs"].as_array().map_or(0, |n| n.len());
        if needs > 0 && !all {
            continue;
        }
        let (a, b) = (p["a"].as_str().unwrap_or(""), p["b"].as_str().unwrap_or(""));
        let name = format!("{} -> {}", a, b);
        let result = (|| -> Result<_, svgmorph::Error> {
            let da = input::load(format!("{corpus}/{a}").as_ref())?;
            let mut db = input::load(format!("{corpus}/{b}").as_ref())?;
            input::place(&da, &mut db);
            let m = Morph::new(
                &da.region,
                &db.region,
                &Options {
                    shape,
                    ..Options::default()
                },
            )?;
            Ok(measure(&m, 30))
        })();
        match result {
            Ok(m) => println!(
                "{:<52} {:>10} {:>5} {:>9.5} {:>9.5} {:>3}/{:<2} {:>7.4} {:>8.5} {:>8.5}",
                name,
                p["category"].as_str().unwrap_or(""),
                m.vertices,
                m.start_error,
                m.end_error,
                m.self_intersecting,
                m.frames,
                m.min_core_coverage,
                m.max_outside,
                m.max_regression
            ),
            Err(e) => println!(
                "{:<52} {:>10} error: {e}",
                name,
                p["category"].as_str().unwrap_or("")
            ),
        }
    }
    Ok(())
}
