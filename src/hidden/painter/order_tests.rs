//! The notes' tests (a)–(f) of one pair P, Q, in order, and the plane sides (d) and (e) ask.

use super::{Entry, Sorter, plane_tolerance};
use crate::geom::{Plane, projections_overlap, side_tolerance};
use crate::trace::{PainterTest, Tracer};

impl<T: Tracer> Sorter<'_, T> {
    /// Tests (a)–(f) in order: whether one passes (Q does not obscure P).
    pub(super) fn tests(&mut self, p: usize, q: usize) -> bool {
        let (ep, eq) = (&self.entries[p], &self.entries[q]);

        let results: [(PainterTest, &dyn Fn() -> bool); 6] = [
            (PainterTest::A, &|| eq.kmax < ep.kmin),
            (PainterTest::B, &|| at_most(eq.hi.y, ep.lo.y) || at_most(ep.hi.y, eq.lo.y)),
            (PainterTest::C, &|| at_most(eq.hi.x, ep.lo.x) || at_most(ep.hi.x, eq.lo.x)),
            (PainterTest::D, &|| self.behind(ep, eq, ep.source >= eq.source)),
            (PainterTest::E, &|| self.in_front(eq, ep, ep.source >= eq.source)),
            (PainterTest::F, &|| !projections_overlap(&ep.vertices, &eq.vertices)),
        ];
        let mut outcome = Vec::with_capacity(6);
        let mut passed = false;
        for (test, run) in results {
            let ok = run();
            outcome.push((test, ok));
            if ok {
                passed = true;
                break;
            }
        }
        for (test, ok) in outcome {
            self.trace_test(p, q, test, ok, false);
        }
        passed
    }

    /// The sign of the viewer's side of a plane (0 for a plane edge-on to the screen).
    pub(super) fn viewer_side(&self, plane: &Plane) -> f64 {
        let s = plane.normal.dot(self.view);
        if s > 0.0 {
            1.0
        } else if s < 0.0 {
            -1.0
        } else {
            0.0
        }
    }

    /// Whether every vertex of `a` lies on `b`'s plane or on its far side from the viewer;
    /// for a coplanar pair, `tie` (the tie rule).
    pub(super) fn behind(&self, a: &Entry, b: &Entry, tie: bool) -> bool {
        self.one_side(a, b, -1.0, tie)
    }

    /// Whether every vertex of `a` lies on `b`'s plane or on the viewer's side of it; for a
    /// coplanar pair, `tie`.
    pub(super) fn in_front(&self, a: &Entry, b: &Entry, tie: bool) -> bool {
        self.one_side(a, b, 1.0, tie)
    }

    fn one_side(&self, a: &Entry, b: &Entry, want: f64, tie: bool) -> bool {
        let dist: Vec<(f64, f64)> =
            a.vertices.iter().map(|&v| (b.plane.signed_distance(v), plane_tolerance(v, &b.plane))).collect();
        if dist.iter().all(|(d, eps)| d.abs() <= *eps) {
            return tie;
        }
        let s = self.viewer_side(&b.plane);
        if s == 0.0 {
            return false;
        }
        dist.iter().all(|(d, eps)| want * s * d >= -eps)
    }
}

/// `a <= b` up to the rounding of the two.
fn at_most(a: f64, b: f64) -> bool {
    a <= b + side_tolerance(a.abs().max(b.abs()))
}
