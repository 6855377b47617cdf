//! Throughput probe: runs a scene file for N frames, prints statistics per frame and the
//! simulated seconds per wall-clock second (`probe SCENE [FRAMES]`).
use std::path::Path;

use liquidsim_sph::Solver;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let path = args
        .get(1)
        .map(String::as_str)
        .unwrap_or("scenes/dam_break.toml");
    let frames: u64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(30);
    let scene = match liquidsim_scene::load_scene(Path::new(path)) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    let mut s = match Solver::new(&scene) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    };
    println!(
        "particles {} boundary {} courant {:.3} k {:?}",
        s.particle_count(),
        s.boundary_count(),
        s.courant_number(),
        s.fluid_params()[0]
    );
    let start = std::time::Instant::now();
    let mut worst = 0f64;
    for _ in 0..frames {
        if let Err(e) = s.advance_frame() {
            eprintln!("{e}");
            std::process::exit(1);
        }
        let st = s.stats();
        let fr = s.frame();
        let (ylo, yhi) = fr
            .positions
            .iter()
            .fold((f32::MAX, f32::MIN), |(a, b), p| (a.min(p.y), b.max(p.y)));
        worst = worst.max(st.mean_density_error);
        println!(
            "f {:4} t {:.3} height {:.3} steps {:6} err {:.4} max {:.3} vmax {:.3} ke {:.4e} edge {:.3} wall {:.2}s",
            s.frame_index(),
            st.time,
            yhi - ylo,
            st.steps,
            st.mean_density_error,
            st.max_density_error,
            st.max_speed,
            st.kinetic_energy,
            st.leading_edge_x,
            start.elapsed().as_secs_f64()
        );
    }
    let w = start.elapsed().as_secs_f64();
    println!(
        "sim-s per wall-s {:.4}; worst mean density error {:.4}; per step {:.3} ms; phases {:?}",
        s.time() / w,
        worst,
        w * 1e3 / s.step_count() as f64,
        s.phase_times()
    );
}
