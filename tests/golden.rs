//! Golden frames in resvg's style: frames of four morphs rendered at a fixed size and compared
//! with reference PNGs in tests/golden/; a pixel differs when any RGBA channel differs by more
//! than 1, and a frame passes with no differing pixel. On failure a side-by-side image
//! (reference, actual, difference in red) is written to target/golden-diff/.
//! `SVGMORPH_BLESS=1 cargo test --release --test golden` rewrites the references.

mod common;

use resvg::tiny_skia::{Pixmap, PremultipliedColorU8};
use std::path::PathBuf;
use svgmorph::output::frames::render;
use svgmorph::{input, Morph, Motion, Options};

const SIZE: u32 = 128;
/// Name, source, destination, and whether similar shapes move: the two discs (the same disc
/// moved) would slide, so they are kept growing, the paper's own example; the fish turns.
const CASES: [(&str, &str, &str, Motion); 4] = [
    (
        "square-spiral",
        "synthetic/square.svg",
        "synthetic/square-spiral.svg",
        Motion::Auto,
    ),
    (
        "body-tentacles",
        "synthetic/body.svg",
        "synthetic/tentacles.svg",
        Motion::Auto,
    ),
    (
        "disc-a-disc-b",
        "synthetic/disc-a.svg",
        "synthetic/disc-b.svg",
        Motion::Off,
    ),
    (
        "fish-turn",
        "fontawesome/fish.svg",
        "fontawesome/fish-rotated.svg",
        Motion::Auto,
    ),
];

fn reference(name: &str, t: f64) -> PathBuf {
    common::data("tests/golden").join(format!("{name}-{:03}.png", (t * 100.0).round() as u32))
}

fn diff_image(want: &Pixmap, got: &Pixmap) -> Pixmap {
    let (w, h) = (want.width(), want.height());
    let mut out = Pixmap::new(w * 3, h).unwrap();
    for y in 0..h {
        for x in 0..w {
            let i = (y * w + x) as usize;
            let (a, b) = (want.pixels()[i], got.pixels()[i]);
            let differs = channel_diff(a, b) > 1;
            let o = &mut out.pixels_mut();
            o[(y * w * 3 + x) as usize] = a;
            o[(y * w * 3 + w + x) as usize] = b;
            o[(y * w * 3 + 2 * w + x) as usize] = if differs {
                PremultipliedColorU8::from_rgba(255, 0, 0, 255).unwrap()
            } else {
                PremultipliedColorU8::from_rgba(0, 0, 0, 0).unwrap()
            };
        }
    }
    out
}

fn channel_diff(a: PremultipliedColorU8, b: PremultipliedColorU8) -> u8 {
    [
        a.red().abs_diff(b.red()),
        a.green().abs_diff(b.green()),
        a.blue().abs_diff(b.blue()),
        a.alpha().abs_diff(b.alpha()),
    ]
    .into_iter()
    .max()
    .unwrap()
}

#[test]
fn frames_match_their_references() {
    let bless = std::env::var_os("SVGMORPH_BLESS").is_some();
    let mut failures = Vec::new();
    for (name, a, b, motion) in CASES {
        let da = input::load(&common::corpus().join(a)).expect("source loads");
        let mut db = input::load(&common::corpus().join(b)).expect("destination loads");
        let vb = input::place(&da, &mut db);
        let options = Options::default().with_motion(motion);
        let m = Morph::new(&da.region, &db.region, &options).expect("morphs");
        for t in [0.25, 0.5, 0.75] {
            let got = render(&m, vb, (da.fill, db.fill), t, (SIZE, SIZE)).unwrap();
            let path = reference(name, t);
            if bless {
                got.save_png(&path).unwrap();
                continue;
            }
            let want = Pixmap::load_png(&path).unwrap_or_else(|e| {
                panic!("{}: {e} (bless with SVGMORPH_BLESS=1)", path.display())
            });
            let bad = want
                .pixels()
                .iter()
                .zip(got.pixels())
                .filter(|(a, b)| channel_diff(**a, **b) > 1)
                .count();
            if bad > 0 || (want.width(), want.height()) != (got.width(), got.height()) {
                let dir = common::root().join("target/golden-diff");
                std::fs::create_dir_all(&dir).unwrap();
                let out = dir.join(path.file_name().unwrap());
                diff_image(&want, &got).save_png(&out).unwrap();
                failures.push(format!(
                    "{}: {bad} pixels differ (see {})",
                    path.display(),
                    out.display()
                ));
            }
        }
    }
    assert!(failures.is_empty(), "\n{}", failures.join("\n"));
}
