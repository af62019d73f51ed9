//! A dither or error-diffusion case has no pattern table: its figure is the case's pixels,
//! the input intensities and the output with each pixel's threshold (Bayer) or value with the
//! error received (Floyd–Steinberg), the pixel of the last shown step framed.

use anyhow::{Result, bail};
use chiaro::corpus::cases::halftone::HalftoneCase;
use chiaro::shade::dither::BayerSize;
use chiaro::trace::{HalftoneStep, Step};

use super::{OFF, ON, pixel_colour};
use crate::draw::cells::{Cell, Grid};
use crate::draw::frame::{self, LABEL, SMALL, TOP};
use crate::draw::legend::{self, Entry, Swatch};
use crate::draw::palette::{ACCENT, MUTED, RULE, Rgb};
use crate::draw::text::Style;
use crate::draw::{Align, Canvas};

/// A dither or error-diffusion case, pixel by pixel: the input and the output with the step's
/// numbers; `bayer` is the matrix for ordered dither, `None` for Floyd–Steinberg.
pub fn pixels(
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
            fill: pixel_colour(*on),
            label: labels.then(|| label.clone()),
            marked: last == Some((i, j)),
        },
        None => Cell { fill: Rgb(235, 235, 235), label: None, marked: false },
    });
    input.caption(c, "input intensity I", LABEL);
    let out_caption = if bayer.is_some() {
        "output: on (white) where I > (D + ½)/n², else a dot; label: the entry D"
    } else {
        "output: on (white) where I + error ≥ ½, else a dot; label I + error"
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
    let mut entries = vec![
        Entry::new(ON, Swatch::Square, "on: light"),
        Entry::new(OFF, Swatch::Square, "off: a printed dot"),
    ];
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

#[cfg(test)]
mod tests {
    use super::super::case;
    use super::*;
    use crate::figs::draw_case;
    use chiaro::corpus::Case;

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
                let want = pixel_colour(ch == '#');
                if (i, j) != (3, 3) {
                    assert_eq!(at, want, "({i}, {j})");
                }
            }
        }
    }
}
