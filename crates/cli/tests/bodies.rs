//! A body filled from a mesh file through the `liquidsim` binary: `check` counts it, `simulate`
//! copies the file into the run directory, and `mesh`, run from elsewhere after the original
//! file is gone, still finds the scene's files through the run directory's copy.

use std::fmt::Write as _;
use std::path::Path;
use std::process::{Command, Output};

use liquidsim_scene::{io, load_scene, populate};

/// Runs the binary in `cwd`.
fn liquidsim(cwd: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_liquidsim"))
        .current_dir(cwd)
        .args(args)
        .output()
        .expect("the liquidsim binary runs")
}

fn text(out: &[u8]) -> String {
    String::from_utf8_lossy(out).into_owned()
}

/// An octahedron |x − c| + |y − c| + |z − c| ≤ r as OBJ text.
fn octahedron(c: [f32; 3], r: f32) -> String {
    let mut s = String::from("# a closed octahedron\n");
    for axis in 0..3 {
        for sign in [1.0, -1.0] {
            let mut p = c;
            p[axis] += sign * r;
            let _ = writeln!(s, "v {} {} {}", p[0], p[1], p[2]);
        }
    }
    for (x, y) in [(1, 3), (3, 2), (2, 4), (4, 1)] {
        let _ = writeln!(s, "f {x} {y} 5\nf {y} {x} 6");
    }
    s
}

const SCENE: &str = r#"
name = "ring"
[simulation]
frames = 2
fps = 50
time_step = 0.001
domain = { min = [0, 0, 0], max = [0.2, 0.2, 0.1] }

[[fluids]]
name = "water"
spacing = 0.01

[[bodies]]
fluid = "water"
shape = { kind = "box", min = [0, 0, 0], max = [0.2, 0.04, 0.1] }

[[bodies]]
fluid = "water"
shape = { kind = "mesh", path = "drop.obj" }
velocity = [0.0, -0.5, 0.0]
"#;

#[test]
fn mesh_body_through_check_simulate_and_mesh_from_other_directories() {
    let tmp = tempfile::tempdir().unwrap();
    let (here, elsewhere, later) = (
        tmp.path().join("scene"),
        tmp.path().join("cwd1"),
        tmp.path().join("cwd2"),
    );
    for d in [&here, &elsewhere, &later] {
        std::fs::create_dir(d).unwrap();
    }
    let obj = here.join("drop.obj");
    std::fs::write(&obj, octahedron([0.1, 0.12, 0.05], 0.045)).unwrap();
    let scene_path = here.join("ring.toml");
    std::fs::write(&scene_path, SCENE).unwrap();
    let scene = load_scene(&scene_path).unwrap();
    let drop = populate::body_particle_count(&scene.bodies[1], 0.01).unwrap();
    // About the octahedron's volume 4/3·r³ in lattice cells.
    let volume = 4.0 / 3.0 * 4.5f64.powi(3);
    assert!(
        ((drop as f64) / volume - 1.0).abs() < 0.15,
        "{drop} vs {volume:.0}"
    );
    let total = 20 * 4 * 10 + drop;

    // check, run from another directory, finds the mesh beside the scene and counts it.
    let scene_arg = scene_path.to_str().unwrap();
    let out = liquidsim(&elsewhere, &["check", scene_arg]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    assert!(
        stdout.contains(&format!("{total} particles at start")),
        "{stdout}"
    );

    let run = tmp.path().join("run");
    let run_arg = run.to_str().unwrap();
    let out = liquidsim(
        &elsewhere,
        &["--quiet", "simulate", scene_arg, "-o", run_arg],
    );
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let frame0 = io::read_particles(&run.join("frames/000000.lsf")).unwrap();
    assert_eq!(frame0.len(), total);
    // The drop falls at its own velocity, the pool rests.
    let falling = frame0.velocities.iter().filter(|v| v.y == -0.5).count();
    assert_eq!(falling, drop);
    assert!(run.join("frames/000002.lsf").exists());
    // The run directory holds the mesh and a scene copy pointing at it.
    assert_eq!(
        std::fs::read(run.join("inputs/1-drop.obj")).unwrap(),
        std::fs::read(&obj).unwrap()
    );
    let copy = std::fs::read_to_string(run.join("scene.toml")).unwrap();
    assert_eq!(
        copy,
        SCENE.replace("path = \"drop.obj\"", "path = \"inputs/1-drop.obj\"")
    );

    // A changed mesh is not the scene the run started with.
    std::fs::write(&obj, octahedron([0.1, 0.12, 0.05], 0.04)).unwrap();
    let out = liquidsim(
        &elsewhere,
        &["--quiet", "simulate", scene_arg, "-o", run_arg, "--resume"],
    );
    assert_eq!(out.status.code(), Some(2), "{}", text(&out.stderr));
    assert!(
        text(&out.stderr).contains("differs"),
        "{}",
        text(&out.stderr)
    );

    // With the original mesh gone, mesh (run from a third directory) reads the run's copy.
    std::fs::remove_file(&obj).unwrap();
    let out = liquidsim(&later, &["--quiet", "mesh", run_arg]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    for n in 0..=2 {
        let mesh = io::read_mesh(&run.join(format!("meshes/{n:06}.ply"))).unwrap();
        assert!(mesh.triangle_count() > 100, "frame {n}");
    }

    // The scene itself now names a missing file: check says which, exit code 2.
    let out = liquidsim(&later, &["check", scene_arg]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains(&format!(
            "ring.toml:19:33: bodies[1].shape.path = {:?}: cannot read",
            obj.display().to_string()
        )),
        "{stderr}"
    );

    // The run's own copy simulates again into the same directory, its files staying in place.
    let copy_arg = run.join("scene.toml");
    let out = liquidsim(
        &later,
        &[
            "--quiet",
            "simulate",
            copy_arg.to_str().unwrap(),
            "-o",
            run_arg,
        ],
    );
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert_eq!(
        std::fs::read_to_string(run.join("scene.toml")).unwrap(),
        copy
    );
    assert_eq!(
        io::read_particles(&run.join("frames/000000.lsf")).unwrap(),
        frame0
    );
}
