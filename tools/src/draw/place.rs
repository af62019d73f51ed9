//! Label placement: a label goes to the best of a few candidate places, one that stays inside
//! its area and overlaps no text or mark already placed, and among those the one that hides
//! the least of the data under it (a cost the figure gives, e.g. the cells a test samples).
//!
//! Candidates are few (a dozen or so per label) and labels are placed one at a time, each
//! joining the taken boxes of the next: greedy, and enough for figures with a handful of
//! labels.
//!
//! Rejected: a global optimisation over all labels at once (simulated annealing, as map
//! labellers do): figures have two to five labels, and a greedy choice in a fixed order keeps
//! the same figure for the same input, which the golden PNGs need.

/// An axis-aligned box in canvas pixels, [x0, x1) × [y0, y1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// The left edge.
    pub x0: f32,
    /// The top edge.
    pub y0: f32,
    /// The right edge.
    pub x1: f32,
    /// The bottom edge.
    pub y1: f32,
}

impl Bounds {
    /// The box from (x0, y0) to (x1, y1), the corners in either order.
    pub fn new(x0: f32, y0: f32, x1: f32, y1: f32) -> Bounds {
        Bounds { x0: x0.min(x1), y0: y0.min(y1), x1: x0.max(x1), y1: y0.max(y1) }
    }

    /// The square of half-side `r` around `centre` (a disc's or a dot's box).
    pub fn around(centre: (f32, f32), r: f32) -> Bounds {
        Bounds::new(centre.0 - r, centre.1 - r, centre.0 + r, centre.1 + r)
    }

    /// Whether the two boxes share any area (touching edges do not).
    pub fn overlaps(&self, o: &Bounds) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }

    /// The area the two boxes share, in square pixels.
    pub fn overlap_area(&self, o: &Bounds) -> f32 {
        let w = (self.x1.min(o.x1) - self.x0.max(o.x0)).max(0.0);
        let h = (self.y1.min(o.y1) - self.y0.max(o.y0)).max(0.0);
        w * h
    }

    /// Whether the point lies in the box.
    pub fn contains(&self, p: (f32, f32)) -> bool {
        (self.x0..self.x1).contains(&p.0) && (self.y0..self.y1).contains(&p.1)
    }

    /// Whether the box lies wholly inside `area`.
    pub fn within(&self, area: &Bounds) -> bool {
        self.x0 >= area.x0 && self.y0 >= area.y0 && self.x1 <= area.x1 && self.y1 <= area.y1
    }

    /// The box grown by `by` pixels on every side (shrunk for a negative `by`, never past its
    /// middle).
    pub fn grow(&self, by: f32) -> Bounds {
        let (cx, cy) = ((self.x0 + self.x1) / 2.0, (self.y0 + self.y1) / 2.0);
        Bounds::new(
            (self.x0 - by).min(cx),
            (self.y0 - by).min(cy),
            (self.x1 + by).max(cx),
            (self.y1 + by).max(cy),
        )
    }
}

/// The index of the best of `candidates`: among those inside `area` that overlap nothing in
/// `taken`, the one of least `cost`, the earliest among equals (so candidates go in order of
/// preference). `None` when every candidate leaves the area or overlaps something: the caller
/// then says what it falls back to.
pub fn best(
    candidates: &[Bounds],
    taken: &[Bounds],
    area: &Bounds,
    cost: impl Fn(&Bounds) -> usize,
) -> Option<usize> {
    candidates
        .iter()
        .enumerate()
        .filter(|(_, b)| b.within(area) && !taken.iter().any(|t| t.overlaps(b)))
        .map(|(i, b)| (cost(b), i))
        .min()
        .map(|(_, i)| i)
}

/// The places for a label beside the segment `a`–`b`, in order of preference: above, below,
/// right and left of its middle, then of points nearer its ends (anchor and alignment).
pub fn beside_segment(a: (f32, f32), b: (f32, f32)) -> Vec<(f32, f32, super::Align)> {
    beside_segment_by(a, b, 1.0)
}

/// [`beside_segment`] with its gaps to the segment `scale` times as wide (farther places, for
/// when the near ones are taken).
pub fn beside_segment_by(a: (f32, f32), b: (f32, f32), scale: f32) -> Vec<(f32, f32, super::Align)> {
    use super::Align;
    let (up, side) = (20.0 * scale, 14.0 * scale);
    let mut places = Vec::new();
    for t in [0.5, 0.35, 0.65, 0.2, 0.8] {
        let p = (a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t);
        places.extend([
            (p.0, p.1 - up, Align::Centre),
            (p.0, p.1 + up, Align::Centre),
            (p.0 + side, p.1, Align::Left),
            (p.0 - side, p.1, Align::Right),
        ]);
    }
    places
}

/// Whether the segment `a`–`b` passes through the inside of box `within` (by more than half a
/// pixel: a segment that only touches it does not).
pub fn crosses(a: (f32, f32), b: (f32, f32), within: &Bounds) -> bool {
    if within.x1 <= within.x0 || within.y1 <= within.y0 {
        return false;
    }
    super::view::clip_segment(a, b, (within.x0, within.y0, within.x1, within.y1))
        .is_some_and(|(p, q)| (p.0 - q.0).abs() + (p.1 - q.1).abs() > 0.5)
}

/// Points every `step` pixels along the part of the segment `a`–`b` inside `within` (the
/// area labels are placed in), both ends of that part included: a line's marks for a cost (how
/// much of it a label would hide) or, as small boxes, for `taken`. Clipping first keeps the
/// count to the area's size, however far off the canvas the segment runs (a vertex at 10⁷).
pub fn along(a: (f32, f32), b: (f32, f32), step: f32, within: &Bounds) -> Vec<(f32, f32)> {
    let Some((a, b)) = super::view::clip_segment(a, b, (within.x0, within.y0, within.x1, within.y1)) else {
        return Vec::new();
    };
    let len = (b.0 - a.0).hypot(b.1 - a.1);
    let n = (len / step.max(1.0)).ceil().max(1.0) as usize;
    (0..=n)
        .map(|k| {
            let t = k as f32 / n as f32;
            (a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cheapest_free_candidate_inside_the_area_wins() {
        let area = Bounds::new(0.0, 0.0, 100.0, 100.0);
        let taken = [Bounds::new(0.0, 0.0, 50.0, 50.0)];
        let cands = [
            Bounds::new(10.0, 10.0, 30.0, 20.0),  // on the taken box
            Bounds::new(90.0, 90.0, 120.0, 95.0), // leaves the area
            Bounds::new(60.0, 10.0, 80.0, 20.0),  // free, cost 2
            Bounds::new(60.0, 60.0, 80.0, 70.0),  // free, cost 1
            Bounds::new(10.0, 60.0, 30.0, 70.0),  // free, cost 1, later
        ];
        let cost = |b: &Bounds| if b.y0 < 50.0 { 2 } else { 1 };
        assert_eq!(best(&cands, &taken, &area, cost), Some(3));
        assert_eq!(best(&cands[..2], &taken, &area, cost), None);
        // Touching is not overlapping.
        assert!(!Bounds::new(50.0, 0.0, 60.0, 10.0).overlaps(&taken[0]));
        assert!(Bounds::new(49.0, 0.0, 60.0, 10.0).overlaps(&taken[0]));
        assert_eq!(Bounds::new(40.0, 45.0, 60.0, 70.0).overlap_area(&taken[0]), 50.0);
        assert_eq!(Bounds::new(50.0, 0.0, 60.0, 10.0).overlap_area(&taken[0]), 0.0);
    }

    #[test]
    fn boxes_grow_and_points_run_along_a_segment() {
        let b = Bounds::around((10.0, 10.0), 2.0).grow(1.0);
        assert_eq!(b, Bounds::new(7.0, 7.0, 13.0, 13.0));
        // Shrinking stops at the middle.
        assert_eq!(b.grow(-10.0), Bounds::new(10.0, 10.0, 10.0, 10.0));
        let area = Bounds::new(0.0, 0.0, 100.0, 100.0);
        let pts = along((0.0, 0.0), (10.0, 0.0), 4.0, &area);
        assert_eq!(pts.len(), 4);
        assert_eq!((pts[0], pts[3]), ((0.0, 0.0), (10.0, 0.0)));
        assert_eq!(along((1.0, 1.0), (1.0, 1.0), 4.0, &area), vec![(1.0, 1.0), (1.0, 1.0)]);
        // Only the part inside the area: 100 px of a line 10⁷ px long, in 25 steps of 4.
        let pts = along((50.0, 0.0), (50.0, 1e7), 4.0, &area);
        assert_eq!(pts.len(), 26);
        assert_eq!((pts[0], pts[25]), ((50.0, 0.0), (50.0, 100.0)));
        assert!(along((-5.0, -1.0), (1e7, -1.0), 4.0, &area).is_empty());
    }
}
