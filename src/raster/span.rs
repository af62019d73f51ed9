//! The spans of a polygon: for each covered row, the runs of covered pixels and where the row's
//! centre line meets the polygon's edges at their ends.

use std::ops::{ControlFlow, Range};

use glam::DVec3;

use super::outline::{Crossing, Outline};
use crate::trace::{RasterStep, SpanEnd, Step, Tracer};

/// A run of covered pixels `x_first..=x_last` on row `y`, between two crossings of the row's
/// centre line (y + 0.5) with the polygon's edges. The crossings' x may lie outside the
/// viewport when the span was clipped to it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Span {
    /// The row.
    pub y: u32,
    /// The first covered pixel of the run.
    pub x_first: u32,
    /// The last covered pixel of the run (inclusive).
    pub x_last: u32,
    /// The crossing at the left end.
    pub left: SpanEnd,
    /// The crossing at the right end.
    pub right: SpanEnd,
}

impl Span {
    /// The number of pixels.
    #[inline]
    pub fn len(&self) -> usize {
        (self.x_last - self.x_first + 1) as usize
    }

    /// Never true: a span has at least one pixel.
    #[inline]
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The span's pixels.
    #[inline]
    pub fn xs(&self) -> std::ops::RangeInclusive<u32> {
        self.x_first..=self.x_last
    }

    fn step(&self) -> Step {
        Step::Raster(RasterStep::Span {
            y: self.y,
            x_first: self.x_first,
            x_last: self.x_last,
            left: self.left,
            right: self.right,
        })
    }
}

fn span_end(c: &Crossing) -> SpanEnd {
    SpanEnd { edge: c.edge, t: c.t, x: c.x }
}

/// Scan-converts `outline` within a `width` × `height` viewport: calls `f` with every span,
/// row by row from the top, left to right within a row. Traced: one `Raster(Span)` step per
/// span. A degenerate outline (no area on the grid) gives no span.
pub fn for_each_span<T: Tracer>(outline: &Outline, width: u32, height: u32, t: &mut T, f: impl FnMut(&Span)) {
    for_each_span_in(outline, width, 0..height, t, f)
}

/// [`for_each_span`] over the rows `rows` only (a band or tile of the viewport).
pub(crate) fn for_each_span_in<T: Tracer>(
    outline: &Outline,
    width: u32,
    rows: Range<u32>,
    t: &mut T,
    mut f: impl FnMut(&Span),
) {
    let all = spans_within(outline, 0..width, rows, t, |s| {
        f(s);
        ControlFlow::<()>::Continue(())
    });
    debug_assert!(all.is_continue());
}

/// The spans of `outline` on the pixels `columns` × `rows`, each clipped to the columns as a
/// span is to the viewport (its crossings kept), offered to `f` row by row from the top, left
/// to right within a row, until `f` stops (`Break`, then the answer). Traced: one
/// `Raster(Span)` step per span, as offered.
pub(super) fn spans_within<T: Tracer, B>(
    outline: &Outline,
    columns: Range<u32>,
    rows: Range<u32>,
    t: &mut T,
    mut f: impl FnMut(&Span) -> ControlFlow<B>,
) -> ControlFlow<B> {
    let mut crossings = Vec::with_capacity(outline.len());
    let mine = outline.rows(rows.end);
    for y in mine.start.max(rows.start)..mine.end {
        outline.crossings(i64::from(y), &mut crossings);
        // Parity: crossings 0–1, 2–3, ... bound the runs; each covers ceil(x_l − ½)..ceil(x_r − ½).
        for pair in crossings.chunks_exact(2) {
            let (l, r) = (&pair[0], &pair[1]);
            let first = l.p.max(i64::from(columns.start));
            let end = r.p.min(i64::from(columns.end));
            if first >= end {
                continue;
            }
            let span = Span {
                y,
                x_first: first as u32,
                x_last: (end - 1) as u32,
                left: span_end(l),
                right: span_end(r),
            };
            t.emit(|| span.step());
            f(&span)?;
        }
    }
    ControlFlow::Continue(())
}

/// The spans of a polygon's screen projection, untraced.
pub fn spans(vertices: &[DVec3], width: u32, height: u32) -> Vec<Span> {
    let mut out = Vec::new();
    for_each_span(&Outline::new(vertices), width, height, &mut crate::trace::NoTrace, |s| out.push(*s));
    out
}

/// Whether the polygon covers pixel (x, y): exactly the pixels of its spans (see
/// [`Outline::covers`]; prepare an [`Outline`] once to test many pixels).
pub fn covers(vertices: &[DVec3], x: i64, y: i64) -> bool {
    Outline::new(vertices).covers(x, y)
}

#[cfg(test)]
pub(super) mod tests {
    use glam::DVec3;

    use super::*;

    fn v(x: f64, y: f64) -> DVec3 {
        DVec3::new(x, y, 0.0)
    }

    /// The covered pixels as rows of '#' and '.'.
    fn picture(vertices: &[DVec3], w: u32, h: u32) -> Vec<String> {
        let mut rows = vec![vec![b'.'; w as usize]; h as usize];
        for s in spans(vertices, w, h) {
            for x in s.xs() {
                assert_eq!(rows[s.y as usize][x as usize], b'.', "pixel ({x}, {}) written twice", s.y);
                rows[s.y as usize][x as usize] = b'#';
            }
        }
        let out: Vec<String> = rows.into_iter().map(|r| String::from_utf8(r).unwrap()).collect();
        // covers() agrees with the spans on every pixel.
        let outline = Outline::new(vertices);
        for (y, row) in out.iter().enumerate() {
            for (x, c) in row.bytes().enumerate() {
                assert_eq!(outline.covers(x as i64, y as i64), c == b'#', "covers({x}, {y})");
            }
        }
        out
    }

    #[test]
    fn a_square_on_pixel_edges_covers_exactly_its_pixels() {
        // Square [1, 3] × [1, 3]: centres 1.5 and 2.5 are inside in both directions.
        let sq = [v(1.0, 1.0), v(3.0, 1.0), v(3.0, 3.0), v(1.0, 3.0)];
        assert_eq!(picture(&sq, 4, 4), ["....", ".##.", ".##.", "...."]);
    }

    #[test]
    fn top_left_rule_centre_on_an_edge_belongs_to_left_and_top_edges_only() {
        // Square with its edges through the centres: x from 0.5 to 2.5, y from 0.5 to 2.5.
        // Centres on the left edge (x = 0.5) and the top edge (y = 0.5) are in; on the right
        // (x = 2.5) and bottom (y = 2.5) edges out: pixels 0..=1 in both directions.
        let sq = [v(0.5, 0.5), v(2.5, 0.5), v(2.5, 2.5), v(0.5, 2.5)];
        assert_eq!(picture(&sq, 4, 4), ["##..", "##..", "....", "...."]);
        // The same square drawn the other way round covers the same pixels.
        let rev: Vec<DVec3> = sq.iter().rev().copied().collect();
        assert_eq!(picture(&rev, 4, 4), ["##..", "##..", "....", "...."]);
    }

    #[test]
    fn two_triangles_sharing_a_diagonal_through_centres_write_each_pixel_once() {
        // The diagonal from (0, 0) to (4, 4) passes through the centres (0.5, 0.5) .. (3.5, 3.5).
        // Lower-left triangle: the diagonal is its right edge (interior to the left) → excluded.
        let lower = [v(0.0, 0.0), v(4.0, 4.0), v(0.0, 4.0)];
        let upper = [v(0.0, 0.0), v(4.0, 0.0), v(4.0, 4.0)];
        assert_eq!(picture(&lower, 4, 4), ["....", "#...", "##..", "###."]);
        assert_eq!(picture(&upper, 4, 4), ["####", ".###", "..##", "...#"]);
    }

    /// A U shape: a 6 × 4 block with a notch 2 wide and 2 deep cut from the top middle.
    pub(in crate::raster) fn notched_block() -> Vec<DVec3> {
        [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [4.0, 2.0], [4.0, 0.0], [6.0, 0.0], [6.0, 4.0], [0.0, 4.0]]
            .map(|[x, y]| v(x, y))
            .to_vec()
    }

    #[test]
    fn a_concave_polygon_has_two_spans_on_the_rows_of_its_notch() {
        let u = notched_block();
        assert_eq!(picture(&u, 6, 4), ["##..##", "##..##", "######", "######"]);
        let s = spans(&u, 6, 4);
        assert_eq!(s.len(), 6);
        // Row 0: the left run ends at edge 1 (from (2, 0) to (2, 2)) at t = 0.25, x = 2.
        assert_eq!((s[0].y, s[0].x_first, s[0].x_last), (0, 0, 1));
        assert_eq!(s[0].left, SpanEnd { edge: 7, t: 0.875, x: 0.0 });
        assert_eq!(s[0].right, SpanEnd { edge: 1, t: 0.25, x: 2.0 });
        assert_eq!((s[1].x_first, s[1].x_last, s[1].left.edge, s[1].right.edge), (4, 5, 3, 5));
    }

    #[test]
    fn a_span_reports_where_the_centre_line_meets_the_edges() {
        // Triangle (0, 0), (8, 0), (0, 8): row 2's centre line y = 2.5 meets edge 1 ((8, 0) to
        // (0, 8)) at t = 2.5/8 = 0.3125, x = 8 − 2.5 = 5.5, and edge 2 ((0, 8) to (0, 0)) at
        // t = (2.5 − 8)/(0 − 8) = 0.6875, x = 0. Centres 0.5 .. 4.5 are left of 5.5: pixels 0..=4.
        let s = spans(&[v(0.0, 0.0), v(8.0, 0.0), v(0.0, 8.0)], 8, 8);
        let row2 = s.iter().find(|s| s.y == 2).unwrap();
        assert_eq!((row2.x_first, row2.x_last), (0, 4));
        assert_eq!(row2.left, SpanEnd { edge: 2, t: 0.6875, x: 0.0 });
        assert_eq!(row2.right, SpanEnd { edge: 1, t: 0.3125, x: 5.5 });
        // Row 5: y = 5.5 meets edge 1 at x = 2.5, a centre: on a right edge, excluded.
        let row5 = s.iter().find(|s| s.y == 5).unwrap();
        assert_eq!((row5.x_first, row5.x_last), (0, 1));
    }

    #[test]
    fn spans_are_clipped_to_the_viewport_but_keep_the_true_crossings() {
        let s = spans(&[v(-10.0, 0.0), v(10.0, 0.0), v(10.0, 1.0), v(-10.0, 1.0)], 4, 4);
        assert_eq!(s.len(), 1);
        assert_eq!((s[0].x_first, s[0].x_last), (0, 3));
        assert_eq!((s[0].left.x, s[0].right.x), (-10.0, 10.0));
    }

    #[test]
    fn degenerate_outlines_cover_nothing() {
        assert!(spans(&[v(0.0, 0.0), v(2.0, 2.0), v(4.0, 4.0)], 8, 8).is_empty());
        assert!(spans(&[v(0.0, 0.0), v(2.0, 2.0)], 8, 8).is_empty());
        assert!(spans(&[], 8, 8).is_empty());
        assert!(!covers(&[v(0.0, 0.0), v(2.0, 2.0), v(4.0, 4.0)], 1, 1));
        // Far outside the fixed-point range: clamped, no overflow, no panic.
        assert!(spans(&[v(-1e300, -1e300), v(1e300, -1e300), v(0.0, 1e300)], 8, 8).len() == 8);
    }
}
