//! CSS keyframes: the morph as `@keyframes` on `d: path(...)`, one animation per output shape,
//! with a class to put on a `<path>`.
//!
//! The keyframes are the SMIL writer's ([`super::smil::keyframes`]: adaptive in time, at the
//! same precision), played linearly between them as SMIL's `calcMode="linear"` is, so a
//! browser shows the same frames. Where the morph jumps, SMIL writes two keyframes at one
//! instant; CSS keeps only the last of equal offsets, so the first of the two is written
//! 0.0001 % earlier.

use super::smil::{fill_at, keyframes, safe_decimals, Animation, Layer, Repeat};
use super::{number, path_data};
use crate::Morph;
use kurbo::Rect;
use rayon::prelude::*;
use std::fmt::Write;

/// The smallest step between written keyframe offsets, in per cent.
const STEP: f64 = 1e-4;

/// A stylesheet for the morphs of `layers`: `@keyframes NAME-i` and a class `.NAME-i` per
/// layer `i`, and the number of keyframes of each.
///
/// ```
/// use svgmorph::{Options, Scene};
/// use svgmorph::output::{css, smil::Animation};
/// let square = r#"<svg viewBox="0 0 10 10"><rect x="2" y="2" width="6" height="6"/></svg>"#;
/// let disc = r#"<svg viewBox="0 0 10 10"><circle cx="5" cy="5" r="3.5"/></svg>"#;
/// let morphed = Scene::from_svg(square, disc)?.morph(&Options::default())?;
/// let anim = Animation::default_for(morphed.view_box);
/// let (sheet, count) = css::stylesheet(&morphed.layers(), morphed.view_box, &anim, "morph");
/// assert!(sheet.contains("@keyframes morph-0") && sheet.contains(".morph-0 {"));
/// assert!(count >= 2);
/// # Ok::<(), svgmorph::Error>(())
/// ```
pub fn stylesheet(
    layers: &[Layer],
    view_box: Rect,
    anim: &Animation,
    name: &str,
) -> (String, usize) {
    let morphs: Vec<&Morph> = layers.iter().map(|l| l.0).collect();
    let keys = keyframes(&morphs, view_box, anim);
    let decimals = anim
        .decimals
        .unwrap_or_else(|| safe_decimals(&keys.frames, super::decimals_for(view_box)));
    let offsets = offsets(&keys.times);
    let iterations = match anim.repeat {
        Repeat::Count(n) => number(n, 3),
        Repeat::Indefinite => "infinite".into(),
    };
    let mut out = String::new();
    for (i, &(_, fills)) in layers.iter().enumerate() {
        let ds: Vec<String> = keys
            .frames
            .par_iter()
            .map(|f| path_data(&f[i], decimals))
            .collect();
        let _ = writeln!(out, "@keyframes {name}-{i} {{");
        for ((&x, &at), d) in keys.times.iter().zip(&offsets).zip(&ds) {
            let p = fill_at(fills.0, fills.1, anim.easing.apply(x));
            let [r, g, b] = p.rgb;
            let _ = write!(
                out,
                "  {}% {{ d: path(\"{d}\"); fill: #{r:02x}{g:02x}{b:02x};",
                number(at, 4)
            );
            if fills.0.opacity != 1.0 || fills.1.opacity != 1.0 {
                let _ = write!(out, " fill-opacity: {};", number(p.opacity, 3));
            }
            out.push_str(" }\n");
        }
        out.push_str("}\n");
        let _ = writeln!(
            out,
            ".{name}-{i} {{ d: path(\"{}\"); fill-rule: nonzero; animation: {name}-{i} {}s linear {iterations} forwards; }}",
            ds[0],
            number(anim.duration, 3)
        );
    }
    (out, keys.times.len())
}

/// Keyframe offsets in per cent, each at least [`STEP`] after the one before (the first of
/// two equal wall-clock instants moved earlier, so a jump keeps both its frames).
fn offsets(times: &[f64]) -> Vec<f64> {
    let mut at: Vec<f64> = times
        .iter()
        .map(|&x| (100.0 * x / STEP).round() * STEP)
        .collect();
    for i in (1..at.len()).rev() {
        if at[i - 1] > at[i] - STEP {
            at[i - 1] = at[i] - STEP;
        }
    }
    if let Some(first) = at.first_mut() {
        *first = first.max(0.0);
    }
    at
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_instants_are_kept_apart_and_in_order() {
        let at = offsets(&[0.0, 0.25, 0.5, 0.5, 1.0]);
        assert_eq!(at[0], 0.0);
        assert!(at.windows(2).all(|w| w[1] - w[0] >= STEP * 0.999), "{at:?}");
        assert!((at[3] - 50.0).abs() < 1e-9 && (at[2] - (50.0 - STEP)).abs() < 1e-9);
        assert_eq!(at[4], 100.0);
    }
}
