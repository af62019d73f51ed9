//! Painting the sorted pieces farthest first, each as its source polygon's pixels within its
//! cuts (step (c) of the notes' basic functions), shaded or not.

use glam::DVec3;

use super::{PaintedPiece, PainterOptions, PainterStats, depth_sort_of, depth_sort_with};
use crate::raster::{DepthPlane, Outline, Shader, walk};
use crate::scene::Scene;
use crate::trace::{NoTrace, Tracer};

/// The painter's picture: the polygon (scene index) painted last at each pixel, row-major from
/// the top row, and the depth of that polygon at the pixel centre (the background's depth,
/// +∞ for `NearIsSmall` and −∞ for `NearIsLarge`, where nothing is painted).
#[derive(Debug, Clone, PartialEq)]
pub struct PainterFrame {
    pub ids: Vec<Option<usize>>,
    pub depth: Vec<f64>,
    pub order: Vec<PaintedPiece>,
    pub stats: PainterStats,
}

/// The painter's algorithm: the depth sort, then each piece scan-converted in order over the
/// ones before it (step (c) of the notes' basic functions).
pub fn painter<T: Tracer>(scene: &Scene, t: &mut T) -> PainterFrame {
    painter_with(scene, &PainterOptions::default(), t)
}

/// [`painter`] with options.
pub fn painter_with<T: Tracer>(scene: &Scene, options: &PainterOptions, t: &mut T) -> PainterFrame {
    let (order, stats) = depth_sort_with(scene, options, t);
    let (pieces, depth, _) = paint_pieces(scene, &order, None::<&mut crate::hidden::zbuffer::OwnColour>, t);
    PainterFrame { ids: sources(&order, &pieces), depth, order, stats }
}

/// Paints `order` (farthest first) over the background, unshaded: at each pixel the index in
/// `order` of the piece painted last there, and that piece's depth at the pixel centre. A
/// prefix of the order gives the picture part-way through (the lecture figure's `--step`).
pub fn paint(scene: &Scene, order: &[PaintedPiece]) -> (Vec<Option<usize>>, Vec<f64>) {
    let (pieces, depth, _) =
        paint_pieces(scene, order, None::<&mut crate::hidden::zbuffer::OwnColour>, &mut NoTrace);
    (pieces, depth)
}

/// The scene polygon of each pixel's piece.
fn sources(order: &[PaintedPiece], pieces: &[Option<usize>]) -> Vec<Option<usize>> {
    pieces.iter().map(|k| k.map(|k| order[k].source)).collect()
}

/// The painter's algorithm with a colour stage (shading, `crate::shade::StageShader`): each
/// painted pixel is shaded from its source polygon — the same span and pixel the z-buffer
/// hands its shader, so where the two show the same polygon they show the same colour. A
/// pixel painted over is shaded again (the painter's overdraw). The colours are row-major
/// from the top row, the background where nothing is painted.
pub fn painter_shaded<S: Shader, T: Tracer>(
    scene: &Scene,
    shader: &mut S,
    t: &mut T,
) -> (PainterFrame, Vec<DVec3>) {
    let all: Vec<usize> = (0..scene.polygons.len()).collect();
    painter_of(scene, &PainterOptions::default(), &all, Some(shader), t)
}

/// The painter's algorithm on the polygons `drawn` ([`depth_sort_of`]), shaded when a shader
/// is given (the colours then as [`painter_shaded`] gives them, else empty).
pub fn painter_of<S: Shader, T: Tracer>(
    scene: &Scene,
    options: &PainterOptions,
    drawn: &[usize],
    shader: Option<&mut S>,
    t: &mut T,
) -> (PainterFrame, Vec<DVec3>) {
    let (order, stats) = depth_sort_of(scene, options, drawn, t);
    let (pieces, depth, colour) = paint_pieces(scene, &order, shader, t);
    (PainterFrame { ids: sources(&order, &pieces), depth, order, stats }, colour)
}

/// Paints `order` farthest first: the piece (its index in `order`) and depth at each pixel,
/// and colours when there is a shader (else the colour vector is empty).
fn paint_pieces<S: Shader, T: Tracer>(
    scene: &Scene,
    order: &[PaintedPiece],
    mut shader: Option<&mut S>,
    t: &mut T,
) -> (Vec<Option<usize>>, Vec<f64>, Vec<DVec3>) {
    let w = scene.viewport.width as usize;
    let background = scene.depth.farthest();
    let mut ids = vec![None; scene.pixel_count()];
    let mut depth = vec![background; scene.pixel_count()];
    let mut colour = if shader.is_some() { vec![scene.background; scene.pixel_count()] } else { Vec::new() };
    let mut outlines: Vec<Option<Outline>> = vec![None; scene.polygons.len()];
    for (k, piece) in order.iter().enumerate() {
        let source = &scene.polygons[piece.source];
        // An edge-on source covers no pixel: nothing to paint.
        let Some(plane) = DepthPlane::from_vertices(&source.vertices) else { continue };
        let outline = outlines[piece.source].get_or_insert_with(|| Outline::new(&source.vertices));
        let shading = shader.as_deref_mut().map(|s| (s, colour.as_mut_slice()));
        // The spans are not traced here: the paint order is the painter's story. The method's
        // rule: the piece's side of every cut.
        walk(scene, piece.source, outline, &plane, false, shading, t, |x, y, z, _| {
            let (xc, yc) = (f64::from(x) + 0.5, f64::from(y) + 0.5);
            piece.cuts.iter().all(|c| c.keeps(xc, yc)).then(|| {
                let i = y as usize * w + x as usize;
                ids[i] = Some(k);
                depth[i] = z;
                i
            })
        });
    }
    (ids, depth, colour)
}
