//! The two images of shading: a grey image (intensities in [0, 1]) and a bilevel image (each
//! pixel on or off), both row-major from the top row, pixel (x, y) at index `y * width + x`.
//!
//! Intensity 1 is full intensity (a lit pixel, white on screen), 0 is none (black); a bilevel
//! pixel that is *on* shows intensity 1. These are the only image types of the engine's
//! shading and halftoning; the `tools` crate turns them into PNGs.
//!
//! Rejected: `image::GrayImage` (u8) as the library's image: the algorithms work in f64, the
//! notes' level boundaries (0.8 ≤ I < 0.9) are decimal, and the library does no image IO.

use thiserror::Error;

/// Why an image could not be made.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ImageError {
    /// The pixel list does not hold `width * height` values.
    #[error("an image of {width}×{height} needs {} pixels, got {len}", width * height)]
    WrongLength {
        /// The width asked for.
        width: usize,
        /// The height asked for.
        height: usize,
        /// How many pixels were given.
        len: usize,
    },
    /// A pixel is NaN or infinite.
    #[error("pixel ({x}, {y}) is not a finite number")]
    NotFinite {
        /// Column.
        x: usize,
        /// Row.
        y: usize,
    },
    /// A pixel lies outside [0, 1].
    #[error("pixel ({x}, {y}) has intensity {value}, outside [0, 1]")]
    OutOfRange {
        /// Column.
        x: usize,
        /// Row.
        y: usize,
        /// The value given.
        value: f64,
    },
}

/// A grid of pixels, row-major from the top row: the shape both images share.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PixelGrid<T> {
    width: usize,
    height: usize,
    pixels: Vec<T>,
}

/// A grey image: intensities in [0, 1], row-major from the top row.
pub type GreyImage = PixelGrid<f64>;

/// A bilevel image: each pixel on (intensity 1) or off (intensity 0), row-major from the top row.
pub type BilevelImage = PixelGrid<bool>;

impl<T: Copy> PixelGrid<T> {
    /// The width in pixels.
    #[inline]
    pub fn width(&self) -> usize {
        self.width
    }

    /// The height in pixels.
    #[inline]
    pub fn height(&self) -> usize {
        self.height
    }

    /// The pixels, row-major from the top row.
    #[inline]
    pub fn pixels(&self) -> &[T] {
        &self.pixels
    }

    /// The pixel at (x, y). Panics outside the image, like slice indexing.
    #[inline]
    pub fn get(&self, x: usize, y: usize) -> T {
        self.pixels[y * self.width + x]
    }
}

impl GreyImage {
    /// Makes an image from its pixels, row-major from the top row.
    ///
    /// Fails when the list is not `width * height` long or a value is non-finite or outside
    /// [0, 1]. A 0×N image is allowed (it has no pixels).
    ///
    /// # Errors
    ///
    /// [`ImageError::WrongLength`] when the list is not `width * height` long, [`ImageError::NotFinite`] or
    /// [`ImageError::OutOfRange`] for a pixel, with its place.
    pub fn new(width: usize, height: usize, pixels: Vec<f64>) -> Result<Self, ImageError> {
        if width.checked_mul(height) != Some(pixels.len()) {
            return Err(ImageError::WrongLength { width, height, len: pixels.len() });
        }
        for (i, &value) in pixels.iter().enumerate() {
            let (x, y) = (i % width, i / width);
            if !value.is_finite() {
                return Err(ImageError::NotFinite { x, y });
            }
            if !(0.0..=1.0).contains(&value) {
                return Err(ImageError::OutOfRange { x, y, value });
            }
        }
        Ok(PixelGrid { width, height, pixels })
    }

    /// Makes an image by asking `f(x, y)` for each pixel; values are checked as in [`new`](Self::new).
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new): a pixel non-finite or outside [0, 1].
    pub fn from_fn(
        width: usize,
        height: usize,
        mut f: impl FnMut(usize, usize) -> f64,
    ) -> Result<Self, ImageError> {
        let mut pixels = Vec::with_capacity(width * height);
        for y in 0..height {
            for x in 0..width {
                pixels.push(f(x, y));
            }
        }
        Self::new(width, height, pixels)
    }

    /// An image of one intensity, clamped to [0, 1] (NaN becomes 0).
    pub fn flat(width: usize, height: usize, intensity: f64) -> Self {
        let v = if intensity.is_nan() { 0.0 } else { intensity.clamp(0.0, 1.0) };
        PixelGrid { width, height, pixels: vec![v; width * height] }
    }

    /// The mean intensity; 0 for an empty image.
    pub fn mean(&self) -> f64 {
        if self.pixels.is_empty() { 0.0 } else { self.pixels.iter().sum::<f64>() / self.pixels.len() as f64 }
    }
}

impl BilevelImage {
    /// An image with every pixel off.
    pub fn off(width: usize, height: usize) -> Self {
        PixelGrid { width, height, pixels: vec![false; width * height] }
    }

    /// Makes an image from rows of text, `#` for on and `.` for off (the corpus's form);
    /// `None` when the rows differ in length or hold another character.
    pub fn from_rows(rows: &[impl AsRef<str>]) -> Option<Self> {
        let height = rows.len();
        let width = rows.first().map_or(0, |r| r.as_ref().chars().count());
        let mut on = Vec::with_capacity(width * height);
        for row in rows {
            let row = row.as_ref();
            if row.chars().count() != width {
                return None;
            }
            for c in row.chars() {
                on.push(match c {
                    '#' => true,
                    '.' => false,
                    _ => return None,
                });
            }
        }
        Some(PixelGrid { width, height, pixels: on })
    }

    /// The rows as text, `#` for on and `.` for off.
    pub fn to_rows(&self) -> Vec<String> {
        (0..self.height)
            .map(|y| (0..self.width).map(|x| if self.get(x, y) { '#' } else { '.' }).collect())
            .collect()
    }

    /// Turns (x, y) on or off. Panics outside the image, like slice indexing.
    #[inline]
    pub fn set(&mut self, x: usize, y: usize, on: bool) {
        self.pixels[y * self.width + x] = on;
    }

    /// How many pixels are on.
    pub fn count_on(&self) -> usize {
        self.pixels.iter().filter(|&&b| b).count()
    }

    /// The mean intensity (the fraction of pixels on); 0 for an empty image.
    pub fn mean(&self) -> f64 {
        if self.pixels.is_empty() { 0.0 } else { self.count_on() as f64 / self.pixels.len() as f64 }
    }

    /// The image as grey intensities (on = 1, off = 0).
    pub(crate) fn to_grey(&self) -> GreyImage {
        PixelGrid {
            width: self.width,
            height: self.height,
            pixels: self.pixels.iter().map(|&b| if b { 1.0 } else { 0.0 }).collect(),
        }
    }
}
