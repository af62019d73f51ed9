//! Procedural motion (notes, Motion Specification, IV: "various elements of model communicate
//! in order to determine their properties ... the procedural interaction among objects can be
//! used to generate motion").
//!
//! A rule places an object relative to another one, its *target*, at the same time:
//!
//! - `Follow(target, offset, delay)`: where the target was `delay` seconds ago, plus `offset`,
//!   turned as the target was then (a trailer, a shadow, a wagon of a train);
//! - `Orbit(target, radius, period, phase)`: on a circle of `radius` about the target in the
//!   screen plane (z unchanged), angle `phase + 360°·t/period` from +x towards +y (clockwise on
//!   the screen, y being down; a negative period goes the other way);
//! - `KeepDistance(target, distance)`: at exactly `distance` from the target, on the ray from
//!   the target through the object's own rest place (the object is pushed away or drawn in
//!   along that line as the target moves). When the rest place is the target's position the
//!   ray is +x.
//!
//! Orbiting and keeping a distance do not turn the object. The rig ([`rig`](super::rig))
//! evaluates targets before the objects whose rules name them and rejects a rule naming an
//! unknown object or a cycle of rules.
//!
//! Rejected: rules with memory (a leash that drags its object only when pulled taut). A rule
//! here is a function of the target's pose at one time, so a frame is the same whatever frames
//! were drawn before it, at any frame rate.

use glam::DVec3;
use serde::{Deserialize, Serialize};

use super::{Pose, arr, finite, finite3, non_negative};
use crate::light::FieldError;
use crate::trace::{MotionStep, Step, Tracer};

/// A rule between the object and its target.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Rule {
    /// Be where the target was `delay` seconds ago, plus `offset`.
    Follow {
        /// The object followed.
        target: String,
        /// Added to the target's position (default none).
        #[serde(default)]
        offset: DVec3,
        /// How far behind, in seconds, ≥ 0 (default 0).
        #[serde(default)]
        delay: f64,
    },
    /// Circle the target.
    Orbit {
        /// The object circled.
        target: String,
        /// The circle's radius, ≥ 0.
        radius: f64,
        /// Seconds per turn, non-zero (negative: anticlockwise on the screen).
        period: f64,
        /// The angle at t = 0, degrees (default 0: on the target's +x side).
        #[serde(default)]
        phase: f64,
    },
    /// Stay exactly `distance` from the target, on the line towards the rest place.
    KeepDistance {
        /// The object kept at a distance.
        target: String,
        /// The distance, ≥ 0.
        distance: f64,
    },
}

impl Rule {
    /// The target's name.
    pub fn target(&self) -> &str {
        match self {
            Rule::Follow { target, .. } | Rule::Orbit { target, .. } | Rule::KeepDistance { target, .. } => {
                target
            }
        }
    }

    /// The rule's name, as the file writes it.
    pub fn name(&self) -> &'static str {
        match self {
            Rule::Follow { .. } => "Follow",
            Rule::Orbit { .. } => "Orbit",
            Rule::KeepDistance { .. } => "KeepDistance",
        }
    }

    /// Finite numbers, delay, radius and distance ≥ 0, period ≠ 0. (That the target exists is
    /// the rig's check.)
    ///
    /// # Errors
    ///
    /// [`FieldError`] naming the first field refused: a non-finite number, a negative delay, radius or
    /// distance, a zero period.
    pub fn validate(&self, field: &str) -> Result<(), FieldError> {
        let at = |name: &str| format!("{field}.{name}");
        let non_negative = |name: &str, x: f64| non_negative(&at(name), x);
        match *self {
            Rule::Follow { offset, delay, .. } => {
                finite3(&at("offset"), offset)?;
                non_negative("delay", delay)
            }
            Rule::Orbit { radius, period, phase, .. } => {
                non_negative("radius", radius)?;
                finite(&at("period"), period)?;
                if period == 0.0 {
                    return Err(FieldError::invalid(at("period"), "must not be zero"));
                }
                finite(&at("phase"), phase)
            }
            Rule::KeepDistance { distance, .. } => non_negative("distance", distance),
        }
    }

    /// The time at which the rule looks at its target: `t − delay` for Follow (never before
    /// 0), else `t`.
    pub fn target_time(&self, t: f64) -> f64 {
        match *self {
            Rule::Follow { delay, .. } => (t - delay).max(0.0),
            _ => t,
        }
    }

    /// The pose the rule gives at `t`, from the target's pose at [`Rule::target_time`] and the
    /// object's rest pivot. Named steps: `Rule`. Total on finite input.
    pub fn apply<T: Tracer>(&self, object: &str, rest: DVec3, t: f64, target: Pose, tracer: &mut T) -> Pose {
        let pose = match *self {
            Rule::Follow { offset, .. } => {
                Pose { position: target.position + offset, rotation: target.rotation }
            }
            Rule::Orbit { radius, period, phase, .. } => {
                let angle = (phase + 360.0 * t / period).to_radians();
                let (s, c) = angle.sin_cos();
                Pose { position: target.position + DVec3::new(c, s, 0.0) * radius, rotation: DVec3::ZERO }
            }
            Rule::KeepDistance { distance, .. } => {
                let away = (rest - target.position).try_normalize().unwrap_or(DVec3::X);
                Pose { position: target.position + away * distance, rotation: DVec3::ZERO }
            }
        };
        tracer.emit(|| {
            Step::Motion(MotionStep::Rule {
                object: object.to_owned(),
                rule: self.name().to_owned(),
                target: self.target().to_owned(),
                t,
                target_t: self.target_time(t),
                target_position: arr(target.position),
                position: arr(pose.position),
            })
        });
        pose
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trace::NoTrace;

    #[test]
    fn a_quarter_period_of_orbit_is_a_quarter_turn() {
        let r = Rule::Orbit { target: "sun".into(), radius: 5.0, period: 4.0, phase: 0.0 };
        let p = r.apply("planet", DVec3::ZERO, 1.0, Pose::at_rest(DVec3::new(10.0, 10.0, 2.0)), &mut NoTrace);
        assert!((p.position - DVec3::new(10.0, 15.0, 2.0)).length() < 1e-12);
    }

    #[test]
    fn keep_distance_on_the_target_itself_goes_along_x() {
        let r = Rule::KeepDistance { target: "a".into(), distance: 2.0 };
        let p = r.apply("b", DVec3::ONE, 0.0, Pose::at_rest(DVec3::ONE), &mut NoTrace);
        assert_eq!(p.position, DVec3::new(3.0, 1.0, 1.0));
    }
}
