//! `liquidsim-sph`: the LiquidSim solver — viscoelastic SPH after Clavet, Beaudoin and Poulin
//! (2005), with the thesis' fixed boundary particles (Algorithm 2.1), wet-friction collisions and
//! springs (`../shared/design/SPEC.md` §1).
//!
//! - [`solver`]: the prediction–relaxation step (Clavet Algorithm 1), viscosity (Clavet
//!   Algorithm 5, thesis eqs. 2.10–2.11), double density relaxation (Clavet Algorithm 2, thesis
//!   eqs. 2.5–2.9), parallel Gauss–Seidel over 8 colour classes of 2h blocks of cells, four
//!   neighbours at a time over a structure of arrays;
//! - [`params`]: per-fluid parameters, stiffness from a speed of sound (SPEC §4), the two
//!   pressure regimes (`water`: P ≥ 0 and no near pressure; `cohesive`: Clavet's);
//! - `grid`: spatial hash with a parallel counting sort (SPEC §1.8);
//! - `boundary`: boundary particles with their own density and pressure and the symmetric pair
//!   displacement `dt²/2·[(P_i+P_b)(1−q)+(P_i^near+P_b^near)(1−q)²] r̂` (SPEC §1.3, §4);
//! - [`springs`]: springs with plasticity (Clavet Algorithms 3–4, thesis eqs. 2.12–2.15) in a
//!   sparse store;
//! - `collide`: collisions with zero restitution and wet friction (thesis eqs. 2.16–2.19);
//! - [`state`](crate::state): checkpoints;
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
//! - Performance (2-core machine shared with four other builds, load average 5–8, so wall
//!   times are inflated 2–4× and vary run to run): `sph/step/dam_break/10k` 15.7–29.7 ms,
//!   `100k` 266–400 ms, `1m` 3.03 s per step (targets 4, 40, 450 ms: not met); 242 B per
//!   particle at 1 M including the boundary particles (498 B at 10 k, where the walls hold 8×
//!   more boundary than fluid particles). The SPlisHSPlasH DamBreakModel geometry
//!   (`scenes/splishsplash_dam_break.toml`, 32 768 particles, 2.5 ms steps) ran at 0.024–0.026
//!   simulated s per wall s using 22.6 s of CPU per simulated second (≈ 0.088 extrapolated to two
//!   idle cores with perfect scaling — an estimate, not a measurement), mean density error ≤ 0.84 %; SPlisHSPlasH 2.19 itself, measured in the same session,
//!   ran at 0.0047 (150 s of CPU). Per particle-step the relaxation and viscosity
//!   kernels dominate (≈ 55 % and 35 %), their per-neighbour work more than the candidate scan;
//!   a structure-of-arrays candidate filter and per-cell local copies were tried and measured
//!   slower (copy cost not amortised over ~8 particles per cell).
//! - Run the throughput measurement with
//!   `cargo run --release -p liquidsim-sph --example probe -- scenes/splishsplash_dam_break.toml 25`.
//! - Not yet: several interacting fluids' mass/diffusibility/repulsion terms (§1.7), emitters and
//!   insertion (§1.9), the plate's visibility rule for thin obstacles (§1.3).

#![warn(missing_docs)]

pub mod boundary;
mod collide;
pub mod error;
mod grid;
mod lanes;
pub mod params;
pub mod solver;
pub mod springs;
pub mod state;

pub use error::{Cause, SimError};
pub use params::{FluidParams, LatticeSums, lattice_sums};
pub use solver::{FrameStats, PhaseTimes, Solver};
pub use springs::{Spring, SpringStore};
