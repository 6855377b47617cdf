//! `liquidsim-raytrace`: the LiquidSim renderer, a distributed ray tracer (Whitted 1980; Cook,
//! Porter & Carpenter 1984) after the thesis' §3.2.2, §4.2.2 and §4.2.3 and SPEC §3.
//!
//! - [`optics`]: reflection (eq. 3.10), Snell refraction (3.1, 3.5), the Fresnel split as the mean
//!   of s and p (3.6–3.9), Beer–Lambert (3.2), glossy directions (4.1);
//! - [`geometry`], [`bvh`]: rays, primitives and a binned-SAH bounding volume hierarchy;
//! - [`world`]: the scene prepared for tracing — materials, media, liquid meshes, solids, lights;
//! - [`camera`], [`sampler`]: the pinhole camera and stratified, per-pixel seeded samples;
//! - [`integrator`]: C = C_D + E_R C_R + E_T C_T (3.11) with radiometric Phong direct light, soft
//!   shadows through transparent media, and the thesis' robustness rules;
//! - [`render`](mod@render): parallel tiles with atomic checkpoints, resumable; [`film`]: PNG and EXR output;
//! - [`mesh_gen`]: tessellated spheres for tests and benches.
//!
//! Units: metres; point lights in W/sr, area lights in W/(m²·sr); the film holds linear radiance.
//!
//! # Performance
//! Criterion on the 2-core development machine, quiet, with Mitsuba 3 timed in the same run
//! (`crates/raytrace/tools/mitsuba_time.py`, `llvm_ad_rgb` 1.81 s): `raytrace/bvh_build/1m_tris`
//! 0.36 s (target ≤ 0.4 s), `raytrace/frame/glass_sphere/512` 1.92 s (target ≤ ½ Mitsuba),
//! `raytrace/trace/incoherent/1m_tris` 3.8 M rays/s (target ≥ 20 M), `trace/random` 2.6 M rays/s.
//! Where the time goes (callgrind, `examples/profile.rs`): the analytic frame spends about 1 430
//! instructions per sample (2.1 rays), ~235 of them intersecting box, sphere and light per primary
//! ray and ~385 per shadow ray, in chains of scalar divisions and square roots; incoherent rays
//! against the 1 M-triangle mesh are bound by memory (≈ 6.6 four-wide 128-byte nodes and several
//! 44-byte triangles per ray over ~90 MB). Next: SIMD vectors through rays, camera and analytic
//! tests with a lean direct-light path; several samples of a pixel traced interleaved;
//! compressed 64-byte four-wide nodes with four triangles per leaf tested together; FMA/AVX
//! paths chosen at run time. Tried and not kept (measured worse): shadow rays skipping their
//! start solid, a deferred Möller–Trumbore division, larger leaves, child bounds computed during
//! partitioning.

#![warn(missing_docs)]

pub mod bvh;
pub mod camera;
pub mod film;
pub mod geometry;
pub mod integrator;
pub mod mesh_gen;
pub mod optics;
mod packet;
pub mod render;
pub mod sampler;
pub mod world;

use std::path::PathBuf;

pub use camera::Camera;
pub use film::Film;
pub use integrator::{RayKind, RayRecord, RecordedHit};
pub use render::{
    Progress, RenderJob, RenderOutcome, clear_checkpoints, render, render_single_pixel,
    trace_closest, trace_pixel,
};
pub use world::World;

/// Why a render could not be done.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// The camera settings define no view.
    #[error("camera: {0}")]
    Camera(String),
    /// The scene cannot be rendered as given.
    #[error("scene: {0}")]
    Scene(String),
    /// A mesh is malformed or does not match the scene.
    #[error("mesh: {0}")]
    Mesh(String),
    /// The job (size, samples, crop) is not renderable.
    #[error("render job: {0}")]
    Job(String),
    /// An image could not be encoded or decoded.
    #[error("image: {0}")]
    Image(String),
    /// A file could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// A file could not be written (from the scene crate's atomic writer).
    #[error(transparent)]
    File(#[from] liquidsim_scene::io::IoError),
}
