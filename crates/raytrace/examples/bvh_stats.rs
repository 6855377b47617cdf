//! BVH statistics and single-thread timings on a tessellated sphere (profiling aid):
//! `cargo run --release -p liquidsim-raytrace --example bvh_stats -- [stacks]`.
use std::time::Instant;

use glam::Vec3;
use liquidsim_raytrace::bvh::Bvh;
use liquidsim_raytrace::mesh_gen::{random_rays_at_ball, triangle_bounds, uv_sphere};
use liquidsim_scene::FaceSides;

/// CPU time of this thread in seconds (Linux schedstat), immune to other processes' load.
fn cpu() -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .unwrap_or(0.0)
        * 1e-9
}

fn main() {
    let stacks: u32 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(708);
    let mesh = uv_sphere(
        Vec3::new(0.0, 0.6, 0.0),
        0.5,
        stacks,
        stacks,
        FaceSides::fluid_air(0),
    );
    let bounds = triangle_bounds(&mesh);
    let t = Instant::now();
    let bvh = Bvh::build(&bounds);
    println!(
        "{} tris: build {:.3} s",
        bounds.len(),
        t.elapsed().as_secs_f64()
    );
    let leaves: Vec<u32> = bvh
        .nodes
        .iter()
        .filter(|n| n.count > 0)
        .map(|n| n.count)
        .collect();
    println!(
        "nodes {}, leaves {}, mean leaf {:.2}, max leaf {}, depth {}",
        bvh.nodes.len(),
        leaves.len(),
        leaves.iter().sum::<u32>() as f64 / leaves.len() as f64,
        leaves.iter().max().unwrap_or(&0),
        bvh.depth()
    );
    let tris: Vec<liquidsim_raytrace::geometry::TriAccel> = bvh
        .order
        .iter()
        .map(|&id| {
            let [a, b, c] = mesh.triangles[id as usize].map(|i| mesh.positions[i as usize]);
            liquidsim_raytrace::geometry::TriAccel::new(a, b, c)
        })
        .collect();
    let rays = random_rays_at_ball(200_000, 1);
    let t = Instant::now();
    let c0 = cpu();
    let mut hits = 0;
    let mut tests = 0u64;
    for r in &rays {
        if bvh
            .closest(r, 0.0, f32::INFINITY, |slot, tmax| {
                tests += 1;
                tris[slot as usize].intersect(r, 0.0, tmax).map(|h| h.0)
            })
            .is_some()
        {
            hits += 1;
        }
    }
    let s = t.elapsed().as_secs_f64();
    let c = cpu() - c0;
    println!(
        "{} rays, {hits} hits, {:.1} tri tests/ray, {:.2} Mrays/s single thread wall, {:.2} per CPU second",
        rays.len(),
        tests as f64 / rays.len() as f64,
        rays.len() as f64 / s / 1e6,
        rays.len() as f64 / c / 1e6
    );
}
