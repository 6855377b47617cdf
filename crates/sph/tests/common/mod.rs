//! Shared helpers of the solver's integration tests: small scenes written as TOML.
#![allow(dead_code)]

use std::path::Path;

use liquidsim_scene::{Scene, parse_scene};

/// Parses a scene from TOML text (panics with the diagnostic: test scenes are fixed).
pub fn scene(text: &str) -> Scene {
    match parse_scene(text, Path::new("test.toml")) {
        Ok(s) => s,
        Err(e) => panic!("test scene invalid: {e}"),
    }
}

/// A column of water `w × hgt × d` metres filling the floor of a box `w × 2·hgt × d`.
pub fn rest_column(spacing: f32, w: f32, hgt: f32, d: f32, boundary: bool) -> Scene {
    scene(&format!(
        r#"
[simulation]
time_step = 0.0005
fps = 50
domain = {{ min = [0, 0, 0], max = [{w}, {}, {d}] }}
boundary_particles = {boundary}

[[fluids]]
name = "water"
spacing = {spacing}
speed_of_sound = 25.0
quadratic_viscosity = 0.5
linear_viscosity = 0.0

[[bodies]]
fluid = "water"
shape = {{ kind = "box", min = [0, 0, 0], max = [{w}, {hgt}, {d}] }}
"#,
        2.0 * hgt
    ))
}
