//! The painter's algorithm, from a `Painter` case's trace (notes, Depth Sorts (Painter's Algo)).
//!
//! On the left the picture as painted: each pixel a cell in the colour of the polygon painted
//! last there (pixel-exact), every piece outlined and numbered in paint order at the middle of
//! the pixels it kept, the pieces moved ahead by a swap ringed, and each splitting line drawn
//! where the plane of P cuts Q on the screen. On the right the
//! story of the sort as the trace tells it: the sorted list, each pair's tests (a)–(f) with
//! the one that passed, the reversed tests, swaps, splits and paints. With `--step N` the
//! picture holds only the pieces painted by step N, and the story stops there.
//!
//! The pixels come from [`chiaro::hidden::painter::paint`] on the pieces the sort produced (the
//! same source-pixel rule as the painter itself); the numbering, swaps and splits from the
//! trace's `Paint`, `Swap` and `Split` steps.

use anyhow::{Context, Result, bail};
use chiaro::corpus::cases::painter::PainterCase;
use chiaro::hidden::painter::{PaintedPiece, PainterOptions, depth_sort_with, paint};
use chiaro::scene::Scene;
use chiaro::trace::{NoTrace, PainterStep, Step};

use crate::draw::canvas::{label_bounds, text_mid_bounds};
use crate::draw::cells::{Cell, Grid};
use crate::draw::frame::{self, SMALL, TOP};
use crate::draw::legend::{self, Entry, Swatch};
use crate::draw::palette::{ACCENT, INK, MUTED, RULE, WHITE};
use crate::draw::place::{self, Bounds};
use crate::draw::text::Style;
use crate::draw::view::clip_segment;
use crate::draw::{Align, Canvas};
use crate::figs::zbuffer::polygon_colour;
use crate::figs::{num, section};

/// A segment on the screen: its two ends.
pub type Segment = ((f64, f64), (f64, f64));

/// A split as the trace gives it: the polygon, the plane's owner, and the cut on the screen.
#[derive(Debug, Clone, PartialEq)]
pub struct SplitLine {
    /// The polygon split.
    pub polygon: String,
    /// Whose plane cut it.
    pub by: String,
    /// The ends of the cut on the screen (the vertices both pieces share).
    pub ends: Option<Segment>,
}

/// One line of the story.
#[derive(Debug, Clone, PartialEq)]
struct Line {
    text: String,
    colour: crate::draw::palette::Rgb,
    bold: bool,
}

/// What the trace says, read once.
#[derive(Debug, Default)]
pub struct Story {
    /// The pieces painted, in order.
    pub painted: Vec<String>,
    /// The pieces moved ahead by a swap.
    pub swapped: Vec<String>,
    /// The splits.
    pub splits: Vec<SplitLine>,
    /// The story's lines: every pair's tests (when `tests` was asked) and every event.
    lines: Vec<Line>,
}

/// The cut of a split: the two vertices farthest apart among those both pieces share.
fn cut(a: &[(f64, f64, f64)], b: &[(f64, f64, f64)]) -> Option<Segment> {
    let shared: Vec<(f64, f64)> = a
        .iter()
        .filter(|p| {
            b.iter().any(|q| (p.0 - q.0).abs() < 1e-9 && (p.1 - q.1).abs() < 1e-9 && (p.2 - q.2).abs() < 1e-9)
        })
        .map(|p| (p.0, p.1))
        .collect();
    let mut best: Option<(Segment, f64)> = None;
    for (i, p) in shared.iter().enumerate() {
        for q in &shared[i + 1..] {
            let d = (p.0 - q.0).hypot(p.1 - q.1);
            if best.is_none_or(|b| d > b.1) {
                best = Some(((*p, *q), d));
            }
        }
    }
    best.filter(|b| b.1 > 1e-9).map(|b| b.0)
}

/// Reads the trace; with `tests`, a line per pair of polygons tested, else events only.
pub fn story(steps: &[Step], tests: bool) -> Story {
    let mut s = Story::default();
    // The pair being tested and its results so far.
    let mut pair: Option<(String, String, String)> = None;
    let flush = |s: &mut Story, pair: &mut Option<(String, String, String)>| {
        if let Some((p, q, r)) = pair.take()
            && tests
        {
            s.lines.push(Line { text: format!("P = {p}, Q = {q}: {r}"), colour: INK, bold: false });
        }
    };
    for step in steps {
        let Step::Painter(st) = step else { continue };
        match st {
            PainterStep::Test { p, q, test, passed } | PainterStep::Reversed { p, q, test, passed } => {
                let reversed = matches!(st, PainterStep::Reversed { .. });
                if pair.as_ref().is_none_or(|(pp, qq, _)| pp != p || qq != q) {
                    flush(&mut s, &mut pair);
                    pair = Some((p.clone(), q.clone(), String::new()));
                }
                let r = &mut pair.as_mut().expect("a pair").2;
                if reversed && !r.contains("reversed") {
                    r.push_str(" | reversed");
                }
                r.push_str(&format!(" {}{}", test.letter(), if *passed { "✓" } else { "✗" }));
            }
            other => {
                flush(&mut s, &mut pair);
                let line = |text: String, colour, bold| Line { text, colour, bold };
                match other {
                    PainterStep::Sorted { order } => {
                        s.lines.push(line(format!("sorted, farthest first: {}", order.join(", ")), INK, true))
                    }
                    PainterStep::Swap { p, q } => {
                        s.swapped.push(q.clone());
                        s.lines.push(line(format!("swap: {q} moves ahead of {p}"), ACCENT, true));
                    }
                    PainterStep::Split { polygon, by, pieces, .. } => {
                        let ends = match pieces.as_slice() {
                            [a, b, ..] => cut(&a.vertices, &b.vertices),
                            _ => None,
                        };
                        s.splits.push(SplitLine { polygon: polygon.clone(), by: by.clone(), ends });
                        let names: Vec<&str> = pieces.iter().map(|p| p.polygon.as_str()).collect();
                        s.lines.push(line(
                            format!("split {polygon} by {by}'s plane → {}", names.join(", ")),
                            ACCENT,
                            true,
                        ));
                    }
                    PainterStep::SliverDropped { polygon, area } => s.lines.push(line(
                        format!("sliver {polygon} dropped (area {})", num(*area, 3)),
                        MUTED,
                        false,
                    )),
                    PainterStep::SplitBoundReached { splits } => s.lines.push(line(
                        format!("split bound reached ({splits} splits): paint as it is"),
                        ACCENT,
                        false,
                    )),
                    PainterStep::Unresolved { p, q } => s.lines.push(line(
                        format!("{p} and {q}: no plane cuts either; {p} painted as it is"),
                        MUTED,
                        false,
                    )),
                    PainterStep::Paint { polygon } => {
                        s.painted.push(polygon.clone());
                        s.lines.push(line(format!("paint {}: {polygon}", s.painted.len()), INK, true));
                    }
                    PainterStep::Test { .. } | PainterStep::Reversed { .. } => {}
                }
            }
        }
    }
    flush(&mut s, &mut pair);
    s
}

/// The most lines of the story that fit beside the picture, above the side view.
const LINES: usize = 17;

/// Where the side view goes: under the story (x, y, width, height of its plot).
const SECTION: (f32, f32, f32, f32) = (1010.0, 700.0, 550.0, 215.0);

/// The picture's grid: the viewport's pixels as cells, as large as fit left of the story.
pub fn grid(w: u32, h: u32) -> Grid {
    let (left, top, width, height) = (60.0f32, TOP + 60.0, 820.0f32, 1000.0 - TOP - 60.0 - 200.0);
    let cell = (width / w as f32).min(height / h as f32).min(140.0).floor().max(2.0) as u32;
    let x = left + (width - (cell * w) as f32) / 2.0;
    Grid { x: x as i32, y: top as i32, cell, cols: w as usize, rows: h as usize }
}

/// The canvas point of the screen point (x, y) on `grid`.
pub fn at(grid: &Grid, x: f64, y: f64) -> (f32, f32) {
    (grid.x as f32 + x as f32 * grid.cell as f32, grid.y as f32 + y as f32 * grid.cell as f32)
}

/// The points of cell (col, row) where its colour shows: away from its middle (where a number
/// may sit) and from its edges (where outlines run). The figure keeps its labels off them where
/// it can, and the test reads the cells' colours there.
pub fn probes(grid: &Grid, col: usize, row: usize) -> [(f32, f32); 3] {
    let (x, y, side) = grid.rect(col, row);
    let (x, y, q) = (x as f32, y as f32, side as f32 / 4.0);
    [(x + q, y + q), (x + 3.0 * q, y + q), (x + q, y + 3.0 * q)]
}

/// Where a paint-order number may go, best first: the pixels kept by piece `k`, nearest the
/// middle of all it kept first (the middle itself may lie in another piece's), or the piece's
/// vertex average when it kept none.
fn number_places(g: &Grid, owner: &[Option<usize>], k: usize, piece: &PaintedPiece) -> Vec<(f32, f32)> {
    let w = g.cols;
    let mut mine: Vec<(f64, f64)> = (0..owner.len())
        .filter(|&i| owner[i] == Some(k))
        .map(|i| ((i % w) as f64 + 0.5, (i / w) as f64 + 0.5))
        .collect();
    if mine.is_empty() {
        let n = piece.vertices.len() as f64;
        return vec![at(
            g,
            piece.vertices.iter().map(|v| v.x).sum::<f64>() / n,
            piece.vertices.iter().map(|v| v.y).sum::<f64>() / n,
        )];
    }
    let n = mine.len() as f64;
    let m = (mine.iter().map(|p| p.0).sum::<f64>() / n, mine.iter().map(|p| p.1).sum::<f64>() / n);
    let d = |p: &(f64, f64)| (p.0 - m.0).hypot(p.1 - m.1);
    mine.sort_by(|a, b| d(a).total_cmp(&d(b)));
    mine.iter().map(|p| at(g, p.0, p.1)).collect()
}

/// Where a splitting line's label goes: beside a point of the line (its middle first, then
/// nearer its ends), above it, below it, or to either side (farther when no near place
/// is free), inside the picture, across none of the `lines` drawn and clear of the `taken`
/// boxes (the numbers, their names, the labels placed before); of those the place
/// that hides the fewest of the cells' [`probes`], then the fewest points of the `outlines`.
/// When no place inside the picture is clear (a tiny viewport, a long list of planes), `None`:
/// the line is drawn without its label (the legend names what a splitting line is), rather
/// than a label over the title or another label.
fn line_label_at(
    g: &Grid,
    text: &str,
    style: Style,
    (pa, pb): ((f32, f32), (f32, f32)),
    taken: &[Bounds],
    outlines: &[(f32, f32)],
    lines: &[Drawn],
) -> Option<(f32, f32, Align)> {
    let area = g.bounds();
    let hidden = |b: &Bounds| {
        let cells: usize = (0..g.rows)
            .flat_map(|j| (0..g.cols).map(move |i| (i, j)))
            .map(|(i, j)| probes(g, i, j).iter().filter(|p| b.contains(**p)).count())
            .sum();
        cells * 10_000 + outlines.iter().filter(|p| b.contains(**p)).count()
    };
    // Only the places across none of the lines drawn (outlines and splitting lines): beside
    // the line, or when those are all taken, farther from it.
    [1.0, 1.5, 2.0, 2.5].into_iter().find_map(|scale| {
        let places: Vec<(f32, f32, Align)> = place::beside_segment_by(pa, pb, scale)
            .into_iter()
            .filter(|p| !across(&label_bounds(text, p.0, p.1, p.2, style), lines))
            .collect();
        let boxes: Vec<Bounds> = places.iter().map(|p| label_bounds(text, p.0, p.1, p.2, style)).collect();
        place::best(&boxes, taken, &area, hidden).map(|i| places[i])
    })
}

/// A line drawn on the picture, as its two ends on the canvas.
type Drawn = ((f32, f32), (f32, f32));

/// Whether any of `lines` runs through box `b` (by more than the two pixels the label test
/// forgives).
fn across(b: &Bounds, lines: &[Drawn]) -> bool {
    let inner = b.grow(-2.0);
    lines.iter().any(|l| place::crosses(l.0, l.1, &inner))
}

/// The radius of a paint-order number's disc.
const RADIUS: f32 = 22.0;

/// The radius of the numbers' discs on grid `g`: [`RADIUS`], smaller on small cells, so that a
/// disc never hides most of the one pixel a piece may keep.
fn radius(g: &Grid) -> f32 {
    (g.cell as f32 * 0.3).clamp(11.0, RADIUS)
}
/// The style of a piece's name under its number.
const NAME: Style = Style::new(SMALL - 8.0, INK);
/// The style of a splitting line's label.
const LINE_LABEL: Style = Style::new(SMALL - 6.0, ACCENT);

/// Where a piece's name goes: under its number's disc.
fn name_at(centre: (f32, f32), r: f32) -> (f32, f32) {
    (centre.0, centre.1 + r + 14.0)
}

/// Where the picture's text goes.
#[derive(Debug)]
struct Layout {
    /// The centre of each painted piece's number, in paint order.
    numbers: Vec<(f32, f32)>,
    /// Where each number would rather be (a pixel the piece kept, or its vertex average): a
    /// number moved away from it keeps a thin leader to it.
    anchors: Vec<(f32, f32)>,
    /// Each splitting line's label, one per line: its text, anchor and alignment, or `None`
    /// where no place is clear (the line is drawn without it).
    labels: Vec<Option<(String, f32, f32, Align)>>,
}

/// Lays out the picture's text: the paint-order numbers at the middle of the pixels each
/// painted piece kept (at the pixel nearest it whose number and name the `lines` drawn do not
/// cross), then each splitting line's label clear of them, of the lines and of the labels
/// before.
fn layout(
    g: &Grid,
    order: &[PaintedPiece],
    owner: &[Option<usize>],
    painted: usize,
    drawn: &[(Segment, Vec<&str>)],
    lines: &[Drawn],
) -> Layout {
    let mut numbers: Vec<(f32, f32)> = Vec::new();
    let mut anchors: Vec<(f32, f32)> = Vec::new();
    let r = radius(g);
    for (k, piece) in order.iter().enumerate().take(painted) {
        let places = number_places(g, owner, k, piece);
        let taken = marks(&numbers, order, r);
        let clear = |p: &&(f32, f32)| {
            let (nx, ny) = name_at(**p, r);
            let name = text_mid_bounds(&piece.name, nx, ny, Align::Centre, NAME).grow(2.0);
            let disc = Bounds::around(**p, r + 3.0);
            [disc, name].iter().all(|b| {
                b.within(&g.bounds().grow(r)) && !taken.iter().any(|t| t.overlaps(b)) && !across(b, lines)
            })
        };
        let at = match places.iter().find(clear) {
            Some(p) => Some(*p),
            None => clear_of(g, places[0], &taken, &piece.name, lines),
        };
        // A number with no clear place is left out; its slot stays, off the picture.
        numbers.push(at.unwrap_or((f32::NAN, f32::NAN)));
        anchors.push(places[0]);
    }
    // The outlines drawn, as points a label should rather not hide.
    let area = g.bounds();
    let outlines: Vec<(f32, f32)> = order
        .iter()
        .flat_map(|piece| {
            let pts: Vec<(f32, f32)> = piece.vertices.iter().map(|v| at(g, v.x, v.y)).collect();
            (0..pts.len())
                .flat_map(move |i| place::along(pts[i], pts[(i + 1) % pts.len()], 6.0, &area))
                .collect::<Vec<_>>()
        })
        .collect();
    let mut taken = marks(&numbers, order, radius(g));
    let mut labels = Vec::new();
    for ((a, b), by) in drawn {
        let names: Vec<String> = by.iter().map(|b| format!("{b}'s plane")).collect();
        let text = names.join(", ");
        let ends = (at(g, a.0, a.1), at(g, b.0, b.1));
        let place = line_label_at(g, &text, LINE_LABEL, ends, &taken, &outlines, lines);
        if let Some((x, y, align)) = place {
            taken.push(label_bounds(&text, x, y, align, LINE_LABEL));
        }
        labels.push(place.map(|(x, y, align)| (text, x, y, align)));
    }
    Layout { numbers, anchors, labels }
}

/// Where a number whose place is `want` goes: there, or (a piece that kept no pixel of its
/// own, e.g. one seen edge-on, lands on another's number) the nearest of a ring of places
/// round it that overlaps none of the `taken` marks, lies across none of the `lines` and stays
/// in the grid; failing that, the nearest such place for the number alone (its name is left
/// out); `None` when there is none (a crowded picture: the story still says what was painted
/// n-th).
fn clear_of(g: &Grid, want: (f32, f32), taken: &[Bounds], name: &str, lines: &[Drawn]) -> Option<(f32, f32)> {
    let r = radius(g);
    let area = g.bounds().grow(r);
    // A piece that lies off the viewport still gets its number on the picture, at the edge
    // nearest to it.
    let want = (
        want.0.clamp(area.x0 + r + 3.0, (area.x1 - r - 3.0).max(area.x0 + r + 3.0)),
        want.1.clamp(area.y0 + r + 3.0, (area.y1 - r - 40.0).max(area.y0 + r + 3.0)),
    );
    let boxes = |p: (f32, f32), named: bool| {
        let (nx, ny) = name_at(p, r);
        let name = text_mid_bounds(name, nx, ny, Align::Centre, NAME).grow(2.0);
        let disc = Bounds::around(p, r + 3.0);
        if named { vec![disc, name] } else { vec![disc] }
    };
    let free = |p: (f32, f32), named: bool| {
        boxes(p, named)
            .iter()
            .all(|b| b.within(&area) && !taken.iter().any(|t| t.overlaps(b)) && !across(b, lines))
    };
    let ring = std::iter::once(want).chain(
        [60.0f32, 90.0, 120.0, 160.0, 200.0, 250.0, 300.0].into_iter().flat_map(move |d| {
            (0..16).map(move |k| {
                let a = (k as f32 * 22.5).to_radians();
                (want.0 + d * a.cos(), want.1 + d * a.sin())
            })
        }),
    );
    [true, false].into_iter().find_map(|named| ring.clone().find(|p| free(*p, named)))
}

/// The boxes of the numbers' discs and of the names under them.
fn marks(numbers: &[(f32, f32)], order: &[PaintedPiece], r: f32) -> Vec<Bounds> {
    let mut marks = Vec::new();
    for (centre, piece) in numbers.iter().zip(order) {
        marks.push(Bounds::around(*centre, r + 3.0));
        let (nx, ny) = name_at(*centre, r);
        marks.push(text_mid_bounds(&piece.name, nx, ny, Align::Centre, NAME).grow(2.0));
    }
    marks
}

/// What the picture shows: the scene, the story, the pieces in paint order, how many of them
/// are painted, and which piece owns each pixel.
struct Sorted {
    scene: Scene,
    s: Story,
    order: Vec<PaintedPiece>,
    painted: usize,
    owner: Vec<Option<usize>>,
}

/// Reads `case`'s trace `steps` and sorts its scene again untraced, for the pieces' vertices.
fn sorted(case: &PainterCase, steps: &[Step]) -> Result<Sorted> {
    let scene = Scene::from_spec(&case.scene).context("scene")?;
    if !steps.iter().any(|s| matches!(s, Step::Painter(_))) {
        bail!("the trace has no painter's steps to draw");
    }
    let full = story(steps, true);
    let s = if full.lines.len() <= LINES { full } else { story(steps, false) };
    // The pieces the sort made, in paint order; the first `painted` of them are on the canvas.
    let options = PainterOptions { max_splits: case.max_splits };
    let (order, _) = depth_sort_with(&scene, &options, &mut NoTrace);
    let painted = s.painted.len().min(order.len());
    // The untraced sort is the traced one: the same pieces in the same order.
    if order.iter().zip(&s.painted).any(|(p, name)| p.name != *name) {
        bail!("the trace's paint order differs from the sort's: the figure cannot show it");
    }
    let (owner, _) = paint(&scene, &order[..painted]);
    Ok(Sorted { scene, s, order, painted, owner })
}

/// The splitting lines, each with the polygons whose planes cut along it (two cuts along one
/// line share it and its label).
fn split_lines(s: &Story) -> Vec<(Segment, Vec<&str>)> {
    let mut drawn: Vec<(Segment, Vec<&str>)> = Vec::new();
    for sp in &s.splits {
        let Some(ends) = sp.ends else { continue };
        let same = |e: &Segment| {
            let close = |p: (f64, f64), q: (f64, f64)| (p.0 - q.0).hypot(p.1 - q.1) < 1e-6;
            (close(e.0, ends.0) && close(e.1, ends.1)) || (close(e.0, ends.1) && close(e.1, ends.0))
        };
        match drawn.iter_mut().find(|(e, _)| same(e)) {
            Some((_, by)) => by.push(&sp.by),
            None => drawn.push((ends, vec![&sp.by])),
        }
    }
    drawn
}

/// A small arrow at the right of `g`'s row `row`: the row the side view cuts along.
pub fn row_marker(c: &mut Canvas, g: &Grid, row: u32) {
    let (_, cy) = g.centre(0, row as usize);
    let x = (g.x + g.width() as i32) as f32 + 4.0;
    c.fill_polygon(&[(x, cy), (x + 14.0, cy - 8.0), (x + 14.0, cy + 8.0)], INK);
}

/// Draws the picture and the story of `case`'s trace `steps`.
pub fn draw(c: &mut Canvas, case: &PainterCase, steps: &[Step], step: Option<usize>) -> Result<()> {
    let Sorted { scene, s, order, painted, owner } = sorted(case, steps)?;
    let (w, h) = (scene.viewport.width, scene.viewport.height);

    let title = match step {
        Some(_) => "The painter's algorithm, step by step".to_string(),
        None => "The painter's algorithm: the depth sort".to_string(),
    };
    frame::title(c, &title, &frame::section(&case.source));
    let g = grid(w, h);
    g.draw(c, Some(RULE), |i, j| {
        let k = owner[j * w as usize + i];
        Cell { fill: k.map_or(WHITE, |k| polygon_colour(order[k].source)), label: None, marked: false }
    });
    g.caption(c, &format!("the picture after {painted} of {} paints", order.len()), SMALL);

    // Each piece's outline within the picture (a piece may reach beyond the viewport): solid
    // once painted, dashed before. Every line drawn on the picture is kept, for the text to
    // keep clear of.
    let area = g.bounds();
    let mut lines: Vec<Drawn> = Vec::new();
    let mut stroke = |c: &mut Canvas, pts: &[(f32, f32)], colour, width, dash| {
        c.stroke_polygon_within(pts, colour, width, dash, &area);
        let clip = (area.x0, area.y0, area.x1, area.y1);
        lines.extend((0..pts.len()).filter_map(|i| clip_segment(pts[i], pts[(i + 1) % pts.len()], clip)));
    };
    for (k, piece) in order.iter().enumerate() {
        let pts: Vec<(f32, f32)> = piece.vertices.iter().map(|v| at(&g, v.x, v.y)).collect();
        if k < painted {
            stroke(c, &pts, INK, 2.0, None);
        } else {
            stroke(c, &pts, MUTED, 1.5, Some(8.0));
        }
    }
    // While stepping, the pair being tested: P's outline solid, Q's dashed, both thick in ink
    // (the accent stays the swaps' and splits').
    let pair = match steps.last() {
        Some(Step::Painter(PainterStep::Test { p, q, .. } | PainterStep::Reversed { p, q, .. }))
            if step.is_some() =>
        {
            Some((p.clone(), q.clone()))
        }
        _ => None,
    };
    if let Some((p, q)) = &pair {
        for (name, dash) in [(p, None), (q, Some(12.0))] {
            let outline =
                order.iter().find(|piece| piece.name == *name).map(|piece| &piece.vertices).or_else(|| {
                    scene.polygons.iter().find(|poly| poly.id == *name).map(|poly| &poly.vertices)
                });
            if let Some(vs) = outline {
                let pts: Vec<(f32, f32)> = vs.iter().map(|v| at(&g, v.x, v.y)).collect();
                stroke(c, &pts, INK, 6.0, dash);
            }
        }
    }
    // The splitting lines, across the polygon cut, within the picture, and their labels.
    let drawn = split_lines(&s);
    let clip = (area.x0, area.y0, area.x1, area.y1);
    let cuts: Vec<Option<Drawn>> =
        drawn.iter().map(|((a, b), _)| clip_segment(at(&g, a.0, a.1), at(&g, b.0, b.1), clip)).collect();
    lines.extend(cuts.iter().flatten());
    let lay = layout(&g, &order[..], &owner, painted, &drawn, &lines);
    for (cut, label) in cuts.iter().zip(&lay.labels) {
        if let Some((a, b)) = cut {
            c.line(*a, *b, ACCENT, 5.0);
        }
        if let Some((text, x, y, align)) = label {
            c.label_boxed(text, *x, *y, *align, LINE_LABEL);
        }
    }
    for (((k, piece), centre), anchor) in order.iter().enumerate().zip(lay.numbers).zip(lay.anchors) {
        if centre.0.is_nan() {
            continue;
        }
        let swapped = s.swapped.contains(&piece.name);
        let r = radius(&g);
        let (dx, dy) = (anchor.0 - centre.0, anchor.1 - centre.1);
        let far = dx.hypot(dy);
        if far > r + 4.0 && area.contains(anchor) {
            c.line((centre.0 + dx / far * r, centre.1 + dy / far * r), anchor, MUTED, 1.5);
        }
        c.disc(centre, r, WHITE);
        c.circle(centre, r, if swapped { ACCENT } else { INK }, if swapped { 4.0 } else { 2.0 });
        c.text_mid(
            &(k + 1).to_string(),
            centre.0,
            centre.1 - 3.0,
            Align::Centre,
            Style::new((SMALL - 2.0).min(r * 1.1), INK).bold(),
        );
        // The name under the number, unless a line or a label is there (a crowded picture with
        // no clear place): the story names the piece painted n-th.
        let (nx, ny) = name_at(centre, r);
        if !c.is_clear(&text_mid_bounds(&piece.name, nx, ny, Align::Centre, NAME)) {
            continue;
        }
        c.text_mid(&piece.name, nx, ny, Align::Centre, NAME);
    }

    // The story (its start: a step-through page lists every step beside the figure).
    let (sx, mut sy) = (930.0, TOP + 40.0);
    c.text("the sort, step by step", sx, sy, Align::Left, Style::new(SMALL, INK).bold());
    sy += 10.0;
    let shown = s.lines.len().min(LINES);
    for line in &s.lines[..shown] {
        sy += 26.0;
        let style = Style::new(SMALL - 5.0, line.colour);
        c.text(&line.text, sx, sy, Align::Left, if line.bold { style.bold() } else { style });
    }
    if s.lines.len() > shown {
        sy += 26.0;
        let more = format!("… {} more", s.lines.len() - shown);
        c.text(&more, sx, sy, Align::Left, Style::new(SMALL - 5.0, MUTED));
    }

    // The side view: the planes that tests (d) and (e) compare, along the busiest row.
    let row = section::busiest_row(&scene);
    section::draw(c, &scene, row, SECTION, &section::Extras::default());
    row_marker(c, &g, row);

    // The legend, under the picture.
    let mut entries: Vec<Entry> = scene
        .polygons
        .iter()
        .enumerate()
        .map(|(i, p)| {
            Entry::new(polygon_colour(i), Swatch::Square, format!("polygon {} (and its pieces)", p.id))
        })
        .collect();
    entries.push(Entry::new(WHITE, Swatch::Square, "background (nothing painted there)"));
    let mut keys = vec![Entry::new(INK, Swatch::Dot, "n: painted n-th (ringed: moved by a swap)")];
    if !drawn.is_empty() {
        keys.push(Entry::new(ACCENT, Swatch::Line, "the splitting line (P's plane across Q)"));
    }
    if painted < order.len() {
        keys.push(Entry::new(MUTED, Swatch::Dashed, "a piece not painted yet"));
    }
    if let Some((p, q)) = &pair {
        keys.push(Entry::new(INK, Swatch::Line, format!("being tested: P = {p}")));
        keys.push(Entry::new(INK, Swatch::Dashed, format!("and Q = {q}")));
    }
    let size = SMALL - 8.0;
    let top = g.y as f32 + g.height() as f32 + 46.0;
    let (lw, _) = legend::draw(c, &entries, 60.0, top, size);
    legend::draw(c, &keys, 60.0 + lw + 20.0, top, size);
    if s.lines.iter().all(|l| !l.text.starts_with("P = ")) {
        c.text(
            "(tests: ✓ passed, ✗ failed; only the events shown)",
            sx,
            985.0,
            Align::Left,
            Style::new(SMALL - 8.0, MUTED),
        );
    } else {
        c.text(
            "tests (a)–(f): ✓ passed, ✗ failed; the first that passes settles the pair",
            sx,
            985.0,
            Align::Left,
            Style::new(SMALL - 8.0, MUTED),
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figs::draw_case;
    use chiaro::corpus::{Case, load_case};

    fn case(name: &str) -> (Case, Scene) {
        let case = load_case(&crate::replay::corpus_root().join("hidden/painter").join(name))
            .expect("the case loads");
        let Case::Painter(p) = &case else { panic!("a painter case") };
        let scene = Scene::from_spec(&p.scene).unwrap();
        (case, scene)
    }

    #[test]
    fn the_split_line_passes_through_the_pixels_of_the_cut() {
        let (case, scene) = case("cyclic-overlap-needs-a-split.ron");
        let c = draw_case(&case, None).unwrap();
        let s = story(&case.trace().unwrap(), false);
        // The first split cuts C along z = y, from (4, 4) to (6, 6) (the case's hand calculation).
        assert_eq!(s.splits[0].ends, Some(((4.0, 4.0), (6.0, 6.0))));
        let g = grid(scene.viewport.width, scene.viewport.height);
        for t in [0.25, 0.5, 0.75] {
            let p = at(&g, 4.0 + 2.0 * t, 4.0 + 2.0 * t);
            assert_eq!(c.pixel(p.0 as u32, p.1 as u32), ACCENT, "the cut at t = {t}");
        }
    }

    #[test]
    fn each_cell_has_the_colour_of_the_polygon_every_case_expects() {
        let dir = crate::replay::corpus_root().join("hidden/painter");
        let mut names: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        assert!(names.len() >= 9);
        for name in &names {
            let (case, scene) = case(name);
            let c = draw_case(&case, None).unwrap();
            let Case::Painter(p) = &case else { unreachable!() };
            let rows = &p.expect.output.as_ref().unwrap().rows;
            let g = grid(scene.viewport.width, scene.viewport.height);
            for (j, row) in rows.iter().enumerate() {
                for (i, ch) in row.chars().enumerate() {
                    let want = scene.index_of(&ch.to_string()).map_or(WHITE, polygon_colour);
                    // Every pixel of the cell inside its outline: the expected polygon's colour
                    // (or the background's) is the one most of them have, ahead of every other
                    // polygon's; a number, a label or a splitting line covers only part of it.
                    let (x0, y0, side) = g.rect(i, j);
                    let mut count = |colour| {
                        let inside = (2..side.saturating_sub(2))
                            .flat_map(|dy| (2..side.saturating_sub(2)).map(move |dx| (dx, dy)));
                        inside.filter(|&(dx, dy)| c.pixel(x0 as u32 + dx, y0 as u32 + dy) == colour).count()
                    };
                    let mine = count(want);
                    let others =
                        (0..scene.polygons.len()).map(polygon_colour).chain([WHITE]).filter(|&o| o != want);
                    let rival = others.map(&mut count).max().unwrap_or(0);
                    assert!(
                        mine > rival,
                        "{name}: pixel ({i}, {j}) is {ch}: {mine} pixels of its colour, {rival} of another"
                    );
                }
            }
        }
        // The swap is in the story.
        let (case, _) = case("swap.ron");
        let s = story(&case.trace().unwrap(), true);
        assert_eq!(s.swapped, ["A"]);
        assert_eq!(s.painted, ["A", "B"]);
    }

    #[test]
    fn the_splitting_lines_labels_cover_no_number_name_or_other_label() {
        let mut labelled = 0;
        for e in std::fs::read_dir(crate::replay::corpus_root().join("hidden/painter")).unwrap() {
            let name = e.unwrap().file_name().to_string_lossy().into_owned();
            let (case, scene) = case(&name);
            let Case::Painter(p) = &case else { unreachable!() };
            let sorted = sorted(p, &case.trace().unwrap()).unwrap();
            let g = grid(scene.viewport.width, scene.viewport.height);
            let lines = split_lines(&sorted.s);
            let lay = layout(&g, &sorted.order, &sorted.owner, sorted.painted, &lines, &[]);
            // Every line is drawn; a label where a place is clear (not on a cramped grid).
            assert_eq!(lay.labels.len(), lines.len(), "{name}: a place or none per line");
            let area = g.bounds();
            let boxes: Vec<Bounds> = lay
                .labels
                .iter()
                .flatten()
                .map(|(t, x, y, a)| label_bounds(t, *x, *y, *a, LINE_LABEL))
                .collect();
            for (k, b) in boxes.iter().enumerate() {
                assert!(b.within(&area), "{name}: label {k} leaves the picture");
                assert!(
                    !marks(&lay.numbers, &sorted.order, radius(&g)).iter().any(|m| m.overlaps(b)),
                    "{name}: label {k} covers a number or a name"
                );
                assert!(!boxes[..k].iter().any(|o| o.overlaps(b)), "{name}: label {k} covers another label");
                labelled += 1;
            }
        }
        // The cycle's two lines and the interpenetrating pair's one.
        assert!(labelled >= 3, "{labelled} labels checked");
    }

    #[test]
    fn a_step_before_any_paint_shows_an_empty_picture() {
        let (case, scene) = case("swap.ron");
        let c = draw_case(&case, Some(3)).unwrap();
        let g = grid(scene.viewport.width, scene.viewport.height);
        let (x, y, side) = g.rect(0, 0);
        assert_eq!(c.pixel(x as u32 + side / 8 + 1, y as u32 + side / 2), WHITE);
    }
}
