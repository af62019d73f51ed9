//! The polygons a render draws, each prepared once: the first step of the render pipeline
//! ([`crate::render()`]). Back faces are removed when culling is asked, polygons seen edge-on
//! (no depth plane) are set aside, and each polygon drawn keeps its depth plane and, once a
//! method first asks for it, its outline. Every method and the pipeline's answer borrow this
//! one value, so none recomputes what depends on the polygon alone.
//!
//! A value of one render, not a cache on the [`Scene`]: code that edits `scene.polygons` (an
//! animation's frames, a test's mutations) cannot leave it stale.

use std::cell::OnceCell;

use glam::DVec3;

use crate::hidden::backface;
use crate::hidden::frame::PolygonCounts;
use crate::raster::{DepthPlane, Outline};
use crate::scene::Scene;
use crate::trace::{Facing, Tracer};

/// One polygon a render draws, prepared.
#[derive(Debug, Clone)]
pub struct DrawnPolygon<'s> {
    /// Its index in the scene.
    pub index: usize,
    /// Its vertices (x right, y down, z depth).
    pub vertices: &'s [DVec3],
    /// Its plane's depth over the screen: every polygon drawn has one.
    pub depth: DepthPlane,
    /// Made when first asked (boxed: the fast path's triangles never ask, and keep the list
    /// small).
    outline: OnceCell<Box<Outline>>,
}

impl<'s> DrawnPolygon<'s> {
    /// Polygon `index` of `scene` prepared, or why it is not drawn: a back face (when
    /// `cull_back_faces`; the test traced into `t`), or edge-on (no depth plane). The one
    /// decision of the first step: [`Drawn::new`] makes it of every polygon, and the z-buffer's
    /// fast path in its own one pass over the scene, into its tiles.
    pub fn prepare<T: Tracer>(
        scene: &'s Scene,
        index: usize,
        cull_back_faces: bool,
        t: &mut T,
    ) -> Fate<DrawnPolygon<'s>> {
        if cull_back_faces && backface::facing(scene, index, t) == Facing::Back {
            return Fate::Culled;
        }
        let vertices = &scene.polygons[index].vertices;
        match DepthPlane::from_vertices(vertices) {
            Some(depth) => Fate::Drawn(DrawnPolygon { index, vertices, depth, outline: OnceCell::new() }),
            None => Fate::EdgeOn,
        }
    }

    /// Its outline on the screen, made on the first call.
    pub fn outline(&self) -> &Outline {
        self.outline.get_or_init(|| Box::new(Outline::new(self.vertices)))
    }

    /// Its outline, for a caller that keeps the outline and not the polygon (the fast path's
    /// tiles): the one made, moved out, or made now.
    pub fn into_outline(self) -> Outline {
        self.outline.into_inner().map_or_else(|| Outline::new(self.vertices), |o| *o)
    }
}

/// What the first step did with one polygon of the scene: drawn (`P`, the polygon prepared or a
/// reference to it), culled or edge-on.
#[derive(Debug, Clone, Copy)]
pub enum Fate<P> {
    /// Drawn, prepared.
    Drawn(P),
    /// Removed as a back face.
    Culled,
    /// Seen edge-on: no area on the screen, not drawn.
    EdgeOn,
}

/// `Drawn::places` for a culled polygon.
const CULLED: u32 = u32::MAX;
/// `Drawn::places` for an edge-on polygon.
const EDGE_ON: u32 = u32::MAX - 1;

/// The polygons a render draws, in scene order, with the counts of the rest.
#[derive(Debug, Clone)]
pub struct Drawn<'s> {
    polygons: Vec<DrawnPolygon<'s>>,
    /// For each polygon of the scene, its place in `polygons`, or [`CULLED`] or [`EDGE_ON`].
    places: Vec<u32>,
    counts: PolygonCounts,
    cull_back_faces: bool,
}

impl<'s> Drawn<'s> {
    /// The polygons of `scene` drawn: not removed as back faces (each test traced into `t`
    /// when `cull_back_faces`), not edge-on, each with its depth plane.
    pub fn new<T: Tracer>(scene: &'s Scene, cull_back_faces: bool, t: &mut T) -> Drawn<'s> {
        let n = scene.polygons.len();
        let mut counts = PolygonCounts { polygons: n as u64, ..PolygonCounts::default() };
        let mut polygons = Vec::with_capacity(n);
        let mut places = Vec::with_capacity(n);
        for index in 0..n {
            let fate = DrawnPolygon::prepare(scene, index, cull_back_faces, t);
            counts.count(&fate);
            places.push(match fate {
                Fate::Drawn(polygon) => {
                    polygons.push(polygon);
                    polygons.len() as u32 - 1
                }
                Fate::Culled => CULLED,
                Fate::EdgeOn => EDGE_ON,
            });
        }
        Drawn { polygons, places, counts, cull_back_faces }
    }

    /// The polygons drawn, in scene order.
    pub fn polygons(&self) -> &[DrawnPolygon<'s>] {
        &self.polygons
    }

    /// Polygon `index` of the scene, when it is drawn.
    pub fn get(&self, index: usize) -> Option<&DrawnPolygon<'s>> {
        self.polygons.get(*self.places.get(index)? as usize)
    }

    /// What became of polygon `index` of the scene.
    ///
    /// # Panics
    ///
    /// When `index` is not a polygon of the scene.
    pub fn fate(&self, index: usize) -> Fate<&DrawnPolygon<'s>> {
        match self.places[index] {
            CULLED => Fate::Culled,
            EDGE_ON => Fate::EdgeOn,
            place => Fate::Drawn(&self.polygons[place as usize]),
        }
    }

    /// The polygons of the scene, those culled and those edge-on.
    pub fn counts(&self) -> PolygonCounts {
        self.counts
    }

    /// Whether back faces were removed.
    pub fn culls_back_faces(&self) -> bool {
        self.cull_back_faces
    }
}

impl PolygonCounts {
    /// Counts one polygon's fate: culled or edge-on (every fate is one of the polygons).
    pub(crate) fn count<P>(&mut self, fate: &Fate<P>) {
        match fate {
            Fate::Drawn(_) => {}
            Fate::Culled => self.culled += 1,
            Fate::EdgeOn => self.edge_on += 1,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{DepthConvention, SceneSpec};
    use crate::trace::NoTrace;

    #[test]
    fn each_polygon_is_drawn_culled_or_edge_on_and_its_outline_made_once() {
        // Counter-clockwise as seen on the y-down screen: a front face to the default viewer.
        let front = [[1.0, 1.0], [1.0, 5.0], [5.0, 1.0]].map(|[x, y]| DVec3::new(x, y, 1.0)).to_vec();
        let back: Vec<DVec3> = front.iter().rev().copied().collect();
        let edge_on = vec![DVec3::new(2.0, 0.0, 0.0), DVec3::new(2.0, 4.0, 0.0), DVec3::new(2.0, 0.0, 4.0)];
        let spec = SceneSpec::from_polygons(8, 8, DepthConvention::NearIsSmall, [front, back, edge_on]);
        let scene = Scene::from_spec(&spec).unwrap();

        let culled = Drawn::new(&scene, true, &mut NoTrace);
        assert_eq!(culled.counts(), PolygonCounts { polygons: 3, culled: 2, edge_on: 0 });
        assert!(matches!(culled.fate(0), Fate::Drawn(p) if p.index == 0));
        assert!(matches!(culled.fate(1), Fate::Culled));
        assert!(culled.get(1).is_none());

        let all = Drawn::new(&scene, false, &mut NoTrace);
        assert_eq!(all.counts(), PolygonCounts { polygons: 3, culled: 0, edge_on: 1 });
        assert_eq!(all.polygons().iter().map(|p| p.index).collect::<Vec<_>>(), [0, 1]);
        assert!(matches!(all.fate(2), Fate::EdgeOn));
        let p = all.get(1).unwrap();
        let outline = Outline::new(&scene.polygons[1].vertices);
        assert!(p.outline.get().is_none(), "not made before it is asked for");
        assert_eq!(p.clone().into_outline(), outline, "made when moved out unasked");
        assert!(std::ptr::eq(p.outline(), p.outline()), "kept once made");
        assert_eq!(p.clone().into_outline(), outline, "the one kept, moved out");
        assert_eq!(Some(p.depth), DepthPlane::from_vertices(&scene.polygons[1].vertices));
    }
}
