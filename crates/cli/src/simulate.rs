//! `liquidsim simulate`: runs the solver over a scene and writes the run directory — a copy of
//! the scene, one `.lsf` frame per output frame (plus the scene's VTK/PLY exports), `stats.csv`
//! and solver checkpoints in `state/` for `--resume`. Every file is written atomically, in the
//! order frame → stats → checkpoint, so whatever a crash or Ctrl-C leaves is consistent: a
//! resumed run restarts from the newest checkpoint not past the last complete frame and, the
//! solver being deterministic, rewrites any later frames byte for byte.
//!
//! A run directory that a live run (`view --live`) made holds its changes in `timeline.jsonl`
//! ([`crate::timeline`]): `simulate` of that directory's scene replays them, each before the
//! step it was made at, and writes the live run's frames again byte for byte.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, anyhow};
use clap::Args;
use liquidsim_scene::config::ParticleFormat;
use liquidsim_scene::io;
use liquidsim_sph::{FrameStats, PhaseTimes, Solver};

use crate::rundir::{RunDir, SceneCopy};
use crate::timeline::{self, Timeline};
use crate::{CliError, Globals, progress};

/// Arguments of `liquidsim simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// The scene file (TOML).
    pub scene: PathBuf,
    /// Run directory to write (default `out/<scene name>`).
    #[arg(short, long, value_name = "DIR")]
    pub output: Option<PathBuf>,
    /// Continue an interrupted run from its last complete frame (the run directory must hold a
    /// checkpoint of the same scene). The frames written are exactly those of an uninterrupted run.
    #[arg(long)]
    pub resume: bool,
    /// Overrides of scene settings (recorded in the run directory's `scene.toml`).
    #[command(flatten)]
    pub overrides: crate::SceneOverrides,
}

/// Header of `stats.csv`; wall-clock columns are seconds spent in each phase during the frame.
pub const STATS_HEADER: &str = "frame,time,steps,particles,mean_density_error,max_density_error,\
max_speed,kinetic_energy,leading_edge_x,wall_neighbours,wall_external,wall_viscosity,\
wall_springs,wall_relaxation,wall_collisions,wall_total";

/// One `stats.csv` row.
pub fn stats_row(frame: u64, s: &FrameStats, t: &PhaseTimes) -> String {
    format!(
        "{frame},{:.6},{},{},{:.6e},{:.6e},{:.6},{:.6e},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6}\n",
        s.time,
        s.steps,
        s.particles,
        s.mean_density_error,
        s.max_density_error,
        s.max_speed,
        s.kinetic_energy,
        s.leading_edge_x,
        t.neighbours,
        t.external,
        t.viscosity,
        t.springs,
        t.relaxation,
        t.collisions,
        t.total()
    )
}

pub(crate) fn checkpoint_path(run: &RunDir, frame: u64) -> PathBuf {
    run.state_dir().join(format!("{frame:06}.state"))
}

/// Frame numbers of the checkpoints in `run`, increasing.
pub fn checkpoints(run: &RunDir) -> Vec<u64> {
    crate::rundir::numbered_files(&run.state_dir(), ".state")
}

pub(crate) fn write_bytes(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    io::atomic_write(path, |w| w.write_all(bytes))
        .with_context(|| format!("cannot write {}", path.display()))
        .map_err(CliError::runtime)
}

pub(crate) fn write_frame(
    run: &RunDir,
    solver: &Solver,
    exports: &[ParticleFormat],
) -> Result<(), CliError> {
    let frame = solver.frame();
    let n = frame.frame;
    let path = run.frame_path(n, "lsf");
    io::lsf::write(&path, &frame)
        .with_context(|| format!("cannot write frame {}", path.display()))?;
    for fmt in exports {
        let ext = match fmt {
            ParticleFormat::Lsf => continue,
            ParticleFormat::Vtk => "vtk",
            ParticleFormat::Ply => "ply",
        };
        let p = run.frame_path(n, ext);
        io::write_particles(&p, &frame)
            .with_context(|| format!("cannot export frame {}", p.display()))?;
    }
    Ok(())
}

/// Writes the checkpoint of the solver's frame, keeping every older one (a live run restarts
/// from any frame).
pub(crate) fn save_every_checkpoint(run: &RunDir, solver: &Solver) -> Result<(), CliError> {
    write_bytes(
        &checkpoint_path(run, solver.frame_index()),
        &solver.state_bytes(),
    )
}

fn save_checkpoint(run: &RunDir, solver: &Solver) -> Result<(), CliError> {
    save_every_checkpoint(run, solver)?;
    // Keep the three newest checkpoints, so a resume still finds one when the last frames were
    // lost (deleted, or a disk filled up); older ones only cost space.
    let all = checkpoints(run);
    if all.len() > 3 {
        for old in &all[..all.len() - 3] {
            let _ = std::fs::remove_file(checkpoint_path(run, *old));
        }
    }
    Ok(())
}

/// Where a checkpoint's envelope is damaged, as a byte offset and a reason: too short, a wrong
/// magic (`LSPHSTAT`), or content that does not match the CRC-32 in its last four bytes.
pub fn checkpoint_damage(bytes: &[u8]) -> Option<(usize, String)> {
    let magic = liquidsim_sph::state::STATE_MAGIC;
    if let Some(at) = (0..magic.len().min(bytes.len())).find(|&i| bytes[i] != magic[i]) {
        return Some((at, "not a LiquidSim solver checkpoint (wrong magic)".into()));
    }
    if bytes.len() < 16 {
        return Some((
            bytes.len(),
            format!(
                "truncated: {} bytes, a checkpoint has at least 16",
                bytes.len()
            ),
        ));
    }
    let (body, tail) = bytes.split_at(bytes.len() - 4);
    let stored = u32::from_le_bytes([tail[0], tail[1], tail[2], tail[3]]);
    let computed = crc32fast::hash(body);
    (stored != computed).then(|| {
        (
            body.len(),
            format!(
                "checksum mismatch: stored {stored:#010x}, content {computed:#010x} (the file is \
                 corrupt or truncated)"
            ),
        )
    })
}

/// What `liquidsim simulate` does, resolved and checked before the solver starts.
pub struct SimulateJob {
    /// The scene file as the user named it (for messages and the `--resume` hint).
    pub scene_path: PathBuf,
    /// The scene, with its overrides applied and validated.
    pub scene: liquidsim_scene::Scene,
    /// What the run directory records of the scene (its text, the files its bodies name).
    pub copy: SceneCopy,
    /// The run directory.
    pub run: RunDir,
    /// Continue from the run directory's newest usable checkpoint.
    pub resume: bool,
    /// Whether `--set` overrides were given (a resume refusal says so).
    pub overridden: bool,
    /// The live changes to replay (`timeline.jsonl` of the run directory, when it was recorded
    /// against this very scene).
    pub timeline: Option<Timeline>,
    /// Why a timeline in the run directory is not replayed (it was made for another scene).
    pub timeline_note: Option<String>,
}

impl SimulateJob {
    /// The job `args` describe.
    pub fn from_args(args: &SimulateArgs) -> Result<SimulateJob, CliError> {
        let loaded = crate::read_scene(&args.scene, &args.overrides)?;
        let run = args
            .output
            .clone()
            .map(RunDir::new)
            .unwrap_or_else(|| RunDir::default_for(&loaded.scene));
        SimulateJob::new(
            &args.scene,
            loaded,
            run,
            args.resume,
            !args.overrides.set.is_empty(),
        )
    }

    /// The job of simulating `loaded` (read from `scene_path`) into `run`; a resume is checked
    /// now: the directory must hold a copy of the very same scene.
    pub fn new(
        scene_path: &Path,
        loaded: crate::LoadedScene,
        run: RunDir,
        resume: bool,
        overridden: bool,
    ) -> Result<SimulateJob, CliError> {
        let copy = SceneCopy::new(&loaded.text, scene_path, &loaded.scene, &run)
            .map_err(CliError::invalid)?;
        if resume {
            if !run.scene_path().exists() {
                return Err(CliError::invalid(anyhow!(
                    "cannot resume: {} has no scene copy (start the run without --resume)",
                    run.root().display()
                )));
            }
            if !run.holds_scene_copy(&copy) {
                return Err(CliError::invalid(anyhow!(
                    "cannot resume: {}{} differs from the scene the run in {} was started with (or a file its bodies name does)",
                    scene_path.display(),
                    if overridden {
                        " with these --set overrides"
                    } else {
                        ""
                    },
                    run.root().display()
                )));
            }
        }
        let (timeline, timeline_note) = match Timeline::read(&run).map_err(CliError::invalid)? {
            Some(t) if t.fits(&copy.text) => (Some(t), None),
            Some(_) => (
                None,
                Some(format!(
                    "{} was recorded for another scene: not replayed",
                    timeline::path(&run).display()
                )),
            ),
            None => (None, None),
        };
        Ok(SimulateJob {
            scene_path: scene_path.to_path_buf(),
            scene: loaded.scene,
            copy,
            run,
            resume,
            overridden,
            timeline,
            timeline_note,
        })
    }
}

/// Runs `liquidsim simulate`.
pub fn run(args: &SimulateArgs, globals: Globals) -> Result<(), CliError> {
    execute(
        &SimulateJob::from_args(args)?,
        &progress::Display::standalone(globals.quiet),
    )
}

/// The solver restored from the newest checkpoint of `run` not past its last complete frame,
/// and `stats.csv`'s rows up to that frame.
pub(crate) fn resume_solver(job: &SimulateJob) -> Result<(Solver, String), CliError> {
    let run = &job.run;
    let last = run.complete_frames().last().copied();
    let Some(cp) = checkpoints(run)
        .into_iter()
        .rfind(|&c| last.is_some_and(|l| c <= l))
    else {
        return Err(CliError::invalid(anyhow!(
            "cannot resume: {} has no usable checkpoint in {}",
            run.root().display(),
            run.state_dir().display()
        )));
    };
    let path = checkpoint_path(run, cp);
    let bytes = std::fs::read(&path)
        .with_context(|| format!("cannot read {}", path.display()))
        .map_err(CliError::runtime)?;
    if let Some((offset, reason)) = checkpoint_damage(&bytes) {
        return Err(CliError::invalid(anyhow!(
            "cannot resume: {}: {reason} (at byte {offset}); delete it to resume from an \
             older checkpoint, or start again without --resume",
            path.display()
        )));
    }
    // The scene as the live changes before the checkpoint left it.
    let scene = replay_scene(job, timeline::checkpoint_steps(&bytes).unwrap_or(0))?.0;
    // An intact checkpoint that does not fit the scene is bad input too.
    let solver = Solver::from_state_bytes(&scene, &bytes)
        .with_context(|| format!("cannot resume from {}", path.display()))
        .map_err(CliError::invalid)?;
    let old = std::fs::read_to_string(run.stats_path()).unwrap_or_default();
    let mut stats = String::from(STATS_HEADER);
    stats.push('\n');
    for line in old.lines().skip(1) {
        let keep = line
            .split(',')
            .next()
            .and_then(|f| f.parse::<u64>().ok())
            .is_some_and(|f| f <= cp);
        if keep {
            stats.push_str(line);
            stats.push('\n');
        }
    }
    Ok((solver, stats))
}

/// The scene with the timeline's changes made before step `step`, and its text.
fn replay_scene(
    job: &SimulateJob,
    step: u64,
) -> Result<(liquidsim_scene::Scene, String), CliError> {
    let overrides = match &job.timeline {
        Some(t) => t.overrides_before(step),
        None => Vec::new(),
    };
    if overrides.is_empty() {
        return Ok((job.scene.clone(), job.copy.text.clone()));
    }
    timeline::scene_with(&job.copy.text, &job.run.scene_path(), &overrides)
        .map_err(CliError::invalid)
}

/// The timeline's changes still to apply to a solver, and the scene they apply to.
struct Replay<'a> {
    changes: &'a [timeline::Change],
    scene: liquidsim_scene::Scene,
    text: String,
    file: PathBuf,
}

impl Replay<'_> {
    /// Applies the changes due before the solver's next step.
    fn apply_due(&mut self, solver: &mut Solver) -> anyhow::Result<()> {
        while let Some((c, rest)) = self.changes.split_first() {
            if c.step > solver.step_count() {
                break;
            }
            let (scene, text) = timeline::scene_with(&self.text, &self.file, &[c.to_override()])
                .with_context(|| format!("timeline change at step {}", c.step))?;
            solver
                .retune(&self.scene, &scene)
                .with_context(|| format!("timeline change at step {}", c.step))?;
            (self.scene, self.text, self.changes) = (scene, text, rest);
        }
        Ok(())
    }

    /// Advances `solver` to its next output frame, applying the changes as their steps come.
    fn advance_frame(&mut self, solver: &mut Solver) -> anyhow::Result<()> {
        if self.changes.is_empty() {
            solver.advance_frame()?;
            return Ok(());
        }
        loop {
            self.apply_due(solver)?;
            if solver.step_in_frame()?.is_some() {
                return Ok(());
            }
        }
    }
}

/// A new solver for the scene, its run directory cleared of an older run's frames and
/// checkpoints, with frame 0, its statistics and its checkpoint written.
pub(crate) fn fresh_solver(job: &SimulateJob) -> Result<(Solver, String), CliError> {
    let run = &job.run;
    let solver = Solver::new(&job.scene)
        .map_err(|e| CliError::invalid(anyhow!("{}: {e}", job.scene_path.display())))?;
    // A fresh run replaces an older one in the same directory.
    // `inputs/` is kept: the scene may be the run's own copy, reading its files from there.
    for dir in [run.frames_dir(), run.state_dir()] {
        if dir.exists() {
            std::fs::remove_dir_all(&dir)
                .with_context(|| format!("cannot clear {}", dir.display()))?;
        }
    }
    run.write_scene_copy(&job.copy).map_err(CliError::runtime)?;
    write_frame(run, &solver, &job.scene.simulation.exports)?;
    let mut stats = String::from(STATS_HEADER);
    stats.push('\n');
    stats.push_str(&stats_row(0, &solver.stats(), &PhaseTimes::default()));
    write_bytes(&run.stats_path(), stats.as_bytes())?;
    save_checkpoint(run, &solver)?;
    Ok((solver, stats))
}

/// Does `job`, drawing its progress in `display`.
pub fn execute(job: &SimulateJob, display: &progress::Display) -> Result<(), CliError> {
    let (solver, stats) = if job.resume {
        resume_solver(job)?
    } else {
        fresh_solver(job)?
    };
    advance(job, solver, stats, display)
}

/// Steps `solver` frame by frame to the end of the scene, writing each frame, its statistics
/// and the checkpoints; Ctrl-C stops after the frame in flight.
fn advance(
    job: &SimulateJob,
    mut solver: Solver,
    mut stats: String,
    display: &progress::Display,
) -> Result<(), CliError> {
    let (scene, run) = (&job.scene, &job.run);
    let total = scene.simulation.frame_count() as u64;
    let every = scene.simulation.checkpoint_every.max(1) as u64;
    let exports = &scene.simulation.exports;
    let flag = progress::interrupt_flag();
    if solver.courant_number() > 1.1 {
        display.println(format!(
            "warning: c·dt/h = {:.2} exceeds the relaxation's stability limit (about 1.1); \
             lower simulation.time_step or the speed of sound",
            solver.courant_number()
        ));
    }
    for w in crate::check::warnings(scene) {
        display.println(format!("warning: {w}"));
    }
    if let Some(note) = &job.timeline_note {
        display.println(format!("warning: {note}"));
    }
    let start_step = solver.step_count();
    let (scene_now, text_now) = replay_scene(job, start_step)?;
    let mut replay = Replay {
        changes: job.timeline.as_ref().map_or(&[][..], |t| {
            let first = t.changes.partition_point(|c| c.step < start_step);
            &t.changes[first..]
        }),
        scene: scene_now,
        text: text_now,
        file: run.scene_path(),
    };
    let start = solver.frame_index();
    let pb = display.stage("simulate", total);
    pb.set_position(start);
    let end_time = scene.simulation.end_time();
    let wall = Instant::now();
    let mut worst_error = 0f64;
    while solver.frame_index() < total {
        if flag.load(std::sync::atomic::Ordering::SeqCst) {
            pb.abandon();
            return Err(CliError::runtime(anyhow!(
                "interrupted after frame {} (t = {:.4} s); everything up to it is in {}; \
                 continue with `liquidsim simulate {} -o {} --resume`",
                solver.frame_index(),
                solver.time(),
                run.root().display(),
                job.scene_path.display(),
                run.root().display()
            )));
        }
        let before = solver.phase_times();
        if let Err(e) = replay.advance_frame(&mut solver) {
            pb.abandon();
            return Err(CliError::runtime(anyhow!(
                "simulation of {} failed: {e:#}",
                job.scene_path.display()
            )));
        }
        let f = solver.frame_index();
        let st = solver.stats();
        worst_error = worst_error.max(st.mean_density_error);
        write_frame(run, &solver, exports)?;
        stats.push_str(&stats_row(f, &st, &solver.phase_times().since(&before)));
        write_bytes(&run.stats_path(), stats.as_bytes())?;
        if f.is_multiple_of(every) || f == total {
            save_checkpoint(run, &solver)?;
        }
        pb.set_position(f);
        let mut msg = String::new();
        let _ = write!(
            msg,
            "t = {:.3}/{:.3} s, {} steps, density error {:.2} %",
            st.time,
            end_time,
            st.steps,
            st.mean_density_error * 100.0
        );
        pb.set_message(msg);
    }
    let secs = wall.elapsed().as_secs_f64();
    let simulated = solver.time() - start as f64 / scene.simulation.fps;
    display.finish(
        &pb,
        format!(
            "{} particles, {:.3} simulated s per wall s",
            solver.particle_count(),
            if secs > 0.0 { simulated / secs } else { 0.0 }
        ),
    );
    display.println(format!(
        "simulated {} frames ({:.3} s) of {} particles in {:.1} s ({:.4} simulated s per \
         wall s, worst mean density error {:.2} %) -> {}",
        total - start,
        simulated,
        solver.particle_count(),
        secs,
        if secs > 0.0 { simulated / secs } else { 0.0 },
        worst_error * 100.0,
        run.root().display()
    ));
    Ok(())
}
