//! `view --live`: the solver runs inside the viewer's server, on a thread of its own, and the
//! page drives it — pause, resume, single steps, new values of the scene's tunable settings,
//! the nozzles moved, bodies inserted, a restart from any frame written — and saves what looked
//! right back into the scene file. The run directory is the one `simulate` writes (frames,
//! `stats.csv`, a checkpoint of every frame), plus the timeline of the changes
//! ([`crate::timeline`]), so `simulate` of the same directory writes the same frames and a
//! killed live run continues with `view --live --resume` (or `simulate --resume`).
//!
//! Every change goes through the scene's own validation (`--set key=value` on the run's copy
//! of the scene, then `liquidsim_sph::fixed_change` for what a running solver cannot take) and
//! takes effect before the next step; the page learns of a refusal with the validator's
//! message.

use std::collections::VecDeque;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::thread::JoinHandle;
use std::time::Duration;

use anyhow::{Context, anyhow};
use liquidsim_scene::{Override, Scene};
use liquidsim_sph::{PhaseTimes, Solver};
use serde_json::{Value, json};

use crate::rundir::RunDir;
use crate::simulate::{self, SimulateJob};
use crate::timeline::{self, Change, Timeline};

/// A command for the solver's thread, applied before its next step.
enum Command {
    /// A validated new scene: `key` set from `old` to `new`.
    Set {
        key: String,
        old: Option<String>,
        new: String,
        scene: Box<Scene>,
        text: String,
    },
    /// Go back to the checkpoint of a frame.
    Restart(u64),
}

/// What the page sees of the run and what it asked for.
struct State {
    paused: bool,
    /// Steps still to take while paused.
    single: u64,
    /// A step is in flight.
    busy: bool,
    stop: bool,
    queue: VecDeque<Command>,
    /// The scene with every accepted change (some may still wait in `queue`), and its text.
    scene: Scene,
    text: String,
    step: u64,
    frame: u64,
    time: f64,
    particles: usize,
    finished: bool,
    error: String,
    changes: usize,
    /// Particles created so far, per emitter.
    emitted: Vec<u64>,
}

struct Shared {
    state: Mutex<State>,
    wake: Condvar,
    /// The page asked for the particles of the current step.
    want: AtomicBool,
    /// The newest particles sent (`view`'s layout) and the step they are of.
    snapshot: Mutex<(u64, Arc<Vec<u8>>)>,
}

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

/// A live run: the solver's thread and what the server asks of it.
pub struct Live {
    shared: Arc<Shared>,
    worker: Mutex<Option<JoinHandle<()>>>,
    /// The scene file the user opened ("Save to scene" writes it).
    scene_file: PathBuf,
    run: RunDir,
}

/// The solver's thread: the solver and what it has applied.
struct Worker {
    solver: Solver,
    scene: Scene,
    text: String,
    timeline: Timeline,
    stats: String,
    run: RunDir,
    base: String,
    total: u64,
    /// Phase times at the start of the frame in progress.
    before: PhaseTimes,
    max_particles: usize,
}

impl Live {
    /// Starts the solver of `job` (fresh, or resumed from its newest checkpoint with
    /// `job.resume`), paused when `paused`; `scene_file` is the file "Save" writes.
    pub fn start(
        job: SimulateJob,
        scene_file: &Path,
        paused: bool,
        max_particles: usize,
    ) -> anyhow::Result<Live> {
        let (solver, stats) = if job.resume {
            simulate::resume_solver(&job).map_err(|e| e.error)?
        } else {
            simulate::fresh_solver(&job).map_err(|e| e.error)?
        };
        let run = job.run.clone();
        let base = job.copy.text.clone();
        // Changes after the checkpoint resumed from were lost with the frames they made.
        let mut timeline = match (&job.timeline, job.resume) {
            (Some(t), true) => t.clone(),
            _ => Timeline::new(&base),
        };
        timeline.truncate_at(solver.step_count());
        timeline.write(&run)?;
        let (scene, text) = timeline::scene_with(
            &base,
            &run.scene_path(),
            &timeline.overrides_before(u64::MAX),
        )?;
        let state = State {
            paused,
            single: 0,
            busy: false,
            stop: false,
            queue: VecDeque::new(),
            scene: scene.clone(),
            text: text.clone(),
            step: solver.step_count(),
            frame: solver.frame_index(),
            time: solver.time(),
            particles: solver.particle_count(),
            finished: false,
            error: String::new(),
            changes: timeline.changes.len(),
            emitted: solver.emitted().to_vec(),
        };
        let mut worker = Worker {
            before: solver.phase_times(),
            total: job.scene.simulation.frame_count() as u64,
            solver,
            scene,
            text,
            timeline,
            stats,
            run: run.clone(),
            base,
            max_particles: max_particles.max(1),
        };
        let shared = Arc::new(Shared {
            state: Mutex::new(state),
            wake: Condvar::new(),
            want: AtomicBool::new(true),
            snapshot: Mutex::new((u64::MAX, Arc::new(Vec::new()))),
        });
        worker.publish(&shared);
        let sh = Arc::clone(&shared);
        let handle = std::thread::Builder::new()
            .name("live solver".into())
            .spawn(move || worker.run(&sh))
            .context("cannot start the solver's thread")?;
        Ok(Live {
            shared,
            worker: Mutex::new(Some(handle)),
            scene_file: scene_file.to_path_buf(),
            run,
        })
    }

    /// The run directory.
    pub fn run_dir(&self) -> &RunDir {
        &self.run
    }

    /// Pauses (`true`) or resumes the solver.
    pub fn set_paused(&self, paused: bool) {
        let mut st = lock(&self.shared.state);
        st.paused = paused;
        st.single = 0;
        self.shared.wake.notify_all();
    }

    /// Takes `n` steps, then pauses.
    pub fn step(&self, n: u64) {
        let mut st = lock(&self.shared.state);
        st.paused = true;
        st.single += n;
        self.shared.wake.notify_all();
    }

    /// Sets `key` (a key path, as `--set` takes it) to the TOML value `value` from the next step
    /// on; refuses, with the validator's message, a value the scene may not have or a setting a
    /// running solver cannot take.
    pub fn set(&self, key: &str, value: &str) -> anyhow::Result<()> {
        let o = Override::parse(&format!("{key}={value}"))?;
        let mut st = lock(&self.shared.state);
        let old = lookup(&st.text, &o.path);
        let (scene, text) =
            timeline::scene_with(&st.text, &self.run.scene_path(), std::slice::from_ref(&o))?;
        if let Some(f) = liquidsim_sph::fixed_change(&st.scene, &scene) {
            return Err(f.into());
        }
        st.scene = scene.clone();
        st.text = text.clone();
        st.queue.push_back(Command::Set {
            key: o.path,
            old,
            new: o.value,
            scene: Box::new(scene),
            text,
        });
        self.shared.wake.notify_all();
        Ok(())
    }

    /// Adds a ball of fluid `fluid` (centre and radius in metres) that arrives at the next
    /// step: a body at the end of `bodies` with `insert_at` the time now.
    pub fn insert_ball(&self, fluid: usize, center: [f32; 3], radius: f32) -> anyhow::Result<()> {
        let (key, value) = {
            let st = lock(&self.shared.state);
            let name = st
                .scene
                .fluids
                .get(fluid)
                .map(|f| f.name.clone())
                .ok_or_else(|| anyhow!("the scene has no fluid {fluid}"))?;
            // A body arrives at the first step that begins at or after `insert_at`.
            let at = st.time.max(1e-9);
            // The shortest decimal of each f32, as a TOML float.
            let v = |x: f32| {
                let s = x.to_string();
                if s.contains(['.', 'e', 'E']) || !x.is_finite() {
                    s
                } else {
                    format!("{s}.0")
                }
            };
            (
                format!("bodies[{}]", st.scene.bodies.len()),
                format!(
                    "{{ fluid = {}, shape = {{ kind = \"sphere\", center = [{}, {}, {}], radius = {} }}, insert_at = {at} }}",
                    Value::from(name),
                    v(center[0]),
                    v(center[1]),
                    v(center[2]),
                    v(radius)
                ),
            )
        };
        self.set(&key, &value)
    }

    /// Goes back to frame `frame` (its checkpoint), paused: later frames and the changes made
    /// after it are dropped.
    pub fn restart(&self, frame: u64) -> anyhow::Result<()> {
        let cp = simulate::checkpoint_path(&self.run, frame);
        if !cp.exists() {
            return Err(anyhow!("frame {frame} has no checkpoint"));
        }
        let mut st = lock(&self.shared.state);
        st.paused = true;
        st.single = 0;
        st.queue.push_back(Command::Restart(frame));
        self.shared.wake.notify_all();
        Ok(())
    }

    /// Writes the current values of every setting changed into the scene file (comments,
    /// order and formatting of the rest kept); refuses, with its message, a file `check` would
    /// refuse. Returns the keys written.
    pub fn save(&self) -> anyhow::Result<Vec<String>> {
        let text = lock(&self.shared.state).text.clone();
        let original = std::fs::read_to_string(&self.scene_file)
            .with_context(|| format!("cannot read {}", self.scene_file.display()))?;
        let keys: Vec<String> = Timeline::read(&self.run)?
            .map(|t| t.changes.into_iter().map(|c| c.key).collect())
            .unwrap_or_default();
        let saved = crate::save::write_back(&original, &text, &keys)?;
        liquidsim_scene::parse_scene(&saved.text, &self.scene_file).map_err(|e| anyhow!("{e}"))?;
        liquidsim_scene::io::atomic_write(&self.scene_file, |w| {
            std::io::Write::write_all(w, saved.text.as_bytes())
        })
        .with_context(|| format!("cannot write {}", self.scene_file.display()))?;
        Ok(saved.keys)
    }

    /// The particles of the newest step, in `view`'s layout; asks for the next.
    pub fn particles(&self) -> Arc<Vec<u8>> {
        self.shared.want.store(true, Ordering::SeqCst);
        self.shared.wake.notify_all();
        Arc::clone(&lock(&self.shared.snapshot).1)
    }

    /// The run's state and its settings, for the page.
    pub fn status(&self) -> Value {
        let st = lock(&self.shared.state);
        json!({
            "paused": st.paused && st.single == 0 && !st.busy,
            "finished": st.finished,
            "step": st.step,
            "frame": st.frame,
            "time": st.time,
            "particles": st.particles,
            "error": st.error,
            "changes": st.changes,
            "pending": st.queue.len(),
            "settings": settings(&st.scene),
            "emitters": st.scene.emitters.iter().enumerate().map(|(i, e)| json!({
                "index": i,
                "position": crate::view::v3(e.position),
                "spacing": st.scene.fluid_index(&e.fluid).map(|f| st.scene.fluids[f].spacing),
                "emitted": st.emitted.get(i),
            })).collect::<Vec<_>>(),
            "scene_file": self.scene_file.display().to_string(),
        })
    }

    /// Stops the solver's thread (after the step in flight).
    pub fn stop(&self) {
        lock(&self.shared.state).stop = true;
        self.shared.wake.notify_all();
        if let Some(h) = lock(&self.worker).take() {
            let _ = h.join();
        }
    }
}

impl Drop for Live {
    fn drop(&mut self) {
        self.stop();
    }
}

/// The value at `path` in scene text (TOML), as written there.
fn lookup(text: &str, path: &str) -> Option<String> {
    crate::save::get(text, path).map(|v| v.trim().to_string())
}

/// Every numeric setting a running solver takes, with its value (`docs/live.md`).
fn settings(scene: &Scene) -> Vec<Value> {
    let mut out = Vec::new();
    let sim = &scene.simulation;
    let mut push = |key: String, value: Value| out.push(json!({ "key": key, "value": value }));
    let f = |x: f32| Value::from(x.to_string().parse::<f64>().unwrap_or(f64::from(x)));
    push(
        "simulation.gravity".into(),
        Value::from(sim.gravity.to_array().map(f).to_vec()),
    );
    push(
        "simulation.time_step".into(),
        Value::from(sim.base_time_step()),
    );
    if sim.adaptive_step {
        push("simulation.cfl".into(), Value::from(sim.cfl));
    }
    push("simulation.wall_friction".into(), f(sim.wall_friction));
    for (i, fl) in scene.fluids.iter().enumerate() {
        let k = |name: &str| format!("fluids[{i}].{name}");
        match fl.stiffness {
            Some(s) => push(k("stiffness"), f(s)),
            None => push(
                k("speed_of_sound"),
                f(fl.speed_of_sound
                    .unwrap_or(liquidsim_scene::Fluid::DEFAULT_SPEED_OF_SOUND)),
            ),
        }
        for (name, v) in [
            ("near_stiffness", fl.near_stiffness),
            ("linear_viscosity", fl.linear_viscosity),
            ("quadratic_viscosity", fl.quadratic_viscosity),
            ("kinematic_viscosity", fl.kinematic_viscosity),
            ("surface_tension", fl.surface_tension),
            ("adhesion", fl.adhesion),
            ("friction", fl.friction),
        ] {
            push(k(name), f(v));
        }
        if sim.springs {
            for (name, v) in [
                ("spring_stiffness", fl.spring_stiffness),
                ("plasticity", fl.plasticity),
                ("yield_ratio", fl.yield_ratio),
            ] {
                push(k(name), f(v));
            }
        }
        if scene.fluids.len() > 1 {
            for (name, v) in [
                ("mass", fl.mass),
                ("diffusibility", fl.diffusibility),
                ("repulsion", fl.repulsion),
            ] {
                push(k(name), f(v));
            }
        }
    }
    for (i, e) in scene.emitters.iter().enumerate() {
        push(format!("emitters[{i}].speed"), f(e.speed));
        push(
            format!("emitters[{i}].particles_per_step"),
            Value::from(e.particles_per_step),
        );
    }
    for (i, s) in scene.solids.iter().enumerate() {
        push(format!("solids[{i}].friction"), f(s.friction));
    }
    out
}

impl Worker {
    /// Steps while the page lets it, applying its commands between steps, until stopped.
    fn run(&mut self, sh: &Shared) {
        loop {
            let (commands, take_step) = {
                let mut st = lock(&sh.state);
                loop {
                    if st.stop {
                        return;
                    }
                    let can_step = !st.finished && (!st.paused || st.single > 0);
                    let stale = sh.want.load(Ordering::SeqCst)
                        && lock(&sh.snapshot).0 != self.solver.step_count();
                    if !st.queue.is_empty() || can_step || stale {
                        break;
                    }
                    st = sh
                        .wake
                        .wait_timeout(st, Duration::from_millis(100))
                        .map(|(g, _)| g)
                        .unwrap_or_else(|p| p.into_inner().0);
                }
                let commands: Vec<Command> = st.queue.drain(..).collect();
                // A restart pauses: no step after it in this round.
                let restart = commands.iter().any(|c| matches!(c, Command::Restart(_)));
                let take_step = !restart && !st.finished && (!st.paused || st.single > 0);
                if take_step && st.paused {
                    st.single -= 1;
                }
                st.busy = take_step;
                (commands, take_step)
            };
            for c in commands {
                if let Err(e) = self.apply(c, sh) {
                    let mut st = lock(&sh.state);
                    st.error = format!("{e:#}");
                    (st.scene, st.text) = (self.scene.clone(), self.text.clone());
                }
            }
            if take_step && let Err(e) = self.step() {
                let mut st = lock(&sh.state);
                st.error = format!("{e:#}");
                st.paused = true;
                st.single = 0;
            }
            self.report(sh);
            if sh.want.load(Ordering::SeqCst) {
                self.publish(sh);
            }
        }
    }

    fn apply(&mut self, c: Command, sh: &Shared) -> anyhow::Result<()> {
        match c {
            Command::Set {
                key,
                old,
                new,
                scene,
                text,
            } => {
                self.solver.retune(&self.scene, &scene)?;
                self.timeline.changes.push(Change {
                    step: self.solver.step_count(),
                    time: self.solver.time(),
                    key,
                    old,
                    new,
                });
                self.timeline.write(&self.run)?;
                self.scene = *scene;
                self.text = text;
                Ok(())
            }
            Command::Restart(frame) => {
                self.restart(frame)?;
                let mut st = lock(&sh.state);
                (st.scene, st.text) = (self.scene.clone(), self.text.clone());
                st.finished = false;
                st.error.clear();
                Ok(())
            }
        }
    }

    /// One step; a completed frame is written as `simulate` writes it, with a checkpoint.
    fn step(&mut self) -> anyhow::Result<()> {
        let Some(f) = self.solver.step_in_frame()? else {
            return Ok(());
        };
        let exports = self.scene.simulation.exports.clone();
        simulate::write_frame(&self.run, &self.solver, &exports).map_err(|e| e.error)?;
        let times = self.solver.phase_times();
        self.stats.push_str(&simulate::stats_row(
            f,
            &self.solver.stats(),
            &times.since(&self.before),
        ));
        self.before = times;
        simulate::write_bytes(&self.run.stats_path(), self.stats.as_bytes())
            .map_err(|e| e.error)?;
        simulate::save_every_checkpoint(&self.run, &self.solver).map_err(|e| e.error)?;
        Ok(())
    }

    /// Back to the checkpoint of `frame`: its solver, the changes made before it; the later
    /// frames, checkpoints, statistics and changes are removed.
    fn restart(&mut self, frame: u64) -> anyhow::Result<()> {
        let cp = simulate::checkpoint_path(&self.run, frame);
        let bytes = std::fs::read(&cp).with_context(|| format!("cannot read {}", cp.display()))?;
        let steps = timeline::checkpoint_steps(&bytes)
            .ok_or_else(|| anyhow!("{} is not a checkpoint", cp.display()))?;
        let mut timeline = self.timeline.clone();
        timeline.truncate_at(steps);
        let (scene, text) = timeline::scene_with(
            &self.base,
            &self.run.scene_path(),
            &timeline.overrides_before(u64::MAX),
        )?;
        let solver = Solver::from_state_bytes(&scene, &bytes)
            .with_context(|| format!("cannot restart from {}", cp.display()))?;
        for later in crate::rundir::numbered_files(&self.run.frames_dir(), ".lsf") {
            if later > frame {
                for ext in ["lsf", "vtk", "ply"] {
                    let _ = std::fs::remove_file(self.run.frame_path(later, ext));
                }
            }
        }
        for later in simulate::checkpoints(&self.run) {
            if later > frame {
                let _ = std::fs::remove_file(simulate::checkpoint_path(&self.run, later));
            }
        }
        self.stats = self
            .stats
            .lines()
            .enumerate()
            .filter(|(i, l)| {
                *i == 0
                    || l.split(',')
                        .next()
                        .and_then(|f| f.parse::<u64>().ok())
                        .is_some_and(|f| f <= frame)
            })
            .map(|(_, l)| format!("{l}\n"))
            .collect();
        simulate::write_bytes(&self.run.stats_path(), self.stats.as_bytes())
            .map_err(|e| e.error)?;
        timeline.write(&self.run)?;
        self.before = solver.phase_times();
        (self.solver, self.scene, self.text, self.timeline) = (solver, scene, text, timeline);
        Ok(())
    }

    fn report(&self, sh: &Shared) {
        let mut st = lock(&sh.state);
        let s = &self.solver;
        st.step = s.step_count();
        st.frame = s.frame_index();
        st.time = s.time();
        st.particles = s.particle_count();
        st.finished = s.frame_index() >= self.total;
        st.changes = self.timeline.changes.len();
        st.emitted = s.emitted().to_vec();
        st.busy = false;
    }

    /// Encodes the current particles for the page.
    fn publish(&self, sh: &Shared) {
        let step = self.solver.step_count();
        if lock(&sh.snapshot).0 == step {
            return;
        }
        sh.want.store(false, Ordering::SeqCst);
        let bytes = crate::view::encode_particles(&self.solver.frame(), self.max_particles);
        *lock(&sh.snapshot) = (step, Arc::new(bytes));
    }
}
