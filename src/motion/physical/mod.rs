//! Motion from physical information (notes, Motion Specification, III: "the description of
//! object behavior under the influence of forces is deferred to a physically based modeling").
//!
//! An object has a mass `m` and forces act on its pivot: gravity `m·g`, springs
//! `−k·(|d| − L)·d/|d|` with `d = x − anchor` (Hooke's law; rest length `L`, default 0), and
//! linear drag `−b·v`. Newton's second law `a = F/m` is integrated at a fixed step `h` by a
//! named integrator:
//!
//! - **semi-implicit (symplectic) Euler**: `v ← v + h·a(x, v)`, then `x ← x + h·v` with the
//!   new velocity. First order; it keeps the energy of an undamped spring bounded (it is
//!   symplectic) where explicit Euler would let it grow without limit.
//! - **RK4**, the classical fourth-order Runge–Kutta method on the state (x, v): four force
//!   evaluations per step, error O(h⁴). Exact (to round-off) for constant acceleration.
//!
//! Named steps, in order: `Simulate` (the run from the last state to the time asked), one
//! `Integrate` per step, then `Energy` (kinetic, potential, work done against drag, their
//! drift from t = 0). The time grid is `t_n = n·h` (not summed, so it does not drift); a time
//! between grid points is reached by one shorter last step from the grid point before it, so a
//! state at a given time does not depend on which times were asked before.
//!
//! Energy: `E = ½m|v|² + U`, `U = −m·g·x` for gravity and `½k(|d| − L)²` per spring. Drag does
//! negative work; the work done against it, `D = ∫ b|v|² dt`, is integrated alongside (by RK4
//! as a third state component; by Euler as `h·b·(v_n · v_{n+1})`, the drag force of the step
//! times its displacement), so the drift `E + D − E(0)` is zero for an exact integration with
//! or without drag.
//!
//! [`Physical::closed_form`] solves the same motion exactly when every spring has rest length 0
//! (the force is then linear: `x″ + β·x′ + K·x = c` per component, under-, critically or
//! over-damped, or without a spring the exponential approach to terminal velocity): the
//! reference for [`motion_accuracy`](crate::lab::motion_accuracy). Rotation is kinematic: a constant angular
//! velocity (no torques, no inertia tensor — the scenes are flat polygons moved whole).
//!
//! Rejected: explicit (forward) Euler — it gains energy on every spring step, and the notes'
//! animation would visibly explode; an adaptive step — the issue asks for a fixed step, so the
//! error can be charted against it.

//!
//! The files: this one the dynamics (forces, acceleration, energy); `integrate.rs` the two
//! integrators and the time grid; `closed_form.rs` the exact linear motion; `simulation.rs` a
//! run over time.

mod closed_form;
mod integrate;
mod simulation;

use glam::DVec3;
use serde::{Deserialize, Serialize};

pub use closed_form::spring_period;
pub use simulation::{MeasuredPeriod, Simulation};

use super::{finite, finite3, non_negative};
use crate::light::FieldError;

/// A force on the object's pivot.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Force {
    /// Uniform gravity: the acceleration `g` (screen space: `+y` is down), force `m·g`.
    Gravity {
        /// The acceleration of gravity, units per second².
        g: DVec3,
    },
    /// A spring from a fixed anchor: `−k·(|d| − L)·d/|d|`, `d = x − anchor`.
    Spring {
        /// The fixed end.
        anchor: DVec3,
        /// Stiffness k ≥ 0, force per unit length.
        stiffness: f64,
        /// Rest length L ≥ 0 (default 0: the spring pulls towards the anchor itself).
        #[serde(default)]
        rest_length: f64,
    },
    /// Linear drag `−b·v`.
    Drag {
        /// The drag coefficient b ≥ 0, force per unit velocity.
        b: f64,
    },
}

/// The integrator of a physical motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Integrator {
    /// Semi-implicit (symplectic) Euler: first order, one force evaluation per step.
    SemiImplicitEuler,
    /// Classical Runge–Kutta: fourth order, four force evaluations per step.
    Rk4,
}

impl Integrator {
    /// Both integrators, in order.
    pub const ALL: [Integrator; 2] = [Integrator::SemiImplicitEuler, Integrator::Rk4];

    /// The name as the file writes it.
    pub fn name(self) -> &'static str {
        match self {
            Integrator::SemiImplicitEuler => "SemiImplicitEuler",
            Integrator::Rk4 => "Rk4",
        }
    }

    /// Force evaluations per step (the cost measure of [`motion_accuracy`](crate::lab::motion_accuracy)).
    pub(crate) fn evaluations_per_step(self) -> u64 {
        match self {
            Integrator::SemiImplicitEuler => 1,
            Integrator::Rk4 => 4,
        }
    }
}

/// Mass, initial state, forces, and how to integrate them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Physical {
    /// The mass, > 0.
    pub mass: f64,
    /// Where the pivot is at t = 0 (default: where the object stands in the scene).
    #[serde(default)]
    pub position: Option<DVec3>,
    /// Velocity at t = 0.
    #[serde(default)]
    pub velocity: DVec3,
    /// The forces (none: the object coasts at its velocity).
    #[serde(default)]
    pub forces: Vec<Force>,
    /// The integrator.
    pub integrator: Integrator,
    /// The fixed time step h > 0, seconds.
    pub step: f64,
    /// A constant spin, degrees per second about x, y, z (default none).
    #[serde(default)]
    pub angular_velocity: DVec3,
}

/// The state of a physical motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhysicalState {
    /// The time, seconds.
    pub t: f64,
    /// The number of grid steps taken (the state is on the grid when `t == n·h`).
    pub n: u64,
    /// The pivot's position.
    pub position: DVec3,
    /// Its velocity.
    pub velocity: DVec3,
    /// The work done against drag since t = 0.
    pub dissipated: f64,
}

/// The energy of a state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Energy {
    /// ½m|v|².
    pub kinetic: f64,
    /// Gravity's and the springs' potential energy.
    pub potential: f64,
    /// The work done against drag so far.
    pub dissipated: f64,
}

impl Energy {
    /// Kinetic plus potential.
    #[inline]
    pub(crate) fn mechanical(&self) -> f64 {
        self.kinetic + self.potential
    }

    /// Mechanical energy plus the work done against drag: constant for the exact motion.
    #[inline]
    pub fn conserved(&self) -> f64 {
        self.mechanical() + self.dissipated
    }
}

/// The largest number of steps a run may take (a guard against a step far too small for the
/// duration, which would otherwise run for hours).
pub const MAX_STEPS: f64 = 1e7;

impl Physical {
    /// Mass > 0, step > 0, stiffness, rest length and drag ≥ 0, everything finite.
    ///
    /// # Errors
    ///
    /// [`FieldError`] naming the first field refused: a mass or step not above 0, a negative stiffness, rest
    /// length or drag, a non-finite number.
    pub fn validate(&self, field: &str) -> Result<(), FieldError> {
        let at = |name: &str| format!("{field}.{name}");
        finite(&at("mass"), self.mass)?;
        if self.mass <= 0.0 {
            return Err(FieldError::invalid(at("mass"), format!("must be positive, not {}", self.mass)));
        }
        finite(&at("step"), self.step)?;
        if self.step <= 0.0 {
            return Err(FieldError::invalid(
                at("step"),
                format!("the time step must be positive, not {}", self.step),
            ));
        }
        if let Some(p) = self.position {
            finite3(&at("position"), p)?;
        }
        finite3(&at("velocity"), self.velocity)?;
        finite3(&at("angular_velocity"), self.angular_velocity)?;
        for (i, f) in self.forces.iter().enumerate() {
            let at = |name: &str| format!("{field}.forces[{i}].{name}");
            let non_negative = |name: &str, x: f64| non_negative(&at(name), x);
            match *f {
                Force::Gravity { g } => finite3(&at("g"), g)?,
                Force::Spring { anchor, stiffness, rest_length } => {
                    finite3(&at("anchor"), anchor)?;
                    non_negative("stiffness", stiffness)?;
                    non_negative("rest_length", rest_length)?;
                }
                Force::Drag { b } => non_negative("b", b)?,
            }
        }
        Ok(())
    }

    /// Checks that reaching `until` takes no more than [`MAX_STEPS`] steps.
    ///
    /// # Errors
    ///
    /// [`FieldError`] naming `field.step` when the run would take more than [`MAX_STEPS`] steps.
    pub(crate) fn validate_horizon(&self, field: &str, until: f64) -> Result<(), FieldError> {
        if until / self.step > MAX_STEPS {
            return Err(FieldError::invalid(
                format!("{field}.step"),
                format!("a step of {} needs more than {MAX_STEPS:e} steps to reach t = {until}", self.step),
            ));
        }
        Ok(())
    }

    /// The state at t = 0 of an object whose rest pivot is `rest`.
    pub fn initial(&self, rest: DVec3) -> PhysicalState {
        PhysicalState {
            t: 0.0,
            n: 0,
            position: self.position.unwrap_or(rest),
            velocity: self.velocity,
            dissipated: 0.0,
        }
    }

    /// The total drag coefficient.
    fn drag(&self) -> f64 {
        self.forces.iter().map(|f| if let Force::Drag { b } = *f { b } else { 0.0 }).sum()
    }

    /// The acceleration F/m at position `x` with velocity `v`. A spring with a rest length
    /// whose end sits on its anchor (|d| = 0) has no direction and pushes nothing.
    pub fn acceleration(&self, x: DVec3, v: DVec3) -> DVec3 {
        let mut force = DVec3::ZERO;
        for f in &self.forces {
            force += match *f {
                Force::Gravity { g } => g * self.mass,
                Force::Spring { anchor, stiffness, rest_length } => {
                    let d = x - anchor;
                    if rest_length == 0.0 {
                        -stiffness * d
                    } else {
                        let len = d.length();
                        if len > 0.0 { -stiffness * (len - rest_length) * (d / len) } else { DVec3::ZERO }
                    }
                }
                Force::Drag { b } => -b * v,
            };
        }
        force / self.mass
    }

    /// The energy of a state.
    pub fn energy(&self, s: &PhysicalState) -> Energy {
        let potential = self
            .forces
            .iter()
            .map(|f| match *f {
                Force::Gravity { g } => -self.mass * g.dot(s.position),
                Force::Spring { anchor, stiffness, rest_length } => {
                    let stretch = (s.position - anchor).length() - rest_length;
                    0.5 * stiffness * stretch * stretch
                }
                Force::Drag { .. } => 0.0,
            })
            .sum();
        Energy { kinetic: 0.5 * self.mass * s.velocity.length_squared(), potential, dissipated: s.dissipated }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trace::NoTrace;

    fn spring(integrator: Integrator, beta: f64) -> Physical {
        Physical {
            mass: 2.0,
            position: Some(DVec3::new(1.0, -0.5, 0.25)),
            velocity: DVec3::new(0.0, 0.3, -0.2),
            forces: vec![
                Force::Spring { anchor: DVec3::new(0.5, 0.0, 0.0), stiffness: 8.0, rest_length: 0.0 },
                Force::Drag { b: beta },
                Force::Gravity { g: DVec3::new(0.0, 1.0, 0.0) },
            ],
            integrator,
            step: 1e-3,
            angular_velocity: DVec3::ZERO,
        }
    }

    #[test]
    fn rk4_matches_the_closed_form_in_all_three_damping_regimes() {
        // K = 4: β = 1 under-, β = 4 critically, β = 6 over-damped (β = b/m).
        for b in [0.0, 2.0, 8.0, 12.0] {
            let p = spring(Integrator::Rk4, b);
            let mut sim = Simulation::new(&p, DVec3::ZERO);
            let s = sim.at("a", 2.0, &mut NoTrace);
            let (x, v) = p.closed_form(DVec3::ZERO, 2.0).unwrap();
            assert!((s.position - x).length() < 1e-10, "b = {b}: {} vs {x}", s.position);
            assert!((s.velocity - v).length() < 1e-10, "b = {b}");
            assert!(sim.drift(&s).abs() < 1e-9, "b = {b}: drift {}", sim.drift(&s));
        }
    }

    #[test]
    fn the_state_at_a_time_does_not_depend_on_the_times_asked_before() {
        let p = spring(Integrator::SemiImplicitEuler, 1.0);
        let mut a = Simulation::new(&p, DVec3::ZERO);
        let mut b = Simulation::new(&p, DVec3::ZERO);
        a.at("a", 0.7777, &mut NoTrace);
        a.at("a", 1.5, &mut NoTrace);
        let late = a.at("a", 1.2345, &mut NoTrace);
        assert_eq!(late, b.at("a", 1.2345, &mut NoTrace));
    }

    #[test]
    fn a_spring_with_a_rest_length_has_no_closed_form_and_no_push_on_its_anchor() {
        let p = Physical {
            forces: vec![Force::Spring { anchor: DVec3::ZERO, stiffness: 1.0, rest_length: 1.0 }],
            ..spring(Integrator::Rk4, 0.0)
        };
        assert!(p.closed_form(DVec3::ZERO, 1.0).is_none());
        assert_eq!(p.acceleration(DVec3::ZERO, DVec3::ZERO), DVec3::ZERO);
    }
}
