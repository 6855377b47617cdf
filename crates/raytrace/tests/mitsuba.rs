//! Radiometric agreement with Mitsuba 3 on the shared glass-sphere scene.
//!
//! Mask: the directly lit floor, the pixels where Mitsuba's 1024-spp path and direct references
//! agree within 2 % (there only direct light reaches). On it our 64-spp render must have a mean
//! signed relative difference within 1 % of the path reference and a mean absolute one no larger
//! than Mitsuba's own 64-spp image has (3.2 %). Inside the sphere's silhouette the refracted checker
//! must land on the same pixels: bright and dark squares of the reference (relative to a local mean)
//! are bright and dark in ours.

use std::path::{Path, PathBuf};

use glam::Vec3;
use liquidsim_raytrace::geometry::Analytic;
use liquidsim_raytrace::{Camera, Film, RenderJob, RenderOutcome, World, render};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn reference(name: &str) -> Film {
    Film::read_exr(&root().join("tests/data/mitsuba").join(name)).expect("reference EXR")
}

fn lum(c: Vec3) -> f32 {
    (c.x + c.y + c.z) / 3.0
}

fn render_scene(file: &str) -> (World, Film) {
    let scene = liquidsim_scene::load_scene(&root().join("scenes").join(file)).expect("scene");
    let world = World::new(&scene, &[]).expect("world");
    let job = RenderJob::from_world(&world);
    match render(&world, &job, None, &|_| {}).expect("render") {
        RenderOutcome::Complete { film, .. } => (world, film),
        RenderOutcome::Incomplete { .. } => panic!("incomplete"),
    }
}

/// Mean signed and mean absolute relative difference of `img` against `reference` on `mask`.
fn stats(img: &Film, reference: &Film, mask: &[bool]) -> (f64, f64, usize) {
    let (mut signed, mut abs, mut n) = (0.0f64, 0.0f64, 0usize);
    for (i, &m) in mask.iter().enumerate() {
        if m {
            let r = lum(reference.pixels[i]) as f64;
            let d = (lum(img.pixels[i]) as f64 - r) / r;
            signed += d;
            abs += d.abs();
            n += 1;
        }
    }
    (signed / n as f64, abs / n as f64, n)
}

fn direct_floor_mask(path: &Film, direct: &Film) -> Vec<bool> {
    path.pixels
        .iter()
        .zip(&direct.pixels)
        .map(|(p, d)| {
            let (p, d) = (lum(*p), lum(*d));
            p > 1e-3 && ((p - d) / p).abs() <= 0.02
        })
        .collect()
}

/// Pixels whose centre ray hits the sphere at least `margin` pixels inside its silhouette.
fn sphere_mask(world: &World, w: u32, h: u32, margin: f32) -> Vec<bool> {
    let cam = Camera::new(&world.camera, w, h).unwrap();
    let sphere = Analytic::Sphere {
        center: Vec3::new(0.0, 0.6, 0.0),
        radius: 0.5,
    };
    let mut m = Vec::new();
    for y in 0..h {
        for x in 0..w {
            let inside = [
                (-margin, 0.0),
                (margin, 0.0),
                (0.0, -margin),
                (0.0, margin),
                (0.0, 0.0),
            ]
            .iter()
            .all(|&(dx, dy)| {
                let r = cam.ray(x as f32 + 0.5 + dx, y as f32 + 0.5 + dy);
                sphere.intersect(&r, 0.0, 100.0).is_some()
            });
            m.push(inside);
        }
    }
    m
}

/// −1 dark, +1 bright, 0 undecided: the pixel against the mean of its 9 × 9 neighbourhood.
fn checker_class(img: &Film, i: usize) -> i32 {
    let (w, h) = (img.width as i64, img.height as i64);
    let (x, y) = (i as i64 % w, i as i64 / w);
    let (mut s, mut n) = (0.0, 0);
    for dy in -4..=4 {
        for dx in -4..=4 {
            let (nx, ny) = (x + dx, y + dy);
            if nx >= 0 && ny >= 0 && nx < w && ny < h {
                s += lum(img.pixels[(ny * w + nx) as usize]);
                n += 1;
            }
        }
    }
    let ratio = lum(img.pixels[i]) / (s / n as f32).max(1e-6);
    if ratio > 1.25 {
        1
    } else if ratio < 0.8 {
        -1
    } else {
        0
    }
}

#[test]
fn glass_sphere_agrees_with_mitsuba() {
    let path = reference("glass_sphere_path_1024spp.exr");
    let direct = reference("glass_sphere_direct_1024spp.exr");
    let mitsuba64 = reference("glass_sphere_path_64spp.exr");
    let mask = direct_floor_mask(&path, &direct);
    let (ms, ma, n) = stats(&mitsuba64, &path, &mask);
    println!("mask: {n} directly lit floor pixels");
    println!(
        "Mitsuba 64 spp vs 1024 path: signed {:+.2} %, absolute {:.2} %",
        100.0 * ms,
        100.0 * ma
    );

    let (world, ours) = render_scene("glass_sphere.toml");
    assert_eq!((ours.width, ours.height), (path.width, path.height));
    let (s, a, _) = stats(&ours, &path, &mask);
    println!(
        "ours 64 spp vs Mitsuba 1024 path: signed {:+.2} %, absolute {:.2} %",
        100.0 * s,
        100.0 * a
    );
    let (ds, da, _) = stats(&ours, &direct, &mask);
    println!(
        "ours vs Mitsuba 1024 direct: signed {:+.2} %, absolute {:.2} %",
        100.0 * ds,
        100.0 * da
    );
    assert!(n > 50_000, "mask too small: {n}");
    assert!(s.abs() <= 0.01, "mean signed difference {:.3} %", 100.0 * s);
    assert!(a <= 0.032, "mean absolute difference {:.3} %", 100.0 * a);

    // The refracted checker lands on the same pixels.
    let sm = sphere_mask(&world, ours.width, ours.height, 3.0);
    let (mut decided, mut agree, mut opposite) = (0, 0, 0);
    for (i, &m) in sm.iter().enumerate() {
        if !m {
            continue;
        }
        let r = checker_class(&path, i);
        if r == 0 {
            continue;
        }
        decided += 1;
        match checker_class(&ours, i) * r {
            1 => agree += 1,
            -1 => opposite += 1,
            _ => {}
        }
    }
    let frac = agree as f64 / decided as f64;
    println!(
        "refracted checker: {decided} decided sphere pixels, {:.1} % same class, {:.1} % opposite",
        100.0 * frac,
        100.0 * opposite as f64 / decided as f64
    );
    assert!(decided > 2000, "too few decided pixels: {decided}");
    assert!(
        frac >= 0.80,
        "refracted checker agreement {:.1} %",
        100.0 * frac
    );
    assert!((opposite as f64) < 0.03 * decided as f64);
}

#[test]
fn absorbing_sphere_tints_like_mitsuba_volpath() {
    let volpath = reference("glass_sphere_absorbing_volpath_1024spp.exr");
    let (world, ours) = render_scene("glass_sphere_absorbing.toml");
    // Compare the mean colour over the sphere's upper half (the refracted, directly lit floor;
    // the lower half sees the floor in the sphere's shadow, where Mitsuba has its caustic).
    let sm = sphere_mask(&world, ours.width, ours.height, 3.0);
    let (mut a, mut b) = (Vec3::ZERO, Vec3::ZERO);
    let mut ys = Vec::new();
    for (i, &m) in sm.iter().enumerate() {
        if m {
            ys.push(i / ours.width as usize);
        }
    }
    let y_mid = (ys.iter().min().unwrap() + ys.iter().max().unwrap()) / 2;
    for (i, &m) in sm.iter().enumerate() {
        if m && i / (ours.width as usize) < y_mid {
            a += ours.pixels[i];
            b += volpath.pixels[i];
        }
    }
    let ratio = a / b;
    println!(
        "absorbing sphere, upper half: ours / Mitsuba volpath = {ratio:?}; ours {a:?}, Mitsuba {b:?}"
    );
    // Colour balance (blue over red) agrees within 10 %.
    let balance = (a.z / a.x) / (b.z / b.x);
    println!("blue/red balance ratio {balance:.3}");
    assert!((balance - 1.0).abs() < 0.10, "balance {balance}");
    for c in ratio.to_array() {
        assert!((c - 1.0).abs() < 0.15, "channel ratio {ratio:?}");
    }
}

/// The caustic mask (white = in): floor pixels in the sphere's full shadow where Mitsuba's
/// 1024-spp path image is bright.
fn caustic_mask() -> (Vec<bool>, u32, u32) {
    let img = image::open(root().join("tests/data/mitsuba/glass_sphere_caustic_mask.png"))
        .expect("caustic mask")
        .to_luma8();
    let (w, h) = img.dimensions();
    (img.pixels().map(|p| p.0[0] > 127).collect(), w, h)
}

/// Mean absolute relative difference of `img` against `reference` over the 4 × 4-pixel blocks
/// lying wholly inside `mask`, the relative difference of the total energy in the mask and
/// the number of such blocks.
fn caustic_error(img: &Film, reference: &Film, mask: &[bool], w: u32, h: u32) -> (f64, f64, usize) {
    let (mut abs, mut blocks) = (0.0f64, 0usize);
    for by in 0..h / 4 {
        for bx in 0..w / 4 {
            let idx = |dx: u32, dy: u32| ((4 * by + dy) * w + 4 * bx + dx) as usize;
            if !(0..16).all(|k| mask[idx(k % 4, k / 4)]) {
                continue;
            }
            let (mut a, mut b) = (0.0f64, 0.0f64);
            for k in 0..16 {
                a += lum(img.pixels[idx(k % 4, k / 4)]) as f64;
                b += lum(reference.pixels[idx(k % 4, k / 4)]) as f64;
            }
            abs += ((a - b) / b).abs();
            blocks += 1;
        }
    }
    let (mut a, mut b) = (0.0f64, 0.0f64);
    for (i, &m) in mask.iter().enumerate() {
        if m {
            a += lum(img.pixels[i]) as f64;
            b += lum(reference.pixels[i]) as f64;
        }
    }
    (abs / blocks as f64, (a - b) / b, blocks)
}

#[test]
fn glass_sphere_caustic_agrees_with_mitsuba() {
    // The caustic under the ball at the scene's default photon settings (lattice estimates on
    // at 512² × 64): averaged over 4 × 4 blocks inside the mask within 3 % of Mitsuba's 1024-spp
    // path image (measured 2.47 %; Mitsuba's own 64-spp image: 9.6 %), the mask's total energy
    // within 1 % (measured +0.07 %; Mitsuba 64 spp: 0.4 %).
    let path = reference("glass_sphere_path_1024spp.exr");
    let mitsuba64 = reference("glass_sphere_path_64spp.exr");
    let (mask, w, h) = caustic_mask();
    assert_eq!((w, h), (path.width, path.height));
    let (mb, me, blocks) = caustic_error(&mitsuba64, &path, &mask, w, h);
    println!(
        "caustic mask: {} pixels, {blocks} whole 4x4 blocks; Mitsuba 64 spp vs 1024: block error {:.2} %, energy {:+.2} %",
        mask.iter().filter(|&&m| m).count(),
        100.0 * mb,
        100.0 * me
    );
    let (world, ours) = render_scene("glass_sphere.toml");
    assert!(world.settings.caustics, "caustics are on by default");
    let whitted = liquidsim_raytrace::Whitted::new(&world);
    let map = whitted
        .caustic_map()
        .expect("the glass sphere has a caustic map");
    println!(
        "caustic map: {} of {} photons stored, {:.1} MB",
        map.len(),
        map.emitted,
        map.bytes() as f64 / 1e6
    );
    assert!(map.bytes() < 200_000_000, "{} bytes", map.bytes());
    let (b, e, _) = caustic_error(&ours, &path, &mask, w, h);
    println!(
        "ours vs Mitsuba 1024 path in the caustic: block error {:.2} %, energy {:+.2} %",
        100.0 * b,
        100.0 * e
    );
    assert!(blocks > 50, "too few blocks: {blocks}");
    assert!(e.abs() <= 0.01, "caustic energy {:+.2} %", 100.0 * e);
    assert!(b <= 0.03, "caustic block error {:.2} %", 100.0 * b);

    // Without the photon map, shadow rays pass straight through the glass: most of the
    // caustic's light is missing.
    let mut scene =
        liquidsim_scene::load_scene(&root().join("scenes/glass_sphere.toml")).expect("scene");
    scene.render.caustics = false;
    let world = World::new(&scene, &[]).expect("world");
    let film = match render(&world, &RenderJob::from_world(&world), None, &|_| {}) {
        Ok(RenderOutcome::Complete { film, .. }) => film,
        _ => panic!("render failed"),
    };
    let (b_off, e_off, _) = caustic_error(&film, &path, &mask, w, h);
    println!(
        "without caustics: block error {:.2} %, energy {:+.2} % ({:.0} % of the reference's)",
        100.0 * b_off,
        100.0 * e_off,
        100.0 * (1.0 + e_off)
    );
    assert!(
        e_off < -0.5,
        "without caustics the energy is {:+.2} %",
        100.0 * e_off
    );
}
