//! RGB as an extension of XYZ (notes, RGB Colour Model: "RGB model is an extension of XYZ
//! model"): an RGB system is three primaries and a white point, and its RGB → XYZ matrix is
//! fixed by them. Each primary of chromaticity (x, y) contributes the column
//! s·(x/y, 1, z/y); the scales s_r, s_g, s_b are chosen so that R = G = B = 1 gives the
//! white point at luminance Y = 1:
//!
//! ```text
//! [ xr/yr  xg/yg  xb/yb ] [s_r]   [xw/yw]
//! [   1      1      1   ] [s_g] = [  1  ]
//! [ zr/yr  zg/yg  zb/yb ] [s_b]   [zw/yw]
//! ```
//!
//! (SMPTE RP 177's "normalised primary matrix"; Hearn & Baker §15.) NTSC uses Illuminant C,
//! CIE RGB the equal-energy white E. The middle row of NTSC's matrix is the luminance
//! Y = 0.299 R + 0.587 G + 0.114 B, the weights of YIQ's Y.
//!
//! Going back, XYZ → RGB is the inverse matrix; a colour outside the system's gamut has a
//! negative R, G or B, and [`RgbSystem::xyz_to_rgb`] says so ([`CieError::OutOfGamut`], with the
//! values) instead of returning it silently.

use glam::{DMat3, DVec3};
use serde::Serialize;

use super::gamut::Gamut;
use super::white::WhitePoint;
use super::{CieError, finite};
use crate::trace::{CieStep, NoTrace, Step, Tracer};

/// An RGB system: primaries and a white point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RgbSystem {
    /// `NTSC`, `CIE RGB` or `custom`.
    pub name: &'static str,
    /// The primaries.
    pub primaries: Gamut,
    /// The white point (R = G = B = 1).
    pub white: WhitePoint,
}

/// RGB values this far below 0 still count as in gamut (rounding).
const GAMUT_SLACK: f64 = 1e-12;

impl RgbSystem {
    /// NTSC / standard television: the notes' NTSC primaries, Illuminant C.
    pub const NTSC: RgbSystem = RgbSystem { name: "NTSC", primaries: Gamut::NTSC, white: WhitePoint::C };
    /// CIE RGB: the notes' CIE primaries, the equal-energy white E.
    pub const CIE_RGB: RgbSystem =
        RgbSystem { name: "CIE RGB", primaries: Gamut::CIE_RGB, white: WhitePoint::E };

    /// The RGB → XYZ matrix. Steps: `RgbMatrix`.
    ///
    /// Errors: a primary with y = 0 ([`CieError::ZeroY`]: its column x/y is undefined), or
    /// primaries whose columns are dependent ([`CieError::DegeneratePrimaries`]).
    ///
    /// # Errors
    ///
    /// [`CieError::ZeroY`] for a primary with y = 0, [`CieError::DegeneratePrimaries`] for primaries whose
    /// columns are dependent.
    pub fn rgb_to_xyz_matrix<T: Tracer>(&self, t: &mut T) -> Result<DMat3, CieError> {
        // A primary with x + y = 1 (NTSC's red, 0.67 + 0.33) has z = 0; rounding would make it
        // -5.6e-17 and put a negative Z in the matrix, so |z| < 1e-12 is taken as 0.
        let column = |xy: glam::DVec2| {
            let z = 1.0 - xy.x - xy.y;
            let z = if z.abs() < 1e-12 { 0.0 } else { z };
            if xy.y == 0.0 { Err(CieError::ZeroY) } else { Ok(DVec3::new(xy.x / xy.y, 1.0, z / xy.y)) }
        };
        let [r, g, b] = self.primaries.primaries();
        let p = DMat3::from_cols(column(r)?, column(g)?, column(b)?);
        let white_xyz = column(self.white.xy())?;
        let det = p.determinant();
        if det.abs() < 1e-12 {
            return Err(CieError::DegeneratePrimaries);
        }
        // Scale each primary's column so that the three sum to the white.
        let scales = p.inverse() * white_xyz;
        let m = p * DMat3::from_diagonal(scales);
        t.emit(|| {
            let rows = m.transpose().to_cols_array_2d();
            Step::Cie(CieStep::RgbMatrix {
                white_xyz: white_xyz.to_array(),
                scales: scales.to_array(),
                matrix: rows,
            })
        });
        Ok(m)
    }

    /// RGB → XYZ (any finite RGB; a matrix error as for [`RgbSystem::rgb_to_xyz_matrix`]).
    ///
    /// # Errors
    ///
    /// [`CieError::NotFinite`] naming R, G or B, or the matrix's error ([`RgbSystem::rgb_to_xyz_matrix`]).
    pub fn rgb_to_xyz(&self, rgb: DVec3) -> Result<DVec3, CieError> {
        for (field, v) in [("R", rgb.x), ("G", rgb.y), ("B", rgb.z)] {
            finite(field, v)?;
        }
        Ok(self.rgb_to_xyz_matrix(&mut NoTrace)? * rgb)
    }

    /// XYZ → RGB. Steps: `RgbMatrix`, `ToRgb`.
    ///
    /// A colour outside the system's gamut (some value below −1e-12) is
    /// [`CieError::OutOfGamut`] carrying the values found; values above 1 are returned (they
    /// are brighter than the system's white, not out of its gamut of chromaticities).
    ///
    /// # Errors
    ///
    /// [`CieError::OutOfGamut`] with the values found when one is below −1e-12, [`CieError::NotFinite`]
    /// naming X, Y or Z, or the matrix's error.
    pub fn xyz_to_rgb<T: Tracer>(&self, xyz: DVec3, t: &mut T) -> Result<DVec3, CieError> {
        for (field, v) in [("X", xyz.x), ("Y", xyz.y), ("Z", xyz.z)] {
            finite(field, v)?;
        }
        let m = self.rgb_to_xyz_matrix(t)?;
        let rgb = m.inverse() * xyz;
        let in_gamut = rgb.min_element() >= -GAMUT_SLACK;
        t.emit(|| Step::Cie(CieStep::ToRgb { xyz: xyz.to_array(), rgb: rgb.to_array(), in_gamut }));
        if in_gamut { Ok(rgb) } else { Err(CieError::OutOfGamut { system: self.name, rgb: rgb.to_array() }) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Published (B. Lindbloom, "RGB/XYZ Matrices", NTSC RGB with C; the notes' primaries):
    /// its C is (0.310063, 0.316158), from XYZ (0.98074, 1, 1.18232), against our
    /// (0.31006, 0.31616), so the entries agree to 1e-4, not further. The luminance row is
    /// the familiar 0.299, 0.587, 0.114.
    #[test]
    fn ntsc_matrix_matches_the_published_one() {
        let m = RgbSystem::NTSC.rgb_to_xyz_matrix(&mut NoTrace).unwrap();
        let published = [
            [0.6068909, 0.1735011, 0.2003480],
            [0.2989164, 0.5865990, 0.1144845],
            [0.0000000, 0.0660957, 1.1162243],
        ];
        for (i, row) in published.iter().enumerate() {
            for (j, &v) in row.iter().enumerate() {
                assert!((m.row(i)[j] - v).abs() < 1e-4, "({i}, {j}): {} vs {v}", m.row(i)[j]);
            }
        }
        // colour-science 0.4.7, RGB_COLOURSPACES["NTSC (1953)"], whose C is ours: to 1e-9.
        let same_white = [[0.606863809, 0.173507281, 0.200334881], [0.298903070, 0.586619855, 0.114477075]];
        for (i, row) in same_white.iter().enumerate() {
            for (j, &v) in row.iter().enumerate() {
                assert!((m.row(i)[j] - v).abs() < 1e-9, "({i}, {j}): {} vs {v}", m.row(i)[j]);
            }
        }
    }

    #[test]
    fn white_maps_to_rgb_one_and_back() {
        for s in [RgbSystem::NTSC, RgbSystem::CIE_RGB] {
            let w = s.rgb_to_xyz(DVec3::ONE).unwrap();
            assert!((w.y - 1.0).abs() < 1e-12);
            let rgb = s.xyz_to_rgb(w, &mut NoTrace).unwrap();
            assert!((rgb - DVec3::ONE).length() < 1e-12);
        }
    }

    #[test]
    fn out_of_gamut_says_so() {
        // 520 nm light is far outside NTSC's triangle.
        let xyz = crate::colour::cie::cmf::cmf(520.0).unwrap();
        match RgbSystem::NTSC.xyz_to_rgb(xyz, &mut NoTrace) {
            Err(CieError::OutOfGamut { rgb, .. }) => assert!(rgb.iter().any(|&v| v < 0.0)),
            other => panic!("{other:?}"),
        }
    }
}
