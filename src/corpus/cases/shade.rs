//! The shading cases: the pieces of Gouraud and Phong shading the notes work through — the
//! vertex normal N_V, a span's first pixel and its walk, a normal interpolated down an edge.
//!
//! ```ron
//! VertexNormal(source: "..", normals: [(0.0, 0.0, -1.0), (1.0, 0.0, 0.0)], expect: (output: (..)))
//! GouraudSpan(source: "..", sampling: Notes, a: (2.3, 0.2), b: (8.3, 0.8), expect: (output: [(3, 0.27), ..]))
//! PhongEdge(source: "..", n1: (..), y1: 2.0, n2: (..), y2: 10.0, rows: [2, 5], expect: (output: [(..), ..]))
//! ```

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::corpus::{Expect, Family, RunError, Tolerance};
use crate::light::unit;
use crate::shade::interpolate::{EdgeWalk, SpanWalk, notes_first_pixel};
use crate::shade::vertex_normal::average;
use crate::trace::{ShadeStep, Step, Tracer};

macro_rules! family {
    ($ty:ty, $out:ty) => {
        impl Family for $ty {
            type Output = $out;
            fn source(&self) -> &str {
                &self.source
            }
            fn tolerance(&self) -> Tolerance {
                self.tolerance
            }
            fn expect(&self) -> &Expect<Self::Output> {
                &self.expect
            }
            fn run<T: Tracer>(&self, t: &mut T) -> Result<Self::Output, RunError> {
                self.compute(t)
            }
        }
    };
}

/// The normal at a vertex shared by polygons with the given normals (normalised first).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VertexNormalCase {
    /// Where the case comes from: a section of the notes, or "hand calculation: ..".
    pub source: String,
    /// The float tolerance: |got − expected| ≤ atol + rtol·|expected| (rtol 1e-9, atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// The normals of the polygons sharing the vertex.
    pub normals: Vec<DVec3>,
    /// N_V.
    pub expect: Expect<DVec3>,
}

impl VertexNormalCase {
    fn compute<T: Tracer>(&self, t: &mut T) -> Result<DVec3, RunError> {
        let mut sum = DVec3::ZERO;
        let mut first = None;
        for (i, &n) in self.normals.iter().enumerate() {
            let n = unit(&format!("normals[{i}]"), n, t)?;
            first.get_or_insert(n);
            sum += n;
        }
        let first = first
            .ok_or_else(|| RunError::Input("normals: at least one polygon must share the vertex".into()))?;
        let polygons: Vec<usize> = (0..self.normals.len()).collect();
        Ok(average(0, &polygons, sum, first, t))
    }
}
family!(VertexNormalCase, DVec3);

/// Where a span is sampled.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Sampling {
    /// The notes: integer x from C_x = floor(A_x) + 1 to D_x = floor(B_x) (the notes leave D_x
    /// unstated; this is the last integer x <= B_x).
    Notes,
    /// chiaro: pixel centres x + 0.5 with A_x <= x + 0.5 < B_x (the top-left rule).
    Centres,
}

/// One span of a Gouraud-shaded polygon, a single channel: (x, shade) at both ends.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GouraudSpanCase {
    /// Where the case comes from: a section of the notes, or "hand calculation: ..".
    pub source: String,
    /// The float tolerance: |got − expected| ≤ atol + rtol·|expected| (rtol 1e-9, atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// Which pixels of the span are shaded: the notes' integer x, or pixel centres.
    pub sampling: Sampling,
    /// (A_x, A_s).
    pub a: (f64, f64),
    /// (B_x, B_s).
    pub b: (f64, f64),
    /// (x, shade) for every pixel.
    pub expect: Expect<Vec<(i64, f64)>>,
}

impl GouraudSpanCase {
    fn compute<T: Tracer>(&self, t: &mut T) -> Result<Vec<(i64, f64)>, RunError> {
        let ((a_x, a_s), (b_x, b_s)) = (self.a, self.b);
        if ![a_x, a_s, b_x, b_s].iter().all(|v| v.is_finite()) || b_x < a_x {
            return Err(RunError::Input("a, b: finite, with A_x <= B_x".into()));
        }
        let (a, b) = (DVec3::splat(a_s), DVec3::splat(b_s));
        let (first, last, mut walk) = match self.sampling {
            Sampling::Notes => {
                let (c_x, c_s, gradient) = notes_first_pixel(a_x, a, b_x, b);
                t.emit(|| {
                    Step::Shade(ShadeStep::NotesSpan {
                        a_x,
                        c_x,
                        c_s: c_s.to_array(),
                        gradient: gradient.to_array(),
                    })
                });
                (c_x, b_x.floor() as i64, SpanWalk { value: c_s, gradient })
            }
            Sampling::Centres => {
                let first = (a_x - 0.5).ceil() as i64;
                let last = (b_x - 0.5).ceil() as i64 - 1;
                let walk = SpanWalk::start(a_x, a, b_x, b, first);
                t.emit(|| {
                    Step::Shade(ShadeStep::Span {
                        polygon: 0,
                        row: 0,
                        first,
                        last,
                        a_x,
                        a: a.to_array(),
                        b_x,
                        b: b.to_array(),
                        gradient: walk.gradient.to_array(),
                        start: walk.value.to_array(),
                    })
                });
                (first, last, walk)
            }
        };
        let mut out = Vec::new();
        for x in first..=last {
            let shade = walk.next_value();
            t.emit(|| Step::Shade(ShadeStep::Pixel { x, y: 0, shade: shade.to_array() }));
            out.push((x, shade.x));
        }
        Ok(out)
    }
}
family!(GouraudSpanCase, Vec<(i64, f64)>);

/// A normal interpolated down the edge from vertex 1 to vertex 2, at the centre lines of rows.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PhongEdgeCase {
    /// Where the case comes from: a section of the notes, or "hand calculation: ..".
    pub source: String,
    /// The float tolerance: |got − expected| ≤ atol + rtol·|expected| (rtol 1e-9, atol 1e-15 unless given).
    #[serde(default)]
    pub tolerance: Tolerance,
    /// N1, the normal at vertex 1.
    pub n1: DVec3,
    /// y1, vertex 1's screen y (pixels, down).
    pub y1: f64,
    /// N2, the normal at vertex 2.
    pub n2: DVec3,
    /// y2, vertex 2's screen y.
    pub y2: f64,
    /// The rows (increasing), sampled at y = row + 0.5.
    pub rows: Vec<i64>,
    /// For each row: the interpolated normal and its renormalised unit vector.
    pub expect: Expect<Vec<(DVec3, DVec3)>>,
}

impl PhongEdgeCase {
    fn compute<T: Tracer>(&self, t: &mut T) -> Result<Vec<(DVec3, DVec3)>, RunError> {
        let n1 = unit("n1", self.n1, t)?;
        let n2 = unit("n2", self.n2, t)?;
        let Some(&row0) = self.rows.first() else { return Ok(Vec::new()) };
        let mut walk = EdgeWalk::start(self.y1, n1, self.y2, n2, row0);
        t.emit(|| {
            Step::Shade(ShadeStep::Edge {
                polygon: 0,
                edge: 0,
                row: row0,
                start: walk.value.to_array(),
                step: walk.step.to_array(),
            })
        });
        let mut out = Vec::new();
        for &row in &self.rows {
            walk.advance_to(row);
            let n = walk.value;
            out.push((n, crate::shade::phong::renormalise(0, row, n, t)));
        }
        Ok(out)
    }
}
family!(PhongEdgeCase, Vec<(DVec3, DVec3)>);
