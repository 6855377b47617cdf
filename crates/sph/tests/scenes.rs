//! The bundled scenes build, conserve their particles (those present plus what their emitters'
//! schedules bring) and keep every particle inside the domain over their first frames (release
//! mode; the full runs are `liquidsim simulate`'s job).
use std::path::Path;

use liquidsim_sph::Solver;

fn check(name: &str, frames: u64) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenes")
        .join(name);
    let scene = liquidsim_scene::load_scene(&path).unwrap_or_else(|e| panic!("{e}"));
    let mut s = Solver::new(&scene).unwrap_or_else(|e| panic!("{name}: {e}"));
    let n = s.particle_count();
    assert!(n > 0, "{name} has particles");
    let dom = scene.simulation.domain;
    for _ in 0..frames {
        s.advance_frame().unwrap_or_else(|e| panic!("{name}: {e}"));
        let brought = liquidsim_sph::emit::scheduled_particles(&scene, s.time()) as usize;
        assert_eq!(s.particle_count(), n + brought, "{name}: particle count");
        let f = s.frame();
        assert!(
            f.positions.iter().all(|&p| dom.contains(p)),
            "{name}: a particle left the domain"
        );
    }
    let st = s.stats();
    assert!(
        st.mean_density_error < 0.03,
        "{name}: density error {}",
        st.mean_density_error
    );
}

#[test]
fn dam_break() {
    check("dam_break.toml", 2);
}

#[test]
fn water_surface() {
    check("water_surface.toml", 3);
}

#[test]
fn honey() {
    check("honey.toml", 6);
}

#[test]
fn splishsplash_dam_break() {
    check("splishsplash_dam_break.toml", 1);
}

#[test]
fn green_blob() {
    check("green_blob.toml", 2);
}

#[test]
fn red_fountain() {
    check("red_fountain.toml", 3);
}

#[test]
fn four_layers() {
    check("four_layers.toml", 2);
}
