//! Mesh solids through the `liquidsim` binary: `check` refuses an open box, a flipped triangle
//! and a degenerate mesh with exit code 2, naming the file and what is wrong; a closed mesh
//! passes, `simulate` copies it into the run directory's `inputs/`, and `cluster submit` knows
//! that run for the same scene.

use std::path::Path;
use std::process::{Command, Output};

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

/// A 4 cm cube about (0.1, 0.05, 0.05) (`scene::trimesh::cube`, twelve outward triangles) as
/// OBJ, with `edit` applied to the face list first.
fn cube_obj(edit: impl FnOnce(&mut Vec<[u32; 3]>)) -> String {
    let (v, mut f) =
        liquidsim_scene::trimesh::cube(glam::Vec3::new(0.1, 0.05, 0.05), 0.04, glam::Vec3::ZERO);
    let mut s = String::new();
    for p in v {
        s += &format!("v {} {} {}\n", p.x, p.y, p.z);
    }
    edit(&mut f);
    for t in f {
        s += &format!("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
    }
    s
}

const SCENE: &str = r#"
name = "cube"
[simulation]
frames = 1
fps = 50
time_step = 0.001
domain = { min = [0, 0, 0], max = [0.2, 0.2, 0.1] }

[[fluids]]
name = "water"
spacing = 0.01

[[bodies]]
fluid = "water"
shape = { kind = "box", min = [0, 0.12, 0], max = [0.2, 0.16, 0.1] }

[[solids]]
shape = { kind = "mesh", path = "cube.obj", smooth = true }
"#;

#[test]
fn check_refuses_open_flipped_and_degenerate_meshes() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("cube.toml");
    std::fs::write(&scene, SCENE).unwrap();
    let obj = dir.path().join("cube.obj");
    let cases: [(&str, String); 3] = [
        (
            "the mesh is not closed: 4 of its 17 edges are not shared by exactly two triangles",
            cube_obj(|f| {
                f.drain(..2);
            }),
        ),
        (
            "inconsistent winding: 3 edges are run along in the same direction",
            cube_obj(|f| f[3] = [5, 6, 7]),
        ),
        (
            "degenerate: 1 triangles have zero area (e.g. triangle 12",
            cube_obj(|f| f.push([0, 1, 1])),
        ),
    ];
    for (reason, body) in cases {
        std::fs::write(&obj, body).unwrap();
        let out = liquidsim(dir.path(), &["check", "cube.toml"]);
        let stderr = text(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{stderr}");
        assert!(stderr.contains("solids[0].shape.path"), "{stderr}");
        // The file as the scene names it, and what is wrong with it.
        assert!(stderr.contains(&format!("cube.obj: {reason}")), "{stderr}");
    }
    std::fs::write(&obj, cube_obj(|_| {})).unwrap();
    let out = liquidsim(dir.path(), &["check", "cube.toml"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    assert!(stdout.contains("mesh"), "{stdout}");
}

#[test]
fn simulate_copies_the_mesh_into_the_run_directory() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("cube.toml"), SCENE).unwrap();
    std::fs::write(dir.path().join("cube.obj"), cube_obj(|_| {})).unwrap();
    let out = liquidsim(
        dir.path(),
        &["--quiet", "simulate", "cube.toml", "-o", "run"],
    );
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let run = dir.path().join("run");
    assert_eq!(
        std::fs::read(run.join("inputs/solid0-cube.obj")).unwrap(),
        std::fs::read(dir.path().join("cube.obj")).unwrap()
    );
    let copy = std::fs::read_to_string(run.join("scene.toml")).unwrap();
    assert_eq!(
        copy,
        SCENE.replace("path = \"cube.obj\"", "path = \"inputs/solid0-cube.obj\"")
    );
    // `cluster submit` knows the run for this scene fully simulated (its copy names the mesh
    // inside `inputs/`) and submits only the render tasks.
    let out = liquidsim(
        dir.path(),
        &["cluster", "submit", "cube.toml", "-o", "run", "--dry-run"],
    );
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let plan = text(&out.stdout);
    assert!(
        plan.contains("render.sh") && !plan.contains("simulate.sh"),
        "{plan}"
    );
    // The original gone, the run still meshes from its own copy.
    std::fs::remove_file(dir.path().join("cube.obj")).unwrap();
    let out = liquidsim(dir.path(), &["--quiet", "mesh", "run"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    // Mitsuba gets the cube as a PLY of its triangles, the USD stage as a mesh prim.
    let out = liquidsim(
        dir.path(),
        &[
            "--quiet",
            "export",
            "run",
            "--frame",
            "1",
            "--mitsuba",
            "mi",
        ],
    );
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let xml = std::fs::read_to_string(dir.path().join("mi/scene.xml")).unwrap();
    assert!(xml.contains("meshes/solid0.ply"), "{xml}");
    let ply = liquidsim_scene::io::ply::decode_mesh(
        &std::fs::read(dir.path().join("mi/meshes/solid0.ply")).unwrap(),
    );
    // Smooth: the eight shared corners and the twelve triangles.
    let ply = ply.expect("a PLY mesh");
    assert_eq!((ply.positions.len(), ply.triangles.len()), (8, 12));
    let out = liquidsim(
        dir.path(),
        &["--quiet", "export", "run", "--usd", "stage.usda"],
    );
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let stage = std::fs::read_to_string(dir.path().join("stage.usda")).unwrap();
    assert!(stage.contains("Solid0"), "{stage}");
}
