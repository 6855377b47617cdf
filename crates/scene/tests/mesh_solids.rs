//! A mesh solid's file is counted against the limits before it is read: its triangles appear in
//! every stage's memory estimate, and the count comes from the file without loading it.
use liquidsim_scene::{Shape, io, limits, load_scene};

#[test]
fn a_mesh_solid_counts_in_the_memory_estimate() {
    let dir = tempfile::tempdir().unwrap();
    let (v, f) = liquidsim_scene::trimesh::icosphere(glam::Vec3::new(0.1, 0.1, 0.1), 0.05, 3);
    let mut obj = String::new();
    for p in &v {
        obj += &format!("v {} {} {}\n", p.x, p.y, p.z);
    }
    for t in &f {
        obj += &format!("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
    }
    std::fs::write(dir.path().join("ball.obj"), obj).unwrap();
    assert_eq!(
        io::count_triangles(&dir.path().join("ball.obj")).unwrap(),
        f.len() as u64
    );
    let scene_file = dir.path().join("s.toml");
    std::fs::write(
        &scene_file,
        r#"
[simulation]
domain = { min = [0, 0, 0], max = [0.2, 0.2, 0.2] }
[[fluids]]
name = "water"
spacing = 0.01
[[solids]]
shape = { kind = "mesh", path = "ball.obj", scale = 2.0, translate = [-0.1, -0.1, -0.1] }
"#,
    )
    .unwrap();
    let scene = load_scene(&scene_file).unwrap();
    let Shape::Mesh(m) = &scene.solids[0].shape else {
        panic!("a mesh solid");
    };
    let g = m.geometry.as_ref().expect("loaded with the scene");
    assert_eq!(g.triangles().len(), 1280);
    // Scaled about the origin, then moved: the centre at (0.1, 0.1, 0.1), radius 0.1.
    assert!((g.bounds().center() - glam::Vec3::splat(0.1)).length() < 1e-4);
    assert!(g.signed_distance(glam::Vec3::splat(0.1)) < -0.099);
    let e = limits::estimate(&scene);
    for stage in &e.stages {
        let part = stage
            .parts
            .iter()
            .find(|p| p.key == "solids[0].shape.path")
            .expect("the mesh solid's part");
        assert_eq!(part.bytes, 1280.0 * limits::BYTES_PER_SOLID_TRIANGLE);
    }
}
