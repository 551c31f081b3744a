//! Output (paper step 8): animated SVG and PNG frames, written atomically.

pub mod frames;
pub mod smil;

use crate::error::{Error, Result};
use crate::geometry::Ring;
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::Path;

/// Formats a number with at most `decimals` decimals, without trailing zeros or `-0`.
pub fn number(v: f64, decimals: usize) -> String {
    let v = if v.is_finite() { v } else { 0.0 };
    let mut s = format!("{v:.decimals$}");
    if s.contains('.') {
        while s.ends_with('0') {
            s.pop();
        }
        if s.ends_with('.') {
            s.pop();
        }
    }
    if s == "-0" {
        s = "0".into();
    }
    s
}

/// Path data for rings: absolute `M`, `L` … `Z` per ring, so every keyframe has the same
/// commands when the rings have the same lengths.
pub fn path_data(rings: &[Ring], decimals: usize) -> String {
    let mut d = String::with_capacity(rings.iter().map(|r| r.len() * 16).sum());
    for ring in rings {
        for (i, p) in ring.iter().enumerate() {
            let cmd = if i == 0 { 'M' } else { 'L' };
            if !d.is_empty() {
                d.push(' ');
            }
            let _ = write!(
                d,
                "{cmd}{} {}",
                number(p.x, decimals),
                number(p.y, decimals)
            );
        }
        d.push_str(" Z");
    }
    d
}

/// Decimals that keep coordinates within 1/2000 of the drawing's size (0.05 px at 100 px per
/// unit of the larger side, 0.25 px at 512 px).
pub fn default_decimals(size: f64) -> usize {
    let step = size.abs().max(1e-9) / 2000.0;
    (-step.log10()).ceil().clamp(0.0, 8.0) as usize
}

/// Writes `data` to `path` through a temporary file in the same folder, then renames it, so
/// that a failure never leaves a half-written or clobbered file.
///
/// A path that exists but is not a regular file (a device such as `/dev/null`, a pipe) is
/// written in place: renaming over it would replace the device with a file.
pub fn write_atomic(path: &Path, data: &[u8]) -> Result<()> {
    let io = |source| Error::Io {
        path: path.to_path_buf(),
        source,
    };
    if std::fs::metadata(path).is_ok_and(|m| !m.is_file() && !m.is_dir()) {
        let mut f = std::fs::OpenOptions::new()
            .write(true)
            .open(path)
            .map_err(io)?;
        return f.write_all(data).map_err(io);
    }
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let mut tmp = tempfile::Builder::new()
        .prefix(".svgmorph-")
        .suffix(".tmp")
        .tempfile_in(dir)
        .map_err(io)?;
    tmp.write_all(data).map_err(io)?;
    tmp.as_file().sync_all().map_err(io)?;
    tmp.persist(path).map_err(|e| io(e.error))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short_and_never_nan() {
        assert_eq!(number(0.1 + 0.2, 3), "0.3");
        assert_eq!(number(-0.0001, 2), "0");
        assert_eq!(number(f64::NAN, 2), "0");
        assert_eq!(number(12.0, 2), "12");
        assert_eq!(number(-1.25, 1), "-1.2");
    }

    #[test]
    fn decimals_follow_size() {
        assert_eq!(default_decimals(512.0), 1);
        assert_eq!(default_decimals(24.0), 2);
    }
}
