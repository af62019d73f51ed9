//! White points (notes, CIE Chromaticity Diagram: "a standard white light is formally defined
//! by a light source illuminant C, marked by the center dot").
//!
//! The chromaticities are those of the CIE 1931 2° observer as colour-science and the CIE
//! publish them: Illuminant C (0.31006, 0.31616), D65 (0.3127, 0.3290), the equal-energy
//! white E (1/3, 1/3). Any other white must lie strictly inside the spectral locus.

use std::fmt;
use std::str::FromStr;

use glam::DVec2;
use serde::Serialize;

use super::chromaticity::check_chromaticity;
use super::locus::spectral_locus;
use super::{CieError, dominant};
use crate::trace::NoTrace;

/// A white point: the achromatic reference of the dominant-wavelength construction.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WhitePoint {
    name: &'static str,
    xy: DVec2,
    /// Whether the locus' angle around this white is strictly monotone (so the bisection
    /// search applies); true for every white not within about 1e-6 of the locus.
    #[serde(skip)]
    star: bool,
}

impl WhitePoint {
    /// CIE Illuminant C, the notes' standard white (and NTSC's).
    pub const C: WhitePoint = WhitePoint { name: "C", xy: DVec2::new(0.31006, 0.31616), star: true };
    /// CIE Illuminant D65 (daylight, sRGB's white).
    pub const D65: WhitePoint = WhitePoint { name: "D65", xy: DVec2::new(0.3127, 0.3290), star: true };
    /// The equal-energy white E (CIE RGB's white).
    pub const E: WhitePoint = WhitePoint { name: "E", xy: DVec2::new(1.0 / 3.0, 1.0 / 3.0), star: true };

    /// A white point at any chromaticity strictly inside the spectral locus (purity below
    /// 1 − 1e-9 seen from Illuminant C); anything else is an error.
    ///
    /// # Errors
    ///
    /// Those of [`check_chromaticity`], and
    /// [`CieError::WhiteOutsideLocus`] for a point not strictly inside the locus.
    pub fn custom(x: f64, y: f64) -> Result<WhitePoint, CieError> {
        let xy = check_chromaticity(x, y)?;
        let seen_from_c =
            dominant::dominant_wavelength_with(xy, WhitePoint::C, dominant::Method::Bisection, &mut NoTrace)?;
        if seen_from_c.purity() >= 1.0 - 1e-9 {
            return Err(CieError::WhiteOutsideLocus { x, y });
        }
        let star = spectral_locus().windows(2).all(|w| (w[0].xy - xy).perp_dot(w[1].xy - xy) < 0.0);
        Ok(WhitePoint { name: "custom", xy, star })
    }

    /// Its chromaticity.
    #[inline]
    pub fn xy(&self) -> DVec2 {
        self.xy
    }

    /// `C`, `D65`, `E` or `custom`.
    #[inline]
    pub fn name(&self) -> &'static str {
        self.name
    }

    /// Whether the bisection search is valid around this white (see [`dominant::Method`]).
    #[inline]
    pub(crate) fn star_shaped(&self) -> bool {
        self.star
    }
}

impl Default for WhitePoint {
    fn default() -> Self {
        WhitePoint::C
    }
}

impl fmt::Display for WhitePoint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} ({}, {})", self.name, self.xy.x, self.xy.y)
    }
}

/// `C`, `D65`, `E` (any case) or `x,y`.
impl FromStr for WhitePoint {
    type Err = CieError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_uppercase().as_str() {
            "C" => return Ok(WhitePoint::C),
            "D65" => return Ok(WhitePoint::D65),
            "E" => return Ok(WhitePoint::E),
            _ => {}
        }
        let bad = || CieError::BadWhiteName(s.to_owned());
        let (x, y) = s.split_once(',').ok_or_else(bad)?;
        let x: f64 = x.trim().parse().map_err(|_| bad())?;
        let y: f64 = y.trim().parse().map_err(|_| bad())?;
        WhitePoint::custom(x, y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_names_and_pairs() {
        assert_eq!("C".parse::<WhitePoint>().unwrap(), WhitePoint::C);
        assert_eq!("d65".parse::<WhitePoint>().unwrap(), WhitePoint::D65);
        assert_eq!("E".parse::<WhitePoint>().unwrap(), WhitePoint::E);
        let w: WhitePoint = "0.3, 0.32".parse().unwrap();
        assert_eq!(w.xy(), DVec2::new(0.3, 0.32));
        assert!(w.star_shaped());
    }

    #[test]
    fn rejects_malformed_and_outside_whites() {
        for bad in ["", "D50x", "0.3", "0.3,", "a,b", "0.3,0.3,0.3"] {
            assert!(matches!(bad.parse::<WhitePoint>(), Err(CieError::BadWhiteName(_))), "{bad}");
        }
        assert!(matches!("nan,0.3".parse::<WhitePoint>(), Err(CieError::NotFinite { .. })));
        assert!(matches!("0.9,0.05".parse::<WhitePoint>(), Err(CieError::WhiteOutsideLocus { .. })));
        assert!(matches!("0.8,0.8".parse::<WhitePoint>(), Err(CieError::SumAboveOne { .. })));
        // A point of the locus itself is not strictly inside.
        let p = spectral_locus()[160].xy;
        assert!(matches!(WhitePoint::custom(p.x, p.y), Err(CieError::WhiteOutsideLocus { .. })));
    }
}
