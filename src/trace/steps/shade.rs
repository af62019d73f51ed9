use serde::{Deserialize, Serialize};

/// Flat, Gouraud and Phong shading (notes, Gouraud shading, Phong Shading).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum ShadeStep {
    /// Gouraud's and Phong's step 1: the unit normal at a vertex, N_V = ΣNᵢ / |ΣNᵢ|, over the
    /// polygons sharing it.
    VertexNormal {
        /// The vertex (its index in the mesh).
        vertex: usize,
        /// The polygons that share it.
        polygons: Vec<usize>,
        /// ΣNᵢ, the sum of their unit normals.
        sum: [f64; 3],
        /// N_V.
        normal: [f64; 3],
    },
    /// Flat shading: the model once per polygon, with the polygon's normal at its first vertex.
    Flat {
        /// The polygon's index in the scene, from 0.
        polygon: usize,
        /// The normal used.
        normal: [f64; 3],
        /// The polygon's one intensity.
        intensity: [f64; 3],
    },
    /// Gouraud's step 2: the model at a vertex.
    VertexIntensity {
        /// The polygon's index in the scene, from 0.
        polygon: usize,
        /// The vertex's index in the polygon.
        vertex: usize,
        /// Its unit normal.
        normal: [f64; 3],
        /// The intensity there.
        intensity: [f64; 3],
    },
    /// A value walked down an edge: at the first scan line it crosses (row `row`, centre
    /// y = row + 0.5), `start` = (y − y2)/(y1 − y2)·v1 + (y1 − y)/(y1 − y2)·v2, then `+ step`
    /// per scan line. Gouraud walks intensities, Phong normals.
    Edge {
        /// The polygon's index in the scene, from 0.
        polygon: usize,
        /// The edge's index (from vertex `edge` to vertex `edge + 1`).
        edge: usize,
        /// The first row.
        row: i64,
        /// The value there.
        start: [f64; 3],
        /// Its change per scan line, (v1 − v2)/(y1 − y2).
        step: [f64; 3],
    },
    /// A span: the values A_s at its left edge crossing A_x and B_s at its right crossing B_x,
    /// the gradient (B_s − A_s)/(B_x − A_x), and the value at the first pixel centre x_c,
    /// C_s = A_s + (x_c − A_x)·gradient; then `+ gradient` per pixel.
    Span {
        /// The polygon's index in the scene, from 0.
        polygon: usize,
        /// The row.
        row: i64,
        /// The first pixel (its centre is first + 0.5).
        first: i64,
        /// The last pixel.
        last: i64,
        /// A_x.
        a_x: f64,
        /// A_s.
        a: [f64; 3],
        /// B_x.
        b_x: f64,
        /// B_s.
        b: [f64; 3],
        /// (B_s − A_s)/(B_x − A_x).
        gradient: [f64; 3],
        /// C_s at the first centre.
        start: [f64; 3],
    },
    /// The notes' integer form of a span's first pixel: C_x = floor(A_x) + 1,
    /// C_s = A_s + (1 − frac(A_x))·gradient.
    NotesSpan {
        /// A_x.
        a_x: f64,
        /// C_x, the first integer x the notes sample.
        c_x: i64,
        /// C_s.
        c_s: [f64; 3],
        /// The gradient.
        gradient: [f64; 3],
    },
    /// A pixel's shade.
    Pixel {
        /// The pixel's column.
        x: i64,
        /// The pixel's row.
        y: i64,
        /// The shade written.
        shade: [f64; 3],
    },
    /// Phong's step 3 at a pixel: the interpolated normal and the unit normal the model uses.
    PhongPixel {
        /// The pixel's column.
        x: i64,
        /// The pixel's row.
        y: i64,
        /// The interpolated normal (not unit in general).
        interpolated: [f64; 3],
        /// Its length.
        length: f64,
        /// The renormalised normal.
        normal: [f64; 3],
    },
}
