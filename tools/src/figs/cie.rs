//! The CIE chromaticity diagram (notes, CIE Chromaticity Diagram; RGB Colour Model's table of
//! primaries): the spectral locus with wavelength labels, the purple line, Illuminant C, the
//! CIE RGB and NTSC gamut triangles, a dominant-wavelength construction (O seen from C meets
//! the locus at its dominant wavelength) and a complementary pair D, E through C.
//!
//! Every point comes from `chiaro::colour::cie` (the 1931 2° observer's locus, the white point,
//! the gamuts of the notes' table, `dominant_wavelength`, `complement`). The fill inside the
//! locus is only an impression of the colours (xyY with Y = 1 shown through the sRGB matrix,
//! scaled to the brightest channel and lightened so the labels stay readable).

use chiaro::colour::cie::locus::locus_at;
use chiaro::colour::cie::{Dominance, Gamut, WhitePoint, complement, dominant_wavelength, spectral_locus};
use chiaro::trace::NoTrace;
use glam::{DVec2, DVec3};

use crate::draw::canvas::{label_bounds, text_mid_bounds};
use crate::draw::chart::{Axis, Chart};
use crate::draw::frame::{LABEL, SMALL, TOP};
use crate::draw::legend::{self, Entry, Swatch};
use crate::draw::palette::{INK, MUTED, Rgb, series};
use crate::draw::place::{self, Bounds};
use crate::draw::text::{self, Style};
use crate::draw::{Align, Canvas};

/// The diagram's axes: x in [0, 0.8], y in [0, 0.9], one scale for both.
pub fn chart() -> Chart {
    let unit = 800.0f32;
    let tick = |n: usize| (0..=n).map(|k| k as f64 / 10.0).collect::<Vec<_>>();
    Chart {
        left: 150.0,
        top: TOP + 30.0,
        width: 0.86 * unit,
        height: 0.94 * unit,
        x: Axis::linear(-0.08, 0.78, "x").with_ticks(tick(7)),
        y: Axis::linear(-0.06, 0.88, "y").with_ticks(tick(8)),
    }
}

/// The wavelengths labelled on the locus.
pub const LABELLED: [f64; 14] =
    [470.0, 480.0, 490.0, 500.0, 510.0, 520.0, 530.0, 540.0, 550.0, 560.0, 570.0, 580.0, 600.0, 700.0];

/// The colour O of the dominant-wavelength construction, and D of the complementary pair.
pub const O: (f64, f64) = (0.42, 0.45);
/// D: light of 485 nm.
pub const D_NM: f64 = 485.0;

/// Linear sRGB of X, Y, Z (IEC 61966-2-1's matrix): how the figures show a colour of light.
pub fn linear_srgb(xyz: DVec3) -> DVec3 {
    DVec3::new(
        3.2406 * xyz.x - 1.5372 * xyz.y - 0.4986 * xyz.z,
        -0.9689 * xyz.x + 1.8758 * xyz.y + 0.0415 * xyz.z,
        0.0557 * xyz.x - 0.2040 * xyz.y + 1.0570 * xyz.z,
    )
}

/// An impression of the colour at chromaticity (x, y).
fn impression(x: f64, y: f64) -> Rgb {
    let lin = linear_srgb(DVec3::new(x / y, 1.0, (1.0 - x - y) / y)).max(DVec3::ZERO);
    let (r, g, b) = (lin.x, lin.y, lin.z);
    let m = r.max(g).max(b).max(1e-9);
    let gamma = |c: f64| (c / m).powf(1.0 / 2.2);
    Rgb::from_unit(gamma(r), gamma(g), gamma(b)).tint(0.35)
}

pub fn pt(chart: &Chart, p: DVec2) -> (f32, f32) {
    chart.map(p.x, p.y).unwrap_or((0.0, 0.0))
}

/// The wavelengths labelled beside the locus's crowded violet and red ends, each with a
/// leader line to its point: placed where they fit, clear of each other.
pub const ENDS: [f64; 7] = [380.0, 440.0, 460.0, 590.0, 620.0, 650.0, 690.0];

/// Where the horizontal line at `y` crosses the closed polygon `pts` (the last point joined to
/// the first), left to right.
fn crossings(pts: &[DVec2], y: f64) -> Vec<f64> {
    let mut xs: Vec<f64> = (0..pts.len())
        .filter_map(|i| {
            let (a, b) = (pts[i], pts[(i + 1) % pts.len()]);
            ((a.y <= y) != (b.y <= y)).then(|| a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x))
        })
        .collect();
    xs.sort_by(f64::total_cmp);
    xs
}

/// The diagram's ground: the impression of the colours, the axes, the spectral locus with its
/// wavelengths and the purple line. Returns the chart and the boxes taken by its labels.
pub fn locus(c: &mut Canvas) -> (Chart, Vec<Bounds>) {
    let chart = chart();
    let (l, t, w, h) = (chart.left, chart.top, chart.width, chart.height);
    let locus = spectral_locus();
    // The visible region, row by row: where each row crosses the locus closed by the purple
    // line (even-odd), the same region `is_visible` tests point by point, found once a row.
    let closed: Vec<DVec2> = locus.iter().map(|p| p.xy).collect();
    let mut row = (f32::NAN, Vec::new());
    c.shade(l as i32, t as i32, (l + w) as i32, (t + h) as i32, |px, py| {
        let x = chart.x.min + (px - l) as f64 / w as f64 * (chart.x.max - chart.x.min);
        let y = chart.y.min + (1.0 - (py - t) as f64 / h as f64) * (chart.y.max - chart.y.min);
        if row.0 != py {
            row = (py, crossings(&closed, y));
        }
        let inside = row.1.iter().filter(|cx| **cx < x).count() % 2 == 1;
        (y > 0.0 && inside).then(|| impression(x, y))
    });
    chart.axes(c);
    let pts: Vec<(f32, f32)> = locus.iter().map(|p| pt(&chart, p.xy)).collect();
    c.polyline(&pts, INK, 3.5, None);
    let (violet, red) = (locus[0].xy, locus[locus.len() - 1].xy);
    c.dashed(pt(&chart, violet), pt(&chart, red), INK, 3.0, 12.0);
    let mut taken: Vec<Bounds> = pts.iter().map(|p| Bounds::around(*p, 3.0)).collect();
    let mid = pt(&chart, (violet + red) / 2.0);
    taken.push(c.label_boxed("purple line", mid.0 + 20.0, mid.1 + 26.0, Align::Left, Style::new(SMALL, INK)));

    // Wavelength labels, outwards from the white point.
    let white = WhitePoint::C.xy();
    let style = Style::new(SMALL - 2.0, INK);
    for nm in LABELLED {
        let Some(p) = locus_at(nm) else { continue };
        let dir = (p - white).normalize_or_zero();
        let at = pt(&chart, p);
        let tick_end = (at.0 + 14.0 * dir.x as f32, at.1 - 14.0 * dir.y as f32);
        c.line(at, tick_end, INK, 2.5);
        c.disc(at, 4.5, INK);
        let lab = (at.0 + 34.0 * dir.x as f32, at.1 - 30.0 * dir.y as f32);
        let align = if dir.x > 0.3 {
            Align::Left
        } else if dir.x < -0.3 {
            Align::Right
        } else {
            Align::Centre
        };
        let text = format!("{nm}");
        c.text_mid(&text, lab.0, lab.1, align, style);
        taken.push(text_mid_bounds(&text, lab.0, lab.1, align, style).grow(2.0));
    }
    // The crowded ends: each label out along its direction, turned and pushed farther until
    // it is clear, joined to its point by a leader.
    let area = Bounds::new(l, t, l + w, t + h);
    let small = Style::new(SMALL - 6.0, INK);
    for nm in ENDS {
        let Some(p) = locus_at(nm) else { continue };
        let dir = (p - white).normalize_or_zero();
        let at = pt(&chart, p);
        let text = format!("{nm}");
        let mut places = Vec::new();
        for r in [40.0f32, 62.0, 85.0, 110.0, 140.0] {
            for turn in [0.0f32, 18.0, -18.0, 36.0, -36.0, 54.0, -54.0] {
                let (sin, cos) = turn.to_radians().sin_cos();
                let d =
                    (dir.x as f32 * cos - (-dir.y as f32) * sin, dir.x as f32 * sin + (-dir.y as f32) * cos);
                places.push((at.0 + r * d.0, at.1 + r * d.1));
            }
        }
        let boxes: Vec<Bounds> =
            places.iter().map(|q| label_bounds(&text, q.0, q.1, Align::Centre, small)).collect();
        let Some(i) = place::best(&boxes, &taken, &area, |_| 0) else { continue };
        let q = places[i];
        // The leader runs to the label's middle; the label's white box covers its end.
        c.line(at, q, MUTED, 1.5);
        c.disc(at, 3.5, INK);
        taken.push(c.label_boxed(&text, q.0, q.1, Align::Centre, small));
    }
    (chart, taken)
}

/// The diagram.
pub fn diagram(c: &mut Canvas) {
    let (chart, mut taken) = locus(c);
    let white = WhitePoint::C.xy();

    // The gamuts of the notes' table.
    // The CIE RGB triangle's edges lie along the locus (R to G) and nearly on the purple line
    // (B to R): a white halo under each triangle keeps them visible over those lines.
    for (k, g) in [Gamut::CIE_RGB, Gamut::NTSC].iter().enumerate() {
        let tri: Vec<(f32, f32)> = g.primaries().iter().map(|&p| pt(&chart, p)).collect();
        let dash = if k == 1 { Some(14.0) } else { None };
        c.stroke_polygon(&tri, crate::draw::palette::WHITE, 9.0, dash);
        c.stroke_polygon(&tri, series(k), 4.0, dash);
    }
    // The locus and the purple line again, thin, over the triangles: both lines show where
    // they coincide.
    let locus_pts: Vec<(f32, f32)> = spectral_locus().iter().map(|p| pt(&chart, p.xy)).collect();
    c.polyline(&locus_pts, INK, 1.5, None);
    if let (Some(v), Some(r)) = (locus_pts.first(), locus_pts.last()) {
        c.dashed(*v, *r, INK, 1.5, 12.0);
    }
    // The CIE RGB primaries named at their vertices, outside the triangle.
    let rgb = Gamut::CIE_RGB.primaries();
    let centroid = (rgb[0] + rgb[1] + rgb[2]) / 3.0;
    let area = Bounds::new(chart.left, chart.top, chart.left + chart.width, chart.top + chart.height);
    for (p, name) in rgb.iter().zip(["R", "G", "B"]) {
        let at = pt(&chart, *p);
        let d = (*p - centroid).normalize_or_zero();
        let style = Style::new(LABEL, series(0)).bold();
        // Outwards from the triangle, turned until clear of every label drawn so far.
        let mut places = Vec::new();
        for r in [30.0f32, 48.0, 66.0] {
            for turn in [0.0f32, 30.0, -30.0, 60.0, -60.0, 90.0, -90.0] {
                let (sin, cos) = turn.to_radians().sin_cos();
                let (dx, dy) = (d.x as f32, -d.y as f32);
                places.push((at.0 + r * (dx * cos - dy * sin), at.1 + r * (dx * sin + dy * cos)));
            }
        }
        taken.extend(c.labels().iter().map(|l| l.bounds));
        let boxes: Vec<Bounds> =
            places.iter().map(|q| label_bounds(name, q.0, q.1, Align::Centre, style)).collect();
        let q = place::best(&boxes, &taken, &area, |_| 0).map_or(places[0], |i| places[i]);
        taken.push(c.label_boxed(name, q.0, q.1, Align::Centre, style));
    }

    // Dominant wavelength: from C through O to the locus at E.
    let o = DVec2::new(O.0, O.1);
    let cpt = pt(&chart, white);
    let mut dominant = None;
    if let Ok(Dominance::Dominant { wavelength_nm, locus_point, .. }) =
        dominant_wavelength(o, WhitePoint::C, &mut NoTrace)
    {
        dominant = Some(wavelength_nm);
        c.arrow(cpt, pt(&chart, locus_point), series(3), 3.5, 22.0);
        let op = pt(&chart, o);
        c.disc(op, 8.0, series(3));
        c.label_boxed("O", op.0 - 14.0, op.1 - 24.0, Align::Right, Style::new(LABEL, series(3)).bold());
    }
    // A complementary pair through C: D at 485 nm and its complement E.
    let pair = locus_at(D_NM).and_then(|d| complement(d, WhitePoint::C, &mut NoTrace).ok().map(|e| (d, e)));
    if let Some((d, comp)) = pair {
        let (dp, ep) = (pt(&chart, d), pt(&chart, comp.point));
        c.dashed(dp, ep, series(4), 3.5, 10.0);
        c.disc(dp, 8.0, series(4));
        c.disc(ep, 8.0, series(4));
        c.label_boxed("D", dp.0 - 16.0, dp.1 + 24.0, Align::Right, Style::new(LABEL, series(4)).bold());
        c.label_near("E", ep, Style::new(LABEL, series(4)).bold(), &area);
    }
    c.disc(cpt, 8.0, INK);
    c.label_near("C", cpt, Style::new(LABEL, INK).bold(), &area);

    let entries = vec![
        Entry::new(INK, Swatch::Line, "spectral locus (nm)"),
        Entry::new(INK, Swatch::Dashed, "purple line (not spectral)"),
        Entry::new(INK, Swatch::Dot, "C: Illuminant C, the white"),
        Entry::new(series(0), Swatch::Line, "CIE RGB primaries"),
        Entry::new(series(1), Swatch::Dashed, "NTSC primaries"),
        Entry::new(series(3), Swatch::Line, "dominant wavelength of O"),
        Entry::new(series(4), Swatch::Dashed, "D, E complementary"),
    ];
    let x0 = 940.0;
    let (_, lh) = legend::draw(c, &entries, x0, TOP + 40.0, SMALL);
    let s = Style::new(SMALL - 2.0, INK);
    let mut y = TOP + 40.0 + lh + 50.0;
    c.text("CIE RGB", x0 + 200.0, y, Align::Centre, s.bold());
    c.text("NTSC", x0 + 420.0, y, Align::Centre, s.bold());
    let rows = [Gamut::CIE_RGB.primaries(), Gamut::NTSC.primaries()];
    for (k, name) in ["R", "G", "B"].iter().enumerate() {
        y += SMALL * 1.4;
        c.text(name, x0 + 20.0, y, Align::Left, s.bold());
        for (col, g) in rows.iter().enumerate() {
            let p = g[k];
            c.text(
                &format!("({:.3}, {:.3})", p.x, p.y),
                x0 + 200.0 + 220.0 * col as f32,
                y,
                Align::Centre,
                s,
            );
        }
    }
    y += SMALL * 2.2;
    let mut lines = vec![];
    if let Some(nm) = dominant {
        lines.push(format!("O = ({}, {}): dominant wavelength {nm:.1} nm,", O.0, O.1));
        lines.push("  white C mixed with light of that wavelength".to_string());
    }
    lines.push(format!("D ({D_NM} nm) and E, on a line through C,"));
    lines.push("  mixed in the right amounts give white".to_string());
    for line in &lines {
        c.text(line, x0, y, Align::Left, s);
        y += SMALL * 1.4;
    }
}

/// Q, a colour between C and the purple line: it has no dominant wavelength, only a
/// complementary one.
pub const Q: (f64, f64) = (0.38, 0.2);

/// Dominant wavelength and purity, and the purple-line case: O's ray from C meets the locus
/// at P, its purity the ratio CO / CP; Q's ray meets the purple line, so Q is named by its
/// complementary wavelength, where the ray backwards through C meets the locus.
pub fn dominance(c: &mut Canvas) {
    let (chart, _) = locus(c);
    let white = WhitePoint::C.xy();
    let cpt = pt(&chart, white);
    let bold = Style::new(LABEL, INK).bold();
    let area = Bounds::new(chart.left, chart.top, chart.left + chart.width, chart.top + chart.height);
    let mut lines: Vec<(String, Rgb)> = Vec::new();
    let o = DVec2::new(O.0, O.1);
    if let Ok(Dominance::Dominant { wavelength_nm, purity, locus_point }) =
        dominant_wavelength(o, WhitePoint::C, &mut NoTrace)
    {
        let (op, pp) = (pt(&chart, o), pt(&chart, locus_point));
        c.line(cpt, pp, series(3), 4.0);
        c.disc(op, 8.0, series(3));
        c.disc(pp, 8.0, series(3));
        c.label_near("O", op, bold.coloured(series(3)), &area);
        c.label_near("P", pp, bold.coloured(series(3)), &area);
        let (co, cp) = ((o - white).length(), (locus_point - white).length());
        lines.push((format!("O = ({}, {}): the ray from C through O meets the locus at P,", O.0, O.1), INK));
        lines.push((format!("  the dominant wavelength {wavelength_nm:.1} nm"), INK));
        lines.push((format!("purity of O = CO / CP = {co:.4} / {cp:.4} = {:.3}", co / cp), series(3)));
        lines.push((format!("  (the library's excitation purity: {purity:.3})"), MUTED));
    }
    let q = DVec2::new(Q.0, Q.1);
    if let Ok(Dominance::Complementary { wavelength_nm, purity, purple_point, locus_point }) =
        dominant_wavelength(q, WhitePoint::C, &mut NoTrace)
    {
        let (qp, pl, back) = (pt(&chart, q), pt(&chart, purple_point), pt(&chart, locus_point));
        c.line(cpt, pl, series(4), 4.0);
        c.dashed(cpt, back, series(4), 4.0, 12.0);
        for p in [qp, pl, back] {
            c.disc(p, 8.0, series(4));
        }
        c.label_near("Q", qp, bold.coloured(series(4)), &area);
        c.label_near("M", pl, bold.coloured(series(4)), &area);
        c.label_near("E", back, bold.coloured(series(4)), &area);
        let (cq, cm) = ((q - white).length(), (purple_point - white).length());
        lines.push((String::new(), INK));
        lines.push((format!("Q = ({}, {}): the ray from C through Q meets the purple", Q.0, Q.1), INK));
        lines.push(("  line at M, which is not spectral: Q has no dominant".into(), INK));
        lines.push(("  wavelength. Backwards through C the ray meets the".into(), INK));
        lines.push((format!("  locus at E: the complementary wavelength {wavelength_nm:.1} nm"), series(4)));
        lines.push((format!("purity of Q = CQ / CM = {cq:.4} / {cm:.4} = {:.3}", cq / cm), series(4)));
        lines.push((format!("  (the library's excitation purity: {purity:.3})"), MUTED));
    }
    c.disc(cpt, 8.0, INK);
    c.label_near("C", cpt, bold, &area);
    let s = Style::new(SMALL - 4.0, INK);
    let mut y = TOP + 60.0;
    c.text("C: Illuminant C, the white", 940.0, y, Align::Left, s.bold());
    y += SMALL * 2.0;
    for (line, colour) in &lines {
        if !line.is_empty() {
            c.text(line, 940.0, y, Align::Left, text::fitted(line, s.coloured(*colour), 640.0));
        }
        y += SMALL * 1.35;
    }
}

/// The colour-matching functions x̄(λ), ȳ(λ), z̄(λ) of the 1931 2° observer, from the table
/// the library embeds: the amounts of the three CIE primaries that match light of each
/// wavelength, all positive.
pub fn matching(c: &mut Canvas) {
    let rows = chiaro::colour::cie::cmf::table();
    let top = rows.iter().map(|r| r.xyz.max_element()).fold(0.0, f64::max);
    let ticks = (0..=9).map(|k| 380.0 + 50.0 * k as f64).collect();
    let chart = Chart::new(
        (170.0, TOP + 60.0, 1330.0, 640.0),
        Axis::linear(360.0, 830.0, "wavelength λ (nm)").with_ticks(ticks),
        Axis::linear(0.0, (top * 1.1 * 10.0).ceil() / 10.0, "tristimulus value of unit power"),
    );
    chart.axes(c);
    let names = ["x̄(λ)", "ȳ(λ)", "z̄(λ)"];
    let colours = [series(1), series(2), series(0)];
    let (mut entries, mut peaks) = (Vec::new(), Vec::new());
    for k in 0..3 {
        let pts: Vec<(f64, f64)> = rows.iter().map(|r| (r.wavelength_nm, r.xyz.to_array()[k])).collect();
        chart.line(c, &pts, colours[k], 4.5, crate::draw::palette::dash(k));
        peaks.push(pts.iter().copied().fold((0.0, f64::NEG_INFINITY), |a, p| if p.1 > a.1 { p } else { a }));
        let swatch = if k == 0 { Swatch::Line } else { Swatch::Dashed };
        entries.push(Entry::new(colours[k], swatch, names[k]));
    }
    chart.legend(c, &entries);
    // Each name beside its curve's peak, once every curve is drawn.
    for (k, peak) in peaks.iter().enumerate() {
        if let Some(p) = chart.map(peak.0, peak.1) {
            chart.name_curve(c, names[k], p, Style::new(LABEL, colours[k]).bold());
        }
    }
    let note = "The colour-matching functions: X = ∫ P(λ)·x̄(λ) dλ and likewise Y, Z; ȳ is the eye's luminous efficiency, so Y is the luminance";
    c.text(note, 800.0, 975.0, Align::Centre, text::fitted(note, Style::new(SMALL - 4.0, MUTED), 1560.0));
}

#[cfg(test)]
mod tests {
    use super::*;
    use chiaro::colour::cie::is_visible;

    #[test]
    fn the_rows_crossings_give_the_librarys_visible_region() {
        let closed: Vec<DVec2> = spectral_locus().iter().map(|p| p.xy).collect();
        let mut checked = 0;
        for j in 1..85 {
            let y = j as f64 / 100.0;
            let xs = crossings(&closed, y);
            for i in 0..75 {
                let x = i as f64 / 100.0 + 0.005;
                let inside = xs.iter().filter(|cx| **cx < x).count() % 2 == 1;
                // Away from the boundary, where the two tests could round differently.
                if xs.iter().all(|cx| (cx - x).abs() > 1e-6) {
                    assert_eq!(inside, is_visible(DVec2::new(x, y)), "({x}, {y})");
                    checked += 1;
                }
            }
        }
        assert!(checked > 5000);
    }

    #[test]
    fn the_locus_passes_through_the_pixels_of_520_and_700_nm() {
        let f =
            crate::figs::builtin().into_iter().find(|f| f.file == "cie-chromaticity-diagram.png").unwrap();
        let c = f.render();
        let chart = chart();
        for nm in [520.0, 700.0] {
            let p = pt(&chart, locus_at(nm).unwrap());
            let hit = (-2..=2).any(|dy: i32| {
                (-2..=2).any(|dx: i32| c.pixel((p.0 as i32 + dx) as u32, (p.1 as i32 + dy) as u32) == INK)
            });
            assert!(hit, "{nm} nm at {p:?}");
        }
        // Outside the locus, beyond 520 nm, the diagram is white.
        let out = pt(&chart, locus_at(520.0).unwrap() + DVec2::new(-0.05, 0.05));
        assert_eq!(c.pixel(out.0 as u32, out.1 as u32), crate::draw::palette::WHITE);
        // Inside, near C, it is shaded.
        let inside = pt(&chart, DVec2::new(0.3, 0.4));
        assert_ne!(c.pixel(inside.0 as u32, inside.1 as u32), crate::draw::palette::WHITE);
    }
}
