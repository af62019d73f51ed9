//! The models by name, and conversion between any two through RGB: `from` → RGB → `to`, each
//! leg traced by the model's own conversion. The command line's `colour convert` is this.
//!
//! A [`Model`] knows its components' letters and ranges, so the check of a triple (finite,
//! in range, hue wrapped instead) is written once here and every `try_` form uses it.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::trace::{Tracer, YiqMatrixName};

use super::cie::RgbSystem;
use super::cmy::Cmy;
use super::error::ColourError;
use super::hls::{Hls, HueOrigin};
use super::hsv::Hsv;
use super::rgb::Rgb;
use super::yiq::{Yiq, YiqMatrix};

/// A colour model, as named on the command line (`rgb`, `hls-tektronix`, ...).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Model {
    /// The RGB unit cube: R, G, B.
    Rgb,
    /// Inks: C, M, Y = 1 − R, G, B.
    Cmy,
    /// The hexcone: H (degrees, red 0°), S, V.
    Hsv,
    /// The double hexcone, red at 0°: H, L, S.
    Hls,
    /// The double hexcone, blue at 0° (Tektronix): H, L, S.
    HlsTektronix,
    /// NTSC television (Foley et al.'s matrix): Y, I, Q.
    Yiq,
    /// CIE XYZ, through an RGB system (NTSC with Illuminant C by default): X, Y, Z.
    Xyz,
    /// CIE xyY, through an RGB system: x, y, Y.
    Xyy,
    /// YIQ with the colour-science library's matrix (six decimals): Y, I, Q.
    YiqColourScience,
}

/// The range of one component.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Range {
    /// An angle in degrees: any finite value, taken round the circle into [0, 360).
    Degrees,
    /// A closed interval.
    Closed(f64, f64),
}

impl Model {
    /// Every model, in the order of the command line's help.
    pub const ALL: [Model; 9] = [
        Model::Rgb,
        Model::Cmy,
        Model::Hsv,
        Model::Hls,
        Model::HlsTektronix,
        Model::Yiq,
        Model::Xyz,
        Model::Xyy,
        Model::YiqColourScience,
    ];

    /// The HLS model with the given hue origin.
    pub fn hls(origin: HueOrigin) -> Model {
        match origin {
            HueOrigin::Standard => Model::Hls,
            HueOrigin::Tektronix => Model::HlsTektronix,
        }
    }

    /// The YIQ model of the given matrix.
    pub fn yiq(matrix: YiqMatrixName) -> Model {
        match matrix {
            YiqMatrixName::NtscFoley => Model::Yiq,
            YiqMatrixName::ColourScience => Model::YiqColourScience,
        }
    }

    /// The name on the command line and in JSON: `"hsv"`, `"hls-tektronix"`.
    pub fn name(self) -> &'static str {
        match self {
            Model::Rgb => "rgb",
            Model::Cmy => "cmy",
            Model::Hsv => "hsv",
            Model::Hls => "hls",
            Model::HlsTektronix => "hls-tektronix",
            Model::Yiq => "yiq",
            Model::Xyz => "xyz",
            Model::Xyy => "xyy",
            Model::YiqColourScience => "yiq-colour-science",
        }
    }

    /// The name in messages: `"HSV"`, `"HLS (Tektronix)"`.
    pub fn label(self) -> &'static str {
        match self {
            Model::Rgb => "RGB",
            Model::Cmy => "CMY",
            Model::Hsv => "HSV",
            Model::Hls => "HLS",
            Model::HlsTektronix => "HLS (Tektronix)",
            Model::Yiq => "YIQ",
            Model::Xyz => "XYZ",
            Model::Xyy => "xyY",
            Model::YiqColourScience => "YIQ (colour-science)",
        }
    }

    /// The components' letters in the model's order (HLS is H, L, S).
    pub fn letters(self) -> [&'static str; 3] {
        match self {
            Model::Rgb => ["R", "G", "B"],
            Model::Cmy => ["C", "M", "Y"],
            Model::Hsv => ["H", "S", "V"],
            Model::Hls | Model::HlsTektronix => ["H", "L", "S"],
            Model::Yiq | Model::YiqColourScience => ["Y", "I", "Q"],
            Model::Xyz => ["X", "Y", "Z"],
            Model::Xyy => ["x", "y", "Y"],
        }
    }

    /// The components' ranges. YIQ's I and Q ranges are those its matrix reaches from the
    /// unit cube: with the NTSC matrix I in [−0.596, 0.596], Q in [−0.523, 0.523]; with
    /// colour-science's I in [−0.595716, 0.595716], Q in [−0.522591, 0.522591].
    pub fn ranges(self) -> [Range; 3] {
        const UNIT: Range = Range::Closed(0.0, 1.0);
        match self {
            Model::Rgb | Model::Cmy => [UNIT; 3],
            Model::Hsv | Model::Hls | Model::HlsTektronix => [Range::Degrees, UNIT, UNIT],
            Model::Yiq | Model::YiqColourScience => {
                let m = self.yiq_matrix().unwrap_or(&YiqMatrix::NTSC_FOLEY);
                let (i, q) = (m.chroma_range(1), m.chroma_range(2));
                [UNIT, Range::Closed(i.0, i.1), Range::Closed(q.0, q.1)]
            }
            // Relative XYZ (the white has Y = 1): X and Z up to 2, more than any colour of the
            // NTSC or CIE RGB cube reaches (NTSC's white has Z = 1.18).
            Model::Xyz => [Range::Closed(0.0, 2.0), UNIT, Range::Closed(0.0, 2.0)],
            Model::Xyy => [UNIT; 3],
        }
    }

    /// The matrix of a YIQ model.
    pub(crate) fn yiq_matrix(self) -> Option<&'static YiqMatrix> {
        match self {
            Model::Yiq => Some(&YiqMatrix::NTSC_FOLEY),
            Model::YiqColourScience => Some(&YiqMatrix::COLOUR_SCIENCE),
            _ => None,
        }
    }

    /// Checks a triple in this model: every component finite and in its range, a hue taken
    /// round the circle into [0, 360). The error names the first component that fails.
    ///
    /// # Errors
    ///
    /// [`ColourError::NotFinite`] or [`ColourError::OutOfRange`], naming the first component that fails.
    pub fn check(self, values: [f64; 3]) -> Result<[f64; 3], ColourError> {
        let mut out = values;
        for ((v, letter), range) in out.iter_mut().zip(self.letters()).zip(self.ranges()) {
            if !v.is_finite() {
                return Err(ColourError::NotFinite { model: self.label(), component: letter, value: *v });
            }
            match range {
                Range::Degrees => *v = super::hue::wrap_degrees(*v),
                Range::Closed(min, max) => {
                    if !(min..=max).contains(v) {
                        return Err(ColourError::OutOfRange {
                            model: self.label(),
                            component: letter,
                            value: *v,
                            min,
                            max,
                        });
                    }
                }
            }
        }
        Ok(out)
    }

    /// A triple of this model to RGB (the plain, total conversion: components outside their
    /// range are clamped, YIQ's result may leave the cube).
    pub fn to_rgb<T: Tracer>(self, values: [f64; 3], t: &mut T) -> Rgb {
        match self {
            Model::Rgb => Rgb::from_array(values),
            Model::Cmy => Cmy::from_array(values).to_rgb(t),
            Model::Hsv => Hsv::from_array(values).to_rgb(t),
            Model::Hls => Hls::from_array(values).to_rgb(HueOrigin::Standard, t),
            Model::HlsTektronix => Hls::from_array(values).to_rgb(HueOrigin::Tektronix, t),
            Model::Yiq => Yiq::from_array(values).to_rgb(t),
            Model::Xyz | Model::Xyy => super::cie::models::to_rgb(self, values, RgbSystem::NTSC, t),
            Model::YiqColourScience => Yiq::from_array(values).to_rgb_with(&YiqMatrix::COLOUR_SCIENCE, t),
        }
    }

    /// A checked triple of this model to RGB: the result is in the cube.
    ///
    /// # Errors
    ///
    /// [`ColourError`] naming the component: not finite or out of its range ([`Model::check`]), or
    /// a triple that maps outside the RGB cube beyond round-off (YIQ, XYZ, xyY).
    pub fn try_to_rgb<T: Tracer>(self, values: [f64; 3], t: &mut T) -> Result<Rgb, ColourError> {
        match self {
            Model::Rgb => self.check(values).map(Rgb::from_array),
            Model::Cmy => Cmy::from_array(values).try_to_rgb(t),
            Model::Hsv => Hsv::from_array(values).try_to_rgb(t),
            Model::Hls => Hls::from_array(values).try_to_rgb(HueOrigin::Standard, t),
            Model::HlsTektronix => Hls::from_array(values).try_to_rgb(HueOrigin::Tektronix, t),
            Model::Yiq => Yiq::from_array(values).try_to_rgb(t),
            Model::Xyz | Model::Xyy => super::cie::models::try_to_rgb(self, values, RgbSystem::NTSC, t),
            Model::YiqColourScience => Yiq::from_array(values).try_to_rgb_with(&YiqMatrix::COLOUR_SCIENCE, t),
        }
    }

    /// An RGB colour as a triple of this model, in its letter order.
    pub fn from_rgb<T: Tracer>(self, c: Rgb, t: &mut T) -> [f64; 3] {
        match self {
            Model::Rgb => c.to_array(),
            Model::Cmy => Cmy::from_rgb(c, t).to_array(),
            Model::Hsv => Hsv::from_rgb(c, t).to_array(),
            Model::Hls => Hls::from_rgb(c, HueOrigin::Standard, t).to_array(),
            Model::HlsTektronix => Hls::from_rgb(c, HueOrigin::Tektronix, t).to_array(),
            Model::Yiq => Yiq::from_rgb(c, t).to_array(),
            Model::Xyz | Model::Xyy => super::cie::models::from_rgb(self, c, RgbSystem::NTSC, t),
            Model::YiqColourScience => Yiq::from_rgb_with(&YiqMatrix::COLOUR_SCIENCE, c, t).to_array(),
        }
    }
}

/// Converts a triple from one model to another through RGB. The input is checked
/// ([`Model::check`]: finite, in range, hue wrapped); the error names the component.
///
/// `convert(Model::Hsv, Model::Rgb, [0.0, 1.0, 1.0], &mut NoTrace)` is `Ok([1.0, 0.0, 0.0])`.
///
/// # Errors
///
/// [`ColourError`] naming the component: a non-finite or out-of-range input, or a result outside the RGB cube
/// (YIQ, XYZ and xyY can leave it).
pub fn convert<T: Tracer>(
    from: Model,
    to: Model,
    values: [f64; 3],
    t: &mut T,
) -> Result<[f64; 3], ColourError> {
    convert_in(from, to, values, RgbSystem::NTSC, t)
}

/// [`convert`], with XYZ and xyY taken through the RGB system `system` (NTSC or CIE RGB).
///
/// # Errors
///
/// As [`convert`].
pub fn convert_in<T: Tracer>(
    from: Model,
    to: Model,
    values: [f64; 3],
    system: RgbSystem,
    t: &mut T,
) -> Result<[f64; 3], ColourError> {
    use super::cie::models;
    let rgb = match from {
        Model::Xyz | Model::Xyy => models::try_to_rgb(from, values, system, t)?,
        _ => from.try_to_rgb(values, t)?,
    };
    Ok(match to {
        Model::Xyz | Model::Xyy => models::from_rgb(to, rgb, system, t),
        _ => to.from_rgb(rgb, t),
    })
}

impl fmt::Display for Model {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Model {
    type Err = ColourError;

    /// A model by its command-line name (case-insensitive).
    fn from_str(s: &str) -> Result<Model, ColourError> {
        Model::ALL.into_iter().find(|m| m.name().eq_ignore_ascii_case(s)).ok_or_else(|| {
            ColourError::UnknownModel { name: s.to_owned(), known: Model::ALL.map(Model::name).join(", ") }
        })
    }
}
