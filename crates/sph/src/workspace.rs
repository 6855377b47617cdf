//! What a step rebuilds from the particles and throws away at its end: the neighbour grid of the
//! predicted positions, each cell's neighbour ranges and colour class, the structures of arrays
//! the neighbour kernels read, per-cell flags and scratch for the reorderings. Nothing here is
//! state: a step that starts from the same particles rebuilds the same workspace, which is why
//! checkpoints need none of it.

use std::sync::Mutex;

use glam::IVec3;

use crate::grid::{Colouring, Grid};
use crate::kernels::{NbrLists, Scratch};
use crate::lanes::Soa;

/// The per-step buffers of the solver (see the module docs).
#[derive(Default)]
pub(crate) struct Workspace {
    /// The fluid particles' grid (cells of edge h) on the predicted positions.
    pub grid: Grid,
    /// Each particle's cell coordinates.
    pub coords: Vec<IVec3>,
    /// The cell-order permutation of the last neighbour search.
    pub perm: Vec<u32>,
    /// Each particle's cell (kept only with springs).
    pub slot_cell: Vec<u32>,
    /// The cells' colour classes for the parallel Gauss–Seidel sweeps.
    pub colours: Colouring,
    /// One kernel scratch per worker thread.
    pub pool: Vec<Mutex<Scratch>>,
    /// Each cell's neighbour ranges (fluid and boundary).
    pub nbr: NbrLists,
    /// Positions and velocities as structures of arrays during the colour sweeps.
    pub sp: Soa,
    pub sv: Soa,
    /// Per cell, whether its 3×3×3 neighbourhood holds more than one fluid (kept only when the
    /// pair table is not trivial).
    pub mixed: Vec<bool>,
    /// Each particle's mass, in cell order (kept only when the pair table is not trivial).
    pub mass: Vec<f32>,
    /// Per cell, whether it is within reach of a thin plate (kept only with plates).
    pub near_plate: Vec<bool>,
    /// Scratch of the reorderings, one per element type (the positions and velocities use the
    /// particles' start-of-step positions, dead at that time).
    pub scratch_u32: Vec<u32>,
    pub scratch_u16: Vec<u16>,
}

impl Workspace {
    /// Approximate heap bytes.
    pub fn heap_bytes(&self) -> usize {
        self.coords.capacity() * 12
            + self.perm.capacity() * 4
            + self.slot_cell.capacity() * 4
            + self.scratch_u32.capacity() * 4
            + self.scratch_u16.capacity() * 2
            + self.nbr.heap_bytes()
            + self.grid.heap_bytes()
            + self.colours.heap_bytes()
            + self.sp.heap_bytes()
            + self.sv.heap_bytes()
            + self.mass.capacity() * 4
            + self.mixed.capacity()
            + self.near_plate.capacity()
    }
}
