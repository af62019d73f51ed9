//! `--method auto` and `--shading auto` against the fixed methods, side by side in one run,
//! tracing off: auto (its analysis plus the render by the method it chose) is never slower
//! than the fixed method it chose plus the analysis, and the analysis alone is measured too.
//!
//! Hidden surfaces (`hidden_auto/<scene>/<method>`):
//! - `sphere_culled`: the 1 024-triangle UV sphere (shared vertices, wound outwards) in a
//!   512 × 512 viewport with back faces culled — auto takes back faces alone;
//! - `layers`: 1 000 triangles over a 256 × 256 viewport, each at its own depth (flat) —
//!   auto takes the painter's order without splitting;
//! - `random`: 1 000 random triangles (depth complexity about 2, some interpenetrating) in
//!   256 × 256 — auto takes the z-buffer.
//!
//! For each, every render through the library's pipeline (`chiaro::render`, asked for the id
//! buffer), as the commands render: `analysis` (auto's analysis alone), `auto` (analysis +
//! render, as `chiaro render --method auto` does: the painting choices through the fast path's
//! rasteriser without a depth buffer, the z-buffer its fast path), `chosen_alone` (that render
//! without the analysis: the fixed method auto chose), `zbuffer` (its fast path), `painter`
//! (the depth sort with its tests and splitting).
//!
//! Shading (`shading_auto/<method>`): the lit sphere (a directional light with a highlight),
//! z-buffer (the pipeline's reference path, asked for f64 colour) shaded flat, Gouraud, Phong
//! and auto at E = 1/255 (`auto_render`:
//! the render with auto's choices; `auto_analysis`: the choosing alone).
//!
//! `cargo bench --bench auto -- --warm-up-time 1 --measurement-time 3`

use std::hint::black_box;

use chiaro::hidden::auto::{self, Analysis};
use chiaro::hidden::painter::PainterOptions;
use chiaro::hidden::zbuffer::Options;
use chiaro::lab::shade_accuracy::uv_sphere;
use chiaro::light::{Intensity, Light, Material, Overflow};
use chiaro::render::{self, Colouring, Outputs, Request};
use chiaro::scene::{DepthConvention, Scene, SceneSpec};
use chiaro::shade::{self, Method, Shading};
use chiaro::trace::{AutoMethod, NoTrace};
use criterion::{Criterion, criterion_group, criterion_main};
use glam::DVec3;

mod common;
use common::Rng;

fn scene(side: u32, polygons: Vec<Vec<DVec3>>) -> SceneSpec {
    SceneSpec::from_polygons(side, side, DepthConvention::NearIsSmall, polygons)
}

fn sphere() -> SceneSpec {
    let mesh = uv_sphere(DVec3::new(256.0, 256.0, 500.0), 220.0, 32, 17);
    scene(512, mesh.triangles.iter().map(|t| t.iter().map(|&i| mesh.positions[i]).collect()).collect())
}

fn layers() -> SceneSpec {
    let mut rng = Rng(0x5EED);
    let tris = (0..1000)
        .map(|k| {
            let (x, y, r) = (rng.next() * 256.0, rng.next() * 256.0, 10.0 + rng.next() * 30.0);
            let z = 10.0 + k as f64;
            (0..3)
                .map(|v| {
                    let a = std::f64::consts::TAU * (v as f64 / 3.0 + rng.next() * 0.1);
                    DVec3::new(x + r * a.cos(), y + r * a.sin(), z)
                })
                .collect()
        })
        .collect();
    scene(256, tris)
}

fn random() -> SceneSpec {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let r = 2.0 * 256.0 / (1000f64).sqrt();
    let tris = (0..1000)
        .map(|_| {
            let (x, y, z) = (rng.next() * 256.0, rng.next() * 256.0, rng.next() * 1000.0);
            (0..3)
                .map(|v| {
                    let a = std::f64::consts::TAU * v as f64 / 3.0 + rng.next();
                    DVec3::new(x + r * a.cos(), y + r * a.sin(), z + (rng.next() - 0.5) * 2.0 * r)
                })
                .collect()
        })
        .collect();
    scene(256, tris)
}

/// What `chiaro render --method auto` runs once the analysis is done (unshaded): the library's
/// pipeline with auto's analysis, asked for the id buffer.
fn render_chosen(scene: &Scene, options: &Options, a: &Analysis) -> Vec<u32> {
    ids_by(scene, options, render::Method::Auto(a))
}

/// The id buffer by `method` through the library's pipeline (`chiaro::render`), as every
/// command renders.
fn ids_by(scene: &Scene, options: &Options, method: render::Method<'_>) -> Vec<u32> {
    let request = Request { cull_back_faces: options.cull_back_faces, ..Request::new(method).ids_only() };
    render::render(scene, &request, &mut NoTrace).ids.unwrap_or_default()
}

fn hidden(c: &mut Criterion) {
    let mut g = c.benchmark_group("hidden_auto");
    g.sample_size(20);
    for (name, spec, cull, want) in [
        ("sphere_culled", sphere(), true, AutoMethod::BackFaces),
        ("layers", layers(), false, AutoMethod::Painter),
        ("random", random(), false, AutoMethod::ZBuffer),
    ] {
        let scene = Scene::from_spec(&spec).expect("a valid benchmark scene");
        let options = Options { cull_back_faces: cull };
        let a = auto::analyse(&scene, &options, &mut NoTrace);
        assert_eq!(a.method, want, "{name}: {:?}", a.reason);
        // The benchmark measures the same picture every way.
        let ids = ids_by(&scene, &options, render::Method::ZBuffer);
        assert_eq!(render_chosen(&scene, &options, &a), ids, "{name}");
        println!("{name}: auto chose {:?} ({:?}), {} polygons", a.method, a.reason, scene.polygons.len());
        g.bench_function(format!("{name}/analysis"), |b| {
            b.iter(|| auto::analyse(black_box(&scene), &options, &mut NoTrace).order.len())
        });
        g.bench_function(format!("{name}/auto"), |b| {
            b.iter(|| {
                let a = auto::analyse(black_box(&scene), &options, &mut NoTrace);
                render_chosen(&scene, &options, &a).len()
            })
        });
        g.bench_function(format!("{name}/chosen_alone"), |b| {
            b.iter(|| render_chosen(black_box(&scene), &options, &a).len())
        });
        g.bench_function(format!("{name}/zbuffer"), |b| {
            b.iter(|| ids_by(black_box(&scene), &options, render::Method::ZBuffer).len())
        });
        if !cull {
            g.bench_function(format!("{name}/painter"), |b| {
                b.iter(|| {
                    ids_by(black_box(&scene), &options, render::Method::Painter(PainterOptions::default()))
                        .len()
                })
            });
        }
    }
    g.finish();
}

fn shading(c: &mut Criterion) {
    let mut spec = sphere();
    spec.lights = vec![
        Light::Ambient { intensity: Intensity::Grey(0.1) },
        Light::Directional { to_light: DVec3::new(-0.4, -0.5, -1.0), intensity: Intensity::Grey(0.9) },
    ];
    for p in &mut spec.polygons {
        p.material = Some(Material { ka: None, kd: 0.7, ks: 0.4, n: 30.0 });
    }
    let scene = Scene::from_spec(&spec).expect("a valid benchmark scene");
    let options = Options { cull_back_faces: true };
    let choose = || {
        shade::auto::choose_methods(&scene, Overflow::Clamp, 1.0 / 255.0, true, &mut NoTrace).expect("valid")
    };
    let (chosen, choices) = choose();
    let count = |m: Method| choices.iter().filter(|c| c.method == m).count();
    println!(
        "shading auto: flat {}, gouraud {}, phong {} of {} polygons",
        count(Method::Flat),
        count(Method::Gouraud),
        count(Method::Phong),
        choices.len()
    );
    let mut g = c.benchmark_group("shading_auto");
    g.sample_size(10);
    // Shaded renders through the library's pipeline, asked for the f64 colour.
    let shaded = |sh: &Shading| {
        let request = Request {
            cull_back_faces: options.cull_back_faces,
            colouring: Colouring::Shaded(sh),
            outputs: Outputs { colour: true, ..Outputs::default() },
            ..Request::new(render::Method::ZBuffer)
        };
        render::render(black_box(&scene), &request, &mut NoTrace).counts.visible
    };
    for method in Method::ALL {
        let shading = Shading::new(&scene, method, Overflow::Clamp, &mut NoTrace).expect("valid");
        g.bench_function(method.name(), |b| b.iter(|| shaded(&shading)));
    }
    g.bench_function("auto_render", |b| b.iter(|| shaded(&chosen)));
    g.bench_function("auto_analysis", |b| b.iter(|| choose().1.len()));
    g.finish();
}

criterion_group!(benches, hidden, shading);
criterion_main!(benches);
