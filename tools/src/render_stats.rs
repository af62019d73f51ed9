//! The `--stats` JSON of `chiaro render`: a format the command owns (the README documents every
//! field), built field by field from the library's typed answer — never a library struct or a
//! `Debug` form serialised, so a change inside the library cannot change it silently.

use std::io::Write;

use anyhow::Result;
use chiaro::hidden::auto::Analysis;
use chiaro::hidden::painter::PainterStats;
use chiaro::hidden::warnock::WarnockStats;
use chiaro::render::{Answer, Report};
use chiaro::scene::Scene;
use chiaro::shade;
use chiaro::trace::{AutoMethod, AutoReason, ShadingReason};
use serde_json::{Value, json};

use crate::render::{Method, PreparedShading};

/// The most polygons whose `--shading auto` choice `--stats` lists one by one.
const LISTED: usize = 100;

/// The timings and settings `--stats` reports beside the counts.
#[derive(Debug, Clone, Copy)]
pub struct Times {
    /// Renders timed.
    pub repeat: u32,
    /// The threads the render could use.
    pub threads: usize,
    /// Reading and validating the scene file.
    pub load_seconds: f64,
    /// The median render: from the loaded scene to the finished buffers.
    pub render_seconds: f64,
    /// Encoding the PNG (halftoning first, when asked).
    pub encode_seconds: f64,
    /// `--method auto`'s analysis.
    pub analysis_seconds: f64,
}

/// The `--stats` object.
pub fn stats(
    scene: &Scene,
    method: Method,
    cull_back_faces: bool,
    answer: &Answer,
    analysis: Option<&Analysis>,
    shading: Option<&PreparedShading>,
    times: &Times,
) -> Value {
    let c = answer.counts;
    let chosen = analysis.map(|a| a.method);
    let depth_buffer = match chosen {
        Some(m) => m == AutoMethod::ZBuffer,
        None => method == Method::Zbuffer,
    };
    let (depth_tests, splits) = match &answer.report {
        Report::ZBuffer { depth_tests, .. } | Report::Auto { depth_tests, .. } => (*depth_tests, 0),
        Report::Painter(p) => (0, p.splits),
        Report::Warnock(_) => (0, 0),
    };
    let lit = shading.is_some_and(|p| !p.shading.lights.is_empty());
    let mut stats = json!({
        "method": method.name(),
        "width": answer.width,
        "height": answer.height,
        "polygons": c.polygons,
        "culled": c.culled,
        "edge_on": c.edge_on,
        "pixels_written": c.visible,
        "depth_tests": depth_tests,
        "depth_buffer": depth_buffer,
        "ran": {
            "analysis": analysis.is_some(),
            "back_face_removal": cull_back_faces,
            "depth_buffer": depth_buffer,
            "depth_sort": method == Method::Painter || chosen == Some(AutoMethod::Painter),
            "depth_sort_tests": method == Method::Painter,
            "splitting": splits > 0,
            "subdivision": method == Method::Warnock,
            "lighting": lit,
            "vertex_normals_averaged": lit
                && shading.is_some_and(|p| p.shading.method != shade::Method::Flat)
                && scene.polygons.iter().any(|p| p.normals.is_none()),
        },
        "repeat": times.repeat,
        "threads": times.threads,
        "load_seconds": times.load_seconds,
        "render_seconds": times.render_seconds,
        "encode_seconds": times.encode_seconds,
    });
    match &answer.report {
        Report::ZBuffer { depth_tests, replacements } => {
            stats["zbuffer"] = json!({ "depth_tests": depth_tests, "replacements": replacements });
        }
        Report::Painter(p) => stats["painter"] = painter(p),
        Report::Warnock(w) => stats["warnock"] = warnock(w),
        Report::Auto { .. } => {}
    }
    if let Some(a) = analysis {
        stats["chosen"] = json!(match a.method {
            AutoMethod::BackFaces => "back_faces",
            AutoMethod::Painter => "painter",
            AutoMethod::ZBuffer => "zbuffer",
        });
        stats["reason"] = auto_reason(&a.reason);
        stats["analysis_seconds"] = json!(times.analysis_seconds);
    }
    if let Some(p) = shading {
        stats["shading"] = shading_stats(scene, p);
    }
    stats
}

/// Prints the object as one line on stdout; a reader that closed it (`| head`) is no error.
pub fn print(stats: &Value) -> Result<()> {
    match writeln!(std::io::stdout().lock(), "{stats}") {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(e.into()),
        _ => Ok(()),
    }
}

/// The letters of the painter's tests, in order.
const TESTS: [&str; 6] = ["a", "b", "c", "d", "e", "f"];

/// Counts by test letter.
fn by_letter(counts: &[usize; 6]) -> Value {
    Value::Object(TESTS.iter().zip(counts).map(|(l, &n)| ((*l).to_owned(), json!(n))).collect())
}

/// `painter`: the depth sort's counts, its tests by letter.
fn painter(p: &PainterStats) -> Value {
    json!({
        "tests_run": by_letter(&p.tests_run),
        "tests_passed": by_letter(&p.tests_passed),
        "reversed_run": p.reversed_run,
        "swaps": p.swaps,
        "splits": p.splits,
        "slivers_dropped": p.slivers_dropped,
        "unresolved": p.unresolved,
        "split_bound_reached": p.split_bound_reached,
        "painted": p.painted,
    })
}

/// `warnock`: the areas at each level, the decisions by name, the classifications.
fn warnock(w: &WarnockStats) -> Value {
    const DECISIONS: [&str; 6] = [
        "all_disjoint",
        "one_inside",
        "one_surrounding",
        "surrounding_in_front",
        "subdivide",
        "pixel_centre",
    ];
    let decisions = DECISIONS.iter().zip(&w.decisions).map(|(d, &n)| ((*d).to_owned(), json!(n))).collect();
    json!({
        "areas_by_level": w.areas_by_level,
        "decisions": Value::Object(decisions),
        "classifications": w.classifications,
    })
}

/// Why auto chose: `{"kind": ..., and the kind's fields}`.
fn auto_reason(r: &AutoReason) -> Value {
    match *r {
        AutoReason::BackFacesDrawn => json!({ "kind": "back_faces_drawn" }),
        AutoReason::OpenEdge { from, to } => json!({ "kind": "open_edge", "from": from, "to": to }),
        AutoReason::InconsistentEdge { from, to } => {
            json!({ "kind": "inconsistent_edge", "from": from, "to": to })
        }
        AutoReason::NotConvex { polygon, vertex, distance } => {
            json!({ "kind": "not_convex", "polygon": polygon, "vertex": vertex, "distance": distance })
        }
        AutoReason::ClosedConvex { edges } => json!({ "kind": "closed_convex", "edges": edges }),
        AutoReason::DepthOverlap { first, second } => {
            json!({ "kind": "depth_overlap", "first": first, "second": second })
        }
        AutoReason::DepthSeparated { pairs } => json!({ "kind": "depth_separated", "pairs": pairs }),
    }
}

/// Why `--shading auto` chose a polygon's method: `{"kind": ..., and the kind's fields}`.
fn shading_reason(r: &ShadingReason) -> Value {
    match *r {
        ShadingReason::NoPixels => json!({ "kind": "no_pixels" }),
        ShadingReason::Unlit => json!({ "kind": "unlit" }),
        ShadingReason::VertexColours => json!({ "kind": "vertex_colours" }),
        ShadingReason::NotDirectional { light } => json!({ "kind": "not_directional", "light": light }),
        ShadingReason::Specular { ks } => json!({ "kind": "specular", "ks": ks }),
        ShadingReason::CurvedNormal { vertex, degrees } => {
            json!({ "kind": "curved_normal", "vertex": vertex, "degrees": degrees })
        }
        ShadingReason::Exact => json!({ "kind": "exact" }),
        ShadingReason::Within { max_error, pixels } => {
            json!({ "kind": "within", "max_error": max_error, "pixels": pixels })
        }
        ShadingReason::Beyond { x, y, error } => json!({ "kind": "beyond", "x": x, "y": y, "error": error }),
    }
}

/// `shading`: the method (and, for auto, the count of each method chosen, the tolerance, the
/// analysis time and the first [`LISTED`] polygons' choices and reasons).
fn shading_stats(scene: &Scene, p: &PreparedShading) -> Value {
    let lit = !p.shading.lights.is_empty();
    let Some(choices) = &p.choices else {
        return json!({ "method": p.shading.method.name(), "lit": lit });
    };
    let count = |m: shade::Method| choices.iter().filter(|c| c.method == m).count();
    let listed: Vec<Value> = choices
        .iter()
        .zip(&scene.polygons)
        .take(LISTED)
        .map(|(c, poly)| json!({ "polygon": poly.id, "method": c.method.name(), "reason": shading_reason(&c.reason) }))
        .collect();
    json!({
        "method": "auto",
        "lit": lit,
        "tolerance": p.tolerance,
        "flat": count(shade::Method::Flat),
        "gouraud": count(shade::Method::Gouraud),
        "phong": count(shade::Method::Phong),
        "analysis_seconds": p.seconds,
        "polygons": listed,
    })
}
