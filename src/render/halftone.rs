//! Halftoning a render: a step after it, in f64. Each pixel's grey is its luminance, the Y of
//! YIQ (notes, the YIQ colour model: Y = 0.299 R + 0.587 G + 0.114 B) of its colour clamped to
//! [0, 1], and the grey image goes through a bilevel method (the notes' patterns, Bayer
//! dither, Floyd–Steinberg).
//!
//! Rejected: halftoning the 8-bit image a PNG holds — two roundings to 8 bits before the
//! threshold, and an image library's Rec. 709 luma instead of the notes' Y.

use glam::DVec3;

use crate::colour::YiqMatrix;
use crate::shade::{BilevelImage, BilevelMethod, GreyImage, ImageError, Layout};
use crate::trace::Tracer;

/// The luminance of `c` clamped to the unit cube: YIQ's Y (Foley's NTSC row), in [0, 1],
/// written as Y = B + 0.299 (R − B) + 0.587 (G − B), the same row since its weights add up to
/// one, so that a grey is its own luminance exactly: the sum of the three products rounds
/// white to 0.9999999999999999, which a halftone threshold at 1 would see.
#[inline]
pub fn luminance(c: DVec3) -> f64 {
    let [r, g, _] = YiqMatrix::NTSC_FOLEY.forward[0];
    let c = c.clamp(DVec3::ZERO, DVec3::ONE);
    (c.z + r * (c.x - c.z) + g * (c.y - c.z)).clamp(0.0, 1.0)
}

/// The bilevel image of a render's f64 colour (`width` × `height`, row-major from the top
/// row) by `method` laid out as `layout`.
///
/// # Errors
/// When `colour` is not `width` × `height` long.
pub fn halftone<T: Tracer>(
    colour: &[DVec3],
    width: u32,
    height: u32,
    method: BilevelMethod,
    layout: Layout,
    t: &mut T,
) -> Result<BilevelImage, ImageError> {
    let grey =
        GreyImage::new(width as usize, height as usize, colour.iter().map(|&c| luminance(c)).collect())?;
    Ok(method.apply(&grey, layout, t))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn luminance_is_yiqs_y() {
        // The notes' weights: white 1, the primaries 0.299, 0.587, 0.114.
        assert_eq!(luminance(DVec3::ONE), 1.0);
        assert_eq!(luminance(DVec3::ZERO), 0.0);
        for g in [0.25, 0.5, 0.75] {
            assert_eq!(luminance(DVec3::splat(g)), g, "a grey is its own luminance");
        }
        assert_eq!(luminance(DVec3::X), 0.299);
        assert_eq!(luminance(DVec3::Y), 0.587);
        assert!((luminance(DVec3::Z) - 0.114).abs() < 1e-15);
        // Out of the cube: clamped first.
        assert_eq!(luminance(DVec3::new(2.0, -1.0, 0.0)), 0.299);
    }
}
