//! Animated raster images: GIF and APNG, the morph rendered with resvg on all cores, one image
//! per frame, evenly spaced in wall time.
//!
//! GIF has one bit of transparency, so its frames are drawn over a background (white unless
//! told otherwise); APNG keeps full transparency unless a background is given. Each frame is
//! shown for the duration divided by the frame count; GIF counts delays in hundredths of a
//! second, so its delays are rounded so that they add up to the duration.

use super::smil::{Layer, Repeat};
use crate::error::{Error, Result};
use crate::timeline::{key_times, Easing};
use kurbo::Rect;
use rayon::prelude::*;
use resvg::tiny_skia::{Color, Pixmap};

/// How an animated image is drawn and timed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Raster {
    /// Number of frames (at least 2), the first at the source and the last at the destination.
    pub frames: usize,
    /// Seconds the whole morph takes.
    pub duration: f64,
    /// How often it plays.
    pub repeat: Repeat,
    /// Wall time to morph time.
    pub easing: Easing,
    /// Image size in pixels; the drawing is fitted and centred.
    pub size: (u32, u32),
    /// Drawn behind every frame (`None`: transparent; GIF then keeps only fully covered pixels).
    pub background: Option<Color>,
}

/// Renders the frames of `raster` as straight (not premultiplied) RGBA bytes, on all cores.
fn rgba_frames(layers: &[Layer], view_box: Rect, raster: &Raster) -> Result<Vec<Vec<u8>>> {
    key_times(raster.frames)
        .into_par_iter()
        .map(|x| {
            let frame = super::frames::render_layers(
                layers,
                view_box,
                raster.easing.apply(x),
                raster.size,
            )?;
            Ok(straight_rgba(&frame, raster.background))
        })
        .collect()
}

/// The pixmap over `background` (if any), as straight RGBA bytes.
fn straight_rgba(frame: &Pixmap, background: Option<Color>) -> Vec<u8> {
    let mut out = Vec::with_capacity(frame.data().len());
    let back = background.map(|c| c.premultiply().to_color_u8());
    for p in frame.pixels() {
        let p = match back {
            // Source over the opaque background, in premultiplied terms.
            Some(b) => {
                let a = u16::from(p.alpha());
                let over =
                    |s: u8, d: u8| (u16::from(s) + (u16::from(d) * (255 - a) + 127) / 255) as u8;
                let c = [
                    over(p.red(), b.red()),
                    over(p.green(), b.green()),
                    over(p.blue(), b.blue()),
                    over(p.alpha(), b.alpha()),
                ];
                out.extend_from_slice(&c);
                continue;
            }
            None => p.demultiply(),
        };
        out.extend_from_slice(&[p.red(), p.green(), p.blue(), p.alpha()]);
    }
    out
}

/// Hundredths of a second each of `n` frames is shown for, adding up to `duration`.
fn centiseconds(n: usize, duration: f64) -> Vec<u16> {
    let total = duration * 100.0;
    (0..n)
        .map(|i| {
            let at = |k: usize| (total * k as f64 / n as f64).round();
            (at(i + 1) - at(i)).clamp(0.0, f64::from(u16::MAX)) as u16
        })
        .collect()
}

/// How many more times than once the animation plays (`None`: for ever).
fn repeats(repeat: Repeat) -> Option<u32> {
    match repeat {
        Repeat::Indefinite => None,
        Repeat::Count(c) => Some((c.round().max(1.0) as u32).saturating_sub(1)),
    }
}

fn check(raster: &Raster) -> Result<(u16, u16)> {
    let (w, h) = raster.size;
    if raster.frames < 2 {
        return Err(Error::Invalid {
            setting: "frames",
            message: "an animation needs at least 2 frames".into(),
        });
    }
    match (u16::try_from(w), u16::try_from(h)) {
        (Ok(w), Ok(h)) if w > 0 && h > 0 => Ok((w, h)),
        _ => Err(Error::Invalid {
            setting: "size",
            message: format!(
                "image size {w}x{h} is too large for GIF and APNG (at most 65535 on a side)"
            ),
        }),
    }
}

/// The morph as an animated GIF.
pub fn gif(layers: &[Layer], view_box: Rect, raster: &Raster) -> Result<Vec<u8>> {
    let (w, h) = check(raster)?;
    let mut rgba = rgba_frames(layers, view_box, raster)?;
    let delays = centiseconds(raster.frames, raster.duration);
    // Colour quantisation is the costly step: every frame on its own core.
    let frames: Vec<gif::Frame<'static>> = rgba
        .par_iter_mut()
        .zip(delays)
        .map(|(pixels, delay)| {
            let mut f = gif::Frame::from_rgba_speed(w, h, pixels, 10);
            f.delay = delay;
            f.dispose = gif::DisposalMethod::Background;
            f
        })
        .collect();
    let mut out = Vec::new();
    let err = |e: gif::EncodingError| Error::Encoding {
        format: "GIF",
        path: None,
        reason: e.to_string(),
    };
    {
        let mut enc = gif::Encoder::new(&mut out, w, h, &[]).map_err(err)?;
        enc.set_repeat(match repeats(raster.repeat) {
            None => gif::Repeat::Infinite,
            Some(n) => gif::Repeat::Finite(n.min(u32::from(u16::MAX)) as u16),
        })
        .map_err(err)?;
        for f in &frames {
            enc.write_frame(f).map_err(err)?;
        }
    }
    Ok(out)
}

/// The morph as an animated PNG (APNG).
pub fn apng(layers: &[Layer], view_box: Rect, raster: &Raster) -> Result<Vec<u8>> {
    let (w, h) = check(raster)?;
    let rgba = rgba_frames(layers, view_box, raster)?;
    let err = |e: png::EncodingError| Error::Encoding {
        format: "APNG",
        path: None,
        reason: e.to_string(),
    };
    // A delay in milliseconds fits a u16 up to a minute a frame; longer ones in hundredths.
    let per_frame = raster.duration / raster.frames as f64;
    let (num, den) = if per_frame * 1000.0 <= f64::from(u16::MAX) {
        ((per_frame * 1000.0).round() as u16, 1000)
    } else {
        (
            (per_frame * 100.0).round().min(f64::from(u16::MAX)) as u16,
            100,
        )
    };
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, u32::from(w), u32::from(h));
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        let plays = repeats(raster.repeat).map_or(0, |n| n + 1);
        enc.set_animated(raster.frames as u32, plays).map_err(err)?;
        enc.set_blend_op(png::BlendOp::Source).map_err(err)?;
        enc.set_frame_delay(num, den).map_err(err)?;
        let mut writer = enc.write_header().map_err(err)?;
        for frame in &rgba {
            writer.write_image_data(frame).map_err(err)?;
        }
        writer.finish().map_err(err)?;
    }
    Ok(out)
}

/// A colour as the command line takes it: `none`, `white`, `black`, `#rgb` or `#rrggbb`.
pub fn parse_color(s: &str) -> std::result::Result<Option<Color>, String> {
    let bad = || format!("unknown colour '{s}' (none, white, black, #rgb or #rrggbb)");
    match s {
        "none" | "transparent" => return Ok(None),
        "white" => return Ok(Some(Color::WHITE)),
        "black" => return Ok(Some(Color::BLACK)),
        _ => {}
    }
    let hex = s.strip_prefix('#').ok_or_else(bad)?;
    let digit = |i: usize| u8::from_str_radix(&hex[i..i + 1], 16).map_err(|_| bad());
    let (r, g, b) = match hex.len() {
        3 => (digit(0)? * 17, digit(1)? * 17, digit(2)? * 17),
        6 => {
            let byte = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16).map_err(|_| bad());
            (byte(0)?, byte(2)?, byte(4)?)
        }
        _ => return Err(bad()),
    };
    Ok(Some(Color::from_rgba8(r, g, b, 255)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delays_add_up_to_the_duration() {
        for (n, d) in [(60, 2.0), (7, 1.0), (3, 0.05), (30, 12.345)] {
            let c = centiseconds(n, d);
            assert_eq!(c.len(), n);
            let sum: u32 = c.iter().map(|&x| u32::from(x)).sum();
            assert_eq!(sum, (d * 100.0).round() as u32, "{n} frames, {d} s");
        }
    }

    #[test]
    fn colours_parse_or_are_refused() {
        assert_eq!(parse_color("none"), Ok(None));
        assert_eq!(
            parse_color("#ff8000"),
            Ok(Some(Color::from_rgba8(255, 128, 0, 255)))
        );
        assert_eq!(
            parse_color("#fff"),
            Ok(Some(Color::from_rgba8(255, 255, 255, 255)))
        );
        assert!(parse_color("#12345").is_err());
        assert!(parse_color("red-ish").is_err());
        assert!(parse_color("#gg0000").is_err());
    }

    #[test]
    fn a_half_covered_pixel_over_white_is_grey() {
        let mut p = Pixmap::new(1, 1).unwrap();
        p.fill(Color::from_rgba8(0, 0, 0, 128));
        let rgba = straight_rgba(&p, Some(Color::WHITE));
        assert!(rgba[3] == 255 && (126..=128).contains(&rgba[0]), "{rgba:?}");
        let clear = straight_rgba(&p, None);
        assert_eq!((clear[0], clear[3]), (0, 128));
    }
}
