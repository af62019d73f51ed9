//! The corpus: the notes' worked examples as data, and their replay.
//!
//! One case per file, `corpus/<family>/<algorithm>/<case>.ron`. A file holds one [`Case`]: its
//! variant names the algorithm, its fields say where it comes from (`source`), its input, and
//! what it expects (`expect: (output: .., steps: Exact | Prefix | Contains([..]), error: ..)`):
//!
//! ```ron
//! ZBuffer(
//!   source: "notes, Hidden Surfaces, z-buffer example",
//!   tolerance: 1e-9,
//!   scene: ( viewport: (width: 4, height: 3), polygons: [ ... ] ),
//!   expect: (
//!     output: ( depth: [ ... ], ids: [ ... ] ),
//!     steps: Contains([ Z(DepthTest(x: 0, y: 0, polygon: 1, z: 3.0, stored: inf, verdict: Replaced)) ]),
//!   ),
//! )
//! ```
//!
//! Every type is `#[serde(deny_unknown_fields)]`; a malformed file fails to load with
//! `path:line:col: message`. Replay runs each case with `NoTrace` (the output must match) and
//! traced (the same output, and the steps must match, compared as they come by a
//! `StepMatcher` (matcher.rs) that keeps none); see [`replay`].
//!
//! A family adds its case type in `cases/<family>.rs` (implementing [`Family`]) and one line
//! to the `cases!` list below.

pub mod cases;
mod compare;
mod load;
mod matcher;
mod replay;
pub mod schema;
mod steps;

pub use crate::ron_io::{LoadError, parse_ron, ron_options};
pub use crate::value::{Value, to_value};
pub use compare::{Difference, Tolerance, differences, short, vacuous_expectations};
pub use load::{discover, discover_all, load_case, load_case_text, parse_case, refusal};
pub use replay::{Expect, ExpectSteps, Family, RunError, Verdict, replay};

use serde::{Deserialize, Serialize};

use crate::scene::SceneSpec;
use crate::trace::Step;

macro_rules! cases {
    ($($(#[$doc:meta])* $variant:ident($ty:ty)),* $(,)?) => {
        /// One worked example: the variant names the algorithm.
        #[derive(Debug, Clone, Serialize, Deserialize)]
        pub enum Case {
            $($(#[$doc])* $variant($ty)),*
        }

        impl Case {
            /// The algorithm's name, as written in the file.
            pub fn algorithm(&self) -> &'static str {
                match *self { $(Case::$variant(_) => stringify!($variant)),* }
            }

            /// Where the case comes from.
            pub fn source(&self) -> &str {
                match *self { $(Case::$variant(ref c) => c.source()),* }
            }

            /// The float tolerance the case is compared with.
            pub fn tolerance(&self) -> Tolerance {
                match *self { $(Case::$variant(ref c) => c.tolerance()),* }
            }

            /// What the case expects, as value trees: the output (if given), then each step.
            pub fn expected_values(&self) -> Vec<Value> {
                match *self {
                    $(Case::$variant(ref c) => {
                        let e = c.expect();
                        e.output.iter().map(to_value).chain(e.steps.steps().iter().map(to_value)).collect()
                    }),*
                }
            }

            /// Replays the case (untraced and traced) against what it expects.
            pub fn replay(&self) -> Verdict {
                match *self { $(Case::$variant(ref c) => replay(c)),* }
            }

            /// Runs the case with a recorder: its output as RON in the case's `expect` syntax,
            /// and its steps (for `chiaro show`, a draft to check by hand).
            ///
            /// # Errors
            ///
            /// [`RunError`] when the case's input is refused (the same error a replay reports).
            pub fn draft(&self) -> Result<(String, Vec<Step>), RunError> {
                match *self {
                    $(Case::$variant(ref c) => {
                        let mut recorder = crate::trace::Recorder::new();
                        let out = c.run(&mut recorder)?;
                        let config = ron::ser::PrettyConfig::new().compact_arrays(true).indentor("  ");
                        let text = ron_options().to_string_pretty(&out, config).map_err(|e| RunError::Input(e.to_string()))?;
                        Ok((text, recorder.into_steps()))
                    }),*
                }
            }

            /// Runs the case with a recorder and returns its steps; a trace longer than the
            /// recorder's cap is an error, never a silently shortened trace.
            ///
            /// # Errors
            ///
            /// [`RunError`] when the case's input is refused, or the trace is longer than the recorder's cap.
            pub fn trace(&self) -> Result<Vec<Step>, RunError> {
                let mut recorder = crate::trace::Recorder::new();
                match *self {
                    $(Case::$variant(ref c) => { c.run(&mut recorder)?; }),*
                }
                if recorder.is_truncated() {
                    return Err(RunError::Input(format!(
                        "its trace is longer than {} steps, the recorder's cap (too long to print or \
                         draw; replay still checks it)",
                        recorder.cap()
                    )));
                }
                Ok(recorder.into_steps())
            }
        }
    };
}

cases! {
    /// The illumination model at a list of points (notes, Illumination Models).
    Illuminate(cases::light::IlluminateCase),
    /// A colour converted between two models through RGB (`src/colour`).
    ColourConvert(cases::colour::ConvertCase),
    /// The complement of a colour in its own model.
    ColourComplement(cases::colour::ComplementCase),
    /// A tint, shade or tone of a pure hue (the HSV cross-section).
    ColourMix(cases::colour::MixCase),
    /// The notes' name for a colour (black, white, grey, pure hue, tint, shade, tone).
    ColourName(cases::colour::NameCase),
    /// CIE XYZ ↔ xyY (notes, CIE Chromaticity Diagram).
    CieChromaticity(cases::cie::ChromaticityCase),
    /// The observer's colour-matching functions and spectral chromaticities.
    CieSpectral(cases::cie::SpectralCase),
    /// Dominant (or complementary) wavelength and excitation purity.
    CieDominant(cases::cie::DominantCase),
    /// The notes' properties of light: hue, saturation, brightness of an XYZ colour.
    CieLight(cases::cie::LightCase),
    /// The complement of a colour through the white point.
    CieComplement(cases::cie::ComplementCase),
    /// A gamut triangle of three primaries, and points in or out of it.
    CieGamut(cases::cie::GamutCase),
    /// The proportions of two colours on their mixing line.
    CieMix(cases::cie::MixCase),
    /// An RGB system's RGB → XYZ matrix from its primaries and white, and back.
    CieRgbSystem(cases::cie::RgbSystemCase),
    /// Objects with motions (geometric, kinematic, physical, procedural) at given times.
    Motion(cases::motion::MotionCase),
    /// A physical motion's period of oscillation, measured.
    MotionPeriod(cases::motion::PeriodCase),
    /// The normal at a vertex shared by polygons, N_V (notes, Gouraud shading).
    VertexNormal(cases::shade::VertexNormalCase),
    /// One Gouraud span, at the notes' integer x or at pixel centres (notes, Gouraud shading).
    GouraudSpan(cases::shade::GouraudSpanCase),
    /// A normal interpolated down an edge (notes, Phong Shading).
    PhongEdge(cases::shade::PhongEdgeCase),
    /// Halftone patterns, ordered dither, error diffusion (notes, Halftone Shading).
    Halftone(cases::halftone::HalftoneCase),
    /// The depth buffer on a scene (notes, Depth Buffer (Z-Buffer)).
    ZBuffer(cases::zbuffer::ZBufferCase),
    /// Back-face detection on a scene's polygons (notes, Back face Detection & Removal).
    BackFace(cases::backface::BackFaceCase),
    /// The painter's depth sort with splitting (notes, Depth Sorts (Painter's Algo)).
    Painter(cases::painter::PainterCase),
    /// Warnock's area subdivision (notes, Area Subdivision (Warnock)).
    Warnock(cases::warnock::WarnockCase),
    /// The automatic method choice: the checks, the method chosen and its id buffer (issue 9).
    Auto(cases::auto::AutoCase),
    /// The automatic shading choice: the checks and the method chosen for each polygon (issue 9).
    AutoShading(cases::auto::AutoShadingCase),
}

impl Case {
    /// The case's scene, for the kinds that have one (a kind with a `scene` field is listed
    /// here, so a bad scene's error finds its line and column).
    pub fn scene(&self) -> Option<&SceneSpec> {
        match self {
            Case::ZBuffer(c) => Some(&c.scene),
            Case::BackFace(c) => Some(&c.scene),
            Case::Painter(c) => Some(&c.scene),
            Case::Warnock(c) => Some(&c.scene),
            Case::Auto(c) => Some(&c.scene),
            Case::AutoShading(c) => Some(&c.scene),
            _ => None,
        }
    }
}
