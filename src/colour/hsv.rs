//! The HSV hexcone (notes, HSV Colour Model; Smith 1978; Foley et al. §13.3.4, RGB_To_HSV and
//! HSV_To_RGB): hue H in degrees around the vertical axis (red 0°, green 120°, blue 240°),
//! saturation S from 0 on the centre line to 1 on the sides, value V from 0 at the apex (black)
//! to 1 at the top. V = max(R, G, B), S = (max − min) / max.
//!
//! Limits, as the notes say: for S = 0 (the centre line, the greys) the hue is irrelevant, and
//! at the apex (V = 0) both H and S are; chiaro answers 0 for each, and the trace says
//! `Achromatic(.., hue: Undefined)` and `SaturationUndefined(at: Black)`.

use serde::{Deserialize, Serialize};

use crate::trace::{ColourStep, Pole, Step, Tracer, Undefined};

use super::error::ColourError;
use super::hue::{extremes, from_hexagon, wrap_traced};
use super::model::Model;
use super::rgb::Rgb;

/// A colour in the HSV hexcone: H in degrees in [0, 360), S and V in [0, 1].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Hsv {
    /// Hue, degrees.
    pub h: f64,
    /// Saturation, 0..1: 0 grey, 1 no white in it.
    pub s: f64,
    /// Value, 0..1: 0 black, 1 the brightest of that hue (the hexcone's top).
    pub v: f64,
}

impl Hsv {
    /// A colour from its components (not checked).
    #[inline]
    pub const fn new(h: f64, s: f64, v: f64) -> Hsv {
        Hsv { h, s, v }
    }

    /// The components in H, S, V order.
    #[inline]
    pub const fn to_array(self) -> [f64; 3] {
        [self.h, self.s, self.v]
    }

    /// A colour from its components in H, S, V order (not checked).
    #[inline]
    pub const fn from_array([h, s, v]: [f64; 3]) -> Hsv {
        Hsv { h, s, v }
    }

    /// RGB to HSV. Input outside the cube is clamped into it. Steps: `Extremes`, then
    /// `Achromatic` (and `SaturationUndefined(at: Black)` when V = 0) or `HueSector`.
    ///
    /// Degenerate cases: max = min gives (0, 0, V). Never NaN: S divides by V only when
    /// max − min > 0, so V > 0; a hue a hair below 0 (e.g. (1, 0, 1e-17)) is 0, not 360.
    pub fn from_rgb<T: Tracer>(c: Rgb, t: &mut T) -> Hsv {
        let e = extremes(c.clamped(), t);
        match e.hue {
            None => {
                if e.max == 0.0 {
                    t.emit(|| Step::Colour(ColourStep::SaturationUndefined { at: Pole::Black }));
                }
                Hsv::new(0.0, 0.0, e.max)
            }
            // Δ ≤ max, so S ≤ 1 without a clamp.
            Some(h) => Hsv::new(h, (e.max - e.min) / e.max, e.max),
        }
    }

    /// [`from_rgb`](Self::from_rgb) for a colour that must be in the cube.
    ///
    /// # Errors
    ///
    /// [`ColourError`] naming the first component that is not finite or not in [0, 1].
    pub fn try_from_rgb<T: Tracer>(c: Rgb, t: &mut T) -> Result<Hsv, ColourError> {
        Model::Rgb.check(c.to_array())?;
        Ok(Hsv::from_rgb(c, t))
    }

    /// HSV to RGB. The hue wraps (step `HueWrapped`); S and V outside [0, 1] are clamped.
    /// Steps: `SaturationUndefined(at: Black)` and `Achromatic` when V = 0; `Achromatic` when
    /// S = 0 (a grey of level V, whatever H); else `Hexcone` (max V, min V(1 − S)) and
    /// `HueSector`.
    pub fn to_rgb<T: Tracer>(self, t: &mut T) -> Rgb {
        let h = wrap_traced(self.h, t);
        let s = self.s.clamp(0.0, 1.0);
        let v = self.v.clamp(0.0, 1.0);
        if v == 0.0 {
            t.emit(|| Step::Colour(ColourStep::SaturationUndefined { at: Pole::Black }));
        }
        if v == 0.0 || s == 0.0 {
            t.emit(|| Step::Colour(ColourStep::Achromatic { grey: v, hue: Undefined::Undefined }));
            return Rgb::new(v, v, v);
        }
        let min = v * (1.0 - s);
        t.emit(|| Step::Colour(ColourStep::Hexcone { max: v, min }));
        from_hexagon(h, v, min, t)
    }

    /// [`to_rgb`](Self::to_rgb) for a colour whose S and V must be in [0, 1] and H finite.
    ///
    /// # Errors
    ///
    /// [`ColourError`] naming the first component that fails: H not finite, S or V not in [0, 1].
    pub fn try_to_rgb<T: Tracer>(self, t: &mut T) -> Result<Rgb, ColourError> {
        Model::Hsv.check(self.to_array())?;
        Ok(self.to_rgb(t))
    }
}
