//! The automatic method choice's cases: a scene; the output is the method chosen and the id buffer, one
//! list per row from the top; the steps are the checks and their reasons.
//!
//! ```ron
//! Auto(
//!   source: "hand calculation: ...",
//!   cull_back_faces: true,
//!   scene: (viewport: (width: 4, height: 4), polygons: [ ... ]),
//!   expect: (
//!     output: (method: BackFaces, ids: [[None, "a", ...], ...]),
//!     steps: Prefix([ Scene(AutoCheck(check: ConvexSolid, passed: true, reason: ClosedConvex(edges: 6))), ... ]),
//!   ),
//! )
//! ```

use serde::{Deserialize, Serialize};

use crate::corpus::{Expect, Family, RunError, Tolerance};
use crate::hidden::auto::analyse;
use crate::hidden::zbuffer::{BACKGROUND, Options};
use crate::light::Overflow;
use crate::render::{Method, Path, Request, render};
use crate::scene::{Scene, SceneSpec};
use crate::trace::{AutoMethod, ShadingMethod, Tracer};

/// What auto chose and what it drew.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AutoOutput {
    /// The method chosen.
    pub method: AutoMethod,
    /// The visible polygon's id at each pixel, `None` for the background.
    pub ids: Vec<Vec<Option<String>>>,
}

/// An `Auto` case.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AutoCase {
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
    /// The method and the id buffer.
    pub expect: Expect<AutoOutput>,
}

family!(AutoCase, AutoOutput, |case, t| {
    let scene = Scene::from_spec(&case.scene)?;
    let cull_back_faces = case.cull_back_faces;
    // The analysis' steps, then the render's. The reference path untraced too: both replays run
    // the one algorithm the trace shows.
    let analysis = analyse(&scene, &Options { cull_back_faces }, t);
    let request = Request {
        cull_back_faces,
        path: Path::Reference,
        ..Request::new(Method::Auto(&analysis)).ids_only()
    };
    let answer = render(&scene, &request, t);
    let name = |id: &u32| (*id != BACKGROUND).then(|| scene.polygons[*id as usize].id.clone());
    let rows = answer.ids.unwrap_or_default();
    let ids = rows.chunks(answer.width.max(1) as usize).map(|r| r.iter().map(name).collect()).collect();
    Ok(AutoOutput { method: analysis.method, ids })
});

/// What the automatic shading choice chose: each polygon's id and method, in scene order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AutoShadingOutput {
    /// (polygon id, method), in scene order.
    pub methods: Vec<(String, ShadingMethod)>,
}

/// An `AutoShading` case: a lit scene and the tolerance E of the automatic shading choice.
///
/// ```ron
/// AutoShading(
///   source: "hand calculation: ...",
///   within: 0.01,
///   scene: (viewport: (width: 4, height: 4), lights: [ ... ], polygons: [ ... ]),
///   expect: (
///     output: (methods: [("a", Flat), ("b", Phong)]),
///     steps: Prefix([ Scene(ShadingCheck(polygon: 0, check: FlatExact, passed: true, reason: Exact)), ... ]),
///   ),
/// )
/// ```
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AutoShadingCase {
    /// Where the case comes from.
    pub source: String,
    /// The float tolerance (`Tolerance`: rtol 1e-9 and atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// E: how far from Phong Gouraud may be.
    pub within: f64,
    /// Remove back faces first.
    #[serde(default)]
    pub cull_back_faces: bool,
    /// The scene.
    pub scene: SceneSpec,
    /// The methods chosen.
    pub expect: Expect<AutoShadingOutput>,
}

family!(AutoShadingCase, AutoShadingOutput, |case, t| {
    let scene = Scene::from_spec(&case.scene)?;
    let (_, choices) =
        crate::shade::auto::choose_methods(&scene, Overflow::Clamp, case.within, case.cull_back_faces, t)?;
    let methods = scene.polygons.iter().zip(&choices).map(|(p, c)| (p.id.clone(), c.method)).collect();
    Ok(AutoShadingOutput { methods })
});
