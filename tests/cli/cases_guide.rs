//! The case author's guide (docs/cases.md) is a test: its tutorial's case passes, its scene is
//! the template's (`chiaro new Painter`), its table names every case kind; `chiaro new` and
//! `chiaro show` behave as the guide says.

use super::common::*;

fn guide() -> String {
    std::fs::read_to_string(repo_root().join("docs/cases.md")).expect("docs/cases.md")
}

/// The RON blocks of the guide (```ron fences, possibly indented in a list).
fn ron_blocks(text: &str) -> Vec<String> {
    let mut blocks = Vec::new();
    let mut current: Option<(usize, Vec<String>)> = None;
    for line in text.lines() {
        let trimmed = line.trim_start();
        match &mut current {
            None if trimmed == "```ron" => current = Some((line.len() - trimmed.len(), Vec::new())),
            Some((_, lines)) if trimmed == "```" => {
                blocks.push(lines.join("\n"));
                current = None;
            }
            Some((indent, lines)) => lines.push(line.get(*indent..).unwrap_or("").to_owned()),
            None => {}
        }
    }
    blocks
}

#[test]
fn the_tutorials_case_passes_and_its_scene_is_the_templates() {
    let dir = scratch("guide-tutorial");
    let blocks = ron_blocks(&guide());
    assert_eq!(blocks.len(), 1, "the tutorial's one case");
    std::fs::write(dir.join("two-rectangles.ron"), &blocks[0]).unwrap();
    let out = chiaro_in(&dir, &["replay", "two-rectangles.ron"]);
    assert_eq!(code(&out), 0, "{}", stdout(&out));
    assert_eq!(stdout(&out), "ok    two-rectangles.ron\n1 passed, 0 failed\n");
    // The template has the same scene, and replaying it unfilled names every wrong pixel.
    let out = chiaro_in(&dir, &["new", "Painter"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let template = stdout(&out);
    for line in blocks[0].lines().filter(|l| l.contains("(id: ") || l.contains("viewport:")) {
        assert!(template.contains(line.trim()), "{line:?} is in the template:\n{template}");
    }
    assert!(template.contains("// hand calculation:"), "{template}");
    let out = chiaro_in(&dir, &["new", "Painter", "-o", "mine.ron"]);
    assert_eq!((code(&out), stdout(&out)), (0, "wrote mine.ron\n".to_string()));
    assert_eq!(std::fs::read_to_string(dir.join("mine.ron")).unwrap(), template);
    let out = chiaro_in(&dir, &["replay", "mine.ron"]);
    assert_eq!(code(&out), 1, "{}", stdout(&out));
    let wrong = stdout(&out).lines().filter(|l| l.contains("output at rows[")).count();
    assert_eq!(wrong, 20, "20 of the 24 pixels are A or B: {}", stdout(&out));
    // -o onto an existing file is refused.
    let out = chiaro_in(&dir, &["new", "Painter", "-o", "mine.ron"]);
    assert_eq!(code(&out), 2);
    assert!(stderr(&out).contains("mine.ron: exists already"), "{}", stderr(&out));
}

#[test]
fn the_guides_table_names_every_case_kind() {
    // The kinds, from the loader's own message for an unknown one.
    let dir = scratch("guide-kinds");
    std::fs::write(dir.join("x.ron"), "NoSuchKind(source: \"x\")").unwrap();
    let out = chiaro_in(&dir, &["replay", "x.ron"]);
    let text = stdout(&out);
    let listed = text.split("expected one of").nth(1).unwrap_or_else(|| panic!("{text}"));
    let kinds: Vec<&str> = listed.split('`').skip(1).step_by(2).collect();
    assert_eq!(kinds.len(), 25, "{listed}");
    let guide = guide();
    for kind in &kinds {
        assert!(guide.contains(&format!("| `{kind}` |")), "docs/cases.md has a row for {kind}");
    }
    assert_eq!(guide.matches("\n| `").count(), kinds.len(), "and no other");
}

#[test]
fn the_guides_reference_is_chiaro_schema() {
    let out = chiaro(&["schema"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let guide = guide();
    let (begin, end) = ("<!-- chiaro schema: begin -->\n", "<!-- chiaro schema: end -->");
    let start = guide.find(begin).expect("the guide marks the reference") + begin.len();
    let stop = guide.find(end).expect("and its end");
    assert!(
        guide[start..stop] == stdout(&out),
        "docs/cases.md's reference is not `chiaro schema`'s output: run scripts/update-case-reference"
    );
    // One kind: its fields, its output, and its steps in full.
    let out = chiaro(&["schema", "warnock"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.starts_with("### `Warnock`: Warnock's area subdivision\n"), "{text}");
    assert!(
        text.contains("\n- `scene`: a scene (`chiaro schema Scene`, \"A scene\" below); required."),
        "{text}"
    );
    assert!(text.contains("\nOutput: the picture, as the painter's: `(rows: [text, ..])`.\n"), "{text}");
    assert!(
        text.contains("- `Warnock(Classify(polygon: text, relation: Surrounding | Intersecting | Overlapping | Contained | Inside | Disjoint | Outside))`"),
        "{text}"
    );
    assert!(!text.contains("Painter("), "only Warnock's steps: {text}");
    let out = chiaro(&["schema", "Scene"]);
    assert!(
        stdout(&out).contains("- `depth`: NearIsSmall | NearIsLarge; default NearIsSmall."),
        "{}",
        stdout(&out)
    );
    let out = chiaro(&["schema", "Nonsense"]);
    assert_eq!(code(&out), 2);
    assert!(
        stderr(&out).starts_with(
            "chiaro: error: no case kind \"Nonsense\": the kinds are Illuminate, ColourConvert,"
        )
    );
}

#[test]
fn every_kind_has_a_template_with_every_field_that_loads_as_its_kind() {
    use chiaro::corpus::schema::{KINDS, POLYGON_FIELDS, SCENE_FIELDS};
    let dir = scratch("guide-templates");
    for kind in KINDS {
        let file = format!("{}.ron", kind.name);
        let out = chiaro_in(&dir, &["new", kind.name, "-o", &file]);
        assert_eq!(code(&out), 0, "{}", stderr(&out));
        let text = std::fs::read_to_string(dir.join(&file)).unwrap();
        // As written, its blanks hold placeholders of the right shape: it loads as its kind.
        let case = chiaro::corpus::parse_case(&text, std::path::Path::new(&file))
            .unwrap_or_else(|e| panic!("the {} template: {e}", kind.name));
        assert_eq!(case.algorithm(), kind.name);
        assert!(text.contains("// hand calculation:\n//   "), "{}: a hand calculation block", kind.name);
        // Every field is in it, written or commented out with its default.
        let scene = case.scene().is_some();
        let fields = kind.fields.iter().chain(if scene {
            SCENE_FIELDS.iter().chain(POLYGON_FIELDS)
        } else {
            [].iter().chain(&[])
        });
        for field in fields {
            assert!(text.contains(&format!("{}: ", field.name)), "{}: the field {}", kind.name, field.name);
        }
        // It runs (its input is not refused), and the placeholders are not the answer.
        let out = chiaro_in(&dir, &["replay", &file]);
        assert_eq!(code(&out), 1, "{}: {}", kind.name, stdout(&out));
        assert!(
            stdout(&out).starts_with(&format!("FAIL  {file}  (hand calculation: ...)\n")),
            "{}",
            stdout(&out)
        );
    }
    let out = chiaro_in(&dir, &["new", "Nonsense"]);
    assert_eq!(code(&out), 2);
    let kinds: Vec<&str> = KINDS.iter().map(|k| k.name).collect();
    assert_eq!(
        stderr(&out).trim(),
        format!("chiaro: error: no template for \"Nonsense\": the kinds are {}", kinds.join(", "))
    );
}

#[test]
fn show_prints_a_draft_in_the_expect_syntax() {
    let case = repo_root().join("corpus/hidden/painter/swap.ron");
    let out = chiaro(&["show", case.to_str().unwrap()]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.starts_with("// DRAFT computed by chiaro from "), "{text}");
    assert!(text.contains("not a hand calculation"), "{text}");
    // The swap case's hand-written picture and first and last steps are in the draft.
    assert!(
        text.contains("  output: (\n    rows: [\"AAAAAAAA\", \"BBBBBBBB\", \"BBBBBBBB\", \"AAAAAAAA\"],"),
        "{text}"
    );
    assert!(text.contains("    Painter(Sorted(order: [\"B\", \"A\"])),"), "{text}");
    assert!(text.trim_end().ends_with("Painter(Paint(polygon: \"B\")),\n  ]),\n),"), "{text}");
}

#[test]
fn show_lists_the_defaults_the_case_relies_on() {
    let dir = scratch("guide-show-defaults");
    let case = "ZBuffer(
  source: \"hand calculation: x\",
  scene: (
    viewport: (width: 2, height: 2),
    depth: NearIsLarge,
    lights: [Ambient(intensity: 1.0)],
    polygons: [
      (id: \"A\", vertices: [(0.0, 0.0, 1.0), (2.0, 0.0, 1.0), (0.0, 2.0, 1.0)]),
      (id: \"B\", vertices: [(0.0, 0.0, 2.0), (2.0, 0.0, 2.0), (0.0, 2.0, 2.0)], material: (kd: 0.5, ks: 0.1)),
    ],
  ),
  expect: (output: (ids: [], depth: [])),
)";
    std::fs::write(dir.join("lit.ron"), case).unwrap();
    let out = chiaro_in(&dir, &["show", "lit.ron"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let text = stdout(&out);
    let listed: Vec<&str> = text
        .lines()
        .skip_while(|l| !l.starts_with("// Defaults used"))
        .skip(1)
        .take_while(|l| l.starts_with("//   "))
        .collect();
    assert_eq!(
        listed,
        [
            "//   cull_back_faces: false",
            "//   scene.viewer: (0, 0, 1), from the near side under NearIsLarge",
            "//   scene.polygons[..].normals of \"A\", \"B\": the plane's normal",
            "//   scene.polygons[..].material of \"A\": kd = 1, ks = 0, n = 1, ka = kd",
            "//   scene.polygons[..].material.ka of \"B\": kd, as in the notes' I = kd·Ia",
            "//   scene.polygons[..].material.n of \"B\": 1",
        ],
        "{text}"
    );
    // An unlit scene uses no normal or material; an Illuminate case's own material is listed.
    let unlit = case
        .replace("    lights: [Ambient(intensity: 1.0)],\n", "    viewer: (0.0, 0.0, 1.0),\n")
        .replace("  source:", "  cull_back_faces: true,\n  source:");
    std::fs::write(dir.join("unlit.ron"), &unlit).unwrap();
    let out = chiaro_in(&dir, &["show", "unlit.ron"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert!(!stdout(&out).contains("// Defaults used"), "{}", stdout(&out));
    std::fs::write(
        dir.join("lamp.ron"),
        "Illuminate(source: \"x\", lights: [Ambient(intensity: 0.2)], points: [(position: (0.0, 0.0, 0.0), normal: (0.0, 0.0, -1.0))], expect: (output: []))",
    )
    .unwrap();
    let out = chiaro_in(&dir, &["show", "lamp.ron"]);
    let text = stdout(&out);
    assert!(
        text.contains("//   viewer: (0, 0, -1)\n//   overflow: Clamp\n//   material: kd = 1, ks = 0, n = 1, ka = kd\n//   colour: (1, 1, 1), white\nexpect: ("),
        "{text}"
    );
}

#[test]
fn show_schema_and_new_into_a_closed_pipe_end_quietly() {
    // `chiaro schema | head`: the reader has gone before the first write; that is no error.
    let case = repo_root().join("corpus/hidden/painter/swap.ron");
    for args in [vec!["schema"], vec!["show", case.to_str().unwrap()], vec!["new", "Painter"]] {
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_chiaro"))
            .args(&args)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        assert_eq!((code(&out), stderr(&out)), (0, String::new()), "{args:?}");
    }
}
