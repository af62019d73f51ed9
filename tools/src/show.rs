//! `chiaro new KIND [-o FILE]`: a case template to fill in by hand; `chiaro show CASE`: the
//! computed output and steps in the case's own `expect` syntax, headed as a draft to check.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use chiaro::corpus::load_case;
use chiaro::trace::step_line;

use crate::output::{Format, Plan};

/// A case file.
const RON: Format = Format { name: "RON", extensions: &["ron"] };

/// The kinds with a template, and the template (tools/templates/KIND.ron).
const TEMPLATES: &[(&str, &str)] = &[
    ("Painter", include_str!("../templates/Painter.ron")),
    ("ColourConvert", include_str!("../templates/ColourConvert.ron")),
];

/// Arguments of `chiaro new`.
#[derive(clap::Args)]
pub struct NewArgs {
    /// The case kind, as written in a case file (Painter, ColourConvert).
    pub kind: String,
    /// Write the template here (it must not exist yet) instead of printing it.
    #[arg(short = 'o', long = "output")]
    pub output: Option<PathBuf>,
}

/// Arguments of `chiaro show`.
#[derive(clap::Args)]
pub struct ShowArgs {
    /// The case file.
    pub case: PathBuf,
}

/// The template of a case kind.
pub fn template(kind: &str) -> Option<&'static str> {
    TEMPLATES.iter().find(|(k, _)| k.eq_ignore_ascii_case(kind)).map(|(_, t)| *t)
}

/// Prints or writes the template of a kind; an unknown kind is exit 2 naming the known ones.
pub fn new(args: NewArgs) -> Result<ExitCode> {
    let Some(text) = template(&args.kind) else {
        let known: Vec<&str> = TEMPLATES.iter().map(|(k, _)| *k).collect();
        bail!("no template for {:?}: the kinds with one are {}", args.kind, known.join(", "));
    };
    match args.output {
        None => print!("{text}"),
        Some(path) => {
            if path.exists() {
                bail!("{}: exists already; give a new file", path.display());
            }
            let mut plan = Plan::new(&[]);
            let file = plan.file("-o", &path, RON)?;
            plan.commit(vec![file.bytes(text.as_bytes())?])?;
            println!("wrote {}", path.display());
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// Prints what the engine computes for a case, as a draft for its `expect`.
pub fn show(args: ShowArgs) -> Result<ExitCode> {
    let case = load_case(&args.case)?;
    let (output, steps) =
        case.draft().with_context(|| format!("{}: the input is refused", args.case.display()))?;
    println!("// DRAFT computed by chiaro from {}: not a hand calculation.", args.case.display());
    println!("// Check every value by hand before it goes in a case; no case in corpus/ is written");
    println!("// by running the engine (docs/cases.md).");
    println!("expect: (");
    println!("  output: {},", output.replace('\n', "\n  "));
    println!("  steps: Exact([");
    for step in &steps {
        println!("    {},", step_line(step));
    }
    println!("  ]),");
    println!("),");
    Ok(ExitCode::SUCCESS)
}
