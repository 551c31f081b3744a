//! A committed sample of the random-pair sweep (`tests/sweep-sample.txt`: 100 pairs of the
//! icons in `tests/corpus/icons`, drawn by `cargo run --release -p svgmorph-tools --bin sweep -- --pairs 100
//! --seed 7 --write-sample tests/sweep-sample.txt FOLDERS…`), morphed with the command line's
//! defaults and measured as a player plays the written animation.
//!
//! The limits are of two kinds: targets the morph meets (end error, outside A ∪ B, fold area,
//! core coverage at least 0.99 in 99 % of pairs and 0.97 in all, monotone growth in 99 %,
//! every pair morphs, proper crossings in at most 2 %, perimeter excess at most 1.45 at the 90th
//! percentile), and a guard at today's level with a small margin for the worst perimeter excess,
//! which it does not meet yet (1.80 asked), so that a change that makes what is played
//! worse fails.

mod common;

use rayon::prelude::*;

#[path = "common/sweep.rs"]
mod sweep;

fn sample() -> Vec<sweep::Outcome> {
    let list = common::data("tests/sweep-sample.txt");
    let text = std::fs::read_to_string(&list).expect("the sweep sample");
    let pairs: Vec<(std::path::PathBuf, std::path::PathBuf)> = text
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let (a, b) = l.split_once(' ').expect("two paths a line");
            (common::data(a), common::data(b))
        })
        .collect();
    assert_eq!(pairs.len(), 100, "{}", list.display());
    pairs
        .par_iter()
        .with_max_len(1)
        .map(|(a, b)| sweep::run(a, b))
        .collect()
}

#[test]
fn what_is_played_of_random_icon_pairs_stays_clean() {
    let outcomes = sample();
    let mut failures = Vec::new();
    let morphed: Vec<&svgmorph::quality::Measures> = outcomes
        .iter()
        .filter_map(|o| o.played.as_ref().ok())
        .collect();
    for o in &outcomes {
        if let Err(e) = &o.played {
            // A refusal is one clear message from the end-frame guard, never anything else.
            if !e.contains("would be off by") {
                failures.push(format!("{} -> {}: {e}", o.a.display(), o.b.display()));
            }
        }
    }
    let count =
        |f: &dyn Fn(&svgmorph::quality::Measures) -> bool| morphed.iter().filter(|m| f(m)).count();
    let share = |k: usize| k as f64 / morphed.len() as f64;
    let mut check = |ok: bool, what: String| {
        if !ok {
            failures.push(what);
        }
    };
    // Targets met.
    // Every pair of the sample overlaps, and every one morphs: the end-frame guard refuses
    // none.
    check(
        morphed.len() == 100,
        format!("{} of 100 morph", morphed.len()),
    );
    let worst_end = morphed
        .iter()
        .map(|m| m.start_error.max(m.end_error))
        .fold(0.0, f64::max);
    check(worst_end <= 0.01, format!("end error {worst_end}"));
    let worst_outside = morphed.iter().map(|m| m.max_outside).fold(0.0, f64::max);
    check(worst_outside <= 0.01, format!("outside {worst_outside}"));
    // Fold area at most 0.1 % in 98 % of pairs (0 of the 300-pair sweep; here Tabler sign-left
    // -> Remix file-list-3-fill folds 0.11 % for a twentieth of the morph, where Depth's front
    // meets the curl's slit, and Ionicons battery-dead -> Heroicons arrow-small-down 0.15 % as
    // played, 0 in the morph, since absorbed and grown parts move in windows of their own).
    let folded = count(&|m| m.max_fold > 0.001);
    check(
        share(folded) <= 0.02,
        format!("{folded} pairs with fold area over 0.1 %"),
    );
    let worst_fold = morphed.iter().map(|m| m.max_fold).fold(0.0, f64::max);
    check(worst_fold <= 0.002, format!("fold area {worst_fold}"));
    let bare = count(&|m| m.min_core_coverage < 0.99);
    check(
        share(bare) <= 0.01,
        format!("{bare} pairs with core coverage under 0.99"),
    );
    let worst_core = morphed
        .iter()
        .map(|m| m.min_core_coverage)
        .fold(1.0, f64::min);
    check(worst_core >= 0.97, format!("core coverage {worst_core}"));
    // Monotone growth (no step back over 0.1 % of the area) in 99 % of pairs.
    let back = count(&|m| m.max_regression > 0.001);
    check(
        share(back) <= 0.01,
        format!("{back} pairs with a growth step back over 0.1 %"),
    );
    // Guards at today's level.
    let crossing = count(&|m| m.proper_crossing_frames > 0);
    check(
        share(crossing) <= 0.02,
        format!("{crossing} pairs with a proper crossing"),
    );
    let mut excess: Vec<f64> = morphed.iter().map(|m| m.max_perimeter_excess).collect();
    excess.sort_by(f64::total_cmp);
    let p90 = excess[(excess.len() - 1) * 9 / 10];
    // (The target is 1.45; measured on the outline of what is drawn, resolved on the outline
    // grid: 1.336, and 1.870 at worst, when this guard was set.)
    check(
        p90 <= 1.40,
        format!("perimeter excess, 90th percentile {p90}"),
    );
    // (The worst then: Tabler box-align-bottom-right -> help, a disc grown from a dozen
    // small cores at once.)
    check(
        excess[excess.len() - 1] <= 1.9,
        format!("perimeter excess, worst {}", excess[excess.len() - 1]),
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// What a player plays of one pair of files in the repository's folder `dir`, written with
/// the command line's defaults; the pair must morph.
fn played_in(dir: &str, a: &str, b: &str) -> svgmorph::quality::Measures {
    let file = |f: &str| common::data(&format!("{dir}/{f}"));
    sweep::run(&file(a), &file(b))
        .played
        .unwrap_or_else(|e| panic!("{a} -> {b}: {e}"))
}

/// [`played_in`] for a pair of `tests/corpus` (folder/file.svg each).
fn played(a: &str, b: &str) -> svgmorph::quality::Measures {
    played_in("tests/corpus", a, b)
}

/// [`played`] for a pair of `tests/corpus/icons`.
fn played_icons(a: &str, b: &str) -> svgmorph::quality::Measures {
    played(&format!("icons/{a}"), &format!("icons/{b}"))
}

/// Asserts both end frames of what is played are within `share` of the inputs' areas.
fn ends_within(m: &svgmorph::quality::Measures, share: f64, what: &str) {
    assert!(
        m.start_error.max(m.end_error) < share,
        "{what}: ends off by {} and {}",
        m.start_error,
        m.end_error
    );
}

/// Asserts what is played is clean: no proper crossing, the core covered to 0.99, no step
/// back or fold over 0.1 %.
fn clean(m: &svgmorph::quality::Measures, what: &str) {
    assert_eq!(m.proper_crossing_frames, 0, "{what}: crossings");
    assert!(
        m.min_core_coverage >= 0.99,
        "{what}: core {}",
        m.min_core_coverage
    );
    assert!(
        m.max_regression <= 0.001,
        "{what}: step back {}",
        m.max_regression
    );
    assert!(m.max_fold <= 0.001, "{what}: fold {}", m.max_fold);
}

/// Plays `a` into `b` (files of `tests/data`) and asserts what is played is clean and both
/// its ends within 0.2 % of the inputs.
fn data_plays_clean(a: &str, b: &str) {
    let m = played_in("tests/data", a, b);
    clean(&m, &format!("{a} -> {b}"));
    ends_within(&m, 0.002, &format!("{a} -> {b}"));
}

/// Plays `a` into `b` (icons of `tests/corpus/icons`) and asserts what is played is clean.
fn plays_clean(a: &str, b: &str) {
    clean(&played_icons(a, b), &format!("{a} -> {b}"));
}

#[test]
fn a_part_round_a_core_ring_grows_from_both_sides_of_its_slit_alike() {
    // A toggle switch (a pill round a round hole) into a fast-forward button (a rounded
    // square): the part that grows round the pill is opened by a slit at its top left, and its
    // outer ring is farthest from the pill beside the slit. Split there, almost all of the
    // button was matched with the first half of the pill: the pill's far end slid round to
    // the slit, cutting across the core (0.953 as played).
    data_plays_clean(
        "mdi-toggle-switch.svg",
        "bootstrap-fast-forward-btn-fill.svg",
    );
}

#[test]
fn a_part_whose_outline_touches_itself_has_depth_paths_through_the_touch_point() {
    // Bootstrap's x-circle into Simple Icons' serverless mark (three slanted bars): a part of
    // the disc that sinks has an outline that touches itself, so its triangulation is two
    // pieces that share a point, and a vertex of one had no path to its foot on C_in in the
    // other. Without depth paths the part sank by boundary paths that bared the core (0.950
    // as played).
    data_plays_clean("bootstrap-x-circle-fill.svg", "simple-icons-serverless.svg");
}

#[test]
fn a_hole_in_a_pocket_of_a_growing_part_keeps_the_part_off_the_core() {
    // Octicons' iterations (a ring open at an arrow) into Bootstrap's slashed square: the part
    // is the square round the whole ring, and the slash, a hole in it, lies in the ring's
    // pocket, which opens away from it. Every straight slit from the slash to the square
    // crossed the ring (the core): the part's outline crossed itself, it could not be
    // triangulated, and it grew by straight paths across the core (0.113 as played). The slit
    // bends out through the pocket's mouth instead.
    data_plays_clean(
        "octicons-iterations-24.svg",
        "bootstrap-slash-square-fill.svg",
    );
}

#[test]
fn holes_that_touch_at_corners_are_joined_where_their_corners_nest() {
    // Octicons' stop sign into MDI's zipped folder: the zip is one hole that touches itself
    // at the corners of its teeth, and it touches the ring already opened there. Joined at
    // the first pass of the point, not the one whose corner holds the hole's, the part's
    // outline crossed itself at the corner: earcut covered four teeth with triangles, the
    // part had no depth paths, and it grew by projection paths that folded (125 crossing
    // instants, fold 2.9 % as played).
    data_plays_clean("octicons-stop-24.svg", "mdi-folder-zip.svg");
}

#[test]
fn a_c_out_cut_short_at_a_touch_point_is_tried_again_to_the_pass_into_c_in() {
    // Tabler's rounded square round a chevron into Heroicons' battery: a part's outline
    // passes v_I1 twice (a hole joined at a point of the core ring), and its C_out, ended at
    // the first pass, left the source off by 6.0 % (refused; the one refusal of 1,500 random
    // pairs across all six folders). Ending every C_out at the pass that goes on into C_in
    // breaks other pairs, so it is tried only where the first rule would be refused.
    let m = played_icons(
        "tabler/square-rounded-chevron-up.svg",
        "heroicons/battery-100.svg",
    );
    ends_within(&m, 0.002, "square-rounded-chevron-up -> battery-100");
    clean(&m, "square-rounded-chevron-up -> battery-100");
}

#[test]
fn the_last_refusal_of_the_icon_sweep_morphs() {
    // Tabler's badge round a trapezoid hole into a die round a dot inside that hole: the part
    // that fills the hole round the dot was an island that filled the dot at the start (source
    // off by 2.9 %, refused); it grows from the hole's outline in to the dot.
    let m = played_icons("tabler/brand-bitbucket.svg", "tabler/dice-1.svg");
    ends_within(&m, 0.002, "brand-bitbucket -> dice-1");
    assert!(m.min_core_coverage >= 0.99, "core {}", m.min_core_coverage);
}

#[test]
fn a_front_that_crosses_the_core_briefly_loses_the_choice() {
    // Remix's skip-down into Tabler's layout-bottombar-collapse: the box frame grows round
    // the bar; on boundary paths its outline ran straight across the bar for three
    // thousandths of the morph, between the ten instants auto scored (core 0.62 as played).
    let m = played_icons(
        "remixicon/skip-down-fill.svg",
        "tabler/layout-bottombar-collapse.svg",
    );
    assert!(m.min_core_coverage >= 0.97, "core {}", m.min_core_coverage);
    assert!(m.max_regression <= 0.001, "step back {}", m.max_regression);
}

#[test]
fn a_part_whose_resampled_outline_would_cross_itself_still_sinks_by_depth() {
    // Tabler's bone into Heroicons' magnifying glass: where the outlines run 0.003 apart at
    // the top of the glass, one knob's outline folds back on itself in a Z too short for
    // resampling's pins, and resampling cut across the fold. The part could not be
    // triangulated, so depth and taut paths were no candidates, and the projection auto took
    // (scoring 5.1) left the core's upper arc bare for half the morph (core 0.63 as played).
    let m = played_icons("tabler/bone.svg", "heroicons/magnifying-glass.svg");
    assert!(m.min_core_coverage >= 0.97, "core {}", m.min_core_coverage);
    assert_eq!(m.proper_crossing_frames, 0);
}

#[test]
fn straight_lines_that_would_still_cross_get_keyframes_past_the_budget() {
    // Ionicons' arrow-down-circle into Remix's wechat-pay: at 60 keyframes fronts sliding
    // along a neighbour's outline still cut across it between keyframes in 11 of the 237
    // instants measured; the keyframes past the budget that go to crossing intervals alone
    // (and steps where an interval is shorter than a display frame) leave none.
    let m = played_icons(
        "ionicons/arrow-down-circle.svg",
        "remixicon/wechat-pay-fill.svg",
    );
    assert_eq!(m.proper_crossing_frames, 0);
    // Ionicons' rose into Heroicons' currency-bangladeshi: an interval 1/1,500 of the morph
    // long still crossed after five halvings (5 crossing instants), and while crossing
    // intervals came first an even interval that cut across the core was never halved
    // (core 0.979 as played, 0.9999 in the model).
    plays_clean("ionicons/rose.svg", "heroicons/currency-bangladeshi.svg");
}

#[test]
fn slivers_a_moved_shape_leaves_do_not_count_as_growth() {
    // Remix's arrow-left turned onto arrow-right-down: the turned source covers the
    // destination but for slivers of 5 × 10⁻⁶ of their union, and rounding the written
    // numbers made the slivers' "growth" step back by 61 % of their area.
    plays_clean(
        "remixicon/arrow-left-fill.svg",
        "remixicon/arrow-right-down-fill.svg",
    );
}

#[test]
fn parts_no_single_cut_takes_apart_still_morph() {
    // Ionicons' diamond into Tabler's sign-left: the sign's bar and post minus the diamond is
    // one part attached to four facets; the cut between its first two stretches ran along the
    // outline both ways, and the pair was refused ("attached along 4 stretches"). A cut
    // between the next two stretches takes it apart.
    for (a, b) in [
        ("ionicons/diamond.svg", "tabler/sign-left.svg"),
        ("tabler/sign-left.svg", "ionicons/diamond.svg"),
    ] {
        plays_clean(a, b);
    }
    // Remix's heavy-showers into Heroicons' globe: the cloud minus the globe's cells is a
    // lattice round nine of them, where the region nearest one cell is bounded by several
    // midlines at once (refused, "attached along 12 stretches"); and a piece of it round a
    // cell also owns a core triangle of three edges that touches the cell at a point, which
    // it now leaves as shared outline.
    plays_clean(
        "remixicon/heavy-showers-fill.svg",
        "heroicons/globe-alt.svg",
    );
}

#[test]
fn a_step_back_between_the_scored_instants_loses_the_choice() {
    // Remix's folder-close into mail-forbid: auto took boundary paths for one part on a
    // score of 0.0017, and its growth stepped back by 3.9 % of the union between the fifty
    // instants it was scored at. The winner's enclosed area is now looked at 400 times.
    plays_clean(
        "remixicon/folder-close-fill.svg",
        "remixicon/mail-forbid-fill.svg",
    );
}

#[test]
fn a_slit_from_a_point_the_outline_passes_twice_leaves_from_the_right_pass() {
    // Heroicons' eye-slash into Remix's shadow: the shadow minus the eye has holes whose
    // shortest slits start where earlier slits meet the outline. One left from the wrong pass
    // through that point, the ring crossed itself there, no cut could be triangulated, and
    // the part kept one of its seven runs (170 crossing instants, core 0.846, fold 8.9 %).
    plays_clean("heroicons/eye-slash.svg", "remixicon/shadow-fill.svg");
}

#[test]
fn a_hole_is_joined_by_a_slit_that_leaves_it_away_from_the_core() {
    // Remix's truck into Heroicons' chevron: the truck's cab, right of the chevron, has its
    // window as a hole. The shortest slit ran from the window up to the body's corner, between
    // the window and the chevron, so the cab above the window sank round the window's far
    // side; its vertices bunched at the window's corner and one edge cut across the chevron's
    // bend (core 0.966 as played around t = 0.52, a step back of 0.4 %).
    plays_clean("remixicon/truck-fill.svg", "heroicons/chevron-right.svg");
}

#[test]
fn holes_of_a_part_cut_apart_are_slit_away_from_the_core() {
    // Remix's long arrow into Heroicons' chat bubble with three dots: the bubble minus the
    // arrow is attached along the arrow and round the dot the arrowhead reaches. The shortest
    // slits joined each dot to the next, along the arrow: the part beyond them grew round the
    // dots, and what was played crossed itself at 56 instants, folded 0.8 % and bared the
    // core to 0.979. Each dot now leaves upward, away from the arrow.
    plays_clean(
        "remixicon/arrow-right-long-fill.svg",
        "heroicons/chat-bubble-left-ellipsis.svg",
    );
}

#[test]
fn a_vertex_passes_each_corner_of_its_path_as_the_front_reaches_it() {
    // Remix's takeaway scooter into its left chevron: the box on the scooter's back, with a
    // slot as its hole, sinks into the chevron. The slot's bottom corner takes a path along
    // the slot's bottom edge, round the slot's far corner, to its foot: that corner is less
    // deep than what is left of the path after it. Timed by the length of its path, the vertex
    // reached it before the front and ran through its neighbours still waiting on that edge
    // (a fold of 0.15 % as played). Timed by the depth of the points it passes, it does not.
    plays_clean(
        "remixicon/takeaway-fill.svg",
        "remixicon/arrow-left-s-fill.svg",
    );
    // Ionicons' radio into Heroicons' map: the same along the radio's arcs, a fold of 1.3 %
    // and 94 instants that crossed as played.
    let m = played_icons("ionicons/radio.svg", "heroicons/map.svg");
    assert!(m.max_fold <= 0.001, "fold {}", m.max_fold);
}

#[test]
fn a_straight_line_that_would_bare_the_core_gets_keyframes_past_the_budget() {
    // Ionicons' closed-captioning badge into its open lock: the budget of keyframes went where
    // vertices stray farthest, and one interval of the first, even ones was left whose straight
    // line cut 8 % off the core (covered 0.922 as played, 0.998 in the morph). Past the budget,
    // a line that covers a core less than the morph does gets keyframes too.
    plays_clean(
        "ionicons/logo-closed-captioning.svg",
        "ionicons/lock-open.svg",
    );
}

#[test]
fn an_overlay_that_splits_segments_again_and_again_still_finishes() {
    // Heroicons' cursor with rays into its document with a plus: auto scores Perimeter's
    // candidate for one part by overlaying its outline, which runs along C_in, with the
    // part. i_overlay's exact engine at its default precision split those segments round
    // after round (9 s an overlay), its memory growing by gigabytes, and the morph did not
    // finish in minutes (a sweep of 300 pairs stalled on it). At a precision that widens its
    // snapping faster it takes under a second (the bench `morph/cursor-arrow-rays ->
    // document-plus`), and the morph plays clean.
    plays_clean(
        "heroicons/cursor-arrow-rays.svg",
        "heroicons/document-plus.svg",
    );
}

#[test]
fn an_overlap_that_repeats_a_vertex_still_cuts_each_part_right() {
    // Ionicons' markdown logo into Tabler's rounded square round a G: the overlay gave the core
    // and a part of A − B one vertex twice over (an edge of no length, where the M's diagonal
    // meets the G's inner arc), and the part's C_out was walked from the wrong copy, back along
    // its C_in: a part of no area, the source off by 1.4 %, refused.
    let m = played_icons(
        "ionicons/logo-markdown.svg",
        "tabler/square-rounded-letter-g.svg",
    );
    ends_within(&m, 0.005, "logo-markdown -> square-rounded-letter-g");
    clean(&m, "logo-markdown -> square-rounded-letter-g");
}

#[test]
fn a_hole_of_a_part_whose_outer_chain_is_one_edge_is_kept() {
    // Tabler's rounded square round two chevrons into Heroicons' scissors: the blades' part
    // round the pivot (a hole of B inside A) is bordered by the core all round but for one
    // edge, its C_out. A slit had no vertex of that edge to leave from, the hole was dropped,
    // and the part filled the pivot at the end: the destination off by 1.3 %, refused.
    let m = played_icons(
        "tabler/square-rounded-chevrons-left.svg",
        "heroicons/scissors.svg",
    );
    ends_within(&m, 0.005, "square-rounded-chevrons-left -> scissors");
    assert!(m.min_core_coverage >= 0.99, "core {}", m.min_core_coverage);
}

#[test]
fn a_cut_along_another_stretch_of_the_core_still_leaves_c_out_outward() {
    // Icons of different sets and sizes, a sample across the corpus's Font Awesome and
    // Phosphor folders and two icon sets: a piece cut along a chord that runs on another
    // stretch of the core (a hole's edge; a slit along the core ring) has core edges on both
    // sides of v_I0, and its C_out was walked along C_in: a piece of no area, the source off
    // by 10.1 % (Font Awesome square -> Ionicons open) and 6.4 % (Tabler caravan -> Phosphor
    // butterfly-fill), refused. C_out now leaves v_I0 the other way from C_in.
    for (a, b) in [
        ("fontawesome/square.svg", "icons/ionicons/open.svg"),
        ("icons/tabler/caravan.svg", "phosphor/butterfly-fill.svg"),
    ] {
        let m = played(a, b);
        ends_within(&m, 0.005, &format!("{a} -> {b}"));
        assert!(
            m.min_core_coverage >= 0.99,
            "{a} -> {b}: core {}",
            m.min_core_coverage
        );
    }
}

#[test]
fn a_core_ring_a_piece_runs_round_is_attached_from_its_slit() {
    // Font Awesome's fish into Heroicons' four bars: a piece of the part round the two middle
    // bars runs round one bar's whole ring, joined to it by a slit, and touches the ring again
    // from outside where a cut ends. The ring was attached from that second point, and the
    // piece's C_out walked back along the bar: the source off by 22.3 %, refused. It is
    // attached from the slit's foot, where the outline leaves the ring. It does not yet play
    // clean: the core as played goes down to 0.907 (a guard at that level).
    let m = played("fontawesome/fish.svg", "icons/heroicons/bars-4.svg");
    ends_within(&m, 0.005, "fish -> bars-4");
    assert!(m.min_core_coverage >= 0.9, "core {}", m.min_core_coverage);
}

#[test]
fn a_part_with_a_hole_round_the_only_core_ring_keeps_the_hole() {
    // Remix's small left arrow into its truck: the arrow is the only core ring, and the one
    // part (the truck beyond it) runs round it, touching itself, with a hole of its own (the
    // window). It was taken for one shape inside the other, whose part's only hole is the core
    // ring, and the window was dropped: the destination off by 16.0 %, refused. It morphs now,
    // but not clean: the part folds over 4.2 % of A ∪ B early on (a guard at that level).
    let m = played_icons(
        "remixicon/arrow-left-s-fill.svg",
        "remixicon/truck-fill.svg",
    );
    ends_within(&m, 0.005, "arrow-left-s-fill -> truck-fill");
    assert!(m.min_core_coverage >= 0.99, "core {}", m.min_core_coverage);
    assert!(m.max_fold <= 0.05, "fold {}", m.max_fold);
}

#[test]
fn a_part_with_a_lobe_hung_on_a_point_its_outline_passes_twice_morphs() {
    // Simple Icons' HTML Academy shield into Matternet's hexagons: a small part's outline
    // passes one point twice, and earcut triangulated the lobe between the passes as a piece
    // of its own that holds only one of them, so the distances inside the part never reached
    // the lobe. Its depth came out infinite, every grown part's window of time came out NaN,
    // and the pair was refused (the source off by 1.8 %).
    data_plays_clean("simple-icons-htmlacademy.svg", "simple-icons-matternet.svg");
}

#[test]
fn a_part_in_pieces_that_meet_only_through_others_sinks_by_depth() {
    // MDI's pencil outline into Octicons' speech bubble: the pencil's part touches itself at
    // many points, and earcut triangulated it as pieces, some of which meet only by way of
    // others. Paths were found only between pieces that meet, so depth paths failed and the
    // part sank by projection paths that cut across the core (0.959 as played).
    data_plays_clean("mdi-rename-outline.svg", "octicons-chat-24.svg");
}

#[test]
fn a_lobe_hung_on_a_point_passed_twice_is_not_cut_off_as_the_morph_starts() {
    // Bootstrap's turn-right sign into Simple Icons' Interaction Design Foundation logo: a
    // part that sinks has a lobe hung on a point its outline passes twice. Its depth paths
    // barely move at the start, but the two passes of the point part by a hair, their edges
    // cross, and the repair of small loops took the lobe for one and pulled it to the
    // crossing at once: a vertex leapt 1.6 units between t = 0 and t = 0.00001 and the lobe
    // lay folded over the fill (0.7 % of the area) from then on.
    let file = |f: &str| common::data(&format!("tests/data/{f}"));
    let a = svgmorph::input::load(&file("bootstrap-sign-turn-right-fill.svg")).unwrap();
    let mut b =
        svgmorph::input::load(&file("simple-icons-interactiondesignfoundation.svg")).unwrap();
    svgmorph::input::place(&a, &mut b);
    let m = svgmorph::Morph::new(&a.region, &b.region, &svgmorph::Options::default()).unwrap();
    let (start, soon) = (m.rings_at(0.0), m.rings_at(1e-5));
    let leap = start
        .iter()
        .zip(&soon)
        .flat_map(|(r, s)| r.iter().zip(s).map(|(p, q)| p.distance(*q)))
        .fold(0.0, f64::max);
    assert!(leap < 0.01, "a vertex leaps {leap} as the morph starts");
    assert!(
        svgmorph::quality::fold_area(&soon) < 1e-3,
        "folded as it starts"
    );
}
