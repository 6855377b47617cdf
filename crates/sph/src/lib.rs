//! `liquidsim-sph`: the LiquidSim solver — viscoelastic SPH after Clavet, Beaudoin and Poulin
//! (2005) with the thesis' fixed boundary particles, wet-friction collisions, springs with
//! plasticity, several interacting fluids, emitters and thin plates, in SI units. The algorithms,
//! with the thesis' equation numbers and the measurements behind each choice, are written up in
//! `docs/solver.md`; this page says how to use the crate.
//!
//! # Example
//! A small block of water in a closed box, stepped a few times:
//!
//! ```
//! use std::path::Path;
//! use liquidsim_sph::Solver;
//!
//! let scene = liquidsim_scene::parse_scene(
//!     r#"
//! [simulation]
//! time_step = 0.0005
//! fps = 50
//! domain = { min = [0, 0, 0], max = [0.1, 0.1, 0.1] }
//!
//! [[fluids]]
//! name = "water"
//! spacing = 0.01
//!
//! [[bodies]]
//! fluid = "water"
//! shape = { kind = "box", min = [0, 0, 0], max = [0.05, 0.05, 0.05] }
//! "#,
//!     Path::new("example.toml"),
//! )?;
//! let mut solver = Solver::new(&scene)?;
//! assert_eq!(solver.particle_count(), 125);
//! for _ in 0..5 {
//!     solver.step()?;
//! }
//! let stats = solver.stats();
//! assert!(stats.max_speed < 1.0 && stats.mean_density_error < 0.05);
//! // Output frames list the particles in id order (the initial frame's order).
//! assert_eq!(solver.frame().positions.len(), 125);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # Using the solver
//! - [`Solver::new`] builds a solver from a validated scene (`liquidsim_scene::load_scene` or
//!   `parse_scene`) and its initial bodies; [`Solver::from_frame`] starts from a given frame.
//! - [`Solver::advance_frame`] steps to the next output frame (time (frame + 1)/fps), cutting the
//!   stretch into equal steps of the time-step rule ([`timestep`]); [`Solver::step`] takes one
//!   step. [`Solver::frame`] is the current state as a particle frame, [`Solver::stats`] one row
//!   of `stats.csv`.
//! - [`Solver::state_bytes`] and [`Solver::load_state`] save and load checkpoints ([`state`]); a
//!   resumed run equals an uninterrupted one byte for byte.
//! - A step that fails returns a [`SimError`] naming the frame, the time, the particles affected
//!   and the likely [`Cause`].
//! - [`scope`] says which scene settings the solver refuses or ignores (`liquidsim check` asks
//!   it too).
//!
//! Results are the same bytes for any number of rayon threads, and with or without the AVX2
//! kernels (`docs/solver.md` §12).
//!
//! # Modules
//! - [`solver`]: the prediction–relaxation step (`docs/solver.md` §2), one function per phase
//!   (§2.1): viscosity (§5), double
//!   density relaxation (§3), parallel Gauss–Seidel by colour classes (§12), eight neighbours at
//!   a time (`kernels`, `lanes`);
//! - [`params`]: per-fluid parameters, the pressure regimes and the stiffness from a speed of
//!   sound (§4);
//! - `grid`: the neighbour search, a spatial hash with a parallel counting sort (§12);
//! - [`boundary`]: the boundary particles with their own densities and pressures (§8), each
//!   knowing the solid it lines and its velocity;
//! - `moving`: solids on scripted paths, placed at each step's end time (§16);
//! - `workspace`: the buffers each step rebuilds (grid, neighbour ranges, colour classes);
//! - [`springs`]: springs with plasticity in a sparse store (§6);
//! - `collide`: collisions with zero restitution and wet friction (§7);
//! - `plates`: thin plates (§9);
//! - [`pairs`]: the fluid–fluid table of several fluids (§10);
//! - [`tension`]: surface tension and adhesion (Akinci et al. 2013; `docs/surface_tension.md`);
//! - [`emit`]: emitters and bodies inserted later (§13);
//! - [`timestep`]: the time-step rule (§11);
//! - [`state`]: checkpoints (§14); [`error`]: typed failures (§14);
//! - [`scope`]: what a scene may ask of the solver;
//! - [`solver::control`]: live changes of the tunable settings between steps, and single steps
//!   ([`Solver::retune`], [`Solver::step_in_frame`]);
//! - `particles`: the particle store (structure of arrays in cell order, ids, deterministic
//!   append and removal).
//!
//! Measured speed, and how to measure it (`examples/probe.rs`, `examples/step.rs`):
//! `docs/performance.md` ("Solver log").

#![warn(missing_docs)]

pub mod boundary;
mod collide;
pub mod emit;
pub mod error;
mod grid;
mod kernels;
mod lanes;
mod moving;
pub mod pairs;
pub mod params;
mod particles;
mod plates;
pub mod scope;
pub mod solver;
pub mod springs;
pub mod state;
pub mod tension;
pub mod timestep;
mod workspace;

pub use error::{Cause, SimError};
pub use params::{FluidParams, LatticeSums, lattice_sums};
pub use solver::control::{Fixed, fixed_change};
pub use solver::{FrameStats, PhaseTimes, Solver};
pub use springs::{Spring, SpringStore};
