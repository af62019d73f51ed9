//! Loading cases from files, with errors as `path:line:col: message`.

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use super::Case;
use crate::ron_io::{LoadError, locate, parse_ron, read_text};
use crate::scene::Scene;

/// Parses the text of a case; `path` is used in errors only.
///
/// # Errors
///
/// [`LoadError`] with the line and column when the text is not RON of a case (an unknown kind or field, a
/// missing field, a value of the wrong type).
pub fn parse_case(text: &str, path: &Path) -> Result<Case, LoadError> {
    parse_ron(text, path)
}

/// Reads and parses one case file.
///
/// # Errors
///
/// [`LoadError`] when the file cannot be read ([`read_text`]) or is not a case
/// ([`parse_case`]).
pub fn load_case(path: &Path) -> Result<Case, LoadError> {
    Ok(load_case_text(path)?.0)
}

/// Reads and parses one case file, keeping its text (to locate a refused input in it,
/// `refusal_position`).
///
/// # Errors
///
/// As [`load_case`].
pub fn load_case_text(path: &Path) -> Result<(Case, String), LoadError> {
    let text = read_text(path)?;
    Ok((parse_case(&text, path)?, text))
}

/// A case's refused input as an error of its file `path` (whose text is `text`): at the line
/// and column of the field a bad scene's error names, when the file writes it.
pub fn refusal(path: &Path, case: &Case, text: &str, message: String) -> LoadError {
    LoadError { path: path.to_owned(), position: refusal_position(case, text), message }
}

/// Where a bad scene's error is in the case's text: `scene.` and the scene's path.
fn refusal_position(case: &Case, text: &str) -> Option<(usize, usize)> {
    let spec = case.scene()?;
    let path = Scene::from_spec(spec).err()?.path_in(spec)?;
    locate(text, &format!("scene.{path}"))
}

/// Every `.ron` file under `root` (or `root` itself if it is not a folder: loading it then says
/// what it is), sorted by path. See [`discover_all`].
///
/// # Errors
///
/// The I/O error of a folder under `root` that cannot be read or resolved.
pub fn discover(root: &Path) -> std::io::Result<Vec<PathBuf>> {
    discover_all(&[root.to_owned()])
}

/// Every `.ron` file under each root, sorted by path, each case once: folders are visited once
/// by their canonical path (so symbolic links that loop, `ln -s . d/a`, end), and a file
/// reached by two paths (a link, or two roots) is kept by the first of them in order.
///
/// # Errors
///
/// The I/O error of a folder that cannot be read or resolved (a root that is not a folder is
/// listed as it is, for loading to say what it is).
pub fn discover_all(roots: &[PathBuf]) -> std::io::Result<Vec<PathBuf>> {
    let mut found = Vec::new();
    let mut seen_dirs = HashSet::new();
    for root in roots {
        if !root.is_dir() {
            found.push(root.to_owned());
            continue;
        }
        let mut pending = vec![root.to_owned()];
        let mut here = Vec::new();
        while let Some(dir) = pending.pop() {
            if !seen_dirs.insert(std::fs::canonicalize(&dir)?) {
                continue;
            }
            for entry in std::fs::read_dir(&dir)? {
                let path = entry?.path();
                if path.is_dir() {
                    pending.push(path);
                } else if path.extension().is_some_and(|e| e == "ron") {
                    here.push(path);
                }
            }
        }
        here.sort();
        found.extend(here);
    }
    // Each case once, by its canonical path (a path that cannot be resolved is kept: loading it
    // names the problem).
    let mut seen_files = HashSet::new();
    found.retain(|path| std::fs::canonicalize(path).map_or(true, |c| seen_files.insert(c)));
    Ok(found)
}
