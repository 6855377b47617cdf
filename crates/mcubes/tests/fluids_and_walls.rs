//! Several fluids (a shared interface) and walls (flush, volume kept); determinism; empty input.

mod common;

use common::*;
use glam::Vec3;
use liquidsim_mcubes::{MeshError, MeshParams, mesh_particles};
use liquidsim_scene::{Aabb, FaceSides, Medium, Mesh, ParticleFrame, Shape};

const S: f32 = 0.01;

fn params() -> MeshParams {
    MeshParams::new(0.5 * S, 2.0 * S).with_spacings(vec![S, S])
}

/// Two 12 s cubes of fluids 0 and 1 side by side, touching at x = 12 s.
fn two_blocks() -> ParticleFrame {
    let a = lattice(Vec3::ZERO, [12; 3], S, 0.1, 1, |_| true);
    let b = lattice(Vec3::new(12.0 * S, 0.0, 0.0), [12; 3], S, 0.1, 2, |_| true);
    let mut f = frame(a.clone());
    f.positions.extend(&b);
    f.velocities.resize(f.positions.len(), Vec3::ZERO);
    f.fluid_ids.resize(f.positions.len(), 1);
    f
}

#[test]
fn two_fluids_share_one_closed_interface() {
    let f = two_blocks();
    let mesh = mesh_particles(&f, &params(), &[], None).unwrap();
    assert!(mesh.is_consistent());
    let block = 1728.0 * (S as f64).powi(3);
    let mut used = [
        vec![false; mesh.positions.len()],
        vec![false; mesh.positions.len()],
    ];
    for (k, fluid) in [Medium::fluid(0), Medium::fluid(1)].into_iter().enumerate() {
        let tris = region(&mesh, fluid);
        assert_eq!(manifold_problems(&tris), Vec::<String>::new(), "fluid {k}");
        assert_eq!(components(&tris, mesh.positions.len()), 1, "fluid {k}");
        let v = volume(&mesh, &tris);
        eprintln!(
            "fluid {k}: volume {:+.2}% of its block",
            100.0 * (v / block - 1.0)
        );
        assert!(
            (v / block - 1.0).abs() < 0.03,
            "fluid {k} volume {v} vs {block}"
        );
        for t in &tris {
            for &i in t {
                used[k][i as usize] = true;
            }
        }
    }
    // The interface: faces between the fluids, their vertices shared by both regions, on the plane.
    let interface: Vec<&[u32; 3]> = mesh
        .triangles
        .iter()
        .zip(&mesh.sides)
        .filter(|(_, s)| {
            **s == FaceSides {
                back: Medium::fluid(0),
                front: Medium::fluid(1),
            }
        })
        .map(|(t, _)| t)
        .collect();
    assert!(interface.len() > 100, "{} interface faces", interface.len());
    let area: f64 = interface
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
            0.5 * (b - a).cross(c - a).length() as f64
        })
        .sum();
    let square = (12.0 * S as f64).powi(2);
    assert!(
        area > 0.8 * square && area < 1.05 * square,
        "interface area {area}"
    );
    for t in &interface {
        for &i in *t {
            assert!(used[0][i as usize] && used[1][i as usize]);
            let x = mesh.positions[i as usize].x;
            assert!(
                (x - 12.0 * S).abs() < 0.5 * S,
                "interface vertex at x = {x}"
            );
        }
    }
    // No air between them: no fluid–air face inside the contact square.
    for (t, s) in mesh.triangles.iter().zip(&mesh.sides) {
        if s.front.is_air() {
            let c = t.map(|i| mesh.positions[i as usize]).iter().sum::<Vec3>() / 3.0;
            let inside_square = (c.y - 6.0 * S).abs() < 4.0 * S && (c.z - 6.0 * S).abs() < 4.0 * S;
            assert!(
                !(inside_square && (c.x - 12.0 * S).abs() < 2.0 * S),
                "air face in the contact at {c}"
            );
        }
    }
}

fn floor_block(domain: Option<Aabb>, solids: &[Shape], anisotropic: bool) -> (Mesh, f64) {
    // A 24 × 12 × 24 block whose lowest particles sit half a spacing above the floor y = 0 (the
    // kernel rounds the free edges, ≈ 0.4 s³ lost per s of edge: the block must be large enough).
    let p = lattice(Vec3::ZERO, [24, 12, 24], S, 0.1, 3, |_| true);
    let n = p.len();
    let mut params = params();
    params.anisotropic = anisotropic;
    let mesh = mesh_particles(&frame(p), &params, solids, domain).unwrap();
    (mesh, n as f64 * (S as f64).powi(3))
}

/// The isotropic field keeps a block's volume within 1 %; anisotropic kernels round its free edges
/// and corners further (their particles' centres move inwards on two or three sides: measured −2.8 %
/// on the floor, −2.7 % in the corner, where a sphere keeps its volume within 0.3 %).
fn volume_tolerance(anisotropic: bool) -> f64 {
    if anisotropic { 0.03 } else { 0.01 }
}

fn check_flush(mesh: &Mesh, expected: f64, what: &str, tolerance: f64) {
    assert!(mesh.is_consistent());
    let tris = region(mesh, Medium::fluid(0));
    assert_eq!(manifold_problems(&tris), Vec::<String>::new(), "{what}");
    assert_eq!(components(&tris, mesh.positions.len()), 1, "{what}");
    let v = mesh.signed_volume();
    eprintln!("{what}: volume {:+.3}%", 100.0 * (v / expected - 1.0));
    assert!(
        (v / expected - 1.0).abs() < tolerance,
        "{what}: volume {v} vs {expected}"
    );
    let lowest = mesh
        .positions
        .iter()
        .map(|p| p.y)
        .fold(f32::INFINITY, f32::min);
    assert!(
        lowest >= -1e-6,
        "{what}: a vertex inside the floor at y = {lowest}"
    );
    assert!(
        lowest <= 1e-6,
        "{what}: the surface does not reach the floor ({lowest})"
    );
}

#[test]
fn block_on_the_floor_is_flush_and_keeps_its_volume() {
    let floor = Shape::HalfSpace {
        point: Vec3::ZERO,
        normal: Vec3::Y,
    };
    for aniso in [false, true] {
        let (mesh, v) = floor_block(None, std::slice::from_ref(&floor), aniso);
        check_flush(&mesh, v, "half-space floor", volume_tolerance(aniso));
    }
    // Without clipping the surface floats above the floor and the volume is short.
    let (free, v) = floor_block(None, &[], false);
    let lowest = free
        .positions
        .iter()
        .map(|p| p.y)
        .fold(f32::INFINITY, f32::min);
    assert!(lowest < 0.0 || free.signed_volume() < 0.99 * v);
}

#[test]
fn block_in_a_domain_corner_is_flush_on_three_walls() {
    let domain = Aabb::new(Vec3::ZERO, Vec3::new(0.5, 0.3, 0.5));
    for aniso in [false, true] {
        let (mesh, v) = floor_block(Some(domain), &[], aniso);
        check_flush(&mesh, v, "domain corner", volume_tolerance(aniso));
        let lowest = |a: usize| {
            mesh.positions
                .iter()
                .map(|p| p[a])
                .fold(f32::INFINITY, f32::min)
        };
        assert!(lowest(0).abs() < 1e-6 && lowest(2).abs() < 1e-6);
    }
}

fn bits(m: &Mesh) -> Vec<u32> {
    let mut out = Vec::new();
    for (p, n) in m.positions.iter().zip(&m.normals) {
        out.extend(p.to_array().map(f32::to_bits));
        out.extend(n.to_array().map(f32::to_bits));
    }
    for (t, s) in m.triangles.iter().zip(&m.sides) {
        out.extend(t);
        out.push(s.front.0 as u32);
        out.push(s.back.0 as u32);
    }
    out
}

#[test]
fn same_bytes_with_one_and_two_threads() {
    let mut f = two_blocks();
    // Add a sphere of a third fluid on top and a floor, to exercise every path.
    for p in sphere(5.0 * S, S, 9) {
        f.positions.push(p + Vec3::new(12.0 * S, 16.0 * S, 6.0 * S));
        f.velocities.push(Vec3::ZERO);
        f.fluid_ids.push(2);
    }
    let floor = [Shape::HalfSpace {
        point: Vec3::ZERO,
        normal: Vec3::Y,
    }];
    let mut p = params();
    p.smoothing_iterations = 3;
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| mesh_particles(&f, &p, &floor, None).unwrap())
    };
    let one = run(1);
    let two = run(2);
    assert!(one.triangle_count() > 1000);
    assert_eq!(bits(&one), bits(&two));
}

#[test]
fn empty_input_gives_an_empty_mesh() {
    let m = mesh_particles(&ParticleFrame::default(), &params(), &[], None).unwrap();
    assert!(m.is_empty() && m.positions.is_empty());
    // A lone particle is a small closed droplet.
    let m = mesh_particles(&frame(vec![Vec3::ONE]), &params(), &[], None).unwrap();
    assert_eq!(manifold_problems(&m.triangles), Vec::<String>::new());
    assert!(m.signed_volume() > 0.0);
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let mut f = frame(vec![Vec3::ZERO, Vec3::NAN]);
    assert_eq!(
        mesh_particles(&f, &params(), &[], None),
        Err(MeshError::NonFinitePosition { index: 1 })
    );
    f.positions.pop();
    assert!(matches!(
        mesh_particles(&f, &params(), &[], None),
        Err(MeshError::InconsistentFrame { .. })
    ));
    let mut bad = params();
    bad.cell_size = 0.0;
    assert!(matches!(
        mesh_particles(&frame(vec![Vec3::ZERO]), &bad, &[], None),
        Err(MeshError::InvalidParameter { .. })
    ));
    let spread = frame(vec![Vec3::ZERO, Vec3::splat(1e6)]);
    assert!(matches!(
        mesh_particles(&spread, &params(), &[], None),
        Err(MeshError::GridTooLarge { .. })
    ));
}
