//! The showcase scene (`scenes/showcase.toml`, docs/showcase.md): `check` accepts it with the
//! counts the documentation states and its mesh solid (the glass trefoil knot), and a short
//! version of it (two steps after frame 0) runs through all three stages, rendering one small
//! window of the 1280 × 720 frame: the liquid is meshed, both fluids are in it, and the window
//! shows the lit scene.

mod common;

use common::{liquidsim, root};
use liquidsim_scene::mesh::Medium;

fn scene() -> String {
    root().join("scenes/showcase.toml").display().to_string()
}

#[test]
fn check_accepts_the_showcase_with_its_counts() {
    let out = liquidsim(&["check", &scene()]);
    let text = String::from_utf8_lossy(&out.stdout);
    for line in [
        "1235718 fluid at start",
        "617859 particles at start",
        "60 frames at 20 fps = 3.000 s",
        "1280x720",
        "300000 photons",
        "100000 global photons",
        "mesh       friction 0, material glass, boundary particles on",
        "torus_knot.obj: 14400 triangles",
    ] {
        assert!(text.contains(line), "check does not say {line:?}:\n{text}");
    }
}

#[test]
fn a_short_showcase_renders_a_window_of_one_frame() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("showcase");
    let run_s = run.display().to_string();
    // One frame, two steps (2 ms), after the start.
    liquidsim(&[
        "simulate",
        &scene(),
        "-o",
        &run_s,
        "--set",
        "simulation.fps=500",
        "--set",
        "simulation.frames=1",
    ]);
    let frame = liquidsim_scene::io::read_particles(&run.join("frames/000001.lsf")).unwrap();
    assert_eq!(frame.len(), 1_235_718);
    // A window on the water's front face and the floor before it, at 4 samples a pixel.
    liquidsim(&[
        "render",
        &run_s,
        "--frame",
        "1",
        "--crop",
        "360,330,424,394",
        "--supersamples",
        "4",
    ]);
    let mesh = liquidsim_scene::io::read_mesh(&run.join("meshes/000001.ply")).unwrap();
    assert!(
        mesh.triangle_count() > 100_000,
        "{} triangles",
        mesh.triangle_count()
    );
    for fluid in [0, 1] {
        let faces = mesh
            .sides
            .iter()
            .filter(|s| s.back == Medium::fluid(fluid))
            .count();
        assert!(faces > 10_000, "fluid {fluid} has {faces} faces");
    }
    let img = image::open(run.join("images/000001.png"))
        .unwrap()
        .to_rgb8();
    // A cropped render writes the window alone.
    assert_eq!(img.dimensions(), (64, 64));
    let mut lit = 0usize;
    for p in img.pixels() {
        lit += usize::from(p.0.iter().any(|&c| c > 20));
    }
    assert!(lit > 64 * 64 * 9 / 10, "{lit} of 4096 window pixels lit");
}
