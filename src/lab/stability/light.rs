//! Illumination: grazing light (N·L near 0) and very large Phong exponents.

use glam::DVec3;

use super::{Table, sci};
use crate::light::reflect;

/// The diffuse and specular terms for a light at angle 90° ∓ ε from the normal, seen from the
/// mirror direction (the worst case for the specular term). Returns (N·L, diffuse, specular)
/// with kd = 1, ks = 1, n = 10; zero terms where N·L ≤ 0.
pub fn grazing_terms(eps_degrees: f64, above: bool) -> (f64, f64, f64) {
    let theta = (90.0 - if above { eps_degrees } else { -eps_degrees }).to_radians();
    let n = DVec3::Z;
    let l = DVec3::new(theta.sin(), 0.0, theta.cos());
    let mirror = DVec3::new(-l.x, 0.0, l.z);
    match reflect(n, l, mirror.normalize(), 1.0, 10.0) {
        Some(r) => (r.n_dot_l, r.n_dot_l, r.spec),
        None => (n.dot(l), 0.0, 0.0),
    }
}

/// The light just above and just below the horizon of the surface.
pub fn grazing_light() -> Table {
    let mut t = Table::new(
        "Shading: grazing light",
        "A light at 90° ∓ ε from the normal (kd = ks = 1, n = 10), seen from the mirror \
         direction. The diffuse term kd·N·L goes to 0 continuously, but the specular term of the \
         notes' model does not: V·R stays near 1 as the light sinks to the horizon, so the \
         highlight is at full strength just above the terminator and is cut to 0 just below it \
         (the model takes both terms only where N·L > 0). This jump is the Phong model's own, \
         not a numerical one.",
        &["ε (degrees)", "N·L above", "diffuse above", "specular above", "specular below"],
    );
    for eps in [1e-6, 1e-3, 0.1, 1.0, 5.0] {
        let (ndl, diffuse, spec) = grazing_terms(eps, true);
        let (_, _, below) = grazing_terms(eps, false);
        t.row(vec![sci(eps), sci(ndl), sci(diffuse), format!("{spec:.6}"), format!("{below}")]);
    }
    t
}

/// The angular half-width (degrees) of the highlight cos^n φ = 1/2, and cos^n at 1°.
pub fn highlight_half_width(n: f64) -> (f64, f64) {
    let half = 0.5_f64.powf(1.0 / n).acos().to_degrees();
    let at_one_degree = 1.0_f64.to_radians().cos().powf(n);
    (half, at_one_degree)
}

/// How narrow the highlight gets as n grows.
pub fn large_exponent() -> Table {
    let mut t = Table::new(
        "Shading: large Phong exponents",
        "The highlight cos^n φ for growing n: its half-width (where cos^n φ = 1/2) shrinks like \
         1/√n, and cos^n φ at φ = 1° underflows to 0 smoothly (never NaN). A highlight narrower \
         than the angle a pixel spans is missed by per-vertex (Gouraud) shading and aliased by \
         per-pixel (Phong) shading; a perfect mirror (n = ∞) is a single direction.",
        &["n", "half-width (degrees)", "cos^n(1°)"],
    );
    for n in [1.0, 10.0, 100.0, 1e3, 1e4, 1e6, 1e9] {
        let (half, at_one) = highlight_half_width(n);
        t.row(vec![sci(n), format!("{half:.5}"), sci(at_one)]);
    }
    t
}
