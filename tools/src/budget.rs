//! The memory a render will need, estimated from the viewport, the method and the outputs
//! asked before any buffer is allocated, against one stated budget ([`BUDGET`]): a render over
//! it is refused (exit 2, naming the viewport) instead of aborting part-way.
//!
//! The estimate counts what grows with the pixels: what the render allocates for the request
//! (the library answers it, [`render::bytes_per_pixel`], from the buffers of the path the
//! request takes: 16 bytes a pixel for the z-buffer's 8-bit fast path, or the method's frame
//! and what the answer makes from it for the others), then what the command holds beside it: the
//! PNG's 8-bit RGB copy, or a halftone's grey and bilevel images at its scale, and the
//! caller's extra (an animation's GIF frame). With `render --trace` or `--view` a second
//! render, traced, runs while the first answer is held: its request's bytes count too. The ids and depth JSON are written as they go
//! and cost nothing per pixel. What grows with the polygons is bounded by the scene file's
//! size, not counted here.

use anyhow::{Result, bail};
use chiaro::render::{self, MethodKind, Outputs, Path};

use crate::render::{Method, TRACED_OUTPUTS};

/// The most memory one render may need: 4 GiB.
pub const BUDGET: u64 = 4 << 30;

/// What a render is asked for, as far as its memory goes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Asked {
    /// The hidden-surface method.
    pub method: Method,
    /// Shaded (`--shading`): no fast path, and the painter and Warnock keep a colour per pixel.
    pub shaded: bool,
    /// The buffers asked of the render.
    pub outputs: Outputs,
    /// Traced (the reference paths).
    pub traced: bool,
    /// The halftone's scale (2 or 3 for the patterns grown, 1 for the others), if any.
    pub halftone: Option<u64>,
    /// Extra bytes per pixel the caller holds (an animation's GIF frame).
    pub extra: u64,
    /// A second render, traced, for its trace or page ([`TRACED_OUTPUTS`]), runs while the
    /// first one's answer is held (`render --trace`, `--view`).
    pub retraced: bool,
}

/// The estimated bytes a render of `width` × `height` pixels needs.
pub fn render_bytes(width: u32, height: u32, asked: Asked) -> u64 {
    let pixels = u64::from(width) * u64::from(height);
    let kind = match asked.method {
        Method::Zbuffer => MethodKind::ZBuffer,
        Method::Painter => MethodKind::Painter,
        Method::Warnock => MethodKind::Warnock,
        Method::Auto => MethodKind::Auto,
    };
    let rendered = render::bytes_per_pixel(kind, asked.shaded, asked.outputs, Path::Fastest, asked.traced);
    let retraced = if asked.retraced {
        render::bytes_per_pixel(kind, asked.shaded, TRACED_OUTPUTS, Path::Fastest, true)
    } else {
        0
    };
    let held = match asked.halftone {
        // Luma, grey intensities (f64), then the bilevel image and its 8-bit copy at scale².
        Some(s) => 1 + 8 + 2 * s * s,
        // The PNG's 8-bit RGB.
        None => 3,
    };
    pixels.saturating_mul(rendered + retraced + held + asked.extra)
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

    /// `chiaro render -o a.png` by `method`: the 8-bit image alone.
    fn asked(method: Method) -> Asked {
        let outputs = Outputs { image: true, ..Outputs::default() };
        Asked { method, shaded: false, outputs, traced: false, halftone: None, extra: 0, retraced: false }
    }

    #[test]
    fn the_estimate_counts_each_buffer() {
        // The fast path's 8-bit frame (4 + 4 + 8) and the PNG's RGB (3).
        assert_eq!(render_bytes(10, 10, asked(Method::Zbuffer)), 100 * 19);
        // Traced: the f64 frame (24 + 4 + 8), its 8-bit image (4) and the RGB.
        assert_eq!(render_bytes(10, 10, Asked { traced: true, ..asked(Method::Zbuffer) }), 100 * 43);
        // The painter's frame: ids (4) and depths (8), the image made from the ids (4), then the
        // RGB; Warnock shaded: its colours (24) too.
        assert_eq!(render_bytes(10, 10, asked(Method::Painter)), 100 * 19);
        assert_eq!(render_bytes(10, 10, Asked { shaded: true, ..asked(Method::Warnock) }), 100 * 43);
        // A 3×3 halftone of the f64 colour: the f64 frame (the z-buffer's, at most), luma,
        // grey f64, and two bilevel copies of 9 pixels each.
        let colour = Outputs { colour: true, ..Outputs::default() };
        assert_eq!(
            render_bytes(1, 1, Asked { halftone: Some(3), outputs: colour, ..asked(Method::Auto) }),
            36 + 27
        );
        // With --trace: the traced render's f64 frame (36) while the first answer is held; the
        // painter's traced ids and depths (12).
        assert_eq!(render_bytes(10, 10, Asked { retraced: true, ..asked(Method::Zbuffer) }), 100 * (19 + 36));
        assert_eq!(render_bytes(10, 10, Asked { retraced: true, ..asked(Method::Painter) }), 100 * (19 + 12));
    }

    #[test]
    fn a_viewport_that_fits_one_render_but_not_two_is_refused_with_the_trace() {
        // 12000² × 19 bytes = 2.5 GiB fits; with the traced z-buffer's 36 more, 7.4 GiB does not.
        check(12000, 12000, asked(Method::Zbuffer)).unwrap();
        let e =
            check(12000, 12000, Asked { retraced: true, ..asked(Method::Zbuffer) }).unwrap_err().to_string();
        // ⌊√⌊2^32 / 55⌋⌋ = 8836.
        assert!(e.contains("the largest square viewport within it is 8836×8836"), "{e}");
    }

    #[test]
    fn the_largest_viewport_is_refused_and_the_message_says_what_fits() {
        let e = check(16384, 16384, asked(Method::Zbuffer)).unwrap_err().to_string();
        // 16384² pixels × 19 bytes = 4.75 GiB; the largest square: ⌊√⌊2^32 / 19⌋⌋ = 15034.
        assert!(e.starts_with("viewport: 16384×16384 would need about 4.8 GiB"), "{e}");
        assert!(e.contains("the largest square viewport within it is 15034×15034"), "{e}");
        check(15034, 15034, asked(Method::Zbuffer)).unwrap();
        check(15035, 15035, asked(Method::Zbuffer)).unwrap_err();
        check(8192, 8192, asked(Method::Painter)).unwrap();
        // Far beyond any viewport, no overflow.
        check(u32::MAX, u32::MAX, Asked { halftone: Some(3), ..asked(Method::Painter) }).unwrap_err();
    }
}
