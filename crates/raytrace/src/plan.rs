//! The lane plan: which of the four-lane shortcuts (`packet`) a render of a world may take. The
//! render driver builds it from the world, so the scene description knows nothing of how it is
//! traced. Each rule keeps the lanes' results the scalar integrator's bits: the lanes must draw
//! their random numbers in the scalar order and see the same media.

use glam::Vec3;

use crate::world::World;

/// Area-light cells one lane's shading point may draw jitters for (the lights of a scene that
/// draw more take the scalar path).
pub(crate) const MAX_CELLS: usize = 64;

/// What the four-lane path may do for one render.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct LanePlan {
    /// Whether primary rays may be traced four at a time: few solids tested one by one, air
    /// that does not absorb (every primary ray starts in it), area lights of at most
    /// [`MAX_CELLS`] cells in all.
    pub(crate) packets: bool,
    /// Whether lanes may stay together through glass balls and liquids: nothing draws a random
    /// number below the first hit (no blurred material or medium, no multi-sample area light).
    pub(crate) glass_lanes: bool,
    /// Cells of the multi-sample area lights in all: the jitters a shading point draws.
    pub(crate) light_cells: usize,
}

impl LanePlan {
    /// The plan for rendering `world`.
    pub(crate) fn new(world: &World) -> LanePlan {
        let light_cells = world.lights.iter().map(|l| l.jittered_cells()).sum();
        let packets = world.object_bvh.nodes.is_empty()
            && world.media.first().is_some_and(|m| m.sigma == Vec3::ZERO)
            && world.settings.max_depth >= 1
            && light_cells <= MAX_CELLS;
        let glass_lanes = world.materials.iter().all(|m| m.blur == 0.0)
            && world.media.iter().all(|m| m.blur == 0.0)
            && light_cells == 0;
        LanePlan {
            packets,
            glass_lanes,
            light_cells,
        }
    }

    /// The plan with every sample traced one by one (the reference the lanes are tested on).
    #[cfg(test)]
    pub(crate) fn scalar(self) -> LanePlan {
        LanePlan {
            packets: false,
            ..self
        }
    }
}
