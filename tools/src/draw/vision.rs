//! Colour-vision deficiency, simulated, and CIEDE2000: the palette test.
//!
//! The dichromacies are simulated with the severity-1.0 matrices of Machado, Oliveira and
//! Fernandes, "A Physiologically-based Model for Simulation of Color Vision Deficiency", IEEE
//! Transactions on Visualization and Computer Graphics 15(6), 2009 (their Table 1, applied to
//! linear sRGB). Differences are CIEDE2000 (Sharma, Wu and Dalal, "The CIEDE2000
//! Color-Difference Formula: Implementation Notes, Supplementary Test Data, and Mathematical
//! Observations", Color Research & Application 30(1), 2005) in CIELAB under D65.

use super::palette::Rgb;

/// A dichromacy (or none).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Vision {
    /// Normal trichromatic vision.
    Normal,
    /// No L cones.
    Protanopia,
    /// No M cones.
    Deuteranopia,
    /// No S cones.
    Tritanopia,
}

impl Vision {
    /// Every vision the palette must serve.
    pub const ALL: [Vision; 4] =
        [Vision::Normal, Vision::Protanopia, Vision::Deuteranopia, Vision::Tritanopia];

    /// Machado et al.'s matrix for severity 1.0, on linear RGB.
    fn matrix(self) -> [[f64; 3]; 3] {
        match self {
            Vision::Normal => [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            Vision::Protanopia => [
                [0.152286, 1.052583, -0.204868],
                [0.114503, 0.786281, 0.099216],
                [-0.003882, -0.048116, 1.051998],
            ],
            Vision::Deuteranopia => [
                [0.367322, 0.860646, -0.227968],
                [0.280085, 0.672501, 0.047413],
                [-0.011820, 0.042940, 0.968881],
            ],
            Vision::Tritanopia => [
                [1.255528, -0.076749, -0.178779],
                [-0.078411, 0.930809, 0.147602],
                [0.004733, 0.691367, 0.303900],
            ],
        }
    }

    /// The colour as this vision sees it, in linear RGB clamped to the unit cube.
    pub fn linear(self, c: Rgb) -> [f64; 3] {
        let decode = |v: u8| {
            let v = v as f64 / 255.0;
            if v <= 0.04045 { v / 12.92 } else { ((v + 0.055) / 1.055).powf(2.4) }
        };
        let l = [decode(c.0), decode(c.1), decode(c.2)];
        let m = self.matrix();
        let row = |r: [f64; 3]| (r[0] * l[0] + r[1] * l[1] + r[2] * l[2]).clamp(0.0, 1.0);
        [row(m[0]), row(m[1]), row(m[2])]
    }
}

/// CIELAB (D65) of a linear sRGB colour.
pub fn lab(l: [f64; 3]) -> [f64; 3] {
    let [r, g, b] = l;
    let x = 0.4124 * r + 0.3576 * g + 0.1805 * b;
    let y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    let z = 0.0193 * r + 0.1192 * g + 0.9505 * b;
    let f = |t: f64| if t > 216.0 / 24389.0 { t.cbrt() } else { (24389.0 / 27.0 * t + 16.0) / 116.0 };
    let (fx, fy, fz) = (f(x / 0.95047), f(y), f(z / 1.08883));
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

/// The CIEDE2000 difference of two CIELAB colours (kL = kC = kH = 1).
pub fn ciede2000(p: [f64; 3], q: [f64; 3]) -> f64 {
    let ([l1, a1, b1], [l2, a2, b2]) = (p, q);
    let c_bar = (a1.hypot(b1) + a2.hypot(b2)) / 2.0;
    let seventh = |c: f64| (c.powi(7) / (c.powi(7) + 25f64.powi(7))).sqrt();
    let g = 0.5 * (1.0 - seventh(c_bar));
    let (a1p, a2p) = ((1.0 + g) * a1, (1.0 + g) * a2);
    let (c1p, c2p) = (a1p.hypot(b1), a2p.hypot(b2));
    let hue =
        |b: f64, a: f64| if b == 0.0 && a == 0.0 { 0.0 } else { b.atan2(a).to_degrees().rem_euclid(360.0) };
    let (h1, h2) = (hue(b1, a1p), hue(b2, a2p));
    let chromatic = c1p * c2p != 0.0;
    let dh = match h2 - h1 {
        _ if !chromatic => 0.0,
        d if d > 180.0 => d - 360.0,
        d if d < -180.0 => d + 360.0,
        d => d,
    };
    let d_l = l2 - l1;
    let d_c = c2p - c1p;
    let d_h = 2.0 * (c1p * c2p).sqrt() * (dh / 2.0).to_radians().sin();
    let l_bar = (l1 + l2) / 2.0;
    let cp_bar = (c1p + c2p) / 2.0;
    let h_bar = if !chromatic {
        h1 + h2
    } else if (h1 - h2).abs() <= 180.0 {
        (h1 + h2) / 2.0
    } else if h1 + h2 < 360.0 {
        (h1 + h2 + 360.0) / 2.0
    } else {
        (h1 + h2 - 360.0) / 2.0
    };
    let cos = |deg: f64| deg.to_radians().cos();
    let t = 1.0 - 0.17 * cos(h_bar - 30.0) + 0.24 * cos(2.0 * h_bar) + 0.32 * cos(3.0 * h_bar + 6.0)
        - 0.20 * cos(4.0 * h_bar - 63.0);
    let d_theta = 30.0 * (-((h_bar - 275.0) / 25.0).powi(2)).exp();
    let r_c = 2.0 * seventh(cp_bar);
    let s_l = 1.0 + 0.015 * (l_bar - 50.0).powi(2) / (20.0 + (l_bar - 50.0).powi(2)).sqrt();
    let s_c = 1.0 + 0.045 * cp_bar;
    let s_h = 1.0 + 0.015 * cp_bar * t;
    let r_t = -(2.0 * d_theta).to_radians().sin() * r_c;
    let (x, y, z) = (d_l / s_l, d_c / s_c, d_h / s_h);
    (x * x + y * y + z * z + r_t * y * z).sqrt()
}

/// The difference of two figure colours as `vision` sees them.
pub fn difference(vision: Vision, a: Rgb, b: Rgb) -> f64 {
    ciede2000(lab(vision.linear(a)), lab(vision.linear(b)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::draw::palette;

    /// The least CIEDE2000 difference between two colours a figure tells apart, under every
    /// vision: well above the just-noticeable difference (about 1), and what Okabe–Ito's
    /// lightened fills keep under tritanopia.
    const LEAST: f64 = 7.0;

    #[test]
    fn ciede2000_gives_sharmas_test_data() {
        // Sharma, Wu and Dalal (2005), Table 1, pairs 1, 7 and 17.
        let cases = [
            ([50.0, 2.6772, -79.7751], [50.0, 0.0, -82.7485], 2.0425),
            ([50.0, 0.0, 0.0], [50.0, -1.0, 2.0], 2.3669),
            ([50.0, 2.5, 0.0], [73.0, 25.0, -18.0], 27.1492),
        ];
        for (p, q, want) in cases {
            let got = ciede2000(p, q);
            assert!((got - want).abs() < 5e-5, "{p:?} {q:?}: {got} against {want}");
            assert!((ciede2000(q, p) - want).abs() < 5e-5, "symmetric");
        }
    }

    #[test]
    fn the_dichromacies_confuse_what_they_should() {
        // Red and green, distinct to a trichromat, nearly merge for a deuteranope; blue and
        // green stay apart for her, and the simulation leaves white and black alone.
        let (red, green) = (Rgb(214, 39, 40), Rgb(44, 160, 44));
        assert!(difference(Vision::Normal, red, green) > 50.0);
        assert!(difference(Vision::Deuteranopia, red, green) < 12.0);
        assert!(difference(Vision::Deuteranopia, palette::BLUE, palette::GREEN) > 20.0);
        for v in Vision::ALL {
            assert!(difference(v, palette::WHITE, Rgb(255, 255, 255)) < 1e-9);
            let white = lab(v.linear(palette::WHITE));
            assert!((white[0] - 100.0).abs() < 0.5, "{v:?}: {white:?}");
        }
    }

    #[test]
    fn every_pair_a_figure_tells_apart_stays_apart_for_every_viewer() {
        let mut worst = (f64::INFINITY, String::new());
        for (group, colours) in palette::distinguished() {
            for (i, a) in colours.iter().enumerate() {
                for b in &colours[i + 1..] {
                    for v in Vision::ALL {
                        let d = difference(v, *a, *b);
                        if d < worst.0 {
                            worst = (d, format!("{group}: {a:?} and {b:?} under {v:?}"));
                        }
                        assert!(d >= LEAST, "{group}: {a:?} and {b:?} are {d:.1} apart under {v:?}");
                    }
                }
            }
        }
        assert!(worst.0.is_finite(), "some pairs were compared");
    }
}
