//! `liquidsim convert`: particle files between LiquidSim's `.lsf`, legacy VTK and PLY, each format
//! chosen by the file's extension — so our frames open in ParaView and Blender, and other
//! simulators' particles (SPlisHSPlasH, splashsurf inputs) can be meshed and rendered by us.

use std::path::PathBuf;

use anyhow::Context;
use clap::Args;
use liquidsim_scene::io;

use crate::{CliError, Globals};

/// Arguments of `liquidsim convert`.
#[derive(Debug, Args)]
pub struct ConvertArgs {
    /// Input particle file: `.lsf`, `.vtk` (legacy, ASCII or binary) or `.ply` (ASCII or binary).
    pub input: PathBuf,
    /// Output particle file: `.lsf`, `.vtk` (binary legacy VTK for ParaView) or `.ply`
    /// (binary little-endian point cloud). Written atomically.
    pub output: PathBuf,
    /// Fluid id given to particles whose input has none (VTK and PLY from other tools).
    #[arg(long, default_value_t = 0, value_name = "ID")]
    pub fluid: u16,
}

/// Runs `liquidsim convert`.
pub fn run(args: &ConvertArgs, _globals: Globals) -> Result<(), CliError> {
    let ext = args
        .output
        .extension()
        .map(|e| e.to_string_lossy().to_lowercase())
        .unwrap_or_default();
    if !matches!(ext.as_str(), "lsf" | "vtk" | "ply") {
        return Err(CliError::invalid(anyhow::anyhow!(
            "{}: unknown output format {ext:?} (expected .lsf, .vtk or .ply)",
            args.output.display()
        )));
    }
    let mut frame = io::read_particles(&args.input).map_err(|e| {
        CliError::invalid(anyhow::Error::new(e).context("cannot read the input particle file"))
    })?;
    if args.fluid != 0 && frame.fluid_ids.iter().all(|&id| id == 0) {
        frame.fluid_ids.iter_mut().for_each(|id| *id = args.fluid);
    }
    io::write_particles(&args.output, &frame).context("cannot write the output particle file")?;
    println!(
        "{} -> {}: {} particles, frame {}, t = {} s",
        args.input.display(),
        args.output.display(),
        frame.len(),
        frame.frame,
        frame.time
    );
    Ok(())
}
