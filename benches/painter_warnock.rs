//! Speed and scale of the three hidden-surface methods, side by side in one run, tracing off:
//! the z-buffer, the painter's depth sort (with splitting) and Warnock's subdivision.
//!
//! - `by_n`: n = 10 … 100 000 random triangles in a 256 × 256 viewport, sized so the depth
//!   complexity (covered area / viewport area) stays about 2 at every n; z spread over [0, 1000]
//!   with a small tilt per triangle (some pairs interpenetrate).
//! - `by_pixels`: n = 1000 at viewports 64² … 512², the triangles scaled with the viewport.
//!
//! `cargo bench --bench painter_warnock -- --warm-up-time 1 --measurement-time 3`

use std::hint::black_box;
use std::time::Duration;

use chiaro::hidden::painter::painter;
use chiaro::hidden::warnock::warnock;
use chiaro::hidden::zbuffer::{self, OwnColour};
use chiaro::scene::{DepthConvention, PolygonSpec, Scene, SceneSpec, Viewport, default_viewer};
use chiaro::trace::NoTrace;
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use glam::DVec3;

mod common;
use common::Rng;

/// `n` triangles in a `side` × `side` viewport with depth complexity about 2.
fn scene(n: usize, side: u32) -> Scene {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15 ^ n as u64);
    let s = f64::from(side);
    // A triangle of legs r has area r²/2; n of them cover 2 s² when r = 2 s / sqrt(n).
    let r = 2.0 * s / (n as f64).sqrt();
    let polygons = (0..n)
        .map(|i| {
            let (x, y, z) = (rng.next() * s, rng.next() * s, rng.next() * 1000.0);
            let (a, b) = (rng.next() * std::f64::consts::TAU, 0.5 + rng.next());
            let p = |t: f64, k: f64| {
                DVec3::new(x + k * r * (a + t).cos(), y + k * r * (a + t).sin(), z + (rng_tilt(i, t)) * r)
            };
            PolygonSpec {
                id: format!("p{i}"),
                colour: None,
                colours: None,
                vertices: vec![p(0.0, 1.0), p(2.1, b), p(4.2, 1.0)],
                normals: None,
                material: None,
            }
        })
        .collect();
    let spec = SceneSpec {
        viewport: Viewport { width: side, height: side },
        background: DVec3::ZERO,
        depth: DepthConvention::NearIsSmall,
        viewer: Some(default_viewer()),
        lights: Vec::new(),
        camera: None,
        polygons,
    };
    Scene::from_spec(&spec).expect("the benchmark scene is valid")
}

/// A fixed tilt per triangle and vertex, in [−1, 1].
fn rng_tilt(i: usize, t: f64) -> f64 {
    ((i as f64 * 0.618_034 + t * 0.377).fract() - 0.5) * 2.0
}

fn methods(c: &mut Criterion, group: &str, scenes: Vec<(String, Scene)>) {
    let mut g = c.benchmark_group(group);
    for (label, scene) in &scenes {
        let big = scene.polygons.len() >= 10_000 || scene.pixel_count() >= 512 * 512;
        if big {
            g.sample_size(10)
                .measurement_time(Duration::from_secs(2))
                .warm_up_time(Duration::from_millis(500));
        } else {
            g.sample_size(20);
        }
        g.bench_with_input(BenchmarkId::new("zbuffer", label), scene, |b, s| {
            b.iter(|| {
                zbuffer::render(black_box(s), &zbuffer::Options::default(), &mut OwnColour, &mut NoTrace)
                    .ids
                    .len()
            })
        });
        g.bench_with_input(BenchmarkId::new("painter", label), scene, |b, s| {
            b.iter(|| painter(black_box(s), &mut NoTrace).ids.len())
        });
        g.bench_with_input(BenchmarkId::new("warnock", label), scene, |b, s| {
            b.iter(|| warnock(black_box(s), &mut NoTrace).ids.len())
        });
    }
    g.finish();
}

fn by_n(c: &mut Criterion) {
    let scenes =
        [10, 100, 1_000, 10_000, 100_000].into_iter().map(|n| (n.to_string(), scene(n, 256))).collect();
    methods(c, "hidden_by_n", scenes);
}

fn by_pixels(c: &mut Criterion) {
    let scenes = [64, 128, 256, 512].into_iter().map(|s| (format!("{s}x{s}"), scene(1_000, s))).collect();
    methods(c, "hidden_by_pixels", scenes);
}

criterion_group!(benches, by_n, by_pixels);
criterion_main!(benches);
