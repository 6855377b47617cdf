//! `liquidsim cluster work`, the array task's body, under no scheduler: real processes working
//! one run directory at once render every frame exactly once, the same bytes as `liquidsim run`;
//! a worker killed in the middle of a frame leaves a claim the next worker takes over, resuming
//! from the tile checkpoints; a claim whose holder lives but shows no sign of life is taken over
//! after the stale timeout.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

fn liquidsim() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_liquidsim"));
    c.arg("--quiet");
    c
}

/// The bundled green blob, shortened to `duration` seconds (24 frames a second) and rendered at
/// `size` with `spp` samples.
fn blob_scene(dir: &Path, duration: &str, size: &str, spp: u32) -> PathBuf {
    let text = std::fs::read_to_string(root().join("scenes/green_blob.toml")).unwrap();
    let text = text
        .replace("duration = 1.5", &format!("duration = {duration}"))
        .replace("resolution = [320, 240]", &format!("resolution = [{size}]"))
        .replace("supersamples = 9", &format!("supersamples = {spp}"));
    let path = dir.join("blob.toml");
    std::fs::write(&path, text).unwrap();
    path
}

fn simulate(scene: &Path, run: &Path) {
    let ok = liquidsim()
        .arg("simulate")
        .arg(scene)
        .arg("-o")
        .arg(run)
        .status()
        .unwrap();
    assert!(ok.success());
}

fn reference(scene: &Path, dir: &Path) -> PathBuf {
    let out = dir.join("reference");
    let ok = liquidsim()
        .arg("run")
        .arg(scene)
        .arg("-o")
        .arg(&out)
        .status()
        .unwrap();
    assert!(ok.success());
    out
}

fn images(run: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(run.join("images"))
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            let name = e.file_name().to_string_lossy().into_owned();
            (name, std::fs::read(e.path()).unwrap())
        })
        .collect()
}

fn worker(run: &Path, extra: &[&str]) -> Child {
    liquidsim()
        .args(["--threads", "1", "cluster", "work"])
        .arg(run)
        .args(extra)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

fn finish(c: Child) -> (String, String) {
    let out = c.wait_with_output().unwrap();
    let (o, e) = (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    );
    assert!(out.status.success(), "worker failed:\n{o}\n{e}");
    (o, e)
}

/// Polls `what` every 20 ms for up to a minute.
fn poll(what: impl Fn() -> bool) -> bool {
    let start = Instant::now();
    while start.elapsed() < Duration::from_secs(60) {
        if what() {
            return true;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    false
}

#[test]
fn concurrent_workers_render_every_frame_once_and_as_a_local_run() {
    let dir = tempfile::tempdir().unwrap();
    let scene = blob_scene(dir.path(), "0.25", "64, 48", 4);
    let want = images(&reference(&scene, dir.path()));
    assert_eq!(want.len(), 7, "frames 0..=6");
    for shares in ["1", "3"] {
        let run = dir.path().join(format!("run-{shares}"));
        simulate(&scene, &run);
        let workers: Vec<Child> = (0..3)
            .map(|_| worker(&run, &["--tiles-per-frame", shares]))
            .collect();
        let outs: Vec<(String, String)> = workers.into_iter().map(finish).collect();
        // Every unit (frame, or tile share of a frame) is rendered by exactly one worker.
        let mut by_unit: BTreeMap<String, usize> = BTreeMap::new();
        for (o, _) in &outs {
            for line in o.lines().filter(|l| l.contains(": rendered by job")) {
                let unit = line.split(':').next().unwrap().to_string();
                *by_unit.entry(unit).or_default() += 1;
            }
        }
        let units = 7 * shares.parse::<usize>().unwrap();
        assert_eq!(by_unit.len(), units, "{by_unit:?}");
        // Each frame is meshed once, however many workers share its tiles.
        let meshings: usize = outs
            .iter()
            .map(|(o, e)| {
                (o.lines().chain(e.lines()))
                    .filter(|l| l.starts_with("meshed 1 frames"))
                    .count()
            })
            .sum();
        assert_eq!(meshings, 7, "tiles per frame {shares}");
        assert!(by_unit.values().all(|&n| n == 1), "{by_unit:?}");
        assert_eq!(images(&run), want, "tiles per frame {shares}");
        // The claims say who did what.
        // Split frames have one more unit each, their image.
        let images_units = if shares == "1" { 0 } else { 7 };
        let claims = std::fs::read_dir(run.join("claims")).unwrap().count();
        assert_eq!(
            claims,
            2 * (units + images_units),
            "one claim and one done marker per unit"
        );
    }
}

#[test]
fn a_killed_worker_s_frame_is_taken_over_and_resumed_from_its_tiles() {
    let dir = tempfile::tempdir().unwrap();
    // Two frames heavy enough (one thread) to kill a worker in the middle of the first.
    let scene = blob_scene(dir.path(), "0.04", "320, 240", 9);
    let want = images(&reference(&scene, dir.path()));
    let run = dir.path().join("run");
    simulate(&scene, &run);
    let mut first = worker(&run, &[]);
    let tiles = run.join("tiles/000000");
    assert!(poll(
        || std::fs::read_dir(&tiles).is_ok_and(|d| d.count() >= 3)
    ));
    first.kill().unwrap();
    first.wait().unwrap();
    assert!(!run.join("images/000000.png").exists(), "killed mid-frame");
    let done_before = std::fs::read_dir(&tiles)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .is_ok_and(|e| e.file_name().to_string_lossy().starts_with("tile_"))
        })
        .count();
    let (out, err) = finish(worker(&run, &[]));
    let pid = first.id();
    assert!(
        out.contains(&format!("000000: taken over from job local-{pid}")),
        "{out}"
    );
    assert!(out.contains("is gone"), "{out}");
    assert!(
        err.contains(&format!("{done_before} tiles resumed")),
        "{err}"
    );
    assert_eq!(images(&run), want);
    // The takeover is the claim's second generation.
    assert!(run.join("claims/000000.claim.2").exists());
}

#[test]
fn a_silent_live_claim_is_taken_over_after_the_stale_timeout() {
    let dir = tempfile::tempdir().unwrap();
    let scene = blob_scene(dir.path(), "0.04", "32, 24", 1);
    let run = dir.path().join("run");
    simulate(&scene, &run);
    // A live process holds frame 0 but its heartbeat stopped 100 s ago.
    let mut holder = Command::new("sleep").arg("60").spawn().unwrap();
    let claims = run.join("claims");
    std::fs::create_dir_all(&claims).unwrap();
    let claim = claims.join("000000.claim.1");
    std::fs::write(
        &claim,
        format!(
            "host={}\njob=local-{}\npid={}\ntime=0\n",
            liquidsim::farm::host_name(),
            holder.id(),
            holder.id()
        ),
    )
    .unwrap();
    let past = std::time::SystemTime::now() - Duration::from_secs(100);
    std::fs::File::options()
        .write(true)
        .open(&claim)
        .unwrap()
        .set_modified(past)
        .unwrap();
    // Within the timeout the worker renders frame 1 and waits for frame 0; past it, a worker
    // takes frame 0 over.
    let mut patient = worker(&run, &["--stale-after", "300"]);
    assert!(poll(|| run.join("images/000001.png").exists()));
    assert!(
        patient.try_wait().unwrap().is_none(),
        "it waits for frame 0"
    );
    assert!(!run.join("images/000000.png").exists());
    patient.kill().unwrap();
    patient.wait().unwrap();
    let (out, _) = finish(worker(&run, &["--stale-after", "50"]));
    assert!(out.contains("000000: taken over from job local-"), "{out}");
    assert!(out.contains("(stale after 50 s)"), "{out}");
    assert!(run.join("images/000000.png").exists());
    holder.kill().unwrap();
    holder.wait().unwrap();
}

#[test]
fn a_frame_whose_shares_are_done_but_image_missing_gets_its_image() {
    let dir = tempfile::tempdir().unwrap();
    let scene = blob_scene(dir.path(), "0.04", "64, 48", 4);
    let want = images(&reference(&scene, dir.path()));
    // Both shares of frame 0 done, every tile checkpointed, no image: the last share died
    // between its tiles and the image. Share 2's tiles come from a second run of the scene.
    let (run, other) = (dir.path().join("run"), dir.path().join("other"));
    for (r, share) in [(&run, "1/2"), (&other, "2/2")] {
        simulate(&scene, r);
        for stage in [
            &["mesh", "--frame", "0"][..],
            &["render", "--frame", "0", "--tiles", share],
        ] {
            let ok = liquidsim()
                .arg(stage[0])
                .arg(r)
                .args(&stage[1..])
                .status()
                .unwrap();
            assert!(ok.success());
        }
    }
    for t in std::fs::read_dir(other.join("tiles/000000")).unwrap() {
        let t = t.unwrap();
        std::fs::copy(t.path(), run.join("tiles/000000").join(t.file_name())).unwrap();
    }
    std::fs::create_dir_all(run.join("claims")).unwrap();
    for k in 1..=2 {
        std::fs::write(run.join(format!("claims/000000.tiles-{k}-of-2.done")), "").unwrap();
    }
    assert!(!run.join("images/000000.png").exists());
    let (out, _) = finish(worker(&run, &["--tiles-per-frame", "2"]));
    assert!(out.contains("000000.image: image ensured"), "{out}");
    assert!(
        !out.contains("000000.tiles-"),
        "the done shares are not rendered again: {out}"
    );
    assert_eq!(images(&run), want);
}
