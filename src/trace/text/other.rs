//! Sentences for motion specification and for the engine's own choices (the automatic method choice,
//! the automatic shading choice).

use super::{num, vector};
use crate::trace::{
    AutoCheck, AutoMethod, AutoReason, MotionStep, SceneStep, ShadingCheck, ShadingMethod, ShadingReason,
};

fn auto_reason(r: &AutoReason) -> String {
    match r {
        AutoReason::BackFacesDrawn => "back faces are drawn (no culling asked), so they take part".into(),
        AutoReason::OpenEdge { from, to } => {
            format!(
                "the edge {} → {} is not shared by exactly two polygons: the solid is not closed",
                vector(from),
                vector(to)
            )
        }
        AutoReason::InconsistentEdge { from, to } => format!(
            "two polygons run along the edge {} → {} the same way: their orientations disagree",
            vector(from),
            vector(to)
        ),
        AutoReason::NotConvex { polygon, vertex, distance } => format!(
            "the vertex {} lies {} outside the plane of polygon {polygon}: the solid is not convex",
            vector(vertex),
            num(*distance)
        ),
        AutoReason::ClosedConvex { edges } => {
            format!(
                "closed and convex: each of the {edges} edges is shared by two polygons running opposite ways"
            )
        }
        AutoReason::DepthOverlap { first, second } => {
            format!("polygons {first} and {second} overlap both on the screen and in depth")
        }
        AutoReason::DepthSeparated { pairs } => {
            format!("each of the {pairs} pairs that overlap on the screen is separated in depth")
        }
    }
}

fn shading_reason(r: &ShadingReason) -> String {
    match r {
        ShadingReason::NoPixels => "it covers no pixel: nothing to shade".into(),
        ShadingReason::Unlit => "the scene has no lights: shading only interpolates colours".into(),
        ShadingReason::VertexColours => "its vertex colours differ".into(),
        ShadingReason::NotDirectional { light } => format!("light {light} is not directional"),
        ShadingReason::Specular { ks } => format!("its material has a specular term (ks = {})", num(*ks)),
        ShadingReason::CurvedNormal { vertex, degrees } => {
            format!("the normal at vertex {vertex} is {}° from the plane's", num(*degrees))
        }
        ShadingReason::Exact => "every input of the model is the same at every pixel".into(),
        ShadingReason::Within { max_error, pixels } => {
            format!("Gouraud is within {} of Phong at all {pixels} pixels", num(*max_error))
        }
        ShadingReason::Beyond { x, y, error } => {
            format!("at pixel ({x}, {y}) Gouraud differs from Phong by {}", num(*error))
        }
    }
}

/// The engine's choices.
pub(super) fn scene(s: &SceneStep) -> String {
    match s {
        SceneStep::AutoCheck { check, passed, reason } => {
            let what = match check {
                AutoCheck::ConvexSolid => "is it one closed convex solid with its back faces removed?",
                AutoCheck::DepthOrder => "is the depth order total?",
            };
            format!(
                "automatic method: {what} {}: {}",
                if *passed { "yes" } else { "no" },
                auto_reason(reason)
            )
        }
        SceneStep::AutoChose { method } => {
            let m = match method {
                AutoMethod::BackFaces => "back-face removal alone",
                AutoMethod::Painter => "the painter's order without splitting",
                AutoMethod::ZBuffer => "the z-buffer",
            };
            format!("automatic method: {m}, the cheapest whose check passed")
        }
        SceneStep::ShadingCheck { polygon, check, passed, reason } => {
            let what = match check {
                ShadingCheck::FlatExact => "is flat shading exact?",
                ShadingCheck::GouraudWithin => "is Gouraud within the tolerance of Phong?",
            };
            format!(
                "automatic shading, polygon {polygon}: {what} {}: {}",
                if *passed { "yes" } else { "no" },
                shading_reason(reason)
            )
        }
        SceneStep::ShadingChose { polygon, method } => {
            let m = match method {
                ShadingMethod::Flat => "flat",
                ShadingMethod::Gouraud => "Gouraud",
                ShadingMethod::Phong => "Phong",
            };
            format!("automatic shading, polygon {polygon}: {m}")
        }
    }
}

/// An integrator's or a rule's name in words.
fn words(name: &str) -> String {
    match name {
        "SemiImplicitEuler" => "semi-implicit Euler".into(),
        "Rk4" => "fourth-order Runge–Kutta".into(),
        "KeepDistance" => "keep distance".into(),
        other => other.to_lowercase(),
    }
}

const AXES: [&str; 3] = ["x", "y", "z"];

fn axis(a: usize) -> &'static str {
    AXES.get(a).copied().unwrap_or("?")
}

/// Motion specification: an integration's steps nested under its run.
pub(super) fn motion(s: &MotionStep) -> (usize, String) {
    match s {
        MotionStep::Frame { index, t } => (0, format!("frame {index} at t = {}", num(*t))),
        MotionStep::Keyframe { object, t, from, to, u, s, rotation, translation } => (
            1,
            format!(
                "{object} at t = {}: between keys {from} and {to}, u = {} (eased s = {}): rotation {}°, translation {}",
                num(*t),
                num(*u),
                num(*s),
                vector(rotation),
                vector(translation)
            ),
        ),
        MotionStep::Kinematic { object, t, position, velocity, rotation } => (
            1,
            format!(
                "{object} at t = {}: p = p0 + v0·t + a·t²/2 = {}, v = v0 + a·t = {}, angles {}°",
                num(*t),
                vector(position),
                vector(velocity),
                vector(rotation)
            ),
        ),
        MotionStep::Simulate { object, integrator, h, from_t, to_t, steps, last_h } => {
            let last = if last_h == h { String::new() } else { format!(", the last of {}", num(*last_h)) };
            (
                1,
                format!(
                    "{object}: {} from t = {} to {} in {steps} steps of h = {}{last}",
                    words(integrator),
                    num(*from_t),
                    num(*to_t),
                    num(*h)
                ),
            )
        }
        MotionStep::Integrate { object, n, t, acceleration, position, velocity } => (
            2,
            format!(
                "{object}, step {n} (t = {}): acceleration {}, position {}, velocity {}",
                num(*t),
                vector(acceleration),
                vector(position),
                vector(velocity)
            ),
        ),
        MotionStep::Energy { object, t, kinetic, potential, dissipated, total, drift } => (
            1,
            format!(
                "{object}'s energy at t = {}: kinetic {}, potential {}, lost to drag {}, total {} (drift {})",
                num(*t),
                num(*kinetic),
                num(*potential),
                num(*dissipated),
                num(*total),
                num(*drift)
            ),
        ),
        MotionStep::Maximum { object, axis: a, t } => {
            (1, format!("{object}: a maximum of the displacement along {} at t = {}", axis(*a), num(*t)))
        }
        MotionStep::Period { object, axis: a, maxima, period } => (
            1,
            format!(
                "{object}: the period along {}, the mean spacing of {maxima} maxima, is {}",
                axis(*a),
                num(*period)
            ),
        ),
        MotionStep::Rule { object, rule, target, t, target_t, target_position, position } => (
            1,
            format!(
                "{object} at t = {}: {} {target}, which was at {} at t = {}: position {}",
                num(*t),
                words(rule),
                vector(target_position),
                num(*target_t),
                vector(position)
            ),
        ),
        MotionStep::Pose { object, t, position, rotation } => (
            1,
            format!(
                "{object} at t = {}: pivot at {}, rotation {}°",
                num(*t),
                vector(position),
                vector(rotation)
            ),
        ),
    }
}
