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
    let sides = one_cut(ring, &outs, core_edges);
    if sides.is_none() {
        // No single cut takes a stretch off: cut along every line midway at once.
        if let Some(pieces) = voronoi_pieces(ring, &outs, &on_core) {
            let fewer = |r: &Ring| stretches(r) < outs.len();
            if pieces.iter().all(fewer) {
                return pieces
                    .iter()
                    .flat_map(|r| cut_apart_at(r, core_edges, pinches, depth + 1))
                    .collect();
            }
        }
    }
    cut_further(ring, sides, core_edges, pinches, depth)
}

/// The two sides of one cut that leaves each attached along fewer of the outside stretches
/// `outs` than the whole: the shortest cut between two stretches next to each other, unless
/// it runs along the outline (round a core stretch that bulges into the part, or down a thin
/// band between two stretches), then the line midway between the core stretch they bound and
/// the rest. The first two stretches first; where neither cut is true, the next two, and so on.
fn one_cut(
    ring: &Ring,
    outs: &[(usize, usize)],
    core_edges: &HashSet<(Key, Key)>,
) -> Option<(Ring, Ring)> {
    let n = ring.len();
    let on_core = |i: usize| core_edges.contains(&edge_key(ring[i], ring[(i + 1) % n]));
    let stretches = |r: &Ring| outside_stretches(r, core_edges).len();
    let interior = |(s, e): (usize, usize)| {
        let len = (e + n - s) % n;
        (1..len).map(move |k| (s + k) % n)
    };
    let fewer = |(one, other): &(Ring, Ring)| {
        (1..outs.len()).contains(&stretches(one)) && (1..outs.len()).contains(&stretches(other))
    };
    let attempt = |k: usize| {
        let rotated: Vec<(usize, usize)> = (0..outs.len())
            .map(|j| outs[(k + j) % outs.len()])
            .collect();
        let (a, b) = (rotated[0], rotated[1]);
        let mut best: Option<(f64, usize, usize)> = None;
        for x in interior(a) {
            for y in interior(b) {
                let d = ring[x].distance_squared(ring[y]);
                if best.is_none_or(|(bd, _, _)| d < bd) {
                    best = Some((d, x, y));
                }
            }
        }
        best.and_then(|(_, x, y)| shortest_cut(ring, x, y, core_edges))
            .filter(fewer)
            .or_else(|| midline_split(ring, &rotated, &on_core, &fewer))
    };
    (0..outs.len()).find_map(attempt)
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
    is_partition(&[one.clone(), other.clone()], whole)
}

/// Whether `pieces` are a true partition of `whole`: simple rings, each with area of its own in
/// the same sense, whose areas add up to the whole and which cross none of the others.
fn is_partition(pieces: &[Ring], whole: &Ring) -> bool {
    use crate::geometry::polygon::crossings_up_to;
    let w = signed_area(whole);
    let total: f64 = pieces.iter().map(|r| signed_area(r) / w).sum();
    pieces
        .iter()
        .all(|r| r.len() >= 3 && signed_area(r) / w > 1e-6)
        && (total - 1.0).abs() < 1e-6
        && crossings_up_to(pieces, 1) == 0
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
    let (first, rest) = first_and_rest(ring, outs, on_core);
    zero_cut(ring, &first, &rest, outs[0].0, None, on_core, accept)
}

/// The ring's vertices on the core, split into those of its first core stretch (from the end of
/// the last outside stretch of `outs` to the start of the first) and the rest.
fn first_and_rest(
    ring: &Ring,
    outs: &[(usize, usize)],
    on_core: &dyn Fn(usize) -> bool,
) -> (Vec<usize>, Vec<usize>) {
    let n = ring.len();
    let (s0, _) = outs[0];
    let (_, el) = outs[outs.len() - 1];
    let within = |v: usize, s: usize, e: usize| (v + n - s) % n <= (e + n - s) % n;
    let touches = |v: usize| on_core(v) || on_core((v + n - 1) % n);
    (0..n)
        .filter(|&v| touches(v))
        .partition(|&v| within(v, el, s0))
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
    let edge_at = |e: (usize, usize), p: Point| ring_edge_at(ring, e, p);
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

/// The ring edge a boundary edge `(u, v)` of a triangulation of `ring` lies on where it passes
/// `p`: the edge itself, or one of the collinear ring edges it spans.
fn ring_edge_at(ring: &Ring, (u, v): (usize, usize), p: Point) -> Option<usize> {
    use kurbo::ParamCurveNearest;
    let n = ring.len();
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
}

/// The pieces of a part cut along every line where it is as far (inside it) from its first
/// stretch of core as from all the others: the piece nearer the first stretch keeps it, each
/// other piece the stretches nearest it. Where the stretches lie round holes of the part (a
/// lattice between pieces of the core), the region nearest one stretch is bounded by several
/// such lines, and no single cut ([`midline_split`]) takes it off. `None` when a line cannot
/// be traced, ends on the core, or the pieces are no true partition of the ring.
pub(super) fn voronoi_pieces(
    ring: &Ring,
    outs: &[(usize, usize)],
    on_core: &dyn Fn(usize) -> bool,
) -> Option<Vec<Ring>> {
    let (first, rest) = first_and_rest(ring, outs, on_core);
    if first.is_empty() || rest.is_empty() {
        return None;
    }
    let tri = crate::geometry::geodesic::Triangulation::new_within(ring, 1e-4)?;
    let (d1, d2) = (tri.distances_from(&first), tri.distances_from(&rest));
    let f: Vec<f64> = d1.iter().zip(&d2).map(|(a, b)| a - b).collect();
    // Every zero line, once: (ring edge, point) at each end, and the points between.
    let mut chords: Vec<Chord> = Vec::new();
    let mut seen: HashSet<(Key, Key)> = HashSet::default();
    let crossing: Vec<(usize, usize)> = tri
        .boundary_edges()
        .filter(|&(a, b)| (f[a] > 0.0) != (f[b] > 0.0))
        .collect();
    for (a, b) in crossing {
        let (line, last) = tri.zero_line(&f, a, b)?;
        let (p, q) = (line[0], line[line.len() - 1]);
        if !seen.insert(edge_key(p, q)) {
            continue;
        }
        let (i, j) = (ring_edge_at(ring, (a, b), p)?, ring_edge_at(ring, last, q)?);
        if on_core(i) || on_core(j) {
            return None;
        }
        chords.push(Chord {
            from: (i, p),
            to: (j, q),
            between: line[1..line.len() - 1].to_vec(),
        });
    }
    if chords.is_empty() {
        return None;
    }
    let faces = faces_of(ring, &chords);
    let parts: Vec<Ring> = faces.into_iter().filter(|r| r.len() >= 3).collect();
    (parts.len() == chords.len() + 1 && is_partition(&parts, ring)).then_some(parts)
}

/// A line across a ring from a point on one of its edges to a point on another: (ring edge,
/// point) at each end, and the points between.
struct Chord {
    from: (usize, Point),
    to: (usize, Point),
    between: Vec<Point>,
}

/// The faces `ring` is cut into by `chords` (no two crossing): walking the ring forward and
/// turning onto a chord wherever one starts or ends.
fn faces_of(ring: &Ring, chords: &[Chord]) -> Vec<Ring> {
    // The ring with the chords' ends inserted, and for each inserted point its chord's other end
    // and the points between, in the order walked from here.
    let mut ends: Vec<(usize, f64, usize, bool)> = Vec::new();
    for (c, chord) in chords.iter().enumerate() {
        for (start, (i, p)) in [(true, chord.from), (false, chord.to)] {
            ends.push((i, ring[i].distance_squared(p), c, start));
        }
    }
    ends.sort_by(|x, y| x.0.cmp(&y.0).then(x.1.total_cmp(&y.1)));
    let mut pts: Vec<Point> = Vec::new();
    let mut at: HashMap<(usize, bool), usize> = HashMap::default();
    let mut k = 0;
    for (v, p) in ring.iter().enumerate() {
        pts.push(*p);
        while k < ends.len() && ends[k].0 == v {
            let (_, _, c, start) = ends[k];
            let point = if start {
                chords[c].from.1
            } else {
                chords[c].to.1
            };
            at.insert((c, start), pts.len());
            pts.push(point);
            k += 1;
        }
    }
    let m = pts.len();
    let mut jump: HashMap<usize, (usize, Vec<Point>)> = HashMap::default();
    for (c, chord) in chords.iter().enumerate() {
        let (s, e) = (at[&(c, true)], at[&(c, false)]);
        jump.insert(s, (e, chord.between.clone()));
        jump.insert(e, (s, chord.between.iter().rev().copied().collect()));
    }
    let mut walked = vec![false; m];
    let mut faces = Vec::new();
    for start in 0..m {
        if walked[start] {
            continue;
        }
        let mut face = Vec::new();
        let mut u = start;
        for _ in 0..=m {
            if walked[u] {
                break;
            }
            walked[u] = true;
            face.push(pts[u]);
            let mut next = (u + 1) % m;
            if let Some((other, between)) = jump.get(&next) {
                face.push(pts[next]);
                face.extend(between);
                next = *other;
            }
            u = next;
        }
        faces.push(face);
    }
    faces
}
