use serde::{Deserialize, Serialize};

/// CIE chromaticity (notes, CIE Chromaticity Diagram; Properties of Light; the primaries
/// table under RGB Colour Model). Points are `(x, y)` chromaticities, tristimulus values
/// `(X, Y, Z)`, wavelengths in nanometres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum CieStep {
    /// XYZ → xyY: the sum X + Y + Z and the normalised amounts x, y, z (x + y + z = 1).
    Normalise {
        /// The tristimulus values.
        xyz: [f64; 3],
        /// X + Y + Z.
        sum: f64,
        /// x, y, z = X, Y, Z / (X + Y + Z).
        chromaticity: [f64; 3],
    },
    /// xyY → XYZ: z = 1 − x − y, X = x/y·Y, Z = z/y·Y.
    FromChromaticity {
        /// x, y, z.
        chromaticity: [f64; 3],
        /// The luminance Y.
        luminance: f64,
        /// The tristimulus values found.
        xyz: [f64; 3],
    },
    /// The white point the construction starts from (Illuminant C unless told otherwise).
    WhitePoint {
        /// Its chromaticity (x, y): C is (0.3101, 0.3162).
        white: [f64; 2],
    },
    /// The colour is the white point itself: it has no dominant wavelength.
    AtWhite {
        /// The colour's chromaticity.
        colour: [f64; 2],
    },
    /// The ray drawn from the white point through the colour (or, `backwards`, away from it).
    Ray {
        /// Where the ray starts: the white point's (x, y).
        from: [f64; 2],
        /// The colour's (x, y), which the ray passes through.
        through: [f64; 2],
        /// Whether the ray runs from the colour through the white point and beyond.
        backwards: bool,
    },
    /// The ray crosses the spectral locus between two tabulated wavelengths, at the
    /// interpolation parameter `t` along the segment.
    LocusCrossed {
        /// The segment's first wavelength.
        from_nm: f64,
        /// The segment's second wavelength.
        to_nm: f64,
        /// Where along the segment (0 at `from_nm`, 1 at `to_nm`).
        t: f64,
        /// The wavelength there, `from_nm + t · (to_nm − from_nm)`.
        wavelength_nm: f64,
        /// The crossing point (x, y): the spectral colour of that wavelength.
        point: [f64; 2],
    },
    /// The ray crosses the purple line (not part of the spectrum), at `t` from its violet end.
    PurpleLineCrossed {
        /// Where along the line (0 at the violet end, 1 at the red end).
        t: f64,
        /// The crossing point (x, y) on the purple line.
        point: [f64; 2],
    },
    /// Excitation purity: the distance from white to the colour over the distance from white
    /// to the boundary point on the same ray.
    Purity {
        /// |white → colour|.
        colour_distance: f64,
        /// |white → boundary|.
        boundary_distance: f64,
        /// colour_distance / boundary_distance: 0 at white, 1 on the boundary.
        purity: f64,
        /// Purity above 1: the colour lies outside the spectral locus (not a visible colour).
        outside_locus: bool,
    },
    /// The complement of a colour through the white point, and the proportions (fractions of
    /// X + Y + Z) of the colour and its complement that mix to white.
    Complement {
        /// The colour's (x, y).
        colour: [f64; 2],
        /// Its complement on the boundary.
        complement: [f64; 2],
        /// The fractions of the colour and of the complement in the white mixture.
        proportions: [f64; 2],
    },
    /// A point tested against the gamut triangle of three primaries: its barycentric weights.
    GamutTest {
        /// The chromaticity (x, y) tested.
        point: [f64; 2],
        /// Its weights on the red, green and blue primaries (sum 1).
        weights: [f64; 3],
        /// All weights ≥ 0: inside the triangle or on an edge.
        inside: bool,
    },
    /// A point on the mixing line of two colours A and B, and its proportions.
    Mix {
        /// Colour A's (x, y), one end of the mixing line.
        a: [f64; 2],
        /// Colour B's (x, y), the other end.
        b: [f64; 2],
        /// The mixture's (x, y), on the line between them.
        point: [f64; 2],
        /// The fractions of A and of B (of X + Y + Z) in the mixture.
        proportions: [f64; 2],
    },
    /// The RGB → XYZ matrix of an RGB system: each primary's column scaled so that
    /// R = G = B = 1 gives the white point with Y = 1.
    RgbMatrix {
        /// The white point's tristimulus values (Y = 1).
        white_xyz: [f64; 3],
        /// The scale of each primary's column (x/y, 1, z/y).
        scales: [f64; 3],
        /// The matrix, row by row.
        matrix: [[f64; 3]; 3],
    },
    /// XYZ → RGB in a system: the RGB values, and whether they lie in the system's gamut.
    ToRgb {
        /// The tristimulus values.
        xyz: [f64; 3],
        /// The RGB values (a negative one means out of gamut).
        rgb: [f64; 3],
        /// No value is negative.
        in_gamut: bool,
    },
}
