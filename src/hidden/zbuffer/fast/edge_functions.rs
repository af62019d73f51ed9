//! A small triangle drawn by its three edge functions in vector lanes (half-space
//! rasterisation, Pineda 1988): no edge walk, no division and no branch per row.

use super::lanes::{LANES, lanes};
use super::tile::Tile;
use crate::raster::DepthPlane;
use crate::raster::outline::{HALF, ONE};
use crate::raster::triangle::first_row;

/// The most rows of a triangle drawn by its edge functions ([`Tile::small_triangle`]).
const SMALL_ROWS: i64 = 128;

impl Tile<'_> {
    /// Draws a snapped triangle (its vertices sorted by y) over rows `y0..y1` by its three
    /// edge functions, tested at the centres of 2 × [`LANES`] columns from its leftmost, row
    /// by row: no edge walk and no division. The same pixels as its spans: a centre on an edge
    /// is inside when the edge is a left edge (the interior to its right) or a horizontal top
    /// edge (the interior below), as the spans take the first pixel at or right of the left
    /// crossing and stop before the right one. Returns false, drawing nothing, when the
    /// triangle is wider than those columns or taller than [`SMALL_ROWS`] (then the edge
    /// functions might not fit i32 lanes), or its lanes would pass the end of the buffers.
    #[inline(always)]
    pub(super) fn small_triangle<const NEAR_SMALL: bool>(
        &mut self,
        v: &[[i32; 2]; 3],
        y1: u32,
        plane: &DepthPlane,
        id: u32,
    ) -> bool {
        const COLUMNS: usize = 2 * LANES;
        let [top, mid, bottom] = v.map(|p| [i64::from(p[0]), i64::from(p[1])]);
        let (left, right) = (top[0].min(mid[0]).min(bottom[0]), top[0].max(mid[0]).max(bottom[0]));
        // Below 2^12 units wide and 2^15 tall, |E| < 2^12·2^15 + 2^15·2^13 < 2^29 at every
        // lane (within 2^13 units of a vertex across) and row tested.
        if right - left > COLUMNS as i64 * ONE || bottom[1] - top[1] > SMALL_ROWS * ONE {
            return false;
        }
        let rows = |j: i64| j.clamp(i64::from(self.y0), i64::from(y1));
        let (j0, j1) = (rows(first_row(top[1])), rows(first_row(bottom[1])));
        let (c0, c1) = (first_row(left).max(0), first_row(right).min(self.width as i64));
        if j0 >= j1 || c0 >= c1 {
            return true;
        }
        let (y0, width) = (i64::from(self.y0), self.width);
        let at = move |j: i64| (j - y0) as usize * width + c0 as usize;
        if at(j1 - 1) + COLUMNS > self.depth.len().min(self.ids.len()) {
            return false;
        }
        // The winding: the sign of (mid − top) × (bottom − top).
        let sign =
            ((mid[0] - top[0]) * (bottom[1] - top[1]) - (mid[1] - top[1]) * (bottom[0] - top[0])).signum();
        if sign == 0 {
            // Degenerate once snapped: the spans' two crossings coincide on every row.
            return true;
        }
        // Each edge a → b: E = ex·(x − a.x) + ey·(y − a.y), positive inside; +1 when a centre
        // on it is inside, so that inside is E > 0 for all three.
        let (cx, cy) = (c0 * ONE + HALF, j0 * ONE + HALF);
        let columns = (c1 - c0) as usize;
        // e[k][l]: edge k's value at lane l, the centre of column c0 + l.
        let mut e = [[0i32; COLUMNS]; 3];
        let mut down = [0i32; 3];
        for (k, (a, b)) in [(top, mid), (mid, bottom), (bottom, top)].into_iter().enumerate() {
            let (ex, ey) = (-sign * (b[1] - a[1]), sign * (b[0] - a[0]));
            let on_edge = i64::from(ex > 0 || (ex == 0 && ey > 0));
            let first = ex * (cx - a[0]) + ey * (cy - a[1]) + on_edge;
            for (l, e) in e[k].iter_mut().enumerate() {
                // The lanes past the last column start far below 0, where 128 rows of steps
                // below 2^20 cannot lift them.
                *e = if l < columns { (first + ex * ONE * l as i64) as i32 } else { -(1 << 30) };
            }
            down[k] = (ey * ONE) as i32;
        }
        // The buffers and counts as locals: through `self` the compiler could not tell that a
        // depth stored is not a count, and kept the counts in memory.
        let (depth, ids) = (&mut *self.depth, &mut *self.ids);
        let (mut counts, mut tested) = (self.counts, self.tested);
        // dz·x at each lane's centre, the same on every row; a row's depths z = row + dz·x at
        // the lanes from `from`.
        let x0 = f64::from(c0 as i32) + 0.5;
        let slope: [f64; COLUMNS] = std::array::from_fn(|l| plane.dz_dx * (x0 + l as f64));
        let depths = |row: f64, from: usize| std::array::from_fn(|k| row + slope[from + k]);
        // Three separate arrays, each one vector register: as an array of arrays the compiler
        // shuffled them across its rows.
        let ([mut e0, mut e1, mut e2], [d0, d1, d2]) = (e, down);
        for j in j0..j1 {
            let (mut first, mut second) = ([false; LANES], [false; LANES]);
            for l in 0..LANES {
                first[l] = (e0[l] > 0) & (e1[l] > 0) & (e2[l] > 0);
                second[l] = (e0[LANES + l] > 0) & (e1[LANES + l] > 0) & (e2[LANES + l] > 0);
                tested[l] += u32::from(first[l]) + u32::from(second[l]);
            }
            let (a, row) = (at(j), plane.row(j as f64 + 0.5));
            lanes::<NEAR_SMALL>(depth, ids, a, (depths(row, 0), first), id, &mut counts);
            if columns > LANES {
                lanes::<NEAR_SMALL>(depth, ids, a + LANES, (depths(row, LANES), second), id, &mut counts);
            }
            for l in 0..COLUMNS {
                (e0[l], e1[l], e2[l]) = (e0[l] + d0, e1[l] + d1, e2[l] + d2);
            }
        }
        (self.counts, self.tested) = (counts, tested);
        true
    }
}
