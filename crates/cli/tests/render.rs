//! `liquidsim render`: a scene file without fluid straight to an image, a run directory's meshed
//! frame to `images/`, resume from checkpointed tiles, the ray-debug mode and bad options.

use std::path::Path;

use glam::Vec3;
use liquidsim::main_with_args;
use liquidsim_raytrace::mesh_gen::uv_sphere;
use liquidsim_scene::FaceSides;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

fn liquidsim(args: &[&str]) -> u8 {
    let mut all = vec!["liquidsim", "--quiet"];
    all.extend_from_slice(args);
    main_with_args(all)
}

#[test]
fn renders_a_scene_without_fluid_to_png_and_exr() {
    let dir = tempfile::tempdir().unwrap();
    let scene = root().join("scenes/glass_sphere.toml");
    let out = dir.path().join("sphere.png");
    let code = liquidsim(&[
        "render",
        "--scene",
        scene.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--resolution",
        "48x32",
        "--spp",
        "4",
        "--exr",
    ]);
    assert_eq!(code, 0);
    assert!(out.exists() && out.with_extension("exr").exists());
    // The ray-debug mode prints and writes nothing.
    let code = liquidsim(&[
        "render",
        "--scene",
        scene.to_str().unwrap(),
        "-o",
        dir.path().join("none.png").to_str().unwrap(),
        "--resolution",
        "48x32",
        "--spp",
        "1",
        "--trace-pixel",
        "24,16",
    ]);
    assert_eq!(code, 0);
    assert!(!dir.path().join("none.png").exists());
    // It needs no image name; a render does.
    let trace = [
        "--spp",
        "1",
        "--trace-pixel",
        "24,16",
        "--resolution",
        "48x32",
    ];
    let s = scene.to_str().unwrap();
    assert_eq!(
        liquidsim(&[&["render", "--scene", s][..], &trace].concat()),
        0
    );
    assert_eq!(liquidsim(&["render", "--scene", s, "--spp", "1"]), 2);
}

#[test]
fn bad_options_are_invalid_input() {
    let scene = root().join("scenes/glass_sphere.toml");
    let s = scene.to_str().unwrap();
    for bad in [
        ["--resolution", "0x10"],
        ["--resolution", "64"],
        ["--crop", "10,10,5,5"],
        ["--spp", "0"],
        ["--trace-pixel", "9999,1"],
    ] {
        let code = liquidsim(&[
            "render",
            "--scene",
            s,
            "-o",
            "/nonexistent/x.png",
            bad[0],
            bad[1],
        ]);
        assert_eq!(code, 2, "{bad:?}");
    }
    assert_eq!(liquidsim(&["render", "/nonexistent/run"]), 2);
}

#[test]
fn renders_a_meshed_frame_of_a_run_directory_and_skips_it_next_time() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    std::fs::create_dir_all(run.join("meshes")).unwrap();
    let text = std::fs::read_to_string(root().join("scenes/glass_sphere.toml")).unwrap();
    // Replace the glass ball with a liquid one: a tessellated sphere of the scene's fluid.
    let text = text.replace(
        "shape = { kind = \"sphere\", center = [0.0, 0.6, 0.0], radius = 0.5 }\nmaterial = \"glass\"",
        "shape = { kind = \"sphere\", center = [0.0, 0.6, 0.0], radius = 0.5 }\nmaterial = \"glass\"\nvisible = false",
    );
    std::fs::write(run.join("scene.toml"), text).unwrap();
    let mesh = uv_sphere(
        Vec3::new(0.0, 0.6, 0.0),
        0.5,
        32,
        64,
        FaceSides::fluid_air(0),
    );
    liquidsim_scene::io::write_mesh(&run.join("meshes/000000.ply"), &mesh).unwrap();
    let r = run.to_str().unwrap();
    let args = [
        "render",
        r,
        "--frame",
        "0",
        "--resolution",
        "40x30",
        "--spp",
        "4",
        "--exr",
    ];
    assert_eq!(liquidsim(&args), 0);
    let png = run.join("images/000000.png");
    assert!(png.exists() && run.join("images/000000.exr").exists());
    assert!(
        !run.join("tiles/000000").exists(),
        "finished tiles are removed"
    );
    let first = std::fs::read(&png).unwrap();
    // A second run skips the finished frame; --force renders it again, identically.
    assert_eq!(liquidsim(&args), 0);
    let mut forced = args.to_vec();
    forced.push("--force");
    assert_eq!(liquidsim(&forced), 0);
    assert_eq!(std::fs::read(&png).unwrap(), first);
    // A frame without a mesh is invalid input.
    assert_eq!(liquidsim(&["render", r, "--frame", "7"]), 2);
    // So is a bad option, even when the frame it names is already rendered and would be
    // skipped; the image stays as it was.
    for bad in [
        ["--spp", "0", "--resolution", "40x30"],
        ["--resolution", "0x30", "--spp", "4"],
        ["--crop", "0,0,41,30", "--resolution", "40x30"],
    ] {
        let mut a = vec!["render", r, "--frame", "0"];
        a.extend_from_slice(&bad);
        assert_eq!(liquidsim(&a), 2, "{bad:?}");
    }
    assert_eq!(std::fs::read(&png).unwrap(), first);
}

/// `liquidsim simulate SCENE` then `liquidsim render --frame 12`, typed as a user types them in
/// one folder: render finds the only run directory under `out/` and meshes the frame it needs,
/// byte for byte as `liquidsim mesh` does; inside the run directory no name is needed at all.
#[test]
fn render_after_simulate_needs_neither_a_directory_nor_a_mesh_step() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(root().join("scenes/dam_break.toml")).unwrap();
    // The bundled dam break, coarser and shorter so the test stays quick: 2 cm particles,
    // 13 frames (0.42 s), a small image.
    let text = text
        .replace("spacing = 0.01", "spacing = 0.02")
        .replace("duration = 2.0", "duration = 0.42")
        .replace("resolution = [480, 270]", "resolution = [48, 27]")
        .replace("supersamples = 16", "supersamples = 1");
    std::fs::create_dir_all(dir.path().join("scenes")).unwrap();
    std::fs::write(dir.path().join("scenes/dam_break.toml"), text).unwrap();
    let bin = |args: &[&str], cwd: &Path| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_liquidsim"))
            .args(args)
            .current_dir(cwd)
            .output()
            .unwrap();
        (
            out.status.code(),
            String::from_utf8_lossy(&out.stderr).into_owned(),
        )
    };
    let here = dir.path();
    // Before any run there is nothing to default to: exit 2, saying so.
    let (code, err) = bin(&["render", "--frame", "12"], here);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("out/ holds none"), "{err}");
    let (code, err) = bin(&["--quiet", "simulate", "scenes/dam_break.toml"], here);
    assert_eq!(code, Some(0), "{err}");
    let run = here.join("out/dam_break");
    assert!(!run.join("meshes/000012.ply").exists());
    let (code, err) = bin(&["--quiet", "render", "--frame", "12"], here);
    assert_eq!(code, Some(0), "{err}");
    assert!(run.join("images/000012.png").exists());
    let auto = std::fs::read(run.join("meshes/000012.ply")).unwrap();
    assert!(
        !run.join("meshes/000011.ply").exists(),
        "only the frame asked for is meshed"
    );
    // The same bytes as `liquidsim mesh`, here run from inside the run directory.
    let (code, err) = bin(&["--quiet", "mesh", "--frame", "12", "--force"], &run);
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(std::fs::read(run.join("meshes/000012.ply")).unwrap(), auto);
    // Two run directories: render names both and asks for one.
    std::fs::create_dir_all(here.join("out/other")).unwrap();
    std::fs::copy(run.join("scene.toml"), here.join("out/other/scene.toml")).unwrap();
    let (code, err) = bin(&["render", "--frame", "12"], here);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("out/dam_break, out/other"), "{err}");
    // A corrupt frame inside the run directory is invalid input naming the file and offset.
    let frame = run.join("frames/000011.lsf");
    let mut bytes = std::fs::read(&frame).unwrap();
    let mid = bytes.len() / 2;
    bytes[mid] ^= 0xff;
    std::fs::write(&frame, bytes).unwrap();
    let (code, err) = bin(&["render", "--frame", "11"], &run);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("000011.lsf") && err.contains("at byte"),
        "{err}"
    );
}
