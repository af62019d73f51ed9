//! A `PhongEdge` case: a normal interpolated down an edge and renormalised.

use anyhow::{Result, bail};
use chiaro::corpus::cases::shade::PhongEdgeCase;
use chiaro::trace::{LightStep, ShadeStep, Step};

use super::vec3;
use crate::draw::frame::{self, SMALL, TOP};
use crate::draw::legend::{self, Entry, Swatch};
use crate::draw::palette::{ACCENT, INK, MUTED, NORMAL, RULE, series};
use crate::draw::text::Style;
use crate::draw::{Align, Canvas};
use crate::figs::num;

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
    frame::title(c, &title, &frame::section(&case.source));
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
    // The samples' names in their order down the edge, each at least a line below the one
    // before (a row's centre line can lie next to an end), joined to its dot when moved.
    let mut order: Vec<usize> = (0..items.len()).collect();
    order.sort_by(|a, b| items[*a].1.total_cmp(&items[*b].1));
    let mut last = f32::NEG_INFINITY;
    for k in order {
        let (name, y, ..) = &items[k];
        let p = ypx(*y);
        let end = k == 0 || k == items.len() - 1;
        c.disc((ex, p), if end { 8.0 } else { 6.0 }, if end { NORMAL } else { ACCENT });
        let letter = char::from(b'a' + k as u8).to_string();
        let ly = p.max(last + 30.0);
        if ly > p + 1.0 {
            c.line((ex - 8.0, p), (ex - 18.0, ly), MUTED, 1.5);
        }
        c.label_boxed(
            &format!("({letter}) {name}"),
            ex - 18.0,
            ly,
            Align::Right,
            Style::new(SMALL - 6.0, INK).bold(),
        );
        last = ly;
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
            // An interpolated normal longer than 1.2 (a row beyond the ends, where it is
            // extrapolated) is drawn at 1.2 in its direction, inside its diagram: its length
            // is written under it.
            let long = (*length as f32 / 1.2).max(1.0);
            let (to, at) = (tip(interp), o);
            c.arrow(o, (at.0 + (to.0 - at.0) / long, at.1 + (to.1 - at.1) / long), ACCENT, 4.0, 14.0);
        }
        let letter = char::from(b'a' + k as u8).to_string();
        c.text(
            &format!("({letter})"),
            bx + 12.0,
            by + 24.0,
            Align::Left,
            Style::new(SMALL - 4.0, INK).bold(),
        );
        // Each line within its diagram's column (three negative components are wide).
        let mut write = |text: String, dy: f32, colour| {
            let st = crate::draw::text::fitted(&text, Style::new(SMALL - 9.0, colour), bw - 12.0);
            c.text(&text, o.0, o.1 + r + dy, Align::Centre, st);
        };
        write(format!("N = {}", vec3(interp, 3)), 34.0, if end { NORMAL } else { ACCENT });
        if !end {
            write(format!("|N| = {}", num(*length, 4)), 58.0, INK);
            write(format!("N/|N| = {}", vec3(unit, 3)), 82.0, series(4));
        }
    }
    let (tx, ty) = (560.0, TOP + 30.0);
    let style = Style::new(SMALL - 4.0, INK);
    c.text("N = (y − y₂)/(y₁ − y₂)·N₁ + (y₁ − y)/(y₁ − y₂)·N₂", tx, ty, Align::Left, style.bold());
    if let Some((row, start, stepv)) = edge {
        let line = format!(
            "incrementally from row {row}: N = {}, then {} per scan line",
            vec3(&start, 4),
            vec3(&stepv, 4)
        );
        c.text(&line, tx, ty + 32.0, Align::Left, crate::draw::text::fitted(&line, style, 1580.0 - tx));
    }
    let renormalise =
        "between the ends |N| < 1, beyond them (extrapolated) it can pass 1: renormalise before the model";
    let muted = crate::draw::text::fitted(renormalise, style.coloured(MUTED), 1580.0 - tx);
    c.text(renormalise, tx, ty + 64.0, Align::Left, muted);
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
