//! Depth growing: a part grows (or sinks) with a front at one depth inside it.
//!
//! Depth is the distance inside the part from C_in. Every moving vertex travels the shortest
//! path inside the part from its place on C_out to its foot on C_in, the point of C_in nearest
//! to it (in a straight line, or round a corner: of the straight-line nearest point and the end
//! of the steepest descent of depth, [`Triangulation::descent`], whichever the shortest path
//! reaches sooner). At progress u the front is at depth (1 − u)·D, D the longest of the paths:
//! a vertex waits on C_out until the front reaches it, then keeps level with it, and so the
//! vertices lie on the level set of depth, the front an idealised growth from the core would
//! have. Where a path hugs a hole or a bend (a corner on it less deep than what is left of the
//! path after it), the same paths can instead be timed by the depth of the points they pass
//! ([`level_knots`], [`retimed`]); `auto` takes that where the timing by length folds. Feet
//! are kept in order along C_in, and every C_in vertex no foot lands on gets a vertex of its
//! own, starting on the C_out edge between the vertices whose feet surround it, so the part
//! traces C_out at u = 0 and lies flat on C_in at u = 1.

use super::{Motion, PartPaths, Used, VertexPath};
use crate::chains::Part;
use crate::distance::part_ring;
use crate::geometry::geodesic::Triangulation;
use crate::geometry::polygon::{chain_length, nearest_on_segment};
use crate::geometry::resample::cumulative_lengths;
use crate::geometry::{point_key, Point};
use std::collections::HashMap;

/// Share of the deepest depth within which a descent counts as having reached C_in.
const REACHED: f64 = 1e-6;

/// Feet within this much (in C_in vertex steps) of a C_in vertex land on it.
const ON_VERTEX: f64 = 1e-9;

/// The part's paths by depth growing, each vertex timed by what is left of its path; `None`
/// when it cannot be triangulated or a vertex has no path inside it.
pub(crate) fn depth(part: &Part, tri: Option<&Triangulation>) -> Option<PartPaths> {
    depth_both(part, tri).map(|(by_length, _)| by_length)
}

/// [`depth`], and where some vertex would be timed otherwise by the depth of the points it
/// passes ([`level_knots`]), those vertices' knots (for [`retimed`]).
#[allow(clippy::type_complexity)]
pub(crate) fn depth_both(
    part: &Part,
    tri: Option<&Triangulation>,
) -> Option<(PartPaths, Option<Vec<Option<Knots>>>)> {
    let ring = part_ring(part);
    let m = part.c_out.len().checked_sub(2)?;
    if part.c_in.is_empty() {
        return None;
    }
    let own;
    let tri = match tri {
        Some(t) => t,
        None => {
            own = Triangulation::new(&ring)?;
            &own
        }
    };
    let (feet, mut walked, field) = feet(part, &ring, tri)?;
    let moving = moving_vertices(part, &feet);
    let mut walks = Vec::with_capacity(moving.len());
    // The depth of each C_out vertex: the length of its shortest path (0 at v_I0 and v_I1).
    let mut depth_of = vec![0.0; m + 2];
    for &(start, at, k, s) in &moving {
        // A C_out vertex leaves by its own side of a slit, and so does one between two of them
        // (for a C_in vertex no foot lands on), by its edge's.
        let foot = point_at(&part.c_in, at);
        let mut path = if s == 0.0 {
            match walked[k - 1].take() {
                Some(path) => path,
                None => tri.shortest_path_from_vertex(k, foot)?,
            }
        } else {
            tri.shortest_path_from_edge(k, start, foot)?
        };
        if path.len() == 1 {
            path.push(path[0]);
        }
        let len = chain_length(&path);
        if s == 0.0 {
            depth_of[k] = len;
        }
        walks.push((len, path));
    }
    let deepest = depth_of.iter().copied().fold(0.0f64, f64::max);
    if !(deepest > 0.0 && deepest.is_finite()) {
        return None;
    }
    let (by_length, by_level): (Vec<Knots>, Vec<Option<Knots>>) =
        timings(&ring, &walks, &moving, &depth_of, &field, deepest)
            .into_iter()
            .unzip();
    let paths = walks
        .into_iter()
        .zip(&by_length)
        .map(|((_, points), knots)| VertexPath::new(points, knots))
        .collect();
    let by_length = PartPaths {
        kind: part.kind,
        v0: ring[0],
        v1: ring[m + 1],
        k0: moving.len() / 2,
        motion: Motion::Each(paths),
        used: Used::Depth,
        inside: None,
    };
    Some((
        by_length,
        by_level.iter().any(Option::is_some).then_some(by_level),
    ))
}

/// Depth's paths `by_length` with each vertex that has knots in `by_level` timed by them
/// (the depth of the points it passes), as [`depth_both`] gives them.
pub(crate) fn retimed(by_length: &PartPaths, by_level: &[Option<Knots>]) -> PartPaths {
    let Motion::Each(paths) = &by_length.motion else {
        return by_length.clone();
    };
    let paths = paths
        .iter()
        .zip(by_level)
        .map(|(p, knots)| match knots {
            Some(k) => VertexPath::new(p.points.clone(), k),
            None => p.clone(),
        })
        .collect();
    PartPaths {
        kind: by_length.kind,
        v0: by_length.v0,
        v1: by_length.v1,
        k0: by_length.k0,
        motion: Motion::Each(paths),
        used: Used::DepthByLevel,
        inside: by_length.inside.clone(),
    }
}

/// Knots of a vertex's timing along its path, (u, share of the path).
pub(crate) type Knots = Vec<(f64, f64)>;

/// Each moving vertex's timing by what is left of its path and, where that differs, by the
/// depth of the points it passes ([`level_knots`]). Depth falls at the front's speed along a
/// shortest path: a vertex waits until the front, at depth (1 − u)·deepest, reaches it, then
/// keeps level with it. A vertex of its own for a C_in vertex leaves with its neighbours on
/// C_out (at the depth between theirs) and arrives with them.
fn timings(
    ring: &[Point],
    walks: &[(f64, Vec<Point>)],
    moving: &[(Point, f64, usize, f64)],
    depth_of: &[f64],
    field: &[f64],
    deepest: f64,
) -> Vec<(Knots, Option<Knots>)> {
    let at_vertex = depth_at_vertices(ring, field);
    walks
        .iter()
        .zip(moving)
        .map(|((len, points), &(_, _, k, s))| {
            let (start, here) = if s == 0.0 {
                (depth_of[k], field[k])
            } else {
                (
                    depth_of[k] + s * (depth_of[k + 1] - depth_of[k]),
                    field[k] + s * (field[(k + 1) % field.len()] - field[k]),
                )
            };
            let by_length = vec![(0.0, 0.0), (1.0 - start / deepest, 0.0), (1.0, 1.0)];
            // (A vertex of its own for a C_in vertex keeps to its neighbours' timing.)
            let by_level = (s == 0.0)
                .then(|| level_knots(points, *len, here, deepest, &at_vertex))
                .flatten();
            (by_length, by_level)
        })
        .collect()
}

/// Each interior C_out vertex's foot, as a position along C_in (vertex j at j), kept in order:
/// of the nearest point of C_in and where the steepest descent of depth from the vertex ends,
/// the one with the shorter path inside the part. With each foot, the vertex's shortest path
/// to it where the order kept the foot chosen. `None` where the part has no depth or a vertex
/// has no path.
#[allow(clippy::type_complexity)]
fn feet(
    part: &Part,
    ring: &[Point],
    tri: &Triangulation,
) -> Option<(Vec<f64>, Vec<Option<Vec<Point>>>, Vec<f64>)> {
    let m = part.c_out.len() - 2;
    let i1 = m + 1;
    let mut sources: Vec<usize> = (i1..ring.len()).collect();
    sources.push(0);
    let d = tri.distances_from(&sources);
    let top = d[1..=m].iter().copied().fold(0.0f64, f64::max);
    if !(top > 0.0 && top.is_finite()) {
        return None;
    }
    let mut feet = Vec::with_capacity(m);
    let mut walked = Vec::with_capacity(m);
    let mut last = 0.0f64;
    let c_in = Segments::new(&part.c_in);
    for (k, &p) in ring.iter().enumerate().take(m + 1).skip(1) {
        let near = c_in.nearest(p);
        let descent = tri.descent(&d, k, 1e-9 * top);
        let down = descent[descent.len() - 1];
        let mut best: Option<(f64, f64, Vec<Point>)> = None;
        for at in [
            Some(near.1),
            (down.1 <= REACHED * top).then(|| c_in.nearest(down.0).1),
        ]
        .into_iter()
        .flatten()
        {
            let Some(path) = tri.shortest_path_from_vertex(k, point_at(&part.c_in, at)) else {
                continue;
            };
            let len = chain_length(&path);
            if best.as_ref().is_none_or(|b| len < b.0) {
                best = Some((len, at, path));
            }
        }
        let (_, chosen, path) = best?;
        let at = chosen.max(last);
        feet.push(at);
        walked.push((at == chosen).then_some(path));
        last = at;
    }
    Some((feet, walked, d))
}

/// The depth inside the part (from C_in) at each ring point, by its position: where the ring
/// passes one point twice (a slit), the lesser.
fn depth_at_vertices(ring: &[Point], field: &[f64]) -> HashMap<(u64, u64), f64> {
    let mut at: HashMap<(u64, u64), f64> = HashMap::with_capacity(ring.len());
    for (p, &d) in ring.iter().zip(field) {
        let e = at.entry(point_key(*p)).or_insert(d);
        *e = e.min(d);
    }
    at
}

/// Knots that keep a vertex level with the front by the depth of the points it passes, not by
/// what is left of its own path: it leaves when the front, at depth (1 − u)·`deepest`, reaches
/// its depth `here`, and passes each corner of its path when the front reaches the corner's
/// depth (where its path runs along a level of depth, at once). `None` where the two agree
/// (what is left of the path is the depth all the way: the straightest way down). Where a
/// corner on the way is less deep than what is left of the path after it (a path that hugs a
/// hole or a bend to a foot that is no longer the nearest point of C_in from there), a vertex
/// timed by its length would pass the corner before the front reaches it: through the
/// vertices still waiting there, and folded over them.
fn level_knots(
    points: &[Point],
    len: f64,
    here: f64,
    deepest: f64,
    at_vertex: &HashMap<(u64, u64), f64>,
) -> Option<Vec<(f64, f64)>> {
    if !(len > 0.0 && here.is_finite()) {
        return None;
    }
    let cum = cumulative_lengths(points);
    let last = points.len() - 1;
    // What is left of the depth at each point: no more than the path left, never rising.
    let mut left = Vec::with_capacity(points.len());
    let mut low = f64::INFINITY;
    for (i, p) in points.iter().enumerate() {
        let d = match i {
            0 => here,
            _ if i == last => 0.0,
            _ => at_vertex
                .get(&point_key(*p))
                .copied()
                .unwrap_or(f64::INFINITY),
        };
        low = low.min(d).min(len - cum[i]);
        left.push(low);
    }
    let tol = 1e-6 * deepest;
    if left.iter().zip(&cum).all(|(&l, &c)| l >= len - c - tol) {
        return None;
    }
    let mut knots = vec![(0.0, 0.0)];
    knots.extend(
        left.iter()
            .zip(&cum)
            .map(|(&l, &c)| (1.0 - l / deepest, c / len)),
    );
    Some(knots)
}

/// The moving vertices: (start, foot, C_out vertex before it, share of the way to the next),
/// C_out vertices and one more for each C_in vertex no foot lands on, spread along the C_out
/// edge before the next foot.
fn moving_vertices(part: &Part, feet: &[f64]) -> Vec<(Point, f64, usize, f64)> {
    let m = part.c_out.len() - 2;
    let n = part.c_in.len() - 1;
    let mut moving: Vec<(Point, f64, usize, f64)> = Vec::with_capacity(m + n);
    let mut prev = 0.0;
    for k in 1..=m + 1 {
        let at = if k <= m { feet[k - 1] } else { n as f64 };
        let first = (prev + ON_VERTEX).floor() as usize + 1;
        let skipped: Vec<usize> = (first..n)
            .take_while(|&j| (j as f64) < at - ON_VERTEX)
            .collect();
        let (from, to) = (part.c_out[k - 1], part.c_out[k]);
        for (i, &j) in skipped.iter().enumerate() {
            let s = (i + 1) as f64 / (skipped.len() + 1) as f64;
            moving.push((from.lerp(to, s), j as f64, k - 1, s));
        }
        if k <= m {
            moving.push((part.c_out[k], at, k, 0.0));
        }
        prev = at;
    }
    moving
}

/// A chain's edges in a tree of their boxes, to find the point of the chain nearest to a point
/// without trying every edge. (Not rstar's own nearest segment, as the alignment's outline
/// uses: the feet must be the points, and on ties the edges, that trying every edge with
/// [`nearest_on_segment`] finds, or the paths would move by rounding.)
struct Segments<'a> {
    chain: &'a [Point],
    tree: rstar::RTree<
        rstar::primitives::GeomWithData<rstar::primitives::Rectangle<[f64; 2]>, usize>,
    >,
}

impl<'a> Segments<'a> {
    fn new(chain: &'a [Point]) -> Segments<'a> {
        let boxes = chain
            .windows(2)
            .enumerate()
            .map(|(j, w)| {
                let corner = |p: Point| [p.x, p.y];
                let r = rstar::primitives::Rectangle::from_corners(corner(w[0]), corner(w[1]));
                rstar::primitives::GeomWithData::new(r, j)
            })
            .collect();
        Segments {
            chain,
            tree: rstar::RTree::bulk_load(boxes),
        }
    }

    /// The point of the chain nearest to `p`, and where it is along the chain (vertex j at
    /// j): of the nearest points of its edges, the first nearest (as trying every edge in turn
    /// finds). Edges are tried in the order of their boxes' distance from `p`, until a box lies
    /// further than the nearest point so far.
    fn nearest(&self, p: Point) -> (Point, f64) {
        let chain = self.chain;
        // (squared distance, edge, point)
        let mut best: Option<(f64, usize, Point)> = None;
        for (g, box_dd) in self.tree.nearest_neighbor_iter_with_distance_2(&[p.x, p.y]) {
            // (With a margin for rounding: trying one edge too many never changes the answer.)
            if best.is_some_and(|b| box_dd > b.0 * (1.0 + 1e-9)) {
                break;
            }
            let j = g.data;
            let q = nearest_on_segment(p, chain[j], chain[j + 1]);
            let dd = p.distance_squared(q);
            if best.is_none_or(|b| dd < b.0 || (dd == b.0 && j < b.1)) {
                best = Some((dd, j, q));
            }
        }
        let Some((_, j, q)) = best else {
            return (chain[0], 0.0);
        };
        let l = chain[j].distance(chain[j + 1]);
        let f = if l > 0.0 {
            chain[j].distance(q) / l
        } else {
            0.0
        };
        (q, j as f64 + f)
    }
}

/// The point at position `at` along a chain (vertex j at j).
fn point_at(chain: &[Point], at: f64) -> Point {
    let j = (at.floor() as usize).min(chain.len() - 1);
    let f = at - j as f64;
    if j + 1 >= chain.len() || f <= ON_VERTEX {
        chain[j]
    } else if f >= 1.0 - ON_VERTEX {
        chain[j + 1]
    } else {
        chain[j].lerp(chain[j + 1], f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chains::PartKind;

    proptest::proptest! {
        /// The tree of edge boxes finds what trying every edge in turn finds: the nearest
        /// point, and on a tie the first edge's (grid points make ties at shared vertices
        /// and between parallel edges common).
        #[test]
        fn the_nearest_point_of_a_chain_is_the_first_nearest(
            chain in proptest::collection::vec((0i32..8, 0i32..8), 2..24),
            p in (0i32..16, 0i32..16),
        ) {
            let chain: Vec<Point> =
                chain.iter().map(|&(x, y)| Point::new(x as f64, y as f64)).collect();
            let p = Point::new(p.0 as f64 * 0.5, p.1 as f64 * 0.5);
            let mut best = (f64::INFINITY, chain[0], 0.0);
            for (j, w) in chain.windows(2).enumerate() {
                let q = nearest_on_segment(p, w[0], w[1]);
                let dd = p.distance_squared(q);
                if dd < best.0 {
                    let l = w[0].distance(w[1]);
                    let f = if l > 0.0 { w[0].distance(q) / l } else { 0.0 };
                    best = (dd, q, j as f64 + f);
                }
            }
            proptest::prop_assert_eq!(Segments::new(&chain).nearest(p), (best.1, best.2));
        }
    }

    #[test]
    fn a_path_longer_than_its_depth_keeps_level_with_the_front_by_depth() {
        // Three deep at the start, along a level stretch 4 long (its corner still three deep),
        // then straight down: 7 long. Timed by its length the vertex would leave at u = 0.3,
        // with the front 7 deep, and pass the vertices waiting on the level stretch.
        let path = vec![
            Point::new(0.0, 0.0),
            Point::new(4.0, 0.0),
            Point::new(4.0, -3.0),
        ];
        let at: HashMap<(u64, u64), f64> = [(point_key(path[1]), 3.0)].into_iter().collect();
        let knots = level_knots(&path, 7.0, 3.0, 10.0, &at).expect("a path longer than its depth");
        let v = VertexPath::new(path.clone(), &knots);
        // It waits until the front is 3 deep (u = 0.7), is at its corner then, and keeps level
        // with the front on its way down.
        assert!(v.at(0.69).distance(path[0]) < 1e-9, "{knots:?}");
        assert!(v.at(0.7).distance(path[1]) < 1e-9, "{knots:?}");
        assert!(
            v.at(0.85).distance(Point::new(4.0, -1.5)) < 1e-9,
            "{knots:?}"
        );
        assert!(v.at(1.0).distance(path[2]) < 1e-9, "{knots:?}");
        // The straightest way down (depth as long as what is left of the path): as timed by
        // its length.
        let straight = vec![Point::new(4.0, 0.0), Point::new(4.0, -3.0)];
        assert!(level_knots(&straight, 3.0, 3.0, 10.0, &HashMap::new()).is_none());
    }

    /// A bump 10 wide and 4 high grown on the x axis: C_in along the axis, C_out up, across
    /// and down, vertices 0.5 apart.
    fn bump() -> Part {
        let c_in: Vec<Point> = (0..=20).map(|i| Point::new(0.5 * i as f64, 0.0)).collect();
        let mut c_out = Vec::new();
        for i in 0..8 {
            c_out.push(Point::new(0.0, 0.5 * i as f64));
        }
        for i in 0..20 {
            c_out.push(Point::new(0.5 * i as f64, 4.0));
        }
        for i in 0..=8 {
            c_out.push(Point::new(10.0, 4.0 - 0.5 * i as f64));
        }
        Part {
            kind: PartKind::Grown,
            c_out,
            c_in,
        }
    }

    #[test]
    fn a_bump_grows_as_a_rising_level() {
        let part = bump();
        let paths = depth(&part, None).expect("depth paths");
        for t in [0.25, 0.5, 0.75] {
            let section = paths.section_at(t);
            // The front is at height 4t: every vertex at most that high, those of the top at it.
            for p in &section {
                assert!(p.y <= 4.0 * t + 1e-9, "t {t}: {p:?}");
            }
            let top = section
                .iter()
                .filter(|p| (p.y - 4.0 * t).abs() < 1e-6)
                .count();
            assert!(top >= 20, "t {t}: {section:?}");
            // Below the front, the sides are grown: their vertices are in place, not on the
            // way (a vertex leaves only when the front reaches it).
            for q in part.c_out.iter().filter(|q| q.y < 4.0 * t - 1e-9) {
                assert!(
                    section.iter().any(|p| p.distance(*q) < 1e-9),
                    "t {t}: {q:?} not in place"
                );
            }
        }
    }

    #[test]
    fn the_ends_trace_c_out_and_lie_flat_on_c_in() {
        // A slanted C_in under the bump: nearest feet skip C_in vertices, which get vertices
        // of their own.
        let mut part = bump();
        for (i, p) in part.c_in.iter_mut().enumerate() {
            p.y = -0.3 * (i as f64 - 10.0).abs();
        }
        // C_out starts and ends where C_in does (v_I0, v_I1).
        part.c_out[0] = part.c_in[0];
        let last = part.c_out.len() - 1;
        part.c_out[last] = part.c_in[part.c_in.len() - 1];
        let paths = depth(&part, None).expect("depth paths");
        let area = |t: f64, chain: &[Point]| {
            let mut ring = chain.to_vec();
            ring.extend(paths.section_at(t).iter().rev().skip(1));
            crate::geometry::polygon::signed_area(&ring).abs()
        };
        assert!(area(1.0, &part.c_out) < 1e-9, "{}", area(1.0, &part.c_out));
        assert!(area(0.0, &part.c_in) < 1e-9, "{}", area(0.0, &part.c_in));
        assert!(paths.moving() > part.c_out.len() - 2);
    }
}
