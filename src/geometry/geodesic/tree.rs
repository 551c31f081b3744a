//! Shortest paths from one point to every vertex: the funnel carried through the dual tree
//! once (a shortest-path tree).

use super::*;

impl Triangulation {
    #[cfg(test)]
    /// The shortest path inside the polygon from `p`, a point in triangle `tp` (see
    /// [`Self::locate`]), to vertex `v`. Unlike [`Self::shortest_path_between`] with the
    /// vertex's position, it arrives at this vertex by the triangles round it: where the ring
    /// passes one point twice (the two sides of a slit), each pass is reached from its own side.
    pub(crate) fn shortest_path_to_vertex(
        &self,
        p: Point,
        tp: usize,
        v: usize,
    ) -> Option<Vec<Point>> {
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
    pub(crate) fn shortest_paths_from(&self, p: Point, tp: usize) -> Vec<Option<Vec<Point>>> {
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
        // The funnel grows by at most one entry at either end per triangle entered.
        let mid = self.tris.len() + 2;
        let mut walk = Walk {
            tri: self,
            p,
            f: vec![NONE; 2 * mid + 3],
            parent: vec![NONE; self.pts.len()],
            entered: vec![false; self.tris.len()],
            stack: Vec::new(),
        };
        let t0 = self.tris[tp];
        for &v in &t0 {
            walk.parent[v] = SOURCE;
        }
        walk.entered[tp] = true;
        for e in 0..3 {
            let first = self.nbr[tp][e];
            if first == NONE {
                continue;
            }
            // Leaving through t[e] → t[e+1]: t[e] is on the right, t[e+1] on the left.
            walk.f[mid - 1] = t0[(e + 1) % 3];
            walk.f[mid] = SOURCE;
            walk.f[mid + 1] = t0[e];
            walk.stack.push(Task::Enter {
                tri: first,
                lo: mid - 1,
                apex: mid,
                hi: mid + 1,
            });
            walk.run();
        }
        walk.parent
    }
}

/// A step of the walk of [`Triangulation::shortest_path_tree`]. The funnel is F[lo..=hi]: its
/// left end (of the portal it crosses) at lo, its right end at hi, its apex at `apex`.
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

/// The funnel carried through the dual tree from a point `p`, depth first.
struct Walk<'a> {
    tri: &'a Triangulation,
    p: Point,
    /// The funnel's vertices (or [`SOURCE`]), round the middle of the buffer.
    f: Vec<usize>,
    /// Each vertex's predecessor, as found.
    parent: Vec<usize>,
    /// The triangles entered so far.
    entered: Vec<bool>,
    stack: Vec<Task>,
}

impl Walk<'_> {
    /// Runs the tasks on the stack until there are none.
    fn run(&mut self) {
        while let Some(task) = self.stack.pop() {
            match task {
                Task::Restore { at, old } => self.f[at] = old,
                Task::Write {
                    at,
                    id,
                    tri,
                    lo,
                    apex,
                    hi,
                } => {
                    self.stack.push(Task::Restore {
                        at,
                        old: self.f[at],
                    });
                    self.f[at] = id;
                    self.stack.push(Task::Enter { tri, lo, apex, hi });
                }
                Task::Enter { tri, lo, apex, hi } => self.enter(tri, lo, apex, hi),
            }
        }
    }

    /// Enters triangle `tri` through the funnel F[lo..=hi] (apex at `apex`): its third corner
    /// gets its predecessor, and the two triangles beyond are queued.
    fn enter(&mut self, tri: usize, lo: usize, apex: usize, hi: usize) {
        // Each triangle once: the dual graph of a ring that touches itself need not be a tree.
        if std::mem::replace(&mut self.entered[tri], true) {
            return;
        }
        let (l, r) = (self.f[lo], self.f[hi]);
        let t = self.tri.tris[tri];
        // Entered through l → r, so the corners run l, r, c.
        let Some(k) = (0..3).find(|&k| t[k] == l && t[(k + 1) % 3] == r) else {
            return;
        };
        let c = t[(k + 2) % 3];
        let (p, pts) = (self.p, &self.tri.pts);
        let pos = |id: usize| if id == SOURCE { p } else { pts[id] };
        let at = tangent(&self.f, lo, apex, hi, pts[c], &pos);
        if self.parent[c] == NONE {
            self.parent[c] = self.f[at];
        }
        // Out through r → c (portal c left, r right), after out through c → l (portal l
        // left, c right).
        let (through_rc, through_cl) = (
            self.tri.nbr[tri][(k + 1) % 3],
            self.tri.nbr[tri][(k + 2) % 3],
        );
        if through_rc != NONE {
            self.stack.push(Task::Write {
                at: at - 1,
                id: c,
                tri: through_rc,
                lo: at - 1,
                apex: apex.max(at),
                hi,
            });
        }
        if through_cl != NONE {
            self.stack.push(Task::Write {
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
