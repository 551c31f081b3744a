//! Prints the instants at which a written animation, as a player plays it (rounded numbers,
//! straight lines between keyframes, four instants per keyframe interval), crosses itself
//! properly, with the keyframe interval each falls in and whether the unrounded straight line
//! (or the model) crosses there too: to tell a crossing of rounding from one of keyframe
//! placement.
//!
//! `cargo run --release -p svgmorph-tools --bin played_crossings -- A.svg B.svg [--points N] [--core]
//!  [--draw X OUT.svg X0 Y0 X1 Y1]`

use svgmorph::geometry::crossing_pairs;
use svgmorph::output::smil;
use svgmorph::quality::{crossing_depth, played};
use svgmorph::{input, Morph, Options};

fn proper(rings: &[svgmorph::geometry::Ring], depth: f64) -> usize {
    crossing_pairs(rings)
        .iter()
        .filter(|(e, f)| crossing_depth(rings, e, f) > depth)
        .count()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: played_crossings A.svg B.svg";
    let a = input::load(args.first().ok_or(usage)?.as_ref())?;
    let mut b = input::load(args.get(1).ok_or(usage)?.as_ref())?;
    let view_box = input::place(&a, &mut b);
    let mut options = Options::default();
    if let Some(i) = args.iter().position(|a| a == "--points") {
        options.density = svgmorph::Density::Points(args[i + 1].parse()?);
    }
    let m = Morph::new(&a.region, &b.region, &options)?;
    let mut anim = smil::Animation::default_for(view_box);
    if let Some(i) = args.iter().position(|a| a == "--decimals") {
        anim.decimals = Some(args[i + 1].parse()?);
    }
    let svg = smil::animated_svg_layers(&[(&m, (a.fill, b.fill))], view_box, &anim);
    let tracks = played::read(&svg)?;
    let track = &tracks[0];
    let keys = smil::keyframes(&[&m], view_box, &anim);
    let diag = view_box.width().hypot(view_box.height());
    let depth = 2e-4 * diag;
    println!("{} keyframes", track.key_times.len());
    {
        use svgmorph::geometry::region_area;
        let o = m.overlap();
        println!(
            "areas: core {:.6}, absorbed {:.3e}, grown {:.3e}",
            region_area(&o.core),
            region_area(&o.absorbed),
            region_area(&o.grown)
        );
    }
    // `--draw X OUT.svg X0 Y0 X1 Y1`: the played frame at wall time X (solid) over the model at
    // the same morph time (dashed), and the two keyframes around it (faint), in that window.
    if let Some(i) = args.iter().position(|a| a == "--draw") {
        let v: Vec<f64> = args[i + 1..]
            .iter()
            .enumerate()
            .filter(|&(k, _)| k != 1)
            .take(5)
            .map(|(_, s)| s.parse())
            .collect::<Result<_, _>>()?;
        let x = v[0];
        let (i0, _) = track.interval(x);
        let t = track.morph_time(x, anim.easing);
        let layers = [
            (track.keyframes[i0].clone(), "#bbb", ""),
            (
                track.keyframes[(i0 + 1).min(track.keyframes.len() - 1)].clone(),
                "#dbb",
                "",
            ),
            (m.rings_at(t), "blue", " stroke-dasharray=\"4 4\""),
            (track.at(x), "red", ""),
        ];
        let (x0, y0, x1, y1) = (v[1], v[2], v[3], v[4]);
        let w = (x1 - x0).max(y1 - y0) / 800.0;
        let mut out = format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"{x0} {y0} {} {}\" width=\"1000\" height=\"1000\"><rect x=\"{x0}\" y=\"{y0}\" width=\"{}\" height=\"{}\" fill=\"white\"/>",
            x1 - x0, y1 - y0, x1 - x0, y1 - y0
        );
        for (rings, colour, dash) in layers {
            for r in rings {
                let pts: Vec<String> = r.iter().map(|p| format!("{:.4},{:.4}", p.x, p.y)).collect();
                out += &format!(
                    "<polygon points=\"{}\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"{w}\"{dash} vector-effect=\"non-scaling-stroke\"/>",
                    pts.join(" ")
                );
                for p in &r {
                    out += &format!(
                        "<circle cx=\"{:.4}\" cy=\"{:.4}\" r=\"{}\" fill=\"{colour}\"/>",
                        p.x,
                        p.y,
                        1.5 * w
                    );
                }
            }
        }
        out += "</svg>";
        std::fs::write(&args[i + 2], out)?;
    }
    // `--core`: the instants where the played frame covers less of the core than 0.995, its
    // perimeter excess is over 1.7 or it folds over more than 1e-4 of A ∪ B.
    if args.iter().any(|a| a == "--core") {
        let reference = svgmorph::quality::Reference::new(&m);
        for x in track.instants(4) {
            let t = track.morph_time(x, anim.easing);
            let end = svgmorph::quality::End::Between;
            let pf = reference.frame(t, &track.at(x), end);
            let played = pf.core_coverage;
            if played < 0.995 || pf.perimeter_excess > 1.7 || pf.fold > 1e-4 {
                let mr = m.rings_at(t);
                let pr = track.at(x);
                let apart = mr
                    .iter()
                    .zip(&pr)
                    .flat_map(|(a, b)| a.iter().zip(b).map(|(p, q)| p.distance(*q)))
                    .fold(0.0f64, f64::max);
                println!(
                    "    rings {} / {}, farthest apart {apart:.5}",
                    mr.len(),
                    pr.len()
                );
                let mf = reference.frame(t, &mr, end);
                let model = mf.core_coverage;
                println!(
                    "    perimeter excess played {:.3}, model {:.3}; fold played {:.5}, model {:.5}",
                    pf.perimeter_excess, mf.perimeter_excess, pf.fold, mf.fold
                );
                let (i, s) = track.interval(x);
                println!(
                    "x {x:.5} t {t:.4} interval {i} [{:.5}, {:.5}] s {s:.2}: core played {played:.4}, model {model:.4}",
                    track.key_times[i],
                    track.key_times.get(i + 1).copied().unwrap_or(1.0)
                );
            }
        }
    }
    for x in track.instants(4) {
        let shown = track.at(x);
        let n = proper(&shown, depth);
        if n == 0 {
            continue;
        }
        let (i, s) = track.interval(x);
        let raw: Vec<_> = if s > 0.0 {
            keys.frames[i][0]
                .iter()
                .zip(&keys.frames[i + 1][0])
                .map(|(ra, rb)| ra.iter().zip(rb).map(|(&p, &q)| p.lerp(q, s)).collect())
                .collect()
        } else {
            keys.frames[i][0].clone()
        };
        let t = track.morph_time(x, anim.easing);
        let model = m.rings_at(t);
        println!(
            "x {x:.5} t {t:.4} interval {i} [{:.5}, {:.5}] s {s:.2}: played {n}, unrounded line {} (all {}), model {} (all {})",
            track.key_times[i],
            track.key_times.get(i + 1).copied().unwrap_or(1.0),
            proper(&raw, depth),
            crossing_pairs(&raw).len(),
            proper(&model, depth),
            crossing_pairs(&model).len()
        );
        for (e, f) in crossing_pairs(&shown) {
            if crossing_depth(&shown, &e, &f) > depth {
                let p = shown[e.ring][e.from];
                let q = shown[f.ring][f.from];
                println!(
                    "    ring {} edge {} at ({:.3}, {:.3}) x ring {} edge {} at ({:.3}, {:.3})",
                    e.ring, e.from, p.x, p.y, f.ring, f.from, q.x, q.y
                );
            }
        }
    }
    Ok(())
}
