//! Motion specification: how the objects of an animation move (notes, Motion Specification).
//!
//! The notes name four ways to control the motion of objects, and each is one file here:
//!
//! - [`geometric`] — "method based on geometric info": rotation angles and translation vectors
//!   given directly, at key times, and interpolated between them;
//! - [`kinematic`] — "method based on kinetic info" (the notes' heading; the text says
//!   kinematic): position, velocity and acceleration (and angular velocity), without the forces
//!   that cause them, in closed form;
//! - [`physical`] — "method based on physical info": mass and forces (gravity, springs, drag),
//!   integrated at a fixed step by a named integrator (semi-implicit Euler or RK4), with the
//!   energy drift reported and a closed form to measure the integrators against
//!   ([`crate::lab::motion_accuracy`]);
//! - [`procedural`] — "procedural motion": rules between objects (follow, orbit, keep distance),
//!   "various elements of the model communicate in order to determine their properties".
//!
//! [`rig`] evaluates named objects, each with a rest pivot and a [`Motion`], to a [`Pose`] per
//! object at a time; [`animation`] is the animation file: a screen-space scene, objects as
//! named groups of its polygons, and a duration.
//!
//! Every method gives a [`Pose`]: where the object's pivot is, and its rotation about it. A
//! vertex at rest `v` of an object with rest pivot `c` is drawn at `position + R(rotation)·(v − c)`.
//!
//! Coordinates are the scene's screen space (x right, y down, z depth), so gravity that pulls
//! "down" the screen is `+y`, and a positive rotation about z turns +x towards +y (clockwise
//! as seen on the screen). Angles are in degrees, as everywhere in chiaro.
//!
//! Time starts at 0: every method holds its initial pose for t < 0 (a follower's delayed look at
//! its target before the animation began sees the target's initial pose).
//!
//! Rejected: one "transform track" for all four methods (keys everywhere, kinematics and physics
//! baked into keys). The notes' point is that the four are different *specifications* of the same
//! motion; baking them would lose the closed form, the integrator and the rules from the trace.

pub mod animation;
pub mod geometric;
pub mod kinematic;
pub mod physical;
pub mod procedural;
pub mod rig;

use glam::{DMat3, DVec3};
use serde::{Deserialize, Serialize};

use crate::light::FieldError;
use crate::number::Short;

pub use animation::{Animation, AnimationError, AnimationObject, AnimationSpec};
pub use geometric::{Interpolation, Key, Keyframes};
pub use kinematic::Kinematic;
pub use physical::{Force, Integrator, Physical, PhysicalState};
pub use procedural::Rule;
pub use rig::{NamedPose, Rig, RigFrame, RigObject};

/// How one object moves: one of the notes' four methods.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Motion {
    /// Rotation angles and translation vectors at key times, interpolated.
    Geometric(Keyframes),
    /// Position, velocity, acceleration and angular velocity, in closed form.
    Kinematic(Kinematic),
    /// Mass and forces, integrated at a fixed step.
    Physical(Physical),
    /// A rule relating the object to another one.
    Procedural(Rule),
}

impl Motion {
    /// Checks every number and every constraint; `field` names the motion in errors.
    ///
    /// # Errors
    ///
    /// [`FieldError`] naming the first field of the motion that is refused.
    pub fn validate(&self, field: &str) -> Result<(), FieldError> {
        match self {
            Motion::Geometric(k) => k.validate(field),
            Motion::Kinematic(k) => k.validate(field),
            Motion::Physical(p) => p.validate(field),
            Motion::Procedural(r) => r.validate(field),
        }
    }

    /// The method's name, as the file writes it.
    pub fn method(&self) -> &'static str {
        match self {
            Motion::Geometric(_) => "Geometric",
            Motion::Kinematic(_) => "Kinematic",
            Motion::Physical(_) => "Physical",
            Motion::Procedural(_) => "Procedural",
        }
    }
}

/// Where an object is at one time: its pivot's position and its rotation angles (degrees about
/// x, then y, then z) about that pivot.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pose {
    /// Where the pivot is.
    pub position: DVec3,
    /// Rotation angles in degrees about the x, y and z axes through the pivot.
    pub rotation: DVec3,
}

impl Pose {
    /// The pose of an object standing still at `pivot`.
    #[inline]
    pub(crate) fn at_rest(pivot: DVec3) -> Self {
        Pose { position: pivot, rotation: DVec3::ZERO }
    }

    /// Where a vertex at rest `v`, of an object whose rest pivot is `pivot`, is in this pose:
    /// `position + R·(v − pivot)` with `R = Rz·Ry·Rx` ([`rotation_matrix`]). Total on finite input.
    #[inline]
    pub fn apply(&self, pivot: DVec3, v: DVec3) -> DVec3 {
        self.position + rotation_matrix(self.rotation) * (v - pivot)
    }
}

/// The rotation by `degrees.x` about x, then `degrees.y` about y, then `degrees.z` about z:
/// `Rz·Ry·Rx`. In screen space (y down) a positive z angle turns +x towards +y.
#[inline]
pub fn rotation_matrix(degrees: DVec3) -> DMat3 {
    DMat3::from_rotation_z(degrees.z.to_radians())
        * DMat3::from_rotation_y(degrees.y.to_radians())
        * DMat3::from_rotation_x(degrees.x.to_radians())
}

/// Rejects a non-finite number at `field`.
pub(crate) fn finite(field: &str, x: f64) -> Result<(), FieldError> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(FieldError::invalid(field, format!("must be a finite number, not {}", Short(x))))
    }
}

/// Rejects a non-finite or negative number at `field`.
pub(crate) fn non_negative(field: &str, x: f64) -> Result<(), FieldError> {
    finite(field, x)?;
    if x < 0.0 {
        Err(FieldError::invalid(field, format!("must not be negative, not {}", Short(x))))
    } else {
        Ok(())
    }
}

/// Rejects a vector with a non-finite component at `field`.
pub(crate) fn finite3(field: &str, v: DVec3) -> Result<(), FieldError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(FieldError::invalid(field, format!("must be finite, not ({}, {}, {})", v.x, v.y, v.z)))
    }
}

/// A vector as a plain array, for a step.
#[inline]
pub(crate) fn arr(v: DVec3) -> [f64; 3] {
    v.to_array()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quarter_turn_about_z_takes_x_to_y() {
        let p = Pose { position: DVec3::new(10.0, 0.0, 0.0), rotation: DVec3::new(0.0, 0.0, 90.0) };
        let v = p.apply(DVec3::ZERO, DVec3::X);
        assert!((v - DVec3::new(10.0, 1.0, 0.0)).length() < 1e-12);
    }

    #[test]
    fn rotations_compose_x_then_y_then_z() {
        // x by 90 takes y to z; then y by 90 takes z to x.
        let r = rotation_matrix(DVec3::new(90.0, 90.0, 0.0));
        assert!((r * DVec3::Y - DVec3::X).length() < 1e-12);
    }
}
