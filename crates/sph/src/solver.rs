//! The prediction–relaxation step (Clavet et al. 2005, Algorithm 1; `docs/solver.md` §2) over a
//! structure of arrays kept in cell order.
//!
//! One step of length dt:
//! 1. external forces: v += dt·g;
//! 2. neighbour search: cells of the predicted positions x + dt·v, counting sort, reorder;
//! 3. viscosity impulses (Clavet Algorithm 5, thesis eqs. 2.10–2.11), Gauss–Seidel by colour class;
//! 4. prediction: x_prev = x, x += dt·v;
//! 5. springs (Clavet Algorithms 3–4, thesis eqs. 2.12–2.15), when on;
//! 6. double density relaxation (Clavet Algorithm 2, thesis eqs. 2.5–2.9) with boundary particles
//!    (thesis Algorithm 2.1 with the symmetric rule of `docs/solver.md` §8.3), Gauss–Seidel by
//!    colour class;
//! 7. v = (x − x_prev)/dt, then collisions with wet friction (thesis eqs. 2.16–2.19).
//!
//! Each phase is one function of the `phases` module, named as above (`apply_gravity`,
//! `neighbour_search`, `viscosity_impulses`, `advance_positions`, `springs_step`, `relaxation`,
//! `velocities_and_collisions`); the neighbour search and the colour sweep are in
//! `neighbours`. The solver holds the scene's settings, the fluid particles, the boundary
//! particles (`boundary`) and the per-step buffers (`workspace`).
//!
//! Parallel Gauss–Seidel: the grid's cells (edge h) are grouped into blocks of 2×2×2 cells
//! (edge 2h), and the blocks into 8 colour classes by the parities of their coordinates. A
//! cell's work reads and writes only particles of its 3×3×3 neighbourhood; two blocks of one
//! class are ≥ 2h apart, so their neighbourhoods are disjoint and a class runs in parallel with
//! exactly the result of running it sequentially. Classes run one after another, cells of a
//! block and particles of a cell in a fixed order, reversed every other step (symmetric
//! Gauss–Seidel, so the order of the in-place updates does not push the fluid one way). Results
//! are therefore byte-identical for any thread count.
//!
//! The neighbour loops (`kernels`) run over positions (and velocities) copied into a structure
//! of arrays, eight neighbours at a time (`lanes`; AVX2 where the CPU has it, the same bits
//! portably): a cell's neighbour ranges are its 3×3 rows of x-adjacent cells, contiguous in
//! memory; within a chunk of eight the updates are Jacobi, between chunks Gauss–Seidel.

use std::sync::Mutex;
use std::time::Instant;

use glam::{IVec3, Vec3, Vec3A};
use liquidsim_scene::{Aabb, ParticleFrame, Scene, populate};
use rayon::prelude::*;

use crate::boundary::{Boundary, DEFAULT_BOUNDARY_SPACING};
use crate::collide::{Collider, collide_domain, collide_moving_solid, collide_solid};
use crate::emit::{self, Arrivals, Arrived};
use crate::error::{Cause, SimError};
use crate::grid::{Colouring, SharedMut, cell_of};
use crate::kernels::{
    BoundaryCtx, RelaxCtx, Scratch, TensionLanes, TensionRelax, ViscosityCtx, wide_available,
};
use crate::moving::Movers;
use crate::pairs::PairTable;
use crate::params::FluidParams;
use crate::particles::{Particles, resize_tight};
use crate::plates::Plates;
use crate::springs::{Spring, SpringStore, plastic_update};

/// Live retuning and single steps (`view --live`); a child module so it reads the fields.
#[path = "control.rs"]
pub mod control;
use crate::tension::{self, PrepareCtx, Tension};
use crate::timestep::{self, StepRule};
use crate::workspace::Workspace;

mod neighbours;
mod phases;
#[cfg(test)]
mod tests;

/// Mean density error (fraction) beyond which a run is declared exploded.
pub const DENSITY_ERROR_LIMIT: f64 = 0.5;
/// Penetration behind a domain wall, in interaction radii, that counts as escape.
pub const ESCAPE_DEPTH_IN_H: f32 = 4.0;
/// Mass density used to report kinetic energy in joules: a particle of relative mass m and
/// spacing s weighs `m · 1000 kg/m³ · s³`.
pub const REFERENCE_DENSITY: f64 = 1000.0;

/// Wall-clock seconds spent in each phase of the step (the thesis' timing build, Table 4.1).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PhaseTimes {
    /// Grid build, counting sort, reordering and neighbour cell lists.
    pub neighbours: f64,
    /// Gravity and prediction.
    pub external: f64,
    /// Viscosity impulses.
    pub viscosity: f64,
    /// Spring adjustment and displacements.
    pub springs: f64,
    /// Boundary densities and double density relaxation.
    pub relaxation: f64,
    /// Velocity update, collisions and checks.
    pub collisions: f64,
}

impl PhaseTimes {
    /// Sum of all phases in seconds.
    pub fn total(&self) -> f64 {
        self.neighbours
            + self.external
            + self.viscosity
            + self.springs
            + self.relaxation
            + self.collisions
    }

    /// Phase-by-phase difference `self − earlier`.
    pub fn since(&self, earlier: &PhaseTimes) -> PhaseTimes {
        PhaseTimes {
            neighbours: self.neighbours - earlier.neighbours,
            external: self.external - earlier.external,
            viscosity: self.viscosity - earlier.viscosity,
            springs: self.springs - earlier.springs,
            relaxation: self.relaxation - earlier.relaxation,
            collisions: self.collisions - earlier.collisions,
        }
    }
}

/// Summary of the current state (one row of `stats.csv`).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FrameStats {
    /// Simulated time in seconds.
    pub time: f64,
    /// Steps taken since the start.
    pub steps: u64,
    /// Number of fluid particles.
    pub particles: usize,
    /// Mean over particles of the compression max(0, ρ/ρ0 − 1) at the last relaxation.
    pub mean_density_error: f64,
    /// Largest compression max(0, ρ/ρ0 − 1) of any particle at the last relaxation.
    pub max_density_error: f64,
    /// Largest particle speed in m/s.
    pub max_speed: f64,
    /// Kinetic energy in joules (see [`REFERENCE_DENSITY`]).
    pub kinetic_energy: f64,
    /// Largest x of any particle in metres (the surge front of a dam break).
    pub leading_edge_x: f64,
}

/// The viscoelastic SPH solver for one scene.
pub struct Solver {
    fluids: Vec<FluidParams>,
    /// The fluid–fluid coefficients (thesis eqs. 2.22–2.24).
    pairs: PairTable,
    /// Surface tension and adhesion (off unless a fluid has surface tension).
    tension: Tension,
    /// Thin plates, and per cell whether it is within reach of one.
    plates: Plates,
    h: f32,
    inv_h: f32,
    gravity: Vec3A,
    /// The box the walls keep particle centres in ([`crate::collide::wall_box`]).
    domain: Aabb,
    wall_friction: f32,
    colliders: Vec<Collider>,
    /// The solids on scripted paths.
    movers: Movers,
    base_dt: f64,
    step_rule: StepRule,
    fps: f64,
    use_springs: bool,
    use_relaxation: bool,
    use_viscosity: bool,
    /// The fluid particles, in cell order.
    p: Particles,
    springs: SpringStore,
    time: f64,
    steps: u64,
    frame: u64,
    rng_state: u64,
    /// The boundary particles.
    boundary: Boundary,
    /// What each step rebuilds: the neighbour grid and lists, colour classes, scratch.
    ws: Workspace,
    times: PhaseTimes,
    /// Whether the neighbour kernels run on AVX2 (same results as the portable ones).
    wide: bool,
    /// Emitters and bodies inserted later, with the scene they come from.
    arrivals: Arrivals,
    scene: Option<Box<Scene>>,
}

impl Solver {
    /// A solver for `scene` starting from its initial bodies (frame 0).
    pub fn new(scene: &Scene) -> Result<Self, SimError> {
        let frame = populate::initial_frame(scene).map_err(|e| SimError::Scene(e.to_string()))?;
        Self::from_frame(scene, &frame)
    }

    /// A solver for `scene` starting from `frame` (particle ids are the frame's order).
    pub fn from_frame(scene: &Scene, frame: &ParticleFrame) -> Result<Self, SimError> {
        if !frame.is_consistent() {
            return Err(SimError::Scene(
                "initial frame has arrays of different lengths".into(),
            ));
        }
        if frame.len() > u32::MAX as usize - 1 {
            return Err(SimError::Scene("more than 2³² particles".into()));
        }
        if scene.fluids.is_empty() {
            return Err(SimError::Scene("the scene has no fluid".into()));
        }
        let fluids = scene
            .fluids
            .iter()
            .enumerate()
            .map(|(i, f)| FluidParams::from_fluid(f, i))
            .collect::<Result<Vec<_>, _>>()
            .map_err(SimError::Scene)?;
        if let Some(&bad) = frame
            .fluid_ids
            .iter()
            .find(|&&f| f as usize >= fluids.len())
        {
            return Err(SimError::Scene(format!(
                "a particle refers to fluid {bad}, the scene has {}",
                fluids.len()
            )));
        }
        let sim = &scene.simulation;
        if !sim.domain.is_valid() {
            return Err(SimError::Scene(
                "simulation.domain must have positive extent".into(),
            ));
        }
        let h = fluids.iter().map(|f| f.h).fold(0f32, f32::max);
        let min_s = fluids.iter().map(|f| f.spacing).fold(f32::MAX, f32::min);
        let bs = min_s * sim.boundary_spacing.unwrap_or(DEFAULT_BOUNDARY_SPACING);
        let plates = Plates::new(scene, h);
        if let Some(p) = crate::moving::problems(scene).first() {
            return Err(SimError::Scene(format!("{}: {}", p.key, p.message)));
        }
        let moving = Movers::flags(scene);
        let mut boundary =
            Boundary::build(scene, bs, h, &plates, &moving).map_err(SimError::Scene)?;
        let base_dt = sim.base_time_step();
        if base_dt.is_nan() || base_dt <= 0.0 || !base_dt.is_finite() {
            return Err(SimError::Scene(format!(
                "time step {base_dt} s must be positive"
            )));
        }
        let colliders = scene.solids.iter().map(|s| Collider::new(s, h)).collect();
        let n = frame.len();
        let mut springs = SpringStore::new();
        if sim.springs {
            springs.ensure_particles(n);
        }
        if let Some(p) = emit::problems(scene).first() {
            return Err(SimError::Scene(format!("{}: {}", p.key, p.message)));
        }
        let arrivals = Arrivals::new(scene);
        let pairs = PairTable::new(&fluids);
        let tension = Tension::new(&fluids, &pairs, h, bs);
        if !pairs.is_trivial() {
            boundary.keep_masses();
        }
        let mut solver = Solver {
            tension,
            pairs,
            plates,
            fluids,
            h,
            inv_h: 1.0 / h,
            gravity: Vec3A::from(sim.gravity),
            domain: crate::collide::wall_box(
                &sim.domain,
                sim.boundary_particles && sim.wall_boundary_particles,
                bs,
            ),
            wall_friction: sim.wall_friction,
            colliders,
            movers: Movers::new(scene),
            base_dt,
            step_rule: StepRule::new(sim),
            fps: sim.fps,
            use_springs: sim.springs,
            use_relaxation: sim.density_relaxation,
            use_viscosity: sim.viscosity,
            p: Particles::from_frame(frame),
            springs,
            time: frame.time,
            steps: 0,
            frame: frame.frame,
            rng_state: sim.seed,
            boundary,
            ws: Workspace::default(),
            times: PhaseTimes::default(),
            wide: wide_available(),
            scene: (!arrivals.is_empty()).then(|| Box::new(scene.clone())),
            arrivals,
        };
        solver.place_solids(frame.time);
        Ok(solver)
    }

    /// Places the moving solids (boundary particles and colliders) at time `t`.
    fn place_solids(&mut self, t: f64) {
        if !self.movers.is_empty() {
            let (b, c) = (&mut self.boundary, &mut self.colliders);
            self.movers.place(t, b, c, self.inv_h);
        }
    }

    /// Number of fluid particles.
    pub fn particle_count(&self) -> usize {
        self.p.pos.len()
    }

    /// Chooses the neighbour kernels: the wide ones (`true`, the default; AVX2, where the CPU
    /// has it) or the portable ones. Both give the same bits; for tests and measurements.
    #[doc(hidden)]
    pub fn set_wide_kernels(&mut self, on: bool) {
        self.wide = on && wide_available();
    }

    /// Whether the neighbour kernels run on AVX2 (else the portable ones).
    #[doc(hidden)]
    pub fn wide_kernels(&self) -> bool {
        self.wide
    }

    /// Number of boundary particles.
    pub fn boundary_count(&self) -> usize {
        self.boundary.len()
    }

    /// Positions of the boundary particles in metres (those kept after the static densities),
    /// for display: the viewer's boundary toggle.
    pub fn boundary_positions(&self) -> Vec<Vec3> {
        self.boundary.pos.iter().map(|&p| Vec3::from(p)).collect()
    }

    /// Simulated time in seconds.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Steps taken since the start.
    pub fn step_count(&self) -> u64 {
        self.steps
    }

    /// Index of the last output frame reached.
    pub fn frame_index(&self) -> u64 {
        self.frame
    }

    /// The solver's view of each fluid (derived stiffness, rest density, ...).
    pub fn fluid_params(&self) -> &[FluidParams] {
        &self.fluids
    }

    /// The interaction radius h used by the grid (the largest of the fluids'), metres.
    pub fn interaction_radius(&self) -> f32 {
        self.h
    }

    /// The relaxation's stability number c·dt/h for the base step (stable up to about 1.1).
    pub fn courant_number(&self) -> f64 {
        self.fluids
            .iter()
            .map(|f| f.speed_of_sound as f64 * self.base_dt / f.h as f64)
            .fold(0.0, f64::max)
    }

    /// Cumulative wall-clock time per phase.
    pub fn phase_times(&self) -> PhaseTimes {
        self.times
    }

    /// The springs (empty unless `simulation.springs`).
    pub fn springs(&self) -> &SpringStore {
        &self.springs
    }

    /// Approximate heap bytes held by the solver (particles, grid, boundary, springs).
    pub fn memory_bytes(&self) -> usize {
        self.p.heap_bytes()
            + self.ws.heap_bytes()
            + self.boundary.heap_bytes()
            + self.springs.heap_bytes()
            + self.tension.heap_bytes()
    }

    /// The current particles in id order, as an output frame.
    pub fn frame(&self) -> ParticleFrame {
        self.p.frame(self.frame, self.time)
    }

    /// Each particle's density ρ_i at the last relaxation (kernel units, eq. 2.5), in id order.
    pub fn densities(&self) -> Vec<f32> {
        self.p
            .index_of
            .iter()
            .map(|&i| self.p.rho[i as usize])
            .collect()
    }

    /// Statistics of the current state (one row of `stats.csv`).
    pub fn stats(&self) -> FrameStats {
        let chunk = 8192;
        let parts: Vec<(f64, f64, f64, f64, f64)> = self
            .p
            .pos
            .par_chunks(chunk)
            .enumerate()
            .map(|(c, ps)| {
                let (mut err, mut emax, mut vmax, mut ke, mut xmax) =
                    (0f64, 0f64, 0f64, 0f64, f64::NEG_INFINITY);
                for (k, p) in ps.iter().enumerate() {
                    let i = c * chunk + k;
                    let fp = &self.fluids[self.p.fluid[i] as usize];
                    let e = ((self.p.rho[i] / fp.rest_density) as f64 - 1.0).max(0.0);
                    err += e;
                    emax = emax.max(e);
                    let v2 = self.p.vel[i].length_squared() as f64;
                    vmax = vmax.max(v2);
                    let m = fp.mass as f64 * REFERENCE_DENSITY * (fp.spacing as f64).powi(3);
                    ke += 0.5 * m * v2;
                    xmax = xmax.max(p.x as f64);
                }
                (err, emax, vmax, ke, xmax)
            })
            .collect();
        let mut s = FrameStats {
            time: self.time,
            steps: self.steps,
            particles: self.p.pos.len(),
            leading_edge_x: f64::NEG_INFINITY,
            ..Default::default()
        };
        for (err, emax, vmax, ke, xmax) in parts {
            s.mean_density_error += err;
            s.max_density_error = s.max_density_error.max(emax);
            s.max_speed = s.max_speed.max(vmax);
            s.kinetic_energy += ke;
            s.leading_edge_x = s.leading_edge_x.max(xmax);
        }
        if !self.p.pos.is_empty() {
            s.mean_density_error /= self.p.pos.len() as f64;
        } else {
            s.leading_edge_x = 0.0;
        }
        s.max_speed = s.max_speed.sqrt();
        s
    }

    fn max_speed(&self) -> f32 {
        self.p
            .vel
            .par_iter()
            .with_min_len(8192)
            .map(|v| v.length_squared())
            .reduce(|| 0.0, f32::max)
            .sqrt()
    }

    fn cause(&self, dt: f64) -> Cause {
        let courant = self
            .fluids
            .iter()
            .map(|f| f.speed_of_sound as f64 * dt / f.h as f64)
            .fold(0.0, f64::max);
        if courant > 1.1 {
            Cause::StepTooLargeForStiffness {
                milli_courant: (courant * 1000.0).min(u32::MAX as f64) as u32,
            }
        } else if (self.max_speed() as f64) * dt > self.h as f64 {
            Cause::StepTooLargeForSpeed
        } else if self.fluids.iter().any(|f| !f.clamp_pressure) {
            Cause::CohesiveAtHighStiffness
        } else {
            Cause::Unknown
        }
    }

    /// The step the solver would take now: the base step, or with `adaptive_step` the CFL step
    /// cfl·h/v_max capped by the base step, shortened so that no moving solid's wall travels
    /// more than [`timestep::WALL_TRAVEL`] spacings in it. Errors when it falls below
    /// `min_time_step`.
    pub fn next_time_step(&self) -> Result<f64, SimError> {
        let rule = &self.step_rule;
        let vmax = if rule.adaptive { self.max_speed() } else { 0.0 };
        let mut dt = rule.step(self.h, vmax);
        if let (Ok(step), false) = (dt, self.movers.is_empty()) {
            // No wall moves more than a fraction of a spacing in the step.
            let wall = self.movers.wall_speed(self.time, self.time + step);
            let spacing = self
                .fluids
                .iter()
                .map(|f| f.spacing)
                .fold(f32::MAX, f32::min);
            dt = rule.limit_wall(step, wall, spacing as f64);
        }
        dt.map_err(|dt| SimError::StepTooSmall {
            frame: self.frame + 1,
            time: self.time,
            dt,
            min: rule.min,
            speed: vmax,
            total: self.p.len(),
            cause: self.cause(dt),
        })
    }

    /// Advances to simulated time `t` seconds in steps no longer than [`Self::next_time_step`],
    /// the last ones shortened evenly so that `t` is hit exactly.
    pub fn advance_to(&mut self, t: f64) -> Result<(), SimError> {
        in_pool(|| {
            while self.time < t - 1e-12 {
                let dt = self.next_time_step()?;
                let (_, dt) = timestep::split(t - self.time, dt);
                self.step_dt(dt)?;
            }
            if self.time < t {
                self.time = t;
            }
            Ok(())
        })
    }

    /// Advances to the next output frame (time (frame + 1)/fps) and returns its index.
    pub fn advance_frame(&mut self) -> Result<u64, SimError> {
        let next = self.frame + 1;
        self.advance_to(next as f64 / self.fps)?;
        self.frame = next;
        Ok(next)
    }

    /// One step of length [`Self::next_time_step`]; returns it.
    pub fn step(&mut self) -> Result<f64, SimError> {
        in_pool(|| {
            let dt = self.next_time_step()?;
            self.step_dt(dt)?;
            Ok(dt)
        })
    }

    /// One prediction–relaxation step of `dt` seconds.
    pub fn step_dt(&mut self, dt: f64) -> Result<(), SimError> {
        in_pool(|| self.step_dt_here(dt))
    }

    /// Appends the particles that emitters and later bodies bring at the start of a step of
    /// `dt`; new particles take the next ids, so the order never depends on the threads.
    fn add_arrivals(&mut self, dt: f64) -> Result<(), SimError> {
        let Some(scene) = self.scene.as_deref() else {
            return Ok(());
        };
        let mut a = Arrived::default();
        self.arrivals
            .arrive(scene, self.time, dt, &self.p.pos, &mut a)
            .map_err(|e| SimError::Scene(format!("t = {:.6} s: {e}", self.time)))?;
        if a.pos.is_empty() {
            return Ok(());
        }
        self.p.append(&a.pos, &a.vel, &a.fluid);
        self.tension.fresh = false;
        if self.use_springs {
            self.springs.ensure_particles(self.p.pos.len());
        }
        Ok(())
    }

    pub(crate) fn arrival_state(&self) -> (&[u64], &[(usize, bool)]) {
        (&self.arrivals.emitted, &self.arrivals.later)
    }

    pub(crate) fn set_arrival_state(&mut self, emitted: Vec<u64>, inserted: Vec<bool>) {
        self.arrivals.emitted = emitted;
        for (l, done) in self.arrivals.later.iter_mut().zip(inserted) {
            l.1 = done;
        }
    }

    /// Removes the particles for which `remove(position, fluid)` holds. The survivors keep
    /// their order and are renumbered in increasing order of their ids (the same for any
    /// number of threads); their springs follow them.
    pub fn remove_where(&mut self, remove: impl Fn(Vec3, u16) -> bool) {
        let keep: Vec<bool> = (self.p.pos.iter().zip(&self.p.fluid))
            .map(|(&x, &f)| !remove(Vec3::from(x), f))
            .collect();
        let new_id = self.p.retain(|slot| keep[slot]);
        self.tension.fresh = false;
        if self.springs.lists().is_empty() {
            return;
        }
        let mut lists: Vec<Vec<Spring>> = vec![Vec::new(); self.p.len()];
        for (owner, list) in self.springs.lists().iter().enumerate() {
            let Some(&o) = new_id.get(owner).filter(|&&o| o != u32::MAX) else {
                continue;
            };
            lists[o as usize] = list
                .iter()
                .filter_map(|sp| {
                    let other = *new_id.get(sp.other as usize)?;
                    (other != u32::MAX).then_some(Spring {
                        other,
                        rest: sp.rest,
                    })
                })
                .collect();
        }
        self.springs.set_lists(lists);
    }

    /// Particles created so far by each emitter.
    pub fn emitted(&self) -> &[u64] {
        &self.arrivals.emitted
    }

    /// State of the solver's random stream (SplitMix64, kept in checkpoints for emitters):
    /// `Rng::new(state)` continues it; each draw advances it by the SplitMix64 increment.
    pub fn rng_state(&self) -> u64 {
        self.rng_state
    }

    // Internal access for the checkpoint module.
    pub(crate) fn state_parts(&self) -> StateView<'_> {
        StateView {
            frame: self.frame,
            time: self.time,
            steps: self.steps,
            rng: self.rng_state,
            solver: self,
        }
    }

    /// The last relaxation's densities and normals in id order, when the next step reads them.
    pub(crate) fn tension_state(&self) -> Option<(Vec<f32>, Vec<Vec3>)> {
        if !(self.tension.on && self.tension.fresh) {
            return None;
        }
        let t = &self.tension.normal;
        let slots = self.p.index_of.iter().map(|&i| i as usize);
        Some((
            slots.clone().map(|i| self.p.rho[i]).collect(),
            slots.map(|i| Vec3::new(t.x[i], t.y[i], t.z[i])).collect(),
        ))
    }

    /// Restores [`Self::tension_state`] after [`Self::restore`] (particles in id order).
    pub(crate) fn set_tension_state(&mut self, rho: Vec<f32>, normal: &[Vec3]) {
        if !self.tension.on || rho.len() != self.p.len() || normal.len() != rho.len() {
            return;
        }
        self.p.rho = rho;
        let t = &mut self.tension.normal;
        t.x = normal.iter().map(|n| n.x).collect();
        t.y = normal.iter().map(|n| n.y).collect();
        t.z = normal.iter().map(|n| n.z).collect();
        self.tension.fresh = true;
    }

    pub(crate) fn restore(
        &mut self,
        frame: u64,
        time: f64,
        steps: u64,
        rng: u64,
        particles: ParticleFrame,
        springs: Vec<Vec<Spring>>,
    ) {
        let n = particles.len();
        self.p = Particles::from_frame(&particles);
        self.tension.fresh = false;
        self.frame = frame;
        self.time = time;
        self.steps = steps;
        self.rng_state = rng;
        self.place_solids(time);
        self.springs.set_lists(springs);
        if self.use_springs {
            self.springs.ensure_particles(n);
        }
    }
}

/// Read-only view of the state a checkpoint stores.
pub(crate) struct StateView<'a> {
    pub frame: u64,
    pub time: f64,
    pub steps: u64,
    pub rng: u64,
    pub solver: &'a Solver,
}

/// Runs `f` on a worker of the current rayon pool (directly if already on one). A step starts
/// some forty parallel loops; started from a worker, each queues its tasks locally, while from
/// an outside thread each would hand its work to the pool and sleep until woken (a futex round
/// trip per loop, which at 10 000 particles cost more than many of the loops themselves).
fn in_pool<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    if rayon::current_thread_index().is_some() {
        f()
    } else {
        rayon::join(f, || ()).0
    }
}

/// Reorders `v` so that `v[k] = old v[perm[k]]`.
fn permute<T: Copy + Send + Sync + Default>(v: &mut Vec<T>, perm: &[u32], scratch: &mut Vec<T>) {
    resize_tight(scratch, v.len(), T::default());
    let src = &*v;
    scratch
        .par_iter_mut()
        .zip(perm.par_iter())
        .with_min_len(8192)
        .for_each(|(d, &p)| *d = src[p as usize]);
    std::mem::swap(v, scratch);
}
