//! The figure of a `Motion` case (notes, Motion: geometric, kinematic, physical and procedural
//! specification): each object's path over the case's time span, sampled from the library's
//! own rig (keyframes interpolated, kinematics in closed form, physics integrated, rules
//! applied), its position at each of the case's times marked and labelled with the time.

use anyhow::Result;
use chiaro::corpus::cases::motion::MotionCase;
use chiaro::motion::Motion;
use chiaro::motion::rig::Rig;
use chiaro::trace::{MotionStep, NoTrace, Recorder, Step};

use crate::draw::chart::{Axis, Chart};
use crate::draw::frame::{self, SMALL, TOP};
use crate::draw::legend::{self, Entry, Swatch};
use crate::draw::palette::{INK, MUTED, RULE, dash, series};
use crate::draw::place::Bounds;
use crate::draw::text::Style;
use crate::draw::view::{View, bounds};
use crate::draw::{Align, Canvas};
use crate::figs::num;

/// The method of a motion, in the notes' words.
fn method(m: Option<&Motion>) -> &'static str {
    match m {
        None => "at rest",
        Some(Motion::Geometric(_)) => "geometric: keyframes interpolated",
        Some(Motion::Kinematic(_)) => "kinematic: position, velocity, acceleration",
        Some(Motion::Physical(_)) => "physical: mass and forces, integrated",
        Some(Motion::Procedural(_)) => "procedural: a rule relating it to another",
    }
}

/// How many samples of each path.
const SAMPLES: usize = 240;

/// Draws the case: the paths in the x–y plane (y down, as on the screen), the case's times
/// marked on them.
pub fn draw(c: &mut Canvas, case: &MotionCase) -> Result<()> {
    let until = case.times.iter().copied().fold(0.0f64, f64::max);
    if !until.is_finite() || case.objects.is_empty() {
        anyhow::bail!("the case has no objects or no finite times to draw");
    }
    let mut rig = Rig::new(case.objects.clone(), until, "objects")?;
    let n = case.objects.len();
    let mut paths = vec![Vec::new(); n];
    for k in 0..=SAMPLES {
        let t = until * k as f64 / SAMPLES as f64;
        for (i, p) in rig.frame(t, &mut NoTrace).poses.iter().enumerate() {
            paths[i].push((p.position.x, p.position.y));
        }
    }
    let mut marks = vec![Vec::new(); n];
    let mut rig = Rig::new(case.objects.clone(), until, "objects")?;
    let mut times = case.times.clone();
    times.sort_by(f64::total_cmp);
    // A kinematic object's velocity at each time, from the closed form's own step.
    let mut velocities: Vec<Vec<Option<(f64, f64)>>> = vec![Vec::new(); n];
    for &t in &times {
        let mut rec = Recorder::new();
        for (i, p) in rig.frame(t, &mut rec).poses.iter().enumerate() {
            marks[i].push((t, p.position.x, p.position.y));
            let v = rec.steps().iter().find_map(|s| match s {
                Step::Motion(MotionStep::Kinematic { object, velocity, .. })
                    if *object == case.objects[i].name =>
                {
                    Some((velocity[0], velocity[1]))
                }
                _ => None,
            });
            velocities[i].push(v);
        }
    }
    let energy = energies(case, until)?;
    frame::title(c, "Motion: each object's path", &frame::section(&case.source));
    let (lo, hi) = bounds(paths.iter().flatten().copied()).unwrap_or(((0.0, 0.0), (1.0, 1.0)));
    let pad = 0.08 * (hi.0 - lo.0).max(hi.1 - lo.1).max(1e-6);
    let rect = (90.0, TOP + 40.0, 900.0, 800.0);
    let view = View::fit((lo.0 - pad, lo.1 - pad), (hi.0 + pad, hi.1 + pad), rect);
    c.stroke_rect(rect.0, rect.1, rect.2, rect.3, RULE, 1.0);
    let area = Bounds::new(rect.0, rect.1, rect.0 + rect.2, rect.1 + rect.3);
    let mut entries = Vec::new();
    for (i, path) in paths.iter().enumerate() {
        let pts: Vec<(f32, f32)> = path.iter().map(|p| view.at(p.0, p.1)).collect();
        c.polyline(&pts, series(i), 4.0, dash(i));
        let o = &case.objects[i];
        entries.push(Entry::new(
            series(i),
            if dash(i).is_some() { Swatch::Dashed } else { Swatch::Line },
            format!("{}: {}", o.name, method(o.motion.as_ref())),
        ));
    }
    // Velocity arrows, the longest 110 pixels long, drawn before the time labels avoid them.
    let fastest = velocities.iter().flatten().flatten().map(|v| v.0.hypot(v.1)).fold(0.0, f64::max);
    let per_unit = if fastest > 0.0 { 110.0 / fastest } else { 0.0 };
    let mut arrows = Vec::new();
    for (i, ms) in marks.iter().enumerate() {
        let mut said: Option<(f64, f64)> = None; // a constant velocity is named once
        for ((_, x, y), v) in ms.iter().zip(&velocities[i]) {
            let Some(v) = v else { continue };
            let at = view.at(*x, *y);
            let tip = (at.0 + (v.0 * per_unit) as f32, at.1 + (v.1 * per_unit) as f32);
            c.arrow(at, tip, INK, 2.5, 14.0);
            if said != Some(*v) {
                arrows.push((tip, *v));
                said = Some(*v);
            }
        }
    }
    for (i, ms) in marks.iter().enumerate() {
        for (t, x, y) in ms {
            let at = view.at(*x, *y);
            c.disc(at, 7.0, series(i));
            c.circle(at, 7.0, INK, 1.5);
            c.label_near(&format!("t = {}", num(*t, 3)), at, Style::new(SMALL - 8.0, INK), &area);
        }
    }
    for (tip, v) in &arrows {
        c.label_near(
            &format!("v = ({}, {})", num(v.0, 3), num(v.1, 3)),
            *tip,
            Style::new(SMALL - 8.0, INK),
            &area,
        );
    }
    if !arrows.is_empty() {
        entries.push(Entry::new(INK, Swatch::Line, "→ velocity v at that time"));
    }
    let size = SMALL - 6.0;
    let (_, lh) = legend::measure(&entries, size);
    legend::draw(c, &entries, 1020.0, TOP + 40.0, size);
    let mut y = TOP + 40.0 + lh + 40.0;
    let style = Style::new(SMALL - 6.0, INK);
    for (i, ms) in marks.iter().enumerate() {
        for (t, x, yy) in ms.iter().take(6) {
            let line =
                format!("{} at t = {}: ({}, {})", case.objects[i].name, num(*t, 3), num(*x, 3), num(*yy, 3));
            c.text(&line, 1020.0, y, Align::Left, crate::draw::text::fitted(&line, style, 560.0));
            y += 26.0;
            if y > if energy.is_some() { 560.0 } else { 960.0 } {
                break;
            }
        }
    }
    if let Some((name, points)) = &energy {
        energy_chart(c, name, points);
    }
    c.text(
        "x across, y down (as on the screen)",
        rect.0,
        rect.1 + rect.3 + 30.0,
        Align::Left,
        Style::new(SMALL - 6.0, MUTED),
    );
    Ok(())
}

/// The energy of a case's first physical object over its time span, from the integrator's own
/// `Energy` steps: its name and (t, kinetic, potential, total) at each sample. `None` when no
/// object moves physically.
fn energies(case: &MotionCase, until: f64) -> Result<Option<(String, Vec<[f64; 4]>)>> {
    let Some(o) = case.objects.iter().find(|o| matches!(o.motion, Some(Motion::Physical(_)))) else {
        return Ok(None);
    };
    let mut rig = Rig::new(case.objects.clone(), until, "objects").map_err(|e| anyhow::anyhow!("{e}"))?;
    let mut points = Vec::new();
    for k in 0..=SAMPLES / 2 {
        let mut rec = Recorder::new();
        rig.frame(until * k as f64 / (SAMPLES / 2) as f64, &mut rec);
        points.extend(rec.steps().iter().filter_map(|s| match s {
            Step::Motion(MotionStep::Energy { object, t, kinetic, potential, total, .. })
                if *object == o.name =>
            {
                Some([*t, *kinetic, *potential, *total])
            }
            _ => None,
        }));
    }
    Ok(Some((o.name.clone(), points)))
}

/// The energy chart at the bottom right: kinetic, potential and their total against t, each
/// named at its end.
fn energy_chart(c: &mut Canvas, name: &str, points: &[[f64; 4]]) {
    let (lo, hi) = points
        .iter()
        .flat_map(|p| p[1..].iter().copied())
        .fold((0.0f64, 0.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
    let pad = ((hi - lo) * 0.08).max(1e-9);
    let until = points.iter().map(|p| p[0]).fold(0.0, f64::max).max(1e-9);
    let chart = Chart::new(
        (1120.0, 640.0, 330.0, 200.0),
        Axis::linear(0.0, until, "t"),
        Axis::linear(lo - pad, hi + pad, format!("the energy of {name}")),
    );
    chart.axes(c);
    let area = Bounds::new(1020.0, 600.0, 1590.0, 960.0);
    for (k, what) in ["kinetic", "potential", "total"].into_iter().enumerate() {
        let line: Vec<(f64, f64)> = points.iter().map(|p| (p[0], p[k + 1])).collect();
        chart.line(c, &line, series(k), 3.0, dash(k));
        if let Some(end) = line.last().and_then(|&(t, v)| chart.map(t, v)) {
            c.label_near(what, end, Style::new(SMALL - 8.0, INK), &area);
        }
    }
}
