//! `chiaro animate ANIM.ron --frames N --fps F -o ANIM.gif` (or `-o FOLDER` for one PNG per
//! frame): every frame is the animation's scene with its objects moved to their poses at
//! t = index / fps, rendered as `chiaro render` renders (`--method zbuffer|painter|warnock|auto`,
//! `--cull-back-faces`, `--shading`); a progress bar on a terminal; each frame's trace on
//! request (`--trace DIR`); the physical objects' energy drift reported at the end.
//!
//! Frames are streamed, one at a time, to the GIF encoder or to their PNG files, and each
//! frame's trace to its file, so memory does not grow with the frame count; every file goes to
//! a temporary first (`crate::output`), renamed into place only when the last frame is
//! written, so a bad frame or an interrupt leaves no output at all.

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Duration;

use anyhow::{Context, Result, bail};
use chiaro::motion::{Animation, Motion};
use chiaro::scene::Scene;
use chiaro::trace::{NoTrace, Recorder, Tracer, write_text};
use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame, RgbImage, RgbaImage};

use crate::budget;
use crate::output::{Format, Pending, Plan, encode_png};

/// The buffers a frame is rendered into: the 8-bit image alone.
const FRAME_OUTPUTS: chiaro::render::Outputs =
    chiaro::render::Outputs { ids: false, depth: false, colour: false, image: true };

/// The most frames one run may ask for.
const MAX_FRAMES: u32 = 10_000;
/// The frame rates accepted: from one frame in 1000 s to 1000 frames a second (a GIF shows
/// at most 100; each frame's time i / fps is then a delay any player can hold).
const MIN_FPS: f64 = 0.001;
const MAX_FPS: f64 = 1000.0;

/// Arguments of `chiaro animate`.
#[derive(clap::Args)]
pub struct AnimateArgs {
    /// The animation file: a scene, its moving objects and a duration.
    pub animation: PathBuf,
    /// The number of frames (default: duration × fps, at least 1).
    #[arg(long)]
    pub frames: Option<u32>,
    /// Frames per second, 0.001 to 1000; frame i shows t = i / fps.
    #[arg(long, default_value_t = 24.0, allow_negative_numbers = true)]
    pub fps: f64,
    /// Where to write: ANIM.gif, or a folder that receives frame-0000.png, frame-0001.png, ...
    #[arg(short, long)]
    pub output: PathBuf,
    /// Write each frame's trace (its motion steps, then the renderer's) to DIR/frame-0000.txt, ...
    #[arg(long, value_name = "DIR")]
    pub trace: Option<PathBuf>,
    /// The hidden-surface method each frame is rendered with.
    #[arg(long, value_enum, default_value = "zbuffer")]
    pub method: crate::render::Method,
    /// Remove back faces (N·V <= 0) before hidden-surface removal.
    #[arg(long)]
    pub cull_back_faces: bool,
    /// Shade each frame with the scene's lights and materials, as `chiaro render --shading`
    /// (without it each polygon shows its own colour; `auto` chooses per polygon each frame).
    #[arg(long, value_enum)]
    pub shading: Option<crate::render::ShadingArg>,
    /// With `--shading auto`: the largest difference from Phong allowed (default 1/255).
    #[arg(long, allow_negative_numbers = true)]
    pub tolerance: Option<f64>,
    /// The threads each frame's render may use (default: the machine's cores).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=256))]
    pub threads: Option<u32>,
    /// The most steps kept in one frame's trace (at most 1 000 000); a trace cut there ends
    /// with a Truncated step, and the run says so.
    #[arg(long, default_value_t = 100_000)]
    pub trace_cap: usize,
}

/// Where the frames go.
enum Output {
    Gif(PathBuf),
    Folder(PathBuf),
}

/// Runs `chiaro animate`.
pub fn run(args: AnimateArgs) -> Result<ExitCode> {
    if !(MIN_FPS..=MAX_FPS).contains(&args.fps) {
        bail!(
            "--fps: {} is outside {MIN_FPS}..={MAX_FPS} frames per second",
            chiaro::number::Short(args.fps)
        );
    }
    if args.trace_cap == 0 || args.trace_cap > Recorder::DEFAULT_CAP {
        bail!("--trace-cap: {} is outside 1..={}", args.trace_cap, Recorder::DEFAULT_CAP);
    }
    crate::render::check_tolerance(args.shading, args.tolerance)?;
    let options = Render {
        method: args.method,
        cull_back_faces: args.cull_back_faces,
        shading: args.shading,
        tolerance: args.tolerance,
        threads: args.threads.map_or_else(crate::render::default_threads, |n| n as usize),
    };
    // The outputs checked before the work: the GIF's temporary made now, the folders made
    // (removed again on failure), every frame's and trace's path checked once the count is known.
    let mut plan = Plan::new(&[&args.animation]);
    let output = output_of(&args.output)?;
    let mut gif_file = match &output {
        Output::Gif(path) => Some(plan.file("-o", path, Format::GIF)?),
        Output::Folder(dir) => {
            plan.folder("-o", dir)?;
            None
        }
    };
    if let Some(dir) = &args.trace {
        plan.folder("--trace", dir)?;
    }
    // The frame count: asked for, or the duration at this rate. The animation is validated for
    // the last frame's time.
    let text = chiaro::ron_io::read_text(&args.animation).map_err(anyhow::Error::msg)?;
    let spec: chiaro::motion::AnimationSpec =
        chiaro::ron_io::parse_ron(&text, &args.animation).map_err(anyhow::Error::msg)?;
    let frames = match args.frames {
        Some(0) => bail!("--frames: must be at least 1"),
        Some(n) if n > MAX_FRAMES => bail!("--frames: at most {MAX_FRAMES}, not {n}"),
        Some(n) => n,
        None if spec.duration.is_finite() && spec.duration > 0.0 => {
            let n = (spec.duration * args.fps).round().max(1.0);
            if n > f64::from(MAX_FRAMES) {
                bail!(
                    "--frames: duration × fps gives {} frames, at most {MAX_FRAMES}; give --frames or a lower --fps",
                    chiaro::number::Short(n)
                );
            }
            n as u32
        }
        None => 1, // the animation's own check names the duration
    };
    let until = f64::from(frames - 1) / args.fps;
    let mut animation = Animation::from_spec(spec, until).map_err(|e| e.located(&text, &args.animation))?;
    let viewport = animation.rest().viewport;
    let asked = budget::Asked {
        method: args.method,
        shaded: args.shading.is_some(),
        outputs: FRAME_OUTPUTS,
        traced: args.trace.is_some(),
        halftone: None,
        // The GIF encoder's RGBA copy of a frame and the frame itself.
        extra: if gif_file.is_some() { 4 + 3 } else { 0 },
        // Each frame rendered once, traced or not.
        retraced: false,
    };
    budget::check(viewport.width, viewport.height, asked)
        .with_context(|| args.animation.display().to_string())?;
    let name = |i: u32, ext: &str| format!("frame-{i:04}.{ext}");
    let mut frame_targets = Vec::new();
    if let Output::Folder(dir) = &output {
        for i in 0..frames {
            frame_targets.push(plan.check("-o", &dir.join(name(i, "png")), Format::PNG)?);
        }
    }
    let mut trace_targets = Vec::new();
    if let Some(dir) = &args.trace {
        for i in 0..frames {
            trace_targets.push(plan.check("--trace", &dir.join(name(i, "txt")), Format::TEXT)?);
        }
    }

    // Every frame streamed: to the GIF encoder, or to its PNG file, and its trace to its file,
    // one at a time (memory does not grow with the frame count). Nothing is renamed into place
    // before the last frame is written.
    let mut gif = match gif_file.as_mut() {
        Some(file) => Some(gif_encoder(file, args.fps)?),
        None => None,
    };
    let mut written = Vec::new();
    let mut frame_targets = frame_targets.into_iter();
    let mut trace_targets = trace_targets.into_iter();
    let mut truncated = Vec::new();
    let mut progress = Progress::new(frames);
    for index in 0..frames {
        let t = f64::from(index) / args.fps;
        let image = match trace_targets.next() {
            Some(target) => {
                let mut recorder = Recorder::with_cap(args.trace_cap);
                let image = frame(&mut animation, index, t, &options, &mut recorder)?;
                if recorder.is_truncated() {
                    truncated.push(index);
                }
                let mut text = String::new();
                write_text(recorder.steps(), &mut text)?;
                drop(recorder);
                written.push(Pending::create(target)?.bytes(text.as_bytes())?);
                image
            }
            None => frame(&mut animation, index, t, &options, &mut NoTrace)?,
        };
        match (&mut gif, frame_targets.next()) {
            (Some((encoder, delay)), _) => {
                let rgba: RgbaImage = image::DynamicImage::ImageRgb8(image).into_rgba8();
                encoder.encode_frame(Frame::from_parts(rgba, 0, 0, *delay))?;
            }
            (None, Some(target)) => {
                let mut file = Pending::create(target)?;
                encode_png(&mut file, &image)?;
                written.push(file.finish()?);
            }
            (None, None) => bail!("no output for frame {index}"),
        }
        progress.tick(index + 1);
    }
    progress.finish();
    drop(gif); // writes the GIF's trailer
    if let Some(file) = gif_file {
        written.insert(0, file.finish()?);
    }
    plan.commit(written)?;
    if let (Some(&first), Some(dir)) = (truncated.first(), &args.trace) {
        eprintln!(
            "animate: {} of {frames} frames' traces reached --trace-cap ({} steps) and end with a \
             Truncated step, the first {}",
            truncated.len(),
            args.trace_cap,
            dir.join(name(first, "txt")).display()
        );
    }

    // The energy drift of each physical object at the last frame.
    let objects: Vec<(usize, String, String, f64)> = animation
        .rig()
        .objects()
        .iter()
        .enumerate()
        .filter_map(|(i, o)| match &o.motion {
            Some(Motion::Physical(p)) => Some((i, o.name.clone(), p.integrator.name().to_owned(), p.step)),
            _ => None,
        })
        .collect();
    for (i, name, integrator, h) in objects {
        let drift = animation.rig_mut().drift(i, until).unwrap_or(0.0);
        eprintln!("animate: {name}: {integrator}, h = {h}: energy drift {drift:.3e} at t = {until:.3} s");
    }
    let to = match &output {
        Output::Gif(p) | Output::Folder(p) => p.display().to_string(),
    };
    eprintln!("animate: {frames} frames at {} fps (t = 0 to {until:.3} s) -> {to}", args.fps);
    Ok(ExitCode::SUCCESS)
}

/// `-o`: a `.gif` file, or a folder (existing, or to be created).
fn output_of(path: &Path) -> Result<Output> {
    let is_gif = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("gif"));
    if is_gif {
        if path.is_dir() {
            bail!("-o: {} is a folder", path.display());
        }
        return Ok(Output::Gif(path.to_owned()));
    }
    if path.exists() && !path.is_dir() {
        bail!("-o: {} is neither a .gif file nor a folder", path.display());
    }
    if path.extension().is_some() && !path.exists() {
        bail!("-o: {} is not a .gif file; give ANIM.gif or a folder for the PNG frames", path.display());
    }
    Ok(Output::Folder(path.to_owned()))
}

/// One frame: the moved scene, rendered.
fn frame<T: Tracer>(
    animation: &mut Animation,
    index: u32,
    t: f64,
    options: &Render,
    tracer: &mut T,
) -> Result<RgbImage> {
    let (_, scene) = animation.frame(index as usize, t, tracer).map_err(anyhow::Error::msg)?;
    render(&scene, options, tracer)
}

/// How each frame is rendered: the method, culling, the shading, if any, and the threads.
struct Render {
    method: crate::render::Method,
    cull_back_faces: bool,
    shading: Option<crate::render::ShadingArg>,
    tolerance: Option<f64>,
    threads: usize,
}

/// Renders a moved scene as `chiaro render` does, through the library's one pipeline: the
/// method asked (`auto` analyses each frame afresh, into the frame's trace: the poses change
/// what is exact), each polygon its own colour or, shaded, the lights and normals (and auto's
/// choices) prepared for this frame's moved polygons (errors name the field).
fn render<T: Tracer>(scene: &Scene, how: &Render, tracer: &mut T) -> Result<RgbImage> {
    let shading = crate::render::prepare_shading(scene, how.shading, how.tolerance, how.cull_back_faces)?;
    let options = chiaro::hidden::zbuffer::Options { cull_back_faces: how.cull_back_faces };
    let analysis = (how.method == crate::render::Method::Auto)
        .then(|| chiaro::hidden::auto::analyse(scene, &options, tracer));
    let outputs = FRAME_OUTPUTS;
    let request = crate::render::request(
        how.method,
        analysis.as_ref(),
        how.cull_back_faces,
        shading.as_ref(),
        outputs,
        how.threads,
    )?;
    let answer = crate::render::checked(chiaro::render::render(scene, &request, tracer))?;
    crate::render::rgb_image(&answer)
}

/// A looping GIF encoder writing into `w`, and the delay of each frame: 1/fps seconds (GIF
/// counts in hundredths).
fn gif_encoder<W: Write>(w: W, fps: f64) -> Result<(GifEncoder<W>, Delay)> {
    let mut encoder = GifEncoder::new_with_speed(w, 10);
    encoder.set_repeat(Repeat::Infinite)?;
    Ok((encoder, Delay::from_saturating_duration(Duration::try_from_secs_f64(1.0 / fps)?)))
}

/// A progress bar on standard error, drawn only on a terminal.
struct Progress {
    total: u32,
    tty: bool,
}

impl Progress {
    fn new(total: u32) -> Progress {
        Progress { total, tty: std::io::stderr().is_terminal() }
    }

    fn tick(&mut self, done: u32) {
        if !self.tty {
            return;
        }
        const WIDTH: u32 = 30;
        let filled = (done * WIDTH / self.total.max(1)) as usize;
        let bar = format!("{}{}", "#".repeat(filled), "-".repeat(WIDTH as usize - filled));
        let mut err = std::io::stderr();
        let _ = write!(err, "\ranimate [{bar}] {done}/{} frames", self.total);
        let _ = err.flush();
    }

    fn finish(&mut self) {
        if self.tty {
            eprintln!();
        }
    }
}
