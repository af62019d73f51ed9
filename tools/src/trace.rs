//! `chiaro trace CASE.ron [--format text|ron|json]`: a case's trace in one of three forms, and
//! the same forms for `chiaro render SCENE.ron --trace FILE`.
//!
//! - `text` (the default): one sentence per step in the notes' words, with the numbers,
//!   numbered from 0 (the numbers `chiaro draw --step N` takes) and indented by nesting.
//! - `ron`: the steps alone, one per line with a trailing comma, ready to paste into a case's
//!   `steps: Exact([...])`; a `//` comment first says it is a draft to check by hand (no case
//!   is produced by running the engine).
//! - `json`: JSON Lines, one object per step and nothing else, so there are as many lines as
//!   `ron` has steps. Each object is
//!   `{"step": i, "family": "Z", "kind": "DepthTest", "depth": d, "text": "...", "fields": {...}, "ron": "..."}`:
//!   `fields` are the step's named values (a number that is not finite is written as the
//!   string `"inf"`, `"-inf"` or `"NaN"`, which JSON cannot hold as a number; an enum value
//!   as its name, `None` as null), `depth` the sentence's nesting and `ron` the step exactly,
//!   which reads back into the same step.
//!
//! A trace is written as it is made ([`Writer`] is a [`Tracer`]), so a scene's trace never has
//! to fit in memory; it stops after [`CAP`] steps with one explicit `Truncated` step.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use chiaro::corpus::{Value, load_case_text, refusal, to_value};
use chiaro::trace::{Narrator, Step, Tracer, kind_of, step_line};
use clap::ValueEnum;
use serde_json::json;

/// The form of a trace.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum Format {
    /// One sentence per step, in the notes' words.
    #[default]
    Text,
    /// The steps as RON, to paste into a case (a draft, to be checked by hand).
    Ron,
    /// JSON Lines, one object per step.
    Json,
}

/// Arguments of `chiaro trace`.
#[derive(clap::Args)]
pub struct TraceArgs {
    /// The case file.
    pub case: PathBuf,
    /// text (sentences), ron (steps to paste into a case, a draft) or json (JSON Lines).
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
}

/// The most steps written of one trace; then one `Truncated` step.
pub const CAP: usize = 1_000_000;

/// Prints a case's trace in the form asked.
pub fn run(args: TraceArgs) -> Result<ExitCode> {
    let (case, text) = load_case_text(&args.case)?;
    let steps =
        case.trace().map_err(|e| refusal(&args.case, &case, &text, format!("the run failed: {e}")))?;
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    let mut writer = Writer::new(args.format, &mut out, &args.case.display().to_string())?;
    for step in steps {
        writer.step(step);
    }
    writer.finish()?;
    out.flush()?;
    Ok(ExitCode::SUCCESS)
}

/// Writes the steps given to it in one form, as they come.
pub struct Writer<'w> {
    format: Format,
    out: &'w mut dyn Write,
    narrator: Narrator,
    written: usize,
    truncated: bool,
    error: Option<std::io::Error>,
}

impl<'w> Writer<'w> {
    /// A writer of `format` into `out`; `what` names the trace in the draft label of `ron`.
    pub fn new(format: Format, out: &'w mut dyn Write, what: &str) -> Result<Self> {
        if format == Format::Ron {
            writeln!(
                out,
                "// draft: the steps chiaro computed for {what}, one per line; check every one by hand\n\
                 // (from the notes or a hand calculation) before pasting them into a case's steps: Exact([...])"
            )?;
        }
        Ok(Writer { format, out, narrator: Narrator::new(), written: 0, truncated: false, error: None })
    }

    /// The first write error, if any (a tracer cannot return one as it goes).
    pub fn finish(self) -> Result<()> {
        match self.error {
            Some(e) => Err(e).context("cannot write the trace"),
            None => Ok(()),
        }
    }

    fn write(&mut self, step: &Step) -> std::io::Result<()> {
        let i = self.written;
        let sentence = self.narrator.say(step);
        match self.format {
            Format::Text => {
                writeln!(self.out, "{i:>6}  {:indent$}{}", "", sentence.text, indent = 2 * sentence.depth)
            }
            Format::Ron => writeln!(self.out, "{},", step_line(step)),
            Format::Json => {
                let kind = kind_of(step);
                let line = json!({
                    "step": i,
                    "family": kind.family,
                    "kind": kind.name,
                    "depth": sentence.depth,
                    "text": sentence.text,
                    "fields": fields(step),
                    "ron": step_line(step),
                });
                writeln!(self.out, "{line}")
            }
        }
    }
}

impl Tracer for Writer<'_> {
    fn enabled(&self) -> bool {
        !self.truncated && self.error.is_none()
    }

    fn step(&mut self, step: Step) {
        if !self.enabled() {
            return;
        }
        let step = if self.written == CAP {
            self.truncated = true;
            Step::Truncated { after: CAP }
        } else {
            step
        };
        if let Err(e) = self.write(&step) {
            self.error = Some(e);
        }
        self.written += 1;
    }
}

/// A step's named values as JSON: the content of its innermost variant.
pub fn fields(step: &Step) -> serde_json::Value {
    match to_value(step) {
        Value::Variant(_, inner) => match *inner {
            Value::Variant(_, content) => json_of(&content),
            other => json_of(&other),
        },
        other => json_of(&other),
    }
}

/// A value tree as JSON; non-finite numbers as strings, enum values by name.
fn json_of(v: &Value) -> serde_json::Value {
    match v {
        Value::Unit | Value::None => serde_json::Value::Null,
        Value::Bool(b) => json!(b),
        Value::Int(i) => i64::try_from(*i).map_or_else(|_| json!(i.to_string()), |i| json!(i)),
        Value::Float(x) if x.is_finite() => json!(x),
        Value::Float(x) if x.is_nan() => json!("NaN"),
        Value::Float(x) => json!(if *x > 0.0 { "inf" } else { "-inf" }),
        Value::Str(s) => json!(s),
        Value::Some(inner) => json_of(inner),
        Value::Seq(items) => items.iter().map(json_of).collect(),
        Value::Fields(fields) => fields.iter().map(|(k, v)| (k.clone(), json_of(v))).collect(),
        Value::Variant(name, content) => match content.as_ref() {
            Value::Unit => json!(name),
            other => json!({ *name: json_of(other) }),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use chiaro::trace::{DepthVerdict, ZStep};

    fn written(format: Format, steps: &[Step]) -> String {
        let mut bytes = Vec::new();
        let mut w = Writer::new(format, &mut bytes, "a test").unwrap();
        for s in steps {
            w.step(s.clone());
        }
        w.finish().unwrap();
        String::from_utf8(bytes).unwrap()
    }

    fn z_steps() -> Vec<Step> {
        vec![
            Step::Z(ZStep::Init { width: 2, height: 1, depth: f64::INFINITY, background: [0.0; 3] }),
            Step::Z(ZStep::Polygon { polygon: 0, id: "A".into() }),
            Step::Z(ZStep::DepthTest {
                x: 1,
                y: 0,
                polygon: 0,
                z: 3.0,
                stored: f64::INFINITY,
                verdict: DepthVerdict::Replaced,
            }),
        ]
    }

    #[test]
    fn json_lines_read_back_into_the_same_steps() {
        let steps = z_steps();
        let text = written(Format::Json, &steps);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), steps.len());
        for (i, (line, step)) in lines.iter().zip(&steps).enumerate() {
            let v: serde_json::Value = serde_json::from_str(line).unwrap();
            assert_eq!(v["step"], i);
            let back: Step = chiaro::corpus::parse_ron(v["ron"].as_str().unwrap(), "json".as_ref()).unwrap();
            assert_eq!(&back, step);
        }
        let test: serde_json::Value = serde_json::from_str(lines[2]).unwrap();
        assert_eq!(test["family"], "Z");
        assert_eq!(test["kind"], "DepthTest");
        assert_eq!(test["fields"]["stored"], "inf");
        assert_eq!(test["fields"]["verdict"], "Replaced");
        assert_eq!(test["fields"]["z"], 3.0);
        assert_eq!(test["depth"], 1);
    }

    #[test]
    fn ron_is_a_labelled_draft_of_pasteable_steps() {
        let steps = z_steps();
        let text = written(Format::Ron, &steps);
        let (comments, lines): (Vec<&str>, Vec<&str>) = text.lines().partition(|l| l.starts_with("//"));
        assert!(comments[0].contains("draft"));
        assert_eq!(lines.len(), steps.len());
        let pasted = format!("[{}]", lines.join("\n"));
        let back: Vec<Step> = chiaro::corpus::parse_ron(&pasted, "ron".as_ref()).unwrap();
        assert_eq!(back, steps);
    }

    #[test]
    fn a_trace_past_the_cap_ends_with_one_truncated_step() {
        let mut sink = std::io::sink();
        let mut w = Writer::new(Format::Ron, &mut sink, "x").unwrap();
        w.written = CAP - 1;
        w.step(z_steps().remove(1));
        assert!(w.enabled());
        w.step(z_steps().remove(1));
        assert!(!w.enabled(), "the cap stops the trace");
        assert_eq!(w.written, CAP + 1);
    }
}
