//! `chiaro replay`.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};
use chiaro::corpus::{discover_all, load_case_text, refusal};

/// Arguments of `chiaro replay`.
#[derive(clap::Args, Default)]
pub struct ReplayArgs {
    /// Case files or folders (default: the corpus).
    pub paths: Vec<PathBuf>,
}

/// The corpus folder: `./corpus`, or the one in this source tree when run elsewhere.
pub fn corpus_root() -> PathBuf {
    let here = PathBuf::from("corpus");
    if here.is_dir() {
        return here;
    }
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../corpus")
}

/// Replays cases: a line per case, then `N passed, M failed`. Exit 1 if a case fails, 2 if a
/// case could not be loaded (the others still run and are reported) or there is no case at all.
pub fn replay(args: ReplayArgs) -> Result<ExitCode> {
    let roots = if args.paths.is_empty() { vec![corpus_root()] } else { args.paths };
    for root in &roots {
        if !root.exists() {
            anyhow::bail!("{}: no such file or folder", root.display());
        }
    }
    let files = discover_all(&roots).context("cannot read a folder of cases")?;
    if files.is_empty() {
        let places: Vec<String> = roots.iter().map(|r| r.display().to_string()).collect();
        anyhow::bail!("no cases (.ron files) in {}: nothing to replay", places.join(", "));
    }
    let (mut passed, mut failed, mut invalid) = (0, 0, 0);
    for file in &files {
        match load_case_text(file) {
            Err(e) => {
                invalid += 1;
                println!("error {e}");
            }
            Ok((case, text)) => {
                let verdict = case.replay();
                if verdict.refused {
                    invalid += 1;
                    println!("error {}", refusal(file, &case, &text, verdict.failures.join("; ")));
                } else if verdict.passed() {
                    passed += 1;
                    println!("ok    {}", file.display());
                } else {
                    failed += 1;
                    println!("FAIL  {}  ({})", file.display(), case.source());
                    for line in &verdict.failures {
                        println!("    {line}");
                    }
                }
            }
        }
    }
    println!("{passed} passed, {} failed", failed + invalid);
    Ok(match (invalid, failed) {
        (0, 0) => ExitCode::SUCCESS,
        (0, _) => ExitCode::from(1),
        _ => ExitCode::from(2),
    })
}
