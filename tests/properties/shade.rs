//! Shading: on a triangle, Gouraud's walk down the edges and along the spans equals
//! barycentric interpolation of the vertex intensities at pixel centres, and Phong's equals a
//! per-fragment pipeline (barycentric normal, renormalised, the model) — the standard GPU
//! pipelines, to rounding. The model at each vertex and fragment is Phong's, written out in
//! the test (not the library's `illuminate`), so a wrong term in either turns it red.

use chiaro::light::{Intensity, Light, Lights, Material, Overflow};
use chiaro::shade::{Method, PolygonShader, ShadePolygon, SpanEdges};
use chiaro::trace::NoTrace;
use glam::DVec3;
use proptest::prelude::*;

use crate::config;

/// A vertex on the rasteriser's 1/256-pixel grid. The spans' edges come from the snapped
/// vertices: off the grid, a vertex snapped onto a row's centre line hands the row to the next
/// edge a hair early, and the walk extrapolates that edge by up to 1/256 of a pixel (a
/// difference of ~1e-6 from barycentric weights on the unsnapped triangle, as OpenGL's own
/// sub-pixel snapping gives; a 5000-case run found one).
fn point() -> impl Strategy<Value = DVec3> {
    let q = |hi: i32| (0..hi * 256).prop_map(|v| f64::from(v) / 256.0);
    (q(64), q(64), 0.0f64..1.0).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn normal() -> impl Strategy<Value = DVec3> {
    (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..-0.2).prop_map(|(x, y, z)| DVec3::new(x, y, z).normalize())
}

/// Phong's model for the test's one ambient (0.1) and one directional light (0.9 towards
/// `to_light`), viewer −z, kd 0.6, ks 0.4, n 10, colour C: I = kd·Ia·C + Ip·(kd·(N·L)·C +
/// ks·(V·R)^n), both terms only where N·L > 0, the specular only where V·R > 0, clamped.
fn phong_model(n: DVec3, to_light: DVec3, c: DVec3) -> DVec3 {
    let (l, v) = (to_light.normalize(), DVec3::NEG_Z);
    let mut i = 0.6 * 0.1 * c;
    let nl = n.dot(l);
    if nl > 0.0 {
        let r = 2.0 * nl * n - l;
        let spec = if v.dot(r) > 0.0 { 0.4 * v.dot(r).powf(10.0) } else { 0.0 };
        i += 0.9 * (0.6 * nl * c + DVec3::splat(spec));
    }
    i.clamp(DVec3::ZERO, DVec3::ONE)
}

proptest! {
    #![proptest_config(config(24))]

    #[test]
    fn walks_equal_barycentric_interpolation_at_pixel_centres(
        v in [point(), point(), point()], normals in [normal(), normal(), normal()], to_light in normal(),
    ) {
        let plane = (v[1] - v[0]).cross(v[2] - v[0]);
        prop_assume!(plane.z.abs() > 1.0);
        let lights = [
            Light::Ambient { intensity: Intensity::Grey(0.1) },
            Light::Directional { to_light: -to_light, intensity: Intensity::Grey(0.9) },
        ];
        let lights = Lights::new(&lights, DVec3::NEG_Z, Overflow::Clamp, &mut NoTrace).unwrap();
        let material = Material { ka: None, kd: 0.6, ks: 0.4, n: 10.0 };
        let colours = [DVec3::new(1.0, 0.7, 0.4); 3];
        let polygon = ShadePolygon {
            index: 0, vertices: &v, normals: &normals, plane_normal: plane.normalize(), colours: &colours, material: &material,
        };
        let at_vertex = [0, 1, 2].map(|i| phong_model(normals[i], -to_light, colours[i]));
        let area = |a: DVec3, b: DVec3, x: f64, y: f64| (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
        let total = area(v[0], v[1], v[2].x, v[2].y);
        for method in [Method::Gouraud, Method::Phong] {
            let mut shader = PolygonShader::new(method, &polygon, &lights, &mut NoTrace);
            for span in chiaro::raster::spans(&v, 64, 64) {
                let mut walk = shader.span(&SpanEdges::from(&span), &mut NoTrace);
                for x in span.xs() {
                    let got = walk.next(i64::from(x), i64::from(span.y), &mut NoTrace);
                    let (cx, cy) = (x as f64 + 0.5, span.y as f64 + 0.5);
                    let w = [area(v[1], v[2], cx, cy) / total, area(v[2], v[0], cx, cy) / total, area(v[0], v[1], cx, cy) / total];
                    let want = match method {
                        Method::Gouraud => w[0] * at_vertex[0] + w[1] * at_vertex[1] + w[2] * at_vertex[2],
                        _ => {
                            let n = (w[0] * normals[0] + w[1] * normals[1] + w[2] * normals[2]).normalize();
                            phong_model(n, -to_light, colours[0])
                        }
                    };
                    prop_assert!((got - want).abs().max_element() < 1e-9, "{method:?} ({x}, {}): {got} vs {want}", span.y);
                }
            }
        }
    }
}
