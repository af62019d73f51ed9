//! Motion from kinematic information (notes, Motion Specification, II: "specify the animation
//! by giving motion parameters that is position, velocity & acceleration without reference to
//! forces that causes the motion").
//!
//! With constant acceleration the motion has a closed form, evaluated directly at any time:
//!
//! ```text
//! p(t) = p0 + v0·t + a·t²/2        v(t) = v0 + a·t
//! θ(t) = θ0 + ω0·t + α·t²/2        (angles in degrees, ω in degrees per second)
//! ```
//!
//! Limits: constant acceleration only (a varying acceleration is a force law, and belongs to
//! [`physical`](super::physical)). Rejected: stepping the kinematics frame by frame — the closed
//! form is exact at every time and independent of the frame rate, and it is the reference the
//! integrators are measured against.

use glam::DVec3;
use serde::{Deserialize, Serialize};

use super::{arr, finite3};
use crate::light::FieldError;
use crate::trace::{MotionStep, Step, Tracer};

/// Initial position, velocity, constant acceleration, and the same for the rotation angles.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Kinematic {
    /// Where the pivot is at t = 0 (default: where the object stands in the scene).
    #[serde(default)]
    pub position: Option<DVec3>,
    /// Velocity at t = 0, units per second.
    #[serde(default)]
    pub velocity: DVec3,
    /// Constant acceleration, units per second².
    #[serde(default)]
    pub acceleration: DVec3,
    /// Rotation angles at t = 0, degrees.
    #[serde(default)]
    pub rotation: DVec3,
    /// Angular velocity, degrees per second about x, y, z.
    #[serde(default)]
    pub angular_velocity: DVec3,
    /// Constant angular acceleration, degrees per second².
    #[serde(default)]
    pub angular_acceleration: DVec3,
}

/// The kinematic state at one time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KinematicState {
    /// Position of the pivot.
    pub position: DVec3,
    /// Velocity of the pivot, units per second.
    pub velocity: DVec3,
    /// Rotation angles, degrees.
    pub rotation: DVec3,
}

/// `x0 + v0·t + a·t²/2`: the constant-acceleration closed form, shared by positions and angles
/// (and by the physical closed form when only gravity acts).
#[inline]
pub(crate) fn constant_acceleration(x0: DVec3, v0: DVec3, a: DVec3, t: f64) -> DVec3 {
    x0 + v0 * t + a * (0.5 * t * t)
}

impl Kinematic {
    /// Every given vector finite.
    ///
    /// # Errors
    ///
    /// [`FieldError`] naming the first vector that is not finite.
    pub fn validate(&self, field: &str) -> Result<(), FieldError> {
        if let Some(p) = self.position {
            finite3(&format!("{field}.position"), p)?;
        }
        finite3(&format!("{field}.velocity"), self.velocity)?;
        finite3(&format!("{field}.acceleration"), self.acceleration)?;
        finite3(&format!("{field}.rotation"), self.rotation)?;
        finite3(&format!("{field}.angular_velocity"), self.angular_velocity)?;
        finite3(&format!("{field}.angular_acceleration"), self.angular_acceleration)
    }

    /// The state at time `t`, for an object whose rest pivot is `rest` (the start position
    /// when `position` is not given). Named steps: `Kinematic`. Total on finite input.
    pub fn at<T: Tracer>(&self, object: &str, rest: DVec3, t: f64, tracer: &mut T) -> KinematicState {
        let p0 = self.position.unwrap_or(rest);
        let state = KinematicState {
            position: constant_acceleration(p0, self.velocity, self.acceleration, t),
            velocity: self.velocity + self.acceleration * t,
            rotation: constant_acceleration(
                self.rotation,
                self.angular_velocity,
                self.angular_acceleration,
                t,
            ),
        };
        tracer.emit(|| {
            Step::Motion(MotionStep::Kinematic {
                object: object.to_owned(),
                t,
                position: arr(state.position),
                velocity: arr(state.velocity),
                rotation: arr(state.rotation),
            })
        });
        state
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trace::NoTrace;

    #[test]
    fn uniform_acceleration_from_rest() {
        // p = 0 + 0·2 + ½·(0, 10, 0)·4 = (0, 20, 0); v = (0, 20, 0).
        let k = Kinematic { acceleration: DVec3::new(0.0, 10.0, 0.0), ..Default::default() };
        let s = k.at("a", DVec3::ZERO, 2.0, &mut NoTrace);
        assert_eq!(s.position, DVec3::new(0.0, 20.0, 0.0));
        assert_eq!(s.velocity, DVec3::new(0.0, 20.0, 0.0));
    }
}
