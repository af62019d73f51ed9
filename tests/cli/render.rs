//! `chiaro render`: the outputs of the interface section, and every kind of bad input (exit 2,
//! one line naming the polygon and the field, no file left behind).

use super::common::*;

const TRI: &str = "vertices: [(0.0, 0.0, 1.0), (0.0, 4.0, 1.0), (4.0, 0.0, 1.0)]";

fn scene(dir: &std::path::Path, text: &str) -> String {
    let path = dir.join("scene.ron");
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

/// Runs a render that must fail: exit 2, one error line containing `want`, no file written.
fn fails(name: &str, text: &str, want: &str) {
    let dir = scratch(name);
    let s = scene(&dir, text);
    let out = chiaro_in(&dir, &["render", &s, "--method", "zbuffer", "-o", "out.png", "--ids", "ids.json"]);
    assert_clean_failure(&out, want, &dir, &["scene.ron"]);
}

#[test]
fn each_validation_error_exits_2_naming_the_polygon_and_the_field() {
    let one = |p: &str| format!("(viewport: (width: 8, height: 8), polygons: [{p}])");
    fails(
        "few",
        &one("(id: \"A\", vertices: [(0.0, 0.0, 1.0), (4.0, 0.0, 1.0), (0.0, 0.0, 1.0)])"),
        "polygon \"A\": vertices: 2 distinct vertices",
    );
    fails(
        "collinear",
        &one("(id: \"B\", vertices: [(0.0, 0.0, 1.0), (1.0, 1.0, 1.0), (2.0, 2.0, 1.0)])"),
        "polygon \"B\": vertices: all collinear",
    );
    fails(
        "planar",
        &one("(id: \"C\", vertices: [(0.0, 0.0, 0.0), (4.0, 0.0, 0.0), (4.0, 4.0, 1.0), (0.0, 4.0, 0.0)])"),
        "polygon \"C\": vertices: not planar",
    );
    fails(
        "nan",
        &one("(id: \"D\", vertices: [(0.0, 0.0, 1.0), (4.0, NaN, 1.0), (0.0, 4.0, 1.0)])"),
        "polygon \"D\": vertices[1][1]: not a finite number",
    );
    fails(
        "inf",
        &one("(id: \"I\", vertices: [(0.0, 0.0, inf), (4.0, 0.0, 1.0), (0.0, 4.0, 1.0)])"),
        "polygon \"I\": vertices[0][2]: not a finite number",
    );
    fails(
        "nan-normal",
        &one(&format!("(id: \"J\", normals: [(0.0, 0.0, -1.0), (0.0, 0.0, -1.0), (NaN, 0.0, -1.0)], {TRI})")),
        "polygon \"J\": normals[2][0]: not a finite number",
    );
    fails(
        "dup",
        &one(&format!("(id: \"E\", {TRI}), (id: \"E\", {TRI})")),
        "polygon \"E\": id: used by an earlier polygon",
    );
    fails(
        "colour",
        &one(&format!("(id: \"F\", colour: (1.5, 0.0, 0.0), {TRI})")),
        "polygon \"F\": colour: 1.5",
    );
    fails(
        "normals",
        &one(&format!("(id: \"G\", normals: [(0.0, 0.0, -1.0)], {TRI})")),
        "polygon \"G\": normals: 1 given",
    );
    fails("nopolygons", "(viewport: (width: 8, height: 8), polygons: [])", "polygons: the scene has none");
}

#[test]
fn an_absurd_viewport_exits_2() {
    for (name, w, h, want) in [
        ("zero", 0, 8, "viewport.width: 0"),
        ("huge", 8, 16385, "viewport.height: 16385"),
        ("both", 100000, 100000, "viewport.width"),
    ] {
        fails(name, &format!("(viewport: (width: {w}, height: {h}), polygons: [(id: \"A\", {TRI})])"), want);
    }
}

#[test]
fn a_file_that_is_not_ron_reports_path_line_col() {
    let dir = scratch("notron");
    let s = scene(&dir, "(viewport: (width: 8, height: 8),\n  polygons: [ oops ]\n");
    let out = chiaro_in(&dir, &["render", &s, "--method", "zbuffer", "-o", "out.png"]);
    let err = stderr(&out);
    assert_eq!(code(&out), 2, "{err}");
    let after = err.split("scene.ron:").nth(1).expect("the path in the message");
    let mut parts = after.splitn(3, ':');
    assert_eq!(parts.next().unwrap(), "2", "line in {err:?}");
    assert!(parts.next().unwrap().parse::<usize>().is_ok(), "column in {err:?}");
    assert_eq!(err.matches("scene.ron:").count(), 1, "the message once, not wrapped twice: {err:?}");
    assert_eq!(files_in(&dir), ["scene.ron"]);
}

#[test]
fn a_missing_scene_or_output_folder_exits_2_and_leaves_nothing() {
    let dir = scratch("missing");
    let out = chiaro_in(&dir, &["render", "nope.ron", "--method", "zbuffer", "-o", "out.png"]);
    assert_eq!(code(&out), 2);
    assert!(stderr(&out).contains("nope.ron"));
    let s = scene(&dir, &format!("(viewport: (width: 8, height: 8), polygons: [(id: \"A\", {TRI})])"));
    let out = chiaro_in(&dir, &["render", &s, "--method", "zbuffer", "-o", "no/such/dir/out.png"]);
    assert_eq!(code(&out), 2);
    assert_eq!(files_in(&dir), ["scene.ron"]);
}

#[test]
fn an_unknown_method_is_a_usage_error() {
    let dir = scratch("methods");
    let s = scene(&dir, &format!("(viewport: (width: 8, height: 8), polygons: [(id: \"A\", {TRI})])"));
    let out = chiaro_in(&dir, &["render", &s, "--method", "nonsense", "-o", "out.png"]);
    assert_eq!(code(&out), 2);
    assert_eq!(files_in(&dir), ["scene.ron"]);
}

#[test]
fn the_worked_example_writes_the_image_ids_depth_and_stats() {
    let dir = scratch("worked");
    // The notes' grid (corpus/hidden/zbuffer/notes-worked-example.ron), with colours.
    let s = scene(
        &dir,
        "(viewport: (width: 3, height: 4), background: (0.0, 0.0, 1.0), polygons: [
            (id: \"A\", colour: (1.0, 0.0, 0.0), vertices: [(0.0, 0.0, 3.0), (0.0, 4.0, 3.0), (3.0, 4.0, 3.0), (3.0, 0.0, 3.0)]),
            (id: \"B\", colour: (0.0, 1.0, 0.0), vertices: [(0.0, 0.0, 3.5), (3.0, 0.0, 3.5), (3.0, 4.0, -0.5), (0.0, 4.0, -0.5)]),
        ])",
    );
    let out = chiaro_in(
        &dir,
        &[
            "render",
            &s,
            "--method",
            "zbuffer",
            "-o",
            "out.png",
            "--ids",
            "ids.json",
            "--depth-out",
            "depth.json",
            "--stats",
            "--repeat",
            "3",
            "--threads",
            "1",
        ],
    );
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let stats: serde_json::Value = serde_json::from_str(stdout(&out).trim()).expect("one JSON object");
    // Both polygons cover all 12 pixels: 24 depth tests; A replaces 12, B wins rows 1–3 (9);
    // all 12 pixels show a polygon.
    assert_eq!(stats["method"], "zbuffer");
    assert_eq!((stats["width"].as_u64(), stats["height"].as_u64()), (Some(3), Some(4)));
    assert_eq!(stats["polygons"], 2);
    assert_eq!((stats["culled"].as_u64(), stats["edge_on"].as_u64()), (Some(0), Some(0)));
    assert_eq!(stats["depth_tests"], 24);
    assert_eq!(stats["pixels_written"], 12);
    assert_eq!(stats["zbuffer"], serde_json::json!({"depth_tests": 24, "replacements": 21}));
    assert_eq!(stats["depth_buffer"], true);
    assert_eq!(stats["repeat"], 3);
    assert_eq!(stats["threads"], 1);
    for timing in ["load_seconds", "render_seconds", "encode_seconds"] {
        assert!(stats[timing].as_f64().unwrap() >= 0.0, "{timing}: {stats}");
    }

    let ids: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("ids.json")).unwrap()).unwrap();
    assert_eq!(ids["width"], 3);
    assert_eq!(ids["height"], 4);
    let want: Vec<&str> = [["A"; 3], ["B"; 3], ["B"; 3], ["B"; 3]].concat();
    assert_eq!(ids["ids"], serde_json::json!(want));

    let depth: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("depth.json")).unwrap()).unwrap();
    assert_eq!(depth["convention"], "NearIsSmall");
    assert_eq!(
        depth["depth"],
        serde_json::json!([3.0, 3.0, 3.0, 2.0, 2.0, 2.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0])
    );

    let png = image::open(dir.join("out.png")).unwrap().to_rgb8();
    assert_eq!((png.width(), png.height()), (3, 4));
    assert_eq!(png.get_pixel(1, 0).0, [255, 0, 0]);
    assert_eq!(png.get_pixel(1, 3).0, [0, 255, 0]);
    assert_eq!(files_in(&dir), ["depth.json", "ids.json", "out.png", "scene.ron"]);
}

#[test]
fn a_scene_of_back_faces_only_renders_the_background() {
    let dir = scratch("allback");
    // Clockwise on screen: N = (0, 0, 1), N·V = −1 with the default viewer.
    let s = scene(
        &dir,
        "(viewport: (width: 4, height: 4), background: (0.0, 0.5, 1.0), polygons: [
            (id: \"K\", vertices: [(0.0, 0.0, 1.0), (4.0, 0.0, 1.0), (0.0, 4.0, 1.0)]),
        ])",
    );
    let out = chiaro_in(
        &dir,
        &[
            "render",
            &s,
            "--method",
            "zbuffer",
            "--cull-back-faces",
            "-o",
            "out.png",
            "--ids",
            "ids.json",
            "--depth-out",
            "d.json",
            "--stats",
        ],
    );
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let stats: serde_json::Value = serde_json::from_str(stdout(&out).trim()).unwrap();
    assert_eq!((stats["culled"].as_u64(), stats["depth_tests"].as_u64()), (Some(1), Some(0)));
    let ids: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("ids.json")).unwrap()).unwrap();
    assert_eq!(ids["ids"], serde_json::json!(vec![serde_json::Value::Null; 16]));
    let depth: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("d.json")).unwrap()).unwrap();
    assert_eq!(depth["depth"], serde_json::json!(vec![serde_json::Value::Null; 16]));
    let png = image::open(dir.join("out.png")).unwrap().to_rgb8();
    assert!(png.pixels().all(|p| p.0 == [0, 128, 255]));
}

#[test]
fn halftone_3x3_turns_the_render_into_a_bilevel_image_three_times_larger() {
    let dir = scratch("render-halftone");
    // A 2×1 viewport: white (luma 255, level 9, all on) and a 0.8 grey (204, level 8, one pixel off).
    let s = scene(
        &dir,
        "(viewport: (width: 2, height: 1), background: (0.8, 0.8, 0.8), polygons: [
            (id: \"W\", colour: (1.0, 1.0, 1.0), vertices: [(0.0, 0.0, 1.0), (0.0, 1.0, 1.0), (1.0, 1.0, 1.0), (1.0, 0.0, 1.0)]),
        ])",
    );
    let out = chiaro_in(&dir, &["render", &s, "--method", "zbuffer", "--halftone", "3x3", "-o", "out.png"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let png = image::open(dir.join("out.png")).unwrap().to_luma8();
    assert_eq!(png.dimensions(), (6, 3));
    let rows = bilevel_rows(&dir.join("out.png"));
    // Level 8 of the 3×3 patterns is ["###", "###", "#.#"].
    assert_eq!(rows, ["######", "######", "####.#"]);
}

#[test]
fn halftone_3x3_same_size_keeps_the_render_size_one_cell_per_3x3_pixels() {
    let dir = scratch("render-halftone-same");
    // A 6×3 viewport: white on the left 3×3 (mean 255: level 9, all on), the 0.8 grey background
    // on the right 3×3 (mean 204: level 8, ["###", "###", "#.#"]).
    let s = scene(
        &dir,
        "(viewport: (width: 6, height: 3), background: (0.8, 0.8, 0.8), polygons: [
            (id: \"W\", colour: (1.0, 1.0, 1.0), vertices: [(0.0, 0.0, 1.0), (0.0, 3.0, 1.0), (3.0, 3.0, 1.0), (3.0, 0.0, 1.0)]),
        ])",
    );
    let args = ["render", &s, "--method", "zbuffer", "--halftone", "3x3", "--same-size", "-o", "out.png"];
    let out = chiaro_in(&dir, &args);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let png = image::open(dir.join("out.png")).unwrap().to_luma8();
    assert_eq!(png.dimensions(), (6, 3));
    let rows = bilevel_rows(&dir.join("out.png"));
    assert_eq!(rows, ["######", "######", "####.#"]);
}

#[test]
fn same_size_with_a_dither_method_or_without_halftone_is_exit_2_and_writes_nothing() {
    let dir = scratch("render-same-size-bad");
    let s = scene(&dir, &format!("(viewport: (width: 4, height: 4), polygons: [(id: \"A\", {TRI})])"));
    let args = ["render", &s, "--method", "zbuffer", "--halftone", "bayer4", "--same-size", "-o", "out.png"];
    let out = chiaro_in(&dir, &args);
    assert_clean_failure(&out, "--same-size: applies to the patterns 2x2 and 3x3 only", &dir, &["scene.ron"]);
    // Without --halftone: a usage error from the argument parser.
    let out = chiaro_in(&dir, &["render", &s, "--method", "zbuffer", "--same-size", "-o", "out.png"]);
    assert_eq!(code(&out), 2, "{}", stderr(&out));
    assert!(stderr(&out).contains("--halftone"), "{}", stderr(&out));
    assert_eq!(files_in(&dir), ["scene.ron"]);
}

#[test]
fn an_unknown_halftone_method_is_a_usage_error_and_writes_nothing() {
    let dir = scratch("render-halftone-bad");
    let s = scene(&dir, &format!("(viewport: (width: 4, height: 4), polygons: [(id: \"A\", {TRI})])"));
    let out = chiaro_in(&dir, &["render", &s, "--method", "zbuffer", "--halftone", "5x5", "-o", "out.png"]);
    assert_clean_failure(&out, "--halftone: unknown halftone method \"5x5\"", &dir, &["scene.ron"]);
}

/// The 8×8 scene: a front-facing square (counter-clockwise on the screen, y down) in
/// front of a larger back-facing one.
const FRONT_OVER_BACK: &str = "(viewport: (width: 8, height: 8), polygons: [
    (id: \"front\", colour: (1.0, 0.0, 0.0), vertices: [(2.0, 2.0, 1.0), (2.0, 6.0, 1.0), (6.0, 6.0, 1.0), (6.0, 2.0, 1.0)]),
    (id: \"back\", colour: (0.0, 1.0, 0.0), vertices: [(0.0, 0.0, 2.0), (8.0, 0.0, 2.0), (8.0, 8.0, 2.0), (0.0, 8.0, 2.0)]),
])";

#[test]
fn cull_back_faces_removes_the_back_face_for_every_method() {
    let dir = scratch("cull-every-method");
    let s = scene(&dir, FRONT_OVER_BACK);
    let square: Vec<serde_json::Value> = (0..64)
        .map(|i| {
            let (x, y) = (i % 8, i / 8);
            if (2..6).contains(&x) && (2..6).contains(&y) {
                serde_json::json!("front")
            } else {
                serde_json::Value::Null
            }
        })
        .collect();
    for method in ["zbuffer", "painter", "warnock", "auto"] {
        let args = [
            "render",
            &s,
            "--method",
            method,
            "--cull-back-faces",
            "-o",
            "out.png",
            "--ids",
            "ids.json",
            "--stats",
        ];
        let out = chiaro_in(&dir, &args);
        assert_eq!(code(&out), 0, "{method}: {}", stderr(&out));
        let stats: serde_json::Value = serde_json::from_str(stdout(&out).trim()).unwrap();
        assert_eq!(stats["culled"], 1, "{method}: {stats}");
        assert_eq!(stats["ran"]["back_face_removal"], true, "{method}");
        assert_eq!(stats["pixels_written"], 16, "{method}: the front square's 16 pixels alone");
        let ids: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("ids.json")).unwrap()).unwrap();
        assert_eq!(ids["ids"], serde_json::json!(square), "{method}: the front face and the background");
        // Without culling the back face shows around the front one.
        let out = chiaro_in(&dir, &["render", &s, "--method", method, "-o", "out.png", "--ids", "ids.json"]);
        assert_eq!(code(&out), 0, "{method}: {}", stderr(&out));
        let ids: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("ids.json")).unwrap()).unwrap();
        assert_eq!(ids["ids"][0], "back", "{method}");
    }
}

#[test]
fn stats_report_the_painters_and_warnocks_counts_by_name() {
    let dir = scratch("stats-by-name");
    let s = scene(&dir, FRONT_OVER_BACK);
    let stats = |method: &str| -> serde_json::Value {
        let out = chiaro_in(
            &dir,
            &["render", &s, "--method", method, "-o", "out.png", "--stats", "--threads", "2"],
        );
        assert_eq!(code(&out), 0, "{method}: {}", stderr(&out));
        serde_json::from_str(stdout(&out).trim()).unwrap()
    };
    let p = stats("painter");
    assert_eq!(p["threads"], 2);
    assert_eq!(p["depth_buffer"], false);
    assert_eq!(p["pixels_written"], 64, "every pixel shows a polygon");
    // The back square is farther (z = 2): listed second, sorted first; the tests are by letter.
    let tests = &p["painter"]["tests_run"];
    assert_eq!(
        tests.as_object().map(|o| o.keys().cloned().collect::<Vec<_>>()),
        Some(["a", "b", "c", "d", "e", "f"].map(String::from).to_vec())
    );
    assert_eq!(p["painter"]["painted"], 2);
    assert_eq!(p["painter"]["splits"], 0);
    let w = stats("warnock");
    assert_eq!(w["pixels_written"], 64);
    let decisions = w["warnock"]["decisions"].as_object().unwrap();
    assert_eq!(decisions.len(), 6);
    assert!(decisions.contains_key("surrounding_in_front"), "{w}");
    assert_eq!(w["warnock"]["areas_by_level"][0], 1, "the viewport, once");
    // Auto paints the back square then the front one over it (80 pixels painted); the pixels
    // written are the 64 that show a polygon, as for every method, and no depth test is made.
    let a = stats("auto");
    assert_eq!(a["chosen"], "painter", "{a}");
    assert_eq!(a["pixels_written"], 64, "{a}");
    assert_eq!(a["depth_tests"], 0, "{a}");
}

#[test]
fn culling_a_solid_with_a_face_wound_inside_out_warns_and_still_renders() {
    let dir = scratch("render-winding");
    // A tetrahedron, each face counter-clockwise seen from outside but "d" reversed: it runs
    // along its three edges the same way as the faces it meets there.
    let scene = "(viewport: (width: 8, height: 8), polygons: [
      (id: \"a\", vertices: [(0.0, 0.0, 0.0), (0.0, 4.0, 0.0), (4.0, 0.0, 0.0)]),
      (id: \"b\", vertices: [(0.0, 0.0, 0.0), (4.0, 0.0, 0.0), (0.0, 0.0, 4.0)]),
      (id: \"c\", vertices: [(0.0, 0.0, 0.0), (0.0, 0.0, 4.0), (0.0, 4.0, 0.0)]),
      (id: \"d\", vertices: [(0.0, 0.0, 4.0), (0.0, 4.0, 0.0), (4.0, 0.0, 0.0)]),
    ])";
    std::fs::write(dir.join("tetra.ron"), scene).unwrap();
    let out = chiaro_in(
        &dir,
        &["render", "tetra.ron", "--method", "zbuffer", "--cull-back-faces", "-o", "out.png"],
    );
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let err = stderr(&out);
    let warnings: Vec<&str> =
        err.lines().filter(|l| l.starts_with("chiaro: warning: tetra.ron: polygons")).collect();
    assert_eq!(warnings.len(), 3, "{err}");
    assert!(warnings.iter().all(|w| w.contains("and \"d\" both run along the edge")), "{err}");
    assert!(err.contains("(0, 0, 4) → (0, 4, 0)"), "{err}");
    // Without culling the winding does not matter: no warning.
    let out = chiaro_in(&dir, &["render", "tetra.ron", "--method", "zbuffer", "-o", "out.png"]);
    assert_eq!((code(&out), stderr(&out)), (0, String::new()));
}
