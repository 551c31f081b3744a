//! Equidistant resampling of chains (paper step 3), keeping end points and sharp corners.

use super::polygon::{chain_length, turn_angle};
use super::Point;

/// A turn sharper than this (radians) is a corner that resampling keeps.
pub const CORNER_ANGLE: f64 = 0.35;

/// Resamples an open chain so that its vertices are spaced about `spacing` apart along it.
///
/// Both end points and every corner (a turn sharper than [`CORNER_ANGLE`]) are kept exactly;
/// between two kept points the chain is cut into pieces of equal arc length, as many as
/// `round(length / spacing)` (at least one). The result starts and ends with the chain's ends.
pub fn resample_chain(chain: &[Point], spacing: f64) -> Vec<Point> {
    if chain.len() < 2 {
        return chain.to_vec();
    }
    let mut out = vec![chain[0]];
    let mut start = 0;
    for i in 1..chain.len() {
        let last = i == chain.len() - 1;
        if last || turn_angle(chain[i - 1], chain[i], chain[i + 1]) > CORNER_ANGLE {
            resample_run(&chain[start..=i], spacing, &mut out);
            start = i;
        }
    }
    out
}

/// Resamples an open chain into exactly `pieces` pieces (at least one per corner-to-corner run):
/// the pieces are shared among the runs in proportion to their lengths (largest remainders), and
/// each run is cut evenly. End points and corners are kept exactly.
pub fn resample_chain_to(chain: &[Point], pieces: usize) -> Vec<Point> {
    if chain.len() < 2 {
        return chain.to_vec();
    }
    let mut cuts = vec![0];
    for i in 1..chain.len() - 1 {
        if turn_angle(chain[i - 1], chain[i], chain[i + 1]) > CORNER_ANGLE {
            cuts.push(i);
        }
    }
    cuts.push(chain.len() - 1);
    let lens: Vec<f64> = cuts
        .windows(2)
        .map(|w| chain_length(&chain[w[0]..=w[1]]))
        .collect();
    let total: f64 = lens.iter().sum::<f64>().max(1e-300);
    let pieces = pieces.max(lens.len());
    let extra = pieces - lens.len();
    let share: Vec<f64> = lens.iter().map(|l| extra as f64 * l / total).collect();
    let mut counts: Vec<usize> = share.iter().map(|s| 1 + s.floor() as usize).collect();
    let mut order: Vec<usize> = (0..lens.len()).collect();
    order.sort_by(|&a, &b| (share[b] - share[b].floor()).total_cmp(&(share[a] - share[a].floor())));
    let mut left = pieces - counts.iter().sum::<usize>();
    for &r in order.iter().cycle().take(left * 2) {
        if left == 0 {
            break;
        }
        counts[r] += 1;
        left -= 1;
    }
    let mut out = vec![chain[0]];
    for (w, &c) in cuts.windows(2).zip(&counts) {
        let run = &chain[w[0]..=w[1]];
        resample_run(run, chain_length(run) / c as f64, &mut out);
    }
    out
}

/// Appends the resampled run without its first point (already in `out`).
fn resample_run(run: &[Point], spacing: f64, out: &mut Vec<Point>) {
    let len = chain_length(run);
    let pieces = if spacing > 0.0 {
        (len / spacing).round().max(1.0) as usize
    } else {
        1
    };
    let step = len / pieces as f64;
    let mut seg = 0;
    let mut seg_start = 0.0;
    for k in 1..pieces {
        let target = step * k as f64;
        while seg + 1 < run.len() - 1 && seg_start + run[seg].distance(run[seg + 1]) < target {
            seg_start += run[seg].distance(run[seg + 1]);
            seg += 1;
        }
        let l = run[seg].distance(run[seg + 1]);
        let f = if l > 0.0 {
            ((target - seg_start) / l).clamp(0.0, 1.0)
        } else {
            0.0
        };
        out.push(run[seg].lerp(run[seg + 1], f));
    }
    out.push(run[run.len() - 1]);
}

/// Cumulative arc length at each vertex of a chain (first entry 0).
pub fn cumulative_lengths(chain: &[Point]) -> Vec<f64> {
    let mut cum = Vec::with_capacity(chain.len());
    let mut s = 0.0;
    for (i, p) in chain.iter().enumerate() {
        if i > 0 {
            s += chain[i - 1].distance(*p);
        }
        cum.push(s);
    }
    cum
}

/// The point at arc length `s` along a chain whose cumulative lengths are `cum`.
pub fn point_at(chain: &[Point], cum: &[f64], s: f64) -> Point {
    if chain.len() == 1 || s <= 0.0 {
        return chain[0];
    }
    let total = cum[cum.len() - 1];
    if s >= total {
        return chain[chain.len() - 1];
    }
    let i = cum.partition_point(|&c| c <= s).clamp(1, chain.len() - 1);
    let l = cum[i] - cum[i - 1];
    let f = if l > 0.0 { (s - cum[i - 1]) / l } else { 0.0 };
    chain[i - 1].lerp(chain[i], f)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_chain_is_spaced_evenly_and_keeps_ends() {
        let chain = [
            Point::new(0.0, 0.0),
            Point::new(3.0, 0.0),
            Point::new(10.0, 0.0),
        ];
        let r = resample_chain(&chain, 1.0);
        assert_eq!(r.len(), 11);
        assert_eq!(r[0], chain[0]);
        assert_eq!(r[10], chain[2]);
        for w in r.windows(2) {
            assert!((w[0].distance(w[1]) - 1.0).abs() < 1e-9);
        }
    }

    #[test]
    fn corners_are_kept_exactly() {
        // An L whose corner falls between two equidistant samples of the whole chain.
        let chain = [
            Point::new(0.0, 0.0),
            Point::new(2.5, 0.0),
            Point::new(2.5, 2.5),
        ];
        let r = resample_chain(&chain, 1.0);
        assert!(r.contains(&Point::new(2.5, 0.0)));
        // Each leg is cut into round(2.5) = 2 or 3 equal pieces.
        for w in r.windows(2) {
            let d = w[0].distance(w[1]);
            assert!((0.8..=1.3).contains(&d), "spacing {d}");
        }
    }

    #[test]
    fn resampling_to_a_count_gives_that_count_and_keeps_corners() {
        let chain = [
            Point::new(0.0, 0.0),
            Point::new(3.0, 0.0),
            Point::new(3.0, 1.0),
        ];
        for n in [2, 5, 9] {
            let r = resample_chain_to(&chain, n);
            assert_eq!(r.len(), n + 1, "{n}");
            assert!(r.contains(&Point::new(3.0, 0.0)));
            assert_eq!(r[n], chain[2]);
        }
        // Three quarters of the pieces go to the leg three times as long.
        let r = resample_chain_to(&chain, 8);
        assert_eq!(r.iter().filter(|p| p.y == 0.0).count(), 7);
    }

    #[test]
    fn point_at_walks_arc_length() {
        let chain = [
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(1.0, 1.0),
        ];
        let cum = cumulative_lengths(&chain);
        assert_eq!(point_at(&chain, &cum, 1.5), Point::new(1.0, 0.5));
        assert_eq!(point_at(&chain, &cum, 5.0), Point::new(1.0, 1.0));
    }
}
