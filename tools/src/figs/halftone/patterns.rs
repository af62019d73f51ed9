//! The notes' figure "2×2 (3×3) pixel patterns for creating five (ten) intensity levels",
//! from a `Halftone` case's trace: one pattern per level, its pixels as pixel-exact cells
//! (white where the pixel is on, a black printed dot where it is off), each labelled with its
//! level and the notes' interval ("0.8 ≤ I < 0.9"). Under each pattern, a flat area tiled with
//! it (what the eye averages), and beside the table the order matrix D + 1 (the level at which
//! each pixel turns on). The levels the case's cells chose (its `Cell` steps up to `--step`)
//! are framed, and the case's output so far is drawn beside (unless it chose every level: the
//! table itself). A level whose tiled area has a stripe that another pattern of its count
//! would avoid (`halftone::stripes`) gets a dashed frame and a note: the 3×3 level 4 of the
//! classic order.

use anyhow::Result;
use chiaro::shade::BilevelImage;
use chiaro::shade::halftone::{self, CellSize, LineFamily, stripe_avoidable, stripes};
use chiaro::trace::{HalftoneStep, Step};

use super::{outline, pixel_colour};
use crate::draw::cells::{Cell, Grid};
use crate::draw::frame::{self, LABEL, SMALL, TOP};
use crate::draw::legend::{self, Entry, Swatch};
use crate::draw::palette::{ACCENT, INK, MUTED, RULE, WHITE};
use crate::draw::text::Style;
use crate::draw::{Align, Canvas};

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

/// Whether level `k` of `cell`, tiled, is a checkerboard (each pixel on exactly where its
/// four neighbours are off): a "stripe" along both diagonals that the eye sees as an even grey.
pub fn checkerboard(cell: CellSize, k: usize) -> bool {
    let n = cell.n();
    let on = |i: usize, j: usize| halftone::is_on(cell, k, i % n, j % n);
    let parity = on(0, 0);
    (0..2 * n).all(|j| (0..2 * n).all(|i| on(i, j) == (((i + j) % 2 == 0) == parity)))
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
    // While stepping, the level of the cell being chosen now, framed in ink outside the rest.
    let current = step.and_then(|_| {
        steps.iter().rev().find_map(|s| match s {
            Step::Halftone(HalftoneStep::Cell { level, .. }) => Some(*level),
            _ => None,
        })
    });
    let layout = table_layout(cell);
    let mut flagged = Vec::new();
    let mut unavoidable = Vec::new();
    for k in 0..cell.levels() {
        let g = layout.patterns[k];
        g.draw(c, Some(RULE), |i, j| Cell {
            fill: pixel_colour(halftone::is_on(cell, k, i, j)),
            label: None,
            marked: false,
        });
        outline(c, &g, 0.5, INK, 1.0, None);
        if chosen.get(k) == Some(&true) && frame_chosen {
            outline(c, &g, 7.0, ACCENT, 4.0, None);
        }
        if current == Some(k) {
            outline(c, &g, 10.5, INK, 2.0, None);
        }
        let cx = g.x as f32 + g.width() as f32 / 2.0;
        let below = g.y as f32 + g.height() as f32;
        c.text(&format!("level {k}"), cx, below + 34.0, Align::Centre, Style::new(LABEL - 2.0, INK).bold());
        c.text(&interval(cell, k), cx, below + 64.0, Align::Centre, Style::new(SMALL - 2.0, INK));
        let sw = layout.swatches[k];
        sw.draw(c, None, |i, j| Cell {
            fill: pixel_colour(halftone::is_on(cell, k, i % n, j % n)),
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
    // A case that chooses every level is the table itself: its output would repeat it.
    if out.width() > 0 && out.height() > 0 && !every {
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
        g.draw(c, None, |i, j| Cell { fill: pixel_colour(out.get(i, j)), label: None, marked: false });
        outline(c, &g, 0.5, RULE, 1.0, None);
        y = g.y as f32 + g.height() as f32 + 20.0;
    }
    // The key, in the panel, and the note on stripes under the table.
    let mut entries = vec![
        Entry::new(super::ON, Swatch::Square, "pixel on: light"),
        Entry::new(super::OFF, Swatch::Square, "pixel off: a printed dot"),
    ];
    if frame_chosen {
        entries.push(Entry::new(ACCENT, Swatch::Square, "chosen by the case"));
    }
    if current.is_some() {
        entries.push(Entry::new(INK, Swatch::Line, "the level of the cell chosen now"));
    }
    if !flagged.is_empty() {
        entries.push(Entry::new(ACCENT, Swatch::Dashed, "tiles with a stripe"));
    }
    let (lw, _) = legend::measure(&entries, SMALL - 4.0);
    legend::draw(c, &entries, pcx - lw / 2.0, y + 10.0, SMALL - 4.0);
    let last = layout.swatches.last().expect("a level at least");
    let below = (40.0, last.y as f32 + last.height() as f32 + 48.0);
    let tiled = "Under each pattern: a flat area of its level, the pattern tiled, as the eye averages it from a distance.";
    frame::note(c, tiled, below, Align::Left, SMALL - 4.0);
    for (row, k) in unavoidable.iter().enumerate() {
        let note = if checkerboard(cell, *k) {
            format!(
                "Level {k} ({}) tiles as a checkerboard: the most even spread of {k} pixels on, and no stripe to the eye.",
                interval(cell, *k)
            )
        } else {
            format!(
                "Level {k} ({}): a whole {} of the tiled area is on beside an empty one; every {k}-pixel pattern of the cell has a stripe: unavoidable.",
                interval(cell, *k),
                line_name(stripes(cell, *k)[0].family)
            )
        };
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

#[cfg(test)]
mod tests {
    use super::super::{OFF, ON, case, inside};
    use super::*;
    use crate::figs::draw_case;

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

    #[test]
    fn each_pattern_cell_is_white_exactly_where_the_hand_written_pattern_is_on() {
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
    fn the_brightest_level_is_white_and_the_darkest_black_in_every_table() {
        // One convention (a printed dot is black): level 0 (I < 0.1 or 0.2) is all dots, the
        // top level all light; and the checkerboard is named as one, not as a stripe.
        for (file, cell) in [
            ("patterns/three-by-three-table.ron", CellSize::Three),
            ("patterns/two-by-two-table.ron", CellSize::Two),
        ] {
            let c = draw_case(&case(file), None).unwrap();
            let layout = table_layout(cell);
            let top = cell.levels() - 1;
            for j in 0..cell.n() {
                for i in 0..cell.n() {
                    let (x, y) = inside(&layout.patterns[0], i, j);
                    assert_eq!(c.pixel(x, y), OFF, "{cell:?} level 0");
                    let (x, y) = inside(&layout.patterns[top], i, j);
                    assert_eq!(c.pixel(x, y), ON, "{cell:?} level {top}");
                }
            }
            assert!(!c.labels().iter().any(|l| l.text.contains("this case's output")), "{file}");
        }
        assert_eq!(ON, crate::draw::palette::WHITE);
        assert!(checkerboard(CellSize::Two, 2));
        assert!(!checkerboard(CellSize::Two, 1) && !checkerboard(CellSize::Three, 4));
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
}
