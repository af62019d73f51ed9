//! Whether a polygon is simple: no two of its edges meet, except consecutive edges at the
//! vertex they share. A self-intersecting polygon (a bow-tie, a pentagram) has no inside that
//! every method would agree on, and its Newell plane weighs its loops against each other, so
//! the scene refuses it.
//!
//! The test is the sweep of Shamos and Hoey ("Geometric intersection problems", 1976;
//! de Berg et al., *Computational Geometry*, §2.1): sweep a vertical line from left to right;
//! the edges it crosses are kept in their vertical order, and two edges can first meet only
//! after they become neighbours in that order, so each edge is tested against its neighbours
//! when it enters and its neighbours against each other when it leaves. O(n log n) for n
//! vertices, where testing every pair is O(n²) (a 100 000-vertex polygon is 5·10⁹ pairs).
//! Touching counts as meeting (a vertex on another edge, a vertex used twice), and so do two
//! consecutive edges that run back over each other.
//!
//! The polygon is tested in its projection on the coordinate plane most nearly parallel to its
//! own (the largest component of its Newell normal), where a planar polygon keeps its shape.
//! Consecutive repeated vertices are one vertex (an edge of no length is no edge).

use std::cmp::Ordering;
use std::collections::BTreeSet;

use glam::{DVec2, DVec3};

use super::newell_normal;

/// Two edges of a polygon that meet, each by the index of its first vertex (edge k runs from
/// vertex k to the next distinct vertex).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EdgesMeet {
    /// The first vertex of the edge earlier in the polygon.
    pub first: usize,
    /// The first vertex of the later edge.
    pub second: usize,
}

/// The first pair of edges found to meet, if the polygon is not simple. A polygon of no area
/// (every vertex on a line) is tested in each coordinate plane and reported only where two
/// edges cross properly, so that a straight polygon is not called self-intersecting.
pub fn self_intersection(vertices: &[DVec3]) -> Option<EdgesMeet> {
    let n = newell_normal(vertices).abs();
    let planes: &[[usize; 2]] = if n.max_element().partial_cmp(&0.0) != Some(Ordering::Greater) {
        &[[0, 1], [1, 2], [2, 0]]
    } else if n.z >= n.x && n.z >= n.y {
        &[[0, 1]]
    } else if n.x >= n.y {
        &[[1, 2]]
    } else {
        &[[2, 0]]
    };
    let flat = planes.len() > 1;
    planes.iter().find_map(|&[u, v]| {
        if let [a, b, c] = vertices
            && triangle_is_simple([a, b, c].map(|p| DVec2::new(p[u], p[v])))
        {
            return None;
        }
        let points: Vec<(DVec2, usize)> =
            vertices.iter().enumerate().map(|(i, p)| (DVec2::new(p[u], p[v]), i)).collect();
        let found = meeting_edges(&points)?;
        (!flat || found.proper).then_some(found.edges)
    })
}

/// A triangle of three different corners, every pair of its edges consecutive: the sweep can
/// find only two edges that run back over each other at a corner, so without such a corner it
/// finds nothing (asked first, it spares a triangle the sweep's allocations, which were most of
/// the validation of a scene of triangles: BENCHMARKS.md, the command line).
fn triangle_is_simple(p: [DVec2; 3]) -> bool {
    let runs_back = |shared: DVec2, before: DVec2, after: DVec2| {
        orient(shared, before, after) == 0.0 && (before - shared).dot(after - shared) > 0.0
    };
    p[0] != p[1]
        && p[1] != p[2]
        && p[2] != p[0]
        && (0..3).all(|k| !runs_back(p[k], p[(k + 2) % 3], p[(k + 1) % 3]))
}

/// Twice the signed area of (a, b, c).
fn orient(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    (b - a).perp_dot(c - a)
}

/// `p` before `q` left to right, then bottom to top.
fn lex(p: DVec2, q: DVec2) -> Ordering {
    p.x.total_cmp(&q.x).then(p.y.total_cmp(&q.y))
}

/// An edge of the compacted polygon, its ends ordered left to right.
#[derive(Debug, Clone, Copy)]
struct Segment {
    left: DVec2,
    right: DVec2,
    /// Its position in the compacted polygon.
    k: usize,
}

impl Segment {
    /// Which of the two lies above the other where both are crossed by the sweep line, for
    /// segments that do not meet: asked at the later one's left end.
    fn order(&self, other: &Segment) -> Ordering {
        if self.k == other.k {
            return Ordering::Equal;
        }
        if lex(self.left, other.left) == Ordering::Greater {
            return other.order(self).reverse();
        }
        let side = |p: DVec2| orient(self.left, self.right, p);
        let s = side(other.left);
        let s = if s == 0.0 { side(other.right) } else { s };
        if s > 0.0 {
            Ordering::Less
        } else if s < 0.0 {
            Ordering::Greater
        } else {
            self.k.cmp(&other.k)
        }
    }
}

/// A segment in the sweep's status, ordered bottom to top.
#[derive(Debug, Clone, Copy)]
struct Status(Segment);

impl PartialEq for Status {
    fn eq(&self, o: &Self) -> bool {
        self.0.k == o.0.k
    }
}
impl Eq for Status {}
impl Ord for Status {
    fn cmp(&self, o: &Self) -> Ordering {
        self.0.order(&o.0)
    }
}
impl PartialOrd for Status {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// Two edges that meet, and whether they cross properly (each passes through the other's
/// interior from side to side).
struct Found {
    edges: EdgesMeet,
    proper: bool,
}

/// Whether the closed segments ab and cd meet, and whether properly.
fn segments_meet(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> Option<bool> {
    let (d1, d2, d3, d4) = (orient(a, b, c), orient(a, b, d), orient(c, d, a), orient(c, d, b));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return Some(true);
    }
    let on = |p: DVec2, q: DVec2, r: DVec2| r.cmpge(p.min(q)).all() && r.cmple(p.max(q)).all();
    ((d1 == 0.0 && on(a, b, c))
        || (d2 == 0.0 && on(a, b, d))
        || (d3 == 0.0 && on(c, d, a))
        || (d4 == 0.0 && on(c, d, b)))
    .then_some(false)
}

/// The sweep over the polygon `points` (each with its index in the input).
fn meeting_edges(points: &[(DVec2, usize)]) -> Option<Found> {
    let mut p: Vec<(DVec2, usize)> = Vec::with_capacity(points.len());
    for &q in points {
        if p.last().is_none_or(|l| l.0 != q.0) {
            p.push(q);
        }
    }
    while p.len() > 1 && p[0].0 == p[p.len() - 1].0 {
        p.pop();
    }
    let m = p.len();
    if m < 3 {
        return None;
    }
    let segments: Vec<Segment> = (0..m)
        .map(|k| {
            let (a, b) = (p[k].0, p[(k + 1) % m].0);
            let (left, right) = if lex(a, b) == Ordering::Greater { (b, a) } else { (a, b) };
            Segment { left, right, k }
        })
        .collect();
    let meet = |s: &Segment, t: &Segment| -> Option<Found> {
        let (i, j) = (s.k.min(t.k), s.k.max(t.k));
        let edges = EdgesMeet { first: p[i].1, second: p[j].1 };
        if j == i + 1 || (i == 0 && j == m - 1) {
            // Consecutive: they share one vertex; they meet elsewhere only by running back
            // along each other.
            let (shared, before, after) =
                if j == i + 1 { (p[j].0, p[i].0, p[(j + 1) % m].0) } else { (p[0].0, p[m - 1].0, p[1].0) };
            let back = orient(shared, before, after) == 0.0 && (before - shared).dot(after - shared) > 0.0;
            return back.then_some(Found { edges, proper: false });
        }
        segments_meet(s.left, s.right, t.left, t.right).map(|proper| Found { edges, proper })
    };
    // Events: an edge enters at its left end and leaves at its right end; at one point every
    // entry comes before any exit, so edges that touch there are neighbours at some moment.
    let mut events: Vec<(DVec2, bool, usize)> = Vec::with_capacity(2 * m);
    for s in &segments {
        events.push((s.left, false, s.k));
        events.push((s.right, true, s.k));
    }
    events.sort_by(|a, b| lex(a.0, b.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
    let mut status: BTreeSet<Status> = BTreeSet::new();
    let below = |status: &BTreeSet<Status>, s: &Status| status.range(..*s).next_back().copied();
    let above = |status: &BTreeSet<Status>, s: &Status| {
        status.range((std::ops::Bound::Excluded(*s), std::ops::Bound::Unbounded)).next().copied()
    };
    for (_, leaves, k) in events {
        let s = Status(segments[k]);
        if leaves {
            let (b, a) = (below(&status, &s), above(&status, &s));
            if !status.remove(&s) {
                // The order was not consistent (rounding in a near-degenerate polygon): decide
                // by testing every pair.
                return every_pair(&segments, meet);
            }
            if let (Some(b), Some(a)) = (b, a)
                && let Some(found) = meet(&b.0, &a.0)
            {
                return Some(found);
            }
        } else {
            status.insert(s);
            for t in [below(&status, &s), above(&status, &s)].into_iter().flatten() {
                if let Some(found) = meet(&s.0, &t.0) {
                    return Some(found);
                }
            }
        }
    }
    None
}

/// Every pair of segments, for when the sweep cannot be trusted.
fn every_pair(segments: &[Segment], meet: impl Fn(&Segment, &Segment) -> Option<Found>) -> Option<Found> {
    (0..segments.len()).find_map(|i| (i + 1..segments.len()).find_map(|j| meet(&segments[i], &segments[j])))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly(points: &[(f64, f64)]) -> Vec<DVec3> {
        points.iter().map(|&(x, y)| DVec3::new(x, y, 1.0)).collect()
    }

    #[test]
    fn a_bow_tie_crosses_itself_and_a_square_does_not() {
        let bow_tie = poly(&[(1.0, 1.0), (14.0, 14.0), (14.0, 1.0), (1.0, 14.0)]);
        assert_eq!(self_intersection(&bow_tie), Some(EdgesMeet { first: 0, second: 2 }));
        let square = poly(&[(0.0, 0.0), (4.0, 0.0), (4.0, 4.0), (0.0, 4.0)]);
        assert_eq!(self_intersection(&square), None);
    }

    #[test]
    fn touching_and_running_back_count_and_straight_corners_and_repeats_do_not() {
        // A vertex of the top edge on the bottom edge: touching.
        let pinched = poly(&[(0.0, 0.0), (4.0, 0.0), (4.0, 4.0), (2.0, 0.0), (0.0, 4.0)]);
        assert!(self_intersection(&pinched).is_some());
        // Going back along the first edge.
        let spike = poly(&[(0.0, 0.0), (4.0, 0.0), (2.0, 0.0), (2.0, 3.0)]);
        assert!(self_intersection(&spike).is_some());
        // A straight corner, a repeated vertex, the first vertex repeated at the end.
        let fine =
            poly(&[(0.0, 0.0), (2.0, 0.0), (4.0, 0.0), (4.0, 4.0), (4.0, 4.0), (0.0, 4.0), (0.0, 0.0)]);
        assert_eq!(self_intersection(&fine), None);
        // All on a line: not self-intersecting (it is refused as collinear instead).
        assert_eq!(self_intersection(&poly(&[(0.0, 0.0), (1.0, 1.0), (2.0, 2.0), (0.5, 0.5)])), None);
    }

    #[test]
    fn a_polygon_edge_on_to_the_screen_is_tested_in_its_own_plane() {
        // In the plane x = 3: a square and a bow-tie, both a line on the screen.
        let at = |ps: &[(f64, f64)]| ps.iter().map(|&(y, z)| DVec3::new(3.0, y, z)).collect::<Vec<_>>();
        assert_eq!(self_intersection(&at(&[(0.0, 0.0), (4.0, 0.0), (4.0, 4.0), (0.0, 4.0)])), None);
        assert!(self_intersection(&at(&[(0.0, 0.0), (4.0, 4.0), (4.0, 0.0), (0.0, 4.0)])).is_some());
    }
}
