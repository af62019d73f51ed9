//! A small chart: axes with ticks and units on linear or log scales, lines, markers and a
//! legend. The lecture figures plot with it (cos^n φ, the Warn fall-off) and `chiaro chart`
//! reuses it for the speed-versus-accuracy charts (issue 9).
//!
//! Ticks are "nice" numbers (1, 2 or 5 times a power of ten) on a linear scale, powers of ten
//! on a log scale. Points that a scale cannot show (x <= 0 on a log axis, non-finite values)
//! are left out of a line, which breaks there, rather than drawn somewhere wrong.
//!
//! Rejected: plotters (a large dependency with its own font stack, when the figures already
//! have a canvas and a font).

use super::canvas::Canvas;
use super::frame::{LABEL, SMALL};
use super::legend::{self, Entry};
use super::palette::{INK, MUTED, RULE, Rgb};
use super::text::{Align, Style};

/// How an axis maps values to pixels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scale {
    /// Equal steps for equal differences.
    Linear,
    /// Equal steps for equal ratios (positive values only).
    Log,
}

/// One axis: its range, scale and title.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The smallest value shown.
    pub min: f64,
    /// The largest value shown.
    pub max: f64,
    /// Linear or log.
    pub scale: Scale,
    /// The axis title, with its unit: "angle φ (degrees)".
    pub title: String,
    /// The ticks, if not the automatic ones.
    pub ticks: Option<Vec<f64>>,
}

impl Axis {
    /// A linear axis over [min, max].
    pub fn linear(min: f64, max: f64, title: impl Into<String>) -> Axis {
        Axis { min, max, scale: Scale::Linear, title: title.into(), ticks: None }
    }

    /// A log axis over [min, max] (both > 0).
    pub fn log(min: f64, max: f64, title: impl Into<String>) -> Axis {
        Axis { min, max, scale: Scale::Log, title: title.into(), ticks: None }
    }

    /// The same axis with the given ticks.
    pub fn with_ticks(self, ticks: Vec<f64>) -> Axis {
        Axis { ticks: Some(ticks), ..self }
    }

    /// Where `v` falls on the axis, 0 at `min` and 1 at `max`; `None` if the scale cannot show it.
    pub fn fraction(&self, v: f64) -> Option<f64> {
        if !v.is_finite() {
            return None;
        }
        let f = match self.scale {
            Scale::Linear => (v - self.min) / (self.max - self.min),
            Scale::Log => {
                if v <= 0.0 || self.min <= 0.0 {
                    return None;
                }
                (v / self.min).ln() / (self.max / self.min).ln()
            }
        };
        f.is_finite().then_some(f)
    }

    /// The ticks: the given ones, or nice numbers within the range.
    pub fn ticks(&self) -> Vec<f64> {
        if let Some(t) = &self.ticks {
            return t.clone();
        }
        match self.scale {
            Scale::Linear => {
                let step = nice_step((self.max - self.min) / 5.0);
                if step <= 0.0 || !step.is_finite() {
                    return vec![self.min];
                }
                let first = (self.min / step).ceil() as i64;
                let last = (self.max / step + 1e-9).floor() as i64;
                (first..=last).map(|k| k as f64 * step).collect()
            }
            Scale::Log => {
                if self.min <= 0.0 || self.max <= self.min {
                    return vec![];
                }
                let (lo, hi) = (self.min.log10().ceil() as i32, (self.max.log10() + 1e-9).floor() as i32);
                (lo..=hi).map(|e| 10f64.powi(e)).collect()
            }
        }
    }
}

/// 1, 2 or 5 times a power of ten, the nearest at or above `raw`.
pub fn nice_step(raw: f64) -> f64 {
    if raw <= 0.0 || !raw.is_finite() {
        return 0.0;
    }
    let p = 10f64.powf(raw.log10().floor());
    let m = raw / p;
    let k = if m <= 1.0 {
        1.0
    } else if m <= 2.0 {
        2.0
    } else if m <= 5.0 {
        5.0
    } else {
        10.0
    };
    k * p
}

/// A tick's label: no trailing zeros, powers of ten as 10^k on a log scale beyond 1000.
pub fn tick_label(v: f64, scale: Scale) -> String {
    if scale == Scale::Log && !(1e-3..1e4).contains(&v.abs()) {
        return format!("1e{}", v.log10().round() as i32);
    }
    let s = format!("{:.4}", v);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// A chart's plot area and axes.
#[derive(Debug, Clone, PartialEq)]
pub struct Chart {
    /// The plot area's left edge in pixels.
    pub left: f32,
    /// The plot area's top edge.
    pub top: f32,
    /// The plot area's width.
    pub width: f32,
    /// The plot area's height.
    pub height: f32,
    /// The horizontal axis.
    pub x: Axis,
    /// The vertical axis.
    pub y: Axis,
}

impl Chart {
    /// A chart whose plot area is (left, top, width, height).
    pub fn new((left, top, width, height): (f32, f32, f32, f32), x: Axis, y: Axis) -> Chart {
        Chart { left, top, width, height, x, y }
    }

    /// The pixel of the point (x, y); `None` where an axis cannot show it.
    pub fn map(&self, x: f64, y: f64) -> Option<(f32, f32)> {
        let fx = self.x.fraction(x)?;
        let fy = self.y.fraction(y)?;
        Some((self.left + fx as f32 * self.width, self.top + (1.0 - fy as f32) * self.height))
    }

    /// The grid, the axes, their ticks, tick labels and titles.
    pub fn axes(&self, canvas: &mut Canvas) {
        let (l, t, w, h) = (self.left, self.top, self.width, self.height);
        let small = Style::new(SMALL, MUTED);
        for v in self.x.ticks() {
            if let Some(f) = self.x.fraction(v) {
                let px = l + f as f32 * w;
                canvas.line((px, t), (px, t + h), RULE, 1.0);
                canvas.line((px, t + h), (px, t + h + 8.0), INK, 2.0);
                canvas.text(
                    &tick_label(v, self.x.scale),
                    px,
                    t + h + 8.0 + SMALL * 1.1,
                    Align::Centre,
                    small,
                );
            }
        }
        for v in self.y.ticks() {
            if let Some(f) = self.y.fraction(v) {
                let py = t + (1.0 - f as f32) * h;
                canvas.line((l, py), (l + w, py), RULE, 1.0);
                canvas.line((l - 8.0, py), (l, py), INK, 2.0);
                canvas.text_mid(&tick_label(v, self.y.scale), l - 14.0, py, Align::Right, small);
            }
        }
        canvas.line((l, t + h), (l + w, t + h), INK, 2.5);
        canvas.line((l, t), (l, t + h), INK, 2.5);
        let label = Style::new(LABEL, INK);
        canvas.text(
            &self.x.title,
            l + w / 2.0,
            t + h + 8.0 + SMALL * 1.1 + LABEL * 1.5,
            Align::Centre,
            label,
        );
        // The y title sits above the axis (text is not rotated).
        canvas.text(&self.y.title, l, t - LABEL * 0.7, Align::Left, label);
    }

    /// A line through `points` (broken where a point cannot be shown), clipped to nothing:
    /// the caller keeps its data within the axes.
    pub fn line(
        &self,
        canvas: &mut Canvas,
        points: &[(f64, f64)],
        colour: Rgb,
        width: f32,
        dash: Option<f32>,
    ) {
        let mut run = Vec::new();
        for &(x, y) in points {
            match self.map(x, y) {
                Some(p) => run.push(p),
                None => {
                    canvas.polyline(&run, colour, width, dash);
                    run.clear();
                }
            }
        }
        canvas.polyline(&run, colour, width, dash);
    }

    /// A dot at each point.
    pub fn markers(&self, canvas: &mut Canvas, points: &[(f64, f64)], colour: Rgb, radius: f32) {
        for &(x, y) in points {
            if let Some(p) = self.map(x, y) {
                canvas.disc(p, radius, colour);
            }
        }
    }

    /// A curve's name beside its point `at` (in pixels), drawn after every curve: to the right
    /// of the point or to its left, level with it or above or below, nearer first, then round
    /// it; the first place in the plot area clear of every line and label, joined to the point
    /// by a thin leader when it had to go farther than the first.
    pub fn name_curve(&self, canvas: &mut Canvas, text: &str, at: (f32, f32), style: Style) {
        let mut places = Vec::new();
        for dx in [12.0f32, 30.0, 55.0, 85.0] {
            for (side, align) in [(1.0, Align::Left), (-1.0, Align::Right)] {
                for dy in [0.0f32, -26.0, 26.0, -52.0, 52.0] {
                    places.push((at.0 + side * dx, at.1 + dy, align));
                }
            }
        }
        places.extend(super::canvas::ring(at));
        let area =
            super::place::Bounds::new(self.left, self.top, self.left + self.width, self.top + self.height);
        canvas.label_led(text, at, &places, style, &area, 30.0);
    }

    /// The legend in the plot area's top-right corner.
    pub fn legend(&self, canvas: &mut Canvas, entries: &[Entry]) {
        let (w, _) = legend::measure(entries, LABEL * 0.9);
        legend::draw(canvas, entries, self.left + self.width - w - 16.0, self.top + 16.0, LABEL * 0.9);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_steps_are_one_two_or_five_times_a_power_of_ten() {
        assert_eq!(nice_step(0.17), 0.2);
        assert_eq!(nice_step(18.0), 20.0);
        assert_eq!(nice_step(3.0), 5.0);
        assert_eq!(nice_step(0.0), 0.0);
        assert_eq!(Axis::linear(0.0, 90.0, "").ticks(), vec![0.0, 20.0, 40.0, 60.0, 80.0]);
        assert_eq!(Axis::log(0.5, 2000.0, "").ticks(), vec![1.0, 10.0, 100.0, 1000.0]);
        assert_eq!(tick_label(0.25, Scale::Linear), "0.25");
        assert_eq!(tick_label(1e6, Scale::Log), "1e6");
    }

    #[test]
    fn points_map_into_the_plot_area_and_log_rejects_non_positive() {
        let c = Chart {
            left: 100.0,
            top: 50.0,
            width: 400.0,
            height: 200.0,
            x: Axis::log(1.0, 100.0, "n"),
            y: Axis::linear(0.0, 1.0, "y"),
        };
        assert_eq!(c.map(1.0, 0.0), Some((100.0, 250.0)));
        assert_eq!(c.map(10.0, 1.0), Some((300.0, 50.0)));
        assert_eq!(c.map(0.0, 0.5), None);
        assert_eq!(c.map(f64::NAN, 0.5), None);
    }
}
