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
//!    z(x + 1) = z(x) − A/C ([`DepthPlane::incremental`], the same to rounding, tested); the
//!    renderer evaluates the plane at each centre ([`DepthPlane::at_pixel`]), as every other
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
use crate::raster::{DepthPlane, Outline, walk};
pub use crate::raster::{Fragment, OwnColour, Shader};
use crate::scene::{DepthConvention, Scene};
use crate::trace::{DepthVerdict, Step, Tracer, ZStep};

/// The id stored for a background pixel.
pub const BACKGROUND: u32 = u32::MAX;

/// The options of a render.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Options {
    /// Remove back faces (N·V <= 0, [`backface`]) before scan conversion.
    pub cull_back_faces: bool,
}

/// What a render did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Stats {
    /// Polygons in the scene.
    pub polygons: u64,
    /// Polygons removed as back faces.
    pub culled: u64,
    /// Polygons seen edge-on (no area on the screen).
    pub edge_on: u64,
    /// Depth comparisons made (covered pixels over all polygons).
    pub depth_tests: u64,
    /// Comparisons that replaced the stored pixel.
    pub pixels_written: u64,
}

/// The outputs of a z-buffer render: the colour image, the polygon-id buffer and the depth
/// buffer, row-major from the top row. The colour is f64 RGB ([`DVec3`]) unless asked for
/// otherwise: the fast path also writes [`Rgba8`], an 8-bit image as a display or PNG holds it.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame<C = DVec3> {
    /// The width in pixels.
    pub width: u32,
    /// The height in pixels.
    pub height: u32,
    /// The colour of each pixel.
    pub colour: Vec<C>,
    /// The index of the visible polygon at each pixel, [`BACKGROUND`] where there is none.
    pub ids: Vec<u32>,
    /// The stored depth (the initial ±∞ where no polygon covers the pixel).
    pub depth: Vec<f64>,
    /// Counts.
    pub stats: Stats,
}

/// An 8-bit colour, red, green, blue and alpha (always 255), as [`rgba8`] stores it.
pub type Rgba8 = [u8; 4];

/// The 8-bit colour of `c`: each channel round(255 · clamp(c, 0, 1)), halves away from zero
/// (NaN, which no validated scene has, gives 0); alpha 255. What the PNG writer stores.
#[inline]
pub fn rgba8(c: DVec3) -> Rgba8 {
    [channel8(c.x), channel8(c.y), channel8(c.z), 255]
}

/// round(255 · clamp(v, 0, 1)), halves up, NaN to 0: x = 255 · v truncated by `as`, which
/// saturates (below 0 and NaN to 0, above 255 to 255), plus one, up to 255, when x is a half or
/// more above that. For v in [0, 1] x is 255 · clamp(v, 0, 1) itself; outside, the saturation
/// is the clamp. `raster::outline::round_half_away`'s answer without the clamp's NaN handling
/// and the negative case (the fast path's preparation converts a palette entry for every
/// polygon: its instructions for the 100 000 small triangles 53.0 M → 50.6 M).
#[inline]
fn channel8(v: f64) -> u8 {
    let x = v * 255.0;
    let t = x as u8;
    t.saturating_add(u8::from(x - f64::from(t) >= 0.5))
}

impl<C: Copy> Frame<C> {
    /// The bytes a frame holds per pixel: a colour, an id and a depth (the three buffers
    /// [`Frame::new`] allocates).
    pub const BYTES_PER_PIXEL: u64 =
        (std::mem::size_of::<C>() + std::mem::size_of::<u32>() + std::mem::size_of::<f64>()) as u64;

    /// The background frame: colour `background`, no ids, depth `depth` everywhere.
    pub fn new(width: u32, height: u32, background: C, depth: f64) -> Frame<C> {
        let n = width as usize * height as usize;
        Frame {
            width,
            height,
            colour: vec![background; n],
            ids: vec![BACKGROUND; n],
            depth: vec![depth; n],
            stats: Stats::default(),
        }
    }

    /// The visible polygon at pixel (x, y), if any.
    pub fn id_at(&self, x: u32, y: u32) -> Option<usize> {
        let id = self.ids[y as usize * self.width as usize + x as usize];
        (id != BACKGROUND).then_some(id as usize)
    }

    /// The id buffer as the scene's id strings, row-major, `None` for background.
    pub fn id_names<'s>(&self, scene: &'s Scene) -> Vec<Option<&'s str>> {
        self.ids.iter().map(|&i| (i != BACKGROUND).then(|| scene.polygons[i as usize].id.as_str())).collect()
    }
}

/// The depth the buffer starts at: the farthest possible.
pub fn initial_depth(convention: DepthConvention) -> f64 {
    convention.farthest()
}

/// The strict depth test: the verdict on a new depth `z` against the `stored` one.
#[inline]
pub fn depth_test(convention: DepthConvention, z: f64, stored: f64) -> DepthVerdict {
    if convention.nearer(z, stored) {
        DepthVerdict::Replaced
    } else if z == stored {
        DepthVerdict::Tie
    } else {
        DepthVerdict::Behind
    }
}

/// Renders the scene with the depth buffer (the reference path: traced, f64 throughout).
pub fn render<S: Shader, T: Tracer>(scene: &Scene, options: &Options, shader: &mut S, t: &mut T) -> Frame {
    let (width, height) = (scene.viewport.width, scene.viewport.height);
    let convention = scene.depth;

    // Step 1: the frame buffer to the background, the z-buffer to the farthest depth.
    let init = initial_depth(convention);
    t.emit(|| Step::Z(ZStep::Init { width, height, depth: init, background: scene.background.to_array() }));
    let mut frame = Frame::new(width, height, scene.background, init);
    frame.stats.polygons = scene.polygons.len() as u64;

    for (index, polygon) in scene.polygons.iter().enumerate() {
        // Step 2: each polygon in turn (back faces first removed when asked).
        t.emit(|| Step::Z(ZStep::Polygon { polygon: index, id: polygon.id.clone() }));
        if options.cull_back_faces && backface::facing(scene, index, t) == crate::trace::Facing::Back {
            t.emit(|| Step::Z(ZStep::Culled { polygon: index }));
            frame.stats.culled += 1;
            continue;
        }
        let Some(plane) = DepthPlane::from_vertices(&polygon.vertices) else {
            t.emit(|| Step::Z(ZStep::EdgeOn { polygon: index }));
            frame.stats.edge_on += 1;
            continue;
        };
        let outline = Outline::new(&polygon.vertices);
        let Frame { colour, ids, depth, stats, .. } = &mut frame;
        walk(scene, index, &outline, &plane, true, Some((shader, colour)), t, |x, y, z, t| {
            // The depth at each pixel centre, from the plane (as every method decides it; the
            // notes' z(x + 1) = z(x) − A/C gives the same to rounding, `DepthPlane::incremental`).
            let at = y as usize * width as usize + x as usize;
            let stored = depth[at];
            // Steps 3–4: replace only when strictly nearer.
            let verdict = depth_test(convention, z, stored);
            t.emit(|| Step::Z(ZStep::DepthTest { x, y, polygon: index, z, stored, verdict }));
            stats.depth_tests += 1;
            (verdict == DepthVerdict::Replaced).then(|| {
                stats.pixels_written += 1;
                depth[at] = z;
                ids[at] = index as u32;
                at
            })
        });
    }
    frame
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::outline::round_half_away;

    #[test]
    fn rgba8_rounds_half_away_and_clamps() {
        // 0.5 · 255 = 127.5 rounds up to 128; 0.2 · 255 = 51 exactly; out of range clamps.
        assert_eq!(rgba8(DVec3::new(0.0, 0.5, 1.0)), [0, 128, 255, 255]);
        assert_eq!(rgba8(DVec3::new(-1.0, 2.0, 0.2)), [0, 255, 51, 255]);
        // Just under a half step: 0.498/255 · 255 = 0.498 rounds down.
        assert_eq!(rgba8(DVec3::splat(0.498 / 255.0)), [0, 0, 0, 255]);
        assert_eq!(rgba8(DVec3::new(f64::NAN, -0.0, 254.5 / 255.0)), [0, 0, 255, 255]);
    }

    #[test]
    fn a_channel_is_the_general_rounding_of_its_clamped_value() {
        // Every half step, a sweep a little beyond the unit interval, the extremes, and the
        // values next to each.
        let halves = (0..=510).map(|k| f64::from(k) / 510.0);
        let sweep = (-1000..=101_000).map(|k| f64::from(k) / 100_000.0);
        let extremes = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, f64::MAX, -f64::MAX, -0.0, 2.0, -1.0];
        for v in halves.chain(sweep).chain(extremes).flat_map(|v| [v, v.next_down(), v.next_up()]) {
            let general = round_half_away(v.clamp(0.0, 1.0) * 255.0) as u8;
            assert_eq!(channel8(v), general, "{v:e}");
        }
    }
}
