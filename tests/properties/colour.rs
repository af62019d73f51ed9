//! The colour models: round trips, hue periodicity, CMY's involution, YIQ's inverse, and no NaN
//! anywhere on the closed unit cube (its faces, edges and corners drawn on purpose).
//!
//! Round trips from a hue model back to itself are compared where the coordinates mean
//! something, and weighted by how much they move the colour: a hue error Δh moves RGB by about
//! chroma × Δh / 60°, an HSV saturation error Δs by V × Δs. Unweighted, a hue of a colour with
//! chroma 1e-9 is defined only to about 1e-5°, which no formula can beat.

use chiaro::colour::{
    self, Cmy, Hls, Hsv, HueOrigin, Model, Rgb, Yiq, YiqMatrix, complement_hsv, complement_rgb, wrap_degrees,
};
use chiaro::trace::{NoTrace, Recorder};
use proptest::prelude::*;

use crate::config;

const TOL: f64 = 1e-12;

/// One component of the closed unit interval, with its ends and their neighbours drawn often
/// so that faces (one component 0 or 1), edges (two) and corners (three) are all covered.
fn unit() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => 0.0..=1.0f64,
        1 => Just(0.0),
        1 => Just(1.0),
        1 => Just(1e-17),
        1 => Just(0.9999999999999999),
        1 => 0.0..1e-9f64,
        1 => (0.0..1e-9f64).prop_map(|e| 1.0 - e),
        1 => Just(0.5),
    ]
}

fn rgb() -> impl Strategy<Value = Rgb> {
    (unit(), unit(), unit()).prop_map(|(r, g, b)| Rgb::new(r, g, b))
}

/// A hue anywhere on the circle, with the ends of [0, 360) drawn often.
fn hue() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => 0.0..360.0f64,
        1 => Just(0.0),
        1 => Just(f64::from_bits(360f64.to_bits() - 1)),
        1 => (0.0..1e-9f64).prop_map(|e| 360.0 - e),
        1 => prop::sample::select(vec![60.0, 120.0, 180.0, 240.0, 300.0]),
    ]
}

fn hue_models() -> [Model; 3] {
    [Model::Hsv, Model::Hls, Model::HlsTektronix]
}

fn assert_close(a: [f64; 3], b: [f64; 3], tol: f64, what: &str) -> Result<(), TestCaseError> {
    for k in 0..3 {
        prop_assert!((a[k] - b[k]).abs() <= tol, "{what}: {a:?} vs {b:?} (component {k})");
    }
    Ok(())
}

/// The distance of two hues on the circle, in degrees.
fn circle(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}

/// Every output of a conversion from RGB is finite, in range, hue in [0, 360).
fn assert_in_range(m: Model, v: [f64; 3]) -> Result<(), TestCaseError> {
    prop_assert!(v.iter().all(|x| x.is_finite()), "{m}: {v:?} is not finite");
    let checked = m.check(v).map_err(|e| TestCaseError::fail(format!("{m}: {v:?}: {e}")))?;
    if matches!(m, Model::Hsv | Model::Hls | Model::HlsTektronix) {
        prop_assert!((0.0..360.0).contains(&v[0]), "{m}: hue {} not in [0, 360)", v[0]);
        prop_assert_eq!(checked[0], v[0]);
    }
    Ok(())
}

/// Hue (degrees), HSV's S and V, HLS's L and S of an RGB colour by the closed forms of Smith's
/// hexcone (Foley et al. §13.3), written apart from `src/colour`.
fn closed_forms(c: Rgb) -> (f64, [f64; 2], [f64; 2]) {
    let [r, g, b] = c.to_array();
    let (max, min) = (r.max(g).max(b), r.min(g).min(b));
    let delta = max - min;
    let hue = if delta == 0.0 {
        0.0
    } else if max == r {
        (60.0 * (g - b) / delta).rem_euclid(360.0)
    } else if max == g {
        60.0 * ((b - r) / delta + 2.0)
    } else {
        60.0 * ((r - g) / delta + 4.0)
    };
    let hsv_s = if max == 0.0 { 0.0 } else { delta / max };
    let l = (max + min) / 2.0;
    let hls_s = if delta == 0.0 {
        0.0
    } else if l <= 0.5 {
        delta / (max + min)
    } else {
        delta / (2.0 - max - min)
    };
    (hue, [hsv_s, max], [l, hls_s])
}

proptest! {
    #![proptest_config(config(256))]

    /// RGB → HSV, HLS (both origins) and CMY against the closed forms: the hue weighted by the
    /// chroma (see the module doc), Tektronix's 120° further round, CMY = 1 − RGB.
    #[test]
    fn conversions_from_rgb_are_the_closed_forms(c in rgb()) {
        let (hue, [s, v], [l, hs]) = closed_forms(c);
        let chroma = c.to_array().iter().cloned().fold(0.0, f64::max) - c.to_array().iter().cloned().fold(1.0, f64::min);
        let hsv = Model::Hsv.from_rgb(c, &mut NoTrace);
        prop_assert!((hsv[1] - s).abs() * v <= TOL && (hsv[2] - v).abs() <= TOL, "{hsv:?}: S {s}, V {v}");
        for (m, turn) in [(Model::Hsv, 0.0), (Model::Hls, 0.0), (Model::HlsTektronix, 120.0)] {
            let got = m.from_rgb(c, &mut NoTrace)[0];
            let want = if chroma == 0.0 { 0.0 } else { (hue + turn).rem_euclid(360.0) };
            prop_assert!(circle(got, want) / 60.0 * chroma <= TOL, "{m}: hue {got}, closed form {want}");
        }
        let hls = Model::Hls.from_rgb(c, &mut NoTrace);
        prop_assert!((hls[1] - l).abs() <= TOL && (hls[2] - hs).abs() * l.min(1.0 - l) <= TOL, "{hls:?}: L {l}, S {hs}");
        let [r, g, b] = c.to_array();
        assert_close(Model::Cmy.from_rgb(c, &mut NoTrace), [1.0 - r, 1.0 - g, 1.0 - b], 0.0, "CMY")?;
    }

    /// RGB → M → RGB to 1e-12 for every model, never NaN, always in range, and the same with
    /// and without a trace.
    #[test]
    fn rgb_round_trips_through_every_model(c in rgb()) {
        for m in Model::ALL {
            let v = m.from_rgb(c, &mut NoTrace);
            assert_in_range(m, v)?;
            let mut rec = Recorder::new();
            prop_assert_eq!(m.from_rgb(c, &mut rec), v, "{} traced", m);
            let back = m.try_to_rgb(v, &mut NoTrace).map_err(|e| TestCaseError::fail(format!("{m}: {e}")))?;
            assert_close(back.to_array(), c.to_array(), TOL, m.name())?;
        }
    }

    /// HSV → RGB → HSV: V to 1e-12, S weighted by V, the hue on the circle weighted by the
    /// chroma V·S (see the module doc); the greys give S = 0 and hue 0.
    #[test]
    fn hsv_round_trips_where_its_coordinates_are_defined(h in hue(), s in unit(), v in unit()) {
        let c = Hsv::new(h, s, v).to_rgb(&mut NoTrace);
        prop_assert!(c.is_in_cube(), "{c:?}");
        let back = Hsv::from_rgb(c, &mut NoTrace);
        prop_assert!((back.v - v).abs() <= TOL);
        prop_assert!((back.s - s).abs() * v <= TOL, "S {} vs {s}", back.s);
        prop_assert!(circle(back.h, h) / 60.0 * (v * s) <= TOL, "H {} vs {h}", back.h);
        if s == 0.0 || v == 0.0 {
            prop_assert_eq!((back.h, back.s), (0.0, 0.0));
        }
    }

    /// HLS → RGB → HLS, both hue origins: L to 1e-12, S weighted by min(L, 1 − L), the hue by
    /// the chroma max − min.
    #[test]
    fn hls_round_trips_where_its_coordinates_are_defined(h in hue(), l in unit(), s in unit(), tek in any::<bool>()) {
        let origin = if tek { HueOrigin::Tektronix } else { HueOrigin::Standard };
        let c = Hls::new(h, l, s).to_rgb(origin, &mut NoTrace);
        prop_assert!(c.is_in_cube(), "{c:?}");
        let back = Hls::from_rgb(c, origin, &mut NoTrace);
        let arm = l.min(1.0 - l);
        prop_assert!((back.l - l).abs() <= TOL, "L {} vs {l}", back.l);
        prop_assert!((back.s - s).abs() * arm <= TOL, "S {} vs {s}", back.s);
        prop_assert!(circle(back.h, h) / 60.0 * (2.0 * arm * s) <= TOL, "H {} vs {h}", back.h);
    }

    /// A hue and the same hue plus any number of turns give the same colour.
    #[test]
    fn hue_is_periodic(h in hue(), a in unit(), b in unit(), turns in -3i32..=3) {
        let turned = h + 360.0 * f64::from(turns);
        for m in hue_models() {
            let one = m.to_rgb([h, a, b], &mut NoTrace).to_array();
            let other = m.to_rgb([turned, a, b], &mut NoTrace).to_array();
            assert_close(one, other, TOL, m.name())?;
        }
        prop_assert!(circle(wrap_degrees(turned), h) <= 1e-10);
    }

    /// CMY of CMY is the colour itself: (1, 1, 1) − ((1, 1, 1) − c) = c, to one rounding.
    #[test]
    fn cmy_is_an_involution(c in rgb()) {
        let inks = Cmy::from_rgb(c, &mut NoTrace);
        let twice = Cmy::from_rgb(Rgb::from_array(inks.to_array()), &mut NoTrace);
        assert_close(twice.to_array(), c.to_array(), f64::EPSILON, "CMY twice")?;
        assert_close(inks.to_rgb(&mut NoTrace).to_array(), c.to_array(), f64::EPSILON, "CMY back")?;
    }

    /// YIQ's inverse undoes it, for both matrices, and the YIQ of a colour of the cube is in
    /// the box the command line accepts.
    #[test]
    fn yiq_inverse_undoes_the_matrix(c in rgb()) {
        for m in [YiqMatrix::NTSC_FOLEY, YiqMatrix::COLOUR_SCIENCE] {
            let yiq = Yiq::from_rgb_with(&m, c, &mut NoTrace);
            assert_close(yiq.to_rgb_with(&m, &mut NoTrace).to_array(), c.to_array(), TOL, "YIQ")?;
        }
        prop_assert!(Model::Yiq.check(Yiq::from_rgb(c, &mut NoTrace).to_array()).is_ok());
    }

    /// Complements: RGB's adds to white; HSV's turned twice is the colour again; on the pure
    /// hues the two agree.
    #[test]
    fn complements_add_to_white_and_turn_back(c in rgb(), h in hue()) {
        let k = complement_rgb(c, &mut NoTrace);
        assert_close([c.r + k.r, c.g + k.g, c.b + k.b], [1.0; 3], f64::EPSILON, "c + complement")?;
        let hsv = Hsv::new(wrap_degrees(h), 0.5, 0.5);
        let twice = complement_hsv(complement_hsv(hsv, &mut NoTrace), &mut NoTrace);
        prop_assert!(circle(twice.h, hsv.h) <= 1e-12);
        let pure = Hsv::new(wrap_degrees(h), 1.0, 1.0);
        let via_hsv = complement_hsv(pure, &mut NoTrace).to_rgb(&mut NoTrace);
        let via_rgb = complement_rgb(pure.to_rgb(&mut NoTrace), &mut NoTrace);
        assert_close(via_hsv.to_array(), via_rgb.to_array(), 1e-12, "pure hue complement")?;
    }

    /// Any model to any other, through RGB, is finite and in range.
    #[test]
    fn convert_between_any_two_models_stays_in_range(c in rgb(), from in 0usize..Model::ALL.len(), to in 0usize..Model::ALL.len()) {
        let (from, to) = (Model::ALL[from], Model::ALL[to]);
        let v = from.from_rgb(c, &mut NoTrace);
        let out = colour::convert(from, to, v, &mut NoTrace).map_err(|e| TestCaseError::fail(e.to_string()))?;
        assert_in_range(to, out)?;
    }
}

/// Regression: (1, 1, 0.9999999999999999) made HLS's S = Δ / (2 − 2L) = 2⁻⁵³ / 0 in libraries
/// that compute S from the rounded L.
#[test]
fn hls_of_near_white_yellow_is_finite() {
    let c = Rgb::new(1.0, 1.0, 0.9999999999999999);
    for origin in [HueOrigin::Standard, HueOrigin::Tektronix] {
        let hls = Hls::from_rgb(c, origin, &mut NoTrace);
        assert!(hls.to_array().iter().all(|x| x.is_finite()), "{hls:?}");
        assert!(hls.s <= 1.0 && (0.0..360.0).contains(&hls.h), "{hls:?}");
    }
}

/// Regression: (1, 0, 1e-17) has hue −6e-16°, and −6e-16 + 360 rounds to 360, outside [0, 360).
#[test]
fn hsv_of_red_with_a_trace_of_blue_has_hue_0() {
    let hsv = Hsv::from_rgb(Rgb::new(1.0, 0.0, 1e-17), &mut NoTrace);
    assert_eq!(hsv.to_array(), [0.0, 1.0, 1.0]);
}

/// Hues a hair below 0 and below 360 are the colour at 0° (red; blue in Tektronix's origin),
/// not NaN, in every hue model.
#[test]
fn hues_just_below_0_and_360_are_the_colour_at_0() {
    for h in [-1e-300, -f64::EPSILON, -1e-12, f64::from_bits(360f64.to_bits() - 1), 360.0 - 1e-12] {
        for m in hue_models() {
            let lightness = if m == Model::Hsv { 1.0 } else { 0.5 };
            let c = m.try_to_rgb([h, lightness, 1.0], &mut NoTrace).unwrap();
            let at_0 = if m == Model::HlsTektronix { [0.0, 0.0, 1.0] } else { [1.0, 0.0, 0.0] };
            for (got, want) in c.to_array().into_iter().zip(at_0) {
                assert!((got - want).abs() <= 1e-12, "{m} at {h}: {c:?}");
            }
        }
        assert!((0.0..360.0).contains(&wrap_degrees(h)), "{h}");
    }
}

/// The `try_` forms name the component that is out of range or not finite.
#[test]
fn try_forms_name_the_bad_component() {
    let e = Hsv::new(0.0, 1.5, 1.0).try_to_rgb(&mut NoTrace).unwrap_err();
    assert_eq!(e.to_string(), "HSV component S = 1.5 is outside [0, 1]");
    let e = Rgb::try_new(0.0, f64::NAN, 0.0).unwrap_err();
    assert_eq!(e.to_string(), "RGB component G is NaN, not a finite number");
    let e = Hls::new(f64::INFINITY, 0.5, 0.5).try_to_rgb(HueOrigin::Standard, &mut NoTrace).unwrap_err();
    assert_eq!(e.to_string(), "HLS component H is inf, not a finite number");
    let e = Yiq::new(0.5, 0.0, -0.6).try_to_rgb(&mut NoTrace).unwrap_err();
    assert_eq!(e.to_string(), "YIQ component Q = -0.6 is outside [-0.523, 0.523]");
}

/// The YIQ inverses are the inverses: M · M⁻¹ is the identity to f64 rounding.
#[test]
fn yiq_matrices_times_their_inverses_are_the_identity() {
    for m in [YiqMatrix::NTSC_FOLEY, YiqMatrix::COLOUR_SCIENCE] {
        for i in 0..3 {
            for j in 0..3 {
                let p: f64 = (0..3).map(|k| m.forward[i][k] * m.inverse[k][j]).sum();
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((p - want).abs() < 1e-15, "{:?} [{i}][{j}] = {p}", m.name);
            }
        }
        // The rewritten rows rely on these sums (exact in decimal).
        let rows = m.forward.map(|r| r.iter().sum::<f64>());
        assert!((rows[0] - 1.0).abs() < 1e-15 && rows[1].abs() < 1e-15 && rows[2].abs() < 1e-15, "{rows:?}");
    }
}
