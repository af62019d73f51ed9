//! The illumination figures (notes, Specular Reflection & Phong Model; Warn Model): the
//! geometry of the Phong model, cos^n φ for several n, and the Warn spotlight's fall-off.
//! The curves are the library's own functions (`chiaro::light::reflect`, `Spot::factor`).

use chiaro::light::{Spot, reflect};
use glam::DVec3;

use crate::draw::chart::{Axis, Chart};
use crate::draw::frame::{LABEL, SMALL, TOP};
use crate::draw::legend::{Entry, Swatch};
use crate::draw::palette::{self, INK, LIGHT, MUTED, NORMAL, REFLECT, VIEW, series};
use crate::draw::text::Style;
use crate::draw::{Align, Canvas};

/// The angle of incidence θ (from N) and the viewing angle φ (from R) drawn, in degrees.
const THETA: f64 = 35.0;
const PHI: f64 = 25.0;

/// A unit vector in the figure's plane at `deg` degrees from +x, counter-clockwise (y up).
fn dir(deg: f64) -> DVec3 {
    let a = deg.to_radians();
    DVec3::new(a.cos(), a.sin(), 0.0)
}

/// The Phong model's geometry: N, L, R, V at a surface point, θ on both sides of N, φ between R and V.
pub fn phong_geometry(c: &mut Canvas) {
    let p = (800.0f32, 830.0f32);
    let len = 430.0f32;
    let n = dir(90.0);
    let l = dir(90.0 + THETA);
    let v = dir(90.0 - THETA - PHI);
    let refl = reflect(n, l, v, 1.0, 1.0).expect("the light is in front of the surface");
    let tip = |d: DVec3| (p.0 + len * d.x as f32, p.1 - len * d.y as f32);
    let angle = |d: DVec3| d.y.atan2(d.x) as f32;

    // The surface, hatched below.
    c.line((250.0, p.1), (1350.0, p.1), INK, 4.0);
    for k in 0..28 {
        let x = 270.0 + k as f32 * 40.0;
        c.line((x, p.1 + 4.0), (x - 26.0, p.1 + 34.0), MUTED, 2.0);
    }
    // The angles: θ between L and N and between N and R, φ between R and V.
    c.arc(p, 150.0, angle(n), angle(l), LIGHT, 3.0);
    c.arc(p, 165.0, angle(refl.r), angle(n), REFLECT, 3.0);
    c.arc(p, 250.0, angle(v), angle(refl.r), ACCENT_PHI, 4.0);
    let at = |deg: f32, r: f32| (p.0 + r * deg.to_radians().cos(), p.1 - r * deg.to_radians().sin());
    let big = Style::new(LABEL + 4.0, INK);
    let mid_l = at(90.0 + THETA as f32 / 2.0, 190.0);
    c.text_mid("θ", mid_l.0, mid_l.1, Align::Centre, big);
    let mid_r = at(90.0 - THETA as f32 / 2.0, 205.0);
    c.text_mid("θ", mid_r.0, mid_r.1, Align::Centre, big);
    let mid_phi = at((90.0 - THETA - PHI / 2.0) as f32, 290.0);
    c.text_mid("φ", mid_phi.0, mid_phi.1, Align::Centre, Style::new(LABEL + 8.0, ACCENT_PHI).bold());

    for (d, colour, name, side) in [
        (n, NORMAL, "N", Align::Centre),
        (l, LIGHT, "L  (to the light)", Align::Right),
        (refl.r, REFLECT, "R  (reflection)", Align::Left),
        (v, VIEW, "V  (to the viewer)", Align::Left),
    ] {
        let t = tip(d);
        c.arrow(p, t, colour, 6.0, 30.0);
        let (lx, ly) = (p.0 + (len + 45.0) * d.x as f32, p.1 - (len + 45.0) * d.y as f32);
        c.text_mid(name, lx, ly, side, Style::new(LABEL + 4.0, colour).bold());
    }
    c.disc(p, 9.0, INK);
    c.label_boxed("P", p.0, p.1 + 52.0, Align::Centre, Style::new(LABEL, INK).bold());

    let s = Style::new(LABEL, INK);
    c.text("R = 2 (N·L) N − L", 90.0, TOP + 70.0, Align::Left, s);
    c.text(&format!("cos φ = V·R = {:.3}   (φ = {PHI}°)", refl.v_dot_r), 90.0, TOP + 115.0, Align::Left, s);
    c.text("I(spec) = ks · I · (V·R)ⁿ = ks · I · cosⁿ φ", 90.0, TOP + 160.0, Align::Left, s);
    c.text(
        "an ideal reflector sends all light along R: φ = 0",
        90.0,
        TOP + 205.0,
        Align::Left,
        Style::new(SMALL, MUTED),
    );
}

/// The colour of the angle φ, the quantity the model depends on.
const ACCENT_PHI: palette::Rgb = palette::ACCENT;

/// The chart area the two plots share.
fn plot(title_x: &str, title_y: &str) -> Chart {
    Chart {
        left: 180.0,
        top: TOP + 90.0,
        width: 1330.0,
        height: 620.0,
        x: Axis::linear(0.0, 90.0, title_x).with_ticks((0..=9).map(|k| 10.0 * k as f64).collect()),
        y: Axis::linear(0.0, 1.0, title_y),
    }
}

/// The legend's sample of the `k`-th curve: its colour and its dash.
fn swatch(k: usize) -> Swatch {
    if palette::dash(k).is_some() { Swatch::Dashed } else { Swatch::Line }
}

/// The curve's name beside it, near where it falls through `level` (the curves fall from 1
/// at φ = 0); each curve at its own level, so the names stay apart and no reader needs the
/// hue to tell which curve is which. Called once every curve is drawn, so that the name
/// keeps clear of them all.
fn direct_label(
    c: &mut Canvas,
    chart: &Chart,
    pts: &[(f64, f64)],
    text: &str,
    colour: palette::Rgb,
    level: f64,
) {
    let Some(&(x, y)) = pts.iter().find(|p| p.1 <= level) else { return };
    if let Some(at) = chart.map(x, y) {
        chart.name_curve(c, text, at, Style::new(SMALL - 2.0, colour).bold());
    }
}

/// The exponents drawn: rough to shiny.
pub const COS_N_EXPONENTS: [f64; 5] = [1.0, 2.0, 5.0, 20.0, 100.0];

/// Phong's specular fall-off, (V·R)^n against φ, for several n; each point from `reflect`.
pub fn cos_n(c: &mut Canvas) {
    let chart = plot("angle φ between V and R (degrees)", "specular factor cosⁿ φ = (V·R)ⁿ   (ks = 1)");
    chart.axes(c);
    let n = dir(90.0);
    let l = dir(90.0 + THETA);
    let (mut entries, mut curves) = (Vec::new(), Vec::new());
    for (k, &e) in COS_N_EXPONENTS.iter().enumerate() {
        let pts: Vec<(f64, f64)> = (0..=360)
            .map(|s| {
                let phi = s as f64 * 0.25;
                let v = dir(90.0 - THETA - phi);
                let spec = reflect(n, l, v, 1.0, e).map_or(0.0, |x| x.spec);
                (phi, spec)
            })
            .collect();
        chart.line(c, &pts, series(k), 5.0, palette::dash(k));
        let name = match k {
            0 => format!("n = {e}  (rough)"),
            k if k == COS_N_EXPONENTS.len() - 1 => format!("n = {e}  (shiny)"),
            _ => format!("n = {e}"),
        };
        entries.push(Entry::new(series(k), swatch(k), name));
        curves.push(pts);
    }
    chart.legend(c, &entries);
    for (k, (pts, e)) in curves.iter().zip(COS_N_EXPONENTS).enumerate() {
        direct_label(c, &chart, pts, &format!("n = {e}"), series(k), 0.85 - 0.15 * k as f64);
    }
}

/// The Warn exponents drawn.
pub const WARN_EXPONENTS: [f64; 4] = [1.0, 4.0, 16.0, 64.0];
/// The cone of the dashed curve, degrees.
pub const WARN_CONE: f64 = 30.0;

/// The Warn spotlight's intensity factor cos^n φ against the angle from its central
/// direction, for several n, and one curve cut off by a cone; each point from `Spot::factor`.
pub fn warn_falloff(c: &mut Canvas) {
    let chart = plot("angle φ from the central direction (degrees)", "intensity factor  I / Ip = cosⁿ φ");
    chart.axes(c);
    let curve = |spot: &Spot| -> Vec<(f64, f64)> {
        (0..=360)
            .map(|s| {
                let phi = s as f64 * 0.25;
                // A point at angle φ from the central direction +z, and the unit vector back to the light.
                let p = 10.0 * DVec3::new(phi.to_radians().sin(), 0.0, phi.to_radians().cos());
                (phi, spot.factor(p, -p.normalize()).factor)
            })
            .collect()
    };
    let (mut entries, mut curves) = (Vec::new(), Vec::new());
    for (k, &e) in WARN_EXPONENTS.iter().enumerate() {
        let spot = Spot::new(DVec3::ZERO, DVec3::Z, e, None, None);
        let pts = curve(&spot);
        chart.line(c, &pts, series(k), 5.0, palette::dash(k));
        entries.push(Entry::new(series(k), swatch(k), format!("n = {e}")));
        curves.push(pts);
    }
    let coned = Spot::new(DVec3::ZERO, DVec3::Z, 1.0, Some(WARN_CONE), None);
    chart.line(c, &curve(&coned), series(7), 4.0, Some(14.0));
    entries.push(Entry::new(series(7), Swatch::Dashed, format!("n = 1, cone {WARN_CONE}°")));
    chart.legend(c, &entries);
    for (k, (pts, e)) in curves.iter().zip(WARN_EXPONENTS).enumerate() {
        direct_label(c, &chart, pts, &format!("n = {e}"), series(k), 0.85 - 0.17 * k as f64);
    }
    // Under the axis title: inside the plot it crossed the curves' tails and the cone's cut.
    c.text(
        "larger n: the light is more concentrated about the central direction",
        chart.left + chart.width / 2.0,
        chart.top + chart.height + 115.0,
        Align::Centre,
        Style::new(SMALL, MUTED),
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figs::builtin;

    /// Whether a pixel within `r` of `p` has exactly `colour`.
    fn near(c: &Canvas, p: (f32, f32), r: i32, colour: palette::Rgb) -> bool {
        (-r..=r).any(|dy| {
            (-r..=r).any(|dx| c.pixel((p.0 as i32 + dx) as u32, (p.1 as i32 + dy) as u32) == colour)
        })
    }

    fn render(file: &str) -> Canvas {
        builtin().into_iter().find(|f| f.file == file).expect("the figure exists").render()
    }

    #[test]
    fn the_cos_n_curves_pass_through_their_values() {
        let c = render("light-cos-n-phi.png");
        let chart = plot("", "");
        for (k, &n) in COS_N_EXPONENTS.iter().enumerate() {
            for phi in [10.0f64, 30.0] {
                // Within 1.5° of φ (the curves are dashed: a dash and a gap are under 2°).
                let on = (-6..=6).any(|d| {
                    let phi = phi + 0.25 * d as f64;
                    near(&c, chart.map(phi, phi.to_radians().cos().powf(n)).unwrap(), 1, series(k))
                });
                assert!(on, "n = {n} at φ = {phi}°");
            }
            assert!(c.labels().iter().any(|l| l.text == format!("n = {n}")), "n = {n} written on its curve");
        }
        // cos 60° = 1/2 lies on the n = 1 curve and on no other.
        let half = chart.map(60.0, 0.5).unwrap();
        assert!(near(&c, half, 1, series(0)) && !near(&c, half, 3, series(1)));
    }

    #[test]
    fn the_warn_cone_cuts_the_light_off_beyond_its_half_angle() {
        let c = render("light-warn-falloff.png");
        let chart = plot("", "");
        // The coned curve is dashed: most points inside the cone are on a dash.
        let on = |phi: f64| near(&c, chart.map(phi, phi.to_radians().cos()).unwrap(), 2, series(7));
        let inside = (5..29).filter(|&d| on(d as f64)).count();
        assert!(inside > 12, "the coned curve follows cos φ inside the cone ({inside} of 24)");
        assert!((35..85).all(|d| !on(d as f64)), "and is not drawn at cos φ beyond it");
        let beyond = chart.map(50.0, 50f64.to_radians().cos()).unwrap();
        assert!(near(&c, beyond, 1, series(0)), "where the uncut n = 1 curve is");
    }

    #[test]
    fn the_phong_figure_draws_r_as_the_mirror_of_l() {
        let c = render("light-phong-geometry.png");
        // R at 90° − θ from +x: a point along it has the reflection's colour.
        let a = (90.0 - THETA).to_radians() as f32;
        let p = (800.0 + 250.0 * a.cos(), 830.0 - 250.0 * a.sin());
        assert!(near(&c, p, 2, REFLECT));
        let a = (90.0 + THETA).to_radians() as f32;
        assert!(near(&c, (800.0 + 250.0 * a.cos(), 830.0 - 250.0 * a.sin()), 2, LIGHT));
    }
}
