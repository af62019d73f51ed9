//! The CMY model (notes, CMY colour Model): cyan, magenta and yellow inks on white paper. The
//! cube is RGB's with white (no ink) at the origin and black (every component of the light
//! subtracted) at (1, 1, 1); each ink removes its complement: cyan removes red, magenta green,
//! yellow blue. The notes' formula: (C, M, Y) = (1, 1, 1) − (R, G, B), and back.
//! Limits: no black ink (CMYK) and no ink model beyond the notes' subtraction.

use serde::{Deserialize, Serialize};

use crate::trace::{ColourStep, Step, Tracer};

use super::error::ColourError;
use super::model::Model;
use super::rgb::Rgb;

/// A colour as amounts of cyan, magenta and yellow ink, each in [0, 1].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Cmy {
    /// Cyan ink, 0..1 (it removes red).
    pub c: f64,
    /// Magenta ink, 0..1 (it removes green).
    pub m: f64,
    /// Yellow ink, 0..1 (it removes blue).
    pub y: f64,
}

impl Cmy {
    /// A colour from its components (not checked).
    #[inline]
    pub const fn new(c: f64, m: f64, y: f64) -> Cmy {
        Cmy { c, m, y }
    }

    /// The components in C, M, Y order.
    #[inline]
    pub const fn to_array(self) -> [f64; 3] {
        [self.c, self.m, self.y]
    }

    /// A colour from its components in C, M, Y order (not checked).
    #[inline]
    pub const fn from_array([c, m, y]: [f64; 3]) -> Cmy {
        Cmy { c, m, y }
    }

    /// CMY = (1, 1, 1) − RGB. Step: `CmyFromRgb`. Exact on [0, 1] (1 − x is exact for
    /// x in [0.5, 1] and rounds once below), and its own inverse up to that rounding.
    #[inline]
    pub fn from_rgb<T: Tracer>(c: Rgb, t: &mut T) -> Cmy {
        let cmy = Cmy::new(1.0 - c.r, 1.0 - c.g, 1.0 - c.b);
        t.emit(|| Step::Colour(ColourStep::CmyFromRgb { cmy: cmy.to_array() }));
        cmy
    }

    /// [`from_rgb`](Self::from_rgb) for a colour that must be in the cube.
    ///
    /// # Errors
    ///
    /// [`ColourError`] naming the first component that is not finite or not in [0, 1].
    pub fn try_from_rgb<T: Tracer>(c: Rgb, t: &mut T) -> Result<Cmy, ColourError> {
        Model::Rgb.check(c.to_array())?;
        Ok(Cmy::from_rgb(c, t))
    }

    /// RGB = (1, 1, 1) − CMY. Step: `RgbFromCmy`.
    #[inline]
    pub fn to_rgb<T: Tracer>(self, t: &mut T) -> Rgb {
        let rgb = Rgb::new(1.0 - self.c, 1.0 - self.m, 1.0 - self.y);
        t.emit(|| Step::Colour(ColourStep::RgbFromCmy { rgb: rgb.to_array() }));
        rgb
    }

    /// [`to_rgb`](Self::to_rgb) for inks that must be in [0, 1].
    ///
    /// # Errors
    ///
    /// [`ColourError`] naming the first ink that is not finite or not in [0, 1].
    pub fn try_to_rgb<T: Tracer>(self, t: &mut T) -> Result<Rgb, ColourError> {
        Model::Cmy.check(self.to_array())?;
        Ok(self.to_rgb(t))
    }
}
