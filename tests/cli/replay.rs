//! `chiaro replay` and `chiaro trace`.

use super::common::*;

#[test]
fn replay_of_the_whole_corpus_passes_and_ends_with_the_closing_line() {
    let out = chiaro(&["replay"]);
    let text = stdout(&out);
    assert_eq!(code(&out), 0, "{text}{}", stderr(&out));
    let last = text.lines().last().unwrap_or_default();
    // Every case of the corpus was found and passed: as many as there are files.
    let cases = chiaro::corpus::discover(&repo_root().join("corpus")).unwrap().len();
    assert!(cases >= 186, "{cases} cases in corpus/");
    assert_eq!(last, format!("{cases} passed, 0 failed"));
    assert_eq!(text.lines().filter(|l| l.starts_with("ok    ")).count(), cases);
}

#[test]
fn replay_of_a_folder_with_no_cases_is_exit_2() {
    let dir = scratch("replay-empty");
    std::fs::write(dir.join("notes.txt"), "not a case").unwrap();
    let out = chiaro_in(&dir, &["replay", "."]);
    assert_eq!(code(&out), 2, "{}", stdout(&out));
    assert_eq!(stderr(&out).trim(), "chiaro: error: no cases (.ron files) in .: nothing to replay");
}

#[test]
fn malformed_case_reports_path_line_col_exits_2_and_the_others_still_run() {
    let dir = scratch("malformed");
    std::fs::write(dir.join("broken.ron"), "(\n  source: \"x\",\n  oops\n").unwrap();
    std::fs::write(dir.join("unknown.ron"), "NoSuchAlgorithm(source: \"x\")\n").unwrap();
    let out = chiaro_in(&dir, &["replay", "."]);
    let text = stdout(&out);
    assert_eq!(code(&out), 2, "{text}");
    assert!(text.contains("broken.ron:"), "{text}");
    let line = text.lines().find(|l| l.contains("broken.ron")).unwrap();
    let after = line.split("broken.ron:").nth(1).unwrap();
    let mut parts = after.splitn(3, ':');
    assert!(parts.next().unwrap().parse::<usize>().is_ok(), "line number in {line:?}");
    assert!(parts.next().unwrap().parse::<usize>().is_ok(), "column in {line:?}");
    assert!(text.contains("unknown.ron:1:"), "{text}");
    assert!(text.lines().last().unwrap().ends_with("0 passed, 2 failed"), "{text}");
}

#[test]
fn replay_of_a_missing_path_is_a_usage_error() {
    let out = chiaro(&["replay", "no/such/place.ron"]);
    assert_eq!(code(&out), 2);
    assert!(stderr(&out).contains("no/such/place.ron"));
}

#[test]
fn unknown_command_is_a_usage_error() {
    let out = chiaro(&["no-such-command"]);
    assert_eq!(code(&out), 2);
}

/// The swap case of the corpus (two polygons), with `expect` replaced.
fn swap_case(expect: &str) -> String {
    format!(
        "Painter(
  source: \"a wrong copy of the swap case\",
  scene: (viewport: (width: 8, height: 4), polygons: [
    (id: \"A\", vertices: [(0.0, 0.0, 6.0), (8.0, 0.0, 6.0), (8.0, 4.0, 6.0), (0.0, 4.0, 6.0)]),
    (id: \"B\", vertices: [(0.0, 1.0, 2.0), (8.0, 1.0, 6.0), (8.0, 3.0, 6.0), (0.0, 3.0, 2.0)]),
  ]),
  expect: {expect},
)"
    )
}

fn replay_one(dir: &std::path::Path, name: &str, text: &str) -> (i32, Vec<String>) {
    std::fs::write(dir.join(name), text).unwrap();
    let out = chiaro_in(dir, &["replay", name]);
    (code(&out), stdout(&out).lines().map(str::to_owned).collect())
}

#[test]
fn replay_reports_every_wrong_pixel_by_row_and_column() {
    let dir = scratch("replay-pixels");
    let case = swap_case("(output: (rows: [\"AAAAAAAA\", \"BBBBCBBB\", \"BBBBBBBB\", \"AAAAAAAB\"]))");
    let (code, lines) = replay_one(&dir, "wrong.ron", &case);
    assert_eq!(code, 1, "{lines:?}");
    assert_eq!(
        lines,
        [
            "FAIL  wrong.ron  (a wrong copy of the swap case)",
            "    output at rows[1] column 4: expected 'C', got 'B'",
            "    output at rows[3] column 7: expected 'B', got 'A'",
            "0 passed, 1 failed",
        ]
    );
}

#[test]
fn replay_names_missing_extra_and_out_of_order_steps() {
    let dir = scratch("replay-steps");
    // Exact with one step left out: that step is missing, the others line up.
    let case = swap_case(
        "(steps: Exact([
      Painter(Sorted(order: [\"B\", \"A\"])),
      Painter(Test(p: \"B\", q: \"A\", test: A, passed: false)),
      Painter(Test(p: \"B\", q: \"A\", test: B, passed: false)),
      Painter(Test(p: \"B\", q: \"A\", test: C, passed: false)),
      Painter(Test(p: \"B\", q: \"A\", test: D, passed: false)),
      Painter(Test(p: \"B\", q: \"A\", test: E, passed: false)),
      Painter(Test(p: \"B\", q: \"A\", test: F, passed: false)),
      Painter(Reversed(p: \"B\", q: \"A\", test: D, passed: true)),
      Painter(Swap(p: \"B\", q: \"A\")),
      Painter(Test(p: \"A\", q: \"B\", test: A, passed: false)),
      Painter(Test(p: \"A\", q: \"B\", test: B, passed: false)),
      Painter(Test(p: \"A\", q: \"B\", test: C, passed: false)),
      Painter(Test(p: \"A\", q: \"B\", test: D, passed: true)),
      Painter(Paint(polygon: \"A\")),
    ]))",
    );
    let (code, lines) = replay_one(&dir, "exact.ron", &case);
    assert_eq!(code, 1, "{lines:?}");
    assert_eq!(lines[1], "    extra step 14 in the trace: Painter(Paint(polygon: \"B\"))", "{lines:?}");
    assert_eq!(lines.len(), 3, "{lines:?}");
    // Contains: the paints in the wrong order, and a test that never ran.
    let case = swap_case(
        "(steps: Contains([
      Painter(Paint(polygon: \"B\")),
      Painter(Paint(polygon: \"A\")),
      Painter(Test(p: \"A\", q: \"B\", test: D, passed: false)),
    ]))",
    );
    let (code, lines) = replay_one(&dir, "contains.ron", &case);
    assert_eq!(code, 1, "{lines:?}");
    assert_eq!(
        lines[1],
        "    expected step 1 is out of order: it is step 13 of the trace, not after step 14 (where the one before matched): Painter(Paint(polygon: \"A\"))",
        "{lines:?}"
    );
    assert!(lines[2].starts_with("    expected step 2 is missing from the trace after step 14"), "{lines:?}");
    assert_eq!(
        lines[3], "    nearest: step 12, Painter(Test(p: \"A\", q: \"B\", test: D, passed: true))",
        "{lines:?}"
    );
    assert_eq!(lines[4], "      at Painter.Test.passed: expected false, got true", "{lines:?}");
}

#[test]
fn a_float_difference_prints_the_tolerance_beside_it() {
    let dir = scratch("replay-tolerance");
    let case = "ColourConvert(source: \"hand calculation: a wrong red\", from: Hsv, to: Rgb, values: (0.0, 1.0, 1.0),
      tolerance: (rtol: 1e-6), expect: (output: (0.9, 0.0, 0.0)))";
    let (code, lines) = replay_one(&dir, "red.ron", case);
    assert_eq!(code, 1, "{lines:?}");
    assert_eq!(
        lines[1], "    output at [0]: expected 0.9, got 1.0 (difference 0.1, tolerance 9e-7)",
        "{lines:?}"
    );
}

#[test]
fn a_bad_scene_in_a_case_is_exit_2_and_one_line() {
    let dir = scratch("replay-bad-scene");
    let case = "Painter(source: \"x\", scene: (viewport: (width: 4, height: 4), polygons: [
      (id: \"A\", vertices: [(0.0, 0.0, 1.0), (4.0, 0.0, 1.0)]),
    ]), expect: (output: (rows: [\"AAAA\", \"AAAA\", \"AAAA\", \"AAAA\"])))";
    let (code, lines) = replay_one(&dir, "bad.ron", case);
    assert_eq!(code, 2, "{lines:?}");
    assert_eq!(
        lines,
        [
            "error bad.ron:2:27: the input is refused: polygon \"A\": vertices: 2 distinct vertices, a polygon needs at least 3",
            "0 passed, 1 failed",
        ]
    );
    // A repeated id points at the second polygon's id; `chiaro show` says the same.
    let case = "ZBuffer(
  source: \"x\",
  scene: (
    viewport: (width: 4, height: 4),
    polygons: [
      (id: \"A\", vertices: [(0.0, 0.0, 1.0), (4.0, 0.0, 1.0), (0.0, 4.0, 1.0)]),
      (id: \"A\", vertices: [(0.0, 0.0, 2.0), (4.0, 0.0, 2.0), (0.0, 4.0, 2.0)]),
    ],
  ),
  expect: (error: \"never\"),
)";
    let (code, lines) = replay_one(&dir, "twice.ron", case);
    assert_eq!(code, 1, "a case that expects an error gets the scene's: {lines:?}");
    let case = case.replace("expect: (error: \"never\")", "expect: (output: (ids: [], depth: []))");
    let (code, lines) = replay_one(&dir, "twice.ron", &case);
    assert_eq!(code, 2, "{lines:?}");
    let want = "twice.ron:7:12: the input is refused: polygon \"A\": id: used by an earlier polygon";
    assert_eq!(lines[0], format!("error {want}"), "{lines:?}");
    let out = chiaro_in(&dir, &["show", "twice.ron"]);
    assert_eq!((super::common::code(&out), stderr(&out)), (2, format!("chiaro: error: {want}\n")));
    let out = chiaro_in(&dir, &["trace", "twice.ron"]);
    let want = want.replace("the input is refused", "the run failed");
    assert_eq!((super::common::code(&out), stderr(&out)), (2, format!("chiaro: error: {want}\n")));
}

#[test]
fn warnocks_relations_may_be_written_in_the_notes_other_words() {
    // The notes: "Overlapping or Intersecting", "Inside or contained", "Outside or Disjoint".
    let dir = scratch("replay-notes-words");
    let case = std::fs::read_to_string(
        repo_root().join("corpus/hidden/warnock/four-relations-surrounding-in-front.ron"),
    )
    .unwrap()
    .replace("relation: Intersecting", "relation: Overlapping")
    .replace("relation: Contained", "relation: Inside")
    .replace("relation: Disjoint", "relation: Outside");
    let (code, lines) = replay_one(&dir, "words.ron", &case);
    assert_eq!(
        (code, lines.as_slice()),
        (0, ["ok    words.ron", "1 passed, 0 failed"].map(String::from).as_slice())
    );
    // Another word is refused, naming every word that is accepted.
    let case = case.replace("relation: Overlapping", "relation: Partial");
    let (code, lines) = replay_one(&dir, "partial.ron", &case);
    assert_eq!(code, 2, "{lines:?}");
    assert_eq!(
        lines[0],
        "error partial.ron:22:48: unknown name `Partial`; expected one of `Surrounding`, `Intersecting`, \
         `Overlapping`, `Contained`, `Inside`, `Disjoint`, `Outside`"
    );
}

#[test]
fn a_negative_or_nan_tolerance_is_exit_2_naming_it() {
    let dir = scratch("replay-bad-tolerance");
    for (name, tol) in [("neg.ron", "-1e-9"), ("nan.ron", "NaN"), ("rtol.ron", "(rtol: -1.0)")] {
        let case = format!(
            "ColourConvert(source: \"x\", tolerance: {tol}, from: Hsv, to: Rgb, values: (0.0, 1.0, 1.0), expect: (output: (1.0, 0.0, 0.0)))"
        );
        let (code, lines) = replay_one(&dir, name, &case);
        assert_eq!(code, 2, "{lines:?}");
        assert!(lines[0].starts_with(&format!("error {name}:1:")), "{lines:?}");
        assert!(
            lines[0].contains("tolerance: ") && lines[0].contains("must be a finite number ≥ 0"),
            "{lines:?}"
        );
    }
}
