//! Property tests over random polygons, degenerate and touching ones included: a morph never
//! panics, and when it succeeds its end frames trace the inputs and its structure is constant.
//! Every input this ever broke on is kept below as a literal regression test.

use proptest::prelude::*;
use svgmorph::geometry::{Point, Region};
use svgmorph::quality::{frames_at, summarize};
use svgmorph::{Morph, Options};

/// A star-shaped polygon around (cx, cy): sorted angles, radii in [r0, r1].
fn star(cx: f64, cy: f64, angles: &[f64], radii: &[f64]) -> Region {
    let mut a: Vec<f64> = angles.to_vec();
    a.sort_by(f64::total_cmp);
    let ring: Vec<Point> = a
        .iter()
        .zip(radii)
        .map(|(&t, &r)| Point::new(cx + r * t.cos(), cy + r * t.sin()))
        .collect();
    vec![vec![ring]]
}

fn check(a: &Region, b: &Region) -> Result<(), String> {
    let m = match Morph::new(a, b, &Options::default()) {
        Ok(m) => m,
        Err(e) => {
            let msg = e.to_string();
            return if msg.is_empty() || msg.contains('\n') {
                Err(format!("bad message {msg:?}"))
            } else {
                Ok(())
            };
        }
    };
    let s = summarize(&m, &frames_at(&m, &[0.0, 0.37, 1.0]));
    if !s.constant_structure {
        return Err("structure changes".into());
    }
    if s.start_error > 0.01 || s.end_error > 0.01 {
        return Err(format!("ends off: {s:?}"));
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, .. ProptestConfig::default() })]

    #[test]
    fn random_stars_morph_or_fail_cleanly(
        n in 3usize..24,
        m in 3usize..24,
        angles_a in prop::collection::vec(0.0f64..std::f64::consts::TAU, 24),
        angles_b in prop::collection::vec(0.0f64..std::f64::consts::TAU, 24),
        radii_a in prop::collection::vec(5.0f64..60.0, 24),
        radii_b in prop::collection::vec(5.0f64..60.0, 24),
        dx in -80.0f64..80.0,
        dy in -80.0f64..80.0,
    ) {
        let a = star(100.0, 100.0, &angles_a[..n], &radii_a[..n]);
        let b = star(100.0 + dx, 100.0 + dy, &angles_b[..m], &radii_b[..m]);
        prop_assert!(check(&a, &b).is_ok(), "{:?}", check(&a, &b));
    }

    #[test]
    fn polygons_sharing_vertices_morph_or_fail_cleanly(
        n in 3usize..16,
        angles in prop::collection::vec(0.0f64..std::f64::consts::TAU, 16),
        radii in prop::collection::vec(5.0f64..60.0, 16),
        keep in prop::collection::vec(any::<bool>(), 16),
        scale in 0.3f64..1.7,
    ) {
        // B keeps some of A's vertices exactly and scales the others: touching outlines.
        let a = star(100.0, 100.0, &angles[..n], &radii[..n]);
        let rb: Vec<f64> = radii[..n].iter().zip(&keep).map(|(&r, &k)| if k { r } else { r * scale }).collect();
        let b = star(100.0, 100.0, &angles[..n], &rb);
        prop_assert!(check(&a, &b).is_ok(), "{:?}", check(&a, &b));
    }
}

#[test]
fn degenerate_inputs_do_not_panic() {
    let p = |x: f64, y: f64| Point::new(x, y);
    let square: Region = vec![vec![vec![
        p(0.0, 0.0),
        p(10.0, 0.0),
        p(10.0, 10.0),
        p(0.0, 10.0),
    ]]];
    let cases: Vec<Region> = vec![
        vec![],
        vec![vec![vec![p(1.0, 1.0), p(1.0, 1.0), p(1.0, 1.0)]]],
        vec![vec![vec![p(0.0, 0.0), p(5.0, 0.0), p(10.0, 0.0)]]],
        vec![vec![vec![
            p(0.0, 0.0),
            p(10.0, 10.0),
            p(10.0, 0.0),
            p(0.0, 10.0),
        ]]],
        vec![vec![vec![
            p(0.0, 0.0),
            p(10.0, 0.0),
            p(10.0, 10.0),
            p(0.0, 10.0),
        ]]],
        vec![vec![vec![
            p(10.0, 0.0),
            p(20.0, 0.0),
            p(20.0, 10.0),
            p(10.0, 10.0),
        ]]],
        vec![vec![vec![p(10.0, 10.0), p(20.0, 10.0), p(20.0, 20.0)]]],
        vec![vec![vec![
            p(5.0, 5.0),
            p(5.0 + 1e-9, 5.0),
            p(5.0, 5.0 + 1e-9),
        ]]],
    ];
    for b in &cases {
        assert!(check(&square, b).is_ok(), "{b:?}: {:?}", check(&square, b));
        assert!(check(b, &square).is_ok(), "{b:?}: {:?}", check(b, &square));
    }
}

/// Found by `polygons_sharing_vertices_morph_or_fail_cleanly`: a thin triangle and a smaller one
/// sharing one vertex, overlapping in a sliver.
#[test]
fn regression_thin_triangles_sharing_a_vertex() {
    let angles = [2.968384524912476, 0.0, 6.053286072350829];
    let a = star(100.0, 100.0, &angles, &[5.0, 5.0, 5.0]);
    let b = star(100.0, 100.0, &angles, &[1.5, 1.5, 5.0]);
    assert_eq!(check(&a, &b), Ok(()));
}

/// Found by `polygons_sharing_vertices_morph_or_fail_cleanly`: a polygon with a repeated vertex
/// and a long spike, scaled by 0.98: the part along the spike is thin but not a sliver (4 % of
/// the area), so it must not be dropped.
#[test]
fn regression_thin_spike_is_not_a_sliver() {
    let angles = [
        0.0,
        0.0,
        5.547007438260779,
        5.772884386235771,
        5.210028074521939,
    ];
    let ra = [5.0, 5.0, 5.0, 5.0, 50.1050993746438];
    let rb: Vec<f64> = ra.iter().map(|r| r * 0.9813860138430733).collect();
    assert_eq!(
        check(
            &star(100.0, 100.0, &angles, &ra),
            &star(100.0, 100.0, &angles, &rb)
        ),
        Ok(())
    );
}

/// Found by the same property: a smaller triangle inside a thin one, touching it at a vertex,
/// makes a part that runs round the whole core and touches itself there.
#[test]
fn regression_part_round_the_core_touching_itself() {
    let angles = [2.968384524912476, 0.0, 6.053286072350829];
    let a = star(100.0, 100.0, &angles, &[5.0, 5.0, 5.0]);
    let b = star(100.0, 100.0, &angles, &[0.5, 0.5, 5.0]);
    assert_eq!(check(&a, &b), Ok(()));
}

/// Found by `random_stars_morph_or_fail_cleanly`: a thin triangle against a large polygon; the
/// slivers dropped must be measured against the small shape, not the drawing.
#[test]
fn regression_small_thin_source_keeps_its_slivers() {
    let a = star(
        100.0,
        100.0,
        &[1.3399153092988407, 1.2126890490837692, 2.366805958088476],
        &[53.152008708834174, 44.81217735858378, 35.608794808820875],
    );
    let angles_b = [
        3.26583578975781,
        1.6796742415293788,
        5.141644794675738,
        1.8093156061759486,
        0.7191154678115425,
        3.258424337884675,
        3.462370444087016,
        1.869700323881184,
        4.548825086797184,
        1.151883258385242,
        5.565737133284849,
        4.512759612541428,
        5.448779500617963,
        4.961726292344795,
        4.37634472460866,
        3.112868212680498,
        0.942008489421969,
    ];
    let radii_b = [
        45.17853876265521,
        40.02481589933486,
        42.01296196442839,
        5.0,
        5.0,
        5.0,
        5.0,
        5.0,
        38.25122175471378,
        15.435107061891634,
        39.00711478597687,
        25.42358292287002,
        5.0,
        19.60471014588911,
        5.0,
        5.0,
        20.11025286695774,
    ];
    let b = star(
        100.0 - 55.8297751704679,
        100.0 + 30.57818033902889,
        &angles_b,
        &radii_b,
    );
    assert_eq!(check(&a, &b), Ok(()));
}

/// The properties above accept a clean error; this makes sure errors are not all they see:
/// overlapping random stars (a fixed pseudo-random sequence) nearly all morph.
#[test]
fn overlapping_random_stars_mostly_morph() {
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut morphed = 0;
    for _ in 0..40 {
        let mut star_of = |n: usize, dx: f64| {
            let angles: Vec<f64> = (0..n).map(|_| next() * std::f64::consts::TAU).collect();
            let radii: Vec<f64> = (0..n).map(|_| 20.0 + 40.0 * next()).collect();
            star(100.0 + dx, 100.0, &angles, &radii)
        };
        let a = star_of(12, 0.0);
        let b = star_of(12, 10.0);
        assert_eq!(check(&a, &b), Ok(()));
        morphed += usize::from(Morph::new(&a, &b, &Options::default()).is_ok());
    }
    assert!(
        morphed >= 32,
        "only {morphed} of 40 overlapping pairs morphed"
    );
}
