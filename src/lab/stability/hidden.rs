//! Hidden surfaces where they are fragile: how many pixels change when every vertex is
//! jittered by ε, for the z-buffer, the painter's and Warnock's, and whether the changes stay
//! on the edges (silhouettes and intersection lines), where they belong, and agree across the
//! methods; the painter's algorithm on cycles and interpenetration (it terminates, and the
//! splits are counted); Warnock's subdivision on many small polygons (its depth stays bounded).

use glam::{DVec2, DVec3};

use super::{Table, sci};
// The same deterministic generator as the hidden-surface chart, so the tables are the same on every run.
use crate::hidden::zbuffer::BACKGROUND;
use crate::hidden::{painter, warnock};
use crate::random::Lcg;
use crate::render;
use crate::scene::{DepthConvention, Scene, SceneError, SceneSpec};
use crate::trace::{Decision, NoTrace};

/// The test scene's size in pixels.
const WIDTH: u32 = 96;
const HEIGHT: u32 = 72;

/// Twenty overlapping, some interpenetrating, triangles over the viewport, each vertex moved
/// by `eps` (a fraction of the viewport's diagonal) in a fixed pseudo-random direction.
///
/// # Panics
///
/// Never for a finite `eps` small enough to keep the triangles valid (the table's values); the scene is
/// validated with `expect`.
pub fn jitter_scene(eps: f64) -> Scene {
    let mut shape = Lcg(7);
    let mut jitter = Lcg(99);
    let (w, h) = (f64::from(WIDTH), f64::from(HEIGHT));
    let diagonal = w.hypot(h);
    let polygons = (0..20)
        .map(|_| {
            (0..3)
                .map(|_| {
                    let p =
                        DVec3::new(shape.next_f64() * w, shape.next_f64() * h, 1.0 + 9.0 * shape.next_f64());
                    let d =
                        DVec3::new(jitter.next_f64() - 0.5, jitter.next_f64() - 0.5, jitter.next_f64() - 0.5);
                    p + d.normalize_or_zero() * eps * diagonal
                })
                .collect()
        })
        .collect::<Vec<Vec<DVec3>>>();
    let spec = SceneSpec::from_polygons(WIDTH, HEIGHT, DepthConvention::NearIsSmall, polygons);
    Scene::from_spec(&spec).expect("the jitter scene's triangles are valid")
}

/// Pixels whose 3×3 neighbourhood holds more than one id: silhouette edges and the lines
/// where polygons interpenetrate.
fn edge_pixels(ids: &[u32]) -> Vec<bool> {
    let (w, h) = (WIDTH as i64, HEIGHT as i64);
    let at = |x: i64, y: i64| ids[(y.clamp(0, h - 1) * w + x.clamp(0, w - 1)) as usize];
    (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .map(|(x, y)| {
            let c = at(x, y);
            (-1..=1).any(|dy| (-1..=1).any(|dx| at(x + dx, y + dy) != c))
        })
        .collect()
}

/// The hidden-surface methods the stability tables compare.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HiddenMethod {
    /// The depth buffer (the fast path: the same ids as the traced one).
    ZBuffer,
    /// The painter's depth sort with splitting.
    Painter,
    /// Warnock's area subdivision.
    Warnock,
}

impl HiddenMethod {
    /// Every method, the z-buffer first (the others are compared with it).
    pub const ALL: [HiddenMethod; 3] = [HiddenMethod::ZBuffer, HiddenMethod::Painter, HiddenMethod::Warnock];

    /// Its name in the tables.
    pub fn name(self) -> &'static str {
        match self {
            HiddenMethod::ZBuffer => "z-buffer",
            HiddenMethod::Painter => "painter's",
            HiddenMethod::Warnock => "Warnock",
        }
    }

    /// The id buffer of `scene` ([`BACKGROUND`] where nothing is seen).
    pub fn ids(self, scene: &Scene) -> Vec<u32> {
        match self {
            HiddenMethod::ZBuffer => render::ids(scene, render::Method::ZBuffer),
            HiddenMethod::Painter => render::ids(scene, render::Method::Painter(Default::default())),
            HiddenMethod::Warnock => render::ids(scene, render::Method::Warnock),
        }
    }
}

/// One method's unjittered picture of [`jitter_scene`] and its edge pixels, rendered once and
/// compared with every jittered one.
pub struct Jitter {
    /// The method.
    pub method: HiddenMethod,
    base: Vec<u32>,
    edges: Vec<bool>,
}

/// What a jitter changed.
#[derive(Debug, Clone, PartialEq)]
pub struct JitterChange {
    /// The jittered picture.
    pub ids: Vec<u32>,
    /// The fraction of pixels whose visible polygon changed.
    pub changed: f64,
    /// The fraction of the changed pixels that lie on edge pixels of the unjittered picture
    /// (1 when none changed).
    pub on_edges: f64,
}

impl Jitter {
    /// Renders the unjittered scene with `method`.
    pub fn new(method: HiddenMethod) -> Jitter {
        let base = method.ids(&jitter_scene(0.0));
        let edges = edge_pixels(&base);
        Jitter { method, base, edges }
    }

    /// Renders the scene jittered by `eps` and compares.
    pub fn change(&self, eps: f64) -> JitterChange {
        let ids = self.method.ids(&jitter_scene(eps));
        let changed: Vec<usize> = (0..ids.len()).filter(|&i| self.base[i] != ids[i]).collect();
        let on = changed.iter().filter(|&&i| self.edges[i]).count();
        JitterChange {
            changed: changed.len() as f64 / ids.len() as f64,
            on_edges: if changed.is_empty() { 1.0 } else { on as f64 / changed.len() as f64 },
            ids,
        }
    }
}

/// For a jitter `eps`: the fraction of pixels whose visible polygon changes (z-buffer), and
/// the fraction of those changes that fall on edge pixels of the unjittered image. (For
/// several ε, make one [`Jitter`] and call [`Jitter::change`] for each: the base picture is
/// rendered once.)
pub fn jitter_change(eps: f64) -> (f64, f64) {
    let c = Jitter::new(HiddenMethod::ZBuffer).change(eps);
    (c.changed, c.on_edges)
}

/// The jitters of the vertex-jitter table: 1e-9 to 1e-3 of the viewport's diagonal.
pub const JITTERS: [f64; 5] = [1e-9, 1e-7, 1e-5, 1e-4, 1e-3];

/// Every method under vertex jitter, and whether they still agree.
pub fn vertex_jitter() -> Table {
    let mut t = Table::new(
        "Hidden surfaces: vertex jitter",
        "Twenty overlapping and interpenetrating triangles in 96 × 72 pixels, every vertex moved \
         by ε times the viewport's diagonal in a fixed pseudo-random direction, drawn by the \
         z-buffer, the painter's algorithm and Warnock's. *Changed* is the fraction of pixels \
         whose visible polygon changes; *on edges* the smallest, over the three methods, fraction \
         of those that lie next to a silhouette or an intersection line of the method's \
         unjittered image; *disagree* counts the pixels where the painter's or Warnock's jittered \
         picture differs from the z-buffer's. Sampling at pixel centres with exact edge functions, \
         a small jitter can only move edges: the changes stay on the edges, grow with ε, and the \
         three methods move the same pixels.",
        &[
            "ε (of the diagonal)",
            "changed: z-buffer",
            "painter's",
            "Warnock",
            "on edges",
            "disagree",
            "background pixels",
        ],
    );
    let jitters: Vec<Jitter> = HiddenMethod::ALL.iter().map(|&m| Jitter::new(m)).collect();
    let background = jitters[0].base.iter().filter(|&&i| i == BACKGROUND).count();
    for eps in JITTERS {
        let changes: Vec<JitterChange> = jitters.iter().map(|j| j.change(eps)).collect();
        let on_edges = changes.iter().map(|c| c.on_edges).fold(1.0, f64::min);
        let disagree: usize = changes[1..]
            .iter()
            .map(|c| c.ids.iter().zip(&changes[0].ids).filter(|(a, b)| a != b).count())
            .sum();
        t.row(vec![
            sci(eps),
            sci(changes[0].changed),
            sci(changes[1].changed),
            sci(changes[2].changed),
            format!("{on_edges:.3}"),
            disagree.to_string(),
            background.to_string(),
        ]);
    }
    t
}

/// Three sticks in a cycle (each over the next at one end and under the previous at the
/// other, none piercing another), their depth changing by `tilt` per pixel along each stick.
/// An error (naming the field) for a tilt that makes a depth non-finite.
///
/// # Errors
///
/// [`SceneError`] naming the field when a tilt makes a depth non-finite or too large.
pub fn cyclic_sticks(tilt: f64) -> Result<Scene, SceneError> {
    let c = DVec2::new(f64::from(WIDTH) / 2.0, f64::from(HEIGHT) / 2.0);
    let corner = |k: usize| {
        let a = (-90.0 + 120.0 * k as f64).to_radians();
        c + 24.0 * DVec2::new(a.cos(), a.sin())
    };
    let sticks = (0..3).map(|k| {
        let (v, w) = (corner(k), corner((k + 1) % 3));
        let u = (w - v).normalize();
        let n = DVec2::new(-u.y, u.x) * 4.0;
        let (a, b) = (v - 10.0 * u, w + 10.0 * u);
        let length = (b - a).length();
        // Far at its start, near at its end, which lies over the next stick's start.
        let z = |s: f64| 5.0 + tilt * (length / 2.0 - s);
        [(a - n, 0.0), (b - n, length), (b + n, length), (a + n, 0.0)]
            .map(|(p, s)| DVec3::new(p.x, p.y, z(s)))
            .to_vec()
    });
    Scene::from_spec(&SceneSpec::from_polygons(WIDTH, HEIGHT, DepthConvention::NearIsSmall, sticks))
}

/// Two triangles that pierce each other along the line x = 48, their planes sloping by
/// ±`slope` per pixel. An error for a slope that makes a depth non-finite.
///
/// # Errors
///
/// [`SceneError`] naming the field when a slope makes a depth non-finite or too large.
pub fn piercing_pair(slope: f64) -> Result<Scene, SceneError> {
    let tri = |s: f64, y0: f64| {
        [(16.0, y0), (80.0, y0 + 8.0), (40.0, y0 + 40.0)]
            .map(|(x, y)| DVec3::new(x, y, 5.0 + s * (x - 48.0)))
            .to_vec()
    };
    let spec = SceneSpec::from_polygons(
        WIDTH,
        HEIGHT,
        DepthConvention::NearIsSmall,
        [tri(slope, 10.0), tri(-slope, 20.0)],
    );
    Scene::from_spec(&spec)
}

/// What the painter's algorithm did on a scene, and how its picture compares with the
/// z-buffer's.
#[derive(Debug, Clone, PartialEq)]
pub struct PainterRun {
    /// Polygons in the scene.
    pub polygons: usize,
    /// The depth sort's counts (splits, swaps, pieces painted, whether the bound was reached).
    pub stats: painter::PainterStats,
    /// The bound on splits for this scene ([`painter::split_bound`]).
    pub bound: usize,
    /// Pixels where the painter's picture differs from the z-buffer's.
    pub differ: usize,
}

/// Runs the painter's algorithm on `scene` (it returns: the split bound makes it terminate on
/// every input) and compares it with the z-buffer.
pub fn painter_run(scene: &Scene) -> PainterRun {
    let frame = painter::painter(scene, &mut NoTrace);
    let z = render::ids(scene, render::Method::ZBuffer);
    let differ = frame.ids.iter().zip(&z).filter(|(a, b)| a != b).count();
    PainterRun {
        polygons: scene.polygons.len(),
        stats: frame.report.stats,
        bound: painter::split_bound(scene.polygons.len()),
        differ,
    }
}

/// The tilts of the cyclic sticks in the painter's table (depth change per pixel).
pub(crate) const STICK_TILTS: [f64; 6] = [0.1, 1e-3, 1e-6, 1e-7, 1e-8, 1e-9];

/// The scenes of the painter's table, named (each valid: the tilts and slopes are finite).
pub fn painter_scenes() -> Vec<(String, Result<Scene, SceneError>)> {
    let mut scenes = Vec::new();
    for tilt in STICK_TILTS {
        scenes.push((format!("three sticks in a cycle, tilt {}", sci(tilt)), cyclic_sticks(tilt)));
    }
    for slope in [0.5, 1e-3, 1e-6] {
        scenes.push((format!("two triangles piercing, slope ±{}", sci(slope)), piercing_pair(slope)));
    }
    for eps in [0.0, 1e-9, 1e-3] {
        scenes.push((format!("twenty random triangles, jitter {}", sci(eps)), Ok(jitter_scene(eps))));
    }
    scenes
}

/// The painter's algorithm where a depth order does not exist.
pub fn painter_cycles() -> Table {
    let mut t = Table::new(
        "Hidden surfaces: the painter's algorithm on cycles and interpenetration",
        "Scenes with no depth order: three sticks that overlap in a cycle (the depth changes by \
         the tilt per pixel along each; with a tiny tilt the sticks are nearly coplanar), two \
         triangles that pierce each other (planes sloping by ± the slope per pixel in x), and the \
         twenty random triangles of the jitter table. The sort must split to break each cycle. \
         It always terminates (splits are bounded by n²/2 + 8 n + 16); *differ* counts the pixels where \
         the picture is not the z-buffer's. Where the sticks' depths differ by less than the \
         painter's side tolerance (a vertex within 1e-9 · (1 + the largest coordinate), here \
         about 1e-7, of a plane is on it), tests (d) and (e) take them for coplanar and the tie \
         rule orders them, so the cycle is not split and the picture differs from the \
         z-buffer's, which still resolves depths that close: the tolerance that keeps the \
         splitting robust costs exactness for nearly coplanar cycles.",
        &["scene", "polygons", "splits", "swaps", "pieces painted", "split bound", "bound reached", "differ"],
    );
    for (name, scene) in painter_scenes() {
        let r = match scene {
            Ok(scene) => painter_run(&scene),
            Err(e) => {
                t.short_row(vec![name, format!("invalid scene: {e}")]);
                continue;
            }
        };
        t.row(vec![
            name,
            r.polygons.to_string(),
            r.stats.splits.to_string(),
            r.stats.swaps.to_string(),
            r.stats.painted.to_string(),
            r.bound.to_string(),
            r.stats.split_bound_reached.to_string(),
            r.differ.to_string(),
        ]);
    }
    t
}

/// `n` small triangles of circumradius `size` pixels at random places, rotations and depths
/// (each vertex its own depth in 1 … 10), from a fixed seed. An error for a size that gives
/// triangles the scene format refuses (zero, or not finite).
///
/// # Errors
///
/// [`SceneError`] when `size` gives triangles the scene format refuses (zero, or not finite).
pub fn small_polygons(n: usize, size: f64, seed: u64) -> Result<Scene, SceneError> {
    let mut rng = Lcg(seed);
    let (w, h) = (f64::from(WIDTH), f64::from(HEIGHT));
    let triangles: Vec<Vec<DVec3>> = (0..n)
        .map(|_| {
            let c = DVec2::new(rng.next_f64() * w, rng.next_f64() * h);
            let a0 = rng.next_f64() * std::f64::consts::TAU;
            (0..3)
                .map(|k| {
                    let a = a0 + std::f64::consts::TAU * k as f64 / 3.0;
                    DVec3::new(c.x + size * a.cos(), c.y + size * a.sin(), 1.0 + 9.0 * rng.next_f64())
                })
                .collect()
        })
        .collect();
    Scene::from_spec(&SceneSpec::from_polygons(WIDTH, HEIGHT, DepthConvention::NearIsSmall, triangles))
}

/// What Warnock's subdivision did on a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct WarnockRun {
    /// The deepest level reached (0: the viewport).
    pub deepest: usize,
    /// ⌈log2 max(width, height)⌉: no area is split below one pixel.
    pub bound: usize,
    /// Areas visited in all.
    pub areas: usize,
    /// Areas decided at one pixel by the depth at its centre.
    pub pixel_centres: usize,
    /// Pixels where the picture differs from the z-buffer's.
    pub differ: usize,
}

/// Runs Warnock's algorithm on `scene` and compares it with the z-buffer.
pub fn warnock_run(scene: &Scene) -> WarnockRun {
    let frame = warnock::warnock(scene, &mut NoTrace);
    let z = render::ids(scene, render::Method::ZBuffer);
    let side = scene.viewport.width.max(scene.viewport.height);
    WarnockRun {
        deepest: frame.report.areas_by_level.len().saturating_sub(1),
        bound: side.next_power_of_two().trailing_zeros() as usize,
        areas: frame.report.areas_by_level.iter().sum(),
        pixel_centres: frame.report.decisions[Decision::PixelCentre as usize],
        differ: frame.ids.iter().zip(&z).filter(|(a, b)| a != b).count(),
    }
}

/// The sizes of the many-small-polygons table: (triangles, circumradius in pixels).
pub const SMALL_POLYGONS: [(usize, f64); 6] =
    [(100, 2.0), (1000, 2.0), (3000, 2.0), (100, 0.3), (1000, 0.3), (3000, 0.3)];

/// Warnock's subdivision on scenes of many small polygons.
pub fn warnock_small_polygons() -> Table {
    let mut t = Table::new(
        "Hidden surfaces: Warnock on many small polygons",
        "Many small triangles at random places, rotations and depths in 96 × 72 pixels (a \
         circumradius of 2 pixels, or 0.3: smaller than a pixel, so most cover no centre at all). \
         Every area a polygon edge crosses is subdivided, but never below one pixel: the deepest \
         level stays at ⌈log2 max(width, height)⌉ = 7 however many polygons there are, and the \
         picture stays the z-buffer's.",
        &[
            "triangles",
            "circumradius (pixels)",
            "deepest level",
            "bound",
            "areas visited",
            "pixel-centre decisions",
            "differ",
        ],
    );
    for (n, size) in SMALL_POLYGONS {
        let r = match small_polygons(n, size, 11) {
            Ok(scene) => warnock_run(&scene),
            Err(e) => {
                t.short_row(vec![n.to_string(), format!("{size}: invalid scene: {e}")]);
                continue;
            }
        };
        t.row(vec![
            n.to_string(),
            format!("{size}"),
            r.deepest.to_string(),
            r.bound.to_string(),
            r.areas.to_string(),
            r.pixel_centres.to_string(),
            r.differ.to_string(),
        ]);
    }
    t
}
