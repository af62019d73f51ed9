//! Warnock's area subdivision, from a `Warnock` case's trace or a built-in scene's (notes, Area
//! Subdivision (Warnock): the four relations, the cases, subdivision into four down to a pixel).
//!
//! On the left the viewport's pixels as cells: every leaf area (one the algorithm decided
//! without subdividing) filled with its decision's colour and named with the polygon it shows;
//! each area's boundary drawn, thicker for shallower levels; the polygons' outlines over them.
//! The areas of one level (`--level L`; by default the deepest level whose areas are still
//! large enough to write in) are framed in the accent colour and their classifications written
//! in them when they fit, and always listed on the right with their decisions. With `--step N`
//! only the areas visited by step N are drawn; an area not yet decided stays white.

use anyhow::{Result, bail};
use chiaro::scene::Scene;
use chiaro::trace::{Decision, Relation, Step, WarnockStep};

use crate::draw::canvas::{label_bounds, text_mid_bounds};
use crate::draw::cells::{Cell, Grid};
use crate::draw::frame::{self, SMALL, TOP};
use crate::draw::legend::{self, Entry, Swatch};
use crate::draw::palette::{ACCENT, BLUE, GREEN, GREY, INK, MUTED, PURPLE, Rgb, WHITE, fill};
use crate::draw::place::Bounds;
use crate::draw::text::{self, Style};
use crate::draw::{Align, Canvas};

/// One area as the trace gives it.
#[derive(Debug, Clone, PartialEq)]
pub struct Area {
    /// The left pixel column.
    pub x: u32,
    /// The top pixel row.
    pub y: u32,
    /// The width in pixels.
    pub w: u32,
    /// The height in pixels.
    pub h: u32,
    /// The recursion depth (0: the viewport).
    pub level: u32,
    /// Each polygon still in play, and its relation to the area.
    pub classes: Vec<(String, Relation)>,
    /// The decision and the polygon shown, once made.
    pub decision: Option<(Decision, Option<String>)>,
    /// At a pixel: each covering polygon's depth at its centre.
    pub centre: Vec<(String, f64)>,
}

impl Area {
    /// A leaf: decided, and not by subdividing.
    pub fn is_leaf(&self) -> bool {
        matches!(self.decision, Some((d, _)) if d != Decision::Subdivide)
    }
}

/// The areas of a trace, in the order visited.
pub fn areas(steps: &[Step]) -> Vec<Area> {
    let mut out: Vec<Area> = Vec::new();
    for step in steps {
        let Step::Warnock(s) = step else { continue };
        match s {
            WarnockStep::Area { x, y, width, height, level } => out.push(Area {
                x: *x,
                y: *y,
                w: *width,
                h: *height,
                level: *level,
                classes: Vec::new(),
                decision: None,
                centre: Vec::new(),
            }),
            WarnockStep::Classify { polygon, relation } => {
                if let Some(a) = out.last_mut() {
                    a.classes.push((polygon.clone(), *relation));
                }
            }
            WarnockStep::Decide { decision, polygon } => {
                if let Some(a) = out.last_mut() {
                    a.decision = Some((*decision, polygon.clone()));
                }
            }
            WarnockStep::CentreDepth { polygon, z } => {
                if let Some(a) = out.last_mut() {
                    a.centre.push((polygon.clone(), *z));
                }
            }
        }
    }
    out
}

/// A decision's colour in the figure.
pub fn decision_colour(d: Decision) -> Rgb {
    match d {
        Decision::AllDisjoint => Rgb(228, 228, 228),
        Decision::OneInside => fill(3),
        Decision::OneSurrounding => fill(2),
        Decision::SurroundingInFront => fill(0),
        Decision::PixelCentre => fill(4),
        Decision::Subdivide => WHITE,
    }
}

/// A polygon's outline colour: the ink, then the darker series hues (each outline is also
/// dashed differently, so hue alone never tells two apart).
fn outline_colour(i: usize) -> Rgb {
    const DARK: [Rgb; 5] = [INK, BLUE, GREY, GREEN, PURPLE];
    DARK[i % DARK.len()]
}

fn decision_text(d: Decision) -> &'static str {
    match d {
        Decision::AllDisjoint => "all disjoint: the background",
        Decision::OneInside => "one inside: background, then that polygon",
        Decision::OneSurrounding => "one surrounding, no other: its colour",
        Decision::SurroundingInFront => "a surrounding polygon in front of all",
        Decision::Subdivide => "none of these: subdivide into four",
        Decision::PixelCentre => "one pixel: the nearest at its centre",
    }
}

fn decision_word(d: Decision) -> &'static str {
    match d {
        Decision::AllDisjoint => "all disjoint",
        Decision::OneInside => "one inside",
        Decision::OneSurrounding => "one surrounding",
        Decision::SurroundingInFront => "surrounding in front",
        Decision::Subdivide => "subdivide",
        Decision::PixelCentre => "pixel centre",
    }
}

fn relation_word(r: Relation) -> &'static str {
    match r {
        Relation::Surrounding => "surrounding",
        Relation::Intersecting => "intersecting",
        Relation::Contained => "contained",
        Relation::Disjoint => "disjoint",
    }
}

/// The grid of the viewport's pixels, as large as fits left of the list.
pub fn grid(w: u32, h: u32) -> Grid {
    let (left, top, width, height) = (60.0f32, TOP + 50.0, 840.0f32, 1000.0 - TOP - 50.0 - 60.0);
    let cell = (width / w as f32).min(height / h as f32).min(200.0).floor().max(2.0) as u32;
    let x = left + (width - (cell * w) as f32) / 2.0;
    Grid { x: x as i32, y: top as i32, cell, cols: w as usize, rows: h as usize }
}

/// The level labelled by default: the deepest whose areas are all at least `min` canvas
/// pixels on their shorter side (0 if even the viewport is smaller).
pub fn default_level(all: &[Area], cell: u32, min: u32) -> u32 {
    let deepest = all.iter().map(|a| a.level).max().unwrap_or(0);
    (0..=deepest)
        .rev()
        .find(|l| all.iter().filter(|a| a.level == *l).all(|a| a.w.min(a.h) * cell >= min))
        .unwrap_or(0)
}

/// The smallest area side, in canvas pixels, that the default level writes in.
const WRITABLE: u32 = 150;

/// The figure's title (with `--step`, the same at every step, so that equal states give equal
/// pictures and a step-through page stores them once).
pub fn title(step: Option<usize>) -> String {
    match step {
        Some(_) => "Warnock's area subdivision, step by step".to_string(),
        None => TITLE.to_string(),
    }
}

/// The title of the whole subdivision.
pub const TITLE: &str = "Warnock's area subdivision";

/// Draws the subdivision of `scene` from its trace `steps` (below the title, which the caller
/// draws); `level` picks the level labelled.
pub fn draw(c: &mut Canvas, scene: &Scene, steps: &[Step], level: Option<u32>, stepping: bool) -> Result<()> {
    let all = areas(steps);
    if all.is_empty() {
        bail!("the trace has no Warnock areas to draw");
    }
    let deepest = all.iter().map(|a| a.level).max().unwrap_or(0);
    let (w, h) = (scene.viewport.width, scene.viewport.height);
    let g = grid(w, h);
    let level = match level {
        Some(l) if l > deepest => bail!("--level {l}: the subdivision shown goes down to level {deepest}"),
        Some(l) => l,
        None => default_level(&all, g.cell, WRITABLE),
    };

    // The leaves, pixel-exact: the last area visited that holds a pixel decides its colour.
    let mut fill = vec![WHITE; (w * h) as usize];
    for a in all.iter().filter(|a| a.is_leaf()) {
        let colour = decision_colour(a.decision.as_ref().expect("a leaf is decided").0);
        for j in a.y..(a.y + a.h).min(h) {
            for i in a.x..(a.x + a.w).min(w) {
                fill[(j * w + i) as usize] = colour;
            }
        }
    }
    g.draw(c, None, |i, j| Cell { fill: fill[j * w as usize + i], label: None, marked: false });
    let rect = |a: &Area| {
        let (x, y, s) = g.rect(a.x as usize, a.y as usize);
        (x as f32, y as f32, (a.w * s) as f32, (a.h * s) as f32)
    };
    // Every area's boundary, thicker for shallower levels.
    for a in &all {
        let (x, y, aw, ah) = rect(a);
        let width = (5.0 - a.level as f32).max(1.5);
        c.stroke_rect(x, y, aw, ah, INK, width);
    }
    // The polygons' outlines, in a dark colour each, within the viewport.
    for (i, p) in scene.polygons.iter().enumerate() {
        let pts: Vec<(f32, f32)> = p
            .vertices
            .iter()
            .map(|v| (g.x as f32 + v.x as f32 * g.cell as f32, g.y as f32 + v.y as f32 * g.cell as f32))
            .collect();
        c.stroke_polygon_within(&pts, outline_colour(i), 3.0, Some(6.0 + 4.0 * (i % 4) as f32), &g.bounds());
    }
    // The chosen level's areas framed; while stepping, the area being classified now (the last
    // one the trace entered) framed thick in ink inside its boundary: both before the letters
    // and the relations, which keep clear of them.
    let chosen: Vec<&Area> = all.iter().filter(|a| a.level == level).collect();
    for a in &chosen {
        let (x, y, aw, ah) = rect(a);
        c.stroke_rect(x + 3.0, y + 3.0, aw - 6.0, ah - 6.0, ACCENT, 3.0);
    }
    let current = steps.iter().rev().find_map(|s| match s {
        Step::Warnock(WarnockStep::Area { x, y, width, height, .. }) if stepping => {
            Some((*x, *y, *width, *height))
        }
        _ => None,
    });
    if let Some((ax, ay, aw, ah)) = current {
        let (x, y, s) = g.rect(ax as usize, ay as usize);
        let (aw, ah) = ((aw.min(w - ax) * s) as f32, (ah.min(h - ay) * s) as f32);
        c.stroke_rect(x as f32 + 7.0, y as f32 + 7.0, aw - 14.0, ah - 14.0, INK, 4.0);
    }

    // What each pixel of a decided leaf shows: the polygon's id, where the cells have room
    // (the picture is the library's own, `hidden::warnock` untraced, on the same scene).
    let letter = Style::new((g.cell as f32 * 0.3).clamp(12.0, 30.0), INK).bold();
    if g.cell >= 24 {
        let ids = chiaro::hidden::warnock::warnock(scene, &mut chiaro::trace::NoTrace).ids;
        // Places in a pixel for its letter, nearest its centre first.
        let step = g.cell as f32 * 0.09;
        let mut offsets: Vec<(f32, f32)> =
            (-3..=3).flat_map(|i| (-3..=3).map(move |j| (i as f32 * step, j as f32 * step))).collect();
        offsets.sort_by(|a, b| a.0.hypot(a.1).total_cmp(&b.0.hypot(b.1)));
        for a in all.iter().filter(|a| a.is_leaf()) {
            for j in a.y..(a.y + a.h).min(h) {
                for i in a.x..(a.x + a.w).min(w) {
                    let p = ids[(j * w + i) as usize];
                    if p != chiaro::hidden::zbuffer::BACKGROUND {
                        let (cx, cy) = g.centre(i as usize, j as usize);
                        let id = &scene.polygons[p as usize].id;
                        // At the pixel's centre, or where an outline or a boundary runs
                        // there, the nearest place in the pixel clear of them; none when no
                        // place is (the pixel's colour still shows its decision).
                        let clear = offsets.iter().map(|(dx, dy)| (cx + dx, cy + dy)).find(|(x, y)| {
                            !c.crosses_line(&text_mid_bounds(id, *x, *y, Align::Centre, letter))
                        });
                        if let Some((lx, ly)) = clear {
                            c.text_mid(id, lx, ly, Align::Centre, letter);
                        }
                    }
                }
            }
        }
    }
    // The chosen level's classifications written in where they fit clear of
    // the pixels' letters, the outlines and the deeper areas' boundaries: stacked at its top
    // left, or a line on each boundary between its rows of pixels (between the rows of
    // letters), or stacked lower down or at the right.
    let style = Style::new(SMALL - 6.0, INK);
    let mut written = vec![false; chosen.len()];
    for (a, written) in chosen.iter().zip(&mut written) {
        let (x, y, aw, ah) = rect(a);
        let lines: Vec<String> =
            a.classes.iter().map(|(p, r)| format!("{p} {}", relation_word(*r))).collect();
        let step = style.size * 1.3;
        let inside = Bounds::new(x + 5.0, y + 5.0, x + aw - 5.0, y + ah - 5.0);
        let clear = |&(lx, ref ys, align): &(f32, Vec<f32>, Align)| {
            lines.iter().zip(ys).all(|(l, ly)| {
                let b = label_bounds(l, lx, *ly, align, style);
                b.within(&inside) && c.is_clear(&b)
            })
        };
        let stacked =
            |top: f32| (0..lines.len()).map(|k| top + step * (k as f32 + 0.8)).collect::<Vec<f32>>();
        let mut places = vec![(x + 10.0, stacked(y + 8.0), Align::Left)];
        let boundaries: Vec<f32> = (1..a.h).map(|k| y + (k * g.cell) as f32).take(lines.len()).collect();
        if boundaries.len() == lines.len() {
            places.push((x + 10.0, boundaries, Align::Left));
        }
        for k in 1..(ah / 4.0) as usize {
            let top = y + 8.0 + 4.0 * k as f32;
            places.push((x + 10.0, stacked(top), Align::Left));
            places.push((x + aw - 10.0, stacked(top), Align::Right));
        }
        // No room: the list on the right gives them.
        let Some((lx, ys, align)) = places.into_iter().find(|p| clear(p)) else { continue };
        for (l, ly) in lines.iter().zip(ys) {
            c.label_boxed(l, lx, ly, align, style);
        }
        *written = true;
    }

    let mut entries = legend_entries(scene, &all, level);
    if current.is_some() {
        entries.push(Entry::new(INK, Swatch::Line, "the area being classified now"));
    }
    let size = SMALL - 7.0;
    let (_, lh) = legend::measure(&entries, size);
    // The list of the chosen level's areas, as many as fit above the legend (two lines each).
    let (lx, mut ly) = (960.0, TOP + 40.0);
    let room = ((985.0 - lh - 80.0 - ly) / 49.0).floor().max(1.0) as usize;
    // The areas whose relations are not written in them come first, then the others in the
    // order visited, as many as there is room for; listed in the order visited.
    let mut listed: Vec<usize> = (0..chosen.len()).filter(|k| !written[*k]).collect();
    listed.extend((0..chosen.len()).filter(|k| written[*k]));
    listed.truncate(room);
    listed.sort_unstable();
    c.text(
        &format!("level {level}: the areas and the relations"),
        lx,
        ly,
        Align::Left,
        Style::new(SMALL, INK).bold(),
    );
    let style = Style::new(SMALL - 7.0, INK);
    for a in listed.iter().map(|k| chosen[*k]) {
        ly += 27.0;
        let what = match &a.decision {
            Some((d, Some(p))) => format!("{} ({p})", decision_word(*d)),
            Some((d, None)) => decision_word(*d).to_string(),
            None => "not decided yet".into(),
        };
        c.text(
            &format!("x {}–{}, y {}–{}: {what}", a.x, a.x + a.w, a.y, a.y + a.h),
            lx,
            ly,
            Align::Left,
            style.bold(),
        );
        let rel: Vec<String> = a.classes.iter().map(|(p, r)| format!("{p} {}", relation_word(*r))).collect();
        let mut line = if rel.is_empty() { "no polygon in play".to_string() } else { rel.join(", ") };
        if !a.centre.is_empty() {
            let z: Vec<String> =
                a.centre.iter().map(|(p, z)| format!("{p} {}", crate::figs::num(*z, 3))).collect();
            line = format!("{line}; z at the centre: {}", z.join(", "));
        }
        ly += 22.0;
        c.text(&text::cut(&line, style, 620.0), lx + 16.0, ly, Align::Left, style.coloured(MUTED));
    }
    if chosen.len() > listed.len() {
        ly += 27.0;
        c.text(
            &format!(
                "… {} more areas at this level{}",
                chosen.len() - listed.len(),
                if written.iter().filter(|w| !**w).count() <= room {
                    ", their relations written in them"
                } else {
                    ""
                }
            ),
            lx,
            ly,
            Align::Left,
            style.coloured(MUTED),
        );
    }
    let levels: Vec<String> =
        (0..=deepest).map(|l| format!("{l}: {}", all.iter().filter(|a| a.level == l).count())).collect();
    c.text(
        &format!("areas per level  {}", levels.join(", ")),
        lx,
        ly + 34.0,
        Align::Left,
        style.coloured(MUTED),
    );

    legend::draw(c, &entries, lx, (985.0 - lh).max(ly + 50.0), size);
    let below = (480.0, g.y as f32 + g.height() as f32 + 34.0);
    frame::note(
        c,
        "the letter in a pixel: the polygon it shows (none: the background)",
        below,
        Align::Centre,
        SMALL - 6.0,
    );
    Ok(())
}

/// The legend: the decisions that occur, the level's frame, the polygons' outlines.
fn legend_entries(scene: &Scene, all: &[Area], level: u32) -> Vec<Entry> {
    let mut entries: Vec<Entry> = [
        Decision::AllDisjoint,
        Decision::OneInside,
        Decision::OneSurrounding,
        Decision::SurroundingInFront,
        Decision::PixelCentre,
    ]
    .into_iter()
    .filter(|d| all.iter().any(|a| a.decision.as_ref().is_some_and(|x| x.0 == *d)))
    .map(|d| Entry::new(decision_colour(d), Swatch::Square, decision_text(d)))
    .collect();
    if all.iter().any(|a| a.decision.is_none()) {
        entries.push(Entry::new(WHITE, Swatch::Square, "not decided yet"));
    }
    entries.push(Entry::new(ACCENT, Swatch::Line, format!("an area of level {level}")));
    for (i, p) in scene.polygons.iter().enumerate() {
        entries.push(Entry::new(outline_colour(i), Swatch::Dashed, format!("polygon {}", p.id)));
    }
    entries
}

/// The built-in scene of the Warnock figure: three polygons on 16 × 16 pixels, so the
/// subdivision goes down several levels and every decision occurs.
pub const SCENE: &str = r#"(
    viewport: (width: 16, height: 16),
    polygons: [
        (id: "B", vertices: [(0.0, 0.0, 8.0), (10.0, 0.0, 8.0), (10.0, 10.0, 8.0), (0.0, 10.0, 8.0)]),
        (id: "T", vertices: [(6.0, 5.0, 4.0), (15.0, 8.0, 4.0), (8.0, 15.0, 4.0)]),
        (id: "R", vertices: [(12.5, 1.5, 2.0), (14.5, 1.5, 2.0), (14.5, 3.5, 2.0), (12.5, 3.5, 2.0)]),
    ],
)"#;

/// The built-in figure: the subdivision of [`SCENE`].
pub fn builtin(c: &mut Canvas) {
    let scene =
        Scene::from_ron(SCENE, std::path::Path::new("warnock figure")).expect("the built-in scene is valid");
    let mut rec = chiaro::trace::Recorder::new();
    chiaro::hidden::warnock::warnock(&scene, &mut rec);
    draw(c, &scene, rec.steps(), None, false).expect("the built-in scene draws");
}

#[cfg(test)]
mod tests {
    use super::*;
    use chiaro::corpus::{Case, load_case};

    fn traced() -> (Scene, Vec<Step>) {
        let scene = Scene::from_ron(SCENE, std::path::Path::new("t")).unwrap();
        let mut rec = chiaro::trace::Recorder::new();
        chiaro::hidden::warnock::warnock(&scene, &mut rec);
        let steps = rec.steps().to_vec();
        (scene, steps)
    }

    /// Every leaf of `steps` drawn on `c` has its decision's colour.
    fn assert_leaves(c: &Canvas, scene: &Scene, steps: &[Step], name: &str) {
        let g = grid(scene.viewport.width, scene.viewport.height);
        let all = areas(steps);
        let leaves: Vec<&Area> = all.iter().filter(|a| a.is_leaf()).collect();
        assert!(!leaves.is_empty(), "{name}");
        for a in &leaves {
            let want = decision_colour(a.decision.as_ref().unwrap().0);
            // The leaf's bottom-right pixel (labels sit at an area's top left, letters in the
            // middle): one of three points in it clear of the polygons' dashed outlines.
            let (x, y, s) = g.rect((a.x + a.w - 1) as usize, (a.y + a.h - 1) as usize);
            let (x, y) = (x as u32, y as u32);
            let points = [(x + s / 2, y + s - 7), (x + s - 7, y + s / 2), (x + 7, y + 7)];
            assert!(
                points.iter().any(|p| c.pixel(p.0, p.1) == want),
                "{name}: the leaf at ({}, {}) {}×{} is {want:?}: {:?}",
                a.x,
                a.y,
                a.w,
                a.h,
                points.map(|p| c.pixel(p.0, p.1))
            );
        }
    }

    #[test]
    fn each_leafs_pixels_have_its_decisions_colour() {
        let (scene, steps) = traced();
        let mut c = Canvas::new(1600, 1000);
        draw(&mut c, &scene, &steps, None, false).unwrap();
        let leaves: Vec<Area> = areas(&steps).into_iter().filter(Area::is_leaf).collect();
        // Every decision but subdivision occurs in the built-in scene.
        for d in [Decision::AllDisjoint, Decision::OneInside, Decision::OneSurrounding, Decision::PixelCentre]
        {
            assert!(leaves.iter().any(|a| a.decision.as_ref().unwrap().0 == d), "{d:?} occurs");
        }
        assert_leaves(&c, &scene, &steps, "the built-in scene");
        // And in every corpus case.
        let dir = crate::replay::corpus_root().join("hidden/warnock");
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            let case = load_case(&path).unwrap();
            let Case::Warnock(wc) = &case else { panic!("a Warnock case") };
            let scene = Scene::from_spec(&wc.scene).unwrap();
            let steps = case.trace().unwrap();
            let c = crate::figs::draw_case(&case, None).unwrap();
            assert_leaves(&c, &scene, &steps, &path.display().to_string());
        }
    }

    #[test]
    fn the_relations_written_in_cover_no_pixels_letter() {
        let (scene, steps) = traced();
        let four = load_case(
            &crate::replay::corpus_root().join("hidden/warnock/four-relations-surrounding-in-front.ron"),
        )
        .unwrap();
        let Case::Warnock(wc) = &four else { panic!("a Warnock case") };
        let four_scene = Scene::from_spec(&wc.scene).unwrap();
        for (scene, steps, name) in
            [(scene, steps, "built-in"), (four_scene, four.trace().unwrap(), "four relations")]
        {
            let mut c = Canvas::new(1600, 1000);
            draw(&mut c, &scene, &steps, None, false).unwrap();
            let (w, h) = (scene.viewport.width, scene.viewport.height);
            let g = grid(w, h);
            let ids = chiaro::hidden::warnock::warnock(&scene, &mut chiaro::trace::NoTrace).ids;
            let mut lettered = 0;
            for j in 0..h as usize {
                for i in 0..w as usize {
                    let p = ids[j * w as usize + i];
                    if p == chiaro::hidden::zbuffer::BACKGROUND {
                        continue;
                    }
                    // The letter drawn in the pixel (moved off its centre when a line runs
                    // there). The fills are never white: a white pixel on it is a label's box.
                    let (px, py, side) = g.rect(i, j);
                    let cell = Bounds::new(
                        px as f32,
                        py as f32,
                        (px + side as i32) as f32,
                        (py + side as i32) as f32,
                    );
                    let id = &scene.polygons[p as usize].id;
                    let Some(b) =
                        c.labels().iter().find(|l| &l.text == id && l.bounds.within(&cell)).map(|l| l.bounds)
                    else {
                        panic!("{name}: pixel ({i}, {j}) has no letter")
                    };
                    for y in b.y0 as u32..b.y1 as u32 {
                        for x in b.x0 as u32..b.x1 as u32 {
                            assert_ne!(
                                c.pixel(x, y),
                                WHITE,
                                "{name}: the letter of pixel ({i}, {j}) is covered"
                            );
                        }
                    }
                    lettered += 1;
                }
            }
            assert!(lettered >= 64, "{name}: {lettered} letters");
        }
    }

    #[test]
    fn the_corpus_cases_draw_and_a_level_beyond_the_tree_is_an_error() {
        let case =
            load_case(&crate::replay::corpus_root().join("hidden/warnock/subdivide-to-pixel-centre.ron"))
                .expect("the case loads");
        let Case::Warnock(wc) = &case else { panic!("a Warnock case") };
        let scene = Scene::from_spec(&wc.scene).unwrap();
        let steps = case.trace().unwrap();
        let mut c = Canvas::new(1600, 1000);
        assert!(draw(&mut c, &scene, &steps, Some(1), false).is_ok());
        let err = draw(&mut c, &scene, &steps, Some(5), false).unwrap_err().to_string();
        assert!(err.contains("--level 5") && err.contains("level 1"), "{err}");
        // The pixel (0, 0) is decided by its centre: T, pixel-centre colour.
        let g = grid(2, 2);
        let (x, y, s) = g.rect(0, 0);
        assert_eq!(c.pixel(x as u32 + s - 12, y as u32 + s - 12), decision_colour(Decision::PixelCentre));
    }
}
