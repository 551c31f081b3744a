//! Where a triangulation is in pieces (a ring that touches itself): the points where they
//! meet, and the way from one piece to another through them.

use super::*;

impl Triangulation {
    /// Where the pieces of the triangulation meet ([`Meets`]), worked out once.
    pub(super) fn meets(&self) -> &Meets {
        self.meets.get_or_init(|| {
            let piece = &self.piece;
            let mut at: rustc_hash::FxHashMap<(u64, u64), Meeting> =
                rustc_hash::FxHashMap::default();
            for (w, tris) in self.around.iter().enumerate() {
                let p = self.pts[w];
                let e = at
                    .entry(crate::geometry::point_key(p))
                    .or_insert_with(|| (p, Vec::new()));
                for &t in tris {
                    if e.1.iter().all(|&(_, r)| r != piece[t]) {
                        e.1.push((t, piece[t]));
                    }
                }
            }
            let mut points: Vec<Meeting> =
                at.into_values().filter(|(_, ts)| ts.len() > 1).collect();
            // In a fixed order, whatever the hash map's.
            points.sort_by(|a, b| a.0.x.total_cmp(&b.0.x).then(a.0.y.total_cmp(&b.0.y)));
            points
        })
    }

    /// A point where the pieces of triangles `here` and `there` meet, with a triangle round it
    /// in each: of those, the one nearest the way from `p` to `q`.
    fn meeting_point(
        &self,
        here: usize,
        there: usize,
        p: Point,
        q: Point,
    ) -> Option<(Point, usize, usize)> {
        let (a, b) = (self.piece[here], self.piece[there]);
        let in_piece = |ts: &[(usize, usize)], r: usize| {
            ts.iter().find(|&&(_, piece)| piece == r).map(|&(t, _)| t)
        };
        self.meets()
            .iter()
            .filter_map(|(m, ts)| Some((*m, in_piece(ts, a)?, in_piece(ts, b)?)))
            .min_by(|x, y| {
                let cost = |m: Point| p.distance(m) + m.distance(q);
                cost(x.0).total_cmp(&cost(y.0))
            })
    }

    /// The ring indices at each point where pieces of the triangulation meet, for the points
    /// the ring passes more than once (empty for a triangulation in one piece).
    pub(super) fn twins(&self) -> rustc_hash::FxHashMap<(u64, u64), Vec<usize>> {
        let mut twins: rustc_hash::FxHashMap<(u64, u64), Vec<usize>> = Default::default();
        if self.meets().is_empty() {
            return twins;
        }
        for (m, _) in self.meets() {
            twins.insert(crate::geometry::point_key(*m), Vec::new());
        }
        for (v, p) in self.pts.iter().enumerate() {
            if let Some(at) = twins.get_mut(&crate::geometry::point_key(*p)) {
                at.push(v);
            }
        }
        twins.retain(|_, at| at.len() > 1);
        twins
    }

    /// The points where the pieces of triangles `here` and `there` meet, in the order a path
    /// from `p` (in `here`) to `q` (in `there`) passes them, each with its triangle in the
    /// piece before it and in the piece after: one point where the two pieces meet
    /// ([`Self::meeting_point`]), else the way through other pieces whose straight legs
    /// between meeting points are shortest in all (a Dijkstra over the meeting points).
    /// `None` when no chain of pieces joins the two.
    pub(super) fn hops(
        &self,
        here: usize,
        there: usize,
        p: Point,
        q: Point,
    ) -> Option<Vec<(Point, usize, usize)>> {
        if let Some(hop) = self.meeting_point(here, there, p, q) {
            return Some(vec![hop]);
        }
        let meets = self.meets();
        let (a, b) = (self.piece[here], self.piece[there]);
        let tri_in = |i: usize, r: usize| {
            meets[i]
                .1
                .iter()
                .find(|&&(_, piece)| piece == r)
                .map(|&(t, _)| t)
        };
        // For each meeting point: the length so far, and the meeting point before it with the
        // piece walked through from there (`NONE` for the walk from `p` through `a`).
        let mut dist = vec![f64::INFINITY; meets.len()];
        let mut prev = vec![(NONE, a); meets.len()];
        let mut done = vec![false; meets.len()];
        for (i, (m, _)) in meets.iter().enumerate() {
            if tri_in(i, a).is_some() {
                dist[i] = p.distance(*m);
            }
        }
        while let Some(i) = (0..meets.len())
            .filter(|&i| !done[i] && dist[i].is_finite())
            .min_by(|&x, &y| dist[x].total_cmp(&dist[y]))
        {
            done[i] = true;
            for &(_, r) in &meets[i].1 {
                for j in (0..meets.len()).filter(|&j| !done[j]) {
                    let d = dist[i] + meets[i].0.distance(meets[j].0);
                    if tri_in(j, r).is_some() && d < dist[j] {
                        dist[j] = d;
                        prev[j] = (i, r);
                    }
                }
            }
        }
        let end = (0..meets.len())
            .filter(|&i| dist[i].is_finite() && tri_in(i, b).is_some())
            .min_by(|&x, &y| {
                (dist[x] + meets[x].0.distance(q)).total_cmp(&(dist[y] + meets[y].0.distance(q)))
            })?;
        // Back from the last meeting point: each hop leaves by the piece walked after it.
        let mut hops = Vec::new();
        let (mut i, mut after) = (end, b);
        loop {
            let (before_i, through) = prev[i];
            hops.push((meets[i].0, tri_in(i, through)?, tri_in(i, after)?));
            if before_i == NONE {
                break;
            }
            (i, after) = (before_i, through);
        }
        hops.reverse();
        Some(hops)
    }
}
