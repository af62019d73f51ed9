//! The CIE diagram: purity in [0, 1] inside the locus; the colour on the segment from white to
//! its boundary point; XYZ → xyY → XYZ; a spectral colour of λ (380–690 nm) has dominant
//! wavelength λ to 0.05 nm and purity 1; bisection and the linear search agree; complements
//! mix to white; gamut weights; RGB ↔ XYZ.

use chiaro::colour::cie::{
    self, Boundary, Dominance, Gamut, Method, RgbSystem, WhitePoint, Xyy, dominant_wavelength_with, locus,
};
use chiaro::trace::{NoTrace, Recorder};
use glam::{DVec2, DVec3};
use proptest::prelude::*;

use crate::config;

fn white() -> impl Strategy<Value = WhitePoint> {
    prop_oneof![
        Just(WhitePoint::C),
        Just(WhitePoint::D65),
        Just(WhitePoint::E),
        (0.25f64..0.4, 0.25f64..0.4).prop_map(|(x, y)| WhitePoint::custom(x, y).expect("inside")),
    ]
}

/// Any chromaticity: x, y in [0, 1] with x + y ≤ 1 (the upper triangle folded onto the lower).
fn chromaticity() -> impl Strategy<Value = DVec2> {
    (0.0f64..1.0, 0.0f64..1.0)
        .prop_map(|(x, y)| if x + y > 1.0 { DVec2::new(1.0 - x, 1.0 - y) } else { DVec2::new(x, y) })
}

/// A point of the locus polyline: a wavelength in 360–699 nm and its point.
fn locus_point() -> impl Strategy<Value = (f64, DVec2)> {
    (360.0f64..699.0).prop_map(|w| (w, locus::locus_at(w).expect("in the table")))
}

/// The boundary point a dominance answer names.
fn boundary_point(d: &Dominance) -> Option<DVec2> {
    match *d {
        Dominance::White => None,
        Dominance::Dominant { locus_point, .. } => Some(locus_point),
        Dominance::Complementary { purple_point, .. } => Some(purple_point),
    }
}

proptest! {
    #![proptest_config(config(256))]

    /// A mixture of white and a locus point, f of the way: purity f (so in [0, 1]), the
    /// locus point's wavelength, and the same answer traced or not.
    #[test]
    fn purity_of_a_mixture_inside_the_locus(w in white(), (lambda, p) in locus_point(), f in 0.001f64..1.0) {
        let c = w.xy() + f * (p - w.xy());
        let d = cie::dominant_wavelength(c, w, &mut NoTrace).unwrap();
        prop_assert!((0.0..=1.0 + 1e-9).contains(&d.purity()), "{d:?}");
        prop_assert!((d.purity() - f).abs() < 1e-9, "purity {} for f {f}", d.purity());
        prop_assert!(!d.outside_locus());
        if let Dominance::Dominant { wavelength_nm, .. } = d {
            prop_assert!((wavelength_nm - lambda).abs() < 1e-6, "{wavelength_nm} for {lambda}");
        } else {
            prop_assert!(false, "{d:?}");
        }
        let mut r = Recorder::new();
        prop_assert_eq!(cie::dominant_wavelength(c, w, &mut r).unwrap(), d);
    }

    /// Any chromaticity: the colour lies on the ray from white through its boundary point, at
    /// the fraction `purity` of the way; purity ≤ 1 exactly for the visible colours.
    #[test]
    fn colour_lies_on_the_segment_from_white_to_its_boundary_point(w in white(), c in chromaticity()) {
        let d = cie::dominant_wavelength(c, w, &mut NoTrace).unwrap();
        let Some(b) = boundary_point(&d) else { return Ok(()) };
        let expected = w.xy() + d.purity() * (b - w.xy());
        prop_assert!(expected.distance(c) < 1e-9, "{c} vs {expected}: {d:?}");
        prop_assert!(d.purity().is_finite() && d.purity() > 0.0);
        prop_assert_eq!(cie::is_visible(c), d.purity() <= 1.0 + 1e-9, "{} {:?}", c, d);
    }

    /// XYZ → xyY → XYZ.
    #[test]
    fn xyz_round_trips_through_xyy(x in 0.0f64..2.0, y in 1e-6f64..2.0, z in 0.0f64..2.0) {
        let xyz = DVec3::new(x, y, z);
        let c = cie::xyz_to_xyy(xyz, &mut NoTrace).unwrap();
        // The notes' closed form: x = X / (X + Y + Z), y = Y / (X + Y + Z), and Y kept.
        let sum = x + y + z;
        prop_assert!((c.x - x / sum).abs() <= 1e-15 && (c.y - y / sum).abs() <= 1e-15, "{xyz}: {c:?}");
        prop_assert_eq!(c.luminance, y);
        let back = cie::xyy_to_xyz(Xyy { x: c.x, y: c.y, luminance: c.luminance }, &mut NoTrace).unwrap();
        prop_assert!((back - xyz).abs().max_element() < 1e-9 * (1.0 + xyz.max_element() / y), "{xyz} -> {back}");
    }

    /// Light of one wavelength λ (its colour-matching functions interpolated between the 1 nm
    /// rows, not the polyline) has dominant wavelength λ to 0.05 nm and purity 1.
    #[test]
    fn spectral_colour_has_its_own_wavelength_and_purity_one(w in white(), lambda in 380.0f64..690.0) {
        let c = locus::spectral_chromaticity(lambda).unwrap();
        let d = cie::dominant_wavelength(c, w, &mut NoTrace).unwrap();
        let got = d.wavelength_nm().unwrap();
        prop_assert!((got - lambda).abs() < 0.05, "{got} for {lambda}");
        prop_assert!((d.purity() - 1.0).abs() < 1e-4, "purity {}", d.purity());
        prop_assert_eq!(d.kind(), "dominant");
    }

    /// The bisection and the linear search give the same answer.
    #[test]
    fn bisection_agrees_with_the_linear_search(w in white(), c in chromaticity()) {
        let a = dominant_wavelength_with(c, w, Method::Bisection, &mut NoTrace).unwrap();
        let b = dominant_wavelength_with(c, w, Method::Linear, &mut NoTrace).unwrap();
        prop_assert_eq!(a.kind(), b.kind());
        prop_assert!((a.purity() - b.purity()).abs() < 1e-9, "{a:?} {b:?}");
        prop_assert!((a.wavelength_nm().unwrap_or(0.0) - b.wavelength_nm().unwrap_or(0.0)).abs() < 1e-6, "{a:?} {b:?}");
    }

    /// A colour and its complement mix to white in the proportions given, and white lies
    /// between them.
    #[test]
    fn complements_mix_to_white(w in white(), (_, p) in locus_point(), f in 0.05f64..1.0) {
        let c = w.xy() + f * (p - w.xy());
        let k = cie::complement(c, w, &mut NoTrace).unwrap();
        let mixed = k.proportions[0] * c + k.proportions[1] * k.point;
        prop_assert!(mixed.distance(w.xy()) < 1e-9, "{mixed} vs {}", w.xy());
        prop_assert!(k.proportions.iter().all(|&q| (0.0..=1.0).contains(&q)));
        if let Boundary::Spectral { wavelength_nm, .. } = k.boundary {
            prop_assert!((360.0..=699.0).contains(&wavelength_nm));
        }
    }

    /// Barycentric weights sum to 1 and reproduce the point; a mixture of the primaries is in
    /// the gamut.
    #[test]
    fn gamut_weights(g in prop_oneof![Just(Gamut::NTSC), Just(Gamut::CIE_RGB)], a in 0.0f64..1.0, b in 0.0f64..1.0, c in 0.0f64..1.0) {
        prop_assume!(a + b + c > 1e-3);
        let s = a + b + c;
        let p = (a * g.red + b * g.green + c * g.blue) / s;
        prop_assert!(g.contains(p, &mut NoTrace));
        let wts = g.weights(p);
        prop_assert!((wts.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        prop_assert!((wts[0] - a / s).abs() < 1e-9 && (wts[1] - b / s).abs() < 1e-9);
    }

    /// RGB → XYZ → RGB in both systems; the grey R = G = B has no hue.
    #[test]
    fn rgb_round_trips_through_xyz(s in prop_oneof![Just(RgbSystem::NTSC), Just(RgbSystem::CIE_RGB)], r in 0.0f64..1.0, g in 0.0f64..1.0, b in 0.0f64..1.0) {
        let rgb = DVec3::new(r, g, b);
        let xyz = s.rgb_to_xyz(rgb).unwrap();
        let back = s.xyz_to_rgb(xyz, &mut NoTrace).unwrap();
        prop_assert!((back - rgb).abs().max_element() < 1e-12);
        prop_assume!(r > 1e-3);
        let grey = cie::properties_of_rgb(DVec3::splat(r), s, &mut NoTrace).unwrap();
        prop_assert_eq!(grey.hue, Dominance::White);
    }
}

/// Regression: a ray into the red corner must not pick a segment of the 699–830 nm fold; the
/// locus ends at 699 nm and every answer there is 699 nm, dominant or purple, never beyond.
#[test]
fn the_red_corner_never_reports_the_fold() {
    let end = locus::spectral_locus().last().unwrap().xy;
    for k in 1..=100 {
        let f = k as f64 / 100.0;
        let d = cie::dominant_wavelength(
            WhitePoint::C.xy() + f * (end - WhitePoint::C.xy()),
            WhitePoint::C,
            &mut NoTrace,
        )
        .unwrap();
        let w = d.wavelength_nm().unwrap();
        assert!(w <= 699.0 + 1e-9, "{w}");
    }
}
