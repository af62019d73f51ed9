//! Projecting a world-space scene (y up) through a camera to the screen space every algorithm
//! works in (x right, y down, z depth with the near side smaller).
//!
//! The map is orientation-preserving (right, −up, forward is a right-handed frame, and the
//! perspective divide by a positive distance keeps the sign of the Jacobian), so a face drawn
//! counter-clockwise from outside keeps its outward Newell normal on the screen.

use glam::DVec3;

use super::SceneError;
use super::spec::{Camera, Projection};
use super::{Polygon, Scene};
use crate::geom::{Plane, split_by_plane};
use crate::light::source::unit_and_length;

/// The camera's frame: unit right, up and forward vectors.
struct Frame {
    eye: DVec3,
    right: DVec3,
    up: DVec3,
    forward: DVec3,
}

fn camera_error(field: &'static str, message: &str) -> SceneError {
    SceneError::Camera { field, message: message.to_owned() }
}

fn frame(cam: &Camera) -> Result<Frame, SceneError> {
    // Scaled to unit length by the largest component, so that an eye and a look-at 1e-320
    // apart are a direction, not "equal".
    let unit = |v: DVec3| unit_and_length(v).map(|(u, _)| u);
    let forward = unit(cam.look_at - cam.eye).ok_or_else(|| camera_error("look_at", "equal to eye"))?;
    let up = unit(cam.up).ok_or_else(|| camera_error("up", "zero length"))?;
    let right =
        unit(forward.cross(up)).ok_or_else(|| camera_error("up", "parallel to the view direction"))?;
    Ok(Frame { eye: cam.eye, right, up: right.cross(forward), forward })
}

/// Projects every polygon of `scene` through `cam`, in place: `world` keeps the scene's
/// coordinates, `vertices` become screen space and `plane` is recomputed. With a perspective
/// camera, polygons are clipped at the near plane; a polygon entirely behind it is dropped.
///
/// # Errors
///
/// [`SceneError::Camera`] naming the camera's field when it cannot project: the eye at the
/// look-at point, an up of zero length or along the view, an orthographic height not above 0,
/// a field of view outside (0, 180), a near plane not above 0 or a far plane not beyond it.
pub(crate) fn project(scene: &mut Scene, cam: &Camera) -> Result<(), SceneError> {
    let f = frame(cam)?;
    let (w, h) = (f64::from(scene.viewport.width), f64::from(scene.viewport.height));
    let to_screen: Box<dyn Fn(DVec3) -> DVec3> = match cam.projection {
        Projection::Orthographic { height } => {
            if height <= 0.0 {
                return Err(camera_error("projection.height", "must be positive"));
            }
            let scale = h / height;
            Box::new(move |p: DVec3| {
                let q = p - f.eye;
                DVec3::new(w / 2.0 + q.dot(f.right) * scale, h / 2.0 - q.dot(f.up) * scale, q.dot(f.forward))
            })
        }
        Projection::Perspective { fov_y, near, far } => {
            if !(fov_y > 0.0 && fov_y < 180.0) {
                return Err(camera_error("projection.fov_y", "must be between 0 and 180 degrees"));
            }
            if near <= 0.0 {
                return Err(camera_error("projection.near", "must be positive"));
            }
            if far <= near {
                return Err(camera_error("projection.far", "must be greater than near"));
            }
            let scale = (h / 2.0) / (fov_y.to_radians() / 2.0).tan();
            Box::new(move |p: DVec3| {
                let q = p - f.eye;
                let d = q.dot(f.forward);
                DVec3::new(
                    w / 2.0 + q.dot(f.right) / d * scale,
                    h / 2.0 - q.dot(f.up) / d * scale,
                    far / (far - near) * (1.0 - near / d),
                )
            })
        }
    };
    let near_plane = match cam.projection {
        Projection::Perspective { near, .. } => Plane::from_point_normal(f.eye + f.forward * near, f.forward),
        Projection::Orthographic { .. } => None,
    };
    let mut projected = Vec::with_capacity(scene.polygons.len());
    for polygon in scene.polygons.drain(..) {
        let Some(clipped) = clip_to(polygon, near_plane.as_ref()) else { continue };
        let mut vertices: Vec<DVec3> = clipped.world.iter().map(|&p| to_screen(p)).collect();
        let Some(plane) = super::validate::onto_plane(&mut vertices).or_else(|| Plane::newell(&vertices))
        else {
            continue;
        };
        projected.push(Polygon { vertices, plane, ..clipped });
    }
    scene.polygons = projected;
    scene.viewer = DVec3::new(0.0, 0.0, -1.0);
    Ok(())
}

/// Keeps the part of a polygon on the positive side of `plane` (all of it without a plane).
fn clip_to(polygon: Polygon, plane: Option<&Plane>) -> Option<Polygon> {
    let Some(plane) = plane else { return Some(polygon) };
    let split = split_by_plane(&polygon.world, plane, 0.0);
    match split.side {
        crate::geom::Side::Front | crate::geom::Side::Coplanar => Some(polygon),
        crate::geom::Side::Back => None,
        crate::geom::Side::Spanning => {
            let world: Vec<DVec3> = split.front.iter().map(|v| v.point(&polygon.world)).collect();
            let colours = split.front.iter().map(|v| v.point(&polygon.colours)).collect();
            let normals = polygon.normals.as_ref().map(|n| split.front.iter().map(|v| v.point(n)).collect());
            Some(Polygon { world: world.clone(), vertices: world, colours, normals, ..polygon })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{SceneSpec, Viewport};
    use super::*;

    #[test]
    fn orthographic_camera_looking_down_minus_z_maps_world_y_up_to_screen_y_down() {
        let text = "(viewport: (width: 100, height: 100),
            camera: (eye: (0.0, 0.0, 10.0), look_at: (0.0, 0.0, 0.0), projection: Orthographic(height: 10.0)),
            polygons: [(id: \"A\", vertices: [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)])])";
        let spec: SceneSpec = crate::ron_io::parse_ron(text, std::path::Path::new("t.ron")).unwrap();
        assert_eq!(spec.viewport, Viewport { width: 100, height: 100 });
        let scene = Scene::from_spec(&spec).unwrap();
        let v = &scene.polygons[0].vertices;
        assert_eq!(v[0], DVec3::new(50.0, 50.0, 10.0));
        assert_eq!(v[1], DVec3::new(60.0, 50.0, 10.0));
        assert_eq!(v[2], DVec3::new(50.0, 40.0, 10.0));
        // Counter-clockwise seen from the eye at +z: the outward normal faces the viewer.
        assert!(scene.polygons[0].plane.normal.z < 0.0);
    }
}
