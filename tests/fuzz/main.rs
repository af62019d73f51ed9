//! The fuzzers (`cargo test -p chiaro-tools --test fuzz`): a differential fuzzer of the
//! hidden-surface methods over hostile scenes (`differential.rs`), a mutational fuzzer of every
//! file loader (`mutation.rs`), and the algorithms' limits as tests (`limits.rs`).
//!
//! The engine is proptest on the stable toolchain (cargo-fuzz needs nightly): its strategies
//! generate the scenes and shrink a failing one; the mutations are drawn from its seeded
//! generator too, so a run is reproducible from its seed. The budget comes from the
//! environment:
//! - `FUZZ_SECONDS`: run until this many seconds have passed (the long run by hand);
//! - else `FUZZ_CASES` inputs per fuzzer (default: a few dozen, seconds in a debug build);
//! - `FUZZ_SEED`: the first seed (default 1, so the default run is the same every time).
//!
//! Each failure is shrunk and written, ready for the corpus, under
//! `target/tmp/fuzz-failures/` (its `source` names the fuzzer and the seed), and the test
//! fails naming the file.

mod differential;
mod limits;
mod mutation;
mod reference;
mod scenes;

use std::path::PathBuf;
use std::time::{Duration, Instant};

/// How long or how many inputs a fuzzer runs, and from which seed.
pub struct Budget {
    pub seed: u64,
    cases: u64,
    until: Option<Instant>,
}

impl Budget {
    /// The budget of a fuzzer whose default case count is `default`.
    pub fn from_env(default: u64) -> Budget {
        let var = |name: &str| std::env::var(name).ok().and_then(|v| v.parse::<u64>().ok());
        Budget {
            seed: var("FUZZ_SEED").unwrap_or(1),
            cases: var("FUZZ_CASES").unwrap_or(default),
            until: var("FUZZ_SECONDS").map(|s| Instant::now() + Duration::from_secs(s)),
        }
    }

    /// The case count (for a proptest config).
    pub fn cases(&self) -> u32 {
        self.cases.min(u64::from(u32::MAX)) as u32
    }

    /// Whether the `done`-th input should still run.
    pub fn more(&self, done: u64) -> bool {
        match self.until {
            Some(t) => Instant::now() < t,
            None => done < self.cases,
        }
    }
}

/// Writes a failing input under `target/tmp/fuzz-failures/` and returns its path.
pub fn write_failure(name: &str, text: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fuzz-failures");
    std::fs::create_dir_all(&dir).expect("the failures' folder");
    let path = dir.join(name);
    std::fs::write(&path, text).expect("the failure written");
    path
}

/// Prints what a long run did (shown with `--nocapture`).
pub fn report(fuzzer: &str, budget: &Budget, inputs: u64, started: Instant) {
    eprintln!(
        "{fuzzer}: {inputs} inputs from seed {} in {:.1} s, no failure",
        budget.seed,
        started.elapsed().as_secs_f64()
    );
}
