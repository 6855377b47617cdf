//! Triangle-mesh solids in the solver: the boundary lattice gives the fluid lattice's density at a
//! mesh's faces, edges and corners; a triangulated sphere holds water as the analytic sphere
//! does; no particle gets inside a closed mesh in a violent pour.
mod common;

use std::path::Path;

use glam::{Vec2, Vec3};
use liquidsim_scene::trimesh::{cube, icosphere, revolve, torus};
use liquidsim_scene::{MeshSolid, Scene, Shape, TriMesh};
use liquidsim_sph::Solver;

fn mesh_shape(name: &str, (v, f): (Vec<Vec3>, Vec<[u32; 3]>)) -> (Shape, TriMesh) {
    let m = TriMesh::new(Path::new(name), v, f).expect("closed mesh");
    (Shape::Mesh(MeshSolid::from_geometry(name, m.clone())), m)
}

/// The fluid lattice filling a 30 cm box around a solid (the particles inside it removed), one
/// tiny step: each particle's density from its lattice neighbours and the boundary particles.
fn lattice_densities(shape: Shape, contains: impl Fn(Vec3) -> bool) -> (Vec<Vec3>, Vec<f32>) {
    let mut scene = common::scene(
        r#"
[simulation]
time_step = 0.0005
fps = 50
gravity = [0, 0, 0]
domain = { min = [0, 0, 0], max = [0.3, 0.3, 0.3] }

[[fluids]]
name = "water"
spacing = 0.01
speed_of_sound = 25.0

[[bodies]]
fluid = "water"
shape = { kind = "box", min = [0, 0, 0], max = [0.3, 0.3, 0.3] }

[[solids]]
shape = { kind = "sphere", center = [0.15, 0.15, 0.15], radius = 0.01 }
"#,
    );
    scene.solids[0].shape = shape;
    let mut s = Solver::new(&scene).expect("solver");
    s.remove_where(|p, _| contains(p));
    s.step_dt(1e-7).expect("step");
    (s.frame().positions, s.densities())
}

/// Mean density of the particles within one spacing of the surface, split by where their
/// nearest surface point lies (a face, an edge, a corner of the cube), over the interior's.
fn feature_ratios(mesh: &TriMesh, edge: f32, centre: Vec3, rot: Vec3) -> [f64; 3] {
    let (pos, rho) = lattice_densities(
        Shape::Mesh(MeshSolid::from_geometry("cube", mesh.clone())),
        |p| mesh.contains(p),
    );
    let inv = liquidsim_scene::trimesh::rotation(rot).transpose();
    let mut sums = [(0f64, 0usize); 4];
    for (p, r) in pos.iter().zip(&rho) {
        let d = mesh.signed_distance(*p);
        let local = inv * (*p - centre);
        // Domain walls stay out of it: only particles well inside the box.
        if p.min_element() < 0.05 || p.max_element() > 0.25 {
            continue;
        }
        let k = if d > 0.05 {
            3
        } else if d < 0.01 {
            // How many of the cube's slabs the particle lies outside of: 1 face, 2 edge, 3 corner.
            let out = (local.abs() - Vec3::splat(0.5 * edge)).cmpgt(Vec3::splat(0.0));
            match out.bitmask().count_ones() {
                1 => 0,
                2 => 1,
                3 => 2,
                _ => continue,
            }
        } else {
            continue;
        };
        sums[k].0 += *r as f64;
        sums[k].1 += 1;
    }
    let mean = |k: usize| sums[k].0 / sums[k].1.max(1) as f64;
    [mean(0) / mean(3), mean(1) / mean(3), mean(2) / mean(3)]
}

#[test]
fn lattice_density_at_mesh_faces_edges_and_corners() {
    let centre = Vec3::splat(0.15);
    for rot in [
        Vec3::ZERO,
        Vec3::new(20.0, 30.0, 0.0),
        Vec3::new(33.0, 17.0, 41.0),
    ] {
        let mesh = TriMesh::new(
            Path::new("cube"),
            cube(centre, 0.08, rot).0,
            cube(centre, 0.08, rot).1,
        )
        .expect("cube");
        let [face, edge, corner] = feature_ratios(&mesh, 0.08, centre, rot);
        eprintln!("rotated {rot}: face {face:.4} edge {edge:.4} corner {corner:.4}");
        assert!((face - 1.0).abs() < 0.02, "face density ratio {face}");
        assert!((edge - 1.0).abs() < 0.025, "edge density ratio {edge}");
        assert!(
            (corner - 1.0).abs() < 0.025,
            "corner density ratio {corner}"
        );
    }
}

/// Mean density of the lattice particles within one spacing of a sphere of radius 6 cm (a
/// triangulated one measured against its exact sphere) over the interior's.
fn sphere_ratio(shape: Shape) -> f64 {
    let c = Vec3::splat(0.15);
    let (pos, rho) = lattice_densities(shape, |p| (p - c).length() < 0.06);
    let (mut near, mut far) = ((0f64, 0usize), (0f64, 0usize));
    for (p, r) in pos.iter().zip(&rho) {
        let d = (*p - c).length() - 0.06;
        if p.min_element() < 0.05 || p.max_element() > 0.25 {
            continue;
        }
        let bin = if d < 0.01 {
            &mut near
        } else if d > 0.05 {
            &mut far
        } else {
            continue;
        };
        bin.0 += *r as f64;
        bin.1 += 1;
    }
    (near.0 / near.1 as f64) / (far.0 / far.1 as f64)
}

#[test]
fn lattice_density_next_to_a_triangulated_sphere_is_the_spheres() {
    let c = Vec3::splat(0.15);
    let analytic = sphere_ratio(Shape::Sphere {
        center: c,
        radius: 0.06,
    });
    let (mesh, _) = mesh_shape("ico", icosphere(c, 0.06, 4));
    let triangulated = sphere_ratio(mesh);
    eprintln!("sphere: analytic {analytic:.4}, icosphere {triangulated:.4}");
    assert!((triangulated / analytic - 1.0).abs() < 0.02);
}

/// Water (about 3 000 particles) dropped on a sphere of radius 6.5 cm standing on the floor, for
/// 0.6 s: the particles within h of the sphere and their mean density.
fn drop_on(shape: Shape) -> (usize, f64, usize) {
    let mut scene: Scene = common::scene(
        r#"
[simulation]
time_step = 0.0005
fps = 50
adaptive_step = true
domain = { min = [-0.12, 0, -0.12], max = [0.12, 0.3, 0.12] }

[[fluids]]
name = "water"
spacing = 0.01
speed_of_sound = 20.0
quadratic_viscosity = 0.5
linear_viscosity = 0.5

[[bodies]]
fluid = "water"
shape = { kind = "box", min = [-0.07, 0.14, -0.07], max = [0.07, 0.29, 0.07] }

[[solids]]
shape = { kind = "sphere", center = [0, 0.065, 0], radius = 0.065 }
"#,
    );
    scene.solids[0].shape = shape;
    let mut s = Solver::new(&scene).expect("solver");
    let c = Vec3::new(0.0, 0.065, 0.0);
    let h = s.interaction_radius();
    let (mut near, mut sum, mut inside) = (0usize, 0f64, 0usize);
    // Averaged over the last 0.4 s (twenty frames), from when the water has spread over it:
    // it sloshes between the walls and over the solid meanwhile, so the window spans a period.
    for frame in 0..30 {
        s.advance_frame().expect("frame");
        let f = s.frame();
        let rho = s.densities();
        for (p, r) in f.positions.iter().zip(&rho) {
            let d = (*p - c).length() - 0.065;
            inside += (d < -1e-4) as usize;
            if frame >= 10 && d < h && p.y > 0.05 {
                near += 1;
                sum += *r as f64;
            }
        }
    }
    (near / 20, sum / near.max(1) as f64, inside)
}

#[test]
fn triangulated_sphere_holds_water_as_the_sphere_does() {
    // A radius of 6.5 spacings puts the icosphere's lining (anchored at its lower corner) on the
    // sphere's (anchored at its centre): the two differ only by the facets.
    let c = Vec3::new(0.0, 0.065, 0.0);
    let analytic = drop_on(Shape::Sphere {
        center: c,
        radius: 0.065,
    });
    let (mesh, _) = mesh_shape("ico", icosphere(c, 0.065, 4));
    let triangulated = drop_on(mesh);
    eprintln!("analytic (near, density, inside) {analytic:?}; icosphere {triangulated:?}");
    let density = triangulated.1 / analytic.1;
    assert!(
        (density - 1.0).abs() < 0.02,
        "density next to it: {density}"
    );
    let near = triangulated.0 as f64 / analytic.0 as f64;
    assert!((near - 1.0).abs() < 0.1, "particles resting on it: {near}");
    assert_eq!(triangulated.2, 0, "particles inside the icosphere");
}

/// Water poured fast (an emitter at 3 m/s, then the splash) onto a thin-walled cup and a torus
/// for 2 s at a coarse spacing: no particle is ever inside either.
#[test]
fn no_particle_enters_a_closed_mesh_in_a_violent_pour() {
    let mut scene: Scene = common::scene(
        r#"
[simulation]
time_step = 0.001
fps = 25
adaptive_step = true
domain = { min = [-0.3, 0, -0.2], max = [0.3, 0.4, 0.2] }

[[fluids]]
name = "water"
spacing = 0.02
speed_of_sound = 20.0
quadratic_viscosity = 0.5

[[emitters]]
fluid = "water"
position = [-0.12, 0.35, 0.0]
direction = [0.3, -1, 0]
speed = 3.0
radius = 0.04
particles_per_step = 1
stop = 0.7

[[emitters]]
fluid = "water"
position = [0.14, 0.35, 0.0]
direction = [0.2, -1, 0.1]
speed = 3.0
radius = 0.04
particles_per_step = 1
stop = 0.7

[[solids]]
shape = { kind = "sphere", center = [0, 0, 0], radius = 0.01 }

[[solids]]
shape = { kind = "sphere", center = [0, 0, 0], radius = 0.01 }
"#,
    );
    // A cup 12 cm wide with 1.5 cm walls (under one interaction radius), and a torus.
    let p = [
        (0.0, 0.0),
        (0.08, 0.0),
        (0.08, 0.15),
        (0.065, 0.15),
        (0.065, 0.015),
        (0.0, 0.015),
    ];
    let profile: Vec<Vec2> = p.iter().map(|&(r, y)| Vec2::new(r, y)).collect();
    let (v, f) = revolve(&profile, 40);
    let v = v
        .into_iter()
        .map(|q| q + Vec3::new(-0.12, 0.0, 0.0))
        .collect();
    let (cup_shape, cup) = mesh_shape("cup", (v, f));
    let (ring_shape, ring) = mesh_shape(
        "torus",
        torus(Vec3::new(0.14, 0.06, 0.0), 0.08, 0.04, 48, 16),
    );
    scene.solids[0].shape = cup_shape;
    scene.solids[1].shape = ring_shape;
    let mut s = Solver::new(&scene).expect("solver");
    let mut worst = 0usize;
    for _ in 0..50 {
        s.advance_frame().expect("frame");
        let f = s.frame();
        let inside = f
            .positions
            .iter()
            .filter(|&&p| cup.signed_distance(p) < -1e-4 || ring.signed_distance(p) < -1e-4)
            .count();
        worst = worst.max(inside);
    }
    let n = s.particle_count();
    eprintln!("{n} particles, at most {worst} inside a mesh");
    assert!(n > 1000, "the pour emitted {n} particles");
    assert_eq!(worst, 0, "particles inside a closed mesh");
}
