//! The painter's test (f): `projections_overlap` is exact for simple polygons, convex or not.
//!
//! The oracle is independent of the ear clipping under test: random star-shaped polygons
//! (vertices at sorted angles around a centre, random radii — simple by construction, and
//! non-convex most of the time) are cut into the fan of triangles from their centre, and two
//! polygons overlap exactly when some pair of fan triangles has an intersection (one clipped
//! by the other's three edges, Sutherland–Hodgman) of positive area.

use chiaro::geom::{projections_overlap, signed_area_xy, triangulate_xy};
use glam::{DVec2, DVec3};
use proptest::prelude::*;

use crate::config;

/// A star-shaped polygon of 3–8 vertices around `c`, counter-clockwise or not. Coordinates are
/// on a 1/8 grid, so touching configurations (shared edges and vertices) come up often.
fn star() -> impl Strategy<Value = (DVec2, Vec<DVec3>)> {
    let q = |lo: i32, hi: i32| (lo * 8..=hi * 8).prop_map(|v| f64::from(v) / 8.0);
    (q(0, 8), q(0, 8), proptest::collection::vec((0u32..64, q(1, 4)), 3..=8), any::<bool>())
        .prop_map(|(cx, cy, mut spokes, reverse)| {
            spokes.sort_by_key(|s| s.0);
            spokes.dedup_by_key(|s| s.0);
            (cx, cy, spokes, reverse)
        })
        // Every angular gap under half a turn: the centre is inside, so the polygon is star-shaped
        // from it and its fan covers it once.
        .prop_filter("star-shaped from its centre", |(_, _, spokes, _)| {
            spokes.len() >= 3
                && (0..spokes.len()).all(|i| (spokes[(i + 1) % spokes.len()].0 + 64 - spokes[i].0) % 64 < 32)
        })
        .prop_map(|(cx, cy, spokes, reverse)| {
            let c = DVec2::new(cx, cy);
            let mut v: Vec<DVec3> = spokes
                .iter()
                .map(|&(a, r)| {
                    let t = f64::from(a) / 64.0 * std::f64::consts::TAU;
                    DVec3::new(cx + r * t.cos(), cy + r * t.sin(), 1.0)
                })
                .collect();
            if reverse {
                v.reverse();
            }
            (c, v)
        })
}

/// The fan of triangles from the centre, each counter-clockwise.
fn fan(c: DVec2, v: &[DVec3]) -> Vec<[DVec2; 3]> {
    (0..v.len())
        .map(|i| {
            let (a, b) = (v[i].truncate(), v[(i + 1) % v.len()].truncate());
            if (a - c).perp_dot(b - c) >= 0.0 { [c, a, b] } else { [c, b, a] }
        })
        .collect()
}

/// The area of the intersection of two counter-clockwise triangles (Sutherland–Hodgman).
fn intersection_area(a: &[DVec2; 3], b: &[DVec2; 3]) -> f64 {
    let mut poly: Vec<DVec2> = a.to_vec();
    for i in 0..3 {
        let (p, q) = (b[i], b[(i + 1) % 3]);
        let inside = |x: DVec2| (q - p).perp_dot(x - p);
        let mut out = Vec::new();
        for k in 0..poly.len() {
            let (s, e) = (poly[k], poly[(k + 1) % poly.len()]);
            let (fs, fe) = (inside(s), inside(e));
            if fs >= 0.0 {
                out.push(s);
            }
            if (fs >= 0.0) != (fe >= 0.0) {
                out.push(s + (e - s) * (fs / (fs - fe)));
            }
        }
        poly = out;
        if poly.is_empty() {
            return 0.0;
        }
    }
    let v: Vec<DVec3> = poly.iter().map(|p| p.extend(0.0)).collect();
    signed_area_xy(&v).abs()
}

proptest! {
    #![proptest_config(config(256))]

    #[test]
    fn overlap_is_exact_for_star_shaped_polygons((ca, a) in star(), (cb, b) in star()) {
        let shared: f64 = fan(ca, &a).iter().flat_map(|ta| fan(cb, &b).into_iter().map(move |tb| intersection_area(ta, &tb))).sum();
        let got = projections_overlap(&a, &b);
        // Areas on the 1/8 grid are far above rounding; a sliver of 1e-9 is a touch.
        prop_assert_eq!(got, shared > 1e-9, "shared area {}; a = {:?}, b = {:?}", shared, a, b);
        prop_assert_eq!(got, projections_overlap(&b, &a));
    }

    #[test]
    fn ear_clipping_keeps_the_area((_, a) in star()) {
        let t = triangulate_xy(&a).expect("a star-shaped polygon is simple");
        let sum: f64 = t.iter().map(|&[i, j, k]| signed_area_xy(&[a[i], a[j], a[k]])).sum();
        let area = signed_area_xy(&a);
        prop_assert!((sum - area).abs() <= 1e-12 * area.abs().max(1.0), "{} vs {}", sum, area);
        for &[i, j, k] in &t {
            prop_assert!(signed_area_xy(&[a[i], a[j], a[k]]) * area > 0.0, "a triangle turning the other way");
        }
    }
}
