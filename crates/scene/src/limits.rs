//! What a scene may ask of the machine: the hard limits of every stage and an estimate of the
//! memory each stage needs. Validation refuses a scene past a limit, or one whose estimate does
//! not fit in the machine's memory, so `check` refuses exactly what a later stage would refuse
//! and no stage starts a run it cannot finish for want of memory.
//!
//! The estimate is arithmetic on the scene (nothing is allocated, so a scene asking for 10¹⁵
//! particles is refused in microseconds). Its per-item costs are the measured peaks of the
//! stages (bytes per fluid particle with and without springs, per boundary particle, per meshed
//! particle, per pixel and per sample in flight), rounded up.

use std::fmt;

use crate::config::{BodyShape, Scene};
use crate::shape::{Aabb, Shape};

/// Bytes a caustic photon takes in its map (the photon, its components and its cell).
const BYTES_PER_CAUSTIC_PHOTON: f64 = 70.0;
/// Surfaces a global photon is stored at, planned for (walls of albedo 0.75 keep it for four;
/// 1 / (1 − a) in general).
const STORES_PER_GLOBAL_PHOTON: f64 = 4.0;
/// Bytes one stored global photon takes (as a caustic one, plus its share of the groups; 71
/// measured).
const BYTES_PER_GLOBAL_STORE: f64 = 75.0;
/// Most samples per pixel the renderer takes (its per-pixel sample buffers are fixed-size).
pub const MAX_SUPERSAMPLES: u32 = 4096;
/// Most particles the solver holds (indices are `u32`, one value reserved).
pub const MAX_PARTICLES: u64 = u32::MAX as u64 - 1;
/// Most boundary particles the solver places on solids and walls.
pub const MAX_BOUNDARY_PARTICLES: u64 = 200_000_000;
/// Most marching-cubes cells along one axis of the mesher's grid (cell coordinates are packed
/// into 20 bits per axis).
pub const MAX_MESH_CELLS_PER_AXIS: f64 = (1u64 << 20) as f64;
/// Most output frames after frame 0 (frame files are named with six digits, `000042.lsf`).
pub const MAX_FRAMES: f64 = 999_999.0;
/// Most solver steps a run may ask for (10⁹ steps of even 10 000 particles take weeks).
pub const MAX_STEPS: f64 = 1e9;
/// Most points of the cell-centred lattice laid over a body's bounds (each is visited, and kept
/// when inside the body).
pub const MAX_LATTICE_POINTS: f64 = 2.0e9;
/// Most lattice points the solver visits while lining the walls or one solid with boundary
/// particles (each is tested against the surface; 2·10⁸ take a few seconds).
pub const MAX_LINING_POINTS: f64 = 2.0e8;
/// Most points of the square lattice a nozzle's exit is clipped from, (2⌊R/s⌋ + 1)² (each step
/// tests every exit point against the fluid near it).
pub const MAX_NOZZLE_POINTS: f64 = 1.0e6;
/// Most pixels of an image (32768 × 32768).
pub const MAX_PIXELS: f64 = (1u64 << 30) as f64;
/// Largest mesher kernel radius in cells.
pub const MAX_MESH_KERNEL_CELLS: f32 = 256.0;
/// Margin in cells the mesher keeps around the particles (kernel radius plus two blocks).
const MESH_MARGIN_BLOCKS: f64 = 2.0 * (32.0 + 4.0);

/// Solver bytes per fluid particle without springs (measured: 194 B at 1 M particles).
pub const BYTES_PER_PARTICLE: f64 = 200.0;
/// Extra solver bytes per fluid particle with springs on (a 1 M-particle honey cube peaks at
/// 580 MB: its springs to about 20 neighbours).
pub const BYTES_PER_PARTICLE_SPRINGS: f64 = 340.0;
/// Solver bytes per boundary particle (position, volume, grid entry).
pub const BYTES_PER_BOUNDARY_PARTICLE: f64 = 40.0;
/// Mesher bytes per particle of a frame at the default cell size (half the spacing): the frame,
/// the sparse field and the mesh (measured: 49 MB peak at 100 k particles).
pub const BYTES_PER_MESHED_PARTICLE: f64 = 500.0;
/// Renderer bytes per pixel of the image (film, PNG and EXR buffers).
pub const BYTES_PER_PIXEL: f64 = 48.0;
/// Renderer bytes per sample of a pixel in flight (sub-pixel and light offsets, radiance).
pub const BYTES_PER_SAMPLE: f64 = 32.0;
/// Renderer bytes per triangle of a fluid surface (vertices, normals, hierarchy).
pub const BYTES_PER_TRIANGLE: f64 = 120.0;

/// Most triangles a mesh solid's file may hold (indices are 32-bit; at
/// [`BYTES_PER_SOLID_TRIANGLE`] this is 10 GB).
pub const MAX_SOLID_TRIANGLES: f64 = 5.0e7;
/// Bytes per triangle of a mesh solid while it is loaded and afterwards, in each stage: the file's
/// text, the welded vertices, the edge map of the closedness check, the pseudo-normals and the
/// hierarchy (about 200 B), and the renderer's copy with its own hierarchy.
pub const BYTES_PER_SOLID_TRIANGLE: f64 = 320.0;

/// Triangles in the file of every mesh solid (counted without reading the geometry), as
/// (solid index, count); a file that cannot be counted is left out (validation reports it).
pub fn solid_triangles(scene: &Scene) -> Vec<(usize, f64)> {
    scene
        .solids
        .iter()
        .enumerate()
        .filter_map(|(i, s)| match &s.shape {
            Shape::Mesh(m) => match &m.geometry {
                Some(g) => Some((i, g.triangles().len() as f64)),
                None => crate::io::count_triangles(&m.path)
                    .ok()
                    .map(|n| (i, n as f64)),
            },
            _ => None,
        })
        .collect()
}

/// The part of a stage's memory that the mesh solids take, if the scene has any.
fn solid_mesh_part(scene: &Scene) -> Option<Part> {
    let counts = solid_triangles(scene);
    let total: f64 = counts.iter().map(|c| c.1).sum();
    let &(i, n) = counts.iter().max_by(|a, b| a.1.total_cmp(&b.1))?;
    Some(Part {
        what: format!(
            "{} triangles of mesh solids × {BYTES_PER_SOLID_TRIANGLE:.0} B",
            count(total)
        ),
        bytes: total * BYTES_PER_SOLID_TRIANGLE,
        key: format!("solids[{i}].shape.path"),
        value: format!("{} triangles", count(n)),
        advice: format!("simplify the mesh of solids[{i}]"),
    })
}

/// Mesh solids whose files hold more than [`MAX_SOLID_TRIANGLES`] triangles.
fn check_solid_meshes(scene: &Scene, out: &mut Vec<LimitProblem>) {
    for (i, n) in solid_triangles(scene) {
        if !within(n, MAX_SOLID_TRIANGLES) {
            out.push((
                format!("solids[{i}].shape.path"),
                format!("{} triangles", count(n)),
                format!(
                    "a mesh solid holds at most {MAX_SOLID_TRIANGLES:.0e} triangles: simplify                      the mesh"
                ),
            ));
        }
    }
}

/// Particles of `body` at `spacing`, estimated without placing them (exact for boxes).
pub fn body_particle_estimate(shape: &BodyShape, spacing: f32) -> f64 {
    if !(spacing.is_finite() && spacing > 0.0) {
        return 0.0;
    }
    let s = spacing as f64;
    match shape {
        BodyShape::Box { min, max } => {
            let c = ((*max - *min).as_dvec3() / s)
                .floor()
                .max(glam::DVec3::ZERO);
            c.x * c.y * c.z
        }
        BodyShape::Sphere { radius, .. } => {
            let r = radius.max(0.0) as f64;
            if 2.0 * r < s {
                return 0.0; // the lattice over its bounds has no point
            }
            4.0 / 3.0 * std::f64::consts::PI * r * r * r / (s * s * s)
        }
        // A mesh's lattice is counted by filling it, when that is quick; a larger one from the
        // enclosed volume (validation has read the file already; one that cannot be read counts
        // none).
        BodyShape::Mesh {
            path,
            scale,
            offset,
        } => {
            let Ok(mesh) = crate::populate::ClosedMesh::read(path, *scale, *offset) else {
                return 0.0;
            };
            let (lo, hi) = mesh.bounds();
            if lattice_points(lo, hi, spacing) > EXACT_MESH_COUNT {
                return mesh.volume() / (s * s * s);
            }
            let body = plain_body(shape);
            mesh.fill(&body, spacing, 0, 0).len() as f64
        }
        // A file's particles are counted by reading it.
        BodyShape::Particles { .. } => {
            crate::populate::body_particle_count(&plain_body(shape), spacing)
                .map_or(0.0, |n| n as f64)
        }
    }
}

/// Lattice points over a mesh body's bounds up to which its particles are counted by filling it
/// (a tenth of a second), not estimated from its volume.
const EXACT_MESH_COUNT: f64 = 1e7;

/// A body of `shape` on the plain lattice, for counting.
fn plain_body(shape: &BodyShape) -> crate::config::Body {
    crate::config::Body {
        fluid: String::new(),
        shape: shape.clone(),
        arrangement: Default::default(),
        jitter: 0.0,
        velocity: glam::Vec3::ZERO,
        insert_at: 0.0,
    }
}

/// The bounds of the lattice a body's fill visits (a mesh's read from its file); `None` for a
/// particle file or a mesh that cannot be read.
pub fn body_bounds(shape: &BodyShape) -> Option<(glam::Vec3, glam::Vec3)> {
    match shape {
        BodyShape::Box { min, max } => Some((*min, *max)),
        BodyShape::Sphere { center, radius } => Some((
            *center - glam::Vec3::splat(*radius),
            *center + glam::Vec3::splat(*radius),
        )),
        BodyShape::Mesh {
            path,
            scale,
            offset,
        } => crate::populate::ClosedMesh::read(path, *scale, *offset)
            .ok()
            .map(|m| m.bounds()),
        BodyShape::Particles { .. } => None,
    }
}

/// Boundary particles the solver will place, estimated from the lined surface areas.
pub fn boundary_particle_estimate(scene: &Scene) -> f64 {
    lined_area_estimate(scene, scene.simulation.wall_boundary_particles)
}

/// Boundary particles lining the solids, and the walls when `walls`, from the lined areas.
fn lined_area_estimate(scene: &Scene, walls: bool) -> f64 {
    let sim = &scene.simulation;
    if !sim.boundary_particles {
        return 0.0;
    }
    let Some((bs, h)) = boundary_spacing_and_radius(scene) else {
        return 0.0;
    };
    let bs = bs as f64;
    if !(bs.is_finite() && bs > 0.0) {
        return 0.0;
    }
    let layers = (2.0 * h as f64 / bs).ceil().max(1.0);
    let size = sim.domain.size().as_dvec3();
    let face_areas = [size.y * size.z, size.x * size.z, size.x * size.y];
    let mut area = 0.0f64;
    if walls {
        area += 2.0 * face_areas.iter().sum::<f64>();
    }
    for solid in scene.solids.iter().filter(|s| s.boundary_particles) {
        area += match solid.shape {
            Shape::HalfSpace { normal, .. } => {
                let n = normal.normalize_or_zero().abs();
                let k = n.max_position();
                face_areas[k] / (n[k].max(1e-6) as f64)
            }
            ref other => other.surface_area().unwrap_or(0.0) as f64,
        };
    }
    (area * layers / (bs * bs)).round()
}

/// Whether a count is at most `max` (a NaN count never is).
pub fn within(count: f64, max: f64) -> bool {
    count <= max
}

/// Cells along a length `len` divided as evenly as possible into cells close to `s`, and their
/// size: the lattice the solver lines boxes, plates and the walls with.
pub fn fit(len: f32, s: f32) -> (usize, f32) {
    let n = (len / s).round().max(1.0) as usize;
    (n, len / n as f32)
}

/// Depth in metres of the solver's lining of boundary particles of spacing `s` for the
/// interaction radius `h`: ⌈2h/s⌉ layers.
pub fn lining_depth(s: f32, h: f32) -> f32 {
    (2.0 * h / s).ceil() * s
}

/// Lattice points the solver places lining the walls of `domain` `depth` deep at spacing `s`
/// (exact: the lattice of [`fit`] on every axis, grown by ⌈depth / cell⌉ cells on each side, less
/// the cells inside); infinite when the cell counts are.
pub fn wall_lining_points(domain: &Aabb, s: f32, depth: f32) -> f64 {
    let size = domain.size();
    let mut grown = 1.0f64;
    let mut inner = 1.0f64;
    for len in [size.x, size.y, size.z] {
        let (n, cell) = fit(len, s);
        let layers = (depth / cell).ceil() as f64;
        grown *= n as f64 + 2.0 * layers;
        inner *= n as f64;
    }
    if grown.is_finite() {
        grown - inner
    } else {
        f64::INFINITY
    }
}

/// The solver's boundary spacing (the smallest fluid spacing times
/// `simulation.boundary_spacing`) and interaction radius (the largest), when there is a fluid.
pub fn boundary_spacing_and_radius(scene: &Scene) -> Option<(f32, f32)> {
    let s = scene.min_spacing()?;
    let h = scene.fluids.iter().map(|f| f.h()).reduce(f32::max)?;
    Some((s * scene.simulation.boundary_spacing.unwrap_or(1.0), h))
}

/// Boundary particles the solver places before it drops the deep ones, at most: the walls'
/// lining exactly, the solids' from their areas as in [`boundary_particle_estimate`].
pub fn boundary_particle_bound(scene: &Scene) -> f64 {
    let sim = &scene.simulation;
    let estimate = boundary_particle_estimate(scene);
    if !(sim.boundary_particles && sim.wall_boundary_particles) {
        return estimate;
    }
    let Some((bs, h)) = boundary_spacing_and_radius(scene) else {
        return estimate;
    };
    if !(bs.is_finite() && bs > 0.0) {
        return estimate;
    }
    let walls = wall_lining_points(&sim.domain, bs, lining_depth(bs, h) * 0.999);
    walls.max(estimate - lined_area_estimate(scene, false)) + lined_area_estimate(scene, false)
}

/// Points of the square lattice a nozzle of radius `r` is clipped from at spacing `s`,
/// (2⌊r/s⌋ + 1)²; infinite for a non-positive spacing.
pub fn nozzle_points(r: f32, s: f32) -> f64 {
    if s.is_nan() || s <= 0.0 {
        return f64::INFINITY;
    }
    let side = 2.0 * (r as f64 / s as f64).floor() + 1.0;
    side * side
}

/// Points of the cell-centred lattice of spacing `s` over `lo..hi` (what a body's fill visits);
/// infinite for a non-positive spacing.
pub fn lattice_points(lo: glam::Vec3, hi: glam::Vec3, s: f32) -> f64 {
    if !(s.is_finite() && s > 0.0) {
        return f64::INFINITY;
    }
    let c = ((hi - lo).as_dvec3() / s as f64)
        .floor()
        .max(glam::DVec3::ZERO);
    c.x * c.y * c.z
}

/// One part of a stage's memory: what it is, its bytes, and the key that drives it.
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    /// What the memory holds, with its count (`2.5e13 fluid particles × 200 B`).
    pub what: String,
    /// Bytes.
    pub bytes: f64,
    /// Key path that drives it (`fluids[0].spacing`).
    pub key: String,
    /// The value of that key as written in messages.
    pub value: String,
    /// What to change to need less.
    pub advice: String,
}

/// The memory one stage (`simulate`, `mesh`, `render`) needs.
#[derive(Debug, Clone, PartialEq)]
pub struct StageMemory {
    /// The stage.
    pub stage: &'static str,
    /// Its parts.
    pub parts: Vec<Part>,
}

impl StageMemory {
    /// Total bytes.
    pub fn bytes(&self) -> f64 {
        self.parts.iter().map(|p| p.bytes).sum()
    }

    /// The largest part.
    pub fn largest(&self) -> Option<&Part> {
        self.parts.iter().max_by(|a, b| a.bytes.total_cmp(&b.bytes))
    }
}

/// The memory a scene needs, stage by stage (the stages run one after another).
#[derive(Debug, Clone, PartialEq)]
pub struct MemoryEstimate {
    /// Fluid particles at the end of the run (bodies, and emitters at their full rate).
    pub particles: f64,
    /// Boundary particles.
    pub boundary_particles: f64,
    /// Every stage's needs.
    pub stages: Vec<StageMemory>,
}

impl MemoryEstimate {
    /// The stage that needs the most.
    pub fn peak(&self) -> Option<&StageMemory> {
        self.stages
            .iter()
            .max_by(|a, b| a.bytes().total_cmp(&b.bytes()))
    }
}

/// Bytes in binary units, e.g. `1.5 GiB`.
pub struct Bytes(pub f64);

impl fmt::Display for Bytes {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let units = ["B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"];
        let mut v = self.0.max(0.0);
        let mut u = 0;
        while v >= 1024.0 && u + 1 < units.len() {
            v /= 1024.0;
            u += 1;
        }
        if u == 0 {
            write!(f, "{v:.0} B")
        } else if v >= 1024.0 {
            write!(f, "{v:.2e} {}", units[u])
        } else {
            write!(f, "{v:.1} {}", units[u])
        }
    }
}

/// A count for messages: exact below a million, else in scientific notation.
fn count(n: f64) -> String {
    if n < 1e6 {
        format!("{n:.0}")
    } else {
        format!("{n:.2e}")
    }
}

/// Worker threads whose buffers exist at once (the machine's cores).
fn threads() -> f64 {
    std::thread::available_parallelism().map_or(1, |n| n.get()) as f64
}

/// A source of fluid particles: how many it brings, and the key (with its value and the
/// advice) that drives it, which a memory message names.
#[derive(Debug, Clone)]
struct Source {
    particles: f64,
    key: String,
    value: String,
    advice: String,
}

impl Source {
    /// A part of a stage's memory that grows with this source.
    fn part(&self, what: String, bytes: f64) -> Part {
        Part {
            what,
            bytes,
            key: self.key.clone(),
            value: self.value.clone(),
            advice: self.advice.clone(),
        }
    }
}

/// The fluid particles of the whole run (bodies, and what the emitters bring by the end) and
/// the source that brings the most.
fn particle_sources(scene: &Scene) -> (f64, Source) {
    let sim = &scene.simulation;
    let steps_per_second = 1.0 / sim.base_time_step().max(1e-12);
    let mut sources: Vec<Source> = Vec::new();
    for (i, b) in scene.bodies.iter().enumerate() {
        if let Some(k) = scene.fluid_index(&b.fluid) {
            let s = scene.fluids[k].spacing;
            sources.push(Source {
                particles: body_particle_estimate(&b.shape, s),
                key: format!("fluids[{k}].spacing"),
                value: s.to_string(),
                advice: format!("raise fluids[{k}].spacing or shrink bodies[{i}].shape"),
            });
        }
    }
    for (i, e) in scene.emitters.iter().enumerate() {
        let stop = e.stop.unwrap_or(sim.end_time()).min(sim.end_time());
        let seconds = (stop - e.start).max(0.0);
        sources.push(Source {
            particles: e.particles_per_step as f64 * seconds * steps_per_second,
            key: format!("emitters[{i}].particles_per_step"),
            value: e.particles_per_step.to_string(),
            advice: format!("lower emitters[{i}].particles_per_step or stop the emitter sooner"),
        });
    }
    let particles: f64 = sources.iter().map(|s| s.particles).sum();
    let driver = sources
        .iter()
        .max_by(|a, b| a.particles.total_cmp(&b.particles))
        .cloned()
        .unwrap_or(Source {
            particles: 0.0,
            key: "bodies".into(),
            value: "[]".into(),
            advice: String::new(),
        });
    (particles, driver)
}

/// The solver's memory: particles, springs and boundary particles.
fn simulate_parts(scene: &Scene, particles: f64, driver: &Source, boundary: f64) -> Vec<Part> {
    let sim = &scene.simulation;
    let mut simulate = vec![driver.part(
        format!(
            "{} fluid particles × {BYTES_PER_PARTICLE:.0} B",
            count(particles)
        ),
        particles * BYTES_PER_PARTICLE,
    )];
    if sim.springs {
        simulate.push(Part {
            what: format!(
                "springs of {} particles × {BYTES_PER_PARTICLE_SPRINGS:.0} B",
                count(particles)
            ),
            bytes: particles * BYTES_PER_PARTICLE_SPRINGS,
            key: "simulation.springs".into(),
            value: "true".into(),
            advice: format!("{}, or turn simulation.springs off", driver.advice),
        });
    }
    simulate.push(Part {
        what: format!(
            "{} boundary particles × {BYTES_PER_BOUNDARY_PARTICLE:.0} B",
            count(boundary)
        ),
        bytes: boundary * BYTES_PER_BOUNDARY_PARTICLE,
        key: "simulation.boundary_spacing".into(),
        value: sim
            .boundary_spacing
            .map_or("(default)".into(), |b| b.to_string()),
        advice: "raise simulation.boundary_spacing, or set boundary_particles = false on large \
                 solids (or simulation.wall_boundary_particles = false)"
            .into(),
    });
    simulate
}

/// How much finer than the default the mesh cells are, squared (the surface's cells grow
/// with the square of the refinement).
fn mesh_refinement(scene: &Scene) -> f64 {
    let cell = scene.mesh_cell_size().unwrap_or(1.0) as f64;
    let default_cell = 0.5 * scene.min_spacing().unwrap_or(2.0) as f64;
    (default_cell / cell).max(1.0).powi(2)
}

/// The mesher's memory: one frame per worker thread.
fn mesh_parts(scene: &Scene, per_frame: f64, driver: &Source) -> Vec<Part> {
    let cell_m = scene.mesh_cell_size().unwrap_or(1.0);
    let refine = mesh_refinement(scene);
    let meshed = per_frame * threads().min(scene.simulation.frame_count().max(1) as f64);
    vec![Part {
        what: format!(
            "{} particles of the frames meshed at once × {:.0} B (cell {} m)",
            count(meshed),
            BYTES_PER_MESHED_PARTICLE * refine,
            cell_m
        ),
        bytes: meshed * BYTES_PER_MESHED_PARTICLE * refine,
        key: if scene.mesh.cell_size.is_some() {
            "mesh.cell_size".into()
        } else {
            driver.key.clone()
        },
        value: scene
            .mesh
            .cell_size
            .map_or(driver.value.clone(), |c| c.to_string()),
        advice: if refine > 1.0 {
            "raise mesh.cell_size".into()
        } else {
            driver.advice.clone()
        },
    }]
}

/// The renderer's memory: the image, the tiles in flight, the surface and the photon maps.
fn render_parts(scene: &Scene, per_frame: f64, driver: &Source) -> Vec<Part> {
    let r = &scene.render;
    let pixels = r.resolution[0] as f64 * r.resolution[1] as f64;
    let tile = r.tile_size as f64 * r.tile_size as f64;
    let tile_pixels = tile.min(pixels) * threads();
    // A fluid surface has about as many triangles as a frame has surface cells: a few per
    // particle on the surface; count two per particle, the worst case of a thin sheet.
    let triangles = 2.0 * per_frame * mesh_refinement(scene);
    let mut render = vec![
        Part {
            what: format!(
                "{}×{} image × {BYTES_PER_PIXEL:.0} B",
                r.resolution[0], r.resolution[1]
            ),
            bytes: pixels * BYTES_PER_PIXEL,
            key: "render.resolution".into(),
            value: format!("[{}, {}]", r.resolution[0], r.resolution[1]),
            advice: "lower render.resolution".into(),
        },
        Part {
            what: format!(
                "tile buffers: {} pixels in flight × {} samples × {BYTES_PER_SAMPLE:.0} B",
                count(tile_pixels),
                r.supersamples
            ),
            bytes: tile_pixels * r.supersamples as f64 * BYTES_PER_SAMPLE,
            key: "render.tile_size".into(),
            value: r.tile_size.to_string(),
            advice: "lower render.tile_size or render.supersamples".into(),
        },
        driver.part(
            format!(
                "up to {} surface triangles × {BYTES_PER_TRIANGLE:.0} B",
                count(triangles)
            ),
            triangles * BYTES_PER_TRIANGLE,
        ),
    ];
    if r.caustics {
        render.push(Part {
            what: format!(
                "caustic photon map: {} photons × {BYTES_PER_CAUSTIC_PHOTON:.0} B",
                count(r.photons as f64)
            ),
            bytes: r.photons as f64 * BYTES_PER_CAUSTIC_PHOTON,
            key: "render.photons".into(),
            value: r.photons.to_string(),
            advice: "lower render.photons".into(),
        });
    }
    if r.indirect {
        render.push(Part {
            what: format!(
                "global photon map: {} photons × {STORES_PER_GLOBAL_PHOTON:.0} surfaces × {BYTES_PER_GLOBAL_STORE:.0} B",
                count(r.global_photons as f64)
            ),
            bytes: r.global_photons as f64 * STORES_PER_GLOBAL_PHOTON * BYTES_PER_GLOBAL_STORE,
            key: "render.global_photons".into(),
            value: r.global_photons.to_string(),
            advice: "lower render.global_photons".into(),
        });
    }
    render
}

/// The memory `scene` needs, stage by stage; never allocates.
pub fn estimate(scene: &Scene) -> MemoryEstimate {
    let (particles, driver) = particle_sources(scene);
    let boundary = boundary_particle_bound(scene);
    let per_frame = particles.min(MAX_PARTICLES as f64);
    let mut e = MemoryEstimate {
        particles,
        boundary_particles: boundary,
        stages: vec![
            StageMemory {
                stage: "simulate",
                parts: simulate_parts(scene, particles, &driver, boundary),
            },
            StageMemory {
                stage: "mesh",
                parts: mesh_parts(scene, per_frame, &driver),
            },
            StageMemory {
                stage: "render",
                parts: render_parts(scene, per_frame, &driver),
            },
        ],
    };
    if let Some(part) = solid_mesh_part(scene) {
        for stage in &mut e.stages {
            stage.parts.push(part.clone());
        }
    }
    e
}

/// Memory this machine can give a run, in bytes: `MemAvailable` from `/proc/meminfo` (else
/// `MemTotal`), or less under an address-space limit (`ulimit -v`, `prlimit --as`); `None`
/// where there is no such file. Under such a limit a stage has half the room left above what
/// the process has mapped and what its worker threads will map (`THREAD_ADDRESS_SPACE`
/// each): a growing buffer maps up to twice what it holds.
pub fn machine_memory() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let machine = kib_field(&text, "MemAvailable:").or_else(|| kib_field(&text, "MemTotal:"))?;
    Some(match address_space_room() {
        Some(room) => machine.min(room),
        None => machine,
    })
}

/// A `name  N kB` line of a `/proc` file, in bytes.
fn kib_field(text: &str, name: &str) -> Option<u64> {
    text.lines()
        .find_map(|l| l.strip_prefix(name))
        .and_then(|rest| {
            rest.trim()
                .trim_end_matches("kB")
                .trim()
                .parse::<u64>()
                .ok()
        })
        .map(|kb| kb * 1024)
}

/// Bytes of address space the process may still map under its soft `RLIMIT_AS` (`None` when
/// unlimited or unknown).
fn address_space_room() -> Option<u64> {
    let limits = std::fs::read_to_string("/proc/self/limits").ok()?;
    let soft: u64 = limits
        .lines()
        .find_map(|l| l.strip_prefix("Max address space"))?
        .split_whitespace()
        .next()?
        .parse()
        .ok()?;
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let mapped = kib_field(&status, "VmSize:").unwrap_or(0);
    let threads = (threads() + 1.0) as u64 * THREAD_ADDRESS_SPACE;
    Some(soft.saturating_sub(mapped).saturating_sub(threads) / 2)
}

/// Address space a worker thread maps besides the stages' buffers: its stack and its share of
/// the allocator's arenas (64 MiB each in glibc).
const THREAD_ADDRESS_SPACE: u64 = 72 << 20;

/// A limit or memory problem: key path, value and reason (validation locates it in the file).
pub type LimitProblem = (String, String, String);

/// Every limit the scene passes, and whether its estimate fits in `available` bytes (no memory
/// check when `None`).
pub fn check(scene: &Scene, available: Option<u64>) -> Vec<LimitProblem> {
    let mut out: Vec<LimitProblem> = Vec::new();
    check_run_length(scene, &mut out);
    check_render_and_mesh(scene, &mut out);
    check_fills(scene, &mut out);
    check_nozzles(scene, &mut out);
    let walls_refused = check_walls(scene, &mut out);
    check_solid_meshes(scene, &mut out);
    let e = estimate(scene);
    check_particles(scene, &e, walls_refused, &mut out);
    if let Some(avail) = available {
        check_memory(&e, avail, &mut out);
    }
    out
}

/// Frames and solver steps of the run.
fn check_run_length(scene: &Scene, out: &mut Vec<LimitProblem>) {
    let sim = &scene.simulation;
    // The frame count before it is rounded into a u32 (which would saturate silently).
    let (frames, frames_key, frames_value) = match sim.frames {
        Some(n) => (n as f64, "simulation.frames", n.to_string()),
        None => (
            (sim.duration * sim.fps).round(),
            "simulation.duration",
            sim.duration.to_string(),
        ),
    };
    if frames > MAX_FRAMES {
        out.push((
            frames_key.into(),
            frames_value.clone(),
            format!(
                "asks for {} frames at {} fps; a run holds at most {MAX_FRAMES} (six-digit frame \
                 files): shorten the run or lower simulation.fps",
                count(frames),
                sim.fps
            ),
        ));
    } else {
        let steps = frames / sim.fps / sim.base_time_step();
        if steps.is_finite() && steps > MAX_STEPS {
            out.push((
                if sim.time_step.is_some() {
                    "simulation.time_step".into()
                } else {
                    "simulation.substeps".into()
                },
                sim.time_step
                    .map_or_else(|| format!("{:?}", sim.substeps), |t| t.to_string()),
                format!(
                    "the run would take {} solver steps (at most {MAX_STEPS:.0e}): raise the \
                     time step or shorten the run ({frames_key} = {frames_value})",
                    count(steps)
                ),
            ));
        }
    }
}

/// Samples, the mesher's grid and the image size.
fn check_render_and_mesh(scene: &Scene, out: &mut Vec<LimitProblem>) {
    let r = &scene.render;
    if r.supersamples > MAX_SUPERSAMPLES {
        out.push((
            "render.supersamples".into(),
            r.supersamples.to_string(),
            format!("the renderer takes at most {MAX_SUPERSAMPLES} samples per pixel"),
        ));
    }
    if let (Some(cell), Some(radius)) = (scene.mesh_cell_size(), scene.mesh_kernel_radius())
        && cell.is_finite()
        && cell > 0.0
        && radius.is_finite()
    {
        if radius / cell > MAX_MESH_KERNEL_CELLS {
            out.push((
                "mesh.kernel_radius".into(),
                radius.to_string(),
                format!(
                    "is {:.0} cells of {cell} m; the mesher allows at most {MAX_MESH_KERNEL_CELLS}: \
                     raise mesh.cell_size",
                    radius / cell
                ),
            ));
        }
        let extent = scene.simulation.domain.size().max_element() as f64;
        let cells = extent / cell as f64 + 2.0 * (radius / cell) as f64 + 2.0 * MESH_MARGIN_BLOCKS;
        if cells.is_finite() && cells >= MAX_MESH_CELLS_PER_AXIS {
            out.push((
                if scene.mesh.cell_size.is_some() {
                    "mesh.cell_size".into()
                } else {
                    "fluids[0].spacing".into()
                },
                cell.to_string(),
                format!(
                    "the {extent} m domain is {cells:.3e} mesh cells across; the mesher's grid \
                     holds at most {MAX_MESH_CELLS_PER_AXIS:.0}: raise mesh.cell_size"
                ),
            ));
        }
    }
    let pixels = r.resolution[0] as f64 * r.resolution[1] as f64;
    if pixels > MAX_PIXELS {
        out.push((
            "render.resolution".into(),
            format!("[{}, {}]", r.resolution[0], r.resolution[1]),
            format!(
                "is {} pixels; the renderer takes at most {MAX_PIXELS:.0} (32768 × 32768)",
                count(pixels)
            ),
        ));
    }
}

/// Lattice points each body's fill visits.
fn check_fills(scene: &Scene, out: &mut Vec<LimitProblem>) {
    for (i, b) in scene.bodies.iter().enumerate() {
        let (Some(k), Some((lo, hi))) = (scene.fluid_index(&b.fluid), body_bounds(&b.shape)) else {
            continue;
        };
        let s = scene.fluids[k].spacing;
        let points = lattice_points(lo, hi, s);
        if points > MAX_LATTICE_POINTS {
            out.push((
                format!("fluids[{k}].spacing"),
                s.to_string(),
                format!(
                    "filling bodies[{i}] visits {} lattice points; a body's fill visits at most {MAX_LATTICE_POINTS:.0e}: raise fluids[{k}].spacing or shrink bodies[{i}].shape",
                    count(points)
                ),
            ));
        }
    }
}

/// Lattice points each nozzle's exit is cut from.
fn check_nozzles(scene: &Scene, out: &mut Vec<LimitProblem>) {
    for (i, em) in scene.emitters.iter().enumerate() {
        let Some(k) = scene.fluid_index(&em.fluid) else {
            continue;
        };
        let s = scene.fluids[k].spacing;
        let radius = em.radius.unwrap_or(2.0 * s);
        let points = nozzle_points(radius, s);
        if points > MAX_NOZZLE_POINTS {
            out.push((
                format!("emitters[{i}].radius"),
                radius.to_string(),
                format!(
                    "the nozzle's exit is cut from {} lattice points of the {s} m spacing; a \
                     nozzle has at most {MAX_NOZZLE_POINTS:.0e}: lower emitters[{i}].radius",
                    count(points)
                ),
            ));
        }
    }
}

/// Lattice points of the domain walls' lining; whether they were refused.
fn check_walls(scene: &Scene, out: &mut Vec<LimitProblem>) -> bool {
    let sim = &scene.simulation;
    let mut walls_refused = false;
    if sim.boundary_particles
        && sim.wall_boundary_particles
        && let Some((bs, h)) = boundary_spacing_and_radius(scene)
        && bs.is_finite()
        && bs > 0.0
    {
        let depth = lining_depth(bs, h);
        let points = wall_lining_points(&sim.domain, bs, depth * 0.999);
        if points > MAX_LINING_POINTS {
            walls_refused = true;
            let size = sim.domain.size();
            out.push((
                if sim.boundary_spacing.is_some() {
                    "simulation.boundary_spacing".into()
                } else {
                    "simulation.wall_boundary_particles".into()
                },
                sim.boundary_spacing
                    .map_or("true".into(), |b| b.to_string()),
                format!(
                    "lining the walls of the {} × {} × {} m domain {depth} m deep (boundary \
                     spacing {bs} m, interaction radius {h} m) takes {} lattice points; the \
                     solver lines at most {MAX_LINING_POINTS:.0e}: lower the fluids' spacing, \
                     or set simulation.wall_boundary_particles = false",
                    size.x,
                    size.y,
                    size.z,
                    count(points)
                ),
            ));
        }
    }
    walls_refused
}

/// Fluid and boundary particles of the whole run (`e`), and a scene that holds none.
fn check_particles(
    scene: &Scene,
    e: &MemoryEstimate,
    walls_refused: bool,
    out: &mut Vec<LimitProblem>,
) {
    if e.particles == 0.0 && !(scene.bodies.is_empty() && scene.emitters.is_empty()) {
        let (key, value, what) =
            match scene.bodies.first() {
                Some(b) => {
                    let k = scene.fluid_index(&b.fluid).unwrap_or(0);
                    (
                    format!("fluids[{k}].spacing"),
                    scene.fluids.get(k).map_or(String::new(), |f| f.spacing.to_string()),
                    "no body holds a particle at its fluid's spacing and no emitter runs before \
                     the end"
                        .to_string(),
                )
                }
                None => (
                    "emitters[0].start".into(),
                    scene.emitters[0].start.to_string(),
                    "no emitter runs before the end of the run".to_string(),
                ),
            };
        out.push((
            key,
            value,
            format!(
                "{what}: the scene holds no fluid particle to simulate (a body needs to be at \
                 least one spacing across)"
            ),
        ));
    }
    if e.particles > MAX_PARTICLES as f64 {
        let p = &e.stages[0].parts[0];
        out.push((
            p.key.clone(),
            p.value.clone(),
            format!(
                "the scene asks for {} fluid particles; the solver holds at most {MAX_PARTICLES}: {}",
                count(e.particles),
                p.advice
            ),
        ));
    }
    if e.boundary_particles > MAX_BOUNDARY_PARTICLES as f64 && !walls_refused {
        out.push((
            "simulation.boundary_particles".into(),
            "true".into(),
            format!(
                "the solids and walls need about {} boundary particles; the solver places at \
                 most {MAX_BOUNDARY_PARTICLES}: raise simulation.boundary_spacing or set \
                 boundary_particles = false on large solids",
                count(e.boundary_particles)
            ),
        ));
    }
}

/// The peak stage's memory against the `avail` bytes this machine has.
fn check_memory(e: &MemoryEstimate, avail: u64, out: &mut Vec<LimitProblem>) {
    if let Some(peak) = e.peak()
        && peak.bytes() > avail as f64
        && let Some(big) = peak.largest()
    {
        let parts: Vec<String> = peak
            .parts
            .iter()
            .filter(|p| p.bytes > 0.0)
            .map(|p| format!("{} = {}", p.what, Bytes(p.bytes)))
            .collect();
        out.push((
            big.key.clone(),
            big.value.clone(),
            format!(
                "`{}` would need about {} of memory ({}), more than the {} this machine has \
                 available; {}",
                peak.stage,
                Bytes(peak.bytes()),
                parts.join("; "),
                Bytes(avail as f64),
                big.advice
            ),
        ));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bytes_read_in_binary_units() {
        assert_eq!(Bytes(512.0).to_string(), "512 B");
        assert_eq!(Bytes(1536.0).to_string(), "1.5 KiB");
        assert_eq!(Bytes(3.0 * 1024f64.powi(3)).to_string(), "3.0 GiB");
        assert_eq!(count(25_000.0), "25000");
        assert_eq!(count(2.5e13), "2.50e13");
    }

    #[test]
    fn box_and_sphere_counts_match_the_lattice() {
        let b = BodyShape::Box {
            min: glam::Vec3::ZERO,
            max: glam::Vec3::new(0.25, 0.5, 0.2),
        };
        assert_eq!(body_particle_estimate(&b, 0.01), 25.0 * 50.0 * 20.0);
        let s = BodyShape::Sphere {
            center: glam::Vec3::ZERO,
            radius: 1.0,
        };
        let n = body_particle_estimate(&s, 0.1);
        assert!((n - 4188.8).abs() < 1.0, "{n}");
        assert_eq!(body_particle_estimate(&s, 0.0), 0.0);
    }

    #[test]
    fn machine_memory_is_read_where_proc_exists() {
        if std::path::Path::new("/proc/meminfo").exists() {
            let m = machine_memory().expect("MemAvailable or MemTotal");
            assert!(m > 1 << 20, "{m}");
        }
    }
}
