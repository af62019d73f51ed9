//! Step traces: every algorithm in chiaro reports what it does, step by step, to a [`Tracer`].
//!
//! An algorithm takes its tracer last and is generic over it. With [`NoTrace`] (a zero-sized
//! type whose [`Tracer::enabled`] is a constant `false`) every `if t.enabled() { .. }` block is
//! removed at compile time, so the untraced build is the plain loop; `benches/trace_cost.rs`
//! checks that by a ratio against an untraced copy of the same inner loop.
//!
//! A step holds plain values (indices, `f64`, arrays), never references, so a trace can be
//! kept, serialised (serde), compared with a corpus case and drawn. The step enums, one per
//! family, live in the files of this module, and their variants are the named steps of the
//! algorithms' comments.
//!
//! Precedents: ripgrep's `Sink` (a callback trait the searcher drives) and petgraph's DFS
//! visitor. Rejected: a global or thread-local trace log (hidden state, cost when off) and
//! `Box<dyn FnMut(Step)>` (an indirect call per step even when nobody listens).

mod counter;
mod recorder;
mod steps;
mod text;

pub use counter::Counter;
pub use recorder::Recorder;
pub use steps::*;
pub use text::{Narrator, Sentence, StepKind, kind_of, sentences, step_line, write_sentences, write_text};

/// Receives the steps of an algorithm.
pub trait Tracer {
    /// Whether steps are wanted at all. Algorithms test this before they build a step, so a
    /// tracer that answers a constant `false` costs nothing.
    #[inline(always)]
    fn enabled(&self) -> bool {
        true
    }

    /// Takes one step.
    fn step(&mut self, step: Step);

    /// Builds the step only when it is wanted: `t.emit(|| Step::Z(..))`.
    #[inline(always)]
    fn emit(&mut self, make: impl FnOnce() -> Step)
    where
        Self: Sized,
    {
        if self.enabled() {
            self.step(make());
        }
    }
}

impl<T: Tracer + ?Sized> Tracer for &mut T {
    #[inline(always)]
    fn enabled(&self) -> bool {
        (**self).enabled()
    }
    #[inline(always)]
    fn step(&mut self, step: Step) {
        (**self).step(step)
    }
}

/// The tracer that wants nothing: zero-sized, `enabled()` is constant `false`.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct NoTrace;

impl Tracer for NoTrace {
    #[inline(always)]
    fn enabled(&self) -> bool {
        false
    }
    #[inline(always)]
    fn step(&mut self, _step: Step) {}
}

/// Feeds every step to two tracers (for example a [`Recorder`] and a [`Counter`]).
#[derive(Debug, Default, Clone)]
pub struct Tee<A, B>(pub A, pub B);

impl<A: Tracer, B: Tracer> Tracer for Tee<A, B> {
    #[inline(always)]
    fn enabled(&self) -> bool {
        self.0.enabled() || self.1.enabled()
    }
    fn step(&mut self, step: Step) {
        match (self.0.enabled(), self.1.enabled()) {
            (true, true) => {
                self.0.step(step.clone());
                self.1.step(step);
            }
            (true, false) => self.0.step(step),
            (false, true) => self.1.step(step),
            (false, false) => {}
        }
    }
}
