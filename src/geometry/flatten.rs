//! Curves to polylines (paper step 1), with kurbo.

use super::polygon::dedup_ring;
use super::Ring;
use kurbo::{BezPath, PathEl};

/// Flattens a path into closed rings, within `tolerance` of the curves.
///
/// Every subpath is closed (a fill closes open subpaths too); repeated points, including the
/// duplicate end point that circles and arcs produce, are dropped; rings with fewer than three
/// distinct points are dropped.
pub(crate) fn flatten_path(path: &BezPath, tolerance: f64) -> Vec<Ring> {
    let mut rings = Vec::new();
    let mut current: Ring = Vec::new();
    let finish = |current: &mut Ring, rings: &mut Vec<Ring>| {
        let ring = dedup_ring(current, 0.0);
        if ring.len() >= 3 && ring.iter().all(|p| p.x.is_finite() && p.y.is_finite()) {
            rings.push(ring);
        }
        current.clear();
    };
    kurbo::flatten(path.iter(), tolerance, |el| match el {
        PathEl::MoveTo(p) => {
            finish(&mut current, &mut rings);
            current.push(p);
        }
        PathEl::LineTo(p) => current.push(p),
        PathEl::ClosePath => finish(&mut current, &mut rings),
        // `flatten` only emits the three elements above.
        PathEl::QuadTo(_, p) | PathEl::CurveTo(_, _, p) => current.push(p),
    });
    finish(&mut current, &mut rings);
    rings
}

/// The flattening tolerance for a drawing of the given diagonal: 1/5000 of it, which keeps
/// curves within a tenth of a pixel at 500 px.
pub(crate) fn tolerance_for(diagonal: f64) -> f64 {
    (diagonal / 5000.0).max(1e-6)
}

#[cfg(test)]
mod tests {
    use super::*;
    use kurbo::{Circle, Shape};

    #[test]
    fn circle_flattens_within_tolerance_without_duplicate_end() {
        let c = Circle::new((0.0, 0.0), 100.0).to_path(1e-3);
        let rings = flatten_path(&c, 0.05);
        assert_eq!(rings.len(), 1);
        let r = &rings[0];
        assert!(r[0].distance(r[r.len() - 1]) > 1e-6);
        for p in r {
            assert!((p.to_vec2().hypot() - 100.0).abs() < 0.06);
        }
        // Chords of a circle stay within the tolerance of it.
        for w in r.windows(2) {
            let mid = w[0].midpoint(w[1]);
            assert!(100.0 - mid.to_vec2().hypot() < 0.06);
        }
    }
}
