//! BVH statistics and single-thread timings on a tessellated sphere (profiling aid):
//! `cargo run --release -p liquidsim-raytrace --example bvh_stats -- [stacks] [check rays]`.
//! With a second argument that many random rays are also checked against a brute-force loop
//! over every triangle (nearest triangle and its `t`, `u`, `v` bit for bit).
use std::time::Instant;

use glam::Vec3;
use liquidsim_raytrace::bvh::{Bvh, PAD};
use liquidsim_raytrace::geometry::TriAccel;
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
    let arg = |i: usize| std::env::args().nth(i).and_then(|s| s.parse::<u32>().ok());
    let stacks = arg(1).unwrap_or(708);
    let check = arg(2).unwrap_or(0) as usize;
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
        "binary nodes {}, leaves {}, mean leaf {:.2}, max leaf {}, depth {}; eight-wide nodes {} ({:.1} MB), leaf slots {}",
        bvh.nodes.len(),
        leaves.len(),
        leaves.iter().sum::<u32>() as f64 / leaves.len() as f64,
        leaves.iter().max().unwrap_or(&0),
        bvh.depth(),
        bvh.packed.len(),
        (bvh.packed.len() * size_of::<liquidsim_raytrace::bvh::PackedNode>()) as f64 / 1e6,
        bvh.order.len(),
    );
    let (mean_depth, max_depth) = bvh.wide_leaf_depth();
    println!("eight-wide leaf depth: mean {mean_depth:.2}, max {max_depth}");
    let tri_of = |id: u32| {
        let [a, b, c] = mesh.triangles[id as usize].map(|i| mesh.positions[i as usize]);
        TriAccel::new(a, b, c)
    };
    let tris: Vec<TriAccel> = bvh
        .order
        .iter()
        .map(|&id| {
            if id == PAD {
                TriAccel::default()
            } else {
                tri_of(id)
            }
        })
        .collect();
    let bvh = bvh.with_triangles(|_, id| tri_of(id));
    let rays = random_rays_at_ball(200_000, 1);

    // One by one through the generic closure (scalar tests in slot order).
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
    let c = cpu() - c0;
    println!(
        "{} rays, {hits} hits, {:.1} tri tests/ray; scalar leaves {:.2} Mrays per CPU second",
        rays.len(),
        tests as f64 / rays.len() as f64,
        rays.len() as f64 / c / 1e6
    );

    // Four triangles at a time.
    let c0 = cpu();
    let mut sum = 0u64;
    for r in &rays {
        if let Some((slot, t, ..)) = bvh.closest_triangle(r, 0.0, f32::INFINITY) {
            sum = sum
                .wrapping_mul(31)
                .wrapping_add(bvh.order[slot as usize] as u64 ^ ((t.to_bits() as u64) << 20));
        }
    }
    let c = cpu() - c0;
    println!(
        "four-triangle leaf tests {:.2} Mrays per CPU second, hit checksum {sum:016x}",
        rays.len() as f64 / c / 1e6
    );

    let all: Vec<TriAccel> = (0..mesh.triangles.len() as u32).map(tri_of).collect();
    let mut bad = 0;
    for r in rays.iter().take(check) {
        let brute = all
            .iter()
            .enumerate()
            .filter_map(|(i, t)| t.intersect(r, 0.0, f32::INFINITY).map(|h| (i as u32, h)))
            .min_by(|a, b| a.1.0.total_cmp(&b.1.0));
        let fast = bvh
            .closest_triangle(r, 0.0, f32::INFINITY)
            .map(|(slot, t, u, v)| (bvh.order[slot as usize], (t, u, v)));
        let same = match (brute, fast) {
            (None, None) => true,
            (Some((i, h)), Some((j, g))) => {
                (i == j && h.0.to_bits() == g.0.to_bits() && h.1 == g.1 && h.2 == g.2)
                    // A tie: another triangle at exactly the same distance.
                    || h.0 == g.0
            }
            _ => false,
        };
        bad += usize::from(!same);
    }
    if check > 0 {
        println!("brute-force check of {check} rays: {bad} mismatches");
    }
}
