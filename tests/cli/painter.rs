//! `chiaro render --method painter|warnock`: the same outputs as the z-buffer's, and bad input
//! refused with one line, exit 2 and no file written.

use super::common::*;

const TRI: &str = "vertices: [(0.0, 0.0, 1.0), (0.0, 4.0, 1.0), (4.0, 0.0, 1.0)]";

fn scene(dir: &std::path::Path, text: &str) -> String {
    let path = dir.join("scene.ron");
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

#[test]
fn painter_and_warnock_write_the_z_buffers_ids_and_their_stats() {
    let dir = scratch("painter-ids");
    // Two triangles through each other (the painter must split, Warnock subdivide to pixels),
    // over a far square, under a near triangle: the methods can only agree by being right.
    let s = scene(
        &dir,
        "(viewport: (width: 12, height: 12), polygons: [
          (id: \"far\", vertices: [(0.0, 0.0, 20.0), (12.0, 0.0, 20.0), (12.0, 12.0, 20.0), (0.0, 12.0, 20.0)]),
          (id: \"a\", vertices: [(0.0, 0.0, 1.0), (12.0, 0.0, 1.0), (6.0, 12.0, 9.0)]),
          (id: \"b\", vertices: [(0.0, 12.0, 1.0), (6.0, 0.0, 9.0), (12.0, 12.0, 1.0)]),
          (id: \"near\", vertices: [(4.0, 4.0, 0.5), (8.0, 4.0, 0.5), (6.0, 8.0, 0.5)]),
        ])",
    );
    let mut ids = Vec::new();
    for m in ["zbuffer", "painter", "warnock"] {
        let out =
            chiaro_in(&dir, &["render", &s, "--method", m, "-o", "out.png", "--ids", "ids.json", "--stats"]);
        assert_eq!(code(&out), 0, "{}", stderr(&out));
        assert!(stdout(&out).contains(&format!("\"method\":\"{m}\"")), "{}", stdout(&out));
        ids.push(std::fs::read_to_string(dir.join("ids.json")).unwrap());
    }
    assert_eq!(ids[0], ids[1]);
    assert_eq!(ids[0], ids[2]);
    let z: serde_json::Value = serde_json::from_str(&ids[0]).unwrap();
    for id in ["far", "a", "b", "near"] {
        assert!(z["ids"].as_array().unwrap().iter().any(|v| v == id), "{id} shows somewhere: {z}");
    }
}

#[test]
fn bad_input_is_one_line_exit_2_and_no_file() {
    let dir = scratch("painter-bad");
    // A collinear polygon: the scene error names the polygon and the field.
    let s = scene(
        &dir,
        "(viewport: (width: 4, height: 4), polygons: [(id: \"B\", vertices: [(0.0, 0.0, 1.0), (1.0, 1.0, 1.0), (2.0, 2.0, 1.0)])])",
    );
    for m in ["painter", "warnock"] {
        let out = chiaro_in(&dir, &["render", &s, "--method", m, "-o", "out.png"]);
        assert_eq!(code(&out), 2);
        assert!(stderr(&out).contains("polygon \"B\": vertices"), "{}", stderr(&out));
        assert_eq!(stderr(&out).trim().lines().count(), 1);
    }
    // Shading works with both now: a bad material is bad input for them as for the z-buffer.
    let s = scene(
        &dir,
        &format!("(viewport: (width: 4, height: 4), polygons: [(id: \"A\", {TRI}, material: (kd: -1.0))])"),
    );
    let want = "material.kd";
    for m in ["painter", "warnock"] {
        let out = chiaro_in(&dir, &["render", &s, "--method", m, "--shading", "flat", "-o", "out.png"]);
        assert_eq!(code(&out), 2);
        assert!(stderr(&out).contains(want), "{}", stderr(&out));
    }
    let out = chiaro_in(&dir, &["render", "nope.ron", "--method", "warnock", "-o", "out.png"]);
    assert_eq!(code(&out), 2);
    assert_eq!(files_in(&dir), ["scene.ron"]);
}
