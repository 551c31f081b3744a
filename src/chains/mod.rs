//! Splitting boundaries into chains (paper step 4, first half).
//!
//! The core's boundary is cut into *runs*: stretches it shares with both A and B (they never
//! move), and stretches it shares with one part (that part's C_in). Each part's boundary is cut
//! at its two intersection vertices v_I0, v_I1 into C_in and C_out.

use crate::error::{Error, NoCrossing, Result, Unsupported};
use crate::geometry::point_key as key;
use crate::geometry::polygon::signed_area;
use crate::geometry::{Point, Ring};
use crate::overlap::Overlap;
use rustc_hash::{FxHashMap as HashMap, FxHashSet as HashSet};

mod cut;
mod slit;
#[cfg(test)]
mod tests;

use cut::*;
use slit::*;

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
/// its own, is cut into parts attached along one each (see `cut_apart`); where no cut takes a
/// stretch off, the part keeps its longest and leaves the others (see `attach_once`).
pub fn layout(ov: &Overlap) -> Result<Layout> {
    layout_with(ov, true, 0.0, ChainEnd::First)
}

/// Where a part's C_out ends when its outline passes v_I1 more than once (it touches itself
/// there: a hole of the part joined to its outline at a point of the core ring, say).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) enum ChainEnd {
    /// At the first pass of v_I1, walking from v_I0.
    #[default]
    First,
    /// At the pass from which the outline goes on into C_in (its next vertex is C_in's
    /// second-to-last), where there is one; else at the first. Tried where the first rule
    /// would leave an end frame off (see `Morph::with_methods`).
    IntoCIn,
}

/// [`layout`], with `nested` saying whether one shape inside the other (outlines apart) is
/// morphed through a slit (see [`nested_layout`]) or reported as an error, and `min_width`
/// the mean width (2 · area / perimeter) under which a part is a sliver: where the outlines of
/// A and B run together but were flattened differently. Slivers are left out, their outline
/// shared with the core counting as shared outline; `end` says where a C_out ends ([`ChainEnd`]).
pub(crate) fn layout_with(
    ov: &Overlap,
    nested: bool,
    min_width: f64,
    end: ChainEnd,
) -> Result<Layout> {
    if ov.core.is_empty() {
        return apart_layout(ov);
    }
    let core_rings: Vec<&Ring> = ov.core.iter().flatten().collect();
    let core_edges: HashSet<(Key, Key)> = core_rings.iter().flat_map(|r| edge_keys(r)).collect();
    let kept = without_slivers(ov, &core_edges, min_width);
    let pieces = cut_pieces(kept, &core_edges, &pinches(&core_rings));
    let (gaps, pieces) = closed_off(pieces, &core_rings);
    let all: Vec<(PartKind, &Vec<Ring>)> = pieces.iter().map(|(k, s)| (*k, s)).collect();
    let mut labels = owners(&core_rings, &all);
    attach_once(&mut labels, &core_rings);
    let whole = |k: usize| {
        labels[k]
            .first()
            .copied()
            .flatten()
            .filter(|_| labels[k].windows(2).all(|w| w[0] == w[1]))
    };
    // One shape inside the other: the only core ring is owned whole by a ring-shaped part,
    // the core ring its hole (not a part with a hole of its own whose outline runs round the
    // core ring and touches itself: that one is attached whole below, its hole kept).
    if ov.core.len() == 1
        && ov.core[0].len() == 1
        && all.len() == 1
        && all[0].1.len() == 2
        && whole(0).is_some()
        && edge_keys(&all[0].1[1]).all(|e| core_edges.contains(&e))
    {
        if nested {
            return Ok(nested_layout(core_rings[0], &all[0].1[0], all[0].0));
        }
        return Err(nested_error());
    }
    let mut layout = Layout::empty();
    let mut used = vec![0usize; all.len()];
    for (k, ring) in core_rings.iter().enumerate() {
        if let Some(i) = whole(k) {
            used[i] += 1;
            let (kind, shape) = all[i];
            layout.attach_whole(ring, kind, shape, (&core_edges, end), nested)?;
        } else {
            layout.attach_runs(ring, &labels[k], &all, &mut used, (&core_edges, end))?;
        }
    }
    for (kind, shape) in gaps {
        let present_at_start = kind == PartKind::Absorbed;
        layout.push_island(kind, shape[0].clone(), present_at_start);
    }
    for (i, &(kind, shape)) in all.iter().enumerate() {
        // Every part owns one run of core edges at most (`attach_once`).
        debug_assert!(used[i] <= 1);
        if used[i] == 0 {
            // An island: a component of A or B that does not touch the core; its holes are
            // joined to its outline by slits.
            let ring = spliced_ring(&shape[0], &shape[1..], signed_area(&shape[0]));
            layout.push_island(kind, ring, kind == PartKind::Absorbed);
        }
    }
    Ok(layout)
}

/// The error for one shape inside the other when that is not morphed through a slit.
fn nested_error() -> Error {
    Error::NoCrossing {
        pair: None,
        reason: NoCrossing::Nested,
    }
}

/// `outer` closed, its `holes` joined to it by slits (see `splice_holes`, `sense` the
/// orientation they are joined in), and opened again: an island's ring.
fn spliced_ring(outer: &Ring, holes: &[Ring], sense: f64) -> Ring {
    let mut chain = outer.clone();
    chain.push(outer[0]);
    let mut ring = splice_holes(chain, holes, sense, &[]);
    ring.pop();
    ring
}

/// The layout of shapes with no overlap, one side empty: everything grows from, or shrinks to,
/// points (an error when both sides have shapes: they do not overlap).
fn apart_layout(ov: &Overlap) -> Result<Layout> {
    if !(ov.absorbed.is_empty() || ov.grown.is_empty()) {
        return Err(Error::NoCrossing {
            pair: None,
            reason: NoCrossing::Apart,
        });
    }
    let mut layout = Layout::empty();
    for (kind, shape) in every_part(ov) {
        let ring = spliced_ring(&shape[0], &shape[1..], signed_area(&shape[0]));
        layout.push_island(kind, ring, kind == PartKind::Absorbed);
    }
    Ok(layout)
}

/// Every component of A − C (absorbed) and of B − C (grown), in that order.
fn every_part(ov: &Overlap) -> impl Iterator<Item = (PartKind, &Vec<Ring>)> {
    ov.absorbed
        .iter()
        .map(|s| (PartKind::Absorbed, s))
        .chain(ov.grown.iter().map(|s| (PartKind::Grown, s)))
}

/// The parts of `ov` without its slivers: parts thin (mean width under `min_width`) and
/// sharing outline with the core (a thin island is real). The thinnest go first, as long as
/// all dropped stay under 0.2 % of the area of their side (what A loses to dropped absorbed
/// slivers is measured against A).
fn without_slivers<'a>(
    ov: &'a Overlap,
    core_edges: &HashSet<(Key, Key)>,
    min_width: f64,
) -> Vec<(PartKind, &'a Vec<Ring>)> {
    let area_of = |s: &Vec<Ring>| s.iter().map(|r| signed_area(r)).sum::<f64>().abs();
    let touches = |r: &Ring| edge_keys(r).any(|e| core_edges.contains(&e));
    let thin = |s: &Vec<Ring>| {
        let perimeter: f64 = s
            .iter()
            .map(|r| crate::geometry::polygon::ring_length(r))
            .sum();
        s.iter().any(touches) && 2.0 * area_of(s) < min_width * perimeter
    };
    let every: Vec<(PartKind, &Vec<Ring>)> = every_part(ov).collect();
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
    every
        .iter()
        .enumerate()
        .filter(|(i, _)| !dropped[*i])
        .map(|(_, p)| *p)
        .collect()
}

/// Points where the core touches itself (or two of its components touch).
fn pinches(core_rings: &[&Ring]) -> HashSet<Key> {
    let mut seen: HashMap<Key, usize> = HashMap::default();
    for p in core_rings.iter().flat_map(|r| r.iter()) {
        *seen.entry(key(*p)).or_default() += 1;
    }
    seen.into_iter()
        .filter(|&(_, c)| c > 1)
        .map(|(k, _)| k)
        .collect()
}

/// The parts, each attached along several stretches cut into parts attached along one each.
fn cut_pieces(
    kept: Vec<(PartKind, &Vec<Ring>)>,
    core_edges: &HashSet<(Key, Key)>,
    pinches: &HashSet<Key>,
) -> Vec<(PartKind, Vec<Ring>)> {
    let touches = |r: &Ring| edge_keys(r).any(|e| core_edges.contains(&e));
    let mut pieces: Vec<(PartKind, Vec<Ring>)> = Vec::new();
    for (kind, shape) in kept {
        let ring = if shape.len() == 1 {
            Some(shape[0].clone())
        } else if shape[1..].iter().any(touches)
            || outside_stretches(&shape[0], core_edges).len() > 1
        {
            // A part attached along a hole of its own (round a piece of the core, or beside
            // one): its holes are joined to its outline by slits, which makes each stretch of
            // core along a hole one more stretch to cut apart. A part with holes attached
            // along several stretches of its outline is opened the same way, to be cut apart.
            slit_open(&shape[0], &shape[1..], core_edges)
        } else {
            None
        };
        match ring {
            Some(r) => pieces.extend(
                cut_apart(&r, core_edges, pinches)
                    .into_iter()
                    .map(|r| (kind, vec![r])),
            ),
            None => pieces.push((kind, shape.clone())),
        }
    }
    pieces
}

/// The pieces split into those closed off and the rest. A piece bounded by the core all round
/// but not by one whole ring of it (a gap closed off between components of the core that
/// touch, or a hole pinched open onto the outline) has no stretch that moves with a core ring:
/// it grows from, or shrinks to, a point inside it, as an island.
#[allow(clippy::type_complexity)]
fn closed_off(
    pieces: Vec<(PartKind, Vec<Ring>)>,
    core_rings: &[&Ring],
) -> (Vec<(PartKind, Vec<Ring>)>, Vec<(PartKind, Vec<Ring>)>) {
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
        // the part fills, handled by `attach_whole`): on several rings, or on part of one (a
        // hole of one shape pinched open onto the core's outline where the other's outline
        // touches it).
        shape.len() == 1
            && on.len() == r.len()
            && (rings.len() > 1 || rings.iter().all(|&k| r.len() < core_rings[k].len()))
    };
    pieces.into_iter().partition(|(_, s)| closed_off(s))
}

/// Leaves every part attached along one run of core edges: where cutting left a part owning
/// several (round two pieces of the core that touch at a point, or along a stretch no cut
/// could take off), the longest stays its C_in and the others become shared outline, which
/// the part leaves (or reaches) as it sinks into (or grows from) its C_in. Their core stays
/// where it is, so the morph keeps both ends exact; a gap opens (or closes) there instead of
/// the pair being refused.
fn attach_once(labels: &mut [Vec<Option<usize>>], core_rings: &[&Ring]) {
    // Every maximal run of edges one part owns: (part, length, core ring, edges).
    let mut runs: Vec<(usize, f64, usize, Vec<usize>)> = Vec::new();
    for (k, l) in labels.iter().enumerate() {
        let n = l.len();
        let start = (0..n).find(|&e| l[e] != l[(e + n - 1) % n]).unwrap_or(0);
        let mut e = 0;
        while e < n {
            let first = (start + e) % n;
            let mut edges = vec![first];
            while e + 1 < n && l[(start + e + 1) % n] == l[first] {
                e += 1;
                edges.push((start + e) % n);
            }
            e += 1;
            if let Some(i) = l[first] {
                let r = core_rings[k];
                let len = edges
                    .iter()
                    .map(|&j| r[j].distance(r[(j + 1) % r.len()]))
                    .sum();
                runs.push((i, len, k, edges));
            }
        }
    }
    let mut longest: HashMap<usize, (f64, usize)> = HashMap::default();
    for (at, &(i, len, _, _)) in runs.iter().enumerate() {
        let best = longest.entry(i).or_insert((len, at));
        if len > best.0 {
            *best = (len, at);
        }
    }
    for (at, (i, _, k, edges)) in runs.iter().enumerate() {
        if longest[i].1 != at {
            for &e in edges {
                labels[*k][e] = None;
            }
        }
    }
}

/// For every edge of every core ring, in ring order, the part that owns it (whose outline,
/// holes included, has it), if any.
fn owners(core_rings: &[&Ring], all: &[(PartKind, &Vec<Ring>)]) -> Vec<Vec<Option<usize>>> {
    let mut owner: HashMap<(Key, Key), usize> = HashMap::default();
    for (i, (_, shape)) in all.iter().enumerate() {
        for ring in shape.iter() {
            owner.extend(edge_keys(ring).map(|e| (e, i)));
        }
    }
    core_rings
        .iter()
        .map(|r| edge_keys(r).map(|e| owner.get(&e).copied()).collect())
        .collect()
}

impl Layout {
    /// No outlines.
    fn empty() -> Layout {
        Layout {
            rings: Vec::new(),
            parts: Vec::new(),
            islands: Vec::new(),
        }
    }

    /// Adds an island and its outline.
    fn push_island(&mut self, kind: PartKind, ring: Ring, present_at_start: bool) {
        self.islands.push(Island {
            kind,
            ring,
            present_at_start,
        });
        self.rings.push(Outline::Island(self.islands.len() - 1));
    }

    /// Adds a part attached along the whole core ring `ring`, with the outline of that ring.
    fn push_whole(&mut self, part: Part, mut run: Run) {
        self.parts.push(part);
        run.border = Border::Part(self.parts.len() - 1);
        self.rings.push(Outline::Core(vec![run]));
    }

    /// Adds the core ring `ring`, owned whole by the part `shape`: a hole of the core that the
    /// part fills (an island, or a part opened along a slit when the part has a hole of its
    /// own), or a hole of the part (the part cut open along a slit; an error unless `nested`).
    fn attach_whole(
        &mut self,
        ring: &Ring,
        kind: PartKind,
        shape: &[Ring],
        (core_edges, end): (&HashSet<(Key, Key)>, ChainEnd),
        nested: bool,
    ) -> Result<()> {
        // The part's outline is this ring itself (not an outline that runs round it and
        // touches itself where it joins it).
        let edges = core_ring_edges(ring);
        let o = &shape[0];
        let outer_is_ring = o.len() == ring.len() && edge_keys(o).all(|e| edges.contains(&e));
        if outer_is_ring && shape.len() > 1 {
            // A part that fills a hole of the core round a hole of its own (a dot inside a
            // larger hole): it grows from the whole core ring in to its hole, or sinks
            // from its hole out to the ring, opened along the shortest slit between them.
            // (As an island its hole would be filled at the end where it is whole.)
            // Its other holes are holes as its first is: walked in the first's sense.
            let sense = -signed_area(&shape[1]);
            let (part, run) = slit_part(ring, &shape[1], &shape[2..], sense, kind);
            self.push_whole(part, run);
        } else if outer_is_ring {
            // A part that fills a hole of the core: its outline is this whole ring.
            let r = spliced_ring(ring, &shape[1..], signed_area(ring));
            self.push_island(kind, r, kind == PartKind::Grown);
        } else {
            // The core ring is a hole of the part: the part is cut open along a slit.
            if !nested {
                return Err(nested_error());
            }
            let others: Vec<Ring> = shape[1..]
                .iter()
                .filter(|h| !core_ring_edges(ring).contains(&edge_key(h[0], h[1])))
                .cloned()
                .collect();
            let (part, run) = match pinch(ring, &shape[0]) {
                // The part's outline runs round the core ring itself, touching itself at one
                // vertex: the core ring is attached whole, from that vertex round to it.
                Some(v) => {
                    let n = ring.len();
                    let c_in: Vec<Point> = (0..=n).map(|k| ring[(v + k) % n]).collect();
                    let mut c_out = outer_chain(&shape[0], &c_in, core_edges, end)?;
                    if !others.is_empty() {
                        c_out = splice_holes(c_out, &others, signed_area(&shape[0]), &c_in);
                    }
                    let run = Run {
                        border: Border::Part(0),
                        chain: c_in.clone(),
                    };
                    (Part { kind, c_out, c_in }, run)
                }
                None => slit_part(ring, &shape[0], &others, signed_area(&shape[0]), kind),
            };
            self.push_whole(part, run);
        }
        Ok(())
    }

    /// Adds the core ring `ring` as runs, cut where the owner of its edges (`labels`) changes:
    /// each run a part owns is that part's C_in (counted in `used`).
    fn attach_runs(
        &mut self,
        ring: &Ring,
        labels: &[Option<usize>],
        all: &[(PartKind, &Vec<Ring>)],
        used: &mut [usize],
        (core_edges, end): (&HashSet<(Key, Key)>, ChainEnd),
    ) -> Result<()> {
        let mut runs = split_runs(ring, labels)?;
        for r in runs.iter_mut() {
            if let Border::Part(i) = r.border {
                used[i] += 1;
                let (kind, shape) = all[i];
                let is_core = |h: &Ring| core_edges.contains(&edge_key(h[0], h[1 % h.len()]));
                if shape[1..].iter().any(is_core) {
                    return Err(Error::Unsupported {
                        pair: None,
                        reason: Unsupported::AroundOverlap,
                    });
                }
                let mut c_out = outer_chain(&shape[0], &r.chain, core_edges, end)?;
                if shape.len() > 1 {
                    // A hole of the part is C_out too: joined to it by a slit.
                    let sense = signed_area(&c_out)
                        + signed_area(&r.chain.iter().rev().copied().collect::<Vec<_>>());
                    c_out = splice_holes(c_out, &shape[1..], sense, &r.chain);
                }
                self.parts.push(Part {
                    kind,
                    c_out,
                    c_in: r.chain.clone(),
                });
                r.border = Border::Part(self.parts.len() - 1);
            }
        }
        self.rings.push(Outline::Core(runs));
        Ok(())
    }
}

/// One shape inside the other: the part is a ring around the core. It is cut open along a slit,
/// the shortest segment between a vertex of the core and a vertex of the part's outer outline,
/// and becomes a part attached along the whole core outline: C_in runs round the core from the
/// slit's foot back to it, C_out runs out along the slit, round the outer outline and back down
/// the slit. v_I0 and v_I1 are the same point, the slit's foot, at the two ends of the cut.
pub(crate) fn nested_layout(core: &Ring, outer: &Ring, kind: PartKind) -> Layout {
    let (part, run) = slit_part(core, outer, &[], 0.0, kind);
    Layout {
        rings: vec![Outline::Core(vec![run])],
        parts: vec![part],
        islands: Vec::new(),
    }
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
            Some(_) => Err(nested_error()),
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
    end: ChainEnd,
) -> Result<Vec<Point>> {
    let n = ring.len();
    let (v0, v1) = (c_in[0], c_in[c_in.len() - 1]);
    let bad = || Error::Unsupported {
        pair: None,
        reason: Unsupported::Uncut,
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
    // C_out leaves v_I0 the other way from C_in: away from C_in's second vertex where the
    // ring has it beside this pass, else away from the core. (A cut that runs along another
    // stretch of the core, a hole's edge, say, makes both edges at v_I0 core edges.)
    let back_is_c_in = next.is_some_and(|k| key(ring[(i0 + n - 1) % n]) == k);
    let fwd_is_c_in = next.is_some_and(|k| key(ring[(i0 + 1) % n]) == k);
    let fwd_is_core = if fwd_is_c_in != back_is_c_in {
        fwd_is_c_in
    } else {
        core_edges.contains(&edge_key(ring[i0], ring[(i0 + 1) % n]))
    };
    let step = |i: usize| {
        if fwd_is_core {
            (i + n - 1) % n
        } else {
            (i + 1) % n
        }
    };
    let into_c_in = c_in.len().checked_sub(2).map(|k| key(c_in[k]));
    let mut out = vec![ring[i0]];
    let mut first_pass = None;
    let mut i = i0;
    for _ in 0..n {
        i = step(i);
        out.push(ring[i]);
        if key(ring[i]) == key(v1) {
            if end == ChainEnd::First || into_c_in == Some(key(ring[step(i)])) {
                return Ok(out);
            }
            first_pass.get_or_insert(out.len());
        }
    }
    match first_pass {
        Some(len) => {
            out.truncate(len);
            Ok(out)
        }
        None => Err(bad()),
    }
}
