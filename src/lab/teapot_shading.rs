//! Flat, Gouraud and Phong shading on Newell's teapot, against the exact model on its patches
//! (notes, Gouraud shading and Phong Shading; "model no more than a scene needs").
//!
//! **The study.** The teapot ([`crate::scene::teapot`]) tessellated at a few levels n (each
//! patch an n × n grid: 32·2·n² − 8n triangles), its vertices on the surface with their
//! analytic normals, rendered by the z-buffer with back faces culled (the teapot is not convex:
//! the spout and the handle hide parts of the body), each method through the one render
//! pipeline, under one directional light with a highlight.
//!
//! **The truth**: at each pixel, the illumination model with the surface's own normal there. A
//! fine tessellation (level [`TeapotScene::truth_level`]) carries each vertex's patch and (u, v);
//! rendered by the same z-buffer, each pixel's (u, v) is interpolated across the visible
//! triangle at the pixel centre, and the patch's exact point and normal there go to the model.
//!
//! **The error** of a method is taken over the pixels where it and the truth show the same
//! patch: where a coarse silhouette or occluding edge shows another part of the teapot, the
//! difference is one of geometry, not of shading ([`TeapotRow::pixels`] counts what was compared).
//!
//! Rejected: the truth as one more shading method on a finer mesh (Phong at 4n, say) — it would
//! measure the methods against themselves; the patch's own normal is what they approximate.

use glam::{DVec2, DVec3};
use serde::Serialize;

use super::shade_accuracy::Image;
use crate::hidden::zbuffer::BACKGROUND;
use crate::light::{Intensity, Light, Material, Overflow};
use crate::render::{self, Colouring, Outputs, Request};
use crate::scene::teapot::{Tessellation, View, tessellate};
use crate::scene::{DepthConvention, PolygonSpec, Scene, SceneSpec, Viewport};
use crate::shade::{Method, Shading};
use crate::trace::NoTrace;

/// The tessellation levels of the study: 2 … 16 squares a side per patch (240 … 16 256 triangles).
pub const LEVELS: [usize; 7] = [2, 3, 4, 6, 8, 12, 16];

/// The study's scene: the viewport, the lights, the material, and the truth's fineness.
#[derive(Debug, Clone, PartialEq)]
pub struct TeapotScene {
    /// The viewport's width in pixels.
    pub width: u32,
    /// Its height.
    pub height: u32,
    /// The lights (screen space; the viewer at −z).
    pub lights: Vec<Light>,
    /// The material of the whole teapot (white).
    pub material: Material,
    /// The tessellation the truth interpolates (u, v) across.
    pub truth_level: usize,
}

impl Default for TeapotScene {
    /// 240 × 150 pixels, ambient 0.1, a directional light from the upper left front, kd = 0.5,
    /// ks = 0.4, n = 30 (at most 0.1 + 0.5 + 0.4 = 1: nothing is clamped), the truth at level 32.
    fn default() -> Self {
        TeapotScene {
            width: 240,
            height: 150,
            lights: vec![
                Light::Ambient { intensity: Intensity::Grey(0.1) },
                Light::Directional {
                    to_light: DVec3::new(-1.0, -1.0, -2.0),
                    intensity: Intensity::Grey(1.0),
                },
            ],
            material: Material { ka: Some(1.0), kd: 0.5, ks: 0.4, n: 30.0 },
            truth_level: 32,
        }
    }
}

/// A rendered teapot: an intensity and the patch shown at each pixel (row-major, `None` for
/// the background).
#[derive(Debug, Clone, PartialEq)]
pub struct Picture {
    /// The width in pixels.
    pub width: u32,
    /// The height.
    pub height: u32,
    /// The intensity (the light and the material are grey: the red channel).
    pub intensity: Image,
    /// The patch seen.
    pub patch: Vec<Option<usize>>,
}

impl TeapotScene {
    /// The fixed three-quarter view that fits the viewport.
    pub fn view(&self) -> View {
        View::three_quarter(self.width, self.height)
    }

    /// The teapot at `level`, seen by [`Self::view`].
    pub fn tessellation(&self, level: usize) -> Tessellation {
        tessellate(level, &self.view())
    }

    /// The scene of a tessellation: one white polygon per triangle, in order, with its vertex
    /// normals and the material, a pale blue background (no grey the teapot can be).
    ///
    /// # Panics
    ///
    /// Never for the study's own tessellations: their triangles are valid (`expect` on the scene).
    pub fn scene(&self, t: &Tessellation) -> Scene {
        let polygons = t
            .triangles
            .iter()
            .enumerate()
            .map(|(i, tri)| PolygonSpec {
                id: format!("t{i}"),
                colour: Some(DVec3::ONE),
                colours: None,
                vertices: tri.map(|k| t.positions[k]).to_vec(),
                normals: Some(tri.map(|k| t.normals[k]).to_vec()),
                material: Some(self.material),
            })
            .collect();
        let spec = SceneSpec {
            viewport: Viewport { width: self.width, height: self.height },
            background: DVec3::new(0.78, 0.86, 0.96),
            depth: DepthConvention::NearIsSmall,
            viewer: None,
            lights: self.lights.clone(),
            camera: None,
            polygons,
        };
        Scene::from_spec(&spec).expect("the teapot's scene is valid")
    }

    /// The shading of `scene` by `method` (the overflow clamped, as a display does).
    ///
    /// # Panics
    ///
    /// Never: the study's lights are valid (`expect` on them).
    pub fn shading(&self, scene: &Scene, method: Method) -> Shading {
        Shading::new(scene, method, Overflow::Clamp, &mut NoTrace).expect("the teapot's lights are valid")
    }

    /// The teapot at `t` shaded through the z-buffer with back faces culled.
    ///
    /// # Panics
    ///
    /// Never: the render is asked for ids and colour (`expect` on each).
    pub fn shade(&self, t: &Tessellation, scene: &Scene, shading: &Shading) -> Picture {
        let answer = render::render(scene, &request(shading), &mut NoTrace);
        let ids = answer.ids.expect("asked for ids");
        let colour = answer.colour.expect("asked for colour");
        let seen = |id: u32| (id != BACKGROUND).then(|| t.surface[t.triangles[id as usize][0]].patch);
        Picture {
            width: self.width,
            height: self.height,
            intensity: ids.iter().zip(&colour).map(|(&id, c)| (id != BACKGROUND).then_some(c.x)).collect(),
            patch: ids.iter().map(|&id| seen(id)).collect(),
        }
    }

    /// The truth: the model with the patch's own point and normal at every pixel the fine
    /// tessellation covers.
    ///
    /// # Panics
    ///
    /// Never: the render is asked for ids, and the study's lights and scene are valid.
    pub fn truth(&self) -> Picture {
        let t = self.tessellation(self.truth_level);
        let scene = self.scene(&t);
        let lights = self.shading(&scene, Method::Phong).lights;
        let answer = render::render(
            &scene,
            &Request { cull_back_faces: true, ..Request::new(render::Method::ZBuffer) }.ids_only(),
            &mut NoTrace,
        );
        let ids = answer.ids.expect("asked for ids");
        let w = self.width as usize;
        let mut picture = Picture {
            width: self.width,
            height: self.height,
            intensity: vec![None; ids.len()],
            patch: vec![None; ids.len()],
        };
        for (at, &id) in ids.iter().enumerate() {
            if id == BACKGROUND {
                continue;
            }
            let tri = t.triangles[id as usize];
            let centre = DVec2::new((at % w) as f64 + 0.5, (at / w) as f64 + 0.5);
            let weights = barycentric(tri.map(|k| t.positions[k].truncate()), centre);
            let (mut u, mut v) = (0.0, 0.0);
            for (k, wk) in tri.iter().zip(weights) {
                u += wk * t.surface[*k].u;
                v += wk * t.surface[*k].v;
            }
            let patch = t.surface[tri[0]].patch;
            let (p, n) = t.patches[patch].point_normal(u.clamp(0.0, 1.0), v.clamp(0.0, 1.0), t.orientation);
            picture.intensity[at] = Some(lights.illuminate(p, n, &self.material, DVec3::ONE, &mut NoTrace).x);
            picture.patch[at] = Some(patch);
        }
        picture
    }
}

/// The render every method of the study asks: the z-buffer, back faces culled, shaded by
/// `shading`, the ids and the f64 colour.
pub fn request(shading: &Shading) -> Request<'_> {
    Request {
        cull_back_faces: true,
        colouring: Colouring::Shaded(shading),
        outputs: Outputs { ids: true, colour: true, ..Outputs::default() },
        ..Request::new(render::Method::ZBuffer)
    }
}

/// The barycentric weights of `p` in the triangle `v` (on the screen).
fn barycentric(v: [DVec2; 3], p: DVec2) -> [f64; 3] {
    let area = (v[1] - v[0]).perp_dot(v[2] - v[0]);
    let a = (v[1] - p).perp_dot(v[2] - p) / area;
    let b = (v[2] - p).perp_dot(v[0] - p) / area;
    [a, b, 1.0 - a - b]
}

/// One method at one level.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TeapotRow {
    /// The tessellation level n.
    pub level: usize,
    /// The triangles of the mesh.
    pub triangles: usize,
    /// `flat`, `gouraud` or `phong`.
    pub method: &'static str,
    /// Root-mean-square intensity error against the truth.
    pub rmse: f64,
    /// Largest absolute error.
    pub max: f64,
    /// The pixels compared: where the mesh and the truth show the same patch.
    pub pixels: usize,
}

/// The three methods by name, in the study's order.
pub const METHODS: [(Method, &str); 3] =
    [(Method::Flat, "flat"), (Method::Gouraud, "gouraud"), (Method::Phong, "phong")];

/// RMSE, largest error and count over the pixels where `a` and `truth` show the same patch.
pub fn compare(a: &Picture, truth: &Picture) -> (f64, f64, usize) {
    let same = |i: usize| a.patch[i].is_some() && a.patch[i] == truth.patch[i];
    let keep = |p: &Picture| -> Image {
        p.intensity.iter().enumerate().map(|(i, v)| if same(i) { *v } else { None }).collect()
    };
    super::shade_accuracy::compare(&keep(a), &keep(truth))
}

impl TeapotRow {
    /// The row of the tessellation `t` (its scene `s`) shaded by `shading`, named `method`.
    pub fn measure(
        scene: &TeapotScene,
        truth: &Picture,
        (t, s): (&Tessellation, &Scene),
        shading: &Shading,
        method: &'static str,
    ) -> TeapotRow {
        let (rmse, max, pixels) = compare(&scene.shade(t, s, shading), truth);
        TeapotRow { level: t.level, triangles: t.triangles.len(), method, rmse, max, pixels }
    }
}

/// The study: every method at every level of `levels`.
pub fn teapot_accuracy(scene: &TeapotScene, levels: &[usize]) -> Vec<TeapotRow> {
    let truth = scene.truth();
    let mut rows = Vec::new();
    for &level in levels {
        let t = scene.tessellation(level);
        let s = scene.scene(&t);
        for (method, name) in METHODS {
            rows.push(TeapotRow::measure(scene, &truth, (&t, &s), &scene.shading(&s, method), name));
        }
    }
    rows
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phong_beats_gouraud_beats_flat_above_the_coarsest_and_all_fall() {
        // A small viewport and a coarser truth keep the debug build quick; the order is the
        // same at the default size (the chart's numbers).
        let scene = TeapotScene { width: 160, height: 100, truth_level: 24, ..TeapotScene::default() };
        let levels = [2, 3, 4, 6, 8, 12];
        let rows = teapot_accuracy(&scene, &levels);
        for r in &rows {
            println!(
                "n {:>2} {:>6} tris {:<8} rmse {:.5} max {:.4} pixels {}",
                r.level, r.triangles, r.method, r.rmse, r.max, r.pixels
            );
        }
        let get = |level: usize, m: &str| rows.iter().find(|r| r.level == level && r.method == m).unwrap();
        for &level in &levels[1..] {
            assert!(get(level, "phong").rmse <= get(level, "gouraud").rmse, "level {level}");
            assert!(get(level, "gouraud").rmse <= get(level, "flat").rmse, "level {level}");
        }
        for (_, name) in METHODS {
            for pair in levels.windows(2) {
                assert!(
                    get(pair[1], name).rmse < get(pair[0], name).rmse,
                    "{name}: level {} to {}",
                    pair[0],
                    pair[1]
                );
            }
        }
        // Most of the teapot is compared at every level.
        let covered = get(12, "phong").pixels;
        assert!(rows.iter().all(|r| r.pixels * 10 > covered * 8), "{covered}");
    }

    #[test]
    fn the_truth_hardly_moves_when_its_mesh_is_refined() {
        // Interpolating (u, v) across a fine triangle is what the truth approximates; halving
        // the triangles' size changes it far less than the error of Phong it measures.
        let scene = TeapotScene { width: 120, height: 75, truth_level: 12, ..TeapotScene::default() };
        let coarse = scene.truth();
        let fine = TeapotScene { truth_level: 24, ..scene.clone() }.truth();
        let (moved, _, pixels) = compare(&coarse, &fine);
        let t = scene.tessellation(6);
        let s = scene.scene(&t);
        let (phong, _, _) = compare(&scene.shade(&t, &s, &scene.shading(&s, Method::Phong)), &fine);
        assert!(pixels > 120 * 75 / 4, "{pixels}");
        assert!(moved < phong / 4.0, "the truth moved {moved}, Phong's error at level 6 is {phong}");
        assert!(fine.intensity.iter().flatten().all(|&i| (0.1 - 1e-12..=1.0 + 1e-12).contains(&i)));
    }
}
