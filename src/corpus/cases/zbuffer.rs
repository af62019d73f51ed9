//! The z-buffer's cases: a scene (as in a scene file) rendered by the depth buffer; the output
//! is the id buffer and the depth buffer, one list per row from the top.
//!
//! ```ron
//! ZBuffer(
//!   source: "notes, Depth Buffer (Z-Buffer), example",
//!   scene: (viewport: (width: 3, height: 4), polygons: [ ... ]),
//!   expect: (
//!     output: (ids: [["A", "A", None], ...], depth: [[3.0, 3.0, inf], ...]),
//!     steps: Contains([ Z(DepthTest(x: 0, y: 0, polygon: 0, z: 3.0, stored: inf, verdict: Replaced)) ]),
//!   ),
//! )
//! ```
//!
//! The run is the traced reference path; `tests/corpus_fast.rs` checks that the fast path
//! gives the same ids on every case.

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::corpus::{Expect, Family, RunError, Tolerance};
use crate::hidden::zbuffer::{Frame, Options, OwnColour, render};
use crate::scene::{Scene, SceneSpec};
use crate::trace::Tracer;

/// A z-buffer render's result, row by row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ZOutput {
    /// The visible polygon's id at each pixel, `None` for the background.
    pub ids: Vec<Vec<Option<String>>>,
    /// The stored depth (±inf for the background).
    pub depth: Vec<Vec<f64>>,
}

impl ZOutput {
    /// The output of a frame of `scene`.
    pub fn of<R>(frame: &Frame<DVec3, R>, scene: &Scene) -> ZOutput {
        let w = frame.width as usize;
        let names = frame.id_names(scene);
        ZOutput {
            ids: names.chunks(w).map(|r| r.iter().map(|n| n.map(str::to_owned)).collect()).collect(),
            depth: frame.depth.chunks(w).map(<[f64]>::to_vec).collect(),
        }
    }
}

/// A `ZBuffer` case.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ZBufferCase {
    /// Where the case comes from.
    pub source: String,
    /// The float tolerance (`Tolerance`: rtol 1e-9 and atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// Remove back faces first.
    #[serde(default)]
    pub cull_back_faces: bool,
    /// The scene.
    pub scene: SceneSpec,
    /// The id and depth buffers.
    pub expect: Expect<ZOutput>,
}

impl ZBufferCase {
    /// The validated scene and the options.
    ///
    /// # Errors
    ///
    /// [`RunError::Scene`] when the scene is not valid.
    pub fn setup(&self) -> Result<(Scene, Options), RunError> {
        Ok((Scene::from_spec(&self.scene)?, Options { cull_back_faces: self.cull_back_faces }))
    }
}

family!(ZBufferCase, ZOutput, |case, t| {
    let (scene, options) = case.setup()?;
    let frame = render(&scene, &options, &mut OwnColour, t);
    Ok(ZOutput::of(&frame, &scene))
});
