//! Colour: conversions next to the hue-sector boundaries and next to grey; the dominant
//! wavelength next to the purple line and at the red end of the 1931 locus.

use glam::DVec2;

use super::{Table, sci};
use crate::colour::cie::locus::spectral_chromaticity;
use crate::colour::cie::{Dominance, WhitePoint, dominant_wavelength, purple_line};
use crate::colour::{Hls, Hsv, HueOrigin, Rgb};
use crate::trace::NoTrace;

/// The offsets (degrees, or RGB units) the colour tables probe at.
pub(crate) const EPSILONS: [f64; 5] = [1e-12, 1e-9, 1e-6, 1e-3, 1e-1];

fn hue_distance(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}

fn max_abs(a: Rgb, b: Rgb) -> f64 {
    (a.r - b.r).abs().max((a.g - b.g).abs()).max((a.b - b.b).abs())
}

/// Largest (over the six sector boundaries of HSV and of HLS) RGB jump across a boundary,
/// per degree of hue, and the largest hue round-trip error, at hues b ± ε.
pub fn hue_sector_boundary_errors(eps: f64) -> (f64, f64) {
    let (mut jump, mut round_trip) = (0.0_f64, 0.0_f64);
    for sector in 0..6 {
        let b = 60.0 * f64::from(sector);
        let hsv = |h: f64| Hsv::new(h, 1.0, 1.0).to_rgb(&mut NoTrace);
        let hls = |h: f64| Hls::new(h, 0.5, 1.0).to_rgb(HueOrigin::Standard, &mut NoTrace);
        for h in [b - eps, b + eps] {
            let back = Hsv::from_rgb(hsv(h), &mut NoTrace).h;
            let back_hls = Hls::from_rgb(hls(h), HueOrigin::Standard, &mut NoTrace).h;
            round_trip = round_trip.max(hue_distance(back, h)).max(hue_distance(back_hls, h));
        }
        jump = jump.max(max_abs(hsv(b + eps), hsv(b - eps)) / (2.0 * eps));
        jump = jump.max(max_abs(hls(b + eps), hls(b - eps)) / (2.0 * eps));
    }
    (jump, round_trip)
}

/// HSV and HLS at hues b ± ε around each sector boundary b = 0°, 60°, …, 300°.
pub fn hue_sector_boundaries() -> Table {
    let mut t = Table::new(
        "Colour: next to the hue-sector boundaries",
        "Pure hues (S = 1, V = 1 in HSV; L = 0.5, S = 1 in HLS) at b ± ε around every sector \
         boundary b. *Jump* is the largest change of an RGB component across the boundary per \
         degree of hue: the hexcone is continuous, so it stays below the components' steepest \
         slope, 1/60 per degree, whatever ε (at a boundary one component stops and the next \
         starts, so each changes on one side only: 1/120). \
         *Round trip* is the largest hue error of hue → RGB → hue, in degrees.",
        &["ε (degrees)", "jump per degree", "round-trip hue error (degrees)"],
    );
    for eps in EPSILONS {
        let (jump, rt) = hue_sector_boundary_errors(eps);
        t.row(vec![sci(eps), format!("{jump:.6}"), sci(rt)]);
    }
    t
}

/// For greys nudged by ε in six directions: the HSV saturation, the largest RGB round-trip
/// error through HSV and HLS, and the spread of the hues the six directions get.
pub fn near_grey_errors(eps: f64) -> (f64, f64, f64) {
    let g = 0.5;
    let nudges = [
        (eps, 0.0, 0.0),
        (0.0, eps, 0.0),
        (0.0, 0.0, eps),
        (-eps, 0.0, 0.0),
        (0.0, -eps, 0.0),
        (0.0, 0.0, -eps),
    ];
    let (mut s, mut err, mut hues) = (0.0_f64, 0.0_f64, Vec::new());
    for (dr, dg, db) in nudges {
        let c = Rgb::new(g + dr, g + dg, g + db);
        let hsv = Hsv::from_rgb(c, &mut NoTrace);
        let hls = Hls::from_rgb(c, HueOrigin::Standard, &mut NoTrace);
        s = s.max(hsv.s);
        err = err
            .max(max_abs(hsv.to_rgb(&mut NoTrace), c))
            .max(max_abs(hls.to_rgb(HueOrigin::Standard, &mut NoTrace), c));
        hues.push(hsv.h);
    }
    let spread = hues.iter().flat_map(|a| hues.iter().map(move |b| hue_distance(*a, *b))).fold(0.0, f64::max);
    (s, err, spread)
}

/// Greys nudged by ε: the hue is undefined at grey, so it swings; RGB must not.
pub fn near_grey() -> Table {
    let mut t = Table::new(
        "Colour: next to grey",
        "RGB (0.5, 0.5, 0.5) nudged by ±ε in each channel. The hue of a near-grey is ill-conditioned \
         (six nudges of size ε give hues 180° apart), but the saturation is O(ε) and the RGB round \
         trip through HSV and HLS stays at rounding level: the conversion is stable where the hue \
         is not.",
        &["ε", "HSV saturation", "RGB round-trip error", "hue spread (degrees)"],
    );
    for eps in EPSILONS {
        let (s, err, spread) = near_grey_errors(eps);
        t.row(vec![sci(eps), sci(s), sci(err), format!("{spread:.1}")]);
    }
    t
}

/// The answer for a ray from Illuminant C at angle `angle` (radians), at distance `r`.
fn dominance_at(angle: f64, r: f64) -> Dominance {
    let w = WhitePoint::C.xy();
    let xy = w + r * DVec2::new(angle.cos(), angle.sin());
    dominant_wavelength(xy, WhitePoint::C, &mut NoTrace).unwrap_or(Dominance::White)
}

fn describe(d: &Dominance) -> (String, String) {
    match d {
        Dominance::Dominant { wavelength_nm, purity, .. } => {
            (format!("dominant {wavelength_nm:.3} nm"), format!("{purity:.6}"))
        }
        Dominance::Complementary { wavelength_nm, purity, .. } => {
            (format!("complementary {wavelength_nm:.3} nm"), format!("{purity:.6}"))
        }
        Dominance::White => ("none".to_owned(), "0".to_owned()),
    }
}

/// Rays from C at angles just either side of the direction of the purple line's red end.
pub fn dominant_near_purple_line() -> Table {
    let mut t = Table::new(
        "CIE: next to the purple line",
        "Colours at distance 0.1 from Illuminant C on rays at angle θ_red ± ε, where θ_red points \
         at the red end of the purple line. On one side the ray meets the locus (a dominant \
         wavelength near the red end); on the other it meets the purple line, where the notes say \
         the method does not work, and the answer is the complementary wavelength instead. The \
         kind flips, but the purity (the ratio of distances) is continuous across the switch.",
        &["ε (radians)", "θ_red − ε", "purity", "θ_red + ε", "purity"],
    );
    let w = WhitePoint::C.xy();
    let red = purple_line().red.xy - w;
    let theta = red.y.atan2(red.x);
    for eps in EPSILONS {
        let (a, pa) = describe(&dominance_at(theta - eps, 0.1));
        let (b, pb) = describe(&dominance_at(theta + eps, 0.1));
        t.row(vec![sci(eps), a, pa, b, pb]);
    }
    t
}

/// The dominant wavelength of the spectral colours of the red end, recovered from their
/// chromaticity.
pub fn dominant_red_end() -> Table {
    let mut t = Table::new(
        "CIE: the red end of the 1931 locus",
        "The spectral colour of wavelength λ, placed on the diagram and given its dominant \
         wavelength. Up to about 699 nm the locus moves and λ comes back; beyond it the 1931 \
         locus stands still (x, y change in the fifth decimal or not at all), so the chromaticity \
         no longer tells the wavelength apart: the answer is the start of the still part, not λ. \
         A naive search over the whole table would return any λ of the still part.",
        &["λ (nm)", "x", "y", "dominant wavelength (nm)", "purity"],
    );
    for lambda in [680.0, 690.0, 695.0, 699.0, 700.0, 710.0, 730.0, 760.0, 780.0] {
        let Some(xy) = spectral_chromaticity(lambda) else { continue };
        let (d, p) =
            describe(&dominant_wavelength(xy, WhitePoint::C, &mut NoTrace).unwrap_or(Dominance::White));
        t.row(vec![format!("{lambda}"), format!("{:.5}", xy.x), format!("{:.5}", xy.y), d, p]);
    }
    t
}
