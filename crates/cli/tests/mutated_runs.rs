//! Every stage over mutated bundled scenes (numbers scaled by powers of ten, negated, zeroed,
//! made huge, tiny, NaN or a string), each stage run as the built binary under an address-space
//! limit: `check` answers within a second with exit 0 or 2; `simulate` never aborts (exit 0, 1
//! or 2, never a signal); and a short `run` of every mutant `check` accepts ends with exit 0, or
//! with exit 1 naming the physical cause. A fixed seed and a shortened run (one frame of 1 ms,
//! a 16×9 image at one sample, few photons) keep the cost to about a minute.

use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};

#[path = "../../scene/tests/common/mutate.rs"]
#[allow(dead_code)]
mod mutate;
use mutate::{Mutation, SEEDS, apply, numeric_mutation};

/// The address-space limit every stage runs under, in KiB (`ulimit -v`).
const MEMORY_CAP_KIB: u64 = 1536 << 10;
/// Overrides that shorten a run: one output frame of 1 ms, a tiny image, few photons.
const SHORT: [&str; 8] = [
    "simulation.frames=1",
    "simulation.fps=1000",
    "render.resolution=[16, 9]",
    "render.supersamples=1",
    "render.photons=2000",
    "render.global_photons=2000",
    "render.gather_rays=4",
    "render.tile_size=16",
];
/// Work (fluid particles × solver steps) above which an accepted mutant is not run here.
const MAX_WORK: f64 = 3e6;
/// Longest any stage may take before it counts as hung.
const HUNG: Duration = Duration::from_secs(60);

/// Runs the binary under the memory cap; `None` when it did not end within `limit`.
fn capped(args: &[&str], limit: Duration) -> (Output, Duration) {
    let start = Instant::now();
    let mut child = Command::new("sh")
        .arg("-c")
        .arg(format!("ulimit -v {MEMORY_CAP_KIB} && exec \"$0\" \"$@\""))
        .arg(env!("CARGO_BIN_EXE_liquidsim"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("sh runs");
    loop {
        if child.try_wait().expect("wait").is_some() {
            break;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            break;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    let out = child.wait_with_output().expect("output");
    (out, start.elapsed())
}

fn text(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// What became of the mutants.
#[derive(Debug, Default)]
struct Tally {
    tried: usize,
    refused: usize,
    accepted: usize,
    /// Accepted, but refused once shortened (e.g. a time step longer than the 1 ms frame).
    refused_short: usize,
    /// Accepted and shortened, but more work than this test's budget.
    too_large: usize,
    ran: usize,
    /// Runs that stopped with exit 1 and a physical cause.
    failed_physically: usize,
}

fn one_mutant(seed: usize, mutations: &[Mutation], tally: &mut Tally) -> Result<(), TestCaseError> {
    let mut scene_text = SEEDS[seed].to_string();
    for m in mutations {
        scene_text = apply(&scene_text, m);
    }
    tally.tried += 1;
    let dir = tempfile::tempdir().expect("tempdir");
    let scenes = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes");
    // The meshes bundled scenes' bodies and solids name stand beside them.
    for entry in std::fs::read_dir(&scenes).expect("scenes/").flatten() {
        if entry.path().extension().is_some_and(|x| x == "obj") {
            std::fs::copy(entry.path(), dir.path().join(entry.file_name())).expect("copy");
        }
    }
    let path = dir.path().join("mutant.toml");
    std::fs::write(&path, &scene_text).expect("write");
    let p = path.to_str().expect("utf-8 path");
    let out_dir = dir.path().join("out");
    let o = out_dir.to_str().expect("utf-8 path");
    let context = || {
        let seed_lines: Vec<&str> = SEEDS[seed].lines().collect();
        let changed: Vec<&str> = scene_text
            .lines()
            .filter(|l| !seed_lines.contains(l))
            .collect();
        format!("mutations {mutations:?} of seed {seed}, lines {changed:?}")
    };

    let (check, took) = capped(&["--quiet", "check", p], HUNG);
    prop_assert!(
        took < Duration::from_secs(1),
        "check took {took:?}: {}",
        context()
    );
    let code = check.status.code();
    prop_assert!(
        code == Some(0) || code == Some(2),
        "check: {:?} {}\n{}",
        check.status,
        text(&check),
        context()
    );
    if code == Some(2) {
        tally.refused += 1;
        prop_assert!(!text(&check).is_empty(), "a refusal says why");
        return Ok(());
    }
    tally.accepted += 1;

    let mut short = vec!["--quiet", "check", p];
    for s in SHORT {
        short.extend(["--set", s]);
    }
    let (checked, _) = capped(&short, HUNG);
    if checked.status.code() != Some(0) {
        prop_assert_eq!(checked.status.code(), Some(2), "{}", text(&checked));
        tally.refused_short += 1;
        return Ok(());
    }
    let overrides: Vec<liquidsim_scene::Override> = SHORT
        .iter()
        .map(|s| liquidsim_scene::Override::parse(s).expect("well-formed"))
        .collect();
    let (scene, _) = liquidsim_scene::parse_scene_with(&scene_text, &path, &overrides)
        .map_err(|e| TestCaseError::fail(format!("check accepted, the library refuses: {e}")))?;
    let sim = &scene.simulation;
    let work = liquidsim_scene::limits::estimate(&scene).particles.max(1.0)
        * (sim.end_time() / sim.base_time_step()).max(1.0);
    if work > MAX_WORK {
        tally.too_large += 1;
        return Ok(());
    }

    let mut simulate = vec!["--quiet", "simulate", p, "-o", o];
    let mut run = vec!["--quiet", "run", p, "-o", o];
    for s in SHORT {
        simulate.extend(["--set", s]);
        run.extend(["--set", s]);
    }
    let (sim_out, took) = capped(&simulate, HUNG);
    prop_assert!(took < HUNG, "simulate hung: {}", context());
    let code = sim_out.status.code();
    prop_assert!(
        matches!(code, Some(0..=2)),
        "simulate ended by {:?}: {}\n{}",
        sim_out.status,
        text(&sim_out),
        context()
    );
    prop_assert!(
        code != Some(2),
        "check accepted what simulate refuses: {}\n{}",
        text(&sim_out),
        context()
    );
    tally.ran += 1;
    // Mesh and render the simulated frames (`run` resumes the simulation just made).
    let last = if code == Some(0) {
        let (run_out, took) = capped(&run, HUNG);
        prop_assert!(took < HUNG, "run hung: {}", context());
        run_out
    } else {
        sim_out
    };
    match last.status.code() {
        Some(0) => {}
        Some(1) => {
            tally.failed_physically += 1;
            prop_assert!(
                text(&last).contains("likely cause: "),
                "exit 1 without a physical cause: {}\n{}",
                text(&last),
                context()
            );
        }
        other => prop_assert!(
            false,
            "run ended by {other:?} ({:?}): {}\n{}",
            last.status,
            text(&last),
            context()
        ),
    }
    Ok(())
}

#[test]
fn every_stage_of_a_mutated_scene_ends_cleanly_under_a_memory_cap() {
    let config = Config {
        cases: 128,
        failure_persistence: None,
        ..Config::default()
    };
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &[7; 32]);
    let mut runner = TestRunner::new_with_rng(config, rng);
    let tally = std::cell::RefCell::new(Tally::default());
    let strategy = (
        0..SEEDS.len(),
        prop::collection::vec(numeric_mutation(), 1..3),
    );
    let result = runner.run(&strategy, |(seed, mutations)| {
        one_mutant(seed, &mutations, &mut tally.borrow_mut())
    });
    let tally = tally.into_inner();
    eprintln!("{tally:?}");
    if let Err(e) = result {
        panic!("{e}");
    }
    // Not vacuous: some mutants are refused, some run to the end.
    assert!(tally.refused > 0 && tally.ran > 0, "{tally:?}");
}
