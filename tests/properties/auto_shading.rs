//! Shading as a stage of every method, and `--shading auto`: on random lit scenes
//! - the painter's, Warnock's and auto's shaded colours equal the z-buffer's at every pixel
//!   where they show the same polygon (the same shader, span and pixel);
//! - auto shading stays within the tolerance E of Phong shading at every pixel, and its
//!   choices are the cheapest the module documents (flat where exact).

use chiaro::hidden::auto;
use chiaro::hidden::zbuffer::{Options, render};
use chiaro::light::{Intensity, Light, Material, Overflow};
use chiaro::scene::{DepthConvention, Scene, SceneSpec};
use chiaro::shade::{self, Method, Shading, StageShader};
use chiaro::trace::{NoTrace, Recorder, SceneStep, ShadingReason, Step};
use glam::DVec3;
use proptest::prelude::*;

use crate::render::rendered;
use crate::{config, rejected};

const W: u32 = 32;
const H: u32 = 24;

/// One random polygon's extras: its vertex normals (or none: the plane's / averaged), a
/// material, and whether its vertices get different colours.
type Extras = (Option<Vec<DVec3>>, (f64, f64, f64), bool);

fn normal() -> impl Strategy<Value = DVec3> {
    (-0.8f64..0.8, -0.8f64..0.8, -1.5f64..-0.3).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn extras() -> impl Strategy<Value = Extras> {
    (
        proptest::option::of(proptest::collection::vec(normal(), 3)),
        (0.2f64..1.0, prop_oneof![Just(0.0), 0.0f64..1.0], 1.0f64..60.0),
        any::<bool>(),
    )
}

/// Lights: an ambient one, a directional one and, sometimes, a point light.
fn lights() -> impl Strategy<Value = Vec<Light>> {
    (normal(), proptest::option::of((0.0f64..32.0, 0.0f64..24.0, -20.0f64..-1.0))).prop_map(|(d, point)| {
        let mut lights = vec![
            Light::Ambient { intensity: Intensity::Grey(0.15) },
            Light::Directional { to_light: d, intensity: Intensity::Grey(0.7) },
        ];
        if let Some((x, y, z)) = point {
            lights.push(Light::Point { position: DVec3::new(x, y, z), intensity: Intensity::Grey(0.5) });
        }
        lights
    })
}

/// A lit scene of triangles `tris` with `extras`, or `None` when the triangles are invalid.
fn scene(tris: &[Vec<DVec3>], extras: &[Extras], lights: Vec<Light>) -> Option<Scene> {
    let mut spec = SceneSpec::from_polygons(W, H, DepthConvention::NearIsSmall, tris.iter().cloned());
    spec.lights = lights;
    for (p, (normals, (kd, ks, n), coloured)) in spec.polygons.iter_mut().zip(extras) {
        p.normals = normals.clone();
        p.material = Some(Material { ka: None, kd: *kd, ks: *ks, n: *n });
        if *coloured {
            p.colour = None;
            p.colours =
                Some(vec![DVec3::new(1.0, 0.2, 0.2), DVec3::new(0.2, 1.0, 0.2), DVec3::new(0.2, 0.2, 1.0)]);
        }
    }
    Scene::from_spec(&spec).ok()
}

fn point() -> impl Strategy<Value = DVec3> {
    (-6.0f64..38.0, -6.0f64..30.0, 0.0f64..10.0).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

/// Triangles at separate depths (layer k at 10·(k + 1), tilted by at most ±0.05 per pixel):
/// every method gives the same ids.
fn layers() -> impl Strategy<Value = Vec<Vec<DVec3>>> {
    proptest::collection::vec(
        (proptest::collection::vec((-6.0f64..38.0, -6.0f64..30.0), 3), -0.05f64..0.05),
        1..5,
    )
    .prop_map(|ls| {
        ls.iter()
            .enumerate()
            .map(|(k, (pts, a))| {
                let z0 = 10.0 * (k as f64 + 1.0);
                pts.iter().map(|&(x, y)| DVec3::new(x, y, z0 + a * (x - 16.0))).collect()
            })
            .collect()
    })
}

/// Every method's ids and colours against the z-buffer's, for one shading method: the
/// colours equal wherever the ids do; with `same_ids`, the ids must equal everywhere.
fn agree(scene: &Scene, method: Method, same_ids: bool) -> Result<(), TestCaseError> {
    let shading = Shading::new(scene, method, Overflow::Clamp, &mut NoTrace).expect("valid lights");
    let stage = || StageShader::new(scene, &shading);
    let z = render(scene, &Options::default(), &mut stage(), &mut NoTrace);
    let (pids, pc) = rendered(scene, chiaro::render::Method::Painter(Default::default()), Some(&shading));
    let (wids, wc) = rendered(scene, chiaro::render::Method::Warnock, Some(&shading));
    let analysis = auto::analyse(scene, &Options::default(), &mut NoTrace);
    let (aids, ac) = rendered(scene, chiaro::render::Method::Auto(&analysis), Some(&shading));
    for (name, ids, colour) in [("painter", &pids, &pc), ("warnock", &wids, &wc), ("auto", &aids, &ac)] {
        if same_ids {
            prop_assert_eq!(ids, &z.ids, "{} ids", name);
        }
        for i in 0..z.ids.len() {
            if ids[i] == z.ids[i] {
                prop_assert_eq!(colour[i], z.colour[i], "{} {:?} at pixel {}", name, method, i);
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(24))]

    #[test]
    fn every_method_shades_like_the_z_buffer_where_the_ids_agree(
        tris in layers(),
        extras in proptest::collection::vec(extras(), 5),
        lights in lights(),
    ) {
        let s = scene(&tris, &extras, lights).ok_or_else(rejected)?;
        for method in Method::ALL {
            agree(&s, method, true)?;
        }
    }

    #[test]
    fn on_random_polygons_the_colours_agree_wherever_the_ids_do(
        tris in proptest::collection::vec(proptest::collection::vec(point(), 3), 1..6),
        extras in proptest::collection::vec(extras(), 6),
        lights in lights(),
    ) {
        let s = scene(&tris, &extras, lights).ok_or_else(rejected)?;
        agree(&s, Method::Phong, false)?;
    }

    #[test]
    fn auto_shading_stays_within_the_tolerance_of_phong(
        tris in proptest::collection::vec(proptest::collection::vec(point(), 3), 1..6),
        extras in proptest::collection::vec(extras(), 6),
        lights in lights(),
        tolerance in prop_oneof![Just(0.0), 0.0f64..0.3],
        cull in any::<bool>(),
    ) {
        let s = scene(&tris, &extras, lights).ok_or_else(rejected)?;
        let options = Options { cull_back_faces: cull };
        let mut rec = Recorder::new();
        let (auto_shading, choices) = shade::auto::choose_methods(&s, Overflow::Clamp, tolerance, cull, &mut rec).unwrap();
        let phong = Shading::new(&s, Method::Phong, Overflow::Clamp, &mut NoTrace).unwrap();
        let a = render(&s, &options, &mut StageShader::new(&s, &auto_shading), &mut NoTrace);
        let p = render(&s, &options, &mut StageShader::new(&s, &phong), &mut NoTrace);
        prop_assert_eq!(&a.ids, &p.ids);
        for (i, (x, y)) in a.colour.iter().zip(&p.colour).enumerate() {
            // Flat is exact up to rounding (~1e-16); Gouraud was measured at every pixel.
            let e = (*x - *y).abs().max_element();
            prop_assert!(e <= tolerance + 1e-12, "pixel {}: {} > {} ({:?})", i, e, tolerance, choices);
        }
        // Each polygon's choice is traced, with its reason; flat exactly when the flat
        // check passed.
        let chose = rec.steps().iter().filter(|st| matches!(st, Step::Scene(SceneStep::ShadingChose { .. }))).count();
        prop_assert_eq!(chose, s.polygons.len());
        for c in &choices {
            let consistent = match c.method {
                Method::Flat => matches!(c.reason, ShadingReason::Exact | ShadingReason::NoPixels | ShadingReason::Unlit),
                Method::Gouraud => matches!(c.reason, ShadingReason::Within { .. } | ShadingReason::Unlit),
                Method::Phong => matches!(c.reason, ShadingReason::Beyond { error, .. } if error > tolerance),
            };
            prop_assert!(consistent, "{:?}", c);
        }
    }

    #[test]
    fn a_planar_one_colour_polygon_under_directional_light_without_specular_is_flat(
        tris in proptest::collection::vec(proptest::collection::vec(point(), 3), 1..6),
        d in normal(),
        kd in 0.2f64..1.0,
    ) {
        let extras: Vec<Extras> = tris.iter().map(|_| (None, (kd, 0.0, 1.0), false)).collect();
        let lights = vec![
            Light::Ambient { intensity: Intensity::Grey(0.2) },
            Light::Directional { to_light: d, intensity: Intensity::Grey(0.8) },
        ];
        // Triangles share no vertex here (random), so the averaged normals are the planes'.
        let s = scene(&tris, &extras, lights).ok_or_else(rejected)?;
        let (_, choices) = shade::auto::choose_methods(&s, Overflow::Clamp, 0.0, false, &mut NoTrace).unwrap();
        for c in &choices {
            prop_assert_eq!(c.method, Method::Flat, "{:?}", c);
        }
    }
}
