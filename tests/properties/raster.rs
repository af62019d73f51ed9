//! Scan conversion: watertight meshes (every pixel of a mesh that tiles the viewport written
//! exactly once, triangles and quadrilaterals alike), and `covers` agreeing with the spans.

use chiaro::raster::{Outline, spans};
use glam::DVec3;
use proptest::prelude::*;

use crate::config;

const W: u32 = 24;
const H: u32 = 16;

/// A jittered grid of (nx + 1) × (ny + 1) points whose outer ring lies outside the viewport,
/// so its cells tile a rectangle that covers it. The jitter (at most 0.2 of a cell) keeps every
/// cell convex, so either diagonal splits it into two triangles that tile it.
fn grid(nx: usize, ny: usize) -> impl Strategy<Value = Vec<Vec<DVec3>>> {
    let n = (nx + 1) * (ny + 1);
    proptest::collection::vec((-0.2f64..0.2, -0.2f64..0.2), n).prop_map(move |jitter| {
        let (cw, ch) = ((f64::from(W) + 4.0) / nx as f64, (f64::from(H) + 4.0) / ny as f64);
        (0..=ny)
            .map(|j| {
                (0..=nx)
                    .map(|i| {
                        let (dx, dy) = jitter[j * (nx + 1) + i];
                        // The outer ring stays on the rectangle [−2, W + 2] × [−2, H + 2].
                        let dx = if i == 0 || i == nx { 0.0 } else { dx * cw };
                        let dy = if j == 0 || j == ny { 0.0 } else { dy * ch };
                        DVec3::new(-2.0 + i as f64 * cw + dx, -2.0 + j as f64 * ch + dy, 0.0)
                    })
                    .collect()
            })
            .collect()
    })
}

/// How many times each pixel is covered by the polygons.
fn coverage(polygons: &[Vec<DVec3>]) -> Vec<u32> {
    let mut count = vec![0u32; (W * H) as usize];
    for p in polygons {
        for s in spans(p, W, H) {
            for x in s.xs() {
                count[(s.y * W + x) as usize] += 1;
            }
        }
    }
    count
}

proptest! {
    #![proptest_config(config(48))]

    #[test]
    fn a_triangle_mesh_tiling_the_viewport_writes_every_pixel_exactly_once(
        g in grid(5, 4),
        diagonals in proptest::collection::vec(any::<bool>(), 20),
        reverse in any::<bool>(),
    ) {
        let mut tris = Vec::new();
        for j in 0..4 {
            for i in 0..5 {
                let (a, b, c, d) = (g[j][i], g[j][i + 1], g[j + 1][i + 1], g[j + 1][i]);
                let mut pair = if diagonals[j * 5 + i] { [vec![a, b, c], vec![a, c, d]] } else { [vec![a, b, d], vec![b, c, d]] };
                if reverse {
                    pair.iter_mut().for_each(|t| t.reverse());
                }
                tris.extend(pair);
            }
        }
        let count = coverage(&tris);
        prop_assert!(count.iter().all(|&c| c == 1), "coverage counts {:?}", count);
    }

    #[test]
    fn a_delaunay_mesh_of_random_points_writes_every_pixel_exactly_once(
        pts in proptest::collection::vec((-2.0f64..26.0, -2.0f64..18.0), 0..40),
    ) {
        use spade::{DelaunayTriangulation, Point2, Triangulation};
        // The corners of a rectangle around the viewport, and random points inside it: the
        // triangles tile the rectangle (its convex hull).
        let mut t: DelaunayTriangulation<Point2<f64>> = DelaunayTriangulation::new();
        for (x, y) in [(-2.0, -2.0), (26.0, -2.0), (26.0, 18.0), (-2.0, 18.0)].into_iter().chain(pts) {
            t.insert(Point2::new(x, y)).unwrap();
        }
        let tris: Vec<Vec<DVec3>> = t
            .inner_faces()
            .map(|f| f.vertices().iter().map(|v| DVec3::new(v.position().x, v.position().y, 0.0)).collect())
            .collect();
        let count = coverage(&tris);
        prop_assert!(count.iter().all(|&c| c == 1), "coverage counts {:?}", count);
    }

    #[test]
    fn a_quadrilateral_mesh_tiling_the_viewport_writes_every_pixel_exactly_once(g in grid(4, 3)) {
        // Jittered cells are quadrilaterals, convex or not: the general (parity) span path.
        let mut quads = Vec::new();
        for j in 0..3 {
            for i in 0..4 {
                quads.push(vec![g[j][i], g[j][i + 1], g[j + 1][i + 1], g[j + 1][i]]);
            }
        }
        let count = coverage(&quads);
        prop_assert!(count.iter().all(|&c| c == 1), "coverage counts {:?}", count);
    }

    #[test]
    fn covers_agrees_with_the_spans_on_every_pixel(
        pts in proptest::collection::vec((-4.0f64..28.0, -4.0f64..20.0), 3..8),
    ) {
        // Any polygon, concave or self-intersecting: the same parity decides both.
        let poly: Vec<DVec3> = pts.iter().map(|&(x, y)| DVec3::new(x, y, 0.0)).collect();
        let mut from_spans = vec![false; (W * H) as usize];
        for s in spans(&poly, W, H) {
            for x in s.xs() {
                prop_assert!(!from_spans[(s.y * W + x) as usize], "a pixel in two spans");
                from_spans[(s.y * W + x) as usize] = true;
            }
        }
        let outline = Outline::new(&poly);
        for y in 0..H {
            for x in 0..W {
                prop_assert_eq!(outline.covers(i64::from(x), i64::from(y)), from_spans[(y * W + x) as usize]);
            }
        }
    }
}
