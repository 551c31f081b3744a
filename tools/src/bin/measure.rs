//! Prints the quality measures of one morph over its keyframes, at a chosen density: for
//! checking large inputs, where the report's corpus pairs are small.
//!
//! `cargo run --release -p svgmorph-tools --bin measure -- A.svg B.svg [--points N] [--method M]
//!  [--paths P] [--keyframes K] [--frames]`
//!
//! `--frames` prints the measures of every keyframe first.

use svgmorph::quality::measure;
use svgmorph::{input, Density, Method, Morph, Options, PathShape};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: measure A.svg B.svg [--points N] [--method M] [--paths P] [--keyframes K] [--frames]";
    let value = |flag: &str| {
        args.iter()
            .position(|a| a == flag)
            .and_then(|i| args.get(i + 1))
            .cloned()
    };
    let a = input::load(args.first().ok_or(usage)?.as_ref())?;
    let mut b = input::load(args.get(1).ok_or(usage)?.as_ref())?;
    input::place(&a, &mut b);
    let mut options = Options::default();
    if let Some(n) = value("--points") {
        options.density = Density::Points(n.parse()?);
    }
    if let Some(m) = value("--method") {
        options.method = m.parse::<Method>()?;
    }
    options.shape = match value("--paths").as_deref() {
        Some("boundary") => PathShape::Boundary,
        Some("taut") => PathShape::Taut,
        _ => PathShape::Auto,
    };
    let keyframes: usize = value("--keyframes").map_or(Ok(30), |k| k.parse())?;
    let m = Morph::new(&a.region, &b.region, &options)?;
    if args.iter().any(|a| a == "--frames") {
        for f in svgmorph::quality::frames(&m, keyframes) {
            println!(
                "t {:.4}  crossings {}  core {:.4}  outside {:.4}  fold {:.5}  absorbed left {:.4}  grown {:.4}  perimeter {:.3}",
                f.t, f.crossings, f.core_coverage, f.outside, f.fold, f.absorbed_left, f.grown_so_far, f.perimeter_excess
            );
        }
    }
    println!("{:#?}", measure(&m, keyframes));
    Ok(())
}
