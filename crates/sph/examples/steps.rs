//! Step timing driver (`steps PARTICLES STEPS`): the `sph/step/dam_break` bench scene, five
//! warm-up steps, then STEPS timed steps with the per-phase split.
use std::path::Path;

use liquidsim_sph::Solver;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let particles: f64 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(1.0e4);
    let steps: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(50);
    let s = (0.025 / particles).cbrt();
    let dt = 0.8 * 2.0 * s / 33.0;
    let text = format!(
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
    );
    let scene = match liquidsim_scene::parse_scene(&text, Path::new("bench.toml")) {
        Ok(s) => s,
        Err(e) => panic!("scene: {e}"),
    };
    let mut solver = match Solver::new(&scene) {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    };
    for _ in 0..5 {
        if let Err(e) = solver.step() {
            panic!("{e}");
        }
    }
    let t0 = solver.phase_times();
    let start = std::time::Instant::now();
    for _ in 0..steps {
        if let Err(e) = solver.step() {
            panic!("{e}");
        }
    }
    let wall = start.elapsed().as_secs_f64() / steps as f64;
    let p = solver.phase_times().since(&t0);
    let ms = |x: f64| 1e3 * x / steps as f64;
    println!(
        "{} particles: {:.3} ms/step; neighbours {:.3} external {:.3} viscosity {:.3} springs {:.3} relaxation {:.3} collisions {:.3}",
        solver.particle_count(),
        wall * 1e3,
        ms(p.neighbours),
        ms(p.external),
        ms(p.viscosity),
        ms(p.springs),
        ms(p.relaxation),
        ms(p.collisions)
    );
    let f = solver.frame();
    let mut hsh = 0u64;
    for q in &f.positions {
        for c in q.to_array() {
            hsh = hsh
                .wrapping_mul(0x100000001b3)
                .wrapping_add(c.to_bits() as u64);
        }
    }
    println!("state hash {hsh:016x}");
}
