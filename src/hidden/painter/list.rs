//! The list being sorted: entries kept in a `BTreeSet` by the far end of their z-extent,
//! the swapped ones at its head, and the sweep that finds the Q a P may obscure (steps 1–2).

use std::cell::OnceCell;

use glam::{DVec2, DVec3};

use super::{Cut, Entry, Found, Key, PaintedPiece, Sorter};
use crate::trace::{PainterStep, PainterTest, Step, Tracer};

impl<T: Tracer> Sorter<'_, T> {
    fn depth_key(&self, z: f64) -> f64 {
        self.scene.depth.far_key(z)
    }

    pub(super) fn entry(&self, source: usize, name: String, vertices: Vec<DVec3>, cuts: Vec<Cut>) -> Entry {
        let (mut kmin, mut kmax) = (f64::INFINITY, f64::NEG_INFINITY);
        let (mut lo, mut hi) = (DVec2::INFINITY, DVec2::NEG_INFINITY);
        for v in &vertices {
            let k = self.depth_key(v.z);
            kmin = kmin.min(k);
            kmax = kmax.max(k);
            lo = lo.min(DVec2::new(v.x, v.y));
            hi = hi.max(DVec2::new(v.x, v.y));
        }
        let plane = self.scene.polygons[source].plane;
        Entry {
            source,
            name,
            vertices,
            plane,
            cuts,
            kmin,
            kmax,
            lo,
            hi,
            swapped: false,
            convex: OnceCell::new(),
        }
    }

    fn key(&self, i: usize) -> Key {
        let e = &self.entries[i];
        Key { kmax: e.kmax, source: e.source, seq: i }
    }

    pub(super) fn insert(&mut self, e: Entry) {
        self.entries.push(e);
        let k = self.key(self.entries.len() - 1);
        self.sorted.insert(k);
    }

    /// The head of the list: the last swapped entry, else the farthest.
    pub(super) fn head(&self) -> Option<usize> {
        self.front.last().copied().or_else(|| self.sorted.first().map(|k| k.seq))
    }

    /// Takes an entry out of the list.
    pub(super) fn remove(&mut self, i: usize) {
        if let Some(pos) = self.front.iter().rposition(|&f| f == i) {
            self.front.remove(pos);
        } else {
            let k = self.key(i);
            self.sorted.remove(&k);
        }
    }

    pub(super) fn paint(&mut self, p: usize) {
        self.remove(p);
        let e = &self.entries[p];
        self.t.emit(|| Step::Painter(PainterStep::Paint { polygon: e.name.clone() }));
        self.out.push(PaintedPiece {
            source: e.source,
            name: e.name.clone(),
            vertices: e.vertices.clone(),
            cuts: e.cuts.clone(),
        });
        self.stats.painted += 1;
    }

    pub(super) fn trace_test(&mut self, p: usize, q: usize, test: PainterTest, passed: bool, reversed: bool) {
        let n = test as usize;
        if reversed {
            self.stats.reversed_run += 1;
        } else {
            self.stats.tests_run[n] += 1;
            self.stats.tests_passed[n] += usize::from(passed);
        }
        if self.t.enabled() {
            let (p, q) = (self.entries[p].name.clone(), self.entries[q].name.clone());
            self.t.step(Step::Painter(if reversed {
                PainterStep::Reversed { p, q, test, passed }
            } else {
                PainterStep::Test { p, q, test, passed }
            }));
        }
    }

    /// Steps 2–3: the first Q (in list order) for which every test fails, if any.
    pub(super) fn find_conflict(&mut self, p: usize) -> Found {
        // The swapped entries behind P in the list, nearest the head first.
        let behind: Vec<usize> = self.front.iter().rev().copied().filter(|&f| f != p).collect();
        for q in behind {
            if !self.tests(p, q) {
                return Found::Conflict(q);
            }
        }
        // The sweep down the sorted list: Q with z_Q max >= z_P min.
        let kmin = self.entries[p].kmin;
        let mut cursor: Option<Key> = None;
        loop {
            let next = match cursor {
                None => self.sorted.first().copied(),
                Some(c) => self
                    .sorted
                    .range((std::ops::Bound::Excluded(c), std::ops::Bound::Unbounded))
                    .next()
                    .copied(),
            };
            let Some(k) = next else { return Found::Passed };
            cursor = Some(k);
            let q = k.seq;
            if q == p {
                continue;
            }
            if k.kmax < kmin {
                // Test (a) passes for this Q and every Q after it: the sweep ends.
                self.trace_test(p, q, PainterTest::A, true, false);
                return Found::Passed;
            }
            if !self.tests(p, q) {
                return Found::Conflict(q);
            }
        }
    }
}
