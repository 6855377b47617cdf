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
    // simulation's 9.26·10⁸ particles × 256 B, or as many per meshing thread × 500 B.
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
        err.contains("`simulate` would need about 2")
            && err.contains("9.26e8 fluid particles × 256 B")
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
