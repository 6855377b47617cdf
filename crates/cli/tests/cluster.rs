//! `liquidsim cluster submit` without a cluster: `--dry-run` prints batch scripts that bash
//! accepts, with the options given, and submits and writes nothing; a machine without SLURM's
//! commands, a bad option or a directory holding another run is invalid input. The real-SLURM
//! test is `deploy/slurm/test-cluster.sh`.

use std::path::Path;
use std::process::{Command, Output};

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

fn liquidsim(args: &[&str], path: Option<&Path>) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_liquidsim"));
    c.args(args);
    if let Some(p) = path {
        c.env("PATH", p);
    }
    c.output().unwrap()
}

#[test]
fn dry_run_prints_valid_scripts_with_the_options_and_submits_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("shot");
    let scene = root().join("scenes/green_blob.toml");
    let out = liquidsim(
        &[
            "cluster",
            "submit",
            scene.to_str().unwrap(),
            "-o",
            run.to_str().unwrap(),
            "--tasks",
            "3",
            "--partition",
            "gpu",
            "--time-limit",
            "1:00:00",
            "--sbatch-arg=--account=fluids",
            "--tiles-per-frame",
            "2",
            "--set",
            "render.supersamples=4",
            "--dry-run",
        ],
        None,
    );
    assert!(out.status.success(), "{out:?}");
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    let r = run.display().to_string();
    for want in [
        "#SBATCH --array=1-3".to_string(),
        "#SBATCH --partition=gpu".into(),
        "#SBATCH --time=1:00:00".into(),
        "#SBATCH --account=fluids".into(),
        "#SBATCH --requeue".into(),
        format!("#SBATCH --output={r}/slurm/render-%A_%a.out"),
        format!("#SBATCH --output={r}/slurm/simulate-%j.out"),
        format!(
            "simulate {} -o {r} --set render.supersamples=4",
            scene.display()
        ),
        format!("cluster work {r} --tiles-per-frame 2"),
        "--dependency=after:<simulate job>".into(),
    ] {
        assert!(text.contains(&want), "missing {want:?} in\n{text}");
    }
    // Each script is valid bash.
    let scripts: Vec<&str> = text.split("\n# ").collect();
    let mut checked = 0;
    for s in scripts {
        if let Some(body) = s.split_once('\n').map(|(_, b)| b)
            && body.starts_with("#!/bin/bash")
        {
            let f = dir.path().join(format!("s{checked}.sh"));
            std::fs::write(&f, body).unwrap();
            let ok = Command::new("bash").arg("-n").arg(&f).status().unwrap();
            assert!(ok.success(), "bash -n rejects\n{body}");
            checked += 1;
        }
    }
    assert_eq!(checked, 2, "the simulate and render scripts");
    assert!(!run.exists(), "a dry run writes nothing");
}

#[test]
fn missing_slurm_bad_options_and_other_runs_are_invalid_input() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("shot");
    let scene = root().join("scenes/green_blob.toml");
    let (s, r) = (scene.to_str().unwrap(), run.to_str().unwrap());
    let empty = dir.path().join("empty-path");
    std::fs::create_dir_all(&empty).unwrap();
    let out = liquidsim(&["cluster", "submit", s, "-o", r], Some(&empty));
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("sbatch not found"));
    for bad in [["--tasks", "0"], ["--tiles-per-frame", "0"]] {
        let out = liquidsim(&["cluster", "submit", s, "-o", r, bad[0], bad[1]], None);
        assert_eq!(out.status.code(), Some(2), "{bad:?}");
    }
    let out = liquidsim(&["cluster", "submit", "/nonexistent.toml", "-o", r], None);
    assert_eq!(out.status.code(), Some(2));
    // An override is checked as the file's own values are, before anything is written.
    let out = liquidsim(
        &[
            "cluster",
            "submit",
            s,
            "-o",
            r,
            "--set",
            "render.supersamples=0",
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("render.supersamples"));
    assert!(!run.exists());
    // A directory with another scene's run is refused before anything is submitted.
    std::fs::create_dir_all(run.join("frames")).unwrap();
    std::fs::write(run.join("scene.toml"), "name = \"other\"\n").unwrap();
    let out = liquidsim(&["cluster", "submit", s, "-o", r, "--dry-run"], None);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("already holds a run"));
    // The help says where the run directory must live (the words, however clap wraps them).
    for cmd in [&["cluster", "--help"][..], &["cluster", "submit", "--help"]] {
        let help = liquidsim(cmd, None);
        let words: Vec<String> = String::from_utf8_lossy(&help.stdout)
            .split_whitespace()
            .map(String::from)
            .collect();
        assert!(
            words
                .join(" ")
                .contains("on a filesystem every node mounts"),
            "{cmd:?}"
        );
    }
    let work = liquidsim(&["cluster", "work", r, "--stale-after", "0"], None);
    assert_eq!(work.status.code(), Some(2));
}
