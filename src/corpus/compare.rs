//! Field-by-field comparison of two [`Value`]s with a relative-and-absolute float tolerance,
//! reporting every place where they differ.

use std::fmt;

use serde::de::{self, MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize};

use crate::value::Value;

/// How close a computed float must be to the expected one: `|got − expected| ≤ atol + rtol ·
/// |expected|` (numpy's `isclose`).
///
/// In a case, `tolerance: 1e-6` is an absolute tolerance alone (`rtol` 0), and `tolerance:
/// (rtol: 1e-6, atol: 1e-12)` sets both (a field left out takes its default). Without
/// `tolerance`, the defaults hold: `rtol` 1e-9 (nine significant digits, far above the
/// rounding of f64 arithmetic on the notes' small inputs) and `atol` 1e-15 (so that an
/// expected 0 accepts a rounding residue, but an expected 1e-14 is not met by 0).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Tolerance {
    /// Relative to the expected value's magnitude.
    pub rtol: f64,
    /// Absolute: what is allowed on its own, for expected values near 0.
    pub atol: f64,
}

impl Tolerance {
    /// The default relative tolerance.
    pub(crate) const DEFAULT_RTOL: f64 = 1e-9;
    /// The default absolute tolerance.
    pub(crate) const DEFAULT_ATOL: f64 = 1e-15;
    /// No difference allowed at all.
    pub(crate) const EXACT: Tolerance = Tolerance { rtol: 0.0, atol: 0.0 };

    /// An absolute tolerance alone.
    pub(crate) fn absolute(atol: f64) -> Tolerance {
        Tolerance { rtol: 0.0, atol }
    }

    /// How far from `expected` a value may be.
    pub fn allowed(&self, expected: f64) -> f64 {
        self.atol + self.rtol * expected.abs()
    }

    /// Whether the tolerance could not tell `expected` (non-zero) from 0: a vacuous check.
    pub(crate) fn admits_zero_for(&self, expected: f64) -> bool {
        expected != 0.0 && expected.is_finite() && self.allowed(expected) >= expected.abs()
    }
}

impl Default for Tolerance {
    fn default() -> Self {
        Tolerance { rtol: Self::DEFAULT_RTOL, atol: Self::DEFAULT_ATOL }
    }
}

impl fmt::Display for Tolerance {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.rtol, self.atol) {
            (0.0, a) => write!(f, "atol {}", short(a)),
            (r, 0.0) => write!(f, "rtol {}", short(r)),
            (r, a) => write!(f, "rtol {}, atol {}", short(r), short(a)),
        }
    }
}

/// A number for a reader: at most four significant digits, no exponent for everyday sizes
/// (`0.0289`, `2`, `1e-9`).
pub fn short(x: f64) -> String {
    if !x.is_finite() || x == 0.0 {
        return format!("{x}");
    }
    let magnitude = x.abs().log10().floor();
    if (-4.0..6.0).contains(&magnitude) {
        let decimals = (3.0 - magnitude).max(0.0) as usize;
        let s = format!("{x:.decimals$}");
        if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_owned() } else { s }
    } else {
        let s = format!("{x:.3e}");
        let (mantissa, exponent) = s.split_once('e').unwrap_or((&s, "0"));
        let mantissa = if mantissa.contains('.') {
            mantissa.trim_end_matches('0').trim_end_matches('.')
        } else {
            mantissa
        };
        format!("{mantissa}e{exponent}")
    }
}

fn checked<E: de::Error>(name: &str, x: f64) -> Result<f64, E> {
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(E::custom(format!("tolerance: {name} must be a finite number ≥ 0, not {x}")))
    }
}

impl<'de> Deserialize<'de> for Tolerance {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Tolerance;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("an absolute tolerance (a number ≥ 0) or (rtol: .., atol: ..)")
            }
            fn visit_f64<E: de::Error>(self, x: f64) -> Result<Tolerance, E> {
                Ok(Tolerance::absolute(checked("the absolute tolerance", x)?))
            }
            fn visit_i64<E: de::Error>(self, x: i64) -> Result<Tolerance, E> {
                self.visit_f64(x as f64)
            }
            fn visit_u64<E: de::Error>(self, x: u64) -> Result<Tolerance, E> {
                self.visit_f64(x as f64)
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Tolerance, A::Error> {
                let mut t = Tolerance::default();
                while let Some(key) = map.next_key::<String>()? {
                    let x: f64 = map.next_value()?;
                    match key.as_str() {
                        "rtol" => t.rtol = checked("rtol", x)?,
                        "atol" => t.atol = checked("atol", x)?,
                        _ => return Err(de::Error::unknown_field(&key, &["rtol", "atol"])),
                    }
                }
                Ok(t)
            }
        }
        d.deserialize_any(V)
    }
}

/// One place where two values differ.
#[derive(Debug, Clone, PartialEq)]
pub struct Difference {
    /// Where, as a path: `depth[3]`, `DepthTest.z`.
    pub path: String,
    /// The expected value there, as text.
    pub expected: String,
    /// The computed value there, as text.
    pub got: String,
    /// For two finite floats: `|expected - got|`, and how much the tolerance allowed.
    pub float_difference: Option<(f64, f64)>,
}

impl fmt::Display for Difference {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let at = if self.path.is_empty() { "(top)" } else { &self.path };
        write!(f, "at {at}: expected {}, got {}", self.expected, self.got)?;
        if let Some((d, allowed)) = self.float_difference {
            write!(f, " (difference {}, tolerance {})", short(d), short(allowed))?;
        }
        Ok(())
    }
}

/// Whether two floats are equal within `tolerance`: the same infinity, or finite and no
/// further apart than it allows. NaN equals nothing.
pub(crate) fn floats_match(expected: f64, got: f64, tolerance: Tolerance) -> bool {
    if expected.is_infinite() || got.is_infinite() {
        return expected == got;
    }
    (expected - got).abs() <= tolerance.allowed(expected)
}

/// The first difference between `expected` and `got`, or `None` if they match.
pub(crate) fn first_difference(expected: &Value, got: &Value, tolerance: Tolerance) -> Option<Difference> {
    differences(expected, got, tolerance).into_iter().next()
}

/// Every difference between `expected` and `got`, in the order of the expected value.
pub fn differences(expected: &Value, got: &Value, tolerance: Tolerance) -> Vec<Difference> {
    let mut found = Vec::new();
    diff(expected, got, tolerance, &mut String::new(), &mut found);
    found
}

fn mismatch(path: &str, expected: &Value, got: &Value, float_difference: Option<(f64, f64)>) -> Difference {
    Difference {
        path: path.to_owned(),
        expected: expected.to_string(),
        got: got.to_string(),
        float_difference,
    }
}

/// Appends `.name` (or `name` at the top) to the path.
fn push_name(path: &mut String, name: &str) {
    if !path.is_empty() {
        path.push('.');
    }
    path.push_str(name);
}

fn diff(expected: &Value, got: &Value, tol: Tolerance, path: &mut String, found: &mut Vec<Difference>) {
    use Value as V;
    let as_float = |v: &Value| match *v {
        V::Float(x) => Some(x),
        V::Int(i) => Some(i as f64),
        _ => None,
    };
    let len = path.len();
    match (expected, got) {
        (V::Float(_), V::Float(_) | V::Int(_)) | (V::Int(_), V::Float(_)) => {
            let (Some(e), Some(g)) = (as_float(expected), as_float(got)) else { return };
            if !floats_match(e, g, tol) {
                let d = (e.is_finite() && g.is_finite()).then(|| ((e - g).abs(), tol.allowed(e)));
                found.push(mismatch(path, expected, got, d));
            }
        }
        (V::Some(e), V::Some(g)) => diff(e, g, tol, path, found),
        (V::Seq(e), V::Seq(g)) => {
            for (i, (ei, gi)) in e.iter().zip(g).enumerate() {
                path.push_str(&format!("[{i}]"));
                diff(ei, gi, tol, path, found);
                path.truncate(len);
            }
            if e.len() != g.len() {
                let what = |n: usize| V::Str(format!("{n} items"));
                found.push(mismatch(&format!("{path}.len"), &what(e.len()), &what(g.len()), None));
            }
        }
        (V::Fields(e), V::Fields(g)) => {
            for (key, ev) in e {
                push_name(path, key);
                match g.iter().find(|(k, _)| k == key) {
                    Some((_, gv)) => diff(ev, gv, tol, path, found),
                    None => found.push(mismatch(path, ev, &V::Str("<missing>".into()), None)),
                }
                path.truncate(len);
            }
        }
        (V::Variant(en, ei), V::Variant(gn, gi)) if en == gn => {
            push_name(path, en);
            diff(ei, gi, tol, path, found);
            path.truncate(len);
        }
        // A row of a picture (one character per pixel): every differing column.
        (V::Str(e), V::Str(g))
            if e != g && is_picture_row(path) && e.chars().count() == g.chars().count() =>
        {
            for (col, (a, b)) in e.chars().zip(g.chars()).enumerate().filter(|(_, (a, b))| a != b) {
                found.push(Difference {
                    path: format!("{path} column {col}"),
                    expected: format!("'{a}'"),
                    got: format!("'{b}'"),
                    float_difference: None,
                });
            }
        }
        _ if expected == got => {}
        _ => found.push(mismatch(path, expected, got, None)),
    }
}

/// Whether `path` names a row of a picture: `rows[3]`, `output.rows[0]`.
fn is_picture_row(path: &str) -> bool {
    path.rsplit('.').next().is_some_and(|last| last.starts_with("rows[") && last.ends_with(']'))
}

/// Every finite non-zero float expected in `value` that `tolerance` could not tell from 0,
/// with its path: such an expectation checks nothing.
pub fn vacuous_expectations(value: &Value, tolerance: Tolerance) -> Vec<String> {
    let mut found = Vec::new();
    walk_floats(value, &mut String::new(), &mut |path, x| {
        if tolerance.admits_zero_for(x) {
            found.push(format!(
                "{}: {x:?} within {tolerance} of 0",
                if path.is_empty() { "(top)" } else { path }
            ));
        }
    });
    found
}

fn walk_floats(value: &Value, path: &mut String, visit: &mut impl FnMut(&str, f64)) {
    let len = path.len();
    match value {
        Value::Float(x) => visit(path, *x),
        Value::Some(v) => walk_floats(v, path, visit),
        Value::Seq(items) => {
            for (i, v) in items.iter().enumerate() {
                path.push_str(&format!("[{i}]"));
                walk_floats(v, path, visit);
                path.truncate(len);
            }
        }
        Value::Fields(fields) => {
            for (k, v) in fields {
                push_name(path, k);
                walk_floats(v, path, visit);
                path.truncate(len);
            }
        }
        Value::Variant(name, v) => {
            push_name(path, name);
            walk_floats(v, path, visit);
            path.truncate(len);
        }
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::value::to_value;

    #[test]
    fn floats_within_tolerance_match_and_outside_report_the_difference() {
        let abs = Tolerance::absolute(1e-9);
        let e = to_value(&(1.0_f64, vec![f64::INFINITY, 2.0]));
        assert!(first_difference(&e, &to_value(&(1.0 + 1e-10, vec![f64::INFINITY, 2.0])), abs).is_none());
        let d = first_difference(&e, &to_value(&(1.0, vec![f64::INFINITY, 2.5])), abs).unwrap();
        assert_eq!(d.path, "[1][1]");
        assert_eq!(d.float_difference, Some((0.5, 1e-9)));
        assert_eq!(d.to_string(), "at [1][1]: expected 2.0, got 2.5 (difference 0.5, tolerance 1e-9)");
        assert!(first_difference(&e, &to_value(&(1.0, vec![f64::NEG_INFINITY, 2.0])), abs).is_some());
    }

    #[test]
    fn every_difference_is_reported_not_only_the_first() {
        let e = to_value(&(1.0_f64, vec![2.0_f64, 3.0], "a"));
        let g = to_value(&(1.5_f64, vec![2.0_f64, 3.5, 4.0], "b"));
        let paths: Vec<String> =
            differences(&e, &g, Tolerance::default()).into_iter().map(|d| d.path).collect();
        assert_eq!(paths, ["[0]", "[1][1]", "[1].len", "[2]"]);
    }

    #[test]
    fn a_picture_names_row_and_column() {
        #[derive(serde::Serialize)]
        struct Picture {
            rows: Vec<&'static str>,
        }
        let e = to_value(&Picture { rows: vec!["AAAA", "AAAAB"] });
        let g = to_value(&Picture { rows: vec!["AAAA", "AABAC"] });
        let lines: Vec<String> =
            differences(&e, &g, Tolerance::default()).iter().map(|d| d.to_string()).collect();
        assert_eq!(
            lines,
            ["at rows[1] column 2: expected 'A', got 'B'", "at rows[1] column 4: expected 'B', got 'C'"]
        );
    }

    #[test]
    fn the_rule_is_relative_and_absolute() {
        let t = Tolerance { rtol: 1e-3, atol: 1e-6 };
        assert!(floats_match(1000.0, 1000.9, t));
        assert!(!floats_match(1000.0, 1001.1, t));
        assert!(floats_match(0.0, 9e-7, t));
        assert!(!floats_match(0.0, 2e-6, t));
        // The defaults tell a tiny expectation from 0.
        assert!(!floats_match(1.7e-14, 0.0, Tolerance::default()));
        assert!(!floats_match(3.556e-14, 0.0, Tolerance::default()));
        assert!(floats_match(0.0, 1e-16, Tolerance::default()));
        assert!(Tolerance::absolute(1e-9).admits_zero_for(3.556e-14));
        assert!(!Tolerance::default().admits_zero_for(3.556e-14));
    }

    #[test]
    fn nan_matches_nothing() {
        assert!(!floats_match(f64::NAN, f64::NAN, Tolerance::absolute(1.0)));
    }

    #[test]
    fn numbers_print_short() {
        assert_eq!(short(0.028857600000000004), "0.02886");
        assert_eq!(short(2.0), "2");
        assert_eq!(short(1e-9), "1e-9");
        assert_eq!(short(3.556e-14), "3.556e-14");
        assert_eq!(short(611.26), "611.3");
        assert_eq!(short(-0.5), "-0.5");
    }

    #[test]
    fn a_tolerance_reads_as_a_number_or_both_parts_and_refuses_negatives_and_nan() {
        let read = |s: &str| crate::ron_io::ron_options().from_str::<Tolerance>(s);
        assert_eq!(read("1e-6").unwrap(), Tolerance::absolute(1e-6));
        assert_eq!(read("0").unwrap(), Tolerance::EXACT);
        assert_eq!(read("(rtol: 1e-6)").unwrap(), Tolerance { rtol: 1e-6, atol: Tolerance::DEFAULT_ATOL });
        assert_eq!(read("(atol: 0.5, rtol: 0.0)").unwrap(), Tolerance::absolute(0.5));
        for bad in ["-1e-9", "NaN", "inf", "(rtol: -1.0)", "(atol: NaN)"] {
            let e = read(bad).unwrap_err().to_string();
            assert!(e.contains("must be a finite number ≥ 0"), "{bad}: {e}");
        }
        assert!(read("(tol: 1.0)").is_err());
    }
}
