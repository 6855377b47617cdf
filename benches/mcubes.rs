//! Benches of the mcubes crate (names `mcubes/...`, stable across changes: the performance record).
//!
//! Particles of radius r (spacing s = 2r) on a jittered lattice; cell size 0.5 r and a kernel whose
//! compact support is 4 r, which is splashsurf's `--smoothing-length 2` (its support is twice the
//! smoothing length) with `--cube-size 0.5`. `mcubes/dam_break/100k` is a dam-break column in the
//! corner of its domain, clipped against the three walls it touches.
//!
//! With `MCUBES_BENCH_SPLASHSURF=1` and `pysplashsurf` installed, each data set is also written to
//! `target/mcubes-bench/<name>.npy` and meshed by splashsurf's `reconstruction_pipeline` (iso 0.6;
//! its `reconstruct_surface` entry was ten times slower here) in the same run, once without
//! post-processing and once with the smoothing its documentation recommends (mesh clean-up, 25
//! iterations of weighted Laplacian smoothing, normals smoothed 10 times); its best wall time of
//! three (of `MCUBES_BENCH_SPLASHSURF_RUNS` runs if set: one is enough for `sphere/1m`, which takes
//! minutes on a loaded two-core machine) and its triangle count are printed beside ours.
//!
//! For one run of ours on the million particles beside splashsurf's:
//! `MCUBES_BENCH_SPLASHSURF=1 MCUBES_BENCH_SPLASHSURF_RUNS=1 cargo bench --bench mcubes --
//! --profile-time 1 sphere/1m` (our "first run" line; the profiled run repeats it).

use std::hint::black_box;
use std::path::PathBuf;
use std::time::Instant;

use criterion::{Criterion, criterion_group, criterion_main};
use glam::Vec3;
use liquidsim_mcubes::{MeshParams, mesh_particles};
use liquidsim_scene::rng::Rng;
use liquidsim_scene::{Aabb, ParticleFrame};

const R: f32 = 0.01;
const S: f32 = 2.0 * R;

fn jittered(counts: [usize; 3], keep: impl Fn(Vec3) -> bool) -> Vec<Vec3> {
    let mut rng = Rng::new(42);
    let mut out = Vec::new();
    for z in 0..counts[2] {
        for y in 0..counts[1] {
            for x in 0..counts[0] {
                let c = (Vec3::new(x as f32, y as f32, z as f32) + 0.5) * S;
                if keep(c) {
                    let j = Vec3::new(
                        rng.range_f32(-0.1, 0.1),
                        rng.range_f32(-0.1, 0.1),
                        rng.range_f32(-0.1, 0.1),
                    );
                    out.push(c + j * S);
                }
            }
        }
    }
    out
}

/// A ball of about `n` particles.
fn sphere(n: usize) -> Vec<Vec3> {
    let radius = (n as f32 * 3.0 / (4.0 * std::f32::consts::PI)).cbrt() * S;
    let k = (2.0 * radius / S).ceil() as usize + 1;
    let centre = Vec3::splat(k as f32 * 0.5 * S);
    jittered([k; 3], |c| c.distance(centre) < radius)
}

fn frame(positions: Vec<Vec3>) -> ParticleFrame {
    let n = positions.len();
    ParticleFrame {
        positions,
        velocities: vec![Vec3::ZERO; n],
        fluid_ids: vec![0; n],
        ..Default::default()
    }
}

fn params() -> MeshParams {
    MeshParams::new(0.5 * R, 4.0 * R).with_spacings(vec![S])
}

/// splashsurf's best time of three (or `MCUBES_BENCH_SPLASHSURF_RUNS`) on the same particles and its triangle count, raw and smoothed,
/// if it is installed and asked for.
fn splashsurf_seconds(name: &str, positions: &[Vec3]) -> Option<String> {
    std::env::var_os("MCUBES_BENCH_SPLASHSURF")?;
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/mcubes-bench");
    std::fs::create_dir_all(&dir).ok()?;
    let path = dir.join(format!("{}.npy", name.replace('/', "_")));
    // A minimal .npy (version 1.0, little-endian f32, C order).
    let mut header = format!(
        "{{'descr': '<f4', 'fortran_order': False, 'shape': ({}, 3), }}",
        positions.len()
    );
    while (10 + header.len() + 1) % 64 != 0 {
        header.push(' ');
    }
    header.push('\n');
    let mut bytes = b"\x93NUMPY\x01\x00".to_vec();
    bytes.extend((header.len() as u16).to_le_bytes());
    bytes.extend(header.as_bytes());
    for p in positions {
        for c in p.to_array() {
            bytes.extend(c.to_le_bytes());
        }
    }
    std::fs::write(&path, bytes).ok()?;
    let runs: u32 = std::env::var("MCUBES_BENCH_SPLASHSURF_RUNS")
        .ok()
        .and_then(|r| r.parse().ok())
        .filter(|&r| r > 0)
        .unwrap_or(3);
    let script = format!(
        "import time, numpy as np, pysplashsurf as ps\n\
         p = np.load('{}')\n\
         smooth = dict(mesh_cleanup=True, mesh_smoothing_iters=25, mesh_smoothing_weights=True, compute_normals=True, normals_smoothing_iters=10)\n\
         for name, extra in (('raw', {{}}), ('smoothed', smooth)):\n\
         \x20   best = 1e9\n\
         \x20   for _ in range({runs}):\n\
         \x20       t = time.perf_counter()\n\
         \x20       out = ps.reconstruction_pipeline(p, particle_radius={R}, rest_density=1000.0, smoothing_length=2.0, cube_size=0.5, iso_surface_threshold=0.6, **extra)\n\
         \x20       best = min(best, time.perf_counter() - t)\n\
         \x20   print(f'{{name}} {{best:.3f}} s, {{out[0].ncells}} triangles;', end=' ')\n",
        path.display(),
    );
    let out = std::process::Command::new("python3")
        .arg("-c")
        .arg(script)
        .output()
        .ok()?;
    let text = String::from_utf8_lossy(&out.stdout).trim().to_string();
    (!text.is_empty()).then_some(text)
}

fn bench_one(
    c: &mut Criterion,
    name: &str,
    f: ParticleFrame,
    domain: Option<Aabb>,
    samples: usize,
) {
    // A data set the command line's filter (its last word that is neither a flag nor a flag's
    // number) leaves out is neither meshed nor given to splashsurf.
    let filter = std::env::args()
        .skip(1)
        .rfind(|a| !a.starts_with('-') && a.parse::<f64>().is_err());
    if filter.is_some_and(|f| !format!("mcubes/{name}").contains(&f)) {
        return;
    }
    let p = params();
    let t = Instant::now();
    let mesh = mesh_particles(&f, &p, &[], domain).expect("bench particles mesh");
    let ours = t.elapsed().as_secs_f64();
    eprintln!(
        "{name}: {} particles, {} triangles, first run {ours:.3} s",
        f.len(),
        mesh.triangle_count()
    );
    if let Some(theirs) = splashsurf_seconds(name, &f.positions) {
        eprintln!("{name}: splashsurf: {theirs}");
    }
    let mut g = c.benchmark_group("mcubes");
    g.sample_size(samples);
    g.bench_function(name, |b| {
        b.iter(|| black_box(mesh_particles(&f, &p, &[], domain).expect("mesh")))
    });
    g.finish();
}

fn benches(c: &mut Criterion) {
    bench_one(c, "sphere/100k", frame(sphere(100_000)), None, 10);
    bench_one(c, "sphere/1m", frame(sphere(1_000_000)), None, 10);
    // A dam-break column: 40 × 62 × 40 particles in the corner of a 2 × 1.5 × 1 m tank.
    let column = jittered([40, 62, 40], |_| true);
    let tank = Aabb::new(Vec3::ZERO, Vec3::new(2.0, 1.5, 1.0));
    bench_one(c, "dam_break/100k", frame(column), Some(tank), 10);
}

criterion_group!(mcubes, benches);
criterion_main!(mcubes);
