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
