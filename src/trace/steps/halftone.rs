use serde::{Deserialize, Serialize};

/// Halftoning (notes, Halftone Shading): pixel patterns, ordered dither, error diffusion.
/// Intensities are 0..1 (0 black, 1 white); pixels are counted from the top-left, x to the
/// right, y down.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum HalftoneStep {
    /// Halftone patterns: one cell. `x`, `y` is the cell's top-left pixel in the output,
    /// `intensity` the intensity it stands for (the input pixel, or the mean of the cell's
    /// input pixels at the same size), `level` the level chosen, and `pattern` its rows as
    /// drawn (`#` on, `.` off; cropped where a cell overhangs the image).
    Cell {
        /// The column of the cell's top-left pixel in the output image.
        x: usize,
        /// The row of the cell's top-left pixel in the output image.
        y: usize,
        /// The intensity (0..1) the cell stands for.
        intensity: f64,
        /// The level chosen: how many of the cell's pixels are on (0 for black).
        level: usize,
        /// The cell's rows as drawn, top first: `#` a pixel on, `.` off.
        pattern: Vec<String>,
    },
    /// Ordered dither: pixel (`x`, `y`) against the Bayer matrix `entry` at its place, whose
    /// threshold is (entry + 0.5) / n²; on when the intensity is above it.
    Threshold {
        /// The pixel's column.
        x: usize,
        /// The pixel's row.
        y: usize,
        /// The pixel's input intensity (0..1).
        intensity: f64,
        /// The dither matrix's entry at (x mod n, y mod n): its place in the turn-on order.
        entry: usize,
        /// The threshold (entry + 0.5) / n² the intensity is compared with.
        threshold: f64,
        /// Whether the pixel is set on (white): the intensity is above the threshold.
        on: bool,
    },
    /// Error diffusion: pixel (`x`, `y`) with its input `intensity` and the error it has
    /// received (`value` = intensity + received) is set on when `value` ≥ 0.5; `error` =
    /// value − (1 if on else 0) is handed to the neighbours (the `Share` steps that follow).
    Quantise {
        /// The pixel's column.
        x: usize,
        /// The pixel's row.
        y: usize,
        /// The pixel's input intensity (0..1).
        intensity: f64,
        /// The intensity plus the error received from the pixels already quantised.
        value: f64,
        /// Whether the pixel is set on (white): `value` ≥ 0.5.
        on: bool,
        /// What the pixel could not show, value − (1 if on else 0), shared among its neighbours.
        error: f64,
    },
    /// Error diffusion: the share `sixteenths`/16 · error handed to (`to_x`, `to_y`);
    /// `inside` is false when that neighbour is off the image and the share is lost.
    Share {
        /// The neighbour's column (−1 or the width when it is off the image).
        to_x: i64,
        /// The neighbour's row (the height when it is off the image).
        to_y: i64,
        /// Floyd–Steinberg's weight for this neighbour, in sixteenths (7, 3, 5 or 1).
        sixteenths: u8,
        /// The error handed on: sixteenths/16 · the pixel's error.
        amount: f64,
        /// Whether the neighbour is on the image (else the share is lost).
        inside: bool,
    },
}
