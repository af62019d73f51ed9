//! Running the `chiaro` binary and making scratch folders.
#![allow(dead_code)] // shared by the test files; not every file uses every helper

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs `chiaro` with `args` in `dir`.
pub fn chiaro_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_chiaro"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the chiaro binary runs")
}

/// Runs `chiaro` with `args` in the repository root.
pub fn chiaro(args: &[&str]) -> Output {
    chiaro_in(&repo_root(), args)
}

/// The repository root.
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// A fresh, empty scratch folder for one test.
pub fn scratch(name: &str) -> PathBuf {
    // A number per call: tests run in parallel, and two that chose the same name must not
    // share (and delete) one folder.
    static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!("chiaro-test-{}-{n}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    dir
}

/// Standard output as text.
pub fn stdout(out: &Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Standard error as text.
pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// The exit code (panics if the process was killed by a signal).
pub fn code(out: &Output) -> i32 {
    out.status.code().expect("an exit code")
}

/// Every file in a folder, by name (to check that nothing half-written was left behind).
pub fn files_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .map(|rd| rd.filter_map(|e| e.ok()).map(|e| e.file_name().to_string_lossy().into_owned()).collect())
        .unwrap_or_default();
    names.sort();
    names
}

/// Runs `chiaro` with `args` and checks the bad-input contract: exit 2, nothing on stdout, one
/// line on stderr that contains `needle`.
/// A run that failed cleanly: exit 2, one line on stderr containing `needle`, and in `dir`
/// exactly the files `keep` (nothing half-written left behind).
pub fn assert_clean_failure(out: &std::process::Output, needle: &str, dir: &Path, keep: &[&str]) {
    let err = stderr(out);
    assert_eq!(code(out), 2, "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "not one line: {err:?}");
    assert!(err.contains(needle), "{err:?} does not name {needle:?}");
    assert_eq!(files_in(dir), keep, "nothing else left behind");
}

pub fn assert_bad_input(args: &[&str], needle: &str) {
    let out = chiaro(args);
    assert_eq!(code(&out), 2, "{args:?}: {}", stderr(&out));
    assert!(stdout(&out).is_empty(), "{args:?} wrote to stdout: {}", stdout(&out));
    let err = stderr(&out);
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: not one line: {err}");
    assert!(err.contains(needle), "{args:?}: {err:?} does not name {needle:?}");
}

/// A bilevel PNG's rows, `#` for on (255) and `.` for off.
pub fn bilevel_rows(path: &Path) -> Vec<String> {
    let img = image::open(path).expect("a PNG").to_luma8();
    (0..img.height())
        .map(|y| (0..img.width()).map(|x| if img.get_pixel(x, y).0[0] == 255 { '#' } else { '.' }).collect())
        .collect()
}
