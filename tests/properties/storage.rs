//! Depth-buffer and colour storage: quantisation is monotone and within half a step.

use chiaro::colour::{Model, Rgb};
use chiaro::lab::colour_storage::{RoundTrip, Storage};
use chiaro::lab::depth_precision::DepthFormat;
use proptest::prelude::*;

use crate::config;

fn format() -> impl Strategy<Value = DepthFormat> {
    prop_oneof![
        (1u32..=52).prop_map(DepthFormat::Fixed),
        Just(DepthFormat::F32),
        Just(DepthFormat::F64),
        Just(DepthFormat::F32Reversed),
    ]
}

proptest! {
    #![proptest_config(config(256))]

    #[test]
    fn a_stored_depth_never_reverses_the_order_of_two_depths(f in format(), a in 0.0f64..=1.0, b in 0.0f64..=1.0) {
        let (near, far) = if a <= b { (a, b) } else { (b, a) };
        prop_assert!(f.store(near) <= f.store(far), "{:?}: {} → {}, {} → {}", f, near, f.store(near), far, f.store(far));
    }

    #[test]
    fn a_fixed_point_depth_is_within_half_a_step(bits in 1u32..=52, z in 0.0f64..=1.0) {
        let steps = ((1u64 << bits) - 1) as f64;
        let code = DepthFormat::Fixed(bits).store(z);
        prop_assert_eq!(code, code.trunc());
        prop_assert!((code - z * steps).abs() <= 0.5 + 1e-9 * steps, "{} bits: {} → {}", bits, z, code);
    }

    #[test]
    fn a_stored_component_is_within_half_a_step_of_its_value(
        bits in 1u32..=16,
        s in 0.0f64..=1.0,
        v in 0.0f64..=1.0,
        h in -720.0f64..720.0,
    ) {
        let stored = Storage::new(Model::Hsv, bits).store([h, s, v]);
        let step = 1.0 / ((1u32 << bits) - 1) as f64;
        prop_assert!((stored[1] - s).abs() <= step / 2.0 + 1e-12, "S {} → {}", s, stored[1]);
        prop_assert!((stored[2] - v).abs() <= step / 2.0 + 1e-12, "V {} → {}", v, stored[2]);
        // The hue: half of 360/2^bits, measured round the circle.
        let d = (stored[0] - h).rem_euclid(360.0);
        let d = d.min(360.0 - d);
        prop_assert!(d <= 180.0 / f64::from(1u32 << bits) + 1e-9, "H {} → {}", h, stored[0]);
        prop_assert!((0.0..360.0).contains(&stored[0]));
    }

    #[test]
    fn cmy_survives_eight_bit_storage_and_rgb_returns_to_its_level(r in 0u32..256, g in 0u32..256, b in 0u32..256) {
        let c = Rgb::new(f64::from(r) / 255.0, f64::from(g) / 255.0, f64::from(b) / 255.0);
        prop_assert_eq!(RoundTrip::new(Model::Cmy, Some(8)).run(c), c);
        prop_assert_eq!(RoundTrip::new(Model::Rgb, Some(8)).run(c), c);
    }
}
