//! What each step and each of its fields means, read from their doc comments in
//! `src/trace/steps/` (embedded with `include_str!`), so the reference says it without a second
//! copy to keep in step. A proc macro could collect the comments at compile time; the step
//! files are written in one plain layout (a variant's fields one per line, each after its doc
//! comment), and a test checks that every field of every step is found with its meaning.

use std::collections::HashMap;
use std::sync::OnceLock;

/// The step files; `mod.rs` holds the `Step` enum (which type each family holds).
const FILES: [&str; 13] = [
    include_str!("../../trace/steps/mod.rs"),
    include_str!("../../trace/steps/backface.rs"),
    include_str!("../../trace/steps/cie.rs"),
    include_str!("../../trace/steps/colour.rs"),
    include_str!("../../trace/steps/halftone.rs"),
    include_str!("../../trace/steps/light.rs"),
    include_str!("../../trace/steps/motion.rs"),
    include_str!("../../trace/steps/painter.rs"),
    include_str!("../../trace/steps/raster.rs"),
    include_str!("../../trace/steps/scene.rs"),
    include_str!("../../trace/steps/shade.rs"),
    include_str!("../../trace/steps/warnock.rs"),
    include_str!("../../trace/steps/zbuffer.rs"),
];

/// One variant's doc comment and its fields' (name, doc comment), in the type's order.
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct StepDoc {
    /// What the step is.
    pub meaning: String,
    /// Each field's name and meaning.
    pub fields: Vec<(String, String)>,
}

struct Docs {
    /// (enum type, variant) → its docs.
    variants: HashMap<(String, String), StepDoc>,
    /// A family of `Step` (`Z`) → the enum type it holds (`ZStep`).
    families: HashMap<String, String>,
}

/// The docs of step `step` of family `family` (`("Z", "DepthTest")`); `Step`'s own variants
/// (`Truncated`) as family `Step`.
pub(crate) fn step_doc(family: &str, step: &str) -> Option<&'static StepDoc> {
    let docs = docs();
    let ty = if family == "Step" { "Step" } else { docs.families.get(family)? };
    docs.variants.get(&(ty.to_owned(), step.to_owned()))
}

fn docs() -> &'static Docs {
    static DOCS: OnceLock<Docs> = OnceLock::new();
    DOCS.get_or_init(|| {
        let mut docs = Docs { variants: HashMap::new(), families: HashMap::new() };
        for file in FILES {
            parse(file, &mut docs);
        }
        docs
    })
}

/// Reads the enums of one file: a `///` line adds to the doc of what follows; a line at four
/// spaces names a variant (`Name {`, `Name,` or, in `Step`, `Family(Type),`), one at eight a
/// field (`name: Type,`); attributes and plain comments are passed over.
fn parse(file: &str, docs: &mut Docs) {
    let mut ty: Option<&str> = None;
    let mut variant: Option<(String, StepDoc)> = None;
    let mut doc: Vec<&str> = Vec::new();
    for line in file.lines() {
        let text = line.trim_start();
        let indent = line.len() - text.len();
        if let Some(d) = text.strip_prefix("///") {
            doc.push(d.trim());
            continue;
        }
        if text.starts_with("#[") || text.starts_with("//") {
            continue;
        }
        if let Some(name) = text.strip_prefix("pub enum ").and_then(|r| r.strip_suffix(" {")) {
            ty = Some(name);
        } else if indent == 0 && text == "}" {
            ty = None;
        } else if let (Some(ty), 4) = (ty, indent) {
            if text == "}," {
                if let Some((name, d)) = variant.take() {
                    docs.variants.insert((ty.to_owned(), name), d);
                }
            } else {
                let name: String = text.chars().take_while(|c| c.is_alphanumeric()).collect();
                let d = StepDoc { meaning: clean(&doc), fields: Vec::new() };
                if text.ends_with('{') {
                    variant = Some((name, d));
                } else {
                    if let Some(inner) =
                        text.strip_prefix(&format!("{name}(")).and_then(|r| r.strip_suffix("),"))
                    {
                        docs.families.insert(name.clone(), inner.to_owned());
                    }
                    docs.variants.insert((ty.to_owned(), name), d);
                }
            }
        } else if let (Some((_, d)), 8, Some((field, _))) = (variant.as_mut(), indent, text.split_once(':')) {
            d.fields.push((field.to_owned(), clean(&doc)));
        }
        doc.clear();
    }
}

/// A doc comment as one line of Markdown: its lines joined, links reduced to their text
/// (`[`Recorder`](crate::trace::Recorder)` → `` `Recorder` ``).
fn clean(lines: &[&str]) -> String {
    let joined = lines.join(" ");
    let mut out = String::with_capacity(joined.len());
    let mut rest = joined.as_str();
    while let Some(open) = rest.find('[') {
        let Some(close) = rest[open..].find(']').map(|c| open + c) else { break };
        let label = &rest[open + 1..close];
        if !label.starts_with('`') {
            out.push_str(&rest[..=close]);
            rest = &rest[close + 1..];
            continue;
        }
        out.push_str(&rest[..open]);
        out.push_str(label);
        rest = &rest[close + 1..];
        if rest.starts_with('(') {
            rest = rest.find(')').map_or("", |end| &rest[end + 1..]);
        }
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_link_keeps_its_text_and_brackets_of_prose_stay() {
        assert_eq!(
            clean(&["A [`Recorder`](crate::trace::Recorder) with", "a cap."]),
            "A `Recorder` with a cap."
        );
        assert_eq!(clean(&["Always [`Undefined::Undefined`]: none"]), "Always `Undefined::Undefined`: none");
        assert_eq!(clean(&["in [0, 1], x"]), "in [0, 1], x");
    }

    #[test]
    fn a_step_and_its_fields_are_read_in_order() {
        let d = step_doc("Z", "DepthTest").expect("Z(DepthTest) has docs");
        assert!(d.meaning.starts_with("Steps 3–4"), "{}", d.meaning);
        let names: Vec<&str> = d.fields.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(names, ["x", "y", "polygon", "z", "stored", "verdict"]);
        assert!(d.fields[4].1.starts_with("The depth already stored at this pixel"), "{}", d.fields[4].1);
        assert_eq!(step_doc("Step", "Truncated").unwrap().fields[0].0, "after");
    }
}
