//! A span taken apart: the chart of a value along x from A to B, the samples, the pixels as
//! cells under it; and the `GouraudSpan` cases drawn with it.

use anyhow::{Result, bail};
use chiaro::corpus::cases::shade::GouraudSpanCase;
use chiaro::trace::{ShadeStep, Step};

use crate::draw::chart::{Axis, Chart};
use crate::draw::frame::{self, SMALL, TOP};
use crate::draw::legend::{self, Entry, Swatch};
use crate::draw::palette::{ACCENT, INK, MUTED, RULE, Rgb};
use crate::draw::text::{self, Style};
use crate::draw::{Align, Canvas};
use crate::figs::num;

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
pub fn span_plot(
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
    frame::title(c, &title, &frame::section(&case.source));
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

#[cfg(test)]
mod tests {
    use super::super::tests::case;
    use super::*;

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
}
