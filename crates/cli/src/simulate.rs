//! `liquidsim simulate`: runs the solver over a scene and writes the run directory — a copy of
//! the scene, one `.lsf` frame per output frame (plus the scene's VTK/PLY exports), `stats.csv`
//! and solver checkpoints in `state/` for `--resume`. Every file is written atomically, in the
//! order frame → stats → checkpoint, so whatever a crash or Ctrl-C leaves is consistent: a
//! resumed run restarts from the newest checkpoint not past the last complete frame and, the
//! solver being deterministic, rewrites any later frames byte for byte.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, anyhow};
use clap::Args;
use liquidsim_scene::config::ParticleFormat;
use liquidsim_scene::io;
use liquidsim_sph::{FrameStats, PhaseTimes, Solver};

use crate::rundir::{RunDir, SceneCopy};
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

fn checkpoint_path(run: &RunDir, frame: u64) -> PathBuf {
    run.state_dir().join(format!("{frame:06}.state"))
}

/// Frame numbers of the checkpoints in `run`, increasing.
pub fn checkpoints(run: &RunDir) -> Vec<u64> {
    crate::rundir::numbered_files(&run.state_dir(), ".state")
}

fn write_bytes(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    io::atomic_write(path, |w| w.write_all(bytes))
        .with_context(|| format!("cannot write {}", path.display()))
        .map_err(CliError::runtime)
}

fn write_frame(run: &RunDir, solver: &Solver, exports: &[ParticleFormat]) -> Result<(), CliError> {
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

fn save_checkpoint(run: &RunDir, solver: &Solver) -> Result<(), CliError> {
    let f = solver.frame_index();
    write_bytes(&checkpoint_path(run, f), &solver.state_bytes())?;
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

/// Scene settings that validate but are not simulated, each as a sentence naming the keys (the
/// solver crate decides: `liquidsim_sph::scope`).
pub fn unsupported(scene: &liquidsim_scene::Scene) -> Vec<String> {
    liquidsim_sph::scope::warnings(scene)
}

/// Runs `liquidsim simulate`.
pub fn run(args: &SimulateArgs, globals: Globals) -> Result<(), CliError> {
    run_in(args, &progress::Display::standalone(globals.quiet))
}

/// Runs `liquidsim simulate`, drawing its progress in `display`.
pub fn run_in(args: &SimulateArgs, display: &progress::Display) -> Result<(), CliError> {
    let crate::LoadedScene {
        scene,
        text: scene_text,
    } = crate::read_scene(&args.scene, &args.overrides)?;
    let run = args
        .output
        .clone()
        .map(RunDir::new)
        .unwrap_or_else(|| RunDir::default_for(&scene));
    let scene_copy =
        SceneCopy::new(&scene_text, &args.scene, &scene, &run).map_err(CliError::invalid)?;
    let total = scene.simulation.frame_count() as u64;
    let every = scene.simulation.checkpoint_every.max(1) as u64;
    let exports = scene.simulation.exports.clone();
    let flag = progress::interrupt_flag();

    let (mut solver, mut stats) = if args.resume {
        if !run.scene_path().exists() {
            return Err(CliError::invalid(anyhow!(
                "cannot resume: {} has no scene copy (start the run without --resume)",
                run.root().display()
            )));
        }
        if !run.holds_scene_copy(&scene_copy) {
            return Err(CliError::invalid(anyhow!(
                "cannot resume: {}{} differs from the scene the run in {} was started with (or a file its bodies name does)",
                args.scene.display(),
                if args.overrides.set.is_empty() {
                    ""
                } else {
                    " with these --set overrides"
                },
                run.root().display()
            )));
        }
        let last = run.complete_frames().last().copied();
        let Some(cp) = checkpoints(&run)
            .into_iter()
            .rfind(|&c| last.is_some_and(|l| c <= l))
        else {
            return Err(CliError::invalid(anyhow!(
                "cannot resume: {} has no usable checkpoint in {}",
                run.root().display(),
                run.state_dir().display()
            )));
        };
        let path = checkpoint_path(&run, cp);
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
        (solver, stats)
    } else {
        let solver = Solver::new(&scene)
            .map_err(|e| CliError::invalid(anyhow!("{}: {e}", args.scene.display())))?;
        // A fresh run replaces an older one in the same directory.
        // `inputs/` is kept: the scene may be the run's own copy, reading its files from there.
        for dir in [run.frames_dir(), run.state_dir()] {
            if dir.exists() {
                std::fs::remove_dir_all(&dir)
                    .with_context(|| format!("cannot clear {}", dir.display()))?;
            }
        }
        run.write_scene_copy(&scene_copy)
            .map_err(CliError::runtime)?;
        write_frame(&run, &solver, &exports)?;
        let mut stats = String::from(STATS_HEADER);
        stats.push('\n');
        stats.push_str(&stats_row(0, &solver.stats(), &PhaseTimes::default()));
        write_bytes(&run.stats_path(), stats.as_bytes())?;
        save_checkpoint(&run, &solver)?;
        (solver, stats)
    };

    if solver.courant_number() > 1.1 {
        display.println(format!(
            "warning: c·dt/h = {:.2} exceeds the relaxation's stability limit (about 1.1); \
             lower simulation.time_step or the speed of sound",
            solver.courant_number()
        ));
    }
    for w in crate::check::warnings(&scene) {
        display.println(format!("warning: {w}"));
    }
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
                args.scene.display(),
                run.root().display()
            )));
        }
        let before = solver.phase_times();
        if let Err(e) = solver.advance_frame() {
            pb.abandon();
            return Err(CliError::runtime(anyhow!(
                "simulation of {} failed: {e}",
                args.scene.display()
            )));
        }
        let f = solver.frame_index();
        let st = solver.stats();
        worst_error = worst_error.max(st.mean_density_error);
        write_frame(&run, &solver, &exports)?;
        stats.push_str(&stats_row(f, &st, &solver.phase_times().since(&before)));
        write_bytes(&run.stats_path(), stats.as_bytes())?;
        if f % every == 0 || f == total {
            save_checkpoint(&run, &solver)?;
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
