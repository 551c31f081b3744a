//! The command line: outputs, SMIL structure, and every error path (one line naming the file,
//! exit code 1, or 2 for usage; no output file created or clobbered).

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn svgmorph(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_svgmorph"))
        .args(args)
        .output()
        .expect("runs")
}

/// Runs svgmorph and asserts that it succeeded (showing what it printed if not).
fn succeeds(args: &[&str]) -> Output {
    let o = svgmorph(args);
    assert!(o.status.success(), "{}", stderr(&o));
    o
}

/// What a successful morph of `from` into `to` writes to standard output, with `extra` options.
fn morphed_stdout(from: &str, to: &str, extra: &[&str]) -> String {
    let mut args = vec![from, to, "-o", "-"];
    args.extend_from_slice(extra);
    String::from_utf8(succeeds(&args).stdout).unwrap()
}

fn corpus(rel: &str) -> String {
    common::corpus().join(rel).to_string_lossy().into_owned()
}

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("cli")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Runs a failing command with an existing output file and checks the error contract.
fn fails_cleanly(from: &str, to: &str, code: i32, mentions: &[&str]) {
    fails_cleanly_with(&[], from, to, code, mentions)
}

/// [`fails_cleanly`] with extra arguments.
fn fails_cleanly_with(extra: &[&str], from: &str, to: &str, code: i32, mentions: &[&str]) {
    let dir = scratch(&format!(
        "fail-{}",
        Path::new(to).file_stem().unwrap().to_string_lossy()
    ));
    let out = dir.join("anim.svg");
    std::fs::write(&out, "precious").unwrap();
    let frames = dir.join("frames");
    let mut args = vec![
        from,
        to,
        "-o",
        out.to_str().unwrap(),
        "--frames",
        frames.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let o = svgmorph(&args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(code), "{err}");
    assert_eq!(
        err.trim_end()
            .lines()
            .filter(|l| !l.contains("warning"))
            .count(),
        1,
        "one line: {err}"
    );
    for m in mentions {
        assert!(err.contains(m), "{err:?} should mention {m:?}");
    }
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(
        std::fs::read_to_string(&out).unwrap(),
        "precious",
        "output clobbered"
    );
    assert!(!dir.join("frames").exists(), "frames written on failure");
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name())
        .collect();
    assert_eq!(leftovers.len(), 1, "temporary files left: {leftovers:?}");
}

#[test]
fn missing_file_is_an_io_error_naming_it() {
    fails_cleanly(
        &corpus("synthetic/square.svg"),
        "/nonexistent/shape.svg",
        1,
        &["/nonexistent/shape.svg"],
    );
}

#[test]
fn not_svg_is_reported() {
    fails_cleanly(
        &corpus("synthetic/square.svg"),
        &corpus("synthetic/not-svg.svg"),
        1,
        &["not-svg.svg", "not a valid SVG"],
    );
}

#[test]
fn empty_document_is_reported() {
    fails_cleanly(
        &corpus("synthetic/square.svg"),
        &corpus("synthetic/empty.svg"),
        1,
        &["empty.svg", "no filled geometry"],
    );
}

#[test]
fn zero_area_shapes_are_reported() {
    fails_cleanly(
        &corpus("synthetic/square.svg"),
        &corpus("synthetic/degenerate.svg"),
        1,
        &["degenerate.svg", "no filled geometry"],
    );
}

#[test]
fn shapes_that_do_not_overlap_are_reported_with_both_names_when_strict() {
    fails_cleanly_with(
        &["--strict"],
        &corpus("synthetic/disc-a.svg"),
        &corpus("synthetic/disc-far.svg"),
        1,
        &["disc-a.svg", "disc-far.svg", "do not overlap"],
    );
}

#[test]
fn shapes_apart_morph_after_moving_one_onto_the_other() {
    let (a, b) = (
        corpus("synthetic/disc-a.svg"),
        corpus("synthetic/disc-far.svg"),
    );
    succeeds(&[&a, &b, "-o", "-"]);
    succeeds(&[&a, &b, "-o", "-", "--offset", "-180,0"]);
    let o = svgmorph(&[&a, &b, "-o", "-", "--offset", "60"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn a_chosen_core_component_stays_put_and_a_bad_choice_fails_cleanly() {
    // disc-a and arch overlap in two lenses; the left one is the larger.
    let (a, b) = (corpus("synthetic/disc-a.svg"), corpus("synthetic/arch.svg"));
    let all = succeeds(&[&a, &b, "-o", "-"]).stdout;
    let first = succeeds(&[&a, &b, "-o", "-", "--core", "1"]).stdout;
    let second = succeeds(&[&a, &b, "-o", "-", "--core", "2"]).stdout;
    let at = succeeds(&[&a, &b, "-o", "-", "--core", "40,100"]).stdout;
    assert_ne!(all, first);
    assert_ne!(first, second);
    assert_eq!(first, at, "the point 40,100 lies in the larger lens");
    fails_cleanly_with(&["--core", "3"], &a, &b, 2, &["--core 3", "2 components"]);
    fails_cleanly_with(
        &["--core", "0,0"],
        &a,
        &b,
        2,
        &["--core 0,0", "no component"],
    );
}

#[test]
fn contained_shapes_are_reported_when_strict() {
    fails_cleanly_with(
        &["--strict"],
        &corpus("synthetic/square.svg"),
        &corpus("synthetic/disc-big.svg"),
        1,
        &["disc-big.svg", "inside"],
    );
}

#[test]
fn contained_shapes_morph_through_a_slit() {
    let (a, b) = (
        corpus("synthetic/square.svg"),
        corpus("synthetic/disc-big.svg"),
    );
    let o = succeeds(&[&a, &b, "-o", "-"]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("<animate"));
}

#[test]
fn usage_errors_exit_with_2() {
    let o = svgmorph(&[
        &corpus("synthetic/square.svg"),
        &corpus("synthetic/disc-a.svg"),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let o = svgmorph(&[
        &corpus("synthetic/square.svg"),
        &corpus("synthetic/disc-a.svg"),
        "-o",
        "-",
        "--size",
        "0x5",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let o = svgmorph(&[
        &corpus("synthetic/square.svg"),
        &corpus("synthetic/disc-a.svg"),
        "-o",
        "-",
        "--repeat",
        "often",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

/// Splits a path's `d` into its command letters.
fn commands(d: &str) -> String {
    d.chars().filter(|c| c.is_ascii_alphabetic()).collect()
}

/// The numbers of path data, split at command letters, spaces, commas and minus signs.
fn numbers(d: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    for c in d.chars() {
        if c.is_ascii_alphabetic() || c == ' ' || c == ',' || c == '-' {
            if !cur.is_empty() && cur != "-" {
                out.push(std::mem::take(&mut cur));
            }
            cur.clear();
            if c == '-' {
                cur.push(c);
            }
        } else {
            cur.push(c);
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

#[test]
fn smil_keyframes_share_one_command_structure() {
    let o = succeeds(&[
        &corpus("synthetic/body.svg"),
        &corpus("synthetic/tentacles.svg"),
        "-o",
        "-",
        "--keyframes",
        "12",
        "--repeat",
        "indefinite",
    ]);
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(!text.contains("NaN") && !text.contains("inf"));
    let doc = usvg::roxmltree::Document::parse(&text).expect("well-formed XML");
    let root = doc.root_element();
    assert!(root.attribute("viewBox").is_some());
    let path = root
        .descendants()
        .find(|n| n.has_tag_name("path"))
        .expect("a path");
    let anim = path
        .children()
        .find(|n| n.has_tag_name("animate") && n.attribute("attributeName") == Some("d"))
        .expect("an animate of d");
    assert_eq!(anim.attribute("fill"), Some("freeze"));
    assert_eq!(anim.attribute("repeatCount"), Some("indefinite"));
    let values: Vec<&str> = anim.attribute("values").unwrap().split(';').collect();
    let times: Vec<f64> = anim
        .attribute("keyTimes")
        .unwrap()
        .split(';')
        .map(|t| t.parse().unwrap())
        .collect();
    assert_eq!(values.len(), 12);
    assert_eq!(times.len(), 12);
    assert_eq!((times[0], times[11]), (0.0, 1.0));
    assert!(times.windows(2).all(|w| w[1] >= w[0]));
    let first = commands(values[0]);
    assert!(first.starts_with('M') && first.ends_with('z'), "{first}");
    let count = numbers(values[0]).len();
    assert!(count > 100, "{count}");
    for v in &values {
        assert_eq!(commands(v), first, "every keyframe has the same commands");
        assert_eq!(
            numbers(v).len(),
            count,
            "and the same number of coordinates"
        );
    }
    assert_eq!(
        path.attribute("d"),
        Some(values[0]),
        "the static d is the first keyframe"
    );
    // Bounded precision: no number has more decimals than the default for a 200-unit drawing
    // (2: within 1/10,000 of the diagonal) and the two that rounding may add to keep
    // crossings out; and exactly as asked with --precision.
    let most = |text: &str| {
        numbers(text)
            .iter()
            .map(|n| n.split_once('.').map_or(0, |(_, f)| f.len()))
            .max()
            .unwrap()
    };
    assert!((2..=4).contains(&most(values[5])), "{}", most(values[5]));
    let o = succeeds(&[
        &corpus("synthetic/body.svg"),
        &corpus("synthetic/tentacles.svg"),
        "-o",
        "-",
        "--precision",
        "1",
    ]);
    let text = String::from_utf8(o.stdout).unwrap();
    let d = text.split(" d=\"").nth(1).unwrap();
    assert_eq!(most(&d[..d.find('"').unwrap()]), 1);
}

/// The `values` of the first `d` animation of an animated SVG.
fn d_values(svg: &str) -> Vec<String> {
    let doc = usvg::roxmltree::Document::parse(svg).expect("well-formed XML");
    let anim = doc
        .descendants()
        .find(|n| n.has_tag_name("animate") && n.attribute("attributeName") == Some("d"))
        .expect("an animate of d");
    let values = anim.attribute("values").unwrap();
    values.split(';').map(str::to_owned).collect()
}

/// The farthest any point of `from` (its vertices, and ten points along each curve) lies
/// from the outline `to`.
fn farthest(from: &kurbo::BezPath, to: &kurbo::BezPath) -> f64 {
    use kurbo::{ParamCurve, ParamCurveNearest, Shape};
    let segs: Vec<(kurbo::PathSeg, kurbo::Rect)> =
        to.segments().map(|s| (s, s.bounding_box())).collect();
    let near = |p: kurbo::Point| {
        let mut best = f64::INFINITY;
        for (s, b) in &segs {
            // A segment whose box is farther than the best so far cannot be nearer.
            let dx = (b.x0 - p.x).max(p.x - b.x1).max(0.0);
            let dy = (b.y0 - p.y).max(p.y - b.y1).max(0.0);
            if dx.hypot(dy) < best {
                best = best.min(s.nearest(p, 1e-9).distance_sq.sqrt());
            }
        }
        best
    };
    from.segments()
        .flat_map(|s| (0..10).map(move |k| s.eval(k as f64 / 10.0)))
        .map(near)
        .fold(0.0, f64::max)
}

#[test]
fn curves_keep_one_structure_and_stay_within_the_bound_of_the_polyline() {
    let (from, to) = (
        corpus("synthetic/body.svg"),
        corpus("synthetic/tentacles.svg"),
    );
    let run = |extra: &[&str]| morphed_stdout(&from, &to, extra);
    let polyline = run(&["--precision", "6"]);
    let curved = run(&["--curves"]);
    let (lines, curves) = (d_values(&polyline), d_values(&curved));
    assert_eq!(lines.len(), curves.len(), "the same keyframes");
    let first = commands(&curves[0]);
    assert!(first.contains('c'), "cubics are written: {first}");
    for c in &curves {
        assert_eq!(
            commands(c),
            first,
            "one command structure for every keyframe"
        );
        assert_eq!(numbers(c).len(), numbers(&curves[0]).len());
    }
    // The bound: 1/10,000 of the 200-unit drawing's diagonal, and the rounding of the
    // written curves (2 decimals here, maybe raised) on top.
    let bound = 1e-4 * 200f64.hypot(200.0) + std::f64::consts::FRAC_1_SQRT_2 * 1e-2;
    for (k, (l, c)) in lines.iter().zip(&curves).enumerate().step_by(5) {
        let l = kurbo::BezPath::from_svg(l).unwrap();
        let c = kurbo::BezPath::from_svg(c).unwrap();
        let (there, back) = (farthest(&l, &c), farthest(&c, &l));
        assert!(
            there <= bound && back <= bound && there > 0.0,
            "keyframe {k}: polyline to curves {there:.4}, curves to polyline {back:.4}, bound {bound:.4}"
        );
    }
    // Smaller than the polyline at the same precision.
    let plain = run(&[]);
    assert!(
        curved.len() < plain.len() * 9 / 10,
        "{} bytes curved, {} as a polyline",
        curved.len(),
        plain.len()
    );
}

#[test]
fn colour_animates_when_the_documents_differ() {
    let dir = scratch("colour");
    let red = dir.join("red.svg");
    std::fs::write(&red, r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 200"><rect x="60" y="60" width="80" height="80" fill="#ff0000"/></svg>"##).unwrap();
    let out = dir.join("anim.svg");
    succeeds(&[
        &corpus("synthetic/square.svg"),
        red.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(text.contains(r#"attributeName="fill""#), "{text}");
    assert!(text.contains("#336699") && text.contains("#ff0000"));
}

#[test]
fn frames_are_written_at_the_requested_size() {
    let dir = scratch("frames");
    succeeds(&[
        &corpus("synthetic/disc-a.svg"),
        &corpus("synthetic/disc-b.svg"),
        "--frames",
        dir.to_str().unwrap(),
        "--size",
        "64x48",
        "--keyframes",
        "4",
    ]);
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert_eq!(files.len(), 4);
    let png = resvg::tiny_skia::Pixmap::load_png(&files[2]).unwrap();
    assert_eq!((png.width(), png.height()), (64, 48));
    // Something is drawn: some pixel is opaque.
    assert!(png.pixels().iter().any(|p| p.alpha() == 255));
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_string_lossy().into_owned()
}

#[test]
fn nan_and_huge_coordinates_are_reported() {
    let dir = scratch("numbers");
    let huge = write(
        &dir,
        "huge.svg",
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10"><path d="M0 0L1e30 0L0 1e30Z"/></svg>"#,
    );
    fails_cleanly(&corpus("synthetic/square.svg"), &huge, 1, &["huge.svg"]);
    let nan = write(
        &dir,
        "nan.svg",
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10"><path d="M0 0LNaN 0L0 5Z"/></svg>"#,
    );
    fails_cleanly(&corpus("synthetic/square.svg"), &nan, 1, &["nan.svg"]);
}

#[test]
fn a_file_over_the_size_limit_is_refused_before_reading() {
    let dir = scratch("big");
    let p = dir.join("big.svg");
    let f = std::fs::File::create(&p).unwrap();
    // A sparse file: no disk is used.
    f.set_len(svgmorph::input::MAX_FILE_SIZE + 1).unwrap();
    fails_cleanly(
        &corpus("synthetic/square.svg"),
        p.to_str().unwrap(),
        1,
        &["big.svg", "over the limit"],
    );
}

#[test]
fn deep_nesting_fails_cleanly_or_morphs() {
    let dir = scratch("deep");
    for depth in [200, 5000] {
        let svg = format!(
            r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 200">{}<rect x="50" y="50" width="80" height="80"/>{}</svg>"#,
            "<g>".repeat(depth),
            "</g>".repeat(depth)
        );
        let f = write(&dir, &format!("deep-{depth}.svg"), &svg);
        let o = svgmorph(&[&f, &corpus("synthetic/square.svg"), "-o", "-"]);
        let err = stderr(&o);
        assert!(
            o.status.code() == Some(0) || (o.status.code() == Some(1) && err.contains("deep-")),
            "{depth}: {err}"
        );
        assert!(
            !err.contains("panicked") && !err.contains("overflow"),
            "{err}"
        );
    }
}

#[test]
fn a_self_intersecting_ring_is_read_by_its_fill_rule() {
    // The bowtie: two triangles under nonzero, as a renderer draws it.
    let o = succeeds(&[
        &corpus("synthetic/bowtie.svg"),
        &corpus("synthetic/bowtie.svg"),
        "-o",
        "-",
    ]);
    let text = String::from_utf8(o.stdout).unwrap();
    let doc = usvg::roxmltree::Document::parse(&text).unwrap();
    let d = doc
        .descendants()
        .find(|n| n.has_tag_name("path"))
        .unwrap()
        .attribute("d")
        .unwrap();
    assert_eq!(d.matches('M').count(), 2, "two triangles: {d}");
}

#[cfg(unix)]
#[test]
fn writing_to_a_device_writes_through_it() {
    // Renaming a temporary file over /dev/null would replace the device with a file.
    use std::os::unix::fs::FileTypeExt;
    let (a, b) = (
        corpus("synthetic/square.svg"),
        corpus("synthetic/disc-a.svg"),
    );
    succeeds(&[&a, &b, "-o", "/dev/null"]);
    assert!(std::fs::metadata("/dev/null")
        .unwrap()
        .file_type()
        .is_char_device());
}

fn data(name: &str) -> String {
    common::data("tests/data")
        .join(name)
        .to_string_lossy()
        .into_owned()
}

#[test]
fn shapes_pair_by_order_or_id_each_with_its_paint() {
    let (a, b) = (data("three-shapes.svg"), data("two-shapes.svg"));
    for (how, paths) in [("union", 1), ("order", 3), ("id", 3)] {
        let o = svgmorph(&[&a, &b, "-o", "-", "--pair", how]);
        assert!(o.status.success(), "{how}: {}", stderr(&o));
        let text = String::from_utf8(o.stdout).unwrap();
        let doc = usvg::roxmltree::Document::parse(&text).unwrap();
        let n = doc.descendants().filter(|n| n.has_tag_name("path")).count();
        assert_eq!(n, paths, "{how}");
        if how == "id" {
            // r (red square) becomes the orange disc; c (blue disc) the light blue square; the
            // green extra shrinks away in its own colour.
            assert!(
                text.contains("#cc0000") && text.contains("#ff8800"),
                "{text}"
            );
            assert!(text.contains("#0000cc") && text.contains("#0088ff"));
            assert!(text.contains("#00aa00"));
        }
    }
}

#[test]
fn boundary_fronts_end_exactly_where_levels_round() {
    // The front once compared levels with top − span, which rounding can leave just above the
    // deepest level: the end guard then refused this morph.
    let a = corpus("resvg-tests/shapes/path/negative-sweep-flag-value.svg");
    let b = data("disc.svg");
    succeeds(&[
        &a,
        &b,
        "-o",
        "-",
        "--method",
        "perimeter",
        "--paths",
        "boundary",
    ]);
}

#[test]
fn documents_of_different_sizes_are_fitted_by_height_unless_kept() {
    // A 24-unit Tabler icon into a 512-unit Ionicon.
    let (from, to) = (
        corpus("icons/tabler/user.svg"),
        corpus("icons/ionicons/star.svg"),
    );
    let view_box = |extra: &[&str]| {
        let svg = morphed_stdout(&from, &to, &[&["-q"], extra].concat());
        let vb = svg.split("viewBox=\"").nth(1).unwrap();
        vb[..vb.find('"').unwrap()].to_string()
    };
    // Fitted: the destination's 512 × 512 viewBox becomes the source's 24 × 24.
    assert_eq!(view_box(&[]), "0 0 24 24");
    assert_eq!(view_box(&["--scale", "fit"]), "0 0 24 24");
    // Kept: the destination's viewBox is centred on the source's, at its own size (a square
    // into a disc of a 200-unit viewBox).
    let kept = succeeds(&[
        &data("square-24.svg"),
        &data("disc.svg"),
        "-o",
        "-",
        "-q",
        "--scale",
        "keep",
    ]);
    let svg = String::from_utf8(kept.stdout).unwrap();
    assert!(
        svg.contains("viewBox=\"-88 -88 200 200\""),
        "{}",
        &svg[..200]
    );
    let o = svgmorph(&[&from, &to, "-o", "-", "--scale", "half"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

#[test]
fn output_into_a_missing_folder_creates_it() {
    let dir = scratch("missing-folder");
    let out = dir.join("a/b/anim.svg");
    succeeds(&[
        &data("square-24.svg"),
        &data("disc.svg"),
        "-o",
        out.to_str().unwrap(),
        "-q",
    ]);
    assert!(std::fs::read_to_string(&out).unwrap().contains("<animate"));
    // A folder that cannot be made is one line naming the output, never a temporary file.
    let blocker = dir.join("file");
    std::fs::write(&blocker, "x").unwrap();
    let out = blocker.join("anim.svg");
    let o = svgmorph(&[
        &data("square-24.svg"),
        &data("disc.svg"),
        "-o",
        out.to_str().unwrap(),
    ]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        !err.contains(".tmp") && !err.contains(".svgmorph-"),
        "{err}"
    );
    assert!(err.contains("file"), "{err}");
}

#[test]
fn an_output_naming_an_input_is_refused_and_the_input_kept() {
    let dir = scratch("output-is-input");
    let input = dir.join("body.svg");
    std::fs::copy(corpus("synthetic/body.svg"), &input).unwrap();
    let before = std::fs::read(&input).unwrap();
    let i = input.to_str().unwrap();
    for args in [
        vec![i, &corpus("synthetic/tentacles.svg"), "-o", i],
        vec![&corpus("synthetic/tentacles.svg"), i, "-o", i],
    ] {
        let o = svgmorph(&args);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        assert!(stderr(&o).contains("is an input file"), "{}", stderr(&o));
        assert_eq!(std::fs::read(&input).unwrap(), before, "input clobbered");
    }
}

#[test]
fn an_output_format_not_written_is_refused() {
    let dir = scratch("extension");
    for name in ["anim.webp", "anim.txt", "anim"] {
        let out = dir.join(name);
        let o = svgmorph(&[
            &data("square-24.svg"),
            &data("disc.svg"),
            "-o",
            out.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(2), "{name}: {}", stderr(&o));
        assert!(stderr(&o).contains("writes animated SVG"), "{}", stderr(&o));
        assert!(!out.exists(), "{name} written");
    }
    // Upper case is fine.
    succeeds(&[
        &data("square-24.svg"),
        &data("disc.svg"),
        "-o",
        dir.join("ANIM.SVG").to_str().unwrap(),
        "-q",
    ]);
}

#[test]
fn old_frames_beyond_the_new_count_are_removed() {
    let dir = scratch("stale-frames");
    let frames = dir.join("frames");
    std::fs::create_dir_all(&frames).unwrap();
    for i in 0..12 {
        std::fs::write(frames.join(format!("frame-{i:04}.png")), "old").unwrap();
    }
    std::fs::write(frames.join("notes.txt"), "mine").unwrap();
    succeeds(&[
        &data("square-24.svg"),
        &data("disc.svg"),
        "--frames",
        frames.to_str().unwrap(),
        "--keyframes",
        "5",
        "--size",
        "32x32",
        "-q",
    ]);
    let mut names: Vec<String> = std::fs::read_dir(&frames)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "frame-0000.png",
            "frame-0001.png",
            "frame-0002.png",
            "frame-0003.png",
            "frame-0004.png",
            "notes.txt"
        ]
    );
    assert_ne!(
        std::fs::read(frames.join("frame-0000.png")).unwrap(),
        b"old"
    );
}

#[test]
fn a_negative_duration_gets_the_tools_own_message() {
    for flag in ["--duration", "--spacing"] {
        let o = svgmorph(&[
            &data("square-24.svg"),
            &data("disc.svg"),
            "-o",
            "-",
            flag,
            "-1",
        ]);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        assert!(stderr(&o).contains("positive number"), "{}", stderr(&o));
    }
}

#[test]
fn a_dash_reads_standard_input_and_the_same_file_twice_is_told() {
    use std::io::Write;
    let mut child = Command::new(env!("CARGO_BIN_EXE_svgmorph"))
        .args(["-", &data("disc.svg"), "-o", "-"])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(&std::fs::read(data("square-24.svg")).unwrap())
        .unwrap();
    let o = child.wait_with_output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let from_stdin = o.stdout;
    let from_file = succeeds(&[&data("square-24.svg"), &data("disc.svg"), "-o", "-"]).stdout;
    assert_eq!(from_stdin, from_file);
    let o = svgmorph(&["-", "-", "-o", "-"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let o = succeeds(&[&data("disc.svg"), &data("disc.svg"), "-o", "-"]);
    assert!(
        stderr(&o).contains("both the source and the destination"),
        "{}",
        stderr(&o)
    );
}

/// Runs svgmorph from the square to the disc into `name` in a scratch folder, with `extra`
/// arguments, and returns the bytes written.
fn animation_bytes(name: &str, extra: &[&str]) -> Vec<u8> {
    let dir = scratch(&format!("raster-{name}"));
    let out = dir.join(name);
    let (a, b) = (data("square-24.svg"), data("disc.svg"));
    let mut args = vec![a.as_str(), b.as_str(), "-o", out.to_str().unwrap(), "-q"];
    args.extend_from_slice(extra);
    succeeds(&args);
    std::fs::read(&out).unwrap()
}

#[test]
fn a_gif_has_one_image_a_keyframe_and_the_duration() {
    let bytes = animation_bytes(
        "anim.gif",
        &[
            "--keyframes",
            "12",
            "--duration",
            "1.5",
            "--size",
            "40x30",
            "--repeat",
            "indefinite",
        ],
    );
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut decoder = options.read_info(bytes.as_slice()).expect("a GIF");
    assert_eq!((decoder.width(), decoder.height()), (40, 30));
    assert_eq!(decoder.repeat(), gif::Repeat::Infinite);
    let mut delays = Vec::new();
    let mut first: Option<Vec<u8>> = None;
    while let Some(frame) = decoder.read_next_frame().unwrap() {
        delays.push(frame.delay);
        first.get_or_insert_with(|| frame.buffer.to_vec());
    }
    assert_eq!(delays.len(), 12);
    assert_eq!(delays.iter().map(|&d| u32::from(d)).sum::<u32>(), 150);
    // The square at the start: dark in the middle, the white background in a corner.
    let first = first.unwrap();
    let px = |x: usize, y: usize| &first[(y * 40 + x) * 4..(y * 40 + x) * 4 + 4];
    assert!(px(20, 15)[0] < 64, "{:?}", px(20, 15));
    assert_eq!(px(0, 0), [255, 255, 255, 255]);
}

#[test]
fn an_apng_keeps_transparency_and_plays_as_often_as_asked() {
    let bytes = animation_bytes(
        "anim.png",
        &[
            "--keyframes",
            "8",
            "--duration",
            "2",
            "--repeat",
            "3",
            "--size",
            "32x32",
        ],
    );
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let mut reader = decoder.read_info().expect("a PNG");
    let actl = reader.info().animation_control.expect("animated");
    assert_eq!((actl.num_frames, actl.num_plays), (8, 3));
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let mut seconds = 0.0;
    for i in 0..8 {
        let frame = reader.next_frame(&mut buf).expect("a frame");
        assert_eq!((frame.width, frame.height), (32, 32));
        let fctl = reader.info().frame_control.expect("frame control");
        seconds += f64::from(fctl.delay_num) / f64::from(fctl.delay_den);
        if i == 0 {
            // Transparent outside the shape, opaque in its middle.
            assert_eq!(buf[3], 0, "corner alpha");
            assert_eq!(buf[(16 * 32 + 16) * 4 + 3], 255, "centre alpha");
        }
    }
    assert!((seconds - 2.0).abs() < 0.01, "{seconds} s");
}

#[test]
fn format_overrides_the_extension_and_a_background_is_drawn() {
    let bytes = animation_bytes(
        "anim.bin",
        &[
            "--format",
            "png",
            "--background",
            "#ff0000",
            "--keyframes",
            "2",
            "--size",
            "16x16",
        ],
    );
    let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .expect("a PNG");
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    reader.next_frame(&mut buf).unwrap();
    assert_eq!(&buf[..4], [255, 0, 0, 255], "a red corner");
    let o = svgmorph(&[
        &data("square-24.svg"),
        &data("disc.svg"),
        "-o",
        "x.gif",
        "--background",
        "reddish",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("unknown colour"), "{}", stderr(&o));
}

/// The number of keyframes of the first animation of a SMIL file.
fn smil_keyframes(svg: &str) -> usize {
    let at = svg.find("keyTimes=\"").expect("keyTimes") + "keyTimes=\"".len();
    let end = at + svg[at..].find('"').unwrap();
    svg[at..end].split(';').count()
}

#[test]
fn css_and_html_carry_the_smil_keyframes() {
    let svg = String::from_utf8(animation_bytes("anim.svg", &["--keyframes", "20"])).unwrap();
    let css = String::from_utf8(animation_bytes("anim.css", &["--keyframes", "20"])).unwrap();
    let html = String::from_utf8(animation_bytes("anim.html", &["--keyframes", "20"])).unwrap();
    let n = smil_keyframes(&svg);
    assert!((2..=20).contains(&n), "{n}");
    // One keyframe rule a SMIL keyframe, offsets increasing from 0 % to 100 %.
    let offsets: Vec<f64> = css
        .lines()
        .filter_map(|l| l.trim().split_once("% {"))
        .map(|(at, _)| at.parse().unwrap())
        .collect();
    assert_eq!(offsets.len(), n, "{css}");
    assert_eq!((offsets[0], offsets[n - 1]), (0.0, 100.0));
    assert!(offsets.windows(2).all(|w| w[1] > w[0]), "{offsets:?}");
    assert!(
        css.contains(".svgmorph-0 {") && css.contains("animation: svgmorph-0 2s linear 1 forwards")
    );
    // The page holds the same keyframes, a slider, play, loop, and both inputs, and fetches
    // nothing.
    assert!(html.contains(&css[..css.find('}').unwrap()]), "keyframes");
    for needed in [
        "type=\"range\"",
        "id=\"play\"",
        "id=\"loop\"",
        "keyframe 1 of",
    ] {
        assert!(html.contains(needed), "{needed}");
    }
    assert_eq!(html.matches("src=\"data:image/svg+xml,").count(), 2);
    for remote in ["src=\"http", "href=\"http", "<link", "@import", "url(http"] {
        assert!(!html.contains(remote), "{remote}");
    }
}

#[test]
fn a_batch_writes_what_each_job_would_and_reports_failing_lines() {
    let dir = scratch("batch");
    let (sq, disc) = (data("square-24.svg"), data("disc.svg"));
    let out = |name: &str| dir.join(name).to_string_lossy().into_owned();
    let list = dir.join("jobs.txt");
    std::fs::write(
        &list,
        format!(
            "# square and disc, both ways\n{sq} {disc} {}\n\n{disc} {sq} {} --points 200 --keyframes 9\n{sq} /missing.svg {}\n{sq} {disc} {} --points\n\"{sq}\" \"{disc}\" {}\n",
            out("a.svg"),
            out("b.svg"),
            out("bad.svg"),
            out("worse.svg"),
            out("c.css"),
        ),
    )
    .unwrap();
    let o = svgmorph(&["batch", list.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.contains("jobs.txt:5: /missing.svg"), "{err}");
    assert!(err.contains("jobs.txt:6: "), "{err}");
    assert!(err.contains("2 of 5 jobs failed"), "{err}");
    assert!(!dir.join("bad.svg").exists() && !dir.join("worse.svg").exists());
    // Byte for byte what the same jobs write one by one.
    for (name, extra) in [
        ("a.svg", &[][..]),
        ("b.svg", &["--points", "200", "--keyframes", "9"][..]),
        ("c.css", &[][..]),
    ] {
        let (from, to) = if name == "b.svg" {
            (&disc, &sq)
        } else {
            (&sq, &disc)
        };
        let alone = out(&format!("alone-{name}"));
        let mut args = vec![from.as_str(), to.as_str(), "-o", alone.as_str(), "-q"];
        args.extend_from_slice(extra);
        succeeds(&args);
        assert_eq!(
            std::fs::read(dir.join(name)).unwrap(),
            std::fs::read(&alone).unwrap(),
            "{name}"
        );
    }
    // A batch without its list is a usage error.
    assert_eq!(svgmorph(&["batch"]).status.code(), Some(2));
}

#[test]
fn lottie_has_a_layer_a_shape_and_one_vertex_count_a_ring() {
    let svg = String::from_utf8(animation_bytes("anim.svg", &["--keyframes", "16"])).unwrap();
    let text = animation_bytes(
        "anim.json",
        &["--keyframes", "16", "--fps", "30", "--duration", "1.5"],
    );
    let json: serde_json::Value = serde_json::from_slice(&text).expect("JSON");
    assert_eq!(json["fr"], 30.0);
    assert_eq!(json["op"], 45.0);
    assert_eq!(
        (json["w"].as_u64(), json["h"].as_u64()),
        (Some(512), Some(512))
    );
    let layers = json["layers"].as_array().unwrap();
    assert_eq!(layers.len(), 1);
    assert_eq!(layers[0]["ty"], 4, "a shape layer");
    let items = layers[0]["shapes"][0]["it"].as_array().unwrap();
    let kinds: Vec<&str> = items.iter().map(|i| i["ty"].as_str().unwrap()).collect();
    assert_eq!(kinds.last(), Some(&"tr"));
    assert!(kinds.contains(&"fl") && kinds[0] == "sh", "{kinds:?}");
    let fill = items.iter().find(|i| i["ty"] == "fl").unwrap();
    assert_eq!(fill["r"], 1, "nonzero");
    let n = smil_keyframes(&svg);
    for ring in items.iter().filter(|i| i["ty"] == "sh") {
        let keys = ring["ks"]["k"].as_array().unwrap();
        assert_eq!(keys.len(), n, "one Lottie keyframe a SMIL keyframe");
        let counts: Vec<usize> = keys
            .iter()
            .map(|k| k["s"][0]["v"].as_array().unwrap().len())
            .collect();
        assert!(
            counts.windows(2).all(|w| w[0] == w[1]) && counts[0] >= 3,
            "{counts:?}"
        );
        let t: Vec<f64> = keys.iter().map(|k| k["t"].as_f64().unwrap()).collect();
        // A player that does not loop stops on the composition's last frame, op − 1: the
        // destination is there.
        assert_eq!((t[0], t[n - 1]), (0.0, 44.0));
        assert!(t.windows(2).all(|w| w[1] > w[0]), "{t:?}");
    }
}

#[test]
fn motion_turns_similar_shapes_and_explain_says_so() {
    let (fish, turned) = (
        corpus("fontawesome/fish.svg"),
        corpus("fontawesome/fish-rotated.svg"),
    );
    let o = succeeds(&[&fish, &turned, "-o", "-", "--explain"]);
    let said = stderr(&o);
    assert!(
        said.contains("motion: the source is carried onto the destination by turn 90.00°"),
        "{said}"
    );
    let off = succeeds(&[&fish, &turned, "-o", "-", "--motion", "off", "--explain"]);
    assert!(stderr(&off).contains("motion: none (--motion off)"));
    assert_ne!(o.stdout, off.stdout, "moving and growing write the same");
    // Dissimilar shapes grow whatever auto decides, and explain says why.
    let (cat, dog) = (corpus("fontawesome/cat.svg"), corpus("fontawesome/dog.svg"));
    let auto = succeeds(&[&cat, &dog, "-o", "-", "--explain"]);
    assert!(stderr(&auto).contains("motion: none, the shapes grow as drawn"));
    let off = succeeds(&[&cat, &dog, "-o", "-", "--motion", "off"]);
    assert_eq!(auto.stdout, off.stdout);
    // Rigid lays the dog onto the cat first.
    let rigid = succeeds(&[&cat, &dog, "-o", "-", "--motion", "rigid", "--explain"]);
    assert!(stderr(&rigid).contains("motion: the source is carried"));
    let o = svgmorph(&[&cat, &dog, "-o", "-", "--motion", "sideways"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("unknown motion 'sideways'"),
        "{}",
        stderr(&o)
    );
}
