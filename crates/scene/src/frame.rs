//! A particle frame: the state of every fluid particle at one output time. The solver writes them,
//! the mesher and renderer read them; [`crate::io`] stores them as `.lsf`, VTK and PLY.

use glam::Vec3;

/// Positions (m), velocities (m/s) and fluid ids of all particles at one instant.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ParticleFrame {
    /// Output frame number (0 is the initial state).
    pub frame: u64,
    /// Simulated time in seconds.
    pub time: f64,
    /// Particle positions in metres.
    pub positions: Vec<Vec3>,
    /// Particle velocities in m/s (same length as `positions`).
    pub velocities: Vec<Vec3>,
    /// Index into the scene's `fluids` of each particle (same length as `positions`).
    pub fluid_ids: Vec<u16>,
}

impl ParticleFrame {
    /// Number of particles.
    pub fn len(&self) -> usize {
        self.positions.len()
    }

    /// Whether the frame holds no particles.
    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }

    /// Number of particles per fluid id, indexed by id, up to the largest id present.
    pub fn count_per_fluid(&self) -> Vec<usize> {
        let mut counts = Vec::new();
        for &id in &self.fluid_ids {
            let id = id as usize;
            if counts.len() <= id {
                counts.resize(id + 1, 0);
            }
            counts[id] += 1;
        }
        counts
    }

    /// Whether the three arrays have the same length.
    pub fn is_consistent(&self) -> bool {
        self.velocities.len() == self.positions.len()
            && self.fluid_ids.len() == self.positions.len()
    }
}
