//! Sentences for the colour models and the CIE chromaticity diagram (notes, Colour Models;
//! CIE Chromaticity Diagram).

use super::{num, vector};
use crate::trace::{
    Channel, CieStep, ColourName, ColourStep, ComplementRule, Half, Hue6, MixKind, Pole, YiqMatrixName,
};

fn channel(c: Channel) -> &'static str {
    match c {
        Channel::R => "R",
        Channel::G => "G",
        Channel::B => "B",
    }
}

fn hue6(h: Hue6) -> &'static str {
    match h {
        Hue6::Red => "red",
        Hue6::Yellow => "yellow",
        Hue6::Green => "green",
        Hue6::Cyan => "cyan",
        Hue6::Blue => "blue",
        Hue6::Magenta => "magenta",
    }
}

fn matrix(m: YiqMatrixName) -> &'static str {
    match m {
        YiqMatrixName::NtscFoley => "the NTSC matrix (Foley et al.)",
        YiqMatrixName::ColourScience => "colour-science's matrix",
    }
}

/// The colour-model conversions' branches.
pub(super) fn colour(s: &ColourStep) -> String {
    match s {
        ColourStep::Extremes { max, max_value, min, min_value } => format!(
            "the largest of R, G, B is {} = {}, the smallest {} = {}",
            channel(*max),
            num(*max_value),
            channel(*min),
            num(*min_value)
        ),
        ColourStep::Achromatic { grey, .. } => format!(
            "max = min = {}: a grey on the achromatic axis, where the hue is irrelevant (taken as 0) and S = 0",
            num(*grey)
        ),
        ColourStep::SaturationUndefined { at } => match at {
            Pole::Black => "at black the saturation is irrelevant too (taken as 0)".into(),
            Pole::White => "at white (L = 1) the saturation is irrelevant too (taken as 0)".into(),
        },
        ColourStep::HueSector { hue, sector, from, to, fraction } => format!(
            "H = {}° lies in sector {sector} of the hexagon, from {} to {}, {} of the way",
            num(*hue),
            hue6(*from),
            hue6(*to),
            num(*fraction)
        ),
        ColourStep::DoubleHexcone { lightness, half, max, min } => {
            let (which, rule) = match half {
                Half::Lower => ("the lower half (L ≤ 0.5)", "S = (max − min)/(max + min)"),
                Half::Upper => ("the upper half (L > 0.5)", "S = (max − min)/(2 − max − min)"),
            };
            format!(
                "L = (max + min)/2 = {}: {which} of the double hexcone, where {rule}; max = {}, min = {}",
                num(*lightness),
                num(*max),
                num(*min)
            )
        }
        ColourStep::Hexcone { max, min } => {
            format!("the largest component is V = {}, the smallest V(1 − S) = {}", num(*max), num(*min))
        }
        ColourStep::HueWrapped { given, wrapped } => {
            format!("H = {}° taken round the circle: {}°", num(*given), num(*wrapped))
        }
        ColourStep::HueOrigin { standard, tektronix } => format!(
            "Tektronix puts blue at 0°: the hue {}° (red at 0°) is {}° (standard + 120°)",
            num(*standard),
            num(*tektronix)
        ),
        ColourStep::CmyFromRgb { cmy } => format!("(C, M, Y) = (1, 1, 1) − (R, G, B) = {}", vector(cmy)),
        ColourStep::RgbFromCmy { rgb } => format!("(R, G, B) = (1, 1, 1) − (C, M, Y) = {}", vector(rgb)),
        ColourStep::YiqFromRgb { matrix: m, yiq } => {
            format!("(Y, I, Q) = M·(R, G, B) with {}: {}", matrix(*m), vector(yiq))
        }
        ColourStep::RgbFromYiq { matrix: m, rgb } => {
            format!("(R, G, B) = M⁻¹·(Y, I, Q) with the exact inverse of {}: {}", matrix(*m), vector(rgb))
        }
        ColourStep::Clamped { channel: c, from, to } => format!(
            "{} = {} is within round-off of the unit cube: clamped to {}",
            channel(*c),
            num(*from),
            num(*to)
        ),
        ColourStep::Complement { rule, of, is } => {
            let how = match rule {
                ComplementRule::OneMinus => "1 − c per component (the two add to white)",
                ComplementRule::HuePlus180 => "the hue turned by 180°",
                ComplementRule::WhiteMinus => "white (1, 0, 0) minus the colour",
            };
            format!("the complement of {} by {how}: {}", vector(of), vector(is))
        }
        ColourStep::Mix { kind, hue, white, black } => {
            let what = match kind {
                MixKind::Tint => "a tint (white added: S = 1 − white)",
                MixKind::Shade => "a shade (black added: V = 1 − black)",
                MixKind::Tone => "a tone (white and black added)",
            };
            format!("{what} of the pure hue {}°: white {}, black {}", num(*hue), num(*white), num(*black))
        }
        ColourStep::Named { name } => {
            let n = match name {
                ColourName::Black => "black (V = 0, the apex)",
                ColourName::White => "white (S = 0, V = 1)",
                ColourName::Grey => "a grey (S = 0 on the centre line)",
                ColourName::PureHue => "a pure hue (S = 1, V = 1)",
                ColourName::Tint => "a tint (V = 1, white added)",
                ColourName::Shade => "a shade (S = 1, black added)",
                ColourName::Tone => "a tone (white and black added)",
            };
            format!("in the notes' words the colour is {n}")
        }
    }
}

/// The CIE chromaticity diagram's constructions.
pub(super) fn cie(s: &CieStep) -> String {
    match s {
        CieStep::Normalise { xyz, sum, chromaticity } => format!(
            "X + Y + Z = {} for (X, Y, Z) = {}: normalised, (x, y, z) = {} on the plane x + y + z = 1",
            num(*sum),
            vector(xyz),
            vector(chromaticity)
        ),
        CieStep::FromChromaticity { chromaticity, luminance, xyz } => format!(
            "z = 1 − x − y, X = (x/y)·Y, Z = (z/y)·Y for (x, y, z) = {} and Y = {}: (X, Y, Z) = {}",
            vector(chromaticity),
            num(*luminance),
            vector(xyz)
        ),
        CieStep::WhitePoint { white } => format!("the white point is at {}", vector(white)),
        CieStep::AtWhite { colour } => {
            format!("the colour {} is the white point itself: it has no dominant wavelength", vector(colour))
        }
        CieStep::Ray { from, through, backwards } => {
            if *backwards {
                format!(
                    "draw the line from the colour {} through the white point {} and beyond",
                    vector(through),
                    vector(from)
                )
            } else {
                format!(
                    "draw the line from the white point {} through the colour {}",
                    vector(from),
                    vector(through)
                )
            }
        }
        CieStep::LocusCrossed { from_nm, to_nm, t, wavelength_nm, point } => format!(
            "it meets the spectral locus at {} between {} and {} nm (t = {}): {} nm",
            vector(point),
            num(*from_nm),
            num(*to_nm),
            num(*t),
            num(*wavelength_nm)
        ),
        CieStep::PurpleLineCrossed { t, point } => format!(
            "it meets the purple line at {} ({} of the way from violet to red), which is not part of the spectrum",
            vector(point),
            num(*t)
        ),
        CieStep::Purity { colour_distance, boundary_distance, purity, outside_locus } => {
            let tail = if *outside_locus {
                ": above 1, outside the spectral locus (not a visible colour)"
            } else {
                ""
            };
            format!(
                "purity = |white → colour| / |white → boundary| = {} / {} = {}{tail}",
                num(*colour_distance),
                num(*boundary_distance),
                num(*purity)
            )
        }
        CieStep::Complement { colour, complement, proportions } => format!(
            "the complement of {} through the white point is {}; mixed {} and {} they give white",
            vector(colour),
            vector(complement),
            num(proportions[0]),
            num(proportions[1])
        ),
        CieStep::GamutTest { point, weights, inside } => format!(
            "{} has the weights {} on the red, green and blue primaries: {}",
            vector(point),
            vector(weights),
            if *inside { "inside the gamut triangle" } else { "a negative weight, outside the gamut" }
        ),
        CieStep::Mix { a, b, point, proportions } => format!(
            "on the line from A {} to B {}: {} is {} of A and {} of B",
            vector(a),
            vector(b),
            vector(point),
            num(proportions[0]),
            num(proportions[1])
        ),
        CieStep::RgbMatrix { white_xyz, scales, matrix } => {
            let rows: Vec<String> = matrix.iter().map(|r| vector(r)).collect();
            format!(
                "the RGB → XYZ matrix: the white {} (Y = 1), each primary's column scaled by {}: rows {}",
                vector(white_xyz),
                vector(scales),
                rows.join(", ")
            )
        }
        CieStep::ToRgb { xyz, rgb, in_gamut } => format!(
            "(X, Y, Z) = {} is (R, G, B) = {}: {}",
            vector(xyz),
            vector(rgb),
            if *in_gamut { "in the gamut" } else { "a negative value, out of the gamut" }
        ),
    }
}
