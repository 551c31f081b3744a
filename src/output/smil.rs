//! The animated SVG: one `<path>` per output shape with SMIL `<animate>` keyframes.

use super::{number, path_data};
use crate::input::Paint;
use crate::timeline::{key_times, Easing};
use crate::Morph;
use kurbo::Rect;
use rayon::prelude::*;
use svg::node::element::{Animate, Path};
use svg::Document;

/// How many times the animation plays.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Repeat {
    /// This many times, then the last frame stays.
    Count(f64),
    /// Forever.
    Indefinite,
}

/// Settings of the written animation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Animation {
    /// Keyframes, both ends included (≥ 2).
    pub keyframes: usize,
    /// Seconds from source to destination.
    pub duration: f64,
    /// How often it plays.
    pub repeat: Repeat,
    /// Wall time to morph time.
    pub easing: Easing,
    /// Decimals of written coordinates.
    pub decimals: usize,
}

fn colour(p: Paint) -> String {
    format!("#{:02x}{:02x}{:02x}", p.rgb[0], p.rgb[1], p.rgb[2])
}

fn mix(a: Paint, b: Paint, t: f64) -> Paint {
    let m = |x: u8, y: u8| {
        (x as f64 + (y as f64 - x as f64) * t)
            .round()
            .clamp(0.0, 255.0) as u8
    };
    Paint {
        rgb: [
            m(a.rgb[0], b.rgb[0]),
            m(a.rgb[1], b.rgb[1]),
            m(a.rgb[2], b.rgb[2]),
        ],
        opacity: a.opacity + (b.opacity - a.opacity) * t,
    }
}

/// The fill at morph time `t` between the two documents' paints.
pub fn fill_at(a: Paint, b: Paint, t: f64) -> Paint {
    mix(a, b, t)
}

fn animate(attr: &str, values: Vec<String>, times: &str, anim: &Animation) -> Animate {
    let repeat = match anim.repeat {
        Repeat::Count(n) => number(n, 3),
        Repeat::Indefinite => "indefinite".into(),
    };
    Animate::new()
        .set("attributeName", attr)
        .set("dur", format!("{}s", number(anim.duration, 3)))
        .set("repeatCount", repeat)
        .set("fill", "freeze")
        .set("calcMode", "linear")
        .set("keyTimes", times)
        .set("values", values.join(";"))
}

/// One morph and its paints at t = 0 and t = 1: a `<path>` of the output.
pub type Layer<'a> = (&'a Morph, (Paint, Paint));

/// Writes the animated SVG document of a morph.
pub fn animated_svg(
    morph: &Morph,
    view_box: Rect,
    fills: (Paint, Paint),
    anim: &Animation,
) -> String {
    animated_svg_layers(&[(morph, fills)], view_box, anim)
}

/// Writes the animated SVG document of several morphs, one `<path>` each, in order.
pub fn animated_svg_layers(layers: &[Layer], view_box: Rect, anim: &Animation) -> String {
    let times = key_times(anim.keyframes);
    let ts: Vec<f64> = times.iter().map(|&x| anim.easing.apply(x)).collect();
    let key_times = times
        .iter()
        .map(|&x| number(x, 4))
        .collect::<Vec<_>>()
        .join(";");
    let mut doc = document(view_box);
    for &(morph, fills) in layers {
        let ds: Vec<String> = ts
            .par_iter()
            .map(|&t| path_data(&morph.rings_at(t), anim.decimals))
            .collect();
        let first = ds[0].clone();
        let mut path = Path::new()
            .set("d", first)
            .set("fill", colour(fills.0))
            .set("fill-rule", "nonzero")
            .add(animate("d", ds, &key_times, anim));
        if fills.0.opacity != 1.0 || fills.1.opacity != 1.0 {
            path = path.set("fill-opacity", number(fills.0.opacity, 3));
        }
        if fills.0.rgb != fills.1.rgb {
            let cs = ts
                .iter()
                .map(|&t| colour(fill_at(fills.0, fills.1, t)))
                .collect();
            path = path.add(animate("fill", cs, &key_times, anim));
        }
        if fills.0.opacity != fills.1.opacity {
            let os = ts
                .iter()
                .map(|&t| number(fill_at(fills.0, fills.1, t).opacity, 3))
                .collect();
            path = path.add(animate("fill-opacity", os, &key_times, anim));
        }
        doc = doc.add(path);
    }
    doc.to_string()
}

/// A static SVG of the morph at morph time `t` (what a frame shows).
pub fn static_svg(
    morph: &Morph,
    view_box: Rect,
    fills: (Paint, Paint),
    t: f64,
    decimals: usize,
) -> String {
    static_svg_layers(&[(morph, fills)], view_box, t, decimals)
}

/// A static SVG of several morphs at morph time `t`.
pub fn static_svg_layers(layers: &[Layer], view_box: Rect, t: f64, decimals: usize) -> String {
    let mut doc = document(view_box);
    for &(morph, fills) in layers {
        let p = fill_at(fills.0, fills.1, t);
        let path = Path::new()
            .set("d", path_data(&morph.rings_at(t), decimals))
            .set("fill", colour(p))
            .set("fill-opacity", number(p.opacity, 3))
            .set("fill-rule", "nonzero");
        doc = doc.add(path);
    }
    doc.to_string()
}

fn document(vb: Rect) -> Document {
    let vb_attr = [vb.x0, vb.y0, vb.width(), vb.height()]
        .map(|v| number(v, 4))
        .join(" ");
    Document::new()
        .set("viewBox", vb_attr)
        .set("width", number(vb.width(), 4))
        .set("height", number(vb.height(), 4))
}
