//! Equidistant resampling of chains (paper step 3), keeping end points and sharp corners.

use super::point_key as bits;
use super::polygon::{chain_length, turn_angle};
use super::Point;
use rustc_hash::{FxHashMap as HashMap, FxHashSet as HashSet};

/// A turn sharper than this (radians) is a corner that resampling keeps.
pub(crate) const CORNER_ANGLE: f64 = 0.35;

#[cfg(test)]
/// Resamples an open chain so that its vertices are spaced about `spacing` apart along it.
///
/// Both end points and every corner (a turn sharper than [`CORNER_ANGLE`]) are kept exactly;
/// between two kept points the chain is cut into pieces of equal arc length, as many as
/// `round(length / spacing)` (at least one). The result starts and ends with the chain's ends.
pub(crate) fn resample_chain(chain: &[Point], spacing: f64) -> Vec<Point> {
    resample_chain_pinned(chain, spacing, &Pins::default())
}

/// Points resampling keeps exactly, as their coordinates' bits (see [`crowded_vertices`]).
pub(crate) type Pins = HashSet<(u64, u64)>;

/// Whether resampling keeps the chain's vertex `i` (not an end): a corner, or pinned.
fn kept(chain: &[Point], i: usize, pins: &Pins) -> bool {
    turn_angle(chain[i - 1], chain[i], chain[i + 1]) > CORNER_ANGLE
        || (!pins.is_empty() && pins.contains(&bits(chain[i])))
}

/// [`resample_chain`] that also keeps every vertex in `pins` exactly.
pub(crate) fn resample_chain_pinned(chain: &[Point], spacing: f64, pins: &Pins) -> Vec<Point> {
    if chain.len() < 2 {
        return chain.to_vec();
    }
    let mut out = vec![chain[0]];
    let mut start = 0;
    for i in 1..chain.len() {
        let last = i == chain.len() - 1;
        if last || kept(chain, i, pins) {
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
    resample_chain_to_pinned(chain, pieces, &Pins::default())
}

/// [`resample_chain_to`] that also keeps every vertex in `pins` exactly (each stretch between
/// kept points gets at least one piece, so the count can exceed `pieces`).
pub(crate) fn resample_chain_to_pinned(chain: &[Point], pieces: usize, pins: &Pins) -> Vec<Point> {
    if chain.len() < 2 {
        return chain.to_vec();
    }
    let mut cuts = vec![0];
    for i in 1..chain.len() - 1 {
        if kept(chain, i, pins) {
            cuts.push(i);
        }
    }
    cuts.push(chain.len() - 1);
    let lens: Vec<f64> = cuts
        .windows(2)
        .map(|w| chain_length(&chain[w[0]..=w[1]]))
        .collect();
    let total: f64 = lens.iter().sum::<f64>().max(1e-300);
    // Where runs shorter than a piece are over half as many as the pieces (pins closer than
    // the spacing, where a finely drawn outline runs beside another), each gets one piece on
    // top of the other runs' share: counted against `pieces`, they would leave the long runs
    // a piece or two each.
    let short: Vec<bool> = lens.iter().map(|&l| l * (pieces as f64) < total).collect();
    let n_short = short.iter().filter(|&&s| s).count();
    let on_top: Vec<bool> = short.iter().map(|&s| s && 2 * n_short > pieces).collect();
    let shared: f64 = (lens.iter().zip(&on_top))
        .filter(|(_, &top)| !top)
        .map(|(l, _)| l)
        .sum::<f64>()
        .max(1e-300);
    let pieces = if on_top.contains(&true) {
        let long_pieces = (pieces as f64 * shared / total).round() as usize;
        n_short + long_pieces.max(lens.len() - n_short)
    } else {
        pieces.max(lens.len())
    };
    let extra = pieces - lens.len();
    let share: Vec<f64> = (lens.iter().zip(&on_top))
        .map(|(&l, &top)| if top { 0.0 } else { extra as f64 * l / shared })
        .collect();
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

/// The vertices of the chains that lie within `dist` of another chain, or of a stretch of
/// their own chain more than `3 · dist` away along it: where two outlines run that close
/// (a crack narrower than the spacing, or the two sides of a cut), resampling each on its own
/// would let their chords cross, so their vertices are kept. Chains are (points, closed).
/// The vertex's own edges do not count; another chain through the same point does (the two
/// sides of a cut share their vertices). Cost: a grid of `dist`-sized
/// cells, about linear in the number of vertices.
pub(crate) fn crowded_vertices(chains: &[(&[Point], bool)], dist: f64) -> Pins {
    let mut pins = Pins::default();
    if dist.is_nan() || dist <= 0.0 {
        return pins;
    }
    let cell = |p: Point| ((p.x / dist).floor() as i64, (p.y / dist).floor() as i64);
    // Every edge in each cell its bounding box covers, as (cell by row then column, chain,
    // edge index), sorted into one run per cell (one list, not one allocation per cell).
    let mut grid: Vec<((i64, i64), u32, u32)> = Vec::new();
    let mut list = |(x, y): (i64, i64), ci: usize, e: usize| {
        grid.push(((y, x), ci as u32, e as u32));
    };
    let cums: Vec<Vec<f64>> = chains.iter().map(|(c, _)| cumulative_lengths(c)).collect();
    let edges = |c: &[Point], closed: bool| {
        if closed {
            c.len()
        } else {
            c.len().saturating_sub(1)
        }
    };
    for (ci, &(c, closed)) in chains.iter().enumerate() {
        for e in 0..edges(c, closed) {
            let (a, b) = (cell(c[e]), cell(c[(e + 1) % c.len()]));
            if (a.0 - b.0).abs() > 64 || (a.1 - b.1).abs() > 64 {
                // A long edge: listed in the cells of its ends only (long edges lie apart
                // from everything but their ends' neighbourhoods at icon densities).
                list(a, ci, e);
                list(b, ci, e);
                continue;
            }
            for x in a.0.min(b.0)..=a.0.max(b.0) {
                for y in a.1.min(b.1)..=a.1.max(b.1) {
                    list((x, y), ci, e);
                }
            }
        }
    }
    grid.sort_unstable_by_key(|g| g.0);
    // Where each cell's run of the sorted list starts and ends.
    let mut runs: HashMap<(i64, i64), (u32, u32)> = HashMap::default();
    for (k, g) in grid.iter().enumerate() {
        runs.entry(g.0).or_insert((k as u32, k as u32)).1 = k as u32 + 1;
    }
    // The edges listed in cells x0..=x1 of row y.
    let (runs, grid) = (&runs, &grid);
    let row = |y: i64, x0: i64, x1: i64| {
        (x0..=x1)
            .filter_map(move |x| runs.get(&(y, x)))
            .flat_map(|&(lo, hi)| &grid[lo as usize..hi as usize])
            .map(|&(_, c, e)| (c as usize, e as usize))
    };
    use kurbo::ParamCurveNearest;
    for (ci, &(c, closed)) in chains.iter().enumerate() {
        let total = cums[ci].last().copied().unwrap_or(0.0);
        for (i, &p) in c.iter().enumerate() {
            let (cx, cy) = cell(p);
            let near = (cy - 1..=cy + 1)
                .flat_map(|y| row(y, cx - 1, cx + 1))
                .any(|(cj, e)| {
                    let d = chains[cj].0;
                    let (a, b) = (d[e], d[(e + 1) % d.len()]);
                    if cj == ci {
                        if e == i || (e + 1) % c.len() == i {
                            return false;
                        }
                        let mut along = (cums[ci][e] - cums[ci][i]).abs();
                        along = along.min((cums[ci][(e + 1) % c.len()] - cums[ci][i]).abs());
                        if closed {
                            along = along.min(total - along);
                        }
                        if along < 3.0 * dist {
                            return false;
                        }
                    }
                    kurbo::Line::new(a, b).nearest(p, 1e-12).distance_sq < dist * dist
                });
            if near {
                pins.insert(bits(p));
            }
        }
    }
    pins
}

/// Cumulative arc length at each vertex of a chain (first entry 0).
pub(crate) fn cumulative_lengths(chain: &[Point]) -> Vec<f64> {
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
pub(crate) fn point_at(chain: &[Point], cum: &[f64], s: f64) -> Point {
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
    fn pins_crowded_at_the_ends_leave_the_middle_its_share() {
        // A chain 0..30 drawn every 0.01, its first and last 0.5 pinned (as where a finely
        // drawn outline crosses another): 100 pinned runs, asked for 30 pieces in all.
        let chain: Vec<Point> = (0..=3000)
            .map(|i| Point::new(i as f64 * 0.01, 0.0))
            .collect();
        let pins: Pins = chain
            .iter()
            .filter(|p| p.x <= 0.5 || p.x >= 29.5)
            .map(|&p| bits(p))
            .collect();
        let r = resample_chain_to_pinned(&chain, 30, &pins);
        let widest = r
            .windows(2)
            .map(|w| w[0].distance(w[1]))
            .fold(0.0, f64::max);
        assert!(
            widest < 1.1,
            "a piece {widest} long of a chain asked for pieces of 1"
        );
        assert!(pins.iter().all(|p| r.iter().any(|&q| bits(q) == *p)));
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

    fn arc(r: f64, from: f64, n: usize) -> Vec<Point> {
        (0..=n)
            .map(|i| {
                let a = from + i as f64 / n as f64;
                Point::new(r * a.cos(), r * a.sin())
            })
            .collect()
    }

    fn crossings(p: &[Point], q: &[Point]) -> usize {
        use crate::geometry::polygon::segments_cross;
        p.windows(2)
            .map(|a| {
                q.windows(2)
                    .filter(|b| segments_cross(a[0], a[1], b[0], b[1]))
                    .count()
            })
            .sum()
    }

    #[test]
    fn chains_closer_than_the_spacing_keep_their_vertices_and_do_not_cross() {
        // Two arcs 0.02 apart, flattened differently and staggered: resampled 5 apart on their
        // own, the outer one's chords (sagitta 0.06) cut through the inner one.
        let (inner, outer) = (arc(50.0, 0.05, 200), arc(50.02, 0.0, 173));
        let far = arc(80.0, 0.0, 100);
        assert!(crossings(&resample_chain(&inner, 5.0), &resample_chain(&outer, 5.0)) > 0);
        let chains = [(&inner[..], false), (&outer[..], false), (&far[..], false)];
        let pins = crowded_vertices(&chains, 2.5);
        // Where both arcs run (angles 0.05 to 1), every vertex is kept.
        let both = |p: &&Point| (0.05..=1.0).contains(&p.y.atan2(p.x));
        assert!(inner
            .iter()
            .chain(&outer)
            .filter(both)
            .all(|p| pins.contains(&bits(*p))));
        assert!(far.iter().all(|p| !pins.contains(&bits(*p))));
        let (a, b) = (
            resample_chain_pinned(&inner, 5.0, &pins),
            resample_chain_pinned(&outer, 5.0, &pins),
        );
        assert_eq!(crossings(&a, &b), 0);
        // A chain alone is not crowded by its own neighbouring edges.
        let lone = crowded_vertices(&[(&far[..], false)], 2.5);
        assert!(lone.is_empty());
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
