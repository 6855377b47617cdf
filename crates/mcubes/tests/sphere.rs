//! A jittered lattice sphere of particles: closed, outward, one piece, the right volume and area.

mod common;

use common::*;
use liquidsim_mcubes::{MeshParams, mesh_particles};
use liquidsim_scene::{Medium, Mesh};

const S: f32 = 0.01;

fn mesh(smoothing: u32) -> (Mesh, usize) {
    let positions = sphere(10.0 * S, S, 7);
    let n = positions.len();
    let mut params = MeshParams::new(0.5 * S, 2.0 * S).with_spacings(vec![S]);
    params.smoothing_iterations = smoothing;
    (
        mesh_particles(&frame(positions), &params, &[], None).unwrap(),
        n,
    )
}

fn check(mesh: &Mesh, n: usize, area_tol: f64) {
    assert!(mesh.is_consistent());
    let tris = region(mesh, Medium::fluid(0));
    assert_eq!(tris.len(), mesh.triangle_count());
    assert_eq!(manifold_problems(&tris), Vec::<String>::new());
    assert_eq!(components(&tris, mesh.positions.len()), 1);
    assert_eq!(zero_area(mesh), 0);
    let expected = n as f64 * (S as f64).powi(3);
    let v = mesh.signed_volume();
    let r = (3.0 * v / (4.0 * std::f64::consts::PI)).cbrt();
    let sphere_area = 4.0 * std::f64::consts::PI * r * r;
    let a = mesh.area();
    eprintln!(
        "particles {n}, triangles {}, volume {:+.3}%, area {:+.3}% of the sphere of that volume",
        mesh.triangle_count(),
        100.0 * (v / expected - 1.0),
        100.0 * (a / sphere_area - 1.0)
    );
    // Measured +0.56 % (+1.46 % before the anisotropic kernels' centres moved in for the sag of
    // their rims on a curved surface).
    assert!(
        (v / expected - 1.0).abs() < 0.01,
        "volume {v} vs {expected}"
    );
    assert!(
        (a / sphere_area - 1.0).abs() < area_tol,
        "area {a} vs {sphere_area}"
    );
    // Outward: vertex normals agree with the direction from the centre.
    let centre: glam::Vec3 =
        mesh.positions.iter().copied().sum::<glam::Vec3>() / mesh.positions.len() as f32;
    let outward = mesh
        .positions
        .iter()
        .zip(&mesh.normals)
        .filter(|(p, n)| (**p - centre).dot(**n) > 0.0)
        .count();
    assert_eq!(outward, mesh.positions.len());
}

#[test]
fn sphere_is_closed_outward_and_the_right_size() {
    let (m, n) = mesh(0);
    check(&m, n, 0.05);
}

#[test]
fn smoothed_sphere_area_within_one_percent() {
    let (m, n) = mesh(10);
    check(&m, n, 0.01);
}

#[test]
fn flat_normals_are_unit_and_outward() {
    let positions = sphere(6.0 * S, S, 3);
    let mut params = MeshParams::new(0.5 * S, 2.0 * S).with_spacings(vec![S]);
    params.smooth_normals = false;
    let mesh = mesh_particles(&frame(positions), &params, &[], None).unwrap();
    assert!(mesh.triangle_count() > 1000);
    for (p, n) in mesh.positions.iter().zip(&mesh.normals) {
        assert!((n.length() - 1.0).abs() < 1e-4);
        assert!(p.dot(*n) > 0.0, "inward normal at {p}");
    }
}
