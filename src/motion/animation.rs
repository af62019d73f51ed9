//! The animation file: a scene, its objects (named groups of the scene's polygons, each with a
//! motion) and a duration. Each frame is the scene with every object's polygons moved to the
//! object's pose, validated (and projected, when the scene has a camera) like any scene.
//!
//! ```ron
//! (
//!   scene: ( viewport: (width: 64, height: 48), polygons: [ (id: "A", vertices: [...]), ... ] ),
//!   objects: [
//!     (name: "ball", polygons: ["A", "B"], motion: Kinematic(velocity: (10.0, 0.0, 0.0))),
//!     (name: "moon", polygons: ["C"], pivot: (30.0, 20.0, 0.5), motion: Procedural(Orbit(target: "ball", radius: 8.0, period: 2.0))),
//!   ],
//!   duration: 2.0,
//! )
//! ```
//!
//! An object turns about its `pivot`, by default the centroid of its polygons' vertices (their
//! mean). Motions act in the scene's own coordinates: screen space (y down) without a camera,
//! world space (y up) with one — the camera then films the moved world. Vertex normals turn with
//! their object. Polygons in no object stand still; a polygon may belong to one object only.
//!
//! Rejected: motion fields on the scene's polygons themselves — a motion belongs to a rigid
//! group (a wheel of four polygons turns as one), and the scene format stays what the other
//! algorithms read.

use std::path::Path;

use glam::DVec3;
use serde::{Deserialize, Serialize};

use super::{Motion, Rig, RigFrame, RigObject, finite, rotation_matrix};
use crate::light::FieldError;
use crate::number::Short;
use crate::ron_io::{LoadError, locate, parse_ron, read_text};
use crate::scene::{MAX_COORDINATE, Scene, SceneError, SceneSpec};
use crate::trace::{MotionStep, Step, Tracer};

/// The animation file as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AnimationSpec {
    /// The scene at rest (t = 0 before any motion).
    pub scene: SceneSpec,
    /// The moving objects.
    pub objects: Vec<AnimationObject>,
    /// The length of the animation, seconds, > 0.
    pub duration: f64,
}

/// A named group of the scene's polygons and how it moves.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AnimationObject {
    /// A name, unique among the objects (rules name their targets by it).
    pub name: String,
    /// The ids of its polygons.
    pub polygons: Vec<String>,
    /// The point it turns about (default: the centroid of its vertices).
    #[serde(default)]
    pub pivot: Option<DVec3>,
    /// How it moves (none: it stands still, and may still be a rule's target).
    #[serde(default)]
    pub motion: Option<Motion>,
}

/// An animation file that cannot be run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnimationError {
    /// Not readable, not RON of the right shape, or (once [`AnimationError::located`]) any
    /// error of the file, with its line and column where there is one.
    #[error(transparent)]
    Load(#[from] LoadError),
    /// The scene at rest is not a valid scene; `at` is the field's path in the file.
    #[error("scene: {error}")]
    Scene {
        /// What is wrong with the scene.
        error: SceneError,
        /// The field's path in the file (`scene.polygons[2].vertices`), when it has one.
        at: Option<String>,
    },
    /// A moved frame is not a valid scene (a camera's near plane, say).
    #[error("frame {index} (t = {}): scene: {error}", Short(*t))]
    Frame {
        /// The frame's number, from 0.
        index: usize,
        /// Its time, seconds.
        t: f64,
        /// What is wrong with its scene.
        error: SceneError,
    },
    /// An object's motion took it beyond any coordinate a scene may have (or to infinity): the
    /// motion diverges, whatever the polygons then look like.
    #[error(
        "frame {index} (t = {}): objects[{object}] ({name:?}): motion: the pose is ({}, {}, {}), beyond the coordinate limit of ±{} (the motion diverges)",
        Short(*t), Short(position.x), Short(position.y), Short(position.z), Short(MAX_COORDINATE)
    )]
    Diverged {
        /// The frame's number, from 0.
        index: usize,
        /// Its time, seconds.
        t: f64,
        /// The object's index in the file's `objects`, from 0.
        object: usize,
        /// The object's name.
        name: String,
        /// Where its motion put its pivot.
        position: DVec3,
    },
    /// An object or a motion is wrong.
    #[error(transparent)]
    Motion(#[from] FieldError),
}

impl AnimationError {
    /// The error as one of the file `path` whose text is `text`: with the line and column of
    /// the field it names, where the file writes it.
    pub fn located(self, text: &str, path: &Path) -> AnimationError {
        if let AnimationError::Load(_) = self {
            return self;
        }
        match self.path().and_then(|p| locate(text, &p)) {
            Some(position) => AnimationError::Load(LoadError {
                path: path.to_owned(),
                position: Some(position),
                message: self.to_string(),
            }),
            None => AnimationError::Load(LoadError::new(path, self.to_string())),
        }
    }

    /// Where the error is in the animation file, as a path ([`crate::ron_io::keys`]).
    pub fn path(&self) -> Option<String> {
        match self {
            AnimationError::Scene { at, .. } => at.as_ref().map(|p| format!("scene.{p}")),
            AnimationError::Diverged { object, .. } => Some(format!("objects[{object}].motion")),
            AnimationError::Motion(e) => Some(e.field.clone()),
            AnimationError::Load(_) | AnimationError::Frame { .. } => None,
        }
    }
}

/// A validated animation, ready to give frames.
#[derive(Debug, Clone)]
pub struct Animation {
    spec: AnimationSpec,
    rig: Rig,
    /// For each object, the indices of its polygons in the scene.
    members: Vec<Vec<usize>>,
    rest: Scene,
}

impl Animation {
    /// Validates the spec for frames up to time `until` (at least the duration).
    ///
    /// # Errors
    ///
    /// [`AnimationError::Scene`] when the scene is not valid; [`AnimationError::Motion`] for a
    /// duration not finite or not above 0, an object with no polygons, naming a polygon the
    /// scene does not have or one another object has, or a rig the [`Rig::new`] checks refuse.
    pub fn from_spec(spec: AnimationSpec, until: f64) -> Result<Animation, AnimationError> {
        finite("duration", spec.duration)?;
        if spec.duration <= 0.0 {
            return Err(FieldError::invalid(
                "duration",
                format!("must be positive, not {}", Short(spec.duration)),
            )
            .into());
        }
        let rest = Scene::from_spec(&spec.scene).map_err(|error| {
            let at = error.path_in(&spec.scene);
            AnimationError::Scene { error, at }
        })?;
        let mut owner: Vec<Option<usize>> = vec![None; spec.scene.polygons.len()];
        let mut members = Vec::with_capacity(spec.objects.len());
        let mut rig_objects = Vec::with_capacity(spec.objects.len());
        for (i, o) in spec.objects.iter().enumerate() {
            if o.polygons.is_empty() {
                return Err(FieldError::invalid(format!("objects[{i}].polygons"), "names no polygon").into());
            }
            let mut mine = Vec::with_capacity(o.polygons.len());
            for (j, id) in o.polygons.iter().enumerate() {
                let field = format!("objects[{i}].polygons[{j}]");
                let Some(k) = spec.scene.polygons.iter().position(|p| &p.id == id) else {
                    return Err(FieldError::invalid(field, format!("the scene has no polygon {id:?}")).into());
                };
                if let Some(other) = owner[k] {
                    return Err(FieldError::invalid(
                        field,
                        format!("polygon {id:?} already belongs to objects[{other}]"),
                    )
                    .into());
                }
                owner[k] = Some(i);
                mine.push(k);
            }
            let pivot = match o.pivot {
                Some(p) => p,
                None => centroid(mine.iter().flat_map(|&k| spec.scene.polygons[k].vertices.iter().copied())),
            };
            rig_objects.push(RigObject { name: o.name.clone(), pivot, motion: o.motion.clone() });
            members.push(mine);
        }
        let rig = Rig::new(rig_objects, until.max(spec.duration), "objects")?;
        Ok(Animation { spec, rig, members, rest })
    }

    /// Parses and validates RON text (`path` for errors only); an error in the file is given
    /// with its line and column.
    ///
    /// # Errors
    ///
    /// [`AnimationError::Load`] when the text is not RON of an animation, and the errors of
    /// [`Animation::from_spec`], each with its line and column where the file writes the field.
    pub fn from_ron(text: &str, path: &Path, until: f64) -> Result<Animation, AnimationError> {
        let spec: AnimationSpec = parse_ron(text, path)?;
        Animation::from_spec(spec, until).map_err(|e| e.located(text, path))
    }

    /// Reads, parses and validates an animation file.
    ///
    /// # Errors
    ///
    /// [`AnimationError::Load`] when the file cannot be read, and those of [`Animation::from_ron`].
    pub fn load(path: &Path, until: f64) -> Result<Animation, AnimationError> {
        Animation::from_ron(&read_text(path)?, path, until)
    }

    /// The duration, seconds.
    pub fn duration(&self) -> f64 {
        self.spec.duration
    }

    /// The scene at rest.
    pub fn rest(&self) -> &Scene {
        &self.rest
    }

    /// The rig of the objects.
    pub fn rig(&self) -> &Rig {
        &self.rig
    }

    /// The rig, to evaluate (a physical run advances as it is asked).
    pub fn rig_mut(&mut self) -> &mut Rig {
        &mut self.rig
    }

    /// Frame `index` at time `t`: every object's pose, and the scene with each object's
    /// polygons moved (`position + R·(v − pivot)`, normals turned by `R`). Named steps: `Frame`,
    /// then the rig's (each object's method, then its `Pose`).
    ///
    /// # Errors
    ///
    /// [`AnimationError::Frame`] when the moved scene is not valid, [`AnimationError::Diverged`] when an
    /// object's pose is beyond the coordinate limit.
    pub fn frame<T: Tracer>(
        &mut self,
        index: usize,
        t: f64,
        tracer: &mut T,
    ) -> Result<(RigFrame, Scene), AnimationError> {
        tracer.emit(|| Step::Motion(MotionStep::Frame { index, t }));
        let poses = self.rig.frame(t, tracer);
        for (object, pose) in poses.poses.iter().enumerate() {
            if !pose.position.is_finite()
                || !pose.rotation.is_finite()
                || pose.position.abs().max_element() > MAX_COORDINATE
            {
                let name = pose.object.clone();
                return Err(AnimationError::Diverged { index, t, object, name, position: pose.position });
            }
        }
        let mut spec = self.spec.scene.clone();
        for ((members, pose), object) in self.members.iter().zip(&poses.poses).zip(self.rig.objects()) {
            let turn = rotation_matrix(pose.rotation);
            let pivot = object.pivot;
            for &k in members {
                let polygon = &mut spec.polygons[k];
                for v in &mut polygon.vertices {
                    *v = pose.position + turn * (*v - pivot);
                }
                if let Some(normals) = &mut polygon.normals {
                    for n in normals {
                        *n = turn * *n;
                    }
                }
            }
        }
        let scene = Scene::from_spec(&spec).map_err(|error| AnimationError::Frame { index, t, error })?;
        Ok((poses, scene))
    }
}

/// The mean of some points (the origin for none).
fn centroid(points: impl Iterator<Item = DVec3>) -> DVec3 {
    let (sum, n) = points.fold((DVec3::ZERO, 0usize), |(s, n), p| (s + p, n + 1));
    if n == 0 { DVec3::ZERO } else { sum / n as f64 }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trace::NoTrace;

    const FILE: &str = r#"(
        scene: (viewport: (width: 32, height: 32), polygons: [
            (id: "A", vertices: [(0.0, 0.0, 1.0), (4.0, 0.0, 1.0), (0.0, 4.0, 1.0)]),
            (id: "B", vertices: [(10.0, 10.0, 2.0), (14.0, 10.0, 2.0), (10.0, 14.0, 2.0)]),
        ]),
        objects: [(name: "a", polygons: ["A"], pivot: (0.0, 0.0, 1.0),
                   motion: Geometric(keys: [(t: 0.0), (t: 1.0, rotation: (0.0, 0.0, 90.0), translation: (8.0, 0.0, 0.0))]))],
        duration: 1.0,
    )"#;

    #[test]
    fn an_object_turns_about_its_pivot_and_the_rest_stand_still() {
        let mut a = Animation::from_ron(FILE, Path::new("a.ron"), 1.0).unwrap();
        let (_, scene) = a.frame(0, 1.0, &mut NoTrace).unwrap();
        // (4, 0, 1) turned 90° about z through (0, 0, 1) is (0, 4, 1), then moved by (8, 0, 0).
        assert!((scene.polygons[0].vertices[1] - DVec3::new(8.0, 4.0, 1.0)).length() < 1e-12);
        assert_eq!(scene.polygons[1].vertices, a.rest().polygons[1].vertices);
    }

    #[test]
    fn a_polygon_unknown_to_the_scene_is_named() {
        let text = FILE.replace(r#"polygons: ["A"]"#, r#"polygons: ["Z"]"#);
        let e = Animation::from_ron(&text, Path::new("a.ron"), 1.0).unwrap_err();
        // Line 6 of FILE, after `        objects: [(name: "a", polygons: [`.
        assert_eq!(e.to_string(), "a.ron:6:42: objects[0].polygons[0]: the scene has no polygon \"Z\"");
    }
}
