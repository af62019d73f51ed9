//! The light sources and surface materials of a scene, as the scene file writes them, and
//! their validation (notes, Light Sources, Ambient light, Warn Model).
//!
//! A scene writes lights in screen space (x right, y down, z depth); [`Light::validate`]
//! rejects what no model can use (a non-finite number, a zero direction, a negative
//! intensity, more than [`MAX_SAMPLES`] samples) with a [`FieldError`] that names the field, and
//! [`Material::validate`] does the same for coefficients. Normalising directions is the job
//! of [`Lights::new`](super::Lights::new), which also says so in the trace.

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::number::Short;

/// The most samples one distributed light may have (`samples.0 × samples.1`): each sample is a
/// point light evaluated at every lit pixel, so this bounds a light's cost at 4096 point lights.
pub const MAX_SAMPLES: u64 = 4096;

/// A light's intensity: one number for white light, or an RGB triple.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Intensity {
    /// The same intensity in red, green and blue.
    Grey(f64),
    /// Per-channel intensities.
    Rgb(DVec3),
}

/// Read by hand rather than as an untagged enum, whose error ("data did not match any variant
/// of untagged enum Intensity") names neither the field's forms nor what was found.
impl<'de> Deserialize<'de> for Intensity {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visit;
        impl<'de> serde::de::Visitor<'de> for Visit {
            type Value = Intensity;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a number (white light) or an (r, g, b) triple")
            }
            fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<Intensity, E> {
                Ok(Intensity::Grey(v))
            }
            fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<Intensity, E> {
                Ok(Intensity::Grey(v as f64))
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<Intensity, E> {
                Ok(Intensity::Grey(v as f64))
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Intensity, A::Error> {
                let mut c = [0.0; 3];
                for (k, v) in c.iter_mut().enumerate() {
                    *v = seq.next_element()?.ok_or_else(|| serde::de::Error::invalid_length(k, &self))?;
                }
                if seq.next_element::<serde::de::IgnoredAny>()?.is_some() {
                    return Err(serde::de::Error::invalid_length(4, &self));
                }
                Ok(Intensity::Rgb(DVec3::from_array(c)))
            }
        }
        d.deserialize_any(Visit)
    }
}

impl Intensity {
    /// The intensity per channel.
    #[inline]
    pub fn rgb(self) -> DVec3 {
        match self {
            Intensity::Grey(i) => DVec3::splat(i),
            Intensity::Rgb(c) => c,
        }
    }
}

/// A light source of a scene.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Light {
    /// Ambient light Ia: the light of the light-reflecting sources, from every direction.
    Ambient {
        /// Ia, per channel (≥ 0; 1 is full strength).
        intensity: Intensity,
    },
    /// A source at infinity; `to_light` points from the surface towards it.
    Directional {
        /// The direction from a surface towards the light (any length; normalised on loading).
        to_light: DVec3,
        /// Ip, per channel (≥ 0; 1 is full strength).
        intensity: Intensity,
    },
    /// A point source (an emitter smaller than the object it lights).
    Point {
        /// Where the light is, in the scene's space.
        position: DVec3,
        /// Ip, per channel (≥ 0; 1 is full strength).
        intensity: Intensity,
    },
    /// The Warn model's spotlight at `position`, aimed along `direction` (from the light into
    /// the scene): its intensity falls as cos^exponent of the angle φ from that direction.
    /// `cone` (optional, degrees) is a cut-off half-angle: no light where φ > cone. `flaps`
    /// (optional) limit the lit region to a box, two flaps per axis as in the notes.
    Warn {
        /// Where the spotlight is, in the scene's space.
        position: DVec3,
        /// Where it points, from the light into the scene (any length; normalised on loading).
        direction: DVec3,
        /// The Warn exponent: the larger, the narrower the beam (1: cos φ).
        exponent: f64,
        /// Ip along the direction, per channel (≥ 0; 1 is full strength).
        intensity: Intensity,
        /// The cut-off half-angle in degrees: no light where φ is greater; none: no cut-off.
        #[serde(default)]
        cone: Option<f64>,
        /// The flaps: the box outside which there is no light; none: no flaps.
        #[serde(default)]
        flaps: Option<Flaps>,
    },
    /// A distributed light source (an emitter larger than the object it lights), integrated
    /// by the stated number of samples, each a point source of `intensity / samples`.
    Distributed {
        /// Its shape and how finely it is sampled.
        emitter: Emitter,
        /// The whole source's Ip, per channel (≥ 0; 1 is full strength), shared equally among its samples.
        intensity: Intensity,
    },
}

/// The Warn model's flaps: on each axis a pair (min, max) of planes outside which the
/// spotlight gives no light; an axis left out is not limited.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Flaps {
    /// The planes x = min and x = max of the scene's space; none: x is not limited.
    #[serde(default)]
    pub x: Option<(f64, f64)>,
    /// The planes y = min and y = max; none: y is not limited.
    #[serde(default)]
    pub y: Option<(f64, f64)>,
    /// The planes z = min and z = max; none: z is not limited.
    #[serde(default)]
    pub z: Option<(f64, f64)>,
}

impl Flaps {
    /// Whether `p` lies between the flaps of every limited axis (the planes themselves are inside).
    #[inline]
    pub(crate) fn contain(&self, p: DVec3) -> bool {
        let within = |pair: Option<(f64, f64)>, v: f64| pair.is_none_or(|(lo, hi)| lo <= v && v <= hi);
        within(self.x, p.x) && within(self.y, p.y) && within(self.z, p.z)
    }
}

/// The shape of a distributed light and how finely it is sampled.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Emitter {
    /// The parallelogram `corner + s·u + t·v` (s, t in [0, 1]), sampled at the centres of a
    /// `samples.0 × samples.1` grid (the midpoint rule).
    Rectangle {
        /// One corner of the parallelogram.
        corner: DVec3,
        /// The edge from `corner` along which s runs.
        u: DVec3,
        /// The edge from `corner` along which t runs.
        v: DVec3,
        /// The grid of samples: how many along `u`, how many along `v`.
        samples: (u32, u32),
    },
    /// The disc of `radius` about `centre` facing `normal`, sampled at `samples.0` rings of
    /// equal area times `samples.1` sectors, each sample at its cell's centre of area.
    Disc {
        /// The disc's centre.
        centre: DVec3,
        /// The direction it faces (any length).
        normal: DVec3,
        /// Its radius, in the scene's units.
        radius: f64,
        /// The samples: how many rings of equal area, how many sectors per ring.
        samples: (u32, u32),
    },
}

/// How a surface reflects light: `ka` (ambient), `kd` (diffuse), `ks` (specular), `n` (Phong
/// exponent). `ka` defaults to `kd`, as in the notes' I = kd·Ia.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// The ambient coefficient, the part of Ia reflected (0..1); none: the same as `kd`.
    #[serde(default)]
    pub ka: Option<f64>,
    /// The diffuse coefficient, the part of Ip reflected as kd·(N·L) (0..1; default 1).
    #[serde(default = "one")]
    pub kd: f64,
    /// The specular coefficient, the part of Ip in the highlight (0..1; default 0).
    #[serde(default)]
    pub ks: f64,
    /// The Phong exponent n of (V·R)^n: the larger, the smaller and sharper the highlight (default 1).
    #[serde(default = "one")]
    pub n: f64,
}

fn one() -> f64 {
    1.0
}

impl Default for Material {
    fn default() -> Self {
        Material { ka: None, kd: 1.0, ks: 0.0, n: 1.0 }
    }
}

impl Material {
    /// The ambient coefficient: `ka`, or `kd` when the scene leaves it out.
    #[inline]
    pub fn ambient(&self) -> f64 {
        self.ka.unwrap_or(self.kd)
    }

    /// Checks every coefficient: finite and not negative (`n` = 0 is allowed: cos^0 φ = 1).
    ///
    /// # Errors
    ///
    /// [`FieldError`] naming the first coefficient that is negative or not finite.
    pub fn validate(&self) -> Result<(), FieldError> {
        if let Some(ka) = self.ka {
            non_negative("ka", ka)?;
        }
        non_negative("kd", self.kd)?;
        non_negative("ks", self.ks)?;
        non_negative("n", self.n)
    }
}

/// What is wrong with a field.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Problem {
    /// Anything else, in words (a motion's field: `must be a finite number, not inf`).
    #[error("{0}")]
    Invalid(String),
    /// Not a finite number.
    #[error("not a finite number")]
    NonFinite,
    /// A direction or normal of length zero.
    #[error("is the zero vector: a direction needs a length")]
    Zero,
    /// A coefficient, exponent, intensity or size below zero.
    #[error("is negative ({}): it must be >= 0", Short(*.0))]
    Negative(f64),
    /// A count that must be at least one.
    #[error("must be at least 1")]
    NoSamples,
    /// More samples than a light may have (the product of the two counts).
    #[error("{0} samples in all, over the limit of {MAX_SAMPLES} for one light")]
    TooManySamples(u64),
    /// A pair (min, max) with min > max.
    #[error("is empty: min {} > max {}", Short(*.0), Short(*.1))]
    Empty(f64, f64),
}

/// A field of the input that no model can use: `field` names it, dotted from the file's top
/// (`lights[2].direction`, `polygons[0].material.kd`, `objects[1].motion.mass`). The one
/// field error of lights, materials and motions.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{field}: {problem}")]
pub struct FieldError {
    /// The field's path.
    pub field: String,
    /// What is wrong with it.
    pub problem: Problem,
}

impl FieldError {
    /// An error in `field`.
    pub fn new(field: impl Into<String>, problem: Problem) -> Self {
        FieldError { field: field.into(), problem }
    }

    /// An error in `field` that `message` words.
    pub fn invalid(field: impl Into<String>, message: impl Into<String>) -> Self {
        FieldError::new(field, Problem::Invalid(message.into()))
    }

    /// The same error seen from the enclosing value: `kd` within `material` is `material.kd`.
    pub fn within(mut self, parent: &str) -> Self {
        self.field = if self.field.starts_with('[') {
            format!("{parent}{}", self.field)
        } else {
            format!("{parent}.{}", self.field)
        };
        self
    }
}

/// `v` must be finite and >= 0.
///
/// # Errors
///
/// [`FieldError`] naming `field` when `v` is NaN, infinite or negative.
pub(crate) fn non_negative(field: &str, v: f64) -> Result<(), FieldError> {
    if !v.is_finite() {
        Err(FieldError::new(field, Problem::NonFinite))
    } else if v < 0.0 {
        Err(FieldError::new(field, Problem::Negative(v)))
    } else {
        Ok(())
    }
}

/// `v` must be finite.
///
/// # Errors
///
/// [`FieldError`] naming `field` when a component is NaN or infinite.
pub fn finite(field: &str, v: DVec3) -> Result<(), FieldError> {
    if v.is_finite() { Ok(()) } else { Err(FieldError::new(field, Problem::NonFinite)) }
}

/// `v` must be finite and not zero; returns the unit vector along it and its length (the
/// length is `inf` for components near `f64::MAX`; the unit vector is exact all the same, as
/// it is found from `v` scaled by its largest component).
///
/// # Errors
///
/// [`FieldError`] naming `field` when `v` is not finite or is zero.
pub fn direction(field: &str, v: DVec3) -> Result<(DVec3, f64), FieldError> {
    finite(field, v)?;
    unit_and_length(v).ok_or_else(|| FieldError::new(field, Problem::Zero))
}

/// The unit vector along a finite `v` and its length, `None` for the zero vector. Exact for
/// every finite non-zero `v`, however large or small (`(0, 0, 1e-320)` is (0, 0, 1), not a
/// zero vector whose square underflowed), as it is found from `v` scaled by its largest
/// component.
pub(crate) fn unit_and_length(v: DVec3) -> Option<(DVec3, f64)> {
    let m = v.abs().max_element();
    if m == 0.0 || !m.is_finite() {
        return None;
    }
    let scaled = v / m; // largest component ±1: the length is in [1, √3]
    let length = scaled.length();
    Some((scaled / length, length * m))
}

fn intensity(i: Intensity) -> Result<(), FieldError> {
    let c = i.rgb();
    for (v, ch) in [(c.x, "r"), (c.y, "g"), (c.z, "b")] {
        non_negative("intensity", v).map_err(|e| match i {
            Intensity::Grey(_) => e,
            Intensity::Rgb(_) => FieldError::new(format!("intensity.{ch}"), e.problem),
        })?;
    }
    Ok(())
}

impl Light {
    /// Checks every field; `field` paths are relative to the light (`direction`, `cone`).
    ///
    /// # Errors
    ///
    /// [`FieldError`] naming the first field that is refused: a non-finite number, a zero
    /// direction, a negative intensity, exponent or cone, flaps whose min is above max, or a
    /// sample count of 0 or over [`MAX_SAMPLES`] in all.
    pub fn validate(&self) -> Result<(), FieldError> {
        match *self {
            Light::Ambient { intensity: i } => intensity(i),
            Light::Directional { to_light, intensity: i } => {
                direction("to_light", to_light)?;
                intensity(i)
            }
            Light::Point { position, intensity: i } => {
                finite("position", position)?;
                intensity(i)
            }
            Light::Warn { position, direction: d, exponent, intensity: i, cone, flaps } => {
                finite("position", position)?;
                direction("direction", d)?;
                non_negative("exponent", exponent)?;
                intensity(i)?;
                if let Some(c) = cone {
                    non_negative("cone", c)?;
                }
                if let Some(f) = flaps {
                    for (name, pair) in [("x", f.x), ("y", f.y), ("z", f.z)] {
                        if let Some((lo, hi)) = pair {
                            let field = format!("flaps.{name}");
                            if !lo.is_finite() || !hi.is_finite() {
                                return Err(FieldError::new(field, Problem::NonFinite));
                            }
                            if lo > hi {
                                return Err(FieldError::new(field, Problem::Empty(lo, hi)));
                            }
                        }
                    }
                }
                Ok(())
            }
            Light::Distributed { emitter, intensity: i } => {
                emitter.validate().map_err(|e| e.within("emitter"))?;
                intensity(i)
            }
        }
    }
}

impl Emitter {
    fn validate(&self) -> Result<(), FieldError> {
        let counts = |s: (u32, u32)| {
            let all = u64::from(s.0) * u64::from(s.1);
            match all {
                0 => Err(FieldError::new("samples", Problem::NoSamples)),
                n if n > MAX_SAMPLES => Err(FieldError::new("samples", Problem::TooManySamples(n))),
                _ => Ok(()),
            }
        };
        match *self {
            Emitter::Rectangle { corner, u, v, samples } => {
                finite("corner", corner)?;
                finite("u", u)?;
                finite("v", v)?;
                counts(samples)
            }
            Emitter::Disc { centre, normal, radius, samples } => {
                finite("centre", centre)?;
                direction("normal", normal)?;
                non_negative("radius", radius)?;
                counts(samples)
            }
        }
    }

    /// The sample points and the number of them.
    pub fn samples(&self) -> Vec<DVec3> {
        match *self {
            Emitter::Rectangle { corner, u, v, samples: (nu, nv) } => {
                let mut out = Vec::with_capacity(nu as usize * nv as usize);
                for j in 0..nv {
                    for i in 0..nu {
                        let s = (i as f64 + 0.5) / nu as f64;
                        let t = (j as f64 + 0.5) / nv as f64;
                        out.push(corner + s * u + t * v);
                    }
                }
                out
            }
            Emitter::Disc { centre, normal, radius, samples: (rings, sectors) } => {
                let w = normal.normalize_or(DVec3::Z);
                // Any two unit vectors perpendicular to w and to each other span the disc.
                let a = w.any_orthonormal_vector();
                let b = w.cross(a);
                let mut out = Vec::with_capacity(rings as usize * sectors as usize);
                for i in 0..rings {
                    // Rings of equal area: ring i spans radii R·sqrt(i/k) .. R·sqrt((i+1)/k);
                    // its centre of area (in radius) is at R·sqrt((i + 0.5)/k).
                    let r = radius * ((i as f64 + 0.5) / rings as f64).sqrt();
                    for j in 0..sectors {
                        let phi = std::f64::consts::TAU * (j as f64 + 0.5) / sectors as f64;
                        out.push(centre + r * (phi.cos() * a + phi.sin() * b));
                    }
                }
                out
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn warn_zero_direction_names_the_field() {
        let l = Light::Warn {
            position: DVec3::ZERO,
            direction: DVec3::ZERO,
            exponent: 2.0,
            intensity: Intensity::Grey(1.0),
            cone: None,
            flaps: None,
        };
        let e = l.validate().unwrap_err().within("lights[3]");
        assert_eq!(e.field, "lights[3].direction");
        assert_eq!(e.problem, Problem::Zero);
    }

    #[test]
    fn negative_coefficient_and_exponent_are_named() {
        let m = Material { ka: Some(0.1), kd: 0.5, ks: -0.2, n: 3.0 };
        assert_eq!(m.validate().unwrap_err().field, "ks");
        let m = Material { n: -1.0, ..Material::default() };
        assert_eq!(m.validate().unwrap_err().within("material").field, "material.n");
        let m = Material { kd: f64::NAN, ..Material::default() };
        assert_eq!(m.validate().unwrap_err().problem, Problem::NonFinite);
    }

    #[test]
    fn rgb_intensity_names_the_channel() {
        let l = Light::Ambient { intensity: Intensity::Rgb(DVec3::new(0.1, -0.5, 0.0)) };
        assert_eq!(l.validate().unwrap_err().field, "intensity.g");
    }

    #[test]
    fn huge_but_finite_direction_is_accepted() {
        let (unit, len) = direction("d", DVec3::splat(f64::MAX)).unwrap();
        assert!((unit - DVec3::splat(1.0 / 3f64.sqrt())).length() < 1e-15);
        assert_eq!(len, f64::INFINITY);
        let (unit, len) = direction("d", DVec3::new(0.0, 3.0, 4.0)).unwrap();
        assert_eq!((unit, len), (DVec3::new(0.0, 0.6, 0.8), 5.0));
    }

    #[test]
    fn disc_samples_lie_on_the_disc() {
        let e = Emitter::Disc {
            centre: DVec3::new(1.0, 2.0, 3.0),
            normal: DVec3::Z,
            radius: 2.0,
            samples: (3, 8),
        };
        let s = e.samples();
        assert_eq!(s.len(), 24);
        for p in s {
            assert!((p.z - 3.0).abs() < 1e-12);
            assert!((p - DVec3::new(1.0, 2.0, 3.0)).length() < 2.0);
        }
    }
}
