//! The properties of light (notes, Properties of Light): white light holds every visible
//! frequency; an object reflects some of them, and the reflected mixture is its colour. Its
//! dominant frequency is the hue, its purity the saturation, its intensity the brightness;
//! and two lights that add to white are complementary.
//!
//! Four spectra, each integrated against the CIE 1931 colour-matching functions the library
//! embeds, and each colour's properties from `chiaro::colour::cie::properties_of_light`: white
//! light, a red object's reflection, a pastel of the same hue (half white light), and the red
//! at half the power. The white point is the flat spectrum's own chromaticity, so white light
//! has exactly no hue. The swatches show each light through the sRGB matrix, to an eye adapted
//! to white light.

use chiaro::colour::Rgb as UnitRgb;
use chiaro::colour::cie::{LightProperties, WhitePoint, cmf, properties_of_light, xyz_to_xyy};
use chiaro::colour::complement_rgb;
use chiaro::trace::NoTrace;
use glam::DVec3;

use crate::draw::chart::{Axis, Chart};
use crate::draw::frame::{LABEL, SMALL, TOP};
use crate::draw::palette::{INK, MUTED, Rgb, series};
use crate::draw::text::{self, Style};
use crate::draw::{Align, Canvas};
use crate::figs::cie::linear_srgb;

/// A light's relative power at each wavelength (nm).
type Spectrum = fn(f64) -> f64;

/// The red object's reflectance: little below 570 nm, nearly all above 620 nm (a smooth step),
/// so the lower frequencies predominate in what it reflects.
fn red_reflectance(nm: f64) -> f64 {
    let s = ((nm - 570.0) / 50.0).clamp(0.0, 1.0);
    0.04 + 0.92 * s * s * (3.0 - 2.0 * s)
}

/// The four lights: name, spectrum.
const LIGHTS: [(&str, Spectrum); 4] = [
    ("White light: every frequency", |_| 1.0),
    ("A red object: the lower frequencies", red_reflectance),
    ("A pastel: the red mixed with white light", |nm| 0.5 + 0.5 * red_reflectance(nm)),
    ("Less bright: the red at half power", |nm| 0.5 * red_reflectance(nm)),
];

/// X, Y, Z of a spectrum: the sum over the 1 nm table of P(λ)·(x̄, ȳ, z̄)(λ), scaled so that
/// white light (power 1 everywhere) has Y = 1.
pub fn tristimulus(power: impl Fn(f64) -> f64) -> DVec3 {
    let rows = cmf::table();
    let sum = |p: &dyn Fn(f64) -> f64| rows.iter().fold(DVec3::ZERO, |a, r| a + r.xyz * p(r.wavelength_nm));
    let white_y = sum(&|_| 1.0).y;
    sum(&power) / white_y
}

/// The white point: white light's own chromaticity (within a few 1e-5 of E, the table's
/// columns not summing exactly alike).
pub fn white() -> WhitePoint {
    let xy = xyz_to_xyy(tristimulus(|_| 1.0), &mut NoTrace).expect("white light has a chromaticity").xy();
    WhitePoint::custom(xy.x, xy.y).expect("white light's chromaticity is a white point")
}

/// The properties of the light with this spectrum.
pub fn properties(power: impl Fn(f64) -> f64) -> LightProperties {
    properties_of_light(tristimulus(power), white(), &mut NoTrace).expect("a visible light")
}

/// The light X, Y, Z shown on a screen, to an eye adapted to white light: linear sRGB scaled
/// channel by channel so that white light is the screen's white (white light is E, a little
/// warmer than sRGB's D65), clipped, with the sRGB transfer curve.
fn display(xyz: DVec3) -> Rgb {
    let lin = linear_srgb(xyz) / linear_srgb(tristimulus(|_| 1.0));
    let encode = |c: f64| {
        let c = c.clamp(0.0, 1.0);
        if c <= 0.003_130_8 { 12.92 * c } else { 1.055 * c.powf(1.0 / 2.4) - 0.055 }
    };
    Rgb::from_unit(encode(lin.x), encode(lin.y), encode(lin.z))
}

/// The engine's answer for a light, in two lines.
fn summary(p: &LightProperties) -> [String; 2] {
    let hue = match p.hue.wavelength_nm() {
        Some(nm) => format!("hue (dominant wavelength): {nm:.1} nm"),
        None => "hue: none (no dominant frequency)".to_string(),
    };
    [hue, format!("purity {:.3} · brightness Y = {:.3}", p.saturation, p.brightness)]
}

/// The four spectra with their properties, and the complementary pairs.
pub fn draw(c: &mut Canvas) {
    let (w, h) = (440.0f32, 150.0f32);
    for (k, (name, power)) in LIGHTS.iter().enumerate() {
        let (left, top) = (110.0 + (k % 2) as f32 * 560.0, TOP + 100.0 + (k / 2) as f32 * 425.0);
        let xyz = tristimulus(power);
        // The title with a swatch of the light.
        let (sx, sy) = (left - 80.0, top - 100.0);
        c.fill_rect(sx, sy, 40.0, 40.0, display(xyz));
        c.stroke_rect(sx, sy, 40.0, 40.0, INK, 1.5);
        c.text_mid(
            name,
            sx + 54.0,
            sy + 20.0,
            Align::Left,
            text::fitted(name, Style::new(LABEL - 2.0, INK).bold(), w + 20.0),
        );
        let ticks = (0..=7).map(|i| 380.0 + 50.0 * f64::from(i)).collect();
        let chart = Chart::new(
            (left, top, w, h),
            Axis::linear(360.0, 740.0, "wavelength (nm); frequency falls →").with_ticks(ticks),
            Axis::linear(0.0, 1.1, "relative power"),
        );
        chart.axes(c);
        let pts: Vec<(f64, f64)> =
            (360..=740).step_by(2).map(|nm| (f64::from(nm), power(f64::from(nm)))).collect();
        chart.line(c, &pts, series(k), 4.0, crate::draw::palette::dash(k));
        for (i, line) in summary(&properties(power)).iter().enumerate() {
            let style = Style::new(SMALL - 2.0, INK);
            c.text(
                line,
                sx,
                top + h + 112.0 + i as f32 * 30.0,
                Align::Left,
                text::fitted(line, style, w + 80.0),
            );
        }
    }
    complements(c, 1230.0);
    let note = "Pastel: adding white light moves the colour straight towards the white, so its dominant wavelength stays and its purity falls";
    c.text(note, 800.0, 985.0, Align::Centre, text::fitted(note, Style::new(SMALL - 4.0, MUTED), 1560.0));
}

/// The notes' complementary pairs, each complement from the library, added to white.
fn complements(c: &mut Canvas, left: f32) {
    c.text("Complementary colours", left, TOP + 10.0, Align::Left, Style::new(LABEL - 2.0, INK).bold());
    c.text("two lights that add to white", left, TOP + 44.0, Align::Left, Style::new(SMALL - 4.0, MUTED));
    let pairs = [
        ("red", UnitRgb::new(1.0, 0.0, 0.0)),
        ("green", UnitRgb::new(0.0, 1.0, 0.0)),
        ("blue", UnitRgb::new(0.0, 0.0, 1.0)),
    ];
    let names = ["cyan", "magenta", "yellow"];
    for (k, ((name, a), other)) in pairs.into_iter().zip(names).enumerate() {
        let b = complement_rgb(a, &mut NoTrace);
        let sum = UnitRgb::new((a.r + b.r).min(1.0), (a.g + b.g).min(1.0), (a.b + b.b).min(1.0));
        let y = TOP + 110.0 + k as f32 * 150.0;
        let swatch = |c: &mut Canvas, x: f32, rgb: UnitRgb, label: &str| {
            c.fill_rect(x, y, 70.0, 70.0, Rgb::from_unit(rgb.r, rgb.g, rgb.b));
            c.stroke_rect(x, y, 70.0, 70.0, INK, 1.5);
            c.text(label, x + 35.0, y + 100.0, Align::Centre, Style::new(SMALL - 4.0, INK));
        };
        swatch(c, left, a, name);
        c.text_mid("+", left + 95.0, y + 35.0, Align::Centre, Style::new(LABEL, INK).bold());
        swatch(c, left + 120.0, b, other);
        c.text_mid("=", left + 215.0, y + 35.0, Align::Centre, Style::new(LABEL, INK).bold());
        swatch(c, left + 240.0, sum, "white");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn white_light_has_no_hue_and_unit_brightness() {
        let p = properties(|_| 1.0);
        assert_eq!(p.hue.wavelength_nm(), None);
        assert!((p.brightness - 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_red_object_is_red_and_its_pastel_and_dimmer_forms_keep_the_hue() {
        // Adding white light is a mixture with the white point: by Grassmann's law its
        // chromaticity lies on the line to the white, so the dominant wavelength is unchanged
        // and the purity falls; halving the power leaves x, y unchanged and halves Y.
        let red = properties(LIGHTS[1].1);
        let pastel = properties(LIGHTS[2].1);
        let dim = properties(LIGHTS[3].1);
        let nm = red.hue.wavelength_nm().expect("a hue");
        assert!((590.0..700.0).contains(&nm), "{nm} nm is not a red");
        assert!((pastel.hue.wavelength_nm().unwrap() - nm).abs() < 1e-6);
        assert!(pastel.saturation < red.saturation);
        assert!((dim.hue.wavelength_nm().unwrap() - nm).abs() < 1e-6);
        assert!((dim.saturation - red.saturation).abs() < 1e-9);
        assert!((dim.brightness - red.brightness / 2.0).abs() < 1e-12);
        // The pastel's brightness is the mean of white's (1) and the red's.
        assert!((pastel.brightness - (1.0 + red.brightness) / 2.0).abs() < 1e-12);
    }

    #[test]
    fn white_light_looks_white_on_the_screen() {
        let Rgb(r, g, b) = display(tristimulus(|_| 1.0));
        assert!(r >= 250 && g >= 250 && b >= 250, "{r} {g} {b}");
    }
}
