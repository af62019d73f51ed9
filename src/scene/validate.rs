//! Validation: every error names the polygon (by id) and the field.

use glam::DVec3;

use super::SceneError;
use super::spec::{PolygonSpec, SceneSpec};
use super::{Polygon, Scene, Viewport, camera};
use crate::geom::{Plane, bounds, self_intersection, side_tolerance};
use crate::light::source::unit_and_length;
use crate::light::{Emitter, Light, Material};
use crate::raster::DepthPlane;
use crate::value::{Value, to_value};

/// The largest viewport side, in pixels.
pub const MAX_VIEWPORT: u32 = 16384;

/// The most vertices a scene may have, over all its polygons.
pub const MAX_VERTICES: usize = 1_000_000;

/// The largest magnitude of a coordinate (a vertex, a camera's eye or look-at): products of
/// three coordinates (plane equations, areas, volumes) then stay far from f64's overflow at
/// 1.8e308, so no test can mistake an overflow for a degenerate polygon.
pub const MAX_COORDINATE: f64 = 1e50;

/// The largest screen-space x or y of a vertex, in pixels (2^32), of a polygon that reaches
/// the viewport: the rasteriser's fixed-point grid ([`crate::raster::snap`]) holds exactly this
/// far. A vertex beyond it would be moved, changing the polygon's edges on the screen, so such
/// a polygon is refused instead. A polygon whose bounding box misses the viewport is kept
/// wherever it is (moving its vertices towards the screen keeps it off it). A scene without a
/// camera writes screen space; a camera's projection is checked after it is made.
pub const MAX_SCREEN_COORDINATE: f64 = 4_294_967_296.0;

/// The most point sources a scene's lights may add up to (a distributed light counts as its
/// samples): each is evaluated at every lit pixel.
pub const MAX_LIGHT_POINTS: u64 = 16384;

/// The one planarity rule: a polygon is planar when no vertex is further from its plane
/// (Newell's normal through its first vertex) than this fraction of its bounding-box diagonal
/// (and than this absolute distance for polygons smaller than 1). A planar polygon is then
/// taken as that plane: each vertex's depth is moved onto it (`onto_plane`), so the
/// z-buffer, the painter's and Warnock see one polygon.
pub const PLANARITY_TOLERANCE: f64 = 1e-6;

/// Validates a spec into a screen-space scene.
pub fn validate(spec: &SceneSpec) -> Result<Scene, SceneError> {
    let (viewer, planes) = check(spec)?;
    assemble(spec, viewer, spec.polygons.iter().cloned().zip(planes))
}

/// [`validate`] for a spec the caller no longer needs (a file just parsed): its polygons'
/// ids and vertices move into the scene instead of being copied. An error comes with its
/// path in the file ([`SceneError::path_in`]).
pub(crate) fn validate_owned(mut spec: SceneSpec) -> Result<Scene, (SceneError, Option<String>)> {
    let located = |e: SceneError, spec: &SceneSpec| {
        let path = e.path_in(spec);
        (e, path)
    };
    let (viewer, planes) = check(&spec).map_err(|e| located(e, &spec))?;
    let polygons = std::mem::take(&mut spec.polygons);
    assemble(&spec, viewer, polygons.into_iter().zip(planes)).map_err(|e| located(e, &spec))
}

/// Every check, in the order the errors are reported; on success, the unit viewer and each
/// polygon's plane.
fn check(spec: &SceneSpec) -> Result<(DVec3, Vec<Plane>), SceneError> {
    // Non-finite numbers anywhere: a quick walk of the typed spec, then, only when it finds
    // one, the serialised tree to name its field (building that tree for every scene was a
    // large part of a large scene's loading time).
    if has_non_finite(spec)
        && let Some((field, path)) = first_non_finite(&to_value(spec), spec)
    {
        return Err(SceneError::NonFinite { field, path });
    }
    for (field, value) in [("width", spec.viewport.width), ("height", spec.viewport.height)] {
        if value == 0 || value > MAX_VIEWPORT {
            return Err(SceneError::Viewport { field, value });
        }
    }
    check_colour(spec.background, || ("background".to_owned(), "background".to_owned()))?;
    let viewer = unit_and_length(spec.viewer()).ok_or(SceneError::ZeroViewer)?.0;
    check_coordinates(spec)?;
    check_lights(&spec.lights)?;
    if spec.polygons.is_empty() {
        return Err(SceneError::NoPolygons);
    }
    let count = spec.polygons.iter().map(|p| p.vertices.len()).sum::<usize>();
    if count > MAX_VERTICES {
        return Err(SceneError::TooManyVertices { count });
    }
    let mut planes = Vec::with_capacity(spec.polygons.len());
    // A set, not a scan of the earlier polygons: linear in the polygons.
    let mut seen = std::collections::HashSet::with_capacity(spec.polygons.len());
    for (i, p) in spec.polygons.iter().enumerate() {
        if p.id.is_empty() {
            return Err(SceneError::EmptyId { id: format!("#{i}") });
        }
        if !seen.insert(p.id.as_str()) {
            return Err(SceneError::DuplicateId { id: p.id.clone() });
        }
        planes.push(check_polygon(p, i)?);
    }
    Ok((viewer, planes))
}

/// The scene of a checked spec: `polygons` are its polygons (owned) with their planes.
fn assemble(
    spec: &SceneSpec,
    viewer: DVec3,
    polygons: impl Iterator<Item = (PolygonSpec, Plane)>,
) -> Result<Scene, SceneError> {
    let mut scene = Scene {
        viewport: spec.viewport,
        background: spec.background,
        depth: spec.depth,
        viewer,
        lights: spec.lights.clone(),
        camera: spec.camera.clone(),
        polygons: polygons.map(|(p, plane)| polygon(p, plane)).collect(),
    };
    if let Some(cam) = &spec.camera {
        camera::project(&mut scene, cam)?;
        for p in &scene.polygons {
            if let Some((j, k, value)) = off_screen_range(&p.vertices, scene.viewport) {
                let field = format!("polygon {:?}: vertices[{j}][{k}], as the camera projects it", p.id);
                return Err(SceneError::OffScreenRange { field, path: None, value });
            }
        }
    }
    Ok(scene)
}

/// Every coordinate (vertices, the camera's eye and look-at) within ±[`MAX_COORDINATE`].
fn check_coordinates(spec: &SceneSpec) -> Result<(), SceneError> {
    let beyond = |v: &DVec3| v.to_array().into_iter().position(|c| c.abs() > MAX_COORDINATE);
    let too_large =
        |field: String, path: String, v: &DVec3, k: usize| SceneError::TooLarge { field, path, value: v[k] };
    if let Some(cam) = &spec.camera {
        for (name, v) in [("eye", &cam.eye), ("look_at", &cam.look_at)] {
            if let Some(k) = beyond(v) {
                let field = format!("camera.{name}[{k}]");
                return Err(too_large(field.clone(), field, v, k));
            }
        }
    }
    for (i, p) in spec.polygons.iter().enumerate() {
        for (j, v) in p.vertices.iter().enumerate() {
            if let Some(k) = beyond(v) {
                let field = format!("polygon {:?}: vertices[{j}][{k}]", p.id);
                return Err(too_large(field, format!("polygons[{i}].vertices[{j}][{k}]"), v, k));
            }
        }
    }
    if spec.camera.is_none() {
        for (i, p) in spec.polygons.iter().enumerate() {
            if let Some((j, k, value)) = off_screen_range(&p.vertices, spec.viewport) {
                return Err(SceneError::OffScreenRange {
                    field: format!("polygon {:?}: vertices[{j}][{k}]", p.id),
                    path: Some(format!("polygons[{i}].vertices[{j}][{k}]")),
                    value,
                });
            }
        }
    }
    Ok(())
}

/// The first screen-space x or y beyond [`MAX_SCREEN_COORDINATE`] of a polygon whose bounding
/// box meets the viewport: (vertex, axis, value).
fn off_screen_range(vertices: &[DVec3], viewport: Viewport) -> Option<(usize, usize, f64)> {
    let beyond = vertices
        .iter()
        .enumerate()
        .find_map(|(j, v)| (0..2).find(|&k| v[k].abs() > MAX_SCREEN_COORDINATE).map(|k| (j, k, v[k])))?;
    let (lo, hi) = bounds(vertices)?;
    let meets =
        lo.x <= f64::from(viewport.width) && hi.x >= 0.0 && lo.y <= f64::from(viewport.height) && hi.y >= 0.0;
    meets.then_some(beyond)
}

/// Every light usable by the model, whether or not this run shades (a scene is valid or not
/// whatever the flags), and their samples within [`MAX_LIGHT_POINTS`] in all.
fn check_lights(lights: &[Light]) -> Result<(), SceneError> {
    let mut points = 0u64;
    for (i, light) in lights.iter().enumerate() {
        light.validate().map_err(|e| SceneError::Light(e.within(&format!("lights[{i}]"))))?;
        points += match light {
            Light::Ambient { .. } => 0,
            Light::Distributed {
                emitter: Emitter::Rectangle { samples, .. } | Emitter::Disc { samples, .. },
                ..
            } => u64::from(samples.0) * u64::from(samples.1),
            _ => 1,
        };
    }
    if points > MAX_LIGHT_POINTS {
        return Err(SceneError::TooManyLightPoints { count: points });
    }
    Ok(())
}

/// Checks one polygon; its plane (Newell) when it is valid.
fn check_polygon(p: &PolygonSpec, index: usize) -> Result<Plane, SceneError> {
    let id = || p.id.clone();
    let n = p.vertices.len();
    let distinct = distinct_vertices(&p.vertices);
    if distinct < 3 {
        return Err(SceneError::TooFewVertices { id: id(), distinct });
    }
    if let Some(meet) = self_intersection(&p.vertices) {
        return Err(SceneError::SelfIntersecting { id: id(), first: meet.first, second: meet.second });
    }
    let plane = Plane::newell(&p.vertices).ok_or_else(|| no_area(p))?;
    check_planar(&p.id, &p.vertices, &plane)?;

    let field = |name: String| (format!("polygon {:?}: {name}", p.id), format!("polygons[{index}].{name}"));
    match (&p.colour, &p.colours) {
        (Some(_), Some(_)) => return Err(SceneError::TwoColours { id: id() }),
        (Some(c), None) => check_colour(*c, || field("colour".to_owned()))?,
        (None, Some(cs)) => {
            if cs.len() != n {
                return Err(SceneError::Count { id: id(), field: "colours", got: cs.len(), want: n });
            }
            for (k, c) in cs.iter().enumerate() {
                check_colour(*c, || field(format!("colours[{k}]")))?;
            }
        }
        (None, None) => {}
    }
    if let Some(normals) = &p.normals {
        if normals.len() != n {
            return Err(SceneError::Count { id: id(), field: "normals", got: normals.len(), want: n });
        }
        if let Some(index) = normals.iter().position(|v| *v == DVec3::ZERO) {
            return Err(SceneError::ZeroNormal { id: id(), index });
        }
    }
    if let Some(m) = &p.material {
        for (field, value) in [("ka", m.ka.unwrap_or(0.0)), ("kd", m.kd), ("ks", m.ks), ("n", m.n)] {
            if value < 0.0 {
                return Err(SceneError::NegativeMaterial { id: id(), field, value });
            }
        }
    }
    Ok(plane)
}

/// The number of different vertices (-0 counted as 0), by their bits: by comparing every pair
/// for a few vertices (no allocation for a triangle), by a set for more (linear, where a scan
/// of the earlier vertices is quadratic in a polygon's vertices).
fn distinct_vertices(vertices: &[DVec3]) -> usize {
    let key = |v: &DVec3| (*v + DVec3::ZERO).to_array().map(f64::to_bits);
    if vertices.len() <= 8 {
        let mut seen = [[0u64; 3]; 8];
        let mut count = 0;
        for v in vertices {
            let k = key(v);
            if !seen[..count].contains(&k) {
                seen[count] = k;
                count += 1;
            }
        }
        return count;
    }
    vertices.iter().map(key).collect::<std::collections::HashSet<_>>().len()
}

/// Why a polygon of at least three distinct vertices has no Newell plane: its vertices are
/// collinear, or (not collinear) the signed areas of its parts cancel, as a bow-tie's do.
fn no_area(p: &PolygonSpec) -> SceneError {
    let id = p.id.clone();
    let a = p.vertices[0];
    let far = p
        .vertices
        .iter()
        .copied()
        .max_by(|u, v| (*u - a).length_squared().total_cmp(&(*v - a).length_squared()));
    let Some(b) = far else { return SceneError::Collinear { id } };
    let ab = b - a;
    // Collinear: every vertex within round-off of the line through a and its farthest vertex.
    let tolerance = 1e-12 * ab.length_squared();
    let collinear = p.vertices.iter().all(|&v| (v - a).cross(ab).length() <= tolerance);
    if collinear { SceneError::Collinear { id } } else { SceneError::AreasCancel { id } }
}

/// A checked polygon with its defaults filled: one colour per vertex (the polygon's colour,
/// or white when it gives none), its vertices on its plane.
fn polygon(p: PolygonSpec, plane: Plane) -> Polygon {
    let n = p.vertices.len();
    let world = p.vertices.clone();
    let mut vertices = p.vertices;
    let plane = onto_plane(&mut vertices).unwrap_or(plane);
    Polygon {
        colours: match (p.colour, p.colours) {
            (Some(c), _) => vec![c; n],
            (None, Some(cs)) => cs,
            (None, None) => vec![DVec3::ONE; n],
        },
        world,
        id: p.id,
        vertices,
        normals: p.normals,
        material: p.material,
        plane,
    }
}

/// Moves each vertex's depth z onto the polygon's plane at its (x, y), the plane every method
/// takes depths from ([`DepthPlane::from_vertices`]): the outline on the screen is unchanged,
/// and a vertex moves by at most the planarity tolerance over the plane's slope. So the
/// painter's tests on the vertices and the z-buffer's and Warnock's depths on the plane agree
/// about a polygon that is planar only within the tolerance. Returns the plane of the moved
/// vertices; `None` (nothing moved) for a polygon edge-on to the screen. A polygon planar up
/// to rounding ([`side_tolerance`]) is left as it is, so vertices that polygons share stay
/// equal (a closed solid stays closed).
pub(crate) fn onto_plane(vertices: &mut [DVec3]) -> Option<Plane> {
    let depth = DepthPlane::from_vertices(vertices)?;
    let plane = Plane::newell(vertices)?;
    let scale = vertices.iter().fold(0.0f64, |m, v| m.max(v.abs().max_element()));
    if vertices.iter().all(|&v| plane.signed_distance(v).abs() <= side_tolerance(scale)) {
        return Some(plane);
    }
    for v in vertices.iter_mut() {
        v.z = depth.at(v.x, v.y);
    }
    Plane::newell(vertices)
}

/// Checks that every vertex lies on the plane within [`PLANARITY_TOLERANCE`].
pub(super) fn check_planar(id: &str, vertices: &[DVec3], plane: &Plane) -> Result<(), SceneError> {
    let (lo, hi) = bounds(vertices).unwrap_or_default();
    let tolerance = PLANARITY_TOLERANCE * (hi - lo).length().max(1.0);
    for (vertex, v) in vertices.iter().enumerate() {
        let distance = plane.signed_distance(*v).abs();
        if distance > tolerance {
            return Err(SceneError::NonPlanar { id: id.to_owned(), vertex, distance, tolerance });
        }
    }
    Ok(())
}

/// Checks that each component of `c` is in [0, 1]; `field` names it (as a message and as a
/// path), formatted only for an error.
fn check_colour(c: DVec3, field: impl FnOnce() -> (String, String)) -> Result<(), SceneError> {
    match c.to_array().into_iter().find(|v| !(0.0..=1.0).contains(v)) {
        Some(value) => {
            let (field, path) = field();
            Err(SceneError::ColourRange { field, path, value })
        }
        None => Ok(()),
    }
}

/// Whether any number in the spec is NaN or infinite. The polygons, the bulk of a large scene,
/// are walked as typed values (destructured in full, so a new field does not compile until it
/// is checked here); the few lights and the camera through their serialised trees.
fn has_non_finite(spec: &SceneSpec) -> bool {
    let SceneSpec {
        viewport: Viewport { width: _, height: _ },
        background,
        depth: _,
        viewer,
        lights,
        camera,
        polygons,
    } = spec;
    !background.is_finite()
        || viewer.is_some_and(|v| !v.is_finite())
        || find_non_finite(&to_value(lights)).is_some()
        || find_non_finite(&to_value(camera)).is_some()
        || polygons.iter().any(polygon_has_non_finite)
}

fn polygon_has_non_finite(p: &PolygonSpec) -> bool {
    let PolygonSpec { id: _, colour, colours, vertices, normals, material } = p;
    let any = |vs: &[DVec3]| vs.iter().any(|v| !v.is_finite());
    any(vertices)
        || any(colour.as_slice())
        || colours.as_deref().is_some_and(any)
        || normals.as_deref().is_some_and(any)
        || material.is_some_and(|Material { ka, kd, ks, n }| {
            ![ka.unwrap_or(0.0), kd, ks, n].iter().all(|x| x.is_finite())
        })
}

/// The path of the first non-finite number in a serialised spec, as a message writes it
/// (`polygons[i]` as the polygon's id) and as the file does.
fn first_non_finite(value: &Value, spec: &SceneSpec) -> Option<(String, String)> {
    let mut parts = find_non_finite(value)?;
    parts.reverse();
    let mut path = String::new();
    for part in parts {
        match part {
            Part::Index(i) => path.push_str(&format!("[{i}]")),
            Part::Field(k) if path.is_empty() => path.push_str(k),
            Part::Field(k) => path.push_str(&format!(".{k}")),
        }
    }
    if let Some(rest) = path.strip_prefix("polygons[") {
        let (index, tail) = rest.split_once(']')?;
        let id = index.parse::<usize>().ok().and_then(|i| spec.polygons.get(i)).map(|p| p.id.as_str());
        let tail = tail.trim_start_matches('.');
        return Some((format!("polygon {:?}: {tail}", id.unwrap_or(index)), path.clone()));
    }
    Some((path.clone(), path))
}

/// One step of a path into a value tree.
enum Part<'v> {
    Index(usize),
    Field(&'v str),
}

/// The path to the first non-finite number, innermost step first: built only on the way out
/// of a find, so a valid scene of 100 000 polygons formats no path at all.
fn find_non_finite(value: &Value) -> Option<Vec<Part<'_>>> {
    let inner = |v, part| {
        find_non_finite(v).map(|mut p| {
            p.push(part);
            p
        })
    };
    match value {
        Value::Float(x) if !x.is_finite() => Some(Vec::new()),
        Value::Some(v) | Value::Variant(_, v) => find_non_finite(v),
        Value::Seq(items) => items.iter().enumerate().find_map(|(i, v)| inner(v, Part::Index(i))),
        Value::Fields(fields) => fields.iter().find_map(|(k, v)| inner(v, Part::Field(k))),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::super::{Scene, SceneFileError};

    fn error(polygons: &str) -> String {
        let text = format!("(viewport: (width: 8, height: 8), polygons: [{polygons}])");
        match Scene::from_ron(&text, Path::new("s.ron")) {
            Err(SceneFileError::Invalid { error, .. }) => error.to_string(),
            other => panic!("expected a validation error, got {other:?}"),
        }
    }

    /// A vertex past the rasteriser's range on a polygon that reaches the screen would be moved
    /// (its edges then cross the screen elsewhere: A's lower edge y = 0.3 x would become
    /// y = 0.7 x, losing pixel (8, 4)), so it is refused; a polygon wholly off the screen is kept.
    #[test]
    fn a_vertex_past_the_screen_range_is_refused_only_where_it_would_change_the_picture() {
        assert_eq!(
            error("(id: \"A\", vertices: [(0.0, 0.0, 1.0), (1e10, 3e9, 1.0), (0.0, 16.0, 1.0)])"),
            "polygon \"A\": vertices[1][0]: 10000000000 is beyond the screen's limit of ±4294967296 pixels \
             (the rasteriser's fixed-point range)"
        );
        let far = "(id: \"F\", vertices: [(1e10, 1e10, 1.0), (1e10, 2e10, 1.0), (2e10, 1e10, 1.0)])";
        let near = "(id: \"N\", vertices: [(0.0, 0.0, 1.0), (4.0, 0.0, 1.0), (0.0, 4.0, 1.0)])";
        let text = format!("(viewport: (width: 8, height: 8), polygons: [{far}, {near}])");
        assert!(Scene::from_ron(&text, Path::new("s.ron")).is_ok());
        // The fixed-point grid holds the limit exactly.
        let limit = super::MAX_SCREEN_COORDINATE;
        assert_eq!(crate::raster::snap(limit), (limit as i64) << crate::raster::SUBPIXEL_BITS);
        assert_eq!(crate::raster::snap(-limit), -((limit as i64) << crate::raster::SUBPIXEL_BITS));
    }

    #[test]
    fn each_validation_error_names_the_polygon_and_the_field() {
        let tri = "vertices: [(0.0, 0.0, 1.0), (4.0, 0.0, 1.0), (0.0, 4.0, 1.0)]";
        assert_eq!(
            error("(id: \"A\", vertices: [(0.0, 0.0, 1.0), (4.0, 0.0, 1.0), (0.0, 0.0, 1.0)])"),
            "polygon \"A\": vertices: 2 distinct vertices, a polygon needs at least 3"
        );
        assert_eq!(
            error("(id: \"B\", vertices: [(0.0, 0.0, 1.0), (1.0, 1.0, 1.0), (2.0, 2.0, 1.0)])"),
            "polygon \"B\": vertices: all collinear (the polygon has no area)"
        );
        assert!(
            error(
                "(id: \"C\", vertices: [(0.0, 0.0, 0.0), (4.0, 0.0, 0.0), (4.0, 4.0, 1.0), (0.0, 4.0, 0.0)])"
            )
            .starts_with("polygon \"C\": vertices: not planar")
        );
        assert_eq!(
            error("(id: \"D\", vertices: [(0.0, 0.0, 1.0), (4.0, NaN, 1.0), (0.0, 4.0, 1.0)])"),
            "polygon \"D\": vertices[1][1]: not a finite number"
        );
        assert_eq!(
            error(&format!("(id: \"E\", {tri}), (id: \"E\", {tri})")),
            "polygon \"E\": id: used by an earlier polygon"
        );
        assert_eq!(
            error(&format!("(id: \"F\", colour: (1.5, 0.0, 0.0), {tri})")),
            "polygon \"F\": colour: 1.5 is outside [0, 1]"
        );
        assert_eq!(
            error(&format!("(id: \"G\", normals: [(0.0, 0.0, -1.0)], {tri})")),
            "polygon \"G\": normals: 1 given, one per vertex (3) expected"
        );
        assert_eq!(
            error(&format!("(id: \"H\", material: (kd: -0.5), {tri})")),
            "polygon \"H\": material.kd: -0.5 is negative"
        );
    }

    /// A scene that gives every field that holds a number, each float written with a point.
    const FULL: &str = r#"(
        viewport: (width: 8, height: 8),
        background: (0.1, 0.2, 0.3),
        depth: NearIsSmall,
        viewer: (0.0, 0.0, -1.0),
        lights: [
            Ambient(intensity: 0.2),
            Directional(to_light: (0.0, 0.0, -1.0), intensity: (0.5, 0.5, 0.5)),
            Point(position: (1.0, 2.0, -3.0), intensity: 0.5),
            Warn(position: (1.0, 2.0, -3.0), direction: (0.0, 0.0, 1.0), exponent: 2.0,
                intensity: 1.0, cone: 30.0, flaps: (x: (0.0, 4.0), y: (0.0, 4.0), z: (0.0, 4.0))),
            Distributed(emitter: Rectangle(corner: (0.0, 0.0, -5.0), u: (1.0, 0.0, 0.0),
                v: (0.0, 1.0, 0.0), samples: (2, 2)), intensity: 0.5),
            Distributed(emitter: Disc(centre: (0.0, 0.0, -5.0), normal: (0.0, 0.0, 1.0),
                radius: 1.0, samples: (2, 4)), intensity: 0.5),
        ],
        camera: (eye: (0.0, 0.0, -10.0), look_at: (0.0, 0.0, 0.0), up: (0.0, 1.0, 0.0),
            projection: Perspective(fov_y: 60.0, near: 1.0, far: 100.0)),
        polygons: [
            (id: "A", colour: (0.5, 0.5, 0.5),
                vertices: [(0.0, 0.0, 1.0), (4.0, 0.0, 1.0), (0.0, 4.0, 1.0)],
                normals: [(0.0, 0.0, -1.0), (0.0, 0.1, -1.0), (0.1, 0.0, -1.0)],
                material: (ka: 0.1, kd: 0.5, ks: 0.3, n: 8.0)),
            (id: "B", colours: [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)],
                vertices: [(0.0, 0.0, 2.0), (4.0, 0.0, 2.0), (0.0, 4.0, 2.0)]),
        ],
    )"#;

    /// The byte ranges of the floats in RON text that writes every float with a point.
    fn floats(text: &str) -> Vec<std::ops::Range<usize>> {
        let b = text.as_bytes();
        let number = |c: u8| c.is_ascii_digit() || c == b'.' || c == b'-';
        let mut found = Vec::new();
        let mut i = 0;
        while i < b.len() {
            if number(b[i]) && (i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_')) {
                let start = i;
                while i < b.len() && number(b[i]) {
                    i += 1;
                }
                if text[start..i].contains('.') {
                    found.push(start..i);
                }
            } else {
                i += 1;
            }
        }
        found
    }

    /// Every number of a scene, made NaN or infinite in turn, is refused as non-finite, by the
    /// path to it (a polygon by its id): the quick check on the typed spec misses none.
    #[test]
    fn every_non_finite_number_is_found_and_named() {
        let spec: super::SceneSpec = crate::ron_io::parse_ron(FULL, Path::new("s.ron")).unwrap();
        let mut leaves = 0;
        fn count(v: &crate::value::Value, n: &mut usize) {
            use crate::value::Value;
            match v {
                Value::Float(_) => *n += 1,
                Value::Some(v) | Value::Variant(_, v) => count(v, n),
                Value::Seq(items) => items.iter().for_each(|v| count(v, n)),
                Value::Fields(fields) => fields.iter().for_each(|(_, v)| count(v, n)),
                _ => {}
            }
        }
        count(&crate::value::to_value(&spec), &mut leaves);
        let spans = floats(FULL);
        assert_eq!(spans.len(), leaves, "the scan finds every float of the scene");
        let mut named = Vec::new();
        for (k, span) in spans.into_iter().enumerate() {
            let bad = if k % 2 == 0 { "NaN" } else { "-inf" };
            let text = format!("{}{bad}{}", &FULL[..span.start], &FULL[span.end..]);
            match Scene::from_ron(&text, Path::new("s.ron")) {
                Err(SceneFileError::Invalid {
                    error: super::SceneError::NonFinite { field, .. }, ..
                }) => named.push(field),
                other => panic!("float {k} at {span:?} made {bad}: {other:?}"),
            }
        }
        for want in [
            "background[2]",
            "viewer[0]",
            "lights[0].intensity",
            "lights[1].intensity[2]",
            "lights[3].flaps.x[1]",
            "lights[5].emitter.radius",
            "camera.projection.fov_y",
            "polygon \"A\": colour[0]",
            "polygon \"A\": vertices[2][1]",
            "polygon \"A\": normals[1][1]",
            "polygon \"A\": material.ka",
            "polygon \"A\": material.n",
            "polygon \"B\": colours[1][0]",
            "polygon \"B\": vertices[0][2]",
        ] {
            assert!(named.iter().any(|f| f == want), "{want:?} not among {named:?}");
        }
        let mut distinct = named.clone();
        distinct.sort();
        distinct.dedup();
        assert_eq!(distinct.len(), named.len(), "each float named by its own path: {named:?}");
    }

    /// 300 000 vertices: a scan of the earlier vertices for each (4.5e10 comparisons) would
    /// take minutes; the set of their bits takes a pass. -0 and 0 are one vertex.
    #[test]
    fn distinct_vertices_are_counted_in_one_pass() {
        let n = 300_000;
        let circle = (0..n).map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            glam::DVec3::new(8.0 + 4.0 * a.cos(), 8.0 + 4.0 * a.sin(), 1.0)
        });
        let spec = super::SceneSpec::from_polygons(16, 16, Default::default(), [circle.collect()]);
        assert_eq!(Scene::from_spec(&spec).unwrap().polygons[0].vertices.len(), n);
        assert_eq!(
            error("(id: \"A\", vertices: [(0.0, 0.0, 1.0), (-0.0, 0.0, 1.0), (4.0, 0.0, 1.0)])"),
            "polygon \"A\": vertices: 2 distinct vertices, a polygon needs at least 3"
        );
    }

    /// A bow-tie's two triangles have opposite signed areas: no plane, but not collinear (the
    /// self-intersection rule refuses it first; this is the message of a plane that is missing).
    #[test]
    fn cancelling_areas_are_told_from_collinear_vertices() {
        let polygon = |vertices: &[[f64; 3]]| super::PolygonSpec {
            id: "A".into(),
            colour: None,
            colours: None,
            vertices: vertices.iter().map(|&v| glam::DVec3::from_array(v)).collect(),
            normals: None,
            material: None,
        };
        let bow_tie = polygon(&[[1.0, 1.0, 5.0], [14.0, 14.0, 5.0], [14.0, 1.0, 5.0], [1.0, 14.0, 5.0]]);
        assert!(matches!(super::no_area(&bow_tie), super::SceneError::AreasCancel { .. }));
        let line = polygon(&[[0.0, 0.0, 1.0], [1.0, 1.0, 1.0], [3.0, 3.0, 1.0]]);
        assert!(matches!(super::no_area(&line), super::SceneError::Collinear { .. }));
        let e = error(
            "(id: \"A\", vertices: [(1.0, 1.0, 5.0), (14.0, 14.0, 5.0), (14.0, 1.0, 5.0), (1.0, 14.0, 5.0)])",
        );
        assert!(!e.contains("collinear"), "{e}");
    }

    #[test]
    fn viewport_of_zero_or_too_large_is_refused() {
        // The position is the value's: after "(viewport: (width: " and "..., height: ".
        for (w, h, want) in [(0, 8, "1:20: viewport.width: 0"), (8, 16385, "1:31: viewport.height: 16385")] {
            let text = format!(
                "(viewport: (width: {w}, height: {h}), polygons: [(id: \"A\", vertices: [(0.0, 0.0, 1.0), (4.0, 0.0, 1.0), (0.0, 4.0, 1.0)])])"
            );
            let e = Scene::from_ron(&text, Path::new("s.ron")).unwrap_err().to_string();
            assert!(e.starts_with(&format!("s.ron:{want} is not between 1 and 16384")), "{e}");
        }
    }

    #[test]
    fn a_scene_says_only_what_it_needs() {
        let text = "(viewport: (width: 4, height: 3), polygons: [(id: \"A\", vertices: [(0.0, 0.0, 1.0), (4.0, 0.0, 1.0), (0.0, 3.0, 1.0)])])";
        let scene = Scene::from_ron(text, Path::new("s.ron")).unwrap();
        assert_eq!(scene.depth, super::super::DepthConvention::NearIsSmall);
        assert_eq!(scene.viewer, glam::DVec3::new(0.0, 0.0, -1.0));
        assert_eq!(scene.background, glam::DVec3::ZERO);
        assert_eq!(scene.polygons[0].colours, vec![glam::DVec3::ONE; 3]);
        assert!(scene.lights.is_empty() && scene.camera.is_none());
    }
}
