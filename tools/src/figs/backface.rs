//! Back-face detection, from a `BackFace` case's trace (notes, Back face Detection & Removal:
//! a polygon faces the viewer when N·V > 0).
//!
//! One panel per polygon of the scene, in scene order. On the left of a panel the polygon on
//! the screen (the other polygons as faint outlines, its vertices numbered so the winding that
//! gives N can be read), filled in the front-face colour when the test kept it and greyed out
//! when it removed it. On the right the polygon seen edge-on in the plane of N and V: the
//! normal N of the light side, the vector V towards the viewer, and the angle θ between them,
//! so that N·V = cos θ > 0 reads as "θ < 90°". Under both, the numbers of the trace's `Test`
//! step. With `--step N` the polygons not yet tested are drawn as outlines only.
//!
//! Rejected: one picture of the whole scene with the back faces greyed out: on a closed solid
//! the back faces lie exactly behind the front ones and nothing grey would show.

use anyhow::{Context, Result, bail};
use chiaro::corpus::cases::backface::BackFaceCase;
use chiaro::scene::Scene;
use chiaro::trace::{BackFaceForm, BackFaceStep, Facing, Step};

use crate::draw::canvas::{label_bounds, text_mid_bounds};
use crate::draw::frame::{self, LABEL, SMALL, TOP};
use crate::draw::legend::{self, Entry, Swatch};
use crate::draw::palette::{BACK_FACE, FRONT_FACE, INK, MUTED, NORMAL, RULE, VIEW, WHITE};
use crate::draw::place::Bounds;
use crate::draw::text::Style;
use crate::draw::view::{View, bounds};
use crate::draw::{Align, Canvas};
use crate::figs::num;

/// The test of one polygon, as the trace gives it.
#[derive(Debug, Clone, PartialEq)]
pub struct Tested {
    /// The form of the test.
    pub form: BackFaceForm,
    /// N.
    pub normal: [f64; 3],
    /// V.
    pub view: [f64; 3],
    /// N·V.
    pub dot: f64,
    /// The verdict.
    pub verdict: Facing,
}

/// The test of each polygon (`None`: not tested within the steps shown).
pub fn tests(steps: &[Step], polygons: usize) -> Vec<Option<Tested>> {
    let mut out = vec![None; polygons];
    for step in steps {
        if let Step::BackFace(BackFaceStep::Test { polygon, form, normal, view, dot, verdict }) = step
            && *polygon < polygons
        {
            out[*polygon] =
                Some(Tested { form: *form, normal: *normal, view: *view, dot: *dot, verdict: *verdict });
        }
    }
    out
}

/// The most panels drawn; a larger scene shows its first polygons and says so.
const MOST: usize = 12;

/// One panel: its screen view and its edge-on diagram, both squares of side `side`, side by
/// side or (one row of panels) the diagram under the screen view.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Panel {
    /// The left edge.
    pub x: f32,
    /// The top edge (the caption's baseline is above the squares).
    pub y: f32,
    /// The width.
    pub w: f32,
    /// The side of each square.
    pub side: f32,
    /// The diagram under the screen view rather than beside it.
    pub stacked: bool,
}

/// The gap between the two squares of a panel.
const GAP: f32 = 20.0;
/// The height of a line of numbers under a panel.
const LINE: f32 = 27.0;

impl Panel {
    /// The screen view's square (x, y, w, h).
    pub fn screen(&self) -> (f32, f32, f32, f32) {
        let across = if self.stacked { self.side } else { 2.0 * self.side + GAP };
        (self.x + (self.w - across) / 2.0, self.y + 40.0, self.side, self.side)
    }

    /// The edge-on diagram's square.
    pub fn diagram(&self) -> (f32, f32, f32, f32) {
        let (x, y, s, _) = self.screen();
        if self.stacked { (x, y + s + GAP, s, s) } else { (x + s + GAP, y, s, s) }
    }

    /// The baseline of the first line of numbers, and the centre of the lines.
    fn numbers(&self) -> (f32, f32) {
        let (_, y, _, s) = self.diagram();
        (y + s + LINE, self.x + self.w / 2.0)
    }
}

/// Where the panels go: a grid of up to three (four beyond nine) columns left of the legend.
pub fn layout(n: usize) -> Vec<Panel> {
    let n = n.clamp(1, MOST);
    let cols = match n {
        1..=3 => n,
        4 => 2,
        5..=9 => 3,
        _ => 4,
    };
    let rows = n.div_ceil(cols);
    // Below the form's line and the viewer's.
    let (left, right, top, bottom) = (20.0, 1230.0, TOP + 64.0, 985.0);
    let pw = (right - left) / cols as f32;
    let ph = (bottom - top) / rows as f32;
    // A panel: a caption (40), the squares, four lines of numbers and a gap.
    let below = 40.0 + 4.0 * LINE + 14.0;
    let stacked = rows == 1;
    let side = if stacked {
        (pw - 40.0).min((ph - below - GAP) / 2.0)
    } else {
        ((pw - 30.0 - GAP) / 2.0).min(ph - below)
    };
    let side = side.clamp(40.0, 330.0);
    (0..n)
        .map(|k| Panel {
            x: left + (k % cols) as f32 * pw,
            y: top + (k / cols) as f32 * ph,
            w: pw,
            side,
            stacked,
        })
        .collect()
}

/// The screen-space box of every polygon, padded, shared by all the screen views.
fn scene_box(scene: &Scene) -> ((f64, f64), (f64, f64)) {
    let b = bounds(scene.polygons.iter().flat_map(|p| p.vertices.iter().map(|v| (v.x, v.y))));
    let ((x0, y0), (x1, y1)) = b.unwrap_or(((0.0, 0.0), (1.0, 1.0)));
    let pad = 0.12 * (x1 - x0).max(y1 - y0).max(1e-9);
    ((x0 - pad, y0 - pad), (x1 + pad, y1 + pad))
}

fn draw_screen(c: &mut Canvas, scene: &Scene, i: usize, tested: Option<&Tested>, rect: (f32, f32, f32, f32)) {
    let (lo, hi) = scene_box(scene);
    let view = View::fit(lo, hi, rect);
    c.stroke_rect(rect.0, rect.1, rect.2, rect.3, RULE, 1.0);
    for (k, p) in scene.polygons.iter().enumerate() {
        // The others as faint outlines; one seen edge-on has no area on the screen, and its
        // outline would be a stray stub in this panel.
        if k != i && projected_area(&p.vertices) > 1e-9 {
            let pts: Vec<(f32, f32)> = p.vertices.iter().map(|v| view.at(v.x, v.y)).collect();
            c.stroke_polygon(&pts, RULE, 1.5, None);
        }
    }
    let p = &scene.polygons[i];
    let pts: Vec<(f32, f32)> = p.vertices.iter().map(|v| view.at(v.x, v.y)).collect();
    match tested.map(|t| t.verdict) {
        Some(Facing::Front) => c.fill_polygon(&pts, FRONT_FACE),
        Some(Facing::Back) => c.fill_polygon(&pts, BACK_FACE),
        None => {}
    }
    c.stroke_polygon(&pts, if tested.is_some() { INK } else { MUTED }, 2.0, tested.is_none().then_some(6.0));
    // The vertex numbers, just outside the polygon, away from its vertex average.
    let n = pts.len() as f32;
    let centre = (pts.iter().map(|q| q.0).sum::<f32>() / n, pts.iter().map(|q| q.1).sum::<f32>() / n);
    let style = Style::new(SMALL - 6.0, MUTED);
    let area = Bounds::new(rect.0, rect.1, rect.0 + rect.2, rect.1 + rect.3);
    // Vertices that meet on the screen (a polygon seen edge-on), or nearly (a cramped panel),
    // share one label, at the first of them.
    let mut groups: Vec<(usize, Vec<usize>)> = Vec::new();
    for (k, q) in pts.iter().enumerate() {
        c.disc(*q, 3.0, INK);
        let r = groups.iter_mut().find(|(l, _)| (pts[*l].0 - q.0).hypot(pts[*l].1 - q.1) < style.size);
        match r {
            Some((_, members)) => members.push(k),
            None => groups.push((k, vec![k])),
        }
    }
    for (leader, members) in groups {
        let q = pts[leader];
        let label: Vec<String> = members.iter().map(|j| j.to_string()).collect();
        let label = label.join(",");
        let (dx, dy) = (q.0 - centre.0, q.1 - centre.1);
        let len = (dx * dx + dy * dy).sqrt().max(1e-3);
        let (ux, uy) = (dx / len, dy / len);
        let off = 13.0 + 4.0 * (members.len() as f32 - 1.0);
        // Outwards, then turned or farther until clear of the other numbers and the outline;
        // left out when no place is (the outline still shows the vertex).
        let mut places = [0.0f32, 45.0, -45.0, 90.0, -90.0].into_iter().flat_map(|turn| {
            let (sin, cos) = turn.to_radians().sin_cos();
            let (rx, ry) = (ux * cos - uy * sin, ux * sin + uy * cos);
            [1.0, 1.6].map(|k| (q.0 + rx * off * k, q.1 + ry * off * k))
        });
        let free = |p: &(f32, f32)| {
            let b = text_mid_bounds(&label, p.0, p.1, Align::Centre, style);
            b.within(&area) && c.is_clear(&b.grow(1.0))
        };
        if let Some(p) = places.find(free) {
            c.text_mid(&label, p.0, p.1, Align::Centre, style);
        }
    }
}

/// The area of a polygon's projection on the screen (the shoelace formula).
fn projected_area(vertices: &[glam::DVec3]) -> f64 {
    let n = vertices.len();
    let twice: f64 = (0..n)
        .map(|k| {
            let (a, b) = (vertices[k], vertices[(k + 1) % n]);
            a.x * b.y - b.x * a.y
        })
        .sum();
    twice.abs() / 2.0
}

/// The polygon edge-on in the plane of N and V: N straight up, V at the angle θ = acos(N·V).
fn draw_diagram(c: &mut Canvas, tested: Option<&Tested>, (x, y, s, _): (f32, f32, f32, f32)) {
    c.stroke_rect(x, y, s, s, RULE, 1.0);
    let Some(t) = tested else {
        c.text_mid("not yet tested", x + s / 2.0, y + s / 2.0, Align::Centre, Style::new(SMALL - 4.0, MUTED));
        return;
    };
    let o = (x + s / 2.0, y + s * 0.55);
    let half = s * 0.4;
    let len = s * 0.38;
    let fill = if t.verdict == Facing::Front { FRONT_FACE } else { BACK_FACE };
    // The polygon seen edge-on; its light side (where N points) drawn as a thin band on top.
    c.fill_rect(o.0 - half, o.1 - 7.0, 2.0 * half, 7.0, fill);
    c.line((o.0 - half, o.1), (o.0 + half, o.1), INK, 3.0);
    let n_len = t.normal.iter().map(|v| v * v).sum::<f64>().sqrt();
    let style = Style::new(SMALL - 2.0, INK).bold();
    if n_len < 1e-12 {
        c.text_mid("no normal (no area)", o.0, y + s * 0.25, Align::Centre, Style::new(SMALL - 4.0, MUTED));
        return;
    }
    let theta = t.dot.clamp(-1.0, 1.0).acos() as f32;
    let tip_n = (o.0, o.1 - len);
    // V a little shorter than N, so that both tips show when they point the same way.
    let tip_v = (o.0 + 0.82 * len * theta.sin(), o.1 - 0.82 * len * theta.cos());
    let marked = theta > 0.15;
    if marked {
        c.arc(o, s * 0.13, std::f32::consts::FRAC_PI_2 - theta, std::f32::consts::FRAC_PI_2, MUTED, 2.0);
    }
    c.arrow(o, tip_n, NORMAL, 4.0, 16.0);
    c.arrow(o, tip_v, VIEW, 4.0, 16.0);
    c.label_boxed("N", tip_n.0 - 16.0, tip_n.1 + 6.0, Align::Right, style.coloured(NORMAL));
    let first = if marked {
        (tip_v.0 + 14.0 * theta.sin(), tip_v.1 - 14.0 * theta.cos(), Align::Centre)
    } else {
        (tip_v.0 + 12.0, tip_v.1 + 6.0, Align::Left)
    };
    // Beyond V's tip, or when the polygon's edge runs there (V along it), above or below.
    let places = [first, (tip_v.0, tip_v.1 - 22.0, Align::Centre), (tip_v.0, tip_v.1 + 22.0, Align::Centre)];
    let v_style = style.coloured(VIEW);
    let (vx, vy, va) =
        *places.iter().find(|p| c.is_clear(&label_bounds("V", p.0, p.1, p.2, v_style))).unwrap_or(&first);
    c.label_boxed("V", vx, vy, va, v_style);
    if !marked {
        return;
    }
    // In the angle, off the polygon's edge when θ is near 180°.
    let mid = std::f32::consts::FRAC_PI_2 - theta / 2.0;
    let small = Style::new(SMALL - 4.0, MUTED);
    let at = |a: f32, r: f32| (o.0 + s * r * a.cos(), o.1 - s * r * a.sin());
    let places = [at(mid, 0.2), at(mid + 0.2, 0.2), at(mid + 0.35, 0.24)];
    let p = *places
        .iter()
        .find(|p| c.is_clear(&text_mid_bounds("θ", p.0, p.1, Align::Centre, small)))
        .unwrap_or(&places[0]);
    c.text_mid("θ", p.0, p.1, Align::Centre, small);
}

fn vector(v: &[f64; 3]) -> String {
    format!("({}, {}, {})", num(v[0], 3), num(v[1], 3), num(v[2], 3))
}

fn form_line(form: BackFaceForm, scene: &Scene) -> String {
    match form {
        BackFaceForm::Eye => {
            let eye = scene.camera.as_ref().map(|c| c.eye);
            let at = eye.map_or(String::new(), |e| format!(" at {}", vector(&e.to_array())));
            format!("Eye form: V is the unit vector from each polygon's vertex average to the eye{at}")
        }
        BackFaceForm::Direction => {
            "Direction form: one vector V towards the viewer for every polygon (a parallel view)".into()
        }
        BackFaceForm::Projected => {
            "Projected form: V = (0, 0, Vz), so N·V = Vz·C and only the sign of C counts".into()
        }
    }
}

/// In the projected form, where the viewer is and what sign of C it makes a front face: the
/// notes put the viewer on +z (a positive C faces it); a scene whose viewer is at −z (chiaro's
/// default, depth growing away from it) keeps the faces with C < 0.
fn viewer_line(t: &Tested) -> Option<String> {
    if t.form != BackFaceForm::Projected || t.view[2] == 0.0 {
        return None;
    }
    Some(if t.view[2] < 0.0 {
        "Here the viewer is at −z (V = (0, 0, −1)), so a front face has C < 0: the notes' viewer at +z sees the opposite sign.".into()
    } else {
        "Here the viewer is at +z (V = (0, 0, 1)), as in the notes: a front face has C > 0.".into()
    })
}

/// Draws the panels of `case`'s trace `steps`.
pub fn draw(c: &mut Canvas, case: &BackFaceCase, steps: &[Step], step: Option<usize>) -> Result<()> {
    let scene = Scene::from_spec(&case.scene).context("scene")?;
    let all = tests(steps, scene.polygons.len());
    let Some(first) = all.iter().flatten().next() else { bail!("the trace has no back-face tests to draw") };
    let title = match step {
        Some(_) => "Back-face detection: N·V > 0 keeps a face, step by step".to_string(),
        None => "Back-face detection: N·V > 0 keeps a face".to_string(),
    };
    frame::title(c, &title, &frame::section(&case.source));
    c.text(&form_line(first.form, &scene), 625.0, TOP + 22.0, Align::Centre, Style::new(SMALL - 2.0, MUTED));
    if let Some(line) = viewer_line(first) {
        c.text(&line, 625.0, TOP + 52.0, Align::Centre, Style::new(SMALL - 4.0, INK));
    }
    let panels = layout(scene.polygons.len());
    for (i, panel) in panels.iter().enumerate() {
        let t = all[i].as_ref();
        let id = &scene.polygons[i].id;
        c.text(
            &format!("polygon {i}: {id}"),
            panel.x + panel.w / 2.0,
            panel.y + 26.0,
            Align::Centre,
            Style::new(LABEL - 2.0, INK),
        );
        draw_screen(c, &scene, i, t, panel.screen());
        draw_diagram(c, t, panel.diagram());
        let (first, cx) = panel.numbers();
        let size = (SMALL - 2.0).min(panel.side / 8.0).max(14.0);
        let line = |k: f32| first + k * LINE * size / (SMALL - 2.0);
        if let Some(t) = t {
            let style = Style::new(size, INK);
            c.text(
                &format!("N = {}", vector(&t.normal)),
                cx,
                line(0.0),
                Align::Centre,
                style.coloured(NORMAL),
            );
            c.text(&format!("V = {}", vector(&t.view)), cx, line(1.0), Align::Centre, style.coloured(VIEW));
            let (cmp, what) = match t.verdict {
                Facing::Front => ("> 0", "front, kept"),
                Facing::Back => ("≤ 0", "back, removed"),
            };
            let theta = t.dot.clamp(-1.0, 1.0).acos().to_degrees();
            c.text(&format!("N·V = cos θ = {} {cmp}", num(t.dot, 3)), cx, line(2.0), Align::Centre, style);
            c.text(&format!("θ = {}°: {what}", num(theta, 1)), cx, line(3.0), Align::Centre, style.bold());
        }
    }
    if scene.polygons.len() > MOST {
        c.text(
            &format!("the first {MOST} of {} polygons", scene.polygons.len()),
            625.0,
            990.0,
            Align::Centre,
            Style::new(SMALL - 4.0, MUTED),
        );
    }
    let mut entries = vec![
        Entry::new(FRONT_FACE, Swatch::Square, "front face: N·V > 0, kept"),
        Entry::new(BACK_FACE, Swatch::Square, "back face: N·V ≤ 0, removed"),
    ];
    if all.iter().any(Option::is_none) {
        entries.push(Entry::new(WHITE, Swatch::Square, "not yet tested"));
    }
    entries.extend([
        Entry::new(NORMAL, Swatch::Line, "N: normal of the light side"),
        Entry::new(VIEW, Swatch::Line, "V: towards the viewer"),
        Entry::new(RULE, Swatch::Line, "the other polygons"),
    ]);
    legend::draw(c, &entries, 1250.0, TOP + 60.0, SMALL - 6.0);
    c.text(
        "the numbers: vertex order",
        1250.0,
        TOP + 60.0 + legend::measure(&entries, SMALL - 6.0).1 + 30.0,
        Align::Left,
        Style::new(SMALL - 6.0, MUTED),
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figs::draw_case;
    use chiaro::corpus::{Case, load_case};

    fn case(name: &str) -> Case {
        load_case(&crate::replay::corpus_root().join("hidden/backface").join(name)).expect("the case loads")
    }

    /// The canvas point inside polygon `i`'s screen view at its vertex average.
    fn inside(scene: &Scene, i: usize, panel: &Panel) -> (u32, u32) {
        let (lo, hi) = scene_box(scene);
        let view = View::fit(lo, hi, panel.screen());
        let p = &scene.polygons[i];
        let n = p.vertices.len() as f64;
        let (x, y) = (
            p.vertices.iter().map(|v| v.x).sum::<f64>() / n,
            p.vertices.iter().map(|v| v.y).sum::<f64>() / n,
        );
        let (cx, cy) = view.at(x, y);
        (cx as u32, cy as u32)
    }

    #[test]
    fn back_faces_are_the_legend_grey_and_front_faces_the_legend_blue() {
        let case = case("cube-from-outside-shows-three-faces.ron");
        let c = draw_case(&case, None).unwrap();
        let Case::BackFace(b) = &case else { panic!("a back-face case") };
        let scene = Scene::from_spec(&b.scene).unwrap();
        let want = b.expect.output.as_ref().expect("an expected output");
        let panels = layout(scene.polygons.len());
        for (i, verdict) in want.iter().enumerate() {
            let at = inside(&scene, i, &panels[i]);
            let colour = if *verdict == Facing::Back { BACK_FACE } else { FRONT_FACE };
            assert_eq!(c.pixel(at.0, at.1), colour, "polygon {i} is {verdict:?}");
        }
        // The legend's swatches are the same colours.
        assert!(c.pixel(1250 + 9 + 13, TOP as u32 + 60 + 20) == FRONT_FACE);
    }

    #[test]
    fn a_step_shows_only_the_polygons_tested_so_far() {
        let case = case("projected-sign-of-c.ron");
        let c = draw_case(&case, Some(0)).unwrap();
        let Case::BackFace(b) = &case else { panic!("a back-face case") };
        let scene = Scene::from_spec(&b.scene).unwrap();
        let panels = layout(3);
        let at = inside(&scene, 0, &panels[0]);
        assert_eq!(c.pixel(at.0, at.1), FRONT_FACE);
        let at = inside(&scene, 1, &panels[1]);
        assert_eq!(c.pixel(at.0, at.1), WHITE, "polygon 1 is not tested at step 0");
    }
}
