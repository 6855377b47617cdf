//! Shared helpers of the solver's integration tests: small scenes written as TOML.
#![allow(dead_code)]

use std::collections::HashMap;
use std::path::Path;

use glam::{IVec3, Vec3};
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
    rest_column_with(spacing, w, hgt, d, boundary, 2.0, 1.0)
}

/// [`rest_column`] with interaction radius `h_ratio`·s and boundary spacing `bs`·s.
pub fn rest_column_with(
    spacing: f32,
    w: f32,
    hgt: f32,
    d: f32,
    boundary: bool,
    h_ratio: f32,
    bs: f32,
) -> Scene {
    let h = h_ratio * spacing;
    scene(&format!(
        r#"
[simulation]
time_step = 0.0005
fps = 50
domain = {{ min = [0, 0, 0], max = [{w}, {}, {d}] }}
boundary_particles = {boundary}
boundary_spacing = {bs}

[[fluids]]
name = "water"
spacing = {spacing}
interaction_radius = {h}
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

/// A small dam break (2 000 particles) with a sphere, a capsule and a box in its way; springs and
/// cohesive pressure optional (they exercise every code path).
pub fn small_dam(springs: bool) -> Scene {
    let fluid = if springs {
        r#"pressure = "cohesive"
stiffness = 400.0
near_stiffness = 400.0
spring_stiffness = 300.0
plasticity = 2.0
linear_viscosity = 5.0
quadratic_viscosity = 1.0"#
    } else {
        r#"pressure = "water"
speed_of_sound = 20.0
quadratic_viscosity = 0.5"#
    };
    scene(&format!(
        r#"
[simulation]
time_step = 0.0005
fps = 50
adaptive_step = true
springs = {springs}
wall_friction = 0.2
domain = {{ min = [0, 0, 0], max = [0.3, 0.3, 0.1] }}

[[fluids]]
name = "f"
spacing = 0.01
friction = 0.5
{fluid}

[[bodies]]
fluid = "f"
shape = {{ kind = "box", min = [0, 0, 0], max = [0.1, 0.2, 0.1] }}

[[solids]]
shape = {{ kind = "sphere", center = [0.2, 0.0, 0.05], radius = 0.04 }}
friction = 0.3

[[solids]]
shape = {{ kind = "capsule", a = [0.26, 0.05, 0.0], b = [0.26, 0.05, 0.1], radius = 0.015 }}

[[solids]]
shape = {{ kind = "box", min = [0.12, 0.0, 0.0], max = [0.14, 0.02, 0.1] }}
"#
    ))
}

/// Runs `f` on a rayon pool of `threads` threads (results must not depend on the count).
pub fn on_threads<R: Send>(threads: usize, f: impl FnOnce() -> R + Send) -> R {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("pool")
        .install(f)
}

/// The share of `pts` with fewer than 3 others within `radius`.
pub fn isolated(pts: &[Vec3], radius: f32) -> f64 {
    let key = |p: Vec3| (p / radius).floor().as_ivec3();
    let mut cells: HashMap<IVec3, Vec<usize>> = HashMap::new();
    for (i, &p) in pts.iter().enumerate() {
        cells.entry(key(p)).or_default().push(i);
    }
    let lonely = pts
        .iter()
        .enumerate()
        .filter(|&(i, &p)| {
            let c = key(p);
            let mut n = 0;
            for dz in -1..=1 {
                for dy in -1..=1 {
                    for dx in -1..=1 {
                        for &j in cells
                            .get(&(c + IVec3::new(dx, dy, dz)))
                            .into_iter()
                            .flatten()
                        {
                            n += (j != i && (pts[j] - p).length() < radius) as usize;
                        }
                    }
                }
            }
            n < 3
        })
        .count();
    lonely as f64 / pts.len().max(1) as f64
}
