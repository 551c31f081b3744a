//! Helpers for morphs into turned, scaled and moved copies, shared by `tests/motion.rs` and
//! the `motion_sweep` tool.

use i_overlay::core::overlay_rule::OverlayRule;
use svgmorph::geometry::boolean_area;
use svgmorph::geometry::region_area;
use svgmorph::geometry::{Region, Ring};
use svgmorph::quality::played::Track;
use svgmorph::{Easing, Morph};

/// `svg` with its content wrapped in a group drawn with `transform`.
pub fn copy_of(svg: &str, transform: &str) -> Option<String> {
    let open = svg.find("<svg")?;
    let body = open + svg[open..].find('>')? + 1;
    let close = svg.rfind("</svg>")?;
    Some(format!(
        "{}<g transform=\"{transform}\">{}</g>{}",
        &svg[..body],
        &svg[body..close],
        &svg[close..]
    ))
}

/// Rings as a region of one-ring shapes (a frame as a renderer fills it).
pub fn as_region(rings: &[Ring]) -> Region {
    rings.iter().map(|r| vec![r.clone()]).collect()
}

/// Intersection over union.
pub fn iou(a: &Region, b: &Region) -> f64 {
    let inter = boolean_area(a, b, OverlayRule::Intersect);
    inter / boolean_area(a, b, OverlayRule::Union)
}

/// The share of each input's area that the morph's end frame (t = 0, t = 1) misses or adds.
pub fn end_errors(morph: &Morph) -> [f64; 2] {
    [(0.0, morph.source()), (1.0, morph.destination())].map(|(t, target)| {
        let frame = as_region(&morph.rings_at(t));
        boolean_area(&frame, target, OverlayRule::Xor) / region_area(target)
    })
}

/// The lowest intersection over union, over `per_interval` instants of every keyframe
/// interval of a written track, of what the player shows with the source carried by the
/// similarity's share at that instant; and the instant.
pub fn worst_played_iou(morph: &Morph, track: &Track, easing: Easing, per: usize) -> (f64, f64) {
    let mut worst = (1.0, 0.0);
    for x in track.instants(per) {
        let t = track.morph_time(x, easing);
        let carried = match morph.carry(t) {
            Some(carry) => carry.region(morph.source()),
            None => morph.source().clone(),
        };
        let v = iou(&as_region(&track.at(x)), &carried);
        if v < worst.0 {
            worst = (v, x);
        }
    }
    worst
}
