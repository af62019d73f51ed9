//! A tile's buffers while its polygons are drawn: the counts kept per lane, and a long span's
//! depth test block by block, skipping the blocks it is hidden in.

use super::BLOCK;
use super::lanes::{LANES, test_span};
use crate::raster::DepthPlane;

/// A tile's buffers (rows `y0..`, `width` pixels each) and its counts while it is drawn.
pub(super) struct Tile<'a> {
    pub(super) depth: &'a mut [f64],
    pub(super) ids: &'a mut [u32],
    /// For each row and each [`BLOCK`] of its pixels, a depth no nearer than any stored in
    /// the block: the farthest, or farther.
    pub(super) farthest: &'a mut [f64],
    /// Blocks per row.
    pub(super) blocks: usize,
    pub(super) y0: u32,
    pub(super) width: usize,
    pub(super) tests: u64,
    pub(super) written: u64,
    /// Replacements counted per lane by the short spans and small triangles: u32, half the
    /// registers of u64 lanes, added from the mask the ids' select packs to 32 bits anyway
    /// (measured: BENCHMARKS.md, "The fast path's design choices").
    pub(super) counts: [u32; LANES],
    /// Depth tests counted per lane by the small triangles.
    pub(super) tested: [u32; LANES],
    /// The polygons that can still be drawn before the lanes' counts must be added to the
    /// totals ([`Tile::next_polygon`]).
    pub(super) room: u32,
}

impl<'a> Tile<'a> {
    /// The tile whose first row is `y0`, its buffers `width` pixels a row; no count yet.
    pub(super) fn new(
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
    /// might overflow them (adding them up after every polygon cost more instructions:
    /// BENCHMARKS.md, Z-buffer).
    #[inline(always)]
    pub(super) fn next_polygon(&mut self) {
        if self.room == 0 {
            self.flush();
        }
        self.room -= 1;
    }

    /// Adds the lanes' counts to the totals and clears them, making room for u32::MAX / (the
    /// tile's pixels) more polygons (34 952 at 1920 × 64): a polygon adds to a lane at most one
    /// count a pixel of the tile it covers, since the spans of one polygon are disjoint.
    pub(super) fn flush(&mut self) {
        self.tests += self.tested.iter().map(|&n| u64::from(n)).sum::<u64>();
        self.written += self.counts.iter().map(|&n| u64::from(n)).sum::<u64>();
        (self.counts, self.tested) = ([0; LANES], [0; LANES]);
        self.room = (u32::MAX as usize / self.depth.len().max(1)) as u32;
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
    pub(super) fn span_by_blocks<const NEAR_SMALL: bool>(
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
            self.written += test_span::<NEAR_SMALL>(
                self.depth,
                self.ids,
                (a, b),
                plane,
                y,
                x_first,
                id,
                &mut self.counts,
            );
            return;
        }
        let hidden = |z: f64, far: f64| if NEAR_SMALL { z >= far } else { z <= far };
        let mut x = x_first;
        while x < x_end {
            let start = x / BLOCK as u32 * BLOCK as u32;
            let block_end = (start + BLOCK as u32).min(self.width as u32);
            let end = block_end.min(x_end);
            // The depths `test_span` computes at the ends (the same expression, the same bits).
            let (za, zb) = (plane.at_pixel(x, y), plane.at_pixel(end - 1, y));
            let slot = r * self.blocks + x as usize / BLOCK;
            let far = self.farthest[slot];
            if !(hidden(za, far) && hidden(zb, far)) {
                let (a, b) = (row + x as usize, row + end as usize);
                self.written +=
                    test_span::<NEAR_SMALL>(self.depth, self.ids, (a, b), plane, y, x, id, &mut self.counts);
                if x == start && end == block_end && !(za.is_nan() || zb.is_nan()) {
                    self.farthest[slot] = if NEAR_SMALL { far.min(za.max(zb)) } else { far.max(za.min(zb)) };
                }
            }
            x = end;
        }
    }
}
