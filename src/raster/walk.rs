//! The one span walk every hidden-surface method drives a polygon's pixels through, and the
//! shading contract it drives ([`Shader`], [`Fragment`]).
//!
//! [`visit_pixels`] is the walk itself: a polygon's spans, top to bottom, each offered before
//! its pixels, then each pixel, left to right. [`walk`], the hidden-surface methods' form of
//! it, begins the shader for the polygon, then for each of its spans, top to bottom,
//! begins the span and offers each pixel, with the plane's depth at its centre, to the
//! method's rule: the z-buffer's strict depth test, the painter's half-plane cuts, the deferred
//! pass's id filter, auto's keep-first. A pixel the rule takes is shaded. So every span is
//! begun whatever the rule hides (a shade never depends on which pixels a method found
//! hidden), and a polygon seen edge-on, with no depth plane, is never walked: both hold by
//! construction, for every method. The shading studies (auto's check of Gouraud against
//! Phong, the accuracy study, the figures) walk the same pixels through [`visit_pixels`], and
//! the methods' coverage questions (Warnock's fill of an area, the painter's test (f): do two
//! pieces share a pixel?) through [`visit_pixels_in`], the walk within a [`Window`].

use std::ops::{ControlFlow, Range};

use glam::DVec3;

use super::span::spans_within;
use super::{DepthPlane, Outline, Span};
use crate::scene::Scene;
use crate::trace::{NoTrace, Tracer};

/// One pixel of a polygon that a method's rule took.
#[derive(Debug, Clone, Copy)]
pub struct Fragment<'a> {
    /// The polygon's index in the scene.
    pub polygon: usize,
    /// The pixel's column.
    pub x: u32,
    /// Its row.
    pub y: u32,
    /// The depth at the pixel's centre.
    pub z: f64,
    /// The span the pixel lies on, with its edge crossings.
    pub span: &'a Span,
}

/// The per-fragment colour stage of every renderer.
pub trait Shader {
    /// Called once before a polygon's spans (set-up: vertex intensities, edge steps, ...).
    fn begin_polygon<T: Tracer>(&mut self, _scene: &Scene, _polygon: usize, _t: &mut T) {}
    /// Called for every span of the polygon, top to bottom, before its pixels, whether any of
    /// them wins or not: a shader that walks down the polygon incrementally (Gouraud, Phong)
    /// then walks the same rows in every method, so a pixel's shade does not depend on which
    /// pixels the method found hidden.
    fn begin_span<T: Tracer>(&mut self, _scene: &Scene, _span: &Span, _t: &mut T) {}
    /// The colour of the fragment.
    fn shade<T: Tracer>(&mut self, scene: &Scene, fragment: &Fragment<'_>, t: &mut T) -> DVec3;
}

/// No lights: each polygon shows its own colour (its first vertex's colour when the scene gives
/// one per vertex; interpolating them is Gouraud shading's business).
#[derive(Debug, Clone, Copy, Default)]
pub struct OwnColour;

impl Shader for OwnColour {
    #[inline]
    fn shade<T: Tracer>(&mut self, scene: &Scene, fragment: &Fragment<'_>, _t: &mut T) -> DVec3 {
        scene.polygons[fragment.polygon].colours[0]
    }
}

/// What [`visit_pixels`] offers at each step of the walk.
#[derive(Debug, Clone, Copy)]
pub enum Visit<'a> {
    /// A span begins: every span of the polygon, top to bottom, before its pixels.
    Span(&'a Span),
    /// Pixel `x` of the span, left to right.
    Pixel(&'a Span, u32),
}

/// The pixels a walk covers: `columns` × `rows`, the viewport or an area or band of it. A span
/// is clipped to the window's columns as it is to the viewport's (its crossings kept).
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Window {
    /// The columns, left to right.
    pub columns: Range<u32>,
    /// The rows, top to bottom.
    pub rows: Range<u32>,
}

impl Window {
    /// The whole of a `width` × `height` viewport.
    pub fn viewport(width: u32, height: u32) -> Window {
        Window { columns: 0..width, rows: 0..height }
    }
}

/// The one walk over a polygon's pixels: the spans of `outline` on a `width` × `height` grid
/// (traced into `t` when `trace_spans`), top to bottom, each offered to `visit` before its
/// pixels, then each of its pixels left to right. `visit` may stop the walk (`Break`), which is
/// then the answer.
pub fn visit_pixels<T: Tracer>(
    outline: &Outline,
    width: u32,
    height: u32,
    trace_spans: bool,
    t: &mut T,
    visit: impl FnMut(Visit<'_>, &mut T) -> ControlFlow<()>,
) -> ControlFlow<()> {
    visit_pixels_in(outline, Window::viewport(width, height), trace_spans, t, visit)
}

/// [`visit_pixels`] within `window` only (an area of Warnock's, the rows two pieces of the
/// painter's could share).
pub(crate) fn visit_pixels_in<T: Tracer>(
    outline: &Outline,
    window: Window,
    trace_spans: bool,
    t: &mut T,
    mut visit: impl FnMut(Visit<'_>, &mut T) -> ControlFlow<()>,
) -> ControlFlow<()> {
    let Window { columns, rows } = window;
    let mut visit_span = |span: &Span, t: &mut T| {
        visit(Visit::Span(span), t)?;
        span.xs().try_for_each(|x| visit(Visit::Pixel(span, x), t))
    };
    if trace_spans && t.enabled() {
        // Every span's step comes before what the visits trace, so the spans are gathered first
        // (untraced, nothing is recorded and they stream).
        let mut spans = Vec::new();
        let _ = spans_within(outline, columns, rows, t, |s| {
            spans.push(*s);
            ControlFlow::<()>::Continue(())
        });
        spans.iter().try_for_each(|span| visit_span(span, t))
    } else {
        spans_within(outline, columns, rows, &mut NoTrace, |span| visit_span(span, t))
    }
}

/// Each pixel (column, row) of a polygon with `vertices` on a `width` × `height` grid, by the
/// walk, untraced: coverage alone, for a measurement that needs no shade or depth rule.
pub(crate) fn each_pixel(vertices: &[DVec3], width: u32, height: u32, pixel: impl FnMut(u32, u32)) {
    each_pixel_in(&Outline::new(vertices), Window::viewport(width, height), pixel);
}

/// Each pixel (column, row) of `outline` within `window`, by the walk, untraced.
pub(crate) fn each_pixel_in(outline: &Outline, window: Window, mut pixel: impl FnMut(u32, u32)) {
    let _ = visit_pixels_in(outline, window, false, &mut NoTrace, |visit, _| {
        if let Visit::Pixel(span, x) = visit {
            pixel(x, span.y);
        }
        ControlFlow::Continue(())
    });
}

/// Where a walk's taken pixels are shaded to: a shader and the colour buffer (row-major over
/// the viewport), or nowhere (a method asked for ids and depths alone).
pub type Shading<'a, S> = Option<(&'a mut S, &'a mut [DVec3])>;

/// Walks polygon `index` of `scene` (its `outline` and depth `plane`): the shader begun for
/// the polygon, the spans over the viewport (traced into `t` when `trace_spans`), then for
/// each span the shader begun and each pixel offered to `rule` as (x, y, the plane's depth at
/// the centre, the tracer). `rule` answers the pixel's index in the buffers when the polygon
/// takes it, which is then shaded into the colour buffer.
#[allow(clippy::too_many_arguments)] // the polygon, its two prepared forms, tracing, and the method's rule
pub fn walk<S: Shader, T: Tracer>(
    scene: &Scene,
    index: usize,
    outline: &Outline,
    plane: &DepthPlane,
    trace_spans: bool,
    mut shading: Shading<'_, S>,
    t: &mut T,
    mut rule: impl FnMut(u32, u32, f64, &mut T) -> Option<usize>,
) {
    if let Some((shader, _)) = shading.as_mut() {
        shader.begin_polygon(scene, index, t);
    }
    let (w, h) = (scene.viewport.width, scene.viewport.height);
    // Inlined into the walk's pixel loop: called a pixel, it cost the painter's paint pass and the
    // shaded z-buffer up to a fifth of their instructions (BENCHMARKS.md, "The drawn polygons").
    let walked = visit_pixels(
        outline,
        w,
        h,
        trace_spans,
        t,
        #[inline(always)]
        |visit, t| {
            match visit {
                Visit::Span(span) => {
                    if let Some((shader, _)) = shading.as_mut() {
                        shader.begin_span(scene, span, t);
                    }
                }
                Visit::Pixel(span, x) => {
                    let z = plane.at_pixel(x, span.y);
                    if let Some(at) = rule(x, span.y, z, t)
                        && let Some((shader, colour)) = shading.as_mut()
                    {
                        let fragment = Fragment { polygon: index, x, y: span.y, z, span };
                        colour[at] = shader.shade(scene, &fragment, t);
                    }
                }
            }
            ControlFlow::Continue(())
        },
    );
    debug_assert!(walked.is_continue(), "a method's walk is never stopped");
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::span::tests::notched_block;

    #[test]
    fn a_window_walks_exactly_the_viewports_pixels_inside_it() {
        // A triangle and a U shape (two spans on a row), in windows at the edges and inside.
        let v = |x: f64, y: f64| DVec3::new(x, y, 0.0);
        let shapes = [vec![v(0.3, 0.2), v(9.7, 2.1), v(3.1, 7.9)], notched_block()];
        let windows = [(0..10, 0..8), (2..5, 1..4), (3..4, 0..1), (7..10, 5..8), (4..4, 0..8)];
        for shape in &shapes {
            let mut all = Vec::new();
            each_pixel(shape, 10, 8, |x, y| all.push((x, y)));
            assert!(!all.is_empty());
            for (columns, rows) in windows.clone() {
                let inside: Vec<(u32, u32)> =
                    all.iter().copied().filter(|(x, y)| columns.contains(x) && rows.contains(y)).collect();
                let mut walked = Vec::new();
                each_pixel_in(&Outline::new(shape), Window { columns, rows }, |x, y| walked.push((x, y)));
                assert_eq!(walked, inside);
            }
        }
    }

    #[test]
    fn a_walk_stops_where_its_visitor_breaks() {
        let square =
            [DVec3::ZERO, DVec3::new(4.0, 0.0, 0.0), DVec3::new(4.0, 4.0, 0.0), DVec3::new(0.0, 4.0, 0.0)];
        let mut seen = 0;
        let walked =
            visit_pixels(&Outline::new(&square), 8, 8, false, &mut NoTrace, |visit, _| match visit {
                Visit::Pixel(span, 1) if span.y == 2 => ControlFlow::Break(()),
                _ => {
                    seen += 1;
                    ControlFlow::Continue(())
                }
            });
        // Rows 0 and 1: a span and 4 pixels each; row 2: its span and pixel 0.
        assert!(walked.is_break());
        assert_eq!(seen, 5 + 5 + 2);
    }
}
