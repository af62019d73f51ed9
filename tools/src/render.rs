//! `chiaro render SCENE.ron --method zbuffer|painter|warnock|auto [--cull-back-faces]
//! [--shading flat|gouraud|phong|auto [--tolerance E]] [--halftone METHOD [--same-size]] -o IMAGE.png
//! [--ids IDS.json] [--depth-out DEPTH.json] [--stats] [--repeat N]`: render a scene file.
//!
//! - `--method auto` analyses the scene once (`chiaro::hidden::auto`: back faces alone for one
//!   closed convex solid with culling, the painter's order without splitting when the depth
//!   order is total, else the z-buffer) and renders by the method chosen; the two painting
//!   choices keep no depth buffer.
//! - `--shading` works with every method: the shading stage (`chiaro::shade::StageShader`) is
//!   the z-buffer's colour stage (its traced reference path), the painter shades each painted
//!   pixel from its source polygon, Warnock each filled pixel, auto as the method it chose.
//!   `--shading auto` chooses per polygon (`chiaro::shade::auto`): flat where exact, Gouraud
//!   where within `--tolerance E` of Phong (default 1/255), Phong otherwise. The lit colour is
//!   clamped to [0, 1]. With `--halftone`, the image's luma goes through a bilevel method
//!   (`chiaro::shade::BilevelMethod`).
//!
//! Outputs (all or nothing, `crate::output`: checked before the work, renamed into place only
//! when every one is written):
//! - IMAGE.png: 8-bit RGB, each channel `round(255·clamp(c, 0, 1))`;
//! - IDS.json: `{"width": W, "height": H, "ids": [...]}`, row-major from the top row, each
//!   entry the visible polygon's id string or `null` for the background;
//! - DEPTH.json: `{"width": W, "height": H, "convention": "NearIsSmall" | "NearIsLarge",
//!   "depth": [...]}`, row-major from the top row, each entry the visible polygon's depth at
//!   the pixel centre (where no depth buffer was kept, computed from its plane), or `null` for
//!   the background (whose depth, ±∞, JSON cannot write);
//! - `--stats`: one JSON object on stdout: `method`, `width`, `height`, `polygons`, `culled`,
//!   `edge_on`, `depth_tests`, `pixels_written`, `depth_buffer`, `ran` (which stages ran:
//!   analysis, back-face removal, depth buffer, depth sort, the painter's tests, splitting,
//!   subdivision, lighting, vertex-normal averaging), `repeat` and `render_seconds`, the
//!   median over `--repeat N` renders (tracing off; parsing, the auto analyses and writing
//!   excluded); the painter's or Warnock's counts under `painter` / `warnock`; with `--method
//!   auto`, `chosen` (`back_faces`, `painter`, `zbuffer`), `reason` and `analysis_seconds`;
//!   with `--shading`, `shading` (for auto: the count of each method, the tolerance, the
//!   analysis time and the first 100 polygons' choices with their reasons).
//!
//! Unshaded, the z-buffer runs its fast path (the same ids as the traced reference, a tested
//! invariant) and auto's painting choices the same rasteriser without a depth buffer.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use chiaro::hidden::zbuffer::{self, BACKGROUND, Frame, Options, OwnColour, fast, rgba8};
use chiaro::hidden::{auto, painter, warnock};
use chiaro::light::Overflow;
use chiaro::raster::DepthPlane;
use chiaro::scene::Scene;
use chiaro::shade::{self, BilevelMethod, Layout};
use chiaro::trace::AutoMethod;
use chiaro::trace::{NoTrace, Tracer};
use clap::ValueEnum;
use glam::DVec3;
use serde_json::json;

use crate::budget;
use crate::output::{Format, Pending, Plan, Written, encode_png};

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

/// A shading method (`--shading` of `chiaro animate`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ShadingArg {
    /// One intensity per polygon.
    Flat,
    /// Intensities at the vertices, interpolated (notes, Gouraud shading).
    Gouraud,
    /// Normals interpolated, the model at every pixel (notes, Phong Shading).
    Phong,
}

impl From<ShadingArg> for shade::Method {
    fn from(s: ShadingArg) -> Self {
        match s {
            ShadingArg::Flat => shade::Method::Flat,
            ShadingArg::Gouraud => shade::Method::Gouraud,
            ShadingArg::Phong => shade::Method::Phong,
        }
    }
}

/// A shading method of `chiaro render --shading`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum RenderShading {
    /// One intensity per polygon.
    Flat,
    /// Intensities at the vertices, interpolated (notes, Gouraud shading).
    Gouraud,
    /// Normals interpolated, the model at every pixel (notes, Phong Shading).
    Phong,
    /// Per polygon: flat where exact, Gouraud where within --tolerance of Phong, else Phong.
    Auto,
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
    pub shading: Option<RenderShading>,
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
struct Prepared {
    shading: shade::Shading,
    choices: Option<Vec<shade::auto::Choice>>,
    tolerance: f64,
    seconds: f64,
}

/// Runs `chiaro render`.
pub fn run(args: RenderArgs) -> Result<ExitCode> {
    if let Some(e) = args.tolerance {
        if args.shading != Some(RenderShading::Auto) {
            bail!("--tolerance: only with --shading auto");
        }
        if !(e.is_finite() && e >= 0.0) {
            bail!("--tolerance: must be a finite number >= 0, not {e}");
        }
    }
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
    let scene = Scene::load(&args.scene)?;
    let asked = budget::Asked {
        method: args.method,
        shaded: args.shading.is_some(),
        halftone: halftone.map(|(m, l)| m.scale(l) as u64),
        extra: 0,
    };
    budget::check(scene.viewport.width, scene.viewport.height, asked)
        .with_context(|| args.scene.display().to_string())?;
    let options = Options { cull_back_faces: args.cull_back_faces };
    let name = || args.scene.display().to_string();
    if options.cull_back_faces {
        warn_of_inconsistent_winding(&scene, &name());
    }

    // Shading: the lights and normals prepared once (errors name the field); for auto, the
    // method of each polygon chosen (timed apart from the render).
    let start = Instant::now();
    let shading = match args.shading {
        None => None,
        Some(RenderShading::Auto) => {
            let tolerance = args.tolerance.unwrap_or(shade::auto::DEFAULT_TOLERANCE);
            let (shading, choices) =
                shade::auto::auto(&scene, Overflow::Clamp, tolerance, options.cull_back_faces, &mut NoTrace)
                    .with_context(name)?;
            Some(Prepared { shading, choices: Some(choices), tolerance, seconds: 0.0 })
        }
        Some(m) => {
            let method = match m {
                RenderShading::Flat => shade::Method::Flat,
                RenderShading::Gouraud => shade::Method::Gouraud,
                _ => shade::Method::Phong,
            };
            let shading =
                shade::Shading::new(&scene, method, Overflow::Clamp, &mut NoTrace).with_context(name)?;
            Some(Prepared { shading, choices: None, tolerance: 0.0, seconds: 0.0 })
        }
    };
    let shading = shading.map(|p| Prepared { seconds: start.elapsed().as_secs_f64(), ..p });

    // `--method auto`: the analysis, once (timed apart from the render).
    let start = Instant::now();
    let analysis = (args.method == Method::Auto).then(|| auto::analyse(&scene, &options, &mut NoTrace));
    let analysis_seconds = start.elapsed().as_secs_f64();

    let mut times = Vec::with_capacity(args.repeat as usize);
    let mut result = None;
    for _ in 0..args.repeat {
        drop(result.take()); // one frame in memory at a time
        let start = Instant::now();
        let r =
            render_once(&args, &scene, &options, shading.as_ref().map(|p| &p.shading), analysis.as_ref())?;
        times.push(start.elapsed().as_secs_f64());
        result = Some(r);
    }
    let (frame, counts) = result.context("no render")?;
    times.sort_by(f64::total_cmp);
    let median = times[times.len() / 2];

    let mut written = vec![write_png(png, &frame, halftone)?];
    if let Some(mut w) = ids {
        write_ids_json(&mut w, &frame, &scene)?;
        written.push(w.finish()?);
    }
    if let Some(mut w) = depth {
        write_depth_json(&mut w, &frame, &scene)?;
        written.push(w.finish()?);
    }
    let sh = shading.as_ref().map(|p| &p.shading);
    written.extend(crate::view::render_outputs(traced, &args, &scene, &options, sh, analysis.as_ref())?);
    plan.commit(written)?;
    if args.stats {
        let s = frame.stats;
        let method = args.method.to_possible_value().map(|v| v.get_name().to_owned()).unwrap_or_default();
        let chosen = match analysis.as_ref().map(|a| a.method) {
            Some(AutoMethod::BackFaces) => Method::Auto, // back faces alone: no fixed method
            Some(AutoMethod::Painter) => Method::Painter,
            Some(AutoMethod::ZBuffer) | None => args.method,
        };
        let depth_buffer = match analysis.as_ref() {
            Some(a) => a.method == AutoMethod::ZBuffer,
            None => args.method == Method::Zbuffer,
        };
        let splits = counts.get("splits").and_then(|v| v.as_u64()).unwrap_or(0);
        let lit = shading.as_ref().is_some_and(|p| !p.shading.lights.is_empty());
        let mut stats = json!({
            "method": method,
            "width": frame.width,
            "height": frame.height,
            "polygons": s.polygons,
            "culled": s.culled,
            "edge_on": s.edge_on,
            "depth_tests": s.depth_tests,
            "pixels_written": s.pixels_written,
            "depth_buffer": depth_buffer,
            "ran": {
                "analysis": analysis.is_some(),
                "back_face_removal": options.cull_back_faces,
                "depth_buffer": depth_buffer,
                "depth_sort": matches!(chosen, Method::Painter),
                "depth_sort_tests": args.method == Method::Painter,
                "splitting": splits > 0,
                "subdivision": args.method == Method::Warnock,
                "lighting": lit,
                "vertex_normals_averaged": lit
                    && shading.as_ref().is_some_and(|p| p.shading.method != shade::Method::Flat)
                    && scene.polygons.iter().any(|p| p.normals.is_none()),
            },
            "repeat": args.repeat,
            "render_seconds": median,
        });
        if args.method == Method::Painter || args.method == Method::Warnock {
            stats[method.as_str()] = counts;
        }
        if let Some(a) = &analysis {
            stats["chosen"] = json!(match a.method {
                AutoMethod::BackFaces => "back_faces",
                AutoMethod::Painter => "painter",
                AutoMethod::ZBuffer => "zbuffer",
            });
            stats["reason"] = serde_json::to_value(&a.reason)?;
            stats["analysis_seconds"] = json!(analysis_seconds);
        }
        if let Some(p) = &shading {
            stats["shading"] = shading_stats(&scene, p)?;
        }
        println!("{stats}");
    }
    Ok(ExitCode::SUCCESS)
}

/// The most polygons whose `--shading auto` choice `--stats` lists one by one.
const LISTED: usize = 100;

/// `--stats`' `shading` object: the method (and, for auto, the count of each method chosen,
/// the tolerance, the analysis time and the first [`LISTED`] polygons' choices and reasons).
fn shading_stats(scene: &Scene, p: &Prepared) -> Result<serde_json::Value> {
    let Some(choices) = &p.choices else {
        return Ok(json!({ "method": p.shading.method.name(), "lit": !p.shading.lights.is_empty() }));
    };
    let count = |m: shade::Method| choices.iter().filter(|c| c.method == m).count();
    let listed: Vec<serde_json::Value> = choices
        .iter()
        .zip(&scene.polygons)
        .take(LISTED)
        .map(|(c, poly)| {
            Ok(json!({ "polygon": poly.id, "method": c.method.name(), "reason": serde_json::to_value(&c.reason)? }))
        })
        .collect::<Result<_>>()?;
    Ok(json!({
        "method": "auto",
        "lit": !p.shading.lights.is_empty(),
        "tolerance": p.tolerance,
        "flat": count(shade::Method::Flat),
        "gouraud": count(shade::Method::Gouraud),
        "phong": count(shade::Method::Phong),
        "analysis_seconds": p.seconds,
        "polygons": listed,
    }))
}

/// One render by the method asked (tracing off): the frame and the method's own counts
/// (the painter's or Warnock's, else null).
fn render_once(
    args: &RenderArgs,
    scene: &Scene,
    options: &Options,
    shading: Option<&shade::Shading>,
    analysis: Option<&auto::Analysis>,
) -> Result<(Frame, serde_json::Value)> {
    render_frame(args.method, scene, options, shading, analysis, &mut NoTrace)
}

/// One render by `method`, traced into `t` (`chiaro render` and every frame of `chiaro
/// animate`): the frame and the method's own counts (the painter's or Warnock's, else null).
/// Untraced and unshaded, the z-buffer takes its fast path and auto's painting choices the
/// fast rasteriser (the same ids, tested); traced, the reference paths. `analysis` is auto's,
/// made beforehand (required for `Method::Auto`).
pub fn render_frame<T: Tracer>(
    method: Method,
    scene: &Scene,
    options: &Options,
    shading: Option<&shade::Shading>,
    analysis: Option<&auto::Analysis>,
    t: &mut T,
) -> Result<(Frame, serde_json::Value)> {
    let stage = |sh| shade::StageShader::new(scene, sh);
    let traced = t.enabled();
    let zbuffer = |t: &mut T| match shading {
        Some(sh) => zbuffer::render(scene, options, &mut stage(sh), t),
        None if traced => zbuffer::render(scene, options, &mut OwnColour, t),
        None => fast::Prepared::new(scene, options).render(),
    };
    Ok(match method {
        Method::Zbuffer => (zbuffer(t), serde_json::Value::Null),
        Method::Painter => {
            let (f, colour) = match shading {
                Some(sh) => painter::painter_shaded(scene, &mut stage(sh), t),
                None => (painter::painter(scene, t), Vec::new()),
            };
            if f.stats.split_bound_reached {
                anyhow::bail!(
                    "--method painter: the depth sort reached its bound of {} splits for {} polygons, so its \
                     picture would be wrong (the polygons interpenetrate too much); use --method zbuffer or warnock",
                    painter::split_bound(scene.polygons.len()),
                    scene.polygons.len()
                );
            }
            (visible_frame(scene, &f.ids, &f.depth, colour), serde_json::to_value(&f.stats)?)
        }
        Method::Warnock => {
            let (f, colour) = match shading {
                Some(sh) => warnock::warnock_shaded(scene, &mut stage(sh), t),
                None => (warnock::warnock(scene, t), Vec::new()),
            };
            (visible_frame(scene, &f.ids, &f.depth, colour), serde_json::to_value(&f.stats)?)
        }
        Method::Auto => {
            let a = analysis.context("the analysis")?;
            let frame = match (a.method, shading) {
                (AutoMethod::ZBuffer, _) => zbuffer(t),
                (_, Some(sh)) => auto::paint(scene, a, &mut stage(sh), t),
                (_, None) if traced => auto::paint(scene, a, &mut OwnColour, t),
                (m, None) => {
                    let mut frame = Frame::new(0, 0, scene.background, 0.0);
                    fast::Prepared::ordered(scene, &a.order, a.stats)
                        .paint_into(m == AutoMethod::BackFaces, &mut frame);
                    frame
                }
            };
            (frame, serde_json::Value::Null)
        }
    })
}

/// A frame from a painting method's visible polygons and depths: the shaded colours when
/// given, else each polygon's own colour.
fn visible_frame(scene: &Scene, ids: &[Option<usize>], depth: &[f64], colour: Vec<DVec3>) -> Frame {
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
    frame.stats.polygons = scene.polygons.len() as u64;
    frame.stats.pixels_written = ids.iter().filter(|i| i.is_some()).count() as u64;
    frame
}

/// Writes `{"width", "height", "ids"}` as it goes: the id strings row-major from the top,
/// null for the background.
pub fn write_ids_json(w: &mut dyn Write, frame: &Frame, scene: &Scene) -> Result<()> {
    write!(w, "{{\"width\":{},\"height\":{},\"ids\":[", frame.width, frame.height)?;
    for (at, &id) in frame.ids.iter().enumerate() {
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

/// Writes `{"width", "height", "convention", "depth"}` as it goes: null where no polygon was
/// drawn.
pub fn write_depth_json(w: &mut dyn Write, frame: &Frame, scene: &Scene) -> Result<()> {
    let width = frame.width as usize;
    write!(
        w,
        "{{\"width\":{},\"height\":{},\"convention\":\"{:?}\",\"depth\":[",
        frame.width, frame.height, scene.depth
    )?;
    for (at, &id) in frame.ids.iter().enumerate() {
        if at > 0 {
            w.write_all(b",")?;
        }
        let z = if id == BACKGROUND {
            None
        } else if let Some(&z) = frame.depth.get(at) {
            Some(z)
        } else {
            // No depth buffer (auto painted): the visible polygon's plane at the centre.
            DepthPlane::from_vertices(&scene.polygons[id as usize].vertices)
                .map(|plane| plane.at_pixel((at % width) as u32, (at / width) as u32))
        };
        serde_json::to_writer(&mut *w, &z)?;
    }
    Ok(w.write_all(b"]}\n")?)
}

/// The frame's colour image, 8-bit RGB: each channel `round(255·clamp(c, 0, 1))` ([`rgba8`]).
pub fn frame_image(frame: &Frame) -> Result<image::RgbImage> {
    let data: Vec<u8> = frame
        .colour
        .iter()
        .flat_map(|&c| {
            let [r, g, b, _] = rgba8(c);
            [r, g, b]
        })
        .collect();
    image::RgbImage::from_raw(frame.width, frame.height, data).context("the image buffer")
}

/// The frame's colour image as PNG (halftoned when asked), into its pending output.
fn write_png(mut png: Pending, frame: &Frame, halftone: Option<(BilevelMethod, Layout)>) -> Result<Written> {
    match halftone {
        Some((method, layout)) => {
            let image = crate::halftone::halftone_image(&frame_image(frame)?.into(), method, layout)?;
            encode_png(&mut png, &image)?;
        }
        None => encode_png(&mut png, &frame_image(frame)?)?,
    }
    png.finish()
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
