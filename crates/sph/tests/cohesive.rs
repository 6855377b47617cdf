//! Clavet's cohesive regime: a blob holds together by its own negative pressure, is not glued to
//! walls, and lands as a puddle instead of spreading into a film.

mod common;

use glam::Vec3;
use liquidsim_sph::Solver;

fn blob(gravity: f32, centre_y: f32) -> liquidsim_scene::Scene {
    common::scene(&format!(
        r#"
[simulation]
time_step = 0.001
adaptive_step = true
fps = 30
gravity = [0.0, {gravity}, 0.0]
domain = {{ min = [-0.3, 0.0, -0.3], max = [0.3, 0.5, 0.3] }}
wall_friction = 0.3

[[fluids]]
name = "slime"
spacing = 0.012
pressure = "cohesive"
stiffness = 600.0
near_stiffness = 600.0
linear_viscosity = 20.0
quadratic_viscosity = 2.0
friction = 0.6

[[bodies]]
fluid = "slime"
shape = {{ kind = "sphere", center = [0.0, {centre_y}, 0.0], radius = 0.08 }}
"#
    ))
}

/// Largest horizontal distance of a particle from the body's centre of mass.
fn spread(s: &Solver) -> f32 {
    let f = s.frame();
    let c = f.positions.iter().copied().sum::<Vec3>() / f.len() as f32;
    f.positions
        .iter()
        .map(|p| Vec3::new(p.x - c.x, 0.0, p.z - c.z).length())
        .fold(0.0, f32::max)
}

#[test]
fn weightless_blob_keeps_its_size() {
    let mut s = Solver::new(&blob(0.0, 0.25)).expect("solver");
    let before = spread(&s);
    for _ in 0..30 {
        s.advance_frame().expect("stable");
    }
    let after = spread(&s);
    assert!(
        (after / before - 1.0).abs() < 0.08,
        "radius {before} -> {after}"
    );
}

#[test]
fn dropped_blob_lands_as_a_puddle_not_a_film() {
    let mut s = Solver::new(&blob(-9.81, 0.16)).expect("solver");
    for _ in 0..30 {
        s.advance_frame().expect("stable");
    }
    // A ball of radius 0.08 m falling 8 cm flattens to a puddle; glued to the floor and walls
    // (boundary particles pulling with negative pressure) it spread to the 0.3 m walls, and without
    // the rest-density balance of the near pressure it swelled to ~0.21 m.
    let r = spread(&s);
    assert!(r < 0.18, "the blob spread to {r} m");
    let f = s.frame();
    let top = f.positions.iter().map(|p| p.y).fold(0.0, f32::max);
    assert!(top > 0.02, "the blob is a film {top} m thick");
}
