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
//! Samples go four of a pixel at a time (`packet`, structure of arrays over SSE lanes): their
//! camera rays, their first hits on the solids and lights, and, for lanes ending on an opaque
//! surface, the direct light with its shadow rays (point lights, and area lights of up to 64
//! cells in all, each lane drawing its cells' jitters in the scalar order) — the floor and walls
//! around a liquid, most of a frame's samples. Below the first hit the lanes stay together as
//! a group (`packet/glass.rs`) for as long as they all cross the same glass ball or
//! liquid faces between the same two media on the same side: the Fresnel split, the refracted
//! and reflected rays, their next hits, the surfaces they land on and their shadow rays through
//! the ball all run in lanes; lanes that part (different objects, a light seen directly, a face
//! to skip) continue in the scalar integrator from the hits found. Every lane performs the
//! scalar integrator's operations in the same order, so the image has the same bits either way
//! (tested on the clear and absorbing glass spheres, a smooth-normal liquid ball and scenes
//! with checkers, lobes, mirrors, capsules, half-spaces, glass, two lights and a liquid mesh).
//! Groups need trees without random draws below the first hit (no glossy blur, no multi-sample
//! area light): lanes leave a group at different depths, and their draws would otherwise come
//! in another order; for the same reason, with multi-sample lights four lanes of which one
//! needs the scalar integrator all go one by one. A pixel's samples are summed in four lanes
//! (sample `s` in lane `s mod 4`, grouped or alone).
//!
//! Figures (criterion on the shared 2-core machine, with Mitsuba 3 timed in the same run) are in
//! the README's table. Instruction counts (callgrind, `examples/profile.rs frame 64 64`, one
//! thread): the glass-sphere frame went from 375.5 M to 228.5 M with four-lane primary rays
//! (1 430 → 870 per sample), then to 134.1 M with lane groups through the glass (510 per
//! sample): the ball's samples, 7 % of them, took 44 % of the instructions in the scalar
//! integrator, and four sky lanes at once now return the background without per-lane work.
//! Point and multi-sample lights in the lanes left it at 135.8 M (520 per sample). The mesh
//! frame (`profile mesh 128 16`) went from 609 M to 479 M with the eight-wide nodes below and
//! the lane groups through the liquid.
//! Tried and not kept: splitting a group into the lanes on a ball and the rest (more tests
//! than it saved); fat LTO with one codegen unit (2 % fewer instructions for a 3-minute build).
//!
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
//! 4.4 → 4.9 M rays/s, build 291 → 304 ms — within the noise of two runs. Samples that
//! meet the ball still cost most: secondary and shadow rays start on the surface, so every one descends through the
//! nodes around its origin (a ray that enters the mesh's box visits 15.5 four-wide nodes and 1.9
//! leaves on average, or 10.1 eight-wide nodes). Still open: quantised nodes. Embree 4.4
//! chooses the same layout for this mesh (`verbose=2`: BVH8 of uncompressed boxes over
//! four-triangle Möller leaves, 15.9 MB of nodes and 47.3 MB of leaves against our 22.4 MB
//! and 43 MB; its leaves are fuller, 93 % against 83 %).
//!
//! Against Embree: with the feature `ray-log`, `examples/frame_rays.rs` records the 2.25 M mesh
//! queries of the `raytrace/trace/incoherent` frame and times the hierarchy alone on them;
//! `tools/embree_packets.c` times Embree 4.4 on the same queries. On one thread, in the same
//! hour: ours 0.29–0.33 s, Embree (AVX-512 kernels) 0.31–0.36 s one ray at a time, 0.25–0.30 s
//! in packets of 4 or 8. The bench's 20 M rays/s would leave 0.225 CPU s for the whole frame,
//! so no known traversal reaches it here. A hit's slot record ([`world::SlotPrim`]) carries
//! the triangle's vertex normals: looking them up through the mesh's index and normal arrays
//! cost two more dependent misses a hit, 10–15 % of that frame's time.
//! Tried in session 5 and not kept: a shadow ray's later mesh crossings collected by one walk
//! (same bits, no faster: the chord through the liquid costs the walk as much as the separate
//! queries did), four queries walking together with per-lane node tests (0.40 s against 0.29 s
//! on the frame's queries), the hit's slot record prefetched when the walk finds it (within
//! the noise), one or four grandchildren prefetched instead of two (within the noise), the
//! split cost counting four-triangle blocks instead of triangles (fuller leaves as Embree's,
//! 78.9 k wide nodes instead of 87.6 k, no faster on the frame's queries).
//! Tried and not kept (measured worse): whole trees in lockstep, every lane through every
//! branch (the groups above let lanes part instead), the two children of a glass hit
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

/// The mesh queries of a render (feature `ray-log`), for timing the hierarchy alone on the
/// renderer's own rays (`examples/frame_rays.rs`).
#[cfg(feature = "ray-log")]
pub mod ray_log {
    use std::sync::Mutex;

    use crate::geometry::Ray;

    /// One query: origin, direction, `t_min`, `t_max`.
    pub type Query = [f32; 8];

    static LOG: Mutex<Vec<Query>> = Mutex::new(Vec::new());

    /// Records a query (called for every mesh query while the feature is on).
    pub(crate) fn record(ray: &Ray, t_min: f32, t_max: f32) {
        let (o, d) = (ray.origin, ray.dir);
        if let Ok(mut log) = LOG.lock() {
            log.push([o.x, o.y, o.z, d.x, d.y, d.z, t_min, t_max]);
        }
    }

    /// The queries recorded so far, in the order they were made; the log is emptied.
    pub fn take() -> Vec<Query> {
        LOG.lock()
            .map(|mut l| std::mem::take(&mut *l))
            .unwrap_or_default()
    }
}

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
