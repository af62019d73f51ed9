//! The hidden-surface charts: time against scene size for each method, and correctness (the
//! fraction of pixels equal to a 4×4-supersampled z-buffer reference) against time, on the
//! random-cube scenes of [`chiaro::lab::hidden_accuracy`].

use anyhow::Result;
use chiaro::lab::hidden_accuracy::{
    CubeScene, Differences, agreement, back_faces_alone, back_faces_alone_fast, differences, reference_ids,
};
use chiaro::render::{self, Path, Report, Request};
use chiaro::trace::NoTrace;

use super::{area, canvas, decades, legend_at, legend_clear, median_secs_within, point_label};
use crate::draw::Canvas;
use crate::draw::frame::SMALL;
use crate::draw::legend::{Entry, Swatch};
use crate::draw::palette::{INK, series};
use crate::draw::text::{self, Align, Style};

/// The CSV header of both hidden-surface charts.
pub const HEADER: &str = "method,cubes,polygons,ms_per_frame,agreement_with_reference,agreement_with_zbuffer,ties_with_zbuffer,wrong_pixels,splits";

/// The viewport's side.
const SIZE: u32 = 256;
/// The methods, as the CSV names them, with their legend labels.
const METHODS: [(&str, &str); 6] = [
    ("backfaces", "back faces alone (traced implementation)"),
    ("zbuffer", "z-buffer (traced implementation)"),
    ("zbuffer-fast", "z-buffer (fast implementation)"),
    ("painter", "painter's depth sort"),
    ("warnock", "Warnock's subdivision"),
    ("backfaces-fast", "back faces alone (fast implementation)"),
];

/// One method on one scene.
pub struct Point {
    method: usize,
    cubes: usize,
    polygons: usize,
    ms: f64,
    agreement: f64,
    with_zbuffer: f64,
    /// The pixels where it differs from the z-buffer: ties on the grid, and the rest.
    against_zbuffer: Differences,
    splits: usize,
}

/// Runs every method on every scene size (1, 2, 4, … cubes up to `largest`): the id buffer
/// once against the reference, then the median time of up to `repeat` runs (fewer for the
/// slow ones, within a second each); the z-buffer's fast path on `threads` bands.
pub fn measure(repeat: usize, largest: usize, threads: usize) -> Result<Vec<Point>> {
    let mut points = Vec::new();
    let sizes = std::iter::successors(Some(1usize), |n| Some(n * 2)).take_while(|n| *n <= largest.max(1));
    for cubes in sizes {
        let spec = CubeScene { cubes, size: SIZE, seed: 42 };
        let scene = spec.scene()?;
        let reference = reference_ids(&spec, 4)?;
        let z = render::ids(&scene, render::Method::ZBuffer);
        let mut splits = 0;
        for (k, (name, _)) in METHODS.iter().enumerate() {
            let run = |name: &str| -> (Vec<u32>, usize) {
                let ids = |method, path| {
                    let request = Request { path, threads, ..Request::new(method).ids_only() };
                    render::render(&scene, &request, &mut NoTrace)
                };
                match name {
                    "backfaces" => (back_faces_alone(&scene).ids, 0),
                    "backfaces-fast" => (back_faces_alone_fast(&scene).ids, 0),
                    "zbuffer" => (ids(render::Method::ZBuffer, Path::Reference).ids.unwrap_or_default(), 0),
                    "zbuffer-fast" => {
                        (ids(render::Method::ZBuffer, Path::Fastest).ids.unwrap_or_default(), 0)
                    }
                    "painter" => {
                        let a = ids(render::Method::Painter(Default::default()), Path::Fastest);
                        let splits = match a.report {
                            Report::Painter(p) => p.splits,
                            _ => 0,
                        };
                        (a.ids.unwrap_or_default(), splits)
                    }
                    _ => (ids(render::Method::Warnock, Path::Fastest).ids.unwrap_or_default(), 0),
                }
            };
            let (ids, s) = run(name);
            if *name == "painter" {
                splits = s;
            }
            let secs = median_secs_within(repeat, 1.0, || {
                std::hint::black_box(run(std::hint::black_box(name)));
            });
            points.push(Point {
                method: k,
                cubes,
                polygons: scene.polygons.len(),
                ms: secs * 1e3,
                agreement: agreement(&ids, &reference),
                with_zbuffer: agreement(&ids, &z),
                against_zbuffer: differences(&scene, &ids, &z),
                splits: if *name == "painter" { splits } else { 0 },
            });
        }
    }
    Ok(points)
}

/// The raw data of both charts.
pub fn csv(points: &[Point]) -> String {
    let mut csv = format!("{HEADER}\n");
    for p in points {
        csv.push_str(&format!(
            "{},{},{},{:e},{},{},{},{},{}\n",
            METHODS[p.method].0,
            p.cubes,
            p.polygons,
            p.ms,
            p.agreement,
            p.with_zbuffer,
            p.against_zbuffer.ties,
            p.against_zbuffer.wrong,
            p.splits
        ));
    }
    csv
}

fn footnote(repeat: usize) -> String {
    format!(
        "n random cubes of 12 triangles (random rotations, depth 20–200, about two deep), {SIZE}×{SIZE} px; \
         only \"back faces alone\" culls; median of ≤ {repeat} runs"
    )
}

/// Time per frame against the number of polygons, log-log.
pub fn time_chart(points: &[Point], repeat: usize) -> Canvas {
    let mut c = canvas("Hidden surfaces: time against scene size", "Hidden Surfaces", &footnote(repeat));
    // Two decades above the data for the legend.
    let mut y = decades(points.iter().map(|p| p.ms), "time per frame (ms, log)");
    y.max *= 100.0;
    let chart =
        area(decades(points.iter().map(|p| p.polygons as f64), "polygons in the scene (triangles, log)"), y);
    chart.axes(&mut c);
    let mut entries = Vec::new();
    for (k, (_, label)) in METHODS.iter().enumerate() {
        let pts: Vec<(f64, f64)> =
            points.iter().filter(|p| p.method == k).map(|p| (p.polygons as f64, p.ms)).collect();
        let dash = (k == 2 || k == 5).then_some(12.0);
        chart.line(&mut c, &pts, series(k), 3.5, dash);
        chart.markers(&mut c, &pts, series(k), 7.0);
        entries.push(Entry::new(
            series(k),
            if dash.is_some() { Swatch::Dashed } else { Swatch::Line },
            *label,
        ));
    }
    legend_at(&mut c, &chart, &entries, 0.0, 0.0);
    c
}

/// The pixels that differ from the reference (1 − correctness) against time per frame.
pub fn accuracy_chart(points: &[Point], repeat: usize) -> Canvas {
    let mut c = canvas(
        "Hidden surfaces: correctness against time",
        "Hidden Surfaces",
        &format!(
            "reference: z-buffer at 4×4 subsamples, each pixel the majority polygon; each line runs from 1 cube (left) \
             to the number labelled; median of ≤ {repeat} runs"
        ),
    );
    let wrong = |p: &Point| (1.0 - p.agreement).max(1e-5);
    // Two decades below the data, for the legend.
    let mut y = decades(
        points.iter().map(wrong),
        "pixels that differ from the 4×4 reference (fraction = 1 − correctness, log)",
    );
    y.min /= 100.0;
    let chart = area(decades(points.iter().map(|p| p.ms), "time per frame (ms, log)"), y);
    chart.axes(&mut c);
    let mut lines = Vec::new();
    let mut entries = Vec::new();
    for (k, (_, label)) in METHODS.iter().enumerate() {
        let mine: Vec<&Point> = points.iter().filter(|p| p.method == k).collect();
        let pts: Vec<(f64, f64)> = mine.iter().map(|p| (p.ms, wrong(p))).collect();
        let dash = (k == 2 || k == 5).then_some(12.0);
        chart.line(&mut c, &pts, series(k), 3.5, dash);
        chart.markers(&mut c, &pts, series(k), 7.0);
        if let Some(p) = mine.last() {
            point_label(&mut c, &chart, (p.ms, wrong(p)), &p.cubes.to_string(), series(k));
        }
        entries.push(Entry::new(
            series(k),
            if dash.is_some() { Swatch::Dashed } else { Swatch::Line },
            *label,
        ));
        lines.push(pts);
    }
    legend_clear(&mut c, &chart, &entries, &lines);
    for (k, line) in exact_note(points).iter().enumerate() {
        let style = text::fitted(line, Style::new(SMALL * 0.8, INK), 1560.0);
        c.text(line, 800.0, 925.0 + 26.0 * k as f32, Align::Centre, style);
    }
    c
}

/// What the lines show, measured: whether the exact methods (every one but back faces alone)
/// give the z-buffer's polygon at every pixel of every scene, but for ties on the grid.
fn exact_note(points: &[Point]) -> Vec<String> {
    let exact: Vec<&Point> = points.iter().filter(|p| (1..=4).contains(&p.method)).collect();
    let wrong: usize = exact.iter().map(|p| p.against_zbuffer.wrong).sum();
    let ties =
        |k: usize| -> usize { exact.iter().filter(|p| p.method == k).map(|p| p.against_zbuffer.ties).sum() };
    if wrong > 0 {
        let worst = exact.iter().max_by_key(|p| p.against_zbuffer.wrong).expect("a point");
        return vec![format!(
            "WRONG: {} shows another polygon than the z-buffer at {} pixels of the {}-cube scene, not at a tie.",
            METHODS[worst.method].1, worst.against_zbuffer.wrong, worst.cubes
        )];
    }
    let tied: Vec<String> =
        (1..=4).filter(|&k| ties(k) > 0).map(|k| format!("{} at {} pixels", METHODS[k].1, ties(k))).collect();
    let same =
        "The exact methods give the z-buffer's polygon at every pixel of every scene, and differ from \
                the 4×4 reference only by aliasing, where edges cross a pixel"
            .to_string();
    if tied.is_empty() {
        vec![format!("{same}.")]
    } else {
        vec![
            format!("{same},"),
            format!(
                "but at ties ({}): centres within 1/256 px of where two faces' planes meet, either face may show.",
                tied.join(", ")
            ),
        ]
    }
}
