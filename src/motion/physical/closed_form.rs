//! The closed form of a linear force (every spring of rest length 0): the reference the
//! integrators are measured against.

use std::f64::consts::TAU;

use glam::DVec3;

use super::{Force, Physical};

impl Physical {
    /// The exact motion at time `t` for an object whose rest pivot is `rest`, when the force is
    /// linear (every spring of rest length 0); `None` otherwise. Position and velocity.
    pub fn closed_form(&self, rest: DVec3, t: f64) -> Option<(DVec3, DVec3)> {
        // x'' + β x' + K x = c, per component.
        let (mut k, mut beta, mut c) = (0.0, 0.0, DVec3::ZERO);
        for f in &self.forces {
            match *f {
                Force::Gravity { g } => c += g,
                Force::Spring { anchor, stiffness, rest_length } => {
                    if rest_length != 0.0 {
                        return None;
                    }
                    k += stiffness / self.mass;
                    c += anchor * (stiffness / self.mass);
                }
                Force::Drag { b } => beta += b / self.mass,
            }
        }
        let x0 = self.position.unwrap_or(rest);
        let v0 = self.velocity;
        let t = t.max(0.0);
        let mut x = DVec3::ZERO;
        let mut v = DVec3::ZERO;
        for i in 0..3 {
            let (xi, vi) = linear_oscillator(x0[i], v0[i], k, beta, c[i], t);
            x[i] = xi;
            v[i] = vi;
        }
        Some((x, v))
    }
}

/// Solves `x'' + β·x' + K·x = c`, `x(0) = x0`, `x'(0) = v0`, at `t`: position and velocity.
/// Critical damping is taken when `|β² − 4K| ≤ 1e-12·max(β², K)` (the under- and over-damped
/// forms divide by a root of the discriminant there).
fn linear_oscillator(x0: f64, v0: f64, k: f64, beta: f64, c: f64, t: f64) -> (f64, f64) {
    if k == 0.0 {
        if beta == 0.0 {
            return (x0 + v0 * t + 0.5 * c * t * t, v0 + c * t);
        }
        // x'' = c − β x': the velocity relaxes to c/β.
        let terminal = c / beta;
        let decay = (-beta * t).exp();
        let gone = -(-beta * t).exp_m1(); // 1 − e^{−βt}, without cancellation
        return (x0 + terminal * t + (v0 - terminal) * gone / beta, terminal + (v0 - terminal) * decay);
    }
    let xe = c / k;
    let u0 = x0 - xe;
    let disc = beta * beta - 4.0 * k;
    let (u, du) = if disc.abs() <= 1e-12 * (beta * beta).max(k) {
        let r = -beta / 2.0;
        let (a, b) = (u0, v0 - r * u0);
        let e = (r * t).exp();
        (e * (a + b * t), e * (r * (a + b * t) + b))
    } else if disc < 0.0 {
        let w = (k - beta * beta / 4.0).sqrt();
        let r = -beta / 2.0;
        let (a, b) = (u0, (v0 - r * u0) / w);
        let (s, co) = (w * t).sin_cos();
        let e = (r * t).exp();
        (e * (a * co + b * s), e * (r * (a * co + b * s) + w * (b * co - a * s)))
    } else {
        let sq = disc.sqrt();
        let (r1, r2) = ((-beta + sq) / 2.0, (-beta - sq) / 2.0);
        let c1 = (v0 - r2 * u0) / (r1 - r2);
        let c2 = u0 - c1;
        let (e1, e2) = ((r1 * t).exp(), (r2 * t).exp());
        (c1 * e1 + c2 * e2, c1 * r1 * e1 + c2 * r2 * e2)
    };
    (xe + u, du)
}

/// The period of an undamped spring of stiffness `k` on a mass `m`: `2π·√(m/k)` (`None` unless
/// both are positive and finite).
pub fn spring_period(mass: f64, stiffness: f64) -> Option<f64> {
    (mass > 0.0 && stiffness > 0.0 && mass.is_finite() && stiffness.is_finite())
        .then(|| TAU * (mass / stiffness).sqrt())
}
