//! `chiaro render SCENE.ron --method zbuffer|painter|warnock|auto [--cull-back-faces]
//! [--shading flat|gouraud|phong|auto [--tolerance E]] [--halftone METHOD [--same-size]] -o IMAGE.png
//! [--ids IDS.json] [--depth-out DEPTH.json] [--stats] [--repeat N] [--threads N]`: render a
//! scene file through the library's one pipeline (`chiaro::render`), asking it for only the
//! buffers the outputs need.
//!
//! - `--method auto` analyses the scene once (`chiaro::hidden::auto`) and renders by the method
//!   chosen; `--shading` works with every method, `--shading auto` choosing per polygon
//!   (`chiaro::shade::auto`); `--cull-back-faces` removes back faces for every method.
//! - With `--halftone`, the render's f64 colour goes through a bilevel method by its luminance
//!   (YIQ's Y), as `chiaro::render::halftone` does it.
//!
//! Outputs (all or nothing, `crate::output`: checked before the work, renamed into place only
//! when every one is written):
//! - IMAGE.png: 8-bit RGB, each channel `round(255·clamp(c, 0, 1))`;
//! - IDS.json: `{"width": W, "height": H, "ids": [...]}`, row-major from the top row, each
//!   entry the visible polygon's id string or `null` for the background;
//! - DEPTH.json: `{"width": W, "height": H, "convention": "NearIsSmall" | "NearIsLarge",
//!   "depth": [...]}`, row-major from the top row, each entry the visible polygon's depth at
//!   the pixel centre (its plane there), or `null` for the background (whose depth, ±∞, JSON
//!   cannot write);
//! - `--stats`: one JSON object on stdout ([`crate::render_stats`], documented in the README).

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use chiaro::hidden::auto;
use chiaro::hidden::painter::{self, PainterOptions};
use chiaro::hidden::zbuffer::BACKGROUND;
use chiaro::light::Overflow;
use chiaro::render::{self, Answer, Colouring, Outputs, Report, Request};
use chiaro::scene::{DepthConvention, Scene};
use chiaro::shade::{self, BilevelMethod};
use chiaro::trace::{NoTrace, Tracer};
use clap::ValueEnum;

use crate::budget;
use crate::output::{Format, Plan, encode_png};

/// A hidden-surface method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Method {
    /// The depth buffer (notes, Depth Buffer (Z-Buffer)).
    Zbuffer,
    /// The painter's depth sort (notes, Depth Sorts).
    Painter,
    /// Warnock's area subdivision (notes, Area Subdivision).
    Warnock,
    /// Let chiaro choose (the trace says why).
    Auto,
}

impl Method {
    /// The command-line spelling.
    pub fn name(self) -> &'static str {
        match self {
            Method::Zbuffer => "zbuffer",
            Method::Painter => "painter",
            Method::Warnock => "warnock",
            Method::Auto => "auto",
        }
    }
}

/// A shading method of `--shading` (`chiaro render` and `chiaro animate`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ShadingArg {
    /// One intensity per polygon.
    Flat,
    /// Intensities at the vertices, interpolated (notes, Gouraud shading).
    Gouraud,
    /// Normals interpolated, the model at every pixel (notes, Phong Shading).
    Phong,
    /// Per polygon: flat where exact, Gouraud where within --tolerance of Phong, else Phong.
    Auto,
}

/// The threads a render may use by default: the machine's cores.
pub fn default_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// Arguments of `chiaro render`.
#[derive(clap::Args)]
pub struct RenderArgs {
    /// The scene file (RON).
    pub scene: PathBuf,
    /// The hidden-surface method.
    #[arg(long, value_enum)]
    pub method: Method,
    /// Remove back faces (N·V <= 0) before hidden-surface removal.
    #[arg(long)]
    pub cull_back_faces: bool,
    /// The image to write (PNG).
    #[arg(short = 'o', long = "output")]
    pub output: PathBuf,
    /// Also write the polygon-id buffer as JSON.
    #[arg(long)]
    pub ids: Option<PathBuf>,
    /// Also write the depth buffer as JSON.
    #[arg(long = "depth-out")]
    pub depth_out: Option<PathBuf>,
    /// Print the counts and the render time as one JSON object.
    #[arg(long)]
    pub stats: bool,
    /// Shade with the scene's lights and materials (notes, Gouraud shading, Phong Shading),
    /// with any method; without it each polygon shows its own colour.
    #[arg(long, value_enum)]
    pub shading: Option<ShadingArg>,
    /// With `--shading auto`: the largest difference from Phong allowed (per channel, in
    /// [0, 1] units; default 1/255, one 8-bit level).
    #[arg(long, allow_negative_numbers = true)]
    pub tolerance: Option<f64>,
    /// Render this many times and report the median time.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=10_000))]
    pub repeat: u32,
    /// Halftone the image (its luma): 2x2 | 3x3 (the notes' patterns, one cell per pixel: the
    /// image grows 2× or 3×; IDS and DEPTH keep the render's size), bayer2 | bayer4 | bayer8,
    /// floyd-steinberg. The PNG is then 8-bit grey, 0 or 255.
    #[arg(long)]
    pub halftone: Option<String>,
    /// With `--halftone 2x2|3x3`: lay the patterns over an image of the render's size, each
    /// cell the mean of its n×n pixels (as `chiaro halftone --same-size`; a usage error with a
    /// dither method, which always keeps the size).
    #[arg(long, requires = "halftone")]
    pub same_size: bool,
    /// The threads the z-buffer's fast path may use (default: the machine's cores); the
    /// picture is the same at every count.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=256))]
    pub threads: Option<u32>,
    /// Also write the render's trace to this file (as `chiaro trace` prints a case's).
    #[arg(long)]
    pub trace: Option<PathBuf>,
    /// With --trace: text (sentences), ron (steps to paste into a case) or json (JSON Lines).
    #[arg(long, value_enum, requires = "trace")]
    pub format: Option<crate::trace::Format>,
    /// Also write a page that plays the render's trace step by step (HTML).
    #[arg(long)]
    pub view: Option<PathBuf>,
}

/// What the shading stage was given: the preparation and, for `--shading auto`, the choices.
pub struct PreparedShading {
    /// The lights and normals (and, for auto, each polygon's method).
    pub shading: shade::Shading,
    /// `--shading auto`'s choice for each polygon.
    pub choices: Option<Vec<shade::auto::Choice>>,
    /// `--shading auto`'s tolerance.
    pub tolerance: f64,
    /// The time the preparation took.
    pub seconds: f64,
}

/// `--tolerance`: only with `--shading auto`, finite and at least 0.
pub fn check_tolerance(shading: Option<ShadingArg>, tolerance: Option<f64>) -> Result<()> {
    if let Some(e) = tolerance {
        if shading != Some(ShadingArg::Auto) {
            bail!("--tolerance: only with --shading auto");
        }
        if !(e.is_finite() && e >= 0.0) {
            bail!("--tolerance: must be a finite number >= 0, not {e}");
        }
    }
    Ok(())
}

/// The shading stage of `--shading` for `scene` (the lights and normals prepared once, errors
/// naming the field; for auto, each polygon's method chosen), timed; `None` without shading.
pub fn prepare_shading(
    scene: &Scene,
    shading: Option<ShadingArg>,
    tolerance: Option<f64>,
    cull_back_faces: bool,
) -> Result<Option<PreparedShading>> {
    let start = Instant::now();
    let prepared = match shading {
        None => return Ok(None),
        Some(ShadingArg::Auto) => {
            let tolerance = tolerance.unwrap_or(shade::auto::DEFAULT_TOLERANCE);
            let (shading, choices) = shade::auto::choose_methods(
                scene,
                Overflow::Clamp,
                tolerance,
                cull_back_faces,
                &mut NoTrace,
            )?;
            PreparedShading { shading, choices: Some(choices), tolerance, seconds: 0.0 }
        }
        Some(m) => {
            let method = match m {
                ShadingArg::Flat => shade::Method::Flat,
                ShadingArg::Gouraud => shade::Method::Gouraud,
                _ => shade::Method::Phong,
            };
            let shading = shade::Shading::new(scene, method, Overflow::Clamp, &mut NoTrace)?;
            PreparedShading { shading, choices: None, tolerance: 0.0, seconds: 0.0 }
        }
    };
    Ok(Some(PreparedShading { seconds: start.elapsed().as_secs_f64(), ..prepared }))
}

/// The library's method for `method` (auto's analysis made beforehand, with the same culling).
fn library_method(method: Method, analysis: Option<&auto::Analysis>) -> Result<render::Method<'_>> {
    Ok(match method {
        Method::Zbuffer => render::Method::ZBuffer,
        Method::Painter => render::Method::Painter(PainterOptions::default()),
        Method::Warnock => render::Method::Warnock,
        Method::Auto => render::Method::Auto(analysis.context("the analysis of --method auto")?),
    })
}

/// The library's request for `method` (auto's analysis made beforehand, with the same culling).
pub fn request<'a>(
    method: Method,
    analysis: Option<&'a auto::Analysis>,
    cull_back_faces: bool,
    shading: Option<&'a PreparedShading>,
    outputs: Outputs,
    threads: usize,
) -> Result<Request<'a>> {
    let method = library_method(method, analysis)?;
    let colouring = shading.map_or(Colouring::Own, |p| Colouring::Shaded(&p.shading));
    Ok(Request { method, cull_back_faces, colouring, outputs, threads, path: render::Path::Fastest })
}

/// Runs `chiaro render`.
pub fn run(args: RenderArgs) -> Result<ExitCode> {
    check_tolerance(args.shading, args.tolerance)?;
    let halftone =
        args.halftone.as_deref().map(str::parse::<BilevelMethod>).transpose().context("--halftone")?;
    let halftone =
        halftone.map(|m| crate::halftone::layout(m, args.same_size).map(|l| (m, l))).transpose()?;
    // Every output checked, and its temporary made, before the work.
    let mut plan = Plan::new(&[&args.scene]);
    let png = plan.file("-o", &args.output, Format::PNG)?;
    let ids = args.ids.as_ref().map(|p| plan.file("--ids", p, Format::JSON)).transpose()?;
    let depth = args.depth_out.as_ref().map(|p| plan.file("--depth-out", p, Format::JSON)).transpose()?;
    let traced = crate::view::plan_render_outputs(&mut plan, &args)?;
    let start = Instant::now();
    let scene = Scene::load(&args.scene)?;
    let load_seconds = start.elapsed().as_secs_f64();
    // Only the buffers the outputs need: the 8-bit image for the PNG, f64 colour to halftone.
    let outputs = Outputs {
        ids: args.ids.is_some(),
        depth: args.depth_out.is_some(),
        colour: halftone.is_some(),
        image: halftone.is_none(),
    };
    let asked = budget::Asked {
        method: args.method,
        shaded: args.shading.is_some(),
        outputs,
        traced: false,
        halftone: halftone.map(|(m, l)| m.scale(l) as u64),
        extra: 0,
        retraced: args.trace.is_some() || args.view.is_some(),
    };
    budget::check(scene.viewport.width, scene.viewport.height, asked)
        .with_context(|| args.scene.display().to_string())?;
    let name = || args.scene.display().to_string();
    if args.cull_back_faces {
        warn_of_inconsistent_winding(&scene, &name());
    }
    let shading =
        prepare_shading(&scene, args.shading, args.tolerance, args.cull_back_faces).with_context(name)?;

    // `--method auto`: the analysis, once (timed apart from the render).
    let start = Instant::now();
    let options = chiaro::hidden::zbuffer::Options { cull_back_faces: args.cull_back_faces };
    let analysis = (args.method == Method::Auto).then(|| auto::analyse(&scene, &options, &mut NoTrace));
    let analysis_seconds = start.elapsed().as_secs_f64();

    let threads = args.threads.map_or_else(default_threads, |n| n as usize);
    let request =
        request(args.method, analysis.as_ref(), args.cull_back_faces, shading.as_ref(), outputs, threads)?;
    let mut times = Vec::with_capacity(args.repeat as usize);
    let mut answer = None;
    for _ in 0..args.repeat {
        drop(answer.take()); // one frame in memory at a time
        let start = Instant::now();
        answer = Some(render::render(&scene, &request, &mut NoTrace));
        times.push(start.elapsed().as_secs_f64());
    }
    let answer = checked(answer.context("no render")?)?;
    times.sort_by(f64::total_cmp);
    let render_seconds = times[times.len() / 2];

    // The PNG's bytes (timed apart from writing them).
    let start = Instant::now();
    let mut bytes = Vec::new();
    match halftone {
        Some((method, layout)) => {
            let colour = answer.colour.as_deref().context("the colour buffer")?;
            let bilevel =
                render::halftone(colour, answer.width, answer.height, method, layout, &mut NoTrace)?;
            encode_png(&mut bytes, &crate::halftone::bilevel_grey8(&bilevel)?)?;
        }
        None => encode_png(&mut bytes, &rgb_image(&answer)?)?,
    }
    let encode_seconds = start.elapsed().as_secs_f64();
    let mut written = vec![png.bytes(&bytes)?];
    drop(bytes);
    if let Some(mut w) = ids {
        write_ids_json(&mut w, &answer, &scene)?;
        written.push(w.finish()?);
    }
    if let Some(mut w) = depth {
        write_depth_json(&mut w, &answer, scene.depth)?;
        written.push(w.finish()?);
    }
    let sh = shading.as_ref().map(|p| &p.shading);
    written.extend(crate::view::render_outputs(traced, &args, &scene, &options, sh, analysis.as_ref())?);
    plan.commit(written)?;
    if args.stats {
        let times = crate::render_stats::Times {
            repeat: args.repeat,
            threads,
            load_seconds,
            render_seconds,
            encode_seconds,
            analysis_seconds,
        };
        let stats = crate::render_stats::stats(
            &scene,
            args.method,
            args.cull_back_faces,
            &answer,
            analysis.as_ref(),
            shading.as_ref(),
            &times,
        );
        crate::render_stats::print(&stats)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The answer, unless the method reached a limit that makes its picture wrong: the painter's
/// split bound, or a pair it could not order (no plane of either cuts the other, so it painted
/// one as it was: the picture may be wrong there, and nothing tells where).
pub fn checked(answer: Answer) -> Result<Answer> {
    if let Report::Painter(p) = &answer.report
        && p.unresolved > 0
        && !p.split_bound_reached
    {
        bail!(
            "--method painter: the depth sort met {} pair(s) of pieces it could not order (every test \
             failed, and no plane of either cuts the other), so its picture may be wrong; use --method \
             zbuffer or warnock",
            p.unresolved
        );
    }
    if let Report::Painter(p) = &answer.report
        && p.split_bound_reached
    {
        let c = answer.counts;
        let drawn = (c.polygons - c.culled - c.edge_on) as usize;
        bail!(
            "--method painter: the depth sort reached its bound of {} splits for {drawn} polygons, so its \
             picture would be wrong (the polygons interpenetrate too much); use --method zbuffer or warnock",
            painter::split_bound(drawn),
        );
    }
    Ok(answer)
}

/// The answer's 8-bit image as RGB (alpha is always 255).
pub fn rgb_image(answer: &Answer) -> Result<image::RgbImage> {
    let image = answer.image.as_deref().context("the image")?;
    let rgb: Vec<u8> = image.iter().flat_map(|&[r, g, b, _]| [r, g, b]).collect();
    image::RgbImage::from_raw(answer.width, answer.height, rgb).context("the image buffer")
}

/// Writes `{"width", "height", "ids"}` as it goes: the id strings row-major from the top,
/// null for the background.
pub fn write_ids_json(w: &mut dyn Write, answer: &Answer, scene: &Scene) -> Result<()> {
    write!(w, "{{\"width\":{},\"height\":{},\"ids\":[", answer.width, answer.height)?;
    for (at, &id) in answer.ids.iter().flatten().enumerate() {
        if at > 0 {
            w.write_all(b",")?;
        }
        match id {
            BACKGROUND => w.write_all(b"null")?,
            id => serde_json::to_writer(&mut *w, &scene.polygons[id as usize].id)?,
        }
    }
    Ok(w.write_all(b"]}\n")?)
}

/// Writes `{"width", "height", "convention", "depth"}` as it goes: null for the background,
/// whose depth is the farthest, ±∞ (every polygon's is finite).
pub fn write_depth_json(w: &mut dyn Write, answer: &Answer, convention: DepthConvention) -> Result<()> {
    let convention = match convention {
        DepthConvention::NearIsSmall => "NearIsSmall",
        DepthConvention::NearIsLarge => "NearIsLarge",
    };
    write!(
        w,
        "{{\"width\":{},\"height\":{},\"convention\":\"{convention}\",\"depth\":[",
        answer.width, answer.height
    )?;
    for (at, &z) in answer.depth.iter().flatten().enumerate() {
        if at > 0 {
            w.write_all(b",")?;
        }
        serde_json::to_writer(&mut *w, &z.is_finite().then_some(z))?;
    }
    Ok(w.write_all(b"]}\n")?)
}

/// A warning (not an error) for each edge two faces traverse the same way: one of them is
/// wound inside out, and culling back faces removes it where it faces the viewer.
fn warn_of_inconsistent_winding(scene: &Scene, name: &str) {
    for e in chiaro::scene::same_way_edges(scene) {
        let p = |v: glam::DVec3| format!("({}, {}, {})", v.x, v.y, v.z);
        eprintln!(
            "chiaro: warning: {name}: polygons {:?} and {:?} both run along the edge {} → {} the same way: one is wound inside out, and culling back faces removes it where it faces the viewer",
            e.faces.0,
            e.faces.1,
            p(e.from),
            p(e.to)
        );
    }
}

/// The buffers of the traced render of `--trace` and `--view` ([`render_frame`]): the ids
/// alone (the budget counts it by them).
pub const TRACED_OUTPUTS: Outputs = Outputs { ids: true, depth: false, colour: false, image: false };

/// One render by `method`, traced into `t` (`--trace` and `--view`): through the one
/// pipeline, by the reference paths when traced; the answer's ids.
pub fn render_frame<T: Tracer>(
    method: Method,
    scene: &Scene,
    options: &chiaro::hidden::zbuffer::Options,
    shading: Option<&shade::Shading>,
    analysis: Option<&auto::Analysis>,
    t: &mut T,
) -> Result<Answer> {
    let method = library_method(method, analysis)?;
    let request = Request {
        cull_back_faces: options.cull_back_faces,
        colouring: shading.map_or(Colouring::Own, Colouring::Shaded),
        outputs: TRACED_OUTPUTS,
        ..Request::new(method)
    };
    checked(render::render(scene, &request, t))
}

#[cfg(test)]
mod tests {
    use chiaro::hidden::painter::PainterStats;
    use chiaro::render::{Answer, Counts, Report};

    fn painted(stats: PainterStats) -> Answer {
        let counts = Counts { polygons: 2, ..Counts::default() };
        let report = Report::Painter(stats);
        Answer { width: 1, height: 1, ids: None, depth: None, colour: None, image: None, counts, report }
    }

    /// A pair the depth sort could not order is a picture nobody can vouch for: refused, like
    /// the split bound (the edge-on cycle of the fuzzer's seed 82718 was one, painted wrong).
    #[test]
    fn the_painter_is_refused_where_it_could_not_order_a_pair_or_reached_its_bound() {
        let unresolved = super::checked(painted(PainterStats { unresolved: 1, ..PainterStats::default() }));
        let message = unresolved.unwrap_err().to_string();
        assert!(
            message
                .starts_with("--method painter: the depth sort met 1 pair(s) of pieces it could not order")
        );
        let bound = PainterStats { unresolved: 3, split_bound_reached: true, ..PainterStats::default() };
        assert!(super::checked(painted(bound)).unwrap_err().to_string().contains("reached its bound"));
        assert!(super::checked(painted(PainterStats::default())).is_ok());
    }
}
