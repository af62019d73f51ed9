//! A scene seen from the side: its x–z section along one row's centre line (notes, Depth Sorts,
//! tests (d) and (e), which ask on which side of a polygon's plane another lies; Depth Buffer,
//! the depths compared along one projection ray).
//!
//! Each polygon is cut by the plane y = row + ½: the crossings of its edges with that line,
//! paired by parity (a non-convex polygon gives several pieces), are segments in x and z,
//! straight because the polygon is planar. Its plane's trace across the whole width is drawn
//! thin and dashed behind them, so a reader sees which polygons lie wholly on one side of
//! another's plane. Up is towards the viewer in either depth convention.

use chiaro::scene::{DepthConvention, Scene};

use crate::draw::frame::SMALL;
use crate::draw::palette::{INK, MUTED, RULE, series};
use crate::draw::place::{self, Bounds};
use crate::draw::text::Style;
use crate::draw::{Align, Canvas};
use crate::figs::num;

/// A segment in the section: (x, z) at each end.
pub type Piece = ((f64, f64), (f64, f64));

/// Where the row's centre line `y` cuts polygon `vertices` (screen x, y, z): the pieces inside
/// it, by parity of the edge crossings (an edge counts for y in its half-open span, so a vertex
/// on the line is crossed once).
pub fn cut(vertices: &[glam::DVec3], y: f64) -> Vec<Piece> {
    let n = vertices.len();
    let mut crossings: Vec<(f64, f64)> = Vec::new();
    let mut flat: Vec<Piece> = Vec::new(); // edges lying along the line itself
    for i in 0..n {
        let (a, b) = (vertices[i], vertices[(i + 1) % n]);
        if a.y == b.y {
            if a.y == y {
                flat.push(((a.x, a.z), (b.x, b.z)));
            }
            continue;
        }
        let (lo, hi) = if a.y < b.y { (a, b) } else { (b, a) };
        if lo.y <= y && y < hi.y {
            let t = (y - lo.y) / (hi.y - lo.y);
            crossings.push((lo.x + (hi.x - lo.x) * t, lo.z + (hi.z - lo.z) * t));
        }
    }
    crossings.sort_by(|p, q| p.0.total_cmp(&q.0).then(p.1.total_cmp(&q.1)));
    let mut out: Vec<Piece> = crossings.chunks_exact(2).map(|p| (p[0], p[1])).collect();
    out.extend(flat);
    out
}

/// The row whose centre line crosses the most polygons (the nearest the middle among equals):
/// the section that shows the most.
pub fn busiest_row(scene: &Scene) -> u32 {
    let h = scene.viewport.height.max(1);
    let crossed =
        |j: u32| scene.polygons.iter().filter(|p| !cut(&p.vertices, f64::from(j) + 0.5).is_empty()).count();
    let middle = f64::from(h - 1) / 2.0;
    (0..h)
        .max_by(|&a, &b| {
            crossed(a)
                .cmp(&crossed(b))
                .then((f64::from(b) - middle).abs().total_cmp(&(f64::from(a) - middle).abs()))
        })
        .unwrap_or(0)
}

/// A mark on the section: a point (x, z) with its label (a depth tested at the current pixel).
pub struct Mark {
    /// Across.
    pub x: f64,
    /// The depth.
    pub z: f64,
    /// Its label.
    pub label: String,
}

/// What the section shows beyond the polygons.
#[derive(Default)]
pub struct Extras {
    /// A projection ray at this x (a pixel's centre), drawn from the viewer through every depth.
    pub ray: Option<f64>,
    /// Points on it.
    pub marks: Vec<Mark>,
}

/// The section's map from (x, z) to the canvas: x across as on the screen, nearer up.
struct Axes {
    rect: (f32, f32, f32, f32),
    x: (f64, f64),
    z: (f64, f64),
    near_is_small: bool,
}

impl Axes {
    fn at(&self, x: f64, z: f64) -> (f32, f32) {
        let (rx, ry, rw, rh) = self.rect;
        let u = ((x - self.x.0) / (self.x.1 - self.x.0)) as f32;
        let v = ((z - self.z.0) / (self.z.1 - self.z.0)) as f32;
        let v = if self.near_is_small { v } else { 1.0 - v };
        (rx + u * rw, ry + v * rh)
    }
}

/// Draws the section of `scene` along row `row` into `rect` (x, y, width, height: the plot, its
/// caption above it and its axis numbers outside it), each polygon in the colour and dash of its
/// series and named beside its cut.
pub fn draw(c: &mut Canvas, scene: &Scene, row: u32, rect: (f32, f32, f32, f32), extras: &Extras) {
    let y = f64::from(row) + 0.5;
    let w = f64::from(scene.viewport.width.max(1));
    let zs = scene.polygons.iter().flat_map(|p| p.vertices.iter().map(|v| v.z));
    let (zlo, zhi) = zs.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), z| (lo.min(z), hi.max(z)));
    let (zlo, zhi) = if zlo.is_finite() { (zlo, zhi) } else { (0.0, 1.0) };
    let pad = ((zhi - zlo) * 0.12).max(0.25);
    let axes = Axes {
        rect,
        x: (0.0, w),
        z: (zlo - pad, zhi + pad),
        near_is_small: scene.depth == DepthConvention::NearIsSmall,
    };
    let (rx, ry, rw, rh) = rect;
    let small = Style::new(SMALL - 8.0, MUTED);
    let caption = format!("side view along row {row} (y = {}): x across, depth z, the viewer up", num(y, 1));
    let style = crate::draw::text::fitted(&caption, Style::new(SMALL - 6.0, INK), rw);
    c.text(&caption, rx, ry - 12.0, Align::Left, style);
    c.stroke_rect(rx, ry, rw, rh, RULE, 1.0);
    let area = Bounds::new(rx, ry, rx + rw, ry + rh);
    let clip = (rx, ry, rx + rw, ry + rh);
    // The planes' traces, then the polygons' cuts over them.
    for (i, p) in scene.polygons.iter().enumerate() {
        // The depth every method uses (edge-on polygons have none: no trace to draw).
        let Some(depth) = chiaro::raster::DepthPlane::from_vertices(&p.vertices) else { continue };
        let (z0, z1) = (depth.at(0.0, y), depth.at(w, y));
        if let Some((a, b)) = crate::draw::view::clip_segment(axes.at(0.0, z0), axes.at(w, z1), clip) {
            c.dashed(a, b, series(i).tint(0.4), 1.5, 5.0);
        }
    }
    let mut taken: Vec<Bounds> = Vec::new();
    let mut lines: Vec<(f32, f32)> = Vec::new();
    let mut names = Vec::new();
    for (i, p) in scene.polygons.iter().enumerate() {
        for (a, b) in cut(&p.vertices, y) {
            let (pa, pb) = (axes.at(a.0, a.1), axes.at(b.0, b.1));
            if let Some((pa, pb)) = crate::draw::view::clip_segment(pa, pb, clip) {
                c.polyline(&[pa, pb], series(i), 5.0, crate::draw::palette::dash(i).map(|d| d * 0.6));
                lines.extend(place::along(pa, pb, 4.0, &area));
                names.push((p.id.clone(), pa, pb));
            }
        }
    }
    if let Some(x) = extras.ray {
        // From the viewer (up) away through every depth.
        let (px, _) = axes.at(x, axes.z.0);
        c.arrow((px, ry + 2.0), (px, ry + rh - 2.0), INK, 2.0, 14.0);
        lines.extend(place::along((px, ry), (px, ry + rh), 4.0, &area));
        for m in &extras.marks {
            let at = axes.at(m.x, m.z);
            c.disc(at, 6.0, INK);
            lines.push(at);
        }
    }
    // Names beside their cuts, then the marks' labels, clear of the lines and of each other.
    let name_style = Style::new(SMALL - 6.0, INK).bold();
    for (id, pa, pb) in names {
        let places = place::beside_segment(pa, pb);
        if let Some(b) = place_label(c, &id, name_style, &places, &mut taken, &area, &lines) {
            lines.extend([(b.x0, b.y0), (b.x1, b.y1)]);
        }
    }
    for m in &extras.marks {
        let at = axes.at(m.x, m.z);
        let places: Vec<(f32, f32, Align)> = [0.0, -24.0, 24.0, -44.0, 44.0]
            .into_iter()
            .flat_map(|dy| [(at.0 - 14.0, at.1 + dy, Align::Right), (at.0 + 14.0, at.1 + dy, Align::Left)])
            .collect();
        place_label(c, &m.label, small.coloured(INK), &places, &mut taken, &area, &lines);
    }
    // The axes: x under the plot, depth at its left, and which way the viewer is.
    for x in [0.0, w] {
        let (px, _) = axes.at(x, axes.z.0);
        c.text(&format!("x = {}", num(x, 2)), px, ry + rh + 22.0, Align::Centre, small);
    }
    let ends = if zhi - zlo > 1e-9 { vec![zlo, zhi] } else { vec![zlo] };
    for z in ends {
        let (_, py) = axes.at(0.0, z);
        c.text_mid(&format!("z = {}", num(z, 2)), rx - 8.0, py, Align::Right, small);
    }
}

/// Places a boxed label at the first of `places` inside `area`, clear of `taken` and across no
/// line drawn, hiding the fewest points of `lines`; nothing when none is clear. Returns its box.
fn place_label(
    c: &mut Canvas,
    text: &str,
    style: Style,
    places: &[(f32, f32, Align)],
    taken: &mut Vec<Bounds>,
    area: &Bounds,
    lines: &[(f32, f32)],
) -> Option<Bounds> {
    let places: Vec<&(f32, f32, Align)> = places
        .iter()
        .filter(|p| !c.crosses_line(&crate::draw::canvas::label_bounds(text, p.0, p.1, p.2, style)))
        .collect();
    let boxes: Vec<Bounds> =
        places.iter().map(|p| crate::draw::canvas::label_bounds(text, p.0, p.1, p.2, style)).collect();
    let hidden = |b: &Bounds| lines.iter().filter(|p| b.contains(**p)).count();
    let k = place::best(&boxes, taken, area, hidden)?;
    let b = c.label_boxed(text, places[k].0, places[k].1, places[k].2, style);
    taken.push(b);
    Some(b)
}
