//! The notes' z-buffer example along one projection ray (Depth Buffer (Z-Buffer), Example:
//! "from position (x, y) surface S1 has the smallest depth value, i.e. it is the nearest
//! surface from position (x, y), and it is visible at that position").
//!
//! A built-in scene of three surfaces S1, S2, S3 at increasing depth over one pixel is run
//! through the traced z-buffer (drawn in the order S3, S1, S2, so the ray sees a store, a
//! nearer store and a point behind). On the left the side view along the pixel's row with its
//! ray and the three depths tested there; on the right the frame buffer and the depth buffer
//! after every surface, and the three tests at the pixel as the trace tells them.

use anyhow::{Context, Result};
use chiaro::corpus::{Case, parse_case};
use chiaro::scene::Scene;
use chiaro::trace::{DepthVerdict, Step, ZStep, sentences};

use crate::draw::cells::{Cell, Grid};
use crate::draw::frame::{LABEL, SMALL, TOP};
use crate::draw::palette::{INK, MUTED, RULE, WHITE};
use crate::draw::text::{Style, wrap};
use crate::draw::{Align, Canvas};
use crate::figs::section::{self, Extras, Mark};
use crate::figs::zbuffer::{polygon_colour, stages};

/// The pixel whose ray the figure follows.
pub const PIXEL: (u32, u32) = (2, 1);

/// The scene: S1 nearest (z = 1.5 + x/4), S2 tilted behind it (z = 3 + 0.4·(x − 1)), S3 flat and
/// farthest (z = 6); listed S3, S1, S2, the order they are drawn in. At the centre (2.5, 1.5)
/// of pixel (2, 1): S3 at 6, S1 at 2.125, S2 at 3.6.
const CASE: &str = "ZBuffer(source: \"notes, Depth Buffer (Z-Buffer), Example (surfaces S1, S2, S3 along the projection from (x, y))\", scene: (
    viewport: (width: 6, height: 4),
    polygons: [
        (id: \"S3\", vertices: [(0.0, 0.0, 6.0), (6.0, 0.0, 6.0), (6.0, 4.0, 6.0), (0.0, 4.0, 6.0)]),
        (id: \"S1\", vertices: [(0.0, 0.0, 1.5), (4.0, 0.0, 2.5), (4.0, 4.0, 2.5), (0.0, 4.0, 1.5)]),
        (id: \"S2\", vertices: [(1.0, 0.0, 3.0), (6.0, 0.0, 5.0), (6.0, 4.0, 5.0), (1.0, 4.0, 3.0)]),
    ],
), expect: ())";

/// The built-in case, traced: the case, its scene and its steps.
pub fn traced() -> Result<(Scene, Vec<Step>)> {
    let case =
        parse_case(CASE, std::path::Path::new("the z-buffer ray figure")).context("the built-in case")?;
    let Case::ZBuffer(z) = &case else { anyhow::bail!("the built-in case is a z-buffer case") };
    let scene = Scene::from_spec(&z.scene).map_err(|e| anyhow::anyhow!("scene: {e}"))?;
    let steps = case.trace().map_err(|e| anyhow::anyhow!("the run failed: {e}"))?;
    Ok((scene, steps))
}

/// The depth tests at [`PIXEL`], with the index of each step.
pub fn tests_at_pixel(steps: &[Step]) -> Vec<(usize, usize, f64, DepthVerdict)> {
    steps
        .iter()
        .enumerate()
        .filter_map(|(i, s)| match s {
            Step::Z(ZStep::DepthTest { x, y, polygon, z, verdict, .. }) if (*x, *y) == PIXEL => {
                Some((i, *polygon, *z, *verdict))
            }
            _ => None,
        })
        .collect()
}

/// Draws the figure below its title.
pub fn draw(c: &mut Canvas) {
    if let Err(e) = draw_traced(c) {
        c.text(&format!("cannot draw: {e:#}"), 800.0, 500.0, Align::Centre, Style::new(SMALL, INK));
    }
}

fn draw_traced(c: &mut Canvas) -> Result<()> {
    let (scene, steps) = traced()?;
    let tests = tests_at_pixel(&steps);
    let (px, py) = PIXEL;
    let ray = f64::from(px) + 0.5;
    let marks = tests
        .iter()
        .map(|&(_, p, z, _)| Mark {
            x: ray,
            z,
            label: format!("{}: z = {}", scene.polygons[p].id, crate::figs::num(z, 3)),
        })
        .collect();
    section::draw(c, &scene, py, (150.0, TOP + 70.0, 620.0, 560.0), &Extras { ray: Some(ray), marks });

    // The buffers after every surface: colour and depth side by side.
    let (w, h, _, all) = stages(&steps)?;
    let end = all.last().context("a stage")?;
    let cell = 52;
    let top = (TOP + 70.0) as i32;
    let frame_grid = Grid { x: 880, y: top, cell, cols: w as usize, rows: h as usize };
    let depth_grid = Grid { x: 880 + (cell * w) as i32 + 50, y: top, ..frame_grid };
    let at_pixel = |i: usize, j: usize| (i as u32, j as u32) == PIXEL;
    frame_grid.draw(c, Some(RULE), |i, j| Cell {
        fill: end.owner[j * w as usize + i].map_or(WHITE, polygon_colour),
        label: end.owner[j * w as usize + i].map(|k| scene.polygons[k].id.clone()),
        marked: at_pixel(i, j),
    });
    depth_grid.draw(c, Some(RULE), |i, j| Cell {
        fill: WHITE,
        label: Some(crate::figs::num(end.depth[j * w as usize + i], 3)),
        marked: at_pixel(i, j),
    });
    frame_grid.caption(c, "the frame buffer", LABEL - 4.0);
    depth_grid.caption(c, "the depth buffer", LABEL - 4.0);

    // The tests at the pixel, in the trace's words.
    let told = sentences(&steps);
    let style = Style::new(SMALL - 6.0, INK);
    let mut y = top as f32 + (cell * h) as f32 + 90.0;
    c.text(&format!("along the ray through pixel ({px}, {py}):"), 880.0, y, Align::Left, style.bold());
    for (n, &(i, _, _, _)) in tests.iter().enumerate() {
        y += 8.0;
        for line in wrap(&format!("{}. {}", n + 1, told[i].text), style, 680.0) {
            y += 27.0;
            c.text(&line, 880.0, y, Align::Left, style);
        }
    }
    let nearest = tests
        .iter()
        .rfind(|t| t.3 == DepthVerdict::Replaced)
        .map_or("none", |t| scene.polygons[t.1].id.as_str());
    y += 50.0;
    for line in [
        format!("{nearest} has the smallest depth at ({px}, {py}): it is the"),
        "nearest surface there, and the one the frame buffer shows.".to_string(),
    ] {
        c.text(&line, 880.0, y, Align::Left, Style::new(SMALL - 4.0, INK));
        y += 30.0;
    }
    c.text(
        "surfaces drawn in the order S3, S1, S2; the framed cell is the pixel; a nearer point has a smaller z",
        800.0,
        975.0,
        Align::Centre,
        Style::new(SMALL - 6.0, MUTED),
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ray_meets_s3_then_s1_then_s2_and_s1_is_stored() {
        // The hand calculation in the scene's comment: at (2.5, 1.5) S3 is at 6, S1 at 2.125,
        // S2 at 3.6; S3 is stored into ∞, S1 replaces it, S2 lies behind S1.
        let (scene, steps) = traced().unwrap();
        let got: Vec<(&str, f64, DepthVerdict)> = tests_at_pixel(&steps)
            .iter()
            .map(|&(_, p, z, v)| (scene.polygons[p].id.as_str(), z, v))
            .collect();
        let want = [
            ("S3", 6.0, DepthVerdict::Replaced),
            ("S1", 2.125, DepthVerdict::Replaced),
            ("S2", 3.6, DepthVerdict::Behind),
        ];
        assert_eq!(got.len(), 3);
        for (g, w) in got.iter().zip(want) {
            assert_eq!((g.0, g.2), (w.0, w.2));
            assert!((g.1 - w.1).abs() < 1e-12, "{g:?} against {w:?}");
        }
    }
}
