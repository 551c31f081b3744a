//! Morphs one SVG file into another and writes its frames as PNG images (rendered with resvg on
//! every core), as `svgmorph FROM TO --frames DIR` does.
//!
//! `cargo run --release --example png_frames -- FROM.svg TO.svg DIR [COUNT]`

use svgmorph::input::Scale;
use svgmorph::output::frames::write_frames;
use svgmorph::{Easing, Options, Scene};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (from, to, dir) = match args.as_slice() {
        [from, to, dir, ..] => (from, to, dir),
        _ => return Err("usage: png_frames FROM.svg TO.svg DIR [COUNT]".into()),
    };
    let count: usize = args.get(3).map_or(Ok(30), |c| c.parse())?;
    let scene = Scene::load(from.as_ref(), to.as_ref(), Scale::Fit)?;
    let morphed = scene.morph(&Options::default())?;
    let written = write_frames(
        &morphed.layers(),
        scene.view_box,
        dir.as_ref(),
        count,
        Easing::EaseInOut,
        (256, 256),
        &|| {},
    )?;
    println!("wrote {} frames into {dir}", written.len());
    Ok(())
}
