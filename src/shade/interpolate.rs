//! Linear interpolation over a polygon, incrementally, as Gouraud and Phong shading do it
//! (notes, Gouraud shading, the pseudo-C algorithm; Phong Shading, step 2).
//!
//! Down an edge from vertex 1 (y₁, v₁) to vertex 2 (y₂, v₂), at the scan line through y:
//!
//! ```text
//! v = (y − y₂)/(y₁ − y₂)·v₁ + (y₁ − y)/(y₁ − y₂)·v₂          then  v += (v₁ − v₂)/(y₁ − y₂) per line
//! ```
//!
//! and along a span from its left edge crossing (A_x, A_s) to its right one (B_x, B_s):
//!
//! ```text
//! gradient = (B_s − A_s)/(B_x − A_x),   C_s = A_s + (x_c − A_x)·gradient,   then  shade += gradient
//! ```
//!
//! where x_c is the first pixel centre of the span. The notes sample at integer x, so for
//! them x_c − A_x = 1 − frac(A_x); chiaro samples at pixel centres (docs/scenes.md, Numbers), so the
//! offset is (first + 0.5) − A_x. The two are the same formula on grids half a pixel apart:
//! the notes' C_s at integer x equals chiaro's at centre x + 0.5 for a polygon moved half a
//! pixel right ([`notes_first_pixel`] and its corpus case show the integer form).
//!
//! The value is one linear function of (x, y) over a triangle, so the walk agrees with
//! barycentric interpolation at pixel centres (to rounding; `tests/properties/shade.rs`).
//!
//! Rejected: evaluating the barycentric form at every pixel — the same values with a divide
//! and three products per pixel where the walk adds once; and it is not the notes' algorithm.

use std::ops::{Add, Mul, Sub};

use glam::DVec3;

use super::stage::SpanEdges;
use crate::trace::{ShadeStep, Step, Tracer};

/// What can be interpolated: colours, normals, positions, and tuples of them.
pub trait Lerp: Copy + Add<Output = Self> + Sub<Output = Self> + Mul<f64, Output = Self> {}
impl<A: Copy + Add<Output = A> + Sub<Output = A> + Mul<f64, Output = A>> Lerp for A {}

/// What a trace shows of an interpolated attribute: the colour itself, or Phong's normal.
pub trait Shown {
    /// Three numbers for a step.
    fn shown(&self) -> [f64; 3];
}

impl Shown for DVec3 {
    #[inline]
    fn shown(&self) -> [f64; 3] {
        self.to_array()
    }
}

/// A value walked down one edge, a scan line at a time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EdgeWalk<A> {
    /// The row the value is at (its centre is row + 0.5).
    pub row: i64,
    /// The value there.
    pub value: A,
    /// The change per scan line.
    pub step: A,
}

impl<A: Lerp> EdgeWalk<A> {
    /// The edge from (y1, v1) to (y2, v2) at the row `row` (centre y = row + 0.5), by the
    /// notes' formula.
    ///
    /// Degenerate case: a horizontal edge (y1 = y2) has no scan line through it in general;
    /// it gets v1 and a zero step.
    #[inline]
    pub fn start(y1: f64, v1: A, y2: f64, v2: A, row: i64) -> Self {
        let dy = y1 - y2;
        if dy == 0.0 {
            return EdgeWalk { row, value: v1, step: v1 * 0.0 };
        }
        let y = row as f64 + 0.5;
        let value = v1 * ((y - y2) / dy) + v2 * ((y1 - y) / dy);
        EdgeWalk { row, value, step: (v1 - v2) * (1.0 / dy) }
    }

    /// Moves down to `row` (>= the current row) by adding the step once per scan line.
    /// A row above the current one is reached by subtracting (walks are meant to go down).
    #[inline]
    pub fn advance_to(&mut self, row: i64) {
        while self.row < row {
            self.value = self.value + self.step;
            self.row += 1;
        }
        while self.row > row {
            self.value = self.value - self.step;
            self.row -= 1;
        }
    }
}

/// A value walked along one span, a pixel at a time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpanWalk<A> {
    /// The value at the current pixel.
    pub value: A,
    /// The change per pixel, (B_s − A_s)/(B_x − A_x).
    pub gradient: A,
}

impl<A: Lerp> SpanWalk<A> {
    /// The span from (a_x, a) to (b_x, b), at the centre of pixel `first`:
    /// C_s = A_s + ((first + 0.5) − A_x)·gradient.
    ///
    /// Degenerate case: a span of zero width (b_x = a_x) gets A_s and a zero gradient.
    #[inline]
    pub fn start(a_x: f64, a: A, b_x: f64, b: A, first: i64) -> Self {
        let dx = b_x - a_x;
        if dx == 0.0 {
            return SpanWalk { value: a, gradient: a * 0.0 };
        }
        let gradient = (b - a) * (1.0 / dx);
        SpanWalk { value: a + gradient * (first as f64 + 0.5 - a_x), gradient }
    }

    /// The value at the current pixel; then moves to the next.
    #[inline]
    pub fn next_value(&mut self) -> A {
        let v = self.value;
        self.value = self.value + self.gradient;
        v
    }
}

/// An attribute at a polygon's vertices, walked down its edges (each once a span has used it)
/// and along its spans: Gouraud's intensities, Phong's normals.
#[derive(Debug, Clone, PartialEq)]
pub struct PolygonWalk<A> {
    polygon: usize,
    /// (y, value) at each vertex.
    vertices: Vec<(f64, A)>,
    edges: Vec<Option<EdgeWalk<A>>>,
}

impl<A: Lerp + Shown> PolygonWalk<A> {
    /// The walk over polygon `polygon` with `(y, value)` at each vertex.
    pub fn new(polygon: usize, vertices: Vec<(f64, A)>) -> Self {
        PolygonWalk { polygon, edges: vec![None; vertices.len()], vertices }
    }

    /// The value on edge `e` at `row`, walked down from the edge's first row: **Edge**.
    fn edge<T: Tracer>(&mut self, e: usize, row: i64, t: &mut T) -> A {
        let (n, polygon) = (self.vertices.len(), self.polygon);
        let (y1, v1) = self.vertices[e % n];
        let (y2, v2) = self.vertices[(e + 1) % n];
        let walk = self.edges[e % n].get_or_insert_with(|| {
            let w = EdgeWalk::start(y1, v1, y2, v2, row);
            t.emit(|| {
                Step::Shade(ShadeStep::Edge {
                    polygon,
                    edge: e,
                    row,
                    start: w.value.shown(),
                    step: w.step.shown(),
                })
            });
            w
        });
        walk.advance_to(row);
        walk.value
    }

    /// A span's walk: A_s and B_s from its edges, the gradient, C_s at the first centre: **Span**.
    pub fn span<T: Tracer>(&mut self, s: &SpanEdges, t: &mut T) -> SpanWalk<A> {
        let a = self.edge(s.left_edge, s.row, t);
        let b = self.edge(s.right_edge, s.row, t);
        let walk = SpanWalk::start(s.left_x, a, s.right_x, b, s.first);
        t.emit(|| {
            Step::Shade(ShadeStep::Span {
                polygon: self.polygon,
                row: s.row,
                first: s.first,
                last: s.last,
                a_x: s.left_x,
                a: a.shown(),
                b_x: s.right_x,
                b: b.shown(),
                gradient: walk.gradient.shown(),
                start: walk.value.shown(),
            })
        });
        walk
    }
}

/// The notes' integer form of a span's start: the first pixel they shade is at
/// C_x = floor(A_x) + 1, with C_s = A_s + (1 − frac(A_x))·gradient; returns (C_x, C_s, gradient).
///
/// Note the quirk: for an integer A_x, frac = 0 and C_x = A_x + 1, one pixel past the edge.
/// Degenerate case: b_x = a_x gives a zero gradient.
pub fn notes_first_pixel<A: Lerp>(a_x: f64, a: A, b_x: f64, b: A) -> (i64, A, A) {
    let dx = b_x - a_x;
    let gradient = if dx == 0.0 { a * 0.0 } else { (b - a) * (1.0 / dx) };
    let frac = a_x - a_x.floor();
    (a_x.floor() as i64 + 1, a + gradient * (1.0 - frac), gradient)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_edge_walk_adds_its_way_to_the_formula() {
        let mut w = EdgeWalk::start(10.0, 1.0, 2.0, 5.0, 2);
        assert_eq!(w.value, 5.0 - 0.5 * 0.5); // y = 2.5: (0.5/8)·1 + (7.5/8)·5
        w.advance_to(9);
        assert!((w.value - (1.0 * 7.5 / 8.0 + 5.0 * 0.5 / 8.0)).abs() < 1e-12);
    }

    #[test]
    fn notes_form_is_the_centre_form_half_a_pixel_over() {
        // notes at integer x from A_x = 2.3 equals chiaro at centre x + 0.5 from A_x = 2.8.
        let (cx, cs, g) = notes_first_pixel(2.3, 0.2, 8.3, 0.8);
        let w = SpanWalk::start(2.8, 0.2, 8.8, 0.8, cx);
        assert_eq!(cx, 3);
        assert!((cs - w.value).abs() < 1e-15 && (g - w.gradient).abs() < 1e-15);
    }
}
