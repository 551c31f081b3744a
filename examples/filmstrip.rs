//! Renders filmstrips of morphs at t = 0, 0.25, 0.5, 0.75, 1, one row per pair, into one PNG.
//!
//! `cargo run --release --example filmstrip -- [--paths boundary|taut|auto] OUT.png A.svg B.svg [A2.svg B2.svg ...]`

use svgmorph::output::frames::filmstrip;
use svgmorph::{input, Morph, Options};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let mut shape = svgmorph::PathShape::Auto;
    if args.first().map(String::as_str) == Some("--paths") && args.len() > 1 {
        shape = match args[1].as_str() {
            "boundary" => svgmorph::PathShape::Boundary,
            "taut" => svgmorph::PathShape::Taut,
            _ => svgmorph::PathShape::Auto,
        };
        args.drain(..2);
    }
    if args.len() < 3 || args.len().is_multiple_of(2) {
        return Err("usage: filmstrip OUT.png A.svg B.svg [A2.svg B2.svg ...]".into());
    }
    let cell = 160;
    let times = [0.0, 0.25, 0.5, 0.75, 1.0];
    let rows: Vec<_> = args[1..]
        .chunks(2)
        .map(|pair| -> Result<_, Box<dyn std::error::Error>> {
            let a = input::load(pair[0].as_ref())?;
            let mut b = input::load(pair[1].as_ref())?;
            let vb = input::place(&a, &mut b);
            let m = Morph::new(
                &a.region,
                &b.region,
                &Options {
                    shape,
                    ..Options::default()
                },
            )?;
            Ok(filmstrip(&m, vb, (a.fill, b.fill), &times, cell)?)
        })
        .collect::<Result<_, _>>()?;
    let w = cell * times.len() as u32;
    let mut out = resvg::tiny_skia::Pixmap::new(w, cell * rows.len() as u32).ok_or("too large")?;
    for (i, r) in rows.iter().enumerate() {
        out.draw_pixmap(
            0,
            (i as u32 * cell) as i32,
            r.as_ref(),
            &Default::default(),
            Default::default(),
            None,
        );
    }
    out.save_png(&args[0])?;
    Ok(())
}
