//! `chiaro`: replay the corpus, print and draw traces, convert colours, render scenes, and write
//! the lecture figures and charts.
//!
//! Exit codes everywhere: 0 success, 1 a verification failed (replay), 2 bad input or usage.

mod animate;
mod budget;
mod chart;
mod cie;
mod colour;
mod deck;
#[allow(dead_code)] // the parts the trace figures and `chiaro chart` (issue 9) use as they land
mod draw;
mod draw_case;
mod figs;
mod figures;
mod halftone;
mod output;
mod render;
mod render_stats;
mod replay;
mod show;
mod stability;
mod trace;
mod view;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// The `chiaro` command line.
#[derive(Parser)]
#[command(
    name = "chiaro",
    version,
    about = "Trace and verify the classic algorithms of light, colour, shading and hidden surfaces"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Replay the corpus and write the lecture figures (the default command).
    Figures(figures::FiguresArgs),
    /// Draw a case's trace as a figure.
    Draw(draw_case::DrawArgs),
    /// Replay corpus cases (default: the whole corpus) against their expectations.
    Replay(replay::ReplayArgs),
    /// Print (or write with -o) a template of a case kind to fill in by hand.
    New(show::NewArgs),
    /// Print the reference of the case kinds (or of one, or of a scene): fields, defaults, output, steps.
    Schema(show::SchemaArgs),
    /// Print what chiaro computes for a case, in the case's `expect` syntax, as a draft to check by hand.
    Show(show::ShowArgs),
    /// Print a case's trace: sentences in the notes' words, RON to paste into a case, or JSON Lines.
    Trace(trace::TraceArgs),
    /// Write a page that plays a case's trace step by step (one self-contained HTML file).
    View(view::ViewArgs),
    /// Colour-model conversions and the CIE chromaticity diagram.
    #[command(subcommand)]
    Colour(colour::ColourCommand),
    /// Halftone an image: the notes' 2×2/3×3 patterns, Bayer dither, Floyd–Steinberg; or
    /// compare them all (--compare).
    Halftone(halftone::HalftoneArgs),
    /// Render a scene file: the image, and optionally the id and depth buffers and timings.
    Render(render::RenderArgs),
    /// Measure every method where it is known to fail and write the tables (STABILITY.md).
    Stability(stability::StabilityArgs),
    /// Render an animation (a scene with moving objects) as a GIF or a folder of PNG frames.
    Animate(animate::AnimateArgs),
    /// Measure speed against accuracy on this machine and draw the charts (PNG + CSV each).
    Chart(chart::ChartArgs),
}

fn main() -> ExitCode {
    output::remove_temporaries_on_interrupt();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            let _ = e.print(); // --help, --version
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            // A usage error on one line, like every other bad input (clap spreads it over several).
            let text = e.render().to_string();
            let lines = text
                .lines()
                .map(str::trim)
                .filter(|l| !l.is_empty() && !l.starts_with("For more information"));
            let line = lines.filter(|l| !l.starts_with("Usage:")).collect::<Vec<_>>().join(" ");
            eprintln!("chiaro: {line}");
            return ExitCode::from(2);
        }
    };
    quiet_on_closed_stdout();
    let result = match cli.command.unwrap_or(Command::Figures(figures::FiguresArgs::default())) {
        Command::Figures(args) => figures::run(args),
        Command::Draw(args) => draw_case::run(args),
        Command::Replay(args) => replay::replay(args),
        Command::New(args) => show::new(args),
        Command::Show(args) => show::show(args),
        Command::Schema(args) => show::schema(args),
        Command::Trace(args) => trace::run(args),
        Command::View(args) => view::run(args),
        Command::Colour(cmd) => colour::run(cmd),
        Command::Halftone(args) => halftone::run(args),
        Command::Stability(args) => stability::run(args),
        Command::Render(args) => render::run(args),
        Command::Animate(args) => animate::run(args),
        Command::Chart(args) => chart::run(args),
    };
    match result {
        Ok(code) => code,
        // The reader closed standard output (`chiaro trace CASE | head`): it has what it wanted.
        Err(e) if closed_stdout(&e) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("chiaro: error: {}", one_line(&e));
            ExitCode::from(2)
        }
    }
}

/// `print!` and `println!` panic when standard output is a pipe whose reader has gone
/// (`chiaro replay | head`): that reader has what it wanted, so the process ends quietly with
/// exit 0, as a command that returns the write's error does ([`closed_stdout`]). Every other
/// panic keeps the default report.
fn quiet_on_closed_stdout() {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let report = info.to_string();
        if report.contains("failed printing to stdout") && report.contains("Broken pipe") {
            std::process::exit(0);
        }
        default(info);
    }));
}

/// Whether `e` is a write to a pipe whose reader has gone (Rust ignores SIGPIPE, so the write
/// fails with `BrokenPipe` instead of ending the process).
fn closed_stdout(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>().is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
    })
}

/// An error and its causes on one line.
fn one_line(e: &anyhow::Error) -> String {
    e.chain().map(|c| c.to_string()).collect::<Vec<_>>().join(": ")
}
