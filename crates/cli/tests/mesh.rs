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
