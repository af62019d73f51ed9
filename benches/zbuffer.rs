//! The z-buffer at 1920×1080, tracing off: 100 000 small triangles (about 50 px each), 1 000
//! large ones (about 100 000 px each), and a terrain of 40 000 triangles from a spade
//! triangulation of random points. Side by side in one run:
//! - `render/1 thread` and `render/2 thread(s)`: what `chiaro render --method zbuffer` runs,
//!   the library's pipeline (`chiaro::render`) asked for the RGBA8 image alone (what llvmpipe
//!   writes), which takes the fast path (`hidden::zbuffer::fast`): preparation (snapping,
//!   planes, binning) and the frame's buffers included; `render/1 thread, f64 colour` asked for
//!   the f64 RGB colour instead (as halftoning does);
//! - beneath the pipeline, the fast path's parts: `fast/1 thread` (preparation included, into a
//!   frame kept from run to run), `prepared` without the preparation, `f64 colour` into the
//!   reference's f64 RGB image, `baseline vectors` (with and without the preparation) with the
//!   plain build's own code (SSE2) instead of the run-time-dispatched AVX-512F/AVX2 copy, and
//!   `2 bands, prepared`;
//! - `tiny-skia fill`: tiny-skia filling the same triangles (anti-aliasing off, paths built
//!   beforehand), a raw fill-rate reference with no depth test;
//! - `reference NoTrace` against `reference untraced copy`: the traced reference path with
//!   `NoTrace`, and a copy of its loop without the tracer (the ratio should be 1).
//!
//! Throughput is in triangles; the covered pixels (depth tests) of each scene are printed once,
//! so Mpixels/s = pixels / time. Loading the small scene from RON text is timed once and printed.
//!
//! `cargo bench --bench zbuffer -- --warm-up-time 1 --measurement-time 3`

use std::hint::black_box;
use std::time::Instant;

use chiaro::hidden::zbuffer::{Frame, Options, OwnColour, Rgba8, Stats, fast, initial_depth, render};
use chiaro::raster::{DepthPlane, Outline, for_each_span};
use chiaro::render::{self, Method, Outputs, Request};
use chiaro::scene::Scene;
use chiaro::trace::NoTrace;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::DVec3;

#[allow(dead_code)] // the xorshift64* generator is the other benches'
mod common;

use common::triangles::{H, W, Xorshift as Rng, ron_text, spec, triangles};

/// A terrain: the Delaunay triangulation of random points over the viewport, z a smooth height.
fn terrain(n_points: usize, seed: u64) -> Vec<[DVec3; 3]> {
    use spade::{DelaunayTriangulation, Point2, Triangulation};
    let mut r = Rng(seed);
    let mut t: DelaunayTriangulation<Point2<f64>> = DelaunayTriangulation::new();
    for (x, y) in [(0.0, 0.0), (1920.0, 0.0), (1920.0, 1080.0), (0.0, 1080.0)] {
        t.insert(Point2::new(x, y)).unwrap();
    }
    for _ in 0..n_points {
        t.insert(Point2::new(r.range(0.0, 1920.0), r.range(0.0, 1080.0))).unwrap();
    }
    let h = |x: f64, y: f64| 50.0 + 10.0 * (x / 97.0).sin() * (y / 61.0).cos();
    t.inner_faces()
        .map(|f| {
            f.vertices().map(|v| {
                let p = v.position();
                DVec3::new(p.x, p.y, h(p.x, p.y))
            })
        })
        .collect()
}

/// `hidden::zbuffer::render` of `src/hidden/zbuffer.rs` copied without the tracer (and
/// without culling, which these scenes do not ask for).
fn render_untraced(scene: &Scene) -> Frame<DVec3, Stats> {
    let (width, height) = (scene.viewport.width, scene.viewport.height);
    let init = initial_depth(scene.depth);
    let mut frame: Frame<DVec3, Stats> = Frame::new(width, height, scene.background, init);
    for (index, polygon) in scene.polygons.iter().enumerate() {
        let Some(plane) = DepthPlane::from_vertices(&polygon.vertices) else { continue };
        let outline = Outline::new(&polygon.vertices);
        let mut spans = Vec::new();
        for_each_span(&outline, width, height, &mut NoTrace, |s| spans.push(*s));
        for span in &spans {
            let row = span.y as usize * width as usize;
            for (x, z) in plane.incremental(span) {
                let at = row + x as usize;
                let stored = frame.depth[at];
                frame.report.depth_tests += 1;
                if z < stored {
                    frame.report.replacements += 1;
                    frame.depth[at] = z;
                    frame.ids[at] = index as u32;
                    frame.colour[at] = polygon.colours[0];
                }
            }
        }
    }
    frame
}

fn tiny_skia_paths(tris: &[[DVec3; 3]]) -> Vec<tiny_skia::Path> {
    tris.iter()
        .filter_map(|t| {
            let mut pb = tiny_skia::PathBuilder::new();
            pb.move_to(t[0].x as f32, t[0].y as f32);
            pb.line_to(t[1].x as f32, t[1].y as f32);
            pb.line_to(t[2].x as f32, t[2].y as f32);
            pb.close();
            pb.finish()
        })
        .collect()
}

fn bench_scene(c: &mut Criterion, name: &str, tris: &[[DVec3; 3]], reference: bool) {
    let scene = Scene::from_spec(&spec(tris)).expect("a valid scene");
    let options = Options::default();
    let prepared = fast::TiledScene::new(&scene, &options);
    let probe = prepared.render();
    eprintln!(
        "{name}: {} triangles, {} pixels covered ({:.1} per triangle), {} replaced",
        tris.len(),
        probe.report.depth_tests,
        probe.report.depth_tests as f64 / tris.len() as f64,
        probe.report.replacements
    );
    let paths = tiny_skia_paths(tris);
    let mut g = c.benchmark_group(name);
    g.sample_size(10);
    g.throughput(Throughput::Elements(tris.len() as u64));
    let mut frame = prepared.render();
    let mut frame8: Frame<Rgba8, Stats> = Frame::new(0, 0, [0; 4], 0.0);
    // What `chiaro render --method zbuffer -o OUT.png` runs: the library's pipeline asked for
    // the RGBA8 image alone (preparation and the frame's buffers included), on 1 and 2 threads.
    let image =
        Request { outputs: Outputs { image: true, ..Outputs::default() }, ..Request::new(Method::ZBuffer) };
    for threads in [1, 2] {
        let request = Request { threads, ..image };
        g.bench_function(format!("render/{threads} thread(s)"), |b| {
            b.iter(|| render::render(black_box(&scene), &request, &mut NoTrace).counts.visible)
        });
    }
    let colour = Request { outputs: Outputs { colour: true, ..Outputs::default() }, ..image };
    g.bench_function("render/1 thread, f64 colour", |b| {
        b.iter(|| render::render(black_box(&scene), &colour, &mut NoTrace).counts.visible)
    });
    // The fast path's parts, beneath the pipeline.
    g.bench_function("fast/1 thread", |b| {
        b.iter(|| {
            fast::TiledScene::new(black_box(&scene), &options).render_into(&mut frame8);
            black_box(frame8.ids[0])
        })
    });
    g.bench_function("fast/1 thread, baseline vectors", |b| {
        b.iter(|| {
            fast::TiledScene::new(black_box(&scene), &options)
                .with_vectors(fast::Vectors::Baseline)
                .render_into(&mut frame8);
            black_box(frame8.ids[0])
        })
    });
    g.bench_function("fast/1 thread, prepared", |b| {
        b.iter(|| {
            prepared.render_into(&mut frame8);
            black_box(frame8.ids[0])
        })
    });
    g.bench_function("fast/1 thread, prepared, f64 colour", |b| {
        b.iter(|| {
            prepared.render_into(&mut frame);
            black_box(frame.ids[0])
        })
    });
    let baseline = prepared.clone().with_vectors(fast::Vectors::Baseline);
    g.bench_function("fast/1 thread, prepared, baseline vectors", |b| {
        b.iter(|| {
            baseline.render_into(&mut frame8);
            black_box(frame8.ids[0])
        })
    });
    g.bench_function("fast/2 bands, prepared", |b| {
        b.iter(|| {
            prepared.render_bands_into(2, &mut frame8);
            black_box(frame8.ids[0])
        })
    });
    let mut pixmap = tiny_skia::Pixmap::new(W, H).unwrap();
    let mut paint = tiny_skia::Paint { anti_alias: false, ..Default::default() };
    g.bench_function("tiny-skia fill", |b| {
        b.iter(|| {
            pixmap.fill(tiny_skia::Color::BLACK);
            for (i, p) in paths.iter().enumerate() {
                paint.set_color_rgba8((i % 251) as u8, 128, 64, 255);
                pixmap.fill_path(
                    p,
                    &paint,
                    tiny_skia::FillRule::Winding,
                    tiny_skia::Transform::identity(),
                    None,
                );
            }
            black_box(pixmap.data()[0])
        })
    });
    if reference {
        assert_eq!(render(&scene, &options, &mut OwnColour, &mut NoTrace).ids, render_untraced(&scene).ids);
        g.bench_function("reference NoTrace", |b| {
            b.iter(|| black_box(render(black_box(&scene), &options, &mut OwnColour, &mut NoTrace).ids[0]))
        });
        g.bench_function("reference untraced copy", |b| {
            b.iter(|| black_box(render_untraced(black_box(&scene)).ids[0]))
        });
    }
    g.finish();
}

fn zbuffer(c: &mut Criterion) {
    let small = triangles(100_000, 50.0, 0x9e3779b97f4a7c15);
    // Loading: the 100 000-triangle scene as RON text, parsed and validated.
    let text = ron_text(&small);
    let start = Instant::now();
    let loaded = Scene::from_ron(&text, std::path::Path::new("small.ron")).unwrap();
    eprintln!(
        "loading 100 000 triangles from RON ({:.1} MB): {:.3} s",
        text.len() as f64 / 1e6,
        start.elapsed().as_secs_f64()
    );
    black_box(loaded);
    // The fixed cost of a frame: clearing the depths and ids of 1920 × 1080 pixels and
    // looking up their colours (8 + 4 bytes, and 4 for RGBA8 or 24 for f64 RGB), with one tiny
    // triangle.
    let tiny = Scene::from_spec(&spec(&[[
        DVec3::new(1.0, 1.0, 1.0),
        DVec3::new(3.0, 1.0, 1.0),
        DVec3::new(1.0, 3.0, 1.0),
    ]]))
    .expect("a valid scene");
    let prepared = fast::TiledScene::new(&tiny, &Options::default());
    let mut frame = prepared.render();
    let mut frame8: Frame<Rgba8, Stats> = Frame::new(0, 0, [0; 4], 0.0);
    c.bench_function("frame only, RGBA8", |b| {
        b.iter(|| {
            prepared.render_into(&mut frame8);
            black_box(frame8.ids[0])
        })
    });
    c.bench_function("frame only, f64 colour", |b| {
        b.iter(|| {
            prepared.render_into(&mut frame);
            black_box(frame.ids[0])
        })
    });
    bench_scene(c, "small 100k", &small, true);
    bench_scene(c, "large 1k", &triangles(1_000, 100_000.0, 0x2545f4914f6cdd1d), false);
    bench_scene(c, "terrain 40k", &terrain(20_000, 0x5851f42d4c957f2d), false);
}

criterion_group!(benches, zbuffer);
criterion_main!(benches);
