//! Light bounced between diffuse surfaces, against answers on paper.
//!
//! The white furnace: inside a closed diffuse sphere of albedo a, radius R, with a point light
//! of intensity I at its centre, every point of the wall receives E₀ = I / R² directly, and
//! because a sphere's inside sends each point's reflected light evenly over the whole wall
//! (any two wall points see each other with the same form factor), every bounce adds a times
//! the last: E = E₀ (1 + a + a² + …) = E₀ / (1 − a). The wall's radiance is a E / π everywhere.

use std::path::Path;

use glam::Vec3;
use liquidsim_raytrace::{Film, RenderJob, RenderOutcome, World, render};
use liquidsim_scene::{Light, Scene};

fn furnace(albedo: f32, indirect: bool) -> Scene {
    let text = format!(
        r#"
name = "furnace"
[simulation]
frames = 1
domain = {{ min = [-2.0, -2.0, -2.0], max = [2.0, 2.0, 2.0] }}
[[fluids]]
name = "unused"
spacing = 0.05
[[materials]]
name = "wall"
diffuse = [{albedo}, {albedo}, {albedo}]
[[solids]]
shape = {{ kind = "sphere", center = [0.0, 0.0, 0.0], radius = 1.0 }}
material = "wall"
[camera]
position = [0.0, 0.2, 0.5]
target = [0.3, -0.2, -1.0]
fov_y = 70.0
[[lights]]
kind = "point"
position = [0.0, 0.0, 3.0]
intensity = [1.0, 1.0, 1.0]
[render]
resolution = [24, 18]
supersamples = 16
indirect = {indirect}
gather_rays = 64
"#
    );
    let mut scene =
        liquidsim_scene::parse_scene(&text, Path::new("furnace.toml")).expect("furnace parses");
    // Into the sphere's centre (a scene file may not put a light inside a solid: the room
    // is hollow only here, where the camera is inside too).
    scene.lights[0] = Light::Point {
        position: Vec3::ZERO,
        intensity: Vec3::ONE,
    };
    scene
}

fn image(scene: &Scene) -> Film {
    let world = World::new(scene, &[]).expect("world");
    match render(&world, &RenderJob::from_world(&world), None, &|_| {}).expect("render") {
        RenderOutcome::Complete { film, .. } => film,
        RenderOutcome::Incomplete { .. } => panic!("incomplete"),
    }
}

/// Mean radiance of the image (first channel) and the largest pixel's deviation from it.
fn mean_and_spread(film: &Film) -> (f64, f64) {
    let px: Vec<f64> = film.pixels.iter().map(|p| p.x as f64).collect();
    let mean = px.iter().sum::<f64>() / px.len() as f64;
    let spread = px
        .iter()
        .map(|p| (p / mean - 1.0).abs())
        .fold(0.0, f64::max);
    (mean, spread)
}

#[test]
fn a_white_furnace_converges_to_the_geometric_series_of_bounces() {
    let e0 = 1.0f64; // I / R²
    for a in [0.3f32, 0.5, 0.8] {
        let a64 = a as f64;
        let (direct, _) = mean_and_spread(&image(&furnace(a, false)));
        let (all, spread) = mean_and_spread(&image(&furnace(a, true)));
        let want_direct = a64 * e0 / std::f64::consts::PI;
        let want_all = want_direct / (1.0 - a64);
        println!(
            "albedo {a}: direct {direct:.5} (paper {want_direct:.5}), with bounces {all:.5} \
             (paper {want_all:.5}, {:+.2} %), pixels within {:.2} % of their mean",
            100.0 * (all / want_all - 1.0),
            100.0 * spread
        );
        assert!((direct / want_direct - 1.0).abs() < 1e-3, "direct {direct}");
        assert!(
            (all / want_all - 1.0).abs() < 0.02,
            "albedo {a}: {all} against {want_all}"
        );
        // Every point of the wall is equally bright: no blotches from the photon map.
        assert!(
            spread < 0.04,
            "albedo {a}: a pixel {:.1} % off",
            100.0 * spread
        );
    }
}

#[test]
fn the_global_map_of_a_closed_room_stays_small_and_keeps_the_lights_power() {
    // Albedo 0.8: every photon is stored 1 / (1 − 0.8) = 5 times on average, the most any
    // bundled scene asks; the stored power is Φ / (1 − a) = 4π · 5.
    let world = World::new(&furnace(0.8, true), &[]).expect("world");
    let whitted = liquidsim_raytrace::Whitted::new(&world);
    let map = whitted.global_map().expect("indirect is on by default");
    let emitted = world.settings.global_photons as f64;
    let power = map.total_power().x as f64;
    let want = 4.0 * std::f64::consts::PI / (1.0 - 0.8);
    println!(
        "global map: {} stores of {emitted} photons ({:.2} a photon), {:.1} MB; power {power:.3} W \
         against {want:.3} W",
        map.len(),
        map.len() as f64 / emitted,
        map.bytes() as f64 / 1e6
    );
    assert!(
        (map.len() as f64 / emitted - 5.0).abs() < 0.1,
        "{} stores",
        map.len()
    );
    assert!((power / want - 1.0).abs() < 0.01, "{power} W");
    assert!(map.bytes() < 200_000_000, "{} bytes", map.bytes());
}

#[test]
fn bounced_light_is_the_same_bytes_for_any_number_of_threads() {
    // The photons' streams are their indices, the gathers' the bits of their points, and a
    // group's irradiance is a pure function of its photons, whichever thread asks first.
    let scene = furnace(0.5, true);
    let world = World::new(&scene, &[]).expect("world");
    let job = RenderJob::from_world(&world);
    let on = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool")
            .install(
                || match render(&world, &job, None, &|_| {}).expect("render") {
                    RenderOutcome::Complete { film, .. } => film,
                    RenderOutcome::Incomplete { .. } => panic!("incomplete"),
                },
            )
    };
    let one = on(1);
    for threads in [2, 3, 8] {
        assert_eq!(on(threads), one, "{threads} threads");
    }
    // And the bounced light is there: twice the direct light at albedo 0.5.
    let (all, _) = mean_and_spread(&one);
    let (direct, _) = mean_and_spread(&image(&furnace(0.5, false)));
    assert!((all / direct - 2.0).abs() < 0.02, "{all} against {direct}");
}
