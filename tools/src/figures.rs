//! `chiaro figures -o DIR` (the default command): replay the corpus, then write every lecture
//! figure into DIR with a progress bar, with a step-through page beside each traced figure,
//! print where each file went, and write `DIR/index.html`, the lecture deck (`deck.rs`).

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};
use chiaro::corpus::load_case;

use crate::figs::{self, CASES};
use crate::output::{Format, Pending, Plan};
use crate::replay;
use crate::{deck, view};

/// Arguments of `chiaro figures`.
#[derive(clap::Args)]
pub struct FiguresArgs {
    /// The folder to write the figures into.
    #[arg(short, long, default_value = "figures")]
    pub output: PathBuf,
    /// Draw the cases of this folder (one's own worked examples) instead of the lecture set:
    /// a figure per case whose family has one, each captioned with the case's source.
    #[arg(long)]
    pub cases: Option<PathBuf>,
}

impl Default for FiguresArgs {
    fn default() -> Self {
        FiguresArgs { output: PathBuf::from("figures"), cases: None }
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
    if let Some(cases) = &args.cases {
        write_cases(cases, &args.output)?;
        return Ok(ExitCode::SUCCESS);
    }
    let code = replay::replay(replay::ReplayArgs::default())?;
    if code != ExitCode::SUCCESS {
        return Ok(code);
    }
    write_all(&args.output)?;
    Ok(ExitCode::SUCCESS)
}

/// Writes every figure and the index into `dir` (created if need be), all or nothing: every
/// path is checked first, and the files are renamed into place only once all are drawn.
pub fn write_all(dir: &Path) -> Result<()> {
    let builtin = figs::builtin();
    let mut plan = Plan::new(&[]);
    plan.folder("-o", dir)?;
    let files: Vec<&str> = builtin.iter().map(|f| f.file).chain(CASES.iter().map(|c| c.file)).collect();
    let mut targets = Vec::with_capacity(files.len());
    for file in &files {
        targets.push(plan.check("-o", &dir.join(file), Format::PNG)?);
    }
    // The step-through page beside each traced figure.
    let mut pages = Vec::with_capacity(CASES.len());
    for cf in CASES {
        pages.push(plan.check("-o", &dir.join(page_of(cf.file)), Format::HTML)?);
    }
    let index = dir.join("index.html");
    let index_target = plan.check("-o", &index, Format::HTML)?;
    let total = files.len();
    let mut targets = targets.into_iter();
    let mut next = || targets.next().context("one target per figure");
    let mut pages = pages.into_iter();
    let (mut written, mut files_written, mut stepped) = (Vec::new(), Vec::new(), Vec::new());
    let mut done = 0;
    for f in &builtin {
        progress(done, total, f.file);
        files_written.push(Pending::create(next()?)?.bytes(&f.render().png()?)?);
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
        let steps = case.trace().with_context(|| format!("{}: the run failed", path.display()))?;
        let canvas =
            figs::draw_trace(&case, &steps, None, None).with_context(|| path.display().to_string())?;
        files_written.push(Pending::create(next()?)?.bytes(&canvas.png()?)?);
        let title = cf.title.to_string();
        // The step-through page, its frames drawn by the same code (none for a figure of the
        // answer alone: a motion's paths are the same at every step).
        let target = pages.next().context("one page per traced figure")?;
        if !figs::answer_only(&case) {
            let html = view::page(&title, case.source(), &steps, Some(&case))
                .with_context(|| path.display().to_string())?;
            files_written.push(Pending::create(target)?.bytes(html.as_bytes())?);
            stepped.push((cf.file.to_string(), page_of(cf.file)));
        }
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
    files_written.push(Pending::create(index_target)?.bytes(index_html(&written, &stepped).as_bytes())?);
    plan.commit(files_written)?;
    for w in &written {
        println!("wrote {}", dir.join(&w.file).display());
    }
    for (_, page) in &stepped {
        println!("wrote {}", dir.join(page).display());
    }
    println!("wrote {}", index.display());
    Ok(())
}

/// Draws every case under `cases` whose family has a figure into `dir`, with an index; a
/// case that does not pass is drawn with a warning on it and on standard error, a case whose
/// family has no figure is named and skipped. A folder with no case to draw is an error.
pub fn write_cases(cases: &Path, dir: &Path) -> Result<()> {
    let paths = chiaro::corpus::discover(cases)
        .with_context(|| format!("cannot read the folder of cases {}", cases.display()))?;
    let mut drawn = Vec::new();
    for path in &paths {
        let case = load_case(path)?;
        match figs::draw_case(&case, None) {
            Ok(mut canvas) => {
                if let Some(w) = figs::warn_if_failing(&mut canvas, &case) {
                    eprintln!("warning: {}: {w}", path.display());
                }
                let rel = path.strip_prefix(cases).unwrap_or(path);
                let stem = rel.with_extension("").display().to_string().replace(['/', '\\'], "-");
                drawn.push((
                    format!("{stem}.png"),
                    stem.replace('-', " "),
                    case.source().to_string(),
                    canvas,
                ));
            }
            Err(e) => eprintln!("{}: no figure: {e:#}", path.display()),
        }
    }
    if drawn.is_empty() {
        anyhow::bail!("{}: no case there has a figure ({} cases read)", cases.display(), paths.len());
    }
    // All or nothing, as the lecture set: every path checked, then renamed together.
    let mut plan = Plan::new(&[]);
    plan.folder("-o", dir)?;
    let mut files = Vec::new();
    let mut written = Vec::new();
    for (file, title, source, canvas) in drawn {
        files.push(plan.file("-o", &dir.join(&file), Format::PNG)?.bytes(&canvas.png()?)?);
        // The section as the figure names it: the notes' section, or "Source: …" for one's own.
        let section = crate::draw::frame::section(&source);
        written.push(Written { file, title, section, caption: source });
    }
    let index = dir.join("index.html");
    files.push(plan.file("-o", &index, Format::HTML)?.bytes(index_html(&written, &[]).as_bytes())?);
    plan.commit(files)?;
    for w in &written {
        println!("wrote {}", dir.join(&w.file).display());
    }
    println!("wrote {}", index.display());
    Ok(())
}

/// The step-through page of a figure: `hidden-painter-swap.png` → `hidden-painter-swap.html`.
fn page_of(png: &str) -> String {
    format!("{}.html", png.trim_end_matches(".png"))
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
/// notes' section, and the step-through page of each traced figure (its PNG, its page).
fn index_html(figures: &[Written], stepped: &[(String, String)]) -> String {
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
        let html = index_html(&[w], &[]);
        assert!(html.contains("<img src=\"a.png\""));
        assert!(html.contains("A &lt;b&gt;"));
        assert!(html.contains("(Notes: Colour Models &amp; CIE.)"));
    }
}
