//! Shading as the z-buffer's colour stage: [`StageShader`] implements the renderer's
//! [`Shader`] trait (`crate::hidden::zbuffer`), so `zbuffer::render` (and any method that
//! hands over spans and fragments the same way) shades flat, Gouraud or Phong.
//!
//! The z-buffer asks for a colour only where a pixel wins its depth test; the walk along the
//! span is incremental, so the stage steps over the pixels it was not asked about
//! ([`SpanShader::skip`]), and every span of the polygon is begun ([`Shader::begin_span`])
//! whether any of its pixels wins or not, so the edge walks start at the polygon's first row in
//! every method — the shade of a pixel does not depend on which pixels the method found hidden
//! (found by the property that the painter's and Warnock's shaded colours equal the
//! z-buffer's: the edge walks had started at the first row with a visible pixel, which moved
//! the shade by rounding).
//!
//! Rejected: computing every pixel of every span up front (a buffer per polygon, and lighting
//! for pixels that lose their depth test — Phong's cost is the model per pixel).

use glam::DVec3;

use super::prepare::Shading;
use super::stage::{PolygonShader, SpanEdges, SpanShader};
use crate::raster::Span;
use crate::raster::{Fragment, Shader};
use crate::scene::Scene;
use crate::trace::Tracer;

/// The shading stage of a render of `scene`, prepared as `shading`.
#[derive(Debug)]
pub struct StageShader<'a> {
    scene: &'a Scene,
    shading: &'a Shading,
    polygon: Option<PolygonShader<'a>>,
    /// The current span (its row and first pixel), its walk and the next pixel the walk is at.
    span: Option<((u32, u32, usize), SpanShader<'a>, u32)>,
}

impl<'a> StageShader<'a> {
    /// The stage for `scene` (the scene `shading` was prepared from).
    pub fn new(scene: &'a Scene, shading: &'a Shading) -> Self {
        StageShader { scene, shading, polygon: None, span: None }
    }
}

impl Shader for StageShader<'_> {
    fn begin_polygon<T: Tracer>(&mut self, _scene: &Scene, polygon: usize, t: &mut T) {
        let p = self.shading.polygon(self.scene, polygon);
        self.polygon = Some(PolygonShader::new(self.shading.method_of(polygon), &p, &self.shading.lights, t));
        self.span = None;
    }

    fn begin_span<T: Tracer>(&mut self, _scene: &Scene, span: &Span, t: &mut T) {
        if let Some(polygon) = self.polygon.as_mut() {
            let walk = polygon.span(&SpanEdges::from(span), t);
            self.span = Some(((span.y, span.x_first, span.left.edge), walk, span.x_first));
        }
    }

    fn shade<T: Tracer>(&mut self, _scene: &Scene, f: &Fragment<'_>, t: &mut T) -> DVec3 {
        let Some(polygon) = self.polygon.as_mut() else {
            // Not begun: the renderer always begins a polygon first; the own colour otherwise.
            return self.scene.polygons[f.polygon].colours[0];
        };
        let key = (f.span.y, f.span.x_first, f.span.left.edge);
        if self.span.as_ref().is_none_or(|(k, _, next)| *k != key || *next > f.x) {
            let walk = polygon.span(&SpanEdges::from(f.span), t);
            self.span = Some((key, walk, f.span.x_first));
        }
        let (_, walk, next) = self.span.as_mut().expect("a span");
        while *next < f.x {
            walk.skip();
            *next += 1;
        }
        *next += 1;
        walk.next(i64::from(f.x), i64::from(f.y), t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hidden::zbuffer::{Options, render};
    use crate::light::Overflow;
    use crate::shade::Method;
    use crate::shade::stage::shade_pixels;
    use crate::trace::{NoTrace, Recorder, ShadeStep, Step};

    const SCENE: &str = r#"(
        viewport: (width: 24, height: 16),
        lights: [ Ambient(intensity: 0.1), Directional(to_light: (0.3, -0.4, -1.0), intensity: 0.9) ],
        polygons: [
            (id: "near", colour: (1.0, 0.5, 0.25), vertices: [(2.0, 2.0, 0.2), (22.0, 3.0, 0.2), (4.0, 14.0, 0.2)],
             normals: [(0.0, 0.0, -1.0), (0.5, 0.0, -1.0), (0.0, 0.5, -1.0)], material: (kd: 0.8, ks: 0.4, n: 8.0)),
            (id: "far", colour: (0.2, 0.9, 0.3), vertices: [(0.0, 0.0, 0.5), (24.0, 0.0, 0.5), (24.0, 16.0, 0.5), (0.0, 16.0, 0.5)]),
        ],
    )"#;

    #[test]
    fn the_z_buffer_shades_through_the_stage_and_skips_hidden_pixels() {
        let scene = Scene::from_ron(SCENE, std::path::Path::new("test.ron")).unwrap();
        for method in Method::ALL {
            let shading = Shading::new(&scene, method, Overflow::Clamp, &mut NoTrace).unwrap();
            let frame =
                render(&scene, &Options::default(), &mut StageShader::new(&scene, &shading), &mut NoTrace);
            // Every pixel of the near triangle got the same colour as shading it alone.
            let alone = Shading::new(&scene, method, Overflow::Clamp, &mut NoTrace).unwrap();
            let polygon = PolygonShader::new(method, &alone.polygon(&scene, 0), &alone.lights, &mut NoTrace);
            let mut seen = 0;
            let outline = crate::raster::Outline::new(&scene.polygons[0].vertices);
            let _ = shade_pixels(&mut [polygon], &outline, 24, 16, &mut NoTrace, |x, y, [want]| {
                assert_eq!(frame.colour[y as usize * 24 + x as usize], want, "{method:?} ({x}, {y})");
                seen += 1;
                std::ops::ControlFlow::Continue(())
            });
            assert!(seen > 50);
        }
    }

    #[test]
    fn a_non_unit_normal_is_normalised_and_the_trace_says_so() {
        let scene = Scene::from_ron(SCENE, std::path::Path::new("test.ron")).unwrap();
        let mut rec = Recorder::new();
        Shading::new(&scene, Method::Gouraud, Overflow::Clamp, &mut rec).unwrap();
        let fields: Vec<String> = rec
            .steps()
            .iter()
            .filter_map(|s| match s {
                Step::Light(crate::trace::LightStep::Normalised { field, .. }) => Some(field.clone()),
                _ => None,
            })
            .collect();
        assert_eq!(fields, ["lights[1].to_light", "polygons[0].normals[1]", "polygons[0].normals[2]"]);
        // The far square has no normals: averaged (it shares no vertex: its own normal).
        assert!(rec.steps().iter().any(|s| matches!(s, Step::Shade(ShadeStep::VertexNormal { .. }))));
    }
}
