//! Why a scene is not valid: [`SceneError`], each variant naming the polygon (by id) and the
//! field, and [`SceneError::path_in`], the field's place in the file (for its line and column).

use super::spec::SceneSpec;
use super::validate::{MAX_COORDINATE, MAX_LIGHT_POINTS, MAX_SCREEN_COORDINATE, MAX_VERTICES, MAX_VIEWPORT};
use crate::light::FieldError;
use crate::number::Short;

/// Why a scene is not valid. The messages name the polygon and the field; [`SceneError::path_in`]
/// finds the field in the file, for its line and column.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SceneError {
    /// The viewport's width or height is 0 or over [`MAX_VIEWPORT`] pixels.
    #[error("viewport.{field}: {value} is not between 1 and {MAX_VIEWPORT}")]
    Viewport {
        /// `width` or `height`.
        field: &'static str,
        /// The number of pixels given.
        value: u32,
    },
    /// A number is NaN or infinite.
    #[error("{field}: not a finite number")]
    NonFinite {
        /// The field as a message names it (a polygon by its id).
        field: String,
        /// The field as the file writes it (`polygons[2].vertices[1][0]`), for its line and column.
        path: String,
    },
    /// A coordinate's magnitude is over [`MAX_COORDINATE`].
    #[error("{field}: {} is beyond the coordinate limit of ±{}", Short(*value), Short(MAX_COORDINATE))]
    TooLarge {
        /// The field as a message names it (a polygon by its id).
        field: String,
        /// The field as the file writes it, for its line and column.
        path: String,
        /// The coordinate given.
        value: f64,
    },
    /// A vertex of a polygon that reaches the viewport lies beyond ±[`MAX_SCREEN_COORDINATE`]
    /// pixels on the screen.
    #[error(
        "{field}: {} is beyond the screen's limit of ±{} pixels (the rasteriser's fixed-point range){}",
        Short(*value),
        Short(MAX_SCREEN_COORDINATE),
        if path.is_none() { "; move the camera's near plane further out or the polygon away from the eye" } else { "" }
    )]
    OffScreenRange {
        /// The vertex's x or y as a message names it (a polygon by its id).
        field: String,
        /// Where the file writes the number; none when a camera's projection made it.
        path: Option<String>,
        /// Its screen x or y, pixels.
        value: f64,
    },
    /// The scene has no polygon.
    #[error("polygons: the scene has none")]
    NoPolygons,
    /// The polygons have more than [`MAX_VERTICES`] vertices in all.
    #[error("polygons: {count} vertices in all, over the limit of {MAX_VERTICES}")]
    TooManyVertices {
        /// The vertices of every polygon, counted.
        count: usize,
    },
    /// A polygon has fewer than three distinct vertices.
    #[error("polygon {id:?}: vertices: {distinct} distinct vertices, a polygon needs at least 3")]
    TooFewVertices {
        /// The polygon's id.
        id: String,
        /// How many different points its vertices are.
        distinct: usize,
    },
    /// A polygon's vertices all lie on one line.
    #[error("polygon {id:?}: vertices: all collinear (the polygon has no area)")]
    Collinear {
        /// The polygon's id.
        id: String,
    },
    /// Two edges of a polygon that are not neighbours meet: it is not simple.
    #[error(
        "polygon {id:?}: vertices: self-intersecting (the edge from vertex {first} meets the edge from vertex {second})"
    )]
    SelfIntersecting {
        /// The polygon's id.
        id: String,
        /// The vertex (from 0) where the first edge starts.
        first: usize,
        /// The vertex where the second edge starts.
        second: usize,
    },
    /// A polygon's Newell area is zero though its vertices are not collinear (a bow-tie).
    #[error(
        "polygon {id:?}: vertices: the signed areas of its parts cancel (zero area, though the \
         vertices are not on one line): the outline crosses itself, as a bow-tie's does"
    )]
    AreasCancel {
        /// The polygon's id.
        id: String,
    },
    /// A vertex is further from the polygon's plane than the [`PLANARITY_TOLERANCE`](crate::scene::PLANARITY_TOLERANCE) allows.
    #[error(
        "polygon {id:?}: vertices: not planar (vertex {vertex} is {} from the plane, tolerance {})",
        Short(*distance),
        Short(*tolerance)
    )]
    NonPlanar {
        /// The polygon's id.
        id: String,
        /// The first vertex (from 0) off the plane by more than the tolerance.
        vertex: usize,
        /// Its distance from the plane, in the scene's units.
        distance: f64,
        /// The largest distance allowed: the tolerance times its bounding-box diagonal (at least 1).
        tolerance: f64,
    },
    /// Two polygons have the same id.
    #[error("polygon {id:?}: id: used by an earlier polygon")]
    DuplicateId {
        /// The id used twice.
        id: String,
    },
    /// A polygon's id is the empty string.
    #[error("polygon {id:?}: id: empty")]
    EmptyId {
        /// The id (empty).
        id: String,
    },
    /// Per-vertex colours or normals do not number one per vertex.
    #[error("polygon {id:?}: {field}: {got} given, one per vertex ({want}) expected")]
    Count {
        /// The polygon's id.
        id: String,
        /// `colours` or `normals`.
        field: &'static str,
        /// How many are given.
        got: usize,
        /// The polygon's number of vertices.
        want: usize,
    },
    /// A polygon gives both one colour and per-vertex colours.
    #[error("polygon {id:?}: colour and colours: give one of them, not both")]
    TwoColours {
        /// The polygon's id.
        id: String,
    },
    /// A colour component (or the background's) is outside 0..1.
    #[error("{field}: {} is outside [0, 1]", Short(*value))]
    ColourRange {
        /// The component as a message names it (a polygon by its id).
        field: String,
        /// The component as the file writes it, for its line and column.
        path: String,
        /// The component given.
        value: f64,
    },
    /// A vertex normal given by the file has zero length.
    #[error("polygon {id:?}: normals[{index}]: zero length")]
    ZeroNormal {
        /// The polygon's id.
        id: String,
        /// The vertex (from 0) whose normal is zero.
        index: usize,
    },
    /// A material coefficient is negative.
    #[error("polygon {id:?}: material.{field}: {} is negative", Short(*value))]
    NegativeMaterial {
        /// The polygon's id.
        id: String,
        /// `ka`, `kd`, `ks` or `n`.
        field: &'static str,
        /// The coefficient given.
        value: f64,
    },
    /// The vector towards the viewer has zero length.
    #[error("viewer: zero length")]
    ZeroViewer,
    /// The camera cannot project (an eye at its look-at point, an up along the view, a field
    /// of view or near plane out of range).
    #[error("camera.{field}: {message}")]
    Camera {
        /// The camera's field at fault.
        field: &'static str,
        /// What is wrong with it.
        message: String,
    },
    /// A light no model can use (`lights[2].direction: is the zero vector ...`).
    #[error(transparent)]
    Light(FieldError),
    /// The lights add up to more than [`MAX_LIGHT_POINTS`] point sources.
    #[error(
        "lights: {count} point sources in all (a distributed light counts its samples), over the limit of {MAX_LIGHT_POINTS}"
    )]
    TooManyLightPoints {
        /// The point sources counted, a distributed light's samples each.
        count: u64,
    },
}

impl SceneError {
    /// Where the error is in the scene file, as a path ([`crate::ron_io::keys`]), when the
    /// file can write it: a polygon named by its id is found in `spec` by its index.
    pub fn path_in(&self, spec: &SceneSpec) -> Option<String> {
        let polygon = |id: &str, nth: usize, tail: &str| {
            let i = spec.polygons.iter().enumerate().filter(|(_, p)| p.id == id).nth(nth)?.0;
            Some(format!("polygons[{i}].{tail}"))
        };
        match self {
            SceneError::Viewport { field, .. } => Some(format!("viewport.{field}")),
            SceneError::NonFinite { path, .. }
            | SceneError::TooLarge { path, .. }
            | SceneError::ColourRange { path, .. } => Some(path.clone()),
            SceneError::OffScreenRange { path, .. } => path.clone(),
            SceneError::NoPolygons | SceneError::TooManyVertices { .. } => Some("polygons".to_owned()),
            SceneError::TooFewVertices { id, .. }
            | SceneError::Collinear { id }
            | SceneError::AreasCancel { id } => polygon(id, 0, "vertices"),
            SceneError::NonPlanar { id, vertex, .. } => polygon(id, 0, &format!("vertices[{vertex}]")),
            SceneError::SelfIntersecting { id, first, .. } => polygon(id, 0, &format!("vertices[{first}]")),
            SceneError::DuplicateId { id } => polygon(id, 1, "id"),
            SceneError::EmptyId { id } => Some(format!("polygons[{}].id", id.trim_start_matches('#'))),
            SceneError::Count { id, field, .. } => polygon(id, 0, field),
            SceneError::TwoColours { id } => polygon(id, 0, "colours"),
            SceneError::ZeroNormal { id, index } => polygon(id, 0, &format!("normals[{index}]")),
            SceneError::NegativeMaterial { id, field, .. } => polygon(id, 0, &format!("material.{field}")),
            SceneError::ZeroViewer => Some("viewer".to_owned()),
            SceneError::Camera { field, .. } => Some(format!("camera.{field}")),
            SceneError::Light(e) => Some(e.field.clone()),
            SceneError::TooManyLightPoints { .. } => Some("lights".to_owned()),
        }
    }
}
