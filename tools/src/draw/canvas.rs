//! The canvas: a tiny-skia pixmap on a white background, and the strokes and fills a figure is
//! made of (lines, dashed lines, arrows, polygons, circles, rectangles, text).
//!
//! Data cells are filled without anti-aliasing on whole pixels ([`Canvas::cell`]), so a cell's
//! pixels have exactly its colour and a test can read them back; everything else is
//! anti-aliased.

use anyhow::Result;
use tiny_skia::{FillRule, Paint, PathBuilder, Pixmap, Rect, Stroke, StrokeDash, Transform};

use super::palette::{Rgb, WHITE};
use super::place::Bounds;
use super::text::{self, Align, Style};

/// A figure being drawn.
pub struct Canvas {
    pixmap: Pixmap,
    /// Every piece of text drawn, with its box: what the label test reads back.
    labels: Vec<Label>,
    /// Every straight stroke at least [`MARKED_WIDTH`] wide (an edge, an axis, an arrow's
    /// shaft), as its two ends: what the label test checks text against.
    strokes: Vec<((f32, f32), (f32, f32))>,
}

/// The narrowest stroke the label test keeps text off: thinner ones (grid rules, dashed guides)
/// may run under a label's box.
pub const MARKED_WIDTH: f32 = 2.0;

/// A piece of text drawn on the canvas and the box it takes (a boxed label's white box).
#[derive(Debug, Clone, PartialEq)]
pub struct Label {
    /// The text.
    pub text: String,
    /// Its box.
    pub bounds: Bounds,
}

fn paint(colour: Rgb, anti_alias: bool) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color(colour.skia());
    p.anti_alias = anti_alias;
    p
}

fn stroke(width: f32, dash: Option<f32>) -> Stroke {
    let mut s = Stroke { width, ..Stroke::default() };
    if let Some(d) = dash {
        s.dash = StrokeDash::new(vec![d, d * 0.8], 0.0);
    }
    s
}

impl Canvas {
    /// A white canvas of `width` × `height` pixels (both at least 1).
    pub fn new(width: u32, height: u32) -> Canvas {
        let mut pixmap = Pixmap::new(width.max(1), height.max(1)).expect("a non-empty pixmap");
        pixmap.fill(WHITE.skia());
        Canvas { pixmap, labels: Vec::new(), strokes: Vec::new() }
    }

    /// The width in pixels.
    pub fn width(&self) -> u32 {
        self.pixmap.width()
    }

    /// The height in pixels.
    pub fn height(&self) -> u32 {
        self.pixmap.height()
    }

    /// The pixels, RGBA row by row (to tell two pictures apart without encoding them).
    pub fn data(&self) -> &[u8] {
        self.pixmap.data()
    }

    /// The pixels, RGBA row by row, taken out of the canvas.
    pub fn into_data(self) -> Vec<u8> {
        self.pixmap.take()
    }

    /// The colour of pixel (x, y) (white outside the canvas).
    pub fn pixel(&self, x: u32, y: u32) -> Rgb {
        match self.pixmap.pixel(x, y) {
            Some(p) => {
                let c = p.demultiply();
                Rgb(c.red(), c.green(), c.blue())
            }
            None => WHITE,
        }
    }

    /// A straight line.
    pub fn line(&mut self, a: (f32, f32), b: (f32, f32), colour: Rgb, width: f32) {
        self.polyline(&[a, b], colour, width, None);
    }

    /// A dashed line (dash length `dash` pixels).
    pub fn dashed(&mut self, a: (f32, f32), b: (f32, f32), colour: Rgb, width: f32, dash: f32) {
        self.polyline(&[a, b], colour, width, Some(dash));
    }

    /// An open polyline, solid or dashed.
    pub fn polyline(&mut self, points: &[(f32, f32)], colour: Rgb, width: f32, dash: Option<f32>) {
        self.mark_strokes(points, false, width);
        self.stroke_path(path(points, false), colour, width, dash);
    }

    /// Records the segments through `points` (closed if asked) of a stroke `width` wide.
    fn mark_strokes(&mut self, points: &[(f32, f32)], close: bool, width: f32) {
        if width < MARKED_WIDTH || points.len() < 2 {
            return;
        }
        self.strokes.extend(points.windows(2).map(|w| (w[0], w[1])));
        if close && points.len() > 2 {
            self.strokes.push((points[points.len() - 1], points[0]));
        }
    }

    /// An arrow from `a` to `b`, its head at `b` (`head` pixels long).
    pub fn arrow(&mut self, a: (f32, f32), b: (f32, f32), colour: Rgb, width: f32, head: f32) {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = (dx * dx + dy * dy).sqrt();
        if len < 1e-3 {
            return;
        }
        let (ux, uy) = (dx / len, dy / len);
        // Stop the shaft inside the head so the tip stays sharp.
        let shaft_end = (b.0 - ux * head * 0.8, b.1 - uy * head * 0.8);
        self.line(a, shaft_end, colour, width);
        let back = (b.0 - ux * head, b.1 - uy * head);
        let half = head * 0.45;
        let tri = [b, (back.0 - uy * half, back.1 + ux * half), (back.0 + uy * half, back.1 - ux * half)];
        self.fill_polygon(&tri, colour);
    }

    /// A filled polygon (non-zero rule), anti-aliased.
    pub fn fill_polygon(&mut self, points: &[(f32, f32)], colour: Rgb) {
        self.fill_path(path(points, true), colour);
    }

    /// A filled polygon without anti-aliasing: tiles of a surface laid edge to edge (the colour
    /// solids' faces), which anti-aliasing would leave with faint seams between them.
    pub fn fill_tile(&mut self, points: &[(f32, f32)], colour: Rgb) {
        if let Some(path) = path(points, true) {
            self.pixmap.fill_path(
                &path,
                &paint(colour, false),
                FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
    }

    /// A polygon's outline.
    pub fn stroke_polygon(&mut self, points: &[(f32, f32)], colour: Rgb, width: f32, dash: Option<f32>) {
        self.mark_strokes(points, true, width);
        self.stroke_path(path(points, true), colour, width, dash);
    }

    /// A polygon's outline, only the part inside `within` (a figure's grid, which a polygon
    /// may reach beyond): closed as [`Canvas::stroke_polygon`] when it lies inside, else edge
    /// by edge, each clipped.
    pub fn stroke_polygon_within(
        &mut self,
        points: &[(f32, f32)],
        colour: Rgb,
        width: f32,
        dash: Option<f32>,
        within: &Bounds,
    ) {
        if points.iter().all(|p| within.grow(0.5).contains(*p)) {
            return self.stroke_polygon(points, colour, width, dash);
        }
        let clip = (within.x0, within.y0, within.x1, within.y1);
        for k in 0..points.len() {
            if let Some((a, b)) = super::view::clip_segment(points[k], points[(k + 1) % points.len()], clip) {
                self.polyline(&[a, b], colour, width, dash);
            }
        }
    }

    /// A filled circle.
    pub fn disc(&mut self, centre: (f32, f32), radius: f32, colour: Rgb) {
        self.fill_path(PathBuilder::from_circle(centre.0, centre.1, radius.max(0.1)), colour);
    }

    /// A circle's outline.
    pub fn circle(&mut self, centre: (f32, f32), radius: f32, colour: Rgb, width: f32) {
        self.stroke_path(PathBuilder::from_circle(centre.0, centre.1, radius.max(0.1)), colour, width, None);
    }

    /// Strokes a path (nothing for `None`, a degenerate one), anti-aliased: every outline above.
    fn stroke_path(&mut self, path: Option<tiny_skia::Path>, colour: Rgb, width: f32, dash: Option<f32>) {
        if let Some(path) = path {
            self.pixmap.stroke_path(
                &path,
                &paint(colour, true),
                &stroke(width, dash),
                Transform::identity(),
                None,
            );
        }
    }

    /// Fills a path (non-zero rule; nothing for `None`), anti-aliased: every filled shape above.
    fn fill_path(&mut self, path: Option<tiny_skia::Path>, colour: Rgb) {
        if let Some(path) = path {
            self.pixmap.fill_path(
                &path,
                &paint(colour, true),
                FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
    }

    /// An arc of a circle from angle `a0` to `a1` (radians, counter-clockwise on screen, 0 along +x).
    pub fn arc(&mut self, centre: (f32, f32), radius: f32, a0: f32, a1: f32, colour: Rgb, width: f32) {
        let n = 48;
        let pts: Vec<(f32, f32)> = (0..=n)
            .map(|k| {
                let a = a0 + (a1 - a0) * k as f32 / n as f32;
                (centre.0 + radius * a.cos(), centre.1 - radius * a.sin())
            })
            .collect();
        self.polyline(&pts, colour, width, None);
    }

    /// A filled rectangle, anti-aliased (for decoration; data cells use [`Canvas::cell`]).
    pub fn fill_rect(&mut self, x: f32, y: f32, w: f32, h: f32, colour: Rgb) {
        if let Some(r) = Rect::from_xywh(x, y, w, h) {
            self.pixmap.fill_rect(r, &paint(colour, true), Transform::identity(), None);
        }
    }

    /// A rectangle's outline.
    pub fn stroke_rect(&mut self, x: f32, y: f32, w: f32, h: f32, colour: Rgb, width: f32) {
        self.stroke_polygon(&[(x, y), (x + w, y), (x + w, y + h), (x, y + h)], colour, width, None);
    }

    /// A data cell: whole pixels [x, x + w) × [y, y + h) set to exactly `colour`.
    pub fn cell(&mut self, x: i32, y: i32, w: u32, h: u32, colour: Rgb) {
        if let Some(r) = Rect::from_xywh(x as f32, y as f32, w as f32, h as f32) {
            self.pixmap.fill_rect(r, &paint(colour, false), Transform::identity(), None);
        }
    }

    /// Sets every pixel of the box [x0, x1) × [y0, y1) for which `colour(x, y)` (sampled at the
    /// pixel's centre) gives a colour; used for the colour solids and the chromaticity diagram.
    pub fn shade(
        &mut self,
        x0: i32,
        y0: i32,
        x1: i32,
        y1: i32,
        mut colour: impl FnMut(f32, f32) -> Option<Rgb>,
    ) {
        let (w, h) = (self.width() as i32, self.height() as i32);
        let data = self.pixmap.data_mut();
        for y in y0.max(0)..y1.min(h) {
            for x in x0.max(0)..x1.min(w) {
                if let Some(c) = colour(x as f32 + 0.5, y as f32 + 0.5) {
                    let i = 4 * (y * w + x) as usize;
                    data[i..i + 4].copy_from_slice(&[c.0, c.1, c.2, 255]);
                }
            }
        }
    }

    /// Text with its baseline at `y`.
    pub fn text(&mut self, s: &str, x: f32, y: f32, align: Align, style: Style) {
        let cap = text::cap_height(style);
        self.text_mid(s, x, y - cap / 2.0, align, style);
    }

    /// Text centred vertically on `y` (the middle of a capital letter at `y`).
    pub fn text_mid(&mut self, s: &str, x: f32, y: f32, align: Align, style: Style) {
        self.record(s, text_mid_bounds(s, x, y, align, style));
        let baseline = y + text::cap_height(style) / 2.0;
        text::draw(&mut self.pixmap, s, x, baseline, align, style);
    }

    /// Text on a white box (a label that stays readable over lines and fills); the box is
    /// [`label_bounds`], returned for the labels placed after it to avoid.
    pub fn label_boxed(&mut self, s: &str, x: f32, y: f32, align: Align, style: Style) -> Bounds {
        let (x0, y0, w, h) = label_rect(s, x, y, align, style);
        self.fill_rect(x0, y0, w, h, WHITE);
        let baseline = y + text::cap_height(style) / 2.0;
        text::draw(&mut self.pixmap, s, x, baseline, align, style);
        let b = Bounds::new(x0, y0, x0 + w, y0 + h);
        self.record(s, b);
        b
    }

    /// A boxed label beside the point `at`: the first of a ring of places round it (right,
    /// above, left, below and between, near then farther) whose box stays inside `area`,
    /// overlaps no text drawn so far and lies across no line; the nearest place when none is
    /// free. Returns its box.
    pub fn label_near(&mut self, s: &str, at: (f32, f32), style: Style, area: &Bounds) -> Bounds {
        let places = ring(at);
        self.label_clear(s, at, &places, style, area)
    }

    /// A boxed label at the first of `places` whose box stays inside `area`, clear of the
    /// point `at` it names, of every text drawn so far and of every line at least
    /// [`MARKED_WIDTH`] wide; the first place when none is. Returns its box.
    pub fn label_clear(
        &mut self,
        s: &str,
        at: (f32, f32),
        places: &[(f32, f32, Align)],
        style: Style,
        area: &Bounds,
    ) -> Bounds {
        let mark = Bounds::around(at, 8.0);
        let free = |p: &(f32, f32, Align)| {
            let b = label_bounds(s, p.0, p.1, p.2, style);
            b.within(area) && !b.overlaps(&mark) && self.is_clear(&b)
        };
        let p = places.iter().copied().find(free).unwrap_or(places[0]);
        self.label_boxed(s, p.0, p.1, p.2, style)
    }

    /// [`Canvas::label_clear`], and when the label had to go farther than `gap` from its
    /// point, a thin leader from the point to the label's box (too thin to count as a line).
    pub fn label_led(
        &mut self,
        s: &str,
        at: (f32, f32),
        places: &[(f32, f32, Align)],
        style: Style,
        area: &Bounds,
        gap: f32,
    ) -> Bounds {
        let b = self.label_clear(s, at, places, style, area);
        let near = (at.0.clamp(b.x0, b.x1), at.1.clamp(b.y0, b.y1));
        let (lx, ly) = (near.0 - at.0, near.1 - at.1);
        let far = (lx * lx + ly * ly).sqrt();
        if far > gap + 4.0 {
            let from = (at.0 + lx / far * 14.0, at.1 + ly / far * 14.0);
            self.line(from, near, super::palette::MUTED, 1.5);
        }
        b
    }

    /// Whether a label's box `b` would lie across a line at least [`MARKED_WIDTH`] wide drawn
    /// so far (by more than the two pixels [`Canvas::line_problems`] forgives).
    pub fn crosses_line(&self, b: &Bounds) -> bool {
        let inner = b.grow(-2.0);
        self.strokes.iter().any(|l| super::place::crosses(l.0, l.1, &inner))
    }

    /// Whether a label's box `b` is free: over no text drawn so far and across no line.
    pub fn is_clear(&self, b: &Bounds) -> bool {
        !self.labels.iter().any(|t| t.bounds.overlaps(b)) && !self.crosses_line(b)
    }

    fn record(&mut self, s: &str, bounds: Bounds) {
        if !s.trim().is_empty() {
            self.labels.push(Label { text: s.to_string(), bounds });
        }
    }

    /// Every piece of text drawn so far, in order.
    pub fn labels(&self) -> &[Label] {
        &self.labels
    }

    /// What is wrong with the text of the figure, one line each: a label that leaves the
    /// canvas, or two labels whose boxes overlap (by more than a pixel each way, so text set
    /// line under line does not count). Empty for a good figure.
    pub fn label_problems(&self) -> Vec<String> {
        let canvas = Bounds::new(0.0, 0.0, self.width() as f32, self.height() as f32);
        let mut out = Vec::new();
        for (i, a) in self.labels.iter().enumerate() {
            if !a.bounds.within(&canvas.grow(0.5)) {
                out.push(format!("{:?} leaves the canvas: {:?}", a.text, a.bounds));
            }
            for b in &self.labels[i + 1..] {
                if a.bounds.grow(-1.0).overlaps(&b.bounds.grow(-1.0)) {
                    out.push(format!("{:?} {:?} overlaps {:?} {:?}", a.text, a.bounds, b.text, b.bounds));
                }
            }
        }
        out
    }

    /// The labels that lie across a stroke at least [`MARKED_WIDTH`] wide, drawn before or
    /// after them (an edge under a label's white box, or a line through its letters), one line
    /// each. Text in a box a stroke only touches (by less than two pixels) does not count.
    pub fn line_problems(&self) -> Vec<String> {
        let mut out = Vec::new();
        for l in &self.labels {
            let b = l.bounds.grow(-2.0);
            if let Some(s) = self.strokes.iter().find(|s| super::place::crosses(s.0, s.1, &b)) {
                out.push(format!(
                    "{:?} {:?} lies across a line from {:?} to {:?}",
                    l.text, l.bounds, s.0, s.1
                ));
            }
        }
        out
    }

    /// The figure as PNG bytes (through the commands' one encoder, `output::write_png`).
    pub fn png(&self) -> Result<Vec<u8>> {
        let rgba: Vec<u8> = self
            .pixmap
            .pixels()
            .iter()
            .flat_map(|p| {
                let c = p.demultiply();
                [c.red(), c.green(), c.blue(), c.alpha()]
            })
            .collect();
        let mut out = Vec::new();
        let (w, h) = (self.pixmap.width(), self.pixmap.height());
        crate::output::write_png(&mut out, w, h, crate::output::PngPixels::Rgba, &rgba)?;
        Ok(out)
    }
}

/// A ring of places for a label round the point `at`: right, above, left, below and between,
/// near then farther (anchor and alignment).
pub fn ring(at: (f32, f32)) -> Vec<(f32, f32, Align)> {
    let mut places = Vec::new();
    for r in [22.0f32, 36.0, 54.0, 76.0, 100.0] {
        for k in 0..8 {
            let a = (k as f32 * 45.0 - 45.0).to_radians();
            let (dx, dy) = (a.cos(), -a.sin());
            places.push((at.0 + r * dx, at.1 + r * dy * 0.9, Align::away(dx, 0.3)));
        }
    }
    places
}

/// The white box [`Canvas::label_boxed`] draws under `s` centred vertically on `y`.
pub fn label_bounds(s: &str, x: f32, y: f32, align: Align, style: Style) -> Bounds {
    let (x0, y0, w, h) = label_rect(s, x, y, align, style);
    Bounds::new(x0, y0, x0 + w, y0 + h)
}

/// The label's box as left, top, width, height.
fn label_rect(s: &str, x: f32, y: f32, align: Align, style: Style) -> (f32, f32, f32, f32) {
    let (left, w, h) = extent(s, x, align, style);
    let pad = style.size * 0.18;
    (left - pad, y - h / 2.0 - pad * 1.4, w + 2.0 * pad, h + pad * 2.8)
}

/// The box of `s` drawn by [`Canvas::text_mid`] at (`x`, `y`): its advance across, a capital
/// letter's height down (descenders, rare in labels, hang below it).
pub fn text_mid_bounds(s: &str, x: f32, y: f32, align: Align, style: Style) -> Bounds {
    let (left, w, h) = extent(s, x, align, style);
    Bounds::new(left, y - h / 2.0, left + w, y + h / 2.0)
}

/// The left edge, the width and the cap height of `s` anchored at `x`.
fn extent(s: &str, x: f32, align: Align, style: Style) -> (f32, f32, f32) {
    let w = text::width(s, style);
    let left = match align {
        Align::Left => x,
        Align::Centre => x - w / 2.0,
        Align::Right => x - w,
    };
    (left, w, text::cap_height(style))
}

/// A path through `points` (closed if asked); `None` for fewer than two points.
fn path(points: &[(f32, f32)], close: bool) -> Option<tiny_skia::Path> {
    let (first, rest) = points.split_first()?;
    if rest.is_empty() {
        return None;
    }
    let mut pb = PathBuilder::new();
    pb.move_to(first.0, first.1);
    for p in rest {
        pb.line_to(p.0, p.1);
    }
    if close {
        pb.close();
    }
    pb.finish()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::draw::palette::{ACCENT, INK};

    #[test]
    fn cells_are_pixel_exact_and_the_rest_stays_white() {
        let mut c = Canvas::new(40, 30);
        c.cell(10, 5, 7, 4, ACCENT);
        for y in 0..30 {
            for x in 0..40 {
                let inside = (10..17).contains(&x) && (5..9).contains(&y);
                assert_eq!(c.pixel(x, y), if inside { ACCENT } else { WHITE }, "({x}, {y})");
            }
        }
    }

    #[test]
    fn shapes_draw_where_they_are_asked_to() {
        let mut c = Canvas::new(100, 100);
        c.fill_polygon(&[(10.0, 10.0), (60.0, 10.0), (10.0, 60.0)], INK);
        assert_eq!(c.pixel(20, 20), INK);
        assert_eq!(c.pixel(55, 55), WHITE);
        c.arrow((50.0, 90.0), (90.0, 90.0), ACCENT, 3.0, 12.0);
        assert_eq!(c.pixel(85, 90), ACCENT);
        c.disc((80.0, 30.0), 6.0, INK);
        assert_eq!(c.pixel(80, 30), INK);
        // Degenerate input draws nothing and does not panic.
        c.arrow((5.0, 5.0), (5.0, 5.0), INK, 2.0, 10.0);
        c.polyline(&[(1.0, 1.0)], INK, 2.0, None);
        assert!(c.png().unwrap().starts_with(b"\x89PNG"));
    }
}
