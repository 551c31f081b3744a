//! The error type.

use std::path::PathBuf;

/// Everything that can go wrong between reading two files and writing a morph.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// What the system said.
        source: std::io::Error,
    },
    /// The input is larger than `input::MAX_FILE_SIZE`.
    #[error("{}: file is {size} bytes, over the limit of {limit} bytes", path.display())]
    TooLarge {
        /// The file.
        path: PathBuf,
        /// Its size.
        size: u64,
        /// The limit.
        limit: u64,
    },
    /// The file is not an SVG document usvg can read.
    #[error("{}: not a valid SVG document: {reason}", path.display())]
    NotSvg {
        /// The file.
        path: PathBuf,
        /// What the parser said.
        reason: String,
    },
    /// The document has no visible filled area to morph.
    #[error("{}: no filled geometry to morph{detail}", path.display())]
    NoGeometry {
        /// The file.
        path: PathBuf,
        /// Extra words on what was found instead (may be empty).
        detail: String,
    },
    /// The two shapes do not overlap, or one lies inside the other without crossing it.
    #[error("{0}")]
    NoCrossing(String),
    /// The shapes are of a kind this version cannot morph yet.
    #[error("{0}")]
    Unsupported(String),
    /// A command-line value is out of range.
    #[error("{0}")]
    Usage(String),
}

/// The result type of this crate.
pub type Result<T> = std::result::Result<T, Error>;
