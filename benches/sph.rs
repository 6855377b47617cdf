//! Benches of the sph crate (names `sph/...`, stable across changes: the performance record).
//!
//! `sph/step/dam_break/{10k,100k,1m}`: one solver step of the classic dam break (a column twice
//! as tall as wide at one end of a 1 m tank, as `scenes/dam_break.toml`) with the spacing chosen
//! for the particle count; water regime, boundary particles on, springs off, fixed step
//! with c·dt/h = 0.8 (0.66 ms at 10k, 0.14 ms at 1m).
//! The state evolves across iterations (the column collapses), as in a real run.
//!
//! `sph/step/dam_break_emitting/100k`: the same step with an emitter running (two particles a
//! step); `sph/step/four_layers/100k`: four fluids of mass 1–4 stacked upside down, at the
//! same stability number (the several-fluid terms in the cells where the fluids meet).
//!
//! `sph/boundary/mesh_100k`: building the solver (checking nothing: the mesh is given) with a
//! 100 k-triangle torus as a solid at s = 5 mm, its lining the work; `sph/step/sphere_drop/
//! {analytic,mesh}`: one step of 2 744 particles of water falling on a sphere, the analytic one or
//! a 5 120-triangle icosphere (the cost of a mesh solid's collisions).
use std::path::Path;

use criterion::{Criterion, SamplingMode, criterion_group, criterion_main};
use liquidsim_sph::Solver;

#[path = "scenes/dam_break.rs"]
mod scenes;

fn dam_break(particles: f64) -> liquidsim_scene::Scene {
    parse(&scenes::dam_break_toml(particles))
}

fn parse(text: &str) -> liquidsim_scene::Scene {
    match liquidsim_scene::parse_scene(text, Path::new("bench.toml")) {
        Ok(s) => s,
        Err(e) => panic!("bench scene: {e}"),
    }
}

fn step(c: &mut Criterion) {
    let mut g = c.benchmark_group("sph/step/dam_break");
    g.sampling_mode(SamplingMode::Flat);
    for (name, n, samples, secs) in [
        ("10k", 1.0e4, 30, 3.0),
        ("100k", 1.0e5, 10, 5.0),
        ("1m", 1.0e6, 10, 10.0),
    ] {
        let scene = dam_break(n);
        let mut solver = match Solver::new(&scene) {
            Ok(s) => s,
            Err(e) => panic!("{e}"),
        };
        // Let the column start moving so the bench sees a flowing state, not a lattice.
        for _ in 0..5 {
            if let Err(e) = solver.step() {
                panic!("{e}");
            }
        }
        eprintln!(
            "sph/step/dam_break/{name}: {} particles, {} boundary, {:.0} bytes per particle",
            solver.particle_count(),
            solver.boundary_count(),
            solver.memory_bytes() as f64 / solver.particle_count() as f64
        );
        g.sample_size(samples);
        g.warm_up_time(std::time::Duration::from_secs_f64(secs / 3.0));
        g.measurement_time(std::time::Duration::from_secs_f64(secs));
        g.bench_function(name, |b| {
            b.iter(|| {
                if let Err(e) = solver.step() {
                    panic!("{e}");
                }
            })
        });
    }
    g.finish();
}

/// One step of each of the several-fluid, emitter and surface-tension scenes at 100 k particles.
fn step_features(c: &mut Criterion) {
    for (group, text) in [
        ("sph/step/four_layers", scenes::four_layers_toml(1.0e5)),
        (
            "sph/step/dam_break_emitting",
            scenes::dam_break_emitting_toml(1.0e5),
        ),
        (
            "sph/step/dam_break_tension",
            scenes::dam_break_tension_toml(1.0e5),
        ),
    ] {
        let mut g = c.benchmark_group(group);
        g.sampling_mode(SamplingMode::Flat);
        let mut solver = match Solver::new(&parse(&text)) {
            Ok(s) => s,
            Err(e) => panic!("{group}: {e}"),
        };
        for _ in 0..5 {
            if let Err(e) = solver.step() {
                panic!("{e}");
            }
        }
        eprintln!(
            "{group}/100k: {} particles, {} boundary, {:.0} bytes per particle",
            solver.particle_count(),
            solver.boundary_count(),
            solver.memory_bytes() as f64 / solver.particle_count() as f64
        );
        g.sample_size(10);
        g.warm_up_time(std::time::Duration::from_secs_f64(5.0 / 3.0));
        g.measurement_time(std::time::Duration::from_secs_f64(5.0));
        g.bench_function("100k", |b| {
            b.iter(|| {
                if let Err(e) = solver.step() {
                    panic!("{e}");
                }
            })
        });
        g.finish();
    }
}

fn mesh_shape((v, f): (Vec<glam::Vec3>, Vec<[u32; 3]>)) -> liquidsim_scene::Shape {
    match liquidsim_scene::TriMesh::new(Path::new("bench"), v, f) {
        Ok(m) => {
            liquidsim_scene::Shape::Mesh(liquidsim_scene::MeshSolid::from_geometry("bench", m))
        }
        Err(e) => panic!("{e}"),
    }
}

/// The lining of a 100 k-triangle mesh solid.
fn boundary(c: &mut Criterion) {
    let mut scene = parse(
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
    let centre = glam::Vec3::new(0.0, 0.1, 0.0);
    scene.solids[0].shape =
        mesh_shape(liquidsim_scene::trimesh::torus(centre, 0.1, 0.04, 500, 100));
    let mut g = c.benchmark_group("sph/boundary");
    g.sample_size(10);
    g.bench_function("mesh_100k", |b| {
        b.iter(|| match Solver::new(&scene) {
            Ok(s) => s.boundary_count(),
            Err(e) => panic!("{e}"),
        })
    });
    g.finish();
}

/// A step with the analytic sphere against the same step with an icosphere.
fn step_mesh_solid(c: &mut Criterion) {
    let text = include_str!("../crates/sph/examples/sphere_drop.toml");
    let mut g = c.benchmark_group("sph/step/sphere_drop");
    g.sample_size(20);
    for name in ["analytic", "mesh"] {
        let mut scene = parse(text);
        if name == "mesh" {
            let centre = glam::Vec3::new(0.0, 0.065, 0.0);
            scene.solids[0].shape =
                mesh_shape(liquidsim_scene::trimesh::icosphere(centre, 0.065, 4));
        }
        let mut solver = match Solver::new(&scene) {
            Ok(s) => s,
            Err(e) => panic!("{e}"),
        };
        g.bench_function(name, |b| {
            b.iter(|| {
                if let Err(e) = solver.step() {
                    panic!("{e}");
                }
            })
        });
    }
    g.finish();
}

criterion_group!(benches, step, step_features, boundary, step_mesh_solid);
criterion_main!(benches);
