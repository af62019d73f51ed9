//! Halftoning: the patterns are nested and free of stripes where their count allows (but the
//! documented 3×3 level 4), every method keeps the mean intensity it promises, error diffusion conserves the total up to the border, and
//! tracing never changes an output.

use crate::config;
use chiaro::shade::dither::BayerSize;
use chiaro::shade::halftone::{self, CellSize, Layout, is_on, level};
use chiaro::shade::{BilevelMethod, GreyImage};
use chiaro::trace::{HalftoneStep, NoTrace, Recorder, Step};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

fn grey_image(max_side: usize) -> impl Strategy<Value = GreyImage> {
    (1..=max_side, 1..=max_side).prop_flat_map(|(w, h)| {
        proptest::collection::vec(0.0f64..=1.0, w * h)
            .prop_map(move |pixels| GreyImage::new(w, h, pixels).expect("values in [0, 1]"))
    })
}

fn method() -> impl Strategy<Value = BilevelMethod> {
    proptest::sample::select(BilevelMethod::ALL.to_vec())
}

#[test]
fn patterns_are_nested_and_level_k_has_k_pixels_on() {
    for cell in [CellSize::Two, CellSize::Three] {
        let n = cell.n();
        for k in 0..cell.levels() {
            let on = (0..n * n).filter(|&i| is_on(cell, k, i % n, i / n)).count();
            assert_eq!(on, k, "{cell:?} level {k}");
            for i in 0..n * n {
                if is_on(cell, k, i % n, i / n) {
                    assert!(
                        is_on(cell, k + 1, i % n, i / n),
                        "{cell:?}: pixel {i} on at {k}, off at {}",
                        k + 1
                    );
                }
            }
        }
    }
}

/// The criterion of the module docs: tile a flat area with a level's pattern; a stripe is a
/// whole row, column, diagonal or anti-diagonal entirely on beside a parallel one entirely off.
/// Wherever some pattern with the level's count of pixels has no stripe, the classic one must
/// have none, except the one failure of Hearn & Baker's 3×3 order, at level 4, written out
/// here by hand: the diagonal (1, 0), (2, 1), (0, 2) on and (2, 0), (0, 1), (1, 2) off.
#[test]
fn no_level_draws_a_stripe_in_a_flat_area_where_its_count_allows_none_but_the_3x3_level_4() {
    use halftone::{LineFamily, Stripe, stripe_avoidable, stripes};
    let mut failures = Vec::new();
    for cell in [CellSize::Two, CellSize::Three] {
        for k in 0..cell.levels() {
            let found = stripes(cell, k);
            if !found.is_empty() && stripe_avoidable(cell, k) {
                failures.push((cell, k, found));
            }
        }
    }
    let diagonal = Stripe { family: LineFamily::Diagonals, full: 1, empty: 2 };
    assert_eq!(failures, [(CellSize::Three, 4, vec![diagonal])]);
    let on: Vec<_> = LineFamily::Diagonals.line(3, 1).collect();
    assert!(on.iter().all(|&(x, y)| is_on(CellSize::Three, 4, x, y)), "{on:?}");
    // The 2×2 level 2 has a stripe, but so has every two-pixel pattern of a 2×2 cell.
    assert!(!stripes(CellSize::Two, 2).is_empty() && !stripe_avoidable(CellSize::Two, 2));
    // The bar is not trivial: at the 3×3 levels 3 to 6 some patterns have stripes, some not.
    for k in 3..=6 {
        assert!(stripe_avoidable(CellSize::Three, k), "level {k}");
    }
}

/// The same criterion on the tiled image itself (not the cell's wrapped lines): in a 12×12
/// flat area of each level, look for a whole row, column or diagonal of the image entirely on
/// beside a parallel one entirely off; the image and the cell analysis agree.
#[test]
fn a_large_flat_area_shows_a_stripe_exactly_where_the_cell_analysis_says() {
    use halftone::stripes;
    for cell in [CellSize::Two, CellSize::Three] {
        for k in 0..cell.levels() {
            let n = cell.n();
            // An intensity in the middle of level k's interval.
            let i = (k as f64 + 0.5) / cell.levels() as f64;
            let side = 12 / n;
            let out = halftone::halftone(&GreyImage::flat(side, side, i), cell, Layout::Grow, &mut NoTrace);
            assert_eq!(out.width(), 12);
            let at = |x: i64, y: i64| out.get(x.rem_euclid(12) as usize, y.rem_euclid(12) as usize);
            let whole = |f: &dyn Fn(i64) -> (i64, i64), want: bool| {
                (0..12).all(|t| {
                    let (x, y) = f(t);
                    at(x, y) == want
                })
            };
            let mut image_stripe = false;
            for (dx, dy) in [(1i64, 0i64), (0, 1), (1, 1), (1, -1)] {
                // Lines through the left column (and the top row for the columns).
                let starts: Vec<(i64, i64)> = if dx == 0 {
                    (0..12).map(|x| (x, 0)).collect()
                } else {
                    (0..12).map(|y| (0, y)).collect()
                };
                let full = starts.iter().any(|&(x0, y0)| whole(&|t| (x0 + dx * t, y0 + dy * t), true));
                let empty = starts.iter().any(|&(x0, y0)| whole(&|t| (x0 + dx * t, y0 + dy * t), false));
                image_stripe |= full && empty;
            }
            assert_eq!(image_stripe, !stripes(cell, k).is_empty(), "{cell:?} level {k}");
        }
    }
}

proptest! {
    #![proptest_config(config(64))]

    #[test]
    fn level_is_monotone_and_matches_the_notes_intervals(i in 0.0f64..=1.0) {
        for cell in [CellSize::Two, CellSize::Three] {
            let k = level(i, cell);
            let l = cell.levels() as f64;
            prop_assert!(k < cell.levels());
            prop_assert!(k as f64 / l <= i, "{i} level {k}");
            prop_assert!(i < (k + 1) as f64 / l || k == cell.levels() - 1, "{i} level {k}");
            prop_assert!(level(i, cell) <= level((i + 1e-3).min(1.0), cell));
        }
    }

    #[test]
    fn grown_patterns_keep_each_cells_mean_within_the_level_width(img in grey_image(6)) {
        // Level k shows k/n² for k/levels ≤ I < (k+1)/levels: off by at most 0.2 (2×2) or 0.1 (3×3).
        for (cell, bound) in [(CellSize::Two, 0.2), (CellSize::Three, 0.1)] {
            let n = cell.n();
            let out = halftone::halftone(&img, cell, Layout::Grow, &mut NoTrace);
            prop_assert_eq!((out.width(), out.height()), (img.width() * n, img.height() * n));
            for y in 0..img.height() {
                for x in 0..img.width() {
                    let on = (0..n * n).filter(|&i| out.get(x * n + i % n, y * n + i / n)).count();
                    let shown = on as f64 / (n * n) as f64;
                    prop_assert!((shown - img.get(x, y)).abs() <= bound + 1e-12, "{cell:?} at ({x}, {y})");
                }
            }
        }
    }

    #[test]
    fn bayer_keeps_the_mean_of_a_flat_tile_within_half_a_level(i in 0.0f64..=1.0) {
        for size in [BayerSize::Two, BayerSize::Four, BayerSize::Eight] {
            let n = size.n();
            let img = GreyImage::flat(n, n, i);
            let out = chiaro::shade::dither::dither(&img, size, &mut NoTrace);
            prop_assert!((out.mean() - i).abs() <= 0.5 / (n * n) as f64 + 1e-12, "{size:?} at {i}");
        }
    }

    #[test]
    fn error_diffusion_conserves_total_intensity_up_to_the_border(img in grey_image(12)) {
        let mut rec = Recorder::new();
        let out = chiaro::shade::error_diffusion::floyd_steinberg(&img, &mut rec);
        let lost: f64 = rec
            .steps()
            .iter()
            .filter_map(|s| match s {
                Step::Halftone(HalftoneStep::Share { amount, inside: false, .. }) => Some(*amount),
                _ => None,
            })
            .sum();
        let total_in: f64 = img.pixels().iter().sum();
        let total_out = out.count_on() as f64;
        prop_assert!((total_in - total_out - lost).abs() < 1e-9, "in {total_in}, out {total_out}, lost {lost}");
        // Only the last row and the two edge columns lose error, and each share is below 1.
        prop_assert!(lost.abs() <= (2 * img.height() + img.width()) as f64);
    }

    #[test]
    fn every_method_is_the_same_traced_and_untraced(img in grey_image(9), m in method(), same in any::<bool>()) {
        let layout = if same { Layout::SameSize } else { Layout::Grow };
        let untraced = m.apply(&img, layout, &mut NoTrace);
        let mut rec = Recorder::new();
        let traced = m.apply(&img, layout, &mut rec);
        prop_assert_eq!(&untraced, &traced);
        let s = m.scale(layout);
        prop_assert_eq!((untraced.width(), untraced.height()), (img.width() * s, img.height() * s));
        // The trace tells the output: every output pixel is told once, as it is.
        let mut told = vec![0u32; untraced.width() * untraced.height()];
        let mut tell = |x: usize, y: usize, on: bool| -> Result<(), TestCaseError> {
            prop_assert!(x < untraced.width() && y < untraced.height(), "({}, {}) off the image", x, y);
            prop_assert_eq!(untraced.get(x, y), on, "pixel ({}, {})", x, y);
            told[y * untraced.width() + x] += 1;
            Ok(())
        };
        for step in rec.steps() {
            match step {
                Step::Halftone(HalftoneStep::Threshold { x, y, on, .. } | HalftoneStep::Quantise { x, y, on, .. }) => {
                    tell(*x, *y, *on)?
                }
                Step::Halftone(HalftoneStep::Cell { x, y, pattern, .. }) => {
                    for (r, row) in pattern.iter().enumerate() {
                        for (c, ch) in row.chars().enumerate() {
                            tell(x + c, y + r, ch == '#')?;
                        }
                    }
                }
                _ => {}
            }
        }
        prop_assert!(told.iter().all(|&n| n == 1), "{:?}", told);
    }

    #[test]
    fn same_size_patterns_keep_each_full_cells_mean(img in grey_image(9)) {
        for (cell, bound) in [(CellSize::Two, 0.2), (CellSize::Three, 0.1)] {
            let n = cell.n();
            let out = halftone::halftone(&img, cell, Layout::SameSize, &mut NoTrace);
            for y0 in (0..img.height().saturating_sub(n - 1)).step_by(n) {
                for x0 in (0..img.width().saturating_sub(n - 1)).step_by(n) {
                    let (mut g, mut b) = (0.0, 0.0);
                    for i in 0..n * n {
                        g += img.get(x0 + i % n, y0 + i / n);
                        b += if out.get(x0 + i % n, y0 + i / n) { 1.0 } else { 0.0 };
                    }
                    let nn = (n * n) as f64;
                    prop_assert!((b / nn - g / nn).abs() <= bound + 1e-12);
                }
            }
        }
    }
}

#[test]
fn floyd_steinberg_matches_the_image_crates_dither_in_the_mean() {
    // Cross-check with `image::imageops::dither` (integer arithmetic, its own rounding): the
    // pixels may differ, the intensity kept must agree closely on a smooth ramp.
    let (w, h) = (64usize, 32usize);
    let grey = GreyImage::from_fn(w, h, |x, _| (x as f64 * 4.0).round() / 255.0).unwrap();
    let ours = chiaro::shade::error_diffusion::floyd_steinberg(&grey, &mut NoTrace);
    let mut theirs = image::GrayImage::from_fn(w as u32, h as u32, |x, _| image::Luma([(x * 4) as u8]));
    image::imageops::dither(&mut theirs, &image::imageops::BiLevel);
    let theirs_on = theirs.pixels().filter(|p| p.0[0] == 255).count();
    let diff = (ours.count_on() as f64 - theirs_on as f64).abs() / (w * h) as f64;
    assert!(diff < 0.01, "ours {} on, image crate {theirs_on} on", ours.count_on());
    assert!((ours.mean() - grey.mean()).abs() < 0.01);
}
