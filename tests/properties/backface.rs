//! Back faces: a closed convex solid seen from outside keeps exactly its front faces, and the
//! eye form in world space agrees with the projected form (the sign of C) after the camera.

use chiaro::hidden::backface::{test_eye, test_projected};
use chiaro::scene::{Camera, PolygonSpec, Projection, Scene, SceneSpec, Viewport, default_viewer};
use chiaro::trace::{Facing, NoTrace};
use glam::DVec3;
use proptest::prelude::*;

use crate::{config, rejected};

/// The faces of the cube [−1, 1]³, counter-clockwise seen from outside, with their outward axes.
fn cube() -> Vec<(Vec<DVec3>, DVec3)> {
    let faces: [([[f64; 3]; 4], [f64; 3]); 6] = [
        ([[1., -1., -1.], [1., 1., -1.], [1., 1., 1.], [1., -1., 1.]], [1., 0., 0.]),
        ([[-1., -1., -1.], [-1., -1., 1.], [-1., 1., 1.], [-1., 1., -1.]], [-1., 0., 0.]),
        ([[-1., 1., -1.], [-1., 1., 1.], [1., 1., 1.], [1., 1., -1.]], [0., 1., 0.]),
        ([[-1., -1., -1.], [1., -1., -1.], [1., -1., 1.], [-1., -1., 1.]], [0., -1., 0.]),
        ([[-1., -1., 1.], [1., -1., 1.], [1., 1., 1.], [-1., 1., 1.]], [0., 0., 1.]),
        ([[-1., -1., -1.], [-1., 1., -1.], [1., 1., -1.], [1., -1., -1.]], [0., 0., -1.]),
    ];
    faces
        .iter()
        .map(|(f, n)| (f.iter().map(|&p| DVec3::from_array(p)).collect(), DVec3::from_array(*n)))
        .collect()
}

proptest! {
    #![proptest_config(config(64))]

    #[test]
    fn a_cube_seen_from_outside_keeps_exactly_the_faces_towards_the_eye(
        (ex, ey, ez) in (-8.0f64..8.0, -8.0f64..8.0, -8.0f64..8.0),
    ) {
        let eye = DVec3::new(ex, ey, ez);
        prop_assume!(eye.abs().max_element() > 1.5);
        let faces = cube();
        let mut front = 0;
        for (i, (f, axis)) in faces.iter().enumerate() {
            // The face looks at the eye when the eye is beyond its plane: axis·eye > 1.
            let beyond = axis.dot(eye) > 1.0;
            let verdict = test_eye(i, f, eye, &mut NoTrace);
            prop_assert_eq!(verdict == Facing::Front, beyond, "face {}", i);
            front += usize::from(beyond);
        }
        prop_assert!((1..=3).contains(&front));

        // Through a perspective camera at that eye, the projected form (sign of C) agrees.
        let spec = SceneSpec {
            viewport: Viewport { width: 64, height: 64 },
            background: DVec3::ZERO,
            depth: Default::default(),
            viewer: Some(default_viewer()),
            lights: Vec::new(),
            camera: Some(Camera {
                eye,
                look_at: DVec3::ZERO,
                up: if ex.abs() + ez.abs() < 1e-3 { DVec3::X } else { DVec3::Y },
                projection: Projection::Perspective { fov_y: 90.0, near: 0.01, far: 100.0 },
            }),
            polygons: faces
                .iter()
                .enumerate()
                .map(|(i, (f, _))| PolygonSpec {
                    id: format!("f{i}"),
                    colour: None,
                    colours: None,
                    vertices: f.clone(),
                    normals: None,
                    material: None,
                })
                .collect(),
        };
        let scene = Scene::from_spec(&spec).map_err(|_| rejected())?;
        // Only faces wholly in front of the near plane keep their index; compare those by id.
        for p in &scene.polygons {
            let i: usize = p.id[1..].parse().unwrap();
            if p.world.len() != 4 || p.world != faces[i].0 {
                continue;
            }
            let eye_form = test_eye(i, &p.world, eye, &mut NoTrace);
            let projected = test_projected(i, &p.plane, scene.viewer.z, &mut NoTrace);
            // Edge-on faces (|N·V| tiny) may go either way after projection's rounding.
            let dot = faces[i].1.dot((eye - faces[i].1).normalize());
            if dot.abs() > 1e-9 {
                prop_assert_eq!(eye_form, projected, "face {}", i);
            }
        }
    }
}
