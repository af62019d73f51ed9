//! The figure of a colour case (`ColourConvert`, `ColourComplement`, `ColourMix`,
//! `ColourName`): the colour as a point in its model's solid — the HSV hexcone, the HLS double
//! hexcone, the RGB or CMY cube (YIQ, XYZ and xyY through the RGB cube they are defined on) —
//! with the library's answer beside it.

use anyhow::{Result, anyhow};
use chiaro::colour::{self, Model};
use chiaro::corpus::{Case, Family};
use chiaro::trace::NoTrace;

use crate::draw::frame::{self, LABEL, SMALL, TOP};
use crate::draw::palette::{INK, MUTED, Rgb};
use crate::draw::place::Bounds;
use crate::draw::text::{self, Style};
use crate::draw::{Align, Canvas};
use crate::figs::num;
use crate::figs::solids::{self, Frame3};

/// A triple as "(a, b, c)" with the model's letters: "H, S, V = (240, 1, 1)".
fn triple(m: Model, v: [f64; 3]) -> String {
    let [a, b, c] = m.letters();
    format!("{a}, {b}, {c} = ({}, {}, {})", num(v[0], 4), num(v[1], 4), num(v[2], 4))
}

/// The colour of a triple of `m`, for a marker.
fn shown(m: Model, v: [f64; 3]) -> Option<Rgb> {
    let rgb = colour::convert(m, Model::Rgb, v, &mut NoTrace).ok()?;
    Some(Rgb::from_unit(rgb[0], rgb[1], rgb[2]))
}

/// Which solid a model's points are shown in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Solid {
    Hexcone,
    DoubleHexcone { tektronix: bool },
    RgbCube,
    CmyCube,
}

fn solid_of(m: Model) -> Solid {
    match m {
        Model::Hsv => Solid::Hexcone,
        Model::Hls => Solid::DoubleHexcone { tektronix: false },
        Model::HlsTektronix => Solid::DoubleHexcone { tektronix: true },
        Model::Cmy => Solid::CmyCube,
        _ => Solid::RgbCube,
    }
}

/// Draws the solid in the left half and returns where each of `points` (triples of `m`) is.
fn draw_solid(c: &mut Canvas, m: Model, points: &[[f64; 3]]) -> Vec<(f32, f32)> {
    let solid = solid_of(m);
    match solid {
        Solid::Hexcone => {
            let f = Frame3 { foot: (430.0, 900.0), scale: 280.0, height: 520.0 };
            solids::hexcone(c, &f);
            points.iter().map(|p| f.at(p[1] * p[2], p[0], p[2])).collect()
        }
        Solid::DoubleHexcone { tektronix } => {
            let f = Frame3 { foot: (430.0, 930.0), scale: 280.0, height: 620.0 };
            let shift = if tektronix { 240.0 } else { 0.0 };
            solids::double_hexcone(c, &f, move |h| h + shift);
            points.iter().map(|p| f.at(p[2] * (1.0 - (2.0 * p[1] - 1.0).abs()), p[0], p[1])).collect()
        }
        Solid::RgbCube | Solid::CmyCube => {
            let cmy = solid == Solid::CmyCube;
            let at = solids::cube(c, (470.0, 780.0), 420.0, |p| {
                if cmy {
                    Rgb::from_unit(1.0 - p[0], 1.0 - p[1], 1.0 - p[2])
                } else {
                    Rgb::from_unit(p[0], p[1], p[2])
                }
            });
            let coords = |p: &[f64; 3]| {
                if cmy || m == Model::Rgb {
                    Some(*p)
                } else {
                    colour::convert(m, Model::Rgb, *p, &mut NoTrace).ok()
                }
            };
            points.iter().map(|p| coords(p).map_or((0.0, 0.0), &at)).collect()
        }
    }
}

/// The solid's name, for the figure.
fn solid_name(m: Model) -> &'static str {
    match solid_of(m) {
        Solid::Hexcone => "the HSV hexcone",
        Solid::DoubleHexcone { tektronix: false } => "the HLS double hexcone (red at 0°)",
        Solid::DoubleHexcone { tektronix: true } => "the HLS double hexcone (Tektronix: blue at 0°)",
        Solid::RgbCube => "the RGB cube",
        Solid::CmyCube => "the CMY cube",
    }
}

/// Draws a colour case: the points in the solid, the numbers beside; `None` for a case of
/// another family.
pub fn draw(c: &mut Canvas, case: &Case) -> Option<Result<()>> {
    let (title, model, points, lines): (String, Model, Vec<[f64; 3]>, Vec<String>) = match case {
        Case::ColourConvert(k) => {
            let out = match colour::convert(k.from, k.to, k.values, &mut NoTrace) {
                Ok(v) => v,
                Err(e) => return Some(Err(anyhow!("the conversion fails: {e}"))),
            };
            // The solid of the model that has one (HSV, HLS), else of the input's model.
            let (m, p) =
                if matches!(solid_of(k.to), Solid::RgbCube) { (k.from, k.values) } else { (k.to, out) };
            (
                format!("A colour converted from {} to {}", k.from.label(), k.to.label()),
                m,
                vec![p],
                vec![
                    format!("given: {}", triple(k.from, k.values)),
                    format!("computed: {}", triple(k.to, out)),
                ],
            )
        }
        Case::ColourComplement(k) => {
            let out = match colour::complement(k.model, k.values, &mut NoTrace) {
                Ok(v) => v,
                Err(e) => return Some(Err(anyhow!("the complement fails: {e}"))),
            };
            (
                format!("A complementary colour in {}", k.model.label()),
                k.model,
                vec![k.values, out],
                vec![
                    format!("the colour: {}", triple(k.model, k.values)),
                    format!("its complement: {}", triple(k.model, out)),
                ],
            )
        }
        Case::ColourName(k) => {
            let name = match k.run(&mut NoTrace) {
                Ok(n) => format!("{n:?}").to_lowercase(),
                Err(e) => return Some(Err(anyhow!("the case fails: {e}"))),
            };
            (
                format!("The notes' name of a colour in {}", k.model.label()),
                k.model,
                vec![k.values],
                vec![format!("the colour: {}", triple(k.model, k.values)), format!("its name: {name}")],
            )
        }
        Case::ColourMix(k) => {
            let pure = [k.hue.rem_euclid(360.0), 1.0, 1.0];
            let out = match k.run(&mut NoTrace) {
                Ok(o) => o,
                Err(e) => return Some(Err(anyhow!("the case fails: {e}"))),
            };
            let kind = format!("{:?}", k.kind).to_lowercase();
            (
                format!("A {kind} of the pure hue {}°", num(k.hue, 2)),
                Model::Hsv,
                vec![pure, out.hsv],
                vec![
                    format!("the pure hue: {}", triple(Model::Hsv, pure)),
                    format!("the {kind}: {}", triple(Model::Hsv, out.hsv)),
                ],
            )
        }
        _ => return None,
    };
    frame::title(c, &title, &frame::section(case.source()));
    let at = draw_solid(c, model, &points);
    let names = ["P", "Q"];
    // The line first, so that the names keep clear of it.
    if let [a, b] = at.as_slice() {
        c.dashed(*a, *b, INK, 2.5, 10.0);
    }
    for (k, (p, q)) in points.iter().zip(&at).enumerate() {
        solids::mark(c, *q, shown(model, *p).unwrap_or(INK));
        c.label_near(names[k % 2], *q, Style::new(LABEL, INK).bold(), &Bounds::new(20.0, TOP, 860.0, 990.0));
    }
    let (x, mut y) = (880.0, TOP + 80.0);
    c.text(&format!("in {}", solid_name(model)), x, y, Align::Left, Style::new(SMALL, MUTED));
    for (k, line) in lines.iter().enumerate() {
        y += 52.0;
        let style = text::fitted(line, Style::new(SMALL, INK), 1580.0 - x - 80.0);
        c.text(line, x + 70.0, y, Align::Left, style);
        c.text(names[k.min(points.len() - 1) % 2], x, y, Align::Left, Style::new(SMALL, INK).bold());
        if let Some(col) = points
            .get(k)
            .and_then(|p| shown(model, *p))
            .or_else(|| (k == 1).then(|| shown(model, points[0])).flatten())
        {
            c.fill_rect(x + 30.0, y - 22.0, 28.0, 26.0, col);
            c.stroke_rect(x + 30.0, y - 22.0, 28.0, 26.0, INK, 1.5);
        }
    }
    Some(Ok(()))
}
