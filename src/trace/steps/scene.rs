use serde::{Deserialize, Serialize};

/// Scene preparation and the engine's choices.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum SceneStep {
    /// The automatic method choice ran one of its checks on the scene (see `hidden::auto`): which check,
    /// whether it passed, and why.
    AutoCheck {
        /// Which check: a closed convex solid, or a total depth order.
        check: AutoCheck,
        /// Whether the scene passed it.
        passed: bool,
        /// What decided it: the edge, vertex or pair that failed it, or what was counted when it passed.
        reason: AutoReason,
    },
    /// The automatic method choice chose this method (the cheapest one whose check passed).
    AutoChose {
        /// Back-face removal alone, the painter's sort without splitting, or the z-buffer.
        method: AutoMethod,
    },
    /// The automatic shading choice ran one of its checks on a polygon (see `shade::auto`).
    ShadingCheck {
        /// The polygon's index in the scene.
        polygon: usize,
        /// Which check: flat exact, or Gouraud within the tolerance of Phong.
        check: ShadingCheck,
        /// Whether the polygon passed it.
        passed: bool,
        /// What decided it: what keeps flat from being exact, or Gouraud's largest difference
        /// from Phong (and where it is beyond the tolerance).
        reason: ShadingReason,
    },
    /// The automatic shading choice chose this method for a polygon (the cheapest one whose check passed).
    ShadingChose {
        /// The polygon's index in the scene.
        polygon: usize,
        /// Flat, Gouraud or Phong.
        method: ShadingMethod,
    },
}

/// The checks of the automatic shading choice, in the order it runs them on a polygon.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ShadingCheck {
    /// Flat shading is exact: the same shade as Phong's at every pixel.
    FlatExact,
    /// Gouraud shading stays within the tolerance of Phong's at every pixel.
    GouraudWithin,
}

/// A shading method of the notes (flat, Gouraud or Phong; the automatic shading choice takes them
/// cheapest first). `shade::Method` is this type.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum ShadingMethod {
    /// One intensity per polygon.
    #[default]
    Flat,
    /// Intensities at the vertices, interpolated.
    Gouraud,
    /// Normals interpolated, the model at every pixel.
    Phong,
}

impl ShadingMethod {
    /// Every method, in the notes' order.
    pub const ALL: [ShadingMethod; 3] = [ShadingMethod::Flat, ShadingMethod::Gouraud, ShadingMethod::Phong];

    /// The method's name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ShadingMethod::Flat => "flat",
            ShadingMethod::Gouraud => "gouraud",
            ShadingMethod::Phong => "phong",
        }
    }

    /// The method of a command-line name.
    pub fn from_name(name: &str) -> Option<ShadingMethod> {
        ShadingMethod::ALL.into_iter().find(|m| m.name() == name)
    }
}

/// Why a check of the automatic shading choice passed or failed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum ShadingReason {
    /// The polygon covers no pixel (edge-on, culled, or off the viewport): nothing to shade.
    NoPixels,
    /// The scene has no lights: shading only interpolates the colours (no lighting pass).
    Unlit,
    /// The vertex colours differ (flat shows their mean, Phong interpolates them).
    VertexColours,
    /// A light that is not directional (its direction changes over the polygon).
    NotDirectional {
        /// The light's index in the scene.
        light: usize,
    },
    /// The material has a specular term.
    Specular {
        /// Its ks.
        ks: f64,
    },
    /// A vertex normal differs from the plane's normal (a curved surface's facet).
    CurvedNormal {
        /// The vertex.
        vertex: usize,
        /// The angle between the two, in degrees.
        degrees: f64,
    },
    /// Planar normals, one colour, directional lights only, viewer at infinity, no specular:
    /// the model's every input is the same at every pixel.
    Exact,
    /// Gouraud and Phong compared at every pixel of the polygon: the largest difference (the
    /// largest over channels) is within the tolerance.
    Within {
        /// The largest difference.
        max_error: f64,
        /// The pixels compared.
        pixels: u64,
    },
    /// At this pixel Gouraud differs from Phong by more than the tolerance.
    Beyond {
        /// The pixel's column.
        x: u32,
        /// Its row.
        y: u32,
        /// The difference (the largest over channels).
        error: f64,
    },
}

/// The checks of the automatic method choice, in the order it runs them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum AutoCheck {
    /// One closed convex solid with its back faces removed: the front faces cannot overlap.
    ConvexSolid,
    /// The depth order is total: no two polygons overlap both on the screen and in depth.
    DepthOrder,
}

/// The methods the automatic method choice chooses between, cheapest first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum AutoMethod {
    /// Back-face removal alone: the front faces painted, no depth buffer, no sort.
    BackFaces,
    /// The painter's sort without splitting: painted farthest first, no depth buffer.
    Painter,
    /// The depth buffer.
    ZBuffer,
}

/// Why a check of the automatic method choice passed or failed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum AutoReason {
    /// Back faces are drawn (no culling asked), so they take part in what is visible.
    BackFacesDrawn,
    /// An edge is not shared by exactly two drawn polygons (the solid is not closed).
    OpenEdge {
        /// The edge's first vertex.
        from: [f64; 3],
        /// Its second vertex.
        to: [f64; 3],
    },
    /// Two polygons traverse a shared edge the same way (orientations inconsistent).
    InconsistentEdge {
        /// The edge's first vertex.
        from: [f64; 3],
        /// Its second vertex.
        to: [f64; 3],
    },
    /// A vertex lies on the outer side of a polygon's plane (the solid is not convex).
    NotConvex {
        /// The polygon whose plane is crossed.
        polygon: usize,
        /// The vertex beyond it.
        vertex: [f64; 3],
        /// Its signed distance from the plane (on the side away from the other vertices).
        distance: f64,
    },
    /// The solid is closed and convex: every edge is shared by two polygons traversing it in
    /// opposite directions, and every plane has all vertices on its inner side.
    ClosedConvex {
        /// The edges checked.
        edges: usize,
    },
    /// Two polygons overlap on the screen (bounding boxes) and in depth (z-extents).
    DepthOverlap {
        /// The polygon listed first.
        first: usize,
        /// The other.
        second: usize,
    },
    /// Every pair that overlaps on the screen is separated in depth.
    DepthSeparated {
        /// The pairs whose screen boxes overlap (each found separated in depth).
        pairs: usize,
    },
}
