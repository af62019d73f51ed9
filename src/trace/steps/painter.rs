use serde::{Deserialize, Serialize};

/// The painter's tests, by the notes' letters: each asks whether Q can *not* obscure P, so
/// that P may be painted before Q; the first that passes settles the pair.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum PainterTest {
    /// The z-extents do not overlap: z_Q max < z_P min (Q entirely nearer).
    A,
    /// The y-extents do not overlap.
    B,
    /// The x-extents do not overlap.
    C,
    /// P lies entirely on the opposite side of Q's plane from the viewpoint.
    D,
    /// Q lies entirely on the same side of P's plane as the viewpoint.
    E,
    /// The projections of P and Q on the screen do not overlap.
    F,
}

impl PainterTest {
    /// The notes' letter of the test, `a` to `f`.
    pub fn letter(self) -> char {
        match self {
            PainterTest::A => 'a',
            PainterTest::B => 'b',
            PainterTest::C => 'c',
            PainterTest::D => 'd',
            PainterTest::E => 'e',
            PainterTest::F => 'f',
        }
    }
}

/// A piece made by a split: its name and vertices.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PieceStep {
    /// `Q.1` (the part on the far side of the plane from the viewpoint) or `Q.2` (the near part).
    pub polygon: String,
    /// The piece's vertices in screen space (x, y in pixels, z the depth), in order.
    pub vertices: Vec<(f64, f64, f64)>,
}

/// The painter's depth sort (notes, Depth Sorts (Painter's Algo)), in the order the algorithm
/// takes its steps. Polygons are named by their ids (a piece of a split by `id.1`, `id.2`); P
/// is the polygon at the far end of the list, about to be painted, and Q one it may obscure.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum PainterStep {
    /// Step 1: the polygons sorted by decreasing depth (farthest z-extent end first; at equal
    /// depth the polygon listed later in the scene first, so the one listed first is painted
    /// over it: the tie rule).
    Sorted {
        /// The polygons' ids, farthest first.
        order: Vec<String>,
    },
    /// Step 3: one test on the pair (P, Q), P the polygon about to be painted.
    Test {
        /// P, the polygon about to be painted.
        p: String,
        /// Q, a polygon whose z-extent overlaps P's.
        q: String,
        /// Which of the tests (a)-(f) was applied.
        test: PainterTest,
        /// Whether it passed: Q cannot obscure P by this test.
        passed: bool,
    },
    /// Notes (10)-(11): every test failed; can Q be painted before P? Test (d) or (e) with the
    /// roles swapped: Q behind P's plane (`D`), or P on the viewer's side of Q's plane (`E`).
    Reversed {
        /// P, the polygon that was about to be painted.
        p: String,
        /// Q, the polygon that may obscure it.
        q: String,
        /// `D` or `E`, applied with P and Q's roles swapped.
        test: PainterTest,
        /// Whether it passed: Q may be painted before P.
        passed: bool,
    },
    /// Step 3b: Q moves ahead of P in the list and is marked as swapped.
    Swap {
        /// P, which now waits behind Q.
        p: String,
        /// Q, moved to the far end of the list.
        q: String,
    },
    /// Step 3b: `polygon` (already swapped, or with no order against `by`) is divided by the
    /// plane of `by` into pieces, which replace it in the list.
    Split {
        /// The polygon divided.
        polygon: String,
        /// The polygon whose plane divides it.
        by: String,
        /// The cutting plane's unit normal (A, B, C), in screen space.
        normal: (f64, f64, f64),
        /// The plane's D: Ax + By + Cz + D = 0.
        d: f64,
        /// The pieces kept (a sliver dropped is not among them).
        pieces: Vec<PieceStep>,
    },
    /// A piece of a split whose area is below the sliver bound is dropped.
    SliverDropped {
        /// The piece's name (`id.1` or `id.2`).
        polygon: String,
        /// Its area in screen space (Newell's, of the piece as it lies in its plane).
        area: f64,
    },
    /// The bound on splits is reached: from here on P is painted where the order is unresolved.
    SplitBoundReached {
        /// How many splits were made.
        splits: usize,
    },
    /// No plane of the pair (nor of a swapped polygon) cuts either: P is painted as it is.
    Unresolved {
        /// P, painted as it is.
        p: String,
        /// Q, the polygon it could not be ordered against.
        q: String,
    },
    /// Step 3a: every Q passed a test; P is scan-converted.
    Paint {
        /// The polygon (or piece) painted.
        polygon: String,
    },
}
