use serde::{Deserialize, Serialize};

/// Where a row's centre line meets one edge of a polygon: the edge from vertex `edge` to
/// vertex `edge + 1` (cyclically), at parameter `t` along it (0 at its first vertex, 1 at its
/// second), at screen `x`. Shading interpolates down the edge by `t`, then along the span by `x`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpanEnd {
    /// The edge's index: it runs from vertex `edge` to vertex `(edge + 1) % n`.
    pub edge: usize,
    /// The parameter along the edge, in [0, 1].
    pub t: f64,
    /// The x where the centre line y = row + 0.5 crosses the edge.
    pub x: f64,
}

/// Scan conversion (`src/raster`): the spans of a polygon, row by row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum RasterStep {
    /// One span of covered pixels on row `y`: pixels `x_first..=x_last` (clipped to the
    /// viewport), between the crossings `left` and `right` of the row's centre line.
    Span {
        /// The row, from the top; its centre line is y + 0.5.
        y: u32,
        /// The first pixel whose centre is inside the polygon.
        x_first: u32,
        /// The last such pixel (inclusive).
        x_last: u32,
        /// The crossing at the span's left end.
        left: SpanEnd,
        /// The crossing at its right end.
        right: SpanEnd,
    },
}
