use serde::{Deserialize, Serialize};

/// The verdict of one depth comparison.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum DepthVerdict {
    /// The new point is nearer: the frame buffer and the z-buffer are updated.
    Replaced,
    /// The new point is not nearer: "no action is taken".
    Behind,
    /// Equal depth: the strict test keeps what is stored (the polygon drawn first wins).
    Tie,
}

/// The depth buffer (notes, Depth Buffer (Z-Buffer)).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum ZStep {
    /// Step 1: every pixel's depth set to `depth` (+∞ for NearIsSmall, −∞ for NearIsLarge)
    /// and its colour to the background.
    Init {
        /// The viewport's width, pixels.
        width: u32,
        /// Its height, pixels.
        height: u32,
        /// The depth every pixel starts with: the farthest value, +∞ or −∞.
        depth: f64,
        /// The colour every pixel starts with, RGB 0..1.
        background: [f64; 3],
    },
    /// Step 2 begins for the polygon `polygon` (its index in the scene) named `id`.
    Polygon {
        /// The polygon's index in the scene, from 0.
        polygon: usize,
        /// Its id, as the scene names it.
        id: String,
    },
    /// The polygon was removed by back-face culling before scan conversion.
    Culled {
        /// The polygon's index in the scene, from 0.
        polygon: usize,
    },
    /// The polygon is edge-on to the screen (C = 0): seen as a line, it covers no area.
    EdgeOn {
        /// The polygon's index in the scene, from 0.
        polygon: usize,
    },
    /// Steps 3–4: the depth z of `polygon` at pixel (x, y) compared with the stored one.
    DepthTest {
        /// The pixel's column, from the left.
        x: u32,
        /// Its row, from the top.
        y: u32,
        /// The polygon's index in the scene, from 0.
        polygon: usize,
        /// The polygon's depth at the pixel's centre (x + 0.5, y + 0.5), from its plane.
        z: f64,
        /// The depth already stored at this pixel (the farthest value if nothing is drawn there).
        stored: f64,
        /// Replaced (nearer: the pixel takes the polygon), Behind, or Tie (the stored one stays).
        verdict: DepthVerdict,
    },
}
