//! The depth buffer after each polygon, from a `ZBuffer` case's trace (notes, Depth Buffer
//! (Z-Buffer); the example grids at the end of "Z-buffer Algo": ∞, then 3, then 3 2 1 0).
//!
//! One grid per stage: the initial buffer, then the buffer after each polygon's pass. A cell
//! shows the stored depth and is filled with the colour of the polygon stored there (the
//! background left white); the cells the pass replaced are framed in red. With `--step N` the
//! last grid is the buffer after step N, part-way through a pass.

use anyhow::{Result, bail};
use chiaro::corpus::cases::zbuffer::ZBufferCase;
use chiaro::trace::{DepthVerdict, Step, ZStep};

use crate::draw::cells::{Cell, Grid};
use crate::draw::frame::{self, LABEL, SMALL, TOP};
use crate::draw::legend::{self, Entry, Swatch};
use crate::draw::palette::{ACCENT, INK, RULE, Rgb, WHITE, series};
use crate::draw::text::Style;
use crate::draw::{Align, Canvas};
use crate::figs::section;

/// The buffer at one stage.
#[derive(Debug, Clone)]
pub struct Stage {
    /// What the grid shows ("initial", "after A", ...).
    pub title: String,
    /// The stored depth, row-major.
    pub depth: Vec<f64>,
    /// The polygon stored at each pixel, `None` for the background.
    pub owner: Vec<Option<usize>>,
    /// The pixels this stage's pass replaced.
    pub replaced: Vec<bool>,
}

/// The stages of a z-buffer trace, with the viewport's size and the polygons' ids.
pub fn stages(steps: &[Step]) -> Result<(u32, u32, Vec<String>, Vec<Stage>)> {
    let mut size = None;
    let mut ids: Vec<String> = Vec::new();
    let mut out: Vec<Stage> = Vec::new();
    let mut current: Option<Stage> = None;
    for step in steps {
        let Step::Z(z) = step else { continue };
        match z {
            ZStep::Init { width, height, depth, .. } => {
                let n = (*width * *height) as usize;
                size = Some((*width, *height));
                current = Some(Stage {
                    title: "initial".into(),
                    depth: vec![*depth; n],
                    owner: vec![None; n],
                    replaced: vec![false; n],
                });
            }
            ZStep::Polygon { polygon, id } => {
                let Some(prev) = current.take() else { bail!("a polygon before the buffer was set up") };
                if ids.len() <= *polygon {
                    ids.resize(*polygon + 1, String::new());
                }
                ids[*polygon] = id.clone();
                let next = Stage {
                    title: format!("after {id}"),
                    depth: prev.depth.clone(),
                    owner: prev.owner.clone(),
                    replaced: vec![false; prev.depth.len()],
                };
                out.push(prev);
                current = Some(next);
            }
            ZStep::Culled { polygon } => {
                if let Some(c) = current.as_mut() {
                    c.title = format!("{} (culled)", c.title);
                }
                let _ = polygon;
            }
            ZStep::EdgeOn { .. } => {
                if let Some(c) = current.as_mut() {
                    c.title = format!("{} (edge-on)", c.title);
                }
            }
            ZStep::DepthTest { x, y, polygon, z, verdict, .. } => {
                let (Some((w, h)), Some(c)) = (size, current.as_mut()) else { continue };
                if *x >= w || *y >= h {
                    continue;
                }
                if *verdict == DepthVerdict::Replaced {
                    let i = (*y * w + *x) as usize;
                    c.depth[i] = *z;
                    c.owner[i] = Some(*polygon);
                    c.replaced[i] = true;
                }
            }
        }
    }
    let Some((w, h)) = size else { bail!("the trace has no z-buffer steps to draw") };
    out.extend(current);
    Ok((w, h, ids, out))
}

/// The most grids drawn side by side; a longer trace shows the initial one and the last ones.
const MOST: usize = 5;

/// The gap between two grids side by side, in pixels.
const GAP: f32 = 60.0;

/// Where the grids go: one per stage, side by side, as large as they fit.
pub fn layout(w: u32, h: u32, count: usize) -> Vec<Grid> {
    let count = count.clamp(1, MOST);
    let gap = GAP;
    let avail_w = (1520.0 - gap * (count as f32 - 1.0)) / count as f32;
    // At most 340 pixels tall, leaving the bottom for the legend and the side view.
    let cell = (avail_w / w as f32).min(340.0 / h as f32).min(120.0).floor().max(4.0) as u32;
    let total = count as f32 * (cell * w) as f32 + gap * (count as f32 - 1.0);
    let left = (1600.0 - total) / 2.0;
    (0..count)
        .map(|k| Grid {
            x: (left + k as f32 * ((cell * w) as f32 + gap)) as i32,
            y: (TOP + 90.0) as i32,
            cell,
            cols: w as usize,
            rows: h as usize,
        })
        .collect()
}

/// A polygon's colour in the figure (light enough for black text).
pub fn polygon_colour(i: usize) -> Rgb {
    series(i).tint(0.45)
}

fn depth_label(z: f64) -> String {
    crate::figs::num(z, 2)
}

/// Draws the stages of `case`'s trace `steps`.
pub fn draw(c: &mut Canvas, case: &ZBufferCase, steps: &[Step], step: Option<usize>) -> Result<()> {
    let (w, h, ids, all) = stages(steps)?;
    let shown: Vec<&Stage> = if all.len() > MOST {
        std::iter::once(&all[0]).chain(all[all.len() - (MOST - 1)..].iter()).collect()
    } else {
        all.iter().collect()
    };
    let title = match step {
        Some(_) => "The z-buffer after each polygon, step by step".to_string(),
        None => "The z-buffer after each polygon".to_string(),
    };
    frame::title(c, &title, &frame::section(&case.source));
    let grids = layout(w, h, shown.len());
    let labels = grids[0].cell >= 30;
    for (grid, stage) in grids.iter().zip(&shown) {
        grid.draw(c, Some(RULE), |i, j| {
            let k = j * w as usize + i;
            Cell {
                fill: stage.owner[k].map_or(WHITE, polygon_colour),
                label: labels.then(|| depth_label(stage.depth[k])),
                marked: stage.replaced[k],
            }
        });
        // Each caption within its grid's share of the row (the grid and the gap to the next).
        grid.caption_within(c, &stage.title, LABEL, grid.width() as f32 + GAP - 10.0);
        if grid.cell >= 40 {
            grid.index_labels(c, SMALL - 4.0);
        }
    }
    let mut entries: Vec<Entry> = ids
        .iter()
        .enumerate()
        .filter(|(_, id)| !id.is_empty())
        .map(|(i, id)| Entry::new(polygon_colour(i), Swatch::Square, format!("polygon {id}")))
        .collect();
    entries.push(Entry::new(WHITE, Swatch::Square, "background"));
    // The strict test of the case's convention: nearer is smaller (the default) or larger z.
    let test = match case.scene.depth {
        chiaro::scene::DepthConvention::NearIsLarge => "z > stored",
        chiaro::scene::DepthConvention::NearIsSmall => "z < stored",
    };
    entries.push(Entry::new(ACCENT, Swatch::Square, format!("replaced in this pass ({test})")));
    let below = grids[0].y as f32 + grids[0].height() as f32 + LABEL * 2.6;
    // Smaller type when the grids leave little room above the last line.
    let mut size = SMALL;
    while size > 14.0 && below + legend::measure(&entries, size).1 > 955.0 {
        size -= 2.0;
    }
    let (lw, _) = legend::measure(&entries, size);
    legend::draw(c, &entries, 40.0, below, size);

    // The current pixel (while stepping), framed in ink on the last grid; the side view along
    // its row with its ray, else along the busiest row.
    let last = grids.last().expect("a grid");
    let testing = match steps.last() {
        Some(Step::Z(ZStep::DepthTest { x, y, polygon, z, verdict, .. }))
            if step.is_some() && *x < w && *y < h =>
        {
            Some((*x, *y, *polygon, *z, *verdict))
        }
        _ => None,
    };
    let scene = chiaro::scene::Scene::from_spec(&case.scene).map_err(|e| anyhow::anyhow!("scene: {e}"))?;
    let (row, extras) = match testing {
        Some((x, y, polygon, z, verdict)) => {
            let (cx, cy, side) = last.rect(x as usize, y as usize);
            c.stroke_rect(cx as f32 + 1.5, cy as f32 + 1.5, side as f32 - 3.0, side as f32 - 3.0, INK, 3.0);
            let id = ids.get(polygon).map_or("?", String::as_str);
            let said = match verdict {
                DepthVerdict::Replaced => "stored",
                DepthVerdict::Behind => "behind: kept",
                DepthVerdict::Tie => "a tie: kept",
            };
            let mark = section::Mark {
                x: f64::from(x) + 0.5,
                z,
                label: format!("{id}: z = {}, {said}", depth_label(z)),
            };
            (y, section::Extras { ray: Some(f64::from(x) + 0.5), marks: vec![mark] })
        }
        None => (section::busiest_row(&scene), section::Extras::default()),
    };
    let left = 40.0 + lw + 140.0;
    let top = below + 40.0;
    section::draw(c, &scene, row, (left, top, 1560.0 - left, (925.0 - top).max(120.0)), &extras);
    crate::figs::painter::row_marker(c, last, row);
    let convention = match case.scene.depth {
        chiaro::scene::DepthConvention::NearIsLarge => "a nearer point has a larger z",
        chiaro::scene::DepthConvention::NearIsSmall => "a nearer point has a smaller z",
    };
    c.text(
        &format!("{convention}; each cell shows the stored depth at the pixel's centre"),
        800.0,
        985.0,
        Align::Centre,
        Style::new(SMALL - 2.0, INK),
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figs::draw_case;
    use chiaro::corpus::{Case, load_case};

    fn case(name: &str) -> Case {
        load_case(&crate::replay::corpus_root().join("hidden/zbuffer").join(name)).expect("the case loads")
    }

    #[test]
    fn each_cell_of_the_last_grid_has_the_colour_of_the_polygon_that_wins_there() {
        let case = case("notes-worked-example.ron");
        let c = draw_case(&case, None).unwrap();
        let Case::ZBuffer(z) = &case else { panic!("a z-buffer case") };
        let ids = &z.expect.output.as_ref().expect("an expected output").ids;
        let steps = case.trace().unwrap();
        let (w, h, names, all) = stages(&steps).unwrap();
        let grids = layout(w, h, all.len());
        let last = grids.last().unwrap();
        for (j, row) in ids.iter().enumerate() {
            for (i, id) in row.iter().enumerate() {
                let (x, y, s) = last.rect(i, j);
                let at = (x as u32 + s * 15 / 100, y as u32 + s * 15 / 100);
                let want = match id {
                    Some(id) => polygon_colour(names.iter().position(|n| n == id).unwrap()),
                    None => WHITE,
                };
                assert_eq!(c.pixel(at.0, at.1), want, "cell ({i}, {j}) should show {id:?}");
            }
        }
        // The first grid is the initial buffer: background everywhere.
        let (x, y, s) = grids[0].rect(1, 1);
        assert_eq!(c.pixel(x as u32 + s * 15 / 100, y as u32 + s * 15 / 100), WHITE);
    }

    #[test]
    fn a_step_part_way_through_a_pass_shows_the_buffer_then() {
        let case = case("notes-worked-example.ron");
        let steps = case.trace().unwrap();
        // After A's first depth test only pixel (0, 0) is A's.
        let first_test =
            steps.iter().position(|s| matches!(s, Step::Z(ZStep::DepthTest { .. }))).expect("a depth test");
        let (_, _, _, st) = stages(&steps[..=first_test]).unwrap();
        let last = st.last().unwrap();
        assert_eq!(last.owner[0], Some(0));
        assert!(last.owner[1..].iter().all(Option::is_none));
        assert!(draw_case(&case, Some(first_test)).is_ok());
    }
}
