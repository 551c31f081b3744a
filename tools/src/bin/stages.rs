//! Times the stages of one run: parse, morph, write (for finding where the time goes).
//!
//! `cargo run --release -p svgmorph-tools --bin stages -- A.svg B.svg POINTS`

use std::time::Instant;
use svgmorph::output::smil;
use svgmorph::{input, Density, Morph, Options};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: stages A.svg B.svg POINTS";
    let n: usize = args.get(2).ok_or(usage)?.parse()?;
    let t0 = Instant::now();
    let (fa, fb) = (args.first().ok_or(usage)?, args.get(1).ok_or(usage)?);
    // As the command line tool reads them: both at once.
    let (a, b) = rayon::join(|| input::load(fa.as_ref()), || input::load(fb.as_ref()));
    let (a, mut b) = (a?, b?);
    let vb = input::place(&a, &mut b);
    let t1 = Instant::now();
    let options = Options::default().with_density(Density::Points(n));
    let m = Morph::new(&a.region, &b.region, &options)?;
    let t2 = Instant::now();
    let anim = smil::Animation {
        keyframes: 60,
        placement: smil::Placement::Adaptive,
        duration: 2.0,
        repeat: smil::Repeat::Count(1.0),
        easing: svgmorph::Easing::EaseInOut,
        decimals: None,
        curves: false,
    };
    let svg = smil::animated_svg(&m, vb, (a.fill, b.fill), &anim);
    let t3 = Instant::now();
    println!(
        "parse {:.2} ms, morph {:.2} ms, write {:.2} ms ({} bytes)",
        (t1 - t0).as_secs_f64() * 1e3,
        (t2 - t1).as_secs_f64() * 1e3,
        (t3 - t2).as_secs_f64() * 1e3,
        svg.len()
    );
    Ok(())
}
