//! Spray of the bundled SPlisHSPlasH dam break (`docs/solver.md` §7.1) at half its resolution
//! (4 096 particles of 6.25 cm), with water's surface tension: the share of particles with fewer
//! than 3 neighbours within 2 spacings at t = 1 s. Measured: 4.79 % with the collision on the
//! walls' planes and no kinematic viscosity, 3.54 % with the inset walls alone, 2.10 % with the
//! inset walls and the scene's kinematic viscosity.
mod common;

use std::path::Path;

use liquidsim_sph::Solver;

/// The isolated share at t = 1 s of the coarse scene, with or without its kinematic viscosity.
fn spray(viscous: bool) -> f64 {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes/splishsplash_dam_break.toml");
    let text = std::fs::read_to_string(&path).expect("the bundled scene");
    let mut text = text.replace("spacing = 0.03125", "spacing = 0.0625");
    if !viscous {
        text = text.replace("kinematic_viscosity = 0.01", "kinematic_viscosity = 0.0");
    }
    let mut scene = liquidsim_scene::parse_scene(&text, &path).unwrap_or_else(|e| panic!("{e}"));
    scene.fluids[0].surface_tension = 0.0728;
    let mut s = Solver::new(&scene).unwrap_or_else(|e| panic!("{e}"));
    s.advance_to(1.0).unwrap_or_else(|e| panic!("{e}"));
    common::isolated(&s.frame().positions, 2.0 * 0.0625)
}

#[test]
fn the_viscous_dam_break_holds_its_sheets_together() {
    let (with, without) = (spray(true), spray(false));
    eprintln!(
        "isolated {:.2} % with the kinematic viscosity, {:.2} % without",
        100.0 * with,
        100.0 * without
    );
    assert!(
        with < 0.026,
        "{:.2} % of the particles isolated at 1 s",
        100.0 * with
    );
    assert!(
        without > 1.4 * with,
        "without its viscosity the dam break should throw more spray: {:.2} % against {:.2} %",
        100.0 * without,
        100.0 * with
    );
}
