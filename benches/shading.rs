//! Nanoseconds per shaded pixel for flat, Gouraud and Phong shading, side by side in one run:
//! the front faces of a 1 024-triangle sphere (analytic vertex normals) in a 512 × 512
//! viewport, one directional light with a highlight and an ambient light, untraced (`NoTrace`).
//! Criterion's throughput is in pixels, so its "elem/s" is shaded pixels per second.
//!
//! `cargo bench --bench shading -- --warm-up-time 1 --measurement-time 3`

use std::hint::black_box;

use chiaro::lab::shade_accuracy::{SphereScene, shade_mesh, uv_sphere};
use chiaro::shade::Method;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::DVec3;

fn shading(c: &mut Criterion) {
    let scene = SphereScene { size: 512, radius: 224.0, ..SphereScene::default() };
    let mesh = uv_sphere(DVec3::new(256.0, 256.0, 0.0), scene.radius, 32, 17);
    let pixels = shade_mesh(&scene, &mesh, Method::Flat, true).iter().flatten().count();
    let mut g = c.benchmark_group("shade_sphere_1024_triangles");
    g.throughput(Throughput::Elements(pixels as u64));
    for method in Method::ALL {
        g.bench_function(method.name(), |b| {
            b.iter(|| shade_mesh(black_box(&scene), black_box(&mesh), method, true))
        });
    }
    g.bench_function("phong_unrenormalised", |b| {
        b.iter(|| shade_mesh(black_box(&scene), black_box(&mesh), Method::Phong, false))
    });
    g.finish();
}

criterion_group!(benches, shading);
criterion_main!(benches);
