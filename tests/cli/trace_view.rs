//! `chiaro trace --format text|ron|json`, `chiaro view` and `render --trace/--view`: the three
//! forms agree step for step, pages are written whole or not at all, bad input is one line.

use super::common::*;

const CASE: &str = "corpus/hidden/zbuffer/notes-worked-example.ron";

fn trace(format: &str) -> String {
    let out = chiaro(&["trace", CASE, "--format", format]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    stdout(&out)
}

#[test]
fn the_three_forms_have_one_line_per_step() {
    let ron = trace("ron");
    let steps: Vec<&str> = ron.lines().filter(|l| !l.starts_with("//")).collect();
    assert!(ron.starts_with("// draft"), "the RON form is labelled a draft: {ron}");
    let json = trace("json");
    assert_eq!(json.lines().count(), steps.len(), "a JSON line per step");
    let text = trace("text");
    assert_eq!(text.lines().count(), steps.len(), "a sentence per step");
    for (i, ((j, r), t)) in json.lines().zip(&steps).zip(text.lines()).enumerate() {
        let v: serde_json::Value = serde_json::from_str(j).expect("a JSON object per line");
        assert_eq!(v["step"], i);
        assert_eq!(format!("{},", v["ron"].as_str().unwrap()), *r, "step {i}");
        assert!(t.trim_start().starts_with(&format!("{i}  ")), "{t}");
        assert!(t.ends_with(v["text"].as_str().unwrap()), "{t}");
    }
    // The notes' example: B (3 2 1 0 by rows) ties with A's 3 on row 0; the strict test keeps A.
    assert!(
        text.contains("polygon B at depth 3 ties with the stored 3 (A): the strict test keeps A"),
        "{text}"
    );
    assert_eq!(trace("text"), stdout(&chiaro(&["trace", CASE])), "text is the default");
}

#[test]
fn a_view_page_is_one_file_with_every_step() {
    let dir = scratch("view");
    let case = repo_root().join(CASE);
    let out = chiaro_in(&dir, &["view", case.to_str().unwrap(), "-o", "z.html"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert_eq!(files_in(&dir), ["z.html"]);
    let html = std::fs::read_to_string(dir.join("z.html")).unwrap();
    let steps = trace("json").lines().count();
    assert_eq!(html.matches("<li id=\"s").count(), steps);
    assert!(html.contains("data:image/png;base64,"));
}

#[test]
fn bad_input_to_trace_and_view_is_one_line_and_leaves_nothing() {
    assert_bad_input(&["trace", CASE, "--format", "yaml"], "yaml");
    let dir = scratch("view-bad");
    let case = repo_root().join(CASE);
    let case = case.to_str().unwrap();
    for (args, needle) in [
        (vec!["view", case, "-o", "missing/z.html"], "missing"),
        (vec!["view", case, "-o", "z.png"], "z.png"),
        (vec!["draw", case, "--step", "99", "-o", "z.png"], "--step 99"),
    ] {
        let out = chiaro_in(&dir, &args);
        assert_clean_failure(&out, needle, &dir, &[]);
    }
}

const SCENE: &str = "(viewport: (width: 4, height: 3), polygons: [\
    (id: \"A\", colour: (1.0, 0.0, 0.0), vertices: [(0.0, 0.0, 3.0), (4.0, 0.0, 3.0), (4.0, 3.0, 3.0), (0.0, 3.0, 3.0)]),\
    (id: \"B\", colour: (0.0, 0.0, 1.0), vertices: [(1.0, 0.0, 1.0), (4.0, 0.0, 1.0), (4.0, 3.0, 1.0)])])";

#[test]
fn render_writes_the_trace_and_the_page_of_a_scene() {
    let dir = scratch("render-trace");
    std::fs::write(dir.join("scene.ron"), SCENE).unwrap();
    for method in ["zbuffer", "painter", "warnock", "auto"] {
        let out = chiaro_in(
            &dir,
            &[
                "render",
                "scene.ron",
                "--method",
                method,
                "-o",
                "out.png",
                "--trace",
                "t.json",
                "--format",
                "json",
                "--view",
                "v.html",
            ],
        );
        assert_eq!(code(&out), 0, "{method}: {}", stderr(&out));
        let json = std::fs::read_to_string(dir.join("t.json")).unwrap();
        let html = std::fs::read_to_string(dir.join("v.html")).unwrap();
        assert!(json.lines().count() > 3, "{method}: {json}");
        assert_eq!(
            html.matches("<li id=\"s").count(),
            json.lines().count(),
            "{method}: the page lists every step"
        );
        let figure = html.contains("<canvas id=\"frame\"");
        assert_eq!(figure, method != "auto", "{method}: a figure for the z-buffer, the painter and Warnock");
    }
    let text =
        chiaro_in(&dir, &["render", "scene.ron", "--method", "zbuffer", "-o", "out.png", "--trace", "t.txt"]);
    assert_eq!(code(&text), 0);
    let text = std::fs::read_to_string(dir.join("t.txt")).unwrap();
    assert!(text.contains("polygon B at depth 1 is in front of the stored 3 (A)"), "{text}");
}

#[test]
fn render_refuses_a_page_or_trace_it_cannot_write_before_rendering() {
    let dir = scratch("render-trace-bad");
    std::fs::write(dir.join("scene.ron"), SCENE).unwrap();
    let base = ["render", "scene.ron", "--method", "zbuffer", "-o", "out.png"];
    for (extra, needle) in [
        (vec!["--view", "v.txt"], "v.txt"),
        (vec!["--trace", "no/t.txt"], "no"),
        (vec!["--format", "json"], "--trace"),
        (vec!["--trace", "t.txt", "--format", "xml"], "xml"),
    ] {
        let args: Vec<&str> = base.iter().copied().chain(extra).collect();
        let out = chiaro_in(&dir, &args);
        assert_clean_failure(&out, needle, &dir, &["scene.ron"]);
    }
}

/// Runs chiaro with `args`, reads the first line of its output, closes the pipe (as `| head -1`
/// does, with most of the output unwritten) and checks that chiaro ends with exit 0 and nothing
/// on stderr; returns that line.
fn first_line_then_close(args: &[&str]) -> String {
    use std::io::BufRead;
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_chiaro"))
        .args(args)
        .current_dir(repo_root())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("the chiaro binary runs");
    let mut first = String::new();
    std::io::BufReader::new(child.stdout.take().expect("piped")).read_line(&mut first).expect("a line");
    // The reader is dropped here: the pipe is closed.
    let out = child.wait_with_output().expect("chiaro ends");
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert_eq!(stderr(&out), "", "no panic, no error line");
    first
}

#[test]
fn a_reader_that_closes_the_replay_early_is_no_error() {
    // `chiaro replay | head -1`: replay prints with `println!`, one line a case.
    let first = first_line_then_close(&["replay"]);
    assert!(first.starts_with("ok "), "the first case: {first:?}");
}

#[test]
fn a_reader_that_closes_the_trace_early_is_no_error() {
    // `chiaro trace CASE | head -1`: the trace (400 kB of JSON Lines, far more than a pipe
    // holds) meets a closed pipe.
    let first = first_line_then_close(&[
        "trace",
        "corpus/motion/physical/spring-quarter-period.ron",
        "--format",
        "json",
    ]);
    assert!(first.starts_with('{'), "the first step: {first:?}");
}
