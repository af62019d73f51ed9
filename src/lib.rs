//! # chiaro
//!
//! A didactic trace-and-verify engine for the classic algorithms of light, colour, shading and
//! hidden surfaces, built from a unit of lecture notes (see `README.md`). Every algorithm emits
//! a step trace to a [`trace::Tracer`]; the corpus of worked examples from the notes is replayed
//! against those traces.
//!
//! ```
//! use chiaro::trace::{NoTrace, Recorder, Tracer};
//!
//! let mut recorder = Recorder::with_cap(1);
//! recorder.step(chiaro::trace::Step::Truncated { after: 0 });
//! assert_eq!(recorder.steps().len(), 1);
//! assert!(!NoTrace.enabled());
//! ```
//!
//! The algorithms are re-exported here under the notes' names: the render pipeline every
//! hidden-surface method runs through ([`render()`], a [`Request`] in, an [`Answer`] out), each
//! method on its own ([`zbuffer`], [`painter()`], [`warnock()`], [`backface`]), shading
//! ([`Shading`] of a scene by a [`ShadingMethod`]; per polygon [`flat()`], [`gouraud()`],
//! [`phong()`]), halftoning ([`BilevelMethod`]; the notes' patterns [`halftone()`], ordered
//! [`dither()`], [`floyd_steinberg()`]), the colour models ([`Rgb`], [`Cmy`], [`Hsv`], [`Hls`],
//! [`Yiq`], [`convert`]), motion specification ([`Motion`], a [`Rig`] of objects, an
//! [`Animation`]), and the tracers ([`Tracer`], [`NoTrace`], [`Recorder`]).
//!
//! **The surface.** Public: the algorithms and their options, the pipeline ([`mod@render`]),
//! the scene and its files, the traces, and the [`lab`] (studies that measure the algorithms).
//! Crate-internal (`pub(crate)`): what only the pipeline and the studies call — a method's run
//! on the polygons it was handed, the deferred colour stage, a frame's plumbing, the raster's
//! banded and coverage-only walks.

pub mod colour;
pub mod corpus;
pub mod geom;
pub mod hidden;
pub mod lab;
pub mod light;
pub mod motion;
pub mod number;
pub mod random;
pub mod raster;
pub mod render;
pub mod ron_io;
pub mod scene;
pub mod shade;
pub mod trace;
pub(crate) mod value;

pub use colour::{Cmy, Hls, Hsv, Model, Rgb, Yiq, convert};
pub use hidden::painter::painter;
pub use hidden::warnock::warnock;
pub use hidden::{backface, zbuffer};
pub use motion::{Animation, Motion, Rig};
pub use render::{Answer, Colouring, Outputs, Request, render};
pub use scene::{DepthConvention, Scene};
pub use shade::dither::dither;
pub use shade::error_diffusion::floyd_steinberg;
pub use shade::flat::flat;
pub use shade::gouraud::gouraud;
pub use shade::halftone::halftone;
pub use shade::phong::phong;
pub use shade::{BilevelImage, BilevelMethod, GreyImage, Method as ShadingMethod, Shading};
pub use trace::{NoTrace, Recorder, Step, Tracer};
