//! Topological distance and the split of a part into its two sides (paper step 4).
//!
//! The paper gives every vertex of a part its topological distance d(v): the number of edges
//! along the boundary to the nearer intersection vertex, positive on C_out and negative on C_in.
//! Each part then has two sides, the vertices nearer v_I0 and those nearer v_I1. Counting edges
//! splits a curled part badly (its inner wall is shorter than its outer wall, so the "top" by
//! count is not the tip), so svgmorph splits by geodesic distance inside the part instead: a
//! vertex belongs to the side of the intersection vertex it is nearer to, walking inside the
//! part. On a symmetric part both rules agree.

use crate::chains::Part;
use crate::geometry::geodesic::Triangulation;
use crate::geometry::Point;
use crate::resample::{self, Sampling};

/// The paper's topological distances: `(d on C_out, d on C_in)`, each indexed like its chain.
pub fn topological_distances(part: &Part) -> (Vec<i64>, Vec<i64>) {
    let d = |len: usize, sign: i64| -> Vec<i64> {
        (0..len).map(|k| sign * k.min(len - 1 - k) as i64).collect()
    };
    (d(part.c_out.len(), 1), d(part.c_in.len(), -1))
}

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

/// How many interior vertices of each chain belong to the side of v_I0 (the rest belong to v_I1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Split {
    /// Interior C_out vertices on the v_I0 side: `c_out[1..=out]`.
    pub out: usize,
    /// Interior C_in vertices on the v_I0 side: `c_in[1..=inner]`.
    pub inner: usize,
}

/// The part's outline as one ring: C_out from v_I0 to v_I1, then C_in back, ends not repeated.
pub fn part_ring(part: &Part) -> Vec<Point> {
    let mut ring = part.c_out.clone();
    ring.extend(part.c_in[1..part.c_in.len() - 1].iter().rev());
    ring
}

/// Splits by the paper's topological distance: the first half of each chain by count.
pub fn split_by_count(part: &Part) -> Split {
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
/// [`split_by_count`] if the part cannot be triangulated.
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
    let (d_in, d_out) = (tri.distances_from(&in_ids), tri.distances_from(&out_ids));
    // C_in vertex j (1..=n) sits at ring index i1 + (n + 1 - j).
    let out = deepest(&(1..=m).map(|k| d_in[k]).collect::<Vec<_>>());
    let inner = deepest(&(1..=n).map(|j| d_out[i1 + n + 1 - j]).collect::<Vec<_>>());
    Split { out, inner }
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
    fn topological_distances_count_edges_to_the_nearer_intersection() {
        let (out, inn) = topological_distances(&hand_made());
        assert_eq!(out, vec![0, 1, 2, 3, 2, 1, 0]);
        assert_eq!(inn, vec![0, -1, -2, -1, 0]);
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
