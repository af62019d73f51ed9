//! The integrators: one step of semi-implicit Euler or RK4, and the fixed time grid.

use glam::DVec3;

use super::{Integrator, Physical, PhysicalState};

impl Physical {
    /// One step of length `h` from `s` with this motion's integrator: the new state (time and
    /// `n` not advanced) and the acceleration at the start of the step.
    pub fn step_by(&self, s: &PhysicalState, h: f64) -> (PhysicalState, DVec3) {
        let b = self.drag();
        let a0 = self.acceleration(s.position, s.velocity);
        let next = match self.integrator {
            Integrator::SemiImplicitEuler => {
                let v = s.velocity + a0 * h;
                let x = s.position + v * h;
                PhysicalState {
                    position: x,
                    velocity: v,
                    dissipated: s.dissipated + h * b * s.velocity.dot(v),
                    ..*s
                }
            }
            Integrator::Rk4 => {
                // The derivative of (x, v, D) is (v, a(x, v), b|v|²).
                let (x0, v0) = (s.position, s.velocity);
                let (k1x, k1v, k1d) = (v0, a0, b * v0.length_squared());
                let (x, v) = (x0 + k1x * (h / 2.0), v0 + k1v * (h / 2.0));
                let (k2x, k2v, k2d) = (v, self.acceleration(x, v), b * v.length_squared());
                let (x, v) = (x0 + k2x * (h / 2.0), v0 + k2v * (h / 2.0));
                let (k3x, k3v, k3d) = (v, self.acceleration(x, v), b * v.length_squared());
                let (x, v) = (x0 + k3x * h, v0 + k3v * h);
                let (k4x, k4v, k4d) = (v, self.acceleration(x, v), b * v.length_squared());
                PhysicalState {
                    position: x0 + (k1x + 2.0 * k2x + 2.0 * k3x + k4x) * (h / 6.0),
                    velocity: v0 + (k1v + 2.0 * k2v + 2.0 * k3v + k4v) * (h / 6.0),
                    dissipated: s.dissipated + (k1d + 2.0 * k2d + 2.0 * k3d + k4d) * (h / 6.0),
                    ..*s
                }
            }
        };
        (next, a0)
    }

    /// Where `t` falls on the grid: the whole steps to take and the length of a shorter last
    /// step (0 when `t` is on the grid, within 1e-9 of a step).
    pub fn grid(&self, t: f64) -> (u64, f64) {
        let q = t.max(0.0) / self.step;
        let nearest = q.round();
        if (q - nearest).abs() <= 1e-9 * nearest.max(1.0) {
            (nearest as u64, 0.0)
        } else {
            let n = q.floor();
            (n as u64, t - n * self.step)
        }
    }
}
