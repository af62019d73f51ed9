//! The path `chiaro render SCENE --method zbuffer -o OUT.png` runs, step by step, on the
//! z-buffer's two 1920×1080 scenes (100 000 small triangles, 1 000 large ones): loading the
//! RON text (parsing and validation), the render through `chiaro::render` asking for the RGBA8
//! image only (what the command asks for when only a PNG is written) on one thread and on two,
//! and encoding the PNG with the command's settings (`fast, Paeth`) beside the others measured
//! (each file's size printed once). `scripts/time-render.py` times the
//! command itself against llvmpipe.
//!
//! `cargo bench --bench command -- --warm-up-time 1 --measurement-time 3`

#[allow(dead_code)] // the xorshift64* generator is the other benches'
mod common;

use std::hint::black_box;

use chiaro::render::{self, Method, Outputs, Request};
use chiaro::scene::Scene;
use chiaro::trace::NoTrace;
use common::triangles::{ron_text, triangles};
use criterion::{Criterion, criterion_group, criterion_main};

/// The PNG settings measured: the commands' one encoder (`tools/src/output.rs`'s `write_png`)
/// uses the first; `fast, adaptive` is the `image` crate's default, which `chiaro render` used
/// before, and `balanced` (zlib's default level) tiny-skia's, which the figures used.
const SETTINGS: [(&str, png::Compression, Option<png::Filter>); 5] = [
    ("fast, Paeth", png::Compression::Fast, Some(png::Filter::Paeth)),
    ("fast, adaptive", png::Compression::Fast, None),
    ("fastest, Up", png::Compression::Fastest, None),
    ("balanced, adaptive", png::Compression::Balanced, None),
    ("high, adaptive", png::Compression::High, None),
];

/// The PNG of an RGBA8 image as 8-bit RGB, with a compression and (when given) a filter in
/// place of the compression's own.
fn encode(
    width: u32,
    height: u32,
    image: &[[u8; 4]],
    compression: png::Compression,
    filter: Option<png::Filter>,
) -> Vec<u8> {
    let rgb: Vec<u8> = image.iter().flat_map(|&[r, g, b, _]| [r, g, b]).collect();
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(compression);
    if let Some(f) = filter {
        encoder.set_filter(f);
    }
    let mut writer = encoder.write_header().unwrap();
    writer.write_image_data(&rgb).unwrap();
    writer.finish().unwrap();
    bytes
}

fn command(c: &mut Criterion) {
    let scenes = [
        ("small 100k", triangles(100_000, 50.0, 0x9e3779b97f4a7c15)),
        ("large 1k", triangles(1_000, 100_000.0, 0x2545f4914f6cdd1d)),
    ];
    let path = std::path::Path::new("scene.ron");
    for (name, tris) in &scenes {
        let text = ron_text(tris);
        let mut g = c.benchmark_group(format!("command/{name}"));
        g.sample_size(10);
        g.bench_function("load", |b| {
            b.iter(|| Scene::from_ron(black_box(&text), path).unwrap().polygons.len())
        });
        let scene = Scene::from_ron(&text, path).unwrap();
        let request = Request {
            outputs: Outputs { image: true, ..Outputs::default() },
            ..Request::new(Method::ZBuffer)
        };
        for threads in [1, 2] {
            let request = Request { threads, ..request };
            g.bench_function(format!("render, {threads} thread(s)"), |b| {
                b.iter(|| render::render(black_box(&scene), &request, &mut NoTrace).counts.visible)
            });
        }
        let answer = render::render(&scene, &request, &mut NoTrace);
        let image = answer.image.unwrap();
        for (setting, compression, filter) in SETTINGS {
            let size = encode(answer.width, answer.height, &image, compression, filter).len();
            eprintln!("{name}: PNG {setting}: {size} bytes");
            g.bench_function(format!("encode, {setting}"), |b| {
                b.iter(|| encode(answer.width, answer.height, black_box(&image), compression, filter).len())
            });
        }
        g.finish();
    }
}

criterion_group!(benches, command);
criterion_main!(benches);
