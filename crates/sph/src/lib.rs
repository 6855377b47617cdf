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
//! - Performance. Each step's neighbour loops run four neighbours at a time over SoA copies of
//!   positions and velocities (`lanes`), evaluating every chunk of a cell's merged x-rows
//!   without branching on the distance test (those branches were mispredicted so often that
//!   35 % fewer instructions first bought only 10 % of wall time), Gauss–Seidel over 8 colour
//!   classes of 2h blocks (16 sweeps per step instead of 54). Instructions per step (callgrind,
//!   1 thread, bench scene 10k; before → after): early state 85.2 M → 61.9 M; the evolved state
//!   criterion mostly sees (400 steps in) 94.1 M → 76 M, and 16.8–18.5 → 11.2–12.0 ms on 1
//!   thread (more instructions than the branchy version's 66 M, but faster).
//!   Criterion on this 2-core machine in quiet windows between the other engineers' jobs
//!   (load average 1.7–2.1, two of which are the bench's own threads), old solver and new in
//!   the same quarter hour: `sph/step/dam_break/10k` 8.29 → 4.98–6.27 ms, `100k` 59.5 →
//!   40.3–52.7 ms, `1m` 699 → 449–558 ms over three runs (targets 4, 40, 450 ms: 1m and
//!   100k at the limit in the best run only, 10k not met); per particle-step 1m costs 1.08×
//!   100k (target ≤ 1.3×). Under load 3.5–4.6 the same pair read 15.7 → 13.5 ms, 137 → 87 ms,
//!   1.55 → 0.68 s. Memory (the
//!   bench's figure): 453 / 311 / 247 B per particle at 10k / 100k / 1m (boundary particles
//!   deeper than 1.5 h are dropped once their static densities are known). What remains is
//!   the candidate scan of the 3×3 rows (≈ 6× the neighbours within h) and the relaxation's
//!   two passes; halving it needs fewer candidates (e.g. rows cut to the particle's x-window,
//!   which needs cells sorted by x and a bound on the drift since the sort) or 8-lane SIMD.
//!   Tried and not kept: one flattened chunk list per cell (no change in mispredicts),
//!   viscosity with i's velocity fixed over its neighbours (no measurable gain).
//!   The SPlisHSPlasH DamBreakModel geometry (`scenes/splishsplash_dam_break.toml`, 32 768
//!   particles, 2.5 ms steps, 1 s simulated by the probe below), in quiet windows: 0.104–0.118
//!   simulated s per wall s (24.0–21.3 ms per step; the old solver between them: 0.091),
//!   mean density error ≤ 0.95 % in every frame (the largest single particle's compression
//!   reaches 22 % in the splash). Under load 3.5–4 it reads 0.06–0.07; earlier notes' 0.024–0.026
//!   were under load 5–8 (SPlisHSPlasH 2.19 itself, measured then, 0.0047).
//! - Run the throughput measurement with
//!   `cargo run --release -p liquidsim-sph --example probe -- scenes/splishsplash_dam_break.toml 25`.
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
