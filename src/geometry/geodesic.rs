//! Shortest paths inside a simple polygon: earcut triangulation and the funnel algorithm.
//!
//! The shortest path between two vertices of a simple polygon runs through the unique chain of
//! triangles ("sleeve") between them; the funnel algorithm (Lee and Preparata 1984, in the
//! "simple stupid funnel" form of Mononen 2010) pulls it taut through the sleeve's portals.

use super::polygon::{cross, signed_area};
use super::Point;
use std::collections::{BinaryHeap, VecDeque};

const NONE: usize = usize::MAX;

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
        let mut edges = std::collections::HashMap::with_capacity(tris.len() * 3);
        let mut nbr = vec![[NONE; 3]; tris.len()];
        let mut around = vec![Vec::new(); ring.len()];
        for (ti, t) in tris.iter().enumerate() {
            for e in 0..3 {
                around[t[e]].push(ti);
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
        Some(Triangulation {
            pts: ring.to_vec(),
            tris,
            nbr,
            around,
        })
    }

    /// The shortest path inside the polygon from vertex `a` to vertex `b`, both included.
    pub fn shortest_path(&self, a: usize, b: usize) -> Option<Vec<Point>> {
        if a == b {
            return Some(vec![self.pts[a]]);
        }
        let (a_in, pre) = self.anchor(a, b)?;
        let (b_in, post) = self.anchor(b, a)?;
        let mut path = vec![self.pts[a]];
        if a_in != a {
            path.extend(pre);
        }
        let core = self.funnel(a_in, b_in)?;
        path.extend(core.into_iter().skip(1));
        if b_in != b {
            path.extend(post.into_iter().rev().skip(1));
            path.push(self.pts[b]);
        }
        path.dedup();
        Some(path)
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
    fn funnel(&self, a: usize, b: usize) -> Option<Vec<Point>> {
        let sleeve = self.sleeve(a, b)?;
        let mut portals: Vec<(Point, Point)> = vec![(self.pts[a], self.pts[a])];
        for w in sleeve.windows(2) {
            let t = self.tris[w[0]];
            let e = (0..3).find(|&e| self.nbr[w[0]][e] == w[1])?;
            // Leaving a counter-clockwise triangle through edge t[e] → t[e+1]: t[e] is on the
            // right, t[e+1] on the left.
            portals.push((self.pts[t[(e + 1) % 3]], self.pts[t[e]]));
        }
        portals.push((self.pts[b], self.pts[b]));
        Some(string_pull(&portals))
    }

    /// Triangles from one around `a` to one around `b`, by breadth-first search of the dual tree.
    fn sleeve(&self, a: usize, b: usize) -> Option<Vec<usize>> {
        let mut prev = vec![NONE; self.tris.len()];
        let mut seen = vec![false; self.tris.len()];
        let mut queue = VecDeque::new();
        for &t in &self.around[a] {
            seen[t] = true;
            queue.push_back(t);
        }
        while let Some(t) = queue.pop_front() {
            if self.tris[t].contains(&b) {
                let mut out = vec![t];
                let mut c = t;
                while prev[c] != NONE {
                    c = prev[c];
                    out.push(c);
                }
                out.reverse();
                return Some(out);
            }
            for &u in &self.nbr[t] {
                if u != NONE && !seen[u] {
                    seen[u] = true;
                    prev[u] = t;
                    queue.push_back(u);
                }
            }
        }
        None
    }

    /// Distances from vertex `src` to every vertex along triangulation edges (Dijkstra): an
    /// upper bound of the geodesic distance, close to it on fine triangulations.
    pub fn edge_distances(&self, src: usize) -> Vec<f64> {
        self.edge_distances_from(&[src])
    }

    /// Like [`Self::edge_distances`], from the nearest of several sources.
    pub fn edge_distances_from(&self, sources: &[usize]) -> Vec<f64> {
        let n = self.pts.len();
        let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n];
        for t in &self.tris {
            for e in 0..3 {
                adj[t[e]].push(t[(e + 1) % 3]);
                adj[t[(e + 1) % 3]].push(t[e]);
            }
        }
        // Dropped collinear vertices hang on their ring neighbours.
        for i in 0..n {
            if self.around[i].is_empty() {
                let (p, q) = ((i + n - 1) % n, (i + 1) % n);
                adj[i].extend([p, q]);
                adj[p].push(i);
                adj[q].push(i);
            }
        }
        let mut dist = vec![f64::INFINITY; n];
        let mut heap = BinaryHeap::new();
        for &src in sources {
            dist[src] = 0.0;
            heap.push(Node(0.0, src));
        }
        while let Some(Node(d, v)) = heap.pop() {
            if d > dist[v] {
                continue;
            }
            for &w in &adj[v] {
                let nd = d + self.pts[v].distance(self.pts[w]);
                if nd < dist[w] {
                    dist[w] = nd;
                    heap.push(Node(nd, w));
                }
            }
        }
        dist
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

/// The simple stupid funnel over portals given as (left, right); the first and last portals
/// are the degenerate start and end points.
fn string_pull(portals: &[(Point, Point)]) -> Vec<Point> {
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

    #[test]
    fn edge_distances_bound_the_geodesic() {
        let t = Triangulation::new(&u_shape()).unwrap();
        let d = t.edge_distances(2);
        let geo = chain_length(&t.shortest_path(2, 7).unwrap());
        assert!(d[7] >= geo - 1e-9);
        assert_eq!(d[2], 0.0);
    }
}
