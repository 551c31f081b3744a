//! Shortest paths inside a simple polygon: earcut triangulation and the funnel algorithm.
//!
//! The shortest path between two vertices of a simple polygon runs through the unique chain of
//! triangles ("sleeve") between them; the funnel algorithm (Lee and Preparata 1984, in the
//! deque form that takes each portal point in and out once) pulls it taut through the sleeve's
//! portals.

use super::polygon::{cross, signed_area};
use super::Point;
use std::collections::{BinaryHeap, VecDeque};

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
pub struct Triangulation {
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
    /// The triangles' boxes for [`Self::locate`], built at its first call.
    boxes: std::sync::OnceLock<Boxes>,
}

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
    pub fn new(ring: &[Point]) -> Option<Triangulation> {
        if ring.len() < 3 {
            return None;
        }
        let mut idx: Vec<u32> = Vec::new();
        earcut::Earcut::new().earcut(ring.iter().map(|p| [p.x, p.y]), &[] as &[u32], &mut idx);
        let mut tris: Vec<[usize; 3]> = idx
            .chunks_exact(3)
            .map(|c| [c[0] as usize, c[1] as usize, c[2] as usize])
            .collect();
        let mut area = 0.0;
        for t in tris.iter_mut() {
            let a = cross(ring[t[0]], ring[t[1]], ring[t[2]]);
            if a < 0.0 {
                t.swap(1, 2);
            }
            area += a.abs() * 0.5;
        }
        let want = signed_area(ring).abs();
        if tris.is_empty() || (area - want).abs() > 1e-6 * want.max(1e-12) {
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
        let (parent, depth) = dual_tree(&nbr);
        Some(Triangulation {
            pts: ring.to_vec(),
            tris,
            nbr,
            around,
            parent,
            depth,
            boxes: std::sync::OnceLock::new(),
        })
    }

    /// The shortest path inside the polygon from vertex `a` to vertex `b`, both included.
    pub fn shortest_path(&self, a: usize, b: usize) -> Option<Vec<Point>> {
        let mut unlimited = usize::MAX;
        self.shortest_path_within(a, b, &mut unlimited)
    }

    /// [`Self::shortest_path`], if its sleeve has at most `budget` triangles; the sleeve's
    /// length is taken off the budget. `None` with the budget set to 0 once it would run out,
    /// `None` with the budget kept if the two vertices are not joined.
    pub fn shortest_path_within(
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
    pub fn sleeve_cost_within(&self, a: usize, b: usize, budget: &mut usize) -> Option<()> {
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
        let first = sleeve
            .iter()
            .rposition(|&t| self.tris[t].contains(&a))
            .unwrap_or(0);
        sleeve.drain(..first);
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

    /// The shortest path inside the polygon from `p`, a point in triangle `tp` (see
    /// [`Self::locate`]), to vertex `v`. Unlike [`Self::shortest_path_between`] with the
    /// vertex's position, it arrives at this vertex by the triangles round it: where the ring
    /// passes one point twice (the two sides of a slit), each pass is reached from its own side.
    pub fn shortest_path_to_vertex(&self, p: Point, tp: usize, v: usize) -> Option<Vec<Point>> {
        let (v_in, post) = self.anchor(v, v)?;
        let mut sleeve = self
            .tree_sleeve(tp, self.around[v_in][0], usize::MAX)
            .ok()?;
        let last = sleeve
            .iter()
            .position(|&t| self.tris[t].contains(&v_in))
            .unwrap_or(sleeve.len() - 1);
        sleeve.truncate(last + 1);
        let mut path = self.pull(p, self.pts[v_in], &sleeve)?;
        if v_in != v {
            path.extend(post.into_iter().rev().skip(1));
            path.push(self.pts[v]);
        }
        path.dedup();
        Some(path)
    }

    /// The shortest paths inside the polygon from `p`, a point in triangle `tp` (see
    /// [`Self::locate`]), to every vertex, each arriving by the vertex's own triangles (as
    /// [`Self::shortest_path_to_vertex`]); `None` for a vertex in another piece of a ring that
    /// pinches.
    ///
    /// One depth-first walk of the dual tree from `tp` carries the funnel of Lee and Preparata
    /// (1984) through every triangle: the third corner of each is joined to the funnel vertex
    /// it sees past (found by bisection), and the funnel splits in two there for the two edges
    /// beyond. The funnel lives in one array, and each split writes one entry that is put back
    /// when its side is done, so the walk costs O(n log n) for all vertices together, not a
    /// sleeve per vertex.
    pub fn shortest_paths_from(&self, p: Point, tp: usize) -> Vec<Option<Vec<Point>>> {
        let parent = self.shortest_path_tree(p, tp);
        let at = |id: usize| if id == SOURCE { p } else { self.pts[id] };
        let walk = |v: usize| -> Option<Vec<Point>> {
            let mut path = vec![self.pts[v]];
            let mut i = v;
            for _ in 0..=self.pts.len() {
                let up = parent[i];
                if up == NONE {
                    return None;
                }
                path.push(at(up));
                if up == SOURCE {
                    path.reverse();
                    path.dedup();
                    return Some(path);
                }
                i = up;
            }
            None
        };
        (0..self.pts.len())
            .map(|v| {
                let (v_in, post) = self.anchor(v, v)?;
                let mut path = walk(v_in)?;
                if v_in != v {
                    path.extend(post.into_iter().rev().skip(1));
                    path.push(self.pts[v]);
                    path.dedup();
                }
                Some(path)
            })
            .collect()
    }

    /// Each vertex's predecessor on its shortest path from `p` in triangle `tp`: a vertex,
    /// [`SOURCE`] for `p` itself, or [`NONE`] where unreached.
    fn shortest_path_tree(&self, p: Point, tp: usize) -> Vec<usize> {
        /// A step of the walk. The funnel is F[lo..=hi]: its left end (of the portal it
        /// crosses) at lo, its right end at hi, its apex at `apex`.
        enum Task {
            Enter {
                tri: usize,
                lo: usize,
                apex: usize,
                hi: usize,
            },
            /// Write vertex `id` at F[at], then enter.
            Write {
                at: usize,
                id: usize,
                tri: usize,
                lo: usize,
                apex: usize,
                hi: usize,
            },
            /// Put back F[at].
            Restore { at: usize, old: usize },
        }
        let mut parent = vec![NONE; self.pts.len()];
        let pos = |id: usize| if id == SOURCE { p } else { self.pts[id] };
        // The funnel grows by at most one entry at either end per triangle entered.
        let mid = self.tris.len() + 2;
        let mut f = vec![NONE; 2 * mid + 3];
        let t0 = self.tris[tp];
        for &v in &t0 {
            parent[v] = SOURCE;
        }
        let mut entered = vec![false; self.tris.len()];
        entered[tp] = true;
        for e in 0..3 {
            let first = self.nbr[tp][e];
            if first == NONE {
                continue;
            }
            // Leaving through t[e] → t[e+1]: t[e] is on the right, t[e+1] on the left.
            f[mid - 1] = t0[(e + 1) % 3];
            f[mid] = SOURCE;
            f[mid + 1] = t0[e];
            let mut stack = vec![Task::Enter {
                tri: first,
                lo: mid - 1,
                apex: mid,
                hi: mid + 1,
            }];
            while let Some(task) = stack.pop() {
                match task {
                    Task::Restore { at, old } => f[at] = old,
                    Task::Write {
                        at,
                        id,
                        tri,
                        lo,
                        apex,
                        hi,
                    } => {
                        stack.push(Task::Restore { at, old: f[at] });
                        f[at] = id;
                        stack.push(Task::Enter { tri, lo, apex, hi });
                    }
                    Task::Enter { tri, lo, apex, hi } => {
                        // Each triangle once: the dual graph of a ring that touches itself
                        // need not be a tree.
                        if std::mem::replace(&mut entered[tri], true) {
                            continue;
                        }
                        let (l, r) = (f[lo], f[hi]);
                        let t = self.tris[tri];
                        // Entered through l → r, so the corners run l, r, c.
                        let Some(k) = (0..3).find(|&k| t[k] == l && t[(k + 1) % 3] == r) else {
                            continue;
                        };
                        let c = t[(k + 2) % 3];
                        let at = tangent(&f, lo, apex, hi, self.pts[c], &pos);
                        if parent[c] == NONE {
                            parent[c] = f[at];
                        }
                        // Out through r → c (portal c left, r right), after out through c → l
                        // (portal l left, c right).
                        let (through_rc, through_cl) =
                            (self.nbr[tri][(k + 1) % 3], self.nbr[tri][(k + 2) % 3]);
                        if through_rc != NONE {
                            stack.push(Task::Write {
                                at: at - 1,
                                id: c,
                                tri: through_rc,
                                lo: at - 1,
                                apex: apex.max(at),
                                hi,
                            });
                        }
                        if through_cl != NONE {
                            stack.push(Task::Write {
                                at: at + 1,
                                id: c,
                                tri: through_cl,
                                lo,
                                apex: apex.min(at),
                                hi: at + 1,
                            });
                        }
                    }
                }
            }
        }
        parent
    }

    /// The number of triangles: the longest a sleeve can be.
    pub fn triangle_count(&self) -> usize {
        self.tris.len()
    }

    /// The triangles, as their corner points (counter-clockwise).
    pub fn triangles(&self) -> impl Iterator<Item = [Point; 3]> + '_ {
        self.tris.iter().map(|t| t.map(|v| self.pts[v]))
    }

    /// The triangle that contains `p` (its boundary included, within rounding), if any.
    ///
    /// Of the triangles whose barycentric coordinates of `p` are all at least −10⁻⁶, the one
    /// whose smallest is largest (the first on a tie). Only the triangles whose boxes hold `p`,
    /// and those too flat for their coordinates to mean anything, are tried.
    pub fn locate(&self, p: Point) -> Option<usize> {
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
    pub fn shortest_path_between(&self, p: Point, q: Point) -> Option<Vec<Point>> {
        let (tp, tq) = (self.locate(p)?, self.locate(q)?);
        let sleeve = self.tree_sleeve(tp, tq, usize::MAX).ok()?;
        let mut path = self.pull(p, q, &sleeve)?;
        path.dedup();
        Some(path)
    }

    /// The triangles with a corner at vertex `v`, as their corner points.
    pub fn triangles_at(&self, v: usize) -> impl Iterator<Item = [Point; 3]> + '_ {
        self.around[v]
            .iter()
            .map(|&t| self.tris[t].map(|w| self.pts[w]))
    }

    /// The boundary edges of the triangulation, as pairs of ring indices in the triangles'
    /// (counter-clockwise) order. An edge may span ring vertices earcut dropped as collinear.
    pub fn boundary_edges(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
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
    pub fn zero_line(&self, f: &[f64], a: usize, b: usize) -> Option<(Vec<Point>, (usize, usize))> {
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

    /// Distances inside the polygon from vertex `src` to every vertex: an upper bound of the
    /// geodesic distance, exact where the straight line is visible (see [`Self::distances_from`]).
    pub fn distances(&self, src: usize) -> Vec<f64> {
        self.distances_from(&[src])
    }

    /// Like [`Self::distances`], from the nearest of several sources.
    ///
    /// A Dijkstra over vertices whose updates also go across triangles (the fast-marching
    /// update of Kimmel and Sethian): where a straight line from the wave's virtual source
    /// crosses a triangle's edge, the distance is that straight line, so thin triangles do not
    /// force the distance to zigzag along their edges.
    pub fn distances_from(&self, sources: &[usize]) -> Vec<f64> {
        let n = self.pts.len();
        let mut dist = vec![f64::INFINITY; n];
        let mut done = vec![false; n];
        let mut heap = BinaryHeap::new();
        for &src in sources {
            dist[src] = 0.0;
            heap.push(Node(0.0, src));
        }
        while let Some(Node(d, v)) = heap.pop() {
            if done[v] || d > dist[v] {
                continue;
            }
            done[v] = true;
            let relax = |w: usize, nd: f64, heap: &mut BinaryHeap<Node>, dist: &mut Vec<f64>| {
                if nd < dist[w] {
                    dist[w] = nd;
                    heap.push(Node(nd, w));
                }
            };
            if self.around[v].is_empty() {
                // A vertex earcut dropped as collinear hangs on its ring neighbours.
                for w in [(v + n - 1) % n, (v + 1) % n] {
                    relax(
                        w,
                        d + self.pts[v].distance(self.pts[w]),
                        &mut heap,
                        &mut dist,
                    );
                }
                continue;
            }
            for &t in &self.around[v] {
                let tri = self.tris[t];
                let k = (0..3).find(|&k| tri[k] == v).unwrap_or(0);
                let (x, y) = (tri[(k + 1) % 3], tri[(k + 2) % 3]);
                for (a, b) in [(x, y), (y, x)] {
                    let mut nd = d + self.pts[v].distance(self.pts[b]);
                    if done[a] {
                        nd = nd.min(across(self.pts[v], d, self.pts[a], dist[a], self.pts[b]));
                    }
                    relax(b, nd, &mut heap, &mut dist);
                }
            }
            // Dropped neighbours on the ring get their distance from here too.
            for w in [(v + n - 1) % n, (v + 1) % n] {
                if self.around[w].is_empty() {
                    relax(
                        w,
                        d + self.pts[v].distance(self.pts[w]),
                        &mut heap,
                        &mut dist,
                    );
                }
            }
        }
        dist
    }
}

/// Parents and depths of the dual graph's breadth-first trees, one per connected component.
fn dual_tree(nbr: &[[usize; 3]]) -> (Vec<usize>, Vec<u32>) {
    let mut parent = vec![NONE; nbr.len()];
    let mut depth = vec![u32::MAX; nbr.len()];
    let mut queue = VecDeque::new();
    for root in 0..nbr.len() {
        if depth[root] != u32::MAX {
            continue;
        }
        depth[root] = 0;
        queue.push_back(root);
        while let Some(t) = queue.pop_front() {
            for &u in &nbr[t] {
                if u != NONE && depth[u] == u32::MAX {
                    depth[u] = depth[t] + 1;
                    parent[u] = t;
                    queue.push_back(u);
                }
            }
        }
    }
    (parent, depth)
}

/// The distance at `c` of a front known at `a` (da) and `b` (db), through the edge a–b: the
/// straight line from the virtual source that is da from a and db from b, on the far side of
/// a–b from c, when that line crosses a–b; otherwise along an edge.
fn across(a: Point, da: f64, b: Point, db: f64, c: Point) -> f64 {
    let along = (da + a.distance(c)).min(db + b.distance(c));
    let l = a.distance(b);
    if l == 0.0 {
        return along;
    }
    let ex = (b - a) / l;
    let ey = kurbo::Vec2::new(-ex.y, ex.x);
    // c's side of a–b is taken as positive.
    let (cx, cy) = ((c - a).dot(ex), (c - a).dot(ey).abs());
    let x = (da * da - db * db + l * l) / (2.0 * l);
    let h2 = da * da - x * x;
    if h2 < 0.0 || cy <= 0.0 {
        return along;
    }
    let h = h2.sqrt();
    let x0 = x + (cx - x) * h / (cy + h);
    if (0.0..=l).contains(&x0) {
        ((cx - x).powi(2) + (cy + h).powi(2)).sqrt().min(along)
    } else {
        along
    }
}

/// Whether `d` lies strictly inside the circumcircle of the counter-clockwise triangle (a, b, c).
fn in_circle(a: Point, b: Point, c: Point, d: Point) -> bool {
    let (ax, ay) = (a.x - d.x, a.y - d.y);
    let (bx, by) = (b.x - d.x, b.y - d.y);
    let (cx, cy) = (c.x - d.x, c.y - d.y);
    let det = (ax * ax + ay * ay) * (bx * cy - cx * by) - (bx * bx + by * by) * (ax * cy - cx * ay)
        + (cx * cx + cy * cy) * (ax * by - bx * ay);
    let scale = (ax * ax + ay * ay)
        .max(bx * bx + by * by)
        .max(cx * cx + cy * cy);
    det > 1e-9 * scale * scale
}

/// Lawson's edge flips towards the constrained Delaunay triangulation: earcut's fans of thin
/// triangles make distances along edges zigzag; Delaunay triangles keep them within a few per
/// cent of the geodesic. Boundary edges are never flipped.
fn delaunay_flips(pts: &[Point], tris: &mut [[usize; 3]], nbr: &mut [[usize; 3]]) {
    let mut stack: Vec<(usize, usize)> = (0..tris.len())
        .flat_map(|t| (0..3).map(move |e| (t, e)))
        .collect();
    let mut budget = 20 * tris.len() + 100;
    while let Some((t, e)) = stack.pop() {
        let u = nbr[t][e];
        if u == NONE || budget == 0 {
            continue;
        }
        let [p, q, r] = [tris[t][e], tris[t][(e + 1) % 3], tris[t][(e + 2) % 3]];
        let Some(f) = (0..3).find(|&f| tris[u][f] == q && tris[u][(f + 1) % 3] == p) else {
            continue;
        };
        let s = tris[u][(f + 2) % 3];
        if !in_circle(pts[p], pts[q], pts[r], pts[s]) {
            continue;
        }
        // Only a convex quad can be flipped: p and q on opposite sides of r–s.
        let (cp, cq) = (cross(pts[r], pts[s], pts[p]), cross(pts[r], pts[s], pts[q]));
        if !(cp < 0.0 && cq > 0.0 || cp > 0.0 && cq < 0.0) {
            continue;
        }
        budget -= 1;
        let (a, b) = (nbr[t][(e + 1) % 3], nbr[t][(e + 2) % 3]); // across q–r, r–p
        let (c, d) = (nbr[u][(f + 1) % 3], nbr[u][(f + 2) % 3]); // across p–s, s–q
        tris[t] = [p, s, r];
        nbr[t] = [c, u, b];
        tris[u] = [s, q, r];
        nbr[u] = [d, a, t];
        for (x, old, new) in [(a, t, u), (c, u, t)] {
            if x != NONE {
                for slot in nbr[x].iter_mut().filter(|s| **s == old) {
                    *slot = new;
                }
            }
        }
        stack.extend([(t, 0), (t, 2), (u, 0), (u, 1)]);
    }
}

#[derive(PartialEq)]
struct Node(f64, usize);
impl Eq for Node {}
impl PartialOrd for Node {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Node {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        o.0.total_cmp(&self.0)
    }
}

/// The funnel vertex F[at] that point `c` beyond the funnel's portal is reached through: past
/// the left chain's edges F[j+1] → F[j] that `c` lies left of, or the right chain's edges
/// F[j] → F[j+1] that it lies right of, or else the apex. Along each chain from the apex, the
/// edges `c` lies beyond come first, so each chain is bisected.
fn tangent(
    f: &[usize],
    lo: usize,
    apex: usize,
    hi: usize,
    c: Point,
    pos: &impl Fn(usize) -> Point,
) -> usize {
    let beyond_left = |j: usize| cross(pos(f[j + 1]), pos(f[j]), c) > 0.0;
    let beyond_right = |j: usize| cross(pos(f[j]), pos(f[j + 1]), c) < 0.0;
    if apex > lo && beyond_left(apex - 1) {
        // The first j in lo..apex from which every edge up to the apex is passed.
        let (mut a, mut b) = (lo, apex - 1);
        while a < b {
            let m = (a + b) / 2;
            if beyond_left(m) {
                b = m;
            } else {
                a = m + 1;
            }
        }
        return a;
    }
    if apex < hi && beyond_right(apex) {
        // The last j in apex..hi up to which every edge is passed; c hangs off its far end.
        let (mut a, mut b) = (apex, hi - 1);
        while a < b {
            let m = (a + b).div_ceil(2);
            if beyond_right(m) {
                a = m;
            } else {
                b = m - 1;
            }
        }
        return a + 1;
    }
    apex
}

/// The shortest path through portals given as (left, right); the first and last portals are
/// the degenerate start and end points.
fn string_pull(portals: &[(Point, Point)]) -> Vec<Point> {
    let mut path = vec![portals[0].0];
    // The funnel: its left chain from the tip to the apex, the apex at `apex`, then its right
    // chain from the apex to the tip. A point added to one side first takes off that side's
    // tip edges it lies beyond; once that side is down to the apex, the apex moves along the
    // other side while the point lies beyond that side's first edge, each apex passed a corner
    // of the path. Every point goes in and out of the funnel once: linear in the portals.
    let mut f: VecDeque<Point> = VecDeque::from([portals[0].0]);
    let mut apex = 0usize;
    for &(pl, pr) in &portals[1..] {
        // The right side (a point already its tip, or the apex, changes nothing).
        if f.back() != Some(&pr) {
            while f.len() > apex + 1 && cross(f[f.len() - 2], f[f.len() - 1], pr) >= 0.0 {
                f.pop_back();
            }
            if f.len() == apex + 1 {
                while apex > 0 && cross(f[apex], f[apex - 1], pr) >= 0.0 {
                    path.push(f[apex - 1]);
                    f.pop_back();
                    apex -= 1;
                }
            }
            f.push_back(pr);
        }
        // The left side.
        if f.front() != Some(&pl) {
            while apex > 0 && cross(f[1], f[0], pl) <= 0.0 {
                f.pop_front();
                apex -= 1;
            }
            if apex == 0 {
                while f.len() > 1 && cross(f[0], f[1], pl) <= 0.0 {
                    path.push(f[1]);
                    f.pop_front();
                }
            }
            f.push_front(pl);
            apex += 1;
        }
    }
    let end = portals[portals.len() - 1].0;
    if path.last() != Some(&end) {
        path.push(end);
    }
    path
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::polygon::chain_length;

    /// A U-shaped polygon (counter-clockwise): the way from one arm's tip to the other's must
    /// go round the inner corners (2,1) and (3,1)... here (1,3) and (2,3) in y-up terms.
    fn u_shape() -> Vec<Point> {
        [
            (0.0, 0.0),
            (3.0, 0.0),
            (3.0, 3.0),
            (2.0, 3.0),
            (2.0, 1.0),
            (1.0, 1.0),
            (1.0, 3.0),
            (0.0, 3.0),
        ]
        .iter()
        .map(|&(x, y)| Point::new(x, y))
        .collect()
    }

    /// The simple stupid funnel, which restarts from the apex each time it moves (quadratic in
    /// the worst case): the reference the linear funnel must agree with.
    fn simple_stupid_funnel(portals: &[(Point, Point)]) -> Vec<Point> {
        let mut path = vec![portals[0].0];
        let (mut apex, mut left, mut right) = (portals[0].0, portals[0].0, portals[0].1);
        let (mut li, mut ri) = (0usize, 0usize);
        let mut i = 1;
        while i < portals.len() {
            let (pl, pr) = portals[i];
            // Tighten the right side.
            if cross(apex, right, pr) >= 0.0 {
                if apex == right || cross(apex, left, pr) < 0.0 {
                    right = pr;
                    ri = i;
                } else {
                    path.push(left);
                    apex = left;
                    right = apex;
                    ri = li;
                    i = li + 1;
                    continue;
                }
            }
            // Tighten the left side.
            if cross(apex, left, pl) <= 0.0 {
                if apex == left || cross(apex, right, pl) > 0.0 {
                    left = pl;
                    li = i;
                } else {
                    path.push(right);
                    apex = right;
                    left = apex;
                    li = ri;
                    i = ri + 1;
                    continue;
                }
            }
            i += 1;
        }
        let end = portals[portals.len() - 1].0;
        if path.last() != Some(&end) {
            path.push(end);
        }
        path
    }

    #[test]
    fn the_linear_funnel_finds_the_simple_stupid_funnels_paths() {
        for ring in bendy_shapes() {
            let t = Triangulation::new(&ring).expect("triangulates");
            let n = ring.len();
            let mut bends = 0;
            for a in (0..n).step_by(5) {
                for b in (a + 1..n).step_by(9) {
                    let (a_in, b_in) = (t.around[a][0], t.around[b][0]);
                    let sleeve = t.tree_sleeve(a_in, b_in, usize::MAX).ok().unwrap();
                    let mut portals = vec![(ring[a], ring[a])];
                    for w in sleeve.windows(2) {
                        let tri = t.tris[w[0]];
                        let e = (0..3).find(|&e| t.nbr[w[0]][e] == w[1]).unwrap();
                        portals.push((t.pts[tri[(e + 1) % 3]], t.pts[tri[e]]));
                    }
                    portals.push((ring[b], ring[b]));
                    // (Both as their callers take them: points repeated in a row once.)
                    let (mut got, mut want) =
                        (string_pull(&portals), simple_stupid_funnel(&portals));
                    got.dedup();
                    want.dedup();
                    assert_eq!(got, want, "{a} -> {b}");
                    bends += want.len() - 2;
                }
            }
            // The spiral and the frame bend their paths round many corners.
            assert!(n < 100 || bends > 1000, "only {bends} bends");
        }
    }

    #[test]
    fn locating_by_boxes_finds_what_a_search_of_every_triangle_finds() {
        for ring in bendy_shapes() {
            let t = Triangulation::new(&ring).expect("triangulates");
            let mut points: Vec<Point> = ring.clone();
            for (k, &p) in ring.iter().enumerate() {
                let q = ring[(k + 1) % ring.len()];
                points.extend([p.midpoint(q), p.lerp(q, 1e-9), p.lerp(q, -1e-3)]);
            }
            points.extend(
                t.triangles()
                    .map(|[a, b, c]| ((a.to_vec2() + b.to_vec2() + c.to_vec2()) / 3.0).to_point()),
            );
            // A lattice over the box and beyond it.
            for i in -5..=105 {
                for j in -5..=105 {
                    points.push(Point::new(-20.0 + 2.5 * i as f64, -20.0 + 2.5 * j as f64));
                }
            }
            let mut found = 0;
            for p in points {
                let want = t.most_inside(p, 0..t.tris.len());
                assert_eq!(t.locate(p), want, "{p:?}");
                found += usize::from(want.is_some());
            }
            assert!(found > ring.len(), "only {found} points inside");
        }
    }

    #[test]
    fn path_wraps_round_reflex_corners() {
        let t = Triangulation::new(&u_shape()).unwrap();
        // From the top of the right arm (3,3) to the top of the left arm (0,3).
        let p = t.shortest_path(2, 7).unwrap();
        assert_eq!(p.first(), Some(&Point::new(3.0, 3.0)));
        assert_eq!(p.last(), Some(&Point::new(0.0, 3.0)));
        assert!(
            p.contains(&Point::new(2.0, 1.0)) && p.contains(&Point::new(1.0, 1.0)),
            "{p:?}"
        );
        let expect = 2.0 * (1.0f64 + 4.0).sqrt() + 1.0;
        assert!((chain_length(&p) - expect).abs() < 1e-9);
    }

    #[test]
    fn visible_vertices_are_joined_straight_and_hidden_ones_bend() {
        let t = Triangulation::new(&u_shape()).unwrap();
        assert_eq!(
            t.shortest_path(0, 1).unwrap(),
            vec![Point::new(0.0, 0.0), Point::new(3.0, 0.0)]
        );
        // (0,0) to (3,3) passes under the notch, touching its corner (2,1).
        let p = t.shortest_path(0, 2).unwrap();
        assert_eq!(
            p,
            vec![
                Point::new(0.0, 0.0),
                Point::new(2.0, 1.0),
                Point::new(3.0, 3.0)
            ]
        );
    }

    /// A spiral band (counter-clockwise), `turns` turns of `n` steps each, and a square frame
    /// slit open from its hole to its outline: shapes whose shortest paths bend many times.
    fn bendy_shapes() -> Vec<Vec<Point>> {
        let (turns, n) = (2.5f64, 60usize);
        let steps = (turns * n as f64) as usize;
        let arm = |r0: f64| -> Vec<Point> {
            (0..=steps)
                .map(|i| {
                    let a = i as f64 / n as f64 * std::f64::consts::TAU;
                    let r = r0 + 3.0 * a;
                    Point::new(r * a.cos(), r * a.sin())
                })
                .collect()
        };
        let mut spiral = arm(12.0);
        spiral.extend(arm(6.0).into_iter().rev());
        if signed_area(&spiral) < 0.0 {
            spiral.reverse();
        }
        // The frame's ring: outline, across the slit, the hole backwards, back across.
        let mut frame = Vec::new();
        for i in 0..40 {
            frame.push(Point::new(i as f64 * 5.0, 0.0));
        }
        for i in 0..40 {
            frame.push(Point::new(200.0, i as f64 * 5.0));
        }
        for i in 0..40 {
            frame.push(Point::new(200.0 - i as f64 * 5.0, 200.0));
        }
        for i in 0..=40 {
            frame.push(Point::new(0.0, 200.0 - i as f64 * 5.0));
        }
        for i in 0..32 {
            frame.push(Point::new(20.0, 20.0 + i as f64 * 5.0));
        }
        for i in 0..32 {
            frame.push(Point::new(20.0 + i as f64 * 5.0, 180.0));
        }
        for i in 0..32 {
            frame.push(Point::new(180.0, 180.0 - i as f64 * 5.0));
        }
        for i in 0..=32 {
            frame.push(Point::new(180.0 - i as f64 * 5.0, 20.0));
        }
        frame.push(Point::new(10.0, 10.0));
        vec![spiral, frame, u_shape()]
    }

    #[test]
    fn a_sleeve_costs_what_its_path_takes_off_the_budget() {
        for ring in bendy_shapes() {
            let t = Triangulation::new(&ring).expect("triangulates");
            let n = ring.len();
            // Budgets that run out at some pair, and one that never does.
            for start in [50, 400, usize::MAX] {
                let (mut cost, mut path) = (start, start);
                for a in (0..n).step_by(7) {
                    let b = (a * 31 + n / 2) % n;
                    let walked = t.sleeve_cost_within(a, b, &mut cost);
                    let pulled = t.shortest_path_within(a, b, &mut path);
                    assert_eq!(walked.is_some(), pulled.is_some(), "{a} -> {b}");
                    assert_eq!(cost, path, "{a} -> {b} from a budget of {start}");
                }
                // (The spiral and the frame are long enough to exhaust small budgets.)
                if n > 100 && start < 1000 {
                    assert_eq!(cost, 0, "a budget of {start} never ran out");
                }
            }
        }
    }

    #[test]
    fn counting_a_sleeve_gives_the_length_of_the_sleeve_built() {
        let mut counted = 0;
        for ring in bendy_shapes() {
            let t = Triangulation::new(&ring).expect("triangulates");
            let n = ring.len();
            for a in (0..n).filter(|&v| !t.around[v].is_empty()) {
                for b in (0..n).step_by(3).filter(|&v| !t.around[v].is_empty()) {
                    let mut unlimited = usize::MAX;
                    let built = t.trimmed_sleeve(a, b, &mut unlimited).map(|s| s.len());
                    match t.trimmed_sleeve_len(a, b, usize::MAX) {
                        Ok(Some(len)) => {
                            assert_eq!(Some(len), built, "{a} -> {b}");
                            counted += 1;
                        }
                        Ok(None) => assert!(built.is_some(), "{a} -> {b}"),
                        Err(_) => assert_eq!(built, None, "{a} -> {b}"),
                    }
                }
            }
        }
        assert!(counted > 10_000, "only {counted} sleeves counted");
    }

    #[test]
    fn the_shortest_path_tree_gives_every_vertex_its_shortest_path() {
        for ring in bendy_shapes() {
            let t = Triangulation::new(&ring).expect("triangulates");
            let p = t
                .triangles()
                .next()
                .map(|[a, b, c]| Point::new((a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0));
            let p = p.unwrap();
            let tp = t.locate(p).unwrap();
            let all = t.shortest_paths_from(p, tp);
            for (v, got) in all.iter().enumerate() {
                let want = t.shortest_path_to_vertex(p, tp, v).unwrap();
                let got = got.as_ref().expect("every vertex is reached");
                assert_eq!(got.first(), Some(&p));
                assert_eq!(got.last(), Some(&ring[v]));
                let (lg, lw) = (chain_length(got), chain_length(&want));
                assert!(
                    (lg - lw).abs() <= 1e-9 * lw.max(1.0),
                    "vertex {v}: {lg} vs {lw}"
                );
            }
        }
    }

    #[test]
    fn distances_bound_the_geodesic() {
        let t = Triangulation::new(&u_shape()).unwrap();
        let d = t.distances(2);
        let geo = chain_length(&t.shortest_path(2, 7).unwrap());
        assert!(d[7] >= geo - 1e-9);
        assert_eq!(d[2], 0.0);
    }
}

#[cfg(test)]
mod delaunay_tests {
    use super::*;

    #[test]
    fn flips_keep_the_area_and_straighten_distances() {
        // A long resampled rectangle: earcut cuts it into slivers, Delaunay into fair triangles.
        let mut ring = Vec::new();
        for i in 0..100 {
            ring.push(Point::new(i as f64, 0.0));
        }
        for i in 0..20 {
            ring.push(Point::new(100.0, i as f64));
        }
        for i in 0..100 {
            ring.push(Point::new(100.0 - i as f64, 20.0));
        }
        for i in 0..20 {
            ring.push(Point::new(0.0, 20.0 - i as f64));
        }
        let t = Triangulation::new(&ring).unwrap();
        let area: f64 = t
            .tris
            .iter()
            .map(|x| 0.5 * cross(ring[x[0]], ring[x[1]], ring[x[2]]))
            .sum();
        assert!((area - 2000.0).abs() < 1e-6);
        assert!(t
            .tris
            .iter()
            .all(|x| cross(ring[x[0]], ring[x[1]], ring[x[2]]) > 0.0));
        // From (30, 0) across to (70, 20): the segment is √2000 ≈ 44.7 long.
        let d = t.distances(30)[100 + 20 + 30];
        assert!(d < 1.08 * 2000f64.sqrt(), "{d}");
    }
}
