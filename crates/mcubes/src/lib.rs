//! `liquidsim-mcubes`: the LiquidSim surface extractor (thesis §3.3 and §4.2.1; the kernel and the
//! algorithm are written up in `docs/surface.md`).
//!
//! Particles become a scalar field on a sparse grid, marching cubes (Lorensen & Cline 1987) turns
//! the field into a welded, indexed triangle mesh, and every triangle is tagged with the media on its
//! two sides, so the renderer knows the relative index of refraction between two fluids.
//!
//! # Example
//! A cube of 6 × 6 × 6 particles of one fluid, 1 cm apart, meshed without walls:
//!
//! ```
//! use glam::Vec3;
//! use liquidsim_mcubes::{MeshParams, mesh_particles};
//! use liquidsim_scene::ParticleFrame;
//!
//! let s = 0.01;
//! let mut frame = ParticleFrame::default();
//! for k in 0..6 {
//!     for j in 0..6 {
//!         for i in 0..6 {
//!             frame.positions.push(Vec3::new(i as f32, j as f32, k as f32) * s);
//!             frame.velocities.push(Vec3::ZERO);
//!             frame.fluid_ids.push(0);
//!         }
//!     }
//! }
//! // Cells of half a spacing, the kernel reaching two spacings; fluid 0 has spacing s.
//! let params = MeshParams::new(0.5 * s, 2.0 * s).with_spacings(vec![s]);
//! let mesh = mesh_particles(&frame, &params, &[], None)?;
//! assert!(mesh.is_consistent() && mesh.triangle_count() > 0);
//! // The surface closes about the lattice's own boundary, half a spacing beyond the last
//! // particles, with rounded edges and corners: a little under (6 s)³.
//! let volume = mesh.signed_volume();
//! let cube = (6.0 * s as f64).powi(3);
//! assert!(volume > 0.8 * cube && volume < 1.05 * cube, "{volume} against {cube}");
//! # Ok::<(), liquidsim_mcubes::MeshError>(())
//! ```
//!
//! # The field
//! With the kernel `W(r) = (1 − r²/R²)³` for `r < R` (0 beyond; R = kernel radius), particle `j`
//! has the number density `ρ_j = Σ_k W(|x_j − x_k|)` (all particles of all fluids within R, itself
//! included) and carries the weight `V_j = ρ_j^−α ρ_0^(α−1)`, where `ρ_0` is the number density of
//! its fluid's rest lattice (from [`MeshParams::fluid_spacings`], or estimated from the particles)
//! and α = 0.8. The field of fluid `i` is
//!
//! `φ_i(x) = Σ_{j ∈ i} V_j W(|x − x_j|)`,
//!
//! which is 1 inside a rest lattice, and the occupancy is `Φ = Σ_i φ_i`. A grid point is liquid
//! when `Φ > iso` (the iso level is a fraction of the rest lattice value, default 0.6), and it
//! belongs to the fluid with the largest `φ_i` (ties to the lower index). A particle at the free
//! surface has fewer neighbours and a larger weight, which pushes the surface out to where the
//! lattice's own boundary lies, half a spacing beyond the last particles (splashsurf's `m_j/ρ_j` is
//! α = 1; that overshoots by ≈ 0.065 s on jittered spheres, α = 0 shrinks convex surfaces).
//!
//! # Anisotropic kernels (default)
//! With [`MeshParams::anisotropic`] each particle's kernel is an ellipsoid shaped by the weighted
//! covariance of its neighbours (averaged over them, so the layers under a surface share its
//! flattening), on a smoothed centre (Yu & Turk 2013; `docs/surface.md` §8): flat across calm
//! surfaces and sheets, long along streams, the isotropic kernel inside the liquid. The field is
//! compared against 0.55 × iso, which keeps a large sphere's volume. Centres on a curved surface
//! move in by the sag of their kernels' rims, and kernels next to another fluid turn round, so two
//! fluids meet in one interface across the gap their repulsion leaves. `false` gives the
//! isotropic field above bit for bit.
//!
//! # Sparse blocks
//! The grid (cell size `h`) exists only in blocks of [`BLOCK`]³ cells that lie within R of a particle;
//! each block is filled, triangulated and dropped by one rayon task, so memory follows the particles
//! and the surface, never the bounding box. A block sums its particles in one global order, so the
//! grid values two blocks share are bit-identical and the surface has no cracks; vertices live on
//! global edges and are owned by one block, which makes the welded output independent of the number
//! of threads.
//!
//! # Several fluids
//! Each fluid is extracted from its own indicator "label == i" with the same case table (see
//! [`tables`]). Vertices sit on grid edges: on a fluid–outside edge where `Φ = iso`, on a fluid–fluid
//! edge where `φ_a = φ_b`, so both fluids' surfaces run through the same vertices. In a cell that only
//! holds two fluids, the table gives the same triangles for both (a case and its complement are
//! triangulated alike), and they are emitted once as the interface, tagged `{back: a, front: b}` with
//! `a < b`. In the rare cells where three media meet (two fluids and air, or three fluids), each
//! fluid keeps its own triangles, tagged against air, except those both fluids draw alike, which are
//! kept once as their interface. Every fluid's region (its triangles with `back == i` or
//! `front == i`) is a closed surface, and where the two fluids' own triangles overlap, the overlap
//! stays inside those cells. (The design choice: per-fluid indicator
//! marching cubes sharing the vertices, rather than a multi-material case table.)
//!
//! # Walls (thesis §4.2.1, "problém hranic")
//! The solver keeps particles about half a spacing from walls, which would leave a gap under the
//! surface. Particles within R of a solid or a domain wall are mirrored into it ("ghost" particles,
//! with their source's weight), so the field continues through the wall as if the liquid did, and
//! the field is clipped by the wall's signed distance d: `min(Φ − iso, min(d / R, 1))`. The surface
//! then closes flush on the wall (those faces are tagged against air) and keeps the volume next to it.
//!
//! # Output
//! [`Mesh`] triangles are counter-clockwise seen from their front (normals point out of the back
//! medium). Vertex normals are the negated, interpolated gradient of the function whose zero the
//! vertex lies on ([`MeshParams::smooth_normals`]), or area-weighted face normals. An optional
//! smoothing pass ([`MeshParams::smoothing_iterations`]) flattens particle-scale terraces and then
//! restores each piece's volume, keeping wall vertices fixed.
//!
//! # Droplets
//! Clusters of fewer than [`MeshParams::droplet_particles`] particles (particles linked within
//! the kernel radius) leave the particles before the field is built and come out as
//! [`Mesh::droplets`]: spheres of the cluster's volume at its centroid; pieces of mesh under 50
//! triangles that larger clusters leave become spheres of their volume too ([`droplets`]).

#![warn(missing_docs)]

pub mod tables;

mod anisotropic;
mod clip;
pub mod droplets;
mod extract;
mod kernel;
mod particles;
mod smooth;
mod spacing;

use liquidsim_scene::{Aabb, Mesh, ParticleFrame, Scene, Shape};

pub use kernel::Kernel;
pub use spacing::estimate_spacing;

/// Cells along each edge of a block, the unit of sparsity and of parallel work.
pub const BLOCK: usize = 32;

/// Settings of one surface extraction.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshParams {
    /// Marching cubes cell edge in metres.
    pub cell_size: f32,
    /// Kernel radius R of the field in metres (the kernel's compact support).
    pub kernel_radius: f32,
    /// Iso level as a fraction of the field inside a rest lattice (which is 1). Default 0.6. With
    /// anisotropic kernels the field is compared against 0.55 times it.
    pub iso_level: f32,
    /// Vertex normals from the field gradient; `false` gives area-weighted face normals.
    pub smooth_normals: bool,
    /// Volume-keeping smoothing iterations after extraction (0 = none; about 10 is plenty).
    pub smoothing_iterations: u32,
    /// Particle spacing (rest lattice step, metres) of each fluid by id; a fluid without a usable
    /// entry gets the median nearest-neighbour distance of its particles.
    pub fluid_spacings: Vec<f32>,
    /// Clusters of fewer particles than this become [`liquidsim_scene::Droplet`]s instead of
    /// surface (0: none; [`MeshParams::new`] leaves it 0, a scene's default is 120).
    pub droplet_particles: u32,
    /// Anisotropic kernels shaped by each particle's neighbourhood, on smoothed centres (Yu & Turk
    /// 2013); `false` gives the isotropic field. Default true.
    pub anisotropic: bool,
}

impl MeshParams {
    /// Parameters with the given cell size and kernel radius and every other setting at its default.
    pub fn new(cell_size: f32, kernel_radius: f32) -> Self {
        MeshParams {
            cell_size,
            kernel_radius,
            iso_level: 0.6,
            smooth_normals: true,
            smoothing_iterations: 0,
            fluid_spacings: Vec::new(),
            droplet_particles: 0,
            anisotropic: true,
        }
    }

    /// The same parameters with these fluid spacings (metres, by fluid id).
    pub fn with_spacings(mut self, spacings: Vec<f32>) -> Self {
        self.fluid_spacings = spacings;
        self
    }

    /// The parameters of a scene's `[mesh]` table (cell size and kernel radius from the smallest
    /// fluid spacing unless given); `None` when the scene has neither values nor fluids.
    pub fn from_scene(scene: &Scene) -> Option<Self> {
        Some(MeshParams {
            cell_size: scene.mesh_cell_size()?,
            kernel_radius: scene.mesh_kernel_radius()?,
            iso_level: scene.mesh.iso_level,
            smooth_normals: scene.mesh.smooth_normals,
            smoothing_iterations: scene.mesh.smoothing_iterations,
            fluid_spacings: scene.fluids.iter().map(|f| f.spacing).collect(),
            droplet_particles: scene.mesh.droplet_particles,
            anisotropic: scene.mesh.anisotropic,
        })
    }

    /// Checks that every value is usable.
    pub fn validate(&self) -> Result<(), MeshError> {
        let bad = |name: &'static str, value: f32, reason: &'static str| {
            Err(MeshError::InvalidParameter {
                name,
                value,
                reason,
            })
        };
        if !(self.cell_size.is_finite() && self.cell_size > 0.0) {
            return bad("cell_size", self.cell_size, "must be a positive length");
        }
        if !(self.kernel_radius.is_finite() && self.kernel_radius > 0.0) {
            return bad(
                "kernel_radius",
                self.kernel_radius,
                "must be a positive length",
            );
        }
        if self.kernel_radius / self.cell_size > 256.0 {
            return bad(
                "kernel_radius",
                self.kernel_radius,
                "is more than 256 cells; increase the cell size",
            );
        }
        if !(self.iso_level.is_finite() && self.iso_level > 0.0) {
            return bad("iso_level", self.iso_level, "must be positive");
        }
        if self.droplet_particles > liquidsim_scene::validate::MAX_DROPLET_PARTICLES {
            return bad(
                "droplet_particles",
                self.droplet_particles as f32,
                "is more than 100000: a cluster that large is a body of liquid, not a drop",
            );
        }
        Ok(())
    }
}

/// Why a surface could not be extracted.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MeshError {
    /// A parameter is out of range.
    #[error("mesh parameter {name} = {value}: {reason}")]
    InvalidParameter {
        /// Parameter name as in the scene's `[mesh]` table.
        name: &'static str,
        /// The value given.
        value: f32,
        /// What is wrong with it.
        reason: &'static str,
    },
    /// The frame's arrays disagree in length.
    #[error("particle frame is inconsistent: {positions} positions but {fluid_ids} fluid ids")]
    InconsistentFrame {
        /// Number of positions.
        positions: usize,
        /// Number of fluid ids.
        fluid_ids: usize,
    },
    /// A particle position is NaN or infinite.
    #[error("particle {index} has a non-finite position")]
    NonFinitePosition {
        /// Index of the particle in the frame.
        index: usize,
    },
    /// The particles span more grid cells than the grid can address.
    #[error(
        "the particles span {cells} cells along one axis (at most {max}); use a larger cell size"
    )]
    GridTooLarge {
        /// Cells needed along the longest axis.
        cells: f64,
        /// The largest supported count.
        max: f64,
    },
    /// A fluid id cannot be stored as a face tag.
    #[error("fluid id {0} is too large (at most 65534)")]
    FluidIdTooLarge(u16),
}

/// Extracts the liquid surface of `frame`: particles → field → welded, tagged triangle mesh.
///
/// `solids` and `domain` clip the surface (pass `&[]` and `None` for none): the surface closes on
/// them and keeps the volume next to them. An empty frame gives an empty mesh. The result does not
/// depend on the number of rayon threads.
pub fn mesh_particles(
    frame: &ParticleFrame,
    params: &MeshParams,
    solids: &[Shape],
    domain: Option<Aabb>,
) -> Result<Mesh, MeshError> {
    params.validate()?;
    if frame.fluid_ids.len() != frame.positions.len() {
        return Err(MeshError::InconsistentFrame {
            positions: frame.positions.len(),
            fluid_ids: frame.fluid_ids.len(),
        });
    }
    if let Some(index) = frame.positions.iter().position(|p| !p.is_finite()) {
        return Err(MeshError::NonFinitePosition { index });
    }
    if let Some(&id) = frame.fluid_ids.iter().find(|&&id| id == u16::MAX) {
        return Err(MeshError::FluidIdTooLarge(id));
    }
    if frame.positions.is_empty() {
        return Ok(Mesh::default());
    }
    let mut split = if params.droplet_particles > 0 {
        // Spacings resolved on the whole frame, so the droplets' volumes and the field's rest
        // lattice agree.
        let fluids = frame.fluid_ids.iter().max().map_or(0, |&m| m as usize + 1);
        let spacings: Vec<f32> = (0..fluids)
            .map(|f| particles::fluid_spacing(f, params, &frame.positions, &frame.fluid_ids))
            .collect();
        let split = droplets::split(&frame.positions, &frame.fluid_ids, params, &spacings)?;
        Some((split, params.clone().with_spacings(spacings)))
    } else {
        None
    };
    let droplets = split
        .as_mut()
        .map_or(Vec::new(), |s| std::mem::take(&mut s.0.droplets));
    let (positions, fluid_ids, params) = match &split {
        Some((s, p)) => (&s.positions[..], &s.fluid_ids[..], p),
        None => (&frame.positions[..], &frame.fluid_ids[..], params),
    };
    if positions.is_empty() {
        return Ok(Mesh {
            droplets,
            ..Mesh::default()
        });
    }
    let clip = clip::Clip::new(solids, domain);
    let set = particles::ParticleSet::build(positions, fluid_ids, params, &clip)?;
    let mut out = extract::extract(&set, params, &clip)?;
    out.mesh.droplets = droplets;
    if params.smoothing_iterations > 0 {
        smooth::smooth(&mut out.mesh, &out.pinned, params.smoothing_iterations);
    }
    if !params.smooth_normals || params.smoothing_iterations > 0 {
        smooth::face_normals(&mut out.mesh);
    }
    if params.droplet_particles > 0 {
        let pieces = droplets::drop_small_pieces(&mut out.mesh);
        out.mesh.droplets.extend(pieces);
    }
    Ok(out.mesh)
}
