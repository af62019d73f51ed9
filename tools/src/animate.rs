//! `chiaro animate ANIM.ron --frames N --fps F -o ANIM.gif` (or `-o FOLDER` for one PNG per
//! frame): every frame is the animation's scene with its objects moved to their poses at
//! t = index / fps, rendered as `chiaro render` renders (`--method zbuffer|painter|warnock|auto`,
//! `--cull-back-faces`, `--shading`); a progress bar on a terminal; each frame's trace on
//! request (`--trace DIR`); the physical objects' energy drift reported at the end.
//!
//! Everything is computed before anything is written, so a bad frame leaves no output at all;
//! every file goes through `output::write_atomic`.

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Duration;

use anyhow::{Context, Result, bail};
use chiaro::hidden::zbuffer;
use chiaro::motion::{Animation, Motion};
use chiaro::scene::Scene;
use chiaro::shade;
use chiaro::trace::{NoTrace, Overflow, Recorder, Tracer, write_text};
use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame, RgbImage, RgbaImage};

use crate::output::write_bytes;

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
    /// (without it each polygon shows its own colour).
    #[arg(long, value_enum)]
    pub shading: Option<crate::render::ShadingArg>,
    /// The most steps kept in one frame's trace.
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
    let options = Render {
        method: args.method,
        options: zbuffer::Options { cull_back_faces: args.cull_back_faces },
        shading: args.shading,
    };
    let output = output_of(&args.output)?;
    if let Some(dir) = &args.trace
        && dir.exists()
        && !dir.is_dir()
    {
        bail!("--trace: {} is not a folder", dir.display());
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

    // Every frame, in memory first.
    let mut progress = Progress::new(frames);
    let mut images = Vec::with_capacity(frames as usize);
    let mut traces = Vec::new();
    for index in 0..frames {
        let t = f64::from(index) / args.fps;
        let image = if args.trace.is_some() {
            let mut recorder = Recorder::with_cap(args.trace_cap);
            let image = frame(&mut animation, index, t, &options, &mut recorder)?;
            let mut text = String::new();
            write_text(recorder.steps(), &mut text)?;
            traces.push(text);
            image
        } else {
            frame(&mut animation, index, t, &options, &mut NoTrace)?
        };
        images.push(image);
        progress.tick(index + 1);
    }
    progress.finish();

    // Then the files.
    match &output {
        Output::Gif(path) => write_bytes(path, &gif(&images, args.fps)?)?,
        Output::Folder(dir) => {
            std::fs::create_dir_all(dir).with_context(|| format!("-o: cannot create {}", dir.display()))?;
            for (i, image) in images.iter().enumerate() {
                write_bytes(&dir.join(format!("frame-{i:04}.png")), &png(image)?)?;
            }
        }
    }
    if let Some(dir) = &args.trace {
        std::fs::create_dir_all(dir).with_context(|| format!("--trace: cannot create {}", dir.display()))?;
        for (i, text) in traces.iter().enumerate() {
            write_bytes(&dir.join(format!("frame-{i:04}.txt")), text.as_bytes())?;
        }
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

/// How each frame is rendered: the method, its options and the shading, if any.
struct Render {
    method: crate::render::Method,
    options: zbuffer::Options,
    shading: Option<crate::render::ShadingArg>,
}

/// Renders a moved scene as `chiaro render` does, by the same function: the method asked
/// (`auto` analyses each frame afresh, into the frame's trace: the poses change what is
/// exact), each polygon its own colour or, shaded, the lights and normals prepared for this
/// frame's moved polygons (errors name the field).
fn render<T: Tracer>(scene: &Scene, how: &Render, tracer: &mut T) -> Result<RgbImage> {
    let shading = match how.shading {
        Some(method) => Some(shade::Shading::new(scene, method.into(), Overflow::Clamp, &mut NoTrace)?),
        None => None,
    };
    let analysis = (how.method == crate::render::Method::Auto)
        .then(|| chiaro::hidden::auto::analyse(scene, &how.options, tracer));
    let (frame, _) = crate::render::render_frame(
        how.method,
        scene,
        &how.options,
        shading.as_ref(),
        analysis.as_ref(),
        tracer,
    )?;
    crate::render::frame_image(&frame)
}

/// The frames as a looping GIF, each shown 1/fps seconds (GIF counts in hundredths).
fn gif(images: &[RgbImage], fps: f64) -> Result<Vec<u8>> {
    let mut bytes = Vec::new();
    {
        let mut encoder = GifEncoder::new_with_speed(&mut bytes, 10);
        encoder.set_repeat(Repeat::Infinite)?;
        let delay = Delay::from_saturating_duration(Duration::try_from_secs_f64(1.0 / fps)?);
        for image in images {
            let rgba: RgbaImage = image::DynamicImage::ImageRgb8(image.clone()).into_rgba8();
            encoder.encode_frame(Frame::from_parts(rgba, 0, 0, delay))?;
        }
    }
    Ok(bytes)
}

/// One frame as PNG bytes.
fn png(image: &RgbImage) -> Result<Vec<u8>> {
    let mut bytes = std::io::Cursor::new(Vec::new());
    image.write_to(&mut bytes, image::ImageFormat::Png)?;
    Ok(bytes.into_inner())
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
