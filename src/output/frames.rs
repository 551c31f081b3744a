//! PNG frames rendered with resvg, one per keyframe, on all cores.

use super::smil::{static_svg_layers, Layer};
use super::write_atomic_unsynced;
use crate::error::{Error, Result};
use crate::input::Paint;
use crate::timeline::{key_times, Easing};
use crate::Morph;
use kurbo::Rect;
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// Renders one frame of the morph at morph time `t` into a pixmap of `size` pixels; the view box
/// is fitted and centred.
pub fn render(
    morph: &Morph,
    view_box: Rect,
    fills: (Paint, Paint),
    t: f64,
    size: (u32, u32),
) -> Result<resvg::tiny_skia::Pixmap> {
    render_layers(&[(morph, fills)], view_box, t, size)
}

/// Renders several morphs (drawn in order) at morph time `t`, like [`render`].
pub fn render_layers(
    layers: &[Layer],
    view_box: Rect,
    t: f64,
    size: (u32, u32),
) -> Result<resvg::tiny_skia::Pixmap> {
    let svg = static_svg_layers(layers, view_box, t, 6);
    let tree = usvg::Tree::from_str(&svg, &usvg::Options::default())
        .map_err(|e| Error::Internal(format!("rendering a frame: {e}")))?;
    let mut pixmap =
        resvg::tiny_skia::Pixmap::new(size.0.max(1), size.1.max(1)).ok_or_else(|| {
            Error::Invalid {
                setting: "size",
                message: format!("frame size {}x{} is too large", size.0, size.1),
            }
        })?;
    let s = tree.size();
    let scale = (size.0 as f32 / s.width()).min(size.1 as f32 / s.height());
    let (dx, dy) = (
        (size.0 as f32 - s.width() * scale) / 2.0,
        (size.1 as f32 - s.height() * scale) / 2.0,
    );
    let ts = resvg::tiny_skia::Transform::from_row(scale, 0.0, 0.0, scale, dx, dy);
    resvg::render(&tree, ts, &mut pixmap.as_mut());
    Ok(pixmap)
}

/// Writes `count` frames `frame-0000.png`, … into `dir` (created if missing), evenly spaced in
/// wall time with the given easing, calling `done` after each frame is written (from any
/// thread, in any order: for a progress bar); returns the files written. Frames of an earlier
/// run beyond `count` (`frame-NNNN.png` with a higher number) are removed once the new ones are
/// written, so the folder holds one animation.
pub fn write_frames(
    layers: &[Layer],
    view_box: Rect,
    dir: &Path,
    count: usize,
    easing: Easing,
    size: (u32, u32),
    done: &(dyn Fn() + Sync),
) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|source| Error::Io {
        path: dir.to_path_buf(),
        source,
    })?;
    let written: Vec<PathBuf> = key_times(count)
        .into_par_iter()
        .enumerate()
        .map(|(i, x)| {
            let pixmap = render_layers(layers, view_box, easing.apply(x), size)?;
            let path = dir.join(format!("frame-{i:04}.png"));
            let png = pixmap.encode_png().map_err(|e| Error::Encoding {
                format: "PNG",
                path: Some(path.to_path_buf()),
                reason: e.to_string(),
            })?;
            write_atomic_unsynced(&path, &png)?;
            done();
            Ok(path)
        })
        .collect::<Result<_>>()?;
    remove_stale_frames(dir, written.len())?;
    Ok(written)
}

/// Removes `frame-NNNN.png` files numbered `count` or more from `dir`.
fn remove_stale_frames(dir: &Path, count: usize) -> Result<()> {
    let io = |source| Error::Io {
        path: dir.to_path_buf(),
        source,
    };
    for entry in std::fs::read_dir(dir).map_err(io)? {
        let entry = entry.map_err(io)?;
        let name = entry.file_name();
        let Some(n) = name
            .to_str()
            .and_then(|n| n.strip_prefix("frame-"))
            .and_then(|n| n.strip_suffix(".png"))
            .filter(|n| n.len() >= 4 && n.bytes().all(|b| b.is_ascii_digit()))
            .and_then(|n| n.parse::<usize>().ok())
        else {
            continue;
        };
        if n >= count && entry.file_type().is_ok_and(|t| t.is_file()) {
            std::fs::remove_file(entry.path()).map_err(|source| Error::Io {
                path: entry.path(),
                source,
            })?;
        }
    }
    Ok(())
}

/// Renders the morph at the given morph times side by side, `cell` pixels square each, on a
/// white background: a filmstrip to look at.
pub fn filmstrip(
    morph: &Morph,
    view_box: Rect,
    fills: (Paint, Paint),
    times: &[f64],
    cell: u32,
) -> Result<resvg::tiny_skia::Pixmap> {
    let w = cell * times.len() as u32;
    let mut strip =
        resvg::tiny_skia::Pixmap::new(w.max(1), cell.max(1)).ok_or_else(|| Error::Invalid {
            setting: "size",
            message: "filmstrip too large".into(),
        })?;
    strip.fill(resvg::tiny_skia::Color::WHITE);
    for (i, &t) in times.iter().enumerate() {
        let frame = render(morph, view_box, fills, t, (cell, cell))?;
        strip.draw_pixmap(
            (i as u32 * cell) as i32,
            0,
            frame.as_ref(),
            &resvg::tiny_skia::PixmapPaint::default(),
            resvg::tiny_skia::Transform::identity(),
            None,
        );
    }
    Ok(strip)
}
