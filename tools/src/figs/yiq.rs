//! YIQ, the broadcast television model (notes, Colour Models: the hardware-oriented models):
//! a strip of the full hues, the luminance Y of each as the grey a black-and-white set shows,
//! and the chrominance I and Q that carry the rest, each from the library's RGB → YIQ matrix.

use chiaro::colour::{Hsv, Yiq};
use chiaro::trace::NoTrace;

use crate::draw::chart::{Axis, Chart};
use crate::draw::frame::{SMALL, TOP};
use crate::draw::legend::{Entry, Swatch};
use crate::draw::palette::{INK, MUTED, Rgb, dash, series};
use crate::draw::text::Style;
use crate::draw::{Align, Canvas};

/// Y, I, Q of the full hue `h` (S = V = 1).
pub fn of_hue(h: f64) -> (Rgb, Yiq) {
    let rgb = Hsv::new(h.rem_euclid(360.0), 1.0, 1.0).to_rgb(&mut NoTrace);
    (Rgb::from_unit(rgb.r, rgb.g, rgb.b), Yiq::from_rgb(rgb, &mut NoTrace))
}

/// The strip of hues, its luminance, and Y, I, Q against the hue.
pub fn luminance(c: &mut Canvas) {
    let (x0, w) = (200.0f32, 1300.0f32);
    let strip = |c: &mut Canvas, top: f32, label: &str, grey: bool| {
        c.shade(x0 as i32, top as i32, (x0 + w) as i32, (top + 70.0) as i32, |px, _| {
            let h = ((px - x0) / w) as f64 * 360.0;
            let (rgb, yiq) = of_hue(h);
            Some(if grey { Rgb::grey(yiq.y) } else { rgb })
        });
        c.stroke_rect(x0, top, w, 70.0, INK, 1.5);
        c.text_mid(label, x0 - 20.0, top + 35.0, Align::Right, Style::new(SMALL, INK));
    };
    strip(c, TOP + 40.0, "the hues", false);
    strip(c, TOP + 130.0, "their Y", true);
    let chart = Chart {
        left: x0,
        top: TOP + 290.0,
        width: w,
        height: 440.0,
        x: Axis::linear(0.0, 360.0, "hue H (degrees; S = V = 1)")
            .with_ticks((0..=6).map(|k| 60.0 * k as f64).collect()),
        // Room above the curves for the legend, which lay across them under 1.
        y: Axis::linear(-0.6, 1.5, "Y, I, Q"),
    };
    chart.axes(c);
    let names = ["Y: luminance", "I: in-phase chrominance", "Q: quadrature chrominance"];
    let mut entries = Vec::new();
    for k in 0..3 {
        let pts: Vec<(f64, f64)> = (0..=360)
            .map(|d| {
                let y = of_hue(d as f64).1;
                (d as f64, [y.y, y.i, y.q][k])
            })
            .collect();
        let colour = [INK, series(1), series(0)][k];
        chart.line(c, &pts, colour, 4.0, dash(k));
        let swatch = if dash(k).is_some() { Swatch::Dashed } else { Swatch::Line };
        entries.push(Entry::new(colour, swatch, names[k]));
    }
    chart.legend(c, &entries);
    let (_, yellow) = of_hue(60.0);
    let (_, blue) = of_hue(240.0);
    c.text(
        &format!(
            "Y = 0.299 R + 0.587 G + 0.114 B: yellow has Y = {:.3}, blue Y = {:.3}; a black-and-white set shows Y alone",
            yellow.y, blue.y
        ),
        800.0,
        985.0,
        Align::Centre,
        Style::new(SMALL - 4.0, MUTED),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_luminance_of_the_primaries_is_the_matrixs_first_row() {
        // By hand from the notes' matrix: Y(red) = 0.299, Y(green) = 0.587, Y(blue) = 0.114.
        for (h, want) in [(0.0, 0.299), (120.0, 0.587), (240.0, 0.114)] {
            assert!((of_hue(h).1.y - want).abs() < 1e-9, "hue {h}");
        }
    }
}
