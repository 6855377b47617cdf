//! Frames farmed out to worker processes that share a run directory (the tasks of a cluster
//! array job, or any processes on one machine): each unit of work — a frame, or one tile share
//! of a frame and then the frame's image ([`Part`]) — is claimed before it is meshed and
//! rendered, so none is rendered twice and none is lost when a worker dies.
//!
//! A claim is a file `claims/<unit>.claim.<G>` created with an exclusive create (`O_EXCL`,
//! atomic on local filesystems and on NFS v3 and later) that records the claimant's host, job
//! id, process id and the time. Its owner touches it while it works (a heartbeat), and writes
//! `claims/<unit>.done` when the unit's output is in place. A claim is dead when its job is
//! gone (the scheduler says so), when it is the claimant's own job (a requeued task meeting its
//! earlier run), or when its heartbeat is older than the stale timeout; a dead claim of
//! generation `G` is taken over by creating generation `G + 1`, which only one worker can do.
//! Nothing the scheduler knows is needed here beyond the [`Scheduler`] interface, so the same
//! worker runs under SLURM (`cluster`) or under no scheduler at all.

use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::thread::JoinHandle;
use std::time::{Duration, SystemTime, UNIX_EPOCH};

use anyhow::{Context, anyhow};

use crate::mesh::{self, MeshOverrides};
use crate::progress::{self, Display};
use crate::render;
use crate::rundir::{FrameSelection, RunDir};
use crate::{CliError, Globals};

/// Who a worker is: recorded in its claims.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Identity {
    /// Short host name.
    pub host: String,
    /// The scheduler's job id (`1234_5` for task 5 of array job 1234), or `local-<pid>`.
    pub job: String,
    /// Process id on `host`.
    pub pid: u32,
}

impl Identity {
    /// This process under no scheduler: job `local-<pid>`.
    pub fn local() -> Identity {
        let pid = std::process::id();
        Identity {
            host: host_name(),
            job: format!("local-{pid}"),
            pid,
        }
    }
}

/// The short host name (`hostname -s`), from the kernel.
pub fn host_name() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .map(|h| h.trim().split('.').next().unwrap_or("").to_string())
        .ok()
        .filter(|h| !h.is_empty())
        .unwrap_or_else(|| "localhost".into())
}

/// Where the simulation that writes the frames stands.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Simulation {
    /// Still writing frames: wait for the next one.
    Running,
    /// Finished successfully: every frame is written.
    Finished,
    /// Failed or gone; the text says why and where to look.
    Failed(String),
}

/// What a worker needs from the scheduler it runs under.
pub trait Scheduler {
    /// This worker's identity.
    fn me(&self) -> Identity;
    /// Whether the job `job` still runs or waits to run; `None` when this scheduler cannot tell
    /// (then only the stale timeout decides).
    fn job_alive(&self, job: &str, host: &str, pid: u32) -> Option<bool>;
    /// The state of the simulation, asked when a frame is not there yet.
    fn simulation(&self, run: &RunDir) -> Simulation;
}

/// No scheduler: processes on this machine, a frame missing is an error.
#[derive(Debug, Clone, Copy, Default)]
pub struct Local;

impl Scheduler for Local {
    fn me(&self) -> Identity {
        Identity::local()
    }
    fn job_alive(&self, job: &str, host: &str, pid: u32) -> Option<bool> {
        (job.starts_with("local-") && host == host_name())
            .then(|| Path::new(&format!("/proc/{pid}")).exists())
    }
    fn simulation(&self, run: &RunDir) -> Simulation {
        Simulation::Failed(format!(
            "no simulation is running for {} (run `liquidsim simulate` first)",
            run.root().display()
        ))
    }
}

/// A claim as read back from its file.
#[derive(Debug, Clone, PartialEq)]
pub struct Claim {
    /// The claim file.
    pub path: PathBuf,
    /// Its generation (1 for the first claim, one more for each takeover).
    pub generation: u32,
    /// Host of the claimant (empty if the file was never completely written).
    pub host: String,
    /// Job id of the claimant.
    pub job: String,
    /// Process id of the claimant.
    pub pid: u32,
    /// Seconds since the last heartbeat (the file's modification time).
    pub age: f64,
}

impl Claim {
    fn read(path: PathBuf, generation: u32) -> Option<Claim> {
        let meta = std::fs::metadata(&path).ok()?;
        let age = meta
            .modified()
            .ok()
            .and_then(|m| SystemTime::now().duration_since(m).ok())
            .map_or(0.0, |d| d.as_secs_f64());
        let text = std::fs::read_to_string(&path).unwrap_or_default();
        let field = |k: &str| {
            text.lines()
                .find_map(|l| l.strip_prefix(k)?.strip_prefix('='))
                .unwrap_or("")
                .to_string()
        };
        Some(Claim {
            generation,
            host: field("host"),
            job: field("job"),
            pid: field("pid").parse().unwrap_or(0),
            age,
            path,
        })
    }

    /// Why this claim is dead, or `None` while it is alive.
    pub fn dead_because(
        &self,
        me: &Identity,
        scheduler: &dyn Scheduler,
        stale: Duration,
    ) -> Option<String> {
        if !self.job.is_empty() && self.job == me.job && self.pid != me.pid {
            return Some(format!(
                "it is an earlier run of this job (pid {} on {})",
                self.pid, self.host
            ));
        }
        if !self.job.is_empty()
            && scheduler.job_alive(&self.job, &self.host, self.pid) == Some(false)
        {
            return Some(format!("job {} on {} is gone", self.job, self.host));
        }
        (self.age > stale.as_secs_f64()).then(|| {
            format!(
                "its heartbeat is {:.0} s old (stale after {:.0} s)",
                self.age,
                stale.as_secs_f64()
            )
        })
    }
}

/// The claims directory of a run.
pub fn claims_dir(run: &RunDir) -> PathBuf {
    run.root().join("claims")
}

/// A unit of work on one frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// The whole frame: mesh and render it.
    Whole,
    /// Share `k` of `m` of its tiles (mesh it if no share has).
    Share(u32, u32),
    /// Its image, once every share is done. The last share normally writes it; this unit makes
    /// sure of it (a filesystem whose directory cache hid a tile from that share, a share killed
    /// between its last tile and the image) by rendering the frame whole, which loads every
    /// checkpointed tile and renders only what is missing.
    Image(u32),
}

/// The unit name of part `part` of frame `n`: `000042`, `000042.tiles-3-of-4`, `000042.image`.
pub fn unit_name(n: u64, part: Part) -> String {
    match part {
        Part::Whole => format!("{n:06}"),
        Part::Share(k, m) => format!("{n:06}.tiles-{k}-of-{m}"),
        Part::Image(_) => format!("{n:06}.image"),
    }
}

/// The newest claim of `unit`, if any.
pub fn current_claim(dir: &Path, unit: &str) -> Option<Claim> {
    let prefix = format!("{unit}.claim.");
    let generation = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|e| e.file_name().to_str()?.strip_prefix(&prefix)?.parse().ok())
        .max()?;
    Claim::read(dir.join(format!("{prefix}{generation}")), generation)
}

/// Whether `unit` is finished.
pub fn is_done(dir: &Path, unit: &str) -> bool {
    dir.join(format!("{unit}.done")).exists()
}

/// The outcome of trying to claim a unit.
#[derive(Debug)]
pub enum Attempt {
    /// This worker holds the unit now (`took_over` says whose dead claim it replaced).
    Won(Held, Option<String>),
    /// A live worker holds it.
    Busy(Claim),
    /// It is finished.
    Done,
}

/// A claim this worker holds; its heartbeat runs until it is finished or dropped.
#[derive(Debug)]
pub struct Held {
    dir: PathBuf,
    unit: String,
    path: PathBuf,
    stop: Option<mpsc::Sender<()>>,
    heartbeat: Option<JoinHandle<()>>,
}

impl Held {
    /// The claim file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Marks the unit finished (its output is in place) and stops the heartbeat.
    pub fn finish(mut self, me: &Identity) -> Result<(), liquidsim_scene::io::IoError> {
        self.stop_heartbeat();
        let done = self.dir.join(format!("{}.done", self.unit));
        liquidsim_scene::io::atomic_write(&done, |w| w.write_all(record(me).as_bytes()))
    }

    fn stop_heartbeat(&mut self) {
        self.stop.take();
        if let Some(h) = self.heartbeat.take() {
            let _ = h.join();
        }
    }
}

impl Drop for Held {
    fn drop(&mut self) {
        self.stop_heartbeat();
    }
}

fn record(me: &Identity) -> String {
    let time = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    format!(
        "host={}\njob={}\npid={}\ntime={time}\n",
        me.host, me.job, me.pid
    )
}

/// Creates claim `path` exclusively; `Ok(false)` if it exists already.
fn create_claim(path: &Path, me: &Identity) -> std::io::Result<bool> {
    let mut f = match OpenOptions::new().write(true).create_new(true).open(path) {
        Ok(f) => f,
        Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => return Ok(false),
        Err(e) => return Err(e),
    };
    f.write_all(record(me).as_bytes())?;
    f.sync_all()?;
    Ok(true)
}

/// Tries to claim `unit`: creates the first claim, or takes over a dead one; touches the claim
/// every `stale / 5` while held.
pub fn try_claim(
    dir: &Path,
    unit: &str,
    me: &Identity,
    scheduler: &dyn Scheduler,
    stale: Duration,
) -> std::io::Result<Attempt> {
    std::fs::create_dir_all(dir)?;
    loop {
        if is_done(dir, unit) {
            return Ok(Attempt::Done);
        }
        let (generation, reason) = match current_claim(dir, unit) {
            None => (1, None),
            Some(c) => match c.dead_because(me, scheduler, stale) {
                None => return Ok(Attempt::Busy(c)),
                Some(why) => (
                    c.generation + 1,
                    Some(format!("job {} on {}: {why}", c.job, c.host)),
                ),
            },
        };
        let path = dir.join(format!("{unit}.claim.{generation}"));
        if !create_claim(&path, me)? {
            // Another worker claimed it first; look again at who holds it now.
            continue;
        }
        // It may have been finished between the look and the claim.
        if is_done(dir, unit) {
            return Ok(Attempt::Done);
        }
        let (tx, rx) = mpsc::channel::<()>();
        let beat = (stale / 5).max(Duration::from_millis(200));
        let touched = path.clone();
        let heartbeat = std::thread::spawn(move || {
            while let Err(mpsc::RecvTimeoutError::Timeout) = rx.recv_timeout(beat) {
                if let Ok(f) = File::options().write(true).open(&touched) {
                    let _ = f.set_modified(SystemTime::now());
                }
            }
        });
        return Ok(Attempt::Won(
            Held {
                dir: dir.to_path_buf(),
                unit: unit.to_string(),
                path,
                stop: Some(tx),
                heartbeat: Some(heartbeat),
            },
            reason,
        ));
    }
}

/// How a worker goes about its run directory.
#[derive(Debug, Clone)]
pub struct WorkOptions {
    /// The run directory (simulated, or being simulated).
    pub run_dir: PathBuf,
    /// Shares each frame's tiles are split into (1: whole frames).
    pub tiles_per_frame: u32,
    /// A claim whose heartbeat is older than this is taken over.
    pub stale: Duration,
    /// How often to look again for a frame not yet simulated or a unit held by another worker.
    pub poll: Duration,
}

/// Meshes and renders every unit of the run that no other worker holds, waiting for frames the
/// simulation has not written yet, until every unit is done. Returns the units this worker did.
pub fn work(
    opts: &WorkOptions,
    scheduler: &dyn Scheduler,
    globals: Globals,
) -> Result<Vec<String>, CliError> {
    let run = RunDir::new(&opts.run_dir);
    // A task may start with the simulation, before it has written the scene copy.
    while !run.scene_path().exists() {
        match scheduler.simulation(&run) {
            Simulation::Running if !progress::interrupted() => std::thread::sleep(opts.poll),
            Simulation::Running => return Err(CliError::runtime(anyhow!("interrupted"))),
            Simulation::Failed(why) => {
                return Err(CliError::runtime(anyhow!(
                    "the frames of {} will not come: {why}",
                    run.root().display()
                )));
            }
            Simulation::Finished => break,
        }
    }
    let scene = run.load_scene().map_err(CliError::invalid)?;
    let m = opts.tiles_per_frame;
    if m == 0 {
        return Err(CliError::invalid(anyhow!(
            "--tiles-per-frame must be at least 1"
        )));
    }
    let dir = claims_dir(&run);
    let me = scheduler.me();
    let display = Display::standalone(globals.quiet);
    let parts: Vec<Part> = if m > 1 {
        (1..=m)
            .map(|k| Part::Share(k, m))
            .chain([Part::Image(m)])
            .collect()
    } else {
        vec![Part::Whole]
    };
    let mut pending: Vec<(u64, Part)> = (0..=scene.simulation.frame_count() as u64)
        .flat_map(|n| parts.iter().map(move |&p| (n, p)))
        .collect();
    let mut mine = Vec::new();
    let mut reported_busy = std::collections::BTreeSet::new();
    while !pending.is_empty() {
        let mut still = Vec::new();
        let mut progressed = false;
        // Set at the first frame not simulated yet: the frames come in order.
        let mut simulating = false;
        for &(n, part) in &pending {
            let unit = unit_name(n, part);
            if simulating {
                still.push((n, part));
                continue;
            }
            if is_done(&dir, &unit) {
                progressed = true;
                continue;
            }
            if !run.frame_path(n, "lsf").exists() {
                match scheduler.simulation(&run) {
                    Simulation::Running => {
                        simulating = true;
                        still.push((n, part));
                        continue;
                    }
                    Simulation::Finished | Simulation::Failed(_)
                        if run.frame_path(n, "lsf").exists() => {}
                    Simulation::Finished => {
                        return Err(CliError::runtime(anyhow!(
                            "frame {n} is missing from {} although the simulation finished",
                            run.frames_dir().display()
                        )));
                    }
                    Simulation::Failed(why) => {
                        return Err(CliError::runtime(anyhow!("frame {n} will not come: {why}")));
                    }
                }
            }
            if let Part::Image(m) = part
                && !(1..=m).all(|k| is_done(&dir, &unit_name(n, Part::Share(k, m))))
            {
                still.push((n, part));
                continue;
            }
            // The first share meshes the frame: a later one waits for that mesh instead of
            // meshing the frame a second time beside it (unless the first share is done and
            // the mesh has gone since, when it meshes the frame itself).
            if let Part::Share(k, m) = part
                && k > 1
                && !run.mesh_path(n).exists()
                && !is_done(&dir, &unit_name(n, Part::Share(1, m)))
            {
                still.push((n, part));
                continue;
            }
            let attempt = try_claim(&dir, &unit, &me, scheduler, opts.stale)
                .with_context(|| format!("cannot claim {unit} in {}", dir.display()))?;
            let held = match attempt {
                Attempt::Done => {
                    progressed = true;
                    continue;
                }
                Attempt::Busy(c) => {
                    if reported_busy.insert(unit.clone()) && !globals.quiet {
                        display.println(format!("{unit}: held by job {} on {}", c.job, c.host));
                    }
                    still.push((n, part));
                    continue;
                }
                Attempt::Won(held, took_over) => {
                    if let Some(from) = took_over {
                        println!("{unit}: taken over from {from}");
                    }
                    held
                }
            };
            // The same jobs `liquidsim mesh DIR --frame N` and `liquidsim render DIR --frame N
            // [--tiles K/M]` build, so the worker renders exactly what they would.
            let frame = FrameSelection::One(n);
            if !run.mesh_path(n).exists() {
                let job = mesh::MeshJob::for_run(run.clone(), &frame, false, &MeshOverrides::NONE)?;
                mesh::execute(&job, &display)?;
            }
            let overrides = match part {
                Part::Share(k, m) => render::RenderOverrides::tile_share(k, m),
                _ => render::RenderOverrides::default(),
            };
            let plan =
                render::RenderPlan::for_run(run.clone(), &frame, overrides, false, false, None)?;
            render::execute(&plan, globals, &display)?;
            held.finish(&me)
                .with_context(|| format!("cannot mark {unit} done in {}", dir.display()))?;
            let did = if let Part::Image(_) = part {
                "image ensured"
            } else {
                "rendered"
            };
            println!("{unit}: {did} by job {} on {}", me.job, me.host);
            mine.push(unit);
            progressed = true;
        }
        pending = still;
        if !pending.is_empty() && !progressed {
            if progress::interrupted() {
                return Err(CliError::runtime(anyhow!("interrupted")));
            }
            std::thread::sleep(opts.poll);
        }
    }
    Ok(mine)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn of_many_racing_claimants_exactly_one_wins_and_a_done_unit_is_not_claimed() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path().to_path_buf();
        let wins: Vec<bool> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..8u32)
                .map(|i| {
                    let d = d.clone();
                    s.spawn(move || {
                        let me = Identity {
                            host: "h".into(),
                            job: format!("job-{i}"),
                            pid: i,
                        };
                        match try_claim(&d, "000007", &me, &Local, Duration::from_secs(60)) {
                            Ok(Attempt::Won(held, _)) => {
                                // Hold it until every other claimant has looked.
                                std::thread::sleep(Duration::from_millis(100));
                                drop(held);
                                true
                            }
                            _ => false,
                        }
                    })
                })
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        assert_eq!(wins.iter().filter(|&&w| w).count(), 1);
        let c = current_claim(&d, "000007").unwrap();
        assert_eq!(c.generation, 1);
        assert!(c.job.starts_with("job-") && c.host == "h");
        // Its own job meeting the claim again (a requeued task) takes it over at once.
        let me = Identity {
            host: "h".into(),
            job: c.job.clone(),
            pid: 999,
        };
        let Ok(Attempt::Won(held, Some(why))) =
            try_claim(&d, "000007", &me, &Local, Duration::from_secs(60))
        else {
            panic!("the requeued job should take its claim back");
        };
        assert!(why.contains("earlier run of this job"), "{why}");
        assert_eq!(current_claim(&d, "000007").unwrap().generation, 2);
        held.finish(&me).unwrap();
        assert!(matches!(
            try_claim(
                &d,
                "000007",
                &Identity::local(),
                &Local,
                Duration::from_secs(60)
            ),
            Ok(Attempt::Done)
        ));
    }
}
