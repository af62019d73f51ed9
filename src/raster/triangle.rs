//! A snapped triangle's spans by exact integer edge walking: each edge's crossing with a row's
//! centre line carried from row to row as quotient and remainder, no division per row. The
//! fast z-buffer's path for triangles in its guard band; the same pixels as [`Outline`]'s
//! spans (tested below), the top-left rule included.
//!
//! [`Outline`]: super::Outline

use super::outline::{HALF, ONE};

/// One edge walked down the rows: the first pixel at or right of its crossing with each row's
/// centre line, exactly, carried as quotient and remainder.
#[derive(Debug, Clone, Copy)]
struct ExactEdge {
    /// ceil((x_e − ½)): the crossing's first pixel on the current row.
    p: i64,
    /// num − p·den, in (−den, 0].
    rem: i64,
    den: i64,
    step_q: i64,
    step_r: i64,
}

impl ExactEdge {
    /// No edge: the walk of a triangle with no row in the tile.
    const EMPTY: ExactEdge = ExactEdge { p: 0, rem: 0, den: 1, step_q: 0, step_r: 0 };

    /// The edge from `a` down to `b` (b below a) at row `j`.
    #[inline]
    fn new(a: [i64; 2], b: [i64; 2], j: i64) -> ExactEdge {
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let yc = j * ONE + HALF;
        let num = (a[0] - HALF) * dy + dx * (yc - a[1]);
        let den = ONE * dy;
        let p = ceil_div64(num, den);
        let step = dx * ONE;
        ExactEdge { p, rem: num - p * den, den, step_q: step.div_euclid(den), step_r: step.rem_euclid(den) }
    }

    /// To the next row.
    #[inline(always)]
    fn advance(&mut self) {
        self.p += self.step_q;
        self.rem += self.step_r;
        let carry = i64::from(self.rem > 0);
        self.p += carry;
        self.rem -= carry * self.den;
    }
}

/// Three points sorted by y (ties in any order) by three compare-exchanges without a branch:
/// the library sort branched on the random order of every triangle's vertices (BENCHMARKS.md,
/// Z-buffer, has the small triangles' preparation before and after).
#[inline]
pub(crate) fn sorted_by_y([a, b, c]: [[i32; 2]; 3]) -> [[i32; 2]; 3] {
    let order = |p: [i32; 2], q: [i32; 2]| {
        let swap = q[1] < p[1];
        (std::hint::select_unpredictable(swap, q, p), std::hint::select_unpredictable(swap, p, q))
    };
    let (a, b) = order(a, b);
    let (b, c) = order(b, c);
    let (a, b) = order(a, b);
    [a, b, c]
}

/// ceil(a / b) for b > 0. Within the guard band every numerator and denominator of the
/// triangle path fits i64 (coordinates below 2^23 fixed-point units, products below 2^47), so
/// this is the outline's `ceil_div` answer without its i128 division, a library call per edge.
#[inline(always)]
fn ceil_div64(a: i64, b: i64) -> i64 {
    -((-a).div_euclid(b))
}

/// The row `ceil((y − ½))` of a fixed-point y: the first row whose centre is at or below it.
#[inline]
pub(crate) fn first_row(y: i64) -> i64 {
    ceil_div64(y - HALF, ONE)
}

/// The non-empty span `(y, x_first, x_end)` of each row `y0 <= y < y1` of a snapped triangle
/// (its vertices sorted by y), clipped to `0..width`: the same pixels as the general spans.
/// An iterator, not a function taking a closure: its caller's loop body is then inlined in
/// the dispatched copy for certain (a closure the compiler may keep out of line, compiled
/// without the wider vectors).
pub(crate) struct TriangleSpans {
    long: ExactEdge,
    /// The short side: top to middle until row `switch`, then middle to bottom.
    short: ExactEdge,
    j: i64,
    switch: i64,
    end: i64,
    mid: [i64; 2],
    bottom: [i64; 2],
    width: i64,
}

impl TriangleSpans {
    #[inline(always)]
    pub(crate) fn new(v: [[i32; 2]; 3], width: u32, y0: u32, y1: u32) -> TriangleSpans {
        let at = |k: usize| [i64::from(v[k][0]), i64::from(v[k][1])];
        let (top, mid, bottom) = (at(0), at(1), at(2));
        let clip = |j: i64| j.clamp(i64::from(y0), i64::from(y1));
        let (j0, j1, j2) = (clip(first_row(top[1])), clip(first_row(mid[1])), clip(first_row(bottom[1])));
        let mut spans = TriangleSpans {
            long: ExactEdge::EMPTY,
            short: ExactEdge::EMPTY,
            j: j0,
            switch: j2,
            end: j2,
            mid,
            bottom,
            width: i64::from(width),
        };
        if j0 < j2 {
            spans.long = ExactEdge::new(top, bottom, j0);
            // With no row above the middle here, the lower part from j0 (its dy > 0 then).
            if j0 < j1 {
                (spans.short, spans.switch) = (ExactEdge::new(top, mid, j0), j1);
            } else {
                spans.short = ExactEdge::new(mid, bottom, j0);
            }
        }
        spans
    }
}

impl Iterator for TriangleSpans {
    type Item = (u32, u32, u32);

    #[inline(always)]
    fn next(&mut self) -> Option<(u32, u32, u32)> {
        while self.j < self.end {
            if self.j == self.switch {
                self.short = ExactEdge::new(self.mid, self.bottom, self.j);
            }
            let (j, long, short) = (self.j, self.long.p, self.short.p);
            self.long.advance();
            self.short.advance();
            self.j += 1;
            let (l, r) = (long.min(short).max(0), long.max(short).min(self.width));
            if l < r {
                return Some((j as u32, l as u32, r as u32));
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::{TriangleSpans, sorted_by_y};
    use crate::random::Lcg;
    use crate::raster::{Outline, for_each_span_in, snap};
    use crate::trace::NoTrace;

    /// The outline's spans `(y, x_first, x_end)` of `vertices` in rows `rows`.
    fn outline_spans(vertices: &[DVec3], width: u32, rows: std::ops::Range<u32>) -> Vec<(u32, u32, u32)> {
        let mut spans = Vec::new();
        for_each_span_in(&Outline::new(vertices), width, rows, &mut NoTrace, |s| {
            spans.push((s.y, s.x_first, s.x_last + 1))
        });
        spans
    }

    #[test]
    fn the_edge_walk_gives_the_outlines_spans() {
        // Vertices on the half-pixel grid (every tie of the top-left rule), off it, and clipped
        // by the viewport and the rows; a fixed LCG so the cases are the same every run.
        let mut rng = Lcg(20);
        let mut next = |range: f64| rng.next_f64() * range - 4.0;
        for case in 0..2000 {
            let grid = if case % 2 == 0 { 2.0 } else { 256.0 };
            let mut point =
                || DVec3::new((next(28.0) * grid).round() / grid, (next(28.0) * grid).round() / grid, 0.0);
            let vertices = [point(), point(), point()];
            let (width, rows) = (16, if case % 3 == 0 { 3..11 } else { 0..20 });
            let at = |k: usize| [snap(vertices[k].x) as i32, snap(vertices[k].y) as i32];
            let walked: Vec<_> =
                TriangleSpans::new(sorted_by_y([at(0), at(1), at(2)]), width, rows.start, rows.end).collect();
            assert_eq!(walked, outline_spans(&vertices, width, rows), "{vertices:?}");
        }
    }

    #[test]
    fn three_points_sort_by_y_in_every_order_and_with_ties() {
        for ys in [[1, 2, 3], [5, 5, 2], [4, 4, 4], [-3, 7, 7]] {
            let points = [[10, ys[0]], [20, ys[1]], [30, ys[2]]];
            for [i, j, k] in [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]] {
                let sorted = sorted_by_y([points[i], points[j], points[k]]);
                assert!(sorted[0][1] <= sorted[1][1] && sorted[1][1] <= sorted[2][1], "{sorted:?}");
                let mut xs = sorted.map(|p| p[0]);
                xs.sort();
                assert_eq!(xs, [10, 20, 30], "the same three points");
            }
        }
    }
}
