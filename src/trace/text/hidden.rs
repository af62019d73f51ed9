//! Sentences for the hidden-surface steps: back faces, the z-buffer, the painter's sort,
//! Warnock's subdivision, and the spans of scan conversion (notes, Hidden Surfaces).

use super::{Narrator, num, vector};
use crate::trace::{
    BackFaceForm, BackFaceStep, Decision, DepthVerdict, Facing, PainterStep, PainterTest, RasterStep,
    Relation, WarnockStep, ZStep,
};

impl Narrator {
    /// The z-buffer: a polygon's depth tests are nested under it.
    pub(super) fn z(&mut self, s: &ZStep) -> (usize, String) {
        match s {
            ZStep::Init { width, height, depth, background } => {
                self.owner.clear();
                self.in_polygon = false;
                (
                    0,
                    format!(
                        "set the frame buffer to the background {} and the z-buffer to {} at all {width} × {height} pixels",
                        vector(background),
                        num(*depth)
                    ),
                )
            }
            ZStep::Polygon { polygon, id } => {
                if self.ids.len() <= *polygon {
                    self.ids.resize(*polygon + 1, String::new());
                }
                self.ids[*polygon] = id.clone();
                self.in_polygon = true;
                (0, format!("polygon {id}: scan-convert it and test the depth at each of its pixels"))
            }
            ZStep::Culled { polygon } => (
                0,
                format!("polygon {} is a back face: removed before scan conversion", self.polygon(*polygon)),
            ),
            ZStep::EdgeOn { polygon } => (
                0,
                format!(
                    "polygon {} is edge-on to the screen (C = 0): seen as a line, it covers no pixel",
                    self.polygon(*polygon)
                ),
            ),
            ZStep::DepthTest { x, y, polygon, z, stored, verdict } => {
                let name = self.polygon(*polygon);
                let held = match self.owner.get(&(*x, *y)) {
                    Some(&p) => self.polygon(p),
                    None => "background".into(),
                };
                let text = match verdict {
                    DepthVerdict::Replaced => {
                        self.owner.insert((*x, *y), *polygon);
                        format!(
                            "pixel ({x}, {y}): polygon {name} at depth {} is in front of the stored {} ({held}): written to the frame buffer and the z-buffer",
                            num(*z),
                            num(*stored)
                        )
                    }
                    DepthVerdict::Behind => format!(
                        "pixel ({x}, {y}): polygon {name} at depth {} is behind the stored {} ({held}): kept, no action is taken",
                        num(*z),
                        num(*stored)
                    ),
                    DepthVerdict::Tie => format!(
                        "pixel ({x}, {y}): polygon {name} at depth {} ties with the stored {} ({held}): the strict test keeps {held}",
                        num(*z),
                        num(*stored)
                    ),
                };
                (usize::from(self.in_polygon), text)
            }
        }
    }

    /// Warnock: an area at its level, its classifications and decision one deeper.
    pub(super) fn warnock(&mut self, s: &WarnockStep) -> (usize, String) {
        match s {
            WarnockStep::Area { x, y, width, height, level } => {
                self.level = *level as usize;
                (
                    self.level,
                    format!(
                        "area x {x}–{}, y {y}–{} ({width} × {height} pixels, level {level})",
                        x + width,
                        y + height
                    ),
                )
            }
            WarnockStep::Classify { polygon, relation } => {
                let how = match relation {
                    Relation::Surrounding => "surrounds it",
                    Relation::Intersecting => "intersects it (partly inside, partly outside)",
                    Relation::Contained => "is contained in it",
                    Relation::Disjoint => "is disjoint from it",
                };
                (self.level + 1, format!("{polygon} {how}"))
            }
            WarnockStep::Decide { decision, polygon } => {
                let p = polygon.as_deref().unwrap_or("none");
                let text = match decision {
                    Decision::AllDisjoint => "every polygon is disjoint: the background colour".to_string(),
                    Decision::OneInside => format!(
                        "one polygon is intersecting or contained: the background, then {p} scan-converted within the area"
                    ),
                    Decision::OneSurrounding => format!("one surrounding polygon and no other: paint {p}"),
                    Decision::SurroundingInFront => {
                        format!(
                            "{p} surrounds the area and is in front of every other polygon over it: paint {p}"
                        )
                    }
                    Decision::Subdivide => "no case settles it: divide the area into four".to_string(),
                    Decision::PixelCentre => match polygon {
                        Some(p) => format!("one pixel: the nearest polygon at its centre is {p}"),
                        None => "one pixel: no polygon covers its centre, the background".to_string(),
                    },
                };
                (self.level + 1, text)
            }
            WarnockStep::CentreDepth { polygon, z } => {
                (self.level + 2, format!("{polygon} covers the pixel's centre at depth {}", num(*z)))
            }
        }
    }
}

/// Back-face detection: N·V and the verdict.
pub(super) fn backface(s: &BackFaceStep) -> String {
    let BackFaceStep::Test { polygon, form, normal, view, dot, verdict } = s;
    let how = match form {
        BackFaceForm::Eye => "V towards the eye",
        BackFaceForm::Direction => "V the direction towards the viewer",
        BackFaceForm::Projected => "in projection coordinates V = (0, 0, Vz), so only the sign of C counts",
    };
    let outcome = match verdict {
        Facing::Front => "N·V > 0: a front face, kept",
        Facing::Back => "N·V ≤ 0: a back face, removed",
    };
    format!(
        "polygon {polygon}: N = {}, {how}, V = {}: N·V = {}; {outcome}",
        vector(normal),
        vector(view),
        num(*dot)
    )
}

/// The painter's question for one test letter, P about to be painted and Q before it.
fn question(test: PainterTest, p: &str, q: &str) -> String {
    match test {
        PainterTest::A => {
            format!("are the z-extents apart, {q} entirely nearer than {p} (z_Q max < z_P min)?")
        }
        PainterTest::B => format!("do the y-extents of {p} and {q} not overlap?"),
        PainterTest::C => format!("do the x-extents of {p} and {q} not overlap?"),
        PainterTest::D => format!("is {p} entirely on the opposite side of {q}'s plane from the viewer?"),
        PainterTest::E => format!("is {q} entirely on the same side of {p}'s plane as the viewer?"),
        PainterTest::F => format!("do the projections of {p} and {q} on the screen not overlap?"),
    }
}

/// The painter's sort: the tests on a pair, swaps and splits nested under the list.
pub(super) fn painter(s: &PainterStep) -> (usize, String) {
    match s {
        PainterStep::Sorted { order } => {
            (0, format!("sort by decreasing depth, farthest first: {}", order.join(", ")))
        }
        PainterStep::Test { p, q, test, passed } => {
            let answer = if *passed { format!("yes: {q} cannot obscure {p}") } else { "no".into() };
            (1, format!("P = {p}, Q = {q}, test ({}): {} {answer}", test.letter(), question(*test, p, q)))
        }
        PainterStep::Reversed { p, q, test, passed } => {
            // The roles swapped: can Q be scan-converted before P?
            let answer = if *passed { format!("yes: {q} can go before {p}") } else { "no".into() };
            (
                1,
                format!(
                    "every test failed; reversed test ({}) for {q} before {p}: {} {answer}",
                    test.letter(),
                    question(*test, q, p)
                ),
            )
        }
        PainterStep::Swap { p, q } => {
            (1, format!("swap: {q} moves ahead of {p} in the list and is marked as swapped"))
        }
        PainterStep::Split { polygon, by, normal, d, pieces } => {
            let names: Vec<String> = pieces
                .iter()
                .map(|piece| format!("{} ({} vertices)", piece.polygon, piece.vertices.len()))
                .collect();
            (
                1,
                format!(
                    "split {polygon} by the plane of {by} ({}·(x, y, z) + {} = 0) into {}",
                    vector(&[normal.0, normal.1, normal.2]),
                    num(*d),
                    names.join(" and ")
                ),
            )
        }
        PainterStep::SliverDropped { polygon, area } => {
            (1, format!("the piece {polygon} has an area of only {}: a sliver, dropped", num(*area)))
        }
        PainterStep::SplitBoundReached { splits } => (
            0,
            format!(
                "the bound of {splits} splits is reached: from here on P is painted where the order is unresolved"
            ),
        ),
        PainterStep::Unresolved { p, q } => {
            (1, format!("no plane of {p} or {q} cuts the other: {p} is painted as it is"))
        }
        PainterStep::Paint { polygon } => (0, format!("every Q passed a test: paint {polygon}")),
    }
}

/// A span of scan conversion.
pub(super) fn raster(s: &RasterStep) -> String {
    let RasterStep::Span { y, x_first, x_last, left, right } = s;
    format!(
        "row {y}: pixels {x_first}–{x_last} are covered, between x = {} (edge {}) and x = {} (edge {}) on the centre line y = {}.5",
        num(left.x),
        left.edge,
        num(right.x),
        right.edge,
        y
    )
}
