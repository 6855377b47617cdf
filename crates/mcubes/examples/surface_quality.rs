//! Prints the surface-quality figures of `docs/surface.md` §8 at the scene defaults (cell s/2,
//! kernel radius 2 s, iso 0.6), with the isotropic field beside them: the settled pool's
//! free-surface tilt, a jittered sheet's tilt, and the volumes of jittered spheres of 100 000
//! particles and of radius 10 s. The measures are the tests' (`tests/common`).

#[path = "../tests/common/mod.rs"]
mod common;

use common::*;
use glam::Vec3;
use liquidsim_mcubes::{MeshParams, mesh_particles};

fn defaults(s: f32, anisotropic: bool) -> MeshParams {
    let mut p = MeshParams::new(0.5 * s, 2.0 * s).with_spacings(vec![s]);
    p.anisotropic = anisotropic;
    p
}

fn main() -> Result<(), liquidsim_mcubes::MeshError> {
    let (pool, domain) = pool();
    let s = 0.01;
    let sheet = lattice(Vec3::ZERO, [30, 1, 30], s, 0.1, 5, |_| true);
    let big = 0.02 * (100_000f32 * 3.0 / (4.0 * std::f32::consts::PI)).cbrt();
    let spheres = [
        ("sphere of 100 000", sphere(big, 0.02, 42), 0.02),
        ("sphere of radius 10 s", sphere(10.0 * s, s, 7), s),
    ];
    for aniso in [false, true] {
        let mesh = mesh_particles(&pool, &defaults(s, aniso), &[], Some(domain))?;
        let (tilt, _) = pool_tilt(&mesh, domain);
        println!("anisotropic {aniso}: settled pool {tilt:.3}° RMS tilt");
        let mesh = mesh_particles(&frame(sheet.clone()), &defaults(s, aniso), &[], None)?;
        let (tilt, _) = rms_tilt(&mesh, |c, _| {
            c.x > 3.0 * s && c.x < 27.0 * s && c.z > 3.0 * s && c.z < 27.0 * s
        });
        println!("anisotropic {aniso}: sheet {tilt:.3}° RMS tilt");
        for (name, p, spacing) in &spheres {
            let mesh = mesh_particles(&frame(p.clone()), &defaults(*spacing, aniso), &[], None)?;
            let expected = p.len() as f64 * (*spacing as f64).powi(3);
            let err = 100.0 * (mesh.signed_volume() / expected - 1.0);
            println!("anisotropic {aniso}: {name}: volume {err:+.3} %");
        }
    }
    Ok(())
}
