//! A physical motion run over time: the last grid state kept, energy drift, and a measured
//! period.

use glam::DVec3;
use serde::{Deserialize, Serialize};

use super::{Physical, PhysicalState};
use crate::motion::arr;
use crate::trace::{MotionStep, Step, Tracer};

/// A physical motion being run: its initial state and energy, and the last grid state reached.
#[derive(Debug, Clone, PartialEq)]
pub struct Simulation {
    physical: Physical,
    initial: PhysicalState,
    grid: PhysicalState,
    e0: f64,
}

impl Simulation {
    /// A run from t = 0 for an object whose rest pivot is `rest`.
    pub fn new(physical: &Physical, rest: DVec3) -> Self {
        let initial = physical.initial(rest);
        let e0 = physical.energy(&initial).conserved();
        Simulation { physical: physical.clone(), initial, grid: initial, e0 }
    }

    /// The motion being run.
    pub fn physical(&self) -> &Physical {
        &self.physical
    }

    /// The state at time `t` (t < 0 answers the initial state): integrates on from the last
    /// grid state reached (from t = 0 when `t` is earlier), then one shorter step when `t` is
    /// off the grid. Named steps: `Simulate`, `Integrate` per step, `Energy`.
    pub fn at<T: Tracer>(&mut self, object: &str, t: f64, tracer: &mut T) -> PhysicalState {
        let p = &self.physical;
        let h = p.step;
        let (n, last) = p.grid(t);
        if self.grid.n > n {
            self.grid = self.initial;
        }
        let steps = (n - self.grid.n) + u64::from(last > 0.0);
        if steps > 0 {
            tracer.emit(|| {
                Step::Motion(MotionStep::Simulate {
                    object: object.to_owned(),
                    integrator: p.integrator.name().to_owned(),
                    h,
                    from_t: self.grid.t,
                    to_t: t.max(0.0),
                    steps,
                    last_h: if last > 0.0 { last } else { h },
                })
            });
        }
        // The whole steps on the grid t_n = n·h.
        while self.grid.n < n {
            let (mut next, a0) = p.step_by(&self.grid, h);
            next.n = self.grid.n + 1;
            next.t = next.n as f64 * h;
            emit_integrate(tracer, object, &next, a0);
            self.grid = next;
        }
        // The shorter last step, off the grid.
        let state = if last > 0.0 {
            let (mut s, a0) = p.step_by(&self.grid, last);
            s.n = self.grid.n;
            s.t = t;
            emit_integrate(tracer, object, &s, a0);
            s
        } else {
            self.grid
        };
        if tracer.enabled() {
            let e = p.energy(&state);
            tracer.step(Step::Motion(MotionStep::Energy {
                object: object.to_owned(),
                t: state.t,
                kinetic: e.kinetic,
                potential: e.potential,
                dissipated: e.dissipated,
                total: e.mechanical(),
                drift: e.conserved() - self.e0,
            }));
        }
        state
    }

    /// The energy drift `E + D − E(0)` of a state of this run.
    pub fn drift(&self, s: &PhysicalState) -> f64 {
        self.physical.energy(s).conserved() - self.e0
    }

    /// Measures the period of oscillation along `axis` (0, 1, 2 for x, y, z) over `[0, until]`:
    /// the mean spacing of the maxima (velocity component + → −, time interpolated linearly in
    /// the step). `None` with fewer than two maxima or an axis above 2. Named steps: one
    /// `Maximum` per maximum, then `Period`.
    pub fn period<T: Tracer>(
        &self,
        object: &str,
        axis: usize,
        until: f64,
        tracer: &mut T,
    ) -> Option<MeasuredPeriod> {
        if axis > 2 {
            return None;
        }
        let p = &self.physical;
        let h = p.step;
        let (n, _) = p.grid(until);
        let mut s = self.initial;
        let mut maxima: Vec<f64> = Vec::new();
        for i in 1..=n {
            let (mut next, _) = p.step_by(&s, h);
            next.n = i;
            next.t = i as f64 * h;
            let (va, vb) = (s.velocity[axis], next.velocity[axis]);
            if va > 0.0 && vb <= 0.0 {
                let t = s.t + h * va / (va - vb);
                maxima.push(t);
                tracer.emit(|| Step::Motion(MotionStep::Maximum { object: object.to_owned(), axis, t }));
            }
            s = next;
        }
        if maxima.len() < 2 {
            return None;
        }
        let period = (maxima[maxima.len() - 1] - maxima[0]) / (maxima.len() - 1) as f64;
        tracer.emit(|| {
            Step::Motion(MotionStep::Period { object: object.to_owned(), axis, maxima: maxima.len(), period })
        });
        Some(MeasuredPeriod { period, maxima: maxima.len() })
    }
}

/// A period of oscillation measured from a run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeasuredPeriod {
    /// Seconds per oscillation: the mean spacing of the maxima.
    pub period: f64,
    /// How many maxima it was measured from.
    pub maxima: usize,
}

fn emit_integrate<T: Tracer>(tracer: &mut T, object: &str, s: &PhysicalState, a0: DVec3) {
    tracer.emit(|| {
        Step::Motion(MotionStep::Integrate {
            object: object.to_owned(),
            n: s.n,
            t: s.t,
            acceleration: arr(a0),
            position: arr(s.position),
            velocity: arr(s.velocity),
        })
    });
}
