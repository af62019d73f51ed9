//! The HLS double hexcone (notes, HLS Colour Model; Foley et al. §13.3.5, RGB_To_HLS and
//! HLS_To_RGB): hue H in degrees, lightness L = (max + min) / 2 from black (L = 0) to white
//! (L = 1), saturation S from the grey axis (0) to the pure hue (S = 1 at L = 0.5).
//! In the lower half (L ≤ 0.5) S = (max − min) / (max + min); in the upper half
//! S = (max − min) / (2 − max − min).
//!
//! Two hue origins: [`HueOrigin::Standard`] puts red at 0° as HSV does (Foley et al.);
//! [`HueOrigin::Tektronix`] puts blue at 0°, magenta at 60°, red at 120° and yellow at 180°,
//! as the notes say of the model "used by Tektronix": the same order turned by 120°.
//!
//! Limits: at S = 0 the hue is irrelevant, at L = 0 and L = 1 both H and S are; chiaro answers
//! 0 for each (also in the Tektronix origin: an achromatic colour's hue is 0, not 120).
//!
//! Numerics: S is computed from max and min, never from L: for (1, 1, 0.9999999999999999),
//! L rounds to 1 and 2 − 2L would be 0, while 2 − max − min = 2⁻⁵³ and S = 1.
//! Rejected: Foley's `Value(n1, n2, hue)` helper for the way back: it is the hexagon of
//! [`Hsv`](super::Hsv) with max = m2 and min = m1, so both models share one.

use serde::{Deserialize, Serialize};

use crate::trace::{ColourStep, Half, Pole, Step, Tracer, Undefined};

use super::error::ColourError;
use super::hue::{extremes, from_hexagon, wrap_degrees, wrap_traced};
use super::model::Model;
use super::rgb::Rgb;

/// Where hue 0° is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum HueOrigin {
    /// Red at 0°, green 120°, blue 240° (Foley et al., Smith; the same as HSV).
    #[default]
    Standard,
    /// Blue at 0°, magenta 60°, red 120°, yellow 180° (notes, HLS Colour Model): standard + 120°.
    Tektronix,
}

impl HueOrigin {
    /// The rotation from the standard origin: tektronix = standard + 120°.
    const TEKTRONIX_TURN: f64 = 120.0;
}

/// A colour in the HLS double hexcone: H in degrees in [0, 360) from its [`HueOrigin`],
/// L and S in [0, 1].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Hls {
    /// Hue, degrees.
    pub h: f64,
    /// Lightness, 0..1: 0 black, 0.5 the pure hues, 1 white.
    pub l: f64,
    /// Saturation, 0..1: 0 grey, 1 the most the lightness allows.
    pub s: f64,
}

impl Hls {
    /// A colour from its components (not checked).
    #[inline]
    pub const fn new(h: f64, l: f64, s: f64) -> Hls {
        Hls { h, l, s }
    }

    /// The components in H, L, S order.
    #[inline]
    pub const fn to_array(self) -> [f64; 3] {
        [self.h, self.l, self.s]
    }

    /// A colour from its components in H, L, S order (not checked).
    #[inline]
    pub const fn from_array([h, l, s]: [f64; 3]) -> Hls {
        Hls { h, l, s }
    }

    /// RGB to HLS with the hue measured from `origin`. Input outside the cube is clamped.
    /// Steps: `Extremes`; then `Achromatic` (and `SaturationUndefined` at black or white) or
    /// `HueSector`, `DoubleHexcone` and, for Tektronix, `HueOrigin`.
    ///
    /// Degenerate cases: max = min gives (0, L, 0). Never NaN: the divisor max + min (lower
    /// half) or (1 − max) + (1 − min) (upper half) is 0 only on the achromatic axis.
    pub fn from_rgb<T: Tracer>(c: Rgb, origin: HueOrigin, t: &mut T) -> Hls {
        let e = extremes(c.clamped(), t);
        let sum = e.max + e.min;
        let l = sum / 2.0;
        let Some(standard) = e.hue else {
            if l == 0.0 || l == 1.0 {
                let at = if l == 0.0 { Pole::Black } else { Pole::White };
                t.emit(|| Step::Colour(ColourStep::SaturationUndefined { at }));
            }
            return Hls::new(0.0, l, 0.0);
        };
        let delta = e.max - e.min;
        // Step: DoubleHexcone. `sum ≤ 1` is L ≤ 0.5 without the rounding of the halving.
        let (half, s) = if sum <= 1.0 {
            (Half::Lower, delta / sum)
        } else {
            // 1 − max is exact here (max ≥ 0.5); the clamp absorbs the rounding of 1 − min.
            (Half::Upper, (delta / ((1.0 - e.max) + (1.0 - e.min))).min(1.0))
        };
        t.emit(|| Step::Colour(ColourStep::DoubleHexcone { lightness: l, half, max: e.max, min: e.min }));
        Hls::new(to_origin(standard, origin, t), l, s)
    }

    /// [`from_rgb`](Self::from_rgb) for a colour that must be in the cube.
    ///
    /// # Errors
    ///
    /// [`ColourError`] naming the first component that is not finite or not in [0, 1].
    pub fn try_from_rgb<T: Tracer>(c: Rgb, origin: HueOrigin, t: &mut T) -> Result<Hls, ColourError> {
        Model::Rgb.check(c.to_array())?;
        Ok(Hls::from_rgb(c, origin, t))
    }

    /// HLS (hue from `origin`) to RGB. The hue wraps (step `HueWrapped`); L and S outside
    /// [0, 1] are clamped. Steps: `HueOrigin` (Tektronix); at L = 0 or 1
    /// `SaturationUndefined` and `Achromatic`; at S = 0 `Achromatic` (a grey of level L);
    /// else `DoubleHexcone` (m2 = L + S·min(L, 1 − L), m1 = 2L − m2) and `HueSector`.
    pub fn to_rgb<T: Tracer>(self, origin: HueOrigin, t: &mut T) -> Rgb {
        let h = wrap_traced(self.h, t);
        let h = from_origin(h, origin, t);
        let l = self.l.clamp(0.0, 1.0);
        let s = self.s.clamp(0.0, 1.0);
        if l == 0.0 || l == 1.0 {
            let at = if l == 0.0 { Pole::Black } else { Pole::White };
            t.emit(|| Step::Colour(ColourStep::SaturationUndefined { at }));
        }
        if l == 0.0 || l == 1.0 || s == 0.0 {
            t.emit(|| Step::Colour(ColourStep::Achromatic { grey: l, hue: Undefined::Undefined }));
            return Rgb::new(l, l, l);
        }
        // m2 ≤ 1 and m1 ≥ 0 hold in f64 too: L + S(1 − L) ≤ L + (1 − L) = 1, with 1 − L exact.
        let (half, max) =
            if l <= 0.5 { (Half::Lower, l * (1.0 + s)) } else { (Half::Upper, l + s * (1.0 - l)) };
        let min = (2.0 * l - max).max(0.0);
        t.emit(|| Step::Colour(ColourStep::DoubleHexcone { lightness: l, half, max, min }));
        from_hexagon(h, max, min, t)
    }

    /// [`to_rgb`](Self::to_rgb) for a colour whose L and S must be in [0, 1] and H finite.
    ///
    /// # Errors
    ///
    /// [`ColourError`] naming the first component that fails: H not finite, L or S not in [0, 1].
    pub fn try_to_rgb<T: Tracer>(self, origin: HueOrigin, t: &mut T) -> Result<Rgb, ColourError> {
        Model::hls(origin).check(self.to_array())?;
        Ok(self.to_rgb(origin, t))
    }
}

/// A standard hue (red 0°) measured from `origin`.
#[inline]
fn to_origin<T: Tracer>(standard: f64, origin: HueOrigin, t: &mut T) -> f64 {
    match origin {
        HueOrigin::Standard => standard,
        HueOrigin::Tektronix => {
            let tektronix = wrap_degrees(standard + HueOrigin::TEKTRONIX_TURN);
            t.emit(|| Step::Colour(ColourStep::HueOrigin { standard, tektronix }));
            tektronix
        }
    }
}

/// A hue in [0, 360) measured from `origin`, as a standard hue (red 0°).
#[inline]
fn from_origin<T: Tracer>(h: f64, origin: HueOrigin, t: &mut T) -> f64 {
    match origin {
        HueOrigin::Standard => h,
        HueOrigin::Tektronix => {
            let standard = wrap_degrees(h - HueOrigin::TEKTRONIX_TURN);
            t.emit(|| Step::Colour(ColourStep::HueOrigin { standard, tektronix: h }));
            standard
        }
    }
}
