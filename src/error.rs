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
    #[error("{}{reason}", prefix(pair))]
    NoCrossing {
        /// The two documents, when the morph was asked for through [`crate::Scene`].
        pair: Option<Pair>,
        /// How the shapes miss each other.
        reason: NoCrossing,
    },
    /// The shapes are of a kind this version cannot morph yet.
    #[error("{}{reason}", prefix(pair))]
    Unsupported {
        /// The two documents, when the morph was asked for through [`crate::Scene`].
        pair: Option<Pair>,
        /// What cannot be morphed.
        reason: Unsupported,
    },
    /// A setting is out of range, or picks nothing (a core choice, a spacing, an image size).
    #[error("{message}")]
    Invalid {
        /// The setting, as the command line names it (`spacing`, `core`, `size`, `frames`).
        setting: &'static str,
        /// What is wrong with it.
        message: String,
    },
    /// An image could not be encoded.
    #[error("{}{format} encoding failed: {reason}", path.as_ref().map_or(String::new(), |p| format!("{}: ", p.display())))]
    Encoding {
        /// The format: `PNG`, `GIF`, `APNG`.
        format: &'static str,
        /// The file being written, if any.
        path: Option<PathBuf>,
        /// What the encoder said.
        reason: String,
    },
    /// A bug in svgmorph: something it made itself could not be used (please report it).
    #[error("internal error {0}")]
    Internal(String),
}

/// The two documents of a morph, named in its errors.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Pair {
    /// The source document.
    pub source: PathBuf,
    /// The destination document.
    pub destination: PathBuf,
}

fn prefix(pair: &Option<Pair>) -> String {
    pair.as_ref().map_or(String::new(), |p| {
        format!("{} -> {}: ", p.source.display(), p.destination.display())
    })
}

/// How two shapes miss each other ([`Error::NoCrossing`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum NoCrossing {
    /// They do not overlap (and were not moved to: an offset was given, or strict asked).
    #[error("the shapes do not overlap")]
    Apart,
    /// They do not overlap even moved onto each other.
    #[error("the shapes do not overlap, even centroid on centroid or pole on pole; choose where they meet with --offset DX,DY")]
    ApartEvenMoved,
    /// One lies inside the other and strict forbids the slit that would morph them.
    #[error("one shape lies inside the other without their outlines crossing")]
    Nested,
}

/// Which end of a morph.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum End {
    /// The source, at t = 0.
    Source,
    /// The destination, at t = 1.
    Destination,
}

impl std::fmt::Display for End {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            End::Source => "source",
            End::Destination => "destination",
        })
    }
}

/// What this version cannot morph ([`Error::Unsupported`]).
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Unsupported {
    /// An end frame would miss its input by more than [`crate::END_TOLERANCE`] of its area.
    #[error("this pair cannot be morphed exactly yet: the {end} would be off by {:.1} % of its area", 100.0 * share)]
    EndOff {
        /// The end.
        end: End,
        /// The share of its area it would miss or add.
        share: f64,
    },
    /// A part runs round a piece of the overlap it does not fill.
    #[error("a part around a piece of the overlap is not supported yet")]
    AroundOverlap,
    /// A part's outline could not be cut at its intersection vertices.
    #[error("a part's outline could not be cut at its intersection vertices")]
    Uncut,
}

impl Error {
    /// The error, naming the pair of documents it is about (a morph's own errors).
    pub fn for_pair(self, source: &std::path::Path, destination: &std::path::Path) -> Error {
        let pair = Some(Pair {
            source: source.to_path_buf(),
            destination: destination.to_path_buf(),
        });
        match self {
            Error::NoCrossing { reason, .. } => Error::NoCrossing { pair, reason },
            Error::Unsupported { reason, .. } => Error::Unsupported { pair, reason },
            other => other,
        }
    }
}

/// The result type of this crate.
pub type Result<T> = std::result::Result<T, Error>;
