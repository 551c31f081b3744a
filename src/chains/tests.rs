//! Tests of the layout: parts, runs, and cutting parts apart.

use super::*;
use crate::overlap::overlap;

use crate::geometry::rectangle as rect;

#[test]
fn two_rectangles_give_one_part_each_way() {
    let o = overlap(&rect(0.0, 0.0, 4.0, 4.0), &rect(2.0, 1.0, 7.0, 3.0));
    let l = layout(&o).unwrap();
    assert_eq!(l.parts.len(), 2);
    assert!(matches!(&l.rings[0], Outline::Core(runs) if runs.len() == 2));
    for p in &l.parts {
        assert_eq!(p.c_in[0], p.c_out[0]);
        assert_eq!(p.c_in.last(), p.c_out.last());
    }
    let grown = l.parts.iter().find(|p| p.kind == PartKind::Grown).unwrap();
    // The grown bar's C_out goes round its far end: (4,1) (7,1) (7,3) (4,3) in some direction.
    assert_eq!(grown.c_out.len(), 4);
    assert_eq!(grown.c_in.len(), 2);
}

/// A half annulus between radius 10 and 12 whose two arcs are core (C1 and C2) and whose
/// two ends are outside: a band between two stretches, as a crack between two pieces of
/// core is.
fn band() -> (Ring, HashSet<(Key, Key)>) {
    let k = 40;
    let arc = |r: f64, rev: bool| -> Vec<Point> {
        (0..=k)
            .map(|i| {
                let i = if rev { k - i } else { i };
                let a = std::f64::consts::PI * i as f64 / k as f64;
                Point::new(r * a.cos(), r * a.sin())
            })
            .collect()
    };
    let (inner, outer) = (arc(10.0, false), arc(12.0, true));
    let mut core = HashSet::default();
    for c in [&inner, &outer] {
        for w in c.windows(2) {
            core.insert(edge_key(w[0], w[1]));
        }
    }
    let mut ring = inner;
    ring.extend(outer);
    (ring, core)
}

#[test]
fn a_band_between_two_stretches_is_cut_down_its_middle() {
    let (ring, core) = band();
    assert_eq!(outside_stretches(&ring, &core).len(), 2);
    let pieces = cut_apart(&ring, &core, &HashSet::default());
    assert_eq!(pieces.len(), 2, "{pieces:?}");
    let total: f64 = pieces.iter().map(|p| signed_area(p)).sum();
    assert!((total / signed_area(&ring) - 1.0).abs() < 1e-9);
    for p in &pieces {
        assert_eq!(outside_stretches(p, &core).len(), 1);
        assert!(signed_area(p) / signed_area(&ring) > 0.3);
        // The cut runs midway between the arcs (the shortest path from end to end
        // would hug the inner arc and leave a sliver attached to both).
        for q in p
            .iter()
            .filter(|q| (q.to_vec2().hypot() - 11.0).abs() < 0.9)
        {
            assert!((q.to_vec2().hypot() - 11.0).abs() < 0.2, "cut point {q:?}");
        }
    }
}

#[test]
fn a_part_between_three_stretches_is_cut_where_each_is_nearest() {
    // A bar 30 × 2 with three stretches of core along its top (x in 0-8, 11-19, 22-30):
    // the region nearest the middle one is bounded by two midlines, both cut at once.
    let mut ring: Ring = (0..=30).map(|x| Point::new(x as f64, 0.0)).collect();
    ring.extend((0..=30).rev().map(|x| Point::new(x as f64, 2.0)));
    let n = ring.len();
    let on_top = |x: f64| {
        [(0.0, 8.0), (11.0, 19.0), (22.0, 30.0)]
            .iter()
            .any(|&(lo, hi)| (lo..=hi).contains(&x))
    };
    let core: HashSet<(Key, Key)> = (0..n)
        .map(|i| (ring[i], ring[(i + 1) % n]))
        .filter(|(a, b)| a.y == 2.0 && b.y == 2.0 && on_top(a.x) && on_top(b.x))
        .map(|(a, b)| edge_key(a, b))
        .collect();
    let outs = outside_stretches(&ring, &core);
    assert_eq!(outs.len(), 3);
    let on_core = |i: usize| core.contains(&edge_key(ring[i], ring[(i + 1) % n]));
    // With an end stretch first one midline bounds it (two pieces); with the middle one
    // first, two (three pieces).
    let counts: Vec<usize> = (0..3)
        .map(|k| {
            let rotated: Vec<(usize, usize)> = (0..3).map(|j| outs[(k + j) % 3]).collect();
            voronoi_pieces(&ring, &rotated, &on_core).map_or(0, |p| p.len())
        })
        .collect();
    let mut sorted = counts.clone();
    sorted.sort();
    assert_eq!(sorted, [2, 2, 3], "{counts:?}");
    let k = counts.iter().position(|&c| c == 3).unwrap();
    let rotated: Vec<(usize, usize)> = (0..3).map(|j| outs[(k + j) % 3]).collect();
    let pieces = voronoi_pieces(&ring, &rotated, &on_core).expect("a partition");
    let total: f64 = pieces.iter().map(|p| signed_area(p)).sum();
    assert!((total / signed_area(&ring) - 1.0).abs() < 1e-9);
    for p in &pieces {
        assert_eq!(outside_stretches(p, &core).len(), 1, "{p:?}");
    }
    // The cuts run across the bar midway between the stretches' ends.
    let cut_x: Vec<f64> = pieces
        .iter()
        .flatten()
        .filter(|q| q.y > 0.1 && q.y < 1.9)
        .map(|q| q.x)
        .collect();
    assert!(!cut_x.is_empty());
    for x in cut_x {
        assert!(
            (x - 9.5).abs() < 1.0 || (x - 20.5).abs() < 1.0,
            "cut at x = {x}"
        );
    }
}

#[test]
fn disjoint_shapes_are_reported() {
    let o = overlap(&rect(0.0, 0.0, 1.0, 1.0), &rect(5.0, 5.0, 6.0, 6.0));
    assert!(matches!(layout(&o), Err(Error::NoCrossing { .. })));
}

#[test]
fn a_hole_is_spliced_in_along_the_way_away_from_the_core() {
    // A part over the core's edge y = 0, from (10, 0) round by the top to (0, 0), with a hole
    // nearer its left side (3 away) than its top (4 away). The shortest slit runs sideways,
    // square to the way the part sinks, and the part above the hole would have to go round it;
    // the slit taken runs up, away from the core.
    let mut c_out = Vec::new();
    c_out.extend((0..=6).map(|y| Point::new(10.0, y as f64)));
    c_out.extend((1..=10).map(|x| Point::new(10.0 - x as f64, 6.0)));
    c_out.extend((1..=6).map(|y| Point::new(0.0, 6.0 - y as f64)));
    let hole = rect(3.0, 1.0, 5.0, 2.0).remove(0).remove(0);
    let c_in = vec![Point::new(0.0, 0.0), Point::new(10.0, 0.0)];
    let sense = signed_area(&c_out);
    let slit_foot = |chain: &[Point]| {
        let at = chain.iter().position(|p| hole.contains(p)).unwrap();
        chain[at - 1]
    };
    let nearest = splice_holes(c_out.clone(), std::slice::from_ref(&hole), sense, &[]);
    assert_eq!(slit_foot(&nearest).x, 0.0);
    let away = splice_holes(c_out, std::slice::from_ref(&hole), sense, &c_in);
    assert_eq!(slit_foot(&away).y, 6.0);
    assert_eq!(away.len(), 7 + 10 + 6 + hole.len() + 2);
}

#[test]
fn a_hole_is_spliced_into_a_chain_of_one_edge() {
    // A part bordered by the core all round but for its top edge, C_out from (10, 6) to
    // (0, 6), with a hole inside: the slit leaves from a new vertex on that edge, above the
    // hole, and C_out runs out along it, round the hole and back.
    let c_out = vec![Point::new(10.0, 6.0), Point::new(0.0, 6.0)];
    let hole = rect(6.0, 2.0, 8.0, 3.0).remove(0).remove(0);
    let c_in = vec![
        Point::new(0.0, 6.0),
        Point::new(0.0, 0.0),
        Point::new(10.0, 0.0),
        Point::new(10.0, 6.0),
    ];
    let sense = signed_area(&[c_out.clone(), c_in[1..3].to_vec()].concat());
    let chain = splice_holes(c_out, std::slice::from_ref(&hole), sense, &c_in);
    assert_eq!(
        (chain[0], chain[chain.len() - 1]),
        (Point::new(10.0, 6.0), Point::new(0.0, 6.0))
    );
    assert!(hole.iter().all(|p| chain.contains(p)), "{chain:?}");
    // Out along the slit from the top edge, above the hole, and back to the same foot.
    let first = chain.iter().position(|p| hole.contains(p)).unwrap();
    let last = chain.iter().rposition(|p| hole.contains(p)).unwrap();
    let (foot, back) = (chain[first - 1], chain[last + 1]);
    assert!(foot.y == 6.0 && (6.0..=8.0).contains(&foot.x), "{chain:?}");
    assert_eq!(foot, back);
}

/// Whether no vertex of `ring` lies inside one of its edges (a slit run through a vertex).
fn no_vertex_inside_an_edge(ring: &[Point]) {
    let n = ring.len();
    for e in 0..n {
        let (a, b) = (ring[e], ring[(e + 1) % n]);
        for r in ring {
            if *r != a && *r != b {
                let d = crate::geometry::polygon::nearest_on_segment(*r, a, b).distance(*r);
                assert!(d > 1e-9, "{r:?} on the edge {a:?}-{b:?}");
            }
        }
    }
}

/// A 10 × 4 box whose left side is core, and two diamonds in a row on y = 2 inside it.
fn box_with_two_diamonds() -> (Ring, [Ring; 2]) {
    let outline: Ring = [(0.0, 0.0), (10.0, 0.0), (10.0, 4.0), (0.0, 4.0)]
        .iter()
        .map(|&(x, y)| Point::new(x, y))
        .collect();
    let diamond = |x: f64| -> Ring {
        [(x - 1.0, 2.0), (x, 1.0), (x + 1.0, 2.0), (x, 3.0)]
            .iter()
            .map(|&(x, y)| Point::new(x, y))
            .collect()
    };
    (outline, [diamond(3.0), diamond(6.0)])
}

#[test]
fn a_slit_never_runs_through_another_hole() {
    // Each diamond is joined straight away from the core, to the right. From the nearer one,
    // that line runs through the other's two corners on it; it touches the other's edges only
    // at their ends, and a slit along it split the part's ring into pieces that touch.
    let (outline, holes) = box_with_two_diamonds();
    let mut c_out = outline.clone();
    c_out.reverse();
    let c_in = vec![Point::new(0.0, 4.0), Point::new(0.0, 0.0)];
    let sense = signed_area(&c_out);
    let chain = splice_holes(c_out, &holes, sense, &c_in);
    no_vertex_inside_an_edge(&chain);
    // Opened whole (a part attached along several stretches is), the same.
    let mut core = HashSet::default();
    core.insert(edge_key(outline[3], outline[0]));
    let ring = slit_open(&outline, &holes, &core).unwrap();
    no_vertex_inside_an_edge(&ring);
}

/// A box with a small hole, laid over a thick C whose pocket holds the hole and opens to the
/// box only through a long channel two tenths wide: the destination, and the source inside
/// it on its bottom edge.
fn box_over_a_c_with_a_hole_in_its_pocket() -> (crate::geometry::Region, crate::geometry::Region) {
    let pts = |v: &[(f64, f64)]| -> Ring { v.iter().map(|&(x, y)| Point::new(x, y)).collect() };
    let c = pts(&[
        (2.0, 0.0),
        (9.5, 0.0),
        (9.5, 2.9),
        (7.0, 2.9),
        (7.0, 1.0),
        (3.0, 1.0),
        (3.0, 5.0),
        (7.0, 5.0),
        (7.0, 3.1),
        (9.5, 3.1),
        (9.5, 6.0),
        (2.0, 6.0),
    ]);
    let outer = rect(0.0, 0.0, 10.0, 10.0).remove(0).remove(0);
    let mut hole = rect(4.0, 3.8, 5.5, 4.6).remove(0).remove(0);
    hole.reverse();
    (vec![vec![c]], vec![vec![outer, hole]])
}

#[test]
fn a_hole_in_a_pocket_of_the_part_is_spliced_in_along_a_slit_bent_round_the_core() {
    // Every straight slit from the hole to the box crosses the C (the core): the part's ring
    // crossed itself there, and the part grew across the core. The slit taken bends through
    // the channel.
    let (source, destination) = box_over_a_c_with_a_hole_in_its_pocket();
    let l = layout(&overlap(&source, &destination)).unwrap();
    let grown = l.parts.iter().find(|p| p.kind == PartKind::Grown).unwrap();
    let mut ring = grown.c_out.clone();
    ring.extend(grown.c_in[1..grown.c_in.len() - 1].iter().rev());
    assert_eq!(
        crate::geometry::polygon::crossings(std::slice::from_ref(&ring)),
        0
    );
    // Out of the pocket through the channel, not across a wall: a slit vertex in the channel.
    let in_channel = |p: &Point| (6.99..=9.51).contains(&p.x) && (2.89..=3.11).contains(&p.y);
    assert!(grown.c_out.iter().any(in_channel), "{:?}", grown.c_out);
}

#[test]
fn a_hole_touching_the_ring_is_joined_at_the_pass_whose_corner_holds_it() {
    // A box whose left side is core, a triangle hole with a corner at (5, 5), and a hole
    // of two squares touching at that corner (one ring through it twice). The triangle lies
    // in the corner between the squares that one pass of the second hole bounds; joined at
    // the other pass, the ring crosses itself at the point, and earcut covers a hole.
    let pts = |v: &[(f64, f64)]| -> Ring { v.iter().map(|&(x, y)| Point::new(x, y)).collect() };
    let outline = pts(&[(0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0)]);
    let triangle = pts(&[(5.0, 5.0), (6.0, 3.5), (6.5, 4.5)]);
    let eight = pts(&[
        (3.0, 3.0),
        (5.0, 3.0),
        (5.0, 5.0),
        (7.0, 5.0),
        (7.0, 7.0),
        (5.0, 7.0),
        (5.0, 5.0),
        (3.0, 5.0),
    ]);
    let mut core = HashSet::default();
    core.insert(edge_key(outline[3], outline[0]));
    let n = eight.len();
    for start in 0..n {
        let turned: Ring = (0..n).map(|k| eight[(start + k) % n]).collect();
        let ring = slit_open(&outline, &[triangle.clone(), turned], &core).unwrap();
        assert!(
            crate::geometry::geodesic::Triangulation::new(&ring).is_some(),
            "starting at {start}: {ring:?}"
        );
    }
}
