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
//! Phong, the accuracy study, the figures) walk the same pixels through [`visit_pixels`].

use std::ops::ControlFlow;

use glam::DVec3;

use super::{DepthPlane, Outline, Span, for_each_span};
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
    mut visit: impl FnMut(Visit<'_>, &mut T) -> ControlFlow<()>,
) -> ControlFlow<()> {
    let mut spans = Vec::new();
    if trace_spans {
        for_each_span(outline, width, height, t, |s| spans.push(*s));
    } else {
        for_each_span(outline, width, height, &mut NoTrace, |s| spans.push(*s));
    }
    for span in &spans {
        visit(Visit::Span(span), t)?;
        for x in span.xs() {
            visit(Visit::Pixel(span, x), t)?;
        }
    }
    ControlFlow::Continue(())
}

/// Each pixel (column, row) of a polygon with `vertices` on a `width` × `height` grid, by the
/// walk, untraced: coverage alone, for a measurement that needs no shade or depth rule.
pub(crate) fn each_pixel(vertices: &[DVec3], width: u32, height: u32, mut pixel: impl FnMut(u32, u32)) {
    let _ = visit_pixels(&Outline::new(vertices), width, height, false, &mut NoTrace, |visit, _| {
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
    let walked = visit_pixels(outline, w, h, trace_spans, t, |visit, t| {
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
    });
    debug_assert!(walked.is_continue(), "a method's walk is never stopped");
}
