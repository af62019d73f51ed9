//! The rendered comparisons of flat, Gouraud and Phong shading (notes, Gouraud shading; Phong
//! Shading): the Utah teapot and the tessellated sphere shaded by each method beside the exact
//! model; each method's error and time against the triangle count on the teapot ("model no
//! more than a scene needs"); and the teapot by the z-buffer, the painter's and Warnock's
//! algorithms with their times.
//!
//! Every picture is the engine's: the teapot through `chiaro::render` (`chiaro::lab::teapot_shading`),
//! the sphere through the sphere study (`chiaro::lab::shade_accuracy`), whose known failures give
//! the numbers the sphere figure quotes. Times are measured when the figure is drawn, the median
//! of a few runs (one in a debug build, where they are only placeholders for the label test).

use chiaro::hidden::painter::PainterOptions;
use chiaro::lab::shade_accuracy::{
    self as accuracy, Image, SphereScene, TESSELLATIONS, known_failures, shade_mesh, uv_sphere,
};
use chiaro::lab::teapot_shading::{self as study, LEVELS, METHODS, TeapotRow, TeapotScene};
use chiaro::render::{self, Colouring, Outputs, Report, Request};
use chiaro::shade::Method;
use chiaro::trace::NoTrace;
use glam::DVec3;

use crate::draw::chart::Chart;
use crate::draw::frame::{SMALL, TOP};
use crate::draw::legend::{Entry, Swatch};
use crate::draw::palette::{ACCENT, INK, MUTED, Rgb, dash, series};
use crate::draw::place::Bounds;
use crate::draw::text::{self, Style};
use crate::draw::{Align, Canvas};
use crate::figs::lit_sphere::OUTSIDE;
use crate::figs::num;

/// One 8-bit step of intensity: the smallest difference a display of 256 levels can show.
pub const EIGHT_BIT_STEP: f64 = 1.0 / 255.0;

/// Timed runs per measurement in the figures: a few in an optimised build; one in a debug
/// build, whose times mean nothing (the label test draws every figure there).
fn repeats() -> usize {
    if cfg!(debug_assertions) { 1 } else { 5 }
}

/// How a figure says how its times were taken.
fn timed(repeat: usize) -> String {
    if repeat == 1 { "a single render".into() } else { format!("the median of {repeat} renders") }
}

/// An image of intensities (row-major, `width` wide) drawn at (x, y), each pixel `scale` ×
/// `scale` screen pixels; `None` shows as the pale outside. Framed.
fn draw_image(c: &mut Canvas, (x, y): (f32, f32), width: usize, image: &Image, scale: usize) {
    let height = image.len() / width;
    let (x0, y0) = (x as i32, y as i32);
    c.shade(x0, y0, x0 + (width * scale) as i32, y0 + (height * scale) as i32, |px, py| {
        let (i, j) = (((px - x0 as f32) as usize) / scale, ((py - y0 as f32) as usize) / scale);
        Some(match image.get(j * width + i).copied().flatten() {
            Some(v) => Rgb::grey(v),
            None => OUTSIDE,
        })
    });
    c.stroke_rect(x, y, (width * scale) as f32, (height * scale) as f32, MUTED, 1.0);
}

/// A panel's title centred above it and a line under it.
fn captioned(c: &mut Canvas, (x, y, w, h): (f32, f32, f32, f32), title: &str, under: &str) {
    let bold = text::fitted(title, Style::new(SMALL - 2.0, INK).bold(), w + 20.0);
    c.text(title, x + w / 2.0, y - 12.0, Align::Centre, bold);
    let small = text::fitted(under, Style::new(SMALL - 6.0, MUTED), w + 20.0);
    c.text(under, x + w / 2.0, y + h + 26.0, Align::Centre, small);
}

/// Text wrapped into a column of width `room` from (x, y) down, one line every `lead` pixels.
fn paragraph(c: &mut Canvas, s: &str, (x, y): (f32, f32), room: f32, style: Style) -> f32 {
    let lead = style.size * 1.3;
    let lines = text::wrap(s, style, room);
    for (k, line) in lines.iter().enumerate() {
        c.text(line, x, y + k as f32 * lead, Align::Left, style);
    }
    y + lines.len() as f32 * lead
}

/// A method's name as the notes write it.
fn title_of(name: &str) -> &'static str {
    match name {
        "flat" => "flat",
        "gouraud" => "Gouraud",
        _ => "Phong",
    }
}

/// The teapot at three tessellations by each method, beside the exact model.
pub fn teapot_grid(c: &mut Canvas) {
    let scene = TeapotScene { width: 320, height: 200, truth_level: 24, ..TeapotScene::default() };
    let truth = scene.truth();
    let (w, h) = (scene.width as f32, scene.height as f32);
    let column = |k: usize| 60.0 + k as f32 * 380.0;
    for (row, level) in [2usize, 4, 8].into_iter().enumerate() {
        let y = TOP + 45.0 + row as f32 * 270.0;
        let t = scene.tessellation(level);
        let s = scene.scene(&t);
        for (k, (method, name)) in METHODS.iter().enumerate() {
            let picture = scene.shade(&t, &s, &scene.shading(&s, *method));
            let (rmse, _, _) = study::compare(&picture, &truth);
            draw_image(c, (column(k), y), picture.width as usize, &picture.intensity, 1);
            captioned(
                c,
                (column(k), y, w, h),
                &format!("{}, {} triangles", title_of(name), t.triangles.len()),
                &format!("RMS error against the exact model {}", num(rmse, 4)),
            );
        }
    }
    let x = column(3);
    draw_image(c, (x, TOP + 45.0), truth.width as usize, &truth.intensity, 1);
    captioned(c, (x, TOP + 45.0, w, h), "the exact model", "each pixel: the patch's own normal");
    let style = Style::new(SMALL - 5.0, INK);
    let y = paragraph(
        c,
        "Flat shading shows every facet. Gouraud's intensity is continuous, but its slope jumps at every edge: the eye \
         sees the steps as bands (Mach bands), plain on the body at 240 triangles.",
        (x, TOP + 350.0),
        w + 40.0,
        style,
    );
    paragraph(
        c,
        "Gouraud interpolates the vertices' intensities, so a highlight that falls inside a face is lost; Phong \
         interpolates the normals and evaluates the model at every pixel, and finds it.",
        (x, y + 16.0),
        w + 40.0,
        style,
    );
    c.text(
        "Newell's teapot, 32 bicubic patches tessellated n × n each; one directional light from the upper left; errors over the pixels that show the same patch",
        800.0,
        985.0,
        Align::Centre,
        text::fitted(
            "Newell's teapot, 32 bicubic patches tessellated n × n each; one directional light from the upper left; errors over the pixels that show the same patch",
            Style::new(SMALL - 7.0, MUTED),
            1560.0,
        ),
    );
}

/// The sphere at two tessellations by each method beside the exact model, and the known
/// failures measured: Gouraud's Mach bands and the highlight it misses inside a face.
pub fn sphere_grid(c: &mut Canvas) {
    let scene = SphereScene::default();
    let size = scene.size as usize;
    let truth = accuracy::sphere_truth(&scene);
    let centre = DVec3::new(scene.size as f64 / 2.0, scene.size as f64 / 2.0, 0.0);
    let side = (2 * size) as f32;
    let column = |k: usize| 90.0 + k as f32 * 370.0;
    for (row, (slices, rings)) in [TESSELLATIONS[2], TESSELLATIONS[5]].into_iter().enumerate() {
        let y = TOP + 50.0 + row as f32 * 330.0;
        let mesh = uv_sphere(centre, scene.radius, slices, rings);
        for (k, (method, name)) in METHODS.iter().enumerate() {
            let image = shade_mesh(&scene, &mesh, *method, true);
            let (rmse, _, _) = accuracy::compare(&image, &truth);
            draw_image(c, (column(k), y), size, &image, 2);
            if *method == Method::Gouraud {
                mark_bands(c, (column(k), y), &scene, &image, &truth);
            }
            captioned(
                c,
                (column(k), y, side, side),
                &format!("{}, {} triangles", title_of(name), mesh.triangles.len()),
                &format!("RMS error {}", num(rmse, 4)),
            );
        }
    }
    let x = column(3);
    draw_image(c, (x, TOP + 50.0), size, &truth, 2);
    captioned(c, (x, TOP + 50.0, side, side), "the exact model", "the sphere's normal at each pixel");
    let f = known_failures(&scene);
    let style = Style::new(SMALL - 5.0, INK);
    let y = paragraph(
        c,
        &format!(
            "Mach bands: the ticks below Gouraud's spheres mark where its slope along the middle row (the arrow) \
             jumps by over twice the sphere's own largest change. \
             On the {}-triangle sphere the largest change of slope from one pixel to the next is {} for Gouraud against \
             {} for the sphere itself (Phong {}).",
            f.mach_bands.triangles,
            num(f.mach_bands.gouraud, 4),
            num(f.mach_bands.truth, 4),
            num(f.mach_bands.phong, 4),
        ),
        (x - 10.0, TOP + 380.0),
        side + 60.0,
        style,
    );
    paragraph(
        c,
        &format!(
            "A highlight inside one face (a square lit from in front of its centre): the brightest pixel is {} in the \
             model, {} by Phong, but {} by Gouraud, the brightest of its vertices.",
            num(f.highlight.truth, 3),
            num(f.highlight.phong, 3),
            num(f.highlight.gouraud, 3),
        ),
        (x - 10.0, y + 16.0),
        side + 60.0,
        style,
    );
    c.text(
        "A UV sphere with its vertices on the sphere and their exact normals; one directional light from the upper left",
        800.0,
        985.0,
        Align::Centre,
        Style::new(SMALL - 7.0, MUTED),
    );
}

/// Along the middle row of a sphere's image (within 0.8 R of the centre, as the study measures),
/// the pixels where the change of slope |I(x+1) − 2I(x) + I(x−1)| is over twice the largest
/// of the exact model's there: Gouraud's Mach bands. Ticks at the bottom of the panel at (x, y),
/// drawn at `scale` 2, and an arrow at the row.
fn mark_bands(c: &mut Canvas, (x, y): (f32, f32), scene: &SphereScene, image: &Image, truth: &Image) {
    let n = scene.size as usize;
    let row = n / 2;
    let inside = |i: usize| ((i as f64 + 0.5) - n as f64 / 2.0).abs() <= 0.8 * scene.radius;
    let second = |img: &Image, i: usize| -> Option<f64> {
        let at = |j: usize| img[row * n + j];
        Some((at(i + 1)? - 2.0 * at(i)? + at(i - 1)?).abs())
    };
    let columns = || (1..n - 1).filter(|&i| inside(i - 1) && inside(i + 1));
    let smooth = columns().filter_map(|i| second(truth, i)).fold(0.0, f64::max);
    let bottom = y + (2 * n) as f32;
    for i in columns().filter(|&i| second(image, i).is_some_and(|s| s > 2.0 * smooth)) {
        let px = x + (2 * i) as f32 + 1.0;
        // Inside the panel's bottom edge, on the background below the sphere, clear of the
        // caption under the panel.
        c.line((px, bottom - 12.0), (px, bottom - 2.0), ACCENT, 2.5);
    }
    let py = y + (2 * row) as f32 + 1.0;
    c.arrow((x - 24.0, py), (x - 3.0, py), ACCENT, 2.5, 8.0);
}

/// One method at one level of the teapot study, timed.
#[derive(Debug, Clone, Copy)]
pub struct Point {
    /// The error measured.
    pub row: TeapotRow,
    /// Median time per frame, milliseconds.
    pub ms: f64,
}

/// The teapot study at every level of [`LEVELS`], each render timed: the median of `repeat`
/// rounds, each round rendering every level by every method in turn (timing the second of two
/// renders), so that a burst of load on a shared machine slows one round of all of them rather
/// than all the runs of one.
pub fn measure(scene: &TeapotScene, repeat: usize) -> Vec<Point> {
    let truth = scene.truth();
    let mut setups = Vec::new();
    let mut rows = Vec::new();
    for level in LEVELS {
        let t = scene.tessellation(level);
        let s = scene.scene(&t);
        for (method, name) in METHODS {
            let shading = scene.shading(&s, method);
            rows.push(TeapotRow::measure(scene, &truth, (&t, &s), &shading, name));
            setups.push((s.clone(), shading));
        }
    }
    let mut times = vec![Vec::with_capacity(repeat); setups.len()];
    for _ in 0..repeat.max(1) {
        for ((s, shading), times) in setups.iter().zip(&mut times) {
            // The second of two renders: the scene in cache, as a frame of an animation finds it.
            let frame = || std::hint::black_box(render::render(s, &study::request(shading), &mut NoTrace));
            frame();
            times.push(crate::chart::median_secs(1, || {
                frame();
            }));
        }
    }
    rows.into_iter()
        .zip(times)
        .map(|(row, mut t)| {
            t.sort_by(f64::total_cmp);
            Point { row, ms: t[t.len() / 2] * 1e3 }
        })
        .collect()
}

/// The CSV header of [`csv`].
pub const HEADER: &str = "method,level,triangles,rmse,max_error,pixels,ms_per_frame";

/// The points as CSV rows under [`HEADER`].
pub fn csv(points: &[Point]) -> String {
    let mut s = format!("{HEADER}\n");
    for p in points {
        s.push_str(&format!(
            "{},{},{},{:e},{:e},{},{:e}\n",
            p.row.method, p.row.level, p.row.triangles, p.row.rmse, p.row.max, p.row.pixels, p.ms
        ));
    }
    s
}

/// The coarsest level whose Phong RMS error is below one 8-bit step.
pub fn enough(points: &[Point]) -> Option<&Point> {
    points
        .iter()
        .filter(|p| p.row.method == "phong" && p.row.rmse < EIGHT_BIT_STEP)
        .min_by_key(|p| p.row.triangles)
}

/// The deck's chart: the study measured now.
pub fn error_and_time(c: &mut Canvas) {
    let repeat = repeats();
    let points = measure(&TeapotScene::default(), repeat);
    chart(c, &points, repeat);
}

/// Each method's error against the triangle count, and its time, with the coarsest level
/// whose Phong error is under one 8-bit step marked.
pub fn chart(c: &mut Canvas, points: &[Point], repeat: usize) {
    let tris = || points.iter().map(|p| p.row.triangles as f64);
    let x_axis = || crate::chart::decades(tris(), "triangles (log)");
    let error = Chart::new(
        (150.0, TOP + 70.0, 610.0, 600.0),
        x_axis(),
        crate::chart::decades(
            points.iter().map(|p| p.row.rmse).chain([EIGHT_BIT_STEP]),
            "RMS error (intensity, log)",
        ),
    );
    let time = Chart::new(
        (940.0, TOP + 70.0, 610.0, 600.0),
        x_axis(),
        crate::chart::decades(points.iter().map(|p| p.ms), "time per frame (ms, log)"),
    );
    error.axes(c);
    time.axes(c);
    // One 8-bit step.
    let step = [(error.x.min, EIGHT_BIT_STEP), (error.x.max, EIGHT_BIT_STEP)];
    error.line(c, &step, MUTED, 2.0, Some(8.0));
    if let Some(p) = error.map(error.x.min, EIGHT_BIT_STEP) {
        c.text("one 8-bit step, 1/255", p.0 + 12.0, p.1 + 30.0, Align::Left, Style::new(SMALL - 6.0, MUTED));
    }
    let entries: Vec<Entry> = METHODS
        .iter()
        .enumerate()
        .map(|(k, (_, name))| {
            Entry::new(series(k), if k == 0 { Swatch::Line } else { Swatch::Dashed }, title_of(name))
        })
        .collect();
    let of = |name: &str, f: &dyn Fn(&Point) -> f64| -> Vec<(f64, f64)> {
        points.iter().filter(|p| p.row.method == name).map(|p| (p.row.triangles as f64, f(p))).collect()
    };
    // The error lines, then the time lines, each in the methods' order.
    let mut drawn: Vec<(&Chart, Vec<(f64, f64)>)> =
        METHODS.iter().map(|(_, name)| (&error, of(name, &|p| p.row.rmse))).collect();
    drawn.extend(METHODS.iter().map(|(_, name)| (&time, of(name, &|p| p.ms))));
    for (i, (chart, pts)) in drawn.iter().enumerate() {
        let k = i % METHODS.len();
        chart.line(c, pts, series(k), 3.5, dash(k));
        chart.markers(c, pts, series(k), 6.0);
    }
    let times: Vec<Vec<(f64, f64)>> = drawn[METHODS.len()..].iter().map(|(_, pts)| pts.clone()).collect();
    crate::chart::legend_clear(c, &time, &entries, &times);
    // Each name at its line's fine end, clear of the rest: named on the curve as well as by colour.
    for (i, (chart, pts)) in drawn.iter().enumerate() {
        let k = i % METHODS.len();
        if let Some(at) = pts.last().and_then(|&(x, y)| chart.map(x, y)) {
            let area = Bounds::new(chart.left, chart.top, chart.left + chart.width, chart.top + chart.height);
            c.label_near(title_of(METHODS[k].1), at, Style::new(SMALL - 4.0, series(k)).bold(), &area);
        }
    }
    let footnote = match enough(points) {
        Some(p) => {
            if let Some(at) = error.map(p.row.triangles as f64, p.row.rmse) {
                c.circle(at, 14.0, INK, 3.0);
                let label = format!("n = {}: {} triangles suffice", p.row.level, p.row.triangles);
                c.text(&label, at.0 - 10.0, at.1 + 48.0, Align::Right, Style::new(SMALL - 4.0, INK).bold());
            }
            let others_above = points.iter().all(|q| q.row.method == "phong" || q.row.rmse >= EIGHT_BIT_STEP);
            format!(
                "Model no more than a scene needs: at n = {} ({} triangles) Phong's RMS error {} is under one 8-bit step{}",
                p.row.level,
                p.row.triangles,
                num(p.row.rmse, 4),
                if others_above { "; flat's and Gouraud's stay above it at every level drawn" } else { "" }
            )
        }
        None => {
            "Model no more than a scene needs: no level here brings Phong's RMS error under one 8-bit step"
                .into()
        }
    };
    let style = text::fitted(&footnote, Style::new(SMALL - 2.0, INK), 1500.0);
    c.text(&footnote, 800.0, 930.0, Align::Centre, style);
    let scene = TeapotScene::default();
    let note = format!(
        "The teapot on {} × {} pixels through the z-buffer, back faces culled; time: {} on the machine that drew this",
        scene.width,
        scene.height,
        timed(repeat)
    );
    c.text(&note, 800.0, 980.0, Align::Centre, text::fitted(&note, Style::new(SMALL - 7.0, MUTED), 1560.0));
}

/// A bar per method, as long as its time (the longest `width`), from x = `left` in rows from
/// y = `top`: the name to the left, the time at the end.
fn time_bars(c: &mut Canvas, times: &[(&str, f64)], (left, top, width): (f32, f32, f32)) {
    let longest = times.iter().map(|t| t.1).fold(0.0, f64::max).max(1e-12);
    let style = Style::new(SMALL - 4.0, INK);
    c.text("time per frame", left, top - 14.0, Align::Left, Style::new(SMALL - 2.0, INK).bold());
    for (k, (name, secs)) in times.iter().enumerate() {
        let y = top + 10.0 + k as f32 * 56.0;
        let length = (width as f64 * secs / longest).max(2.0) as f32;
        c.fill_rect(left, y, length, 36.0, series(0));
        c.text_mid(name, left - 16.0, y + 18.0, Align::Right, style);
        c.text_mid(&format!("{} ms", num(secs * 1e3, 1)), left + length + 12.0, y + 18.0, Align::Left, style);
    }
}

/// The three hidden-surface methods on the teapot, shaded by Gouraud, with their times.
pub fn hidden_methods(c: &mut Canvas) {
    let level = 4;
    let scene = TeapotScene { width: 480, height: 300, ..TeapotScene::default() };
    let t = scene.tessellation(level);
    let s = scene.scene(&t);
    let shading = scene.shading(&s, Method::Gouraud);
    let repeat = repeats();
    let methods = [
        ("the z-buffer", render::Method::ZBuffer),
        ("the painter's algorithm", render::Method::Painter(PainterOptions::default())),
        ("Warnock's area subdivision", render::Method::Warnock),
    ];
    let mut times = Vec::new();
    let mut reference: Option<Vec<u32>> = None;
    for (k, (name, method)) in methods.into_iter().enumerate() {
        let request = Request {
            cull_back_faces: true,
            colouring: Colouring::Shaded(&shading),
            outputs: Outputs { colour: true, ids: true, ..Outputs::default() },
            ..Request::new(method)
        };
        let answer = render::render(&s, &request, &mut NoTrace);
        let secs = crate::chart::median_secs(repeat, || {
            std::hint::black_box(render::render(&s, &request, &mut NoTrace));
        });
        let ids = answer.ids.as_ref().expect("asked for ids");
        let colour = answer.colour.as_ref().expect("asked for colour");
        let image: Image = ids
            .iter()
            .zip(colour)
            .map(|(&id, c)| (id != chiaro::hidden::zbuffer::BACKGROUND).then_some(c.x))
            .collect();
        let x = 40.0 + k as f32 * 520.0;
        let y = TOP + 60.0;
        draw_image(c, (x, y), scene.width as usize, &image, 1);
        let (w, h) = (scene.width as f32, scene.height as f32);
        captioned(c, (x, y, w, h), name, &format!("{} ms a frame", num(secs * 1e3, 1)));
        let style = Style::new(SMALL - 6.0, INK);
        let story = match &answer.report {
            Report::ZBuffer { depth_tests, replacements } => format!(
                "{depth_tests} depth comparisons, {replacements} of which replaced the stored pixel. It needs no order, \
                 so the teapot's overlapping parts cost it nothing extra."
            ),
            Report::Painter(p) if p.split_bound_reached || p.unresolved > 0 => format!(
                "The sort stopped short: {} splits{}, {} pairs it could not order. Its picture may be wrong there, and \
                 the command line refuses it.",
                p.splits,
                if p.split_bound_reached { ", its bound reached" } else { "" },
                p.unresolved
            ),
            Report::Painter(p) => format!(
                "{} tests (a)–(f) run, {} swaps, {} splits: {} pieces painted back to front.",
                p.tests_run.iter().sum::<usize>(),
                p.swaps,
                p.splits,
                p.painted
            ),
            Report::Warnock(w) => format!(
                "{} areas over {} levels, {} polygon-against-area classifications.",
                w.areas_by_level.iter().sum::<usize>(),
                w.areas_by_level.len(),
                w.classifications
            ),
            Report::Auto { .. } => String::new(),
        };
        let below = paragraph(c, &story, (x, y + h + 70.0), w, style);
        // The same polygon as the z-buffer's at every pixel, or where not.
        match &reference {
            None => reference = Some(ids.clone()),
            Some(z) => {
                let same = z.iter().zip(ids).filter(|(a, b)| a == b).count();
                let agreement = if same == z.len() {
                    "It shows the z-buffer's polygon at every pixel.".to_string()
                } else {
                    format!("It shows the z-buffer's polygon at {same} of the {} pixels.", z.len())
                };
                paragraph(c, &agreement, (x, below + 8.0), w, style);
            }
        }
        times.push((name, secs));
    }
    time_bars(c, &times, (360.0, 700.0, 1100.0));
    let note = format!(
        "The teapot at n = {level} ({} triangles, back faces culled first), {} × {} pixels, shaded by Gouraud; time: {} on the machine that drew this",
        t.triangles.len(),
        scene.width,
        scene.height,
        timed(repeat)
    );
    c.text(&note, 800.0, 980.0, Align::Centre, text::fitted(&note, Style::new(SMALL - 7.0, MUTED), 1560.0));
}
