//! Draws the rings of a morph at time t, each ring in its own colour, over the core (grey;
//! the frame's fill light blue over it, so bare core shows plain grey),
//! within a window: for looking at where in-between outlines meet. Where the rings' winding
//! number is neither 0 nor the fill's sign (a fold) is filled red, on a 400-row grid of the
//! window, and the frame's area and exact fold area are printed.
//!
//! `cargo run --release -p svgmorph-tools --bin frame_svg -- A.svg B.svg T OUT.svg [X0 Y0 X1 Y1] [--method M]`

use svgmorph::{input, Morph, Options};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: frame_svg A.svg B.svg T OUT.svg [X0 Y0 X1 Y1] [--method M]";
    let mut options = Options::default();
    if let Some(i) = args.iter().position(|a| a == "--method") {
        let m = args.get(i + 1).ok_or(usage)?.parse::<svgmorph::Method>()?;
        options = options.with_method(m);
        args.drain(i..i + 2);
    }
    let a = input::load(args.first().ok_or(usage)?.as_ref())?;
    let mut b = input::load(args.get(1).ok_or(usage)?.as_ref())?;
    let t: f64 = args.get(2).ok_or(usage)?.parse()?;
    let out = args.get(3).ok_or(usage)?;
    let vb = input::place(&a, &mut b);
    let (x0, y0, x1, y1) = if args.len() >= 8 {
        let v: Vec<f64> = args[4..8]
            .iter()
            .map(|s| s.parse())
            .collect::<Result<_, _>>()?;
        (v[0], v[1], v[2], v[3])
    } else {
        (vb.x0, vb.y0, vb.x1, vb.y1)
    };
    let m = Morph::new(&a.region, &b.region, &options)?;
    let w = (x1 - x0).max(y1 - y0) / 800.0;
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"{x0} {y0} {} {}\" width=\"1000\" height=\"1000\"><rect x=\"{x0}\" y=\"{y0}\" width=\"{}\" height=\"{}\" fill=\"white\"/>",
        x1 - x0, y1 - y0, x1 - x0, y1 - y0
    );
    let poly = |pts: &[kurbo::Point], fill: &str, stroke: &str| {
        let d: Vec<String> = pts
            .iter()
            .map(|p| format!("{:.3},{:.3}", p.x, p.y))
            .collect();
        format!(
            "<polygon points=\"{}\" fill=\"{fill}\" stroke=\"{stroke}\" stroke-width=\"{w}\"/>",
            d.join(" ")
        )
    };
    for r in m.overlap().core.iter().flatten() {
        s += &poly(r, "#ddd", "none");
    }
    let rings = m.rings_at(t);
    // The frame filled (nonzero, as the written file is) in a light blue over the core:
    // bare core shows plain grey.
    s += &format!(
        "<path d=\"{}\" fill=\"rgba(0,120,255,0.25)\" fill-rule=\"nonzero\"/>",
        svgmorph::output::path_data(&rings, 4)
    );
    let colours = [
        "red", "blue", "green", "orange", "purple", "brown", "magenta", "teal",
    ];
    for (i, r) in rings.iter().enumerate() {
        s += &poly(r, "none", colours[i % colours.len()]);
        for p in r {
            s += &format!(
                "<circle cx=\"{:.3}\" cy=\"{:.3}\" r=\"{}\" fill=\"{}\"/>",
                p.x,
                p.y,
                1.5 * w,
                colours[i % colours.len()]
            );
        }
    }
    // Where the winding number is neither 0 nor the fill's sign (a fold), on a 400-row grid:
    // red squares.
    let total: f64 = rings
        .iter()
        .map(|r| svgmorph::geometry::signed_area(r))
        .sum();
    let sign = if total >= 0.0 { 1 } else { -1 };
    eprintln!(
        "area {total:.5}, fold {:.5}",
        svgmorph::quality::fold_area(&rings)
    );
    let step = (x1 - x0).max(y1 - y0) / 400.0;
    for iy in 0..400 {
        for ix in 0..400 {
            let p = kurbo::Point::new(x0 + (ix as f64 + 0.5) * step, y0 + (iy as f64 + 0.5) * step);
            let w: i32 = rings.iter().map(|r| winding(r, p)).sum();
            if w != 0 && w != sign {
                s += &format!(
                    "<rect x=\"{:.4}\" y=\"{:.4}\" width=\"{step}\" height=\"{step}\" fill=\"rgba(255,0,0,0.6)\"/>",
                    p.x - step / 2.0,
                    p.y - step / 2.0
                );
            }
        }
    }
    s += "</svg>";
    std::fs::write(out, s)?;
    Ok(())
}

/// Winding number of a ring round a point (counter-clockwise in y-up terms counts +1, as
/// `signed_area` does).
fn winding(ring: &[kurbo::Point], p: kurbo::Point) -> i32 {
    let mut w = 0;
    for (i, a) in ring.iter().enumerate() {
        let b = ring[(i + 1) % ring.len()];
        let cross = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
        if a.y <= p.y && b.y > p.y && cross > 0.0 {
            w += 1;
        } else if a.y > p.y && b.y <= p.y && cross < 0.0 {
            w -= 1;
        }
    }
    w
}
