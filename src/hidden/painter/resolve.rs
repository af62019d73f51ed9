//! Step 3b: every test failed for Q — swap the pair (notes (10)–(11)), or split one of them.

use super::Sorter;
use crate::trace::{PainterStep, PainterTest, Step, Tracer};

impl<T: Tracer> Sorter<'_, T> {
    /// Step 3b: every test failed for Q.
    pub(super) fn resolve(&mut self, p: usize, q: usize) {
        if !self.entries[q].swapped {
            // Notes (10)-(11): can Q be painted before P?
            let (ep, eq) = (&self.entries[p], &self.entries[q]);
            let d = self.behind(eq, ep, eq.source >= ep.source);
            let e = !d && self.in_front(ep, eq, eq.source >= ep.source);
            self.trace_test(p, q, PainterTest::D, d, true);
            if !d {
                self.trace_test(p, q, PainterTest::E, e, true);
            }
            if d || e {
                return self.swap(p, q);
            }
        }
        if self.stats.splits >= self.bound {
            if !self.stats.split_bound_reached {
                self.stats.split_bound_reached = true;
                let splits = self.stats.splits;
                self.t.emit(|| Step::Painter(PainterStep::SplitBoundReached { splits }));
            }
            return self.paint(p);
        }
        // Split Q by P's plane; else P by Q's plane; else Q by the plane of a swapped entry.
        if self.try_split(q, p) || self.try_split(p, q) {
            return;
        }
        if !self.entries[q].swapped {
            // No plane of the pair cuts either: try the order Q, P.
            return self.swap(p, q);
        }
        // A cycle through the swapped chain: any member (or Q) cut by another's plane.
        let mut chain: Vec<usize> = self.front.clone();
        chain.push(q);
        for &x in &chain {
            for &y in &chain {
                if x != y && self.try_split(x, y) {
                    return;
                }
            }
        }
        self.stats.unresolved += 1;
        if self.t.enabled() {
            let (p, q) = (self.entries[p].name.clone(), self.entries[q].name.clone());
            self.t.step(Step::Painter(PainterStep::Unresolved { p, q }));
        }
        self.paint(p)
    }

    fn swap(&mut self, p: usize, q: usize) {
        self.remove(q);
        self.entries[q].swapped = true;
        self.front.push(q);
        self.stats.swaps += 1;
        if self.t.enabled() {
            let (p, q) = (self.entries[p].name.clone(), self.entries[q].name.clone());
            self.t.step(Step::Painter(PainterStep::Swap { p, q }));
        }
    }
}
