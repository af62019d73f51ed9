//! Depth along a span (notes, Depth Buffer (Z-Buffer): "calculate the depth f_z(x, y) at that
//! pixel").
//!
//! From the plane Ax + By + Cz + D = 0, z = −(Ax + By + D)/C. Along a row, one pixel to the
//! right changes z by −A/C, so the notes' scan line needs one addition per pixel:
//! z(x + 1) = z(x) − A/C ([`DepthPlane::incremental`]). Every method decides by the plane
//! evaluated directly at each centre ([`DepthPlane::at_pixel`]), so no two decide a depth
//! differently: a carried `z += dz` chain is a serial dependency that cannot be vectorised,
//! and it accumulates one rounding per pixel (a test bounds the difference).

use glam::DVec3;

use super::Span;
use crate::geom::newell_normal;

/// The depth z = z0 + dz_dx·x + dz_dy·y of a plane over the screen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DepthPlane {
    /// −A/C: the change of z one pixel to the right.
    pub dz_dx: f64,
    /// −B/C: the change of z one row down.
    pub dz_dy: f64,
    /// −D/C: z at the screen origin.
    pub z0: f64,
}

impl DepthPlane {
    /// The depth of the plane of a polygon's vertices, from its raw Newell normal (A, B, C)
    /// (not normalised, so a normal with small integer components gives exact coefficients)
    /// and its first vertex: dz_dx = −A/C, dz_dy = −B/C, z0 = z₀ + (A·x₀ + B·y₀)/C. Every
    /// hidden-surface method takes its depths from here, so equal depths are equal bits and
    /// the tie rule decides alike. `None` when the polygon is edge-on to the screen (C = 0:
    /// seen as a line, it has no depth over an area), has no vertex, or is so nearly edge-on
    /// that a coefficient is not finite.
    pub fn from_vertices(vertices: &[DVec3]) -> Option<DepthPlane> {
        let n = newell_normal(vertices);
        let v = *vertices.first()?;
        if n.z == 0.0 {
            return None;
        }
        let p = DepthPlane { dz_dx: -n.x / n.z, dz_dy: -n.y / n.z, z0: v.z + (n.x * v.x + n.y * v.y) / n.z };
        (p.dz_dx.is_finite() && p.dz_dy.is_finite() && p.z0.is_finite()).then_some(p)
    }

    /// z at the screen point (x, y), as (z0 + dz_dy·y) + dz_dx·x: the row's part first, so the
    /// fast path, which computes it once per row, gets the same bits.
    #[inline]
    pub fn at(&self, x: f64, y: f64) -> f64 {
        self.row(y) + self.dz_dx * x
    }

    /// z0 + dz_dy·y, the part of z that is constant along a row.
    #[inline]
    pub(crate) fn row(&self, y: f64) -> f64 {
        self.z0 + self.dz_dy * y
    }

    /// z at the centre of pixel (i, j), evaluated directly on the plane.
    #[inline]
    pub fn at_pixel(&self, i: u32, j: u32) -> f64 {
        self.at(f64::from(i) + 0.5, f64::from(j) + 0.5)
    }

    /// The notes' incremental depths along a span: z at the first centre from the plane, then
    /// z(x + 1) = z(x) − A/C; yields (x, z) for every pixel of the span.
    pub fn incremental(&self, span: &Span) -> impl Iterator<Item = (u32, f64)> + use<> {
        let dz = self.dz_dx;
        let mut z = self.at_pixel(span.x_first, span.y);
        span.xs().map(move |x| {
            let here = z;
            z += dz;
            (x, here)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Plane;
    use crate::raster::spans;

    #[test]
    fn incremental_depth_agrees_with_direct_evaluation_along_a_long_sloped_span() {
        let tri = [DVec3::new(0.0, 0.0, 1.0), DVec3::new(0.0, 4.0, 1.5), DVec3::new(4000.0, 2.0, 1000.25)];
        let plane = Plane::newell(&tri).unwrap();
        let depth = DepthPlane::from_vertices(&tri).unwrap();
        let mut tested = 0;
        for span in spans(&tri, 4096, 8) {
            for (x, z) in depth.incremental(&span) {
                let direct = depth.at_pixel(x, span.y);
                // One rounding per step of a sum of up to 4000 terms of size ~1000.
                assert!((z - direct).abs() <= 1e-9 * direct.abs().max(1.0), "x {x}: {z} vs {direct}");
                // And both lie on the plane through the vertices.
                let p = DVec3::new(f64::from(x) + 0.5, f64::from(span.y) + 0.5, direct);
                assert!(plane.signed_distance(p).abs() < 1e-9);
                tested += 1;
            }
        }
        assert!(tested > 4000, "the triangle covers its spans ({tested})");
    }

    #[test]
    fn a_plane_with_a_small_integer_normal_has_exact_depths() {
        // z = 3.5 − y: Newell normal (0, 24, 24), so dz_dy = −1 exactly and z(row 0) = 3.
        let quad = [
            DVec3::new(0.0, 0.0, 3.5),
            DVec3::new(3.0, 0.0, 3.5),
            DVec3::new(3.0, 4.0, -0.5),
            DVec3::new(0.0, 4.0, -0.5),
        ];
        let d = DepthPlane::from_vertices(&quad).unwrap();
        assert_eq!((d.dz_dx, d.dz_dy, d.z0), (-0.0, -1.0, 3.5));
        assert_eq!([0, 1, 2, 3].map(|j| d.at_pixel(1, j)), [3.0, 2.0, 1.0, 0.0]);
    }

    #[test]
    fn an_edge_on_plane_has_no_depth() {
        let edge_on = [DVec3::new(1.0, 0.0, 0.0), DVec3::new(1.0, 4.0, 0.0), DVec3::new(1.0, 0.0, 5.0)];
        assert_eq!(DepthPlane::from_vertices(&edge_on), None);
        assert_eq!(DepthPlane::from_vertices(&[]), None);
    }
}
