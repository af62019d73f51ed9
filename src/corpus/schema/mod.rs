//! The case reference (`chiaro schema [KIND]`, and docs/cases.md's reference, which is its
//! output): per kind its fields with their types, defaults and meanings, its output's shape, and
//! the steps it can emit. The types, allowed values, output shapes and steps are read from the
//! types' own `Deserialize` (`probe.rs`); the defaults and meanings are the table below, whose
//! field names a test checks against the types', so neither can drift.

mod defaults;
mod probe;
mod render;
mod step_docs;

pub use defaults::defaults_used;
pub use render::{reference, render_kind, render_scene};

/// One field of a case (or of a scene).
#[derive(Debug, Clone, Copy)]
pub struct Field {
    /// As the file writes it.
    pub name: &'static str,
    /// What applies when it is left out; `None`: required.
    pub default: Option<&'static str>,
    /// Whether its default changes what is computed (`chiaro show` lists it when left out).
    pub physics: bool,
    /// What it is, in a few words.
    pub meaning: &'static str,
    /// Its type in words when the type's own would say too much (a scene, `expect`).
    pub shape: Option<&'static str>,
    /// How many levels of its type are opened in its description.
    pub depth: usize,
}

const fn req(name: &'static str, meaning: &'static str) -> Field {
    Field { name, default: None, physics: false, meaning, shape: None, depth: 2 }
}

const fn opt(name: &'static str, default: &'static str, meaning: &'static str) -> Field {
    Field { name, default: Some(default), physics: false, meaning, shape: None, depth: 2 }
}

impl Field {
    /// A default that changes the physics.
    const fn physics(mut self) -> Field {
        self.physics = true;
        self
    }

    /// Its type opened this many levels (a deep one left for `chiaro schema` of its own).
    const fn opened(mut self, depth: usize) -> Field {
        self.depth = depth;
        self
    }

    /// The type written by hand.
    const fn shaped(mut self, shape: &'static str) -> Field {
        self.shape = Some(shape);
        self
    }
}

/// One case kind.
#[derive(Debug, Clone, Copy)]
pub struct Kind {
    /// As the file writes it.
    pub name: &'static str,
    /// What it checks.
    pub what: &'static str,
    /// Its folder in the corpus.
    pub corpus: &'static str,
    /// Its fields, in the order of the type.
    pub fields: &'static [Field],
    /// What its output is.
    pub output: &'static str,
    /// The step families it emits (`Step`'s variants): a test checks that they are the ones
    /// its corpus cases emit.
    pub steps: &'static [&'static str],
}

const SOURCE: Field =
    req("source", "where the case comes from: a section of the notes, or \"hand calculation: ..\"");
const TOLERANCE: Field =
    opt("tolerance", "rtol 1e-9, atol 1e-15", "|got − expected| ≤ atol + rtol·|expected|");
const EXPECT: Field = req("expect", "what the run must give: at least one of output, steps, error")
    .shaped("(output: .., steps: Exact([..]) | Prefix([..]) | Contains([..]), error: text)");
const SCENE: Field = req("scene", "the scene, screen space unless it has a camera")
    .shaped("a scene (`chiaro schema Scene`, \"A scene\" below)");
const CULL: Field = opt("cull_back_faces", "false", "remove back faces (N·V ≤ 0) first").physics();
const WHITE: Field = opt("white", "C", "the white point").physics();
const MODEL_VALUES: Field =
    req("values", "the colour in the model's letter order (HLS is H, L, S), hue in degrees");

/// Every case kind, in the order of [`super::Case`].
pub const KINDS: &[Kind] = &[
    Kind {
        name: "Illuminate",
        what: "the illumination model at a list of points",
        corpus: "light/",
        fields: &[
            SOURCE,
            TOLERANCE,
            req("lights", "the light sources; light 0 is the first (an ambient light counts)"),
            opt("viewer", "(0, 0, -1)", "the unit vector towards the viewer").physics(),
            opt("overflow", "Clamp", "how a sum over 1 is kept within 1").physics(),
            opt("material", "kd = 1, ks = 0, n = 1, ka = kd", "the surface's coefficients").physics(),
            opt("colour", "(1, 1, 1), white", "the surface's colour C").physics(),
            req("points", "where the model is evaluated: a point and its normal (normalised if not unit)"),
            EXPECT,
        ],
        output: "one intensity (r, g, b) per point",
        steps: &["Light"],
    },
    Kind {
        name: "ColourConvert",
        what: "a colour converted between two models through RGB",
        corpus: "colour/",
        fields: &[
            SOURCE,
            TOLERANCE,
            req("from", "the model of `values`"),
            req("to", "the model of the output"),
            req("values", "the colour in `from`'s letter order (HLS is H, L, S), hue in degrees"),
            EXPECT,
        ],
        output: "the colour in `to`'s letter order",
        steps: &["Colour"],
    },
    Kind {
        name: "ColourComplement",
        what: "the complement of a colour in its own model",
        corpus: "colour/",
        fields: &[
            SOURCE,
            TOLERANCE,
            req("model", "the model of `values` and of the output"),
            MODEL_VALUES,
            EXPECT,
        ],
        output: "the complement, in the model's letter order",
        steps: &["Colour"],
    },
    Kind {
        name: "ColourMix",
        what: "a tint, shade or tone of a pure hue",
        corpus: "colour/hsv/",
        fields: &[
            SOURCE,
            TOLERANCE,
            req("kind", "tint (white only), shade (black only) or tone (both)"),
            req("hue", "the pure hue, degrees"),
            opt("white", "0", "the amount of white added, in [0, 1]").physics(),
            opt("black", "0", "the amount of black added, in [0, 1]").physics(),
            EXPECT,
        ],
        output: "the colour in HSV and RGB, and the notes' name for it",
        steps: &["Colour"],
    },
    Kind {
        name: "ColourName",
        what: "the notes' name for a colour",
        corpus: "colour/",
        fields: &[SOURCE, TOLERANCE, req("model", "the model of `values`"), MODEL_VALUES, EXPECT],
        output: "the name",
        steps: &["Colour"],
    },
    Kind {
        name: "CieChromaticity",
        what: "CIE XYZ ↔ xyY",
        corpus: "cie/chromaticity/",
        fields: &[SOURCE, TOLERANCE, req("colour", "the colour, given one way"), EXPECT],
        output: "(x, y, Y) for an `Xyz` colour, (X, Y, Z) for an `Xyy` one",
        steps: &["Cie"],
    },
    Kind {
        name: "CieSpectral",
        what: "the observer's colour-matching functions and spectral chromaticities",
        corpus: "cie/spectral/",
        fields: &[SOURCE, TOLERANCE, req("wavelengths_nm", "the wavelengths, 360–830 nm"), EXPECT],
        output: "per wavelength: x̄, ȳ, z̄ and the chromaticity (x, y)",
        steps: &[],
    },
    Kind {
        name: "CieDominant",
        what: "dominant (or complementary) wavelength and excitation purity",
        corpus: "cie/dominant/",
        fields: &[SOURCE, TOLERANCE, req("colour", "the colour's chromaticity (x, y)"), WHITE, EXPECT],
        output: "the kind of answer, the wavelength (None for the white) and the purity",
        steps: &["Cie"],
    },
    Kind {
        name: "CieLight",
        what: "hue, saturation and brightness of an XYZ colour",
        corpus: "cie/light/",
        fields: &[SOURCE, TOLERANCE, req("xyz", "the colour's X, Y, Z"), WHITE, EXPECT],
        output: "hue (a dominant or complementary wavelength), saturation (purity), brightness (Y)",
        steps: &["Cie"],
    },
    Kind {
        name: "CieComplement",
        what: "the complement of a colour through the white point",
        corpus: "cie/complement/",
        fields: &[SOURCE, TOLERANCE, req("colour", "the colour's chromaticity (x, y)"), WHITE, EXPECT],
        output: "the complement on the boundary, its wavelength (None on the purple line), and the \
                 fractions of X + Y + Z of the colour and its complement that mix to white",
        steps: &["Cie"],
    },
    Kind {
        name: "CieGamut",
        what: "a gamut triangle and points in or out of it",
        corpus: "cie/gamut/",
        fields: &[
            SOURCE,
            TOLERANCE,
            req("primaries", "the notes' table's primaries, or any three chromaticities"),
            opt("points", "none", "chromaticities to test"),
            EXPECT,
        ],
        output: "the primaries (red, green, blue), the triangle's area, and per point whether it is inside",
        steps: &["Cie"],
    },
    Kind {
        name: "CieMix",
        what: "the proportions of two colours on their mixing line",
        corpus: "cie/mix/",
        fields: &[
            SOURCE,
            TOLERANCE,
            req("a", "colour A's chromaticity"),
            req("b", "colour B's chromaticity"),
            req("point", "the mixture, on the segment from A to B"),
            EXPECT,
        ],
        output: "the fractions of X + Y + Z of A and of B",
        steps: &["Cie"],
    },
    Kind {
        name: "CieRgbSystem",
        what: "an RGB system's RGB → XYZ matrix and back",
        corpus: "cie/rgb-system/",
        fields: &[
            SOURCE,
            TOLERANCE,
            req("system", "NTSC (Illuminant C) or CIE RGB (white E)"),
            opt("xyz", "none", "XYZ colours to take into the system's RGB"),
            EXPECT,
        ],
        output: "the RGB → XYZ matrix row by row, and each XYZ colour in RGB, in or out of gamut",
        steps: &["Cie"],
    },
    Kind {
        name: "Motion",
        what: "objects with motions at given times",
        corpus: "motion/",
        fields: &[
            SOURCE,
            TOLERANCE,
            req("objects", "the objects: a name, a rest pivot and a motion (none: at rest)").opened(1),
            req("times", "the times, seconds, in any order"),
            EXPECT,
        ],
        output: "one frame per time: the time and each object's pose (position, rotation in degrees)",
        steps: &["Motion"],
    },
    Kind {
        name: "MotionPeriod",
        what: "a physical motion's period of oscillation",
        corpus: "motion/period/",
        fields: &[
            SOURCE,
            TOLERANCE,
            req("motion", "the physical motion: mass, start, forces, integrator and step"),
            opt("pivot", "(0, 0, 0)", "the rest pivot (the start when the motion gives no position)")
                .physics(),
            req("axis", "0, 1 or 2 for x, y, z"),
            req("until", "how long to run, seconds"),
            EXPECT,
        ],
        output: "the period, and the number of maxima it was measured from",
        steps: &["Motion"],
    },
    Kind {
        name: "VertexNormal",
        what: "the normal at a vertex shared by polygons",
        corpus: "shade/vertex-normal/",
        fields: &[
            SOURCE,
            TOLERANCE,
            req("normals", "the normals of the polygons sharing the vertex"),
            EXPECT,
        ],
        output: "N_V, the unit average of the unit normals",
        steps: &["Light", "Shade"],
    },
    Kind {
        name: "GouraudSpan",
        what: "one Gouraud span",
        corpus: "shade/gouraud/",
        fields: &[
            SOURCE,
            TOLERANCE,
            req("sampling", "Notes: integer x from floor(A_x) + 1; Centres: pixel centres x + 0.5"),
            req("a", "(A_x, A_s): the span's left end and its shade"),
            req("b", "(B_x, B_s): the right end"),
            EXPECT,
        ],
        output: "(x, shade) for every pixel of the span",
        steps: &["Shade"],
    },
    Kind {
        name: "PhongEdge",
        what: "a normal interpolated down an edge",
        corpus: "shade/phong/",
        fields: &[
            SOURCE,
            TOLERANCE,
            req("n1", "the normal at vertex 1"),
            req("y1", "vertex 1's y"),
            req("n2", "the normal at vertex 2"),
            req("y2", "vertex 2's y"),
            req("rows", "the rows, increasing, sampled at y = row + 0.5"),
            EXPECT,
        ],
        output: "per row: the interpolated normal and its renormalised unit vector",
        steps: &["Shade"],
    },
    Kind {
        name: "Halftone",
        what: "halftone patterns, ordered dither, error diffusion",
        corpus: "halftone/",
        fields: &[
            SOURCE,
            TOLERANCE,
            req("method", "the bilevel method"),
            opt("layout", "Grow", "patterns: a cell per pixel (Grow) or cells tiling the image (SameSize)"),
            req("image", "the grey image: width, height, intensities in [0, 1] row by row from the top"),
            EXPECT,
        ],
        output: "the bilevel image, a string per row from the top, `#` on and `.` off",
        steps: &["Halftone"],
    },
    Kind {
        name: "ZBuffer",
        what: "the depth buffer on a scene",
        corpus: "hidden/zbuffer/",
        fields: &[SOURCE, TOLERANCE, CULL, SCENE, EXPECT],
        output: "per row from the top: the visible polygon's id at each pixel (None: the background), \
                 and the stored depth (inf, or -inf under NearIsLarge, for the background)",
        steps: &["Raster", "BackFace", "Z"],
    },
    Kind {
        name: "BackFace",
        what: "back-face detection on a scene's polygons",
        corpus: "hidden/backface/",
        fields: &[SOURCE, TOLERANCE, SCENE, EXPECT],
        output: "one verdict per polygon, in scene order",
        steps: &["BackFace"],
    },
    Kind {
        name: "Painter",
        what: "the painter's depth sort with splitting",
        corpus: "hidden/painter/",
        fields: &[
            SOURCE,
            TOLERANCE,
            SCENE,
            opt("max_splits", "8n + 16 for n polygons", "the most splits before the sort stops and says so"),
            EXPECT,
        ],
        output: "the picture, a string per row from the top: the id seen at each pixel, `.` for none",
        steps: &["Painter"],
    },
    Kind {
        name: "Warnock",
        what: "Warnock's area subdivision",
        corpus: "hidden/warnock/",
        fields: &[SOURCE, TOLERANCE, SCENE, EXPECT],
        output: "the picture, as the painter's",
        steps: &["Warnock"],
    },
    Kind {
        name: "Auto",
        what: "`--method auto`: the checks, the method chosen, its id buffer",
        corpus: "hidden/auto/",
        fields: &[SOURCE, TOLERANCE, CULL, SCENE, EXPECT],
        output: "the method chosen, and the id buffer as the z-buffer's",
        steps: &["Scene", "Raster", "Z"],
    },
    Kind {
        name: "AutoShading",
        what: "`--shading auto`: the method chosen for each polygon",
        corpus: "shade/auto/",
        fields: &[
            SOURCE,
            TOLERANCE,
            req("within", "E: how far from Phong Gouraud may be"),
            CULL,
            SCENE,
            EXPECT,
        ],
        output: "(polygon id, method) for each polygon, in scene order",
        steps: &["Scene", "Shade"],
    },
];

/// A scene's fields (a scene file, and the `scene` of a case).
pub const SCENE_FIELDS: &[Field] = &[
    req("viewport", "pixels; pixel (i, j) is sampled at its centre (i + 0.5, j + 0.5)"),
    opt("background", "(0, 0, 0), black", "the background colour"),
    opt("depth", "NearIsSmall", "which z is nearer: NearIsSmall (smaller z) or NearIsLarge").physics(),
    opt(
        "viewer",
        "(0, 0, -1) under NearIsSmall, (0, 0, 1) under NearIsLarge",
        "the unit vector towards the viewer",
    )
    .physics(),
    opt("lights", "none: each polygon shows its own colour", "the light sources; light 0 is the first"),
    opt("camera", "none: the coordinates are screen space", "eye, look-at, up and a projection"),
    req("polygons", "the polygons, each simple and planar"),
];

/// A polygon's fields.
pub const POLYGON_FIELDS: &[Field] = &[
    req("id", "a name, unique in the scene (one character in a picture)"),
    opt("colour", "(1, 1, 1), white", "the polygon's colour"),
    opt("colours", "none", "a colour per vertex instead of `colour`"),
    req("vertices", "(x, y, z) in order: x right, y down, z the depth"),
    opt("normals", "the plane's normal", "a normal per vertex").physics(),
    opt("material", "kd = 1, ks = 0, n = 1, ka = kd", "the surface's coefficients").physics(),
];

/// A material's fields (a polygon's `material`, an `Illuminate` case's).
pub(crate) const MATERIAL_FIELDS: &[Field] = &[
    opt("ka", "kd, as in the notes' I = kd·Ia", "the ambient coefficient").physics(),
    opt("kd", "1", "the diffuse coefficient").physics(),
    opt("ks", "0", "the specular coefficient").physics(),
    opt("n", "1", "the specular exponent").physics(),
];

/// The kind named `name` (as a file writes it; any case).
pub fn kind(name: &str) -> Option<&'static Kind> {
    KINDS.iter().find(|k| k.name.eq_ignore_ascii_case(name))
}

#[cfg(test)]
mod tests;
