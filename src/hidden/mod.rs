//! Hidden-surface removal (notes, Hidden Surfaces): back-face detection and the depth buffer,
//! one algorithm per file, each traced.
//!
//! **One tie rule for every method.** Where two polygons have the same depth at a pixel centre,
//! the polygon listed first in the scene wins. The z-buffer gets this from its strict
//! comparison (the first polygon is drawn first, and an equal depth does not replace it); the
//! painter's and Warnock's algorithms follow the same rule, so the three give identical id
//! buffers.

pub mod auto;
pub mod backface;
pub(crate) mod deferred;
pub(crate) mod drawn;
pub mod frame;
pub mod painter;
pub mod warnock;
pub mod zbuffer;
