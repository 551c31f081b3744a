//! Topological distance, the split of a part into its two sides and the matching of a part into its two sides (paper step 4).
//!
//! The paper gives every vertex of a part its topological distance d(v): the number of edges
//! along the boundary to the nearer intersection vertex, positive on C_out and negative on C_in.
//! Each part then has two sides, the vertices nearer v_I0 and those nearer v_I1. Counting edges
//! splits a curled part badly (its inner wall is shorter than its outer wall, so the "top" by
//! count is not the tip), so svgmorph splits by geodesic distance inside the part instead: a
//! vertex belongs to the side of the intersection vertex it is nearer to, walking inside the
//! part. On a symmetric part both rules agree.
//!
//! The step's product is a [`Matching`] per part: the paper's pairing of every C_out vertex
//! with a C_in vertex, side by side, and the level of every vertex, its depth inside the part
//! (where the paper counts edges), which the paths of step 5 are timed by.

use crate::chains::Part;
use crate::geometry::geodesic::Triangulation;
use crate::geometry::polygon::{bbox, chain_length, crossing_pairs, crossings_up_to};
use crate::geometry::Point;
use crate::resample::{self, Sampling};
use std::sync::Arc;

/// Resamples a part (given as flattened chains) and splits it into its two sides, each side of
/// C_out and C_in resampled to the same number of vertices where that can be done
/// ([`resample::equal_sides`]). The split is found by [`split_by_geodesic`] on a provisional
/// resampling at plain spacing and moved to the nearest flattened vertex. Parts whose split
/// leaves a side empty, or whose sides cannot be equalized, keep the provisional resampling
/// and the paper's count rules.
pub(crate) fn sides(part: &mut Part, sampling: &Sampling) -> Split {
    let provisional = sampling.part(part);
    let split = split_by_geodesic(&provisional);
    let (mo, mi) = (provisional.c_out.len() - 1, provisional.c_in.len() - 1);
    if split.out == 0 || split.inner == 0 || split.out >= mo || split.inner >= mi {
        *part = provisional;
        return split;
    }
    let (at_out, at_in) = (provisional.c_out[split.out], provisional.c_in[split.inner]);
    match resample::equal_sides(part, at_out, at_in, sampling) {
        Some((resampled, out, inner)) => {
            *part = resampled;
            Split { out, inner }
        }
        None => {
            *part = provisional;
            split
        }
    }
}

/// Step 4 for one part (given as flattened chains): resampled side by side ([`sides`]) and
/// matched ([`Matching::new`]).
///
/// Where the resampled part cannot be triangulated because it crosses itself and the
/// flattened one does not (a thin fold of outline, whose arms lie closer than the spacing but
/// too near each other along it to pin each other, resampled straight across), it is
/// resampled again with the flattened vertices round each crossing kept ([`unfold`]).
pub(crate) fn matching(part: &mut Part, sampling: &Sampling) -> Matching {
    let flat = part.clone();
    let split = sides(part, sampling);
    let mm = Matching::new(part, split);
    if mm.tri.is_some() {
        return mm;
    }
    match unfold(&flat, part, sampling) {
        Some((unfolded, split)) => {
            *part = unfolded;
            Matching::new(part, split)
        }
        None => mm,
    }
}

/// How many times [`unfold`] resamples a part again.
const UNFOLDS: usize = 4;

/// `flat` resampled ([`sides`]) with its vertices round the crossings of `resampled` (its
/// resampling) kept, again until it crosses itself nowhere (at most [`UNFOLDS`] times); `None`
/// where `flat` itself crosses, `resampled` does not, or it still crosses.
fn unfold(flat: &Part, resampled: &Part, sampling: &Sampling) -> Option<(Part, Split)> {
    let mut ring = part_ring(resampled);
    let mut pairs = crossing_pairs(std::slice::from_ref(&ring));
    if pairs.is_empty() || crossings_up_to(&[part_ring(flat)], 1) > 0 {
        return None;
    }
    let mut pinned = sampling.clone();
    for _ in 0..UNFOLDS {
        for (e, f) in &pairs {
            let ends = [e.from, e.to, f.from, f.to].map(|i| ring[i]);
            let Some(around) = bbox(ends.iter()) else {
                continue;
            };
            let around = around.inflate(sampling.spacing, sampling.spacing);
            pinned.pins.extend(
                flat.c_out
                    .iter()
                    .chain(&flat.c_in)
                    .filter(|p| around.contains(**p))
                    .map(|&p| crate::geometry::point_key(p)),
            );
        }
        let mut part = flat.clone();
        let split = sides(&mut part, &pinned);
        ring = part_ring(&part);
        pairs = crossing_pairs(std::slice::from_ref(&ring));
        if pairs.is_empty() {
            return Some((part, split));
        }
    }
    None
}

/// How many interior vertices of each chain belong to the side of v_I0 (the rest belong to v_I1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Split {
    /// Interior C_out vertices on the v_I0 side: `c_out[1..=out]`.
    pub out: usize,
    /// Interior C_in vertices on the v_I0 side: `c_in[1..=inner]`.
    pub inner: usize,
}

/// The part's outline as one ring: C_out from v_I0 to v_I1, then C_in back, ends not repeated.
pub(crate) fn part_ring(part: &Part) -> Vec<Point> {
    let mut ring = part.c_out.clone();
    ring.extend(part.c_in[1..part.c_in.len() - 1].iter().rev());
    ring
}

/// Splits by the paper's topological distance: the first half of each chain by count.
pub(crate) fn split_by_count(part: &Part) -> Split {
    let m = part.c_out.len() - 2;
    let n = part.c_in.len() - 2;
    Split {
        out: m.div_ceil(2),
        inner: n.div_ceil(2),
    }
}

/// Splits each chain at its vertex deepest inside the part: C_out at the vertex farthest from
/// C_in (the tip, the paper's d_max), C_in at the vertex farthest from C_out (the paper's d_min),
/// with distances measured inside the part (geodesic, along a triangulation). The split vertex
/// belongs to the v_I0 side; a plateau of equal depth is split in its middle. Falls back to
/// the paper's count (`split_by_count`) if the part cannot be triangulated.
pub fn split_by_geodesic(part: &Part) -> Split {
    let ring = part_ring(part);
    let Some(tri) = Triangulation::new(&ring) else {
        return split_by_count(part);
    };
    let m = part.c_out.len() - 2;
    let n = part.c_in.len() - 2;
    let i1 = m + 1;
    let out_ids: Vec<usize> = (0..=i1).collect();
    let mut in_ids: Vec<usize> = (i1 + 1..ring.len()).collect();
    in_ids.extend([0, i1]);
    // C_in vertex j (1..=n) sits at ring index i1 + (n + 1 - j).
    let (d_in, d_out) = (tri.distances_from(&in_ids), tri.distances_from(&out_ids));
    let out = deepest(&(1..=m).map(|k| d_in[k]).collect::<Vec<_>>());
    let inner = deepest(&(1..=n).map(|j| d_out[i1 + n + 1 - j]).collect::<Vec<_>>());
    let deep = Split { out, inner };
    if part.c_out[0] != part.c_out[i1] || m < 2 || n < 2 || !lopsided(part, deep) {
        return deep;
    }
    // A part round a whole ring of the core, opened by a slit (v_I0 = v_I1), whose deepest
    // vertices would give one side far more of C_out than of C_in: its outer ring is about as
    // deep all round, and deepest somewhere near the slit. Each chain is split where walking
    // inside the part to v_I0 and to v_I1 is as far: across the part from the slit, on both
    // chains alike.
    let (d0, d1) = (tri.distances_from(&[0]), tri.distances_from(&[i1]));
    let out = balanced(&(1..=m).map(|k| d0[k] - d1[k]).collect::<Vec<_>>());
    let inner = balanced(
        &(1..=n)
            .map(|j| d0[i1 + n + 1 - j] - d1[i1 + n + 1 - j])
            .collect::<Vec<_>>(),
    );
    Split { out, inner }
}

/// The share of C_out's length, and of C_in's, on the v_I0 side of `split`.
fn shares(part: &Part, split: Split) -> (f64, f64) {
    let share = |c: &[Point], k: usize| chain_length(&c[..=k]) / chain_length(c).max(1e-300);
    (
        share(&part.c_out, split.out),
        share(&part.c_in, split.inner),
    )
}

/// Whether `split` gives the v_I0 side a share of one chain's length more than a quarter
/// of the whole off its share of the other's.
fn lopsided(part: &Part, split: Split) -> bool {
    let (o, i) = shares(part, split);
    (o - i).abs() > 0.25
}

/// Depths within this share of the deepest count as equally deep (distances along a
/// triangulation are a few per cent long, so a broad maximum is flat within that).
const DEPTH_TOLERANCE: f64 = 0.03;

/// 1-based position of the deepest value: the middle of the stretch from the first to the last
/// value within [`DEPTH_TOLERANCE`] of the largest; 0 if empty.
fn deepest(v: &[f64]) -> usize {
    let Some(max) = v.iter().copied().reduce(f64::max) else {
        return 0;
    };
    let floor = max - DEPTH_TOLERANCE * max.abs();
    let first = v.iter().position(|&x| x >= floor).unwrap_or(0);
    let last = v.iter().rposition(|&x| x >= floor).unwrap_or(first);
    (first + last) / 2 + 1
}

/// 1-based position of the value nearest 0 (walking to either intersection vertex as far); 0
/// if empty.
fn balanced(v: &[f64]) -> usize {
    v.iter()
        .enumerate()
        .min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
        .map_or(0, |(i, _)| i + 1)
}

/// The matched vertices of one side, counted from its intersection vertex outwards.
struct Side {
    /// Start positions (C_out vertices, extras first).
    starts: Vec<Point>,
    /// For each start, the index into the side's C_in vertices, or `None` for the intersection vertex.
    targets: Vec<Option<usize>>,
}

/// Matches one side: `outs` and `ins` are counted from the intersection vertex `vi`; `toward` is
/// the next C_out point after `vi`, along which extras are spread.
fn match_side(vi: Point, toward: Point, outs: &[Point], ins: &[Point]) -> Side {
    let (h, g) = (outs.len(), ins.len());
    if h >= g {
        let targets = (0..h).map(|i| (i >= h - g).then(|| i - (h - g))).collect();
        Side {
            starts: outs.to_vec(),
            targets,
        }
    } else {
        let e = g - h;
        let mut starts: Vec<Point> = (1..=e)
            .map(|j| vi.lerp(toward, j as f64 / (e + 1) as f64))
            .collect();
        starts.extend_from_slice(outs);
        Side {
            starts,
            targets: (0..g).map(Some).collect(),
        }
    }
}

/// The paper's matching for a part, as a ring of vertices with a start and a target per vertex.
pub(crate) struct Matching {
    /// The part's ring: v_I0, the moving vertices' starts in order, v_I1, then C_in back to v_I0.
    pub ring: Vec<Point>,
    /// Number of moving vertices on the v_I0 side (ring indices 1..=k0).
    pub k0: usize,
    /// Number of moving vertices on the v_I1 side (ring indices k0+1..=k0+k1).
    pub k1: usize,
    /// Target ring index of each moving vertex, in ring order.
    pub targets: Vec<usize>,
    /// The ring triangulated (`None` if it cannot be), shared by every path built on it.
    pub(crate) tri: Option<Arc<Triangulation>>,
    /// The level of every ring vertex (see `levels`).
    pub(crate) levels: Vec<f64>,
}

impl Matching {
    /// Builds the matching of a resampled part split into sides.
    pub(crate) fn new(part: &Part, split: Split) -> Matching {
        let (co, ci) = (&part.c_out, &part.c_in);
        let (m, n) = (co.len() - 2, ci.len() - 2);
        let (h, g) = (split.out.min(m), split.inner.min(n));
        let (v0, v1) = (co[0], co[m + 1]);
        let mid = v0.midpoint(v1);
        let first = |outs: &[Point]| {
            outs.first()
                .copied()
                .unwrap_or(if m == 0 { mid } else { co[1] })
        };
        let outs0: Vec<Point> = co[1..=h].to_vec();
        let outs1: Vec<Point> = co[h + 1..=m].iter().rev().copied().collect();
        let ins0: Vec<Point> = ci[1..=g].to_vec();
        let ins1: Vec<Point> = ci[g + 1..=n].iter().rev().copied().collect();
        let s0 = match_side(v0, first(&outs0), &outs0, &ins0);
        let toward1 = outs1
            .first()
            .copied()
            .unwrap_or(if m == 0 { mid } else { co[m] });
        let s1 = match_side(v1, toward1, &outs1, &ins1);
        let (k0, k1) = (s0.starts.len(), s1.starts.len());
        let k = k0 + k1;
        let mut ring = vec![v0];
        ring.extend(&s0.starts);
        ring.extend(s1.starts.iter().rev());
        ring.push(v1);
        ring.extend(ci[1..=n].iter().rev());
        let mut targets: Vec<usize> = s0
            .targets
            .iter()
            .map(|t| t.map_or(0, |i| k + 1 + n - i))
            .collect();
        targets.extend(
            s1.targets
                .iter()
                .rev()
                .map(|t| t.map_or(k + 1, |i| k + 2 + i)),
        );
        let tri = Triangulation::new(&ring).map(Arc::new);
        let mut mm = Matching {
            ring,
            k0,
            k1,
            targets,
            tri,
            levels: Vec::new(),
        };
        mm.levels = levels(&mm);
        mm
    }

    /// Whether ring index `i` (a moving vertex) is on the v_I0 side.
    pub(crate) fn on_first_side(&self, i: usize) -> bool {
        i <= self.k0
    }
}

/// The level of every ring vertex (computed once, when the matching is built): on C_out its distance inside the part to C_in, on C_in minus
/// its distance to C_out (geodesic, along a triangulation). Where the paper counts edges to the
/// nearer intersection vertex, this measures how deep inside the part a vertex lies, so that
/// both walls of a curled arm or of a channel keep level with each other, whatever their
/// lengths. By ring arc length from the nearer intersection vertex if the part cannot be
/// triangulated.
fn levels(mm: &Matching) -> Vec<f64> {
    let k = mm.k0 + mm.k1;
    let len = mm.ring.len();
    let c_out: Vec<usize> = (0..=k + 1).collect();
    let mut c_in: Vec<usize> = (k + 2..len).collect();
    c_in.extend([0, k + 1]);
    if let Some(tri) = &mm.tri {
        let (d_in, d_out) = (tri.distances_from(&c_in), tri.distances_from(&c_out));
        return (0..len)
            .map(|i| if i <= k + 1 { d_in[i] } else { -d_out[i] })
            .collect();
    }
    let cum = crate::geometry::resample::cumulative_lengths(&mm.ring);
    let total = crate::geometry::polygon::ring_length(&mm.ring);
    let (s0, s1) = (0.0, cum[k + 1]);
    (0..len)
        .map(|i| {
            let d = |a: f64| (cum[i] - a).abs().min(total - (cum[i] - a).abs());
            let v = d(s0).min(d(s1));
            if i <= k + 1 {
                v
            } else {
                -v
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chains::PartKind;

    /// A part shaped like a tall house: C_in is the 4-wide base, C_out goes up and over.
    fn hand_made() -> Part {
        let p = |x: f64, y: f64| Point::new(x, y);
        Part {
            kind: PartKind::Grown,
            c_out: vec![
                p(0.0, 0.0),
                p(0.0, 2.0),
                p(0.0, 4.0),
                p(2.0, 6.0),
                p(4.0, 4.0),
                p(4.0, 2.0),
                p(4.0, 0.0),
            ],
            c_in: vec![
                p(0.0, 0.0),
                p(1.0, 0.0),
                p(2.0, 0.0),
                p(3.0, 0.0),
                p(4.0, 0.0),
            ],
        }
    }

    #[test]
    fn levels_are_depth_inside_the_part_positive_on_c_out_and_negative_on_c_in() {
        let part = hand_made();
        let mm = Matching::new(&part, split_by_geodesic(&part));
        let k = mm.k0 + mm.k1;
        // The intersection vertices are level 0, C_out above them, C_in below.
        assert!(mm.levels[0].abs() < 1e-9 && mm.levels[k + 1].abs() < 1e-9);
        assert!(mm.levels[1..=k].iter().all(|&l| l > 0.0));
        assert!(mm.levels[k + 2..].iter().all(|&l| l < 0.0));
        // The apex (2,6) is the deepest vertex, 6 above the base (C_in); a wall vertex is as
        // high as it stands, not the distance to where the waves from two base vertices meet.
        let at = |x: f64, y: f64| mm.ring.iter().position(|&p| p == Point::new(x, y)).unwrap();
        let deepest = mm.levels.iter().copied().fold(f64::MIN, f64::max);
        assert_eq!(mm.levels[at(2.0, 6.0)], deepest, "{:?}", mm.levels);
        assert!((deepest - 6.0).abs() < 1e-9, "{:?}", mm.levels);
        for (x, y) in [(0.0, 4.0), (4.0, 4.0), (0.0, 2.0), (4.0, 2.0)] {
            assert!(
                (mm.levels[at(x, y)] - y).abs() < 1e-9,
                "({x},{y}): {:?}",
                mm.levels
            );
        }
    }

    /// Points every `step` along the arc of radius `r` round `c` from angle `a0` to `a1`
    /// (radians, y down), both ends kept.
    fn arc(c: (f64, f64), r: f64, a0: f64, a1: f64, step: f64) -> Vec<Point> {
        let k = ((a1 - a0).abs() * r / step).ceil().max(1.0) as usize;
        (0..=k)
            .map(|i| {
                let a = a0 + (a1 - a0) * i as f64 / k as f64;
                Point::new(c.0 + r * a.cos(), c.1 + r * a.sin())
            })
            .collect()
    }

    /// `chains` joined end to start (each one's first point dropped after the first).
    fn joined(chains: &[Vec<Point>]) -> Vec<Point> {
        let mut out = chains[0].clone();
        for c in &chains[1..] {
            out.extend(c.iter().skip(1).copied());
        }
        out
    }

    #[test]
    fn a_part_round_a_core_ring_splits_across_from_its_slit() {
        // A pill (the core ring) in a rounded box, the part between them opened by a slit
        // from the pill's upper left out to the box's left side (Material Design Icons'
        // toggle-switch and Bootstrap's fast-forward-btn-fill as placed). The box's corners
        // are about as deep as each other, and distances along the triangulation make the one
        // beside the slit the deepest: split there, the first side had a tenth of C_out
        // against more than half of C_in.
        use std::f64::consts::PI;
        let (step, a0) = (0.1, 219.3f64.to_radians());
        let vi = Point::new(7.0 + 5.0 * a0.cos(), 12.0 + 5.0 * a0.sin());
        let line = |a: Point, b: Point| -> Vec<Point> {
            let k = (a.distance(b) / step).ceil().max(1.0) as usize;
            (0..=k).map(|i| a.lerp(b, i as f64 / k as f64)).collect()
        };
        let p = Point::new;
        let c_in = joined(&[
            arc((7.0, 12.0), 5.0, a0, 1.5 * PI, step),
            line(p(7.0, 7.0), p(17.0, 7.0)),
            arc((17.0, 12.0), 5.0, 1.5 * PI, 2.5 * PI, step),
            line(p(17.0, 17.0), p(7.0, 17.0)),
            arc((7.0, 12.0), 5.0, 0.5 * PI, a0, step),
        ]);
        let foot = p(0.0, vi.y);
        let c_out = joined(&[
            line(vi, foot),
            line(foot, p(0.0, 6.0)),
            arc((3.0, 6.0), 3.0, PI, 1.5 * PI, step),
            line(p(3.0, 3.0), p(21.0, 3.0)),
            arc((21.0, 6.0), 3.0, 1.5 * PI, 2.0 * PI, step),
            line(p(24.0, 6.0), p(24.0, 18.0)),
            arc((21.0, 18.0), 3.0, 0.0, 0.5 * PI, step),
            line(p(21.0, 21.0), p(3.0, 21.0)),
            arc((3.0, 18.0), 3.0, 0.5 * PI, PI, step),
            line(p(0.0, 18.0), foot),
            line(foot, vi),
        ]);
        let part = Part {
            kind: PartKind::Grown,
            c_out,
            c_in,
        };
        let split = split_by_geodesic(&part);
        let (o, i) = shares(&part, split);
        assert!((o - i).abs() < 0.1, "shares of C_out {o}, of C_in {i}");
        // Across from the slit: on the right of both rings.
        let (o, i) = (part.c_out[split.out], part.c_in[split.inner]);
        assert!(o.x > 20.0 && i.x > 17.0, "split at {o:?} and {i:?}");
    }

    #[test]
    fn symmetric_part_splits_at_its_apex_either_way() {
        let part = hand_made();
        assert_eq!(split_by_count(&part), Split { out: 3, inner: 2 });
        let g = split_by_geodesic(&part);
        // The apex (2,6) and the base middle (2,0) are equidistant; ties go to v_I0's side.
        assert_eq!(g, Split { out: 3, inner: 2 });
    }

    #[test]
    fn lopsided_part_splits_at_its_tip() {
        // The same base with a tall left wall: the tip is the top-right corner region.
        let p = |x: f64, y: f64| Point::new(x, y);
        let part = Part {
            kind: PartKind::Grown,
            c_out: vec![
                p(0.0, 0.0),
                p(0.0, 3.0),
                p(0.0, 6.0),
                p(0.0, 9.0),
                p(2.0, 9.0),
                p(4.0, 9.0),
                p(4.0, 0.0),
            ],
            c_in: vec![p(0.0, 0.0), p(4.0, 0.0)],
        };
        assert_eq!(split_by_count(&part).out, 3);
        // (0,9), (2,9) and (4,9) are all 9 from the base: the middle one, (2,9), is the tip.
        assert_eq!(split_by_geodesic(&part).out, 4);
    }
}
