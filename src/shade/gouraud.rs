//! Gouraud shading: intensity interpolation (notes, Gouraud shading; Gouraud, "Continuous
//! shading of curved surfaces", IEEE Trans. Computers 1971).
//!
//! 1. the unit normal at each vertex, by averaging ([`super::vertex_normal`], or as the scene
//!    gives it);
//! 2. the illumination model at each vertex: **VertexIntensity**;
//! 3. the vertex intensities interpolated linearly down each **Edge** and along each **Span**,
//!    incrementally ([`super::interpolate`]): gradient = (B_s − A_s)/(B_x − A_x), first
//!    pixel C_s = A_s + (x_c − A_x)·gradient at the first pixel centre x_c (the notes' integer
//!    form is C_s = A_s + (1 − frac(A_x))·gradient; see [`super::interpolate`] for how the two
//!    relate), then shade += gradient per **Pixel**.
//!
//! Intensities match along a shared edge, so there is no step between polygons — but the
//! derivative still jumps there (Mach bands), and a highlight that falls inside a polygon, away
//! from its vertices, is missed entirely: both are measured in [`crate::lab::shade_accuracy`].
//!
//! Rejected: interpolating the colour and lighting it afterwards — that is neither Gouraud nor
//! Phong, and it breaks the specular term's independence of colour.

use glam::DVec3;

use super::interpolate::PolygonWalk;
use super::stage::ShadePolygon;
use crate::light::Lights;
use crate::trace::{ShadeStep, Step, Tracer};

/// Step 2: the model at every vertex; the walk over the polygon (step 3) starts from them.
pub fn gouraud<T: Tracer>(polygon: &ShadePolygon<'_>, lights: &Lights, t: &mut T) -> PolygonWalk<DVec3> {
    let vertices: Vec<(f64, DVec3)> = (0..polygon.vertices.len())
        .map(|i| {
            let (p, n) = (polygon.vertices[i], polygon.normals[i]);
            let intensity = polygon.model(lights, p, n, polygon.colours[i], t);
            t.emit(|| {
                Step::Shade(ShadeStep::VertexIntensity {
                    polygon: polygon.index,
                    vertex: i,
                    normal: n.to_array(),
                    intensity: intensity.to_array(),
                })
            });
            (p.y, intensity)
        })
        .collect();
    PolygonWalk::new(polygon.index, vertices)
}
