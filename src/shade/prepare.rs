//! A scene made ready for shading: its lights validated, and every polygon's unit normals —
//! the scene's own (normalised; the trace says so) or, where it gives none, the notes' N_V
//! averaged over the polygons that share each vertex.
//!
//! Orientation: a polygon is lit on the side its normal points to. Without normals that is
//! its plane's normal by the right-hand rule (geom's Newell normal; the notes' counter-clockwise
//! light side), the same for the three methods, so they agree on a flat polygon.
//!
//! The engine runs only the stages a scene needs: with no lights there is no lighting pass
//! (each polygon shows its colours), and vertex normals are averaged only for Gouraud and Phong.

use glam::DVec3;

use super::Method;
use super::stage::ShadePolygon;
use super::vertex_normal::{Mesh, vertex_normals};
use crate::light::{FieldError, Lights, Material, Overflow, unit};
use crate::scene::Scene;
use crate::trace::Tracer;

/// What shading needs of a scene, prepared once.
#[derive(Debug, Clone, PartialEq)]
pub struct Shading {
    /// The method (of every polygon, unless [`with_methods`](Self::with_methods) chose one
    /// per polygon).
    pub method: Method,
    /// A method per polygon (the automatic shading choice, [`super::auto`]).
    per_polygon: Option<Vec<Method>>,
    /// The validated lights, with the viewer and the overflow rule.
    pub lights: Lights,
    polygons: Vec<LitPolygon>,
}

#[derive(Debug, Clone, PartialEq)]
struct LitPolygon {
    normals: Vec<DVec3>,
    material: Material,
}

impl Shading {
    /// Validates the lights (errors name `lights[i].field`) and the materials
    /// (`polygons[i].material.field`), and finds every polygon's unit vertex normals.
    ///
    /// # Errors
    ///
    /// [`FieldError`] naming `lights[i].field` or `polygons[i].material.field` for a light or material
    /// refused.
    pub fn new<T: Tracer>(
        scene: &Scene,
        method: Method,
        overflow: Overflow,
        t: &mut T,
    ) -> Result<Self, FieldError> {
        let lights = Lights::new(&scene.lights, scene.viewer, overflow, t)?;
        // Unlit, normals are never used (no lighting pass): none are averaged.
        let averaged = if method != Method::Flat
            && !lights.is_empty()
            && scene.polygons.iter().any(|p| p.normals.is_none())
        {
            let mesh = Mesh::join(scene.polygons.iter().map(|p| &p.vertices[..]));
            let faces: Vec<DVec3> = scene.polygons.iter().map(|p| p.plane.normal).collect();
            let at = vertex_normals(&mesh, &faces, t);
            Some((mesh, at))
        } else {
            None
        };
        let mut polygons = Vec::with_capacity(scene.polygons.len());
        for (i, p) in scene.polygons.iter().enumerate() {
            let material = p.material.unwrap_or_default();
            material.validate().map_err(|e| e.within(&format!("polygons[{i}].material")))?;
            let normals = match (&p.normals, &averaged) {
                (Some(given), _) => given
                    .iter()
                    .enumerate()
                    .map(|(k, &n)| unit(&format!("polygons[{i}].normals[{k}]"), n, t))
                    .collect::<Result<Vec<_>, _>>()?,
                (None, Some((mesh, at))) => {
                    mesh.faces[i].iter().map(|&v| at[v].unwrap_or(p.plane.normal)).collect()
                }
                (None, None) => vec![p.plane.normal; p.vertices.len()],
            };
            polygons.push(LitPolygon { normals, material });
        }
        Ok(Shading { method, lights, polygons, per_polygon: None })
    }

    /// The same preparation with a method per polygon (`methods[i]` for polygon `i`; a polygon
    /// past the end keeps [`method`](Self::method)). Prepare with Gouraud or Phong if any
    /// polygon is to be shaded so: flat preparation averages no vertex normals.
    pub fn with_methods(mut self, methods: Vec<Method>) -> Self {
        self.per_polygon = Some(methods);
        self
    }

    /// The method of polygon `i`.
    pub(crate) fn method_of(&self, i: usize) -> Method {
        self.per_polygon.as_ref().and_then(|m| m.get(i).copied()).unwrap_or(self.method)
    }

    /// Polygon `i` of `scene` (the scene this was prepared from) as the stage takes it.
    pub fn polygon<'a>(&'a self, scene: &'a Scene, i: usize) -> ShadePolygon<'a> {
        let (p, prepared) = (&scene.polygons[i], &self.polygons[i]);
        ShadePolygon {
            index: i,
            vertices: &p.vertices,
            normals: &prepared.normals,
            plane_normal: p.plane.normal,
            colours: &p.colours,
            material: &prepared.material,
        }
    }
}
