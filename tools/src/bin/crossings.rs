//! Prints where the outline of a morph crosses itself at morph time t.
//!
//! `cargo run --release -p svgmorph-tools --bin crossings -- A.svg B.svg T`

use svgmorph::geometry::crossing_pairs;
use svgmorph::{input, Morph, Options};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: crossings A.svg B.svg T";
    let a = input::load(args.first().ok_or(usage)?.as_ref())?;
    let mut b = input::load(args.get(1).ok_or(usage)?.as_ref())?;
    let t: f64 = args.get(2).ok_or(usage)?.parse()?;
    input::place(&a, &mut b);
    let m = Morph::new(&a.region, &b.region, &Options::default())?;
    let rings = m.rings_at(t);
    for (a, b) in crossing_pairs(&rings) {
        let (r1, r2) = (&rings[a.ring], &rings[b.ring]);
        println!(
            "ring {} edge {} ({:.3},{:.3})-({:.3},{:.3}) crosses ring {} edge {} ({:.3},{:.3})-({:.3},{:.3})",
            a.ring, a.from, r1[a.from].x, r1[a.from].y, r1[a.to].x, r1[a.to].y,
            b.ring, b.from, r2[b.from].x, r2[b.from].y, r2[b.to].x, r2[b.to].y
        );
    }
    Ok(())
}
