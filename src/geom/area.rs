//! A polygon's projection against an axis-aligned area of the screen: Warnock's four relations
//! (surrounding, intersecting, contained, disjoint), decided on the rasteriser's snapped
//! outline in exact integer arithmetic, for any simple polygon, convex or not.
//!
//! The relation follows from two questions. Does an edge pass through the area's open
//! interior? Then the polygon is intersecting (or contained, when its box lies in the area).
//! If no edge does, the interior lies wholly inside the polygon or wholly outside it, and the
//! parity of the area's centre (a ray cast to the right) tells which: surrounding or disjoint.
//! Touching the area along its boundary is disjoint, as a pixel centre is never on the boundary.
//! Deciding on the snapped vertices (1/256 pixel, [`crate::raster::Outline::fixed`]) is what
//! makes the answer the rasteriser's: a surrounding polygon covers every centre of the area.
//!
//! **Cost.** An edge that misses a parent area's interior misses its quadrants' too, so the
//! caller passes each quadrant only the edges that crossed its parent ([`AreaPolygon::classify`]
//! collects them): deep in the subdivision an area looks at the few edges near it, not the
//! whole outline. Only the centre's parity reads every edge, once per area in which the
//! polygon has no crossing edge, which ends the polygon's part in that area. So a polygon of n
//! vertices costs O(n) per area that it reaches without crossing, instead of the O(n²) of
//! projecting every vertex on every edge normal (the separating-axis test, rejected: too slow
//! on a circle of many vertices; BENCHMARKS.md, The algorithms' limits).

use super::Relation;

/// A polygon's snapped outline, prepared for classification against areas.
#[derive(Debug, Clone, PartialEq)]
pub struct AreaPolygon {
    /// The vertices in fixed point (1/256 pixel), consecutive duplicates kept.
    points: Vec<[i64; 2]>,
    lo: [i64; 2],
    hi: [i64; 2],
}

/// An area of whole pixels: columns `x0..x1`, rows `y0..y1`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PixelArea {
    /// The first column.
    pub x0: u32,
    /// The first row.
    pub y0: u32,
    /// One past the last column.
    pub x1: u32,
    /// One past the last row.
    pub y1: u32,
}

/// One pixel in fixed point.
const ONE: i64 = 1 << crate::raster::SUBPIXEL_BITS;

/// Twice the signed area of (a, b, c), exact.
fn orient(a: [i64; 2], b: [i64; 2], c: [i64; 2]) -> i128 {
    let (ax, ay) = (i128::from(a[0]), i128::from(a[1]));
    (i128::from(b[0]) - ax) * (i128::from(c[1]) - ay) - (i128::from(b[1]) - ay) * (i128::from(c[0]) - ax)
}

impl AreaPolygon {
    /// From the snapped vertices of an outline.
    pub fn new(fixed: &[[i64; 2]]) -> AreaPolygon {
        let lo = fixed.iter().fold([i64::MAX; 2], |m, p| [m[0].min(p[0]), m[1].min(p[1])]);
        let hi = fixed.iter().fold([i64::MIN; 2], |m, p| [m[0].max(p[0]), m[1].max(p[1])]);
        AreaPolygon { points: fixed.to_vec(), lo, hi }
    }

    /// Every edge (edge k runs from vertex k to vertex k + 1, cyclically).
    pub fn all_edges(&self) -> Vec<u32> {
        (0..self.points.len() as u32).collect()
    }

    fn edge(&self, k: u32) -> ([i64; 2], [i64; 2]) {
        let k = k as usize;
        (self.points[k], self.points[(k + 1) % self.points.len()])
    }

    /// The relation of the polygon to `area`, looking only at `edges` (those that crossed the
    /// enclosing area: every edge for the first); the edges that cross this area's interior
    /// are pushed to `crossing`, for its quadrants.
    pub fn classify(&self, edges: &[u32], area: &PixelArea, crossing: &mut Vec<u32>) -> Relation {
        let r = [
            i64::from(area.x0) * ONE,
            i64::from(area.y0) * ONE,
            i64::from(area.x1) * ONE,
            i64::from(area.y1) * ONE,
        ];
        crossing.clear();
        if self.points.len() < 3
            || self.hi[0] <= r[0]
            || self.lo[0] >= r[2]
            || self.hi[1] <= r[1]
            || self.lo[1] >= r[3]
        {
            return Relation::Disjoint;
        }
        crossing.extend(edges.iter().copied().filter(|&k| {
            let (a, b) = self.edge(k);
            crosses_interior(a, b, r)
        }));
        if self.lo[0] >= r[0] && self.hi[0] <= r[2] && self.lo[1] >= r[1] && self.hi[1] <= r[3] {
            Relation::Contained
        } else if !crossing.is_empty() {
            Relation::Intersecting
        } else if self.inside([r[0] + r[2], r[1] + r[3]]) {
            Relation::Surrounding
        } else {
            Relation::Disjoint
        }
    }

    /// Whether the point `twice / 2` (coordinates doubled, so an area's centre is exact) is
    /// inside by parity, for a point on no edge: the edges crossing the ray to its right.
    fn inside(&self, twice: [i64; 2]) -> bool {
        let (px, py) = (i128::from(twice[0]), i128::from(twice[1]));
        let mut odd = false;
        for k in 0..self.points.len() as u32 {
            let (a, b) = self.edge(k);
            let (ax, ay, bx, by) =
                (2 * i128::from(a[0]), 2 * i128::from(a[1]), 2 * i128::from(b[0]), 2 * i128::from(b[1]));
            if (ay > py) == (by > py) {
                continue;
            }
            // The crossing's x exceeds px: (bx − ax)(py − ay)/(by − ay) > px − ax, compared exactly.
            let lhs = (bx - ax) * (py - ay);
            let rhs = (px - ax) * (by - ay);
            if (by > ay && lhs > rhs) || (by < ay && lhs < rhs) {
                odd = !odd;
            }
        }
        odd
    }
}

/// Whether the closed segment ab meets the open rectangle `r` = [x0, y0, x1, y1] (fixed
/// point): by the separating axes of the two, the rectangle's x and y and the segment's normal.
fn crosses_interior(a: [i64; 2], b: [i64; 2], r: [i64; 4]) -> bool {
    if a[0].max(b[0]) <= r[0] || a[0].min(b[0]) >= r[2] || a[1].max(b[1]) <= r[1] || a[1].min(b[1]) >= r[3] {
        return false;
    }
    let sides = [[r[0], r[1]], [r[2], r[1]], [r[2], r[3]], [r[0], r[3]]].map(|c| orient(a, b, c).signum());
    sides.contains(&1) && sides.contains(&-1)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly(points: &[(f64, f64)]) -> AreaPolygon {
        let fixed: Vec<[i64; 2]> =
            points.iter().map(|&(x, y)| [crate::raster::snap(x), crate::raster::snap(y)]).collect();
        AreaPolygon::new(&fixed)
    }

    fn classify(p: &AreaPolygon, area: &PixelArea) -> Relation {
        p.classify(&p.all_edges(), area, &mut Vec::new())
    }

    #[test]
    fn the_four_relations_of_a_polygon_to_an_area() {
        let area = PixelArea { x0: 2, y0: 2, x1: 4, y1: 4 };
        let big = poly(&[(0.0, 0.0), (8.0, 0.0), (8.0, 8.0), (0.0, 8.0)]);
        let small = poly(&[(2.5, 2.5), (3.5, 2.5), (3.0, 3.5)]);
        let across = poly(&[(3.0, 0.0), (8.0, 0.0), (8.0, 8.0), (3.0, 8.0)]);
        let away = poly(&[(5.0, 0.0), (8.0, 0.0), (8.0, 1.0)]);
        // A triangle whose box meets the area but whose hypotenuse passes it by.
        let diagonal = poly(&[(0.0, 0.0), (3.9, 0.0), (0.0, 3.9)]);
        // Touching the area's corner or its side only.
        let corner = poly(&[(0.0, 0.0), (4.0, 0.0), (0.0, 4.0)]);
        let side = poly(&[(4.0, 0.0), (8.0, 0.0), (8.0, 8.0), (4.0, 8.0)]);
        assert_eq!(classify(&big, &area), Relation::Surrounding);
        assert_eq!(classify(&small, &area), Relation::Contained);
        assert_eq!(classify(&across, &area), Relation::Intersecting);
        assert_eq!(classify(&away, &area), Relation::Disjoint);
        assert_eq!(classify(&diagonal, &area), Relation::Disjoint);
        assert_eq!(classify(&corner, &area), Relation::Disjoint);
        assert_eq!(classify(&side, &area), Relation::Disjoint);
    }

    #[test]
    fn a_concave_polygon_can_surround_and_its_notch_is_disjoint() {
        // A U: the bowl [0, 9] × [0, 9] less the notch [3, 6] × [0, 6].
        let u = poly(&[
            (0.0, 0.0),
            (3.0, 0.0),
            (3.0, 6.0),
            (6.0, 6.0),
            (6.0, 0.0),
            (9.0, 0.0),
            (9.0, 9.0),
            (0.0, 9.0),
        ]);
        assert_eq!(classify(&u, &PixelArea { x0: 0, y0: 0, x1: 3, y1: 9 }), Relation::Surrounding);
        assert_eq!(classify(&u, &PixelArea { x0: 3, y0: 0, x1: 6, y1: 6 }), Relation::Disjoint);
        assert_eq!(classify(&u, &PixelArea { x0: 2, y0: 1, x1: 4, y1: 2 }), Relation::Intersecting);
    }

    #[test]
    fn a_quadrant_sees_only_the_edges_that_crossed_its_parent() {
        let square = poly(&[(1.0, 1.0), (7.0, 1.0), (7.0, 7.0), (1.0, 7.0)]);
        let mut crossing = Vec::new();
        let parent = PixelArea { x0: 0, y0: 0, x1: 4, y1: 4 };
        assert_eq!(square.classify(&square.all_edges(), &parent, &mut crossing), Relation::Intersecting);
        // The top edge (0) and the left edge (3) cross the top-left area.
        assert_eq!(crossing, vec![0, 3]);
        let inner = PixelArea { x0: 2, y0: 2, x1: 4, y1: 4 };
        assert_eq!(square.classify(&crossing, &inner, &mut Vec::new()), Relation::Surrounding);
    }
}
