//! Prints the quality measures of the corpus pairs (../shared/corpus/pairs.json), per pair and
//! as mean and worst per category.
//!
//! `cargo run --release --example report -- [CORPUS_DIR] [--method M] [--paths P] [--all]`
//!
//! Without `--all` only the pairs whose `needs` is empty are morphed. `--method` takes
//! perimeter, midpoint, projection or auto (the default); `--paths` boundary, taut or auto.

use std::collections::BTreeMap;
use svgmorph::quality::{measure, Measures};
use svgmorph::{input, Method, Morph, Options, PathShape};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let value = |flag: &str| {
        args.iter()
            .position(|a| a == flag)
            .and_then(|i| args.get(i + 1))
            .cloned()
    };
    let flags_with_values = ["--method", "--paths"];
    let corpus = args
        .iter()
        .enumerate()
        .find(|(i, a)| {
            !a.starts_with("--") && (*i == 0 || !flags_with_values.contains(&args[i - 1].as_str()))
        })
        .map(|(_, a)| a.clone())
        .unwrap_or_else(|| "../shared/corpus".into());
    let all = args.iter().any(|a| a == "--all");
    let method: Method = value("--method").map_or(Ok(Method::Auto), |m| m.parse())?;
    let shape = match value("--paths").as_deref() {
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
    let mut by_category: BTreeMap<String, Vec<Measures>> = BTreeMap::new();
    for p in json["pairs"].as_array().ok_or("no pairs")? {
        let needs = p["needs"].as_array().map_or(0, |n| n.len());
        if needs > 0 && !all {
            continue;
        }
        let (a, b) = (p["a"].as_str().unwrap_or(""), p["b"].as_str().unwrap_or(""));
        let category = p["category"].as_str().unwrap_or("").to_string();
        let name = format!("{a} -> {b}");
        let result = (|| -> Result<_, svgmorph::Error> {
            let da = input::load(format!("{corpus}/{a}").as_ref())?;
            let mut db = input::load(format!("{corpus}/{b}").as_ref())?;
            input::place(&da, &mut db);
            let options = Options {
                method,
                shape,
                ..Options::default()
            };
            let m = Morph::new(&da.region, &db.region, &options)?;
            Ok(measure(&m, 30))
        })();
        match result {
            Ok(m) => {
                println!(
                    "{:<52} {:>10} {:>5} {:>9.5} {:>9.5} {:>3}/{:<2} {:>7.4} {:>8.5} {:>8.5}",
                    name,
                    category,
                    m.vertices,
                    m.start_error,
                    m.end_error,
                    m.self_intersecting,
                    m.frames,
                    m.min_core_coverage,
                    m.max_outside,
                    m.max_regression
                );
                by_category.entry(category).or_default().push(m);
            }
            Err(e) => println!("{name:<52} {category:>10} error: {e}"),
        }
    }
    println!("\nper category (mean / worst):");
    println!(
        "{:<12} {:>5} {:>19} {:>15} {:>17} {:>17} {:>17}",
        "category", "pairs", "end_err", "selfx share", "core", "outside", "regress"
    );
    for (cat, ms) in &by_category {
        let n = ms.len() as f64;
        let stat = |f: &dyn Fn(&Measures) -> f64, worst_is_max: bool| {
            let v: Vec<f64> = ms.iter().map(f).collect();
            let mean = v.iter().sum::<f64>() / n;
            let worst = if worst_is_max {
                v.iter().copied().fold(f64::MIN, f64::max)
            } else {
                v.iter().copied().fold(f64::MAX, f64::min)
            };
            format!("{mean:.5} / {worst:.5}")
        };
        println!(
            "{:<12} {:>5} {:>19} {:>15} {:>17} {:>17} {:>17}",
            cat,
            ms.len(),
            stat(&|m| m.start_error.max(m.end_error), true),
            stat(&|m| m.self_intersecting as f64 / m.frames as f64, true),
            stat(&|m| m.min_core_coverage, false),
            stat(&|m| m.max_outside, true),
            stat(&|m| m.max_regression, true),
        );
    }
    Ok(())
}
