//! What a player plays: the written animation read back and sampled the way a browser plays
//! it.
//!
//! A player shows the *written* numbers (rounded), and between two keyframes it moves every
//! number of the path data in a straight line (`calcMode="linear"`). A morph whose keyframes
//! are clean can still bite the core between them, where the model's paths bend, or cross
//! itself where rounding moved two nearly touching edges. [`read`] parses the `<animate
//! attributeName="d">` of every `<path>` of an SVG document, [`Track::at`] gives the rings a
//! player shows at any wall-clock instant, and [`measure`] measures a morph's written animation
//! at `per_interval` instants of every keyframe interval.

use super::{summarize, End, Measures, Reference};
use crate::geometry::{Point, Ring};
use crate::timeline::Easing;
use crate::Morph;

/// One animated `<path>` of a written document.
#[derive(Clone, Debug, PartialEq)]
pub struct Track {
    /// Wall-clock instants of the keyframes, from 0 to 1.
    pub key_times: Vec<f64>,
    /// The rings of every keyframe, as written (absolute positions of the written numbers).
    pub keyframes: Vec<Vec<Ring>>,
}

impl Track {
    /// The rings a player shows at wall-clock instant `x` in [0, 1]: every vertex on the
    /// straight line between its places in the two keyframes around `x`.
    pub fn at(&self, x: f64) -> Vec<Ring> {
        let (i, s) = self.interval(x);
        if s == 0.0 || i + 1 >= self.keyframes.len() {
            return self.keyframes[i].clone();
        }
        crate::geometry::lerp_rings(&self.keyframes[i], &self.keyframes[i + 1], s)
    }

    /// The keyframe interval holding `x`, and how far into it `x` is (0 to 1).
    pub fn interval(&self, x: f64) -> (usize, f64) {
        let n = self.key_times.len();
        if n < 2 || x <= self.key_times[0] {
            return (0, 0.0);
        }
        if x >= self.key_times[n - 1] {
            return (n - 1, 0.0);
        }
        let i = self.key_times.partition_point(|&k| k <= x) - 1;
        let span = self.key_times[i + 1] - self.key_times[i];
        (
            i,
            if span > 0.0 {
                (x - self.key_times[i]) / span
            } else {
                0.0
            },
        )
    }

    /// The morph time shown at wall-clock instant `x`, for keyframes taken at morph time
    /// `easing(key time)`: in between, it moves in a straight line between the keyframes'
    /// morph times, as the player moves the vertices.
    pub fn morph_time(&self, x: f64, easing: Easing) -> f64 {
        let (i, s) = self.interval(x);
        let t0 = easing.apply(self.key_times[i]);
        match self.key_times.get(i + 1) {
            Some(&k1) if s > 0.0 => t0 + (easing.apply(k1) - t0) * s,
            _ => t0,
        }
    }

    /// `per_interval` evenly spaced instants of every keyframe interval (its start included),
    /// and the last keyframe's.
    pub fn instants(&self, per_interval: usize) -> Vec<f64> {
        let per = per_interval.max(1);
        let mut xs = Vec::with_capacity(self.key_times.len() * per);
        for w in self.key_times.windows(2) {
            for j in 0..per {
                xs.push(w[0] + (w[1] - w[0]) * j as f64 / per as f64);
            }
        }
        xs.extend(self.key_times.last());
        xs
    }
}

/// Reads every `<path>` of an SVG document with its `d` animation (a path without one is a
/// track of one keyframe). Path data may use any commands; curves are cut into eight straight
/// pieces each, so keyframes of one command structure keep one vertex count.
pub fn read(svg: &str) -> Result<Vec<Track>, String> {
    let doc = usvg::roxmltree::Document::parse(svg).map_err(|e| e.to_string())?;
    let mut tracks = Vec::new();
    for path in doc.descendants().filter(|n| n.has_tag_name("path")) {
        let anim = path
            .children()
            .find(|n| n.has_tag_name("animate") && n.attribute("attributeName") == Some("d"));
        let track = match anim {
            Some(a) => {
                let values = a.attribute("values").ok_or("an <animate> without values")?;
                let frames: Vec<Vec<Ring>> = values
                    .split(';')
                    .map(|d| rings_of(d.trim()))
                    .collect::<Result<_, _>>()?;
                let key_times: Vec<f64> = match a.attribute("keyTimes") {
                    Some(k) => k
                        .split(';')
                        .map(|v| {
                            v.trim()
                                .parse::<f64>()
                                .map_err(|e| format!("keyTimes: {e}"))
                        })
                        .collect::<Result<_, _>>()?,
                    None => (0..frames.len())
                        .map(|i| i as f64 / (frames.len().max(2) - 1) as f64)
                        .collect(),
                };
                if key_times.len() != frames.len() {
                    return Err(format!(
                        "{} keyTimes for {} values",
                        key_times.len(),
                        frames.len()
                    ));
                }
                Track {
                    key_times,
                    keyframes: frames,
                }
            }
            None => Track {
                key_times: vec![0.0],
                keyframes: vec![rings_of(path.attribute("d").unwrap_or(""))?],
            },
        };
        let shape: Vec<usize> = track.keyframes[0].iter().map(Vec::len).collect();
        if track
            .keyframes
            .iter()
            .any(|f| f.iter().map(Vec::len).ne(shape.iter().copied()))
        {
            return Err("keyframes of different structure".into());
        }
        tracks.push(track);
    }
    Ok(tracks)
}

/// The rings of one path data string.
fn rings_of(d: &str) -> Result<Vec<Ring>, String> {
    use kurbo::{ParamCurve, PathEl};
    let path = kurbo::BezPath::from_svg(d).map_err(|e| format!("path data: {e}"))?;
    let mut rings: Vec<Ring> = Vec::new();
    // The current point, and whether the last ring is still open.
    let (mut last, mut open) = (Point::ZERO, false);
    for el in path.elements() {
        if let PathEl::MoveTo(p) = *el {
            rings.push(vec![p]);
            (last, open) = (p, true);
            continue;
        }
        if !open {
            // Drawing on after a close starts a ring at the close's point.
            rings.push(vec![last]);
            open = true;
        }
        let Some(r) = rings.last_mut() else {
            unreachable!("a ring was pushed above")
        };
        match *el {
            PathEl::LineTo(p) => r.push(p),
            PathEl::QuadTo(c, p) => {
                let q = kurbo::QuadBez::new(last, c, p);
                r.extend((1..=8).map(|k| q.eval(k as f64 / 8.0)));
            }
            PathEl::CurveTo(c1, c2, p) => {
                let c = kurbo::CubicBez::new(last, c1, c2, p);
                r.extend((1..=8).map(|k| c.eval(k as f64 / 8.0)));
            }
            PathEl::ClosePath => {
                // Back to the ring's start; the ring is closed by being a ring (a last point
                // on the first is kept: rounding puts it there in some keyframes only).
                (last, open) = (r[0], false);
                continue;
            }
            PathEl::MoveTo(_) => unreachable!("handled above"),
        }
        last = *r.last().unwrap_or(&last);
    }
    Ok(rings)
}

/// Measures what a player plays of `svg`, the written animation of `morphs` (one `<path>`
/// each, in order, as [`crate::output::smil`] writes them): every track at `per_interval`
/// evenly spaced instants of each keyframe interval and at its last keyframe. The keyframes
/// were taken at morph time `easing(key time)`; in between, morph time is taken as the
/// player moves, in a straight line between the keyframes' (it places the undoing of a move
/// and the blend of the perimeters).
pub fn measure(
    morphs: &[&Morph],
    svg: &str,
    easing: Easing,
    per_interval: usize,
) -> Result<Vec<Measures>, String> {
    measure_tracks(morphs, &read(svg)?, easing, per_interval)
}

/// [`measure`] on tracks already [`read`].
pub fn measure_tracks(
    morphs: &[&Morph],
    tracks: &[Track],
    easing: Easing,
    per_interval: usize,
) -> Result<Vec<Measures>, String> {
    if tracks.len() != morphs.len() {
        return Err(format!(
            "{} animated paths for {} morphs",
            tracks.len(),
            morphs.len()
        ));
    }
    use rayon::prelude::*;
    Ok(morphs
        .iter()
        .zip(tracks)
        .map(|(&morph, track)| {
            let reference = Reference::new(morph);
            let xs = track.instants(per_interval);
            let last = xs.len() - 1;
            let frames: Vec<_> = xs
                .par_iter()
                .enumerate()
                .map(|(k, &x)| {
                    let t = track.morph_time(x, easing);
                    let end = match k {
                        0 => End::Source,
                        k if k == last => End::Destination,
                        _ => End::Between,
                    };
                    reference.frame(t, &track.at(x), end)
                })
                .collect();
            summarize(morph, &frames)
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_relative_lines_and_curves_into_rings() {
        let r = rings_of("M1 1l2 0 0 2z M10 10 L12 10 Q 12 12 10 12 Z").unwrap();
        assert_eq!(r.len(), 2);
        assert_eq!(
            r[0],
            vec![
                Point::new(1.0, 1.0),
                Point::new(3.0, 1.0),
                Point::new(3.0, 3.0)
            ]
        );
        // Two points, then the quadratic cut into eight pieces; its end (10, 12) is not the
        // ring's start, so it stays.
        assert_eq!(r[1].len(), 2 + 8);
        assert_eq!(*r[1].last().unwrap(), Point::new(10.0, 12.0));
    }

    #[test]
    fn a_player_moves_vertices_in_straight_lines_between_keyframes() {
        let svg = r#"<svg xmlns="http://www.w3.org/2000/svg"><path d="M0 0l1 0 0 1z">
            <animate attributeName="d" values="M0 0l1 0 0 1z;M2 0l1 0 0 1z;M2 4l1 0 0 1z"
             keyTimes="0;.25;1"/></path></svg>"#;
        let tracks = read(svg).unwrap();
        assert_eq!(tracks.len(), 1);
        let t = &tracks[0];
        assert_eq!(t.key_times, vec![0.0, 0.25, 1.0]);
        assert_eq!(t.at(0.125)[0][0], Point::new(1.0, 0.0));
        assert_eq!(t.at(0.625)[0][1], Point::new(3.0, 2.0));
        assert_eq!(t.at(1.0)[0][2], Point::new(3.0, 5.0));
        assert_eq!(t.instants(4).len(), 2 * 4 + 1);
    }

    #[test]
    fn keyframes_of_different_structure_are_refused() {
        let svg = r#"<svg xmlns="http://www.w3.org/2000/svg"><path>
            <animate attributeName="d" values="M0 0l1 0 0 1z;M0 0l1 0 0 1 1 1z"/></path></svg>"#;
        assert!(read(svg).is_err());
    }
}
