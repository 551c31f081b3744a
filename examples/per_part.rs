//! Chooses the path method per part: the parts of the destination that grow use Depth growing
//! (a front at one depth inside the part), the parts of the source that are absorbed use the
//! paper's Perimeter matching; then prints what each part got and writes the animated SVG.
//!
//! `cargo run --release --example per_part -- FROM.svg TO.svg OUT.svg`

use svgmorph::input;
use svgmorph::output::{smil, write_atomic};
use svgmorph::stages::PartKind;
use svgmorph::{Method, Morph, Options};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [from, to, out] = args.as_slice() else {
        return Err("usage: per_part FROM.svg TO.svg OUT.svg".into());
    };
    let a = input::load(from.as_ref())?;
    let mut b = input::load(to.as_ref())?;
    let view_box = input::place(&a, &mut b);
    let morph = Morph::with_methods(
        &a.region,
        &b.region,
        &Options::default(),
        |_, part| match part.kind {
            PartKind::Grown => Method::Depth,
            PartKind::Absorbed => Method::Perimeter,
        },
    )?;
    for (i, choice) in morph.choices().iter().enumerate() {
        println!("part {i}: area {:.1}, {}", choice.area, choice.used);
    }
    let layers: Vec<smil::Layer> = vec![(&morph, (a.fill, b.fill))];
    let anim = smil::Animation::default_for(view_box);
    let svg = smil::animated_svg_layers(&layers, view_box, &anim);
    write_atomic(out.as_ref(), svg.as_bytes())?;
    Ok(())
}
