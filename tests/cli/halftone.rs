//! `chiaro halftone`: the methods end to end, and each bad input (exit 2, one line, no file).

use std::path::Path;

use super::common::*;

fn write_png(path: &Path, w: u32, h: u32, f: impl Fn(u32, u32) -> u8) {
    image::GrayImage::from_fn(w, h, |x, y| image::Luma([f(x, y)])).save(path).expect("a test PNG");
}

fn read_png(path: &Path) -> image::GrayImage {
    image::open(path).expect("the output is a PNG").to_luma8()
}

/// One line on stderr naming `what`, exit 2, and the folder holds only `keep`.
#[test]
fn three_by_three_patterns_grow_the_image_and_draw_level_8_for_0_8() {
    let dir = scratch("ht-3x3");
    // 204/255 = 0.8 exactly: level 8, ["###", "###", "#.#"]; 0 is level 0.
    write_png(&dir.join("in.png"), 2, 1, |x, _| if x == 0 { 204 } else { 0 });
    let out = chiaro_in(&dir, &["halftone", "in.png", "--method", "3x3", "-o", "out.png"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let img = read_png(&dir.join("out.png"));
    assert_eq!(img.dimensions(), (6, 3));
    let rows = bilevel_rows(&dir.join("out.png"));
    assert_eq!(rows, ["###...", "###...", "#.#..."]);
}

#[test]
fn same_size_keeps_the_size_and_every_method_runs() {
    let dir = scratch("ht-all");
    write_png(&dir.join("in.png"), 10, 7, |x, y| ((x * 25 + y * 3) % 256) as u8);
    for (method, size) in [
        ("2x2", (20, 14)),
        ("3x3", (30, 21)),
        ("bayer2", (10, 7)),
        ("bayer4", (10, 7)),
        ("bayer8", (10, 7)),
        ("floyd-steinberg", (10, 7)),
    ] {
        let out = chiaro_in(&dir, &["halftone", "in.png", "--method", method, "-o", "out.png"]);
        assert_eq!(code(&out), 0, "{method}: {}", stderr(&out));
        let img = read_png(&dir.join("out.png"));
        assert_eq!(img.dimensions(), size, "{method}");
        assert!(img.pixels().all(|p| p.0[0] == 0 || p.0[0] == 255), "{method}: bilevel");
    }
    let out = chiaro_in(&dir, &["halftone", "in.png", "--method", "3x3", "--same-size", "-o", "same.png"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert_eq!(read_png(&dir.join("same.png")).dimensions(), (10, 7));
}

#[test]
fn a_file_that_is_not_an_image_is_bad_input_and_leaves_no_output() {
    let dir = scratch("ht-notimage");
    std::fs::write(dir.join("in.png"), "this is not a PNG").unwrap();
    let out = chiaro_in(&dir, &["halftone", "in.png", "--method", "2x2", "-o", "out.png"]);
    assert_clean_failure(&out, "in.png: not an image", &dir, &["in.png"]);
}

#[test]
fn a_missing_input_is_bad_input_and_leaves_no_output() {
    let dir = scratch("ht-missing");
    let out = chiaro_in(&dir, &["halftone", "absent.png", "--method", "2x2", "-o", "out.png"]);
    assert_clean_failure(&out, "absent.png: cannot read", &dir, &[]);
}

#[test]
fn an_image_over_the_size_limit_is_bad_input_and_leaves_no_output() {
    let dir = scratch("ht-large");
    // 2100 × 2100 = 4 410 000 pixels, over the 2048 × 2048 limit.
    write_png(&dir.join("big.png"), 2100, 2100, |_, _| 0);
    let out = chiaro_in(&dir, &["halftone", "big.png", "--method", "bayer4", "-o", "out.png"]);
    assert_clean_failure(&out, "over the limit of 4194304 pixels", &dir, &["big.png"]);
}

#[test]
fn an_unknown_method_is_bad_input_and_leaves_no_output() {
    let dir = scratch("ht-method");
    write_png(&dir.join("in.png"), 2, 2, |_, _| 128);
    let out = chiaro_in(&dir, &["halftone", "in.png", "--method", "4x4", "-o", "out.png"]);
    assert_clean_failure(&out, "unknown halftone method \"4x4\"", &dir, &["in.png"]);
}

#[test]
fn compare_prints_one_json_object_with_every_method_on_every_test_image() {
    let out = chiaro(&["halftone", "--compare", "--size", "16", "--repeat", "1", "--json"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_str(&stdout(&out)).expect("one JSON object");
    let rows = v["rows"].as_array().expect("rows");
    assert_eq!(rows.len(), 3 * 6);
    for r in rows {
        let p = r["accuracy"]["perceptual_error"].as_f64().unwrap();
        assert!((0.0..=1.0).contains(&p), "{r}");
        assert!(r["mpixels_per_s"].as_f64().unwrap() > 0.0);
    }
}

#[test]
fn a_folder_given_as_the_input_cannot_be_read_and_leaves_no_output() {
    let dir = scratch("ht-folder");
    std::fs::create_dir(dir.join("in.png")).unwrap();
    let out = chiaro_in(&dir, &["halftone", "in.png", "--method", "3x3", "-o", "out.png"]);
    assert_clean_failure(&out, "in.png: cannot read", &dir, &["in.png"]);
}

#[test]
fn a_truncated_png_is_bad_input_and_an_existing_output_is_left_as_it_was() {
    let dir = scratch("ht-truncated");
    write_png(&dir.join("whole.png"), 64, 64, |x, y| ((x * 7 + y * 13) % 256) as u8);
    let bytes = std::fs::read(dir.join("whole.png")).unwrap();
    // The header (and so the size) survives; the pixel data is cut short.
    std::fs::write(dir.join("in.png"), &bytes[..bytes.len() / 2]).unwrap();
    std::fs::remove_file(dir.join("whole.png")).unwrap();
    std::fs::write(dir.join("out.png"), "the previous output").unwrap();
    let out = chiaro_in(&dir, &["halftone", "in.png", "--method", "floyd-steinberg", "-o", "out.png"]);
    assert_clean_failure(&out, "in.png: not an image", &dir, &["in.png", "out.png"]);
    assert_eq!(std::fs::read_to_string(dir.join("out.png")).unwrap(), "the previous output");
}

#[test]
fn same_size_with_a_dither_method_is_a_usage_error_and_leaves_no_output() {
    let dir = scratch("ht-same-dither");
    write_png(&dir.join("in.png"), 4, 4, |_, _| 128);
    for method in ["bayer2", "bayer4", "bayer8", "floyd-steinberg"] {
        let out =
            chiaro_in(&dir, &["halftone", "in.png", "--method", method, "--same-size", "-o", "out.png"]);
        assert_clean_failure(
            &out,
            "--same-size: applies to the patterns 2x2 and 3x3 only",
            &dir,
            &["in.png"],
        );
        assert!(stderr(&out).contains(method), "{method}: {}", stderr(&out));
    }
}

#[test]
fn same_size_2x2_shows_each_cells_mean_with_its_pattern() {
    let dir = scratch("ht-same-2x2");
    // Two 2×2 cells: the left one 0 and 255 on its diagonal, mean 127.5/255 = 0.5, level 2
    // (0.4 ≤ I < 0.6), the diagonal pair [".#", "#."] of D2 + 1 = [[4, 2], [1, 3]]; the right
    // one all 255, level 4.
    write_png(&dir.join("in.png"), 4, 2, |x, y| if x >= 2 || (x + y) % 2 == 0 { 255 } else { 0 });
    let out = chiaro_in(&dir, &["halftone", "in.png", "--method", "2x2", "--same-size", "-o", "out.png"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let img = read_png(&dir.join("out.png"));
    assert_eq!(img.dimensions(), (4, 2));
    let rows = bilevel_rows(&dir.join("out.png"));
    assert_eq!(rows, [".###", "#.##"]);
}

#[test]
fn an_image_over_the_side_limit_is_bad_input_even_with_few_pixels() {
    let dir = scratch("ht-long");
    // 16385 × 1: 16 385 pixels, far under the pixel limit, but one side over 16384.
    write_png(&dir.join("long.png"), 16385, 1, |_, _| 0);
    let out = chiaro_in(&dir, &["halftone", "long.png", "--method", "2x2", "-o", "out.png"]);
    assert_clean_failure(&out, "long.png: the image is 16385×1", &dir, &["long.png"]);
    assert!(stderr(&out).contains("16384 per side"), "{}", stderr(&out));
}

#[test]
fn draw_on_a_halftone_case_writes_its_figure_and_an_empty_trace_is_exit_2() {
    let dir = scratch("ht-draw");
    for (case, png) in [
        ("patterns/three-by-three-table.ron", "table3.png"),
        ("patterns/two-by-two-boundaries.ron", "bound2.png"),
        ("bayer/four-by-four-half.ron", "bayer4.png"),
        ("floyd-steinberg/flat-half-three-by-two.ron", "fs.png"),
    ] {
        let path = repo_root().join("corpus/halftone").join(case);
        let out = chiaro_in(&dir, &["draw", path.to_str().unwrap(), "-o", png]);
        assert_eq!(code(&out), 0, "{case}: {}", stderr(&out));
        assert_eq!(read_png(&dir.join(png)).dimensions(), (1600, 1000), "{case}");
    }
    // Up to step 0 the 3×3 table frames only the level of the first cell: a different picture.
    let path = repo_root().join("corpus/halftone/patterns/three-by-three-boundaries.ron");
    let out = chiaro_in(&dir, &["draw", path.to_str().unwrap(), "-o", "all.png"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let out = chiaro_in(&dir, &["draw", path.to_str().unwrap(), "-o", "first.png", "--step", "0"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert_ne!(read_png(&dir.join("all.png")), read_png(&dir.join("first.png")));
    // The empty image has no cells: nothing to draw.
    let empty = repo_root().join("corpus/halftone/patterns/empty-image.ron");
    let before = files_in(&dir);
    let out = chiaro_in(&dir, &["draw", empty.to_str().unwrap(), "-o", "empty.png"]);
    assert_eq!(code(&out), 2);
    let err = stderr(&out);
    assert!(err.contains("empty-image.ron") && err.contains("trace is empty"), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert_eq!(files_in(&dir), before, "nothing written");
}
