//! Geometry shared by the hidden-surface and shading algorithms: plane equations, polygon
//! measures, and splitting a polygon by a plane.
//!
//! Coordinates are screen space unless a function says otherwise: x to the right, y down, z the
//! depth. The frame is right-handed (x × y = z), so with the viewer at −z (`NearIsSmall`) a
//! polygon that the viewer sees drawn counter-clockwise has a Newell normal pointing towards the
//! viewer: the notes' "light side" rule makes the Newell normal the outward normal.

mod area;
mod overlap;
mod plane;
mod polygon;
mod simple;
mod split;
mod triangulate;

pub use area::{AreaPolygon, PixelArea};
pub use overlap::{Rect, Relation, projections_overlap};
pub(crate) use overlap::{is_convex_xy, projections_overlap_convex};
pub use plane::{Plane, SIDE_EPS, newell_normal, side_tolerance};
pub use polygon::{bounds, centroid, signed_area_xy, xy};
pub use simple::{EdgesMeet, self_intersection};
pub use split::{PieceVertex, Side, Split};
pub(crate) use split::{split_by_plane, split_by_plane_within};
pub use triangulate::triangulate_xy;
