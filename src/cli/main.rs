//! The `svgmorph` command line.

mod batch;
mod run;

use clap::Parser;
use run::run;
use std::path::PathBuf;
use std::process::ExitCode;
use svgmorph::output::smil;
use svgmorph::{input, Easing, Method, PathShape};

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
    #[arg(long, value_name = "N", default_value_t = svgmorph::DEFAULT_POINTS)]
    points: usize,
    /// Keyframes in the animation (half of them even, the rest where a player's straight
    /// lines would stray from the morph, and up to as many again where they would cross an
    /// outline), and the frames written by --frames.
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
    /// Write keyframes as cubic Béziers (one command structure for all keyframes, corners
    /// kept, within the precision's bound of the polyline: 1/10,000 of the drawing's diagonal,
    /// or what --precision rounds to where coarser) instead of polylines: SVG, CSS and the
    /// HTML preview.
    #[arg(long)]
    curves: bool,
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
    core: svgmorph::CoreChoice,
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
            ExitCode::from(e.exit_code())
        }
    }
}
