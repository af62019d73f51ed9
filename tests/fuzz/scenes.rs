//! Hostile scenes, as proptest strategies: interpenetrating polygons, cycles of overlap,
//! far-away and huge coordinates, near-planar, concave and self-intersecting polygons,
//! slivers and many vertices, on small viewports and both depth conventions.
//!
//! Coordinates are on the quarter-pixel grid where a shape allows it (exact in binary, so
//! ties are ties); tilted planes, near-planar vertices and rotated cubes are not, on purpose.

use chiaro::scene::{DepthConvention, PLANARITY_TOLERANCE, SceneSpec};
use glam::DVec3;
use proptest::prelude::*;

use crate::reference::{pinwheel, q};

/// A plane z = z0 + ax·x + ay·y over the screen.
fn plane() -> impl Strategy<Value = (f64, f64, f64)> + Clone {
    (q(1, 9), q(-1, 1), q(-1, 1))
}

fn on((z0, ax, ay): (f64, f64, f64), x: f64, y: f64) -> DVec3 {
    DVec3::new(x, y, z0 + ax * x + ay * y)
}

/// The kinds of polygon, each planar unless said otherwise.
fn polygon(w: i32, h: i32) -> impl Strategy<Value = Vec<DVec3>> {
    let point = move || (q(-2, w + 2), q(-2, h + 2), q(0, 10)).prop_map(|(x, y, z)| DVec3::new(x, y, z));
    let triangle = (point(), point(), point()).prop_map(|(a, b, c)| vec![a, b, c]);
    // A parallelogram on a tilted plane.
    let quad = ((q(-2, w), q(-2, h)), (q(1, 8), q(-4, 4)), (q(-4, 4), q(1, 8)), plane()).prop_map(
        |((x, y), (ux, uy), (vx, vy), p)| {
            vec![on(p, x, y), on(p, x + ux, y + uy), on(p, x + ux + vx, y + uy + vy), on(p, x + vx, y + vy)]
        },
    );
    // A star: concave, simple (its angles increase).
    let star = ((q(0, w), q(0, h)), 5usize..=8, (q(1, 3), q(3, 8)), plane()).prop_map(
        |((cx, cy), k, (r1, r2), p)| {
            (0..2 * k)
                .map(|i| {
                    let a = std::f64::consts::PI * i as f64 / k as f64;
                    let r = if i % 2 == 0 { r2 } else { r1 };
                    on(p, cx + r * a.cos(), cy + r * a.sin())
                })
                .collect()
        },
    );
    // Many vertices: a regular polygon.
    let many = ((q(0, w), q(0, h)), 16usize..=96, q(2, 12), plane()).prop_map(|((cx, cy), n, r, p)| {
        (0..n)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / n as f64;
                on(p, cx + r * a.cos(), cy + r * a.sin())
            })
            .collect()
    });
    // A sliver: nearly collinear.
    let sliver = (point(), point(), 0.0f64..1.0, -12i32..-2).prop_map(|(a, b, t, e)| {
        let c = a.lerp(b, t) + DVec3::new(-(b.y - a.y), b.x - a.x, 0.0) * 10f64.powi(e);
        vec![a, b, c]
    });
    // Near-planar: one vertex of a square off its plane by up to the planarity tolerance.
    let near_planar = ((q(-2, w), q(-2, h)), q(2, 10), plane(), 0usize..4, -1.0f64..1.0).prop_map(
        |((x, y), s, p, k, f)| {
            let mut v = vec![on(p, x, y), on(p, x + s, y), on(p, x + s, y + s), on(p, x, y + s)];
            v[k].z += f * PLANARITY_TOLERANCE * s * std::f64::consts::SQRT_2;
            v
        },
    );
    // Far away: one vertex (or the whole polygon, as in issue 16's scene C) off the screen.
    let far =
        (point(), point(), 3u32..=10, any::<bool>(), any::<bool>()).prop_map(|(a, b, e, sign, whole)| {
            let d = if sign { 10f64.powi(e as i32) } else { -(10f64.powi(e as i32)) };
            if whole {
                vec![DVec3::new(d, d, 100.0), DVec3::new(d, 2.0 * d, 100.0), DVec3::new(2.0 * d, d, 100.0)]
            } else {
                vec![a, b, DVec3::new(d, a.y + 1.0, a.z)]
            }
        });
    // Self-intersecting: a bow-tie (refused by validation).
    let bow_tie = (point(), point())
        .prop_map(|(a, b)| vec![a, b, DVec3::new(b.x, a.y, a.z), DVec3::new(a.x, b.y, b.z)]);
    prop_oneof![
        6 => triangle,
        3 => quad,
        2 => star,
        1 => many,
        1 => sliver,
        2 => near_planar,
        1 => far,
        1 => bow_tie,
    ]
}

/// A scene spec with one-letter ids, as a case's picture names them.
pub fn spec(w: u32, h: u32, depth: DepthConvention, polygons: Vec<Vec<DVec3>>) -> SceneSpec {
    let mut spec = SceneSpec::from_polygons(w, h, depth, polygons);
    for (i, p) in spec.polygons.iter_mut().enumerate() {
        let letter = char::from(b'A' + (i % 26) as u8);
        p.id = if i < 26 { letter.to_string() } else { format!("{letter}{}", i / 26) };
    }
    spec
}

/// A hostile scene: up to six polygons of any kind, a pinwheel with extra polygons, or a few
/// rotated cubes.
pub fn scene() -> impl Strategy<Value = SceneSpec> {
    let depth = prop_oneof![3 => Just(DepthConvention::NearIsSmall), 1 => Just(DepthConvention::NearIsLarge)];
    let random = (4u32..=20, 4u32..=20, depth.clone())
        .prop_flat_map(|(w, h, d)| {
            (Just(w), Just(h), Just(d), proptest::collection::vec(polygon(w as i32, h as i32), 1..=6))
        })
        .prop_map(|(w, h, d, ps)| spec(w, h, d, ps));
    let cyclic = (pinwheel(), proptest::collection::vec(polygon(6, 6), 0..=2), depth).prop_map(
        |(mut ps, extra, d)| {
            ps.extend(extra);
            spec(6, 6, d, ps)
        },
    );
    // Off the grid: one to four randomly rotated cubes of 12 triangles, every coordinate an
    // arbitrary double, as the chart's scenes: silhouette edges (a front face and the back
    // face behind it share an edge) and solids that pass through each other.
    let solids = (6u32..=24, 1usize..=4, any::<u64>()).prop_map(|(size, cubes, seed)| {
        let cube = chiaro::lab::hidden_accuracy::CubeScene { cubes, size, seed }.spec(1);
        let polygons = cube.polygons.into_iter().map(|p| p.vertices).collect();
        spec(size, size, DepthConvention::NearIsSmall, polygons)
    });
    prop_oneof![4 => random, 1 => cyclic, 1 => solids]
}

/// A scene as the scene format writes it: only the fields these scenes use, every number
/// as Rust prints it (the shortest text that reads back to the same bits).
pub fn scene_ron(spec: &SceneSpec) -> String {
    let polygons: Vec<String> = spec
        .polygons
        .iter()
        .map(|p| {
            let vs: Vec<String> =
                p.vertices.iter().map(|v| format!("({:?}, {:?}, {:?})", v.x, v.y, v.z)).collect();
            format!("    (id: {:?}, vertices: [{}]),\n", p.id, vs.join(", "))
        })
        .collect();
    let viewer =
        spec.viewer.map_or(String::new(), |v| format!("    viewer: ({:?}, {:?}, {:?}),\n", v.x, v.y, v.z));
    format!(
        "(\n    viewport: (width: {}, height: {}),\n    depth: {:?},\n{viewer}    polygons: [\n{}    ],\n  )",
        spec.viewport.width,
        spec.viewport.height,
        spec.depth,
        polygons.concat()
    )
}
