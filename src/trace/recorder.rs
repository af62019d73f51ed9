use super::{Step, Tracer};

/// Keeps every step, in order, up to a cap ([`Recorder::DEFAULT_CAP`] unless told otherwise);
/// at the cap it ends the trace with one explicit [`Step::Truncated`] and stops listening
/// (`enabled()` turns false), instead of growing without bound.
#[derive(Debug, Clone, PartialEq)]
pub struct Recorder {
    steps: Vec<Step>,
    cap: usize,
    truncated: bool,
}

impl Default for Recorder {
    fn default() -> Self {
        Self::with_cap(Self::DEFAULT_CAP)
    }
}

impl Recorder {
    /// The most steps a recorder keeps by default: one million, `size_of::<Step>()` = 152
    /// bytes each (measured), so about 150 MB in memory.
    pub const DEFAULT_CAP: usize = 1_000_000;

    /// A recorder with the default cap.
    pub fn new() -> Self {
        Self::default()
    }

    /// A recorder that keeps at most `cap` steps, then one `Truncated { after: cap }`.
    pub fn with_cap(cap: usize) -> Self {
        Self { steps: Vec::new(), cap, truncated: false }
    }

    /// The steps recorded so far.
    pub fn steps(&self) -> &[Step] {
        &self.steps
    }

    /// Whether the cap was reached.
    pub fn is_truncated(&self) -> bool {
        self.truncated
    }

    /// The cap.
    pub fn cap(&self) -> usize {
        self.cap
    }

    /// The recorded steps.
    pub fn into_steps(self) -> Vec<Step> {
        self.steps
    }
}

impl Tracer for Recorder {
    #[inline]
    fn enabled(&self) -> bool {
        !self.truncated
    }

    fn step(&mut self, step: Step) {
        if self.truncated {
            return;
        }
        if self.steps.len() >= self.cap {
            self.steps.push(Step::Truncated { after: self.cap });
            self.truncated = true;
        } else {
            self.steps.push(step);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trace::ZStep;

    #[test]
    fn the_cap_ends_the_trace_with_one_truncated_step() {
        let step = || Step::Z(ZStep::Culled { polygon: 0 });
        let mut r = Recorder::with_cap(2);
        for _ in 0..5 {
            r.emit(step);
        }
        assert!(r.is_truncated() && !r.enabled());
        assert_eq!(r.steps(), [step(), step(), Step::Truncated { after: 2 }]);
        assert_eq!(Recorder::new().cap(), Recorder::DEFAULT_CAP);
    }
}
