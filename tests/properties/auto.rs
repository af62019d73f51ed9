//! `--method auto`: on random scenes (random polygons, random rotations of a cube, layers at
//! separate depths) auto's id buffer equals the z-buffer's, with and without back-face
//! removal; and the analysis takes the cheap methods where they apply.

use chiaro::hidden::auto;
use chiaro::hidden::zbuffer::{Options, OwnColour, fast, render};
use chiaro::render::{Method, Outputs, Path, Request};
use chiaro::scene::{DepthConvention, Scene, SceneSpec};
use chiaro::trace::{AutoMethod, NoTrace};
use glam::{DMat3, DVec3};
use proptest::prelude::*;

use crate::{config, rejected};

const W: u32 = 32;
const H: u32 = 24;

fn scene(polygons: &[Vec<DVec3>], depth: DepthConvention) -> Option<Scene> {
    Scene::from_spec(&SceneSpec::from_polygons(W, H, depth, polygons.iter().cloned())).ok()
}

/// Auto's method; asserts its ids and colours through the pipeline, on the reference path and
/// the fast one, equal the traced z-buffer's (whose ids equal the fast path's).
fn check(scene: &Scene, cull: bool) -> Result<AutoMethod, TestCaseError> {
    let options = Options { cull_back_faces: cull };
    let analysis = auto::analyse(scene, &options, &mut NoTrace);
    let reference = render(scene, &options, &mut OwnColour, &mut NoTrace);
    prop_assert_eq!(&reference.ids, &fast::render(scene, &options).ids);
    let outputs = Outputs { ids: true, colour: true, ..Outputs::default() };
    for path in [Path::Reference, Path::Fastest] {
        let request =
            Request { cull_back_faces: cull, outputs, path, ..Request::new(Method::Auto(&analysis)) };
        let answer = chiaro::render::render(scene, &request, &mut NoTrace);
        let got = (answer.ids.as_ref(), answer.colour.as_ref());
        prop_assert_eq!(
            got,
            (Some(&reference.ids), Some(&reference.colour)),
            "auto ({:?}, {:?})",
            analysis.method,
            path
        );
    }
    if analysis.method != AutoMethod::ZBuffer {
        let painted = auto::paint(scene, &analysis, &mut OwnColour, &mut NoTrace);
        prop_assert!(painted.depth.is_empty(), "no depth buffer when painting");
    }
    Ok(analysis.method)
}

fn point() -> impl Strategy<Value = DVec3> {
    (-6.0f64..38.0, -6.0f64..30.0, 0.0f64..10.0).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

/// A cube of half-size `s` at `c`, rotated by `r`, each face counter-clockwise seen from
/// outside (outward Newell normals).
fn cube(c: DVec3, s: f64, r: DMat3) -> Vec<Vec<DVec3>> {
    let corner = |x: f64, y: f64, z: f64| c + r * DVec3::new(x, y, z) * s;
    let f = |q: [[f64; 3]; 4]| q.iter().map(|p| corner(p[0], p[1], p[2])).collect::<Vec<_>>();
    vec![
        f([[1., -1., -1.], [1., 1., -1.], [1., 1., 1.], [1., -1., 1.]]),
        f([[-1., -1., -1.], [-1., -1., 1.], [-1., 1., 1.], [-1., 1., -1.]]),
        f([[-1., 1., -1.], [-1., 1., 1.], [1., 1., 1.], [1., 1., -1.]]),
        f([[-1., -1., -1.], [1., -1., -1.], [1., -1., 1.], [-1., -1., 1.]]),
        f([[-1., -1., 1.], [1., -1., 1.], [1., 1., 1.], [-1., 1., 1.]]),
        f([[-1., -1., -1.], [-1., 1., -1.], [1., 1., -1.], [1., -1., -1.]]),
    ]
}

proptest! {
    #![proptest_config(config(48))]

    #[test]
    fn auto_equals_the_zbuffer_on_random_polygons(
        polys in proptest::collection::vec(proptest::collection::vec(point(), 3), 1..7),
        cull in any::<bool>(),
        large in any::<bool>(),
    ) {
        let depth = if large { DepthConvention::NearIsLarge } else { DepthConvention::NearIsSmall };
        let s = scene(&polys, depth).ok_or_else(rejected)?;
        check(&s, cull)?;
    }

    #[test]
    fn a_rotated_cube_is_back_faces_alone_when_culled(
        (a, b, g) in (0.0f64..6.3, 0.0f64..6.3, 0.0f64..6.3),
        c in (10.0f64..22.0, 8.0f64..16.0),
        s in 2.0f64..7.0,
        large in any::<bool>(),
    ) {
        let r = DMat3::from_euler(glam::EulerRot::XYZ, a, b, g);
        let depth = if large { DepthConvention::NearIsLarge } else { DepthConvention::NearIsSmall };
        let s = scene(&cube(DVec3::new(c.0, c.1, 20.0), s, r), depth).expect("a cube is a valid scene");
        prop_assert_eq!(check(&s, true)?, AutoMethod::BackFaces);
        // Drawn with its back faces, the cube is not back faces alone.
        prop_assert_ne!(check(&s, false)?, AutoMethod::BackFaces);
    }

    #[test]
    fn layers_at_separate_depths_are_painted_without_a_depth_buffer(
        layers in proptest::collection::vec((proptest::collection::vec((-6.0f64..38.0, -6.0f64..30.0), 3), -0.05f64..0.05, -0.05f64..0.05), 1..6),
        order in any::<u64>(),
    ) {
        // Layer k at depth 10·((k + order) mod n + 1) (a rotation of the scene order), tilted by at most 0.05 per
        // pixel over at most 44 pixels: each stays within ±3.3 of its depth.
        let n = layers.len();
        let polys: Vec<Vec<DVec3>> = layers
            .iter()
            .enumerate()
            .map(|(k, (pts, ax, ay))| {
                let z0 = 10.0 * (((k as u64 + order % n as u64) % n as u64) as f64 + 1.0);
                pts.iter().map(|&(x, y)| DVec3::new(x, y, z0 + ax * (x - 16.0) + ay * (y - 12.0))).collect()
            })
            .collect();
        let s = scene(&polys, DepthConvention::NearIsSmall).ok_or_else(rejected)?;
        let method = check(&s, false)?;
        prop_assert_eq!(method, AutoMethod::Painter);
    }
}
