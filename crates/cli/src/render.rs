//! `liquidsim render`: ray-trace frames of a run directory (`meshes/NNNNNN.ply` →
//! `images/NNNNNN.png`, and `.exr` on request), or a scene file with no fluid straight to an image
//! (`--scene`). Frames that have particles but no mesh yet are meshed first, exactly as
//! `liquidsim mesh` would mesh them. Tiles render in parallel and are checkpointed under `tiles/NNNNNN/`, so a killed
//! render resumes where it stopped with the identical image. `--trace-pixel X,Y` prints that
//! pixel's ray tree instead (the thesis' ray-debug mode).

use std::path::PathBuf;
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
    /// Samples per pixel, overriding `render.supersamples`.
    #[arg(long, value_name = "N")]
    pub spp: Option<u32>,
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

fn job_for(world: &World, args: &RenderArgs) -> Result<RenderJob, CliError> {
    job_from(RenderJob::from_world(world), args)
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

/// Checks `--resolution`, `--spp` and `--crop` against `scene`'s render settings, before any
/// work (`liquidsim run` checks them before it simulates).
pub fn check_options(args: &RenderArgs, scene: &Scene) -> Result<(), CliError> {
    let mut job = RenderJob::from_settings(&scene.render);
    // A share renders into the frame's tile checkpoints; any folder stands for them here.
    job.checkpoint_dir = args.tiles.as_ref().map(|_| PathBuf::from("tiles"));
    job_from(job, args).map(|_| ())
}

/// The scene's job with the options' overrides, checked.
fn job_from(mut job: RenderJob, args: &RenderArgs) -> Result<RenderJob, CliError> {
    if let Some(r) = &args.resolution {
        let [w, h] = parse_list::<2>(&r.to_lowercase(), 'x', "--resolution")?;
        if w == 0 || h == 0 {
            return Err(CliError::invalid(anyhow!(
                "--resolution {r}: width and height must be at least 1"
            )));
        }
        job.width = w;
        job.height = h;
    }
    if let Some(spp) = args.spp {
        job.spp = spp;
    }
    if let Some(c) = &args.crop {
        job.crop = Some(parse_list::<4>(c, ',', "--crop")?);
    }
    if let Some(t) = &args.tiles {
        job.share = Some(parse_share(t)?);
    }
    // Checks size, samples and crop now, so a bad option is exit code 2; the message names
    // the options that overrode the scene's settings.
    job.tiles().map_err(|e| {
        let given: Vec<String> = [
            args.resolution
                .as_ref()
                .map(|r| format!("--resolution {r}")),
            args.spp.map(|n| format!("--spp {n}")),
            args.crop.as_ref().map(|c| format!("--crop {c}")),
            args.tiles.as_ref().map(|t| format!("--tiles {t}")),
        ]
        .into_iter()
        .flatten()
        .collect();
        if given.is_empty() {
            CliError::invalid(e)
        } else {
            CliError::invalid(anyhow!("{e} (given {})", given.join(" ")))
        }
    })?;
    Ok(job)
}

/// Runs `liquidsim render`.
pub fn run(args: &RenderArgs, globals: Globals) -> Result<(), CliError> {
    run_in(args, globals, &progress::Display::standalone(globals.quiet))
}

/// Runs `liquidsim render`, drawing its progress in `display`: a bar of frames and, below it,
/// the tiles of the frame in flight.
pub fn run_in(
    args: &RenderArgs,
    globals: Globals,
    display: &progress::Display,
) -> Result<(), CliError> {
    if let Some(scene_path) = &args.scene {
        if args.tiles.is_some() {
            return Err(CliError::invalid(anyhow!(
                "--tiles splits a frame of a run directory, not --scene"
            )));
        }
        let scene = crate::read_scene(scene_path, &args.overrides)?.scene;
        let world = World::new(&scene, &[]).map_err(CliError::invalid)?;
        let job = job_for(&world, args)?;
        if let Some(p) = &args.trace_pixel {
            return print_trace(&world, &job, p);
        }
        let Some(out) = &args.output else {
            return Err(CliError::invalid(anyhow!(
                "--scene {} needs -o IMAGE, the image to write (or --trace-pixel X,Y)",
                scene_path.display()
            )));
        };
        let (film, _) = render_frame(&world, &job, &scene.name, display)?;
        let film = film.ok_or_else(|| anyhow!("the render of {} is incomplete", scene.name))?;
        let is_exr = out
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("exr"));
        if is_exr {
            film.write_exr(out).context("cannot write the image")?;
        } else {
            film.write_png(out).context("cannot write the image")?;
            if args.exr {
                film.write_exr(&out.with_extension("exr"))
                    .context("cannot write the image")?;
            }
        }
        println!("wrote {}", out.display());
        return Ok(());
    }
    if !args.overrides.set.is_empty() {
        return Err(CliError::invalid(anyhow!(
            "--set applies to a scene file (--scene, or `liquidsim simulate`/`run`): a run \
             directory's frames were made with its own scene.toml"
        )));
    }
    let run = RunDir::resolve_here(args.run_dir.as_deref()).map_err(CliError::invalid)?;
    let scene = run.load_scene().map_err(CliError::invalid)?;
    let selection = FrameSelection::from_options(args.frame, args.frames.as_deref())
        .map_err(CliError::invalid)?;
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
    check_options(args, &scene)?;
    let mut outputs = scene.render.outputs.clone();
    if args.exr && !outputs.contains(&ImageFormat::Exr) {
        outputs.push(ImageFormat::Exr);
    }
    let rendered = |n: u64| {
        outputs.iter().all(|f| match f {
            ImageFormat::Png => run.image_path(n, "png").exists(),
            ImageFormat::Exr => run.image_path(n, "exr").exists(),
        })
    };
    let wanted: Vec<u64> = if args.trace_pixel.is_some() {
        vec![frames[0]]
    } else {
        frames
            .iter()
            .copied()
            .filter(|&n| args.force || !rendered(n))
            .collect()
    };
    let unmeshed: Vec<u64> = wanted
        .into_iter()
        .filter(|&n| !run.mesh_path(n).exists())
        .collect();
    if !unmeshed.is_empty() {
        let plan = crate::mesh::MeshPlan::new(&scene, None)?;
        let done = crate::mesh::mesh_frames(&run, &plan, &unmeshed, false, display)?;
        display.println(format!(
            "meshed {} frame(s) first into {} ({} triangles)",
            done.meshed,
            run.meshes_dir().display(),
            done.triangles
        ));
    }
    if let Some(p) = &args.trace_pixel {
        let world = world_for_frame(&scene, &run, frames[0])?;
        let job = job_for(&world, args)?;
        return print_trace(&world, &job, p);
    }
    let stage = display.stage("render", frames.len() as u64);
    let start = Instant::now();
    let mut rays = 0u64;
    for &n in &frames {
        let png = run.image_path(n, "png");
        let exr = run.image_path(n, "exr");
        if rendered(n) && !args.force {
            if !globals.quiet {
                display.println(format!(
                    "frame {n}: already rendered ({}; --force re-renders)",
                    png.display()
                ));
            }
            stage.inc(1);
            continue;
        }
        let world = world_for_frame(&scene, &run, n)?;
        let mut job = RenderJob::from_world(&world);
        job.checkpoint_dir = Some(run.tiles_dir(n));
        let job = job_from(job, args)?;
        let (film, frame_rays) = render_frame(&world, &job, &format!("frame {n}"), display)
            .inspect_err(|_| stage.abandon())?;
        rays += frame_rays;
        let Some(film) = film else {
            stage.inc(1);
            continue;
        };
        for f in &outputs {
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
        if let Some(t) = &args.tiles {
            display.println(format!(
                "frame {n}: share {t} wrote the image, assembled from every share's tiles"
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
    World::new(scene, &[mesh]).map_err(CliError::invalid)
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
                job.spp,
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

fn print_trace(world: &World, job: &RenderJob, text: &str) -> Result<(), CliError> {
    let [x, y] = parse_list::<2>(text, ',', "--trace-pixel")?;
    let (color, rays) = trace_pixel(world, job, x, y).map_err(CliError::invalid)?;
    let mut out = String::new();
    out.push_str(&format!(
        "pixel ({x}, {y}) of {}×{} at {} spp: {}\n",
        job.width,
        job.height,
        job.spp,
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
