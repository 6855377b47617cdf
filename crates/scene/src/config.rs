//! The scene schema: every setting of a LiquidSim scene file (TOML), with its unit and default.
//!
//! It covers both pages of the thesis application's settings window (Příloha 1: "General settings"
//! and "Fluid settings") plus what the meshing and rendering stages need. Units are SI: metres,
//! seconds, kilograms; colours are linear RGB. Every table refuses unknown keys, so a typo is an
//! error, not a silently ignored setting. Semantic checks live in [`crate::validate`].

use std::path::{Path, PathBuf};

use glam::Vec3;
use serde::{Deserialize, Serialize};

use crate::motion::{Keyframe, Spin};
use crate::shape::{Aabb, Shape};

/// A linear RGB triple (each channel usually in `[0, 1]`, radiance may exceed 1).
pub type Rgb = Vec3;

/// A whole scene: simulation, fluids, solids and everything needed to mesh and render it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    /// Scene name; names the run directory `out/<name>/`. Default: the file's stem.
    #[serde(default)]
    pub name: String,
    /// Free text shown by `liquidsim check`. Default: empty.
    #[serde(default)]
    pub description: String,
    /// Time stepping, gravity, the walled domain and solver switches.
    pub simulation: Simulation,
    /// The fluids (any number, at least one); particles refer to them by index in this list.
    #[serde(default)]
    pub fluids: Vec<Fluid>,
    /// Blocks, spheres, mesh shapes and particle files of fluid, present at the start or inserted
    /// later ("insert mode").
    #[serde(default)]
    pub bodies: Vec<Body>,
    /// Particle generators ("spray"), thesis key `g`.
    #[serde(default)]
    pub emitters: Vec<Emitter>,
    /// Solid obstacles: walls, boxes, spheres, capsules, thin plates.
    #[serde(default)]
    pub solids: Vec<Solid>,
    /// Named surface materials for solids and the floor.
    #[serde(default)]
    pub materials: Vec<Material>,
    /// The ray tracer's camera.
    #[serde(default)]
    pub camera: Camera,
    /// Light sources (point and rectangular area lights).
    #[serde(default)]
    pub lights: Vec<Light>,
    /// Ray tracer settings.
    #[serde(default)]
    pub render: RenderSettings,
    /// Surface extraction (marching cubes) settings.
    #[serde(default)]
    pub mesh: MeshSettings,
}

/// Time stepping and solver switches (thesis "General settings").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Simulation {
    /// Simulated duration in seconds. Default 2 s. Ignored when `frames` is given.
    #[serde(default = "default_duration")]
    pub duration: f64,
    /// Number of output frames after frame 0; overrides `duration` when given.
    #[serde(default)]
    pub frames: Option<u32>,
    /// Output frames per second. Default 30.
    #[serde(default = "default_fps")]
    pub fps: f64,
    /// Fixed time step in seconds ("Simulation step size"); with `adaptive_step` the largest step.
    /// Default 0.001 s. Mutually exclusive with `substeps`.
    #[serde(default)]
    pub time_step: Option<f64>,
    /// Sub-steps per output frame: the fixed step becomes `1 / (fps * substeps)`.
    #[serde(default)]
    pub substeps: Option<u32>,
    /// Adaptive, CFL-like step from the largest particle speed ("Simulation variable step size").
    /// Default off.
    #[serde(default)]
    pub adaptive_step: bool,
    /// CFL number for the adaptive step: the largest speed may carry a particle this fraction of the
    /// interaction radius per step. Default 0.4.
    #[serde(default = "default_cfl")]
    pub cfl: f64,
    /// Smallest step the adaptive rule may take, in seconds; below it the run stops with an error.
    /// Default 1e-6 s.
    #[serde(default = "default_min_time_step")]
    pub min_time_step: f64,
    /// Gravitational acceleration in m/s². Default (0, −9.81, 0): y is up.
    #[serde(default = "default_gravity")]
    pub gravity: Vec3,
    /// The walled box the fluid lives in (metres); its six faces are always solid walls.
    pub domain: Aabb,
    /// Friction of the domain walls, μ in [0, 1]. Default 0.
    #[serde(default)]
    pub wall_friction: f32,
    /// Whether the domain walls get boundary particles (see `boundary_particles`). Default true.
    #[serde(default = "yes")]
    pub wall_boundary_particles: bool,
    /// Elastic springs between particles, Clavet §5 ("Fluid springs"). Default off.
    #[serde(default)]
    pub springs: bool,
    /// Double density relaxation, Clavet §4 ("Fluid density"). Default on.
    #[serde(default = "yes")]
    pub density_relaxation: bool,
    /// Viscosity impulses, Clavet §6. Default on.
    #[serde(default = "yes")]
    pub viscosity: bool,
    /// Fixed boundary particles lining solids (thesis Algorithm 2.1); off is the thesis'
    /// `no_ghosts` build. Default on.
    #[serde(default = "yes")]
    pub boundary_particles: bool,
    /// Lattice spacing of boundary particles as a fraction of the fluid spacing. Default: the
    /// solver's calibrated value.
    #[serde(default)]
    pub boundary_spacing: Option<f32>,
    /// Seed of every random choice (jittered lattices, emitter jitter). Default 0.
    #[serde(default)]
    pub seed: u64,
    /// Write a solver checkpoint every this many frames (for `--resume`). Default 1.
    #[serde(default = "default_checkpoint_every")]
    pub checkpoint_every: u32,
    /// Extra particle files written beside each `.lsf` frame ("Save particles to file"): any of
    /// `"vtk"` and `"ply"`. Default none.
    #[serde(default)]
    pub exports: Vec<ParticleFormat>,
}

/// A particle file format chosen for export.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ParticleFormat {
    /// LiquidSim's own binary frame `.lsf`.
    Lsf,
    /// Legacy VTK (ParaView).
    Vtk,
    /// Binary PLY point cloud (Blender, splashsurf).
    Ply,
}

/// How a fluid's pressure behaves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PressureModel {
    /// Pressure clamped at zero, no near pressure: stable, incompressible-looking water.
    #[default]
    Water,
    /// Clavet's unclamped pressure and near pressure: surface tension, blobs, honey.
    Cohesive,
}

/// One fluid's physical and optical properties (thesis "Fluid settings").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fluid {
    /// Unique name; bodies and emitters refer to it.
    pub name: String,
    /// Particle spacing s in metres: the lattice step of its bodies and the size of one particle.
    pub spacing: f32,
    /// Interaction radius h in metres. Default 2·spacing. Must exceed the spacing.
    #[serde(default)]
    pub interaction_radius: Option<f32>,
    /// Relative particle mass m_i (thesis "Mass", eq. 2.22). Default 1.
    #[serde(default = "one")]
    pub mass: f32,
    /// Diffusibility Φ_i (eq. 2.23): 1 keeps fluids apart, other values let them interpenetrate.
    /// Default 1.
    #[serde(default = "one")]
    pub diffusibility: f32,
    /// Repulsion pseudo-force ξ'_i (eq. 2.24): > 0 sharpens interfaces, < 0 draws fluids together.
    /// Default 0.
    #[serde(default)]
    pub repulsion: f32,
    /// Rest density ρ0 in kernel units (Σ(1−q)², dimensionless). Default: the density of the
    /// fluid's own lattice at its h/s, so a body starts at rest.
    #[serde(default)]
    pub rest_density: Option<f32>,
    /// Pressure regime. Default `"water"`.
    #[serde(default)]
    pub pressure: PressureModel,
    /// Target speed of sound c in m/s, from which the stiffness k is derived.
    /// Used when `stiffness` is absent. Default 25 m/s.
    #[serde(default)]
    pub speed_of_sound: Option<f32>,
    /// Stiffness k in m/s² (eq. 2.6, "Stiffness parameter"). Default: from `speed_of_sound`.
    #[serde(default)]
    pub stiffness: Option<f32>,
    /// Near stiffness k^near in m/s² (eq. 2.8). Default 0 (water); cohesive fluids use ~k.
    #[serde(default)]
    pub near_stiffness: f32,
    /// Spring stiffness k^spring in 1/s² (eq. 2.15). Default 0.
    #[serde(default)]
    pub spring_stiffness: f32,
    /// Plasticity constant α in 1/s (eqs. 2.13–2.14). Default 0.
    #[serde(default)]
    pub plasticity: f32,
    /// Deformation yield ratio γ, dimensionless (eq. 2.12). Default 0.1.
    #[serde(default = "default_yield_ratio")]
    pub yield_ratio: f32,
    /// Linear viscosity σ in 1/s (eq. 2.11, multiplies u in m/s): honey-like when large.
    /// Default 0.
    #[serde(default)]
    pub linear_viscosity: f32,
    /// Quadratic viscosity β in 1/m (eq. 2.11, multiplies u²): stops interpenetration. Default 0.
    #[serde(default)]
    pub quadratic_viscosity: f32,
    /// Kinematic viscosity ν in m²/s: a viscosity that also resists particles moving apart
    /// (`docs/solver.md` §5.1), calibrated so that the particle lattice in a uniform shear
    /// carries the stress ρ·ν·(shear rate). Water 1e-6. Default 0 (none).
    #[serde(default)]
    pub kinematic_viscosity: f32,
    /// Surface tension σ in N/m (water 0.0728): cohesion and curvature forces between fluid
    /// particles (Akinci et al. 2013, `docs/surface_tension.md`). Default 0 (none).
    #[serde(default)]
    pub surface_tension: f32,
    /// Adhesion to walls and solids, dimensionless: 0 no pull towards walls, 1 a wall pulls as
    /// the liquid itself would (acts with `surface_tension`). Default 0.
    #[serde(default)]
    pub adhesion: f32,
    /// Friction of this fluid against solids, μ in [0, 1]; a contact uses the product with the
    /// solid's friction (eq. 2.19). Default 1.
    #[serde(default = "one")]
    pub friction: f32,
    /// Refractive index n (render). Default 1.333 (water).
    #[serde(default = "default_fluid_ior")]
    pub refractive_index: f32,
    /// Molar absorptivity ε per RGB channel in L/(mol·m) (Beer–Lambert, eq. 3.2). Default 0.
    #[serde(default)]
    pub molar_absorptivity: Rgb,
    /// Molar concentration c in mol/L (eq. 3.2). Default 0.
    #[serde(default)]
    pub concentration: f32,
    /// Tint colour multiplied into a ray entering the fluid (Bikker). Default white (1, 1, 1).
    #[serde(default = "white")]
    pub tint: Rgb,
    /// Glossiness: blur size of reflected and refracted rays (eq. 4.1); 0 is a perfect mirror.
    /// Default 0.
    #[serde(default)]
    pub blur: f32,
}

/// Particle arrangement inside a body ("Particles insert mode").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Arrangement {
    /// A regular cubic lattice of the fluid's spacing.
    #[default]
    Lattice,
    /// The lattice with every particle moved by a reproducible random offset (`jitter`).
    Jittered,
}

/// A body of particles of one fluid: a block, a ball, a closed mesh or a particle file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Body {
    /// Name of the fluid the particles belong to.
    pub fluid: String,
    /// Its particles: `{ kind = "box", min, max }`, `{ kind = "sphere", center, radius }`,
    /// `{ kind = "mesh", path }` or `{ kind = "particles", path }` (see [`BodyShape`]).
    pub shape: BodyShape,
    /// Lattice or jittered lattice (boxes, spheres, meshes). Default lattice.
    #[serde(default)]
    pub arrangement: Arrangement,
    /// Largest random offset of a jittered particle, as a fraction of the spacing. Default 0.1.
    #[serde(default = "default_jitter")]
    pub jitter: f32,
    /// Initial velocity in m/s. Default 0.
    #[serde(default)]
    pub velocity: Vec3,
    /// Simulated time in seconds at which the body appears (insert mode, thesis key `*`). Default 0.
    #[serde(default)]
    pub insert_at: f64,
}

/// The region of a fluid body. Boxes, spheres and meshes are filled on the fluid's lattice
/// (cell-centred: the lattice is centred in the shape's bounding box, so a box of volume V holds
/// V/s³ particles); a particle file brings its own particles.
///
/// `path` of a mesh or particle file is relative to the directory of the scene file that names it
/// (an absolute path is used as is). `liquidsim simulate` copies the file into the run directory,
/// beside the scene copy, so later stages find it there.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum BodyShape {
    /// An axis-aligned box, corners in metres.
    Box {
        /// Lower corner.
        min: Vec3,
        /// Upper corner.
        max: Vec3,
    },
    /// A ball.
    Sphere {
        /// Centre in metres.
        center: Vec3,
        /// Radius in metres.
        radius: f32,
    },
    /// The inside of a closed triangle mesh, `{ kind = "mesh", path = "bunny.obj" }`: every
    /// lattice point inside the surface (ray parity along z) becomes a particle. The mesh must be
    /// closed: every edge shared by exactly two faces (vertices at identical positions count as
    /// one); an open mesh is refused.
    Mesh {
        /// Mesh file, OBJ (`v` and `f` lines) or PLY (`vertex` x y z and `face` vertex_indices),
        /// in metres before `scale` and `offset`. Required.
        path: PathBuf,
        /// Uniform scale applied to the file's coordinates (about the origin), dimensionless.
        /// Default 1.
        #[serde(default = "one")]
        scale: f32,
        /// Translation in metres applied after `scale`. Default 0.
        #[serde(default)]
        offset: Vec3,
    },
    /// The particles of a particle file, `{ kind = "particles", path = "frame.lsf" }`: an earlier
    /// run's frame or another simulator's output as the starting state. All of them belong to
    /// the body's fluid (fluid ids in the file are ignored); their velocity is the file's (zero
    /// where the file has none) plus the body's `velocity`. `arrangement` does not apply.
    Particles {
        /// Particle file: `.lsf`, `.vtk` or `.ply`, positions in metres before `scale` and
        /// `offset`. Required.
        path: PathBuf,
        /// Uniform scale applied to the file's positions and velocities (a change of units),
        /// dimensionless. Default 1.
        #[serde(default = "one")]
        scale: f32,
        /// Translation in metres applied after `scale`. Default 0.
        #[serde(default)]
        offset: Vec3,
    },
}

impl BodyShape {
    /// The file a mesh or particle body is read from (`None` for boxes and spheres).
    pub fn path(&self) -> Option<&Path> {
        match self {
            BodyShape::Mesh { path, .. } | BodyShape::Particles { path, .. } => Some(path),
            BodyShape::Box { .. } | BodyShape::Sphere { .. } => None,
        }
    }

    /// The shape's name in the scene file (`kind`).
    pub fn kind(&self) -> &'static str {
        match self {
            BodyShape::Box { .. } => "box",
            BodyShape::Sphere { .. } => "sphere",
            BodyShape::Mesh { .. } => "mesh",
            BodyShape::Particles { .. } => "particles",
        }
    }
}

/// A particle generator ("spray"): a round nozzle that shoots particles.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Emitter {
    /// Name of the fluid it emits.
    pub fluid: String,
    /// Nozzle centre in metres.
    pub position: Vec3,
    /// Emission direction (need not be normalised).
    pub direction: Vec3,
    /// Exit speed in m/s ("Fluid spray speed magnitude"). Default 1 m/s.
    #[serde(default = "one")]
    pub speed: f32,
    /// Particles per simulation step ("Fluid spray particles"). Default 10.
    #[serde(default = "default_particles_per_step")]
    pub particles_per_step: u32,
    /// Nozzle radius in metres. Default: twice the fluid spacing.
    #[serde(default)]
    pub radius: Option<f32>,
    /// Time the nozzle switches on, in seconds. Default 0.
    #[serde(default)]
    pub start: f64,
    /// Time the nozzle switches off, in seconds. Default: never.
    #[serde(default)]
    pub stop: Option<f64>,
    /// Optional back-and-forth sweep of the nozzle (thesis key `j`).
    #[serde(default)]
    pub sweep: Option<Sweep>,
    /// Cap on the particles this emitter may create in all. Default: no cap.
    #[serde(default)]
    pub max_particles: Option<u64>,
}

/// A left–right (triangle-wave) sweep of an emitter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sweep {
    /// Offset at the far end of the sweep, in metres: the nozzle moves from `position − offset`
    /// to `position + offset` and back.
    pub offset: Vec3,
    /// Duration of one full there-and-back cycle in seconds.
    pub period: f64,
}

/// A solid obstacle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Solid {
    /// Its geometry (see [`Shape`]).
    pub shape: Shape,
    /// Friction μ in [0, 1]: 0 slides freely, 1 sticks. Default 0.
    #[serde(default)]
    pub friction: f32,
    /// Name of a material in `[[materials]]`. Default: the renderer's grey diffuse.
    #[serde(default)]
    pub material: Option<String>,
    /// Whether the solid is lined with boundary particles. Default true.
    #[serde(default = "yes")]
    pub boundary_particles: bool,
    /// Whether the renderer draws it. Default true.
    #[serde(default = "yes")]
    pub visible: bool,
    /// Scripted path: keyframes `{ t, translate, rotate }` of the pose relative to the rest
    /// pose `shape` (see [`crate::motion`]), for a box, sphere, capsule or mesh (the solver
    /// refuses a moving plate or half-space). Default: none, the solid stays at rest.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub motion: Vec<Keyframe>,
    /// Constant rotation `{ axis, center, degrees_per_second }` from the rest pose at t = 0;
    /// exclusive with `motion`. Default: none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spin: Option<Spin>,
    /// Point in metres (rest frame) that keyframe rotations and a spin without `center` turn
    /// about. Default: the centre of the shape's bounding box (a half-space's `point`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pivot: Option<Vec3>,
}

/// A two-colour checker pattern on a material.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Checker {
    /// Diffuse colour of the odd squares (the even ones use the material's `diffuse`).
    pub color: Rgb,
    /// Edge length of one square in metres.
    pub size: f32,
}

/// A surface material (Phong, eq. 3.4, plus mirror and dielectric parts).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// Unique name; solids refer to it.
    pub name: String,
    /// Ambient colour (thesis' ambient term). Default black.
    #[serde(default)]
    pub ambient: Rgb,
    /// Diffuse albedo (Lambert). Default 0.8 grey.
    #[serde(default = "default_diffuse")]
    pub diffuse: Rgb,
    /// Specular colour of the energy-normalised Phong lobe. Default black.
    #[serde(default)]
    pub specular: Rgb,
    /// Phong exponent. Default 32.
    #[serde(default = "default_shininess")]
    pub shininess: f32,
    /// Fraction of light mirrored. Default 0.
    #[serde(default)]
    pub reflectivity: f32,
    /// Whether the material is a transparent dielectric (glass): Fresnel split, refraction.
    /// Default false.
    #[serde(default)]
    pub transparent: bool,
    /// Refractive index when transparent. Default 1.5.
    #[serde(default = "default_glass_ior")]
    pub refractive_index: f32,
    /// Molar absorptivity ε per channel in L/(mol·m), when transparent. Default 0.
    #[serde(default)]
    pub molar_absorptivity: Rgb,
    /// Concentration c in mol/L, when transparent. Default 0.
    #[serde(default)]
    pub concentration: f32,
    /// Tint applied to rays entering, when transparent. Default white.
    #[serde(default = "white")]
    pub tint: Rgb,
    /// Blur of reflected and refracted rays (eq. 4.1). Default 0.
    #[serde(default)]
    pub blur: f32,
    /// Optional checker pattern.
    #[serde(default)]
    pub checker: Option<Checker>,
}

/// The ray tracer's pinhole camera.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Camera {
    /// Eye position in metres. Default (0, 1, 3).
    #[serde(default = "default_camera_position")]
    pub position: Vec3,
    /// Point looked at. Default (0, 0.5, 0).
    #[serde(default = "default_camera_target")]
    pub target: Vec3,
    /// Up direction. Default +y.
    #[serde(default = "default_up")]
    pub up: Vec3,
    /// Vertical field of view in degrees. Default 45°.
    #[serde(default = "default_fov")]
    pub fov_y: f32,
    /// The thesis' alternative ("Ray Tracer viewplane size"): width and height of the view plane
    /// at unit distance from the eye, in metres; overrides `fov_y` when given.
    #[serde(default)]
    pub view_plane: Option<[f32; 2]>,
}

/// A light source.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Light {
    /// A point light of radiant intensity `intensity` in W/sr per channel.
    Point {
        /// Position in metres.
        position: Vec3,
        /// Radiant intensity in W/sr.
        intensity: Rgb,
    },
    /// A one-sided rectangular area light, emitting along `u × v`.
    Area {
        /// Centre in metres.
        center: Vec3,
        /// Half of one edge, as a vector (metres).
        u: Vec3,
        /// Half of the other edge, as a vector (metres).
        v: Vec3,
        /// Emitted radiance in W/(m²·sr).
        radiance: Rgb,
        /// Shadow samples per square metre of the light, on a jittered grid. Default 64.
        #[serde(default = "default_sample_density")]
        sample_density: f32,
    },
}

/// An output image format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ImageFormat {
    /// 8-bit sRGB PNG.
    Png,
    /// Linear-radiance OpenEXR.
    Exr,
}

/// A sphere drawn in front of the scene with the first fluid's material (thesis key `0`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PreviewSphere {
    /// Centre in metres.
    pub center: Vec3,
    /// Radius in metres ("Sphere radius").
    pub radius: f32,
}

/// Ray tracer settings ("Ray Tracer Resolution", "Supersampling subsamples", ...).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RenderSettings {
    /// Image width and height in pixels. Default 640 × 480.
    #[serde(default = "default_resolution")]
    pub resolution: [u32; 2],
    /// Samples per pixel, on a jittered sub-pixel grid. Default 16.
    #[serde(default = "default_supersamples")]
    pub supersamples: u32,
    /// Largest ray tree depth; samples that reach it are dropped from the pixel. Default 8.
    #[serde(default = "default_max_depth")]
    pub max_depth: u32,
    /// Rays carrying less energy than this are not traced. Default 0.01.
    #[serde(default = "default_min_energy")]
    pub min_energy: f32,
    /// Radiance of rays that leave the scene. Default black.
    #[serde(default)]
    pub background: Rgb,
    /// Ambient light multiplied by each material's ambient colour. Default black (off).
    #[serde(default)]
    pub ambient_light: Rgb,
    /// Images written per frame ("Save rendered images"). Default `["png"]`.
    #[serde(default = "default_outputs")]
    pub outputs: Vec<ImageFormat>,
    /// Edge of a render tile in pixels (the unit of parallel work and of checkpoints). Default 32.
    #[serde(default = "default_tile_size")]
    pub tile_size: u32,
    /// Seed of the sampler. Default 0.
    #[serde(default)]
    pub seed: u64,
    /// Optional preview sphere (thesis key `0`).
    #[serde(default)]
    pub preview_sphere: Option<PreviewSphere>,
    /// Caustics by photon mapping: light focused on diffuse surfaces through glass and liquid.
    /// When on, shadow rays stop at transparent surfaces and the light that crosses them comes
    /// from the caustic photon map instead. Default true (no effect in scenes without glass or
    /// liquid).
    #[serde(default = "yes")]
    pub caustics: bool,
    /// Caustic photons emitted towards the transparent objects per frame. Default 300 000 (with the default radius, 2.6 % block error
    /// against a 1024-spp path-traced reference in the glass sphere's caustic); at most
    /// 20 000 000 (a map holds up to 64 bytes a photon).
    #[serde(default = "default_photons")]
    pub photons: u32,
    /// Radius in metres of the disc over which photons are gathered at a diffuse hit (larger:
    /// smoother, more blurred caustics). Default 0.01 m.
    #[serde(default = "default_gather_radius")]
    pub gather_radius: f32,
    /// Light bounced between diffuse surfaces (a global photon map read by final-gather rays
    /// from every diffuse point an eye ray reaches). Default true. The thesis' constant
    /// `ambient_light` stays available beside it (zero by default).
    #[serde(default = "yes")]
    pub indirect: bool,
    /// Photons emitted from the lights in all directions for the global map, per frame.
    /// Default 100 000; at most 2 000 000 (each is stored at every diffuse surface it reaches,
    /// up to 33).
    #[serde(default = "default_global_photons")]
    pub global_photons: u32,
    /// Radius in metres over which the global map's irradiance is estimated (and the size of
    /// the cells it is precomputed in). Default 0.03 m.
    #[serde(default = "default_global_radius")]
    pub global_radius: f32,
    /// Final-gather rays per pixel at each diffuse point the pixel's eye rays reach, shared
    /// among its samples (each sample casts gather_rays / supersamples on average, the
    /// fraction by a coin). Default 16.
    #[serde(default = "default_gather_rays")]
    pub gather_rays: u32,
}

/// Surface extraction settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshSettings {
    /// Marching cubes cell edge in metres. Default half the smallest fluid spacing.
    #[serde(default)]
    pub cell_size: Option<f32>,
    /// Radius of the field's kernel in metres. Default twice the smallest fluid spacing.
    #[serde(default)]
    pub kernel_radius: Option<f32>,
    /// Iso level of the field, as a fraction of the field's value inside a rest lattice (with
    /// anisotropic kernels the field is compared against 0.55 times it, which keeps a large
    /// sphere's volume). Default 0.6.
    #[serde(default = "default_iso")]
    pub iso_level: f32,
    /// Vertex normals from the field gradient ("interpolated normals") instead of flat faces.
    /// Default true.
    #[serde(default = "yes")]
    pub smooth_normals: bool,
    /// Volume-keeping smoothing iterations after extraction. Default 0.
    #[serde(default)]
    pub smoothing_iterations: u32,
    /// Clip the surface against the scene's solids. Default true.
    #[serde(default = "yes")]
    pub clip_solids: bool,
    /// Clusters of fewer than this many particles (particles linked within the kernel radius)
    /// leave the mesh and are rendered as spheres of their volume filled with their fluid, and so
    /// are pieces of mesh under 50 triangles; 0 keeps every particle in the mesh and every piece.
    /// Default 120 (`docs/surface.md`, "Droplets").
    #[serde(default = "default_droplet_particles")]
    pub droplet_particles: u32,
    /// Anisotropic kernels: each particle's kernel an ellipsoid shaped by its neighbours, on a
    /// smoothed centre (flat calm surfaces, thin sheets; `docs/surface.md`). `false` gives the
    /// isotropic field. Default true.
    #[serde(default = "yes")]
    pub anisotropic: bool,
}

fn default_photons() -> u32 {
    300_000
}
fn default_gather_radius() -> f32 {
    0.01
}
fn default_global_photons() -> u32 {
    100_000
}
fn default_global_radius() -> f32 {
    0.03
}
fn default_gather_rays() -> u32 {
    16
}
fn yes() -> bool {
    true
}
fn default_droplet_particles() -> u32 {
    120
}
fn one() -> f32 {
    1.0
}
fn white() -> Rgb {
    Vec3::ONE
}
fn default_duration() -> f64 {
    2.0
}
fn default_fps() -> f64 {
    30.0
}
fn default_cfl() -> f64 {
    0.4
}
fn default_min_time_step() -> f64 {
    1e-6
}
fn default_gravity() -> Vec3 {
    Vec3::new(0.0, -9.81, 0.0)
}
fn default_checkpoint_every() -> u32 {
    1
}
fn default_yield_ratio() -> f32 {
    0.1
}
fn default_fluid_ior() -> f32 {
    1.333
}
fn default_glass_ior() -> f32 {
    1.5
}
fn default_jitter() -> f32 {
    0.1
}
fn default_particles_per_step() -> u32 {
    10
}
fn default_diffuse() -> Rgb {
    Vec3::splat(0.8)
}
fn default_shininess() -> f32 {
    32.0
}
fn default_camera_position() -> Vec3 {
    Vec3::new(0.0, 1.0, 3.0)
}
fn default_camera_target() -> Vec3 {
    Vec3::new(0.0, 0.5, 0.0)
}
fn default_up() -> Vec3 {
    Vec3::Y
}
fn default_fov() -> f32 {
    45.0
}
fn default_sample_density() -> f32 {
    64.0
}
fn default_resolution() -> [u32; 2] {
    [640, 480]
}
fn default_supersamples() -> u32 {
    16
}
fn default_max_depth() -> u32 {
    8
}
fn default_min_energy() -> f32 {
    0.01
}
fn default_outputs() -> Vec<ImageFormat> {
    vec![ImageFormat::Png]
}
fn default_tile_size() -> u32 {
    32
}
fn default_iso() -> f32 {
    0.6
}

impl Default for Camera {
    fn default() -> Self {
        Camera {
            position: default_camera_position(),
            target: default_camera_target(),
            up: default_up(),
            fov_y: default_fov(),
            view_plane: None,
        }
    }
}

impl Default for RenderSettings {
    fn default() -> Self {
        RenderSettings {
            resolution: default_resolution(),
            supersamples: default_supersamples(),
            max_depth: default_max_depth(),
            min_energy: default_min_energy(),
            background: Vec3::ZERO,
            ambient_light: Vec3::ZERO,
            outputs: default_outputs(),
            tile_size: default_tile_size(),
            seed: 0,
            preview_sphere: None,
            caustics: true,
            photons: default_photons(),
            gather_radius: default_gather_radius(),
            indirect: true,
            global_photons: default_global_photons(),
            global_radius: default_global_radius(),
            gather_rays: default_gather_rays(),
        }
    }
}

impl Default for MeshSettings {
    fn default() -> Self {
        MeshSettings {
            cell_size: None,
            kernel_radius: None,
            iso_level: default_iso(),
            smooth_normals: true,
            smoothing_iterations: 0,
            clip_solids: true,
            droplet_particles: default_droplet_particles(),
            anisotropic: true,
        }
    }
}

impl Simulation {
    /// Number of output frames after frame 0.
    pub fn frame_count(&self) -> u32 {
        match self.frames {
            Some(n) => n,
            None => (self.duration * self.fps).round().max(0.0) as u32,
        }
    }

    /// Interval between output frames in seconds.
    pub fn frame_interval(&self) -> f64 {
        1.0 / self.fps
    }

    /// Simulated time of output frame `n` in seconds, `n / fps`: the solver lands on it exactly,
    /// and the stages that have no particle frame at hand (the renderer, the exports) pose the
    /// moving solids at it.
    pub fn frame_time(&self, n: u64) -> f64 {
        n as f64 / self.fps
    }

    /// The fixed (or, when adaptive, the largest) time step in seconds.
    pub fn base_time_step(&self) -> f64 {
        match (self.time_step, self.substeps) {
            (Some(dt), _) => dt,
            (None, Some(n)) if n > 0 => self.frame_interval() / n as f64,
            _ => 0.001,
        }
    }

    /// Simulated time at the last output frame, in seconds.
    pub fn end_time(&self) -> f64 {
        self.frame_count() as f64 * self.frame_interval()
    }
}

impl Fluid {
    /// A fluid with the given name and spacing and every other setting at its default.
    pub fn new(name: impl Into<String>, spacing: f32) -> Self {
        Fluid {
            name: name.into(),
            spacing,
            interaction_radius: None,
            mass: 1.0,
            diffusibility: 1.0,
            repulsion: 0.0,
            rest_density: None,
            pressure: PressureModel::Water,
            speed_of_sound: None,
            stiffness: None,
            near_stiffness: 0.0,
            spring_stiffness: 0.0,
            plasticity: 0.0,
            yield_ratio: default_yield_ratio(),
            linear_viscosity: 0.0,
            quadratic_viscosity: 0.0,
            kinematic_viscosity: 0.0,
            surface_tension: 0.0,
            adhesion: 0.0,
            friction: 1.0,
            refractive_index: default_fluid_ior(),
            molar_absorptivity: Vec3::ZERO,
            concentration: 0.0,
            tint: Vec3::ONE,
            blur: 0.0,
        }
    }

    /// Interaction radius h in metres (default 2·spacing).
    pub fn h(&self) -> f32 {
        self.interaction_radius.unwrap_or(2.0 * self.spacing)
    }

    /// Default speed of sound in m/s when neither it nor the stiffness is given.
    pub const DEFAULT_SPEED_OF_SOUND: f32 = 25.0;

    /// Beer–Lambert absorption coefficient per metre and channel: ε·c (eq. 3.2).
    pub fn absorption(&self) -> Rgb {
        self.molar_absorptivity * self.concentration
    }
}

impl Material {
    /// A grey diffuse material with the given name.
    pub fn diffuse(name: impl Into<String>, diffuse: Rgb) -> Self {
        Material {
            name: name.into(),
            ambient: Vec3::ZERO,
            diffuse,
            specular: Vec3::ZERO,
            shininess: default_shininess(),
            reflectivity: 0.0,
            transparent: false,
            refractive_index: default_glass_ior(),
            molar_absorptivity: Vec3::ZERO,
            concentration: 0.0,
            tint: Vec3::ONE,
            blur: 0.0,
            checker: None,
        }
    }

    /// Beer–Lambert absorption coefficient per metre and channel: ε·c (eq. 3.2).
    pub fn absorption(&self) -> Rgb {
        self.molar_absorptivity * self.concentration
    }
}

impl Scene {
    /// Makes the relative `path` of every mesh and particle body and every mesh solid relative
    /// to `dir` (the scene file's directory) instead of the working directory; absolute paths
    /// stay as they are.
    pub fn resolve_paths(&mut self, dir: &Path) {
        for body in &mut self.bodies {
            if let BodyShape::Mesh { path, .. } | BodyShape::Particles { path, .. } =
                &mut body.shape
                && path.is_relative()
            {
                *path = dir.join(&*path);
            }
        }
        for solid in &mut self.solids {
            if let Shape::Mesh(m) = &mut solid.shape
                && m.path.is_relative()
            {
                m.path = dir.join(&m.path);
            }
        }
    }

    /// Reads and checks the file of every mesh solid whose geometry is not loaded yet; returns
    /// the index of each solid whose file could not be a solid, with the reason. Call it once the
    /// scene has passed validation (which counts the files' triangles against the limits).
    pub fn load_solid_meshes(&mut self) -> Vec<(usize, crate::trimesh::TriMeshError)> {
        let mut failed = Vec::new();
        for (i, solid) in self.solids.iter_mut().enumerate() {
            if let Shape::Mesh(m) = &mut solid.shape
                && m.geometry.is_none()
            {
                match crate::trimesh::TriMesh::read(&m.path, m.scale, m.rotate, m.translate) {
                    Ok(mesh) => m.geometry = Some(std::sync::Arc::new(mesh)),
                    Err(e) => failed.push((i, e)),
                }
            }
        }
        failed
    }

    /// Index of the fluid called `name`.
    pub fn fluid_index(&self, name: &str) -> Option<usize> {
        self.fluids.iter().position(|f| f.name == name)
    }

    /// The material called `name`.
    pub fn material(&self, name: &str) -> Option<&Material> {
        self.materials.iter().find(|m| m.name == name)
    }

    /// Smallest particle spacing of all fluids (metres), if there are fluids.
    pub fn min_spacing(&self) -> Option<f32> {
        self.fluids.iter().map(|f| f.spacing).reduce(f32::min)
    }

    /// Marching cubes cell size in metres (explicit or half the smallest spacing).
    pub fn mesh_cell_size(&self) -> Option<f32> {
        self.mesh
            .cell_size
            .or_else(|| self.min_spacing().map(|s| 0.5 * s))
    }

    /// Kernel radius of the surface field in metres (explicit or twice the smallest spacing).
    pub fn mesh_kernel_radius(&self) -> Option<f32> {
        self.mesh
            .kernel_radius
            .or_else(|| self.min_spacing().map(|s| 2.0 * s))
    }
}
