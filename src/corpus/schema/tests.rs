//! The table against the types: every kind, every field, in the types' order; the steps each
//! kind names are the ones its corpus cases emit.

use std::collections::BTreeSet;

use super::probe::{Shape, shape_of};
use super::step_docs::step_doc;
use super::*;
use crate::corpus::{Case, discover, load_case};
use crate::scene::SceneSpec;
use crate::trace::Step;

fn names(fields: &[Field]) -> Vec<&'static str> {
    fields.iter().map(|f| f.name).collect()
}

#[test]
fn the_table_has_every_kind_and_every_field_of_each_in_order() {
    let Shape::Enum(variants) = shape_of::<Case>(&[]) else { panic!("a case is an enum") };
    assert_eq!(KINDS.iter().map(|k| k.name).collect::<Vec<_>>(), variants);
    for k in KINDS {
        assert_eq!(shape_of::<Case>(&[k.name]), Shape::Struct(&names(k.fields).leak()[..]), "{}", k.name);
    }
    assert_eq!(shape_of::<SceneSpec>(&[]), Shape::Struct(names(SCENE_FIELDS).leak()));
    assert_eq!(
        shape_of::<SceneSpec>(&["polygons"]),
        Shape::List(Box::new(Shape::Struct(names(POLYGON_FIELDS).leak())))
    );
    assert_eq!(
        shape_of::<SceneSpec>(&["polygons", "material"]),
        Shape::Optional(Box::new(Shape::Struct(names(MATERIAL_FIELDS).leak())))
    );
}

#[test]
fn the_steps_of_each_kind_are_the_families_its_cases_emit() {
    let Shape::Enum(families) = shape_of::<Step>(&[]) else { panic!("a step is an enum") };
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus");
    let mut emitted: std::collections::BTreeMap<&str, BTreeSet<String>> = Default::default();
    for path in discover(&root).unwrap() {
        let case = load_case(&path).unwrap();
        let Ok(steps) = case.trace() else { continue };
        let kind = kind(case.algorithm()).unwrap();
        emitted.entry(kind.name).or_default();
        for step in steps {
            let family = format!("{step:?}").split('(').next().unwrap().to_owned();
            emitted.entry(kind.name).or_default().insert(family);
        }
    }
    for k in KINDS {
        for f in k.steps {
            assert!(families.contains(f), "{}: no step family {f}", k.name);
        }
    }
    // Exactly the families its cases emit: none left out, none that no case shows.
    let listed: std::collections::BTreeMap<&str, BTreeSet<String>> =
        KINDS.iter().map(|k| (k.name, k.steps.iter().map(|s| s.to_string()).collect())).collect();
    let emitted: std::collections::BTreeMap<&str, BTreeSet<String>> =
        KINDS.iter().map(|k| (k.name, emitted.get(k.name).cloned().unwrap_or_default())).collect();
    assert_eq!(listed, emitted);
}

#[test]
fn the_reference_names_no_missing_path() {
    let text = reference();
    assert!(!text.contains("? ("), "{text}");
    for k in KINDS {
        assert!(text.contains(&format!("### `{}`:", k.name)), "{}", k.name);
    }
}

#[test]
fn every_step_and_every_field_has_its_meaning_from_the_doc_comments() {
    let Shape::Enum(families) = shape_of::<Step>(&[]) else { panic!("a step is an enum") };
    for family in families.iter().copied() {
        let steps: Vec<(&str, &str)> = match shape_of::<Step>(&[family]) {
            Shape::Enum(steps) => steps.iter().map(|s| (family, *s)).collect(),
            _ => vec![("Step", family)],
        };
        for (family, step) in steps {
            let doc = step_doc(family, step).unwrap_or_else(|| {
                panic!("{family}({step}): no doc comment read (is its file in step_docs.rs FILES?)")
            });
            assert!(!doc.meaning.is_empty(), "{family}({step}): no meaning");
            let path: Vec<&str> = if family == "Step" { vec![step] } else { vec![family, step] };
            let fields = match shape_of::<Step>(&path) {
                Shape::Struct(fields) => fields.to_vec(),
                _ => Vec::new(),
            };
            let read: Vec<&str> = doc.fields.iter().map(|(f, _)| f.as_str()).collect();
            assert_eq!(read, fields, "{family}({step}): the fields read from its doc comments");
            for (field, meaning) in &doc.fields {
                assert!(!meaning.is_empty(), "{family}({step}).{field}: no meaning");
            }
        }
    }
}
