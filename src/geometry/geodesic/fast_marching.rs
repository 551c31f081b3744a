//! Distances inside a triangulated polygon: a Dijkstra over vertices with the fast-marching
//! update across triangles (Kimmel and Sethian).

use super::*;

impl Triangulation {
    #[cfg(test)]
    /// Distances inside the polygon from vertex `src` to every vertex: an upper bound of the
    /// geodesic distance, exact where the straight line is visible (see [`Self::distances_from`]).
    pub(crate) fn distances(&self, src: usize) -> Vec<f64> {
        self.distances_from(&[src])
    }

    /// Like [`Self::distances`], from the nearest of several sources.
    ///
    /// A Dijkstra over vertices whose updates also go across triangles (the fast-marching
    /// update of Kimmel and Sethian): where a straight line from the wave's virtual source
    /// crosses a triangle's edge, the distance is that straight line, so thin triangles do not
    /// force the distance to zigzag along their edges. The update across a triangle takes its
    /// two known corners to lie on one wave, so it is made only where both were reached from
    /// the same source: two waves from different sources (two vertices of a C_in) have no
    /// common virtual source, and the point equally far from both corners lies inside the
    /// part, nearer than either source.
    ///
    /// Where the triangulation is in pieces that meet at a point the ring passes more than
    /// once (earcut triangulates the lobe between the passes on its own, round one of them),
    /// the vertices the wave left unreached are reached from the other passes of such points,
    /// at their distance, without changing any distance found before.
    pub(crate) fn distances_from(&self, sources: &[usize]) -> Vec<f64> {
        let n = self.pts.len();
        let mut m = March {
            dist: vec![f64::INFINITY; n],
            origin: vec![usize::MAX; n],
            done: vec![false; n],
            frozen: vec![false; n],
            heap: BinaryHeap::new(),
        };
        for &src in sources {
            m.dist[src] = 0.0;
            m.origin[src] = src;
            m.heap.push(Node(0.0, src));
        }
        self.march(&mut m, None);
        if m.dist.iter().all(|d| d.is_finite()) {
            return m.dist;
        }
        let twins = self.twins();
        m.frozen = m.done.clone();
        for at in twins.values() {
            let Some(&near) = at.iter().min_by(|&&x, &&y| m.dist[x].total_cmp(&m.dist[y])) else {
                continue;
            };
            let (d, from) = (m.dist[near], m.origin[near]);
            if !d.is_finite() {
                continue;
            }
            for &w in at {
                if m.dist[w].is_finite() {
                    continue;
                }
                m.dist[w] = d;
                m.origin[w] = from;
                m.heap.push(Node(d, w));
            }
        }
        self.march(&mut m, Some(&twins));
        m.dist
    }

    /// Runs the wave of `m` until its heap is empty; with `twins`, on from each pass of a
    /// point where pieces meet into the others, and never into a vertex `m.frozen` holds.
    fn march(&self, m: &mut March, twins: Option<&rustc_hash::FxHashMap<(u64, u64), Vec<usize>>>) {
        let n = self.pts.len();
        let March {
            dist,
            origin,
            done,
            frozen,
            heap,
        } = m;
        let (dist, origin, done, heap) = (&mut *dist, &mut *origin, &mut *done, &mut *heap);
        let frozen: &[bool] = frozen;
        while let Some(Node(d, v)) = heap.pop() {
            if done[v] || d > dist[v] {
                continue;
            }
            done[v] = true;
            let from = origin[v];
            let relax = |w: usize,
                         (nd, from): (f64, usize),
                         heap: &mut BinaryHeap<Node>,
                         dist: &mut [f64],
                         origin: &mut [usize]| {
                if nd < dist[w] && !frozen[w] {
                    dist[w] = nd;
                    origin[w] = from;
                    heap.push(Node(nd, w));
                }
            };
            if self.around[v].is_empty() {
                // A vertex earcut dropped as collinear hangs on its ring neighbours.
                for w in [(v + n - 1) % n, (v + 1) % n] {
                    relax(
                        w,
                        (d + self.pts[v].distance(self.pts[w]), from),
                        heap,
                        dist,
                        origin,
                    );
                }
                continue;
            }
            for &t in &self.around[v] {
                let tri = self.tris[t];
                let k = (0..3).find(|&k| tri[k] == v).unwrap_or(0);
                let (x, y) = (tri[(k + 1) % 3], tri[(k + 2) % 3]);
                for (a, b) in [(x, y), (y, x)] {
                    let mut nd = (d + self.pts[v].distance(self.pts[b]), from);
                    if done[a] && origin[a] == from && from != MIXED {
                        let (pv, pa, pb) = (self.pts[v], self.pts[a], self.pts[b]);
                        nd.0 = nd.0.min(across(pv, d, pa, dist[a], pb));
                    } else if done[a] {
                        let (pv, pa, pb) = (self.pts[v], self.pts[a], self.pts[b]);
                        if let Some(t) = planar(pv, d, pa, dist[a], pb).filter(|&t| t < nd.0) {
                            nd = (t, MIXED);
                        }
                    }
                    relax(b, nd, heap, dist, origin);
                }
            }
            // Where pieces of the triangulation meet at a point the ring passes more than
            // once, the wave goes on into the other pieces from each pass of it.
            if let Some(at) = twins.and_then(|t| t.get(&crate::geometry::point_key(self.pts[v]))) {
                for &w in at.iter().filter(|&&w| w != v) {
                    relax(w, (d, from), heap, dist, origin);
                }
            }
            // Dropped neighbours on the ring get their distance from here too.
            for w in [(v + n - 1) % n, (v + 1) % n] {
                if self.around[w].is_empty() {
                    relax(
                        w,
                        (d + self.pts[v].distance(self.pts[w]), from),
                        heap,
                        dist,
                        origin,
                    );
                }
            }
        }
    }
}

/// The state of a wave in [`Triangulation::distances_from`].
struct March {
    dist: Vec<f64>,
    origin: Vec<usize>,
    done: Vec<bool>,
    /// Vertices whose distances stay as they are (none in the first wave).
    frozen: Vec<bool>,
    heap: BinaryHeap<Node>,
}

/// The origin of a vertex reached by a front that two sources' waves made together.
const MIXED: usize = usize::MAX - 1;

/// The distance at `c` of a straight front known at `a` (da) and `b` (db): the classic
/// fast-marching update on a triangle, where the front runs at unit speed in one direction;
/// `None` when no such front passes `a` and `b` or when it reaches `c` from outside the
/// edge a–b. Where two waves from different sources meet (several vertices of a C_in) it
/// stands in for the update from one virtual source, which they do not have.
fn planar(a: Point, da: f64, b: Point, db: f64, c: Point) -> Option<f64> {
    let l = a.distance(b);
    if l == 0.0 {
        return None;
    }
    let ex = (b - a) / l;
    let ey = kurbo::Vec2::new(-ex.y, ex.x);
    let (cx, cy) = ((c - a).dot(ex), (c - a).dot(ey).abs());
    let g = (db - da) / l;
    if cy <= 0.0 || g.abs() >= 1.0 {
        return None;
    }
    let ny = (1.0 - g * g).sqrt();
    // Followed back from c, the front's direction crosses a–b here.
    let foot = cx - g * cy / ny;
    let t = da + g * cx + ny * cy;
    ((0.0..=l).contains(&foot) && t >= da.max(db)).then_some(t)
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
