//! `liquidsim view`'s server: the API over a real run directory (frames, meshes, images, stats,
//! boundary particles, ray trees), the refusal of every path outside the directory, corrupt frames
//! answered with an error, and the binary serving the page over HTTP. The page itself is tested
//! in Chromium by `crates/cli/web/test/browser.test.mjs` (run by `.ci/run`).

use std::io::{BufRead, BufReader, Read};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::OnceLock;

mod common;

use liquidsim::main_with_args;
use liquidsim::view::Viewer;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// A small run shared by the tests: the green blob cut to frames 0..2, meshed and rendered at
/// 40 × 30 pixels.
fn run_dir() -> &'static Path {
    static DIR: OnceLock<(tempfile::TempDir, PathBuf)> = OnceLock::new();
    &DIR.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let text = std::fs::read_to_string(root().join("scenes/green_blob.toml")).unwrap();
        let text = text.replace("duration = 1.5", "duration = 0.08");
        assert!(text.contains("duration = 0.08"));
        let scene = dir.path().join("blob.toml");
        std::fs::write(&scene, text).unwrap();
        let run = dir.path().join("run");
        let code = main_with_args([
            "liquidsim",
            "--quiet",
            "run",
            scene.to_str().unwrap(),
            "-o",
            run.to_str().unwrap(),
            "--resolution",
            "40x30",
            "--spp",
            "1",
        ]);
        assert_eq!(code, 0);
        (dir, run)
    })
    .1
}

fn viewer() -> Viewer {
    Viewer::open(run_dir(), 1_000_000).unwrap()
}

fn json(body: &[u8]) -> serde_json::Value {
    serde_json::from_slice(body).unwrap()
}

fn u32_at(b: &[u8], at: usize) -> u32 {
    u32::from_le_bytes(b[at..at + 4].try_into().unwrap())
}

fn f32_at(b: &[u8], at: usize) -> f32 {
    f32::from_le_bytes(b[at..at + 4].try_into().unwrap())
}

#[test]
fn scene_and_frame_list_describe_the_run() {
    let v = viewer();
    let (status, body) = v.get("/api/scene");
    assert_eq!(status, 200);
    let s = json(&body);
    assert_eq!(s["name"], "green_blob");
    assert_eq!(s["fluids"][0]["name"], "slime");
    // The slime absorbs red and blue: it shows green.
    let c: Vec<f64> = s["fluids"][0]["colour"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!(c[1] > c[0] && c[1] > c[2], "{c:?}");
    assert_eq!(s["camera"]["fov_y"], 40.0);
    assert_eq!(s["solids"][0]["shape"]["kind"], "half_space");
    assert_eq!(s["domain"]["max"][1], 0.5);

    let (status, body) = v.get("/api/frames");
    assert_eq!(status, 200);
    let f = json(&body);
    assert_eq!(f["frames"], serde_json::json!([0, 1, 2]));
    assert_eq!(f["meshes"], serde_json::json!([0, 1, 2]));
    assert_eq!(f["images"], serde_json::json!([0, 1, 2]));
    assert_eq!(f["stats_rows"], 3);
}

#[test]
fn particles_travel_as_binary_arrays_decimated_above_the_limit() {
    let frame = liquidsim_scene::io::read_particles(&run_dir().join("frames/000002.lsf")).unwrap();
    let n = frame.len();
    let (status, b) = viewer().get("/api/frame/2/particles");
    assert_eq!(status, 200);
    assert_eq!(u32_at(&b, 0) as usize, n);
    assert_eq!(u32_at(&b, 4) as usize, n);
    assert_eq!(f64::from_le_bytes(b[8..16].try_into().unwrap()), frame.time);
    assert_eq!(b.len(), 16 + 18 * n);
    let last = n - 1;
    assert_eq!(f32_at(&b, 16 + 12 * last + 4), frame.positions[last].y);
    assert_eq!(
        f32_at(&b, 16 + 12 * n + 4 * last),
        frame.velocities[last].length()
    );

    // Above the limit every k-th particle is sent, with the true total.
    let (status, b) = viewer().get("/api/frame/2/particles?max=100");
    assert_eq!(status, 200);
    let stride = n.div_ceil(100);
    let sent = u32_at(&b, 4) as usize;
    assert_eq!(u32_at(&b, 0) as usize, n);
    assert_eq!(sent, n.div_ceil(stride));
    assert!(sent <= 100);
    assert_eq!(f32_at(&b, 16 + 12), frame.positions[stride].x);
    // The server's own limit caps what a page may ask for.
    let small = Viewer::open(run_dir(), 50).unwrap();
    let (_, b) = small.get("/api/frame/2/particles?max=100000");
    assert!(u32_at(&b, 4) <= 50);
}

#[test]
fn meshes_images_stats_boundary_and_ray_trees_are_served() {
    let v = viewer();
    let mesh = liquidsim_scene::io::read_mesh(&run_dir().join("meshes/000001.ply")).unwrap();
    let (status, b) = v.get("/api/frame/1/mesh");
    assert_eq!(status, 200);
    let (nv, nt) = (u32_at(&b, 0) as usize, u32_at(&b, 4) as usize);
    assert_eq!((nv, nt), (mesh.positions.len(), mesh.triangles.len()));
    assert!(nt > 100);
    let nd = mesh.droplets.len();
    assert_eq!(b.len(), 8 + 24 * nv + 12 * nt + 4 + 20 * nd);
    assert_eq!(u32_at(&b, 8 + 24 * nv + 12 * nt) as usize, nd);
    assert_eq!(f32_at(&b, 8 + 12 * nv), mesh.normals[0].x);
    assert_eq!(
        u32_at(&b, 8 + 24 * nv + 12 * (nt - 1) + 8),
        mesh.triangles[nt - 1][2]
    );

    let (status, png) = v.get("/api/frame/1/image");
    assert_eq!(status, 200);
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");

    let (status, csv) = v.get("/api/stats");
    assert_eq!(status, 200);
    assert!(
        String::from_utf8(csv)
            .unwrap()
            .starts_with("frame,time,steps,particles")
    );

    // The boundary particles the solver builds for this scene.
    let scene = liquidsim_scene::load_scene(&run_dir().join("scene.toml")).unwrap();
    let solver = liquidsim_sph::Solver::new(&scene).unwrap();
    let (status, b) = v.get("/api/boundary");
    assert_eq!(status, 200);
    assert_eq!(u32_at(&b, 0) as usize, solver.boundary_count());
    assert_eq!(b.len(), 4 + 12 * solver.boundary_count());
    if solver.boundary_count() > 0 {
        let p = solver.boundary_positions()[0];
        assert_eq!(f32_at(&b, 4), p.x);
    }

    // A pixel's ray tree at the image's own size (40 × 30, not the scene's 320 × 240): primary
    // rays leave the camera; the centre pixel sees the blob, so some ray is refracted.
    let (status, body) = v.get("/api/frame/1/trace?x=20&y=10");
    assert_eq!(status, 200, "{}", String::from_utf8_lossy(&body));
    let t = json(&body);
    assert_eq!(t["size"], serde_json::json!([40, 30]));
    let rays = t["rays"].as_array().unwrap();
    assert_eq!(rays[0]["kind"], "primary");
    assert_eq!(rays[0]["origin"], serde_json::json!([0.0, 0.35, 0.75]));
    assert!(rays[0]["hit"].is_object());
    let kinds: Vec<&str> = rays.iter().filter_map(|r| r["kind"].as_str()).collect();
    assert!(kinds.contains(&"refracted"), "{kinds:?}");
    assert!(
        rays[0]["hit"]["object"]
            .as_str()
            .unwrap()
            .starts_with("mesh"),
        "{}",
        rays[0]["hit"]
    );
    // Outside the image: an error, not a crash.
    let (status, body) = v.get("/api/frame/1/trace?x=400&y=20");
    assert_eq!(status, 400);
    assert!(json(&body)["error"].as_str().unwrap().contains("400"));
    assert_eq!(v.get("/api/frame/1/trace?x=a").0, 400);
}

#[test]
fn nothing_outside_the_run_directory_is_served() {
    let v = viewer();
    let (status, body) = v.get("/run/scene.toml");
    assert_eq!(status, 200);
    assert_eq!(body, std::fs::read(run_dir().join("scene.toml")).unwrap());
    assert_eq!(v.get("/run/frames/000000.lsf").0, 200);
    let link = run_dir().join("outside-link");
    if !link.exists() {
        std::os::unix::fs::symlink("/etc/passwd", &link).unwrap();
    }
    let scene_abs = run_dir().join("scene.toml");
    let abs = format!("/run{}", scene_abs.display());
    for bad in [
        "/../scene.toml",
        "/run/../blob.toml",
        "/run/frames/../../blob.toml",
        "/run/./scene.toml",
        "/run/%2e%2e/blob.toml",
        "/run/%2E%2E%2Fblob.toml",
        "/run/frames/..%2f..%2fblob.toml",
        "/run/frames/%2e%2e%5c%2e%2e%5cblob.toml",
        "/run//etc/passwd",
        "/run/%2Fetc%2Fpasswd",
        "/run/outside-link",
        "/run/frames",
        "/run/",
        "/run/%zz",
        "/etc/passwd",
        "/api/frame/..%2f..%2f/particles",
        "/api/frame/-1/particles",
        abs.as_str(),
    ] {
        let (status, body) = v.get(bad);
        assert_eq!(status, 404, "{bad}");
        assert!(!String::from_utf8_lossy(&body).contains("root:"), "{bad}");
    }
}

#[test]
fn a_meshs_droplets_are_served_after_its_triangles() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy(run_dir().join("scene.toml"), dir.path().join("scene.toml")).unwrap();
    let mut mesh = liquidsim_scene::io::read_mesh(&run_dir().join("meshes/000001.ply")).unwrap();
    mesh.droplets = vec![
        liquidsim_scene::Droplet {
            center: glam::Vec3::new(0.1, 0.2, 0.3),
            radius: 0.01,
            fluid: 0,
        },
        liquidsim_scene::Droplet {
            center: glam::Vec3::new(-0.1, 0.5, 0.0),
            radius: 0.02,
            fluid: 0,
        },
    ];
    liquidsim_scene::io::write_mesh(&dir.path().join("meshes/000003.ply"), &mesh).unwrap();
    let v = Viewer::open(dir.path(), 1000).unwrap();
    let (status, b) = v.get("/api/frame/3/mesh");
    assert_eq!(status, 200);
    let (nv, nt) = (mesh.positions.len(), mesh.triangles.len());
    let at = 8 + 24 * nv + 12 * nt;
    assert_eq!(u32_at(&b, at), 2);
    assert_eq!(b.len(), at + 4 + 2 * 16 + 2 * 4);
    let d: Vec<f32> = (0..8).map(|k| f32_at(&b, at + 4 + 4 * k)).collect();
    assert_eq!(d, vec![0.1, 0.2, 0.3, 0.01, -0.1, 0.5, 0.0, 0.02]);
    assert_eq!(u32_at(&b, at + 36), 0);
    assert_eq!(u32_at(&b, at + 40), 0);
    // The ray tree of a frame with droplets sees them (the world is built from the same mesh).
    assert_eq!(v.get("/api/frame/3/trace?x=20&y=15").0, 200);
}

#[test]
fn corrupt_or_missing_frames_are_errors_not_crashes() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy(run_dir().join("scene.toml"), dir.path().join("scene.toml")).unwrap();
    std::fs::create_dir_all(dir.path().join("frames")).unwrap();
    std::fs::create_dir_all(dir.path().join("meshes")).unwrap();
    let good = std::fs::read(run_dir().join("frames/000001.lsf")).unwrap();
    // A half-written frame (cut short) and a flipped byte (bad checksum).
    std::fs::write(
        dir.path().join("frames/000004.lsf"),
        &good[..good.len() / 2],
    )
    .unwrap();
    let mut flipped = good.clone();
    let mid = flipped.len() / 2;
    flipped[mid] ^= 0x55;
    std::fs::write(dir.path().join("frames/000005.lsf"), flipped).unwrap();
    std::fs::write(
        dir.path().join("meshes/000004.ply"),
        b"ply\nformat nonsense\n",
    )
    .unwrap();
    let v = Viewer::open(dir.path(), 1000).unwrap();
    for (url, want) in [
        ("/api/frame/4/particles", "cannot read frame 4"),
        ("/api/frame/5/particles", "cannot read frame 5"),
        ("/api/frame/4/mesh", "cannot read the mesh of frame 4"),
        (
            "/api/frame/4/trace?x=1&y=1",
            "cannot read the mesh of frame 4",
        ),
    ] {
        let (status, body) = v.get(url);
        assert_eq!(status, 422, "{url}");
        let msg = json(&body)["error"].as_str().unwrap().to_owned();
        assert!(msg.contains(want), "{url}: {msg}");
    }
    let (status, body) = v.get("/api/frame/7/particles");
    assert_eq!(status, 404);
    assert!(json(&body)["error"].as_str().unwrap().contains("frame 7"));
    assert_eq!(v.get("/api/frame/4/image").0, 404);
    assert_eq!(v.get("/api/stats").0, 404);
    // Not a run directory: refused up front.
    let err = Viewer::open(&dir.path().join("frames"), 10).err().unwrap();
    assert!(
        format!("{err:#}").contains("scene.toml is missing"),
        "{err:#}"
    );
}

struct Served(Child);

impl Drop for Served {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Starts the binary's `view` on a free port; returns it and the port it printed.
fn serve(extra: &[&str]) -> (Served, u16, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_liquidsim"))
        .args(["view", run_dir().to_str().unwrap(), "--port", "0"])
        .args(extra)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut line = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut line)
        .unwrap();
    let port = line
        .rsplit_once(':')
        .and_then(|(_, p)| p.split('/').next())
        .and_then(|p| p.parse().ok())
        .unwrap_or_else(|| panic!("no URL in {line:?}"));
    (Served(child), port, line)
}

fn http_get(port: u16, target: &str) -> (u16, String) {
    common::http(
        port,
        &format!("GET {target} HTTP/1.1\r\nHost: 127.0.0.1"),
        "",
    )
}

#[test]
fn the_binary_serves_the_page_on_loopback_and_refuses_traversal() {
    let (server, port, line) = serve(&[]);
    assert!(line.starts_with("viewing "), "{line}");
    assert!(line.contains("http://127.0.0.1:"), "{line}");
    let (status, page) = http_get(port, "/");
    assert_eq!(status, 200);
    assert!(page.contains("<canvas id=\"canvas\">") && page.contains("app.js"));
    let (status, js) = http_get(port, "/app.js");
    assert_eq!(status, 200);
    assert!(js.contains("text/javascript"));
    assert_eq!(http_get(port, "/api/frames").0, 200);
    assert_eq!(http_get(port, "/../../etc/passwd").0, 404);
    assert_eq!(http_get(port, "/run/%2e%2e/%2e%2e/etc/passwd").0, 404);
    let (status, text) = http_get(port, "/api/frame/99/particles");
    assert_eq!(status, 404);
    assert!(text.contains("\"error\""));
    // Ctrl-C stops it cleanly (exit code 0) within a moment.
    let mut server = server;
    let pid = server.0.id().to_string();
    assert!(
        Command::new("kill")
            .args(["-INT", &pid])
            .status()
            .unwrap()
            .success()
    );
    let start = std::time::Instant::now();
    let code = loop {
        if let Some(status) = server.0.try_wait().unwrap() {
            break status.code();
        }
        assert!(start.elapsed().as_secs() < 5, "still running after Ctrl-C");
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    assert_eq!(code, Some(0));
}

#[test]
fn another_address_is_served_only_with_a_warning() {
    let (mut server, port, line) = serve(&["--bind", "0.0.0.0"]);
    assert!(line.contains("http://127.0.0.1:"), "{line}");
    assert_eq!(http_get(port, "/api/scene").0, 200);
    let _ = server.0.kill();
    let mut err = String::new();
    server
        .0
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    assert!(err.contains("warning: listening on 0.0.0.0"), "{err}");
    // A port that is taken: a clear runtime error (exit code 1).
    let (_first, port, _) = serve(&[]);
    let out = Command::new(env!("CARGO_BIN_EXE_liquidsim"))
        .args([
            "view",
            run_dir().to_str().unwrap(),
            "--port",
            &port.to_string(),
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot listen on 127.0.0.1"));
    // Not a run directory: invalid input (exit code 2).
    let out = Command::new(env!("CARGO_BIN_EXE_liquidsim"))
        .args(["view", "/nonexistent-run", "--port", "0"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn moving_solids_are_served_with_their_pose_at_each_frame() {
    let dir = tempfile::tempdir().unwrap();
    let mut text = std::fs::read_to_string(run_dir().join("scene.toml")).unwrap();
    text.push_str(
        "\n[[solids]]\nshape = { kind = \"sphere\", center = [0.0, 0.3, 0.0], radius = 0.05 }\n\
         boundary_particles = false\n\
         motion = [{ t = 0.0 }, { t = 1.0, translate = [0.0, 0.0, 0.5], rotate = { axis = [0, 1, 0], degrees = 90 } }]\n",
    );
    std::fs::write(dir.path().join("scene.toml"), text).unwrap();
    let v = Viewer::open(dir.path(), 1000).unwrap();
    let scene = json(&v.get("/api/scene").1);
    let solids = scene["solids"].as_array().unwrap();
    assert!(solids.last().unwrap()["moving"].as_bool().unwrap());
    assert!(!solids[0]["moving"].as_bool().unwrap());
    let fps = scene["fps"].as_f64().unwrap();
    // Half way through the path: half the translation, 45° about y.
    let n = (fps / 2.0).round() as u64;
    let (status, body) = v.get(&format!("/api/frame/{n}/poses"));
    assert_eq!(status, 200);
    let p = json(&body);
    let t = n as f64 / fps;
    assert_eq!(p["time"].as_f64().unwrap(), t);
    let pose = p["poses"].as_array().unwrap().last().unwrap().clone();
    let tr: Vec<f64> = serde_json::from_value(pose["translation"].clone()).unwrap();
    let q: Vec<f64> = serde_json::from_value(pose["rotation"].clone()).unwrap();
    let half = (90.0 * t).to_radians() / 2.0;
    let want_q = [0.0, half.sin(), 0.0, half.cos()];
    assert!(
        q.iter().zip(want_q).all(|(a, b)| (a - b).abs() < 1e-6),
        "{q:?}"
    );
    // Rotation about the sphere's centre: the centre moves by the translation only.
    let c = [0.0, 0.3, 0.0];
    let (s, co) = ((2.0 * half).sin(), (2.0 * half).cos());
    let moved_centre = [
        co * c[0] + s * c[2] + tr[0],
        c[1] + tr[1],
        -s * c[0] + co * c[2] + tr[2],
    ];
    let want = [0.0, 0.3, 0.5 * t];
    assert!(
        moved_centre
            .iter()
            .zip(want)
            .all(|(a, b)| (a - b).abs() < 1e-6),
        "{moved_centre:?}"
    );
    // Still solids stay at the identity.
    let first = &p["poses"][0];
    assert_eq!(first["translation"], serde_json::json!([0.0, 0.0, 0.0]));
}
