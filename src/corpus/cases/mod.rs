//! The case types, one file per family; each implements [`Family`](super::Family).

/// The `Family` impl most cases share (colour, cie): `source`, `tolerance` and `expect` are fields;
/// `run` is the body given, with the case and the tracer named.
macro_rules! family {
    ($case:ty, $output:ty, |$this:ident, $tracer:ident| $run:block) => {
        impl Family for $case {
            type Output = $output;
            fn source(&self) -> &str {
                &self.source
            }
            fn tolerance(&self) -> Tolerance {
                self.tolerance
            }
            fn expect(&self) -> &Expect<$output> {
                &self.expect
            }
            fn run<T: Tracer>(&self, $tracer: &mut T) -> Result<$output, RunError> {
                let $this = self;
                $run
            }
        }
    };
}

pub mod auto;
pub mod backface;
pub mod cie;
pub mod colour;
pub mod halftone;
pub mod light;
pub mod motion;
pub mod painter;
pub mod shade;
pub mod warnock;
pub mod zbuffer;
