//! The step enums: [`Step`] wraps one enum per family, and each family's file lists the named
//! steps of its algorithms, in the order the algorithms take them.
//!
//! Each step and each of its fields has a doc comment saying what it is in the notes' words;
//! `chiaro schema` prints them, read from these files as written: a variant's fields one per
//! line, each after its doc comment (a test fails on a field it cannot find a meaning for).

mod backface;
mod cie;
mod colour;
mod halftone;
mod light;
mod motion;
mod painter;
mod raster;
mod scene;
mod shade;
mod warnock;
mod zbuffer;

pub use backface::*;
pub use cie::*;
pub use colour::*;
pub use halftone::*;
pub use light::*;
pub use motion::*;
pub use painter::*;
pub use raster::*;
pub use scene::*;
pub use shade::*;
pub use warnock::*;
pub use zbuffer::*;

use serde::{Deserialize, Serialize};

/// One step of any algorithm. In a corpus case a step is written as RON, for example
/// `Z(DepthTest(x: 0, y: 0, polygon: 1, z: 3.0, stored: inf, verdict: Replaced))`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Step {
    /// Colour-model conversions (RGB, CMY, HSV, HLS, YIQ).
    Colour(ColourStep),
    /// CIE chromaticity: dominant wavelength, purity, gamuts.
    Cie(CieStep),
    /// Scene preparation: validation notes, projection, what the engine chose to run.
    Scene(SceneStep),
    /// Scan conversion: edges and spans.
    Raster(RasterStep),
    /// Back-face detection.
    BackFace(BackFaceStep),
    /// The depth (z) buffer.
    Z(ZStep),
    /// The painter's depth sort.
    Painter(PainterStep),
    /// Warnock's area subdivision.
    Warnock(WarnockStep),
    /// The illumination model.
    Light(LightStep),
    /// Flat, Gouraud and Phong shading.
    Shade(ShadeStep),
    /// Halftone patterns, ordered dither, error diffusion.
    Halftone(HalftoneStep),
    /// Motion specification.
    Motion(MotionStep),
    /// A [`Recorder`](crate::trace::Recorder) with a cap stopped here.
    Truncated {
        /// How many steps were kept before this one.
        after: usize,
    },
}
