//! Shading (notes, "Halftone Shading", "Gouraud shading", "Phong Shading"): how an intensity
//! becomes pixels.
//!
//! Interpolated shading: [`flat`], [`gouraud`], [`phong`], over [`interpolate`] (the notes'
//! incremental edge and span walks) with [`vertex_normal`] (the notes' N_V), run as a stage of
//! a renderer through [`stage`] (as every hidden-surface method's colour stage, [`renderer`]);
//! [`auto`] chooses one per polygon (the automatic shading choice). The lab measures them:
//! [`crate::lab::shade_accuracy`] on a tessellated sphere, [`crate::lab::teapot_shading`] on
//! Newell's teapot.
//!
//! Halftoning: [`halftone`] (the notes' 2×2 and 3×3 pixel patterns), [`dither`] (ordered
//! dither, Bayer 2×2/4×4/8×8), [`error_diffusion`] (Floyd–Steinberg), chosen by name through
//! [`BilevelMethod`], measured by [`crate::lab::halftone_quality`] on
//! [`crate::lab::test_images`]. Images: [`GreyImage`] (intensities in [0, 1]) and
//! [`BilevelImage`] (on/off), in [`image`].

pub mod auto;
pub mod bilevel;
pub mod dither;
pub mod error_diffusion;
pub mod flat;
pub mod gouraud;
pub mod halftone;
pub mod image;
pub mod interpolate;
pub mod phong;
pub mod prepare;
pub mod renderer;
pub mod stage;
pub mod vertex_normal;

/// A shading method: the one type the trace and the renderers share.
pub use crate::trace::ShadingMethod as Method;
pub use bilevel::{BilevelMethod, UnknownMethod};
pub use halftone::{CellSize, Layout};
pub use image::{BilevelImage, GreyImage, ImageError, PixelGrid};
pub use prepare::Shading;
pub use renderer::StageShader;
pub use stage::{PolygonShader, ShadePolygon, SpanEdges, SpanShader, shade_pixels};
pub use vertex_normal::{Mesh, vertex_normals};
