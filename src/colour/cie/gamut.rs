//! Colour gamuts (notes, CIE Chromaticity Diagram, use 2: "Colour gamuts are represented on
//! the chromaticity diagram as straight line or as polygon. Any two colours say A & B can be
//! added to produce any colour along their connecting line ... the triangle DEF ... 3
//! primaries can only generate colours inside or on the bounding edges of the triangle"), with
//! the notes' table of primaries (RGB Colour Model):
//!
//! | | CIE RGB | NTSC |
//! |---|---|---|
//! | R | (0.734, 0.265) | (0.670, 0.330) |
//! | G | (0.273, 0.717) | (0.210, 0.710) |
//! | B | (0.166, 0.008) | (0.140, 0.080) |
//!
//! Mixing is linear in X + Y + Z: two lights of chromaticities a and b with sums S_a, S_b mix
//! to (S_a·a + S_b·b) / (S_a + S_b). So a point on the line from a to b has *proportions*
//! (fractions of X + Y + Z) given by the lever rule, |p b| : |a p|; in the triangle the same
//! holds for the barycentric weights on the three primaries.
//!
//! Limits: primaries on one line have no gamut ([`CieError::DegeneratePrimaries`]). Points on
//! an edge count as inside (weights ≥ −1e-12).

use glam::DVec2;
use serde::Serialize;

use super::{CieError, finite};
use crate::trace::{CieStep, Step, Tracer};

/// The triangle of three primaries on the chromaticity diagram.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Gamut {
    /// A name for messages: `CIE RGB`, `NTSC` or `custom`.
    pub name: &'static str,
    /// The red primary.
    pub red: DVec2,
    /// The green primary.
    pub green: DVec2,
    /// The blue primary.
    pub blue: DVec2,
}

/// Weights this far below 0 still count as on the edge (rounding).
const EDGE: f64 = 1e-12;

impl Gamut {
    /// CIE RGB, as the notes' table gives it.
    pub const CIE_RGB: Gamut = Gamut {
        name: "CIE RGB",
        red: DVec2::new(0.734, 0.265),
        green: DVec2::new(0.273, 0.717),
        blue: DVec2::new(0.166, 0.008),
    };
    /// NTSC / standard television, as the notes' table gives it.
    pub const NTSC: Gamut = Gamut {
        name: "NTSC",
        red: DVec2::new(0.670, 0.330),
        green: DVec2::new(0.210, 0.710),
        blue: DVec2::new(0.140, 0.080),
    };

    /// A gamut from any three finite primaries not on one line.
    ///
    /// # Errors
    ///
    /// [`CieError::NotFinite`] for a NaN or infinite coordinate, [`CieError::DegeneratePrimaries`] for
    /// primaries on one line.
    pub fn new(red: DVec2, green: DVec2, blue: DVec2) -> Result<Gamut, CieError> {
        for (field, v) in [("red", red), ("green", green), ("blue", blue)] {
            finite(field, v.x)?;
            finite(field, v.y)?;
        }
        let g = Gamut { name: "custom", red, green, blue };
        if g.signed_area().abs() <= 1e-15 {
            return Err(CieError::DegeneratePrimaries);
        }
        Ok(g)
    }

    /// The primaries in the order red, green, blue.
    #[inline]
    pub fn primaries(&self) -> [DVec2; 3] {
        [self.red, self.green, self.blue]
    }

    #[inline]
    fn signed_area(&self) -> f64 {
        (self.green - self.red).perp_dot(self.blue - self.red) / 2.0
    }

    /// The area of the triangle on the xy diagram.
    #[inline]
    pub fn area(&self) -> f64 {
        self.signed_area().abs()
    }

    /// The barycentric weights of `xy` on red, green and blue (they sum to 1; all ≥ 0 inside):
    /// the proportions of X + Y + Z of each primary that mix to `xy`.
    #[inline]
    pub fn weights(&self, xy: DVec2) -> [f64; 3] {
        let twice = 2.0 * self.signed_area();
        let wr = (self.green - xy).perp_dot(self.blue - xy) / twice;
        let wg = (self.blue - xy).perp_dot(self.red - xy) / twice;
        [wr, wg, 1.0 - wr - wg]
    }

    /// Whether the primaries can mix to chromaticity `xy`: inside the triangle or on an edge.
    /// Steps: `GamutTest`. Non-finite input is not inside.
    pub fn contains<T: Tracer>(&self, xy: DVec2, t: &mut T) -> bool {
        if !xy.is_finite() {
            return false;
        }
        let weights = self.weights(xy);
        let inside = weights.iter().all(|&w| w >= -EDGE);
        t.emit(|| Step::Cie(CieStep::GamutTest { point: xy.to_array(), weights, inside }));
        inside
    }
}

/// A point on the mixing line of two colours, with its proportions.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub(crate) struct Mixture {
    /// The mixture's chromaticity.
    pub point: DVec2,
    /// The fractions (of X + Y + Z) of the first and of the second colour.
    pub proportions: [f64; 2],
}

/// The chromaticity of `fraction` (of X + Y + Z) of colour `b` mixed with `1 − fraction` of
/// colour `a`: the point `fraction` of the way from a to b.
#[inline]
pub fn mix(a: DVec2, b: DVec2, fraction: f64) -> DVec2 {
    a.lerp(b, fraction)
}

/// The proportions of `a` and `b` that mix to `p`, a point on the segment between them.
/// Steps: `Mix`.
///
/// Errors: `a = b` ([`CieError::SameColours`]); `p` more than 1e-9 from the segment
/// ([`CieError::NotOnMixingLine`], with the distance); non-finite input.
///
/// # Errors
///
/// [`CieError::SameColours`] when `a = b`, [`CieError::NotOnMixingLine`] when `p` is more than 1e-9 from the
/// segment, [`CieError::NotFinite`] for non-finite input.
pub(crate) fn mixing_proportions<T: Tracer>(
    a: DVec2,
    b: DVec2,
    p: DVec2,
    t: &mut T,
) -> Result<Mixture, CieError> {
    for (field, v) in [("a", a), ("b", b), ("point", p)] {
        finite(field, v.x)?;
        finite(field, v.y)?;
    }
    let ab = b - a;
    let len2 = ab.length_squared();
    if len2 == 0.0 {
        return Err(CieError::SameColours);
    }
    let f = (p - a).dot(ab) / len2;
    let off = p.distance(a + ab * f.clamp(0.0, 1.0));
    if off > 1e-9 {
        return Err(CieError::NotOnMixingLine { off });
    }
    let f = f.clamp(0.0, 1.0);
    let proportions = [1.0 - f, f];
    t.emit(|| Step::Cie(CieStep::Mix { a: a.to_array(), b: b.to_array(), point: p.to_array(), proportions }));
    Ok(Mixture { point: p, proportions })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colour::cie::WhitePoint;
    use crate::trace::NoTrace;

    /// Hand calculation: NTSC's area = |(G − R) × (B − R)| / 2
    /// = |(−0.46)(−0.25) − (0.38)(−0.53)| / 2 = |0.115 + 0.2014| / 2 = 0.1582.
    #[test]
    fn ntsc_area_by_hand() {
        assert!((Gamut::NTSC.area() - 0.1582).abs() < 1e-12);
    }

    #[test]
    fn white_is_inside_both_and_a_spectral_green_outside() {
        for g in [Gamut::NTSC, Gamut::CIE_RGB] {
            assert!(g.contains(WhitePoint::C.xy(), &mut NoTrace));
            assert!(g.contains(g.red, &mut NoTrace)); // a vertex
            assert!(g.contains((g.red + g.green) / 2.0, &mut NoTrace)); // an edge
            assert!(!g.contains(DVec2::new(0.0743, 0.8338), &mut NoTrace));
            let w = g.weights(DVec2::new(0.3, 0.3));
            assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
        assert!(!Gamut::NTSC.contains(DVec2::NAN, &mut NoTrace));
    }

    #[test]
    fn collinear_primaries_are_refused() {
        let r = Gamut::new(DVec2::ZERO, DVec2::new(0.5, 0.5), DVec2::new(1.0, 1.0));
        assert_eq!(r, Err(CieError::DegeneratePrimaries));
        assert!(Gamut::new(DVec2::ZERO, DVec2::X, DVec2::Y).is_ok());
    }

    #[test]
    fn mixing_proportions_follow_the_lever_rule() {
        let (a, b) = (DVec2::new(0.2, 0.6), DVec2::new(0.6, 0.2));
        let m = mixing_proportions(a, b, DVec2::new(0.3, 0.5), &mut NoTrace).unwrap();
        assert!((m.proportions[0] - 0.75).abs() < 1e-12 && (m.proportions[1] - 0.25).abs() < 1e-12);
        assert!(mix(a, b, 0.25).distance(DVec2::new(0.3, 0.5)) < 1e-15);
        assert!(matches!(
            mixing_proportions(a, b, DVec2::new(0.3, 0.3), &mut NoTrace),
            Err(CieError::NotOnMixingLine { .. })
        ));
        assert!(matches!(
            mixing_proportions(a, b, DVec2::new(0.7, 0.1), &mut NoTrace),
            Err(CieError::NotOnMixingLine { .. })
        ));
        assert_eq!(mixing_proportions(a, a, a, &mut NoTrace), Err(CieError::SameColours));
    }
}
