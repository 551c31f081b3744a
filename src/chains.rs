//! Splitting boundaries into chains (paper step 4, first half).
//!
//! The core's boundary is cut into *runs*: stretches it shares with both A and B (they never
//! move), and stretches it shares with one part (that part's C_in). Each part's boundary is cut
//! at its two intersection vertices v_I0, v_I1 into C_in and C_out.

use crate::error::{Error, Result};
use crate::geometry::{Point, Ring};
use crate::overlap::Overlap;
use std::collections::HashMap;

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

/// The core boundary as a cycle of runs, with the parts its runs refer to.
#[derive(Clone, Debug)]
pub struct Layout {
    /// Runs in order around the core; each starts where the previous one ends, and the last
    /// ends where the first starts.
    pub runs: Vec<Run>,
    /// The parts, each attached to exactly one run.
    pub parts: Vec<Part>,
}

type Key = (u64, u64);

fn key(p: Point) -> Key {
    // +0.0 and -0.0 are the same point.
    ((p.x + 0.0).to_bits(), (p.y + 0.0).to_bits())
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
/// This version morphs one core component without holes, and parts that are simple rings
/// attached to it along one stretch each; anything else is reported as unsupported.
pub fn layout(ov: &Overlap) -> Result<Layout> {
    layout_with(ov, true)
}

/// [`layout`], with `nested` saying whether one shape inside the other (outlines apart) is
/// morphed through a slit (see [`nested_layout`]) or reported as an error.
pub fn layout_with(ov: &Overlap, nested: bool) -> Result<Layout> {
    if ov.core.is_empty() {
        return Err(Error::NoCrossing("the shapes do not overlap".into()));
    }
    if ov.core.len() > 1 {
        return Err(Error::Unsupported(format!(
            "the overlap has {} separate components; this version morphs a single one",
            ov.core.len()
        )));
    }
    let core = &ov.core[0][0];
    // Every edge of every part outline (holes included), by owner.
    let all: Vec<&Vec<Ring>> = ov.absorbed.iter().chain(ov.grown.iter()).collect();
    let mut owner: HashMap<(Key, Key), usize> = HashMap::new();
    for (i, shape) in all.iter().enumerate() {
        for ring in shape.iter() {
            for j in 0..ring.len() {
                owner.insert(edge_key(ring[j], ring[(j + 1) % ring.len()]), i);
            }
        }
    }
    let first = owner.get(&edge_key(core[0], core[1 % core.len()]));
    if first.is_some()
        && (0..core.len())
            .all(|i| owner.get(&edge_key(core[i], core[(i + 1) % core.len()])) == first)
    {
        let i = *first.unwrap_or(&0);
        if nested && ov.core[0].len() == 1 && all.len() == 1 && all[i].len() == 2 {
            let kind = if ov.absorbed.is_empty() {
                PartKind::Grown
            } else {
                PartKind::Absorbed
            };
            return Ok(nested_layout(core, &all[i][0], kind));
        }
        return Err(Error::NoCrossing(
            "one shape lies inside the other without their outlines crossing".into(),
        ));
    }
    if ov.core[0].len() > 1 || all.iter().any(|s| s.len() > 1) {
        return Err(Error::Unsupported(
            "shapes with holes are not supported yet".into(),
        ));
    }
    let rings: Vec<(PartKind, &Ring)> = ov
        .absorbed
        .iter()
        .map(|s| (PartKind::Absorbed, &s[0]))
        .chain(ov.grown.iter().map(|s| (PartKind::Grown, &s[0])))
        .collect();
    let n = core.len();
    let label: Vec<Option<usize>> = (0..n)
        .map(|i| owner.get(&edge_key(core[i], core[(i + 1) % n])).copied())
        .collect();
    let runs = split_runs(core, &label)?;
    let mut parts = Vec::with_capacity(rings.len());
    let mut runs_of = vec![0usize; rings.len()];
    for r in &runs {
        if let Border::Part(i) = r.border {
            runs_of[i] += 1;
        }
    }
    if let Some(i) = runs_of.iter().position(|&c| c != 1) {
        let what = if runs_of[i] == 0 {
            "a part does not touch the overlap (an island)".to_string()
        } else {
            format!(
                "a part touches the overlap along {} separate stretches",
                runs_of[i]
            )
        };
        return Err(Error::Unsupported(format!(
            "{what}; this version needs each part attached once"
        )));
    }
    // Renumber parts in the order their runs appear, so that part i is the i-th part run.
    let mut runs = runs;
    for r in runs.iter_mut() {
        if let Border::Part(i) = r.border {
            let (kind, ring) = rings[i];
            let c_out = outer_chain(ring, &r.chain, &owner_set(core))?;
            parts.push(Part {
                kind,
                c_out,
                c_in: r.chain.clone(),
            });
            r.border = Border::Part(parts.len() - 1);
        }
    }
    Ok(Layout { runs, parts })
}

/// One shape inside the other: the part is a ring around the core. It is cut open along a slit,
/// the shortest segment between a vertex of the core and a vertex of the part's outer outline,
/// and becomes a part attached along the whole core outline: C_in runs round the core from the
/// slit's foot back to it, C_out runs out along the slit, round the outer outline and back down
/// the slit. v_I0 and v_I1 are the same point, the slit's foot, at the two ends of the cut.
pub fn nested_layout(core: &Ring, outer: &Ring, kind: PartKind) -> Layout {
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
    let mut c_in: Vec<Point> = (0..=n).map(|k| core[(ia + k) % n]).collect();
    c_in.dedup();
    let m = outer.len();
    // The outer outline has the core's orientation (i_overlay gives every outer ring the same).
    let mut c_out = vec![core[ia]];
    c_out.extend((0..=m).map(|k| outer[(ib + k) % m]));
    c_out.push(core[ia]);
    let part = Part {
        kind,
        c_out,
        c_in: c_in.clone(),
    };
    Layout {
        runs: vec![Run {
            border: Border::Part(0),
            chain: c_in,
        }],
        parts: vec![part],
    }
}

fn owner_set(core: &Ring) -> std::collections::HashSet<(Key, Key)> {
    (0..core.len())
        .map(|i| edge_key(core[i], core[(i + 1) % core.len()]))
        .collect()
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
    core_edges: &std::collections::HashSet<(Key, Key)>,
) -> Result<Vec<Point>> {
    let n = ring.len();
    let (v0, v1) = (c_in[0], c_in[c_in.len() - 1]);
    let bad = || {
        Error::Unsupported("a part's outline could not be cut at its intersection vertices".into())
    };
    let i0 = ring
        .iter()
        .position(|&p| key(p) == key(v0))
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

    fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> crate::geometry::Region {
        vec![vec![vec![
            Point::new(x0, y0),
            Point::new(x1, y0),
            Point::new(x1, y1),
            Point::new(x0, y1),
        ]]]
    }

    #[test]
    fn two_rectangles_give_one_part_each_way() {
        let o = overlap(&rect(0.0, 0.0, 4.0, 4.0), &rect(2.0, 1.0, 7.0, 3.0));
        let l = layout(&o).unwrap();
        assert_eq!(l.parts.len(), 2);
        assert_eq!(l.runs.len(), 2);
        for p in &l.parts {
            assert_eq!(p.c_in[0], p.c_out[0]);
            assert_eq!(p.c_in.last(), p.c_out.last());
        }
        let grown = l.parts.iter().find(|p| p.kind == PartKind::Grown).unwrap();
        // The grown bar's C_out goes round its far end: (4,1) (7,1) (7,3) (4,3) in some direction.
        assert_eq!(grown.c_out.len(), 4);
        assert_eq!(grown.c_in.len(), 2);
    }

    #[test]
    fn disjoint_shapes_are_reported() {
        let o = overlap(&rect(0.0, 0.0, 1.0, 1.0), &rect(5.0, 5.0, 6.0, 6.0));
        assert!(matches!(layout(&o), Err(Error::NoCrossing(_))));
    }
}
