//! The merge (paper step 6, after Weiler–Atherton): one ring with a path per moving vertex.
//!
//! Walking round the core, every stretch shared by A and B stays put, and every stretch a
//! part is attached to is replaced by that part's moving vertices. The ring traces ∂A at t = 0
//! (absorbed parts out, grown parts still on their C_in) and ∂B at t = 1.

use crate::chains::{Border, Layout};
use crate::geometry::{Point, Ring};
use crate::paths::PartPaths;

/// One vertex of the morphing ring.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Track {
    /// A vertex that never moves.
    Fixed(Point),
    /// Moving vertex `index` of part `part`.
    Moving {
        /// Index into the part paths.
        part: usize,
        /// Index into that part's paths.
        index: usize,
    },
}

/// The ring as tracks, in order round the core.
pub fn merge(layout: &Layout, parts: &[PartPaths]) -> Vec<Track> {
    let mut tracks = Vec::new();
    for run in &layout.runs {
        match run.border {
            Border::Shared => tracks.extend(
                run.chain[..run.chain.len() - 1]
                    .iter()
                    .map(|&p| Track::Fixed(p)),
            ),
            Border::Part(i) => {
                tracks.push(Track::Fixed(parts[i].v0));
                tracks.extend(
                    (0..parts[i].paths.len()).map(|index| Track::Moving { part: i, index }),
                );
            }
        }
    }
    tracks
}

/// The ring at time `t`.
pub fn ring_at(tracks: &[Track], parts: &[PartPaths], t: f64) -> Ring {
    let sections: Vec<Vec<Point>> = parts.iter().map(|p| p.section_at(t)).collect();
    tracks
        .iter()
        .map(|tr| match *tr {
            Track::Fixed(p) => p,
            // Section index 0 is v_I0; moving vertex k is at k + 1.
            Track::Moving { part, index } => sections[part][index + 1],
        })
        .collect()
}
