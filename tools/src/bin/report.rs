//! Prints the quality measures of the corpus pairs (tests/corpus/pairs.json by default), per pair and
//! as mean and worst per category, for each method.
//!
//! `cargo run --release -p svgmorph-tools --bin report -- [CORPUS_DIR] [--method M] [--paths P] [--all]
//!  [--write-thresholds FILE]`
//!
//! Without `--method` every method is reported (auto, perimeter, projection, midpoint, depth). Without
//! `--all` only the pairs whose `needs` is empty are morphed. `--paths` takes boundary, taut or
//! auto. `--write-thresholds FILE` writes, for every growth and curled pair and every method,
//! the measures now reached with a small margin: `tests/quality.rs` fails when a later change
//! does worse than that file says. Growth is measured (`Motion::Off`: similar shapes, such as
//! the two discs, would move instead).

use std::collections::BTreeMap;
use svgmorph::quality::{measure, Measures};
use svgmorph::{input, Method, Morph, Motion, Options, PathShape};

const METHODS: [(&str, Method); 5] = [
    ("auto", Method::Auto),
    ("perimeter", Method::Perimeter),
    ("projection", Method::Projection),
    ("midpoint", Method::Midpoint),
    ("depth", Method::Depth),
];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let value = |flag: &str| {
        args.iter()
            .position(|a| a == flag)
            .and_then(|i| args.get(i + 1))
            .cloned()
    };
    let flags_with_values = ["--method", "--paths", "--write-thresholds"];
    let corpus = args
        .iter()
        .enumerate()
        .find(|(i, a)| {
            !a.starts_with("--") && (*i == 0 || !flags_with_values.contains(&args[i - 1].as_str()))
        })
        .map(|(_, a)| a.clone())
        .unwrap_or_else(|| "tests/corpus".into());
    let thresholds = value("--write-thresholds");
    let all = args.iter().any(|a| a == "--all") || thresholds.is_some();
    let methods: Vec<(&str, Method)> = match value("--method") {
        Some(m) => {
            let method: Method = m.parse()?;
            METHODS.into_iter().filter(|x| x.1 == method).collect()
        }
        None => METHODS.to_vec(),
    };
    let shape = match value("--paths").as_deref() {
        Some("boundary") => PathShape::Boundary,
        Some("taut") => PathShape::Taut,
        _ => PathShape::Auto,
    };
    let text = std::fs::read_to_string(format!("{corpus}/pairs.json"))?;
    let json: serde_json::Value = serde_json::from_str(&text)?;
    let mut bless = serde_json::Map::new();
    for (method_name, method) in methods {
        println!("\n## method {method_name}\n");
        println!(
            "{:<52} {:>10} {:>5} {:>5} {:>9} {:>9} {:>6} {:>7} {:>8} {:>8}",
            "pair",
            "category",
            "verts",
            "const",
            "start_err",
            "end_err",
            "selfx",
            "core",
            "outside",
            "regress"
        );
        let mut by_category: BTreeMap<String, Vec<Measures>> = BTreeMap::new();
        let mut blessed = serde_json::Map::new();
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
                let options = Options::default()
                    .with_method(method)
                    .with_shape(shape)
                    .with_motion(Motion::Off);
                let m = Morph::new(&da.region, &db.region, &options)?;
                Ok(measure(&m, 30))
            })();
            let guarded = category == "growth" || category == "curled";
            match result {
                Ok(m) => {
                    println!(
                        "{:<52} {:>10} {:>5} {:>5} {:>9.5} {:>9.5} {:>3}/{:<2} {:>7.4} {:>8.5} {:>8.5}",
                        name,
                        category,
                        m.vertices,
                        if m.constant_structure { "yes" } else { "NO" },
                        m.start_error,
                        m.end_error,
                        m.self_intersecting,
                        m.frames,
                        m.min_core_coverage,
                        m.max_outside,
                        m.max_regression
                    );
                    if guarded {
                        blessed.insert(name, limits(&m));
                    }
                    by_category.entry(category).or_default().push(m);
                }
                Err(e) => {
                    println!("{name:<52} {category:>10} error: {e}");
                    if guarded {
                        blessed.insert(name, serde_json::json!({ "morphs": false }));
                    }
                }
            }
        }
        bless.insert(method_name.into(), blessed.into());
        summary(&by_category);
    }
    if let Some(file) = thresholds {
        let text = serde_json::to_string_pretty(&serde_json::Value::Object(bless))?;
        std::fs::write(&file, text + "\n")?;
        println!("\nwrote {file}");
    }
    Ok(())
}

/// The limits a later morph of the pair must keep: today's measures with a margin of one
/// keyframe for crossings and of 0.2 % (of the areas measured) for the rest.
fn limits(m: &Measures) -> serde_json::Value {
    let up = |v: f64| (v + 0.002).min(1.0);
    serde_json::json!({
        "morphs": true,
        "max_end_error": up(m.start_error.max(m.end_error)),
        "max_self_intersecting": (m.self_intersecting + 1).min(m.frames),
        "min_core_coverage": (m.min_core_coverage - 0.002).max(0.0),
        "max_outside": up(m.max_outside),
        "max_regression": up(m.max_regression),
    })
}

fn summary(by_category: &BTreeMap<String, Vec<Measures>>) {
    println!("\nper category (mean / worst):");
    println!(
        "{:<12} {:>5} {:>19} {:>15} {:>17} {:>17} {:>17}",
        "category", "pairs", "end_err", "selfx share", "core", "outside", "regress"
    );
    for (cat, ms) in by_category {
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
}
