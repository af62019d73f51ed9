//! A split of one entry by another's plane (the two pieces' recipes) and the cut it leaves on
//! the screen: the half-plane each piece keeps of its source polygon's pixels.

use std::ops::ControlFlow;

use glam::DVec3;
use serde::{Deserialize, Serialize};

use super::{SLIVER_AREA, Sorter, plane_tolerance};
use crate::geom::{Side, newell_normal, side_tolerance, split_by_plane_within};
use crate::raster::{Visit, visit_pixels};
use crate::trace::{NoTrace, PainterStep, PieceStep, Step, Tracer};

/// A half-plane of the screen, `a x + b y + c >= 0` (or the rest of the screen when
/// `negative`): the side of a cut that a piece keeps, evaluated at pixel centres.
///
/// A centre within `tol` of the line counts as on it, and a centre on the line goes to the
/// side it would be on if moved a hair right (and a smaller hair down): the rasteriser's
/// top-left rule in another form. So the two pieces of a cut partition their polygon's
/// pixels, and pieces of *different* polygons cut along the same line (a cycle broken at the
/// line where two planes meet) never both take a centre on it, whatever the rounding.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Cut {
    /// The line's coefficient of x (pixels).
    pub a: f64,
    /// Its coefficient of y (pixels, down).
    pub b: f64,
    /// Its constant term.
    pub c: f64,
    /// How far from 0 a x + b y + c may be and still count as on the line (rounding's bound).
    pub tol: f64,
    /// Whether the piece keeps the other side, a x + b y + c < 0.
    pub negative: bool,
}

impl Cut {
    /// Whether the screen point (x, y) is on the kept side.
    #[inline]
    pub fn keeps(&self, x: f64, y: f64) -> bool {
        let f = self.a * x + self.b * y + self.c;
        let positive = if f > self.tol {
            true
        } else if f < -self.tol {
            false
        } else if self.a.abs() > 1e-12 * self.b.abs() {
            self.a > 0.0
        } else {
            self.b > 0.0
        };
        positive != self.negative
    }
}

/// Whether a piece cut by `cuts` keeps pixel (x, y): its centre (x + 0.5, y + 0.5) on the kept
/// side of every cut. The one rule the painter paints by, and tests (f) and the sliver check
/// ask.
#[inline]
pub(crate) fn keeps_pixel(cuts: &[Cut], x: u32, y: u32) -> bool {
    let (xc, yc) = (f64::from(x) + 0.5, f64::from(y) + 0.5);
    cuts.iter().all(|c| c.keeps(xc, yc))
}

impl<T: Tracer> Sorter<'_, T> {
    /// Whether a piece of `source` within `cuts` would paint a pixel: a sliver that would (a
    /// needle across a pixel centre, or a piece of a sliver polygon) is kept, or its pixels
    /// would be lost.
    fn owns_a_pixel(&self, source: usize, cuts: &[Cut]) -> bool {
        let (w, h) = (self.scene.viewport.width, self.scene.viewport.height);
        // The walk stops at the first pixel the piece keeps.
        visit_pixels(self.source(source).outline(), w, h, false, &mut NoTrace, |visit, _| match visit {
            Visit::Pixel(span, x) if keeps_pixel(cuts, x, span.y) => ControlFlow::Break(()),
            _ => ControlFlow::Continue(()),
        })
        .is_break()
    }

    /// Splits entry `x` by the plane of entry `by` if that plane cuts it; the pieces replace it.
    pub(super) fn try_split(&mut self, x: usize, by: usize) -> bool {
        let plane = self.entries[by].plane;
        let ex = &self.entries[x];
        let split = split_by_plane_within(&ex.vertices, &plane, |v| plane_tolerance(v, &plane));
        if split.side != Side::Spanning {
            return false;
        }
        self.stats.splits += 1;
        // The screen line where the cutting plane meets x's source plane: on x's plane
        // z = z0 + dz_dx·x + dz_dy·y, so the signed distance is linear in (x, y).
        let n = plane.normal;
        let dp = self.source(ex.source).depth;
        let (a, b, c) = (n.x + n.z * dp.dz_dx, n.y + n.z * dp.dz_dy, n.z * dp.z0 + plane.d);
        let (w, h) = (f64::from(self.scene.viewport.width), f64::from(self.scene.viewport.height));
        // The terms of a x + b y + c over the viewport, and of c's own sum.
        let terms = (a * w).abs() + (b * h).abs() + (n.z * dp.z0).abs() + plane.d.abs();
        let cut = Cut { a, b, c, tol: side_tolerance(terms), negative: false };
        // Q.1 is the piece on the far side of the plane from the viewer, Q.2 the near one.
        let far_is_back = self.viewer_side(&plane) >= 0.0;
        let (far, near) = if far_is_back { (&split.back, &split.front) } else { (&split.front, &split.back) };
        let pieces: Vec<(Vec<DVec3>, bool)> = [(far, far_is_back), (near, !far_is_back)]
            .into_iter()
            .map(|(recipe, negative)| (recipe.iter().map(|r| r.point(&ex.vertices)).collect(), negative))
            .collect();
        let (source, base, cuts) = (ex.source, ex.name.clone(), ex.cuts.clone());
        let by_name = self.entries[by].name.clone();
        self.remove(x);
        let mut traced = Vec::new();
        for (k, (verts, negative)) in pieces.into_iter().enumerate() {
            let name = format!("{base}.{}", k + 1);
            let area = newell_normal(&verts).length() / 2.0;
            let mut c = cuts.clone();
            c.push(Cut { negative, ..cut });
            if area < SLIVER_AREA && !self.owns_a_pixel(source, &c) {
                self.stats.slivers_dropped += 1;
                self.t.emit(|| Step::Painter(PainterStep::SliverDropped { polygon: name.clone(), area }));
                continue;
            }
            if self.t.enabled() {
                let vertices = verts.iter().map(|v| (v.x, v.y, v.z)).collect();
                traced.push(PieceStep { polygon: name.clone(), vertices });
            }
            let e = self.entry(source, name, verts, c);
            self.insert(e);
        }
        // The swapped entries are exactly those at the front of the list.
        for &f in &self.front {
            self.entries[f].swapped = false;
        }
        if self.t.enabled() {
            let normal = (n.x, n.y, n.z);
            let polygon = base;
            self.t.step(Step::Painter(PainterStep::Split {
                polygon,
                by: by_name,
                normal,
                d: plane.d,
                pieces: traced,
            }));
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pixel_is_kept_by_its_centre_on_the_kept_side_of_every_cut() {
        // x − 1 ≥ 0: pixel 0's centre 0.5 is outside, pixel 1's 1.5 inside.
        let right_of_1 = Cut { a: 1.0, b: 0.0, c: -1.0, tol: 1e-9, negative: false };
        assert!(!keeps_pixel(&[right_of_1], 0, 0));
        assert!(keeps_pixel(&[right_of_1], 1, 0));
        // The line x = 0.5 through pixel 0's centre: on it, the centre goes to the side a hair
        // right of it, the kept side of x − 0.5 ≥ 0 and not of the other piece's.
        let through_centre = Cut { a: 1.0, b: 0.0, c: -0.5, tol: 1e-9, negative: false };
        assert!(keeps_pixel(&[through_centre], 0, 7));
        assert!(!keeps_pixel(&[Cut { negative: true, ..through_centre }], 0, 7));
        // Every cut must keep it: y − 2 ≥ 0 as well rejects row 1 (centre 1.5), keeps row 2.
        let below_2 = Cut { a: 0.0, b: 1.0, c: -2.0, tol: 1e-9, negative: false };
        assert!(!keeps_pixel(&[right_of_1, below_2], 1, 1));
        assert!(keeps_pixel(&[right_of_1, below_2], 1, 2));
        // No cut: a whole polygon keeps every pixel.
        assert!(keeps_pixel(&[], 3, 3));
    }
}
