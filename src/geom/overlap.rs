//! Overlap of polygons' projections on the screen: polygon against polygon (the painter's test
//! (f)). (A polygon against Warnock's areas is `area.rs`.)
//!
//! It is a separating-axis test (the hyperplane separation theorem): two convex shapes in the
//! plane are disjoint exactly when their projections on the normal of one of their edges are.
//! Touching counts as disjoint (the projections may share an end point): two shapes whose
//! interiors do not meet never cover one pixel centre both under the top-left rule, because the
//! rule covers a point on a boundary only when the polygon lies on a fixed side of it.
//!
//! For a non-convex polygon the separating-axis test is still *sound* (a separating axis
//! proves the shapes disjoint) but not complete: an L and a square in its notch have no
//! separating axis. So when it finds none and a polygon is not convex,
//! [`projections_overlap`] cuts the non-convex ones into triangles ([`triangulate_xy`]) and
//! asks the test of every pair: exact for simple polygons.
//!
//! **Cost.** The axes test projects every vertex on every edge normal, O((n_a + n_b)²), and
//! ear clipping is O(n³); past [`EXACT_OVERLAP_VERTICES`] the answer is "overlap" when the
//! boxes overlap. That is safe for the painter: a failed test (f) only makes it swap or split
//! where it need not, and the picture stays right. (Rejected: bounding boxes as
//! the test (f) — the notes ask whether the *projections* overlap, and boxes of two triangles
//! that share a diagonal always do.)

use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

use super::triangulate_xy;
pub use crate::trace::Relation;

/// An axis-aligned rectangle on the screen, `[x0, x1] × [y0, y1]` (closed).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Rect {
    /// The left edge, pixels.
    pub x0: f64,
    /// The top edge, pixels (y down).
    pub y0: f64,
    /// The right edge.
    pub x1: f64,
    /// The bottom edge.
    pub y1: f64,
}

impl Rect {
    /// Its four corners, clockwise on a y-down screen from the top left.
    pub fn corners(&self) -> [DVec2; 4] {
        [
            DVec2::new(self.x0, self.y0),
            DVec2::new(self.x1, self.y0),
            DVec2::new(self.x1, self.y1),
            DVec2::new(self.x0, self.y1),
        ]
    }
}

/// The most vertices of two polygons together for which [`projections_overlap`] is exact;
/// past it, their boxes decide (conservatively).
pub(crate) const EXACT_OVERLAP_VERTICES: usize = 256;

/// The interval of `points` projected on `axis`.
#[inline]
fn project(points: impl Iterator<Item = DVec2>, axis: DVec2) -> (f64, f64) {
    points.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
        let d = axis.dot(p);
        (lo.min(d), hi.max(d))
    })
}

/// The edge normals of a polygon's projection (not normalised; zero for repeated vertices).
fn edge_axes(vertices: &[DVec3]) -> impl Iterator<Item = DVec2> + '_ {
    let n = vertices.len();
    (0..n).map(move |i| {
        let (a, b) = (vertices[i], vertices[(i + 1) % n]);
        DVec2::new(a.y - b.y, b.x - a.x)
    })
}

fn xy_points(vertices: &[DVec3]) -> impl Iterator<Item = DVec2> + Clone + '_ {
    vertices.iter().map(|v| DVec2::new(v.x, v.y))
}

/// Whether one of the edge normals of `a` or `b` separates their projections (touching
/// counts as separated).
fn separated(a: &[DVec3], b: &[DVec3]) -> bool {
    edge_axes(a).chain(edge_axes(b)).any(|axis| {
        if axis == DVec2::ZERO {
            return false;
        }
        let (alo, ahi) = project(xy_points(a), axis);
        let (blo, bhi) = project(xy_points(b), axis);
        ahi <= blo || bhi <= alo
    })
}

/// Whether the projections of two polygons on the screen overlap (share interior points).
///
/// Exact (up to rounding) for simple polygons, convex or not, of at most
/// 256 vertices (`EXACT_OVERLAP_VERTICES`) together (past it, `true` when the boxes overlap); for a polygon that crosses
/// itself it may answer `true` for disjoint projections (see the module docs), never `false`
/// for overlapping ones. Polygons with fewer than three vertices or no projected area overlap
/// nothing they only touch.
pub fn projections_overlap(a: &[DVec3], b: &[DVec3]) -> bool {
    projections_overlap_convex(a, b, || is_convex_xy(a), || is_convex_xy(b))
}

/// [`projections_overlap`] with each polygon's convexity ([`is_convex_xy`]) answered by the
/// caller, who may know it already (the painter asks it of one pair after another); asked
/// only when the separating axes leave the answer open.
pub(crate) fn projections_overlap_convex(
    a: &[DVec3],
    b: &[DVec3],
    convex_a: impl FnOnce() -> bool,
    convex_b: impl FnOnce() -> bool,
) -> bool {
    if a.is_empty() || b.is_empty() {
        return false;
    }
    if a.len() + b.len() > EXACT_OVERLAP_VERTICES {
        let (alo, ahi) = (project(xy_points(a), DVec2::X), project(xy_points(a), DVec2::Y));
        let (blo, bhi) = (project(xy_points(b), DVec2::X), project(xy_points(b), DVec2::Y));
        return alo.1 > blo.0 && blo.1 > alo.0 && ahi.1 > bhi.0 && bhi.1 > ahi.0;
    }
    if separated(a, b) {
        return false;
    }
    let (convex_a, convex_b) = (convex_a(), convex_b());
    if convex_a && convex_b {
        return true;
    }
    // Interiors meet exactly when some triangle of one meets some triangle of the other.
    let pieces = |v: &[DVec3], convex: bool| -> Option<Vec<Vec<DVec3>>> {
        if convex {
            return Some(vec![v.to_vec()]);
        }
        Some(triangulate_xy(v)?.into_iter().map(|t| t.map(|i| v[i]).to_vec()).collect())
    };
    match (pieces(a, convex_a), pieces(b, convex_b)) {
        (Some(pa), Some(pb)) => pa.iter().any(|ta| pb.iter().any(|tb| !separated(ta, tb))),
        _ => true,
    }
}

/// Whether a polygon's projection is convex (every turn the same way; collinear vertices and
/// a zero-area projection count as convex only when some turn is non-zero).
pub(crate) fn is_convex_xy(vertices: &[DVec3]) -> bool {
    let n = vertices.len();
    let (mut pos, mut neg) = (false, false);
    for i in 0..n {
        let (a, b, c) = (vertices[i], vertices[(i + 1) % n], vertices[(i + 2) % n]);
        let cross = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
        pos |= cross > 0.0;
        neg |= cross < 0.0;
    }
    pos != neg
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly(points: &[(f64, f64)]) -> Vec<DVec3> {
        points.iter().map(|&(x, y)| DVec3::new(x, y, 1.0)).collect()
    }

    #[test]
    fn triangles_sharing_a_diagonal_do_not_overlap_but_their_boxes_do() {
        let a = poly(&[(0.0, 0.0), (4.0, 0.0), (0.0, 4.0)]);
        let b = poly(&[(4.0, 0.0), (4.0, 4.0), (0.0, 4.0)]);
        assert!(!projections_overlap(&a, &b));
        let c = poly(&[(1.0, 1.0), (5.0, 1.0), (1.0, 5.0)]);
        assert!(projections_overlap(&a, &c));
    }

    #[test]
    fn a_square_in_the_notch_of_an_l_does_not_overlap_it() {
        // No separating axis exists (the square sits in the L's notch), but the interiors are
        // disjoint: only the triangles tell.
        let l = poly(&[(0.0, 0.0), (3.0, 0.0), (3.0, 1.0), (1.0, 1.0), (1.0, 3.0), (0.0, 3.0)]);
        let notch = poly(&[(1.0, 1.0), (3.0, 1.0), (3.0, 3.0), (1.0, 3.0)]);
        assert!(!separated(&l, &notch));
        assert!(!projections_overlap(&l, &notch));
        assert!(!projections_overlap(&notch, &l));
        let into = poly(&[(0.5, 0.5), (3.0, 1.0), (3.0, 3.0), (1.0, 3.0)]);
        assert!(projections_overlap(&l, &into));
    }

    #[test]
    fn convexity_of_the_projection() {
        assert!(is_convex_xy(&poly(&[(0.0, 0.0), (4.0, 0.0), (0.0, 4.0)])));
        assert!(!is_convex_xy(&poly(&[(0.0, 0.0), (4.0, 0.0), (1.0, 1.0), (0.0, 4.0)])));
        assert!(!is_convex_xy(&poly(&[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)])), "no turn at all");
    }
}
