//! Sentences for the illumination model, flat, Gouraud and Phong shading, and halftoning
//! (notes, Illumination Models; Gouraud shading; Phong Shading; Halftone Shading).

use super::{Narrator, intensity, num, vector};
use crate::trace::{HalftoneStep, LightStep, Overflow, ShadeStep, SpotCut};

impl Narrator {
    /// Halftoning: a cell's level out of its cell size's levels; error shares nested.
    pub(super) fn halftone(&mut self, s: &HalftoneStep) -> (usize, String) {
        match s {
            HalftoneStep::Cell { x, y, intensity, level, pattern } => {
                let side = pattern.len().max(pattern.iter().map(|r| r.chars().count()).max().unwrap_or(0));
                self.cell = self.cell.max(side);
                let levels = self.cell * self.cell + 1;
                let (lo, hi) = (*level as f64 / levels as f64, (*level + 1) as f64 / levels as f64);
                let interval = if level + 1 >= levels {
                    format!("{} ≤ I ≤ 1", num(lo))
                } else {
                    format!("{} ≤ I < {}", num(lo), num(hi))
                };
                (
                    0,
                    format!(
                        "cell ({x}, {y}): intensity {} is level {level} of {levels} ({interval}): pattern {}",
                        num(*intensity),
                        pattern.join("/")
                    ),
                )
            }
            HalftoneStep::Threshold { x, y, intensity, entry, threshold, on } => (
                0,
                format!(
                    "pixel ({x}, {y}): intensity {} against the threshold {} (matrix entry {entry}): {}",
                    num(*intensity),
                    num(*threshold),
                    if *on { "above it, on" } else { "not above it, off" }
                ),
            ),
            HalftoneStep::Quantise { x, y, intensity, value, on, error } => (
                0,
                format!(
                    "pixel ({x}, {y}): intensity {} plus the error received is {}: {}; the error {} is handed on",
                    num(*intensity),
                    num(*value),
                    if *on { "≥ 0.5, on" } else { "< 0.5, off" },
                    num(*error)
                ),
            ),
            HalftoneStep::Share { to_x, to_y, sixteenths, amount, inside } => {
                let text = if *inside {
                    format!("{sixteenths}/16 of it, {}, to pixel ({to_x}, {to_y})", num(*amount))
                } else {
                    format!("{sixteenths}/16 of it would go to ({to_x}, {to_y}), off the image: lost")
                };
                (1, text)
            }
        }
    }
}

/// The illumination model's terms.
pub(super) fn light(s: &LightStep) -> String {
    match s {
        LightStep::Normalised { field, given, length } => {
            format!(
                "{field} = {} is not of unit length ({}): divided by its length",
                vector(given),
                num(*length)
            )
        }
        LightStep::Ambient { ka, ia, term } => {
            format!("ambient: ka·Ia·C with ka = {}, Ia = {}: {}", num(*ka), intensity(ia), intensity(term))
        }
        LightStep::Spot { light, cos_phi, exponent, factor, cut } => {
            let tail = match cut {
                Some(SpotCut::Cone) => "outside the cone: no light".to_string(),
                Some(SpotCut::Flaps) => "outside the flaps: no light".to_string(),
                None if *cos_phi <= 0.0 => "cos φ ≤ 0: no light".to_string(),
                None => format!("cos^{} φ = {}", num(*exponent), num(*factor)),
            };
            format!(
                "light {light}, a Warn spotlight: cos φ = {}, {tail}; Ip is scaled by {}",
                num(*cos_phi),
                num(*factor)
            )
        }
        LightStep::Behind { light, n_dot_l } => format!(
            "light {light} is behind the surface (N·L = {} ≤ 0): no diffuse and no specular term",
            num(*n_dot_l)
        ),
        LightStep::Diffuse { light, ip, n_dot_l, term } => format!(
            "light {light}, diffuse: Ip·kd·(N·L)·C with Ip = {}, N·L = {}: {}",
            intensity(ip),
            num(*n_dot_l),
            intensity(term)
        ),
        LightStep::Specular { light, r, v_dot_r, term } => format!(
            "light {light}, specular: Ip·ks·(V·R)^n with R = 2(N·L)N − L = {}, V·R = cos φ = {}: {}",
            vector(r),
            num(*v_dot_r),
            intensity(term)
        ),
        LightStep::Distributed { light, samples, lit, diffuse, specular } => format!(
            "light {light}, distributed: {samples} point samples of Ip/{samples}, {lit} in front of the surface: diffuse {}, specular {}",
            intensity(diffuse),
            intensity(specular)
        ),
        LightStep::Sum { raw, overflow, intensity: result } => {
            let how = match overflow {
                Overflow::Clamp => "the sum clamped to [0, 1]",
                Overflow::ClampTerms => "each term limited to 1",
                Overflow::Normalise => "divided by its largest channel if that passes 1",
                Overflow::Off => "left as it is",
            };
            format!("I = the sum of the terms {}, {how}: {}", intensity(raw), intensity(result))
        }
    }
}

/// Flat, Gouraud and Phong shading: a span's pixels nested under it.
pub(super) fn shade(s: &ShadeStep) -> (usize, String) {
    match s {
        ShadeStep::VertexNormal { vertex, polygons, sum, normal } => {
            let list: Vec<String> = polygons.iter().map(usize::to_string).collect();
            (
                0,
                format!(
                    "vertex {vertex}, shared by polygons {}: ΣNᵢ = {}, N_V = ΣNᵢ / |ΣNᵢ| = {}",
                    list.join(", "),
                    vector(sum),
                    vector(normal)
                ),
            )
        }
        ShadeStep::Flat { polygon, normal, intensity: i } => (
            0,
            format!(
                "polygon {polygon}, flat: the model once, with N = {}: intensity {}",
                vector(normal),
                intensity(i)
            ),
        ),
        ShadeStep::VertexIntensity { polygon, vertex, normal, intensity: i } => (
            0,
            format!(
                "polygon {polygon}, vertex {vertex}: the model with N = {} gives the vertex intensity {}",
                vector(normal),
                intensity(i)
            ),
        ),
        ShadeStep::Edge { polygon, edge, row, start, step } => (
            0,
            format!(
                "polygon {polygon}, edge {edge}: {} at row {row}'s centre line, then {} added per scan line",
                vector(start),
                vector(step)
            ),
        ),
        ShadeStep::Span { polygon, row, first, last, a_x, a, b_x, b, gradient, start } => (
            0,
            format!(
                "polygon {polygon}, row {row}: A_x = {}, A_s = {}; B_x = {}, B_s = {}; gradient (B_s − A_s)/(B_x − A_x) = {}; pixels {first}–{last}, the first (centre {first}.5) at C_s = {}",
                num(*a_x),
                intensity(a),
                num(*b_x),
                intensity(b),
                intensity(gradient),
                intensity(start)
            ),
        ),
        ShadeStep::NotesSpan { a_x, c_x, c_s, gradient } => (
            0,
            format!(
                "the notes' integer form: C_x = floor(A_x) + 1 = {c_x} (A_x = {}), C_s = A_s + (1 − frac(A_x))·gradient = {}, gradient {}",
                num(*a_x),
                intensity(c_s),
                intensity(gradient)
            ),
        ),
        ShadeStep::Pixel { x, y, shade } => (1, format!("pixel ({x}, {y}): shade {}", intensity(shade))),
        ShadeStep::PhongPixel { x, y, interpolated, length, normal } => (
            1,
            format!(
                "pixel ({x}, {y}): the interpolated normal {} has length {}; renormalised to {}",
                vector(interpolated),
                num(*length),
                vector(normal)
            ),
        ),
    }
}
