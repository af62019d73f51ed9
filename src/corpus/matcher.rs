//! Matching a trace against a case's expected steps while the case runs: a [`Tracer`] that
//! keeps only its place in the expected list (and, for the report, the one recorded step it
//! will show), so replaying a case whose trace has millions of steps holds none of them.
//!
//! `Exact` and `Prefix` compare step j with expected step j as it arrives; `Contains` looks for
//! the expected steps in order, comparing only steps of the kind it is waiting for. Once every
//! expected step is found (and, for `Prefix`, once the list is passed) later steps are only
//! counted. The verdicts and their wording are those of comparing a whole recorded trace.

use super::compare::{Difference, Tolerance, first_difference};
use super::replay::ExpectSteps;
use crate::trace::{Step, StepKind, Tracer, kind_of, step_line};
use crate::value::{Value, to_value};

/// Compares steps with the expected ones as they arrive.
#[derive(Debug)]
pub(crate) struct StepMatcher<'a> {
    expect: &'a ExpectSteps,
    want: Vec<(Value, StepKind)>,
    tol: Tolerance,
    /// Steps received so far.
    seen: usize,
    /// `Contains`: expected steps found so far, and the trace index after the last one found.
    found: usize,
    from: usize,
    /// `Contains`: the first step since `from` of the kind expected next (the nearest miss).
    near: Option<(usize, Step, Option<Difference>)>,
    /// `Exact`/`Prefix`: the first divergence, written out.
    failure: Option<String>,
    /// `Exact`: the first step past the expected list.
    extra: Option<Step>,
}

impl<'a> StepMatcher<'a> {
    /// A matcher for `expect`, floats compared with the case's tolerance `tol`.
    pub fn new(expect: &'a ExpectSteps, tol: Tolerance) -> StepMatcher<'a> {
        let want = expect.steps().iter().map(|s| (to_value(s), kind_of(s))).collect();
        StepMatcher { expect, want, tol, seen: 0, found: 0, from: 0, near: None, failure: None, extra: None }
    }

    /// `None` when the steps matched, else one readable account of the first divergence.
    pub fn verdict(self) -> Option<String> {
        let want = self.expect.steps();
        match self.expect {
            ExpectSteps::Exact(_) | ExpectSteps::Prefix(_) => {
                if self.failure.is_some() {
                    return self.failure;
                }
                if self.seen < want.len() {
                    let what = format!("the trace ends after {} steps", self.seen);
                    return Some(report(want, self.seen, None, None, &what));
                }
                self.extra.map(|extra| {
                    format!(
                        "the trace has {} steps, {} expected; the first extra one: {}",
                        self.seen,
                        want.len(),
                        step_line(&extra)
                    )
                })
            }
            ExpectSteps::Contains(_) => (self.found < want.len()).then(|| {
                let what =
                    format!("expected step {} is not in the trace after step {}", self.found, self.from);
                let (near, d) = match self.near {
                    Some((j, step, d)) => (Some((j, step)), d),
                    None => (None, None),
                };
                report(want, self.found, near.as_ref().map(|(j, s)| (*j, s)), d, &what)
            }),
        }
    }
}

/// The account of a divergence at expected step `i`: what was expected, what came (if
/// anything), and where they differ.
fn report(want: &[Step], i: usize, got: Option<(usize, &Step)>, d: Option<Difference>, what: &str) -> String {
    let mut s = format!("{what}\n    expected step {i}: {}", step_line(&want[i]));
    match got {
        Some((j, step)) => s.push_str(&format!("\n    got      step {j}: {}", step_line(step))),
        None => s.push_str("\n    got      nothing"),
    }
    if let Some(d) = d {
        s.push_str(&format!("\n    {d}"));
    }
    s
}

impl Tracer for StepMatcher<'_> {
    fn step(&mut self, step: Step) {
        let j = self.seen;
        self.seen += 1;
        match self.expect {
            ExpectSteps::Exact(_) | ExpectSteps::Prefix(_) => {
                if self.failure.is_some() {
                    return;
                }
                if let Some((want, _)) = self.want.get(j) {
                    if let Some(d) = first_difference(want, &to_value(&step), self.tol) {
                        let what = format!("steps diverge at step {j}");
                        self.failure = Some(report(self.expect.steps(), j, Some((j, &step)), Some(d), &what));
                    }
                } else if matches!(self.expect, ExpectSteps::Exact(_)) && self.extra.is_none() {
                    self.extra = Some(step);
                }
            }
            ExpectSteps::Contains(_) => {
                let Some((want, kind)) = self.want.get(self.found) else { return };
                if kind_of(&step) != *kind {
                    return;
                }
                match first_difference(want, &to_value(&step), self.tol) {
                    None => {
                        self.found += 1;
                        self.from = j + 1;
                        self.near = None;
                    }
                    Some(d) if self.near.is_none() => self.near = Some((j, step, Some(d))),
                    Some(_) => {}
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::corpus::compare::Tolerance;
    use crate::trace::{DepthVerdict, ZStep};

    /// The matcher's verdict on `got`, fed one step at a time.
    fn match_steps(expect: &ExpectSteps, got: &[Step], tol: Tolerance) -> Option<String> {
        let mut matcher = StepMatcher::new(expect, tol);
        for step in got {
            matcher.step(step.clone());
        }
        matcher.verdict()
    }

    fn test(x: u32, z: f64) -> Step {
        Step::Z(ZStep::DepthTest {
            x,
            y: 0,
            polygon: 0,
            z,
            stored: f64::INFINITY,
            verdict: DepthVerdict::Replaced,
        })
    }

    fn culled(polygon: usize) -> Step {
        Step::Z(ZStep::Culled { polygon })
    }

    #[test]
    fn each_expectation_is_judged_as_the_steps_come() {
        let got = [culled(0), test(0, 1.0), test(1, 1.0), culled(1), test(2, 1.0)];
        let check = |e: ExpectSteps| match_steps(&e, &got, Tolerance::absolute(1e-9));
        assert_eq!(check(ExpectSteps::Exact(got.to_vec())), None);
        assert_eq!(check(ExpectSteps::Prefix(got[..2].to_vec())), None);
        assert_eq!(check(ExpectSteps::Contains(vec![test(1, 1.0 + 1e-12), test(2, 1.0)])), None);

        let e = check(ExpectSteps::Exact(got[..3].to_vec())).unwrap();
        let extra =
            format!("the trace has 5 steps, 3 expected; the first extra one: {}", step_line(&culled(1)));
        assert_eq!(e, extra);
        let e = check(ExpectSteps::Prefix(vec![culled(0), test(0, 2.0)])).unwrap();
        assert!(e.starts_with("steps diverge at step 1\n    expected step 1: Z(DepthTest("), "{e}");
        assert!(e.contains("got      step 1:"), "{e}");
        let long = [got.to_vec(), vec![culled(2)]].concat();
        let e = check(ExpectSteps::Exact(long)).unwrap();
        assert!(
            e.starts_with("the trace ends after 5 steps\n    expected step 5:")
                && e.ends_with("got      nothing")
        );
        // Contains: in order; the report shows the nearest step of the kind that was missing.
        let e = check(ExpectSteps::Contains(vec![test(2, 1.0), test(1, 1.0)])).unwrap();
        assert!(e.starts_with("expected step 1 is not in the trace after step 5"), "{e}");
        assert!(e.ends_with("got      nothing"), "{e}");
        let e = check(ExpectSteps::Contains(vec![culled(1), test(2, 3.0)])).unwrap();
        assert!(e.starts_with("expected step 1 is not in the trace after step 4"), "{e}");
        assert!(e.contains(&format!("got      step 4: {}", step_line(&got[4]))), "{e}");
    }
}
