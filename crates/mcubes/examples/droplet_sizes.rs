//! The measurement behind `[mesh] droplet_particles`: for particle frames of a scene, the sizes of
//! the particle clusters and of the mesh pieces they leave, and for each threshold N the pieces
//! under 50 triangles that remain once clusters under N particles are droplets.
//!
//! `cargo run --release -p liquidsim-mcubes --example droplet_sizes -- SCENE.toml FRAME...`
//! (frames in any particle format `liquidsim` reads; the scene gives the mesh settings, solids
//! and walls).

use std::path::Path;

use liquidsim_mcubes::droplets::{cluster_roots, component_sizes};
use liquidsim_mcubes::{MeshParams, mesh_particles};
use liquidsim_scene::{io, load_scene};

const THRESHOLDS: [u32; 9] = [0, 10, 20, 30, 40, 60, 80, 120, 200];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [scene, frames @ ..] = &args[..] else {
        return Err("usage: droplet_sizes SCENE.toml FRAME...".into());
    };
    let scene = load_scene(Path::new(scene))?;
    let base = MeshParams::from_scene(&scene).ok_or("the scene has no fluids")?;
    let solids: Vec<_> = scene.solids.iter().map(|s| s.shape.clone()).collect();
    let domain = Some(scene.simulation.domain);
    for f in frames {
        let frame = io::read_particles(Path::new(f))?;
        let roots = cluster_roots(&frame.positions, base.kernel_radius)?;
        let mut size = vec![0u32; roots.len()];
        for &r in &roots {
            size[r as usize] += 1;
        }
        let mut clusters: Vec<u32> = size.into_iter().filter(|&s| s > 0).collect();
        clusters.sort_unstable();
        let under = |n: u32| clusters.iter().filter(|&&c| c < n).count();
        println!(
            "{f}: {} particles, {} clusters ({} of 1, {} under 10, {} under 50, {} under 100, \
             largest {})",
            frame.len(),
            clusters.len(),
            under(2),
            under(10),
            under(50),
            under(100),
            clusters.last().copied().unwrap_or(0)
        );
        for n in THRESHOLDS {
            let mut p = base.clone();
            p.droplet_particles = n;
            let mesh = mesh_particles(&frame, &p, &solids, domain)?;
            let pieces = component_sizes(&mesh);
            let small: Vec<usize> = pieces.iter().copied().filter(|&t| t < 50).collect();
            println!(
                "  N = {n:>3}: {:>4} droplets, {:>4} mesh pieces, {:>3} under 50 triangles \
                 (largest of those {:?}), smallest piece {:?}, {} triangles",
                mesh.droplets.len(),
                pieces.len(),
                small.len(),
                small.first(),
                pieces.last(),
                mesh.triangle_count()
            );
        }
    }
    Ok(())
}
