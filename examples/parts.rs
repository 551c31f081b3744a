//! Prints the parts of a morph: kind, C_out and C_in vertex counts, the split, the path shape.
//!
//! `cargo run --release --example parts -- A.svg B.svg`

use svgmorph::{distance, input, Morph, Options};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let a = input::load(args.first().ok_or("usage: parts A.svg B.svg")?.as_ref())?;
    let mut b = input::load(args.get(1).ok_or("usage: parts A.svg B.svg")?.as_ref())?;
    input::place(&a, &mut b);
    let m = Morph::new(&a.region, &b.region, &Options::default())?;
    for (i, (p, pp)) in m.layout.parts.iter().zip(&m.parts).enumerate() {
        let s = distance::split_by_geodesic(p);
        println!(
            "part {i}: {:?} c_out {} c_in {} split {:?} paths {:?} from ({:.1},{:.1}) to ({:.1},{:.1})",
            p.kind, p.c_out.len(), p.c_in.len(), s, pp.shape, pp.v0.x, pp.v0.y, pp.v1.x, pp.v1.y
        );
    }
    Ok(())
}
