//! Painting the sorted pieces farthest first, each as its source polygon's pixels within its
//! cuts (step (c) of the notes' basic functions), shaded or not.

use glam::DVec3;

use super::cut::keeps_pixel;
use super::{PaintedPiece, PainterOptions, PainterStats, depth_sort_of};
use crate::hidden::drawn::Drawn;
use crate::hidden::frame::{BACKGROUND, Frame};
use crate::raster::{OwnColour, Shader, walk};
use crate::scene::Scene;
use crate::trace::{NoTrace, Tracer};

/// The painter's report in its [`Frame`]: the pieces in paint order and the sort's counts.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PainterReport {
    /// The pieces, farthest first, as they were painted.
    pub order: Vec<PaintedPiece>,
    /// What the sort did.
    pub stats: PainterStats,
}

/// The painter's algorithm: the depth sort, then each piece scan-converted in order over the
/// ones before it (step (c) of the notes' basic functions). The frame's ids are the polygon
/// (scene index) painted last at each pixel, its depth that polygon's at the pixel centre (the
/// background's depth, +∞ for `NearIsSmall` and −∞ for `NearIsLarge`, where nothing is
/// painted); it holds no colour.
pub fn painter<T: Tracer>(scene: &Scene, t: &mut T) -> Frame<DVec3, PainterReport> {
    painter_with(scene, &PainterOptions::default(), t)
}

/// [`painter`] with options.
pub fn painter_with<T: Tracer>(
    scene: &Scene,
    options: &PainterOptions,
    t: &mut T,
) -> Frame<DVec3, PainterReport> {
    painter_of(scene, options, &Drawn::new(scene, false, &mut NoTrace), None::<&mut OwnColour>, t)
}

/// Paints `order` (farthest first) over the background, unshaded: at each pixel the index in
/// `order` of the piece painted last there, and that piece's depth at the pixel centre. A
/// prefix of the order gives the picture part-way through (a lecture figure drawn at a step
/// of the trace).
pub fn paint(scene: &Scene, order: &[PaintedPiece]) -> (Vec<Option<usize>>, Vec<f64>) {
    let drawn = Drawn::new(scene, false, &mut NoTrace);
    let frame = paint_pieces(scene, &drawn, order, None::<&mut OwnColour>, &mut NoTrace);
    let pieces = frame.ids.iter().map(|&k| (k != BACKGROUND).then_some(k as usize)).collect();
    (pieces, frame.depth)
}

/// The painter's algorithm on the polygons `drawn` ([`depth_sort_of`]), shaded when a shader
/// is given (shading, `crate::shade::StageShader`), else with no colour. Each painted pixel is
/// shaded from its source polygon — the same span and pixel the z-buffer hands its shader, so
/// where the two show the same polygon they show the same colour; a pixel painted over is
/// shaded again (the painter's overdraw), and the colours are the background where nothing is
/// painted. The frame's counts are left to the caller, who chose `drawn`.
pub(crate) fn painter_of<S: Shader, T: Tracer>(
    scene: &Scene,
    options: &PainterOptions,
    drawn: &Drawn<'_>,
    shader: Option<&mut S>,
    t: &mut T,
) -> Frame<DVec3, PainterReport> {
    let (order, stats) = depth_sort_of(scene, options, drawn, t);
    let mut frame = paint_pieces(scene, drawn, &order, shader, t);
    // Each pixel's piece to the scene polygon it was cut from.
    for k in frame.ids.iter_mut().filter(|k| **k != BACKGROUND) {
        *k = order[*k as usize].source as u32;
    }
    frame.map_report(|()| PainterReport { order, stats })
}

/// Paints `order` farthest first, each piece as its source's pixels in `drawn`: the piece (its
/// index in `order`) and depth at each pixel, and colours when there is a shader (else the
/// frame holds none).
fn paint_pieces<S: Shader, T: Tracer>(
    scene: &Scene,
    drawn: &Drawn<'_>,
    order: &[PaintedPiece],
    mut shader: Option<&mut S>,
    t: &mut T,
) -> Frame {
    let w = scene.viewport.width as usize;
    let (far, background) = (scene.depth.farthest(), shader.is_some().then_some(scene.background));
    let mut frame: Frame = Frame::blank(scene.viewport.width, scene.viewport.height, Some(far), background);
    let Frame { ids, depth, colour, .. } = &mut frame;
    for (k, piece) in order.iter().enumerate() {
        // A source not drawn (edge-on) covers no pixel: nothing to paint.
        let Some(source) = drawn.get(piece.source) else { continue };
        let shading = shader.as_deref_mut().map(|s| (s, colour.as_mut_slice()));
        // The spans are not traced here: the paint order is the painter's story. The method's
        // rule: the piece's side of every cut.
        walk(scene, piece.source, source.outline(), &source.depth, false, shading, t, |x, y, z, _| {
            keeps_pixel(&piece.cuts, x, y).then(|| {
                let i = y as usize * w + x as usize;
                ids[i] = k as u32;
                depth[i] = z;
                i
            })
        });
    }
    frame
}
