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

/// Warnock's area subdivision (notes, Area Subdivision (Warnock)).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum WarnockStep {
    /// An area: pixels `x..x + width` by `y..y + height`, at recursion depth `level` (0: the
    /// whole viewport).
    Area { x: u32, y: u32, width: u32, height: u32, level: u32 },
    /// The relation of one polygon (still in play from the parent area) to this area.
    Classify { polygon: String, relation: Relation },
    /// The decision for the area, and the polygon it shows (if one).
    Decide { decision: Decision, polygon: Option<String> },
    /// At one pixel: the depth of each polygon covering its centre (x + 0.5, y + 0.5).
    CentreDepth { polygon: String, z: f64 },
}
