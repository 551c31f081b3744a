//! Splitting boundaries into chains (paper step 4, first half).
//!
//! The core's boundary is cut into *runs*: stretches it shares with both A and B (they never
//! move), and stretches it shares with one part (that part's C_in). Each part's boundary is cut
//! at its two intersection vertices v_I0, v_I1 into C_in and C_out.

use crate::error::{Error, Result};
use crate::geometry::point_key as key;
use crate::geometry::polygon::signed_area;
use crate::geometry::{Point, Ring};
use crate::overlap::Overlap;
use rustc_hash::{FxHashMap as HashMap, FxHashSet as HashSet};

/// Whether a part sinks into the core or grows out of it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PartKind {
    /// A component of A − C: present at t = 0, gone at t = 1.
    Absorbed,
    /// A component of B − C: absent at t = 0, present at t = 1.
    Grown,
}

/// What a stretch of the core boundary borders.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Border {
    /// Outline that A and B share: it stays put.
    Shared,
    /// The C_in of the part with this index in [`Layout::parts`].
    Part(usize),
}

/// A stretch of the core boundary, from its first to its last vertex (both included).
#[derive(Clone, Debug)]
pub struct Run {
    /// What lies on the other side.
    pub border: Border,
    /// The vertices in the core's orientation.
    pub chain: Vec<Point>,
}

/// One part cut at its intersection vertices. Both chains run from v_I0 to v_I1.
#[derive(Clone, Debug)]
pub struct Part {
    /// Absorbed or grown.
    pub kind: PartKind,
    /// The part's outline outside the core, v_I0 first, v_I1 last.
    pub c_out: Vec<Point>,
    /// The outline it shares with the core, v_I0 first, v_I1 last.
    pub c_in: Vec<Point>,
}

/// One outline of the morph.
#[derive(Clone, Debug)]
pub enum Outline {
    /// A ring of the core as a cycle of runs: each starts where the previous one ends, and the
    /// last ends where the first starts.
    Core(Vec<Run>),
    /// The island with this index in [`Layout::islands`].
    Island(usize),
}

/// A part that is not attached along a stretch: it grows from, or shrinks to, a point inside it.
#[derive(Clone, Debug)]
pub struct Island {
    /// Absorbed or grown.
    pub kind: PartKind,
    /// Its outline.
    pub ring: Ring,
    /// Whether the outline is whole at t = 0 (and a point at t = 1), or the other way round.
    /// An island of A and a hole of A that B fills start whole; an island of B and a hole of B
    /// inside A start as a point.
    pub present_at_start: bool,
}

/// The outlines of the morph, with the parts their runs refer to.
#[derive(Clone, Debug)]
pub struct Layout {
    /// The outlines, one per ring of the morph.
    pub rings: Vec<Outline>,
    /// The parts, each attached to exactly one run.
    pub parts: Vec<Part>,
    /// The islands.
    pub islands: Vec<Island>,
}

type Key = (u64, u64);

/// The keys of a ring's edges, in ring order (edge i from vertex i to vertex i + 1).
fn edge_keys(r: &Ring) -> impl Iterator<Item = (Key, Key)> + '_ {
    (0..r.len()).map(move |i| edge_key(r[i], r[(i + 1) % r.len()]))
}

fn edge_key(a: Point, b: Point) -> (Key, Key) {
    let (ka, kb) = (key(a), key(b));
    if ka <= kb {
        (ka, kb)
    } else {
        (kb, ka)
    }
}

/// Cuts the core boundary and the parts into chains.
///
/// Every ring of every core component becomes an outline of the morph. A part attached to a
/// core ring along one stretch morphs by its paths; a part that touches no core ring (an
/// island) or that fills a hole of the core entirely becomes an [`Island`] that grows from, or
/// shrinks to, a point inside it. A part attached along several stretches, or along a hole of
/// its own, is cut into parts attached along one each (see `cut_apart`); one that cannot be
/// cut is reported as unsupported.
pub fn layout(ov: &Overlap) -> Result<Layout> {
    layout_with(ov, true, 0.0)
}

/// [`layout`], with `nested` saying whether one shape inside the other (outlines apart) is
/// morphed through a slit (see [`nested_layout`]) or reported as an error, and `min_width`
/// the mean width (2 · area / perimeter) under which a part is a sliver: where the outlines of
/// A and B run together but were flattened differently. Slivers are left out, their outline
/// shared with the core counting as shared outline.
pub fn layout_with(ov: &Overlap, nested: bool, min_width: f64) -> Result<Layout> {
    if ov.core.is_empty() {
        if !(ov.absorbed.is_empty() || ov.grown.is_empty()) {
            return Err(Error::NoCrossing("the shapes do not overlap".into()));
        }
        // One side is empty: everything grows from, or shrinks to, points.
        let mut layout = Layout {
            rings: Vec::new(),
            parts: Vec::new(),
            islands: Vec::new(),
        };
        for (kind, shape) in ov
            .absorbed
            .iter()
            .map(|s| (PartKind::Absorbed, s))
            .chain(ov.grown.iter().map(|s| (PartKind::Grown, s)))
        {
            let mut chain = shape[0].clone();
            chain.push(shape[0][0]);
            let mut ring = splice_holes(chain, &shape[1..], signed_area(&shape[0]));
            ring.pop();
            layout.islands.push(Island {
                kind,
                ring,
                present_at_start: kind == PartKind::Absorbed,
            });
            layout.rings.push(Outline::Island(layout.islands.len() - 1));
        }
        return Ok(layout);
    }
    let core_rings: Vec<&Ring> = ov.core.iter().flatten().collect();
    let core_edges: rustc_hash::FxHashSet<(Key, Key)> =
        core_rings.iter().flat_map(|r| edge_keys(r)).collect();
    // A sliver runs along the core: thin, and sharing outline with it (a thin island is real).
    // The thinnest go first, as long as all dropped stay under 0.2 % of the drawing's area.
    let area_of = |s: &Vec<Ring>| s.iter().map(|r| signed_area(r)).sum::<f64>().abs();
    let touches = |r: &Ring| edge_keys(r).any(|e| core_edges.contains(&e));
    let thin = |s: &Vec<Ring>| {
        let perimeter: f64 = s
            .iter()
            .map(|r| crate::geometry::polygon::ring_length(r))
            .sum();
        s.iter().any(touches) && 2.0 * area_of(s) < min_width * perimeter
    };
    let every: Vec<(PartKind, &Vec<Ring>)> = ov
        .absorbed
        .iter()
        .map(|s| (PartKind::Absorbed, s))
        .chain(ov.grown.iter().map(|s| (PartKind::Grown, s)))
        .collect();
    // Budgets per side: what A loses to dropped absorbed slivers is measured against A.
    let core_area: f64 = ov.core.iter().map(area_of).sum();
    let side_area = |k: PartKind| {
        core_area
            + every
                .iter()
                .filter(|(kk, _)| *kk == k)
                .map(|(_, s)| area_of(s))
                .sum::<f64>()
    };
    let mut budget = [
        0.002 * side_area(PartKind::Absorbed),
        0.002 * side_area(PartKind::Grown),
    ];
    let mut thin_ones: Vec<(f64, usize)> = every
        .iter()
        .enumerate()
        .filter(|(_, (_, s))| thin(s))
        .map(|(i, (_, s))| (area_of(s), i))
        .collect();
    thin_ones.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut dropped = vec![false; every.len()];
    for (area, i) in thin_ones {
        let side = usize::from(every[i].0 == PartKind::Grown);
        if area <= budget[side] {
            budget[side] -= area;
            dropped[i] = true;
        }
    }
    let kept: Vec<(PartKind, &Vec<Ring>)> = every
        .iter()
        .enumerate()
        .filter(|(i, _)| !dropped[*i])
        .map(|(_, p)| *p)
        .collect();
    // Points where the core touches itself (or two of its components touch).
    let mut seen: HashMap<Key, usize> = HashMap::default();
    for p in core_rings.iter().flat_map(|r| r.iter()) {
        *seen.entry(key(*p)).or_default() += 1;
    }
    let pinches: rustc_hash::FxHashSet<Key> = seen
        .into_iter()
        .filter(|&(_, c)| c > 1)
        .map(|(k, _)| k)
        .collect();
    // A part attached along several stretches is cut into parts attached along one each.
    let mut pieces: Vec<(PartKind, Vec<Ring>)> = Vec::new();
    for (kind, shape) in kept {
        let ring = if shape.len() == 1 {
            Some(shape[0].clone())
        } else if shape[1..].iter().any(touches)
            || outside_stretches(&shape[0], &core_edges).len() > 1
        {
            // A part attached along a hole of its own (round a piece of the core, or beside
            // one): its holes are joined to its outline by slits, which makes each stretch of
            // core along a hole one more stretch to cut apart. A part with holes attached
            // along several stretches of its outline is opened the same way, to be cut apart.
            slit_open(&shape[0], &shape[1..], &core_edges)
        } else {
            None
        };
        match ring {
            Some(r) => pieces.extend(
                cut_apart(&r, &core_edges, &pinches)
                    .into_iter()
                    .map(|r| (kind, vec![r])),
            ),
            None => pieces.push((kind, shape.clone())),
        }
    }
    // A piece bounded by the core all round but not by one whole ring of it (a gap closed off
    // between components of the core that touch, or a hole pinched open onto the outline): no
    // stretch of it moves with a core ring. It grows from, or shrinks to, a point inside it,
    // as an island.
    let ring_of: HashMap<(Key, Key), usize> = core_rings
        .iter()
        .enumerate()
        .flat_map(|(k, r)| edge_keys(r).map(move |e| (e, k)))
        .collect();
    let closed_off = |shape: &Vec<Ring>| {
        let r = &shape[0];
        let on: Vec<usize> = edge_keys(r)
            .filter_map(|e| ring_of.get(&e).copied())
            .collect();
        let rings: HashSet<usize> = on.iter().copied().collect();
        // All round on the core, and not just one whole ring of it (a hole of the core that
        // the part fills, handled below): on several rings, or on part of one (a hole of one
        // shape pinched open onto the core's outline where the other's outline touches it).
        shape.len() == 1
            && on.len() == r.len()
            && (rings.len() > 1 || rings.iter().all(|&k| r.len() < core_rings[k].len()))
    };
    let (gaps, pieces): (Vec<_>, Vec<_>) = pieces.into_iter().partition(|(_, s)| closed_off(s));
    let all: Vec<(PartKind, &Vec<Ring>)> = pieces.iter().map(|(k, s)| (*k, s)).collect();
    // Every edge of every part outline (holes included), by owner.
    let mut owner: HashMap<(Key, Key), usize> = HashMap::default();
    for (i, (_, shape)) in all.iter().enumerate() {
        for ring in shape.iter() {
            owner.extend(edge_keys(ring).map(|e| (e, i)));
        }
    }
    let labels: Vec<Vec<Option<usize>>> = core_rings
        .iter()
        .map(|r| edge_keys(r).map(|e| owner.get(&e).copied()).collect())
        .collect();
    let whole = |k: usize| {
        labels[k]
            .first()
            .copied()
            .flatten()
            .filter(|_| labels[k].windows(2).all(|w| w[0] == w[1]))
    };
    // One shape inside the other: the only core ring is owned whole by a ring-shaped part.
    if ov.core.len() == 1
        && ov.core[0].len() == 1
        && all.len() == 1
        && all[0].1.len() == 2
        && whole(0).is_some()
    {
        if nested {
            return Ok(nested_layout(core_rings[0], &all[0].1[0], all[0].0));
        }
        return Err(Error::NoCrossing(
            "one shape lies inside the other without their outlines crossing".into(),
        ));
    }
    let mut layout = Layout {
        rings: Vec::new(),
        parts: Vec::new(),
        islands: Vec::new(),
    };
    let mut used = vec![0usize; all.len()];
    for (k, ring) in core_rings.iter().enumerate() {
        if let Some(i) = whole(k) {
            let (kind, shape) = all[i];
            // The part's outline is this ring itself (not an outline that runs round it and
            // touches itself where it joins it).
            let edges = core_ring_edges(ring);
            let o = &shape[0];
            let outer_is_ring = o.len() == ring.len() && edge_keys(o).all(|e| edges.contains(&e));
            used[i] += 1;
            if outer_is_ring {
                // A part that fills a hole of the core: its outline is this whole ring, and its
                // own holes (if any) are joined to it by slits.
                let present_at_start = kind == PartKind::Grown;
                let mut chain = (*ring).clone();
                chain.push(ring[0]);
                let mut r = splice_holes(chain, &shape[1..], signed_area(ring));
                r.pop();
                layout.islands.push(Island {
                    kind,
                    ring: r,
                    present_at_start,
                });
                layout.rings.push(Outline::Island(layout.islands.len() - 1));
            } else {
                // The core ring is a hole of the part: the part is cut open along a slit.
                if !nested {
                    return Err(Error::NoCrossing(
                        "one shape lies inside the other without their outlines crossing".into(),
                    ));
                }
                let others: Vec<Ring> = shape[1..]
                    .iter()
                    .filter(|h| !core_ring_edges(ring).contains(&edge_key(h[0], h[1])))
                    .cloned()
                    .collect();
                let (part, mut run) = match pinch(ring, &shape[0]) {
                    // The part's outline runs round the core ring itself, touching itself at one
                    // vertex: the core ring is attached whole, from that vertex round to it.
                    Some(v) => {
                        let n = ring.len();
                        let c_in: Vec<Point> = (0..=n).map(|k| ring[(v + k) % n]).collect();
                        let mut c_out = outer_chain(&shape[0], &c_in, &core_edges)?;
                        if !others.is_empty() {
                            c_out = splice_holes(c_out, &others, signed_area(&shape[0]));
                        }
                        let run = Run {
                            border: Border::Part(0),
                            chain: c_in.clone(),
                        };
                        (Part { kind, c_out, c_in }, run)
                    }
                    None => slit_part(ring, &shape[0], &others, kind),
                };
                layout.parts.push(part);
                run.border = Border::Part(layout.parts.len() - 1);
                layout.rings.push(Outline::Core(vec![run]));
            }
            continue;
        }
        let mut runs = split_runs(ring, &labels[k])?;
        for r in runs.iter_mut() {
            if let Border::Part(i) = r.border {
                used[i] += 1;
                let (kind, shape) = all[i];
                let is_core = |h: &Ring| core_edges.contains(&edge_key(h[0], h[1 % h.len()]));
                if shape[1..].iter().any(is_core) {
                    return Err(Error::Unsupported(
                        "a part around a piece of the overlap is not supported yet".into(),
                    ));
                }
                let mut c_out = outer_chain(&shape[0], &r.chain, &core_edges)?;
                if shape.len() > 1 {
                    // A hole of the part is C_out too: joined to it by a slit.
                    let sense = signed_area(&c_out)
                        + signed_area(&r.chain.iter().rev().copied().collect::<Vec<_>>());
                    c_out = splice_holes(c_out, &shape[1..], sense);
                }
                layout.parts.push(Part {
                    kind,
                    c_out,
                    c_in: r.chain.clone(),
                });
                r.border = Border::Part(layout.parts.len() - 1);
            }
        }
        layout.rings.push(Outline::Core(runs));
    }
    for (kind, shape) in gaps {
        layout.islands.push(Island {
            kind,
            ring: shape[0].clone(),
            present_at_start: kind == PartKind::Absorbed,
        });
        layout.rings.push(Outline::Island(layout.islands.len() - 1));
    }
    for (i, &(kind, shape)) in all.iter().enumerate() {
        match used[i] {
            0 => {
                // An island: a component of A or B that does not touch the core; its holes are
                // joined to its outline by slits.
                let present_at_start = kind == PartKind::Absorbed;
                let mut chain = shape[0].clone();
                chain.push(shape[0][0]);
                let mut ring = splice_holes(chain, &shape[1..], signed_area(&shape[0]));
                ring.pop();
                layout.islands.push(Island { kind, ring, present_at_start });
                layout.rings.push(Outline::Island(layout.islands.len() - 1));
            }
            1 => {}
            n => {
                return Err(Error::Unsupported(format!(
                    "a part touches the overlap along {n} separate stretches; this version needs each part attached once"
                )))
            }
        }
    }
    Ok(layout)
}

/// One shape inside the other: the part is a ring around the core. It is cut open along a slit,
/// the shortest segment between a vertex of the core and a vertex of the part's outer outline,
/// and becomes a part attached along the whole core outline: C_in runs round the core from the
/// slit's foot back to it, C_out runs out along the slit, round the outer outline and back down
/// the slit. v_I0 and v_I1 are the same point, the slit's foot, at the two ends of the cut.
pub fn nested_layout(core: &Ring, outer: &Ring, kind: PartKind) -> Layout {
    let (part, run) = slit_part(core, outer, &[], kind);
    Layout {
        rings: vec![Outline::Core(vec![run])],
        parts: vec![part],
        islands: Vec::new(),
    }
}

/// A part around a whole core ring (the ring is one of its holes), cut open along the shortest
/// slit from the core ring to the part's outer outline; its other holes are joined to C_out.
fn slit_part(core: &Ring, outer: &Ring, other_holes: &[Ring], kind: PartKind) -> (Part, Run) {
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
        c_out = splice_holes(c_out, other_holes, signed_area(outer));
    }
    let run = Run {
        border: Border::Part(0),
        chain: c_in.clone(),
    };
    (Part { kind, c_out, c_in }, run)
}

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
fn cut_apart(ring: &Ring, core_edges: &HashSet<(Key, Key)>, pinches: &HashSet<Key>) -> Vec<Ring> {
    cut_apart_at(ring, core_edges, pinches, 0)
}

/// A part outline's stretches outside the core, as (first vertex, last vertex) walking
/// forward: each starts where an edge leaves the core and ends where one joins it again.
fn outside_stretches(ring: &Ring, core_edges: &HashSet<(Key, Key)>) -> Vec<(usize, usize)> {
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

fn cut_apart_at(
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
fn cut_further(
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
fn is_cut(one: &Ring, other: &Ring, whole: &Ring) -> bool {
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
fn shortest_cut(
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
fn midline_split(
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
fn pinch_midline(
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
fn zero_cut(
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

/// How many more candidate slits [`slit_open`] tries, shortest first, when the eight shortest
/// are all blocked.
const SLIT_TRIES: usize = 512;

/// Joins each hole to a closed outline by a slit: the shortest segment between a vertex of
/// the hole and a vertex of the outline that crosses no edge of either, or of the other holes
/// (of the eight shortest candidates), between vertices off the core where there are some. The
/// outline runs out along the slit, round the hole against the outline's sense, and back.
/// `None` when a hole has no such slit.
fn slit_open(outline: &Ring, holes: &[Ring], core_edges: &HashSet<(Key, Key)>) -> Option<Ring> {
    use crate::geometry::polygon::segments_cross;
    // A vertex off the core on both its edges: a slit from it leaves the stretches of core
    // whole (a slit from a whole core ring has to start on it).
    let free = |r: &Ring, i: usize| {
        let n = r.len();
        !core_edges.contains(&edge_key(r[(i + n - 1) % n], r[i]))
            && !core_edges.contains(&edge_key(r[i], r[(i + 1) % n]))
    };
    let mut ring = outline.clone();
    for (k, hole) in holes.iter().enumerate() {
        let mut h = hole.clone();
        if signed_area(&h) * signed_area(outline) > 0.0 {
            h.reverse();
        }
        // A hole that touches the ring so far (another hole of the part, where two pieces of
        // the core touch) is joined there, by a slit of no length: the point is a pinch of
        // the core, where cutting apart can start.
        let touching = (0..ring.len()).find_map(|i| {
            let at = key(ring[i]);
            h.iter().position(|q| key(*q) == at).map(|j| (i, j))
        });
        if let Some((i, j)) = touching {
            let mut out = ring[..=i].to_vec();
            out.extend((1..=h.len()).map(|m| h[(j + m) % h.len()]));
            out.extend_from_slice(&ring[i + 1..]);
            ring = out;
            continue;
        }
        let (ring_free, h_free): (Vec<bool>, Vec<bool>) = (
            (0..ring.len()).map(|i| free(&ring, i)).collect(),
            (0..h.len()).map(|j| free(&h, j)).collect(),
        );
        let any_free = |v: &[bool]| v.iter().any(|&f| f);
        let (need_i, need_j) = (any_free(&ring_free), any_free(&h_free));
        let mut pairs: Vec<(f64, usize, usize)> = Vec::with_capacity(ring.len() * h.len());
        for (i, p) in ring.iter().enumerate() {
            if need_i && !ring_free[i] {
                continue;
            }
            for (j, q) in h.iter().enumerate() {
                if need_j && !h_free[j] {
                    continue;
                }
                pairs.push((p.distance_squared(*q), i, j));
            }
        }
        let take = pairs.len().min(8);
        if take == 0 {
            return None;
        }
        let clear = |a: Point, b: Point| {
            std::iter::once(&ring)
                .chain(holes[k..].iter())
                .all(|r| (0..r.len()).all(|e| !segments_cross(a, b, r[e], r[(e + 1) % r.len()])))
        };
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
                .map(|(i, j)| (ring[i].distance_squared(h[j]), i, j))
                .collect();
            all.sort_by(|a, b| a.0.total_cmp(&b.0));
            all.into_iter()
                .take(SLIT_TRIES)
                .find(|&(_, i, j)| clear(ring[i], h[j]))
        });
        let (_, mut i, mut j) = found?;
        // A slit from the foot of an earlier one (on an outline with few vertices, the same
        // nearest corner for every hole) leaves pieces of no width between them that no cut
        // can part: a slit to the nearest point of an edge off the core is taken instead.
        let at = key(ring[i]);
        if ring.iter().filter(|p| key(**p) == at).count() > 1 {
            let n = ring.len();
            // Not on an earlier slit either: the ring runs along it both ways.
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
            if let Some(&(_, e, jj, f)) = feet
                .iter()
                .take(SLIT_TRIES)
                .find(|&&(_, _, jj, f)| clear(f, h[jj]))
            {
                ring.insert(e + 1, f);
                (i, j) = (e + 1, jj);
            }
        }
        let mut out = ring[..=i].to_vec();
        out.extend((0..=h.len()).map(|m| h[(j + m) % h.len()]));
        out.extend_from_slice(&ring[i..]);
        ring = out;
    }
    Some(ring)
}

/// A vertex of `core` that `outline` passes twice, when `outline` also runs along `core`.
fn pinch(core: &Ring, outline: &Ring) -> Option<usize> {
    let edges = core_ring_edges(core);
    if !edge_keys(outline).any(|e| edges.contains(&e)) {
        return None;
    }
    let mut seen: HashMap<Key, usize> = HashMap::default();
    for p in outline {
        *seen.entry(key(*p)).or_default() += 1;
    }
    core.iter()
        .position(|p| seen.get(&key(*p)).is_some_and(|&c| c >= 2))
}

fn core_ring_edges(ring: &Ring) -> rustc_hash::FxHashSet<(Key, Key)> {
    edge_keys(ring).collect()
}

/// Joins holes to an open chain by slits: each hole, walked against the sense `sense` of the
/// outline it lies in (the sign of that outline's area), is spliced in at the interior chain
/// vertex nearest to it, out along the slit, round the hole and back. The chain's ends stay.
fn splice_holes(mut chain: Vec<Point>, holes: &[Ring], sense: f64) -> Vec<Point> {
    for hole in holes {
        if chain.len() < 3 || hole.len() < 3 {
            continue;
        }
        let mut h = hole.clone();
        if signed_area(&h) * sense > 0.0 {
            h.reverse();
        }
        let (mut best, mut ci, mut hj) = (f64::INFINITY, 1, 0);
        for (i, p) in chain.iter().enumerate().take(chain.len() - 1).skip(1) {
            for (j, q) in h.iter().enumerate() {
                let d = p.distance_squared(*q);
                if d < best {
                    (best, ci, hj) = (d, i, j);
                }
            }
        }
        let mut out = chain[..=ci].to_vec();
        out.extend((0..=h.len()).map(|k| h[(hj + k) % h.len()]));
        out.extend_from_slice(&chain[ci..]);
        chain = out;
    }
    chain
}

/// Cuts the core ring into maximal runs of edges with the same label.
fn split_runs(core: &Ring, label: &[Option<usize>]) -> Result<Vec<Run>> {
    let n = core.len();
    let border = |l: Option<usize>| l.map_or(Border::Shared, Border::Part);
    let Some(start) = (0..n).find(|&i| label[i] != label[(i + n - 1) % n]) else {
        return match label[0] {
            None => {
                let mut chain = core.clone();
                chain.push(core[0]);
                Ok(vec![Run {
                    border: Border::Shared,
                    chain,
                }])
            }
            Some(_) => Err(Error::NoCrossing(
                "one shape lies inside the other without their outlines crossing".into(),
            )),
        };
    };
    let mut runs = Vec::new();
    let mut chain = vec![core[start]];
    for k in 0..n {
        let i = (start + k) % n;
        chain.push(core[(i + 1) % n]);
        let next = (i + 1) % n;
        if k == n - 1 || label[next] != label[i] {
            runs.push(Run {
                border: border(label[i]),
                chain: std::mem::take(&mut chain),
            });
            chain.push(core[next]);
        }
    }
    Ok(runs)
}

/// The part's C_out: its ring walked from v_I0 to v_I1 away from the shared chain.
fn outer_chain(
    ring: &Ring,
    c_in: &[Point],
    core_edges: &rustc_hash::FxHashSet<(Key, Key)>,
) -> Result<Vec<Point>> {
    let n = ring.len();
    let (v0, v1) = (c_in[0], c_in[c_in.len() - 1]);
    let bad = || {
        Error::Unsupported("a part's outline could not be cut at its intersection vertices".into())
    };
    // Where the outline passes v_I0 twice (it runs round a core ring and touches itself
    // there), the pass next to C_in's second vertex is the one C_out leaves from; walking from
    // the other would trace C_out backwards, round the core the other way from C_in.
    let next = c_in.get(1).map(|&p| key(p));
    let passes: Vec<usize> = (0..n).filter(|&i| key(ring[i]) == key(v0)).collect();
    let i0 = passes
        .iter()
        .copied()
        .find(|&i| {
            next.is_some_and(|k| key(ring[(i + 1) % n]) == k || key(ring[(i + n - 1) % n]) == k)
        })
        .or_else(|| passes.first().copied())
        .ok_or_else(bad)?;
    let fwd_is_core = core_edges.contains(&edge_key(ring[i0], ring[(i0 + 1) % n]));
    let step = |i: usize| {
        if fwd_is_core {
            (i + n - 1) % n
        } else {
            (i + 1) % n
        }
    };
    let mut out = vec![ring[i0]];
    let mut i = i0;
    for _ in 0..n {
        i = step(i);
        out.push(ring[i]);
        if key(ring[i]) == key(v1) {
            return Ok(out);
        }
    }
    Err(bad())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::overlap::overlap;

    use crate::geometry::rectangle as rect;

    #[test]
    fn two_rectangles_give_one_part_each_way() {
        let o = overlap(&rect(0.0, 0.0, 4.0, 4.0), &rect(2.0, 1.0, 7.0, 3.0));
        let l = layout(&o).unwrap();
        assert_eq!(l.parts.len(), 2);
        assert!(matches!(&l.rings[0], Outline::Core(runs) if runs.len() == 2));
        for p in &l.parts {
            assert_eq!(p.c_in[0], p.c_out[0]);
            assert_eq!(p.c_in.last(), p.c_out.last());
        }
        let grown = l.parts.iter().find(|p| p.kind == PartKind::Grown).unwrap();
        // The grown bar's C_out goes round its far end: (4,1) (7,1) (7,3) (4,3) in some direction.
        assert_eq!(grown.c_out.len(), 4);
        assert_eq!(grown.c_in.len(), 2);
    }

    /// A half annulus between radius 10 and 12 whose two arcs are core (C1 and C2) and whose
    /// two ends are outside: a band between two stretches, as a crack between two pieces of
    /// core is.
    fn band() -> (Ring, HashSet<(Key, Key)>) {
        let k = 40;
        let arc = |r: f64, rev: bool| -> Vec<Point> {
            (0..=k)
                .map(|i| {
                    let i = if rev { k - i } else { i };
                    let a = std::f64::consts::PI * i as f64 / k as f64;
                    Point::new(r * a.cos(), r * a.sin())
                })
                .collect()
        };
        let (inner, outer) = (arc(10.0, false), arc(12.0, true));
        let mut core = HashSet::default();
        for c in [&inner, &outer] {
            for w in c.windows(2) {
                core.insert(edge_key(w[0], w[1]));
            }
        }
        let mut ring = inner;
        ring.extend(outer);
        (ring, core)
    }

    #[test]
    fn a_band_between_two_stretches_is_cut_down_its_middle() {
        let (ring, core) = band();
        assert_eq!(outside_stretches(&ring, &core).len(), 2);
        let pieces = cut_apart(&ring, &core, &HashSet::default());
        assert_eq!(pieces.len(), 2, "{pieces:?}");
        let total: f64 = pieces.iter().map(|p| signed_area(p)).sum();
        assert!((total / signed_area(&ring) - 1.0).abs() < 1e-9);
        for p in &pieces {
            assert_eq!(outside_stretches(p, &core).len(), 1);
            assert!(signed_area(p) / signed_area(&ring) > 0.3);
            // The cut runs midway between the arcs (the shortest path from end to end
            // would hug the inner arc and leave a sliver attached to both).
            for q in p
                .iter()
                .filter(|q| (q.to_vec2().hypot() - 11.0).abs() < 0.9)
            {
                assert!((q.to_vec2().hypot() - 11.0).abs() < 0.2, "cut point {q:?}");
            }
        }
    }

    #[test]
    fn disjoint_shapes_are_reported() {
        let o = overlap(&rect(0.0, 0.0, 1.0, 1.0), &rect(5.0, 5.0, 6.0, 6.0));
        assert!(matches!(layout(&o), Err(Error::NoCrossing(_))));
    }
}
