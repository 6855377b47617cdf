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
use crate::collide::{Collider, collide_domain, collide_solid};
use crate::emit::{self, Arrivals, Arrived};
use crate::error::{Cause, SimError};
use crate::grid::{Colouring, Grid, SharedMut, cell_of};
use crate::kernels::{
    BoundaryCtx, NbrCell, RelaxCtx, Scratch, TensionLanes, TensionRelax, ViscosityCtx,
    wide_available,
};
use crate::lanes::Soa;
use crate::pairs::PairTable;
use crate::params::FluidParams;
use crate::particles::{Particles, resize_tight};
use crate::plates::Plates;
use crate::springs::{Spring, SpringStore, plastic_update};
use crate::tension::{self, PrepareCtx, Tension};
use crate::timestep::{self, StepRule};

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
    /// Per cell, whether its 3×3×3 neighbourhood holds more than one fluid (kept only when the
    /// pair table is not trivial).
    mixed: Vec<bool>,
    /// Each particle's mass, in cell order (kept only when the pair table is not trivial).
    mass: Vec<f32>,
    /// Surface tension and adhesion (off unless a fluid has surface tension).
    tension: Tension,
    /// Thin plates, and per cell whether it is within reach of one.
    plates: Plates,
    near_plate: Vec<bool>,
    h: f32,
    inv_h: f32,
    gravity: Vec3A,
    domain: Aabb,
    wall_friction: f32,
    colliders: Vec<Collider>,
    base_dt: f64,
    step_rule: StepRule,
    fps: f64,
    use_springs: bool,
    use_relaxation: bool,
    use_viscosity: bool,
    /// The fluid particles, in cell order.
    p: Particles,
    /// Positions and velocities as structures of arrays during the colour sweeps.
    sp: Soa,
    sv: Soa,
    springs: SpringStore,
    time: f64,
    steps: u64,
    frame: u64,
    rng_state: u64,
    // Boundary particles.
    boundary: Boundary,
    b_p: Vec<f32>,
    b_pn: Vec<f32>,
    /// Each boundary particle's mass: its nearest fluid's (fluids of different mass only).
    b_m: Vec<f32>,
    /// Per boundary cell, its place in `b_active` (`u32::MAX` when not active).
    b_slot: Vec<u32>,
    /// The boundary cells within one cell of fluid, in increasing order.
    b_active: Vec<u32>,
    /// The fluid cells around active boundary cell `b_active[k]` are
    /// `b_fluid[b_fluid_start[k]..b_fluid_start[k + 1]]`, in (z, y, x) order.
    b_fluid_start: Vec<u32>,
    b_fluid: Vec<u32>,
    // Scratch.
    grid: Grid,
    coords: Vec<IVec3>,
    perm: Vec<u32>,
    slot_cell: Vec<u32>,
    colours: Colouring,
    pool: Vec<Mutex<Scratch>>,
    nbr: Vec<NbrCell>,
    scratch3: Vec<Vec3A>,
    scratch_u32: Vec<u32>,
    scratch_u16: Vec<u16>,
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
        let boundary = Boundary::build(scene, bs, h, &plates).map_err(SimError::Scene)?;
        let base_dt = sim.base_time_step();
        if base_dt.is_nan() || base_dt <= 0.0 || !base_dt.is_finite() {
            return Err(SimError::Scene(format!(
                "time step {base_dt} s must be positive"
            )));
        }
        let colliders = scene.solids.iter().map(|s| Collider::new(s, h)).collect();
        let n = frame.len();
        let nb = boundary.len();
        let mut springs = SpringStore::new();
        if sim.springs {
            springs.ensure_particles(n);
        }
        let bcells = boundary.grid.cells();
        if let Some(p) = emit::problems(scene).first() {
            return Err(SimError::Scene(format!("{}: {}", p.key, p.message)));
        }
        let arrivals = Arrivals::new(scene);
        let pairs = PairTable::new(&fluids);
        let tension = Tension::new(&fluids, &pairs, h, bs);
        Ok(Solver {
            tension,
            b_m: if pairs.is_trivial() {
                Vec::new()
            } else {
                vec![1.0; nb]
            },
            pairs,
            mixed: Vec::new(),
            mass: Vec::new(),
            plates,
            near_plate: Vec::new(),
            fluids,
            h,
            inv_h: 1.0 / h,
            gravity: Vec3A::from(sim.gravity),
            domain: sim.domain,
            wall_friction: sim.wall_friction,
            colliders,
            base_dt,
            step_rule: StepRule::new(sim),
            fps: sim.fps,
            use_springs: sim.springs,
            use_relaxation: sim.density_relaxation,
            use_viscosity: sim.viscosity,
            p: Particles::from_frame(frame),
            sp: Soa::default(),
            sv: Soa::default(),
            springs,
            time: frame.time,
            steps: 0,
            frame: frame.frame,
            rng_state: sim.seed,
            boundary,
            b_p: vec![0.0; nb],
            b_pn: vec![0.0; nb],
            b_slot: vec![u32::MAX; bcells],
            b_active: Vec::new(),
            b_fluid_start: Vec::new(),
            b_fluid: Vec::new(),
            grid: Grid::default(),
            coords: Vec::new(),
            perm: Vec::new(),
            slot_cell: Vec::new(),
            colours: Colouring::default(),
            pool: Vec::new(),
            nbr: Vec::new(),
            scratch3: Vec::new(),
            scratch_u32: Vec::new(),
            scratch_u16: Vec::new(),
            times: PhaseTimes::default(),
            wide: wide_available(),
            scene: (!arrivals.is_empty()).then(|| Box::new(scene.clone())),
            arrivals,
        })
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
            + self.coords.capacity() * 12
            + self.perm.capacity() * 4
            + self.scratch3.capacity() * 16
            + self.scratch_u32.capacity() * 4
            + self.scratch_u16.capacity() * 2
            + self.nbr.capacity() * std::mem::size_of::<NbrCell>()
            + self.grid.heap_bytes()
            + self.colours.heap_bytes()
            + self.sp.heap_bytes()
            + self.sv.heap_bytes()
            + self.boundary.grid.heap_bytes()
            + self.boundary.len() * (16 + 12 + 4 * 4)
            + self.springs.heap_bytes()
            + self.mass.capacity() * 4
            + self.mixed.capacity()
            + self.b_m.capacity() * 4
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
    /// cfl·h/v_max capped by the base step. Errors when it falls below `min_time_step`.
    pub fn next_time_step(&self) -> Result<f64, SimError> {
        let rule = &self.step_rule;
        let vmax = if rule.adaptive { self.max_speed() } else { 0.0 };
        rule.step(self.h, vmax)
            .map_err(|dt| SimError::StepTooSmall {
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

    /// [`Self::step_dt`] on the calling thread.
    fn step_dt_here(&mut self, dt: f64) -> Result<(), SimError> {
        if !self.arrivals.is_empty() {
            self.add_arrivals(dt)?;
        }
        if self.p.is_empty() {
            self.time += dt;
            self.steps += 1;
            return Ok(());
        }
        let dtf = dt as f32;
        let t0 = Instant::now();
        let g = self.gravity * dtf;
        self.p
            .vel
            .par_iter_mut()
            .with_min_len(4096)
            .for_each(|v| *v += g);
        let t1 = Instant::now();
        self.neighbour_search(dtf);
        let t2 = Instant::now();
        // Viscosity impulses and surface forces, one sweep over the pairs (the phase times
        // count both as viscosity).
        let viscous =
            self.use_viscosity && self.fluids.iter().any(|f| f.sigma > 0.0 || f.beta > 0.0);
        if viscous || self.tension.on {
            self.sp.fill_from(&self.p.pos);
            self.sv.fill_from(&self.p.vel);
            if self.tension.on && !self.tension.fresh {
                self.surface_tension_prepare();
            }
            self.viscosity(dtf, viscous);
            self.sv.write_to(&mut self.p.vel);
        }
        let t3 = Instant::now();
        self.p.prev.clone_from(&self.p.pos);
        self.p
            .pos
            .par_iter_mut()
            .zip(self.p.vel.par_iter())
            .with_min_len(4096)
            .for_each(|(x, v)| *x += *v * dtf);
        let t4 = Instant::now();
        if self.use_springs {
            self.springs_step(dtf);
        }
        let t5 = Instant::now();
        if self.use_relaxation {
            self.sp.fill_from(&self.p.pos);
            self.boundary_pressures();
            self.relax(dtf);
            self.sp.write_to(&mut self.p.pos);
            // Its densities and normals serve the next step's surface forces.
            self.tension.fresh = self.tension.on;
        }
        let t6 = Instant::now();
        let escaped = self.collide(dtf);
        self.time += dt;
        self.steps += 1;
        let bad = self
            .p
            .pos
            .par_iter()
            .zip(self.p.vel.par_iter())
            .with_min_len(8192)
            .filter(|(p, v)| !p.is_finite() || !v.is_finite())
            .count();
        let t7 = Instant::now();
        self.times.external += (t1 - t0).as_secs_f64() + (t4 - t3).as_secs_f64();
        self.times.neighbours += (t2 - t1).as_secs_f64();
        self.times.viscosity += (t3 - t2).as_secs_f64();
        self.times.springs += (t5 - t4).as_secs_f64();
        self.times.relaxation += (t6 - t5).as_secs_f64();
        self.times.collisions += (t7 - t6).as_secs_f64();
        let total = self.p.pos.len();
        if bad > 0 {
            return Err(SimError::NonFinite {
                frame: self.frame + 1,
                time: self.time,
                count: bad,
                total,
                cause: self.cause(dt),
            });
        }
        if escaped > 0 {
            return Err(SimError::Escaped {
                frame: self.frame + 1,
                time: self.time,
                count: escaped,
                total,
                depth: ESCAPE_DEPTH_IN_H * self.h,
                cause: self.cause(dt),
            });
        }
        if self.use_relaxation {
            let stats = self.density_error();
            if stats.0 > DENSITY_ERROR_LIMIT {
                return Err(SimError::DensityExploded {
                    frame: self.frame + 1,
                    time: self.time,
                    error: stats.0 * 100.0,
                    limit: DENSITY_ERROR_LIMIT * 100.0,
                    count: stats.1,
                    total,
                    cause: self.cause(dt),
                });
            }
        }
        Ok(())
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

    /// Mean compression and the count of particles compressed beyond the limit.
    fn density_error(&self) -> (f64, usize) {
        let chunk = 8192;
        let parts: Vec<(f64, usize)> = self
            .p
            .rho
            .par_chunks(chunk)
            .enumerate()
            .map(|(c, r)| {
                let mut s = 0f64;
                let mut k = 0usize;
                for (o, &rho) in r.iter().enumerate() {
                    let fp = &self.fluids[self.p.fluid[c * chunk + o] as usize];
                    let e = ((rho / fp.rest_density) as f64 - 1.0).max(0.0);
                    s += e;
                    k += (e > DENSITY_ERROR_LIMIT) as usize;
                }
                (s, k)
            })
            .collect();
        let (s, k) = parts
            .into_iter()
            .fold((0.0, 0), |(a, b), (c, d)| (a + c, b + d));
        (s / self.p.rho.len().max(1) as f64, k)
    }

    /// Builds the grid on the predicted positions, reorders the particle arrays into cell order
    /// and gathers each cell's neighbour ranges.
    fn neighbour_search(&mut self, dt: f32) {
        let inv_h = self.inv_h;
        let n = self.p.pos.len();
        resize_tight(&mut self.coords, n, IVec3::ZERO);
        self.coords
            .par_iter_mut()
            .zip(self.p.pos.par_iter().zip(self.p.vel.par_iter()))
            .with_min_len(4096)
            .for_each(|(c, (p, v))| *c = cell_of(*p + *v * dt, inv_h));
        self.grid
            .build(&self.coords, Some(&self.p.index_of), &mut self.perm);
        let perm = &self.perm;
        permute(&mut self.p.pos, perm, &mut self.scratch3);
        permute(&mut self.p.vel, perm, &mut self.scratch3);
        permute(&mut self.p.fluid, perm, &mut self.scratch_u16);
        permute(&mut self.p.id, perm, &mut self.scratch_u32);
        if self.tension.on {
            // The last relaxation's densities and normals follow their particles.
            self.tension.reorder(perm, &self.p.fluid, &self.p.rho);
        }
        let idx = SharedMut(self.p.index_of.as_mut_ptr());
        self.p
            .id
            .par_iter()
            .enumerate()
            .with_min_len(8192)
            .for_each(|(k, &id)| {
                // SAFETY: `id` is a permutation of 0..n, so every slot is written once.
                unsafe { *idx.at(id as usize) = k as u32 };
            });
        resize_tight(&mut self.p.rho, n, 0.0);
        self.colours.build(&self.grid);
        let cells = self.grid.cells();
        if self.use_springs {
            resize_tight(&mut self.slot_cell, n, 0);
            let sc = SharedMut(self.slot_cell.as_mut_ptr());
            let grid = &self.grid;
            (0..cells as u32)
                .into_par_iter()
                .with_min_len(256)
                .for_each(|c| {
                    let (s, e) = grid.range(c);
                    for k in s..e {
                        // SAFETY: cell ranges are disjoint.
                        unsafe { *sc.at(k as usize) = c };
                    }
                });
        }
        self.neighbour_cells();
        if !self.pairs.is_trivial() {
            self.mark_mixed_cells();
            let (fluids, fluid) = (&self.fluids, &self.p.fluid);
            self.mass.clear();
            self.mass
                .extend(fluid.iter().map(|&f| fluids[f as usize].mass));
        }
        if !self.plates.is_empty() {
            let (plates, h) = (&self.plates, self.h);
            self.near_plate.clear();
            self.near_plate
                .extend(self.grid.cell_coord.iter().map(|&c| plates.near_cell(c, h)));
        }
    }

    /// Marks the cells whose neighbour ranges hold particles of more than one fluid.
    fn mark_mixed_cells(&mut self) {
        resize_tight(&mut self.mixed, self.grid.cells(), false);
        let (nbr, fluid) = (&self.nbr, &self.p.fluid);
        self.mixed
            .par_iter_mut()
            .zip(nbr.par_iter())
            .with_min_len(256)
            .for_each(|(mixed, nc)| {
                let mut ranges = nc.f[..nc.nf as usize].iter();
                let first = ranges
                    .clone()
                    .find(|r| r[1] > r[0])
                    .map_or(0, |r| fluid[r[0] as usize]);
                *mixed = ranges.any(|r| {
                    fluid[r[0] as usize..r[1] as usize]
                        .iter()
                        .any(|&f| f != first)
                });
            });
    }

    /// Each cell's neighbour ranges: fluid point ranges merged where contiguous, boundary cells.
    fn neighbour_cells(&mut self) {
        let cells = self.grid.cells();
        resize_tight(&mut self.nbr, cells, NbrCell::default());
        let grid = &self.grid;
        let bgrid = &self.boundary.grid;
        let has_boundary = self.boundary.len() > 0;
        // Cells in runs of 64; within a run, a cell that follows its x-neighbour takes two
        // thirds of its 3×3 rows of cells from it and looks up only the new column.
        const RUN: usize = 64;
        self.nbr
            .par_chunks_mut(RUN)
            .enumerate()
            .for_each(|(run, ncs)| {
                // Cell indices of the 3×3 rows, `NONE` where a cell is empty.
                const NONE: u32 = u32::MAX;
                let some = |k: u32| (k != NONE).then_some(k);
                let mut rows_f = [[NONE; 3]; 9];
                let mut rows_b = [[NONE; 3]; 9];
                let mut prev: Option<IVec3> = None;
                for (o, nc) in ncs.iter_mut().enumerate() {
                    let c = grid.cell_coord[run * RUN + o];
                    let shift = prev == Some(c - IVec3::X);
                    prev = Some(c);
                    for (r, (rf, rb)) in rows_f.iter_mut().zip(rows_b.iter_mut()).enumerate() {
                        let (dy, dz) = (r as i32 % 3 - 1, r as i32 / 3 - 1);
                        if shift {
                            let cc = c + IVec3::new(1, dy, dz);
                            let kf = grid.find_after(some(rf[2]), cc).unwrap_or(NONE);
                            *rf = [rf[1], rf[2], kf];
                            if has_boundary {
                                let kb = bgrid.find_after(some(rb[2]), cc).unwrap_or(NONE);
                                *rb = [rb[1], rb[2], kb];
                            }
                        } else {
                            let (mut pf, mut pb) = (None, None);
                            for dx in -1..=1 {
                                let cc = c + IVec3::new(dx, dy, dz);
                                pf = grid.find_after(pf, cc);
                                rf[(dx + 1) as usize] = pf.unwrap_or(NONE);
                                if has_boundary {
                                    pb = bgrid.find_after(pb, cc);
                                    rb[(dx + 1) as usize] = pb.unwrap_or(NONE);
                                }
                            }
                        }
                    }
                    // Fluid ranges merged on the fly where contiguous (x-neighbours are
                    // adjacent in the dense case); rows come in increasing order unless the
                    // hash wraps, and only then are they sorted and merged again (the same
                    // maximal runs either way).
                    let (mut nf, mut nb) = (0usize, 0usize);
                    let mut ordered = true;
                    for (rf, rb) in rows_f.iter().zip(&rows_b) {
                        for &k in rf {
                            if k == NONE {
                                continue;
                            }
                            let (s, e) = grid.range(k);
                            if nf > 0 && nc.f[nf - 1][1] == s {
                                nc.f[nf - 1][1] = e;
                            } else {
                                ordered &= nf == 0 || nc.f[nf - 1][1] < s;
                                nc.f[nf] = [s, e];
                                nf += 1;
                            }
                        }
                        for &k in rb {
                            if k != NONE {
                                nc.b[nb] = k;
                                nb += 1;
                            }
                        }
                    }
                    if !ordered {
                        let f = &mut nc.f[..nf];
                        f.sort_unstable_by_key(|r| r[0]);
                        let mut m = 0usize;
                        for k in 1..nf {
                            if f[k][0] == f[m][1] {
                                f[m][1] = f[k][1];
                            } else {
                                m += 1;
                                f[m] = f[k];
                            }
                        }
                        nf = m + 1;
                    }
                    nc.nf = nf as u8;
                    nc.nb = nb as u8;
                }
            });
    }

    /// Runs `work(cell, rev)` over all cells, colour class by colour class, in parallel over
    /// the blocks of a class, cells of a block in order. `work` may touch only particles of the
    /// cell's 3×3×3 neighbourhood. With `rev` classes, cells and (by `work`) particles go in
    /// reverse order: alternating it step by step (symmetric Gauss–Seidel) keeps the order of
    /// the in-place updates from drifting the fluid in one direction.
    fn sweep<F>(colours: &Colouring, pool: &mut Vec<Mutex<Scratch>>, rev: bool, work: F)
    where
        F: Fn(u32, &mut Scratch) + Sync,
    {
        let threads = rayon::current_num_threads().max(1);
        if pool.len() < threads {
            pool.resize_with(threads, Default::default);
        }
        let pool = &*pool;
        for c in 0..8 {
            let c = if rev { 7 - c } else { c };
            let (b0, b1) = (colours.class[c] as usize, colours.class[c + 1] as usize);
            if b0 == b1 {
                continue;
            }
            (b0..b1).into_par_iter().for_each(|b| {
                let k = rayon::current_thread_index().unwrap_or(0) % pool.len();
                // A worker runs one block at a time, so the lock is never contended; a
                // poisoned lock only means an earlier panic, and the scratch is reset anyway.
                let mut sc = pool[k].lock().unwrap_or_else(|e| e.into_inner());
                let (s, e) = (colours.blocks[b] as usize, colours.blocks[b + 1] as usize);
                let cells = &colours.cells[s..e];
                if rev {
                    cells.iter().rev().for_each(|&cell| work(cell, &mut sc));
                } else {
                    cells.iter().for_each(|&cell| work(cell, &mut sc));
                }
            });
        }
    }

    /// The surface forces' densities and normals when the last relaxation's are not at hand
    /// (`tension`: the first step, and after particles came or went). Reads `sp`.
    fn surface_tension_prepare(&mut self) {
        let ctx = PrepareCtx {
            h2: self.h * self.h,
            inv_h: self.inv_h,
            grid: &self.grid,
            nbr: &self.nbr,
            fluid: &self.p.fluid,
            pos: self.sp.ptr(),
            bgrid: &self.boundary.grid,
            bpos: self.boundary.soa_ptr(),
            plates: (!self.plates.is_empty()).then_some(&self.plates),
            near_plate: &self.near_plate,
            wide: self.wide,
        };
        tension::prepare(&mut self.tension, &ctx);
    }

    /// Viscosity impulses (thesis eqs. 2.10–2.11), each pair once, Gauss–Seidel by colour class
    /// (Jacobi within a chunk of eight neighbours), with the surface forces' pair terms when
    /// on (`viscous` false: those alone). Reads and writes `sp`/`sv`.
    fn viscosity(&mut self, dt: f32, viscous: bool) {
        let ctx = ViscosityCtx {
            h2: self.h * self.h,
            inv_h: self.inv_h,
            half_dt: 0.5 * dt,
            grid: &self.grid,
            nbr: &self.nbr,
            fluid: &self.p.fluid,
            fluids: &self.fluids,
            pos: self.sp.ptr(),
            vel: self.sv.ptr(),
            rev: self.steps % 2 == 1,
            wide: self.wide,
            uniform: self
                .fluids
                .iter()
                .all(|f| f.sigma == self.fluids[0].sigma && f.beta == self.fluids[0].beta),
            plates: (!self.plates.is_empty()).then_some(&self.plates),
            near_plate: &self.near_plate,
            tension: self.tension.on.then(|| TensionLanes {
                rho: &self.tension.rho,
                normal: self.tension.normal.ptr_const(),
                dt,
                pairs: &self.pairs,
                uniform: self.tension.uniform,
                viscous,
            }),
        };
        // SAFETY: the sweep gives each task an exclusive 3×3×3 neighbourhood; positions are
        // only read.
        Self::sweep(&self.colours, &mut self.pool, ctx.rev, |cell, sc| unsafe {
            ctx.cell(cell, sc)
        });
    }

    /// Spring plasticity (Clavet Algorithm 4) then spring displacements (Algorithm 3).
    fn springs_step(&mut self, dt: f32) {
        let h = self.h;
        let h2 = h * h;
        let n = self.p.pos.len();
        self.springs.ensure_particles(n);
        {
            let pos = &self.p.pos;
            let id = &self.p.id;
            let index_of = &self.p.index_of;
            let fluid = &self.p.fluid;
            let fluids = &self.fluids;
            let nbr = &self.nbr;
            let slot_cell = &self.slot_cell;
            let plates = &self.plates;
            self.springs
                .lists_mut()
                .par_iter_mut()
                .enumerate()
                .with_min_len(256)
                .for_each(|(owner, list)| {
                    let Some(&i) = index_of.get(owner) else {
                        return;
                    };
                    let i = i as usize;
                    let fi = &fluids[fluid[i] as usize];
                    if fi.spring_stiffness <= 0.0 && fi.plasticity <= 0.0 {
                        return;
                    }
                    let cell = slot_cell[i];
                    let pi = pos[i];
                    let nc = &nbr[cell as usize];
                    for r in &nc.f[..nc.nf as usize] {
                        for j in r[0] as usize..r[1] as usize {
                            let other = id[j];
                            if other <= owner as u32 {
                                continue;
                            }
                            let r2 = (pos[j] - pi).length_squared();
                            if r2 >= h2 || plates.hidden(pi, pos[j]) {
                                continue;
                            }
                            let rl = r2.sqrt();
                            let k = match list.binary_search_by_key(&other, |s| s.other) {
                                Ok(k) => k,
                                Err(k) => {
                                    list.insert(k, Spring { other, rest: h });
                                    k
                                }
                            };
                            let fj = &fluids[fluid[j] as usize];
                            let alpha = 0.5 * (fi.plasticity + fj.plasticity);
                            let gamma = 0.5 * (fi.yield_ratio + fj.yield_ratio);
                            list[k].rest = plastic_update(list[k].rest, rl, dt, alpha, gamma);
                        }
                    }
                });
        }
        self.springs.remove_longer_than(h);
        // Displacements: sequential in (owner id, partner id) order, applied in place.
        let dt2 = dt * dt;
        let inv_h = self.inv_h;
        for (owner, list) in self.springs.lists().iter().enumerate() {
            if list.is_empty() {
                continue;
            }
            let i = self.p.index_of[owner] as usize;
            let ki = self.fluids[self.p.fluid[i] as usize].spring_stiffness;
            for s in list {
                let Some(&j) = self.p.index_of.get(s.other as usize) else {
                    continue;
                };
                let j = j as usize;
                let kj = self.fluids[self.p.fluid[j] as usize].spring_stiffness;
                let d = self.p.pos[j] - self.p.pos[i];
                let rl = d.length();
                if rl <= 0.0 {
                    continue;
                }
                let k = 0.5 * (ki + kj);
                let dd = d * (dt2 * k * (1.0 - s.rest * inv_h) * (s.rest - rl) / rl * 0.5);
                self.p.pos[i] -= dd;
                self.p.pos[j] += dd;
            }
        }
    }

    /// Density and pressure of every boundary particle near fluid (static part + fluid part).
    fn boundary_pressures(&mut self) {
        if self.boundary.len() == 0 {
            return;
        }
        self.b_active.clear();
        for nc in &self.nbr {
            for &b in &nc.b[..nc.nb as usize] {
                let slot = &mut self.b_slot[b as usize];
                if *slot == u32::MAX {
                    *slot = 0;
                    self.b_active.push(b);
                }
            }
        }
        self.b_active.sort_unstable();
        // The fluid cells around each active boundary cell: those whose lists name it (the
        // relation is symmetric), gathered in cell order and put in (z, y, x) order, which is
        // the order a search of the 3×3×3 cells around it would find them in.
        self.b_fluid_start.clear();
        self.b_fluid_start.resize(self.b_active.len() + 1, 0);
        for (k, &b) in self.b_active.iter().enumerate() {
            self.b_slot[b as usize] = k as u32;
        }
        for nc in &self.nbr {
            for &b in &nc.b[..nc.nb as usize] {
                self.b_fluid_start[self.b_slot[b as usize] as usize + 1] += 1;
            }
        }
        for k in 0..self.b_active.len() {
            self.b_fluid_start[k + 1] += self.b_fluid_start[k];
        }
        self.b_fluid
            .resize(self.b_fluid_start[self.b_active.len()] as usize, 0);
        self.scratch_u32.clear();
        self.scratch_u32
            .extend_from_slice(&self.b_fluid_start[..self.b_active.len()]);
        for (c, nc) in self.nbr.iter().enumerate() {
            for &b in &nc.b[..nc.nb as usize] {
                let at = &mut self.scratch_u32[self.b_slot[b as usize] as usize];
                self.b_fluid[*at as usize] = c as u32;
                *at += 1;
            }
        }
        // Cell order is (z, y, x) order unless the hash wraps.
        let zyx = |&c: &u32| {
            let p = self.grid.cell_coord[c as usize];
            (p.z, p.y, p.x)
        };
        for w in self.b_fluid_start.windows(2) {
            let cells = &mut self.b_fluid[w[0] as usize..w[1] as usize];
            if !cells.is_sorted_by_key(zyx) {
                cells.sort_unstable_by_key(zyx);
            }
        }
        let ctx = BoundaryCtx {
            h2: self.h * self.h,
            inv_h: self.inv_h,
            // Near density matters only for cohesive fluids (water's near pressure is 0).
            near: self.fluids.iter().any(|f| !f.clamp_pressure),
            bd: &self.boundary,
            grid: &self.grid,
            pos: self.sp.ptr(),
            fluid: &self.p.fluid,
            fluids: &self.fluids,
            bp: SharedMut(self.b_p.as_mut_ptr()),
            bpn: SharedMut(self.b_pn.as_mut_ptr()),
            wide: self.wide,
            masses: !self.pairs.is_trivial(),
            bm: SharedMut(self.b_m.as_mut_ptr()),
            mass: &self.mass,
            plates: (!self.plates.is_empty()).then_some(&self.plates),
        };
        let (start, around) = (&self.b_fluid_start, &self.b_fluid);
        self.b_active
            .par_iter()
            .enumerate()
            .with_min_len(16)
            // SAFETY: boundary cells in `b_active` are distinct; fluid positions are only
            // read in this phase.
            .for_each_init(Default::default, |bufs, (k, &bc)| unsafe {
                let cells = &around[start[k] as usize..start[k + 1] as usize];
                ctx.cell(bc, cells, bufs)
            });
        for &b in &self.b_active {
            self.b_slot[b as usize] = u32::MAX;
        }
    }

    /// Double density relaxation (Clavet Algorithm 2, thesis eqs. 2.5–2.9) with boundary
    /// particles, Gauss–Seidel by colour class, on `sp`.
    fn relax(&mut self, dt: f32) {
        if self.tension.on {
            self.tension.set_step(dt);
            for a in [
                &mut self.tension.normal.x,
                &mut self.tension.normal.y,
                &mut self.tension.normal.z,
            ] {
                resize_tight(a, self.p.pos.len(), 0.0);
            }
        }
        let bd = &self.boundary;
        let ctx = RelaxCtx {
            h2: self.h * self.h,
            inv_h: self.inv_h,
            half: 0.5 * dt * dt,
            // Near density matters only for cohesive fluids (water's near pressure is 0).
            near: self.fluids.iter().any(|f| !f.clamp_pressure),
            grid: &self.grid,
            nbr: &self.nbr,
            fluid: &self.p.fluid,
            fluids: &self.fluids,
            bd,
            bpos: bd.soa_ptr(),
            b_p: &self.b_p,
            b_pn: &self.b_pn,
            b_m: &self.b_m,
            pos: self.sp.ptr(),
            rho_out: SharedMut(self.p.rho.as_mut_ptr()),
            rev: self.steps % 2 == 1,
            wide: self.wide,
            pairs: (!self.pairs.is_trivial()).then_some(&self.pairs),
            mixed: &self.mixed,
            plates: (!self.plates.is_empty()).then_some(&self.plates),
            near_plate: &self.near_plate,
            normal_out: self.tension.on.then(|| TensionRelax {
                normal: self.tension.normal.ptr(),
                scale: &self.tension.normal_scale,
                adhesion: &self.tension.adhesion_dt2,
            }),
        };
        // SAFETY: the sweep gives each task an exclusive 3×3×3 neighbourhood.
        Self::sweep(&self.colours, &mut self.pool, ctx.rev, |cell, sc| unsafe {
            ctx.cell(cell, sc)
        });
    }

    /// Velocity from the position change, then collisions; returns the number of escaped
    /// particles.
    fn collide(&mut self, dt: f32) -> usize {
        let inv_dt = 1.0 / dt;
        let domain = self.domain;
        let wall_mu = self.wall_friction;
        let colliders = &self.colliders;
        let fluids = &self.fluids;
        let fluid = &self.p.fluid;
        let plates = &self.plates;
        let plate_colliders: Vec<&Collider> = colliders
            .iter()
            .filter(|c| matches!(c.shape, liquidsim_scene::Shape::Plate { .. }))
            .collect();
        let escape = ESCAPE_DEPTH_IN_H * self.h;
        let eps = 1e-3 * self.h;
        self.p
            .pos
            .par_iter_mut()
            .zip(self.p.vel.par_iter_mut())
            .zip(self.p.prev.par_iter())
            .enumerate()
            .with_min_len(2048)
            .map(|(i, ((x, v), xp))| {
                *v = (*x - *xp) * inv_dt;
                let mu_f = fluids[fluid[i] as usize].friction;
                // A step through a thin plate ends on the face it started from.
                for (p, c) in plates.iter().zip(plate_colliders.iter()) {
                    if p.crossing(*xp, *x).is_some() {
                        let side = p.height(*xp).signum();
                        let n = p.normal() * side;
                        let depth = p.half_thickness - p.height(*x) * side;
                        crate::collide::contact(x, v, n, depth.max(0.0), mu_f * c.friction, dt);
                    }
                }
                for c in colliders {
                    collide_solid(x, v, c, mu_f * c.friction, dt, eps);
                }
                let depth = collide_domain(x, v, &domain, mu_f * wall_mu, dt);
                (depth > escape) as usize
            })
            .sum()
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
