//! Ordered dithering with Bayer's matrices (2×2, 4×4, 8×8): the method a user compares the
//! notes' halftone patterns with.
//!
//! Source: B. E. Bayer, "An optimum method for two-level rendition of continuous-tone
//! pictures" (IEEE ICC, 1973); Hearn & Baker, *Computer Graphics*, "Halftone Patterns and
//! Dithering Techniques" (dither matrices); the notes' "Halftone Shading" for the idea. Where
//! a pattern trades resolution for levels (the image grows n×), ordered dither keeps the image's size: pixel (x, y) is compared with
//! the matrix entry D at (x mod n, y mod n) and turned on when I > (D + 0.5) / n². A flat area
//! of intensity I therefore shows, in each n×n tile, the pixels whose entry is below I·n² − ½:
//! round(I·n²) of them, n² + 1 levels, nested as the patterns are.
//!
//! The matrices are Bayer's recursive ones, D₂ = [[0, 2], [3, 1]] and
//! D₂ₙ(x, y) = 4·Dₙ(x mod n, y mod n) + D₂(⌊x / n⌋, ⌊y / n⌋): the entries of each step of the
//! recursion spread as far apart as the tile allows (dispersed dots, no clusters). Hearn &
//! Baker's D₂ = [[3, 1], [0, 2]] (the order of the 2×2 patterns, `halftone.rs`) is the same
//! matrix with its rows swapped: both put the first two levels on a diagonal.
//!
//! Limits: the tile repeats, so a flat area shows a regular texture; the comparison I·n² >
//! D + ½ is exact in f64 (n² is a power of two). Rejected: the threshold D / n², which shows
//! ceil(I·n²) pixels of a flat tile (biased bright by up to 1/n²); the centred (D + ½) / n²
//! keeps the mean of a flat tile within 1/(2n²) of I.

use serde::{Deserialize, Serialize};

use super::image::{BilevelImage, GreyImage};
use crate::trace::{HalftoneStep, Step, Tracer};

/// Bayer's 2×2 matrix, by row from the top.
pub(crate) const BAYER_2: [[u8; 2]; 2] = [[0, 2], [3, 1]];

/// Bayer's 4×4 matrix, by row from the top.
pub(crate) const BAYER_4: [[u8; 4]; 4] = [[0, 8, 2, 10], [12, 4, 14, 6], [3, 11, 1, 9], [15, 7, 13, 5]];

/// Bayer's 8×8 matrix, built from the 4×4 one by the recursion.
pub(crate) const BAYER_8: [[u8; 8]; 8] = {
    let mut m = [[0u8; 8]; 8];
    let mut y = 0;
    while y < 8 {
        let mut x = 0;
        while x < 8 {
            m[y][x] = 4 * BAYER_4[y % 4][x % 4] + BAYER_2[y / 4][x / 4];
            x += 1;
        }
        y += 1;
    }
    m
};

/// The size of a Bayer matrix.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum BayerSize {
    /// 2×2: five levels.
    Two,
    /// 4×4: seventeen levels.
    Four,
    /// 8×8: sixty-five levels.
    Eight,
}

impl BayerSize {
    /// The side n of the matrix.
    #[inline]
    pub fn n(self) -> usize {
        match self {
            BayerSize::Two => 2,
            BayerSize::Four => 4,
            BayerSize::Eight => 8,
        }
    }

    /// The entry at (x mod n, y mod n).
    #[inline]
    pub fn entry(self, x: usize, y: usize) -> usize {
        match self {
            BayerSize::Two => BAYER_2[y % 2][x % 2] as usize,
            BayerSize::Four => BAYER_4[y % 4][x % 4] as usize,
            BayerSize::Eight => BAYER_8[y % 8][x % 8] as usize,
        }
    }

    /// The threshold of an entry, (D + 0.5) / n².
    #[inline]
    pub fn threshold(self, entry: usize) -> f64 {
        (entry as f64 + 0.5) / (self.n() * self.n()) as f64
    }
}

/// Dithers a grey image with a Bayer matrix; the output has the input's size.
///
/// Named steps, one per pixel in row order: `Threshold` (pixel, intensity, entry, threshold,
/// verdict). An empty image gives an empty output.
pub fn dither<T: Tracer>(image: &GreyImage, size: BayerSize, t: &mut T) -> BilevelImage {
    let (w, h) = (image.width(), image.height());
    let n2 = (size.n() * size.n()) as f64;
    let mut out = BilevelImage::off(w, h);
    for y in 0..h {
        for x in 0..w {
            let intensity = image.get(x, y);
            let entry = size.entry(x, y);
            // I > (D + ½)/n², compared as I·n² > D + ½: exact, n² is a power of two.
            let on = intensity * n2 > entry as f64 + 0.5;
            out.set(x, y, on);
            // Step: Threshold.
            t.emit(|| {
                Step::Halftone(HalftoneStep::Threshold {
                    x,
                    y,
                    intensity,
                    entry,
                    threshold: size.threshold(entry),
                    on,
                })
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_8x8_matrix_is_a_permutation_of_0_to_63_with_bayers_first_row() {
        let mut seen = [false; 64];
        for row in BAYER_8 {
            for v in row {
                assert!(!seen[v as usize]);
                seen[v as usize] = true;
            }
        }
        // Bayer's published first row of the 8×8 matrix.
        assert_eq!(BAYER_8[0], [0, 32, 8, 40, 2, 34, 10, 42]);
        assert_eq!(BAYER_8[1], [48, 16, 56, 24, 50, 18, 58, 26]);
    }

    #[test]
    fn the_4x4_matrix_follows_the_recursion_from_the_2x2() {
        for y in 0..4 {
            for x in 0..4 {
                assert_eq!(BAYER_4[y][x], 4 * BAYER_2[y % 2][x % 2] + BAYER_2[y / 2][x / 2]);
            }
        }
    }
}
