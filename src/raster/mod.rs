//! Scan conversion shared by every hidden-surface and shading algorithm: which pixels a polygon
//! covers, row by row, and its depth along each span.
//!
//! **Sampling.** Pixel (i, j) is sampled at its centre (i + 0.5, j + 0.5) in screen space (x to
//! the right, y down). **Fill rule:** the top-left rule of Direct3D and of Mesa's rasteriser in
//! these coordinates: a centre exactly on an edge belongs to the polygon when the edge is a
//! left edge (the interior to its right) or a top edge (horizontal, the interior below); on a
//! right or bottom edge it does not. In scan-line terms a row's centre line y_c crosses an edge
//! when y_min <= y_c < y_max (half-open, so top edges count and bottom edges do not), and a
//! span covers the centres x_c with x_left <= x_c < x_right.
//!
//! **Exactness.** Vertices are snapped to a 1/256-pixel grid ([`SUBPIXEL_BITS`] = 8, the
//! sub-pixel precision of Direct3D 10 and Mesa) and every coverage decision is then exact
//! integer arithmetic (i128 in the general path, so no vertex position can overflow it). Two
//! polygons that share an edge therefore agree on which side of it every centre lies: a pixel
//! of the shared edge is written exactly once, and a mesh that tiles the viewport writes every
//! pixel exactly once (`tests/properties/raster.rs`). The positions reported to shading (the
//! parameter t and the x of a crossing) are computed from the unsnapped f64 vertices.
//!
//! **Concave polygons: spans, not triangles.** A row's crossings are sorted and paired by the
//! even–odd (parity) rule of the classic ordered-edge-list scan conversion (Rogers,
//! *Procedural Elements for Computer Graphics*, §2.11), so a concave polygon gives several spans
//! on a row, and a self-intersecting one is filled by parity. Rejected: triangulating with
//! spade's constrained Delaunay triangulation. It needs a triangulation per polygon (and one
//! per piece the painter's algorithm splits off), adds internal edges that shading would have
//! to interpolate across — Gouraud over the triangles of a quadrilateral is not the notes'
//! scan-line interpolation down the polygon's own edges — and its constraint edges are not
//! exact on the snapped grid. Spans keep the polygon's edges as the only edges.
//!
//! **One rule, three uses.** [`Outline::covers`] answers for a single pixel by the same
//! crossings and the same parity, so Warnock's pixel-level decisions, the painter's paint pass
//! and the z-buffer agree pixel for pixel. The fast z-buffer's triangle path walks the same
//! crossings incrementally and gives the same pixels.
//!
//! **Depth** ([`depth`]): every method, the traced z-buffer and the fast path alike, evaluates
//! the plane at the pixel centre; the notes' incremental z(x + 1) = z(x) − A/C along a span
//! gives the same to rounding (a test checks they agree).
//!
//! Limits: vertices further than 2^32 pixels from the origin are clamped there (the fixed-point
//! range), which would change the polygon; validation refuses such a vertex on any polygon that
//! reaches the viewport ([`crate::scene::MAX_SCREEN_COORDINATE`]), so only polygons wholly off
//! the screen are ever clamped, and they stay off it. No anti-aliasing (one sample per pixel).

pub mod depth;
pub(crate) mod outline;
mod span;
pub(crate) mod triangle;
mod walk;

pub use crate::trace::SpanEnd;
pub use depth::DepthPlane;
pub use outline::{Outline, SUBPIXEL_BITS, snap};
pub(crate) use span::for_each_span_in;
pub use span::{Span, covers, for_each_span, spans};
pub use walk::{Fragment, OwnColour, Shader, Shading, Visit, visit_pixels, walk};
pub(crate) use walk::{Window, each_pixel, each_pixel_in, visit_pixels_in};
