//! A small, repeatable workload of each raytrace bench for instruction-count profiling
//! (`valgrind --tool=callgrind`): `cargo run --release -p liquidsim-raytrace --example profile --
//! MODE [SIZE|WIDTHxHEIGHT] [SPP]`, MODE one of `frame` (the glass-sphere scene, analytic ball, at the scene's settings:
//! caustics on), `mesh` (the same scene with the ball as a 1 M-triangle mesh, caustics off, as
//! in `raytrace/trace/incoherent`), `random`
//! (random closest-hit rays against that mesh) and `build` (its BVH). Prints the time, rays and
//! a checksum of the image so two versions can be compared.
use std::path::Path;
use std::time::Instant;

use liquidsim_raytrace::bvh::Bvh;
use liquidsim_raytrace::mesh_gen::{million_triangle_ball, random_rays_at_ball, triangle_bounds};
use liquidsim_raytrace::{RenderJob, RenderOutcome, World, render, trace_closest};

/// CPU seconds used by this process so far (all threads; Linux `/proc/self/stat`), so timings
/// survive other processes' load better than wall time.
fn cpu() -> f64 {
    std::fs::read_to_string("/proc/self/stat")
        .ok()
        .and_then(|s| {
            let f: Vec<&str> = s.rsplit_once(')')?.1.split_whitespace().collect();
            Some(f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?)
        })
        .unwrap_or(0.0)
        / 100.0
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let mode = args.get(1).map_or("frame", String::as_str);
    // SIZE is the side of a square image, or WIDTHxHEIGHT.
    let (width, height): (u32, u32) = match args.get(2).and_then(|s| s.split_once('x')) {
        Some((w, h)) => (w.parse()?, h.parse()?),
        None => {
            let s = args.get(2).map_or(Ok(128), |s| s.parse())?;
            (s, s)
        }
    };
    let spp: u32 = args.get(3).map_or(Ok(16), |s| s.parse())?;
    // `LIQUIDSIM_PROFILE_SCENE=path.toml` profiles another scene in the `frame` mode.
    let path = std::env::var_os("LIQUIDSIM_PROFILE_SCENE").map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes/glass_sphere.toml"),
        std::path::PathBuf::from,
    );
    let mut scene = liquidsim_scene::load_scene(&path)?;
    let world = match mode {
        "frame" => World::new(&scene, &[])?,
        "mesh" | "random" => {
            scene.solids.truncate(1);
            scene.fluids[0].refractive_index = 1.33;
            // As `raytrace/trace/incoherent`: the eye and shadow rays alone.
            scene.render.caustics = false;
            World::new(&scene, &[million_triangle_ball()])?
        }
        "build" => {
            let bounds = triangle_bounds(&million_triangle_ball());
            let (t, c) = (Instant::now(), cpu());
            let bvh = Bvh::build(&bounds);
            println!(
                "build {:.3} s, cpu {:.2} s, {} nodes",
                t.elapsed().as_secs_f64(),
                cpu() - c,
                bvh.nodes.len()
            );
            return Ok(());
        }
        _ => return Err(format!("unknown mode {mode}").into()),
    };
    if mode == "random" {
        let rays = random_rays_at_ball(height as usize * 1000, 1);
        let (t, c) = (Instant::now(), cpu());
        let hits = trace_closest(&world, &rays);
        println!(
            "{:.3} s, cpu {:.2} s, {} rays, {hits} hits",
            t.elapsed().as_secs_f64(),
            cpu() - c,
            rays.len()
        );
        return Ok(());
    }
    // `LIQUIDSIM_PROFILE_MAPS=1`: first the photon maps alone (the render traces them again),
    // whose cost does not depend on the image.
    if std::env::var_os("LIQUIDSIM_PROFILE_MAPS").is_some() {
        let (t, c) = (Instant::now(), cpu());
        let maps = liquidsim_raytrace::Whitted::new(&world);
        let stored =
            maps.caustic_map().map_or(0, |m| m.len()) + maps.global_map().map_or(0, |m| m.len());
        println!(
            "photon maps {:.3} s, cpu {:.2} s, {stored} photons stored",
            t.elapsed().as_secs_f64(),
            cpu() - c
        );
    }
    let mut job = RenderJob::from_world(&world);
    job.width = width;
    job.height = height;
    job.supersamples = spp;
    let (t, c) = (Instant::now(), cpu());
    let outcome = render(&world, &job, None, &|_| {})?;
    let (secs, c) = (t.elapsed().as_secs_f64(), cpu() - c);
    if let RenderOutcome::Complete { film, rays, .. } = outcome {
        let sum: f64 = film.pixels.iter().map(|p| p.element_sum() as f64).sum();
        println!("{secs:.3} s, cpu {c:.2} s, {rays} rays, image sum {sum:.6}");
    }
    Ok(())
}
