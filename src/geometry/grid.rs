//! A broad phase on a grid (beyond the paper): the pairs of edges whose boxes overlap, for
//! finding where the outlines of a frame cross.

use super::Point;
use kurbo::Rect;

/// Edges whose boxes cover more grid cells than this are compared with every edge instead.
const GRID_MOST_CELLS: usize = 16;

/// Every pair of edges (indices into `edges`, whose ends `ends` gives) whose boxes overlap,
/// each pair once, in no particular order: edges are put into the cells of a grid their boxes
/// cover (cells twice an edge's mean extent, or the span of them all over the square root of
/// their number where that is more), and a pair is looked at in the cell where
/// the overlap of their boxes starts. Edges with an end that is not finite cross nothing.
pub(crate) fn overlapping_pairs<T>(
    edges: &[T],
    ends: impl Fn(&T) -> (Point, Point),
    mut visit: impl FnMut(usize, usize),
) {
    let boxes: Vec<Option<Rect>> = edges
        .iter()
        .map(|e| {
            let (a, b) = ends(e);
            let r = Rect::from_points(a, b);
            (r.x0.is_finite() && r.y0.is_finite() && r.x1.is_finite() && r.y1.is_finite())
                .then_some(r)
        })
        .collect();
    let Some(grid) = Grid::new(&boxes) else {
        return;
    };
    let overlap = |a: &Rect, b: &Rect| a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
    let boxed = |i: usize| boxes[i].as_ref().expect("edges on the grid have boxes");
    for c in 0..grid.cols * grid.rows {
        let here = &grid.members[grid.start[c]..grid.start[c + 1]];
        for (k, &i) in here.iter().enumerate() {
            let a = boxed(i);
            for &j in &here[k + 1..] {
                let b = boxed(j);
                if overlap(a, b) && grid.cell_of(a.x0.max(b.x0), a.y0.max(b.y0)) == c {
                    visit(i, j);
                }
            }
        }
    }
    // Long edges meet each other once, from the first of the two.
    let mut long_before = vec![false; boxes.len()];
    for &i in &grid.long {
        long_before[i] = true;
        let a = boxed(i);
        for (j, b) in boxes.iter().enumerate() {
            if b.as_ref().is_some_and(|b| !long_before[j] && overlap(a, b)) {
                visit(i, j);
            }
        }
    }
}

/// The grid of [`overlapping_pairs`]: its cells (`start[c]..start[c + 1]` of `members` holds
/// the edges of cell c, row by row), and the edges too long to put in cells.
struct Grid {
    x0: f64,
    y0: f64,
    cell: f64,
    cols: usize,
    rows: usize,
    start: Vec<usize>,
    members: Vec<usize>,
    long: Vec<usize>,
}

impl Grid {
    /// The grid of the edges whose `boxes` are given (`None` for an edge that crosses
    /// nothing); `None` without any box.
    fn new(boxes: &[Option<Rect>]) -> Option<Grid> {
        let all = boxes.iter().flatten().copied().reduce(|a, b| a.union(b))?;
        let n = boxes.len();
        let mean = boxes
            .iter()
            .flatten()
            .map(|r| r.width().max(r.height()))
            .sum::<f64>()
            / n as f64;
        let extent = all.width().max(all.height());
        let dims = |cell: f64| {
            let c = (all.width() / cell).floor() as usize + 1;
            (c, (all.height() / cell).floor() as usize + 1)
        };
        let mut cell = (2.0 * mean)
            .max(extent / (n as f64).sqrt())
            .max(f64::MIN_POSITIVE);
        let (mut cols, mut rows) = dims(cell);
        while cols.saturating_mul(rows) > 4 * n {
            cell *= 2.0;
            (cols, rows) = dims(cell);
        }
        let mut grid = Grid {
            x0: all.x0,
            y0: all.y0,
            cell,
            cols,
            rows,
            start: vec![0; cols * rows + 1],
            members: Vec::new(),
            long: Vec::new(),
        };
        // Counted, then filled in: each edge in every cell its box covers.
        let mut celled = Vec::with_capacity(n);
        for (i, r) in boxes.iter().enumerate() {
            let Some(r) = r else { continue };
            let (lo, hi) = (grid.at(r.x0, r.y0), grid.at(r.x1, r.y1));
            if (hi.0 - lo.0 + 1) * (hi.1 - lo.1 + 1) > GRID_MOST_CELLS {
                grid.long.push(i);
                continue;
            }
            celled.push((i, lo, hi));
            for cy in lo.1..=hi.1 {
                for cx in lo.0..=hi.0 {
                    grid.start[cy * cols + cx + 1] += 1;
                }
            }
        }
        for c in 0..cols * rows {
            grid.start[c + 1] += grid.start[c];
        }
        let mut fill = grid.start.clone();
        grid.members = vec![0; grid.start[cols * rows]];
        for (i, lo, hi) in celled {
            for cy in lo.1..=hi.1 {
                for cx in lo.0..=hi.0 {
                    let c = cy * cols + cx;
                    grid.members[fill[c]] = i;
                    fill[c] += 1;
                }
            }
        }
        Some(grid)
    }

    /// The column and row of the cell that holds (x, y).
    fn at(&self, x: f64, y: f64) -> (usize, usize) {
        let cx = (((x - self.x0) / self.cell) as usize).min(self.cols - 1);
        let cy = (((y - self.y0) / self.cell) as usize).min(self.rows - 1);
        (cx, cy)
    }

    /// The index of the cell that holds (x, y).
    fn cell_of(&self, x: f64, y: f64) -> usize {
        let (cx, cy) = self.at(x, y);
        cy * self.cols + cx
    }
}

/// The points of a walk on whole numbers from `start` by `steps` (for the tests of crossings).
#[cfg(test)]
pub(crate) fn walk(start: (i32, i32), steps: &[(i32, i32)]) -> Vec<Point> {
    let mut p = Point::new(start.0 as f64, start.1 as f64);
    let mut out = vec![p];
    for &(dx, dy) in steps {
        p += kurbo::Vec2::new(dx as f64, dy as f64);
        out.push(p);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    proptest::proptest! {
        /// The grid finds each pair of overlapping boxes once, and no other pair: short edges
        /// of random walks, long ones between them, and points repeated.
        #[test]
        fn the_grid_finds_every_overlapping_pair_once(
            walks in proptest::collection::vec(
                ((0i32..64, 0i32..64), proptest::collection::vec((-3i32..=3, -3i32..=3), 1..80)),
                1..6,
            ),
        ) {
            let edges: Vec<(Point, Point)> = walks
                .iter()
                .flat_map(|(start, steps)| {
                    let w = walk(*start, steps);
                    (1..w.len()).map(move |k| (w[k - 1], w[k])).collect::<Vec<_>>()
                })
                .collect();
            let mut seen = Vec::new();
            overlapping_pairs(&edges, |e| *e, |i, j| seen.push((i.min(j), i.max(j))));
            let n = seen.len();
            seen.sort_unstable();
            seen.dedup();
            proptest::prop_assert_eq!(n, seen.len(), "a pair seen twice");
            let mut all = Vec::new();
            for i in 0..edges.len() {
                for j in i + 1..edges.len() {
                    let (a, b) = (Rect::from_points(edges[i].0, edges[i].1), Rect::from_points(edges[j].0, edges[j].1));
                    if a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1 {
                        all.push((i, j));
                    }
                }
            }
            proptest::prop_assert_eq!(seen, all);
        }
    }
}
