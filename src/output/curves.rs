//! Keyframes as cubic Béziers (`--curves`): each ring of a layer gets one command structure
//! for all its keyframes, so that a player can interpolate them.
//!
//! The structure is a set of *breaks*, vertices of the ring where one span ends and the next
//! begins, the same vertices in every keyframe. A vertex is a *corner* where the ring turns
//! sharply there in any keyframe (or where an edge beside it has no length): the spans meet
//! there at an angle. Between breaks, every keyframe's vertices are fitted with one cubic
//! Bézier (flo_curves' `fit_curve_cubic`, its end tangents the ring's own: one-sided at a
//! corner, through the neighbours elsewhere, so smooth breaks stay smooth). From each break
//! the span runs as far as one cubic stays within the tolerance of the polyline in every
//! keyframe (bisection on its length), and the next span starts there. A span straight in
//! every keyframe is written as a line.

use crate::geometry::polygon::{chain_length, nearest_on_segment};
use crate::geometry::{Point, Ring};
use flo_curves::bezier::{fit_curve_cubic, Curve};
use flo_curves::{BezierCurve, Coord2};
use kurbo::{CubicBez, ParamCurveArclen, ParamCurveNearest, Vec2};

/// A turn sharper than this (in radians, about 35°) at a vertex in any keyframe makes it a
/// corner.
const CORNER: f64 = 0.6;

/// One span of a ring in one keyframe, from a break to the next.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Span {
    /// A straight line.
    Line,
    /// A cubic Bézier with these two control points.
    Cubic(Point, Point),
}

/// A ring in every keyframe: its breaks (vertex indices, increasing; the ring is written from
/// the first) and, per keyframe, the span from each break to the next (the last back to the
/// first).
#[derive(Clone, Debug)]
pub(crate) struct Fitted {
    /// The break vertices.
    pub breaks: Vec<usize>,
    /// `spans[k][s]`: span `s` in keyframe `k`; every keyframe has the same lines and cubics.
    pub spans: Vec<Vec<Span>>,
}

impl Fitted {
    /// A ring of `n` vertices in `keyframes` keyframes as its polyline: every vertex a break,
    /// every span a line.
    pub(crate) fn polyline(n: usize, keyframes: usize) -> Fitted {
        Fitted {
            breaks: (0..n).collect(),
            spans: vec![vec![Span::Line; n]; keyframes],
        }
    }
}

/// Fits one ring, given in every keyframe (`frames[k]`, all of one length), within `tol`.
///
/// Where the curves would take as many numbers as the polyline (a cubic takes three
/// points, a line one), the ring stays the polyline: every vertex a break, every span a line.
pub(crate) fn fit_ring(frames: &[&Ring], tol: f64) -> Fitted {
    let n = frames.first().map_or(0, |r| r.len());
    let polyline = || Fitted::polyline(n, frames.len());
    if n < 4 || frames.iter().any(|r| r.len() != n) {
        // Too few vertices to gain anything.
        return polyline();
    }
    let intervals: Vec<(usize, usize)> = frames
        .iter()
        .flat_map(|r| corner_clusters(r, tol))
        .collect();
    let mut breaks = stab(n, &intervals);
    let mut corner = vec![false; n];
    for &b in &breaks {
        corner[b] = true;
    }
    if breaks.is_empty() {
        breaks = vec![0, n / 3, 2 * n / 3];
    }
    let mut out_breaks = Vec::new();
    let mut out_spans: Vec<Vec<Span>> = vec![Vec::new(); frames.len()];
    for (s, &b0) in breaks.iter().enumerate() {
        let b1 = breaks[(s + 1) % breaks.len()];
        let len = (b1 + n - b0 - 1) % n + 1;
        fit_span(
            frames,
            &corner,
            b0,
            len,
            tol,
            &mut out_breaks,
            &mut out_spans,
        );
    }
    let points: usize = out_spans[0]
        .iter()
        .map(|s| if *s == Span::Line { 1 } else { 3 })
        .sum();
    if points >= n {
        return polyline();
    }
    Fitted {
        breaks: out_breaks,
        spans: out_spans,
    }
}

/// Where ring `r` has corners, as runs of vertices `(first, count)` (`first + count` may
/// pass the end: the ring goes round): a vertex where it turns sharply ([`is_corner`]), with
/// the vertices run together with it (each within `tol` of the run's first), where parts
/// wait to grow or have been absorbed. A break at any vertex of a run keeps the corner.
fn corner_clusters(r: &[Point], tol: f64) -> Vec<(usize, usize)> {
    let n = r.len();
    // Start where a run cannot go on from the vertex before.
    let Some(start) = (0..n).find(|&i| r[(i + n - 1) % n].distance(r[i]) > tol) else {
        // The whole ring is within the tolerance of a point: no corner to keep.
        return Vec::new();
    };
    let mut out = Vec::new();
    let mut k = 0;
    while k < n {
        let first = (start + k) % n;
        let mut count = 1;
        while k + count < n && r[(start + k + count) % n].distance(r[first]) <= tol {
            count += 1;
        }
        if (0..count).any(|j| is_corner(r, (first + j) % n, tol)) {
            out.push((first, count));
        }
        k += count;
    }
    out
}

/// The fewest vertices of a ring of `n` that meet every run `(first, count)` (greedy on the
/// runs' last vertices, from a vertex no run holds where there is one), in increasing order.
fn stab(n: usize, runs: &[(usize, usize)]) -> Vec<usize> {
    let mut held = vec![false; n];
    for &(first, count) in runs {
        for j in 0..count {
            held[(first + j) % n] = true;
        }
    }
    let origin = (0..n).find(|&i| !held[i]).unwrap_or(0);
    // Runs as positions from the origin; one that holds the origin (when every vertex is
    // held) is cut there.
    let mut spans: Vec<(usize, usize)> = runs
        .iter()
        .map(|&(first, count)| {
            let lo = (first + n - origin) % n;
            (lo, (lo + count - 1).min(n - 1))
        })
        .collect();
    spans.sort_by_key(|&(lo, hi)| (hi, lo));
    let mut picked: Vec<usize> = Vec::new();
    for (lo, hi) in spans {
        if picked.last().is_some_and(|&p| p >= lo) {
            continue;
        }
        picked.push(hi);
    }
    let mut out: Vec<usize> = picked.into_iter().map(|p| (p + origin) % n).collect();
    out.sort_unstable();
    out
}

/// The first vertex of `r` from `i`, stepping by `step` (±1), farther than `min` from
/// vertex `i`; `None` when the whole ring is that close.
fn away(r: &[Point], i: usize, step: isize, min: f64) -> Option<Point> {
    let n = r.len() as isize;
    (1..n)
        .map(|k| r[(i as isize + step * k).rem_euclid(n) as usize])
        .find(|p| p.distance(r[i]) > min)
}

/// Whether the ring turns by more than [`CORNER`] at vertex `i`, measured to the nearest
/// vertices on either side farther than `min` (so that vertices run together where parts are
/// absorbed, and wiggles smaller than the tolerance, make no corners).
fn is_corner(r: &[Point], i: usize, min: f64) -> bool {
    let (Some(a), Some(c)) = (away(r, i, -1, min), away(r, i, 1, min)) else {
        return false;
    };
    let (u, v) = (r[i] - a, c - r[i]);
    u.cross(v).atan2(u.dot(v)).abs() > CORNER
}

/// Fits the stretch of `len` edges from break `b0` (to the next corner) in every keyframe
/// with as few spans as it takes: from each break, the longest span that one cubic (or a
/// line) fits within `tol` in every keyframe, found by bisection on its length; appends the
/// breaks and spans.
fn fit_span(
    frames: &[&Ring],
    corner: &[bool],
    b0: usize,
    len: usize,
    tol: f64,
    breaks: &mut Vec<usize>,
    spans: &mut [Vec<Span>],
) {
    let n = frames[0].len();
    let fit_all = |from: usize, len: usize| -> Option<Vec<Span>> {
        frames
            .iter()
            .map(|r| fit_one(r, corner, from, len, tol))
            .collect()
    };
    let (mut from, mut left) = (b0, len);
    while left > 0 {
        // One edge always fits (as a line); bisect for the longest span that fits.
        let (good, mut fits) = match fit_all(from, left) {
            Some(f) => (left, f),
            None => {
                let (mut lo, mut hi) = (1, left);
                let mut best = fit_all(from, 1).expect("one edge is a line");
                while hi - lo > 1 {
                    let mid = (lo + hi) / 2;
                    match fit_all(from, mid) {
                        Some(f) => (lo, best) = (mid, f),
                        None => hi = mid,
                    }
                }
                (lo, best)
            }
        };
        let all_lines = fits.iter().all(|f| *f == Span::Line);
        if !all_lines && good <= 3 {
            // A cubic takes three points: over three edges or fewer, the edges themselves
            // (exact, and shorter numbers) take no more.
            for j in 0..good {
                breaks.push((from + j) % n);
                for s in spans.iter_mut() {
                    s.push(Span::Line);
                }
            }
            from = (from + good) % n;
            left -= good;
            continue;
        }
        breaks.push(from);
        for (k, (f, r)) in fits.drain(..).zip(frames).enumerate() {
            let span = match f {
                // A line among cubics is a cubic with its control points on the line.
                Span::Line if !all_lines => {
                    let (p, q) = (r[from], r[(from + good) % n]);
                    Span::Cubic(p.lerp(q, 1.0 / 3.0), p.lerp(q, 2.0 / 3.0))
                }
                other => other,
            };
            spans[k].push(span);
        }
        from = (from + good) % n;
        left -= good;
    }
}

/// The span of `len` edges from vertex `b0` of `r` as a line (every vertex within `tol` of
/// the chord) or as one cubic within `tol` of the polyline; `None` when one cubic does not
/// fit.
fn fit_one(r: &[Point], corner: &[bool], b0: usize, len: usize, tol: f64) -> Option<Span> {
    let n = r.len();
    let pts: Vec<Point> = (0..=len).map(|k| r[(b0 + k) % n]).collect();
    let (p, q) = (pts[0], pts[len]);
    let near_chord = |x: Point| nearest_on_segment(x, p, q).distance(x) <= tol;
    if len == 1 || pts.iter().all(|&x| near_chord(x)) {
        return Some(Span::Line);
    }
    let b1 = (b0 + len) % n;
    let unit = |v: Vec2| (v.hypot() > 0.0).then(|| v / v.hypot());
    let chord = unit(q - p);
    // One-sided tangents at a corner, through the neighbours elsewhere (past vertices run
    // together with the break).
    let side = |i: usize, step: isize| away(r, i, step, tol);
    let forward = match (corner[b0], side(b0, 1), side(b0, -1)) {
        (true, Some(c), _) => unit(c - p),
        (false, Some(c), Some(a)) => unit(c - a),
        _ => None,
    };
    let backward = match (corner[b1], side(b1, -1), side(b1, 1)) {
        (true, Some(a), _) => unit(a - q),
        (false, Some(a), Some(c)) => unit(a - c),
        _ => None,
    };
    let (t0, t1) = (forward.or(chord)?, backward.or(chord.map(|c| -c))?);
    // Vertices run together count once in the fit (they are all checked below).
    let mut coords: Vec<Coord2> = pts.iter().map(|p| Coord2(p.x, p.y)).collect();
    coords.dedup_by(|a, b| a.0 == b.0 && a.1 == b.1);
    let curves: Vec<Curve<Coord2>> =
        fit_curve_cubic(&coords, &Coord2(t0.x, t0.y), &Coord2(t1.x, t1.y), tol);
    let [curve] = curves.as_slice() else {
        return None;
    };
    let (c1, c2) = curve.control_points();
    let (c1, c2) = (Point::new(c1.0, c1.1), Point::new(c2.0, c2.1));
    let bez = CubicBez::new(p, c1, c2, q);
    // Within the tolerance of the polyline: at every vertex and every edge's middle.
    let off = |x: Point| bez.nearest(x, 1e-9).distance_sq.sqrt();
    // And no loop or overshoot between them: not longer than the polyline by more than the
    // tolerance allows.
    let polyline = chain_length(&pts);
    let fits = pts.iter().all(|&x| off(x) <= tol)
        && pts.windows(2).all(|w| off(w[0].midpoint(w[1])) <= tol)
        && bez.arclen(tol * 1e-3) <= polyline + 2.0 * tol;
    fits.then_some(Span::Cubic(c1, c2))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn circle(n: usize, r: f64) -> Ring {
        (0..n)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / n as f64;
                Point::new(r * a.cos(), r * a.sin())
            })
            .collect()
    }

    #[test]
    fn a_circle_takes_a_few_cubics_within_the_tolerance() {
        let (ring, tol) = (circle(400, 10.0), 1e-3);
        let f = fit_ring(&[&ring], tol);
        assert!(f.breaks.len() <= 8, "{} breaks", f.breaks.len());
        // Every vertex of the circle lies within the tolerance of its span's cubic.
        for (s, span) in f.spans[0].iter().enumerate() {
            let Span::Cubic(c1, c2) = *span else {
                panic!("span {s} is a line");
            };
            let (b0, b1) = (f.breaks[s], f.breaks[(s + 1) % f.breaks.len()]);
            let bez = CubicBez::new(ring[b0], c1, c2, ring[b1]);
            let len = (b1 + ring.len() - b0) % ring.len();
            for k in 0..=len {
                let p = ring[(b0 + k) % ring.len()];
                let off = bez.nearest(p, 1e-9).distance_sq.sqrt();
                assert!(off <= tol, "span {s}, vertex {k}: {off}");
            }
        }
    }

    #[test]
    fn a_square_keeps_its_corners_as_lines() {
        let mut ring = Vec::new();
        for (a, b) in [
            ((0.0, 0.0), (4.0, 0.0)),
            ((4.0, 0.0), (4.0, 4.0)),
            ((4.0, 4.0), (0.0, 4.0)),
            ((0.0, 4.0), (0.0, 0.0)),
        ] {
            for k in 0..10 {
                let s = k as f64 / 10.0;
                ring.push(Point::new(a.0 + (b.0 - a.0) * s, a.1 + (b.1 - a.1) * s));
            }
        }
        let f = fit_ring(&[&ring], 1e-3);
        assert_eq!(f.breaks, vec![0, 10, 20, 30]);
        assert!(f.spans[0].iter().all(|s| *s == Span::Line));
    }

    #[test]
    fn every_keyframe_gets_the_same_structure() {
        // A circle into a square-ish blob: one structure for both.
        let a = circle(120, 10.0);
        let b: Ring = a
            .iter()
            .map(|p| Point::new(p.x.clamp(-7.0, 7.0), p.y.clamp(-7.0, 7.0)))
            .collect();
        let f = fit_ring(&[&a, &b], 1e-3);
        assert_eq!(f.spans[0].len(), f.breaks.len());
        assert_eq!(f.spans[1].len(), f.breaks.len());
        for (x, y) in f.spans[0].iter().zip(&f.spans[1]) {
            assert_eq!(matches!(x, Span::Line), matches!(y, Span::Line));
        }
        // The clamped corners are corners: breaks there.
        assert!(f.breaks.len() >= 8);
    }
}
