//! Projection growing (paper §3.4).
//!
//! Both chains are projected orthogonally onto the base line l from v_I0 to v_I1, and the
//! correspondence follows the projections: walking l from v_I0 to v_I1, each vertex is matched
//! with the point of the other chain that projects to the same place. The paper matches each
//! C_out vertex with the most recent C_in vertex, which skips C_in vertices (the end frame is then
//! no longer exact) and stacks C_out vertices on one target; svgmorph merges the two chains by
//! projection instead, so that every vertex of either chain is a start or a target: a C_out vertex
//! ends on C_in where its projection falls, and a C_in vertex is reached from the C_out point
//! with the same projection. Where a chain folds back along l, its projections are made
//! non-decreasing (a running maximum), so the matching keeps the chains' order.
//!
//! Paths are direct (start → target) when C_out and C_in lie on opposite sides of l, and pass
//! through the projection point on l when they lie on the same side (the paper's side test).
//! Every vertex moves at once, at constant speed along its path: the part is a blend of its two
//! chains, which suits convex and nearly convex parts and fails on curled ones (the paper's
//! finding; `auto` then picks another method).

use super::{PartPaths, VertexPath};
use crate::chains::Part;
use crate::geometry::polygon::cross;
use crate::geometry::Point;

/// Which path the projection method gives each vertex.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variant {
    /// Straight from start to target.
    Direct,
    /// Through the start's projection point on the base line.
    ThroughBase,
}

/// The paper's side test: through the base line when both chains lie on the same side of it.
pub(crate) fn side_test(part: &Part) -> Variant {
    let (v0, v1) = (part.c_out[0], part.c_out[part.c_out.len() - 1]);
    let side = |chain: &[Point]| chain.iter().map(|&p| cross(v0, v1, p)).sum::<f64>();
    if side(&part.c_out) * side(&part.c_in) > 0.0 {
        Variant::ThroughBase
    } else {
        Variant::Direct
    }
}

/// Projection parameters along l, made non-decreasing and clamped to [0, 1].
fn params(chain: &[Point], v0: Point, v1: Point) -> Vec<f64> {
    let l = v1 - v0;
    let len2 = l.hypot2().max(1e-300);
    let mut run = 0.0f64;
    chain
        .iter()
        .enumerate()
        .map(|(i, &p)| {
            let s = if i == 0 {
                0.0
            } else if i == chain.len() - 1 {
                1.0
            } else {
                ((p - v0).dot(l) / len2).clamp(0.0, 1.0)
            };
            run = run.max(s);
            run
        })
        .collect()
}

/// The point of `chain` (with non-decreasing `params`) whose parameter is `s`.
fn at_param(chain: &[Point], params: &[f64], s: f64) -> Point {
    let i = params.partition_point(|&q| q < s).clamp(1, chain.len() - 1);
    let (s0, s1) = (params[i - 1], params[i]);
    let f = if s1 > s0 {
        ((s - s0) / (s1 - s0)).clamp(0.0, 1.0)
    } else {
        0.0
    };
    chain[i - 1].lerp(chain[i], f)
}

/// Projection paths for one resampled part.
pub(crate) fn projection(part: &Part, variant: Variant) -> PartPaths {
    let (co, ci) = (&part.c_out, &part.c_in);
    let (v0, v1) = (co[0], co[co.len() - 1]);
    let (so, si) = (params(co, v0, v1), params(ci, v0, v1));
    // Merge the interior vertices of both chains by parameter; C_out first on ties.
    let mut items: Vec<(f64, bool, usize)> = (1..co.len() - 1).map(|i| (so[i], true, i)).collect();
    items.extend((1..ci.len() - 1).map(|j| (si[j], false, j)));
    items.sort_by(|a, b| a.0.total_cmp(&b.0).then(b.1.cmp(&a.1)).then(a.2.cmp(&b.2)));
    let paths = items
        .into_iter()
        .map(|(s, from_out, i)| {
            let (start, target) = if from_out {
                (co[i], at_param(ci, &si, s))
            } else {
                (at_param(co, &so, s), ci[i])
            };
            let points = match variant {
                Variant::Direct => vec![start, target],
                Variant::ThroughBase => vec![start, v0.lerp(v1, s), target],
            };
            VertexPath::new(points, &[(0.0, 0.0), (1.0, 1.0)])
        })
        .collect();
    let k0 = co.len().saturating_sub(2) / 2;
    PartPaths {
        kind: part.kind,
        v0,
        v1,
        motion: super::Motion::Each(paths),
        used: super::Used::Projection(variant),
        k0,
        inside: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chains::PartKind;

    fn cap() -> Part {
        // A dome over the base (0,0)–(4,0): C_out above, C_in a shallow dip below.
        let p = |x: f64, y: f64| Point::new(x, y);
        Part {
            kind: PartKind::Absorbed,
            c_out: vec![
                p(0.0, 0.0),
                p(1.0, 2.0),
                p(2.0, 3.0),
                p(3.0, 2.0),
                p(4.0, 0.0),
            ],
            c_in: vec![p(0.0, 0.0), p(1.5, -0.5), p(2.5, -0.5), p(4.0, 0.0)],
        }
    }

    #[test]
    fn every_vertex_of_both_chains_is_a_start_or_a_target() {
        let part = cap();
        let p = projection(&part, Variant::Direct);
        assert_eq!(p.vertex_paths().unwrap().len(), 3 + 2);
        let start = p.section_at(0.0);
        let end = p.section_at(1.0);
        for q in &part.c_out {
            assert!(start.contains(q), "{q:?}");
        }
        for q in &part.c_in {
            assert!(end.contains(q), "{q:?}");
        }
        // The extra starts lie on C_out, the extra targets on C_in: both ends trace their chain.
        let on = |pt: Point, chain: &[Point]| {
            chain.windows(2).any(|w| {
                cross(w[0], w[1], pt).abs() < 1e-9
                    && pt.x >= w[0].x.min(w[1].x) - 1e-9
                    && pt.x <= w[0].x.max(w[1].x) + 1e-9
            })
        };
        assert!(start.iter().all(|&q| on(q, &part.c_out)));
        assert!(end.iter().all(|&q| on(q, &part.c_in)));
    }

    #[test]
    fn side_test_follows_the_paper() {
        let mut part = cap();
        assert_eq!(side_test(&part), Variant::Direct);
        // Lift C_in above the base: both chains on one side now.
        for q in part.c_in[1..3].iter_mut() {
            q.y = 0.5;
        }
        assert_eq!(side_test(&part), Variant::ThroughBase);
        let p = projection(&part, Variant::ThroughBase);
        assert_eq!(p.vertex_paths().unwrap()[0].points().len(), 3);
        assert_eq!(p.vertex_paths().unwrap()[0].points()[1].y, 0.0);
    }
}
