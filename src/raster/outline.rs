//! A polygon prepared for scan conversion: its vertices snapped to the sub-pixel grid, and the
//! exact crossings of a row's centre line with its edges.

use glam::{DVec2, DVec3};

/// Sub-pixel bits of the fixed-point grid: vertices are snapped to 1/256 pixel.
pub const SUBPIXEL_BITS: u32 = 8;
/// One pixel in fixed-point units.
pub(crate) const ONE: i64 = 1 << SUBPIXEL_BITS;
/// Half a pixel: the offset of a pixel centre.
pub(crate) const HALF: i64 = ONE / 2;
/// The largest fixed-point coordinate magnitude (2^32 pixels); further vertices are clamped.
const LIMIT: f64 = (1u64 << 40) as f64;

/// A screen coordinate in fixed point: round to the nearest 1/256 pixel (halves away from
/// zero), clamped to ±2^32 pixels. Total on finite input (a non-finite one gives the clamp or 0).
#[inline]
pub fn snap(v: f64) -> i64 {
    round_half_away((v * ONE as f64).clamp(-LIMIT, LIMIT))
}

/// `x.round() as i64` (halves away from zero; NaN gives 0) for |x| <= 2^52, without the library
/// call that `f64::round` is on baseline x86-64: the truncation is one instruction, and the
/// fraction x − trunc(x) is exact below 2^52, so the comparison with ½ decides as `round` does.
#[inline]
pub(crate) fn round_half_away(x: f64) -> i64 {
    let t = x as i64;
    let fraction = x - t as f64;
    t + i64::from(fraction >= 0.5) - i64::from(fraction <= -0.5)
}

/// `ceil(a / b)` for `b > 0`.
#[inline]
pub(crate) fn ceil_div(a: i128, b: i128) -> i128 {
    -((-a).div_euclid(b))
}

/// One crossing of a row's centre line with an edge.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Crossing {
    /// The first pixel whose centre is at or right of the crossing (ceil(x − 0.5), exact).
    pub p: i64,
    /// The edge: from vertex `edge` to vertex `edge + 1` (cyclically).
    pub edge: usize,
    /// The crossing's x, from the unsnapped vertices (for ordering ties and for shading).
    pub x: f64,
    /// Its parameter along the edge.
    pub t: f64,
}

/// A polygon's outline on the screen, ready for scan conversion.
#[derive(Debug, Clone, PartialEq)]
pub struct Outline {
    fixed: Vec<[i64; 2]>,
    points: Vec<DVec2>,
    y_min: i64,
    y_max: i64,
}

impl Outline {
    /// The outline of a polygon's screen projection (z is ignored). Any number of vertices is
    /// accepted; fewer than three, or all collinear on the grid, cover no pixel.
    pub fn new(vertices: &[DVec3]) -> Outline {
        Outline::from_xy(vertices.iter().map(|v| DVec2::new(v.x, v.y)))
    }

    /// The outline of the points (x, y).
    pub(crate) fn from_xy(points: impl IntoIterator<Item = DVec2>) -> Outline {
        let points: Vec<DVec2> = points.into_iter().collect();
        let fixed: Vec<[i64; 2]> = points.iter().map(|p| [snap(p.x), snap(p.y)]).collect();
        let y_min = fixed.iter().map(|v| v[1]).min().unwrap_or(0);
        let y_max = fixed.iter().map(|v| v[1]).max().unwrap_or(0);
        Outline { fixed, points, y_min, y_max }
    }

    /// The number of vertices (and edges).
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether the outline has no vertices.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// The snapped vertices, in 1/256 pixel.
    pub fn fixed(&self) -> &[[i64; 2]] {
        &self.fixed
    }

    /// The rows whose centre lines may cross the outline, clipped to `0..height`.
    pub(crate) fn rows(&self, height: u32) -> std::ops::Range<u32> {
        // Row j's centre line is at 256·j + 128; it is inside when y_min <= it < y_max.
        let first = ceil_div(i128::from(self.y_min - HALF), i128::from(ONE));
        let end = ceil_div(i128::from(self.y_max - HALF), i128::from(ONE));
        let clip = |j: i128| j.clamp(0, i128::from(height)) as u32;
        clip(first)..clip(end)
    }

    /// The crossings of row `j`'s centre line with the edges, sorted by x, into `out`.
    pub(crate) fn crossings(&self, j: i64, out: &mut Vec<Crossing>) {
        out.clear();
        let n = self.fixed.len();
        let yc = i128::from(j) * i128::from(ONE) + i128::from(HALF);
        let yc_f = j as f64 + 0.5;
        for e in 0..n {
            let [xa, ya] = self.fixed[e].map(i128::from);
            let [xb, yb] = self.fixed[(e + 1) % n].map(i128::from);
            // Half-open in y: the top end counts, the bottom end does not; horizontals never.
            if ya == yb || yc < ya.min(yb) || yc >= ya.max(yb) {
                continue;
            }
            // The crossing x_e = xa + (xb − xa)(yc − ya)/(yb − ya); the first centre at or right
            // of it is ceil((x_e − 128)/256), computed exactly.
            let mut num = (xa - i128::from(HALF)) * (yb - ya) + (xb - xa) * (yc - ya);
            let mut den = i128::from(ONE) * (yb - ya);
            if den < 0 {
                num = -num;
                den = -den;
            }
            let p = ceil_div(num, den).clamp(i128::from(i64::MIN), i128::from(i64::MAX)) as i64;
            let (a, b) = (self.points[e], self.points[(e + 1) % n]);
            let t = if b.y != a.y { ((yc_f - a.y) / (b.y - a.y)).clamp(0.0, 1.0) } else { 0.0 };
            out.push(Crossing { p, edge: e, x: a.x + t * (b.x - a.x), t });
        }
        out.sort_by(|u, v| u.p.cmp(&v.p).then(u.x.total_cmp(&v.x)).then(u.edge.cmp(&v.edge)));
    }

    /// Whether pixel (x, y) is covered: by the same crossings and parity as the spans, so it
    /// agrees with [`for_each_span`](super::for_each_span) on every pixel.
    pub fn covers(&self, x: i64, y: i64) -> bool {
        self.covers_with(x, y, &mut Vec::new())
    }

    /// [`covers`](Self::covers) with the row's crossings gathered in `crossings` (its old
    /// content replaced): no allocation per pixel for a caller that asks about many.
    pub(crate) fn covers_with(&self, x: i64, y: i64, crossings: &mut Vec<Crossing>) -> bool {
        self.crossings(y, crossings);
        // Pixel x lies in a span [p_2k, p_2k+1) exactly when an odd number of crossings start
        // at or before it.
        crossings.iter().filter(|c| c.p <= x).count() % 2 == 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_half_away_is_round() {
        let cases = [
            0.0,
            0.5,
            -0.5,
            1.5,
            -1.5,
            2.4999999999999996,
            0.49999999999999994,
            -0.49999999999999994,
            127.5,
            254.99999999999997,
            4503599627370495.5,
            -4503599627370495.5,
            1e15 + 0.5,
            f64::NAN,
        ];
        for x in cases {
            assert_eq!(round_half_away(x), x.round() as i64, "{x}");
        }
    }
}
