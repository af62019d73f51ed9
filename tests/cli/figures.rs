//! `chiaro figures` and `chiaro draw`: every figure renders, the index cites the notes, the
//! most stable figures match their golden PNGs exactly, and bad input is exit 2 with nothing
//! written.
//!
//! The goldens in `tools/golden/` are snapshots of the figures (not worked cases): after a
//! deliberate change to a figure, look at it, then re-bless with `scripts/bless-goldens`, a
//! separate command that no test runs. What each golden shows is also checked on its own,
//! against the notes, by the figure's unit tests (`tools/src/figs/`): the curves' values, the
//! cube's colours, the patterns' cells, the painter's cells against the corpus picture.

use std::path::Path;

use super::common::*;

/// The figures that have a golden PNG: drawn from fixed geometry and the library's pure
/// functions, with no gradient that a rounding change could move.
const GOLDEN: &[&str] = &[
    "light-phong-geometry.png",
    "light-cos-n-phi.png",
    "colour-rgb-cube.png",
    "halftone-patterns-2x2.png",
    "hidden-backface-sign-of-c.png",
    "hidden-painter-swap.png",
    "halftone-patterns-3x3.png",
];

fn decode(path: &Path) -> image::RgbaImage {
    image::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display())).to_rgba8()
}

#[test]
fn figures_writes_every_figure_and_an_index_citing_the_notes() {
    let dir = scratch("figures");
    let out_dir = dir.join("out");
    let out = chiaro_in(&dir, &["figures", "-o", "out"]);
    assert_eq!(code(&out), 0, "{}{}", stdout(&out), stderr(&out));
    let text = stdout(&out);
    assert!(stderr(&out).contains("figures [##############################]"), "a progress bar");
    let index = std::fs::read_to_string(out_dir.join("index.html")).expect("an index page");
    let pngs: Vec<String> = files_in(&out_dir).into_iter().filter(|f| f.ends_with(".png")).collect();
    assert!(pngs.len() >= 9, "{pngs:?}");
    for png in &pngs {
        assert!(text.contains(&format!("wrote out/{png}")), "where {png} went: {text}");
        assert!(index.contains(&format!("<img src=\"{png}\"")), "{png} in the index");
        let img = decode(&out_dir.join(png));
        assert_eq!(img.dimensions(), (1600, 1000), "{png}");
        // A figure is mostly white background with something drawn on it.
        let white = img.pixels().filter(|p| p.0 == [255, 255, 255, 255]).count();
        let share = white as f64 / (1600.0 * 1000.0);
        assert!(share > 0.3 && share < 0.995, "{png}: {share:.3} of it is white");
    }
    assert_eq!(index.matches("<figure").count(), pngs.len());
    assert_eq!(index.matches("(Notes: ").count(), pngs.len(), "every caption cites the notes");
    assert!(!files_in(&out_dir).iter().any(|f| f.ends_with(".tmp")), "no temporary file is left");

    let golden = repo_root().join("tools/golden");
    let mut blessed: Vec<String> = files_in(&golden).into_iter().filter(|f| f.ends_with(".png")).collect();
    blessed.sort();
    let mut listed: Vec<String> = GOLDEN.iter().map(|s| s.to_string()).collect();
    listed.sort();
    assert_eq!(blessed, listed, "tools/golden/ holds exactly the goldens listed here");
    for name in GOLDEN {
        let got = decode(&out_dir.join(name));
        let path = golden.join(name);
        let want = decode(&path);
        assert_eq!(got.dimensions(), want.dimensions(), "{name}: the size of {}", path.display());
        let differing = got.pixels().zip(want.pixels()).filter(|(a, b)| a != b).count();
        assert_eq!(differing, 0, "{name}: {differing} pixels differ from {}", path.display());
    }
}

#[test]
fn draw_writes_the_figure_of_a_case() {
    let dir = scratch("draw");
    let case = repo_root().join("corpus/light/model/two-lights-one-behind.ron");
    let png = dir.join("terms.png");
    let out = chiaro(&["draw", case.to_str().unwrap(), "-o", png.to_str().unwrap()]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert_eq!(decode(&png).dimensions(), (1600, 1000));
    // After step 0 only the ambient term is drawn: a different picture, the same size.
    let first = dir.join("first.png");
    let out = chiaro(&["draw", case.to_str().unwrap(), "-o", first.to_str().unwrap(), "--step", "0"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert_ne!(decode(&png), decode(&first));
}

#[test]
fn draw_with_a_step_beyond_the_trace_is_exit_2_and_writes_nothing() {
    let dir = scratch("draw-step");
    let case = repo_root().join("corpus/light/model/two-lights-one-behind.ron");
    let out = chiaro_in(&dir, &["draw", case.to_str().unwrap(), "-o", "x.png", "--step", "99"]);
    assert_clean_failure(&out, "--step 99", &dir, &[]);
    assert!(stderr(&out).contains("5 steps"), "{}", stderr(&out));
}

#[test]
fn draw_of_a_case_with_an_empty_trace_is_exit_2_and_writes_nothing() {
    let dir = scratch("draw-empty");
    std::fs::write(
        dir.join("empty.ron"),
        "Illuminate(source: \"hand calculation: no points\", lights: [], points: [], expect: (output: []))\n",
    )
    .unwrap();
    let out = chiaro_in(&dir, &["draw", "empty.ron", "-o", "x.png"]);
    assert_eq!(code(&out), 2);
    let err = stderr(&out);
    assert!(err.contains("empty.ron") && err.contains("trace is empty"), "{err}");
    assert_eq!(files_in(&dir), vec!["empty.ron".to_string()]);
}

#[test]
fn draw_into_a_missing_folder_is_exit_2() {
    let dir = scratch("draw-missing");
    let case = repo_root().join("corpus/light/model/two-lights-one-behind.ron");
    let out = chiaro_in(&dir, &["draw", case.to_str().unwrap(), "-o", "no/such/folder/x.png"]);
    assert_eq!(code(&out), 2);
    assert!(stderr(&out).contains("does not exist"), "{}", stderr(&out));
}

#[test]
fn figures_into_an_unwritable_folder_is_exit_2_with_a_clear_error() {
    let dir = scratch("figures-unwritable");
    std::fs::write(dir.join("a-file"), "not a folder").unwrap();
    let out = chiaro_in(&dir, &["figures", "-o", "a-file/figs"]);
    assert_eq!(code(&out), 2);
    let err = stderr(&out);
    assert!(err.contains("cannot use the folder a-file/figs"), "{err}");
    assert_eq!(files_in(&dir), vec!["a-file".to_string()]);
}

#[test]
fn draw_of_a_case_whose_family_has_no_figure_is_exit_2_and_writes_nothing() {
    let dir = scratch("draw-family");
    let case = repo_root().join("corpus/motion/period/spring-rk4.ron");
    let out = chiaro_in(&dir, &["draw", case.to_str().unwrap(), "-o", "x.png"]);
    assert_clean_failure(&out, "has no figure", &dir, &[]);
    assert!(stderr(&out).contains("spring-rk4.ron"), "{}", stderr(&out));
}

#[test]
fn draw_shows_a_colour_case_in_its_solid_and_a_cie_case_on_the_diagram() {
    let dir = scratch("draw-colour");
    for (case, name) in [
        ("corpus/colour/hsv/blue-rgb-has-hue-240.ron", "hsv.png"),
        ("corpus/colour/hls/complement-is-180-degrees-away.ron", "hls.png"),
        ("corpus/colour/cmy/cyan-ink-subtracts-red.ron", "cmy.png"),
        ("corpus/cie/dominant/between-c-and-the-purple-line-is-complementary.ron", "cie.png"),
    ] {
        let path = repo_root().join(case);
        let png = dir.join(name);
        let out = chiaro(&["draw", path.to_str().unwrap(), "-o", png.to_str().unwrap()]);
        assert_eq!(code(&out), 0, "{case}: {}", stderr(&out));
        assert!(!stderr(&out).contains("warning"), "{case} passes: {}", stderr(&out));
        let img = decode(&png);
        assert_eq!(img.dimensions(), (1600, 1000), "{case}");
        // The solid or the diagram is in colour: many pixels far from grey.
        let coloured =
            img.pixels().filter(|p| p.0[0].abs_diff(p.0[1]) > 60 || p.0[1].abs_diff(p.0[2]) > 60).count();
        assert!(coloured > 20_000, "{case}: {coloured} coloured pixels");
    }
    // A colour figure has no steps.
    let path = repo_root().join("corpus/colour/hsv/blue-rgb-has-hue-240.ron");
    let out = chiaro_in(&dir, &["draw", path.to_str().unwrap(), "-o", "step.png", "--step", "0"]);
    assert_eq!(code(&out), 2, "{}", stderr(&out));
    assert!(stderr(&out).contains("--step"), "{}", stderr(&out));
    assert!(!dir.join("step.png").exists());
}

/// A ColourConvert case whose expected output is wrong by hand: blue is H = 240, not 200.
const WRONG: &str = "ColourConvert(source: \"my own calculation\", from: Rgb, to: Hsv, values: (0.0, 0.0, 1.0), expect: (output: (200.0, 1.0, 1.0)))\n";

#[test]
fn draw_of_a_case_that_does_not_pass_warns_and_still_draws_it() {
    let dir = scratch("draw-failing");
    std::fs::write(dir.join("wrong.ron"), WRONG).unwrap();
    let out = chiaro_in(&dir, &["draw", "wrong.ron", "-o", "wrong.png"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let err = stderr(&out);
    assert!(err.contains("warning: wrong.ron") && err.contains("does not pass"), "{err}");
    assert_eq!(decode(&dir.join("wrong.png")).dimensions(), (1600, 1000));
}

#[test]
fn figures_of_ones_own_cases_draw_each_with_its_source_and_an_index() {
    let dir = scratch("figures-cases");
    let mine = dir.join("mine");
    std::fs::create_dir_all(&mine).unwrap();
    std::fs::copy(repo_root().join("corpus/hidden/painter/swap.ron"), mine.join("swap.ron")).unwrap();
    std::fs::write(mine.join("wrong.ron"), WRONG).unwrap();
    std::fs::copy(repo_root().join("corpus/motion/procedural/cycle-of-rules.ron"), mine.join("motion.ron"))
        .unwrap();
    let out = chiaro_in(&dir, &["figures", "--cases", "mine", "-o", "out"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let err = stderr(&out);
    assert!(err.contains("wrong.ron") && err.contains("does not pass"), "{err}");
    assert!(err.contains("motion.ron") && err.contains("no figure"), "{err}");
    assert_eq!(files_in(&dir.join("out")), vec!["index.html", "swap.png", "wrong.png"]);
    let index = std::fs::read_to_string(dir.join("out/index.html")).unwrap();
    assert!(index.contains("my own calculation"), "the case's own source as its caption");
    assert!(index.contains("(Source: my own calculation.)"), "not cited as the notes: {index}");
    assert!(index.contains("step 3b (swap P and Q)"), "{index}");
    // A folder with nothing to draw is an error, and writes nothing.
    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let out = chiaro_in(&dir, &["figures", "--cases", "empty", "-o", "none"]);
    assert_eq!(code(&out), 2, "{}", stderr(&out));
    assert!(stderr(&out).contains("no case there has a figure"), "{}", stderr(&out));
    assert!(!dir.join("none").exists());
}
