//! The illumination model's cases: lights, a material and a colour, and the points where the
//! model is evaluated; the output is one intensity (r, g, b) per point.
//!
//! ```ron
//! Illuminate(
//!   source: "hand calculation: ...",
//!   lights: [ Ambient(intensity: 0.2), Directional(to_light: (0.0, 0.0, -1.0), intensity: 1.0) ],
//!   material: (kd: 0.5, ks: 0.25, n: 2.0),
//!   points: [ (position: (0.0, 0.0, 0.0), normal: (0.0, 0.0, -1.0)) ],
//!   expect: ( output: [ (0.95, 0.95, 0.95) ] ),
//! )
//! ```

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::corpus::{Expect, Family, RunError, Tolerance};
use crate::light::source::finite;
use crate::light::{Light, Lights, Material, Overflow, unit};
use crate::trace::Tracer;

/// One point where the model is evaluated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LitPoint {
    /// The surface point.
    pub position: DVec3,
    /// Its normal (normalised if it is not unit length; the trace says so).
    pub normal: DVec3,
}

/// An `Illuminate` case.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IlluminateCase {
    /// Where the case comes from.
    pub source: String,
    /// The float tolerance (`Tolerance`: rtol 1e-9 and atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// The scene's lights.
    pub lights: Vec<Light>,
    /// The unit vector towards the viewer (default (0, 0, -1), as in a scene).
    #[serde(default = "towards_viewer")]
    pub viewer: DVec3,
    /// How the sum is kept within 1 (default `Clamp`).
    #[serde(default)]
    pub overflow: Overflow,
    /// The surface's material.
    #[serde(default)]
    pub material: Material,
    /// The surface's colour C (default white).
    #[serde(default = "white")]
    pub colour: DVec3,
    /// The points to evaluate.
    pub points: Vec<LitPoint>,
    /// One intensity per point.
    pub expect: Expect<Vec<DVec3>>,
}

fn towards_viewer() -> DVec3 {
    DVec3::NEG_Z
}

fn white() -> DVec3 {
    DVec3::ONE
}

impl Family for IlluminateCase {
    type Output = Vec<DVec3>;

    fn source(&self) -> &str {
        &self.source
    }

    fn tolerance(&self) -> Tolerance {
        self.tolerance
    }

    fn expect(&self) -> &Expect<Self::Output> {
        &self.expect
    }

    fn run<T: Tracer>(&self, t: &mut T) -> Result<Self::Output, RunError> {
        let lights = Lights::new(&self.lights, self.viewer, self.overflow, t)?;
        self.material.validate().map_err(|e| e.within("material"))?;
        let mut out = Vec::with_capacity(self.points.len());
        for (i, p) in self.points.iter().enumerate() {
            finite(&format!("points[{i}].position"), p.position)?;
            let n = unit(&format!("points[{i}].normal"), p.normal, t)?;
            out.push(lights.illuminate(p.position, n, &self.material, self.colour, t));
        }
        Ok(out)
    }
}
