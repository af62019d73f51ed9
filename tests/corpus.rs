//! Replays every case of `corpus/`, each as a named test: untraced, the output must match;
//! traced, the same output and the expected steps. All failures are listed at the end.
//!
//! Two more tests guard the corpus itself: every family holds at least the cases it had when
//! it was last counted (an empty or mis-discovered corpus fails), and no expected float is
//! within its tolerance of 0 (an expectation the tolerance cannot tell from nothing).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use libtest_mimic::{Arguments, Failed, Trial};

/// The cases per `corpus/<family>/<algorithm>` folder, at least.
const CASES_PER_FOLDER: &[(&str, usize)] = &[
    ("cie/chromaticity", 4),
    ("cie/complement", 2),
    ("cie/dominant", 7),
    ("cie/gamut", 2),
    ("cie/light", 2),
    ("cie/mix", 2),
    ("cie/rgb-system", 2),
    ("cie/spectral", 2),
    ("colour/cmy", 9),
    ("colour/hls", 13),
    ("colour/hls-tektronix", 11),
    ("colour/hsv", 32),
    ("colour/rgb", 6),
    ("colour/yiq", 9),
    ("colour/yiq-colour-science", 3),
    ("halftone/bayer", 3),
    ("halftone/floyd-steinberg", 1),
    ("halftone/patterns", 8),
    ("hidden/auto", 3),
    ("hidden/backface", 4),
    ("hidden/painter", 17),
    ("hidden/warnock", 6),
    ("hidden/zbuffer", 7),
    ("light/distributed", 1),
    ("light/model", 6),
    ("light/model/bad", 4),
    ("light/warn", 3),
    ("motion/geometric", 3),
    ("motion/kinematic", 1),
    ("motion/period", 2),
    ("motion/physical", 4),
    ("motion/procedural", 3),
    ("shade/auto", 3),
    ("shade/gouraud", 3),
    ("shade/phong", 1),
    ("shade/vertex-normal", 1),
];

/// `family/algorithm` of a case file under `corpus`.
fn folder_of(corpus: &Path, file: &Path) -> String {
    let rel = file.strip_prefix(corpus).unwrap_or(file);
    let parts: Vec<String> = rel.iter().map(|p| p.to_string_lossy().into_owned()).collect();
    parts[..parts.len().saturating_sub(1)].join("/")
}

fn count_per_folder(corpus: &Path, files: &[PathBuf]) -> Result<(), Failed> {
    let mut counts: BTreeMap<String, usize> = BTreeMap::new();
    for file in files {
        *counts.entry(folder_of(corpus, file)).or_default() += 1;
    }
    let mut wrong = Vec::new();
    for &(folder, least) in CASES_PER_FOLDER {
        let n = counts.remove(folder).unwrap_or(0);
        if n < least {
            wrong.push(format!("corpus/{folder}: {n} cases found, at least {least} expected"));
        }
    }
    for (folder, n) in counts {
        wrong.push(format!("corpus/{folder}: {n} cases in a folder tests/corpus.rs does not count"));
    }
    if wrong.is_empty() { Ok(()) } else { Err(wrong.join("\n").into()) }
}

fn no_vacuous_expectation(files: &[PathBuf]) -> Result<(), Failed> {
    let mut wrong = Vec::new();
    for file in files {
        let case = chiaro::corpus::load_case(file).map_err(|e| Failed::from(e.to_string()))?;
        for value in case.expected_values() {
            for line in chiaro::corpus::vacuous_expectations(&value, case.tolerance()) {
                wrong.push(format!("{}: {line}", file.display()));
            }
        }
    }
    if wrong.is_empty() { Ok(()) } else { Err(wrong.join("\n").into()) }
}

fn main() {
    let args = Arguments::from_args();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let corpus = root.join("corpus");
    let files = chiaro::corpus::discover(&corpus).expect("the corpus folder is readable");
    let mut trials = vec![
        Trial::test("corpus: the cases per family", {
            let (corpus, files) = (corpus.clone(), files.clone());
            move || count_per_folder(&corpus, &files)
        }),
        Trial::test("corpus: no expected float is within its tolerance of 0", {
            let files = files.clone();
            move || no_vacuous_expectation(&files)
        }),
    ];
    trials.extend(files.into_iter().map(|file| {
        let name = file.strip_prefix(root).unwrap_or(&file).display().to_string();
        Trial::test(name, move || {
            let case = chiaro::corpus::load_case(&file).map_err(|e| Failed::from(e.to_string()))?;
            let verdict = case.replay();
            if verdict.passed() {
                Ok(())
            } else {
                Err(format!("{} ({})\n  {}", file.display(), case.source(), verdict.failures.join("\n  "))
                    .into())
            }
        })
    }));
    libtest_mimic::run(&args, trials).exit();
}
