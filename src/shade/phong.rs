//! Phong shading: normal-vector interpolation (notes, Phong Shading; Bui Tuong Phong,
//! "Illumination for computer generated pictures", CACM 1975).
//!
//! 1. the unit normal at each vertex, as for Gouraud;
//! 2. the normals interpolated down each **Edge** by the notes'
//!    N = (y − y₂)/(y₁ − y₂)·N₁ + (y₁ − y)/(y₁ − y₂)·N₂, then incrementally along each **Span**
//!    ([`super::interpolate`]); the surface point and the colour are walked the same way;
//! 3. at every pixel the interpolated normal is renormalised (**PhongPixel**) and the
//!    illumination model applied to it.
//!
//! Why renormalise: a linear blend of unit vectors is shorter than unit between them (by
//! cos(θ/2) half-way between normals θ apart), which dims the diffuse term and, through the
//! exponent n, the highlight far more; [`crate::lab::shade_accuracy`] measures the loss.
//!
//! Limits: the normal is interpolated in screen space, not perspective-correct (the notes'
//! scan-line form; with a camera's perspective the error grows with depth range).
//!
//! Rejected: interpolating the normal's angles (spherical) — exact for arcs but two
//! transcendental calls per pixel, where renormalising costs one square root.

use std::ops::{Add, Mul, Sub};

use glam::DVec3;

use super::interpolate::{PolygonWalk, Shown};
use super::stage::ShadePolygon;
use crate::trace::{ShadeStep, Step, Tracer};

/// What Phong shading walks over a polygon: the normal, the surface point, the colour.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Attributes {
    /// The interpolated normal (not unit).
    pub n: DVec3,
    /// The surface point (screen space).
    pub p: DVec3,
    /// The surface colour.
    pub c: DVec3,
}

impl Add for Attributes {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Attributes { n: self.n + o.n, p: self.p + o.p, c: self.c + o.c }
    }
}

impl Sub for Attributes {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Attributes { n: self.n - o.n, p: self.p - o.p, c: self.c - o.c }
    }
}

impl Mul<f64> for Attributes {
    type Output = Self;
    #[inline]
    fn mul(self, k: f64) -> Self {
        Attributes { n: self.n * k, p: self.p * k, c: self.c * k }
    }
}

impl Shown for Attributes {
    /// The trace shows the normal.
    #[inline]
    fn shown(&self) -> [f64; 3] {
        self.n.to_array()
    }
}

/// Step 1's normals (unit, from the polygon) with the points and colours, to be walked (step 2).
pub fn phong(polygon: &ShadePolygon<'_>) -> PolygonWalk<Attributes> {
    let vertices: Vec<(f64, Attributes)> = (0..polygon.vertices.len())
        .map(|i| {
            let p = polygon.vertices[i];
            (p.y, Attributes { n: polygon.normals[i], p, c: polygon.colours[i] })
        })
        .collect();
    PolygonWalk::new(polygon.index, vertices)
}

/// Step 3's renormalisation at pixel (x, y): the unit normal, or `None` for a zero normal
/// (opposite vertex normals can cancel), which the model then treats as unlit (ambient only).
#[inline]
pub fn renormalise<T: Tracer>(x: i64, y: i64, n: DVec3, t: &mut T) -> DVec3 {
    let length = n.length();
    let unit = if length > 0.0 { n / length } else { DVec3::ZERO };
    t.emit(|| {
        Step::Shade(ShadeStep::PhongPixel {
            x,
            y,
            interpolated: n.to_array(),
            length,
            normal: unit.to_array(),
        })
    });
    unit
}
