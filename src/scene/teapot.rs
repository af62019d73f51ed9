//! Newell's teapot (1975): 32 bicubic Bézier patches over 290 control points (`data/teapot.ron`,
//! public domain; data/README.md says where the numbers come from), and its tessellation into
//! triangles with analytic vertex normals, seen in a fixed three-quarter view.
//!
//! A patch is P(u, v) = Σᵢ Σⱼ Bᵢ(u) Bⱼ(v) Pᵢⱼ over the cubic Bernstein basis, i the row of its 4 × 4
//! control points and j the column. Its outward normal is ∂P/∂v × ∂P/∂u (the data's rows run
//! from the top of each part downwards). The view is an affine map, and a Bézier patch's image
//! under an affine map is the patch of the mapped control points, so every patch is mapped to the
//! screen once and evaluated there.
//!
//! Degenerate normals: the lid's four top patches and the bottom's four have their whole first
//! row at one point (the knob's pole, the bottom's centre), where ∂P/∂v = 0 and the cross
//! product vanishes. There the normal is taken a small step into the patch (u = 10⁻⁴), the limit
//! the surface's normal tends to (the axis, up or down); the triangles of that row with two
//! vertices at the pole have no area and are dropped (n per degenerate patch: 32·2·n² − 8n
//! triangles in all).
//!
//! Newell's lid reaches 1.3 from the axis at its rim and the body's opening 1.4, a gap through
//! which the inside (which the model lacks) would show as a ring; as three.js does, the lid's x and y are
//! widened by 1.077 to close it ([`LID_WIDENING`]).

use std::sync::OnceLock;

use glam::{DMat3, DVec3};
use serde::Deserialize;

/// The model file, embedded.
const RON: &str = include_str!("../../data/teapot.ron");

/// The widening of the lid's x and y that closes the gap at the rim (1.4 / 1.3, rounded).
pub const LID_WIDENING: f64 = 1.077;

/// The file's shape.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TeapotFile {
    index_base: usize,
    patches: Vec<PatchFile>,
    vertices: Vec<(f64, f64, f64)>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PatchFile {
    part: String,
    points: Vec<usize>,
}

/// One bicubic patch: the part of the teapot it belongs to and its 4 × 4 control points, row by row.
#[derive(Debug, Clone, PartialEq)]
pub struct Patch {
    /// `rim`, `body`, `handle`, `spout`, `lid` or `bottom`.
    pub part: String,
    /// The control points P₀₀ … P₃₃, row-major.
    pub points: [DVec3; 16],
}

/// The model as tabulated: the patches, and the number of control points they share.
#[derive(Debug, Clone, PartialEq)]
pub struct Teapot {
    /// The 32 patches, in the file's order (the lid widened by [`LID_WIDENING`]).
    pub patches: Vec<Patch>,
    /// The control points tabulated (290).
    pub vertices: usize,
}

/// The teapot, read from the embedded file once.
///
/// # Panics
///
/// Only if the embedded `data/teapot.ron` does not parse, which a unit test rules out for every build.
pub fn teapot() -> &'static Teapot {
    static TEAPOT: OnceLock<Teapot> = OnceLock::new();
    TEAPOT.get_or_init(|| {
        let file: TeapotFile = crate::ron_io::parse_ron(RON, std::path::Path::new("data/teapot.ron"))
            .unwrap_or_else(|e| panic!("the embedded teapot: {e}"));
        let vertex = |i: usize| {
            let (x, y, z) = file.vertices[i - file.index_base];
            DVec3::new(x, y, z)
        };
        let patches = file
            .patches
            .iter()
            .map(|p| {
                let widen =
                    if p.part == "lid" { DVec3::new(LID_WIDENING, LID_WIDENING, 1.0) } else { DVec3::ONE };
                assert_eq!(p.points.len(), 16, "the embedded teapot: a patch of {} points", p.points.len());
                Patch { part: p.part.clone(), points: std::array::from_fn(|k| vertex(p.points[k]) * widen) }
            })
            .collect();
        Teapot { patches, vertices: file.vertices.len() }
    })
}

/// The cubic Bernstein basis at t and its derivative.
fn bernstein(t: f64) -> ([f64; 4], [f64; 4]) {
    let s = 1.0 - t;
    (
        [s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t],
        [-3.0 * s * s, 3.0 * s * s - 6.0 * t * s, 6.0 * t * s - 3.0 * t * t, 3.0 * t * t],
    )
}

impl Patch {
    /// The point at (u, v) and the two partial derivatives ∂P/∂u, ∂P/∂v.
    pub fn eval(&self, u: f64, v: f64) -> (DVec3, DVec3, DVec3) {
        let ((bu, du), (bv, dv)) = (bernstein(u), bernstein(v));
        let (mut p, mut pu, mut pv) = (DVec3::ZERO, DVec3::ZERO, DVec3::ZERO);
        for i in 0..4 {
            for j in 0..4 {
                let c = self.points[i * 4 + j];
                p += bu[i] * bv[j] * c;
                pu += du[i] * bv[j] * c;
                pv += bu[i] * dv[j] * c;
            }
        }
        (p, pu, pv)
    }

    /// The point at (u, v) and the unit normal there, ∂P/∂v × ∂P/∂u times `orientation` (±1:
    /// −1 for a patch mapped by a reflection); at a pole, where the cross product vanishes, the
    /// normal a step of 10⁻⁴ into the patch.
    pub fn point_normal(&self, u: f64, v: f64, orientation: f64) -> (DVec3, DVec3) {
        let (p, pu, pv) = self.eval(u, v);
        let mut n = pv.cross(pu);
        if n.length_squared() <= 1e-20 * (pu.length_squared() + pv.length_squared()).max(1e-300) {
            // The pole: the neighbouring parameter's normal.
            let step = if u < 0.5 { 1e-4 } else { -1e-4 };
            let (_, pu, pv) = self.eval(u + step, v);
            n = pv.cross(pu);
        }
        (p, orientation * n.normalize())
    }

    /// The patch mapped by `view`.
    pub fn mapped(&self, view: &View) -> Patch {
        Patch { part: self.part.clone(), points: self.points.map(|p| view.map(p)) }
    }
}

/// An affine map from the model to the screen (x right, y down, z away from the viewer).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// The linear part.
    pub linear: DMat3,
    /// The translation.
    pub offset: DVec3,
}

impl View {
    /// A point's image.
    pub fn map(&self, p: DVec3) -> DVec3 {
        self.linear * p + self.offset
    }

    /// +1 if the map keeps orientation, −1 if it mirrors (normals by the cross product flip).
    pub fn orientation(&self) -> f64 {
        self.linear.determinant().signum()
    }

    /// The three-quarter view: the teapot turned 35° about its vertical axis (the spout towards
    /// the viewer's right and front) and seen from 25° above, scaled to fill `width` × `height`
    /// pixels within a margin of 4% (by its control points, whose hull holds the surface),
    /// centred, nearest depth at 10.
    pub fn three_quarter(width: u32, height: u32) -> View {
        let (turn, tilt) = (35f64.to_radians(), 25f64.to_radians());
        // Model (x, y, z up) → (screen x, depth, up) turned about z, then tilted about x.
        let turned = DMat3::from_cols(
            DVec3::new(turn.cos(), turn.sin(), 0.0),
            DVec3::new(-turn.sin(), turn.cos(), 0.0),
            DVec3::Z,
        );
        // (x, depth, up) → screen (x, y down, depth): the viewer above looks down by `tilt`.
        let to_screen = DMat3::from_cols(
            DVec3::X,
            DVec3::new(0.0, -tilt.sin(), tilt.cos()),
            DVec3::new(0.0, -tilt.cos(), -tilt.sin()),
        );
        let rotation = to_screen * turned;
        let points = teapot().patches.iter().flat_map(|p| p.points).map(|p| rotation * p);
        let (lo, hi) =
            points.fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), p| (lo.min(p), hi.max(p)));
        let (w, h) = (width as f64, height as f64);
        let scale = (0.92 * w / (hi.x - lo.x)).min(0.92 * h / (hi.y - lo.y));
        let centre = (lo + hi) / 2.0 * scale;
        let offset = DVec3::new(w / 2.0 - centre.x, h / 2.0 - centre.y, 10.0 - lo.z * scale);
        View { linear: rotation * scale, offset }
    }
}

/// Where a tessellation's vertex lies on the surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePoint {
    /// The patch's index.
    pub patch: usize,
    /// The parameter u of the patch's P(u, v), 0..1.
    pub u: f64,
    /// The parameter v, 0..1.
    pub v: f64,
}

/// The teapot as triangles on the screen.
#[derive(Debug, Clone, PartialEq)]
pub struct Tessellation {
    /// The grid of each patch is `level` × `level` quads.
    pub level: usize,
    /// Vertex positions (screen space).
    pub positions: Vec<DVec3>,
    /// Unit outward normals (screen space).
    pub normals: Vec<DVec3>,
    /// Each vertex's patch and (u, v).
    pub surface: Vec<SurfacePoint>,
    /// Triangles, wound so that their normal by the right-hand rule points outwards.
    pub triangles: Vec<[usize; 3]>,
    /// The triangles dropped for having no area (at the poles).
    pub dropped: usize,
    /// The patches mapped to the screen.
    pub patches: Vec<Patch>,
    /// +1, or −1 if the view mirrors.
    pub orientation: f64,
}

/// The teapot's patches evaluated on a `level` × `level` grid of (u, v) each,
/// seen by `view`: two triangles per grid square, those with two vertices at one point dropped.
/// Level 1 (the corners alone) would flatten some patches to a line: levels below 2 are raised to 2.
pub fn tessellate(level: usize, view: &View) -> Tessellation {
    let level = level.max(2);
    let orientation = view.orientation();
    let patches: Vec<Patch> = teapot().patches.iter().map(|p| p.mapped(view)).collect();
    let mut t = Tessellation {
        level,
        positions: Vec::new(),
        normals: Vec::new(),
        surface: Vec::new(),
        triangles: Vec::new(),
        dropped: 0,
        patches: Vec::new(),
        orientation,
    };
    // Two vertices at one point: a pole (positions there agree to rounding).
    let scale = view.linear.x_axis.length();
    let same = |a: DVec3, b: DVec3| (a - b).length() <= 1e-9 * scale;
    for (index, patch) in patches.iter().enumerate() {
        let first = t.positions.len();
        for i in 0..=level {
            for j in 0..=level {
                let (u, v) = (i as f64 / level as f64, j as f64 / level as f64);
                let (p, n) = patch.point_normal(u, v, orientation);
                t.positions.push(p);
                t.normals.push(n);
                t.surface.push(SurfacePoint { patch: index, u, v });
            }
        }
        let at = |i: usize, j: usize| first + i * (level + 1) + j;
        for i in 0..level {
            for j in 0..level {
                for tri in
                    [[at(i, j), at(i, j + 1), at(i + 1, j + 1)], [at(i, j), at(i + 1, j + 1), at(i + 1, j)]]
                {
                    let [a, b, c] = tri.map(|k| t.positions[k]);
                    if same(a, b) || same(b, c) || same(a, c) {
                        t.dropped += 1;
                        continue;
                    }
                    // Wind by the right-hand rule along the vertices' outward normals.
                    let outward: DVec3 = tri.iter().map(|&k| t.normals[k]).sum();
                    let mut tri = tri;
                    if (b - a).cross(c - a).dot(outward) < 0.0 {
                        tri.swap(1, 2);
                    }
                    t.triangles.push(tri);
                }
            }
        }
    }
    t.patches = patches;
    t
}

#[cfg(test)]
mod tests {
    use std::collections::HashMap;

    use super::*;

    #[test]
    fn the_data_has_32_patches_of_16_points_over_290_vertices() {
        let file: TeapotFile =
            crate::ron_io::parse_ron(RON, std::path::Path::new("data/teapot.ron")).unwrap();
        assert_eq!(file.index_base, 0);
        assert_eq!(file.patches.len(), 32);
        assert!(file.patches.iter().all(|p| p.points.len() == 16));
        assert_eq!(file.vertices.len(), 290);
        // Every control point is used, and none beyond the table.
        let mut used = vec![false; 290];
        for p in &file.patches {
            for &i in &p.points {
                used[i] = true;
            }
        }
        assert!(used.iter().all(|&u| u));
        let parts: Vec<&str> = file.patches.iter().map(|p| p.part.as_str()).collect();
        let count = |name: &str| parts.iter().filter(|&&p| p == name).count();
        assert_eq!(["rim", "body", "handle", "spout", "lid", "bottom"].map(count), [4, 8, 4, 4, 8, 4]);
        // The teapot is symmetric about y = 0: every control point has its mirror (x, −y, z),
        // which a slip in copying a number would break.
        for &(x, y, z) in &file.vertices {
            assert!(file.vertices.contains(&(x, -y, z)), "({x}, {y}, {z}) has no mirror");
        }
        // Newell's dimensions: the knob's top at z = 3.15 on the axis, the base's centre at 0.
        assert_eq!(file.vertices[203], (0.0, 0.0, 3.15));
        assert_eq!(file.vertices[265], (0.0, 0.0, 0.0));
    }

    #[test]
    fn triangles_counts_areas_and_unit_normals() {
        let view = View::three_quarter(200, 125);
        for n in [2, 3, 5] {
            let t = tessellate(n, &view);
            // 8 patches (the lid's top four, the bottom's four) have a pole along one side.
            assert_eq!(t.dropped, 8 * n, "level {n}");
            assert_eq!(t.triangles.len(), 32 * 2 * n * n - 8 * n, "level {n}");
            for tri in &t.triangles {
                let [a, b, c] = tri.map(|k| t.positions[k]);
                assert!((b - a).cross(c - a).length() > 1e-9, "level {n}: a triangle with no area");
            }
            for normal in &t.normals {
                assert!((normal.length() - 1.0).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn the_rim_body_and_bottom_close_but_for_the_opening() {
        // Edges used by one triangle only, matched by position: the rim, body and bottom form
        // one surface whose only boundary is the rim's inner circle, 4 patches × n edges.
        let n = 4;
        let t = tessellate(n, &View::three_quarter(200, 125));
        let key = |p: DVec3| (p * 1e6).round().to_array().map(|c| c as i64);
        let mut edges: HashMap<_, usize> = HashMap::new();
        for tri in &t.triangles {
            if !matches!(t.patches[t.surface[tri[0]].patch].part.as_str(), "rim" | "body" | "bottom") {
                continue;
            }
            for k in 0..3 {
                let (a, b) = (key(t.positions[tri[k]]), key(t.positions[tri[(k + 1) % 3]]));
                *edges.entry(if a < b { (a, b) } else { (b, a) }).or_default() += 1;
            }
        }
        assert!(edges.values().all(|&c| c <= 2), "an edge shared by three triangles");
        assert_eq!(edges.values().filter(|&&c| c == 1).count(), 4 * n);
    }

    #[test]
    fn the_normals_point_out() {
        // The signed volume by the divergence theorem is positive for outward normals (the
        // surface is not closed at the spout's tip and the handle's ends: close enough), and
        // the normals at the knob's pole and the bottom's centre are the axis, up and down.
        let view = View::three_quarter(200, 125);
        let t = tessellate(6, &view);
        let volume: f64 = t
            .triangles
            .iter()
            .map(|tri| {
                let [a, b, c] = tri.map(|k| t.positions[k]);
                a.dot((b - a).cross(c - a)) / 6.0
            })
            .sum();
        assert!(volume * t.orientation > 0.0, "{volume}");
        let up = view.linear * DVec3::Z;
        let mut poles = 0;
        for (i, s) in t.surface.iter().enumerate() {
            let patch = &t.patches[s.patch];
            // A patch whose first row is one point: its pole.
            if s.u == 0.0 && patch.points[..4].iter().all(|&p| p == patch.points[0]) {
                let expected = if patch.part == "lid" { 1.0 } else { -1.0 };
                assert!((t.normals[i].dot(up.normalize()) - expected).abs() < 1e-6, "{:?}", t.normals[i]);
                poles += 1;
            }
        }
        assert_eq!(poles, 8 * 7, "8 patches with a pole, 7 vertices along it each");
    }

    #[test]
    fn the_view_fits_the_viewport() {
        let (w, h) = (200, 125);
        let t = tessellate(8, &View::three_quarter(w, h));
        for p in &t.positions {
            assert!(p.x > 0.0 && p.x < w as f64 && p.y > 0.0 && p.y < h as f64 && p.z >= 10.0 - 1e-9, "{p}");
        }
    }
}
