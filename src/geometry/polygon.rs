//! Polygon measures: area, length, bounding box and self-intersection.

use super::{Point, Region, Ring};
use kurbo::{Rect, Vec2};
use std::ops::ControlFlow;

/// Twice the signed area of the triangle (a, b, c): positive when c lies left of a→b in a y-up frame.
pub(crate) fn cross(a: Point, b: Point, c: Point) -> f64 {
    (b - a).cross(c - a)
}

/// How far along segment a–b the point nearest to `p` lies, as a share of the way from `a`
/// (0 for a segment of no length).
pub(crate) fn segment_share(p: Point, a: Point, b: Point) -> f64 {
    let d = b - a;
    let len2 = d.hypot2();
    if len2 == 0.0 {
        0.0
    } else {
        ((p - a).dot(d) / len2).clamp(0.0, 1.0)
    }
}

/// The point of segment a–b nearest to `p`.
pub(crate) fn nearest_on_segment(p: Point, a: Point, b: Point) -> Point {
    a + (b - a) * segment_share(p, a, b)
}

/// A triangle's inscribed circle: its radius and centre (a corner for a triangle of no size).
pub(crate) fn incircle([a, b, c]: [Point; 3]) -> (f64, Point) {
    let (la, lb, lc) = (b.distance(c), c.distance(a), a.distance(b));
    let per = la + lb + lc;
    if per <= 0.0 {
        return (0.0, a);
    }
    let centre = Point::new(
        (la * a.x + lb * b.x + lc * c.x) / per,
        (la * a.y + lb * b.y + lc * c.y) / per,
    );
    (cross(a, b, c).abs() / per, centre)
}

/// Signed area of a ring by the shoelace formula (positive for counter-clockwise in a y-up frame,
/// which is clockwise on screen).
pub fn signed_area(ring: &[Point]) -> f64 {
    let n = ring.len();
    if n < 3 {
        return 0.0;
    }
    let mut sum = 0.0;
    for i in 0..n {
        let a = ring[i];
        let b = ring[(i + 1) % n];
        sum += a.x * b.y - b.x * a.y;
    }
    0.5 * sum
}

/// Area of a region: outer rings count positive, holes negative, whatever their orientation.
pub fn region_area(region: &Region) -> f64 {
    region.iter().map(|shape| shape_area(shape)).sum()
}

/// Area of one shape of a region: its outer ring less its holes, whatever their orientation.
pub(crate) fn shape_area(shape: &[Ring]) -> f64 {
    shape
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let a = signed_area(r).abs();
            if i == 0 {
                a
            } else {
                -a
            }
        })
        .sum()
}

/// Length of an open chain.
pub(crate) fn chain_length(chain: &[Point]) -> f64 {
    chain.windows(2).map(|w| w[0].distance(w[1])).sum()
}

/// Length of a closed ring, closing edge included.
pub(crate) fn ring_length(ring: &[Point]) -> f64 {
    if ring.len() < 2 {
        return 0.0;
    }
    chain_length(ring) + ring[ring.len() - 1].distance(ring[0])
}

/// Bounding box of a set of points (`None` when empty).
pub(crate) fn bbox<'a>(points: impl IntoIterator<Item = &'a Point>) -> Option<Rect> {
    let mut it = points.into_iter();
    let first = *it.next()?;
    let mut r = Rect::from_points(first, first);
    for p in it {
        r = r.union_pt(*p);
    }
    Some(r)
}

/// Whether the open segments p1–p2 and q1–q2 cross at a single interior point of both.
///
/// Touching at an end point, or overlapping collinearly, does not count: rings that touch
/// themselves without crossing are not self-intersecting for a renderer.
pub(crate) fn segments_cross(p1: Point, p2: Point, q1: Point, q2: Point) -> bool {
    segments_cross_eps(p1, p2, q1, q2, 0.0)
}

/// [`segments_cross`] where an end point within `tol` of the other segment's line counts as
/// touching it, not crossing.
pub(crate) fn segments_cross_eps(p1: Point, p2: Point, q1: Point, q2: Point, tol: f64) -> bool {
    let scale = (p2 - p1).hypot().max((q2 - q1).hypot());
    let eps = (1e-9 * scale + tol) * scale;
    let d1 = cross(q1, q2, p1);
    let d2 = cross(q1, q2, p2);
    let d3 = cross(p1, p2, q1);
    let d4 = cross(p1, p2, q2);
    ((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps))
        && ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps))
}

/// Removes consecutive repeated points (and a last point equal to the first) from a ring.
pub(crate) fn dedup_ring(ring: &[Point], tol: f64) -> Ring {
    dedup_indices(ring, tol)
        .into_iter()
        .map(|i| ring[i])
        .collect()
}

/// Number of pairs of edges of the rings that cross each other (a ring with itself included).
///
/// Edges are compared in a sweep along one axis, so the cost is close to linear for well-spread
/// rings.
pub(crate) fn crossings(rings: &[Ring]) -> usize {
    crossing_pairs(rings).len()
}

/// [`crossings`], counted up to `cap` (a tangled outline is told apart sooner).
pub(crate) fn crossings_up_to(rings: &[Ring], cap: usize) -> usize {
    crossing_pairs_up_to(rings, cap).len()
}

/// How deep two crossing edges of `rings` cut into each other: of each edge, the distance of its nearer
/// end to the other edge's line, and the smaller of the two. Edges that cross near an end
/// (rounding, a touch) are shallow; an X is as deep as its shorter arm.
pub fn crossing_depth(rings: &[Ring], e: &EdgeRef, f: &EdgeRef) -> f64 {
    let (p1, p2) = (rings[e.ring][e.from], rings[e.ring][e.to]);
    let (q1, q2) = (rings[f.ring][f.from], rings[f.ring][f.to]);
    let to_line = |p: Point, a: Point, b: Point| {
        let l = a.distance(b);
        if l > 0.0 {
            cross(a, b, p).abs() / l
        } else {
            p.distance(a)
        }
    };
    let dp = to_line(p1, q1, q2).min(to_line(p2, q1, q2));
    let dq = to_line(q1, p1, p2).min(to_line(q2, p1, p2));
    dp.min(dq)
}

/// One edge of a ring, by the indices of its end vertices in the ring as given (an edge can
/// skip repeated points).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EdgeRef {
    /// Index of the ring.
    pub ring: usize,
    /// Index of the edge's first vertex.
    pub from: usize,
    /// Index of the edge's last vertex.
    pub to: usize,
}

/// The crossing pairs of edges.
///
/// Points closer than a billionth of the drawing's size count as one (bunched vertices of a
/// front differ by rounding only), and so does touching within that distance.
pub fn crossing_pairs(rings: &[Ring]) -> Vec<(EdgeRef, EdgeRef)> {
    crossing_pairs_up_to(rings, usize::MAX)
}

/// [`crossing_pairs`], the first `cap` found.
pub(crate) fn crossing_pairs_up_to(rings: &[Ring], cap: usize) -> Vec<(EdgeRef, EdgeRef)> {
    crossing_pairs_within(rings, rounding_tolerance(rings.iter().flatten()), cap)
}

/// A billionth of the size of the drawing the points span: how close points count as one,
/// and how close to an edge as touching it, when crossings are counted.
pub(crate) fn rounding_tolerance<'a>(points: impl IntoIterator<Item = &'a Point>) -> f64 {
    bbox(points).map_or(0.0, |b| 1e-9 * b.width().hypot(b.height()))
}

/// [`crossing_pairs_up_to`] with the [`rounding_tolerance`] given (known to the caller).
pub(crate) fn crossing_pairs_within(
    rings: &[Ring],
    tol: f64,
    cap: usize,
) -> Vec<(EdgeRef, EdgeRef)> {
    /// What the sweep keeps of an edge: its ends, and where it is in its ring's edge list (to
    /// tell neighbours apart).
    #[derive(Clone, Copy)]
    struct Edge {
        a: Point,
        b: Point,
        ring: u32,
        k: u32,
        n: u32,
        from: u32,
        to: u32,
    }
    let mut edges: Vec<Swept<Edge>> = Vec::with_capacity(rings.iter().map(Vec::len).sum());
    for (ri, ring) in rings.iter().enumerate() {
        let kept = dedup_indices(ring, tol);
        let n = kept.len();
        if n < 3 {
            continue;
        }
        for k in 0..n {
            let (from, to) = (kept[k], kept[(k + 1) % n]);
            let (a, b) = (ring[from], ring[to]);
            let edge = Edge {
                a,
                b,
                ring: ri as u32,
                k: k as u32,
                n: n as u32,
                from: from as u32,
                to: to as u32,
            };
            edges.push(Swept::new(a, b, edge));
        }
    }
    let as_ref = |e: &Edge| EdgeRef {
        ring: e.ring as usize,
        from: e.from as usize,
        to: e.to as usize,
    };
    let neighbours = |ea: &Edge, eb: &Edge| {
        ea.ring == eb.ring && ((ea.k + 1) % ea.n == eb.k || (eb.k + 1) % ea.n == ea.k)
    };
    if cap == usize::MAX && edges.len() >= GRID_FROM && sweep_density(&edges) > GRID_DENSITY {
        // All of them: found on a grid, then put in the order the sweep finds them in (by
        // where their boxes start in the sweep's axes, ties by index).
        let key = |i: usize| (ordered_bits(edges[i].x0), i);
        let mut found: Vec<((u64, usize), (u64, usize))> = Vec::new();
        super::grid::overlapping_pairs(
            &edges,
            |e| (e.item.a, e.item.b),
            |i, j| {
                let (ea, eb) = (&edges[i].item, &edges[j].item);
                if !neighbours(ea, eb) && segments_cross_eps(ea.a, ea.b, eb.a, eb.b, tol) {
                    found.push((key(i).min(key(j)), key(i).max(key(j))));
                }
            },
        );
        found.sort_unstable();
        return found
            .into_iter()
            .map(|((_, i), (_, j))| (as_ref(&edges[i].item), as_ref(&edges[j].item)))
            .collect();
    }
    let mut found = Vec::new();
    sweep_pairs(edges, |ea, eb| {
        if neighbours(ea, eb) {
            return ControlFlow::Continue(());
        }
        if segments_cross_eps(ea.a, ea.b, eb.a, eb.b, tol) {
            found.push((as_ref(ea), as_ref(eb)));
            if found.len() >= cap {
                return ControlFlow::Break(());
            }
        }
        ControlFlow::Continue(())
    });
    found
}

/// From how many edges [`crossing_pairs_within`] may find all crossings on a grid instead of
/// by the sweep: a sweep along one axis compares each edge with every edge whose box starts
/// beside it along that axis, which on a drawing of many outlines one above another is many.
const GRID_FROM: usize = 256;

/// The [`sweep_density`] above which [`crossing_pairs_within`] finds all crossings on a grid:
/// a single outline has 2 to 3 (the sweep is quicker there), a line of lettering under a
/// drawing 17.
const GRID_DENSITY: f64 = 6.0;

/// How many edges a line across the sweep's axis meets on average: their boxes' lengths
/// along it, added up, over the span of them all. The sweep compares each edge with about
/// that many.
fn sweep_density<T>(edges: &[Swept<T>]) -> f64 {
    let (mut lo, mut hi, mut sum) = (f64::INFINITY, f64::NEG_INFINITY, 0.0);
    for e in edges {
        lo = lo.min(e.x0);
        hi = hi.max(e.x1);
        sum += e.x1 - e.x0;
    }
    if hi > lo {
        sum / (hi - lo)
    } else {
        0.0
    }
}

/// An edge's box in the sweep's own axes ([`sweep_axes`]), with what the caller keeps of it.
#[derive(Clone, Copy)]
struct Swept<T> {
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
    item: T,
}

impl<T> Swept<T> {
    /// The edge from `a` to `b` (in the drawing's axes).
    fn new(a: Point, b: Point, item: T) -> Swept<T> {
        let (ua, ub) = (sweep_axes(a), sweep_axes(b));
        Swept {
            x0: ua.x.min(ub.x),
            x1: ua.x.max(ub.x),
            y0: ua.y.min(ub.y),
            y1: ua.y.max(ub.y),
            item,
        }
    }
}

/// The sweep both crossing counts share: `visit` sees every pair of edges whose boxes
/// overlap, each pair once, ordered by where their boxes start (ties in the order given),
/// until it breaks.
fn sweep_pairs<T: Copy>(edges: Vec<Swept<T>>, mut visit: impl FnMut(&T, &T) -> ControlFlow<()>) {
    // Sorted by a key that orders like x0 and is small to move about (a NaN sorts to an end
    // and crosses nothing); then the edges are put in that order once.
    let mut keys: Vec<(u64, u32)> = edges
        .iter()
        .enumerate()
        .map(|(i, e)| (ordered_bits(e.x0), i as u32))
        .collect();
    keys.sort_unstable();
    let edges: Vec<Swept<T>> = keys.iter().map(|&(_, i)| edges[i as usize]).collect();
    for (i, ea) in edges.iter().enumerate() {
        for eb in &edges[i + 1..] {
            if eb.x0 > ea.x1 {
                break;
            }
            if ea.y1 < eb.y0 || eb.y1 < ea.y0 {
                continue;
            }
            if visit(&ea.item, &eb.item).is_break() {
                return;
            }
        }
    }
}

/// A point in the sweep's own axes, turned by about 29° from the drawing's: drawings are full
/// of vertical and horizontal runs, and a sweep along x would compare every edge of a vertical
/// run with every other.
fn sweep_axes(p: Point) -> Point {
    const COS: f64 = 0.877_582_561_890_372_8; // cos 0.5
    const SIN: f64 = 0.479_425_538_604_203; // sin 0.5
    Point::new(p.x * COS + p.y * SIN, p.y * COS - p.x * SIN)
}

/// The bits of `x` as an integer that orders like `x` (for finite values).
fn ordered_bits(x: f64) -> u64 {
    let b = x.to_bits();
    if b >> 63 == 0 {
        b | 1 << 63
    } else {
        !b
    }
}

/// The indices of the points [`dedup_ring`] keeps.
fn dedup_indices(ring: &[Point], tol: f64) -> Vec<usize> {
    let mut out: Vec<usize> = Vec::with_capacity(ring.len());
    for (i, &p) in ring.iter().enumerate() {
        if out.last().is_none_or(|&q| ring[q].distance(p) > tol) {
            out.push(i);
        }
    }
    while out.len() > 1 && ring[out[0]].distance(ring[out[out.len() - 1]]) <= tol {
        out.pop();
    }
    out
}

/// The point where segments p1–p2 and q1–q2 meet (on their lines; the middle of p1–p2 if
/// they are parallel).
pub(crate) fn intersection(p1: Point, p2: Point, q1: Point, q2: Point) -> Point {
    let (r, s) = (p2 - p1, q2 - q1);
    let den = r.cross(s);
    if den == 0.0 {
        return p1.midpoint(p2);
    }
    let t = ((q1 - p1).cross(s) / den).clamp(0.0, 1.0);
    p1 + r * t
}

/// Pairs of edges of an open chain that cross (edge k from vertex k to k + 1), counted up to
/// `cap`; runs of vertices within a billionth of the chain's size count as one.
pub(crate) fn open_crossings_up_to(chain: &[Point], cap: usize) -> usize {
    let tol = rounding_tolerance(chain);
    chain_crossings(chain, tol, cap).map_or(cap + 1, |f| f.len())
}

/// The distance between segments `a`–`b` and `c`–`d` (0 where they cross).
pub(crate) fn segment_gap(a: Point, b: Point, c: Point, d: Point) -> f64 {
    if segments_cross(a, b, c, d) {
        return 0.0;
    }
    [
        a.distance(nearest_on_segment(a, c, d)),
        b.distance(nearest_on_segment(b, c, d)),
        c.distance(nearest_on_segment(c, a, b)),
        d.distance(nearest_on_segment(d, a, b)),
    ]
    .into_iter()
    .fold(f64::INFINITY, f64::min)
}

/// Cuts small loops out of an open chain: where edge i crosses a later edge j and the loop
/// between them spans at most `max_span` vertices, vertices i+1 ..= j move to the crossing
/// point. The end points never move and the vertex count stays. A chain with more than 64
/// crossings is tangled, not folded, and is left as it is. Loops for which `kept(i, j)` holds
/// are not cut.
pub(crate) fn cut_loops(chain: &mut [Point], max_span: usize, kept: impl Fn(usize, usize) -> bool) {
    let n = chain.len();
    if n < 4 {
        return;
    }
    // Up to 32 loops, shortest first. Loops whose edge ranges are disjoint do not touch each
    // other, so each round cuts all of those it can and one sweep finds the crossings anew.
    let mut cut = 0;
    for _ in 0..32 {
        let tol = rounding_tolerance(chain.iter());
        let Some(found) = chain_crossings(chain, tol, 64) else {
            return;
        };
        let mut loops: Vec<(usize, usize)> = found
            .into_iter()
            .filter(|&(i, j)| j - i >= 2 && j - i <= max_span && !kept(i, j))
            .collect();
        if loops.is_empty() {
            return;
        }
        loops.sort_by_key(|&(i, j)| (j - i, i));
        let mut taken: Vec<(usize, usize)> = Vec::new();
        for (i, j) in loops {
            if cut == 32 {
                return;
            }
            if taken.iter().any(|&(a, b)| i <= b && a <= j) {
                continue;
            }
            let x = intersection(chain[i], chain[i + 1], chain[j], chain[j + 1]);
            for p in chain[i + 1..=j].iter_mut() {
                *p = x;
            }
            taken.push((i, j));
            cut += 1;
        }
    }
}

/// Pairs (i, j), i < j, of edges of an open chain (edge k from vertex k to k + 1) that cross,
/// found by a sweep over x; `None` if there are more than `cap`.
fn chain_crossings(full: &[Point], tol: f64, cap: usize) -> Option<Vec<(usize, usize)>> {
    // Runs of vertices within the tolerance are one vertex (bunched vertices of a front):
    // thousands of them at one place would make the sweep quadratic. `first[c]` is where run
    // c starts; edge c of the runs is edge first[c + 1] − 1 of the chain.
    let mut first: Vec<usize> = Vec::with_capacity(full.len());
    for (k, p) in full.iter().enumerate() {
        if first.last().is_none_or(|&f| full[f].distance(*p) > tol) {
            first.push(k);
        }
    }
    let chain: Vec<Point> = first.iter().map(|&k| full[k]).collect();
    let found = runs_crossings(&chain, tol, cap)?;
    Some(
        found
            .into_iter()
            .map(|(a, b)| (first[a + 1] - 1, first[b + 1] - 1))
            .collect(),
    )
}

/// The crossing edge pairs of a chain without repeated vertices.
fn runs_crossings(chain: &[Point], tol: f64, cap: usize) -> Option<Vec<(usize, usize)>> {
    let edges: Vec<Swept<usize>> = chain
        .windows(2)
        .enumerate()
        .map(|(k, w)| Swept::new(w[0], w[1], k))
        .collect();
    let mut found = Vec::new();
    let mut over = false;
    sweep_pairs(edges, |&a, &b| {
        if a.abs_diff(b) >= 2
            && segments_cross_eps(chain[a], chain[a + 1], chain[b], chain[b + 1], tol)
        {
            found.push((a.min(b), a.max(b)));
            over = found.len() > cap;
        }
        if over {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    });
    (!over).then_some(found)
}

/// Turning angle at `b` between the edges a→b and b→c, in radians within [0, π].
pub(crate) fn turn_angle(a: Point, b: Point, c: Point) -> f64 {
    let u: Vec2 = b - a;
    let v: Vec2 = c - b;
    if u.hypot2() == 0.0 || v.hypot2() == 0.0 {
        return 0.0;
    }
    u.cross(v).atan2(u.dot(v)).abs()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Ring {
        vec![
            Point::new(0.0, 0.0),
            Point::new(2.0, 0.0),
            Point::new(2.0, 2.0),
            Point::new(0.0, 2.0),
        ]
    }

    #[test]
    fn area_sign_follows_orientation() {
        let mut r = square();
        assert_eq!(signed_area(&r), 4.0);
        r.reverse();
        assert_eq!(signed_area(&r), -4.0);
    }

    #[test]
    fn bowtie_crosses_itself_once_and_square_never() {
        let bowtie = vec![
            Point::new(0.0, 0.0),
            Point::new(2.0, 2.0),
            Point::new(2.0, 0.0),
            Point::new(0.0, 2.0),
        ];
        assert_eq!(crossings(&[bowtie]), 1);
        assert_eq!(crossings(&[square()]), 0);
    }

    #[test]
    fn a_small_loop_is_cut_at_its_crossing() {
        let p = |x: f64, y: f64| Point::new(x, y);
        // A chain that loops back over itself between (1,0) and (2,0).
        let mut chain = vec![
            p(0.0, 0.0),
            p(2.0, 0.0),
            p(2.0, 1.0),
            p(1.0, 1.0),
            p(1.0, -1.0),
            p(3.0, -1.0),
        ];
        let open_crossings = |c: &[Point]| {
            (0..4)
                .flat_map(|i| (i + 2..5).map(move |j| (i, j)))
                .filter(|&(i, j)| segments_cross(c[i], c[i + 1], c[j], c[j + 1]))
                .count()
        };
        assert_eq!(open_crossings(&chain), 1);
        cut_loops(&mut chain, 10, |_, _| false);
        assert_eq!(chain.len(), 6);
        assert_eq!(chain[1], p(1.0, 0.0));
        assert_eq!(chain[3], p(1.0, 0.0));
        assert_eq!(chain[0], p(0.0, 0.0));
        assert_eq!(chain[5], p(3.0, -1.0));
        assert_eq!(open_crossings(&chain), 0);
    }

    #[test]
    fn the_gap_between_segments_is_zero_where_they_cross_or_touch() {
        let p = Point::new;
        // Crossing, touching at an end, meeting end to end, then apart.
        assert_eq!(
            segment_gap(p(0.0, 0.0), p(2.0, 2.0), p(0.0, 2.0), p(2.0, 0.0)),
            0.0
        );
        assert_eq!(
            segment_gap(p(0.0, 0.0), p(2.0, 0.0), p(1.0, 0.0), p(1.0, 3.0)),
            0.0
        );
        assert_eq!(
            segment_gap(p(0.0, 0.0), p(1.0, 1.0), p(1.0, 1.0), p(2.0, 0.0)),
            0.0
        );
        assert!(
            (segment_gap(p(0.0, 0.0), p(4.0, 0.0), p(1.0, 1.5), p(3.0, 2.5)) - 1.5).abs() < 1e-12
        );
        assert!(
            (segment_gap(p(0.0, 0.0), p(1.0, 0.0), p(4.0, 4.0), p(4.0, 9.0)) - 5.0).abs() < 1e-12
        );
    }

    #[test]
    fn touching_is_not_crossing() {
        // Two squares sharing a corner vertex, traced as one ring through that vertex.
        let ring = vec![
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(2.0, 1.0),
            Point::new(2.0, 2.0),
            Point::new(1.0, 2.0),
            Point::new(1.0, 1.0),
            Point::new(0.0, 1.0),
        ];
        assert_eq!(crossings(&[ring]), 0);
    }

    proptest::proptest! {
        /// All the crossings of many edges are found on a grid, in the order the sweep finds
        /// them in (which the frame repair moves vertices in): rings of random walks on whole
        /// numbers, crossing, touching and running along each other.
        #[test]
        fn the_grid_finds_the_crossings_the_sweep_finds_in_its_order(
            walks in proptest::collection::vec(
                ((0i32..40, 0i32..40), proptest::collection::vec((-3i32..=3, -3i32..=3), 60..140)),
                2..5,
            ),
        ) {
            let rings: Vec<Ring> = walks
                .iter()
                .map(|(start, steps)| super::super::grid::walk(*start, steps))
                .collect();
            proptest::prop_assume!(rings.iter().map(Vec::len).sum::<usize>() >= GRID_FROM);
            let tol = rounding_tolerance(rings.iter().flatten());
            // Capped below everything, the sweep finds them all the same.
            let swept = crossing_pairs_within(&rings, tol, usize::MAX - 1);
            proptest::prop_assert!(!swept.is_empty());
            proptest::prop_assert_eq!(crossing_pairs_within(&rings, tol, usize::MAX), swept);
        }
    }
}
