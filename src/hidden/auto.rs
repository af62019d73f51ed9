//! The automatic method choice: analyse the scene and take the cheapest hidden-surface method that is
//! exact for it (issue 9, "model no more than a scene needs"; the notes, Hidden Surfaces:
//! back-face removal alone suffices for a single convex solid, and a depth sort needs no
//! splitting when the depth order is already total).
//!
//! The checks, in the order they run, and their trace steps (`Scene(AutoCheck)`, then
//! `Scene(AutoChose)`):
//! 1. **Convex solid** (`ConvexSolid`): back faces are removed (`cull_back_faces`), the drawn
//!    polygons form one closed solid (every edge, compared by its vertices' exact bits, is
//!    traversed once in each direction by two polygons: closed and consistently oriented) and
//!    the solid is convex (every polygon's plane has every vertex of the scene on one side,
//!    within 1e-9 of the scene's size). Then the front faces tile the silhouette without
//!    overlapping and, with the raster's fill rule, cover each pixel centre at most once:
//!    painting them in any order is exact. → [`AutoMethod::BackFaces`].
//! 2. **Depth order** (`DepthOrder`): for every pair of drawn polygons whose screen bounding
//!    boxes (widened by one pixel, for the sub-pixel snapping of the raster) overlap, their
//!    depth extents are strictly separated, after widening each by the depth its plane can
//!    change over one pixel and by a relative 1e-9 for rounding. Sorted farthest first and
//!    painted in that order, the nearer polygon is painted last wherever two cover a pixel,
//!    as the z-buffer's strict test would have it; no two depths can tie, so the tie rule
//!    holds trivially. A conservative test (O(n²) pairs): a scene it refuses may still have a
//!    total order. → [`AutoMethod::Painter`].
//! 3. Otherwise the depth buffer. → [`AutoMethod::ZBuffer`].
//!
//! No depth buffer is allocated for the first two: [`paint`] writes colours and ids only
//! (the [`Frame`]'s `depth` is empty). Both paint through the raster's one walk
//! ([`crate::raster::walk`]), the same pixels as the z-buffer's.
//!
//! Why back faces must be removed for check 1: a drawn back face shares the silhouette edge
//! with a front face, and the raster snaps vertices to 1/256 pixel while depths come from the
//! unsnapped planes; at a centre between the true and the snapped silhouette the two planes
//! cross and the z-buffer shows the back face. Painting front faces only would then differ.
//!
//! Rejected: the painter's full tests (a)–(f) as the check for 2 — they are the algorithm
//! itself, and cost as much as running it; the box test decides in one pass and never splits.

use glam::DVec3;

use crate::geom::Plane;
use crate::hidden::drawn::Drawn;
use crate::hidden::frame::{BACKGROUND, Frame, PolygonCounts};
use crate::hidden::zbuffer::{Options, Shader};
use crate::raster::walk;
use crate::scene::Scene;
use crate::trace::{AutoCheck, AutoMethod, AutoReason, NoTrace, SceneStep, Step, Tracer};

/// What the analysis found: the method and the polygons to paint, in painting order.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// The method chosen.
    pub method: AutoMethod,
    /// The reason of the last check that ran (the one that decided).
    pub reason: AutoReason,
    /// The drawn polygons (not culled, not edge-on) in painting order: scene order for
    /// `BackFaces` and `ZBuffer`, farthest first for `Painter`.
    pub order: Vec<usize>,
    /// The counts of the render: polygons, culled, edge-on.
    pub counts: PolygonCounts,
}

/// A drawn polygon's screen box and depth extent (widened as the module docs say).
#[derive(Debug, Clone, Copy)]
struct Extent {
    index: usize,
    lo: DVec3,
    hi: DVec3,
}

/// Analyses the scene (traced: one `Scene(AutoCheck)` per check run, then `Scene(AutoChose)`).
pub fn analyse<T: Tracer>(scene: &Scene, options: &Options, t: &mut T) -> Analysis {
    let drawn = Drawn::new(scene, options.cull_back_faces, &mut NoTrace);
    let counts = drawn.counts();
    let mut order: Vec<usize> = drawn.polygons().iter().map(|p| p.index).collect();

    let (convex, reason) = convex_solid(scene, options);
    t.emit(|| {
        Step::Scene(SceneStep::AutoCheck {
            check: AutoCheck::ConvexSolid,
            passed: convex,
            reason: reason.clone(),
        })
    });
    let (method, reason) = if convex {
        (AutoMethod::BackFaces, reason)
    } else {
        let (sorted, reason) = depth_order(scene, &drawn);
        let passed = sorted.is_some();
        t.emit(|| {
            Step::Scene(SceneStep::AutoCheck { check: AutoCheck::DepthOrder, passed, reason: reason.clone() })
        });
        if let Some(sorted) = sorted {
            order = sorted;
            (AutoMethod::Painter, reason)
        } else {
            (AutoMethod::ZBuffer, reason)
        }
    };
    t.emit(|| Step::Scene(SceneStep::AutoChose { method }));
    Analysis { method, reason, order, counts }
}

/// Check 1: back faces culled, one closed, consistently oriented, convex solid.
fn convex_solid(scene: &Scene, options: &Options) -> (bool, AutoReason) {
    if !options.cull_back_faces {
        return (false, AutoReason::BackFacesDrawn);
    }
    // All polygons of the scene (front and back) must make the solid.
    let key = |v: DVec3| v.to_array().map(f64::to_bits);
    let mut edges: Vec<([u64; 3], [u64; 3], DVec3, DVec3)> = Vec::new();
    for p in &scene.polygons {
        let n = p.vertices.len();
        for k in 0..n {
            let (a, b) = (p.vertices[k], p.vertices[(k + 1) % n]);
            edges.push((key(a), key(b), a, b));
        }
    }
    edges.sort_by_key(|x| (x.0, x.1));
    for (i, e) in edges.iter().enumerate() {
        if i + 1 < edges.len() && edges[i + 1].0 == e.0 && edges[i + 1].1 == e.1 {
            return (false, AutoReason::InconsistentEdge { from: e.2.to_array(), to: e.3.to_array() });
        }
        if edges.binary_search_by(|x| (x.0, x.1).cmp(&(e.1, e.0))).is_err() {
            return (false, AutoReason::OpenEdge { from: e.2.to_array(), to: e.3.to_array() });
        }
    }
    let scale = scene
        .polygons
        .iter()
        .flat_map(|p| p.vertices.iter())
        .fold(0.0_f64, |m, v| m.max(v.abs().max_element()))
        .max(1.0);
    let tol = 1e-9 * scale;
    // Each vertex once (a closed solid repeats each at every polygon around it).
    let mut vertices: Vec<DVec3> = scene.polygons.iter().flat_map(|p| p.vertices.iter().copied()).collect();
    vertices.sort_by_key(|v| key(*v));
    vertices.dedup_by_key(|v| key(*v));
    for (index, p) in scene.polygons.iter().enumerate() {
        let Some(plane) = Plane::newell(&p.vertices) else { continue };
        // The inner side is the side the other vertices are on; the first one clearly off
        // the plane decides it, and any vertex clearly on the other side breaks convexity.
        let mut side = 0.0;
        for v in &vertices {
            let d = plane.signed_distance(*v);
            if d.abs() <= tol {
                continue;
            }
            if side == 0.0 {
                side = d.signum();
            } else if d.signum() != side {
                return (
                    false,
                    AutoReason::NotConvex { polygon: index, vertex: v.to_array(), distance: d.abs() },
                );
            }
        }
    }
    (true, AutoReason::ClosedConvex { edges: edges.len() / 2 })
}

/// Check 2: the drawn polygons farthest first, or the first pair that overlaps in depth.
fn depth_order(scene: &Scene, drawn: &Drawn<'_>) -> (Option<Vec<usize>>, AutoReason) {
    let mut extents: Vec<Extent> = drawn
        .polygons()
        .iter()
        .map(|p| {
            let (index, plane) = (p.index, p.depth);
            let mut lo = DVec3::splat(f64::INFINITY);
            let mut hi = DVec3::splat(f64::NEG_INFINITY);
            for v in p.vertices {
                // Depth measured so that larger is farther, in either convention.
                let v = DVec3::new(v.x, v.y, scene.depth.far_key(v.z));
                lo = lo.min(v);
                hi = hi.max(v);
            }
            let dz = plane.dz_dx.abs() + plane.dz_dy.abs() + 1e-9 * lo.z.abs().max(hi.z.abs()).max(1e-300);
            Extent { index, lo: lo - DVec3::new(1.0, 1.0, dz), hi: hi + DVec3::new(1.0, 1.0, dz) }
        })
        .collect();
    // Farthest first by the middle of the depth extent; scene order among equals.
    extents.sort_by(|a, b| (b.lo.z + b.hi.z).total_cmp(&(a.lo.z + a.hi.z)).then(a.index.cmp(&b.index)));
    let mut pairs = 0;
    for (i, far) in extents.iter().enumerate() {
        for near in &extents[i + 1..] {
            let boxes = far.lo.x <= near.hi.x
                && near.lo.x <= far.hi.x
                && far.lo.y <= near.hi.y
                && near.lo.y <= far.hi.y;
            if !boxes {
                continue;
            }
            pairs += 1;
            // `far` is painted first: its whole extent must lie strictly beyond `near`'s.
            if far.lo.z <= near.hi.z {
                let (first, second) = (far.index.min(near.index), far.index.max(near.index));
                return (None, AutoReason::DepthOverlap { first, second });
            }
        }
    }
    (Some(extents.iter().map(|e| e.index).collect()), AutoReason::DepthSeparated { pairs })
}

/// Paints the analysis' polygons in its order through the raster's spans, without a depth
/// buffer: `Painter` overwrites (nearer last), `BackFaces` keeps the first polygon painted at
/// a pixel (front faces do not overlap; where a centre were claimed twice, the first listed
/// wins, the tie rule). The frame's `depth` is empty. Not for `ZBuffer`: [`crate::render::render`]
/// with [`Method::Auto`](crate::render::Method::Auto) renders every choice.
pub fn paint<S: Shader, T: Tracer>(scene: &Scene, analysis: &Analysis, shader: &mut S, t: &mut T) -> Frame {
    // The order's polygons, prepared (culled already by the analysis).
    paint_of(scene, &Drawn::new(scene, false, &mut NoTrace), analysis, shader, t)
}

/// [`paint`] with the order's polygons prepared in `drawn` (made with the analysis' culling
/// or none; a polygon of the order not in `drawn` is not painted).
pub(crate) fn paint_of<S: Shader, T: Tracer>(
    scene: &Scene,
    drawn: &Drawn<'_>,
    analysis: &Analysis,
    shader: &mut S,
    t: &mut T,
) -> Frame {
    let width = scene.viewport.width;
    let mut frame: Frame = Frame::blank(width, scene.viewport.height, None, Some(scene.background));
    frame.counts = analysis.counts;
    let keep_first = analysis.method == AutoMethod::BackFaces;
    for polygon in analysis.order.iter().filter_map(|&index| drawn.get(index)) {
        let index = polygon.index;
        let Frame { colour, ids, .. } = &mut frame;
        let (outline, plane) = (polygon.outline(), &polygon.depth);
        walk(scene, index, outline, plane, true, Some((&mut *shader, colour)), t, |x, y, _, _| {
            let at = y as usize * width as usize + x as usize;
            if keep_first && ids[at] != BACKGROUND {
                return None;
            }
            ids[at] = index as u32;
            Some(at)
        });
    }
    frame
}
