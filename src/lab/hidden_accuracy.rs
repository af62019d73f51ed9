//! Hidden surfaces, speed against accuracy (issue 9; notes, Hidden Surfaces): a generator of
//! random scenes of growing size, a supersampled reference picture, and the agreement of a
//! method's id buffer with it. `chiaro chart` times the methods on these scenes and draws
//! both.
//!
//! **The scenes** ([`CubeScene`]): `n` cubes, each 12 triangles oriented counter-clockwise
//! from outside (so back-face removal finds the hidden half), at uniformly random screen
//! positions, depths 20 … 200 and rotations (a uniformly random unit quaternion, Shoemake's
//! method), from a fixed 64-bit linear congruential generator: the same scene on every run.
//! The edge is chosen so that the cubes' projected area is about twice the viewport whatever
//! `n` (about two cubes deep on average): the cost grows with `n`, not the depth complexity.
//! Cubes interpenetrate where they meet, so the painter's algorithm must split.
//!
//! **The reference** ([`reference_ids`]): the z-buffer on the same scene scaled 4× in x and y,
//! each pixel resolved to the polygon seen at the **majority** of its 4 × 4 subsamples (at
//! (i + (a + ½)/4, j + (b + ½)/4), a, b = 0 … 3), a tie going to the lower scene index and
//! the background last. A one-sample method then differs from it where its pixel centre
//! sees another polygon than most of the pixel: along edges, where the picture depends on
//! the sampling, and wherever the method is wrong.
//!
//! Rejected: the nearest subsample to the pixel centre as the reference (the centre is the
//! corner of four subsamples, so "nearest" needs a tie rule, and a single sample would not
//! say what most of the pixel shows); a grid of cubes that never overlap (every method would
//! agree, and back-face removal alone would look as good as the depth buffer).

use glam::{DQuat, DVec2, DVec3};

use crate::geom::{centroid, newell_normal};
use crate::hidden::auto::{self, Analysis};
use crate::hidden::frame::PolygonCounts;
use crate::hidden::zbuffer::{self, BACKGROUND, Frame, OwnColour};
use crate::random::Lcg;
use crate::raster::DepthPlane;
use crate::scene::{DepthConvention, Scene, SceneError, SceneSpec};
use crate::trace::{AutoMethod, AutoReason, NoTrace};

/// The random-cubes scene of the hidden-surface chart.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CubeScene {
    /// Cubes (12 triangles each).
    pub cubes: usize,
    /// The viewport is `size` × `size` pixels.
    pub size: u32,
    /// The generator's seed.
    pub seed: u64,
}

/// The 12 triangles of the unit cube's faces, by corner index (corner k has coordinates
/// ±½ from bits 0, 1, 2 of k); oriented outwards by [`CubeScene::spec`].
const CUBE: [[usize; 3]; 12] = [
    [0, 1, 3],
    [0, 3, 2],
    [4, 6, 7],
    [4, 7, 5],
    [0, 4, 5],
    [0, 5, 1],
    [2, 3, 7],
    [2, 7, 6],
    [0, 2, 6],
    [0, 6, 4],
    [1, 5, 7],
    [1, 7, 3],
];

impl CubeScene {
    /// The scene as a spec, its x and y multiplied by `scale` (1 for the scene itself, 4 for
    /// the reference's subsamples); the viewport grows with it.
    pub fn spec(&self, scale: u32) -> SceneSpec {
        let mut rng = Lcg(self.seed);
        let size = f64::from(self.size);
        // n cubes of edge s project to about 1.5 s² each: twice the viewport in all.
        let edge = (size * (2.0 / (1.5 * self.cubes.max(1) as f64)).sqrt()).min(0.4 * size);
        let k = f64::from(scale);
        let mut polygons = Vec::with_capacity(12 * self.cubes);
        let mut colours = Vec::with_capacity(12 * self.cubes);
        for _ in 0..self.cubes {
            let centre =
                DVec3::new(rng.next_f64() * size, rng.next_f64() * size, 20.0 + 180.0 * rng.next_f64());
            // Shoemake's uniform random rotation from three uniforms.
            let (u1, u2, u3) = (rng.next_f64(), rng.next_f64(), rng.next_f64());
            let tau = std::f64::consts::TAU;
            let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
            let q = DQuat::from_xyzw(
                a * (tau * u2).sin(),
                a * (tau * u2).cos(),
                b * (tau * u3).sin(),
                b * (tau * u3).cos(),
            )
            .normalize();
            let colour = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64());
            let corners: Vec<DVec3> = (0..8)
                .map(|i| {
                    let unit = DVec3::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64) - 0.5;
                    let p = centre + q * (unit * edge);
                    DVec3::new(p.x * k, p.y * k, p.z)
                })
                .collect();
            let middle = DVec3::new(centre.x * k, centre.y * k, centre.z);
            for tri in CUBE {
                let mut vertices: Vec<DVec3> = tri.iter().map(|&i| corners[i]).collect();
                if newell_normal(&vertices).dot(centroid(&vertices) - middle) < 0.0 {
                    vertices.swap(1, 2);
                }
                polygons.push(vertices);
                colours.push(colour);
            }
        }
        let side = self.size * scale;
        let mut spec = SceneSpec::from_polygons(side, side, DepthConvention::NearIsSmall, polygons);
        for (p, c) in spec.polygons.iter_mut().zip(colours) {
            p.colour = Some(c);
        }
        spec
    }

    /// The scene; an error only for a viewport the scene format refuses (`size` 0 or above
    /// [`crate::scene::MAX_VIEWPORT`]).
    ///
    /// # Errors
    ///
    /// [`SceneError::Viewport`] when `size` is 0 or above [`crate::scene::MAX_VIEWPORT`].
    pub fn scene(&self) -> Result<Scene, SceneError> {
        Scene::from_spec(&self.spec(1))
    }
}

/// The reference id buffer of the scene `cubes` (see the module docs): a `factor` × `factor`
/// supersampled z-buffer (`factor` at least 1), each pixel the majority id of its subsamples.
/// An error when the scaled viewport is one the scene format refuses.
///
/// # Errors
///
/// [`SceneError::Viewport`] when the scaled viewport is 0 or above [`crate::scene::MAX_VIEWPORT`].
pub fn reference_ids(cubes: &CubeScene, factor: u32) -> Result<Vec<u32>, SceneError> {
    let factor = factor.max(1);
    let big = Scene::from_spec(&cubes.spec(factor))?;
    let frame = zbuffer::fast::render(&big, &zbuffer::Options::default());
    let (w, h) = (cubes.size as usize, cubes.size as usize);
    let f = factor as usize;
    let mut out = Vec::with_capacity(w * h);
    let mut samples = Vec::with_capacity(f * f);
    for j in 0..h {
        for i in 0..w {
            samples.clear();
            for b in 0..f {
                let row = (j * f + b) * w * f;
                samples.extend_from_slice(&frame.ids[row + i * f..row + i * f + f]);
            }
            out.push(majority(&mut samples));
        }
    }
    Ok(out)
}

/// The most frequent value; at equal counts the smallest (so [`BACKGROUND`], the largest id,
/// loses every tie). `BACKGROUND` for no samples.
pub fn majority(samples: &mut [u32]) -> u32 {
    samples.sort_unstable();
    let (mut best, mut best_count) = (BACKGROUND, 0);
    let mut k = 0;
    while k < samples.len() {
        let run = samples[k..].iter().take_while(|&&v| v == samples[k]).count();
        if run > best_count {
            (best, best_count) = (samples[k], run);
        }
        k += run;
    }
    best
}

/// The fraction of pixels where `ids` equals `reference` (1 for empty buffers).
pub fn agreement(ids: &[u32], reference: &[u32]) -> f64 {
    if reference.is_empty() {
        return 1.0;
    }
    ids.iter().zip(reference).filter(|(a, b)| a == b).count() as f64 / reference.len() as f64
}

/// How far a pixel centre may lie from the line where two polygons' planes meet for the
/// two to tie there: one step of the 1/256-pixel grid that coverage is decided on. Coverage is
/// exact on the snapped vertices, depth is the unsnapped plane's, so within a step of where
/// two planes cross, snapping can put the centre on either side of the crossing. At a
/// silhouette edge, a front face and the back face behind it then both cover a centre where
/// the back face's plane is the nearer one: the z-buffer shows the back face there, the
/// painter's (which orders whole polygons, and rightly puts the front face last) the front.
pub const GRID_STEP: f64 = 1.0 / 256.0;

/// Whether polygons `a` and `b` tie at the point (x, y) of the screen: their planes cross
/// within [`GRID_STEP`] of it. Their depth difference is linear in x and y, so that is
/// |z_a − z_b| ≤ GRID_STEP · |∇z_a − ∇z_b|. False if either is edge-on (it has no depth).
pub fn grid_tie(scene: &Scene, a: usize, b: usize, x: f64, y: f64) -> bool {
    let plane = |i: usize| scene.polygons.get(i).and_then(|p| DepthPlane::from_vertices(&p.vertices));
    let (Some(pa), Some(pb)) = (plane(a), plane(b)) else { return false };
    let gradient = DVec2::new(pa.dz_dx - pb.dz_dx, pa.dz_dy - pb.dz_dy).length();
    (pa.at(x, y) - pb.at(x, y)).abs() <= GRID_STEP * gradient
}

/// The pixels where a method's `ids` differ from the z-buffer's.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Differences {
    /// Where both show a polygon and the two tie ([`grid_tie`]): either may show.
    pub ties: usize,
    /// Every other difference: a wrong picture.
    pub wrong: usize,
}

/// How `ids` differ from `zbuffer`, the z-buffer's ids of the same scene.
pub fn differences(scene: &Scene, ids: &[u32], zbuffer: &[u32]) -> Differences {
    let w = scene.viewport.width as usize;
    let mut d = Differences::default();
    for (at, (&got, &want)) in ids.iter().zip(zbuffer).enumerate() {
        if got == want {
            continue;
        }
        let (x, y) = ((at % w) as f64 + 0.5, (at / w) as f64 + 0.5);
        let tie =
            got != BACKGROUND && want != BACKGROUND && grid_tie(scene, got as usize, want as usize, x, y);
        if tie { d.ties += 1 } else { d.wrong += 1 }
    }
    d.wrong += ids.len().abs_diff(zbuffer.len());
    d
}

/// Back-face removal alone: the front faces painted in scene order, each pixel keeping the
/// first face painted there, no depth at all. Exact for one convex solid (what
/// the automatic method choice checks before it takes this path); on other scenes it shows what depth
/// ordering adds.
pub fn back_faces_alone(scene: &Scene) -> Frame {
    let front = crate::hidden::backface::front_faces(scene, &mut NoTrace);
    let order: Vec<usize> = (0..scene.polygons.len()).filter(|&i| front[i]).collect();
    let culled = (scene.polygons.len() - order.len()) as u64;
    // The analysis `auto` would make for one closed convex solid, imposed here (not checked).
    let analysis = Analysis {
        method: AutoMethod::BackFaces,
        reason: AutoReason::ClosedConvex { edges: 0 },
        order,
        counts: PolygonCounts { polygons: scene.polygons.len() as u64, culled, ..PolygonCounts::default() },
    };
    auto::paint(scene, &analysis, &mut OwnColour, &mut NoTrace)
}

/// [`back_faces_alone`] through the z-buffer's fast rasteriser
/// ([`zbuffer::fast::TiledScene::paint_into`], keeping the first face at each pixel): the same
/// ids, untraced, so that it compares with the fast z-buffer.
pub fn back_faces_alone_fast(scene: &Scene) -> Frame {
    let prepared = zbuffer::fast::TiledScene::new(scene, &zbuffer::Options { cull_back_faces: true });
    let mut frame = Frame::new(0, 0, scene.background, 0.0);
    prepared.paint_into(true, &mut frame);
    frame
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn majority_takes_the_most_frequent_and_the_smaller_at_a_tie() {
        assert_eq!(majority(&mut [3, 1, 3, 2]), 3);
        assert_eq!(majority(&mut [5, 2, 5, 2]), 2);
        assert_eq!(majority(&mut [BACKGROUND, BACKGROUND, 7, 7]), 7);
        assert_eq!(majority(&mut [BACKGROUND, BACKGROUND, BACKGROUND, 7]), BACKGROUND);
        assert_eq!(majority(&mut []), BACKGROUND);
    }

    #[test]
    fn the_painter_differs_from_the_z_buffer_only_by_ties_at_a_silhouette_edge() {
        // Triangles 79 and 80 of the chart's 32-cube scene: two faces of one cube that share an
        // edge, one facing the viewer and one facing away, so both cover the pixels beside the
        // edge. By hand from their vertices: the centre (44.5, 116.5) lies about 0.0005 px from
        // the shared edge (36.090, 75.210)–(45.108, 119.487), on the side where the back face's
        // plane is nearer (100.5487 against 100.5501); the back face is nearly edge-on, so its
        // depth changes by several units a pixel. Test (d) finds the back face behind the front
        // face's plane, so the painter paints the front face last; the z-buffer keeps the back
        // face there. The difference is a tie on the 1/256-pixel grid, not a wrong picture.
        let mut scene = CubeScene { cubes: 32, size: 256, seed: 42 }.scene().unwrap();
        scene.polygons = vec![scene.polygons[79].clone(), scene.polygons[80].clone()];
        let z = crate::render::ids(&scene, crate::render::Method::ZBuffer);
        let request =
            crate::render::Request::new(crate::render::Method::Painter(Default::default())).ids_only();
        let painter = crate::render::render(&scene, &request, &mut NoTrace).ids.unwrap();
        let at = 116 * 256 + 44;
        assert_eq!((z[at], painter[at]), (0, 1));
        assert!(grid_tie(&scene, 0, 1, 44.5, 116.5));
        assert_eq!(differences(&scene, &painter, &z), Differences { ties: 1, wrong: 0 });
        // The same pair's order at a centre well away from the shared edge is no tie.
        assert!(!grid_tie(&scene, 0, 1, 30.5, 100.5));
    }

    #[test]
    fn a_difference_away_from_where_two_planes_meet_is_wrong() {
        // Two parallel squares at depths 1 and 5 (their planes never meet): a picture showing
        // the far one where both cover is wrong at every such pixel.
        let scene = Scene::from_ron(
            "(viewport: (width: 4, height: 4), polygons: [(id: \"A\", vertices: [(0,0,1),(4,0,1),(4,4,1),(0,4,1)]), \
             (id: \"B\", vertices: [(0,0,5),(4,0,5),(4,4,5),(0,4,5)])])",
            std::path::Path::new("two-squares.ron"),
        )
        .unwrap();
        let z = vec![0; 16];
        let mut far = z.clone();
        far[5] = 1;
        far[6] = BACKGROUND;
        assert_eq!(differences(&scene, &far, &z), Differences { ties: 0, wrong: 2 });
    }

    #[test]
    fn cube_triangles_face_outwards_so_about_half_are_back_faces() {
        let scene = CubeScene { cubes: 10, size: 64, seed: 1 }.scene().unwrap();
        assert_eq!(scene.polygons.len(), 120);
        let front = crate::hidden::backface::front_faces(&scene, &mut NoTrace);
        // A cube seen from any direction shows 1 to 3 faces: 2 to 6 of its 12 triangles.
        for cube in front.chunks(12) {
            let n = cube.iter().filter(|f| **f).count();
            assert!((2..=6).contains(&n), "{n} front triangles");
        }
    }

    #[test]
    fn one_cube_alone_needs_only_back_face_removal() {
        let cubes = CubeScene { cubes: 1, size: 48, seed: 3 };
        let scene = cubes.scene().unwrap();
        let z = zbuffer::fast::render(&scene, &zbuffer::Options { cull_back_faces: true });
        assert_eq!(back_faces_alone(&scene).ids, z.ids);
        assert_eq!(back_faces_alone_fast(&scene).ids, z.ids);
        // On overlapping cubes both paths paint the same wrong picture.
        let many = CubeScene { cubes: 12, size: 64, seed: 5 }.scene().unwrap();
        assert_eq!(back_faces_alone_fast(&many).ids, back_faces_alone(&many).ids);
        // Against the supersampled reference only edge pixels differ: a pixel whose 16
        // subsamples all see one polygon agrees, and every pixel that differs is one whose
        // subsamples are split (and the cube has edges, so some do).
        let reference = reference_ids(&cubes, 4).unwrap();
        let big = zbuffer::fast::render(&Scene::from_spec(&cubes.spec(4)).unwrap(), &Default::default());
        let (w, mut split, mut differing) = (48, 0, 0);
        for j in 0..w {
            for i in 0..w {
                let sub = |a: usize, b: usize| big.ids[(4 * j + b) * 4 * w + 4 * i + a];
                let unanimous = (0..4).all(|a| (0..4).all(|b| sub(a, b) == sub(0, 0)));
                let k = j * w + i;
                if unanimous {
                    assert_eq!(z.ids[k], sub(0, 0), "pixel ({i}, {j})");
                } else {
                    split += 1;
                }
                differing += usize::from(z.ids[k] != reference[k]);
            }
        }
        assert!(differing > 0 && differing <= split, "{differing} differ, {split} edge pixels");
        let a = agreement(&z.ids, &reference);
        assert_eq!(a, 1.0 - differing as f64 / (w * w) as f64);
    }

    #[test]
    fn the_reference_of_a_scene_at_factor_one_is_its_z_buffer() {
        let cubes = CubeScene { cubes: 6, size: 40, seed: 9 };
        let z = zbuffer::fast::render(&cubes.scene().unwrap(), &zbuffer::Options::default());
        assert_eq!(reference_ids(&cubes, 1).unwrap(), z.ids);
        assert!(CubeScene { cubes: 1, size: 0, seed: 0 }.scene().is_err());
        // Agreement is the share of equal pixels: 3 of 4 here, all of none.
        assert_eq!(agreement(&[1, 2, 3, BACKGROUND], &[1, 2, 0, BACKGROUND]), 0.75);
        assert_eq!(agreement(&[], &[]), 1.0);
    }
}
