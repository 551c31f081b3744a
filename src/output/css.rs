//! CSS keyframes: the morph as `@keyframes` on `d: path(...)`, one animation per output shape,
//! with a class to put on a `<path>`.
//!
//! The keyframes are the SMIL writer's ([`super::smil::keyframes`]: adaptive in time, at the
//! same precision), played linearly between them as SMIL's `calcMode="linear"` is, so a
//! browser shows the same frames. Where the morph jumps, SMIL writes two keyframes at one
//! instant; CSS keeps only the last of equal offsets, so the first of the two is written
//! 0.0001 % earlier.

use super::number;
use super::smil::{fill_at, Animation, Layer, Repeat, Written};
use kurbo::Rect;
use std::fmt::Write;

/// Steps per per cent of written keyframe offsets.
const PER_UNIT: f64 = 1e4;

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
    let written = Written::new(layers, view_box, anim);
    (
        rules(&written, layers, anim, name),
        written.keys.times.len(),
    )
}

/// The stylesheet of [`stylesheet`] for keyframes already placed.
pub(super) fn rules(written: &Written, layers: &[Layer], anim: &Animation, name: &str) -> String {
    let times = &written.keys.times;
    let offsets = offsets(times);
    let iterations = match anim.repeat {
        Repeat::Count(n) => number(n, 3),
        Repeat::Indefinite => "infinite".into(),
    };
    let mut out = String::new();
    for (i, &(_, fills)) in layers.iter().enumerate() {
        let ds = written.path_data(i);
        let _ = writeln!(out, "@keyframes {name}-{i} {{");
        for ((&x, &at), d) in times.iter().zip(&offsets).zip(&ds) {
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
    out
}

/// Keyframe offsets in per cent, to steps of 1 / [`PER_UNIT`], each a step after the one before (see
/// [`super::apart`]).
fn offsets(times: &[f64]) -> Vec<f64> {
    super::apart(times, 100.0, PER_UNIT)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_instants_are_kept_apart_and_in_order() {
        const STEP: f64 = 1.0 / PER_UNIT;
        let at = offsets(&[0.0, 0.25, 0.5, 0.5, 1.0]);
        assert_eq!(at[0], 0.0);
        assert!(at.windows(2).all(|w| w[1] - w[0] >= STEP * 0.999), "{at:?}");
        assert!((at[3] - 50.0).abs() < 1e-9 && (at[2] - (50.0 - STEP)).abs() < 1e-9);
        assert_eq!(at[4], 100.0);
    }
}
