//! Meshes a jittered sphere of N particles (argument, default 100 000) once and prints the timing:
//! a target for `perf record` and `/usr/bin/time -v`. With `column` as second argument: the
//! dam-break column of the bench (40 × 62 × 40 particles in the corner of a 2 × 1.5 × 1 m tank);
//! with `isotropic` as second argument, the sphere with the isotropic field.

use std::time::Instant;

use glam::Vec3;
use liquidsim_mcubes::{MeshParams, mesh_particles};
use liquidsim_scene::ParticleFrame;
use liquidsim_scene::rng::Rng;

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(100_000);
    let (r, s) = (0.01f32, 0.02f32);
    let radius = (n as f32 * 3.0 / (4.0 * std::f32::consts::PI)).cbrt() * s;
    let k = (2.0 * radius / s).ceil() as usize + 1;
    let centre = Vec3::splat(k as f32 * 0.5 * s);
    let column = std::env::args().nth(2).is_some_and(|a| a == "column");
    let counts = if column { [40, 62, 40] } else { [k; 3] };
    let mut rng = Rng::new(42);
    let mut positions = Vec::new();
    for z in 0..counts[2] {
        for y in 0..counts[1] {
            for x in 0..counts[0] {
                let c = (Vec3::new(x as f32, y as f32, z as f32) + 0.5) * s;
                if column || c.distance(centre) < radius {
                    let j = Vec3::new(
                        rng.range_f32(-0.1, 0.1),
                        rng.range_f32(-0.1, 0.1),
                        rng.range_f32(-0.1, 0.1),
                    );
                    positions.push(c + j * s);
                }
            }
        }
    }
    let frame = ParticleFrame {
        velocities: vec![Vec3::ZERO; positions.len()],
        fluid_ids: vec![0; positions.len()],
        positions,
        ..Default::default()
    };
    let mut params = MeshParams::new(0.5 * r, 4.0 * r).with_spacings(vec![s]);
    params.anisotropic = std::env::args().nth(2).is_none_or(|a| a != "isotropic");
    let t = Instant::now();
    let domain = column.then(|| liquidsim_scene::Aabb::new(Vec3::ZERO, Vec3::new(2.0, 1.5, 1.0)));
    let mesh = mesh_particles(&frame, &params, &[], domain).expect("mesh");
    println!(
        "{} particles: {} vertices, {} triangles in {:.3} s",
        frame.len(),
        mesh.positions.len(),
        mesh.triangle_count(),
        t.elapsed().as_secs_f64()
    );
}
