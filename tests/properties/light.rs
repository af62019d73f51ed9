//! The illumination model: every result within [0, 1] under Clamp and Normalise, never NaN;
//! a light behind the surface changes nothing; Normalise keeps the ratios of the channels; and
//! every light (Warn spotlights with cones and flaps, distributed lights) under every overflow
//! rule gives the notes' formula written out here on its own.

use chiaro::light::{Emitter, Flaps, Intensity, Light, Lights, Material, Overflow};
use chiaro::trace::NoTrace;
use glam::DVec3;
use proptest::prelude::*;

use crate::config;

fn unit() -> impl Strategy<Value = DVec3> {
    (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0)
        .prop_filter("not tiny", |(x, y, z)| x * x + y * y + z * z > 1e-6)
        .prop_map(|(x, y, z)| DVec3::new(x, y, z).normalize())
}

fn rgb() -> impl Strategy<Value = DVec3> {
    (0.0f64..2.0, 0.0f64..2.0, 0.0f64..2.0).prop_map(|(r, g, b)| DVec3::new(r, g, b))
}

fn light() -> impl Strategy<Value = Light> {
    prop_oneof![
        rgb().prop_map(|i| Light::Ambient { intensity: Intensity::Rgb(i) }),
        (unit(), rgb()).prop_map(|(l, i)| Light::Directional { to_light: l, intensity: Intensity::Rgb(i) }),
        (unit(), rgb()).prop_map(|(p, i)| Light::Point { position: 20.0 * p, intensity: Intensity::Rgb(i) }),
        (unit(), unit(), 0.0f64..50.0, rgb(), proptest::option::of(0.0f64..180.0)).prop_map(
            |(p, d, e, i, cone)| {
                Light::Warn {
                    position: 20.0 * p,
                    direction: d,
                    exponent: e,
                    intensity: Intensity::Rgb(i),
                    cone,
                    flaps: None,
                }
            }
        ),
        (unit(), unit(), 0.0f64..50.0, rgb(), proptest::option::of(0.0f64..180.0), flaps()).prop_map(
            |(p, d, e, i, cone, flaps)| Light::Warn {
                position: 20.0 * p,
                direction: d,
                exponent: e,
                intensity: Intensity::Rgb(i),
                cone,
                flaps: Some(flaps),
            }
        ),
        (unit(), unit(), unit(), rgb(), (1u32..4, 1u32..4)).prop_map(|(c, u, v, i, samples)| {
            Light::Distributed {
                emitter: Emitter::Rectangle { corner: 20.0 * c, u: 5.0 * u, v: 5.0 * v, samples },
                intensity: Intensity::Rgb(i),
            }
        }),
    ]
}

/// Flaps: on each axis maybe a pair of planes, lo < hi, about the origin where points are lit.
fn flaps() -> impl Strategy<Value = Flaps> {
    let pair = || proptest::option::of((-2.0f64..1.0, 0.0f64..2.0).prop_map(|(lo, w)| (lo, lo + w)));
    (pair(), pair(), pair()).prop_map(|(x, y, z)| Flaps { x, y, z })
}

fn overflow() -> impl Strategy<Value = Overflow> {
    proptest::sample::select(vec![Overflow::Clamp, Overflow::ClampTerms, Overflow::Normalise, Overflow::Off])
}

/// The notes' model, written out apart from `src/light`: I = ka·Ia·C + Σ Ip·(kd·(N·L)·C +
/// ks·(V·R)^n), R = 2(N·L)N − L, both terms only where N·L > 0 and the specular only where
/// V·R > 0; a Warn spotlight's Ip scaled by cos^n φ (φ from its direction, none beyond its cone
/// or outside its flaps, none behind it); a distributed light the sum over the midpoints of its
/// grid of point sources of Ip / samples each; each term (a distributed light's two sums as
/// one light's) limited to 1 by ClampTerms, the sum clamped, normalised or left as it is.
fn notes_model(
    lights: &[Light],
    v: DVec3,
    overflow: Overflow,
    p: DVec3,
    n: DVec3,
    m: &Material,
    c: DVec3,
) -> DVec3 {
    let limit = |t: DVec3| if overflow == Overflow::ClampTerms { t.min(DVec3::ONE) } else { t };
    let v = v.normalize();
    let ka = m.ka.unwrap_or(m.kd);
    let ia: DVec3 = lights
        .iter()
        .map(|l| if let Light::Ambient { intensity } = l { intensity.rgb() } else { DVec3::ZERO })
        .sum();
    let mut sum = limit(ka * ia * c);
    // One point source's diffuse and specular terms, before limiting.
    let terms = |l: DVec3, ip: DVec3| {
        let nl = n.dot(l);
        if nl <= 0.0 {
            return (DVec3::ZERO, DVec3::ZERO);
        }
        let r = 2.0 * nl * n - l;
        let vr = v.dot(r);
        let spec = if vr > 0.0 && m.ks != 0.0 { m.ks * vr.powf(m.n) } else { 0.0 };
        (ip * m.kd * nl * c, ip * spec)
    };
    for light in lights {
        let (d, s) = match *light {
            Light::Ambient { .. } => continue,
            Light::Directional { to_light, intensity } => terms(to_light.normalize(), intensity.rgb()),
            Light::Point { position, intensity } => {
                terms((position - p).normalize_or_zero(), intensity.rgb())
            }
            Light::Warn { position, direction, exponent, intensity, cone, flaps } => {
                let l = (position - p).normalize_or_zero();
                let cos_phi = direction.normalize().dot(-l);
                let in_cone = cone.is_none_or(|deg| cos_phi >= deg.to_radians().cos());
                let in_flaps = flaps.is_none_or(|f| {
                    let within =
                        |pair: Option<(f64, f64)>, x: f64| pair.is_none_or(|(lo, hi)| lo <= x && x <= hi);
                    within(f.x, p.x) && within(f.y, p.y) && within(f.z, p.z)
                });
                if cos_phi <= 0.0 || !in_cone || !in_flaps {
                    continue;
                }
                terms(l, intensity.rgb() * cos_phi.powf(exponent))
            }
            Light::Distributed {
                emitter: Emitter::Rectangle { corner, u, v: w, samples: (nu, nv) },
                intensity,
            } => {
                let each = intensity.rgb() / f64::from(nu * nv);
                let (mut d, mut s) = (DVec3::ZERO, DVec3::ZERO);
                for i in 0..nu {
                    for j in 0..nv {
                        let q = corner
                            + u * ((f64::from(i) + 0.5) / f64::from(nu))
                            + w * ((f64::from(j) + 0.5) / f64::from(nv));
                        let (a, b) = terms((q - p).normalize_or_zero(), each);
                        (d, s) = (d + a, s + b);
                    }
                }
                (d, s)
            }
            Light::Distributed { .. } => unreachable!("the generator makes rectangles"),
        };
        sum += limit(d) + limit(s);
    }
    match overflow {
        Overflow::Clamp => sum.clamp(DVec3::ZERO, DVec3::ONE),
        Overflow::Normalise if sum.max_element() > 1.0 => sum / sum.max_element(),
        _ => sum,
    }
}

fn material() -> impl Strategy<Value = Material> {
    (proptest::option::of(0.0f64..1.0), 0.0f64..1.0, 0.0f64..1.0, 0.0f64..200.0)
        .prop_map(|(ka, kd, ks, n)| Material { ka, kd, ks, n })
}

proptest! {
    #![proptest_config(config(64))]

    #[test]
    fn every_light_and_overflow_rule_gives_the_notes_formula(
        lights in proptest::collection::vec(light(), 0..5), m in material(), c in rgb(), n in unit(), v in unit(),
        p in (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0), overflow in overflow(),
    ) {
        let p = DVec3::new(p.0, p.1, p.2);
        let c = c.min(DVec3::ONE);
        let model = Lights::new(&lights, v, overflow, &mut NoTrace).unwrap();
        let got = model.illuminate(p, n, &m, c, &mut NoTrace);
        let want = notes_model(&lights, v, overflow, p, n, &m, c);
        prop_assert!((got - want).abs().max_element() <= 1e-9 * (1.0 + want.max_element()), "{} against {}", got, want);
    }

    #[test]
    fn kept_within_the_maximum_and_never_nan(
        lights in proptest::collection::vec(light(), 0..5), m in material(), c in rgb(), n in unit(), v in unit(),
    ) {
        for overflow in [Overflow::Clamp, Overflow::Normalise] {
            let lights = Lights::new(&lights, v, overflow, &mut NoTrace).unwrap();
            let i = lights.illuminate(DVec3::ZERO, n, &m, c.min(DVec3::ONE), &mut NoTrace);
            prop_assert!(i.is_finite());
            prop_assert!(i.min_element() >= 0.0 && i.max_element() <= 1.0 + 1e-12, "{i}");
        }
    }

    #[test]
    fn a_light_behind_the_surface_changes_nothing(
        lights in proptest::collection::vec(light(), 0..4), m in material(), n in unit(), ip in rgb(),
    ) {
        let base = Lights::new(&lights, -n, Overflow::Off, &mut NoTrace).unwrap();
        let mut more = lights.clone();
        more.push(Light::Directional { to_light: -n, intensity: Intensity::Rgb(ip) });
        let with = Lights::new(&more, -n, Overflow::Off, &mut NoTrace).unwrap();
        let a = base.illuminate(DVec3::ZERO, n, &m, DVec3::ONE, &mut NoTrace);
        let b = with.illuminate(DVec3::ZERO, n, &m, DVec3::ONE, &mut NoTrace);
        prop_assert_eq!(a, b);
    }

    #[test]
    fn normalise_keeps_the_ratios_of_the_channels(
        lights in proptest::collection::vec(light(), 1..5), m in material(), n in unit(),
    ) {
        let off = Lights::new(&lights, DVec3::NEG_Z, Overflow::Off, &mut NoTrace).unwrap();
        let norm = Lights::new(&lights, DVec3::NEG_Z, Overflow::Normalise, &mut NoTrace).unwrap();
        let raw = off.illuminate(DVec3::ZERO, n, &m, DVec3::ONE, &mut NoTrace);
        let kept = norm.illuminate(DVec3::ZERO, n, &m, DVec3::ONE, &mut NoTrace);
        let scale = raw.max_element().max(1.0);
        prop_assert!((kept * scale - raw).abs().max_element() <= 1e-9 * scale);
    }
}
