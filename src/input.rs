//! Reading SVG files into regions (paper step 1).
//!
//! usvg resolves CSS, `use`, basic shapes and transforms; every visible filled path is
//! flattened with kurbo and the paths of one document are combined, each by its own fill rule,
//! into one region in the document's user units (its viewBox coordinates).

use crate::error::{Error, Result};
use crate::geometry::flatten::{flatten_path, tolerance_for};
use crate::geometry::{region_from_xy, region_to_xy, Region, Ring};
use i_overlay::core::fill_rule::FillRule;
use i_overlay::float::simplify::SimplifyShape;
use kurbo::{Affine, BezPath, Rect};
use std::path::{Path, PathBuf};

/// Files larger than this are refused before parsing (64 MiB).
pub const MAX_FILE_SIZE: u64 = 64 << 20;

/// Coordinates beyond this magnitude (user units) are refused as malformed.
pub const MAX_COORDINATE: f64 = 1e7;

/// An sRGB colour with opacity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Paint {
    /// Red, green and blue, 0–255.
    pub rgb: [u8; 3],
    /// Fill opacity in [0, 1].
    pub opacity: f64,
}

impl Default for Paint {
    fn default() -> Self {
        Paint {
            rgb: [0, 0, 0],
            opacity: 1.0,
        }
    }
}

/// One input document, reduced to what the morph needs.
#[derive(Clone, Debug)]
pub struct Document {
    /// Where it came from (for messages).
    pub path: PathBuf,
    /// The filled area, in user units.
    pub region: Region,
    /// The viewBox (or `0 0 width height` without one).
    pub view_box: Rect,
    /// The paint of the first filled path.
    pub fill: Paint,
    /// Each painted thing on its own, in document order: the fill and the stroke of every path.
    pub shapes: Vec<Shape>,
    /// What was ignored on the way, one line each.
    pub warnings: Vec<String>,
}

/// One painted thing of a document: a path's fill, or its stroke's outline.
#[derive(Clone, Debug)]
pub struct Shape {
    /// The element's id (`id:stroke` for a stroke), empty if it has none.
    pub id: String,
    /// Its area, in user units.
    pub region: Region,
    /// Its paint.
    pub fill: Paint,
}

/// Reads and parses one SVG file; `-` reads standard input (up to the same size limit).
pub fn load(path: &Path) -> Result<Document> {
    let io = |source| Error::Io {
        path: path.to_path_buf(),
        source,
    };
    if path.as_os_str() == "-" {
        use std::io::Read as _;
        let mut data = Vec::new();
        std::io::stdin()
            .lock()
            .take(MAX_FILE_SIZE + 1)
            .read_to_end(&mut data)
            .map_err(|source| Error::Io {
                path: "standard input".into(),
                source,
            })?;
        if data.len() as u64 > MAX_FILE_SIZE {
            return Err(Error::TooLarge {
                path: "standard input".into(),
                size: data.len() as u64,
                limit: MAX_FILE_SIZE,
            });
        }
        return parse(&data, Path::new("standard input"));
    }
    let size = std::fs::metadata(path).map_err(io)?.len();
    if size > MAX_FILE_SIZE {
        return Err(Error::TooLarge {
            path: path.to_path_buf(),
            size,
            limit: MAX_FILE_SIZE,
        });
    }
    let data = std::fs::read(path).map_err(io)?;
    parse(&data, path)
}

/// Parses SVG data; `path` only names the document in messages.
pub fn parse(data: &[u8], path: &Path) -> Result<Document> {
    let not_svg = |reason: String| Error::NotSvg {
        path: path.to_path_buf(),
        reason,
    };
    let text = std::str::from_utf8(data).map_err(|_| not_svg("not UTF-8 text".into()))?;
    let xml = usvg::roxmltree::Document::parse(text).map_err(|e| not_svg(e.to_string()))?;
    let tree = usvg::Tree::from_xmltree(&xml, &usvg::Options::default())
        .map_err(|e| not_svg(e.to_string()))?;

    let size = tree.size();
    let (view_box, canvas_to_user) = view_box_of(&xml, size.width() as f64, size.height() as f64);
    let tolerance = tolerance_for(view_box.width().hypot(view_box.height()));
    let mut doc = Document {
        path: path.to_path_buf(),
        region: Vec::new(),
        view_box,
        fill: Paint::default(),
        shapes: Vec::new(),
        warnings: unsupported_elements(&xml),
    };
    let mut walker = Walker {
        canvas_to_user,
        tolerance,
        shapes: Vec::new(),
        fill: None,
        doc: &mut doc,
    };
    walker.group(tree.root());
    let shapes = std::mem::take(&mut walker.shapes);
    let fill = walker.fill;
    doc.fill = fill.unwrap_or_default();
    if shapes.is_empty() {
        let detail = if doc.warnings.is_empty() {
            String::new()
        } else {
            format!(" ({})", doc.warnings.join("; "))
        };
        return Err(Error::NoGeometry {
            path: path.to_path_buf(),
            detail,
        });
    }
    let all: Vec<Vec<Vec<[f64; 2]>>> = shapes.into_iter().flat_map(|r| region_to_xy(&r)).collect();
    doc.region = region_from_xy(all.simplify_shape_as::<i64>(FillRule::NonZero));
    if doc.region.is_empty() {
        return Err(Error::NoGeometry {
            path: path.to_path_buf(),
            detail: " (all filled paths have zero area)".into(),
        });
    }
    Ok(doc)
}

struct Walker<'a> {
    canvas_to_user: Affine,
    tolerance: f64,
    shapes: Vec<Region>,
    fill: Option<Paint>,
    doc: &'a mut Document,
}

impl Walker<'_> {
    fn group(&mut self, g: &usvg::Group) {
        if g.clip_path().is_some() || g.mask().is_some() || !g.filters().is_empty() {
            self.warn("clip paths, masks and filters are ignored");
        }
        for node in g.children() {
            match node {
                usvg::Node::Group(g) => self.group(g),
                usvg::Node::Path(p) => self.path(p),
                usvg::Node::Image(_) => self.warn("images are ignored"),
                usvg::Node::Text(_) => self.warn("text is ignored"),
            }
        }
    }

    /// Adds what a path paints: its fill, by its fill rule, and its stroke's outline (the
    /// area the stroke covers, joins, caps and dashes included), as filled area.
    fn path(&mut self, p: &usvg::Path) {
        if !p.is_visible() {
            return;
        }
        let t = p.abs_transform();
        let abs =
            self.canvas_to_user * Affine::new([t.sx, t.ky, t.kx, t.sy, t.tx, t.ty].map(f64::from));
        if let Some(fill) = p.fill() {
            let rule = match fill.rule() {
                usvg::FillRule::NonZero => FillRule::NonZero,
                usvg::FillRule::EvenOdd => FillRule::EvenOdd,
            };
            if self.add(p.data(), abs, rule) {
                let paint = paint_of(fill.paint(), fill.opacity().get() as f64, self.doc);
                self.record(p.id(), paint);
            }
        }
        if let Some(stroke) = p.stroke() {
            // Stroke in the path's own units, finely enough for the whole transform.
            let scale = (abs.determinant().abs().sqrt() * 4.0).clamp(1.0, 1e4) as f32;
            match p.data().stroke(&stroke.to_tiny_skia(), scale) {
                Some(outline) => {
                    if self.add(&outline, abs, FillRule::NonZero) {
                        let paint =
                            paint_of(stroke.paint(), stroke.opacity().get() as f64, self.doc);
                        let id = if p.id().is_empty() {
                            String::new()
                        } else {
                            format!("{}:stroke", p.id())
                        };
                        self.record(&id, paint);
                    }
                }
                None => self.warn("a stroke that could not be outlined is ignored"),
            }
        }
    }

    /// Flattens a path and adds its area by `rule`; whether it added any area.
    fn add(&mut self, path: &usvg::tiny_skia_path::Path, ts: Affine, rule: FillRule) -> bool {
        let rings: Vec<Ring> = flatten_path(&to_bez(path, ts), self.tolerance);
        if rings
            .iter()
            .flatten()
            .any(|q| q.x.abs() > MAX_COORDINATE || q.y.abs() > MAX_COORDINATE)
        {
            self.warn("a path with coordinates beyond 1e7 is ignored");
            return false;
        }
        let xy: Vec<Vec<[f64; 2]>> = rings
            .iter()
            .map(|r| r.iter().map(|q| [q.x, q.y]).collect())
            .collect();
        let region = region_from_xy(xy.simplify_shape_as::<i64>(rule));
        if region.is_empty() {
            return false;
        }
        self.shapes.push(region);
        true
    }

    /// Records the region just added as a shape of its own with this paint.
    fn record(&mut self, id: &str, paint: Paint) {
        if self.fill.is_none() {
            self.fill = Some(paint);
        }
        if let Some(region) = self.shapes.last() {
            self.doc.shapes.push(Shape {
                id: id.to_string(),
                region: region.clone(),
                fill: paint,
            });
        }
    }

    fn warn(&mut self, w: &str) {
        if !self.doc.warnings.iter().any(|x| x == w) {
            self.doc.warnings.push(w.to_string());
        }
    }
}

fn paint_of(paint: &usvg::Paint, opacity: f64, doc: &mut Document) -> Paint {
    match paint {
        usvg::Paint::Color(c) => Paint {
            rgb: [c.red, c.green, c.blue],
            opacity,
        },
        usvg::Paint::LinearGradient(g) => gradient_paint(g.stops(), opacity, doc),
        usvg::Paint::RadialGradient(g) => gradient_paint(g.stops(), opacity, doc),
        usvg::Paint::Pattern(_) => {
            doc.warnings.push("pattern fill drawn as black".into());
            Paint {
                rgb: [0, 0, 0],
                opacity,
            }
        }
    }
}

fn gradient_paint(stops: &[usvg::Stop], opacity: f64, doc: &mut Document) -> Paint {
    doc.warnings
        .push("gradient fill drawn as its first stop colour".into());
    match stops.first() {
        Some(s) => {
            let c = s.color();
            Paint {
                rgb: [c.red, c.green, c.blue],
                opacity: opacity * s.opacity().get() as f64,
            }
        }
        None => Paint {
            rgb: [0, 0, 0],
            opacity,
        },
    }
}

fn to_bez(path: &usvg::tiny_skia_path::Path, ts: Affine) -> BezPath {
    use usvg::tiny_skia_path::PathSegment as S;
    let pt = |p: usvg::tiny_skia_path::Point| ts * kurbo::Point::new(p.x as f64, p.y as f64);
    let mut b = BezPath::new();
    for seg in path.segments() {
        match seg {
            S::MoveTo(p) => b.move_to(pt(p)),
            S::LineTo(p) => b.line_to(pt(p)),
            S::QuadTo(p1, p) => b.quad_to(pt(p1), pt(p)),
            S::CubicTo(p1, p2, p) => b.curve_to(pt(p1), pt(p2), pt(p)),
            S::Close => b.close_path(),
        }
    }
    b
}

/// How the destination document is sized against the source's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Scale {
    /// The destination's viewBox is scaled to the source's height (so icons of one set, drawn
    /// at one height, keep their relative size, and a 24-unit icon morphs into a 512-unit one
    /// at the same size on screen).
    #[default]
    Fit,
    /// Both documents keep their own user units: a small viewBox stays small.
    Keep,
}

impl std::str::FromStr for Scale {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "fit" => Ok(Scale::Fit),
            "keep" => Ok(Scale::Keep),
            _ => Err(format!("unknown scale '{s}' (fit, keep)")),
        }
    }
}

/// Places `b` in `a`'s canvas by the default rule ([`Scale::Fit`]) (see [`Scale`] for the rules).
pub fn place(a: &Document, b: &mut Document) -> Rect {
    place_scaled(a, b, Scale::Fit)
}

/// Places `b` in `a`'s canvas, in `a`'s user units: with [`Scale::Fit`] `b` is scaled by the
/// ratio of the viewBoxes' heights, and its viewBox is centred on `a`'s. Returns the output
/// viewBox, the union of the two viewBoxes so placed, so that neither shape is cut.
pub(crate) fn place_scaled(a: &Document, b: &mut Document, scale: Scale) -> Rect {
    let k = match scale {
        Scale::Fit if b.view_box.height() > 0.0 && a.view_box.height() > 0.0 => {
            a.view_box.height() / b.view_box.height()
        }
        _ => 1.0,
    };
    let (ca, cb) = (a.view_box.center(), b.view_box.center());
    let d = ca - cb;
    let shapes = b.shapes.iter_mut().map(|s| &mut s.region);
    for ring in std::iter::once(&mut b.region)
        .chain(shapes)
        .flatten()
        .flatten()
    {
        for p in ring.iter_mut() {
            if k == 1.0 {
                *p += d;
            } else {
                *p = ca + (*p - cb) * k;
            }
        }
    }
    b.view_box = if k == 1.0 {
        b.view_box + d
    } else {
        Rect::from_center_size(ca, b.view_box.size() * k)
    };
    a.view_box.union(b.view_box)
}

/// How the shapes of the two documents are paired.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Pairing {
    /// Each document is one region, drawn in the first shape's paint.
    #[default]
    Union,
    /// The i-th shape morphs into the i-th, each with its own paint.
    Order,
    /// Shapes with the same element id morph into each other, in the source's order.
    Id,
}

/// The pairs of regions to morph, with their paints at t = 0 and t = 1. Unmatched shapes morph
/// from or to nothing: they grow from, or shrink to, points inside them.
pub fn pairs(a: &Document, b: &Document, how: Pairing) -> Vec<(Region, Region, (Paint, Paint))> {
    let vanish = |s: &Shape| (s.region.clone(), Vec::new(), (s.fill, s.fill));
    let appear = |s: &Shape| (Vec::new(), s.region.clone(), (s.fill, s.fill));
    match how {
        Pairing::Union => vec![(a.region.clone(), b.region.clone(), (a.fill, b.fill))],
        Pairing::Order => {
            let n = a.shapes.len().max(b.shapes.len());
            (0..n)
                .map(|i| match (a.shapes.get(i), b.shapes.get(i)) {
                    (Some(x), Some(y)) => (x.region.clone(), y.region.clone(), (x.fill, y.fill)),
                    (Some(x), None) => vanish(x),
                    (None, Some(y)) => appear(y),
                    (None, None) => unreachable!("i < max of both lengths"),
                })
                .collect()
        }
        Pairing::Id => {
            let mut out = Vec::new();
            let mut used = vec![false; b.shapes.len()];
            for x in &a.shapes {
                let hit = (!x.id.is_empty())
                    .then(|| b.shapes.iter().position(|y| y.id == x.id))
                    .flatten();
                match hit {
                    Some(j) if !used[j] => {
                        used[j] = true;
                        out.push((
                            x.region.clone(),
                            b.shapes[j].region.clone(),
                            (x.fill, b.shapes[j].fill),
                        ));
                    }
                    _ => out.push(vanish(x)),
                }
            }
            out.extend(
                b.shapes
                    .iter()
                    .zip(&used)
                    .filter(|(_, u)| !**u)
                    .map(|(y, _)| appear(y)),
            );
            out
        }
    }
}

impl std::str::FromStr for Pairing {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "union" => Ok(Pairing::Union),
            "order" => Ok(Pairing::Order),
            "id" => Ok(Pairing::Id),
            _ => Err(format!("unknown pairing '{s}' (union, order, id)")),
        }
    }
}

/// The root viewBox and the map from usvg's canvas units back to user units.
fn view_box_of(xml: &usvg::roxmltree::Document, width: f64, height: f64) -> (Rect, Affine) {
    let root = xml.root_element();
    let nums: Vec<f64> = root
        .attribute("viewBox")
        .map(|v| {
            v.split(|c: char| c == ',' || c.is_whitespace())
                .filter(|s| !s.is_empty())
                .filter_map(|s| s.parse().ok())
                .collect()
        })
        .unwrap_or_default();
    let canvas = Rect::new(0.0, 0.0, width, height);
    if nums.len() != 4 || !(nums[2] > 0.0 && nums[3] > 0.0) || nums.iter().any(|v| !v.is_finite()) {
        return (canvas, Affine::IDENTITY);
    }
    let vb = Rect::new(nums[0], nums[1], nums[0] + nums[2], nums[1] + nums[3]);
    let (sx, sy) = (width / vb.width(), height / vb.height());
    let par = root.attribute("preserveAspectRatio").unwrap_or("");
    let to_canvas = if par.trim_start().starts_with("none") {
        Affine::new([sx, 0.0, 0.0, sy, -vb.x0 * sx, -vb.y0 * sy])
    } else {
        let s = if par.contains("slice") {
            sx.max(sy)
        } else {
            sx.min(sy)
        };
        let tx = (width - vb.width() * s) / 2.0 - vb.x0 * s;
        let ty = (height - vb.height() * s) / 2.0 - vb.y0 * s;
        Affine::new([s, 0.0, 0.0, s, tx, ty])
    };
    (vb, to_canvas.inverse())
}

/// Warnings for elements that usvg (built without text support) drops without a word.
fn unsupported_elements(xml: &usvg::roxmltree::Document) -> Vec<String> {
    let mut w = Vec::new();
    if xml.descendants().any(|n| n.has_tag_name("text")) {
        w.push("text is ignored (convert it to paths to morph it)".to_string());
    }
    w
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::polygon::region_area;

    #[test]
    fn even_odd_square_in_square_makes_a_hole() {
        let svg = br#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10">
            <path fill-rule="evenodd" d="M0 0H10V10H0Z M2 2H8V8H2Z"/></svg>"#;
        let doc = parse(svg, Path::new("t.svg")).unwrap();
        assert_eq!(doc.region.len(), 1);
        assert_eq!(doc.region[0].len(), 2);
        assert!((region_area(&doc.region) - 64.0).abs() < 1e-9);
    }

    #[test]
    fn coordinates_stay_in_view_box_units() {
        let svg =
            br#"<svg xmlns="http://www.w3.org/2000/svg" width="20" height="20" viewBox="0 0 10 10">
            <rect x="1" y="1" width="4" height="4" fill="red"/></svg>"#;
        let doc = parse(svg, Path::new("t.svg")).unwrap();
        assert!((region_area(&doc.region) - 16.0).abs() < 1e-6);
        assert_eq!(doc.fill.rgb, [255, 0, 0]);
        assert_eq!(doc.view_box, Rect::new(0.0, 0.0, 10.0, 10.0));
    }

    #[test]
    fn a_stroke_counts_as_the_area_it_paints() {
        // A 10-long horizontal line, 2 wide, butt caps: a 10 × 2 rectangle.
        let svg = br##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 20 20">
            <path fill="none" stroke="#00ff00" stroke-width="2" d="M5 10H15"/></svg>"##;
        let doc = parse(svg, Path::new("line.svg")).unwrap();
        assert!(
            (region_area(&doc.region) - 20.0).abs() < 1e-3,
            "{}",
            region_area(&doc.region)
        );
        assert_eq!(doc.fill.rgb, [0, 255, 0]);
    }

    #[test]
    fn nothing_painted_is_an_error_that_names_the_file() {
        let svg = br#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10">
            <path fill="none" d="M0 0L10 10"/><text x="1" y="5">hi</text></svg>"#;
        let err = parse(svg, Path::new("nothing.svg"))
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("nothing.svg") && err.contains("no filled geometry"),
            "{err}"
        );
        assert!(err.contains("text"), "{err}");
    }
}
