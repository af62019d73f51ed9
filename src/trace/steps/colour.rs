use serde::{Deserialize, Serialize};

/// Colour-model conversions (notes, Colour Models: RGB, HSV, HLS, CMY; YIQ from Foley et al.).
///
/// The named steps of the conversions in `src/colour/`, in the order they take them:
/// RGB to a hue model: [`Extremes`](ColourStep::Extremes), then either
/// [`Achromatic`](ColourStep::Achromatic) (with [`SaturationUndefined`](ColourStep::SaturationUndefined)
/// at black or white) or [`HueSector`](ColourStep::HueSector); HLS adds
/// [`DoubleHexcone`](ColourStep::DoubleHexcone) and, for the Tektronix origin,
/// [`HueOrigin`](ColourStep::HueOrigin). A hue model to RGB: [`HueWrapped`](ColourStep::HueWrapped)
/// when the given hue is outside [0, 360), then the same branches in reverse.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum ColourStep {
    /// The largest and the smallest of R, G, B. Ties go to the first in R, G, B order
    /// (Foley et al.'s `if r = max .. else if g = max ..`).
    Extremes {
        /// The component that is the largest.
        max: Channel,
        /// Its value, 0..1.
        max_value: f64,
        /// The component that is the smallest.
        min: Channel,
        /// Its value, 0..1.
        min_value: f64,
    },
    /// max = min (or S = 0 given): a grey on the achromatic axis, where the notes say the hue is
    /// irrelevant. chiaro answers hue 0 and saturation 0.
    Achromatic {
        /// The grey level (R = G = B).
        grey: f64,
        /// Always [`Undefined::Undefined`]: the hue is not defined here.
        hue: Undefined,
    },
    /// The saturation is not defined either: at black (V = 0 in HSV, L = 0 in HLS) or at white
    /// (L = 1 in HLS). chiaro answers 0.
    SaturationUndefined {
        /// Black (the bottom of the hexcone) or white (the top of HLS's double hexcone).
        at: Pole,
    },
    /// The hue's sector of the hexagon: 60° each, from red (sector 0) through yellow, green,
    /// cyan, blue and magenta, in standard (red at 0°) degrees.
    HueSector {
        /// The hue in degrees, in [0, 360).
        hue: f64,
        /// The sector, 0 to 5: `floor(hue / 60)`.
        sector: u8,
        /// The sector's first corner.
        from: Hue6,
        /// The sector's second corner.
        to: Hue6,
        /// How far the hue is from `from` towards `to`, in [0, 1).
        fraction: f64,
    },
    /// The half of the HLS double hexcone, and the largest and smallest component there
    /// (Foley et al.'s m2 and m1): lower when L ≤ 0.5, where S = (max − min) / (max + min);
    /// upper otherwise, where S = (max − min) / (2 − max − min).
    DoubleHexcone {
        /// The lightness L = (max + min) / 2.
        lightness: f64,
        /// The lower half (L ≤ 0.5) or the upper.
        half: Half,
        /// The largest component (m2).
        max: f64,
        /// The smallest component (m1).
        min: f64,
    },
    /// HSV to RGB: the largest component is V, the smallest V (1 − S).
    Hexcone {
        /// The largest component (V).
        max: f64,
        /// The smallest component, V (1 − S).
        min: f64,
    },
    /// A given hue outside [0, 360) taken round the circle (−30° is 330°, 360° is 0°).
    HueWrapped {
        /// The hue as given.
        given: f64,
        /// The same hue in [0, 360).
        wrapped: f64,
    },
    /// The Tektronix hue origin (notes, HLS: blue at 0°, magenta 60°, red 120°, yellow 180°) is
    /// the standard hue turned by 120°: tektronix = standard + 120°.
    HueOrigin {
        /// The hue with red at 0°.
        standard: f64,
        /// The same hue with blue at 0°.
        tektronix: f64,
    },
    /// CMY = (1, 1, 1) − RGB: each ink removes its complement from white light.
    CmyFromRgb {
        /// The inks (C, M, Y).
        cmy: [f64; 3],
    },
    /// RGB = (1, 1, 1) − CMY: the light the inks leave.
    RgbFromCmy {
        /// The light (R, G, B).
        rgb: [f64; 3],
    },
    /// YIQ = M · RGB with the named matrix.
    YiqFromRgb {
        /// The matrix M: Foley's NTSC one or colour-science's.
        matrix: YiqMatrixName,
        /// The result (Y, I, Q).
        yiq: [f64; 3],
    },
    /// RGB = M⁻¹ · YIQ with the exact inverse of the named matrix.
    RgbFromYiq {
        /// The matrix M whose inverse is applied.
        matrix: YiqMatrixName,
        /// The result (R, G, B), before any check against the cube.
        rgb: [f64; 3],
    },
    /// A component within round-off of the unit cube (1e-9) was clamped into it.
    Clamped {
        /// The component clamped: R, G or B.
        channel: Channel,
        /// Its value before.
        from: f64,
        /// Its value after (0 or 1).
        to: f64,
    },
    /// The complement of a colour (notes, Properties of Light and HSV).
    Complement {
        /// How it was taken: 1 − each component (RGB), the hue turned by 180° (HSV, HLS), or
        /// white minus the colour (YIQ).
        rule: ComplementRule,
        /// The colour, in its model's letter order.
        of: [f64; 3],
        /// Its complement, in the same model.
        is: [f64; 3],
    },
    /// A pure hue with white and black added (notes, HSV cross-section): S = 1 − white,
    /// V = 1 − black.
    Mix {
        /// Tint (white only), shade (black only) or tone (both).
        kind: MixKind,
        /// The pure hue, in degrees.
        hue: f64,
        /// The amount of white added, in [0, 1].
        white: f64,
        /// The amount of black added, in [0, 1].
        black: f64,
    },
    /// Where an HSV colour lies in the notes' vocabulary.
    Named {
        /// The notes' word for it: black, white, grey, pure hue, tint, shade or tone.
        name: ColourName,
    },
}

/// One of the R, G, B components.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Channel {
    /// Red.
    R,
    /// Green.
    G,
    /// Blue.
    B,
}

/// The marker of a quantity the notes call irrelevant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Undefined {
    /// Not defined here.
    Undefined,
}

/// A pole of the HSV hexcone or the HLS double hexcone.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Pole {
    /// V = 0 or L = 0.
    Black,
    /// L = 1.
    White,
}

/// The six corners of the hue hexagon, in order from red (0°).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Hue6 {
    /// 0°.
    Red,
    /// 60°.
    Yellow,
    /// 120°.
    Green,
    /// 180°.
    Cyan,
    /// 240°.
    Blue,
    /// 300°.
    Magenta,
}

/// The half of the HLS double hexcone.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Half {
    /// L ≤ 0.5.
    Lower,
    /// L > 0.5.
    Upper,
}

/// The YIQ matrices chiaro knows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum YiqMatrixName {
    /// NTSC (FCC) as printed in Foley, van Dam, Feiner, Hughes, 2nd ed.
    NtscFoley,
    /// The matrix of the colour-science library (Python).
    ColourScience,
}

/// How a complement is taken.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ComplementRule {
    /// RGB: 1 − c per component (the two colours add to white).
    OneMinus,
    /// HSV or HLS: the hue turned by 180°, the rest kept.
    HuePlus180,
    /// YIQ: white (1, 0, 0) minus the colour, i.e. (1 − Y, −I, −Q): RGB's 1 − c seen
    /// through the linear map.
    WhiteMinus,
}

/// Tint, shade or tone (notes, HSV cross-section).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum MixKind {
    /// White added: S decreased at V = 1.
    Tint,
    /// Black added: V decreased at S = 1.
    Shade,
    /// Both: S and V decreased.
    Tone,
}

/// The notes' names for the places of the HSV hexcone.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ColourName {
    /// V = 0, the apex.
    Black,
    /// S = 0, V = 1.
    White,
    /// S = 0, 0 < V < 1: the centre line.
    Grey,
    /// S = 1, V = 1.
    PureHue,
    /// V = 1, 0 < S < 1: white added.
    Tint,
    /// S = 1, 0 < V < 1: black added.
    Shade,
    /// 0 < S < 1, 0 < V < 1: both added.
    Tone,
}
