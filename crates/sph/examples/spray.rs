//! Spray measure: runs a scene file to time T with every fluid's surface tension set to SIGMA
//! N/m (`spray SCENE T SIGMA`) and prints the share of isolated particles, those with fewer than
//! 3 neighbours within 2 particle spacings (`docs/performance.md`, "Surface tension").
use std::path::Path;

use liquidsim_sph::Solver;

#[path = "../tests/common/mod.rs"]
mod common;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let path = args
        .get(1)
        .map_or("scenes/splishsplash_dam_break.toml", String::as_str);
    let t: f64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1.0);
    let sigma: f32 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(0.0728);
    let mut scene = match liquidsim_scene::load_scene(Path::new(path)) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    for f in &mut scene.fluids {
        f.surface_tension = sigma;
    }
    let s = scene
        .fluids
        .iter()
        .map(|f| f.spacing)
        .fold(f32::MAX, f32::min);
    let mut solver = match Solver::new(&scene) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    };
    let start = std::time::Instant::now();
    if let Err(e) = solver.advance_to(t) {
        eprintln!("{e}");
        std::process::exit(1);
    }
    let f = solver.frame();
    let st = solver.stats();
    println!(
        "{path} t = {t} s, surface tension {sigma} N/m: {} particles, isolated {:.2} % \
         (fewer than 3 within 2 spacings), front x {:.3} m, {} steps, {:.1} s wall",
        f.len(),
        100.0 * common::isolated(&f.positions, 2.0 * s),
        st.leading_edge_x,
        solver.step_count(),
        start.elapsed().as_secs_f64()
    );
}
