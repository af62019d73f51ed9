//! One render pipeline for every hidden-surface method: a [`Request`] (the method with its
//! options, back-face culling, the colouring, the outputs wanted, the threads) in, an
//! [`Answer`] (just those buffers, the counts every method shares and a [`Report`] of the
//! method's own) out. Every caller — the command line, the animation, the stability tables,
//! the charts, the benchmarks — renders through [`render`], so the methods cannot drift apart.
//!
//! What the pipeline does, in order:
//! 1. **The drawn polygons** (`hidden::drawn`): back faces removed when culling is asked (for every
//!    method; traced as each method traces it), and polygons seen edge-on (no depth plane) set
//!    aside; each drawn polygon keeps its depth plane and, once asked, its outline. Made once
//!    per render and borrowed by the method and by the answer: no method recomputes them. (The
//!    fast path, the z-buffer's and auto's painting, prepares each polygon the same way straight
//!    into its tiles.)
//! 2. **The method**: untraced and unshaded, the z-buffer takes its fast path
//!    ([`zbuffer::fast`]) on `threads` bands, and auto's painting choices the same rasteriser
//!    without a depth buffer; traced or shaded, the reference paths. Both paths give the same
//!    ids, depths and colours bit for bit (a tested invariant), so which one ran never shows.
//! 3. **The buffers asked for**, from the one [`Frame`] every method writes: ids, depth (the
//!    visible polygon's plane at the pixel centre, computed from the plane where a method kept
//!    no depth buffer), f64 colour (each polygon's own where an unshaded painting kept none),
//!    or the 8-bit image; the fast path writes the 8-bit image directly when no f64 colour is
//!    wanted.
//!
//! Counts every method reports alike ([`Counts`]): the polygons, those culled, those edge-on,
//! and the pixels that show a polygon in the finished picture (`visible`).

mod halftone;

pub use halftone::{halftone, luminance};

use glam::DVec3;

use crate::hidden::auto::Analysis;
use crate::hidden::drawn::Drawn;
use crate::hidden::frame::PolygonCounts;
use crate::hidden::painter::{PainterOptions, PainterStats};
use crate::hidden::warnock::WarnockStats;
use crate::hidden::zbuffer::{
    self, BACKGROUND, Fragment, Frame, Options, OwnColour, Rgba8, Shader, fast, rgba8,
};
use crate::hidden::{auto, deferred, painter, warnock};
use crate::raster::Span;
use crate::scene::Scene;
use crate::shade::{Shading, StageShader};
use crate::trace::{AutoMethod, NoTrace, Tracer};

/// The hidden-surface method of a render, with its options.
#[derive(Debug, Clone, Copy)]
pub enum Method<'a> {
    /// The depth buffer (notes, Depth Buffer (Z-Buffer)).
    ZBuffer,
    /// The painter's depth sort (notes, Depth Sorts), with its options.
    Painter(PainterOptions),
    /// Warnock's area subdivision (notes, Area Subdivision).
    Warnock,
    /// The method `hidden::auto` chose, with its analysis (made with the same culling).
    Auto(&'a Analysis),
}

impl Method<'_> {
    /// The method without its options or analysis.
    pub fn kind(&self) -> MethodKind {
        match self {
            Method::ZBuffer => MethodKind::ZBuffer,
            Method::Painter(_) => MethodKind::Painter,
            Method::Warnock => MethodKind::Warnock,
            Method::Auto(_) => MethodKind::Auto,
        }
    }
}

/// A hidden-surface method by name alone: what a render's memory depends on, known before
/// auto's analysis is made ([`bytes_per_pixel`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MethodKind {
    /// [`Method::ZBuffer`].
    ZBuffer,
    /// [`Method::Painter`].
    Painter,
    /// [`Method::Warnock`].
    Warnock,
    /// [`Method::Auto`], whichever method its analysis chooses.
    Auto,
}

/// How each visible pixel is coloured.
#[derive(Debug, Clone, Copy)]
pub enum Colouring<'a> {
    /// Each polygon its own colour (its first vertex's).
    Own,
    /// Lit by the scene's lights and shaded (flat, Gouraud, Phong, or one per polygon), prepared
    /// from the same scene.
    Shaded(&'a Shading),
}

/// Which buffers the answer holds.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Outputs {
    /// The visible polygon of each pixel.
    pub ids: bool,
    /// The visible polygon's depth at each pixel centre.
    pub depth: bool,
    /// The colour of each pixel, f64 RGB (for shading studies and halftoning).
    pub colour: bool,
    /// The colour of each pixel, 8-bit RGBA as a display or PNG holds it ([`rgba8`]).
    pub image: bool,
}

/// Which implementation renders.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Path {
    /// The fastest the request allows: the z-buffer's fast path when untraced and unshaded.
    #[default]
    Fastest,
    /// The traced reference paths even untraced (to time or check them against the fast one).
    Reference,
}

/// A render asked of [`render`].
#[derive(Debug, Clone, Copy)]
pub struct Request<'a> {
    /// The hidden-surface method.
    pub method: Method<'a>,
    /// Remove back faces (N·V <= 0) before hidden-surface removal.
    pub cull_back_faces: bool,
    /// How pixels are coloured.
    pub colouring: Colouring<'a>,
    /// The buffers wanted.
    pub outputs: Outputs,
    /// The threads the fast path may use (at least 1; the picture is the same at every count).
    pub threads: usize,
    /// The fastest path, or the reference.
    pub path: Path,
}

impl<'a> Request<'a> {
    /// A request for `method`, unculled, own colours, no buffers, one thread.
    pub fn new(method: Method<'a>) -> Request<'a> {
        Request {
            method,
            cull_back_faces: false,
            colouring: Colouring::Own,
            outputs: Outputs::default(),
            threads: 1,
            path: Path::Fastest,
        }
    }

    /// The same request asking for the id buffer alone.
    pub fn ids_only(self) -> Request<'a> {
        Request { outputs: Outputs { ids: true, ..Outputs::default() }, ..self }
    }
}

/// The id buffer of `scene` by `method`, untraced, on one thread, by the fastest path: the
/// visible polygon's index at each pixel, [`BACKGROUND`] for the background.
pub fn ids(scene: &Scene, method: Method<'_>) -> Vec<u32> {
    render(scene, &Request::new(method).ids_only(), &mut crate::trace::NoTrace).ids.unwrap_or_default()
}

/// The counts every method reports alike.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Counts {
    /// Polygons in the scene.
    pub polygons: u64,
    /// Polygons removed as back faces.
    pub culled: u64,
    /// Polygons seen edge-on (no area on the screen), not drawn.
    pub edge_on: u64,
    /// Pixels that show a polygon in the finished picture.
    pub visible: u64,
}

/// What the method itself did.
#[derive(Debug, Clone, PartialEq)]
pub enum Report {
    /// The depth buffer: comparisons made and those that replaced the stored pixel.
    ZBuffer {
        /// Depth comparisons (covered pixels over all drawn polygons).
        depth_tests: u64,
        /// Comparisons that replaced the stored depth.
        replacements: u64,
    },
    /// The painter's depth sort.
    Painter(PainterStats),
    /// Warnock's subdivision.
    Warnock(WarnockStats),
    /// The method auto chose and, for the depth buffer, its counts.
    Auto {
        /// The method chosen.
        chosen: AutoMethod,
        /// Depth comparisons (0 when painted without a depth buffer).
        depth_tests: u64,
    },
}

/// A finished render: the buffers asked for (row-major from the top row), the shared counts
/// and the method's report.
#[derive(Debug, Clone, PartialEq)]
pub struct Answer {
    /// The width in pixels.
    pub width: u32,
    /// The height in pixels.
    pub height: u32,
    /// The visible polygon's index at each pixel, [`BACKGROUND`] for the background.
    pub ids: Option<Vec<u32>>,
    /// The visible polygon's depth at each pixel centre, the farthest (±∞) for the background.
    pub depth: Option<Vec<f64>>,
    /// f64 RGB.
    pub colour: Option<Vec<DVec3>>,
    /// 8-bit RGBA.
    pub image: Option<Vec<Rgba8>>,
    /// The counts every method shares.
    pub counts: Counts,
    /// The method's own.
    pub report: Report,
}

/// Renders `scene` as `request` asks, traced into `t` (the fast path when `t` is `NoTrace` and
/// the colouring is the polygons' own).
pub fn render<T: Tracer>(scene: &Scene, request: &Request<'_>, t: &mut T) -> Answer {
    let shaded = matches!(request.colouring, Colouring::Shaded(_));
    let fast = takes_fast_path(request.path, t.enabled(), shaded);
    let outputs = request.outputs;
    let cull = request.cull_back_faces;
    match request.method {
        // The fast path prepares each polygon as step 1 does, into its tiles in the same pass.
        Method::ZBuffer if fast => return fast_zbuffer(scene, request, None),
        Method::Auto(a) if a.method == AutoMethod::ZBuffer && fast => {
            return fast_zbuffer(scene, request, Some(a.method));
        }
        Method::Auto(a) if fast => return fast_paint(scene, a, request),
        _ => {}
    }
    // Step 1, the drawn polygons, prepared once for the method and the answer. The painter's
    // and Warnock's back-face tests are traced here, before their own steps; the z-buffer
    // traces each in its polygon's turn, and auto's analysis culled untraced.
    let drawn = match request.method {
        Method::Painter(_) | Method::Warnock => Drawn::new(scene, cull, t),
        Method::ZBuffer | Method::Auto(_) => Drawn::new(scene, cull, &mut NoTrace),
    };
    match request.method {
        Method::ZBuffer => {
            let frame = zbuffer::render_of(scene, &drawn, &mut Stage::of(scene, request.colouring), t);
            answer(scene, Some(&drawn), frame, outputs, |s| Report::ZBuffer {
                depth_tests: s.depth_tests,
                replacements: s.replacements,
            })
        }
        Method::Auto(a) => {
            let chosen = a.method;
            if chosen == AutoMethod::ZBuffer {
                let frame = zbuffer::render_of(scene, &drawn, &mut Stage::of(scene, request.colouring), t);
                answer(scene, Some(&drawn), frame, outputs, |s| Report::Auto {
                    chosen,
                    depth_tests: s.depth_tests,
                })
            } else {
                let frame = auto::paint_of(scene, &drawn, a, &mut Stage::of(scene, request.colouring), t);
                answer(scene, Some(&drawn), frame, outputs, |()| Report::Auto { chosen, depth_tests: 0 })
            }
        }
        Method::Painter(popts) => {
            let mut stage = Stage::of(scene, request.colouring);
            let shader = shaded.then_some(&mut stage);
            let mut frame = painter::painter_of(scene, &popts, &drawn, shader, t);
            frame.counts = drawn.counts();
            answer(scene, Some(&drawn), frame, outputs, |r| Report::Painter(r.stats))
        }
        Method::Warnock => {
            let mut frame = warnock::warnock_of(scene, &drawn, t);
            frame.counts = drawn.counts();
            if shaded {
                let stage = &mut Stage::of(scene, request.colouring);
                frame.colour = deferred::shade_visible(scene, &drawn, &frame.ids, stage, t);
            }
            answer(scene, Some(&drawn), frame, outputs, Report::Warnock)
        }
    }
}

/// Whether a render runs the untraced fast paths (the z-buffer's tiles, auto's painting without
/// a depth buffer): asked the fastest, untraced and unshaded. [`render`] and
/// [`bytes_per_pixel`] both decide by it.
fn takes_fast_path(path: Path, traced: bool, shaded: bool) -> bool {
    path == Path::Fastest && !traced && !shaded
}

/// The most bytes per pixel a render of `kind` allocates (shaded or not, with `outputs`, on
/// `path`, traced or not), from the types of the buffers each path allocates: the method's
/// [`Frame`] (ids, and the depth and colour it keeps) and what the answer adds to it while it
/// is held (a depth computed from the planes, the own colours of an unshaded painting, the
/// 8-bit image). For a memory budget checked before any of them is allocated. (What grows
/// with the polygons, or with a trace, is not per pixel and not counted.)
pub fn bytes_per_pixel(kind: MethodKind, shaded: bool, outputs: Outputs, path: Path, traced: bool) -> u64 {
    let size = |bytes: usize, wanted: bool| if wanted { bytes as u64 } else { 0 };
    let (id, depth, colour) = (size_of::<u32>(), size_of::<f64>(), size_of::<DVec3>());
    // `answer`'s 8-bit image from an f64 frame.
    let image = size(size_of::<Rgba8>(), outputs.image);
    let fast = takes_fast_path(path, traced, shaded);
    let zbuffer = if fast && !outputs.colour {
        // Straight into 8-bit colour.
        Frame::<Rgba8>::BYTES_PER_PIXEL
    } else {
        Frame::<DVec3>::BYTES_PER_PIXEL + image
    };
    // Ids and depths; colours when shaded, or made from the ids when asked in f64 (the image
    // of an unshaded painting comes from the ids directly).
    let painted = size(id + depth, true) + size(colour, shaded || outputs.colour) + image;
    match kind {
        MethodKind::ZBuffer => zbuffer,
        MethodKind::Painter | MethodKind::Warnock => painted,
        // The z-buffer, or painted without a depth buffer into ids and colours, the depths
        // computed from the planes when asked.
        MethodKind::Auto => zbuffer.max(size(id + colour, true) + size(depth, outputs.depth) + image),
    }
}

/// The types [`bytes_per_pixel`] counts for every method's buffers: a change to them stops
/// the build here instead of leaving the estimate behind.
#[allow(clippy::type_complexity)]
const _FRAME_BUFFERS: for<'a> fn(&'a Frame) -> (&'a Vec<u32>, &'a Vec<f64>, &'a Vec<DVec3>) =
    |f| (&f.ids, &f.depth, &f.colour);

/// The request's colour stage: the polygons' own colours or the shading stage.
#[allow(clippy::large_enum_variant)] // one per render, on the stack: boxing would only add a pointer chase
enum Stage<'a> {
    Own(OwnColour),
    Shaded(StageShader<'a>),
}

impl<'a> Stage<'a> {
    fn of(scene: &'a Scene, colouring: Colouring<'a>) -> Stage<'a> {
        match colouring {
            Colouring::Own => Stage::Own(OwnColour),
            Colouring::Shaded(sh) => Stage::Shaded(StageShader::new(scene, sh)),
        }
    }
}

impl Shader for Stage<'_> {
    fn begin_polygon<T: Tracer>(&mut self, scene: &Scene, polygon: usize, t: &mut T) {
        if let Stage::Shaded(s) = self {
            s.begin_polygon(scene, polygon, t);
        }
    }

    fn begin_span<T: Tracer>(&mut self, scene: &Scene, span: &Span, t: &mut T) {
        if let Stage::Shaded(s) = self {
            s.begin_span(scene, span, t);
        }
    }

    #[inline]
    fn shade<T: Tracer>(&mut self, scene: &Scene, fragment: &Fragment<'_>, t: &mut T) -> DVec3 {
        match self {
            Stage::Own(s) => s.shade(scene, fragment, t),
            Stage::Shaded(s) => s.shade(scene, fragment, t),
        }
    }
}

/// The z-buffer's fast path (or auto's choice of it): straight into 8-bit colour when no f64
/// colour is wanted, on the request's threads.
fn fast_zbuffer(scene: &Scene, request: &Request<'_>, auto: Option<AutoMethod>) -> Answer {
    let prepared = fast::TiledScene::new(scene, &Options { cull_back_faces: request.cull_back_faces });
    let report = |s: zbuffer::Stats| match auto {
        Some(chosen) => Report::Auto { chosen, depth_tests: s.depth_tests },
        None => Report::ZBuffer { depth_tests: s.depth_tests, replacements: s.replacements },
    };
    if request.outputs.colour {
        let mut frame = Frame::new(0, 0, scene.background, 0.0);
        prepared.render_bands_into(request.threads, &mut frame);
        // The fast frame keeps its depths: the answer needs no plane.
        answer(scene, None, frame, request.outputs, report)
    } else {
        let mut frame: Frame<Rgba8, zbuffer::Stats> = Frame::new(0, 0, rgba8(scene.background), 0.0);
        prepared.render_bands_into(request.threads, &mut frame);
        let Frame { width, height, colour, ids, depth, counts, report: stats } = frame;
        let outputs = request.outputs;
        Answer {
            width,
            height,
            counts: Counts::of(counts, &ids),
            ids: outputs.ids.then_some(ids),
            depth: outputs.depth.then_some(depth),
            colour: None,
            image: outputs.image.then_some(colour),
            report: report(stats),
        }
    }
}

/// Auto's painting without a depth buffer by the fast path's rasteriser, each polygon of the
/// order prepared straight into its tiles; the drawn polygons made only when a depth is wanted
/// (from their planes: the painting keeps none).
fn fast_paint(scene: &Scene, analysis: &Analysis, request: &Request<'_>) -> Answer {
    let chosen = analysis.method;
    let mut frame = Frame::new(0, 0, scene.background, 0.0);
    fast::TiledScene::ordered(scene, &analysis.order, analysis.counts)
        .paint_into(chosen == AutoMethod::BackFaces, &mut frame);
    let drawn = request.outputs.depth.then(|| Drawn::new(scene, request.cull_back_faces, &mut NoTrace));
    answer(scene, drawn.as_ref(), frame, request.outputs, |()| Report::Auto { chosen, depth_tests: 0 })
}

impl Counts {
    /// The shared counts of a frame: its polygons, culled and edge-on, and the pixels its ids
    /// show a polygon at.
    fn of(counts: PolygonCounts, ids: &[u32]) -> Counts {
        let PolygonCounts { polygons, culled, edge_on } = counts;
        Counts { polygons, culled, edge_on, visible: ids.iter().filter(|&&i| i != BACKGROUND).count() as u64 }
    }
}

/// The answer holding the buffers `outputs` asks for, from a method's finished f64 frame and
/// its report in the pipeline's terms. What the method kept no buffer of is made here: a depth
/// (auto's painting) from the visible polygon's plane (`drawn`'s: given wherever a frame may
/// keep no depth) at the pixel centre, a colour (the painter's and Warnock's unshaded) from
/// each polygon's own colour.
fn answer<R>(
    scene: &Scene,
    drawn: Option<&Drawn<'_>>,
    frame: Frame<DVec3, R>,
    outputs: Outputs,
    report: impl FnOnce(R) -> Report,
) -> Answer {
    let Frame { width, height, ids, depth, colour, counts, report: own } = frame;
    let counts = Counts::of(counts, &ids);
    let depth = outputs.depth.then(|| {
        if depth.len() == ids.len() {
            return depth;
        }
        let far = zbuffer::initial_depth(scene.depth);
        let w = width as usize;
        ids.iter()
            .enumerate()
            .map(|(at, &id)| {
                if id == BACKGROUND {
                    return far;
                }
                let plane = drawn.and_then(|d| d.get(id as usize)).map(|p| p.depth);
                plane.map_or(far, |plane| plane.at_pixel((at % w) as u32, (at / w) as u32))
            })
            .collect()
    });
    let own_colour =
        |id: u32| if id == BACKGROUND { scene.background } else { scene.polygons[id as usize].colours[0] };
    let (colour, image) = if colour.len() == ids.len() {
        let image = outputs.image.then(|| colour.iter().map(|&c| rgba8(c)).collect());
        (outputs.colour.then_some(colour), image)
    } else {
        let colour: Option<Vec<DVec3>> = outputs.colour.then(|| ids.iter().map(|&i| own_colour(i)).collect());
        let image = outputs.image.then(|| match &colour {
            Some(colour) => colour.iter().map(|&c| rgba8(c)).collect(),
            None => ids.iter().map(|&i| rgba8(own_colour(i))).collect(),
        });
        (colour, image)
    };
    Answer {
        width,
        height,
        ids: outputs.ids.then_some(ids),
        depth,
        colour,
        image,
        counts,
        report: report(own),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{DepthConvention, SceneSpec};

    /// The bytes of the buffers an answer hands back.
    fn held(a: &Answer) -> u64 {
        let n = |len: Option<usize>, each: usize| (len.unwrap_or(0) * each) as u64;
        n(a.ids.as_ref().map(Vec::len), 4)
            + n(a.depth.as_ref().map(Vec::len), 8)
            + n(a.colour.as_ref().map(Vec::len), 24)
            + n(a.image.as_ref().map(Vec::len), 4)
    }

    #[test]
    fn an_answer_holds_no_more_than_the_estimate_and_the_fast_path_less_than_the_f64_frame() {
        let square = |z: f64| {
            [[1.0, 1.0], [7.0, 1.0], [7.0, 5.0], [1.0, 5.0]].map(|[x, y]| DVec3::new(x, y, z)).to_vec()
        };
        let spec = SceneSpec::from_polygons(8, 6, DepthConvention::NearIsSmall, [square(1.0), square(2.0)]);
        let scene = Scene::from_spec(&spec).unwrap();
        let analysis = auto::analyse(&scene, &Options::default(), &mut crate::trace::NoTrace);
        let pixels = 48;
        for method in [
            Method::ZBuffer,
            Method::Painter(PainterOptions::default()),
            Method::Warnock,
            Method::Auto(&analysis),
        ] {
            for (ids, depth, colour, image) in
                [(true, true, true, true), (false, false, false, true), (true, false, true, false)]
            {
                let outputs = Outputs { ids, depth, colour, image };
                let request = Request { outputs, ..Request::new(method) };
                let answer = render(&scene, &request, &mut crate::trace::NoTrace);
                let estimate = bytes_per_pixel(method.kind(), false, outputs, Path::Fastest, false);
                assert!(
                    held(&answer) <= estimate * pixels,
                    "{method:?} {outputs:?}: {} > {estimate} a pixel",
                    held(&answer)
                );
            }
        }
        // The 8-bit fast path: an RGBA8 frame, 16 bytes a pixel, not the f64 frame's 36.
        let image = Outputs { image: true, ..Outputs::default() };
        assert_eq!(bytes_per_pixel(MethodKind::ZBuffer, false, image, Path::Fastest, false), 4 + 4 + 8);
        assert_eq!(bytes_per_pixel(MethodKind::ZBuffer, true, image, Path::Fastest, false), 24 + 4 + 8 + 4);
        // The painter's frame: ids (4), depths (8) and shaded colours (24); then its image (4).
        assert_eq!(bytes_per_pixel(MethodKind::Painter, true, image, Path::Fastest, false), 4 + 8 + 24 + 4);
        // Unshaded, no f64 colour: the image straight from the ids.
        assert_eq!(bytes_per_pixel(MethodKind::Warnock, false, image, Path::Fastest, false), 4 + 8 + 4);
        // Auto paints ids and colours (28), or takes the z-buffer's fast path (16).
        assert_eq!(bytes_per_pixel(MethodKind::Auto, false, image, Path::Fastest, false), 4 + 24 + 4);
        assert_eq!(bytes_per_pixel(MethodKind::ZBuffer, false, image, Path::Reference, false), 36 + 4);
    }

    #[test]
    fn culling_traces_each_back_face_test_once_where_the_method_traces_it() {
        use crate::trace::{Recorder, Step, ZStep};
        // A front face and, behind it, the same square wound the other way: a back face.
        let front =
            [[1.0, 1.0], [1.0, 5.0], [7.0, 5.0], [7.0, 1.0]].map(|[x, y]| DVec3::new(x, y, 1.0)).to_vec();
        let back: Vec<DVec3> = front.iter().rev().map(|v| DVec3::new(v.x, v.y, 2.0)).collect();
        let spec = SceneSpec::from_polygons(8, 6, DepthConvention::NearIsSmall, [front, back]);
        let scene = Scene::from_spec(&spec).unwrap();
        for method in [Method::ZBuffer, Method::Painter(PainterOptions::default()), Method::Warnock] {
            let mut t = Recorder::new();
            let request = Request { cull_back_faces: true, ..Request::new(method).ids_only() };
            let answer = render(&scene, &request, &mut t);
            assert_eq!((answer.counts.culled, answer.counts.visible), (1, 24), "{method:?}");
            let tested: Vec<usize> = t
                .steps()
                .iter()
                .enumerate()
                .filter_map(|(at, s)| matches!(s, Step::BackFace(_)).then_some(at))
                .collect();
            assert_eq!(tested.len(), 2, "{method:?}: one test a polygon");
            if let Method::ZBuffer = method {
                // In each polygon's turn, right after its `Z(Polygon)`.
                for at in tested {
                    assert!(
                        matches!(t.steps()[at - 1], Step::Z(ZStep::Polygon { .. })),
                        "{:?}",
                        t.steps()[at - 1]
                    );
                }
            } else {
                assert_eq!(tested, [0, 1], "{method:?}: before the method's own steps");
            }
        }
    }
}
