//! Property tests (proptest). The case count comes from `PROPTEST_CASES` (proptest's own
//! variable; the default here is kept small so `cargo test` stays fast in debug).

mod auto;
mod auto_shading;
mod backface;
mod cie;
mod colour;
mod halftone;
mod light;
mod motion;
mod overlap;
mod painter;
mod raster;
mod render;
mod shade;
mod stability;
mod storage;
mod trace;
mod viewer;
mod zbuffer;

/// A generated input the property does not apply to (an invalid scene): proptest draws
/// another in its place, so `cases` counts the inputs really checked, and the property fails
/// when too many are rejected (proptest's rejection limit).
pub fn rejected() -> proptest::test_runner::TestCaseError {
    proptest::test_runner::TestCaseError::reject("the generated scene is not a valid one")
}

/// The number of cases for a property: `PROPTEST_CASES` when set (the heavy run), else
/// `default` (kept small so that `cargo test` in debug stays fast).
pub fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

/// A property's configuration: [`cases`] cases, and room for rejected inputs in proportion
/// (four per case, at least proptest's default of 1024), so that the heavy run is not stopped
/// by the same share of rejected scenes that the light run allows; a generator that rejects
/// more than four in five still fails.
pub fn config(default: u32) -> proptest::test_runner::Config {
    let cases = cases(default);
    proptest::test_runner::Config {
        max_global_rejects: (4 * cases).max(1024),
        ..proptest::test_runner::Config::with_cases(cases)
    }
}
