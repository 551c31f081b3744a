//! svgmorph: morph one SVG shape into another the way things grow.
//!
//! An implementation and extension of Málková, Parus, Kolingerová and Beneš, "An intuitive
//! polygon morphing" (The Visual Computer, 2009).
#![forbid(unsafe_code)]

pub mod chains;
pub mod error;
pub mod geometry;
pub mod input;
pub mod overlap;

pub use error::{Error, Result};
