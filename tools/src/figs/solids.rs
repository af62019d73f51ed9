//! The colour models' solids in 3-D (notes, Colour Models): the RGB cube, the HSV hexcone with
//! its V axis and black apex, the HLS double hexcone, seen obliquely from above and in front,
//! each face painted in the colour its points stand for (by the library's conversions) and
//! drawn back to front, as the painter's algorithm would; and a point marked in a solid, for
//! the figures of colour cases.

use crate::draw::palette::{INK, MUTED, Rgb, WHITE};
use crate::draw::text::Style;
use crate::draw::{Align, Canvas};
use crate::figs::colour::{hex_radius, hls, hsv};

/// A solid and where it is drawn: the centre of its axis's foot on the canvas and its scale
/// (pixels per unit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame3 {
    /// The canvas point of the axis's foot (height 0 on the axis).
    pub foot: (f32, f32),
    /// Pixels per unit of radius.
    pub scale: f32,
    /// Pixels per unit of height.
    pub height: f32,
}

/// How much the hue plane is squashed: it is seen from above at about 20°.
const TILT: f32 = 0.34;

impl Frame3 {
    /// The canvas point of the solid's point at radius `rho`, hue angle `deg` (counter-clockwise
    /// seen from above, 0° to the right) and height `h`.
    pub fn at(&self, rho: f64, deg: f64, h: f64) -> (f32, f32) {
        let a = deg.to_radians();
        let (x, y) = ((rho * a.cos()) as f32, (rho * a.sin()) as f32);
        (self.foot.0 + self.scale * x, self.foot.1 - self.height * h as f32 - self.scale * TILT * y)
    }

    /// How far back a point at hue `deg` is (larger: farther), to paint back to front.
    fn depth(deg: f64) -> f64 {
        deg.to_radians().sin()
    }
}

/// A quad of the surface and its colour, with its depth for the painter's order.
type Quad = ([(f32, f32); 4], Rgb, f64);

/// Paints quads back to front.
fn paint(c: &mut Canvas, mut quads: Vec<Quad>) {
    quads.sort_by(|a, b| b.2.total_cmp(&a.2));
    for (pts, colour, _) in quads {
        c.fill_tile(&pts, colour);
    }
}

/// The hue steps of the surfaces, degrees.
const STEP: usize = 5;

/// A cone's side from height `h0` (radius `r0`) to `h1` (radius `r1`), the hexagon's radius at
/// each hue, `rows` bands, coloured by `colour(hue, t)` with t from 0 at `h0` to 1 at `h1`.
fn side(
    f: &Frame3,
    (h0, r0): (f64, f64),
    (h1, r1): (f64, f64),
    rows: usize,
    colour: impl Fn(f64, f64) -> Rgb,
) -> Vec<Quad> {
    let mut quads = Vec::new();
    for k in (0..360).step_by(STEP) {
        let (a, b) = (k as f64, (k + STEP) as f64);
        for j in 0..rows {
            let (t0, t1) = (j as f64 / rows as f64, (j + 1) as f64 / rows as f64);
            let (ha, hb) = (h0 + (h1 - h0) * t0, h0 + (h1 - h0) * t1);
            let (ra, rb) = (r0 + (r1 - r0) * t0, r0 + (r1 - r0) * t1);
            let pts = [
                f.at(hex_radius(ra, a), a, ha),
                f.at(hex_radius(ra, b), b, ha),
                f.at(hex_radius(rb, b), b, hb),
                f.at(hex_radius(rb, a), a, hb),
            ];
            let mid = (a + b) / 2.0;
            quads.push((pts, colour(mid, (t0 + t1) / 2.0), Frame3::depth(mid)));
        }
    }
    quads
}

/// A flat hexagon at height `h`, radius `r`, coloured by `colour(hue, s)` (s from the axis).
fn disc(f: &Frame3, h: f64, r: f64, rings: usize, colour: impl Fn(f64, f64) -> Rgb) -> Vec<Quad> {
    let mut quads = Vec::new();
    for k in (0..360).step_by(STEP) {
        let (a, b) = (k as f64, (k + STEP) as f64);
        for j in 0..rings {
            let (s0, s1) = (j as f64 / rings as f64, (j + 1) as f64 / rings as f64);
            let pts = [
                f.at(hex_radius(r * s0, a), a, h),
                f.at(hex_radius(r * s0, b), b, h),
                f.at(hex_radius(r * s1, b), b, h),
                f.at(hex_radius(r * s1, a), a, h),
            ];
            let mid = (a + b) / 2.0;
            quads.push((pts, colour(mid, (s0 + s1) / 2.0), f64::NEG_INFINITY));
        }
    }
    quads
}

/// The hexagon's outline at height `h`, radius `r`.
fn rim(c: &mut Canvas, f: &Frame3, h: f64, r: f64) {
    let pts: Vec<(f32, f32)> = (0..6).map(|k| f.at(r, 60.0 * k as f64, h)).collect();
    c.stroke_polygon(&pts, INK, 2.5, None);
}

/// The HSV hexcone: the side at S = 1 from the black apex (V = 0) up to the top hexagon at
/// V = 1, the top with S from 0 at the axis to 1, the V axis.
pub fn hexcone(c: &mut Canvas, f: &Frame3) {
    let mut quads = side(f, (0.0, 0.0), (1.0, 1.0), 12, |h, v| hsv(h, 1.0, v));
    paint(c, std::mem::take(&mut quads));
    paint(c, disc(f, 1.0, 1.0, 10, |h, s| hsv(h, s, 1.0)));
    rim(c, f, 1.0, 1.0);
    for k in 0..6 {
        let deg = 60.0 * k as f64;
        if Frame3::depth(deg) <= 0.01 {
            c.line(f.at(0.0, 0.0, 0.0), f.at(1.0, deg, 1.0), INK, 1.5);
        }
    }
    axis(c, f, "V", 1.0);
}

/// The HLS double hexcone: the lower cone from black (L = 0) to the full hues at L = 0.5,
/// the upper from there to white (L = 1), the L axis.
pub fn double_hexcone(c: &mut Canvas, f: &Frame3, hue: impl Fn(f64) -> f64 + Copy) {
    paint(c, side(f, (0.0, 0.0), (0.5, 1.0), 8, |h, t| hls(hue(h), 0.5 * t, 1.0)));
    paint(c, side(f, (0.5, 1.0), (1.0, 0.0), 8, |h, t| hls(hue(h), 0.5 + 0.5 * t, 1.0)));
    // The edges: those on the front solid; the back half of the rim and the edges from it,
    // hidden behind the upper cone, dashed (as a drawing of a solid shows hidden edges).
    for k in 0..6 {
        let (a, b) = (60.0 * k as f64, 60.0 * (k + 1) as f64);
        let (p, q) = (f.at(1.0, a, 0.5), f.at(1.0, b, 0.5));
        let white = f.at(0.0, 0.0, 1.0);
        let black = f.at(0.0, 0.0, 0.0);
        if Frame3::depth(a) > 0.01 || Frame3::depth(b) > 0.01 {
            c.dashed(p, q, INK, 1.5, 8.0);
        } else {
            c.line(p, q, INK, 2.5);
        }
        if Frame3::depth(a) > 0.01 {
            c.dashed(p, white, INK, 1.2, 8.0);
            c.dashed(p, black, INK, 1.2, 8.0);
        } else {
            c.line(p, white, INK, 1.2);
            c.line(p, black, INK, 1.5);
        }
    }
    axis(c, f, "L", 1.0);
}

/// The axis from the foot up to `top` (dashed inside the solid), named at its top.
fn axis(c: &mut Canvas, f: &Frame3, name: &str, top: f64) {
    let (a, b) = (f.at(0.0, 0.0, 0.0), f.at(0.0, 0.0, top));
    c.dashed(a, b, INK, 2.5, 10.0);
    let tip = f.at(0.0, 0.0, top + 0.22);
    c.arrow(b, tip, INK, 3.0, 18.0);
    c.label_boxed(name, tip.0 + 18.0, tip.1 + 6.0, Align::Left, Style::new(30.0, INK).bold());
}

/// The hue's arc at height `h` on the front of the solid: a quarter turn up to 0°, the way
/// the hue grows, its arrow at the end, named.
fn hue_arc(c: &mut Canvas, f: &Frame3, h: f64, name: &str) {
    let pts: Vec<(f32, f32)> = (0..=24).map(|k| f.at(0.42, -90.0 + 3.75 * k as f64, h)).collect();
    c.polyline(&pts[..pts.len() - 1], INK, 3.5, None);
    c.arrow(pts[pts.len() - 3], pts[pts.len() - 1], INK, 3.5, 18.0);
    let mid = f.at(0.56, -45.0, h);
    c.label_boxed(name, mid.0, mid.1 + 4.0, Align::Centre, Style::new(28.0, INK).bold());
}

/// The unit cube of a model whose corners (0, 0, 0) … (1, 1, 1) have the RGB colours
/// `colour(p)`: its three faces towards the viewer (where one coordinate is 1), seen
/// obliquely; returns the map from the cube's coordinates to the canvas.
pub fn cube(
    c: &mut Canvas,
    origin: (f32, f32),
    side: f32,
    colour: impl Fn([f64; 3]) -> Rgb,
) -> impl Fn([f64; 3]) -> (f32, f32) {
    let axes = [(-0.56f32, 0.40f32), (1.0, 0.0), (0.0, -1.0)];
    let at = move |p: [f64; 3]| {
        let mut q = origin;
        for k in 0..3 {
            q.0 += axes[k].0 * side * p[k] as f32;
            q.1 += axes[k].1 * side * p[k] as f32;
        }
        q
    };
    let n = 12;
    for k in 0..3 {
        let (a, b) = ((k + 1) % 3, (k + 2) % 3);
        for i in 0..n {
            for j in 0..n {
                let corner = |u: usize, v: usize| {
                    let mut p = [1.0; 3];
                    p[a] = u as f64 / n as f64;
                    p[b] = v as f64 / n as f64;
                    p
                };
                let pts =
                    [at(corner(i, j)), at(corner(i + 1, j)), at(corner(i + 1, j + 1)), at(corner(i, j + 1))];
                let mut mid = [1.0; 3];
                mid[a] = (i as f64 + 0.5) / n as f64;
                mid[b] = (j as f64 + 0.5) / n as f64;
                c.fill_tile(&pts, colour(mid));
            }
        }
    }
    // The edges: those through the hidden origin dashed.
    for k in 0..3 {
        let mut e = [0.0; 3];
        e[k] = 1.0;
        c.dashed(at([0.0; 3]), at(e), MUTED, 2.0, 10.0);
    }
    for v in 1..8u32 {
        let p = [(v & 1) as f64, ((v >> 1) & 1) as f64, ((v >> 2) & 1) as f64];
        for k in 0..3 {
            if p[k] == 0.0 {
                let mut q = p;
                q[k] = 1.0;
                c.line(at(p), at(q), INK, 2.5);
            }
        }
    }
    at
}

/// A point of a solid marked: a disc in its own colour ringed in ink and white, so it shows
/// on any face.
pub fn mark(c: &mut Canvas, at: (f32, f32), colour: Rgb) {
    c.disc(at, 15.0, WHITE);
    c.disc(at, 12.0, INK);
    c.disc(at, 9.0, colour);
}

/// Names the rim's six vertices at height `h` with their hue and angle, beside each vertex
/// away from the axis: above it at the back, below it at the front.
fn name_rim(c: &mut Canvas, f: &Frame3, h: f64, hues: [(&str, f64); 6], style: Style) {
    for (name, deg) in hues {
        let p = f.at(1.0, deg, h);
        let dx = p.0 - f.foot.0;
        let align = Align::away(dx, 40.0);
        let off = if Frame3::depth(deg) > 0.01 { -25.0 } else { 26.0 };
        c.label_boxed(&format!("{name} {deg}°"), p.0 + dx.signum() * 14.0, p.1 + off, align, style);
    }
}

/// The HSV hexcone in 3-D, with the hue angles named.
pub fn hsv_figure(c: &mut Canvas) {
    let f = Frame3 { foot: (800.0, 880.0), scale: 330.0, height: 560.0 };
    hexcone(c, &f);
    let style = Style::new(24.0, INK);
    name_rim(
        c,
        &f,
        1.0,
        [
            ("Red", 0.0),
            ("Yellow", 60.0),
            ("Green", 120.0),
            ("Cyan", 180.0),
            ("Blue", 240.0),
            ("Magenta", 300.0),
        ],
        style,
    );
    hue_arc(c, &f, 1.0, "H");
    let apex = f.at(0.0, 0.0, 0.0);
    c.label_boxed("Black (V = 0)", apex.0 + 26.0, apex.1 + 24.0, Align::Left, style);
    let top = f.at(0.0, 0.0, 1.0);
    c.label_boxed("White (V = 1, S = 0)", top.0 - 20.0, top.1 + 30.0, Align::Right, Style::new(20.0, INK));
    c.text(
        "H: the angle about the V axis; S: from 0 on the axis to 1 on the sides; V: from the black apex up to the top",
        800.0,
        975.0,
        Align::Centre,
        Style::new(22.0, MUTED),
    );
}

/// The HLS double hexcone in 3-D (Tektronix's hue origin: blue at 0°), the hues named.
pub fn hls_figure(c: &mut Canvas) {
    let f = Frame3 { foot: (800.0, 920.0), scale: 330.0, height: 600.0 };
    // Tektronix H = standard H − 240°: the screen angle is the Tektronix hue.
    double_hexcone(c, &f, |tek| tek + 240.0);
    let style = Style::new(24.0, INK);
    name_rim(
        c,
        &f,
        0.5,
        [
            ("Blue", 0.0),
            ("Magenta", 60.0),
            ("Red", 120.0),
            ("Yellow", 180.0),
            ("Green", 240.0),
            ("Cyan", 300.0),
        ],
        style,
    );
    hue_arc(c, &f, 0.5, "H");
    let apex = f.at(0.0, 0.0, 0.0);
    c.label_boxed("Black (L = 0)", apex.0 + 26.0, apex.1 - 4.0, Align::Left, style);
    let top = f.at(0.0, 0.0, 1.0);
    c.label_boxed("White (L = 1)", top.0 - 26.0, top.1 + 4.0, Align::Right, style);
    c.text(
        "the full hues at L = 0.5 and S = 1; S from 0 on the L axis outwards",
        800.0,
        985.0,
        Align::Centre,
        Style::new(22.0, MUTED),
    );
}
