//! XYZ and xyY (notes, CIE Chromaticity Diagram): the chromaticity values are the amounts of
//! the three CIE primaries normalised against X + Y + Z,
//!
//! ```text
//! x = X / (X + Y + Z),  y = Y / (X + Y + Z),  z = Z / (X + Y + Z),   x + y + z = 1,
//! ```
//!
//! and a colour is described completely by x, y and the luminance Y, from which
//! `z = 1 − x − y`, `X = x/y · Y`, `Z = z/y · Y`. (The notes print the last two as
//! "x = α/γ Y, z = Z/γ Y", writing α, γ for x, y: the same formulas.)
//!
//! Limits: X + Y + Z = 0 (black) has no chromaticity and y = 0 fixes no X or Z: both are
//! errors ([`CieError::ZeroSum`], [`CieError::ZeroY`]), never NaN.

use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

use super::{CieError, finite};
use crate::trace::{CieStep, NoTrace, Step, Tracer};

/// A colour as chromaticity (x, y) and luminance Y.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Xyy {
    /// x = X / (X + Y + Z).
    pub x: f64,
    /// y = Y / (X + Y + Z).
    pub y: f64,
    /// The luminance Y.
    pub luminance: f64,
}

impl Xyy {
    /// The chromaticity (x, y).
    #[inline]
    pub fn xy(&self) -> DVec2 {
        DVec2::new(self.x, self.y)
    }
}

/// XYZ → xyY. Steps: `Normalise`.
///
/// Any finite X, Y, Z with a non-zero sum has an answer; X + Y + Z = 0 is
/// [`CieError::ZeroSum`] (black has no chromaticity), a non-finite value `NotFinite`.
///
/// # Errors
///
/// [`CieError::ZeroSum`] when X + Y + Z = 0, [`CieError::NotFinite`] for a NaN or infinite value.
pub fn xyz_to_xyy<T: Tracer>(xyz: DVec3, t: &mut T) -> Result<Xyy, CieError> {
    finite("X", xyz.x)?;
    finite("Y", xyz.y)?;
    finite("Z", xyz.z)?;
    // Normalise: divide each amount by the sum X + Y + Z, all three first scaled by a power
    // of two (exact) that brings the largest near 1, so that a sum past f64's range (X = Y = Z
    // = 1e308) or below it still gives the ratios.
    let (a, b) = power_of_two_near(xyz.abs().max_element());
    let scaled = xyz * a * b;
    let scaled_sum = scaled.x + scaled.y + scaled.z;
    if scaled_sum == 0.0 {
        return Err(CieError::ZeroSum);
    }
    let c = scaled / scaled_sum;
    let sum = scaled_sum / a / b;
    t.emit(|| Step::Cie(CieStep::Normalise { xyz: xyz.to_array(), sum, chromaticity: c.to_array() }));
    Ok(Xyy { x: c.x, y: c.y, luminance: xyz.y })
}

/// A power of two near `m`'s reciprocal, as two factors (its square root's neighbours, so that
/// neither overflows for the smallest subnormal `m`): multiplying by them is exact and brings
/// `m` into [0.25, 1]. (1, 1) for 0.
fn power_of_two_near(m: f64) -> (f64, f64) {
    if m == 0.0 {
        return (1.0, 1.0);
    }
    let e = m.log2().floor() as i32 + 1;
    (2f64.powi(-e / 2), 2f64.powi(-e + e / 2))
}

/// The chromaticity (x, y) of a colour given by X, Y, Z (see [`xyz_to_xyy`]).
///
/// # Errors
///
/// As [`xyz_to_xyy`]: a zero sum or a non-finite value.
pub fn chromaticity_of(xyz: DVec3) -> Result<DVec2, CieError> {
    xyz_to_xyy(xyz, &mut NoTrace).map(|c| c.xy())
}

/// xyY → XYZ: z = 1 − x − y, X = x/y·Y, Z = z/y·Y. Steps: `FromChromaticity`.
///
/// y = 0 is [`CieError::ZeroY`] (whatever Y is); a non-finite value `NotFinite`. x and y are
/// not range-checked here (see [`check_chromaticity`] for input from a user).
///
/// # Errors
///
/// [`CieError::ZeroY`] when y = 0, [`CieError::NotFinite`] for a NaN or infinite value,
/// [`CieError::Overflow`] when X or Z is beyond the largest double.
pub fn xyy_to_xyz<T: Tracer>(c: Xyy, t: &mut T) -> Result<DVec3, CieError> {
    finite("x", c.x)?;
    finite("y", c.y)?;
    finite("Y", c.luminance)?;
    if c.y == 0.0 {
        return Err(CieError::ZeroY);
    }
    // FromChromaticity: the third amount, then scale by Y / y — or, where Y / y overflows
    // (Y = 1e308, y = 0.5), by 1 / y and then Y. An answer past the largest double (y tiny
    // against Y) is refused, never printed as inf.
    let z = 1.0 - c.x - c.y;
    let k = c.luminance / c.y;
    let scaled = |field: &'static str, a: f64| {
        let v = if k.is_finite() { a * k } else { a / c.y * c.luminance };
        if v.is_finite() { Ok(v) } else { Err(CieError::Overflow { field }) }
    };
    let xyz = DVec3::new(scaled("X", c.x)?, c.luminance, scaled("Z", z)?);
    t.emit(|| {
        Step::Cie(CieStep::FromChromaticity {
            chromaticity: [c.x, c.y, z],
            luminance: c.luminance,
            xyz: xyz.to_array(),
        })
    });
    Ok(xyz)
}

/// The XYZ of chromaticity `xy` at luminance `luminance` (see [`xyy_to_xyz`]).
///
/// # Errors
///
/// As [`xyy_to_xyz`]: y = 0, a non-finite value, or an overflow.
pub fn xy_to_xyz(xy: DVec2, luminance: f64) -> Result<DVec3, CieError> {
    xyy_to_xyz(Xyy { x: xy.x, y: xy.y, luminance }, &mut NoTrace)
}

/// Checks a chromaticity given by a user: x and y finite, each in [0, 1], and x + y ≤ 1
/// (within 1e-12, so that a point of the tabulated locus, whose x + y rounds to just above 1,
/// is accepted).
///
/// # Errors
///
/// [`CieError::NotFinite`], [`CieError::OutOfRange`] (x or y outside [0, 1]) or [`CieError::SumAboveOne`] (x
/// + y > 1), naming the coordinate.
pub fn check_chromaticity(x: f64, y: f64) -> Result<DVec2, CieError> {
    finite("x", x)?;
    finite("y", y)?;
    for (field, value) in [("x", x), ("y", y)] {
        if !(0.0..=1.0).contains(&value) {
            return Err(CieError::OutOfRange { field, value });
        }
    }
    if x + y > 1.0 + 1e-12 {
        return Err(CieError::SumAboveOne { sum: x + y });
    }
    Ok(DVec2::new(x, y))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trace::Recorder;

    /// Hand calculation: X, Y, Z = 0.2, 0.3, 0.5 sum to 1, so x, y, z = 0.2, 0.3, 0.5.
    #[test]
    fn normalises_by_the_sum() {
        let mut r = Recorder::new();
        let c = xyz_to_xyy(DVec3::new(2.0, 3.0, 5.0), &mut r).unwrap();
        assert_eq!((c.x, c.y, c.luminance), (0.2, 0.3, 3.0));
        assert_eq!(
            r.steps(),
            [Step::Cie(CieStep::Normalise {
                xyz: [2.0, 3.0, 5.0],
                sum: 10.0,
                chromaticity: [0.2, 0.3, 0.5]
            })]
        );
    }

    #[test]
    fn back_from_xyy() {
        let xyz = xyy_to_xyz(Xyy { x: 0.2, y: 0.3, luminance: 3.0 }, &mut NoTrace).unwrap();
        assert!((xyz - DVec3::new(2.0, 3.0, 5.0)).length() < 1e-12);
    }

    #[test]
    fn degenerate_inputs_are_errors_not_nan() {
        assert_eq!(chromaticity_of(DVec3::ZERO), Err(CieError::ZeroSum));
        assert_eq!(chromaticity_of(DVec3::new(1.0, -1.0, 0.0)), Err(CieError::ZeroSum));
        assert_eq!(xy_to_xyz(DVec2::new(0.3, 0.0), 1.0), Err(CieError::ZeroY));
        assert_eq!(xy_to_xyz(DVec2::new(0.3, 0.0), 0.0), Err(CieError::ZeroY));
        assert!(matches!(chromaticity_of(DVec3::new(f64::NAN, 1.0, 1.0)), Err(CieError::NotFinite { .. })));
    }

    /// Hand calculation: X = Y = Z gives x = y = 1/3 whatever their size; 1e308 · 3 would
    /// overflow the sum, 5e-324 · 3 is still exact in subnormals.
    #[test]
    fn chromaticity_at_the_ends_of_the_range() {
        let third = 1.0 / 3.0;
        for v in [1e308, f64::MAX, 5e-324, 1e-310, 1.0] {
            let c = xyz_to_xyy(DVec3::splat(v), &mut NoTrace).unwrap();
            assert!((c.x - third).abs() < 1e-15 && (c.y - third).abs() < 1e-15, "X = Y = Z = {v}: {c:?}");
            assert_eq!(c.luminance, v);
        }
        // Unchanged where the sum was already in range (the scale is a power of two).
        let c = xyz_to_xyy(DVec3::new(0.1, 0.7, 0.3), &mut NoTrace).unwrap();
        assert_eq!((c.x, c.y), (0.1 / (0.1 + 0.7 + 0.3), 0.7 / (0.1 + 0.7 + 0.3)));
    }

    /// x/y · Y with y = 5e-324 is 6e322, past f64: refused, naming X. With Y as small as y the
    /// answer is representable (X = 0.3·Y/y = 0.3) and given.
    #[test]
    fn xyz_past_the_range_is_refused_not_infinite() {
        assert_eq!(xy_to_xyz(DVec2::new(0.3, 5e-324), 1.0), Err(CieError::Overflow { field: "X" }));
        let xyz = xy_to_xyz(DVec2::new(0.3, 5e-324), 5e-324).unwrap();
        assert!((xyz.x - 0.3).abs() < 1e-15 && xyz.y == 5e-324, "{xyz}");
        // x = 0.3, y = 0.5, Y = 1e308: X = 0.6e308 is in range, Z = 0.4e308 too.
        let xyz = xy_to_xyz(DVec2::new(0.3, 0.5), 1e308).unwrap();
        assert!((xyz.x / 0.6e308 - 1.0).abs() < 1e-15 && (xyz.z / 0.4e308 - 1.0).abs() < 1e-15, "{xyz}");
        // x = 0.7, y = 0.1, Y = 1e308: X = 7e308 is not.
        assert_eq!(xy_to_xyz(DVec2::new(0.7, 0.1), 1e308), Err(CieError::Overflow { field: "X" }));
    }

    #[test]
    fn user_chromaticities_are_checked() {
        assert!(check_chromaticity(0.3, 0.3).is_ok());
        assert!(check_chromaticity(0.73469005, 0.26530995).is_ok());
        assert!(matches!(check_chromaticity(-0.1, 0.3), Err(CieError::OutOfRange { field: "x", .. })));
        assert!(matches!(check_chromaticity(0.3, 1.5), Err(CieError::OutOfRange { field: "y", .. })));
        assert!(matches!(check_chromaticity(0.6, 0.6), Err(CieError::SumAboveOne { .. })));
        assert!(matches!(check_chromaticity(f64::INFINITY, 0.3), Err(CieError::NotFinite { .. })));
    }
}
