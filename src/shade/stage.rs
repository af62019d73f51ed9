//! Shading as a stage of a renderer: whichever hidden-surface method decides which polygon a
//! pixel shows, it asks this stage for the pixel's shade.
//!
//! The renderer's scan conversion hands over one [`SpanEdges`] per span (its row, its first
//! and last covered pixel, and where it meets its left and right polygon edges); the stage
//! answers with a [`SpanShader`] whose [`next`](SpanShader::next) gives each pixel's shade in
//! turn, left to right, incrementally. A renderer that skips a pixel (it failed the depth test)
//! still calls `next` for it, or uses [`SpanShader::skip`]: the walk is incremental.
//!
//! ```text
//! let mut shader = PolygonShader::new(Method::Gouraud, &polygon, &lights, t);  // per polygon
//! for span in spans { let mut s = shader.span(&span, t); for x in span.first..=span.last { s.next(x, span.row, t) } }
//! ```
//!
//! That loop is the raster's one walk ([`crate::raster::visit_pixels`]): a renderer drives it
//! through [`crate::raster::walk`], a study of the shading itself through [`shade_pixels`],
//! which walks one or several shaders over the same pixels (Gouraud against Phong).
//!
//! No lights (docs/scenes.md: "no lights: each polygon shows its own colour"): the model is the
//! identity on the colour, so flat gives the mean colour and Gouraud interpolates the vertex
//! colours — the stage does no lighting pass for an unlit scene.
//!
//! Rejected: a shading callback per pixel that recomputes from barycentric coordinates (it
//! would not be the notes' incremental algorithm, and costs a division per pixel); a `dyn`
//! shader per polygon (an indirect call per pixel).

use glam::DVec3;

use super::Method;
use super::flat::flat;
use super::gouraud::gouraud;
use super::interpolate::{PolygonWalk, SpanWalk};
use super::phong::{Attributes, phong, renormalise};
use crate::light::{Lights, Material};
use std::ops::ControlFlow;

use crate::raster::{Outline, Span, Visit, visit_pixels};
use crate::trace::{ShadeStep, Step, Tracer};

/// One polygon as the stage needs it, in screen space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShadePolygon<'a> {
    /// Its index in the scene (for the trace).
    pub index: usize,
    /// Its vertices (x right, y down, z depth).
    pub vertices: &'a [DVec3],
    /// The unit normal at each vertex (Gouraud, Phong).
    pub normals: &'a [DVec3],
    /// The unit plane normal (flat).
    pub plane_normal: DVec3,
    /// The colour at each vertex.
    pub colours: &'a [DVec3],
    /// The material (validated).
    pub material: &'a Material,
}

impl ShadePolygon<'_> {
    /// The illumination model at a point of this polygon; the colour itself when the scene has
    /// no lights.
    #[inline]
    pub fn model<T: Tracer>(&self, lights: &Lights, p: DVec3, n: DVec3, c: DVec3, t: &mut T) -> DVec3 {
        if lights.is_empty() { c } else { lights.illuminate(p, n, self.material, c, t) }
    }
}

/// Where a span of a polygon lies: its row, its first and last covered pixel, and the edges it
/// meets (edge `e` runs from vertex `e` to vertex `e + 1`, modulo the count) with the x of each
/// crossing on the row's centre line y = row + 0.5.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpanEdges {
    /// The row.
    pub row: i64,
    /// The first covered pixel.
    pub first: i64,
    /// The last covered pixel.
    pub last: i64,
    /// The edge on the left.
    pub left_edge: usize,
    /// A_x.
    pub left_x: f64,
    /// The edge on the right.
    pub right_edge: usize,
    /// B_x.
    pub right_x: f64,
}

impl From<&Span> for SpanEdges {
    /// The raster's span: its row, pixels and the crossings of its centre line with the edges.
    #[inline]
    fn from(s: &Span) -> Self {
        SpanEdges {
            row: i64::from(s.y),
            first: i64::from(s.x_first),
            last: i64::from(s.x_last),
            left_edge: s.left.edge,
            left_x: s.left.x,
            right_edge: s.right.edge,
            right_x: s.right.x,
        }
    }
}

/// The shading of one polygon, prepared (vertex intensities for Gouraud).
#[derive(Debug, Clone)]
pub struct PolygonShader<'a> {
    lights: &'a Lights,
    material: &'a Material,
    kind: Kind,
}

#[derive(Debug, Clone)]
enum Kind {
    Flat(DVec3),
    Gouraud(PolygonWalk<DVec3>),
    Phong { walk: PolygonWalk<Attributes>, renormalise: bool, lit: bool },
}

impl<'a> PolygonShader<'a> {
    /// Prepares `polygon` for `method`: the flat intensity, or Gouraud's vertex intensities.
    pub fn new<T: Tracer>(method: Method, polygon: &ShadePolygon<'a>, lights: &'a Lights, t: &mut T) -> Self {
        let kind = match method {
            Method::Flat => Kind::Flat(flat(polygon, lights, t)),
            Method::Gouraud => Kind::Gouraud(gouraud(polygon, lights, t)),
            Method::Phong => Kind::Phong { walk: phong(polygon), renormalise: true, lit: !lights.is_empty() },
        };
        PolygonShader { lights, material: polygon.material, kind }
    }

    /// Phong shading *without* the renormalisation of step 3: the known failure the accuracy
    /// study measures. Not for rendering.
    pub(crate) fn phong_unrenormalised(polygon: &ShadePolygon<'a>, lights: &'a Lights) -> Self {
        let kind = Kind::Phong { walk: phong(polygon), renormalise: false, lit: !lights.is_empty() };
        PolygonShader { lights, material: polygon.material, kind }
    }

    /// The shader of one span.
    pub fn span<T: Tracer>(&mut self, s: &SpanEdges, t: &mut T) -> SpanShader<'a> {
        let lights = self.lights;
        let material = self.material;
        let walk = match &mut self.kind {
            Kind::Flat(i) => SpanKind::Flat(*i),
            Kind::Gouraud(g) => SpanKind::Gouraud(g.span(s, t)),
            Kind::Phong { walk, renormalise, lit } => {
                SpanKind::Phong { walk: walk.span(s, t), renormalise: *renormalise, lit: *lit }
            }
        };
        SpanShader { lights, material, walk }
    }
}

/// The shading of one span, pixel by pixel.
#[derive(Debug, Clone)]
pub struct SpanShader<'a> {
    lights: &'a Lights,
    material: &'a Material,
    walk: SpanKind,
}

#[derive(Debug, Clone)]
enum SpanKind {
    Flat(DVec3),
    Gouraud(SpanWalk<DVec3>),
    Phong { walk: SpanWalk<Attributes>, renormalise: bool, lit: bool },
}

impl SpanShader<'_> {
    /// The shade of the next pixel, (x, y), and a step to the one after it.
    #[inline]
    pub fn next<T: Tracer>(&mut self, x: i64, y: i64, t: &mut T) -> DVec3 {
        let shade = match &mut self.walk {
            SpanKind::Flat(i) => *i,
            SpanKind::Gouraud(w) => w.next_value(),
            SpanKind::Phong { walk, renormalise: unit, lit } => {
                let a = walk.next_value();
                if !*lit {
                    a.c
                } else {
                    let n = if *unit { renormalise(x, y, a.n, t) } else { a.n };
                    self.lights.illuminate(a.p, n, self.material, a.c, t)
                }
            }
        };
        t.emit(|| Step::Shade(ShadeStep::Pixel { x, y, shade: shade.to_array() }));
        shade
    }

    /// Steps over a pixel without shading it (the renderer found it hidden).
    #[inline]
    pub fn skip(&mut self) {
        match &mut self.walk {
            SpanKind::Flat(_) => {}
            SpanKind::Gouraud(w) => {
                w.next_value();
            }
            SpanKind::Phong { walk, .. } => {
                walk.next_value();
            }
        }
    }
}

/// Shades every pixel of a polygon (its `outline` on a `width` × `height` grid) by each of
/// `shaders` at once, through the raster's one walk: each span begun on every shader, in order,
/// then at each pixel every shader's next shade, offered with the pixel's column and row to
/// `pixel`, which may stop the walk (`Break`, then the answer). Spans untraced; the shaders
/// trace into `t`.
///
/// # Panics
///
/// Never: the raster's walk begins every span before offering its pixels (`expect` on the span's shaders).
pub fn shade_pixels<const N: usize, T: Tracer>(
    shaders: &mut [PolygonShader<'_>; N],
    outline: &Outline,
    width: u32,
    height: u32,
    t: &mut T,
    mut pixel: impl FnMut(u32, u32, [DVec3; N]) -> ControlFlow<()>,
) -> ControlFlow<()> {
    let mut walks: Option<[SpanShader<'_>; N]> = None;
    visit_pixels(outline, width, height, false, t, |visit, t| match visit {
        Visit::Span(span) => {
            let edges = SpanEdges::from(span);
            walks = Some(shaders.each_mut().map(|s| s.span(&edges, t)));
            ControlFlow::Continue(())
        }
        Visit::Pixel(span, x) => {
            let walks = walks.as_mut().expect("a span is begun before its pixels");
            let (xi, yi) = (i64::from(x), i64::from(span.y));
            pixel(x, span.y, walks.each_mut().map(|w| w.next(xi, yi, t)))
        }
    })
}
