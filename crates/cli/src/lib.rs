//! The `liquidsim` command: `check`, `convert`, `simulate`, `mesh`, `render`, `run`, `view`,
//! `cluster`, `video` and `export`.
//!
//! A thin library around the stage crates so that tests run the very pipeline the binary runs,
//! in-process. Each subcommand lives in its own module with its clap `Args` and a `run` function;
//! this file only wires them together and maps failures to exit codes:
//! 0 success, 1 runtime failure, 2 invalid input (a bad scene, a bad option, an unreadable file).
//!
//! # Example
//! The binary's entry point, called in-process: `liquidsim check` on a small scene file, then on
//! a broken one.
//!
//! ```
//! let dir = std::env::temp_dir().join(format!("liquidsim-doc-{}", std::process::id()));
//! std::fs::create_dir_all(&dir)?;
//! let scene = dir.join("drop.toml");
//! let text = r#"
//! [simulation]
//! domain = { min = [-0.2, 0.0, -0.2], max = [0.2, 0.4, 0.2] }
//!
//! [[fluids]]
//! name = "water"
//! spacing = 0.01
//!
//! [[bodies]]
//! fluid = "water"
//! shape = { kind = "sphere", center = [0.0, 0.2, 0.0], radius = 0.05 }
//! "#;
//! std::fs::write(&scene, text)?;
//! let path = scene.to_str().expect("a UTF-8 temporary directory");
//! assert_eq!(liquidsim::main_with_args(["liquidsim", "--quiet", "check", path]), 0);
//!
//! // A negative spacing: invalid input, exit code 2.
//! std::fs::write(&scene, text.replace("spacing = 0.01", "spacing = -0.01"))?;
//! assert_eq!(liquidsim::main_with_args(["liquidsim", "--quiet", "check", path]), 2);
//! std::fs::remove_dir_all(&dir)?;
//! # Ok::<(), std::io::Error>(())
//! ```

#![warn(missing_docs)]

use std::path::Path;

use clap::{Parser, Subcommand};

pub mod check;
pub mod cluster;
pub mod convert;
pub mod error;
pub mod export;
pub mod farm;
pub mod live;
pub mod mesh;
pub mod pipeline;
pub mod progress;
pub mod render;
pub mod rundir;
pub mod save;
pub mod simulate;
pub mod timeline;
pub mod video;
pub mod view;

pub use error::CliError;

/// LiquidSim: simulate liquids with particles and render them photorealistically.
#[derive(Debug, Parser)]
#[command(name = "liquidsim", version, about, long_about = None, propagate_version = true)]
pub struct Cli {
    /// Worker threads for every parallel stage (default: all cores). Results do not depend on it.
    #[arg(long, global = true, value_name = "N")]
    pub threads: Option<usize>,

    /// Print no progress bars (errors and summaries are still printed).
    #[arg(long, short, global = true)]
    pub quiet: bool,

    /// The subcommand.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Validate a scene file and print a summary of what it will simulate and render.
    Check(check::CheckArgs),
    /// Convert a particle file between formats chosen by extension (.lsf, .vtk, .ply).
    Convert(convert::ConvertArgs),
    /// Simulate a scene into a run directory: frames, stats.csv and checkpoints (--resume).
    Simulate(simulate::SimulateArgs),
    /// Mesh particle frames of a run directory (or one particle file) by marching cubes.
    Mesh(mesh::MeshArgs),
    /// Ray-trace meshed frames of a run directory to images (or a scene file with no fluid).
    Render(render::RenderArgs),
    /// Simulate, mesh and render every frame of a scene in one go (resumable).
    Run(pipeline::RunArgs),
    /// Show a run directory in the browser: particles, meshes, images, stats, ray trees (live).
    View(view::ViewArgs),
    /// Run a shot on a SLURM cluster: submit the simulate and mesh+render jobs, follow them.
    #[command(long_about = cluster::ABOUT)]
    Cluster(cluster::ClusterArgs),
    /// Assemble the rendered images of a run directory into a film with ffmpeg (H.264 MP4).
    #[command(long_about = video::ABOUT)]
    Video(video::VideoArgs),
    /// Export one frame (camera, lights, solids, materials, the liquid split by interface) as a
    /// Mitsuba 3 scene: scene.xml and PLY meshes.
    Export(export::ExportArgs),
}

/// The `--set key.path=value` options of every subcommand that reads a scene file.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct SceneOverrides {
    /// Override a scene setting (repeatable), e.g. `--set simulation.duration=0.5 --set
    /// render.resolution=[320,180]`. The key path is the one validation messages print
    /// (`fluids[0].spacing`); the value is TOML, a bare word a string. Checked as the file's own
    /// values are, and recorded in the run directory's copy of the scene.
    #[arg(long = "set", value_name = "KEY.PATH=VALUE")]
    pub set: Vec<String>,
}

/// A scene read from its file with the overrides applied.
#[derive(Debug, Clone)]
pub struct LoadedScene {
    /// The validated scene.
    pub scene: liquidsim_scene::Scene,
    /// The scene text after the overrides: what a run directory records.
    pub text: String,
}

/// Reads, overrides and validates the scene at `path`; every failure is invalid input (exit 2).
pub fn read_scene(path: &Path, overrides: &SceneOverrides) -> Result<LoadedScene, CliError> {
    let parsed: Vec<liquidsim_scene::Override> = overrides
        .set
        .iter()
        .map(|s| liquidsim_scene::Override::parse(s))
        .collect::<Result<_, _>>()
        .map_err(CliError::invalid)?;
    match liquidsim_scene::load_scene_with(path, &parsed) {
        Ok((scene, text)) => Ok(LoadedScene { scene, text }),
        Err(e @ liquidsim_scene::SceneError::Read { .. }) => Err(CliError::invalid(e)),
        // The message already holds the file, line, column and key: no cause chain below it.
        Err(other) => Err(CliError::invalid(anyhow::anyhow!("{other}"))),
    }
}

/// Global options every subcommand sees.
#[derive(Debug, Clone, Copy)]
pub struct Globals {
    /// Suppress progress bars.
    pub quiet: bool,
}

/// Runs a parsed command line.
pub fn run(cli: Cli) -> Result<(), CliError> {
    let globals = Globals { quiet: cli.quiet };
    let command = cli.command;
    let go = move || match command {
        Command::Check(args) => check::run(&args, globals),
        Command::Convert(args) => convert::run(&args, globals),
        Command::Simulate(args) => simulate::run(&args, globals),
        Command::Mesh(args) => mesh::run(&args, globals),
        Command::Render(args) => render::run(&args, globals),
        Command::Run(args) => pipeline::run(&args, globals),
        Command::View(args) => view::run(&args, globals),
        Command::Cluster(args) => cluster::run(&args, globals),
        Command::Video(args) => video::run(&args, globals),
        Command::Export(args) => export::run(&args, globals),
    };
    match cli.threads {
        Some(n) => {
            if n == 0 {
                return Err(CliError::invalid(anyhow::anyhow!(
                    "--threads must be at least 1 (got 0)"
                )));
            }
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|e| CliError::runtime(anyhow::anyhow!("cannot start {n} threads: {e}")))?;
            pool.install(go)
        }
        None => go(),
    }
}

/// Parses `args` (including the program name) and runs them; returns the process exit code.
/// Used by the binary and by tests.
pub fn main_with_args<I, T>(args: I) -> u8
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() { 2 } else { 0 };
        }
    };
    match run(cli) {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("error: {e}");
            e.code
        }
    }
}
