//! `view --live`: the solver driven between steps (pause, single steps, changes, restart), the
//! timeline that `simulate` replays to the live run's very bytes, a killed run resumed, "Save
//! to scene" writing exactly the changed keys, and the server refusing changes that do not come
//! from its own page. The page itself is tested in Chromium by `web/test/live.test.mjs`.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

mod common;

use common::http;
use liquidsim::live::Live;
use liquidsim::rundir::RunDir;
use liquidsim::simulate::SimulateJob;
use liquidsim::timeline::Timeline;
use liquidsim::{SceneOverrides, main_with_args, read_scene};
use serde_json::Value;

/// A tank of 1 000 particles with a nozzle above it (`tests/data/live_tank.toml`), cut to 4
/// frames of 40 steps.
fn tank() -> String {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/live_tank.toml"
    ))
    .unwrap();
    let cut = text.replace("duration = 0.4", "duration = 0.08");
    assert_ne!(cut, text);
    cut
}

fn scene_in(dir: &Path) -> PathBuf {
    let p = dir.join("tank.toml");
    std::fs::write(&p, tank()).unwrap();
    p
}

fn start(scene: &Path, run: &Path, resume: bool) -> Live {
    let loaded = read_scene(scene, &SceneOverrides::default()).unwrap();
    let job = SimulateJob::new(scene, loaded, RunDir::new(run), resume, false).unwrap();
    Live::start(job, scene, true, 1_000_000).unwrap()
}

/// Waits until `ok` holds of the live run's status (at most 15 s).
fn wait(live: &Live, what: &str, ok: impl Fn(&Value) -> bool) -> Value {
    let end = Instant::now() + Duration::from_secs(15);
    loop {
        let s = live.status();
        if ok(&s) {
            return s;
        }
        assert!(Instant::now() < end, "timed out waiting for {what}: {s}");
        std::thread::sleep(Duration::from_millis(5));
    }
}

fn step_of(s: &Value) -> u64 {
    s["step"].as_u64().unwrap()
}

fn frames(run: &Path) -> Vec<Vec<u8>> {
    (0..=4)
        .map(|n| std::fs::read(run.join(format!("frames/{n:06}.lsf"))).unwrap())
        .collect()
}

/// `stats.csv` without its wall-clock columns.
fn physics_stats(run: &Path) -> Vec<String> {
    std::fs::read_to_string(run.join("stats.csv"))
        .unwrap()
        .lines()
        .map(|l| l.split(',').take(9).collect::<Vec<_>>().join(","))
        .collect()
}

fn simulate(args: &[&str]) {
    let mut all = vec!["liquidsim", "--quiet", "simulate"];
    all.extend_from_slice(args);
    assert_eq!(main_with_args(all), 0, "simulate {args:?}");
}

#[test]
fn a_live_run_replays_to_the_same_bytes_and_resumes_after_a_kill() {
    let dir = tempfile::tempdir().unwrap();
    let scene = scene_in(dir.path());
    let run = dir.path().join("run");
    let live = start(&scene, &run, false);
    // Paused: the step counter stands still.
    std::thread::sleep(Duration::from_millis(200));
    assert_eq!(step_of(&live.status()), 0);
    assert_eq!(live.status()["paused"], true);
    // One step is exactly one step.
    live.step(1);
    wait(&live, "one step", |s| step_of(s) == 1);
    std::thread::sleep(Duration::from_millis(200));
    assert_eq!(step_of(&live.status()), 1);
    live.step(25);
    wait(&live, "26 steps", |s| {
        step_of(s) == 26 && s["paused"] == true
    });
    // Three changes in frame 1 (steps 40 to 80 make frame 2): all at step 26.
    live.set("fluids[0].linear_viscosity", "30.0").unwrap();
    live.set("emitters[0].position", "[0.12, 0.15, 0.1]")
        .unwrap();
    live.set("simulation.gravity", "[0.0, -5.0, 0.0]").unwrap();
    wait(&live, "the changes", |s| {
        s["changes"] == 3 && s["pending"] == 0
    });
    let s = live.status();
    assert_eq!(
        s["emitters"][0]["position"][0].as_f64().unwrap() as f32,
        0.12
    );
    // Refused with the validator's message, and what the solver cannot take while running.
    let e = live.set("fluids[0].linear_viscosity", "-1.0").unwrap_err();
    assert!(
        format!("{e:#}").contains("fluids[0].linear_viscosity"),
        "{e:#}"
    );
    let e = live.set("fluids[0].spacing", "0.02").unwrap_err();
    assert!(
        format!("{e:#}").contains("cannot change while the solver runs"),
        "{e:#}"
    );
    live.set_paused(false);
    wait(&live, "the end", |s| s["finished"] == true);
    live.stop();
    let seen = frames(&run);
    let timeline = Timeline::read(&RunDir::new(&run)).unwrap().unwrap();
    assert_eq!(timeline.changes.len(), 3);
    assert!(timeline.changes.iter().all(|c| c.step == 26));
    assert_eq!(timeline.changes[0].old.as_deref(), Some("0.1"));
    assert_eq!(timeline.changes[2].old, None);

    // Without the changes frame 0 is the same and frame 1's statistics differ.
    let plain = dir.path().join("plain");
    simulate(&[scene.to_str().unwrap(), "-o", plain.to_str().unwrap()]);
    let plain_frames = frames(&plain);
    assert_eq!(plain_frames[0], seen[0]);
    assert_ne!(plain_frames[1], seen[1]);
    let (a, b) = (physics_stats(&run), physics_stats(&plain));
    assert_eq!(a[1], b[1], "frame 0");
    assert_ne!(a[2], b[2], "frame 1 must show the viscosity and gravity");

    // `simulate` of the run directory replays the timeline: the same bytes.
    let copy = run.join("scene.toml");
    simulate(&[copy.to_str().unwrap(), "-o", run.to_str().unwrap()]);
    assert!(frames(&run) == seen, "the replay differs from the live run");
    assert_eq!(physics_stats(&run), a);

    // Killed after frame 2: both `view --live --resume` and `simulate --resume` continue it.
    for how in ["live", "simulate"] {
        for f in [3, 4] {
            std::fs::remove_file(run.join(format!("frames/{f:06}.lsf"))).unwrap();
            let _ = std::fs::remove_file(run.join(format!("state/{f:06}.state")));
        }
        if how == "live" {
            let live = start(&copy, &run, true);
            assert_eq!(live.status()["frame"], 2);
            live.set_paused(false);
            wait(&live, "the resumed end", |s| s["finished"] == true);
        } else {
            simulate(&[
                copy.to_str().unwrap(),
                "-o",
                run.to_str().unwrap(),
                "--resume",
            ]);
        }
        assert!(
            frames(&run) == seen,
            "{how} --resume differs from the live run"
        );
    }
}

#[test]
fn a_restart_from_a_frame_drops_what_came_after_it() {
    let dir = tempfile::tempdir().unwrap();
    let scene = scene_in(dir.path());
    let run = dir.path().join("run");
    let live = start(&scene, &run, false);
    live.step(50);
    wait(&live, "50 steps", |s| {
        step_of(s) == 50 && s["paused"] == true
    });
    live.set("fluids[0].quadratic_viscosity", "5.0").unwrap();
    live.set_paused(false);
    wait(&live, "the end", |s| s["finished"] == true);
    // Back to frame 1 (step 40): the change at step 50 and frames 2 to 4 are gone.
    live.restart(1).unwrap();
    let s = wait(&live, "the restart", |s| s["frame"] == 1);
    assert_eq!(step_of(&s), 40);
    assert_eq!(s["changes"], 0);
    assert!(!run.join("frames/000002.lsf").exists());
    assert_eq!(physics_stats(&run).len(), 3);
    live.set_paused(false);
    wait(&live, "the end again", |s| s["finished"] == true);
    live.stop();
    let plain = dir.path().join("plain");
    simulate(&[scene.to_str().unwrap(), "-o", plain.to_str().unwrap()]);
    assert!(
        frames(&run) == frames(&plain),
        "the restarted run is not the plain one"
    );
}

#[test]
fn save_writes_exactly_the_changed_keys_into_the_scene_file() {
    let dir = tempfile::tempdir().unwrap();
    let scene = scene_in(dir.path());
    let run = dir.path().join("run");
    let live = start(&scene, &run, false);
    live.set("fluids[0].linear_viscosity", "2.5").unwrap();
    live.set("simulation.gravity", "[0.0, -5.0, 0.0]").unwrap();
    live.set("emitters[0].position", "[0.12, 0.15, 0.1]")
        .unwrap();
    live.insert_ball(0, [0.1, 0.15, 0.1], 0.02).unwrap();
    // A value set back to the file's own is not written.
    live.set("emitters[0].speed", "3.0").unwrap();
    live.set("emitters[0].speed", "2.0").unwrap();
    live.step(1);
    wait(&live, "the changes", |s| {
        s["changes"] == 6 && step_of(s) == 1
    });
    let keys = live.save().unwrap();
    live.stop();
    assert_eq!(
        keys,
        [
            "fluids[0].linear_viscosity",
            "simulation.gravity",
            "emitters[0].position",
            "bodies[1]"
        ]
    );
    let saved = std::fs::read_to_string(&scene).unwrap();
    let original = tank();
    let old: Vec<&str> = original.lines().collect();
    let new: Vec<&str> = saved.lines().collect();
    let gone: Vec<&str> = old.iter().filter(|l| !new.contains(l)).copied().collect();
    let added: Vec<&str> = new.iter().filter(|l| !old.contains(l)).copied().collect();
    assert_eq!(
        gone,
        [
            "linear_viscosity = 0.1  # thin",
            "position = [0.15, 0.15, 0.1]"
        ]
    );
    let written = [
        "gravity = [0.0, -5.0, 0.0]",
        "linear_viscosity = 2.5  # thin",
        "position = [0.12, 0.15, 0.1]",
    ];
    for l in written {
        assert!(added.contains(&l), "{l} not written: {added:?}");
    }
    // The rest of what was added is the new body's table.
    assert_eq!(saved.matches("[[bodies]]").count(), 2, "{saved}");
    let body: Vec<&str> = added
        .iter()
        .filter(|l| !written.contains(l))
        .copied()
        .collect();
    assert!(
        body.iter()
            .all(|l| l.starts_with("shape") || l.starts_with("insert_at")),
        "{body:?}"
    );
    assert!(body.iter().any(|l| l.contains("radius = 0.02")), "{body:?}");
    // Everything else in its place: the old lines, in their order, are a subsequence.
    let mut it = new.iter();
    assert!(
        old.iter()
            .filter(|l| !gone.contains(l))
            .all(|l| it.any(|n| n == l))
    );
    let s = liquidsim_scene::parse_scene(&saved, &scene).unwrap();
    assert_eq!(s.fluids[0].linear_viscosity, 2.5);
    assert_eq!(s.bodies.len(), 2);
    assert!(s.bodies[1].insert_at > 0.0);
}

struct Served(Child);

impl Drop for Served {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

#[test]
fn the_live_server_takes_changes_only_from_its_own_page() {
    let dir = tempfile::tempdir().unwrap();
    let scene = scene_in(dir.path());
    let run = dir.path().join("run");
    let mut child = Command::new(env!("CARGO_BIN_EXE_liquidsim"))
        .args(["view", "--live", "--paused", "--port", "0", "-o"])
        .arg(&run)
        .arg(&scene)
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let mut line = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut line)
        .unwrap();
    let _served = Served(child);
    let port: u16 = line
        .rsplit_once(':')
        .and_then(|(_, p)| p.split('/').next())
        .and_then(|p| p.parse().ok())
        .unwrap_or_else(|| panic!("no URL in {line:?}"));
    let host = format!("127.0.0.1:{port}");
    let (status, page) = http(port, &format!("GET / HTTP/1.1\r\nHost: {host}"), "");
    assert_eq!(status, 200);
    let token = page
        .split("name=\"liquidsim-token\" content=\"")
        .nth(1)
        .and_then(|t| t.split('"').next())
        .unwrap()
        .to_string();
    assert_eq!(token.len(), 32);
    let post = |origin: &str, token: &str, host: &str| {
        http(
            port,
            &format!(
                "POST /api/live/step HTTP/1.1\r\nHost: {host}\r\nOrigin: {origin}\r\n\
                 X-LiquidSim-Token: {token}\r\nContent-Type: application/json"
            ),
            "{\"steps\": 1}",
        )
        .0
    };
    let own = format!("http://{host}");
    // Another site's page, a missing or wrong token, a rebound host name: refused.
    assert_eq!(post("http://evil.example", &token, &host), 403);
    assert_eq!(post(&own, "", &host), 403);
    assert_eq!(post(&own, &"0".repeat(32), &host), 403);
    assert_eq!(
        post("http://evil.example:80", &token, "evil.example:80"),
        403
    );
    let (status, _) = http(
        port,
        "GET /api/live/status HTTP/1.1\r\nHost: evil.example",
        "",
    );
    assert_eq!(status, 403);
    // The page itself: the step is taken.
    assert_eq!(post(&own, &token, &host), 200);
    let end = Instant::now() + Duration::from_secs(10);
    loop {
        let (_, text) = http(
            port,
            &format!("GET /api/live/status HTTP/1.1\r\nHost: {host}"),
            "",
        );
        if text.contains("\"step\":1,") {
            break;
        }
        assert!(Instant::now() < end, "the step was not taken: {text}");
        std::thread::sleep(Duration::from_millis(20));
    }
    // Nothing outside the run directory is served.
    let (status, _) = http(
        port,
        &format!("GET /run/..%2Ftank.toml HTTP/1.1\r\nHost: {host}"),
        "",
    );
    assert_eq!(status, 404);
}
