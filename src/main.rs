//! The `svgmorph` command line.

mod batch;

use clap::Parser;
use std::path::PathBuf;
use std::process::ExitCode;
use svgmorph::output::{self, frames, smil};
use svgmorph::{input, Density, Easing, Error, Method, Morph, Options, PathShape};

/// Morph one SVG shape into another the way things grow: the overlap is the core, the source's
/// other parts are absorbed into it and the destination's grow out of it.
#[derive(Parser, Debug)]
#[command(
    name = "svgmorph",
    version,
    about,
    long_about = None,
    after_help = "Batch: svgmorph batch LIST runs one job a line (FROM TO OUTPUT [options], # comments) on every core."
)]
struct Args {
    /// Source SVG (t = 0); "-" reads standard input.
    from: PathBuf,
    /// Destination SVG (t = 1); "-" reads standard input.
    to: PathBuf,
    /// Write the animation here ("-" for standard output): animated SVG (.svg), animated GIF
    /// (.gif), animated PNG (.png, APNG), an HTML preview page (.html), CSS keyframes (.css) or
    /// Lottie (.json), by the extension unless --format says.
    #[arg(short, long, value_name = "FILE")]
    output: Option<PathBuf>,
    /// Frames a second of Lottie output.
    #[arg(long, value_name = "N", default_value = "60")]
    fps: f64,
    /// The format of -o, whatever its extension: svg, gif, png, html, css or lottie.
    #[arg(long, value_name = "FORMAT", value_parser = parse_format)]
    format: Option<Format>,
    /// Drawn behind GIF and PNG frames: none, white, black, #rgb or #rrggbb [default: white
    /// for GIF, which has no partial transparency; none for PNG].
    #[arg(long, value_name = "COLOUR", value_parser = parse_background)]
    background: Option<Background>,
    /// Write PNG frames (frame-0000.png, …) into this folder.
    #[arg(long, value_name = "DIR")]
    frames: Option<PathBuf>,
    /// Frame size in pixels of --frames, GIF and PNG, WIDTHxHEIGHT (the drawing is fitted and
    /// centred).
    #[arg(long, value_name = "WxH", default_value = "512x512", value_parser = parse_size)]
    size: (u32, u32),
    /// Vertex spacing in user units (overrides --points).
    #[arg(long, value_name = "UNITS", allow_hyphen_values = true)]
    spacing: Option<f64>,
    /// About how many vertices the longer outline gets.
    #[arg(long, value_name = "N", default_value_t = svgmorph::morph::DEFAULT_POINTS)]
    points: usize,
    /// The most keyframes in the animation (half of them even, the rest where a player's
    /// straight lines would stray from the morph), and the frames written by --frames.
    #[arg(long, value_name = "N", default_value_t = smil::DEFAULT_KEYFRAMES as u32, value_parser = clap::value_parser!(u32).range(2..=10000))]
    keyframes: u32,
    /// Place every keyframe evenly in time (instead of half of them where the motion needs
    /// them).
    #[arg(long)]
    even_keyframes: bool,
    /// Seconds from source to destination.
    #[arg(
        long,
        value_name = "SECONDS",
        default_value_t = 2.0,
        allow_hyphen_values = true
    )]
    duration: f64,
    /// How often to play: a count or "indefinite".
    #[arg(long, value_name = "N", default_value = "1")]
    repeat: String,
    /// Wall time to morph time: linear, ease-in, ease-out or ease-in-out.
    #[arg(long, default_value = "ease-in-out")]
    easing: Easing,
    /// Path method: perimeter, midpoint, projection, depth (a front at one depth inside each part), or auto (per part, by the quality measures).
    #[arg(long, default_value = "auto")]
    method: Method,
    /// Print, per part, its size, depth, the method chosen and the scores behind the choice.
    #[arg(long)]
    explain: bool,
    /// How Perimeter paths run: boundary (the paper), taut (pulled tight inside the part) or auto.
    #[arg(long, value_name = "SHAPE", default_value = "auto", value_parser = parse_shape)]
    paths: PathShape,
    /// Decimals of written coordinates (default: every vertex within 1/10,000 of the
    /// drawing's diagonal of its place: 3 on a 24-unit icon, 1 on a 512-unit one).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u8).range(0..=8))]
    precision: Option<u8>,
    /// Make shapes whose outlines do not cross an error (one inside the other, or apart),
    /// instead of morphing through a slit or after moving one onto the other.
    #[arg(long)]
    strict: bool,
    /// Move the destination by DX,DY (user units) for the morph, undone over time: chooses how
    /// the shapes overlap. Without it, shapes that do not overlap are put centroid on centroid (or
    /// pole on pole where that does not overlap either).
    #[arg(long, value_name = "DX,DY", value_parser = parse_offset, allow_hyphen_values = true)]
    offset: Option<(f64, f64)>,
    /// Which part of the overlap stays put: all (every component), N (the N-th largest
    /// component) or X,Y (the component containing that point, in the source's user units).
    /// The other components then move with the parts around them.
    #[arg(
        long,
        value_name = "all|N|X,Y",
        default_value = "all",
        allow_hyphen_values = true
    )]
    core: svgmorph::overlap::CoreChoice,
    /// How shapes pair up: union (each document one region), order (the i-th shape into the
    /// i-th) or id (by element id); unmatched shapes grow from or shrink to a point.
    #[arg(long, default_value = "union")]
    pair: input::Pairing,
    /// How the destination is sized: fit (its viewBox scaled to the source's height) or keep
    /// (both documents in their own user units).
    #[arg(long, value_name = "fit|keep", default_value = "fit")]
    scale: input::Scale,
    /// Similar shapes (turned, scaled or moved copies) move rather than grow: auto (when the
    /// destination laid onto the source covers at least 90 % of their union), off (always
    /// grow) or rigid (always lay the destination onto the source first). Auto is off with
    /// --offset or --strict.
    #[arg(long, value_name = "auto|off|rigid", default_value = "auto")]
    motion: svgmorph::Motion,
    /// Print nothing but errors.
    #[arg(short, long)]
    quiet: bool,
}

/// What -o writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    /// Animated SVG with SMIL keyframes.
    Svg,
    /// Animated GIF.
    Gif,
    /// Animated PNG (APNG).
    Png,
    /// A self-contained HTML preview page.
    Html,
    /// CSS keyframes with a class per shape.
    Css,
    /// Lottie JSON.
    Lottie,
}

/// A --background: a colour, or none.
#[derive(Clone, Copy, Debug)]
struct Background(Option<resvg::tiny_skia::Color>);

fn parse_background(s: &str) -> Result<Background, String> {
    svgmorph::output::raster::parse_color(s).map(Background)
}

fn parse_format(s: &str) -> Result<Format, String> {
    match s.to_ascii_lowercase().as_str() {
        "svg" => Ok(Format::Svg),
        "gif" => Ok(Format::Gif),
        "png" | "apng" => Ok(Format::Png),
        "html" => Ok(Format::Html),
        "css" => Ok(Format::Css),
        "lottie" | "json" => Ok(Format::Lottie),
        _ => Err(format!(
            "unknown format '{s}' (svg, gif, png, html, css, lottie)"
        )),
    }
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or("expected WIDTHxHEIGHT, e.g. 512x512")?;
    let p = |v: &str| {
        v.trim()
            .parse::<u32>()
            .ok()
            .filter(|&n| (1..=16384).contains(&n))
    };
    match (p(w), p(h)) {
        (Some(w), Some(h)) => Ok((w, h)),
        _ => Err("width and height must be whole numbers from 1 to 16384".into()),
    }
}

fn parse_offset(s: &str) -> Result<(f64, f64), String> {
    let (x, y) = s.split_once(',').ok_or("expected DX,DY, e.g. 10,-5")?;
    match (x.trim().parse::<f64>(), y.trim().parse::<f64>()) {
        (Ok(x), Ok(y)) if x.is_finite() && y.is_finite() => Ok((x, y)),
        _ => Err("DX and DY must be numbers".into()),
    }
}

fn parse_shape(s: &str) -> Result<PathShape, String> {
    match s {
        "boundary" => Ok(PathShape::Boundary),
        "taut" => Ok(PathShape::Taut),
        "auto" => Ok(PathShape::Auto),
        _ => Err("expected boundary, taut or auto".into()),
    }
}

fn main() -> ExitCode {
    // `svgmorph batch LIST` (a file named batch is `./batch`).
    let argv: Vec<std::ffi::OsString> = std::env::args_os().collect();
    if argv.get(1).is_some_and(|a| a == "batch") {
        if argv.len() != 3 {
            eprintln!("svgmorph: usage: svgmorph batch LIST (a file named batch is ./batch)");
            return ExitCode::from(2);
        }
        return batch::batch(std::path::Path::new(&argv[2]));
    }
    let args = Args::parse();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("svgmorph: {e}");
            ExitCode::from(if matches!(e, Error::Usage(_)) { 2 } else { 1 })
        }
    }
}

fn run(args: &Args) -> Result<(), Error> {
    if args.output.is_none() && args.frames.is_none() {
        return Err(Error::Usage(
            "nothing to write: give -o FILE (or -o -) and/or --frames DIR".into(),
        ));
    }
    if !(args.duration.is_finite() && args.duration > 0.0) {
        return Err(Error::Usage(
            "--duration must be a positive number of seconds".into(),
        ));
    }
    let repeat = match args.repeat.as_str() {
        "indefinite" => smil::Repeat::Indefinite,
        n => match n.parse::<f64>() {
            Ok(v) if v.is_finite() && v > 0.0 => smil::Repeat::Count(v),
            _ => {
                return Err(Error::Usage(format!(
                    "--repeat takes a positive count or \"indefinite\", not \"{n}\""
                )))
            }
        },
    };
    check_paths(args)?;
    let density = match args.spacing {
        Some(s) if s.is_finite() && s > 0.0 => Density::Spacing(s),
        Some(_) => return Err(Error::Usage("--spacing must be a positive number".into())),
        None if args.points >= 8 => Density::Points(args.points),
        None => return Err(Error::Usage("--points must be at least 8".into())),
    };
    let scene = svgmorph::Scene::load(&args.from, &args.to, args.scale)?;
    if !args.quiet && same_file(&args.from, &args.to) {
        eprintln!(
            "svgmorph: warning: {} is both the source and the destination: the animation stands still",
            args.from.display()
        );
    }
    // A spinner on a terminal while a long morph is built and written (indicatif draws
    // nothing when standard error is not one).
    let spinner = if args.quiet {
        indicatif::ProgressBar::hidden()
    } else {
        let s = indicatif::ProgressBar::new_spinner().with_message("morphing");
        s.enable_steady_tick(std::time::Duration::from_millis(120));
        s
    };
    let _clear = ClearOnDrop(spinner.clone());
    if !args.quiet {
        for d in [&scene.a, &scene.b] {
            for w in &d.warnings {
                eprintln!("svgmorph: warning: {}: {w}", d.path.display());
            }
        }
    }
    let view_box = scene.view_box;
    let options = Options::default()
        .with_density(density)
        .with_method(args.method)
        .with_shape(args.paths)
        .with_strict(args.strict)
        .with_offset(args.offset.map(|(x, y)| kurbo::Vec2::new(x, y)))
        .with_core(args.core)
        .with_motion(args.motion);
    let morphed = scene.morph_paired(&options, args.pair)?;
    let morphs = &morphed.layers;
    spinner.set_message("writing");
    if args.explain {
        for (m, _) in morphs {
            explain(m, args.motion);
        }
    }
    let layers: Vec<smil::Layer> = morphs.iter().map(|(m, f)| (m, *f)).collect();
    let decimals = args.precision.map(usize::from);
    if let Some(out) = &args.output {
        let anim = smil::Animation {
            keyframes: args.keyframes as usize,
            placement: if args.even_keyframes {
                smil::Placement::Even
            } else {
                smil::Placement::Adaptive
            },
            duration: args.duration,
            repeat,
            easing: args.easing,
            decimals,
        };
        let format = output_format(args);
        let bytes = match format {
            Format::Svg => {
                let mut svg = smil::animated_svg_layers(&layers, view_box, &anim).into_bytes();
                if out.as_os_str() == "-" {
                    svg.push(b'\n');
                }
                svg
            }
            Format::Lottie => {
                if !(args.fps.is_finite() && args.fps > 0.0) {
                    return Err(Error::Usage("--fps must be a positive number".into()));
                }
                let json = output::lottie::lottie(&layers, view_box, &anim, args.fps);
                json.to_string().into_bytes()
            }
            Format::Css => {
                let (css, _) = output::css::stylesheet(&layers, view_box, &anim, "svgmorph");
                css.into_bytes()
            }
            Format::Html => {
                // An input read from standard input is shown as the morph's end frame.
                let text = |p: &std::path::Path, t: f64| {
                    std::fs::read_to_string(p)
                        .unwrap_or_else(|_| smil::static_svg_layers(&layers, view_box, t, 4))
                };
                let (ta, tb) = (text(&args.from, 0.0), text(&args.to, 1.0));
                let name = |p: &std::path::Path| {
                    p.file_name().map_or("standard input".into(), |n| {
                        n.to_string_lossy().into_owned()
                    })
                };
                let (na, nb) = (name(&args.from), name(&args.to));
                output::html::preview(&layers, view_box, &anim, [(&na, &ta), (&nb, &tb)])
                    .into_bytes()
            }
            Format::Gif | Format::Png => {
                spinner.set_message("rendering");
                let raster = output::raster::Raster {
                    frames: args.keyframes as usize,
                    duration: args.duration,
                    repeat,
                    easing: args.easing,
                    size: args.size,
                    background: args.background.map_or(
                        (format == Format::Gif).then_some(resvg::tiny_skia::Color::WHITE),
                        |b| b.0,
                    ),
                };
                if format == Format::Gif {
                    output::raster::gif(&layers, view_box, &raster)?
                } else {
                    output::raster::apng(&layers, view_box, &raster)?
                }
            }
        };
        if out.as_os_str() == "-" {
            use std::io::Write;
            let mut so = std::io::stdout().lock();
            so.write_all(&bytes).map_err(|source| Error::Io {
                path: "standard output".into(),
                source,
            })?;
        } else {
            output::write_atomic(out, &bytes)?;
        }
    }
    spinner.finish_and_clear();
    if let Some(dir) = &args.frames {
        // A progress bar on a terminal (indicatif draws nothing when standard error is not one).
        let bar = if args.quiet {
            indicatif::ProgressBar::hidden()
        } else {
            indicatif::ProgressBar::new(u64::from(args.keyframes)).with_style(
                indicatif::ProgressStyle::with_template(
                    "svgmorph: frames {bar:32} {pos}/{len} {elapsed_precise} (eta {eta})",
                )
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
            )
        };
        let written = frames::write_frames(
            &layers,
            view_box,
            dir,
            args.keyframes as usize,
            args.easing,
            args.size,
            &|| bar.inc(1),
        );
        bar.finish_and_clear();
        let written = written?;
        if !args.quiet {
            eprintln!(
                "svgmorph: wrote {} frames to {}",
                written.len(),
                dir.display()
            );
        }
    }
    Ok(())
}

/// Clears a progress line when dropped, on an error too, so the message is not left behind it.
struct ClearOnDrop(indicatif::ProgressBar);

impl Drop for ClearOnDrop {
    fn drop(&mut self) {
        self.0.finish_and_clear();
    }
}

/// Whether two paths name one file (both exist and are the same file).
fn same_file(a: &std::path::Path, b: &std::path::Path) -> bool {
    match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(x), Ok(y)) => x == y,
        _ => false,
    }
}

/// The output extensions svgmorph writes, and their formats.
const WRITTEN_EXTENSIONS: [(&str, Format); 8] = [
    ("json", Format::Lottie),
    ("svg", Format::Svg),
    ("gif", Format::Gif),
    ("png", Format::Png),
    ("apng", Format::Png),
    ("html", Format::Html),
    ("htm", Format::Html),
    ("css", Format::Css),
];

/// The format -o is written in: --format, else its extension, else SVG (standard output and
/// devices).
fn output_format(args: &Args) -> Format {
    if let Some(f) = args.format {
        return f;
    }
    let ext = args
        .output
        .as_ref()
        .and_then(|o| o.extension())
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    WRITTEN_EXTENSIONS
        .iter()
        .find(|(e, _)| Some(*e) == ext.as_deref())
        .map_or(Format::Svg, |&(_, f)| f)
}

/// Refuses outputs that would overwrite an input, or that name a format svgmorph does not write,
/// and two inputs both read from standard input.
fn check_paths(args: &Args) -> Result<(), Error> {
    if args.from.as_os_str() == "-" && args.to.as_os_str() == "-" {
        return Err(Error::Usage(
            "only one of FROM and TO can be read from standard input (-)".into(),
        ));
    }
    let Some(out) = &args.output else {
        return Ok(());
    };
    if out.as_os_str() == "-" {
        return Ok(());
    }
    for input in [&args.from, &args.to] {
        if same_file(out, input) {
            return Err(Error::Usage(format!(
                "-o {} is an input file; choose another output",
                out.display()
            )));
        }
    }
    // A device or pipe (/dev/stdout) is written as it is, whatever its name.
    if std::fs::metadata(out).is_ok_and(|m| !m.is_file() && !m.is_dir()) {
        return Ok(());
    }
    let ext = out
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    if args.format.is_some() {
        return Ok(());
    }
    match ext {
        Some(e) if WRITTEN_EXTENSIONS.iter().any(|(w, _)| *w == e) => Ok(()),
        other => Err(Error::Usage(format!(
            "-o {}: svgmorph writes animated SVG (.svg), GIF (.gif), PNG (.png), an HTML preview (.html), CSS (.css) and Lottie (.json), not {} (or say which with --format)",
            out.display(),
            other.map_or("files without an extension".to_string(), |e| format!(
                ".{e} files"
            ))
        ))),
    }
}

/// Prints why each part got its method, to standard error.
fn explain(morph: &Morph, motion: svgmorph::Motion) {
    use svgmorph::chains::PartKind;
    eprintln!(
        "svgmorph: {} parts, {} vertices",
        morph.parts.len(),
        morph.vertex_count()
    );
    match &morph.motion {
        Some(m) => eprintln!(
            "svgmorph: motion: the source is carried onto the destination by {} (laid onto the source, the destination covers {:.4} of their union, {:.4} as drawn; {} overlays); the rest grows in the carried frame",
            m.onto_source.inverse().describe(),
            m.iou_aligned,
            m.iou_drawn,
            m.evaluations
        ),
        None if motion == svgmorph::Motion::Off => {
            eprintln!("svgmorph: motion: none (--motion off); the shapes grow as drawn")
        }
        None => {
            use svgmorph::align::{align, MOTION_GAIN, MOTION_IOU};
            let why = match align(&morph.a, &morph.b) {
                Some(al) => format!(
                    "carried at best (by {}) the source covers {:.4} of the shapes' union, {:.4} as drawn; motion needs {MOTION_IOU}, aligning taking away {MOTION_GAIN} of the difference, and no --offset or --strict",
                    al.onto_source.inverse().describe(),
                    al.iou_aligned,
                    al.iou_drawn
                ),
                None => "a shape has no area".to_string(),
            };
            eprintln!("svgmorph: motion: none, the shapes grow as drawn: {why}")
        }
    }
    for (i, (part, c)) in morph.layout.parts.iter().zip(&morph.choices).enumerate() {
        let kind = match part.kind {
            PartKind::Absorbed => "absorbed",
            PartKind::Grown => "grown",
        };
        let scores: Vec<String> = c
            .scores
            .iter()
            .map(|(u, s)| {
                if s.is_nan() {
                    format!("{u}")
                } else {
                    format!("{u} {s:.4}")
                }
            })
            .collect();
        let why = if c.untried > 0 {
            format!(
                "a score of 0, which no later candidate can beat; {} not tried",
                c.untried
            )
        } else if c.scores.len() > 1 {
            "the lowest score".to_string()
        } else {
            "as asked".to_string()
        };
        eprintln!(
            "part {i}: {kind}, area {:.1}, C_out {} / C_in {} vertices, d_max {:.2}: {} ({why}; {})",
            c.area,
            part.c_out.len(),
            part.c_in.len(),
            c.depth,
            c.used,
            scores.join(", ")
        );
    }
}
