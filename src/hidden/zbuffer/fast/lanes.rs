//! The depth test of a span in vector lanes: z on the plane at each centre, depth and id
//! selected without a branch.

use crate::raster::DepthPlane;

/// The pixels a short span's depth test takes together: eight f64, one AVX-512 register (two
/// AVX2, four SSE2).
pub(super) const LANES: usize = 8;

/// The depth test along the span `a..b` of the buffers (row `y`, first column `x_first`): z
/// evaluated on the plane at each centre, depth and id selected without a branch. Returns the
/// number of pixels replaced, or adds them to `counts`, one count per lane (added up by
/// [`Tile::flush`], not per span).
///
/// A span of at most 2 × [`LANES`] pixels (of a polygon that is not a small triangle) is one or two
/// vector steps of [`LANES`] pixels from its first, the lanes past its end given a NaN depth
/// ([`lanes`]), which fails the test: such a lane keeps its depth and id, so the result is the
/// pixel-at-a-time loop's, bit for bit. The loop over a longer span the compiler vectorises
/// itself; its scalar remainder was where the 100 000 small triangles spent most of their time.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn test_span<const NEAR_SMALL: bool>(
    depth: &mut [f64],
    ids: &mut [u32],
    (a, b): (usize, usize),
    plane: &DepthPlane,
    y: u32,
    x_first: u32,
    id: u32,
    counts: &mut [u32; LANES],
) -> u64 {
    let row = plane.row(f64::from(y) + 0.5);
    let dz = plane.dz_dx;
    // Columns are below 16384 (the viewport's limit), so i32 holds them, and i32 → f64 is one
    // vector instruction where u32 → f64 is not; the value is the same exact integer.
    let x0 = x_first as i32;
    let n = b - a;
    if n <= 2 * LANES && a + 2 * LANES <= depth.len().min(ids.len()) {
        // Each lane's centre as the first plus its lane number (the same exact value as its
        // own column's plus ½: integers and halves far below 2^53), one add from the table.
        // A NaN centre past the span's end gives a NaN depth.
        let first = f64::from(x0) + 0.5;
        let offsets = &LANE_OFFSETS[n];
        let depths = |from: usize| std::array::from_fn(|k| row + dz * (first + offsets[from + k]));
        let all = [true; LANES];
        lanes::<NEAR_SMALL>(depth, ids, a, (depths(0), all), id, counts);
        if n > LANES {
            lanes::<NEAR_SMALL>(depth, ids, a + LANES, (depths(LANES), all), id, counts);
        }
        return 0;
    }
    let mut written = 0u64;
    for (k, (d, i)) in depth[a..b].iter_mut().zip(&mut ids[a..b]).enumerate() {
        let z = row + dz * (f64::from(x0 + k as i32) + 0.5);
        let take = if NEAR_SMALL { z < *d } else { z > *d };
        *d = std::hint::select_unpredictable(take, z, *d);
        *i = std::hint::select_unpredictable(take, id, *i);
        written += u64::from(take);
    }
    written
}

/// For a short span of n pixels, each lane's offset from the first centre: its lane number,
/// or NaN past the span's end.
const LANE_OFFSETS: [[f64; 2 * LANES]; 2 * LANES + 1] = {
    let mut table = [[f64::NAN; 2 * LANES]; 2 * LANES + 1];
    let mut n = 0;
    while n <= 2 * LANES {
        let mut k = 0;
        while k < n {
            table[n][k] = k as f64;
            k += 1;
        }
        n += 1;
    }
    table
};

/// The depth test of the [`LANES`] pixels from `at` at the depths `z`, of the lanes that are
/// `inside`: the rest, and a lane whose depth is NaN, fail it and keep their depths and ids.
///
/// A short span passes every lane inside and a NaN depth past its end: the nearer of z and the
/// stored depth is then the new depth, one min (or max) a pair of lanes with SSE2, where a mask
/// cost a compare, an and and a three-instruction select (measured: BENCHMARKS.md, "The fast
/// path's design choices"). A small triangle passes the mask its edge functions
/// give, which AVX-512 applies in the compare itself.
#[inline(always)]
pub(super) fn lanes<const NEAR_SMALL: bool>(
    depth: &mut [f64],
    ids: &mut [u32],
    at: usize,
    (z, inside): ([f64; LANES], [bool; LANES]),
    id: u32,
    counts: &mut [u32; LANES],
) {
    let d: &mut [f64; LANES] = (&mut depth[at..at + LANES]).try_into().expect("LANES long");
    let i: &mut [u32; LANES] = (&mut ids[at..at + LANES]).try_into().expect("LANES long");
    // Every load before every store, into local arrays: the compiler then needs no proof that
    // the depths and ids do not overlap to make each array one vector (it kept them scalar).
    let (stored, stored_ids) = (*d, *i);
    let (mut new, mut new_ids) = ([0.0; LANES], [0u32; LANES]);
    for (k, &z) in z.iter().enumerate() {
        let nearer = if NEAR_SMALL { z < stored[k] } else { z > stored[k] };
        let take = inside[k] & nearer;
        new[k] = std::hint::select_unpredictable(take, z, stored[k]);
        new_ids[k] = std::hint::select_unpredictable(take, id, stored_ids[k]);
        counts[k] += u32::from(take);
    }
    (*d, *i) = (new, new_ids);
}
