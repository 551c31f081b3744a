//! Prints the quality measures of every keyframe of one morph.
//!
//! `cargo run --release -p svgmorph-tools --bin frames -- A.svg B.svg [KEYFRAMES] [boundary|taut|auto]`

use svgmorph::{input, Morph, Options, PathShape};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: frames A.svg B.svg [KEYFRAMES] [boundary|taut|auto]";
    let a = input::load(args.first().ok_or(usage)?.as_ref())?;
    let mut b = input::load(args.get(1).ok_or(usage)?.as_ref())?;
    let n = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(30);
    let shape = match args.get(3).map(String::as_str) {
        Some("boundary") => PathShape::Boundary,
        Some("taut") => PathShape::Taut,
        _ => PathShape::Auto,
    };
    input::place(&a, &mut b);
    let m = Morph::new(&a.region, &b.region, &Options::default().with_shape(shape))?;
    println!(
        "{:>6} {:>6} {:>8} {:>8} {:>8} {:>8} {:>8}",
        "t", "cross", "core", "outside", "P left", "Q grown", "end_err"
    );
    for f in svgmorph::quality::frames(&m, n) {
        println!(
            "{:>6.3} {:>6} {:>8.4} {:>8.5} {:>8.4} {:>8.4} {:>8.5}",
            f.t,
            f.crossings,
            f.core_coverage,
            f.outside,
            f.absorbed_left,
            f.grown_so_far,
            f.end_error
        );
    }
    Ok(())
}
