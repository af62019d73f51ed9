//! The algorithms' limits of issue 16, each a test: the painter's split bound (12), one
//! tolerance scaled by the polygons compared (13), one planarity rule and one plane (14),
//! self-intersecting polygons refused (15), and Warnock on many vertices (8).

use std::path::Path;
use std::process::Command;

use chiaro::geom::self_intersection;
use chiaro::hidden::painter::{PainterOptions, painter, painter_with, split_bound};
use chiaro::hidden::warnock::warnock;
use chiaro::hidden::zbuffer::fast;
use chiaro::random::Lcg;
use chiaro::scene::{DepthConvention, Scene, SceneSpec};
use chiaro::trace::NoTrace;
use glam::DVec3;
use proptest::prelude::*;

use crate::differential::crosses_itself;
use crate::scenes::spec;

fn v(x: f64, y: f64, z: f64) -> DVec3 {
    DVec3::new(x, y, z)
}

/// Each method's id buffer, as scene indices (`BACKGROUND`: the background).
fn pictures(scene: &Scene) -> [(&'static str, Vec<u32>); 3] {
    [
        ("z-buffer", fast::render(scene, &Default::default()).ids),
        ("painter", painter(scene, &mut NoTrace).ids),
        ("Warnock", warnock(scene, &mut NoTrace).ids),
    ]
}

fn count(ids: &[u32], polygon: u32) -> usize {
    ids.iter().filter(|&&i| i == polygon).count()
}

/// Issue 16, finding 13: a triangle far off the screen no longer makes the painter's tolerance
/// 1e10 times larger for the polygons on it.
#[test]
fn a_far_polygon_does_not_loosen_the_tolerance_of_the_near_ones() {
    let a = vec![v(0.0, 0.0, 10.0), v(16.0, 0.0, 10.0), v(16.0, 8.0, 10.0), v(0.0, 8.0, 10.0)];
    let b = vec![v(2.0, 4.0, 4.0), v(14.0, 4.0, 4.0), v(8.0, 16.0, 20.0)];
    let c = vec![v(1e10, 1e10, 100.0), v(1e10, 2e10, 100.0), v(2e10, 1e10, 100.0)];
    let scene = Scene::from_spec(&spec(16, 16, DepthConvention::NearIsSmall, vec![a, b, c])).unwrap();
    for (method, ids) in pictures(&scene) {
        // Hand count: B's plane is z = 4 + 4(y − 4)/3, below A's 10 for y < 8.5, so B is in
        // front of A on rows 4-7 (A covers rows 0-7) and alone below; B covers the centres
        // within 8 ± (16 − y)/2 on rows 4-15: 12 + 10 + 10 + 8 + 8 + 6 + 6 + 4 + 4 + 2 + 2 + 0.
        assert_eq!(count(&ids, 1), 72, "{method}");
    }
}

/// Issue 16, finding 14: a square and the same square with one vertex 2e-5 nearer, planar
/// within the one rule: every method gives one answer, the z-buffer's.
#[test]
fn a_nearly_planar_square_gets_one_answer_from_every_method() {
    let square = |z3: f64| vec![v(0.0, 0.0, 5.0), v(16.0, 0.0, 5.0), v(16.0, 16.0, z3), v(0.0, 16.0, 5.0)];
    let scene =
        Scene::from_spec(&spec(16, 16, DepthConvention::NearIsSmall, vec![square(5.0), square(4.99998)]))
            .unwrap();
    // The vertices lie on the plane every method draws.
    let c = &scene.polygons[1];
    let depth = chiaro::raster::DepthPlane::from_vertices(&c.vertices).unwrap();
    assert!(c.vertices.iter().all(|p| (depth.at(p.x, p.y) - p.z).abs() < 1e-12));
    // Hand calculation: Newell's normal of C is (16δ, 16δ, 512) for δ = 2e-5, so its plane
    // through (0, 0, 5) is z = 5 − δ(x + y)/32, nearer than A's z = 5 at every centre.
    for (method, ids) in pictures(&scene) {
        assert_eq!(count(&ids, 1), 256, "{method}");
    }
}

/// Issue 16, finding 15: a bow-tie is refused as self-intersecting, naming the polygon.
#[test]
fn a_bow_tie_is_refused_as_self_intersecting() {
    let bow = vec![v(1.0, 1.0, 5.0), v(14.0, 14.0, 5.0), v(14.0, 1.0, 5.0), v(1.0, 14.0, 5.0)];
    let e = Scene::from_spec(&spec(16, 16, DepthConvention::NearIsSmall, vec![bow])).unwrap_err().to_string();
    assert_eq!(
        e,
        "polygon \"A\": vertices: self-intersecting (the edge from vertex 0 meets the edge from vertex 2)"
    );
    // Issue 16's scene of finding 15: B, a crossed pentagon.
    let b =
        vec![v(7.0, 1.5, 1.0), v(-0.5, 10.5, 1.0), v(24.5, 4.5, 1.0), v(1.0, 7.5, 1.0), v(27.5, 9.5, 1.0)];
    let a = vec![v(29.0, 13.0, 10.0), v(3.0, 18.0, 10.0), v(3.0, 9.0, 10.0), v(29.0, 10.0, 10.0)];
    let e =
        Scene::from_spec(&spec(16, 16, DepthConvention::NearIsSmall, vec![a, b])).unwrap_err().to_string();
    assert!(e.starts_with("polygon \"B\": vertices: self-intersecting"), "{e}");
}

#[test]
fn the_command_line_refuses_a_bow_tie_with_exit_2() {
    let dir = std::env::temp_dir().join(format!("chiaro-fuzz-bow-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scene = dir.join("bow.ron");
    std::fs::write(
        &scene,
        "(viewport: (width: 16, height: 16), polygons: [(id: \"X\", vertices: [(1, 1, 5), (14, 14, 5), (14, 1, 5), (1, 14, 5)])])",
    )
    .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_chiaro"))
        .args(["render", scene.to_str().unwrap(), "--method", "warnock", "-o", "out.png"])
        .current_dir(&dir)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("polygon \"X\": vertices: self-intersecting") && !err.contains("collinear"),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(!dir.join("out.png").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

/// A polygon on the half-pixel grid of a tiny board: most are degenerate somewhere.
fn grid_polygon() -> impl Strategy<Value = Vec<DVec3>> {
    proptest::collection::vec((0i32..=6, 0i32..=6), 3..=9)
        .prop_map(|ps| ps.into_iter().map(|(x, y)| v(f64::from(x) / 2.0, f64::from(y) / 2.0, 1.0)).collect())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(crate::Budget::from_env(256).cases()))]

    /// The sweep finds a meeting exactly when some pair of edges meets (for polygons with area).
    #[test]
    fn the_sweep_agrees_with_every_pair_of_edges(p in grid_polygon()) {
        prop_assume!(chiaro::geom::newell_normal(&p) != DVec3::ZERO);
        prop_assert_eq!(self_intersection(&p).is_some(), crosses_itself(&p), "{:?}", p);
    }
}

/// A circle of `n` vertices and a triangle through it.
fn circle_scene(n: usize, size: u32) -> Scene {
    let c = f64::from(size) / 2.0;
    let circle = (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            v(c + 0.4 * f64::from(size) * a.cos(), c + 0.4 * f64::from(size) * a.sin(), 5.0)
        })
        .collect();
    let tri = vec![v(2.0, 2.0, 2.0), v(f64::from(size) - 4.0, 6.0, 2.0), v(10.0, f64::from(size) - 3.0, 8.0)];
    Scene::from_spec(&SceneSpec::from_polygons(size, size, DepthConvention::NearIsSmall, vec![circle, tri]))
        .unwrap()
}

/// Issue 16, finding 8: Warnock on a polygon of many vertices gives the z-buffer's picture,
/// with as many classifications as with few (the areas follow the edges on the screen).
#[test]
fn warnock_on_a_circle_of_many_vertices_is_the_z_buffers_picture() {
    let few = warnock(&circle_scene(64, 48), &mut NoTrace).report.classifications;
    let scene = circle_scene(3000, 48);
    let [(_, want), _, (_, got)] = pictures(&scene);
    assert_eq!(got, want);
    let many = warnock(&scene, &mut NoTrace).report.classifications;
    assert!(many <= 2 * few, "{many} classifications with 3000 vertices, {few} with 64");
}

/// `n` triangles at random places and depths in a `size` square (fixed seed): they pierce each
/// other all over. `large` makes every triangle cover most of the square.
fn piercing(n: usize, size: f64, large: bool, seed: u64) -> Scene {
    let mut rng = Lcg(seed);
    rng.next_u64(); // the first state is the seed's own: the scenes as they were first drawn
    let mut r = move || rng.next_f64();
    let tris = (0..n)
        .map(|_| {
            (0..3)
                .map(|k| {
                    let (x, y) = if large {
                        let a = std::f64::consts::TAU * (k as f64 / 3.0 + 0.2 * r());
                        (size / 2.0 + size * a.cos(), size / 2.0 + size * a.sin())
                    } else {
                        (size * r(), size * r())
                    };
                    v(x, y, 1.0 + 9.0 * r())
                })
                .collect::<Vec<DVec3>>()
        })
        .collect::<Vec<_>>();
    Scene::from_spec(&SceneSpec::from_polygons(size as u32, size as u32, DepthConvention::NearIsSmall, tris))
        .unwrap()
}

/// Issue 16, finding 12: up to its bound, the painter gives the z-buffer's picture on scenes
/// that need many splits.
#[test]
fn the_painter_gives_the_z_buffers_picture_on_piercing_triangles() {
    for seed in 0..3 {
        let scene = piercing(16, 24.0, false, seed);
        let [(_, want), (_, got), _] = pictures(&scene);
        let stats = painter(&scene, &mut NoTrace).report.stats;
        assert!(!stats.split_bound_reached && stats.splits > 0, "{stats:?}");
        let differ = got.iter().zip(&want).filter(|(a, b)| a != b).count();
        assert_eq!(differ, 0, "seed {seed}: {stats:?}");
    }
}

/// The splits that piercing triangles need, by n (the figures of BENCHMARKS.md):
/// `cargo test --release -p chiaro-tools --test fuzz -- --ignored --nocapture painter_splits`.
#[test]
#[ignore = "a measurement: prints the table"]
fn painter_splits_grow_with_n() {
    println!(
        "| triangles | kind | splits | splits / n² | bound | pieces painted | pixels unlike the z-buffer's |"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- |");
    for large in [false, true] {
        for n in [10, 20, 40, 80, 160] {
            let scene = piercing(n, 64.0, large, 7);
            let frame = painter_with(&scene, &PainterOptions { max_splits: Some(usize::MAX) }, &mut NoTrace);
            let [(_, want), ..] = pictures(&scene);
            let differ = frame.ids.iter().zip(&want).filter(|(a, b)| a != b).count();
            let s = frame.report.stats.splits;
            println!(
                "| {n} | {} | {s} | {:.3} | {} | {} | {differ} |",
                if large { "large" } else { "random" },
                s as f64 / (n * n) as f64,
                split_bound(n),
                frame.report.stats.painted
            );
        }
    }
}

/// Issue 16, finding 12: at the bound, the command line refuses rather than hand back the
/// wrong picture.
#[test]
fn the_command_line_refuses_the_painter_past_its_split_bound() {
    let scene = piercing(REFUSED_N, 64.0, true, 7);
    assert!(painter(&scene, &mut NoTrace).report.stats.split_bound_reached, "the scene reaches the bound");
    let dir = std::env::temp_dir().join(format!("chiaro-fuzz-bound-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("piercing.ron");
    let spec = SceneSpec::from_polygons(
        64,
        64,
        DepthConvention::NearIsSmall,
        scene.polygons.iter().map(|p| p.vertices.clone()),
    );
    std::fs::write(&file, crate::scenes::scene_ron(&spec)).unwrap();
    let run = |method: &str| {
        Command::new(env!("CARGO_BIN_EXE_chiaro"))
            .args(["render", file.to_str().unwrap(), "--method", method, "-o", "out.png"])
            .current_dir(&dir)
            .output()
            .unwrap()
    };
    let out = run("painter");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("split") && err.contains("--method zbuffer"), "{err}");
    assert!(!Path::new(&dir.join("out.png")).exists());
    assert_eq!(run("zbuffer").status.code(), Some(0));
    let _ = std::fs::remove_dir_all(&dir);
}

/// Large piercing triangles that need more splits than the bound (from the measurement).
const REFUSED_N: usize = 40;
