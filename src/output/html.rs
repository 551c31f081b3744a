//! A self-contained preview page: the morph as CSS keyframes ([`super::css`]) with a slider
//! that scrubs it, play and pause, loop, the keyframe shown, and the two inputs side by side.
//! Nothing is fetched from the network: the inputs are embedded as `data:` URIs and the script
//! is inline. Scrubbing uses the Web Animations API (`getAnimations()`, `currentTime`).

use super::css::rules;
use super::number;
use super::smil::{Animation, Layer, Repeat, Written};
use kurbo::Rect;
use std::fmt::Write;

/// The page's style sheet (the morph's own rules follow it).
const STYLE: &str = include_str!("preview/preview.css");

/// The page's controls: scrub, play and pause, loop, the keyframe shown.
const SCRIPT: &str = include_str!("preview/preview.js");

/// One input shown beside the morph: a name and its SVG text.
pub type Input<'a> = (&'a str, &'a str);

/// The preview page of the morphs of `layers`, with the two `inputs` shown beside them.
///
/// ```
/// use svgmorph::{Options, Scene};
/// use svgmorph::output::{html, smil::Animation};
/// let square = r#"<svg viewBox="0 0 10 10"><rect x="2" y="2" width="6" height="6"/></svg>"#;
/// let disc = r#"<svg viewBox="0 0 10 10"><circle cx="5" cy="5" r="3.5"/></svg>"#;
/// let morphed = Scene::from_svg(square, disc)?.morph(&Options::default())?;
/// let anim = Animation::default_for(morphed.view_box);
/// let page = html::preview(
///     &morphed.layers(),
///     morphed.view_box,
///     &anim,
///     [("square.svg", square), ("disc.svg", disc)],
/// );
/// assert!(page.starts_with("<!DOCTYPE html>") && page.contains("type=\"range\""));
/// # Ok::<(), svgmorph::Error>(())
/// ```
pub fn preview(
    layers: &[Layer],
    view_box: Rect,
    anim: &Animation,
    inputs: [Input<'_>; 2],
) -> String {
    let written = Written::new(layers, view_box, anim);
    let css = rules(&written, layers, anim, "svgmorph");
    let count = written.keys.times.len();
    let vb = super::view_box_attr(view_box);
    let mut paths = String::new();
    for i in 0..layers.len() {
        let _ = write!(paths, "<path class=\"svgmorph-{i}\"/>");
    }
    let figure = |(name, text): Input<'_>| {
        format!(
            "<figure><img alt=\"{0}\" src=\"data:image/svg+xml,{1}\"><figcaption>{0}</figcaption></figure>",
            escape(name),
            data_uri_text(text)
        )
    };
    // Key times for the frame number shown under the slider.
    let times = written
        .keys
        .times
        .iter()
        .map(|&x| number(x, 6))
        .collect::<Vec<_>>()
        .join(",");
    let looping = matches!(anim.repeat, Repeat::Indefinite);
    format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>svgmorph: {from} → {to}</title>
<style>
{STYLE}{css}</style>
</head>
<body>
<div class="row">
{a}
<figure><svg class="morph" viewBox="{vb}" xmlns="http://www.w3.org/2000/svg">{paths}</svg><figcaption>morph</figcaption></figure>
{b}
</div>
<div class="controls">
<button id="play">Pause</button>
<input id="scrub" type="range" min="0" max="1000" value="0">
<label><input id="loop" type="checkbox"{checked}> loop</label>
<span id="frame">keyframe 1 of {count}</span>
</div>
<script>
const duration = {ms};
const times = [{times}];
const plays = {plays};
{SCRIPT}</script>
</body>
</html>
"#,
        from = escape(inputs[0].0),
        to = escape(inputs[1].0),
        a = figure(inputs[0]),
        b = figure(inputs[1]),
        checked = if looping { " checked" } else { "" },
        ms = number(anim.duration * 1000.0, 3),
        plays = match anim.repeat {
            Repeat::Count(n) => number(n, 3),
            Repeat::Indefinite => "Infinity".into(),
        },
    )
}

/// Text for HTML: `&`, `<`, `>` and `"` escaped.
fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// SVG text as the data of a `data:image/svg+xml,` URI: every byte but unreserved ones
/// percent-encoded.
fn data_uri_text(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for b in s.bytes() {
        if b.is_ascii_alphanumeric() || b"-_.~ =:/;,".contains(&b) {
            if b == b' ' {
                out.push_str("%20");
            } else {
                out.push(b as char);
            }
        } else {
            let _ = write!(out, "%{b:02X}");
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn data_uris_encode_what_would_break_an_attribute() {
        let d = data_uri_text("<svg a=\"1\">#%é</svg>");
        assert!(d.starts_with("%3Csvg%20a=%221%22%3E%23%25%C3%A9"), "{d}");
    }
}
