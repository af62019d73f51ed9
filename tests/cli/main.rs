//! The command line, end to end: exit codes, error lines, files written or not.

mod auto;
mod browser;
mod cases_guide;
mod chart;
mod cie;
mod colour;
mod common;
mod figures;
mod halftone;
mod inputs;
mod motion;
mod outputs;
mod painter;
mod render;
mod replay;
mod shading;
mod stability;
mod trace_figures;
mod trace_view;
