//! The scene: what the hidden-surface and shading algorithms draw.
//!
//! A scene file says only what it needs; [`Scene::from_spec`]
//! validates it, fills the defaults and, when there is a camera, projects it to screen space.
//! Every algorithm then works on the validated [`Scene`]: polygons with at least three distinct
//! vertices, planar, with finite numbers and unique ids.
//!
//! [`teapot`] is a model rather than a file: Newell's teapot, tessellated into a scene's triangles.

mod camera;
mod error;
mod plain;
mod spec;
pub mod teapot;
mod validate;
mod winding;

use std::path::Path;

use glam::DVec3;
use serde::{Deserialize, Serialize};

pub use error::SceneError;
pub use plain::read_plain;
pub use spec::{Camera, PolygonSpec, Projection, SceneSpec, default_viewer};
pub use validate::{
    MAX_COORDINATE, MAX_LIGHT_POINTS, MAX_SCREEN_COORDINATE, MAX_VERTICES, MAX_VIEWPORT, PLANARITY_TOLERANCE,
};
pub use winding::{SameWayEdge, same_way_edges};

use crate::geom::Plane;
use crate::light::{Light, Material};
use crate::ron_io::{LoadError, locate, parse_ron, read_text};

/// The size of the image in pixels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Viewport {
    /// The number of pixel columns, 1 to 16 384.
    pub width: u32,
    /// The number of pixel rows, 1 to 16 384.
    pub height: u32,
}

/// Which depth is nearer the viewer: the notes give both versions of the z-buffer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum DepthConvention {
    /// Smaller z is nearer; the buffer starts at +∞ (Catmull 1974, the notes' second version).
    #[default]
    NearIsSmall,
    /// Larger z is nearer; the buffer starts at the minimum (the notes' first version).
    NearIsLarge,
}

/// Every question about which way is near, answered once for every method.
impl DepthConvention {
    /// The farthest depth: where a depth buffer starts, and a background pixel's depth (+∞
    /// with `NearIsSmall`, −∞ with `NearIsLarge`).
    pub const fn farthest(self) -> f64 {
        match self {
            DepthConvention::NearIsSmall => f64::INFINITY,
            DepthConvention::NearIsLarge => f64::NEG_INFINITY,
        }
    }

    /// A depth as a key that grows with the distance from the viewer: z, or −z with
    /// `NearIsLarge` (the painter's sort, Warnock's and auto's extents, in one direction).
    pub fn far_key(self, z: f64) -> f64 {
        match self {
            DepthConvention::NearIsSmall => z,
            DepthConvention::NearIsLarge => -z,
        }
    }

    /// The unit direction towards the viewer in screen space: −z with `NearIsSmall`, +z with
    /// `NearIsLarge` (the default viewer, and the side the painter's tests (d) and (e) call near).
    pub const fn towards_viewer(self) -> DVec3 {
        match self {
            DepthConvention::NearIsSmall => DVec3::NEG_Z,
            DepthConvention::NearIsLarge => DVec3::Z,
        }
    }

    /// Whether depth `z` is strictly nearer the viewer than `than` (the z-buffer's test).
    #[inline]
    pub fn nearer(self, z: f64, than: f64) -> bool {
        match self {
            DepthConvention::NearIsSmall => z < than,
            DepthConvention::NearIsLarge => z > than,
        }
    }
}

/// A validated polygon, in screen space.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Polygon {
    /// Its name, unique in the scene.
    pub id: String,
    /// Screen-space vertices (x right, y down, z depth).
    pub vertices: Vec<DVec3>,
    /// One colour per vertex.
    pub colours: Vec<DVec3>,
    /// The vertex normals the scene gave (finite, non-zero; not necessarily unit).
    pub normals: Option<Vec<DVec3>>,
    /// The material, when the scene gave one.
    pub material: Option<Material>,
    /// The vertices as the scene wrote them (world space when there is a camera).
    pub world: Vec<DVec3>,
    /// The plane of the screen-space vertices (Newell), normal by the right-hand rule.
    pub plane: Plane,
}

/// A validated scene in screen space.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Scene {
    /// The image's size in pixels.
    pub viewport: Viewport,
    /// The colour where no polygon shows, RGB 0..1.
    pub background: DVec3,
    /// Which depth is nearer the viewer.
    pub depth: DepthConvention,
    /// Unit vector towards the viewer (screen space; with a camera, (0, 0, −1)).
    pub viewer: DVec3,
    /// The light sources, as the file wrote them (validated; for shading).
    pub lights: Vec<Light>,
    /// The camera the scene was projected with, if any.
    pub camera: Option<Camera>,
    /// The polygons in the file's order, the order that breaks ties in depth.
    pub polygons: Vec<Polygon>,
}

/// A scene file that could not be loaded: not RON, or not a valid scene.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SceneFileError {
    /// The file could not be read, or is not RON a scene can be read from.
    #[error(transparent)]
    Load(#[from] LoadError),
    /// The file is read but its scene is not valid.
    #[error("{path}{}: {error}", position.map(|(l, c)| format!(":{l}:{c}")).unwrap_or_default())]
    Invalid {
        /// The file's path, as given.
        path: String,
        /// The line and column (from 1) of the field the error names, where the file writes it.
        position: Option<(usize, usize)>,
        /// What is wrong.
        error: SceneError,
    },
}

impl Scene {
    /// Validates a scene spec and projects it to screen space.
    ///
    /// # Errors
    ///
    /// [`SceneError`] naming the polygon and the field: see its variants (a viewport out of range, non-finite
    /// or too large numbers, polygons that are degenerate, self-intersecting or not planar, duplicate ids,
    /// wrong counts of colours or normals, bad lights, materials or camera).
    pub fn from_spec(spec: &SceneSpec) -> Result<Scene, SceneError> {
        validate::validate(spec)
    }

    /// Parses and validates RON scene text; `path` is used in errors only. A plainly written
    /// file is read directly (`plain.rs`), anything else, and every error, by `ron`.
    ///
    /// # Errors
    ///
    /// [`SceneFileError::Load`] when the text is not RON of a scene, [`SceneFileError::Invalid`] (with the
    /// line and column of the field) when it is not valid ([`Scene::from_spec`]).
    pub fn from_ron(text: &str, path: &Path) -> Result<Scene, SceneFileError> {
        let spec = match read_plain(text) {
            Some(spec) => spec,
            None => parse_ron::<SceneSpec>(text, path)?,
        };
        validate::validate_owned(spec).map_err(|(error, at)| SceneFileError::Invalid {
            path: path.display().to_string(),
            position: at.and_then(|at| locate(text, &at)),
            error,
        })
    }

    /// Reads, parses and validates a scene file.
    ///
    /// # Errors
    ///
    /// [`SceneFileError::Load`] when the file cannot be read ([`read_text`]), and
    /// those of [`Scene::from_ron`].
    pub fn load(path: &Path) -> Result<Scene, SceneFileError> {
        Scene::from_ron(&read_text(path)?, path)
    }

    /// The index of the polygon with this id.
    pub fn index_of(&self, id: &str) -> Option<usize> {
        self.polygons.iter().position(|p| p.id == id)
    }

    /// The number of pixels.
    pub fn pixel_count(&self) -> usize {
        self.viewport.width as usize * self.viewport.height as usize
    }
}
