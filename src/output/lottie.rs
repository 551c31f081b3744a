//! Lottie (Bodymovin JSON, as lottie-web and the Lottie players read it).
//!
//! One shape layer per output shape. Its group holds one path (`sh`) per ring, keyframed at the
//! SMIL writer's keyframes ([`super::smil::keyframes`]) with one vertex count per ring in every
//! keyframe (straight edges: zero tangents), then a fill (`fl`) with the nonzero rule, so holes
//! are the rings that wind the other way, as in the SVG. Colour and opacity are keyframed where
//! they change. Between keyframes the interpolation is linear (easing handles on the
//! diagonal), the easing being in where the keyframes are, as in the SMIL file. Where the
//! morph jumps (two keyframes at one instant) the first is put 0.001 frame earlier.
//!
//! The composition is the viewBox scaled so that its longer side is 512 pixels. It lasts the
//! duration, frames 0 to `op` (exclusive); the destination is on frame `op` − 1, the last a
//! player shows (lottie-web stops there when it does not loop).

use super::smil::{fill_at, keyframes, Animation, Layer, Repeat};
use crate::geometry::Ring;
use crate::input::Paint;
use crate::Morph;
use kurbo::Rect;
use serde_json::{json, Value};

/// The longer side of the composition, in pixels.
pub const SIZE: f64 = 512.0;

/// The morphs of `layers` as a Lottie animation at `fps` frames a second.
///
/// ```
/// use svgmorph::{Options, Scene};
/// use svgmorph::output::{lottie, smil::Animation};
/// let square = r#"<svg viewBox="0 0 10 10"><rect x="2" y="2" width="6" height="6"/></svg>"#;
/// let disc = r#"<svg viewBox="0 0 10 10"><circle cx="5" cy="5" r="3.5"/></svg>"#;
/// let morphed = Scene::from_svg(square, disc)?.morph(&Options::default())?;
/// let anim = Animation::default_for(morphed.view_box);
/// let json = lottie::lottie(&morphed.layers(), morphed.view_box, &anim, 60.0);
/// assert_eq!(json["fr"], 60.0);
/// assert_eq!(json["layers"].as_array().unwrap().len(), 1);
/// # Ok::<(), svgmorph::Error>(())
/// ```
pub fn lottie(layers: &[Layer], view_box: Rect, anim: &Animation, fps: f64) -> Value {
    let morphs: Vec<&Morph> = layers.iter().map(|l| l.0).collect();
    let keys = keyframes(&morphs, view_box, anim);
    let k = SIZE / view_box.width().max(view_box.height()).max(1e-12);
    let (w, h) = (
        (view_box.width() * k).round().max(1.0),
        (view_box.height() * k).round().max(1.0),
    );
    // The composition lasts the duration (frames 0 to `frames`, exclusive). A player that
    // does not loop stops on frame `frames` − 1 (lottie-web), so that frame is the
    // destination: the morph runs from frame 0 to it.
    let frames = (anim.duration * fps).max(2.0);
    let at = times(&keys.times, frames - 1.0);
    let mut out_layers = Vec::new();
    for (li, &(_, fills)) in layers.iter().enumerate() {
        let rings = keys.frames[0][li].len();
        let mut items: Vec<Value> = (0..rings)
            .map(|r| {
                let shapes = keys
                    .frames
                    .iter()
                    .map(|f| json!([place(&f[li][r], view_box, k)]))
                    .collect();
                json!({ "ty": "sh", "nm": format!("ring {r}"), "ks": keyed(shapes, &at) })
            })
            .collect();
        items.push(fill(fills, anim, &keys.times, &at));
        items.push(transform());
        out_layers.push(json!({
            "ddd": 0,
            "ind": li + 1,
            "ty": 4,
            "nm": format!("shape {li}"),
            "sr": 1,
            "ks": layer_transform(),
            "ao": 0,
            "shapes": [{ "ty": "gr", "nm": format!("shape {li}"), "it": items }],
            "ip": 0,
            "op": frames,
            "st": 0,
            "bm": 0
        }));
    }
    // Lottie draws its first layer on top; SVG draws its first path at the bottom.
    out_layers.reverse();
    let mut doc = json!({
        "v": "5.7.4",
        "fr": fps,
        "ip": 0,
        "op": frames,
        "w": w as u64,
        "h": h as u64,
        "nm": "svgmorph",
        "ddd": 0,
        "assets": [],
        "layers": out_layers
    });
    // Players loop by default; a count is told to those that read it (lottie-web's `loop`
    // is set by the page).
    if let Repeat::Count(n) = anim.repeat {
        doc["meta"] = json!({ "g": "svgmorph", "repeat": n });
    }
    doc
}

/// A ring as a closed Lottie path of straight edges, in the composition's pixels (the viewBox
/// moved to the origin and scaled by `k`).
fn place(ring: &Ring, view_box: Rect, k: f64) -> Value {
    let v: Vec<Value> = ring
        .iter()
        .map(|p| {
            json!([
                round((p.x - view_box.x0) * k),
                round((p.y - view_box.y0) * k)
            ])
        })
        .collect();
    let zero: Vec<Value> = ring.iter().map(|_| json!([0, 0])).collect();
    json!({ "i": zero, "o": zero, "v": v, "c": true })
}

/// An animated property: `values` at frames `at`, linear between them, the last held.
fn keyed(values: Vec<Value>, at: &[f64]) -> Value {
    let linear = json!({ "i": { "x": [1], "y": [1] }, "o": { "x": [0], "y": [0] } });
    let mut ks: Vec<Value> = values
        .into_iter()
        .zip(at)
        .map(|(s, &t)| {
            let mut key = json!({ "t": t, "s": s });
            key["i"] = linear["i"].clone();
            key["o"] = linear["o"].clone();
            key
        })
        .collect();
    // The last keyframe holds its value.
    if let Some(o) = ks.last_mut().and_then(Value::as_object_mut) {
        o.remove("i");
        o.remove("o");
    }
    json!({ "a": 1, "k": ks })
}

/// The fill item of a layer painted `fills` at its two ends: colour and opacity still where
/// they do not change, else keyed at the keyframes (morph times `times`, frames `at`).
fn fill(fills: (Paint, Paint), anim: &Animation, times: &[f64], at: &[f64]) -> Value {
    let paint = |x: f64| fill_at(fills.0, fills.1, anim.easing.apply(x));
    let colour = |x: f64| {
        let p = paint(x);
        json!([
            f64::from(p.rgb[0]) / 255.0,
            f64::from(p.rgb[1]) / 255.0,
            f64::from(p.rgb[2]) / 255.0,
            1
        ])
    };
    let c = if fills.0.rgb == fills.1.rgb {
        json!({ "a": 0, "k": colour(0.0) })
    } else {
        keyed(times.iter().map(|&x| colour(x)).collect(), at)
    };
    let o = if fills.0.opacity == fills.1.opacity {
        json!({ "a": 0, "k": round(100.0 * fills.0.opacity) })
    } else {
        keyed(
            times
                .iter()
                .map(|&x| json!([round(100.0 * paint(x).opacity)]))
                .collect(),
            at,
        )
    };
    json!({ "ty": "fl", "nm": "fill", "c": c, "o": o, "r": 1 })
}

/// Keyframe times in frames, to steps of a thousandth of a frame, each a step after the one before (see
/// [`super::apart`]).
fn times(xs: &[f64], frames: f64) -> Vec<f64> {
    super::apart(xs, frames, 1000.0)
}

/// A number to three decimals (pixels of a 512-pixel composition: well within a pixel).
fn round(v: f64) -> f64 {
    (v * 1000.0).round() / 1000.0
}

/// The group's transform (identity), which Lottie requires as its last item.
fn transform() -> Value {
    json!({
        "ty": "tr",
        "p": { "a": 0, "k": [0, 0] },
        "a": { "a": 0, "k": [0, 0] },
        "s": { "a": 0, "k": [100, 100] },
        "r": { "a": 0, "k": 0 },
        "o": { "a": 0, "k": 100 },
        "sk": { "a": 0, "k": 0 },
        "sa": { "a": 0, "k": 0 }
    })
}

/// A layer's transform (identity).
fn layer_transform() -> Value {
    json!({
        "o": { "a": 0, "k": 100 },
        "r": { "a": 0, "k": 0 },
        "p": { "a": 0, "k": [0, 0, 0] },
        "a": { "a": 0, "k": [0, 0, 0] },
        "s": { "a": 0, "k": [100, 100, 100] }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keyframe_times_increase_even_at_a_jump() {
        let t = times(&[0.0, 0.5, 0.5, 1.0], 120.0);
        assert_eq!((t[0], t[2], t[3]), (0.0, 60.0, 120.0));
        assert!(t.windows(2).all(|w| w[1] > w[0]), "{t:?}");
    }
}
