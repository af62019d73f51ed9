//! The defaults a case relies on: the fields it leaves out whose default changes what is
//! computed (`chiaro show` lists them, so a missing `material`, ka = kd = 1, is not a surprise).

use super::{Field, MATERIAL_FIELDS, POLYGON_FIELDS, SCENE_FIELDS, kind};
use crate::corpus::Case;
use crate::number::Short;
use crate::ron_io::locate;

/// One line per default in force: `path: default`, for the fields of `case` that its `text`
/// does not write. A polygon's defaults count only where the scene is lit.
pub fn defaults_used(case: &Case, text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let Some(k) = kind(case.algorithm()) else { return out };
    absent(text, "", k.fields, &mut out);
    if case.algorithm() == "Illuminate" && locate(text, "material").is_some() {
        absent(text, "material.", MATERIAL_FIELDS, &mut out);
    }
    let Some(spec) = case.scene() else { return out };
    for f in SCENE_FIELDS.iter().filter(|f| f.physics) {
        if locate(text, &format!("scene.{}", f.name)).is_none() {
            let default = match f.name {
                "viewer" => {
                    let v = spec.viewer();
                    format!(
                        "({}, {}, {}), from the near side under {:?}",
                        Short(v.x),
                        Short(v.y),
                        Short(v.z),
                        spec.depth
                    )
                }
                _ => f.default.unwrap_or_default().to_owned(),
            };
            out.push(format!("scene.{}: {default}", f.name));
        }
    }
    if spec.lights.is_empty() {
        return out; // unlit: a polygon's own colour, no normal or material used
    }
    // Per polygon: a field left out, and inside a material written, a coefficient left out.
    let material = |i: usize| locate(text, &format!("scene.polygons[{i}].material")).is_some();
    let polygon_fields = POLYGON_FIELDS.iter().map(|f| (f, "", None));
    let material_fields = MATERIAL_FIELDS.iter().map(|f| (f, "material.", Some(material)));
    for (f, within, only) in polygon_fields.chain(material_fields).filter(|(f, ..)| f.physics) {
        let ids: Vec<&str> = spec
            .polygons
            .iter()
            .enumerate()
            .filter(|(i, _)| only.is_none_or(|written| written(*i)))
            .filter(|(i, _)| locate(text, &format!("scene.polygons[{i}].{within}{}", f.name)).is_none())
            .map(|(_, p)| p.id.as_str())
            .collect();
        if !ids.is_empty() {
            let shown: Vec<String> = ids.iter().take(8).map(|id| format!("{id:?}")).collect();
            let more = if ids.len() > 8 { format!(" and {} more", ids.len() - 8) } else { String::new() };
            let default = f.default.unwrap_or_default();
            out.push(format!(
                "scene.polygons[..].{within}{} of {}{more}: {default}",
                f.name,
                shown.join(", ")
            ));
        }
    }
    out
}

/// The fields with a physics default that `text` does not write under `prefix`.
fn absent(text: &str, prefix: &str, fields: &[Field], out: &mut Vec<String>) {
    for f in fields.iter().filter(|f| f.physics) {
        if let Some(default) = f.default
            && locate(text, &format!("{prefix}{}", f.name)).is_none()
        {
            out.push(format!("{prefix}{}: {default}", f.name));
        }
    }
}
