//! The CIE chromaticity diagram (notes, CIE Chromaticity Diagram; Properties of Light; the
//! primaries table under RGB Colour Model; textbooks: Hearn & Baker, Foley et al. §13.2).
//!
//! - [`cmf`]: the CIE 1931 2° observer, x̄ ȳ z̄ at 1 nm, 360–830 nm (embedded data).
//! - [`chromaticity`]: XYZ ↔ xyY, `x, y, z = X, Y, Z / (X + Y + Z)`.
//! - [`locus`]: the spectral locus (x(λ), y(λ)), the purple line that closes it, the visible
//!   region.
//! - [`white`]: white points: Illuminant C (the notes' "standard white light"), D65, E, or any.
//! - [`dominant`]: dominant (or complementary) wavelength and excitation purity, and the
//!   complement of a colour through the white point.
//! - [`gamut`]: the triangle of three primaries (the notes' CIE RGB and NTSC table), point in
//!   gamut, area, the mixing line of two colours.
//! - [`rgb_system`]: RGB as an extension of XYZ: the RGB → XYZ matrix from the primaries and
//!   the white point, and back, saying so when a colour is out of gamut.
//! - [`light`]: the notes' properties of light as functions of a colour: hue (dominant
//!   wavelength), saturation (purity), brightness (luminance Y), chromaticity (the pair).
//!
//! Everything the chromaticity-diagram figure needs is public: [`locus::spectral_locus`]
//! (points with wavelengths), [`locus::purple_line`], [`locus::tabulated_chromaticities`]
//! (all 471 rows), [`white::WhitePoint`]'s constants and [`gamut::Gamut`]'s.

pub mod chromaticity;
pub mod cmf;
pub mod dominant;
pub mod gamut;
pub mod light;
pub mod locus;
pub(crate) mod models;
pub mod rgb_system;
pub mod white;

use crate::number::Short;
pub use chromaticity::{Xyy, check_chromaticity, chromaticity_of, xy_to_xyz, xyy_to_xyz, xyz_to_xyy};
pub use dominant::{
    Boundary, Complement, Dominance, Method, complement, dominant_wavelength, dominant_wavelength_with,
};
pub(crate) use gamut::mixing_proportions;
pub use gamut::{Gamut, mix};
pub use light::{LightProperties, properties_of_light, properties_of_rgb};
pub use locus::{LocusPoint, PurpleLine, is_visible, purple_line, spectral_locus, tabulated_chromaticities};
pub use rgb_system::RgbSystem;
pub use white::WhitePoint;

/// Why a CIE computation has no answer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CieError {
    /// An input is NaN or infinite.
    #[error("{field} must be a finite number, got {value}")]
    NotFinite {
        /// Which input.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// A chromaticity coordinate lies outside [0, 1].
    #[error("{field} must lie in [0, 1], got {}", Short(*value))]
    OutOfRange {
        /// Which coordinate.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// x + y > 1, so z = 1 − x − y would be negative.
    #[error("x + y must not exceed 1 (z = 1 - x - y), got x + y = {}", Short(*sum))]
    SumAboveOne {
        /// x + y.
        sum: f64,
    },
    /// X + Y + Z = 0: black has no chromaticity.
    #[error("X + Y + Z = 0: black has no chromaticity")]
    ZeroSum,
    /// X = x/y·Y or Z = z/y·Y is beyond the largest double (y tiny against Y).
    #[error("{field} = {field_lower}/y * Y is too large for a double (y is tiny against Y)", field_lower = if *field == "X" { "x" } else { "z" })]
    Overflow {
        /// Which output, X or Z.
        field: &'static str,
    },
    /// y = 0: X = x/y·Y and Z = z/y·Y are undefined.
    #[error("y = 0: X = x/y * Y and Z = z/y * Y are undefined")]
    ZeroY,
    /// A white point that is not strictly inside the spectral locus.
    #[error("the white point ({}, {}) is not strictly inside the spectral locus", Short(*x), Short(*y))]
    WhiteOutsideLocus {
        /// Its x.
        x: f64,
        /// Its y.
        y: f64,
    },
    /// A white point given by name or as `x,y` that cannot be read.
    #[error("white point {0:?}: expected C, D65, E or x,y (two numbers)")]
    BadWhiteName(String),
    /// The colour is the white point: no ray, so no complement.
    #[error("the colour is the white point itself: it has no complement")]
    AtWhite,
    /// Primaries on one line: their gamut has no area and no inverse matrix.
    #[error("the primaries are collinear: their gamut triangle has no area")]
    DegeneratePrimaries,
    /// A point that is not on the mixing line of two colours (or not between them).
    #[error("the point is not on the segment between the two colours (off by {off})")]
    NotOnMixingLine {
        /// Its distance from the segment.
        off: f64,
    },
    /// The two colours of a mixing line are the same point.
    #[error("the two colours are the same chromaticity: they span no line")]
    SameColours,
    /// XYZ → RGB gave a negative value: the colour is outside the system's gamut.
    #[error("outside the gamut of {system}: RGB would be ({}, {}, {})", rgb[0], rgb[1], rgb[2])]
    OutOfGamut {
        /// The system's name.
        system: &'static str,
        /// The RGB values that were found.
        rgb: [f64; 3],
    },
}

/// Rejects a non-finite input, naming it.
#[inline]
pub(crate) fn finite(field: &'static str, value: f64) -> Result<f64, CieError> {
    if value.is_finite() { Ok(value) } else { Err(CieError::NotFinite { field, value }) }
}
