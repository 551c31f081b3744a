//! Benchmarks of the pipeline's stages and the whole morph at about 200, 2,000, 20,000 and
//! 200,000 vertices, on a generated disc → star, a generated long spiral arm and a real pair,
//! and of PNG frames against resvg's own render and encode of the same frames.
//!
//! `cargo bench --bench pipeline` (all), or e.g. `cargo bench --bench pipeline -- stages/`
#![allow(missing_docs)] // criterion's macros generate undocumented functions

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use std::hint::black_box;
use svgmorph::geometry::{Point, Region};
use svgmorph::output::smil::{animated_svg, static_svg, Animation, Repeat};
use svgmorph::{input, Density, Easing, Morph, Options};

const SIZES: [usize; 4] = [200, 2_000, 20_000, 200_000];

fn ring(n: usize, radius: impl Fn(f64) -> f64) -> Vec<Point> {
    (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            let r = radius(a);
            Point::new(100.0 + r * a.cos(), 100.0 + r * a.sin())
        })
        .collect()
}

/// A disc and a five-pointed star that cross it, as SVG documents of `n` vertices each.
fn disc_star_svg(n: usize) -> (String, String) {
    let doc = |pts: Vec<Point>| {
        let d: Vec<String> = pts
            .iter()
            .map(|p| format!("{:.4} {:.4}", p.x, p.y))
            .collect();
        format!(
            r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 200"><path d="M{}Z"/></svg>"#,
            d.join(" L")
        )
    };
    (
        doc(ring(n, |_| 50.0)),
        doc(ring(n, |a| 50.0 + 22.0 * (5.0 * a + 0.3).sin())),
    )
}

fn disc_star(n: usize) -> (Region, Region) {
    (
        vec![vec![ring(n, |_| 50.0)]],
        vec![vec![ring(n, |a| 50.0 + 22.0 * (5.0 * a + 0.3).sin())]],
    )
}

/// A disc and a disc with a spiral arm of three turns growing out of it.
fn spiral_pair() -> (Region, Region) {
    let turns = 3.0;
    let steps = (turns * 720.0) as usize;
    let arm = |off: f64| -> Vec<Point> {
        (0..=steps)
            .map(|i| {
                let a = std::f64::consts::TAU * turns * i as f64 / steps as f64;
                let r = 38.0 + 8.0 * a / std::f64::consts::TAU + off;
                Point::new(100.0 + r * a.cos(), 100.0 + r * a.sin())
            })
            .collect()
    };
    let mut band = arm(0.0);
    band.extend(arm(3.0).into_iter().rev());
    let a = vec![vec![ring(720, |_| 40.0)]];
    let b = svgmorph::geometry::boolean(
        &a,
        &vec![vec![band]],
        i_overlay::core::overlay_rule::OverlayRule::Union,
    );
    (a, b)
}

/// Two files of the repository (paths from its root), the second placed onto the first.
fn file_pair(a: &str, b: &str) -> Option<(Region, Region)> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let a = input::load(&root.join(a)).ok()?;
    let mut b = input::load(&root.join(b)).ok()?;
    input::place(&a, &mut b);
    Some((a.region, b.region))
}

fn corpus_pair() -> Option<(Region, Region)> {
    file_pair("examples/body.svg", "examples/tentacles.svg")
}

/// Ionicons' heart-half into Heroicons' cursor-arrow-rays: a taut path of one part's
/// candidates had an edge 10⁻¹⁴ long, over which the exact overlay of auto's scoring took four
/// seconds (now under a quarter of one).
fn near_duplicate_pair() -> Option<(Region, Region)> {
    file_pair(
        "tests/corpus/icons/ionicons/heart-half.svg",
        "tests/corpus/icons/heroicons/cursor-arrow-rays.svg",
    )
}

/// Heroicons' cursor-arrow-rays into its document-plus: auto's scoring of a Perimeter
/// candidate whose outline runs along C_in, where i_overlay's default precision split segments
/// round after round (several seconds an overlay, the whole morph minutes).
fn along_c_in_pair() -> Option<(Region, Region)> {
    file_pair(
        "tests/corpus/icons/heroicons/cursor-arrow-rays.svg",
        "tests/corpus/icons/heroicons/document-plus.svg",
    )
}

fn options(points: usize) -> Options {
    Options::default().with_density(Density::Points(points))
}

fn anim() -> Animation {
    Animation {
        keyframes: 60,
        placement: svgmorph::output::smil::Placement::Adaptive,
        duration: 2.0,
        repeat: Repeat::Count(1.0),
        easing: Easing::EaseInOut,
        decimals: None,
        curves: false,
    }
}

fn whole_morph(c: &mut Criterion) {
    let mut g = c.benchmark_group("morph");
    g.sample_size(10);
    let tentacles = corpus_pair();
    let spiral = spiral_pair();
    for n in SIZES {
        let (a, b) = disc_star(n);
        g.bench_with_input(BenchmarkId::new("disc-star", n), &n, |bench, &n| {
            bench.iter(|| Morph::new(black_box(&a), black_box(&b), &options(n)).unwrap())
        });
        // The spiral's outline is long: under 2,000 points its arm is too coarse to trace.
        if n >= 2_000 {
            g.bench_with_input(BenchmarkId::new("spiral", n), &n, |bench, &n| {
                bench.iter(|| Morph::new(&spiral.0, &spiral.1, &options(n)).unwrap())
            });
        }
        if let Some((a, b)) = tentacles.as_ref().filter(|_| n <= 20_000) {
            g.bench_with_input(BenchmarkId::new("tentacles", n), &n, |bench, &n| {
                bench.iter(|| Morph::new(a, b, &options(n)).unwrap())
            });
        }
    }
    if let Some((a, b)) = near_duplicate_pair() {
        g.bench_function(
            "heart-half -> cursor-arrow-rays (default density)",
            |bench| bench.iter(|| Morph::new(&a, &b, &Options::default()).unwrap()),
        );
    }
    if let Some((a, b)) = along_c_in_pair() {
        g.bench_function(
            "cursor-arrow-rays -> document-plus (default density)",
            |bench| bench.iter(|| Morph::new(&a, &b, &Options::default()).unwrap()),
        );
    }
    g.finish();
}

fn stages(c: &mut Criterion) {
    let mut g = c.benchmark_group("stages");
    g.sample_size(10);
    for n in SIZES {
        let (sa, _) = disc_star_svg(n);
        g.bench_with_input(BenchmarkId::new("parse+flatten", n), &n, |bench, _| {
            bench.iter(|| input::parse(black_box(sa.as_bytes()), "a.svg".as_ref()).unwrap())
        });
        let (a, b) = disc_star(n);
        g.bench_with_input(BenchmarkId::new("overlap", n), &n, |bench, _| {
            bench.iter(|| svgmorph::stages::overlap(black_box(&a), black_box(&b)))
        });
        let ov = svgmorph::stages::overlap(&a, &b);
        g.bench_with_input(BenchmarkId::new("core+parts", n), &n, |bench, _| {
            bench.iter(|| svgmorph::stages::layout(black_box(&ov)).unwrap())
        });
        let m = Morph::new(&a, &b, &options(n)).unwrap();
        g.bench_with_input(BenchmarkId::new("rings_at", n), &n, |bench, _| {
            bench.iter(|| m.rings_at(black_box(0.37)))
        });
        let vb = kurbo::Rect::new(0.0, 0.0, 200.0, 200.0);
        let paint = input::Paint::default();
        g.bench_with_input(BenchmarkId::new("write 60 keyframes", n), &n, |bench, _| {
            bench.iter(|| animated_svg(&m, vb, (paint, paint), &anim()))
        });
    }
    g.finish();
}

/// svgmorph's 60 PNG frames, written, against resvg alone rendering and encoding the same 60
/// frames (their SVG prepared beforehand) and not writing them, both on every core.
fn frames(c: &mut Criterion) {
    use rayon::prelude::*;
    let mut g = c.benchmark_group("frames");
    g.sample_size(10);
    let Some((a, b)) = corpus_pair() else { return };
    let m = Morph::new(&a, &b, &Options::default()).unwrap();
    let vb = kurbo::Rect::new(0.0, 0.0, 200.0, 200.0);
    let paint = input::Paint::default();
    let size = (512, 512);
    let dir = tempfile::tempdir().unwrap();
    g.bench_function("svgmorph 60 frames 512px written", |bench| {
        bench.iter(|| {
            svgmorph::output::frames::write_frames(
                &[(&m, (paint, paint))],
                vb,
                dir.path(),
                60,
                Easing::EaseInOut,
                size,
                &|| {},
            )
            .unwrap()
        })
    });
    g.bench_function("svgmorph 60 frames 512px not written", |bench| {
        bench.iter(|| {
            svgmorph::key_times(60).into_par_iter().for_each(|x| {
                let layers = [(&m, (paint, paint))];
                let t = Easing::EaseInOut.apply(x);
                let pixmap = svgmorph::output::frames::render_layers(&layers, vb, t, size).unwrap();
                black_box(pixmap.encode_png().unwrap());
            })
        })
    });
    let svgs: Vec<String> = svgmorph::key_times(60)
        .into_iter()
        .map(|x| static_svg(&m, vb, (paint, paint), Easing::EaseInOut.apply(x), 6))
        .collect();
    g.bench_function("resvg alone 60 frames 512px", |bench| {
        bench.iter(|| {
            svgs.par_iter().for_each(|svg| {
                let tree = usvg::Tree::from_str(svg, &usvg::Options::default()).unwrap();
                let mut pixmap = resvg::tiny_skia::Pixmap::new(size.0, size.1).unwrap();
                let s = tree.size();
                let scale = (size.0 as f32 / s.width()).min(size.1 as f32 / s.height());
                let ts = resvg::tiny_skia::Transform::from_scale(scale, scale);
                resvg::render(&tree, ts, &mut pixmap.as_mut());
                black_box(pixmap.encode_png().unwrap());
            })
        })
    });
    g.finish();
}

/// Alignment (`align::decide`, what `--motion auto` adds to every morph) against the whole
/// morph at the default density: a fish into the fish turned by 90° (similar: the full search
/// runs, then the morph moves), and the disc into the star (the moments differ; the search
/// stops there) and body into tentacles (dissimilar).
fn motion(c: &mut Criterion) {
    use svgmorph::{stages::decide, Motion};
    let mut g = c.benchmark_group("motion");
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/corpus/fontawesome");
    let load = |name: &str| input::load(&dir.join(name)).ok();
    let mut pairs: Vec<(&str, Region, Region)> = Vec::new();
    if let (Some(a), Some(mut b)) = (load("fish.svg"), load("fish-rotated.svg")) {
        input::place(&a, &mut b);
        pairs.push(("fish turned", a.region, b.region));
    }
    let (da, db) = disc_star(2_000);
    pairs.push(("disc star", da, db));
    pairs.extend(corpus_pair().map(|(a, b)| ("body tentacles", a, b)));
    for (name, a, b) in &pairs {
        g.bench_function(format!("align {name}"), |bench| {
            bench.iter(|| black_box(decide(Motion::Auto, a, b)))
        });
        g.bench_function(format!("morph {name}"), |bench| {
            bench.iter(|| black_box(Morph::new(a, b, &Options::default()).unwrap()))
        });
    }
    g.finish();
}

criterion_group!(benches, whole_morph, stages, frames, motion);
criterion_main!(benches);
