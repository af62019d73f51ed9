//! Halftoning figures (notes, "Halftone Shading"), one file each: the table of pixel patterns
//! for every level of a cell size, drawn from a `Halftone` case's trace ([`patterns`]); a
//! dither or error-diffusion case's pixels ([`pixels`]); a grey ramp through every bilevel
//! method side by side ([`ramp`]).
//!
//! One convention in all three, the way a print shows them: a pixel that is on is light
//! (white), one that is off is a printed dot (black); so the brightest level is white and a
//! dark grey prints mostly black.

pub mod patterns;
pub mod pixels;
pub mod ramp;

use anyhow::Result;
use chiaro::corpus::cases::halftone::HalftoneCase;
use chiaro::shade::BilevelMethod;
use chiaro::shade::dither::BayerSize;
use chiaro::shade::halftone::CellSize;
use chiaro::trace::Step;

use crate::draw::Canvas;
use crate::draw::cells::Grid;
use crate::draw::palette::{Rgb, WHITE};

pub use ramp::ramp;

/// The colour of a pixel that is on: light, no ink.
pub const ON: Rgb = WHITE;
/// The colour of a pixel that is off: a printed dot.
pub const OFF: Rgb = Rgb(0, 0, 0);

/// A pixel's colour in every halftone figure.
pub fn pixel_colour(on: bool) -> Rgb {
    if on { ON } else { OFF }
}

/// A frame `pad` pixels outside a grid, solid or dashed.
pub(crate) fn outline(c: &mut Canvas, g: &Grid, pad: f32, colour: Rgb, width: f32, dash: Option<f32>) {
    let (x0, y0) = (g.x as f32 - pad, g.y as f32 - pad);
    let (x1, y1) = (g.x as f32 + g.width() as f32 + pad, g.y as f32 + g.height() as f32 + pad);
    c.stroke_polygon(&[(x0, y0), (x1, y0), (x1, y1), (x0, y1)], colour, width, dash);
}

/// Draws a halftone case: the pattern table for the notes' patterns, the pixels otherwise.
pub fn draw(c: &mut Canvas, case: &HalftoneCase, steps: &[Step], step: Option<usize>) -> Result<()> {
    match case.method {
        BilevelMethod::Patterns2x2 => patterns::pattern_table(c, CellSize::Two, steps, step),
        BilevelMethod::Patterns3x3 => patterns::pattern_table(c, CellSize::Three, steps, step),
        BilevelMethod::Bayer2 => pixels::pixels(c, case, Some(BayerSize::Two), steps, step),
        BilevelMethod::Bayer4 => pixels::pixels(c, case, Some(BayerSize::Four), steps, step),
        BilevelMethod::Bayer8 => pixels::pixels(c, case, Some(BayerSize::Eight), steps, step),
        BilevelMethod::FloydSteinberg => pixels::pixels(c, case, None, steps, step),
    }
}

#[cfg(test)]
fn case(name: &str) -> chiaro::corpus::Case {
    chiaro::corpus::load_case(&crate::replay::corpus_root().join("halftone").join(name))
        .expect("the case loads")
}

/// A point inside cell (`i`, `j`) of `g`: its middle.
#[cfg(test)]
fn inside(g: &Grid, i: usize, j: usize) -> (u32, u32) {
    let (x, y, s) = g.rect(i, j);
    (x as u32 + s / 2, y as u32 + s / 2)
}
