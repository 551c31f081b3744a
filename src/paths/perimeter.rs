//! Perimeter growing (paper §3.2).
//!
//! Each side of a part (the vertices nearer v_I0, and those nearer v_I1) is matched on its own:
//! counted from the intersection vertex, the C_out vertex with the largest distance ends on the
//! C_in vertex with the most negative one, the next on the next, and so on down. Unequal counts
//! follow the paper: with more C_in than C_out vertices, extra vertices start on the first C_out
//! edge so that every C_in vertex is the end of a path (svgmorph spreads them along that edge,
//! where the paper stacks copies of the distance-1 vertex, so that t = 0 has no zero-length
//! edge); with fewer, the surplus C_out vertices nearest the intersection vertex end on it.
//!
//! The path itself runs along the boundary (the paper), or is that path pulled taut inside the
//! part ([`PathShape::Taut`]).
//!
//! Timing ("Time along a path" in the design notes). Uniform speed along every path makes long
//! paths overtake short ones and collapses a side to a needle half-way, so neither shape uses it:
//! - Boundary paths use one front per part ([`Front`]) over the levels ([`Matching`]`::levels`, step 4): depth
//!   inside the part, positive on C_out, negative on C_in, 0 at the intersection vertices. The
//!   front sweeps from the highest level to the lowest at constant speed, and each vertex sits
//!   on its walk where the walk's level first falls below the front, never before its start nor
//!   past its target. Depth keeps both walls of an arm level with each other, so the front
//!   stays across the part even when its inner wall is shorter than its outer wall.
//! - Taut paths keep every vertex a common distance L = (1 − u)·L_max short of its target (a
//!   front parallel to C_in, like a growth front); along each side a vertex never waits for a
//!   longer one further out, so the side peels off in order.

use super::{Motion, PartPaths, PathShape, VertexPath};
use crate::chains::Part;
use crate::distance::Matching;
use crate::geometry::Point;
use std::sync::Arc;

impl Matching {
    /// The part's paths for these moving-vertex paths, built by `used`.
    pub(crate) fn part_paths(
        &self,
        part: &Part,
        paths: Vec<VertexPath>,
        used: super::Used,
    ) -> PartPaths {
        self.part_motion(part, Motion::Each(paths), used)
    }

    /// The part's paths for this motion, built by `used`.
    pub(crate) fn part_motion(&self, part: &Part, motion: Motion, used: super::Used) -> PartPaths {
        PartPaths {
            kind: part.kind,
            v0: self.ring[0],
            v1: self.ring[self.k0 + self.k1 + 1],
            motion,
            used,
            k0: self.k0,
            inside: self.tri.clone(),
        }
    }

    /// The boundary walk from moving vertex `i` to its target, through its intersection vertex.
    fn boundary_walk(&self, i: usize) -> Vec<Point> {
        walk_indices(self, i)
            .into_iter()
            .map(|j| self.ring[j])
            .collect()
    }
}

#[cfg(test)]
/// Perimeter paths for one resampled part: along the boundary, or taut (along the boundary
/// where taut paths are over their budget). Choosing between the two by their scores
/// (`PathShape::Auto`) is [`super::build`]'s; here `Auto` is taken as `Taut`.
pub(crate) fn perimeter(part: &Part, split: crate::distance::Split, shape: PathShape) -> PartPaths {
    let mm = Matching::new(part, split);
    match shape {
        PathShape::Boundary => boundary_paths(part, &mm),
        PathShape::Taut | PathShape::Auto => {
            taut_paths(part, &mm).unwrap_or_else(|| boundary_paths(part, &mm))
        }
    }
}

/// Perimeter paths along the boundary, on a matching already built.
pub(crate) fn boundary_paths(part: &Part, mm: &Matching) -> PartPaths {
    mm.part_motion(
        part,
        Motion::Front(Arc::new(Front::new(mm))),
        super::Used::Perimeter(PathShape::Boundary),
    )
}

/// Boundary paths of a whole part, stored once: every vertex walks the part's ring from its
/// start, through its intersection vertex, to its target, so each path is a stretch of the ring
/// and all of them take memory linear in the part's size, not quadratic.
///
/// One front per part over the levels: f sweeps from the highest C_out level down to the
/// deepest C_in level at constant speed, and each vertex sits on its walk where the walk's
/// level first falls below f (between the two walk vertices where it does, in proportion to
/// the walk's running minimum), never before its start nor past its target. All the vertices
/// of a side are placed in one pass along the ring, against the walks.
#[derive(Clone, Debug)]
pub(crate) struct Front {
    ring: Vec<Point>,
    /// The progress at which the front passes each ring vertex: (top − level) / span, in
    /// [0, 1]. Comparing progress (not levels) keeps the end frames exact: the front is past
    /// no vertex at u = 0 but those above it, and past every vertex only after u = 1.
    passed: Vec<f64>,
    targets: Vec<usize>,
    k0: usize,
    k1: usize,
}

impl Front {
    fn new(mm: &Matching) -> Front {
        let lvl = &mm.levels;
        let top = lvl.iter().copied().fold(0.0f64, f64::max);
        let bottom = lvl.iter().copied().fold(0.0f64, f64::min);
        let span = (top - bottom).max(1e-12);
        Front {
            ring: mm.ring.clone(),
            passed: lvl.iter().map(|&l| (top - l) / span).collect(),
            targets: mm.targets.clone(),
            k0: mm.k0,
            k1: mm.k1,
        }
    }

    /// The number of moving vertices.
    pub(crate) fn moving(&self) -> usize {
        self.k0 + self.k1
    }

    /// Appends the positions of the moving vertices, in ring order, at progress `u`.
    pub(crate) fn positions_at(&self, u: f64, out: &mut Vec<Point>) {
        let u = u.clamp(0.0, 1.0);
        let base = out.len();
        out.resize(base + self.moving(), Point::ZERO);
        let (o0, o1) = out[base..].split_at_mut(self.k0);
        self.place_side(u, 1, self.k0, true, o0);
        self.place_side(u, self.k0 + 1, self.k1, false, o1);
    }

    /// Places the `count` vertices from ring index `first` on, which walk down the ring
    /// indices (side 0: i, i − 1, …, 0, len − 1, …, target) or up (side 1: i, …, k + 1, k + 2,
    /// …, target). The pass runs from the deepest target back to the vertex furthest out, so
    /// it meets every walk backwards: when it reaches a vertex, the last position it saw that
    /// the front has not passed yet is the first one that vertex's walk reaches.
    fn place_side(&self, u: f64, first: usize, count: usize, down: bool, out: &mut [Point]) {
        if count == 0 {
            return;
        }
        let len = self.ring.len();
        // The side's vertex furthest out along the walks, where the pass ends.
        let outer = if down { first + count - 1 } else { first };
        let deepest = (first..first + count)
            .map(|i| self.steps(outer, self.targets[i - 1], down))
            .max()
            .unwrap_or(0);
        // Ring index at pass position p (p = deepest is `outer`).
        let at = |p: usize| {
            let d = (deepest - p) % len;
            if down {
                (outer + len - d) % len
            } else {
                (outer + d) % len
            }
        };
        // The vertices in pass order: side 0 from its first vertex up, side 1 from its last
        // down; vertex j of that order is at pass position deepest − (count − 1 − j).
        let vertex = |j: usize| {
            if down {
                first + j
            } else {
                first + count - 1 - j
            }
        };
        // The last pass position the front has not passed yet at u, and the latest progress
        // at which it passed a position since.
        let mut ahead: Option<usize> = None;
        let mut latest = f64::NEG_INFINITY;
        let mut next = 0usize;
        for p in 0..=deepest {
            let ri = at(p);
            let l = self.passed[ri];
            if next < count && p == deepest - (count - 1 - next) {
                let i = vertex(next);
                debug_assert_eq!(i, ri);
                let target = self.targets[i - 1];
                // Pass position of the target: its walk is positions p_t..=p, backwards.
                let p_t = p - self.steps(i, target, down);
                out[i - first] = if l > u {
                    self.ring[i]
                } else {
                    match ahead {
                        Some(b) if b >= p_t => {
                            // The walk passes b + 1 (passed at m ≤ u at the latest) then b;
                            // w = 0 gives a exactly.
                            let m = latest.max(l);
                            let (a, c) = (self.ring[at(b + 1)], self.ring[at(b)]);
                            let w = ((u - m) / (self.passed[at(b)] - m)).clamp(0.0, 1.0);
                            a + (c - a) * w
                        }
                        _ => self.ring[target],
                    }
                };
                next += 1;
            }
            if l > u {
                ahead = Some(p);
                latest = f64::NEG_INFINITY;
            } else {
                latest = latest.max(l);
            }
        }
    }

    /// Steps along the ring from `from` to `to`, going down the indices or up.
    fn steps(&self, from: usize, to: usize, down: bool) -> usize {
        let len = self.ring.len();
        if down {
            (from + len - to) % len
        } else {
            (to + len - from) % len
        }
    }
}

/// Ring indices of the boundary walk from moving vertex `i` to its target.
fn walk_indices(mm: &Matching, i: usize) -> Vec<usize> {
    let len = mm.ring.len();
    let target = mm.targets[i - 1];
    let mut out = vec![i];
    let mut j = i;
    while j != target {
        j = if mm.on_first_side(i) {
            (j + len - 1) % len
        } else {
            (j + 1) % len
        };
        out.push(j);
    }
    out
}

/// Taut Perimeter paths, on a matching already built.
///
/// `None` where the part cannot be triangulated, or where its taut paths would cost more than
/// [`taut_budget`] sleeve triangles in all (long thin parts at high resolution, where every
/// path crosses most of the part): time and memory stay linear, and the boundary paths take
/// over.
pub(crate) fn taut_paths(part: &Part, mm: &Matching) -> Option<PartPaths> {
    let k = mm.k0 + mm.k1;
    let tri = mm.tri.as_ref()?;
    let mut budget = taut_budget(mm.ring.len());
    // Whether the paths fit the budget, told by walking their sleeves first: pulling them taut
    // costs far more, and was wasted on parts that run out of it. (A sleeve is at most every
    // triangle, a walk round the boundary at most the ring: small parts always fit.)
    let longest = tri.triangle_count().max(mm.ring.len() + 1);
    if k.saturating_mul(longest) > budget {
        let mut left = budget;
        for i in 1..=k {
            match tri.sleeve_cost_within(i, mm.targets[i - 1], &mut left) {
                Some(()) => {}
                None if left == 0 => return None,
                None => left = left.checked_sub(walk_indices(mm, i).len())?,
            }
        }
    }
    let mut walks: Vec<Vec<Point>> = Vec::with_capacity(k);
    for i in 1..=k {
        let walk = match tri.shortest_path_within(i, mm.targets[i - 1], &mut budget) {
            Some(w) => w,
            None if budget == 0 => return None,
            None => {
                let w = mm.boundary_walk(i);
                budget = budget.checked_sub(w.len())?;
                w
            }
        };
        walks.push(walk);
    }
    let lens: Vec<f64> = walks
        .iter()
        .map(|w| crate::geometry::polygon::chain_length(w))
        .collect();
    // Running maximum outwards from each intersection vertex.
    let mut lam = lens.clone();
    for i in 1..mm.k0 {
        lam[i] = lam[i].max(lam[i - 1]);
    }
    for i in (mm.k0..k.saturating_sub(1)).rev() {
        lam[i] = lam[i].max(lam[i + 1]);
    }
    let lmax = lam.iter().copied().fold(0.0f64, f64::max);
    let paths = walks
        .into_iter()
        .enumerate()
        .map(|(i, w)| {
            let (u0, u1) = if lmax > 0.0 {
                (1.0 - lam[i] / lmax, 1.0 - (lam[i] - lens[i]) / lmax)
            } else {
                (0.0, 1.0)
            };
            VertexPath::new(w, &[(0.0, 0.0), (u0, 0.0), (u1, 1.0), (1.0, 1.0)])
        })
        .collect();
    Some(mm.part_paths(part, paths, super::Used::Perimeter(PathShape::Taut)))
}

/// The sleeve triangles all of a part's taut paths may cost together: 64 per ring vertex, and
/// at least 2²⁰ (about a million, so parts of a thousand vertices or so always get them).
pub(crate) fn taut_budget(ring_len: usize) -> usize {
    ring_len.saturating_mul(64).max(1 << 20)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chains::PartKind;

    /// A rectangle part standing on the x axis: C_in along the base, C_out up, over and down.
    fn part(n_out_side: usize, n_in: usize) -> Part {
        let h = n_out_side as f64;
        let mut c_out = vec![Point::new(0.0, 0.0)];
        for k in 1..=n_out_side {
            c_out.push(Point::new(0.0, h * k as f64 / n_out_side as f64));
        }
        for k in (1..=n_out_side).rev() {
            c_out.push(Point::new(4.0, h * k as f64 / n_out_side as f64));
        }
        c_out.push(Point::new(4.0, 0.0));
        let c_in = (0..=n_in + 1)
            .map(|j| Point::new(4.0 * j as f64 / (n_in + 1) as f64, 0.0))
            .collect();
        Part {
            kind: PartKind::Absorbed,
            c_out,
            c_in,
        }
    }

    fn ends(p: &PartPaths) -> Vec<Point> {
        p.section_at(1.0)
    }

    fn starts(p: &PartPaths) -> Vec<Point> {
        p.section_at(0.0)
    }

    fn check(part: &Part) {
        let split = crate::distance::split_by_count(part);
        for shape in [PathShape::Boundary, PathShape::Taut] {
            let p = perimeter(part, split, shape);
            // t = 0 traces C_out (extras lie on its first edges), t = 1 traces C_in.
            let s = starts(&p);
            for q in &part.c_out {
                assert!(s.contains(q), "{shape:?}: start misses {q:?}");
            }
            let e = ends(&p);
            let mut dedup = e.clone();
            dedup.dedup();
            assert_eq!(dedup, part.c_in, "{shape:?}");
        }
    }

    #[test]
    fn equal_counts_map_vertex_k_to_vertex_k() {
        let part = part(2, 4);
        assert_eq!(part.c_out.len() - 2, part.c_in.len() - 2);
        let m = Matching::new(&part, crate::distance::split_by_count(&part));
        // The vertex nearest v_I0 on C_out ends on the C_in vertex nearest v_I0.
        assert_eq!(m.ring[m.targets[0]], part.c_in[1]);
        assert_eq!(m.ring[m.targets[3]], part.c_in[4]);
        check(&part);
    }

    #[test]
    fn more_c_in_vertices_are_all_reached() {
        let part = part(1, 7);
        let m = Matching::new(&part, crate::distance::split_by_count(&part));
        assert_eq!(m.targets.len(), 7);
        check(&part);
    }

    #[test]
    fn fewer_c_in_vertices_leave_the_surplus_at_the_intersection() {
        let part = part(4, 2);
        let m = Matching::new(&part, crate::distance::split_by_count(&part));
        assert_eq!(m.targets.len(), 8);
        // Three of each side's four end on the intersection vertex; the top one on C_in.
        assert_eq!(m.targets.iter().filter(|&&t| t == 0).count(), 3);
        assert_eq!(m.ring[m.targets[3]], part.c_in[1]);
        check(&part);
    }

    /// The boundary paths one by one, as polylines with knots: the plain form of [`Front`].
    fn reference_positions(mm: &Matching, u: f64) -> Vec<Point> {
        let lvl = &mm.levels;
        let top = lvl.iter().copied().fold(0.0f64, f64::max);
        let bottom = lvl.iter().copied().fold(0.0f64, f64::min);
        let span = (top - bottom).max(1e-12);
        (1..=mm.k0 + mm.k1)
            .map(|i| {
                let ids = walk_indices(mm, i);
                let w: Vec<Point> = ids.iter().map(|&j| mm.ring[j]).collect();
                let cum = crate::geometry::resample::cumulative_lengths(&w);
                let len = cum[cum.len() - 1].max(1e-300);
                let mut env = f64::INFINITY;
                let mut knots = vec![(0.0, 0.0)];
                for (j, &ri) in ids.iter().enumerate() {
                    env = env.min(lvl[ri]);
                    knots.push(((top - env) / span, cum[j] / len));
                }
                knots.push((1.0, 1.0));
                VertexPath::new(w, &knots).at(u)
            })
            .collect()
    }

    #[test]
    fn the_front_places_every_vertex_where_its_own_path_would() {
        // A wavy, uneven part so that levels are not monotone along the walks, with more and
        // fewer C_in than C_out vertices.
        for (n_side, n_in) in [(6, 4), (3, 11), (9, 9)] {
            let mut p = part(n_side, n_in);
            let m = p.c_out.len();
            for (j, q) in p.c_out[1..m - 1].iter_mut().enumerate() {
                q.x += 0.7 * (j as f64 * 1.3).sin();
            }
            let mm = Matching::new(&p, crate::distance::split_by_count(&p));
            let front = Front::new(&mm);
            // The ends are exact, bit for bit.
            let mut at0 = Vec::new();
            front.positions_at(0.0, &mut at0);
            assert_eq!(at0, mm.ring[1..=mm.k0 + mm.k1]);
            let mut at1 = Vec::new();
            front.positions_at(1.0, &mut at1);
            let ends: Vec<Point> = mm.targets.iter().map(|&t| mm.ring[t]).collect();
            assert_eq!(at1, ends);
            for s in 0..=40 {
                let u = s as f64 / 40.0;
                let mut got = Vec::new();
                front.positions_at(u, &mut got);
                let want = reference_positions(&mm, u);
                assert_eq!(got.len(), want.len());
                for (g, w) in got.iter().zip(&want) {
                    assert!(g.distance(*w) < 1e-9, "u = {u}: {g:?} vs {w:?}");
                }
            }
        }
    }

    #[test]
    fn taut_paths_cross_a_wide_part_straight() {
        let part = part(2, 4);
        let p = perimeter(
            &part,
            crate::distance::split_by_count(&part),
            PathShape::Taut,
        );
        for path in p.vertex_paths().unwrap() {
            assert_eq!(path.points().len(), 2, "{:?}", path.points());
        }
    }
}
