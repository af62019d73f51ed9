//! The reference as Markdown that reads as plain text too: lists, no tables of types (a type's
//! `|` would split a table's cell).

use std::fmt::Write;

use super::probe::{Shape, describe, describe_shape, shape_of};
use super::step_docs::{StepDoc, step_doc};
use super::{Field, KINDS, Kind, MATERIAL_FIELDS, POLYGON_FIELDS, SCENE_FIELDS};
use crate::corpus::Case;
use crate::scene::SceneSpec;
use crate::trace::Step;

/// How deep an output's type is opened: a frame's poses' fields.
const OUTPUT_DEPTH: usize = 3;

/// The whole reference: the kinds in a table, each kind, the scene, every step.
pub fn reference() -> String {
    let mut out = String::from("| Kind | What it checks | Corpus |\n|---|---|---|\n");
    for k in KINDS {
        let _ = writeln!(out, "| `{}` | {} | `{}` |", k.name, k.what, k.corpus);
    }
    for k in KINDS {
        out.push('\n');
        out.push_str(&kind_text(k));
    }
    out.push('\n');
    out.push_str(&render_scene());
    out.push('\n');
    out.push_str(&render_steps(None));
    out
}

/// One kind, and the steps of the families it emits.
pub fn render_kind(k: &Kind) -> String {
    let mut out = kind_text(k);
    if !k.steps.is_empty() {
        out.push('\n');
        out.push_str(&render_steps(Some(k.steps)));
    }
    out
}

fn kind_text(k: &Kind) -> String {
    let mut out = format!("### `{}`: {}\n\n", k.name, k.what);
    let _ = writeln!(out, "Template: `chiaro new {}`; examples: `corpus/{}`.\n", k.name, k.corpus);
    fields(&mut out, k.fields, |f| describe::<Case>(&[k.name, f.name], f.depth));
    let path = [k.name, "expect", "output"];
    let output = match shape_of::<Case>(&path) {
        Shape::Optional(inner) => describe_shape::<Case>(&inner, &path, OUTPUT_DEPTH),
        other => describe_shape::<Case>(&other, &path, OUTPUT_DEPTH),
    };
    let _ = writeln!(out, "\nOutput: {}: `{output}`.", k.output);
    let steps: Vec<String> = k.steps.iter().map(|s| format!("`{s}`")).collect();
    let _ = writeln!(
        out,
        "\nSteps: {}.",
        if steps.is_empty() { "none (a table look-up)".to_owned() } else { steps.join(", ") }
    );
    out
}

fn fields(out: &mut String, fields: &[Field], shape: impl Fn(&Field) -> String) {
    for f in fields {
        let ty = f.shape.map_or_else(|| shape(f), str::to_owned);
        let default = match f.default {
            None => "required".to_owned(),
            Some(d) => format!("default {d}"),
        };
        let _ = writeln!(out, "- `{}`: {ty}; {default}. {}.", f.name, capitalised(f.meaning));
    }
}

fn capitalised(s: &str) -> String {
    let mut c = s.chars();
    c.next().map(|first| first.to_uppercase().chain(c).collect()).unwrap_or_default()
}

/// A scene's and a polygon's fields.
pub fn render_scene() -> String {
    let mut out =
        String::from("### A scene\n\nThe `scene` of a hidden-surface or shading case, and a scene file.\n\n");
    fields(&mut out, SCENE_FIELDS, |f| match f.name {
        "polygons" => "[a polygon, ..]".to_owned(),
        name => describe::<SceneSpec>(&[name], f.depth),
    });
    out.push_str("\nA polygon:\n\n");
    fields(&mut out, POLYGON_FIELDS, |f| describe::<SceneSpec>(&["polygons", f.name], f.depth));
    out.push_str("\nA material (a polygon's, an `Illuminate` case's):\n\n");
    fields(&mut out, MATERIAL_FIELDS, |f| describe::<SceneSpec>(&["polygons", "material", f.name], f.depth));
    out
}

/// Every step of the given families (all when `None`), with its fields and, from the steps'
/// doc comments, what the step and each field mean.
pub(crate) fn render_steps(families: Option<&[&str]>) -> String {
    let mut out = String::from("### Steps\n\n");
    let Shape::Enum(all) = shape_of::<Step>(&[]) else { return out };
    for family in all.iter().filter(|f| families.is_none_or(|only| only.contains(f))) {
        match shape_of::<Step>(&[family]) {
            Shape::Enum(steps) => {
                for step in steps {
                    let fields = match shape_of::<Step>(&[family, step]) {
                        Shape::Struct(fields) => {
                            let each: Vec<String> = fields
                                .iter()
                                .map(|f| format!("{f}: {}", describe::<Step>(&[family, step, f], 1)))
                                .collect();
                            format!("({})", each.join(", "))
                        }
                        Shape::Unit => String::new(),
                        other => format!("({})", describe_shape::<Step>(&other, &[family, step], 1)),
                    };
                    let _ = write!(out, "- `{family}({step}{fields})`");
                    meanings(&mut out, step_doc(family, step));
                }
            }
            Shape::Struct(fields) => {
                let each: Vec<String> =
                    fields.iter().map(|f| format!("{f}: {}", describe::<Step>(&[family, f], 1))).collect();
                let _ = write!(out, "- `{family}({})`", each.join(", "));
                meanings(&mut out, step_doc("Step", family));
            }
            _ => {}
        }
    }
    out
}

/// After a step's line: what it is, then a line per field saying what it means.
fn meanings(out: &mut String, doc: Option<&StepDoc>) {
    let Some(doc) = doc else {
        out.push('\n');
        return;
    };
    if doc.meaning.is_empty() {
        out.push('\n');
    } else {
        let _ = writeln!(out, ": {}", doc.meaning);
    }
    for (field, meaning) in &doc.fields {
        let _ = writeln!(out, "  - `{field}`: {meaning}");
    }
}
