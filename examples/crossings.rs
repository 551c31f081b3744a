//! Prints where the outline of a morph crosses itself at morph time t.
//!
//! `cargo run --release --example crossings -- A.svg B.svg T`

use svgmorph::geometry::polygon::{crossing_pairs, dedup_ring};
use svgmorph::{input, Morph, Options};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: crossings A.svg B.svg T";
    let a = input::load(args.first().ok_or(usage)?.as_ref())?;
    let mut b = input::load(args.get(1).ok_or(usage)?.as_ref())?;
    let t: f64 = args.get(2).ok_or(usage)?.parse()?;
    input::place(&a, &mut b);
    let m = Morph::new(&a.region, &b.region, &Options::default())?;
    // Deduplicated as `crossing_pairs` does, so that its edge indices name these edges.
    let raw = m.rings_at(t);
    let tol = svgmorph::geometry::polygon::bbox(raw.iter().flatten())
        .map_or(0.0, |b| 1e-9 * b.width().hypot(b.height()));
    let rings: Vec<_> = raw.iter().map(|r| dedup_ring(r, tol)).collect();
    for ((ra, ia), (rb, ib)) in crossing_pairs(&rings) {
        let (r1, r2) = (&rings[ra], &rings[rb]);
        println!(
            "ring {ra} edge {ia} ({:.3},{:.3})-({:.3},{:.3}) crosses ring {rb} edge {ib} ({:.3},{:.3})-({:.3},{:.3})",
            r1[ia].x,
            r1[ia].y,
            r1[(ia + 1) % r1.len()].x,
            r1[(ia + 1) % r1.len()].y,
            r2[ib].x,
            r2[ib].y,
            r2[(ib + 1) % r2.len()].x,
            r2[(ib + 1) % r2.len()].y
        );
    }
    Ok(())
}
