//! The run-time choice of a compiled copy of the tile loop, and the loop itself: the one file
//! of the crate allowed `unsafe` (calling a `#[target_feature]` copy once the processor is
//! known to have the feature).
#![allow(unsafe_code)]

use super::tile::Tile;
use super::{TileEntry, TileShape, TiledScene, Vectors};
use crate::raster::triangle::TriangleSpans;

/// A copy of [`TiledScene::band`](TiledScene::band) compiled with a target feature (its body is inlined whole),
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

impl TiledScene {
    /// [`band`](Self::band) compiled for the widest vectors the processor has, chosen at run
    /// time: the same safe code, so the same bits (Rust never fuses a multiply and an add, so
    /// no instruction set changes a depth).
    pub(super) fn band_dispatch<const NEAR_SMALL: bool>(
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
    // 16 i32 lanes and their masks (no mask registers) cost more than the edge walk
    // (measured: BENCHMARKS.md, "The fast path's design choices").
    wider_band!(band_avx512, "avx512f", true);
    wider_band!(band_avx2, "avx2", false);

    /// Renders the polygons `slots` over the tile's rows `tile.y0..y1`, with `EDGES` the small
    /// triangles by their edge functions ([`Tile::small_triangle`]), else every triangle by its
    /// spans; returns (depth tests, replacements). Inlined whole into each of the dispatched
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
                            tile.span_by_blocks::<NEAR_SMALL>(y, a, b, plane, *id)
                        }
                    }
                }
                TileShape::General(k) => {
                    spans.clear();
                    self.outline_spans(*k, y0..y1, &mut spans);
                    for &[y, a, b] in &spans {
                        tile.span_by_blocks::<NEAR_SMALL>(y, a, b, plane, *id)
                    }
                }
            }
        }
        tile.flush();
        (tile.tests, tile.written)
    }
}
