//! Anisotropic kernels at the scene defaults (cell s/2, kernel radius 2 s, iso 0.6): a settled
//! pool's free surface is flatter, a sheet one particle thick meshes as one flat closed slab, a
//! jittered sphere of 100 000 particles keeps its volume; `anisotropic = false` is the isotropic
//! field bit for bit.

mod common;

use common::*;
use glam::Vec3;
use liquidsim_mcubes::{MeshParams, mesh_particles};
use liquidsim_scene::{Aabb, Medium, Mesh, ParticleFrame, Shape};

/// The scene defaults for spacing `s`.
fn defaults(s: f32, anisotropic: bool) -> MeshParams {
    let mut p = MeshParams::new(0.5 * s, 2.0 * s).with_spacings(vec![s]);
    p.anisotropic = anisotropic;
    p
}

#[test]
fn settled_pool_surface_is_flatter() {
    let (frame, domain) = pool();
    let mut tilts = Vec::new();
    for aniso in [false, true] {
        let mesh = mesh_particles(&frame, &defaults(0.01, aniso), &[], Some(domain)).unwrap();
        let tris = region(&mesh, Medium::fluid(0));
        assert_eq!(manifold_problems(&tris), Vec::<String>::new());
        assert_eq!(components(&tris, mesh.positions.len()), 1);
        let (tilt, area) = pool_tilt(&mesh, domain);
        let v = mesh.signed_volume();
        eprintln!(
            "pool, anisotropic {aniso}: {} triangles, free surface {tilt:.3}° RMS tilt over {area:.4} m², volume {:.4} l",
            mesh.triangle_count(),
            v * 1e3,
        );
        // The free surface covers the tank's 0.06 m² floor.
        assert!((area / 0.06 - 1.0).abs() < 0.1, "free-surface area {area}");
        tilts.push((tilt, v));
    }
    // Measured 4.05° isotropic, 0.42° anisotropic.
    assert!(tilts[0].0 > 3.0, "isotropic tilt {}", tilts[0].0);
    assert!(tilts[1].0 < 0.5, "anisotropic tilt {}", tilts[1].0);
    // The pool's volume moves by less than 2 % (measured −1.5 %: the smoothed centres sink a flat
    // surface by about 0.15 mm more than they do a sphere's).
    assert!((tilts[1].1 / tilts[0].1 - 1.0).abs() < 0.02);
}

#[test]
fn sheet_one_particle_thick_is_one_flat_slab() {
    let s = 0.01;
    let p = lattice(Vec3::ZERO, [30, 1, 30], s, 0.1, 5, |_| true);
    let mut tilts = Vec::new();
    for aniso in [false, true] {
        let mesh = mesh_particles(&frame(p.clone()), &defaults(s, aniso), &[], None).unwrap();
        let tris = region(&mesh, Medium::fluid(0));
        assert_eq!(manifold_problems(&tris), Vec::<String>::new());
        assert_eq!(components(&tris, mesh.positions.len()), 1);
        // Both faces of the slab, away from its rim.
        let (tilt, area) = rms_tilt(&mesh, |c, _| {
            c.x > 3.0 * s && c.x < 27.0 * s && c.z > 3.0 * s && c.z < 27.0 * s
        });
        eprintln!(
            "sheet, anisotropic {aniso}: {} triangles, {tilt:.3}° RMS tilt over {area:.4} m²",
            mesh.triangle_count()
        );
        assert!((area / (2.0 * 0.0576) - 1.0).abs() < 0.05, "area {area}");
        tilts.push(tilt);
    }
    // Measured 3.43° isotropic, 0.47° anisotropic.
    assert!(tilts[0] > 2.0, "isotropic tilt {}", tilts[0]);
    assert!(tilts[1] < 1.0, "anisotropic tilt {}", tilts[1]);
}

#[test]
fn large_jittered_sphere_keeps_its_volume() {
    let s = 0.02;
    let n = 100_000usize;
    let radius = (n as f32 * 3.0 / (4.0 * std::f32::consts::PI)).cbrt() * s;
    let p = sphere(radius, s, 42);
    let expected = p.len() as f64 * (s as f64).powi(3);
    for aniso in [false, true] {
        let mesh = mesh_particles(&frame(p.clone()), &defaults(s, aniso), &[], None).unwrap();
        let err = mesh.signed_volume() / expected - 1.0;
        eprintln!(
            "sphere of {} particles, anisotropic {aniso}: {} triangles, volume {:+.3}%",
            p.len(),
            mesh.triangle_count(),
            100.0 * err
        );
        // Measured +0.25 % isotropic, +0.06 % anisotropic.
        assert!(err.abs() < 0.003, "volume error {err}");
    }
}

/// FNV-1a of a mesh's bytes: positions, normals, triangles and tags.
fn digest(m: &Mesh) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    let mut eat = |x: u32| {
        for b in x.to_le_bytes() {
            h = (h ^ b as u64).wrapping_mul(0x0100_0000_01b3);
        }
    };
    for (p, n) in m.positions.iter().zip(&m.normals) {
        p.to_array()
            .into_iter()
            .chain(n.to_array())
            .for_each(|v| eat(v.to_bits()));
    }
    for (t, s) in m.triangles.iter().zip(&m.sides) {
        t.iter().for_each(|&i| eat(i));
        eat(s.front.0 as u32);
        eat(s.back.0 as u32);
    }
    h
}

/// Two fluids side by side on a floor, in a domain corner: every path of the field.
fn two_fluids_on_a_floor() -> (ParticleFrame, Vec<Shape>, Aabb) {
    let s = 0.01;
    let a = lattice(Vec3::ZERO, [10, 8, 10], s, 0.1, 1, |_| true);
    let b = lattice(
        Vec3::new(10.0 * s, 0.0, 0.0),
        [10, 8, 10],
        s,
        0.1,
        2,
        |_| true,
    );
    let mut f = frame(a);
    f.positions.extend(&b);
    f.velocities.resize(f.positions.len(), Vec3::ZERO);
    f.fluid_ids.resize(f.positions.len(), 1);
    let floor = vec![Shape::HalfSpace {
        point: Vec3::ZERO,
        normal: Vec3::Y,
    }];
    (f, floor, Aabb::new(Vec3::ZERO, Vec3::splat(1.0)))
}

#[test]
fn isotropic_field_is_the_one_before_anisotropic_kernels() {
    let (f, floor, domain) = two_fluids_on_a_floor();
    let mut p = MeshParams::new(0.005, 0.02).with_spacings(vec![0.01, 0.01]);
    p.anisotropic = false;
    let mesh = mesh_particles(&f, &p, &floor, Some(domain)).unwrap();
    // The digest of this mesh from the mesher before anisotropic kernels existed.
    assert_eq!(digest(&mesh), ISOTROPIC_DIGEST, "{:#x}", digest(&mesh));
}

/// See `isotropic_field_is_the_one_before_anisotropic_kernels`.
const ISOTROPIC_DIGEST: u64 = 0x1079_59ca_1693_5163;

#[test]
fn anisotropic_meshes_are_the_same_bytes_on_1_2_3_and_8_threads() {
    let (f, floor, domain) = two_fluids_on_a_floor();
    let p = MeshParams::new(0.005, 0.02).with_spacings(vec![0.01, 0.01]);
    assert!(p.anisotropic, "on by default");
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| mesh_particles(&f, &p, &floor, Some(domain)).unwrap())
    };
    let one = run(1);
    assert!(one.triangle_count() > 1000);
    // The interface between the fluids stays shared and tagged.
    let interface = one
        .sides
        .iter()
        .filter(|s| s.back == Medium::fluid(0) && s.front == Medium::fluid(1))
        .count();
    assert!(interface > 100, "{interface} interface faces");
    for k in [0, 1] {
        let tris = region(&one, Medium::fluid(k));
        assert_eq!(manifold_problems(&tris), Vec::<String>::new(), "fluid {k}");
    }
    for threads in [2, 3, 8] {
        assert_eq!(digest(&run(threads)), digest(&one), "{threads} threads");
    }
}
