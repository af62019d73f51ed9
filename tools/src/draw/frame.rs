//! A figure's frame: the title at the top, the notes' section it illustrates under it.

use super::canvas::Canvas;
use super::palette::{INK, MUTED};
use super::text::{self, Align, Style};

/// The height taken by the title and the section line, in pixels; the figure's content starts below.
pub const TOP: f32 = 130.0;

/// The title's size in pixels.
pub const TITLE: f32 = 46.0;
/// The size of ordinary labels.
pub const LABEL: f32 = 28.0;
/// The size of small labels (ticks, indices).
pub const SMALL: f32 = 24.0;

/// Draws the title and, under it, "Notes: <section>".
pub fn title(canvas: &mut Canvas, title: &str, section: &str) {
    let cx = canvas.width() as f32 / 2.0;
    // A long title or section line is set smaller rather than cut off at the edges.
    let room = canvas.width() as f32 - 40.0;
    canvas.text(title, cx, 62.0, Align::Centre, text::fitted(title, Style::new(TITLE, INK).bold(), room));
    let line = attribution(section);
    // A source too long even so (one's own case) is cut, with an ellipsis.
    let style = text::fitted(&line, Style::new(SMALL + 2.0, MUTED), room);
    canvas.text(&text::cut(&line, style, room), cx, 106.0, Align::Centre, style);
}

/// A case's `source` as the line under its figure's title: a section of the notes without
/// the leading "notes, " (the frame says "Notes:") nor a trailing "; hand calculation ..."
/// (the arithmetic is the case file's); any other source (a book, one's own calculation)
/// as it is, after "Source: ".
pub fn section(source: &str) -> String {
    let Some(s) = source.strip_prefix("notes, ") else { return format!("Source: {source}") };
    match s.find("; hand calculation") {
        Some(i) if i > 0 => s[..i].to_string(),
        _ => s.to_string(),
    }
}

/// The line under a title: "Notes: <section>", or a source that is not the notes as
/// [`section`] gives it ("Source: …").
pub fn attribution(section: &str) -> String {
    if section.starts_with("Source: ") { section.to_string() } else { format!("Notes: {section}") }
}

/// A note in muted text `size` pixels high, its baseline at `y`.
pub fn note(canvas: &mut Canvas, s: &str, (x, y): (f32, f32), align: Align, size: f32) {
    canvas.text(s, x, y, align, Style::new(size, MUTED));
}
