//! `chiaro render --method auto` and `--shading auto --tolerance E`, and `--shading` with the
//! painter's and Warnock's methods: what was chosen and why in `--stats`, what ran, the same
//! ids and colours as the z-buffer, and the bad tolerances (exit 2, one line, nothing written).

use super::common::*;

const LIGHTS: &str =
    "lights: [Ambient(intensity: 0.2), Directional(to_light: (0.3, -0.2, -1.0), intensity: 0.8)]";

/// A far square and a near triangle with curved normals and a highlight (their depths are
/// separated: auto paints them in order).
fn layers(lights: &str) -> String {
    format!(
        "(viewport: (width: 16, height: 12), {lights}, polygons: [
          (id: \"far\", colour: (1.0, 0.0, 0.0), vertices: [(0.0, 0.0, 5.0), (16.0, 0.0, 5.0), (16.0, 12.0, 5.0), (0.0, 12.0, 5.0)]),
          (id: \"near\", colour: (0.0, 1.0, 0.0), vertices: [(2.0, 2.0, 1.0), (2.0, 10.0, 1.0), (12.0, 6.0, 1.0)],
           normals: [(0.0, 0.0, -1.0), (0.6, 0.0, -1.0), (0.0, 0.6, -1.0)], material: (kd: 0.7, ks: 0.5, n: 20.0)),
        ])"
    )
}

/// Two triangles that pass through each other (no depth order).
const CROSSING: &str = "(viewport: (width: 12, height: 12), polygons: [
    (id: \"a\", vertices: [(0.0, 0.0, 1.0), (12.0, 0.0, 1.0), (6.0, 12.0, 9.0)]),
    (id: \"b\", vertices: [(0.0, 12.0, 1.0), (6.0, 0.0, 9.0), (12.0, 12.0, 1.0)]),
])";

/// An axis-aligned cube about (8, 8, 10) of half-size 4, faces counter-clockwise seen from
/// outside (outward normals by the right-hand rule).
fn cube() -> String {
    let faces = [
        [[1, -1, -1], [1, 1, -1], [1, 1, 1], [1, -1, 1]],
        [[-1, -1, -1], [-1, -1, 1], [-1, 1, 1], [-1, 1, -1]],
        [[-1, 1, -1], [-1, 1, 1], [1, 1, 1], [1, 1, -1]],
        [[-1, -1, -1], [1, -1, -1], [1, -1, 1], [-1, -1, 1]],
        [[-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]],
        [[-1, -1, -1], [-1, 1, -1], [1, 1, -1], [1, -1, -1]],
    ];
    let polygons: Vec<String> = faces
        .iter()
        .enumerate()
        .map(|(i, f)| {
            let v: Vec<String> = f
                .iter()
                .map(|p| format!("({:.1}, {:.1}, {:.1})", 8 + 4 * p[0], 8 + 4 * p[1], 10 + 4 * p[2]))
                .collect();
            format!("(id: \"f{i}\", vertices: [{}])", v.join(", "))
        })
        .collect();
    format!("(viewport: (width: 16, height: 16), polygons: [{}])", polygons.join(", "))
}

/// Renders `scene` with `args` in `dir`: the stats, the PNG and the ids.
fn render(
    dir: &std::path::Path,
    scene: &str,
    args: &[&str],
) -> (serde_json::Value, image::RgbImage, serde_json::Value) {
    std::fs::write(dir.join("scene.ron"), scene).unwrap();
    let mut all = vec!["render", "scene.ron", "-o", "out.png", "--ids", "ids.json", "--stats"];
    all.extend_from_slice(args);
    let out = chiaro_in(dir, &all);
    assert_eq!(code(&out), 0, "{args:?}: {}", stderr(&out));
    let stats = serde_json::from_str(stdout(&out).trim()).expect("one JSON object");
    let png = image::open(dir.join("out.png")).unwrap().to_rgb8();
    let ids = serde_json::from_str(&std::fs::read_to_string(dir.join("ids.json")).unwrap()).unwrap();
    (stats, png, ids)
}

#[test]
fn auto_paints_separated_layers_in_order_without_a_depth_buffer() {
    let dir = scratch("auto-layers");
    let scene = layers("lights: []");
    let (z, zpng, zids) = render(&dir, &scene, &["--method", "zbuffer"]);
    let (a, apng, aids) = render(&dir, &scene, &["--method", "auto", "--depth-out", "depth.json"]);
    assert_eq!(a["method"], "auto");
    assert_eq!(a["chosen"], "painter");
    assert_eq!(a["reason"], serde_json::json!({"kind": "depth_separated", "pairs": 1}));
    assert_eq!(a["depth_buffer"], false);
    assert_eq!(z["depth_buffer"], true);
    assert_eq!(a["depth_tests"], 0, "no depth test ran");
    assert!(a["analysis_seconds"].is_f64(), "the analysis is timed: {a}");
    assert_eq!(a["ran"]["analysis"], true);
    assert_eq!(a["ran"]["depth_sort"], true);
    assert_eq!(a["ran"]["depth_sort_tests"], false, "no tests (a)-(f)");
    assert_eq!(a["ran"]["splitting"], false);
    assert_eq!(a["ran"]["lighting"], false);
    assert_eq!(aids, zids);
    assert_eq!(apng, zpng);
    // The depth output, without a buffer: the visible polygon's plane (far 5, near 1).
    let depth: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("depth.json")).unwrap()).unwrap();
    assert_eq!(depth["depth"][0], 5.0);
    assert_eq!(depth["depth"][4 * 16 + 4], 1.0);
}

#[test]
fn auto_takes_back_faces_alone_for_a_culled_cube_and_the_z_buffer_for_crossing_polygons() {
    let dir = scratch("auto-cube");
    let (a, apng, aids) = render(&dir, &cube(), &["--method", "auto", "--cull-back-faces"]);
    assert_eq!(a["chosen"], "back_faces");
    assert_eq!(a["reason"], serde_json::json!({"kind": "closed_convex", "edges": 12}));
    assert_eq!(a["depth_buffer"], false);
    assert_eq!(a["culled"], 5, "the front face alone is drawn (the sides are edge-on)");
    let (_, zpng, zids) = render(&dir, &cube(), &["--method", "zbuffer", "--cull-back-faces"]);
    assert_eq!((aids, apng), (zids, zpng));
    // Shaded, back faces alone paints the z-buffer's colours too.
    let lit = cube().replacen("polygons:", &format!("{LIGHTS}, polygons:"), 1);
    let (a, apng, _) = render(&dir, &lit, &["--method", "auto", "--cull-back-faces", "--shading", "phong"]);
    assert_eq!(a["chosen"], "back_faces");
    let (_, zpng, _) =
        render(&dir, &lit, &["--method", "zbuffer", "--cull-back-faces", "--shading", "phong"]);
    assert_eq!(apng, zpng);
    assert!(apng.pixels().any(|p| p.0 != [0, 0, 0] && p.0 != [255, 255, 255]), "lit, not the own colour");
    // Without culling the back faces take part: not back faces alone, but the back face
    // (z = 14) lies wholly behind the front one (z = 6; the sides are edge-on): painted in order.
    let (a, ..) = render(&dir, &cube(), &["--method", "auto"]);
    assert_eq!(a["chosen"], "painter");
    assert_eq!(a["reason"], serde_json::json!({"kind": "depth_separated", "pairs": 1}));

    let (a, _, aids) = render(&dir, CROSSING, &["--method", "auto"]);
    assert_eq!(a["chosen"], "zbuffer");
    assert_eq!(a["reason"], serde_json::json!({"kind": "depth_overlap", "first": 0, "second": 1}));
    assert_eq!(a["depth_buffer"], true);
    assert_eq!(a["ran"]["depth_buffer"], true);
    let (_, _, zids) = render(&dir, CROSSING, &["--method", "zbuffer"]);
    assert_eq!(aids, zids);
}

#[test]
fn shading_with_the_painter_warnock_and_auto_gives_the_z_buffers_colours() {
    let dir = scratch("auto-shading");
    let scene = layers(LIGHTS);
    for shading in ["flat", "gouraud", "phong"] {
        let (z, zpng, zids) = render(&dir, &scene, &["--method", "zbuffer", "--shading", shading]);
        assert_eq!(z["shading"]["method"], shading);
        assert_eq!(z["ran"]["lighting"], true);
        // "far" gives no normals: averaged for Gouraud and Phong, not needed for flat.
        assert_eq!(z["ran"]["vertex_normals_averaged"], shading != "flat");
        for method in ["painter", "warnock", "auto"] {
            let (s, png, ids) = render(&dir, &scene, &["--method", method, "--shading", shading]);
            assert_eq!(ids, zids, "{method} {shading}");
            assert_eq!(png, zpng, "{method} {shading}: the same colours");
            assert_eq!(s["shading"]["method"], shading);
        }
    }
}

#[test]
fn shading_auto_chooses_per_polygon_within_the_tolerance_of_phong() {
    let dir = scratch("auto-tolerance");
    let scene = layers(LIGHTS);
    let (_, phong, _) = render(&dir, &scene, &["--method", "zbuffer", "--shading", "phong"]);
    for (tolerance, near) in [("0.001", "phong"), ("1", "gouraud")] {
        let (s, png, _) =
            render(&dir, &scene, &["--method", "auto", "--shading", "auto", "--tolerance", tolerance]);
        let sh = &s["shading"];
        assert_eq!(sh["method"], "auto");
        assert_eq!(sh["tolerance"], tolerance.parse::<f64>().unwrap());
        // The far square: planar, one colour, a directional light, no specular: flat is exact.
        assert_eq!(
            sh["polygons"][0],
            serde_json::json!({"polygon": "far", "method": "flat", "reason": {"kind": "exact"}})
        );
        assert_eq!(sh["polygons"][1]["method"], near, "{tolerance}: {sh}");
        let kind = if near == "phong" { "beyond" } else { "within" };
        assert_eq!(sh["polygons"][1]["reason"]["kind"], kind, "{sh}");
        assert_eq!(
            (sh["flat"].as_u64(), sh["gouraud"].as_u64().unwrap() + sh["phong"].as_u64().unwrap()),
            (Some(1), 1)
        );
        assert!(sh["analysis_seconds"].is_f64(), "the analysis is timed: {sh}");
        // Within the largest difference auto measured (no more than the tolerance), plus the
        // 8-bit rounding; where it chose Phong, Phong's image itself (the flat square is exact).
        let e: f64 = tolerance.parse().unwrap();
        let measured = sh["polygons"][1]["reason"]["max_error"].as_f64().unwrap_or(0.0);
        assert!(measured <= e, "{sh}");
        let e = measured;
        let worst = png
            .pixels()
            .zip(phong.pixels())
            .flat_map(|(a, b)| (0..3).map(move |k| a.0[k].abs_diff(b.0[k])))
            .max();
        assert!(f64::from(worst.unwrap()) <= (255.0 * e).ceil() + 1.0, "{tolerance}: {worst:?}");
    }
    // The default tolerance is one 8-bit level.
    let (s, ..) = render(&dir, &scene, &["--method", "zbuffer", "--shading", "auto"]);
    assert_eq!(s["shading"]["tolerance"], 1.0 / 255.0);
}

#[test]
fn an_unlit_scene_runs_no_lighting_pass() {
    let dir = scratch("auto-unlit");
    let scene = layers("lights: []");
    let (_, own, _) = render(&dir, &scene, &["--method", "zbuffer"]);
    for args in [["--shading", "phong"], ["--shading", "auto"]] {
        let (s, png, _) = render(&dir, &scene, &[&["--method", "auto"][..], &args[..]].concat());
        assert_eq!(s["ran"]["lighting"], false);
        assert_eq!(s["ran"]["vertex_normals_averaged"], false);
        assert_eq!(s["shading"]["lit"], false);
        assert_eq!(png, own, "one colour per polygon: the own colours");
    }
    let (s, ..) = render(&dir, &scene, &["--method", "auto", "--shading", "auto"]);
    assert_eq!(s["shading"]["polygons"][1]["reason"], serde_json::json!({"kind": "unlit"}));
}

#[test]
fn a_bad_tolerance_exits_2_naming_it_and_writes_nothing() {
    for (name, args) in [
        ("negative", &["--shading", "auto", "--tolerance", "-0.1"][..]),
        ("nan", &["--shading", "auto", "--tolerance", "NaN"]),
        ("inf", &["--shading", "auto", "--tolerance", "inf"]),
        ("not-auto", &["--shading", "phong", "--tolerance", "0.1"]),
        ("unshaded", &["--tolerance", "0.1"]),
    ] {
        let dir = scratch(&format!("tolerance-{name}"));
        std::fs::write(dir.join("scene.ron"), layers(LIGHTS)).unwrap();
        let mut all = vec!["render", "scene.ron", "--method", "auto", "-o", "out.png", "--ids", "ids.json"];
        all.extend_from_slice(args);
        let out = chiaro_in(&dir, &all);
        assert_clean_failure(&out, "--tolerance", &dir, &["scene.ron"]);
    }
}
