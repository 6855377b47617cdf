//! `liquidsim check`: validate a scene and summarise what it will simulate and render.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;
use liquidsim_scene::Scene;
use liquidsim_scene::config::Light;
use liquidsim_scene::limits::{Bytes, estimate, machine_memory};
use liquidsim_scene::populate::{PopulateError, body_particle_count};

use crate::{CliError, Globals};

/// Arguments of `liquidsim check`.
#[derive(Debug, Args)]
pub struct CheckArgs {
    /// The scene file (TOML). Every problem is reported at once, each with file:line:column,
    /// the key path, the value and the reason; the exit code is then 2.
    pub scene: PathBuf,
    /// Overrides of scene settings.
    #[command(flatten)]
    pub overrides: crate::SceneOverrides,
}

/// Runs `liquidsim check`.
pub fn run(args: &CheckArgs, _globals: Globals) -> Result<(), CliError> {
    let scene = crate::read_scene(&args.scene, &args.overrides)?.scene;
    let problems = liquidsim_sph::scope::problems(&scene);
    if !problems.is_empty() {
        let text: Vec<String> = problems
            .iter()
            .map(|p| format!("{}: {}: {}", args.scene.display(), p.key, p.message))
            .collect();
        return Err(CliError::invalid(anyhow::anyhow!("{}", text.join("\n"))));
    }
    let text = summary(&scene, &args.scene)
        .map_err(|e| CliError::invalid(anyhow::anyhow!("{}: {e}", args.scene.display())))?;
    print!("{text}");
    Ok(())
}

/// Boundary particles the solver will place, estimated from the lined surface areas.
pub fn boundary_particle_estimate(scene: &Scene) -> u64 {
    liquidsim_scene::limits::boundary_particle_estimate(scene) as u64
}

/// What `check` and `simulate` warn about: settings the rest of the scene makes ineffective,
/// then features that validate but are not simulated yet.
pub fn warnings(scene: &Scene) -> Vec<String> {
    liquidsim_scene::validate::ineffective(scene)
        .into_iter()
        .map(|p| format!("{} = {}: {}", p.path, p.value, p.reason))
        .chain(unsupported(scene))
        .collect()
}

/// Scene settings that validate but are not simulated, each as a sentence naming the keys (the
/// solver crate decides: `liquidsim_sph::scope`).
pub fn unsupported(scene: &Scene) -> Vec<String> {
    liquidsim_sph::scope::warnings(scene)
}

/// The text `check` prints (an error when a mesh or particle body cannot be filled).
pub fn summary(scene: &Scene, file: &std::path::Path) -> Result<String, PopulateError> {
    let mut o = String::new();
    summary_simulation(&mut o, scene, file);
    summary_fluids(&mut o, scene)?;
    summary_solids_and_lights(&mut o, scene);
    summary_render(&mut o, scene);
    summary_mesh_and_memory(&mut o, scene);
    // What `simulate` will warn about.
    for w in warnings(scene) {
        let _ = writeln!(o, "warning    {w}");
    }
    Ok(o)
}

fn on(b: bool) -> &'static str {
    if b { "on" } else { "off" }
}

/// The scene's name, domain, time and solver switches.
fn summary_simulation(o: &mut String, scene: &Scene, file: &std::path::Path) {
    let sim = &scene.simulation;
    let _ = writeln!(o, "{}: ok", file.display());
    let _ = writeln!(o, "scene      {}", scene.name);
    if !scene.description.is_empty() {
        let _ = writeln!(o, "           {}", scene.description);
    }
    let d = &sim.domain;
    let _ = writeln!(
        o,
        "domain     [{}, {}, {}] .. [{}, {}, {}] m (walled), gravity [{}, {}, {}] m/s²",
        d.min.x,
        d.min.y,
        d.min.z,
        d.max.x,
        d.max.y,
        d.max.z,
        sim.gravity.x,
        sim.gravity.y,
        sim.gravity.z
    );
    let _ = writeln!(
        o,
        "time       {} frames at {} fps = {:.3} s; step {} s{}",
        sim.frame_count(),
        sim.fps,
        sim.end_time(),
        sim.base_time_step(),
        if sim.adaptive_step {
            format!(" (adaptive, CFL {})", sim.cfl)
        } else {
            " (fixed)".into()
        }
    );
    let _ = writeln!(
        o,
        "solver     density relaxation {}, viscosity {}, springs {}, boundary particles {}",
        on(sim.density_relaxation),
        on(sim.viscosity),
        on(sim.springs),
        on(sim.boundary_particles)
    );
}

/// Each fluid with its particles at the start and inserted later, the totals and the emitters.
fn summary_fluids(o: &mut String, scene: &Scene) -> Result<(), PopulateError> {
    let sim = &scene.simulation;
    let mut initial = vec![0usize; scene.fluids.len()];
    let mut inserted = vec![0usize; scene.fluids.len()];
    for b in &scene.bodies {
        if let Some(i) = scene.fluid_index(&b.fluid) {
            let n = body_particle_count(b, scene.fluids[i].spacing)?;
            if b.insert_at > 0.0 {
                inserted[i] += n;
            } else {
                initial[i] += n;
            }
        }
    }
    let _ = writeln!(o, "fluids     {}", scene.fluids.len());
    for (i, f) in scene.fluids.iter().enumerate() {
        let _ = writeln!(
            o,
            "  [{i}] {:<12} {:>9} particles at start{}  spacing {} m, h {} m, {:?} pressure, mass {}, n {}",
            f.name,
            initial[i],
            if inserted[i] > 0 {
                format!(" (+{} inserted later)", inserted[i])
            } else {
                String::new()
            },
            f.spacing,
            f.h(),
            f.pressure,
            f.mass,
            f.refractive_index
        );
        if f.surface_tension > 0.0 || f.adhesion > 0.0 {
            let _ = writeln!(
                o,
                "      surface tension {} N/m, adhesion {}",
                f.surface_tension, f.adhesion
            );
        }
        if f.kinematic_viscosity > 0.0 {
            let _ = writeln!(
                o,
                "      kinematic viscosity {} m²/s",
                f.kinematic_viscosity
            );
        }
    }
    let total: usize = initial.iter().sum();
    let _ = writeln!(
        o,
        "particles  {total} fluid at start, ~{} boundary (estimate)",
        boundary_particle_estimate(scene)
    );
    if !scene.emitters.is_empty() || inserted.iter().any(|&n| n > 0) {
        let _ = writeln!(
            o,
            "           {} fluid at the end ({:.3} s), with the emitters' schedules and later bodies",
            liquidsim_sph::scope::particles_at(scene, sim.end_time()),
            sim.end_time()
        );
    }
    for (i, e) in scene.emitters.iter().enumerate() {
        let _ = writeln!(
            o,
            "emitter[{i}] {} particles/step of {} at {} m/s from t = {} s{}{}",
            e.particles_per_step,
            e.fluid,
            e.speed,
            e.start,
            e.stop.map(|s| format!(" to {s} s")).unwrap_or_default(),
            if e.sweep.is_some() { ", sweeping" } else { "" }
        );
    }
    Ok(())
}

/// The solids and the lights.
fn summary_solids_and_lights(o: &mut String, scene: &Scene) {
    let sim = &scene.simulation;
    let _ = writeln!(o, "solids     {}", scene.solids.len());
    for (i, s) in scene.solids.iter().enumerate() {
        let _ = writeln!(
            o,
            "  [{i}] {:<10} friction {}, material {}, boundary particles {}",
            s.shape.kind(),
            s.friction,
            s.material.as_deref().unwrap_or("(default)"),
            on(s.boundary_particles && sim.boundary_particles)
        );
        if s.has_motion() {
            let _ = writeln!(o, "      motion {}", motion_summary(s));
        }
        if let liquidsim_scene::Shape::Mesh(m) = &s.shape {
            let (triangles, volume, area) = m.geometry.as_ref().map_or((0, 0.0, 0.0), |g| {
                (g.triangles().len(), g.volume(), g.area())
            });
            let _ = writeln!(
                o,
                "      {}: {triangles} triangles, volume {volume:.3e} m³, area {area:.3e} m², scale {}, rotate {}, translate {}, {} normals",
                m.path.display(),
                m.scale,
                m.rotate,
                m.translate,
                if m.smooth { "smooth" } else { "flat" }
            );
        }
    }
    let points = scene
        .lights
        .iter()
        .filter(|l| matches!(l, Light::Point { .. }))
        .count();
    let _ = writeln!(
        o,
        "lights     {} point, {} area",
        points,
        scene.lights.len() - points
    );
}

/// One line on a solid's scripted path: its keyframes or its spin, and its pivot.
fn motion_summary(s: &liquidsim_scene::Solid) -> String {
    use liquidsim_scene::motion::Rotation;
    let v = |v: glam::Vec3| format!("[{}, {}, {}]", v.x, v.y, v.z);
    let pivot = v(s.motion_pivot());
    if let Some(spin) = &s.spin {
        let centre = spin.center.map_or_else(|| pivot.clone(), v);
        return format!(
            "spin {} °/s about axis {} through {centre}",
            spin.degrees_per_second,
            v(spin.axis)
        );
    }
    let keys: Vec<String> = s
        .motion
        .iter()
        .map(|k| {
            let rot = match k.rotate {
                None => String::new(),
                Some(Rotation::AxisAngle(r)) => format!(", {}° about {}", r.degrees, v(r.axis)),
                Some(Rotation::Euler([x, y, z])) => format!(", euler x-y-z [{x}, {y}, {z}]°"),
            };
            format!("t {} s: move {}{rot}", k.t, v(k.translate))
        })
        .collect();
    format!(
        "{} keyframes (linear / slerp, held outside), pivot {pivot}: {}",
        s.motion.len(),
        keys.join("; ")
    )
}

/// The image, caustics and bounced light.
fn summary_render(o: &mut String, scene: &Scene) {
    let r = &scene.render;
    let outputs: Vec<String> = r
        .outputs
        .iter()
        .map(|f| format!("{f:?}").to_lowercase())
        .collect();
    let _ = writeln!(
        o,
        "render     {}x{}, {} samples/pixel, max depth {}, outputs {}",
        r.resolution[0],
        r.resolution[1],
        r.supersamples,
        r.max_depth,
        if outputs.is_empty() {
            "none".into()
        } else {
            outputs.join(", ")
        }
    );
    let _ = writeln!(
        o,
        "caustics   {}",
        if r.caustics {
            format!(
                "{} photons, gather radius {} m (where light crosses glass or liquid)",
                r.photons, r.gather_radius
            )
        } else {
            "off (shadow rays pass straight through glass and liquid)".into()
        }
    );
    let _ = writeln!(
        o,
        "bounced    {}",
        if r.indirect {
            format!(
                "{} global photons, radius {} m, {} gather rays a pixel (light between diffuse surfaces)",
                r.global_photons, r.global_radius, r.gather_rays
            )
        } else {
            "off (diffuse surfaces lit only directly, by caustics and by the ambient term)".into()
        }
    );
}

/// The mesher's settings, the run directory and the memory each stage needs.
fn summary_mesh_and_memory(o: &mut String, scene: &Scene) {
    let _ = writeln!(
        o,
        "mesh       cell {} m, kernel radius {} m, iso {}, {} kernels, {} normals, {}",
        scene.mesh_cell_size().unwrap_or(0.0),
        scene.mesh_kernel_radius().unwrap_or(0.0),
        scene.mesh.iso_level,
        if scene.mesh.anisotropic {
            "anisotropic"
        } else {
            "isotropic"
        },
        if scene.mesh.smooth_normals {
            "smooth"
        } else {
            "flat"
        },
        match scene.mesh.droplet_particles {
            0 => "no droplets".to_string(),
            n => format!("clusters under {n} particles as droplet spheres"),
        }
    );
    let _ = writeln!(
        o,
        "run dir    out/{}/ (frames/, meshes/, images/)",
        scene.name
    );
    let memory = estimate(scene);
    let stages: Vec<String> = memory
        .stages
        .iter()
        .map(|st| format!("{} {}", st.stage, Bytes(st.bytes())))
        .collect();
    let _ = writeln!(
        o,
        "memory     about {} (estimate){}",
        stages.join(", "),
        machine_memory()
            .map(|m| format!(", {} available", Bytes(m as f64)))
            .unwrap_or_default()
    );
}
