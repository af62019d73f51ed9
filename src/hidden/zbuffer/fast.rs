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
//!   in cache; a large polygon no longer streams the whole frame through memory
//!   (the 1 000 large triangles: 5× faster);
//! - **small triangles by their edge functions**: a triangle at most 16 pixels wide and 128
//!   tall is tested at 16 column centres a row, three integer edge functions in vector lanes
//!   stepped down the rows (`Tile::small_triangle`; half-space rasterisation, Pineda 1988):
//!   no edge walk, no division and no branch per row, and the top-left rule at every tie
//!   (the 100 000 small triangles drawn 18.9 → 15.7 ms; in the AVX-512 copy only);
//! - **short spans as vector steps** and **hidden blocks skipped**: a span of up to 16 pixels
//!   is one or two 8-lane steps (`span`), the lanes past its end given a NaN depth, which
//!   fails every test, so that the new depth is one min a lane and no mask is needed; a longer
//!   one goes by 64-pixel blocks, each with a farthest stored depth, and skips a block it
//!   cannot be nearer in anywhere (`Tile::span`: one level of hierarchical z);
//! - **a runtime-dispatched wider-vector copy** of the same safe code (AVX-512F, else AVX2,
//!   else the baseline), chosen once per tile by `is_x86_feature_detected!`: the same bits,
//!   since Rust never contracts a multiply and an add;
//! - **bands**: [`Prepared::render_bands`] splits the tiles into horizontal bands, one per thread; a
//!   pixel belongs to exactly one band, so the result is the same as on one thread.
//!
//! The colour image is looked up after a tile's depth tests from its id buffer (each pixel the
//! visible polygon's own colour, which is what the reference path gives without lights), in
//! the frame's colour type ([`Pixel`]): the reference's f64 RGB, or RGBA8 as a display holds it
//! (4 bytes a pixel to write instead of 24: the frame's fixed cost 8.6 → 2.0 ms at 1920×1080).
//! Triangles with a vertex beyond ±2^15 pixels take the general span path (whose i128
//! arithmetic cannot overflow); the coverage is the same either way.

use glam::DVec3;

use super::{BACKGROUND, Frame, Options, Rgba8, Stats, initial_depth, rgba8};
use crate::hidden::backface;
use crate::raster::outline::{HALF, ONE};
use crate::raster::{DepthPlane, Outline, for_each_span_in, snap};
use crate::scene::{DepthConvention, Scene};
use crate::trace::{Facing, NoTrace};

/// Rows per tile: at 1920 pixels a row, a tile's depths and ids (1.5 MB) stay in cache (a
/// core's L2 of 1 or 2 MB and the shared L3) while all the polygons that reach it are drawn,
/// instead of each large polygon streaming the whole frame through memory. (Tiles of 960
/// columns, within a 1 MB L2, measured no faster.)
const TILE_ROWS: u32 = 64;

/// The most rows of a triangle drawn by its edge functions ([`Tile::small_triangle`]).
const SMALL_ROWS: i64 = 128;

/// The pixels of a row block of the tile's farthest depths ([`Tile::span`]).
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
    /// A general polygon: its index in `Prepared::outlines`.
    General(u32),
}

/// A scene prepared for repeated fast renders (snapping, planes and culling done once).
#[derive(Debug, Clone)]
pub struct Prepared {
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
    stats: Stats,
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
    fn palette(prepared: &Prepared) -> &[Self];
}

impl Pixel for DVec3 {
    fn palette(prepared: &Prepared) -> &[DVec3] {
        &prepared.colours
    }
}

impl Pixel for Rgba8 {
    fn palette(prepared: &Prepared) -> &[Rgba8] {
        &prepared.colours8
    }
}

/// A copy of [`Prepared::band`] compiled with a target feature (its body is inlined whole),
/// drawing small triangles by their edge functions or not.
macro_rules! wider_band {
    ($name:ident, $feature:literal, $edges:literal) => {
        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = $feature)]
        fn $name<const NEAR_SMALL: bool>(&self, tile: Tile<'_>, y1: u32, slots: &[TileEntry]) -> (u64, u64) {
            self.band::<NEAR_SMALL, $edges>(tile, y1, slots)
        }
    };
}

impl Prepared {
    /// Prepares `scene`: back faces removed when asked, edge-on polygons dropped.
    pub fn new(scene: &Scene, options: &Options) -> Prepared {
        let stats = Stats { polygons: scene.polygons.len() as u64, ..Stats::default() };
        let mut prepared = Prepared::empty(scene, stats);
        for (i, p) in scene.polygons.iter().enumerate() {
            // The palette is filled in the same pass (a second walk over the scene's polygons
            // missed the cache on each one's colours).
            prepared.colours.push(p.colours[0]);
            if options.cull_back_faces && backface::facing(scene, i, &mut NoTrace) == Facing::Back {
                prepared.stats.culled += 1;
            } else if !prepared.add(scene, i) {
                prepared.stats.edge_on += 1;
            }
        }
        prepared.finish_palettes();
        prepared
    }

    /// Prepares the polygons `order` (scene indices, none edge-on) in that order, for
    /// [`paint_into`](Self::paint_into); `stats` are the counts reported (`hidden::auto`'s).
    pub fn ordered(scene: &Scene, order: &[usize], stats: Stats) -> Prepared {
        let mut prepared = Prepared::empty(scene, stats);
        prepared.colours.extend(scene.polygons.iter().map(|p| p.colours[0]));
        prepared.finish_palettes();
        for &i in order {
            prepared.add(scene, i);
        }
        prepared
    }

    /// No polygon and no palette yet, the tiles reserved for an even share of the scene's.
    fn empty(scene: &Scene, stats: Stats) -> Prepared {
        let height = scene.viewport.height;
        let count = height.div_ceil(TILE_ROWS) as usize;
        let share = scene.polygons.len() / count.max(1);
        Prepared {
            width: scene.viewport.width,
            height,
            convention: scene.depth,
            background: scene.background,
            tiles: (0..count).map(|_| Vec::with_capacity(share + share / 4)).collect(),
            outlines: Vec::new(),
            colours: Vec::with_capacity(scene.polygons.len() + 1),
            colours8: Vec::new(),
            stats,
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
    pub fn with_vectors(self, vectors: Vectors) -> Prepared {
        Prepared { vectors, ..self }
    }

    /// Adds polygon `i` of `scene` to the tiles its rows reach; false when it is edge-on.
    fn add(&mut self, scene: &Scene, i: usize) -> bool {
        let vertices = &scene.polygons[i].vertices;
        let Some(plane) = DepthPlane::from_vertices(vertices) else {
            return false;
        };
        let inside = vertices.iter().all(|v| v.x.abs() < GUARD && v.y.abs() < GUARD);
        let (shape, rows) = if vertices.len() == 3 && inside {
            // Within the guard band a snapped coordinate is below 2^23: i32 holds it.
            let at = |k: usize| [snap(vertices[k].x) as i32, snap(vertices[k].y) as i32];
            let v = sorted_by_y([at(0), at(1), at(2)]);
            let clip = |j: i64| j.clamp(0, i64::from(self.height)) as u32;
            let rows = clip(first_row(v[0][1].into()))..clip(first_row(v[2][1].into()));
            (TileShape::Triangle(v), rows)
        } else {
            let outline = Outline::new(vertices);
            let rows = outline.rows(self.height);
            self.outlines.push(outline);
            (TileShape::General(self.outlines.len() as u32 - 1), rows)
        };
        if !rows.is_empty() {
            let entry = TileEntry { plane, shape, id: i as u32 };
            let tiles = (rows.start / TILE_ROWS) as usize..=((rows.end - 1) / TILE_ROWS) as usize;
            for tile in &mut self.tiles[tiles] {
                tile.push(entry);
            }
        }
        true
    }

    /// Renders into `frame` (resized to this scene; its buffers are reused).
    pub fn render_into<C: Pixel>(&self, frame: &mut Frame<C>) {
        self.render_bands_into(1, frame);
    }

    /// Paints the polygons in their prepared order by the same spans, **without a depth
    /// buffer** (`frame.depth` is left empty): each polygon overwrites the ones before it, or,
    /// with `keep_first`, fills only the pixels no polygon has taken yet. Exact only when the
    /// order makes it so (`hidden::auto` decides that); `depth_tests` is 0.
    pub fn paint_into(&self, keep_first: bool, frame: &mut Frame) {
        frame.width = self.width;
        frame.height = self.height;
        frame.depth.clear();
        frame.ids.clear();
        frame.ids.resize(self.width as usize * self.height as usize, BACKGROUND);
        let w = self.width as usize;
        let mut written = 0u64;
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
                            written += 1;
                        }
                    } else {
                        pixels.fill(entry.id);
                        written += pixels.len() as u64;
                    }
                }
            }
        }
        frame.stats = Stats { depth_tests: 0, pixels_written: written, ..self.stats };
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
    pub fn render(&self) -> Frame {
        self.render_bands(1)
    }

    /// Renders with the rows split into `threads` horizontal bands, one thread each.
    pub fn render_bands(&self, threads: usize) -> Frame {
        let mut frame = Frame::new(0, 0, self.background, 0.0);
        self.render_bands_into(threads, &mut frame);
        frame
    }

    /// Renders into `frame` (resized to this scene; its buffers are reused) with the tiles
    /// split into `threads` bands of whole tiles, one thread each.
    pub fn render_bands_into<C: Pixel>(&self, threads: usize, frame: &mut Frame<C>) {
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
        frame.stats = Stats { depth_tests: totals.0, pixels_written: totals.1, ..self.stats };
    }

    /// Renders the tiles from `first` on into buffers that start at its first row and hold
    /// whole tiles (the last may be cut by the viewport), a tile at a time: the tile's depths
    /// and ids are cleared, every polygon that reaches it is drawn, and its colours are looked
    /// up from the ids in `palette`, all while its rows are in cache. Returns (depth tests,
    /// pixels written).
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

    /// [`band`](Self::band) compiled for the widest vectors the processor has, chosen at run
    /// time: the same safe code, so the same bits (Rust never fuses a multiply and an add, so
    /// no instruction set changes a depth).
    fn band_dispatch<const NEAR_SMALL: bool>(
        &self,
        tile: Tile<'_>,
        y1: u32,
        slots: &[TileEntry],
    ) -> (u64, u64) {
        #[cfg(target_arch = "x86_64")]
        if self.vectors == Vectors::Widest {
            if std::arch::is_x86_feature_detected!("avx512f") {
                // SAFETY: the processor has AVX-512F, checked just above.
                return unsafe { self.band_avx512::<NEAR_SMALL>(tile, y1, slots) };
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the processor has AVX2, checked just above.
                return unsafe { self.band_avx2::<NEAR_SMALL>(tile, y1, slots) };
            }
        }
        self.band::<NEAR_SMALL, false>(tile, y1, slots)
    }

    // Small triangles by their edge functions in the AVX-512 copy only: with AVX2 or SSE2,
    // 16 i32 lanes and their masks (no mask registers) cost more than the edge walk (the
    // 100 000 small triangles, prepared: AVX2 20 → 30 ms, SSE2 22 → 44 ms).
    wider_band!(band_avx512, "avx512f", true);
    wider_band!(band_avx2, "avx2", false);

    /// Renders the polygons `slots` over the tile's rows `tile.y0..y1`, with `EDGES` the small
    /// triangles by their edge functions ([`Tile::small_triangle`]), else every triangle by its
    /// spans; returns (depth tests, pixels written). Inlined whole into each of the dispatched
    /// copies.
    #[inline(always)]
    fn band<const NEAR_SMALL: bool, const EDGES: bool>(
        &self,
        mut tile: Tile<'_>,
        y1: u32,
        slots: &[TileEntry],
    ) -> (u64, u64) {
        let y0 = tile.y0;
        // A general polygon's spans are collected first: a closure drawing them would take
        // the tile's address, and its counts would then live in memory, not in registers
        // (each short span loaded and stored them: a chain through memory).
        let mut spans = Vec::new();
        for TileEntry { plane, shape, id } in slots {
            tile.next_polygon();
            match shape {
                TileShape::Triangle(v) => {
                    if !(EDGES && tile.small_triangle::<NEAR_SMALL>(v, y1, plane, *id)) {
                        for (y, a, b) in TriangleSpans::new(*v, self.width, y0, y1) {
                            tile.span::<NEAR_SMALL>(y, a, b, plane, *id)
                        }
                    }
                }
                TileShape::General(k) => {
                    spans.clear();
                    self.outline_spans(*k, y0..y1, &mut spans);
                    for &[y, a, b] in &spans {
                        tile.span::<NEAR_SMALL>(y, a, b, plane, *id)
                    }
                }
            }
        }
        tile.flush();
        (tile.tests, tile.written)
    }
}

/// A tile's buffers (rows `y0..`, `width` pixels each) and its counts while it is drawn.
struct Tile<'a> {
    depth: &'a mut [f64],
    ids: &'a mut [u32],
    /// For each row and each [`BLOCK`] of its pixels, a depth no nearer than any stored in
    /// the block: the farthest, or farther.
    farthest: &'a mut [f64],
    /// Blocks per row.
    blocks: usize,
    y0: u32,
    width: usize,
    tests: u64,
    written: u64,
    /// Replacements counted per lane by the short spans and small triangles: u32, half the
    /// registers of u64 lanes, added from the mask the ids' select packs to 32 bits anyway (the
    /// SSE2 copy's small triangles, prepared, 17.2 → 16.9 ms, 2 % fewer instructions).
    counts: [u32; LANES],
    /// Depth tests counted per lane by the small triangles.
    tested: [u32; LANES],
    /// The polygons that can still be drawn before the lanes' counts must be added to the
    /// totals ([`Tile::next_polygon`]).
    room: u32,
}

impl<'a> Tile<'a> {
    /// The tile whose first row is `y0`, its buffers `width` pixels a row; no count yet.
    fn new(
        depth: &'a mut [f64],
        ids: &'a mut [u32],
        farthest: &'a mut [f64],
        y0: u32,
        width: usize,
    ) -> Tile<'a> {
        let blocks = width.div_ceil(BLOCK);
        let (tests, written, counts, tested) = (0, 0, [0; LANES], [0; LANES]);
        let mut tile =
            Tile { depth, ids, farthest, blocks, y0, width, tests, written, counts, tested, room: 0 };
        tile.flush();
        tile
    }

    /// Before each polygon: adds the lanes' u32 counts to the totals when the next polygon
    /// might overflow them (once a polygon cost 5 % more instructions).
    #[inline(always)]
    fn next_polygon(&mut self) {
        if self.room == 0 {
            self.flush();
        }
        self.room -= 1;
    }

    /// Adds the lanes' counts to the totals and clears them, making room for u32::MAX / (the
    /// tile's pixels) more polygons (34 952 at 1920 × 64): a polygon adds to a lane at most one
    /// count a pixel of the tile it covers, since the spans of one polygon are disjoint.
    fn flush(&mut self) {
        self.tests += self.tested.iter().map(|&n| u64::from(n)).sum::<u64>();
        self.written += self.counts.iter().map(|&n| u64::from(n)).sum::<u64>();
        (self.counts, self.tested) = ([0; LANES], [0; LANES]);
        self.room = (u32::MAX as usize / self.depth.len().max(1)) as u32;
    }

    /// Draws a snapped triangle (its vertices sorted by y) over rows `y0..y1` by its three
    /// edge functions, tested at the centres of 2 × [`LANES`] columns from its leftmost, row
    /// by row: no edge walk and no division. The same pixels as its spans: a centre on an edge
    /// is inside when the edge is a left edge (the interior to its right) or a horizontal top
    /// edge (the interior below), as the spans take the first pixel at or right of the left
    /// crossing and stop before the right one. Returns false, drawing nothing, when the
    /// triangle is wider than those columns or taller than [`SMALL_ROWS`] (then the edge
    /// functions might not fit i32 lanes), or its lanes would pass the end of the buffers.
    #[inline(always)]
    fn small_triangle<const NEAR_SMALL: bool>(
        &mut self,
        v: &[[i32; 2]; 3],
        y1: u32,
        plane: &DepthPlane,
        id: u32,
    ) -> bool {
        const COLUMNS: usize = 2 * LANES;
        let [top, mid, bottom] = v.map(|p| [i64::from(p[0]), i64::from(p[1])]);
        let (left, right) = (top[0].min(mid[0]).min(bottom[0]), top[0].max(mid[0]).max(bottom[0]));
        // Below 2^12 units wide and 2^15 tall, |E| < 2^12·2^15 + 2^15·2^13 < 2^29 at every
        // lane (within 2^13 units of a vertex across) and row tested.
        if right - left > COLUMNS as i64 * ONE || bottom[1] - top[1] > SMALL_ROWS * ONE {
            return false;
        }
        let rows = |j: i64| j.clamp(i64::from(self.y0), i64::from(y1));
        let (j0, j1) = (rows(first_row(top[1])), rows(first_row(bottom[1])));
        let (c0, c1) = (first_row(left).max(0), first_row(right).min(self.width as i64));
        if j0 >= j1 || c0 >= c1 {
            return true;
        }
        let (y0, width) = (i64::from(self.y0), self.width);
        let at = move |j: i64| (j - y0) as usize * width + c0 as usize;
        if at(j1 - 1) + COLUMNS > self.depth.len().min(self.ids.len()) {
            return false;
        }
        // The winding: the sign of (mid − top) × (bottom − top).
        let sign =
            ((mid[0] - top[0]) * (bottom[1] - top[1]) - (mid[1] - top[1]) * (bottom[0] - top[0])).signum();
        if sign == 0 {
            // Degenerate once snapped: the spans' two crossings coincide on every row.
            return true;
        }
        // Each edge a → b: E = ex·(x − a.x) + ey·(y − a.y), positive inside; +1 when a centre
        // on it is inside, so that inside is E > 0 for all three.
        let (cx, cy) = (c0 * ONE + HALF, j0 * ONE + HALF);
        let columns = (c1 - c0) as usize;
        // e[k][l]: edge k's value at lane l, the centre of column c0 + l.
        let mut e = [[0i32; COLUMNS]; 3];
        let mut down = [0i32; 3];
        for (k, (a, b)) in [(top, mid), (mid, bottom), (bottom, top)].into_iter().enumerate() {
            let (ex, ey) = (-sign * (b[1] - a[1]), sign * (b[0] - a[0]));
            let on_edge = i64::from(ex > 0 || (ex == 0 && ey > 0));
            let first = ex * (cx - a[0]) + ey * (cy - a[1]) + on_edge;
            for (l, e) in e[k].iter_mut().enumerate() {
                // The lanes past the last column start far below 0, where 128 rows of steps
                // below 2^20 cannot lift them.
                *e = if l < columns { (first + ex * ONE * l as i64) as i32 } else { -(1 << 30) };
            }
            down[k] = (ey * ONE) as i32;
        }
        // The buffers and counts as locals: through `self` the compiler could not tell that a
        // depth stored is not a count, and kept the counts in memory.
        let (depth, ids) = (&mut *self.depth, &mut *self.ids);
        let (mut counts, mut tested) = (self.counts, self.tested);
        // dz·x at each lane's centre, the same on every row; a row's depths z = row + dz·x at
        // the lanes from `from`.
        let x0 = f64::from(c0 as i32) + 0.5;
        let slope: [f64; COLUMNS] = std::array::from_fn(|l| plane.dz_dx * (x0 + l as f64));
        let depths = |row: f64, from: usize| std::array::from_fn(|k| row + slope[from + k]);
        // Three separate arrays, each one vector register: as an array of arrays the compiler
        // shuffled them across its rows.
        let ([mut e0, mut e1, mut e2], [d0, d1, d2]) = (e, down);
        for j in j0..j1 {
            let (mut first, mut second) = ([false; LANES], [false; LANES]);
            for l in 0..LANES {
                first[l] = (e0[l] > 0) & (e1[l] > 0) & (e2[l] > 0);
                second[l] = (e0[LANES + l] > 0) & (e1[LANES + l] > 0) & (e2[LANES + l] > 0);
                tested[l] += u32::from(first[l]) + u32::from(second[l]);
            }
            let (a, row) = (at(j), plane.row(j as f64 + 0.5));
            lanes::<NEAR_SMALL>(depth, ids, a, (depths(row, 0), first), id, &mut counts);
            if columns > LANES {
                lanes::<NEAR_SMALL>(depth, ids, a + LANES, (depths(row, LANES), second), id, &mut counts);
            }
            for l in 0..COLUMNS {
                (e0[l], e1[l], e2[l]) = (e0[l] + d0, e1[l] + d1, e2[l] + d2);
            }
        }
        (self.counts, self.tested) = (counts, tested);
        true
    }

    /// The depth test along pixels `x_first..x_end` of row `y`. A method, not a closure, so
    /// that it is inlined into each caller (a closure called from two places was kept out of
    /// line, compiled without the dispatched copy's wider vectors).
    ///
    /// A span longer than 2 × [`LANES`] goes block by block, and a block where the span's
    /// depth is at both ends no nearer than the block's farthest stored depth is skipped
    /// whole: z is monotone along a row (each step rounds a linear function of an exact
    /// centre), so every pixel there would fail the strict test. A span that covers a whole
    /// block leaves every depth there no farther than its own z, so the block's farthest
    /// becomes at most the span's farther end. (Hierarchical z, Greene, Kass and Miller 1993,
    /// reduced to one level of 64-pixel row blocks: most of the large triangles' 100 million
    /// depth tests fail, and these are skipped by the block.)
    #[inline(always)]
    fn span<const NEAR_SMALL: bool>(
        &mut self,
        y: u32,
        x_first: u32,
        x_end: u32,
        plane: &DepthPlane,
        id: u32,
    ) {
        let r = (y - self.y0) as usize;
        let row = r * self.width;
        self.tests += u64::from(x_end - x_first);
        if x_end - x_first <= 2 * LANES as u32 {
            let (a, b) = (row + x_first as usize, row + x_end as usize);
            self.written +=
                span::<NEAR_SMALL>(self.depth, self.ids, (a, b), plane, y, x_first, id, &mut self.counts);
            return;
        }
        let hidden = |z: f64, far: f64| if NEAR_SMALL { z >= far } else { z <= far };
        let mut x = x_first;
        while x < x_end {
            let start = x / BLOCK as u32 * BLOCK as u32;
            let block_end = (start + BLOCK as u32).min(self.width as u32);
            let end = block_end.min(x_end);
            // The depths `span` computes at the ends (the same expression, the same bits).
            let (za, zb) = (plane.at_pixel(x, y), plane.at_pixel(end - 1, y));
            let slot = r * self.blocks + x as usize / BLOCK;
            let far = self.farthest[slot];
            if !(hidden(za, far) && hidden(zb, far)) {
                let (a, b) = (row + x as usize, row + end as usize);
                self.written +=
                    span::<NEAR_SMALL>(self.depth, self.ids, (a, b), plane, y, x, id, &mut self.counts);
                if x == start && end == block_end && !(za.is_nan() || zb.is_nan()) {
                    self.farthest[slot] = if NEAR_SMALL { far.min(za.max(zb)) } else { far.max(za.min(zb)) };
                }
            }
            x = end;
        }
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
pub fn render(scene: &Scene, options: &Options) -> Frame {
    Prepared::new(scene, options).render()
}

/// The pixels a short span's depth test takes together: eight f64, one AVX-512 register (two
/// AVX2, four SSE2).
const LANES: usize = 8;

/// The depth test along the span `a..b` of the buffers (row `y`, first column `x_first`): z
/// evaluated on the plane at each centre, depth and id selected without a branch. Returns the
/// number of pixels replaced, or adds them to `counts`, one count per lane (added up by
/// [`Tile::flush`], not per span).
///
/// A span of at most 2 × [`LANES`] pixels (of a polygon that is not a small triangle) is one or two
/// vector steps of [`LANES`] pixels from its first, the lanes past its end given a NaN depth
/// ([`lanes`]), which fails the test: such a lane keeps its depth and id, so the result is the
/// pixel-at-a-time loop's, bit for bit. The loop over a longer span the compiler vectorises
/// itself; its scalar remainder was where the 100 000 small triangles spent most of their time.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn span<const NEAR_SMALL: bool>(
    depth: &mut [f64],
    ids: &mut [u32],
    (a, b): (usize, usize),
    plane: &DepthPlane,
    y: u32,
    x_first: u32,
    id: u32,
    counts: &mut [u32; LANES],
) -> u64 {
    let row = plane.row(f64::from(y) + 0.5);
    let dz = plane.dz_dx;
    // Columns are below 16384 (the viewport's limit), so i32 holds them, and i32 → f64 is one
    // vector instruction where u32 → f64 is not; the value is the same exact integer.
    let x0 = x_first as i32;
    let n = b - a;
    if n <= 2 * LANES && a + 2 * LANES <= depth.len().min(ids.len()) {
        // Each lane's centre as the first plus its lane number (the same exact value as its
        // own column's plus ½: integers and halves far below 2^53), one add from the table.
        // A NaN centre past the span's end gives a NaN depth.
        let first = f64::from(x0) + 0.5;
        let offsets = &LANE_OFFSETS[n];
        let depths = |from: usize| std::array::from_fn(|k| row + dz * (first + offsets[from + k]));
        let all = [true; LANES];
        lanes::<NEAR_SMALL>(depth, ids, a, (depths(0), all), id, counts);
        if n > LANES {
            lanes::<NEAR_SMALL>(depth, ids, a + LANES, (depths(LANES), all), id, counts);
        }
        return 0;
    }
    let mut written = 0u64;
    for (k, (d, i)) in depth[a..b].iter_mut().zip(&mut ids[a..b]).enumerate() {
        let z = row + dz * (f64::from(x0 + k as i32) + 0.5);
        let take = if NEAR_SMALL { z < *d } else { z > *d };
        *d = std::hint::select_unpredictable(take, z, *d);
        *i = std::hint::select_unpredictable(take, id, *i);
        written += u64::from(take);
    }
    written
}

/// For a short span of n pixels, each lane's offset from the first centre: its lane number,
/// or NaN past the span's end.
const LANE_OFFSETS: [[f64; 2 * LANES]; 2 * LANES + 1] = {
    let mut table = [[f64::NAN; 2 * LANES]; 2 * LANES + 1];
    let mut n = 0;
    while n <= 2 * LANES {
        let mut k = 0;
        while k < n {
            table[n][k] = k as f64;
            k += 1;
        }
        n += 1;
    }
    table
};

/// The depth test of the [`LANES`] pixels from `at` at the depths `z`, of the lanes that are
/// `inside`: the rest, and a lane whose depth is NaN, fail it and keep their depths and ids.
///
/// A short span passes every lane inside and a NaN depth past its end: the nearer of z and the
/// stored depth is then the new depth, one min (or max) a pair of lanes with SSE2, where a mask
/// cost a compare, an and and a three-instruction select (the SSE2 copy's 100 000 small
/// triangles, prepared, 20.2 → 17.9 ms). A small triangle passes the mask its edge functions
/// give, which AVX-512 applies in the compare itself.
#[inline(always)]
fn lanes<const NEAR_SMALL: bool>(
    depth: &mut [f64],
    ids: &mut [u32],
    at: usize,
    (z, inside): ([f64; LANES], [bool; LANES]),
    id: u32,
    counts: &mut [u32; LANES],
) {
    let d: &mut [f64; LANES] = (&mut depth[at..at + LANES]).try_into().expect("LANES long");
    let i: &mut [u32; LANES] = (&mut ids[at..at + LANES]).try_into().expect("LANES long");
    // Every load before every store, into local arrays: the compiler then needs no proof that
    // the depths and ids do not overlap to make each array one vector (it kept them scalar).
    let (stored, stored_ids) = (*d, *i);
    let (mut new, mut new_ids) = ([0.0; LANES], [0u32; LANES]);
    for (k, &z) in z.iter().enumerate() {
        let nearer = if NEAR_SMALL { z < stored[k] } else { z > stored[k] };
        let take = inside[k] & nearer;
        new[k] = std::hint::select_unpredictable(take, z, stored[k]);
        new_ids[k] = std::hint::select_unpredictable(take, id, stored_ids[k]);
        counts[k] += u32::from(take);
    }
    (*d, *i) = (new, new_ids);
}

/// One edge walked down the rows: the first pixel at or right of its crossing with each row's
/// centre line, exactly, carried as quotient and remainder.
#[derive(Debug, Clone, Copy)]
struct EdgeWalk {
    /// ceil((x_e − ½)): the crossing's first pixel on the current row.
    p: i64,
    /// num − p·den, in (−den, 0].
    rem: i64,
    den: i64,
    step_q: i64,
    step_r: i64,
}

impl EdgeWalk {
    /// No edge: the walk of a triangle with no row in the tile.
    const EMPTY: EdgeWalk = EdgeWalk { p: 0, rem: 0, den: 1, step_q: 0, step_r: 0 };

    /// The edge from `a` down to `b` (b below a) at row `j`.
    #[inline]
    fn new(a: [i64; 2], b: [i64; 2], j: i64) -> EdgeWalk {
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let yc = j * ONE + HALF;
        let num = (a[0] - HALF) * dy + dx * (yc - a[1]);
        let den = ONE * dy;
        let p = ceil_div64(num, den);
        let step = dx * ONE;
        EdgeWalk { p, rem: num - p * den, den, step_q: step.div_euclid(den), step_r: step.rem_euclid(den) }
    }

    /// To the next row.
    #[inline(always)]
    fn advance(&mut self) {
        self.p += self.step_q;
        self.rem += self.step_r;
        let carry = i64::from(self.rem > 0);
        self.p += carry;
        self.rem -= carry * self.den;
    }
}

/// Three points sorted by y (ties in any order) by three compare-exchanges without a branch:
/// the library sort branched on the random order of every triangle's vertices (the small
/// triangles' preparation 5.3 → 4.9 ms).
#[inline]
fn sorted_by_y([a, b, c]: [[i32; 2]; 3]) -> [[i32; 2]; 3] {
    let order = |p: [i32; 2], q: [i32; 2]| {
        let swap = q[1] < p[1];
        (std::hint::select_unpredictable(swap, q, p), std::hint::select_unpredictable(swap, p, q))
    };
    let (a, b) = order(a, b);
    let (b, c) = order(b, c);
    let (a, b) = order(a, b);
    [a, b, c]
}

/// ceil(a / b) for b > 0. Within the guard band every numerator and denominator of the
/// triangle path fits i64 (coordinates below 2^23 fixed-point units, products below 2^47), so
/// this is the outline's `ceil_div` answer without its i128 division, a library call per edge.
#[inline(always)]
fn ceil_div64(a: i64, b: i64) -> i64 {
    -((-a).div_euclid(b))
}

/// The row `ceil((y − ½))` of a fixed-point y: the first row whose centre is at or below it.
#[inline]
fn first_row(y: i64) -> i64 {
    ceil_div64(y - HALF, ONE)
}

/// The non-empty span `(y, x_first, x_end)` of each row `y0 <= y < y1` of a snapped triangle
/// (its vertices sorted by y), clipped to `0..width`: the same pixels as the general spans.
/// An iterator, not a function taking a closure: its caller's loop body is then inlined in
/// the dispatched copy for certain (a closure the compiler may keep out of line, compiled
/// without the wider vectors).
struct TriangleSpans {
    long: EdgeWalk,
    /// The short side: top to middle until row `switch`, then middle to bottom.
    short: EdgeWalk,
    j: i64,
    switch: i64,
    end: i64,
    mid: [i64; 2],
    bottom: [i64; 2],
    width: i64,
}

impl TriangleSpans {
    #[inline(always)]
    fn new(v: [[i32; 2]; 3], width: u32, y0: u32, y1: u32) -> TriangleSpans {
        let at = |k: usize| [i64::from(v[k][0]), i64::from(v[k][1])];
        let (top, mid, bottom) = (at(0), at(1), at(2));
        let clip = |j: i64| j.clamp(i64::from(y0), i64::from(y1));
        let (j0, j1, j2) = (clip(first_row(top[1])), clip(first_row(mid[1])), clip(first_row(bottom[1])));
        let mut spans = TriangleSpans {
            long: EdgeWalk::EMPTY,
            short: EdgeWalk::EMPTY,
            j: j0,
            switch: j2,
            end: j2,
            mid,
            bottom,
            width: i64::from(width),
        };
        if j0 < j2 {
            spans.long = EdgeWalk::new(top, bottom, j0);
            // With no row above the middle here, the lower part from j0 (its dy > 0 then).
            if j0 < j1 {
                (spans.short, spans.switch) = (EdgeWalk::new(top, mid, j0), j1);
            } else {
                spans.short = EdgeWalk::new(mid, bottom, j0);
            }
        }
        spans
    }
}

impl Iterator for TriangleSpans {
    type Item = (u32, u32, u32);

    #[inline(always)]
    fn next(&mut self) -> Option<(u32, u32, u32)> {
        while self.j < self.end {
            if self.j == self.switch {
                self.short = EdgeWalk::new(self.mid, self.bottom, self.j);
            }
            let (j, long, short) = (self.j, self.long.p, self.short.p);
            self.long.advance();
            self.short.advance();
            self.j += 1;
            let (l, r) = (long.min(short).max(0), long.max(short).min(self.width));
            if l < r {
                return Some((j as u32, l as u32, r as u32));
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::sorted_by_y;

    #[test]
    fn three_points_sort_by_y_in_every_order_and_with_ties() {
        for ys in [[1, 2, 3], [5, 5, 2], [4, 4, 4], [-3, 7, 7]] {
            let points = [[10, ys[0]], [20, ys[1]], [30, ys[2]]];
            for [i, j, k] in [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]] {
                let sorted = sorted_by_y([points[i], points[j], points[k]]);
                assert!(sorted[0][1] <= sorted[1][1] && sorted[1][1] <= sorted[2][1], "{sorted:?}");
                let mut xs = sorted.map(|p| p[0]);
                xs.sort();
                assert_eq!(xs, [10, 20, 30], "the same three points");
            }
        }
    }
}
