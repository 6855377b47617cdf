//! Loading a scene file and checking it. Parsing (syntax, types, unknown keys) stops at the first
//! error, as TOML parsers do; validation is a separate pass that reports **every** semantic
//! problem at once. Each problem names the file, the line and column of the offending value, its
//! key path (`fluids[1].rest_density`), the value and the reason.

use std::fmt;
use std::path::{Path, PathBuf};

use glam::Vec3;

use crate::config::{Arrangement, BodyShape, Camera, Light, Scene, Solid};
use crate::io;
use crate::motion::{AxisAngle, Keyframe, Rotation};
use crate::overrides::{self, Override, OverrideError};
use crate::populate::{ClosedMesh, PopulateError};
use crate::shape::{Aabb, Shape};

/// Largest `fluids[].adhesion`: twice the pull of a liquid on itself (past 1 a film spreads
/// anyway).
pub const MAX_ADHESION: f32 = 2.0;

/// One problem found in a scene file.
#[derive(Debug, Clone, PartialEq)]
pub struct Diagnostic {
    /// The scene file.
    pub file: PathBuf,
    /// 1-based line of the value (or of the nearest enclosing table when the key is absent).
    pub line: usize,
    /// 1-based column.
    pub column: usize,
    /// Key path, e.g. `fluids[1].rest_density`.
    pub path: String,
    /// The offending value as written (or a summary of it).
    pub value: String,
    /// Why it is wrong.
    pub reason: String,
    /// The `--set key.path=value` override the value came from, if it did not come from the
    /// file (then `line` and `column` are 0).
    pub set: Option<String>,
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(set) = &self.set {
            return write!(f, "--set {set}: {}", self.reason);
        }
        write!(
            f,
            "{}:{}:{}: {} = {}: {}",
            self.file.display(),
            self.line,
            self.column,
            self.path,
            self.value,
            self.reason
        )
    }
}

/// Why a scene could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    /// The file could not be read.
    #[error("cannot read scene file {}: {source}", file.display())]
    Read {
        /// The scene file.
        file: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// The TOML is malformed, has a wrong type or an unknown key.
    #[error("{}:{line}:{column}: {message}", file.display())]
    Parse {
        /// The scene file.
        file: PathBuf,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// The parser's message, with the key where it knows it.
        message: String,
    },
    /// The scene parsed but has semantic problems (all of them listed).
    #[error("{} has {} problem(s):\n{}", file.display(), problems.len(), list(problems))]
    Invalid {
        /// The scene file.
        file: PathBuf,
        /// Every problem found.
        problems: Vec<Diagnostic>,
    },
    /// A `--set` override is malformed, or the value it gives has the wrong type or key.
    #[error(transparent)]
    Override(#[from] OverrideError),
}

fn list(problems: &[Diagnostic]) -> String {
    problems
        .iter()
        .map(|p| format!("  {p}"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// Reads, parses and validates the scene file at `path`.
pub fn load_scene(path: &Path) -> Result<Scene, SceneError> {
    load_scene_with(path, &[]).map(|(scene, _)| scene)
}

/// Reads the scene file at `path`, applies `overrides` (`--set key.path=value`) and parses and
/// validates the result; returns the scene and the edited text (what a run directory records).
pub fn load_scene_with(path: &Path, overrides: &[Override]) -> Result<(Scene, String), SceneError> {
    let text = std::fs::read_to_string(path).map_err(|source| SceneError::Read {
        file: path.to_path_buf(),
        source,
    })?;
    parse_scene_with(&text, path, overrides)
}

/// Parses and validates scene text; `file` names it in messages, supplies the default name, and
/// its directory is where the relative paths of mesh and particle bodies start.
pub fn parse_scene(text: &str, file: &Path) -> Result<Scene, SceneError> {
    parse_scene_with(text, file, &[]).map(|(scene, _)| scene)
}

/// Applies `overrides` to scene text, then parses and validates it; returns the scene and the
/// edited text. A problem in a value that an override gave is reported as
/// `--set key.path=value: reason`; every other problem at its line and column of `text`.
pub fn parse_scene_with(
    text: &str,
    file: &Path,
    overrides: &[Override],
) -> Result<(Scene, String), SceneError> {
    let edited = overrides::apply(text, overrides)?;
    // The last override of a key is the one that counts.
    let origin = |path: &str| overrides.iter().rev().find(|o| o.covers(path));
    let mut scene: Scene = toml::from_str(&edited).map_err(|e| {
        let at = e.span().map_or(0, |s| s.start);
        let path = SpanIndex::new(&edited).path_at(at);
        let message = e.message().trim().to_string();
        if let Some(o) = origin(&path) {
            return SceneError::Override(OverrideError {
                given: o.to_string(),
                reason: message,
            });
        }
        let (line, column) = if overrides.is_empty() || path.is_empty() {
            line_col(&edited, at)
        } else {
            SpanIndex::new(text).locate(&path, text)
        };
        SceneError::Parse {
            file: file.to_path_buf(),
            line,
            column,
            message: if path.is_empty() {
                message
            } else {
                format!("{path}: {message}")
            },
        }
    })?;
    scene.resolve_paths(file.parent().unwrap_or(Path::new("")));
    if scene.name.is_empty() {
        scene.name = file
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "scene".into());
    }
    let mut problems = check(&scene);
    if problems.is_empty() {
        // The mesh solids' files, counted against the limits above, can now be read.
        for (i, e) in scene.load_solid_meshes() {
            let value = match &scene.solids[i].shape {
                Shape::Mesh(m) => format!("{:?}", m.path.display().to_string()),
                _ => String::new(),
            };
            problems.push(Problem {
                path: format!("solids[{i}].shape.path"),
                value,
                reason: e.to_string(),
            });
        }
    }
    if problems.is_empty() {
        return Ok((scene, edited));
    }
    let spans = SpanIndex::new(text);
    let problems = problems
        .into_iter()
        .map(|p| {
            let set = origin(&p.path).map(|o| o.to_string());
            let (line, column) = match set {
                Some(_) => (0, 0),
                None => spans.locate(&p.path, text),
            };
            Diagnostic {
                file: file.to_path_buf(),
                line,
                column,
                path: p.path,
                value: p.value,
                reason: p.reason,
                set,
            }
        })
        .collect();
    Err(SceneError::Invalid {
        file: file.to_path_buf(),
        problems,
    })
}

/// `text` (a scene file, `file` naming it in errors) with the `shape.path` of the given bodies
/// replaced, `(body index, new path)`; comments and layout stay as written. Used to point the
/// scene copy of a run directory at copies of the mesh and particle files.
pub fn with_body_paths(
    text: &str,
    file: &Path,
    paths: &[(usize, String)],
) -> Result<String, SceneError> {
    with_shape_paths(text, file, "bodies", paths)
}

/// `text` with the `shape.path` of the given mesh solids replaced, `(solid index, new path)`, as
/// [`with_body_paths`] does for bodies.
pub fn with_solid_paths(
    text: &str,
    file: &Path,
    paths: &[(usize, String)],
) -> Result<String, SceneError> {
    with_shape_paths(text, file, "solids", paths)
}

/// The `shape.path` of entries of the array of tables `table` replaced.
fn with_shape_paths(
    text: &str,
    file: &Path,
    table: &str,
    paths: &[(usize, String)],
) -> Result<String, SceneError> {
    let parse_error = |at: usize, message: String| {
        let (line, column) = line_col(text, at);
        SceneError::Parse {
            file: file.to_path_buf(),
            line,
            column,
            message,
        }
    };
    let mut doc: toml_edit::DocumentMut = text.parse().map_err(|e: toml_edit::TomlError| {
        parse_error(
            e.span().map_or(0, |s| s.start),
            e.message().trim().to_string(),
        )
    })?;
    for (index, new) in paths {
        let value = doc
            .get_mut(table)
            .and_then(|b| b.get_mut(*index))
            .and_then(|b| b.get_mut("shape"))
            .and_then(|s| s.get_mut("path"))
            .and_then(|p| p.as_value_mut());
        let Some(value) = value else {
            return Err(parse_error(
                0,
                format!("{table}[{index}].shape.path: no such key"),
            ));
        };
        let decor = value.decor().clone();
        *value = toml_edit::Value::from(new.as_str());
        *value.decor_mut() = decor;
    }
    Ok(doc.to_string())
}

/// A problem before it is located in the file.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    /// Key path.
    pub path: String,
    /// Offending value.
    pub value: String,
    /// Reason.
    pub reason: String,
}

struct Checker {
    problems: Vec<Problem>,
}

impl Checker {
    fn fail(
        &mut self,
        path: impl Into<String>,
        value: impl fmt::Display,
        reason: impl Into<String>,
    ) {
        self.problems.push(Problem {
            path: path.into(),
            value: value.to_string(),
            reason: reason.into(),
        });
    }

    fn finite<T: Copy + Into<f64> + fmt::Display>(&mut self, path: &str, v: T) -> bool {
        if v.into().is_finite() {
            true
        } else {
            self.fail(path, v, "must be a finite number");
            false
        }
    }

    fn positive<T: Copy + Into<f64> + fmt::Display>(&mut self, path: &str, v: T) {
        if self.finite(path, v) && v.into() <= 0.0 {
            self.fail(path, v, "must be positive");
        }
    }

    fn non_negative<T: Copy + Into<f64> + fmt::Display>(&mut self, path: &str, v: T) {
        if self.finite(path, v) && v.into() < 0.0 {
            self.fail(path, v, "must not be negative");
        }
    }

    fn unit<T: Copy + Into<f64> + fmt::Display>(&mut self, path: &str, v: T) {
        if self.finite(path, v) && !(0.0..=1.0).contains(&v.into()) {
            self.fail(path, v, "must lie in [0, 1]");
        }
    }

    fn vec(&mut self, path: &str, v: Vec3) -> bool {
        if v.is_finite() {
            true
        } else {
            self.fail(path, fmt_vec(v), "every component must be a finite number");
            false
        }
    }

    fn nonzero_vec(&mut self, path: &str, v: Vec3) {
        if self.vec(path, v) && v.length_squared() == 0.0 {
            self.fail(path, fmt_vec(v), "must not be the zero vector");
        }
    }

    fn colour(&mut self, path: &str, v: Vec3) {
        if self.vec(path, v) && v.min_element() < 0.0 {
            self.fail(path, fmt_vec(v), "colour channels must not be negative");
        }
    }

    /// The optical settings fluids and transparent materials share; `prefix` ends with a dot.
    fn optics(
        &mut self,
        prefix: &str,
        ior: f32,
        absorptivity: Vec3,
        concentration: f32,
        tint: Vec3,
        blur: f32,
    ) {
        let k = |key: &str| format!("{prefix}{key}");
        if self.finite(&k("refractive_index"), ior) && ior < 1.0 {
            self.fail(k("refractive_index"), ior, "must be at least 1");
        }
        self.colour(&k("molar_absorptivity"), absorptivity);
        self.non_negative(&k("concentration"), concentration);
        self.colour(&k("tint"), tint);
        self.non_negative(&k("blur"), blur);
    }

    /// Reports a mesh or particle body whose bounding box `lo..hi` leaves `domain`.
    fn body_in_domain(&mut self, path: &str, lo: Vec3, hi: Vec3, domain: Option<&Aabb>) {
        if let Some(d) = domain
            && !(d.contains(lo) && d.contains(hi))
        {
            self.fail(
                path,
                format!("bounds {} .. {}", fmt_vec(lo), fmt_vec(hi)),
                format!(
                    "body reaches outside the simulation domain {} .. {}",
                    fmt_vec(d.min),
                    fmt_vec(d.max)
                ),
            );
        }
    }

    fn aabb(&mut self, path: &str, b: &Aabb) -> bool {
        let ok = self.vec(&format!("{path}.min"), b.min) & self.vec(&format!("{path}.max"), b.max);
        if ok && !b.max.cmpgt(b.min).all() {
            self.fail(
                format!("{path}.max"),
                fmt_vec(b.max),
                format!("must exceed min = {} on every axis", fmt_vec(b.min)),
            );
            return false;
        }
        ok
    }
}

/// Formats a vector as TOML would write it.
pub fn fmt_vec(v: Vec3) -> String {
    format!("[{}, {}, {}]", v.x, v.y, v.z)
}

/// Every semantic problem of a parsed scene (empty when it is valid), including the stages'
/// limits and whether the scene fits in this machine's memory ([`crate::limits`]).
pub fn check(scene: &Scene) -> Vec<Problem> {
    check_with_memory(scene, crate::limits::machine_memory())
}

/// [`check`] against `available` bytes of memory (`None`: no memory check).
pub fn check_with_memory(scene: &Scene, available: Option<u64>) -> Vec<Problem> {
    let mut problems = check_values(scene);
    // The limits and the estimate are arithmetic on values already known to be sound.
    if problems.is_empty() {
        for (path, value, reason) in crate::limits::check(scene, available) {
            problems.push(Problem {
                path,
                value,
                reason,
            });
        }
    }
    problems
}

/// The largest `[mesh] droplet_particles`.
pub const MAX_DROPLET_PARTICLES: u32 = 100_000;

fn check_values(scene: &Scene) -> Vec<Problem> {
    let mut c = Checker {
        problems: Vec::new(),
    };
    let domain_ok = check_simulation(&mut c, scene);
    check_fluids(&mut c, scene);
    check_bodies(&mut c, scene, domain_ok);
    check_emitters(&mut c, scene, domain_ok);
    check_materials(&mut c, scene);
    check_solids(&mut c, scene);
    check_camera(&mut c, scene);
    check_lights(&mut c, scene);
    check_render(&mut c, scene);
    check_mesh(&mut c, scene);
    c.problems
}

/// `[simulation]`; whether its domain is a valid box (the bodies and emitters are checked
/// against it only then).
fn check_simulation(c: &mut Checker, scene: &Scene) -> bool {
    let sim = &scene.simulation;
    c.positive("simulation.duration", sim.duration);
    c.positive("simulation.fps", sim.fps);
    if let Some(f) = sim.frames
        && f == 0
    {
        c.fail("simulation.frames", f, "must be at least 1");
    }
    if let Some(dt) = sim.time_step {
        c.positive("simulation.time_step", dt);
        if dt.is_finite() && sim.fps.is_finite() && sim.fps > 0.0 && dt > 1.0 / sim.fps {
            c.fail(
                "simulation.time_step",
                dt,
                format!(
                    "is longer than one frame interval (1/fps = {} s)",
                    1.0 / sim.fps
                ),
            );
        }
    }
    if let Some(n) = sim.substeps {
        if n == 0 {
            c.fail("simulation.substeps", n, "must be at least 1");
        }
        if sim.time_step.is_some() {
            c.fail(
                "simulation.substeps",
                n,
                "give either time_step or substeps, not both",
            );
        }
    }
    c.positive("simulation.cfl", sim.cfl);
    c.positive("simulation.min_time_step", sim.min_time_step);
    c.vec("simulation.gravity", sim.gravity);
    let domain_ok = c.aabb("simulation.domain", &sim.domain);
    c.unit("simulation.wall_friction", sim.wall_friction);
    if let Some(s) = sim.boundary_spacing {
        c.positive("simulation.boundary_spacing", s);
    }
    if sim.checkpoint_every == 0 {
        c.fail("simulation.checkpoint_every", 0, "must be at least 1");
    }
    domain_ok
}

/// `[[fluids]]`: names, spacings, the solver's coefficients and the optics.
fn check_fluids(c: &mut Checker, scene: &Scene) {
    if scene.fluids.is_empty() {
        c.fail(
            "fluids",
            "[]",
            "a scene needs at least one fluid ([[fluids]])",
        );
    }
    if scene.fluids.len() > u16::MAX as usize {
        c.fail(
            "fluids",
            scene.fluids.len(),
            "too many fluids (at most 65535)",
        );
    }
    for (i, f) in scene.fluids.iter().enumerate() {
        let p = |k: &str| format!("fluids[{i}].{k}");
        if f.name.trim().is_empty() {
            c.fail(p("name"), "\"\"", "must not be empty");
        }
        if let Some(j) = scene.fluids[..i].iter().position(|g| g.name == f.name) {
            c.fail(
                p("name"),
                format!("{:?}", f.name),
                format!("fluid name already used by fluids[{j}]"),
            );
        }
        c.positive(&p("spacing"), f.spacing);
        if let Some(h) = f.interaction_radius {
            c.positive(&p("interaction_radius"), h);
            if h.is_finite() && f.spacing.is_finite() && h > 0.0 && h <= f.spacing {
                c.fail(
                    p("interaction_radius"),
                    h,
                    format!(
                        "h must exceed the particle spacing ({}) or particles have no neighbours",
                        f.spacing
                    ),
                );
            }
        }
        c.positive(&p("mass"), f.mass);
        c.positive(&p("diffusibility"), f.diffusibility);
        c.finite(&p("repulsion"), f.repulsion);
        if let Some(r) = f.rest_density {
            c.positive(&p("rest_density"), r);
        }
        if let Some(v) = f.speed_of_sound {
            c.positive(&p("speed_of_sound"), v);
        }
        if let Some(k) = f.stiffness {
            c.non_negative(&p("stiffness"), k);
        }
        c.non_negative(&p("near_stiffness"), f.near_stiffness);
        c.non_negative(&p("spring_stiffness"), f.spring_stiffness);
        c.non_negative(&p("plasticity"), f.plasticity);
        c.non_negative(&p("yield_ratio"), f.yield_ratio);
        c.non_negative(&p("linear_viscosity"), f.linear_viscosity);
        c.non_negative(&p("quadratic_viscosity"), f.quadratic_viscosity);
        c.non_negative(&p("kinematic_viscosity"), f.kinematic_viscosity);
        c.non_negative(&p("surface_tension"), f.surface_tension);
        check_capillary_step(c, scene, i, f);
        check_viscous_step(c, scene, i, f);
        if c.finite(&p("adhesion"), f.adhesion) && !(0.0..=MAX_ADHESION).contains(&f.adhesion) {
            c.fail(
                p("adhesion"),
                f.adhesion,
                format!(
                    "must lie in [0, {MAX_ADHESION}] (1: a wall pulls as the liquid itself does)"
                ),
            );
        }
        c.unit(&p("friction"), f.friction);
        c.optics(
            &p(""),
            f.refractive_index,
            f.molar_absorptivity,
            f.concentration,
            f.tint,
            f.blur,
        );
    }
}

/// A surface tension whose capillary waves of the particle scale the time step must resolve:
/// a free drop stays whole up to half of √(ρs³/(2πσ)) and evaporates into single particles at
/// 0.8 of it (docs/surface_tension.md).
fn check_capillary_step(c: &mut Checker, scene: &Scene, i: usize, f: &crate::config::Fluid) {
    let p = |k: &str| format!("fluids[{i}].{k}");
    if f.surface_tension > 0.0 && f.surface_tension.is_finite() && f.spacing > 0.0 {
        let rho = 1000.0 * f.mass as f64;
        let limit = 0.5
            * (rho * (f.spacing as f64).powi(3)
                / (2.0 * std::f64::consts::PI * f.surface_tension as f64))
                .sqrt();
        let dt = scene.simulation.base_time_step();
        if dt > limit {
            c.fail(
                p("surface_tension"),
                f.surface_tension,
                format!(
                    "needs a time step of at most {limit:.3e} s (half the capillary step \
                     √(ρs³/(2πσ)) at spacing {} m), the scene's is {dt} s; lower \
                     simulation.time_step or the surface tension",
                    f.spacing
                ),
            );
        }
    }
}

/// A kinematic viscosity the explicit step can integrate: the impulses of a lattice at h = 2s
/// damp a particle's velocity relative to its neighbours at the rate 4ν·Σ(1−q)r̂ₓ² / Σ(1−q)r²r̂ₓ²r̂ᵧ²,
/// which overshoots (the velocity changes sign and grows) past ν·dt/s² = 0.19; half of that is
/// allowed (`docs/solver.md` §5.1).
fn check_viscous_step(c: &mut Checker, scene: &Scene, i: usize, f: &crate::config::Fluid) {
    let nu = f.kinematic_viscosity as f64;
    if nu > 0.0 && nu.is_finite() && f.spacing > 0.0 {
        let s2 = (f.spacing as f64).powi(2);
        let dt = scene.simulation.base_time_step();
        let limit = MAX_VISCOUS_NUMBER * s2 / nu;
        if dt > limit {
            c.fail(
                format!("fluids[{i}].kinematic_viscosity"),
                f.kinematic_viscosity,
                format!(
                    "needs a time step of at most {limit:.3e} s (ν·dt/s² ≤ {MAX_VISCOUS_NUMBER} \
                     at spacing {} m), the scene's is {dt} s; lower simulation.time_step or \
                     the viscosity",
                    f.spacing
                ),
            );
        }
    }
}

/// The largest ν·dt/s² a `fluids[].kinematic_viscosity` may ask for (checked by `check_viscous_step`).
pub const MAX_VISCOUS_NUMBER: f64 = 0.09;

/// A fluid named by `path` must exist.
fn fluid_known(c: &mut Checker, scene: &Scene, path: String, name: &str) {
    if scene.fluid_index(name).is_none() {
        let known: Vec<&str> = scene.fluids.iter().map(|f| f.name.as_str()).collect();
        c.fail(
            path,
            format!("{name:?}"),
            format!("no fluid of that name (known: {})", known.join(", ")),
        );
    }
}

/// A material named by `path` must exist.
fn material_known(c: &mut Checker, scene: &Scene, path: String, name: &str) {
    if scene.material(name).is_none() {
        c.fail(
            path,
            format!("{name:?}"),
            "no material of that name in [[materials]]",
        );
    }
}

/// `[[bodies]]`: fluid, shape inside the domain, jitter, velocity, insertion time.
fn check_bodies(c: &mut Checker, scene: &Scene, domain_ok: bool) {
    for (i, b) in scene.bodies.iter().enumerate() {
        let p = |k: &str| format!("bodies[{i}].{k}");
        fluid_known(c, scene, p("fluid"), &b.fluid);
        check_body_shape(c, scene, i, b, domain_ok);
        c.unit(&p("jitter"), b.jitter);
        c.vec(&p("velocity"), b.velocity);
        c.non_negative(&p("insert_at"), b.insert_at);
    }
}

/// The shape of `bodies[i]`: valid, readable (mesh and particle files) and inside the domain.
fn check_body_shape(
    c: &mut Checker,
    scene: &Scene,
    i: usize,
    b: &crate::config::Body,
    domain_ok: bool,
) {
    let sim = &scene.simulation;
    let p = |k: &str| format!("bodies[{i}].{k}");
    match b.shape {
        BodyShape::Box { min, max } => {
            if c.aabb(&p("shape"), &Aabb { min, max }) && domain_ok {
                let inside = Aabb { min, max };
                if !(sim.domain.contains(inside.min) && sim.domain.contains(inside.max)) {
                    c.fail(
                        p("shape"),
                        format!("box {} .. {}", fmt_vec(min), fmt_vec(max)),
                        "body reaches outside the simulation domain",
                    );
                }
            }
        }
        BodyShape::Sphere { center, radius } => {
            let ok = c.vec(&p("shape.center"), center);
            c.positive(&p("shape.radius"), radius);
            if ok
                && domain_ok
                && radius.is_finite()
                && (!sim.domain.contains(center - Vec3::splat(radius))
                    || !sim.domain.contains(center + Vec3::splat(radius)))
            {
                c.fail(
                    p("shape"),
                    format!("sphere at {} radius {radius}", fmt_vec(center)),
                    "body reaches outside the simulation domain",
                );
            }
        }
        BodyShape::Mesh {
            ref path,
            scale,
            offset,
        } => {
            c.positive(&p("shape.scale"), scale);
            if c.vec(&p("shape.offset"), offset) && scale.is_finite() && scale > 0.0 {
                match ClosedMesh::read(path, scale, offset) {
                    Ok(mesh) => {
                        let (lo, hi) = mesh.bounds();
                        c.body_in_domain(&p("shape"), lo, hi, domain_ok.then_some(&sim.domain));
                    }
                    Err(e) => c.fail(
                        p("shape.path"),
                        format!("{:?}", path.display().to_string()),
                        e.reason(),
                    ),
                }
            }
        }
        BodyShape::Particles {
            ref path,
            scale,
            offset,
        } => {
            c.positive(&p("shape.scale"), scale);
            if b.arrangement != Arrangement::Lattice {
                c.fail(
                    p("arrangement"),
                    "\"jittered\"",
                    "a particle-file body keeps the file's positions; jitter applies to boxes, spheres and meshes",
                );
            }
            if c.vec(&p("shape.offset"), offset) && scale.is_finite() && scale > 0.0 {
                match io::read_particles(path) {
                    Ok(frame) if frame.is_empty() => c.fail(
                        p("shape.path"),
                        format!("{:?}", path.display().to_string()),
                        "the file holds no particles",
                    ),
                    Ok(frame) => {
                        let (lo, hi) = frame
                            .positions
                            .iter()
                            .fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(lo, hi), &q| {
                                (lo.min(q), hi.max(q))
                            });
                        c.body_in_domain(
                            &p("shape"),
                            lo * scale + offset,
                            hi * scale + offset,
                            domain_ok.then_some(&sim.domain),
                        );
                    }
                    Err(e) => c.fail(
                        p("shape.path"),
                        format!("{:?}", path.display().to_string()),
                        PopulateError::from(e).reason(),
                    ),
                }
            }
        }
    }
}

/// `[[emitters]]`: fluid, position and sweep inside the domain, rates and times.
fn check_emitters(c: &mut Checker, scene: &Scene, domain_ok: bool) {
    let sim = &scene.simulation;
    for (i, e) in scene.emitters.iter().enumerate() {
        let p = |k: &str| format!("emitters[{i}].{k}");
        fluid_known(c, scene, p("fluid"), &e.fluid);
        if c.vec(&p("position"), e.position) && domain_ok && !sim.domain.contains(e.position) {
            c.fail(
                p("position"),
                fmt_vec(e.position),
                format!(
                    "emitter outside the simulation domain {} .. {}",
                    fmt_vec(sim.domain.min),
                    fmt_vec(sim.domain.max)
                ),
            );
        }
        c.nonzero_vec(&p("direction"), e.direction);
        c.non_negative(&p("speed"), e.speed);
        if e.particles_per_step == 0 {
            c.fail(p("particles_per_step"), 0, "must be at least 1");
        }
        if let Some(r) = e.radius {
            c.positive(&p("radius"), r);
        }
        c.non_negative(&p("start"), e.start);
        if let Some(stop) = e.stop
            && c.finite(&p("stop"), stop)
            && stop <= e.start
        {
            c.fail(
                p("stop"),
                stop,
                format!("must be later than start = {}", e.start),
            );
        }
        if let Some(s) = &e.sweep {
            c.vec(&p("sweep.offset"), s.offset);
            c.positive(&p("sweep.period"), s.period);
            if domain_ok
                && s.offset.is_finite()
                && (!sim.domain.contains(e.position + s.offset)
                    || !sim.domain.contains(e.position - s.offset))
            {
                c.fail(
                    p("sweep.offset"),
                    fmt_vec(s.offset),
                    "the sweep carries the emitter outside the simulation domain",
                );
            }
        }
    }
}

/// `[[materials]]`: unique names, colours, optics, checker.
fn check_materials(c: &mut Checker, scene: &Scene) {
    for (i, m) in scene.materials.iter().enumerate() {
        let p = |k: &str| format!("materials[{i}].{k}");
        if let Some(j) = scene.materials[..i].iter().position(|n| n.name == m.name) {
            c.fail(
                p("name"),
                format!("{:?}", m.name),
                format!("material name already used by materials[{j}]"),
            );
        }
        c.colour(&p("ambient"), m.ambient);
        c.colour(&p("diffuse"), m.diffuse);
        c.colour(&p("specular"), m.specular);
        c.non_negative(&p("shininess"), m.shininess);
        c.unit(&p("reflectivity"), m.reflectivity);
        c.optics(
            &p(""),
            m.refractive_index,
            m.molar_absorptivity,
            m.concentration,
            m.tint,
            m.blur,
        );
        if let Some(ch) = &m.checker {
            c.colour(&p("checker.color"), ch.color);
            c.positive(&p("checker.size"), ch.size);
        }
    }
}

/// `[[solids]]`: shapes, friction, materials.
fn check_solids(c: &mut Checker, scene: &Scene) {
    for (i, s) in scene.solids.iter().enumerate() {
        let p = |k: &str| format!("solids[{i}].{k}");
        check_shape(c, &p("shape"), &s.shape);
        c.unit(&p("friction"), s.friction);
        if let Some(m) = &s.material {
            material_known(c, scene, p("material"), m);
        }
        check_motion(c, &format!("solids[{i}]"), s);
    }
}

/// A solid's `motion` keyframes, `spin` and `pivot`.
fn check_motion(c: &mut Checker, path: &str, s: &Solid) {
    let k = |key: &str| format!("{path}.{key}");
    if let Some(p) = s.pivot {
        c.vec(&k("pivot"), p);
    }
    if let Some(spin) = &s.spin {
        if !s.motion.is_empty() {
            c.fail(
                k("spin"),
                "{ .. }",
                "a solid has either motion keyframes or a spin, not both",
            );
        }
        c.nonzero_vec(&k("spin.axis"), spin.axis);
        c.finite(&k("spin.degrees_per_second"), spin.degrees_per_second);
        if let Some(centre) = spin.center {
            c.vec(&k("spin.center"), centre);
        }
    }
    for (j, key) in s.motion.iter().enumerate() {
        let kp = |f: &str| format!("{path}.motion[{j}].{f}");
        if c.finite(&kp("t"), key.t)
            && j > 0
            && s.motion[j - 1].t.is_finite()
            && key.t <= s.motion[j - 1].t
        {
            c.fail(
                kp("t"),
                key.t,
                format!(
                    "keyframe times must increase: the previous keyframe is at t = {}",
                    s.motion[j - 1].t
                ),
            );
        }
        c.vec(&kp("translate"), key.translate);
        match key.rotate {
            Some(Rotation::AxisAngle(AxisAngle { axis, degrees })) => {
                c.nonzero_vec(&kp("rotate.axis"), axis);
                c.finite(&kp("rotate.degrees"), degrees);
            }
            Some(Rotation::Euler(angles)) if !angles.iter().all(|a| a.is_finite()) => {
                c.fail(
                    kp("rotate"),
                    format!("{angles:?}"),
                    "every Euler angle must be a finite number of degrees",
                );
            }
            _ => {}
        }
        if j > 0
            && let Some(turn) = same_axis_turn(&s.motion[j - 1], key)
            && turn.abs() >= 180.0
        {
            c.fail(
                kp("rotate.degrees"),
                turn,
                "turns 180° or more since the previous keyframe; a segment turns the short way \
                 round (slerp): add a keyframe in between, or use spin for steady turning",
            );
        }
    }
}

/// The angle in degrees between two keyframes turning about the same axis (or from none).
fn same_axis_turn(a: &Keyframe, b: &Keyframe) -> Option<f64> {
    let angle = |k: &Keyframe| match k.rotate {
        Some(Rotation::AxisAngle(r)) => Some((Some(r.axis.normalize_or_zero()), r.degrees)),
        None => Some((None, 0.0)),
        Some(Rotation::Euler(_)) => None,
    };
    let ((axis_a, da), (axis_b, db)) = (angle(a)?, angle(b)?);
    match (axis_a, axis_b) {
        (Some(x), Some(y)) if (x - y).length() > 1e-6 => None,
        (None, None) => None,
        _ => Some(db - da),
    }
}

/// `[camera]`: a view direction, an up vector not along it, the field of view.
fn check_camera(c: &mut Checker, scene: &Scene) {
    let cam = &scene.camera;
    let pos_ok = c.vec("camera.position", cam.position);
    let tgt_ok = c.vec("camera.target", cam.target);
    c.nonzero_vec("camera.up", cam.up);
    if pos_ok && tgt_ok {
        let dir = cam.target - cam.position;
        if dir.length_squared() == 0.0 {
            c.fail(
                "camera.target",
                fmt_vec(cam.target),
                "the camera looks at its own position",
            );
        } else if cam.up.is_finite()
            && dir.normalize().cross(cam.up.normalize_or_zero()).length() < 1e-6
        {
            c.fail(
                "camera.up",
                fmt_vec(cam.up),
                "is parallel to the viewing direction",
            );
        }
    }
    if c.finite("camera.fov_y", cam.fov_y) && !(cam.fov_y > 0.0 && cam.fov_y < 180.0) {
        c.fail(
            "camera.fov_y",
            cam.fov_y,
            "must lie strictly between 0 and 180 degrees",
        );
    }
    if let Some([w, h]) = cam.view_plane {
        c.positive("camera.view_plane", w.min(h));
    }
}

/// `[[lights]]`: positions, colours, an area light's edges and area, none inside a solid.
fn check_lights(c: &mut Checker, scene: &Scene) {
    for (i, l) in scene.lights.iter().enumerate() {
        let p = |k: &str| format!("lights[{i}].{k}");
        let at = match *l {
            Light::Point {
                position,
                intensity,
            } => {
                c.colour(&p("intensity"), intensity);
                c.vec(&p("position"), position)
                    .then_some((position, "position"))
            }
            Light::Area {
                center,
                u,
                v,
                radiance,
                sample_density,
            } => {
                c.nonzero_vec(&p("u"), u);
                c.nonzero_vec(&p("v"), v);
                if u.is_finite() && v.is_finite() {
                    // The area the renderer computes, 4·|u × v| in single precision.
                    let area = 4.0 * u.cross(v).length();
                    if u.cross(v) == Vec3::ZERO {
                        c.fail(
                            p("v"),
                            fmt_vec(v),
                            "is parallel to u: the light has no area",
                        );
                    } else if !(area.is_finite() && area > 0.0) {
                        c.fail(
                            p("u"),
                            fmt_vec(u),
                            format!(
                                "with v = {} the light's area 4·|u × v| is {area} m² in single \
                                 precision: give edges between about 1e-15 and 1e15 m",
                                fmt_vec(v)
                            ),
                        );
                    }
                }
                c.colour(&p("radiance"), radiance);
                c.positive(&p("sample_density"), sample_density);
                c.vec(&p("center"), center).then_some((center, "center"))
            }
        };
        if let Some((pt, key)) = at {
            for (j, s) in scene.solids.iter().enumerate() {
                if s.visible && s.shape.contains(pt) {
                    c.fail(
                        p(key),
                        fmt_vec(pt),
                        format!(
                            "the light is inside solids[{j}] ({}) and cannot shine",
                            s.shape.kind()
                        ),
                    );
                }
            }
        }
    }
}

/// `[render]`: image, samples, depth, tiles, photons and gathers.
fn check_render(c: &mut Checker, scene: &Scene) {
    let r = &scene.render;
    if r.resolution[0] == 0 || r.resolution[1] == 0 {
        c.fail(
            "render.resolution",
            format!("[{}, {}]", r.resolution[0], r.resolution[1]),
            "width and height must be at least 1",
        );
    }
    if r.supersamples == 0 {
        c.fail("render.supersamples", 0, "must be at least 1");
    }
    if r.max_depth == 0 {
        c.fail("render.max_depth", 0, "must be at least 1");
    }
    c.unit("render.min_energy", r.min_energy);
    c.colour("render.background", r.background);
    c.colour("render.ambient_light", r.ambient_light);
    if r.tile_size == 0 {
        c.fail("render.tile_size", 0, "must be at least 1");
    }
    if r.caustics && !(1..=20_000_000).contains(&r.photons) {
        c.fail(
            "render.photons",
            r.photons,
            "must lie in 1..=20000000 when render.caustics is on (a photon map holds up to 64 bytes a photon)",
        );
    }
    c.positive("render.gather_radius", r.gather_radius);
    if r.indirect {
        if !(1..=2_000_000).contains(&r.global_photons) {
            c.fail(
                "render.global_photons",
                r.global_photons,
                "must lie in 1..=2000000 when render.indirect is on (each photon is stored at up to 33 surfaces, about 75 bytes each)",
            );
        }
        if !(1..=4096).contains(&r.gather_rays) {
            c.fail(
                "render.gather_rays",
                r.gather_rays,
                "must lie in 1..=4096 when render.indirect is on",
            );
        }
    }
    c.positive("render.global_radius", r.global_radius);
    if let Some(ps) = &r.preview_sphere {
        c.vec("render.preview_sphere.center", ps.center);
        c.positive("render.preview_sphere.radius", ps.radius);
    }
}

/// `[mesh]`: cell size, kernel radius, droplets, iso level.
fn check_mesh(c: &mut Checker, scene: &Scene) {
    let m = &scene.mesh;
    if let Some(cs) = m.cell_size {
        c.positive("mesh.cell_size", cs);
    }
    if let Some(kr) = m.kernel_radius {
        c.positive("mesh.kernel_radius", kr);
        if let Some(cs) = scene.mesh_cell_size()
            && kr.is_finite()
            && kr > 0.0
            && kr < cs
        {
            c.fail(
                "mesh.kernel_radius",
                kr,
                format!("must be at least the cell size ({cs})"),
            );
        }
    }
    if m.droplet_particles > MAX_DROPLET_PARTICLES {
        c.fail(
            "mesh.droplet_particles",
            m.droplet_particles,
            format!(
                "must be at most {MAX_DROPLET_PARTICLES} (a cluster that large is a body of \
                 liquid, not a drop; 0 keeps every particle in the mesh)"
            ),
        );
    }
    if c.finite("mesh.iso_level", m.iso_level) && !(m.iso_level > 0.0 && m.iso_level < 1.0) {
        c.fail(
            "mesh.iso_level",
            m.iso_level,
            "must lie strictly between 0 and 1",
        );
    }
}

/// The settings of `fluids[i]` that its pressure model or the switched-off solver phases make
/// ineffective, each given to `warn` (key path, value, reason).
fn ineffective_fluid(
    scene: &Scene,
    i: usize,
    f: &crate::config::Fluid,
    warn: &mut impl FnMut(String, String, String),
) {
    let sim = &scene.simulation;
    let p = |k: &str| format!("fluids[{i}].{k}");
    if f.pressure == crate::config::PressureModel::Water && f.near_stiffness != 0.0 {
        warn(
            p("near_stiffness"),
            f.near_stiffness.to_string(),
            "has no effect under pressure = \"water\" (no near pressure); set pressure = \
             \"cohesive\" to use it"
                .into(),
        );
    }
    if let (Some(k), Some(c)) = (f.stiffness, f.speed_of_sound) {
        warn(
            p("speed_of_sound"),
            c.to_string(),
            format!("has no effect: stiffness = {k} is given and wins; give one of the two"),
        );
    }
    if f.adhesion != 0.0 && f.surface_tension == 0.0 {
        warn(
            p("adhesion"),
            f.adhesion.to_string(),
            "has no effect while surface_tension is 0 (adhesion is measured against the \
             liquid's own pull); give surface_tension too"
                .into(),
        );
    }
    if !sim.springs {
        for (key, value, default) in [
            ("spring_stiffness", f.spring_stiffness, 0.0),
            ("plasticity", f.plasticity, 0.0),
            ("yield_ratio", f.yield_ratio, 0.1),
        ] {
            if value != default {
                warn(
                    p(key),
                    value.to_string(),
                    "has no effect while simulation.springs is off; set simulation.springs \
                     = true to use it"
                        .into(),
                );
            }
        }
    }
    if !sim.viscosity {
        for (key, value) in [
            ("linear_viscosity", f.linear_viscosity),
            ("quadratic_viscosity", f.quadratic_viscosity),
            ("kinematic_viscosity", f.kinematic_viscosity),
        ] {
            if value != 0.0 {
                warn(
                    p(key),
                    value.to_string(),
                    "has no effect while simulation.viscosity is off".into(),
                );
            }
        }
    }
    if !sim.density_relaxation {
        for (key, value) in [
            ("stiffness", f.stiffness),
            ("speed_of_sound", f.speed_of_sound),
            ("rest_density", f.rest_density),
        ] {
            if let Some(v) = value {
                warn(
                    p(key),
                    v.to_string(),
                    "has no effect while simulation.density_relaxation is off".into(),
                );
            }
        }
        if f.near_stiffness != 0.0 && f.pressure != crate::config::PressureModel::Water {
            warn(
                p("near_stiffness"),
                f.near_stiffness.to_string(),
                "has no effect while simulation.density_relaxation is off".into(),
            );
        }
    }
}

/// Settings of a valid scene that the rest of the scene makes ineffective, each as a problem
/// naming the key, its value and what overrides it (`check` and `simulate` print them as
/// warnings). Keys at their default are not reported: only what a user wrote and would expect
/// to matter.
pub fn ineffective(scene: &Scene) -> Vec<Problem> {
    let mut out = Vec::new();
    let mut warn = |path: String, value: String, reason: String| {
        out.push(Problem {
            path,
            value,
            reason,
        })
    };
    let sim = &scene.simulation;
    for (i, f) in scene.fluids.iter().enumerate() {
        ineffective_fluid(scene, i, f, &mut warn);
    }
    if !sim.adaptive_step {
        if sim.cfl != 0.4 {
            warn(
                "simulation.cfl".into(),
                sim.cfl.to_string(),
                "has no effect while simulation.adaptive_step is off".into(),
            );
        }
        if sim.min_time_step != 1e-6 {
            warn(
                "simulation.min_time_step".into(),
                sim.min_time_step.to_string(),
                "has no effect while simulation.adaptive_step is off".into(),
            );
        }
    }
    if sim.frames.is_some() && sim.duration != 2.0 {
        warn(
            "simulation.duration".into(),
            sim.duration.to_string(),
            "has no effect: simulation.frames is given and wins".into(),
        );
    }
    if !sim.boundary_particles {
        if let Some(b) = sim.boundary_spacing {
            warn(
                "simulation.boundary_spacing".into(),
                b.to_string(),
                "has no effect while simulation.boundary_particles is off".into(),
            );
        }
    } else if !sim.wall_boundary_particles
        && scene.solids.iter().all(|s| !s.boundary_particles)
        && let Some(b) = sim.boundary_spacing
    {
        warn(
            "simulation.boundary_spacing".into(),
            b.to_string(),
            "has no effect: neither the walls nor any solid get boundary particles".into(),
        );
    }
    for (i, b) in scene.bodies.iter().enumerate() {
        // A scene none of whose bodies holds a particle is refused (`limits::check`); one empty
        // body among others is named here.
        if let Some(k) = scene.fluid_index(&b.fluid)
            && crate::limits::body_particle_estimate(&b.shape, scene.fluids[k].spacing) == 0.0
        {
            warn(
                format!("bodies[{i}].shape"),
                b.shape.kind().into(),
                format!(
                    "holds no particle at fluids[{k}].spacing = {} (it is less than one spacing \
                     across)",
                    scene.fluids[k].spacing
                ),
            );
        }
        if b.arrangement == crate::config::Arrangement::Lattice && b.jitter != 0.1 {
            warn(
                format!("bodies[{i}].jitter"),
                b.jitter.to_string(),
                "has no effect with arrangement = \"lattice\"; set arrangement = \"jittered\""
                    .into(),
            );
        }
    }
    for (i, s) in scene.solids.iter().enumerate() {
        if let Some(p) = s.pivot
            && !s.has_motion()
        {
            warn(
                format!("solids[{i}].pivot"),
                fmt_vec(p),
                "has no effect: the solid has neither motion nor spin".into(),
            );
        }
        if s.material.is_some() && !s.visible {
            warn(
                format!("solids[{i}].material"),
                format!("{:?}", s.material.as_deref().unwrap_or_default()),
                "has no effect: the solid is not drawn (visible = false)".into(),
            );
        }
    }
    if scene.camera.view_plane.is_some() && scene.camera.fov_y != Camera::default().fov_y {
        warn(
            "camera.fov_y".into(),
            scene.camera.fov_y.to_string(),
            "has no effect: camera.view_plane is given and sets the field of view".into(),
        );
    }
    out
}

fn check_shape(c: &mut Checker, path: &str, s: &Shape) {
    let k = |key: &str| format!("{path}.{key}");
    match *s {
        Shape::HalfSpace { point, normal } => {
            c.vec(&k("point"), point);
            c.nonzero_vec(&k("normal"), normal);
        }
        Shape::Box { min, max } => {
            c.aabb(path, &Aabb { min, max });
        }
        Shape::Sphere { center, radius } => {
            c.vec(&k("center"), center);
            c.positive(&k("radius"), radius);
        }
        Shape::Capsule { a, b, radius } => {
            c.vec(&k("a"), a);
            c.vec(&k("b"), b);
            c.positive(&k("radius"), radius);
        }
        Shape::Plate {
            center,
            u,
            v,
            thickness,
        } => {
            c.vec(&k("center"), center);
            c.nonzero_vec(&k("u"), u);
            c.nonzero_vec(&k("v"), v);
            if u.is_finite() && v.is_finite() && u.cross(v).length_squared() == 0.0 {
                c.fail(
                    k("v"),
                    fmt_vec(v),
                    "is parallel to u: the plate has no area",
                );
            }
            c.positive(&k("thickness"), thickness);
        }
        Shape::Mesh(ref m) => {
            c.positive(&k("scale"), m.scale);
            c.vec(&k("rotate"), m.rotate);
            c.vec(&k("translate"), m.translate);
            if let Err(e) = io::count_triangles(&m.path) {
                c.fail(
                    k("path"),
                    format!("{:?}", m.path.display().to_string()),
                    e.to_string(),
                );
            }
        }
    }
}

/// 1-based line and column of byte offset `at` in `text`.
fn line_col(text: &str, at: usize) -> (usize, usize) {
    let at = at.min(text.len());
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

/// Finds the source position of a key path such as `fluids[1].rest_density`.
struct SpanIndex {
    doc: Option<toml_edit::Document<String>>,
}

impl SpanIndex {
    fn new(text: &str) -> Self {
        SpanIndex {
            doc: toml_edit::Document::parse(text.to_string()).ok(),
        }
    }

    /// Line and column of the value at `path`, or of its nearest present ancestor.
    fn locate(&self, path: &str, text: &str) -> (usize, usize) {
        let Some(doc) = &self.doc else {
            return (1, 1);
        };
        let mut best: Option<std::ops::Range<usize>> = None;
        let mut item: Option<&toml_edit::Item> = Some(doc.as_item());
        for seg in split_path(path) {
            let next = match (item, seg) {
                (Some(it), Seg::Key(k)) => it.get(k),
                (Some(it), Seg::Index(i)) => it.get(i),
                (None, _) => None,
            };
            match next {
                Some(n) => {
                    if let Some(span) = item_span(n) {
                        best = Some(span);
                    }
                    item = Some(n);
                }
                None => break,
            }
        }
        best.map_or((1, 1), |s| line_col(text, s.start))
    }
}

fn item_span(item: &toml_edit::Item) -> Option<std::ops::Range<usize>> {
    match item {
        toml_edit::Item::Value(v) => v.span(),
        toml_edit::Item::Table(t) => t.span(),
        toml_edit::Item::ArrayOfTables(a) => a.span(),
        toml_edit::Item::None => None,
    }
}

enum Seg<'a> {
    Key(&'a str),
    Index(usize),
}

fn split_path(path: &str) -> Vec<Seg<'_>> {
    let mut out = Vec::new();
    for part in path.split('.') {
        let (key, rest) = part.split_once('[').unwrap_or((part, ""));
        if !key.is_empty() {
            out.push(Seg::Key(key));
        }
        for idx in rest.split('[') {
            if let Ok(i) = idx.trim_end_matches(']').parse() {
                out.push(Seg::Index(i));
            }
        }
    }
    out
}

impl SpanIndex {
    /// Key path of the innermost key or value whose source span contains byte `at`
    /// (empty when none does, e.g. for a syntax error).
    fn path_at(&self, at: usize) -> String {
        let Some(doc) = &self.doc else {
            return String::new();
        };
        let mut path = String::new();
        walk_table(doc.as_table(), at, &mut path);
        path
    }
}

fn contains(span: Option<std::ops::Range<usize>>, at: usize) -> bool {
    span.is_some_and(|s| s.start <= at && at < s.end.max(s.start + 1))
}

fn push_key(path: &mut String, key: &str) {
    if !path.is_empty() {
        path.push('.');
    }
    path.push_str(key);
}

/// Whether `at` falls on a key or value anywhere below `item`.
fn item_contains(item: &toml_edit::Item, at: usize) -> bool {
    if contains(item_span(item), at) {
        return true;
    }
    match item {
        toml_edit::Item::Table(t) => table_contains(t, at),
        toml_edit::Item::ArrayOfTables(a) => a.iter().any(|t| table_contains(t, at)),
        _ => false,
    }
}

fn table_contains(t: &toml_edit::Table, at: usize) -> bool {
    contains(t.span(), at)
        || t.iter()
            .any(|(k, i)| t.key(k).is_some_and(|k| contains(k.span(), at)) || item_contains(i, at))
}

fn walk_table(table: &toml_edit::Table, at: usize, path: &mut String) {
    for (key, item) in table.iter() {
        let key_hit = table.key(key).is_some_and(|k| contains(k.span(), at));
        if key_hit || item_contains(item, at) {
            push_key(path, key);
            walk_item(item, at, path);
            return;
        }
    }
}

fn walk_item(item: &toml_edit::Item, at: usize, path: &mut String) {
    match item {
        toml_edit::Item::Table(t) => walk_table(t, at, path),
        toml_edit::Item::ArrayOfTables(a) => {
            for (i, t) in a.iter().enumerate() {
                if table_contains(t, at) {
                    path.push_str(&format!("[{i}]"));
                    walk_table(t, at, path);
                    return;
                }
            }
        }
        toml_edit::Item::Value(v) => walk_value(v, at, path),
        toml_edit::Item::None => {}
    }
}

fn walk_value(value: &toml_edit::Value, at: usize, path: &mut String) {
    match value {
        toml_edit::Value::InlineTable(t) => {
            for (key, v) in t.iter() {
                let key_hit = t.key(key).is_some_and(|k| contains(k.span(), at));
                if key_hit || contains(v.span(), at) {
                    push_key(path, key);
                    walk_value(v, at, path);
                    return;
                }
            }
        }
        toml_edit::Value::Array(a) => {
            for (i, v) in a.iter().enumerate() {
                if contains(v.span(), at) {
                    path.push_str(&format!("[{i}]"));
                    walk_value(v, at, path);
                    return;
                }
            }
        }
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn body_paths_are_replaced_in_place() {
        let text = "# a scene\n[[bodies]]\nfluid = \"w\"\nshape = { kind = \"box\" }\n\n\
                    [[bodies]] # the bunny\nfluid = \"w\"\nshape = { kind = \"mesh\", path = \"b.obj\", scale = 2.0 }\n\n\
                    [[bodies]]\nfluid = \"w\"\n[bodies.shape]\nkind = \"particles\"\npath = \"../f.lsf\"  # old run\n";
        let new = with_body_paths(
            text,
            Path::new("s.toml"),
            &[(1, "inputs/1-b.obj".into()), (2, "inputs/2-f.lsf".into())],
        )
        .unwrap();
        let expected = text
            .replace("path = \"b.obj\"", "path = \"inputs/1-b.obj\"")
            .replace("path = \"../f.lsf\"", "path = \"inputs/2-f.lsf\"");
        assert_eq!(new, expected);
        let err = with_body_paths(text, Path::new("s.toml"), &[(0, "x".into())]).unwrap_err();
        assert!(err.to_string().contains("bodies[0].shape.path"), "{err}");
    }

    #[test]
    fn line_col_counts_from_one() {
        assert_eq!(line_col("ab\ncd", 0), (1, 1));
        assert_eq!(line_col("ab\ncd", 4), (2, 2));
    }
}
