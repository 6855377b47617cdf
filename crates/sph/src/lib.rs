//! `liquidsim-sph`: the LiquidSim solver — viscoelastic SPH after Clavet, Beaudoin and Poulin
//! (2005), with the thesis' fixed boundary particles (Algorithm 2.1), wet-friction collisions and
//! springs (`../shared/design/SPEC.md` §1).
//!
//! - [`solver`]: the prediction–relaxation step (Clavet Algorithm 1), viscosity (Clavet
//!   Algorithm 5, thesis eqs. 2.10–2.11), double density relaxation (Clavet Algorithm 2, thesis
//!   eqs. 2.5–2.9), parallel Gauss–Seidel over 27 colour classes of cells;
//! - [`params`]: per-fluid parameters, stiffness from a speed of sound (SPEC §4), the two
//!   pressure regimes (`water`: P ≥ 0 and no near pressure; `cohesive`: Clavet's);
//! - `grid`: spatial hash with a parallel counting sort (SPEC §1.8);
//! - `boundary`: boundary particles with their own density and pressure and the symmetric pair
//!   displacement `dt²/2·[(P_i+P_b)(1−q)+(P_i^near+P_b^near)(1−q)²] r̂` (SPEC §1.3, §4);
//! - [`springs`]: springs with plasticity (Clavet Algorithms 3–4, thesis eqs. 2.12–2.15) in a
//!   sparse store;
//! - `collide`: collisions with zero restitution and wet friction (thesis eqs. 2.16–2.19);
//! - [`state`]: checkpoints;
//! - [`error`]: typed failures naming frame, time, particle count and likely cause.
//!
//! # Choices and measurements
//! - Particles are `f32` (`glam::Vec3A`), structure of arrays kept in cell order; ids are the
//!   initial frame's order and frames are written in id order ([`Solver::frame`]).
//! - Boundary lattice spacing: the fluid spacing (`simulation.boundary_spacing = 1`, the
//!   default), first layer s/2 inside the surface, ⌈2h/s⌉ layers. Chosen by the thesis'
//!   experiment (a column resting in a box, fluid number density within h of the walls against
//!   the interior), see `tests/rest.rs`: at s_b = s the wall/interior ratio is within a few
//!   percent of 1, while without boundary particles fluid clumps at the walls.
//! - Viscosity between two fluids uses the mean of their σ and β; springs the mean of their
//!   stiffness, plasticity and yield ratio.
//! - Friction also scales the step's tangential displacement, so μ = 1 sticks.
//! - Not yet: several interacting fluids' mass/diffusibility/repulsion terms (§1.7), emitters and
//!   insertion (§1.9), the plate's visibility rule for thin obstacles (§1.3).

pub mod boundary;
mod collide;
pub mod error;
mod grid;
pub mod params;
pub mod solver;
pub mod springs;
pub mod state;

pub use error::{Cause, SimError};
pub use params::{FluidParams, LatticeSums, lattice_sums};
pub use solver::{FrameStats, PhaseTimes, Solver};
pub use springs::{Spring, SpringStore};
