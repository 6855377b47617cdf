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
//! Primary rays go four samples of a pixel at a time (`packet`, structure of arrays over SSE
//! lanes): their camera rays, their first hits on the solids and lights, and, for lanes ending on
//! an opaque surface lit by single-sample area lights, the direct light with its shadow rays —
//! the floor and walls around a liquid, most of a frame's samples. Every lane performs the
//! scalar integrator's operations in the same order, so the image has the same bits either way
//! (tested on the glass sphere and on scenes with checkers, lobes, mirrors, capsules,
//! half-spaces, glass, two lights and a liquid mesh); a lane needing more (glass, a mirror, a
//! light seen directly, a mesh triangle, a shadow ray through glass) continues in the scalar
//! integrator from the hit the lanes found.
//!
//! Figures (criterion on the shared 2-core machine, with Mitsuba 3 timed in the same run) are in
//! the README's table. Instruction counts (callgrind, `examples/profile.rs frame 64 64`, one
//! thread): the glass-sphere frame went from 375.5 M to 228.5 M (1 430 → 870 per sample; the
//! floor-only scene 966 → 404). What remains: samples that meet the glass ball (7 % of them)
//! take 44 % of the instructions in the scalar integrator — about five secondary rays and two
//! shadow rays each at ~830 instructions a ray; tracing whole ray trees four lanes in lockstep
//! was tried and cost more than it saved (few lanes stay together below the first hit).
//! Rays against the 1 M-triangle mesh are bound by memory latency (150–280 ns a load on this
//! machine, 22 MB of eight-wide nodes and 43 MB of triangles against a 4 MB L2) as much as by
//! instructions (IPC about 1). The hierarchy answers with leaves of up to four triangles tested
//! together (bit-exact lanes of Möller–Trumbore), eight-wide nodes built by opening the largest
//! child first and laid out depth first, their eight boxes tested in one AVX2 register where
//! the CPU has it (runtime detection; the portable path does the same operations in two SSE
//! halves, tested equal bit for bit), near and far slab faces picked from the direction's signs,
//! a nearest-first walk, prefetches two levels ahead (each node records where its children's
//! children start) and huge pages. Eight-wide nodes (from four-wide) and the sign-picked faces
//! took the mesh frame (`profile mesh 128 16`, one thread, callgrind) from 609 M to 538 M
//! instructions (the mesh walk 380 M → 289 M; `profile mesh 256 16` one thread 0.68–0.72 →
//! 0.54–0.58 CPU s in a quiet moment, two threads 0.27–0.31 → 0.24–0.29 s interleaved with the
//! old binary); random rays 1.8 → 2.3 M a CPU second on one thread (`bvh_stats`), about even on
//! two (the wider nodes fetch more bytes a visit). Criterion, old and new binaries in turn on
//! the loaded machine: incoherent 6.4 → 7.1 and 6.6 → 6.2 M rays/s, random 5.0 → 4.3 and
//! 4.4 → 4.9 M rays/s, build 291 → 304 ms — within the noise of two runs. Samples that meet the ball still cost
//! most: secondary and shadow rays start on the surface, so every one descends through the
//! nodes around its origin (a ray that enters the mesh's box visits 15.5 four-wide nodes and 1.9
//! leaves on average, or 10.1 eight-wide nodes). Still
//! open: 64-byte quantised nodes, shadow rays that cross the ball restarting from the root.
//! Tried and not kept (measured worse): lockstep trees, the two children of a glass hit
//! intersected as two lanes, single rays through the four-lane tests, the four samples of a
//! pixel walking the mesh together (each node's children tested against the four rays in SSE
//! lanes: 675 M instead of 600 M instructions, since a four-wide node costs one ray no more than
//! one child costs four), shadow rays skipping their start solid, a deferred Möller–Trumbore
//! division, leaves larger than four, child bounds computed during partitioning, builds for AVX2
//! (`target-cpu=x86-64-v3`: 6 % less time, not worth a binary that stops on older processors;
//! the node test now dispatches at run time instead).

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
