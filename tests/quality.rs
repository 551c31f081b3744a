//! The quality guard: every growth and curled pair of the corpus, with every method, must do at
//! least as well as `tests/quality-thresholds.json` says (today's measures with a small margin,
//! written by `cargo run --release -p svgmorph-tools --bin report -- --write-thresholds
//! tests/quality-thresholds.json`). A pair listed as morphing must still morph. Growth is
//! measured (`Motion::Off`: the two discs, the same disc moved, would slide; motion has
//! `tests/motion.rs`).

mod common;

use svgmorph::quality::measure;
use svgmorph::{input, Method, Morph, Motion, Options};

#[test]
fn growth_and_curled_pairs_do_not_get_worse() {
    let path = common::data("tests/quality-thresholds.json");
    let text = std::fs::read_to_string(&path).expect("the thresholds file");
    let limits: serde_json::Value = serde_json::from_str(&text).expect("thresholds are JSON");
    let pairs: Vec<_> = common::pairs()
        .into_iter()
        .filter(|p| p.category == "growth" || p.category == "curled")
        .collect();
    assert!(
        pairs.len() >= 8,
        "pairs.json lost its growth and curled pairs"
    );
    let mut failures = Vec::new();
    let mut checked = 0;
    for method_name in ["auto", "perimeter", "projection", "midpoint", "depth"] {
        let method: Method = method_name.parse().unwrap();
        let table = &limits[method_name];
        assert!(table.is_object(), "no thresholds for {method_name}");
        for pair in &pairs {
            let name = pair.name();
            let limit = &table[&name];
            assert!(
                limit.is_object(),
                "no thresholds for {name} ({method_name})"
            );
            let result = (|| -> svgmorph::Result<_> {
                let a = input::load(&common::corpus().join(&pair.a))?;
                let mut b = input::load(&common::corpus().join(&pair.b))?;
                input::place(&a, &mut b);
                let options = Options::default()
                    .with_method(method)
                    .with_motion(Motion::Off);
                Ok(measure(&Morph::new(&a.region, &b.region, &options)?, 30))
            })();
            let m = match (result, limit["morphs"].as_bool() == Some(true)) {
                (Ok(m), true) => m,
                (Err(e), true) => {
                    failures.push(format!("{name} ({method_name}) no longer morphs: {e}"));
                    continue;
                }
                // Pairs that did not morph when the file was written are not guarded yet.
                (_, false) => continue,
            };
            checked += 1;
            let f = |key: &str| {
                limit[key]
                    .as_f64()
                    .unwrap_or_else(|| panic!("{name}: {key}"))
            };
            let mut bad = Vec::new();
            if !m.constant_structure {
                bad.push("the vertex count changes".to_string());
            }
            let end = m.start_error.max(m.end_error);
            if end > f("max_end_error") {
                bad.push(format!("end error {end:.5} > {:.5}", f("max_end_error")));
            }
            if m.self_intersecting as f64 > f("max_self_intersecting") {
                bad.push(format!(
                    "{} self-intersecting keyframes > {}",
                    m.self_intersecting,
                    f("max_self_intersecting")
                ));
            }
            if m.min_core_coverage < f("min_core_coverage") {
                bad.push(format!(
                    "core coverage {:.4} < {:.4}",
                    m.min_core_coverage,
                    f("min_core_coverage")
                ));
            }
            if m.max_outside > f("max_outside") {
                bad.push(format!(
                    "outside {:.5} > {:.5}",
                    m.max_outside,
                    f("max_outside")
                ));
            }
            if m.max_regression > f("max_regression") {
                bad.push(format!(
                    "regression {:.5} > {:.5}",
                    m.max_regression,
                    f("max_regression")
                ));
            }
            if !bad.is_empty() {
                failures.push(format!("{name} ({method_name}): {}", bad.join("; ")));
            }
        }
    }
    assert!(
        checked >= 24,
        "only {checked} pair-method morphs were checked"
    );
    assert!(
        failures.is_empty(),
        "worse than the thresholds:\n{}",
        failures.join("\n")
    );
}
