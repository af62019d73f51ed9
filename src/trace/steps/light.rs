use serde::{Deserialize, Serialize};

/// How the illumination model keeps a pixel within the maximum intensity 1 (notes, Combined
/// Diffuse & Specular Reflections: "we need to take care that any pixel intensity is not
/// crossing the maximum limit").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Overflow {
    /// The sum, per channel, limited to [0, 1] (the default; docs/scenes.md).
    #[default]
    Clamp,
    /// The notes' "set the maximum limit to each term": each term (ambient, and each light's
    /// diffuse and specular) limited to 1 per channel, the sum left as it comes — it can still
    /// pass 1 when several terms add up, which is why the default clamps the sum.
    ClampTerms,
    /// The notes' "normalization procedure": a colour whose largest channel passes 1 is divided
    /// by that channel, so the hue is kept where a clamp would shift it.
    Normalise,
    /// The raw sum (for measurements).
    Off,
}

/// Why a Warn spotlight gives no light at a point although cos φ > 0.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SpotCut {
    /// The angle φ from the central direction is larger than the cone's half-angle.
    Cone,
    /// The point is outside the flaps.
    Flaps,
}

/// The illumination model (notes, Illumination Models): for a point with unit normal N seen
/// from V, per channel, I = ka·Ia·C + Σ Ip·(kd·(N·L)·C + ks·(V·R)^n), each term of each light.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum LightStep {
    /// A normal or direction of the input that was not of unit length, now divided by its length.
    Normalised {
        /// The field, as in an error (`lights[1].direction`, `polygons[0].normals[2]`).
        field: String,
        /// The vector as given.
        given: [f64; 3],
        /// Its length.
        length: f64,
    },
    /// The ambient term ka·Ia·C (the notes' I = kd·Ia when ka is left out).
    Ambient {
        /// The ambient coefficient used.
        ka: f64,
        /// The sum of the scene's ambient intensities.
        ia: [f64; 3],
        /// ka·Ia·C.
        term: [f64; 3],
    },
    /// The Warn model: the spotlight's intensity towards the point is Ip·factor with
    /// factor = cos^exponent φ (0 where cos φ <= 0, or outside the cone or the flaps).
    Spot {
        /// The light's index in the scene's list.
        light: usize,
        /// cos φ, φ the angle between the central direction and the ray to the point.
        cos_phi: f64,
        /// The exponent n of cos^n φ.
        exponent: f64,
        /// cos^n φ, or 0.
        factor: f64,
        /// What cut the light off, if anything other than cos φ <= 0.
        cut: Option<SpotCut>,
    },
    /// N·L <= 0: the light is behind the surface, no diffuse and no specular term.
    Behind {
        /// The light's index.
        light: usize,
        /// N·L.
        n_dot_l: f64,
    },
    /// The diffuse term Ip·kd·(N·L)·C.
    Diffuse {
        /// The light's index.
        light: usize,
        /// The light's intensity towards the point (after the Warn factor).
        ip: [f64; 3],
        /// N·L.
        n_dot_l: f64,
        /// Ip·kd·(N·L)·C.
        term: [f64; 3],
    },
    /// The specular term Ip·ks·(V·R)^n with R = 2(N·L)N − L (0 where V·R <= 0).
    Specular {
        /// The light's index.
        light: usize,
        /// The reflection direction R.
        r: [f64; 3],
        /// V·R = cos φ.
        v_dot_r: f64,
        /// Ip·ks·(V·R)^n.
        term: [f64; 3],
    },
    /// A distributed light: the sum over its samples, each a point source of Ip / samples.
    Distributed {
        /// The light's index.
        light: usize,
        /// The number of samples.
        samples: usize,
        /// How many of them are in front of the surface (N·L > 0).
        lit: usize,
        /// The diffuse terms summed.
        diffuse: [f64; 3],
        /// The specular terms summed.
        specular: [f64; 3],
    },
    /// The sum of the terms and the intensity kept within the maximum.
    Sum {
        /// The terms added up.
        raw: [f64; 3],
        /// How the sum was kept within 1.
        overflow: Overflow,
        /// The result.
        intensity: [f64; 3],
    },
}
