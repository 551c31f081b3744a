//! Shortest paths inside a simple polygon: earcut triangulation and the funnel algorithm.
//!
//! The shortest path between two vertices of a simple polygon runs through the unique chain of
//! triangles ("sleeve") between them; the funnel algorithm (Lee and Preparata 1984, in the
//! deque form that takes each portal point in and out once) pulls it taut through the sleeve's
//! portals.

use super::polygon::{cross, signed_area};
use super::Point;
use std::collections::{BinaryHeap, VecDeque};

mod delaunay;
mod descent;
mod fast_marching;
mod funnel;
mod pieces;
#[cfg(test)]
mod tests;
mod tree;

use delaunay::delaunay_flips;
use funnel::{string_pull, tangent};

const NONE: usize = usize::MAX;
/// The source of a shortest-path tree, as a vertex id.
const SOURCE: usize = usize::MAX - 1;

/// Why two triangles have no sleeve.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum NoSleeve {
    /// The chain between them is longer than allowed.
    TooLong,
    /// They are in separate pieces of the triangulation (a ring that pinches).
    Apart,
}
use NoSleeve::{Apart, TooLong};

/// A triangulated simple polygon.
#[derive(Clone, Debug)]
pub(crate) struct Triangulation {
    pts: Vec<Point>,
    /// Triangles as vertex indices, counter-clockwise (positive [`cross`]).
    tris: Vec<[usize; 3]>,
    /// `nbr[t][e]`: the triangle across edge `e` (from corner `e` to `e + 1`), or [`NONE`].
    nbr: Vec<[usize; 3]>,
    /// Triangles around each vertex (empty for vertices earcut dropped as collinear).
    around: Vec<Vec<usize>>,
    /// The dual tree rooted once: each triangle's parent ([`NONE`] at a root) and depth, so
    /// that a sleeve costs its own length, not a search of the whole triangulation.
    parent: Vec<usize>,
    depth: Vec<u32>,
    /// Each triangle's piece of the triangulation: the root of its dual tree (a ring that
    /// touches itself triangulates as pieces that share a point).
    piece: Vec<usize>,
    /// The triangles' boxes for [`Self::locate`], built at its first call.
    boxes: std::sync::OnceLock<Boxes>,
    /// Where pieces of the triangulation meet, built at the first path between two
    /// ([`Self::meeting_point`]).
    meets: std::sync::OnceLock<Meets>,
}

/// Where the pieces of a triangulation meet (a ring that touches itself), for paths from one
/// to another: the points where two pieces or more meet, each with a triangle round it in
/// each piece there.
type Meets = Vec<Meeting>;

/// A point of the ring and, for each piece with a triangle round it, one such triangle
/// (triangle, piece).
type Meeting = (Point, Vec<(usize, usize)>);

/// Twice the area below which a triangle counts as flat (its barycentric coordinates are not
/// worked out from it).
const FLAT: f64 = 1e-300;

/// The triangles' boxes (grown a little) in an R-tree, for [`Triangulation::locate`].
#[derive(Clone, Debug)]
struct Boxes {
    tree:
        rstar::RTree<rstar::primitives::GeomWithData<rstar::primitives::Rectangle<[f64; 2]>, u32>>,
    /// The flat triangles, tried wherever the point is.
    flat: Vec<u32>,
}

impl Boxes {
    /// Barycentric coordinates of at least −ε keep a point within its triangle scaled by
    /// 1 + 3ε about its centroid, so boxes grown by 10⁻⁵ of their size hold every triangle
    /// that [`Triangulation::locate`] can accept, rounding included.
    const GROW: f64 = 1e-5;

    fn new(pts: &[Point], tris: &[[usize; 3]]) -> Boxes {
        let boxes = tris
            .iter()
            .enumerate()
            .map(|(t, tri)| {
                let [a, b, c] = tri.map(|v| pts[v]);
                let (x0, x1) = (a.x.min(b.x).min(c.x), a.x.max(b.x).max(c.x));
                let (y0, y1) = (a.y.min(b.y).min(c.y), a.y.max(b.y).max(c.y));
                let g = Self::GROW * (x1 - x0).max(y1 - y0);
                let r =
                    rstar::primitives::Rectangle::from_corners([x0 - g, y0 - g], [x1 + g, y1 + g]);
                rstar::primitives::GeomWithData::new(r, t as u32)
            })
            .collect();
        let flat = (0..tris.len() as u32)
            .filter(|&t| {
                let [a, b, c] = tris[t as usize].map(|v| pts[v]);
                let area = cross(a, b, c);
                area.is_nan() || area < FLAT
            })
            .collect();
        Boxes {
            tree: rstar::RTree::bulk_load(boxes),
            flat,
        }
    }
}

impl Triangulation {
    /// Triangulates a simple ring; `None` when the triangulation does not cover the polygon.
    pub(crate) fn new(ring: &[Point]) -> Option<Triangulation> {
        Self::new_within(ring, 1e-6)
    }

    /// [`Self::new`], accepting triangles whose areas add up to the ring's within `rel` of
    /// it (earcut can leave a sliver over a slit that a ring runs both ways).
    pub(crate) fn new_within(ring: &[Point], rel: f64) -> Option<Triangulation> {
        if ring.len() < 3 {
            return None;
        }
        let mut idx: Vec<u32> = Vec::new();
        earcut::Earcut::new().earcut(ring.iter().map(|p| [p.x, p.y]), &[] as &[u32], &mut idx);
        let tris: Vec<[usize; 3]> = idx
            .chunks_exact(3)
            .map(|c| [c[0] as usize, c[1] as usize, c[2] as usize])
            .collect();
        Self::from_triangles(ring, tris, rel)
    }

    /// The triangulation of `ring` from its triangles (ring indices, either orientation);
    /// `None` unless their areas add up to the ring's within `rel` of it.
    fn from_triangles(
        ring: &[Point],
        mut tris: Vec<[usize; 3]>,
        rel: f64,
    ) -> Option<Triangulation> {
        let mut area = 0.0;
        for t in tris.iter_mut() {
            let a = cross(ring[t[0]], ring[t[1]], ring[t[2]]);
            if a < 0.0 {
                t.swap(1, 2);
            }
            area += a.abs() * 0.5;
        }
        let want = signed_area(ring).abs();
        if tris.is_empty() || (area - want).abs() > rel * want.max(1e-12) {
            return None;
        }
        let mut edges =
            rustc_hash::FxHashMap::with_capacity_and_hasher(tris.len() * 3, Default::default());
        let mut nbr = vec![[NONE; 3]; tris.len()];
        for (ti, t) in tris.iter().enumerate() {
            for e in 0..3 {
                let (a, b) = (t[e], t[(e + 1) % 3]);
                if let Some((tj, ej)) = edges.remove(&(b, a)) {
                    nbr[ti][e] = tj;
                    let n: &mut [usize; 3] = &mut nbr[tj];
                    n[ej] = ti;
                } else {
                    edges.insert((a, b), (ti, e));
                }
            }
        }
        delaunay_flips(ring, &mut tris, &mut nbr);
        let mut around = vec![Vec::new(); ring.len()];
        for (ti, t) in tris.iter().enumerate() {
            for &v in t {
                around[v].push(ti);
            }
        }
        let (parent, depth, piece) = dual_tree(&nbr);
        Some(Triangulation {
            pts: ring.to_vec(),
            tris,
            nbr,
            around,
            parent,
            depth,
            piece,
            boxes: std::sync::OnceLock::new(),
            meets: std::sync::OnceLock::new(),
        })
    }

    /// The shortest path inside the polygon from vertex `a` to vertex `b`, both included.
    pub(crate) fn shortest_path(&self, a: usize, b: usize) -> Option<Vec<Point>> {
        let mut unlimited = usize::MAX;
        self.shortest_path_within(a, b, &mut unlimited)
    }

    /// [`Self::shortest_path`], if its sleeve has at most `budget` triangles; the sleeve's
    /// length is taken off the budget. `None` with the budget set to 0 once it would run out,
    /// `None` with the budget kept if the two vertices are not joined.
    pub(crate) fn shortest_path_within(
        &self,
        a: usize,
        b: usize,
        budget: &mut usize,
    ) -> Option<Vec<Point>> {
        if a == b {
            return Some(vec![self.pts[a]]);
        }
        let (a_in, pre) = self.anchor(a, b)?;
        let (b_in, post) = self.anchor(b, a)?;
        let mut path = vec![self.pts[a]];
        if a_in != a {
            path.extend(pre);
        }
        let core = self.funnel(a_in, b_in, budget)?;
        path.extend(core.into_iter().skip(1));
        if b_in != b {
            path.extend(post.into_iter().rev().skip(1));
            path.push(self.pts[b]);
        }
        path.dedup();
        Some(path)
    }

    /// What [`Self::shortest_path_within`] would take off `budget`, and whether it would find
    /// a path (`Some`), without building the path: the sleeve is walked, not pulled taut, which
    /// costs a small part as much. A caller with many paths to build learns this way whether
    /// they fit the budget before building any.
    pub(crate) fn sleeve_cost_within(&self, a: usize, b: usize, budget: &mut usize) -> Option<()> {
        if a == b {
            return Some(());
        }
        let (a_in, _) = self.anchor(a, b)?;
        let (b_in, _) = self.anchor(b, a)?;
        let len = match self.trimmed_sleeve_len(a_in, b_in, *budget) {
            Ok(Some(len)) => len,
            Ok(None) => self.trimmed_sleeve(a_in, b_in, &mut budget.clone())?.len(),
            Err(Apart) => return None,
            Err(TooLong) => {
                *budget = 0;
                return None;
            }
        };
        *budget -= len.min(*budget);
        Some(())
    }

    /// The length of [`Self::trimmed_sleeve`], counted along the walk without building the
    /// sleeve. The triangles round a vertex are one run of the sleeve, which starts in `a`'s
    /// run and ends in `b`'s; `Ok(None)` where the walk finds them otherwise (a ring that
    /// touches itself), for the caller to build the sleeve instead.
    fn trimmed_sleeve_len(
        &self,
        a: usize,
        b: usize,
        limit: usize,
    ) -> Result<Option<usize>, NoSleeve> {
        let has = |t: usize, v: usize| self.tris[t].contains(&v);
        let (mut x, mut y) = (self.around[a][0], self.around[b][0]);
        // Triangles walked from either end (both count the meeting triangle once at the end),
        // and for each vertex the triangles round it and the extreme places they were seen.
        let (mut up, mut down) = (1usize, 1usize);
        let (mut count_a, mut count_b) = (usize::from(has(x, a)), usize::from(has(x, b)));
        let mut last_a_up = 0;
        let mut first_b_up = has(x, b).then_some(0);
        let mut first_a_down = None;
        let mut last_b_down = 0;
        if x != y {
            count_a += usize::from(has(y, a));
            count_b += usize::from(has(y, b));
            first_a_down = has(y, a).then_some(0);
        }
        while x != y {
            if up + down > limit.saturating_add(2) {
                return Err(TooLong);
            }
            if self.depth[x] >= self.depth[y] {
                x = self.parent[x];
                if x == NONE {
                    return Err(Apart);
                }
                if x == y {
                    // The meeting triangle, already counted from the other end.
                    up += 1;
                    break;
                }
                if has(x, a) {
                    last_a_up = up;
                    count_a += 1;
                }
                if has(x, b) {
                    first_b_up.get_or_insert(up);
                    count_b += 1;
                }
                up += 1;
            } else {
                y = self.parent[y];
                if y == NONE {
                    return Err(Apart);
                }
                if y == x {
                    down += 1;
                    break;
                }
                if has(y, a) {
                    first_a_down.get_or_insert(down);
                    count_a += 1;
                }
                if has(y, b) {
                    last_b_down = down;
                    count_b += 1;
                }
                down += 1;
            }
        }
        // The sleeve is the `up` walk, meeting triangle last, then the `down` walk reversed.
        let total = up + down - 1;
        let from_end = |j: usize| total - 1 - j;
        let first = first_a_down.map_or(last_a_up, |j| last_a_up.max(from_end(j)));
        let b_from = first_b_up.map_or(from_end(last_b_down), |i| i.min(from_end(last_b_down)));
        if count_a != first + 1 || count_b != total - b_from {
            return Ok(None);
        }
        Ok(Some(b_from.max(first) - first + 1))
    }

    /// A triangulated vertex to start from: `v` itself, or (for a vertex earcut dropped) the
    /// nearest triangulated neighbour along the ring, towards `other`, with the points passed.
    fn anchor(&self, v: usize, other: usize) -> Option<(usize, Vec<Point>)> {
        if !self.around[v].is_empty() {
            return Some((v, Vec::new()));
        }
        let n = self.pts.len();
        let fwd = (other + n - v) % n <= n / 2;
        let mut i = v;
        let mut passed = Vec::new();
        for _ in 0..n {
            i = if fwd { (i + 1) % n } else { (i + n - 1) % n };
            passed.push(self.pts[i]);
            if !self.around[i].is_empty() {
                return Some((i, passed));
            }
        }
        None
    }

    /// Funnel algorithm between two triangulated vertices.
    fn funnel(&self, a: usize, b: usize, budget: &mut usize) -> Option<Vec<Point>> {
        let sleeve = self.trimmed_sleeve(a, b, budget)?;
        self.pull(self.pts[a], self.pts[b], &sleeve)
    }

    /// The sleeve from the last triangle round vertex `a` to the first round `b`, its length
    /// taken off `budget` (see [`Self::shortest_path_within`]).
    fn trimmed_sleeve(&self, a: usize, b: usize, budget: &mut usize) -> Option<Vec<usize>> {
        let mut sleeve = match self.tree_sleeve(self.around[a][0], self.around[b][0], *budget) {
            Ok(sleeve) => sleeve,
            Err(Apart) => return None,
            Err(TooLong) => {
                *budget = 0;
                return None;
            }
        };
        // Start at the last triangle round `a` and end at the first round `b`.
        self.start_at_last_round(&mut sleeve, a);
        let last = sleeve
            .iter()
            .position(|&t| self.tris[t].contains(&b))
            .unwrap_or(sleeve.len() - 1);
        sleeve.truncate(last + 1);
        *budget -= sleeve.len().min(*budget);
        Some(sleeve)
    }

    /// The triangles from `s` to `t` along the dual tree (the triangles of a simple polygon
    /// form a tree: one chain joins any two), if there are at most `limit` + 1 of them.
    fn tree_sleeve(&self, s: usize, t: usize, limit: usize) -> Result<Vec<usize>, NoSleeve> {
        let (mut a, mut b) = (s, t);
        let (mut up, mut down) = (vec![a], vec![b]);
        while a != b {
            if up.len() + down.len() > limit.saturating_add(2) {
                return Err(TooLong);
            }
            let (end, side) = if self.depth[a] >= self.depth[b] {
                (&mut a, &mut up)
            } else {
                (&mut b, &mut down)
            };
            *end = self.parent[*end];
            if *end == NONE {
                return Err(Apart);
            }
            side.push(*end);
        }
        // `a == b` is the meeting triangle, last of both lists.
        down.pop();
        up.extend(down.into_iter().rev());
        Ok(up)
    }

    /// String-pulls from `p` in the sleeve's first triangle to `q` in its last.
    fn pull(&self, p: Point, q: Point, sleeve: &[usize]) -> Option<Vec<Point>> {
        let mut portals: Vec<(Point, Point)> = vec![(p, p)];
        for w in sleeve.windows(2) {
            let t = self.tris[w[0]];
            let e = (0..3).find(|&e| self.nbr[w[0]][e] == w[1])?;
            // Leaving a counter-clockwise triangle through edge t[e] → t[e+1]: t[e] is on the
            // right, t[e+1] on the left.
            portals.push((self.pts[t[(e + 1) % 3]], self.pts[t[e]]));
        }
        portals.push((q, q));
        Some(string_pull(&portals))
    }

    /// The number of triangles: the longest a sleeve can be.
    pub(crate) fn triangle_count(&self) -> usize {
        self.tris.len()
    }

    /// The triangles, as their corner points (counter-clockwise).
    pub(crate) fn triangles(&self) -> impl Iterator<Item = [Point; 3]> + '_ {
        self.tris.iter().map(|t| t.map(|v| self.pts[v]))
    }

    /// The triangle that contains `p` (its boundary included, within rounding), if any.
    ///
    /// Of the triangles whose barycentric coordinates of `p` are all at least −10⁻⁶, the one
    /// whose smallest is largest (the first on a tie). Only the triangles whose boxes hold `p`,
    /// and those too flat for their coordinates to mean anything, are tried.
    pub(crate) fn locate(&self, p: Point) -> Option<usize> {
        let boxes = self.boxes.get_or_init(|| Boxes::new(&self.pts, &self.tris));
        let near = boxes.tree.locate_all_at_point(&[p.x, p.y]).map(|g| g.data);
        self.most_inside(
            p,
            near.chain(boxes.flat.iter().copied()).map(|t| t as usize),
        )
    }

    /// [`Self::locate`] among the triangles `candidates`.
    fn most_inside(&self, p: Point, candidates: impl Iterator<Item = usize>) -> Option<usize> {
        let mut best: Option<(f64, usize)> = None;
        for i in candidates {
            let [a, b, c] = self.tris[i].map(|v| self.pts[v]);
            let area = cross(a, b, c).max(FLAT);
            let w = cross(a, b, p).min(cross(b, c, p)).min(cross(c, a, p)) / area;
            if w >= -1e-6 && best.is_none_or(|(bw, bi)| w > bw || (w == bw && i < bi)) {
                best = Some((w, i));
            }
        }
        best.map(|(_, i)| i)
    }

    /// The shortest path inside the polygon between two points in it.
    pub(crate) fn shortest_path_between(&self, p: Point, q: Point) -> Option<Vec<Point>> {
        self.path_from_triangle(self.locate(p)?, p, q)
    }

    /// The shortest path inside the polygon from vertex `v` to a point `q` in it. Unlike
    /// [`Self::shortest_path_between`] with the vertex's position, it leaves the vertex by the
    /// triangles round it: where the ring passes one point twice (the two sides of a slit),
    /// each pass starts on its own side instead of on whichever side locating the point finds.
    ///
    /// Where the ring touches itself, the triangulation is in pieces that meet at points:
    /// from a piece to another the path goes through the points where they meet, by way of
    /// other pieces where the two do not meet ([`Self::hops`]).
    pub(crate) fn shortest_path_from_vertex(&self, v: usize, q: Point) -> Option<Vec<Point>> {
        let tq = self.locate(q)?;
        let (v_in, pre) = self.anchor(v, v)?;
        let from = self.around[v_in][0];
        let mut path = vec![self.pts[v]];
        path.extend(pre);
        path.extend(self.pull_across(from, self.pts[v_in], tq, q, Some(v_in))?);
        path.dedup();
        Some(path)
    }

    /// The shortest path inside the polygon from `p`, a point on the ring's edge from vertex
    /// `v` to the next, to a point `q` in it: it leaves by the triangle on that edge, so a
    /// point on one side of a slit starts on its own side (see
    /// [`Self::shortest_path_from_vertex`]). Where the edge is no triangle's (earcut dropped a
    /// corner of it), as [`Self::shortest_path_between`].
    pub(crate) fn shortest_path_from_edge(
        &self,
        v: usize,
        p: Point,
        q: Point,
    ) -> Option<Vec<Point>> {
        let w = (v + 1) % self.pts.len();
        let Some(&tp) = self.around[v].iter().find(|&&t| self.tris[t].contains(&w)) else {
            return self.shortest_path_between(p, q);
        };
        self.path_from_triangle(tp, p, q)
    }

    /// The shortest path inside the polygon from `p`, in triangle `tp`, to a point `q` in it.
    fn path_from_triangle(&self, tp: usize, p: Point, q: Point) -> Option<Vec<Point>> {
        let tq = self.locate(q)?;
        let mut path = self.pull_across(tp, p, tq, q, None)?;
        path.dedup();
        Some(path)
    }

    /// The shortest path from `p` in triangle `from` to `q` in triangle `to`, through the
    /// points where pieces meet when the two are in different pieces ([`Self::hops`]); its
    /// first sleeve starts at the last triangle round vertex `round`, when given.
    fn pull_across(
        &self,
        from: usize,
        p: Point,
        to: usize,
        q: Point,
        round: Option<usize>,
    ) -> Option<Vec<Point>> {
        let start = |mut sleeve: Vec<usize>| {
            if let Some(v) = round {
                self.start_at_last_round(&mut sleeve, v);
            }
            sleeve
        };
        match self.tree_sleeve(from, to, usize::MAX) {
            Ok(sleeve) => self.pull(p, q, &start(sleeve)),
            Err(Apart) => {
                let hops = self.hops(from, to, p, q)?;
                let (first, t_here, _) = hops[0];
                let sleeve = start(self.tree_sleeve(from, t_here, usize::MAX).ok()?);
                let mut path = self.pull(p, first, &sleeve)?;
                for w in hops.windows(2) {
                    let sleeve = self.tree_sleeve(w[0].2, w[1].1, usize::MAX).ok()?;
                    path.extend(self.pull(w[0].0, w[1].0, &sleeve)?);
                }
                let (last, _, t_there) = hops[hops.len() - 1];
                let sleeve = self.tree_sleeve(t_there, to, usize::MAX).ok()?;
                path.extend(self.pull(last, q, &sleeve)?);
                Some(path)
            }
            Err(TooLong) => None,
        }
    }

    /// Drops the triangles of `sleeve` before the last one round vertex `v`.
    fn start_at_last_round(&self, sleeve: &mut Vec<usize>, v: usize) {
        let first = sleeve
            .iter()
            .rposition(|&t| self.tris[t].contains(&v))
            .unwrap_or(0);
        sleeve.drain(..first);
    }

    /// The triangles with a corner at vertex `v`, as their corner points.
    pub(crate) fn triangles_at(&self, v: usize) -> impl Iterator<Item = [Point; 3]> + '_ {
        self.around[v]
            .iter()
            .map(|&t| self.tris[t].map(|w| self.pts[w]))
    }

    /// The boundary edges of the triangulation, as pairs of ring indices in the triangles'
    /// (counter-clockwise) order. An edge may span ring vertices earcut dropped as collinear.
    pub(crate) fn boundary_edges(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        self.tris.iter().zip(&self.nbr).flat_map(|(t, n)| {
            (0..3)
                .filter(move |&e| n[e] == NONE)
                .map(move |e| (t[e], t[(e + 1) % 3]))
        })
    }

    /// The zero line of `f` (given at every ring vertex, linear on each triangle), traced
    /// from the boundary edge `(a, b)` across the triangles to the boundary edge where it
    /// leaves. `f(a)` and `f(b)` must lie on either side of zero (zero counts as negative).
    /// Returns the line's points, the first on `(a, b)`, the last on the exit edge, and that
    /// edge in the triangles' order. Each point keeps at least 2 % of its edge from either
    /// end, so no point of the line is a vertex of the polygon.
    pub(crate) fn zero_line(
        &self,
        f: &[f64],
        a: usize,
        b: usize,
    ) -> Option<(Vec<Point>, (usize, usize))> {
        let pos = |v: usize| f[v] > 0.0;
        if pos(a) == pos(b) {
            return None;
        }
        let at = |u: usize, v: usize| {
            let s = (f[u] / (f[u] - f[v])).clamp(0.02, 0.98);
            self.pts[u].lerp(self.pts[v], s)
        };
        let (mut t, mut e) = self.tris.iter().enumerate().find_map(|(ti, tri)| {
            (0..3)
                .find(|&e| self.nbr[ti][e] == NONE && tri[e] == a && tri[(e + 1) % 3] == b)
                .map(|e| (ti, e))
        })?;
        let mut line = vec![at(a, b)];
        for _ in 0..=self.tris.len() {
            let tri = self.tris[t];
            let out = (1..3).map(|k| (e + k) % 3).find(|&k| {
                let (u, v) = (tri[k], tri[(k + 1) % 3]);
                pos(u) != pos(v)
            })?;
            let (u, v) = (tri[out], tri[(out + 1) % 3]);
            line.push(at(u, v));
            let next = self.nbr[t][out];
            if next == NONE {
                return Some((line, (u, v)));
            }
            e = (0..3).find(|&k| {
                let nt = self.tris[next];
                nt[k] == v && nt[(k + 1) % 3] == u
            })?;
            t = next;
        }
        None
    }
}

/// Parents, depths and roots of the dual graph's breadth-first trees, one per connected
/// component.
fn dual_tree(nbr: &[[usize; 3]]) -> DualTree {
    let mut parent = vec![NONE; nbr.len()];
    let mut depth = vec![u32::MAX; nbr.len()];
    let mut piece = vec![NONE; nbr.len()];
    let mut queue = VecDeque::new();
    for root in 0..nbr.len() {
        if depth[root] != u32::MAX {
            continue;
        }
        depth[root] = 0;
        piece[root] = root;
        queue.push_back(root);
        while let Some(t) = queue.pop_front() {
            for &u in &nbr[t] {
                if u != NONE && depth[u] == u32::MAX {
                    depth[u] = depth[t] + 1;
                    parent[u] = t;
                    piece[u] = root;
                    queue.push_back(u);
                }
            }
        }
    }
    (parent, depth, piece)
}

/// A dual tree: each triangle's parent, depth and root (one root for each piece).
type DualTree = (Vec<usize>, Vec<u32>, Vec<usize>);
