//! The z-buffer's 1920×1080 benchmark scenes (`benches/zbuffer.rs`, `benches/command.rs`, and
//! `scripts/time-render.py`, which draws the same triangles with the same generator).

use chiaro::scene::{DepthConvention, SceneSpec};
use glam::DVec3;

/// The viewport's width.
pub const W: u32 = 1920;
/// The viewport's height.
pub const H: u32 = 1080;

/// A small deterministic generator (xorshift), so every run draws the same scenes (kept, not
/// the library's `chiaro::random::Lcg`, for the reason [`super::Rng`] gives).
pub struct Xorshift(pub u64);

impl Xorshift {
    /// The next number in [0, 1).
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    /// The next number in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// Random triangles of about `area` pixels inside the viewport, at random depths and slopes.
pub fn triangles(n: usize, area: f64, seed: u64) -> Vec<[DVec3; 3]> {
    let mut r = Xorshift(seed);
    let leg = (2.0 * area).sqrt();
    (0..n)
        .map(|_| {
            let (x, y) = (r.range(0.0, f64::from(W) - leg), r.range(0.0, f64::from(H) - leg));
            let z = r.range(1.0, 100.0);
            let (dzx, dzy) = (r.range(-0.01, 0.01), r.range(-0.01, 0.01));
            let at = |px: f64, py: f64| DVec3::new(px, py, z + dzx * (px - x) + dzy * (py - y));
            let (a, b, c) =
                (at(x, y), at(x + leg * r.range(0.8, 1.2), y), at(x, y + leg * r.range(0.8, 1.2)));
            if r.next() < 0.5 { [a, b, c] } else { [a, c, b] }
        })
        .collect()
}

/// Triangle `i`'s colour.
pub fn colour(i: usize) -> DVec3 {
    DVec3::new((i % 7) as f64 / 7.0, (i % 11) as f64 / 11.0, 0.5)
}

/// The scene of `tris`, triangle `i` named `t{i}` and coloured [`colour`]`(i)`.
pub fn spec(tris: &[[DVec3; 3]]) -> SceneSpec {
    let mut spec =
        SceneSpec::from_polygons(W, H, DepthConvention::NearIsSmall, tris.iter().map(|t| t.to_vec()));
    for (i, p) in spec.polygons.iter_mut().enumerate() {
        p.id = format!("t{i}");
        p.colour = Some(colour(i));
    }
    spec
}

/// The scene of `tris` as a RON scene file's text.
pub fn ron_text(tris: &[[DVec3; 3]]) -> String {
    let mut text = format!("(viewport: (width: {W}, height: {H}), polygons: [\n");
    let v = |p: DVec3| format!("({:?}, {:?}, {:?})", p.x, p.y, p.z);
    for (i, t) in tris.iter().enumerate() {
        let c = colour(i);
        text.push_str(&format!(
            "(id: \"t{i}\", colour: {}, vertices: [{}, {}, {}]),\n",
            v(c),
            v(t[0]),
            v(t[1]),
            v(t[2])
        ));
    }
    text.push_str("])\n");
    text
}
