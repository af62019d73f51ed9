//! The depth buffer (z-buffer) (notes, Depth Buffer (Z-Buffer), both versions; Catmull 1974;
//! Hearn & Baker, *Computer Graphics*, §13-3).
//!
//! The algorithm, as the notes list it, and the trace step of each part:
//! 1. Initialise the frame buffer to the background and the z-buffer to the farthest depth:
//!    +∞ with `NearIsSmall` (the notes' second version, "d(i, j) = ∞ (max depth)") or −∞ with
//!    `NearIsLarge` (the first version, "set the z-buffer to the minimum z-value")
//!    — `Z(Init)`.
//! 2. For each polygon, in scene order (`Z(Polygon)`; removed back faces `Z(Culled)`, edge-on
//!    polygons `Z(EdgeOn)`), scan-convert it (`Raster(Span)`, see [`crate::raster`]) and
//!    calculate the depth at each pixel centre of each span. The notes step it along the span,
//!    z(x + 1) = z(x) − A/C ([`DepthPlane::incremental`](crate::raster::DepthPlane::incremental), the same to rounding, tested); the
//!    renderer evaluates the plane at each centre ([`DepthPlane::at_pixel`](crate::raster::DepthPlane::at_pixel)), as every other
//!    method and the fast path do, so no two methods decide a depth differently.
//! 3. Compare it with the stored depth: **strictly** nearer (z < stored with `NearIsSmall`,
//!    z > stored with `NearIsLarge`) replaces the stored depth, the polygon id and the colour;
//!    otherwise "no action is taken" — `Z(DepthTest)` with verdict `Replaced`, `Behind` or
//!    `Tie`.
//!
//! **Tie rule** (shared by every method, see [`crate::hidden`]): at equal depth the polygon
//! listed first in the scene wins; it is drawn first and the strict test keeps it.
//!
//! **Colour stage.** The colour of a replaced pixel comes from a [`Shader`], given the
//! [`Fragment`] (polygon, pixel, depth, and the span with its edge crossings for
//! interpolation). Without lights it is [`OwnColour`], the polygon's own colour; shading
//! (flat, Gouraud, Phong) implements the same trait.
//!
//! This is the reference path: traced, f64 throughout. The fast path ([`fast`]) renders the
//! same id buffer and depths untraced, triangles by integer edge walking. Limits: one sample per pixel (no anti-aliasing), no
//! transparency — the notes' own disadvantages of the method.
//!
//! Rejected: deferring the colour to a pass after all depth tests (shade only the visible
//! fragment). It is faster with expensive shading, but the notes write the colour with the
//! depth at each replacement, and a trace that shows a colour per replacement reads like them.

pub mod fast;

use glam::DVec3;

use crate::hidden::backface;
use crate::hidden::drawn::{Drawn, Fate};
pub use crate::hidden::frame::{BACKGROUND, Frame, Rgba8, rgba8};
use crate::raster::walk;
pub use crate::raster::{Fragment, OwnColour, Shader};
use crate::scene::{DepthConvention, Scene};
use crate::trace::{DepthVerdict, NoTrace, Step, Tracer, ZStep};

/// The options of a render.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Options {
    /// Remove back faces (N·V <= 0, [`backface`]) before scan conversion.
    pub cull_back_faces: bool,
}

/// What the depth buffer did: its report in the [`Frame`] (the polygons culled and edge-on
/// are the frame's counts, as every method's).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Stats {
    /// Depth comparisons made (covered pixels over all polygons).
    pub depth_tests: u64,
    /// Comparisons that replaced the stored pixel.
    pub replacements: u64,
}

/// The z-buffer's frame: colour, ids and depth, and its [`Stats`].
pub type ZFrame<C = DVec3> = Frame<C, Stats>;

/// The depth the buffer starts at: the farthest possible.
pub fn initial_depth(convention: DepthConvention) -> f64 {
    convention.farthest()
}

/// The strict depth test: the verdict on a new depth `z` against the `stored` one.
#[inline]
pub(crate) fn depth_test(convention: DepthConvention, z: f64, stored: f64) -> DepthVerdict {
    if convention.nearer(z, stored) {
        DepthVerdict::Replaced
    } else if z == stored {
        DepthVerdict::Tie
    } else {
        DepthVerdict::Behind
    }
}

/// Renders the scene with the depth buffer (the reference path: traced, f64 throughout).
pub fn render<S: Shader, T: Tracer>(scene: &Scene, options: &Options, shader: &mut S, t: &mut T) -> ZFrame {
    render_of(scene, &Drawn::new(scene, options.cull_back_faces, &mut NoTrace), shader, t)
}

/// [`render`] of the polygons `drawn` prepared (culled as it says), each traced in its turn as
/// the notes take it: `Z(Polygon)`, its back-face test when culling, then `Z(Culled)`,
/// `Z(EdgeOn)` or its spans and depth tests.
pub(crate) fn render_of<S: Shader, T: Tracer>(
    scene: &Scene,
    drawn: &Drawn<'_>,
    shader: &mut S,
    t: &mut T,
) -> ZFrame {
    let (width, height) = (scene.viewport.width, scene.viewport.height);
    let convention = scene.depth;

    // Step 1: the frame buffer to the background, the z-buffer to the farthest depth.
    let init = initial_depth(convention);
    t.emit(|| Step::Z(ZStep::Init { width, height, depth: init, background: scene.background.to_array() }));
    let mut frame = ZFrame::new(width, height, scene.background, init);
    frame.counts = drawn.counts();

    for (index, polygon) in scene.polygons.iter().enumerate() {
        // Step 2: each polygon in turn (back faces first removed when asked).
        t.emit(|| Step::Z(ZStep::Polygon { polygon: index, id: polygon.id.clone() }));
        if drawn.culls_back_faces() && t.enabled() {
            // The drawn set decided it untraced; its test is traced here, in the polygon's turn.
            backface::facing(scene, index, t);
        }
        let prepared = match drawn.fate(index) {
            Fate::Drawn(prepared) => prepared,
            Fate::Culled => {
                t.emit(|| Step::Z(ZStep::Culled { polygon: index }));
                continue;
            }
            Fate::EdgeOn => {
                t.emit(|| Step::Z(ZStep::EdgeOn { polygon: index }));
                continue;
            }
        };
        let Frame { colour, ids, depth, report: stats, .. } = &mut frame;
        let (outline, plane) = (prepared.outline(), &prepared.depth);
        walk(scene, index, outline, plane, true, Some((shader, colour)), t, |x, y, z, t| {
            // The depth at each pixel centre, from the plane (as every method decides it; the
            // notes' z(x + 1) = z(x) − A/C gives the same to rounding, `DepthPlane::incremental`).
            let at = y as usize * width as usize + x as usize;
            let stored = depth[at];
            // Steps 3–4: replace only when strictly nearer.
            let verdict = depth_test(convention, z, stored);
            t.emit(|| Step::Z(ZStep::DepthTest { x, y, polygon: index, z, stored, verdict }));
            stats.depth_tests += 1;
            (verdict == DepthVerdict::Replaced).then(|| {
                stats.replacements += 1;
                depth[at] = z;
                ids[at] = index as u32;
                at
            })
        });
    }
    frame
}
