//! The z-buffer: the result does not depend on polygon order (ties aside); back-face removal
//! before it changes nothing on closed solids; the two depth conventions give the same image
//! on mirrored depths; the fast path gives the reference path's id buffer.

use chiaro::corpus::{Case, discover, load_case};
use chiaro::hidden::zbuffer::{Frame, Options, OwnColour, Rgba8, Stats, fast, render, rgba8};
use chiaro::scene::{DepthConvention, Scene, SceneSpec};
use chiaro::trace::{DepthVerdict, NoTrace, Recorder, Step, ZStep};
use glam::{DMat3, DVec3};
use proptest::prelude::*;

use crate::{config, rejected};

const W: u32 = 32;
const H: u32 = 24;

fn spec(polygons: &[Vec<DVec3>], depth: DepthConvention) -> SceneSpec {
    SceneSpec::from_polygons(W, H, depth, polygons.iter().cloned())
}

fn point() -> impl Strategy<Value = DVec3> {
    (-6.0f64..38.0, -6.0f64..30.0, 0.0f64..10.0).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

/// Random planar polygons: triangles, and quadrilaterals made planar by putting the fourth
/// vertex on the plane of the first three.
fn polygon() -> impl Strategy<Value = Vec<DVec3>> {
    prop_oneof![
        proptest::collection::vec(point(), 3),
        (proptest::collection::vec(point(), 3), -0.9f64..0.9, 0.1f64..0.9).prop_map(|(t, s, u)| {
            let q = t[0] + (t[2] - t[1]) * s + (t[1] - t[0]) * u + (t[2] - t[0]) * u;
            vec![t[0], t[1], q, t[2]]
        }),
    ]
}

/// The fast path's frame, checked against the traced reference's: the same ids, colours,
/// counts and depths, bit for bit (both evaluate the plane at each pixel centre).
fn fast_matches_the_reference(
    scene: &Scene,
    options: &Options,
) -> Result<Frame<DVec3, Stats>, TestCaseError> {
    let reference = render(scene, options, &mut OwnColour, &mut NoTrace);
    let fast = fast::render(scene, options);
    prop_assert_eq!(&reference.ids, &fast.ids);
    prop_assert_eq!(&reference.colour, &fast.colour);
    prop_assert_eq!(reference.counts, fast.counts);
    prop_assert_eq!(reference.report, fast.report);
    let bits = |d: &[f64]| d.iter().map(|z| z.to_bits()).collect::<Vec<_>>();
    prop_assert_eq!(bits(&reference.depth), bits(&fast.depth));
    Ok(fast)
}

fn scene_of(polygons: &[Vec<DVec3>], depth: DepthConvention) -> Option<Scene> {
    Scene::from_spec(&spec(polygons, depth)).ok()
}

/// A unit cube's six faces, each counter-clockwise seen from outside.
fn cube() -> Vec<Vec<DVec3>> {
    let faces: [[[f64; 3]; 4]; 6] = [
        [[1., -1., -1.], [1., 1., -1.], [1., 1., 1.], [1., -1., 1.]],
        [[-1., -1., -1.], [-1., -1., 1.], [-1., 1., 1.], [-1., 1., -1.]],
        [[-1., 1., -1.], [-1., 1., 1.], [1., 1., 1.], [1., 1., -1.]],
        [[-1., -1., -1.], [1., -1., -1.], [1., -1., 1.], [-1., -1., 1.]],
        [[-1., -1., 1.], [1., -1., 1.], [1., 1., 1.], [-1., 1., 1.]],
        [[-1., -1., -1.], [-1., 1., -1.], [1., 1., -1.], [1., -1., -1.]],
    ];
    faces.iter().map(|f| f.iter().map(|&p| DVec3::from_array(p)).collect()).collect()
}

proptest! {
    #![proptest_config(config(32))]

    #[test]
    fn the_image_does_not_depend_on_polygon_order(
        polys in proptest::collection::vec(polygon(), 2..7),
        seed in any::<u64>(),
    ) {
        let scene = scene_of(&polys, DepthConvention::NearIsSmall).ok_or_else(rejected)?;
        // Ties aside: at equal depth the polygon listed first wins, so order matters there.
        let mut recorder = Recorder::new();
        render(&scene, &Options::default(), &mut OwnColour, &mut recorder);
        let tie = |s: &Step| matches!(s, Step::Z(ZStep::DepthTest { verdict: DepthVerdict::Tie, .. }));
        prop_assume!(!recorder.steps().iter().any(tie));
        let mut shuffled = scene.clone();
        let n = shuffled.polygons.len();
        for i in (1..n).rev() {
            shuffled.polygons.swap(i, (seed.rotate_left(i as u32) % (i as u64 + 1)) as usize);
        }
        let a = render(&scene, &Options::default(), &mut OwnColour, &mut NoTrace);
        let b = render(&shuffled, &Options::default(), &mut OwnColour, &mut NoTrace);
        prop_assert_eq!(a.id_names(&scene), b.id_names(&shuffled));
        prop_assert_eq!(a.depth, b.depth);
    }

    #[test]
    fn mirrored_depths_with_near_is_large_give_the_same_image(polys in proptest::collection::vec(polygon(), 1..7)) {
        let mirrored: Vec<Vec<DVec3>> =
            polys.iter().map(|p| p.iter().map(|v| DVec3::new(v.x, v.y, -v.z)).collect()).collect();
        let (Some(small), Some(large)) =
            (scene_of(&polys, DepthConvention::NearIsSmall), scene_of(&mirrored, DepthConvention::NearIsLarge))
        else {
            return Err(rejected());
        };
        let a = render(&small, &Options::default(), &mut OwnColour, &mut NoTrace);
        let b = render(&large, &Options::default(), &mut OwnColour, &mut NoTrace);
        prop_assert_eq!(a.id_names(&small), b.id_names(&large));
        prop_assert_eq!(&a.colour, &b.colour);
        let negated: Vec<f64> = b.depth.iter().map(|z| -z).collect();
        prop_assert_eq!(a.depth, negated);
    }

    #[test]
    fn culling_back_faces_first_changes_nothing_on_a_closed_solid(
        (ax, ay, az) in (0.0f64..6.3, 0.0f64..6.3, 0.0f64..6.3),
        scale in 3.0f64..14.0,
        (cx, cy) in (4.0f64..28.0, 4.0f64..20.0),
    ) {
        // A cube turned at random in screen space (a rotation keeps the outward normals), each
        // face split into two triangles, its vertices' x and y on the 1/256-pixel grid. On the
        // grid the rasterised geometry is the geometry itself; off it, a pixel centre within
        // 1/512 pixel outside the silhouette can be covered by the snapped faces, where the
        // back face's plane, extended past the fold, is the nearer one.
        let r = DMat3::from_rotation_z(az) * DMat3::from_rotation_y(ay) * DMat3::from_rotation_x(ax);
        let on_grid = |v: f64| (v * 256.0).round() / 256.0;
        let place = |p: DVec3| {
            let q = r * p * scale + DVec3::new(cx, cy, 50.0);
            DVec3::new(on_grid(q.x), on_grid(q.y), q.z)
        };
        let faces: Vec<Vec<DVec3>> = cube()
            .iter()
            .flat_map(|f| [vec![place(f[0]), place(f[1]), place(f[2])], vec![place(f[0]), place(f[2]), place(f[3])]])
            .collect();
        let scene = scene_of(&faces, DepthConvention::NearIsSmall).ok_or_else(rejected)?;
        let plain = render(&scene, &Options::default(), &mut OwnColour, &mut NoTrace);
        let culled = render(&scene, &Options { cull_back_faces: true }, &mut OwnColour, &mut NoTrace);
        // The one permitted difference: a centre on the silhouette, where a back face and the
        // front face it folds into meet, so their depths tie up to the rounding of the traced
        // path's carried z += dz (a 2000-case run found one).
        let w = scene.viewport.width as usize;
        for (i, (&a, &b)) in plain.ids.iter().zip(&culled.ids).enumerate() {
            if a == b {
                continue;
            }
            let at = |id: u32| {
                let p = &scene.polygons.get(id as usize)?.vertices;
                Some(chiaro::raster::DepthPlane::from_vertices(p)?.at_pixel((i % w) as u32, (i / w) as u32))
            };
            let tie = matches!((at(a), at(b)), (Some(za), Some(zb)) if (za - zb).abs() <= 1e-9 * (50.0 + scale));
            prop_assert!(tie, "pixel ({}, {}): {} without culling, {} with", i % w, i / w, a, b);
        }
        // And at most three faces (six triangles) are front faces. A face seen edge-on can
        // flip its winding when its x and y are snapped to the grid (the snap tilts a face of
        // at least 3 px by under 1e-3 radian), so faces within 1e-2 of edge-on are not counted.
        let front = chiaro::hidden::backface::front_faces(&scene, &mut NoTrace);
        let facing = front.iter().zip(&scene.polygons).filter(|(f, p)| **f && p.plane.normal.z.abs() > 1e-2);
        prop_assert!(facing.count() <= 6);
    }

    #[test]
    fn the_fast_path_gives_the_reference_id_buffer(
        polys in proptest::collection::vec(polygon(), 1..10),
        large in any::<bool>(),
        cull in any::<bool>(),
    ) {
        let depth = if large { DepthConvention::NearIsLarge } else { DepthConvention::NearIsSmall };
        let scene = scene_of(&polys, depth).ok_or_else(rejected)?;
        let options = Options { cull_back_faces: cull };
        let fast = fast_matches_the_reference(&scene, &options)?;
        let prepared = fast::TiledScene::new(&scene, &options);
        let bands = prepared.render_bands(3);
        prop_assert_eq!(&fast.ids, &bands.ids);
        prop_assert_eq!((fast.counts, fast.report), (bands.counts, bands.report));
        // The 8-bit frame: the same ids and depths, each colour the f64 one stored in 8 bits.
        let mut eight: Frame<Rgba8, Stats> = Frame::new(0, 0, [0; 4], 0.0);
        prepared.render_bands_into(2, &mut eight);
        prop_assert_eq!(&fast.ids, &eight.ids);
        prop_assert_eq!(&fast.depth, &eight.depth);
        prop_assert_eq!((fast.counts, fast.report), (eight.counts, eight.report));
        let stored: Vec<Rgba8> = fast.colour.iter().map(|&c| rgba8(c)).collect();
        prop_assert_eq!(stored, eight.colour);
    }
}

/// The interface's scenes: every z-buffer case of the corpus renders the same ids by both paths.
#[test]
fn the_fast_path_gives_the_reference_ids_on_every_corpus_case() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus/hidden/zbuffer");
    let files = discover(&root).expect("the corpus folder");
    let mut compared = 0;
    for file in &files {
        let Ok(Case::ZBuffer(case)) = load_case(file) else {
            panic!("{}: not a z-buffer case", file.display())
        };
        let (scene, options) = case.setup().expect("a valid scene");
        let reference = render(&scene, &options, &mut OwnColour, &mut NoTrace);
        let fast = fast::render(&scene, &options);
        assert_eq!(reference.ids, fast.ids, "{}", file.display());
        assert_eq!((reference.counts, reference.report), (fast.counts, fast.report), "{}", file.display());
        compared += 1;
    }
    assert!(compared >= 7, "{compared} z-buffer cases compared");
}

proptest! {
    #![proptest_config(config(16))]

    /// Many small triangles over several 64-row tiles, both conventions: the fast path's short
    /// spans (one or two masked vector steps), long spans and tile seams give the reference's
    /// ids, counts and depths.
    #[test]
    fn the_fast_path_gives_the_reference_over_many_tiles(
        tris in proptest::collection::vec(
            (0.0f64..45.0, -4.0f64..150.0, 0.0f64..10.0, 0.5f64..20.0, 0.5f64..20.0, -0.3f64..0.3),
            1..80,
        ),
        large in any::<bool>(),
    ) {
        let depth = if large { DepthConvention::NearIsLarge } else { DepthConvention::NearIsSmall };
        let polygons: Vec<Vec<DVec3>> = tris
            .iter()
            .map(|&(x, y, z, w, h, slope)| {
                let at = |px: f64, py: f64| DVec3::new(px, py, z + slope * (px - x));
                vec![at(x, y), at(x, y + h), at(x + w, y + h * 0.5)]
            })
            .collect();
        let Ok(scene) = Scene::from_spec(&SceneSpec::from_polygons(41, 150, depth, polygons)) else {
            return Err(rejected());
        };
        let options = Options::default();
        let fast = fast_matches_the_reference(&scene, &options)?;
        let mut eight: Frame<Rgba8, Stats> = Frame::new(0, 0, [0; 4], 0.0);
        fast::TiledScene::new(&scene, &options).render_bands_into(2, &mut eight);
        prop_assert_eq!(&fast.ids, &eight.ids);
        prop_assert_eq!((fast.counts, fast.report), (eight.counts, eight.report));
        // The baseline copy of the tile loop (no wider vectors): the same frame, bit for bit.
        let baseline = fast::TiledScene::new(&scene, &options).with_vectors(fast::Vectors::Baseline).render();
        prop_assert_eq!(&fast, &baseline);
    }
}

proptest! {
    #![proptest_config(config(16))]

    /// Large overlapping triangles (spans across many 64-pixel blocks, most depth tests failing),
    /// both conventions: the fast path's skipping of blocks by their farthest depth gives the
    /// reference's ids, counts and depths.
    #[test]
    fn the_fast_path_skips_only_hidden_blocks(
        tris in proptest::collection::vec(
            ((-20.0f64..280.0, -10.0f64..100.0), (-20.0f64..280.0, -10.0f64..100.0),
             (-20.0f64..280.0, -10.0f64..100.0), 0.0f64..10.0, -0.05f64..0.05, -0.05f64..0.05),
            1..24,
        ),
        large in any::<bool>(),
    ) {
        let depth = if large { DepthConvention::NearIsLarge } else { DepthConvention::NearIsSmall };
        let polygons: Vec<Vec<DVec3>> = tris
            .iter()
            .map(|&(a, b, c, z, sx, sy)| {
                let at = |(x, y): (f64, f64)| DVec3::new(x, y, z + sx * x + sy * y);
                vec![at(a), at(b), at(c)]
            })
            .collect();
        let Ok(scene) = Scene::from_spec(&SceneSpec::from_polygons(260, 90, depth, polygons)) else {
            return Err(rejected());
        };
        let options = Options::default();
        fast_matches_the_reference(&scene, &options)?;
    }
}

proptest! {
    #![proptest_config(config(64))]

    /// Triangles with their vertices on the half-pixel grid, so that pixel centres lie exactly
    /// on their edges and vertices: horizontal, vertical and sloped edges, both windings, small
    /// (drawn by their edge functions) and not, clipped at every side of a viewport whose width
    /// is no multiple of the vector lanes. Both conventions: the fast path gives the
    /// reference's pixels (the top-left rule at every tie), counts and depths.
    #[test]
    fn triangles_on_the_half_pixel_grid_give_the_reference_at_every_tie(
        tris in proptest::collection::vec(
            ((-8i32..90, -8i32..80), (-24i32..24, -24i32..24), (-24i32..24, -24i32..24), 0.0f64..10.0, -0.2f64..0.2),
            1..40,
        ),
        large in any::<bool>(),
    ) {
        let depth = if large { DepthConvention::NearIsLarge } else { DepthConvention::NearIsSmall };
        let polygons: Vec<Vec<DVec3>> = tris
            .iter()
            // Collinear vertices are a validation error, not a triangle.
            .filter(|&&(_, (ax, ay), (bx, by), _, _)| ax * by - ay * bx != 0)
            .map(|&((x, y), (ax, ay), (bx, by), z, slope)| {
                let at = |hx: i32, hy: i32| {
                    let (px, py) = (f64::from(x + hx) / 2.0, f64::from(y + hy) / 2.0);
                    DVec3::new(px, py, z + slope * px)
                };
                vec![at(0, 0), at(ax, ay), at(bx, by)]
            })
            .collect();
        let Ok(scene) = Scene::from_spec(&SceneSpec::from_polygons(37, 35, depth, polygons)) else {
            return Err(rejected());
        };
        let fast = fast_matches_the_reference(&scene, &Options::default())?;
        let baseline = fast::TiledScene::new(&scene, &Options::default()).with_vectors(fast::Vectors::Baseline).render();
        prop_assert_eq!(&fast, &baseline);
    }
}
