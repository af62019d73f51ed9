//! The one frame every hidden-surface method writes: the visible polygon of each pixel, its
//! depth and colour when the method keeps them, the polygons drawn, and the method's own
//! report. The z-buffer, the painter's algorithm, Warnock's subdivision and auto's painting
//! all answer a [`Frame`], so the pipeline ([`crate::render()`]) reads one shape whatever ran.

use glam::DVec3;

use crate::scene::Scene;

/// The id stored for a background pixel.
pub const BACKGROUND: u32 = u32::MAX;

/// What happened to the scene's polygons before hidden-surface removal
/// (the pipeline's drawn polygons): counted alike by every method.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct PolygonCounts {
    /// Polygons in the scene.
    pub polygons: u64,
    /// Polygons removed as back faces.
    pub culled: u64,
    /// Polygons seen edge-on (no area on the screen), not drawn.
    pub edge_on: u64,
}

/// A hidden-surface method's picture, row-major from the top row, with the method's own
/// report `R` (the z-buffer's comparisons, the painter's sort, Warnock's areas). The colour is
/// f64 RGB ([`DVec3`]) unless asked for otherwise: the z-buffer's fast path also writes
/// [`Rgba8`], an 8-bit image as a display or PNG holds it.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame<C = DVec3, R = ()> {
    /// The width in pixels.
    pub width: u32,
    /// The height in pixels.
    pub height: u32,
    /// The index of the visible polygon at each pixel, [`BACKGROUND`] where there is none.
    pub ids: Vec<u32>,
    /// The visible polygon's depth at each pixel centre (the farthest, ±∞, where no polygon
    /// covers the pixel); empty when the method keeps no depth (auto's painting).
    pub depth: Vec<f64>,
    /// The colour of each pixel; empty when the method was asked for none (the painter's and
    /// Warnock's algorithms unshaded).
    pub colour: Vec<C>,
    /// The polygons drawn, culled and edge-on.
    pub counts: PolygonCounts,
    /// What the method itself did.
    pub report: R,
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
/// polygon; BENCHMARKS.md, Z-buffer, has what it saved).
#[inline]
fn channel8(v: f64) -> u8 {
    let x = v * 255.0;
    let t = x as u8;
    t.saturating_add(u8::from(x - f64::from(t) >= 0.5))
}

impl<C: Copy, R> Frame<C, R> {
    /// The bytes a frame holds per pixel with all three buffers: a colour, an id and a depth
    /// (what [`Frame::new`] allocates).
    pub(crate) const BYTES_PER_PIXEL: u64 =
        (std::mem::size_of::<C>() + std::mem::size_of::<u32>() + std::mem::size_of::<f64>()) as u64;

    /// The visible polygon at pixel (x, y), if any.
    pub fn id_at(&self, x: u32, y: u32) -> Option<usize> {
        let id = self.ids[y as usize * self.width as usize + x as usize];
        (id != BACKGROUND).then_some(id as usize)
    }

    /// The visible polygon (scene index) of each pixel, row-major, `None` for background.
    pub fn visible_polygons(&self) -> impl Iterator<Item = Option<usize>> + '_ {
        self.ids.iter().map(|&i| (i != BACKGROUND).then_some(i as usize))
    }

    /// The id buffer as the scene's id strings, row-major, `None` for background.
    pub fn id_names<'s>(&self, scene: &'s Scene) -> Vec<Option<&'s str>> {
        self.ids.iter().map(|&i| (i != BACKGROUND).then(|| scene.polygons[i as usize].id.as_str())).collect()
    }

    /// The same buffers and counts with the report `f` makes of this one.
    pub(crate) fn map_report<Q>(self, f: impl FnOnce(R) -> Q) -> Frame<C, Q> {
        let Frame { width, height, ids, depth, colour, counts, report } = self;
        Frame { width, height, ids, depth, colour, counts, report: f(report) }
    }
}

impl<C: Copy, R: Default> Frame<C, R> {
    /// The background frame: colour `background`, no ids, depth `depth` everywhere.
    pub fn new(width: u32, height: u32, background: C, depth: f64) -> Frame<C, R> {
        Frame::blank(width, height, Some(depth), Some(background))
    }

    /// The frame before any polygon: no ids, and the depth and colour buffers only where a
    /// value to fill them with is given (a method that keeps none allocates none).
    pub(crate) fn blank(width: u32, height: u32, depth: Option<f64>, colour: Option<C>) -> Frame<C, R> {
        let n = width as usize * height as usize;
        Frame {
            width,
            height,
            colour: colour.map_or_else(Vec::new, |c| vec![c; n]),
            ids: vec![BACKGROUND; n],
            depth: depth.map_or_else(Vec::new, |z| vec![z; n]),
            counts: PolygonCounts::default(),
            report: R::default(),
        }
    }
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
