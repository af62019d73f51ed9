//! The painter's algorithm: a depth sort with splitting (Newell, Newell and Sancha, 1972), as
//! the notes give it ("Depth Sorts (Painter's Algo)"; Foley, van Dam, Feiner and Hughes,
//! *Computer Graphics*, §15.5.1).
//!
//! The named steps, each a [`PainterStep`]:
//! 1. **Sort** all polygons in order of decreasing depth (`Sorted`): by the far end of the
//!    z-extent, farthest first.
//! 2. For the polygon P at the head of the list, **determine every Q whose z-extent overlaps
//!    P's**: a sweep down the sorted list that stops at the first Q with z_Q max < z_P min, which
//!    passes test (a) for itself and for every Q after it (`Test` with `A`).
//! 3. **Perform the tests** on each such Q, in the notes' order, stopping at the first that
//!    passes (`Test`): (a) z-extents, (b) y-extents, (c) x-extents (extents that touch, within
//!    the side tolerance, do not overlap: the two pieces of a cut share their cut vertices only
//!    up to rounding), (d) P on the far side of Q's
//!    plane, (e) Q on the viewer's side of P's plane, (f) the projections do not overlap (exact,
//!    [`projections_overlap`]) and no pixel centre is painted by both (touching outlines can
//!    share one on their boundary).
//!    - a) every Q passes: **paint** P (`Paint`).
//!    - b) every test fails for some Q: can Q go before P? (d) and (e) with the roles swapped
//!      (notes (10)–(11), `Reversed`). If so, **swap**: Q moves ahead of P and is marked
//!      (`Swap`). If Q has already been swapped (a cycle), or neither order is right (the
//!      polygons interpenetrate), **split** Q by the plane containing P into Q1 and Q2, which
//!      replace Q (`Split`); and repeat step 3.
//!
//! **Which plane splits.** The notes split Q by P's plane; when that plane does not cut Q, P is
//! split by Q's plane ("we have to split either P or Q"), and when neither does (a cycle of
//! polygons that do not interpenetrate), one polygon of the swapped chain (or Q) is split by
//! the plane of another that cuts it. When no plane cuts, P is painted as it is (`Unresolved`).
//!
//! **Termination.** A swap marks a polygon that was not marked, so between two splits there are
//! fewer swaps than entries. A split makes unmarked pieces and clears every mark: a mark says
//! "moving this again means a cycle", and the split may have broken that cycle (kept, a stale
//! mark on a three-polygon cycle cut through one member forbade the order the other two then
//! needed, and one was painted over a nearer one). Splits are bounded by [`split_bound`]
//! (n²/2 + 8 n + 16 for n polygons, at most [`MAX_SPLITS`] = 10 000, or
//! [`PainterOptions::max_splits`]):
//! at the bound the trace says `SplitBoundReached`, `PainterStats::split_bound_reached` is set,
//! and from then on P is painted wherever a split would be needed: a wrong picture, which the
//! command line refuses to hand back (exit 2; corpus `split-bound-reached.ron` shows what the
//! bound does). So the loop ends on every input: cycles, interpenetration, coplanar and
//! degenerate polygons. A piece whose area is below [`SLIVER_AREA`] and that paints no pixel
//! is dropped (`SliverDropped`); one that paints a pixel (a piece of a sliver polygon) is kept.
//!
//! **How many splits.** n random triangles that pierce each other in 64 × 64 pixels need 34,
//! 101 and 447 splits for n = 10, 20, 40 (about 0.3 n²) and more than n²/2 + 8 n + 16 for
//! n = 80 (BENCHMARKS.md, "The algorithms' limits"): a polygon cut by k planes falls into up
//! to k² pieces, so the growth tends to n³. The bound keeps the common scenes (every corpus and
//! stability scene is far below it) and refuses the rest in seconds: [`MAX_SPLITS`].
//!
//! **Ties.** Coplanar polygons (every vertex of each within the side tolerance of the other's
//! plane) are ordered by the scene's one tie rule: at equal depth the polygon listed first
//! wins, so it is painted last; tests (d) and (e) pass for a coplanar pair exactly when P is
//! listed after Q. The initial sort breaks equal depths the same way.
//!
//! **What is painted.** A piece is painted as the pixels of its *source* polygon (the
//! rasteriser's [`Outline`], the same coverage as the z-buffer) that lie on the piece's side of
//! every cut, each cut an exact half-plane test at the pixel centre. So the pieces of a polygon
//! partition its pixels exactly (no pixel lost or doubled along a cut), and colours and normals
//! need no interpolation across the cut: shading reads the source polygon. (Rejected: painting
//! the pieces' own clipped outlines, whose cut vertices the rasteriser snaps to 1/256 pixel and
//! so moves off the source's edges; and interpolating colours with the split recipes, which the
//! source-pixel rule makes unnecessary.)
//!
//! **Cost.** The overlap search is a sweep over the z-sorted list (a `BTreeSet` keyed by the far
//! end of the z-extent), not all pairs: P meets only the polygons whose z-extents overlap its
//! own. Limits: in a scene whose polygons all share one thin depth range (a flat terrain) that
//! sweep still meets most of the list, and tests (b) and (c) reject the pairs one by one.

use std::collections::BTreeSet;

use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

use crate::geom::{Plane, Side, newell_normal, projections_overlap, side_tolerance, split_by_plane_within};
use crate::hidden::zbuffer::{Fragment, Shader};
use crate::raster::{DepthPlane, Outline, for_each_span, for_each_span_in};
use crate::scene::{DepthConvention, Scene};
use crate::trace::{NoTrace, PainterStep, PainterTest, PieceStep, Step, Tracer};

/// Pieces of a split with a smaller area (in square pixels, in 3-D) are dropped as slivers.
pub const SLIVER_AREA: f64 = 1e-9;

/// The side tolerance, [`side_tolerance`]: `SIDE_EPS · (1 + s)`, where s is the magnitude of
/// what is compared, the scale of the rounding in it: for a vertex against another polygon's
/// plane, the larger of the vertex's coordinates and the plane's offset D
/// ([`plane_tolerance`]); for two extents, the two ends compared; for a cut at pixel centres,
/// the terms of its line over the viewport. Never the whole scene's largest coordinate (a
/// triangle far off the screen made extents 20 units apart touch), nor a polygon's own far
/// vertex when its plane is tested against vertices near the screen.
pub use crate::geom::SIDE_EPS;

/// The tolerance of a vertex's signed distance from `plane`: by the vertex's own coordinates
/// and the plane's offset (a polygon's vertex far off the screen loosens nothing for the
/// others).
pub fn plane_tolerance(v: DVec3, plane: &Plane) -> f64 {
    side_tolerance(v.abs().max_element().max(plane.d.abs()))
}

/// `a <= b` up to the rounding of the two.
fn at_most(a: f64, b: f64) -> bool {
    a <= b + side_tolerance(a.abs().max(b.abs()))
}

/// The most splits of any scene. Memory is not what binds (two pieces of about 0.5 kB a
/// split: 10 MB), time is: each split adds pieces that every later P's sweep may meet, so
/// reaching 14 000 splits took 25 s (release build, BENCHMARKS.md).
pub const MAX_SPLITS: usize = 10_000;

/// The most splits for `n` polygons: n²/2 + 8 n + 16, at most [`MAX_SPLITS`]. Triangles that
/// pierce each other need about 0.3 n² up to n = 40, and more than n²/2 + 8n + 16 from n = 80
/// (BENCHMARKS.md): the growth is steeper than quadratic, so the bound refuses such scenes
/// rather than let the sort run for minutes.
pub fn split_bound(n: usize) -> usize {
    n.saturating_mul(n).saturating_div(2).saturating_add(8 * n + 16).min(MAX_SPLITS)
}

/// Options of the depth sort.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct PainterOptions {
    /// The most splits before the sort stops splitting and paints P as it is (`None`: the
    /// [`split_bound`] of the polygon count). A lower bound shows in a small case what the
    /// bound does.
    pub max_splits: Option<usize>,
}

/// A half-plane of the screen, `a x + b y + c >= 0` (or the rest of the screen when
/// `negative`): the side of a cut that a piece keeps, evaluated at pixel centres.
///
/// A centre within `tol` of the line counts as on it, and a centre on the line goes to the
/// side it would be on if moved a hair right (and a smaller hair down): the rasteriser's
/// top-left rule in another form. So the two pieces of a cut partition their polygon's
/// pixels, and pieces of *different* polygons cut along the same line (a cycle broken at the
/// line where two planes meet) never both take a centre on it, whatever the rounding.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Cut {
    pub a: f64,
    pub b: f64,
    pub c: f64,
    pub tol: f64,
    pub negative: bool,
}

impl Cut {
    /// Whether the screen point (x, y) is on the kept side.
    #[inline]
    pub fn keeps(&self, x: f64, y: f64) -> bool {
        let f = self.a * x + self.b * y + self.c;
        let positive = if f > self.tol {
            true
        } else if f < -self.tol {
            false
        } else if self.a.abs() > 1e-12 * self.b.abs() {
            self.a > 0.0
        } else {
            self.b > 0.0
        };
        positive != self.negative
    }
}

/// One entry of the paint order: a polygon of the scene or a piece of one.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PaintedPiece {
    /// The scene polygon it comes from (index into `scene.polygons`).
    pub source: usize,
    /// Its name: the polygon's id, or `Q.1` / `Q.2` for pieces.
    pub name: String,
    /// Its vertices (for a piece, the clipped ones).
    pub vertices: Vec<DVec3>,
    /// The cuts that bound it within its source polygon.
    pub cuts: Vec<Cut>,
}

/// What the depth sort did, counted (always, tracing or not: the `--stats` of `chiaro render`).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct PainterStats {
    /// Tests run, by letter (a)–(f).
    pub tests_run: [usize; 6],
    /// Tests passed, by letter.
    pub tests_passed: [usize; 6],
    /// Reversed tests (d), (e) run.
    pub reversed_run: usize,
    pub swaps: usize,
    pub splits: usize,
    pub slivers_dropped: usize,
    /// Pairs no test, swap or split could order (no plane of either cuts the other): one was
    /// painted as it was, so the picture may be wrong there; `chiaro render` refuses it.
    pub unresolved: usize,
    pub split_bound_reached: bool,
    /// Pieces painted (polygons plus the extra pieces of splits, minus slivers).
    pub painted: usize,
}

/// The list being sorted: one entry per polygon or piece.
struct Entry {
    source: usize,
    name: String,
    vertices: Vec<DVec3>,
    plane: Plane,
    cuts: Vec<Cut>,
    /// The depth extent in "far is large" units (z, or −z for `NearIsLarge`).
    kmin: f64,
    kmax: f64,
    lo: DVec2,
    hi: DVec2,
    swapped: bool,
}

/// The sort key: far end of the z-extent descending, then the later-listed polygon first, then
/// the order of creation.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Key {
    kmax: f64,
    source: usize,
    seq: usize,
}

impl Eq for Key {}
impl Ord for Key {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        o.kmax.total_cmp(&self.kmax).then(o.source.cmp(&self.source)).then(self.seq.cmp(&o.seq))
    }
}
impl PartialOrd for Key {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}

/// Where a test's answer came from, for one pair.
enum Found {
    /// A test passed: P may go before Q.
    Passed,
    /// Every test failed for this Q.
    Conflict(usize),
}

struct Sorter<'s, T: Tracer> {
    scene: &'s Scene,
    entries: Vec<Entry>,
    sorted: BTreeSet<Key>,
    /// The swapped entries, the head of the list last.
    front: Vec<usize>,
    /// Towards the viewer, in screen space.
    view: DVec3,
    bound: usize,
    out: Vec<PaintedPiece>,
    stats: PainterStats,
    t: &'s mut T,
}

/// The depth order of a scene: the pieces to paint, farthest first, and the counts.
pub fn depth_sort<T: Tracer>(scene: &Scene, t: &mut T) -> (Vec<PaintedPiece>, PainterStats) {
    depth_sort_with(scene, &PainterOptions::default(), t)
}

/// [`depth_sort`] with options.
pub fn depth_sort_with<T: Tracer>(
    scene: &Scene,
    options: &PainterOptions,
    t: &mut T,
) -> (Vec<PaintedPiece>, PainterStats) {
    let all: Vec<usize> = (0..scene.polygons.len()).collect();
    depth_sort_of(scene, options, &all, t)
}

/// [`depth_sort_with`] of the polygons `drawn` only (scene indices, in scene order): the
/// others, back faces removed before hidden-surface removal, are neither sorted nor painted.
pub fn depth_sort_of<T: Tracer>(
    scene: &Scene,
    options: &PainterOptions,
    drawn: &[usize],
    t: &mut T,
) -> (Vec<PaintedPiece>, PainterStats) {
    let view = match scene.depth {
        DepthConvention::NearIsSmall => DVec3::NEG_Z,
        DepthConvention::NearIsLarge => DVec3::Z,
    };
    let mut s = Sorter {
        scene,
        entries: Vec::with_capacity(drawn.len()),
        sorted: BTreeSet::new(),
        front: Vec::new(),
        view,
        bound: options.max_splits.unwrap_or_else(|| split_bound(drawn.len())),
        out: Vec::with_capacity(drawn.len()),
        stats: PainterStats::default(),
        t,
    };
    // Step 1: sort by decreasing depth. A polygon edge-on to the screen (no depth plane) is
    // left out, as every method leaves it out: seen as a line it covers no pixel and obscures
    // nothing, while its plane, parallel to the view, has no viewer's side to order by (kept,
    // it could close a false cycle that no split resolves: the fuzzer's seed 82718).
    for &i in drawn {
        let p = &scene.polygons[i];
        if DepthPlane::from_vertices(&p.vertices).is_none() {
            continue;
        }
        let e = s.entry(i, p.id.clone(), p.vertices.clone(), Vec::new());
        s.insert(e);
    }
    if s.t.enabled() {
        let order = s.sorted.iter().map(|k| s.entries[k.seq].name.clone()).collect();
        s.t.step(Step::Painter(PainterStep::Sorted { order }));
    }
    while let Some(p) = s.head() {
        // Steps 2 and 3: find a Q that P may obscure.
        match s.find_conflict(p) {
            Found::Passed => s.paint(p),
            Found::Conflict(q) => s.resolve(p, q),
        }
    }
    (s.out, s.stats)
}

impl<T: Tracer> Sorter<'_, T> {
    fn depth_key(&self, z: f64) -> f64 {
        match self.scene.depth {
            DepthConvention::NearIsSmall => z,
            DepthConvention::NearIsLarge => -z,
        }
    }

    fn entry(&self, source: usize, name: String, vertices: Vec<DVec3>, cuts: Vec<Cut>) -> Entry {
        let (mut kmin, mut kmax) = (f64::INFINITY, f64::NEG_INFINITY);
        let (mut lo, mut hi) = (DVec2::INFINITY, DVec2::NEG_INFINITY);
        for v in &vertices {
            let k = self.depth_key(v.z);
            kmin = kmin.min(k);
            kmax = kmax.max(k);
            lo = lo.min(DVec2::new(v.x, v.y));
            hi = hi.max(DVec2::new(v.x, v.y));
        }
        let plane = self.scene.polygons[source].plane;
        Entry { source, name, vertices, plane, cuts, kmin, kmax, lo, hi, swapped: false }
    }

    fn key(&self, i: usize) -> Key {
        let e = &self.entries[i];
        Key { kmax: e.kmax, source: e.source, seq: i }
    }

    fn insert(&mut self, e: Entry) {
        self.entries.push(e);
        let k = self.key(self.entries.len() - 1);
        self.sorted.insert(k);
    }

    /// The head of the list: the last swapped entry, else the farthest.
    fn head(&self) -> Option<usize> {
        self.front.last().copied().or_else(|| self.sorted.first().map(|k| k.seq))
    }

    /// Takes an entry out of the list.
    fn remove(&mut self, i: usize) {
        if let Some(pos) = self.front.iter().rposition(|&f| f == i) {
            self.front.remove(pos);
        } else {
            let k = self.key(i);
            self.sorted.remove(&k);
        }
    }

    fn paint(&mut self, p: usize) {
        self.remove(p);
        let e = &self.entries[p];
        self.t.emit(|| Step::Painter(PainterStep::Paint { polygon: e.name.clone() }));
        self.out.push(PaintedPiece {
            source: e.source,
            name: e.name.clone(),
            vertices: e.vertices.clone(),
            cuts: e.cuts.clone(),
        });
        self.stats.painted += 1;
    }

    fn trace_test(&mut self, p: usize, q: usize, test: PainterTest, passed: bool, reversed: bool) {
        let n = test as usize;
        if reversed {
            self.stats.reversed_run += 1;
        } else {
            self.stats.tests_run[n] += 1;
            self.stats.tests_passed[n] += usize::from(passed);
        }
        if self.t.enabled() {
            let (p, q) = (self.entries[p].name.clone(), self.entries[q].name.clone());
            self.t.step(Step::Painter(if reversed {
                PainterStep::Reversed { p, q, test, passed }
            } else {
                PainterStep::Test { p, q, test, passed }
            }));
        }
    }

    /// Steps 2–3: the first Q (in list order) for which every test fails, if any.
    fn find_conflict(&mut self, p: usize) -> Found {
        // The swapped entries behind P in the list, nearest the head first.
        let behind: Vec<usize> = self.front.iter().rev().copied().filter(|&f| f != p).collect();
        for q in behind {
            if !self.tests(p, q) {
                return Found::Conflict(q);
            }
        }
        // The sweep down the sorted list: Q with z_Q max >= z_P min.
        let kmin = self.entries[p].kmin;
        let mut cursor: Option<Key> = None;
        loop {
            let next = match cursor {
                None => self.sorted.first().copied(),
                Some(c) => self
                    .sorted
                    .range((std::ops::Bound::Excluded(c), std::ops::Bound::Unbounded))
                    .next()
                    .copied(),
            };
            let Some(k) = next else { return Found::Passed };
            cursor = Some(k);
            let q = k.seq;
            if q == p {
                continue;
            }
            if k.kmax < kmin {
                // Test (a) passes for this Q and every Q after it: the sweep ends.
                self.trace_test(p, q, PainterTest::A, true, false);
                return Found::Passed;
            }
            if !self.tests(p, q) {
                return Found::Conflict(q);
            }
        }
    }

    /// Tests (a)–(f) in order: whether one passes (Q does not obscure P).
    fn tests(&mut self, p: usize, q: usize) -> bool {
        let (ep, eq) = (&self.entries[p], &self.entries[q]);

        let results: [(PainterTest, &dyn Fn() -> bool); 6] = [
            (PainterTest::A, &|| eq.kmax < ep.kmin),
            (PainterTest::B, &|| at_most(eq.hi.y, ep.lo.y) || at_most(ep.hi.y, eq.lo.y)),
            (PainterTest::C, &|| at_most(eq.hi.x, ep.lo.x) || at_most(ep.hi.x, eq.lo.x)),
            (PainterTest::D, &|| self.behind(ep, eq, ep.source >= eq.source)),
            (PainterTest::E, &|| self.in_front(eq, ep, ep.source >= eq.source)),
            (PainterTest::F, &|| {
                !projections_overlap(&ep.vertices, &eq.vertices) && !self.share_a_pixel(ep, eq)
            }),
        ];
        let mut outcome = Vec::with_capacity(6);
        let mut passed = false;
        for (test, run) in results {
            let ok = run();
            outcome.push((test, ok));
            if ok {
                passed = true;
                break;
            }
        }
        for (test, ok) in outcome {
            self.trace_test(p, q, test, ok, false);
        }
        passed
    }

    /// Whether some pixel centre is painted by both entries (each paints its source polygon's
    /// pixels, the rasteriser's coverage, on its side of its cuts). Projections that do not
    /// overlap can still share a pixel: where they touch, the top-left rule can give a centre on
    /// the boundary to both (a vertex of one on an edge of the other: the fuzzer's seed 288450),
    /// and the 1/256-pixel snap can move an edge over a centre. So test (f) passes only when
    /// no pixel is shared, and then the order of the two cannot show.
    fn share_a_pixel(&self, a: &Entry, b: &Entry) -> bool {
        let (w, h) = (self.scene.viewport.width, self.scene.viewport.height);
        // The pieces' boxes, widened by a pixel for the snap, bound the rows both can paint.
        let top = (a.lo.y.max(b.lo.y).floor() - 1.0).clamp(0.0, f64::from(h)) as u32;
        let bottom = (a.hi.y.min(b.hi.y).ceil() + 1.0).clamp(0.0, f64::from(h)) as u32;
        if top >= bottom {
            return false;
        }
        let mut first = Vec::new();
        let outline = Outline::new(&self.scene.polygons[a.source].vertices);
        for_each_span_in(&outline, w, top..bottom, &mut NoTrace, |s| first.push((s.y, s.x_first, s.x_last)));
        if first.is_empty() {
            return false;
        }
        let keeps = |e: &Entry, x: u32, y: u32| {
            let (xc, yc) = (f64::from(x) + 0.5, f64::from(y) + 0.5);
            e.cuts.iter().all(|c| c.keeps(xc, yc))
        };
        let mut shared = false;
        let outline = Outline::new(&self.scene.polygons[b.source].vertices);
        for_each_span_in(&outline, w, top..bottom, &mut NoTrace, |s| {
            let from = first.partition_point(|f| f.0 < s.y);
            for &(y, x0, x1) in first[from..].iter().take_while(|f| f.0 == s.y) {
                shared = shared
                    || (x0.max(s.x_first)..=x1.min(s.x_last)).any(|x| keeps(a, x, y) && keeps(b, x, y));
            }
        });
        shared
    }

    /// The sign of the viewer's side of a plane (0 for a plane edge-on to the screen).
    fn viewer_side(&self, plane: &Plane) -> f64 {
        let s = plane.normal.dot(self.view);
        if s > 0.0 {
            1.0
        } else if s < 0.0 {
            -1.0
        } else {
            0.0
        }
    }

    /// Whether every vertex of `a` lies on `b`'s plane or on its far side from the viewer;
    /// for a coplanar pair, `tie` (the tie rule).
    fn behind(&self, a: &Entry, b: &Entry, tie: bool) -> bool {
        self.one_side(a, b, -1.0, tie)
    }

    /// Whether every vertex of `a` lies on `b`'s plane or on the viewer's side of it; for a
    /// coplanar pair, `tie`.
    fn in_front(&self, a: &Entry, b: &Entry, tie: bool) -> bool {
        self.one_side(a, b, 1.0, tie)
    }

    fn one_side(&self, a: &Entry, b: &Entry, want: f64, tie: bool) -> bool {
        let dist: Vec<(f64, f64)> =
            a.vertices.iter().map(|&v| (b.plane.signed_distance(v), plane_tolerance(v, &b.plane))).collect();
        if dist.iter().all(|(d, eps)| d.abs() <= *eps) {
            return tie;
        }
        let s = self.viewer_side(&b.plane);
        if s == 0.0 {
            return false;
        }
        dist.iter().all(|(d, eps)| want * s * d >= -eps)
    }

    /// Step 3b: every test failed for Q.
    fn resolve(&mut self, p: usize, q: usize) {
        if !self.entries[q].swapped {
            // Notes (10)-(11): can Q be painted before P?
            let (ep, eq) = (&self.entries[p], &self.entries[q]);
            let d = self.behind(eq, ep, eq.source >= ep.source);
            let e = !d && self.in_front(ep, eq, eq.source >= ep.source);
            self.trace_test(p, q, PainterTest::D, d, true);
            if !d {
                self.trace_test(p, q, PainterTest::E, e, true);
            }
            if d || e {
                return self.swap(p, q);
            }
        }
        if self.stats.splits >= self.bound {
            if !self.stats.split_bound_reached {
                self.stats.split_bound_reached = true;
                let splits = self.stats.splits;
                self.t.emit(|| Step::Painter(PainterStep::SplitBoundReached { splits }));
            }
            return self.paint(p);
        }
        // Split Q by P's plane; else P by Q's plane; else Q by the plane of a swapped entry.
        if self.try_split(q, p) || self.try_split(p, q) {
            return;
        }
        if !self.entries[q].swapped {
            // No plane of the pair cuts either: try the order Q, P.
            return self.swap(p, q);
        }
        // A cycle through the swapped chain: any member (or Q) cut by another's plane.
        let mut chain: Vec<usize> = self.front.clone();
        chain.push(q);
        for &x in &chain {
            for &y in &chain {
                if x != y && self.try_split(x, y) {
                    return;
                }
            }
        }
        self.stats.unresolved += 1;
        if self.t.enabled() {
            let (p, q) = (self.entries[p].name.clone(), self.entries[q].name.clone());
            self.t.step(Step::Painter(PainterStep::Unresolved { p, q }));
        }
        self.paint(p)
    }

    fn swap(&mut self, p: usize, q: usize) {
        self.remove(q);
        self.entries[q].swapped = true;
        self.front.push(q);
        self.stats.swaps += 1;
        if self.t.enabled() {
            let (p, q) = (self.entries[p].name.clone(), self.entries[q].name.clone());
            self.t.step(Step::Painter(PainterStep::Swap { p, q }));
        }
    }

    /// Whether a piece of `source` within `cuts` would paint a pixel: a sliver that would (a
    /// needle across a pixel centre, or a piece of a sliver polygon) is kept, or its pixels
    /// would be lost.
    fn owns_a_pixel(&self, source: usize, cuts: &[Cut]) -> bool {
        let (w, h) = (self.scene.viewport.width, self.scene.viewport.height);
        let mut owns = false;
        for_each_span(&Outline::new(&self.scene.polygons[source].vertices), w, h, &mut NoTrace, |span| {
            let yc = f64::from(span.y) + 0.5;
            owns = owns || span.xs().any(|x| cuts.iter().all(|c| c.keeps(f64::from(x) + 0.5, yc)));
        });
        owns
    }

    /// Splits entry `x` by the plane of entry `by` if that plane cuts it; the pieces replace it.
    fn try_split(&mut self, x: usize, by: usize) -> bool {
        let plane = self.entries[by].plane;
        let ex = &self.entries[x];
        let split = split_by_plane_within(&ex.vertices, &plane, |v| plane_tolerance(v, &plane));
        if split.side != Side::Spanning {
            return false;
        }
        self.stats.splits += 1;
        // The screen line where the cutting plane meets x's source plane: on x's plane
        // z = z0 + dz_dx·x + dz_dy·y, so the signed distance is linear in (x, y).
        let n = plane.normal;
        let cut = match DepthPlane::from_vertices(&self.scene.polygons[ex.source].vertices) {
            Some(dp) => {
                let (a, b, c) = (n.x + n.z * dp.dz_dx, n.y + n.z * dp.dz_dy, n.z * dp.z0 + plane.d);
                let (w, h) = (f64::from(self.scene.viewport.width), f64::from(self.scene.viewport.height));
                // The terms of a x + b y + c over the viewport, and of c's own sum.
                let terms = (a * w).abs() + (b * h).abs() + (n.z * dp.z0).abs() + plane.d.abs();
                Cut { a, b, c, tol: side_tolerance(terms), negative: false }
            }
            // An edge-on source covers no pixel: any cut will do.
            None => Cut { a: 0.0, b: 0.0, c: 0.0, tol: 0.0, negative: false },
        };
        // Q.1 is the piece on the far side of the plane from the viewer, Q.2 the near one.
        let far_is_back = self.viewer_side(&plane) >= 0.0;
        let (far, near) = if far_is_back { (&split.back, &split.front) } else { (&split.front, &split.back) };
        let pieces: Vec<(Vec<DVec3>, bool)> = [(far, far_is_back), (near, !far_is_back)]
            .into_iter()
            .map(|(recipe, negative)| (recipe.iter().map(|r| r.point(&ex.vertices)).collect(), negative))
            .collect();
        let (source, base, cuts) = (ex.source, ex.name.clone(), ex.cuts.clone());
        let by_name = self.entries[by].name.clone();
        self.remove(x);
        let mut traced = Vec::new();
        for (k, (verts, negative)) in pieces.into_iter().enumerate() {
            let name = format!("{base}.{}", k + 1);
            let area = newell_normal(&verts).length() / 2.0;
            let mut c = cuts.clone();
            c.push(Cut { negative, ..cut });
            if area < SLIVER_AREA && !self.owns_a_pixel(source, &c) {
                self.stats.slivers_dropped += 1;
                self.t.emit(|| Step::Painter(PainterStep::SliverDropped { polygon: name.clone(), area }));
                continue;
            }
            if self.t.enabled() {
                let vertices = verts.iter().map(|v| (v.x, v.y, v.z)).collect();
                traced.push(PieceStep { polygon: name.clone(), vertices });
            }
            let e = self.entry(source, name, verts, c);
            self.insert(e);
        }
        // The swapped entries are exactly those at the front of the list.
        for &f in &self.front {
            self.entries[f].swapped = false;
        }
        if self.t.enabled() {
            let normal = (n.x, n.y, n.z);
            let polygon = base;
            self.t.step(Step::Painter(PainterStep::Split {
                polygon,
                by: by_name,
                normal,
                d: plane.d,
                pieces: traced,
            }));
        }
        true
    }
}

/// The painter's picture: the polygon (scene index) painted last at each pixel, row-major from
/// the top row, and the depth of that polygon at the pixel centre (the background's depth,
/// +∞ for `NearIsSmall` and −∞ for `NearIsLarge`, where nothing is painted).
#[derive(Debug, Clone, PartialEq)]
pub struct PainterFrame {
    pub ids: Vec<Option<usize>>,
    pub depth: Vec<f64>,
    pub order: Vec<PaintedPiece>,
    pub stats: PainterStats,
}

/// The painter's algorithm: the depth sort, then each piece scan-converted in order over the
/// ones before it (step (c) of the notes' basic functions).
pub fn painter<T: Tracer>(scene: &Scene, t: &mut T) -> PainterFrame {
    painter_with(scene, &PainterOptions::default(), t)
}

/// [`painter`] with options.
pub fn painter_with<T: Tracer>(scene: &Scene, options: &PainterOptions, t: &mut T) -> PainterFrame {
    let (order, stats) = depth_sort_with(scene, options, t);
    let (pieces, depth, _) = paint_pieces(scene, &order, None::<&mut crate::hidden::zbuffer::OwnColour>, t);
    PainterFrame { ids: sources(&order, &pieces), depth, order, stats }
}

/// Paints `order` (farthest first) over the background, unshaded: at each pixel the index in
/// `order` of the piece painted last there, and that piece's depth at the pixel centre. A
/// prefix of the order gives the picture part-way through (the lecture figure's `--step`).
pub fn paint(scene: &Scene, order: &[PaintedPiece]) -> (Vec<Option<usize>>, Vec<f64>) {
    let (pieces, depth, _) =
        paint_pieces(scene, order, None::<&mut crate::hidden::zbuffer::OwnColour>, &mut NoTrace);
    (pieces, depth)
}

/// The scene polygon of each pixel's piece.
fn sources(order: &[PaintedPiece], pieces: &[Option<usize>]) -> Vec<Option<usize>> {
    pieces.iter().map(|k| k.map(|k| order[k].source)).collect()
}

/// The painter's algorithm with a colour stage (shading, `crate::shade::StageShader`): each
/// painted pixel is shaded from its source polygon — the same span and pixel the z-buffer
/// hands its shader, so where the two show the same polygon they show the same colour. A
/// pixel painted over is shaded again (the painter's overdraw). The colours are row-major
/// from the top row, the background where nothing is painted.
pub fn painter_shaded<S: Shader, T: Tracer>(
    scene: &Scene,
    shader: &mut S,
    t: &mut T,
) -> (PainterFrame, Vec<DVec3>) {
    let all: Vec<usize> = (0..scene.polygons.len()).collect();
    painter_of(scene, &PainterOptions::default(), &all, Some(shader), t)
}

/// The painter's algorithm on the polygons `drawn` ([`depth_sort_of`]), shaded when a shader
/// is given (the colours then as [`painter_shaded`] gives them, else empty).
pub fn painter_of<S: Shader, T: Tracer>(
    scene: &Scene,
    options: &PainterOptions,
    drawn: &[usize],
    shader: Option<&mut S>,
    t: &mut T,
) -> (PainterFrame, Vec<DVec3>) {
    let (order, stats) = depth_sort_of(scene, options, drawn, t);
    let (pieces, depth, colour) = paint_pieces(scene, &order, shader, t);
    (PainterFrame { ids: sources(&order, &pieces), depth, order, stats }, colour)
}

/// Paints `order` farthest first: the piece (its index in `order`) and depth at each pixel,
/// and colours when there is a shader (else the colour vector is empty).
fn paint_pieces<S: Shader, T: Tracer>(
    scene: &Scene,
    order: &[PaintedPiece],
    mut shader: Option<&mut S>,
    t: &mut T,
) -> (Vec<Option<usize>>, Vec<f64>, Vec<DVec3>) {
    let (w, h) = (scene.viewport.width, scene.viewport.height);
    let background = match scene.depth {
        DepthConvention::NearIsSmall => f64::INFINITY,
        DepthConvention::NearIsLarge => f64::NEG_INFINITY,
    };
    let mut ids = vec![None; scene.pixel_count()];
    let mut depth = vec![background; scene.pixel_count()];
    let mut colour = if shader.is_some() { vec![scene.background; scene.pixel_count()] } else { Vec::new() };
    let mut outlines: Vec<Option<Outline>> = vec![None; scene.polygons.len()];
    for (k, piece) in order.iter().enumerate() {
        let source = &scene.polygons[piece.source];
        let outline = outlines[piece.source].get_or_insert_with(|| Outline::new(&source.vertices));
        let plane = DepthPlane::from_vertices(&source.vertices);
        if let Some(s) = shader.as_deref_mut() {
            s.begin_polygon(scene, piece.source, t);
        }
        // The spans are not traced here: the paint order is the painter's story.
        for_each_span(outline, w, h, &mut NoTrace, |span| {
            if let Some(s) = shader.as_deref_mut() {
                s.begin_span(scene, span, t);
            }
            let yc = f64::from(span.y) + 0.5;
            for x in span.xs() {
                let xc = f64::from(x) + 0.5;
                if piece.cuts.iter().all(|c| c.keeps(xc, yc)) {
                    let i = span.y as usize * w as usize + x as usize;
                    let z = plane.map_or(background, |dp| dp.at_pixel(x, span.y));
                    ids[i] = Some(k);
                    depth[i] = z;
                    if let Some(s) = shader.as_deref_mut() {
                        let fragment = Fragment { polygon: piece.source, x, y: span.y, z, span };
                        colour[i] = s.shade(scene, &fragment, t);
                    }
                }
            }
        });
    }
    (ids, depth, colour)
}
