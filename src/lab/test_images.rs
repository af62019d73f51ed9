//! The test images the halftone comparison runs on, made by the program so that every run
//! sees the same pixels: a grey ramp, a Lambert-shaded sphere and a photograph-like scene.
//!
//! The sphere is computed here analytically (the shading module's renderer is separate work):
//! a unit sphere seen along +z (the viewer at −z, as the scene format's default viewer), lit
//! by one directional light, I = ka + kd · max(N · L, 0), the notes' ambient and diffuse terms.

use glam::DVec3;

use crate::shade::image::GreyImage;

/// A horizontal grey ramp: pixel (x, y) has intensity (x + 0.5) / width.
pub fn ramp(width: usize, height: usize) -> GreyImage {
    GreyImage::from_fn(width, height, |x, _| (x as f64 + 0.5) / width as f64)
        .unwrap_or_else(|_| unreachable_image())
}

/// A sphere of radius 0.45 · min(width, height) at the image centre on a black background,
/// with ka = 0.1, kd = 0.9 and the light towards (−1, −1, −1) (upper left, in front; y is down).
/// Sampled at pixel centres.
pub fn lambert_sphere(width: usize, height: usize) -> GreyImage {
    let (cx, cy) = (width as f64 / 2.0, height as f64 / 2.0);
    let r = 0.45 * width.min(height) as f64;
    let to_light = DVec3::new(-1.0, -1.0, -1.0).normalize();
    let (ka, kd) = (0.1, 0.9);
    GreyImage::from_fn(width, height, |x, y| {
        if r <= 0.0 {
            return 0.0;
        }
        let (u, v) = ((x as f64 + 0.5 - cx) / r, (y as f64 + 0.5 - cy) / r);
        let d = u * u + v * v;
        if d > 1.0 {
            return 0.0;
        }
        // The normal of the visible (near, z < 0) half.
        let n = DVec3::new(u, v, -(1.0 - d).sqrt());
        (ka + kd * n.dot(to_light).max(0.0)).clamp(0.0, 1.0)
    })
    .unwrap_or_else(|_| unreachable_image())
}

/// A photograph-like test scene: a sky gradient over a darker ground with a hard horizon,
/// soft round highlights and shadows, a fine sinusoidal texture (a zone-plate patch), a
/// hard-edged dark block, and a little deterministic grain. Coordinates scale with the size.
pub fn photo_like(width: usize, height: usize) -> GreyImage {
    let (w, h) = (width.max(1) as f64, height.max(1) as f64);
    GreyImage::from_fn(width, height, |x, y| {
        let (u, v) = ((x as f64 + 0.5) / w, (y as f64 + 0.5) / h);
        // Sky brightening towards the horizon at v = 0.55, ground below.
        let mut i = if v < 0.55 { 0.55 + 0.35 * v / 0.55 } else { 0.35 - 0.2 * (v - 0.55) / 0.45 };
        // A sun and a soft shadow.
        let blob = |cu: f64, cv: f64, s: f64| (-((u - cu).powi(2) + (v - cv).powi(2)) / (2.0 * s * s)).exp();
        i += 0.4 * blob(0.75, 0.2, 0.06) - 0.25 * blob(0.3, 0.75, 0.1);
        // A zone-plate patch: fine rings whose frequency grows outwards.
        let (du, dv) = (u - 0.25, v - 0.3);
        let rr = du * du + dv * dv;
        if rr < 0.04 {
            i = 0.5 + 0.45 * (rr * 2500.0).cos();
        }
        // A hard-edged dark block standing on the ground.
        if (0.55..0.7).contains(&u) && (0.45..0.8).contains(&v) {
            i = 0.12;
        }
        // Grain: a hash of the pixel, ±0.03.
        let mut hsh =
            (x as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ (y as u64).wrapping_mul(0xC2B2_AE3D_27D4_EB4F);
        hsh ^= hsh >> 29;
        hsh = hsh.wrapping_mul(0xBF58_476D_1CE4_E5B9);
        hsh ^= hsh >> 32;
        i += 0.06 * ((hsh % 1024) as f64 / 1023.0 - 0.5);
        i.clamp(0.0, 1.0)
    })
    .unwrap_or_else(|_| unreachable_image())
}

/// The images above are clamped to [0, 1] and finite, so `from_fn` cannot fail for them; an
/// empty image stands in should it ever do.
fn unreachable_image() -> GreyImage {
    GreyImage::flat(0, 0, 0.0)
}
