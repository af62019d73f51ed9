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
mod shade;
mod stability;
mod storage;
mod trace;
mod viewer;
mod zbuffer;

/// The number of cases for a property: `PROPTEST_CASES` when set (the heavy run), else
/// `default` (kept small so that `cargo test` in debug stays fast).
pub fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}
