//! The illumination model's terms, from an `Illuminate` case's trace (notes, Illumination
//! Models; Combined Diffuse & Specular Reflections with multiple light sources).
//!
//! For each point, three stacked bars (the R, G and B channels), each the ambient term, then
//! each light's diffuse and specular term; a line at the maximum 1, the raw sum's top, and a
//! swatch of the intensity kept within the maximum. A light behind the surface is listed
//! under its point, as are the Warn factors.

use anyhow::{Result, bail};
use chiaro::corpus::cases::light::IlluminateCase;
use chiaro::trace::{LightStep, Step};

use crate::draw::chart::{Axis, Chart};
use crate::draw::frame::{self, LABEL, SMALL, TOP};
use crate::draw::legend::{Entry, Swatch};
use crate::draw::palette::{ACCENT, INK, MUTED, Rgb, series};
use crate::draw::text::Style;
use crate::draw::{Align, Canvas};

/// What a bar segment is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Term {
    Ambient,
    Diffuse(usize),
    Specular(usize),
}

impl Term {
    fn colour(self) -> Rgb {
        match self {
            Term::Ambient => series(7),
            Term::Diffuse(l) => series(l % 7),
            Term::Specular(l) => series(l % 7).tint(0.55),
        }
    }

    fn label(self) -> String {
        match self {
            Term::Ambient => "ambient  ka·Ia·C".into(),
            Term::Diffuse(l) => format!("light {l}: diffuse  Ip·kd·(N·L)·C"),
            Term::Specular(l) => format!("light {l}: specular  Ip·ks·(V·R)ⁿ"),
        }
    }
}

/// One point's terms as the trace gives them.
#[derive(Debug, Default)]
struct Point {
    terms: Vec<(Term, [f64; 3])>,
    notes: Vec<String>,
    result: Option<[f64; 3]>,
}

fn group(steps: &[Step]) -> Vec<Point> {
    let mut points = vec![Point::default()];
    for step in steps {
        let Step::Light(s) = step else { continue };
        let p = points.last_mut().expect("one point at least");
        match s {
            LightStep::Ambient { term, .. } => p.terms.push((Term::Ambient, *term)),
            LightStep::Diffuse { light, term, .. } => p.terms.push((Term::Diffuse(*light), *term)),
            LightStep::Specular { light, term, .. } => p.terms.push((Term::Specular(*light), *term)),
            LightStep::Distributed { light, diffuse, specular, samples, lit } => {
                p.terms.push((Term::Diffuse(*light), *diffuse));
                p.terms.push((Term::Specular(*light), *specular));
                p.notes.push(format!("light {light}: {lit} of {samples} samples in front"));
            }
            LightStep::Behind { light, n_dot_l } => {
                p.notes.push(format!("light {light}: behind, N·L = {n_dot_l:.3}: no terms"))
            }
            LightStep::Spot { light, cos_phi, exponent, factor, cut } => p.notes.push(match cut {
                Some(c) => {
                    format!("light {light}: Warn, cut off by the {c:?} (cos φ = {cos_phi:.3})").to_lowercase()
                }
                None => format!("light {light}: Warn, cos^{exponent} φ = {factor:.3} (cos φ = {cos_phi:.3})"),
            }),
            LightStep::Normalised { field, length, .. } => {
                p.notes.push(format!("{field} normalised (length {length:.3})"))
            }
            LightStep::Sum { intensity, .. } => {
                p.result = Some(*intensity);
                points.push(Point::default());
            }
        }
    }
    if points.last().is_some_and(|p| p.terms.is_empty() && p.notes.is_empty()) {
        points.pop();
    }
    points
}

/// Draws the terms of each point of `case` from `steps` (the whole trace or a prefix).
pub fn draw(c: &mut Canvas, case: &IlluminateCase, steps: &[Step], step: Option<usize>) -> Result<()> {
    let points = group(steps);
    if points.is_empty() {
        bail!("the trace has no illumination steps to draw");
    }
    let title = match step {
        Some(_) => "The illumination model's terms, step by step".to_string(),
        None => "The illumination model's terms".to_string(),
    };
    frame::title(c, &title, &frame::section(&case.source));
    let top_sum = points
        .iter()
        .flat_map(|p| (0..3).map(move |ch| p.terms.iter().map(|t| t.1[ch]).sum::<f64>()))
        .fold(1.0f64, f64::max);
    let chart = Chart {
        left: 170.0,
        top: TOP + 70.0,
        width: 820.0,
        height: 600.0,
        x: Axis::linear(0.0, points.len() as f64, "").with_ticks(vec![]),
        y: Axis::linear(0.0, (top_sum * 1.1).max(1.1), "intensity per channel"),
    };
    chart.axes(c);
    let limit = chart.map(0.0, 1.0).expect("1 is on the axis");
    c.dashed(limit, (chart.left + chart.width, limit.1), ACCENT, 3.0, 12.0);
    c.text(
        "maximum 1",
        chart.left + chart.width - 8.0,
        limit.1 - 10.0,
        Align::Right,
        Style::new(SMALL, ACCENT),
    );

    let slot = chart.width / points.len() as f32;
    let bar = (slot / 5.0).min(90.0);
    let mut seen: Vec<Term> = Vec::new();
    let mut notes = Vec::new();
    for (k, p) in points.iter().enumerate() {
        let x0 = chart.left + slot * k as f32 + (slot - 3.0 * bar - 2.0 * bar * 0.25) / 2.0;
        for ch in 0..3 {
            let x = x0 + ch as f32 * bar * 1.25;
            let mut acc = 0.0;
            for (term, v) in &p.terms {
                let (lo, hi) = (acc, acc + v[ch].max(0.0));
                acc = hi;
                let (Some(a), Some(b)) = (chart.map(0.0, lo), chart.map(0.0, hi)) else { continue };
                c.fill_rect(x, b.1, bar, a.1 - b.1, term.colour());
                c.stroke_rect(x, b.1, bar, a.1 - b.1, INK, 1.0);
                if !seen.contains(term) {
                    seen.push(*term);
                }
            }
            let base = chart.map(0.0, 0.0).expect("0 is on the axis");
            c.text(
                ["R", "G", "B"][ch],
                x + bar / 2.0,
                base.1 + SMALL * 1.2,
                Align::Centre,
                Style::new(SMALL, INK),
            );
            if let Some(top) = chart.map(0.0, acc) {
                c.text(
                    &format!("{acc:.3}"),
                    x + bar / 2.0,
                    top.1 - 8.0,
                    Align::Centre,
                    Style::new(SMALL - 4.0, INK),
                );
            }
        }
        let mid = chart.left + slot * (k as f32 + 0.5);
        let base = chart.map(0.0, 0.0).expect("0 is on the axis").1;
        c.text(&format!("point {k}"), mid, base + SMALL * 2.6, Align::Centre, Style::new(LABEL, INK));
        if let Some(i) = p.result {
            let swatch = Rgb::from_unit(i[0], i[1], i[2]);
            c.fill_rect(mid - 50.0, base + SMALL * 3.3, 100.0, 34.0, swatch);
            c.stroke_rect(mid - 50.0, base + SMALL * 3.3, 100.0, 34.0, INK, 1.5);
            let text = format!("I = ({:.3}, {:.3}, {:.3})", i[0], i[1], i[2]);
            let style = crate::draw::text::fitted(&text, Style::new(SMALL, INK), slot - 16.0);
            c.text(&text, mid, base + SMALL * 3.3 + 64.0, Align::Centre, style);
        }
        for n in &p.notes {
            notes.push(if points.len() > 1 { format!("point {k}: {n}") } else { n.clone() });
        }
    }
    let entries: Vec<Entry> =
        seen.iter().map(|t| Entry::new(t.colour(), Swatch::Square, t.label())).collect();
    let (_, h) = crate::draw::legend::draw(c, &entries, 1030.0, chart.top, SMALL - 2.0);
    let mut y = chart.top + h + 50.0;
    for n in notes.iter().take(12) {
        let style = crate::draw::text::fitted(n, Style::new(SMALL - 4.0, MUTED), 1600.0 - 1030.0 - 20.0);
        c.text(n, 1030.0, y, Align::Left, style);
        y += SMALL * 1.2;
    }
    Ok(())
}
