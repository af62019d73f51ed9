//! Colour-model cases (notes, Color Models, Properties of Light, RGB, HSV, HLS and CMY Colour
//! Models): a conversion between two models, a complement, a tint, shade or tone of a pure
//! hue, and the notes' name for a colour.
//!
//! ```ron
//! ColourConvert(
//!   source: "notes, HSV Colour Model: pure red is at H = 0, V = 1, S = 1",
//!   from: Hsv, to: Rgb, values: (0.0, 1.0, 1.0),
//!   expect: (output: (1.0, 0.0, 0.0), steps: Contains([Colour(HueSector(sector: 0, ..))])),
//! )
//! ```

use serde::{Deserialize, Serialize};

use crate::colour::{self, Model};
use crate::corpus::{Expect, Family, RunError, Tolerance};
use crate::trace::{ColourName, MixKind, Tracer};

/// `ColourConvert`: a triple of `from` converted to `to` through RGB, checked (an input out of
/// range is an error the case can expect).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConvertCase {
    /// Where the case comes from.
    pub source: String,
    /// The float tolerance (`Tolerance`: rtol 1e-9 and atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// The model of `values`.
    pub from: Model,
    /// The model of the output.
    pub to: Model,
    /// The input, in `from`'s letter order (HLS is H, L, S), hue in degrees.
    pub values: [f64; 3],
    /// The output, in `to`'s letter order.
    pub expect: Expect<[f64; 3]>,
}

family!(ConvertCase, [f64; 3], |case, tracer| {
    Ok(colour::convert(case.from, case.to, case.values, tracer)?)
});

/// `ColourComplement`: the complement of a triple in its own model.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ComplementCase {
    /// Where the case comes from.
    pub source: String,
    /// The float tolerance (`Tolerance`: rtol 1e-9 and atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// The model of `values` and of the output.
    pub model: Model,
    /// The colour, in the model's letter order.
    pub values: [f64; 3],
    /// Its complement.
    pub expect: Expect<[f64; 3]>,
}

family!(ComplementCase, [f64; 3], |case, tracer| {
    Ok(colour::complement(case.model, case.values, tracer)?)
});

/// `ColourMix`: a tint, shade or tone of the pure hue `hue`, with its RGB colour and its name.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MixCase {
    /// Where the case comes from.
    pub source: String,
    /// The float tolerance (`Tolerance`: rtol 1e-9 and atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// Tint (white only), shade (black only) or tone (both).
    pub kind: MixKind,
    /// The pure hue, degrees.
    pub hue: f64,
    /// The amount of white added (tints and tones).
    #[serde(default)]
    pub white: f64,
    /// The amount of black added (shades and tones).
    #[serde(default)]
    pub black: f64,
    /// The colour in HSV and RGB, and its name.
    pub expect: Expect<MixOutput>,
}

/// What a [`MixCase`] gives.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MixOutput {
    /// (H, S, V).
    pub hsv: [f64; 3],
    /// (R, G, B).
    pub rgb: [f64; 3],
    /// The notes' name for it.
    pub name: ColourName,
}

family!(MixCase, MixOutput, |case, tracer| {
    for (what, v) in [("hue", case.hue), ("white", case.white), ("black", case.black)] {
        if !v.is_finite() || (what != "hue" && !(0.0..=1.0).contains(&v)) {
            return Err(RunError::Input(format!("{what} = {v} is not a number in [0, 1]")));
        }
    }
    let hsv = match case.kind {
        MixKind::Tint if case.black == 0.0 => colour::tint(case.hue, case.white, tracer),
        MixKind::Shade if case.white == 0.0 => colour::shade(case.hue, case.black, tracer),
        MixKind::Tone => colour::tone(case.hue, case.white, case.black, tracer),
        MixKind::Tint => return Err(RunError::Input("a tint adds white only: give no `black`".into())),
        MixKind::Shade => return Err(RunError::Input("a shade adds black only: give no `white`".into())),
    };
    let rgb = hsv.to_rgb(tracer);
    let name = colour::name_of(hsv, tracer);
    Ok(MixOutput { hsv: hsv.to_array(), rgb: rgb.to_array(), name })
});

/// `ColourName`: where a colour of any model lies in the notes' vocabulary (through HSV).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NameCase {
    /// Where the case comes from.
    pub source: String,
    /// The float tolerance (`Tolerance`: rtol 1e-9 and atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// The model of `values`.
    pub model: Model,
    /// The colour, in the model's letter order.
    pub values: [f64; 3],
    /// The notes' word for it (black, white, grey, pure hue, tint, shade or tone).
    pub expect: Expect<ColourName>,
}

family!(NameCase, ColourName, |case, tracer| {
    let hsv = colour::convert(case.model, Model::Hsv, case.values, tracer)?;
    Ok(colour::name_of(colour::Hsv::from_array(hsv), tracer))
});
