//! `chiaro view CASE.ron -o PAGE.html` (and `chiaro render SCENE.ron --method M --view
//! PAGE.html`): one self-contained HTML page that plays a trace step by step.
//!
//! The page holds the figure of the state after each step (the picture `chiaro draw CASE --step
//! N` writes, drawn by the same code, painted on a canvas), the step's sentence, and the whole
//! step list with the current step marked; first / back / play–pause / forward / last, a
//! speed, a scrubber, the keys ← → Home End and space, and `#step=N` in the address to open at
//! step N. It loads nothing: the pictures are PNG data URIs, the script and style are inline,
//! the font is the reader's own.
//!
//! Frames are kept small: a picture is stored once however many steps show it, and a picture
//! is stored as the rectangles where it differs from the one stored before it (a key frame,
//! whole, every [`KEY_EVERY`] pictures or where most of it changed), each an indexed PNG
//! where it has at most 256 colours. The painter's cyclic case, 171 steps of 1600 × 1000
//! pictures (its pair under test outlined at every test), is 2.2 MB so. Pictures are drawn and
//! encoded a batch at a time on every core; glyphs are rasterised once per thread
//! (`draw::text`). A trace of more than
//! [`MOST_DRAWN`] steps is drawn only at its milestones (a polygon finished, a paint, a swap or
//! split, an area decided, a row of cells, a span), thinned evenly if even those are too many,
//! and the page says so; every step stays in the list, showing the last picture drawn at or
//! before it.
//!
//! Rejected: one `<img>` per distinct picture, whole (the simplest page, but 19 MB for the
//! painter's cycle); a video (lossy, and not the PNG `draw` writes).
//!
//! A case whose family has no figure still plays its step list, and the page says there is no
//! figure.

use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};
use chiaro::corpus::cases::{painter::PainterCase, warnock::WarnockCase, zbuffer::ZBufferCase};
use chiaro::corpus::{Case, Expect, load_case_text, refusal};
use chiaro::trace::Recorder;
use chiaro::trace::{HalftoneStep, PainterStep, Sentence, ShadeStep, Step, WarnockStep, ZStep, sentences};

use crate::draw::frame;
use crate::figs;
use crate::output::{Format, Pending, Plan, Written};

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
    let mut plan = Plan::new(&[&args.case]);
    let out = plan.file("-o", &args.output, Format::HTML)?;
    let (case, text) = load_case_text(&args.case)?;
    let steps =
        case.trace().map_err(|e| refusal(&args.case, &case, &text, format!("the run failed: {e}")))?;
    let title = format!("{}: {}", case.algorithm(), file_stem(&args.case));
    let html = page(&title, case.source(), &steps, Some(&case))?;
    plan.commit(vec![out.bytes(html.as_bytes())?])?;
    println!("wrote {}", args.output.display());
    Ok(ExitCode::SUCCESS)
}

fn file_stem(path: &Path) -> String {
    path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default()
}

/// One stored picture: whole (a key frame), or the bands of rows where it differs from the
/// picture stored just before it, each a PNG of that rectangle of the new picture.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct Frame {
    /// Whether the picture is drawn whole (its one part covers the canvas).
    pub key: bool,
    /// The rectangles to paint, in order: (x, y, PNG).
    pub parts: Vec<(u32, u32, Vec<u8>)>,
}

/// The frames of a trace: each distinct picture once and, for every step, the frame that
/// shows the state after it.
#[derive(Debug, Default)]
pub struct Frames {
    /// The pictures' size.
    pub width: u32,
    /// Their height.
    pub height: u32,
    /// Distinct pictures, in the order first drawn.
    pub frames: Vec<Frame>,
    /// For step i, the index of its frame in `frames`.
    pub of_step: Vec<usize>,
    /// The steps that were drawn (all of them unless the trace is drawn at its milestones).
    pub drawn: Vec<usize>,
    /// Whether only milestones were drawn.
    pub milestones: bool,
}

/// A key frame at least every this many frames, so that showing any frame paints few parts.
const KEY_EVERY: usize = 24;

/// A 128-bit fingerprint of a picture: equal pictures are found without keeping them. Four
/// lanes of multiply–rotate over its 64-bit words, each lane twice with other constants, so
/// that the multiplications overlap (SipHash, twice, was a third of a frame's time on a
/// 1600 × 1000 picture; one chained lane still a tenth).
fn fingerprint(data: &[u8]) -> (u64, u64) {
    const K: [u64; 2] = [0x9e37_79b9_7f4a_7c15, 0xc2b2_ae3d_27d4_eb4f];
    let mut a =
        [0x243f_6a88_85a3_08d3u64, 0x1319_8a2e_0370_7344, 0xa409_3822_299f_31d0, 0x082e_fa98_ec4e_6c89];
    let mut b =
        [0x4528_21e6_38d0_1377u64, 0xbe54_66cf_34e9_0c6c, 0xc0ac_29b7_c97c_50dd, 0x3f84_d5b5_b547_0917];
    let mut blocks = data.chunks_exact(32);
    for block in &mut blocks {
        for lane in 0..4 {
            let w = u64::from_le_bytes(block[lane * 8..lane * 8 + 8].try_into().expect("8 bytes"));
            a[lane] = (a[lane] ^ w).wrapping_mul(K[0]).rotate_left(31);
            b[lane] = (b[lane] ^ w.rotate_left(17)).wrapping_mul(K[1]).rotate_left(27);
        }
    }
    for (k, &byte) in blocks.remainder().iter().enumerate() {
        a[k % 4] = (a[k % 4] ^ u64::from(byte)).wrapping_mul(K[0]);
        b[k % 4] = (b[k % 4] ^ u64::from(byte)).wrapping_mul(K[1]);
    }
    let fold = |lanes: [u64; 4], k: u64| {
        lanes.iter().fold(data.len() as u64, |h, &l| (h ^ l).wrapping_mul(k).rotate_left(29))
    };
    (fold(a, K[1]), fold(b, K[0]))
}

/// A rectangle of a picture: x, y, width, height.
type Rect = (u32, u32, u32, u32);

/// A picture drawn for a page: its pixels (RGBA), size and fingerprint.
struct Drawn {
    data: Vec<u8>,
    width: u32,
    height: u32,
    print: (u64, u64),
}

/// The threads that draw and encode frames: the machine's, at most 8. The page is the same
/// whatever the count (each picture is drawn and encoded alone; the order is kept).
fn threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get()).min(8)
}

/// `work(i)` for every `i` in `items`, on up to `threads` threads, the answers in order.
fn in_parallel<T: Sync, R: Send>(items: &[T], threads: usize, work: &(impl Fn(&T) -> R + Sync)) -> Vec<R> {
    if threads <= 1 || items.len() <= 1 {
        return items.iter().map(work).collect();
    }
    let per = items.len().div_ceil(threads);
    std::thread::scope(|scope| {
        let handles: Vec<_> = items
            .chunks(per)
            .map(|chunk| scope.spawn(move || chunk.iter().map(work).collect::<Vec<R>>()))
            .collect();
        handles.into_iter().flat_map(|h| h.join().expect("a frame thread panicked")).collect()
    })
}

/// Draws the frames of `steps` with `draw(i)` (the figure after step i), storing each
/// distinct picture once, as a change from the one stored before it where that is smaller.
/// Pictures are drawn, and their parts encoded, a batch at a time on every core.
pub fn frames(steps: &[Step], draw: impl Fn(usize) -> Result<crate::draw::Canvas> + Sync) -> Result<Frames> {
    frames_on(steps, draw, threads())
}

/// [`frames`] on `threads` threads.
pub fn frames_on(
    steps: &[Step],
    draw: impl Fn(usize) -> Result<crate::draw::Canvas> + Sync,
    threads: usize,
) -> Result<Frames> {
    let (drawn, milestones) = chosen_steps(steps);
    let mut f = Frames { drawn: drawn.clone(), milestones, ..Frames::default() };
    let mut seen: HashMap<(u64, u64), usize> = HashMap::new();
    let mut frame_at = Vec::with_capacity(drawn.len());
    let mut last: Option<Drawn> = None; // the last picture stored, from an earlier batch
    let paint = |i: &usize| -> Result<Drawn> {
        let canvas = draw(*i)?;
        let print = fingerprint(canvas.data());
        Ok(Drawn { width: canvas.width(), height: canvas.height(), print, data: canvas.into_data() })
    };
    // A batch of a few pictures per thread (a picture is 6 MB).
    for batch in drawn.chunks(4 * threads.max(1)) {
        let mut pictures = in_parallel(batch, threads, &paint).into_iter().collect::<Result<Vec<_>>>()?;
        // What to store of each new picture, decided in order against the last one stored.
        let mut jobs: Vec<(usize, Vec<Rect>)> = Vec::new(); // picture, rectangles
        let mut newest: Option<usize> = None; // the last stored of this batch
        for (k, p) in pictures.iter().enumerate() {
            if let Some(&stored) = seen.get(&p.print) {
                frame_at.push(stored);
                continue;
            }
            let prev = newest.map(|j| &pictures[j]).or(last.as_ref());
            let (w, h) = (p.width, p.height);
            let bands = match prev {
                Some(prev)
                    if !f.frames.len().is_multiple_of(KEY_EVERY) && (w, h) == (prev.width, prev.height) =>
                {
                    changed_bands(&prev.data, &p.data, w)
                }
                _ => Vec::new(),
            };
            let area: u64 = bands.iter().map(|&(_, _, bw, bh)| u64::from(bw) * u64::from(bh)).sum();
            let key = bands.is_empty() || area * 10 > u64::from(w) * u64::from(h) * 6;
            (f.width, f.height) = (w, h);
            seen.insert(p.print, f.frames.len());
            frame_at.push(f.frames.len());
            f.frames.push(Frame { key, parts: Vec::new() });
            jobs.push((k, if key { vec![(0, 0, w, h)] } else { bands }));
            newest = Some(k);
        }
        let encode = |(k, rects): &(usize, Vec<Rect>)| -> Result<Vec<(u32, u32, Vec<u8>)>> {
            let p = &pictures[*k];
            rects
                .iter()
                .map(|&(x, y, w, h)| Ok((x, y, compact_png(&p.data, p.width, (x, y, w, h))?)))
                .collect()
        };
        let encoded = in_parallel(&jobs, threads, &encode);
        let first = f.frames.len() - jobs.len();
        for (frame, parts) in f.frames[first..].iter_mut().zip(encoded) {
            frame.parts = parts?;
        }
        if let Some(j) = newest {
            last = Some(pictures.swap_remove(j));
        }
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

/// The rectangles (x, y, width, height) where `new` differs from `old` (RGBA, `width` pixels a
/// row): runs of changed rows (joined across gaps of a few rows), each cut across into the
/// runs of changed columns (joined across gaps narrower than [`COLUMN_GAP`]), so that a change
/// in the story and one in the picture beside it are stored as two small parts, not one wide.
fn changed_bands(old: &[u8], new: &[u8], width: u32) -> Vec<(u32, u32, u32, u32)> {
    const GAP: usize = 8;
    let stride = width as usize * 4;
    let rows: Vec<(&[u8], &[u8])> = old.chunks_exact(stride).zip(new.chunks_exact(stride)).collect();
    let mut runs: Vec<(usize, usize)> = Vec::new(); // first and last row, inclusive
    for (y, (a, b)) in rows.iter().enumerate() {
        if a == b {
            continue;
        }
        match runs.last_mut() {
            Some(run) if y <= run.1 + GAP => run.1 = y,
            _ => runs.push((y, y)),
        }
    }
    let mut out = Vec::new();
    let mut changed = vec![false; width as usize];
    for (y0, y1) in runs {
        changed.fill(false);
        for (a, b) in &rows[y0..=y1] {
            for (x, (p, q)) in a.chunks_exact(4).zip(b.chunks_exact(4)).enumerate() {
                changed[x] |= p != q;
            }
        }
        let mut x = 0;
        while x < changed.len() {
            if !changed[x] {
                x += 1;
                continue;
            }
            let x0 = x;
            let mut x1 = x;
            while x < changed.len() && x <= x1 + COLUMN_GAP {
                if changed[x] {
                    x1 = x;
                }
                x += 1;
            }
            out.push((x0 as u32, y0 as u32, (x1 - x0 + 1) as u32, (y1 - y0 + 1) as u32));
            x = x1 + 1;
        }
    }
    out
}

/// Changed columns this close are stored in one part (a part's PNG costs some 100 bytes).
const COLUMN_GAP: usize = 48;

/// The rectangle `(x, y, w, h)` of an RGBA picture `width` pixels wide as a small PNG of the
/// same pixels: indexed colour when it has at most 256 colours (flat fills and grey text),
/// else 8-bit RGB. (A figure's canvas is opaque, so its premultiplied pixels are the plain ones.)
pub fn compact_png(rgba: &[u8], width: u32, (x, y, w, h): (u32, u32, u32, u32)) -> Result<Vec<u8>> {
    let stride = width as usize * 4;
    // The rectangle's rows, each its pixels' RGBA (plain loops: an iterator of iterators was a
    // tenth of a page's time).
    let rows = rgba
        .chunks_exact(stride)
        .skip(y as usize)
        .take(h as usize)
        .map(|row| &row[x as usize * 4..(x + w) as usize * 4]);
    let mut index: HashMap<[u8; 3], u8> = HashMap::new();
    let mut palette: Vec<u8> = Vec::new();
    let mut indices = Vec::with_capacity((w * h) as usize);
    let mut run: Option<([u8; 3], u8)> = None; // the colour before: most pixels repeat it
    'rows: for row in rows.clone() {
        for p in row.chunks_exact(4) {
            let c = [p[0], p[1], p[2]];
            let k = match run {
                Some((rc, rk)) if rc == c => rk,
                _ => match index.get(&c) {
                    Some(&k) => k,
                    None if index.len() < 256 => {
                        let k = index.len() as u8;
                        index.insert(c, k);
                        palette.extend_from_slice(&c);
                        k
                    }
                    None => {
                        palette.clear();
                        break 'rows;
                    }
                },
            };
            run = Some((c, k));
            indices.push(k);
        }
    }
    let mut out = Vec::new();
    if palette.is_empty() {
        let mut rgb = Vec::with_capacity((w * h * 3) as usize);
        for row in rows {
            for p in row.chunks_exact(4) {
                rgb.extend_from_slice(&p[..3]);
            }
        }
        crate::output::write_png_for(&mut out, w, h, crate::output::PngPixels::Rgb, &rgb, true)
    } else {
        crate::output::write_png_for(
            &mut out,
            w,
            h,
            crate::output::PngPixels::Indexed(&palette),
            &indices,
            true,
        )
    }
    .context("cannot encode a frame")?;
    Ok(out)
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

/// The most steps a scene's page keeps (`render --view`); then one `Truncated` step.
pub const PAGE_CAP: usize = 100_000;

/// A trace written as RON.
const RON: Format = Format { name: "RON", extensions: &["ron"] };

/// The files of `render --trace FILE [--format F]` and `--view PAGE.html`, planned (checked,
/// their temporaries made) before the render like its other outputs.
pub struct RenderOutputs {
    trace: Option<Pending>,
    view: Option<Pending>,
}

/// Plans `--trace` (its extension must name `--format`'s form: .txt, .ron or .json) and `--view`.
pub fn plan_render_outputs(plan: &mut Plan, args: &crate::render::RenderArgs) -> Result<RenderOutputs> {
    let form = match args.format.unwrap_or_default() {
        crate::trace::Format::Text => Format::TEXT,
        crate::trace::Format::Ron => RON,
        crate::trace::Format::Json => Format::JSON,
    };
    let trace = args.trace.as_ref().map(|p| plan.file("--trace", p, form)).transpose()?;
    let view = args.view.as_ref().map(|p| plan.file("--view", p, Format::HTML)).transpose()?;
    Ok(RenderOutputs { trace, view })
}

/// Writes a scene's trace (`--trace`, streamed as it is made) and its step-through page
/// (`--view`) by rendering it again, traced. The page draws the z-buffer's, the painter's or
/// Warnock's figure of an unshaded render; any other plays the step list alone.
pub fn render_outputs(
    outputs: RenderOutputs,
    args: &crate::render::RenderArgs,
    scene: &chiaro::scene::Scene,
    options: &chiaro::hidden::zbuffer::Options,
    shading: Option<&chiaro::shade::Shading>,
    analysis: Option<&chiaro::hidden::auto::Analysis>,
) -> Result<Vec<Written>> {
    use crate::render::{Method, render_frame};
    let name = args.scene.display().to_string();
    let mut written = Vec::new();
    if let Some(mut out) = outputs.trace {
        let mut writer = crate::trace::Writer::new(args.format.unwrap_or_default(), &mut out, &name)?;
        render_frame(args.method, scene, options, shading, analysis, &mut writer)?;
        writer.finish()?;
        written.push(out.finish()?);
    }
    if let Some(out) = outputs.view {
        let mut recorder = Recorder::with_cap(PAGE_CAP);
        render_frame(args.method, scene, options, shading, analysis, &mut recorder)?;
        let steps = recorder.into_steps();
        let spec: chiaro::scene::SceneSpec = {
            // The file was read and validated by `Scene::load` just before.
            let text = chiaro::ron_io::read_text(&args.scene).map_err(anyhow::Error::msg)?;
            chiaro::corpus::parse_ron(&text, &args.scene)?
        };
        let source = format!("the scene {name}, rendered by {:?}", args.method).to_lowercase();
        fn expect<O>() -> Expect<O> {
            Expect { output: None, steps: Default::default(), error: None }
        }
        let case = match (args.method, shading) {
            (Method::Zbuffer, None) => Some(Case::ZBuffer(ZBufferCase {
                source: source.clone(),
                tolerance: Default::default(),
                cull_back_faces: options.cull_back_faces,
                scene: spec,
                expect: expect(),
            })),
            (Method::Painter, None) => Some(Case::Painter(PainterCase {
                source: source.clone(),
                tolerance: Default::default(),
                scene: spec,
                max_splits: None,
                expect: expect(),
            })),
            (Method::Warnock, None) => Some(Case::Warnock(WarnockCase {
                source: source.clone(),
                tolerance: Default::default(),
                scene: spec,
                expect: expect(),
            })),
            _ => None,
        };
        let html = page(&format!("Render: {}", file_stem(&args.scene)), &source, &steps, case.as_ref())?;
        written.push(out.bytes(html.as_bytes())?);
    }
    Ok(written)
}

/// Escapes text for HTML.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

const STYLE: &str = include_str!("view/page.css");
const SCRIPT: &str = include_str!("view/page.js");

fn html(title: &str, source: &str, told: &[Sentence], frames: &Frames, no_figure: Option<&str>) -> String {
    let png: usize = frames.frames.iter().flat_map(|f| &f.parts).map(|(_, _, p)| p.len() * 4 / 3 + 40).sum();
    let mut h = String::with_capacity(png + told.len() * 120);
    let _ = write!(
        h,
        "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>{t}: step by step</title>\n<style>{STYLE}</style>\n</head>\n<body>\n\
         <header><h1>{t}</h1><p class=\"source\">{s}</p></header>\n<main>\n<section class=\"stage\">\n",
        t = escape(title),
        s = escape(&frame::attribution(&frame::section(source)))
    );
    match no_figure {
        Some(why) => {
            let _ = writeln!(
                h,
                "<p id=\"nofigure\" class=\"nofigure\">No figure: {}. The steps play below.</p>",
                escape(why)
            );
        }
        None => {
            let _ = writeln!(
                h,
                "<canvas id=\"frame\" role=\"img\" aria-label=\"the figure after the current step\" width=\"{}\" height=\"{}\"></canvas>",
                frames.width, frames.height
            );
        }
    }
    let last = told.len().saturating_sub(1);
    let _ = write!(
        h,
        "<p id=\"sentence\" aria-live=\"polite\"></p>\n<div class=\"controls\">\n\
         <button id=\"first\" title=\"first step (Home)\" aria-label=\"first step\">|◀</button>\
         <button id=\"back\" title=\"back one step (←)\" aria-label=\"back\">◀</button>\
         <button id=\"play\" title=\"play or pause (space)\" aria-label=\"play\">▶ play</button>\
         <button id=\"forward\" title=\"forward one step (→)\" aria-label=\"forward\">▶</button>\
         <button id=\"last\" title=\"last step (End)\" aria-label=\"last step\">▶|</button>\n\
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
    // FRAMES[k] = [key (1 or 0), [x, y, PNG data URI], ...]: a key frame is painted whole, any
    // other over the frame before it.
    h.push_str("</ol>\n</main>\n<script>\nconst FRAMES = [");
    for (k, frame) in frames.frames.iter().enumerate() {
        if k > 0 {
            h.push(',');
        }
        let _ = write!(h, "\n[{}", u8::from(frame.key));
        for (x, y, png) in &frame.parts {
            let _ = write!(h, ",[{x},{y},\"data:image/png;base64,");
            base64(png, &mut h);
            h.push_str("\"]");
        }
        h.push(']');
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
