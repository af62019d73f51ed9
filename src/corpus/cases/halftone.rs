//! Halftone cases (notes, "Halftone Shading"): a small grey image through one bilevel method.
//!
//! ```ron
//! Halftone(
//!   source: "notes, Halftone Shading, 3×3 pixel patterns",
//!   method: Patterns3x3,
//!   layout: Grow,                                   // optional: Grow (default) or SameSize
//!   image: (width: 1, height: 1, pixels: [0.8]),
//!   expect: (
//!     output: (rows: ["###", "###", "#.#"]),        // the bilevel image, `#` on, `.` off
//!     steps: Exact([ Halftone(Cell(x: 0, y: 0, intensity: 0.8, level: 8, pattern: ["###", "###", "#.#"])) ]),
//!   ),
//! )
//! ```

use serde::{Deserialize, Serialize};

use crate::corpus::{Expect, Family, RunError, Tolerance};
use crate::shade::{BilevelMethod, GreyImage, Layout};
use crate::trace::Tracer;

/// A grey image as a case writes it: width, height and the pixels row-major from the top.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GreyInput {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Intensities in [0, 1], row-major from the top row.
    pub pixels: Vec<f64>,
}

/// What a halftone case produces: the bilevel image as rows, `#` on and `.` off.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BilevelOutput {
    /// The rows from the top.
    pub rows: Vec<String>,
}

/// A halftone case.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HalftoneCase {
    /// Where it comes from.
    pub source: String,
    /// The float tolerance (`Tolerance`: rtol 1e-9 and atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// How grey is made of on and off pixels: the notes' patterns, ordered dither or error diffusion.
    pub method: BilevelMethod,
    /// The layout of the patterns (ignored by dither and error diffusion).
    #[serde(default)]
    pub layout: Layout,
    /// The input image.
    pub image: GreyInput,
    /// What it expects.
    pub expect: Expect<BilevelOutput>,
}

impl Family for HalftoneCase {
    type Output = BilevelOutput;
    fn source(&self) -> &str {
        &self.source
    }
    fn tolerance(&self) -> Tolerance {
        self.tolerance
    }
    fn expect(&self) -> &Expect<BilevelOutput> {
        &self.expect
    }
    fn run<T: Tracer>(&self, tracer: &mut T) -> Result<BilevelOutput, RunError> {
        let image = GreyImage::new(self.image.width, self.image.height, self.image.pixels.clone())?;
        let out = self.method.apply(&image, self.layout, tracer);
        Ok(BilevelOutput { rows: out.to_rows() })
    }
}
