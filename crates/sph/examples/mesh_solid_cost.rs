//! What a mesh solid costs the solver.
//!
//! `cargo run --release -p liquidsim-sph --example mesh_solid_cost -- lining` builds the
//! boundary of a 100 k-triangle torus (R = 10 cm, r = 4 cm, s = 5 mm) and prints the time;
//! `... -- step sphere|mesh|mesh-spin|sphere-spin N` takes N steps of water dropped on a sphere
//! of radius 6.5 cm, as the analytic sphere or as a 5 120-triangle icosphere, still or spinning
//! at 90°/s about the vertical through its centre (a moving solid: boundary re-posed and
//! collisions in the rest frame each step), for instruction counts under
//! `valgrind --tool=callgrind` (run N = 0 too and subtract: the steps' own cost).
use std::path::Path;
use std::time::Instant;

use glam::Vec3;
use liquidsim_scene::trimesh::{icosphere, torus};
use liquidsim_scene::{MeshSolid, Scene, Shape, TriMesh, parse_scene};
use liquidsim_sph::Solver;

fn scene(text: &str) -> Scene {
    match parse_scene(text, Path::new("example.toml")) {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    }
}

fn mesh(name: &str, (v, f): (Vec<Vec3>, Vec<[u32; 3]>)) -> Shape {
    match TriMesh::new(Path::new(name), v, f) {
        Ok(m) => Shape::Mesh(MeshSolid::from_geometry(name, m)),
        Err(e) => panic!("{e}"),
    }
}

fn lining() {
    let mut s = scene(
        r#"
[simulation]
domain = { min = [-0.2, 0, -0.2], max = [0.2, 0.2, 0.2] }
wall_boundary_particles = false
[[fluids]]
name = "water"
spacing = 0.005
[[solids]]
shape = { kind = "sphere", center = [0, 0.1, 0], radius = 0.01 }
"#,
    );
    let t0 = Instant::now();
    s.solids[0].shape = mesh(
        "torus",
        torus(Vec3::new(0.0, 0.1, 0.0), 0.1, 0.04, 500, 100),
    );
    let t1 = Instant::now();
    let solver = match Solver::new(&s) {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    };
    let t2 = Instant::now();
    println!(
        "100 k-triangle torus: mesh checked and its hierarchy built in {:.3} s; {} boundary \
         particles in {:.3} s",
        (t1 - t0).as_secs_f64(),
        solver.boundary_count(),
        (t2 - t1).as_secs_f64()
    );
}

fn step(kind: &str, n: usize) {
    let mut s = scene(include_str!("sphere_drop.toml"));
    if kind.starts_with("mesh") {
        s.solids[0].shape = mesh("ico", icosphere(Vec3::new(0.0, 0.065, 0.0), 0.065, 4));
    }
    if kind.ends_with("-spin") {
        s.solids[0].spin = Some(liquidsim_scene::Spin {
            axis: Vec3::Y,
            center: Some(Vec3::new(0.0, 0.065, 0.0)),
            degrees_per_second: 90.0,
        });
    }
    let mut solver = match Solver::new(&s) {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    };
    for _ in 0..n {
        if let Err(e) = solver.step() {
            panic!("{e}");
        }
    }
    println!("{kind}: {} steps, {} particles", n, solver.particle_count());
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("step") => step(
            args.get(1).map_or("mesh", String::as_str),
            args.get(2).and_then(|n| n.parse().ok()).unwrap_or(100),
        ),
        _ => lining(),
    }
}
