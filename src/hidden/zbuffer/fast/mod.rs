//! The z-buffer's fast path: the same pixels and the same id buffer as the traced reference
//! ([`super::render`] with [`OwnColour`](super::OwnColour)), untraced, for speed.
//!
//! What it takes (figures in BENCHMARKS.md, `## Z-buffer`):
//! - **per-row spans from the edges**: a triangle's rows are found from its three edges by
//!   exact integer edge walking on the 1/256-pixel grid (the quotient and remainder of each
//!   edge's crossing carried from row to row, no division per row), instead of testing every
//!   pixel of its bounding box; other polygons use the general [`Outline`] spans;
//! - **depth evaluated directly on the plane** at every centre, z = row(y) + dz_dx·(x + ½):
//!   no carried chain, so the span loop vectorises;
//! - **a branch-free depth select** (`std::hint::select_unpredictable`) for depth and id;
//! - **flat arrays, no allocation and no bounds check per pixel**: each span is one pair of
//!   sub-slices of the depth and id buffers, walked with `zip`;
//! - **tiles of 64 rows**: the polygons are binned by the rows they reach, and each tile is
//!   drawn whole (every polygon that reaches it, in scene order) while its depths and ids stay
//!   in cache; a large polygon no longer streams the whole frame through memory;
//! - **small triangles by their edge functions**: a triangle at most 16 pixels wide and 128
//!   tall is tested at 16 column centres a row, three integer edge functions in vector lanes
//!   stepped down the rows (`Tile::small_triangle`; half-space rasterisation, Pineda 1988):
//!   no edge walk, no division and no branch per row, and the top-left rule at every tie
//!   (in the AVX-512 copy only);
//! - **short spans as vector steps** and **hidden blocks skipped**: a span of up to 16 pixels
//!   is one or two 8-lane steps (`lanes::test_span`), the lanes past its end given a NaN depth, which
//!   fails every test, so that the new depth is one min a lane and no mask is needed; a longer
//!   one goes by 64-pixel blocks, each with a farthest stored depth, and skips a block it
//!   cannot be nearer in anywhere (`Tile::span_by_blocks`: one level of hierarchical z);
//! - **a runtime-dispatched wider-vector copy** of the same safe code (AVX-512F, else AVX2,
//!   else the baseline), chosen once per tile by `is_x86_feature_detected!`: the same bits,
//!   since Rust never contracts a multiply and an add;
//! - **bands**: [`TiledScene::render_bands`] splits the tiles into horizontal bands, one per thread; a
//!   pixel belongs to exactly one band, so the result is the same as on one thread.
//!
//! The colour image is looked up after a tile's depth tests from its id buffer (each pixel the
//! visible polygon's own colour, which is what the reference path gives without lights), in
//! the frame's colour type ([`Pixel`]): the reference's f64 RGB, or RGBA8 as a display holds it
//! (4 bytes a pixel to write instead of 24). What each of these choices gained, measured when
//! it was made: BENCHMARKS.md, "The fast path's design choices".
//! Triangles with a vertex beyond ±2^15 pixels take the general span path (whose i128
//! arithmetic cannot overflow); the coverage is the same either way.
//!
//! The files: this one prepares the tiles and splits the frame into bands; `dispatch.rs` holds
//! the run-time choice of a compiled copy (the only `unsafe` of the crate) and the tile loop;
//! `tile.rs` a tile's buffers and its block-skipping spans; `edge_functions.rs` the small
//! triangles; `lanes.rs` the vector depth test. The triangles' integer edge walk is
//! `raster/triangle.rs`, beside the general [`Outline`] and tested against it.

mod dispatch;
mod edge_functions;
mod lanes;
mod tile;

use glam::DVec3;

use super::{BACKGROUND, Frame, Options, Rgba8, Stats, ZFrame, initial_depth, rgba8};
use crate::hidden::drawn::{DrawnPolygon, Fate};
use crate::hidden::frame::PolygonCounts;
use crate::raster::triangle::{TriangleSpans, first_row, sorted_by_y};
use crate::raster::{DepthPlane, Outline, for_each_span_in, snap};
use crate::scene::{DepthConvention, Scene};
use crate::trace::NoTrace;
use tile::Tile;

/// Rows per tile: at 1920 pixels a row, a tile's depths and ids (1.5 MB) stay in cache (a
/// core's L2 of 1 or 2 MB and the shared L3) while all the polygons that reach it are drawn,
/// instead of each large polygon streaming the whole frame through memory. (Tiles of 960
/// columns, within a 1 MB L2, measured no faster.)
const TILE_ROWS: u32 = 64;

/// The pixels of a row block of the tile's farthest depths ([`Tile::span_by_blocks`]).
const BLOCK: usize = 64;

/// The guard band of the integer triangle path, in pixels: snapped coordinates below 2^23
/// fixed-point units fit i32, and i64 products of them cannot overflow.
const GUARD: f64 = 32768.0;

/// A polygon as a tile holds it: a copy, so that a tile's polygons lie side by side in
/// memory (walking a tile's indices into a scene-wide list missed the cache on every
/// polygon: a third of the 100 000 small triangles' time). 56 bytes.
#[derive(Debug, Clone, Copy)]
struct TileEntry {
    plane: DepthPlane,
    shape: TileShape,
    /// The polygon's index in the scene.
    id: u32,
}

#[derive(Debug, Clone, Copy)]
enum TileShape {
    /// Three snapped vertices, sorted from the top down (by y).
    Triangle([[i32; 2]; 3]),
    /// A general polygon: its index in `TiledScene::outlines`.
    General(u32),
}

/// A scene prepared for repeated fast renders (snapping, planes and culling done once).
#[derive(Debug, Clone)]
pub struct TiledScene {
    width: u32,
    height: u32,
    convention: DepthConvention,
    background: DVec3,
    /// For each tile of [`TILE_ROWS`] rows, the polygons whose rows reach it, in the
    /// prepared order (scene order, or the order given to [`ordered`](Self::ordered)).
    tiles: Vec<Vec<TileEntry>>,
    /// The outlines of the polygons that are not triangles in the guard band.
    outlines: Vec<Outline>,
    /// Each scene polygon's own colour, f64 and 8-bit (the two palettes a frame's colour is
    /// looked up in), then the background's: the background id clamped to the last entry
    /// finds it without a branch ([`look_up`]).
    colours: Vec<DVec3>,
    colours8: Vec<Rgba8>,
    counts: PolygonCounts,
    vectors: Vectors,
}

/// Which compiled copy of the tile loop a render runs.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Vectors {
    /// The widest the processor has, chosen at run time: AVX-512F, else AVX2, else the
    /// baseline.
    #[default]
    Widest,
    /// The baseline build's own code (SSE2 on x86-64): what a plain release build runs without
    /// the dispatched copies. The same pixels; for comparison.
    Baseline,
}

/// The colour types a fast frame can hold: [`DVec3`] (f64 RGB, the reference's) or [`Rgba8`]
/// (8-bit, as a display or PNG holds it: a quarter of the bytes to write per pixel).
pub trait Pixel: Copy + Send + Sync + 'static {
    /// The prepared scene's palette in this type: each polygon's own colour, then the
    /// background.
    fn palette(prepared: &TiledScene) -> &[Self];
}

impl Pixel for DVec3 {
    fn palette(prepared: &TiledScene) -> &[DVec3] {
        &prepared.colours
    }
}

impl Pixel for Rgba8 {
    fn palette(prepared: &TiledScene) -> &[Rgba8] {
        &prepared.colours8
    }
}

impl TiledScene {
    /// Prepares `scene`: back faces removed when asked, edge-on polygons dropped. Each polygon
    /// is prepared as the pipeline's first step prepares it (`DrawnPolygon::prepare`) and
    /// added to the tiles in the same pass, with its palette entry: a second pass over the
    /// scene's polygons (or over a list of them prepared first, `hidden::drawn::Drawn`) missed
    /// the cache (BENCHMARKS.md, "The drawn polygons").
    pub fn new(scene: &Scene, options: &Options) -> TiledScene {
        let counts = PolygonCounts { polygons: scene.polygons.len() as u64, ..PolygonCounts::default() };
        let mut prepared = TiledScene::empty(scene, counts);
        for (i, p) in scene.polygons.iter().enumerate() {
            prepared.colours.push(p.colours[0]);
            let fate = DrawnPolygon::prepare(scene, i, options.cull_back_faces, &mut NoTrace);
            prepared.counts.count(&fate);
            if let Fate::Drawn(polygon) = fate {
                prepared.add(polygon);
            }
        }
        prepared.finish_palettes();
        prepared
    }

    /// Prepares the polygons `order` (scene indices, culled already; an edge-on one is left
    /// out) in that order, each as the pipeline's first step prepares it, for
    /// [`paint_into`](Self::paint_into); `counts` are the counts reported (`hidden::auto`'s).
    pub(crate) fn ordered(scene: &Scene, order: &[usize], counts: PolygonCounts) -> TiledScene {
        let mut prepared = TiledScene::empty(scene, counts);
        prepared.colours.extend(scene.polygons.iter().map(|p| p.colours[0]));
        prepared.finish_palettes();
        for &i in order {
            if let Fate::Drawn(polygon) = DrawnPolygon::prepare(scene, i, false, &mut NoTrace) {
                prepared.add(polygon);
            }
        }
        prepared
    }

    /// No polygon and no palette yet, the tiles reserved for an even share of the scene's.
    fn empty(scene: &Scene, counts: PolygonCounts) -> TiledScene {
        let height = scene.viewport.height;
        let count = height.div_ceil(TILE_ROWS) as usize;
        let share = scene.polygons.len() / count.max(1);
        TiledScene {
            width: scene.viewport.width,
            height,
            convention: scene.depth,
            background: scene.background,
            tiles: (0..count).map(|_| Vec::with_capacity(share + share / 4)).collect(),
            outlines: Vec::new(),
            colours: Vec::with_capacity(scene.polygons.len() + 1),
            colours8: Vec::new(),
            counts,
            vectors: Vectors::Widest,
        }
    }

    /// The background after the polygons' own colours, and the 8-bit palette from the f64 one
    /// in one tight loop (converted polygon by polygon in the scene's pass, a call each: a
    /// fifth of the preparation).
    fn finish_palettes(&mut self) {
        self.colours.push(self.background);
        self.colours8 = self.colours.iter().map(|&c| rgba8(c)).collect();
    }

    /// The same prepared scene, rendered by the copy of the tile loop `vectors` names.
    pub fn with_vectors(self, vectors: Vectors) -> TiledScene {
        TiledScene { vectors, ..self }
    }

    /// Adds a drawn polygon to the tiles its rows reach.
    fn add(&mut self, polygon: DrawnPolygon<'_>) {
        let (vertices, plane, id) = (polygon.vertices, polygon.depth, polygon.index as u32);
        let inside = vertices.iter().all(|v| v.x.abs() < GUARD && v.y.abs() < GUARD);
        let (shape, rows) = if vertices.len() == 3 && inside {
            // Within the guard band a snapped coordinate is below 2^23: i32 holds it.
            let at = |k: usize| [snap(vertices[k].x) as i32, snap(vertices[k].y) as i32];
            let v = sorted_by_y([at(0), at(1), at(2)]);
            let clip = |j: i64| j.clamp(0, i64::from(self.height)) as u32;
            let rows = clip(first_row(v[0][1].into()))..clip(first_row(v[2][1].into()));
            (TileShape::Triangle(v), rows)
        } else {
            let outline = polygon.into_outline();
            let rows = outline.rows(self.height);
            self.outlines.push(outline);
            (TileShape::General(self.outlines.len() as u32 - 1), rows)
        };
        if !rows.is_empty() {
            let entry = TileEntry { plane, shape, id };
            let tiles = (rows.start / TILE_ROWS) as usize..=((rows.end - 1) / TILE_ROWS) as usize;
            for tile in &mut self.tiles[tiles] {
                tile.push(entry);
            }
        }
    }

    /// Renders into `frame` (resized to this scene; its buffers are reused).
    pub fn render_into<C: Pixel>(&self, frame: &mut ZFrame<C>) {
        self.render_bands_into(1, frame);
    }

    /// Paints the polygons in their prepared order by the same spans, **without a depth
    /// buffer** (`frame.depth` is left empty): each polygon overwrites the ones before it, or,
    /// with `keep_first`, fills only the pixels no polygon has taken yet. Exact only when the
    /// order makes it so (`hidden::auto` decides that).
    pub fn paint_into(&self, keep_first: bool, frame: &mut Frame) {
        frame.width = self.width;
        frame.height = self.height;
        frame.depth.clear();
        frame.ids.clear();
        frame.ids.resize(self.width as usize * self.height as usize, BACKGROUND);
        let w = self.width as usize;
        let mut spans = Vec::new();
        // Tile by tile: a pixel's polygons are in one tile, in the prepared order.
        for (t, slots) in self.tiles.iter().enumerate() {
            let y0 = t as u32 * TILE_ROWS;
            let rows = y0..(y0 + TILE_ROWS).min(self.height);
            for entry in slots {
                self.spans(entry, rows.clone(), &mut spans);
                for &[y, x_first, x_end] in &spans {
                    let row = y as usize * w;
                    let pixels = &mut frame.ids[row + x_first as usize..row + x_end as usize];
                    if keep_first {
                        for i in pixels.iter_mut().filter(|i| **i == BACKGROUND) {
                            *i = entry.id;
                        }
                    } else {
                        pixels.fill(entry.id);
                    }
                }
            }
        }
        frame.counts = self.counts;
        frame.colour.resize(frame.ids.len(), self.background);
        look_up(&frame.ids, &mut frame.colour, &self.colours);
    }

    /// The spans `[y, x_first, x_end]` of a tile's polygon in the rows `rows`, in place of
    /// `spans`'s.
    fn spans(&self, entry: &TileEntry, rows: std::ops::Range<u32>, spans: &mut Vec<[u32; 3]>) {
        spans.clear();
        match entry.shape {
            TileShape::Triangle(v) => spans
                .extend(TriangleSpans::new(v, self.width, rows.start, rows.end).map(|(y, a, b)| [y, a, b])),
            TileShape::General(k) => self.outline_spans(k, rows, spans),
        }
    }

    /// The spans `[y, x_first, x_end]` of outline `k` in the rows `rows`, added to `spans`.
    fn outline_spans(&self, k: u32, rows: std::ops::Range<u32>, spans: &mut Vec<[u32; 3]>) {
        for_each_span_in(&self.outlines[k as usize], self.width, rows, &mut NoTrace, |s| {
            spans.push([s.y, s.x_first, s.x_last + 1])
        })
    }

    /// Renders a new frame.
    pub fn render(&self) -> ZFrame {
        self.render_bands(1)
    }

    /// Renders with the rows split into `threads` horizontal bands, one thread each.
    pub fn render_bands(&self, threads: usize) -> ZFrame {
        let mut frame = ZFrame::new(0, 0, self.background, 0.0);
        self.render_bands_into(threads, &mut frame);
        frame
    }

    /// Renders into `frame` (resized to this scene; its buffers are reused) with the tiles
    /// split into `threads` bands of whole tiles, one thread each.
    ///
    /// # Panics
    ///
    /// Never: a palette always ends with the background's colour (`expect` on it).
    pub fn render_bands_into<C: Pixel>(&self, threads: usize, frame: &mut ZFrame<C>) {
        let palette = C::palette(self);
        let background = *palette.last().expect("a palette holds the background");
        frame.width = self.width;
        frame.height = self.height;
        let n = self.width as usize * self.height as usize;
        // Sized here, cleared tile by tile in `tiles_into` while each tile is in cache.
        frame.depth.resize(n, 0.0);
        frame.ids.resize(n, BACKGROUND);
        frame.colour.resize(n, background);
        let threads = threads.clamp(1, self.tiles.len().max(1));
        let tiles_per = self.tiles.len().div_ceil(threads);
        let chunk = tiles_per * TILE_ROWS as usize * self.width as usize;
        let mut totals = (0, 0);
        let bands = frame
            .depth
            .chunks_mut(chunk)
            .zip(frame.ids.chunks_mut(chunk))
            .zip(frame.colour.chunks_mut(chunk));
        let band = |k: usize, ((depth, ids), colour): ((&mut [f64], &mut [u32]), &mut [C])| {
            self.tiles_into(k * tiles_per, depth, ids, colour, palette)
        };
        if threads == 1 {
            for (k, buffers) in bands.enumerate() {
                let (a, b) = band(k, buffers);
                totals = (totals.0 + a, totals.1 + b);
            }
        } else {
            std::thread::scope(|s| {
                let handles: Vec<_> =
                    bands.enumerate().map(|(k, buffers)| s.spawn(move || band(k, buffers))).collect();
                for h in handles {
                    let (a, b) = h.join().expect("a band thread does not panic");
                    totals = (totals.0 + a, totals.1 + b);
                }
            });
        }
        frame.counts = self.counts;
        frame.report = Stats { depth_tests: totals.0, replacements: totals.1 };
    }

    /// Renders the tiles from `first` on into buffers that start at its first row and hold
    /// whole tiles (the last may be cut by the viewport), a tile at a time: the tile's depths
    /// and ids are cleared, every polygon that reaches it is drawn, and its colours are looked
    /// up from the ids in `palette`, all while its rows are in cache. Returns (depth tests,
    /// replacements).
    fn tiles_into<C: Pixel>(
        &self,
        first: usize,
        depth: &mut [f64],
        ids: &mut [u32],
        colour: &mut [C],
        palette: &[C],
    ) -> (u64, u64) {
        let w = self.width as usize;
        let tile = TILE_ROWS as usize * w;
        let mut totals = (0, 0);
        let tiles = depth.chunks_mut(tile).zip(ids.chunks_mut(tile)).zip(colour.chunks_mut(tile));
        let init = initial_depth(self.convention);
        let mut farthest = vec![init; TILE_ROWS as usize * w.div_ceil(BLOCK)];
        for (k, ((depth, ids), colour)) in tiles.enumerate() {
            depth.fill(init);
            ids.fill(BACKGROUND);
            farthest.fill(init);
            let y0 = ((first + k) * TILE_ROWS as usize) as u32;
            let y1 = y0 + (depth.len() / w) as u32;
            let slots = &self.tiles[first + k];
            let tile = Tile::new(depth, ids, &mut farthest, y0, w);
            let (a, b) = match self.convention {
                DepthConvention::NearIsSmall => self.band_dispatch::<true>(tile, y1, slots),
                DepthConvention::NearIsLarge => self.band_dispatch::<false>(tile, y1, slots),
            };
            totals = (totals.0 + a, totals.1 + b);
            look_up(ids, colour, palette);
        }
        totals
    }
}

/// Each pixel's colour from its id in `palette`, whose last entry is the background's: the
/// background id ([`BACKGROUND`], the largest) clamped to that entry. No branch: with small
/// polygons, a branch on the background mispredicted at every edge (a quarter of the 100 000
/// small triangles' time).
fn look_up<C: Copy>(ids: &[u32], colour: &mut [C], palette: &[C]) {
    let last = palette.len().checked_sub(1).expect("a palette holds the background");
    for (c, &id) in colour.iter_mut().zip(ids) {
        *c = palette[(id as usize).min(last)];
    }
}

/// Renders `scene` by the fast path on one thread.
pub fn render(scene: &Scene, options: &Options) -> ZFrame {
    TiledScene::new(scene, options).render()
}
