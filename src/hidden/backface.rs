//! Back-face detection and removal (notes, Back face Detection & Removal; Hearn & Baker,
//! *Computer Graphics*, §13-2).
//!
//! A polygon has a light side and a dark side; the light side is the one seen drawn
//! counter-clockwise, and solids are built with only light sides open to the air. Its normal
//! N = (A, B, C) by the counter-clockwise rule (Newell's method, `geom::Plane::newell`) points out
//! of the light side, and with V the unit vector towards the viewer the polygon is a **front
//! face when N·V > 0** and a back face (removed) otherwise; N·V = 0, a polygon seen edge-on,
//! is removed too (it covers no area).
//!
//! Three forms of the same test ([`BackFaceForm`]):
//! - **Eye**: world space with a perspective camera, V from the polygon to the eye position;
//! - **Direction**: a parallel view, V fixed (an orthographic camera's −forward, or a
//!   screen-space scene's `viewer` when it is not along z);
//! - **Projected**: in projection coordinates with the view along z, V = (0, 0, Vz) and
//!   N·V = Vz·C: only the sign of C counts. With the default screen-space viewer V = (0, 0, −1)
//!   (`NearIsSmall`), a front face has C < 0: the screen frame is right-handed with y down,
//!   so a triangle seen counter-clockwise on screen has its normal towards −z. With the viewer
//!   at +z (V = (0, 0, 1), as for `NearIsLarge`) the notes' sentence holds literally: "if the z
//!   component is positive then the polygon faces towards the viewer".
//!
//! Limits: the test removes faces, it does not solve hiding: a front face can still be hidden
//! by another object or another part of a concave one (the z-buffer does that). A polygon
//! whose normal cannot be found (no area) counts as a back face (N·V = 0).

use glam::DVec3;

use crate::geom::{Plane, centroid};
use crate::scene::{Projection, Scene};
use crate::trace::{BackFaceForm, BackFaceStep, Facing, Step, Tracer};

/// The unit normal of a polygon by the counter-clockwise rule, or zero if it has no area.
fn unit_normal(vertices: &[DVec3]) -> DVec3 {
    Plane::newell(vertices).map_or(DVec3::ZERO, |p| p.normal)
}

/// The test N·V > 0 with the given unit normal and unit view vector.
pub fn test<T: Tracer>(polygon: usize, form: BackFaceForm, normal: DVec3, view: DVec3, t: &mut T) -> Facing {
    let dot = normal.dot(view);
    let verdict = if dot > 0.0 { Facing::Front } else { Facing::Back };
    t.emit(|| {
        Step::BackFace(BackFaceStep::Test {
            polygon,
            form,
            normal: normal.to_array(),
            view: view.to_array(),
            dot,
            verdict,
        })
    });
    verdict
}

/// World space with an eye position: V = (eye − P)/|eye − P| for P the polygon's vertex
/// average. An eye on the polygon's plane gives N·V = 0: a back face.
pub fn test_eye<T: Tracer>(polygon: usize, world: &[DVec3], eye: DVec3, t: &mut T) -> Facing {
    let view = (eye - centroid(world)).try_normalize().unwrap_or(DVec3::ZERO);
    test(polygon, BackFaceForm::Eye, unit_normal(world), view, t)
}

/// Projection coordinates, viewing along z: V = (0, 0, vz), N·V = vz·C.
pub fn test_projected<T: Tracer>(polygon: usize, plane: &Plane, vz: f64, t: &mut T) -> Facing {
    let view = DVec3::new(0.0, 0.0, vz.signum());
    test(polygon, BackFaceForm::Projected, plane.normal, view, t)
}

/// Tests one polygon of a scene in the form the scene calls for: with a perspective camera
/// the eye form (world space), with an orthographic one the direction form (world space,
/// V = −forward); without a camera the projected form when the scene's `viewer` is along z,
/// else the direction form with the viewer.
pub(crate) fn facing<T: Tracer>(scene: &Scene, polygon: usize, t: &mut T) -> Facing {
    let p = &scene.polygons[polygon];
    match &scene.camera {
        Some(cam) => match cam.projection {
            Projection::Perspective { .. } => test_eye(polygon, &p.world, cam.eye, t),
            Projection::Orthographic { .. } => {
                let view = (cam.eye - cam.look_at).try_normalize().unwrap_or(DVec3::ZERO);
                test(polygon, BackFaceForm::Direction, unit_normal(&p.world), view, t)
            }
        },
        None if scene.viewer.x == 0.0 && scene.viewer.y == 0.0 => {
            test_projected(polygon, &p.plane, scene.viewer.z, t)
        }
        None => test(polygon, BackFaceForm::Direction, p.plane.normal, scene.viewer, t),
    }
}

/// Which polygons of the scene are front faces, in scene order (one traced test each).
pub fn front_faces<T: Tracer>(scene: &Scene, t: &mut T) -> Vec<bool> {
    (0..scene.polygons.len()).map(|i| facing(scene, i, t) == Facing::Front).collect()
}
