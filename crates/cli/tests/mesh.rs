//! `liquidsim mesh` in-process: a run directory (skip, --force, --frame), a foreign particle file,
//! and the exit codes of bad input.

use std::path::{Path, PathBuf};

use liquidsim_scene::{Medium, io, load_scene, populate};

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn liquidsim(args: &[&str]) -> u8 {
    let mut all = vec!["liquidsim", "--quiet"];
    all.extend_from_slice(args);
    liquidsim::main_with_args(all)
}

/// A run directory with the dam-break scene and two frames (0 and 1, the initial column).
fn run_dir() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let scene_path = dir.path().join("scene.toml");
    std::fs::copy(repo().join("scenes/dam_break.toml"), &scene_path).unwrap();
    let scene = load_scene(&scene_path).unwrap();
    let mut frame = populate::initial_frame(&scene).unwrap();
    for n in 0..2 {
        frame.frame = n;
        let path = dir.path().join(format!("frames/{n:06}.lsf"));
        io::write_particles(&path, &frame).unwrap();
    }
    dir
}

fn modified(p: &Path) -> std::time::SystemTime {
    std::fs::metadata(p).unwrap().modified().unwrap()
}

#[test]
fn run_directory_frames_are_meshed_once_unless_forced() {
    let dir = run_dir();
    let d = dir.path().to_str().unwrap();
    assert_eq!(liquidsim(&["mesh", d]), 0);
    let m0 = dir.path().join("meshes/000000.ply");
    let m1 = dir.path().join("meshes/000001.ply");
    let mesh = io::read_mesh(&m0).unwrap();
    assert!(mesh.triangle_count() > 1000);
    assert!(
        mesh.sides
            .iter()
            .all(|s| s.back == Medium::fluid(0) && s.front.is_air())
    );
    // The column stands on the floor and against two walls: flush, nothing outside the tank.
    let lowest = mesh
        .positions
        .iter()
        .map(|p| p.y)
        .fold(f32::INFINITY, f32::min);
    assert!(lowest.abs() < 1e-5, "lowest vertex at {lowest}");
    assert!(m1.exists());
    let before = modified(&m1);
    std::thread::sleep(std::time::Duration::from_millis(20));
    assert_eq!(liquidsim(&["mesh", d, "--frame", "1"]), 0);
    assert_eq!(
        modified(&m1),
        before,
        "an existing mesh was redone without --force"
    );
    assert_eq!(
        liquidsim(&["mesh", d, "--frames", "1..1", "--force", "--iso", "0.5"]),
        0
    );
    assert_ne!(modified(&m1), before);
    // No such frame, a bad range, a bad parameter: invalid input.
    assert_eq!(liquidsim(&["mesh", d, "--frame", "7"]), 2);
    assert_eq!(liquidsim(&["mesh", d, "--frames", "3..1"]), 2);
    assert_eq!(liquidsim(&["mesh", d, "--cell-size=-1"]), 2);
    assert_eq!(liquidsim(&["mesh", "/nonexistent/run"]), 2);
}

#[test]
fn a_foreign_particle_file_is_meshed() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("splish.ply");
    let input = repo().join("tests/data/dambreak_r0.025_t0.4.vtk");
    let code = liquidsim(&[
        "mesh",
        "--particles",
        input.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0);
    let mesh = io::read_mesh(&out).unwrap();
    assert!(mesh.triangle_count() > 10_000);
    assert!(mesh.signed_volume() > 0.0);
    let missing = dir.path().join("missing.vtk");
    let code = liquidsim(&[
        "mesh",
        "--particles",
        missing.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
}

/// A block of water and one sphere solid, either moving into the block's middle by t = 1 s or
/// written there at rest; frames 0 (t = 0) and 1 (t = 1) hold the same particles.
fn sphere_run(solid: &str) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let scene_path = dir.path().join("scene.toml");
    let text = format!(
        r#"
name = "moving_sphere"
[simulation]
domain = {{ min = [0.0, 0.0, 0.0], max = [0.4, 0.4, 0.4] }}
[[fluids]]
name = "water"
spacing = 0.02
[[bodies]]
fluid = "water"
shape = {{ kind = "box", min = [0.1, 0.1, 0.1], max = [0.3, 0.3, 0.3] }}
[[solids]]
boundary_particles = false
{solid}
"#
    );
    std::fs::write(&scene_path, text).unwrap();
    let scene = load_scene(&scene_path).unwrap();
    let mut frame = populate::initial_frame(&scene).unwrap();
    for n in 0..2 {
        frame.frame = n;
        frame.time = n as f64;
        io::write_particles(&dir.path().join(format!("frames/{n:06}.lsf")), &frame).unwrap();
    }
    dir
}

#[test]
fn a_moving_solid_clips_the_surface_at_its_pose_at_the_frame_time() {
    let moving = sphere_run(
        r#"shape = { kind = "sphere", center = [0.2, 0.2, -0.5], radius = 0.06 }
motion = [{ t = 0.0 }, { t = 1.0, translate = [0.0, 0.0, 0.6875] }]"#,
    );
    let fixed =
        sphere_run(r#"shape = { kind = "sphere", center = [0.2, 0.2, 0.1875], radius = 0.06 }"#);
    for dir in [&moving, &fixed] {
        assert_eq!(liquidsim(&["mesh", dir.path().to_str().unwrap()]), 0);
    }
    let read = |dir: &tempfile::TempDir, n: u64| {
        std::fs::read(dir.path().join(format!("meshes/{n:06}.ply"))).unwrap()
    };
    // At t = 1 s the moved sphere clips exactly as the sphere written there (the move is
    // exact in binary: -0.5 + 0.6875 = 0.1875).
    assert!(read(&moving, 1) == read(&fixed, 1), "the meshes differ");
    let on_sphere = |n: u64| {
        let mesh = io::read_mesh(&moving.path().join(format!("meshes/{n:06}.ply"))).unwrap();
        let centre = glam::Vec3::new(0.2, 0.2, 0.1875);
        let inside = mesh
            .positions
            .iter()
            .filter(|p| (**p - centre).length() < 0.06 - 5e-4)
            .count();
        let on = mesh
            .positions
            .iter()
            .filter(|p| ((**p - centre).length() - 0.06).abs() < 1e-3)
            .count();
        (inside, on)
    };
    // At t = 0 the sphere is far away: the block has no cavity; at t = 1 it has one, flush on
    // the sphere and with no vertex inside it beyond the chord error of the cells (measured
    // 0.2 mm deepest: a cell edge's straight cut through the 6 cm sphere).
    assert_eq!(on_sphere(0), (0, 0));
    let (inside, on) = on_sphere(1);
    assert_eq!(inside, 0);
    assert!(on > 100, "{on} vertices on the moved sphere");
}
