//! The prediction–relaxation step (Clavet et al. 2005, Algorithm 1; SPEC §1.1) over a structure
//! of arrays kept in cell order.
//!
//! One step of length dt:
//! 1. external forces: v += dt·g;
//! 2. neighbour search: cells of the predicted positions x + dt·v, counting sort, reorder;
//! 3. viscosity impulses (Clavet Algorithm 5, thesis eqs. 2.10–2.11), Gauss–Seidel by colour class;
//! 4. prediction: x_prev = x, x += dt·v;
//! 5. springs (Clavet Algorithms 3–4, thesis eqs. 2.12–2.15), when on;
//! 6. double density relaxation (Clavet Algorithm 2, thesis eqs. 2.5–2.9) with boundary particles
//!    (thesis Algorithm 2.1 with SPEC §4's symmetric rule), Gauss–Seidel by colour class;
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
//! The neighbour loops run over positions (and velocities) copied into a structure of arrays,
//! four neighbours at a time (`lanes`): a cell's neighbour ranges are its 3×3 rows of x-adjacent
//! cells, contiguous in memory; within a chunk of four the updates are Jacobi, between chunks
//! Gauss–Seidel.

use std::sync::Mutex;
use std::time::Instant;

use glam::{IVec3, Vec3, Vec3A, Vec4};
use liquidsim_scene::{Aabb, ParticleFrame, Scene, populate};
use rayon::prelude::*;

use crate::boundary::{Boundary, DEFAULT_BOUNDARY_SPACING};
use crate::collide::{Collider, collide_domain, collide_solid};
use crate::error::{Cause, SimError};
use crate::grid::{Colouring, Grid, SharedMut, cell_of};
use crate::lanes::{P4, Soa, SoaPtr, for_chunks, load_slice, sqrt4};
use crate::params::FluidParams;
use crate::springs::{Spring, SpringStore, plastic_update};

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

/// Up to 27 neighbour ranges of one fluid cell: fluid point ranges (merged where contiguous)
/// and boundary cells.
#[derive(Clone, Copy, Default)]
struct NbrCell {
    nf: u8,
    nb: u8,
    f: [[u32; 2]; 27],
    b: [u32; 27],
}

/// Four neighbours found in the first relaxation pass: the first index, the lanes in range,
/// 1 − q (0 for lanes at or beyond h), the distances and the vectors from i.
#[derive(Clone, Copy)]
struct Found4 {
    j: u32,
    valid: u32,
    om: Vec4,
    r: Vec4,
    d: P4,
}

impl Found4 {
    /// The unit vectors from i (0 where 1 − q is 0 or the points coincide); divided here, in
    /// the second pass, rather than for every chunk of the first.
    #[inline(always)]
    fn dir(&self) -> P4 {
        let m = self.om.cmpgt(Vec4::ZERO) & self.r.cmpgt(Vec4::ZERO);
        self.d
            .scale(Vec4::select(m, Vec4::ONE / self.r, Vec4::ZERO))
    }
}

/// Per-worker scratch buffers of the colour sweeps.
#[derive(Default)]
struct Scratch {
    fluid: Vec<Found4>,
    boundary: Vec<Found4>,
}

/// The viscoelastic SPH solver for one scene.
pub struct Solver {
    fluids: Vec<FluidParams>,
    h: f32,
    inv_h: f32,
    gravity: Vec3A,
    domain: Aabb,
    wall_friction: f32,
    colliders: Vec<Collider>,
    base_dt: f64,
    adaptive: bool,
    cfl: f64,
    min_dt: f64,
    fps: f64,
    use_springs: bool,
    use_relaxation: bool,
    use_viscosity: bool,
    // Particle state, in cell order.
    pos: Vec<Vec3A>,
    vel: Vec<Vec3A>,
    prev: Vec<Vec3A>,
    fluid: Vec<u16>,
    id: Vec<u32>,
    index_of: Vec<u32>,
    rho: Vec<f32>,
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
    b_flag: Vec<bool>,
    b_active: Vec<u32>,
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
}

impl Solver {
    /// A solver for `scene` starting from its initial bodies (frame 0).
    pub fn new(scene: &Scene) -> Result<Self, SimError> {
        let frame = populate::initial_frame(scene);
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
        let boundary = Boundary::build(scene, bs, h).map_err(SimError::Scene)?;
        let base_dt = sim.base_time_step();
        if base_dt.is_nan() || base_dt <= 0.0 || !base_dt.is_finite() {
            return Err(SimError::Scene(format!(
                "time step {base_dt} s must be positive"
            )));
        }
        let colliders = scene
            .solids
            .iter()
            .map(|s| Collider {
                shape: s.shape,
                friction: s.friction,
            })
            .collect();
        let n = frame.len();
        let nb = boundary.len();
        let mut springs = SpringStore::new();
        if sim.springs {
            springs.ensure_particles(n);
        }
        let bcells = boundary.grid.cells();
        Ok(Solver {
            fluids,
            h,
            inv_h: 1.0 / h,
            gravity: Vec3A::from(sim.gravity),
            domain: sim.domain,
            wall_friction: sim.wall_friction,
            colliders,
            base_dt,
            adaptive: sim.adaptive_step,
            cfl: sim.cfl,
            min_dt: sim.min_time_step,
            fps: sim.fps,
            use_springs: sim.springs,
            use_relaxation: sim.density_relaxation,
            use_viscosity: sim.viscosity,
            pos: frame.positions.iter().map(|&p| Vec3A::from(p)).collect(),
            vel: frame.velocities.iter().map(|&v| Vec3A::from(v)).collect(),
            prev: vec![Vec3A::ZERO; n],
            fluid: frame.fluid_ids.clone(),
            id: (0..n as u32).collect(),
            index_of: (0..n as u32).collect(),
            rho: vec![0.0; n],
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
            b_flag: vec![false; bcells],
            b_active: Vec::new(),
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
        })
    }

    /// Number of fluid particles.
    pub fn particle_count(&self) -> usize {
        self.pos.len()
    }

    /// Number of boundary particles.
    pub fn boundary_count(&self) -> usize {
        self.boundary.len()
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
        let n = self.pos.capacity();
        n * (16 * 3 + 2 + 4 + 4 + 4)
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
    }

    /// The current particles in id order, as an output frame.
    pub fn frame(&self) -> ParticleFrame {
        let n = self.pos.len();
        let mut f = ParticleFrame {
            frame: self.frame,
            time: self.time,
            positions: Vec::with_capacity(n),
            velocities: Vec::with_capacity(n),
            fluid_ids: Vec::with_capacity(n),
        };
        for &i in &self.index_of {
            let i = i as usize;
            f.positions.push(Vec3::from(self.pos[i]));
            f.velocities.push(Vec3::from(self.vel[i]));
            f.fluid_ids.push(self.fluid[i]);
        }
        f
    }

    /// Statistics of the current state (one row of `stats.csv`).
    pub fn stats(&self) -> FrameStats {
        let chunk = 8192;
        let parts: Vec<(f64, f64, f64, f64, f64)> = self
            .pos
            .par_chunks(chunk)
            .enumerate()
            .map(|(c, ps)| {
                let (mut err, mut emax, mut vmax, mut ke, mut xmax) =
                    (0f64, 0f64, 0f64, 0f64, f64::NEG_INFINITY);
                for (k, p) in ps.iter().enumerate() {
                    let i = c * chunk + k;
                    let fp = &self.fluids[self.fluid[i] as usize];
                    let e = ((self.rho[i] / fp.rest_density) as f64 - 1.0).max(0.0);
                    err += e;
                    emax = emax.max(e);
                    let v2 = self.vel[i].length_squared() as f64;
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
            particles: self.pos.len(),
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
        if !self.pos.is_empty() {
            s.mean_density_error /= self.pos.len() as f64;
        } else {
            s.leading_edge_x = 0.0;
        }
        s.max_speed = s.max_speed.sqrt();
        s
    }

    fn max_speed(&self) -> f32 {
        self.vel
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
        if !self.adaptive {
            return Ok(self.base_dt);
        }
        let vmax = self.max_speed();
        let dt = if vmax > 0.0 {
            (self.cfl * self.h as f64 / vmax as f64).min(self.base_dt)
        } else {
            self.base_dt
        };
        if dt < self.min_dt || !dt.is_finite() {
            return Err(SimError::StepTooSmall {
                frame: self.frame + 1,
                time: self.time,
                dt,
                min: self.min_dt,
                speed: vmax,
                total: self.pos.len(),
                cause: self.cause(dt),
            });
        }
        Ok(dt)
    }

    /// Advances to simulated time `t` seconds in steps no longer than [`Self::next_time_step`],
    /// the last ones shortened evenly so that `t` is hit exactly.
    pub fn advance_to(&mut self, t: f64) -> Result<(), SimError> {
        while self.time < t - 1e-12 {
            let dt = self.next_time_step()?;
            let remaining = t - self.time;
            let n = (remaining / dt - 1e-9).ceil().max(1.0);
            self.step_dt(remaining / n)?;
        }
        if self.time < t {
            self.time = t;
        }
        Ok(())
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
        let dt = self.next_time_step()?;
        self.step_dt(dt)?;
        Ok(dt)
    }

    /// One prediction–relaxation step of `dt` seconds.
    pub fn step_dt(&mut self, dt: f64) -> Result<(), SimError> {
        if self.pos.is_empty() {
            self.time += dt;
            self.steps += 1;
            return Ok(());
        }
        let dtf = dt as f32;
        let t0 = Instant::now();
        let g = self.gravity * dtf;
        self.vel
            .par_iter_mut()
            .with_min_len(4096)
            .for_each(|v| *v += g);
        let t1 = Instant::now();
        self.neighbour_search(dtf);
        let t2 = Instant::now();
        if self.use_viscosity && self.fluids.iter().any(|f| f.sigma > 0.0 || f.beta > 0.0) {
            self.sp.fill_from(&self.pos);
            self.sv.fill_from(&self.vel);
            self.viscosity(dtf);
            self.sv.write_to(&mut self.vel);
        }
        let t3 = Instant::now();
        self.prev.clone_from(&self.pos);
        self.pos
            .par_iter_mut()
            .zip(self.vel.par_iter())
            .with_min_len(4096)
            .for_each(|(x, v)| *x += *v * dtf);
        let t4 = Instant::now();
        if self.use_springs {
            self.springs_step(dtf);
        }
        let t5 = Instant::now();
        if self.use_relaxation {
            self.sp.fill_from(&self.pos);
            self.boundary_pressures();
            self.relax(dtf);
            self.sp.write_to(&mut self.pos);
        }
        let t6 = Instant::now();
        let escaped = self.collide(dtf);
        self.time += dt;
        self.steps += 1;
        let bad = self
            .pos
            .par_iter()
            .zip(self.vel.par_iter())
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
        let total = self.pos.len();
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

    /// Mean compression and the count of particles compressed beyond the limit.
    fn density_error(&self) -> (f64, usize) {
        let chunk = 8192;
        let parts: Vec<(f64, usize)> = self
            .rho
            .par_chunks(chunk)
            .enumerate()
            .map(|(c, r)| {
                let mut s = 0f64;
                let mut k = 0usize;
                for (o, &rho) in r.iter().enumerate() {
                    let fp = &self.fluids[self.fluid[c * chunk + o] as usize];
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
        (s / self.rho.len().max(1) as f64, k)
    }

    /// Builds the grid on the predicted positions, reorders the particle arrays into cell order
    /// and gathers each cell's neighbour ranges.
    fn neighbour_search(&mut self, dt: f32) {
        let inv_h = self.inv_h;
        let n = self.pos.len();
        self.coords.resize(n, IVec3::ZERO);
        self.coords
            .par_iter_mut()
            .zip(self.pos.par_iter().zip(self.vel.par_iter()))
            .with_min_len(4096)
            .for_each(|(c, (p, v))| *c = cell_of(*p + *v * dt, inv_h));
        self.grid
            .build(&self.coords, Some(&self.index_of), &mut self.perm);
        let perm = &self.perm;
        permute(&mut self.pos, perm, &mut self.scratch3);
        permute(&mut self.vel, perm, &mut self.scratch3);
        permute(&mut self.fluid, perm, &mut self.scratch_u16);
        permute(&mut self.id, perm, &mut self.scratch_u32);
        let idx = SharedMut(self.index_of.as_mut_ptr());
        self.id
            .par_iter()
            .enumerate()
            .with_min_len(8192)
            .for_each(|(k, &id)| {
                // SAFETY: `id` is a permutation of 0..n, so every slot is written once.
                unsafe { *idx.at(id as usize) = k as u32 };
            });
        self.rho.resize(n, 0.0);
        self.colours.build(&self.grid);
        let cells = self.grid.cells();
        if self.use_springs {
            self.slot_cell.resize(n, 0);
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
        self.nbr.resize(cells, NbrCell::default());
        let grid = &self.grid;
        let bgrid = &self.boundary.grid;
        let has_boundary = self.boundary.len() > 0;
        self.nbr
            .par_iter_mut()
            .enumerate()
            .with_min_len(64)
            .for_each(|(cell, nc)| {
                let c = grid.cell_coord[cell];
                let mut nf = 0usize;
                let mut nb = 0usize;
                for dz in -1..=1 {
                    for dy in -1..=1 {
                        let (mut pf, mut pb) = (None, None);
                        for dx in -1..=1 {
                            let cc = c + IVec3::new(dx, dy, dz);
                            pf = grid.find_after(pf, cc);
                            if let Some(k) = pf {
                                let (s, e) = grid.range(k);
                                nc.f[nf] = [s, e];
                                nf += 1;
                            }
                            if has_boundary {
                                pb = bgrid.find_after(pb, cc);
                                if let Some(k) = pb {
                                    nc.b[nb] = k;
                                    nb += 1;
                                }
                            }
                        }
                    }
                }
                // Merge contiguous ranges (x-neighbours are adjacent in the dense case).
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
                nc.nf = if nf == 0 { 0 } else { (m + 1) as u8 };
                nc.nb = nb as u8;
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

    /// Viscosity impulses (thesis eqs. 2.10–2.11), each pair once, Gauss–Seidel by colour class
    /// (Jacobi within a chunk of four neighbours). Reads and writes `sp`/`sv`.
    fn viscosity(&mut self, dt: f32) {
        let h2v = Vec4::splat(self.h * self.h);
        let inv_h = self.inv_h;
        let half_dt = 0.5 * dt;
        let far = Vec3A::new(2.0 * self.h, 0.0, 0.0);
        let fluid = &self.fluid;
        let fluids = &self.fluids;
        let grid = &self.grid;
        let nbr = &self.nbr;
        let pos = self.sp.ptr();
        let vel = self.sv.ptr();
        let single = fluids.len() == 1;
        let rev = self.steps % 2 == 1;
        Self::sweep(&self.colours, &mut self.pool, rev, |cell, _| {
            let nc = &nbr[cell as usize];
            let ranges = &nc.f[..nc.nf as usize];
            let (s, e) = grid.range(cell);
            for k in 0..e - s {
                let i = if rev { e - 1 - k } else { s + k };
                let iu = i as usize;
                // SAFETY (all accesses below): positions are only read during this sweep; the
                // colour classes make this cell's 3×3×3 block (i and every j) exclusive to this
                // task for velocities.
                let pi = unsafe { pos.get(iu) };
                let p4 = P4::splat(pi);
                let mut vi = unsafe { vel.get(iu) };
                let fi = &fluids[fluid[iu] as usize];
                for_chunks!(ranges, i + 1, u32::MAX, |j, valid| {
                    let d = unsafe { pos.load4(j, valid, pi + far) }.sub(p4);
                    let r2 = d.dot(d);
                    // Coincident points (r² = 0) fall out below: their w is 0.
                    let close = r2.cmplt(h2v);
                    if !close.any() {
                        continue;
                    }
                    // Approaching pairs only; the sign test needs no square root.
                    let w = P4::splat(vi)
                        .sub(unsafe { vel.load4(j, valid, Vec3A::ZERO) })
                        .dot(d);
                    // Not branching on `m` again: whether an approaching pair is among the
                    // close ones is too random to predict; masked lanes add zero.
                    let m = close & w.cmpgt(Vec4::ZERO);
                    let rl = sqrt4(r2);
                    let inv = Vec4::select(m, Vec4::ONE / rl, Vec4::ZERO);
                    let u = w * inv;
                    let (sigma, beta) = if single {
                        (Vec4::splat(fi.sigma), Vec4::splat(fi.beta))
                    } else {
                        let (mut sg, mut bt) = ([fi.sigma; 4], [fi.beta; 4]);
                        for k in 0..4 {
                            if valid >> k & 1 != 0 {
                                let fj = &fluids[fluid[j + k] as usize];
                                sg[k] = 0.5 * (fi.sigma + fj.sigma);
                                bt[k] = 0.5 * (fi.beta + fj.beta);
                            }
                        }
                        (Vec4::from_array(sg), Vec4::from_array(bt))
                    };
                    let om = Vec4::ONE - rl * inv_h;
                    let imp = d.scale(inv * (half_dt * om * (sigma * u + beta * u * u)));
                    unsafe { vel.add4(j, valid, imp) };
                    vi -= imp.sum();
                });
                unsafe { vel.set(iu, vi) };
            }
        });
    }

    /// Spring plasticity (Clavet Algorithm 4) then spring displacements (Algorithm 3).
    fn springs_step(&mut self, dt: f32) {
        let h = self.h;
        let h2 = h * h;
        let n = self.pos.len();
        self.springs.ensure_particles(n);
        {
            let pos = &self.pos;
            let id = &self.id;
            let index_of = &self.index_of;
            let fluid = &self.fluid;
            let fluids = &self.fluids;
            let nbr = &self.nbr;
            let slot_cell = &self.slot_cell;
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
                            if r2 >= h2 {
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
            let i = self.index_of[owner] as usize;
            let ki = self.fluids[self.fluid[i] as usize].spring_stiffness;
            for s in list {
                let Some(&j) = self.index_of.get(s.other as usize) else {
                    continue;
                };
                let j = j as usize;
                let kj = self.fluids[self.fluid[j] as usize].spring_stiffness;
                let d = self.pos[j] - self.pos[i];
                let rl = d.length();
                if rl <= 0.0 {
                    continue;
                }
                let k = 0.5 * (ki + kj);
                let dd = d * (dt2 * k * (1.0 - s.rest * inv_h) * (s.rest - rl) / rl * 0.5);
                self.pos[i] -= dd;
                self.pos[j] += dd;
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
                let f = &mut self.b_flag[b as usize];
                if !*f {
                    *f = true;
                    self.b_active.push(b);
                }
            }
        }
        self.b_active.sort_unstable();
        let h2v = Vec4::splat(self.h * self.h);
        let inv_h = self.inv_h;
        let far = Vec3A::new(2.0 * self.h, 0.0, 0.0);
        let bd = &self.boundary;
        let grid = &self.grid;
        let pos = self.sp.ptr();
        let fluid = &self.fluid;
        let fluids = &self.fluids;
        // Near density matters only for cohesive fluids (water's near pressure is 0).
        let near = fluids.iter().any(|f| !f.clamp_pressure);
        let single = fluids.len() == 1;
        let bp = SharedMut(self.b_p.as_mut_ptr());
        let bpn = SharedMut(self.b_pn.as_mut_ptr());
        self.b_active.par_iter().with_min_len(16).for_each(|&bc| {
            let c = bd.grid.cell_coord[bc as usize];
            let mut ranges = [[0u32; 2]; 27];
            let mut nr = 0;
            for dz in -1..=1 {
                for dy in -1..=1 {
                    for dx in -1..=1 {
                        if let Some(k) = grid.find(c + IVec3::new(dx, dy, dz)) {
                            let (s, e) = grid.range(k);
                            if nr > 0 && ranges[nr - 1][1] == s {
                                ranges[nr - 1][1] = e;
                            } else {
                                ranges[nr] = [s, e];
                                nr += 1;
                            }
                        }
                    }
                }
            }
            let (s, e) = bd.grid.range(bc);
            for b in s as usize..e as usize {
                let pb = bd.pos[b];
                let p4 = P4::splat(pb);
                let (mut rho4, mut rhon4) = (Vec4::ZERO, Vec4::ZERO);
                let mut nearest = (f32::MAX, 0u16);
                for_chunks!(&ranges[..nr], 0, u32::MAX, |j, valid| {
                    // SAFETY: fluid positions are only read in this phase.
                    let d = unsafe { pos.load4(j, valid, pb + far) }.sub(p4);
                    let r2 = d.dot(d);
                    let close = r2.cmplt(h2v);
                    // Branch-free, as in the relaxation: chunks without a close lane add zero.
                    let om = Vec4::select(close, Vec4::ONE - sqrt4(r2) * inv_h, Vec4::ZERO);
                    rho4 += om * om;
                    if near {
                        rhon4 += om * om * om;
                    }
                    if !single && close.any() {
                        let (bits, r2) = (close.bitmask(), r2.to_array());
                        for k in 0..4 {
                            if bits >> k & 1 != 0 && r2[k] < nearest.0 {
                                nearest = (r2[k], fluid[j + k]);
                            }
                        }
                    }
                });
                let rho = bd.static_rho[b] + rho4.element_sum();
                let rhon = bd.static_rho_near[b] + rhon4.element_sum();
                let (p, pn) = fluids[nearest.1 as usize].pressures(rho, rhon);
                // SAFETY: boundary cells in `b_active` are distinct, so their point ranges
                // are disjoint.
                unsafe {
                    *bp.at(b) = p;
                    *bpn.at(b) = pn;
                }
            }
        });
        for &b in &self.b_active {
            self.b_flag[b as usize] = false;
        }
    }

    /// Double density relaxation (Clavet Algorithm 2, thesis eqs. 2.5–2.9) with boundary
    /// particles, Gauss–Seidel by colour class, on `sp`.
    fn relax(&mut self, dt: f32) {
        let h2v = Vec4::splat(self.h * self.h);
        let inv_h = self.inv_h;
        let half = Vec4::splat(0.5 * dt * dt);
        let far = Vec3A::new(2.0 * self.h, 0.0, 0.0);
        let grid = &self.grid;
        let nbr = &self.nbr;
        let fluid = &self.fluid;
        let fluids = &self.fluids;
        // Near density matters only for cohesive fluids (water's near pressure is 0).
        let near = fluids.iter().any(|f| !f.clamp_pressure);
        let bd = &self.boundary;
        let bpos = bd.soa_ptr();
        let b_p = &self.b_p;
        let b_pn = &self.b_pn;
        let pos = self.sp.ptr();
        let rho_out = SharedMut(self.rho.as_mut_ptr());
        let rev = self.steps % 2 == 1;
        Self::sweep(&self.colours, &mut self.pool, rev, |cell, sc| {
            let nc = &nbr[cell as usize];
            let ranges = &nc.f[..nc.nf as usize];
            let mut branges = [[0u32; 2]; 27];
            let mut nbr_ = 0;
            for &bc in &nc.b[..nc.nb as usize] {
                let (s, e) = bd.grid.range(bc);
                if nbr_ > 0 && branges[nbr_ - 1][1] == s {
                    branges[nbr_ - 1][1] = e;
                } else {
                    branges[nbr_] = [s, e];
                    nbr_ += 1;
                }
            }
            let branges = &branges[..nbr_];
            let slots = |r: &[[u32; 2]]| r.iter().map(|r| (r[1] - r[0]) as usize / 4 + 1).sum();
            sc.fluid.clear();
            sc.fluid.reserve(slots(ranges));
            sc.boundary.clear();
            sc.boundary.reserve(slots(branges));
            let (s, e) = grid.range(cell);
            for k in 0..e - s {
                let i = if rev { e - 1 - k } else { s + k };
                let iu = i as usize;
                // SAFETY (all fluid accesses below): the colour classes make this cell's 3×3×3
                // block, which holds i and every j, exclusive to this task; boundary positions
                // are never written.
                let pi = unsafe { pos.get(iu) };
                let p4 = P4::splat(pi);
                let (mut rho4, mut rhon4) = (Vec4::ZERO, Vec4::ZERO);
                // Branch-free: the test whether a chunk has a close lane is too random to
                // predict, so every chunk is evaluated and kept only if it has one.
                let mut scan = |src: SoaPtr, j: usize, valid: u32, out: &mut Vec<Found4>| {
                    let d = unsafe { src.load4(j, valid, pi + far) }.sub(p4);
                    let r2 = d.dot(d);
                    let close = r2.cmplt(h2v);
                    let rl = sqrt4(r2);
                    let om = Vec4::select(close, Vec4::ONE - rl * inv_h, Vec4::ZERO);
                    let om2 = om * om;
                    rho4 += om2;
                    if near {
                        rhon4 += om2 * om;
                    }
                    let len = out.len();
                    debug_assert!(len < out.capacity());
                    // SAFETY: the cell reserved a slot for every chunk of its ranges.
                    unsafe {
                        out.as_mut_ptr().add(len).write(Found4 {
                            j: j as u32,
                            valid,
                            om,
                            r: rl,
                            d,
                        });
                        out.set_len(len + close.any() as usize);
                    }
                };
                sc.fluid.clear();
                sc.boundary.clear();
                for_chunks!(ranges, 0, i, |j, valid| {
                    scan(pos, j, valid, &mut sc.fluid);
                });
                for_chunks!(branges, 0, u32::MAX, |j, valid| {
                    scan(bpos, j, valid, &mut sc.boundary);
                });
                let rho = rho4.element_sum();
                let rhon = rhon4.element_sum();
                let (p, pn) = fluids[fluid[iu] as usize].pressures(rho, rhon);
                let (pv, pnv) = (Vec4::splat(p), Vec4::splat(pn));
                let mut dx = P4::splat(Vec3A::ZERO);
                if p != 0.0 || pn != 0.0 {
                    for f in &sc.fluid {
                        let dd = f.dir().scale(half * f.om * (pv + pnv * f.om));
                        unsafe { pos.add4(f.j as usize, f.valid, dd) };
                        dx += dd;
                    }
                }
                for f in &sc.boundary {
                    let (j, valid) = (f.j as usize, f.valid);
                    // Walls push and never pull: a cohesive fluid's negative pressure is its
                    // surface tension, and letting it act on boundary particles glues the
                    // fluid to every wall (a falling blob spreads into a film). Water's
                    // pressures are never negative, so this changes nothing for it.
                    let pb = (pv + load_slice(b_p, j, valid)).max(Vec4::ZERO);
                    let pbn = pnv + load_slice(b_pn, j, valid);
                    dx += f.dir().scale(half * f.om * (pb + pbn * f.om));
                }
                unsafe {
                    pos.set(iu, pi - dx.sum());
                    *rho_out.at(iu) = rho;
                }
            }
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
        let fluid = &self.fluid;
        let escape = ESCAPE_DEPTH_IN_H * self.h;
        let eps = 1e-3 * self.h;
        self.pos
            .par_iter_mut()
            .zip(self.vel.par_iter_mut())
            .zip(self.prev.par_iter())
            .enumerate()
            .with_min_len(2048)
            .map(|(i, ((x, v), xp))| {
                *v = (*x - *xp) * inv_dt;
                let mu_f = fluids[fluid[i] as usize].friction;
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
        self.pos = particles
            .positions
            .iter()
            .map(|&p| Vec3A::from(p))
            .collect();
        self.vel = particles
            .velocities
            .iter()
            .map(|&v| Vec3A::from(v))
            .collect();
        self.fluid = particles.fluid_ids;
        self.prev = vec![Vec3A::ZERO; n];
        self.id = (0..n as u32).collect();
        self.index_of = (0..n as u32).collect();
        self.rho = vec![0.0; n];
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

/// Reorders `v` so that `v[k] = old v[perm[k]]`.
fn permute<T: Copy + Send + Sync + Default>(v: &mut Vec<T>, perm: &[u32], scratch: &mut Vec<T>) {
    scratch.resize(v.len(), T::default());
    let src = &*v;
    scratch
        .par_iter_mut()
        .zip(perm.par_iter())
        .with_min_len(8192)
        .for_each(|(d, &p)| *d = src[p as usize]);
    std::mem::swap(v, scratch);
}
