//! Motion from geometric information: keyframes (notes, Motion Specification, I: "direct
//! specification of the motion parameters ... we explicitly give rotation angle & translation
//! vector").
//!
//! Each key gives, at a time, the rotation angles (degrees about x, y, z) and the translation
//! vector of the object from its rest place. Between two keys both are interpolated
//! component by component with the fraction `u = (t − t0)/(t1 − t0)`, either linearly
//! (`s = u`) or eased in and out (`s = 3u² − 2u³`, the smoothstep: zero velocity at each key).
//! Before the first key and after the last the object holds that key's values.
//!
//! Limits: angles are interpolated as numbers, not as orientations (no quaternion slerp): a
//! key pair 0° → 270° turns three quarters of the way round, as written, rather than a quarter
//! back; that is what "explicitly give the rotation angle" means, and it lets a key ask for
//! more than one turn. Rejected: Catmull-Rom splines through the keys — they overshoot between
//! keys (an object would move past the place a key sets), and the notes ask for no more than
//! the keys themselves.

use glam::DVec3;
use serde::{Deserialize, Serialize};

use super::{arr, finite, finite3};
use crate::light::FieldError;
use crate::trace::{MotionStep, Step, Tracer};

/// One key: at time `t`, these angles and this translation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Key {
    /// The key's time, in seconds.
    pub t: f64,
    /// Rotation angles in degrees about x, y and z (default none).
    #[serde(default)]
    pub rotation: DVec3,
    /// The translation from the rest place (default none).
    #[serde(default)]
    pub translation: DVec3,
}

/// How to go from one key to the next.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Interpolation {
    /// `s = u`: constant speed between keys (the default).
    #[default]
    Linear,
    /// `s = 3u² − 2u³`: starts and stops at each key.
    EaseInOut,
}

impl Interpolation {
    /// The eased fraction for the fraction `u` in [0, 1].
    #[inline]
    pub fn ease(self, u: f64) -> f64 {
        match self {
            Interpolation::Linear => u,
            Interpolation::EaseInOut => u * u * (3.0 - 2.0 * u),
        }
    }
}

/// Key times with rotation angles and translations.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Keyframes {
    /// The keys, in strictly increasing time.
    pub keys: Vec<Key>,
    /// Linear (default) or EaseInOut.
    #[serde(default)]
    pub interpolation: Interpolation,
}

/// What the keys give at one time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KeySample {
    /// Rotation angles, degrees.
    pub rotation: DVec3,
    /// Translation from the rest place.
    pub translation: DVec3,
}

impl Keyframes {
    /// At least one key, finite values, times strictly increasing.
    ///
    /// # Errors
    ///
    /// [`FieldError`] naming the keys or the key at fault: none given, a non-finite value, or
    /// times not strictly increasing.
    pub fn validate(&self, field: &str) -> Result<(), FieldError> {
        if self.keys.is_empty() {
            return Err(FieldError::invalid(format!("{field}.keys"), "needs at least one key"));
        }
        for (i, k) in self.keys.iter().enumerate() {
            let at = format!("{field}.keys[{i}]");
            finite(&format!("{at}.t"), k.t)?;
            finite3(&format!("{at}.rotation"), k.rotation)?;
            finite3(&format!("{at}.translation"), k.translation)?;
            if i > 0 && k.t <= self.keys[i - 1].t {
                return Err(FieldError::invalid(
                    format!("{at}.t"),
                    format!("key times must increase: {} follows {}", k.t, self.keys[i - 1].t),
                ));
            }
        }
        Ok(())
    }

    /// The angles and translation at time `t`. Named steps: `Keyframe` (the bracketing keys,
    /// `u`, `s` and the values). Needs validated keys; with no keys it answers rest.
    pub fn sample<T: Tracer>(&self, object: &str, t: f64, tracer: &mut T) -> KeySample {
        let keys = &self.keys;
        if keys.is_empty() {
            return KeySample { rotation: DVec3::ZERO, translation: DVec3::ZERO };
        }
        // The keys that bracket t: the last key at or before t, and the one after it.
        let after = keys.partition_point(|k| k.t <= t);
        let (from, to, u) = if after == 0 {
            (0, 0, 0.0)
        } else if after == keys.len() {
            (keys.len() - 1, keys.len() - 1, 0.0)
        } else {
            let (a, b) = (&keys[after - 1], &keys[after]);
            (after - 1, after, (t - a.t) / (b.t - a.t))
        };
        // The eased fraction, then each component between the two keys.
        let s = self.interpolation.ease(u);
        let (a, b) = (&keys[from], &keys[to]);
        let sample = KeySample {
            rotation: a.rotation + (b.rotation - a.rotation) * s,
            translation: a.translation + (b.translation - a.translation) * s,
        };
        tracer.emit(|| {
            Step::Motion(MotionStep::Keyframe {
                object: object.to_owned(),
                t,
                from,
                to,
                u,
                s,
                rotation: arr(sample.rotation),
                translation: arr(sample.translation),
            })
        });
        sample
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trace::NoTrace;

    fn keys() -> Keyframes {
        Keyframes {
            keys: vec![
                Key { t: 1.0, rotation: DVec3::ZERO, translation: DVec3::ZERO },
                Key { t: 3.0, rotation: DVec3::new(0.0, 0.0, 90.0), translation: DVec3::new(10.0, 0.0, 0.0) },
            ],
            interpolation: Interpolation::Linear,
        }
    }

    #[test]
    fn holds_the_end_keys_outside_their_times() {
        let k = keys();
        assert_eq!(k.sample("a", 0.0, &mut NoTrace).translation, DVec3::ZERO);
        assert_eq!(k.sample("a", 9.0, &mut NoTrace).translation, DVec3::new(10.0, 0.0, 0.0));
        assert_eq!(k.sample("a", 2.0, &mut NoTrace).rotation, DVec3::new(0.0, 0.0, 45.0));
    }

    #[test]
    fn rejects_key_times_out_of_order() {
        let mut k = keys();
        k.keys[1].t = 1.0;
        let e = k.validate("m").unwrap_err();
        assert_eq!(e.field, "m.keys[1].t");
    }
}
