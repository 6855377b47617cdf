//! Solids on scripted paths are drawn at their pose at the frame's time: a moved solid renders as
//! the same solid written at the moved place, for camera rays, shadows, photons and caustics
//! alike (a moving mesh solid as its triangles written at the pose), and a scene without motion
//! renders the same at every time.

use std::path::Path;

use liquidsim_raytrace::{Film, RenderJob, RenderOutcome, World, render};
use liquidsim_scene::{MeshSolid, Scene, Shape, TriMesh};

/// A checker floor (a thin box), a glass sphere that casts a caustic and a shadow, an opaque
/// `block` solid, one area light; photons on.
fn scene(sphere: &str, block: &str) -> Scene {
    let text = format!(
        r#"
[simulation]
frames = 1
domain = {{ min = [-3.0, -1.0, -3.0], max = [3.0, 3.0, 3.0] }}
[[fluids]]
name = "unused"
spacing = 0.05
[[materials]]
name = "floor"
diffuse = [0.2, 0.2, 0.2]
checker = {{ color = [0.8, 0.8, 0.8], size = 0.5 }}
[[materials]]
name = "glass"
transparent = true
refractive_index = 1.5
diffuse = [0.0, 0.0, 0.0]
[[materials]]
name = "red"
diffuse = [0.8, 0.2, 0.1]
[[solids]]
shape = {{ kind = "box", min = [-3.0, -0.05, -3.0], max = [3.0, 0.0, 3.0] }}
material = "floor"
[[solids]]
material = "glass"
{sphere}
[[solids]]
material = "red"
{block}
[camera]
position = [0.0, 2.0, 3.5]
target = [0.0, 0.3, 0.0]
fov_y = 45.0
[[lights]]
kind = "area"
center = [0.5, 2.5, 0.5]
u = [0.25, 0.0, 0.0]
v = [0.0, 0.0, 0.25]
radiance = [30.0, 30.0, 30.0]
[render]
resolution = [64, 48]
supersamples = 4
gather_rays = 4
photons = 40000
"#
    );
    liquidsim_scene::parse_scene(&text, Path::new("motion.toml")).expect("test scene parses")
}

fn film(scene: &Scene, t: f64) -> Film {
    let world = World::at_time(scene, &[], t).expect("world");
    match render(&world, &RenderJob::from_world(&world), None, &|_| {}).expect("render") {
        RenderOutcome::Complete { film, .. } => film,
        RenderOutcome::Incomplete { .. } => panic!("incomplete"),
    }
}

/// Sum of absolute channel differences over the sum of the first image's channels.
fn relative_difference(a: &Film, b: &Film) -> f64 {
    let diff: f64 = a
        .pixels
        .iter()
        .zip(&b.pixels)
        .map(|(p, q)| f64::from((*p - *q).abs().element_sum()))
        .sum();
    diff / a
        .pixels
        .iter()
        .map(|p| f64::from(p.element_sum()))
        .sum::<f64>()
}

const STILL_BLOCK: &str =
    r#"shape = { kind = "box", min = [-1.2, 0.0, -0.6], max = [-0.8, 0.3, -0.2] }"#;

#[test]
fn a_moved_sphere_renders_as_the_sphere_written_at_the_moved_place() {
    // -2 + 2 = 0 and 0.5 + 0 = 0.5 exactly: the posed sphere is the written one, bit for bit.
    let moving = scene(
        r#"shape = { kind = "sphere", center = [0.0, 0.5, -2.0], radius = 0.5 }
motion = [{ t = 0.0 }, { t = 1.0, translate = [0.0, 0.0, 2.0] }]"#,
        STILL_BLOCK,
    );
    let written = scene(
        r#"shape = { kind = "sphere", center = [0.0, 0.5, 0.0], radius = 0.5 }"#,
        STILL_BLOCK,
    );
    let at_end = film(&moving, 1.0);
    let reference = film(&written, 0.0);
    // The shadow and the photon caustic on the floor move with it: every pixel is equal.
    assert!(at_end.pixels == reference.pixels, "the images differ");
    let at_start = film(&moving, 0.0);
    let moved = relative_difference(&reference, &at_start);
    eprintln!(
        "sphere at rest vs moved: {:.1} % of the light",
        100.0 * moved
    );
    assert!(moved > 0.05, "{moved}");
}

#[test]
fn a_rotated_box_renders_as_the_equivalent_plate() {
    let sphere = r#"shape = { kind = "sphere", center = [0.0, 0.5, 0.0], radius = 0.5 }"#;
    // A 0.6 × 0.3 × 0.4 box turned 30° about the vertical through its centre and moved by
    // (0.1, 0, 0.2): rotate = [0, 30, 0] in Euler degrees.
    let rotated = scene(
        sphere,
        r#"shape = { kind = "box", min = [-1.3, 0.0, -0.4], max = [-0.7, 0.3, 0.0] }
motion = [{ t = 0.0, translate = [0.1, 0.0, 0.2], rotate = [0, 30, 0] }]"#,
    );
    let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
    let plate = scene(
        sphere,
        &format!(
            r#"shape = {{ kind = "plate", center = [-0.9, 0.15, 0.0], u = [{}, 0.0, {}], v = [0.0, 0.15, 0.0], thickness = 0.4 }}"#,
            0.3 * c,
            -0.3 * s
        ),
    );
    let unturned = scene(
        sphere,
        r#"shape = { kind = "box", min = [-1.2, 0.0, -0.2], max = [-0.6, 0.3, 0.2] }"#,
    );
    let posed = film(&rotated, 0.7);
    let reference = film(&plate, 0.0);
    let noise = relative_difference(&reference, &posed);
    let tell = relative_difference(&reference, &film(&unturned, 0.0));
    eprintln!(
        "rotated box vs plate: {:.4} %; vs the box not turned: {:.2} %",
        100.0 * noise,
        100.0 * tell
    );
    assert!(noise < 1e-3, "{noise}");
    assert!(tell > 20.0 * noise.max(1e-4), "{tell}");
}

#[test]
fn a_scene_without_motion_renders_the_same_at_every_time() {
    let s = scene(
        r#"shape = { kind = "sphere", center = [0.0, 0.5, 0.0], radius = 0.5 }"#,
        STILL_BLOCK,
    );
    let w0 = World::new(&s, &[]).expect("world");
    let w1 = World::at_time(&s, &[], 12.5).expect("world");
    assert_eq!(w0.fingerprint, w1.fingerprint);
    assert!(film(&s, 0.0).pixels == film(&s, 12.5).pixels);
}

/// The box from `min` to `max` as a triangle mesh solid, its corners first moved by `pose`.
fn mesh_block(min: glam::Vec3, max: glam::Vec3, pose: &liquidsim_scene::Pose) -> Shape {
    let (v, f) = liquidsim_scene::trimesh::cube(glam::Vec3::splat(0.5), 1.0, glam::Vec3::ZERO);
    let v = v
        .into_iter()
        .map(|p| pose.apply(min + p * (max - min)))
        .collect();
    let mesh = TriMesh::new(Path::new("block"), v, f).expect("closed mesh");
    Shape::Mesh(MeshSolid::from_geometry("block", mesh))
}

#[test]
fn a_moving_mesh_solid_renders_as_its_triangles_written_at_the_pose() {
    let sphere = r#"shape = { kind = "sphere", center = [0.0, 0.5, 0.0], radius = 0.5 }"#;
    let (min, max) = (
        glam::Vec3::new(-1.3, 0.0, -0.4),
        glam::Vec3::new(-0.7, 0.3, 0.0),
    );
    // The block's shape is replaced by its mesh below; its path turns it 40° about the vertical
    // through its centre (the pivot) and moves it by (0.5, 0, 0.4) over a second.
    let mut moving = scene(
        sphere,
        r#"shape = { kind = "box", min = [-1.3, 0.0, -0.4], max = [-0.7, 0.3, 0.0] }
motion = [{ t = 0.0 }, { t = 1.0, translate = [0.5, 0.0, 0.4], rotate = [0, 40, 0] }]"#,
    );
    moving.solids[2].shape = mesh_block(min, max, &liquidsim_scene::Pose::IDENTITY);
    let pose = moving.solids[2].pose_at(0.7);
    let mut written = scene(sphere, STILL_BLOCK);
    written.solids[2].shape = mesh_block(min, max, &pose);
    let mut at_rest = scene(sphere, STILL_BLOCK);
    at_rest.solids[2].shape = mesh_block(min, max, &liquidsim_scene::Pose::IDENTITY);
    let posed = film(&moving, 0.7);
    let reference = film(&written, 0.0);
    let noise = relative_difference(&reference, &posed);
    let tell = relative_difference(&reference, &film(&at_rest, 0.0));
    eprintln!(
        "moving mesh vs its triangles written at the pose: {:.4} %; vs the mesh at rest: {:.2} %",
        100.0 * noise,
        100.0 * tell
    );
    // Rays mapped into the rest frame and vertices mapped out of it round differently: where
    // a hit lands near an edge, the nearest triangle (the flat normal) may be the neighbour.
    let differ = (posed.pixels.iter().zip(&reference.pixels))
        .filter(|(p, q)| (**p - **q).abs().element_sum() > 1e-4)
        .count();
    eprintln!("{differ} of {} pixels differ", posed.pixels.len());
    assert!(differ * 50 < posed.pixels.len(), "{differ} pixels differ");
    assert!(noise < 5e-3, "{noise}");
    assert!(tell > 5.0 * noise, "{tell}");
    // At t = 0 the moving mesh is the mesh at rest, bit for bit.
    assert!(film(&moving, 0.0).pixels == film(&at_rest, 0.0).pixels);
}
