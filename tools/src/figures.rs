//! `chiaro figures -o DIR` (the default command): replay the corpus, then write every lecture
//! figure into DIR with a progress bar, with a step-through page beside each traced figure,
//! print where each file went, and write `DIR/index.html`, the lecture deck (`deck.rs`).

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};
use chiaro::corpus::load_case;

use crate::figs::{self, CASES};
use crate::output::{write_bytes, write_png};
use crate::replay;
use crate::{deck, view};

/// Arguments of `chiaro figures`.
#[derive(clap::Args)]
pub struct FiguresArgs {
    /// The folder to write the figures into.
    #[arg(short, long, default_value = "figures")]
    pub output: PathBuf,
}

impl Default for FiguresArgs {
    fn default() -> Self {
        FiguresArgs { output: PathBuf::from("figures") }
    }
}

/// One figure written: its file, title, section and caption, for the index.
struct Written {
    file: String,
    title: String,
    section: String,
    caption: String,
}

/// Replays the corpus (a failure stops here with its exit code), then writes the figures.
pub fn run(args: FiguresArgs) -> Result<ExitCode> {
    let code = replay::replay(replay::ReplayArgs::default())?;
    if code != ExitCode::SUCCESS {
        return Ok(code);
    }
    write_all(&args.output)?;
    Ok(ExitCode::SUCCESS)
}

/// Writes every figure and the index into `dir` (created if need be).
pub fn write_all(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create the folder {}", dir.display()))?;
    let builtin = figs::builtin();
    let total = builtin.len() + CASES.len();
    let mut written = Vec::new();
    let mut stepped = Vec::new();
    let mut done = 0;
    for f in &builtin {
        progress(done, total, f.file);
        write_png(&dir.join(f.file), &f.render())?;
        done += 1;
        written.push(Written {
            file: f.file.into(),
            title: f.title.into(),
            section: f.section.into(),
            caption: f.caption.into(),
        });
    }
    for cf in CASES {
        progress(done, total, cf.file);
        let path = replay::corpus_root().join(cf.case);
        let case = load_case(&path)?;
        let steps = case.trace().map_err(|e| anyhow::anyhow!("{}: the run failed: {e}", path.display()))?;
        let canvas =
            figs::draw_trace(&case, &steps, None, None).with_context(|| path.display().to_string())?;
        write_png(&dir.join(cf.file), &canvas)?;
        let title = format!("{}: corpus/{}", case.algorithm(), cf.case);
        // The step-through page beside the figure, drawn by the same code.
        let page = cf.file.replace(".png", ".html");
        let html = view::page(&title, case.source(), &steps, Some(&case))
            .with_context(|| path.display().to_string())?;
        write_bytes(&dir.join(&page), html.as_bytes())?;
        stepped.push((cf.file.to_string(), page));
        done += 1;
        written.push(Written {
            file: cf.file.into(),
            title,
            section: case.source().into(),
            caption: cf.caption.into(),
        });
    }
    progress(done, total, "done");
    eprintln!();
    for w in &written {
        println!("wrote {}", dir.join(&w.file).display());
    }
    for (_, page) in &stepped {
        println!("wrote {}", dir.join(page).display());
    }
    let index = dir.join("index.html");
    write_bytes(&index, index_with_steps(&written, &stepped).as_bytes())?;
    println!("wrote {}", index.display());
    Ok(())
}

/// A one-line progress bar on standard error.
fn progress(done: usize, total: usize, what: &str) {
    let width = 30;
    let filled = (done * width).checked_div(total).unwrap_or(width);
    let bar: String = "#".repeat(filled) + &".".repeat(width - filled);
    eprint!("\rfigures [{bar}] {done}/{total} {what:<40}");
    let _ = std::io::stderr().flush();
}

/// The index page: the lecture deck ([`deck`]), every figure with its title, caption and the
/// notes' section.
fn index_html(figures: &[Written]) -> String {
    index_with_steps(figures, &[])
}

/// The deck, with the step-through page of each traced figure (its PNG, its page).
fn index_with_steps(figures: &[Written], stepped: &[(String, String)]) -> String {
    let entries: Vec<deck::Entry> = figures
        .iter()
        .map(|f| deck::Entry {
            file: f.file.clone(),
            title: f.title.clone(),
            section: f.section.clone(),
            caption: f.caption.clone(),
            steps: stepped.iter().find(|(png, _)| *png == f.file).map(|(_, page)| page.clone()),
        })
        .collect();
    deck::page(&entries)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_index_escapes_and_cites_the_notes() {
        let w = Written {
            file: "a.png".into(),
            title: "A <b>".into(),
            section: "Colour Models & CIE".into(),
            caption: "x".into(),
        };
        let html = index_html(&[w]);
        assert!(html.contains("<img src=\"a.png\""));
        assert!(html.contains("A &lt;b&gt;"));
        assert!(html.contains("(Notes: Colour Models &amp; CIE.)"));
    }
}
