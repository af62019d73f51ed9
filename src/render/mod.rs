//! One render pipeline for every hidden-surface method: a [`Request`] (the method with its
//! options, back-face culling, the colouring, the outputs wanted, the threads) in, an
//! [`Answer`] (just those buffers, the counts every method shares and a [`Report`] of the
//! method's own) out. Every caller — the command line, the animation, the stability tables,
//! the charts, the benchmarks — renders through [`render`], so the methods cannot drift apart.
//!
//! What the pipeline does, in order:
//! 1. **The drawn polygons**: back faces removed when culling is asked (for every method;
//!    traced as each method traces it), and polygons seen edge-on (no depth plane) set aside.
//!    The painter's and Warnock's algorithms then see only the drawn polygons.
//! 2. **The method**: untraced and unshaded, the z-buffer takes its fast path
//!    ([`zbuffer::fast`]) on `threads` bands, and auto's painting choices the same rasteriser
//!    without a depth buffer; traced or shaded, the reference paths. Both paths give the same
//!    ids, depths and colours bit for bit (a tested invariant), so which one ran never shows.
//! 3. **The buffers asked for**: ids, depth (the visible polygon's plane at the pixel centre,
//!    computed from the plane where a method kept no depth buffer), f64 colour, or the 8-bit
//!    image; the fast path writes the 8-bit image directly when no f64 colour is wanted.
//!
//! Counts every method reports alike ([`Counts`]): the polygons, those culled, those edge-on,
//! and the pixels that show a polygon in the finished picture (`visible`).

mod halftone;

pub use halftone::{halftone, luminance};

use glam::DVec3;

use crate::hidden::auto::Analysis;
use crate::hidden::painter::{PainterOptions, PainterStats};
use crate::hidden::warnock::WarnockStats;
use crate::hidden::zbuffer::{
    self, BACKGROUND, Fragment, Frame, Options, OwnColour, Rgba8, Shader, fast, rgba8,
};
use crate::hidden::{auto, backface, deferred, painter, warnock};
use crate::raster::{DepthPlane, Span};
use crate::scene::Scene;
use crate::shade::{Shading, StageShader};
use crate::trace::{AutoMethod, Facing, Tracer};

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
    let options = Options { cull_back_faces: request.cull_back_faces };
    let shaded = matches!(request.colouring, Colouring::Shaded(_));
    let fast = takes_fast_path(request.path, t.enabled(), shaded);
    let (frame, report) = match request.method {
        Method::ZBuffer if fast => return fast_zbuffer(scene, &options, request, None),
        Method::ZBuffer => {
            let frame = zbuffer::render(scene, &options, &mut Stage::of(scene, request.colouring), t);
            let report = Report::ZBuffer {
                depth_tests: frame.stats.depth_tests,
                replacements: frame.stats.pixels_written,
            };
            (frame, report)
        }
        Method::Auto(a) if a.method == AutoMethod::ZBuffer && fast => {
            return fast_zbuffer(scene, &options, request, Some(a.method));
        }
        Method::Auto(a) => {
            let frame = if a.method == AutoMethod::ZBuffer {
                zbuffer::render(scene, &options, &mut Stage::of(scene, request.colouring), t)
            } else if fast {
                let mut frame = Frame::new(0, 0, scene.background, 0.0);
                fast::TiledScene::ordered(scene, &a.order, a.stats)
                    .paint_into(a.method == AutoMethod::BackFaces, &mut frame);
                frame
            } else {
                auto::paint(scene, a, &mut Stage::of(scene, request.colouring), t)
            };
            let depth_tests = frame.stats.depth_tests;
            (frame, Report::Auto { chosen: a.method, depth_tests })
        }
        Method::Painter(popts) => {
            let (drawn, counts) = drawn(scene, request.cull_back_faces, t);
            let mut stage = Stage::of(scene, request.colouring);
            let shader = matches!(stage, Stage::Shaded(_)).then_some(&mut stage);
            let (f, colour) = painter::painter_of(scene, &popts, &drawn, shader, t);
            (visible_frame(scene, &f.ids, &f.depth, colour, counts), Report::Painter(f.stats))
        }
        Method::Warnock => {
            let (drawn, counts) = drawn(scene, request.cull_back_faces, t);
            let f = warnock::warnock_of(scene, &drawn, t);
            let colour = match &mut Stage::of(scene, request.colouring) {
                Stage::Own(_) => Vec::new(),
                stage => deferred::shade_visible(scene, &f.ids, stage, t),
            };
            (visible_frame(scene, &f.ids, &f.depth, colour, counts), Report::Warnock(f.stats))
        }
    };
    answer(scene, frame, request.outputs, report)
}

/// Whether a render runs the untraced fast paths (the z-buffer's tiles, auto's painting without
/// a depth buffer): asked the fastest, untraced and unshaded. [`render`] and
/// [`bytes_per_pixel`] both decide by it.
fn takes_fast_path(path: Path, traced: bool, shaded: bool) -> bool {
    path == Path::Fastest && !traced && !shaded
}

/// The most bytes per pixel a render of `kind` allocates (shaded or not, with `outputs`, on
/// `path`, traced or not), from the types of the buffers each path allocates, at the moment
/// most of them are held at once: a painting method's own ids, depths and shaded colours
/// while the frame is built from them, or the frame while the answer's 8-bit image or depth
/// is made from it. For a memory
/// budget checked before any of them is allocated. (What grows with the polygons, or with a
/// trace, is not per pixel and not counted.)
pub fn bytes_per_pixel(kind: MethodKind, shaded: bool, outputs: Outputs, path: Path, traced: bool) -> u64 {
    let size = |bytes: usize, wanted: bool| if wanted { bytes as u64 } else { 0 };
    let f64_frame = Frame::<DVec3>::BYTES_PER_PIXEL;
    // `answer`'s 8-bit image from an f64 frame.
    let image = size(std::mem::size_of::<Rgba8>(), outputs.image);
    let fast = takes_fast_path(path, traced, shaded);
    let zbuffer = if fast && !outputs.colour {
        // Straight into 8-bit colour.
        Frame::<Rgba8>::BYTES_PER_PIXEL
    } else {
        f64_frame + image
    };
    // A painting method's ids and depths (`PainterFrame`, `WarnockFrame`) and the colours shaded
    // into a buffer of their own, held while `visible_frame` builds the frame from them (and
    // dropped before `answer` makes the image).
    let own = (std::mem::size_of::<Option<usize>>() + std::mem::size_of::<f64>()) as u64
        + size(std::mem::size_of::<DVec3>(), shaded);
    let painted = (own + f64_frame).max(f64_frame + image);
    match kind {
        MethodKind::ZBuffer => zbuffer,
        MethodKind::Painter | MethodKind::Warnock => painted,
        // The z-buffer, or painted without a depth buffer into a frame whose depths `answer`
        // computes from the planes when asked.
        MethodKind::Auto => zbuffer.max(f64_frame + size(std::mem::size_of::<f64>(), outputs.depth) + image),
    }
}

/// The types [`bytes_per_pixel`] counts for the painting methods' buffers: a change to them
/// stops the build here instead of leaving the estimate behind.
#[allow(clippy::type_complexity)]
const _PAINTED_BUFFERS: for<'a> fn(
    &'a painter::PainterFrame,
    &'a warnock::WarnockFrame,
) -> [(&'a Vec<Option<usize>>, &'a Vec<f64>); 2] = |p, w| [(&p.ids, &p.depth), (&w.ids, &w.depth)];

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

/// The polygons the painter's and Warnock's algorithms draw: not removed as back faces (each
/// test traced, as the z-buffer traces it), not edge-on; and the counts so far.
fn drawn<T: Tracer>(scene: &Scene, cull_back_faces: bool, t: &mut T) -> (Vec<usize>, Counts) {
    let mut counts = Counts { polygons: scene.polygons.len() as u64, ..Counts::default() };
    let mut drawn = Vec::with_capacity(scene.polygons.len());
    for (i, p) in scene.polygons.iter().enumerate() {
        if cull_back_faces && backface::facing(scene, i, t) == Facing::Back {
            counts.culled += 1;
        } else if DepthPlane::from_vertices(&p.vertices).is_none() {
            counts.edge_on += 1;
        } else {
            drawn.push(i);
        }
    }
    (drawn, counts)
}

/// A z-buffer frame from a painting method's visible polygons and depths: the shaded colours
/// when given, else each polygon's own colour; its stats the counts so far.
fn visible_frame(
    scene: &Scene,
    ids: &[Option<usize>],
    depth: &[f64],
    colour: Vec<DVec3>,
    counts: Counts,
) -> Frame {
    let (w, h) = (scene.viewport.width, scene.viewport.height);
    let mut frame = Frame::new(w, h, scene.background, zbuffer::initial_depth(scene.depth));
    for (i, id) in ids.iter().enumerate() {
        if let Some(p) = *id {
            frame.ids[i] = p as u32;
            frame.depth[i] = depth[i];
            frame.colour[i] = scene.polygons[p].colours[0];
        }
    }
    if !colour.is_empty() {
        frame.colour = colour;
    }
    frame.stats.polygons = counts.polygons;
    frame.stats.culled = counts.culled;
    frame.stats.edge_on = counts.edge_on;
    frame
}

/// The z-buffer's fast path (or auto's choice of it): straight into 8-bit colour when no f64
/// colour is wanted, on the request's threads.
fn fast_zbuffer(scene: &Scene, options: &Options, request: &Request<'_>, auto: Option<AutoMethod>) -> Answer {
    let prepared = fast::TiledScene::new(scene, options);
    let report = |s: zbuffer::Stats| match auto {
        Some(chosen) => Report::Auto { chosen, depth_tests: s.depth_tests },
        None => Report::ZBuffer { depth_tests: s.depth_tests, replacements: s.pixels_written },
    };
    if request.outputs.colour {
        let mut frame = Frame::new(0, 0, scene.background, 0.0);
        prepared.render_bands_into(request.threads, &mut frame);
        let r = report(frame.stats);
        answer(scene, frame, request.outputs, r)
    } else {
        let mut frame: Frame<Rgba8> = Frame::new(0, 0, rgba8(scene.background), 0.0);
        prepared.render_bands_into(request.threads, &mut frame);
        let r = report(frame.stats);
        let Frame { width, height, colour, ids, depth, stats } = frame;
        let outputs = request.outputs;
        Answer {
            width,
            height,
            counts: counts_of(&stats, &ids),
            ids: outputs.ids.then_some(ids),
            depth: outputs.depth.then_some(depth),
            colour: None,
            image: outputs.image.then_some(colour),
            report: r,
        }
    }
}

/// The shared counts of a frame: its stats' polygons, culled and edge-on, and the pixels its
/// ids show a polygon at.
fn counts_of(stats: &zbuffer::Stats, ids: &[u32]) -> Counts {
    Counts {
        polygons: stats.polygons,
        culled: stats.culled,
        edge_on: stats.edge_on,
        visible: ids.iter().filter(|&&i| i != BACKGROUND).count() as u64,
    }
}

/// The answer holding the buffers `outputs` asks for, from a finished f64 frame; a depth the
/// method kept no buffer of (auto's painting) comes from the visible polygon's plane at the
/// pixel centre.
fn answer(scene: &Scene, frame: Frame, outputs: Outputs, report: Report) -> Answer {
    let counts = counts_of(&frame.stats, &frame.ids);
    let Frame { width, height, colour, ids, depth, .. } = frame;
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
                DepthPlane::from_vertices(&scene.polygons[id as usize].vertices)
                    .map_or(far, |plane| plane.at_pixel((at % w) as u32, (at / w) as u32))
            })
            .collect()
    });
    let image = outputs.image.then(|| colour.iter().map(|&c| rgba8(c)).collect());
    Answer {
        width,
        height,
        ids: outputs.ids.then_some(ids),
        depth,
        colour: outputs.colour.then_some(colour),
        image,
        counts,
        report,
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
        // The painter's ids (16), depths (8) and shaded colours (24) beside the frame (36); then
        // the frame and its image (4).
        assert_eq!(bytes_per_pixel(MethodKind::Painter, true, image, Path::Fastest, false), 16 + 8 + 24 + 36);
        assert_eq!(bytes_per_pixel(MethodKind::ZBuffer, false, image, Path::Reference, false), 36 + 4);
    }
}
