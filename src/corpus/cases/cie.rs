//! CIE chromaticity cases (notes, CIE Chromaticity Diagram; Properties of Light; the
//! primaries table under RGB Colour Model): XYZ ↔ xyY, points of the spectral locus, the
//! dominant (or complementary) wavelength and purity of a colour, the complement of a colour
//! through white, a gamut triangle and points tested against it, a point on the mixing line of
//! two colours, and an RGB system's matrix.
//!
//! ```ron
//! CieDominant(
//!   source: "hand calculation: ...",
//!   colour: (0.2, 0.6), white: C,
//!   expect: (output: (kind: Dominant, wavelength_nm: Some(520.5), purity: 0.4)),
//! )
//! ```

use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

use crate::colour::cie::{
    self, Boundary, CieError, Dominance, Gamut, RgbSystem, WhitePoint, Xyy, cmf, locus,
};
use crate::corpus::{Expect, Family, RunError, Tolerance};
use crate::trace::Tracer;

/// A white point in a case: a name, or any chromaticity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub enum White {
    /// Illuminant C (the default).
    #[default]
    C,
    /// D65.
    D65,
    /// The equal-energy white.
    E,
    /// Any chromaticity strictly inside the locus.
    Custom(f64, f64),
}

impl White {
    fn point(self) -> Result<WhitePoint, CieError> {
        match self {
            White::C => Ok(WhitePoint::C),
            White::D65 => Ok(WhitePoint::D65),
            White::E => Ok(WhitePoint::E),
            White::Custom(x, y) => WhitePoint::custom(x, y),
        }
    }
}

/// A set of primaries in a case: the notes' table, or any three.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Primaries {
    /// CIE RGB, as the notes' table gives it.
    CieRgb,
    /// NTSC, as the notes' table gives it.
    Ntsc,
    /// Any three chromaticities: red, green, blue.
    Custom(DVec2, DVec2, DVec2),
}

impl Primaries {
    fn gamut(self) -> Result<Gamut, CieError> {
        match self {
            Primaries::CieRgb => Ok(Gamut::CIE_RGB),
            Primaries::Ntsc => Ok(Gamut::NTSC),
            Primaries::Custom(r, g, b) => Gamut::new(r, g, b),
        }
    }
}

/// `CieChromaticity`'s input: a colour given one way, to be given the other way.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Tristimulus {
    /// X, Y, Z → x, y, Y.
    Xyz(f64, f64, f64),
    /// x, y, Y → X, Y, Z.
    Xyy(f64, f64, f64),
}

/// `CieChromaticity`: XYZ → xyY or xyY → XYZ; the output is the other triple.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChromaticityCase {
    /// Where the case comes from.
    pub source: String,
    /// The float tolerance (`Tolerance`: rtol 1e-9 and atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// The colour: its tristimulus values (X, Y, Z), or its chromaticity and luminance (x, y, Y).
    pub colour: Tristimulus,
    /// (x, y, Y) for an `Xyz` input, (X, Y, Z) for an `Xyy` one.
    pub expect: Expect<[f64; 3]>,
}

family!(ChromaticityCase, [f64; 3], |case, tracer| {
    Ok(match case.colour {
        Tristimulus::Xyz(x, y, z) => {
            let c = cie::xyz_to_xyy(DVec3::new(x, y, z), tracer)?;
            [c.x, c.y, c.luminance]
        }
        Tristimulus::Xyy(x, y, l) => cie::xyy_to_xyz(Xyy { x, y, luminance: l }, tracer)?.to_array(),
    })
});

/// One wavelength's row of the observer and its point on the diagram.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpectralPoint {
    /// x̄, ȳ, z̄ at the wavelength.
    pub cmf: DVec3,
    /// Its chromaticity.
    pub xy: DVec2,
}

/// `CieSpectral`: the colour-matching functions and the chromaticity of light of given
/// wavelengths (no trace: a table look-up).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpectralCase {
    /// Where the case comes from.
    pub source: String,
    /// The float tolerance (`Tolerance`: rtol 1e-9 and atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// The wavelengths (nm), 360–830.
    pub wavelengths_nm: Vec<f64>,
    /// One point per wavelength.
    pub expect: Expect<Vec<SpectralPoint>>,
}

family!(SpectralCase, Vec<SpectralPoint>, |case, _tracer| {
    case.wavelengths_nm
        .iter()
        .map(|&w| {
            let out = || RunError::Input(format!("wavelength {w} nm is outside the table (360–830 nm)"));
            Ok(SpectralPoint {
                cmf: cmf::cmf(w).ok_or_else(out)?,
                xy: locus::spectral_chromaticity(w).ok_or_else(out)?,
            })
        })
        .collect()
});

/// The kind of a dominant-wavelength answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Kind {
    /// A dominant wavelength.
    Dominant,
    /// A complementary wavelength (the purple region).
    Complementary,
    /// The white itself.
    None,
}

/// What `CieDominant` expects.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DominantOutput {
    /// Which answer.
    pub kind: Kind,
    /// The wavelength (none for the white).
    pub wavelength_nm: Option<f64>,
    /// The excitation purity (0 for the white).
    pub purity: f64,
}

/// `CieDominant`: the dominant or complementary wavelength and purity of a chromaticity.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DominantCase {
    /// Where the case comes from.
    pub source: String,
    /// The float tolerance (`Tolerance`: rtol 1e-9 and atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// The colour's chromaticity.
    pub colour: DVec2,
    /// The white point (default C).
    #[serde(default)]
    pub white: White,
    /// The dominant (or complementary) wavelength in nm and the excitation purity.
    pub expect: Expect<DominantOutput>,
}

fn kind_of(d: &Dominance) -> Kind {
    match d {
        Dominance::White => Kind::None,
        Dominance::Dominant { .. } => Kind::Dominant,
        Dominance::Complementary { .. } => Kind::Complementary,
    }
}

family!(DominantCase, DominantOutput, |case, tracer| {
    let d = cie::dominant_wavelength(case.colour, case.white.point()?, tracer)?;
    Ok(DominantOutput { kind: kind_of(&d), wavelength_nm: d.wavelength_nm(), purity: d.purity() })
});

/// What `CieLight` expects: the notes' properties of light.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LightOutput {
    /// The hue's kind: a dominant or complementary wavelength, or none (the white).
    pub kind: Kind,
    /// The hue: the dominant (or complementary) wavelength.
    pub hue_nm: Option<f64>,
    /// The saturation: excitation purity.
    pub saturation: f64,
    /// The brightness: the luminance Y.
    pub brightness: f64,
}

/// `CieLight`: hue, saturation and brightness of a colour given by X, Y, Z.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LightCase {
    /// Where the case comes from.
    pub source: String,
    /// The float tolerance (`Tolerance`: rtol 1e-9 and atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// The colour's tristimulus values.
    pub xyz: DVec3,
    /// The white point (default C).
    #[serde(default)]
    pub white: White,
    /// The properties.
    pub expect: Expect<LightOutput>,
}

family!(LightCase, LightOutput, |case, tracer| {
    let p = cie::properties_of_light(case.xyz, case.white.point()?, tracer)?;
    Ok(LightOutput {
        kind: kind_of(&p.hue),
        hue_nm: p.hue.wavelength_nm(),
        saturation: p.saturation,
        brightness: p.brightness,
    })
});

/// What `CieComplement` expects.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ComplementOutput {
    /// The complement on the boundary.
    pub point: DVec2,
    /// Its wavelength, or none on the purple line.
    pub wavelength_nm: Option<f64>,
    /// The fractions of X + Y + Z of the colour and its complement that mix to white.
    pub proportions: [f64; 2],
}

/// `CieComplement`: the complement of a colour through the white point.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ComplementCase {
    /// Where the case comes from.
    pub source: String,
    /// The float tolerance (`Tolerance`: rtol 1e-9 and atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// The colour's chromaticity.
    pub colour: DVec2,
    /// The white point (default C).
    #[serde(default)]
    pub white: White,
    /// The complement.
    pub expect: Expect<ComplementOutput>,
}

family!(ComplementCase, ComplementOutput, |case, tracer| {
    let c = cie::complement(case.colour, case.white.point()?, tracer)?;
    let wavelength_nm = match c.boundary {
        Boundary::Spectral { wavelength_nm, .. } => Some(wavelength_nm),
        Boundary::Purple { .. } => None,
    };
    Ok(ComplementOutput { point: c.point, wavelength_nm, proportions: c.proportions })
});

/// What `CieGamut` expects.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GamutOutput {
    /// Red, green, blue.
    pub primaries: [DVec2; 3],
    /// The triangle's area on the diagram.
    pub area: f64,
    /// For each point, whether it is in the gamut.
    pub inside: Vec<bool>,
}

/// `CieGamut`: a gamut triangle, its area, and points tested against it.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GamutCase {
    /// Where the case comes from.
    pub source: String,
    /// The float tolerance (`Tolerance`: rtol 1e-9 and atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// The primaries.
    pub primaries: Primaries,
    /// The points to test.
    #[serde(default)]
    pub points: Vec<DVec2>,
    /// The triangle and the verdicts.
    pub expect: Expect<GamutOutput>,
}

family!(GamutCase, GamutOutput, |case, tracer| {
    let g = case.primaries.gamut()?;
    let inside = case.points.iter().map(|&p| g.contains(p, tracer)).collect();
    Ok(GamutOutput { primaries: g.primaries(), area: g.area(), inside })
});

/// `CieMix`: the proportions of two colours that mix to a point on their line.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MixCase {
    /// Where the case comes from.
    pub source: String,
    /// The float tolerance (`Tolerance`: rtol 1e-9 and atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// Colour A's chromaticity (x, y), one end of the mixing line.
    pub a: DVec2,
    /// Colour B's chromaticity (x, y), the other end.
    pub b: DVec2,
    /// The mixture, on the segment from A to B.
    pub point: DVec2,
    /// The fractions of X + Y + Z of A and of B.
    pub expect: Expect<[f64; 2]>,
}

family!(MixCase, [f64; 2], |case, tracer| {
    Ok(cie::mixing_proportions(case.a, case.b, case.point, tracer)?.proportions)
});

/// An RGB system in a case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum System {
    /// NTSC primaries, Illuminant C.
    Ntsc,
    /// CIE RGB primaries, white E.
    CieRgb,
}

/// One XYZ colour taken into an RGB system.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum ToRgb {
    /// In gamut: the RGB values.
    InGamut(DVec3),
    /// Out of gamut: the (negative) RGB values the matrix gives.
    OutOfGamut(DVec3),
}

/// What `CieRgbSystem` expects.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RgbSystemOutput {
    /// The RGB → XYZ matrix, row by row.
    pub matrix: [[f64; 3]; 3],
    /// Each XYZ colour in the system.
    #[serde(default)]
    pub rgb: Vec<ToRgb>,
}

/// `CieRgbSystem`: an RGB system's RGB → XYZ matrix, and XYZ colours taken back into it.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RgbSystemCase {
    /// Where the case comes from.
    pub source: String,
    /// The float tolerance (`Tolerance`: rtol 1e-9 and atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// The RGB system: NTSC's primaries with Illuminant C, or CIE RGB's with white E.
    pub system: System,
    /// XYZ colours to take into RGB.
    #[serde(default)]
    pub xyz: Vec<DVec3>,
    /// The matrix and the conversions.
    pub expect: Expect<RgbSystemOutput>,
}

family!(RgbSystemCase, RgbSystemOutput, |case, tracer| {
    let system = match case.system {
        System::Ntsc => RgbSystem::NTSC,
        System::CieRgb => RgbSystem::CIE_RGB,
    };
    let m = system.rgb_to_xyz_matrix(tracer)?;
    let mut rgb = Vec::with_capacity(case.xyz.len());
    for &xyz in &case.xyz {
        rgb.push(match system.xyz_to_rgb(xyz, tracer) {
            Ok(v) => ToRgb::InGamut(v),
            Err(CieError::OutOfGamut { rgb, .. }) => ToRgb::OutOfGamut(DVec3::from_array(rgb)),
            Err(e) => return Err(e.into()),
        });
    }
    Ok(RgbSystemOutput { matrix: m.transpose().to_cols_array_2d(), rgb })
});
