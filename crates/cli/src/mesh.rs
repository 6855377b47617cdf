//! `liquidsim mesh`: surfaces of particle frames by sparse marching cubes.
//!
//! Two modes: a run directory (`meshes/NNNNNN.ply` for every selected frame, with the scene's
//! `[mesh]` settings, solids and walls; frames already meshed are skipped unless `--force`), or a
//! single particle file of any format we read (`--particles FILE -o OUT.ply`), e.g. another
//! simulator's output, whose spacing is estimated from the particles unless given. Frames are meshed
//! in parallel and each frame's cells in parallel (rayon nests both); every file is written
//! atomically.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use anyhow::{Context, anyhow};
use clap::Args;
use liquidsim_mcubes::{MeshParams, estimate_spacing, mesh_particles};
use liquidsim_scene::{Aabb, ParticleFrame, Scene, Shape, io};
use rayon::prelude::*;

use crate::rundir::{FrameSelection, RunDir};
use crate::{CliError, Globals, progress};

/// Arguments of `liquidsim mesh`.
#[derive(Debug, Args)]
pub struct MeshArgs {
    /// Run directory made by `liquidsim simulate` (holds `scene.toml` and `frames/`). Default:
    /// the current directory when it is one, else the only run directory under `out/`.
    #[arg(conflicts_with = "particles")]
    pub run_dir: Option<PathBuf>,
    /// Mesh only this frame.
    #[arg(long, value_name = "N", conflicts_with = "frames")]
    pub frame: Option<u64>,
    /// Mesh the frames in this inclusive range (`A..B`, `A..`, `..B`).
    #[arg(long, value_name = "A..B")]
    pub frames: Option<String>,
    /// Mesh frames again even if their mesh exists.
    #[arg(long)]
    pub force: bool,
    /// Mesh one particle file instead of a run directory (`.lsf`, `.vtk`, `.ply`).
    #[arg(long, value_name = "FILE", requires = "output")]
    pub particles: Option<PathBuf>,
    /// Output mesh of `--particles` (`.ply`, or `.obj`).
    #[arg(short, long, value_name = "OUT.ply", requires = "particles")]
    pub output: Option<PathBuf>,
    /// Particle spacing of `--particles` in metres (default: median nearest-neighbour distance).
    #[arg(long, value_name = "S", requires = "particles")]
    pub spacing: Option<f32>,
    /// Marching cubes cell edge in metres (default: the scene's, or half the spacing).
    #[arg(long, value_name = "X")]
    pub cell_size: Option<f32>,
    /// Kernel radius of the field in metres (default: the scene's, or twice the spacing).
    #[arg(long, value_name = "R")]
    pub kernel_radius: Option<f32>,
    /// Iso level as a fraction of the rest lattice's field (default: the scene's, or 0.6).
    #[arg(long, value_name = "L")]
    pub iso: Option<f32>,
    /// Volume-keeping smoothing iterations (default: the scene's, or 0).
    #[arg(long, value_name = "N")]
    pub smoothing: Option<u32>,
    /// Clusters of fewer particles than this become droplet spheres instead of surface; 0 keeps
    /// every particle in the mesh (default: the scene's, or 120).
    #[arg(long, value_name = "N")]
    pub droplet_particles: Option<u32>,
    /// Do not clip the surface against the scene's solids and walls.
    #[arg(long)]
    pub no_clip: bool,
    /// Isotropic kernels (the field before anisotropic kernels), whatever the scene says.
    #[arg(long)]
    pub isotropic: bool,
}

/// The `[mesh]` settings a command line may override; `None` keeps the scene's (or, for a
/// particle file, the defaults derived from its spacing).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct MeshOverrides {
    /// Marching cubes cell edge in metres.
    pub cell_size: Option<f32>,
    /// Kernel radius of the field in metres.
    pub kernel_radius: Option<f32>,
    /// Iso level as a fraction of the rest lattice's field.
    pub iso_level: Option<f32>,
    /// Volume-keeping smoothing iterations.
    pub smoothing_iterations: Option<u32>,
    /// Clusters of fewer particles become droplet spheres (0: none).
    pub droplet_particles: Option<u32>,
    /// Clip against the scene's solids and walls (`false`: `--no-clip`).
    pub clip: bool,
    /// Isotropic kernels whatever the scene says (`--isotropic`).
    pub isotropic: bool,
}

impl MeshOverrides {
    /// No override: exactly what a plain `liquidsim mesh DIR` uses.
    pub const NONE: MeshOverrides = MeshOverrides {
        cell_size: None,
        kernel_radius: None,
        iso_level: None,
        smoothing_iterations: None,
        droplet_particles: None,
        clip: true,
        isotropic: false,
    };

    /// The overrides `args` gives.
    fn from_args(args: &MeshArgs) -> MeshOverrides {
        MeshOverrides {
            cell_size: args.cell_size,
            kernel_radius: args.kernel_radius,
            iso_level: args.iso,
            smoothing_iterations: args.smoothing,
            droplet_particles: args.droplet_particles,
            clip: !args.no_clip,
            isotropic: args.isotropic,
        }
    }

    /// `p` with the overrides applied.
    fn apply(&self, mut p: MeshParams) -> MeshParams {
        if let Some(x) = self.cell_size {
            p.cell_size = x;
        }
        if let Some(r) = self.kernel_radius {
            p.kernel_radius = r;
        }
        if let Some(l) = self.iso_level {
            p.iso_level = l;
        }
        if let Some(n) = self.smoothing_iterations {
            p.smoothing_iterations = n;
        }
        if let Some(n) = self.droplet_particles {
            p.droplet_particles = n;
        }
        if self.isotropic {
            p.anisotropic = false;
        }
        p
    }
}

/// What `liquidsim mesh` does, resolved and checked before any frame is meshed.
pub enum MeshJob {
    /// One particle file to one mesh file, no walls.
    File {
        /// The particle file read.
        input: PathBuf,
        /// Its particles.
        frame: ParticleFrame,
        /// The spacing the field is built for (given, or estimated from the particles).
        spacing: f32,
        /// The mesher's settings, checked.
        params: MeshParams,
        /// The mesh to write (`.ply` or `.obj`).
        output: PathBuf,
    },
    /// Frames of a run directory to `meshes/NNNNNN.ply`.
    Run {
        /// The run directory.
        run: RunDir,
        /// The mesher's settings and the shapes to clip against.
        plan: MeshPlan,
        /// The frames chosen (each has its particles).
        frames: Vec<u64>,
        /// Mesh frames again even if their mesh exists.
        force: bool,
    },
}

impl MeshJob {
    /// The job `args` describe: reads the particle file or the run directory's scene, applies
    /// the overrides and checks everything, so a bad option is exit code 2 before any work.
    pub fn from_args(args: &MeshArgs) -> Result<MeshJob, CliError> {
        let overrides = MeshOverrides::from_args(args);
        match (&args.particles, &args.output) {
            (Some(input), Some(output)) => {
                MeshJob::for_file(input, output.clone(), args.spacing, &overrides)
            }
            (Some(_), None) => Err(CliError::invalid(anyhow!(
                "--particles FILE needs -o OUT.ply, the mesh to write"
            ))),
            (None, _) => {
                let run =
                    RunDir::resolve_here(args.run_dir.as_deref()).map_err(CliError::invalid)?;
                let selection = FrameSelection::from_options(args.frame, args.frames.as_deref())
                    .map_err(CliError::invalid)?;
                MeshJob::for_run(run, &selection, args.force, &overrides)
            }
        }
    }

    /// The job of meshing `input` (any particle format) into `output`.
    pub fn for_file(
        input: &Path,
        output: PathBuf,
        spacing: Option<f32>,
        overrides: &MeshOverrides,
    ) -> Result<MeshJob, CliError> {
        let frame = io::read_particles(input).map_err(|e| {
            CliError::invalid(anyhow::Error::new(e).context("cannot read the particle file"))
        })?;
        let spacing = match spacing {
            Some(s) if s.is_finite() && s > 0.0 => s,
            Some(s) => {
                return Err(CliError::invalid(anyhow!(
                    "--spacing {s}: must be positive"
                )));
            }
            None => estimate_spacing(&frame.positions).unwrap_or(1.0),
        };
        let fluids = frame.count_per_fluid().len();
        let mut base = MeshParams::new(0.5 * spacing, 2.0 * spacing);
        base.droplet_particles = liquidsim_scene::MeshSettings::default().droplet_particles;
        let params = overrides.apply(base).with_spacings(vec![spacing; fluids]);
        params.validate().map_err(CliError::invalid)?;
        Ok(MeshJob::File {
            input: input.to_path_buf(),
            frame,
            spacing,
            params,
            output,
        })
    }

    /// The job of meshing the frames of `run` that `selection` picks.
    pub fn for_run(
        run: RunDir,
        selection: &FrameSelection,
        force: bool,
        overrides: &MeshOverrides,
    ) -> Result<MeshJob, CliError> {
        let scene = run.load_scene().map_err(CliError::invalid)?;
        let plan = MeshPlan::new(&scene, overrides)?;
        let available = run.complete_frames();
        let frames = selection.pick(&available);
        if frames.is_empty() {
            return Err(CliError::invalid(anyhow!(
                "no particle frames to mesh in {} ({selection} selected, {} frames present)",
                run.frames_dir().display(),
                available.len()
            )));
        }
        Ok(MeshJob::Run {
            run,
            plan,
            frames,
            force,
        })
    }
}

/// Runs `liquidsim mesh`.
pub fn run(args: &MeshArgs, globals: Globals) -> Result<(), CliError> {
    execute(
        &MeshJob::from_args(args)?,
        &progress::Display::standalone(globals.quiet),
    )
}

/// Does `job`, drawing its progress in `display`.
pub fn execute(job: &MeshJob, display: &progress::Display) -> Result<(), CliError> {
    match job {
        MeshJob::File {
            input,
            frame,
            spacing,
            params,
            output,
        } => {
            let mesh = mesh_particles(frame, params, &[], None).map_err(CliError::invalid)?;
            io::write_mesh(output, &mesh).map_err(|e| {
                CliError::runtime(anyhow::Error::new(e).context("cannot write the mesh"))
            })?;
            println!(
                "{} -> {}: {} particles (spacing {:.3} mm), {} vertices, {} triangles, {} droplets",
                input.display(),
                output.display(),
                frame.len(),
                spacing * 1e3,
                mesh.positions.len(),
                mesh.triangle_count(),
                mesh.droplets.len()
            );
            Ok(())
        }
        MeshJob::Run {
            run,
            plan,
            frames,
            force,
        } => {
            let done = mesh_frames(run, plan, frames, *force, display)?;
            display.suspend(|| {
                println!(
                    "meshed {} frames into {} ({} already meshed, skipped; {} triangles in all)",
                    done.meshed,
                    run.meshes_dir().display(),
                    done.skipped,
                    done.triangles
                )
            });
            Ok(())
        }
    }
}

/// What meshing a run's frames needs: the mesher's settings and the shapes to clip against.
pub struct MeshPlan {
    params: MeshParams,
    solids: Vec<Shape>,
    domain: Option<Aabb>,
}

impl MeshPlan {
    /// The scene's `[mesh]` settings, solids and walls, with `overrides` applied
    /// ([`MeshOverrides::NONE`] is exactly what a plain `liquidsim mesh DIR` uses).
    pub fn new(scene: &Scene, overrides: &MeshOverrides) -> Result<MeshPlan, CliError> {
        let base = MeshParams::from_scene(scene)
            .ok_or_else(|| CliError::invalid(anyhow!("the scene has no fluids to mesh")))?;
        let params = overrides.apply(base);
        params.validate().map_err(CliError::invalid)?;
        let clip = scene.mesh.clip_solids && overrides.clip;
        let (solids, domain) = if clip {
            (
                scene.solids.iter().map(|s| s.shape.clone()).collect(),
                Some(scene.simulation.domain),
            )
        } else {
            (Vec::new(), None)
        };
        Ok(MeshPlan {
            params,
            solids,
            domain,
        })
    }
}

/// What [`mesh_frames`] did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Meshed {
    /// Frames meshed now.
    pub meshed: usize,
    /// Frames skipped because their mesh existed.
    pub skipped: usize,
    /// Triangles of the frames meshed now.
    pub triangles: usize,
}

/// Meshes the frames `chosen` of `run` (those without a mesh, or all with `force`) under the
/// "mesh" stage bar of `display`. Frames run in parallel and each frame also splits its cells
/// over the pool (rayon nests the two); Ctrl-C stops between frames with every finished mesh
/// kept. `liquidsim mesh` and `liquidsim render` (for frames it finds unmeshed) share it.
pub fn mesh_frames(
    run: &RunDir,
    plan: &MeshPlan,
    chosen: &[u64],
    force: bool,
    display: &progress::Display,
) -> Result<Meshed, CliError> {
    let todo: Vec<u64> = chosen
        .iter()
        .copied()
        .filter(|&n| force || !run.mesh_path(n).exists())
        .collect();
    let skipped = chosen.len() - todo.len();
    let pb = display.stage("mesh", chosen.len() as u64);
    pb.set_position(skipped as u64);
    let triangles = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let result: Result<(), CliError> = todo.par_iter().try_for_each(|&n| {
        if progress::interrupted() {
            return Err(CliError::runtime(anyhow!(
                "interrupted: {} frames meshed, the rest left for a later run",
                done.load(Ordering::SeqCst)
            )));
        }
        let path = run.frame_path(n, "lsf");
        let frame = io::read_particles(&path)
            .map_err(|e| crate::rundir::read_failure(e, format!("cannot read frame {n}")))?;
        let mesh = mesh_particles(&frame, &plan.params, &plan.solids, plan.domain)
            .with_context(|| format!("cannot mesh frame {n}"))
            .map_err(CliError::runtime)?;
        io::write_mesh(&run.mesh_path(n), &mesh)
            .with_context(|| format!("cannot write the mesh of frame {n}"))
            .map_err(CliError::runtime)?;
        triangles.fetch_add(mesh.triangle_count(), Ordering::Relaxed);
        done.fetch_add(1, Ordering::SeqCst);
        pb.set_message(format!("frame {n}: {} triangles", mesh.triangle_count()));
        pb.inc(1);
        Ok(())
    });
    if result.is_err() {
        pb.abandon();
    } else {
        display.finish(
            &pb,
            format!("{} triangles", triangles.load(Ordering::Relaxed)),
        );
    }
    result?;
    Ok(Meshed {
        meshed: todo.len(),
        skipped,
        triangles: triangles.load(Ordering::Relaxed),
    })
}
