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
//!    [`projections_overlap`](crate::geom::projections_overlap)) and no pixel centre is painted by both (touching outlines can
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
//! (n²/2 + 8 n + 16 for n polygons drawn, at most [`MAX_SPLITS`] = 10 000, or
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
//! rasteriser's [`Outline`](crate::raster::Outline), the same coverage as the z-buffer) that lie on the piece's side of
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

//!
//! The files: this one the sort's loop and its types; `list.rs` the sorted list and the sweep;
//! `order_tests.rs` tests (a)–(f); `resolve.rs` swap or split; `cut.rs` the split and its
//! screen cut; `paint.rs` the pieces painted.

mod cut;
mod list;
mod order_tests;
mod paint;
mod resolve;

use std::cell::OnceCell;
use std::collections::BTreeSet;

use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

pub use cut::Cut;
pub(crate) use paint::painter_of;
pub use paint::{PainterReport, paint, painter, painter_with};

use crate::geom::{Plane, is_convex_xy, side_tolerance};
use crate::hidden::drawn::{Drawn, DrawnPolygon};
use crate::scene::Scene;
use crate::trace::{NoTrace, PainterStep, Step, Tracer};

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

/// The most splits of any scene. Memory is not what binds (two pieces of about 0.5 kB a
/// split: 10 MB), time is: each split adds pieces that every later P's sweep may meet
/// (BENCHMARKS.md, The algorithms' limits, times a scene that reaches the bound).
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

/// What the depth sort did, counted (always, tracing or not: the painter's report of a render,
/// [`Report::Painter`](crate::render::Report::Painter)).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct PainterStats {
    /// Tests run, by letter (a)–(f).
    pub tests_run: [usize; 6],
    /// Tests passed, by letter.
    pub tests_passed: [usize; 6],
    /// Reversed tests (d), (e) run.
    pub reversed_run: usize,
    /// Times Q was moved ahead of P in the list (step 3b).
    pub swaps: usize,
    /// Polygons (or pieces) divided by another's plane.
    pub splits: usize,
    /// Pieces of splits dropped as slivers (below the sliver area, owning no pixel centre).
    pub slivers_dropped: usize,
    /// Pairs no test, swap or split could order (no plane of either cuts the other): one was
    /// painted as it was, so the picture may be wrong there (a caller should refuse the picture).
    pub unresolved: usize,
    /// Whether the bound on splits was reached (the rest painted as unresolved).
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
    /// Whether its projection is convex (test (f)), found when first asked: once a polygon
    /// or piece.
    convex: OnceCell<bool>,
}

impl Entry {
    /// Whether its projection is convex.
    fn is_convex(&self) -> bool {
        *self.convex.get_or_init(|| is_convex_xy(&self.vertices))
    }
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
    /// The polygons sorted, prepared: each piece is painted as its source's pixels.
    drawn: &'s Drawn<'s>,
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
    depth_sort_of(scene, options, &Drawn::new(scene, false, &mut NoTrace), t)
}

/// [`depth_sort_with`] of the polygons `drawn` only: the others, back faces removed before
/// hidden-surface removal and polygons seen edge-on, are neither sorted nor painted.
pub(crate) fn depth_sort_of<T: Tracer>(
    scene: &Scene,
    options: &PainterOptions,
    drawn: &Drawn<'_>,
    t: &mut T,
) -> (Vec<PaintedPiece>, PainterStats) {
    let view = scene.depth.towards_viewer();
    let n = drawn.polygons().len();
    let mut s = Sorter {
        scene,
        drawn,
        entries: Vec::with_capacity(n),
        sorted: BTreeSet::new(),
        front: Vec::new(),
        view,
        bound: options.max_splits.unwrap_or_else(|| split_bound(n)),
        out: Vec::with_capacity(n),
        stats: PainterStats::default(),
        t,
    };
    // Step 1: sort by decreasing depth. A polygon edge-on to the screen (no depth plane) is
    // not drawn, as every method leaves it out: seen as a line it covers no pixel and obscures
    // nothing, while its plane, parallel to the view, has no viewer's side to order by (kept,
    // it could close a false cycle that no split resolves: the fuzzer's seed 82718).
    for p in drawn.polygons() {
        let e = s.entry(p.index, scene.polygons[p.index].id.clone(), p.vertices.to_vec(), Vec::new());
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

impl<'s, T: Tracer> Sorter<'s, T> {
    /// The drawn polygon an entry was cut from.
    fn source(&self, source: usize) -> &'s DrawnPolygon<'s> {
        self.drawn.get(source).expect("every entry comes from a drawn polygon")
    }
}
