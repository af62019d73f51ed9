//! Depth-buffer precision and z-fighting (notes, Depth Buffer (Z-Buffer): "the depth of each
//! pixel is stored"; the disadvantage that a finite depth resolution leaves; OpenGL 4.6 core
//! specification §13.8 "Depth values" and §17.3.4 for the fixed-point store; Akeley and Su,
//! "Minimum triangle separation for correct z-buffer occlusion", 2006).
//!
//! A perspective camera stores the **window depth** z_w = f/(f − n)·(1 − n/d) of a point at
//! distance d along the view direction, 0 at the near plane n and 1 at the far plane f (what
//! [`crate::scene::Projection::Perspective`] puts in screen z; OpenGL's glDepthRange(0, 1) gives
//! the same value). A buffer keeps it in a [`DepthFormat`]:
//! - **fixed point with b bits**: the integer round(z_w · (2^b − 1)), as OpenGL converts a
//!   window depth to a fixed-point depth buffer: 2^b − 1 equal steps over [0, 1];
//! - **f32** or **f64**: z_w rounded to the float;
//! - **f32 reversed** ("reversed-Z"): 1 − z_w = n/d · f/(f − n) − n/(f − n) rounded to f32,
//!   nearer is larger; the float's fine steps near 0 then fall where the hyperbola is flat.
//!
//! Because z_w is hyperbolic in d, equal steps in z_w are steps in d that grow like d²/n: the
//! distance a b-bit buffer resolves at d is about d²·(f − n)/(f·n·(2^b − 1))
//! ([`resolvable_distance`]). Two surfaces closer than that store equal depths, and which one
//! shows then depends on the order they are drawn: **z-fighting** ([`z_fighting`]).
//!
//! Limits: the model quantises the exact window depth of the pixel centre; a real pipeline
//! also rounds the interpolation, which adds at most a step or two. Rejected: simulating a
//! GPU's interpolation in f32 (the lesson is the storage, and the hardware's rounding is not
//! specified to the bit).

use glam::DVec3;

use crate::raster::{DepthPlane, each_pixel};
use crate::scene::{Camera, DepthConvention, Projection, Scene, SceneError, SceneSpec};

/// How a depth buffer stores a window depth.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DepthFormat {
    /// Fixed point with this many bits (1 to 52): 2^bits − 1 steps over [0, 1].
    Fixed(u32),
    /// IEEE single precision.
    F32,
    /// IEEE double precision.
    F64,
    /// Single precision of 1 − z_w (reversed-Z).
    F32Reversed,
}

impl DepthFormat {
    /// The formats the chart compares, in its order.
    pub const ALL: [DepthFormat; 5] = [
        DepthFormat::Fixed(16),
        DepthFormat::Fixed(24),
        DepthFormat::F32,
        DepthFormat::F32Reversed,
        DepthFormat::F64,
    ];

    /// A short name: `16-bit fixed`, `f32`, `f32 reversed-Z`.
    pub fn name(self) -> String {
        match self {
            DepthFormat::Fixed(b) => format!("{b}-bit fixed"),
            DepthFormat::F32 => "f32".into(),
            DepthFormat::F64 => "f64".into(),
            DepthFormat::F32Reversed => "f32 reversed-Z".into(),
        }
    }

    /// The stored value of the window depth `z` as a key where smaller is nearer (so the
    /// depth test stays `<`): the fixed-point integer (exact in f64), the float, or minus the
    /// reversed float. `z` is clamped to [0, 1] first, as OpenGL clamps window depth; a
    /// non-finite `z` is stored as the far value.
    pub fn store(self, z: f64) -> f64 {
        let z = if z.is_finite() { z.clamp(0.0, 1.0) } else { 1.0 };
        match self {
            DepthFormat::Fixed(bits) => {
                let steps = ((1u64 << bits.clamp(1, 52)) - 1) as f64;
                (z * steps).round()
            }
            DepthFormat::F32 => f64::from(z as f32),
            DepthFormat::F64 => z,
            DepthFormat::F32Reversed => -f64::from((1.0 - z) as f32),
        }
    }
}

/// The window depth f/(f − n)·(1 − n/d) of distance `d` for a camera with near `n` and far `f`
/// (0 < n < f): 0 at d = n, 1 at d = f, below 0 nearer than n and above 1 beyond f.
#[inline]
pub fn window_depth(d: f64, near: f64, far: f64) -> f64 {
    far / (far - near) * (1.0 - near / d)
}

/// The smallest distance difference a buffer of `bits` fixed-point bits resolves at distance
/// `d`: one step 1/(2^b − 1) of window depth divided by its slope dz_w/dd = f·n/((f − n)·d²).
pub fn resolvable_distance(bits: u32, d: f64, near: f64, far: f64) -> f64 {
    let step = 1.0 / ((1u64 << bits.clamp(1, 52)) - 1) as f64;
    step * d * d * (far - near) / (far * near)
}

/// The z-fighting test scene: a floor and, `gap` above it, a decal of the same size; the
/// camera above both, looking down the floor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FightScene {
    /// Image width (pixels).
    pub width: u32,
    /// Image height (pixels).
    pub height: u32,
    /// The camera's height above the floor (world units).
    pub eye_height: f64,
    /// The decal's height above the floor.
    pub gap: f64,
    /// The floor's extent: x in [−half_width, half_width], distance ahead from `from` to `to`.
    pub half_width: f64,
    /// The floor's near end: its distance ahead of the camera (world units).
    pub from: f64,
    /// Its far end, as far ahead.
    pub to: f64,
    /// The far plane (the near plane is the variable).
    pub far: f64,
}

impl Default for FightScene {
    /// 320 × 240, eye 2 above the floor, decal 0.01 above it, floor 2 … 100 ahead and 100 wide,
    /// far plane 200, a 60° field of view looking at the floor 20 ahead.
    fn default() -> FightScene {
        FightScene {
            width: 320,
            height: 240,
            eye_height: 2.0,
            gap: 0.01,
            half_width: 50.0,
            from: 2.0,
            to: 100.0,
            far: 200.0,
        }
    }
}

impl FightScene {
    /// The scene through a perspective camera with this near plane (floor first, then decal),
    /// projected to screen space (z = window depth). An error (naming the field) when the
    /// camera or the scene is not valid: `near` not in (0, far), a size the format refuses, a
    /// non-finite number.
    ///
    /// # Errors
    ///
    /// [`SceneError`] naming the field: a camera that cannot project (`near` not in (0, far)), a size the
    /// format refuses, a non-finite number.
    pub fn scene(&self, near: f64) -> Result<Scene, SceneError> {
        // Counter-clockwise seen from above (y up, the camera looks towards −z).
        let quad = |y: f64| {
            vec![
                DVec3::new(-self.half_width, y, -self.from),
                DVec3::new(self.half_width, y, -self.from),
                DVec3::new(self.half_width, y, -self.to),
                DVec3::new(-self.half_width, y, -self.to),
            ]
        };
        let mut spec = SceneSpec::from_polygons(
            self.width,
            self.height,
            DepthConvention::NearIsSmall,
            [quad(0.0), quad(self.gap)],
        );
        spec.camera = Some(Camera {
            eye: DVec3::new(0.0, self.eye_height, 0.0),
            look_at: DVec3::new(0.0, 0.0, -20.0),
            up: DVec3::Y,
            projection: Projection::Perspective { fov_y: 60.0, near, far: self.far },
        });
        Scene::from_spec(&spec)
    }
}

/// What [`z_fighting`] counted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fight {
    /// Pixels covered by both the floor and the decal.
    pub both: usize,
    /// Of those, the pixels where the buffer cannot tell the decal is nearer: its stored depth
    /// is not below the floor's, so drawing the floor second would show the floor there.
    pub fights: usize,
}

impl Fight {
    /// fights / both (0 when no pixel is covered by both).
    pub fn rate(&self) -> f64 {
        if self.both == 0 { 0.0 } else { self.fights as f64 / self.both as f64 }
    }
}

/// The z-fighting of `format` on `scene` with the given near plane: at every pixel centre
/// covered by both surfaces (the rasteriser's coverage), the window depth of each from its
/// plane in f64, stored in `format`, compared. The decal is nearer everywhere, so a pixel
/// whose stored decal depth is not smaller is one whose picture flips with the draw order.
/// A near plane that leaves no pixel covered by both gives `both == 0`; an invalid one (not in
/// (0, far)) is an error.
///
/// # Errors
///
/// As [`FightScene::scene`]: a near plane not in (0, far), or a scene the format refuses.
pub fn z_fighting(scene: &FightScene, near: f64, format: DepthFormat) -> Result<Fight, SceneError> {
    Ok(z_fighting_in(&scene.scene(near)?, format))
}

/// [`z_fighting`] on an already projected scene whose first polygon is the far surface and
/// second the near one (project once, measure every format).
pub fn z_fighting_in(s: &Scene, format: DepthFormat) -> Fight {
    let mut fight = Fight { both: 0, fights: 0 };
    let [far, near] = [0, 1]
        .map(|i| s.polygons.get(i).and_then(|p| DepthPlane::from_vertices(&p.vertices).map(|d| (p, d))));
    let (Some((far, far_plane)), Some((near, near_plane))) = (far, near) else {
        return fight;
    };
    let (w, h) = (s.viewport.width, s.viewport.height);
    let mut far_covers = vec![false; s.pixel_count()];
    let at = |x: u32, y: u32| y as usize * w as usize + x as usize;
    each_pixel(&far.vertices, w, h, |x, y| far_covers[at(x, y)] = true);
    each_pixel(&near.vertices, w, h, |x, y| {
        if far_covers[at(x, y)] {
            fight.both += 1;
            let a = format.store(near_plane.at_pixel(x, y));
            let b = format.store(far_plane.at_pixel(x, y));
            if a >= b {
                fight.fights += 1;
            }
        }
    });
    fight
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sixteen_bit_fixed_point_has_65535_steps_rounded_to_nearest() {
        // 2^16 − 1 = 65 535 steps: z = 0 → 0, z = 1 → 65 535,
        // z = 0.5 → 32 767.5, rounded half away from zero → 32 768,
        // z = 1/65 535 → exactly 1, z = 0.4/65 535 → 0.4 → 0.
        let f = DepthFormat::Fixed(16);
        assert_eq!(f.store(0.0), 0.0);
        assert_eq!(f.store(1.0), 65535.0);
        assert_eq!(f.store(0.5), 32768.0);
        assert_eq!(f.store(1.0 / 65535.0), 1.0);
        assert_eq!(f.store(0.4 / 65535.0), 0.0);
        // Outside [0, 1] clamps, as OpenGL clamps window depth.
        assert_eq!(f.store(1.5), 65535.0);
        assert_eq!(f.store(-0.25), 0.0);
        assert_eq!(f.store(f64::NAN), 65535.0);
    }

    #[test]
    fn a_millionth_of_depth_ties_at_16_bits_and_is_told_apart_at_24() {
        // 0.5 · 65 535 = 32 767.5 → 32 768; 0.500001 · 65 535 = 32 767.565 → 32 768: a tie.
        let (a, b) = (0.5, 0.500001);
        assert_eq!(DepthFormat::Fixed(16).store(a), DepthFormat::Fixed(16).store(b));
        // 2^24 − 1 = 16 777 215: 0.5 → 8 388 607.5 → 8 388 608;
        // 0.500001 → 8 388 607.5 + 16.777 215 = 8 388 624.277 → 8 388 624.
        assert_eq!(DepthFormat::Fixed(24).store(a), 8388608.0);
        assert_eq!(DepthFormat::Fixed(24).store(b), 8388624.0);
    }

    #[test]
    fn floats_keep_their_rounding_and_reversed_z_turns_the_order_round() {
        // 1 − 2^−30 is not an f32 (its ulp below 1 is 2^−24): it rounds to 1.
        let z = 1.0 - 2f64.powi(-30);
        assert_eq!(DepthFormat::F32.store(z), 1.0);
        assert_eq!(DepthFormat::F64.store(z), z);
        // Reversed: 1 − z = 2^−30 is an f32 exactly; stored as its negative (smaller is nearer).
        assert_eq!(DepthFormat::F32Reversed.store(z), -(2f64.powi(-30)));
        assert!(DepthFormat::F32Reversed.store(0.25) < DepthFormat::F32Reversed.store(0.5));
    }

    #[test]
    fn window_depth_is_zero_at_near_one_at_far_and_hyperbolic_between() {
        // n = 1, f = 100: d = 2 gives 100/99 · (1 − 1/2) = 50/99.
        assert_eq!(window_depth(1.0, 1.0, 100.0), 0.0);
        assert_eq!(window_depth(100.0, 1.0, 100.0), 1.0);
        assert!((window_depth(2.0, 1.0, 100.0) - 50.0 / 99.0).abs() < 1e-15);
        // Half the depth range is used by the first doubling of the distance.
        assert!(window_depth(2.0, 1.0, 100.0) > 0.5);
    }

    #[test]
    fn the_resolvable_distance_grows_with_the_square_of_the_distance() {
        // 16 bits, n = 1, f = 100, d = 10: (1/65 535) · 100 · 99/100 = 99/65 535 ≈ 1.51e-3.
        let r = resolvable_distance(16, 10.0, 1.0, 100.0);
        assert!((r - 99.0 / 65535.0).abs() < 1e-15, "{r}");
        assert!((resolvable_distance(16, 20.0, 1.0, 100.0) / r - 4.0).abs() < 1e-12);
    }

    #[test]
    fn the_screen_z_of_a_perspective_camera_is_the_window_depth() {
        let fs = FightScene::default();
        let s = fs.scene(0.5).unwrap();
        // The floor's first corner: its distance along the view direction (the camera looks
        // from (0, 2, 0) at (0, 0, −20)) gives the window depth of the screen z.
        let forward = DVec3::new(0.0, -2.0, -20.0).normalize();
        let world = s.polygons[0].world[0];
        let d = (world - DVec3::new(0.0, 2.0, 0.0)).dot(forward);
        let z = s.polygons[0].vertices[0].z;
        assert!((z - window_depth(d, 0.5, fs.far)).abs() < 1e-12, "{z}");
    }

    #[test]
    fn the_floor_and_decal_fight_at_16_bits_with_a_close_near_plane_and_never_in_f64() {
        let fs = FightScene { width: 80, height: 60, ..FightScene::default() };
        let s = fs.scene(0.01).unwrap();
        let f16 = z_fighting_in(&s, DepthFormat::Fixed(16));
        let f64 = z_fighting_in(&s, DepthFormat::F64);
        assert!(f16.both > 1000, "{f16:?}");
        assert_eq!(f16.both, f64.both);
        assert!(f16.rate() > 0.3, "{f16:?}");
        assert_eq!(f64.fights, 0);
        // Moving the near plane out 100-fold removes most of it.
        let far_near = z_fighting(&fs, 1.0, DepthFormat::Fixed(16)).unwrap();
        assert!(z_fighting(&fs, 0.0, DepthFormat::F64).is_err());
        assert!(z_fighting(&fs, fs.far, DepthFormat::F64).is_err());
        assert!(far_near.rate() < f16.rate(), "{far_near:?} {f16:?}");
    }
}
