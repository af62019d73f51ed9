//! The notes' vocabulary of colour, as functions: complements (notes, Properties of Light:
//! "when 2 colour sources are combined to produce white colour, they are complementary";
//! HSV and HLS: "complementary colours are 180° apart") and the tints, shades and tones of a
//! pure hue (notes, HSV Colour Model, the cross-sectional plane: white added to a pure hue
//! gives tints, black gives shades, both give tones).
//!
//! The two complements differ off the pure hues: RGB's 1 − c adds to white, while HSV's turn
//! of the hue by 180° keeps S and V, so the complement of dark red (0.5, 0, 0) is (0.5, 1, 1) in RGB but
//! HSV (180°, 1, 0.5), a dark cyan. On the pure hues (S = V = 1) they agree.
//! Limits: the cross-section is HSV's; white and black are amounts in [0, 1], added as in the
//! notes by decreasing S (white) and V (black) from the pure hue (S = V = 1).

use crate::trace::{ColourName, ColourStep, ComplementRule, MixKind, Step, Tracer};

use super::error::ColourError;
use super::hls::Hls;
use super::hsv::Hsv;
use super::hue::wrap_degrees;
use super::model::Model;
use super::rgb::Rgb;

/// The additive complement, (1, 1, 1) − c: the colour that adds to `c` to give white.
/// Step: `Complement(rule: OneMinus)`.
pub fn complement_rgb<T: Tracer>(c: Rgb, t: &mut T) -> Rgb {
    let is = Rgb::new(1.0 - c.r, 1.0 - c.g, 1.0 - c.b);
    t.emit(|| {
        Step::Colour(ColourStep::Complement {
            rule: ComplementRule::OneMinus,
            of: c.to_array(),
            is: is.to_array(),
        })
    });
    is
}

/// The complement in the hexcone: the hue turned by 180°, S and V kept. An achromatic colour
/// (S = 0 or V = 0) has no hue to turn and is its own complement here, with hue 0.
/// Step: `Complement(rule: HuePlus180)`.
pub fn complement_hsv<T: Tracer>(c: Hsv, t: &mut T) -> Hsv {
    let is = Hsv::new(turn_half(c.h, c.s == 0.0 || c.v == 0.0), c.s, c.v);
    t.emit(|| {
        Step::Colour(ColourStep::Complement {
            rule: ComplementRule::HuePlus180,
            of: c.to_array(),
            is: is.to_array(),
        })
    });
    is
}

/// The complement in the double hexcone: the hue turned by 180°, L and S kept (in either hue
/// origin, since both measure the same circle). Achromatic colours (S = 0, L = 0 or 1) are their
/// own complement, with hue 0. Step: `Complement(rule: HuePlus180)`.
pub(crate) fn complement_hls<T: Tracer>(c: Hls, t: &mut T) -> Hls {
    let is = Hls::new(turn_half(c.h, c.s == 0.0 || c.l == 0.0 || c.l == 1.0), c.l, c.s);
    t.emit(|| {
        Step::Colour(ColourStep::Complement {
            rule: ComplementRule::HuePlus180,
            of: c.to_array(),
            is: is.to_array(),
        })
    });
    is
}

/// The complement of a checked triple of `model` ([`Model::check`]), in the same model:
/// 1 − c for RGB and CMY (the complement of cyan ink is red's inks, magenta and yellow),
/// the hue turned by 180° for HSV and HLS, (1 − Y, −I, −Q) for YIQ (white minus the colour:
/// the matrix is linear and takes white to (1, 0, 0)).
///
/// # Errors
///
/// [`ColourError`] naming the first component that fails [`Model::check`].
pub fn complement<T: Tracer>(model: Model, values: [f64; 3], t: &mut T) -> Result<[f64; 3], ColourError> {
    let v = model.check(values)?;
    Ok(match model {
        Model::Rgb | Model::Cmy => complement_rgb(Rgb::from_array(v), t).to_array(),
        Model::Hsv => complement_hsv(Hsv::from_array(v), t).to_array(),
        Model::Hls | Model::HlsTektronix => complement_hls(Hls::from_array(v), t).to_array(),
        Model::Yiq | Model::YiqColourScience => {
            let is = [1.0 - v[0], -v[1] + 0.0, -v[2] + 0.0];
            t.emit(|| Step::Colour(ColourStep::Complement { rule: ComplementRule::WhiteMinus, of: v, is }));
            is
        }
        // XYZ and xyY: the complement of the colour in the RGB cube (through NTSC).
        Model::Xyz | Model::Xyy => {
            let rgb = model.try_to_rgb(v, t)?;
            model.from_rgb(complement_rgb(rgb, t), t)
        }
    })
}

/// Hue + 180° in [0, 360), or 0 for a colour without a hue.
#[inline]
fn turn_half(h: f64, achromatic: bool) -> f64 {
    if achromatic { 0.0 } else { wrap_degrees(h + 180.0) }
}

/// A tint of the pure hue `hue` (degrees): `white` in [0, 1] added, i.e. S = 1 − white at
/// V = 1. `white = 1` is white itself (hue 0, as every achromatic colour). Step: `Mix`.
pub fn tint<T: Tracer>(hue: f64, white: f64, t: &mut T) -> Hsv {
    mix(MixKind::Tint, hue, white, 0.0, t)
}

/// A shade of the pure hue `hue`: `black` in [0, 1] added, i.e. V = 1 − black at S = 1.
/// `black = 1` is black (hue 0, S 0). Step: `Mix`.
pub fn shade<T: Tracer>(hue: f64, black: f64, t: &mut T) -> Hsv {
    mix(MixKind::Shade, hue, 0.0, black, t)
}

/// A tone of the pure hue `hue`: both `white` and `black` added, S = 1 − white and
/// V = 1 − black. Step: `Mix`.
pub fn tone<T: Tracer>(hue: f64, white: f64, black: f64, t: &mut T) -> Hsv {
    mix(MixKind::Tone, hue, white, black, t)
}

/// The cross-section's one rule. Amounts outside [0, 1] are clamped; the hue wraps.
fn mix<T: Tracer>(kind: MixKind, hue: f64, white: f64, black: f64, t: &mut T) -> Hsv {
    let (white, black) = (white.clamp(0.0, 1.0), black.clamp(0.0, 1.0));
    let hue = wrap_degrees(hue);
    t.emit(|| Step::Colour(ColourStep::Mix { kind, hue, white, black }));
    let (s, v) = (1.0 - white, 1.0 - black);
    // The achromatic policy: no hue where S = 0 or V = 0.
    let h = if s == 0.0 || v == 0.0 { 0.0 } else { hue };
    Hsv::new(h, if v == 0.0 { 0.0 } else { s }, v)
}

/// Where an HSV colour lies in the notes' vocabulary: black (V = 0, the apex), white (S = 0,
/// V = 1), grey (S = 0, the centre line), the pure hue (S = V = 1), a tint (V = 1), a shade
/// (S = 1) or a tone (both less than 1). Exact comparisons: the names are the notes' places,
/// not neighbourhoods. Components outside [0, 1] are clamped. Step: `Named`.
pub fn name_of<T: Tracer>(c: Hsv, t: &mut T) -> ColourName {
    let (s, v) = (c.s.clamp(0.0, 1.0), c.v.clamp(0.0, 1.0));
    let name = if v == 0.0 {
        ColourName::Black
    } else if s == 0.0 {
        if v == 1.0 { ColourName::White } else { ColourName::Grey }
    } else {
        match (s == 1.0, v == 1.0) {
            (true, true) => ColourName::PureHue,
            (false, true) => ColourName::Tint,
            (true, false) => ColourName::Shade,
            (false, false) => ColourName::Tone,
        }
    };
    t.emit(|| Step::Colour(ColourStep::Named { name }));
    name
}
