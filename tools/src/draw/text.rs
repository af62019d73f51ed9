//! Text in the bundled font (DejaVu Sans, `tools/assets/`, licence beside it), rasterised by
//! fontdue and composited onto the pixmap.
//!
//! A string is laid out on a baseline with the font's advances and kerning; each glyph's
//! coverage bitmap is blended over the pixels in the text's colour. Positions are rounded to
//! whole pixels, so the same text at the same place gives the same pixels on every machine
//! (the golden figures depend on it).
//!
//! Rejected: sub-pixel glyph positioning (fontdue would need a bitmap per fractional offset,
//! and the gain is invisible at slide sizes).

use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;
use std::sync::OnceLock;

use fontdue::{Font, FontSettings, Metrics};
use tiny_skia::Pixmap;

use super::palette::Rgb;

static REGULAR: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");
static BOLD: &[u8] = include_bytes!("../../assets/DejaVuSans-Bold.ttf");

/// The face to draw in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Weight {
    /// DejaVu Sans.
    Regular,
    /// DejaVu Sans Bold (titles).
    Bold,
}

fn font(weight: Weight) -> &'static Font {
    static FONTS: OnceLock<(Font, Font)> = OnceLock::new();
    let (regular, bold) = FONTS.get_or_init(|| {
        let load =
            |bytes: &[u8]| Font::from_bytes(bytes, FontSettings::default()).expect("the bundled font parses");
        (load(REGULAR), load(BOLD))
    });
    match weight {
        Weight::Regular => regular,
        Weight::Bold => bold,
    }
}

/// Where a string sits relative to its anchor point, horizontally.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Align {
    /// The anchor is the start of the text.
    Left,
    /// The anchor is the middle of the text.
    Centre,
    /// The anchor is the end of the text.
    Right,
}

impl Align {
    /// The alignment of a label set off from its point by `dx` across: its start towards the
    /// point (left-aligned to the right of it, right-aligned to the left), centred within
    /// `dead` of it.
    pub fn away(dx: f32, dead: f32) -> Align {
        if dx > dead {
            Align::Left
        } else if dx < -dead {
            Align::Right
        } else {
            Align::Centre
        }
    }
}

/// A text style: size in pixels, weight, colour.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Style {
    /// The font size in pixels (the em).
    pub size: f32,
    /// Regular or bold.
    pub weight: Weight,
    /// The colour.
    pub colour: Rgb,
}

impl Style {
    /// Regular text of `size` pixels in `colour`.
    pub const fn new(size: f32, colour: Rgb) -> Style {
        Style { size, weight: Weight::Regular, colour }
    }

    /// The same style in another colour.
    pub fn coloured(self, colour: Rgb) -> Style {
        Style { colour, ..self }
    }

    /// The same style in bold.
    pub fn bold(self) -> Style {
        Style { weight: Weight::Bold, ..self }
    }
}

/// The width in pixels of `s` in `style`.
pub fn width(s: &str, style: Style) -> f32 {
    let f = font(style.weight);
    let mut w = 0.0;
    let mut prev = None;
    for c in s.chars() {
        if let Some(p) = prev {
            w += f.horizontal_kern(p, c, style.size).unwrap_or(0.0);
        }
        w += f.metrics(c, style.size).advance_width;
        prev = Some(c);
    }
    w
}

/// `style`, made smaller if need be (down to 12 px) so that `s` is at most `room` pixels wide:
/// a long line is set smaller rather than cut off at the canvas's edge.
pub fn fitted(s: &str, style: Style, room: f32) -> Style {
    let wide = width(s, style);
    if wide <= room || wide <= 0.0 {
        return style;
    }
    Style { size: (style.size * room / wide).max(12.0), ..style }
}

/// `s` cut to at most `room` pixels in `style`, with an ellipsis if it had to be cut.
pub fn cut(s: &str, style: Style, room: f32) -> String {
    if width(s, style) <= room {
        return s.to_string();
    }
    let mut out = String::new();
    for ch in s.chars() {
        if width(&format!("{out}{ch}…"), style) > room {
            break;
        }
        out.push(ch);
    }
    out + "…"
}

/// `s` broken at spaces into lines at most `room` pixels wide in `style` (a word wider than
/// `room` stands on a line of its own).
pub fn wrap(s: &str, style: Style, room: f32) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in s.split(' ') {
        let candidate = if line.is_empty() { word.to_string() } else { format!("{line} {word}") };
        if !line.is_empty() && width(&candidate, style) > room {
            lines.push(std::mem::replace(&mut line, word.to_string()));
        } else {
            line = candidate;
        }
    }
    lines.push(line);
    lines
}

/// The height of a capital letter above the baseline, in pixels (to centre text vertically).
pub fn cap_height(style: Style) -> f32 {
    let m = font(style.weight).metrics('H', style.size);
    m.height as f32 + m.ymin as f32
}

/// Draws `s` with its baseline at `y`, anchored at `x` as `align` says.
pub fn draw(pixmap: &mut Pixmap, s: &str, x: f32, y: f32, align: Align, style: Style) {
    let f = font(style.weight);
    let start = match align {
        Align::Left => x,
        Align::Centre => x - width(s, style) / 2.0,
        Align::Right => x - width(s, style),
    };
    let baseline = y.round() as i32;
    let mut pen = start;
    let mut prev = None;
    for c in s.chars() {
        if let Some(p) = prev {
            pen += f.horizontal_kern(p, c, style.size).unwrap_or(0.0);
        }
        let (m, coverage) = &*glyph(style.weight, c, style.size);
        let left = pen.round() as i32 + m.xmin;
        let top = baseline - m.ymin - m.height as i32;
        blend(pixmap, left, top, m.width, m.height, coverage, style.colour);
        pen += m.advance_width;
        prev = Some(c);
    }
}

/// A glyph's metrics and coverage bitmap.
type Glyph = (Metrics, Vec<u8>);

/// The most glyphs [`glyph`] keeps per thread (a figure uses a few hundred).
const GLYPHS_KEPT: usize = 4096;

/// A glyph's metrics and coverage bitmap at `size`, rasterised once per thread: a step-through
/// page draws the same text on every frame, and rasterising was most of a frame's time.
fn glyph(weight: Weight, c: char, size: f32) -> Rc<Glyph> {
    thread_local! {
        static CACHE: RefCell<HashMap<(Weight, char, u32), Rc<Glyph>>> = RefCell::new(HashMap::new());
    }
    CACHE.with_borrow_mut(|cache| {
        if cache.len() >= GLYPHS_KEPT {
            cache.clear();
        }
        let key = (weight, c, size.to_bits());
        Rc::clone(cache.entry(key).or_insert_with(|| Rc::new(font(weight).rasterize(c, size))))
    })
}

/// Blends a coverage bitmap (`w` × `h`, row-major) in `colour` over the pixmap at (`left`, `top`).
fn blend(pixmap: &mut Pixmap, left: i32, top: i32, w: usize, h: usize, coverage: &[u8], colour: Rgb) {
    let (pw, ph) = (pixmap.width() as i32, pixmap.height() as i32);
    let data = pixmap.data_mut();
    for gy in 0..h {
        let py = top + gy as i32;
        if py < 0 || py >= ph {
            continue;
        }
        for gx in 0..w {
            let px = left + gx as i32;
            let a = coverage[gy * w + gx] as u32;
            if px < 0 || px >= pw || a == 0 {
                continue;
            }
            let i = 4 * (py * pw + px) as usize;
            // Premultiplied source-over: out = src·a + dst·(1 − a).
            let mix = |src: u8, dst: u8| ((src as u32 * a + dst as u32 * (255 - a) + 127) / 255) as u8;
            data[i] = mix(colour.0, data[i]);
            data[i + 1] = mix(colour.1, data[i + 1]);
            data[i + 2] = mix(colour.2, data[i + 2]);
            data[i + 3] = mix(255, data[i + 3]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::draw::palette::{INK, WHITE};

    fn white(w: u32, h: u32) -> Pixmap {
        let mut p = Pixmap::new(w, h).unwrap();
        p.fill(WHITE.skia());
        p
    }

    fn inked(p: &Pixmap) -> Vec<(u32, u32)> {
        let mut out = Vec::new();
        for (i, px) in p.pixels().iter().enumerate() {
            if px.red() < 128 {
                out.push((i as u32 % p.width(), i as u32 / p.width()));
            }
        }
        out
    }

    #[test]
    fn text_is_drawn_above_the_baseline_and_aligned() {
        let style = Style::new(32.0, INK);
        let w = width("Hello", style);
        assert!(w > 60.0 && w < 100.0, "width {w}");
        for (align, lo, hi) in [(Align::Left, 100.0, 100.0 + w), (Align::Right, 100.0 - w, 100.0)] {
            let mut p = white(300, 80);
            draw(&mut p, "Hello", 100.0, 50.0, align, style);
            let ink = inked(&p);
            assert!(!ink.is_empty());
            let (x0, x1) = (ink.iter().map(|q| q.0).min().unwrap(), ink.iter().map(|q| q.0).max().unwrap());
            let (y0, y1) = (ink.iter().map(|q| q.1).min().unwrap(), ink.iter().map(|q| q.1).max().unwrap());
            assert!((x0 as f32 - lo).abs() < 6.0 && (x1 as f32 - hi).abs() < 6.0, "{align:?}: {x0}..{x1}");
            // No descenders in "Hello": the ink is within a cap height above the baseline.
            assert!(y1 <= 50 && y0 as f32 >= 50.0 - cap_height(style) - 2.0, "{y0}..{y1}");
        }
    }

    #[test]
    fn glyphs_outside_the_pixmap_are_clipped() {
        let mut p = white(20, 20);
        draw(&mut p, "Wide text beyond the edge", -5.0, 30.0, Align::Left, Style::new(40.0, INK));
        draw(&mut p, "x", 10.0, 10.0, Align::Centre, Style::new(40.0, INK).bold());
        assert!(!inked(&p).is_empty());
    }
}
