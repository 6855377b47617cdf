//! Step probe on the bench scene (`benches/sph.rs`, the dam break): `step N WARM STEPS`
//! builds the scene for N particles, takes WARM steps, then times STEPS steps and prints the
//! time per step, the bytes the solver holds per particle, the phase split and a checksum of the state (to compare code changes and
//! thread counts). `step N WARM STEPS FILE` loads the warmed state from the checkpoint FILE if
//! it exists, else writes it there after the warm steps (so callgrind need not run them).
//! `SPH_SCENE=four_layers`, `SPH_SCENE=dam_break_emitting` or `SPH_SCENE=dam_break_tension` takes
//! the other bench scenes.
use std::path::Path;

use liquidsim_sph::Solver;

#[path = "../../../benches/scenes/dam_break.rs"]
mod scenes;

fn dam_break(particles: f64) -> Result<liquidsim_scene::Scene, String> {
    let text = match std::env::var("SPH_SCENE").as_deref() {
        Ok("four_layers") => scenes::four_layers_toml(particles),
        Ok("dam_break_emitting") => scenes::dam_break_emitting_toml(particles),
        Ok("dam_break_tension") => scenes::dam_break_tension_toml(particles),
        Ok("dam_break") | Err(_) => scenes::dam_break_toml(particles),
        Ok(other) => return Err(format!("SPH_SCENE={other}: not a bench scene")),
    };
    liquidsim_scene::parse_scene(&text, Path::new("bench.toml")).map_err(|e| e.to_string())
}

/// CPU time of all threads of this process in seconds (Linux `schedstat`; 0 elsewhere): unlike
/// wall time, it does not count the time other jobs on a shared machine hold the cores.
fn cpu_seconds() -> f64 {
    let Ok(tasks) = std::fs::read_dir("/proc/self/task") else {
        return 0.0;
    };
    tasks
        .flatten()
        .filter_map(|t| std::fs::read_to_string(t.path().join("schedstat")).ok())
        .filter_map(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .sum::<f64>()
        * 1e-9
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let arg = |k: usize, d: f64| args.get(k).and_then(|s| s.parse().ok()).unwrap_or(d);
    let (n, warm, steps) = (arg(1, 1e4), arg(2, 400.0) as u64, arg(3, 50.0) as u64);
    let run = || -> Result<(), String> {
        let scene = dam_break(n)?;
        let file = args.get(4).map(Path::new);
        let mut s = match file.map(std::fs::read) {
            Some(Ok(bytes)) => {
                Solver::from_state_bytes(&scene, &bytes).map_err(|e| e.to_string())?
            }
            _ => {
                let mut s = Solver::new(&scene).map_err(|e| e.to_string())?;
                for _ in 0..warm {
                    s.step().map_err(|e| e.to_string())?;
                }
                if let Some(f) = file {
                    std::fs::write(f, s.state_bytes()).map_err(|e| e.to_string())?;
                }
                s
            }
        };
        // SPH_PORTABLE=1 runs the portable kernels instead of the wide ones.
        s.set_wide_kernels(std::env::var_os("SPH_PORTABLE").is_none());
        let p0 = s.phase_times();
        let c0 = cpu_seconds();
        let t = std::time::Instant::now();
        for _ in 0..steps {
            s.step().map_err(|e| e.to_string())?;
        }
        let w = t.elapsed().as_secs_f64();
        let cpu = cpu_seconds() - c0;
        let ph = s.phase_times().since(&p0);
        let bytes = s.state_bytes();
        let sum = bytes.iter().fold(0xcbf29ce484222325u64, |h, &b| {
            (h ^ b as u64).wrapping_mul(0x100000001b3)
        });
        let per = |x: f64| x * 1e3 / steps.max(1) as f64;
        println!(
            "particles {} boundary {} memory {:.0} B/particle steps {} per step {:.3} ms, cpu {:.3} ms (nbr {:.3} ext {:.3} visc {:.3} relax {:.3} coll {:.3}) state {sum:016x}",
            s.particle_count(),
            s.boundary_count(),
            s.memory_bytes() as f64 / s.particle_count().max(1) as f64,
            steps,
            per(w),
            per(cpu),
            per(ph.neighbours),
            per(ph.external),
            per(ph.viscosity),
            per(ph.relaxation),
            per(ph.collisions)
        );
        Ok(())
    };
    if let Err(e) = run() {
        eprintln!("{e}");
        std::process::exit(1);
    }
}
