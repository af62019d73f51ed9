//! The memory a render will need, estimated from the viewport, the method and the outputs
//! asked before any buffer is allocated, against one stated budget ([`BUDGET`]): a render over
//! it is refused (exit 2, naming the viewport) instead of aborting part-way.
//!
//! The estimate counts what grows with the pixels, from the buffers the renderers allocate
//! (their element types' sizes): the frame every method hands back (colour, id and depth per
//! pixel), the painter's and Warnock's own id and depth buffers (and shaded colours) held while
//! that frame is built, the 8-bit image, and a halftone's grey and bilevel images at its scale.
//! The ids and depth JSON are written as they go and cost nothing per pixel. What grows with
//! the polygons is bounded by the scene file's size, not counted here.

use anyhow::{Result, bail};
use chiaro::hidden::zbuffer::Frame;
use glam::DVec3;

use crate::render::Method;

/// The most memory one render may need: 4 GiB.
pub const BUDGET: u64 = 4 << 30;

/// What a render is asked for, as far as its memory goes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Asked {
    /// The hidden-surface method.
    pub method: Method,
    /// Shaded (`--shading`): the painter and Warnock then keep a colour per pixel too.
    pub shaded: bool,
    /// The halftone's scale (2 or 3 for the patterns grown, 1 for the others), if any.
    pub halftone: Option<u64>,
    /// Extra bytes per pixel the caller holds (an animation's GIF frame).
    pub extra: u64,
}

/// The bytes per pixel of the frame every method returns ([`Frame`]: colour, id, depth).
fn frame_bytes() -> u64 {
    #[allow(clippy::type_complexity)] // the frame's three buffers, named to pin their types
    let _: fn(&Frame) -> (&Vec<DVec3>, &Vec<u32>, &Vec<f64>) = |f| (&f.colour, &f.ids, &f.depth);
    (std::mem::size_of::<DVec3>() + std::mem::size_of::<u32>() + std::mem::size_of::<f64>()) as u64
}

/// The estimated bytes a render of `width` × `height` pixels needs.
pub fn render_bytes(width: u32, height: u32, asked: Asked) -> u64 {
    let pixels = u64::from(width) * u64::from(height);
    let own = match asked.method {
        // The painter's and Warnock's ids (`Option<usize>`) and depths, and shaded colours.
        Method::Painter | Method::Warnock => {
            (std::mem::size_of::<Option<usize>>() + std::mem::size_of::<f64>()) as u64
                + if asked.shaded { std::mem::size_of::<DVec3>() as u64 } else { 0 }
        }
        Method::Zbuffer | Method::Auto => 0,
    };
    let image = 3; // 8-bit RGB
    let halftone = match asked.halftone {
        // Luma, grey intensities (f64), then the bilevel image and its 8-bit copy at scale².
        Some(s) => 1 + 8 + 2 * s * s,
        None => 0,
    };
    pixels.saturating_mul(frame_bytes() + own + image + halftone + asked.extra)
}

/// Refuses a render whose estimate is over [`BUDGET`], naming the viewport and the largest
/// square one that fits.
pub fn check(width: u32, height: u32, asked: Asked) -> Result<()> {
    let need = render_bytes(width, height, asked);
    if need <= BUDGET {
        return Ok(());
    }
    let per_pixel = render_bytes(1, 1, asked).max(1);
    let side = ((BUDGET / per_pixel) as f64).sqrt().floor() as u64;
    bail!(
        "viewport: {width}×{height} would need about {:.1} GiB by this method with these outputs, \
         over the budget of {} GiB; the largest square viewport within it is {side}×{side}",
        need as f64 / f64::from(1u32 << 30),
        BUDGET >> 30
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn asked(method: Method) -> Asked {
        Asked { method, shaded: false, halftone: None, extra: 0 }
    }

    #[test]
    fn the_estimate_counts_each_buffer() {
        // The frame (24 + 4 + 8) and the RGB image.
        assert_eq!(render_bytes(10, 10, asked(Method::Zbuffer)), 100 * 39);
        // The painter's own ids (16) and depths (8), and shaded colours (24).
        assert_eq!(render_bytes(10, 10, asked(Method::Painter)), 100 * 63);
        assert_eq!(render_bytes(10, 10, Asked { shaded: true, ..asked(Method::Warnock) }), 100 * 87);
        // A 3×3 halftone: luma, grey f64, and two bilevel copies of 9 pixels each.
        assert_eq!(render_bytes(1, 1, Asked { halftone: Some(3), ..asked(Method::Auto) }), 39 + 27);
    }

    #[test]
    fn the_largest_viewport_is_refused_and_the_message_says_what_fits() {
        let e = check(16384, 16384, asked(Method::Zbuffer)).unwrap_err().to_string();
        assert!(e.starts_with("viewport: 16384×16384 would need about 9.8 GiB"), "{e}");
        assert!(e.contains("the largest square viewport within it is 10494×10494"), "{e}");
        check(10494, 10494, asked(Method::Zbuffer)).unwrap();
        check(10495, 10495, asked(Method::Zbuffer)).unwrap_err();
        check(8192, 8192, asked(Method::Painter)).unwrap();
        // Far beyond any viewport, no overflow.
        check(u32::MAX, u32::MAX, Asked { halftone: Some(3), ..asked(Method::Painter) }).unwrap_err();
    }
}
