//! Benchmarks of the pipeline's stages and the whole morph, on a real pair and on a generated
//! long spiral, at several vertex counts.
//!
//! `cargo bench --bench pipeline`
#![allow(missing_docs)] // criterion's macros generate undocumented functions

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use std::hint::black_box;
use svgmorph::geometry::{Point, Region};
use svgmorph::{input, Density, Morph, Options};

/// A disc and a disc with a spiral arm of `turns` turns growing out of it.
fn spiral_pair(turns: f64) -> (Region, Region) {
    let disc = |r: f64| -> Vec<Point> {
        (0..720)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / 720.0;
                Point::new(100.0 + r * a.cos(), 100.0 + r * a.sin())
            })
            .collect()
    };
    // The arm: an Archimedean spiral band of width 3 starting at the disc's rim.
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
    let a = vec![vec![disc(40.0)]];
    let b = svgmorph::overlap::boolean(
        &a,
        &vec![vec![band]],
        i_overlay::core::overlay_rule::OverlayRule::Union,
    );
    (a, b)
}

fn corpus_pair() -> Option<(Region, Region)> {
    let c = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let a = input::load(&c.join("body.svg")).ok()?;
    let mut b = input::load(&c.join("tentacles.svg")).ok()?;
    input::place(&a, &mut b);
    Some((a.region, b.region))
}

fn whole_morph(c: &mut Criterion) {
    let mut g = c.benchmark_group("morph");
    g.sample_size(10);
    // The spiral's outline is long: under 1,000 points its disc is too coarse to trace.
    let pairs = [
        ("tentacles", corpus_pair(), vec![200usize, 2000]),
        ("spiral", Some(spiral_pair(3.0)), vec![2000, 8000]),
    ];
    for (name, pair, counts) in pairs {
        let Some((a, b)) = pair else { continue };
        for points in counts {
            let options = Options {
                density: Density::Points(points),
                ..Options::default()
            };
            g.bench_with_input(BenchmarkId::new(name, points), &points, |bench, _| {
                bench.iter(|| Morph::new(black_box(&a), black_box(&b), &options).unwrap())
            });
        }
    }
    g.finish();
}

fn stages(c: &mut Criterion) {
    let mut g = c.benchmark_group("stages");
    g.sample_size(10);
    let svg = std::fs::read(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/tentacles.svg"),
    )
    .unwrap();
    g.bench_function("parse+flatten tentacles.svg", |bench| {
        bench.iter(|| input::parse(black_box(&svg), std::path::Path::new("t.svg")).unwrap())
    });
    let (a, b) = spiral_pair(3.0);
    g.bench_function("overlap spiral", |bench| {
        bench.iter(|| svgmorph::overlap::overlap(black_box(&a), black_box(&b)))
    });
    let m = Morph::new(
        &a,
        &b,
        &Options {
            density: Density::Points(2000),
            ..Options::default()
        },
    )
    .unwrap();
    g.bench_function("rings_at spiral 2000", |bench| {
        bench.iter(|| m.rings_at(black_box(0.37)))
    });
    let anim = svgmorph::output::smil::Animation {
        keyframes: 60,
        duration: 2.0,
        repeat: svgmorph::output::smil::Repeat::Count(1.0),
        easing: svgmorph::Easing::EaseInOut,
        decimals: 2,
    };
    let vb = kurbo::Rect::new(0.0, 0.0, 200.0, 200.0);
    let paint = input::Paint::default();
    g.bench_function("write 60 keyframes spiral 2000", |bench| {
        bench.iter(|| svgmorph::output::smil::animated_svg(&m, vb, (paint, paint), &anim))
    });
    g.finish();
}

criterion_group!(benches, whole_morph, stages);
criterion_main!(benches);
