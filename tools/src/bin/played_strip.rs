//! Renders what a player shows of written animations: each animated SVG read back
//! ([`svgmorph::quality::played`]), drawn at wall-clock instants 0, 0.2, 0.4, 0.6, 0.8 and 1
//! (straight lines between keyframes, as written), one row per file, into one PNG.
//!
//! `cargo run --release -p svgmorph-tools --bin played_strip -- OUT.png ANIM.svg [ANIM2.svg ...]`
//! (`PLAYED_TIMES=0.3,0.35` and `PLAYED_CELL=600` in the environment choose other instants and
//! a larger cell).

use resvg::tiny_skia::{Color, Pixmap, Transform};
use svgmorph::output::path_data;
use svgmorph::quality::played;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 2 {
        return Err("usage: played_strip OUT.png ANIM.svg [ANIM2.svg ...]".into());
    }
    let cell: u32 = std::env::var("PLAYED_CELL").map_or(Ok(160), |c| c.parse())?;
    let times: Vec<f64> = match std::env::var("PLAYED_TIMES") {
        Ok(t) => t.split(',').map(str::parse).collect::<Result<_, _>>()?,
        Err(_) => vec![0.0, 0.2, 0.4, 0.6, 0.8, 1.0],
    };
    let mut out = Pixmap::new(cell * times.len() as u32, cell * (args.len() - 1) as u32)
        .ok_or("too large")?;
    out.fill(Color::WHITE);
    for (row, file) in args[1..].iter().enumerate() {
        let text = std::fs::read_to_string(file)?;
        let doc = usvg::roxmltree::Document::parse(&text)?;
        let root = doc.root_element();
        let view_box = root.attribute("viewBox").ok_or("no viewBox")?.to_string();
        let fills: Vec<String> = doc
            .descendants()
            .filter(|n| n.has_tag_name("path"))
            .map(|n| n.attribute("fill").unwrap_or("#000").to_string())
            .collect();
        let tracks = played::read(&text)?;
        for (col, &x) in times.iter().enumerate() {
            let paths: String = tracks
                .iter()
                .zip(&fills)
                .map(|(t, fill)| {
                    format!(
                        r#"<path fill="{fill}" fill-rule="nonzero" d="{}"/>"#,
                        path_data(&t.at(x), 4)
                    )
                })
                .collect();
            let svg = format!(
                r#"<svg xmlns="http://www.w3.org/2000/svg" width="{cell}" height="{cell}" viewBox="{view_box}">{paths}</svg>"#
            );
            let tree = usvg::Tree::from_str(&svg, &usvg::Options::default())?;
            let mut pix = Pixmap::new(cell, cell).ok_or("cell")?;
            resvg::render(&tree, Transform::identity(), &mut pix.as_mut());
            out.draw_pixmap(
                (col as u32 * cell) as i32,
                (row as u32 * cell) as i32,
                pix.as_ref(),
                &Default::default(),
                Transform::identity(),
                None,
            );
        }
    }
    out.save_png(&args[0])?;
    Ok(())
}
