//! The default viewer follows the depth convention: a scene and its mirror image z' = c − z
//! under the other convention are the same picture. The mirror reverses each polygon's
//! vertex order (a reflection turns a counter-clockwise outline clockwise, so without it every
//! outward normal would turn inward) and mirrors normals and lights; then every method gives
//! the same ids, with back faces culled or not, and the same shaded colours (V in V·R).

use chiaro::hidden::auto;
use chiaro::hidden::zbuffer::{self, Options, OwnColour};
use chiaro::light::{Intensity, Light, Material, Overflow};
use chiaro::render;
use chiaro::scene::{DepthConvention, Scene, SceneSpec};
use chiaro::shade::{Method, Shading, StageShader};
use chiaro::trace::NoTrace;
use glam::DVec3;
use proptest::prelude::*;

use crate::config;
use crate::render::{rendered, rendered_culled};

const W: u32 = 24;
const H: u32 = 20;
/// The mirror's plane: z' = C − z.
const C: f64 = 60.0;

fn mirror(v: DVec3) -> DVec3 {
    DVec3::new(v.x, v.y, C - v.z)
}

/// A direction's mirror image.
fn flip(v: DVec3) -> DVec3 {
    DVec3::new(v.x, v.y, -v.z)
}

/// The mirror image of a scene: depths z' = C − z, each polygon's vertices (and its normals and
/// colours with them) in reverse order, lights mirrored, the other depth convention, and no
/// viewer given (so the default of each convention is the one tested).
fn mirrored(spec: &SceneSpec) -> SceneSpec {
    let mut m = spec.clone();
    m.depth = match spec.depth {
        DepthConvention::NearIsSmall => DepthConvention::NearIsLarge,
        DepthConvention::NearIsLarge => DepthConvention::NearIsSmall,
    };
    m.viewer = None;
    for p in &mut m.polygons {
        p.vertices = p.vertices.iter().rev().map(|&v| mirror(v)).collect();
        if let Some(n) = &mut p.normals {
            *n = n.iter().rev().map(|&v| flip(v)).collect();
        }
        if let Some(c) = &mut p.colours {
            c.reverse();
        }
    }
    for l in &mut m.lights {
        match l {
            Light::Directional { to_light, .. } => *to_light = flip(*to_light),
            Light::Point { position, .. } => *position = mirror(*position),
            _ => {}
        }
    }
    m
}

/// Layers of triangles at separate depths (so that every method gives one picture), wound
/// either way (so that culling removes some), and a tetrahedron (a closed solid, which
/// `--method auto` culls alone).
fn triangles() -> impl Strategy<Value = Vec<Vec<DVec3>>> {
    let layer = (proptest::collection::vec((-4.0f64..28.0, -4.0f64..24.0), 3), -0.05f64..0.05);
    proptest::collection::vec(layer, 1..5).prop_map(|ls| {
        ls.iter()
            .enumerate()
            .map(|(k, (pts, a))| {
                pts.iter().map(|&(x, y)| DVec3::new(x, y, 10.0 * (k as f64 + 1.0) + a * (x - 12.0))).collect()
            })
            .collect()
    })
}

fn tetrahedron() -> impl Strategy<Value = Vec<Vec<DVec3>>> {
    (4.0f64..20.0, 4.0f64..16.0, 3.0f64..8.0).prop_map(|(x, y, r)| {
        let c = DVec3::new(x, y, 30.0);
        let p = [
            c + DVec3::new(0.0, -r, -r),
            c + DVec3::new(-r, r, -r),
            c + DVec3::new(r, r, -r),
            c + DVec3::new(0.1, 0.2, r),
        ];
        [[0, 1, 2], [0, 1, 3], [1, 2, 3], [2, 0, 3]]
            .iter()
            .map(|&[a, b, d]| {
                let other = p[6 - a - b - d];
                let outward = (p[b] - p[a]).cross(p[d] - p[a]).dot(other - p[a]) < 0.0;
                if outward { vec![p[a], p[b], p[d]] } else { vec![p[a], p[d], p[b]] }
            })
            .collect()
    })
}

/// A lit NearIsSmall scene of the triangles: ambient, directional and point lights, a
/// specular material, vertex normals on some polygons.
fn lit(tris: Vec<Vec<DVec3>>, normals: bool, to_light: DVec3, point: DVec3) -> SceneSpec {
    let mut spec = SceneSpec::from_polygons(W, H, DepthConvention::NearIsSmall, tris);
    spec.viewer = None;
    spec.lights = vec![
        Light::Ambient { intensity: Intensity::Grey(0.1) },
        Light::Directional { to_light, intensity: Intensity::Grey(0.6) },
        Light::Point { position: point, intensity: Intensity::Grey(0.5) },
    ];
    for (i, p) in spec.polygons.iter_mut().enumerate() {
        p.material = Some(Material { ka: None, kd: 0.7, ks: 0.5, n: 8.0 });
        if normals && i % 2 == 0 {
            let n = chiaro::geom::newell_normal(&p.vertices);
            p.normals = Some(vec![n + DVec3::new(0.2, 0.0, 0.0), n, n + DVec3::new(0.0, 0.2, 0.0)]);
        }
    }
    spec
}

/// Every method's ids (and, shaded, colours) for one scene.
fn pictures(scene: &Scene, shading: Option<Method>) -> Vec<(String, Vec<u32>, Vec<DVec3>)> {
    let prepared =
        shading.map(|m| Shading::new(scene, m, Overflow::Clamp, &mut NoTrace).expect("valid lights"));
    let mut out = Vec::new();
    for cull in [false, true] {
        let options = Options { cull_back_faces: cull };
        let z = match &prepared {
            Some(s) => zbuffer::render(scene, &options, &mut StageShader::new(scene, s), &mut NoTrace),
            None => zbuffer::render(scene, &options, &mut OwnColour, &mut NoTrace),
        };
        let analysis = auto::analyse(scene, &options, &mut NoTrace);
        let (a, ac) = rendered_culled(scene, render::Method::Auto(&analysis), cull, prepared.as_ref());
        out.push((format!("zbuffer cull {cull}"), z.ids.clone(), z.colour.clone()));
        out.push((format!("auto cull {cull}"), a, ac));
    }
    let (p, pc) = rendered(scene, render::Method::Painter(Default::default()), prepared.as_ref());
    let (w, wc) = rendered(scene, render::Method::Warnock, prepared.as_ref());
    out.push(("painter".into(), p, pc));
    out.push(("warnock".into(), w, wc));
    out
}

fn same_pictures(spec: &SceneSpec) -> Result<(), TestCaseError> {
    let Ok(scene) = Scene::from_spec(spec) else { return Ok(()) };
    let mirror = Scene::from_spec(&mirrored(spec)).expect("the mirror of a valid scene is valid");
    for shading in [None, Some(Method::Flat), Some(Method::Gouraud), Some(Method::Phong)] {
        for ((name, ids, colours), (_, mirror_ids, mirror_colours)) in
            pictures(&scene, shading).into_iter().zip(pictures(&mirror, shading))
        {
            prop_assert_eq!(&ids, &mirror_ids, "{} {:?}: ids", name, shading);
            if shading.is_some() {
                for (i, (a, b)) in colours.iter().zip(&mirror_colours).enumerate() {
                    prop_assert!(
                        (*a - *b).abs().max_element() < 1e-9,
                        "{} {:?} pixel {}: {} vs {}",
                        name,
                        shading,
                        i,
                        a,
                        b
                    );
                }
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(16))]

    #[test]
    fn a_scene_and_its_mirror_under_the_other_convention_are_one_picture(
        tris in triangles(),
        normals in any::<bool>(),
        (lx, ly) in (-0.7f64..0.7, -0.7f64..0.7),
        point in (0.0f64..24.0, 0.0f64..20.0, -20.0f64..-2.0),
    ) {
        let spec = lit(tris, normals, DVec3::new(lx, ly, -1.0), DVec3::from(point));
        same_pictures(&spec)?;
    }

    #[test]
    fn a_closed_solid_and_its_mirror_keep_the_same_front_faces(tet in tetrahedron()) {
        let spec = lit(tet, false, DVec3::new(0.3, -0.2, -1.0), DVec3::new(12.0, 10.0, -10.0));
        same_pictures(&spec)?;
    }
}

/// The scene: under NearIsLarge with back faces culled, "near" (depth 4) shows
/// everywhere and "far" (depth 0, facing away) is removed.
#[test]
fn near_is_large_culls_the_far_face_not_the_near_one() {
    let square = |z: f64, ccw: bool| {
        let mut v = vec![
            DVec3::new(0.0, 0.0, z),
            DVec3::new(4.0, 0.0, z),
            DVec3::new(4.0, 4.0, z),
            DVec3::new(0.0, 4.0, z),
        ];
        if !ccw {
            v.reverse();
        }
        v
    };
    let spec =
        SceneSpec::from_polygons(4, 4, DepthConvention::NearIsLarge, [square(4.0, true), square(0.0, false)]);
    let scene = Scene::from_spec(&spec).unwrap();
    assert_eq!(scene.viewer, DVec3::Z);
    for cull in [false, true] {
        let z = zbuffer::render(&scene, &Options { cull_back_faces: cull }, &mut OwnColour, &mut NoTrace);
        assert_eq!(z.ids, vec![0; 16], "cull {cull}");
    }
}
