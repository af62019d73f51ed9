//! The colour-model figures (notes, Colour Models: RGB Colour Model, CMY colour Model, HSV
//! Colour Model, HLS Colour Model): the RGB and CMY cubes with their vertices named, the HSV
//! hexcone seen from the top with the hue angles, the hexcone's cross-section with tints,
//! shades and tones, and the HLS double hexcone with the Tektronix hue angles (blue at 0°).
//!
//! The solids are shaded pixel by pixel with the colour each point stands for.

use chiaro::colour::HueOrigin;
use chiaro::trace::NoTrace;

use crate::draw::frame::{LABEL, SMALL, TOP};
use crate::draw::palette::{INK, MUTED, Rgb, WHITE};
use crate::draw::place::Bounds;
use crate::draw::text::{Style, Weight};
use crate::draw::{Align, Canvas};

/// The hexcone's colour at (H, S, V), hue in degrees, by the library's conversion.
pub(crate) fn hsv(h: f64, s: f64, v: f64) -> Rgb {
    let c = chiaro::colour::Hsv::new(h.rem_euclid(360.0), s, v).to_rgb(&mut NoTrace);
    Rgb::from_unit(c.r, c.g, c.b)
}

/// The double hexcone's colour at (H, L, S), the standard hue origin (red at 0°), by the
/// library's conversion.
pub(crate) fn hls(h: f64, l: f64, s: f64) -> Rgb {
    let c = chiaro::colour::Hls::new(h.rem_euclid(360.0), l, s).to_rgb(HueOrigin::Standard, &mut NoTrace);
    Rgb::from_unit(c.r, c.g, c.b)
}

/// A point on the screen, in pixels.
type Pt = (f32, f32);

fn add(a: Pt, b: Pt) -> Pt {
    (a.0 + b.0, a.1 + b.1)
}

fn scale(a: Pt, k: f32) -> Pt {
    (a.0 * k, a.1 * k)
}

/// A label placed beside a point, away from `from` (the solid's centre), on a white box; or,
/// when that box would lie across an edge or another label, the nearest place round the point
/// that does not.
fn label_away(c: &mut Canvas, s: &str, at: Pt, from: Pt, gap: f32, style: Style) {
    let (dx, dy) = (at.0 - from.0, at.1 - from.1);
    let len = (dx * dx + dy * dy).sqrt().max(1e-3);
    let (ux, uy) = (dx / len, dy / len);
    let align = Align::away(ux, 0.35);
    // Away from the centre, farther and farther, then round the point.
    let mut places: Vec<(f32, f32, Align)> =
        [1.0, 1.6, 2.2].iter().map(|k| (at.0 + ux * gap * k, at.1 + uy * gap * 1.1 * k, align)).collect();
    places.extend(crate::draw::canvas::ring(at));
    let area = Bounds::new(0.0, TOP, c.width() as f32, c.height() as f32 - 60.0);
    // A label pushed out to a clear place keeps a thin leader to its point.
    c.label_led(s, at, &places, style, &area, gap);
}

/// Which cube: the additive RGB one, black at the origin, or the subtractive CMY one, white there.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cube {
    /// R, G, B axes.
    Rgb,
    /// C, M, Y axes: (C, M, Y) = (1, 1, 1) − (R, G, B).
    Cmy,
}

/// The cube's screen axes: the first axis towards the viewer (down-left), the second to the
/// right, the third up; the origin is the hidden vertex.
const ORIGIN: Pt = (720.0, 700.0);
const SIDE: f32 = 380.0;
const AXES: [Pt; 3] = [(-0.56, 0.40), (1.0, 0.0), (0.0, -1.0)];

/// The screen position of the cube's point (a, b, c).
fn cube_point(p: [f32; 3]) -> Pt {
    let mut out = ORIGIN;
    for k in 0..3 {
        out = add(out, scale(AXES[k], SIDE * p[k]));
    }
    out
}

/// The RGB or CMY cube: the three visible faces shaded, the hidden edges dashed, each vertex
/// named with its coordinates, the grey diagonal.
pub fn cube(c: &mut Canvas, which: Cube) {
    let colour_of = |p: [f64; 3]| match which {
        Cube::Rgb => Rgb::from_unit(p[0], p[1], p[2]),
        Cube::Cmy => Rgb::from_unit(1.0 - p[0], 1.0 - p[1], 1.0 - p[2]),
    };
    // The visible faces are those where one coordinate is 1; solve for the other two.
    for k in 0..3 {
        let (a, b) = ((k + 1) % 3, (k + 2) % 3);
        let mut corner = [0.0f32; 3];
        corner[k] = 1.0;
        let o = cube_point(corner);
        let (ea, eb) = (scale(AXES[a], SIDE), scale(AXES[b], SIDE));
        let det = ea.0 * eb.1 - ea.1 * eb.0;
        c.shade(0, 0, c.width() as i32, c.height() as i32, |x, y| {
            let (dx, dy) = (x - o.0, y - o.1);
            let u = (dx * eb.1 - dy * eb.0) / det;
            let v = (ea.0 * dy - ea.1 * dx) / det;
            if !(0.0..=1.0).contains(&u) || !(0.0..=1.0).contains(&v) {
                return None;
            }
            let mut p = [1.0f64; 3];
            p[a] = u as f64;
            p[b] = v as f64;
            Some(colour_of(p))
        });
    }
    // Edges: those through the hidden origin dashed.
    for k in 0..3 {
        let mut e = [0.0f32; 3];
        e[k] = 1.0;
        c.dashed(cube_point([0.0; 3]), cube_point(e), MUTED, 3.0, 12.0);
    }
    for v in 1..8u32 {
        let p = [(v & 1) as f32, ((v >> 1) & 1) as f32, ((v >> 2) & 1) as f32];
        for k in 0..3 {
            if p[k] == 0.0 {
                let mut q = p;
                q[k] = 1.0;
                c.line(cube_point(p), cube_point(q), INK, 3.0);
            }
        }
    }
    // The main diagonal: the greys.
    c.dashed(cube_point([0.0; 3]), cube_point([1.0; 3]), INK, 2.5, 10.0);
    let grey_at = cube_point([0.5, 0.5, 0.5]);
    let (names, axes): ([&str; 8], [&str; 3]) = match which {
        Cube::Rgb => {
            (["Black", "Red", "Green", "Yellow", "Blue", "Magenta", "Cyan", "White"], ["R", "G", "B"])
        }
        Cube::Cmy => {
            (["White", "Cyan", "Magenta", "Blue", "Yellow", "Green", "Red", "Black"], ["C", "M", "Y"])
        }
    };
    // Axis arrows beyond the cube.
    for k in 0..3 {
        let mut e = [0.0f32; 3];
        e[k] = 1.0;
        let from = cube_point(e);
        let mut far = [0.0f32; 3];
        far[k] = 1.25;
        let to = cube_point(far);
        c.arrow(from, to, INK, 3.0, 20.0);
        let tip = cube_point({
            let mut t = [0.0f32; 3];
            t[k] = 1.36;
            t
        });
        c.text_mid(axes[k], tip.0, tip.1, Align::Centre, Style::new(LABEL + 6.0, INK).bold());
    }
    let style = Style::new(LABEL, INK);
    for v in 0..8u32 {
        let p = [(v & 1) as f32, ((v >> 1) & 1) as f32, ((v >> 2) & 1) as f32];
        let at = cube_point(p);
        let fill = colour_of([p[0] as f64, p[1] as f64, p[2] as f64]);
        c.disc(at, 12.0, fill);
        c.circle(at, 12.0, INK, 2.5);
        let text = format!("{} ({}, {}, {})", names[v as usize], p[0], p[1], p[2]);
        // Away from the axis arrows and the edges at each vertex.
        let away: Pt = [
            (-0.4, 1.0),
            (-1.0, -0.35),
            (0.2, 1.0),
            (0.0, 1.0),
            (-1.0, 0.0),
            (-1.0, 0.0),
            (1.0, 0.0),
            (1.0, -0.25),
        ][v as usize];
        label_away(c, &text, at, add(at, scale(away, -10.0)), 30.0, style);
    }
    let note = match which {
        Cube::Rgb => "additive: black at the origin, the greys on the diagonal to white",
        Cube::Cmy => "subtractive: white at the origin; (C, M, Y) = (1, 1, 1) − (R, G, B)",
    };
    let mut places = vec![(grey_at.0 + 18.0, grey_at.1 + 30.0, Align::Left)];
    places.extend(crate::draw::canvas::ring(grey_at));
    let area = Bounds::new(0.0, TOP, c.width() as f32, c.height() as f32 - 60.0);
    c.label_clear("greys", grey_at, &places, Style::new(SMALL, INK), &area);
    c.text(note, c.width() as f32 / 2.0, c.height() as f32 - 40.0, Align::Centre, Style::new(LABEL, MUTED));
}

/// The distance from the centre of a hexagon with vertices at 0°, 60°, ... and circumradius
/// `r` to its edge, in the direction `deg`.
pub(crate) fn hex_radius(r: f64, deg: f64) -> f64 {
    let t = deg.rem_euclid(60.0) - 30.0;
    r * 30f64.to_radians().cos() / t.to_radians().cos()
}

/// A hexagon of circumradius `r` about `centre` whose colour at hue angle θ (screen angle
/// θ + `turn`, counter-clockwise) and saturation is `colour(θ, s)`; vertices labelled.
fn hexagon(c: &mut Canvas, centre: Pt, r: f32, turn: f64, colour: impl Fn(f64, f64) -> Rgb) {
    let (cx, cy) = centre;
    c.shade((cx - r) as i32 - 1, (cy - r) as i32 - 1, (cx + r) as i32 + 2, (cy + r) as i32 + 2, |x, y| {
        let (dx, dy) = ((x - cx) as f64, (cy - y) as f64);
        let screen = dy.atan2(dx).to_degrees();
        let d = (dx * dx + dy * dy).sqrt();
        let edge = hex_radius(r as f64, screen);
        (d <= edge).then(|| colour(screen - turn, d / edge))
    });
    let pts: Vec<Pt> = (0..6)
        .map(|k| {
            let a = (60.0 * k as f64).to_radians();
            (cx + r * a.cos() as f32, cy - r * a.sin() as f32)
        })
        .collect();
    c.stroke_polygon(&pts, INK, 3.0, None);
}

/// A hue's name and colour, by its standard angle (red at 0°).
const HUES: [(&str, f64); 6] =
    [("Red", 0.0), ("Yellow", 60.0), ("Green", 120.0), ("Cyan", 180.0), ("Blue", 240.0), ("Magenta", 300.0)];

/// The HSV hexcone seen from the top (V = 1): hue as the angle about the axis, red at 0°,
/// saturation from 0 on the axis to 1 on the sides; a complementary pair 180° apart.
pub fn hsv_top(c: &mut Canvas) {
    let centre = (800.0f32, 570.0f32);
    let r = 340.0f32;
    hexagon(c, centre, r, 0.0, |h, s| hsv(h, s, 1.0));
    let style = Style::new(LABEL, INK);
    for (name, h) in HUES {
        let a = (h as f32).to_radians();
        let at = (centre.0 + r * a.cos(), centre.1 - r * a.sin());
        c.disc(at, 9.0, INK);
        label_away(c, &format!("{name}  H = {h}°"), at, centre, 26.0, style);
    }
    // Red and cyan: complementary, 180° apart.
    c.dashed((centre.0 - r, centre.1), (centre.0 + r, centre.1), INK, 3.0, 14.0);
    // On two lines under the dashed diameter: on one, it reached over the hexagon's edge.
    for (k, line) in ["complementary:", "180° apart"].iter().enumerate() {
        let y = centre.1 + 34.0 + 30.0 * k as f32;
        c.label_boxed(line, centre.0 - r / 2.0 + 10.0, y, Align::Centre, Style::new(SMALL, INK));
    }
    // S along the green direction; the hue angle as an arc.
    let a = 120f32.to_radians();
    let g = (centre.0 + r * 0.86 * a.cos(), centre.1 - r * 0.86 * a.sin());
    c.arrow(centre, g, INK, 3.5, 22.0);
    c.label_boxed(
        "S: 0 → 1",
        (centre.0 + g.0) / 2.0 + 20.0,
        (centre.1 + g.1) / 2.0,
        Align::Left,
        Style::new(SMALL, INK),
    );
    c.arc(centre, 90.0, 0.0, a, INK, 3.0);
    c.label_boxed("H", centre.0 + 70.0, centre.1 - 90.0, Align::Centre, Style::new(LABEL, INK).bold());
    c.disc(centre, 8.0, INK);
    // Below and right of the centre: above it, it hid the arrow's foot and the arc.
    c.label_boxed(
        "White (S = 0, V = 1)",
        centre.0 + 20.0,
        centre.1 + 64.0,
        Align::Left,
        Style::new(SMALL, INK),
    );
    c.text(
        "the top of the hexcone: the RGB cube seen along its diagonal from white to black",
        c.width() as f32 / 2.0,
        c.height() as f32 - 30.0,
        Align::Centre,
        Style::new(LABEL, MUTED),
    );
}

/// The hexcone's cross-section at one hue (red): the greys on the axis, the pure hue at
/// S = V = 1; tints add white (S down), shades add black (V down), tones add both.
pub fn hsv_section(c: &mut Canvas) {
    let (axis_x, top, apex, width) = (420.0f32, TOP + 150.0, 900.0f32, 640.0f32);
    let height = apex - top;
    c.shade(axis_x as i32, top as i32, (axis_x + width) as i32 + 1, apex as i32 + 1, |x, y| {
        let v = ((apex - y) / height) as f64;
        let radius = ((x - axis_x) / width) as f64;
        (v >= 0.0 && radius >= 0.0 && radius <= v)
            .then(|| hsv(0.0, if v > 0.0 { radius / v } else { 0.0 }, v))
    });
    let (white, hue, black) = ((axis_x, top), (axis_x + width, top), (axis_x, apex));
    c.stroke_polygon(&[white, hue, black], INK, 3.0, None);
    let s = Style::new(LABEL, INK);
    c.label_boxed("White  (S = 0, V = 1)", white.0 - 20.0, white.1, Align::Right, s);
    c.label_boxed("Pure hue  (S = 1, V = 1)", hue.0 + 20.0, hue.1, Align::Left, s);
    c.label_boxed("Black  (V = 0)", black.0 - 20.0, black.1, Align::Right, s);
    c.label_boxed("greys  (S = 0)", axis_x - 20.0, (top + apex) / 2.0, Align::Right, s);
    let bold = Style { weight: Weight::Bold, ..Style::new(LABEL + 4.0, INK) };
    // Tints: from the hue towards white, above the top edge (decrease S, keep V).
    c.arrow((hue.0 - 10.0, top - 28.0), (white.0 + 10.0, top - 28.0), INK, 4.0, 24.0);
    c.label_boxed("tints: add white (decrease S)", (hue.0 + white.0) / 2.0, top - 66.0, Align::Centre, bold);
    // Shades: from the hue towards black, outside the slanted edge (decrease V, keep S).
    let (dx, dy) = (black.0 - hue.0, black.1 - hue.1);
    let len = (dx * dx + dy * dy).sqrt();
    let (ux, uy) = (dx / len, dy / len);
    let (nx, ny) = (uy, -ux); // outward: to the lower right
    let off = |p: Pt, along: f32, out: f32| (p.0 + ux * along + nx * out, p.1 + uy * along + ny * out);
    c.arrow(off(hue, 40.0, 34.0), off(black, -60.0, 34.0), INK, 4.0, 24.0);
    let mid = off(hue, len / 2.0, 64.0);
    c.label_boxed("shades: add black (decrease V)", mid.0, mid.1, Align::Left, bold);
    // Tones: inside, both.
    let tone = (axis_x + width * 0.3, top + height * 0.6);
    c.disc(tone, 10.0, WHITE);
    c.circle(tone, 10.0, INK, 3.0);
    // Named left of the axis, clear of both arrows and the edges, with a thin leader to it.
    let named = (axis_x - 30.0, tone.1);
    c.line((named.0 + 6.0, named.1), (tone.0 - 12.0, tone.1), INK, 1.5);
    c.label_boxed("tones: add both", named.0, named.1, Align::Right, bold);
    c.text(
        "a cross-section of the HSV hexcone at H = 0° (red)",
        c.width() as f32 / 2.0,
        c.height() as f32 - 30.0,
        Align::Centre,
        Style::new(LABEL, MUTED),
    );
}

/// The HLS double hexcone with the Tektronix hue origin (blue at 0°): a side view through
/// red and cyan (L from black to white, S from the axis outwards), and the L = 0.5 hexagon
/// with the Tektronix angles.
pub fn hls_double(c: &mut Canvas) {
    // Side view: red (Tektronix 120°) to the right, cyan (300°) to the left.
    // The bottom leaves the label under the black apex clear of the caption.
    let (cx, top, bottom, half) = (360.0f32, TOP + 110.0, 880.0f32, 260.0f32);
    let mid = (top + bottom) / 2.0;
    c.shade((cx - half) as i32 - 1, top as i32, (cx + half) as i32 + 2, bottom as i32 + 1, |x, y| {
        let l = ((bottom - y) / (bottom - top)) as f64;
        let reach = 1.0 - (2.0 * l - 1.0).abs();
        let d = ((x - cx).abs() / half) as f64;
        let h = if x >= cx { 0.0 } else { 180.0 };
        (d <= reach).then(|| hls(h, l, if reach > 0.0 { d / reach } else { 0.0 }))
    });
    let outline = [(cx, top), (cx + half, mid), (cx, bottom), (cx - half, mid)];
    c.stroke_polygon(&outline, INK, 3.0, None);
    c.dashed((cx, top), (cx, bottom), INK, 2.5, 10.0);
    let s = Style::new(LABEL, INK);
    c.label_boxed("White  L = 1", cx, top - 28.0, Align::Centre, s);
    c.label_boxed("Black  L = 0", cx, bottom + 32.0, Align::Centre, s);
    // The side vertices' hue and angle, one above the other beside the vertex: on one line
    // they reached over the diamond's edges or into the top view.
    for (name, angle, x, align) in
        [("Red", "120°", cx + half + 18.0, Align::Left), ("Cyan", "300°", cx - half - 18.0, Align::Right)]
    {
        c.label_boxed(name, x, mid - 17.0, align, s);
        c.label_boxed(angle, x, mid + 17.0, align, s);
    }
    c.dashed((cx - half, mid), (cx + half, mid), INK, 2.0, 10.0);
    // Each half of the L = 0.5 line says one thing, clear of the dashed axis between them.
    let small = Style::new(SMALL, INK);
    c.label_boxed("L = 0.5", cx - half / 2.0, mid - 24.0, Align::Centre, small);
    c.label_boxed("full hues: S = 1", cx + 12.0, mid + 26.0, Align::Left, small);
    c.label_boxed("greys (S = 0)", cx + 12.0, mid - 90.0, Align::Left, small);

    // Top view at L = 0.5, Tektronix angles: blue at 0°, then magenta, red, yellow, green, cyan.
    // Far enough from the right edge for the label beyond the 0° vertex.
    let centre = (1185.0f32, mid);
    let r = 260.0f32;
    // Tektronix H = standard H − 240° (blue, standard 240°, at 0°).
    hexagon(c, centre, r, -240.0, |h, sat| hls(h, 0.5, sat));
    for (name, h) in HUES {
        let tek = (h - 240.0).rem_euclid(360.0);
        let a = (tek as f32).to_radians();
        let at = (centre.0 + r * a.cos(), centre.1 - r * a.sin());
        c.disc(at, 9.0, INK);
        label_away(c, &format!("{name} {tek}°"), at, centre, 24.0, s);
    }
    c.arc(centre, 70.0, 0.0, 60f32.to_radians(), INK, 3.0);
    c.label_boxed("H", centre.0 + 75.0, centre.1 - 55.0, Align::Left, Style::new(LABEL, INK).bold());
    c.disc(centre, 7.0, INK);
    c.text(
        "HLS as Tektronix defines it: H = 0° is blue; complementary hues are 180° apart",
        c.width() as f32 / 2.0,
        c.height() as f32 - 30.0,
        Align::Centre,
        Style::new(LABEL, MUTED),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hue_circle_is_red_yellow_green_cyan_blue_magenta() {
        let at = |h| hsv(h, 1.0, 1.0);
        assert_eq!(at(0.0), Rgb(255, 0, 0));
        assert_eq!(at(60.0), Rgb(255, 255, 0));
        assert_eq!(at(120.0), Rgb(0, 255, 0));
        assert_eq!(at(240.0), Rgb(0, 0, 255));
        assert_eq!(hls(0.0, 0.5, 1.0), Rgb(255, 0, 0));
        assert_eq!(hls(0.0, 1.0, 1.0), WHITE);
        assert_eq!(hls(90.0, 0.0, 1.0), Rgb(0, 0, 0));
        assert_eq!(hsv(0.0, 0.0, 0.5), Rgb(128, 128, 128));
    }

    #[test]
    fn the_hexagon_edge_is_at_the_circumradius_at_a_vertex_and_nearer_between() {
        assert!((hex_radius(1.0, 0.0) - 1.0).abs() < 1e-12);
        assert!((hex_radius(1.0, 30.0) - 3f64.sqrt() / 2.0).abs() < 1e-12);
        assert!((hex_radius(1.0, -60.0) - 1.0).abs() < 1e-12);
    }
}

#[cfg(test)]
mod figure_tests {
    use super::*;
    use crate::figs::builtin;

    fn render(file: &str) -> Canvas {
        builtin().into_iter().find(|f| f.file == file).expect("the figure exists").render()
    }

    fn close(a: Rgb, b: Rgb) -> bool {
        (a.0 as i32 - b.0 as i32).abs() <= 3
            && (a.1 as i32 - b.1 as i32).abs() <= 3
            && (a.2 as i32 - b.2 as i32).abs() <= 3
    }

    #[test]
    fn each_visible_face_of_the_cubes_shows_the_colour_of_its_coordinates() {
        let rgb = render("colour-rgb-cube.png");
        let cmy = render("colour-cmy-cube.png");
        for p in [[1.0, 0.25, 0.6], [0.6, 1.0, 0.3], [0.6, 0.4, 1.0]] {
            let at = cube_point([p[0] as f32, p[1] as f32, p[2] as f32]);
            let (x, y) = (at.0 as u32, at.1 as u32);
            assert!(
                close(rgb.pixel(x, y), Rgb::from_unit(p[0], p[1], p[2])),
                "RGB {p:?}: {:?}",
                rgb.pixel(x, y)
            );
            let want = Rgb::from_unit(1.0 - p[0], 1.0 - p[1], 1.0 - p[2]);
            assert!(close(cmy.pixel(x, y), want), "CMY {p:?}: {:?}", cmy.pixel(x, y));
        }
    }

    #[test]
    fn the_hexcone_top_has_each_hue_at_its_angle() {
        let c = render("colour-hsv-hexcone-top.png");
        let (centre, r) = ((800.0f32, 570.0f32), 340.0f32);
        for (name, h) in HUES {
            let a = (h as f32 + 10.0).to_radians();
            let at = (centre.0 + 0.9 * r * a.cos(), centre.1 - 0.9 * r * a.sin());
            let got = c.pixel(at.0 as u32, at.1 as u32);
            let d = hex_radius(r as f64, h + 10.0);
            let want = hsv(h + 10.0, 0.9 * r as f64 / d, 1.0);
            assert!(close(got, want), "{name}: {got:?} against {want:?}");
        }
    }
}
