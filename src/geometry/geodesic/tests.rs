use super::*;
use crate::geometry::polygon::chain_length;

/// The ring through the points given as (x, y).
fn ring_of(points: &[(f64, f64)]) -> Vec<Point> {
    points.iter().map(|&(x, y)| Point::new(x, y)).collect()
}

/// A `w` × `h` rectangle from the origin, counter-clockwise, with a vertex every unit along
/// its sides (as a resampled outline is).
pub(super) fn unit_rectangle(w: usize, h: usize) -> Vec<Point> {
    let (wf, hf) = (w as f64, h as f64);
    let mut ring = Vec::with_capacity(2 * (w + h));
    ring.extend((0..w).map(|i| Point::new(i as f64, 0.0)));
    ring.extend((0..h).map(|i| Point::new(wf, i as f64)));
    ring.extend((0..w).map(|i| Point::new(wf - i as f64, hf)));
    ring.extend((0..h).map(|i| Point::new(0.0, hf - i as f64)));
    ring
}

/// A U-shaped polygon (counter-clockwise): the way from one arm's tip to the other's must
/// go round the inner corners (2,1) and (3,1)... here (1,3) and (2,3) in y-up terms.
fn u_shape() -> Vec<Point> {
    ring_of(&[
        (0.0, 0.0),
        (3.0, 0.0),
        (3.0, 3.0),
        (2.0, 3.0),
        (2.0, 1.0),
        (1.0, 1.0),
        (1.0, 3.0),
        (0.0, 3.0),
    ])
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
                let (mut got, mut want) = (string_pull(&portals), simple_stupid_funnel(&portals));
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

/// A 10 × 10 square slit open from the middle of its right side to (4, 5): the ring passes
/// (10, 5) twice, below the slit (vertex 2) and above it (vertex 4).
fn slit_square() -> Vec<Point> {
    ring_of(&[
        (0.0, 0.0),
        (10.0, 0.0),
        (10.0, 5.0),
        (4.0, 5.0),
        (10.0, 5.0),
        (10.0, 10.0),
        (0.0, 10.0),
    ])
}

#[test]
fn a_path_from_a_slits_side_starts_on_that_side() {
    let ring = slit_square();
    let t = Triangulation::new(&ring).expect("triangulates");
    let below = Point::new(9.0, 2.0);
    let len = |p: Option<Vec<Point>>| chain_length(&p.expect("a path"));
    // From the pass below the slit, straight down; from the pass above, round its tip at
    // (4, 5): 6 + |(4, 5) − (9, 2)|.
    let round = 6.0 + 5f64.hypot(3.0);
    assert!((len(t.shortest_path_from_vertex(2, below)) - 1f64.hypot(3.0)).abs() < 1e-9);
    assert!((len(t.shortest_path_from_vertex(4, below)) - round).abs() < 1e-9);
    // The same from a point on each side's edge: (7, 5) below (edge 2 -> 3), above (edge 3 -> 4).
    let on = Point::new(7.0, 5.0);
    assert!((len(t.shortest_path_from_edge(2, on, below)) - 2f64.hypot(3.0)).abs() < 1e-9);
    assert!((len(t.shortest_path_from_edge(3, on, below)) - (3.0 + 5f64.hypot(3.0))).abs() < 1e-9);
}

/// Two 4 × 4 squares touching at the corner (4, 4), one ring passing it twice (vertices 2
/// and 6).
fn two_squares() -> Vec<Point> {
    ring_of(&[
        (0.0, 0.0),
        (4.0, 0.0),
        (4.0, 4.0),
        (8.0, 4.0),
        (8.0, 8.0),
        (4.0, 8.0),
        (4.0, 4.0),
        (0.0, 4.0),
    ])
}

#[test]
fn a_path_between_two_pieces_that_touch_goes_through_the_point_they_share() {
    // Earcut triangulates each square on its own, two pieces that share a point only.
    let t = Triangulation::new(&two_squares()).expect("triangulates");
    // From the first square's corner (0, 0) to (7, 5) in the second, through (4, 4).
    let path = t
        .shortest_path_from_vertex(0, Point::new(7.0, 5.0))
        .expect("a path through the shared corner");
    assert!(path.contains(&Point::new(4.0, 4.0)), "{path:?}");
    let want = 32f64.sqrt() + 10f64.sqrt();
    assert!((chain_length(&path) - want).abs() < 1e-9, "{path:?}");
}

#[test]
fn distances_go_on_into_a_piece_that_touches_at_a_point_the_ring_passes_twice() {
    // The second square's triangles hold only vertex 6 of the two passes of (4, 4).
    let t = Triangulation::new(&two_squares()).expect("triangulates");
    let d = t.distances_from(&[0]);
    // Every vertex is reached, the far square through the shared corner (4, 4).
    let want = [
        0.0,
        4.0,
        32f64.sqrt(),
        32f64.sqrt() + 4.0,
        2.0 * 32f64.sqrt(),
    ];
    for (i, w) in want.into_iter().enumerate() {
        assert!((d[i] - w).abs() < 1e-9, "vertex {i}: {d:?}");
    }
    assert!((d[6] - 32f64.sqrt()).abs() < 1e-9, "{d:?}");
    assert!((d[5] - d[3]).abs() < 1e-9, "{d:?}");
}

#[test]
fn a_path_between_pieces_that_do_not_meet_goes_through_the_pieces_between() {
    // Three 4 × 4 squares corner to corner along the diagonal, one ring passing (4, 4) and
    // (8, 8) twice each: the first and the last square share no point, so a path between
    // them goes through the middle square, in by (4, 4) and out by (8, 8).
    let ring = ring_of(&[
        (0.0, 0.0),
        (4.0, 0.0),
        (4.0, 4.0),
        (8.0, 4.0),
        (8.0, 8.0),
        (12.0, 8.0),
        (12.0, 12.0),
        (8.0, 12.0),
        (8.0, 8.0),
        (4.0, 8.0),
        (4.0, 4.0),
        (0.0, 4.0),
    ]);
    let t = Triangulation::new(&ring).expect("triangulates");
    let q = Point::new(11.0, 10.0);
    let want = 2.0 * 32f64.sqrt() + 13f64.sqrt();
    for path in [
        t.shortest_path_from_vertex(0, q),
        t.shortest_path_from_edge(0, Point::new(0.0, 0.0), q),
        t.shortest_path_between(Point::new(0.0, 0.0), q),
    ] {
        let path = path.expect("a path through the middle square");
        assert!(path.contains(&Point::new(4.0, 4.0)), "{path:?}");
        assert!(path.contains(&Point::new(8.0, 8.0)), "{path:?}");
        assert!((chain_length(&path) - want).abs() < 1e-9, "{path:?}");
    }
    // The distances reach every vertex, the last square through both corners.
    let d = t.distances_from(&[0]);
    assert!(d.iter().all(|d| d.is_finite()), "{d:?}");
    assert!((d[6] - (3.0 * 32f64.sqrt())).abs() < 1e-9, "{d:?}");
}
