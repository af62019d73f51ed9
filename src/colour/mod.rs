//! Colour models (notes, Color Models; RGB, HSV, HLS and CMY Colour Models; YIQ from Foley,
//! van Dam, Feiner, Hughes, *Computer Graphics: Principles and Practice*, 2nd ed., §13.3).
//!
//! RGB is the hub: every model converts to and from [`Rgb`], the unit cube, and
//! [`convert`] goes from any [`Model`] to any other through it. One file per model:
//!
//! - [`rgb`](Rgb): the unit cube, black at the origin, white at (1, 1, 1);
//! - [`cmy`](Cmy): (1, 1, 1) − RGB, white at the origin;
//! - [`hsv`](Hsv): the hexcone (Smith 1978; Foley et al. fig. 13.33); hue in degrees, red 0;
//! - [`hls`](Hls): the double hexcone, with the standard hue origin (red 0°) or Tektronix's
//!   (blue 0°, magenta 60°, red 120°, yellow 180°: notes, HLS Colour Model);
//! - [`yiq`](Yiq): the NTSC (FCC) matrix as printed in Foley et al., and its exact inverse;
//! - [`cie`]: the CIE chromaticity diagram (XYZ, xyY, the spectral locus, dominant wavelength
//!   and purity, gamuts, RGB systems from primaries);
//! - the notes' vocabulary: complements, tints, shades and tones ([`complement_rgb`],
//!   [`complement_hsv`], [`tint`], [`shade`], [`tone`], [`name_of`]).
//!
//! Policy, the same in every model: hue is in degrees in [0, 360) and wraps (−30° is 330°,
//! 360° is 0°); an achromatic colour (max = min) gets hue 0 and S 0, and its trace says the
//! hue is undefined; S is likewise 0 (and undefined) at V = 0 and at L = 0 or 1. No input in
//! the closed unit cube gives NaN. The plain conversions are total on finite input (components
//! outside their range are clamped into it); the `try_` forms reject non-finite or out-of-range
//! components with a [`ColourError`] naming the component.
//!
//! Rejected: hue in [0, 1) (as colour-science and palette's internals do): the notes and the
//! command line speak degrees. Rejected: one generic hexcone type with the model as a type
//! parameter: the models differ in their branches, which is what a trace shows.

pub mod cie;
mod cmy;
mod error;
mod hls;
mod hsv;
mod hue;
mod model;
mod rgb;
mod vocabulary;
mod yiq;

pub use cmy::Cmy;
pub use error::ColourError;
pub use hls::{Hls, HueOrigin};
pub use hsv::Hsv;
pub use hue::wrap_degrees;
pub use model::{Model, Range, convert, convert_in};
pub use rgb::Rgb;
pub use vocabulary::{complement, complement_hsv, complement_rgb, name_of, shade, tint, tone};
pub use yiq::{Yiq, YiqMatrix};
