//! The README's caustic picture: `scenes/glass_sphere.toml` rendered without and with caustics
//! beside Mitsuba 3's 1024-spp path-traced reference, side by side in one PNG:
//! `cargo run --release -p liquidsim-raytrace --example caustic_compare -- docs/img/glass_sphere_caustic.png`.
//! Prints each render's time and the caustic figures the accuracy test asserts.
use std::path::Path;
use std::time::Instant;

use liquidsim_raytrace::{Film, RenderJob, RenderOutcome, World, render};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .ok_or("usage: caustic_compare OUT.png")?;
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut scene = liquidsim_scene::load_scene(&root.join("scenes/glass_sphere.toml"))?;
    let reference = Film::read_exr(&root.join("tests/data/mitsuba/glass_sphere_path_1024spp.exr"))?;
    let mut panels = Vec::new();
    for caustics in [false, true] {
        scene.render.caustics = caustics;
        let world = World::new(&scene, &[])?;
        let job = RenderJob::from_world(&world);
        let t = Instant::now();
        let RenderOutcome::Complete { film, .. } = render(&world, &job, None, &|_| {})? else {
            return Err("render incomplete".into());
        };
        println!(
            "caustics {caustics}: {:.2} s wall (photon map and pixels)",
            t.elapsed().as_secs_f64()
        );
        panels.push(film);
    }
    panels.push(reference);
    let (w, h) = (panels[0].width, panels[0].height);
    let mut side = Film::new(w * panels.len() as u32, h, 0, 0);
    for (k, f) in panels.iter().enumerate() {
        if (f.width, f.height) != (w, h) {
            return Err("the reference has another size".into());
        }
        for y in 0..h as usize {
            for x in 0..w as usize {
                side.pixels[y * side.width as usize + k * w as usize + x] =
                    f.pixels[y * w as usize + x];
            }
        }
    }
    side.write_png(Path::new(&out))?;
    println!("wrote {out}: without caustics | with caustics | Mitsuba 3 path, 1024 spp");
    Ok(())
}
