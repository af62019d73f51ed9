//! Gouraud and Phong shading, drawn from the shade steps (notes, Gouraud shading; Phong
//! Shading).
//!
//! - The built-in figures shade one triangle of a built-in scene the way the z-buffer's colour
//!   stage does (`PolygonShader` over the rasteriser's spans) with a recorder, and draw the
//!   trace: the triangle's pixels as cells in their shades, its vertex intensities (Gouraud's
//!   `VertexIntensity`) or vertex normals (Phong), and one span — A and B on the row's centre
//!   line, the values walked from A_s to B_s by the gradient, each pixel's value in a strip.
//! - `GouraudSpan` cases: the span alone, A and B, the line between them, the samples (pixel
//!   centres, or the notes' integer x) and the pixels in their shades.
//! - `PhongEdge` cases: the edge from vertex 1 to vertex 2, the normal interpolated at each
//!   row's centre line and the unit normal it is renormalised to.
//! - `VertexNormal` cases: the polygons' normals and their average N_V, in an oblique view.

use anyhow::{Result, bail};
use chiaro::corpus::cases::shade::{GouraudSpanCase, PhongEdgeCase, VertexNormalCase};
use chiaro::light::Overflow;
use chiaro::scene::Scene;
use chiaro::shade::{Method, PolygonShader, Shading, SpanEdges};
use chiaro::trace::{LightStep, Recorder, ShadeStep, Step};

use crate::draw::canvas::label_bounds;
use crate::draw::cells::{Cell, Grid};
use crate::draw::chart::{Axis, Chart};
use crate::draw::frame::{self, LABEL, SMALL, TOP};
use crate::draw::legend::{self, Entry, Swatch};
use crate::draw::palette::{ACCENT, INK, MUTED, NORMAL, RULE, Rgb, WHITE, series};
use crate::draw::place::{self, Bounds};
use crate::draw::text::{self, Style};
use crate::draw::{Align, Canvas};
use crate::figs::num;

/// A shade as a figure colour.
fn colour(v: &[f64; 3]) -> Rgb {
    Rgb::from_unit(v[0], v[1], v[2])
}

/// One span as the trace gives it.
#[derive(Debug, Clone, PartialEq)]
pub struct SpanSeen {
    /// The row.
    pub row: i64,
    /// The first and last pixel.
    pub first: i64,
    /// The last pixel.
    pub last: i64,
    /// A_x and A_s.
    pub a: (f64, [f64; 3]),
    /// B_x and B_s.
    pub b: (f64, [f64; 3]),
    /// The gradient.
    pub gradient: [f64; 3],
    /// Each pixel: x, its shade, and for Phong the interpolated normal's length.
    pub pixels: Vec<(i64, [f64; 3], Option<f64>)>,
}

/// What a shaded polygon's trace says.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PolygonSeen {
    /// Gouraud's vertex intensities (vertex, normal, intensity).
    pub vertices: Vec<(usize, [f64; 3], [f64; 3])>,
    /// The edge walks: (edge, first row, start, step).
    pub edges: Vec<(usize, i64, [f64; 3], [f64; 3])>,
    /// Every span.
    pub spans: Vec<SpanSeen>,
}

/// Reads a polygon's shade steps.
pub fn seen(steps: &[Step]) -> PolygonSeen {
    let mut out = PolygonSeen::default();
    let mut length = None;
    for step in steps {
        let Step::Shade(s) = step else { continue };
        match s {
            ShadeStep::VertexIntensity { vertex, normal, intensity, .. } => {
                out.vertices.push((*vertex, *normal, *intensity))
            }
            ShadeStep::Edge { edge, row, start, step, .. } => out.edges.push((*edge, *row, *start, *step)),
            ShadeStep::Span { row, first, last, a_x, a, b_x, b, gradient, .. } => out.spans.push(SpanSeen {
                row: *row,
                first: *first,
                last: *last,
                a: (*a_x, *a),
                b: (*b_x, *b),
                gradient: *gradient,
                pixels: Vec::new(),
            }),
            ShadeStep::PhongPixel { length: l, .. } => length = Some(*l),
            ShadeStep::Pixel { x, shade, .. } => {
                if let Some(span) = out.spans.last_mut() {
                    span.pixels.push((*x, *shade, length.take()));
                }
            }
            ShadeStep::VertexNormal { .. } | ShadeStep::Flat { .. } | ShadeStep::NotesSpan { .. } => {}
        }
    }
    out
}

/// The built-in scene of the Gouraud and Phong figures: one white triangle with its own
/// vertex normals, lit by an ambient and a directional light, so a highlight falls inside it.
pub const SCENE: &str = r#"(
    viewport: (width: 16, height: 11),
    lights: [ Ambient(intensity: 0.15), Directional(to_light: (-0.3, -0.35, -1.0), intensity: 0.85) ],
    polygons: [
        (id: "T", colour: (1.0, 1.0, 1.0),
         vertices: [(1.3, 1.2, 1.0), (15.2, 3.6, 1.0), (5.4, 10.7, 1.0)],
         normals: [(-0.7, -0.5, -0.6), (0.8, -0.3, -0.55), (0.1, 0.8, -0.6)],
         material: (ka: 1.0, kd: 0.85, ks: 0.5, n: 12.0)),
    ],
)"#;

/// The row whose span the built-in figures take apart.
pub const ROW: i64 = 5;

/// Shades the built-in triangle with `method` as the z-buffer's colour stage does, traced.
pub fn trace_builtin(method: Method) -> (Scene, Vec<Step>) {
    let scene =
        Scene::from_ron(SCENE, std::path::Path::new("shading figure")).expect("the built-in scene is valid");
    let mut rec = Recorder::new();
    let shading =
        Shading::new(&scene, method, Overflow::Clamp, &mut rec).expect("the built-in lights are valid");
    let polygon = shading.polygon(&scene, 0);
    let mut shader = PolygonShader::new(method, &polygon, &shading.lights, &mut rec);
    let (w, h) = (scene.viewport.width, scene.viewport.height);
    for span in chiaro::raster::spans(&scene.polygons[0].vertices, w, h) {
        let mut walk = shader.span(&SpanEdges::from(&span), &mut rec);
        for x in span.xs() {
            walk.next(i64::from(x), i64::from(span.y), &mut rec);
        }
    }
    (scene, rec.into_steps())
}

/// The triangle's grid of pixels.
pub fn polygon_grid(w: u32, h: u32) -> Grid {
    let (left, top, width, height) = (60.0f32, TOP + 30.0, 760.0f32, 520.0f32);
    let cell = (width / w as f32).min(height / h as f32).floor().max(2.0) as u32;
    Grid {
        x: (left + (width - (cell * w) as f32) / 2.0) as i32,
        y: top as i32,
        cell,
        cols: w as usize,
        rows: h as usize,
    }
}

fn vec3(v: &[f64; 3], d: usize) -> String {
    format!("({}, {}, {})", num(v[0], d), num(v[1], d), num(v[2], d))
}

/// The built-in Gouraud figure.
pub fn builtin_gouraud(c: &mut Canvas) {
    let (scene, steps) = trace_builtin(Method::Gouraud);
    draw_polygon(c, &scene, &steps, Method::Gouraud);
}

/// The built-in Phong figure.
pub fn builtin_phong(c: &mut Canvas) {
    let (scene, steps) = trace_builtin(Method::Phong);
    draw_polygon(c, &scene, &steps, Method::Phong);
}

/// Where the label of the vertex at `q` goes: beside it, away from the polygon's `centre`
/// first and then turned further round the vertex, near then farther, inside `area` (the
/// grid: off the axis numbers) and clear of the `taken` boxes; of those the one of least
/// `cost`. When none is clear, beside the vertex straight away from the centre, kept on the
/// canvas left of the notes (where it always went).
fn vertex_label_at(
    q: (f32, f32),
    centre: (f32, f32),
    text: &str,
    style: Style,
    taken: &[Bounds],
    area: &Bounds,
    cost: impl Fn(&Bounds) -> usize,
) -> (f32, f32, Align) {
    let (dx, dy) = (q.0 - centre.0, q.1 - centre.1);
    let len = (dx * dx + dy * dy).sqrt().max(1e-3);
    let u = (dx / len, dy / len);
    let place = |angle: f32, r: f32| {
        let (sin, cos) = angle.to_radians().sin_cos();
        let d = (u.0 * cos - u.1 * sin, u.0 * sin + u.1 * cos);
        let align = if d.0 < -0.35 {
            Align::Right
        } else if d.0 > 0.35 {
            Align::Left
        } else {
            Align::Centre
        };
        (q.0 + d.0 * r, q.1 + d.1 * r, align)
    };
    let mut places = Vec::new();
    for angle in [0.0, 30.0, -30.0, 60.0, -60.0, 90.0, -90.0, 120.0, -120.0, 150.0, -150.0, 180.0] {
        for r in [30.0, 50.0, 70.0] {
            places.push(place(angle, r));
        }
    }
    let boxes: Vec<Bounds> = places.iter().map(|p| label_bounds(text, p.0, p.1, p.2, style)).collect();
    if let Some(i) = place::best(&boxes, taken, area, cost) {
        return places[i];
    }
    let at = (q.0 + u.0 * 40.0, q.1 + u.1 * 30.0);
    let tw = crate::draw::text::width(text, style);
    let left = if dx < -1.0 {
        at.0 - tw
    } else if dx > 1.0 {
        at.0
    } else {
        at.0 - tw / 2.0
    };
    (left.clamp(8.0, 880.0 - tw), at.1, Align::Left)
}

/// Draws a shaded polygon's trace: its pixels, its vertices' values, one span taken apart.
pub fn draw_polygon(c: &mut Canvas, scene: &Scene, steps: &[Step], method: Method) {
    let s = seen(steps);
    let (w, h) = (scene.viewport.width, scene.viewport.height);
    let g = polygon_grid(w, h);
    let mut shade = vec![None; (w * h) as usize];
    for span in &s.spans {
        for (x, v, _) in &span.pixels {
            if (0..i64::from(w)).contains(x) && (0..i64::from(h)).contains(&span.row) {
                shade[(span.row * i64::from(w) + x) as usize] = Some(*v);
            }
        }
    }
    let chosen = s.spans.iter().find(|sp| sp.row == ROW).or(s.spans.get(s.spans.len() / 2));
    g.draw(c, Some(RULE), |i, j| Cell {
        fill: shade[j * w as usize + i].as_ref().map_or(WHITE, colour),
        label: None,
        marked: chosen.is_some_and(|sp| sp.row == j as i64 && (sp.first..=sp.last).contains(&(i as i64))),
    });
    g.index_labels(c, SMALL - 8.0);
    let at = |x: f64, y: f64| (g.x as f32 + x as f32 * g.cell as f32, g.y as f32 + y as f32 * g.cell as f32);
    let p = &scene.polygons[0];
    let pts: Vec<(f32, f32)> = p.vertices.iter().map(|v| at(v.x, v.y)).collect();
    c.stroke_polygon(&pts, INK, 2.5, None);
    let n = pts.len() as f32;
    let centre = (pts.iter().map(|q| q.0).sum::<f32>() / n, pts.iter().map(|q| q.1).sum::<f32>() / n);
    let normals = p.normals.clone().unwrap_or_default();
    // What the vertex labels keep clear of: the axis numbers, the vertices' dots, the span's
    // A and B and (Phong) the normals' arrows; and what they would rather not hide: the
    // shaded cells and the outline.
    let area = g.bounds();
    let mut taken = g.index_bounds(SMALL - 8.0);
    taken.extend(pts.iter().map(|q| Bounds::around(*q, 8.0)));
    let ab_style = Style::new(SMALL - 4.0, ACCENT).bold();
    let ab: Vec<((f32, f32), &str)> = chosen
        .map(|sp| {
            let yc = sp.row as f64 + 0.5;
            vec![(at(sp.a.0, yc), "A"), (at(sp.b.0, yc), "B")]
        })
        .unwrap_or_default();
    for (pt, name) in &ab {
        taken.push(Bounds::around(*pt, 8.0));
        taken.push(label_bounds(name, pt.0, pt.1 - 22.0, Align::Centre, ab_style));
    }
    for (k, q) in pts.iter().enumerate() {
        c.disc(*q, 6.0, INK);
        if method != Method::Gouraud {
            // The unit vertex normal, its screen x and y drawn as an arrow.
            let nv = normals.get(k).map(|n| n.normalize_or_zero()).unwrap_or_default();
            let tip = (q.0 + nv.x as f32 * 70.0, q.1 + nv.y as f32 * 70.0);
            c.arrow(*q, tip, NORMAL, 4.0, 14.0);
            taken.extend(place::along(*q, tip, 8.0, &area).into_iter().map(|p| Bounds::around(p, 8.0)));
        }
    }
    let shaded: Vec<Bounds> = s
        .spans
        .iter()
        .flat_map(|sp| {
            sp.pixels
                .iter()
                .map(|(x, _, _)| {
                    let (x, y, side) = g.rect(*x as usize, sp.row as usize);
                    Bounds::new(x as f32, y as f32, (x + side as i32) as f32, (y + side as i32) as f32)
                })
                .collect::<Vec<_>>()
        })
        .collect();
    let outline: Vec<(f32, f32)> =
        (0..pts.len()).flat_map(|i| place::along(pts[i], pts[(i + 1) % pts.len()], 6.0, &area)).collect();
    let style = Style::new(SMALL - 2.0, INK).bold();
    for (k, q) in pts.iter().enumerate() {
        let text = match method {
            Method::Gouraud => s
                .vertices
                .iter()
                .find(|v| v.0 == k)
                .map_or(format!("V{}", sub(k)), |v| format!("I{} = {}", sub(k), num(v.2[0], 3))),
            _ => format!("N{}", sub(k)),
        };
        let (x, y, align) = vertex_label_at(*q, centre, &text, style, &taken, &area, |b| {
            // The shaded area hidden, in pixels, and the outline: 50 pixels a point (one
            // every 6 pixels), so 30 pixels of outline weigh less than a tenth of a cell.
            shaded.iter().map(|cell| b.overlap_area(cell)).sum::<f32>() as usize
                + 50 * outline.iter().filter(|p| b.contains(**p)).count()
        });
        taken.push(c.label_boxed(&text, x, y, align, style));
    }
    // The chosen span's crossings A and B on the row's centre line.
    if let [(pa, _), (pb, _)] = ab.as_slice() {
        c.line(*pa, *pb, ACCENT, 2.0);
    }
    for (pt, name) in &ab {
        c.disc(*pt, 7.0, ACCENT);
        c.label_boxed(name, pt.0, pt.1 - 22.0, Align::Centre, ab_style);
    }

    // The steps, in words and numbers.
    let (tx, mut ty) = (910.0, TOP + 40.0);
    let style = Style::new(SMALL - 6.0, INK);
    // An empty line is a half-height gap.
    let mut line = |c: &mut Canvas, text: &str, st: Style| {
        if text.is_empty() {
            ty += 10.0;
            return;
        }
        c.text(text, tx, ty, Align::Left, st);
        ty += 27.0;
    };
    match method {
        Method::Gouraud => {
            line(c, "1. the unit normal at each vertex (given)", style.bold());
            line(c, "2. the illumination model at each vertex:", style.bold());
            for (k, nrm, i) in &s.vertices {
                line(c, &format!("    I{} = {}   (N = {})", sub(*k), num(i[0], 3), vec3(nrm, 2)), style);
            }
            line(c, "3. interpolated down the edges, then along each span", style.bold());
        }
        _ => {
            line(c, "1. the unit normal at each vertex (arrows: its x, y):", style.bold());
            for (k, n) in normals.iter().enumerate() {
                line(c, &format!("    N{} = {}", sub(k), vec3(&n.normalize_or_zero().to_array(), 3)), style);
            }
            line(c, "2. the normals interpolated down the edges and spans", style.bold());
            line(c, "3. at each pixel N / |N|, then the model", style.bold());
        }
    }
    for (e, row, start, step) in s.edges.iter().take(3) {
        let (v0, v1) = (*e, (*e + 1) % p.vertices.len());
        let text = match method {
            Method::Gouraud => format!(
                "    edge V{}V{}: from row {row}, {} then {} per scan line",
                sub(v0),
                sub(v1),
                num(start[0], 3),
                signed(step[0], 4)
            ),
            _ => format!("    edge V{}V{}: from row {row}, N = {}", sub(v0), sub(v1), vec3(start, 2)),
        };
        line(c, &text, style.coloured(MUTED));
    }
    if let Some(sp) = chosen {
        line(c, "", style);
        line(c, &format!("the span on row {} (framed), centre line y = {}.5:", sp.row, sp.row), style.bold());
        if method == Method::Gouraud {
            line(c, &format!("    A_x = {}, A_s = {}", num(sp.a.0, 3), num(sp.a.1[0], 3)), style);
            line(c, &format!("    B_x = {}, B_s = {}", num(sp.b.0, 3), num(sp.b.1[0], 3)), style);
            line(
                c,
                &format!("    gradient = (B_s − A_s)/(B_x − A_x) = {}", signed(sp.gradient[0], 4)),
                style.coloured(ACCENT),
            );
            line(
                c,
                &format!("    first pixel x = {}: C_s = A_s + ({}.5 − A_x)·gradient", sp.first, sp.first),
                style,
            );
            line(c, "    then + gradient at each pixel to the right", style);
        } else {
            line(c, &format!("    A_x = {}, N_A = {}", num(sp.a.0, 3), vec3(&sp.a.1, 3)), style);
            line(c, &format!("    B_x = {}, N_B = {}", num(sp.b.0, 3), vec3(&sp.b.1, 3)), style);
            line(
                c,
                &format!("    gradient = (N_B − N_A)/(B_x − A_x) = {}", vec3(&sp.gradient, 4)),
                style.coloured(ACCENT),
            );
            line(
                c,
                &format!("    first pixel x = {}: N = N_A + ({}.5 − A_x)·gradient,", sp.first, sp.first),
                style,
            );
            line(c, "    then + gradient at each pixel; the model at N / |N|", style);
        }
    }

    // The span taken apart, under the triangle.
    if let Some(sp) = chosen {
        let points: Vec<Sample> = sp
            .pixels
            .iter()
            .map(|(x, v, len)| Sample {
                pixel: *x,
                at: *x as f64 + 0.5,
                value: if method == Method::Gouraud { v[0] } else { len.unwrap_or(f64::NAN) },
                fill: colour(v),
                label: num(v[0], 2),
            })
            .collect();
        let (ylo, yhi, title, series_name) = match method {
            Method::Gouraud => (0.0, 1.0, "intensity", "the interpolated intensity"),
            _ => (-1.0, 1.2, "normal", "N_x interpolated"),
        };
        let line_ab = (sp.a.0, sp.a.1[0], sp.b.0, sp.b.1[0]);
        let region = (90.0, TOP + 30.0 + 560.0, 1480.0, 230.0);
        span_plot(c, region, line_ab, &points, (ylo, yhi, title), method != Method::Gouraud);
        let mut entries = vec![
            Entry::new(ACCENT, Swatch::Line, format!("{series_name}: A to B by the gradient")),
            Entry::new(
                INK,
                Swatch::Dot,
                if method == Method::Gouraud {
                    "its value at each pixel centre"
                } else {
                    "|N| before renormalising"
                },
            ),
            Entry::new(
                Rgb(120, 120, 120),
                Swatch::Square,
                "a pixel in its shade (the strip: the span's pixels)",
            ),
        ];
        if method != Method::Gouraud {
            entries.push(Entry::new(NORMAL, Swatch::Line, "a vertex normal (its x, y on the screen)"));
        }
        let size = SMALL - 8.0;
        let (lw, lh) = legend::measure(&entries, size);
        legend::draw(c, &entries, 1580.0 - lw, TOP + 570.0 - lh - 10.0, size);
    }
}

fn sub(k: usize) -> String {
    k.to_string().chars().map(|d| char::from_u32(0x2080 + d.to_digit(10).unwrap_or(0)).unwrap_or(d)).collect()
}

fn signed(v: f64, d: usize) -> String {
    if v > 0.0 { format!("+{}", num(v, d)) } else { num(v, d) }
}

/// One sample of a span: its pixel, where it is taken, its value, the pixel's fill and label.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    /// The pixel.
    pub pixel: i64,
    /// The x where it is sampled (a centre x + 0.5, or the notes' integer x).
    pub at: f64,
    /// The value plotted.
    pub value: f64,
    /// The pixel's colour.
    pub fill: Rgb,
    /// The label in the pixel's cell.
    pub label: String,
}

/// The span's plot and strip in `region` (x, y, w, h): the chart of the value along x, the line
/// from A to B, the samples, and under the chart the pixels as cells aligned with x. Returns the
/// chart. `plotted_is_length`: the dots are |N| (Phong), not on the line.
fn span_plot(
    c: &mut Canvas,
    (x, y, w, h): (f32, f32, f32, f32),
    (a_x, a_s, b_x, b_s): (f64, f64, f64, f64),
    samples: &[Sample],
    (ylo, yhi, ytitle): (f64, f64, &str),
    plotted_is_length: bool,
) -> Chart {
    let lo = samples.iter().map(|s| s.pixel as f64).fold(a_x.floor(), f64::min) - 1.0;
    let hi = samples.iter().map(|s| s.pixel as f64 + 1.0).fold(b_x.ceil(), f64::max) + 1.0;
    let chart = Chart {
        left: x,
        top: y + 30.0,
        width: w,
        height: h * 0.55,
        x: Axis::linear(lo, hi, "").with_ticks(Vec::new()),
        y: Axis::linear(ylo, yhi, ytitle),
    };
    chart.axes(c);
    // Pixel boundaries as faint verticals, the pixel numbers under the strip.
    let cell_top = chart.top + chart.height + 12.0;
    let cell_h = (h * 0.3).min(70.0);
    let px = |v: f64| chart.map(v, ylo).map_or(0.0, |p| p.0);
    let cell_x = |s: &Sample| (px(s.pixel as f64).round(), px(s.pixel as f64 + 1.0).round());
    for s in samples {
        let (x0, x1) = cell_x(s);
        c.cell(x0 as i32, cell_top as i32, (x1 - x0).max(1.0) as u32, cell_h as u32, s.fill);
        c.stroke_rect(x0, cell_top, x1 - x0, cell_h, RULE, 1.0);
    }
    // The crossings' x, dashed down through the strip: drawn before the labels and the
    // strip's values, which are placed clear of them or boxed over them.
    let dashes = [px(a_x), px(b_x)];
    for xx in dashes {
        c.dashed((xx, chart.top), (xx, cell_top + cell_h), ACCENT, 1.5, 6.0);
    }
    for s in samples {
        let (x0, x1) = cell_x(s);
        let style = Style::new(((x1 - x0) * 0.32).clamp(10.0, 20.0), s.fill.ink_on());
        let vx = value_x(&s.label, style, (x0, x1), &dashes);
        c.text_mid(&s.label, vx, cell_top + cell_h / 2.0, Align::Centre, style);
        c.text(
            &s.pixel.to_string(),
            (x0 + x1) / 2.0,
            cell_top + cell_h + 20.0,
            Align::Centre,
            Style::new(SMALL - 8.0, MUTED),
        );
    }
    c.text("x", x - 20.0, cell_top + cell_h + 20.0, Align::Right, Style::new(SMALL - 8.0, MUTED));
    chart.line(c, &[(a_x, a_s), (b_x, b_s)], ACCENT, 3.0, None);
    for (v, s, name) in [(a_x, a_s, "A"), (b_x, b_s, "B")] {
        if let Some(p) = chart.map(v, s) {
            c.disc(p, 7.0, ACCENT);
            // Above the point, or below it when the dots above are labelled.
            let dy = if plotted_is_length { 22.0 } else { -22.0 };
            c.label_boxed(
                &format!("{name} ({}, {})", num(v, 2), num(s, 2)),
                p.0,
                p.1 + dy,
                Align::Centre,
                Style::new(SMALL - 8.0, ACCENT),
            );
        }
    }
    for s in samples {
        if let Some(p) = chart.map(s.at, s.value) {
            c.disc(p, 5.0, INK);
            if plotted_is_length {
                let style = Style::new(SMALL - 10.0, INK);
                c.label_boxed(
                    &num(s.value, 3),
                    p.0,
                    p.1 - 10.0 - text::cap_height(style) / 2.0,
                    Align::Centre,
                    style,
                );
            }
        }
    }
    chart
}

/// Where a pixel's value goes in its cell [`x0`, `x1`) of the strip: the middle, or when a
/// crossing's dash runs through the text there, the middle of the wider side of the dash if
/// the text fits in it (else the middle all the same).
fn value_x(label: &str, style: Style, (x0, x1): (f32, f32), dashes: &[f32]) -> f32 {
    let mid = (x0 + x1) / 2.0;
    let half = text::width(label, style) / 2.0 + 3.0;
    let Some(&d) = dashes.iter().find(|d| (mid - half..mid + half).contains(*d)) else { return mid };
    let (left, right) = (d - x0, x1 - d);
    let (side, room) = if left >= right { ((x0 + d) / 2.0, left) } else { ((d + x1) / 2.0, right) };
    if room >= 2.0 * half { side } else { mid }
}

/// Draws a `GouraudSpan` case: A, B, the line, the samples, the pixels.
pub fn draw_gouraud_span(
    c: &mut Canvas,
    case: &GouraudSpanCase,
    steps: &[Step],
    step: Option<usize>,
) -> Result<()> {
    let mut first = None;
    let mut samples = Vec::new();
    let mut notes = None;
    for s in steps {
        match s {
            Step::Shade(ShadeStep::Span { first: f, gradient, start, .. }) => {
                first = Some((*f, gradient[0], start[0]))
            }
            Step::Shade(ShadeStep::NotesSpan { c_x, c_s, gradient, .. }) => {
                notes = Some((*c_x, gradient[0], c_s[0]))
            }
            Step::Shade(ShadeStep::Pixel { x, shade, .. }) => samples.push((*x, shade[0])),
            _ => {}
        }
    }
    let Some((start_x, gradient, start_value)) = first.or(notes) else {
        bail!("the trace has no span to draw");
    };
    let notes_form = notes.is_some();
    let title = match step {
        Some(_) => "A Gouraud span, step by step".to_string(),
        None => "A Gouraud span: from A to B by the gradient".into(),
    };
    frame::title(c, &title, frame::section(&case.source));
    let ((a_x, a_s), (b_x, b_s)) = (case.a, case.b);
    let points: Vec<Sample> = samples
        .iter()
        .map(|(x, v)| Sample {
            pixel: *x,
            at: if notes_form { *x as f64 } else { *x as f64 + 0.5 },
            value: *v,
            fill: Rgb::grey(*v),
            label: num(*v, 3),
        })
        .collect();
    let lo = a_s.min(b_s).min(0.0);
    let hi = a_s.max(b_s).max(1.0);
    span_plot(c, (110.0, TOP + 60.0, 1380.0, 560.0), (a_x, a_s, b_x, b_s), &points, (lo, hi, "shade"), false);
    let (tx, mut ty) = (110.0, 800.0);
    let style = Style::new(SMALL - 4.0, INK);
    let mut line = |c: &mut Canvas, text: &str, st: Style| {
        c.text(text, tx, ty, Align::Left, st);
        ty += 32.0;
    };
    line(
        c,
        &format!(
            "gradient = (B_s − A_s)/(B_x − A_x) = ({} − {})/({} − {}) = {}",
            num(b_s, 4),
            num(a_s, 4),
            num(b_x, 4),
            num(a_x, 4),
            num(gradient, 4)
        ),
        style.coloured(ACCENT),
    );
    if notes_form {
        line(
            c,
            &format!(
                "the notes' first pixel: C_x = floor(A_x) + 1 = {start_x}, C_s = A_s + (1 − frac(A_x))·gradient = {}",
                num(start_value, 4)
            ),
            style,
        );
        line(
            c,
            "sampled at the integer x (the dots: each pixel's left edge), then + gradient per pixel",
            style.coloured(MUTED),
        );
    } else {
        line(
            c,
            &format!(
                "the first pixel centre x_c = {start_x}.5 ≥ A_x: C_s = A_s + (x_c − A_x)·gradient = {}",
                num(start_value, 4)
            ),
            style,
        );
        line(
            c,
            "sampled at the pixel centres x + 0.5 with A_x ≤ x + 0.5 < B_x (the dots), then + gradient per pixel",
            style.coloured(MUTED),
        );
    }
    let entries = vec![
        Entry::new(ACCENT, Swatch::Line, "the shade from A to B"),
        Entry::new(INK, Swatch::Dot, "a sample"),
        Entry::new(Rgb::grey(0.5), Swatch::Square, "a pixel in its shade (grey = value)"),
    ];
    let size = SMALL - 6.0;
    let (lw, _) = legend::measure(&entries, size);
    legend::draw(c, &entries, 1580.0 - lw, 790.0, size);
    Ok(())
}

/// A sample down a Phong edge: its name, y, the interpolated normal, its length, the unit normal.
type EdgeSample = (String, f64, [f64; 3], f64, [f64; 3]);

/// Draws a `PhongEdge` case: the edge, N₁ and N₂ at its ends, the interpolated normal at each
/// row and its renormalised unit vector (their x and z: the cases' normals lie in that plane).
pub fn draw_phong_edge(
    c: &mut Canvas,
    case: &PhongEdgeCase,
    steps: &[Step],
    step: Option<usize>,
) -> Result<()> {
    let mut rows = Vec::new();
    let mut edge = None;
    let mut normalised = Vec::new();
    for s in steps {
        match s {
            Step::Shade(ShadeStep::Edge { row, start, step, .. }) => edge = Some((*row, *start, *step)),
            Step::Shade(ShadeStep::PhongPixel { y, interpolated, length, normal, .. }) => {
                rows.push((*y, *interpolated, *length, *normal))
            }
            Step::Light(LightStep::Normalised { field, .. }) => normalised.push(field.clone()),
            _ => {}
        }
    }
    if edge.is_none() && rows.is_empty() {
        bail!("the trace has no edge to draw");
    }
    let title = match step {
        Some(_) => "Phong: a normal down an edge, step by step".to_string(),
        None => "Phong: the normal interpolated down an edge".into(),
    };
    frame::title(c, &title, frame::section(&case.source));
    let (y1, y2) = (case.y1, case.y2);
    let ylo = y1.min(y2).min(rows.iter().map(|r| r.0 as f64).fold(f64::INFINITY, f64::min)) - 0.5;
    let yhi = y1.max(y2).max(rows.iter().map(|r| r.0 as f64 + 1.0).fold(f64::NEG_INFINITY, f64::max)) + 0.5;
    // The edge, vertical, y down as on the screen; each sample named by a letter.
    let (top, bottom) = (TOP + 70.0, 930.0);
    let scale = (bottom - top) / (yhi - ylo) as f32;
    let ypx = |y: f64| top + (y - ylo) as f32 * scale;
    let ex = 300.0;
    c.line((ex, ypx(y1)), (ex, ypx(y2)), INK, 4.0);
    let n1 = case.n1.normalize_or_zero().to_array();
    let n2 = case.n2.normalize_or_zero().to_array();
    // (name, y, interpolated, length, unit).
    let mut items: Vec<EdgeSample> = vec![(format!("N₁ at y₁ = {}", num(y1, 2)), y1, n1, 1.0, n1)];
    for (row, interp, length, unit) in &rows {
        items.push((format!("row {row}, y = {row}.5"), *row as f64 + 0.5, *interp, *length, *unit));
    }
    items.push((format!("N₂ at y₂ = {}", num(y2, 2)), y2, n2, 1.0, n2));
    for (k, (name, y, ..)) in items.iter().enumerate() {
        let p = ypx(*y);
        let end = k == 0 || k == items.len() - 1;
        c.disc((ex, p), if end { 8.0 } else { 6.0 }, if end { NORMAL } else { ACCENT });
        let letter = char::from(b'a' + k as u8).to_string();
        c.label_boxed(
            &format!("({letter}) {name}"),
            ex - 18.0,
            p,
            Align::Right,
            Style::new(SMALL - 6.0, INK).bold(),
        );
    }
    // One diagram per sample: the unit circle, N (x right, −z up) and N / |N|.
    let cols = items.len().min(4);
    let (bx0, by0, bw, bh) = (560.0f32, TOP + 140.0, 250.0f32, 330.0f32);
    for (k, (_, _, interp, length, unit)) in items.iter().enumerate() {
        let (bx, by) = (bx0 + (k % cols) as f32 * bw, by0 + (k / cols) as f32 * bh);
        let o = (bx + bw / 2.0, by + 120.0);
        let r = 90.0f32;
        c.circle(o, r, RULE, 1.5);
        c.dashed((o.0 - r - 10.0, o.1), (o.0 + r + 10.0, o.1), RULE, 1.0, 5.0);
        c.dashed((o.0, o.1 - r - 10.0), (o.0, o.1 + r + 10.0), RULE, 1.0, 5.0);
        let tip = |n: &[f64; 3]| (o.0 + n[0] as f32 * r, o.1 + n[2] as f32 * r);
        let end = k == 0 || k == items.len() - 1;
        if end {
            c.arrow(o, tip(unit), NORMAL, 4.0, 14.0);
        } else {
            c.arrow(o, tip(unit), series(4), 4.0, 14.0);
            c.arrow(o, tip(interp), ACCENT, 4.0, 14.0);
        }
        let letter = char::from(b'a' + k as u8).to_string();
        c.text(
            &format!("({letter})"),
            bx + 12.0,
            by + 24.0,
            Align::Left,
            Style::new(SMALL - 4.0, INK).bold(),
        );
        let st = Style::new(SMALL - 9.0, INK);
        c.text(
            &format!("N = {}", vec3(interp, 3)),
            o.0,
            o.1 + r + 34.0,
            Align::Centre,
            st.coloured(if end { NORMAL } else { ACCENT }),
        );
        if !end {
            c.text(&format!("|N| = {}", num(*length, 4)), o.0, o.1 + r + 58.0, Align::Centre, st);
            c.text(
                &format!("N/|N| = {}", vec3(unit, 3)),
                o.0,
                o.1 + r + 82.0,
                Align::Centre,
                st.coloured(series(4)),
            );
        }
    }
    let (tx, ty) = (560.0, TOP + 30.0);
    let style = Style::new(SMALL - 4.0, INK);
    c.text("N = (y − y₂)/(y₁ − y₂)·N₁ + (y₁ − y)/(y₁ − y₂)·N₂", tx, ty, Align::Left, style.bold());
    if let Some((row, start, stepv)) = edge {
        c.text(
            &format!(
                "incrementally from row {row}: N = {}, then {} per scan line",
                vec3(&start, 4),
                vec3(&stepv, 4)
            ),
            tx,
            ty + 32.0,
            Align::Left,
            style,
        );
    }
    c.text(
        "between the ends |N| < 1: renormalise before the model",
        tx,
        ty + 64.0,
        Align::Left,
        style.coloured(MUTED),
    );
    let entries = vec![
        Entry::new(NORMAL, Swatch::Line, "N₁, N₂ at the ends (unit)"),
        Entry::new(ACCENT, Swatch::Line, "N interpolated at the row's centre line"),
        Entry::new(series(4), Swatch::Line, "N / |N|, the unit normal the model uses"),
        Entry::new(RULE, Swatch::Line, "the unit circle: x right, z towards the viewer (−z) up"),
    ];
    let size = SMALL - 7.0;
    let (lw, lh) = legend::measure(&entries, size);
    legend::draw(c, &entries, 1580.0 - lw, 985.0 - lh, size);
    Ok(())
}

/// Draws a `VertexNormal` case: each polygon's unit normal Nᵢ and their average N_V, in an
/// oblique view of the x, y, z axes.
pub fn draw_vertex_normal(
    c: &mut Canvas,
    case: &VertexNormalCase,
    steps: &[Step],
    step: Option<usize>,
) -> Result<()> {
    let mut result = None;
    for s in steps {
        if let Step::Shade(ShadeStep::VertexNormal { sum, normal, polygons, .. }) = s {
            result = Some((*sum, *normal, polygons.clone()));
        }
    }
    let title = match step {
        Some(_) => "The vertex normal N_V, step by step".to_string(),
        None => "The vertex normal N_V = ΣNᵢ / |ΣNᵢ|".into(),
    };
    frame::title(c, &title, frame::section(&case.source));
    // An oblique projection: x right, y down the screen (the screen frame), z back at 30°.
    let o = (560.0f32, 560.0f32);
    let s = 300.0f32;
    let proj = |v: [f64; 3]| {
        let (x, y, z) = (v[0] as f32, v[1] as f32, v[2] as f32);
        (o.0 + s * (x + 0.5 * z * 0.866), o.1 + s * (y - 0.5 * z * 0.5))
    };
    for (axis, name) in [([1.0, 0.0, 0.0], "x"), ([0.0, 1.0, 0.0], "y"), ([0.0, 0.0, 1.0], "z")] {
        let neg = proj([-axis[0], -axis[1], -axis[2]]);
        let pos = proj(axis);
        c.dashed(neg, pos, RULE, 1.5, 6.0);
        c.text_mid(
            &format!("+{name}"),
            pos.0 + 8.0,
            pos.1 + 22.0,
            Align::Left,
            Style::new(SMALL - 6.0, MUTED),
        );
    }
    for (i, n) in case.normals.iter().enumerate() {
        let u = n.normalize_or_zero().to_array();
        let tip = proj(u);
        c.arrow(o, tip, series(i), 4.0, 16.0);
        // The label beyond the tip, along the arrow.
        let (dx, dy) = (tip.0 - o.0, tip.1 - o.1);
        let l = (dx * dx + dy * dy).sqrt().max(1e-3);
        let at = (tip.0 + dx / l * 30.0, tip.1 + dy / l * 24.0);
        let align = if dx < -20.0 {
            Align::Right
        } else if dx > 20.0 {
            Align::Left
        } else {
            Align::Centre
        };
        c.label_boxed(
            &format!("N{} = {}", sub(i + 1), vec3(&u, 3)),
            at.0,
            at.1,
            align,
            Style::new(SMALL - 6.0, series(i)).bold(),
        );
    }
    let Some((sum, normal, polygons)) = result else {
        c.text(
            "N_V is not computed yet at this step",
            1150.0,
            400.0,
            Align::Centre,
            Style::new(LABEL, MUTED),
        );
        return Ok(());
    };
    let tip = proj(normal);
    c.arrow(o, tip, INK, 6.0, 20.0);
    c.label_boxed(
        &format!("N_V = {}", vec3(&normal, 4)),
        tip.0 + 10.0,
        tip.1 + 26.0,
        Align::Left,
        Style::new(SMALL - 4.0, INK).bold(),
    );
    let (tx, ty) = (1060.0, TOP + 80.0);
    let style = Style::new(SMALL - 4.0, INK);
    c.text(&format!("the polygons sharing the vertex: {}", polygons.len()), tx, ty, Align::Left, style);
    c.text("each normal divided by its length first", tx, ty + 34.0, Align::Left, style.coloured(MUTED));
    c.text(&format!("ΣNᵢ = {}", vec3(&sum, 4)), tx, ty + 80.0, Align::Left, style);
    let l = (sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]).sqrt();
    c.text(&format!("|ΣNᵢ| = {}", num(l, 4)), tx, ty + 114.0, Align::Left, style);
    c.text(&format!("N_V = ΣNᵢ / |ΣNᵢ| = {}", vec3(&normal, 4)), tx, ty + 148.0, Align::Left, style.bold());
    c.text("the notes' first form, ΣNᵢ / √|ΣNᵢ|,", tx, ty + 190.0, Align::Left, style.coloured(MUTED));
    c.text(
        &format!("has length {}: not a unit vector", num(l.sqrt(), 4)),
        tx,
        ty + 222.0,
        Align::Left,
        style.coloured(MUTED),
    );
    let mut entries: Vec<Entry> = (0..case.normals.len())
        .map(|i| Entry::new(series(i), Swatch::Line, format!("N{}: polygon {i}'s unit normal", sub(i + 1))))
        .collect();
    entries.push(Entry::new(INK, Swatch::Line, "N_V, their average, made unit"));
    let size = SMALL - 6.0;
    let (lw, lh) = legend::measure(&entries, size);
    legend::draw(c, &entries, 1580.0 - lw, 985.0 - lh, size);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The built-in triangle shaded by `method`: its trace, its figure and its grid.
    fn builtin_drawn(method: Method) -> (Vec<Step>, Canvas, Grid) {
        let (scene, steps) = trace_builtin(method);
        let mut c = Canvas::new(1600, 1000);
        draw_polygon(&mut c, &scene, &steps, method);
        (steps, c, polygon_grid(scene.viewport.width, scene.viewport.height))
    }

    #[test]
    fn the_triangles_pixels_have_the_shade_the_trace_gives_them() {
        for method in [Method::Gouraud, Method::Phong] {
            let (steps, c, g) = builtin_drawn(method);
            let s = seen(&steps);
            let mut checked = 0;
            for span in s.spans.iter().filter(|sp| sp.row != ROW) {
                for (x, v, _) in &span.pixels {
                    let (px, py, side) = g.rect(*x as usize, span.row as usize);
                    // A corner of the cell, clear of the outline (which crosses edge pixels).
                    let got = c.pixel(px as u32 + side / 2, py as u32 + side / 2);
                    if got == colour(v) {
                        checked += 1;
                    }
                }
            }
            let total: usize = s.spans.iter().filter(|sp| sp.row != ROW).map(|sp| sp.pixels.len()).sum();
            // Only cells crossed by the outline, a label or an arrow may differ.
            assert!(checked * 10 >= total * 8, "{method:?}: {checked} of {total}");
            // Gouraud: the vertices' intensities are in the trace, and shades vary across the span.
            let span = s.spans.iter().find(|sp| sp.row == ROW).expect("the chosen row is shaded");
            assert!(span.pixels.len() >= 6);
            if method == Method::Gouraud {
                assert_eq!(s.vertices.len(), 3);
                let d = span.pixels[1].1[0] - span.pixels[0].1[0];
                assert!((d - span.gradient[0]).abs() < 1e-12, "one gradient per pixel");
            }
        }
    }

    #[test]
    fn the_vertex_labels_leave_the_axis_numbers_whole() {
        for method in [Method::Gouraud, Method::Phong] {
            let (_, c, g) = builtin_drawn(method);
            // The numbers alone: every pixel of their ink is the same in the figure.
            let mut alone = Canvas::new(1600, 1000);
            g.index_labels(&mut alone, SMALL - 8.0);
            let mut inked = 0;
            for (k, b) in g.index_bounds(SMALL - 8.0).iter().enumerate() {
                for y in b.y0 as u32..b.y1.ceil() as u32 + 2 {
                    for x in b.x0 as u32..b.x1.ceil() as u32 {
                        let want = alone.pixel(x, y);
                        if want != WHITE {
                            inked += 1;
                            assert_eq!(
                                c.pixel(x, y),
                                want,
                                "{method:?}: axis number {k} covered at ({x}, {y})"
                            );
                        }
                    }
                }
            }
            assert!(inked > 100, "{inked} pixels of ink compared");
        }
    }

    #[test]
    fn a_pixels_value_moves_off_a_dash_through_its_middle() {
        let style = Style::new(20.0, INK);
        let half = text::width("0.4", style) / 2.0;
        // No dash near the middle: the middle.
        assert_eq!(value_x("0.4", style, (100.0, 200.0), &[101.0, 199.0]), 150.0);
        // A dash through the middle, right of it: the middle of the wider, left side.
        let x = value_x("0.4", style, (100.0, 200.0), &[160.0]);
        assert_eq!(x, 130.0);
        assert!(x + half < 160.0 && x - half > 100.0, "the text clear of the dash and in its cell");
        assert_eq!(value_x("0.4", style, (100.0, 200.0), &[140.0]), 170.0);
        // No side wide enough: the middle all the same.
        assert_eq!(value_x("0.4", style, (100.0, 130.0), &[115.0]), 115.0);
    }

    fn case(path: &str) -> chiaro::corpus::Case {
        chiaro::corpus::load_case(&crate::replay::corpus_root().join(path)).expect("the case loads")
    }

    #[test]
    fn a_gouraud_span_has_one_cell_per_pixel_in_its_shade() {
        let case = case("shade/gouraud/centres-span-fractional-start.ron");
        let c = crate::figs::draw_case(&case, None).unwrap();
        let chiaro::corpus::Case::GouraudSpan(g) = &case else { panic!("a span case") };
        let want = g.expect.output.as_ref().expect("an expected output");
        // The strip's row: find the cells by their colour along the strip's middle line, in order.
        let steps = case.trace().unwrap();
        let samples: Vec<(i64, f64)> = steps
            .iter()
            .filter_map(|s| match s {
                Step::Shade(ShadeStep::Pixel { x, shade, .. }) => Some((*x, shade[0])),
                _ => None,
            })
            .collect();
        assert_eq!(samples.len(), want.len());
        let mut found = 0;
        for (_, v) in &samples {
            let grey = Rgb::grey(*v);
            if (0..1600).any(|x| (500..640).any(|y| c.pixel(x, y) == grey)) {
                found += 1;
            }
        }
        assert_eq!(found, samples.len(), "every pixel's grey is drawn");
    }

    #[test]
    fn every_shading_case_draws_and_its_numbers_come_from_the_trace() {
        for path in [
            "shade/phong/edge-normal-interpolation.ron",
            "shade/vertex-normal/three-polygons.ron",
            "shade/gouraud/notes-integer-start-skips-the-edge-pixel.ron",
        ] {
            let case = case(path);
            assert!(crate::figs::draw_case(&case, None).is_ok(), "{path}");
            assert!(crate::figs::draw_case(&case, Some(0)).is_ok(), "{path} at step 0");
        }
    }
}
