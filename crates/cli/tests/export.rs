//! `liquidsim export --mitsuba`: the written Mitsuba scene's structure (every referenced file
//! exists, the liquid's per-interface PLYs hold all of the frame's faces, the indices of
//! refraction and absorption are the fluids'), and real Mitsuba 3 (`scalar_rgb`) rendering the
//! exports against our own images, down to the floor, walls and liquid of a dam-break frame
//! (`tools/volpath_regions.py`). The Mitsuba tests skip, saying so, where `import mitsuba`
//! fails; `.ci/run` installs it and sets `LIQUIDSIM_REQUIRE_MITSUBA`, so there they cannot skip.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

mod common;
use common::{liquidsim, root};

/// Two fluids stacked in a small tank (water, absorbing, under a clear oil), on a checker floor,
/// with a capsule and a half-mirror plate, lit by an area and a point light.
const TWO_LAYERS: &str = r#"
name = "two_layers"
[simulation]
frames = 1
fps = 30
time_step = 0.002
domain = { min = [-0.15, 0.0, -0.15], max = [0.15, 0.3, 0.15] }
[[fluids]]
name = "water"
spacing = 0.02
refractive_index = 1.33
molar_absorptivity = [8.0, 2.0, 1.0]
concentration = 0.5
[[fluids]]
name = "oil"
spacing = 0.02
refractive_index = 1.47
tint = [1.0, 0.9, 0.6]
[[bodies]]
fluid = "water"
shape = { kind = "box", min = [-0.15, 0.0, -0.15], max = [0.15, 0.06, 0.15] }
[[bodies]]
fluid = "oil"
shape = { kind = "box", min = [-0.15, 0.06, -0.15], max = [0.15, 0.1, 0.15] }
[[materials]]
name = "tiles"
diffuse = [0.7, 0.7, 0.7]
checker = { color = [0.3, 0.35, 0.4], size = 0.05 }
[[materials]]
name = "red"
diffuse = [0.7, 0.2, 0.2]
[[solids]]
shape = { kind = "half_space", point = [0.0, 0.0, 0.0], normal = [0.0, 1.0, 0.0] }
material = "tiles"
boundary_particles = false
[[solids]]
shape = { kind = "capsule", a = [-0.25, 0.05, -0.25], b = [-0.25, 0.2, -0.25], radius = 0.04 }
material = "red"
boundary_particles = false
[[materials]]
name = "half_mirror"
diffuse = [0.3, 0.3, 0.3]
reflectivity = 0.5
[[solids]]
shape = { kind = "plate", center = [0.25, 0.1, -0.25], u = [0.05, 0.0, 0.0], v = [0.0, 0.1, 0.0], thickness = 0.01 }
material = "half_mirror"
boundary_particles = false
[camera]
position = [0.0, 0.45, 0.7]
target = [0.0, 0.05, 0.0]
fov_y = 45.0
[[lights]]
kind = "area"
center = [0.2, 0.8, 0.3]
u = [0.1, 0.0, 0.0]
v = [0.0, 0.0, 0.1]
radiance = [30.0, 30.0, 30.0]
[[lights]]
kind = "point"
position = [-0.3, 0.6, 0.3]
intensity = [0.5, 0.5, 0.5]
[render]
resolution = [64, 48]
supersamples = 4
"#;

/// A run directory of `TWO_LAYERS` simulated, meshed and rendered (64 × 48, 64 spp, EXR),
/// frames 0–1.
fn two_layer_run(dir: &Path) -> PathBuf {
    let scene = dir.join("two_layers.toml");
    std::fs::write(&scene, TWO_LAYERS).unwrap();
    let run = dir.join("run");
    liquidsim(&[
        "run",
        scene.to_str().unwrap(),
        "-o",
        run.to_str().unwrap(),
        "--resolution",
        "64x48",
        "--spp",
        "64",
        "--exr",
    ]);
    run
}

/// `name="filename" value="..."` values of an XML text.
fn filenames(xml: &str) -> Vec<String> {
    let key = "<string name=\"filename\" value=\"";
    xml.match_indices(key)
        .map(|(i, _)| {
            let rest = &xml[i + key.len()..];
            rest[..rest.find('"').unwrap()].to_string()
        })
        .collect()
}

/// (vertices, faces) from a PLY header.
fn ply_counts(path: &Path) -> (usize, usize) {
    let bytes = std::fs::read(path).unwrap();
    let end = bytes
        .windows(11)
        .position(|w| w == b"end_header\n")
        .unwrap();
    let header = std::str::from_utf8(&bytes[..end]).unwrap();
    let count = |what: &str| -> usize {
        header
            .lines()
            .find_map(|l| l.strip_prefix(&format!("element {what} ")))
            .unwrap()
            .trim()
            .parse()
            .unwrap()
    };
    let (v, f) = (count("vertex"), count("face"));
    let uv = header.contains("property float u");
    let expect = v * 4 * if uv { 8 } else { 6 } + f * 13 + end + 11;
    assert_eq!(
        bytes.len(),
        expect,
        "{} has the size its header says",
        path.display()
    );
    (v, f)
}

/// The `<shape ...> ... </shape>` block with `id`.
fn shape_block<'a>(xml: &'a str, id: &str) -> &'a str {
    let at = xml.find(&format!("id=\"{id}\"")).unwrap();
    let start = xml[..at].rfind("<shape").unwrap();
    let end = start + xml[start..].find("</shape>").unwrap();
    &xml[start..end]
}

fn float_value(block: &str, name: &str) -> f32 {
    let key = format!("<float name=\"{name}\" value=\"");
    let i = block.find(&key).unwrap() + key.len();
    block[i..i + block[i..].find('"').unwrap()].parse().unwrap()
}

/// `liquidsim export RUN --frame FRAME --mitsuba OUT`.
fn export_frame(run: &Path, frame: u32, out: &Path) {
    liquidsim(&[
        "export",
        run.to_str().unwrap(),
        "--frame",
        &frame.to_string(),
        "--mitsuba",
        out.to_str().unwrap(),
    ]);
}

#[test]
fn export_of_a_liquid_frame_splits_the_mesh_by_interface_with_the_fluids_optics() {
    let dir = tempfile::tempdir().unwrap();
    let run = two_layer_run(dir.path());
    let out = dir.path().join("mitsuba");
    export_frame(&run, 1, &out);
    let xml = std::fs::read_to_string(out.join("scene.xml")).unwrap();
    // Camera and lights carried over with our conventions and units.
    assert!(xml.contains("<float name=\"fov\" value=\"45\"/>"), "{xml}");
    assert!(xml.contains("<string name=\"fov_axis\" value=\"y\"/>"));
    assert!(xml.contains("<default name=\"resx\" value=\"64\"/>"));
    assert!(xml.contains("<default name=\"spp\" value=\"4\"/>"));
    assert!(xml.contains("<rgb name=\"radiance\" value=\"30 30 30\"/>"));
    assert!(xml.contains("<rgb name=\"intensity\" value=\"0.5 0.5 0.5\"/>"));
    // u = 0.1 x, v = 0.1 z: u × v = −y, the rectangle's local +z.
    assert!(xml.contains("<matrix value=\"0.1 0 0 0.2 0 0 -1 0.8 0 0.1 0 0.3 0 0 0 1\"/>"));
    // Beer–Lambert of the water: ε·c per metre; the clear oil has no medium.
    // (Mitsuba's RGB σt is at most 1 a channel: σt / 4 with a scale of 4.)
    assert!(xml.contains("<rgb name=\"sigma_t\" value=\"1 0.25 0.125\"/>"));
    assert!(xml.contains("<float name=\"scale\" value=\"4\"/>"));
    assert_eq!(xml.matches("<medium ").count(), 1);

    let files = filenames(&xml);
    for f in &files {
        assert!(out.join(f).is_file(), "{f} is referenced and written");
    }
    let mesh = liquidsim_scene::io::read_mesh(&run.join("meshes/000001.ply")).unwrap();
    let mut want: BTreeMap<String, usize> = BTreeMap::new();
    for s in &mesh.sides {
        let name = |m: liquidsim_scene::Medium| {
            m.fluid_index()
                .map_or("air".to_string(), |k| format!("fluid{k}"))
        };
        *want
            .entry(format!("liquid_{}_{}", name(s.front), name(s.back)))
            .or_default() += 1;
    }
    assert!(
        want.len() >= 3,
        "the frame has air–water, air–oil and water–oil faces: {want:?}"
    );
    let ior = [1.33f32, 1.47];
    let mut total = 0;
    for (id, &faces) in &want {
        let file = format!("meshes/{id}.ply");
        assert!(files.contains(&file), "{file} is in the scene");
        let (_, f) = ply_counts(&out.join(&file));
        assert_eq!(f, faces, "{file} holds the faces of its interface");
        total += f;
        // ext_ior is the front side's (where the normals point), int_ior the back's.
        let block = shape_block(&xml, id);
        let side = |s: &str| match s {
            "air" => 1.0,
            f => ior[f.trim_start_matches("fluid").parse::<usize>().unwrap()],
        };
        let parts: Vec<&str> = id.trim_start_matches("liquid_").split('_').collect();
        assert_eq!(float_value(block, "ext_ior"), side(parts[0]), "{id}");
        assert_eq!(float_value(block, "int_ior"), side(parts[1]), "{id}");
        // The water's medium on its side; the oil's tint (with air: √t at each crossing).
        assert_eq!(
            block.contains("<ref name=\"exterior\" id=\"fluid0_medium\"/>"),
            parts[0] == "fluid0"
        );
        assert_eq!(
            block.contains("<ref name=\"interior\" id=\"fluid0_medium\"/>"),
            parts[1] == "fluid0"
        );
        assert_eq!(
            block.contains("specular_transmittance"),
            id.contains("fluid1"),
            "{id}"
        );
    }
    assert_eq!(
        total,
        mesh.triangle_count(),
        "every face of the frame is exported once"
    );
    // The capsule is a generated mesh, the checkered floor a mesh with texture coordinates, the
    // plate a cube in its own frame.
    assert!(files.contains(&"meshes/solid1.ply".to_string()));
    assert!(ply_counts(&out.join("meshes/solid0.ply")).1 == 2);
    let plate = shape_block(&xml, "solid2");
    assert!(plate.contains("type=\"cube\""));
    // Ours: the full diffuse 0.3 plus half the mirrored ray; Mitsuba's blend: half of a
    // diffuse 0.6 and half a mirror.
    assert!(
        plate.contains("<float name=\"weight\" value=\"0.5\"/>"),
        "{plate}"
    );
    assert!(
        plate.contains("<rgb name=\"reflectance\" value=\"0.6 0.6 0.6\"/>"),
        "{plate}"
    );
}

#[test]
fn export_refuses_a_frame_that_is_not_meshed() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    std::fs::create_dir_all(&run).unwrap();
    std::fs::copy(
        root().join("scenes/green_blob.toml"),
        run.join("scene.toml"),
    )
    .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_liquidsim"))
        .args(["export", run.to_str().unwrap(), "--frame", "3", "--mitsuba"])
        .arg(dir.path().join("m"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("frame 3 is not meshed"), "{err}");
}

/// Whether Mitsuba 3 imports; where it does not, says so (and fails where it is required).
fn have_mitsuba() -> bool {
    common::have_python(
        "mitsuba, numpy",
        "mitsuba numpy",
        "LIQUIDSIM_REQUIRE_MITSUBA",
    )
}

/// Renders `xml` with Mitsuba's `scalar_rgb` variant at `w`×`h`, `spp` samples, and returns the
/// mean radiance (over the three channels) of rows `rows` of Mitsuba's image and of `ours` (EXR).
fn mitsuba_vs_ours(
    xml: &Path,
    ours: &Path,
    w: u32,
    h: u32,
    spp: u32,
    rows: [u32; 2],
) -> (f64, f64) {
    let script = format!(
        "import mitsuba as mi, numpy as np\n\
         mi.set_variant('scalar_rgb')\n\
         s = mi.load_file({xml:?}, resx={w}, resy={h}, spp={spp})\n\
         a = np.array(mi.render(s, seed=1))[{r0}:{r1}, :, :3]\n\
         b = np.array(mi.Bitmap({ours:?}))[{r0}:{r1}, :, :3]\n\
         assert b.shape == a.shape, (a.shape, b.shape)\n\
         print(a.mean(), b.mean())\n",
        xml = xml.to_str().unwrap(),
        ours = ours.to_str().unwrap(),
        r0 = rows[0],
        r1 = rows[1],
    );
    let out = Command::new("python3")
        .args(["-c", &script])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "Mitsuba failed on {}: {}",
        xml.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    let v: Vec<f64> = text
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
    (v[0], v[1])
}

/// Exports the bundled scene `scene` (solids, lights, camera) into `dir/mitsuba` and renders
/// it ourselves at 128 × 128, 64 samples, into `dir/ours.exr`; returns both paths.
fn export_and_render(scene: &Path, dir: &Path) -> (PathBuf, PathBuf) {
    let out = dir.join("mitsuba");
    let ours = dir.join("ours.exr");
    liquidsim(&[
        "export",
        "--scene",
        scene.to_str().unwrap(),
        "--mitsuba",
        out.to_str().unwrap(),
    ]);
    liquidsim(&[
        "render",
        "--scene",
        scene.to_str().unwrap(),
        "-o",
        ours.to_str().unwrap(),
        "--resolution",
        "128x128",
        "--spp",
        "64",
    ]);
    (out, ours)
}

#[test]
fn mitsuba_renders_the_exported_glass_sphere_like_ours_on_the_lit_floor() {
    if !have_mitsuba() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let (out, ours) = export_and_render(&root().join("scenes/glass_sphere.toml"), dir.path());
    // The bottom eighth of the image: floor between z ≈ 2.1 m and 2.5 m, directly lit, far from
    // the sphere and its shadow, across several checker squares.
    let (theirs, mine) = mitsuba_vs_ours(&out.join("scene.xml"), &ours, 128, 128, 64, [112, 128]);
    let rel = mine / theirs - 1.0;
    eprintln!(
        "glass sphere, lit floor: Mitsuba path {theirs:.5}, ours {mine:.5} ({:+.2}%)",
        100.0 * rel
    );
    assert!(rel.abs() < 0.03, "Mitsuba {theirs}, ours {mine}");
}

#[test]
fn mitsuba_renders_the_exported_liquid_frame_like_ours() {
    if !have_mitsuba() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let run = two_layer_run(dir.path());
    let out = dir.path().join("mitsuba");
    export_frame(&run, 1, &out);
    let xml = out.join("scene.xml");
    let ours = run.join("images/000001.exr");
    // The bottom quarter: the checker floor in front of the tank, lit directly and seen through
    // nothing; and the whole image (floor, tank of two liquids, solids), lit also by light
    // bounced between them (measured −1.1 %).
    let (theirs, mine) = mitsuba_vs_ours(&xml, &ours, 64, 48, 256, [36, 48]);
    let floor = mine / theirs - 1.0;
    let (theirs_all, mine_all) = mitsuba_vs_ours(&xml, &ours, 64, 48, 256, [0, 48]);
    let all = mine_all / theirs_all - 1.0;
    eprintln!(
        "two-layer liquid frame: floor Mitsuba volpath {theirs:.5}, ours {mine:.5} ({:+.2}%); \
         whole image {theirs_all:.5} vs {mine_all:.5} ({:+.2}%)",
        100.0 * floor,
        100.0 * all
    );
    assert!(floor.abs() < 0.03, "floor: Mitsuba {theirs}, ours {mine}");
    assert!(
        all.abs() < 0.03,
        "whole image: Mitsuba {theirs_all}, ours {mine_all}"
    );
}

#[test]
fn mitsuba_renders_the_exported_absorbing_sphere_in_our_colour() {
    if !have_mitsuba() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let (out, ours) = export_and_render(
        &root().join("scenes/glass_sphere_absorbing.toml"),
        dir.path(),
    );
    // Rows 40–70, columns 50–78: the sphere, seen through its absorbing inside (σa per metre
    // from ε·c, as Mitsuba's homogeneous medium), per channel.
    let script = format!(
        "import mitsuba as mi, numpy as np\n\
         mi.set_variant('scalar_rgb')\n\
         s = mi.load_file({xml:?}, resx=128, resy=128, spp=256)\n\
         a = np.array(mi.render(s, seed=1))[40:70, 50:78, :3].reshape(-1, 3).mean(0)\n\
         b = np.array(mi.Bitmap({ours:?}))[40:70, 50:78, :3].reshape(-1, 3).mean(0)\n\
         print(*a, *b)\n",
        xml = out.join("scene.xml").to_str().unwrap(),
        ours = ours.to_str().unwrap(),
    );
    let run = Command::new("python3")
        .args(["-c", &script])
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let v: Vec<f64> = String::from_utf8_lossy(&run.stdout)
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
    let (theirs, mine) = (&v[..3], &v[3..]);
    eprintln!("absorbing sphere: Mitsuba volpath {theirs:.4?}, ours {mine:.4?}");
    // Red is absorbed most: the colour itself says the medium is there.
    assert!(theirs[0] < 0.6 * theirs[2], "{theirs:?}");
    for c in 0..3 {
        let rel = mine[c] / theirs[c] - 1.0;
        assert!(
            rel.abs() < 0.04,
            "channel {c}: Mitsuba {}, ours {}",
            theirs[c],
            mine[c]
        );
    }
}

/// The bundled dam break at 0.4 s (frame 12), its floor one colour (the checker's squares
/// given the floor's own colour) and the walls' Phong lobe off (the export carries neither),
/// at 128 × 96: a liquid frame whose three regions are each wide and smooth enough for a mean.
/// `tools/volpath_time.py` makes the same frame.
const DAM_BREAK_PLAIN: [&str; 4] = [
    "simulation.duration=0.4",
    "materials[0].checker.color=[0.75, 0.75, 0.72]",
    "materials[1].specular=[0, 0, 0]",
    "render.resolution=[128, 96]",
];

/// A liquid frame's light against Mitsuba's `volpath` at 4096 spp (`llvm_ad_rgb` where LLVM
/// loads, else `scalar_rgb`; fixed seeds): the mean radiance of the floor, the walls and the
/// liquid within 3 %, 3 % and 2 %. Beyond the direct light, the walls and what is seen through
/// the water are lit mostly by light bounced off the floor and each other; the scene's photon
/// maps at half the default radii keep the light under its thin layer of water sharp enough
/// (at the defaults the liquid measured −1.7 %). About 40 s on 2 cores.
#[test]
fn dam_break_frame_matches_mitsuba_volpath_on_the_floor_walls_and_liquid() {
    if !have_mitsuba() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let mut args = vec![
        "simulate".to_string(),
        root().join("scenes/dam_break.toml").display().to_string(),
        "-o".into(),
        run.display().to_string(),
    ];
    for s in DAM_BREAK_PLAIN {
        args.extend(["--set".to_string(), s.to_string()]);
    }
    liquidsim(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let run_s = run.to_str().unwrap();
    liquidsim(&["render", run_s, "--frame", "12", "--spp", "64", "--exr"]);
    let out = dir.path().join("mitsuba");
    export_frame(&run, 12, &out);
    // Regions by what each pixel's primary rays hit (all 16 test rays the same region; border
    // pixels belong to none): the floor, the two walls, the liquid (and what is seen through
    // it). Mitsuba's volpath at 4096 spp: the region means' own noise, from eight 256-spp
    // renders, is 0.05 % (floor), 0.1 % (walls) and 1.7 % (liquid, whose paths through the
    // water to the light are rare) at 256 spp, so 0.4 % at most here.
    let py = Command::new("python3")
        .arg(root().join("tools/volpath_regions.py"))
        .arg(out.join("scene.xml"))
        .args(["--spp", "4096", "--ours"])
        .arg(run.join("images/000012.exr"))
        .output()
        .unwrap();
    assert!(
        py.status.success(),
        "tools/volpath_regions.py failed: {}",
        String::from_utf8_lossy(&py.stderr)
    );
    let text = String::from_utf8_lossy(&py.stdout);
    let mut failed = Vec::new();
    let mut report = String::from(
        "dam_break at 0.4 s, 128×96: region, pixels, Mitsuba volpath 4096 spp, ours 64 spp\n",
    );
    for (region, least, within) in [
        ("floor", 3000, 0.03),
        ("walls", 1500, 0.03),
        ("liquid", 500, 0.02),
    ] {
        let line = text
            .lines()
            .find(|l| l.starts_with(&format!("{region} ")))
            .unwrap_or_else(|| panic!("no {region} line in {text}"));
        let v: Vec<f64> = line
            .split_whitespace()
            .skip(1)
            .map(|t| t.parse().unwrap())
            .collect();
        let (pixels, theirs, mine) = (v[0] as usize, v[1], v[2]);
        assert!(
            pixels >= least,
            "{region}: {pixels} pixels, expected at least {least} (the camera sees it whole)"
        );
        let rel = mine / theirs - 1.0;
        report += &format!(
            "  {region:6} {pixels:5}  Mitsuba {theirs:.5}  ours {mine:.5}  ({:+.1} %)\n",
            100.0 * rel
        );
        if rel.abs() >= within {
            failed.push(format!(
                "{region} {:+.1} % (within {} %)",
                100.0 * rel,
                100.0 * within
            ));
        }
    }
    eprint!("{report}{}", String::from_utf8_lossy(&py.stderr));
    assert!(
        failed.is_empty(),
        "region means too far from Mitsuba's volpath: {}\n{report}",
        failed.join(", ")
    );
}

/// A run directory of `TWO_LAYERS` whose frame 0 is a hand-made mesh of droplets only: one of
/// the absorbing water, one of the tinted oil.
fn droplet_run(dir: &Path) -> PathBuf {
    let run = dir.join("run");
    std::fs::create_dir_all(run.join("meshes")).unwrap();
    std::fs::write(run.join("scene.toml"), TWO_LAYERS).unwrap();
    let mesh = liquidsim_scene::Mesh {
        droplets: vec![
            liquidsim_scene::Droplet {
                center: glam::Vec3::new(0.0, 0.05, 0.0),
                radius: 0.04,
                fluid: 0,
            },
            liquidsim_scene::Droplet {
                center: glam::Vec3::new(0.08, 0.02, 0.05),
                radius: 0.02,
                fluid: 1,
            },
        ],
        ..Default::default()
    };
    liquidsim_scene::io::write_mesh(&run.join("meshes/000000.ply"), &mesh).unwrap();
    run
}

#[test]
fn export_writes_droplets_as_spheres_of_their_fluids_dielectric() {
    let dir = tempfile::tempdir().unwrap();
    let run = droplet_run(dir.path());
    let out = dir.path().join("mitsuba");
    export_frame(&run, 0, &out);
    let xml = std::fs::read_to_string(out.join("scene.xml")).unwrap();
    let water = shape_block(&xml, "droplet0");
    assert!(water.contains("type=\"sphere\""), "{water}");
    assert!(water.contains("<point name=\"center\" value=\"0, 0.05, 0\"/>"));
    assert_eq!(float_value(water, "radius"), 0.04);
    assert_eq!(float_value(water, "int_ior"), 1.33);
    assert_eq!(float_value(water, "ext_ior"), 1.0);
    assert!(water.contains("<ref name=\"interior\" id=\"fluid0_medium\"/>"));
    // The water's medium: ε·c = (4, 1, 0.5) per metre, as (1, 0.25, 0.125) × 4.
    assert!(
        xml.contains("<rgb name=\"sigma_t\" value=\"1 0.25 0.125\"/>"),
        "{xml}"
    );
    let oil = shape_block(&xml, "droplet1");
    assert_eq!(float_value(oil, "radius"), 0.02);
    assert_eq!(float_value(oil, "int_ior"), 1.47);
    assert!(
        !oil.contains("interior"),
        "the clear oil has no medium: {oil}"
    );
    // Its tint, √t at each of the two crossings.
    let t = 0.9f32.sqrt();
    assert!(
        oil.contains(&format!("value=\"1 {t} {}\"", 0.6f32.sqrt())),
        "{oil}"
    );
    // No liquid PLY for a frame of droplets only.
    assert!(filenames(&xml).iter().all(|f| !f.contains("liquid")));
}
