//! What the hidden-surface tests compare against, shared by the fuzzers (`tests/fuzz`) and the
//! property tests (`tests/properties/painter.rs`): a brute-force reference picture that trusts
//! none of the methods, and the pinwheel, a cycle no order of whole polygons paints.

use chiaro::raster::{DepthPlane, Outline};
use chiaro::scene::{DepthConvention, Scene};
use glam::DVec3;
use proptest::prelude::*;

/// A coordinate on the quarter-pixel grid in [lo, hi] (exact in binary, so the rasteriser's
/// snapping to 1/256 leaves it as it is).
pub fn q(lo: i32, hi: i32) -> impl Strategy<Value = f64> + Clone {
    (lo * 4..=hi * 4).prop_map(|v| f64::from(v) / 4.0)
}

/// The brute-force reference: the visible polygon at each pixel, and each polygon's depth at
/// each centre it covers.
pub fn reference(scene: &Scene) -> (Vec<Option<usize>>, Vec<Vec<Option<f64>>>) {
    let (w, h) = (scene.viewport.width, scene.viewport.height);
    let prepared: Vec<(Outline, Option<DepthPlane>)> = scene
        .polygons
        .iter()
        .map(|p| (Outline::new(&p.vertices), DepthPlane::from_vertices(&p.vertices)))
        .collect();
    let mut ids = Vec::new();
    let mut depths = Vec::new();
    for y in 0..h {
        for x in 0..w {
            let here: Vec<Option<f64>> = prepared
                .iter()
                .map(|(o, d)| d.filter(|_| o.covers(i64::from(x), i64::from(y))).map(|d| d.at_pixel(x, y)))
                .collect();
            let mut best: Option<(usize, f64)> = None;
            for (i, z) in here.iter().enumerate() {
                let Some(z) = *z else { continue };
                let nearer = |b: f64| match scene.depth {
                    DepthConvention::NearIsSmall => z < b,
                    DepthConvention::NearIsLarge => z > b,
                };
                if best.is_none_or(|(_, b)| nearer(b)) {
                    best = Some((i, z));
                }
            }
            ids.push(best.map(|b| b.0));
            depths.push(here);
        }
    }
    (ids, depths)
}

/// The pinwheel of four bars, each over the next: a cycle no order of whole polygons paints.
pub fn pinwheel() -> impl Strategy<Value = Vec<Vec<DVec3>>> {
    (q(1, 3), q(1, 3), q(0, 2)).prop_map(|(t, s, o)| {
        let bar = |x0: f64, y0: f64, x1: f64, y1: f64, z: [f64; 4]| {
            vec![
                DVec3::new(x0, y0, z[0] + o),
                DVec3::new(x1, y0, z[1] + o),
                DVec3::new(x1, y1, z[2] + o),
                DVec3::new(x0, y1, z[3] + o),
            ]
        };
        let hi = t * 2.0;
        vec![
            bar(0.0, 0.0, 6.0, 2.0, [hi, 0.0, 0.0, hi]),
            bar(4.0, 0.0, 6.0, 6.0, [hi, hi, 0.0, 0.0]),
            bar(0.0, 4.0, 6.0, 6.0, [0.0, hi, hi, 0.0]),
            bar(0.0, 0.0, 2.0, 6.0, [0.0, 0.0, s * 2.0, s * 2.0]),
        ]
    })
}
