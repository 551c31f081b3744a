//! Slits: a part round the inner shape, or one with holes, opened along the shortest clear
//! slit to its outline.

use super::*;

/// A part around a whole core ring (the ring is one of its holes), cut open along the shortest
/// slit from the core ring to the part's outer outline; its other holes are joined to C_out,
/// each walked against the sense `holes_against` (see [`splice_holes`]).
pub(super) fn slit_part(
    core: &Ring,
    outer: &Ring,
    other_holes: &[Ring],
    holes_against: f64,
    kind: PartKind,
) -> (Part, Run) {
    let (mut best, mut ia, mut ib) = (f64::INFINITY, 0, 0);
    for (i, p) in core.iter().enumerate() {
        for (j, q) in outer.iter().enumerate() {
            let d = p.distance_squared(*q);
            if d < best {
                (best, ia, ib) = (d, i, j);
            }
        }
    }
    let n = core.len();
    let c_in: Vec<Point> = (0..=n).map(|k| core[(ia + k) % n]).collect();
    let m = outer.len();
    // The outer outline has the core ring's orientation (i_overlay gives outer rings one sense).
    let mut c_out = vec![core[ia]];
    c_out.extend((0..=m).map(|k| outer[(ib + k) % m]));
    c_out.push(core[ia]);
    if !other_holes.is_empty() {
        c_out = splice_holes(c_out, other_holes, holes_against, &c_in);
    }
    let run = Run {
        border: Border::Part(0),
        chain: c_in.clone(),
    };
    (Part { kind, c_out, c_in }, run)
}

/// How many more candidate slits [`slit_open`] tries, shortest first, when the eight shortest
/// are all blocked.
pub(super) const SLIT_TRIES: usize = 512;

/// Joins each hole to a closed outline by a slit: the shortest segment between a vertex of
/// the hole and a vertex of the outline that crosses no edge of either, or of the other holes
/// (of the eight shortest candidates), between vertices off the core where there are some. The
/// outline runs out along the slit, round the hole against the outline's sense, and back.
/// `None` when a hole has no such slit.
pub(super) fn slit_open(
    outline: &Ring,
    holes: &[Ring],
    core_edges: &HashSet<(Key, Key)>,
) -> Option<Ring> {
    let mut ring = outline.clone();
    // The core's edges along the outline and the holes, for the way away from it.
    let core_segments: Vec<(Point, Point)> = std::iter::once(outline)
        .chain(holes)
        .flat_map(|r| (0..r.len()).map(move |i| (r[i], r[(i + 1) % r.len()])))
        .filter(|&(a, b)| core_edges.contains(&edge_key(a, b)))
        .collect();
    for (k, hole) in holes.iter().enumerate() {
        let mut h = hole.clone();
        if signed_area(&h) * signed_area(outline) > 0.0 {
            h.reverse();
        }
        // A hole that touches the ring so far (another hole of the part, where two pieces of
        // the core touch) is joined there, by a slit of no length: the point is a pinch of
        // the core, where cutting apart can start.
        // Where the ring or the hole passes the point more than once (holes that touch each
        // other at corners), the passes whose corners nest: the hole's edges there inside the
        // ring's corner, the ring's outside the hole's. Joined at another, the ring would
        // cross itself there.
        let m = h.len();
        let hr = &h;
        let meeting = |i: usize| {
            let at = key(ring[i]);
            (0..m)
                .filter(move |&j| key(hr[j]) == at)
                .map(move |j| (i, j))
        };
        let nests = |&(i, j): &(usize, usize)| {
            let r = ring.len();
            let (before, after) = (ring[(i + r - 1) % r], ring[(i + 1) % r]);
            in_corner(&ring, i, h[(j + 1) % m])
                && in_corner(&ring, i, h[(j + m - 1) % m])
                && !in_corner(&h, j, before)
                && !in_corner(&h, j, after)
        };
        let touching = (0..ring.len())
            .flat_map(meeting)
            .find(nests)
            .or_else(|| (0..ring.len()).find_map(|i| meeting(i).next()));
        if let Some((i, j)) = touching {
            let mut out = ring[..=i].to_vec();
            out.extend((1..=h.len()).map(|m| h[(j + m) % h.len()]));
            out.extend_from_slice(&ring[i + 1..]);
            ring = out;
            continue;
        }
        let rest = &holes[k..];
        let away: Vec<Option<Point>> = h
            .iter()
            .map(|&q| away_from_segments(core_segments.iter().copied(), q))
            .collect();
        let (mut i, mut j) = shortest_slit(&ring, &h, rest, core_edges, &away)?;
        // A slit from the foot of an earlier one (on an outline with few vertices, the same
        // nearest corner for every hole) leaves pieces of no width between them that no cut
        // can part: a slit to the nearest point of an edge off the core is taken instead.
        let at = key(ring[i]);
        if ring.iter().filter(|p| key(**p) == at).count() > 1 {
            if let Some((e, jj, f)) = slit_to_edge(&ring, &h, rest, core_edges) {
                ring.insert(e + 1, f);
                (i, j) = (e + 1, jj);
            } else if let Some(pass) =
                (0..ring.len()).find(|&v| key(ring[v]) == at && in_corner(&ring, v, h[j]))
            {
                // The slit leaves from the pass of the ring through that point whose corner
                // it runs into (from another, the ring would cross itself there).
                i = pass;
            }
        }
        let mut out = ring[..=i].to_vec();
        out.extend((0..=h.len()).map(|m| h[(j + m) % h.len()]));
        out.extend_from_slice(&ring[i..]);
        ring = out;
    }
    Some(ring)
}

/// Whether the point `u` lies, seen from vertex `i` of `ring`, inside the ring's corner there:
/// between its edges out and in, on the side the ring encloses.
fn in_corner(ring: &Ring, i: usize, u: Point) -> bool {
    use std::f64::consts::TAU;
    let n = ring.len();
    let p = ring[i];
    let sense = signed_area(ring).signum();
    // Angles turned from the outgoing edge, in the ring's sense.
    let angle = |q: Point| {
        let d = q - p;
        (sense * d.y).atan2(d.x)
    };
    let turned = |q: Point| (angle(q) - angle(ring[(i + 1) % n])).rem_euclid(TAU);
    let t = turned(u);
    t > 0.0 && t < turned(ring[(i + n - 1) % n])
}

/// For each vertex of `r`, whether it is off the core on both its edges: a slit from it leaves
/// the stretches of core whole (a slit from a whole core ring has to start on it).
fn free_vertices(r: &Ring, core_edges: &HashSet<(Key, Key)>) -> Vec<bool> {
    let n = r.len();
    (0..n)
        .map(|i| {
            !core_edges.contains(&edge_key(r[(i + n - 1) % n], r[i]))
                && !core_edges.contains(&edge_key(r[i], r[(i + 1) % n]))
        })
        .collect()
}

/// Whether the segment `a`–`b` crosses no edge of `ring` or of the holes `rest`, and passes
/// through none of their vertices (a slit along a line of vertices, as through the corner of a
/// bar it runs past, touches every edge it meets only at their ends).
fn clear(a: Point, b: Point, ring: &Ring, rest: &[Ring]) -> bool {
    std::iter::once(ring)
        .chain(rest)
        .all(|r| !crosses_ring(a, b, r) && !runs_through(a, b, r))
}

/// Whether the segment `a`–`b` crosses an edge of the closed ring `r`.
fn crosses_ring(a: Point, b: Point, r: &[Point]) -> bool {
    use crate::geometry::polygon::segments_cross;
    (0..r.len()).any(|e| segments_cross(a, b, r[e], r[(e + 1) % r.len()]))
}

/// Whether one of `points` lies inside the segment `a`–`b` (off its ends).
fn runs_through(a: Point, b: Point, points: &[Point]) -> bool {
    use crate::geometry::polygon::nearest_on_segment;
    let tol = 1e-9 * a.distance(b);
    points.iter().any(|p| {
        p.distance(a) > tol
            && p.distance(b) > tol
            && nearest_on_segment(*p, a, b).distance(*p) <= tol
    })
}

/// The cheapest clear slit from a vertex `i` of `ring` to a vertex `j` of the hole `h` (of the
/// eight cheapest, else of the next [`SLIT_TRIES`]), between vertices off the core where each
/// has some, else between any vertices: its length, times 1 + [`SLIT_TURN`] (1 − cos) of its
/// angle to `away[j]`, the way away from the core at hole vertex `j` (where it has one).
fn shortest_slit(
    ring: &Ring,
    h: &Ring,
    rest: &[Ring],
    core_edges: &HashSet<(Key, Key)>,
    away: &[Option<Point>],
) -> Option<(usize, usize)> {
    let cost = |i: usize, j: usize| slit_cost(ring[i], h[j], away[j]);
    let (ring_free, h_free) = (
        free_vertices(ring, core_edges),
        free_vertices(h, core_edges),
    );
    let any_free = |v: &[bool]| v.iter().any(|&f| f);
    let (need_i, need_j) = (any_free(&ring_free), any_free(&h_free));
    let mut pairs: Vec<(f64, usize, usize)> = Vec::with_capacity(ring.len() * h.len());
    for (i, &free_i) in ring_free.iter().enumerate() {
        if need_i && !free_i {
            continue;
        }
        for (j, &free_j) in h_free.iter().enumerate() {
            if need_j && !free_j {
                continue;
            }
            pairs.push((cost(i, j), i, j));
        }
    }
    let take = pairs.len().min(8);
    if take == 0 {
        return None;
    }
    let clear = |a: Point, b: Point| clear(a, b, ring, rest);
    pairs.select_nth_unstable_by(take - 1, |a, b| a.0.total_cmp(&b.0));
    let mut nearest = pairs[..take].to_vec();
    nearest.sort_by(|a, b| a.0.total_cmp(&b.0));
    // Where the eight shortest are all blocked (a hole deep in a bay of the outline), the
    // next shortest, up to a few hundred.
    let found = nearest
        .iter()
        .find(|&&(_, i, j)| clear(ring[i], h[j]))
        .copied()
        .or_else(|| {
            pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
            pairs
                .iter()
                .skip(take)
                .take(SLIT_TRIES)
                .find(|&&(_, i, j)| clear(ring[i], h[j]))
                .copied()
        });
    // And where every slit between vertices off the core is blocked, any vertices.
    let found = found.or_else(|| {
        if !(need_i || need_j) {
            return None;
        }
        let mut all: Vec<(f64, usize, usize)> = (0..ring.len())
            .flat_map(|i| (0..h.len()).map(move |j| (i, j)))
            .map(|(i, j)| (cost(i, j), i, j))
            .collect();
        all.sort_by(|a, b| a.0.total_cmp(&b.0));
        all.into_iter()
            .take(SLIT_TRIES)
            .find(|&(_, i, j)| clear(ring[i], h[j]))
    });
    found.map(|(_, i, j)| (i, j))
}

/// The shortest clear slit from a vertex `jj` of the hole `h` (off the core where it has
/// some) to a point `f` inside an edge `e` of `ring` that is off the core and on no earlier
/// slit (the ring runs along those both ways).
fn slit_to_edge(
    ring: &Ring,
    h: &Ring,
    rest: &[Ring],
    core_edges: &HashSet<(Key, Key)>,
) -> Option<(usize, usize, Point)> {
    let h_free = free_vertices(h, core_edges);
    let need_j = h_free.iter().any(|&f| f);
    let n = ring.len();
    let directed: HashSet<(Key, Key)> = (0..n)
        .map(|e| (key(ring[e]), key(ring[(e + 1) % n])))
        .collect();
    let mut feet: Vec<(f64, usize, usize, Point)> = Vec::new();
    for e in 0..n {
        let (a, b) = (ring[e], ring[(e + 1) % n]);
        let len2 = (b - a).hypot2();
        if len2 == 0.0
            || core_edges.contains(&edge_key(a, b))
            || directed.contains(&(key(b), key(a)))
        {
            continue;
        }
        for (jj, q) in h.iter().enumerate() {
            if need_j && !h_free[jj] {
                continue;
            }
            let u = crate::geometry::polygon::segment_share(*q, a, b);
            if u > 1e-6 && u < 1.0 - 1e-6 {
                let f = a + (b - a) * u;
                feet.push((f.distance_squared(*q), e, jj, f));
            }
        }
    }
    feet.sort_by(|x, y| x.0.total_cmp(&y.0));
    feet.iter()
        .take(SLIT_TRIES)
        .find(|&&(_, _, jj, f)| clear(f, h[jj], ring, rest))
        .map(|&(_, e, jj, f)| (e, jj, f))
}

/// A vertex of `core` that `outline` passes twice, when `outline` also runs along `core`: one
/// where the outline leaves the core ring (a pass with a core edge on one side only, the
/// foot of the slit that joins the ring), before one it merely touches again from outside.
pub(super) fn pinch(core: &Ring, outline: &Ring) -> Option<usize> {
    let edges = core_ring_edges(core);
    if !edge_keys(outline).any(|e| edges.contains(&e)) {
        return None;
    }
    let mut seen: HashMap<Key, usize> = HashMap::default();
    for p in outline {
        *seen.entry(key(*p)).or_default() += 1;
    }
    let n = outline.len();
    let on_core = |i: usize| edges.contains(&edge_key(outline[i], outline[(i + 1) % n]));
    let leaves: HashSet<Key> = (0..n)
        .filter(|&i| on_core((i + n - 1) % n) != on_core(i))
        .map(|i| key(outline[i]))
        .collect();
    let twice = |p: &Point| seen.get(&key(*p)).is_some_and(|&c| c >= 2);
    core.iter()
        .position(|p| twice(p) && leaves.contains(&key(*p)))
        .or_else(|| core.iter().position(twice))
}

pub(super) fn core_ring_edges(ring: &Ring) -> rustc_hash::FxHashSet<(Key, Key)> {
    edge_keys(ring).collect()
}

/// How much a slit that leaves its hole across the way away from the core costs, per unit of
/// (1 − cos) of the angle between the two: a slit square to it counts three times its length,
/// one towards the core five times.
const SLIT_TURN: f64 = 2.0;

/// The cost of a slit from hole vertex `q` to `p`: its length, times 1 + [`SLIT_TURN`]
/// (1 − cos) of its angle to `away`, the way away from the core at `q` (where there is one).
fn slit_cost(p: Point, q: Point, away: Option<Point>) -> f64 {
    let d = p.distance(q);
    let turn = match away {
        Some(u) if d > 0.0 => 1.0 - (p - q).dot(u.to_vec2()) / d,
        _ => 0.0,
    };
    d * (1.0 + SLIT_TURN * turn)
}

/// Slits [`splice_holes`] tries, cheapest first, for one that crosses no edge.
const SPLICE_TRIES: usize = 64;

/// Joins holes to an open chain by slits: each hole, walked against the sense `sense` of the
/// outline it lies in (the sign of that outline's area), is spliced in at an interior chain
/// vertex, out along the slit, round the hole and back. The chain's ends stay.
///
/// The slit is the cheapest clear one from a vertex of the hole to a vertex of the chain, or
/// straight away from `core` (from the nearest point of the polyline `core`, the part's C_in)
/// to the first edge of the chain it meets: its length, times 1 + [`SLIT_TURN`] (1 − cos) of
/// its angle to the way away from the core at the hole. A vertex cannot
/// cross a slit on its way to C_in, so one between the hole and the core (the shortest,
/// often) sends the part beyond it round the hole; one leaving the hole away from the core
/// lies along the way the part sinks. Without a core the shortest clear slit (to a vertex);
/// where none of the cheapest few is clear, the shortest.
pub(super) fn splice_holes(
    mut chain: Vec<Point>,
    holes: &[Ring],
    sense: f64,
    core: &[Point],
) -> Vec<Point> {
    for (k, hole) in holes.iter().enumerate() {
        if chain.len() < 2 || hole.len() < 3 {
            continue;
        }
        if chain.len() == 2 {
            // A C_out of one edge (a part bordered by the core all round but for it) has no
            // vertex a slit could leave from: it gets one, the point of the edge nearest the
            // hole (kept off the ends, which are v_I0 and v_I1).
            let (a, b) = (chain[0], chain[1]);
            let q = hole
                .iter()
                .copied()
                .min_by(|p, q| {
                    let d = |x: Point| {
                        x.distance(crate::geometry::polygon::nearest_on_segment(x, a, b))
                    };
                    d(*p).total_cmp(&d(*q))
                })
                .unwrap_or(hole[0]);
            let s = crate::geometry::polygon::segment_share(q, a, b).clamp(0.25, 0.75);
            chain.insert(1, a + (b - a) * s);
        }
        let mut h = hole.clone();
        if signed_area(&h) * sense > 0.0 {
            h.reverse();
        }
        let away: Vec<Option<Point>> = h.iter().map(|&q| away_from(core, q)).collect();
        // Slits to the chain's vertices, and from every hole vertex straight away from the
        // core to the first chain edge it meets (at a new vertex there): (cost, length,
        // chain vertex or edge, hole vertex, the point on the edge).
        let mut pairs: Vec<(f64, f64, usize, usize, Option<Point>)> = Vec::new();
        for (i, p) in chain.iter().enumerate().take(chain.len() - 1).skip(1) {
            for (j, q) in h.iter().enumerate() {
                pairs.push((slit_cost(*p, *q, away[j]), p.distance(*q), i, j, None));
            }
        }
        for (j, q) in h.iter().enumerate() {
            if let Some((e, f)) = away[j].and_then(|u| ray_hit(&chain, *q, u)) {
                let d = f.distance(*q);
                pairs.push((d, d, e, j, Some(f)));
            }
        }
        let Some(&(_, _, i0, j0, _)) = pairs
            .iter()
            .filter(|c| c.4.is_none())
            .min_by(|a, b| a.1.total_cmp(&b.1))
        else {
            continue;
        };
        let take = pairs.len().min(SPLICE_TRIES);
        pairs.select_nth_unstable_by(take - 1, |a, b| a.0.total_cmp(&b.0));
        let mut cheapest = pairs[..take].to_vec();
        cheapest.sort_by(|a, b| a.0.total_cmp(&b.0));
        let (ci, hj, f, bends) = choose_slit(&chain, &h, &holes[k..], core, &cheapest).unwrap_or((
            i0,
            j0,
            None,
            Vec::new(),
        ));
        let ci = match f {
            Some(f) => {
                chain.insert(ci + 1, f);
                ci + 1
            }
            None => ci,
        };
        let mut out = chain[..=ci].to_vec();
        out.extend_from_slice(&bends);
        out.extend((0..=h.len()).map(|k| h[(hj + k) % h.len()]));
        out.extend(bends.iter().rev());
        out.extend_from_slice(&chain[ci..]);
        chain = out;
    }
    chain
}

/// A slit candidate of [`splice_holes`]: (cost, length, chain vertex or edge, hole vertex, the
/// point on the edge).
type SlitCandidate = (f64, f64, usize, usize, Option<Point>);

/// The slit [`splice_holes`] takes from the `cheapest` candidates between `chain` and the hole
/// `h`: the first clear of the chain, the `holes` and the core; else one bent round the core
/// ([`bent_slit`]); else the first clear of the chain and the holes. (chain vertex or edge,
/// hole vertex, the point on the edge, the bends.)
///
/// A straight slit that crosses the core (a hole in a pocket of the part that opens away from
/// it) would let the part cross the core as it grows.
#[allow(clippy::type_complexity)]
fn choose_slit(
    chain: &[Point],
    h: &[Point],
    holes: &[Ring],
    core: &[Point],
    cheapest: &[SlitCandidate],
) -> Option<(usize, usize, Option<Point>, Vec<Point>)> {
    use crate::geometry::polygon::segments_cross;
    let clear = |&(_, _, i, j, f): &SlitCandidate| {
        clear_of_chain(f.unwrap_or(chain[i]), h[j], chain, holes)
    };
    let off_core = |&(_, _, i, j, f): &SlitCandidate| {
        core.windows(2)
            .all(|w| !segments_cross(f.unwrap_or(chain[i]), h[j], w[0], w[1]))
    };
    if let Some(&(_, _, i, j, f)) = cheapest.iter().find(|c| clear(c) && off_core(c)) {
        return Some((i, j, f, Vec::new()));
    }
    if let Some((i, j, bends)) = bent_slit(chain, core, h, holes) {
        return Some((i, j, None, bends));
    }
    let &(_, _, i, j, f) = cheapest.iter().find(|c| clear(c))?;
    Some((i, j, f, Vec::new()))
}

/// How many vertices of the chain, and of the hole, [`bent_slit`] tries slits between (spread
/// evenly along each).
const BENT_TRIES: (usize, usize) = (64, 16);

/// The shortest slit from an interior vertex `i` of the open `chain` (C_out) to a vertex `j`
/// of the hole `h` that keeps inside the part the chain and `core` (its C_in, from the same
/// v_I0 to the same v_I1) bound, clear of the chain, the core and the `holes`: a shortest
/// path inside the part, bent round the corners it passes, each bend moved off its corner by a
/// ten-thousandth of the chain's size. `(i, j, bends)`; `None` where no such path is clear.
fn bent_slit(
    chain: &[Point],
    core: &[Point],
    h: &[Point],
    holes: &[Ring],
) -> Option<(usize, usize, Vec<Point>)> {
    use crate::geometry::geodesic::Triangulation;
    use crate::geometry::polygon::{bbox, chain_length, segments_cross};
    let (first, last) = (chain.first()?, chain.last()?);
    let (c0, c1) = (core.first()?, core.last()?);
    let size = bbox(chain.iter())?;
    let (eps, near) = (1e-4 * size.width().hypot(size.height()), 1e-9);
    let back: Vec<Point> = if first.distance(*c0) <= near && last.distance(*c1) <= near {
        core.iter().rev().copied().collect()
    } else if first.distance(*c1) <= near && last.distance(*c0) <= near {
        core.to_vec()
    } else {
        return None;
    };
    let mut ring = chain.to_vec();
    ring.extend_from_slice(&back[1..back.len().saturating_sub(1)]);
    let tri = Triangulation::new(&ring)?;
    let spread = |n: usize, most: usize| (0..most.min(n)).map(move |k| k * n / most.min(n));
    let mut best: Option<(f64, usize, usize, Vec<Point>)> = None;
    for i in spread(chain.len() - 2, BENT_TRIES.0).map(|k| k + 1) {
        for j in spread(h.len(), BENT_TRIES.1) {
            let Some(mut path) = tri.shortest_path_from_vertex(i, h[j]) else {
                continue;
            };
            for k in 1..path.len().saturating_sub(1) {
                let out = path[k] - path[k - 1].midpoint(path[k + 1]);
                if out.hypot() > 0.0 {
                    path[k] += out / out.hypot() * eps;
                }
            }
            let len = chain_length(&path);
            if best.as_ref().is_some_and(|b| b.0 <= len) {
                continue;
            }
            let clear = path.windows(2).all(|w| {
                clear_of_chain(w[0], w[1], chain, holes)
                    && core
                        .windows(2)
                        .all(|c| !segments_cross(w[0], w[1], c[0], c[1]))
            });
            if clear {
                let bends = path[1..path.len() - 1].to_vec();
                best = Some((len, i, j, bends));
            }
        }
    }
    best.map(|(_, i, j, bends)| (i, j, bends))
}

/// The unit vector from the point of the polyline `core` nearest to `q` towards `q` (`None`
/// without a core, or on it).
fn away_from(core: &[Point], q: Point) -> Option<Point> {
    away_from_segments(core.windows(2).map(|w| (w[0], w[1])), q)
}

/// The unit vector from the nearest point of the `segments` to `q` towards `q` (`None`
/// without segments, or on one).
fn away_from_segments(segments: impl Iterator<Item = (Point, Point)>, q: Point) -> Option<Point> {
    use crate::geometry::polygon::nearest_on_segment;
    let foot = segments
        .map(|(a, b)| nearest_on_segment(q, a, b))
        .min_by(|a, b| a.distance_squared(q).total_cmp(&b.distance_squared(q)))?;
    let d = q - foot;
    let len = d.hypot();
    (len > 0.0).then(|| (d / len).to_point())
}

/// Where the ray from `q` along `u` first meets an edge of the open `chain` inside it: the
/// edge and the point.
fn ray_hit(chain: &[Point], q: Point, u: Point) -> Option<(usize, Point)> {
    let u = u.to_vec2();
    let mut best: Option<(f64, usize, Point)> = None;
    for (e, w) in chain.windows(2).enumerate() {
        let (a, b) = (w[0], w[1]);
        let ab = b - a;
        let den = u.cross(ab);
        if den.abs() < 1e-12 * ab.hypot() {
            continue;
        }
        // q + s u = a + r ab.
        let aq = a - q;
        let (s, r) = (aq.cross(ab) / den, aq.cross(u) / den);
        if s > 0.0 && r > 1e-6 && r < 1.0 - 1e-6 && best.is_none_or(|(bs, _, _)| s < bs) {
            best = Some((s, e, a + ab * r));
        }
    }
    best.map(|(_, e, f)| (e, f))
}

/// Whether the segment `a`–`b` crosses no edge of the open `chain` or of the `holes`, and
/// passes through none of their vertices (see [`clear`]).
fn clear_of_chain(a: Point, b: Point, chain: &[Point], holes: &[Ring]) -> bool {
    use crate::geometry::polygon::segments_cross;
    chain.windows(2).all(|w| !segments_cross(a, b, w[0], w[1]))
        && !runs_through(a, b, chain)
        && holes
            .iter()
            .all(|r| !crosses_ring(a, b, r) && !runs_through(a, b, r))
}
