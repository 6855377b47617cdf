//! Instruction counts (callgrind through gungraun) of one solver step, one mesh and one frame:
//! figures a noisy machine cannot move. `tools/instructions.sh` runs them on one thread and
//! prints each bench's change against the committed baseline of this CPU's kernel set
//! (`benches/instructions/baseline-<features>.txt`); see `docs/performance.md`.
//!
//! - `sph_step::dam_break_10k`: one step of `sph/step/dam_break/10k`'s scene, after five steps
//!   so the column is moving;
//! - `mcubes_frame::dam_break_10k`: the surface of that scene's first frame, clipped by its walls;
//! - `raytrace_frame::glass_sphere_96`: `scenes/glass_sphere.toml` at 96 × 72, 4 samples a pixel.
//!
//! Only the benchmark function is counted; the setup (building the solver, the particles, the
//! world) is not. Each bench runs in a one-thread rayon pool made of the calling thread itself,
//! so every instruction of the stage runs on the thread callgrind counts (a pool worker's
//! instructions would fall outside the benchmark function) and no work stealing moves the count.

use std::hint::black_box;
use std::path::Path;

use gungraun::{LibraryBenchmarkConfig, library_benchmark, library_benchmark_group, main};
use liquidsim_mcubes::{MeshParams, mesh_particles};
use liquidsim_raytrace::{RenderJob, World, render};
use liquidsim_scene::{ParticleFrame, Scene, Shape, populate};
use liquidsim_sph::Solver;

// The several-fluid and emitter scenes of the file are timed by the criterion benches only.
#[allow(dead_code)]
#[path = "scenes/dam_break.rs"]
mod scenes;

fn dam_break(particles: f64) -> Scene {
    match liquidsim_scene::parse_scene(&scenes::dam_break_toml(particles), Path::new("bench.toml"))
    {
        Ok(s) => s,
        Err(e) => panic!("bench scene: {e}"),
    }
}

/// A rayon pool whose one worker is the calling thread.
fn this_thread() -> rayon::ThreadPool {
    match rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .use_current_thread()
        .build()
    {
        Ok(p) => p,
        Err(e) => panic!("{e}"),
    }
}

fn moving_solver() -> (rayon::ThreadPool, Solver) {
    let pool = this_thread();
    let mut solver = match Solver::new(&dam_break(1.0e4)) {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    };
    for _ in 0..5 {
        if let Err(e) = pool.install(|| solver.step()) {
            panic!("{e}");
        }
    }
    (pool, solver)
}

#[library_benchmark]
#[bench::dam_break_10k(setup = moving_solver)]
fn sph_step(input: (rayon::ThreadPool, Solver)) -> Solver {
    let (pool, mut solver) = input;
    if let Err(e) = pool.install(|| solver.step()) {
        panic!("{e}");
    }
    black_box(solver)
}

type MeshInput = (
    rayon::ThreadPool,
    ParticleFrame,
    MeshParams,
    Vec<Shape>,
    Scene,
);

fn first_frame() -> MeshInput {
    let scene = dam_break(1.0e4);
    let frame = match populate::initial_frame(&scene) {
        Ok(f) => f,
        Err(e) => panic!("the bench scene's bodies: {e}"),
    };
    let Some(params) = MeshParams::from_scene(&scene) else {
        panic!("the bench scene has a fluid");
    };
    let solids = scene.solids.iter().map(|s| s.shape.clone()).collect();
    (this_thread(), frame, params, solids, scene)
}

#[library_benchmark]
#[bench::dam_break_10k(setup = first_frame)]
fn mcubes_frame(input: MeshInput) -> usize {
    let (pool, frame, params, solids, scene) = input;
    match pool.install(|| mesh_particles(&frame, &params, &solids, Some(scene.simulation.domain))) {
        Ok(mesh) => black_box(mesh.triangle_count()),
        Err(e) => panic!("{e}"),
    }
}

fn glass_sphere() -> (rayon::ThreadPool, World, RenderJob) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/glass_sphere.toml");
    let scene = match liquidsim_scene::load_scene(&path) {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    };
    let world = match World::new(&scene, &[]) {
        Ok(w) => w,
        Err(e) => panic!("{e}"),
    };
    let mut job = RenderJob::from_world(&world);
    job.width = 96;
    job.height = 72;
    job.supersamples = 4;
    (this_thread(), world, job)
}

#[library_benchmark]
#[bench::glass_sphere_96(setup = glass_sphere)]
fn raytrace_frame(input: (rayon::ThreadPool, World, RenderJob)) -> bool {
    let (pool, world, job) = input;
    black_box(pool.install(|| render(&world, &job, None, &|_| {}).is_ok()))
}

library_benchmark_group!(
    name = stages,
    benchmarks = [sph_step, mcubes_frame, raytrace_frame]
);

main!(
    config = LibraryBenchmarkConfig::default().env("RAYON_NUM_THREADS", "1");
    library_benchmark_groups = stages
);
