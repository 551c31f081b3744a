//! Similar shapes move (issue: rotation, scale and translation as motion): an icon into a
//! turned, scaled or moved copy of itself is carried there, every in-between (as a player plays
//! the written file) lying on the source carried by the interpolated similarity; dissimilar
//! pairs are written exactly as without motion.

mod common;

use common::motion::{as_region, copy_of, end_errors, iou, worst_played_iou};
use rayon::prelude::*;
use svgmorph::output::smil::Animation;
use svgmorph::quality::played;
use svgmorph::{Motion, Options, Scene};

/// A pair of pairs.json, read and placed as the command line does.
fn scene_of(pair: &common::Pair) -> Scene {
    let corpus = common::corpus();
    Scene::load(
        &corpus.join(&pair.a),
        &corpus.join(&pair.b),
        svgmorph::input::Scale::Fit,
    )
    .unwrap()
}

/// Icons from each set, with holes, several pieces and thin strokes among them.
const ICONS: [&str; 7] = [
    "icons/heroicons/cog.svg",
    "fontawesome/fish.svg",
    "icons/heroicons/arrow-small-up.svg",
    "icons/heroicons/squares-plus.svg",
    "icons/tabler/bone.svg",
    "icons/remixicon/arrow-left-fill.svg",
    "icons/ionicons/close.svg",
];

/// Copies: turned by 90°, 180°, −45° with scale 0.6, scaled by 0.5, by 2.5 with a turn, by 0.3
/// and by 3 with turns, moved and turned twice (about the viewBox's centre (c, c)).
fn transforms(c: f64) -> Vec<String> {
    vec![
        format!("rotate(90 {c} {c})"),
        format!("rotate(180 {c} {c})"),
        format!("translate({c} {c}) rotate(-45) scale(0.6) translate(-{c} -{c})"),
        format!("translate({c} {c}) scale(0.5) translate(-{c} -{c})"),
        format!("translate({c} {c}) rotate(120) scale(2.5) translate(-{c} -{c})"),
        format!("translate({c} {c}) rotate(200) scale(0.3) translate(-{c} -{c})"),
        format!("translate({c} {c}) rotate(-100) scale(3) translate(-{c} -{c})"),
        format!("translate({} {}) rotate(30 {c} {c})", 0.3 * c, -0.2 * c),
        // A gear's overlap peaks at every tooth: the 15° grid this once had missed the turn.
        format!(
            "translate({} {}) rotate(-83.7) scale(1.31) translate(-{c} -{c})",
            0.817 * c,
            1.1 * c
        ),
    ]
}

#[test]
fn similar_copies_are_carried_there() {
    // Each icon's file, with every transform of it.
    let cases: Vec<(&str, std::sync::Arc<String>, String)> = ICONS
        .iter()
        .flat_map(|&icon| {
            let source =
                std::sync::Arc::new(std::fs::read_to_string(common::corpus().join(icon)).unwrap());
            let scene0 = Scene::from_svg(&source, &source).unwrap();
            let c = 0.5 * scene0.view_box.height();
            transforms(c)
                .into_iter()
                .map(move |t| (icon, std::sync::Arc::clone(&source), t))
        })
        .collect();
    // The lowest IoU as played of each copy, with where it is.
    let worsts: Vec<(f64, String)> = cases
        .par_iter()
        .with_max_len(1)
        .map(|(icon, source, transform)| {
            let name = format!("{icon} -> {transform}");
            let copy = copy_of(source, transform).unwrap();
            let scene = Scene::from_svg(source, &copy).unwrap();
            let morphed = scene.morph(&Options::default()).unwrap();
            let (morph, _) = &morphed.layers[0];
            match morph.motion() {
                Some(m) => assert!(m.iou_aligned > 0.99, "{name}: {m:?}"),
                // A copy that coincides with the source as drawn (a bone turned by 180°)
                // grows in place.
                None => assert!(
                    iou(morph.source(), morph.destination()) > 0.98,
                    "{name}: no motion"
                ),
            }
            // End frames within 0.5 % of the inputs.
            for (t, off) in [0.0, 1.0].into_iter().zip(end_errors(morph)) {
                assert!(off <= 0.005, "{name}: end at t = {t} off by {off}");
            }
            // As played: 4 instants in every keyframe interval, each against the source
            // carried by its share of the similarity.
            let anim = Animation::default_for(scene.view_box);
            let tracks = played::read(&morphed.to_smil(&anim)).unwrap();
            let (v, x) = worst_played_iou(morph, &tracks[0], anim.easing, 4);
            (v, format!("{name} at x = {x:.3}"))
        })
        .collect();
    let worst = worsts
        .into_iter()
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .unwrap();
    eprintln!(
        "worst intersection over union with the carried source: {:.4} ({})",
        worst.0, worst.1
    );
    assert!(worst.0 >= 0.95, "worst IoU {:.4}: {}", worst.0, worst.1);
}

#[test]
fn the_rotated_fish_of_the_corpus_turns() {
    let pair = common::pairs()
        .into_iter()
        .find(|p| p.category == "rotation")
        .expect("a rotation pair in pairs.json");
    let scene = scene_of(&pair);
    let morphed = scene.morph(&Options::default()).unwrap();
    let m = morphed.layers[0].0.motion().expect("motion");
    assert!(
        (m.onto_source.angle.to_degrees() + 90.0).abs() < 0.1,
        "{m:?}"
    );
    assert!((m.onto_source.scale - 1.0).abs() < 1e-3, "{m:?}");
    // Half way, the fish is half turned: the in-between is the fish carried by 45°.
    let morph = &morphed.layers[0].0;
    let half = morph.carry(0.5).unwrap();
    assert!((half.angle.to_degrees() - 45.0).abs() < 0.1);
    let v = iou(
        &as_region(&morph.rings_at(0.5)),
        &half.region(morph.source()),
    );
    assert!(v > 0.99, "{v}");
}

#[test]
fn dissimilar_pairs_are_written_as_without_motion() {
    let anim_for = |s: &Scene| Animation::default_for(s.view_box);
    let mut checked = 0;
    for pair in common::pairs()
        .into_iter()
        .filter(|p| matches!(p.category.as_str(), "dissimilar" | "growth" | "holes"))
    {
        let scene = scene_of(&pair);
        let auto = scene.morph(&Options::default()).unwrap();
        let off = scene
            .morph(&Options::default().with_motion(Motion::Off))
            .unwrap();
        let moved = auto.layers[0].0.motion().is_some();
        // Of the pairs that are not dissimilar, one is similar: a disc into the same disc
        // moved (it slides).
        if pair.name() == "synthetic/disc-a.svg -> synthetic/disc-b.svg" {
            assert!(moved, "the disc slides");
            continue;
        }
        assert!(!moved, "{}", pair.name());
        assert_eq!(
            auto.to_smil(&anim_for(&scene)),
            off.to_smil(&anim_for(&scene)),
            "{}",
            pair.name()
        );
        checked += 1;
    }
    assert!(checked >= 10, "{checked} pairs");
}
