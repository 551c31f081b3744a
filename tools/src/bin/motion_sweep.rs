//! Morphs random icons into turned, scaled and moved copies of themselves and measures what a
//! player plays: whether the morph moved, the worst intersection over union of an in-between
//! (4 instants per keyframe interval, as written) with the source carried by the interpolated
//! similarity, the end errors, and the alignment's share of the time.
//!
//! `cargo run --release -p svgmorph-tools --bin motion_sweep -- [--icons N] [--seed S] [--list] FOLDER...`
//!
//! `--list` prints each copy's alignment, end errors and size.
//!
//! Each copy is turned by an angle drawn from (−180°, 180°], scaled by a factor drawn
//! log-uniformly from [0.3, 3] and moved by up to a third of the viewBox, about the viewBox's
//! centre.

#[path = "../../../tests/common/motion.rs"]
mod motion;

use motion::{copy_of, end_errors, iou, worst_played_iou};
use std::path::PathBuf;
use std::time::Instant;
use svgmorph::output::smil::Animation;
use svgmorph::quality::played;
use svgmorph::{Options, Scene};

/// A small seeded generator (splitmix64).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let (mut icons, mut seed) = (100usize, 1u64);
    let verbose = args.iter().any(|a| a == "--list");
    args.retain(|a| a != "--list");
    while args.first().is_some_and(|a| a.starts_with("--")) && args.len() > 1 {
        match args[0].as_str() {
            "--icons" => icons = args[1].parse()?,
            "--seed" => seed = args[1].parse()?,
            other => return Err(format!("unknown option {other}").into()),
        }
        args.drain(..2);
    }
    let mut files: Vec<PathBuf> = Vec::new();
    for dir in &args {
        let mut here: Vec<PathBuf> = std::fs::read_dir(dir)?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "svg"))
            .collect();
        here.sort();
        files.extend(here);
    }
    if files.is_empty() {
        return Err("usage: motion_sweep [--icons N] [--seed S] FOLDER...".into());
    }
    let mut rng = Rng(seed);
    let (mut moved, mut grew, mut failed) = (0, 0, 0);
    let mut worst_ious: Vec<(f64, String)> = Vec::new();
    let mut worst_end: f64 = 0.0;
    let (mut align_time, mut morph_time) = (0.0, 0.0);
    for _ in 0..icons {
        let file = &files[(rng.next() * files.len() as f64) as usize % files.len()];
        let source = std::fs::read_to_string(file)?;
        let angle = 360.0 * rng.next() - 180.0;
        let scale = (0.3f64.ln() + rng.next() * (3.0f64 / 0.3).ln()).exp();
        let Ok(scene0) = Scene::from_svg(&source, &source) else {
            continue;
        };
        let c = 0.5 * scene0.view_box.height();
        let (dx, dy) = ((rng.next() - 0.5) * 0.66 * c, (rng.next() - 0.5) * 0.66 * c);
        let transform = format!(
            "translate({} {}) rotate({angle:.2}) scale({scale:.3}) translate(-{c} -{c})",
            c + dx,
            c + dy
        );
        let name = format!(
            "{} turned {angle:.1}°, scaled {scale:.2}, moved ({dx:.1}, {dy:.1})",
            file.display()
        );
        let Some(copy) = copy_of(&source, &transform) else {
            continue;
        };
        let scene = Scene::from_svg(&source, &copy)?;
        let t0 = Instant::now();
        let morphed = match scene.morph(&Options::default()) {
            Ok(m) => m,
            Err(e) => {
                failed += 1;
                println!("refused: {name}: {e}");
                continue;
            }
        };
        morph_time += t0.elapsed().as_secs_f64();
        let morph = &morphed.layers[0].0;
        let t1 = Instant::now();
        let _ =
            svgmorph::stages::decide(svgmorph::Motion::Auto, morph.source(), morph.destination());
        align_time += t1.elapsed().as_secs_f64();
        match morph.motion() {
            Some(_) => moved += 1,
            None => {
                grew += 1;
                println!(
                    "grew: {name} (as drawn IoU {:.4})",
                    iou(morph.source(), morph.destination())
                );
            }
        }
        let ends = end_errors(morph);
        worst_end = worst_end.max(ends[0]).max(ends[1]);
        if verbose {
            let m = morph.motion();
            println!(
                "{name}: aligned {:.5} ({} overlays), ends {:.5} / {:.5}, {} vertices, {} parts",
                m.map_or(0.0, |m| m.iou_aligned),
                m.map_or(0, |m| m.evaluations),
                ends[0],
                ends[1],
                morph.vertex_count(),
                morph.layout().parts.len()
            );
        }
        let anim = Animation::default_for(scene.view_box);
        let tracks = played::read(&morphed.to_smil(&anim))?;
        let (worst, _) = worst_played_iou(morph, &tracks[0], anim.easing, 4);
        worst_ious.push((worst, name));
    }
    worst_ious.sort_by(|a, b| a.0.total_cmp(&b.0));
    let n = worst_ious.len().max(1);
    let below = worst_ious.iter().filter(|w| w.0 < 0.95).count();
    println!(
        "{} copies: {moved} moved, {grew} grew, {failed} refused; worst IoU with the carried source: median {:.4}, worst {:.4}; {below} under 0.95; worst end error {:.5}",
        worst_ious.len(),
        worst_ious.get(n / 2).map_or(0.0, |w| w.0),
        worst_ious.first().map_or(0.0, |w| w.0),
        worst_end
    );
    for (v, name) in worst_ious.iter().take(5) {
        println!("  {v:.4}  {name}");
    }
    println!(
        "alignment {:.1} ms a copy, the whole morph {:.1} ms ({:.0} %)",
        1e3 * align_time / n as f64,
        1e3 * morph_time / n as f64,
        100.0 * align_time / morph_time.max(1e-12)
    );
    Ok(())
}
