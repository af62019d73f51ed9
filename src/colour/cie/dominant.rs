//! Dominant wavelength and excitation purity (notes, CIE Chromaticity Diagram, use 3: "a line
//! is drawn from C through O to intersect the spectral curve at point E. The colour O can then
//! be represented as a combination of white light C and the spectral colour E"), and the
//! complement of a colour through the white point (use 1: "the straight line joining colours
//! D & E passes through point C").
//!
//! The named steps, each a [`CieStep`]:
//! 1. `WhitePoint`: the white the construction starts from; `AtWhite` and stop if the colour
//!    is the white itself (it has no dominant wavelength: [`Dominance::White`]).
//! 2. `Ray`: from the white point through the colour.
//! 3. `LocusCrossed` (the segment between two tabulated wavelengths and the interpolation
//!    parameter t along it: λ = λᵢ + t) or `PurpleLineCrossed`. Where the ray meets the purple
//!    line — the colours between C and the purple line, for which "this method ... will not
//!    work" — the answer is the **complementary** wavelength:
//! 4. `Ray` backwards (from the colour through the white and beyond) and its `LocusCrossed`.
//! 5. `Purity`: |white → colour| / |white → boundary point| (the purple-line point for a
//!    complementary answer). Above 1 the colour is outside the locus, and the step says so.
//!
//! **The search.** The locus ([`spectral_locus`], 360–699 nm) turns monotonically around any
//! white strictly inside it, so the segment a ray crosses is found by bisection on the angle
//! around the white: a pseudo-angle (the "diamond angle", monotone in the true angle, no
//! trigonometry) measured clockwise from the 360 nm direction, computed only for the
//! O(log n) points the bisection visits. [`Method::Linear`] tries every segment instead (the
//! fallback for a white within about 1e-6 of the locus, where its tabulated wiggles may break
//! the monotony; and the benchmark's baseline).
//!
//! **Against colour-science.** colour-science's `dominant_wavelength` intersects the same ray
//! with the same polyline but returns the *nearest tabulated* wavelength (an integer, and the
//! complementary one negated); chromaticity interpolates along the crossed segment, as the
//! issue asks, so the two differ by at most 0.5 nm (more only in the red corner, where
//! colour-science may pick any row from 699 to 830 nm). Excitation purity is defined the same
//! way in both (the purple-line point for the purple region).
//!
//! Rejected: atan2 angles precomputed per white (a table per white point, and trigonometry
//! on every query); a walk along all 471 rows (meets the red end's fold: see [`locus`]).
//!
//! [`locus`]: super::locus

use glam::DVec2;
use serde::Serialize;

use super::locus::{purple_line, spectral_locus};
use super::white::WhitePoint;
use super::{CieError, finite};
use crate::trace::{CieStep, Step, Tracer};

/// A colour this close to the white point (in x, y) is the white: the rounding of an RGB →
/// XYZ matrix leaves a grey some 1e-16 away, and no ray is meaningful at that distance.
pub const AT_WHITE: f64 = 1e-12;

/// How the crossing of the ray with the boundary is found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// Bisection on the angle around the white: O(log n). Valid for every white the locus
    /// turns around monotonically (all but those within about 1e-6 of the locus).
    #[default]
    Bisection,
    /// Every segment of the locus and the purple line, the nearest crossing: O(n).
    Linear,
}

/// Where a ray from the white point leaves the visible region.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Boundary {
    /// On the spectral locus, between two tabulated wavelengths.
    Spectral {
        /// The wavelength there (interpolated).
        wavelength_nm: f64,
        /// The segment's first tabulated wavelength.
        from_nm: f64,
        /// The interpolation parameter along the segment.
        t: f64,
    },
    /// On the purple line, `t` from its violet end.
    Purple {
        /// The parameter along the purple line.
        t: f64,
    },
}

/// A crossing of the boundary: where, and how far along the ray (the ray's parameter, 1 at
/// the colour).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Crossing {
    boundary: Boundary,
    point: DVec2,
}

/// The dominant wavelength and purity of a colour.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Dominance {
    /// The colour is the white point: no dominant wavelength, purity 0.
    White,
    /// The ray from white through the colour meets the spectral locus.
    Dominant {
        /// The dominant wavelength (the hue).
        wavelength_nm: f64,
        /// Excitation purity (the saturation); above 1 outside the locus.
        purity: f64,
        /// Where the ray meets the locus.
        locus_point: DVec2,
    },
    /// The ray meets the purple line: the colour is given by its complementary wavelength,
    /// where the backward ray meets the locus.
    Complementary {
        /// The complementary wavelength.
        wavelength_nm: f64,
        /// Excitation purity, against the purple-line point; above 1 outside the locus.
        purity: f64,
        /// Where the ray meets the purple line.
        purple_point: DVec2,
        /// Where the backward ray meets the locus.
        locus_point: DVec2,
    },
}

impl Dominance {
    /// The excitation purity (0 for the white itself).
    #[inline]
    pub fn purity(&self) -> f64 {
        match *self {
            Dominance::White => 0.0,
            Dominance::Dominant { purity, .. } | Dominance::Complementary { purity, .. } => purity,
        }
    }

    /// The dominant or complementary wavelength (`None` for the white itself).
    #[inline]
    pub fn wavelength_nm(&self) -> Option<f64> {
        match *self {
            Dominance::White => None,
            Dominance::Dominant { wavelength_nm, .. } | Dominance::Complementary { wavelength_nm, .. } => {
                Some(wavelength_nm)
            }
        }
    }

    /// `"dominant"`, `"complementary"` or `"none"` (the CLI's `kind`).
    pub fn kind(&self) -> &'static str {
        match self {
            Dominance::White => "none",
            Dominance::Dominant { .. } => "dominant",
            Dominance::Complementary { .. } => "complementary",
        }
    }

    /// The point of the spectral locus that names the wavelength: where the ray meets the locus
    /// (dominant) or where the backward ray does (complementary); `None` for the white.
    #[inline]
    pub fn spectral_point(&self) -> Option<DVec2> {
        match *self {
            Dominance::White => None,
            Dominance::Dominant { locus_point, .. } | Dominance::Complementary { locus_point, .. } => {
                Some(locus_point)
            }
        }
    }

    /// Purity above 1 (by more than 1e-9): the colour lies outside the spectral locus and is
    /// not a visible colour.
    #[inline]
    pub fn outside_locus(&self) -> bool {
        self.purity() > 1.0 + 1e-9
    }
}

/// The dominant wavelength and excitation purity of chromaticity `xy` seen from `white`, by
/// bisection (see [`dominant_wavelength_with`]).
///
/// # Errors
///
/// [`CieError::NotFinite`] for a NaN or infinite coordinate.
pub fn dominant_wavelength<T: Tracer>(
    xy: DVec2,
    white: WhitePoint,
    t: &mut T,
) -> Result<Dominance, CieError> {
    dominant_wavelength_with(xy, white, Method::Bisection, t)
}

/// The dominant wavelength (or the complementary one) and excitation purity of `xy` seen from
/// `white`. Steps: `WhitePoint`, `AtWhite` | (`Ray`, `LocusCrossed` | (`PurpleLineCrossed`,
/// `Ray`, `LocusCrossed`), `Purity`).
///
/// Total on finite input: the white itself (within [`AT_WHITE`]) gives [`Dominance::White`]; a colour outside the
/// locus gets its wavelength and a purity above 1 ([`Dominance::outside_locus`]). A
/// non-finite coordinate is [`CieError::NotFinite`]. `Method::Bisection` falls back to
/// `Linear` for a white around which the locus is not monotone.
///
/// # Errors
///
/// [`CieError::NotFinite`] for a NaN or infinite coordinate; every finite input has an answer.
pub fn dominant_wavelength_with<T: Tracer>(
    xy: DVec2,
    white: WhitePoint,
    method: Method,
    t: &mut T,
) -> Result<Dominance, CieError> {
    finite("x", xy.x)?;
    finite("y", xy.y)?;
    let method = if white.star_shaped() { method } else { Method::Linear };
    let w = white.xy();
    // 1. The white point; the white itself has no dominant wavelength.
    t.emit(|| Step::Cie(CieStep::WhitePoint { white: w.to_array() }));
    let d = xy - w;
    if d.length() <= AT_WHITE {
        t.emit(|| Step::Cie(CieStep::AtWhite { colour: xy.to_array() }));
        return Ok(Dominance::White);
    }
    // 2. The ray from white through the colour; 3. where it leaves the region.
    t.emit(|| Step::Cie(CieStep::Ray { from: w.to_array(), through: xy.to_array(), backwards: false }));
    let forward = cross(w, d, method);
    emit_crossing(&forward, t);
    let colour_distance = d.length();
    let boundary_distance = forward.point.distance(w);
    let purity = colour_distance / boundary_distance;
    let answer = match forward.boundary {
        Boundary::Spectral { wavelength_nm, .. } => {
            Dominance::Dominant { wavelength_nm, purity, locus_point: forward.point }
        }
        Boundary::Purple { .. } => {
            // 4. Between white and the purple line: the complementary wavelength, backwards.
            t.emit(|| {
                Step::Cie(CieStep::Ray { from: w.to_array(), through: xy.to_array(), backwards: true })
            });
            let back = cross(w, -d, method);
            emit_crossing(&back, t);
            let wavelength_nm = match back.boundary {
                Boundary::Spectral { wavelength_nm, .. } => wavelength_nm,
                // A white strictly inside the locus sees the purple line under less than
                // 180°, so the backward ray always meets the spectrum. Should rounding say
                // otherwise, the nearer end of the spectrum keeps the function total.
                Boundary::Purple { t } => {
                    let line = purple_line();
                    if t < 0.5 { line.violet.wavelength_nm } else { line.red.wavelength_nm }
                }
            };
            Dominance::Complementary {
                wavelength_nm,
                purity,
                purple_point: forward.point,
                locus_point: back.point,
            }
        }
    };
    // 5. Purity: the ratio of the distances.
    t.emit(|| {
        Step::Cie(CieStep::Purity {
            colour_distance,
            boundary_distance,
            purity,
            outside_locus: answer.outside_locus(),
        })
    });
    Ok(answer)
}

/// The complement of a colour through the white point, and how to mix the two to white.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Complement {
    /// Where the ray from the colour through white meets the boundary beyond white.
    pub point: DVec2,
    /// Which boundary: the spectrum (with its wavelength) or the purple line.
    pub boundary: Boundary,
    /// The fractions (of X + Y + Z) of the colour and of its complement that mix to white:
    /// |white → complement| and |white → colour| over their sum (the lever rule).
    pub proportions: [f64; 2],
}

/// The complement of `xy` through `white` (the notes' D and E). Steps: `WhitePoint`, `Ray`
/// (backwards), `LocusCrossed` | `PurpleLineCrossed`, `Complement`.
///
/// The white itself has none: [`CieError::AtWhite`]. The complement of a spectral colour is
/// spectral for most of the spectrum and on the purple line for the greens (roughly 495–565 nm
/// seen from C).
///
/// # Errors
///
/// [`CieError::AtWhite`] for the white itself, [`CieError::NotFinite`] for a NaN or infinite coordinate.
pub fn complement<T: Tracer>(xy: DVec2, white: WhitePoint, t: &mut T) -> Result<Complement, CieError> {
    finite("x", xy.x)?;
    finite("y", xy.y)?;
    let method = if white.star_shaped() { Method::Bisection } else { Method::Linear };
    let w = white.xy();
    t.emit(|| Step::Cie(CieStep::WhitePoint { white: w.to_array() }));
    let d = xy - w;
    if d.length() <= AT_WHITE {
        t.emit(|| Step::Cie(CieStep::AtWhite { colour: xy.to_array() }));
        return Err(CieError::AtWhite);
    }
    t.emit(|| Step::Cie(CieStep::Ray { from: w.to_array(), through: xy.to_array(), backwards: true }));
    let back = cross(w, -d, method);
    emit_crossing(&back, t);
    let (to_colour, to_complement) = (d.length(), back.point.distance(w));
    let proportions = [to_complement / (to_colour + to_complement), to_colour / (to_colour + to_complement)];
    t.emit(|| {
        Step::Cie(CieStep::Complement {
            colour: xy.to_array(),
            complement: back.point.to_array(),
            proportions,
        })
    });
    Ok(Complement { point: back.point, boundary: back.boundary, proportions })
}

fn emit_crossing<T: Tracer>(c: &Crossing, t: &mut T) {
    t.emit(|| {
        Step::Cie(match c.boundary {
            Boundary::Spectral { wavelength_nm, from_nm, t } => CieStep::LocusCrossed {
                from_nm,
                to_nm: from_nm + 1.0,
                t,
                wavelength_nm,
                point: c.point.to_array(),
            },
            Boundary::Purple { t } => CieStep::PurpleLineCrossed { t, point: c.point.to_array() },
        })
    });
}

/// Where the ray `w + s·d` (s > 0, d ≠ 0) leaves the region bounded by the locus and the
/// purple line.
#[inline]
fn cross(w: DVec2, d: DVec2, method: Method) -> Crossing {
    let locus = spectral_locus();
    let segment = match method {
        Method::Bisection => bisect(locus, w, d),
        Method::Linear => linear(locus, w, d),
    };
    match segment {
        Some(i) => {
            let (a, b) = (locus[i], locus[i + 1]);
            let t = segment_parameter(w, d, a.xy, b.xy);
            let wavelength_nm = a.wavelength_nm + t * (b.wavelength_nm - a.wavelength_nm);
            Crossing {
                boundary: Boundary::Spectral { wavelength_nm, from_nm: a.wavelength_nm, t },
                point: a.xy.lerp(b.xy, t),
            }
        }
        None => {
            let line = purple_line();
            let t = segment_parameter(w, d, line.violet.xy, line.red.xy);
            Crossing { boundary: Boundary::Purple { t }, point: line.at(t) }
        }
    }
}

/// The index of the locus segment the ray crosses, or `None` for the purple line, by
/// bisection on the clockwise pseudo-angle from the 360 nm direction.
#[inline]
fn bisect(locus: &[super::LocusPoint], w: DVec2, d: DVec2) -> Option<usize> {
    let e = locus[0].xy - w;
    let angle = |v: DVec2| diamond_angle(v.dot(e), v.perp_dot(e));
    let a = angle(d);
    let last = locus.len() - 1;
    if a > angle(locus[last].xy - w) {
        return None;
    }
    let (mut lo, mut hi) = (0, last);
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        if angle(locus[mid].xy - w) <= a {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(lo)
}

/// The index of the locus segment the ray crosses nearest to `w`, or `None` when the purple
/// line is nearer, trying every segment.
fn linear(locus: &[super::LocusPoint], w: DVec2, d: DVec2) -> Option<usize> {
    let line = purple_line();
    let mut best: Option<(f64, Option<usize>)> =
        ray_hits(w, d, line.violet.xy, line.red.xy).map(|s| (s, None));
    for (i, seg) in locus.windows(2).enumerate() {
        if let Some(s) = ray_hits(w, d, seg[0].xy, seg[1].xy)
            && best.is_none_or(|(b, _)| s < b)
        {
            best = Some((s, Some(i)));
        }
    }
    // A ray from inside always leaves; if rounding let it slip between two segments, the
    // bisection's answer stands in.
    match best {
        Some((_, i)) => i,
        None => bisect(locus, w, d),
    }
}

/// The ray parameter s > 0 where `w + s·d` meets the segment a–b (ends included), if it does.
#[inline]
fn ray_hits(w: DVec2, d: DVec2, a: DVec2, b: DVec2) -> Option<f64> {
    let e = b - a;
    let denom = d.perp_dot(e);
    if denom == 0.0 {
        return None;
    }
    let v = a - w;
    let s = v.perp_dot(e) / denom;
    let t = v.perp_dot(d) / denom;
    (s > 0.0 && (0.0..=1.0).contains(&t)).then_some(s)
}

/// The parameter t in [0, 1] along a–b where the line `w + s·d` crosses it (clamped against
/// rounding; 0 if the ray runs along the segment).
#[inline]
fn segment_parameter(w: DVec2, d: DVec2, a: DVec2, b: DVec2) -> f64 {
    let e = b - a;
    let denom = d.perp_dot(e);
    if denom == 0.0 {
        return 0.0;
    }
    ((a - w).perp_dot(d) / denom).clamp(0.0, 1.0)
}

/// A pseudo-angle of the vector (x, y) in [0, 4), strictly increasing with the true angle
/// (0 along +x, 1 along +y, 2 along −x, 3 along −y); (0, 0) gives 0.
#[inline]
fn diamond_angle(x: f64, y: f64) -> f64 {
    if y >= 0.0 {
        if x >= 0.0 { if x + y == 0.0 { 0.0 } else { y / (x + y) } } else { 1.0 - x / (y - x) }
    } else if x < 0.0 {
        2.0 - y / (-x - y)
    } else {
        3.0 + x / (x - y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trace::NoTrace;

    #[test]
    fn diamond_angle_is_monotone() {
        let mut last = -1.0;
        for k in 0..3600 {
            let a = (k as f64 / 10.0).to_radians();
            let p = diamond_angle(a.cos(), a.sin());
            assert!(p > last && (0.0..4.0).contains(&p), "{k}: {p} after {last}");
            last = p;
        }
        assert_eq!(diamond_angle(1.0, 0.0), 0.0);
        assert_eq!(diamond_angle(0.0, 1.0), 1.0);
        assert_eq!(diamond_angle(-1.0, 0.0), 2.0);
        assert_eq!(diamond_angle(0.0, -1.0), 3.0);
    }

    /// A point halfway between C and the 520 nm locus point: 520 nm, purity 0.5.
    #[test]
    fn halfway_to_a_tabulated_point() {
        let p520 = spectral_locus()[160].xy;
        let o = (WhitePoint::C.xy() + p520) / 2.0;
        for method in [Method::Bisection, Method::Linear] {
            let d = dominant_wavelength_with(o, WhitePoint::C, method, &mut NoTrace).unwrap();
            assert!((d.wavelength_nm().unwrap() - 520.0).abs() < 1e-9, "{d:?}");
            assert!((d.purity() - 0.5).abs() < 1e-12);
        }
    }

    #[test]
    fn the_white_has_no_dominant_wavelength() {
        let d = dominant_wavelength(WhitePoint::D65.xy(), WhitePoint::D65, &mut NoTrace).unwrap();
        assert_eq!(d, Dominance::White);
        assert_eq!((d.kind(), d.purity(), d.wavelength_nm()), ("none", 0.0, None));
        assert_eq!(complement(WhitePoint::C.xy(), WhitePoint::C, &mut NoTrace), Err(CieError::AtWhite));
    }

    #[test]
    fn purple_region_is_complementary() {
        let d = dominant_wavelength(DVec2::new(0.4, 0.2), WhitePoint::C, &mut NoTrace).unwrap();
        assert_eq!(d.kind(), "complementary");
        let w = d.wavelength_nm().unwrap();
        // 507.585 nm: the ray from C away from (0.4, 0.2) meets the 1 nm polyline between
        // 507 and 508 nm (a ray cast written apart from the bisection, on the same table).
        assert!((w - 507.585).abs() < 0.01, "{w}");
        assert!(d.purity() > 0.0 && d.purity() < 1.0);
    }

    #[test]
    fn outside_the_locus_purity_exceeds_one() {
        let d = dominant_wavelength(DVec2::new(0.5, 0.5), WhitePoint::C, &mut NoTrace).unwrap();
        assert!(d.outside_locus() && d.purity() > 1.0);
        assert_eq!(d.kind(), "dominant");
    }

    #[test]
    fn red_corner_gets_the_end_of_the_locus() {
        let end = spectral_locus().last().unwrap().xy;
        let d = dominant_wavelength(end, WhitePoint::C, &mut NoTrace).unwrap();
        assert!((d.wavelength_nm().unwrap() - 699.0).abs() < 1e-6, "{d:?}");
        assert!((d.purity() - 1.0).abs() < 1e-9);
    }

    #[test]
    fn complement_of_a_spectral_colour() {
        // 600 nm: its complement seen from C is a blue-green near 490 nm.
        let c = complement(spectral_locus()[240].xy, WhitePoint::C, &mut NoTrace).unwrap();
        let Boundary::Spectral { wavelength_nm, .. } = c.boundary else { panic!("{c:?}") };
        assert!((488.0..491.0).contains(&wavelength_nm), "{wavelength_nm}");
        assert!((c.proportions[0] + c.proportions[1] - 1.0).abs() < 1e-12);
        // 520 nm (a green): its complement is purple.
        let g = complement(spectral_locus()[160].xy, WhitePoint::C, &mut NoTrace).unwrap();
        assert!(matches!(g.boundary, Boundary::Purple { .. }));
    }
}
