//! End to end: scene → simulate → mesh → render through the very entry point the binary uses.

use std::path::{Path, PathBuf};

fn scene() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/tiny_splash.toml")
}

fn liquidsim(args: &[&str]) -> u8 {
    let mut all = vec!["liquidsim", "--quiet"];
    all.extend_from_slice(args);
    liquidsim::main_with_args(all)
}

fn run_pipeline(dir: &Path, threads: &str) {
    let d = dir.to_str().expect("utf-8 temp path");
    let s = scene();
    let code = liquidsim(&[
        "--threads",
        threads,
        "run",
        s.to_str().expect("utf-8"),
        "-o",
        d,
    ]);
    assert_eq!(code, 0, "liquidsim run failed");
}

fn files(dir: &Path, sub: &str) -> Vec<(String, Vec<u8>)> {
    let mut out: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir.join(sub))
        .unwrap_or_else(|e| panic!("{}/{sub}: {e}", dir.display()))
        .map(|e| {
            let p = e.expect("entry").path();
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read(&p).expect("readable"))
        })
        .collect();
    out.sort();
    out
}

#[test]
fn run_produces_every_stage_and_is_thread_count_independent() {
    let one = tempfile::tempdir().unwrap();
    let two = tempfile::tempdir().unwrap();
    let three = tempfile::tempdir().unwrap();
    run_pipeline(one.path(), "1");
    run_pipeline(two.path(), "2");
    run_pipeline(three.path(), "3");

    // Frames 0..=3 at every stage.
    for (sub, ext) in [("frames", "lsf"), ("meshes", "ply"), ("images", "png")] {
        let names: Vec<String> = files(one.path(), sub).into_iter().map(|(n, _)| n).collect();
        let expected: Vec<String> = (0..=3).map(|i| format!("{i:06}.{ext}")).collect();
        assert_eq!(names, expected, "{sub}");
        assert_eq!(
            files(one.path(), sub),
            files(two.path(), sub),
            "{sub} differ between 1 and 2 threads"
        );
        assert_eq!(
            files(one.path(), sub),
            files(three.path(), sub),
            "{sub} differ between 1 and 3 threads"
        );
    }

    // Particles are conserved, and none was pushed through a wall: the collision would have
    // clamped it onto the wall's plane, and the boundary particles keep the liquid off it.
    let first = liquidsim_scene::io::read_particles(&one.path().join("frames/000000.lsf")).unwrap();
    let last = liquidsim_scene::io::read_particles(&one.path().join("frames/000003.lsf")).unwrap();
    assert_eq!(first.len(), 216);
    assert_eq!(last.len(), first.len());
    let domain = liquidsim_scene::Aabb::new(glam::Vec3::ZERO, glam::Vec3::splat(0.2));
    let gap = |p: glam::Vec3| {
        (p - domain.min)
            .min_element()
            .min((domain.max - p).min_element())
    };
    for f in 0..=3 {
        let frame =
            liquidsim_scene::io::read_particles(&one.path().join(format!("frames/{f:06}.lsf")))
                .unwrap();
        let closest = frame
            .positions
            .iter()
            .map(|&p| gap(p))
            .fold(f32::MAX, f32::min);
        assert!(
            closest > 0.02 * 0.02,
            "frame {f}: a particle {closest} m from a wall (0.02 spacings at most)"
        );
    }
    // The block has fallen.
    let mean_y = |f: &liquidsim_scene::ParticleFrame| {
        f.positions.iter().map(|p| p.y).sum::<f32>() / f.len() as f32
    };
    assert!(mean_y(&last) < mean_y(&first) - 0.01);

    // The mesh is a closed surface around roughly the liquid's volume.
    let mesh = liquidsim_scene::io::read_mesh(&one.path().join("meshes/000000.ply")).unwrap();
    assert!(mesh.is_consistent() && !mesh.is_empty());
    let volume = mesh.signed_volume();
    let expected = 216.0 * 0.02f64.powi(3);
    assert!(
        (volume / expected - 1.0).abs() < 0.15,
        "volume {volume} vs {expected}"
    );

    // The image shows something: neither black nor one flat colour.
    let img = image::open(one.path().join("images/000003.png"))
        .unwrap()
        .to_rgb8();
    assert_eq!(img.dimensions(), (64, 48));
    let lum: Vec<f32> = img
        .pixels()
        .map(|p| p.0.iter().map(|&c| c as f32).sum::<f32>() / 3.0)
        .collect();
    let mean = lum.iter().sum::<f32>() / lum.len() as f32;
    let var = lum.iter().map(|l| (l - mean).powi(2)).sum::<f32>() / lum.len() as f32;
    assert!(mean > 10.0, "image is black (mean {mean})");
    assert!(var.sqrt() > 5.0, "image is flat (std {})", var.sqrt());
}

#[test]
fn second_run_skips_finished_work_and_changes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    run_pipeline(dir.path(), "2");
    let before: Vec<_> = ["frames", "meshes", "images"]
        .iter()
        .flat_map(|s| files(dir.path(), s))
        .collect();
    let stamp = std::fs::metadata(dir.path().join("images/000002.png"))
        .unwrap()
        .modified()
        .unwrap();
    run_pipeline(dir.path(), "2");
    let after: Vec<_> = ["frames", "meshes", "images"]
        .iter()
        .flat_map(|s| files(dir.path(), s))
        .collect();
    assert_eq!(before, after);
    let stamp2 = std::fs::metadata(dir.path().join("images/000002.png"))
        .unwrap()
        .modified()
        .unwrap();
    assert_eq!(stamp, stamp2, "a finished image was rendered again");
}

#[test]
fn run_rejects_an_invalid_scene_with_exit_code_2() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.toml");
    std::fs::write(
        &bad,
        "[simulation]\ndomain = { min = [0, 0, 0], max = [1, 1, 1] }\n",
    )
    .unwrap();
    let code = liquidsim(&[
        "run",
        bad.to_str().unwrap(),
        "-o",
        dir.path().join("out").to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(
        !dir.path().join("out").exists(),
        "an invalid scene must not create a run directory"
    );
}

#[test]
fn run_checks_render_options_before_simulating() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let s = scene();
    for bad in [["--spp", "0"], ["--resolution", "0x10"]] {
        let mut args = vec!["run", s.to_str().unwrap(), "-o", out.to_str().unwrap()];
        args.extend_from_slice(&bad);
        assert_eq!(liquidsim(&args), 2, "{bad:?}");
        assert!(!out.exists(), "{bad:?}: nothing may be simulated");
    }
}
