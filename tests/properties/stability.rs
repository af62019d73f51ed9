//! Stability where methods fail: the bounds that STABILITY.md shows, asserted.

use chiaro::colour::cie::Dominance;
use chiaro::lab::stability::*;

#[test]
fn hue_conversions_are_continuous_across_every_sector_boundary() {
    for eps in [1e-12, 1e-9, 1e-6, 1e-3, 1e-1] {
        let (jump, round_trip) = chiaro::lab::stability::hue_sector_boundary_errors(eps);
        // The hexcone's components change at 1/60 per degree; rounding adds at most 2 ulp/(2ε).
        assert!(jump <= 1.0 / 60.0 + 4.0 * f64::EPSILON / (2.0 * eps), "ε = {eps}: jump {jump}");
        assert!(round_trip < 1e-9, "ε = {eps}: round trip {round_trip}");
    }
}

#[test]
fn near_grey_the_hue_swings_but_rgb_survives_the_round_trip() {
    for eps in [1e-15, 1e-12, 1e-9, 1e-6, 1e-3] {
        let (s, err, spread) = chiaro::lab::stability::near_grey_errors(eps);
        assert!(s <= 2.0 * eps / 0.5 + 1e-15, "ε = {eps}: S = {s}");
        assert!(err <= 2.0 * f64::EPSILON, "ε = {eps}: RGB round trip {err}");
        assert!(spread >= 179.0, "ε = {eps}: six nudges should give opposite hues, spread {spread}");
    }
}

#[test]
fn purity_is_continuous_where_the_answer_flips_to_complementary() {
    let table = dominant_near_purple_line();
    let smallest = &table.rows[0];
    assert!(smallest[1].starts_with("dominant") != smallest[3].starts_with("dominant"), "{smallest:?}");
    let (a, b): (f64, f64) = (smallest[2].parse().unwrap(), smallest[4].parse().unwrap());
    assert!((a - b).abs() < 1e-6, "purity {a} against {b}");
}

#[test]
fn the_red_end_returns_the_wavelength_up_to_699_nm_and_never_nonsense_beyond() {
    use chiaro::colour::cie::locus::spectral_chromaticity;
    use chiaro::colour::cie::{WhitePoint, dominant_wavelength};
    use chiaro::trace::NoTrace;
    for lambda in [680.0, 690.0, 695.0, 699.0, 700.0, 730.0, 780.0, 830.0] {
        let xy = spectral_chromaticity(lambda).unwrap();
        let d = dominant_wavelength(xy, WhitePoint::C, &mut NoTrace).unwrap();
        let Dominance::Dominant { wavelength_nm, purity, .. } = d else { panic!("{lambda}: {d:?}") };
        if lambda <= 699.0 {
            assert!((wavelength_nm - lambda).abs() < 0.05, "{lambda}: {wavelength_nm}");
        } else {
            // Beyond 699 nm the locus has ended: the answer is its red end, 699 nm
            // (698.994-698.999 by a ray cast on the 1 nm polyline, a hand-written check).
            assert!((wavelength_nm - 699.0).abs() < 0.01, "{lambda}: {wavelength_nm}");
        }
        assert!((purity - 1.0).abs() < 1e-3, "{lambda}: purity {purity}");
    }
}

#[test]
fn the_highlight_is_cut_at_the_terminator_and_the_diffuse_term_is_not() {
    let (ndl, diffuse, spec_above) = chiaro::lab::stability::grazing_terms(1e-3, true);
    let (_, diffuse_below, spec_below) = chiaro::lab::stability::grazing_terms(1e-3, false);
    assert!(ndl > 0.0 && diffuse < 1e-4 && diffuse_below == 0.0);
    assert!(spec_above > 0.99, "specular just above the horizon {spec_above}");
    assert_eq!(spec_below, 0.0);
}

#[test]
fn large_exponents_narrow_the_highlight_and_never_give_nan() {
    let mut last = f64::INFINITY;
    for n in [1.0, 10.0, 100.0, 1e3, 1e4, 1e6, 1e9, 1e300] {
        let (half, at_one) = chiaro::lab::stability::highlight_half_width(n);
        assert!(half.is_finite() && at_one.is_finite(), "n = {n}");
        assert!(half < last, "n = {n}: {half} !< {last}");
        last = half;
    }
}

#[test]
fn every_table_has_rows_of_its_width() {
    for table in all_tables() {
        assert!(!table.rows.is_empty(), "{}", table.title);
        assert!(table.rows.iter().all(|r| r.len() == table.columns.len()), "{}", table.title);
        assert!(table.to_markdown().starts_with(&format!("## {}", table.title)));
    }
}

#[test]
fn the_z_buffer_jitter_changes_only_edge_pixels_and_more_with_larger_jitter() {
    let (tiny, tiny_edges) = jitter_change(1e-9);
    let (small, small_edges) = jitter_change(1e-5);
    let (large, _) = jitter_change(1e-3);
    assert!(tiny <= small && small <= large, "{tiny} {small} {large}");
    assert!(tiny < 1e-3, "a 1e-9 jitter changed {tiny} of the pixels");
    assert!(tiny_edges == 1.0 && small_edges == 1.0, "changes off the edges: {tiny_edges} {small_edges}");
    assert!(large > 0.0, "a 1e-3 jitter (0.12 px) should move some edge pixels");
}

#[test]
fn every_method_moves_only_edge_pixels_under_jitter_and_all_three_move_the_same() {
    let jitters: Vec<Jitter> = HiddenMethod::ALL.iter().map(|&m| Jitter::new(m)).collect();
    let mut last = [0.0; 3];
    for eps in JITTERS {
        let changes: Vec<JitterChange> = jitters.iter().map(|j| j.change(eps)).collect();
        for (k, c) in changes.iter().enumerate() {
            let name = jitters[k].method.name();
            assert!(c.changed >= last[k], "{name}, ε = {eps}: {} after {}", c.changed, last[k]);
            last[k] = c.changed;
            assert_eq!(c.on_edges, 1.0, "{name}, ε = {eps}: changes off the edges");
            // The same picture as the z-buffer's, pixel for pixel.
            assert_eq!(c.ids, changes[0].ids, "{name}, ε = {eps}");
        }
        if eps <= 1e-7 {
            assert_eq!(changes[0].changed, 0.0, "ε = {eps} moved no pixel centre across an edge");
        }
    }
    assert!(last[0] > 0.0, "a 1e-3 jitter (0.12 px) should move some edge pixels");
}

#[test]
fn the_painter_splits_every_resolvable_cycle_and_terminates_on_all() {
    for (name, scene) in painter_scenes() {
        let r = painter_run(&scene.unwrap());
        assert!(!r.stats.split_bound_reached && r.stats.splits <= r.bound, "{name}: {r:?}");
        assert_eq!(r.stats.painted, r.polygons + r.stats.splits - r.stats.slivers_dropped, "{name}: {r:?}");
    }
    // The sticks: one cycle, broken by splits, exactly the z-buffer's picture ...
    for tilt in [0.1, 1e-3, 1e-6] {
        let r = painter_run(&cyclic_sticks(tilt).unwrap());
        assert!(r.stats.splits >= 1, "tilt {tilt}: a cycle needs a split: {r:?}");
        assert_eq!(r.differ, 0, "tilt {tilt}: {r:?}");
    }
    // ... until the depth differences fall under the side tolerance (about 1e-7 here): then
    // the sticks count as coplanar, the tie rule orders them and the cycle stays unbroken.
    let r = painter_run(&cyclic_sticks(1e-9).unwrap());
    assert_eq!(r.stats.splits, 0, "{r:?}");
    assert!(r.differ > 0, "{r:?}");
    for slope in [0.5, 1e-3, 1e-6] {
        let r = painter_run(&piercing_pair(slope).unwrap());
        assert_eq!((r.stats.splits, r.differ), (1, 0), "slope {slope}: {r:?}");
    }
}

#[test]
fn warnock_never_subdivides_below_a_pixel_however_many_small_polygons() {
    assert!(small_polygons(3, 0.0, 1).is_err(), "zero-size triangles are refused, not a panic");
    assert!(cyclic_sticks(f64::MAX).is_err() && piercing_pair(f64::INFINITY).is_err());
    for (n, size) in SMALL_POLYGONS {
        let r = warnock_run(&small_polygons(n, size, 11).unwrap());
        assert_eq!(r.bound, 7, "96 × 72 pixels: ⌈log2 96⌉ = 7");
        assert!(r.deepest <= r.bound, "{n} × {size}: {r:?}");
        assert_eq!(r.differ, 0, "{n} × {size}: {r:?}");
    }
}

mod random {
    use chiaro::lab::stability::*;
    use proptest::prelude::*;

    use crate::config;

    proptest! {
        #![proptest_config(config(12))]

        #[test]
        fn the_painter_breaks_cyclic_sticks_of_any_resolvable_tilt(log_tilt in -6.0f64..0.0) {
            let r = painter_run(&cyclic_sticks(10f64.powf(log_tilt)).unwrap());
            prop_assert!(!r.stats.split_bound_reached, "{:?}", r);
            prop_assert!(r.stats.splits >= 1, "{:?}", r);
            prop_assert_eq!(r.differ, 0, "{:?}", r);
        }

        #[test]
        fn warnock_depth_stays_bounded_on_random_small_polygons(
            n in 1usize..600,
            size in 0.05f64..3.0,
            seed in any::<u64>(),
        ) {
            let r = warnock_run(&small_polygons(n, size, seed).unwrap());
            prop_assert!(r.deepest <= r.bound, "{:?}", r);
        }
    }
}
