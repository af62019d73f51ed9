//! The depth-precision chart: the z-fighting rate of a decal over a floor against the far/near
//! ratio of the perspective camera, for each depth-buffer format
//! ([`chiaro::lab::depth_precision`]).

use anyhow::Result;
use chiaro::lab::depth_precision::{DepthFormat, FightScene, z_fighting_in};

use super::{area, canvas, decades, legend_at};
use crate::draw::Canvas;
use crate::draw::chart::Axis;
use crate::draw::legend::{Entry, Swatch};
use crate::draw::palette::series;

/// The CSV header.
pub const HEADER: &str = "format,near,far,far_over_near,pixels_both,fights,rate";

/// The far/near ratios: 10^2 … 10^9 in half decades.
fn ratios() -> Vec<f64> {
    (4..=18).map(|k| 10f64.powf(f64::from(k) / 2.0)).collect()
}

/// Measures every format at every ratio and draws the chart; returns it with its CSV.
pub fn chart() -> Result<(Canvas, String)> {
    let scene = FightScene::default();
    let mut csv = format!("{HEADER}\n");
    let mut rows: Vec<(usize, f64, f64)> = Vec::new();
    for ratio in ratios() {
        let near = scene.far / ratio;
        let projected = scene.scene(near)?;
        for (k, format) in DepthFormat::ALL.iter().enumerate() {
            let f = z_fighting_in(&projected, *format);
            csv.push_str(&format!(
                "{},{:e},{},{:e},{},{},{}\n",
                format.name(),
                near,
                scene.far,
                ratio,
                f.both,
                f.fights,
                f.rate()
            ));
            rows.push((k, ratio, 100.0 * f.rate()));
        }
    }
    let mut c = canvas(
        "Depth precision: z-fighting against the far/near ratio",
        "Depth Buffer (Z-Buffer)",
        &format!(
            "a decal {} above a floor seen from {} above it, floor {}–{} ahead, far = {} (world units), {}×{} px; \
             fights: stored decal depth ≥ floor's",
            scene.gap, scene.eye_height, scene.from, scene.to, scene.far, scene.width, scene.height
        ),
    );
    let chart = area(
        decades(rows.iter().map(|r| r.1), "far/near ratio of the perspective camera (log)"),
        Axis::linear(0.0, 100.0, "z-fighting pixels (% of the pixels both surfaces cover)"),
    );
    chart.axes(&mut c);
    let mut entries = Vec::new();
    for (k, format) in DepthFormat::ALL.iter().enumerate() {
        let pts: Vec<(f64, f64)> = rows.iter().filter(|r| r.0 == k).map(|r| (r.1, r.2)).collect();
        // 24-bit fixed and f32 coincide, as do f32 reversed-Z and f64: dashes show both.
        let (width, dash) = match format {
            DepthFormat::F32 | DepthFormat::F64 => (3.0, Some(14.0)),
            _ => (7.0, None),
        };
        chart.line(&mut c, &pts, series(k), width, dash);
        chart.markers(&mut c, &pts, series(k), if dash.is_some() { 5.0 } else { 8.0 });
        let label = match format {
            DepthFormat::F32 => "f32 (on the 24-bit line)".to_string(),
            DepthFormat::F64 => "f64 (on the reversed-Z line)".to_string(),
            _ => format.name(),
        };
        entries.push(Entry::new(
            series(k),
            if dash.is_some() { Swatch::Dashed } else { Swatch::Line },
            label,
        ));
    }
    legend_at(&mut c, &chart, &entries, 0.0, 0.0);
    Ok((c, csv))
}
