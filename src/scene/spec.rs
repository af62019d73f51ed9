//! The scene file as written (RON, serde): only what a scene needs, the rest defaulted.

use glam::DVec3;
use serde::{Deserialize, Serialize};

use super::{DepthConvention, Viewport};
use crate::light::{Light, Material};

/// A scene as the file writes it: only the viewport and the polygons are required.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneSpec {
    /// Pixels; pixel (i, j) is sampled at its centre (i + 0.5, j + 0.5).
    pub viewport: Viewport,
    /// Default black.
    #[serde(default)]
    pub background: DVec3,
    /// Default `NearIsSmall`.
    #[serde(default)]
    pub depth: DepthConvention,
    /// Unit vector towards the viewer; by default along the depth axis towards the near side:
    /// (0, 0, −1) for `NearIsSmall`, (0, 0, 1) for `NearIsLarge` (see [`SceneSpec::viewer`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub viewer: Option<DVec3>,
    /// No lights: each polygon shows its own colour.
    #[serde(default)]
    pub lights: Vec<Light>,
    /// No camera: the coordinates are already screen space.
    #[serde(default)]
    pub camera: Option<Camera>,
    /// The polygons, in the order that breaks ties in depth (the one listed first wins).
    pub polygons: Vec<PolygonSpec>,
}

impl SceneSpec {
    /// A screen-space scene of bare polygons (for tests, benchmarks and measurements): a
    /// `width` × `height` viewport, black background, no lights, no camera; polygon `i` is
    /// `"p{i}"` with the grey colour (i mod 8)/8 (so neighbours differ in an image), no
    /// normals, no material; the default viewer (along the depth axis towards the near side).
    /// Not validated: use
    /// [`Scene::from_spec`](super::Scene::from_spec).
    pub fn from_polygons(
        width: u32,
        height: u32,
        depth: DepthConvention,
        polygons: impl IntoIterator<Item = Vec<DVec3>>,
    ) -> SceneSpec {
        SceneSpec {
            viewport: Viewport { width, height },
            background: DVec3::ZERO,
            depth,
            viewer: None,
            lights: Vec::new(),
            camera: None,
            polygons: polygons
                .into_iter()
                .enumerate()
                .map(|(i, vertices)| PolygonSpec {
                    id: format!("p{i}"),
                    colour: Some(DVec3::splat((i % 8) as f64 / 8.0)),
                    colours: None,
                    vertices,
                    normals: None,
                    material: None,
                })
                .collect(),
        }
    }
}

impl SceneSpec {
    /// The viewer the scene gives, or the default for its depth convention: the depth test,
    /// the painter's tests (d) and (e), back faces and V in V·R then agree on which side is near.
    pub fn viewer(&self) -> DVec3 {
        self.viewer.unwrap_or(self.depth.towards_viewer())
    }
}

/// The viewer of a screen-space `NearIsSmall` scene: towards −z.
pub fn default_viewer() -> DVec3 {
    DepthConvention::NearIsSmall.towards_viewer()
}

/// One polygon as the file writes it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PolygonSpec {
    /// A name, unique in the scene.
    pub id: String,
    /// One colour for the whole polygon (default white) ...
    #[serde(default)]
    pub colour: Option<DVec3>,
    /// ... or one per vertex.
    #[serde(default)]
    pub colours: Option<Vec<DVec3>>,
    /// The corners in order, counter-clockwise as the viewer sees the light side: screen space
    /// (x, y in pixels, z the depth) without a camera, world space with one.
    pub vertices: Vec<DVec3>,
    /// One per vertex; default: the plane's normal.
    #[serde(default)]
    pub normals: Option<Vec<DVec3>>,
    /// How it reflects light; default: kd = 1, ks = 0, n = 1, ka = kd.
    #[serde(default)]
    pub material: Option<Material>,
}

/// A camera that projects world coordinates (y up) to the screen space of the scene.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Camera {
    /// Where the viewer is, in world space.
    pub eye: DVec3,
    /// The point the view is aimed at, which lands at the viewport's centre.
    pub look_at: DVec3,
    /// Default (0, 1, 0).
    #[serde(default = "default_up")]
    pub up: DVec3,
    /// How the view volume is mapped to the viewport.
    pub projection: Projection,
}

fn default_up() -> DVec3 {
    DVec3::Y
}

/// How a camera maps the view volume to the viewport.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Projection {
    /// Parallel projection; `height` world units fill the viewport's height. Depth is the
    /// distance from the eye along the view direction.
    Orthographic {
        /// How many world units fill the viewport's height.
        height: f64,
    },
    /// Perspective with a vertical field of view in degrees; depth is
    /// `far/(far − near)·(1 − near/d)` for distance `d` (0 at `near`, 1 at `far`), which is
    /// linear in screen space, so planes stay planes. Polygons are clipped at `near`.
    Perspective {
        /// The vertical field of view, degrees (between 0 and 180).
        fov_y: f64,
        /// The distance from the eye of the near clipping plane (depth 0), > 0.
        near: f64,
        /// The distance of the far plane (depth 1), > near.
        far: f64,
    },
}
