//! The merge (paper step 6, after Weiler–Atherton): rings with a path per moving vertex.
//!
//! Walking round each ring of the core, every stretch shared by A and B stays put, and every
//! stretch a part is attached to is replaced by that part's moving vertices. The rings trace ∂A
//! at t = 0 (absorbed parts out, grown parts still on their C_in) and ∂B at t = 1. Islands are
//! rings of their own.

use crate::chains::{Border, Layout, Outline};
use crate::geometry::{Point, Ring};
use crate::paths::island::IslandPaths;
use crate::paths::PartPaths;

/// One vertex of a morphing ring.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Track {
    /// A vertex that never moves.
    Fixed(Point),
    /// Moving vertex `index` of part `part`.
    Moving {
        /// Index into the part paths.
        part: usize,
        /// Index into that part's paths.
        index: usize,
    },
    /// Vertex `index` of island `island`.
    Island {
        /// Index into the islands.
        island: usize,
        /// Index into that island's paths.
        index: usize,
    },
}

/// The rings as tracks, one list per outline of the layout.
pub(crate) fn merge(
    layout: &Layout,
    parts: &[PartPaths],
    islands: &[IslandPaths],
) -> Vec<Vec<Track>> {
    layout
        .rings
        .iter()
        .map(|outline| match outline {
            Outline::Core(runs) => {
                let mut tracks = Vec::new();
                for run in runs {
                    match run.border {
                        Border::Shared => tracks.extend(
                            run.chain[..run.chain.len() - 1]
                                .iter()
                                .map(|&p| Track::Fixed(p)),
                        ),
                        Border::Part(i) => {
                            tracks.push(Track::Fixed(parts[i].v0));
                            tracks.extend(
                                (0..parts[i].moving())
                                    .map(|index| Track::Moving { part: i, index }),
                            );
                        }
                    }
                }
                tracks
            }
            &Outline::Island(i) => (0..islands[i].paths.len())
                .map(|index| Track::Island { island: i, index })
                .collect(),
        })
        .collect()
}

/// The rings at time `t`.
pub(crate) fn rings_at(
    rings: &[Vec<Track>],
    parts: &[PartPaths],
    islands: &[IslandPaths],
    windows: &[(f64, f64)],
    t: f64,
) -> Vec<Ring> {
    let sections: Vec<Vec<Point>> = parts
        .iter()
        .zip(windows)
        .map(|(p, &(w0, w1))| p.section_at(((t - w0) / (w1 - w0)).clamp(0.0, 1.0)))
        .collect();
    let shapes: Vec<Ring> = islands.iter().map(|i| i.ring_at(t)).collect();
    rings
        .iter()
        .map(|tracks| {
            tracks
                .iter()
                .map(|tr| match *tr {
                    Track::Fixed(p) => p,
                    // Section index 0 is v_I0; moving vertex k is at k + 1.
                    Track::Moving { part, index } => sections[part][index + 1],
                    Track::Island { island, index } => shapes[island][index],
                })
                .collect()
        })
        .collect()
}
