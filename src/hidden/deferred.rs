//! The colour stage after visibility: each visible pixel shaded from its polygon, once the
//! method has decided which polygon every pixel shows. For Warnock's area subdivision, which
//! fills areas (a whole quadrant at a time, in no span order), not spans.
//!
//! The pixels are visited polygon by polygon along the polygon's own raster spans
//! (the one walk, [`crate::raster::walk`]), left to right, and each pixel the id buffer gives to
//! that polygon gets the shader's colour for that span and pixel — the same span and pixel the
//! z-buffer hands its shader, so where the two show the same polygon they show the same
//! colour. Coverage is `raster::Outline`'s for every method, so each visible pixel lies on
//! one of its polygon's spans.
//!
//! Rejected: shading inside Warnock's decisions (a surrounding polygon fills a rectangle,
//! which is not a span of the polygon; the shading walk is per span).

use glam::DVec3;

use crate::hidden::drawn::Drawn;
use crate::hidden::frame::BACKGROUND;
use crate::raster::{Shader, walk};
use crate::scene::Scene;
use crate::trace::Tracer;

/// The colour of every pixel (row-major from the top row) for the id buffer `ids` (the
/// visible polygon's index, [`BACKGROUND`] for the background, which keeps the scene's
/// background colour) of the polygons `drawn`, each fragment's depth the polygon's plane at
/// the pixel centre (the depth every method stores). Each polygon that shows at least one pixel
/// is begun once; pixels are shaded once each.
pub(crate) fn shade_visible<S: Shader, T: Tracer>(
    scene: &Scene,
    drawn: &Drawn<'_>,
    ids: &[u32],
    shader: &mut S,
    t: &mut T,
) -> Vec<DVec3> {
    let w = scene.viewport.width;
    let mut colour = vec![scene.background; ids.len()];
    let mut shows = vec![false; scene.polygons.len()];
    for &i in ids.iter().filter(|&&i| i != BACKGROUND) {
        shows[i as usize] = true;
    }
    for polygon in drawn.polygons().iter().filter(|p| shows[p.index]) {
        let index = polygon.index;
        // The method's rule: the pixels the id buffer gives this polygon. (Their depth is the
        // plane's at the centre, as Warnock stored it.)
        let (outline, plane) = (polygon.outline(), &polygon.depth);
        walk(scene, index, outline, plane, false, Some((&mut *shader, &mut colour)), t, |x, y, _, _| {
            let at = y as usize * w as usize + x as usize;
            (ids[at] == index as u32).then_some(at)
        });
    }
    colour
}
