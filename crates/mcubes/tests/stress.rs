//! Hard cases for topology: random clouds and finely mixed fluids, where many cells are ambiguous
//! and many hold three media. Every region must still be a closed, oriented manifold.

mod common;

use common::*;
use glam::Vec3;
use liquidsim_mcubes::{MeshParams, mesh_particles};
use liquidsim_scene::rng::Rng;
use liquidsim_scene::{Medium, ParticleFrame, Shape};

fn cloud(n: usize, fluids: u16, seed: u64) -> ParticleFrame {
    let mut rng = Rng::new(seed);
    let mut f = frame(Vec::new());
    for _ in 0..n {
        let p = Vec3::new(
            rng.range_f32(0.0, 0.3),
            rng.range_f32(0.0, 0.2),
            rng.range_f32(0.0, 0.3),
        );
        f.positions.push(p);
        f.velocities.push(Vec3::ZERO);
        f.fluid_ids.push((rng.next_u64() % fluids as u64) as u16);
    }
    f
}

#[test]
fn random_clouds_of_several_fluids_give_closed_regions() {
    let s = 0.02;
    for (seed, fluids) in [(1, 1), (2, 2), (3, 3)] {
        let f = cloud(3000, fluids, seed);
        let params = MeshParams::new(0.5 * s, 2.0 * s).with_spacings(vec![s; fluids as usize]);
        let floor = [Shape::HalfSpace {
            point: Vec3::new(0.0, 0.05, 0.0),
            normal: Vec3::Y,
        }];
        for solids in [&[][..], &floor[..]] {
            let mesh = mesh_particles(&f, &params, solids, None).unwrap();
            assert!(mesh.is_consistent());
            assert!(mesh.triangle_count() > 1000);
            assert_eq!(zero_area(&mesh), 0);
            let mut sets: Vec<[u32; 3]> = mesh
                .triangles
                .iter()
                .map(|t| {
                    let mut t = *t;
                    t.sort_unstable();
                    t
                })
                .collect();
            sets.sort_unstable();
            let n = sets.len();
            sets.dedup();
            assert_eq!(sets.len(), n, "duplicate triangles");
            for k in 0..fluids {
                let tris = region(&mesh, Medium::fluid(k));
                assert_eq!(
                    manifold_problems(&tris),
                    Vec::<String>::new(),
                    "seed {seed}, fluid {k} of {fluids}, {} solids",
                    solids.len()
                );
                assert!(volume(&mesh, &tris) > 0.0);
            }
            if !solids.is_empty() {
                let lowest = mesh
                    .positions
                    .iter()
                    .map(|p| p.y)
                    .fold(f32::INFINITY, f32::min);
                assert!(lowest >= 0.05 - 1e-6, "below the floor: {lowest}");
            }
        }
    }
}
