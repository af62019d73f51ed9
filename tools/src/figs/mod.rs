//! The lecture figures: the built-in ones (drawn from the notes' statements and the library's
//! pure functions) and the ones drawn from a corpus case's trace.
//!
//! [`builtin`] lists the first kind with their titles, the notes' section and a caption for the
//! index page; [`CASES`] names the corpus cases `chiaro figures` draws; [`draw_case`] draws any
//! case of a family that has a figure, optionally only up to a step (`--step N`).

pub mod backface;
pub mod cie;
pub mod cie_case;
pub mod colour;
pub mod colour_case;
pub mod halftone;
pub mod illumination;
pub mod light_properties;
pub mod light_terms;
pub mod lit_sphere;
pub mod motion_case;
pub mod painter;
pub mod section;
pub mod shade;
pub mod solids;
pub mod warn_geometry;
pub mod warnock;
pub mod warnock_relations;
pub mod yiq;
pub mod zbuffer;
pub mod zbuffer_ray;

#[cfg(test)]
mod label_test;

use anyhow::{Context, Result, bail};
use chiaro::corpus::Case;
use chiaro::trace::Step;

use crate::draw::Canvas;
use crate::draw::frame;

/// The size of every figure, in pixels (16:10, for slides).
pub const WIDTH: u32 = 1600;
/// The height of every figure.
pub const HEIGHT: u32 = 1000;

/// A built-in figure.
pub struct Figure {
    /// The file name in the output folder.
    pub file: &'static str,
    /// The title drawn at the top.
    pub title: &'static str,
    /// The notes' section it illustrates.
    pub section: &'static str,
    /// The caption on the index page.
    pub caption: &'static str,
    /// Draws the content below the title.
    pub draw: fn(&mut Canvas),
}

impl Figure {
    /// The figure, titled.
    pub fn render(&self) -> Canvas {
        let mut c = Canvas::new(WIDTH, HEIGHT);
        frame::title(&mut c, self.title, self.section);
        (self.draw)(&mut c);
        c
    }
}

/// Every built-in figure, in the notes' order.
pub fn builtin() -> Vec<Figure> {
    use colour::Cube;
    vec![
        Figure {
            file: "light-properties.png",
            title: "The properties of light",
            section: "Properties of Light (dominant frequency, brightness, purity; complementary colours)",
            caption: "White light holds every visible frequency; an object reflects some of them, and the combination of reflected frequencies is its colour. A red object reflects mostly the lower frequencies (the longer wavelengths). Its dominant frequency is the hue, its purity the saturation and its intensity the brightness, each worked out from the spectrum with the CIE colour-matching functions. Adding white light makes a pastel: the same hue, less pure. Halving the power keeps the chromaticity and halves the brightness. Red & cyan, green & magenta, blue & yellow are complementary: each pair adds to white.",
            draw: light_properties::draw,
        },
        Figure {
            file: "cie-colour-matching-functions.png",
            title: "The CIE colour-matching functions",
            section: "CIE Chromaticity Diagram (the standard primaries X, Y, Z, defined with positive colour-matching functions)",
            caption: "x̄(λ), ȳ(λ) and z̄(λ) of the CIE 1931 2° observer, 360 to 830 nm: the amounts of the three imaginary primaries that match unit power of each wavelength. None is negative, which is why the CIE chose these primaries; ȳ is the eye's luminous efficiency, so Y is the luminance.",
            draw: cie::matching,
        },
        Figure {
            file: "cie-chromaticity-diagram.png",
            title: "The CIE chromaticity diagram",
            section: "CIE Chromaticity Diagram; RGB Colour Model (the table of primaries)",
            caption: "The spectral locus of the CIE 1931 2° observer labelled in nanometres, closed by the purple line; Illuminant C; the gamuts of the CIE RGB (vertices R, G, B; its edges lie along the locus and close to the purple line) and NTSC primaries from the notes' table; the dominant wavelength of O, found by drawing from C through O to the locus; and a complementary pair D, E on a line through C.",
            draw: cie::diagram,
        },
        Figure {
            file: "cie-dominant-purity.png",
            title: "Dominant wavelength, purity and the purple line",
            section: "CIE Chromaticity Diagram (dominant wavelength and purity; the purple line is not part of the spectrum)",
            caption: "The ray from the white C through a colour O meets the spectral locus at P: the dominant wavelength of O, and its purity is the ratio of the distances CO / CP. The ray through Q meets the purple line instead, which is not spectral, so Q has no dominant wavelength: it is named by its complementary wavelength, where the ray backwards through C meets the locus.",
            draw: cie::dominance,
        },
        Figure {
            file: "colour-rgb-cube.png",
            title: "The RGB colour cube",
            section: "Colour Models, RGB Colour Model",
            caption: "The unit cube on the R, G, B axes: black at the origin, white at (1, 1, 1), the greys on the main diagonal; yellow (1, 1, 0) is red plus green.",
            draw: |c| colour::cube(c, Cube::Rgb),
        },
        Figure {
            file: "colour-cmy-cube.png",
            title: "The CMY colour cube",
            section: "Colour Models, CMY colour Model",
            caption: "The same cube with white at the origin and black at (1, 1, 1): colours are what is subtracted from white, (C, M, Y) = (1, 1, 1) − (R, G, B).",
            draw: |c| colour::cube(c, Cube::Cmy),
        },
        Figure {
            file: "colour-yiq-luminance.png",
            title: "YIQ: the luminance of the hues",
            section: "Colour Models (YIQ, used for broadcast TV colour systems)",
            caption: "The full hues in a strip, and under it each hue's luminance Y as the grey a black-and-white television shows: yellow is light, blue dark. The chart gives Y and the two chrominance signals I and Q against the hue, all from the NTSC RGB-to-YIQ matrix.",
            draw: yiq::luminance,
        },
        Figure {
            file: "colour-hsv-hexcone-3d.png",
            title: "The HSV hexcone in three dimensions",
            section: "Colour Models, HSV Colour Model (the hexcone)",
            caption: "The hexcone seen from above and in front, each face in the colours its points stand for: V runs up the axis from the black apex (V = 0) to the top hexagon (V = 1), where white sits on the axis; S runs from 0 on the axis to 1 on the sides; H is the angle about the axis, red at 0°.",
            draw: solids::hsv_figure,
        },
        Figure {
            file: "colour-hsv-hexcone-top.png",
            title: "The HSV hexcone, seen from the top",
            section: "Colour Models, HSV Colour Model",
            caption: "Hue is the angle about the vertical axis, red at 0°, green at 120°, blue at 240°; saturation runs from 0 on the axis to 1 on the sides; complementary colours are 180° apart.",
            draw: colour::hsv_top,
        },
        Figure {
            file: "colour-hsv-tints-shades-tones.png",
            title: "Tints, shades and tones in the HSV hexcone",
            section: "Colour Models, HSV Colour Model (cross-sectional plane)",
            caption: "A cross-section of the hexcone at one hue: white added to the pure hue gives tints (S decreases), black gives shades (V decreases), both give tones.",
            draw: colour::hsv_section,
        },
        Figure {
            file: "colour-hls-double-hexcone-3d.png",
            title: "The HLS double hexcone in three dimensions",
            section: "Colour Models, HLS Colour Model (the double hexcone)",
            caption: "Two hexcones base to base: lightness L runs up the axis from black (L = 0) to white (L = 1), the full hues lie on the shared rim at L = 0.5 and S = 1; hue angles as Tektronix defines them, blue at 0°, magenta 60°, red 120°.",
            draw: solids::hls_figure,
        },
        Figure {
            file: "colour-hls-double-hexcone.png",
            title: "The HLS double hexcone (Tektronix)",
            section: "Colour Models, HLS Colour Model",
            caption: "Lightness from black (L = 0) to white (L = 1), the full hues at L = 0.5 and S = 1; Tektronix puts blue at H = 0°, magenta at 60°, red at 120°, yellow at 180°.",
            draw: colour::hls_double,
        },
        Figure {
            file: "light-diffuse-lambert.png",
            title: "Diffuse reflection: Lambert's cos θ",
            section: "Illumination Models, Diffuse illumination (Reflection); point and distributed light sources",
            caption: "The diffuse term kd·Ip·cos θ against the angle θ between the normal and the light, computed by the illumination model at one point; and a white sphere lit by a point source beside the same sphere lit by a distributed source of the same intensity, whose samples soften the edge where the surface turns away from the light.",
            draw: lit_sphere::lambert,
        },
        Figure {
            file: "light-phong-geometry.png",
            title: "The geometry of the Phong model",
            section: "Illumination Models, Specular Reflection & Phong Model",
            caption: "At a surface point: the normal N, the vector L to the light, its reflection R (at the same angle θ on the other side of N) and the vector V to the viewer; φ is the angle between R and V, and the specular term is ks·I·cosⁿ φ = ks·I·(V·R)^n.",
            draw: illumination::phong_geometry,
        },
        Figure {
            file: "light-cos-n-phi.png",
            title: "Phong's specular fall-off cosⁿ φ",
            section: "Illumination Models, Phong Model",
            caption: "cosⁿ φ over φ from 0° to 90° for several n: a large n for a shiny surface (a narrow highlight), a small n for a rough one.",
            draw: illumination::cos_n,
        },
        Figure {
            file: "light-sphere-term-by-term.png",
            title: "A lit sphere built up term by term",
            section: "Illumination Models (ambient, diffuse and specular reflection; several light sources; the Phong exponent n)",
            caption: "A white sphere evaluated by the illumination model at every pixel: ambient light alone is flat; adding the diffuse term of one light shows the shape; the specular term adds the highlight; a second light adds its own diffuse and specular terms. Below, the same light on a rough surface (small n: a wide, dim highlight) and on a shiny one (large n: a small, sharp one).",
            draw: lit_sphere::terms,
        },
        Figure {
            file: "light-warn-falloff.png",
            title: "The Warn spotlight's fall-off",
            section: "Illumination Models, Warn Model",
            caption: "The intensity a Warn spotlight sends at angle φ from its central direction, Ip·cosⁿ φ: a larger n concentrates the light; a cone cuts it off entirely beyond its half-angle.",
            draw: illumination::warn_falloff,
        },
        Figure {
            file: "light-warn-geometry.png",
            title: "The Warn spotlight's geometry",
            section: "Illumination Models, Warn Model (the central direction, cosⁿ φ, the flaps)",
            caption: "A side view of the plane through a Warn spotlight: its central direction L, the cone beyond which it sends no light, the two flaps that bound the lit region, and at every point the factor cosⁿ φ it sends there, φ the angle from L, as the model computes it.",
            draw: warn_geometry::draw,
        },
        Figure {
            file: "shade-gouraud-triangle.png",
            title: "Gouraud shading: intensities interpolated",
            section: "Gouraud shading (the vertex intensities, interpolated down the edges and along each span)",
            caption: "A triangle with its own vertex normals, lit: the illumination model gives an intensity at each vertex (I₀, I₁, I₂), which is interpolated down the edges and then along each scan line. The framed span runs from A to B on its row's centre line; the strip shows its pixels, each the one before plus the gradient (B_s − A_s)/(B_x − A_x). A highlight between the vertices is missed.",
            draw: shade::builtin_gouraud,
        },
        Figure {
            file: "shade-phong-triangle.png",
            title: "Phong shading: normals interpolated",
            section: "Phong Shading (the normals interpolated, renormalised at each pixel, then the model)",
            caption: "The same triangle shaded by Phong's method: the vertex normals (arrows: their x and y on the screen) are interpolated down the edges and along each span, renormalised at each pixel, and the model is evaluated there, so the highlight inside the triangle appears. The plot shows the interpolated normal's x along the framed span, linear from A to B, and its length |N| at each pixel: below 1 all along the span, A and B included, since they are themselves interpolated down the edges; only at a vertex is |N| = 1.",
            draw: shade::builtin_phong,
        },
        Figure {
            file: "halftone-ramp-every-method.png",
            title: "A grey ramp halftoned by every method",
            section: "Halftone Shading (2×2 and 3×3 pixel patterns; compared with ordered dither and error diffusion)",
            caption: "The same 96×6 grey ramp through the notes' 2×2 and 3×3 pixel patterns (the image grows 2× and 3×), Bayer's ordered dither of 2×2, 4×4 and 8×8, and Floyd–Steinberg error diffusion, drawn at the same width (a pixel on is white, off a black printed dot); the eye's average, modelled by a Gaussian blur, is compared with the input's at the right.",
            draw: halftone::ramp,
        },
        Figure {
            file: "hidden-zbuffer-one-ray.png",
            title: "The z-buffer along one projection ray",
            section: "Depth Buffer (Z-Buffer), Example (surfaces S1, S2, S3 along the projection from (x, y))",
            caption: "Three surfaces over one pixel, run through the z-buffer in the order S3, S1, S2. Seen from the side along the pixel's row, its projection ray meets S1 first, then S2, then S3; the depth test stores S3 into the empty buffer, replaces it by the nearer S1, and leaves S1 when S2 proves to lie behind it. S1 has the smallest depth at that position, so it is the visible surface: the frame buffer and the depth buffer after all three surfaces show it.",
            draw: zbuffer_ray::draw,
        },
        Figure {
            file: "hidden-warnock-four-relations.png",
            title: "Warnock's four relations of a polygon to an area",
            section: "Area Subdivision (Warnock): the four relationships",
            caption: "One polygon against one area of interest in each panel, classified by the same test Warnock's subdivision applies: (a) surrounding, it encloses the area; (b) overlapping or intersecting, partly inside and partly outside; (c) inside or contained; (d) outside or disjoint.",
            draw: warnock_relations::draw,
        },
        Figure {
            file: "hidden-warnock-subdivision.png",
            title: warnock::TITLE,
            section: "Area Subdivision (Warnock): the four relations, the cases, subdivision into four",
            caption: "Warnock's algorithm on a built-in scene of three polygons (B far, T nearer, R nearest) on 16 × 16 pixels: each area is classified against every polygon still in play (surrounding, intersecting, contained, disjoint); an area that one of the notes' cases settles is a leaf, coloured by that case; any other is split into four, down to single pixels, which take the nearest polygon at their centre. The framed level lists each polygon's relation.",
            draw: warnock::builtin,
        },
    ]
}

/// A corpus case that `chiaro figures` draws.
pub struct CaseFigure {
    /// The case's path under `corpus/`.
    pub case: &'static str,
    /// The file name in the output folder.
    pub file: &'static str,
    /// The figure's title on the index page (no two alike).
    pub title: &'static str,
    /// The caption on the index page.
    pub caption: &'static str,
}

/// The corpus cases drawn by `chiaro figures`.
pub const CASES: &[CaseFigure] = &[
    CaseFigure {
        case: "light/model/two-lights-one-behind.ron",
        file: "light-terms-two-lights.png",
        title: "The illumination model term by term: two lights, one behind the surface",
        caption: "The terms of the illumination model at each point of the case: ambient, and the diffuse and specular term of each light; a light behind the surface (N·L ≤ 0) gives neither.",
    },
    CaseFigure {
        case: "hidden/zbuffer/notes-worked-example.ron",
        file: "hidden-zbuffer-notes-example.png",
        title: "The z-buffer: the notes' worked example",
        caption: "The notes' example grids: the depth buffer set to ∞, then after polygon A (3 everywhere), then after B (3 2 1 0 by rows); each cell is coloured by the polygon stored there and framed where the pass replaced it. On row 0 B ties with A and the strict test keeps A.",
    },
    CaseFigure {
        case: "hidden/zbuffer/penetrating-polygons.ron",
        file: "hidden-zbuffer-penetrating.png",
        title: "The z-buffer: two polygons passing through each other",
        caption: "Two polygons that pass through each other: the depth test decides pixel by pixel, so each wins where it is nearer.",
    },
    CaseFigure {
        case: "halftone/patterns/two-by-two-table.ron",
        file: "halftone-patterns-2x2.png",
        title: "2×2 pixel patterns for five intensity levels",
        caption: "The notes' 2×2 pixel patterns for five intensity levels, each under the notes' interval of I, with the flat area it tiles; pixel k of Hearn & Baker's D₂ + 1 turns on at level k, so the patterns are nested. A pixel on is white, off a black printed dot; level 2 tiles as a checkerboard.",
    },
    CaseFigure {
        case: "halftone/patterns/three-by-three-table.ron",
        file: "halftone-patterns-3x3.png",
        title: "3×3 pixel patterns for ten intensity levels",
        caption: "The notes' 3×3 pixel patterns for ten intensity levels (Hearn & Baker's D₃ + 1: the cluster grows from the centre), each under the notes' interval of I, with the flat area it tiles. Level 4 (0.4 ≤ I < 0.5) tiles with a faint 45° stripe, a whole diagonal on beside an empty one, which other four-pixel patterns avoid.",
    },
    CaseFigure {
        case: "hidden/backface/cube-from-outside-shows-three-faces.ron",
        file: "hidden-backface-cube.png",
        title: "Back-face removal on a cube seen from outside",
        caption: "A cube seen from the eye (5, 5, 5): each face with its outward normal N (by the counter-clockwise rule) and the unit vector V from the face towards the eye. N·V = cos θ > 0 for the three faces turned to the viewer, which are kept; the other three have θ > 90° and are greyed out as back faces.",
    },
    CaseFigure {
        case: "hidden/backface/projected-sign-of-c.ron",
        file: "hidden-backface-sign-of-c.png",
        title: "Back faces in projection coordinates: the sign of C",
        caption: "In projection coordinates V = (0, 0, Vz) and N·V = Vz·C: only the sign of C counts. With the viewer at −z, the triangle drawn counter-clockwise on the screen is a front face, the same triangle clockwise a back face, and a polygon seen edge-on (N·V = 0) is removed.",
    },
    CaseFigure {
        case: "hidden/painter/swap.ron",
        file: "hidden-painter-swap.png",
        title: "The painter's algorithm: a swap",
        caption: "Every test (a)–(f) fails for P = B, Q = A, but the reversed test (d) passes: A can go before B, so A moves ahead (a swap, ringed) and is painted first; B, nearer in the middle rows, is painted over it.",
    },
    CaseFigure {
        case: "hidden/painter/interpenetrating-split.ron",
        file: "hidden-painter-interpenetrating.png",
        title: "The painter's algorithm: interpenetrating polygons split",
        caption: "Two polygons that pass through each other have no order: A is split by B's plane into A.1 and A.2 (the splitting line), and the pieces are painted in the order the tests then allow.",
    },
    CaseFigure {
        case: "hidden/painter/cyclic-overlap-needs-a-split.ron",
        file: "hidden-painter-cycle.png",
        title: "The painter's algorithm: a cycle broken by splitting",
        caption: "Four bars overlapping in a cycle (each covers the next): no order of whole polygons is right, so the sort splits them along the planes of others until one exists; the numbers give the final paint order of the pieces.",
    },
    CaseFigure {
        case: "shade/vertex-normal/three-polygons.ron",
        file: "shade-vertex-normal.png",
        title: "The vertex normal as the average of the polygons' normals",
        caption: "The notes' figure of three polygons sharing a vertex: their normals, each made unit (N₁ = (0, 0, −2) becomes (0, 0, −1)), are summed and the sum divided by its length, N_V = ΣNᵢ / |ΣNᵢ|; the notes' first form, dividing by the square root of that length, would not give a unit vector.",
    },
    CaseFigure {
        case: "shade/gouraud/notes-integer-span-fractional-start.ron",
        file: "shade-gouraud-span-notes.png",
        title: "A Gouraud span sampled at integer x, as in the notes",
        caption: "The notes' span: A = (2.3, 0.2), B = (8.3, 0.8), gradient (B_s − A_s)/(B_x − A_x) = 0.1; the notes start at C_x = floor(A_x) + 1 = 3 with C_s = A_s + (1 − frac(A_x))·gradient = 0.27 and add the gradient at each integer x.",
    },
    CaseFigure {
        case: "shade/gouraud/centres-span-fractional-start.ron",
        file: "shade-gouraud-span-centres.png",
        title: "A Gouraud span sampled at pixel centres",
        caption: "The same span sampled as chiaro samples, at pixel centres x + 0.5 with A_x ≤ x + 0.5 < B_x: the first pixel is x = 2 (centre 2.5), C_s = 0.2 + (2.5 − 2.3)·0.1 = 0.22. Both samplings lie on the same line; they differ in where a pixel is.",
    },
    CaseFigure {
        case: "shade/phong/edge-normal-interpolation.ron",
        file: "shade-phong-edge.png",
        title: "Phong shading: a normal interpolated down an edge",
        caption: "Phong's step 2 down one edge: N₁ = (0.6, 0, −0.8) at y = 2 and N₂ = (−0.6, 0, −0.8) at y = 10 are interpolated at the rows' centre lines; the interpolated normal is shorter than 1 between the ends (0.80 at row 5), so it is renormalised before the model is evaluated.",
    },
    CaseFigure {
        case: "motion/geometric/ease-in-out.ron",
        file: "motion-geometric-keyframes.png",
        title: "Geometric motion: keyframes interpolated",
        caption: "An object given by its positions at key times: between the keys the motion interpolates, here easing in and out, so the object starts and stops gently; the dots are its positions at the case's times.",
    },
    CaseFigure {
        case: "motion/kinematic/constant-acceleration.ron",
        file: "motion-kinematic.png",
        title: "Kinematic motion: position, velocity and acceleration",
        caption: "Objects given in closed form by position, velocity and acceleration: the ball's constant acceleration bends its path into a parabola, x = x₀ + v₀t + ½at²; the cart moves at a constant velocity. The dots are their positions at the case's times.",
    },
    CaseFigure {
        case: "motion/physical/projectile-rk4.ron",
        file: "motion-physical-projectile.png",
        title: "Physical motion: a projectile under gravity",
        caption: "An object given by its mass and the forces on it, integrated step by step (the fourth-order Runge–Kutta method): a projectile's path; the dots are its positions at the case's times.",
    },
    CaseFigure {
        case: "motion/procedural/orbit-follow-keep-distance.ron",
        file: "motion-procedural-rules.png",
        title: "Procedural motion: rules relating objects",
        caption: "Objects moved by rules relating each to another: one orbits, one follows, one keeps its distance; each path is what the rule makes of its target's path.",
    },
];

/// The families `draw` can show, for the error message.
pub const DRAWN: &str = "Illuminate, ZBuffer, Halftone, BackFace, Painter, Warnock, VertexNormal, GouraudSpan, \
     PhongEdge, ColourConvert, ColourComplement, ColourMix, ColourName, Motion and the Cie cases";

/// When `case` does not pass its replay: a warning across the top of the figure (so a slide
/// never shows a failing case as if it were right) and the same as text for the terminal.
pub fn warn_if_failing(c: &mut Canvas, case: &Case) -> Option<String> {
    let verdict = case.replay();
    let first = verdict.failures.first()?;
    let more = verdict.failures.len() - 1;
    let text = if more > 0 {
        format!("this case does not pass: {first} (and {more} more)")
    } else {
        format!("this case does not pass: {first}")
    };
    let style = crate::draw::text::fitted(
        &text,
        crate::draw::text::Style::new(18.0, crate::draw::palette::ACCENT).bold(),
        1560.0,
    );
    c.text(&text, 20.0, 22.0, crate::draw::Align::Left, style);
    Some(text)
}

/// A number for a figure: `decimals` places at most, no trailing zeros, a true minus sign.
pub fn num(v: f64, decimals: usize) -> String {
    if v.is_infinite() {
        return if v > 0.0 { "∞".into() } else { "−∞".into() };
    }
    let s = format!("{v:.decimals$}");
    let s = if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.') } else { &s };
    match s {
        "-0" => "0".into(),
        s => s.replace('-', "−"),
    }
}

/// Draws a case's trace, up to and including step `step` if given.
///
/// Errors: the run fails, the trace is empty, `step` is beyond the trace, or the family has
/// no figure.
#[allow(dead_code)] // the figure tests' entry, and `figures --cases`'s (issue 19)
pub fn draw_case(case: &Case, step: Option<usize>) -> Result<Canvas> {
    draw_case_at(case, step, None)
}

/// [`draw_case`] with the level a Warnock figure labels (`--level L`); an error for a case of
/// another family, which has no levels.
pub fn draw_case_at(case: &Case, step: Option<usize>, level: Option<u32>) -> Result<Canvas> {
    if level.is_some() && !matches!(case, Case::Warnock(_)) {
        bail!("--level: only a Warnock figure has levels (this is a {} case)", case.algorithm());
    }
    if step.is_some() && answer_only(case) {
        bail!("--step: the figure of a {} case shows its answer, not its steps", case.algorithm());
    }
    let steps = case.trace().context("the run failed")?;
    draw_trace(case, &steps, step, level)
}

/// Whether the figure of `case` shows its answer (a colour in its solid, a CIE construction,
/// a motion's paths) rather than its trace, so that every step draws the same figure.
pub fn answer_only(case: &Case) -> bool {
    matches!(
        case,
        Case::ColourConvert(_)
            | Case::ColourComplement(_)
            | Case::ColourMix(_)
            | Case::ColourName(_)
            | Case::CieChromaticity(_)
            | Case::CieSpectral(_)
            | Case::CieDominant(_)
            | Case::CieLight(_)
            | Case::CieComplement(_)
            | Case::CieGamut(_)
            | Case::CieMix(_)
            | Case::CieRgbSystem(_)
            | Case::Motion(_)
    )
}

/// [`draw_case_at`] on the case's trace, already run (`chiaro view` draws every step of one).
pub fn draw_trace(case: &Case, steps: &[Step], step: Option<usize>, level: Option<u32>) -> Result<Canvas> {
    let mut c = Canvas::new(WIDTH, HEIGHT);
    // A colour or CIE case: its answer in its model's solid or on the diagram; a motion's paths.
    if let Some(drawn) = colour_case::draw(&mut c, case).or_else(|| cie_case::draw(&mut c, case)) {
        drawn?;
        return Ok(c);
    }
    if let Case::Motion(m) = case {
        motion_case::draw(&mut c, m)?;
        return Ok(c);
    }
    if steps.is_empty() {
        bail!("the {} case's trace is empty: there is nothing to draw", case.algorithm());
    }
    let shown = match step {
        Some(n) if n >= steps.len() => {
            bail!("--step {n}: the trace has {} steps, numbered 0 to {}", steps.len(), steps.len() - 1)
        }
        Some(n) => &steps[..=n],
        None => steps,
    };
    match case {
        Case::Illuminate(ill) => light_terms::draw(&mut c, ill, shown, step)?,
        Case::ZBuffer(z) => zbuffer::draw(&mut c, z, shown, step)?,
        Case::Halftone(h) => halftone::draw(&mut c, h, shown, step)?,
        Case::BackFace(b) => backface::draw(&mut c, b, shown, step)?,
        Case::Painter(p) => painter::draw(&mut c, p, shown, step)?,
        Case::Warnock(w) => {
            let scene = chiaro::scene::Scene::from_spec(&w.scene).context("scene")?;
            frame::title(&mut c, &warnock::title(step), &frame::section(&w.source));
            warnock::draw(&mut c, &scene, shown, level, step.is_some())?
        }
        Case::GouraudSpan(g) => shade::draw_gouraud_span(&mut c, g, shown, step)?,
        Case::PhongEdge(p) => shade::draw_phong_edge(&mut c, p, shown, step)?,
        Case::VertexNormal(v) => shade::draw_vertex_normal(&mut c, v, shown, step)?,
        other => bail!("a {} case has no figure (figures exist for: {DRAWN})", other.algorithm()),
    }
    Ok(c)
}
