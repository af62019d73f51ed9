//! Replaying one case: the run with [`NoTrace`] must give the expected output, the traced run
//! the same output and the expected steps (matched as they come by a [`StepMatcher`]).

use serde::{Deserialize, Serialize};

use super::compare::{Tolerance, differences, first_difference};
use super::matcher::StepMatcher;
use super::steps::match_steps;
use crate::trace::{NoTrace, Recorder, Step, Tracer};
use crate::value::to_value;

/// What a case expects.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Expect<O> {
    /// The algorithm's output (compared field by field with the case's tolerance).
    #[serde(default = "Option::default")]
    pub output: Option<O>,
    /// The steps of its trace.
    #[serde(default)]
    pub steps: ExpectSteps,
    /// The run must fail, with a message that contains this text.
    #[serde(default)]
    pub error: Option<String>,
}

/// How the recorded steps must match the listed ones.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum ExpectSteps {
    /// The whole trace, step for step.
    Exact(Vec<Step>),
    /// The trace begins with these steps.
    Prefix(Vec<Step>),
    /// The trace holds these steps in this order, with any others between them.
    Contains(Vec<Step>),
}

impl Default for ExpectSteps {
    fn default() -> Self {
        ExpectSteps::Contains(Vec::new())
    }
}

impl ExpectSteps {
    /// The listed steps.
    pub fn steps(&self) -> &[Step] {
        match self {
            ExpectSteps::Exact(s) | ExpectSteps::Prefix(s) | ExpectSteps::Contains(s) => s,
        }
    }
}

/// Why a run failed: the algorithm's own error, or the case's input refused by the runner.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The case's input is not one the algorithm takes (a message naming the field).
    #[error("{0}")]
    Input(String),
    /// The scene is refused.
    #[error(transparent)]
    Scene(#[from] crate::scene::SceneError),
    /// A light, material or motion field is refused.
    #[error(transparent)]
    Field(#[from] crate::light::FieldError),
    /// A colour conversion fails.
    #[error(transparent)]
    Colour(#[from] crate::colour::ColourError),
    /// A CIE question fails.
    #[error(transparent)]
    Cie(#[from] crate::colour::cie::CieError),
    /// A halftone image is refused.
    #[error(transparent)]
    Image(#[from] crate::shade::ImageError),
    /// The automatic shading choice's tolerance is refused.
    #[error(transparent)]
    AutoShading(#[from] crate::shade::auto::AutoShadingError),
}

/// One family of cases: the input of an algorithm, what it expects, and how to run it.
pub trait Family {
    /// The algorithm's output, compared with the expected one.
    type Output: Serialize;
    /// Where in the notes (or which hand calculation) the case comes from.
    fn source(&self) -> &str;
    /// The tolerance for floats.
    fn tolerance(&self) -> Tolerance;
    /// What the case expects.
    fn expect(&self) -> &Expect<Self::Output>;
    /// Runs the algorithm on the case's input.
    ///
    /// # Errors
    ///
    /// [`RunError`] when the input is one the algorithm refuses (the message names the field).
    fn run<T: Tracer>(&self, tracer: &mut T) -> Result<Self::Output, RunError>;
}

/// The verdict on one case: the empty list means it passed.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Verdict {
    /// What failed, a line each, ready to print.
    pub failures: Vec<String>,
    /// The case's input was refused (a bad scene, a light out of range) and the case did not
    /// expect it: the case is wrong, not the algorithm (`chiaro replay` exits 2).
    pub refused: bool,
}

impl Verdict {
    /// Whether the case passed.
    pub fn passed(&self) -> bool {
        self.failures.is_empty()
    }
}

/// Replays one case of a family, both untraced and traced.
pub fn replay<F: Family>(case: &F) -> Verdict {
    let mut failures = Vec::new();
    let expect = case.expect();
    let tol = case.tolerance();
    if expect.output.is_none() && expect.steps.steps().is_empty() && expect.error.is_none() {
        failures.push("the case expects nothing: give `output`, `steps` or `error`".to_owned());
        return Verdict { failures, refused: true };
    }

    let untraced = case.run(&mut NoTrace);
    // The steps are matched as they come, none kept (a trace may have millions).
    let mut matcher = StepMatcher::new(&expect.steps, tol);
    let traced = case.run(&mut matcher);

    match (&expect.error, &untraced) {
        (Some(want), Err(e)) => {
            let message = e.to_string();
            if !message.contains(want.as_str()) {
                failures.push(format!("expected an error containing {want:?}, got the error {message:?}"));
            }
        }
        (Some(want), Ok(_)) => {
            failures.push(format!("expected an error containing {want:?}, but the run succeeded"))
        }
        (None, Err(e)) => {
            return Verdict { failures: vec![format!("the input is refused: {e}")], refused: true };
        }
        (None, Ok(out)) => {
            if let Some(want) = &expect.output {
                for d in differences(&to_value(want), &to_value(out), tol) {
                    failures.push(format!("output {d}"));
                }
            }
        }
    }
    match (&untraced, &traced) {
        (Ok(a), Ok(b)) => {
            if let Some(d) = first_difference(&to_value(a), &to_value(b), Tolerance::EXACT) {
                failures.push(format!("tracing changed the output: {d}"));
            }
        }
        (Err(a), Err(b)) if a.to_string() == b.to_string() => {}
        _ => failures.push("tracing changed whether the run fails".to_owned()),
    }
    // On a mismatch, the whole account: every missing, extra or differing step, from the
    // trace recorded again (within the recorder's cap; past it, the first divergence alone).
    if let Some(first) = matcher.verdict() {
        let mut recorder = Recorder::new();
        let _ = case.run(&mut recorder);
        let all = if recorder.is_truncated() {
            Vec::new()
        } else {
            match_steps(&expect.steps, recorder.steps(), tol)
        };
        if all.is_empty() {
            failures.push(first);
        } else {
            failures.extend(all);
        }
    }
    Verdict { failures, refused: false }
}
