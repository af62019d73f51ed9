//! The built-in Gouraud and Phong figures: one triangle of a built-in scene shaded as the
//! z-buffer's colour stage shades it, traced, its pixels, its vertices' values and one span
//! taken apart.

use std::ops::ControlFlow;

use chiaro::light::Overflow;
use chiaro::raster::Outline;
use chiaro::scene::Scene;
use chiaro::shade::{Method, PolygonShader, Shading, shade_pixels};
use chiaro::trace::{Recorder, ShadeStep, Step};

use super::span::{Sample, span_plot};
use super::{colour, signed, sub, vec3};
use crate::draw::canvas::label_bounds;
use crate::draw::cells::{Cell, Grid};
use crate::draw::frame::{SMALL, TOP};
use crate::draw::legend::{self, Entry, Swatch};
use crate::draw::palette::{ACCENT, INK, MUTED, NORMAL, RULE, Rgb};
use crate::draw::place::{self, Bounds};
use crate::draw::text::Style;
use crate::draw::{Align, Canvas};
use crate::figs::num;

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
    let shader = PolygonShader::new(method, &polygon, &shading.lights, &mut rec);
    let (w, h) = (scene.viewport.width, scene.viewport.height);
    let outline = Outline::new(&scene.polygons[0].vertices);
    let _ = shade_pixels(&mut [shader], &outline, w, h, &mut rec, |_, _, _| ControlFlow::Continue(()));
    (scene, rec.into_steps())
}

/// The colour of a pixel outside the polygon: Okabe–Ito's sky blue, three parts in four
/// white; a pale blue that no grey shade can be, so a highlight of full white never reads as a
/// hole in the polygon.
pub const OUTSIDE: Rgb = Rgb(213, 236, 249);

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

/// Where the label of the vertex (or arrow tip) at `q` goes: beside it, away from the
/// polygon's `centre` (the arrow's foot) first and then turned further round it, near then
/// farther, inside `area` (the grid: off the axis numbers) and clear of the `taken` boxes; of
/// those the one of least `cost`. When none is clear, beside it straight away from the
/// centre, kept inside the area.
pub(crate) fn vertex_label_at(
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
    (
        left.clamp(area.x0.max(8.0), (area.x1 - tw).max(area.x0.max(8.0))),
        at.1.clamp(area.y0 + 12.0, area.y1 - 12.0),
        Align::Left,
    )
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
        fill: shade[j * w as usize + i].as_ref().map_or(OUTSIDE, colour),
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
    // A and B above their points, or when an edge runs there, outwards beside or below.
    let ab_at: Vec<(f32, f32, Align)> = ab
        .iter()
        .enumerate()
        .map(|(k, (pt, name))| {
            let out = if k == 0 { -1.0 } else { 1.0 };
            let side = if k == 0 { Align::Right } else { Align::Left };
            let places = [
                (pt.0, pt.1 - 22.0, Align::Centre),
                (pt.0 + out * 12.0, pt.1 - 22.0, side),
                (pt.0 + out * 14.0, pt.1, side),
                (pt.0, pt.1 + 22.0, Align::Centre),
                (pt.0 + out * 12.0, pt.1 + 22.0, side),
            ];
            let clear = |p: &&(f32, f32, Align)| {
                let b = label_bounds(name, p.0, p.1, p.2, ab_style);
                b.within(&area) && !c.crosses_line(&b) && !taken.iter().any(|t| t.overlaps(&b))
            };
            *places.iter().find(clear).unwrap_or(&places[0])
        })
        .collect();
    for ((pt, name), at) in ab.iter().zip(&ab_at) {
        taken.push(Bounds::around(*pt, 8.0));
        taken.push(label_bounds(name, at.0, at.1, at.2, ab_style));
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
    for ((pt, name), at) in ab.iter().zip(&ab_at) {
        c.disc(*pt, 7.0, ACCENT);
        c.label_boxed(name, at.0, at.1, at.2, ab_style);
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
        entries.push(Entry::new(OUTSIDE, Swatch::Square, "a pixel outside the triangle"));
        if method != Method::Gouraud {
            entries.push(Entry::new(NORMAL, Swatch::Line, "a vertex normal (its x, y on the screen)"));
        }
        let size = SMALL - 8.0;
        let (lw, lh) = legend::measure(&entries, size);
        // Its foot just above the span's chart, clear of the steps written above it.
        legend::draw(c, &entries, 1580.0 - lw, TOP + 586.0 - lh, size);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::draw::palette::WHITE;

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
    fn a_highlight_never_looks_like_the_background() {
        for method in [Method::Gouraud, Method::Phong] {
            let (steps, c, g) = builtin_drawn(method);
            let s = seen(&steps);
            // The brightest pixel the trace shaded, and a pixel outside the triangle.
            let brightest =
                s.spans.iter().flat_map(|sp| sp.pixels.iter()).map(|p| colour(&p.1)).max_by_key(|c| c.0);
            let brightest = brightest.expect("shaded pixels");
            let (x, y, side) = g.rect(0, g.rows - 1);
            let outside = c.pixel(x as u32 + side / 2, y as u32 + side / 2);
            assert_eq!(outside, OUTSIDE, "{method:?}: the bottom-left pixel is outside the triangle");
            for sp in &s.spans {
                for p in &sp.pixels {
                    let shade = colour(&p.1);
                    assert_ne!(
                        shade, OUTSIDE,
                        "{method:?}: pixel {} of row {} looks like the outside",
                        p.0, sp.row
                    );
                }
            }
            if method == Method::Phong {
                assert_eq!(brightest, WHITE, "Phong's highlight reaches full white");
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
}
