//! `chiaro draw CASE.ron -o FIGURE.png [--step N] [--level L]`: draw a case's trace (`--level`:
//! the Warnock subdivision's level whose classifications are labelled).

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use chiaro::corpus::load_case;

use crate::figs;
use crate::output::{Format, Plan};

/// Arguments of `chiaro draw`.
#[derive(clap::Args)]
pub struct DrawArgs {
    /// The case file.
    pub case: PathBuf,
    /// The PNG to write.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Draw the state after this step (numbered from 0, as `chiaro trace` prints them).
    #[arg(long)]
    pub step: Option<usize>,
    /// Warnock only: the level of the subdivision whose areas are framed and labelled with
    /// their classifications (0: the whole viewport; by default the deepest level whose areas
    /// are large enough to write in).
    #[arg(long)]
    pub level: Option<u32>,
}

/// Draws the case into the PNG; nothing is written when the figure cannot be drawn.
pub fn run(args: DrawArgs) -> Result<ExitCode> {
    let mut plan = Plan::new(&[&args.case]);
    let png = plan.file("-o", &args.output, Format::PNG)?;
    let case = load_case(&args.case)?;
    let mut canvas =
        figs::draw_case_at(&case, args.step, args.level).with_context(|| args.case.display().to_string())?;
    if let Some(warning) = figs::warn_if_failing(&mut canvas, &case) {
        eprintln!("warning: {}: {warning}", args.case.display());
    }
    plan.commit(vec![png.bytes(&canvas.png()?)?])?;
    println!("wrote {}", args.output.display());
    Ok(ExitCode::SUCCESS)
}
