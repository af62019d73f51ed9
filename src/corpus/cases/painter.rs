//! The painter's algorithm's cases: a scene, and the picture it paints (one character per
//! pixel: the polygon's one-character id, `.` for the background) with the paint order.
//!
//! ```ron
//! Painter(
//!   source: "notes, Depth Sorts (Painter's Algo), test (a); hand calculation: ...",
//!   scene: ( viewport: (width: 4, height: 2), polygons: [ ... ] ),
//!   expect: (
//!     output: ( rows: ["AABB", "AABB"] ),
//!     steps: Exact([ Painter(Sorted(order: ["A", "B"])), ... ]),
//!   ),
//! )
//! ```

use serde::{Deserialize, Serialize};

use crate::corpus::{Expect, Family, RunError, Tolerance};
use crate::hidden::painter::{PainterOptions, painter_with};
use crate::scene::{Scene, SceneSpec};
use crate::trace::Tracer;

/// A `Painter` case.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PainterCase {
    /// Where the case comes from: a section of the notes, or "hand calculation: ..".
    pub source: String,
    /// The float tolerance: |got − expected| ≤ atol + rtol·|expected| (rtol 1e-9, atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// The scene, screen space unless it has a camera.
    pub scene: SceneSpec,
    /// The most splits (default: the bound of [`crate::hidden::painter::split_bound`]).
    #[serde(default)]
    pub max_splits: Option<usize>,
    /// The picture painted (one character per pixel), and the steps.
    pub expect: Expect<PainterOutput>,
}

/// What the painter's algorithm gives.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PainterOutput {
    /// The picture, a string per row from the top. (The paint order is in the trace: its
    /// `Paint` steps.)
    pub rows: Vec<String>,
}

/// The picture of an id buffer: one character per pixel (the polygon's id, which must be one
/// character), `.` for the background.
///
/// # Errors
///
/// [`RunError::Input`] when a polygon's id is not one character.
pub fn picture(scene: &Scene, ids: &[u32]) -> Result<Vec<String>, RunError> {
    if let Some(p) = scene.polygons.iter().find(|p| p.id.chars().count() != 1) {
        return Err(RunError::Input(format!(
            "polygon {:?}: id: a case's picture needs one-character ids",
            p.id
        )));
    }
    let w = scene.viewport.width as usize;
    Ok(ids
        .chunks(w)
        .map(|row| {
            row.iter()
                .map(|&i| match scene.polygons.get(i as usize) {
                    Some(p) => p.id.chars().next().unwrap_or('?'),
                    None => '.',
                })
                .collect()
        })
        .collect())
}

family!(PainterCase, PainterOutput, |this, t| {
    let scene = Scene::from_spec(&this.scene)?;
    let frame = painter_with(&scene, &PainterOptions { max_splits: this.max_splits }, t);
    Ok(PainterOutput { rows: picture(&scene, &frame.ids)? })
});
