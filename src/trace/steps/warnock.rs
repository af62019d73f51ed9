use serde::{Deserialize, Serialize};

/// How a polygon's projection lies with respect to an area (notes, Area Subdivision, the four
/// relationships); computed by `geom::classify_rect`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Relation {
    /// It completely encloses the area.
    Surrounding,
    /// It is partly inside and partly outside the area ("overlapping or intersecting"; a case
    /// may write the notes' other word, `Overlapping`).
    #[serde(alias = "Overlapping")]
    Intersecting,
    /// It is completely inside the area ("inside or contained"; or `Inside`).
    #[serde(alias = "Inside")]
    Contained,
    /// It is completely outside the area ("outside or disjoint"; or `Outside`).
    #[serde(alias = "Outside")]
    Disjoint,
}

/// What Warnock's algorithm does with an area (notes, Area Subdivision, the cases).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Decision {
    /// All polygons are disjoint from the area: the background colour.
    AllDisjoint,
    /// Exactly one polygon is intersecting or contained: background, then that polygon
    /// scan-converted within the area.
    OneInside,
    /// Exactly one polygon, surrounding the area, and no other: its colour.
    OneSurrounding,
    /// A surrounding polygon is in front of every other polygon over the whole area.
    SurroundingInFront,
    /// None of the above: the area is split into four.
    Subdivide,
    /// The area is one pixel: the nearest polygon covering its centre.
    PixelCentre,
}

/// Warnock's area subdivision (notes, Area Subdivision (Warnock)). Areas are in pixels,
/// x to the right and y down from the viewport's top-left; polygons are named by their ids.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum WarnockStep {
    /// An area: pixels `x..x + width` by `y..y + height`, at recursion depth `level` (0: the
    /// whole viewport).
    Area {
        /// The column of the area's left pixel.
        x: u32,
        /// The row of its top pixel.
        y: u32,
        /// Its width, pixels.
        width: u32,
        /// Its height, pixels.
        height: u32,
        /// How many subdivisions led to it (0: the whole viewport).
        level: u32,
    },
    /// The relation of one polygon (still in play from the parent area) to this area.
    Classify {
        /// The polygon's id.
        polygon: String,
        /// How its projection lies with respect to the area.
        relation: Relation,
    },
    /// The decision for the area, and the polygon it shows (if one).
    Decide {
        /// Which of the notes' cases applies.
        decision: Decision,
        /// The polygon the area shows, if the case names one (none for the background or a
        /// subdivision).
        polygon: Option<String>,
    },
    /// At one pixel: the depth of each polygon covering its centre (x + 0.5, y + 0.5).
    CentreDepth {
        /// The polygon's id.
        polygon: String,
        /// Its depth at the pixel's centre, by the scene's depth convention.
        z: f64,
    },
}
