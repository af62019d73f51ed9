//! The notes' four relations of Warnock's algorithm, one panel each: one polygon against one
//! area of interest, the relation the library's classifier (`geom::AreaPolygon::classify` on
//! the rasteriser's snapped outline, the one Warnock's subdivision uses) finds, named in the
//! notes' words. The polygons are those of the
//! corpus case `hidden/warnock/four-relations-surrounding-in-front.ron`, taken one at a time.

use chiaro::geom::{AreaPolygon, PixelArea, Relation};
use chiaro::raster::Outline;
use glam::DVec3;

use crate::draw::canvas::label_bounds;
use crate::draw::frame::{LABEL, SMALL, TOP};
use crate::draw::palette::{INK, MUTED, RULE, fill};
use crate::draw::text::Style;
use crate::draw::view::View;
use crate::draw::{Align, Canvas};

/// The area of interest: 8 × 8 pixels, as in the corpus case.
const AREA: PixelArea = PixelArea { x0: 0, y0: 0, x1: 8, y1: 8 };

/// Each panel's polygon (x, y corners of a rectangle) and the relation it is meant to show.
const PANELS: [(&str, [f64; 4], Relation); 4] = [
    ("S", [-1.0, -1.0, 9.0, 9.0], Relation::Surrounding),
    ("I", [6.0, 2.0, 10.0, 4.0], Relation::Intersecting),
    ("C", [2.0, 2.0, 4.0, 4.0], Relation::Contained),
    ("D", [10.0, 0.0, 12.0, 2.0], Relation::Disjoint),
];

/// The notes' name of a relation and its definition.
pub fn words(r: Relation) -> (&'static str, &'static str) {
    match r {
        Relation::Surrounding => ("surrounding polygon", "completely encloses the area of interest"),
        Relation::Intersecting => {
            ("overlapping or intersecting polygon", "partly inside and partly outside the area")
        }
        Relation::Contained => ("inside or contained polygon", "completely inside the area"),
        Relation::Disjoint => ("outside or disjoint polygon", "completely outside the area"),
    }
}

/// The vertices of a rectangle x0, y0, x1, y1 at depth 1.
fn rectangle([x0, y0, x1, y1]: [f64; 4]) -> Vec<DVec3> {
    [(x0, y0), (x1, y0), (x1, y1), (x0, y1)].iter().map(|&(x, y)| DVec3::new(x, y, 1.0)).collect()
}

/// Each panel's polygon and the relation the classifier finds for it.
pub fn classified() -> Vec<(&'static str, Vec<DVec3>, Relation)> {
    PANELS
        .iter()
        .map(|(id, r, _)| {
            let v = rectangle(*r);
            let area = AreaPolygon::new(Outline::new(&v).fixed());
            let rel = area.classify(&area.all_edges(), &AREA, &mut Vec::new());
            (*id, v, rel)
        })
        .collect()
}

/// The figure: four panels side by side.
pub fn draw(c: &mut Canvas) {
    let (left, top, w, h) = (30.0f32, TOP + 60.0, 385.0f32, 470.0f32);
    // One scale for all four panels: the box of every polygon and the area.
    let (lo, hi) = ((-1.5, -1.5), (12.5, 9.5));
    for (k, (id, v, rel)) in classified().into_iter().enumerate() {
        let x = left + k as f32 * w;
        let (name, definition) = words(rel);
        let letter = char::from(b'a' + k as u8);
        c.text(
            &format!("({letter}) {}", name.split(' ').next().unwrap_or(name)),
            x + w / 2.0,
            top,
            Align::Centre,
            Style::new(LABEL, INK).bold(),
        );
        let view = View::fit(lo, hi, (x + 10.0, top + 30.0, w - 20.0, h - 80.0));
        // The area of interest, shaded as in the notes, then the polygon over it, outlined so
        // that the area's edge shows through where they overlap.
        let area = rectangle([AREA.x0, AREA.y0, AREA.x1, AREA.y1].map(f64::from));
        let a: Vec<(f32, f32)> = area.iter().map(|p| view.at(p.x, p.y)).collect();
        c.fill_polygon(&a, RULE);
        let p: Vec<(f32, f32)> = v.iter().map(|q| view.at(q.x, q.y)).collect();
        c.fill_polygon(&p, fill(k));
        c.stroke_polygon(&p, INK, 3.0, None);
        c.stroke_polygon(&a, INK, 3.0, Some(12.0));
        // The name inside the polygon, at its middle or, when the area's edge runs there, at
        // the middle of a part clear of it.
        let (x0, x1) =
            (p.iter().map(|q| q.0).fold(f32::MAX, f32::min), p.iter().map(|q| q.0).fold(f32::MIN, f32::max));
        let cy = p.iter().map(|q| q.1).sum::<f32>() / 4.0;
        let style = Style::new(LABEL, INK).bold();
        let at = [0.5f32, 0.75, 0.25]
            .iter()
            .map(|t| x0 + (x1 - x0) * t)
            .find(|x| c.is_clear(&label_bounds(id, *x, cy, Align::Centre, style)))
            .unwrap_or((x0 + x1) / 2.0);
        c.label_boxed(id, at, cy, Align::Centre, style);
        let below = top + h - 20.0;
        c.text(name, x + w / 2.0, below, Align::Centre, Style::new(SMALL - 4.0, INK));
        c.text(
            &format!("{id}: {definition}"),
            x + w / 2.0,
            below + 30.0,
            Align::Centre,
            Style::new(SMALL - 8.0, MUTED),
        );
    }
    c.text(
        "dashed: the area of interest (8 × 8 pixels); filled: the polygon, classified by the same test Warnock's subdivision applies",
        800.0,
        TOP + h + 120.0,
        Align::Centre,
        Style::new(SMALL - 6.0, MUTED),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_panel_shows_the_relation_the_classifier_finds_and_the_notes_name() {
        let got: Vec<Relation> = classified().into_iter().map(|(_, _, r)| r).collect();
        let want: Vec<Relation> = PANELS.iter().map(|p| p.2).collect();
        assert_eq!(got, want);
        let mut c = Canvas::new(1600, 1000);
        draw(&mut c);
        for r in want {
            assert!(c.labels().iter().any(|l| l.text == words(r).0), "{r:?} named");
        }
        assert!(c.label_problems().is_empty(), "{:?}", c.label_problems());
    }
}
