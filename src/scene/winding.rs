//! Consistent winding of a closed solid: two faces that share an edge must traverse it in
//! opposite directions (each counter-clockwise seen from outside). A face wound the other way
//! has its normal pointing inwards, and back-face culling removes it where it faces the viewer.
//!
//! Found by the vertices as the scene wrote them (`world`), exactly: an edge is the same edge
//! in two faces when its two end points are the same numbers. This is a warning, not an error:
//! an open surface, or a scene drawn without culling, may be wound any way.

use std::collections::HashMap;

use glam::DVec3;

use super::Scene;

/// Two faces that traverse one edge in the same direction.
#[derive(Debug, Clone, PartialEq)]
pub struct SameWayEdge {
    /// The faces, by id, in scene order.
    pub faces: (String, String),
    /// The edge's first end, as both faces traverse it.
    pub from: DVec3,
    /// Its second end.
    pub to: DVec3,
}

fn key(v: DVec3) -> [u64; 3] {
    // +0.0 and −0.0 are one point.
    v.to_array().map(|x| (x + 0.0).to_bits())
}

/// Every edge that two faces traverse the same way (the first pair found for each edge).
pub fn same_way_edges(scene: &Scene) -> Vec<SameWayEdge> {
    let mut first: HashMap<([u64; 3], [u64; 3]), usize> = HashMap::new();
    let mut found = Vec::new();
    for (i, p) in scene.polygons.iter().enumerate() {
        let n = p.world.len();
        for k in 0..n {
            let (a, b) = (p.world[k], p.world[(k + 1) % n]);
            match first.get(&(key(a), key(b))) {
                Some(&j) if j != i => found.push(SameWayEdge {
                    faces: (scene.polygons[j].id.clone(), p.id.clone()),
                    from: a,
                    to: b,
                }),
                Some(_) => {}
                None => {
                    first.insert((key(a), key(b)), i);
                }
            }
        }
    }
    found
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{DepthConvention, SceneSpec};

    /// A tetrahedron, every face counter-clockwise seen from outside (in x right, y down).
    fn tetrahedron(flip_last: bool) -> Scene {
        let (a, b, c, d) = (
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(4.0, 0.0, 0.0),
            DVec3::new(0.0, 4.0, 0.0),
            DVec3::new(0.0, 0.0, 4.0),
        );
        let mut faces = vec![vec![a, c, b], vec![a, b, d], vec![a, d, c], vec![b, c, d]];
        if flip_last {
            faces[3].reverse();
        }
        Scene::from_spec(&SceneSpec::from_polygons(8, 8, DepthConvention::NearIsSmall, faces)).unwrap()
    }

    #[test]
    fn a_consistently_wound_solid_has_no_edge_traversed_the_same_way() {
        assert_eq!(same_way_edges(&tetrahedron(false)), []);
    }

    #[test]
    fn one_face_wound_the_other_way_shares_each_of_its_three_edges_the_same_way() {
        let found = same_way_edges(&tetrahedron(true));
        assert_eq!(found.len(), 3, "{found:?}");
        assert!(found.iter().all(|e| e.faces.1 == "p3"), "{found:?}");
    }
}
