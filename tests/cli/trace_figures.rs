//! `chiaro draw` on the hidden-surface and shading families: every figure renders, the pixels
//! say what the trace says, `--level` picks the Warnock level, and a figure that cannot show a
//! case is exit 2 with one line and nothing written.
//!
//! The exact layouts are checked by the figures' own unit tests (`tools/src/figs/`); here the
//! checks need no layout: colours that must swap when the verdicts swap, a line that appears
//! at the step that makes it.

use std::path::{Path, PathBuf};

use super::common::*;

/// The legend's colours of a kept and a removed face (`tools/src/draw/palette.rs`).
const FRONT_FACE: [u8; 3] = [86, 180, 233];
const BACK_FACE: [u8; 3] = [178, 178, 178];
/// The accent: the splitting line, the framed Warnock level.
const ACCENT: [u8; 3] = [213, 94, 0];
/// The Warnock figure's colour of a pixel decided at its centre.
const PIXEL_CENTRE: [u8; 3] = [222, 168, 198];

fn case(path: &str) -> String {
    repo_root().join("corpus").join(path).to_str().expect("a UTF-8 path").to_string()
}

fn decode(path: &Path) -> image::RgbImage {
    image::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display())).to_rgb8()
}

/// Draws `case` into `dir/name` with extra arguments; asserts success.
fn draw(dir: &Path, case: &str, name: &str, extra: &[&str]) -> image::RgbImage {
    let png: PathBuf = dir.join(name);
    let mut args = vec!["draw", case, "-o", png.to_str().unwrap()];
    args.extend_from_slice(extra);
    let out = chiaro(&args);
    assert_eq!(code(&out), 0, "{args:?}: {}", stderr(&out));
    let img = decode(&png);
    assert_eq!(img.dimensions(), (1600, 1000), "{name}");
    img
}

/// The pixels of exactly `colour` left of x = `right`.
fn pixels_of(img: &image::RgbImage, colour: [u8; 3], right: u32) -> Vec<(u32, u32)> {
    img.enumerate_pixels().filter(|(x, _, p)| *x < right && p.0 == colour).map(|(x, y, _)| (x, y)).collect()
}

#[test]
fn every_hidden_surface_and_shading_case_draws() {
    let dir = scratch("trace-figures");
    for family in [
        "hidden/backface",
        "hidden/painter",
        "hidden/warnock",
        "shade/gouraud",
        "shade/phong",
        "shade/vertex-normal",
    ] {
        let folder = repo_root().join("corpus").join(family);
        for entry in std::fs::read_dir(&folder).unwrap() {
            let path = entry.unwrap().path();
            let name = format!("{}.png", path.file_stem().unwrap().to_string_lossy());
            let img = draw(&dir, path.to_str().unwrap(), &name, &[]);
            let white = img.pixels().filter(|p| p.0 == [255, 255, 255]).count();
            let share = white as f64 / (1600.0 * 1000.0);
            assert!(share > 0.2 && share < 0.99, "{family}/{name}: {share:.3} of it is white");
        }
    }
}

#[test]
fn back_faces_are_greyed_where_the_front_faces_were_when_the_viewer_turns_round() {
    // The same two triangles, seen from −z (direction form: ccw front, cw back) and from +z
    // (projected form: ccw back, cw front): the same layout, the verdicts swapped.
    let dir = scratch("backface-swap");
    let a = draw(&dir, &case("hidden/backface/direction-oblique-viewer.ron"), "a.png", &[]);
    let b = draw(&dir, &case("hidden/backface/projected-viewer-at-plus-z.ron"), "b.png", &[]);
    // Left of the legend (x < 1240).
    let (front_a, back_a) = (pixels_of(&a, FRONT_FACE, 1240), pixels_of(&a, BACK_FACE, 1240));
    assert!(front_a.len() > 5000 && back_a.len() > 5000, "{} {}", front_a.len(), back_a.len());
    for (mine, other, name) in
        [(&front_a, BACK_FACE, "front in a, back in b"), (&back_a, FRONT_FACE, "back in a, front in b")]
    {
        let swapped = mine.iter().filter(|(x, y)| b.get_pixel(*x, *y).0 == other).count();
        // The arrows of V differ between the two; everything else swaps.
        assert!(swapped as f64 > 0.95 * mine.len() as f64, "{name}: {swapped} of {}", mine.len());
    }
}

#[test]
fn the_splitting_line_appears_at_the_split() {
    let dir = scratch("painter-split");
    let cycle = case("hidden/painter/cyclic-overlap-needs-a-split.ron");
    // Step 9 is the first split (C by D's plane); step 8 the reversed test before it.
    let before = draw(&dir, &cycle, "before.png", &["--step", "8"]);
    let after = draw(&dir, &cycle, "after.png", &["--step", "9"]);
    // In the picture (left of the story at x = 930): the line, five pixels wide.
    let (n0, n1) = (pixels_of(&before, ACCENT, 900).len(), pixels_of(&after, ACCENT, 900).len());
    assert!(n1 > n0 + 800, "accent pixels in the picture: {n0} before, {n1} after the split");
}

#[test]
fn warnock_level_picks_the_areas_labelled_and_a_level_beyond_the_tree_is_exit_2() {
    let dir = scratch("warnock-level");
    let sub = case("hidden/warnock/subdivide-to-pixel-centre.ron");
    let zero = draw(&dir, &sub, "zero.png", &["--level", "0"]);
    let one = draw(&dir, &sub, "one.png", &["--level", "1"]);
    assert_ne!(zero, one);
    // Pixel (0, 0) is decided at its centre: that colour is drawn.
    assert!(pixels_of(&one, PIXEL_CENTRE, 900).len() > 1000);
    let out = chiaro_in(&dir, &["draw", &sub, "-o", "x.png", "--level", "2"]);
    assert_eq!(code(&out), 2);
    let err = stderr(&out);
    assert!(err.contains("--level 2") && err.contains("level 1"), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(!dir.join("x.png").exists());
}

#[test]
fn a_level_for_a_figure_without_levels_is_exit_2_and_writes_nothing() {
    let dir = scratch("level-painter");
    let out = chiaro_in(&dir, &["draw", &case("hidden/painter/swap.ron"), "-o", "x.png", "--level", "0"]);
    assert_eq!(code(&out), 2);
    let err = stderr(&out);
    assert!(err.contains("--level") && err.contains("Painter"), "{err}");
    assert!(files_in(&dir).is_empty(), "{:?}", files_in(&dir));
}

#[test]
fn a_case_of_a_family_without_a_figure_is_exit_2_and_names_the_families_drawn() {
    let dir = scratch("family-auto");
    let out = chiaro_in(
        &dir,
        &["draw", &case("hidden/auto/layers-in-order-paint-without-depth-buffer.ron"), "-o", "x.png"],
    );
    assert_eq!(code(&out), 2);
    let err = stderr(&out);
    assert!(err.contains("has no figure") && err.contains("BackFace, Painter, Warnock"), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(files_in(&dir).is_empty(), "{:?}", files_in(&dir));
}
