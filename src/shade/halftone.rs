//! Halftone patterns: the notes' 2×2 pixel patterns (five intensity levels) and 3×3 pixel
//! patterns (ten intensity levels).
//!
//! Source: the notes, "Halftone Shading", which follow Hearn & Baker, *Computer Graphics*
//! (2nd ed.), section "Halftone Patterns and Dithering Techniques", with its figures of 2×2
//! and 3×3 pixel-grid patterns. A bilevel display shows an intensity I by turning on some of
//! the n×n pixels of a cell; the eye, at a distance, averages the cell. An n×n cell has n² + 1
//! patterns. The notes' figures did not survive in their text; what remains are the level
//! boundaries:
//!
//! - 2×2, five levels: level k for k/5 ≤ I < (k+1)/5, k = 0..3 (0 ≤ I < 0.2, ..., 0.6 ≤ I < 0.8),
//!   and level 4 for 0.8 ≤ I ≤ 1.0;
//! - 3×3, ten levels: level k for k/10 ≤ I < (k+1)/10, k = 0..8, and level 9 for 0.9 ≤ I ≤ 1.0
//!   (the notes print "0.8 ≤ I < 0.9" and "0.9 ≤ I < 1.0" under the last two patterns; 1.0
//!   itself belongs to the top level, there is no eleventh).
//!
//! Which pixel turns on at each level is Hearn & Baker's: their dither matrices
//! D₂ = [[3, 1], [0, 2]] and D₃ = [[7, 2, 6], [4, 0, 1], [3, 8, 5]], of which they say that
//! "the elements of D₃ correspond to the pixel patterns" of the ten-level 3×3 figure: level k
//! turns on the pixels whose entry is below k. We store D + 1 as a matrix of position numbers,
//! [`ORDER_2X2`] = [[4, 2], [1, 3]] and [`ORDER_3X3`] = [[8, 3, 7], [5, 1, 2], [4, 9, 6]]: level
//! k turns on every pixel numbered ≤ k, so the patterns are nested (a pixel on at one level
//! stays on at every higher level) and level k has exactly k pixels on. The 3×3 cluster grows
//! from the centre; the 2×2 level 2 is the diagonal pair (a checkerboard in a flat area).
//!
//! Lines and stripes, measured ([`stripes`], checked for every level in
//! `tests/properties/halftone.rs`): tile a flat area with one pattern and look along the four
//! families of parallel lines, rows, columns, diagonals and anti-diagonals (each wraps through
//! the cell). A *stripe* is a whole line entirely on beside a parallel line entirely off. Where
//! some pattern with the level's count of pixels avoids a stripe ([`stripe_avoidable`]), the
//! classic pattern must avoid it too. A weaker demand, no whole line entirely on or off at all,
//! cannot be met: the 3×3 cell with its wrapped lines is the affine plane of order 3, in which
//! every set of k pixels has exactly 12 − 4k + k(k − 1)/2 such lines, whatever the pattern. The
//! result:
//!
//! - 2×2: no stripe at levels 0, 1, 3, 4; level 2 has one (the checkerboard's diagonals, one
//!   all on, one all off), and so has every two-pixel pattern (the pairs make row or column
//!   stripes): unavoidable.
//! - 3×3: no stripe at any level but 4. At level 4 (0.4 ≤ I < 0.5) the pixels (1, 0), (2, 1),
//!   (0, 2) make a whole wrapped diagonal while the diagonal (2, 0), (0, 1), (1, 2) stays off, so
//!   a flat area shows faint 45° lines. 54 of the 126 four-pixel patterns avoid it, and nested
//!   orders free of stripes at every level exist (e.g. [[2, 3, 6], [4, 1, 7], [8, 9, 5]]; Foley
//!   et al.'s clustered dither matrix [[6, 8, 4], [1, 0, 3], [5, 2, 7]] has a row stripe at
//!   level 4 instead).
//!   The classic order does not pass at level 4; we keep it because it is the pattern table
//!   the notes and Hearn & Baker give, and say so here and in the figure.
//!
//! Two layouts: [`Layout::Grow`] gives each input pixel a whole cell (the image grows n×, the
//! notes' reading: one intensity, one pattern); [`Layout::SameSize`] cuts the image into
//! n×n cells aligned at (0, 0), shows each cell's mean intensity, and crops the cells that
//! overhang the right or bottom edge (they show the pattern's top-left part).
//!
//! Limits: the level is chosen from the notes' equal intervals, so the displayed intensity
//! k/n² differs from I by up to 0.2 (2×2) or 0.1 (3×3) in a cell; a cropped border cell shows
//! only part of its pattern. Rejected: levels by `(I · levels).floor()` alone: I·10 rounds, so
//! an intensity just below 0.8 could land on level 8; the level here is checked against the
//! boundaries k/levels themselves (each the double nearest the decimal, e.g. exactly `0.8`).
//! Rejected too: a stripe-free order of our own for the 3×3 cell (it would not be the notes'
//! table, which is what a student compares the output with).

use serde::{Deserialize, Serialize};

use super::image::{BilevelImage, GreyImage};
use crate::trace::{HalftoneStep, Step, Tracer};

/// Position numbers of the 2×2 cell, by row from the top: level k turns on the numbers ≤ k.
/// Hearn & Baker's D₂ = [[3, 1], [0, 2]] plus one.
pub const ORDER_2X2: [[u8; 2]; 2] = [[4, 2], [1, 3]];

/// Position numbers of the 3×3 cell, by row from the top: Hearn & Baker's
/// D₃ = [[7, 2, 6], [4, 0, 1], [3, 8, 5]] plus one ("the elements of D₃ correspond to the
/// pixel patterns" of their ten-level figure).
pub const ORDER_3X3: [[u8; 3]; 3] = [[8, 3, 7], [5, 1, 2], [4, 9, 6]];

/// The size of a halftone cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum CellSize {
    /// 2×2 pixels, five levels.
    Two,
    /// 3×3 pixels, ten levels.
    Three,
}

impl CellSize {
    /// The side n of the cell.
    #[inline]
    pub fn n(self) -> usize {
        match self {
            CellSize::Two => 2,
            CellSize::Three => 3,
        }
    }

    /// The number of levels the notes give: 5 for 2×2, 10 for 3×3.
    #[inline]
    pub fn levels(self) -> usize {
        match self {
            CellSize::Two => 5,
            CellSize::Three => 10,
        }
    }

    /// The position number of pixel (cx, cy) of the cell, 1..=n².
    #[inline]
    pub fn order(self, cx: usize, cy: usize) -> usize {
        match self {
            CellSize::Two => ORDER_2X2[cy][cx] as usize,
            CellSize::Three => ORDER_3X3[cy][cx] as usize,
        }
    }

    /// The lower boundary of `level` (level ≥ 1): the double nearest level / levels, e.g. 0.8.
    #[inline]
    fn boundary(self, level: usize) -> f64 {
        // A quotient of two small integers is correctly rounded: 8.0 / 10.0 == 0.8 exactly.
        level as f64 / self.levels() as f64
    }
}

/// How cells are laid over the image.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Layout {
    /// One cell per input pixel: the output is n× wider and n× taller.
    #[default]
    Grow,
    /// Cells of n×n input pixels, aligned at (0, 0), each showing its mean; the output has
    /// the input's size, and the cells at the right and bottom edges may be cropped.
    SameSize,
}

/// The level of an intensity: k for k/levels ≤ I < (k+1)/levels, and the top level for
/// I up to 1.0 inclusive (the notes' "0.8 ≤ I ≤ 1.0" and "0.9 ≤ I ≤ 1.0").
///
/// Total: I < 0 gives level 0, I > 1 the top level, NaN level 0.
#[inline]
pub fn level(intensity: f64, cell: CellSize) -> usize {
    let top = cell.levels() - 1;
    if intensity.is_nan() || intensity <= 0.0 {
        return 0;
    }
    // A first guess, then correct it against the exact boundaries: the product may round
    // across a boundary by one (never more).
    let mut k = ((intensity * cell.levels() as f64).floor() as usize).min(top);
    if k > 0 && intensity < cell.boundary(k) {
        k -= 1;
    } else if k < top && intensity >= cell.boundary(k + 1) {
        k += 1;
    }
    k
}

/// Whether pixel (cx, cy) of the cell is on at `level`.
#[inline]
pub fn is_on(cell: CellSize, level: usize, cx: usize, cy: usize) -> bool {
    cell.order(cx, cy) <= level
}

/// The pattern of a level as rows of text, `#` on and `.` off (levels above the top are the top).
pub(crate) fn pattern_rows(cell: CellSize, level: usize) -> Vec<String> {
    cropped_rows(cell, level, cell.n(), cell.n())
}

fn cropped_rows(cell: CellSize, level: usize, w: usize, h: usize) -> Vec<String> {
    (0..h).map(|cy| (0..w).map(|cx| if is_on(cell, level, cx, cy) { '#' } else { '.' }).collect()).collect()
}

/// A family of parallel lines through a flat area tiled with one n×n pattern; each line wraps
/// through the cell and is numbered by `c`, 0..n.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum LineFamily {
    /// Row y = c.
    Rows,
    /// Column x = c.
    Columns,
    /// The diagonal going down to the right (y grows downwards): x − y ≡ c (mod n).
    Diagonals,
    /// The diagonal going down to the left: x + y ≡ c (mod n).
    AntiDiagonals,
}

impl LineFamily {
    /// The four families.
    pub const ALL: [LineFamily; 4] =
        [LineFamily::Rows, LineFamily::Columns, LineFamily::Diagonals, LineFamily::AntiDiagonals];

    /// The pixels (cx, cy) of line `c` of an n×n cell, one per column.
    pub fn line(self, n: usize, c: usize) -> impl Iterator<Item = (usize, usize)> {
        (0..n).map(move |t| match self {
            LineFamily::Rows => (t, c),
            LineFamily::Columns => (c, t),
            LineFamily::Diagonals => (t, (t + n - c % n) % n),
            LineFamily::AntiDiagonals => (t, (c + n - t) % n),
        })
    }
}

/// A stripe of a tiled flat area: in one family, line `full` is entirely on while the parallel
/// line `empty` is entirely off (the first of each, by number).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Stripe {
    /// The direction.
    pub family: LineFamily,
    /// A line entirely on.
    pub full: usize,
    /// A parallel line entirely off.
    pub empty: usize,
}

/// The stripes of a flat area tiled with the n×n pattern `on(cx, cy)`, at most one per family.
pub(crate) fn stripes_of(n: usize, on: impl Fn(usize, usize) -> bool) -> Vec<Stripe> {
    LineFamily::ALL
        .into_iter()
        .filter_map(|family| {
            let full = (0..n).find(|&c| family.line(n, c).all(|(x, y)| on(x, y)))?;
            let empty = (0..n).find(|&c| family.line(n, c).all(|(x, y)| !on(x, y)))?;
            Some(Stripe { family, full, empty })
        })
        .collect()
}

/// The stripes of a flat area at `level` (see the module docs): empty for every level of both
/// cells except the 3×3 level 4 (a diagonal) and the 2×2 level 2 (the checkerboard's diagonals).
pub fn stripes(cell: CellSize, level: usize) -> Vec<Stripe> {
    stripes_of(cell.n(), |cx, cy| is_on(cell, level, cx, cy))
}

/// Whether some pattern of the cell with `count` pixels on (any choice, nested or not) tiles a
/// flat area without a stripe: the bar the classic patterns are measured against. Tries all
/// 2^(n²) patterns (at most 512).
pub fn stripe_avoidable(cell: CellSize, count: usize) -> bool {
    let n = cell.n();
    (0u32..1 << (n * n))
        .filter(|mask| mask.count_ones() as usize == count)
        .any(|mask| stripes_of(n, |cx, cy| mask >> (cy * n + cx) & 1 == 1).is_empty())
}

/// Halftones a grey image with the notes' pixel patterns.
///
/// Named steps, one per cell in row order of the cells: `Cell` (position, intensity, level,
/// pattern). An empty image gives an empty output.
pub fn halftone<T: Tracer>(image: &GreyImage, cell: CellSize, layout: Layout, t: &mut T) -> BilevelImage {
    let n = cell.n();
    let (w, h) = (image.width(), image.height());
    match layout {
        Layout::Grow => {
            let mut out = BilevelImage::off(w * n, h * n);
            for y in 0..h {
                for x in 0..w {
                    let intensity = image.get(x, y);
                    let k = level(intensity, cell);
                    draw(&mut out, cell, k, x * n, y * n, n, n);
                    // Step: Cell.
                    t.emit(|| {
                        Step::Halftone(HalftoneStep::Cell {
                            x: x * n,
                            y: y * n,
                            intensity,
                            level: k,
                            pattern: pattern_rows(cell, k),
                        })
                    });
                }
            }
            out
        }
        Layout::SameSize => {
            let mut out = BilevelImage::off(w, h);
            for y0 in (0..h).step_by(n) {
                for x0 in (0..w).step_by(n) {
                    let (cw, ch) = (n.min(w - x0), n.min(h - y0));
                    // The mean about the cell's first pixel: a uniform cell's mean is then its
                    // value exactly (nine 0.8s summed are 7.199999999999999, whose ninth falls
                    // below the 0.8 boundary and shows level 7).
                    let first = image.get(x0, y0);
                    let mut sum = 0.0;
                    for y in y0..y0 + ch {
                        for x in x0..x0 + cw {
                            sum += image.get(x, y) - first;
                        }
                    }
                    let intensity = first + sum / (cw * ch) as f64;
                    let k = level(intensity, cell);
                    draw(&mut out, cell, k, x0, y0, cw, ch);
                    // Step: Cell.
                    t.emit(|| {
                        Step::Halftone(HalftoneStep::Cell {
                            x: x0,
                            y: y0,
                            intensity,
                            level: k,
                            pattern: cropped_rows(cell, k, cw, ch),
                        })
                    });
                }
            }
            out
        }
    }
}

/// Draws the top-left `cw`×`ch` part of the pattern of `level` with its corner at (x0, y0).
#[inline]
fn draw(out: &mut BilevelImage, cell: CellSize, level: usize, x0: usize, y0: usize, cw: usize, ch: usize) {
    for cy in 0..ch {
        for cx in 0..cw {
            if is_on(cell, level, cx, cy) {
                out.set(x0 + cx, y0 + cy, true);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn below(x: f64) -> f64 {
        f64::from_bits(x.to_bits() - 1)
    }

    #[test]
    fn three_by_three_levels_exactly_at_and_just_below_each_tenth() {
        for k in 1..=9usize {
            let b = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9][k - 1];
            assert_eq!(level(b, CellSize::Three), k, "at {b}");
            assert_eq!(level(below(b), CellSize::Three), k - 1, "just below {b}");
        }
        assert_eq!(level(0.0, CellSize::Three), 0);
        assert_eq!(level(1.0, CellSize::Three), 9);
        assert_eq!(level(below(1.0), CellSize::Three), 9);
    }

    #[test]
    fn two_by_two_levels_exactly_at_and_just_below_each_fifth() {
        for (k, b) in [(1, 0.2), (2, 0.4), (3, 0.6), (4, 0.8)] {
            assert_eq!(level(b, CellSize::Two), k, "at {b}");
            assert_eq!(level(below(b), CellSize::Two), k - 1, "just below {b}");
        }
        assert_eq!(level(0.0, CellSize::Two), 0);
        assert_eq!(level(1.0, CellSize::Two), 4);
    }

    #[test]
    fn eight_bit_intensities_at_boundaries_land_on_the_upper_level() {
        // 204/255 = 0.8 and 230/255 ≈ 0.902: the PNG reader's intensities.
        assert_eq!(level(204.0 / 255.0, CellSize::Three), 8);
        assert_eq!(level(204.0 / 255.0, CellSize::Two), 4);
        assert_eq!(level(51.0 / 255.0, CellSize::Two), 1);
    }

    #[test]
    fn the_orders_are_hearn_and_bakers_dither_matrices_plus_one() {
        // Hearn & Baker: D2 = [[3, 1], [0, 2]], D3 = [[7, 2, 6], [4, 0, 1], [3, 8, 5]].
        let d2 = [[3, 1], [0, 2]];
        let d3 = [[7, 2, 6], [4, 0, 1], [3, 8, 5]];
        for y in 0..2 {
            for x in 0..2 {
                assert_eq!(ORDER_2X2[y][x], d2[y][x] + 1);
            }
        }
        for y in 0..3 {
            for x in 0..3 {
                assert_eq!(ORDER_3X3[y][x], d3[y][x] + 1);
            }
        }
    }

    #[test]
    fn lines_wrap_through_the_cell() {
        let diag: Vec<_> = LineFamily::Diagonals.line(3, 1).collect();
        assert_eq!(diag, [(0, 2), (1, 0), (2, 1)]);
        let anti: Vec<_> = LineFamily::AntiDiagonals.line(3, 0).collect();
        assert_eq!(anti, [(0, 0), (1, 2), (2, 1)]);
        assert_eq!(LineFamily::Rows.line(2, 1).collect::<Vec<_>>(), [(0, 1), (1, 1)]);
        assert_eq!(LineFamily::Columns.line(2, 1).collect::<Vec<_>>(), [(1, 0), (1, 1)]);
    }

    #[test]
    fn a_full_row_beside_an_empty_one_is_a_stripe_and_a_lone_full_row_is_not() {
        // Foley's clustered level 4: the middle row on, the top row off.
        let foley4 =
            |x: usize, y: usize| [[false, false, false], [true, true, true], [false, false, true]][y][x];
        assert_eq!(stripes_of(3, foley4), [Stripe { family: LineFamily::Rows, full: 1, empty: 0 }]);
        // Rows 0 and 1 on, row 2 with one pixel: full rows but no empty one, no stripe.
        let rows = |x: usize, y: usize| y < 2 || x == 0;
        assert!(stripes_of(3, rows).is_empty());
        assert!(stripes_of(3, |_, _| false).is_empty() && stripes_of(3, |_, _| true).is_empty());
    }

    #[test]
    fn the_stripe_free_order_the_docs_name_is_stripe_free_at_every_level() {
        let alt = [[2, 3, 6], [4, 1, 7], [8, 9, 5]];
        for k in 0..=9 {
            assert!(stripes_of(3, |x, y| alt[y][x] <= k).is_empty(), "level {k}");
        }
        // And the count check of the docs: 54 of the 126 four-pixel patterns have no stripe.
        let free = (0u32..512)
            .filter(|m| m.count_ones() == 4)
            .filter(|m| stripes_of(3, |x, y| m >> (y * 3 + x) & 1 == 1).is_empty())
            .count();
        assert_eq!(free, 54);
    }

    #[test]
    fn out_of_range_and_nan_are_clamped() {
        assert_eq!(level(-1.0, CellSize::Three), 0);
        assert_eq!(level(2.0, CellSize::Three), 9);
        assert_eq!(level(f64::NAN, CellSize::Two), 0);
        assert_eq!(level(f64::INFINITY, CellSize::Two), 4);
    }

    #[test]
    fn a_uniform_same_size_cell_shows_its_own_level() {
        // Nine pixels of 204/255 = 0.8: level 8, eight of the nine on (summed plainly their
        // mean is 0.7999999999999999, level 7).
        let grey = GreyImage::from_fn(3, 3, |_, _| 204.0 / 255.0).unwrap();
        let out = halftone(&grey, CellSize::Three, Layout::SameSize, &mut crate::trace::NoTrace);
        assert_eq!(out.count_on(), 8);
        // 2×2 at 0.6 exactly: level 3 of 4 (0.6 ≤ I < 0.8).
        let grey = GreyImage::from_fn(2, 2, |_, _| 0.6).unwrap();
        let out = halftone(&grey, CellSize::Two, Layout::SameSize, &mut crate::trace::NoTrace);
        assert_eq!(out.count_on(), 3);
    }
}
