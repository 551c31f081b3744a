//! The floor under the whole `svgmorph` process: parse both files as it does, resample each
//! one's first outline to the same number of points, and write `KEYFRAMES` keyframes of the
//! plain blend of vertex i with vertex i (no core, no paths, no checks), in the same number
//! format, to a file. No morph of these inputs can cost less in this process; comparing its
//! time with the real one's tells how much of the run is the morph itself.
//!
//! `cargo run --release -p svgmorph-tools --bin floor -- A.svg B.svg POINTS OUT [KEYFRAMES]`

use rayon::prelude::*;
use svgmorph::geometry::resample_chain_to;
use svgmorph::input;
use svgmorph::output::path_data;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: floor A.svg B.svg POINTS OUT [KEYFRAMES]";
    let n: usize = args.get(2).ok_or(usage)?.parse()?;
    let out = args.get(3).ok_or(usage)?;
    let keyframes: usize = args.get(4).map_or(Ok(60), |k| k.parse())?;
    let (fa, fb) = (args.first().ok_or(usage)?, args.get(1).ok_or(usage)?);
    // Both files at once, and the keyframes on both cores, as svgmorph does.
    let (a, b) = rayon::join(|| input::load(fa.as_ref()), || input::load(fb.as_ref()));
    let (a, mut b) = (a?, b?);
    input::place(&a, &mut b);
    let ring = |region: &svgmorph::geometry::Region| -> Result<Vec<kurbo::Point>, &str> {
        let mut r = region
            .first()
            .and_then(|shape| shape.first())
            .ok_or("no outline")?
            .clone();
        r.push(r[0]);
        let mut r = resample_chain_to(&r, n);
        r.pop();
        Ok(r)
    };
    let (ra, rb) = (ring(&a.region)?, ring(&b.region)?);
    let mut svg = String::from("<svg xmlns=\"http://www.w3.org/2000/svg\"><path d=\"\">");
    svg.push_str("<animate attributeName=\"d\" values=\"");
    let frames: Vec<String> = (0..keyframes)
        .into_par_iter()
        .map(|k| {
            let t = k as f64 / (keyframes - 1).max(1) as f64;
            let frame: Vec<kurbo::Point> = ra.iter().zip(&rb).map(|(p, q)| p.lerp(*q, t)).collect();
            path_data(&[frame], 2)
        })
        .collect();
    for f in frames {
        svg.push_str(&f);
        svg.push(';');
    }
    svg.push_str("\"/></path></svg>");
    std::fs::write(out, svg)?;
    Ok(())
}
