//! svgmorph: morph one SVG shape into another the way things grow.
//!
//! An implementation and extension of Málková, Parus, Kolingerová and Beneš, "An intuitive
//! polygon morphing" (The Visual Computer, 2009). The overlap of the two shapes is the core;
//! the parts of the source outside it are absorbed into the core and the parts of the
//! destination grow out of it. The modules follow the paper's pipeline:
//!
//! 0. [`align`]: the similarity that lays the destination onto the source; similar shapes
//!    move (turn, scale, slide) and only what still differs grows (beyond the paper).
//! 1. [`input`]: SVG to regions (usvg, kurbo flattening).
//! 2. [`overlap`]: core and parts (i_overlay).
//! 3. [`geometry::resample`]: equidistant resampling of every chain.
//! 4. [`chains`], [`distance`]: C_in / C_out, intersection vertices, topological distance.
//! 5. [`paths`]: vertex paths (Perimeter, Midpoint and Projection growing; `auto` per part).
//! 6. [`merge`]: one ring with a path per moving vertex.
//! 7. [`timeline`]: easing and keyframes.
//! 8. [`output`]: animated SVG (SMIL) and PNG frames (resvg).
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

pub mod align;
pub mod chains;
pub mod distance;
pub mod error;
mod explain;
pub mod geometry;
pub mod input;
pub mod merge;
pub mod morph;
pub mod output;
pub mod overlap;
pub mod paths;
pub mod quality;
pub mod resample;
pub mod scene;
pub mod timeline;

pub use align::Motion;
pub use error::{Error, Result};
pub use morph::{Density, Morph, Options};
pub use paths::{Method, PathShape};
pub use scene::{Morphed, Scene};
pub use timeline::Easing;
