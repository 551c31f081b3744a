//! What a morph did, in words: its parts, the method each one got and why, and whether the
//! shapes move (the command line's `--explain`).

use crate::align::{align, MOTION_GAIN, MOTION_IOU};
use crate::chains::PartKind;
use crate::{Morph, Motion};
use std::fmt::Write;

impl Morph {
    /// A few lines on the morph, each ending in a newline: its part and vertex counts, its
    /// motion (and, without one, why not, given the `motion` it was asked for), then per part
    /// its kind, area, chains, depth, the method it got and the scores behind the choice.
    ///
    /// ```
    /// use svgmorph::{geometry::rectangle, Morph, Motion, Options};
    /// let (a, b) = (rectangle(0.0, 0.0, 4.0, 4.0), rectangle(2.0, 0.0, 6.0, 4.0));
    /// let options = Options::default().with_motion(Motion::Off);
    /// let text = Morph::new(&a, &b, &options)?.explain(Motion::Off);
    /// assert!(text.starts_with("2 parts"), "{text}");
    /// assert!(text.contains(": absorbed, area 8.0") && text.contains(": grown, area 8.0"), "{text}");
    /// # Ok::<(), svgmorph::Error>(())
    /// ```
    pub fn explain(&self, motion: Motion) -> String {
        let mut out = String::new();
        let _ = writeln!(
            out,
            "{} parts, {} vertices",
            self.parts.len(),
            self.vertex_count()
        );
        let _ = writeln!(out, "motion: {}", self.explain_motion(motion));
        for (i, (part, c)) in self.layout.parts.iter().zip(&self.choices).enumerate() {
            let kind = match part.kind {
                PartKind::Absorbed => "absorbed",
                PartKind::Grown => "grown",
            };
            let scores: Vec<String> = c
                .scores
                .iter()
                .map(|(u, s)| {
                    if s.is_nan() {
                        format!("{u}")
                    } else {
                        format!("{u} {s:.4}")
                    }
                })
                .collect();
            let why = if c.untried > 0 {
                format!(
                    "a score of 0, which no later candidate can beat; {} not tried",
                    c.untried
                )
            } else if c.scores.len() > 1 {
                "the lowest score".to_string()
            } else {
                "as asked".to_string()
            };
            let _ = writeln!(
                out,
                "part {i}: {kind}, area {:.1}, C_out {} / C_in {} vertices, d_max {:.2}: {} ({why}; {})",
                c.area,
                part.c_out.len(),
                part.c_in.len(),
                c.depth,
                c.used,
                scores.join(", ")
            );
        }
        out
    }

    /// The motion line: the similarity the morph carries, or why it has none.
    fn explain_motion(&self, motion: Motion) -> String {
        match &self.motion {
            Some(m) => format!(
                "the source is carried onto the destination by {} (laid onto the source, the destination covers {:.4} of their union, {:.4} as drawn; {} overlays); the rest grows in the carried frame",
                m.onto_source.inverse().describe(),
                m.iou_aligned,
                m.iou_drawn,
                m.evaluations
            ),
            None if motion == Motion::Off => {
                "none (--motion off); the shapes grow as drawn".to_string()
            }
            None => {
                let why = match align(&self.a, &self.b) {
                    Some(al) => format!(
                        "carried at best (by {}) the source covers {:.4} of the shapes' union, {:.4} as drawn; motion needs {MOTION_IOU}, aligning taking away {MOTION_GAIN} of the difference, and no --offset or --strict",
                        al.onto_source.inverse().describe(),
                        al.iou_aligned,
                        al.iou_drawn
                    ),
                    None => "a shape has no area".to_string(),
                };
                format!("none, the shapes grow as drawn: {why}")
            }
        }
    }
}
