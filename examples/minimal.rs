//! The smallest program that morphs one SVG file into another and writes the animated SVG,
//! with the command line's defaults.
//!
//! `cargo run --release --example minimal -- FROM.svg TO.svg OUT.svg`

use svgmorph::input::Scale;
use svgmorph::output::{smil::Animation, write_atomic};
use svgmorph::{Options, Scene};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [from, to, out] = args.as_slice() else {
        return Err("usage: minimal FROM.svg TO.svg OUT.svg".into());
    };
    let scene = Scene::load(from.as_ref(), to.as_ref(), Scale::Fit)?;
    let morphed = scene.morph(&Options::default())?;
    let svg = morphed.to_smil(&Animation::default_for(scene.view_box));
    write_atomic(out.as_ref(), svg.as_bytes())?;
    Ok(())
}
