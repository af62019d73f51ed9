//! The Warn spotlight's geometry (notes, Illumination Models, Warn model), in a side view of
//! the x–z plane through the light: the light and its central direction L, the cone of
//! half-angle δ, the flaps that bound the lit region, and the factor cosⁿ φ the light sends at
//! every point of the plane — each pixel `Spot::factor` at the point under it.

use chiaro::light::{Flaps, Spot};
use glam::DVec3;

use crate::draw::frame::{LABEL, SMALL, TOP};
use crate::draw::palette::{ACCENT, INK, LIGHT, MUTED, Rgb};
use crate::draw::text::{self, Style};
use crate::draw::view::View;
use crate::draw::{Align, Canvas};

/// The light: up and to the left, aimed down and to the right.
pub const POSITION: DVec3 = DVec3::new(1.0, 0.0, 1.0);
/// The central direction (not unit; `Spot` makes it so).
pub const DIRECTION: DVec3 = DVec3::new(1.0, 0.0, 1.2);
/// The exponent n.
pub const EXPONENT: f64 = 6.0;
/// The cone's half-angle δ, degrees.
pub const CONE: f64 = 28.0;
/// The flaps: the lit region stops at x = 7.5 and z = 8.5.
pub const FLAPS: Flaps = Flaps { x: Some((0.0, 7.5)), y: None, z: Some((0.0, 8.5)) };

/// The spotlight drawn.
pub fn spot() -> Spot {
    Spot::new(POSITION, DIRECTION.normalize(), EXPONENT, Some(CONE), Some(FLAPS))
}

/// The factor at a point of the plane y = 0.
pub fn factor_at(s: &Spot, x: f64, z: f64) -> f64 {
    let p = DVec3::new(x, 0.0, z);
    let to_light = (s.position - p).normalize_or_zero();
    s.factor(p, to_light).factor
}

/// The figure.
pub fn draw(c: &mut Canvas) {
    let s = spot();
    // x to the right, z down the page (into the scene, away from the light).
    let view = View::fit((0.0, 0.0), (10.0, 10.0), (120.0, TOP + 40.0, 820.0, 820.0));
    let (x0, y0) = view.at(0.0, 0.0);
    let (x1, y1) = view.at(10.0, 10.0);
    c.shade(x0 as i32, y0 as i32, x1 as i32, y1 as i32, |px, py| {
        let (x, z) = (((px - view.ox) / view.scale) as f64, ((py - view.oy) / view.scale) as f64);
        let f = factor_at(&s, x, z);
        // Light yellow where the factor is 1, the page's white where no light arrives.
        Some(Rgb::from_unit(1.0 - 0.06 * f, 1.0 - 0.11 * f, 1.0 - 0.75 * f))
    });
    c.stroke_rect(x0, y0, x1 - x0, y1 - y0, MUTED, 1.5);
    let at = |x: f64, z: f64| view.at(x, z);
    let light = at(POSITION.x, POSITION.z);
    let d = s.direction;
    // The cone's two edges, at ±δ from the central direction, out to the edge of the plot.
    for sign in [-1.0, 1.0] {
        let a = (sign * CONE).to_radians();
        let e = DVec3::new(d.x * a.cos() - d.z * a.sin(), 0.0, d.x * a.sin() + d.z * a.cos());
        let far = at(POSITION.x + 12.0 * e.x, POSITION.z + 12.0 * e.z);
        if let Some((a, b)) = crate::draw::view::clip_segment(light, far, (x0, y0, x1, y1)) {
            c.dashed(a, b, INK, 2.5, 12.0);
        }
    }
    // The flaps, where they bound the lit region.
    let flap = ACCENT;
    let (fx, fz) = (FLAPS.x.map_or(10.0, |f| f.1), FLAPS.z.map_or(10.0, |f| f.1));
    c.line(at(fx, 0.0), at(fx, 10.0), flap, 4.0);
    c.line(at(0.0, fz), at(10.0, fz), flap, 4.0);
    // The central direction.
    c.arrow(light, at(POSITION.x + 4.5 * d.x, POSITION.z + 4.5 * d.z), LIGHT, 5.0, 22.0);
    c.disc(light, 12.0, LIGHT);
    c.circle(light, 12.0, INK, 2.0);
    // φ at one point P inside the cone, off the axis.
    let p = (2.6, 6.2);
    let pp = at(p.0, p.1);
    c.line(light, pp, MUTED, 2.0);
    c.disc(pp, 7.0, INK);
    let small = Style::new(SMALL - 2.0, INK);
    let bold = Style::new(LABEL, INK).bold();
    let area = crate::draw::place::Bounds::new(x0, y0, x1, y1);
    // The steeper cone edge named beside it, outside the cone if there is room, else inside.
    let edge = [-1.0f64, 1.0]
        .map(|sign| {
            let a = (sign * CONE).to_radians();
            DVec3::new(d.x * a.cos() - d.z * a.sin(), 0.0, d.x * a.sin() + d.z * a.cos())
        })
        .into_iter()
        .min_by(|a, b| (a.x / a.z).total_cmp(&(b.x / b.z)))
        .expect("two edges");
    let on_edge = |z: f64| at(POSITION.x + (z - POSITION.z) / edge.z * edge.x, z);
    let depths = [6.6, 7.0, 7.4, 6.2, 7.8];
    let mut places: Vec<(f32, f32, Align)> =
        depths.iter().map(|z| on_edge(*z)).map(|p| (p.0 - 14.0, p.1, Align::Right)).collect();
    places.extend(depths.iter().map(|z| on_edge(*z)).map(|p| (p.0 + 14.0, p.1, Align::Left)));
    c.label_clear("cone edge: φ = δ", on_edge(6.6), &places, small, &area);
    c.label_near("light", light, bold, &area);
    c.label_near("P", pp, bold, &area);
    let axis_end = at(POSITION.x + 4.5 * d.x, POSITION.z + 4.5 * d.z);
    c.label_near("L", axis_end, bold.coloured(LIGHT), &area);
    c.label_boxed("flap x = 7.5", at(fx, 1.2).0 + 10.0, at(fx, 1.2).1, Align::Left, small.coloured(flap));
    c.label_boxed("flap z = 8.5", at(1.0, fz).0, at(1.0, fz).1 + 24.0, Align::Left, small.coloured(flap));

    let f = factor_at(&s, p.0, p.1);
    let to_p = (DVec3::new(p.0, 0.0, p.1) - POSITION).normalize();
    let phi = to_p.dot(d).clamp(-1.0, 1.0).acos().to_degrees();

    // The story, in the notes' terms, with the numbers of P.
    let (tx, mut ty) = (990.0, TOP + 60.0);
    let mut line = |c: &mut Canvas, s: &str, st: Style| {
        c.text(s, tx, ty, Align::Left, text::fitted(s, st, 1590.0 - tx));
        ty += 36.0;
    };
    let st = Style::new(SMALL - 2.0, INK);
    line(c, "I = Ip·cosⁿ φ, φ the angle from L", st.bold());
    line(c, &format!("the light's direction L, n = {EXPONENT}"), st);
    line(c, &format!("the cone: no light where φ > δ = {CONE}°"), st);
    line(c, "the flaps: no light beyond x = 7.5 or z = 8.5", st.coloured(flap));
    line(c, "", st);
    line(c, &format!("at P: φ = {:.1}°, cosⁿ φ = {:.3}", phi, f), st);
    line(c, "", st);
    line(c, "the plane y = 0 seen from the side;", st.coloured(MUTED));
    line(c, "yellow: the factor the light sends there", st.coloured(MUTED));
    line(c, "(white: none, cut by the cone or a flap)", st.coloured(MUTED));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_light_reaches_inside_the_cone_and_flaps_only() {
        let s = spot();
        // Along the axis: the full factor; beyond a flap or outside the cone: nothing.
        let on_axis = POSITION + 3.0 * s.direction;
        assert!((factor_at(&s, on_axis.x, on_axis.z) - 1.0).abs() < 1e-9);
        assert_eq!(factor_at(&s, 8.0, 6.0), 0.0, "beyond the x flap");
        assert_eq!(factor_at(&s, 1.5, 9.0), 0.0, "beyond the z flap");
        assert_eq!(factor_at(&s, 6.0, 1.2), 0.0, "outside the cone");
        let mut c = Canvas::new(1600, 1000);
        draw(&mut c);
        assert!(c.label_problems().is_empty(), "{:?}", c.label_problems());
    }
}
