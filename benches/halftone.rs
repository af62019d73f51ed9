//! Halftoning speed, every method side by side on the same 256×256 photo-like test image, and
//! the cost of the tracer when it is off: Bayer 4×4 with `NoTrace` against an untraced copy
//! of its inner loop (the ratio should be 1). Accuracy is measured by `chiaro halftone --compare`.
//!
//! Run: `cargo bench --bench halftone -- --warm-up-time 1 --measurement-time 3`.

use std::hint::black_box;

use chiaro::lab::test_images;
use chiaro::shade::dither::BayerSize;
use chiaro::shade::{BilevelImage, BilevelMethod, GreyImage, Layout};
use chiaro::trace::NoTrace;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};

/// Bayer 4×4 written without a tracer (the same entry lookup and comparison): the loop
/// `dither` must compile to with `NoTrace`.
fn bayer4_untraced(image: &GreyImage) -> BilevelImage {
    let size = black_box(BayerSize::Four);
    let n2 = (size.n() * size.n()) as f64;
    let mut out = BilevelImage::off(image.width(), image.height());
    for y in 0..image.height() {
        for x in 0..image.width() {
            let on = image.get(x, y) * n2 > size.entry(x, y) as f64 + 0.5;
            out.set(x, y, on);
        }
    }
    out
}

fn methods(c: &mut Criterion) {
    let image = test_images::photo_like(256, 256);
    let mut group = c.benchmark_group("halftone-256");
    group.throughput(Throughput::Elements((image.width() * image.height()) as u64));
    for method in BilevelMethod::ALL {
        group.bench_function(method.name(), |b| {
            b.iter(|| method.apply(black_box(&image), Layout::Grow, &mut NoTrace))
        });
    }
    group.bench_function("bayer4-untraced-copy", |b| b.iter(|| bayer4_untraced(black_box(&image))));
    group.finish();
}

criterion_group!(benches, methods);
criterion_main!(benches);
