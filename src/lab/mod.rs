//! The lab: studies that measure the algorithms, not algorithms of the notes. Each module here
//! runs the methods of [`crate::hidden`], [`crate::shade`], [`crate::colour`] and
//! [`crate::motion`] on inputs of its own and reports what it found: accuracy against a
//! reference, stability where a method is known to fail, the test images the halftone
//! comparison runs on, the precision of a stored depth or colour. `chiaro chart`, `chiaro
//! stability`, `chiaro halftone` and the benches read them; no algorithm depends on them.
//!
//! - [`hidden_accuracy`]: random-cube scenes and a supersampled reference for the hidden-surface
//!   methods; [`depth_precision`]: depth-buffer formats and z-fighting;
//! - [`shade_accuracy`]: flat, Gouraud and Phong on a tessellated sphere against the exact model;
//!   [`teapot_shading`]: the same on Newell's teapot through the render pipeline;
//! - [`test_images`] and [`halftone_quality`]: the images halftoning is measured on, and how
//!   well a bilevel image stands for a grey one;
//! - [`colour_storage`]: a colour model's components stored in n bits, and the round trip;
//! - [`motion_accuracy`]: the integrators' error against the closed form versus the time step;
//! - [`stability`]: measurements at each method's fragile places, as STABILITY.md's tables.

pub mod colour_storage;
pub mod depth_precision;
pub mod halftone_quality;
pub mod hidden_accuracy;
pub mod motion_accuracy;
pub mod shade_accuracy;
pub mod stability;
pub mod teapot_shading;
pub mod test_images;
