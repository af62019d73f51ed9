//! The label test: every figure `chiaro figures` and `chiaro draw` can make keeps its text on
//! the canvas, no label over another and none across a line, for the built-in figures, every
//! corpus case that has a figure, and random cases from the same generators as the property
//! tests (polygons on the quarter-pixel grid, triangles and parallelograms; random unit
//! normals), drawn from a new random seed each run.

use std::path::Path;

use chiaro::corpus::{Case, discover, load_case, parse_case};
use proptest::prelude::*;

use crate::draw::Canvas;
use crate::figs::{builtin, draw_case};

/// The number of random cases per family: `PROPTEST_CASES` when set, else a few (a figure
/// takes a while to draw in debug).
fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

/// What is wrong with the text of figure `c`: a label off the canvas, over another or across a
/// line; one line each, named `what`.
fn problems(what: &str, c: &Canvas) -> Vec<String> {
    c.label_problems().into_iter().chain(c.line_problems()).map(|p| format!("{what}: {p}")).collect()
}

#[test]
fn no_built_in_figure_has_a_label_off_the_canvas_over_another_or_across_a_line() {
    let mut all = Vec::new();
    for f in builtin() {
        all.extend(problems(f.file, &f.render()));
    }
    assert!(all.is_empty(), "{}", all.join("\n"));
}

#[test]
fn a_label_across_a_line_is_found() {
    let mut c = Canvas::new(200, 100);
    c.line((100.0, 0.0), (100.0, 100.0), crate::draw::palette::INK, 3.0);
    let style = crate::draw::text::Style::new(20.0, crate::draw::palette::INK);
    c.label_boxed("across", 100.0, 50.0, crate::draw::Align::Centre, style);
    c.label_boxed("beside", 20.0, 50.0, crate::draw::Align::Left, style);
    let found = c.line_problems();
    assert_eq!(found.len(), 1, "{found:?}");
    assert!(found[0].starts_with("\"across\""), "{found:?}");
}

/// Draws `case` whole and at a few of its steps; the problems found.
fn drawn_problems(what: &str, case: &Case) -> Vec<String> {
    let mut all = Vec::new();
    let Ok(full) = draw_case(case, None) else { return all };
    all.extend(problems(what, &full));
    let n = case.trace().map(|s| s.len()).unwrap_or(0);
    for step in [0, n / 3, n / 2, (2 * n) / 3].into_iter().filter(|s| *s < n) {
        if let Ok(c) = draw_case(case, Some(step)) {
            all.extend(problems(&format!("{what} --step {step}"), &c));
        }
    }
    all
}

#[test]
fn no_corpus_figure_has_a_label_off_the_canvas_over_another_or_across_a_line() {
    let root = crate::replay::corpus_root();
    let mut all = Vec::new();
    let mut drawn = 0;
    for path in discover(&root).expect("the corpus") {
        let case = load_case(&path).expect("a corpus case loads");
        let name = path.strip_prefix(&root).unwrap_or(&path).display().to_string();
        if draw_case(&case, None).is_ok() {
            drawn += 1;
            all.extend(drawn_problems(&name, &case));
        }
    }
    assert!(drawn > 40, "only {drawn} corpus figures drawn");
    assert!(all.is_empty(), "{}", all.join("\n"));
}

/// A coordinate on the quarter-pixel grid.
fn q(lo: i32, hi: i32) -> impl Strategy<Value = f64> {
    (lo * 4..=hi * 4).prop_map(|v| f64::from(v) / 4.0)
}

fn point(w: i32, h: i32) -> impl Strategy<Value = (f64, f64, f64)> {
    (q(-2, w + 2), q(-2, h + 2), q(0, 8))
}

/// A triangle or a parallelogram, as the painter's property test makes them.
fn polygon(w: i32, h: i32) -> impl Strategy<Value = Vec<(f64, f64, f64)>> {
    prop_oneof![
        (point(w, h), point(w, h), point(w, h)).prop_map(|(a, b, c)| vec![a, b, c]),
        (point(w, h), (q(-6, 6), q(-6, 6), q(-4, 4)), (q(-6, 6), q(-6, 6), q(-4, 4))).prop_map(
            |(a, u, v)| {
                let p = |s: f64, t: f64| {
                    (a.0 + s * u.0 + t * v.0, a.1 + s * u.1 + t * v.1, a.2 + s * u.2 + t * v.2)
                };
                vec![p(0.0, 0.0), p(1.0, 0.0), p(1.0, 1.0), p(0.0, 1.0)]
            }
        ),
    ]
}

/// A scene of 1 to 4 such polygons in a `w` × `h` viewport, as RON.
fn scene() -> impl Strategy<Value = String> {
    (2i32..=12, 2i32..=10).prop_flat_map(|(w, h)| {
        prop::collection::vec(polygon(w, h), 1..=4).prop_map(move |polys| {
            let polygons: Vec<String> = polys
                .iter()
                .enumerate()
                .map(|(k, vs)| {
                    let vs: Vec<String> =
                        vs.iter().map(|(x, y, z)| format!("({x:?}, {y:?}, {z:?})")).collect();
                    format!("(id: \"{}\", vertices: [{}])", char::from(b'A' + k as u8), vs.join(", "))
                })
                .collect();
            format!("(viewport: (width: {w}, height: {h}), polygons: [{}])", polygons.join(", "))
        })
    })
}

fn unit() -> impl Strategy<Value = String> {
    (q(-1, 1), q(-1, 1), q(-1, 1))
        .prop_filter("a non-zero vector", |(x, y, z)| x * x + y * y + z * z > 0.01)
        .prop_map(|(x, y, z)| format!("({x:?}, {y:?}, {z:?})"))
}

/// Parses a generated case (a scene the library refuses is skipped: refusing is its answer).
fn generated(text: &str) -> Option<Case> {
    parse_case(text, Path::new("generated case")).ok()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(6), ..ProptestConfig::default() })]

    #[test]
    fn no_hidden_surface_figure_of_a_random_scene_has_a_label_off_the_canvas_over_another_or_across_a_line(
        scene in scene(), family in 0usize..4
    ) {
        let kind = ["Painter", "Warnock", "ZBuffer", "BackFace"][family];
        let text = format!("{kind}(source: \"a random scene\", scene: {scene}, expect: ())");
        if let Some(case) = generated(&text) {
            let all = drawn_problems(&text, &case);
            prop_assert!(all.is_empty(), "{}", all.join("\n"));
        }
    }

    #[test]
    fn no_shading_figure_of_random_normals_has_a_label_off_the_canvas_over_another_or_across_a_line(
        normals in prop::collection::vec(unit(), 1..=5),
        (y1, y2) in (q(0, 12), q(0, 12)),
        rows in prop::collection::btree_set(0i64..12, 1..=4),
    ) {
        let rows: Vec<String> = rows.iter().map(|r| r.to_string()).collect();
        for text in [
            format!("VertexNormal(source: \"random normals\", normals: [{}], expect: ())", normals.join(", ")),
            format!(
                "PhongEdge(source: \"random normals\", n1: {}, y1: {y1:?}, n2: {}, y2: {y2:?}, rows: [{}], expect: ())",
                normals[0],
                normals[normals.len() - 1],
                rows.join(", ")
            ),
        ] {
            if let Some(case) = generated(&text) {
                let all = drawn_problems(&text, &case);
                prop_assert!(all.is_empty(), "{}", all.join("\n"));
            }
        }
    }
}
