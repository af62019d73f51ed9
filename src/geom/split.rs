//! Splitting a polygon by a plane (Sutherland–Hodgman against one plane, keeping both sides),
//! as the painter's algorithm needs when no order of two polygons is right.
//!
//! The pieces are returned as recipes — each vertex is `a + t·(b − a)` of two input vertices —
//! so the caller carries any per-vertex attribute (colour, normal, world position) across the
//! cut with the same interpolation. (Rejected: splitting a concrete polygon type, which would
//! make every attribute the splitter's business.)

use glam::DVec3;
use serde::{Deserialize, Serialize};

use super::Plane;

/// Where a polygon lies with respect to a plane.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Side {
    /// Every vertex within `eps` of the plane or on its positive side, at least one beyond.
    Front,
    /// Every vertex within `eps` of the plane or on its negative side, at least one beyond.
    Back,
    /// Every vertex within `eps` of the plane.
    Coplanar,
    /// Vertices beyond `eps` on both sides: the plane cuts the polygon.
    Spanning,
}

/// One vertex of a piece: the point `a + t·(b − a)` of input vertices `a` and `b`
/// (`t = 0` and `a == b` for an input vertex kept as it is).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PieceVertex {
    /// The input vertex the point starts from.
    pub a: usize,
    /// The input vertex it moves towards.
    pub b: usize,
    /// How far along the edge from `a` to `b`, 0..1.
    pub t: f64,
}

impl PieceVertex {
    /// Applies the recipe to any interpolable attribute.
    #[inline]
    pub fn apply<V>(&self, values: &[V], lerp: impl Fn(&V, &V, f64) -> V) -> V {
        lerp(&values[self.a], &values[self.b], self.t)
    }

    /// Applies the recipe to points (or any `DVec3` attribute).
    #[inline]
    pub fn point(&self, points: &[DVec3]) -> DVec3 {
        self.apply(points, |a, b, t| a.lerp(*b, t))
    }
}

/// The result of splitting: the side, and for a spanning polygon the two pieces.
#[derive(Debug, Clone, PartialEq)]
pub struct Split {
    /// Where the polygon lies with respect to the plane.
    pub side: Side,
    /// The piece on the positive side (empty unless `side == Spanning`).
    pub front: Vec<PieceVertex>,
    /// The piece on the negative side (empty unless `side == Spanning`).
    pub back: Vec<PieceVertex>,
}

/// Classifies `vertices` against `plane` and, when the plane cuts them, splits them. A vertex
/// within `eps` of the plane counts as on it and belongs to both pieces, so no sliver thinner
/// than `eps` is made at a vertex.
pub(crate) fn split_by_plane(vertices: &[DVec3], plane: &Plane, eps: f64) -> Split {
    split_by_plane_within(vertices, plane, |_| eps)
}

/// [`split_by_plane`] with a tolerance for each vertex (`eps(v)`: the rounding of its own
/// distance, which grows with its coordinates).
pub(crate) fn split_by_plane_within(vertices: &[DVec3], plane: &Plane, eps: impl Fn(DVec3) -> f64) -> Split {
    let side_of = |v: DVec3| {
        let (d, eps) = (plane.signed_distance(v), eps(v));
        if d > eps {
            1
        } else if d < -eps {
            -1
        } else {
            0
        }
    };
    let sides: Vec<i32> = vertices.iter().map(|&v| side_of(v)).collect();
    let side = match (sides.contains(&1), sides.contains(&-1)) {
        (true, true) => Side::Spanning,
        (true, false) => Side::Front,
        (false, true) => Side::Back,
        (false, false) => Side::Coplanar,
    };
    let mut split = Split { side, front: Vec::new(), back: Vec::new() };
    if side != Side::Spanning {
        return split;
    }
    let n = vertices.len();
    for i in 0..n {
        let j = (i + 1) % n;
        let keep = PieceVertex { a: i, b: i, t: 0.0 };
        if sides[i] >= 0 {
            split.front.push(keep);
        }
        if sides[i] <= 0 {
            split.back.push(keep);
        }
        if sides[i] * sides[j] < 0 {
            let (di, dj) = (plane.signed_distance(vertices[i]), plane.signed_distance(vertices[j]));
            let cut = PieceVertex { a: i, b: j, t: di / (di - dj) };
            split.front.push(cut);
            split.back.push(cut);
        }
    }
    split
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64) -> DVec3 {
        DVec3::new(x, y, 0.0)
    }

    #[test]
    fn a_square_cut_through_the_middle_gives_two_rectangles() {
        let square = [v(0.0, 0.0), v(2.0, 0.0), v(2.0, 2.0), v(0.0, 2.0)];
        let plane = Plane::from_point_normal(v(1.0, 0.0), DVec3::X).unwrap();
        let s = split_by_plane(&square, &plane, 1e-9);
        assert_eq!(s.side, Side::Spanning);
        let front: Vec<DVec3> = s.front.iter().map(|p| p.point(&square)).collect();
        let back: Vec<DVec3> = s.back.iter().map(|p| p.point(&square)).collect();
        assert_eq!(front, vec![v(1.0, 0.0), v(2.0, 0.0), v(2.0, 2.0), v(1.0, 2.0)]);
        assert_eq!(back, vec![v(0.0, 0.0), v(1.0, 0.0), v(1.0, 2.0), v(0.0, 2.0)]);
    }

    #[test]
    fn a_cut_through_a_vertex_keeps_the_vertex_in_both_pieces() {
        let tri = [v(0.0, 0.0), v(2.0, 0.0), v(1.0, 2.0)];
        let plane = Plane::from_point_normal(v(1.0, 0.0), DVec3::X).unwrap();
        let s = split_by_plane(&tri, &plane, 1e-9);
        assert_eq!(s.side, Side::Spanning);
        assert_eq!((s.front.len(), s.back.len()), (3, 3));
    }

    #[test]
    fn a_polygon_on_one_side_is_not_cut() {
        let tri = [v(2.0, 0.0), v(3.0, 0.0), v(2.0, 2.0)];
        let plane = Plane::from_point_normal(v(1.0, 0.0), DVec3::X).unwrap();
        let s = split_by_plane(&tri, &plane, 1e-9);
        assert_eq!(s.side, Side::Front);
        assert!(s.front.is_empty() && s.back.is_empty());
    }
}
