//! The notes' tests (a)–(f) of one pair P, Q, in order, and the plane sides (d) and (e) ask.

use std::ops::ControlFlow;

use super::cut::keeps_pixel;
use super::{Entry, Sorter, plane_tolerance};
use crate::geom::{Plane, projections_overlap_convex, side_tolerance};
use crate::raster::{Visit, Window, visit_pixels_in};
use crate::trace::{NoTrace, PainterTest, Tracer};

impl<T: Tracer> Sorter<'_, T> {
    /// Tests (a)–(f) in order: whether one passes (Q does not obscure P).
    pub(super) fn tests(&mut self, p: usize, q: usize) -> bool {
        let (ep, eq) = (&self.entries[p], &self.entries[q]);

        let results: [(PainterTest, &dyn Fn() -> bool); 6] = [
            (PainterTest::A, &|| eq.kmax < ep.kmin),
            (PainterTest::B, &|| {
                (at_most(eq.hi.y, ep.lo.y) || at_most(ep.hi.y, eq.lo.y))
                    && self.no_shared_pixel_if_close(ep, eq, (ep.lo.y - eq.hi.y).max(eq.lo.y - ep.hi.y))
            }),
            (PainterTest::C, &|| {
                (at_most(eq.hi.x, ep.lo.x) || at_most(ep.hi.x, eq.lo.x))
                    && self.no_shared_pixel_if_close(ep, eq, (ep.lo.x - eq.hi.x).max(eq.lo.x - ep.hi.x))
            }),
            (PainterTest::D, &|| self.behind(ep, eq, ep.source >= eq.source)),
            (PainterTest::E, &|| self.in_front(eq, ep, ep.source >= eq.source)),
            (PainterTest::F, &|| {
                !projections_overlap_convex(&ep.vertices, &eq.vertices, || ep.is_convex(), || eq.is_convex())
                    && !self.share_a_pixel(ep, eq)
            }),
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

    /// For extents apart by `gap` (negative: overlapping within the tolerance): whether no
    /// pixel is shared, asked only when the gap is too small to settle it. Extents that touch
    /// (the pieces of a cut, a polygon ending on the row another starts on) can both paint the
    /// centres on the line where they meet (the fuzzer's seed 433555: a cut piece ending at
    /// y = 3.5000000025, another polygon's top edge at y = 3.5, on row 3's centre line); a gap
    /// wider than the snap of both outlines (1/256 pixel each) leaves no centre to share.
    fn no_shared_pixel_if_close(&self, a: &Entry, b: &Entry, gap: f64) -> bool {
        gap > 2.0 / f64::from(1u32 << crate::raster::SUBPIXEL_BITS) || !self.share_a_pixel(a, b)
    }

    /// Whether some pixel centre is painted by both entries (each paints its source polygon's
    /// pixels, the rasteriser's coverage, on its side of its cuts). Projections that do not
    /// overlap can still share a pixel: where they touch, the top-left rule can give a centre on
    /// the boundary to both (a vertex of one on an edge of the other: the fuzzer's seed 288450),
    /// and the 1/256-pixel snap can move an edge over a centre. So test (f) passes only when
    /// no pixel is shared, and then the order of the two cannot show.
    fn share_a_pixel(&self, a: &Entry, b: &Entry) -> bool {
        let (w, h) = (self.scene.viewport.width, self.scene.viewport.height);
        // The pieces' boxes, widened by a pixel for the snap, bound the pixels both can paint.
        let bound = |lo: f64, hi: f64, size: u32| {
            let clip = |v: f64| v.clamp(0.0, f64::from(size)) as u32;
            clip(lo.floor() - 1.0)..clip(hi.ceil() + 1.0)
        };
        let window = Window {
            columns: bound(a.lo.x.max(b.lo.x), a.hi.x.min(b.hi.x), w),
            rows: bound(a.lo.y.max(b.lo.y), a.hi.y.min(b.hi.y), h),
        };
        if window.columns.is_empty() || window.rows.is_empty() {
            return false;
        }
        let mut first = Vec::new();
        let outline = self.source(a.source).outline();
        let _ = visit_pixels_in(outline, window.clone(), false, &mut NoTrace, |visit, _| {
            if let Visit::Span(s) = visit {
                first.push((s.y, s.x_first, s.x_last));
            }
            ControlFlow::Continue(())
        });
        if first.is_empty() {
            return false;
        }
        // The walk over b's pixels stops at the first that a's spans on its row hold too and
        // both pieces keep.
        let mut row: &[(u32, u32, u32)] = &[];
        let outline = self.source(b.source).outline();
        visit_pixels_in(outline, window, false, &mut NoTrace, |visit, _| match visit {
            Visit::Span(s) => {
                let from = first.partition_point(|f| f.0 < s.y);
                let to = from + first[from..].iter().take_while(|f| f.0 == s.y).count();
                row = &first[from..to];
                ControlFlow::Continue(())
            }
            Visit::Pixel(s, x)
                if row.iter().any(|&(_, x0, x1)| (x0..=x1).contains(&x))
                    && keeps_pixel(&a.cuts, x, s.y)
                    && keeps_pixel(&b.cuts, x, s.y) =>
            {
                ControlFlow::Break(())
            }
            Visit::Pixel(..) => ControlFlow::Continue(()),
        })
        .is_break()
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
