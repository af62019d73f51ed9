//! `chiaro halftone INPUT --method M -o OUTPUT.png [--same-size]`: turn an image into a
//! bilevel one with the notes' pixel patterns, Bayer dither or Floyd–Steinberg error
//! diffusion; `chiaro halftone --compare` measures every method side by side on the
//! program's own test images (accuracy and Mpixels/s), the table of BENCHMARKS.md.
//!
//! The input is read with the `image` crate (PNG or GIF), turned to grey by its luma
//! (Rec. 709 weights on the stored values, no gamma linearisation: the notes treat the stored
//! intensity as the intensity), intensity = luma / 255. Its size is checked from the header,
//! before any pixel is decoded: at most [`MAX_PIXELS`] pixels and [`MAX_SIDE`] per side.
//! The output is an 8-bit grey PNG, on = 255 and off = 0, written all or nothing
//! (`crate::output`).

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use chiaro::lab::halftone_quality::{Accuracy, accuracy};
use chiaro::lab::test_images;
use chiaro::shade::{BilevelImage, BilevelMethod, GreyImage, Layout};
use chiaro::trace::NoTrace;
use image::ImageDecoder;

use crate::output::{self, Format, Plan};

/// The largest input accepted, in pixels (2048 × 2048): a 3×3 halftone of it is 37.7 Mpixels.
pub const MAX_PIXELS: u64 = 2048 * 2048;
/// The longest side accepted, in pixels.
pub const MAX_SIDE: u32 = 16384;
/// The σ of the Gaussian blur of the perceptual error, in output pixels.
pub const SIGMA: f64 = 2.0;

/// Arguments of `chiaro halftone`.
#[derive(clap::Args)]
pub struct HalftoneArgs {
    /// The image to halftone: PNG or GIF, at most 2048×2048 (4 194 304) pixels and 16384 per
    /// side; colour is turned to grey by its luma.
    pub input: Option<PathBuf>,
    /// 2x2 | 3x3 (the notes' patterns), bayer2 | bayer4 | bayer8, floyd-steinberg.
    #[arg(long)]
    pub method: Option<String>,
    /// The PNG to write.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Lay the patterns cell by cell over an image of the same size, each cell showing the
    /// mean of its n×n pixels (default for 2x2 and 3x3: one cell per input pixel, so the image
    /// grows 2× or 3×). Patterns only: the dither methods always keep the size, and
    /// `--same-size` with one of them is a usage error (exit 2).
    #[arg(long)]
    pub same_size: bool,
    /// Instead: measure every method on the test images (ramp, sphere, photo-like) and print
    /// the table (accuracy and Mpixels/s).
    #[arg(long, conflicts_with_all = ["input", "method", "output", "same_size"])]
    pub compare: bool,
    /// With --compare: the side of the square test images.
    #[arg(long, default_value_t = 256, requires = "compare")]
    pub size: usize,
    /// With --compare: timed runs per method and image (the median is reported), 1 to 10 000.
    #[arg(long, default_value_t = 5, requires = "compare", value_parser = clap::value_parser!(u32).range(1..=10_000))]
    pub repeat: u32,
    /// With --compare: one JSON object on stdout instead of the table.
    #[arg(long, requires = "compare")]
    pub json: bool,
}

/// Runs `chiaro halftone`.
pub fn run(args: HalftoneArgs) -> Result<ExitCode> {
    if args.compare {
        return print_comparison(args.size, args.repeat as usize, args.json);
    }
    let Some(input) = args.input.as_deref() else {
        bail!("INPUT: give the image to halftone (or --compare)")
    };
    let Some(name) = args.method.as_deref() else {
        bail!("--method: give one of 2x2, 3x3, bayer2, bayer4, bayer8, floyd-steinberg")
    };
    let method: BilevelMethod = name.parse().context("--method")?;
    let layout = layout(method, args.same_size)?;
    let Some(out_path) = args.output.as_deref() else { bail!("-o/--output: give the PNG to write") };
    let mut plan = Plan::new(&[input]);
    let mut png = plan.file("-o", out_path, Format::PNG)?;
    let grey = read_grey(input)?;
    let bilevel = method.apply(&grey, layout, &mut NoTrace);
    output::encode_png(&mut png, &bilevel_grey8(&bilevel)?)?;
    plan.commit(vec![png.finish()?])?;
    Ok(ExitCode::SUCCESS)
}

/// The layout `--same-size` asks for: the patterns grow the image unless it is given, and it
/// is a usage error with a dither method, which always keeps the size.
pub fn layout(method: BilevelMethod, same_size: bool) -> Result<Layout> {
    if same_size && method.scale(Layout::Grow) == 1 {
        bail!(
            "--same-size: applies to the patterns 2x2 and 3x3 only; {method} always keeps the \
             image's size"
        );
    }
    Ok(if same_size { Layout::SameSize } else { Layout::Grow })
}

/// Reads an image file as grey intensities (through the one input reader: a regular file of
/// bounded size), checking its size from the header first.
pub fn read_grey(path: &Path) -> Result<GreyImage> {
    let shown = path.display();
    let bytes = chiaro::ron_io::read_input(path)?;
    let not_an_image = |e: image::ImageError| {
        anyhow::anyhow!("{shown}: not an image chiaro can read (PNG or GIF): {}", image_error(&e))
    };
    let reader = image::ImageReader::new(std::io::Cursor::new(bytes))
        .with_guessed_format()
        .with_context(|| format!("{shown}: cannot read"))?;
    let decoder = reader.into_decoder().map_err(not_an_image)?;
    let (w, h) = decoder.dimensions();
    let pixels = u64::from(w) * u64::from(h);
    if w > MAX_SIDE || h > MAX_SIDE || pixels > MAX_PIXELS {
        bail!(
            "{shown}: the image is {w}×{h} = {pixels} pixels, over the limit of {MAX_PIXELS} pixels \
             (2048×2048) and {MAX_SIDE} per side"
        );
    }
    let image = image::DynamicImage::from_decoder(decoder).map_err(not_an_image)?;
    grey_of(&image).with_context(|| format!("{shown}: not a grey image"))
}

/// An image decoder's error as one readable line: the `image` crate's messages for PNG and GIF
/// print the decoder's internal state (`Format error decoding Png: CorruptFlateStream
/// { err: .. }`, `FormatErrors { .. }`), so only the kind of problem is kept.
fn image_error(e: &image::ImageError) -> String {
    use image::ImageError as E;
    match e {
        E::Unsupported(_) => "the format is not PNG or GIF".to_owned(),
        E::Limits(_) => "the image is larger than the decoder allows".to_owned(),
        E::IoError(e) if e.kind() == std::io::ErrorKind::UnexpectedEof => {
            "the file ends early (truncated)".to_owned()
        }
        E::IoError(e) => e.to_string(),
        E::Decoding(_) | E::Parameter(_) | E::Encoding(_) => {
            let m = e.to_string();
            let readable = m.split(['{', '(']).next().unwrap_or(&m).trim().trim_end_matches(':');
            if readable.is_empty() {
                "the image data is damaged".to_owned()
            } else {
                format!("{readable} (the image data is damaged)")
            }
        }
    }
}

/// An image as grey intensities, luma / 255.
pub fn grey_of(image: &image::DynamicImage) -> Result<GreyImage> {
    let luma = image.to_luma8();
    let values = luma.as_raw().iter().map(|&v| f64::from(v) / 255.0).collect();
    Ok(GreyImage::new(luma.width() as usize, luma.height() as usize, values)?)
}

/// A bilevel image as 8-bit grey pixels, on = 255 and off = 0.
pub fn bilevel_grey8(image: &BilevelImage) -> Result<image::GrayImage> {
    let data = image.pixels().iter().map(|&on| if on { 255 } else { 0 }).collect();
    image::GrayImage::from_raw(image.width() as u32, image.height() as u32, data)
        .context("an image buffer of the right size")
}

/// One row of the comparison: one method on one test image.
#[derive(Debug, Clone, serde::Serialize)]
pub struct ComparisonRow {
    /// The test image: `ramp`, `sphere` or `photo-like`.
    pub image: &'static str,
    /// The method's command-line name.
    pub method: &'static str,
    /// The output's size.
    pub output_width: usize,
    /// The output's size.
    pub output_height: usize,
    /// Mean kept, per cell and overall, and the perceptual error (σ = [`SIGMA`]).
    pub accuracy: Accuracy,
    /// Input pixels per second, in millions (median of the timed runs, tracing off).
    pub mpixels_per_s: f64,
}

/// Measures every method on the three test images of side `size`, each timed `repeat` times
/// (median), untraced: the data of the halftone chart and of BENCHMARKS.md. The patterns are
/// measured in their default layout (the image grows n×).
pub fn compare(size: usize, repeat: usize) -> Vec<ComparisonRow> {
    let size = size.max(1);
    let images: [(&'static str, GreyImage); 3] = [
        ("ramp", test_images::ramp(size, size)),
        ("sphere", test_images::lambert_sphere(size, size)),
        ("photo-like", test_images::photo_like(size, size)),
    ];
    let mut rows = Vec::new();
    for (name, grey) in &images {
        for method in BilevelMethod::ALL {
            let mut times = Vec::new();
            let mut out = method.apply(grey, Layout::Grow, &mut NoTrace);
            for _ in 0..repeat.max(1) {
                let start = Instant::now();
                out = method.apply(std::hint::black_box(grey), Layout::Grow, &mut NoTrace);
                times.push(start.elapsed().as_secs_f64());
            }
            times.sort_by(f64::total_cmp);
            let median = times[times.len() / 2].max(1e-12);
            rows.push(ComparisonRow {
                image: name,
                method: method.name(),
                output_width: out.width(),
                output_height: out.height(),
                accuracy: accuracy(grey, &out, method.cell(), SIGMA),
                mpixels_per_s: (grey.width() * grey.height()) as f64 / median / 1e6,
            });
        }
    }
    rows
}

fn print_comparison(size: usize, repeat: usize, json: bool) -> Result<ExitCode> {
    if size == 0 || size > 2048 {
        bail!("--size: {size} is outside 1..=2048");
    }
    let rows = compare(size, repeat);
    if json {
        let value = serde_json::json!({ "size": size, "sigma": SIGMA, "repeat": repeat, "rows": rows });
        println!("{value}");
        return Ok(ExitCode::SUCCESS);
    }
    println!(
        "test images {size}×{size}; perceptual error after a Gaussian blur of σ = {SIGMA} output pixels"
    );
    println!();
    println!(
        "| image | method | output | mean error | cell error max | cell error mean | perceptual error | Mpixels/s |"
    );
    println!("|---|---|---|---:|---:|---:|---:|---:|");
    for r in &rows {
        let a = &r.accuracy;
        println!(
            "| {} | {} | {}×{} | {:.4} | {:.4} | {:.4} | {:.4} | {:.1} |",
            r.image,
            r.method,
            r.output_width,
            r.output_height,
            a.mean_error,
            a.cell_error_max,
            a.cell_error_mean,
            a.perceptual_error,
            r.mpixels_per_s
        );
    }
    Ok(ExitCode::SUCCESS)
}
