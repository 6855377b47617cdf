//! `liquidsim view`: the thesis' interactive window, in the browser. A small HTTP server
//! (`tiny_http`) serves the embedded single-page viewer (`web/dist/`, built from `web/src/` with
//! npm; see the README) and a read-only API over one run directory: the scene, the frame list
//! (polled by the page, so frames that `simulate` writes appear live), particle frames and meshes
//! as little-endian binary arrays, rendered images, `stats.csv`, the boundary particles and one
//! pixel's ray tree (the data of `render --trace-pixel`).
//!
//! With `--live` the solver runs inside the server (`crate::live`) and the page drives it:
//! then the positional argument is the scene file, and the run directory (`-o`, default
//! `out/<scene name>`) is written as `simulate` writes it. Every request must name this server
//! in its `Host` header (so a page of another site that rebinds its name to this address reads
//! nothing), and every request that changes something must be a `POST` that comes from the page
//! itself: an `Origin` of this server and the run's token, which only the page served here holds
//! (a `<meta>` of the page). Anything else is answered 403.
//!
//! Without `--live` nothing is written. Only files inside the run directory are served: a request path with `..`,
//! an empty or `.` component, a backslash, or one that leads outside the directory through a link
//! is answered 404. A frame that cannot be read (half-written, corrupt) is answered with a JSON
//! error the page shows; a handler that panics costs that request a 500, not the server.
//!
//! Binary layouts (all little-endian, arrays aligned for typed-array views):
//! - particles: `u32` total count, `u32` count sent `n`, `f64` time, then `n × 3 f32` positions,
//!   `n f32` speeds, `n u16` fluid ids. Above `--max-particles` every k-th particle is sent.
//! - mesh: `u32` vertex count `v`, `u32` triangle count `t`, `v × 3 f32` positions,
//!   `v × 3 f32` normals, `t × 3 u32` indices, then `u32` droplet count `d`, `d × 4 f32` (centre,
//!   radius), `d u32` fluid ids.
//! - boundary: `u32` count `n`, then `n × 3 f32` positions.

use std::io::Read;
use std::net::{IpAddr, Ipv4Addr, SocketAddr};
use std::path::{Component, Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use anyhow::{Context, anyhow};
use clap::Args;
use glam::Vec3;
use liquidsim_raytrace::{RayKind, RenderJob, World, trace_pixel};
use liquidsim_scene::{Fluid, Scene, Shape};
use serde_json::{Value, json};
use tiny_http::{Header, Method, Request, Response, Server};

use crate::live::Live;
use crate::rundir::{RunDir, numbered_files};
use crate::{CliError, Globals, progress};

/// The page, built by `npm run build` in `crates/cli/web` and committed, so a Rust toolchain
/// alone builds the viewer.
const INDEX_HTML: &str = include_str!("../web/dist/index.html");
const APP_JS: &str = include_str!("../web/dist/app.js");
const APP_CSS: &str = include_str!("../web/dist/app.css");

/// Arguments of `liquidsim view`.
#[derive(Debug, Args)]
pub struct ViewArgs {
    /// Run directory to show (from `liquidsim simulate`, `mesh`, `render` or `run`); it may
    /// still be written to: new frames appear in the page.
    pub run_dir: PathBuf,
    /// TCP port to listen on (0 picks a free one).
    #[arg(long, default_value_t = 8080)]
    pub port: u16,
    /// Address to listen on. The default, 127.0.0.1, is reachable from this machine only (use an
    /// SSH port forward from elsewhere); any other address serves the run to the network.
    #[arg(long, value_name = "ADDR", default_value_t = IpAddr::V4(Ipv4Addr::LOCALHOST))]
    pub bind: IpAddr,
    /// Largest number of particles sent to the page per frame; larger frames are decimated
    /// (every k-th particle) and the page says so.
    #[arg(long, value_name = "N", default_value_t = 1_000_000)]
    pub max_particles: usize,
    /// Run the solver inside the server and tune it from the page: the positional argument is
    /// then the scene file (TOML).
    #[arg(long)]
    pub live: bool,
    /// With `--live`: the run directory to write (default `out/<scene name>`).
    #[arg(short, long, value_name = "DIR", requires = "live")]
    pub output: Option<PathBuf>,
    /// With `--live`: continue the run in the output directory from its newest checkpoint
    /// (with the changes made before it) instead of starting again.
    #[arg(long, requires = "live")]
    pub resume: bool,
    /// With `--live`: start paused.
    #[arg(long, requires = "live")]
    pub paused: bool,
}

/// The solver of `view --live`, started on the scene file `args.run_dir`.
fn start_live(args: &ViewArgs) -> Result<Live, CliError> {
    let loaded = crate::read_scene(&args.run_dir, &crate::SceneOverrides::default())?;
    let run = args
        .output
        .clone()
        .map(RunDir::new)
        .unwrap_or_else(|| RunDir::default_for(&loaded.scene));
    let job = crate::simulate::SimulateJob::new(&args.run_dir, loaded, run, args.resume, false)?;
    Live::start(job, &args.run_dir, args.paused, args.max_particles).map_err(CliError::invalid)
}

/// A token no other page can guess: 128 bits from the standard library's randomly seeded
/// hasher keys.
fn fresh_token() -> String {
    use std::hash::{BuildHasher, Hasher};
    let part = |salt: u64| {
        let mut h = std::collections::hash_map::RandomState::new().build_hasher();
        h.write_u64(salt);
        h.write_u128(
            std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map(|d| d.as_nanos())
                .unwrap_or(0),
        );
        h.finish()
    };
    format!(
        "{:016x}{:016x}",
        part(1),
        part(u64::from(std::process::id()))
    )
}

/// Runs `liquidsim view` until Ctrl-C.
pub fn run(args: &ViewArgs, _globals: Globals) -> Result<(), CliError> {
    let live = if args.live {
        Some(start_live(args)?)
    } else {
        None
    };
    let dir = live
        .as_ref()
        .map_or(args.run_dir.clone(), |l| l.run_dir().root().to_path_buf());
    let mut viewer = Viewer::open(&dir, args.max_particles).map_err(CliError::invalid)?;
    if !args.bind.is_loopback() {
        eprintln!(
            "warning: listening on {}: anyone who can reach this address can read the run \
             directory {} (the default 127.0.0.1 keeps it to this machine)",
            args.bind,
            dir.display()
        );
    }
    let server = Server::http(SocketAddr::new(args.bind, args.port)).map_err(|e| {
        CliError::runtime(anyhow!("cannot listen on {}:{}: {e}", args.bind, args.port))
    })?;
    let port = server
        .server_addr()
        .to_ip()
        .map(|a| a.port())
        .unwrap_or(args.port);
    let host = match args.bind {
        IpAddr::V6(a) => format!("[{a}]"),
        IpAddr::V4(a) if a.is_unspecified() => "127.0.0.1".to_string(),
        IpAddr::V4(a) => a.to_string(),
    };
    if let Some(live) = live {
        viewer.hosts = [
            format!("127.0.0.1:{port}"),
            format!("localhost:{port}"),
            format!("[::1]:{port}"),
            format!("{host}:{port}"),
        ]
        .into();
        viewer.token = fresh_token();
        viewer.live = Some(live);
    }
    println!(
        "viewing {} at http://{host}:{port}/ (Ctrl-C stops)",
        dir.display()
    );
    serve(server, Arc::new(viewer));
    Ok(())
}

/// Answers requests on a few threads until Ctrl-C.
fn serve(server: Server, viewer: Arc<Viewer>) {
    let server = Arc::new(server);
    let stop = progress::interrupt_flag();
    let workers: Vec<_> = (0..4)
        .map(|_| {
            let server = Arc::clone(&server);
            let viewer = Arc::clone(&viewer);
            let stop = Arc::clone(&stop);
            std::thread::spawn(move || {
                while !stop.load(std::sync::atomic::Ordering::SeqCst) {
                    match server.recv_timeout(Duration::from_millis(200)) {
                        Ok(Some(request)) => viewer.answer(request),
                        Ok(None) => {}
                        Err(e) => eprintln!("warning: a connection failed: {e}"),
                    }
                }
            })
        })
        .collect();
    for w in workers {
        let _ = w.join();
    }
}

/// A frame number and its mesh file's modification time (none without a mesh).
type WorldKey = (u64, Option<std::time::SystemTime>);

/// One answer: status, content type and body.
struct Reply {
    status: u16,
    content_type: &'static str,
    body: Vec<u8>,
}

impl Reply {
    fn ok(content_type: &'static str, body: impl Into<Vec<u8>>) -> Reply {
        Reply {
            status: 200,
            content_type,
            body: body.into(),
        }
    }

    fn json(value: &Value) -> Reply {
        Reply::ok("application/json", value.to_string())
    }

    fn error(status: u16, message: impl std::fmt::Display) -> Reply {
        Reply {
            status,
            content_type: "application/json",
            body: json!({ "error": message.to_string() })
                .to_string()
                .into_bytes(),
        }
    }

    fn not_found() -> Reply {
        Reply::error(404, "not found")
    }
}

/// The run directory being shown, the scene it was made from and cached derived data.
pub struct Viewer {
    run: RunDir,
    /// The run directory resolved (links followed), for the containment check.
    root: PathBuf,
    scene: Scene,
    max_particles: usize,
    boundary: Mutex<Option<Arc<Vec<u8>>>>,
    /// The ray tracer's world of the last frame whose pixel was traced (clicks come in runs),
    /// with its mesh file's modification time (a re-meshed frame is rebuilt).
    world: Mutex<Option<(WorldKey, Arc<World>)>>,
    /// The solver of `--live`, with the `Host` values that name this server and the token the
    /// page sends with every change.
    live: Option<Live>,
    hosts: Vec<String>,
    token: String,
}

impl Viewer {
    /// Opens `dir`, which must be a run directory (it holds `scene.toml`).
    pub fn open(dir: &Path, max_particles: usize) -> anyhow::Result<Viewer> {
        let run = RunDir::new(dir);
        let scene = run.load_scene()?;
        let root = dir
            .canonicalize()
            .with_context(|| format!("cannot resolve {}", dir.display()))?;
        Ok(Viewer {
            run,
            root,
            scene,
            max_particles: max_particles.max(1),
            boundary: Mutex::new(None),
            world: Mutex::new(None),
            live: None,
            hosts: Vec::new(),
            token: String::new(),
        })
    }

    fn answer(&self, mut request: Request) {
        let url = request.url().to_string();
        let post = *request.method() == Method::Post;
        let reply = if let Some(refusal) = self.refusal(&request, post) {
            refusal
        } else if post && self.live.is_some() {
            let mut body = String::new();
            match request.as_reader().take(1 << 16).read_to_string(&mut body) {
                Ok(_) => std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                    self.control(&url, &body)
                }))
                .unwrap_or_else(|_| Reply::error(500, format!("internal error answering {url}"))),
                Err(e) => Reply::error(400, format!("cannot read the request: {e}")),
            }
        } else if *request.method() != Method::Get && *request.method() != Method::Head {
            Reply::error(405, "the viewer is read-only: GET only")
        } else {
            // Drain any body so the connection stays usable.
            let _ = std::io::copy(&mut request.as_reader().take(1 << 16), &mut std::io::sink());
            std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| self.route(&url)))
                .unwrap_or_else(|_| Reply::error(500, format!("internal error answering {url}")))
        };
        let header = Header::from_bytes(&b"Content-Type"[..], reply.content_type.as_bytes());
        let mut response = Response::from_data(reply.body).with_status_code(reply.status);
        if let Ok(h) = header {
            response = response.with_header(h);
        }
        if let Ok(h) = Header::from_bytes(&b"Cache-Control"[..], &b"no-store"[..]) {
            response = response.with_header(h);
        }
        let _ = request.respond(response);
    }

    /// Status and body of the reply to a GET of `url` (path and query): what the server sends,
    /// in-process (for tests).
    pub fn get(&self, url: &str) -> (u16, Vec<u8>) {
        let r = self.route(url);
        (r.status, r.body)
    }

    fn route(&self, url: &str) -> Reply {
        let (path, query) = url.split_once('?').unwrap_or((url, ""));
        let param = |name: &str| -> Option<&str> {
            query
                .split('&')
                .filter_map(|kv| kv.split_once('='))
                .find(|(k, _)| *k == name)
                .map(|(_, v)| v)
        };
        let parts: Vec<&str> = path.trim_start_matches('/').split('/').collect();
        match parts.as_slice() {
            [""] | ["index.html"] => Reply::ok("text/html; charset=utf-8", self.index_html()),
            ["api", "live", "status"] => match &self.live {
                Some(l) => Reply::json(&l.status()),
                None => Reply::error(404, "not a live run (view --live)"),
            },
            ["api", "live", "particles"] => match &self.live {
                Some(l) => Reply::ok("application/octet-stream", l.particles().as_slice()),
                None => Reply::error(404, "not a live run (view --live)"),
            },
            ["app.js"] => Reply::ok("text/javascript; charset=utf-8", APP_JS),
            ["app.css"] => Reply::ok("text/css; charset=utf-8", APP_CSS),
            ["api", "scene"] => Reply::json(&self.scene_summary()),
            ["api", "frames"] => Reply::json(&self.frame_list()),
            ["api", "stats"] => match std::fs::read(self.run.stats_path()) {
                Ok(b) => Reply::ok("text/csv; charset=utf-8", b),
                Err(_) => Reply::error(404, "no stats.csv yet"),
            },
            ["api", "boundary"] => self.boundary(),
            ["api", "frame", n, what] => {
                let Some(n) = frame_number(n) else {
                    return Reply::not_found();
                };
                match *what {
                    "particles" => {
                        let max = param("max")
                            .and_then(|m| m.parse().ok())
                            .unwrap_or(self.max_particles)
                            .clamp(1, self.max_particles);
                        self.particles(n, max)
                    }
                    "mesh" => self.mesh(n),
                    "poses" => Reply::json(&self.poses(n)),
                    "image" => match std::fs::read(self.run.image_path(n, "png")) {
                        Ok(b) => Reply::ok("image/png", b),
                        Err(_) => Reply::error(404, format!("frame {n} has no rendered image")),
                    },
                    "trace" => {
                        let num = |k: &str| param(k).and_then(|v| v.parse::<u32>().ok());
                        match (num("x"), num("y")) {
                            (Some(x), Some(y)) => self.trace(n, x, y),
                            _ => Reply::error(400, "trace needs ?x=X&y=Y (pixel coordinates)"),
                        }
                    }
                    _ => Reply::not_found(),
                }
            }
            ["run", ..] => match self.resolve(&path["/run/".len().min(path.len())..]) {
                Some(p) => match std::fs::read(&p) {
                    Ok(b) => Reply::ok(content_type(&p), b),
                    Err(_) => Reply::not_found(),
                },
                None => Reply::not_found(),
            },
            _ => Reply::not_found(),
        }
    }

    /// The page, with the run's token in live mode.
    fn index_html(&self) -> String {
        const EMPTY: &str = "<meta name=\"liquidsim-token\" content=\"\">";
        if self.live.is_none() {
            return INDEX_HTML.to_string();
        }
        INDEX_HTML.replace(
            EMPTY,
            &format!("<meta name=\"liquidsim-token\" content=\"{}\">", self.token),
        )
    }

    /// The 403 answer of a live server to a request that does not name it in `Host`, or that
    /// changes something (`mutating`) without this page's `Origin` and token.
    fn refusal(&self, request: &Request, mutating: bool) -> Option<Reply> {
        self.live.as_ref()?;
        let header = |name: &'static str| {
            request
                .headers()
                .iter()
                .find(|h| h.field.equiv(name))
                .map(|h| h.value.as_str().to_string())
        };
        let host = header("Host").unwrap_or_default();
        if !self.hosts.contains(&host) {
            return Some(Reply::error(
                403,
                format!("refused: Host {host:?} does not name this server"),
            ));
        }
        if !mutating {
            return None;
        }
        if header("Origin").as_deref() != Some(format!("http://{host}").as_str()) {
            return Some(Reply::error(
                403,
                "refused: a change must come from the viewer's own page (Origin)",
            ));
        }
        if header("X-LiquidSim-Token").as_deref() != Some(self.token.as_str()) {
            return Some(Reply::error(
                403,
                "refused: a change must carry the run's token (reload the page)",
            ));
        }
        None
    }

    /// Answers a `POST` of the live page (already checked by [`Self::refusal`]).
    fn control(&self, url: &str, body: &str) -> Reply {
        let Some(live) = &self.live else {
            return Reply::not_found();
        };
        let v: Value = if body.trim().is_empty() {
            json!({})
        } else {
            match serde_json::from_str(body) {
                Ok(v) => v,
                Err(e) => return Reply::error(400, format!("the body is not JSON: {e}")),
            }
        };
        let path = url.split_once('?').map_or(url, |(p, _)| p);
        let done = |r: anyhow::Result<()>| match r {
            Ok(()) => Reply::json(&live.status()),
            Err(e) => Reply::error(422, format!("{e:#}")),
        };
        match path {
            "/api/live/pause" | "/api/live/resume" => {
                live.set_paused(path.ends_with("pause"));
                done(Ok(()))
            }
            "/api/live/step" => {
                live.step(v["steps"].as_u64().unwrap_or(1).clamp(1, 1000));
                done(Ok(()))
            }
            "/api/live/set" => match (v["key"].as_str(), v["value"].as_str()) {
                (Some(k), Some(val)) => done(live.set(k, val)),
                _ => Reply::error(400, "set needs {\"key\": KEY.PATH, \"value\": TOML}"),
            },
            "/api/live/restart" => match v["frame"].as_u64() {
                Some(f) => done(live.restart(f)),
                None => Reply::error(400, "restart needs {\"frame\": N}"),
            },
            "/api/live/insert" => {
                let c = |i: usize| v["center"][i].as_f64().map(|x| x as f32);
                match (c(0), c(1), c(2), v["radius"].as_f64()) {
                    (Some(x), Some(y), Some(z), Some(r)) => done(live.insert_ball(
                        v["fluid"].as_u64().unwrap_or(0) as usize,
                        [x, y, z],
                        r as f32,
                    )),
                    _ => Reply::error(400, "insert needs {\"center\": [x, y, z], \"radius\": r}"),
                }
            }
            "/api/live/save" => match live.save() {
                Ok(keys) => Reply::json(&json!({ "saved": keys })),
                Err(e) => Reply::error(422, format!("{e:#}")),
            },
            _ => Reply::not_found(),
        }
    }

    /// The file of the run directory that the URL path `rel` (percent-encoded) names, or `None`
    /// when it is not a plain relative path to a file inside the directory.
    fn resolve(&self, rel: &str) -> Option<PathBuf> {
        let decoded = percent_decode(rel)?;
        if decoded.is_empty() || decoded.contains('\\') || decoded.contains('\0') {
            return None;
        }
        let mut path = self.root.clone();
        for part in decoded.split('/') {
            if part.is_empty() || part == "." || part == ".." {
                return None;
            }
            let mut comps = Path::new(part).components();
            match (comps.next(), comps.next()) {
                (Some(Component::Normal(c)), None) => path.push(c),
                _ => return None,
            }
        }
        let real = path.canonicalize().ok()?;
        (real.starts_with(&self.root) && real.is_file()).then_some(real)
    }

    /// Every solid's pose at frame `n`'s time (the shapes in `/api/scene` are the rest poses):
    /// rotation quaternion `[x, y, z, w]` and translation in metres.
    fn poses(&self, n: u64) -> Value {
        let t = self.scene.simulation.frame_time(n);
        let poses: Vec<Value> = self
            .scene
            .solids
            .iter()
            .map(|solid| {
                let pose = solid.pose_at(t);
                json!({
                    "rotation": pose.rotation.to_array().map(f64::from),
                    "translation": pose.translation.to_array().map(f64::from),
                })
            })
            .collect();
        json!({ "frame": n, "time": t, "poses": poses })
    }

    fn scene_summary(&self) -> Value {
        let s = &self.scene;
        let cam = &s.camera;
        let fov_y = match cam.view_plane {
            Some([_, h]) => (2.0 * (h / 2.0).atan()).to_degrees(),
            None => cam.fov_y,
        };
        let solids: Vec<Value> = s
            .solids
            .iter()
            .map(|solid| {
                let colour = solid
                    .material
                    .as_ref()
                    .and_then(|m| s.materials.iter().find(|mat| &mat.name == m))
                    .map(|m| m.diffuse)
                    .unwrap_or(Vec3::splat(0.6));
                json!({
                    "shape": shape_json(&solid.shape),
                    "visible": solid.visible,
                    "colour": v3(colour),
                    "moving": solid.has_motion(),
                })
            })
            .collect();
        let fluids: Vec<Value> = s
            .fluids
            .iter()
            .enumerate()
            .map(|(i, fl)| {
                json!({ "name": fl.name, "spacing": f(fl.spacing), "colour": v3(display_colour(fl, i)) })
            })
            .collect();
        json!({
            "name": s.name,
            "description": s.description,
            "fps": s.simulation.fps,
            "duration": s.simulation.duration,
            "domain": { "min": v3(s.simulation.domain.min), "max": v3(s.simulation.domain.max) },
            "solids": solids,
            "fluids": fluids,
            "camera": {
                "position": v3(cam.position),
                "target": v3(cam.target),
                "up": v3(cam.up),
                "fov_y": f(fov_y),
            },
            "resolution": s.render.resolution,
            "boundary_particles": s.simulation.boundary_particles,
            "max_particles": self.max_particles,
        })
    }

    fn frame_list(&self) -> Value {
        let stats_rows = std::fs::read_to_string(self.run.stats_path())
            .map(|t| t.lines().count().saturating_sub(1))
            .unwrap_or(0);
        json!({
            "frames": self.run.complete_frames(),
            "meshes": self.run.meshed_frames(),
            "images": numbered_files(&self.run.images_dir(), ".png"),
            "stats_rows": stats_rows,
        })
    }

    fn particles(&self, n: u64, max: usize) -> Reply {
        let path = self.run.frame_path(n, "lsf");
        if !path.exists() {
            return Reply::error(404, format!("frame {n} does not exist (yet)"));
        }
        let frame = match liquidsim_scene::io::read_particles(&path) {
            Ok(f) => f,
            Err(e) => return Reply::error(422, format!("cannot read frame {n}: {e}")),
        };
        Reply::ok("application/octet-stream", encode_particles(&frame, max))
    }

    fn mesh(&self, n: u64) -> Reply {
        let path = self.run.mesh_path(n);
        if !path.exists() {
            return Reply::error(404, format!("frame {n} has no mesh"));
        }
        let mesh = match liquidsim_scene::io::read_mesh(&path) {
            Ok(m) => m,
            Err(e) => return Reply::error(422, format!("cannot read the mesh of frame {n}: {e}")),
        };
        let mut out = Vec::with_capacity(
            12 + mesh.positions.len() * 24 + mesh.triangles.len() * 12 + mesh.droplets.len() * 20,
        );
        out.extend_from_slice(&(mesh.positions.len() as u32).to_le_bytes());
        out.extend_from_slice(&(mesh.triangles.len() as u32).to_le_bytes());
        for p in &mesh.positions {
            push_v3(&mut out, *p);
        }
        for p in &mesh.normals {
            push_v3(&mut out, *p);
        }
        for t in &mesh.triangles {
            for i in t {
                out.extend_from_slice(&i.to_le_bytes());
            }
        }
        out.extend_from_slice(&(mesh.droplets.len() as u32).to_le_bytes());
        for d in &mesh.droplets {
            push_v3(&mut out, d.center);
            out.extend_from_slice(&d.radius.to_le_bytes());
        }
        for d in &mesh.droplets {
            out.extend_from_slice(&(d.fluid as u32).to_le_bytes());
        }
        Reply::ok("application/octet-stream", out)
    }

    fn boundary(&self) -> Reply {
        let mut cache = match self.boundary.lock() {
            Ok(c) => c,
            Err(p) => p.into_inner(),
        };
        if let Some(b) = cache.as_ref() {
            return Reply::ok("application/octet-stream", b.as_slice());
        }
        let solver = match liquidsim_sph::Solver::new(&self.scene) {
            Ok(s) => s,
            Err(e) => return Reply::error(422, format!("cannot build the boundary: {e}")),
        };
        let pos = solver.boundary_positions();
        let mut out = Vec::with_capacity(4 + pos.len() * 12);
        out.extend_from_slice(&(pos.len() as u32).to_le_bytes());
        for p in pos {
            push_v3(&mut out, p);
        }
        let out = Arc::new(out);
        *cache = Some(Arc::clone(&out));
        Reply::ok("application/octet-stream", out.as_slice())
    }

    /// The world of frame `n`: the scene with the frame's mesh, if it has one.
    fn world(&self, n: u64) -> Result<Arc<World>, Reply> {
        let mut cache = match self.world.lock() {
            Ok(c) => c,
            Err(p) => p.into_inner(),
        };
        let path = self.run.mesh_path(n);
        let key = (n, std::fs::metadata(&path).and_then(|m| m.modified()).ok());
        if let Some((_, w)) = cache.as_ref().filter(|(k, _)| *k == key) {
            return Ok(Arc::clone(w));
        }
        let meshes = if key.1.is_some() {
            let mesh = liquidsim_scene::io::read_mesh(&path).map_err(|e| {
                Reply::error(422, format!("cannot read the mesh of frame {n}: {e}"))
            })?;
            vec![mesh]
        } else {
            Vec::new()
        };
        let t = self.scene.simulation.frame_time(n);
        let world = World::at_time(&self.scene, &meshes, t)
            .map_err(|e| Reply::error(422, format!("cannot build the scene: {e}")))?;
        let world = Arc::new(world);
        *cache = Some((key, Arc::clone(&world)));
        Ok(world)
    }

    fn trace(&self, n: u64, x: u32, y: u32) -> Reply {
        let world = match self.world(n) {
            Ok(w) => w,
            Err(reply) => return reply,
        };
        let mut job = RenderJob::from_world(&world);
        // The image may have been rendered at another size (`render --resolution`).
        if let Some((w, h)) = png_size(&self.run.image_path(n, "png")) {
            job.width = w;
            job.height = h;
        }
        let (colour, rays) = match trace_pixel(&world, &job, x, y) {
            Ok(t) => t,
            Err(e) => return Reply::error(400, format!("pixel ({x}, {y}): {e}")),
        };
        let rays: Vec<Value> = rays
            .iter()
            .map(|r| {
                json!({
                    "parent": r.parent,
                    "kind": match r.kind {
                        RayKind::Primary => "primary",
                        RayKind::Reflected => "reflected",
                        RayKind::Refracted => "refracted",
                        RayKind::Shadow => "shadow",
                    },
                    "depth": r.depth,
                    "origin": v3(r.origin),
                    "dir": v3(r.dir),
                    "energy": v3(r.energy),
                    "colour": r.color.map(v3),
                    "hit": r.hit.as_ref().map(|h| json!({
                        "t": f(h.t),
                        "point": v3(h.point),
                        "object": h.object,
                        "front": h.front,
                        "normal": v3(h.shading_normal),
                    })),
                })
            })
            .collect();
        Reply::json(&json!({
            "frame": n,
            "pixel": [x, y],
            "size": [job.width, job.height],
            "spp": job.supersamples,
            "colour": colour.map(v3),
            "rays": rays,
        }))
    }
}

/// The particle frame as the page reads it (module docs), every k-th particle above `max`.
pub(crate) fn encode_particles(frame: &liquidsim_scene::ParticleFrame, max: usize) -> Vec<u8> {
    let total = frame.len();
    let stride = total.div_ceil(max).max(1);
    let picked: Vec<usize> = (0..total).step_by(stride).collect();
    let n = picked.len();
    let mut out = Vec::with_capacity(16 + n * 18);
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(n as u32).to_le_bytes());
    out.extend_from_slice(&frame.time.to_le_bytes());
    for &i in &picked {
        push_v3(&mut out, frame.positions[i]);
    }
    for &i in &picked {
        out.extend_from_slice(&frame.velocities[i].length().to_le_bytes());
    }
    for &i in &picked {
        out.extend_from_slice(&frame.fluid_ids[i].to_le_bytes());
    }
    out
}

/// A colour for fluid `i` on screen: white light after 5 cm of the liquid (its Beer–Lambert
/// absorption and tint), or a palette colour for a nearly clear liquid such as water.
pub fn display_colour(f: &Fluid, i: usize) -> Vec3 {
    let absorbed = (-(f.molar_absorptivity * f.concentration) * 0.05).exp() * f.tint;
    if absorbed.min_element() > 0.8 {
        const PALETTE: [[f32; 3]; 4] = [
            [0.25, 0.55, 0.95],
            [0.95, 0.55, 0.2],
            [0.45, 0.8, 0.35],
            [0.8, 0.35, 0.75],
        ];
        Vec3::from(PALETTE[i % PALETTE.len()])
    } else {
        // Stretch so the brightest channel is 1: the hue matters on screen, not the depth.
        absorbed / absorbed.max_element().max(1e-3)
    }
}

fn shape_json(shape: &Shape) -> Value {
    match *shape {
        Shape::HalfSpace { point, normal } => {
            json!({ "kind": "half_space", "point": v3(point), "normal": v3(normal.normalize_or_zero()) })
        }
        Shape::Box { min, max } => json!({ "kind": "box", "min": v3(min), "max": v3(max) }),
        Shape::Sphere { center, radius } => {
            json!({ "kind": "sphere", "center": v3(center), "radius": f(radius) })
        }
        Shape::Capsule { a, b, radius } => {
            json!({ "kind": "capsule", "a": v3(a), "b": v3(b), "radius": f(radius) })
        }
        Shape::Plate {
            center,
            u,
            v,
            thickness,
        } => json!({
            "kind": "plate", "center": v3(center), "u": v3(u), "v": v3(v), "thickness": f(thickness)
        }),
        // The triangles themselves, flattened: x y z per vertex, three indices per triangle.
        Shape::Mesh(ref m) => {
            let (positions, triangles): (Vec<f64>, Vec<u32>) = match m.geometry.as_deref() {
                Some(g) => (
                    g.positions().iter().flat_map(|p| v3(*p)).collect(),
                    g.triangles().iter().flatten().copied().collect(),
                ),
                None => (Vec::new(), Vec::new()),
            };
            json!({
                "kind": "mesh", "path": m.path.display().to_string(), "smooth": m.smooth,
                "positions": positions, "triangles": triangles
            })
        }
    }
}

/// An `f32` as the `f64` of its shortest decimal form, so JSON shows `0.35`, not
/// `0.3499999940395355`.
fn f(x: f32) -> f64 {
    x.to_string().parse().unwrap_or(f64::from(x))
}

pub(crate) fn v3(v: Vec3) -> [f64; 3] {
    v.to_array().map(f)
}

fn push_v3(out: &mut Vec<u8>, v: Vec3) {
    for c in v.to_array() {
        out.extend_from_slice(&c.to_le_bytes());
    }
}

/// A frame number of a URL: one to twenty digits.
fn frame_number(s: &str) -> Option<u64> {
    (!s.is_empty() && s.len() <= 20 && s.bytes().all(|b| b.is_ascii_digit()))
        .then(|| s.parse().ok())
        .flatten()
}

/// Decodes `%XX` escapes; `None` for a malformed escape or bytes that are not UTF-8.
fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// Width and height from a PNG's header, if `path` is a PNG.
fn png_size(path: &Path) -> Option<(u32, u32)> {
    let mut head = [0u8; 24];
    std::fs::File::open(path).ok()?.read_exact(&mut head).ok()?;
    if &head[..8] != b"\x89PNG\r\n\x1a\n" || &head[12..16] != b"IHDR" {
        return None;
    }
    let w = u32::from_be_bytes(head[16..20].try_into().ok()?);
    let h = u32::from_be_bytes(head[20..24].try_into().ok()?);
    Some((w, h))
}

fn content_type(path: &Path) -> &'static str {
    match path.extension().and_then(|e| e.to_str()) {
        Some("png") => "image/png",
        Some("csv") => "text/csv; charset=utf-8",
        Some("toml") | Some("txt") => "text/plain; charset=utf-8",
        _ => "application/octet-stream",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percent_escapes_decode() {
        assert_eq!(percent_decode("a%2Fb").as_deref(), Some("a/b"));
        assert_eq!(percent_decode("%2e%2E").as_deref(), Some(".."));
        assert_eq!(percent_decode("%zz"), None);
        assert_eq!(percent_decode("%2"), None);
    }

    #[test]
    fn frame_numbers_are_digits_only() {
        assert_eq!(frame_number("000042"), Some(42));
        assert_eq!(frame_number(""), None);
        assert_eq!(frame_number("..%2f"), None);
        assert_eq!(frame_number("-1"), None);
    }

    #[test]
    fn decimation_keeps_every_kth_particle_and_tells_the_total() {
        let n = 10;
        let frame = liquidsim_scene::ParticleFrame {
            frame: 3,
            time: 0.5,
            positions: (0..n).map(|i| Vec3::splat(i as f32)).collect(),
            velocities: (0..n).map(|i| Vec3::new(i as f32, 0.0, 0.0)).collect(),
            fluid_ids: (0..n).map(|i| (i % 2) as u16).collect(),
        };
        let b = encode_particles(&frame, 4);
        let total = u32::from_le_bytes(b[0..4].try_into().unwrap_or_default());
        let sent = u32::from_le_bytes(b[4..8].try_into().unwrap_or_default()) as usize;
        assert_eq!(total, 10);
        // Stride ⌈10/4⌉ = 3: particles 0, 3, 6, 9.
        assert_eq!(sent, 4);
        assert_eq!(b.len(), 16 + sent * 18);
        let x1 = f32::from_le_bytes(b[16 + 12..16 + 16].try_into().unwrap_or_default());
        assert_eq!(x1, 3.0);
        let speed3 = f32::from_le_bytes(
            b[16 + 12 * sent + 12..16 + 12 * sent + 16]
                .try_into()
                .unwrap_or_default(),
        );
        assert_eq!(speed3, 9.0);
        let id1 = u16::from_le_bytes(
            b[16 + 16 * sent + 2..16 + 16 * sent + 4]
                .try_into()
                .unwrap_or_default(),
        );
        assert_eq!(id1, 1);
    }
}
