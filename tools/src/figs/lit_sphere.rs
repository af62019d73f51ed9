//! A sphere lit by the illumination model, pixel by pixel (notes, Illumination Models): the
//! model built up term by term — ambient, + diffuse, + specular, + a second light — and a
//! rough against a shiny surface; and diffuse reflection on its own (Lambert's cos θ), lit by
//! a point source and by a distributed one.
//!
//! Every pixel is `Lights::illuminate` at the sphere's point under it, with its outward unit
//! normal, seen in parallel projection by a viewer at −z (the scenes' default): what the
//! renderer's Phong shading computes at a pixel of a finely tessellated sphere.

use chiaro::light::{Emitter, Intensity, Light, Lights, Material, Overflow};
use chiaro::trace::NoTrace;
use glam::DVec3;

use crate::draw::chart::{Axis, Chart};
use crate::draw::frame::{SMALL, TOP};
use crate::draw::palette::{INK, MUTED, Rgb, SKY, series};
use crate::draw::text::{self, Style};
use crate::draw::{Align, Canvas};

/// The viewer's direction: towards −z.
const VIEWER: DVec3 = DVec3::new(0.0, 0.0, -1.0);
/// The key light: up and to the left, towards the viewer.
const KEY: DVec3 = DVec3::new(-0.55, -0.6, -1.0);
/// The second light: from the right.
const FILL: DVec3 = DVec3::new(1.0, 0.15, -0.45);
/// The sphere's colour: white, so the image is the model's intensity.
const WHITE_SURFACE: DVec3 = DVec3::ONE;
/// What the pixels outside the sphere show: a pale blue, never a shade of the white sphere.
pub const OUTSIDE: Rgb = Rgb(SKY.0 / 4 + 191, SKY.1 / 4 + 191, SKY.2 / 4 + 191);

/// The lights of a panel, validated.
fn lights(list: &[Light]) -> Lights {
    Lights::new(list, VIEWER, Overflow::Clamp, &mut NoTrace).expect("the figure's lights are valid")
}

/// Draws a unit sphere in the square (x, y, side): each pixel inside it the model's
/// intensity at the sphere's point under the pixel centre.
pub fn sphere(c: &mut Canvas, (x, y, side): (f32, f32, f32), l: &Lights, m: &Material) {
    let r = side / 2.0;
    let (cx, cy) = (x + r, y + r);
    c.shade(x as i32, y as i32, (x + side) as i32 + 1, (y + side) as i32 + 1, |px, py| {
        let (u, v) = (((px - cx) / r) as f64, ((py - cy) / r) as f64);
        let d = u * u + v * v;
        if d > 1.0 {
            return Some(OUTSIDE);
        }
        // The visible hemisphere faces the viewer at −z.
        let n = DVec3::new(u, v, -(1.0 - d).sqrt());
        let i = l.illuminate(n, n, m, WHITE_SURFACE, &mut NoTrace);
        Some(Rgb::from_unit(i.x, i.y, i.z))
    });
    c.circle((cx, cy), r, INK, 1.5);
}

/// One panel: its title above, the sphere, a line of explanation under it.
fn panel(c: &mut Canvas, at: (f32, f32, f32), title: &str, under: &str, l: &Lights, m: &Material) {
    let (x, y, side) = at;
    c.text(title, x + side / 2.0, y - 16.0, Align::Centre, Style::new(SMALL, INK).bold());
    sphere(c, at, l, m);
    let style = text::fitted(under, Style::new(SMALL - 6.0, MUTED), side + 90.0);
    c.text(under, x + side / 2.0, y + side + 30.0, Align::Centre, style);
}

/// The model built up term by term, then rough against shiny.
pub fn terms(c: &mut Canvas) {
    let ambient = Light::Ambient { intensity: Intensity::Grey(0.2) };
    let key = Light::Directional { to_light: KEY, intensity: Intensity::Grey(0.8) };
    let fill = Light::Directional { to_light: FILL, intensity: Intensity::Grey(0.45) };
    let dull = Material { ka: Some(1.0), kd: 0.75, ks: 0.0, n: 1.0 };
    let shiny = |n: f64| Material { ka: Some(1.0), kd: 0.75, ks: 0.5, n };
    let one = lights(&[ambient.clone(), key.clone()]);
    let panels: [(&str, &str, Lights, Material); 6] = [
        ("ambient", "I = ka·Ia: the same at every point", lights(std::slice::from_ref(&ambient)), dull),
        ("+ diffuse", "+ kd·Ip·(N·L): brightest facing the light", one.clone(), dull),
        ("+ specular", "+ ks·Ip·(V·R)ⁿ, n = 10: the highlight", one.clone(), shiny(10.0)),
        (
            "+ a second light",
            "each light adds its diffuse and specular terms",
            lights(&[ambient, key, fill]),
            shiny(10.0),
        ),
        ("rough: n = 2", "a small n: a wide, spread-out highlight", one.clone(), shiny(2.0)),
        ("shiny: n = 100", "a large n: a small, sharp highlight", one, shiny(100.0)),
    ];
    let side = 300.0f32;
    for (k, (title, under, l, m)) in panels.iter().enumerate() {
        let (col, row) = ((k % 3) as f32, (k / 3) as f32);
        let x = 190.0 + col * 460.0;
        let y = TOP + 60.0 + row * 420.0;
        panel(c, (x, y, side), title, under, l, m);
    }
    c.text(
        "A white sphere, ka = 1, kd = 0.75, ks = 0.5 where specular; Ia = 0.2, the key light Ip = 0.8 from the upper left, the second Ip = 0.45 from the right",
        800.0,
        985.0,
        Align::Centre,
        text::fitted(
            "A white sphere, ka = 1, kd = 0.75, ks = 0.5 where specular; Ia = 0.2, the key light Ip = 0.8 from the upper left, the second Ip = 0.45 from the right",
            Style::new(SMALL - 6.0, MUTED),
            1560.0,
        ),
    );
}

/// The angle θ between N and L, degrees, against the diffuse term over kd·Ip: cos θ, from
/// the model at one point.
pub fn lambert_curve() -> Vec<(f64, f64)> {
    let m = Material { ka: Some(0.0), kd: 1.0, ks: 0.0, n: 1.0 };
    let n = DVec3::new(0.0, 0.0, -1.0);
    (0..=180)
        .map(|k| {
            let theta = k as f64 * 0.5;
            let to_light = DVec3::new(theta.to_radians().sin(), 0.0, -theta.to_radians().cos());
            let l = lights(&[Light::Directional { to_light, intensity: Intensity::Grey(1.0) }]);
            (theta, l.illuminate(DVec3::ZERO, n, &m, WHITE_SURFACE, &mut NoTrace).x)
        })
        .collect()
}

/// Diffuse reflection on its own: Lambert's cos θ, and a sphere lit by a point source beside
/// one lit by a distributed source of the same total intensity.
pub fn lambert(c: &mut Canvas) {
    let ticks = (0..=6).map(|k| 15.0 * k as f64).collect();
    let chart = Chart::new(
        (130.0, TOP + 60.0, 560.0, 520.0),
        Axis::linear(0.0, 90.0, "angle θ between N and L (degrees)").with_ticks(ticks),
        Axis::linear(0.0, 1.0, "I / (kd·Ip)"),
    );
    chart.axes(c);
    chart.line(c, &lambert_curve(), series(0), 5.0, None);
    if let Some(p) = chart.map(60.0, 0.5) {
        c.disc(p, 7.0, INK);
        c.label_boxed("cos 60° = 0.5", p.0 + 14.0, p.1 - 22.0, Align::Left, Style::new(SMALL - 4.0, INK));
    }
    c.text(
        "I = kd·Ip·cos θ = kd·Ip·(N·L): the light a surface catches falls as it turns away",
        chart.left + chart.width / 2.0,
        chart.top + chart.height + 110.0,
        Align::Centre,
        text::fitted(
            "I = kd·Ip·cos θ = kd·Ip·(N·L): the light a surface catches falls as it turns away",
            Style::new(SMALL - 4.0, INK),
            chart.width + 120.0,
        ),
    );
    let m = Material { ka: Some(1.0), kd: 1.0, ks: 0.0, n: 1.0 };
    let ambient = Light::Ambient { intensity: Intensity::Grey(0.05) };
    // A point source up and to the left, and a square emitter of side 2.4 centred on it.
    let at = DVec3::new(-1.6, -1.8, -2.6);
    let point = Light::Point { position: at, intensity: Intensity::Grey(1.0) };
    let side = 2.4;
    let area = Light::Distributed {
        emitter: Emitter::Rectangle {
            corner: at - DVec3::new(side / 2.0, side / 2.0, 0.0),
            u: DVec3::new(side, 0.0, 0.0),
            v: DVec3::new(0.0, side, 0.0),
            samples: (8, 8),
        },
        intensity: Intensity::Grey(1.0),
    };
    let s = 300.0f32;
    panel(
        c,
        (800.0, TOP + 90.0, s),
        "a point source",
        "a sharp edge where N·L reaches 0",
        &lights(&[ambient.clone(), point]),
        &m,
    );
    panel(
        c,
        (1200.0, TOP + 90.0, s),
        "a distributed source",
        "64 point samples: a soft edge",
        &lights(&[ambient, area]),
        &m,
    );
    c.text(
        "the same total intensity, the point at the emitter's centre",
        1150.0,
        TOP + 90.0 + s + 80.0,
        Align::Centre,
        Style::new(SMALL - 4.0, MUTED),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_diffuse_term_is_cos_theta() {
        for (theta, i) in lambert_curve() {
            assert!((i - theta.to_radians().cos()).abs() < 1e-12, "θ = {theta}: {i}");
        }
    }

    #[test]
    fn each_term_adds_light_and_no_pixel_looks_like_the_outside() {
        let mut c = Canvas::new(1600, 1000);
        terms(&mut c);
        // Sample the centre-left of each sphere (towards the key light): ambient < + diffuse.
        let at = |k: usize| {
            let (col, row) = ((k % 3) as f32, (k / 3) as f32);
            let (x, y) = (190.0 + col * 460.0 + 110.0, TOP + 60.0 + row * 420.0 + 120.0);
            c.pixel(x as u32, y as u32)
        };
        assert!(at(0).0 < at(1).0, "{:?} {:?}", at(0), at(1));
        assert!(at(1).0 <= at(2).0);
        for k in 0..6 {
            assert_ne!(at(k), OUTSIDE, "panel {k}");
        }
        assert!(c.label_problems().is_empty(), "{:?}", c.label_problems());
    }
}
