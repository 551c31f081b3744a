//! Cutting a part attached along several stretches of the core apart, until each piece is
//! attached once: along the shortest path inside it between its stretches, or along the line
//! midway between them.

use super::*;

/// Cuts a part attached to the core along several stretches into parts attached along one
/// each. Between the first two stretches of outline the part has outside the core (C_out), it
/// is cut along the shortest path inside it from the nearest pair of their vertices: one side
/// keeps the core stretch between them, the other the rest, cut again until one stretch is left.
/// Where that path runs along the outline instead (down a thin band between two stretches, or
/// round a stretch that bulges into the part) and leaves a side attached along as many
/// stretches as before, the part is cut along the line midway between its first stretch and
/// the others ([`midline_split`]).
/// The cut belongs to the C_out of both sides: at t = 0 it is a slit of no width, and as the
/// two sides sink into their own stretches of core, the part parts along it.
pub(super) fn cut_apart(
    ring: &Ring,
    core_edges: &HashSet<(Key, Key)>,
    pinches: &HashSet<Key>,
) -> Vec<Ring> {
    cut_apart_at(ring, core_edges, pinches, 0)
}

/// A part outline's stretches outside the core, as (first vertex, last vertex) walking
/// forward: each starts where an edge leaves the core and ends where one joins it again.
pub(super) fn outside_stretches(
    ring: &Ring,
    core_edges: &HashSet<(Key, Key)>,
) -> Vec<(usize, usize)> {
    let n = ring.len();
    let on_core = |i: usize| core_edges.contains(&edge_key(ring[i], ring[(i + 1) % n]));
    let Some(start) = (0..n).find(|&i| on_core(i) && !on_core((i + 1) % n)) else {
        return Vec::new();
    };
    let mut outs = Vec::new();
    let mut i = (start + 1) % n;
    for _ in 0..n {
        if !on_core(i) {
            let s = i;
            while !on_core(i) {
                i = (i + 1) % n;
            }
            outs.push((s, i));
        } else {
            i = (i + 1) % n;
        }
        if i == (start + 1) % n {
            break;
        }
    }
    outs
}

pub(super) fn cut_apart_at(
    ring: &Ring,
    core_edges: &HashSet<(Key, Key)>,
    pinches: &HashSet<Key>,
    depth: usize,
) -> Vec<Ring> {
    let n = ring.len();
    if depth > 64 {
        return vec![ring.clone()];
    }
    let on_core = |i: usize| core_edges.contains(&edge_key(ring[i], ring[(i + 1) % n]));
    let outs = outside_stretches(ring, core_edges);
    let stretches = |r: &Ring| outside_stretches(r, core_edges).len();
    if outs.len() == 1 {
        // One outside stretch, but the core stretch passes a point where the core touches
        // itself: two stretches of the core that meet there. Cut from that point.
        let (s0, e0) = outs[0];
        let inside = |i: usize| on_core((i + n - 1) % n) && on_core(i);
        let Some(q) = (0..n).find(|&i| inside(i) && pinches.contains(&key(ring[i]))) else {
            return vec![ring.clone()];
        };
        let len = (e0 + n - s0) % n;
        if len < 2 {
            let mut r = ring.clone();
            r.insert(s0 + 1, ring[s0].midpoint(ring[(s0 + 1) % n]));
            return cut_apart_at(&r, core_edges, pinches, depth + 1);
        }
        let o = (1..len)
            .map(|k| (s0 + k) % n)
            .min_by(|&a, &b| {
                ring[a]
                    .distance_squared(ring[q])
                    .total_cmp(&ring[b].distance_squared(ring[q]))
            })
            .unwrap_or(s0);
        // Each side must be attached along one stretch.
        let single = |(one, other): &(Ring, Ring)| stretches(one) == 1 && stretches(other) == 1;
        let sides = shortest_cut(ring, o, q, core_edges)
            .filter(single)
            .or_else(|| pinch_midline(ring, q, (s0, e0), &on_core, &single));
        return cut_further(ring, sides, core_edges, pinches, depth);
    }
    if outs.len() < 2 {
        return vec![ring.clone()];
    }
    // A single-edge stretch gets its midpoint as a vertex to cut from.
    for &(s, e) in &outs[..2] {
        if (e + n - s) % n < 2 {
            let mut r = ring.clone();
            r.insert(s + 1, ring[s].midpoint(ring[(s + 1) % n]));
            return cut_apart_at(&r, core_edges, pinches, depth + 1);
        }
    }
    let interior = |(s, e): (usize, usize)| {
        let len = (e + n - s) % n;
        (1..len).map(move |k| (s + k) % n)
    };
    let (a, b) = (outs[0], outs[1]);
    let mut best: Option<(f64, usize, usize)> = None;
    for x in interior(a) {
        for y in interior(b) {
            let d = ring[x].distance_squared(ring[y]);
            if best.is_none_or(|(bd, _, _)| d < bd) {
                best = Some((d, x, y));
            }
        }
    }
    // The shortest cut between the first two outside stretches, unless it runs along the
    // outline (round a core stretch that bulges into the part, or down a thin band between
    // two stretches): then the line midway between the stretches.
    // A cut must leave each side attached along fewer stretches than the whole.
    let fewer = |(one, other): &(Ring, Ring)| {
        (1..outs.len()).contains(&stretches(one)) && (1..outs.len()).contains(&stretches(other))
    };
    let sides = best
        .and_then(|(_, x, y)| shortest_cut(ring, x, y, core_edges))
        .filter(fewer)
        .or_else(|| midline_split(ring, &outs, &on_core, &fewer));
    cut_further(ring, sides, core_edges, pinches, depth)
}

/// The pieces of both sides of a cut, each cut further; the ring itself if it had no cut.
pub(super) fn cut_further(
    ring: &Ring,
    sides: Option<(Ring, Ring)>,
    core_edges: &HashSet<(Key, Key)>,
    pinches: &HashSet<Key>,
    depth: usize,
) -> Vec<Ring> {
    let Some((one, other)) = sides else {
        return vec![ring.clone()];
    };
    let mut out = cut_apart_at(&one, core_edges, pinches, depth + 1);
    out.extend(cut_apart_at(&other, core_edges, pinches, depth + 1));
    out
}

/// Whether `one` and `other` are a true cut of `whole`: two simple rings, each with area of
/// its own in the same sense, whose areas add up to the whole.
pub(super) fn is_cut(one: &Ring, other: &Ring, whole: &Ring) -> bool {
    use crate::geometry::polygon::crossings_up_to;
    let w = signed_area(whole);
    let (a, b) = (signed_area(one) / w, signed_area(other) / w);
    one.len() >= 3
        && other.len() >= 3
        && a > 1e-6
        && b > 1e-6
        && (a + b - 1.0).abs() < 1e-6
        && crossings_up_to(&[one.clone(), other.clone()], 1) == 0
}

/// The two sides of a ring cut along the shortest path inside it between its vertices `x`
/// and `y`; `None` when they are no true cut ([`is_cut`]), or the path runs along an edge of
/// the outline or through a vertex on the core.
pub(super) fn shortest_cut(
    ring: &Ring,
    x: usize,
    y: usize,
    core_edges: &HashSet<(Key, Key)>,
) -> Option<(Ring, Ring)> {
    let n = ring.len();
    let cut = crate::geometry::geodesic::Triangulation::new(ring)
        .and_then(|t| t.shortest_path(x, y))
        .unwrap_or_else(|| vec![ring[x], ring[y]]);
    // A path round a corner of the core (through a vertex on it) leaves a side pinched there,
    // attached at that point as well as along its stretch.
    let on_core: HashSet<Key> = (0..n)
        .filter(|&i| {
            core_edges.contains(&edge_key(ring[i], ring[(i + 1) % n]))
                || core_edges.contains(&edge_key(ring[(i + n - 1) % n], ring[i]))
        })
        .map(|i| key(ring[i]))
        .collect();
    if cut.len() > 2
        && cut[1..cut.len() - 1]
            .iter()
            .any(|p| on_core.contains(&key(*p)))
    {
        return None;
    }
    // A path that runs along an edge of the outline cuts nothing there.
    let edges: HashSet<(Key, Key)> = edge_keys(ring).collect();
    if cut
        .windows(2)
        .any(|w| edges.contains(&edge_key(w[0], w[1])))
    {
        return None;
    }
    let inner: Vec<Point> = cut[1..cut.len() - 1].to_vec();
    // One side: x forward to y, back along the cut; the other: y forward to x, along the cut.
    let mut one: Ring = (0..=(y + n - x) % n).map(|k| ring[(x + k) % n]).collect();
    one.extend(inner.iter().rev());
    let mut other: Ring = (0..=(x + n - y) % n).map(|k| ring[(y + k) % n]).collect();
    other.extend(inner.iter());
    is_cut(&one, &other, ring).then_some((one, other))
}

/// Splits a part attached along several stretches of core in two along the line where it is
/// as far (inside it) from its first stretch as from all the others: the first stretch's side
/// keeps that stretch, the other side the rest. `outs` are the outside stretches as (first,
/// last vertex) in ring order; the first core stretch runs from the last one's end to the
/// first one's start. The two sides are the first that `accept` takes (see [`zero_cut`]);
/// `None` when there are none.
pub(super) fn midline_split(
    ring: &Ring,
    outs: &[(usize, usize)],
    on_core: &dyn Fn(usize) -> bool,
    accept: &dyn Fn(&(Ring, Ring)) -> bool,
) -> Option<(Ring, Ring)> {
    let n = ring.len();
    let (s0, _) = outs[0];
    let (_, el) = outs[outs.len() - 1];
    let within = |v: usize, s: usize, e: usize| (v + n - s) % n <= (e + n - s) % n;
    let touches = |v: usize| on_core(v) || on_core((v + n - 1) % n);
    let (first, rest): (Vec<usize>, Vec<usize>) = (0..n)
        .filter(|&v| touches(v))
        .partition(|&v| within(v, el, s0));
    zero_cut(ring, &first, &rest, s0, None, on_core, accept)
}

/// Cuts a part whose one stretch of core passes `q`, a point where the core touches itself,
/// along the line midway between the stretch's two halves, from the outside stretch `(s0,
/// e0)` to `q`.
pub(super) fn pinch_midline(
    ring: &Ring,
    q: usize,
    (s0, e0): (usize, usize),
    on_core: &dyn Fn(usize) -> bool,
    accept: &dyn Fn(&(Ring, Ring)) -> bool,
) -> Option<(Ring, Ring)> {
    let n = ring.len();
    let within = |v: usize, s: usize, e: usize| (v + n - s) % n <= (e + n - s) % n;
    let first: Vec<usize> = (0..n).filter(|&v| v != q && within(v, e0, q)).collect();
    let rest: Vec<usize> = (0..n).filter(|&v| v != q && within(v, q, s0)).collect();
    zero_cut(ring, &first, &rest, s0, Some(q), on_core, accept)
}

/// The two sides of a ring cut along the zero line of the difference of the distances inside
/// it from the vertices `first` and from `rest`: from where the outline outside the core
/// passes from one side to the other (nearest the vertex `s0` first) to where the line leaves
/// the ring, or to the vertex `end` when given (the line must end on one of its edges). The
/// first sides `accept` takes, of the eight nearest starts.
pub(super) fn zero_cut(
    ring: &Ring,
    first: &[usize],
    rest: &[usize],
    s0: usize,
    end: Option<usize>,
    on_core: &dyn Fn(usize) -> bool,
    accept: &dyn Fn(&(Ring, Ring)) -> bool,
) -> Option<(Ring, Ring)> {
    let n = ring.len();
    if first.is_empty() || rest.is_empty() {
        return None;
    }
    let tri = crate::geometry::geodesic::Triangulation::new(ring)?;
    let (d1, d2) = (tri.distances_from(first), tri.distances_from(rest));
    let f: Vec<f64> = d1.iter().zip(&d2).map(|(a, b)| a - b).collect();
    // The ring edge a boundary edge of the triangulation lies on where it passes `p`: the edge
    // itself, or one of the collinear ring edges it spans.
    use kurbo::ParamCurveNearest;
    let edge_at = |(u, v): (usize, usize), p: Point| {
        let (s, len) = if (v + n - u) % n <= (u + n - v) % n {
            (u, (v + n - u) % n)
        } else {
            (v, (u + n - v) % n)
        };
        (0..len.max(1)).map(|k| (s + k) % n).min_by(|&x, &y| {
            let d = |i: usize| {
                kurbo::Line::new(ring[i], ring[(i + 1) % n])
                    .nearest(p, 1e-9)
                    .distance_sq
            };
            d(x).total_cmp(&d(y))
        })
    };
    let mut starts: Vec<(usize, usize)> = tri
        .boundary_edges()
        .filter(|&(a, b)| (f[a] > 0.0) != (f[b] > 0.0))
        .filter(|&(a, b)| edge_at((a, b), ring[a].midpoint(ring[b])).is_some_and(|e| !on_core(e)))
        .collect();
    starts.sort_by_key(|&(a, b)| ((a + n - s0) % n).min((b + n - s0) % n));
    for &(a, b) in starts.iter().take(8) {
        let Some((mut line, last)) = tri.zero_line(&f, a, b) else {
            continue;
        };
        let Some(i) = edge_at((a, b), line[0]) else {
            continue;
        };
        // The line from edge i to edge j; with an end vertex q, from edge i to q.
        let (from, to) = match end {
            Some(q) => {
                // The line ends next to q, or next to another pass of the outline through it.
                let at_q = |v: usize| key(ring[v]) == key(ring[q]);
                let Some(v) = [last.0, last.1].into_iter().find(|&v| at_q(v)) else {
                    continue;
                };
                line.pop();
                (v, v)
            }
            None => match edge_at(last, line[line.len() - 1]) {
                Some(j) if j != i => ((j + 1) % n, j),
                _ => continue,
            },
        };
        let mut one: Ring = (0..=(i + n - from) % n)
            .map(|k| ring[(from + k) % n])
            .collect();
        one.extend(&line);
        let mut other: Ring = (0..=(to + n - (i + 1) % n) % n)
            .map(|k| ring[(i + 1 + k) % n])
            .collect();
        other.extend(line.iter().rev());
        let sides = (one, other);
        if is_cut(&sides.0, &sides.1, ring) && accept(&sides) {
            return Some(sides);
        }
    }
    None
}
