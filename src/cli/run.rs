//! One job of the command line: read, morph, write.

use crate::{Args, Format};
use std::path::Path;
use svgmorph::output::{self, frames, smil};
use svgmorph::{Density, Error, Morphed, Options};

/// Why a job failed: a command-line value (exit code 2), or the morph or its files.
#[derive(Debug)]
pub(crate) enum Failure {
    /// A command-line value is out of range, or the arguments contradict each other.
    Usage(String),
    /// Reading, morphing or writing failed.
    Morph(Error),
}

impl From<Error> for Failure {
    fn from(e: Error) -> Failure {
        Failure::Morph(e)
    }
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Failure::Usage(m) => f.write_str(m),
            Failure::Morph(e) => e.fmt(f),
        }
    }
}

impl Failure {
    /// 2 for a value the command line or the library refused, 1 for everything else.
    pub(crate) fn exit_code(&self) -> u8 {
        match self {
            Failure::Usage(_) | Failure::Morph(Error::Invalid { .. }) => 2,
            Failure::Morph(_) => 1,
        }
    }
}

/// The settings of a job that the command line checks before reading anything.
struct Settings {
    repeat: smil::Repeat,
    density: Density,
}

/// Checks the values clap cannot: what to write, the duration, the repeat count, the output
/// path and the density, in that order.
fn settings(args: &Args) -> Result<Settings, Failure> {
    if args.output.is_none() && args.frames.is_none() {
        return Err(Failure::Usage(
            "nothing to write: give -o FILE (or -o -) and/or --frames DIR".into(),
        ));
    }
    if !(args.duration.is_finite() && args.duration > 0.0) {
        return Err(Failure::Usage(
            "--duration must be a positive number of seconds".into(),
        ));
    }
    let repeat = match args.repeat.as_str() {
        "indefinite" => smil::Repeat::Indefinite,
        n => match n.parse::<f64>() {
            Ok(v) if v.is_finite() && v > 0.0 => smil::Repeat::Count(v),
            _ => {
                return Err(Failure::Usage(format!(
                    "--repeat takes a positive count or \"indefinite\", not \"{n}\""
                )))
            }
        },
    };
    check_paths(args)?;
    let density = match args.spacing {
        Some(s) if s.is_finite() && s > 0.0 => Density::Spacing(s),
        Some(_) => return Err(Failure::Usage("--spacing must be a positive number".into())),
        None if args.points >= 8 => Density::Points(args.points),
        None => return Err(Failure::Usage("--points must be at least 8".into())),
    };
    Ok(Settings { repeat, density })
}

/// Runs one job.
pub(crate) fn run(args: &Args) -> Result<(), Failure> {
    let Settings { repeat, density } = settings(args)?;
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
    let options = Options::default()
        .with_density(density)
        .with_method(args.method)
        .with_shape(args.paths)
        .with_strict(args.strict)
        .with_offset(args.offset.map(|(x, y)| kurbo::Vec2::new(x, y)))
        .with_core(args.core)
        .with_motion(args.motion);
    let morphed = scene.morph_paired(&options, args.pair)?;
    spinner.set_message("writing");
    if args.explain {
        for (m, _) in &morphed.layers {
            for line in m.explain(args.motion).lines() {
                eprintln!("svgmorph: {line}");
            }
        }
    }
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
            decimals: args.precision.map(usize::from),
            curves: args.curves,
        };
        let bytes = encode(args, &morphed, &anim, &spinner)?;
        write_output(out, &bytes)?;
    }
    spinner.finish_and_clear();
    if let Some(dir) = &args.frames {
        write_frame_files(args, &morphed, dir)?;
    }
    Ok(())
}

/// The bytes of -o in its format.
fn encode(
    args: &Args,
    morphed: &Morphed,
    anim: &smil::Animation,
    spinner: &indicatif::ProgressBar,
) -> Result<Vec<u8>, Failure> {
    let layers = morphed.layers();
    let view_box = morphed.view_box;
    let format = output_format(args);
    Ok(match format {
        Format::Svg => {
            let mut svg = morphed.to_smil(anim).into_bytes();
            if args.output.as_ref().is_some_and(|o| o.as_os_str() == "-") {
                svg.push(b'\n');
            }
            svg
        }
        Format::Lottie => {
            if !(args.fps.is_finite() && args.fps > 0.0) {
                return Err(Failure::Usage("--fps must be a positive number".into()));
            }
            morphed.to_lottie(anim, args.fps).to_string().into_bytes()
        }
        Format::Css => morphed.to_css(anim, "svgmorph").into_bytes(),
        Format::Html => {
            // An input read from standard input is shown as the morph's end frame.
            let text = |p: &Path, t: f64| {
                std::fs::read_to_string(p)
                    .unwrap_or_else(|_| smil::static_svg_layers(&layers, view_box, t, 4))
            };
            let (ta, tb) = (text(&args.from, 0.0), text(&args.to, 1.0));
            let name = |p: &Path| {
                p.file_name().map_or("standard input".into(), |n| {
                    n.to_string_lossy().into_owned()
                })
            };
            let (na, nb) = (name(&args.from), name(&args.to));
            morphed.to_html(anim, [(&na, &ta), (&nb, &tb)]).into_bytes()
        }
        Format::Gif | Format::Png => {
            spinner.set_message("rendering");
            let raster = output::raster::Raster {
                frames: args.keyframes as usize,
                duration: args.duration,
                repeat: anim.repeat,
                easing: args.easing,
                size: args.size,
                background: args.background.map_or(
                    (format == Format::Gif).then_some(resvg::tiny_skia::Color::WHITE),
                    |b| b.0,
                ),
            };
            if format == Format::Gif {
                morphed.to_gif(&raster)?
            } else {
                morphed.to_apng(&raster)?
            }
        }
    })
}

/// Writes -o: to standard output for "-", else whole or not at all.
fn write_output(out: &Path, bytes: &[u8]) -> Result<(), Error> {
    if out.as_os_str() == "-" {
        use std::io::Write;
        let mut so = std::io::stdout().lock();
        so.write_all(bytes).map_err(|source| Error::Io {
            path: "standard output".into(),
            source,
        })
    } else {
        output::write_atomic(out, bytes)
    }
}

/// Writes --frames into `dir`, with a progress bar on a terminal (indicatif draws nothing when
/// standard error is not one).
fn write_frame_files(args: &Args, morphed: &Morphed, dir: &Path) -> Result<(), Error> {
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
        &morphed.layers(),
        morphed.view_box,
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
pub(crate) fn output_format(args: &Args) -> Format {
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
fn check_paths(args: &Args) -> Result<(), Failure> {
    if args.from.as_os_str() == "-" && args.to.as_os_str() == "-" {
        return Err(Failure::Usage(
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
            return Err(Failure::Usage(format!(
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
        other => Err(Failure::Usage(format!(
            "-o {}: svgmorph writes animated SVG (.svg), GIF (.gif), PNG (.png), an HTML preview (.html), CSS (.css) and Lottie (.json), not {} (or say which with --format)",
            out.display(),
            other.map_or("files without an extension".to_string(), |e| format!(
                ".{e} files"
            ))
        ))),
    }
}
