//! `chiaro view CASE.ron -o PAGE.html` (and `chiaro render SCENE.ron --method M --view
//! PAGE.html`): one self-contained HTML page that plays a trace step by step.
//!
//! The page holds the figure of the state after each step (the picture `chiaro draw CASE --step
//! N` writes, drawn by the same code), the step's sentence, and the whole step list with the
//! current step marked; first / back / play–pause / forward / last, a speed, a scrubber, the
//! keys ← → Home End and space, and `#step=N` in the address to open at step N. It loads
//! nothing: the frames are PNG data URIs, the script and style are inline, the font is the
//! reader's own.
//!
//! Frames are kept small: a frame is stored once however many steps show it (steps that change
//! nothing in the picture share the frame before them). A trace of more than [`MOST_DRAWN`]
//! steps is drawn only at its milestones (a polygon finished, a paint, a swap or split, an area
//! decided, a row of cells, a span), thinned evenly if even those are too many, and the page
//! says so; every step stays in the list, showing the last frame drawn at or before it.
//!
//! A case whose family has no figure still plays its step list, and the page says there is no
//! figure.

use std::collections::HashMap;
use std::fmt::Write as _;
use std::hash::{Hash, Hasher};
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Result, bail};
use chiaro::corpus::{Case, load_case};
use chiaro::trace::{HalftoneStep, PainterStep, Sentence, ShadeStep, Step, WarnockStep, ZStep, sentences};

use crate::figs;
use crate::output::write_bytes;

/// Arguments of `chiaro view`.
#[derive(clap::Args)]
pub struct ViewArgs {
    /// The case file.
    pub case: PathBuf,
    /// The page to write (HTML).
    #[arg(short, long)]
    pub output: PathBuf,
}

/// The most steps drawn one by one; a longer trace is drawn at its milestones.
pub const MOST_DRAWN: usize = 2000;

/// Writes the step-through page of a case.
pub fn run(args: ViewArgs) -> Result<ExitCode> {
    check_html(&args.output)?;
    let case = load_case(&args.case)?;
    let steps = case.trace().map_err(|e| anyhow::anyhow!("{}: the run failed: {e}", args.case.display()))?;
    let title = format!("{}: {}", case.algorithm(), file_stem(&args.case));
    let html = page(&title, case.source(), &steps, Some(&case))?;
    write_bytes(&args.output, html.as_bytes())?;
    println!("wrote {}", args.output.display());
    Ok(ExitCode::SUCCESS)
}

/// `PAGE.html` must end in .html (or .htm): a page written under another name would not open.
pub fn check_html(path: &std::path::Path) -> Result<()> {
    match path.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("html") || e.eq_ignore_ascii_case("htm") => Ok(()),
        _ => bail!("{}: a step-through page is written as .html", path.display()),
    }
}

fn file_stem(path: &std::path::Path) -> String {
    path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default()
}

/// The frames of a trace: the PNG of each distinct picture and, for every step, the frame
/// that shows the state after it.
#[derive(Debug, Default)]
pub struct Frames {
    /// Distinct pictures, PNG-encoded.
    pub png: Vec<Vec<u8>>,
    /// For step i, the index of its frame in `png`.
    pub of_step: Vec<usize>,
    /// The steps that were drawn (all of them unless the trace is drawn at its milestones).
    pub drawn: Vec<usize>,
    /// Whether only milestones were drawn.
    pub milestones: bool,
}

/// Draws the frames of `steps` with `draw(i)` (the figure after step i), storing each
/// distinct picture once.
pub fn frames(steps: &[Step], mut draw: impl FnMut(usize) -> Result<crate::draw::Canvas>) -> Result<Frames> {
    let (drawn, milestones) = chosen_steps(steps);
    let mut f = Frames { drawn: drawn.clone(), milestones, ..Frames::default() };
    let mut by_hash: HashMap<u64, Vec<usize>> = HashMap::new();
    let mut frame_at = Vec::with_capacity(drawn.len());
    let mut previous: Option<(u64, usize)> = None;
    for &i in &drawn {
        let canvas = draw(i)?;
        let mut h = std::collections::hash_map::DefaultHasher::new();
        canvas.data().hash(&mut h);
        let hash = h.finish();
        // The same picture as the step before (the common case): no encoding at all.
        if let Some((ph, pf)) = previous
            && ph == hash
        {
            frame_at.push(pf);
            continue;
        }
        let png = canvas.png()?;
        let same = by_hash.get(&hash).and_then(|ks| ks.iter().copied().find(|&k| f.png[k] == png));
        let k = match same {
            Some(k) => k,
            None => {
                f.png.push(png);
                by_hash.entry(hash).or_default().push(f.png.len() - 1);
                f.png.len() - 1
            }
        };
        previous = Some((hash, k));
        frame_at.push(k);
    }
    // Every step shows the frame of the last drawn step at or before it (step 0 is drawn).
    let mut next = 0;
    let mut current = 0;
    for i in 0..steps.len() {
        while next < drawn.len() && drawn[next] <= i {
            current = frame_at[next];
            next += 1;
        }
        f.of_step.push(current);
    }
    Ok(f)
}

/// The steps to draw: all of them, or step 0, the milestones and the last step (thinned
/// evenly to [`MOST_DRAWN`]) for a longer trace.
pub fn chosen_steps(steps: &[Step]) -> (Vec<usize>, bool) {
    let n = steps.len();
    if n <= MOST_DRAWN {
        return ((0..n).collect(), false);
    }
    let mut marks: Vec<usize> = (0..n).filter(|&i| is_milestone(steps, i)).collect();
    if marks.len() > MOST_DRAWN {
        let every = marks.len().div_ceil(MOST_DRAWN - 2);
        marks = marks.into_iter().step_by(every).collect();
    }
    let mut drawn = vec![0];
    drawn.extend(marks.into_iter().filter(|&i| i > 0 && i + 1 < n));
    drawn.push(n - 1);
    (drawn, true)
}

/// Whether the state after step `i` is one of the algorithm's milestones: the step itself
/// settles something, or the next one begins a new unit of work.
pub fn is_milestone(steps: &[Step], i: usize) -> bool {
    let settles = matches!(
        &steps[i],
        Step::Painter(
            PainterStep::Sorted { .. }
                | PainterStep::Paint { .. }
                | PainterStep::Swap { .. }
                | PainterStep::Split { .. }
        ) | Step::Warnock(WarnockStep::Decide { .. })
            | Step::BackFace(_)
            | Step::Light(chiaro::trace::LightStep::Sum { .. })
            | Step::Shade(ShadeStep::Span { .. } | ShadeStep::VertexNormal { .. } | ShadeStep::Flat { .. })
    );
    let Some(next) = steps.get(i + 1) else { return true };
    let begins = match next {
        Step::Z(ZStep::Polygon { .. } | ZStep::Culled { .. } | ZStep::EdgeOn { .. }) => true,
        Step::Motion(chiaro::trace::MotionStep::Frame { .. }) => true,
        Step::Halftone(HalftoneStep::Cell { y, .. }) => {
            !matches!(&steps[i], Step::Halftone(HalftoneStep::Cell { y: row, .. }) if row == y)
        }
        _ => false,
    };
    settles || begins
}

/// The whole page. `case` draws the frames (`None`, or a family without a figure: the page
/// plays the step list alone and says so).
pub fn page(title: &str, source: &str, steps: &[Step], case: Option<&Case>) -> Result<String> {
    let told = sentences(steps);
    let (frames, no_figure) = match case {
        _ if steps.is_empty() => (Frames::default(), Some("the trace is empty".to_string())),
        None => (Frames::default(), Some("this trace has no figure".to_string())),
        Some(case) => match frames(steps, |i| figs::draw_trace(case, steps, Some(i), None)) {
            Ok(f) => (f, None),
            Err(e) => (Frames::default(), Some(format!("there is no figure for this case ({e:#})"))),
        },
    };
    Ok(html(title, source, &told, &frames, no_figure.as_deref()))
}

/// Escapes text for HTML.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

const STYLE: &str = include_str!("view/page.css");
const SCRIPT: &str = include_str!("view/page.js");

fn html(title: &str, source: &str, told: &[Sentence], frames: &Frames, no_figure: Option<&str>) -> String {
    let mut h = String::with_capacity(
        frames.png.iter().map(|p| p.len() * 4 / 3 + 40).sum::<usize>() + told.len() * 120,
    );
    let _ = write!(
        h,
        "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>{t}: step by step</title>\n<style>{STYLE}</style>\n</head>\n<body>\n\
         <header><h1>{t}</h1><p class=\"source\">{s}</p></header>\n<main>\n<section class=\"stage\">\n",
        t = escape(title),
        s = escape(source)
    );
    match no_figure {
        Some(why) => {
            let _ = writeln!(
                h,
                "<p id=\"nofigure\" class=\"nofigure\">No figure: {}. The steps play below.</p>",
                escape(why)
            );
        }
        None => h.push_str(
            "<img id=\"frame\" alt=\"the figure after the current step\" width=\"1600\" height=\"1000\">\n",
        ),
    }
    let last = told.len().saturating_sub(1);
    let _ = write!(
        h,
        "<p id=\"sentence\" aria-live=\"polite\"></p>\n<div class=\"controls\">\n\
         <button id=\"first\" title=\"first step (Home)\" aria-label=\"first step\">⏮</button>\
         <button id=\"back\" title=\"back one step (←)\" aria-label=\"back\">◀</button>\
         <button id=\"play\" title=\"play or pause (space)\" aria-label=\"play\">▶ play</button>\
         <button id=\"forward\" title=\"forward one step (→)\" aria-label=\"forward\">▶</button>\
         <button id=\"last\" title=\"last step (End)\" aria-label=\"last step\">⏭</button>\n\
         <label>speed <select id=\"speed\"><option value=\"1\">1 step/s</option><option value=\"2\" selected>2 steps/s</option>\
         <option value=\"5\">5 steps/s</option><option value=\"10\">10 steps/s</option><option value=\"30\">30 steps/s</option></select></label>\n\
         <span id=\"counter\"></span>\n</div>\n\
         <input id=\"scrub\" type=\"range\" min=\"0\" max=\"{last}\" value=\"0\" aria-label=\"step\">\n"
    );
    if frames.milestones {
        let _ = writeln!(
            h,
            "<p class=\"note\">This trace has {} steps: its figure is drawn at the algorithm's milestones ({} pictures: a polygon finished, a paint, an area decided, a row of cells), and a step between them shows the last milestone before it.</p>",
            told.len(),
            frames.drawn.len()
        );
    }
    h.push_str("<p class=\"keys\">Keys: ← → step, Home / End first / last, space play or pause. Link to a step with #step=N.</p>\n</section>\n");
    h.push_str("<ol id=\"steps\" start=\"0\">\n");
    for (i, s) in told.iter().enumerate() {
        let _ = writeln!(h, "<li id=\"s{i}\" class=\"d{}\">{}</li>", s.depth.min(6), escape(&s.text));
    }
    h.push_str("</ol>\n</main>\n<script>\nconst FRAMES = [");
    for (k, png) in frames.png.iter().enumerate() {
        if k > 0 {
            h.push(',');
        }
        h.push_str("\n\"data:image/png;base64,");
        base64(png, &mut h);
        h.push('"');
    }
    let of_step: Vec<String> = frames.of_step.iter().map(usize::to_string).collect();
    let _ = write!(h, "];\nconst FRAME_OF = [{}];\n{SCRIPT}</script>\n</body>\n</html>\n", of_step.join(","));
    h
}

/// Standard base64 (RFC 4648, with padding), appended to `out`.
fn base64(bytes: &[u8], out: &mut String) {
    const ABC: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for chunk in bytes.chunks(3) {
        let b = [chunk[0], *chunk.get(1).unwrap_or(&0), *chunk.get(2).unwrap_or(&0)];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for (k, shift) in [18, 12, 6, 0].into_iter().enumerate() {
            if k <= chunk.len() {
                out.push(ABC[(n >> shift & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
}

#[cfg(test)]
mod tests;
