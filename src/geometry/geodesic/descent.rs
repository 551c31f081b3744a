//! Steepest descent of a function given at the vertices and linear on each triangle.
//!
//! From a vertex, the path takes the steepest way down: into a triangle along its gradient, or
//! along an edge where that is steeper (or where the gradient points out of the polygon). Inside
//! a triangle it runs straight along the gradient to the far edge; where the next triangle's
//! gradient points back (a valley along the edge), it follows the edge down to its lower end.
//! Paths of steepest descent never cross one another; they may merge.

use super::*;

/// Where a descent is: at a vertex, or at a point of an edge about to enter a triangle.
enum At {
    Vertex(usize),
    /// At a point of a boundary edge, about to go down it to its lower end, this vertex.
    Slide(usize),
    /// At `p` (value `f`) on edge `e` of triangle `t`, entering `t`.
    Edge {
        t: usize,
        e: usize,
        p: Point,
        f: f64,
    },
}

/// Shares of an edge this near either end count as its end vertex.
const SNAP: f64 = 1e-9;

impl Triangulation {
    /// The gradient of `f` on triangle `t`.
    fn gradient(&self, f: &[f64], t: usize) -> kurbo::Vec2 {
        let [a, b, c] = self.tris[t];
        let (pa, pb, pc) = (self.pts[a], self.pts[b], self.pts[c]);
        let (e1, e2) = (pb - pa, pc - pa);
        let det = e1.cross(e2);
        if det.abs() < FLAT {
            return kurbo::Vec2::ZERO;
        }
        let (d1, d2) = (f[b] - f[a], f[c] - f[a]);
        kurbo::Vec2::new(d1 * e2.y - d2 * e1.y, d2 * e1.x - d1 * e2.x) / det
    }

    /// The path of steepest descent of `f` (one value per vertex, linear on each triangle) from
    /// vertex `start`, as points with their values, until the value is at most `floor` or
    /// nothing leads further down. Values strictly decrease along the path.
    pub(crate) fn descent(&self, f: &[f64], start: usize, floor: f64) -> Vec<(Point, f64)> {
        let mut path = vec![(self.pts[start], f[start])];
        let mut at = At::Vertex(start);
        for _ in 0..4 * (self.tris.len() + self.pts.len()) + 8 {
            let last = path[path.len() - 1].1;
            if last <= floor {
                break;
            }
            let Some(next) = self.step(f, at, &mut path) else {
                break;
            };
            at = next;
        }
        path
    }

    /// One step of [`Self::descent`]: pushes the points reached onto `path`; `None` at the end.
    fn step(&self, f: &[f64], at: At, path: &mut Vec<(Point, f64)>) -> Option<At> {
        let last = path[path.len() - 1].1;
        let mut push = |p: Point, v: f64| -> bool {
            if v < last {
                path.push((p, v));
                true
            } else {
                false
            }
        };
        match at {
            At::Vertex(v) => {
                let (next, p, val) = self.down_from(f, v)?;
                push(p, val).then_some(next)
            }
            At::Slide(v) => push(self.pts[v], f[v]).then_some(At::Vertex(v)),
            At::Edge { t, e, p, f: fp } => {
                let tri = self.tris[t];
                let (a, b) = (tri[e], tri[(e + 1) % 3]);
                let dir = -self.gradient(f, t);
                let (pa, pb) = (self.pts[a], self.pts[b]);
                if dir.hypot2() > 0.0 && (pb - pa).cross(dir) > 0.0 {
                    for k in [(e + 1) % 3, (e + 2) % 3] {
                        let (q0, q1) = (tri[k], tri[(k + 1) % 3]);
                        let Some((q, mu)) = ray_hit(p, dir, self.pts[q0], self.pts[q1]) else {
                            continue;
                        };
                        let val = f[q0] + mu * (f[q1] - f[q0]);
                        if val >= fp || val.is_nan() {
                            continue;
                        }
                        return self.arrive(f, t, k, q, mu, val, path);
                    }
                }
                // A valley along the edge: down it to its lower end.
                let low = if f[a] < f[b] { a } else { b };
                push(self.pts[low], f[low]).then_some(At::Vertex(low))
            }
        }
    }

    /// Having reached `q` (`mu` of the way along edge `k` of triangle `t`, value `val`), what
    /// comes next: its end vertex, the triangle across, or down the boundary edge.
    #[allow(clippy::too_many_arguments)]
    fn arrive(
        &self,
        f: &[f64],
        t: usize,
        k: usize,
        q: Point,
        mu: f64,
        val: f64,
        path: &mut Vec<(Point, f64)>,
    ) -> Option<At> {
        let tri = self.tris[t];
        let (q0, q1) = (tri[k], tri[(k + 1) % 3]);
        let last = path[path.len() - 1].1;
        if mu <= SNAP || mu >= 1.0 - SNAP {
            let v = if mu <= SNAP { q0 } else { q1 };
            if f[v] < last {
                path.push((self.pts[v], f[v]));
                return Some(At::Vertex(v));
            }
            return None;
        }
        path.push((q, val));
        let nt = self.nbr[t][k];
        if nt == NONE {
            // On the boundary: down the edge.
            let low = if f[q0] < f[q1] { q0 } else { q1 };
            if f[low] < val {
                path.push((self.pts[low], f[low]));
                return Some(At::Vertex(low));
            }
            return None;
        }
        let ntri = self.tris[nt];
        let e = (0..3).find(|&j| ntri[j] == q1 && ntri[(j + 1) % 3] == q0)?;
        Some(At::Edge {
            t: nt,
            e,
            p: q,
            f: val,
        })
    }

    /// The steepest way down from vertex `v`: the next state, the point reached and its value.
    fn down_from(&self, f: &[f64], v: usize) -> Option<(At, Point, f64)> {
        let (pv, fv) = (self.pts[v], f[v]);
        let mut best: Option<(f64, At, Point, f64)> = None;
        let mut offer = |slope: f64, at: At, p: Point, val: f64| {
            if slope > 0.0 && best.as_ref().is_none_or(|b| slope > b.0) {
                best = Some((slope, at, p, val));
            }
        };
        if self.around[v].is_empty() {
            // A vertex earcut dropped as collinear: along the ring.
            let n = self.pts.len();
            for w in [(v + n - 1) % n, (v + 1) % n] {
                let l = pv.distance(self.pts[w]);
                if l > 0.0 && f[w] < fv {
                    offer((fv - f[w]) / l, At::Vertex(w), self.pts[w], f[w]);
                }
            }
        }
        for &t in &self.around[v] {
            let tri = self.tris[t];
            let k = (0..3).find(|&j| tri[j] == v)?;
            let (x, y) = (tri[(k + 1) % 3], tri[(k + 2) % 3]);
            for w in [x, y] {
                let l = pv.distance(self.pts[w]);
                if l > 0.0 && f[w] < fv {
                    offer((fv - f[w]) / l, At::Vertex(w), self.pts[w], f[w]);
                }
            }
            let g = self.gradient(f, t);
            let dir = -g;
            let (px, py) = (self.pts[x], self.pts[y]);
            if g.hypot2() > 0.0 && (px - pv).cross(dir) > 0.0 && dir.cross(py - pv) > 0.0 {
                if let Some((q, mu)) = ray_hit(pv, dir, px, py) {
                    let val = f[x] + mu * (f[y] - f[x]);
                    if val < fv && mu > SNAP && mu < 1.0 - SNAP {
                        let edge = (k + 1) % 3;
                        let nt = self.nbr[t][edge];
                        let at = if nt == NONE {
                            // Lands on the boundary: the next step goes down the edge.
                            let low = if f[x] < f[y] { x } else { y };
                            if f[low] >= val || f[low].is_nan() {
                                continue;
                            }
                            At::Slide(low)
                        } else {
                            let ntri = self.tris[nt];
                            let Some(e) = (0..3).find(|&j| ntri[j] == y && ntri[(j + 1) % 3] == x)
                            else {
                                continue;
                            };
                            At::Edge {
                                t: nt,
                                e,
                                p: q,
                                f: val,
                            }
                        };
                        offer(g.hypot(), at, q, val);
                    }
                }
            }
        }
        let (_, at, p, val) = best?;
        Some((at, p, val))
    }
}

/// Where the ray from `p` along `dir` meets segment `q0`–`q1`: the point and its share of the
/// way from `q0`; `None` if it does not (ahead of `p`, within the segment up to rounding).
fn ray_hit(p: Point, dir: kurbo::Vec2, q0: Point, q1: Point) -> Option<(Point, f64)> {
    let s = q1 - q0;
    let den = dir.cross(s);
    if den == 0.0 {
        return None;
    }
    let lambda = (q0 - p).cross(s) / den;
    let mu = (q0 - p).cross(dir) / den;
    if lambda > 0.0 && (-SNAP..=1.0 + SNAP).contains(&mu) {
        let mu = mu.clamp(0.0, 1.0);
        Some((q0.lerp(q1, mu), mu))
    } else {
        None
    }
}

#[cfg(test)]
mod descent_tests {
    use super::*;

    /// A square 10 × 10 with vertices every 1 along its sides, f the height above its bottom.
    fn square() -> (Triangulation, Vec<f64>) {
        let ring = super::tests::unit_rectangle(10, 10);
        let f = ring.iter().map(|p| p.y).collect();
        (Triangulation::new(&ring).unwrap(), f)
    }

    #[test]
    fn descends_straight_down_a_linear_slope() {
        let (tri, f) = square();
        // Vertex 25 is (5, 10) on the top side.
        let path = tri.descent(&f, 25, 1e-12);
        let (end, v) = path[path.len() - 1];
        assert!(v <= 1e-9, "{path:?}");
        assert!((end.x - 5.0).abs() < 1e-6, "{path:?}");
        assert!(path.windows(2).all(|w| w[1].1 < w[0].1));
        for (p, v) in &path {
            assert!(
                (p.y - v).abs() < 1e-9 && (p.x - 5.0).abs() < 1e-6,
                "{path:?}"
            );
        }
    }

    #[test]
    fn follows_a_side_down() {
        let (tri, f) = square();
        // Vertex 35 is (0, 5) on the left side: steepest is down the side.
        let path = tri.descent(&f, 35, 1e-12);
        let (end, v) = path[path.len() - 1];
        assert!(v <= 1e-9 && end.x.abs() < 1e-9, "{path:?}");
    }
}
