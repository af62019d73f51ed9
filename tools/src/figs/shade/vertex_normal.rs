//! A `VertexNormal` case: the polygons' unit normals and their average N_V.

use anyhow::Result;
use chiaro::corpus::cases::shade::VertexNormalCase;
use chiaro::trace::{ShadeStep, Step};

use super::polygon::vertex_label_at;
use super::{sub, vec3};
use crate::draw::canvas::{label_bounds, text_mid_bounds};
use crate::draw::frame::{self, LABEL, SMALL, TOP};
use crate::draw::legend::{self, Entry, Swatch};
use crate::draw::palette::{INK, MUTED, RULE, series};
use crate::draw::place::{self, Bounds};
use crate::draw::text::Style;
use crate::draw::{Align, Canvas};
use crate::figs::num;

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
    frame::title(c, &title, &frame::section(&case.source));
    // An oblique projection: x right, y down the screen (the screen frame), z back at 30°.
    let o = (560.0f32, 560.0f32);
    let s = 300.0f32;
    let proj = |v: [f64; 3]| {
        let (x, y, z) = (v[0] as f32, v[1] as f32, v[2] as f32);
        (o.0 + s * (x + 0.5 * z * 0.866), o.1 + s * (y - 0.5 * z * 0.5))
    };
    // The axes and their names; then every arrow; then the arrows' labels, each placed clear
    // of the names and labels before it, on the canvas left of the notes, hiding as little
    // of the arrows as it can.
    let mut taken = Vec::new();
    let axis_style = Style::new(SMALL - 6.0, MUTED);
    let axes = [([1.0, 0.0, 0.0], "x"), ([0.0, 1.0, 0.0], "y"), ([0.0, 0.0, 1.0], "z")];
    for (axis, _) in axes {
        c.dashed(proj([-axis[0], -axis[1], -axis[2]]), proj(axis), RULE, 1.5, 6.0);
    }
    let mut arrows: Vec<((f32, f32), String, Style)> = Vec::new();
    for (i, n) in case.normals.iter().enumerate() {
        let u = n.normalize_or_zero().to_array();
        let tip = proj(u);
        c.arrow(o, tip, series(i), 4.0, 16.0);
        let style = Style::new(SMALL - 6.0, series(i)).bold();
        arrows.push((tip, format!("N{} = {}", sub(i + 1), vec3(&u, 3)), style));
    }
    if let Some((_, normal, _)) = &result {
        let tip = proj(*normal);
        c.arrow(o, tip, INK, 6.0, 20.0);
        arrows.push((tip, format!("N_V = {}", vec3(normal, 4)), Style::new(SMALL - 4.0, INK).bold()));
    }
    // The axes' names beside their ends, below or above, clear of the arrows drawn.
    for (axis, name) in axes {
        let pos = proj(axis);
        let name = format!("+{name}");
        let places = [
            (8.0, 22.0, Align::Left),
            (8.0, -22.0, Align::Left),
            (-8.0, 22.0, Align::Right),
            (-8.0, -22.0, Align::Right),
        ]
        .map(|(dx, dy, a)| (pos.0 + dx, pos.1 + dy, a));
        let (x, y, align) = *places
            .iter()
            .find(|p| c.is_clear(&text_mid_bounds(&name, p.0, p.1, p.2, axis_style)))
            .unwrap_or(&places[0]);
        c.text_mid(&name, x, y, align, axis_style);
        taken.push(text_mid_bounds(&name, x, y, align, axis_style));
    }
    let area = Bounds::new(8.0, TOP, 1040.0, 992.0);
    let marks: Vec<(f32, f32)> =
        arrows.iter().flat_map(|(tip, ..)| place::along(o, *tip, 8.0, &area)).collect();
    for (tip, text, style) in &arrows {
        // An arrow through the label costs more than any amount of arrow merely hidden.
        let cost = |b: &Bounds| {
            marks.iter().filter(|m| b.contains(**m)).count() + if c.crosses_line(b) { 10_000 } else { 0 }
        };
        let at = vertex_label_at(*tip, o, text, *style, &taken, &area, cost);
        if !c.crosses_line(&label_bounds(text, at.0, at.1, at.2, *style)) {
            taken.push(c.label_boxed(text, at.0, at.1, at.2, *style));
            continue;
        }
        // A long label may find every place round its tip across an arrow: then the clear
        // place nearest the tip, running right, left or centred, with a leader to the tip.
        let mut places: Vec<(f32, f32, Align)> = (-8..=8)
            .flat_map(|j| {
                [-120.0f32, -80.0, -40.0, 0.0, 40.0, 80.0, 120.0].into_iter().flat_map(move |dx| {
                    [Align::Left, Align::Right, Align::Centre]
                        .map(|a| (tip.0 + dx, tip.1 + 30.0 * j as f32, a))
                })
            })
            .collect();
        let gap = |p: &(f32, f32, Align)| {
            let b = label_bounds(text, p.0, p.1, p.2, *style);
            (tip.0.clamp(b.x0, b.x1) - tip.0).hypot(tip.1.clamp(b.y0, b.y1) - tip.1)
        };
        places.sort_by(|a, b| gap(a).total_cmp(&gap(b)));
        places.insert(0, at);
        taken.push(c.label_led(text, *tip, &places, *style, &area, 30.0));
    }
    let Some((sum, normal, polygons)) = result else {
        c.text(
            "N_V is not computed yet at this step",
            1060.0,
            TOP + 80.0,
            Align::Left,
            Style::new(LABEL, MUTED),
        );
        return Ok(());
    };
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
