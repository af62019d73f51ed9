//! The readable forms of a step: its kind (for counting), one line of RON (for pasting into a
//! corpus case) and one sentence in the notes' words, with the numbers (for reading).
//!
//! A sentence sometimes needs what an earlier step said: a z-buffer test names the polygon by
//! its id and the one stored at the pixel, Warnock's classifications are indented under their
//! area, a halftone level is out of the levels of its cell size. A [`Narrator`] keeps that
//! little (bounded by the steps it has read), so a trace can be told as it streams.

mod colour;
mod hidden;
mod kind;
mod other;
mod shading;

use std::collections::HashMap;
use std::fmt;

pub use kind::{StepKind, kind_of, step_line, write_text};

use super::Step;

/// One step told in words, and how deep it is nested (Warnock's levels, the painter's pairs,
/// a span's pixels), for indentation.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Sentence {
    /// The nesting depth, 0 at the top.
    pub depth: usize,
    /// The sentence.
    pub text: String,
}

/// Tells the steps of a trace one by one, remembering what later sentences need.
#[derive(Debug, Default, Clone)]
pub struct Narrator {
    /// Polygon ids by index, from the z-buffer's `Polygon` steps.
    ids: Vec<String>,
    /// The z-buffer's current polygon (its pixels are nested under it).
    in_polygon: bool,
    /// The polygon each replaced pixel now holds.
    owner: HashMap<(u32, u32), usize>,
    /// Warnock's level of the current area.
    level: usize,
    /// The largest halftone cell side seen (a cell overhanging the image is cropped).
    cell: usize,
}

impl Narrator {
    /// A narrator that has read nothing yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// The sentence for the next step of the trace.
    pub fn say(&mut self, step: &Step) -> Sentence {
        let (depth, text) = match step {
            Step::Z(s) => self.z(s),
            Step::BackFace(s) => (0, hidden::backface(s)),
            Step::Painter(s) => hidden::painter(s),
            Step::Warnock(s) => self.warnock(s),
            Step::Raster(s) => (1, hidden::raster(s)),
            Step::Halftone(s) => self.halftone(s),
            Step::Shade(s) => shading::shade(s),
            Step::Light(s) => (0, shading::light(s)),
            Step::Colour(s) => (0, colour::colour(s)),
            Step::Cie(s) => (0, colour::cie(s)),
            Step::Scene(s) => (0, other::scene(s)),
            Step::Motion(s) => other::motion(s),
            Step::Truncated { after } => {
                (0, format!("the trace stops here: only its first {after} steps were kept"))
            }
        };
        Sentence { depth, text }
    }

    /// A polygon's name: its id when a step has given it, else its index.
    fn polygon(&self, index: usize) -> String {
        match self.ids.get(index) {
            Some(id) if !id.is_empty() => id.clone(),
            _ => format!("#{index}"),
        }
    }
}

/// Every step of a trace told in words.
pub fn sentences(steps: &[Step]) -> Vec<Sentence> {
    let mut narrator = Narrator::new();
    steps.iter().map(|s| narrator.say(s)).collect()
}

/// Writes a trace as sentences: one line per step, numbered from 0 (a step's index in the
/// trace, as a figure drawn part-way through counts them), indented by nesting.
///
/// # Errors
///
/// The writer's error.
pub fn write_sentences(steps: &[Step], out: &mut impl fmt::Write) -> fmt::Result {
    let width = steps.len().max(1).to_string().len();
    let mut narrator = Narrator::new();
    for (i, step) in steps.iter().enumerate() {
        let s = narrator.say(step);
        writeln!(out, "{i:>width$}  {:indent$}{}", "", s.text, indent = 2 * s.depth)?;
    }
    Ok(())
}

/// A number as a reader writes it: at most four decimals, no trailing zeros, ∞ for infinity;
/// a very small non-zero number in scientific form rather than as 0.
pub fn num(v: f64) -> String {
    if v.is_nan() {
        return "NaN".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "∞".into() } else { "-∞".into() };
    }
    if v != 0.0 && v.abs() < 5e-5 {
        return format!("{v:.2e}");
    }
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// A vector or triple as `(x, y, z)`.
pub(crate) fn vector(v: &[f64]) -> String {
    let parts: Vec<String> = v.iter().map(|&x| num(x)).collect();
    format!("({})", parts.join(", "))
}

/// An intensity or colour: one number when the channels agree (a grey), else the triple.
pub(crate) fn intensity(v: &[f64; 3]) -> String {
    if v[0] == v[1] && v[1] == v[2] { num(v[0]) } else { vector(v) }
}

#[cfg(test)]
mod tests;
