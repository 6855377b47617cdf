//! `liquidsim-sph`: the LiquidSim solver — viscoelastic SPH after Clavet, Beaudoin and Poulin
//! (2005), with the thesis' fixed boundary particles (Algorithm 2.1), wet-friction collisions and
//! springs (`../shared/design/SPEC.md` §1).
//!
//! - [`solver`]: the prediction–relaxation step (Clavet Algorithm 1), viscosity (Clavet
//!   Algorithm 5, thesis eqs. 2.10–2.11), double density relaxation (Clavet Algorithm 2, thesis
//!   eqs. 2.5–2.9), parallel Gauss–Seidel over 8 colour classes of 2h blocks of cells, eight
//!   neighbours at a time over a structure of arrays (`kernels`, `lanes`: AVX2 chosen at run
//!   time, a portable path with the same results);
//! - [`params`]: per-fluid parameters, stiffness from a speed of sound (SPEC §4), the two
//!   pressure regimes (`water`: P ≥ 0 and no near pressure; `cohesive`: Clavet's);
//! - `grid`: spatial hash with a parallel counting sort (SPEC §1.8);
//! - `boundary`: boundary particles with their own density and pressure and the symmetric pair
//!   displacement `dt²/2·[(P_i+P_b)(1−q)+(P_i^near+P_b^near)(1−q)²] r̂` (SPEC §1.3, §4);
//! - [`springs`]: springs with plasticity (Clavet Algorithms 3–4, thesis eqs. 2.12–2.15) in a
//!   sparse store;
//! - `collide`: collisions with zero restitution and wet friction (thesis eqs. 2.16–2.19);
//! - [`state`] — checkpoints;
//! - [`error`]: typed failures naming frame, time, particle count and likely cause.
//!
//! # Choices and measurements
//! - Particles are `f32` (`glam::Vec3A`), structure of arrays kept in cell order; ids are the
//!   initial frame's order and frames are written in id order ([`Solver::frame`]).
//! - Boundary lattice spacing: the fluid spacing (`simulation.boundary_spacing = 1`, the
//!   default), first layer s/2 inside the surface, ⌈2h/s⌉ layers. Chosen by the thesis'
//!   experiment (`tests/rest.rs`, `boundary_spacing_experiment`): a 12 × 20 × 8 cm column
//!   (s = 1 cm) resting 1 s in a closed box; "height" is 2·mean(y) against the initial 20 cm,
//!   "wall" the fluid number density within 2 s of the side walls against the interior:
//!
//!   | h/s | s_b/s | density error | height | wall  |
//!   |-----|-------|---------------|--------|-------|
//!   | 2   | 0.8   | unstable      |        |       |
//!   | 2   | 0.9   | 0.18 %        | 1.301  | 0.678 |
//!   | 2   | 1.0   | 0.14 %        | 0.968  | 0.931 |
//!   | 2   | 1.1   | 0.16 %        | 0.832  | 1.152 |
//!   | 2.5 | 0.9   | 0.18 %        | 1.394  | 0.958 |
//!   | 2.5 | 1.0   | 0.15 %        | 0.997  | 1.000 |
//!   | 2.5 | 1.1   | 0.19 %        | 0.845  | 1.365 |
//!
//!   A denser lattice lifts the fluid off the walls (gap), a sparser one lets it clump; s_b = s
//!   is the only value that does neither. Without boundary particles the wall ratio is 1.99 and
//!   the column settles to 0.61 of its height (the thesis' clumping). At h = 2 s the disordered
//!   fluid settles 3 % below the lattice volume (as SPEC §4 measured); h = 2.5 s keeps it to
//!   0.3 % at twice the neighbour count.
//! - Viscosity between two fluids uses the mean of their σ and β; springs the mean of their
//!   stiffness, plasticity and yield ratio.
//! - Friction also scales the step's tangential displacement, so μ = 1 sticks.
//! - Performance. Each step's neighbour loops (`kernels`) run eight neighbours at a time over
//!   SoA copies of positions and velocities (`lanes`): AVX2 chosen at run time, and a portable
//!   path (two glam `Vec4`) doing the same IEEE operations in the same order, so both give the
//!   same bytes (`tests/determinism.rs`). A cell's chunks of eight (start, lane mask) are
//!   listed once for all its particles; tail lanes are masked loads and stores, not filled.
//!   Every chunk of a cell's merged x-rows is evaluated without branching on the distance test
//!   in the relaxation and the boundary pass (the viscosity keeps its branch: branch-free was
//!   slower there). Gauss–Seidel over 8 colour classes of 2h blocks (16 sweeps per step). A
//!   step runs on a rayon worker, so its ~40 parallel loops queue tasks locally instead of
//!   each waking the pool from the caller's thread. Water (no near pressure) and one fluid get
//!   their own copies of the loops without the near and per-lane fluid terms.
//!   Instructions per step (callgrind, 1 thread, `examples/step.rs` on the bench scene 400
//!   steps in): 10k 72.8 M → 34.5 M; 100k (100 steps in, about where criterion sees it)
//!   623 M → 303 M. At 10k a fluid particle scans 24 chunks of fluid candidates (165 lanes, 30
//!   within h) and 5 of boundary ones per relaxation; the boundary pass (39 k boundary
//!   particles against 9 k fluid) is 8 % of the step, the grid, sort and cell lists 14 %.
//!   Why 10k lags: 23 % more instructions per particle than 100k before (20 % now; the
//!   boundary's larger share), and per-step costs that do not shrink with N: the forty loops'
//!   hand-offs from the caller's thread (removing them took 15–25 % off a 10k step on 2
//!   threads under load) and the 16 colour barriers with few blocks per class. Criterion (this session, the machine loaded by other jobs,
//!   load average 3.7–7.5; the old solver's binary run in the same minutes): 10k 13.0–22.9 →
//!   7.8–11.7 ms, 100k 141–172 → 64–112 ms, 1m 0.80–1.60 → 1.17–1.30 s with 2 threads; with
//!   1 thread 19.5 → 10.5 ms, 165 → 56 ms, 1.53 → 0.69 s. Under that load one thread beat
//!   two (a descheduled thread stalls every colour barrier), so these figures say little
//!   about the targets (4, 40, 450 ms); the quiet-window figures of the previous solver were
//!   6.8 / 49 / 508 ms. Memory is unchanged (453 / 311 / 247 B per particle).
//!   Tried and not kept: full (unmasked) loads and stores for full chunks (a branch per
//!   chunk: slower), the viscosity branch-free (slower), i's velocity fixed over its
//!   neighbours (no gain: the viscosity is not bound by that dependency). Not tried yet:
//!   cells sorted by x with rows cut to the particle's x-window (≈ a third fewer chunks; the
//!   relaxation needs a drift bound and a fallback), fewer barriers at small N (one sweep of
//!   the 8 classes per task when the grid is small), a cheaper portable path (its tails are
//!   scalar: about twice the AVX2 time).
//!   The SPlisHSPlasH DamBreakModel geometry (`scenes/splishsplash_dam_break.toml`, 32 768
//!   particles, 2.5 ms steps, 1 s simulated by the probe below), with the previous
//!   (four-lane) solver in quiet windows: 0.104–0.118
//!   simulated s per wall s (24.0–21.3 ms per step; the old solver between them: 0.091),
//!   mean density error ≤ 0.95 % in every frame (the largest single particle's compression
//!   reaches 22 % in the splash). Under load 3.5–4 it reads 0.06–0.07; earlier notes' 0.024–0.026
//!   were under load 5–8 (SPlisHSPlasH 2.19 itself, measured then, 0.0047).
//! - Run the throughput measurement with
//!   `cargo run --release -p liquidsim-sph --example probe -- scenes/splishsplash_dam_break.toml 25`,
//!   and one bench step with `--example step -- 1e4 400 50 /tmp/warm.state` (wall and CPU
//!   time per step, phase split and a checksum of the state; `SPH_PORTABLE=1` for the
//!   portable kernels; the checkpoint file spares callgrind the warm-up steps).
//! - Not yet: several interacting fluids' mass/diffusibility/repulsion terms (§1.7), emitters and
//!   insertion (§1.9), the plate's visibility rule for thin obstacles (§1.3).

#![warn(missing_docs)]

pub mod boundary;
mod collide;
pub mod error;
mod grid;
mod kernels;
mod lanes;
pub mod params;
pub mod solver;
pub mod springs;
pub mod state;

pub use error::{Cause, SimError};
pub use params::{FluidParams, LatticeSums, lattice_sums};
pub use solver::{FrameStats, PhaseTimes, Solver};
pub use springs::{Spring, SpringStore};
