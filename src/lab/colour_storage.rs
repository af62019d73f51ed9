//! Storing a colour model's components in n bits, and the round trip RGB → model → RGB through
//! that storage (issue 9, the colour chart: the error of an 8-bit path against the f64 path).
//!
//! Each component is kept as an unsigned code of `bits` bits, by its range
//! ([`Model::ranges`]):
//! - a **closed range** [lo, hi] is cut into 2^bits − 1 equal steps, code
//!   k = round((v − lo)/(hi − lo) · (2^bits − 1)) clamped to the codes, value lo + k·(hi − lo)/(2^bits − 1)
//!   (how an 8-bit image stores R, G, B: 0 → 0, 1 → 255);
//! - a **hue** goes round the circle in 2^bits equal steps, code k = round(h/360 · 2^bits)
//!   mod 2^bits, value k · 360/2^bits (so 0° and 360° are one code, and 8 bits step by 1.40625°).
//!
//! A symmetric range such as YIQ's I ∈ [−0.596, 0.596] has an even number of codes, so its
//! centre 0 falls between two: a grey's I = 0 is stored as +0.0023, and greys come back
//! slightly tinted. That is storage, not the conversion, and the colour chart shows it.
//!
//! Rounding halves go away from zero. Non-finite values are stored as code 0.
//! [`Storage`] and [`RoundTrip`] prepare the scales once, so the chart times the storage and
//! the conversion, not the set-up. Rejected: integer-only conversions (the 8-bit HSV of
//! embedded code): faster, but a second implementation of each model whose error would mix
//! the storage with its own shortcuts; here the conversion is the f64 one, and only the
//! storage differs.

use crate::colour::Rgb;
use crate::colour::{Model, Range};
use crate::trace::NoTrace;

/// How one component is stored: its codes and the scales between code and value.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Component {
    /// A hue (wraps round the circle) rather than a closed range.
    hue: bool,
    /// The value of code 0.
    lo: f64,
    /// Codes per unit of value.
    to_code: f64,
    /// The width of the range (360 for a hue, whose codes span it with one more step).
    width: f64,
    /// The steps the codes cut the width into: 2^bits for a hue, 2^bits − 1 for a range.
    steps: f64,
    /// The largest code.
    top: u32,
}

impl Component {
    fn new(range: Range, bits: u32) -> Component {
        let top = ((1u64 << bits.clamp(1, 32)) - 1) as u32;
        match range {
            Range::Degrees => {
                let n = f64::from(top) + 1.0;
                Component { hue: true, lo: 0.0, to_code: n / 360.0, width: 360.0, steps: n, top }
            }
            Range::Closed(lo, hi) => {
                let width = if hi > lo { hi - lo } else { 1.0 };
                Component {
                    hue: false,
                    lo,
                    to_code: f64::from(top) / width,
                    width,
                    steps: f64::from(top),
                    top,
                }
            }
        }
    }

    #[inline]
    fn encode(&self, v: f64) -> u32 {
        if !v.is_finite() {
            return 0;
        }
        // Round half away from zero by truncating |x| + ½: `f64::round` is a library call on
        // the baseline x86-64 target, and this is the inner loop of the chart's timing.
        let x = (v - self.lo) * self.to_code;
        if self.hue {
            let k = if x >= 0.0 { (x + 0.5) as i64 } else { -((0.5 - x) as i64) };
            // Round the circle: 2^bits codes, so the wrap is a mask (also for negative k).
            (k & i64::from(self.top)) as u32
        } else {
            (x.clamp(0.0, f64::from(self.top)) + 0.5) as u32
        }
    }

    #[inline]
    fn decode(&self, code: u32) -> f64 {
        // k · width / steps, in that order: code k of [0, 1] in 8 bits is exactly k/255.
        self.lo + f64::from(code.min(self.top)) * self.width / self.steps
    }
}

/// The storage of a model's triples in `bits` bits per component (1 to 32), prepared once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Storage {
    components: [Component; 3],
}

impl Storage {
    /// The storage of `model` (its [`Model::ranges`]) with `bits` bits per component.
    pub fn new(model: Model, bits: u32) -> Storage {
        let ranges = model.ranges();
        Storage { components: [0, 1, 2].map(|i| Component::new(ranges[i], bits)) }
    }

    /// The codes of a triple.
    #[inline]
    pub fn encode(&self, values: [f64; 3]) -> [u32; 3] {
        [0, 1, 2].map(|i| self.components[i].encode(values[i]))
    }

    /// The triple of codes.
    #[inline]
    pub fn decode(&self, codes: [u32; 3]) -> [f64; 3] {
        [0, 1, 2].map(|i| self.components[i].decode(codes[i]))
    }

    /// A triple after storage.
    #[inline]
    pub fn store(&self, values: [f64; 3]) -> [f64; 3] {
        self.decode(self.encode(values))
    }
}

/// The round trip RGB → model → RGB of colours of the unit cube, prepared once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoundTrip {
    model: Model,
    /// With storage: the model's triple and the RGB result are stored on the way, as an image
    /// path would (the result clamped to the cube first). Without: f64 throughout.
    storage: Option<(Storage, Storage)>,
}

impl RoundTrip {
    /// The round trip through `model`, storing in `bits` bits (None: all in f64).
    pub fn new(model: Model, bits: Option<u32>) -> RoundTrip {
        RoundTrip { model, storage: bits.map(|b| (Storage::new(model, b), Storage::new(Model::Rgb, b))) }
    }

    /// The colour after the round trip.
    #[inline]
    pub fn run(&self, c: Rgb) -> Rgb {
        let triple = self.model.from_rgb(c, &mut NoTrace);
        match &self.storage {
            None => self.model.to_rgb(triple, &mut NoTrace),
            Some((model, rgb)) => {
                let back = self.model.to_rgb(model.store(triple), &mut NoTrace).clamped();
                Rgb::from_array(rgb.store(back.to_array()))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eight_bit_rgb_has_255_steps_rounded_to_nearest() {
        // 0.5 · 255 = 127.5 → 128 (half away from zero), which reads back as 128/255.
        let rgb = Storage::new(Model::Rgb, 8);
        assert_eq!(rgb.encode([0.0, 1.0, 0.5]), [0, 255, 128]);
        assert_eq!(rgb.decode([0, 255, 128]), [0.0, 1.0, 128.0 / 255.0]);
        // Out of range clamps; not finite is code 0.
        assert_eq!(rgb.encode([1.2, -0.1, f64::NAN]), [255, 0, 0]);
    }

    #[test]
    fn an_eight_bit_hue_steps_by_1_40625_degrees_round_the_circle() {
        // 256 codes for 360°: 180° → 128 exactly; 1° → 0.711 → 1 → 1.40625°;
        // 359.9° → 255.93 → 256, which is code 0 again (0°); −90° → −64 → 192 (270°).
        let hsv = Storage::new(Model::Hsv, 8);
        assert_eq!(hsv.encode([180.0, 0.0, 1.0])[0], 128);
        assert_eq!(hsv.decode([128, 0, 255])[0], 180.0);
        assert_eq!(hsv.encode([1.0, 0.0, 0.0])[0], 1);
        assert_eq!(hsv.decode([1, 0, 0])[0], 1.40625);
        assert_eq!(hsv.encode([359.9, 0.0, 0.0])[0], 0);
        assert_eq!(hsv.encode([-90.0, 0.0, 0.0])[0], 192);
    }

    #[test]
    fn a_symmetric_eight_bit_range_cannot_store_zero() {
        // YIQ's I ∈ [−0.596, 0.596]: 0 is (0.596/1.192) · 255 = 127.5 → 128, which reads
        // back as −0.596 + 128 · 1.192/255 = −0.596 + 0.598337… = 0.002337…
        let yiq = Storage::new(Model::Yiq, 8);
        assert_eq!(yiq.encode([0.5, 0.0, 0.0])[1], 128);
        let i = yiq.store([0.5, 0.0, 0.0])[1];
        assert!((i - 0.0023372549).abs() < 1e-9, "{i}");
    }

    #[test]
    fn the_f64_path_returns_the_colour_and_cmy_survives_eight_bits_exactly() {
        let c = Rgb::new(10.0 / 255.0, 200.0 / 255.0, 255.0 / 255.0);
        for model in [Model::Hsv, Model::Hls, Model::Yiq, Model::Cmy] {
            let back = RoundTrip::new(model, None).run(c);
            assert!(
                (back.r - c.r).abs() < 1e-12 && (back.g - c.g).abs() < 1e-12 && (back.b - c.b).abs() < 1e-12
            );
        }
        // C = 1 − R: (1 − k/255) · 255 rounds back to 255 − k.
        assert_eq!(RoundTrip::new(Model::Cmy, Some(8)).run(c), c);
        // A grey through 8-bit YIQ picks up the stored I = 0.0023373 and Q = −0.523 +
        // 128 · 1.046/255 = 0.0020510 (Y = 128/255 is stored exactly). With the exact inverse:
        // R = Y + 0.95569 I + 0.61986 Q = Y + 0.0035050 → 128 + 0.894 levels → 129,
        // G = Y − 0.27158 I − 0.64687 Q = Y − 0.0019615 → 128 − 0.5002 levels → 127,
        // B = Y − 1.10818 I + 1.70506 Q = Y + 0.0009069 → 128 + 0.231 levels → 128.
        let grey = Rgb::new(128.0 / 255.0, 128.0 / 255.0, 128.0 / 255.0);
        let back = RoundTrip::new(Model::Yiq, Some(8)).run(grey);
        assert_eq!(back, Rgb::new(129.0 / 255.0, 127.0 / 255.0, 128.0 / 255.0));
    }
}
