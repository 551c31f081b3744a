//! Output (paper step 8): animated SVG and PNG frames, written atomically.

pub mod css;
pub(crate) mod curves;
pub mod frames;
pub mod html;
pub mod lottie;
pub mod raster;
pub mod smil;

use crate::error::{Error, Result};
use crate::geometry::Ring;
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

/// A viewBox attribute: `x y width height`, to four decimals.
pub(crate) fn view_box_attr(vb: kurbo::Rect) -> String {
    [vb.x0, vb.y0, vb.width(), vb.height()]
        .map(|v| number(v, 4))
        .join(" ")
}

/// Keyframe instants `xs` (in [0, 1]) scaled by `scale` and rounded to steps of
/// 1 / `per_unit`, each at least one step after the one before: where two are equal (the two
/// keyframes of a jump) the first is moved a step earlier, never before 0. For formats that
/// keep only the last of equal offsets (CSS, Lottie).
pub(crate) fn apart(xs: &[f64], scale: f64, per_unit: f64) -> Vec<f64> {
    let step = 1.0 / per_unit;
    let mut at: Vec<f64> = xs
        .iter()
        .map(|&x| (x * scale * per_unit).round() / per_unit)
        .collect();
    for i in (1..at.len()).rev() {
        if at[i - 1] > at[i] - step {
            at[i - 1] = at[i] - step;
        }
    }
    if let Some(first) = at.first_mut() {
        *first = first.max(0.0);
    }
    at
}

/// Path data for rings: per ring an absolute `M` then relative `l` offsets and `z`, so every
/// keyframe has the same commands when the rings have the same lengths.
///
/// Offsets are taken between the *rounded* absolute positions, so rounding never accumulates
/// along a ring: every vertex is within half a unit of the last decimal of where it is, in
/// every keyframe and in every in-between a player interpolates (interpolating the offsets
/// linearly interpolates their sums). Numbers are written short (`.5`, `-.25`, no separator
/// before a minus sign).
pub fn path_data(rings: &[Ring], decimals: usize) -> String {
    let mut d = String::with_capacity(rings.iter().map(|r| r.len() * 10 + 8).sum());
    let decimals = decimals.min(MAX_DECIMALS);
    let scale = 10f64.powi(decimals as i32);
    let q = |v: f64| quantize(v, scale);
    for ring in rings {
        let mut prev = (0i64, 0i64);
        for (i, p) in ring.iter().enumerate() {
            let cur = (q(p.x), q(p.y));
            if i == 0 {
                d.push('M');
                push_separated(&mut d, cur.0, decimals);
                push_separated(&mut d, cur.1, decimals);
                if ring.len() > 1 {
                    d.push('l');
                }
            } else {
                push_separated(&mut d, cur.0 - prev.0, decimals);
                push_separated(&mut d, cur.1 - prev.1, decimals);
            }
            prev = cur;
        }
        d.push('z');
    }
    d
}

/// Path data for rings written as curves ([`curves`]): per ring an absolute `M` at its first
/// break, then per span a relative `c` (control points and end, from the span's start) or
/// `l`, and `z` (which draws a last line back to the first break); offsets between rounded
/// absolute positions, as in [`path_data`]. Keyframe `k` of the rings `fitted` describes.
pub(crate) fn curve_data(
    rings: &[Ring],
    fitted: &[curves::Fitted],
    k: usize,
    decimals: usize,
) -> String {
    let decimals = decimals.min(MAX_DECIMALS);
    let scale = 10f64.powi(decimals as i32);
    let q = |p: crate::geometry::Point| (quantize(p.x, scale), quantize(p.y, scale));
    let mut d = String::new();
    for (ring, f) in rings.iter().zip(fitted) {
        let Some(&first) = f.breaks.first() else {
            continue;
        };
        let mut cur = q(ring[first]);
        d.push('M');
        push_separated(&mut d, cur.0, decimals);
        push_separated(&mut d, cur.1, decimals);
        let mut last = 'M';
        let spans = &f.spans[k];
        // A last line back to the first break is what `z` draws.
        let written = match spans.last() {
            Some(curves::Span::Line) => spans.len() - 1,
            _ => spans.len(),
        };
        for (s, span) in spans[..written].iter().enumerate() {
            let end = q(ring[f.breaks[(s + 1) % f.breaks.len()]]);
            let (command, points) = match *span {
                curves::Span::Line => ('l', vec![end]),
                curves::Span::Cubic(c1, c2) => ('c', vec![q(c1), q(c2), end]),
            };
            if command != last {
                d.push(command);
                last = command;
            }
            for p in points {
                push_separated(&mut d, p.0 - cur.0, decimals);
                push_separated(&mut d, p.1 - cur.1, decimals);
            }
            cur = end;
        }
        d.push('z');
    }
    d
}

/// Whether one ring, given in every keyframe, takes fewer bytes over all keyframes written as
/// `fitted` than as its polyline ([`path_data`]): a cubic's offsets span several edges, so
/// they take more digits than the points they stand for.
pub(crate) fn curves_are_shorter(
    frames: &[&Ring],
    fitted: &curves::Fitted,
    decimals: usize,
) -> bool {
    let (mut curved, mut plain) = (0, 0);
    for (k, r) in frames.iter().enumerate() {
        let ring = std::slice::from_ref(*r);
        curved += curve_data(ring, std::slice::from_ref(fitted), k, decimals).len();
        plain += path_data(ring, decimals).len();
    }
    curved < plain
}

/// `v` in units of the last written decimal (`scale` = 10^decimals), rounded; 0 for what is
/// not finite, and clamped to ±10^15.
fn quantize(v: f64, scale: f64) -> i64 {
    let r = (v * scale).round();
    if r.is_finite() {
        r.clamp(-1e15, 1e15) as i64
    } else {
        0
    }
}

/// The rings as written with `decimals` decimals (every coordinate rounded as
/// [`path_data`] rounds it).
pub(crate) fn round_rings(rings: &[Ring], decimals: usize) -> Vec<Ring> {
    let scale = 10f64.powi(decimals.min(MAX_DECIMALS) as i32);
    // (Integers up to 10^15 are exact in f64.)
    let q = |v: f64| quantize(v, scale) as f64 / scale;
    rings
        .iter()
        .map(|r| {
            r.iter()
                .map(|p| crate::geometry::Point::new(q(p.x), q(p.y)))
                .collect()
        })
        .collect()
}

/// The most decimals written (coordinates are stored as integers of that many decimals).
pub(crate) const MAX_DECIMALS: usize = 8;

/// Appends `v / 10^decimals` after a separator if the number needs one (it does not start with
/// a minus sign, and the text so far does not end in a command letter).
fn push_separated(d: &mut String, v: i64, decimals: usize) {
    let last = d.as_bytes().last().copied().unwrap_or(b' ');
    if v >= 0 && !last.is_ascii_alphabetic() {
        d.push(' ');
    }
    push_scaled(d, v, decimals);
}

/// Appends `v / 10^decimals` in the shortest form: no trailing zeros, no leading `0` before the
/// point, no `-0`.
fn push_scaled(d: &mut String, v: i64, decimals: usize) {
    let mut digits = [0u8; 24];
    let mut n = v.unsigned_abs();
    let mut len = 0;
    while n > 0 || len <= decimals {
        digits[len] = b'0' + (n % 10) as u8;
        n /= 10;
        len += 1;
    }
    // digits[..len] is little-endian and has at least decimals + 1 digits.
    let mut lo = 0;
    while lo < decimals && digits[lo] == b'0' {
        lo += 1;
    }
    if v < 0 && digits[lo..len].iter().any(|&c| c != b'0') {
        d.push('-');
    }
    let int = &digits[decimals..len];
    if !(int.len() == 1 && int[0] == b'0' && lo < decimals) {
        d.extend(int.iter().rev().map(|&c| c as char));
    }
    if lo < decimals {
        d.push('.');
        d.extend(digits[lo..decimals].iter().rev().map(|&c| c as char));
    }
}

/// Decimals that keep every written vertex within 0.05 px of its place when the drawing is
/// shown at `px_per_unit` pixels per user unit: rounding moves a point by at most half a unit
/// of the last decimal on each axis, √2/2 · 10^−d in all.
pub(crate) fn default_decimals(px_per_unit: f64) -> usize {
    let s = if px_per_unit.is_finite() && px_per_unit > 0.0 {
        px_per_unit
    } else {
        1.0
    };
    let mut d = 0;
    while d < MAX_DECIMALS && std::f64::consts::FRAC_1_SQRT_2 * 10f64.powi(-(d as i32)) * s >= 0.05
    {
        d += 1;
    }
    d
}

/// How far, as a share of the drawing's diagonal, rounding may move a written vertex.
pub const PRECISION: f64 = 1e-4;

/// Decimals that keep every written vertex within [`PRECISION`] of the diagonal of `view_box`
/// from its place (whatever the viewBox's units: 3 decimals on a 24-unit icon, 1 on a
/// 512-unit one): rounding moves a point by at most √2/2 · 10^−d.
pub(crate) fn decimals_for(view_box: kurbo::Rect) -> usize {
    let diag = view_box.width().hypot(view_box.height());
    if !(diag.is_finite() && diag > 0.0) {
        return default_decimals(1.0);
    }
    let mut d = 0;
    while d < MAX_DECIMALS
        && std::f64::consts::FRAC_1_SQRT_2 * 10f64.powi(-(d as i32)) > PRECISION * diag
    {
        d += 1;
    }
    d
}

/// How far rounding to `decimals` decimals may move a point: √2/2 · 10^−d.
pub(crate) fn rounding_error(decimals: usize) -> f64 {
    std::f64::consts::FRAC_1_SQRT_2 * 10f64.powi(-(decimals.min(MAX_DECIMALS) as i32))
}

/// The message of an I/O error without the path some crates append to it ("… at path …").
fn plain(e: &std::io::Error) -> String {
    let s = e.to_string();
    match s.find(" at path ") {
        Some(i) => s[..i].to_string(),
        None => s,
    }
}

/// Writes `data` to `path` through a temporary file in the same folder (made if missing), then
/// renames it, so that a failure never leaves a half-written or clobbered file.
///
/// A path that exists but is not a regular file (a device such as `/dev/null`, a pipe) is
/// written in place: renaming over it would replace the device with a file.
pub fn write_atomic(path: &Path, data: &[u8]) -> Result<()> {
    write_replacing(path, data, true)
}

/// [`write_atomic`] without waiting for the data to reach the disk: a reader never sees a
/// half-written file, but a power cut may lose it. For frames, which are many, small and made
/// again at will.
pub(crate) fn write_atomic_unsynced(path: &Path, data: &[u8]) -> Result<()> {
    write_replacing(path, data, false)
}

fn write_replacing(path: &Path, data: &[u8], sync: bool) -> Result<()> {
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
    // A missing folder is made, as for frames.
    std::fs::create_dir_all(dir).map_err(|source| Error::Io {
        path: dir.to_path_buf(),
        source,
    })?;
    // Errors name the file asked for, never the temporary one.
    let io = |e: std::io::Error| io(std::io::Error::new(e.kind(), plain(&e)));
    // A new file gets the permissions any program's would (0666 less the umask), a replaced
    // file keeps its own, not a temporary file's owner-only ones.
    let permissions = std::fs::metadata(path).map(|m| m.permissions()).ok();
    let mut builder = tempfile::Builder::new();
    builder.prefix(".svgmorph-").suffix(".tmp");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    let mut tmp = builder.tempfile_in(dir).map_err(io)?;
    if let Some(p) = permissions {
        tmp.as_file().set_permissions(p).map_err(io)?;
    }
    tmp.write_all(data).map_err(io)?;
    if sync {
        tmp.as_file().sync_all().map_err(io)?;
    }
    tmp.persist(path).map_err(|e| io(e.error))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ring_left_a_polyline_is_written_as_the_polyline_is() {
        use crate::geometry::Point;
        let ring: Ring = (0..12)
            .map(|i| {
                let r = if i % 2 == 0 { 10.0 } else { 6.0 };
                let a = std::f64::consts::TAU * i as f64 / 12.0;
                Point::new(r * a.cos(), r * a.sin())
            })
            .collect();
        let fitted = curves::Fitted::polyline(ring.len(), 1);
        let rings = [ring];
        assert_eq!(
            curve_data(&rings, std::slice::from_ref(&fitted), 0, 3),
            path_data(&rings, 3)
        );
        // A star is all corners: the fit leaves it a polyline.
        let fit = curves::fit_ring(&[&rings[0]], 1e-3);
        assert_eq!(fit.breaks, fitted.breaks);
    }

    #[test]
    fn numbers_are_short_and_never_nan() {
        assert_eq!(number(0.1 + 0.2, 3), "0.3");
        assert_eq!(number(-0.0001, 2), "0");
        assert_eq!(number(f64::NAN, 2), "0");
        assert_eq!(number(12.0, 2), "12");
        assert_eq!(number(-1.25, 1), "-1.2");
    }

    #[test]
    fn decimals_follow_the_drawing_size() {
        let square = |s: f64| kurbo::Rect::new(0.0, 0.0, s, s);
        assert_eq!(decimals_for(square(24.0)), 3);
        assert_eq!(decimals_for(square(512.0)), 1);
        assert_eq!(decimals_for(square(1.0)), 4);
        for s in [0.01, 0.3, 1.0, 7.0, 21.3, 24.0, 448.0, 512.0, 1e4] {
            let d = decimals_for(square(s));
            let diag = s * std::f64::consts::SQRT_2;
            assert!(rounding_error(d) <= PRECISION * diag, "{s}");
            assert!(
                d == 0 || rounding_error(d - 1) > PRECISION * diag,
                "{s}: fewest"
            );
        }
    }

    #[test]
    fn decimals_keep_the_error_under_a_twentieth_of_a_pixel() {
        assert_eq!(default_decimals(1.0), 2);
        assert_eq!(default_decimals(0.1), 1);
        assert_eq!(default_decimals(20.0), 3);
        for s in [0.01, 0.3, 1.0, 7.0, 21.3, 512.0] {
            let d = default_decimals(s);
            assert!(std::f64::consts::FRAC_1_SQRT_2 * 10f64.powi(-(d as i32)) * s < 0.05);
        }
    }

    #[test]
    fn path_data_is_short_and_does_not_accumulate_rounding() {
        use crate::geometry::Point;
        let ring: Ring = vec![
            Point::new(10.0, 0.5),
            Point::new(10.004, -0.25),
            Point::new(0.0, 0.0),
        ];
        assert_eq!(path_data(&[ring], 2), "M10 .5l0-.75-10 .25z");
        // A long ring of steps just under the rounding: the last vertex is still exact.
        let ring: Ring = (0..1000)
            .map(|i| Point::new(i as f64 * 0.0149, 0.0))
            .collect();
        let d = path_data(std::slice::from_ref(&ring), 2);
        let tree = usvg::Tree::from_str(
            &format!(r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 20 20"><path d="{d}"/></svg>"#),
            &usvg::Options::default(),
        )
        .unwrap();
        let usvg::Node::Path(p) = &tree.root().children()[0] else {
            panic!("not a path")
        };
        let last = p.data().points()[999];
        assert!(
            (last.x as f64 - ring[999].x).abs() <= 0.005 + 1e-4,
            "{last:?}"
        );
    }

    #[cfg(unix)]
    #[test]
    fn written_files_are_readable_by_others_and_keep_their_permissions() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let new = dir.path().join("new.svg");
        write_atomic(&new, b"x").unwrap();
        let mode = std::fs::metadata(&new).unwrap().permissions().mode();
        assert_ne!(mode & 0o044, 0, "{mode:o}");
        let old = dir.path().join("old.svg");
        std::fs::write(&old, b"y").unwrap();
        std::fs::set_permissions(&old, std::fs::Permissions::from_mode(0o640)).unwrap();
        write_atomic(&old, b"z").unwrap();
        let mode = std::fs::metadata(&old).unwrap().permissions().mode();
        assert_eq!(mode & 0o777, 0o640);
        assert_eq!(std::fs::read(&old).unwrap(), b"z");
    }

    #[test]
    fn scaled_numbers_are_shortest() {
        let f = |v: i64, d: usize| {
            let mut s = String::new();
            push_scaled(&mut s, v, d);
            s
        };
        assert_eq!(f(0, 2), "0");
        assert_eq!(f(5, 1), ".5");
        assert_eq!(f(-5, 2), "-.05");
        assert_eq!(f(1200, 2), "12");
        assert_eq!(f(-1234, 2), "-12.34");
        assert_eq!(f(7, 0), "7");
        assert_eq!(f(-100, 2), "-1");
    }
}
