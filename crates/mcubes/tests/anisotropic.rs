//! Anisotropic kernels at the scene defaults (cell s/2, kernel radius 2 s, iso 0.6): a settled
//! pool's free surface is flatter, a sheet one particle thick meshes as one flat closed slab, a
//! jittered sphere of 100 000 particles keeps its volume, two fluids that repel each other meet
//! in one whole interface; `anisotropic = false` is the isotropic field bit for bit.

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
    // Measured 4.05° isotropic, 0.39° anisotropic.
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
    // Measured 3.43° isotropic, 0.38° anisotropic.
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
        // Measured +0.25 % isotropic, −0.16 % anisotropic.
        assert!(err.abs() < 0.003, "volume error {err}");
    }
}

/// The sizes (in triangles, increasing) of the connected pieces of the interfaces between fluids
/// `a` and `b`.
fn interface_pieces(mesh: &Mesh, a: u16, b: u16) -> Vec<usize> {
    let tris: Vec<[u32; 3]> = mesh
        .triangles
        .iter()
        .zip(&mesh.sides)
        .filter(|(_, s)| s.back == Medium::fluid(a) && s.front == Medium::fluid(b))
        .map(|(t, _)| *t)
        .collect();
    piece_sizes(&tris, mesh.positions.len())
}

#[test]
fn repelling_fluids_meet_in_one_interface() {
    // Two jittered blocks of 20 × 6 × 12 particles, one on the other, their facing layers 1.75
    // spacings apart (a little more than the 1.3–1.5 spacings the solver's repulsion between
    // fluids leaves in `scenes/four_layers.toml`, whose particles are less orderly).
    let s = 0.01;
    let f = two_blocks([20, 6, 12], Vec3::new(0.0, 6.75 * s, 0.0), [3, 4]);
    let mut counts = Vec::new();
    for aniso in [false, true] {
        let mut p = defaults(s, aniso);
        p.fluid_spacings = vec![s, s];
        let mesh = mesh_particles(&f, &p, &[], None).unwrap();
        let pieces = interface_pieces(&mesh, 0, 1);
        let total: usize = pieces.iter().sum();
        // The interface's tilt: the faces between the blocks, away from their sides.
        let (tilt, area) = rms_tilt(&mesh, |c, _| {
            (c.y - 6.375 * s).abs() < 1.5 * s
                && c.x > 3.0 * s
                && c.x < 17.0 * s
                && c.z > 3.0 * s
                && c.z < 9.0 * s
        });
        eprintln!(
            "two repelling fluids, anisotropic {aniso}: interface {total} triangles in pieces {pieces:?}, {tilt:.2}° RMS tilt over {area:.5} m²"
        );
        // One piece, no dashes beside it.
        assert_eq!(pieces.len(), 1, "interface pieces {pieces:?}");
        for k in [0, 1] {
            let tris = region(&mesh, Medium::fluid(k));
            assert_eq!(manifold_problems(&tris), Vec::<String>::new(), "fluid {k}");
            assert_eq!(components(&tris, mesh.positions.len()), 1, "fluid {k}");
        }
        counts.push((total, tilt));
    }
    // The anisotropic interface is whole where the isotropic one is (the flattened kernels alone
    // left 299 triangles in 4 pieces, against the isotropic 1 106 in one), and flatter (measured
    // 8.03° isotropic, 2.95° anisotropic).
    assert!(counts[1].0 > counts[0].0, "{counts:?}");
    assert!(counts[1].1 < counts[0].1, "{counts:?}");
}

#[test]
fn four_layers_meet_in_whole_interfaces() {
    // The bundled four-layer scene after its 6 s (`tests/data/four_layers_6s.toml`).
    let root = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let scene =
        liquidsim_scene::validate::load_scene(&root.join("scenes/four_layers.toml")).unwrap();
    let f =
        liquidsim_scene::io::read_particles(&root.join("tests/data/four_layers_6s.lsf")).unwrap();
    let mut counts = Vec::new();
    for aniso in [false, true] {
        let mut p = MeshParams::from_scene(&scene).unwrap();
        p.anisotropic = aniso;
        let mesh = mesh_particles(&f, &p, &[], Some(scene.simulation.domain)).unwrap();
        let mut layer = Vec::new();
        for a in 0..3 {
            let pieces = interface_pieces(&mesh, a, a + 1);
            eprintln!(
                "four layers, anisotropic {aniso}: interface {a}–{}: pieces {pieces:?}",
                a + 1
            );
            assert_eq!(pieces.len(), 1, "interface {a}: pieces {pieces:?}");
            layer.push(pieces[0]);
        }
        counts.push(layer);
    }
    // Measured 2 414 / 2 454 / 2 402 triangles isotropic, 2 422 / 2 470 / 2 398 anisotropic;
    // before the kernels near another fluid turned round, 4 / 1 474 / 2 388 in 1 / 4 / 1 pieces.
    for a in 0..3 {
        assert!(
            counts[1][a] as f64 > 0.9 * counts[0][a] as f64,
            "{counts:?}"
        );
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

/// Two jittered blocks of `counts` particles (spacing 1 cm), fluid 0 from the origin and fluid 1
/// from `offset`, jittered with the two seeds.
fn two_blocks(counts: [usize; 3], offset: Vec3, seeds: [u64; 2]) -> ParticleFrame {
    let s = 0.01;
    let mut f = frame(lattice(Vec3::ZERO, counts, s, 0.1, seeds[0], |_| true));
    f.positions
        .extend(lattice(offset, counts, s, 0.1, seeds[1], |_| true));
    f.velocities.resize(f.positions.len(), Vec3::ZERO);
    f.fluid_ids.resize(f.positions.len(), 1);
    f
}

/// Two fluids side by side on a floor, in a domain corner: every path of the field.
fn two_fluids_on_a_floor() -> (ParticleFrame, Vec<Shape>, Aabb) {
    let f = two_blocks([10, 8, 10], Vec3::new(10.0 * 0.01, 0.0, 0.0), [1, 2]);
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
