//! Motion cases (notes, Motion Specification): a rig of named objects evaluated at given times
//! (`Motion`), and a physical motion's period measured (`MotionPeriod`).

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::corpus::{Expect, Family, RunError, Tolerance};
use crate::light::FieldError;
use crate::motion::physical::{MeasuredPeriod, Simulation};
use crate::motion::{Physical, Rig, RigFrame, RigObject};
use crate::trace::Tracer;

/// Objects with motions, and the times to evaluate them at: the output is one frame of poses
/// per time.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotionCase {
    /// Where in the notes (or which hand calculation) the case comes from.
    pub source: String,
    /// The float tolerance (`Tolerance`: rtol 1e-9 and atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// The objects (a rig).
    pub objects: Vec<RigObject>,
    /// The times, seconds, in any order.
    pub times: Vec<f64>,
    /// The poses expected, one frame per time.
    pub expect: Expect<Vec<RigFrame>>,
}

/// Checks the times of a case (finite, `times[i]` named) and gives the latest.
fn latest(times: &[f64]) -> Result<f64, FieldError> {
    let mut until = 0.0_f64;
    for (i, &t) in times.iter().enumerate() {
        crate::motion::finite(&format!("times[{i}]"), t)?;
        until = until.max(t);
    }
    Ok(until)
}

impl Family for MotionCase {
    type Output = Vec<RigFrame>;
    fn source(&self) -> &str {
        &self.source
    }
    fn tolerance(&self) -> Tolerance {
        self.tolerance
    }
    fn expect(&self) -> &Expect<Self::Output> {
        &self.expect
    }
    fn run<T: Tracer>(&self, tracer: &mut T) -> Result<Self::Output, RunError> {
        let until = latest(&self.times)?;
        let mut rig = Rig::new(self.objects.clone(), until, "objects")?;
        Ok(self.times.iter().map(|&t| rig.frame(t, tracer)).collect())
    }
}

/// A physical motion and an axis: its period of oscillation, measured over `[0, until]`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PeriodCase {
    /// Where in the notes (or which hand calculation) the case comes from.
    pub source: String,
    /// The float tolerance (`Tolerance`: rtol 1e-9 and atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// The physical motion: mass, start, forces, integrator and time step.
    pub motion: Physical,
    /// The rest pivot (the start when `motion.position` is not given; default the origin).
    #[serde(default)]
    pub pivot: DVec3,
    /// The axis, 0, 1 or 2 for x, y, z.
    pub axis: usize,
    /// How long to run, seconds.
    pub until: f64,
    /// The period and the number of maxima it was measured from.
    pub expect: Expect<MeasuredPeriod>,
}

impl Family for PeriodCase {
    type Output = MeasuredPeriod;
    fn source(&self) -> &str {
        &self.source
    }
    fn tolerance(&self) -> Tolerance {
        self.tolerance
    }
    fn expect(&self) -> &Expect<Self::Output> {
        &self.expect
    }
    fn run<T: Tracer>(&self, tracer: &mut T) -> Result<Self::Output, RunError> {
        self.motion.validate("motion")?;
        crate::motion::finite("until", self.until)?;
        self.motion.validate_horizon("motion", self.until)?;
        if self.axis > 2 {
            return Err(RunError::Input(format!("axis: must be 0, 1 or 2, not {}", self.axis)));
        }
        Simulation::new(&self.motion, self.pivot)
            .period("motion", self.axis, self.until, tracer)
            .ok_or_else(|| RunError::Input("fewer than two maxima: no period".to_owned()))
    }
}
