//! `liquidsim cluster`: a shot on a SLURM cluster. `submit` writes two batch scripts under
//! `DIR/slurm/` and submits them with `sbatch`: one job that simulates (the only stage that
//! depends on its own past) and an array job whose tasks mesh and render the frames, each task
//! a [`farm`] worker claiming frames (or tile shares of frames) one at a time. `work` is the body
//! of a task. Everything that speaks SLURM — the scripts, `sbatch`, `squeue`, `scontrol`, its
//! environment variables — is in this module, so another scheduler can sit beside it with its
//! own [`Scheduler`].
//!
//! The array job depends on the simulation with `after` (it may start once the simulation has
//! started), not `afterok`: frames are written one by one under their final names by an atomic
//! rename, so a task can mesh and render frame 3 while frame 40 is being simulated; the frames
//! a task waits for are those the solver has not written yet, and the simulation's exit status
//! (`slurm/simulate.exit`) or its disappearance from the queue stops the wait.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use anyhow::{Context, anyhow};
use clap::{Args, Subcommand};

use crate::farm::{self, Identity, Scheduler, Simulation, WorkOptions};
use crate::rundir::{RunDir, SceneCopy};
use crate::{CliError, Globals};

/// The long help of `cluster` and `cluster submit`: where the run directory must live.
pub const ABOUT: &str = "Run a shot on a SLURM cluster: one job simulates, an array job meshes \
and renders the frames as they are written.\n\nThe run directory (-o DIR), the scene file and \
this liquidsim binary must be on a filesystem every node mounts at the same path (NFS, Lustre, \
BeeGFS, GPFS): the tasks meet only through the files there (frames, tile checkpoints, claims). \
Each job checks that it can write the run directory before it starts, and fails with exit code \
2 if it cannot. Batch scripts and logs go to DIR/slurm/.";

/// Arguments of `liquidsim cluster`.
#[derive(Debug, Args)]
pub struct ClusterArgs {
    /// What to do.
    #[command(subcommand)]
    pub command: ClusterCommand,
}

/// The `cluster` subcommands.
#[derive(Debug, Subcommand)]
pub enum ClusterCommand {
    /// Write the batch scripts under DIR/slurm/ and submit the simulate job and the dependent
    /// mesh+render array job (DIR must be on a filesystem every node sees).
    #[command(long_about = ABOUT)]
    Submit(SubmitArgs),
    /// Mesh and render the frames of DIR no other worker holds, until every frame is done (the
    /// body of an array task; also runs by hand, under no scheduler, on one machine).
    Work(WorkArgs),
}

/// Arguments of `liquidsim cluster submit`.
#[derive(Debug, Args)]
pub struct SubmitArgs {
    /// The scene file (TOML).
    pub scene: PathBuf,
    /// Run directory, on a filesystem shared by every node (created if missing; a directory
    /// that already holds another run is refused).
    #[arg(short, long, value_name = "DIR")]
    pub output: PathBuf,
    /// Mesh+render tasks in the array job (each takes frames until none is left).
    #[arg(long, value_name = "N", default_value_t = 4)]
    pub tasks: u32,
    /// SLURM partition of both jobs (`sbatch --partition`).
    #[arg(long, value_name = "P")]
    pub partition: Option<String>,
    /// Time limit of each job and task (`sbatch --time`, e.g. `30`, `2:00:00`, `1-0`).
    #[arg(long, value_name = "T")]
    pub time_limit: Option<String>,
    /// Another option for sbatch, written into both scripts (repeatable), e.g.
    /// `--sbatch-arg=--account=fluids` or `--sbatch-arg=--cpus-per-task=8`.
    #[arg(long, value_name = "ARG", allow_hyphen_values = true)]
    pub sbatch_arg: Vec<String>,
    /// Split every frame's tiles into M shares rendered by different tasks (for shots with few,
    /// heavy frames); the last share of a frame to finish writes its image.
    #[arg(long, value_name = "M", default_value_t = 1)]
    pub tiles_per_frame: u32,
    /// Follow the jobs until they end; exit 1 naming the tasks that failed and their logs.
    #[arg(long)]
    pub wait: bool,
    /// Print the batch scripts and the sbatch commands; submit nothing.
    #[arg(long)]
    pub dry_run: bool,
    /// Overrides of scene settings, passed on to the simulate job and recorded in the run
    /// directory's `scene.toml`, which the render tasks read (e.g. `--set
    /// render.supersamples=4` for a preview film).
    #[command(flatten)]
    pub overrides: crate::SceneOverrides,
}

/// Arguments of `liquidsim cluster work`.
#[derive(Debug, Args)]
pub struct WorkArgs {
    /// The run directory.
    pub run_dir: PathBuf,
    /// Shares of each frame's tiles (as given to `submit`).
    #[arg(long, value_name = "M", default_value_t = 1)]
    pub tiles_per_frame: u32,
    /// Take over a claim whose holder has not shown a sign of life for this long (seconds);
    /// claims of jobs the scheduler no longer runs are taken over at once.
    #[arg(long, value_name = "SECS", default_value_t = 600.0)]
    pub stale_after: f64,
}

/// Runs `liquidsim cluster`.
pub fn run(args: &ClusterArgs, globals: Globals) -> Result<(), CliError> {
    match &args.command {
        ClusterCommand::Submit(a) => submit(a, globals),
        ClusterCommand::Work(a) => work(a, globals),
    }
}

/// The environment variable through which the array tasks learn the simulate job's id.
const SIM_JOB_VAR: &str = "LIQUIDSIM_SIMULATION_JOB";

/// The scheduler a task runs under: SLURM when its job variables are set, else none.
#[derive(Debug, Clone)]
pub struct Slurm {
    /// The simulate job, when the frames are still being written by one.
    pub simulation_job: Option<String>,
}

impl Slurm {
    /// The task's view of SLURM, or `None` outside a SLURM job.
    pub fn from_env() -> Option<Slurm> {
        std::env::var("SLURM_JOB_ID").ok()?;
        Some(Slurm {
            simulation_job: std::env::var(SIM_JOB_VAR).ok().filter(|s| !s.is_empty()),
        })
    }
}

/// The state of `job` as squeue shows it: `Some("")` when it is not in the queue any more,
/// `None` when squeue cannot be asked.
fn squeue_state(job: &str) -> Option<String> {
    let out = Command::new("squeue")
        .args(["-h", "-j", job, "-o", "%T"])
        .output()
        .ok()?;
    let text = String::from_utf8_lossy(&out.stdout).trim().to_string();
    if out.status.success() {
        Some(text)
    } else if String::from_utf8_lossy(&out.stderr).contains("Invalid job id") {
        Some(String::new())
    } else {
        None
    }
}

/// Whether a squeue state is that of a job that runs or will run (a requeued task included).
fn state_alive(state: &str) -> bool {
    state.lines().any(|s| {
        matches!(
            s.trim(),
            "RUNNING"
                | "PENDING"
                | "CONFIGURING"
                | "REQUEUED"
                | "REQUEUE_HOLD"
                | "REQUEUE_FED"
                | "RESIZING"
                | "SUSPENDED"
                | "SIGNALING"
                | "STAGE_OUT"
        )
    })
}

impl Scheduler for Slurm {
    fn me(&self) -> Identity {
        let var = |k: &str| std::env::var(k).ok().filter(|v| !v.is_empty());
        let job = match (var("SLURM_ARRAY_JOB_ID"), var("SLURM_ARRAY_TASK_ID")) {
            (Some(a), Some(t)) => format!("{a}_{t}"),
            _ => var("SLURM_JOB_ID").unwrap_or_default(),
        };
        Identity {
            host: farm::host_name(),
            job,
            pid: std::process::id(),
        }
    }

    fn job_alive(&self, job: &str, host: &str, pid: u32) -> Option<bool> {
        if job.starts_with("local-") {
            return farm::Local.job_alive(job, host, pid);
        }
        squeue_state(job).map(|s| state_alive(&s))
    }

    fn simulation(&self, run: &RunDir) -> Simulation {
        let exit_file = slurm_dir(run.root()).join("simulate.exit");
        let read_exit = || std::fs::read_to_string(&exit_file).ok();
        let from_exit = |code: String, job: &str| match code.trim() {
            "0" => Simulation::Finished,
            c => Simulation::Failed(format!(
                "the simulation failed (exit {c}); see {}",
                simulate_log(run.root(), job).display()
            )),
        };
        let Some(job) = &self.simulation_job else {
            return match read_exit() {
                Some(code) => from_exit(code, "<job>"),
                None => Simulation::Failed("no simulate job was submitted with this run".into()),
            };
        };
        if let Some(code) = read_exit() {
            return from_exit(code, job);
        }
        match squeue_state(job) {
            Some(s) if !state_alive(&s) => match read_exit() {
                Some(code) => from_exit(code, job),
                None => Simulation::Failed(format!(
                    "simulate job {job} ended without finishing (cancelled, timed out or its \
                     node failed); see {}",
                    simulate_log(run.root(), job).display()
                )),
            },
            _ => Simulation::Running,
        }
    }
}

/// `DIR/slurm/`: the batch scripts and the logs.
pub fn slurm_dir(root: &Path) -> PathBuf {
    root.join("slurm")
}

fn simulate_log(root: &Path, job: &str) -> PathBuf {
    slurm_dir(root).join(format!("simulate-{job}.out"))
}

fn task_log(root: &Path, task: &str) -> PathBuf {
    slurm_dir(root).join(format!("render-{task}.out"))
}

fn work(args: &WorkArgs, globals: Globals) -> Result<(), CliError> {
    if !(args.stale_after.is_finite() && args.stale_after > 0.0) {
        return Err(CliError::invalid(anyhow!(
            "--stale-after {}: give a positive number of seconds",
            args.stale_after
        )));
    }
    let opts = WorkOptions {
        run_dir: args.run_dir.clone(),
        tiles_per_frame: args.tiles_per_frame,
        stale: Duration::from_secs_f64(args.stale_after),
        poll: Duration::from_millis(500),
    };
    let start = Instant::now();
    let (done, me) = match Slurm::from_env() {
        Some(slurm) => (farm::work(&opts, &slurm, globals)?, slurm.me()),
        None => (farm::work(&opts, &farm::Local, globals)?, farm::Local.me()),
    };
    println!(
        "job {} on {}: {} units in {:.1} s, every frame of {} done",
        me.job,
        me.host,
        done.len(),
        start.elapsed().as_secs_f64(),
        args.run_dir.display()
    );
    Ok(())
}

/// Quotes `s` for a POSIX shell.
fn sh_quote(s: &str) -> String {
    if !s.is_empty()
        && s.bytes()
            .all(|b| b.is_ascii_alphanumeric() || b"/._-+=:,@%".contains(&b))
    {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', r"'\''"))
    }
}

fn absolute(p: &Path) -> Result<PathBuf, CliError> {
    std::path::absolute(p)
        .with_context(|| format!("cannot make {} absolute", p.display()))
        .map_err(CliError::invalid)
}

/// The `#SBATCH` lines both scripts share.
fn common_options(args: &SubmitArgs) -> String {
    let mut s = String::new();
    if let Some(p) = &args.partition {
        s.push_str(&format!("#SBATCH --partition={}\n", sh_quote(p)));
    }
    if let Some(t) = &args.time_limit {
        s.push_str(&format!("#SBATCH --time={}\n", sh_quote(t)));
    }
    for a in &args.sbatch_arg {
        s.push_str(&format!("#SBATCH {a}\n"));
    }
    s
}

/// The check at the top of each script: the run directory is there and writable from this node.
fn shared_fs_check(dir: &str) -> String {
    format!(
        "if ! touch {dir}/slurm/.writable-\"$(hostname -s)\" 2>/dev/null; then\n  \
         echo \"liquidsim: cannot write {dir} from $(hostname -s): the run directory must be on \
         a filesystem every node mounts at the same path\" >&2\n  exit 2\nfi\n\
         rm -f {dir}/slurm/.writable-\"$(hostname -s)\"\n"
    )
}

/// The simulate job's script.
pub fn simulate_script(args: &SubmitArgs, bin: &Path, scene: &Path, dir: &Path) -> String {
    let (bin, scene, d) = (
        sh_quote(&bin.display().to_string()),
        sh_quote(&scene.display().to_string()),
        sh_quote(&dir.display().to_string()),
    );
    format!(
        "#!/bin/bash\n\
         # Simulates the shot into the run directory; frames appear one by one as they are done.\n\
         #SBATCH --job-name=liquidsim-simulate\n\
         #SBATCH --output={d}/slurm/simulate-%j.out\n\
         #SBATCH --ntasks=1\n\
         {opts}\
         {check}\
         {bin} --quiet ${{SLURM_CPUS_PER_TASK:+--threads $SLURM_CPUS_PER_TASK}} simulate {scene} -o {d}{sets}\n\
         code=$?\n\
         # The tasks waiting for frames read this to know the simulation will write no more.\n\
         echo $code > {d}/slurm/.simulate.exit && mv {d}/slurm/.simulate.exit {d}/slurm/simulate.exit\n\
         exit $code\n",
        opts = common_options(args),
        check = shared_fs_check(&d),
        sets = args
            .overrides
            .set
            .iter()
            .map(|o| format!(" --set {}", sh_quote(o)))
            .collect::<String>(),
    )
}

/// The mesh+render array job's script.
pub fn render_script(args: &SubmitArgs, bin: &Path, dir: &Path) -> String {
    let (bin, d) = (
        sh_quote(&bin.display().to_string()),
        sh_quote(&dir.display().to_string()),
    );
    format!(
        "#!/bin/bash\n\
         # Each task claims frames{shares} one at a time, meshes and renders them, and ends\n\
         # when every frame is done. A requeued task resumes from the tile checkpoints.\n\
         #SBATCH --job-name=liquidsim-render\n\
         #SBATCH --output={d}/slurm/render-%A_%a.out\n\
         #SBATCH --open-mode=append\n\
         #SBATCH --requeue\n\
         #SBATCH --ntasks=1\n\
         #SBATCH --array=1-{n}\n\
         {opts}\
         {check}\
         exec {bin} --quiet ${{SLURM_CPUS_PER_TASK:+--threads $SLURM_CPUS_PER_TASK}} cluster work {d} --tiles-per-frame {m}\n",
        shares = if args.tiles_per_frame > 1 {
            " (tile shares of frames)"
        } else {
            ""
        },
        n = args.tasks,
        m = args.tiles_per_frame,
        opts = common_options(args),
        check = shared_fs_check(&d),
    )
}

/// Runs `sbatch --parsable` with `extra` options and returns the job id.
fn sbatch(extra: &[String], script: &Path) -> Result<String, CliError> {
    let out = Command::new("sbatch")
        .arg("--parsable")
        .args(extra)
        .arg(script)
        .output()
        .context("cannot run sbatch")?;
    if !out.status.success() {
        return Err(CliError::runtime(anyhow!(
            "sbatch {} failed: {}",
            script.display(),
            String::from_utf8_lossy(&out.stderr).trim()
        )));
    }
    let text = String::from_utf8_lossy(&out.stdout);
    // `--parsable` prints `id` or `id;cluster`.
    let id = text.trim().split(';').next().unwrap_or("").to_string();
    if id.is_empty() || !id.bytes().all(|b| b.is_ascii_digit()) {
        return Err(CliError::runtime(anyhow!(
            "sbatch {} printed no job id: {text:?}",
            script.display()
        )));
    }
    Ok(id)
}

fn on_path(program: &str) -> bool {
    std::env::var_os("PATH")
        .is_some_and(|paths| std::env::split_paths(&paths).any(|p| p.join(program).is_file()))
}

fn submit(args: &SubmitArgs, globals: Globals) -> Result<(), CliError> {
    if args.tasks == 0 {
        return Err(CliError::invalid(anyhow!("--tasks must be at least 1")));
    }
    if args.tiles_per_frame == 0 {
        return Err(CliError::invalid(anyhow!(
            "--tiles-per-frame must be at least 1"
        )));
    }
    // The scene as the simulate job will record it: the file's text with the overrides.
    let crate::LoadedScene { scene, text } = crate::read_scene(&args.scene, &args.overrides)?;
    let scene_path = absolute(&args.scene)?;
    let dir = absolute(&args.output)?;
    let bin = std::env::current_exe()
        .context("cannot find the liquidsim binary")
        .map_err(CliError::runtime)?;
    let run = RunDir::new(&dir);
    let frames = scene.simulation.frame_count() as u64 + 1;
    // A run's copy names its mesh files inside `inputs/`: compare it as `simulate` writes it.
    let copy = SceneCopy::new(&text, &args.scene, &scene, &run).map_err(CliError::invalid)?;
    let simulated = run.holds_scene_copy(&copy) && run.complete_frames().len() as u64 == frames;
    if !simulated && (run.scene_path().exists() || run.frames_dir().exists()) {
        return Err(CliError::invalid(anyhow!(
            "{} already holds a run that is not this scene fully simulated; give a new \
             directory or remove it",
            dir.display()
        )));
    }
    let sim = simulate_script(args, &bin, &scene_path, &dir);
    let render = render_script(args, &bin, &dir);
    if args.dry_run {
        if !simulated {
            println!("# {}/slurm/simulate.sh\n{sim}", dir.display());
        }
        println!("# {}/slurm/render.sh\n{render}", dir.display());
        if !simulated {
            println!("# sbatch --parsable {}/slurm/simulate.sh", dir.display());
        }
        println!(
            "# sbatch --parsable{} --export=ALL,{SIM_JOB_VAR}=<simulate job> {}/slurm/render.sh",
            if simulated {
                ""
            } else {
                " --dependency=after:<simulate job>"
            },
            dir.display()
        );
        return Ok(());
    }
    for tool in ["sbatch", "squeue", "scontrol"] {
        if !on_path(tool) {
            return Err(CliError::invalid(anyhow!(
                "{tool} not found on PATH: `cluster submit` runs on a SLURM login node (its \
                 client commands installed, e.g. Debian's slurm-client)"
            )));
        }
    }
    let sdir = slurm_dir(&dir);
    std::fs::create_dir_all(&sdir)
        .with_context(|| format!("cannot create {}", sdir.display()))
        .map_err(CliError::invalid)?;
    let write = |name: &str, body: &str| -> Result<PathBuf, CliError> {
        let p = sdir.join(name);
        std::fs::write(&p, body).with_context(|| format!("cannot write {}", p.display()))?;
        Ok(p)
    };
    let render_path = write("render.sh", &render)?;
    let _ = std::fs::remove_file(sdir.join("simulate.exit"));
    let sim_job = if simulated {
        println!(
            "{}: every frame is simulated already; submitting the render tasks only",
            dir.display()
        );
        None
    } else {
        let sim_path = write("simulate.sh", &sim)?;
        let id = sbatch(&[], &sim_path)?;
        println!(
            "simulate job {id}: log {}",
            simulate_log(&dir, &id).display()
        );
        Some(id)
    };
    let mut extra = vec![format!(
        "--export=ALL,{SIM_JOB_VAR}={}",
        sim_job.clone().unwrap_or_default()
    )];
    if let Some(id) = &sim_job {
        extra.push(format!("--dependency=after:{id}"));
    }
    let array = sbatch(&extra, &render_path)?;
    println!(
        "render job {array}: {} tasks{}, logs {}",
        args.tasks,
        if args.tiles_per_frame > 1 {
            format!(", {} tile shares per frame", args.tiles_per_frame)
        } else {
            String::new()
        },
        task_log(&dir, &format!("{array}_<task>")).display()
    );
    if args.wait {
        wait(&dir, sim_job.as_deref(), &array, args.tasks, globals)?;
        println!("done: images in {}", run.images_dir().display());
    }
    Ok(())
}

/// One record of `scontrol show job -o`: its fields.
fn records(job: &str) -> Option<Vec<BTreeMap<String, String>>> {
    let out = Command::new("scontrol")
        .args(["show", "job", "-o", job])
        .output()
        .ok()?;
    if !out.status.success() {
        return None;
    }
    Some(
        String::from_utf8_lossy(&out.stdout)
            .lines()
            .filter(|l| !l.trim().is_empty())
            .map(|l| {
                l.split_whitespace()
                    .filter_map(|kv| kv.split_once('='))
                    .map(|(k, v)| (k.to_string(), v.to_string()))
                    .collect()
            })
            .collect(),
    )
}

const TERMINAL: &[&str] = &[
    "COMPLETED",
    "FAILED",
    "CANCELLED",
    "TIMEOUT",
    "NODE_FAIL",
    "OUT_OF_MEMORY",
    "PREEMPTED",
    "BOOT_FAIL",
    "DEADLINE",
];

/// Follows the jobs with `scontrol show job` until all have ended; fails naming the tasks
/// that did not complete and their logs.
fn wait(
    dir: &Path,
    sim: Option<&str>,
    array: &str,
    tasks: u32,
    globals: Globals,
) -> Result<(), CliError> {
    let start = Instant::now();
    let mut last_line = String::new();
    let mut failed = Vec::new();
    loop {
        // (name, state, exit code, log) of every record.
        let mut states: Vec<(String, String, String, PathBuf)> = Vec::new();
        let mut unknown = false;
        for (job, is_sim) in sim.map(|s| (s, true)).into_iter().chain([(array, false)]) {
            let Some(recs) = records(job) else {
                unknown = true;
                continue;
            };
            for r in recs {
                let get = |k: &str| r.get(k).cloned().unwrap_or_default();
                let name = if is_sim {
                    format!("simulate job {}", get("JobId"))
                } else {
                    format!("render task {}_{}", get("ArrayJobId"), get("ArrayTaskId"))
                };
                let log = if is_sim {
                    simulate_log(dir, &get("JobId"))
                } else {
                    task_log(
                        dir,
                        &format!("{}_{}", get("ArrayJobId"), get("ArrayTaskId")),
                    )
                };
                states.push((name, get("JobState"), get("ExitCode"), log));
            }
        }
        if unknown && states.is_empty() {
            return Err(CliError::runtime(anyhow!(
                "scontrol knows neither job {array} nor the simulation any more (records are \
                 kept MinJobAge seconds); see the logs in {}",
                slurm_dir(dir).display()
            )));
        }
        let running = states
            .iter()
            .filter(|(_, s, _, _)| !TERMINAL.contains(&s.as_str()))
            .count();
        let images = RunDir::new(dir).images_dir();
        let rendered = crate::rundir::numbered_files(&images, ".png").len();
        let line = format!(
            "{running} of {} jobs and tasks queued or running, {rendered} images",
            states.len().max(tasks as usize)
        );
        if line != last_line && !globals.quiet {
            eprintln!("[{:6.1} s] {line}", start.elapsed().as_secs_f64());
            last_line = line;
        }
        if running == 0 && !states.is_empty() {
            for (name, state, code, log) in states {
                if state != "COMPLETED" {
                    failed.push(format!(
                        "{name}: {state} (exit {code}), log {}",
                        log.display()
                    ));
                }
            }
            break;
        }
        if crate::progress::interrupted() {
            return Err(CliError::runtime(anyhow!(
                "stopped waiting; the jobs go on (squeue -j {array})"
            )));
        }
        std::thread::sleep(Duration::from_millis(500));
    }
    if failed.is_empty() {
        eprintln!(
            "every job completed in {:.1} s",
            start.elapsed().as_secs_f64()
        );
        Ok(())
    } else {
        Err(CliError::runtime(anyhow!(
            "{} of the jobs failed:\n  {}\n(fix the cause, then resubmit: finished frames are kept, and \
             a task resumes from the tile checkpoints)",
            failed.len(),
            failed.join("\n  ")
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoting_survives_spaces_and_quotes() {
        assert_eq!(sh_quote("/a/b-c_1.toml"), "/a/b-c_1.toml");
        assert_eq!(sh_quote("a b"), "'a b'");
        assert_eq!(sh_quote("it's"), r"'it'\''s'");
        assert_eq!(sh_quote(""), "''");
    }

    #[test]
    fn only_live_states_keep_a_claim() {
        assert!(state_alive("RUNNING"));
        assert!(state_alive("PENDING\n"));
        assert!(!state_alive(""));
        assert!(!state_alive("COMPLETING"));
        assert!(!state_alive("FAILED"));
    }
}
