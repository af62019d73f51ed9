//! How well a bilevel image stands for a grey one: the mean intensity kept (over the image and
//! per cell) and a perceptual error, the difference after both are blurred by a Gaussian of
//! standard deviation σ — a model of the eye averaging a small area seen from a distance, as
//! the notes' "Halftone Shading" explains halftoning.
//!
//! The grey reference is first brought to the bilevel image's size by repeating each pixel
//! (an image that grew n× by the patterns is compared with the input at n×). The blur is
//! separable, truncated at 3σ, with the edge pixels repeated beyond the border.

use crate::shade::image::{BilevelImage, GreyImage};

/// The accuracy of one bilevel rendition of a grey image.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Accuracy {
    /// |mean(bilevel) − mean(grey)| over the whole image.
    pub mean_error: f64,
    /// The largest |mean − mean| over the cells (side `cell` pixels of the bilevel image).
    pub cell_error_max: f64,
    /// The average |mean − mean| over the cells.
    pub cell_error_mean: f64,
    /// The root-mean-square difference of the two images after a Gaussian blur of σ pixels.
    pub perceptual_error: f64,
}

/// The grey image repeated `s` times along each side (each pixel becomes an s×s block).
pub(crate) fn upsample(image: &GreyImage, s: usize) -> GreyImage {
    if s <= 1 {
        return image.clone();
    }
    GreyImage::from_fn(image.width() * s, image.height() * s, |x, y| image.get(x / s, y / s))
        .unwrap_or_else(|_| image.clone())
}

/// A Gaussian blur of standard deviation `sigma` pixels; σ ≤ 0 (or NaN) returns a copy.
pub(crate) fn gaussian_blur(image: &GreyImage, sigma: f64) -> GreyImage {
    let (w, h) = (image.width(), image.height());
    if sigma.is_nan() || sigma <= 0.0 || w == 0 || h == 0 {
        return image.clone();
    }
    let radius = (3.0 * sigma).ceil() as isize;
    let mut kernel: Vec<f64> =
        (-radius..=radius).map(|i| (-(i * i) as f64 / (2.0 * sigma * sigma)).exp()).collect();
    let total: f64 = kernel.iter().sum();
    kernel.iter_mut().for_each(|k| *k /= total);
    let across = blur_pass(image.pixels(), w, h, &kernel, true);
    let mut down = blur_pass(&across, w, h, &kernel, false);
    // A convex combination of values in [0, 1] stays there, up to rounding.
    down.iter_mut().for_each(|v| *v = v.clamp(0.0, 1.0));
    GreyImage::new(w, h, down).unwrap_or_else(|_| image.clone())
}

/// One pass of a separable blur along rows (`along_x`) or columns, the edge pixels repeated.
fn blur_pass(src: &[f64], w: usize, h: usize, kernel: &[f64], along_x: bool) -> Vec<f64> {
    let radius = (kernel.len() / 2) as isize;
    let (len, step) = if along_x { (w, 1) } else { (h, w) };
    let mut out = vec![0.0; w * h];
    for y in 0..h {
        for x in 0..w {
            let (at, base) = if along_x { (x, y * w) } else { (y, x) };
            out[y * w + x] = kernel
                .iter()
                .enumerate()
                .map(|(k, c)| {
                    c * src[base
                        + (at as isize + k as isize - radius).clamp(0, len as isize - 1) as usize * step]
                })
                .sum();
        }
    }
    out
}

/// Measures a bilevel rendition against its grey input. `cell` is the side of the cells whose
/// means are compared, in pixels of the bilevel image (cropped at the edges); `sigma` the blur.
///
/// The grey image is repeated to the bilevel image's size when that is a whole multiple of
/// it; otherwise (or for empty images) the result is all zeros except what can be measured.
pub fn accuracy(grey: &GreyImage, bilevel: &BilevelImage, cell: usize, sigma: f64) -> Accuracy {
    let (w, h) = (bilevel.width(), bilevel.height());
    let s = if grey.width() > 0 { w / grey.width() } else { 1 };
    let reference = upsample(grey, s.max(1));
    if reference.width() != w || reference.height() != h || w == 0 || h == 0 {
        return Accuracy {
            mean_error: 0.0,
            cell_error_max: 0.0,
            cell_error_mean: 0.0,
            perceptual_error: 0.0,
        };
    }
    let mean_error = (bilevel.mean() - reference.mean()).abs();
    let cell = cell.max(1);
    let (mut max, mut sum, mut count) = (0.0f64, 0.0, 0usize);
    for y0 in (0..h).step_by(cell) {
        for x0 in (0..w).step_by(cell) {
            let (mut g, mut b, mut n) = (0.0, 0.0, 0.0);
            for y in y0..(y0 + cell).min(h) {
                for x in x0..(x0 + cell).min(w) {
                    g += reference.get(x, y);
                    b += if bilevel.get(x, y) { 1.0 } else { 0.0 };
                    n += 1.0;
                }
            }
            let e = ((b - g) / n).abs();
            max = max.max(e);
            sum += e;
            count += 1;
        }
    }
    let a = gaussian_blur(&reference, sigma);
    let b = gaussian_blur(&bilevel.to_grey(), sigma);
    let sq: f64 = a.pixels().iter().zip(b.pixels()).map(|(p, q)| (p - q) * (p - q)).sum();
    Accuracy {
        mean_error,
        cell_error_max: max,
        cell_error_mean: sum / count as f64,
        perceptual_error: (sq / (w * h) as f64).sqrt(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_blur_keeps_a_flat_image_flat_and_spreads_a_point_symmetrically() {
        let flat = gaussian_blur(&GreyImage::flat(9, 7, 0.4), 2.0);
        assert!(flat.pixels().iter().all(|&v| (v - 0.4).abs() < 1e-12));
        let point = GreyImage::from_fn(9, 9, |x, y| if (x, y) == (4, 4) { 1.0 } else { 0.0 }).unwrap();
        let b = gaussian_blur(&point, 1.0);
        assert!((b.get(3, 4) - b.get(5, 4)).abs() < 1e-15 && (b.get(4, 3) - b.get(3, 4)).abs() < 1e-15);
        assert!(b.get(4, 4) > b.get(3, 4) && b.get(3, 4) > b.get(3, 3));
        assert!((b.pixels().iter().sum::<f64>() - 1.0).abs() < 1e-9, "no intensity lost away from the edges");
    }

    #[test]
    fn a_bilevel_image_equal_to_its_grey_input_has_no_error() {
        let grey = GreyImage::from_fn(6, 4, |x, _| if x < 3 { 0.0 } else { 1.0 }).unwrap();
        let bilevel = BilevelImage::from_rows(&["...###"; 4]).unwrap();
        let a = accuracy(&grey, &bilevel, 2, 2.0);
        assert_eq!((a.mean_error, a.cell_error_max, a.perceptual_error), (0.0, 0.0, 0.0));
        let off = BilevelImage::off(6, 4);
        assert!((accuracy(&grey, &off, 2, 2.0).mean_error - 0.5).abs() < 1e-12);
    }
}
