//! The YIQ model of NTSC broadcast television (notes, Color Models: "YIQ used for broadcast TV
//! colour system"): Y the luminance, I and Q the chrominance. The matrix is the NTSC (FCC)
//! one as printed in Foley, van Dam, Feiner, Hughes, *Computer Graphics: Principles and
//! Practice*, 2nd ed., §13.3.3 ([`YiqMatrix::NTSC_FOLEY`]):
//!
//! ```text
//! Y = 0.299 R + 0.587 G + 0.114 B
//! I = 0.596 R − 0.275 G − 0.321 B
//! Q = 0.212 R − 0.523 G + 0.311 B
//! ```
//!
//! The way back is the exact inverse of that matrix (computed in rational arithmetic, then
//! rounded once to f64), so RGB → YIQ → RGB holds to about 1e-16; the three-decimal inverse
//! often printed with it (R = Y + 0.956 I + 0.621 Q ..) would hold only to about 1e-3, and is
//! rejected. The same for the second matrix offered, [`YiqMatrix::COLOUR_SCIENCE`] (the one of
//! the Python colour-science library, with six decimals), which has its own name and inverse.
//!
//! Numerics: each row of I and Q sums to 0 and the row of Y to 1, so the rows are evaluated
//! as Y = B + 0.299 (R − B) + 0.587 (G − B) and I = 0.596 (R − B) − 0.275 (G − B), the same
//! linear map in a form that gives greys I = Q = 0 and Y = grey exactly; and the inverse's
//! first column is exactly 1, so I = Q = 0 gives R = G = B = Y exactly.
//!
//! Ranges over the unit cube: Y in [0, 1], I in [−0.596, 0.596], Q in [−0.523, 0.523] (the sums
//! of each row's positive and of its negative coefficients). A triple inside that box need
//! not be a colour of the cube: the `try_` form says which RGB component leaves it.

use serde::{Deserialize, Serialize};

use crate::trace::{Channel, ColourStep, Step, Tracer, YiqMatrixName};

use super::error::ColourError;
use super::model::Model;
use super::rgb::Rgb;

/// A colour as luminance Y and chrominance I, Q.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Yiq {
    /// Luminance, 0..1 (what a black-and-white set shows).
    pub y: f64,
    /// In-phase chrominance.
    pub i: f64,
    /// Quadrature chrominance.
    pub q: f64,
}

/// An RGB-to-YIQ matrix and its exact inverse.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct YiqMatrix {
    /// Its name (in traces).
    pub name: YiqMatrixName,
    /// Rows Y, I, Q; columns R, G, B.
    pub forward: [[f64; 3]; 3],
    /// Rows R, G, B; columns Y, I, Q: the exact inverse rounded to f64.
    pub inverse: [[f64; 3]; 3],
}

impl YiqMatrix {
    /// NTSC (FCC), as printed in Foley, van Dam, Feiner, Hughes, 2nd ed., §13.3.3.
    pub const NTSC_FOLEY: YiqMatrix = YiqMatrix {
        name: YiqMatrixName::NtscFoley,
        forward: [[0.299, 0.587, 0.114], [0.596, -0.275, -0.321], [0.212, -0.523, 0.311]],
        // The inverse in rational arithmetic (determinant −0.253408), rounded once.
        inverse: [
            [1.0, 0.9556880603611567, 0.6198580944563707],
            [1.0, -0.2715817969440586, -0.6468738161384013],
            [1.0, -1.108177326682662, 1.7050645599191818],
        ],
    };

    /// The matrix of the Python colour-science library (`colour.models.rgb.yiq`, six decimals);
    /// the command line's `yiq-colour-science`.
    pub const COLOUR_SCIENCE: YiqMatrix = YiqMatrix {
        name: YiqMatrixName::ColourScience,
        forward: [[0.299, 0.587, 0.114], [0.595716, -0.274453, -0.321263], [0.211456, -0.522591, 0.311135]],
        // The inverse in rational arithmetic (determinant −0.253281086588), rounded once.
        inverse: [
            [1.0, 0.9562957197589484, 0.6210244164652612],
            [1.0, -0.2721220993185105, -0.6473805968256952],
            [1.0, -1.1069890167364904, 1.7046149983646484],
        ],
    };

    /// The range of the chroma row `row` (1 for I, 2 for Q) over the unit cube: [−h, h] with
    /// h the sum of the row's positive coefficients (the row sums to 0, so its negative
    /// coefficients sum to −h; summing them in f64 would give −0.5960000000000001 for I).
    pub fn chroma_range(&self, row: usize) -> (f64, f64) {
        let hi = self.forward[row].iter().filter(|c| **c > 0.0).sum::<f64>();
        (-hi, hi)
    }
}

/// How far outside the cube YIQ's inverse may land and still be clamped into it: round-off of
/// a triple printed from a colour of the cube, not a colour outside it.
const CUBE_SLACK: f64 = 1e-9;

impl Yiq {
    /// A colour from its components (not checked).
    #[inline]
    pub const fn new(y: f64, i: f64, q: f64) -> Yiq {
        Yiq { y, i, q }
    }

    /// The components in Y, I, Q order.
    #[inline]
    pub const fn to_array(self) -> [f64; 3] {
        [self.y, self.i, self.q]
    }

    /// A colour from its components in Y, I, Q order (not checked).
    #[inline]
    pub const fn from_array([y, i, q]: [f64; 3]) -> Yiq {
        Yiq { y, i, q }
    }

    /// RGB to YIQ with the NTSC (FCC) matrix of Foley et al. Step: `YiqFromRgb`. Linear, so
    /// total; input outside the cube is not clamped.
    #[inline]
    pub fn from_rgb<T: Tracer>(c: Rgb, t: &mut T) -> Yiq {
        Yiq::from_rgb_with(&YiqMatrix::NTSC_FOLEY, c, t)
    }

    /// RGB to YIQ with `matrix`, whose I and Q rows must sum to 0 and Y row to 1 (both of
    /// chiaro's do, exactly in decimal). I and Q are clamped into their
    /// [`chroma_range`](YiqMatrix::chroma_range) against a one-ulp overshoot of the rounding,
    /// so the YIQ of a colour of the cube always passes the `try_` forms' check.
    #[inline]
    pub fn from_rgb_with<T: Tracer>(matrix: &YiqMatrix, c: Rgb, t: &mut T) -> Yiq {
        let m = &matrix.forward;
        let (rb, gb) = (c.r - c.b, c.g - c.b);
        let chroma = |row: usize| {
            let (lo, hi) = matrix.chroma_range(row);
            (m[row][0] * rb + m[row][1] * gb).clamp(lo, hi)
        };
        let yiq = Yiq::new(c.b + m[0][0] * rb + m[0][1] * gb, chroma(1), chroma(2));
        t.emit(|| Step::Colour(ColourStep::YiqFromRgb { matrix: matrix.name, yiq: yiq.to_array() }));
        yiq
    }

    /// [`from_rgb`](Self::from_rgb) for a colour that must be in the cube.
    ///
    /// # Errors
    ///
    /// [`ColourError`] naming the first component that is not finite or not in [0, 1].
    pub fn try_from_rgb<T: Tracer>(c: Rgb, t: &mut T) -> Result<Yiq, ColourError> {
        Model::Rgb.check(c.to_array())?;
        Ok(Yiq::from_rgb(c, t))
    }

    /// YIQ to RGB with the exact inverse of the NTSC matrix. Step: `RgbFromYiq`. The result
    /// may lie outside the cube (see [`try_to_rgb`](Self::try_to_rgb)).
    #[inline]
    pub fn to_rgb<T: Tracer>(self, t: &mut T) -> Rgb {
        self.to_rgb_with(&YiqMatrix::NTSC_FOLEY, t)
    }

    /// YIQ to RGB with the exact inverse of `matrix`.
    #[inline]
    pub fn to_rgb_with<T: Tracer>(self, matrix: &YiqMatrix, t: &mut T) -> Rgb {
        let n = &matrix.inverse;
        let row = |k: usize| self.y + n[k][1] * self.i + n[k][2] * self.q;
        let rgb = Rgb::new(row(0), row(1), row(2));
        t.emit(|| Step::Colour(ColourStep::RgbFromYiq { matrix: matrix.name, rgb: rgb.to_array() }));
        rgb
    }

    /// YIQ to RGB for a triple that must be finite, inside the NTSC box (Y in [0, 1], I in
    /// [−0.596, 0.596], Q in [−0.523, 0.523]) and map into the cube. A component within 1e-9
    /// of the cube is clamped into it (step `Clamped`); farther out is `OutOfGamut`.
    ///
    /// # Errors
    ///
    /// [`ColourError::NotFinite`] or [`ColourError::OutOfRange`] (outside the NTSC box), naming the
    /// component; [`ColourError::OutOfGamut`] when the result is farther than 1e-9 outside the cube.
    pub fn try_to_rgb<T: Tracer>(self, t: &mut T) -> Result<Rgb, ColourError> {
        self.try_to_rgb_with(&YiqMatrix::NTSC_FOLEY, t)
    }

    /// [`try_to_rgb`](Self::try_to_rgb) with `matrix` (its box is that of
    /// [`YiqMatrix::chroma_range`]).
    ///
    /// # Errors
    ///
    /// As [`try_to_rgb`](Self::try_to_rgb), with `matrix`'s box.
    pub(crate) fn try_to_rgb_with<T: Tracer>(
        self,
        matrix: &YiqMatrix,
        t: &mut T,
    ) -> Result<Rgb, ColourError> {
        let model = Model::yiq(matrix.name);
        model.check(self.to_array())?;
        let rgb = self.to_rgb_with(matrix, t);
        let mut out = rgb.to_array();
        for (k, (v, channel)) in out.iter_mut().zip([Channel::R, Channel::G, Channel::B]).enumerate() {
            let to = v.clamp(0.0, 1.0);
            if to == *v {
                continue;
            }
            if (to - *v).abs() > CUBE_SLACK {
                return Err(ColourError::OutOfGamut {
                    model: model.label(),
                    values: self.to_array(),
                    channel: ["R", "G", "B"][k],
                    value: *v,
                });
            }
            let from = *v;
            t.emit(|| Step::Colour(ColourStep::Clamped { channel, from, to }));
            *v = to;
        }
        Ok(Rgb::from_array(out))
    }
}
