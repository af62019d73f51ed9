//! Stability where methods fail: measurements at the places each method is known to be
//! fragile, as plain tables (the `chiaro stability` command writes them to STABILITY.md; the
//! property tests assert the bounds they show).
//!
//! One function per fragile place, each returning a [`Table`] whose notes say what to read in
//! it. Families add their own functions in their own files here.

mod colour;
mod hidden;
mod light;

pub use colour::{
    dominant_near_purple_line, dominant_red_end, hue_sector_boundaries, hue_sector_boundary_errors,
    near_grey, near_grey_errors,
};
pub use hidden::{
    HiddenMethod, JITTERS, Jitter, JitterChange, PainterRun, SMALL_POLYGONS, WarnockRun, cyclic_sticks,
    jitter_change, jitter_scene, painter_cycles, painter_run, painter_scenes, piercing_pair, small_polygons,
    vertex_jitter, warnock_run, warnock_small_polygons,
};
pub use light::{grazing_light, grazing_terms, highlight_half_width, large_exponent};

/// One measured table.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// The table's heading in STABILITY.md.
    pub title: String,
    /// What was measured and what to read in it.
    pub notes: String,
    /// Column headings.
    pub columns: Vec<String>,
    /// The rows, already formatted.
    pub rows: Vec<Vec<String>>,
}

impl Table {
    fn new(title: &str, notes: &str, columns: &[&str]) -> Table {
        Table {
            title: title.to_owned(),
            notes: notes.to_owned(),
            columns: columns.iter().map(|c| (*c).to_owned()).collect(),
            rows: Vec::new(),
        }
    }

    fn row(&mut self, cells: Vec<String>) {
        self.rows.push(cells);
    }

    /// A row that could not be measured: its leading cells, the rest left empty.
    fn short_row(&mut self, mut cells: Vec<String>) {
        cells.resize(self.columns.len(), String::new());
        self.rows.push(cells);
    }

    /// The table as Markdown: a `##` heading, the notes, the table.
    pub fn to_markdown(&self) -> String {
        let mut s = format!("## {}\n\n{}\n\n", self.title, self.notes);
        s.push_str(&format!("| {} |\n", self.columns.join(" | ")));
        s.push_str(&format!("|{}\n", " --- |".repeat(self.columns.len())));
        for row in &self.rows {
            s.push_str(&format!("| {} |\n", row.join(" | ")));
        }
        s
    }
}

/// Every table this module measures, in the order STABILITY.md lists them.
pub fn all_tables() -> Vec<Table> {
    vec![
        hue_sector_boundaries(),
        near_grey(),
        dominant_near_purple_line(),
        dominant_red_end(),
        vertex_jitter(),
        painter_cycles(),
        warnock_small_polygons(),
        grazing_light(),
        large_exponent(),
    ]
}

/// A number in short scientific form.
fn sci(x: f64) -> String {
    if x == 0.0 { "0".to_owned() } else { format!("{x:.2e}") }
}
