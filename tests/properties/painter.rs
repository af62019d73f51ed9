//! Three hidden-surface methods, one answer: on random scenes — interpenetrating polygons,
//! cycles of overlap, coplanar ones, both depth conventions — the painter's algorithm (with
//! splitting) and Warnock's subdivision give the z-buffer's polygon-id buffer at every pixel
//! centre.
//!
//! Warnock, the z-buffer and the brute-force reference share coverage (the rasteriser's
//! outline), depth (the plane at the pixel centre, the same bits) and the tie rule, so they
//! must agree exactly. The painter decides no depth at a pixel: it orders whole pieces by
//! tests on their geometry, so where two polygons' depths at a centre are equal up to rounding
//! (they meet there) it may paint the other one last: its one permitted difference, a depth
//! tie within `TIE` of the scene's scale (found at 3000 cases without it). (A pinwheel whose
//! bars cross at a centre once found the z-buffer, then stepping its depth along the span,
//! choosing the other: seed in tests/proptest-regressions/painter.txt.)
//!
//! A failure is shrunk by proptest and printed as a RON scene, ready to paste into a corpus
//! case (`corpus/hidden/painter/<name>.ron`, with the picture worked out by hand).

use chiaro::hidden::painter::painter;
use chiaro::hidden::warnock::warnock;
use chiaro::hidden::zbuffer::{self, OwnColour};
use chiaro::scene::{DepthConvention, Scene, SceneSpec};
use chiaro::trace::NoTrace;
use glam::DVec3;
use proptest::prelude::*;

use crate::config;

#[path = "../fuzz/reference.rs"]
mod reference;
use reference::{pinwheel, q, reference};

/// Depths within this fraction of the scene's scale count as a tie.
const TIE: f64 = 1e-9;

fn point(w: i32, h: i32) -> impl Strategy<Value = DVec3> {
    (q(-2, w + 2), q(-2, h + 2), q(0, 8)).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

/// A triangle, or a parallelogram (planar and convex by construction).
fn polygon(w: i32, h: i32) -> impl Strategy<Value = Vec<DVec3>> {
    prop_oneof![
        (point(w, h), point(w, h), point(w, h)).prop_map(|(a, b, c)| vec![a, b, c]),
        (point(w, h), (q(-6, 6), q(-6, 6), q(-4, 4)), (q(-6, 6), q(-6, 6), q(-4, 4))).prop_map(
            |(a, (ux, uy, uz), (vx, vy, vz))| {
                let (u, v) = (DVec3::new(ux, uy, uz), DVec3::new(vx, vy, vz));
                vec![a, a + u, a + u + v, a + v]
            }
        ),
    ]
}

fn spec(w: u32, h: u32, depth: DepthConvention, polygons: Vec<Vec<DVec3>>) -> SceneSpec {
    let mut spec = SceneSpec::from_polygons(w, h, depth, polygons);
    // Letters, as the pictures of the failure messages name them.
    for (i, p) in spec.polygons.iter_mut().enumerate() {
        p.id = char::from(b'A' + i as u8).to_string();
    }
    spec
}

pub(crate) fn scene() -> impl Strategy<Value = SceneSpec> {
    let depth = prop_oneof![3 => Just(DepthConvention::NearIsSmall), 1 => Just(DepthConvention::NearIsLarge)];
    let random = (4u32..=10, 4u32..=10, depth.clone())
        .prop_flat_map(|(w, h, d)| {
            (Just(w), Just(h), Just(d), proptest::collection::vec(polygon(w as i32, h as i32), 1..=5))
        })
        .prop_map(|(w, h, d, ps)| spec(w, h, d, ps));
    let cyclic = (pinwheel(), depth).prop_map(|(ps, d)| spec(6, 6, d, ps));
    prop_oneof![4 => random, 1 => cyclic]
        // Collinear or repeated vertices: not a valid scene, not this test's business.
        .prop_filter("a valid scene", |s| Scene::from_spec(s).is_ok())
}

pub(crate) fn as_ron(spec: &SceneSpec) -> String {
    ron::ser::to_string_pretty(spec, ron::ser::PrettyConfig::new().struct_names(false))
        .unwrap_or_else(|e| format!("<unprintable: {e}>"))
}

proptest! {
    #![proptest_config(config(48))]

    #[test]
    fn painter_warnock_and_the_z_buffer_agree_at_every_pixel_centre(spec in scene()) {
        let scene = Scene::from_spec(&spec).unwrap();
        let (want, depths) = reference(&scene);
        let scale = 1.0 + spec.polygons.iter().flat_map(|p| p.vertices.iter()).fold(0.0f64, |m, v| m.max(v.abs().max_element()));
        let w = scene.viewport.width as usize;

        // Both cover the centre and their depths there tie up to rounding.
        let tie = |i: usize, got: &Option<usize>, want: &Option<usize>| match (got, want) {
            (Some(g), Some(r)) => match (depths[i][*g], depths[i][*r]) {
                (Some(a), Some(b)) => (a - b).abs() <= TIE * scale,
                _ => false,
            },
            _ => false,
        };

        let zb = zbuffer::render(&scene, &zbuffer::Options::default(), &mut OwnColour, &mut NoTrace);
        for (i, want) in want.iter().enumerate() {
            let got = zb.id_at((i % w) as u32, (i / w) as u32);
            prop_assert_eq!(got, *want, "z-buffer at pixel ({}, {}); the scene as RON:\n{}", i % w, i / w, as_ron(&spec));
        }

        let wn = warnock(&scene, &mut NoTrace);
        for (i, (got, want)) in wn.visible_polygons().zip(&want).enumerate() {
            prop_assert_eq!(got, *want, "Warnock at pixel ({}, {}); the scene as RON:\n{}", i % w, i / w, as_ron(&spec));
        }

        let pf = painter(&scene, &mut NoTrace);
        prop_assert!(!pf.report.stats.split_bound_reached, "split bound reached; the scene:\n{}", as_ron(&spec));
        for (i, (got, want)) in pf.visible_polygons().zip(&want).enumerate() {
            prop_assert!(got == *want || tie(i, &got, want), "painter at pixel ({}, {}): {:?}, the z-buffer's rule: {:?}; the scene as RON:\n{}",
                i % w, i / w, got.map(|g| &scene.polygons[g].id), want.map(|r| &scene.polygons[r].id), as_ron(&spec));
        }
    }

    #[test]
    fn the_painter_terminates_and_its_pieces_partition_each_polygon(spec in scene()) {
        let scene = Scene::from_spec(&spec).unwrap();
        let pf = painter(&scene, &mut NoTrace);
        prop_assert!(pf.report.stats.splits <= chiaro::hidden::painter::split_bound(scene.polygons.len()));
        // Every pixel a polygon covers is painted by exactly one of its pieces, but where a
        // sliver was dropped: a piece under 1e-9 square pixels is thinner than 1e-9 px across
        // the viewport, so only a centre on (within 1e-6 px of) a cut of the polygon's pieces
        // may be painted by none; no pixel is ever painted twice.
        for (s, p) in scene.polygons.iter().enumerate() {
            let on_a_cut = |xc: f64, yc: f64| {
                pf.report.order.iter().filter(|piece| piece.source == s).flat_map(|piece| &piece.cuts).any(|c| {
                    let norm = c.a.hypot(c.b);
                    norm > 0.0 && (c.a * xc + c.b * yc + c.c).abs() <= 1e-6 * norm
                })
            };
            for y in 0..scene.viewport.height {
                for x in 0..scene.viewport.width {
                    if !chiaro::raster::covers(&p.vertices, i64::from(x), i64::from(y)) {
                        continue;
                    }
                    let (xc, yc) = (f64::from(x) + 0.5, f64::from(y) + 0.5);
                    let n = pf.report.order.iter().filter(|piece| piece.source == s && piece.cuts.iter().all(|c| c.keeps(xc, yc))).count();
                    let sliver = n == 0 && pf.report.stats.slivers_dropped > 0 && on_a_cut(xc, yc);
                    prop_assert!(n == 1 || sliver, "polygon {} pixel ({x}, {y}) in {n} pieces; scene:\n{}", p.id, as_ron(&spec));
                }
            }
        }
    }
}
