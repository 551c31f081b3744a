//! Draws the parts of a morph as an SVG: C_out red, C_in blue, v_I0 green, v_I1 orange, and
//! the side split of each chain as black dots. For looking at what the method sees.
//!
//! `cargo run --release -p svgmorph-tools --bin part_svg -- A.svg B.svg OUT.svg`

use svgmorph::{input, stages, Morph, Options};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: part_svg A.svg B.svg OUT.svg";
    let a = input::load(args.first().ok_or(usage)?.as_ref())?;
    let mut b = input::load(args.get(1).ok_or(usage)?.as_ref())?;
    let vb = input::place(&a, &mut b);
    let m = Morph::new(&a.region, &b.region, &Options::default())?;
    let w = vb.width().max(vb.height()) / 400.0;
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"{} {} {} {}\" width=\"800\" height=\"800\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"white\"/>",
        vb.x0, vb.y0, vb.width(), vb.height(), vb.x0, vb.y0, vb.width(), vb.height()
    );
    let line = |pts: &[kurbo::Point], c: &str| {
        let d: Vec<String> = pts
            .iter()
            .map(|p| format!("{:.2},{:.2}", p.x, p.y))
            .collect();
        format!(
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{c}\" stroke-width=\"{w}\"/>",
            d.join(" ")
        )
    };
    let dot = |p: kurbo::Point, c: &str, r: f64| {
        format!(
            "<circle cx=\"{:.2}\" cy=\"{:.2}\" r=\"{}\" fill=\"{c}\"/>",
            p.x,
            p.y,
            r * w
        )
    };
    for p in &m.layout().parts {
        let sp = stages::split_by_geodesic(p);
        s += &line(&p.c_out, "red");
        s += &line(&p.c_in, "blue");
        s += &dot(p.c_out[0], "green", 4.0);
        s += &dot(p.c_out[p.c_out.len() - 1], "orange", 4.0);
        s += &dot(p.c_out[sp.out.min(p.c_out.len() - 1)], "black", 3.0);
        s += &dot(p.c_in[sp.inner.min(p.c_in.len() - 1)], "black", 3.0);
    }
    s += "</svg>";
    std::fs::write(&args[2], s)?;
    Ok(())
}
