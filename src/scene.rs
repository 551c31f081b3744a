//! The front door: two SVG documents placed in one canvas, morphed shape by shape, and written.
//!
//! ```
//! use svgmorph::{Options, Scene};
//! let a = r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 24 24"><rect x="4" y="4" width="16" height="16"/></svg>"#;
//! let b = r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 24 24"><circle cx="12" cy="12" r="9"/></svg>"#;
//! let scene = Scene::from_svg(a, b)?;
//! let morphed = scene.morph(&Options::default())?;
//! let smil = morphed.to_smil(&svgmorph::output::smil::Animation::default_for(scene.view_box));
//! assert!(smil.contains("<animate"));
//! let half_way = morphed.rings_at(0.5);
//! assert_eq!(half_way.len(), 1);
//! let lottie = morphed.to_lottie(&svgmorph::output::smil::Animation::default_for(scene.view_box), 30.0);
//! assert_eq!(lottie["fr"], 30.0);
//! let pixels = morphed.frame(0.5, (64, 64))?;
//! assert!(pixels.pixels().iter().any(|p| p.alpha() > 0));
//! # Ok::<(), svgmorph::Error>(())
//! ```

use crate::error::{Error, Result};
use crate::geometry::Ring;
use crate::input::{self, Document, Paint, Pairing, Scale};
use crate::output::raster::Raster;
use crate::output::smil::{self, Animation};
use crate::{output, Easing};
use crate::{Morph, Options};
use kurbo::Rect;
use std::path::Path;

/// Two documents in one canvas: the destination placed on the source by a [`Scale`] rule.
#[derive(Clone, Debug)]
pub struct Scene {
    /// The source document.
    pub a: Document,
    /// The destination document, placed in the source's user units.
    pub b: Document,
    /// The output's viewBox: the union of the two documents' viewBoxes as placed.
    pub view_box: Rect,
}

/// The morphs of a scene, one per pair of shapes, with their paints at t = 0 and t = 1.
#[derive(Clone, Debug)]
pub struct Morphed {
    /// One morph per pair of shapes, drawn in this order.
    pub layers: Vec<(Morph, (Paint, Paint))>,
    /// The output's viewBox.
    pub view_box: Rect,
}

impl Scene {
    /// Parses two SVG documents from text and places them by [`Scale::Fit`].
    pub fn from_svg(a: &str, b: &str) -> Result<Scene> {
        let a = input::parse(a.as_bytes(), Path::new("source"))?;
        let b = input::parse(b.as_bytes(), Path::new("destination"))?;
        Ok(Scene::new(a, b, Scale::Fit))
    }

    /// Reads two SVG files (both at once) and places them by `scale`. `-` reads standard
    /// input.
    pub fn load(a: &Path, b: &Path, scale: Scale) -> Result<Scene> {
        // The source's error, if both fail, is the one told.
        let (a, b) = rayon::join(|| input::load(a), || input::load(b));
        Ok(Scene::new(a?, b?, scale))
    }

    /// Places `b` on `a` by `scale`.
    pub fn new(a: Document, mut b: Document, scale: Scale) -> Scene {
        let view_box = input::place_scaled(&a, &mut b, scale);
        Scene { a, b, view_box }
    }

    /// Morphs the two documents, each one region ([`Pairing::Union`]).
    pub fn morph(&self, options: &Options) -> Result<Morphed> {
        self.morph_paired(options, Pairing::Union)
    }

    /// Morphs the shapes of the two documents paired by `pairing`. An error about the pair
    /// (no crossing when strict, a morph that cannot be made exactly) names both documents.
    pub fn morph_paired(&self, options: &Options, pairing: Pairing) -> Result<Morphed> {
        let name = |e: Error| e.for_pair(&self.a.path, &self.b.path);
        let layers = input::pairs(&self.a, &self.b, pairing)
            .into_iter()
            .map(|(ra, rb, fills)| Ok((Morph::new(&ra, &rb, options).map_err(name)?, fills)))
            .collect::<Result<Vec<_>>>()?;
        Ok(Morphed {
            layers,
            view_box: self.view_box,
        })
    }
}

impl Morphed {
    /// The layers as the writers take them.
    pub fn layers(&self) -> Vec<smil::Layer<'_>> {
        self.layers.iter().map(|(m, f)| (m, *f)).collect()
    }

    /// The animated SVG document (SMIL).
    pub fn to_smil(&self, animation: &Animation) -> String {
        smil::animated_svg_layers(&self.layers(), self.view_box, animation)
    }

    /// Every layer's rings at morph time `t` in [0, 1].
    pub fn rings_at(&self, t: f64) -> Vec<Vec<Ring>> {
        self.layers.iter().map(|(m, _)| m.rings_at(t)).collect()
    }

    /// The animation as Lottie JSON at `fps` frames a second (see [`output::lottie`]).
    pub fn to_lottie(&self, animation: &Animation, fps: f64) -> serde_json::Value {
        output::lottie::lottie(&self.layers(), self.view_box, animation, fps)
    }

    /// The animation as CSS keyframes, one class `{name}-{i}` per layer (see
    /// [`output::css`]).
    pub fn to_css(&self, animation: &Animation, name: &str) -> String {
        output::css::stylesheet(&self.layers(), self.view_box, animation, name).0
    }

    /// A self-contained HTML preview page, the two `inputs` (name, SVG text) beside the morph
    /// (see [`output::html`]).
    pub fn to_html(&self, animation: &Animation, inputs: [output::html::Input<'_>; 2]) -> String {
        output::html::preview(&self.layers(), self.view_box, animation, inputs)
    }

    /// The animation as an animated GIF (see [`output::raster`]).
    pub fn to_gif(&self, raster: &Raster) -> Result<Vec<u8>> {
        output::raster::gif(&self.layers(), self.view_box, raster)
    }

    /// The animation as an animated PNG (APNG).
    pub fn to_apng(&self, raster: &Raster) -> Result<Vec<u8>> {
        output::raster::apng(&self.layers(), self.view_box, raster)
    }

    /// The frame at morph time `t`, rendered by resvg at `size` pixels (the drawing fitted
    /// and centred).
    pub fn frame(&self, t: f64, size: (u32, u32)) -> Result<resvg::tiny_skia::Pixmap> {
        output::frames::render_layers(&self.layers(), self.view_box, t, size)
    }

    /// Writes `count` PNG frames into `dir`, evenly spaced in wall time with `easing` (see
    /// [`output::frames::write_frames`]); returns the files written.
    pub fn write_frames(
        &self,
        dir: &Path,
        count: usize,
        easing: Easing,
        size: (u32, u32),
    ) -> Result<Vec<std::path::PathBuf>> {
        output::frames::write_frames(
            &self.layers(),
            self.view_box,
            dir,
            count,
            easing,
            size,
            &|| {},
        )
    }
}
