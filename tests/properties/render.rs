//! The one render pipeline (`chiaro::render`): back-face culling holds for every method — on
//! random scenes, each method with culling on gives the id buffer of the same method run on
//! the scene with its back faces removed by hand (the polygons' ids mapped back to the full
//! scene's) — and the fast path's picture is the same at every thread count.

use chiaro::hidden::auto;
use chiaro::hidden::backface;
use chiaro::hidden::zbuffer::{BACKGROUND, Options};
use chiaro::render::{self, Colouring, Method, Outputs, Request};
use chiaro::scene::{DepthConvention, Scene, SceneSpec};
use chiaro::shade::Shading;
use chiaro::trace::NoTrace;
use glam::DVec3;
use proptest::prelude::*;

use crate::config;
use crate::painter::{as_ron, scene};

/// The method's id buffer of `scene`, with culling as asked (auto analysed with the same).
fn ids_by(scene: &Scene, name: &str, cull_back_faces: bool) -> Vec<u32> {
    let analysis = auto::analyse(scene, &Options { cull_back_faces }, &mut NoTrace);
    let method = match name {
        "zbuffer" => Method::ZBuffer,
        "painter" => Method::Painter(Default::default()),
        "warnock" => Method::Warnock,
        _ => Method::Auto(&analysis),
    };
    let request = Request { cull_back_faces, ..Request::new(method).ids_only() };
    render::render(scene, &request, &mut NoTrace).ids.expect("ids were asked for")
}

/// The id buffer of `scene` by `method` through the pipeline, unculled, and the colours when
/// `shading` is given (else none): what the shading properties compare with the z-buffer's.
pub fn rendered(scene: &Scene, method: Method<'_>, shading: Option<&Shading>) -> (Vec<u32>, Vec<DVec3>) {
    rendered_culled(scene, method, false, shading)
}

/// [`rendered`] with back faces culled as asked.
pub fn rendered_culled(
    scene: &Scene,
    method: Method<'_>,
    cull_back_faces: bool,
    shading: Option<&Shading>,
) -> (Vec<u32>, Vec<DVec3>) {
    let outputs = Outputs { ids: true, colour: shading.is_some(), ..Outputs::default() };
    let colouring = shading.map_or(Colouring::Own, Colouring::Shaded);
    let request = Request { cull_back_faces, colouring, outputs, ..Request::new(method) };
    let answer = render::render(scene, &request, &mut NoTrace);
    (answer.ids.expect("ids were asked for"), answer.colour.unwrap_or_default())
}

proptest! {
    #![proptest_config(config(48))]

    #[test]
    fn culling_is_the_method_on_the_scene_without_its_back_faces(spec in scene()) {
        let scene = Scene::from_spec(&spec).unwrap();
        let front = backface::front_faces(&scene, &mut NoTrace);
        let kept: Vec<usize> = (0..front.len()).filter(|&i| front[i]).collect();
        let by_hand = SceneSpec {
            polygons: kept.iter().map(|&i| spec.polygons[i].clone()).collect(),
            ..spec.clone()
        };
        // A scene needs a polygon: with none kept, culling leaves the background alone.
        let by_hand = (!kept.is_empty()).then(|| Scene::from_spec(&by_hand).unwrap());
        for name in ["zbuffer", "painter", "warnock", "auto"] {
            let culled = ids_by(&scene, name, true);
            let want: Vec<u32> = match &by_hand {
                Some(by_hand) => ids_by(by_hand, name, false)
                    .into_iter()
                    .map(|i| if i == BACKGROUND { i } else { kept[i as usize] as u32 })
                    .collect(),
                None => vec![BACKGROUND; scene.pixel_count()],
            };
            prop_assert_eq!(&culled, &want, "{} on\n{}", name, as_ron(&spec));
        }
    }

    /// Triangles over three 64-row tiles (so that two or more threads take bands of their own).
    #[test]
    fn the_fast_path_gives_the_same_picture_at_every_thread_count(
        tris in proptest::collection::vec(
            (0.0f64..45.0, -4.0f64..150.0, 0.0f64..10.0, 0.5f64..60.0, 0.5f64..60.0, -0.3f64..0.3),
            1..40,
        ),
        threads in 2usize..=5,
    ) {
        let polygons = tris.iter().map(|&(x, y, z, w, h, slope)| {
            let at = |px: f64, py: f64| DVec3::new(px, py, z + slope * (px - x));
            vec![at(x, y), at(x, y + h), at(x + w, y + h * 0.5)]
        });
        let spec = SceneSpec::from_polygons(41, 150, DepthConvention::NearIsSmall, polygons);
        let Ok(scene) = Scene::from_spec(&spec) else { return Ok(()) };
        let outputs = Outputs { ids: true, depth: true, colour: true, image: true };
        let one = Request { outputs, ..Request::new(Method::ZBuffer) };
        let a = render::render(&scene, &one, &mut NoTrace);
        let b = render::render(&scene, &Request { threads, ..one }, &mut NoTrace);
        prop_assert_eq!(a, b, "{} threads", threads);
    }
}
