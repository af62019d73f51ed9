//! The RGB model (notes, RGB Colour Model): the unit cube on the R, G and B axes, black at the
//! origin and white at (1, 1, 1); other colours are sums of the primaries' intensities, e.g.
//! yellow (1, 1, 0) = red + green. Every other model converts through this one.

use serde::{Deserialize, Serialize};

use super::error::ColourError;
use super::model::Model;

/// A colour in the RGB unit cube. Components are intensities in [0, 1]; a value outside the
/// cube is representable (YIQ's inverse can produce one) and refused by the `try_` forms.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Rgb {
    /// Red, 0..1 (0 none, 1 the full primary).
    pub r: f64,
    /// Green, 0..1.
    pub g: f64,
    /// Blue, 0..1.
    pub b: f64,
}

impl Rgb {
    /// The origin of the cube.
    pub const BLACK: Rgb = Rgb::new(0.0, 0.0, 0.0);
    /// The vertex (1, 1, 1).
    pub const WHITE: Rgb = Rgb::new(1.0, 1.0, 1.0);

    /// A colour from its components (not checked).
    #[inline]
    pub const fn new(r: f64, g: f64, b: f64) -> Rgb {
        Rgb { r, g, b }
    }

    /// A colour from its components, each finite and in [0, 1]; the error names the first
    /// that is not.
    ///
    /// # Errors
    ///
    /// [`ColourError`] naming the first component that is not finite or not in [0, 1].
    pub fn try_new(r: f64, g: f64, b: f64) -> Result<Rgb, ColourError> {
        Model::Rgb.check([r, g, b]).map(Rgb::from_array)
    }

    /// The components in R, G, B order.
    #[inline]
    pub const fn to_array(self) -> [f64; 3] {
        [self.r, self.g, self.b]
    }

    /// A colour from its components in R, G, B order (not checked).
    #[inline]
    pub const fn from_array([r, g, b]: [f64; 3]) -> Rgb {
        Rgb { r, g, b }
    }

    /// Each component clamped into [0, 1] (the plain conversions' policy for input outside
    /// the cube). Non-finite components are the caller's error: `try_new` rejects them.
    #[inline]
    pub fn clamped(self) -> Rgb {
        Rgb::new(self.r.clamp(0.0, 1.0), self.g.clamp(0.0, 1.0), self.b.clamp(0.0, 1.0))
    }

    /// Whether every component is in [0, 1].
    #[inline]
    pub fn is_in_cube(self) -> bool {
        self.to_array().iter().all(|c| (0.0..=1.0).contains(c))
    }
}

impl From<[f64; 3]> for Rgb {
    fn from(a: [f64; 3]) -> Rgb {
        Rgb::from_array(a)
    }
}

impl From<Rgb> for [f64; 3] {
    fn from(c: Rgb) -> [f64; 3] {
        c.to_array()
    }
}

impl From<glam::DVec3> for Rgb {
    fn from(v: glam::DVec3) -> Rgb {
        Rgb::new(v.x, v.y, v.z)
    }
}

impl From<Rgb> for glam::DVec3 {
    fn from(c: Rgb) -> glam::DVec3 {
        glam::DVec3::new(c.r, c.g, c.b)
    }
}
