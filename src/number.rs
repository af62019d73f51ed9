//! Numbers in messages, printed short: `1e308` rather than the 309 digits of `{}`, `0.0289`
//! rather than `2.89e-2`, `2` rather than `2.0` or `2e0`.
//!
//! The digits are Rust's shortest round trip (the printed number reads back as the same
//! double), so a message can be pasted back into a file. Between 1e-4 and 1e16 the number is
//! written positionally (`0.0289`, `16384`, `-0.5`); outside that range in exponent form
//! (`1e308`, `5e-324`, `1.5e-7`).

use std::fmt;

/// A number to print short (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Short(pub f64);

impl fmt::Display for Short {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        let magnitude = x.abs();
        if !x.is_finite() || x == 0.0 || (1e-4..1e16).contains(&magnitude) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

/// `x` printed short.
pub fn short(x: f64) -> String {
    Short(x).to_string()
}

#[cfg(test)]
mod tests {
    use super::short;

    #[test]
    fn numbers_print_short_and_read_back_the_same() {
        for (x, want) in [
            (1e308, "1e308"),
            (-1e308, "-1e308"),
            (5e-324, "5e-324"),
            (0.0289, "0.0289"),
            (2.885760000000004e-2, "0.02885760000000004"),
            (2.0, "2"),
            (-0.5, "-0.5"),
            (16384.0, "16384"),
            (1.5e-7, "1.5e-7"),
            (1e16, "1e16"),
            (0.0, "0"),
            (f64::INFINITY, "inf"),
        ] {
            assert_eq!(short(x), want);
            if x.is_finite() {
                assert_eq!(want.parse::<f64>().unwrap(), x, "{want} reads back");
            }
        }
    }
}
