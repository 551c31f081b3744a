//! The corpus pairs: the paper's case (pairs whose `needs` is empty) must meet the quality
//! measures on every keyframe; every other pair must morph with exact ends and no
//! self-intersecting keyframe, or (bad inputs only) fail with a clear error.

mod common;

use rayon::prelude::*;
use svgmorph::geometry::{rectangle, Point, Region, Ring};
use svgmorph::quality::{frames_at, summarize};
use svgmorph::{key_times, Easing};

/// The keyframes `svgmorph A B -o anim.svg` writes by default, plus a fine uniform sampling.
fn instants() -> Vec<f64> {
    let mut ts: Vec<f64> = key_times(30)
        .into_iter()
        .map(|x| Easing::EaseInOut.apply(x))
        .collect();
    ts.extend((1..60).map(|i| i as f64 / 60.0));
    ts.sort_by(f64::total_cmp);
    ts.dedup();
    ts
}

#[test]
fn paper_case_pairs_meet_the_quality_measures() {
    let pairs: Vec<_> = common::pairs()
        .into_iter()
        .filter(|p| p.needs.is_empty())
        .collect();
    assert_eq!(
        pairs.len(),
        6,
        "pairs.json changed: expected six pairs without needs"
    );
    let mut failures = Vec::new();
    for pair in &pairs {
        let (m, ..) = common::morph(pair).unwrap_or_else(|e| panic!("{}: {e}", pair.name()));
        let fs = frames_at(&m, &instants());
        let s = summarize(&m, &fs);
        let mut bad = Vec::new();
        if s.start_error > 0.005 {
            bad.push(format!(
                "t=0 differs from the source by {:.4}",
                s.start_error
            ));
        }
        if s.end_error > 0.005 {
            bad.push(format!(
                "t=1 differs from the destination by {:.4}",
                s.end_error
            ));
        }
        if !s.constant_structure {
            bad.push("vertex count changes".into());
        }
        let crossing: Vec<String> = fs
            .iter()
            .filter(|f| f.crossings > 0)
            .map(|f| format!("{:.3}", f.t))
            .collect();
        if !crossing.is_empty() {
            bad.push(format!("self-intersecting at t = {}", crossing.join(", ")));
        }
        if s.min_core_coverage < 0.99 {
            bad.push(format!("core coverage falls to {:.4}", s.min_core_coverage));
        }
        if !bad.is_empty() {
            failures.push(format!("{}: {}", pair.name(), bad.join("; ")));
        }
    }
    assert!(failures.is_empty(), "\n{}", failures.join("\n"));
}

#[test]
fn nested_and_separate_shapes_morph_with_exact_ends() {
    for pair in common::pairs()
        .into_iter()
        .filter(|p| p.category == "contained" || p.category == "no-overlap")
    {
        let (m, ..) = common::morph(&pair).unwrap_or_else(|e| panic!("{}: {e}", pair.name()));
        let fs = frames_at(&m, &instants());
        let s = summarize(&m, &fs);
        assert!(s.constant_structure, "{}", pair.name());
        assert!(
            s.start_error < 0.005 && s.end_error < 0.005,
            "{}: {s:?}",
            pair.name()
        );
        assert_eq!(s.self_intersecting, 0, "{}: {s:?}", pair.name());
    }
}

#[test]
fn other_pairs_morph_exactly_or_fail_with_a_message() {
    for pair in common::pairs().into_iter().filter(|p| !p.needs.is_empty()) {
        match common::morph(&pair) {
            Ok((m, ..)) => {
                let fs = frames_at(&m, &instants());
                let s = summarize(&m, &fs);
                assert!(s.constant_structure, "{}", pair.name());
                assert!(
                    s.start_error < 0.005 && s.end_error < 0.005,
                    "{}: {s:?}",
                    pair.name()
                );
                let crossing: Vec<String> = fs
                    .iter()
                    .filter(|f| f.crossings > 0)
                    .map(|f| format!("{:.3}", f.t))
                    .collect();
                assert!(
                    crossing.is_empty(),
                    "{}: self-intersecting at t = {}",
                    pair.name(),
                    crossing.join(", ")
                );
            }
            Err(e) => {
                // Every pair but the bad inputs morphs: several stretches, pinches and parts
                // round pieces of the core included.
                assert_eq!(pair.category, "bad-input", "{}: {e}", pair.name());
                // The command line names the files; tests/cli.rs checks that.
                let msg = e.to_string();
                assert!(
                    !msg.is_empty() && !msg.contains('\n'),
                    "{}: {msg:?}",
                    pair.name()
                );
            }
        }
    }
}

#[test]
fn a_ring_shaped_island_retracts_without_crossing_itself() {
    // A disc inside a square frame that does not touch it (resvg's test files all carry such a
    // frame): the frame is an island with a hole, joined by a slit, and shrinks to a point.
    let a: Region = vec![vec![disc(50.0)], square_frame(10.0)];
    let b: Region = vec![vec![disc(60.0)]];
    for (from, to) in [(&a, &b), (&b, &a)] {
        let s = measured(from, to);
        assert_eq!(s.self_intersecting, 0, "{s:?}");
        assert!(s.max_outside < 1e-6, "{s:?}");
    }
}

#[test]
fn a_part_round_a_piece_of_core_grows_round_it_without_biting_it() {
    // A square inside a disc, beside another square that sticks out of it: the disc's part
    // round the inner square is cut from the rest and attached round the whole square. Its
    // C_out must run round the square the same way as its C_in, or the paths cross the
    // square and bite it (core coverage fell to 0.32).
    let mut a: Region = rectangle(80.0, 80.0, 120.0, 120.0);
    a.extend(rectangle(20.0, 80.0, 60.0, 120.0));
    let s = measured(&a, &vec![vec![disc(60.0)]]);
    assert!(s.min_core_coverage > 0.99, "{s:?}");
}

#[test]
fn a_part_attached_along_a_hole_of_its_own_morphs() {
    // A square frame and a disc that reaches into it from its hole but not to its outer edge:
    // the frame's part outside the disc touches the core only along its hole (refused as
    // "could not be cut at its intersection vertices" before).
    let frame: Region = vec![square_frame(40.0)];
    let b: Region = vec![vec![disc(70.0)]];
    measured(&frame, &b);
    measured(&b, &frame);
}

#[test]
fn a_cut_never_runs_round_a_corner_of_the_core() {
    // Two squares whose inner corners a disc covers: the disc's part between them is cut
    // apart, and the shortest cut would run round a square's corner, leaving a piece pinched
    // at that corner whose paths tangle (core coverage 0.63; 0.71 in resvg's
    // enable-background tests, from which this is taken).
    let mut a: Region = rectangle(20.0, 20.0, 80.0, 80.0);
    a.extend(rectangle(20.0, 120.0, 80.0, 180.0));
    let s = measured(&a, &vec![vec![disc(60.0)]]);
    assert!(s.min_core_coverage > 0.99, "{s:?}");
    assert_eq!(s.self_intersecting, 0, "{s:?}");
}

#[test]
fn a_part_round_a_whole_ring_of_the_core_never_leaves_it_bare() {
    // In otter -> shrimp one absorbed part is attached round the whole outline of a piece of
    // core. Perimeter along the boundary bunched all its vertices at v_I for an instant between
    // the instants `auto` scores at, and the piece was bare (core coverage 0.936).
    let pair = common::pairs()
        .into_iter()
        .find(|p| p.a.ends_with("otter.svg") && p.b.ends_with("shrimp.svg"))
        .expect("otter -> shrimp is in pairs.json");
    let (m, ..) = common::morph(&pair).unwrap();
    let ts: Vec<f64> = (0..=400).map(|k| k as f64 / 400.0).collect();
    let s = summarize(&m, &frames_at(&m, &ts));
    assert!(s.min_core_coverage > 0.99, "{s:?}");
}

#[test]
fn a_part_round_the_core_is_scored_as_it_is_drawn() {
    // resvg's clip-path-with-transform draws a large tilted square (its clip path ignored)
    // round the disc. Taut Perimeter paths fold hairlines along the disc that the frames'
    // untangling removes; scored with them left in, they lost to Projection, which let the
    // whole disc go bare (core coverage 0.035).
    let a = corpus("resvg-tests/masking/clipPath/clip-path-with-transform.svg");
    let mut b = svgmorph::input::load(&common::data("tests/data/disc.svg")).unwrap();
    let a = svgmorph::input::load(&a).unwrap();
    svgmorph::input::place(&a, &mut b);
    let s = measured(&a.region, &b.region);
    assert!(s.min_core_coverage > 0.95, "{s:?}");
}

/// The morph of two corpus files, placed as the command line places them.
fn morph_files(a: &str, b: &str) -> svgmorph::Result<svgmorph::Morph> {
    let a = svgmorph::input::load(&corpus(a))?;
    let mut b = svgmorph::input::load(&corpus(b))?;
    svgmorph::input::place(&a, &mut b);
    svgmorph::Morph::new(&a.region, &b.region, &svgmorph::Options::default())
}

/// Asserts that two corpus files morph with exact ends, no self-crossing keyframe and the
/// core kept, over the default keyframes and a fine sampling.
fn morphs_well(a: &str, b: &str) {
    let m = morph_files(a, b).unwrap_or_else(|e| panic!("{a} -> {b}: {e}"));
    let s = summarize(&m, &frames_at(&m, &instants()));
    assert!(s.start_error < 0.005 && s.end_error < 0.005, "{s:?}");
    assert_eq!(s.self_intersecting, 0, "{s:?}");
    assert!(s.min_core_coverage > 0.99, "{s:?}");
}

#[test]
fn a_part_with_holes_attached_along_several_stretches_is_cut_apart() {
    // cat -> droplet: a part with a hole of its own, attached along two stretches of its
    // outline, was left whole ("attached along 2 separate stretches").
    morphs_well("fontawesome/cat.svg", "fontawesome/droplet.svg");
}

#[test]
fn a_gap_closed_off_between_pieces_of_core_grows_as_an_island() {
    // plus -> fish: a piece of A - K bounded all round by two components of the core that
    // touch. No stretch of it belongs to one core ring; it shrinks to a point inside it.
    morphs_well("fontawesome/plus.svg", "fontawesome/fish.svg");
}

#[test]
fn a_hole_pinched_open_onto_the_outline_closes_as_an_island() {
    // droplet -> hand: the droplet's highlight is a hole, and the hand's outline touches it,
    // so the hole is no hole of the core but a piece of B - K bounded by the core all round,
    // on part of one ring. It was grown from its own outline to its own outline, so the hole
    // stayed open (the destination off by 7 %, refused).
    morphs_well("fontawesome/droplet.svg", "fontawesome/hand.svg");
    morphs_well("fontawesome/hand.svg", "fontawesome/droplet.svg");
}

#[test]
fn holes_that_touch_are_joined_where_they_touch() {
    // The bowtie's two triangles meet at a point; inside the circle they are two holes of the
    // part that touch. Each had a slit of its own to the outline, and no cut could part the
    // two stretches that ran along both slits. The second is joined to the first where they
    // touch, a pinch of the core where cutting apart starts.
    morphs_well("fontawesome/circle.svg", "synthetic/bowtie.svg");
    morphs_well("synthetic/bowtie.svg", "fontawesome/circle.svg");
}

#[test]
fn every_ordered_pair_of_the_font_awesome_icons_morphs() {
    // Far more pairs than pairs.json names: 702. Each morphs with exact ends and one command
    // structure, or fails with a one-line message; all of them morph now. Half way, at most
    // one pair (both ways) crosses itself: the hand pointing up and the star, where a grown
    // part's front meets a finger of core round which its depth paths run on either side.
    let files = common::files::svg_files(&corpus("fontawesome"));
    let name =
        |p: &std::path::Path| format!("fontawesome/{}", p.file_name().unwrap().to_string_lossy());
    let pairs: Vec<(String, String)> = files
        .iter()
        .flat_map(|a| {
            files
                .iter()
                .filter(move |b| *b != a)
                .map(move |b| (name(a), name(b)))
        })
        .collect();
    // Each pair: whether it crosses itself half way, or the message it was refused with.
    let outcomes: Vec<(String, Result<bool, String>)> = pairs
        .par_iter()
        .with_max_len(1)
        .map(|(a, b)| {
            let pair = format!("{a} -> {b}");
            let outcome = morph_files(a, b).map_err(|e| e.to_string()).map(|m| {
                let s = summarize(&m, &frames_at(&m, &[0.0, 0.5, 1.0]));
                assert!(s.constant_structure, "{pair}");
                assert!(s.start_error < 0.01 && s.end_error < 0.01, "{pair}: {s:?}");
                s.self_intersecting > 0
            });
            (pair, outcome)
        })
        .collect();
    let (mut morphed, mut refused) = (0, 0);
    let mut crossing: Vec<&str> = Vec::new();
    for (pair, outcome) in &outcomes {
        match outcome {
            Ok(crosses) => {
                if *crosses {
                    crossing.push(pair);
                }
                morphed += 1;
            }
            Err(msg) => {
                assert!(!msg.is_empty() && !msg.contains('\n'), "{msg:?}");
                refused += 1;
            }
        }
    }
    assert_eq!(morphed + refused, 702, "the Font Awesome folder changed");
    assert_eq!(morphed, 702, "{morphed} of 702 morph");
    assert!(
        crossing.len() <= 2,
        "cross themselves half way: {crossing:?}"
    );
}

#[test]
fn a_frame_round_a_disc_in_its_hole_morphs_pole_on_pole() {
    // The disc sits in the frame's hole: their centroids coincide and still do not overlap.
    let frame = vec![square_frame(10.0)];
    let disc = vec![vec![disc(60.0)]];
    for (a, b) in [(&frame, &disc), (&disc, &frame)] {
        let m = svgmorph::Morph::new(a, b, &svgmorph::Options::default()).unwrap();
        assert!(
            m.offset().hypot() > 1.0,
            "moved to overlap: {:?}",
            m.offset()
        );
        let s = measured(a, b);
        assert_eq!(s.self_intersecting, 0, "{s:?}");
        assert!(s.min_core_coverage > 0.99, "{s:?}");
        assert!(s.max_outside < 0.01, "{s:?}");
    }
    let strict = svgmorph::Options::default().with_strict(true);
    assert!(svgmorph::Morph::new(&frame, &disc, &strict).is_err());
}

#[test]
fn a_finely_drawn_pair_morphs_at_the_default_density() {
    // A disc and a five-pointed star crossing it, 20,000 vertices each, resampled to about
    // 500: where the outlines cross, their vertices a fraction of the spacing apart are all
    // pinned, and must not take the pieces of the arcs between the crossings.
    let ring = |radius: &dyn Fn(f64) -> f64| -> Ring {
        (0..20_000)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / 20_000.0;
                let r = radius(t);
                Point::new(100.0 + r * t.cos(), 100.0 + r * t.sin())
            })
            .collect()
    };
    let disc = vec![vec![ring(&|_| 50.0)]];
    let star = vec![vec![ring(&|t| 50.0 + 22.0 * (5.0 * t + 0.3).sin())]];
    for (a, b) in [(&disc, &star), (&star, &disc)] {
        let s = measured(a, b);
        assert_eq!(s.self_intersecting, 0, "{s:?}");
        assert!(s.min_core_coverage > 0.99, "{s:?}");
    }
}

fn corpus(path: &str) -> std::path::PathBuf {
    common::corpus().join(path)
}

/// The measures of the morph of `a` into `b` over 21 keyframes, checked for one command
/// structure and exact end frames.
fn measured(a: &Region, b: &Region) -> svgmorph::quality::Measures {
    let m = svgmorph::Morph::new(a, b, &svgmorph::Options::default()).unwrap();
    let ts: Vec<f64> = (0..=20).map(|k| k as f64 / 20.0).collect();
    let s = summarize(&m, &frames_at(&m, &ts));
    assert!(s.constant_structure, "{s:?}");
    assert!(s.start_error < 0.005 && s.end_error < 0.005, "{s:?}");
    s
}

/// A disc of radius `r` round (100, 100), 96 vertices.
fn disc(r: f64) -> Ring {
    (0..96)
        .map(|i| {
            let a = i as f64 / 96.0 * std::f64::consts::TAU;
            Point::new(100.0 + r * a.cos(), 100.0 + r * a.sin())
        })
        .collect()
}

/// The square 0..200 with the square `inset`..200 − `inset` cut out of it: a shape with a hole.
fn square_frame(inset: f64) -> Vec<Ring> {
    let mut hole = rectangle(inset, inset, 200.0 - inset, 200.0 - inset)[0][0].clone();
    hole.reverse();
    vec![rectangle(0.0, 0.0, 200.0, 200.0)[0][0].clone(), hole]
}
