//! Back-face detection's cases: a scene; the output is each polygon's verdict, in scene order.
//!
//! ```ron
//! BackFace(
//!   source: "notes, Back face Detection & Removal",
//!   scene: (viewport: (width: 8, height: 8), polygons: [ ... ]),
//!   expect: ( output: [Front, Back], steps: Exact([ BackFace(Test(polygon: 0, ...)), ... ]) ),
//! )
//! ```

use serde::{Deserialize, Serialize};

use crate::corpus::{Expect, Family, RunError, Tolerance};
use crate::hidden::backface::facing;
use crate::scene::{Scene, SceneSpec};
use crate::trace::{Facing, Tracer};

/// A `BackFace` case.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BackFaceCase {
    /// Where the case comes from.
    pub source: String,
    /// The float tolerance (`Tolerance`: rtol 1e-9 and atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// The scene (a camera gives the world-space forms of the test).
    pub scene: SceneSpec,
    /// One verdict per polygon.
    pub expect: Expect<Vec<Facing>>,
}

family!(BackFaceCase, Vec<Facing>, |case, t| {
    let scene = Scene::from_spec(&case.scene)?;
    Ok((0..scene.polygons.len()).map(|i| facing(&scene, i, t)).collect())
});
