//! Renders filmstrips of morphs at t = 0, 0.25, 0.5, 0.75, 1 into one PNG: one row per pair,
//! or with `--methods`, one row per method for each pair (a thin grey rule between pairs).
//!
//! `cargo run --release -p svgmorph-tools --bin filmstrip -- [--paths P] [--methods M,M,...] [--motion auto|off|rigid] OUT.png A.svg B.svg [A2.svg B2.svg ...]`
//!
//! A pair that cannot be morphed is reported and left out.

use resvg::tiny_skia::{Color, Pixmap, Rect, Transform};
use svgmorph::output::frames::filmstrip;
use svgmorph::{input, Method, Morph, Motion, Options, PathShape};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let mut shape = PathShape::Auto;
    let mut methods = vec![Method::Auto];
    let mut motion = Motion::Auto;
    while args.first().is_some_and(|a| a.starts_with("--")) && args.len() > 1 {
        match args[0].as_str() {
            "--paths" => {
                shape = match args[1].as_str() {
                    "boundary" => PathShape::Boundary,
                    "taut" => PathShape::Taut,
                    _ => PathShape::Auto,
                }
            }
            "--methods" => {
                methods = args[1]
                    .split(',')
                    .map(str::parse)
                    .collect::<Result<_, _>>()?
            }
            "--motion" => motion = args[1].parse()?,
            other => return Err(format!("unknown option {other}").into()),
        }
        args.drain(..2);
    }
    if args.len() < 3 || args.len().is_multiple_of(2) {
        return Err("usage: filmstrip [--paths P] [--methods M,...] [--motion M] OUT.png A.svg B.svg [A2.svg B2.svg ...]".into());
    }
    let cell = 160;
    let times = [0.0, 0.25, 0.5, 0.75, 1.0];
    let mut rows: Vec<(Pixmap, bool)> = Vec::new();
    for pair in args[1..].chunks(2) {
        let a = input::load(pair[0].as_ref())?;
        let mut b = input::load(pair[1].as_ref())?;
        let vb = input::place(&a, &mut b);
        for (k, &method) in methods.iter().enumerate() {
            match Morph::new(
                &a.region,
                &b.region,
                &Options::default()
                    .with_method(method)
                    .with_shape(shape)
                    .with_motion(motion),
            ) {
                Ok(m) => rows.push((filmstrip(&m, vb, (a.fill, b.fill), &times, cell)?, k == 0)),
                Err(e) => {
                    eprintln!("{} -> {}: {e} (left out)", pair[0], pair[1]);
                    break;
                }
            }
        }
    }
    let w = cell * times.len() as u32;
    let mut out = Pixmap::new(w, (cell * rows.len() as u32).max(1)).ok_or("too large")?;
    out.fill(Color::WHITE);
    for (i, (r, first)) in rows.iter().enumerate() {
        let y = (i as u32 * cell) as i32;
        out.draw_pixmap(
            0,
            y,
            r.as_ref(),
            &Default::default(),
            Default::default(),
            None,
        );
        if *first && i > 0 && methods.len() > 1 {
            let mut paint = resvg::tiny_skia::Paint::default();
            paint.set_color_rgba8(150, 150, 150, 255);
            let rule = Rect::from_xywh(0.0, y as f32, w as f32, 2.0).ok_or("rule")?;
            out.fill_rect(rule, &paint, Transform::identity(), None);
        }
    }
    out.save_png(&args[0])?;
    Ok(())
}
