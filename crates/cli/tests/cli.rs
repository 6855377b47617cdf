//! The `liquidsim` binary as a user runs it: exit codes, messages, help.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn liquidsim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_liquidsim"))
        .args(args)
        .output()
        .expect("the liquidsim binary runs")
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn text(out: &[u8]) -> String {
    String::from_utf8_lossy(out).into_owned()
}

#[test]
fn check_accepts_every_bundled_scene_with_a_summary() {
    let mut n = 0;
    for entry in std::fs::read_dir(repo().join("scenes")).expect("scenes/") {
        let path = entry.expect("entry").path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let out = liquidsim(&["check", path.to_str().expect("utf-8 path")]);
        let stdout = text(&out.stdout);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}: {}",
            path.display(),
            text(&out.stderr)
        );
        assert!(stdout.contains(": ok"), "{stdout}");
        assert!(stdout.contains("particles at start"), "{stdout}");
        assert!(stdout.contains("boundary (estimate)"), "{stdout}");
        n += 1;
    }
    assert!(n >= 6, "expected the six thesis scenes, found {n}");
}

/// What `liquidsim check scenes/NAME.toml` prints (it must succeed).
fn checked(name: &str) -> String {
    let path = repo().join("scenes").join(name);
    let out = liquidsim(&["check", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    text(&out.stdout)
}

#[test]
fn check_counts_what_the_emitters_bring_and_warns_of_nothing_simulated() {
    for name in ["four_layers.toml", "red_fountain.toml", "dam_break.toml"] {
        assert!(!checked(name).contains("warning"), "{name}");
    }
    // The fountain: the 80 × 4 × 40 pool and one particle per 0.5 ms step for 2.2 s.
    let stdout = checked("red_fountain.toml");
    assert!(
        stdout.contains("17200 fluid at the end (3.000 s)"),
        "{stdout}"
    );
}

#[test]
fn summary_names_the_caustic_and_bounced_light_settings() {
    let stdout = checked("glass_sphere.toml");
    assert!(
        stdout.contains("caustics   300000 photons, gather radius 0.01 m"),
        "{stdout}"
    );
    // The bundled liquid shots ask for more gather rays than the default 16.
    assert!(
        stdout.contains("bounced    100000 global photons, radius 0.03 m, 16 gather rays a pixel"),
        "{stdout}"
    );
    assert!(
        checked("dam_break.toml").contains("64 gather rays a pixel"),
        "the dam break's own setting"
    );
}

#[test]
fn summary_names_the_mesh_kernels() {
    assert!(
        checked("dam_break.toml").contains(", anisotropic kernels, smooth normals"),
        "anisotropic kernels by default"
    );
    let path = repo().join("scenes/dam_break.toml");
    let out = liquidsim(&[
        "check",
        path.to_str().unwrap(),
        "--set",
        "mesh.anisotropic=false",
    ]);
    assert!(out.status.success());
    assert!(text(&out.stdout).contains(", isotropic kernels, "));
}

#[test]
fn dam_break_summary_counts_particles() {
    let stdout = checked("dam_break.toml");
    let line = stdout
        .lines()
        .find(|l| l.contains("[0] water"))
        .unwrap_or_else(|| panic!("no fluid line in {stdout}"));
    let count: usize = line
        .split_whitespace()
        .nth(2)
        .and_then(|c| c.parse().ok())
        .unwrap_or_else(|| panic!("no count in {line:?}"));
    let scene = liquidsim_scene::load_scene(&repo().join("scenes/dam_break.toml")).unwrap();
    assert_eq!(
        count,
        liquidsim_scene::populate::initial_frame(&scene)
            .unwrap()
            .len()
    );
}

#[test]
fn invalid_scene_exits_2_and_names_every_problem() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.toml");
    std::fs::write(
        &path,
        "[simulation]\ndomain = { min = [0, 0, 0], max = [1, 1, 1] }\n\n[[fluids]]\nname = \"w\"\nspacing = -0.01\nfriction = 3\n",
    )
    .unwrap();
    let out = liquidsim(&["check", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(err.contains("2 problem(s)"), "{err}");
    assert!(
        err.contains("bad.toml:6:11: fluids[0].spacing = -0.01: must be positive"),
        "{err}"
    );
    assert!(
        err.contains("bad.toml:7:12: fluids[0].friction = 3: must lie in [0, 1]"),
        "{err}"
    );
}

#[test]
fn unknown_key_and_missing_file_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("typo.toml");
    std::fs::write(
        &path,
        "[simulation]\ndomain = { min = [0, 0, 0], max = [1, 1, 1] }\ngravty = [0, -9.81, 0]\n",
    )
    .unwrap();
    let out = liquidsim(&["check", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(
        err.contains("typo.toml:3:1: simulation.gravty: unknown field `gravty`"),
        "{err}"
    );

    let out = liquidsim(&["check", dir.path().join("nope.toml").to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("cannot read scene file"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn bad_option_exits_2_and_help_exits_0() {
    let out = liquidsim(&["check", "--no-such-option", "x.toml"]);
    assert_eq!(out.status.code(), Some(2));
    for sub in ["check", "convert"] {
        let out = liquidsim(&[sub, "--help"]);
        assert_eq!(out.status.code(), Some(0));
        assert!(
            text(&out.stdout).contains("Usage: liquidsim"),
            "{}",
            text(&out.stdout)
        );
    }
    let out = liquidsim(&["--threads", "0", "check", "x.toml"]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn convert_round_trips_through_vtk_and_ply() {
    let dir = tempfile::tempdir().unwrap();
    let scene = liquidsim_scene::load_scene(&repo().join("scenes/green_blob.toml")).unwrap();
    let mut frame = liquidsim_scene::populate::initial_frame(&scene).unwrap();
    frame.frame = 3;
    frame.time = 0.1;
    let lsf = dir.path().join("a.lsf");
    liquidsim_scene::io::lsf::write(&lsf, &frame).unwrap();
    let mut prev = lsf.clone();
    for ext in ["vtk", "ply", "lsf"] {
        let next = dir.path().join(format!("b.{ext}"));
        let out = liquidsim(&["convert", prev.to_str().unwrap(), next.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
        assert!(text(&out.stdout).contains(&format!("{} particles", frame.len())));
        prev = next;
    }
    let back = liquidsim_scene::io::read_particles(&prev).unwrap();
    assert_eq!(back.positions, frame.positions);
    assert_eq!(back.velocities, frame.velocities);
    assert_eq!(back.fluid_ids, frame.fluid_ids);
}

#[test]
fn convert_rejects_unknown_extension_and_corrupt_input() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("x.lsf");
    std::fs::write(&bad, b"not a frame").unwrap();
    let out = liquidsim(&[
        "convert",
        bad.to_str().unwrap(),
        dir.path().join("y.vtk").to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("x.lsf"), "{}", text(&out.stderr));
    let out = liquidsim(&[
        "convert",
        bad.to_str().unwrap(),
        dir.path().join("y.xyz").to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("unknown output format"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn quiet_run_still_prints_summaries() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let dir = tmp.path().join("run");
    let scene = repo().join("tests/data/tiny_splash.toml");
    let out = liquidsim(&[
        "--quiet",
        "run",
        scene.to_str().expect("utf-8"),
        "-o",
        dir.to_str().expect("utf-8"),
    ]);
    let stderr = text(&out.stderr);
    let stdout = text(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    // One summary per stage (the solver's rate, the meshes, each frame's rays).
    assert!(
        stderr.contains("simulated 3 frames") && stderr.contains("simulated s per wall s"),
        "{stderr}"
    );
    assert!(stdout.contains("meshed 4 frames"), "{stdout}");
    assert_eq!(stderr.matches("Mrays/s").count(), 4, "{stderr}");
    assert!(stderr.contains("done: images in"), "{stderr}");
    for n in 0..4 {
        assert!(dir.join(format!("images/{n:06}.png")).exists());
    }
}

#[test]
fn set_overrides_are_validated_like_the_file_and_recorded_in_the_run() {
    let scene = repo().join("scenes/dam_break.toml");
    let s = scene.to_str().unwrap();
    // Each bad override is exit 2, named as `--set key=value: reason`, for every subcommand
    // that reads a scene.
    for (sub, set, reason) in [
        (
            "check",
            "render.resolution=[0,180]",
            "--set render.resolution=[0,180]: width and height must be at least 1",
        ),
        (
            "simulate",
            "render.resolution=320",
            "--set render.resolution=320: invalid type: integer `320`, expected an array",
        ),
        (
            "run",
            "simulation.durration=1",
            "--set simulation.durration=1: unknown field `durration`",
        ),
        (
            "check",
            "fluids[2].spacing=0.1",
            "--set fluids[2].spacing=0.1: fluids[2] does not exist: the file has 1 fluids",
        ),
        (
            "check",
            "simulation.duration",
            "--set simulation.duration: expected key.path=value",
        ),
    ] {
        let out = liquidsim(&[sub, s, "--set", set]);
        assert_eq!(out.status.code(), Some(2), "{sub} --set {set}");
        let err = text(&out.stderr);
        assert!(err.contains(reason), "{sub} --set {set}: {err}");
    }
    let out = liquidsim(&[
        "render",
        "--scene",
        s,
        "-o",
        "x.png",
        "--set",
        "camera.fov_y=200",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("--set camera.fov_y=200: must lie strictly between"));
    // Good overrides change what check reports; the last of two wins.
    let out = liquidsim(&[
        "check",
        s,
        "--set",
        "simulation.duration=1.0",
        "--set",
        "simulation.duration=0.5",
        "--set",
        "render.resolution=[320, 180]",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let summary = text(&out.stdout);
    assert!(
        summary.contains("15 frames at 30 fps = 0.500 s"),
        "{summary}"
    );
    assert!(summary.contains("render     320x180"), "{summary}");
    // simulate records them in the run directory's scene copy, which mesh and render read.
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let out = liquidsim(&[
        "--quiet",
        "simulate",
        s,
        "-o",
        run.to_str().unwrap(),
        "--set",
        "simulation.duration=0.07",
        "--set",
        "fluids[0].spacing=0.04",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let copy = liquidsim_scene::load_scene(&run.join("scene.toml")).unwrap();
    assert_eq!(copy.simulation.duration, 0.07);
    assert_eq!(copy.fluids[0].spacing, 0.04);
    assert!(run.join("frames/000002.lsf").exists() && !run.join("frames/000003.lsf").exists());
    // --resume with other overrides than the run was started with is refused.
    let out = liquidsim(&[
        "simulate",
        s,
        "-o",
        run.to_str().unwrap(),
        "--resume",
        "--set",
        "simulation.duration=0.1",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("with these --set overrides differs"));
}

#[test]
fn check_prints_surface_tension_and_adhesion() {
    let dir = std::env::temp_dir().join(format!("liquidsim-check-tension-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join("drop.toml");
    std::fs::write(
        &path,
        r#"
[simulation]
time_step = 0.0005
domain = { min = [0, 0, 0], max = [0.02, 0.02, 0.02] }

[[fluids]]
name = "water"
spacing = 0.001
surface_tension = 0.0728
adhesion = 0.5

[[bodies]]
fluid = "water"
shape = { kind = "sphere", center = [0.01, 0.005, 0.01], radius = 0.004 }
"#,
    )
    .expect("scene written");
    let out = liquidsim(&["check", path.to_str().expect("utf-8 path")]);
    let stdout = text(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(
        stdout.contains("surface tension 0.0728 N/m, adhesion 0.5"),
        "{stdout}"
    );
    // Without them the line is absent.
    assert!(!checked("dam_break.toml").contains("surface tension"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn check_prints_each_moving_solids_keyframes_or_spin() {
    let dir = tempfile::tempdir().unwrap();
    let base = std::fs::read_to_string(repo().join("scenes/dam_break.toml")).unwrap();
    let scene = format!(
        "{base}\n[[solids]]\nshape = {{ kind = \"box\", min = [0.5, 0.0, 0.05], max = [0.55, 0.3, 0.15] }}\n\
         boundary_particles = false\n\
         motion = [{{ t = 0.0 }}, {{ t = 1.0, translate = [-0.2, 0, 0], rotate = {{ axis = [0, 1, 0], degrees = 45 }} }}]\n\
         [[solids]]\nshape = {{ kind = \"capsule\", a = [0.7, 0.1, 0.0], b = [0.7, 0.1, 0.2], radius = 0.03 }}\n\
         boundary_particles = false\nspin = {{ axis = [0, 0, 1], center = [0.7, 0.1, 0.1], degrees_per_second = 180 }}\n"
    );
    let path = dir.path().join("moving.toml");
    std::fs::write(&path, scene).unwrap();
    let out = liquidsim(&["check", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    assert!(
        stdout.contains(
            "motion 2 keyframes (linear / slerp, held outside), pivot [0.525, 0.15, 0.1]: t 0 s: \
             move [0, 0, 0]; t 1 s: move [-0.2, 0, 0], 45° about [0, 1, 0]"
        ),
        "{stdout}"
    );
    assert!(
        stdout.contains("motion spin 180 °/s about axis [0, 0, 1] through [0.7, 0.1, 0.1]"),
        "{stdout}"
    );
    // The still solids print no motion line.
    assert_eq!(stdout.matches("motion ").count(), 2, "{stdout}");
}
