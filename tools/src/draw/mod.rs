//! Drawing for the lecture figures: a [`Canvas`] over tiny-skia with text in the bundled font,
//! the shapes a figure is made of, grids of labelled data cells, legends, and a small chart
//! module. One concern per file:
//!
//! - [`palette`]: the colours every figure shares (a consistent code across the set);
//! - [`text`]: the bundled DejaVu Sans, glyphs rasterised by fontdue and composited onto the
//!   pixmap, aligned left, centre or right;
//! - [`canvas`]: the pixmap, white background, lines, arrows, polygons, circles, rectangles;
//! - [`cells`]: grids of pixel-exact labelled cells (the depth buffer's tables, halftone
//!   patterns);
//! - [`legend`]: a key of colour swatches and labels;
//! - [`frame`]: a figure's title and the notes' section it illustrates;
//! - [`place`]: label placement, the best of a few candidate boxes that overlaps no text or
//!   mark already placed;
//! - [`view`]: scene coordinates fitted onto a rectangle of the canvas (the hidden-surface
//!   figures' screen views);
//! - [`chart`]: axes with ticks and units, linear and log scales, lines, markers and a legend
//!   (reused by `chiaro chart`).
//!
//! Figures are for slides: 1600 × 1000 pixels, labels of 26 px and more, white background.
//! All PNG writing goes through [`crate::output`].
//!
//! Rejected: an SVG backend (resvg would raster it again for the PNGs the slides need, and the
//! text would depend on the viewer's fonts); drawing text as paths from the font's outlines
//! (fontdue's coverage bitmaps are exact at the size drawn and need no path per glyph).

pub mod canvas;
pub mod cells;
pub mod chart;
pub mod frame;
pub mod legend;
pub mod palette;
pub mod place;
pub mod text;
pub mod view;
#[cfg(test)]
mod vision;

pub use canvas::Canvas;

pub use text::Align;
