//! The differential fuzzer: on every hostile scene (`scenes.rs`) the scene is refused by
//! validation, and then by every method alike (validation is the one gate), or the z-buffer
//! (fast and traced), the painter's, Warnock's and auto give the picture of a brute-force
//! reference that trusts none of them: at each pixel centre, the nearest polygon covering it
//! (the rasteriser's coverage, the plane's depth), the first listed at equal depth.
//!
//! The one permitted difference is a tie: where the centre's point on the polygon shown lies
//! within the painter's side tolerance of the other polygon's plane (the two meet there), or
//! the two planes cross within one 1/256-pixel grid step of the centre (a silhouette edge,
//! where coverage on snapped vertices puts the centre in both faces), either may show. The painter may also refuse, at its split bound or with a
//! pair of pieces it could not order (the command line then exits 2); a refusal is counted, not
//! a failure.
//!
//! A self-intersecting polygon must be refused, and only then: each scene's polygons are also
//! checked against every pair of their edges (O(n²), the sweep's independent reference).

use std::cell::Cell;
use std::fmt::Write as _;
use std::time::Instant;

use chiaro::geom::{Plane, side_tolerance};
use chiaro::hidden::auto;
use chiaro::hidden::painter::painter;
use chiaro::hidden::warnock::warnock;
use chiaro::hidden::zbuffer::{self, OwnColour, fast};
use chiaro::render::{Method, Path, Request, render};
use chiaro::scene::{Scene, SceneError, SceneSpec};
use chiaro::trace::NoTrace;
use glam::{DVec2, DVec3};
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestError, TestRng, TestRunner};

use crate::reference::reference;
use crate::{Budget, report, scenes, write_failure};

/// Scenes per seed (one proptest run).
const BATCH: u32 = 16;

/// Whether two closed segments meet (touching counts).
fn segments_meet(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
    let o = |p: DVec2, q: DVec2, r: DVec2| (q - p).perp_dot(r - p);
    let (d1, d2, d3, d4) = (o(a, b, c), o(a, b, d), o(c, d, a), o(c, d, b));
    let on = |p: DVec2, q: DVec2, r: DVec2| r.cmpge(p.min(q)).all() && r.cmple(p.max(q)).all();
    (d1 * d2 < 0.0 && d3 * d4 < 0.0)
        || (d1 == 0.0 && on(a, b, c))
        || (d2 == 0.0 && on(a, b, d))
        || (d3 == 0.0 && on(c, d, a))
        || (d4 == 0.0 && on(c, d, b))
}

/// Whether a polygon's screen projection crosses itself, by every pair of edges (for polygons
/// that are not edge-on: the generators make none).
pub fn crosses_itself(vertices: &[DVec3]) -> bool {
    let mut p: Vec<DVec2> = Vec::new();
    for v in vertices {
        let q = DVec2::new(v.x, v.y);
        if p.last() != Some(&q) {
            p.push(q);
        }
    }
    while p.len() > 1 && p[0] == p[p.len() - 1] {
        p.pop();
    }
    let m = p.len();
    (0..m).any(|i| {
        (i + 1..m).any(|j| {
            let (a, b, c, d) = (p[i], p[(i + 1) % m], p[j], p[(j + 1) % m]);
            if j == i + 1 || (i == 0 && j == m - 1) {
                // Consecutive: only running back along each other counts.
                let (s, u, v) = if j == i + 1 { (b, a, d) } else { (a, c, b) };
                (u - s).perp_dot(v - s) == 0.0 && (u - s).dot(v - s) > 0.0
            } else {
                segments_meet(a, b, c, d)
            }
        })
    })
}

/// One scene: the methods against the reference.
fn check(spec: &SceneSpec, refusals: &Cell<u64>) -> Result<(), TestCaseError> {
    let crossing = spec.polygons.iter().position(|p| {
        let n = chiaro::geom::newell_normal(&p.vertices);
        n.z.abs() >= n.x.abs().max(n.y.abs()) && crosses_itself(&p.vertices)
    });
    let scene = match Scene::from_spec(spec) {
        Ok(scene) => scene,
        Err(SceneError::SelfIntersecting { id, .. }) => {
            let p = spec.polygons.iter().find(|p| p.id == id).expect("the polygon named");
            let n = chiaro::geom::newell_normal(&p.vertices);
            let by_pairs = n.z.abs() < n.x.abs().max(n.y.abs()) || crosses_itself(&p.vertices);
            return if by_pairs || n == DVec3::ZERO {
                Ok(())
            } else {
                Err(TestCaseError::fail(format!(
                    "polygon {id:?} refused as self-intersecting, but no two edges meet"
                )))
            };
        }
        Err(_) => return Ok(()),
    };
    if let Some(i) = crossing {
        return Err(TestCaseError::fail(format!(
            "polygon {:?} crosses itself, but the scene was accepted",
            spec.polygons[i].id
        )));
    }
    let (want, depths) = reference(&scene);
    let w = scene.viewport.width as usize;
    let planes: Vec<Option<Plane>> = scene.polygons.iter().map(|p| Plane::newell(&p.vertices)).collect();
    // The centre's point on `g` lies within the side tolerance of `r`'s plane (or the reverse).
    let tie = |at: usize, g: usize, r: usize| {
        let (x, y) = ((at % w) as f64 + 0.5, (at / w) as f64 + 0.5);
        let near = |a: usize, b: usize| match (depths[at][a], planes[b]) {
            (Some(z), Some(pl)) => {
                let p = DVec3::new(x, y, z);
                pl.signed_distance(p).abs() <= 16.0 * side_tolerance(p.abs().max_element().max(pl.d.abs()))
            }
            _ => false,
        };
        // Or the two planes cross within one 1/256-pixel grid step of the centre (their depth
        // difference is linear: |Δz| <= step·|∇Δz|), where coverage on snapped vertices can
        // put the centre in both faces of a silhouette edge.
        let crossing = match (depths[at][g], depths[at][r], planes[g], planes[r]) {
            (Some(zg), Some(zr), Some(pg), Some(pr)) if pg.normal.z != 0.0 && pr.normal.z != 0.0 => {
                let slope = |p: Plane| DVec3::new(-p.normal.x / p.normal.z, -p.normal.y / p.normal.z, 0.0);
                (zg - zr).abs() <= (slope(pg) - slope(pr)).length() / 256.0
            }
            _ => false,
        };
        depths[at][g].is_some() && depths[at][r].is_some() && (near(g, r) || near(r, g) || crossing)
    };
    let compare = |method: &str, got: &[Option<usize>]| -> Result<(), TestCaseError> {
        for (at, (g, r)) in got.iter().zip(&want).enumerate() {
            let ok = g == r || matches!((g, r), (Some(g), Some(r)) if tie(at, *g, *r));
            if !ok {
                let name = |i: &Option<usize>| {
                    i.map_or("the background".to_owned(), |i| format!("{:?}", scene.polygons[i].id))
                };
                return Err(TestCaseError::fail(format!(
                    "{method} at pixel ({}, {}): {}, the reference: {}",
                    at % w,
                    at / w,
                    name(g),
                    name(r)
                )));
            }
        }
        Ok(())
    };
    let ids = |ids: &[u32]| {
        ids.iter().map(|&i| (i != zbuffer::BACKGROUND).then_some(i as usize)).collect::<Vec<_>>()
    };
    let options = zbuffer::Options::default();
    compare("the z-buffer (fast)", &ids(&fast::render(&scene, &options).ids))?;
    compare(
        "the z-buffer (traced)",
        &ids(&zbuffer::render(&scene, &options, &mut OwnColour, &mut NoTrace).ids),
    )?;
    compare("Warnock", &ids(&warnock(&scene, &mut NoTrace).ids))?;
    let analysis = auto::analyse(&scene, &options, &mut NoTrace);
    for (name, path) in [("auto (traced)", Path::Reference), ("auto (fast)", Path::Fastest)] {
        let request = Request { path, ..Request::new(Method::Auto(&analysis)).ids_only() };
        compare(name, &ids(&render(&scene, &request, &mut NoTrace).ids.unwrap_or_default()))?;
    }
    let pf = painter(&scene, &mut NoTrace);
    // At its split bound, or with a pair it could not order, the command line refuses it.
    if pf.report.stats.split_bound_reached || pf.report.stats.unresolved > 0 {
        refusals.set(refusals.get() + 1);
    } else {
        compare("the painter", &ids(&pf.ids))?;
    }
    Ok(())
}

/// A failing scene as a draft corpus case: the reference's picture, to be checked by hand.
fn as_case(spec: &SceneSpec, why: &str, seed: u64) -> String {
    let scene = Scene::from_spec(spec).expect("a failing scene is valid");
    let (want, _) = reference(&scene);
    let w = scene.viewport.width as usize;
    let family = if why.starts_with("Warnock") { "Warnock" } else { "Painter" };
    let mut rows = String::new();
    for row in want.chunks(w) {
        let line: String = row
            .iter()
            .map(|i| i.map_or('.', |i| spec.polygons[i].id.chars().next().unwrap_or('?')))
            .collect();
        let _ = write!(rows, "\"{line}\", ");
    }
    let scene_ron = scenes::scene_ron(spec);
    format!(
        "// A draft from the differential fuzzer: the rows are the brute-force reference's (the nearest\n\
         // polygon covering each centre); check them by hand, then add the case under corpus/hidden/.\n\
         // {why}\n\
         {family}(\n  source: \"differential fuzzer (tests/fuzz/differential.rs), seed {seed}, shrunk by proptest: {}\",\n  \
         scene: {scene_ron},\n  expect: (output: (rows: [{rows}])),\n)\n",
        why.replace('"', "'")
    )
}

#[test]
fn every_method_gives_the_reference_picture_on_hostile_scenes() {
    let budget = Budget::from_env(48);
    let started = Instant::now();
    let (mut inputs, refusals) = (0u64, Cell::new(0u64));
    let mut seed = budget.seed;
    while budget.more(inputs) {
        let mut bytes = [0u8; 32];
        bytes[..8].copy_from_slice(&seed.to_le_bytes());
        let config = Config { cases: BATCH, failure_persistence: None, ..Config::default() };
        let mut runner = TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &bytes));
        let result = runner.run(&scenes::scene(), |spec| check(&spec, &refusals));
        if let Err(TestError::Fail(why, spec)) = result {
            let path =
                write_failure(&format!("differential-seed{seed}.ron"), &as_case(&spec, why.message(), seed));
            panic!("seed {seed}: {}; the shrunk scene is in {}", why.message(), path.display());
        }
        inputs += u64::from(BATCH);
        seed += 1;
    }
    let refused = refusals.get();
    report(
        &format!(
            "differential fuzzer ({refused} refused by the painter: its split bound, or a pair it could not order)"
        ),
        &budget,
        inputs,
        started,
    );
}

/// Every scene the fuzzer once failed on (`tests/fuzz/regressions/`), checked again.
#[test]
fn the_scenes_the_fuzzer_found_stay_right() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fuzz/regressions");
    let mut checked = 0;
    for entry in std::fs::read_dir(&dir).expect("the regressions folder") {
        let path = entry.expect("an entry").path();
        let text = std::fs::read_to_string(&path).expect("a scene file");
        let spec: SceneSpec = chiaro::ron_io::parse_ron(&text, &path).expect("a scene");
        if let Err(e) = check(&spec, &Cell::new(0)) {
            panic!("{}: {e}", path.display());
        }
        checked += 1;
    }
    assert!(checked > 0, "no scene in {}", dir.display());
}
