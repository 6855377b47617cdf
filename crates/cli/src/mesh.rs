//! `liquidsim mesh`: surfaces of particle frames by sparse marching cubes (SPEC §2, issue 4).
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
use liquidsim_scene::{Aabb, Shape, io};
use rayon::prelude::*;

use crate::rundir::{FrameSelection, RunDir};
use crate::{CliError, Globals, progress};

/// Arguments of `liquidsim mesh`.
#[derive(Debug, Args)]
pub struct MeshArgs {
    /// Run directory made by `liquidsim simulate` (holds `scene.toml` and `frames/`).
    #[arg(required_unless_present = "particles", conflicts_with = "particles")]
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
    /// Do not clip the surface against the scene's solids and walls.
    #[arg(long)]
    pub no_clip: bool,
}

impl MeshArgs {
    /// Applies the command-line overrides.
    fn apply(&self, mut p: MeshParams) -> MeshParams {
        if let Some(x) = self.cell_size {
            p.cell_size = x;
        }
        if let Some(r) = self.kernel_radius {
            p.kernel_radius = r;
        }
        if let Some(l) = self.iso {
            p.iso_level = l;
        }
        if let Some(n) = self.smoothing {
            p.smoothing_iterations = n;
        }
        p
    }
}

/// Runs `liquidsim mesh`.
pub fn run(args: &MeshArgs, globals: Globals) -> Result<(), CliError> {
    run_in(args, &progress::Display::standalone(globals.quiet))
}

/// Runs `liquidsim mesh`, drawing its progress in `display`.
pub fn run_in(args: &MeshArgs, display: &progress::Display) -> Result<(), CliError> {
    match (&args.particles, &args.output, &args.run_dir) {
        (Some(input), Some(output), _) => mesh_file(args, input, output),
        (None, _, Some(dir)) => mesh_run(args, dir, display),
        _ => Err(CliError::invalid(anyhow!(
            "give a run directory, or --particles FILE -o OUT.ply"
        ))),
    }
}

/// `--particles FILE -o OUT`: one file, no walls.
fn mesh_file(args: &MeshArgs, input: &Path, output: &Path) -> Result<(), CliError> {
    let frame = io::read_particles(input).map_err(|e| {
        CliError::invalid(anyhow::Error::new(e).context("cannot read the particle file"))
    })?;
    let spacing = match args.spacing {
        Some(s) if s.is_finite() && s > 0.0 => s,
        Some(s) => {
            return Err(CliError::invalid(anyhow!(
                "--spacing {s}: must be positive"
            )));
        }
        None => estimate_spacing(&frame.positions).unwrap_or(1.0),
    };
    let fluids = frame.count_per_fluid().len();
    let params = args
        .apply(MeshParams::new(0.5 * spacing, 2.0 * spacing))
        .with_spacings(vec![spacing; fluids]);
    params.validate().map_err(CliError::invalid)?;
    let mesh = mesh_particles(&frame, &params, &[], None).map_err(CliError::invalid)?;
    io::write_mesh(output, &mesh)
        .map_err(|e| CliError::runtime(anyhow::Error::new(e).context("cannot write the mesh")))?;
    println!(
        "{} -> {}: {} particles (spacing {:.3} mm), {} vertices, {} triangles",
        input.display(),
        output.display(),
        frame.len(),
        spacing * 1e3,
        mesh.positions.len(),
        mesh.triangle_count()
    );
    Ok(())
}

/// A run directory: every selected frame to `meshes/NNNNNN.ply`.
fn mesh_run(args: &MeshArgs, dir: &Path, display: &progress::Display) -> Result<(), CliError> {
    let run = RunDir::new(dir);
    let scene = run.load_scene().map_err(CliError::invalid)?;
    let base = MeshParams::from_scene(&scene)
        .ok_or_else(|| CliError::invalid(anyhow!("the scene has no fluids to mesh")))?;
    let params = args.apply(base);
    params.validate().map_err(CliError::invalid)?;
    let (solids, domain): (Vec<Shape>, Option<Aabb>) = if scene.mesh.clip_solids && !args.no_clip {
        (
            scene.solids.iter().map(|s| s.shape).collect(),
            Some(scene.simulation.domain),
        )
    } else {
        (Vec::new(), None)
    };
    let selection = FrameSelection::from_options(args.frame, args.frames.as_deref())
        .map_err(CliError::invalid)?;
    let available = run.complete_frames();
    let chosen = selection.pick(&available);
    if chosen.is_empty() {
        return Err(CliError::invalid(anyhow!(
            "no particle frames to mesh in {} ({selection} selected, {} frames present)",
            run.frames_dir().display(),
            available.len()
        )));
    }
    let todo: Vec<u64> = chosen
        .iter()
        .copied()
        .filter(|&n| args.force || !run.mesh_path(n).exists())
        .collect();
    let skipped = chosen.len() - todo.len();
    let pb = display.stage("mesh", chosen.len() as u64);
    pb.set_position(skipped as u64);
    let triangles = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    // Frames in parallel; each frame also splits its cells over the pool (rayon nests the two).
    let result: Result<(), CliError> = todo.par_iter().try_for_each(|&n| {
        if progress::interrupted() {
            return Err(CliError::runtime(anyhow!(
                "interrupted: {} frames meshed, the rest left for a later run",
                done.load(Ordering::SeqCst)
            )));
        }
        let path = run.frame_path(n, "lsf");
        let frame = io::read_particles(&path)
            .with_context(|| format!("cannot read frame {n}"))
            .map_err(CliError::runtime)?;
        let mesh = mesh_particles(&frame, &params, &solids, domain)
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
    display.suspend(|| {
        println!(
            "meshed {} frames into {} ({} already meshed, skipped; {} triangles in all)",
            todo.len(),
            run.meshes_dir().display(),
            skipped,
            triangles.load(Ordering::Relaxed)
        )
    });
    Ok(())
}
