//! The integrators' accuracy against their cost: each integrator's error against the closed
//! form versus the time step, on the two problems of the issue — a projectile under gravity and
//! a spring — for `chiaro chart` to draw and BENCHMARKS.md to tabulate.
//!
//! The error is the distance between the integrated and the exact position at the end time;
//! the cost is counted in force evaluations (one per step for semi-implicit Euler, four for
//! RK4), a measure that does not depend on the machine. The fitted order is the least-squares
//! slope of log(error) against log(h) over the points above the round-off floor (1e-11) with
//! h ≤ 0.05 s: about
//! 1 for Euler and 4 for RK4; `None` when fewer than two points are above it (RK4 on the
//! projectile is exact: constant acceleration is a polynomial of degree 2 in t).

use std::f64::consts::PI;

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::motion::physical::{Force, Integrator, Physical, Simulation};
use crate::trace::NoTrace;

/// A motion with a closed form, integrated from 0 to `until`.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    /// Its name (`projectile`, `spring`).
    pub name: &'static str,
    /// The motion (its integrator and step are replaced for each run).
    pub physical: Physical,
    /// The end time, a whole number of every step of [`STEPS`] (so every run ends on its grid).
    pub until: f64,
}

/// The steps swept: 0.2 s halved five times.
pub const STEPS: [f64; 6] = [0.2, 0.1, 0.05, 0.025, 0.0125, 0.00625];

/// The round-off floor below which an error is not used to fit the order.
pub const FLOOR: f64 = 1e-11;

/// The largest step used to fit the order: the asymptotic range (ωh ≤ 0.31 on the spring);
/// at 0.2 s (ωh = 1.26) neither method is in it yet.
pub(crate) const FIT_MAX_STEP: f64 = 0.05;

/// A projectile: unit mass thrown at (3, −10, 0) under g = (0, 9.81, 0) (screen y down), for 2 s.
pub fn projectile() -> Problem {
    Problem {
        name: "projectile",
        physical: Physical {
            mass: 1.0,
            position: Some(DVec3::ZERO),
            velocity: DVec3::new(3.0, -10.0, 0.0),
            forces: vec![Force::Gravity { g: DVec3::new(0.0, 9.81, 0.0) }],
            integrator: Integrator::Rk4,
            step: 0.1,
            angular_velocity: DVec3::ZERO,
        },
        until: 2.0,
    }
}

/// A spring: unit mass on k = 4π² (period 1 s), released from rest 1 unit from the anchor, for
/// 2.2 s. Not a whole number of periods on purpose: at a turning point (v = 0) the leading error
/// term of both methods vanishes, and a sweep ending there would show the wrong orders.
pub fn spring() -> Problem {
    Problem {
        name: "spring",
        physical: Physical {
            mass: 1.0,
            position: Some(DVec3::X),
            velocity: DVec3::ZERO,
            forces: vec![Force::Spring { anchor: DVec3::ZERO, stiffness: 4.0 * PI * PI, rest_length: 0.0 }],
            integrator: Integrator::Rk4,
            step: 0.1,
            angular_velocity: DVec3::ZERO,
        },
        until: 2.2,
    }
}

/// One run: its step, its cost, its error at the end time and its energy drift there.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ErrorPoint {
    /// The time step h.
    pub h: f64,
    /// The steps taken.
    pub steps: u64,
    /// Force evaluations (steps × evaluations per step).
    pub evaluations: u64,
    /// |x(until) − exact|.
    pub error: f64,
    /// E + D − E(0) at the end time.
    pub drift: f64,
}

/// One integrator on one problem, over the steps.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ErrorSeries {
    /// The problem's name.
    pub problem: String,
    /// The integrator.
    pub integrator: Integrator,
    /// One point per step, largest step first.
    pub points: Vec<ErrorPoint>,
    /// The fitted order (slope of log error against log h), when defined.
    pub order: Option<f64>,
}

/// Runs `integrator` on `problem` at each step. `None` if the problem has no closed form.
pub(crate) fn error_series(problem: &Problem, integrator: Integrator, steps: &[f64]) -> Option<ErrorSeries> {
    let (exact, _) = problem.physical.closed_form(DVec3::ZERO, problem.until)?;
    let points: Vec<ErrorPoint> = steps
        .iter()
        .map(|&h| {
            let p = Physical { integrator, step: h, ..problem.physical.clone() };
            let mut run = Simulation::new(&p, DVec3::ZERO);
            let end = run.at("", problem.until, &mut NoTrace);
            let steps = end.n + u64::from(end.t > end.n as f64 * h);
            ErrorPoint {
                h,
                steps,
                evaluations: steps * integrator.evaluations_per_step(),
                error: (end.position - exact).length(),
                drift: run.drift(&end),
            }
        })
        .collect();
    let order = fitted_order(&points);
    Some(ErrorSeries { problem: problem.name.to_owned(), integrator, points, order })
}

/// Both problems, both integrators, over [`STEPS`].
pub fn error_table() -> Vec<ErrorSeries> {
    let mut table = Vec::new();
    for problem in [projectile(), spring()] {
        for integrator in Integrator::ALL {
            table.extend(error_series(&problem, integrator, &STEPS));
        }
    }
    table
}

/// The least-squares slope of ln(error) against ln(h) over the points with error above
/// [`FLOOR`] and step at most [`FIT_MAX_STEP`]; `None` with fewer than two such points or all
/// at one step.
pub(crate) fn fitted_order(points: &[ErrorPoint]) -> Option<f64> {
    let xy: Vec<(f64, f64)> = points
        .iter()
        .filter(|p| p.error > FLOOR && p.h > 0.0 && p.h <= FIT_MAX_STEP)
        .map(|p| (p.h.ln(), p.error.ln()))
        .collect();
    if xy.len() < 2 {
        return None;
    }
    let n = xy.len() as f64;
    let (mx, my) = (xy.iter().map(|p| p.0).sum::<f64>() / n, xy.iter().map(|p| p.1).sum::<f64>() / n);
    let sxx: f64 = xy.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = xy.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    (sxx > 0.0).then(|| sxy / sxx)
}

/// The table as CSV, one row per point: `problem,integrator,h,steps,evaluations,error,drift`
/// (the raw data beside a chart).
pub fn csv(table: &[ErrorSeries]) -> String {
    let mut out = String::from("problem,integrator,h,steps,evaluations,error,drift\n");
    for s in table {
        for p in &s.points {
            out.push_str(&format!(
                "{},{},{},{},{},{:e},{:e}\n",
                s.problem,
                s.integrator.name(),
                p.h,
                p.steps,
                p.evaluations,
                p.error,
                p.drift
            ));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sweep_shows_first_and_fourth_order_and_an_exact_projectile() {
        let table = error_table();
        let order = |problem: &str, i: Integrator| {
            table.iter().find(|s| s.problem == problem && s.integrator == i).map(|s| s.order).unwrap()
        };
        assert!((order("projectile", Integrator::SemiImplicitEuler).unwrap() - 1.0).abs() < 0.05);
        assert_eq!(order("projectile", Integrator::Rk4), None);
        assert!((order("spring", Integrator::SemiImplicitEuler).unwrap() - 1.0).abs() < 0.2);
        assert!((order("spring", Integrator::Rk4).unwrap() - 4.0).abs() < 0.3);
        assert_eq!(csv(&table).lines().count(), 1 + 4 * STEPS.len());
    }
}
