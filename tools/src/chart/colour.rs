//! The colour chart: the round trip RGB → model → RGB through 8-bit (and 16-bit) storage
//! against the f64 path, error versus speed ([`chiaro::lab::colour_storage`]).

use chiaro::colour::{Model, Rgb};
use chiaro::lab::colour_storage::RoundTrip;

use super::{area, canvas, decades, legend_at, median_secs};
use crate::draw::Canvas;
use crate::draw::frame::SMALL;
use crate::draw::legend::{Entry, Swatch};
use crate::draw::palette::series;
use crate::draw::place::{self, Bounds};
use crate::draw::text::{self, Align, Style};

/// The CSV header.
pub const HEADER: &str =
    "model,path,colours,rms_error_levels,max_error_levels,changed_fraction,mcolours_per_s";

/// The models compared.
const MODELS: [Model; 4] = [Model::Hsv, Model::Hls, Model::Yiq, Model::Cmy];
/// The paths: storage bits (None: f64 throughout), with their names.
const PATHS: [(Option<u32>, &str); 3] = [(None, "f64"), (Some(16), "16-bit"), (Some(8), "8-bit")];
/// Errors below this (8-bit levels: round-off, and CMY, which stores exactly) are drawn at it.
const FLOOR: f64 = 1e-6;

/// The sample colours: every channel at the 8-bit levels 0, 5, …, 255 (52³ colours).
fn samples() -> Vec<Rgb> {
    let levels: Vec<f64> = (0..=255).step_by(5).map(|k| f64::from(k) / 255.0).collect();
    let mut out = Vec::with_capacity(levels.len().pow(3));
    for &r in &levels {
        for &g in &levels {
            for &b in &levels {
                out.push(Rgb::new(r, g, b));
            }
        }
    }
    out
}

struct Point {
    model: usize,
    path: usize,
    rms: f64,
    max: f64,
    changed: f64,
    mcolours: f64,
}

fn max_diff(a: Rgb, b: Rgb) -> [f64; 3] {
    [(a.r - b.r).abs(), (a.g - b.g).abs(), (a.b - b.b).abs()]
}

/// Measures every model and path; draws the chart and returns it with its CSV.
pub fn chart(repeat: usize) -> (Canvas, String) {
    let colours = samples();
    let mut points = Vec::new();
    for (m, &model) in MODELS.iter().enumerate() {
        let f64_path = RoundTrip::new(model, None);
        let exact: Vec<Rgb> = colours.iter().map(|&c| f64_path.run(c)).collect();
        for (p, &(bits, _)) in PATHS.iter().enumerate() {
            let path = RoundTrip::new(model, bits);
            // The f64 path against the input; a stored path against the f64 path.
            let (mut sum, mut max, mut changed) = (0.0, 0.0f64, 0usize);
            for (c, e) in colours.iter().zip(&exact) {
                let out = path.run(*c);
                let against = if bits.is_none() { *c } else { *e };
                for d in max_diff(out, against) {
                    let levels = d * 255.0;
                    sum += levels * levels;
                    max = max.max(levels);
                }
                if (0..3).any(|k| (out.to_array()[k] * 255.0).round() != (c.to_array()[k] * 255.0).round()) {
                    changed += 1;
                }
            }
            let secs = median_secs(repeat, || {
                let mut acc = 0.0;
                for &c in &colours {
                    acc += path.run(std::hint::black_box(c)).r;
                }
                std::hint::black_box(acc);
            });
            points.push(Point {
                model: m,
                path: p,
                rms: (sum / (3 * colours.len()) as f64).sqrt(),
                max,
                changed: changed as f64 / colours.len() as f64,
                mcolours: colours.len() as f64 / secs / 1e6,
            });
        }
    }
    let mut csv = format!("{HEADER}\n");
    for p in &points {
        csv.push_str(&format!(
            "{},{},{},{:e},{:e},{},{:e}\n",
            MODELS[p.model].name(),
            PATHS[p.path].1,
            colours.len(),
            p.rms,
            p.max,
            p.changed,
            p.mcolours
        ));
    }

    let mut c = canvas(
        "Colour: 8-bit storage against the f64 path",
        "Colour models (RGB, CMY, HSV, HLS, YIQ)",
        &format!(
            "RGB → model → RGB, 52³ colours (levels 0, 5, …, 255); n-bit = triple and result stored; \
             under {FLOOR:e} (round-off) drawn at {FLOOR:e}; median of {repeat} runs"
        ),
    );
    let shown = |p: &Point| p.rms.max(FLOOR);
    // A decade of room below the floor, above the data (for the legend), and left of points
    // that would sit on the axis.
    let mut y =
        decades(points.iter().map(shown), "RMS error of a channel against the f64 path (8-bit levels, log)");
    (y.min, y.max) = (y.min / 10.0, y.max * 10.0);
    let mut x =
        decades(points.iter().map(|p| p.mcolours), "round trips per second (millions of colours, log)");
    if points.iter().any(|p| p.mcolours < 2.0 * x.min) {
        x.min /= 10.0;
    }
    let chart = area(x, y);
    chart.axes(&mut c);
    let mut entries = Vec::new();
    let mut placed: Vec<Bounds> = Vec::new();
    let dots: Vec<(f32, f32)> = points.iter().filter_map(|p| chart.map(p.mcolours, shown(p))).collect();
    for (k, (_, name)) in PATHS.iter().enumerate() {
        let mine: Vec<&Point> = points.iter().filter(|p| p.path == k).collect();
        let pts: Vec<(f64, f64)> = mine.iter().map(|p| (p.mcolours, shown(p))).collect();
        chart.markers(&mut c, &pts, series(k), 10.0);
        for p in &mine {
            // Two paths of one model on one spot (CMY stores exactly): one label, the higher path's.
            let same_spot = |q: &Point| {
                q.model == p.model && shown(q) == shown(p) && (q.mcolours / p.mcolours).ln().abs() < 0.1
            };
            if points.iter().any(|q| q.path > p.path && same_spot(q)) {
                continue;
            }
            let under: Vec<&str> = points
                .iter()
                .filter(|q| q.path < p.path && q.path > 0 && same_spot(q))
                .map(|q| PATHS[q.path].1)
                .collect();
            let label = if under.is_empty() {
                MODELS[p.model].label().to_string()
            } else {
                format!("{} (on the {})", MODELS[p.model].label(), under.join(", "))
            };
            // Beside its own dot, clear of every dot and of the labels placed before; of the
            // free places, the one nearest its dot (so it is read as that dot's).
            let Some((px, py)) = chart.map(p.mcolours, shown(p)) else { continue };
            let style = Style::new(SMALL * 0.8, series(k));
            let (w, h) = (text::width(&label, style), text::cap_height(style));
            let mut candidates = Vec::new();
            for r in [16.0f32, 30.0, 48.0] {
                for (dx, dy) in [
                    (1.0, 0.0),
                    (-1.0, 0.0),
                    (0.0, -1.0),
                    (0.0, 1.0),
                    (1.0, -1.0),
                    (-1.0, -1.0),
                    (1.0, 1.0),
                    (-1.0, 1.0),
                ] {
                    let (cx, cy) = (px + dx * (r + w / 2.0), py + dy * (r + h / 2.0));
                    candidates.push(Bounds::new(cx - w / 2.0, cy - h / 2.0, cx + w / 2.0, cy + h / 2.0));
                }
            }
            let mut taken: Vec<Bounds> = dots.iter().map(|d| Bounds::around(*d, 7.0)).collect();
            taken.extend(placed.iter().copied());
            let area = Bounds::new(chart.left, chart.top, chart.left + chart.width, chart.top + chart.height);
            let i = place::best(&candidates, &taken, &area, |_| 0).unwrap_or(0);
            let r = candidates[i];
            placed.push(r);
            c.text_mid(&label, r.x0, (r.y0 + r.y1) / 2.0, Align::Left, style);
        }
        let label = match k {
            0 => "f64 throughout (against the input)".to_string(),
            _ => format!("{name} storage"),
        };
        entries.push(Entry::new(series(k), Swatch::Dot, label));
    }
    legend_at(&mut c, &chart, &entries, 1.0, 0.45);
    (c, csv)
}
