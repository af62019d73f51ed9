//! The plane equation Ax + By + Cz + D = 0 of a polygon, by Newell's method.
//!
//! Newell's method sums the cross products of consecutive edges projected on the coordinate
//! planes; it gives the area-weighted normal of any planar polygon, convex or not, and a
//! least-squares normal of a slightly non-planar one, without choosing three "good" vertices.
//! (Rejected: the cross product of the first two edges, which fails on a polygon whose first
//! three vertices are collinear.) Source: Sutherland, Sproull and Schumacker, "A
//! Characterization of Ten Hidden-Surface Algorithms" (1974), via Rogers, *Procedural Elements*.

use glam::DVec3;
use serde::{Deserialize, Serialize};

/// A plane `normal · p + d = 0` with a unit `normal` = (A, B, C).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Plane {
    /// (A, B, C), of unit length.
    pub normal: DVec3,
    /// D.
    pub d: f64,
}

impl Plane {
    /// The plane through `point` with the given normal; `None` for a zero or non-finite normal.
    pub(crate) fn from_point_normal(point: DVec3, normal: DVec3) -> Option<Plane> {
        let n = normal.try_normalize()?;
        Some(Plane { normal: n, d: -n.dot(point) })
    }

    /// The plane of a polygon by Newell's method, oriented by the right-hand rule (for the
    /// notes' counter-clockwise light side, the outward normal), through its first vertex: the
    /// plane of `raster::DepthPlane::from_vertices`, so the depths every method draws and the
    /// painter's side tests are of one plane. `None` when the polygon has no area (fewer than
    /// three vertices, or all collinear).
    pub fn newell(vertices: &[DVec3]) -> Option<Plane> {
        Plane::from_point_normal(*vertices.first()?, newell_normal(vertices))
    }

    /// The signed distance of `p` from the plane: positive on the side the normal points to.
    #[inline]
    pub fn signed_distance(&self, p: DVec3) -> f64 {
        self.normal.dot(p) + self.d
    }

    /// The same plane facing the other way.
    #[inline]
    pub fn flipped(&self) -> Plane {
        Plane { normal: -self.normal, d: -self.d }
    }
}

/// The relative rounding tolerance of the geometry's comparisons.
pub const SIDE_EPS: f64 = 1e-9;

/// The rounding tolerance of a point's signed distance from a plane, for magnitudes (of the
/// point's coordinates and the plane's offset) up to `scale`: `SIDE_EPS · (1 + scale)`. A point
/// within it of a plane is on it (the painter's side tests, splitting, and whether a polygon
/// is planar up to rounding).
pub fn side_tolerance(scale: f64) -> f64 {
    SIDE_EPS * (1.0 + scale)
}

/// Newell's normal: twice the polygon's vector area (zero for a degenerate polygon).
pub fn newell_normal(vertices: &[DVec3]) -> DVec3 {
    let mut n = DVec3::ZERO;
    for (i, a) in vertices.iter().enumerate() {
        let b = vertices[(i + 1) % vertices.len()];
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counter_clockwise_on_screen_faces_the_viewer_at_minus_z() {
        // Top-left, bottom-left, bottom-right: counter-clockwise as seen on a y-down screen.
        let p = Plane::newell(&[
            DVec3::new(0.0, 0.0, 5.0),
            DVec3::new(0.0, 10.0, 5.0),
            DVec3::new(10.0, 10.0, 5.0),
        ])
        .unwrap();
        assert_eq!(p.normal, DVec3::new(0.0, 0.0, -1.0));
        assert_eq!(p.signed_distance(DVec3::new(3.0, 4.0, 5.0)), 0.0, "(3, 4) lies at depth 5");
        assert!(p.signed_distance(DVec3::new(1.0, 1.0, 0.0)) > 0.0, "the viewer's side is positive");
    }

    #[test]
    fn collinear_vertices_have_no_plane() {
        assert!(Plane::newell(&[DVec3::ZERO, DVec3::X, DVec3::X * 2.0]).is_none());
        assert!(Plane::newell(&[]).is_none());
    }
}
