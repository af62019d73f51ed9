//! The figure of a CIE case: the chromaticity diagram with the case's white point, its
//! colours and what the library finds for them — the dominant wavelength (or, past the purple
//! line, the complementary one), a complement, a gamut triangle, a mixing line, the spectral
//! points.

use anyhow::{Context, Result, anyhow};
use chiaro::colour::cie::locus::locus_at;
use chiaro::colour::cie::{Dominance, Gamut, WhitePoint, complement, dominant_wavelength};
use chiaro::corpus::Case;
use chiaro::corpus::cases::cie::{Primaries, Tristimulus, White};
use chiaro::trace::NoTrace;
use glam::{DVec2, DVec3};

use crate::draw::chart::Chart;
use crate::draw::frame::{self, LABEL, SMALL, TOP};
use crate::draw::palette::{INK, series};
use crate::draw::place::Bounds;
use crate::draw::text::{self, Style};
use crate::draw::{Align, Canvas};
use crate::figs::cie::{locus, pt};
use crate::figs::num;

/// The case's white as the library's white point.
fn white_point(w: White) -> Result<WhitePoint> {
    Ok(match w {
        White::C => WhitePoint::C,
        White::D65 => WhitePoint::D65,
        White::E => WhitePoint::E,
        White::Custom(x, y) => WhitePoint::custom(x, y).context("white")?,
    })
}

/// The chromaticity of X, Y, Z (`None` for a sum of 0).
fn xy_of(v: DVec3) -> Option<DVec2> {
    let sum = v.x + v.y + v.z;
    (sum.abs() > 1e-12).then(|| DVec2::new(v.x / sum, v.y / sum))
}

fn gamut(p: Primaries) -> Result<Gamut> {
    match p {
        Primaries::CieRgb => Ok(Gamut::CIE_RGB),
        Primaries::Ntsc => Ok(Gamut::NTSC),
        Primaries::Custom(r, g, b) => Gamut::new(r, g, b).context("primaries"),
    }
}

/// The diagram's plotting area, where its labels go.
fn area_of(chart: &Chart) -> Bounds {
    Bounds::new(chart.left, chart.top, chart.left + chart.width, chart.top + chart.height)
}

/// A point of the case, named, ringed, in a series colour.
fn point(c: &mut Canvas, chart: &Chart, p: DVec2, name: &str, k: usize) {
    let at = pt(chart, p);
    c.disc(at, 9.0, series(k));
    c.circle(at, 9.0, INK, 2.0);
    c.label_near(name, at, Style::new(LABEL - 4.0, series(k)).bold(), &area_of(chart));
}

/// The dominant (or complementary) wavelength construction of `colour` from `white`; the
/// lines that say what was found.
fn construction(c: &mut Canvas, chart: &Chart, colour: DVec2, white: WhitePoint) -> Vec<String> {
    let w = pt(chart, white.xy());
    match dominant_wavelength(colour, white, &mut NoTrace) {
        Ok(Dominance::Dominant { wavelength_nm, purity, locus_point }) => {
            c.arrow(w, pt(chart, locus_point), series(3), 3.5, 20.0);
            vec![
                format!("dominant wavelength {} nm", num(wavelength_nm, 1)),
                format!("excitation purity {}", num(purity, 3)),
            ]
        }
        Ok(Dominance::Complementary { wavelength_nm, purity, purple_point, locus_point }) => {
            c.line(w, pt(chart, purple_point), series(4), 3.5);
            c.dashed(w, pt(chart, locus_point), series(4), 3.5, 12.0);
            vec![
                "the ray meets the purple line: no dominant wavelength".into(),
                format!("complementary wavelength {} nm", num(wavelength_nm, 1)),
                format!("excitation purity {}", num(purity, 3)),
            ]
        }
        Ok(Dominance::White) => vec!["the colour is the white point itself".into()],
        Err(e) => vec![format!("no dominant wavelength: {e}")],
    }
}

/// Draws a CIE case; `None` for a case of another family.
pub fn draw(c: &mut Canvas, case: &Case) -> Option<Result<()>> {
    let title = match case {
        Case::CieChromaticity(_) => "A colour's chromaticity on the CIE diagram",
        Case::CieSpectral(_) => "Spectral colours on the CIE diagram",
        Case::CieDominant(_) => "Dominant wavelength and purity",
        Case::CieLight(_) => "The properties of light of a colour",
        Case::CieComplement(_) => "A complementary colour through the white point",
        Case::CieGamut(_) => "A colour gamut on the CIE diagram",
        Case::CieMix(_) => "Mixing two colours along their line",
        Case::CieRgbSystem(_) => "Colours of an RGB system on the CIE diagram",
        _ => return None,
    };
    frame::title(c, title, &frame::section(case.source()));
    let (chart, _) = locus(c);
    let mut lines: Vec<String> = Vec::new();
    let mut white = None;
    let result: Result<()> = (|| {
        match case {
            Case::CieChromaticity(k) => {
                let xy = match k.colour {
                    Tristimulus::Xyz(x, y, z) => xy_of(DVec3::new(x, y, z)),
                    Tristimulus::Xyy(x, y, _) => Some(DVec2::new(x, y)),
                };
                let xy = xy.ok_or_else(|| anyhow!("X + Y + Z = 0: the colour has no chromaticity"))?;
                point(c, &chart, xy, "P", 0);
                lines.push(format!("P: x = {}, y = {}", num(xy.x, 4), num(xy.y, 4)));
            }
            Case::CieSpectral(k) => {
                for (i, nm) in k.wavelengths_nm.iter().enumerate() {
                    if let Some(p) = locus_at(*nm) {
                        point(c, &chart, p, &format!("{} nm", num(*nm, 1)), i % 7);
                        lines.push(format!("{} nm: x = {}, y = {}", num(*nm, 1), num(p.x, 4), num(p.y, 4)));
                    } else {
                        lines.push(format!("{} nm: not on the locus (360–699 nm)", num(*nm, 1)));
                    }
                }
            }
            Case::CieDominant(k) => {
                let w = white_point(k.white)?;
                white = Some(w);
                lines.extend(construction(c, &chart, k.colour, w));
                point(c, &chart, k.colour, "P", 0);
            }
            Case::CieLight(k) => {
                let w = white_point(k.white)?;
                white = Some(w);
                let xy =
                    xy_of(k.xyz).ok_or_else(|| anyhow!("X + Y + Z = 0: the colour has no chromaticity"))?;
                lines.extend(construction(c, &chart, xy, w));
                point(c, &chart, xy, "P", 0);
                lines.push(format!("brightness (Y) {}", num(k.xyz.y, 4)));
            }
            Case::CieComplement(k) => {
                let w = white_point(k.white)?;
                white = Some(w);
                let comp = complement(k.colour, w, &mut NoTrace)?;
                c.dashed(pt(&chart, k.colour), pt(&chart, comp.point), series(4), 3.5, 12.0);
                point(c, &chart, k.colour, "P", 0);
                point(c, &chart, comp.point, "Q", 4);
                lines.push(format!(
                    "the complement Q = ({}, {})",
                    num(comp.point.x, 4),
                    num(comp.point.y, 4)
                ));
                lines.push(format!(
                    "mixed {} : {} (of X + Y + Z) they give the white",
                    num(comp.proportions[0], 3),
                    num(comp.proportions[1], 3)
                ));
            }
            Case::CieGamut(k) => {
                let g = gamut(k.primaries)?;
                let tri: Vec<(f32, f32)> = g.primaries().iter().map(|&p| pt(&chart, p)).collect();
                c.stroke_polygon(&tri, series(0), 4.0, None);
                for (p, n) in g.primaries().iter().zip(["R", "G", "B"]) {
                    c.label_near(n, pt(&chart, *p), Style::new(LABEL, series(0)).bold(), &area_of(&chart));
                }
                for (i, p) in k.points.iter().enumerate() {
                    let name = format!("P{}", i + 1);
                    point(c, &chart, *p, &name, 1 + i % 6);
                    lines.push(format!("{name} = ({}, {})", num(p.x, 4), num(p.y, 4)));
                }
            }
            Case::CieMix(k) => {
                c.line(pt(&chart, k.a), pt(&chart, k.b), series(2), 3.5);
                point(c, &chart, k.a, "A", 0);
                point(c, &chart, k.b, "B", 1);
                point(c, &chart, k.point, "P", 2);
                lines.push("P lies on the line from A to B: a mixture of the two".into());
            }
            Case::CieRgbSystem(k) => {
                for (i, v) in k.xyz.iter().enumerate() {
                    if let Some(xy) = xy_of(*v) {
                        point(c, &chart, xy, &format!("P{}", i + 1), i % 7);
                    }
                }
            }
            _ => {}
        }
        Ok(())
    })();
    if let Err(e) = result {
        return Some(Err(e));
    }
    let w = white.unwrap_or(WhitePoint::C);
    let at = pt(&chart, w.xy());
    c.disc(at, 8.0, INK);
    c.label_near("white", at, Style::new(SMALL, INK).bold(), &area_of(&chart));
    let (x, mut y) = (940.0, TOP + 70.0);
    let style = Style::new(SMALL - 2.0, INK);
    let wl = format!("white: x = {}, y = {}", num(w.xy().x, 4), num(w.xy().y, 4));
    c.text(&wl, x, y, Align::Left, style);
    for line in lines.iter().take(20) {
        y += SMALL * 1.5;
        c.text(line, x, y, Align::Left, text::fitted(line, style, 1580.0 - x));
    }
    Some(Ok(()))
}
