//! `chiaro new KIND [-o FILE]`: a case template to fill in by hand; `chiaro show CASE`: the
//! computed output and steps in the case's own `expect` syntax, headed as a draft to check;
//! `chiaro schema [KIND]`: the reference of every kind (or one, or `Scene`).

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Result, bail};
use chiaro::corpus::{load_case_text, refusal, schema};
use chiaro::trace::step_line;

use crate::output::{Format, Plan};

/// A case file.
const RON: Format = Format { name: "RON", extensions: &["ron"] };

/// The template of every case kind (tools/templates/KIND.ron), in the order of `chiaro schema`.
const TEMPLATES: &[(&str, &str)] = &[
    ("Illuminate", include_str!("../templates/Illuminate.ron")),
    ("ColourConvert", include_str!("../templates/ColourConvert.ron")),
    ("ColourComplement", include_str!("../templates/ColourComplement.ron")),
    ("ColourMix", include_str!("../templates/ColourMix.ron")),
    ("ColourName", include_str!("../templates/ColourName.ron")),
    ("CieChromaticity", include_str!("../templates/CieChromaticity.ron")),
    ("CieSpectral", include_str!("../templates/CieSpectral.ron")),
    ("CieDominant", include_str!("../templates/CieDominant.ron")),
    ("CieLight", include_str!("../templates/CieLight.ron")),
    ("CieComplement", include_str!("../templates/CieComplement.ron")),
    ("CieGamut", include_str!("../templates/CieGamut.ron")),
    ("CieMix", include_str!("../templates/CieMix.ron")),
    ("CieRgbSystem", include_str!("../templates/CieRgbSystem.ron")),
    ("Motion", include_str!("../templates/Motion.ron")),
    ("MotionPeriod", include_str!("../templates/MotionPeriod.ron")),
    ("VertexNormal", include_str!("../templates/VertexNormal.ron")),
    ("GouraudSpan", include_str!("../templates/GouraudSpan.ron")),
    ("PhongEdge", include_str!("../templates/PhongEdge.ron")),
    ("Halftone", include_str!("../templates/Halftone.ron")),
    ("ZBuffer", include_str!("../templates/ZBuffer.ron")),
    ("BackFace", include_str!("../templates/BackFace.ron")),
    ("Painter", include_str!("../templates/Painter.ron")),
    ("Warnock", include_str!("../templates/Warnock.ron")),
    ("Auto", include_str!("../templates/Auto.ron")),
    ("AutoShading", include_str!("../templates/AutoShading.ron")),
];

/// Arguments of `chiaro new`.
#[derive(clap::Args)]
pub struct NewArgs {
    /// The case kind, as written in a case file (Painter, ColourConvert, ..: `chiaro schema` lists them).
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

/// Arguments of `chiaro schema`.
#[derive(clap::Args)]
pub struct SchemaArgs {
    /// A case kind (or `Scene`); none: the whole reference, as docs/cases.md has it.
    pub kind: Option<String>,
}

/// Prints the reference of a kind, of a scene, or of everything.
pub fn schema(args: SchemaArgs) -> Result<ExitCode> {
    let text = match args.kind.as_deref() {
        None => schema::reference(),
        Some(k) if k.eq_ignore_ascii_case("scene") => schema::render_scene(),
        Some(k) => match schema::kind(k) {
            Some(kind) => schema::render_kind(kind),
            None => {
                let known: Vec<&str> = schema::KINDS.iter().map(|k| k.name).collect();
                bail!("no case kind {k:?}: the kinds are {}, and Scene", known.join(", "));
            }
        },
    };
    print_text(&text)?;
    Ok(ExitCode::SUCCESS)
}

/// Prints text on stdout; a reader that closed it (`| head`) is no error.
fn print_text(text: &str) -> Result<()> {
    match std::io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(e.into()),
        _ => Ok(()),
    }
}

/// The template of a case kind.
pub fn template(kind: &str) -> Option<&'static str> {
    TEMPLATES.iter().find(|(k, _)| k.eq_ignore_ascii_case(kind)).map(|(_, t)| *t)
}

/// Prints or writes the template of a kind; an unknown kind is exit 2 naming the known ones.
pub fn new(args: NewArgs) -> Result<ExitCode> {
    let Some(text) = template(&args.kind) else {
        let known: Vec<&str> = TEMPLATES.iter().map(|(k, _)| *k).collect();
        bail!("no template for {:?}: the kinds are {}", args.kind, known.join(", "));
    };
    match args.output {
        None => print_text(text)?,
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
    let (case, text) = load_case_text(&args.case)?;
    let (output, steps) =
        case.draft().map_err(|e| refusal(&args.case, &case, &text, format!("the input is refused: {e}")))?;
    let mut out =
        format!("// DRAFT computed by chiaro from {}: not a hand calculation.\n", args.case.display());
    out.push_str("// Check every value by hand before it goes in a case; no case in corpus/ is written\n");
    out.push_str("// by running the engine (docs/cases.md).\n");
    let defaults = schema::defaults_used(&case, &text);
    if !defaults.is_empty() {
        out.push_str("// Defaults used (fields the case leaves out whose default changes the result):\n");
        for line in &defaults {
            let _ = writeln!(out, "//   {line}");
        }
    }
    let _ = writeln!(out, "expect: (\n  output: {},\n  steps: Exact([", output.replace('\n', "\n  "));
    for step in &steps {
        let _ = writeln!(out, "    {},", step_line(step));
    }
    out.push_str("  ]),\n),\n");
    print_text(&out)?;
    Ok(ExitCode::SUCCESS)
}
