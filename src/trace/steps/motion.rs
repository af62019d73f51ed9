use serde::{Deserialize, Serialize};

/// Motion specification (notes, Motion Specification): the named steps of the four methods
/// (`src/motion/`) and of an animation, in the order an evaluation takes them. Times are in
/// seconds, positions in scene units, angles in degrees about x, y and z.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum MotionStep {
    /// An animation frame begins: its number (from 0) and its time `t = index / fps`.
    Frame {
        /// The frame's number, from 0.
        index: usize,
        /// The frame's time, index / fps, in seconds.
        t: f64,
    },
    /// Geometric: the keys that bracket `t` (`from == to` before the first key, after the last,
    /// or for a single key), the fraction `u` of the way between them, the eased fraction `s`
    /// (equal to `u` for linear interpolation), and the interpolated angles and translation.
    Keyframe {
        /// The object moved, by its name in the file.
        object: String,
        /// The time evaluated, in seconds.
        t: f64,
        /// The key at or before `t` (its index in the object's keys, from 0).
        from: usize,
        /// The key after `t` (equal to `from` outside the keys' span).
        to: usize,
        /// How far `t` is from key `from` to key `to`, 0..1: (t − t_from) / (t_to − t_from).
        u: f64,
        /// The eased fraction, 0..1, by which the two keys are mixed.
        s: f64,
        /// The interpolated rotation angles, degrees about x, y and z.
        rotation: [f64; 3],
        /// The interpolated translation.
        translation: [f64; 3],
    },
    /// Kinematic: the closed form at `t`, p = p0 + v0·t + a·t²/2, v = v0 + a·t,
    /// angles = θ0 + ω·t + α·t²/2.
    Kinematic {
        /// The object moved, by its name in the file.
        object: String,
        /// The time evaluated, in seconds.
        t: f64,
        /// The position p at `t`.
        position: [f64; 3],
        /// The velocity v at `t`, units per second.
        velocity: [f64; 3],
        /// The rotation angles at `t`, degrees about x, y and z.
        rotation: [f64; 3],
    },
    /// Physical: a run of the integrator from `from_t` to `to_t` in `steps` steps of `h`
    /// (the last one shorter, `last_h`, when `to_t` is not on the grid; else `last_h == h`).
    Simulate {
        /// The object moved, by its name in the file.
        object: String,
        /// The integrator, as the file names it (`SemiImplicitEuler` or `Rk4`).
        integrator: String,
        /// The time step, seconds.
        h: f64,
        /// Where the run starts, seconds.
        from_t: f64,
        /// Where it ends, seconds.
        to_t: f64,
        /// How many steps it takes, the shorter last one included.
        steps: u64,
        /// The length of the last step, seconds (`h` when `to_t` is on the grid).
        last_h: f64,
    },
    /// Physical: one integration step, ending at step `n`, time `t`, with the state reached and
    /// the acceleration (net force / mass) at the start of the step.
    Integrate {
        /// The object moved, by its name in the file.
        object: String,
        /// The number of the grid step reached (time n·h).
        n: u64,
        /// The time reached, seconds.
        t: f64,
        /// The acceleration at the step's start, net force / mass, units per second².
        acceleration: [f64; 3],
        /// The position reached.
        position: [f64; 3],
        /// The velocity reached, units per second.
        velocity: [f64; 3],
    },
    /// Physical: the energy at `t`: kinetic ½m|v|², potential (−m g·x for gravity, ½k(|x − anchor|
    /// − rest)² per spring), the work done against drag so far, their sum, and the drift: total
    /// minus the total at t = 0 (zero for an exact integration).
    Energy {
        /// The object moved, by its name in the file.
        object: String,
        /// The time, seconds.
        t: f64,
        /// ½m|v|².
        kinetic: f64,
        /// Gravity's −m g·x plus each spring's ½k(|x − anchor| − rest)².
        potential: f64,
        /// The work done against drag since t = 0.
        dissipated: f64,
        /// kinetic + potential + dissipated, which an exact motion keeps constant.
        total: f64,
        /// total minus the total at t = 0: the integrator's error in energy.
        drift: f64,
    },
    /// Physical: a maximum of the displacement along an axis (the velocity component changes
    /// sign from + to −), its time interpolated linearly within the step.
    Maximum {
        /// The object moved, by its name in the file.
        object: String,
        /// The axis: 0, 1, 2 for x, y, z.
        axis: usize,
        /// The maximum's time, seconds.
        t: f64,
    },
    /// Physical: the period measured as the mean spacing of the maxima found.
    Period {
        /// The object moved, by its name in the file.
        object: String,
        /// The axis: 0, 1, 2 for x, y, z.
        axis: usize,
        /// How many maxima were found.
        maxima: usize,
        /// The mean time between successive maxima, seconds.
        period: f64,
    },
    /// Procedural: a rule evaluated: which rule, its target, where the target was (at
    /// `target_t`, which differs from `t` by a follower's delay) and the position it gives.
    Rule {
        /// The object placed by the rule, by its name in the file.
        object: String,
        /// The rule, as the file names it (`Follow`, `Orbit`, `KeepDistance`).
        rule: String,
        /// The object the rule places it relative to.
        target: String,
        /// The time evaluated, seconds.
        t: f64,
        /// The time at which the target is looked at (t − delay for a follower, never before 0).
        target_t: f64,
        /// The target's position at `target_t`.
        target_position: [f64; 3],
        /// The position the rule gives the object.
        position: [f64; 3],
    },
    /// The pose an object takes at `t`: its pivot's position and its rotation angles.
    Pose {
        /// The object, by its name in the file.
        object: String,
        /// The time, seconds.
        t: f64,
        /// Where its pivot is.
        position: [f64; 3],
        /// Its rotation angles, degrees about x, y and z.
        rotation: [f64; 3],
    },
}
