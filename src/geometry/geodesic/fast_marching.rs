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
    /// force the distance to zigzag along their edges.
    pub(crate) fn distances_from(&self, sources: &[usize]) -> Vec<f64> {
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
