//! Morphs a shape into a turned, scaled or moved copy of it: prints the similarity the
//! morph carries the source by (at the start, half way and at the end) and writes the
//! animated SVG. `--rigid` lays the destination onto the source whatever the shapes.
//!
//! `cargo run --release --example turn -- FROM.svg TO.svg OUT.svg [--rigid]`
//! (for example `examples/motion/arrow-up.svg examples/motion/arrow-right.svg`)

use svgmorph::input::Scale;
use svgmorph::output::{smil::Animation, write_atomic};
use svgmorph::{Motion, Options, Scene};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let rigid = args.iter().any(|a| a == "--rigid");
    args.retain(|a| a != "--rigid");
    let [from, to, out] = args.as_slice() else {
        return Err("usage: turn FROM.svg TO.svg OUT.svg [--rigid]".into());
    };
    let scene = Scene::load(from.as_ref(), to.as_ref(), Scale::Fit)?;
    let motion = if rigid { Motion::Rigid } else { Motion::Auto };
    let morphed = scene.morph(&Options::default().with_motion(motion))?;
    for (morph, _) in &morphed.layers {
        match morph.motion() {
            Some(found) => {
                println!(
                    "moves: laid onto the source, the destination covers {:.4} of their union ({:.4} as drawn)",
                    found.iou_aligned, found.iou_drawn
                );
                for t in [0.5, 1.0] {
                    if let Some(carry) = morph.carry(t) {
                        println!("  at t = {t}: {}", carry.describe());
                    }
                }
            }
            None => println!("grows: the shapes are not similar enough to move"),
        }
    }
    let svg = morphed.to_smil(&Animation::default_for(scene.view_box));
    write_atomic(out.as_ref(), svg.as_bytes())?;
    Ok(())
}
