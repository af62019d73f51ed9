//! `chiaro chart -o DIR`: speed against accuracy, measured in one run on this machine and drawn
//! (issue 9). Each chart is a PNG with its raw data as CSV beside it (same name), both written
//! all or nothing through [`crate::output`]:
//!
//! - `shading`: RMSE against the exact per-pixel truth versus time per frame, flat, Gouraud and
//!   Phong on the UV sphere at 8 … 1 024 triangles (`chiaro::lab::shade_accuracy`), with the Pareto
//!   front;
//! - `halftone`: perceptual error versus Mpixels/s for every bilevel method (the measurement of
//!   `chiaro halftone --compare`);
//! - `motion`: the integrators' error against the closed form versus time step
//!   (`chiaro::lab::motion_accuracy::error_table`).
//!
//! Times are medians of `--repeat` runs (7 by default: a short run; the criterion benches give
//! steadier figures). Log scales where the values span decades; axis ranges are whole decades
//! around the data.
//!
//! Rejected: one PNG with every chart (a slide shows one lesson at a time); SVG (see `draw`).

use std::collections::HashMap;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use chiaro::lab::motion_accuracy as accuracy;
use chiaro::lab::shade_accuracy::{SphereScene, TESSELLATIONS, compare, shade_mesh, sphere_truth, uv_sphere};
use chiaro::shade::Method;
use clap::Args;
use glam::DVec3;

use crate::draw::Canvas;
use crate::draw::chart::{Axis, Chart};
use crate::draw::frame::{self, LABEL, SMALL, TOP};
use crate::draw::legend::{self, Entry, Swatch};
use crate::draw::palette::{MUTED, Rgb, series};
use crate::draw::place::Bounds;
use crate::draw::text::{Align, Style};
use crate::output::{Format, Pending, Plan, Target, Written};

mod colour;
mod depth;
mod hidden;

/// Arguments of `chiaro chart`.
#[derive(Args, Debug)]
pub struct ChartArgs {
    /// The folder to write the charts into (created if missing): NAME.png and NAME.csv each.
    #[arg(short = 'o', long = "output")]
    pub output: PathBuf,
    /// Timed runs per measurement (the median is drawn).
    #[arg(long, default_value_t = 7)]
    pub repeat: usize,
    /// The largest hidden-surface scene, in cubes of 12 triangles (the sizes are the powers of
    /// two up to it; at most 1024).
    #[arg(long, default_value_t = 256)]
    pub cubes: usize,
    /// The threads the z-buffer's fast path may use (default: the machine's cores).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=256))]
    pub threads: Option<u32>,
}

/// The charts `chiaro chart` writes, in order, with their CSV headers.
pub const CHARTS: [(&str, &str); 8] = [
    ("shading", "method,triangles,rmse,max_error,pixels,ms_per_frame,pareto"),
    ("teapot", crate::figs::teapot::HEADER),
    ("hidden", hidden::HEADER),
    ("hidden-accuracy", hidden::HEADER),
    ("depth", depth::HEADER),
    ("halftone", "image,method,output_width,output_height,perceptual_error,mean_error,mpixels_per_s"),
    ("motion", "problem,integrator,h,steps,evaluations,error,drift"),
    ("colour", colour::HEADER),
];

/// Runs `chiaro chart`.
pub fn run(args: ChartArgs) -> Result<ExitCode> {
    if args.repeat == 0 || args.repeat > 1000 {
        bail!("--repeat: {} is outside 1..=1000", args.repeat);
    }
    if args.cubes == 0 || args.cubes > 1024 {
        bail!("--cubes: {} is outside 1..=1024", args.cubes);
    }
    let dir = &args.output;
    // Every file checked before measuring; all renamed into place at the end, or none.
    let mut plan = Plan::new(&[]);
    plan.folder("-o", dir)?;
    let mut out = Charts { targets: HashMap::new(), written: Vec::new() };
    for (name, _) in CHARTS {
        let png = plan.check("-o", &dir.join(format!("{name}.png")), Format::PNG)?;
        let csv = plan.check("-o", &dir.join(format!("{name}.csv")), Format::CSV)?;
        out.targets.insert(name, (png, csv));
    }
    let repeat = args.repeat;
    let (c, csv) = shading(repeat);
    out.write("shading", &c, &csv)?;
    let (c, csv) = teapot(repeat);
    out.write("teapot", &c, &csv)?;
    let threads = args.threads.map_or_else(crate::render::default_threads, |n| n as usize);
    let points = hidden::measure(repeat, args.cubes, threads)?;
    let csv = hidden::csv(&points);
    out.write("hidden", &hidden::time_chart(&points, repeat), &csv)?;
    out.write("hidden-accuracy", &hidden::accuracy_chart(&points, repeat), &csv)?;
    let (c, csv) = depth::chart()?;
    out.write("depth", &c, &csv)?;
    let (c, csv) = halftone(repeat);
    out.write("halftone", &c, &csv)?;
    let (c, csv) = motion();
    out.write("motion", &c, &csv)?;
    let (c, csv) = colour::chart(repeat);
    out.write("colour", &c, &csv)?;
    plan.commit(out.written)?;
    for (name, _) in CHARTS {
        println!("{}", dir.join(format!("{name}.png")).display());
    }
    Ok(ExitCode::SUCCESS)
}

/// The charts' checked targets (PNG and CSV by name) and the files written so far.
struct Charts {
    targets: HashMap<&'static str, (Target, Target)>,
    written: Vec<Written>,
}

impl Charts {
    /// Writes one chart's CSV and PNG to their temporaries.
    fn write(&mut self, name: &str, canvas: &Canvas, csv: &str) -> Result<()> {
        let (png, csv_target) = self.targets.remove(name).context("a chart of CHARTS")?;
        self.written.push(Pending::create(csv_target)?.bytes(csv.as_bytes())?);
        self.written.push(Pending::create(png)?.bytes(&canvas.png()?)?);
        Ok(())
    }
}

/// The median of `repeat` timings of `f`, in seconds (never 0).
pub(crate) fn median_secs(repeat: usize, f: impl FnMut()) -> f64 {
    median_secs_within(repeat, f64::INFINITY, f)
}

/// The median of up to `repeat` timings of `f`, in seconds (never 0), stopping early once the
/// runs have taken `budget` seconds in all (at least one run).
fn median_secs_within(repeat: usize, budget: f64, mut f: impl FnMut()) -> f64 {
    let mut times = Vec::new();
    let mut total = 0.0;
    while times.len() < repeat.max(1) && (times.is_empty() || total < budget) {
        let start = Instant::now();
        f();
        let t = start.elapsed().as_secs_f64();
        total += t;
        times.push(t);
    }
    times.sort_by(f64::total_cmp);
    times[times.len() / 2].max(1e-12)
}

/// A log axis from the decade at or below the smallest positive value to the decade at or above
/// the largest; (1, 10) when there is none.
pub(crate) fn decades(values: impl IntoIterator<Item = f64>, title: &str) -> Axis {
    let (lo, hi) = values
        .into_iter()
        .filter(|v| v.is_finite() && *v > 0.0)
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if hi <= 0.0 {
        return Axis::log(1.0, 10.0, title);
    }
    let (a, mut b) = (lo.log10().floor(), hi.log10().ceil());
    if b <= a {
        b = a + 1.0;
    }
    Axis::log(10f64.powf(a), 10f64.powf(b), title)
}

/// A blank chart canvas with its title, the notes' section, and a one-line footnote.
fn canvas(title: &str, section: &str, footnote: &str) -> Canvas {
    let mut c = Canvas::new(1600, 1000);
    frame::title(&mut c, title, section);
    c.text(footnote, 800.0, 985.0, Align::Centre, Style::new(SMALL * 0.85, MUTED));
    c
}

/// The plot area every chart uses.
fn area(x: Axis, y: Axis) -> Chart {
    Chart { left: 190.0, top: TOP + 70.0, width: 1330.0, height: 610.0, x, y }
}

/// A small label beside a point.
fn point_label(c: &mut Canvas, chart: &Chart, (x, y): (f64, f64), text: &str, colour: Rgb) {
    if let Some(at) = chart.map(x, y) {
        // Beside the point, inside the plot area and clear of the labels before it.
        let area = Bounds::new(chart.left, chart.top, chart.left + chart.width, chart.top + chart.height);
        c.label_near(text, at, Style::new(SMALL * 0.8, colour), &area);
    }
}

/// A legend at a fraction (`fx`, `fy`) of the plot area (0, 0 top-left), where the data leave room.
pub(crate) fn legend_at(c: &mut Canvas, chart: &Chart, entries: &[Entry], fx: f32, fy: f32) {
    let (x, y) = legend_origin(chart, legend::measure(entries, LEGEND), (fx, fy));
    legend::draw(c, entries, x, y, LEGEND);
}

/// The legends' text size.
const LEGEND: f32 = LABEL * 0.9;

/// The top-left corner of a legend `w` × `h` at a fraction (`fx`, `fy`) of the plot area.
fn legend_origin(chart: &Chart, (w, h): (f32, f32), (fx, fy): (f32, f32)) -> (f32, f32) {
    (chart.left + 16.0 + fx * (chart.width - w - 32.0), chart.top + 16.0 + fy * (chart.height - h - 32.0))
}

/// The legend at the corner or edge of the plot area where it hides the least of `lines`
/// (each a polyline in data coordinates, sampled every few pixels), the top right first.
pub(crate) fn legend_clear(c: &mut Canvas, chart: &Chart, entries: &[Entry], lines: &[Vec<(f64, f64)>]) {
    let (w, h) = legend::measure(entries, LEGEND);
    let mut samples = Vec::new();
    for line in lines {
        let pts: Vec<(f32, f32)> = line.iter().filter_map(|&(x, y)| chart.map(x, y)).collect();
        samples.extend(pts.first().copied());
        for pair in pts.windows(2) {
            let ((x0, y0), (x1, y1)) = (pair[0], pair[1]);
            let n = ((x1 - x0).hypot(y1 - y0) / 4.0).ceil().max(1.0) as usize;
            samples.extend((1..=n).map(|k| {
                let t = k as f32 / n as f32;
                (x0 + t * (x1 - x0), y0 + t * (y1 - y0))
            }));
        }
    }
    let places =
        [(1.0, 0.0), (0.0, 0.0), (1.0, 1.0), (0.0, 1.0), (0.5, 0.0), (1.0, 0.5), (0.5, 1.0), (0.0, 0.5)];
    let hidden = |&place: &(f32, f32)| {
        let (x, y) = legend_origin(chart, (w, h), place);
        samples
            .iter()
            .filter(|&&(px, py)| px >= x - 8.0 && px <= x + w + 8.0 && py >= y - 8.0 && py <= y + h + 8.0)
            .count()
    };
    let best = places.iter().min_by_key(|p| hidden(p)).copied().unwrap_or((1.0, 0.0));
    legend_at(c, chart, entries, best.0, best.1);
}

// ---------------------------------------------------------------------------------------------
// Shading

struct ShadingPoint {
    method: &'static str,
    triangles: usize,
    rmse: f64,
    max: f64,
    pixels: usize,
    ms: f64,
}

/// Shading: every method at every tessellation of the accuracy study, timed.
fn shading(repeat: usize) -> (Canvas, String) {
    let scene = SphereScene::default();
    let truth = sphere_truth(&scene);
    let centre = DVec3::new(scene.size as f64 / 2.0, scene.size as f64 / 2.0, 0.0);
    let methods = [(Method::Flat, "flat"), (Method::Gouraud, "gouraud"), (Method::Phong, "phong")];
    let mut points = Vec::new();
    for (slices, rings) in TESSELLATIONS {
        let mesh = uv_sphere(centre, scene.radius, slices, rings);
        for (method, name) in methods {
            let image = shade_mesh(&scene, &mesh, method, true);
            let (rmse, max, pixels) = compare(&image, &truth);
            let secs = median_secs(repeat, || {
                std::hint::black_box(shade_mesh(std::hint::black_box(&scene), &mesh, method, true));
            });
            points.push(ShadingPoint {
                method: name,
                triangles: mesh.triangles.len(),
                rmse,
                max,
                pixels,
                ms: secs * 1e3,
            });
        }
    }
    // The Pareto front: no other point is both faster and more accurate.
    let pareto: Vec<bool> = points
        .iter()
        .map(|p| !points.iter().any(|q| q.ms <= p.ms && q.rmse <= p.rmse && (q.ms < p.ms || q.rmse < p.rmse)))
        .collect();
    let mut csv = format!("{}\n", CHARTS[0].1);
    for (p, front) in points.iter().zip(&pareto) {
        csv.push_str(&format!(
            "{},{},{:e},{:e},{},{:e},{}\n",
            p.method, p.triangles, p.rmse, p.max, p.pixels, p.ms, front
        ));
    }

    let mut c = canvas(
        "Shading: error against time per frame",
        "Gouraud shading; Phong Shading",
        &format!(
            "{s}×{s} sphere, one directional light with a highlight; truth = the model at every pixel centre; \
             labels = triangles; median of {repeat} runs",
            s = scene.size
        ),
    );
    let chart = area(
        decades(points.iter().map(|p| p.ms), "time per frame (ms, log)"),
        decades(points.iter().map(|p| p.rmse), "RMSE against the exact per-pixel truth (intensity, log)"),
    );
    chart.axes(&mut c);
    let mut front: Vec<(f64, f64)> =
        points.iter().zip(&pareto).filter(|(_, f)| **f).map(|(p, _)| (p.ms, p.rmse)).collect();
    front.sort_by(|a, b| a.0.total_cmp(&b.0));
    chart.line(&mut c, &front, MUTED, 10.0, Some(4.0));
    let mut entries = Vec::new();
    for (k, (_, name)) in methods.iter().enumerate() {
        let pts: Vec<(f64, f64)> =
            points.iter().filter(|p| p.method == *name).map(|p| (p.ms, p.rmse)).collect();
        chart.line(&mut c, &pts, series(k), 3.5, None);
        chart.markers(&mut c, &pts, series(k), 7.0);
        for p in points.iter().filter(|p| p.method == *name && (p.triangles == 8 || p.triangles == 1024)) {
            point_label(&mut c, &chart, (p.ms, p.rmse), &p.triangles.to_string(), series(k));
        }
        entries.push(Entry::new(series(k), Swatch::Line, ["flat", "Gouraud", "Phong"][k]));
    }
    entries.push(Entry::new(MUTED, Swatch::Dashed, "Pareto front"));
    chart.legend(&mut c, &entries);
    (c, csv)
}

/// The teapot: each shading method's error and time against its triangles (the deck's chart,
/// measured with `--repeat` runs).
fn teapot(repeat: usize) -> (Canvas, String) {
    use crate::figs::teapot;
    let points = teapot::measure(&chiaro::lab::teapot_shading::TeapotScene::default(), repeat);
    let mut c = Canvas::new(1600, 1000);
    frame::title(
        &mut c,
        "The teapot: shading error and time against triangles",
        "Gouraud shading; Phong Shading",
    );
    teapot::chart(&mut c, &points, repeat);
    (c, teapot::csv(&points))
}

// ---------------------------------------------------------------------------------------------
// Halftoning

/// Halftoning: `chiaro halftone --compare`'s measurement, one point per method (the mean over
/// the three test images), every row in the CSV.
fn halftone(repeat: usize) -> (Canvas, String) {
    let size = 128;
    let rows = crate::halftone::compare(size, repeat);
    let mut csv = format!("{}\n", CHARTS[5].1);
    for r in &rows {
        csv.push_str(&format!(
            "{},{},{},{},{:e},{:e},{:e}\n",
            r.image,
            r.method,
            r.output_width,
            r.output_height,
            r.accuracy.perceptual_error,
            r.accuracy.mean_error,
            r.mpixels_per_s
        ));
    }
    let mut methods: Vec<&str> = Vec::new();
    for r in &rows {
        if !methods.contains(&r.method) {
            methods.push(r.method);
        }
    }
    let means: Vec<(&str, f64, f64)> = methods
        .iter()
        .map(|m| {
            let of: Vec<_> = rows.iter().filter(|r| r.method == *m).collect();
            let n = of.len().max(1) as f64;
            let speed = of.iter().map(|r| r.mpixels_per_s).sum::<f64>() / n;
            let err = of.iter().map(|r| r.accuracy.perceptual_error).sum::<f64>() / n;
            (*m, speed, err)
        })
        .collect();

    let mut c = canvas(
        "Halftoning: perceptual error against speed",
        "Halftoning; Dithering; Error diffusion",
        &format!(
            "{size}×{size} ramp, sphere and photo-like images (mean of the three); perceptual error = |blurred output − input| \
             after a Gaussian blur; median of {repeat} runs"
        ),
    );
    let max_err = means.iter().map(|m| m.2).fold(0.0, f64::max);
    let chart = area(
        decades(means.iter().map(|m| m.1), "input Mpixels per second (log)"),
        Axis::linear(0.0, (max_err * 1.2).max(1e-3), "perceptual error (mean over the test images)"),
    );
    chart.axes(&mut c);
    let mut entries = Vec::new();
    let mut dots = Vec::new();
    for (k, (name, speed, err)) in means.iter().enumerate() {
        let label = chiaro::shade::BilevelMethod::ALL
            .iter()
            .find(|m| m.name() == *name)
            .map_or(*name, |m| crate::figs::halftone::ramp::method_label(*m));
        chart.markers(&mut c, &[(*speed, *err)], series(k), 11.0);
        point_label(&mut c, &chart, (*speed, *err), label, series(k));
        entries.push(Entry::new(series(k), Swatch::Dot, label));
        dots.push(vec![(*speed, *err)]);
    }
    legend_clear(&mut c, &chart, &entries, &dots);
    (c, csv)
}

// ---------------------------------------------------------------------------------------------
// Motion

/// The integrators' error at the end time against the closed form, versus the time step.
fn motion() -> (Canvas, String) {
    let table = accuracy::error_table();
    let csv = accuracy::csv(&table);
    let mut c = canvas(
        "Motion: integration error against time step",
        "Physically based motion",
        &format!(
            "error = |x(end) − closed form|; errors under {:e} (round-off) are drawn at that floor; slope = fitted order",
            accuracy::FLOOR
        ),
    );
    let floor = accuracy::FLOOR;
    let chart = area(
        decades(table.iter().flat_map(|s| s.points.iter().map(|p| p.h)), "time step h (s, log)"),
        decades(
            table.iter().flat_map(|s| s.points.iter().map(|p| p.error.max(floor))),
            "error at the end time against the closed form (m, log)",
        ),
    );
    chart.axes(&mut c);
    let mut entries = Vec::new();
    let mut lines = Vec::new();
    for (k, s) in table.iter().enumerate() {
        let pts: Vec<(f64, f64)> = s.points.iter().map(|p| (p.h, p.error.max(floor))).collect();
        let dash = (s.integrator == chiaro::motion::physical::Integrator::Rk4).then_some(12.0);
        chart.line(&mut c, &pts, series(k), 3.5, dash);
        chart.markers(&mut c, &pts, series(k), 7.0);
        let order = s.order.map_or("exact to round-off".to_string(), |o| format!("order {o:.2}"));
        let swatch = if dash.is_some() { Swatch::Dashed } else { Swatch::Line };
        let integrator = match s.integrator {
            chiaro::motion::physical::Integrator::SemiImplicitEuler => "semi-implicit Euler",
            chiaro::motion::physical::Integrator::Rk4 => "Runge–Kutta 4",
        };
        entries.push(Entry::new(series(k), swatch, format!("{}, {integrator}: {order}", s.problem)));
        lines.push(pts);
    }
    legend_clear(&mut c, &chart, &entries, &lines);
    (c, csv)
}
