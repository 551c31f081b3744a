//! The library's errors are typed: a caller matches on what went wrong, not on words.

use svgmorph::error::{NoCrossing, Pair};
use svgmorph::geometry::rectangle;
use svgmorph::{Density, Error, Morph, Options, Scene};

const LEFT: &str = r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 40 10"><rect x="0" y="0" width="10" height="10"/></svg>"#;
const RIGHT: &str = r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 40 10"><rect x="30" y="0" width="10" height="10"/></svg>"#;

#[test]
fn shapes_apart_under_strict_are_no_crossing_naming_the_pair() {
    let scene = Scene::from_svg(LEFT, RIGHT).unwrap();
    let err = scene
        .morph(&Options::default().with_strict(true))
        .expect_err("apart shapes under strict are refused");
    match &err {
        Error::NoCrossing {
            pair: Some(Pair {
                source,
                destination,
            }),
            reason: NoCrossing::Apart,
        } => {
            assert_eq!(source.to_str(), Some("source"));
            assert_eq!(destination.to_str(), Some("destination"));
        }
        other => panic!("expected NoCrossing::Apart with the pair, got {other:?}"),
    }
    assert_eq!(
        err.to_string(),
        "source -> destination: the shapes do not overlap"
    );
    // Without strict the shapes are put onto each other and morph.
    assert!(scene.morph(&Options::default()).is_ok());
}

#[test]
fn a_spacing_that_is_not_positive_is_an_invalid_setting() {
    let (a, b) = (rectangle(0.0, 0.0, 4.0, 4.0), rectangle(2.0, 0.0, 6.0, 4.0));
    for s in [0.0, -1.0, f64::NAN] {
        let options = Options::default().with_density(Density::Spacing(s));
        match Morph::new(&a, &b, &options) {
            Err(Error::Invalid { setting, message }) => {
                assert_eq!(setting, "spacing");
                assert!(message.contains("positive"), "{message}");
            }
            other => panic!("spacing {s}: expected Invalid, got {other:?}"),
        }
    }
}

#[test]
fn a_core_choice_that_picks_nothing_is_an_invalid_setting() {
    let (a, b) = (rectangle(0.0, 0.0, 4.0, 4.0), rectangle(2.0, 0.0, 6.0, 4.0));
    let options = Options::default().with_core(svgmorph::CoreChoice::Rank(3));
    match Morph::new(&a, &b, &options) {
        Err(Error::Invalid {
            setting: "core", ..
        }) => {}
        other => panic!("expected an Invalid core, got {other:?}"),
    }
}
