//! The notes' properties of light as functions of a colour (notes, Properties of Light): "the
//! dominant frequency is also called the hue", "the saturation describes the purity of the
//! colour", "the brightness refers to the intensity of the perceived light", and "when two
//! properties purity & dominant frequency are used collectively ... referred as
//! chromaticity".
//!
//! So, for a colour given by X, Y, Z and a white point: hue = the dominant (or complementary)
//! wavelength, saturation = excitation purity, brightness = the luminance Y, chromaticity =
//! the pair (dominant wavelength, purity). Limits: black (X + Y + Z = 0) has a brightness but
//! no chromaticity ([`CieError::ZeroSum`]); the white has no hue (`hue` is `None`, purity 0).

use glam::DVec3;
use serde::Serialize;

use super::CieError;
use super::chromaticity::xyz_to_xyy;
use super::dominant::{Dominance, dominant_wavelength};
use super::rgb_system::RgbSystem;
use super::white::WhitePoint;
use crate::trace::Tracer;

/// The properties of a colour of light, as the notes name them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LightProperties {
    /// The hue: the dominant (or complementary) wavelength, with the construction's answer.
    pub hue: Dominance,
    /// The saturation: excitation purity (0 for the white, 1 on the locus).
    pub saturation: f64,
    /// The brightness: the luminance Y.
    pub brightness: f64,
}

impl LightProperties {
    /// The chromaticity in the notes' sense: (dominant wavelength, purity); `None` for the
    /// white, which has no dominant wavelength.
    pub fn chromaticity(&self) -> Option<(f64, f64)> {
        self.hue.wavelength_nm().map(|w| (w, self.saturation))
    }
}

/// The properties of the colour X, Y, Z seen against `white`. Steps: `Normalise`, then those of
/// [`dominant_wavelength`].
///
/// # Errors
///
/// As [`crate::colour::cie::xyz_to_xyy`] (a zero sum, a non-finite value) and [`dominant_wavelength`].
pub fn properties_of_light<T: Tracer>(
    xyz: DVec3,
    white: WhitePoint,
    t: &mut T,
) -> Result<LightProperties, CieError> {
    let c = xyz_to_xyy(xyz, t)?;
    let hue = dominant_wavelength(c.xy(), white, t)?;
    Ok(LightProperties { hue, saturation: hue.purity(), brightness: c.luminance })
}

/// The properties of an RGB colour of a system, seen against the system's own white (so
/// R = G = B gives no hue). Steps: those of [`properties_of_light`].
///
/// # Errors
///
/// A non-finite component, or those of [`properties_of_light`] and of the system's matrix
/// ([`RgbSystem::rgb_to_xyz_matrix`]).
pub fn properties_of_rgb<T: Tracer>(
    rgb: DVec3,
    system: RgbSystem,
    t: &mut T,
) -> Result<LightProperties, CieError> {
    let xyz = system.rgb_to_xyz(rgb)?;
    properties_of_light(xyz, system.white, t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trace::NoTrace;

    #[test]
    fn grey_has_no_hue_and_red_is_reddish() {
        let grey = properties_of_rgb(DVec3::splat(0.5), RgbSystem::NTSC, &mut NoTrace).unwrap();
        assert_eq!(grey.hue, Dominance::White);
        assert_eq!(grey.chromaticity(), None);
        assert!((grey.brightness - 0.5).abs() < 1e-12);
        let red = properties_of_rgb(DVec3::X, RgbSystem::NTSC, &mut NoTrace).unwrap();
        let (w, p) = red.chromaticity().unwrap();
        // NTSC red (0.67, 0.33) has x + y = 1: a hair outside the 1931 locus (purity 1.0005).
        // 611.312 nm and purity 1.000544: the ray from C through (0.67, 0.33) meets the 1 nm
        // polyline between 611 and 612 nm (a ray cast written apart from the bisection).
        assert!((w - 611.312).abs() < 0.01 && (p - 1.000544).abs() < 1e-5, "{w} {p}");
        // Y of the red primary: 0.298903, colour-science's NTSC (1953) matrix (same white C).
        assert!((red.brightness - 0.298903070).abs() < 1e-9);
    }

    #[test]
    fn black_has_no_chromaticity() {
        assert_eq!(properties_of_rgb(DVec3::ZERO, RgbSystem::NTSC, &mut NoTrace), Err(CieError::ZeroSum));
    }
}
