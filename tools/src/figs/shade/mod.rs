//! Gouraud and Phong shading, drawn from the shade steps (notes, Gouraud shading; Phong
//! Shading), one concept a file:
//!
//! - [`polygon`]: the built-in figures shade one triangle of a built-in scene the way the
//!   z-buffer's colour stage does (`PolygonShader` over the rasteriser's spans) with a
//!   recorder, and draw the trace: the triangle's pixels as cells in their shades, its vertex
//!   intensities (Gouraud's `VertexIntensity`) or vertex normals (Phong), and one span — A and
//!   B on the row's centre line, the values walked from A_s to B_s by the gradient, each
//!   pixel's value in a strip;
//! - [`span`]: a span's plot and strip, and `GouraudSpan` cases: the span alone, A and B, the
//!   line between them, the samples (pixel centres, or the notes' integer x) and the pixels in
//!   their shades;
//! - [`edge`]: `PhongEdge` cases: the edge from vertex 1 to vertex 2, the normal interpolated
//!   at each row's centre line and the unit normal it is renormalised to;
//! - [`vertex_normal`]: `VertexNormal` cases: the polygons' normals and their average N_V, in
//!   an oblique view.

pub mod edge;
pub mod polygon;
pub mod span;
pub mod vertex_normal;

pub use edge::draw_phong_edge;
pub use polygon::{builtin_gouraud, builtin_phong};
pub use span::draw_gouraud_span;
pub use vertex_normal::draw_vertex_normal;

use crate::draw::palette::Rgb;
use crate::figs::num;

/// A shade as a figure colour.
pub(crate) fn colour(v: &[f64; 3]) -> Rgb {
    Rgb::from_unit(v[0], v[1], v[2])
}

/// A vector as "(x, y, z)", `d` decimals at most.
pub(crate) fn vec3(v: &[f64; 3], d: usize) -> String {
    format!("({}, {}, {})", num(v[0], d), num(v[1], d), num(v[2], d))
}

/// A number as subscript digits: 2 → ₂.
pub(crate) fn sub(k: usize) -> String {
    k.to_string().chars().map(|d| char::from_u32(0x2080 + d.to_digit(10).unwrap_or(0)).unwrap_or(d)).collect()
}

/// A number with a "+" when positive.
pub(crate) fn signed(v: f64, d: usize) -> String {
    if v > 0.0 { format!("+{}", num(v, d)) } else { num(v, d) }
}

#[cfg(test)]
pub(crate) mod tests {
    pub(crate) fn case(path: &str) -> chiaro::corpus::Case {
        chiaro::corpus::load_case(&crate::replay::corpus_root().join(path)).expect("the case loads")
    }

    #[test]
    fn every_shading_case_draws_and_its_numbers_come_from_the_trace() {
        for path in [
            "shade/phong/edge-normal-interpolation.ron",
            "shade/vertex-normal/three-polygons.ron",
            "shade/gouraud/notes-integer-start-skips-the-edge-pixel.ron",
        ] {
            let case = case(path);
            assert!(crate::figs::draw_case(&case, None).is_ok(), "{path}");
            assert!(crate::figs::draw_case(&case, Some(0)).is_ok(), "{path} at step 0");
        }
    }
}
