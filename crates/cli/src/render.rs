//! `liquidsim render`: ray-trace frames of a run directory (`meshes/NNNNNN.ply` →
//! `images/NNNNNN.png`, and `.exr` on request), or a scene file with no fluid straight to an image
//! (`--scene`). Frames that have particles but no mesh yet are meshed first, exactly as
//! `liquidsim mesh` would mesh them. Tiles render in parallel and are checkpointed under `tiles/NNNNNN/`, so a killed
//! render resumes where it stopped with the identical image. `--trace-pixel X,Y` prints that
//! pixel's ray tree instead (the thesis' ray-debug mode).

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, anyhow};
use clap::Args;
use liquidsim_raytrace::{
    Film, RayKind, RayRecord, RenderJob, RenderOutcome, World, clear_checkpoints, render,
    trace_pixel,
};
use liquidsim_scene::{ImageFormat, Mesh, Scene};

use crate::progress;
use crate::rundir::{FrameSelection, RunDir};
use crate::{CliError, Globals};

/// Arguments of `liquidsim render`.
#[derive(Debug, Args)]
pub struct RenderArgs {
    /// Run directory with `scene.toml` and `frames/` or `meshes/` (from `liquidsim simulate`;
    /// frames without a mesh are meshed first). Default: the current directory when it is one,
    /// else the only run directory under `out/`.
    #[arg(conflicts_with = "scene")]
    pub run_dir: Option<PathBuf>,
    /// Render this scene file directly, objects only (no fluid), to the image given by `-o`
    /// (or, with `--trace-pixel`, print one pixel's ray tree).
    #[arg(long, value_name = "SCENE.toml")]
    pub scene: Option<PathBuf>,
    /// Output image of `--scene` (`.png`; `.exr` for linear radiance).
    #[arg(short, long, value_name = "IMAGE")]
    pub output: Option<PathBuf>,
    /// Render only this frame.
    #[arg(long, value_name = "N", conflicts_with = "frames")]
    pub frame: Option<u64>,
    /// Render an inclusive range of frames, `A..B` (default: every simulated or meshed frame).
    #[arg(long, value_name = "A..B")]
    pub frames: Option<String>,
    /// Image size, overriding the scene's `render.resolution`.
    #[arg(long, value_name = "WxH")]
    pub resolution: Option<String>,
    /// Samples per pixel, overriding `render.supersamples` (`--spp` for short).
    #[arg(long, visible_alias = "spp", value_name = "N")]
    pub supersamples: Option<u32>,
    /// Render only the window `[x0, x1) × [y0, y1)` of the image (the image has its size).
    #[arg(long, value_name = "x0,y0,x1,y1")]
    pub crop: Option<String>,
    /// Also write linear-radiance OpenEXR images (besides the scene's `render.outputs`).
    #[arg(long)]
    pub exr: bool,
    /// Re-render frames whose images already exist.
    #[arg(long)]
    pub force: bool,
    /// Render only the K-th of M shares of the frame's tiles (1 ≤ K ≤ M) into its tile
    /// checkpoints, so M processes (cluster tasks) can split one frame. The share that finds
    /// every tile done writes the image, identical to a one-process render; if that one was
    /// killed, running any share again (it has nothing left to render) writes it.
    #[arg(
        long,
        value_name = "K/M",
        requires = "frame",
        conflicts_with = "trace_pixel"
    )]
    pub tiles: Option<String>,
    /// Print the ray tree of pixel X,Y (every primary, shadow, reflected and refracted ray) and
    /// write no image.
    #[arg(long, value_name = "X,Y")]
    pub trace_pixel: Option<String>,
    /// Overrides of the settings of the `--scene` file.
    #[command(flatten)]
    pub overrides: crate::SceneOverrides,
}

fn parse_list<const N: usize>(text: &str, sep: char, what: &str) -> Result<[u32; N], CliError> {
    let parts: Vec<&str> = text.split(sep).map(str::trim).collect();
    let bad = || {
        CliError::invalid(anyhow!(
            "{what} {text:?}: expected {N} whole numbers separated by {sep:?}"
        ))
    };
    if parts.len() != N {
        return Err(bad());
    }
    let mut out = [0u32; N];
    for (o, p) in out.iter_mut().zip(parts) {
        *o = p.parse().map_err(|_| bad())?;
    }
    Ok(out)
}

/// Parses `--tiles K/M` (1-based `K`) into the job's 0-based share `[K - 1, M]`.
fn parse_share(text: &str) -> Result<[u32; 2], CliError> {
    let [k, m] = parse_list::<2>(text, '/', "--tiles")?;
    if m == 0 || k == 0 || k > m {
        return Err(CliError::invalid(anyhow!(
            "--tiles {text}: the share K/M needs 1 ≤ K ≤ M"
        )));
    }
    Ok([k - 1, m])
}

/// The command-line settings that override the scene's `[render]` for every frame, parsed.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct RenderOverrides {
    /// Image size `[width, height]` (`--resolution WxH`).
    pub resolution: Option<[u32; 2]>,
    /// Samples per pixel (`--spp`, the scene's `render.supersamples`).
    pub supersamples: Option<u32>,
    /// Window `[x0, y0, x1, y1]` of the image to render (`--crop`).
    pub crop: Option<[u32; 4]>,
    /// The 0-based share `[k, m]` of the frame's tiles (`--tiles K/M`).
    pub share: Option<[u32; 2]>,
    /// The options as given, for messages that name them.
    given: Vec<String>,
}

impl RenderOverrides {
    /// Parses the options of `liquidsim render` and `liquidsim run`.
    pub fn parse(
        resolution: Option<&str>,
        supersamples: Option<u32>,
        crop: Option<&str>,
        tiles: Option<&str>,
    ) -> Result<RenderOverrides, CliError> {
        let resolution = match resolution {
            Some(r) => {
                let [w, h] = parse_list::<2>(&r.to_lowercase(), 'x', "--resolution")?;
                if w == 0 || h == 0 {
                    return Err(CliError::invalid(anyhow!(
                        "--resolution {r}: width and height must be at least 1"
                    )));
                }
                Some([w, h])
            }
            None => None,
        };
        let given = [
            resolution.map(|_| format!("--resolution {}", resolution_text(resolution))),
            supersamples.map(|n| format!("--supersamples {n}")),
            crop.map(|c| format!("--crop {c}")),
            tiles.map(|t| format!("--tiles {t}")),
        ]
        .into_iter()
        .flatten()
        .collect();
        Ok(RenderOverrides {
            resolution,
            supersamples,
            crop: crop
                .map(|c| parse_list::<4>(c, ',', "--crop"))
                .transpose()?,
            share: tiles.map(parse_share).transpose()?,
            given,
        })
    }

    /// The `k`-th (1-based) of `m` shares of each frame's tiles, nothing else overridden (what
    /// `--tiles K/M` alone gives).
    pub fn tile_share(k: u32, m: u32) -> RenderOverrides {
        RenderOverrides {
            share: Some([k.saturating_sub(1), m]),
            given: vec![format!("--tiles {k}/{m}")],
            ..RenderOverrides::default()
        }
    }

    /// The overrides `args` gives.
    fn from_args(args: &RenderArgs) -> Result<RenderOverrides, CliError> {
        RenderOverrides::parse(
            args.resolution.as_deref(),
            args.supersamples,
            args.crop.as_deref(),
            args.tiles.as_deref(),
        )
    }

    /// `job` with the overrides applied, its size, samples and crop checked (exit code 2; the
    /// message names the options that overrode the scene's settings).
    pub fn apply(&self, mut job: RenderJob) -> Result<RenderJob, CliError> {
        if let Some([w, h]) = self.resolution {
            job.width = w;
            job.height = h;
        }
        if let Some(n) = self.supersamples {
            job.supersamples = n;
        }
        if self.crop.is_some() {
            job.crop = self.crop;
        }
        if self.share.is_some() {
            job.share = self.share;
        }
        job.tiles().map_err(|e| {
            if self.given.is_empty() {
                CliError::invalid(e)
            } else {
                CliError::invalid(anyhow!("{e} (given {})", self.given.join(" ")))
            }
        })?;
        Ok(job)
    }

    /// Checks the overrides against `scene`'s render settings, before any work (`liquidsim
    /// run` checks them before it simulates).
    pub fn check(&self, scene: &Scene) -> Result<(), CliError> {
        let mut job = RenderJob::from_settings(&scene.render);
        // A share renders into the frame's tile checkpoints; any folder stands for them here.
        job.checkpoint_dir = self.share.map(|_| PathBuf::from("tiles"));
        self.apply(job).map(|_| ())
    }
}

fn resolution_text(r: Option<[u32; 2]>) -> String {
    r.map(|[w, h]| format!("{w}x{h}")).unwrap_or_default()
}

/// What `liquidsim render` does, resolved and checked before any pixel is traced.
pub enum RenderTask {
    /// A scene file with no fluid, to one image (or one pixel's ray tree).
    Scene {
        /// The scene, with its overrides applied.
        scene: Scene,
        /// The image to write (`.png`, or `.exr` for linear radiance); `None` with `trace`.
        output: Option<PathBuf>,
        /// Also write a linear-radiance EXR beside a PNG.
        exr: bool,
    },
    /// Frames of a run directory to `images/NNNNNN.png` (and `.exr`).
    Run {
        /// The run directory.
        run: RunDir,
        /// Its scene copy.
        scene: Scene,
        /// The frames chosen (each has a mesh, or particles to mesh first).
        frames: Vec<u64>,
        /// The image formats to write.
        outputs: Vec<ImageFormat>,
        /// Re-render frames whose images exist.
        force: bool,
    },
}

/// A render, resolved: what to render, the overrides of its settings, and whether to print one
/// pixel's ray tree instead.
pub struct RenderPlan {
    /// What to render.
    pub task: RenderTask,
    /// The command line's overrides of the scene's `[render]`.
    pub overrides: RenderOverrides,
    /// Print the ray tree of this pixel and write no image.
    pub trace_pixel: Option<[u32; 2]>,
}

impl RenderPlan {
    /// The plan `args` describe, every option checked (exit code 2) before any work.
    pub fn from_args(args: &RenderArgs) -> Result<RenderPlan, CliError> {
        let overrides = RenderOverrides::from_args(args)?;
        let trace_pixel = args
            .trace_pixel
            .as_deref()
            .map(|p| parse_list::<2>(p, ',', "--trace-pixel"))
            .transpose()?;
        if let Some(scene_path) = &args.scene {
            if overrides.share.is_some() {
                return Err(CliError::invalid(anyhow!(
                    "--tiles splits a frame of a run directory, not --scene"
                )));
            }
            let scene = crate::read_scene(scene_path, &args.overrides)?.scene;
            if args.output.is_none() && trace_pixel.is_none() {
                return Err(CliError::invalid(anyhow!(
                    "--scene {} needs -o IMAGE, the image to write (or --trace-pixel X,Y)",
                    scene_path.display()
                )));
            }
            overrides.check(&scene)?;
            let task = RenderTask::Scene {
                scene,
                output: args.output.clone(),
                exr: args.exr,
            };
            return Ok(RenderPlan {
                task,
                overrides,
                trace_pixel,
            });
        }
        if !args.overrides.set.is_empty() {
            return Err(CliError::invalid(anyhow!(
                "--set applies to a scene file (--scene, or `liquidsim simulate`/`run`): a run \
                 directory's frames were made with its own scene.toml"
            )));
        }
        let run = RunDir::resolve_here(args.run_dir.as_deref()).map_err(CliError::invalid)?;
        let selection = FrameSelection::from_options(args.frame, args.frames.as_deref())
            .map_err(CliError::invalid)?;
        RenderPlan::for_run(
            run,
            &selection,
            overrides,
            args.exr,
            args.force,
            trace_pixel,
        )
    }

    /// The plan of rendering the frames of `run` that `selection` picks.
    pub fn for_run(
        run: RunDir,
        selection: &FrameSelection,
        overrides: RenderOverrides,
        exr: bool,
        force: bool,
        trace_pixel: Option<[u32; 2]>,
    ) -> Result<RenderPlan, CliError> {
        let scene = run.load_scene().map_err(CliError::invalid)?;
        // A frame can be rendered when it has a mesh, or particles to mesh now.
        let mut available = run.meshed_frames();
        available.extend(run.complete_frames());
        available.sort_unstable();
        available.dedup();
        let frames = selection.pick(&available);
        if frames.is_empty() {
            return Err(CliError::invalid(anyhow!(
                "no frame to render in {} ({selection}: no mesh in meshes/ and no particles in \
                 frames/; run `liquidsim simulate` first)",
                run.root().display()
            )));
        }
        // A bad --resolution, --spp or --crop is an error even when every frame is already
        // rendered and would be skipped.
        overrides.check(&scene)?;
        let mut outputs = scene.render.outputs.clone();
        if exr && !outputs.contains(&ImageFormat::Exr) {
            outputs.push(ImageFormat::Exr);
        }
        Ok(RenderPlan {
            task: RenderTask::Run {
                run,
                scene,
                frames,
                outputs,
                force,
            },
            overrides,
            trace_pixel,
        })
    }
}

/// Runs `liquidsim render`.
pub fn run(args: &RenderArgs, globals: Globals) -> Result<(), CliError> {
    execute(
        &RenderPlan::from_args(args)?,
        globals,
        &progress::Display::standalone(globals.quiet),
    )
}

/// Does `plan`, drawing its progress in `display`: a bar of frames and, below it, the tiles of
/// the frame in flight.
pub fn execute(
    plan: &RenderPlan,
    globals: Globals,
    display: &progress::Display,
) -> Result<(), CliError> {
    match &plan.task {
        RenderTask::Scene { scene, output, exr } => {
            let world = World::new(scene, &[]).map_err(CliError::invalid)?;
            let job = plan.overrides.apply(RenderJob::from_world(&world))?;
            if let Some(p) = plan.trace_pixel {
                return print_trace(&world, &job, p);
            }
            let Some(out) = output else {
                return Err(CliError::invalid(anyhow!(
                    "rendering {} needs an image to write",
                    scene.name
                )));
            };
            write_scene_image(&world, &job, &scene.name, out, *exr, display)
        }
        RenderTask::Run {
            run,
            scene,
            frames,
            outputs,
            force,
        } => render_run(plan, run, scene, frames, outputs, *force, globals, display),
    }
}

/// `--scene FILE -o IMAGE`: renders and writes the one image (`.exr` is linear radiance; with
/// `exr` a PNG also gets an EXR beside it).
fn write_scene_image(
    world: &World,
    job: &RenderJob,
    name: &str,
    out: &Path,
    exr: bool,
    display: &progress::Display,
) -> Result<(), CliError> {
    let (film, _) = render_frame(world, job, name, display)?;
    let film = film.ok_or_else(|| anyhow!("the render of {name} is incomplete"))?;
    let is_exr = out
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("exr"));
    if is_exr {
        film.write_exr(out).context("cannot write the image")?;
    } else {
        film.write_png(out).context("cannot write the image")?;
        if exr {
            film.write_exr(&out.with_extension("exr"))
                .context("cannot write the image")?;
        }
    }
    println!("wrote {}", out.display());
    Ok(())
}

/// Renders the frames of a run directory, meshing first those that have no mesh.
#[allow(clippy::too_many_arguments)]
fn render_run(
    plan: &RenderPlan,
    run: &RunDir,
    scene: &Scene,
    frames: &[u64],
    outputs: &[ImageFormat],
    force: bool,
    globals: Globals,
    display: &progress::Display,
) -> Result<(), CliError> {
    let rendered = |n: u64| {
        outputs.iter().all(|f| match f {
            ImageFormat::Png => run.image_path(n, "png").exists(),
            ImageFormat::Exr => run.image_path(n, "exr").exists(),
        })
    };
    let wanted: Vec<u64> = if plan.trace_pixel.is_some() {
        vec![frames[0]]
    } else {
        frames
            .iter()
            .copied()
            .filter(|&n| force || !rendered(n))
            .collect()
    };
    let unmeshed: Vec<u64> = wanted
        .into_iter()
        .filter(|&n| !run.mesh_path(n).exists())
        .collect();
    if !unmeshed.is_empty() {
        let mesh_plan = crate::mesh::MeshPlan::new(scene, &crate::mesh::MeshOverrides::NONE)?;
        let done = crate::mesh::mesh_frames(run, &mesh_plan, &unmeshed, false, display)?;
        display.println(format!(
            "meshed {} frame(s) first into {} ({} triangles)",
            done.meshed,
            run.meshes_dir().display(),
            done.triangles
        ));
    }
    if let Some(p) = plan.trace_pixel {
        let world = world_for_frame(scene, run, frames[0])?;
        let job = plan.overrides.apply(RenderJob::from_world(&world))?;
        return print_trace(&world, &job, p);
    }
    let stage = display.stage("render", frames.len() as u64);
    let start = Instant::now();
    let mut rays = 0u64;
    for &n in frames {
        let png = run.image_path(n, "png");
        let exr = run.image_path(n, "exr");
        if rendered(n) && !force {
            if !globals.quiet {
                display.println(format!(
                    "frame {n}: already rendered ({}; --force re-renders)",
                    png.display()
                ));
            }
            stage.inc(1);
            continue;
        }
        let world = world_for_frame(scene, run, n)?;
        let mut job = RenderJob::from_world(&world);
        job.checkpoint_dir = Some(run.tiles_dir(n));
        let job = plan.overrides.apply(job)?;
        let (film, frame_rays) = render_frame(&world, &job, &format!("frame {n}"), display)
            .inspect_err(|_| stage.abandon())?;
        rays += frame_rays;
        let Some(film) = film else {
            stage.inc(1);
            continue;
        };
        for f in outputs {
            match f {
                ImageFormat::Png => film.write_png(&png),
                ImageFormat::Exr => film.write_exr(&exr),
            }
            .with_context(|| format!("cannot write the image of frame {n}"))?;
        }
        // Two shares that finished at once both write the (same) image and both clear.
        let tiles = run.tiles_dir(n);
        if let Err(e) = clear_checkpoints(&tiles)
            && tiles.exists()
        {
            return Err(anyhow::Error::new(e)
                .context("cannot remove finished tiles")
                .into());
        }
        if let Some([k, m]) = plan.overrides.share {
            display.println(format!(
                "frame {n}: share {}/{m} wrote the image, assembled from every share's tiles",
                k + 1
            ));
        }
        stage.inc(1);
        stage.set_message(format!("frame {n} written"));
    }
    let secs = start.elapsed().as_secs_f64().max(1e-9);
    display.finish(
        &stage,
        format!(
            "{:.1} M rays, {:.1} Mrays/s",
            rays as f64 / 1e6,
            rays as f64 / secs / 1e6
        ),
    );
    Ok(())
}

fn world_for_frame(scene: &Scene, run: &RunDir, n: u64) -> Result<World, CliError> {
    let path = run.mesh_path(n);
    let mesh: Mesh = liquidsim_scene::io::read_mesh(&path).map_err(|e| {
        crate::rundir::read_failure(e, format!("cannot read the mesh of frame {n}"))
    })?;
    // Moving solids at their pose at the frame's time, where the solver and the mesher had them.
    let t = scene.simulation.frame_time(n);
    World::at_time(scene, &[mesh], t).map_err(CliError::invalid)
}

/// Renders one job with a progress bar (tiles, rays per second) and returns the image and the
/// number of rays traced; Ctrl-C stops after the tiles in flight, which stay checkpointed.
/// A tile share (`job.share`) whose tiles are done while other shares' are missing returns no
/// image.
fn render_frame(
    world: &World,
    job: &RenderJob,
    label: &str,
    display: &progress::Display,
) -> Result<(Option<Film>, u64), CliError> {
    let tiles = job.tiles().map_err(CliError::invalid)?.len() as u64;
    let bar = display.sub(tiles, label.to_string());
    let start = Instant::now();
    let cancel = progress::interrupt_flag();
    let last = std::sync::Mutex::new((start, 0u64, 0usize));
    let outcome = render(world, job, Some(&cancel), &|p| {
        bar.set_position(p.tiles_done as u64);
        let secs = start.elapsed().as_secs_f64().max(1e-9);
        bar.set_message(format!("{:.1} Mrays/s", p.rays as f64 / secs / 1e6));
        if let Ok(mut l) = last.lock() {
            *l = (Instant::now(), p.rays, p.tiles_resumed);
        }
    })
    .map_err(|e| CliError::runtime(anyhow::Error::new(e)))?;
    display.clear(&bar);
    let (last_tile, share_rays, resumed) = last.into_inner().unwrap_or((start, 0, 0));
    if let (Some([k, m]), RenderOutcome::Incomplete { done, total }) = (job.share, &outcome)
        && !cancel.load(std::sync::atomic::Ordering::Relaxed)
    {
        display.println(format!(
            "{label}: share {}/{m} done in {:.2} s ({resumed} tiles resumed); {done} of {total} \
             tiles now rendered, the last share to finish writes the image",
            k + 1,
            start.elapsed().as_secs_f64()
        ));
        return Ok((None, share_rays));
    }
    match outcome {
        RenderOutcome::Complete {
            film,
            rays,
            resumed,
        } => {
            let secs = start.elapsed().as_secs_f64();
            display.println(format!(
                "{label}: {}×{} at {} spp in {secs:.2} s, {:.1} M rays ({:.1} Mrays/s){}",
                film.width,
                film.height,
                job.supersamples,
                rays as f64 / 1e6,
                rays as f64 / secs.max(1e-9) / 1e6,
                if resumed > 0 {
                    format!(", {resumed} tiles resumed")
                } else {
                    String::new()
                }
            ));
            if let Some([_, m]) = job.share {
                // What the share spent after its last tile: reading the others', the film.
                display.println(format!(
                    "{label}: assembled from {m} shares' tiles in {:.1} ms",
                    last_tile.elapsed().as_secs_f64() * 1e3
                ));
            }
            Ok((Some(film), rays))
        }
        RenderOutcome::Incomplete { done, total } => Err(CliError::runtime(anyhow!(
            "{label}: stopped after {done} of {total} tiles; run the same command again to resume"
        ))),
    }
}

fn fmt_v(v: glam::Vec3) -> String {
    format!("({:.4}, {:.4}, {:.4})", v.x, v.y, v.z)
}

fn print_trace(world: &World, job: &RenderJob, [x, y]: [u32; 2]) -> Result<(), CliError> {
    let (color, rays) = trace_pixel(world, job, x, y).map_err(CliError::invalid)?;
    let mut out = String::new();
    out.push_str(&format!(
        "pixel ({x}, {y}) of {}×{} at {} spp: {}\n",
        job.width,
        job.height,
        job.supersamples,
        match color {
            Some(c) => format!("colour {}", fmt_v(c)),
            None => "no valid sample (filled from neighbours in the image)".into(),
        }
    ));
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); rays.len()];
    for (i, r) in rays.iter().enumerate() {
        if let Some(p) = r.parent {
            children[p].push(i);
        }
    }
    let mut sample = 0;
    for (i, r) in rays.iter().enumerate() {
        if r.parent.is_none() {
            out.push_str(&format!("sample {sample}:\n"));
            sample += 1;
            write_ray(&mut out, &rays, &children, i, 1);
        }
    }
    print!("{out}");
    Ok(())
}

fn write_ray(
    out: &mut String,
    rays: &[RayRecord],
    children: &[Vec<usize>],
    i: usize,
    indent: usize,
) {
    let r = &rays[i];
    let pad = "  ".repeat(indent);
    let kind = match r.kind {
        RayKind::Primary => "primary",
        RayKind::Reflected => "reflected",
        RayKind::Refracted => "refracted",
        RayKind::Shadow => "shadow",
    };
    out.push_str(&format!(
        "{pad}{kind} depth {} from {} dir {} energy {}\n",
        r.depth,
        fmt_v(r.origin),
        fmt_v(r.dir),
        fmt_v(r.energy)
    ));
    match &r.hit {
        Some(h) => out.push_str(&format!(
            "{pad}  hit {} at t = {:.5} m, point {}, {} side, shading normal {}, geometric normal {}{}{}\n",
            h.object,
            h.t,
            fmt_v(h.point),
            if h.front { "front" } else { "back" },
            fmt_v(h.shading_normal),
            fmt_v(h.geometric_normal),
            if h.media.0.is_empty() { String::new() } else { format!(", media {} -> {}", h.media.0, h.media.1) },
            if r.rejected > 0 { format!(", {} wrong-side face(s) skipped", r.rejected) } else { String::new() }
        )),
        None => out.push_str(&format!("{pad}  no hit\n")),
    }
    for &c in &children[i] {
        write_ray(out, rays, children, c, indent + 1);
    }
    let what = if r.kind == RayKind::Shadow {
        "transmittance"
    } else {
        "returned"
    };
    match r.color {
        Some(c) => out.push_str(&format!("{pad}  {what} {}\n", fmt_v(c))),
        None => out.push_str(&format!("{pad}  invalid (maximum depth reached)\n")),
    }
}
