//! Halftoning figures (notes, "Halftone Shading"): the table of pixel patterns for every level
//! of a cell size, drawn from a `Halftone` case's trace, and a grey ramp through every bilevel
//! method side by side.
//!
//! The pattern table is the notes' figure "2×2 (3×3) pixel patterns for creating five (ten)
//! intensity levels": one pattern per level, its pixels as pixel-exact cells, black where the
//! pixel is on (the dots of the notes' and Hearn & Baker's figures), each labelled with its
//! level and the notes' interval ("0.8 ≤ I < 0.9"). Under each pattern, a flat area tiled with
//! it (what the eye averages), and beside the table the order matrix D + 1 (the level at which
//! each pixel turns on). The levels the case's cells chose (its `Cell` steps up to `--step`)
//! are framed, and the case's output so far is drawn beside. A level whose tiled area has a
//! stripe that another pattern of its count would avoid (`halftone::stripes`) gets a dashed
//! frame and a note: the 3×3 level 4 of the classic order.
//!
//! A dither or error-diffusion case has no pattern table: its figure is the case's pixels,
//! the input intensities and the output with each pixel's threshold (Bayer) or value with the
//! error received (Floyd–Steinberg), the pixel of the last shown step framed.
//!
//! The ramp figure shows images as a screen shows them: on is lit (white), off is black.

use anyhow::{Result, bail};
use chiaro::corpus::cases::halftone::HalftoneCase;
use chiaro::shade::dither::BayerSize;
use chiaro::shade::halftone::{self, CellSize, LineFamily, stripe_avoidable, stripes};
use chiaro::shade::quality::accuracy;
use chiaro::shade::{BilevelImage, BilevelMethod, GreyImage, Layout, test_images};
use chiaro::trace::{HalftoneStep, NoTrace, Step};

use crate::draw::cells::{Cell, Grid};
use crate::draw::frame::{self, LABEL, SMALL, TOP};
use crate::draw::legend::{self, Entry, Swatch};
use crate::draw::palette::{ACCENT, INK, MUTED, RULE, Rgb, WHITE};
use crate::draw::text::Style;
use crate::draw::{Align, Canvas};

/// The colour of a pixel that is on, in the pattern tables (the notes' dots).
pub const ON: Rgb = Rgb(0, 0, 0);
/// The colour of a pixel that is off, in the pattern tables.
pub const OFF: Rgb = WHITE;

/// The notes' interval of `level`: "0.8 ≤ I < 0.9", the top one closed, "0.9 ≤ I ≤ 1.0".
pub fn interval(cell: CellSize, level: usize) -> String {
    let l = cell.levels();
    let lo = level as f64 / l as f64;
    if level + 1 >= l {
        format!("{lo:.1} ≤ I ≤ 1.0")
    } else {
        format!("{lo:.1} ≤ I < {:.1}", (level + 1) as f64 / l as f64)
    }
}

/// Where the parts of a pattern table go.
#[derive(Debug, Clone)]
pub struct TableLayout {
    /// One grid per level, its cells the pattern's pixels.
    pub patterns: Vec<Grid>,
    /// One tiled flat area per level, under its pattern.
    pub swatches: Vec<Grid>,
    /// The order matrix D + 1.
    pub order: Grid,
    /// The left edge and width of the panel right of the table.
    pub panel: (f32, f32),
}

/// How many tiles of the pattern a flat-area swatch shows per side.
fn tiles(cell: CellSize) -> usize {
    match cell {
        CellSize::Two => 8,
        CellSize::Three => 5,
    }
}

/// The layout of the table of `cell`: five patterns a row (one row for 2×2, two for 3×3).
pub fn table_layout(cell: CellSize) -> TableLayout {
    let n = cell.n();
    let (px, swatch_px, top) = match cell {
        CellSize::Two => (90u32, 12u32, TOP + 110.0),
        CellSize::Three => (40, 8, TOP + 46.0),
    };
    let per_row = 5;
    let rows = cell.levels().div_ceil(per_row);
    let (left, pitch) = (40.0f32, 232.0f32);
    let block = (n as u32 * px) as f32 + 84.0 + (tiles(cell) * n) as f32 * swatch_px as f32 + 24.0;
    let mut patterns = Vec::new();
    let mut swatches = Vec::new();
    for k in 0..cell.levels() {
        let (col, row) = (k % per_row, k / per_row);
        let cx = left + pitch * (col as f32 + 0.5);
        let y = top + row as f32 * block;
        let side = n as u32 * px;
        patterns.push(Grid { x: (cx - side as f32 / 2.0) as i32, y: y as i32, cell: px, cols: n, rows: n });
        let sw = (tiles(cell) * n) as u32 * swatch_px;
        swatches.push(Grid {
            x: (cx - sw as f32 / 2.0) as i32,
            y: (y + side as f32 + 84.0) as i32,
            cell: swatch_px,
            cols: tiles(cell) * n,
            rows: tiles(cell) * n,
        });
    }
    let _ = rows;
    let panel_left = left + pitch * per_row as f32 + 30.0;
    let panel_w = 1600.0 - panel_left - 30.0;
    let ocell = 64u32;
    let order = Grid {
        x: (panel_left + (panel_w - (n as u32 * ocell) as f32) / 2.0) as i32,
        y: (top + 40.0) as i32,
        cell: ocell,
        cols: n,
        rows: n,
    };
    TableLayout { patterns, swatches, order, panel: (panel_left, panel_w) }
}

/// The output so far of a patterns trace: each `Cell` step's pattern painted at its corner.
pub fn output_of(steps: &[Step]) -> BilevelImage {
    let cells: Vec<(usize, usize, &Vec<String>)> = steps
        .iter()
        .filter_map(|s| match s {
            Step::Halftone(HalftoneStep::Cell { x, y, pattern, .. }) => Some((*x, *y, pattern)),
            _ => None,
        })
        .collect();
    let w = cells.iter().map(|(x, _, p)| x + p.first().map_or(0, |r| r.chars().count())).max().unwrap_or(0);
    let h = cells.iter().map(|(_, y, p)| y + p.len()).max().unwrap_or(0);
    let mut out = BilevelImage::off(w, h);
    for (x, y, pattern) in cells {
        for (r, row) in pattern.iter().enumerate() {
            for (c, ch) in row.chars().enumerate() {
                if ch == '#' {
                    out.set(x + c, y + r, true);
                }
            }
        }
    }
    out
}

/// A frame `pad` pixels outside a grid, solid or dashed.
fn outline(c: &mut Canvas, g: &Grid, pad: f32, colour: Rgb, width: f32, dash: Option<f32>) {
    let (x0, y0) = (g.x as f32 - pad, g.y as f32 - pad);
    let (x1, y1) = (g.x as f32 + g.width() as f32 + pad, g.y as f32 + g.height() as f32 + pad);
    c.stroke_polygon(&[(x0, y0), (x1, y0), (x1, y1), (x0, y1)], colour, width, dash);
}

/// A line of a family, in words.
fn line_name(family: LineFamily) -> &'static str {
    match family {
        LineFamily::Rows => "row",
        LineFamily::Columns => "column",
        LineFamily::Diagonals | LineFamily::AntiDiagonals => "diagonal",
    }
}

/// The section of the notes a table illustrates.
fn table_section(cell: CellSize) -> &'static str {
    match cell {
        CellSize::Two => {
            "Halftone Shading (2×2 pixel patterns for creating five intensity levels; Hearn & Baker's D₂)"
        }
        CellSize::Three => {
            "Halftone Shading (3×3 pixel patterns for creating ten intensity levels; Hearn & Baker's D₃)"
        }
    }
}

/// Draws a halftone case: the pattern table for the notes' patterns, the pixels otherwise.
pub fn draw(c: &mut Canvas, case: &HalftoneCase, steps: &[Step], step: Option<usize>) -> Result<()> {
    match case.method {
        BilevelMethod::Patterns2x2 => pattern_table(c, CellSize::Two, steps, step),
        BilevelMethod::Patterns3x3 => pattern_table(c, CellSize::Three, steps, step),
        BilevelMethod::Bayer2 => pixels(c, case, Some(BayerSize::Two), steps, step),
        BilevelMethod::Bayer4 => pixels(c, case, Some(BayerSize::Four), steps, step),
        BilevelMethod::Bayer8 => pixels(c, case, Some(BayerSize::Eight), steps, step),
        BilevelMethod::FloydSteinberg => pixels(c, case, None, steps, step),
    }
}

/// The table of patterns for every level of `cell`, the levels `steps` chose framed.
pub fn pattern_table(c: &mut Canvas, cell: CellSize, steps: &[Step], step: Option<usize>) -> Result<()> {
    let n = cell.n();
    let mut chosen = vec![false; cell.levels()];
    for s in steps {
        if let Step::Halftone(HalftoneStep::Cell { level, .. }) = s
            && let Some(c) = chosen.get_mut(*level)
        {
            *c = true;
        }
    }
    // When the case chooses every level (the tables), frames on all of them would say nothing.
    let every = chosen.iter().all(|&c| c);
    let frame_chosen = chosen.iter().any(|&c| c) && !every;
    let levels = if n == 2 { "five" } else { "ten" };
    let mut title = format!("{n}×{n} pixel patterns for creating {levels} intensity levels");
    if step.is_some() {
        title.push_str(", step by step");
    }
    frame::title(c, &title, table_section(cell));
    let layout = table_layout(cell);
    let mut flagged = Vec::new();
    let mut unavoidable = Vec::new();
    for k in 0..cell.levels() {
        let g = layout.patterns[k];
        g.draw(c, Some(RULE), |i, j| Cell {
            fill: if halftone::is_on(cell, k, i, j) { ON } else { OFF },
            label: None,
            marked: false,
        });
        outline(c, &g, 0.5, INK, 1.0, None);
        if chosen.get(k) == Some(&true) && frame_chosen {
            outline(c, &g, 7.0, ACCENT, 4.0, None);
        }
        let cx = g.x as f32 + g.width() as f32 / 2.0;
        let below = g.y as f32 + g.height() as f32;
        c.text(&format!("level {k}"), cx, below + 34.0, Align::Centre, Style::new(LABEL - 2.0, INK).bold());
        c.text(&interval(cell, k), cx, below + 64.0, Align::Centre, Style::new(SMALL - 2.0, INK));
        let sw = layout.swatches[k];
        sw.draw(c, None, |i, j| Cell {
            fill: if halftone::is_on(cell, k, i % n, j % n) { ON } else { OFF },
            label: None,
            marked: false,
        });
        outline(c, &sw, 0.5, RULE, 1.0, None);
        if !stripes(cell, k).is_empty() && !stripe_avoidable(cell, k) {
            unavoidable.push(k);
        }
        if !stripes(cell, k).is_empty() && stripe_avoidable(cell, k) {
            flagged.push(k);
            outline(c, &sw, 6.0, ACCENT, 3.0, Some(8.0));
        }
    }
    // The panel: the order matrix, then the case's output so far.
    let (pl, pw) = layout.panel;
    let pcx = pl + pw / 2.0;
    let o = layout.order;
    c.text("turns on at level", pcx, o.y as f32 - 16.0, Align::Centre, Style::new(SMALL, INK));
    o.draw(c, Some(INK), |i, j| Cell {
        fill: WHITE,
        label: Some(cell.order(i, j).to_string()),
        marked: false,
    });
    let d = if n == 2 { "D₂ + 1" } else { "D₃ + 1" };
    let below = o.y as f32 + o.height() as f32;
    c.text(&format!("{d} (Hearn & Baker)"), pcx, below + 34.0, Align::Centre, Style::new(SMALL, INK));
    c.text("level k: pixels ≤ k on", pcx, below + 64.0, Align::Centre, Style::new(SMALL - 2.0, MUTED));
    let out = output_of(steps);
    let mut y = below + 100.0;
    if out.width() > 0 && out.height() > 0 {
        let avail = pw - 20.0;
        let px =
            ((avail / out.width() as f32).min(160.0 / out.height() as f32).min(24.0).floor() as u32).max(1);
        let g = Grid {
            x: (pcx - (out.width() as u32 * px) as f32 / 2.0) as i32,
            y: (y + 30.0) as i32,
            cell: px,
            cols: out.width(),
            rows: out.height(),
        };
        c.text("this case's output", pcx, g.y as f32 - 14.0, Align::Centre, Style::new(SMALL, INK));
        g.draw(c, None, |i, j| Cell {
            fill: if out.get(i, j) { ON } else { OFF },
            label: None,
            marked: false,
        });
        outline(c, &g, 0.5, RULE, 1.0, None);
        y = g.y as f32 + g.height() as f32 + 20.0;
        if every {
            c.text(
                "its cells choose every level",
                pcx,
                y + 16.0,
                Align::Centre,
                Style::new(SMALL - 4.0, MUTED),
            );
            y += 30.0;
        }
    }
    // The key, in the panel, and the note on stripes under the table.
    let mut entries = vec![Entry::new(ON, Swatch::Square, "pixel on")];
    if frame_chosen {
        entries.push(Entry::new(ACCENT, Swatch::Square, "chosen by the case"));
    }
    if !flagged.is_empty() {
        entries.push(Entry::new(ACCENT, Swatch::Dashed, "tiles with a stripe"));
    }
    let (lw, _) = legend::measure(&entries, SMALL - 4.0);
    legend::draw(c, &entries, pcx - lw / 2.0, y + 10.0, SMALL - 4.0);
    let last = layout.swatches.last().expect("a level at least");
    c.text(
        "Under each pattern: a flat area of its level, the pattern tiled, as the eye averages it from a distance.",
        40.0,
        last.y as f32 + last.height() as f32 + 48.0,
        Align::Left,
        Style::new(SMALL - 4.0, MUTED),
    );
    for (row, k) in unavoidable.iter().enumerate() {
        let note = format!(
            "Level {k} ({}): a whole {} of the tiled area is on beside an empty one; every {k}-pixel pattern of the cell has a stripe: unavoidable.",
            interval(cell, *k),
            line_name(stripes(cell, *k)[0].family)
        );
        let y = last.y as f32 + last.height() as f32 + 84.0 + 30.0 * row as f32;
        c.text(&note, 40.0, y, Align::Left, Style::new(SMALL - 4.0, MUTED));
    }
    for (row, k) in flagged.iter().enumerate() {
        let line = line_name(stripes(cell, *k)[0].family);
        let note = format!(
            "Level {k} ({}): a whole {line} of the tiled area is on beside an empty one, a faint stripe that other {k}-pixel patterns avoid.",
            interval(cell, *k)
        );
        let y = 975.0 - 30.0 * (flagged.len() - 1 - row) as f32;
        c.text(&note, 40.0, y, Align::Left, Style::new(SMALL - 4.0, ACCENT));
    }
    Ok(())
}

/// A dither or error-diffusion case, pixel by pixel: the input and the output with the step's
/// numbers; `bayer` is the matrix for ordered dither, `None` for Floyd–Steinberg.
fn pixels(
    c: &mut Canvas,
    case: &HalftoneCase,
    bayer: Option<BayerSize>,
    steps: &[Step],
    step: Option<usize>,
) -> Result<()> {
    let (w, h) = (case.image.width, case.image.height);
    if w == 0 || h == 0 {
        bail!("the case's image is empty: there is nothing to draw");
    }
    let (input, output) = pixel_grids(w, h);
    let (top, cell) = (input.y, input.cell);
    // Three decimals where a cell is wide enough for them.
    let wide = cell >= 100;
    let mut shown: Vec<Option<(bool, String)>> = vec![None; w * h];
    let mut last = None;
    // The shares handed out by the last quantised pixel: (to x, to y, sixteenths, amount, inside).
    let mut shares: Vec<(i64, i64, u8, f64, bool)> = Vec::new();
    for s in steps {
        let Step::Halftone(hs) = s else { continue };
        match hs {
            HalftoneStep::Threshold { x, y, entry, on, .. } if *x < w && *y < h => {
                shown[y * w + x] = Some((*on, entry.to_string()));
                last = Some((*x, *y));
            }
            HalftoneStep::Quantise { x, y, value, on, .. } if *x < w && *y < h => {
                shown[y * w + x] =
                    Some((*on, if wide { format!("{value:.3}") } else { format!("{value:.2}") }));
                last = Some((*x, *y));
                shares.clear();
            }
            HalftoneStep::Share { to_x, to_y, sixteenths, amount, inside } => {
                shares.push((*to_x, *to_y, *sixteenths, *amount, *inside));
            }
            _ => {}
        }
    }
    let (what, section) = match bayer {
        Some(b) => {
            let n = b.n();
            (
                format!("Ordered dither with Bayer's {n}×{n} matrix"),
                "Halftone Shading (compared with ordered dither)",
            )
        }
        None => (
            "Floyd–Steinberg error diffusion".to_string(),
            "Halftone Shading (compared with error diffusion)",
        ),
    };
    let title = match step {
        Some(_) => format!("{what}, step by step"),
        None => what,
    };
    frame::title(c, &title, section);
    let labels = cell >= 50;
    let pixels = &case.image.pixels;
    input.draw(c, Some(RULE), |i, j| {
        let v = pixels.get(j * w + i).copied().unwrap_or(0.0);
        let fill = Rgb::grey(v);
        let label = if wide { format!("{v:.3}") } else { format!("{v:.2}") };
        Cell { fill, label: labels.then_some(label), marked: false }
    });
    output.draw(c, Some(RULE), |i, j| match &shown[j * w + i] {
        Some((on, label)) => Cell {
            fill: if *on { WHITE } else { Rgb(0, 0, 0) },
            label: labels.then(|| label.clone()),
            marked: last == Some((i, j)),
        },
        None => Cell { fill: Rgb(235, 235, 235), label: None, marked: false },
    });
    input.caption(c, "input intensity I", LABEL);
    let out_caption = if bayer.is_some() {
        "output: on (white) where I > (D + ½)/n²; label: the entry D"
    } else {
        "output: on (white) where I + error ≥ ½; label I + error"
    };
    output.caption(c, out_caption, SMALL);
    // The error the last pixel handed on: an arrow to each neighbour inside, labelled.
    let mut lost_text = None;
    if let Some((lx, ly)) = last {
        let from = output.centre(lx, ly);
        let mut lost = Vec::new();
        for &(tx, ty, sixteenths, amount, inside) in &shares {
            if !inside {
                lost.push(format!("{sixteenths}/16: {}", signed(amount)));
                continue;
            }
            let to = output.centre(tx as usize, ty as usize);
            let (dx, dy) = (to.0 - from.0, to.1 - from.1);
            let a = (from.0 + dx * 0.42, from.1 + dy * 0.42);
            let b = (from.0 + dx * 0.8, from.1 + dy * 0.8);
            c.arrow(a, b, ACCENT, 4.0, 16.0);
            let style = Style::new(SMALL - 4.0, ACCENT);
            c.text(&format!("{sixteenths}/16"), to.0 + 6.0, to.1 + 16.0, Align::Centre, style);
            c.text(&signed(amount), to.0 + 6.0, to.1 + 42.0, Align::Centre, style);
        }
        lost_text = (!lost.is_empty()).then(|| format!("error off the image (lost): {}", lost.join(", ")));
    }
    let mut entries =
        vec![Entry::new(WHITE, Swatch::Square, "on (lit)"), Entry::new(Rgb(0, 0, 0), Swatch::Square, "off")];
    if shown.iter().any(Option::is_none) {
        entries.push(Entry::new(Rgb(235, 235, 235), Swatch::Square, "not reached yet"));
    }
    entries.push(Entry::new(ACCENT, Swatch::Square, "the pixel of the last step shown"));
    if !shares.is_empty() {
        entries.push(Entry::new(ACCENT, Swatch::Line, "its error handed to a neighbour"));
    }
    let (lw, _) = legend::measure(&entries, SMALL - 2.0);
    let key_y = top as f32 + input.height() as f32 + 80.0;
    let (_, lh) = legend::draw(c, &entries, (1600.0 - lw) / 2.0, key_y, SMALL - 2.0);
    if let Some(t) = lost_text {
        c.text(&t, 800.0, key_y + lh + 40.0, Align::Centre, Style::new(SMALL - 4.0, MUTED));
    }
    Ok(())
}

/// A number with its sign, a true minus for negatives: "+0.123", "−0.094".
fn signed(v: f64) -> String {
    format!("{v:+.3}").replace('-', "−")
}

/// The input's and the output's grids of a `w` × `h` dither case, side by side.
pub fn pixel_grids(w: usize, h: usize) -> (Grid, Grid) {
    let gap = 120.0f32;
    let cell = ((700.0 / w.max(1) as f32).min(480.0 / h.max(1) as f32).min(130.0).floor() as u32).max(6);
    let total = 2.0 * (cell * w as u32) as f32 + gap;
    let left = (1600.0 - total) / 2.0;
    let top = (TOP + 90.0) as i32;
    let input = Grid { x: left as i32, y: top, cell, cols: w, rows: h };
    let output = Grid { x: (left + (cell * w as u32) as f32 + gap) as i32, y: top, cell, cols: w, rows: h };
    (input, output)
}

/// The ramp's input: 96 × 6 pixels, so that every method's output fits 1152 screen pixels
/// with a whole number of screen pixels per output pixel (12, 6 or 4).
pub const RAMP: (usize, usize) = (96, 6);
/// The width of every strip of the ramp figure on screen.
pub const STRIP_W: u32 = 1152;
/// The left edge of the strips.
pub const STRIP_X: i32 = 300;

/// The method's name in the ramp figure.
pub fn method_label(m: BilevelMethod) -> &'static str {
    match m {
        BilevelMethod::Patterns2x2 => "2×2 patterns",
        BilevelMethod::Patterns3x3 => "3×3 patterns",
        BilevelMethod::Bayer2 => "Bayer 2×2",
        BilevelMethod::Bayer4 => "Bayer 4×4",
        BilevelMethod::Bayer8 => "Bayer 8×8",
        BilevelMethod::FloydSteinberg => "Floyd–Steinberg",
    }
}

/// One strip of the ramp figure: the method (`None` for the grey input), where it is drawn and
/// the method's output.
pub type Strip = (Option<BilevelMethod>, Grid, Option<BilevelImage>);

/// The strips of the ramp figure: the grey input first, then one per method, each with its
/// output image (`None` for the input) and the grid it is drawn on.
pub fn ramp_strips() -> (GreyImage, Vec<Strip>) {
    let (w, h) = RAMP;
    let grey = test_images::ramp(w, h);
    let pitch = 98;
    let top = (TOP + 36.0) as i32;
    let mut strips = Vec::new();
    let px = STRIP_W / w as u32;
    strips.push((None, Grid { x: STRIP_X, y: top, cell: px, cols: w, rows: h }, None));
    for (k, m) in BilevelMethod::ALL.into_iter().enumerate() {
        let out = m.apply(&grey, Layout::Grow, &mut NoTrace);
        let px = STRIP_W / out.width() as u32;
        let grid = Grid {
            x: STRIP_X,
            y: top + pitch * (k as i32 + 1),
            cell: px,
            cols: out.width(),
            rows: out.height(),
        };
        strips.push((Some(m), grid, Some(out)));
    }
    (grey, strips)
}

/// The grey ramp halftoned by every method, side by side.
pub fn ramp(c: &mut Canvas) {
    let (grey, strips) = ramp_strips();
    let label = Style::new(LABEL - 2.0, INK);
    let small = Style::new(SMALL - 4.0, MUTED);
    let right = STRIP_X as f32 + STRIP_W as f32 + 16.0;
    c.text("blurred error", right + 34.0, TOP + 24.0, Align::Centre, Style::new(SMALL - 4.0, MUTED));
    for (method, grid, out) in &strips {
        let mid = grid.y as f32 + grid.height() as f32 / 2.0;
        match (method, out) {
            (Some(m), Some(out)) => {
                grid.draw(c, None, |i, j| Cell {
                    fill: if out.get(i, j) { WHITE } else { Rgb(0, 0, 0) },
                    label: None,
                    marked: false,
                });
                c.text_mid(method_label(*m), STRIP_X as f32 - 20.0, mid - 12.0, Align::Right, label);
                let size = format!("{}×{} px", out.width(), out.height());
                c.text_mid(&size, STRIP_X as f32 - 20.0, mid + 18.0, Align::Right, small);
                let a = accuracy(&grey, out, m.cell(), crate::halftone::SIGMA);
                c.text_mid(
                    &format!("{:.3}", a.perceptual_error),
                    right,
                    mid,
                    Align::Left,
                    Style::new(SMALL - 2.0, INK),
                );
            }
            _ => {
                grid.draw(c, None, |i, j| Cell {
                    fill: Rgb::grey(grey.get(i, j)),
                    label: None,
                    marked: false,
                });
                c.text_mid("input: grey ramp", STRIP_X as f32 - 20.0, mid - 12.0, Align::Right, label);
                let size = format!("{}×{} px", grey.width(), grey.height());
                c.text_mid(&size, STRIP_X as f32 - 20.0, mid + 18.0, Align::Right, small);
            }
        }
        outline(c, grid, 0.5, RULE, 1.0, None);
    }
    // The intensity axis under the strips.
    let (_, last, _) = strips.last().expect("strips");
    let axis_y = last.y as f32 + last.height() as f32 + 14.0;
    c.line((STRIP_X as f32, axis_y), (STRIP_X as f32 + STRIP_W as f32, axis_y), INK, 1.5);
    for t in 0..=10 {
        let x = STRIP_X as f32 + STRIP_W as f32 * t as f32 / 10.0;
        c.line((x, axis_y), (x, axis_y + 10.0), INK, 1.5);
        if t % 2 == 0 {
            c.text(
                &format!("{:.1}", t as f64 / 10.0),
                x,
                axis_y + 36.0,
                Align::Centre,
                Style::new(SMALL - 2.0, INK),
            );
        }
    }
    c.text(
        "input intensity I",
        STRIP_X as f32 + STRIP_W as f32 / 2.0,
        axis_y + 72.0,
        Align::Centre,
        Style::new(SMALL - 2.0, INK),
    );
    let note = Style::new(SMALL - 5.0, MUTED);
    c.text(
        "Shown as a screen shows them: on = lit (white), off = black. The patterns grow the image 2× or 3×; every strip is drawn at the same width.",
        800.0,
        952.0,
        Align::Centre,
        note,
    );
    c.text(
        &format!(
            "Blurred error: the RMS of blur(output) − blur(input), a Gaussian of σ = {} output pixels modelling the eye's average from a distance.",
            crate::halftone::SIGMA
        ),
        800.0,
        982.0,
        Align::Centre,
        note,
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figs::draw_case;
    use chiaro::corpus::{Case, load_case};

    fn case(name: &str) -> Case {
        load_case(&crate::replay::corpus_root().join("halftone").join(name)).expect("the case loads")
    }

    /// The patterns written by hand from Hearn & Baker's D3 + 1 = [[8,3,7],[5,1,2],[4,9,6]].
    const HAND_3X3: [[&str; 3]; 10] = [
        ["...", "...", "..."],
        ["...", ".#.", "..."],
        ["...", ".##", "..."],
        [".#.", ".##", "..."],
        [".#.", ".##", "#.."],
        [".#.", "###", "#.."],
        [".#.", "###", "#.#"],
        [".##", "###", "#.#"],
        ["###", "###", "#.#"],
        ["###", "###", "###"],
    ];
    /// And from D2 + 1 = [[4, 2], [1, 3]].
    const HAND_2X2: [[&str; 2]; 5] = [["..", ".."], ["..", "#."], [".#", "#."], [".#", "##"], ["##", "##"]];

    fn inside(g: &Grid, i: usize, j: usize) -> (u32, u32) {
        let (x, y, s) = g.rect(i, j);
        (x as u32 + s / 2, y as u32 + s / 2)
    }

    #[test]
    fn each_pattern_cell_is_black_exactly_where_the_hand_written_pattern_is_on() {
        for (file, cell) in [
            ("patterns/three-by-three-table.ron", CellSize::Three),
            ("patterns/two-by-two-table.ron", CellSize::Two),
        ] {
            let c = draw_case(&case(file), None).unwrap();
            let layout = table_layout(cell);
            for k in 0..cell.levels() {
                let rows: Vec<&str> = match cell {
                    CellSize::Three => HAND_3X3[k].to_vec(),
                    CellSize::Two => HAND_2X2[k].to_vec(),
                };
                for (j, row) in rows.iter().enumerate() {
                    for (i, ch) in row.chars().enumerate() {
                        let (x, y) = inside(&layout.patterns[k], i, j);
                        let want = if ch == '#' { ON } else { OFF };
                        assert_eq!(c.pixel(x, y), want, "{cell:?} level {k} pixel ({i}, {j})");
                        // The tiled flat area repeats the pattern: the same pixel of the last tile.
                        let t = tiles(cell) - 1;
                        let n = cell.n();
                        let (x, y) = inside(&layout.swatches[k], t * n + i, t * n + j);
                        assert_eq!(c.pixel(x, y), want, "{cell:?} level {k} swatch ({i}, {j})");
                    }
                }
            }
        }
    }

    #[test]
    fn the_levels_a_case_chose_are_framed_and_the_others_not() {
        // Boundaries of the 3×3 case: levels 0, 1, 7, 8, 9 chosen, 2 to 6 not.
        let c = draw_case(&case("patterns/three-by-three-boundaries.ron"), None).unwrap();
        let layout = table_layout(CellSize::Three);
        for k in 0..10 {
            let g = layout.patterns[k];
            // The middle of the frame's top side, 7 px above the pattern.
            let at = c.pixel((g.x + g.width() as i32 / 2) as u32, (g.y - 7) as u32);
            assert_eq!(at == ACCENT, [0, 1, 7, 8, 9].contains(&k), "level {k}: {at:?}");
        }
        // Up to step 2 (the third cell, level 1) only levels 0 and 1.
        let c = draw_case(&case("patterns/three-by-three-boundaries.ron"), Some(2)).unwrap();
        let g = layout.patterns[7];
        assert_eq!(c.pixel((g.x + g.width() as i32 / 2) as u32, (g.y - 7) as u32), WHITE);
    }

    #[test]
    fn the_intervals_are_the_notes() {
        assert_eq!(interval(CellSize::Three, 0), "0.0 ≤ I < 0.1");
        assert_eq!(interval(CellSize::Three, 8), "0.8 ≤ I < 0.9");
        assert_eq!(interval(CellSize::Three, 9), "0.9 ≤ I ≤ 1.0");
        assert_eq!(interval(CellSize::Two, 3), "0.6 ≤ I < 0.8");
        assert_eq!(interval(CellSize::Two, 4), "0.8 ≤ I ≤ 1.0");
    }

    #[test]
    fn the_output_of_a_trace_is_its_cells_patterns() {
        let case = case("patterns/same-size-cells.ron");
        let out = output_of(&case.trace().unwrap());
        assert_eq!(out.to_rows(), ["..##", "#.##"]);
    }

    #[test]
    fn each_strip_of_the_ramp_shows_its_methods_output_pixel_for_pixel() {
        let mut c = Canvas::new(crate::figs::WIDTH, crate::figs::HEIGHT);
        ramp(&mut c);
        let (grey, strips) = ramp_strips();
        assert_eq!(strips.len(), 1 + BilevelMethod::ALL.len());
        for (method, grid, out) in &strips {
            assert_eq!(grid.width(), STRIP_W, "{method:?}: the same width on screen");
            let Some(out) = out else {
                // The input strip: the ramp's grey, dark at the left, light at the right.
                let (x, y) = inside(grid, 0, 0);
                assert_eq!(c.pixel(x, y), Rgb::grey(grey.get(0, 0)));
                continue;
            };
            for j in 0..out.height() {
                for i in 0..out.width() {
                    let (x, y) = inside(grid, i, j);
                    let want = if out.get(i, j) { WHITE } else { Rgb(0, 0, 0) };
                    assert_eq!(c.pixel(x, y), want, "{method:?} at ({i}, {j})");
                }
            }
        }
        // By hand, on screen (on = white): ramp pixel 48 has I = 48.5/96 ≈ 0.505, 2×2 level 2
        // (0.4 ≤ I < 0.6), the diagonal pair [".#", "#."] at output x = 96, 97; ramp pixel 43
        // has I = 43.5/96 ≈ 0.453, 3×3 level 4 (0.4 ≤ I < 0.5), [".#.", ".##", "#.."] at x = 129..131.
        let shows = |g: &Grid, x0: usize, rows: &[&str]| {
            for (j, row) in rows.iter().enumerate() {
                for (i, ch) in row.chars().enumerate() {
                    let (x, y) = inside(g, x0 + i, j);
                    let want = if ch == '#' { WHITE } else { Rgb(0, 0, 0) };
                    assert_eq!(c.pixel(x, y), want, "output pixel ({}, {j})", x0 + i);
                }
            }
        };
        shows(&strips[1].1, 96, &[".#", "#."]);
        shows(&strips[2].1, 129, &[".#.", ".##", "#.."]);
        // The 3×3 strip's first input pixel (I = 1/192, level 0) is all off; its last (level 9) all on.
        shows(&strips[2].1, 0, &["...", "...", "..."]);
        shows(&strips[2].1, 285, &["###", "###", "###"]);
    }

    #[test]
    fn a_dither_case_draws_its_pixels_on_where_the_trace_says() {
        let case = case("bayer/four-by-four-half.ron");
        let c = draw_case(&case, None).unwrap();
        let Case::Halftone(h) = &case else { panic!("a halftone case") };
        let rows = &h.expect.output.as_ref().expect("an output").rows;
        let (_, g) = pixel_grids(h.image.width, h.image.height);
        for (j, row) in rows.iter().enumerate() {
            for (i, ch) in row.chars().enumerate() {
                let (x, y, s) = g.rect(i, j);
                let at = c.pixel(x as u32 + s / 6, y as u32 + s / 6);
                let want = if ch == '#' { WHITE } else { Rgb(0, 0, 0) };
                if (i, j) != (3, 3) {
                    assert_eq!(at, want, "({i}, {j})");
                }
            }
        }
    }
}
