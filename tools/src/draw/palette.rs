//! The colours the figures share, so that one thing has one colour across the whole set.
//!
//! Every hue is one of Okabe and Ito's eight ("Color Universal Design", 2002), chosen to stay
//! apart for readers with any of the three dichromacies; `vision.rs`'s test simulates
//! protanopia, deuteranopia and tritanopia on every group of colours a figure tells apart and
//! asserts a minimum CIEDE2000 difference between each pair.

/// An opaque colour, 8 bits a channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rgb(pub u8, pub u8, pub u8);

impl Rgb {
    /// A colour from channels in [0, 1] (clamped; NaN gives 0).
    pub fn from_unit(r: f64, g: f64, b: f64) -> Rgb {
        let q = |c: f64| if c.is_nan() { 0 } else { (c.clamp(0.0, 1.0) * 255.0).round() as u8 };
        Rgb(q(r), q(g), q(b))
    }

    /// A grey of intensity `i` in [0, 1].
    pub fn grey(i: f64) -> Rgb {
        Rgb::from_unit(i, i, i)
    }

    /// The tiny-skia colour.
    pub fn skia(self) -> tiny_skia::Color {
        tiny_skia::Color::from_rgba8(self.0, self.1, self.2, 255)
    }

    /// `self` mixed with white: `t` = 0 is `self`, 1 is white.
    pub fn tint(self, t: f64) -> Rgb {
        let m = |c: u8| (c as f64 + (255.0 - c as f64) * t).round() as u8;
        Rgb(m(self.0), m(self.1), m(self.2))
    }

    /// Black or white, whichever reads better on `self`.
    pub fn ink_on(self) -> Rgb {
        let y = 0.299 * self.0 as f64 + 0.587 * self.1 as f64 + 0.114 * self.2 as f64;
        if y > 140.0 { INK } else { WHITE }
    }
}

/// The background.
pub const WHITE: Rgb = Rgb(255, 255, 255);
/// Text and outlines.
pub const INK: Rgb = Rgb(25, 25, 25);
/// Secondary text (the notes' section, tick labels).
pub const MUTED: Rgb = Rgb(95, 95, 95);
/// Grid lines and cell borders.
pub const RULE: Rgb = Rgb(200, 200, 200);

/// The series colours, in order: Okabe and Ito's seven hues (blue, vermillion, bluish green,
/// orange, reddish purple, sky blue, yellow), then a mid grey. The one table of them: the
/// names below are its entries.
pub const SERIES: [Rgb; 8] = [
    Rgb(0, 114, 178),
    Rgb(213, 94, 0),
    Rgb(0, 158, 115),
    Rgb(230, 159, 0),
    Rgb(204, 121, 167),
    Rgb(86, 180, 233),
    Rgb(240, 228, 66),
    Rgb(127, 127, 127),
];
/// Okabe–Ito's blue.
pub const BLUE: Rgb = SERIES[0];
/// Okabe–Ito's vermillion.
pub const VERMILLION: Rgb = SERIES[1];
/// Okabe–Ito's bluish green.
pub const GREEN: Rgb = SERIES[2];
/// Okabe–Ito's orange.
pub const ORANGE: Rgb = SERIES[3];
/// Okabe–Ito's reddish purple.
pub const PURPLE: Rgb = SERIES[4];
/// Okabe–Ito's sky blue.
pub const SKY: Rgb = SERIES[5];
/// Okabe–Ito's yellow.
pub const YELLOW: Rgb = SERIES[6];
/// A mid grey, the eighth series colour.
pub const GREY: Rgb = SERIES[7];

/// A highlight: replaced cells, the current step, a construction line.
pub const ACCENT: Rgb = VERMILLION;

/// The `i`-th series colour (cycling).
pub fn series(i: usize) -> Rgb {
    SERIES[i % SERIES.len()]
}

/// How much white a fill mixes into its series colour: light enough for black text on it,
/// and (the palette test) still apart from every other fill under each dichromacy.
pub const FILL_TINT: f64 = 0.35;

/// The `i`-th fill: an area or a cell of the `i`-th thing (a polygon, a decision), the series
/// colour lightened so that black text reads on it.
pub fn fill(i: usize) -> Rgb {
    series(i).tint(FILL_TINT)
}

/// The dash of the `i`-th series line (`None`: solid), so that lines told apart by colour are
/// told apart by their stroke too.
pub fn dash(i: usize) -> Option<f32> {
    [None, Some(16.0), Some(6.0), Some(26.0)][i % 4]
}

/// The vectors of the illumination figures: normal, light, reflection, viewer.
pub const NORMAL: Rgb = GREEN;
/// The vector L towards the light.
pub const LIGHT: Rgb = ORANGE;
/// The reflection R.
pub const REFLECT: Rgb = PURPLE;
/// The vector V towards the viewer.
pub const VIEW: Rgb = BLUE;

/// A face removed by the back-face test (greyed out).
pub const BACK_FACE: Rgb = Rgb(178, 178, 178);
/// A face kept by the back-face test.
pub const FRONT_FACE: Rgb = SKY;

/// The groups of colours that a figure tells apart, each by name (for the palette test: every
/// pair in a group must stay apart under each simulated dichromacy).
pub fn distinguished() -> Vec<(&'static str, Vec<Rgb>)> {
    vec![
        ("the series", SERIES.to_vec()),
        ("the fills with the background and the ink", {
            let mut v: Vec<Rgb> = (0..7).map(fill).collect();
            v.extend([WHITE, INK]);
            v
        }),
        ("the vectors and the accent", vec![NORMAL, LIGHT, REFLECT, VIEW, ACCENT, INK]),
        ("front and back faces", vec![FRONT_FACE, BACK_FACE, WHITE]),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_channels_round_and_clamp() {
        assert_eq!(Rgb::from_unit(0.5, 2.0, -1.0), Rgb(128, 255, 0));
        assert_eq!(Rgb::from_unit(f64::NAN, 1.0, 0.0), Rgb(0, 255, 0));
        assert_eq!(Rgb(0, 0, 0).tint(1.0), WHITE);
        assert_eq!(WHITE.ink_on(), INK);
        assert_eq!(Rgb(0, 0, 0).ink_on(), WHITE);
    }

    #[test]
    fn black_text_reads_on_every_fill() {
        for i in 0..SERIES.len() {
            assert_eq!(fill(i).ink_on(), INK, "fill {i}");
        }
    }
}
