//! The three path methods and the automatic choice, over the corpus.

mod common;

use svgmorph::quality::{frames_at, measure, summarize, Measures};
use svgmorph::{Method, Morph, Options};

fn morph_with(pair: &common::Pair, method: Method) -> svgmorph::Result<Morph> {
    let a = svgmorph::input::load(&common::corpus().join(&pair.a))?;
    let mut b = svgmorph::input::load(&common::corpus().join(&pair.b))?;
    svgmorph::input::place(&a, &mut b);
    Morph::new(
        &a.region,
        &b.region,
        &Options::default().with_method(method),
    )
}

#[test]
fn every_method_keeps_end_frames_exact_and_structure_constant() {
    for method in [
        Method::Perimeter,
        Method::Midpoint,
        Method::Projection,
        Method::Auto,
    ] {
        let mut morphed = 0;
        for pair in common::pairs() {
            let Ok(m) = morph_with(&pair, method) else {
                // The paper's own case must morph with every method.
                assert!(!pair.needs.is_empty(), "{method:?} refused {}", pair.name());
                continue;
            };
            morphed += 1;
            let s = summarize(&m, &frames_at(&m, &[0.0, 0.3, 0.7, 1.0]));
            assert!(s.constant_structure, "{method:?} {}", pair.name());
            assert!(
                s.start_error < 0.005,
                "{method:?} {}: start {}",
                pair.name(),
                s.start_error
            );
            assert!(
                s.end_error < 0.005,
                "{method:?} {}: end {}",
                pair.name(),
                s.end_error
            );
        }
        assert!(morphed >= 20, "{method:?}: only {morphed} pairs morphed");
    }
}

/// Each measure as "lower is better".
fn costs(m: &Measures) -> [f64; 4] {
    [
        m.self_intersecting as f64 / m.frames as f64,
        1.0 - m.min_core_coverage,
        m.max_outside,
        m.max_regression,
    ]
}

#[test]
fn auto_is_within_one_percent_of_the_best_single_method() {
    let names = [
        "self-intersecting share",
        "core loss",
        "outside",
        "regression",
    ];
    for pair in common::pairs().into_iter().filter(|p| p.needs.is_empty()) {
        let auto = costs(&measure(&morph_with(&pair, Method::Auto).unwrap(), 30));
        let mut best = [f64::INFINITY; 4];
        for method in [Method::Perimeter, Method::Midpoint, Method::Projection] {
            let c = costs(&measure(&morph_with(&pair, method).unwrap(), 30));
            for k in 0..4 {
                best[k] = best[k].min(c[k]);
            }
        }
        for k in 0..4 {
            assert!(
                auto[k] <= best[k] + 0.01,
                "{}: auto's {} is {:.4}, the best method's {:.4}",
                pair.name(),
                names[k],
                auto[k],
                best[k]
            );
        }
    }
}

#[test]
fn a_caller_can_choose_the_method_per_part() {
    let pair = common::pairs()
        .into_iter()
        .find(|p| p.b.ends_with("tentacles.svg"))
        .unwrap();
    let a = svgmorph::input::load(&common::corpus().join(&pair.a)).unwrap();
    let b = svgmorph::input::load(&common::corpus().join(&pair.b)).unwrap();
    let m = Morph::with_methods(&a.region, &b.region, &Options::default(), |i, _| {
        if i == 0 {
            Method::Projection
        } else {
            Method::Perimeter
        }
    })
    .unwrap();
    assert!(matches!(
        m.choices()[0].used,
        svgmorph::stages::Used::Projection(_)
    ));
    assert!(m.choices()[1..]
        .iter()
        .all(|c| matches!(c.used, svgmorph::stages::Used::Perimeter(_))));
}

#[test]
fn a_shape_morphs_from_and_to_nothing() {
    let square = svgmorph::geometry::rectangle(0.0, 0.0, 10.0, 10.0);
    for (a, b) in [(square.clone(), Vec::new()), (Vec::new(), square.clone())] {
        let m = Morph::new(&a, &b, &Options::default()).unwrap();
        let s = summarize(&m, &frames_at(&m, &[0.0, 0.5, 1.0]));
        assert!(s.constant_structure);
        let (full, empty) = if a.is_empty() { (1.0, 0.0) } else { (0.0, 1.0) };
        let area = |t: f64| svgmorph::geometry::signed_area(&m.rings_at(t)[0]).abs();
        assert!(
            (area(full) - 100.0).abs() < 1e-6 && area(empty) < 1e-9,
            "{} {}",
            area(full),
            area(empty)
        );
        assert!(area(0.5) > 0.0 && area(0.5) < 100.0);
    }
}

#[test]
fn a_hole_shrinks_onto_a_smaller_hole_inside_it() {
    // A square with a large square hole into an overlapping square with a small round hole
    // inside the first one's: the grown part fills the core's hole round a hole of its own,
    // and must leave that hole open at the end (as an island it was filled there).
    let a = r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 24 24">
        <path fill-rule="evenodd" d="M2 2h18v18h-18z M7 7h8v8h-8z"/></svg>"#;
    let b = r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 24 24">
        <path fill-rule="evenodd" d="M4 3h18v18h-18z M11 12.5a1.5 1.5 0 1 0 0 .01z"/></svg>"#;
    grows_exactly(a, b);
}

#[test]
fn a_part_filling_a_hole_of_the_core_keeps_all_its_holes() {
    // A square with two small holes into a square frame whose hole holds both: the source's
    // middle fills the core's hole round two holes of its own. The second hole was joined to
    // the first's slit walked the wrong way, filled at the start (source off by 2 %).
    let a = r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 24 24">
        <path fill-rule="evenodd" d="M2 2h20v20h-20z M7 10h3v4h-3z M14 10h3v4h-3z"/></svg>"#;
    let b = r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 24 24">
        <path fill-rule="evenodd" d="M2 2h20v20h-20z M5 5h14v14h-14z"/></svg>"#;
    grows_exactly(a, b);
}

/// Morphs the documents `a` into `b` (growth only, no motion) and checks one command
/// structure throughout and both ends within 0.2 % of the inputs.
fn grows_exactly(a: &str, b: &str) {
    let morphed = svgmorph::Scene::from_svg(a, b)
        .and_then(|s| s.morph(&Options::default().with_motion(svgmorph::Motion::Off)))
        .expect("morphs");
    let m = &morphed.layers[0].0;
    let s = summarize(m, &frames_at(m, &[0.0, 0.25, 0.5, 0.75, 1.0]));
    assert!(s.constant_structure);
    assert!(
        s.start_error < 0.002 && s.end_error < 0.002,
        "ends off by {} and {}",
        s.start_error,
        s.end_error
    );
}
