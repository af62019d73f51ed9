//! Grids of labelled cells: the depth buffer's tables, the halftone patterns, a colour code
//! laid out as a table.
//!
//! A cell's inside is whole pixels of exactly its colour (see [`Canvas::cell`]); the border is
//! drawn on the lines between the cells, so a test that reads the middle of cell (i, j) reads
//! the cell's own colour.

use super::canvas::Canvas;
use super::canvas::text_mid_bounds;
use super::palette::{ACCENT, INK, MUTED, Rgb};
use super::place::Bounds;
use super::text::{self, Align, Style};

/// A grid of `cols` × `rows` square cells, its top-left corner at (`x`, `y`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    /// The left edge in pixels.
    pub x: i32,
    /// The top edge in pixels.
    pub y: i32,
    /// The side of a cell in pixels (the border included).
    pub cell: u32,
    /// The number of columns.
    pub cols: usize,
    /// The number of rows.
    pub rows: usize,
}

/// What one cell shows.
#[derive(Debug, Clone, PartialEq)]
pub struct Cell {
    /// The fill.
    pub fill: Rgb,
    /// The text in the middle, if any.
    pub label: Option<String>,
    /// Marked: a thick accent frame inside the cell (a replaced depth, the current pixel).
    pub marked: bool,
}

impl Grid {
    /// The pixel rectangle of cell (col, row): left, top, side.
    pub fn rect(&self, col: usize, row: usize) -> (i32, i32, u32) {
        (self.x + (col as u32 * self.cell) as i32, self.y + (row as u32 * self.cell) as i32, self.cell)
    }

    /// The centre of cell (col, row) in pixels.
    pub fn centre(&self, col: usize, row: usize) -> (f32, f32) {
        let (x, y, s) = self.rect(col, row);
        (x as f32 + s as f32 / 2.0, y as f32 + s as f32 / 2.0)
    }

    /// The grid's width in pixels.
    pub fn width(&self) -> u32 {
        self.cell * self.cols as u32
    }

    /// The grid's height in pixels.
    pub fn height(&self) -> u32 {
        self.cell * self.rows as u32
    }

    /// Draws every cell as `cell(col, row)` says, with one-pixel borders in `border`
    /// (`None` for none: a halftone pattern shows its pixels edge to edge).
    pub fn draw(&self, canvas: &mut Canvas, border: Option<Rgb>, mut cell: impl FnMut(usize, usize) -> Cell) {
        let label_size = (self.cell as f32 * 0.34).clamp(12.0, 34.0);
        for row in 0..self.rows {
            for col in 0..self.cols {
                let c = cell(col, row);
                let (x, y, s) = self.rect(col, row);
                canvas.cell(x, y, s, s, c.fill);
                let frame = if c.marked { (s / 12).max(3) } else { 0 };
                if c.marked {
                    let w = frame;
                    for (dx, dy, ww, hh) in [(0, 0, s, w), (0, s - w, s, w), (0, 0, w, s), (s - w, 0, w, s)] {
                        canvas.cell(x + dx as i32, y + dy as i32, ww, hh, ACCENT);
                    }
                }
                if let Some(label) = &c.label {
                    let (cx, cy) = self.centre(col, row);
                    // Smaller where a long value would spill into the next cell, or into the
                    // frame of a marked one; left out where even the smallest text would.
                    let room = self.cell as f32 - 4.0 - 2.0 * frame as f32;
                    let style = super::text::fitted(label, Style::new(label_size, c.fill.ink_on()), room);
                    if super::text::width(label, style) <= room {
                        canvas.text_mid(label, cx, cy, Align::Centre, style);
                    }
                }
            }
        }
        if let Some(b) = border {
            let (w, h) = (self.width(), self.height());
            for col in 0..=self.cols {
                let x = self.x + (col as u32 * self.cell) as i32;
                canvas.cell(x.min(self.x + w as i32 - 1), self.y, 1, h, b);
            }
            for row in 0..=self.rows {
                let y = self.y + (row as u32 * self.cell) as i32;
                canvas.cell(self.x, y.min(self.y + h as i32 - 1), w, 1, b);
            }
        }
    }

    /// Column numbers above the grid and row numbers to its left (`x = i`, `y = j`).
    pub fn index_labels(&self, canvas: &mut Canvas, size: f32) {
        let style = Style::new(size, MUTED);
        for col in 0..self.cols {
            let (cx, _) = self.centre(col, 0);
            canvas.text(&col.to_string(), cx, self.y as f32 - size * 0.45, Align::Centre, style);
        }
        for row in 0..self.rows {
            let (_, cy) = self.centre(0, row);
            canvas.text_mid(&row.to_string(), self.x as f32 - size * 0.5, cy, Align::Right, style);
        }
    }

    /// The boxes of the numbers [`Grid::index_labels`] draws at `size`, for labels to keep
    /// clear of.
    pub fn index_bounds(&self, size: f32) -> Vec<Bounds> {
        let style = Style::new(size, MUTED);
        let cap = text::cap_height(style);
        let mut out = Vec::new();
        for col in 0..self.cols {
            let (cx, _) = self.centre(col, 0);
            let baseline = self.y as f32 - size * 0.45;
            out.push(text_mid_bounds(&col.to_string(), cx, baseline - cap / 2.0, Align::Centre, style));
        }
        for row in 0..self.rows {
            let (_, cy) = self.centre(0, row);
            out.push(text_mid_bounds(&row.to_string(), self.x as f32 - size * 0.5, cy, Align::Right, style));
        }
        out
    }

    /// The grid's box on the canvas.
    pub fn bounds(&self) -> Bounds {
        let (x, y) = (self.x as f32, self.y as f32);
        Bounds::new(x, y, x + self.width() as f32, y + self.height() as f32)
    }

    /// A caption centred under the grid.
    pub fn caption(&self, canvas: &mut Canvas, s: &str, size: f32) {
        self.caption_within(canvas, s, size, f32::INFINITY);
    }

    /// [`Grid::caption`] in at most `room` pixels across (grids side by side: a caption wider
    /// than its grid's share would run into the next one's): smaller, and cut if need be.
    pub fn caption_within(&self, canvas: &mut Canvas, s: &str, size: f32, room: f32) {
        let cx = self.x as f32 + self.width() as f32 / 2.0;
        let style = super::text::fitted(s, Style::new(size, INK), room);
        canvas.text(
            &super::text::cut(s, style, room),
            cx,
            self.y as f32 + self.height() as f32 + size * 1.4,
            Align::Centre,
            style,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::draw::palette::{RULE, WHITE, series};

    #[test]
    fn each_cell_has_its_own_colour_in_the_middle() {
        let g = Grid { x: 10, y: 20, cell: 40, cols: 3, rows: 2 };
        let mut c = Canvas::new(200, 120);
        g.draw(&mut c, Some(RULE), |i, j| Cell {
            fill: series(i + 3 * j),
            label: None,
            marked: i == 1 && j == 1,
        });
        for j in 0..2 {
            for i in 0..3 {
                let (cx, cy) = g.centre(i, j);
                assert_eq!(c.pixel(cx as u32, cy as u32), series(i + 3 * j), "cell ({i}, {j})");
            }
        }
        let (x, y, _) = g.rect(1, 1);
        assert_eq!(c.pixel(x as u32 + 1, y as u32 + 1), ACCENT);
        assert_eq!(c.pixel(x as u32, y as u32), RULE);
        assert_eq!(c.pixel(5, 5), WHITE);
    }
}
