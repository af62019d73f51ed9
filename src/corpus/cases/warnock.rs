//! Warnock's area subdivision's cases: a scene and the picture (one character per pixel, as
//! in the painter's cases).
//!
//! ```ron
//! Warnock(
//!   source: "notes, Area Subdivision (Warnock), all polygons disjoint",
//!   scene: ( viewport: (width: 4, height: 4), polygons: [ ... ] ),
//!   expect: ( output: ( rows: ["....", "....", "....", "...."] ), steps: Exact([ ... ]) ),
//! )
//! ```

use serde::{Deserialize, Serialize};

use super::painter::picture;
use crate::corpus::{Expect, Family, RunError, Tolerance};
use crate::hidden::warnock::warnock;
use crate::scene::{Scene, SceneSpec};
use crate::trace::Tracer;

/// A `Warnock` case.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WarnockCase {
    /// Where the case comes from: a section of the notes, or "hand calculation: ..".
    pub source: String,
    /// The float tolerance: |got − expected| ≤ atol + rtol·|expected| (rtol 1e-9, atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// The scene, screen space unless it has a camera.
    pub scene: SceneSpec,
    /// The picture (one character per pixel), and the steps.
    pub expect: Expect<WarnockOutput>,
}

/// What Warnock's algorithm gives.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WarnockOutput {
    /// The picture, a string per row from the top.
    pub rows: Vec<String>,
}

family!(WarnockCase, WarnockOutput, |this, t| {
    let scene = Scene::from_spec(&this.scene)?;
    let frame = warnock(&scene, t);
    Ok(WarnockOutput { rows: picture(&scene, &frame.ids)? })
});
