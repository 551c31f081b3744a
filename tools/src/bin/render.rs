//! Renders any SVG file to PNG with resvg (for looking at debugging output).
//!
//! `cargo run --release -p svgmorph-tools --bin render -- IN.svg OUT.png`

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let data = std::fs::read(args.first().ok_or("usage: render IN.svg OUT.png")?)?;
    let tree = usvg::Tree::from_data(&data, &usvg::Options::default())?;
    let size = tree.size().to_int_size();
    let mut pixmap = resvg::tiny_skia::Pixmap::new(size.width(), size.height()).ok_or("empty")?;
    resvg::render(
        &tree,
        resvg::tiny_skia::Transform::default(),
        &mut pixmap.as_mut(),
    );
    pixmap.save_png(args.get(1).ok_or("usage: render IN.svg OUT.png")?)?;
    Ok(())
}
