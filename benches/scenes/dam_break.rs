//! The bench scene of `sph/step/dam_break/*`, shared by `benches/sph.rs` and the step probe
//! `crates/sph/examples/step.rs` (both include this file), so the two always time one scene.

/// The classic dam break (a column 0.25 × 0.5 × 0.2 m at one end of a 1 m tank) with about
/// `particles` fluid particles, as the TOML of a scene.
pub fn dam_break_toml(particles: f64) -> String {
    // The column is 0.25 × 0.5 × 0.2 m: N = 0.025 / s³.
    let s = (0.025 / particles).cbrt();
    // c·dt/h = 0.8 at every resolution (h = 2 s, c = 33 m/s).
    let dt = 0.8 * 2.0 * s / 33.0;
    format!(
        r#"
name = "dam_break_bench"
[simulation]
time_step = {dt}
fps = 30
domain = {{ min = [0, 0, 0], max = [1.0, 0.7, 0.2] }}

[[fluids]]
name = "water"
spacing = {s}
pressure = "water"
speed_of_sound = 33.0
quadratic_viscosity = 0.5

[[bodies]]
fluid = "water"
shape = {{ kind = "box", min = [0, 0, 0], max = [0.25, 0.5, 0.2] }}
"#
    )
}
