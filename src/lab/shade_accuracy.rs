//! How accurate flat, Gouraud and Phong shading are, measured (notes, Gouraud shading and Phong
//! Shading: what each method gains; Foley–van Dam §16.2.4–16.2.6 on their failures).
//!
//! **The study.** A sphere tessellated as a UV sphere of s slices and r rings (2·s·(r − 1)
//! triangles: 8, 16, 32 … 1 024) with its vertices on the sphere and their analytic normals
//! (p − c)/R, shaded by each method under one directional light with a highlight, against the
//! truth: the exact illumination model at every pixel centre on the real sphere. Errors are
//! taken over the pixels that both the mesh and the sphere cover (the silhouette differs by
//! the tessellation; [`SphereRow::pixels`] counts what was compared). A sphere seen from
//! outside is convex: its front faces cover each pixel once, so no depth test is needed.
//!
//! **The known failures**, each measured by [`known_failures`]:
//! - Gouraud misses a highlight that falls inside a large polygon (its vertices do not see it);
//! - Mach bands: along a row, Gouraud's intensity is continuous but its slope jumps at every
//!   edge; the largest jump is measured against the truth's (smooth) slope changes;
//! - Phong shading without renormalising the interpolated normal: its error, against Phong's.
//!
//! [`sphere_accuracy`] and [`known_failures`] are what `chiaro chart` draws; `benches/shading.rs`
//! times the three methods on the same sphere.
//!
//! Rejected: measuring against a finer tessellation — it would measure the methods against
//! themselves; the sphere's own normal at every pixel is the truth the methods approximate.

use std::ops::ControlFlow;

use glam::DVec3;
use serde::Serialize;

use crate::light::{Intensity, Light, Lights, Material, Overflow};
use crate::raster::{Outline, each_pixel};
use crate::shade::Method;
use crate::shade::stage::{PolygonShader, ShadePolygon, shade_pixels};
use crate::trace::NoTrace;

/// The study's scene: a sphere in a square viewport, one light, one material.
#[derive(Debug, Clone, PartialEq)]
pub struct SphereScene {
    /// Width and height of the viewport, in pixels.
    pub size: u32,
    /// The sphere's radius, in pixels.
    pub radius: f64,
    /// The lights (validated).
    pub lights: Lights,
    /// The material.
    pub material: Material,
}

impl Default for SphereScene {
    /// 128 × 128 pixels, radius 56, ambient 0.1, a directional light from the upper left front,
    /// kd = 0.7, ks = 0.5, n = 20.
    fn default() -> Self {
        let lights = [
            Light::Ambient { intensity: Intensity::Grey(0.1) },
            Light::Directional { to_light: DVec3::new(-1.0, -1.0, -2.0), intensity: Intensity::Grey(1.0) },
        ];
        SphereScene {
            size: 128,
            radius: 56.0,
            lights: Lights::new(&lights, DVec3::NEG_Z, Overflow::Off, &mut NoTrace).expect("valid lights"),
            material: Material { ka: Some(1.0), kd: 0.7, ks: 0.5, n: 20.0 },
        }
    }
}

/// A triangle mesh with a normal and a colour at every vertex.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TriMesh {
    /// Vertex positions (screen space).
    pub positions: Vec<DVec3>,
    /// Unit vertex normals.
    pub normals: Vec<DVec3>,
    /// Triangles, as indices.
    pub triangles: Vec<[usize; 3]>,
}

/// The UV sphere of `slices` × `rings` about `centre`: 2·slices·(rings − 1) triangles, each
/// wound so that its screen-space normal by the right-hand rule points out of the sphere.
/// Needs slices >= 3 and rings >= 2 (smaller values are raised to those).
pub fn uv_sphere(centre: DVec3, radius: f64, slices: usize, rings: usize) -> TriMesh {
    let (slices, rings) = (slices.max(3), rings.max(2));
    let mut mesh = TriMesh::default();
    // Poles on the y axis (screen y down: "north" is the top of the image).
    let at =
        |theta: f64, phi: f64| DVec3::new(theta.sin() * phi.cos(), -theta.cos(), theta.sin() * phi.sin());
    let mut push = |n: DVec3| {
        mesh.positions.push(centre + radius * n);
        mesh.normals.push(n);
        mesh.positions.len() - 1
    };
    let top = push(DVec3::NEG_Y);
    let mut ring_start = Vec::new();
    for i in 1..rings {
        ring_start.push(mesh_len(&mut push, slices, |j| {
            at(
                std::f64::consts::PI * i as f64 / rings as f64,
                std::f64::consts::TAU * j as f64 / slices as f64,
            )
        }));
    }
    let bottom = push(DVec3::Y);
    let idx = |ring: usize, j: usize| ring_start[ring] + j % slices;
    let mut tris = Vec::new();
    for j in 0..slices {
        tris.push([top, idx(0, j + 1), idx(0, j)]);
        for ring in 0..rings - 2 {
            let (a, b, c, d) = (idx(ring, j), idx(ring, j + 1), idx(ring + 1, j + 1), idx(ring + 1, j));
            tris.push([a, b, c]);
            tris.push([a, c, d]);
        }
        tris.push([bottom, idx(rings - 2, j), idx(rings - 2, j + 1)]);
    }
    // Wind each triangle so that its right-hand normal points outwards.
    for t in &mut tris {
        let [a, b, c] = t.map(|i| mesh.positions[i]);
        if (b - a).cross(c - a).dot(a + b + c - 3.0 * centre) < 0.0 {
            t.swap(1, 2);
        }
    }
    mesh.triangles = tris;
    mesh
}

fn mesh_len(push: &mut impl FnMut(DVec3) -> usize, count: usize, at: impl Fn(usize) -> DVec3) -> usize {
    let first = push(at(0));
    for j in 1..count {
        push(at(j));
    }
    first
}

/// The (slices, rings) of the study's tessellations: 8, 16, 32 … 1 024 triangles.
pub const TESSELLATIONS: [(usize, usize); 8] =
    [(4, 2), (4, 3), (8, 3), (8, 5), (16, 5), (16, 9), (32, 9), (32, 17)];

/// An image of intensities (one channel: the study's light and material are grey), row-major,
/// `None` where nothing was drawn.
pub type Image = Vec<Option<f64>>;

/// Shades the front faces of `mesh` by `method` (or, with `renormalise` false, Phong without
/// step 3's renormalisation).
pub fn shade_mesh(scene: &SphereScene, mesh: &TriMesh, method: Method, renormalise: bool) -> Image {
    let size = scene.size as usize;
    let mut image = vec![None; size * size];
    let colours = [DVec3::ONE; 3];
    for tri in &mesh.triangles {
        let vertices = tri.map(|i| mesh.positions[i]);
        let normals = tri.map(|i| mesh.normals[i]);
        let plane = (vertices[1] - vertices[0]).cross(vertices[2] - vertices[0]);
        // Back faces (and edge-on ones) are not drawn: the viewer looks along +z.
        if plane.dot(scene.lights.viewer) <= 0.0 {
            continue;
        }
        let polygon = ShadePolygon {
            index: 0,
            vertices: &vertices,
            normals: &normals,
            plane_normal: plane.normalize(),
            colours: &colours,
            material: &scene.material,
        };
        let shader = if renormalise || method != Method::Phong {
            PolygonShader::new(method, &polygon, &scene.lights, &mut NoTrace)
        } else {
            PolygonShader::phong_unrenormalised(&polygon, &scene.lights)
        };
        let outline = Outline::new(&vertices);
        let _ =
            shade_pixels(&mut [shader], &outline, scene.size, scene.size, &mut NoTrace, |x, y, [shade]| {
                image[y as usize * size + x as usize] = Some(shade.x);
                ControlFlow::Continue(())
            });
    }
    image
}

/// The truth: the model at every pixel centre on the real sphere.
pub fn sphere_truth(scene: &SphereScene) -> Image {
    let size = scene.size as usize;
    let c = DVec3::new(scene.size as f64 / 2.0, scene.size as f64 / 2.0, 0.0);
    let mut image = vec![None; size * size];
    for j in 0..size {
        for i in 0..size {
            let (dx, dy) = (i as f64 + 0.5 - c.x, j as f64 + 0.5 - c.y);
            let h = scene.radius * scene.radius - dx * dx - dy * dy;
            if h > 0.0 {
                let p = DVec3::new(c.x + dx, c.y + dy, c.z - h.sqrt());
                let n = (p - c) / scene.radius;
                image[j * size + i] =
                    Some(scene.lights.illuminate(p, n, &scene.material, DVec3::ONE, &mut NoTrace).x);
            }
        }
    }
    image
}

/// One method at one tessellation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SphereRow {
    /// The number of triangles of the mesh.
    pub triangles: usize,
    /// `flat`, `gouraud`, `phong`, or `phong-unrenormalised`.
    pub method: &'static str,
    /// Root-mean-square error against the truth.
    pub rmse: f64,
    /// Largest absolute error.
    pub max: f64,
    /// The pixels compared (covered by both the mesh and the sphere).
    pub pixels: usize,
}

/// RMSE, max error and count over the pixels where both images have a value.
pub fn compare(a: &Image, truth: &Image) -> (f64, f64, usize) {
    let (mut sq, mut max, mut n) = (0.0, 0.0f64, 0usize);
    for (a, b) in a.iter().zip(truth) {
        if let (Some(a), Some(b)) = (a, b) {
            let d = a - b;
            sq += d * d;
            max = max.max(d.abs());
            n += 1;
        }
    }
    (if n == 0 { 0.0 } else { (sq / n as f64).sqrt() }, max, n)
}

/// The study: every method (and Phong without renormalisation) at every tessellation.
pub fn sphere_accuracy(scene: &SphereScene) -> Vec<SphereRow> {
    let truth = sphere_truth(scene);
    let c = DVec3::new(scene.size as f64 / 2.0, scene.size as f64 / 2.0, 0.0);
    let mut rows = Vec::new();
    for (slices, rings) in TESSELLATIONS {
        let mesh = uv_sphere(c, scene.radius, slices, rings);
        let variants = [
            (Method::Flat, true, "flat"),
            (Method::Gouraud, true, "gouraud"),
            (Method::Phong, true, "phong"),
            (Method::Phong, false, "phong-unrenormalised"),
        ];
        for (method, renormalise, name) in variants {
            let (rmse, max, pixels) = compare(&shade_mesh(scene, &mesh, method, renormalise), &truth);
            rows.push(SphereRow { triangles: mesh.triangles.len(), method: name, rmse, max, pixels });
        }
    }
    rows
}

/// Gouraud missing a highlight inside a large polygon: the brightest pixel of each method.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Highlight {
    /// The truth's brightest pixel (the model per pixel on the plane).
    pub truth: f64,
    /// Flat's (one value).
    pub flat: f64,
    /// Gouraud's (the brightest vertex: the highlight is lost).
    pub gouraud: f64,
    /// Phong's (equal to the truth here: the polygon is flat, its normal constant).
    pub phong: f64,
}

/// Mach bands: along the sphere's middle row, the largest change of slope between
/// neighbouring pixels (the second difference |I(x+1) − 2I(x) + I(x−1)|), within 0.8 R of the
/// centre, and flat shading's largest step in value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MachBands {
    /// The triangles of the mesh.
    pub triangles: usize,
    /// The truth's largest second difference (the sphere is smooth: small).
    pub truth: f64,
    /// Gouraud's: its slope jumps at every edge it crosses.
    pub gouraud: f64,
    /// Phong's.
    pub phong: f64,
    /// Flat shading's largest step in value |I(x+1) − I(x)| (a jump in intensity itself).
    pub flat_step: f64,
}

/// Phong without renormalisation, against Phong, on one tessellation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Unrenormalised {
    /// The triangles of the mesh.
    pub triangles: usize,
    /// Phong's RMSE.
    pub phong_rmse: f64,
    /// The RMSE without renormalisation.
    pub unrenormalised_rmse: f64,
    /// Phong's largest error.
    pub phong_max: f64,
    /// The largest error without renormalisation.
    pub unrenormalised_max: f64,
}

/// The three known failures, measured.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct KnownFailures {
    /// Gouraud missing a highlight inside a large polygon.
    pub highlight: Highlight,
    /// Mach bands: the steps in slope at polygon edges.
    pub mach_bands: MachBands,
    /// Phong without renormalising the interpolated normal.
    pub unrenormalised: Unrenormalised,
}

/// The brightest value of an image.
fn peak(image: &Image) -> f64 {
    image.iter().flatten().fold(0.0f64, |m, &v| m.max(v))
}

/// Measures the known failures on `scene`'s sphere (512 triangles for the Mach bands, 32 for
/// the renormalisation) and on a large square lit
/// by a point light in front of its centre (ks = 0.5, n = 50).
///
/// # Panics
///
/// Never: the study's one point light in front of the square is valid (`expect` on the lights).
pub fn known_failures(scene: &SphereScene) -> KnownFailures {
    let size = scene.size as f64;
    // A square of side 0.75·size centred in the viewport, facing the viewer, constant normal;
    // a point light 100 px in front of its centre: the highlight is at the centre.
    let (c, h) = (size / 2.0, 0.375 * size);
    let corners = [
        DVec3::new(c - h, c - h, 0.0),
        DVec3::new(c + h, c - h, 0.0),
        DVec3::new(c + h, c + h, 0.0),
        DVec3::new(c - h, c + h, 0.0),
    ];
    let square = TriMesh {
        positions: corners.to_vec(),
        normals: vec![DVec3::NEG_Z; 4],
        triangles: vec![[0, 2, 1], [0, 3, 2]],
    };
    let lights = [
        Light::Ambient { intensity: Intensity::Grey(0.1) },
        Light::Point { position: DVec3::new(c, c, -100.0), intensity: Intensity::Grey(1.0) },
    ];
    let lit = SphereScene {
        lights: Lights::new(&lights, DVec3::NEG_Z, Overflow::Off, &mut NoTrace).expect("valid lights"),
        material: Material { ka: Some(1.0), kd: 0.4, ks: 0.5, n: 50.0 },
        ..scene.clone()
    };
    let mut truth = vec![None; (scene.size * scene.size) as usize];
    for t in &square.triangles {
        each_pixel(&t.map(|i| corners[i]), scene.size, scene.size, |x, y| {
            let p = DVec3::new(f64::from(x) + 0.5, f64::from(y) + 0.5, 0.0);
            truth[y as usize * scene.size as usize + x as usize] =
                Some(lit.lights.illuminate(p, DVec3::NEG_Z, &lit.material, DVec3::ONE, &mut NoTrace).x);
        });
    }
    let highlight = Highlight {
        truth: peak(&truth),
        flat: peak(&shade_mesh(&lit, &square, Method::Flat, true)),
        gouraud: peak(&shade_mesh(&lit, &square, Method::Gouraud, true)),
        phong: peak(&shade_mesh(&lit, &square, Method::Phong, true)),
    };

    // Mach bands on the 512-triangle sphere (where Phong's slope is as smooth as the truth's);
    // renormalisation on the 32-triangle one (where the normals are far apart).
    let mach_bands = mach_bands(scene, TESSELLATIONS[6].0, TESSELLATIONS[6].1);
    let (slices, rings) = TESSELLATIONS[2];
    let mesh = uv_sphere(DVec3::new(size / 2.0, size / 2.0, 0.0), scene.radius, slices, rings);
    let truth_img = sphere_truth(scene);
    let phong = shade_mesh(scene, &mesh, Method::Phong, true);
    let (phong_rmse, phong_max, _) = compare(&phong, &truth_img);
    let (un_rmse, un_max, _) = compare(&shade_mesh(scene, &mesh, Method::Phong, false), &truth_img);
    KnownFailures {
        highlight,
        mach_bands,
        unrenormalised: Unrenormalised {
            triangles: mesh.triangles.len(),
            phong_rmse,
            unrenormalised_rmse: un_rmse,
            phong_max,
            unrenormalised_max: un_max,
        },
    }
}

/// Mach bands on the sphere of `slices` × `rings`: the largest second difference along the
/// middle row of each method and of the truth (see [`MachBands`]).
pub fn mach_bands(scene: &SphereScene, slices: usize, rings: usize) -> MachBands {
    let n = scene.size as usize;
    let centre = DVec3::new(scene.size as f64 / 2.0, scene.size as f64 / 2.0, 0.0);
    let mesh = uv_sphere(centre, scene.radius, slices, rings);
    let row = n / 2;
    let middle = |image: &Image| -> Vec<f64> {
        (0..n)
            .filter(|&i| ((i as f64 + 0.5) - centre.x).abs() <= 0.8 * scene.radius)
            .filter_map(|i| image[row * n + i])
            .collect()
    };
    let second = |v: &[f64]| v.windows(3).map(|w| (w[2] - 2.0 * w[1] + w[0]).abs()).fold(0.0, f64::max);
    let first = |v: &[f64]| v.windows(2).map(|w| (w[1] - w[0]).abs()).fold(0.0, f64::max);
    MachBands {
        triangles: mesh.triangles.len(),
        truth: second(&middle(&sphere_truth(scene))),
        gouraud: second(&middle(&shade_mesh(scene, &mesh, Method::Gouraud, true))),
        phong: second(&middle(&shade_mesh(scene, &mesh, Method::Phong, true))),
        flat_step: first(&middle(&shade_mesh(scene, &mesh, Method::Flat, true))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uv_sphere_counts_and_winding() {
        for (s, r) in TESSELLATIONS {
            let m = uv_sphere(DVec3::ZERO, 1.0, s, r);
            assert_eq!(m.triangles.len(), 2 * s * (r - 1));
            for n in &m.normals {
                assert!((n.length() - 1.0).abs() < 1e-12);
            }
        }
        assert_eq!(TESSELLATIONS.map(|(s, r)| 2 * s * (r - 1)), [8, 16, 32, 64, 128, 256, 512, 1024]);
    }

    #[test]
    fn the_front_faces_cover_the_sphere_once() {
        // Every pixel well inside the silhouette is drawn, and no triangle draws over another.
        let scene = SphereScene::default();
        let c = DVec3::new(64.0, 64.0, 0.0);
        let mesh = uv_sphere(c, scene.radius, 16, 9);
        let mut count = vec![0u32; 128 * 128];
        for tri in &mesh.triangles {
            let v = tri.map(|i| mesh.positions[i]);
            if (v[1] - v[0]).cross(v[2] - v[0]).z >= 0.0 {
                continue;
            }
            each_pixel(&v, 128, 128, |x, y| count[y as usize * 128 + x as usize] += 1);
        }
        assert!(count.iter().all(|&k| k <= 1));
        assert_eq!(count[64 * 128 + 64], 1);
    }

    #[test]
    fn phong_beats_gouraud_beats_flat_and_all_converge() {
        let rows = sphere_accuracy(&SphereScene::default());
        for r in &rows {
            println!(
                "{:>5} {:<21} rmse {:.5} max {:.5} pixels {}",
                r.triangles, r.method, r.rmse, r.max, r.pixels
            );
        }
        let get = |tri: usize, m: &str| rows.iter().find(|r| r.triangles == tri && r.method == m).unwrap();
        for tri in [64, 256, 1024] {
            assert!(get(tri, "phong").rmse < get(tri, "gouraud").rmse, "{tri}");
            assert!(get(tri, "gouraud").rmse < get(tri, "flat").rmse, "{tri}");
        }
        for m in ["flat", "gouraud", "phong"] {
            assert!(get(1024, m).rmse < get(32, m).rmse / 2.0, "{m}");
        }
    }

    #[test]
    fn the_known_failures_show() {
        let f = known_failures(&SphereScene::default());
        println!("{f:#?}");

        // Gouraud misses the highlight in the middle of the square; Phong finds it.
        assert!(f.highlight.truth - f.highlight.gouraud > 0.3, "{:?}", f.highlight);
        assert!((f.highlight.truth - f.highlight.phong).abs() < 1e-9, "{:?}", f.highlight);
        // Mach bands: Gouraud's slope jumps far more than the smooth truth's.
        assert!(f.mach_bands.gouraud > 5.0 * f.mach_bands.truth, "{:?}", f.mach_bands);
        assert!(f.mach_bands.phong < 2.0 * f.mach_bands.truth, "{:?}", f.mach_bands);
        assert!(f.mach_bands.flat_step > f.mach_bands.gouraud, "{:?}", f.mach_bands);
        // Unrenormalised normals lose accuracy.
        assert!(
            f.unrenormalised.unrenormalised_rmse > 1.5 * f.unrenormalised.phong_rmse,
            "{:?}",
            f.unrenormalised
        );
    }
}
