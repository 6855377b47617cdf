//! Scenes that `check` accepts can run: the stages' limits and the memory estimate refuse,
//! with exit 2 and the key that drives them, what would abort later; settings that the rest of
//! the scene makes ineffective are named; a corrupt checkpoint is invalid input.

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

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The bundled dam break with `from` replaced by `to`, written into `dir`.
fn dam_break_with(dir: &Path, from: &str, to: &str) -> PathBuf {
    let text = std::fs::read_to_string(repo().join("scenes/dam_break.toml")).unwrap();
    assert!(text.contains(from), "{from:?} is in the scene");
    let path = dir.join("dam_break.toml");
    std::fs::write(&path, text.replacen(from, to, 1)).unwrap();
    path
}

#[test]
fn a_scene_of_10_to_the_15_particles_is_refused_by_every_stage_before_it_allocates() {
    let tmp = tempfile::tempdir().unwrap();
    // 1 µm particles fill the 0.25 × 0.5 × 0.2 m column with 2.5·10¹⁶ of them.
    let scene = dam_break_with(tmp.path(), "spacing = 0.01", "spacing = 0.000001");
    let s = scene.to_str().unwrap();
    let out_dir = tmp.path().join("out");
    for args in [
        vec!["check", s],
        vec!["simulate", s, "-o", out_dir.to_str().unwrap()],
        vec!["run", s, "-o", out_dir.to_str().unwrap()],
    ] {
        let start = std::time::Instant::now();
        let out = liquidsim(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        let err = stderr(&out);
        // Located at the spacing that drives it, with the count and the solver's limit.
        assert!(
            err.contains("dam_break.toml:25:11: fluids[0].spacing = 0.000001: the scene asks for 2.50e16 fluid particles; the solver holds at most 4294967294"),
            "{args:?}: {err}"
        );
        assert!(
            err.contains("the mesher's grid holds at most 1048576"),
            "{err}"
        );
        assert!(start.elapsed().as_secs_f64() < 5.0, "refused at once");
    }
    assert!(!out_dir.join("frames").exists(), "nothing was simulated");
}

#[test]
fn a_scene_larger_than_the_machine_memory_names_the_estimate_and_what_to_change() {
    let tmp = tempfile::tempdir().unwrap();
    // 0.3 mm particles: 9.3·10⁸ of them, within the solver's index limit but hundreds of GB.
    let scene = dam_break_with(tmp.path(), "spacing = 0.01", "spacing = 0.0003");
    let out = liquidsim(&["check", scene.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    let err = stderr(&out);
    // The stage that peaks depends on the cores (the mesher holds a frame per thread): the
    // simulation's 9.26·10⁸ particles × 200 B, or as many per meshing thread × 500 B.
    assert!(
        err.contains("dam_break.toml:25:11: fluids[0].spacing = 0.0003: `"),
        "{err}"
    );
    for part in [
        "` would need about ",
        " GiB of memory (",
        "this machine has available; raise fluids[0].spacing or shrink bodies[0].shape",
    ] {
        assert!(err.contains(part), "{part}: {err}");
    }
    assert!(
        err.contains("`simulate` would need about ")
            && err.contains("9.26e8 fluid particles × 200 B")
            || err.contains("`mesh` would need about ")
                && err
                    .contains("e9 particles of the frames meshed at once × 500 B (cell 0.00015 m)"),
        "{err}"
    );
    // The summary of a scene that fits shows the estimate beside the memory available.
    let out = liquidsim(&[
        "check",
        repo().join("scenes/dam_break.toml").to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0));
    let summary = stdout(&out);
    assert!(
        summary.contains("memory     about simulate ") && summary.contains("available"),
        "{summary}"
    );
}

#[test]
fn check_refuses_what_the_renderer_refuses() {
    let scene = repo().join("scenes/glass_sphere.toml");
    let s = scene.to_str().unwrap();
    let loaded = liquidsim_scene::load_scene(&scene).unwrap();
    for spp in [1u32, 4096, 4097, 100_000] {
        let set = format!("render.supersamples={spp}");
        let out = liquidsim(&["check", s, "--set", &set]);
        let mut settings = loaded.render.clone();
        settings.supersamples = spp;
        let render_accepts = liquidsim_raytrace::RenderJob::from_settings(&settings)
            .tiles()
            .is_ok();
        assert_eq!(
            out.status.code() == Some(0),
            render_accepts,
            "spp {spp}: check and render disagree: {}",
            stderr(&out)
        );
        if !render_accepts {
            assert_eq!(out.status.code(), Some(2));
            assert!(
                stderr(&out).contains(&format!(
                    "--set {set}: the renderer takes at most 4096 samples per pixel"
                )),
                "{}",
                stderr(&out)
            );
        }
    }
}

#[test]
fn settings_made_ineffective_by_the_rest_of_the_scene_are_named() {
    let scene = repo().join("scenes/dam_break.toml");
    let s = scene.to_str().unwrap();
    let out = liquidsim(&[
        "check",
        s,
        "--set",
        "fluids[0].near_stiffness=5",
        "--set",
        "fluids[0].spring_stiffness=300",
        "--set",
        "fluids[0].stiffness=100",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let summary = stdout(&out);
    for w in [
        "warning    fluids[0].near_stiffness = 5: has no effect under pressure = \"water\"",
        "warning    fluids[0].spring_stiffness = 300: has no effect while simulation.springs is off",
        "warning    fluids[0].speed_of_sound = 33: has no effect: stiffness = 100 is given and wins",
    ] {
        assert!(summary.contains(w), "{w}\n{summary}");
    }
    // The bundled dam break itself sets nothing in vain.
    let plain = stdout(&liquidsim(&["check", s]));
    assert!(!plain.contains("warning"), "{plain}");
    // simulate warns too, before it runs.
    let tmp = tempfile::tempdir().unwrap();
    let out = liquidsim(&[
        "simulate",
        s,
        "-o",
        tmp.path().join("run").to_str().unwrap(),
        "--set",
        "simulation.duration=0.034",
        "--set",
        "fluids[0].spacing=0.04",
        "--set",
        "fluids[0].near_stiffness=5",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("warning: fluids[0].near_stiffness = 5: has no effect"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn a_corrupt_checkpoint_is_invalid_input_named_with_its_offset() {
    let tmp = tempfile::tempdir().unwrap();
    let scene = repo().join("scenes/dam_break.toml");
    let s = scene.to_str().unwrap();
    let run = tmp.path().join("run");
    let r = run.to_str().unwrap();
    let sets = [
        "--set",
        "simulation.duration=0.034",
        "--set",
        "fluids[0].spacing=0.04",
    ];
    let mut args = vec!["--quiet", "simulate", s, "-o", r];
    args.extend_from_slice(&sets);
    assert_eq!(liquidsim(&args).status.code(), Some(0));
    let state = run.join("state/000001.state");
    let good = std::fs::read(&state).unwrap();
    args.push("--resume");
    for (damage, offset) in [
        (
            {
                let mut b = good.clone();
                b[40] ^= 1;
                b
            },
            good.len() - 4,
        ),
        (
            {
                let mut b = good.clone();
                b[3] = b'X';
                b
            },
            3,
        ),
        (good[..good.len() / 2].to_vec(), good.len() / 2 - 4),
    ] {
        std::fs::write(&state, &damage).unwrap();
        let out = liquidsim(&args);
        assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
        let err = stderr(&out);
        assert!(
            err.contains("000001.state") && err.contains(&format!("(at byte {offset})")),
            "{err}"
        );
    }
    // Intact again, it resumes.
    std::fs::write(&state, &good).unwrap();
    assert_eq!(liquidsim(&args).status.code(), Some(0));
}

#[test]
fn runs_that_would_never_end_are_refused() {
    let scene = repo().join("scenes/dam_break.toml");
    let s = scene.to_str().unwrap();
    for (set, reason) in [
        (
            "simulation.duration=1e30",
            "--set simulation.duration=1e30: asks for 3.00e31 frames at 30 fps; a run holds at most 999999",
        ),
        (
            "simulation.frames=4000000000",
            "--set simulation.frames=4000000000: asks for 4.00e9 frames",
        ),
        (
            "simulation.time_step=1e-12",
            "--set simulation.time_step=1e-12: the run would take 2.00e12 solver steps (at most 1e9)",
        ),
    ] {
        for sub in ["check", "simulate", "run"] {
            let out = liquidsim(&[sub, s, "-o", "/nonexistent/never", "--set", set]);
            let out = if sub == "check" {
                liquidsim(&[sub, s, "--set", set])
            } else {
                out
            };
            assert_eq!(out.status.code(), Some(2), "{sub} {set}: {}", stderr(&out));
            assert!(
                stderr(&out).contains(reason),
                "{sub} {set}: {}",
                stderr(&out)
            );
        }
    }
}

/// Runs `args` under an address-space limit of `kib` KiB (`ulimit -v`).
fn liquidsim_capped(kib: u64, args: &[&str]) -> Output {
    Command::new("sh")
        .arg("-c")
        .arg(format!("ulimit -v {kib} && exec \"$0\" \"$@\""))
        .arg(env!("CARGO_BIN_EXE_liquidsim"))
        .args(args)
        .output()
        .expect("sh runs")
}

#[test]
fn a_spacing_larger_than_the_domain_is_refused_naming_the_walls_and_the_empty_scene() {
    let tmp = tempfile::tempdir().unwrap();
    // 1 km particles in a 1 m tank: no body holds one, and the walls' lining (⌈2h/s⌉ layers of
    // the 1 m cells the domain is cut into) would be 5·10¹¹ points.
    let scene = dam_break_with(tmp.path(), "spacing = 0.01", "spacing = 1000.0");
    let s = scene.to_str().unwrap();
    let out_dir = tmp.path().join("out");
    for args in [
        vec!["check", s],
        vec!["simulate", s, "-o", out_dir.to_str().unwrap()],
    ] {
        let start = std::time::Instant::now();
        let out = liquidsim_capped(2 << 20, &args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        let err = stderr(&out);
        for part in [
            "simulation.wall_boundary_particles = true: lining the walls of the 1 × 0.7 × 0.2 m \
             domain 4000 m deep (boundary spacing 1000 m, interaction radius 2000 m) takes \
             3.65e12 lattice points; the solver lines at most 2e8",
            "dam_break.toml:25:11: fluids[0].spacing = 1000: no body holds a particle at its \
             fluid's spacing and no emitter runs before the end: the scene holds no fluid \
             particle to simulate",
        ] {
            assert!(err.contains(part), "{args:?}: {part}\n{err}");
        }
        assert!(start.elapsed().as_secs_f64() < 1.0, "refused at once");
    }
    assert!(!out_dir.join("frames").exists(), "nothing was simulated");
    // Without walls the same scene is still refused: it holds no particle.
    let out = liquidsim(&[
        "check",
        s,
        "--set",
        "simulation.wall_boundary_particles=false",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("fluids[0].spacing = 1000: no body holds a particle"));
    assert!(
        !stderr(&out).contains("lining the walls"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn a_huge_nozzle_is_refused_by_check_at_once() {
    let scene = repo().join("scenes/red_fountain.toml");
    let s = scene.to_str().unwrap();
    let start = std::time::Instant::now();
    let out = liquidsim(&["check", s, "--set", "emitters[0].radius=880"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(
        stderr(&out).contains(
            "--set emitters[0].radius=880: the nozzle's exit is cut from 3.10e10 lattice points \
             of the 0.01 m spacing; a nozzle has at most 1e6: lower emitters[0].radius"
        ),
        "{}",
        stderr(&out)
    );
    assert!(start.elapsed().as_secs_f64() < 1.0, "{:?}", start.elapsed());
    // The largest nozzle within the limit still checks: 499 × 499 lattice points at 1 cm.
    let out = liquidsim(&["check", s, "--set", "emitters[0].radius=2.49"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
}

#[test]
fn an_area_light_whose_area_overflows_is_refused_by_check_not_by_render() {
    let scene = repo().join("scenes/dam_break.toml");
    let s = scene.to_str().unwrap();
    for (u, area) in [("[1e30, 0, 0]", "inf"), ("[1e-30, 0, 0]", "0")] {
        let set = format!("lights[0].u={u}");
        let out = liquidsim(&["check", s, "--set", &set]);
        assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
        assert!(
            stderr(&out).contains(&format!(
                "--set {set}: with v = [0, 0, 0.25] the light's area 4·|u × v| is {area} m² in \
                 single precision"
            )),
            "{}",
            stderr(&out)
        );
    }
    // Large but representable edges still render: the renderer takes what check accepts.
    let loaded = liquidsim_scene::parse_scene_with(
        &std::fs::read_to_string(&scene).unwrap(),
        &scene,
        &[liquidsim_scene::Override::parse("lights[0].u=[1e15, 0, 0]").unwrap()],
    )
    .unwrap()
    .0;
    let light = liquidsim_raytrace::light::LightSource::new(0, &loaded.lights[0]);
    assert!(
        matches!(light, Ok(liquidsim_raytrace::light::LightSource::Area { area, .. }) if area == 1e15),
        "{light:?}"
    );
}

#[test]
fn a_run_under_a_memory_cap_is_refused_by_its_estimate_before_it_allocates() {
    let tmp = tempfile::tempdir().unwrap();
    // 2 mm particles: 3.1·10⁶ of them, about 830 MiB to simulate: more than a 1 GiB address
    // space leaves (half the room above the threads' stacks and arenas).
    let scene = dam_break_with(tmp.path(), "spacing = 0.01", "spacing = 0.002");
    let s = scene.to_str().unwrap();
    let out_dir = tmp.path().join("out");
    for args in [
        vec!["check", s],
        vec!["simulate", s, "-o", out_dir.to_str().unwrap()],
    ] {
        let out = liquidsim_capped(1 << 20, &args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(
            stderr(&out).contains("dam_break.toml:25:11: fluids[0].spacing = 0.002: `")
                && stderr(&out).contains("this machine has available"),
            "{}",
            stderr(&out)
        );
    }
    // Without the cap, the machine's memory decides.
    if liquidsim_scene::limits::machine_memory().is_none_or(|m| m < 8 << 30) {
        return;
    }
    let out = liquidsim(&["check", s]);
    let summary = stdout(&out);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(summary.contains("3087600 particles at start"), "{summary}");
}

#[test]
fn a_body_smaller_than_a_spacing_is_named_and_a_scene_of_only_such_bodies_refused() {
    let scene = repo().join("scenes/water_surface.toml");
    let s = scene.to_str().unwrap();
    // The drop of 4 mm radius is less than one 1 cm spacing across: the pool still runs.
    let out = liquidsim(&["check", s, "--set", "bodies[1].shape.radius=0.004"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(
        stdout(&out).contains(
            "warning    bodies[1].shape = sphere: holds no particle at fluids[0].spacing = 0.01 \
             (it is less than one spacing across)"
        ),
        "{}",
        stdout(&out)
    );
    // With the pool gone too, nothing is left to simulate.
    let out = liquidsim(&[
        "check",
        s,
        "--set",
        "bodies[1].shape.radius=0.004",
        "--set",
        "bodies[0].shape.max=[-0.295, 0.1, 0.2]",
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", stdout(&out));
    assert!(
        stderr(&out).contains("no body holds a particle at its fluid's spacing"),
        "{}",
        stderr(&out)
    );
    // A scene without bodies or emitters (a still life to render) is not refused.
    let still = repo().join("scenes/glass_sphere.toml");
    let out = liquidsim(&["check", still.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
}
