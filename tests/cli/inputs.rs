//! Hostile and edge inputs (issue 16's inputs, validation and messages): each is answered
//! right or refused with exit 2 and one line naming the file, the line:col where there is one,
//! and the field — within bounded time, leaving nothing behind.

use std::path::Path;

use super::common::*;

const TRI: &str = "vertices: [(0.0, 0.0, 1.0), (0.0, 4.0, 1.0), (4.0, 0.0, 1.0)]";

fn write(dir: &Path, name: &str, text: &str) -> String {
    std::fs::write(dir.join(name), text).unwrap();
    name.to_owned()
}

/// A scene of one triangle, with `extra` fields before its polygons.
fn scene_with(extra: &str) -> String {
    format!("(viewport: (width: 8, height: 8), {extra} polygons: [(id: \"A\", {TRI})])")
}

/// `chiaro render` of `text` must fail cleanly naming `want` (and write nothing).
fn render_fails(name: &str, text: &str, args: &[&str], want: &str) -> String {
    let dir = scratch(name);
    let s = write(&dir, "scene.ron", text);
    let mut all = vec!["render", s.as_str(), "--method", "zbuffer", "-o", "out.png"];
    all.extend_from_slice(args);
    let out = chiaro_in(&dir, &all);
    assert_clean_failure(&out, want, &dir, &["scene.ron"]);
    stderr(&out)
}

// 1: a distributed light's samples are bounded.
#[test]
fn a_distributed_light_with_too_many_samples_is_refused_shaded_or_not() {
    let light = "lights: [Distributed(emitter: Disc(centre: (8.0, 8.0, -10.0), normal: (0.0, 0.0, 1.0), radius: 2.0, samples: (4294967295, 4294967295)), intensity: 1.0)],";
    for args in [&["--shading", "phong"][..], &[][..]] {
        let err = render_fails("samples", &scene_with(light), args, "lights[0].emitter.samples");
        assert!(err.contains("over the limit of 4096"), "{err}");
        // The line and column of the field's value.
        assert!(err.contains("scene.ron:1:144: lights[0].emitter.samples"), "{err}");
    }
    let many = "lights: [Distributed(emitter: Rectangle(corner: (0.0, 0.0, -5.0), u: (1.0, 0.0, 0.0), v: (0.0, 1.0, 0.0), samples: (64, 64)), intensity: 1.0)],";
    let five: String = (0..5)
        .map(|_| many.trim_start_matches("lights: [").trim_end_matches("],"))
        .collect::<Vec<_>>()
        .join(", ");
    render_fails(
        "light-points",
        &scene_with(&format!("lights: [{five}],")),
        &[],
        "lights: 20480 point sources in all",
    );
}

// 2: animate --fps is checked before it is used.
#[test]
fn animate_refuses_a_frame_rate_out_of_range() {
    for fps in ["1e-20", "0", "-1", "inf", "NaN", "1e6"] {
        let dir = scratch("fps");
        let anim = repo_root().join("animations/four-methods.ron");
        let out = chiaro_in(
            &dir,
            &["animate", anim.to_str().unwrap(), "--fps", fps, "--frames", "2", "-o", "x.gif"],
        );
        assert_clean_failure(&out, "--fps", &dir, &[]);
    }
}

// 7: replay never loops on symbolic links, and replays a case reached twice once.
#[cfg(unix)]
#[test]
fn replay_follows_symbolic_links_once() {
    let dir = scratch("links");
    let d = dir.join("d");
    std::fs::create_dir(&d).unwrap();
    std::fs::copy(repo_root().join("corpus/hidden/zbuffer/notes-worked-example.ron"), d.join("case.ron"))
        .unwrap();
    std::os::unix::fs::symlink(".", d.join("a")).unwrap();
    std::os::unix::fs::symlink(".", d.join("b")).unwrap();
    std::os::unix::fs::symlink("case.ron", d.join("again.ron")).unwrap();
    let out = chiaro_in(&dir, &["replay", "d", "d/case.ron"]);
    assert_eq!(code(&out), 0, "{}{}", stdout(&out), stderr(&out));
    assert!(stdout(&out).ends_with("1 passed, 0 failed\n"), "{}", stdout(&out));
}

// 10: only regular files are read, and only up to the size limit.
#[cfg(unix)]
#[test]
fn inputs_that_are_not_regular_files_or_too_large_are_refused_before_reading() {
    let dir = scratch("not-files");
    let fifo = dir.join("pipe.ron");
    assert!(std::process::Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    let big = std::fs::File::create(dir.join("big.ron")).unwrap();
    big.set_len(65 << 20).unwrap(); // sparse: nothing is written
    drop(big);
    let cases: [(&[&str], &str); 8] = [
        (
            &["render", "/dev/zero", "--method", "zbuffer", "-o", "o.png"],
            "/dev/zero: cannot read: a character device, not a regular file",
        ),
        (
            &["render", "pipe.ron", "--method", "zbuffer", "-o", "o.png"],
            "pipe.ron: cannot read: a FIFO (named pipe), not a regular file",
        ),
        (&["render", ".", "--method", "zbuffer", "-o", "o.png"], "cannot read: a folder, not a regular file"),
        (
            &["render", "big.ron", "--method", "zbuffer", "-o", "o.png"],
            "big.ron: the file is 68157440 bytes, over the limit of 67108864 bytes",
        ),
        (&["trace", "/dev/zero"], "/dev/zero: cannot read: a character device"),
        (&["animate", "pipe.ron", "-o", "x.gif"], "pipe.ron: cannot read: a FIFO"),
        (
            &["halftone", "/dev/zero", "--method", "bayer2", "-o", "o.png"],
            "/dev/zero: cannot read: a character device",
        ),
        (&["draw", "big.ron", "-o", "o.png"], "over the limit of 67108864 bytes"),
    ];
    for (args, want) in cases {
        let out = chiaro_in(&dir, args);
        assert_clean_failure(&out, want, &dir, &["big.ron", "pipe.ron"]);
    }
    // replay names the real problem (it is not "Not a directory").
    let out = chiaro_in(&dir, &["replay", "/dev/zero"]);
    assert_eq!(code(&out), 2);
    assert!(
        stdout(&out).contains("/dev/zero: cannot read: a character device, not a regular file"),
        "{}",
        stdout(&out)
    );
}

// 11: halftone --compare --repeat is bounded like render --repeat (a usage error).
#[test]
fn halftone_compare_repeat_is_bounded() {
    for repeat in ["1000000", "0"] {
        let out = chiaro(&["halftone", "--compare", "--repeat", repeat]);
        assert_eq!(code(&out), 2, "{}", stderr(&out));
        assert!(stderr(&out).contains("1..=10000") && stdout(&out).is_empty(), "{}", stderr(&out));
    }
}

// 16: a scene is valid or not whatever the flags.
#[test]
fn lights_are_validated_without_shading() {
    for (light, want) in [
        ("Ambient(intensity: -1.0)", "lights[0].intensity: is negative (-1): it must be >= 0"),
        ("Directional(to_light: (0.0, 0.0, 0.0), intensity: 1.0)", "lights[0].to_light: is the zero vector"),
        (
            "Warn(position: (0.0, 0.0, -5.0), direction: (0.0, 0.0, 1.0), exponent: 2.0, intensity: 1.0, cone: -3.0)",
            "lights[0].cone: is negative",
        ),
        (
            "Warn(position: (0.0, 0.0, -5.0), direction: (0.0, 0.0, 1.0), exponent: 2.0, intensity: 1.0, flaps: (x: (4.0, 1.0)))",
            "lights[0].flaps.x: is empty: min 4 > max 1",
        ),
        (
            "Distributed(emitter: Disc(centre: (0.0, 0.0, -5.0), normal: (0.0, 0.0, 1.0), radius: -2.0, samples: (2, 2)), intensity: 1.0)",
            "lights[0].emitter.radius: is negative (-2)",
        ),
        (
            "Distributed(emitter: Disc(centre: (0.0, 0.0, -5.0), normal: (0.0, 0.0, 1.0), radius: 2.0, samples: (0, 4)), intensity: 1.0)",
            "lights[0].emitter.samples: must be at least 1",
        ),
    ] {
        render_fails("lights", &scene_with(&format!("lights: [{light}],")), &[], want);
    }
    // animate loads the same scene the same way.
    let dir = scratch("anim-light");
    let text =
        format!("(scene: {}, objects: [], duration: 1.0)", scene_with("lights: [Ambient(intensity: -1.0)],"));
    let a = write(&dir, "a.ron", &text);
    let out = chiaro_in(&dir, &["animate", &a, "--frames", "1", "-o", "x.gif"]);
    assert_clean_failure(&out, "a.ron:1:71: scene: lights[0].intensity: is negative", &dir, &["a.ron"]);
}

// 18: the CIE conversions answer right at the ends of f64's range, or refuse.
#[test]
fn cie_conversions_scale_before_summing_and_refuse_what_is_not_finite() {
    let out = chiaro(&["colour", "xyz-to-xy", "1e308", "1e308", "1e308"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert_eq!(stdout(&out), "0.3333333333333333 0.3333333333333333 1e308\n");
    let out = chiaro(&["colour", "xyz-to-xy", "1e308", "1e308", "1e308", "--json"]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    assert_eq!(v["x"], 1.0 / 3.0);
    assert_bad_input(&["colour", "xy-to-xyz", "0.3", "5e-324", "1"], "X = x/y * Y is too large");
    assert_bad_input(&["colour", "xy-to-xyz", "0.3", "5e-324", "1", "--json"], "X = x/y * Y is too large");
    // Y = 1e308 at y = 0.5: Y / y overflows, x/y · Y = 6e307 does not.
    let out = chiaro(&["colour", "xy-to-xyz", "0.3", "0.5", "1e308"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let xyz: Vec<f64> = stdout(&out).split_whitespace().map(|v| v.parse().unwrap()).collect();
    // X = x/y · Y = 0.6e308, Z = (1 − x − y)/y · Y = 0.4e308.
    assert!(
        (xyz[0] / 0.6e308 - 1.0).abs() < 1e-12 && xyz[1] == 1e308 && (xyz[2] / 0.4e308 - 1.0).abs() < 1e-12,
        "{xyz:?}"
    );
}

// 24: each message once.
#[test]
fn a_parse_error_is_printed_once() {
    let err =
        render_fails("once", "(viewport: (width: 8, height: 8), polygons: [ oops ])", &[], "scene.ron:1:");
    assert_eq!(err.matches("scene.ron").count(), 1, "{err}");
}

// 25: overflow is named as what it is.
#[test]
fn overflow_and_cancelling_areas_are_not_called_collinear_or_zero() {
    let one = |vertices: &str| {
        format!("(viewport: (width: 16, height: 16), polygons: [(id: \"A\", vertices: [{vertices}])])")
    };
    let err = render_fails(
        "bowtie",
        &one("(1.0, 1.0, 5.0), (14.0, 14.0, 5.0), (14.0, 1.0, 5.0), (1.0, 14.0, 5.0)"),
        &[],
        "polygon \"A\": vertices:",
    );
    assert!(
        !err.contains("collinear") && err.contains("self-intersecting"),
        "a bow-tie is not collinear: {err}"
    );
    render_fails(
        "huge",
        &one("(1e77, 0.0, 5.0), (0.0, 1e77, 5.0), (1e77, 1e77, 5.0)"),
        &[],
        "scene.ron:1:70: polygon \"A\": vertices[0][0]: 1e77 is beyond the coordinate limit of ±1e50",
    );
    // Past the rasteriser's range on a polygon that reaches the screen: it would be moved.
    render_fails(
        "off-range",
        &one("(0.0, 0.0, 5.0), (1e10, 3e9, 5.0), (0.0, 16.0, 5.0)"),
        &[],
        "scene.ron:1:87: polygon \"A\": vertices[1][0]: 10000000000 is beyond the screen's limit of \
         ±4294967296 pixels",
    );
    // The same through a camera whose near plane is a nanometre from the eye.
    let camera = "camera: (eye: (0.0, 0.0, 10.0), look_at: (0.0, 0.0, 0.0), \
                  projection: Perspective(fov_y: 60.0, near: 1e-9, far: 100.0)),";
    let text = format!(
        "(viewport: (width: 8, height: 8), {camera} polygons: [(id: \"A\", \
         vertices: [(-5.0, -5.0, 0.0), (5.0, -5.0, 0.0), (0.0, 5.0, 20.0)])])"
    );
    // Hand calculation: the near plane cuts the edge from (5, -5, 0) to (0, 5, 20) at x = 2.5,
    // 1e-9 in front of the eye; 2.5 / 1e-9 × (4 / tan 30°) + 4 = 1.732e10 pixels.
    render_fails(
        "off-range-camera",
        &text,
        &[],
        "polygon \"A\": vertices[2][0], as the camera projects it: 173205",
    );
    // A tiny viewer is a direction, not zero.
    let dir = scratch("tiny-viewer");
    let s = write(&dir, "scene.ron", &scene_with("viewer: (0.0, 0.0, -1e-320),"));
    let out = chiaro_in(&dir, &["render", &s, "--method", "zbuffer", "--cull-back-faces", "-o", "out.png"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let camera = "camera: (eye: (1e308, 0.0, 0.0), look_at: (-1e308, 0.0, 0.0), projection: Orthographic(height: 8.0)),";
    render_fails("far-eye", &scene_with(camera), &[], "camera.eye[0]: 1e308 is beyond the coordinate limit");
}

#[test]
fn a_motion_that_diverges_is_named() {
    let dir = scratch("diverge");
    let text = format!(
        "(scene: {}, objects: [(name: \"ball\", polygons: [\"A\"], motion: Physical(mass: 1.0, forces: [Gravity(g: (0.0, 1e300, 0.0))], integrator: Rk4, step: 0.01))], duration: 1.0)",
        scene_with("")
    );
    let a = write(&dir, "a.ron", &text);
    let out = chiaro_in(&dir, &["animate", &a, "--frames", "4", "--fps", "4", "-o", "x.gif"]);
    assert_clean_failure(&out, "objects[0] (\"ball\"): motion: the pose is", &dir, &["a.ron"]);
    assert!(stderr(&out).contains("the motion diverges"), "{}", stderr(&out));
}

// 26: messages in the file's words, with line:col, numbers short.
#[test]
fn messages_name_the_field_and_its_position_in_the_files_words() {
    // A validation error: the line and column of the field.
    let text = "(\n  viewport: (width: 8, height: 8),\n  polygons: [\n    (id: \"A\", colour: (1e308, 0.0, 0.0), vertices: [(0.0, 0.0, 1.0), (0.0, 4.0, 1.0), (4.0, 0.0, 1.0)]),\n  ],\n)";
    render_fails("short", text, &[], "scene.ron:4:23: polygon \"A\": colour: 1e308 is outside [0, 1]");
    // An integer field written with a point.
    render_fails(
        "integer",
        &format!("(viewport: (width: 16.0, height: 8), polygons: [(id: \"A\", {TRI})])"),
        &[],
        "scene.ron:1:22: width: expected a whole number (an integer)",
    );
    // What an intensity may be, not serde's "untagged enum".
    let err = render_fails(
        "intensity",
        &scene_with("lights: [Ambient(intensity: \"x\")],"),
        &[],
        "expected a number (white light) or an (r, g, b) triple",
    );
    assert!(!err.contains("untagged") && !err.contains("Intensity"), "{err}");
    // A number where a field name goes, not a raw identifier hint.
    let err = render_fails(
        "raw",
        &format!("(viewport: (width: 8, height: 8), polygons: [(id: \"A\", {TRI}, 16: 3)])"),
        &[],
        "`16` is not a name",
    );
    assert!(!err.contains("r#"), "{err}");
    // Nesting too deep where a number goes: one line, without the parser's options (the
    // message for nesting past ron's limit itself is tested in ron_io).
    let deep = format!(
        "(viewport: (width: 8, height: 8), lights: [Ambient(intensity: {}{})], polygons: [])",
        "[".repeat(300),
        "]".repeat(300)
    );
    let err = render_fails("deep", &deep, &[], "scene.ron:1:64: expected float");
    assert!(!err.contains("serde_stacker") && !err.contains("recursion_limit"), "{err}");
    // Unknown and missing fields without the Rust types' names.
    let err = render_fails("unknown", &scene_with("colr: 1,"), &[], "unknown field `colr`");
    assert!(!err.contains("SceneSpec"), "{err}");
    let err = render_fails("missing", "(viewport: (width: 8, height: 8))", &[], "missing field `polygons`");
    assert!(!err.contains("SceneSpec"), "{err}");
}

#[test]
fn a_byte_order_mark_is_accepted() {
    let dir = scratch("bom");
    let s = write(&dir, "scene.ron", &format!("\u{feff}{}", scene_with("")));
    let out = chiaro_in(&dir, &["render", &s, "--method", "zbuffer", "-o", "out.png"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
}

#[test]
fn a_damaged_png_is_one_readable_line() {
    let dir = scratch("png");
    // A PNG signature and header chunk, then garbage where the image data goes.
    let mut bytes =
        b"\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\0\0\x04\0\0\0\x04\x08\0\0\0\0\x8c\x41\x8a\x0d".to_vec();
    bytes.extend_from_slice(b"\0\0\0\x05IDATgarbage");
    std::fs::write(dir.join("in.png"), bytes).unwrap();
    let out = chiaro_in(&dir, &["halftone", "in.png", "--method", "bayer2", "-o", "out.png"]);
    assert_clean_failure(&out, "in.png: not an image chiaro can read (PNG or GIF)", &dir, &["in.png"]);
    let err = stderr(&out);
    assert!(!err.contains('{') && !err.contains("::"), "no Rust structures: {err}");
}

// Issue 17: the default viewer follows the depth convention.
#[test]
fn the_default_viewer_follows_near_is_large() {
    let dir = scratch("near-is-large");
    let s = write(
        &dir,
        "scene.ron",
        "(viewport: (width: 4, height: 4), depth: NearIsLarge, polygons: [
            (id: \"near\", vertices: [(0.0, 0.0, 4.0), (4.0, 0.0, 4.0), (4.0, 4.0, 4.0), (0.0, 4.0, 4.0)]),
            (id: \"far\", vertices: [(0.0, 0.0, 0.0), (0.0, 4.0, 0.0), (4.0, 4.0, 0.0), (4.0, 0.0, 0.0)]),
        ])",
    );
    for method in ["zbuffer", "painter", "warnock", "auto"] {
        let out = chiaro_in(
            &dir,
            &["render", &s, "--method", method, "--cull-back-faces", "-o", "o.png", "--ids", "ids.json"],
        );
        assert_eq!(code(&out), 0, "{}", stderr(&out));
        let ids: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("ids.json")).unwrap()).unwrap();
        assert_eq!(ids["ids"], serde_json::json!(vec!["near"; 16]), "{method}");
    }
}
