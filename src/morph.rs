//! The whole pipeline for two regions: overlap, chains, resampling, paths, merge.

use crate::align::{self, Alignment, Motion};
use crate::chains::{self, ChainEnd, Layout, Part, PartKind};
use crate::distance::{self, Matching};
use crate::error::{End, Error, NoCrossing, Result, Unsupported};
use crate::geometry::similarity::Similarity;
use crate::geometry::untangle::untangle;
use crate::geometry::Point;
use crate::geometry::{Region, Ring};
use crate::merge::{self, Track};
use crate::overlap::{meet, CoreChoice, Overlap};
use crate::paths::island::IslandPaths;
use crate::paths::{self, Choice, Method, PartPaths, PathShape};
use crate::resample::Density;
use crate::resample::{self, Sampling};
use kurbo::Vec2;
use rayon::prelude::*;

/// The largest share of a shape's area by which an end frame may differ from it (resampling
/// error on small details); a morph beyond it is refused.
pub const END_TOLERANCE: f64 = 0.01;

/// The share of area by which a morph that moves (see [`Motion`]) aims to keep its end
/// frames off the inputs: it is built at a higher vertex count (up to [`MAX_REFINE`] times)
/// while they are off by more, and refused only beyond [`END_TOLERANCE`].
pub const MOTION_END_TOLERANCE: f64 = 0.005;

/// How many times the asked vertex count a morph may be built at to keep its end frames
/// exact (see [`Morph::with_methods`]).
pub const MAX_REFINE: usize = 4;

/// The vertex count a morph aims at when neither spacing nor count is given.
pub const DEFAULT_POINTS: usize = 500;

/// How to build a morph: start from [`Options::default`] and change what differs with the
/// `with_*` setters (new settings may be added, so the fields are not built by hand outside
/// the crate).
///
/// ```
/// use svgmorph::{Density, Method, Options};
/// let options = Options::default()
///     .with_density(Density::Points(2000))
///     .with_method(Method::Perimeter);
/// assert_eq!(options.method, Method::Perimeter);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct Options {
    /// Resampling density: a spacing in user units, or a target vertex count.
    pub density: Density,
    /// The path method for every part (see [`Morph::with_methods`] to choose per part).
    pub method: Method,
    /// How Perimeter paths run.
    pub shape: PathShape,
    /// Refuse shapes whose outlines do not cross (one inside the other, or apart) instead of
    /// morphing them through a slit, or after moving one onto the other.
    pub strict: bool,
    /// Move the destination by this for the morph (the move is undone over time), choosing
    /// how the two shapes overlap; by default they are used where they are drawn, and shapes
    /// that do not overlap are put centroid on centroid, or pole on pole where that does not
    /// overlap either (the centres of their widest inscribed circles).
    pub offset: Option<Vec2>,
    /// Which components of the overlap are the core; by default all of them.
    pub core: CoreChoice,
    /// Whether similar shapes move (turn, scale, slide) rather than grow; see [`Motion`].
    /// An explicit `offset`, or `strict` (the paper's method alone), turns [`Motion::Auto`]
    /// off.
    pub motion: Motion,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            density: Density::Points(DEFAULT_POINTS),
            method: Method::Auto,
            shape: PathShape::Auto,
            strict: false,
            offset: None,
            core: CoreChoice::All,
            motion: Motion::Auto,
        }
    }
}

impl Options {
    /// With this resampling density.
    pub fn with_density(mut self, density: Density) -> Options {
        self.density = density;
        self
    }

    /// With this path method for every part.
    pub fn with_method(mut self, method: Method) -> Options {
        self.method = method;
        self
    }

    /// With Perimeter paths of this shape.
    pub fn with_shape(mut self, shape: PathShape) -> Options {
        self.shape = shape;
        self
    }

    /// Refusing (or not) shapes whose outlines do not cross.
    pub fn with_strict(mut self, strict: bool) -> Options {
        self.strict = strict;
        self
    }

    /// With the destination moved by `offset` for the morph (`None`: where drawn, or moved
    /// to overlap if the shapes are apart).
    pub fn with_offset(mut self, offset: Option<Vec2>) -> Options {
        self.offset = offset;
        self
    }

    /// With these components of the overlap as the core.
    pub fn with_core(mut self, core: CoreChoice) -> Options {
        self.core = core;
        self
    }

    /// With this choice between motion and growth for similar shapes.
    pub fn with_motion(mut self, motion: Motion) -> Options {
        self.motion = motion;
        self
    }
}

/// A morph from region A to region B: a ring whose every vertex has a path.
#[derive(Clone, Debug)]
pub struct Morph {
    /// The source region.
    pub(crate) a: Region,
    /// The destination region.
    pub(crate) b: Region,
    /// Core and parts, as computed from the flattened outlines.
    pub(crate) overlap: Overlap,
    /// The resampled chains.
    pub(crate) layout: Layout,
    /// Paths of every part, indexed like `layout.parts`.
    pub(crate) parts: Vec<PartPaths>,
    /// How each part's paths were chosen, indexed like `layout.parts`.
    pub(crate) choices: Vec<Choice>,
    /// Paths of every island, indexed like `layout.islands`.
    pub(crate) islands: Vec<IslandPaths>,
    tracks: Vec<Vec<Track>>,
    /// The destination was moved by this for the morph; `rings_at` moves it back over time.
    pub(crate) offset: Vec2,
    /// The similarity that laid the destination onto the source, when the morph moves
    /// (see [`Motion`]); `rings_at` carries the frames back by its share of the inverse.
    pub(crate) motion: Option<Alignment>,
    /// The similarity that carries the growth's frame to where the destination is drawn, at
    /// t = 1 (the inverse of the alignment, or the offset taken back); `rings_at` applies its
    /// share `t` of it. One mechanism for both moves.
    carry_end: Option<Similarity>,
    /// How near an edge [`untangle`] takes a vertex of an in-between frame to be.
    reach: f64,
    /// Which vertices of each ring never move (what [`untangle`] leaves alone).
    fixed: Vec<Vec<bool>>,
    /// Each part's window of morph time: it moves from the first instant to the second.
    windows: Vec<(f64, f64)>,
}

impl Morph {
    /// Builds the morph of `a` into `b`.
    pub fn new(a: &Region, b: &Region, options: &Options) -> Result<Morph> {
        Morph::with_methods(a, b, options, |_, _| options.method)
    }

    /// Builds the morph of `a` into `b`, asking `choose` for the method of each part (given
    /// its index and its resampled chains).
    ///
    /// A morph whose end frames would miss the inputs by more than [`END_TOLERANCE`] at a
    /// density given as a vertex count (small details the resampling's chords cut off: thin
    /// bands with tight ends) is built again at twice the count, up to [`MAX_REFINE`] times it,
    /// before it is refused.
    pub fn with_methods(
        a: &Region,
        b: &Region,
        options: &Options,
        choose: impl Fn(usize, &Part) -> Method + Sync,
    ) -> Result<Morph> {
        // Read each region by its rings' winding (nonzero), as a renderer does.
        let normal = |r: &Region| {
            crate::geometry::boolean::boolean(
                r,
                &Vec::new(),
                i_overlay::core::overlay_rule::OverlayRule::Subject,
            )
        };
        let (a, b) = rayon::join(|| normal(a), || normal(b));
        // Similar shapes move: the growth runs between the source and the destination laid
        // onto it, and the carry takes the frames to where the destination is drawn.
        let motion = match options.motion {
            Motion::Auto if options.offset.is_some() || options.strict => None,
            mode => align::decide(mode, &a, &b),
        };
        match Morph::refined(&a, &b, motion, options, &choose, ChainEnd::First) {
            // Where a part's outline passes v_I1 twice, the first pass may end its C_out too
            // early (round a hole joined at a touch point): built again, each C_out ending at
            // the pass that goes on into its C_in. The first refusal is told if that is off too.
            Err(
                e @ Error::Unsupported {
                    reason: Unsupported::EndOff { .. },
                    ..
                },
            ) => Morph::refined(&a, &b, motion, options, &choose, ChainEnd::IntoCIn).or(Err(e)),
            other => other,
        }
    }

    /// The morph of the nonzero-filled `a` into `b`, built again at a finer density while an
    /// end frame is off ([`Morph::with_methods`]), C_outs ending as `end` says; refused if
    /// still off.
    fn refined(
        a: &Region,
        b: &Region,
        motion: Option<Alignment>,
        options: &Options,
        choose: &(impl Fn(usize, &Part) -> Method + Sync),
        end: ChainEnd,
    ) -> Result<Morph> {
        let mut options = *options;
        let first = options.density;
        loop {
            let morph = Morph::build(a, b, motion, &options, choose, end)?;
            // A morph that moves aims at end frames within MOTION_END_TOLERANCE, refining
            // while it can, and is refused only beyond END_TOLERANCE.
            let aim = match motion {
                Some(_) => MOTION_END_TOLERANCE,
                None => END_TOLERANCE,
            };
            let refinable = matches!(
                (options.density, first),
                (Density::Points(n), Density::Points(n0)) if n < MAX_REFINE * n0
            );
            match morph.end_error() {
                Some((share, _)) if share > aim && refinable => {
                    if let Density::Points(n) = options.density {
                        options.density = Density::Points(2 * n);
                    }
                }
                Some((share, end)) if share > END_TOLERANCE => {
                    return Err(Error::Unsupported {
                        pair: None,
                        reason: Unsupported::EndOff { end, share },
                    });
                }
                _ => return Ok(morph),
            }
        }
    }

    fn build(
        a: &Region,
        b: &Region,
        motion: Option<Alignment>,
        options: &Options,
        choose: impl Fn(usize, &Part) -> Method + Sync,
        end: ChainEnd,
    ) -> Result<Morph> {
        let drawn_b = b;
        let laid;
        let b = match motion {
            Some(m) => {
                laid = m.onto_source.region(b);
                &laid
            }
            None => b,
        };
        // Where the shapes do not overlap, the destination is moved onto the source for the
        // morph (centroid on centroid, or by the caller's offset) and the move is undone over time.
        let given = match motion {
            Some(_) => Vec2::ZERO,
            None => options.offset.unwrap_or(Vec2::ZERO),
        };
        let search = options.offset.is_none() && motion.is_none() && !options.strict;
        let (ov, offset) = meet(a, b, given, search, options.core)?;
        let spacing = resample::spacing(a, b, options.density)?;
        // Slivers are as thin as flattening error: a few times its tolerance, at most a quarter
        // of the spacing.
        let diag = crate::geometry::polygon::bbox(a.iter().chain(b.iter()).flatten().flatten())
            .map_or(0.0, |r| r.width().hypot(r.height()));
        let min_width = (4.0 * crate::geometry::flatten::tolerance_for(diag)).min(0.25 * spacing);
        if ov.core.is_empty() && offset != Vec2::ZERO && options.offset.is_none() {
            return Err(Error::NoCrossing {
                pair: None,
                reason: NoCrossing::ApartEvenMoved,
            });
        }
        let mut layout = chains::layout_with(&ov, !options.strict, min_width, end)?;
        let sampling = Sampling::new(&layout, spacing);
        resample::resample_outlines(&mut layout, &sampling);
        let matchings: Vec<Matching> = layout
            .parts
            .par_iter_mut()
            .map(|p| distance::matching(p, &sampling))
            .collect();
        // Parts are independent: both cores build them.
        let (parts, choices): (Vec<PartPaths>, Vec<Choice>) = layout
            .parts
            .par_iter()
            .zip(&matchings)
            .enumerate()
            .map(|(i, (p, mm))| paths::build(p, mm, choose(i, p), options.shape))
            .unzip();
        let islands: Vec<IslandPaths> = layout
            .islands
            .par_iter()
            .map(|i| IslandPaths::new(&i.ring, i.present_at_start))
            .collect();
        let tracks = merge::merge(&layout, &parts, &islands);
        // The paper's own methods keep its timing: every part over the whole morph.
        let windows = match options.method {
            Method::Auto | Method::Depth => windows(&layout.parts, &choices),
            _ => vec![(0.0, 1.0); layout.parts.len()],
        };
        let fixed = tracks
            .iter()
            .map(|ring| ring.iter().map(|t| matches!(t, Track::Fixed(_))).collect())
            .collect();
        let morph = Morph {
            a: a.clone(),
            b: drawn_b.clone(),
            overlap: ov,
            layout,
            parts,
            choices,
            islands,
            tracks,
            offset,
            motion,
            carry_end: carry_end(motion, offset),
            reach: sampling.reach,
            fixed,
            windows,
        };
        Ok(morph)
    }

    /// The end frame farthest from its input, as the share of the input's area it misses or
    /// adds, and which end it is (`None` when neither end has an area to trace). A morph
    /// beyond [`END_TOLERANCE`] is refused: a wrong animation is worse than a clear error.
    fn end_error(&self) -> Option<(f64, End)> {
        use crate::geometry::polygon::region_area;
        use i_overlay::core::overlay_rule::OverlayRule;
        let ends = [
            (0.0, &self.a, End::Source),
            (1.0, &self.b, End::Destination),
        ];
        // Share of each end's target area that the end frame misses or adds; both cores.
        let offs: Vec<Option<f64>> = ends
            .par_iter()
            .map(|&(t, target, _)| {
                let area = region_area(target);
                // Nothing to trace (a shape that vanishes, or one that appears): `None`.
                (area > 0.0).then(|| {
                    let rings: Region = self.rings_at(t).into_iter().map(|r| vec![r]).collect();
                    crate::geometry::boolean::boolean_area(&rings, target, OverlayRule::Xor) / area
                })
            })
            .collect();
        // The first end past the tolerance is told, as before, else the worse one.
        let both: Vec<(f64, End)> = ends
            .iter()
            .zip(offs)
            .filter_map(|(&(_, _, name), off)| off.map(|o| (o, name)))
            .collect();
        both.iter()
            .copied()
            .find(|&(o, _)| o > END_TOLERANCE)
            .or_else(|| both.iter().copied().max_by(|x, y| x.0.total_cmp(&y.0)))
    }

    /// The source region (read by its rings' winding, as a renderer does).
    pub fn source(&self) -> &Region {
        &self.a
    }

    /// The destination region, where it is drawn.
    pub fn destination(&self) -> &Region {
        &self.b
    }

    /// Core and parts (step 2), in the growth's frame.
    pub fn overlap(&self) -> &Overlap {
        &self.overlap
    }

    /// The resampled chains (steps 3 to 5): the core's runs, the parts, the islands.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// How each part's paths were chosen (step 6), indexed like `layout().parts`.
    pub fn choices(&self) -> &[Choice] {
        &self.choices
    }

    /// The move of the destination for the morph (undone over time) when the shapes were put
    /// onto each other to overlap; zero otherwise.
    pub fn offset(&self) -> Vec2 {
        self.offset
    }

    /// The similarity that laid the destination onto the source, when the morph moves (see
    /// [`Motion`]).
    pub fn motion(&self) -> Option<Alignment> {
        self.motion
    }

    /// The shape at morph time `t` in [0, 1], as rings (one per outline).
    pub fn rings_at(&self, t: f64) -> Vec<Ring> {
        let t = t.clamp(0.0, 1.0);
        let mut rings = merge::rings_at(&self.tracks, &self.parts, &self.islands, &self.windows, t);
        if t > 0.0 && t < 1.0 {
            untangle(&mut rings, &self.fixed, self.reach);
        }
        if let Some(carry) = self.carry(t) {
            for p in rings.iter_mut().flatten() {
                *p = carry.apply(*p);
            }
        }
        rings
    }

    /// The similarity that carries the growth's frame at morph time `t` to where the frame
    /// is shown: the share `t` of the way from the identity to the inverse of the alignment
    /// (angle linearly, scale geometrically, pivot in a straight line), or of the offset's
    /// move taken back. `None` when the morph does not move, or at `t = 0`.
    pub fn carry(&self, t: f64) -> Option<Similarity> {
        let t = t.clamp(0.0, 1.0);
        self.carry_end.filter(|_| t > 0.0).map(|c| c.at(t))
    }

    /// The destination where the growth meets it: laid onto the source when the morph moves,
    /// moved by the offset when the shapes were moved to overlap, as drawn otherwise.
    pub fn placed_destination(&self) -> Region {
        match self.carry_end {
            Some(c) => c.inverse().region(&self.b),
            None => self.b.clone(),
        }
    }

    /// `region`, shown at morph time `t`, taken back into the growth's frame (where the core
    /// and the parts are): the inverse of what [`Morph::rings_at`] does after the growth.
    pub fn unmoved(&self, t: f64, region: &Region) -> Region {
        match self.carry(t) {
            Some(c) => c.inverse().region(region),
            None => region.clone(),
        }
    }

    /// Number of vertices of all the morphing outlines together (the same at every t).
    pub fn vertex_count(&self) -> usize {
        self.tracks.iter().map(Vec::len).sum()
    }
}

/// The carry at t = 1 of a morph that moved the destination: the alignment undone, or the
/// offset taken back (a translation about the origin, so that its share `t` moves every point
/// by exactly `-offset * t`).
fn carry_end(motion: Option<Alignment>, offset: Vec2) -> Option<Similarity> {
    match motion {
        Some(m) => Some(m.onto_source.inverse()),
        None if offset != Vec2::ZERO => Some(Similarity {
            pivot: Point::ZERO,
            to: (-offset).to_point(),
            angle: 0.0,
            scale: 1.0,
        }),
        None => None,
    }
}

/// Share of the morph over which absorbed parts sink: from t = 0 to this.
const SINK: f64 = 0.7;

/// Share of the morph over which grown parts grow: from t = 1 − this, to t = 1 for the deepest.
const GROW: f64 = 0.7;

/// The least share of [`GROW`] a grown part takes, however shallow it is.
const SHALLOWEST: f64 = 0.5;

/// Each part's window of morph time ([`Morph::rings_at`] runs the part from its start at the
/// first instant to its end at the second), for `auto` and `depth` (the paper's methods run
/// every part over the whole morph).
///
/// Where parts of both kinds move, absorbed parts sink over the first [`SINK`] of the morph and
/// grown parts grow over the last [`GROW`] (where only one kind moves, over the whole morph):
/// so the longest fronts of the two kinds are not all drawn at once (the outline of an
/// in-between is never much longer than the blend of the two ends'). A grown part's front
/// moves at the speed of the deepest grown part's, so a shallow one (a thin band, grown from
/// both its sides) closes before the end instead of leaving a slit open until t = 1; it still
/// takes at least [`SHALLOWEST`] of the window, so no part rushes.
fn windows(parts: &[Part], choices: &[Choice]) -> Vec<(f64, f64)> {
    // Where only one kind moves, it has the whole morph: nothing waits for the other.
    let both = parts.iter().any(|p| p.kind == PartKind::Absorbed)
        && parts.iter().any(|p| p.kind == PartKind::Grown);
    let (sink, grow) = if both { (SINK, GROW) } else { (1.0, 1.0) };
    let deepest = parts
        .iter()
        .zip(choices)
        .filter(|(p, _)| p.kind == PartKind::Grown)
        .map(|(_, c)| c.depth)
        .fold(0.0f64, f64::max);
    parts
        .iter()
        .zip(choices)
        .map(|(p, c)| match p.kind {
            PartKind::Absorbed => (0.0, sink),
            PartKind::Grown => {
                let share = if deepest > 0.0 {
                    (c.depth / deepest).clamp(SHALLOWEST, 1.0)
                } else {
                    1.0
                };
                (1.0 - grow, 1.0 - grow + grow * share)
            }
        })
        .collect()
}
