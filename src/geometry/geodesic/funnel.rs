//! The funnel algorithm (Lee and Preparata 1984) in its deque form, and the tangent search a
//! funnel shared by many paths needs.

use super::*;

/// The funnel vertex F[at] that point `c` beyond the funnel's portal is reached through: past
/// the left chain's edges F[j+1] → F[j] that `c` lies left of, or the right chain's edges
/// F[j] → F[j+1] that it lies right of, or else the apex. Along each chain from the apex, the
/// edges `c` lies beyond come first, so each chain is bisected.
pub(super) fn tangent(
    f: &[usize],
    lo: usize,
    apex: usize,
    hi: usize,
    c: Point,
    pos: &impl Fn(usize) -> Point,
) -> usize {
    let beyond_left = |j: usize| cross(pos(f[j + 1]), pos(f[j]), c) > 0.0;
    let beyond_right = |j: usize| cross(pos(f[j]), pos(f[j + 1]), c) < 0.0;
    if apex > lo && beyond_left(apex - 1) {
        // The first j in lo..apex from which every edge up to the apex is passed.
        let (mut a, mut b) = (lo, apex - 1);
        while a < b {
            let m = (a + b) / 2;
            if beyond_left(m) {
                b = m;
            } else {
                a = m + 1;
            }
        }
        return a;
    }
    if apex < hi && beyond_right(apex) {
        // The last j in apex..hi up to which every edge is passed; c hangs off its far end.
        let (mut a, mut b) = (apex, hi - 1);
        while a < b {
            let m = (a + b).div_ceil(2);
            if beyond_right(m) {
                a = m;
            } else {
                b = m - 1;
            }
        }
        return a + 1;
    }
    apex
}

/// The shortest path through portals given as (left, right); the first and last portals are
/// the degenerate start and end points.
pub(super) fn string_pull(portals: &[(Point, Point)]) -> Vec<Point> {
    let mut path = vec![portals[0].0];
    // The funnel: its left chain from the tip to the apex, the apex at `apex`, then its right
    // chain from the apex to the tip. A point added to one side first takes off that side's
    // tip edges it lies beyond; once that side is down to the apex, the apex moves along the
    // other side while the point lies beyond that side's first edge, each apex passed a corner
    // of the path. Every point goes in and out of the funnel once: linear in the portals.
    let mut f: VecDeque<Point> = VecDeque::from([portals[0].0]);
    let mut apex = 0usize;
    for &(pl, pr) in &portals[1..] {
        // The right side (a point already its tip, or the apex, changes nothing).
        if f.back() != Some(&pr) {
            while f.len() > apex + 1 && cross(f[f.len() - 2], f[f.len() - 1], pr) >= 0.0 {
                f.pop_back();
            }
            if f.len() == apex + 1 {
                while apex > 0 && cross(f[apex], f[apex - 1], pr) >= 0.0 {
                    path.push(f[apex - 1]);
                    f.pop_back();
                    apex -= 1;
                }
            }
            f.push_back(pr);
        }
        // The left side.
        if f.front() != Some(&pl) {
            while apex > 0 && cross(f[1], f[0], pl) <= 0.0 {
                f.pop_front();
                apex -= 1;
            }
            if apex == 0 {
                while f.len() > 1 && cross(f[0], f[1], pl) <= 0.0 {
                    path.push(f[1]);
                    f.pop_front();
                }
            }
            f.push_front(pl);
            apex += 1;
        }
    }
    let end = portals[portals.len() - 1].0;
    if path.last() != Some(&end) {
        path.push(end);
    }
    path
}
