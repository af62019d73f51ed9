//! Warnock's area subdivision (Warnock, 1969), as the notes give it ("Area Subdivision
//! (Warnock)"; Foley, van Dam, Feiner and Hughes, *Computer Graphics*, §15.7.1).
//!
//! The named steps, each a [`WarnockStep`]:
//! 1. Take an **area** (`Area`): first the whole viewport, then quadrants, with the polygons the
//!    parent area did not find disjoint.
//! 2. **Classify** each polygon against it (`Classify`): surrounding, intersecting, contained or
//!    disjoint ([`AreaPolygon::classify`]).
//! 3. **Decide** (`Decide`), in the notes' order:
//!    - every polygon disjoint: the background;
//!    - exactly one polygon intersecting or contained (no other): background, then that polygon
//!      scan-converted within the area;
//!    - exactly one polygon, surrounding, and no other: its colour;
//!    - a surrounding polygon in front of every other over the whole area: its colour ("in
//!      front" is decided conservatively: its farthest depth at the area's corners is nearer
//!      than each other polygon's nearest possible depth there, from that polygon's plane at
//!      the corners and its own z-extent);
//!    - otherwise **subdivide** into four quadrants (top left, top right, bottom left, bottom
//!      right; an odd side gives the extra pixel to the left or top half).
//! 4. At one pixel, when no case applies, the **depth at the pixel centre** (`CentreDepth` for
//!    each polygon covering it): the nearest wins, and at equal depth the polygon listed first
//!    (the one tie rule of every method).
//!
//! Coverage is the rasteriser's ([`Outline::covers`](crate::raster::Outline::covers)) and depth the plane at the pixel centre
//! ([`DepthPlane::at_pixel`]), exactly as in the z-buffer, so on the same scene the two give the
//! same picture. The recursion is bounded by the pixel size: a 1 × 1 area is never split, so its
//! depth is at most ⌈log2 max(width, height)⌉.
//!
//! The relations are decided on the rasteriser's snapped outline, exactly, for convex and
//! concave polygons alike ([`AreaPolygon`]): a surrounding polygon covers every pixel centre
//! of the area, so filling the area with it is the z-buffer's answer there.
//!
//! Cost: an area stops subdividing as soon as at most one polygon meets it or a surrounding one
//! hides the rest, so areas are visited along the visible edges (about the edges' length in
//! pixels times the depth), not once per pixel; each area classifies only the polygons its
//! parent kept, each by the edges that crossed the parent, and a contained or intersecting
//! polygon alone is filled row by row from its edge crossings. So an n-vertex polygon costs
//! about n per area it reaches, not n² (BENCHMARKS.md, The algorithms' limits, times a circle
//! of many vertices before and after). (Rejected: classifying by bounding boxes only, which calls
//! a triangle "intersecting" every area its hypotenuse passes by and subdivides them all to
//! pixels.)

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::geom::{AreaPolygon, PixelArea, Rect, Relation};
use crate::hidden::drawn::{Drawn, DrawnPolygon};
use crate::hidden::frame::Frame;
use crate::raster::{DepthPlane, Window, each_pixel_in};
use crate::scene::Scene;
use crate::trace::{Decision, NoTrace, Step, Tracer, WarnockStep};

/// What the subdivision did, counted (Warnock's report of a render,
/// [`Report::Warnock`](crate::render::Report::Warnock)).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct WarnockStats {
    /// Areas visited at each recursion depth (index 0: the viewport).
    pub areas_by_level: Vec<usize>,
    /// Decisions taken, by kind, in the order of [`Decision`].
    pub decisions: [usize; 6],
    /// Polygon-against-area classifications made.
    pub classifications: usize,
}

/// Past this many edges a polygon is classified in each area by the edges that crossed the
/// enclosing one only; below it, by all of them (no list to keep).
const MANY_EDGES: usize = 16;

/// A polygon still in the running for an area: its place in the drawn list, its relation to the enclosing area,
/// and for a polygon of many vertices the edges that crossed that area (`None`: every edge).
type Candidate = (usize, Relation, Option<Vec<u32>>);

/// A drawn polygon with what Warnock's areas ask of it, prepared once.
struct WarnockPolygon<'d, 's> {
    polygon: &'d DrawnPolygon<'s>,
    area: AreaPolygon,
    /// Every edge: what a small polygon is classified by in every area.
    edges: Vec<u32>,
    /// Its z-extent in "far is large" units.
    kmin: f64,
}

#[derive(Debug, Clone, Copy)]
struct Area {
    x: u32,
    y: u32,
    w: u32,
    h: u32,
    level: u32,
}

/// Warnock's algorithm on a scene: the frame's ids are the visible polygon (scene index) at
/// each pixel, its depth that polygon's at the pixel centre (+∞ for `NearIsSmall`, −∞ for
/// `NearIsLarge` where the background shows); it holds no colour.
pub fn warnock<T: Tracer>(scene: &Scene, t: &mut T) -> Frame<DVec3, WarnockStats> {
    warnock_of(scene, &Drawn::new(scene, false, &mut NoTrace), t)
}

/// Warnock's algorithm on the polygons `drawn` only: the others, back faces removed before
/// hidden-surface removal and polygons seen edge-on, are never classified. The frame's counts
/// are left to the caller, who made `drawn`.
pub(crate) fn warnock_of<T: Tracer>(
    scene: &Scene,
    drawn: &Drawn<'_>,
    t: &mut T,
) -> Frame<DVec3, WarnockStats> {
    let convention = scene.depth;
    let key = move |z: f64| convention.far_key(z);
    let background = convention.farthest();
    let prepared: Vec<WarnockPolygon> = drawn
        .polygons()
        .iter()
        .map(|polygon| {
            let area = AreaPolygon::new(polygon.outline().fixed());
            WarnockPolygon {
                polygon,
                edges: area.all_edges(),
                area,
                kmin: polygon.vertices.iter().map(|v| key(v.z)).fold(f64::INFINITY, f64::min),
            }
        })
        .collect();
    let (vw, vh) = (scene.viewport.width, scene.viewport.height);
    let mut frame: Frame<DVec3, WarnockStats> = Frame::blank(vw, vh, Some(background), None);
    let name = |k: usize| scene.polygons[prepared[k].polygon.index].id.clone();
    let root = Area { x: 0, y: 0, w: vw, h: vh, level: 0 };
    // Each area with its candidates: each with its relation to the enclosing area and, for a
    // polygon of many vertices, the edges that crossed it (`None`: every edge). A polygon
    // surrounding an area surrounds its quadrants.
    let all = (0..prepared.len()).map(|k| (k, Relation::Intersecting, None)).collect();
    let mut stack: Vec<(Area, Vec<Candidate>)> = vec![(root, all)];
    // A pixel-level decision's row crossings, one buffer for every pixel (no allocation per test).
    let mut crossings = Vec::new();
    while let Some((area, candidates)) = stack.pop() {
        // Step 1: the area.
        let Area { x, y, w, h, level } = area;
        t.emit(|| Step::Warnock(WarnockStep::Area { x, y, width: w, height: h, level }));
        let stats = &mut frame.report;
        if stats.areas_by_level.len() <= level as usize {
            stats.areas_by_level.resize(level as usize + 1, 0);
        }
        stats.areas_by_level[level as usize] += 1;
        // Step 2: classify.
        let rect = Rect { x0: f64::from(x), y0: f64::from(y), x1: f64::from(x + w), y1: f64::from(y + h) };
        let pixels = PixelArea { x0: x, y0: y, x1: x + w, y1: y + h };
        let mut kept: Vec<(usize, Relation)> = Vec::new();
        let mut crossing: Vec<Option<Vec<u32>>> = Vec::new();
        let mut edges = Vec::new();
        for (k, parent, from) in &candidates {
            let (k, p) = (*k, &prepared[*k]);
            edges.clear();
            let relation = match parent {
                Relation::Surrounding => Relation::Surrounding,
                _ => p.area.classify(from.as_deref().unwrap_or(&p.edges), &pixels, &mut edges),
            };
            stats.classifications += 1;
            t.emit(|| Step::Warnock(WarnockStep::Classify { polygon: name(k), relation }));
            if relation != Relation::Disjoint {
                kept.push((k, relation));
                crossing.push((p.edges.len() > MANY_EDGES).then(|| edges.clone()));
            }
        }
        // Step 3: decide.
        let fill = |frame: &mut Frame<DVec3, WarnockStats>, k: usize, only_covered: bool| {
            let p = prepared[k].polygon;
            let (id, dp) = (p.index as u32, p.depth);
            let mut set = |k: u32, j: u32| {
                let at = j as usize * vw as usize + k as usize;
                frame.ids[at] = id;
                frame.depth[at] = dp.at_pixel(k, j);
            };
            if only_covered {
                // The polygon's pixels within the area.
                each_pixel_in(p.outline(), Window { columns: x..x + w, rows: y..y + h }, set);
            } else {
                (y..y + h).for_each(|j| (x..x + w).for_each(|k| set(k, j)));
            }
        };
        let decision = if kept.is_empty() {
            (Decision::AllDisjoint, None)
        } else if kept.len() == 1 && kept[0].1 != Relation::Surrounding {
            fill(&mut frame, kept[0].0, true);
            (Decision::OneInside, Some(kept[0].0))
        } else if kept.len() == 1 {
            fill(&mut frame, kept[0].0, false);
            (Decision::OneSurrounding, Some(kept[0].0))
        } else if let Some(s) = surrounding_in_front(&kept, &prepared, &rect, key) {
            fill(&mut frame, s, false);
            (Decision::SurroundingInFront, Some(s))
        } else if w == 1 && h == 1 {
            // Step 4: the depth at the pixel centre; strict `<` keeps the first-listed at a tie.
            let mut best: Option<(usize, f64)> = None;
            for &(k, _) in &kept {
                let p = prepared[k].polygon;
                if !p.outline().covers_with(i64::from(x), i64::from(y), &mut crossings) {
                    continue;
                }
                let z = p.depth.at_pixel(x, y);
                t.emit(|| Step::Warnock(WarnockStep::CentreDepth { polygon: name(k), z }));
                if best.is_none_or(|(_, b)| key(z) < key(b)) {
                    best = Some((k, z));
                }
            }
            if let Some((k, z)) = best {
                let at = y as usize * vw as usize + x as usize;
                frame.ids[at] = prepared[k].polygon.index as u32;
                frame.depth[at] = z;
            }
            (Decision::PixelCentre, best.map(|b| b.0))
        } else {
            (Decision::Subdivide, None)
        };
        frame.report.decisions[decision.0 as usize] += 1;
        t.emit(|| Step::Warnock(WarnockStep::Decide { decision: decision.0, polygon: decision.1.map(name) }));
        if decision.0 == Decision::Subdivide {
            let ids: Vec<Candidate> =
                kept.iter().zip(crossing).map(|(&(i, relation), edges)| (i, relation, edges)).collect();
            let (wl, ht) = (w - w / 2, h - h / 2);
            let quads = [
                Area { x, y, w: wl, h: ht, level: level + 1 },
                Area { x: x + wl, y, w: w - wl, h: ht, level: level + 1 },
                Area { x, y: y + ht, w: wl, h: h - ht, level: level + 1 },
                Area { x: x + wl, y: y + ht, w: w - wl, h: h - ht, level: level + 1 },
            ];
            // Pushed last to first, so the top-left quadrant is taken next.
            for q in quads.into_iter().rev().filter(|q| q.w > 0 && q.h > 0) {
                stack.push((q, ids.clone()));
            }
        }
    }
    frame
}

/// The surrounding polygon nearest at the area's corners, if it is in front of every other
/// kept polygon over the whole area (see the module docs); `None` otherwise.
fn surrounding_in_front(
    kept: &[(usize, Relation)],
    prepared: &[WarnockPolygon],
    rect: &Rect,
    key: impl Fn(f64) -> f64,
) -> Option<usize> {
    let corners = rect.corners();
    let far =
        |dp: &DepthPlane| corners.iter().map(|c| key(dp.at(c.x, c.y))).fold(f64::NEG_INFINITY, f64::max);
    let (s, s_far) = kept
        .iter()
        .filter(|k| k.1 == Relation::Surrounding)
        .map(|&(k, _)| (k, far(&prepared[k].polygon.depth)))
        .min_by(|a, b| a.1.total_cmp(&b.1))?;
    let in_front = kept.iter().filter(|k| k.0 != s).all(|&(k, _)| {
        let p = &prepared[k];
        let dp = p.polygon.depth;
        let near_plane = corners.iter().map(|c| key(dp.at(c.x, c.y))).fold(f64::INFINITY, f64::min);
        s_far < p.kmin.max(near_plane)
    });
    in_front.then_some(s)
}
