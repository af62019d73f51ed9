//! A grey ramp through every bilevel method side by side, as a print shows them (on is
//! white, off a black printed dot), each with the eye's average error.

use chiaro::lab::halftone_quality::accuracy;
use chiaro::lab::test_images;
use chiaro::shade::{BilevelImage, BilevelMethod, GreyImage, Layout};
use chiaro::trace::NoTrace;

use super::{outline, pixel_colour};
use crate::draw::cells::{Cell, Grid};
use crate::draw::frame::{LABEL, SMALL, TOP};
use crate::draw::palette::{INK, MUTED, RULE, Rgb};
use crate::draw::text::Style;
use crate::draw::{Align, Canvas};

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
                    fill: pixel_colour(out.get(i, j)),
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
        "As printed: a pixel on is white, off a black dot. The patterns grow the image 2× or 3×; every strip is drawn at the same width.",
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
    use super::super::{OFF, ON, inside};
    use super::*;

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
                    let want = if out.get(i, j) { ON } else { OFF };
                    assert_eq!(c.pixel(x, y), want, "{method:?} at ({i}, {j})");
                }
            }
        }
        // By hand (on = white): ramp pixel 48 has I = 48.5/96 ≈ 0.505, 2×2 level 2
        // (0.4 ≤ I < 0.6), the diagonal pair [".#", "#."] at output x = 96, 97; ramp pixel 43
        // has I = 43.5/96 ≈ 0.453, 3×3 level 4 (0.4 ≤ I < 0.5), [".#.", ".##", "#.."] at x = 129..131.
        let shows = |g: &Grid, x0: usize, rows: &[&str]| {
            for (j, row) in rows.iter().enumerate() {
                for (i, ch) in row.chars().enumerate() {
                    let (x, y) = inside(g, x0 + i, j);
                    let want = if ch == '#' { ON } else { OFF };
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
}
