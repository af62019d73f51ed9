//! The illumination model (notes, Illumination Models; Ambient light; Diffuse illumination;
//! Specular Reflection & Phong Model; Combined Diffuse & Specular Reflections with multiple
//! light sources; Phong, "Illumination for computer generated pictures", CACM 1975).
//!
//! Per channel, for a point of colour C with unit normal N seen along the unit vector V:
//!
//! ```text
//! I = ka·Ia·C + Σᵢ Ipᵢ·( kd·(N·Lᵢ)·C + ks·(V·Rᵢ)^n ),   Rᵢ = 2(N·Lᵢ)N − Lᵢ
//! ```
//!
//! 1. **Ambient**: ka·Ia·C, Ia the sum of the scene's ambient lights; with ka left out it is the
//!    notes' I = kd·Ia.
//! 2. For each light: its unit vector L towards the light and its intensity Ip towards the
//!    point (a Warn spotlight scales Ip by cos^n φ: **Spot**); where N·L <= 0 the light is
//!    **Behind** the surface and gives neither term;
//! 3. **Diffuse**: Ip·kd·(N·L)·C;
//! 4. **Specular**: Ip·ks·(V·R)^n, 0 where V·R <= 0 (φ beyond 90°; the notes take cos φ in
//!    [0, 1]). The specular term is not multiplied by C: "many metals, glass & plastics have a
//!    specular reflection which is independent of color". A **Distributed** light sums both
//!    terms over its samples.
//! 5. **Sum**, kept within the maximum by the chosen [`Overflow`]: the default clamps the sum;
//!    the notes' two ways are there by name (limit each term; normalise).
//!
//! The notes print the multi-light form as `kd·Ia + Σ Ipᵢ [kd·(N·Lᵢ) + ks·(V·Rᵢ)]^n`, the
//! exponent outside the bracket; their single-light form just above it, and Phong's paper, put
//! it on (V·R) alone, as here. The ambient term there is kd·Ia; a separate ka (defaulting to kd)
//! is the textbook's.
//!
//! Limits: no attenuation with distance (the notes have none), no shadows, no emission. The
//! model does not renormalise N: Phong shading renormalises before it calls, and the accuracy
//! study calls it with unrenormalised normals on purpose.
//!
//! Rejected: a trait object per light (`dyn LightSource`): an indirect call per light per
//! pixel, where a closed enum lets the compiler inline the few kinds there are.

use glam::DVec3;

use super::distributed::Area;
use super::source::{FieldError, Light, Material, direction};
use super::warn::Spot;
use crate::trace::{LightStep, Overflow, Step, Tracer};

/// One validated light source (the ambient lights are summed into [`Lights::ambient`]).
#[derive(Debug, Clone, PartialEq)]
pub enum Source {
    /// Unit vector towards a light at infinity.
    Directional {
        /// The unit vector from a surface towards the light.
        to_light: DVec3,
        /// Ip per channel.
        ip: DVec3,
    },
    /// A point source.
    Point {
        /// Where the light is.
        position: DVec3,
        /// Ip per channel.
        ip: DVec3,
    },
    /// The Warn spotlight.
    Warn {
        /// The spotlight's position, unit direction, exponent, cone and flaps.
        spot: Spot,
        /// Ip along the direction, per channel.
        ip: DVec3,
    },
    /// A distributed source, as its samples.
    Distributed(Area),
}

/// The scene's lights, validated and normalised, with the viewer and the overflow rule: what
/// the model needs at every point.
#[derive(Debug, Clone, PartialEq)]
pub struct Lights {
    /// Ia, the sum of the ambient lights.
    pub ambient: DVec3,
    /// The other lights, each with its index in the scene's list.
    pub sources: Vec<(usize, Source)>,
    /// The unit vector towards the viewer, V.
    pub viewer: DVec3,
    /// How a pixel is kept within 1.
    pub overflow: Overflow,
}

/// A normal or direction from the input as a unit vector: a zero or non-finite one is an
/// error naming `field`; one that is not of unit length is divided by its length, and the
/// trace says so (`Light(Normalised(..))`).
///
/// # Errors
///
/// [`FieldError`] naming `field` when `v` is zero or not finite.
pub fn unit<T: Tracer>(field: &str, v: DVec3, t: &mut T) -> Result<DVec3, FieldError> {
    let (unit, length) = direction(field, v)?;
    if (length - 1.0).abs() > 1e-12 {
        t.emit(|| {
            Step::Light(LightStep::Normalised { field: field.to_owned(), given: v.to_array(), length })
        });
    }
    Ok(unit)
}

impl Lights {
    /// Validates `lights` (errors name `lights[i].field`) and the viewer direction, and
    /// normalises directions (the trace notes each one that was not of unit length).
    ///
    /// # Errors
    ///
    /// [`FieldError`] naming `lights[i].field` for a light no model can use (see [`Light::validate`]), or the
    /// viewer for a zero or non-finite one.
    pub fn new<T: Tracer>(
        lights: &[Light],
        viewer: DVec3,
        overflow: Overflow,
        t: &mut T,
    ) -> Result<Self, FieldError> {
        let viewer = unit("viewer", viewer, t)?;
        let mut ambient = DVec3::ZERO;
        let mut sources = Vec::new();
        for (i, light) in lights.iter().enumerate() {
            let at = format!("lights[{i}]");
            light.validate().map_err(|e| e.within(&at))?;
            let source = match *light {
                Light::Ambient { intensity } => {
                    ambient += intensity.rgb();
                    continue;
                }
                Light::Directional { to_light, intensity } => Source::Directional {
                    to_light: unit(&format!("{at}.to_light"), to_light, t)?,
                    ip: intensity.rgb(),
                },
                Light::Point { position, intensity } => Source::Point { position, ip: intensity.rgb() },
                Light::Warn { position, direction, exponent, intensity, cone, flaps } => {
                    let d = unit(&format!("{at}.direction"), direction, t)?;
                    Source::Warn { spot: Spot::new(position, d, exponent, cone, flaps), ip: intensity.rgb() }
                }
                Light::Distributed { emitter, intensity } => {
                    let points = emitter.samples();
                    let ip_each = intensity.rgb() / points.len() as f64;
                    Source::Distributed(Area { points, ip_each })
                }
            };
            sources.push((i, source));
        }
        Ok(Lights { ambient, sources, viewer, overflow })
    }

    /// Whether the scene has any light at all (no lights: each polygon shows its own colour).
    pub fn is_empty(&self) -> bool {
        self.sources.is_empty() && self.ambient == DVec3::ZERO
    }

    /// The model at point `p` with normal `n` (unit for a meaningful answer; see the module
    /// doc), for material `m` (validated) and colour `c`.
    ///
    /// Total on finite input: a zero `n` gets the ambient term alone, a light at `p` itself
    /// gives nothing. Every term is >= 0 for valid materials and lights.
    #[inline]
    pub fn illuminate<T: Tracer>(&self, p: DVec3, n: DVec3, m: &Material, c: DVec3, t: &mut T) -> DVec3 {
        let per_term = self.overflow == Overflow::ClampTerms;
        let limit = |v: DVec3| if per_term { v.min(DVec3::ONE) } else { v };
        let v = self.viewer;

        // Ambient: ka·Ia·C.
        let ka = m.ambient();
        let ambient = limit(ka * self.ambient * c);
        t.emit(|| {
            Step::Light(LightStep::Ambient { ka, ia: self.ambient.to_array(), term: ambient.to_array() })
        });
        let mut sum = ambient;

        for &(light, ref source) in &self.sources {
            // L and Ip towards the point.
            let (l, ip) = match *source {
                Source::Directional { to_light, ip } => (to_light, ip),
                Source::Point { position, ip } => ((position - p).normalize_or_zero(), ip),
                Source::Warn { ref spot, ip } => {
                    let l = (spot.position - p).normalize_or_zero();
                    let f = spot.factor(p, l);
                    t.emit(|| {
                        Step::Light(LightStep::Spot {
                            light,
                            cos_phi: f.cos_phi,
                            exponent: spot.exponent,
                            factor: f.factor,
                            cut: f.cut,
                        })
                    });
                    if f.factor == 0.0 {
                        continue;
                    }
                    (l, ip * f.factor)
                }
                Source::Distributed(ref area) => {
                    let a = area.terms(p, n, v, m, c);
                    let (diffuse, specular) = (limit(a.diffuse), limit(a.specular));
                    t.emit(|| {
                        Step::Light(LightStep::Distributed {
                            light,
                            samples: area.points.len(),
                            lit: a.lit,
                            diffuse: diffuse.to_array(),
                            specular: specular.to_array(),
                        })
                    });
                    sum += diffuse + specular;
                    continue;
                }
            };
            let Some(Reflection { n_dot_l, r, v_dot_r, spec }) = reflect(n, l, v, m.ks, m.n) else {
                t.emit(|| Step::Light(LightStep::Behind { light, n_dot_l: n.dot(l) }));
                continue;
            };
            // Diffuse: Ip·kd·(N·L)·C.
            let diffuse = limit(ip * m.kd * n_dot_l * c);
            t.emit(|| {
                Step::Light(LightStep::Diffuse {
                    light,
                    ip: ip.to_array(),
                    n_dot_l,
                    term: diffuse.to_array(),
                })
            });
            // Specular: Ip·ks·(V·R)^n.
            let specular = limit(ip * spec);
            t.emit(|| {
                Step::Light(LightStep::Specular {
                    light,
                    r: r.to_array(),
                    v_dot_r,
                    term: specular.to_array(),
                })
            });
            sum += diffuse + specular;
        }

        // Sum, kept within the maximum.
        let result = keep(sum, self.overflow);
        t.emit(|| {
            Step::Light(LightStep::Sum {
                raw: sum.to_array(),
                overflow: self.overflow,
                intensity: result.to_array(),
            })
        });
        result
    }
}

/// The sum of the terms kept within 1 as `overflow` says.
#[inline]
pub fn keep(sum: DVec3, overflow: Overflow) -> DVec3 {
    match overflow {
        Overflow::Clamp => sum.clamp(DVec3::ZERO, DVec3::ONE),
        Overflow::Normalise => {
            let top = sum.max_element();
            if top > 1.0 { sum / top } else { sum }
        }
        Overflow::ClampTerms | Overflow::Off => sum,
    }
}

/// The geometry of one light's reflection at a point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reflection {
    /// N·L (> 0).
    pub n_dot_l: f64,
    /// R = 2(N·L)N − L.
    pub r: DVec3,
    /// V·R.
    pub v_dot_r: f64,
    /// ks·(V·R)^n, or 0 where V·R <= 0.
    pub spec: f64,
}

/// The reflection of the light along unit `l` off normal `n` seen from `v`; `None` where
/// N·L <= 0 (the light is behind the surface, or `n` or `l` is zero).
#[inline]
pub fn reflect(n: DVec3, l: DVec3, v: DVec3, ks: f64, exponent: f64) -> Option<Reflection> {
    let n_dot_l = n.dot(l);
    if n_dot_l <= 0.0 {
        return None;
    }
    let r = 2.0 * n_dot_l * n - l;
    let v_dot_r = v.dot(r);
    let spec = if v_dot_r > 0.0 && ks != 0.0 { ks * v_dot_r.powf(exponent) } else { 0.0 };
    Some(Reflection { n_dot_l, r, v_dot_r, spec })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::light::source::Intensity;
    use crate::trace::{NoTrace, Recorder};

    #[test]
    fn ambient_only_is_kd_times_ia() {
        let lights = Lights::new(
            &[Light::Ambient { intensity: Intensity::Grey(0.5) }],
            DVec3::NEG_Z,
            Overflow::Clamp,
            &mut NoTrace,
        )
        .unwrap();
        let m = Material { kd: 0.6, ..Material::default() };
        let i = lights.illuminate(DVec3::ZERO, DVec3::NEG_Z, &m, DVec3::ONE, &mut NoTrace);
        assert!((i - DVec3::splat(0.3)).length() < 1e-15);
    }

    #[test]
    fn non_unit_direction_is_normalised_and_traced() {
        let mut rec = Recorder::new();
        let l =
            [Light::Directional { to_light: DVec3::new(0.0, 0.0, -2.0), intensity: Intensity::Grey(1.0) }];
        let lights = Lights::new(&l, DVec3::NEG_Z, Overflow::Clamp, &mut rec).unwrap();
        assert_eq!(lights.sources[0].1, Source::Directional { to_light: DVec3::NEG_Z, ip: DVec3::ONE });
        assert_eq!(
            rec.steps(),
            &[Step::Light(LightStep::Normalised {
                field: "lights[0].to_light".into(),
                given: [0.0, 0.0, -2.0],
                length: 2.0
            })]
        );
    }

    #[test]
    fn zero_normal_gets_ambient_only() {
        let l = [
            Light::Ambient { intensity: Intensity::Grey(0.2) },
            Light::Directional { to_light: DVec3::NEG_Z, intensity: Intensity::Grey(1.0) },
        ];
        let lights = Lights::new(&l, DVec3::NEG_Z, Overflow::Clamp, &mut NoTrace).unwrap();
        let m = Material { ks: 1.0, n: 0.0, ..Material::default() };
        let i = lights.illuminate(DVec3::ZERO, DVec3::ZERO, &m, DVec3::ONE, &mut NoTrace);
        assert_eq!(i, DVec3::splat(0.2));
    }

    #[test]
    fn normalise_keeps_the_hue_where_clamp_shifts_it() {
        let raw = DVec3::new(1.2, 0.6, 0.3);
        assert_eq!(keep(raw, Overflow::Clamp), DVec3::new(1.0, 0.6, 0.3));
        assert!((keep(raw, Overflow::Normalise) - DVec3::new(1.0, 0.5, 0.25)).length() < 1e-15);
        assert_eq!(keep(raw, Overflow::Off), raw);
    }
}
