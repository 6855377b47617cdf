//! Other simulators' particles: SPlisHSPlasH dam-break frames (VTK and PLY) in `tests/data/`.

mod common;

use std::path::PathBuf;

use common::*;
use liquidsim_mcubes::{MeshParams, estimate_spacing, mesh_particles};
use liquidsim_scene::{Medium, io};

fn check(file: &str, radius: f32) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/data")
        .join(file);
    let frame = io::read_particles(&path).unwrap();
    assert!(frame.len() > 1000, "{file}: {} particles", frame.len());
    // SPlisHSPlasH places particles 2 r apart; the estimate must find that.
    let s = estimate_spacing(&frame.positions).unwrap();
    assert!(
        (s / (2.0 * radius) - 1.0).abs() < 0.05,
        "{file}: spacing {s}"
    );
    let params = MeshParams::new(0.5 * s, 2.0 * s).with_spacings(vec![s]);
    let mesh = mesh_particles(&frame, &params, &[], None).unwrap();
    assert!(mesh.is_consistent());
    let tris = region(&mesh, Medium::fluid(0));
    assert_eq!(tris.len(), mesh.triangle_count());
    assert_eq!(manifold_problems(&tris), Vec::<String>::new(), "{file}");
    assert_eq!(zero_area(&mesh), 0, "{file}");
    let v = mesh.signed_volume();
    let expected = frame.len() as f64 * (2.0 * radius as f64).powi(3);
    eprintln!(
        "{file}: {} particles, {} triangles, {} pieces, volume {:+.1}% of N (2r)³",
        frame.len(),
        mesh.triangle_count(),
        components(&tris, mesh.positions.len()),
        100.0 * (v / expected - 1.0)
    );
    // Splashes and droplets round up; a compressed bulk rounds down: within 10 %.
    assert!(
        (v / expected - 1.0).abs() < 0.10,
        "{file}: volume {v} vs {expected}"
    );
}

#[test]
fn splishsplash_vtk_frame_meshes_closed() {
    check("dambreak_r0.025_t0.4.vtk", 0.025);
}

#[test]
fn splishsplash_ply_frame_meshes_closed() {
    check("dambreak_r0.015_t1.0.ply", 0.015);
}
