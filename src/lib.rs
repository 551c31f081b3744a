//! svgmorph: morph one SVG shape into another the way things grow.
//!
//! An implementation and extension of Málková, Parus, Kolingerová and Beneš, "An intuitive
//! polygon morphing" (The Visual Computer, 2009). The overlap of the two shapes is the core;
//! the parts of the source outside it are absorbed into the core and the parts of the
//! destination grow out of it. The modules follow the paper's pipeline:
//!
//! 0. `align`: the similarity that lays the destination onto the source; similar shapes
//!    move (turn, scale, slide) and only what still differs grows (beyond the paper).
//! 1. [`input`]: SVG to regions (usvg, kurbo flattening).
//! 2. `overlap`: core and parts (i_overlay), and where shapes that do not overlap meet.
//! 4. `chains` (the first half of step 4, run before step 3 so that resampling keeps the
//!    intersection vertices): the core's outline cut into runs, each part into C_in and C_out.
//! 3. `resample`: equidistant resampling of every chain (the [`Density`]); a `Sampling`
//!    (spacing, reach, pins) travels on.
//! 4. `distance`: each part split into its two sides and matched (a `Matching`), every vertex
//!    given its level, its depth inside the part.
//! 5. `paths`: vertex paths ([`Method`]: Perimeter, Midpoint, Projection, Depth; `Auto`
//!    per part, by the quality measures).
//! 6. `merge`: one ring with a path per moving vertex; `geometry::untangle` repairs frames
//!    on the fixed vertices' mask.
//! 7. `timeline`: easing and keyframe times.
//! 8. [`output`]: animated SVG (SMIL), Lottie, CSS, an HTML preview, GIF, APNG and PNG frames.
//!
//! `morph.rs` only sequences the steps. [`quality`] measures a morph as it is drawn and as a
//! player plays it. The modules are private: what a user needs is re-exported here, the
//! products of each step (for inspection and benchmarks) in [`stages`].
//!
//! [`Scene`] is the front door from two SVG documents to the written animation.
//!
//! ```
//! use svgmorph::{Morph, Options, geometry::Point};
//! let square = |x: f64| vec![vec![vec![
//!     Point::new(x, 0.0), Point::new(x + 4.0, 0.0), Point::new(x + 4.0, 4.0), Point::new(x, 4.0),
//! ]]];
//! let morph = Morph::new(&square(0.0), &square(2.0), &Options::default()).unwrap();
//! let half_way = morph.rings_at(0.5);
//! assert_eq!(half_way[0].len(), morph.vertex_count());
//! ```
#![forbid(unsafe_code)]
#![warn(unreachable_pub)]

mod align;
mod chains;
mod distance;
pub mod error;
mod explain;
pub mod geometry;
pub mod input;
mod merge;
mod morph;
pub mod output;
mod overlap;
mod paths;
pub mod quality;
mod resample;
mod scene;
mod timeline;

pub use align::Motion;
pub use error::{Error, Result};
pub use input::{Document, Paint, Pairing, Scale};
pub use morph::{Morph, Options, DEFAULT_POINTS, END_TOLERANCE, MAX_REFINE, MOTION_END_TOLERANCE};
pub use overlap::CoreChoice;
pub use paths::{Method, PathShape};
pub use resample::Density;
pub use scene::{Morphed, Scene};
pub use timeline::{key_times, Easing};

/// What each step of the pipeline made, as a [`Morph`] keeps it, and the steps that can be run
/// on their own: for inspection, pictures of the stages and benchmarks.
///
/// ```
/// use svgmorph::geometry::rectangle;
/// use svgmorph::stages::{layout, overlap};
/// let ov = overlap(&rectangle(0.0, 0.0, 4.0, 4.0), &rectangle(2.0, 0.0, 6.0, 4.0));
/// let chains = layout(&ov)?;
/// assert_eq!(chains.parts.len(), 2);
/// # Ok::<(), svgmorph::Error>(())
/// ```
pub mod stages {
    pub use crate::align::{align, decide, Alignment, MOTION_GAIN, MOTION_IOU};
    pub use crate::chains::{layout, Border, Island, Layout, Outline, Part, PartKind, Run};
    pub use crate::distance::{split_by_geodesic, Split};
    pub use crate::overlap::{overlap, Overlap};
    pub use crate::paths::{Choice, Used};
}
