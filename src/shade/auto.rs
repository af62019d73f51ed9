//! The automatic shading choice within a tolerance E: per polygon, the cheapest shading method that is exact, or
//! within E of Phong shading (issue 9, "model no more than a scene needs"; the notes,
//! Gouraud shading and Phong Shading: Phong is the reference, Gouraud misses highlights
//! inside a polygon, flat is exact for a plane under a light at infinity seen from infinity).
//!
//! The checks, per polygon in scene order, and their trace steps (`Scene(ShadingCheck)`,
//! then `Scene(ShadingChose)`):
//! 1. **Flat exact** (`FlatExact`): the polygon's vertex colours are equal and, when the
//!    scene is lit, its vertex normals are the plane's normal (a planar face, not a curved
//!    surface's facet), every light is directional (or ambient), and its material has no
//!    specular term (ks = 0). The viewer is always at infinity here (the scene gives a
//!    direction towards it). Then every input of the model is the same at every pixel, and
//!    flat's one intensity is Phong's at each pixel (up to rounding, ~1e-16). Unlit, only the
//!    colours count (the model is the identity). → Flat.
//! 2. **Gouraud within E** (`GouraudWithin`): unlit, Gouraud equals Phong (both interpolate
//!    the colours linearly, with no lighting pass) → Gouraud without measuring. Lit, Gouraud
//!    and Phong are **rendered over every pixel of the polygon** (its raster spans in the
//!    viewport, untraced) and compared channel by channel, unclamped; the first pixel beyond
//!    E stops the walk. Within E everywhere → Gouraud; otherwise → Phong.
//!
//! A polygon that is culled (`cull_back_faces`) or edge-on covers no pixel and is flat
//! (`NoPixels`). The trace gives the reason of each check: which condition failed (a
//! non-directional light, a specular term, a curved normal, the colours), and the measured
//! largest difference or the first pixel beyond E.
//!
//! **Why render both and compare** (and not evaluate at the vertices and a few sample
//! points): the renderer shades exactly these pixels with exactly these walks (the same spans,
//! the same incremental steps), so the guarantee is exact — auto's image is within E of
//! Phong's at every pixel, on any scene, which the property test checks. Samples would miss
//! a highlight that falls between them, precisely Gouraud's known failure. The price: the
//! analysis costs about one Phong pass over the polygons (plus one Gouraud pass), paid once
//! per scene and timed apart from the render (its own time in a render's statistics); a
//! polygon stops at its first pixel beyond E, and flat and unlit polygons are not rendered.
//!
//! Rejected: a bound on |Phong − Gouraud| from the spread of the normals (cheap, but the
//! specular exponent makes any bound so loose that it would choose Phong nearly always).

use std::ops::ControlFlow;

use super::Method;
use super::prepare::Shading;
use super::stage::{PolygonShader, shade_pixels};
use crate::hidden::drawn::{Drawn, DrawnPolygon};
use crate::light::{FieldError, Overflow, Source};
use crate::scene::Scene;
use crate::trace::{NoTrace, SceneStep, ShadingCheck, ShadingReason, Step, Tracer};

/// The default tolerance of the automatic shading choice: one 8-bit level.
pub const DEFAULT_TOLERANCE: f64 = 1.0 / 255.0;

/// A vertex normal within this distance of the plane's normal counts as planar.
pub(crate) const PLANAR_NORMAL: f64 = 1e-12;

/// Why the automatic shading choice could not prepare a scene.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AutoShadingError {
    /// The tolerance is negative or not finite.
    #[error("tolerance: must be a finite number >= 0, not {0}")]
    Tolerance(f64),
    /// A light, a material or a normal of the scene (the error names the field).
    #[error(transparent)]
    Field(#[from] FieldError),
}

/// The method chosen for one polygon, and the reason of the check that decided.
#[derive(Debug, Clone, PartialEq)]
pub struct Choice {
    /// The method.
    pub method: Method,
    /// The reason of the last check that ran.
    pub reason: ShadingReason,
}

/// Prepares `scene` for shading with a method per polygon chosen as the module docs say
/// (traced: the checks and the choice of each polygon), and the choices. `tolerance` must be
/// finite and >= 0 ([`AutoShadingError::Tolerance`] otherwise).
///
/// # Errors
///
/// [`AutoShadingError::Tolerance`] when `tolerance` is negative or not finite;
/// [`AutoShadingError::Field`] for a light or material refused, as by [`Shading::new`].
pub fn choose_methods<T: Tracer>(
    scene: &Scene,
    overflow: Overflow,
    tolerance: f64,
    cull_back_faces: bool,
    t: &mut T,
) -> Result<(Shading, Vec<Choice>), AutoShadingError> {
    if !(tolerance.is_finite() && tolerance >= 0.0) {
        return Err(AutoShadingError::Tolerance(tolerance));
    }
    // Phong's preparation: the vertex normals Gouraud and Phong use (none averaged unlit).
    let shading = Shading::new(scene, Method::Phong, overflow, t)?;
    let mut choices = Vec::with_capacity(scene.polygons.len());
    let drawn = Drawn::new(scene, cull_back_faces, &mut NoTrace);
    for i in 0..scene.polygons.len() {
        let polygon = drawn.get(i);
        let (flat, reason) = match polygon {
            None => (true, ShadingReason::NoPixels),
            Some(_) => flat_exact(scene, &shading, i),
        };
        check(t, i, ShadingCheck::FlatExact, flat, &reason);
        let choice = if flat {
            Choice { method: Method::Flat, reason }
        } else {
            let (within, reason) = match polygon {
                Some(polygon) if !shading.lights.is_empty() => {
                    gouraud_within(scene, &shading, polygon, tolerance)
                }
                _ => (true, ShadingReason::Unlit),
            };
            check(t, i, ShadingCheck::GouraudWithin, within, &reason);
            Choice { method: if within { Method::Gouraud } else { Method::Phong }, reason }
        };
        let method = choice.method;
        t.emit(|| Step::Scene(SceneStep::ShadingChose { polygon: i, method }));
        choices.push(choice);
    }
    let methods = choices.iter().map(|c| c.method).collect();
    Ok((shading.with_methods(methods), choices))
}

fn check<T: Tracer>(t: &mut T, polygon: usize, check: ShadingCheck, passed: bool, reason: &ShadingReason) {
    t.emit(|| Step::Scene(SceneStep::ShadingCheck { polygon, check, passed, reason: reason.clone() }));
}

/// Check 1 (see the module docs).
fn flat_exact(scene: &Scene, shading: &Shading, i: usize) -> (bool, ShadingReason) {
    let p = shading.polygon(scene, i);
    if p.colours.iter().any(|c| *c != p.colours[0]) {
        return (false, ShadingReason::VertexColours);
    }
    if shading.lights.is_empty() {
        return (true, ShadingReason::Unlit);
    }
    if let Some((light, _)) =
        shading.lights.sources.iter().find(|(_, s)| !matches!(s, Source::Directional { .. }))
    {
        return (false, ShadingReason::NotDirectional { light: *light });
    }
    if p.material.ks > 0.0 {
        return (false, ShadingReason::Specular { ks: p.material.ks });
    }
    for (vertex, n) in p.normals.iter().enumerate() {
        if (*n - p.plane_normal).length() > PLANAR_NORMAL {
            let degrees = n.dot(p.plane_normal).clamp(-1.0, 1.0).acos().to_degrees();
            return (false, ShadingReason::CurvedNormal { vertex, degrees });
        }
    }
    (true, ShadingReason::Exact)
}

/// Check 2, lit: Gouraud against Phong at every pixel of a drawn polygon, both walked over the
/// same pixels ([`shade_pixels`]) until the first beyond the tolerance.
fn gouraud_within(
    scene: &Scene,
    shading: &Shading,
    polygon: &DrawnPolygon<'_>,
    tolerance: f64,
) -> (bool, ShadingReason) {
    let p = shading.polygon(scene, polygon.index);
    let lights = &shading.lights;
    let gouraud = PolygonShader::new(Method::Gouraud, &p, lights, &mut NoTrace);
    let phong = PolygonShader::new(Method::Phong, &p, lights, &mut NoTrace);
    let (mut max_error, mut pixels, mut beyond) = (0.0_f64, 0_u64, None);
    let (w, h) = (scene.viewport.width, scene.viewport.height);
    let _ = shade_pixels(&mut [gouraud, phong], polygon.outline(), w, h, &mut NoTrace, |x, y, [g, f]| {
        let error = (g - f).abs().max_element();
        pixels += 1;
        if error > tolerance {
            beyond = Some(ShadingReason::Beyond { x, y, error });
            return ControlFlow::Break(());
        }
        max_error = max_error.max(error);
        ControlFlow::Continue(())
    });
    match beyond {
        Some(reason) => (false, reason),
        None => (true, ShadingReason::Within { max_error, pixels }),
    }
}
