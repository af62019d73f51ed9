//! The rig: named objects, each with a rest pivot and a motion, evaluated to a pose per object
//! at a time. This is where the four methods meet: a procedural rule reads the pose its target
//! takes by its own method.
//!
//! Checks, with the field named: names unique and non-empty, every number finite, each method's
//! own constraints (mass > 0, step > 0, key times increasing, ...), every rule's target an
//! object of the rig other than itself, and no cycle of rules (a follows b follows a), which
//! would have no evaluation order.
//!
//! Named steps of a frame: for each object in order, its method's steps (for a rule, first its
//! target's, evaluated at the rule's time, unless already evaluated at that time in this
//! frame), then `Pose`.

use glam::DVec3;
use serde::{Deserialize, Serialize};

use super::physical::Simulation;
use super::{Motion, Pose, arr, finite3};
use crate::light::FieldError;
use crate::trace::{MotionStep, NoTrace, Step, Tracer};

/// One object: its name, its pivot at rest, and how it moves (none: it stands still).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RigObject {
    /// A name, unique in the rig.
    pub name: String,
    /// The point it turns about, where it stands at rest.
    pub pivot: DVec3,
    /// Its motion.
    #[serde(default)]
    pub motion: Option<Motion>,
}

/// An object's pose, with its name.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NamedPose {
    /// The object's name, as the file gives it.
    pub object: String,
    /// Where its pivot is.
    pub position: DVec3,
    /// Its rotation angles, degrees.
    pub rotation: DVec3,
}

/// Every object's pose at one time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RigFrame {
    /// The frame's time, seconds.
    pub t: f64,
    /// One pose per object, in the rig's order.
    pub poses: Vec<NamedPose>,
}

/// Validated objects, ready to evaluate.
#[derive(Debug, Clone)]
pub struct Rig {
    objects: Vec<RigObject>,
    /// For a rule, the index of its target.
    targets: Vec<Option<usize>>,
    /// For a physical motion, its run so far.
    runs: Vec<Option<Simulation>>,
}

impl Rig {
    /// Checks the objects (see the module docs) for evaluation up to time `until`; `field`
    /// names the list in errors (`objects` gives `objects[2].motion.mass`).
    ///
    /// # Errors
    ///
    /// [`FieldError`] naming `field[i]`: a duplicate or empty name, a motion refused, a rule naming an
    /// unknown object or making a cycle, a run too long to reach `until`.
    pub fn new(objects: Vec<RigObject>, until: f64, field: &str) -> Result<Rig, FieldError> {
        let at = |i: usize, name: &str| format!("{field}[{i}].{name}");
        for (i, o) in objects.iter().enumerate() {
            if o.name.is_empty() {
                return Err(FieldError::invalid(at(i, "name"), "must not be empty"));
            }
            if let Some(j) = objects[..i].iter().position(|p| p.name == o.name) {
                return Err(FieldError::invalid(
                    at(i, "name"),
                    format!("{:?} is already the name of {field}[{j}]", o.name),
                ));
            }
            finite3(&at(i, "pivot"), o.pivot)?;
            if let Some(m) = &o.motion {
                m.validate(&at(i, "motion"))?;
                if let Motion::Physical(p) = m {
                    p.validate_horizon(&at(i, "motion"), until)?;
                }
            }
        }
        // Every rule's target: an object of the rig, not the object itself.
        let mut targets = vec![None; objects.len()];
        for (i, o) in objects.iter().enumerate() {
            if let Some(Motion::Procedural(rule)) = &o.motion {
                let name = rule.target();
                match objects.iter().position(|p| p.name == name) {
                    None => {
                        return Err(FieldError::invalid(
                            at(i, "motion.target"),
                            format!("no object is named {name:?}"),
                        ));
                    }
                    Some(j) if j == i => {
                        return Err(FieldError::invalid(
                            at(i, "motion.target"),
                            "an object cannot follow itself",
                        ));
                    }
                    Some(j) => targets[i] = Some(j),
                }
            }
        }
        // No cycle: walking targets from any object must end within n steps.
        for start in 0..objects.len() {
            let mut chain = vec![start];
            let mut here = start;
            while let Some(next) = targets[here] {
                if chain.contains(&next) {
                    chain.push(next);
                    let names: Vec<&str> = chain.iter().map(|&k| objects[k].name.as_str()).collect();
                    return Err(FieldError::invalid(
                        at(start, "motion.target"),
                        format!("the rules form a cycle: {}", names.join(" -> ")),
                    ));
                }
                chain.push(next);
                here = next;
            }
        }
        let runs = objects
            .iter()
            .map(|o| match &o.motion {
                Some(Motion::Physical(p)) => Some(Simulation::new(p, o.pivot)),
                _ => None,
            })
            .collect();
        Ok(Rig { objects, targets, runs })
    }

    /// The objects.
    pub fn objects(&self) -> &[RigObject] {
        &self.objects
    }

    /// The pose of object `i` at time `t` (t < 0 is taken as 0). Panics if `i` is out of range.
    pub fn pose<T: Tracer>(&mut self, i: usize, t: f64, tracer: &mut T) -> Pose {
        self.pose_at(i, t, &mut vec![None; self.objects.len()], tracer)
    }

    /// [`Rig::pose`], remembering in `known` the poses found at `t` (a target named by several
    /// rules is evaluated, and traced, once per time).
    fn pose_at<T: Tracer>(
        &mut self,
        i: usize,
        t: f64,
        known: &mut [Option<(f64, Pose)>],
        tracer: &mut T,
    ) -> Pose {
        let t = t.max(0.0);
        if let Some((at, pose)) = known[i]
            && at == t
        {
            return pose;
        }
        let pivot = self.objects[i].pivot;
        let name = self.objects[i].name.clone();
        let pose = match &self.objects[i].motion {
            None => Pose::at_rest(pivot),
            Some(Motion::Geometric(k)) => {
                let s = k.sample(&name, t, tracer);
                Pose { position: pivot + s.translation, rotation: s.rotation }
            }
            Some(Motion::Kinematic(k)) => {
                let s = k.at(&name, pivot, t, tracer);
                Pose { position: s.position, rotation: s.rotation }
            }
            Some(Motion::Physical(p)) => {
                let spin = p.angular_velocity * t;
                let run = self.runs[i].as_mut().expect("a run for every physical motion");
                let s = run.at(&name, t, tracer);
                Pose { position: s.position, rotation: spin }
            }
            Some(Motion::Procedural(rule)) => {
                let rule = rule.clone();
                let target = self.targets[i].expect("a target for every rule");
                let seen = self.pose_at(target, rule.target_time(t), known, tracer);
                rule.apply(&name, pivot, t, seen, tracer)
            }
        };
        known[i] = Some((t, pose));
        pose
    }

    /// For a physical object, the energy drift `E + D − E(0)` at `t` (untraced); `None` for the
    /// other methods or an index out of range.
    pub fn drift(&mut self, i: usize, t: f64) -> Option<f64> {
        let run = self.runs.get_mut(i)?.as_mut()?;
        let s = run.at("", t, &mut NoTrace);
        Some(run.drift(&s))
    }

    /// Every object's pose at `t`. Named steps: each object's, then its `Pose`.
    pub fn frame<T: Tracer>(&mut self, t: f64, tracer: &mut T) -> RigFrame {
        let mut poses = Vec::with_capacity(self.objects.len());
        let mut known = vec![None; self.objects.len()];
        for i in 0..self.objects.len() {
            let pose = self.pose_at(i, t, &mut known, tracer);
            let object = self.objects[i].name.clone();
            tracer.emit(|| {
                Step::Motion(MotionStep::Pose {
                    object: object.clone(),
                    t,
                    position: arr(pose.position),
                    rotation: arr(pose.rotation),
                })
            });
            poses.push(NamedPose { object, position: pose.position, rotation: pose.rotation });
        }
        RigFrame { t, poses }
    }
}
