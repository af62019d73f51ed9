//! Matching a recorded trace against a case's expected steps, and saying every way they differ.
//!
//! - `Exact`: the trace is aligned with the expected steps by the fewest edits (an expected
//!   step of the same kind as a recorded one may stand against it, with its differing fields
//!   named; otherwise a step is **missing** from the trace or **extra** in it), so one step too
//!   many is "extra", not a run of substitutions.
//! - `Prefix`: the same alignment against the trace's first steps, without "extra" at the end.
//! - `Contains`: each expected step is looked for after the one matched before it; one not
//!   found there is **out of order** if it matches an earlier step, else **missing**, with the
//!   nearest recorded step of its kind (the fewest differing fields, then the closest) and
//!   those fields.
//!
//! Alignment is quadratic; beyond [`ALIGN_LIMIT`] expected × recorded steps the steps are
//! compared index by index instead (and the report says so).

use super::compare::{Difference, Tolerance, differences};
use super::replay::ExpectSteps;
use crate::trace::{Step, kind_of, step_line};
use crate::value::{Value, to_value};

/// The largest expected × recorded steps aligned by edits.
pub(crate) const ALIGN_LIMIT: usize = 250_000;

fn fields(ds: &[Difference]) -> String {
    ds.iter().map(|d| format!("\n      {d}")).collect()
}

/// Every way `got` fails to match `expect`, one report each (empty when they match).
pub(crate) fn match_steps(expect: &ExpectSteps, got: &[Step], tol: Tolerance) -> Vec<String> {
    let want = expect.steps();
    let wv: Vec<Value> = want.iter().map(to_value).collect();
    let gv: Vec<Value> = got.iter().map(to_value).collect();
    match expect {
        ExpectSteps::Exact(_) | ExpectSteps::Prefix(_) => {
            let prefix = matches!(expect, ExpectSteps::Prefix(_));
            ordered(want, got, &wv, &gv, tol, prefix)
        }
        ExpectSteps::Contains(_) => contains(want, got, &wv, &gv, tol),
    }
}

/// `Exact` and `Prefix`: an alignment by the fewest edits, each edit reported.
fn ordered(
    want: &[Step],
    got: &[Step],
    wv: &[Value],
    gv: &[Value],
    tol: Tolerance,
    prefix: bool,
) -> Vec<String> {
    let (n, m) = (want.len(), got.len());
    let m_used = if prefix { m.min(n + n / 2 + 8) } else { m };
    let mut out = Vec::new();
    if n * m_used > ALIGN_LIMIT {
        // Index by index.
        for i in 0..n {
            match got.get(i) {
                None => out.push(format!(
                    "expected step {i} is missing (the trace ends after {m} steps): {}",
                    step_line(&want[i])
                )),
                Some(g) => {
                    let ds = differences(&wv[i], &gv[i], tol);
                    if !ds.is_empty() {
                        out.push(format!("step {i} differs: got {}{}", step_line(g), fields(&ds)));
                    }
                }
            }
        }
        if !prefix && m > n {
            out.push(format!("{} extra steps from step {n}: {} ...", m - n, step_line(&got[n])));
        }
        return out;
    }
    // cost[i][j]: the fewest edits aligning want[i..] with got[j..m_used] (a prefix may leave
    // the rest of the trace unmatched at no cost).
    let same_kind = |i: usize, j: usize| kind_of(&want[i]) == kind_of(&got[j]);
    let matches = |i: usize, j: usize| same_kind(i, j) && differences(&wv[i], &gv[j], tol).is_empty();
    let mut cost = vec![vec![0usize; m_used + 1]; n + 1];
    let mut equal = vec![vec![false; m_used]; n];
    for i in (0..=n).rev() {
        for j in (0..=m_used).rev() {
            cost[i][j] = if i == n {
                if prefix { 0 } else { m_used - j }
            } else if j == m_used {
                n - i
            } else {
                equal[i][j] = matches(i, j);
                let diagonal = if equal[i][j] {
                    cost[i + 1][j + 1]
                } else if same_kind(i, j) {
                    cost[i + 1][j + 1] + 1
                } else {
                    usize::MAX
                };
                diagonal.min(cost[i + 1][j] + 1).min(cost[i][j + 1] + 1)
            };
        }
    }
    let (mut i, mut j) = (0, 0);
    while i < n || (j < m_used && !prefix) {
        if i == n {
            out.push(format!("extra step {j} in the trace: {}", step_line(&got[j])));
            j += 1;
        } else if j == m_used {
            out.push(format!("expected step {i} is missing: {}", step_line(&want[i])));
            i += 1;
        } else if equal[i][j] && cost[i][j] == cost[i + 1][j + 1] {
            (i, j) = (i + 1, j + 1);
        } else if !equal[i][j] && same_kind(i, j) && cost[i][j] == cost[i + 1][j + 1] + 1 {
            let ds = differences(&wv[i], &gv[j], tol);
            out.push(format!("expected step {i} differs from step {j} of the trace{}", fields(&ds)));
            (i, j) = (i + 1, j + 1);
        } else if cost[i][j] == cost[i + 1][j] + 1 {
            out.push(format!("expected step {i} is missing: {}", step_line(&want[i])));
            i += 1;
        } else {
            out.push(format!("extra step {j} in the trace: {}", step_line(&got[j])));
            j += 1;
        }
    }
    out
}

/// `Contains`: each expected step in order, any steps between.
fn contains(want: &[Step], got: &[Step], wv: &[Value], gv: &[Value], tol: Tolerance) -> Vec<String> {
    let mut out = Vec::new();
    let mut from = 0;
    let found_at = |i: usize, range: std::ops::Range<usize>| {
        range
            .into_iter()
            .find(|&j| kind_of(&want[i]) == kind_of(&got[j]) && differences(&wv[i], &gv[j], tol).is_empty())
    };
    for i in 0..want.len() {
        if let Some(j) = found_at(i, from..got.len()) {
            from = j + 1;
            continue;
        }
        let after = if from == 0 {
            String::new()
        } else {
            format!(" after step {} (where the one before matched)", from - 1)
        };
        if let Some(j) = found_at(i, 0..from) {
            out.push(format!(
                "expected step {i} is out of order: it is step {j} of the trace, not{after}: {}",
                step_line(&want[i])
            ));
            continue;
        }
        // The nearest step of its kind: the fewest differing fields, then the closest to
        // where it was looked for.
        let nearest = (0..got.len())
            .filter(|&j| kind_of(&want[i]) == kind_of(&got[j]))
            .map(|j| (differences(&wv[i], &gv[j], tol), j))
            .min_by_key(|(ds, j)| (ds.len(), j.abs_diff(from), *j));
        let mut line = format!("expected step {i} is missing from the trace{after}: {}", step_line(&want[i]));
        match nearest {
            Some((ds, j)) => {
                line.push_str(&format!("\n    nearest: step {j}, {}{}", step_line(&got[j]), fields(&ds)))
            }
            None => line.push_str("\n    the trace has no step of its kind"),
        }
        out.push(line);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trace::{ColourStep, Step};

    fn sector(given: u8, wrapped: f64) -> Step {
        Step::Colour(ColourStep::HueWrapped { given: f64::from(given), wrapped })
    }

    #[test]
    fn exact_names_a_missing_and_an_extra_step_not_substitutions() {
        let t = Tolerance::default();
        let got = [sector(0, 0.1), sector(1, 0.2), sector(2, 0.3)];
        let lines = match_steps(&ExpectSteps::Exact(vec![sector(0, 0.1), sector(2, 0.3)]), &got, t);
        assert_eq!(lines.len(), 1, "{lines:?}");
        assert!(lines[0].starts_with("extra step 1 in the trace"), "{lines:?}");
        let lines = match_steps(
            &ExpectSteps::Exact(vec![sector(0, 0.1), sector(1, 0.2), sector(2, 0.3), sector(3, 0.4)]),
            &got,
            t,
        );
        assert_eq!(lines.len(), 1, "{lines:?}");
        assert!(lines[0].starts_with("expected step 3 is missing"), "{lines:?}");
        let lines =
            match_steps(&ExpectSteps::Exact(vec![sector(0, 0.1), sector(1, 0.25), sector(2, 0.3)]), &got, t);
        assert_eq!(lines.len(), 1, "{lines:?}");
        assert!(
            lines[0].contains("expected step 1 differs from step 1") && lines[0].contains("wrapped"),
            "{lines:?}"
        );
        assert!(match_steps(&ExpectSteps::Prefix(vec![sector(0, 0.1)]), &got, t).is_empty());
    }

    #[test]
    fn contains_reports_every_missing_step_and_one_out_of_order() {
        let t = Tolerance::default();
        let got = [sector(0, 0.1), sector(1, 0.2), sector(2, 0.3)];
        let want = vec![sector(2, 0.3), sector(1, 0.2), sector(4, 0.5), sector(5, 0.3)];
        let lines = match_steps(&ExpectSteps::Contains(want), &got, t);
        assert_eq!(lines.len(), 3, "{lines:?}");
        assert!(
            lines[0]
                .starts_with("expected step 1 is out of order: it is step 1 of the trace, not after step 2"),
            "{lines:?}"
        );
        assert!(lines[1].starts_with("expected step 2 is missing"), "{lines:?}");
        // The nearest: sector 2's fraction 0.3 (one field differs) rather than others (two).
        assert!(lines[2].contains("nearest: step 2"), "{lines:?}");
    }
}
