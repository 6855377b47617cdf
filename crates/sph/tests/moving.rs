//! Solids on scripted paths in the solver: a plunger dipping into liquid and back, a paddle's
//! work against the energy it gives the liquid, a spinning stirrer (a box, and the same box as
//! a triangle mesh), a triangulated sphere dragged through liquid, and checkpoints taken in the
//! middle of a motion.
mod common;

use std::path::Path;

use glam::Vec3;
use liquidsim_scene::trimesh::{cube, icosphere};
use liquidsim_scene::{MeshSolid, Scene, Shape, TriMesh, populate};
use liquidsim_sph::Solver;

/// Spacing of every scene here, metres.
const S: f32 = 0.01;

/// A scene of `simulation` settings (the TOML table's lines), a body of water of spacing
/// [`S`] filling `body` (a shape) and the `solids`.
fn water_scene(simulation: &str, body: &str, solids: &str) -> Scene {
    common::scene(&format!(
        "[simulation]\ntime_step = 0.0005\n{simulation}\n\
         [[fluids]]\nname = \"water\"\nspacing = {S}\nspeed_of_sound = 25.0\n\
         quadratic_viscosity = 0.5\n\
         [[bodies]]\nfluid = \"water\"\nshape = {body}\n{solids}"
    ))
}

/// A box of water 0.2 × 0.1 × 0.04 m in a domain 0.3 m tall, and a plunger (a box 8 cm wide,
/// the full depth) whose bottom starts 1 cm above the surface, goes down by 0.03 m (2 cm, 20 %
/// of the liquid's height, into it) over 0.6 s and back up over 0.6 s.
fn plunger_scene() -> Scene {
    water_scene(
        "fps = 50\ndomain = { min = [0, 0, 0], max = [0.2, 0.3, 0.04] }",
        r#"{ kind = "box", min = [0, 0, 0], max = [0.2, 0.1, 0.04] }"#,
        r#"
[[solids]]
shape = { kind = "box", min = [0.06, 0.11, -0.02], max = [0.14, 0.25, 0.06] }
motion = [
    { t = 0.0 },
    { t = 0.6, translate = [0, -0.03, 0] },
    { t = 1.2 },
]
"#,
    )
}

/// The plunger's bottom at time `t` (metres), from the scene's own pose.
fn plunger_bottom(scene: &Scene, t: f64) -> f32 {
    scene.solids[0]
        .pose_at(t)
        .apply(Vec3::new(0.1, 0.11, 0.02))
        .y
}

#[test]
fn a_plunger_dips_in_and_out_keeping_the_volume_and_nothing_enters_it() {
    let scene = plunger_scene();
    let mut s = Solver::new(&scene).expect("solver");
    let n0 = s.particle_count();
    let v0 = n0 as f64 * (S as f64).powi(3);
    let mut worst_volume = 0f64;
    let mut deepest = 0f32;
    let mut lowest_bottom = f32::MAX;
    let mut highest_under = f32::MIN;
    while s.time() < 1.3 - 1e-9 {
        s.advance_frame().expect("step");
        let t = s.time();
        let stats = s.stats();
        // Measured volume: the particles' volume at their mean density.
        let v = v0 / (1.0 + stats.mean_density_error);
        worst_volume = worst_volume.max((v / v0 - 1.0).abs());
        let bottom = plunger_bottom(&scene, t);
        lowest_bottom = lowest_bottom.min(bottom);
        let shape = &scene.solids[0].shape;
        let pose = scene.solids[0].pose_at(t);
        for p in &s.frame().positions {
            let d = shape.signed_distance(pose.inverse_apply(*p));
            deepest = deepest.max(-d);
            // Under the plunger's footprint (one spacing in from its sides).
            if (0.07..0.13).contains(&p.x) {
                highest_under = highest_under.max(p.y - bottom);
            }
        }
    }
    eprintln!(
        "plunger: lowest bottom {lowest_bottom:.4} m, worst volume error {:.3} %, deepest inside \
         {deepest:.2e} m, highest under the footprint {highest_under:.4} m from the bottom",
        worst_volume * 100.0
    );
    assert_eq!(s.particle_count(), n0);
    assert!((lowest_bottom - 0.08).abs() < 1e-4, "{lowest_bottom}");
    assert!(worst_volume < 0.01, "volume error {worst_volume}");
    assert!(deepest <= 1e-4, "a particle {deepest} m inside the plunger");
    assert!(
        highest_under <= 1e-4,
        "{highest_under} m above the plunger's bottom"
    );
}

/// A block of water floating in zero gravity (no walls, floor or potential energy to account
/// for), and a paddle behind it that pushes it along x at 0.5 m/s from t = 0.02 s to 0.12 s.
fn paddle_scene() -> Scene {
    water_scene(
        "fps = 100\ngravity = [0, 0, 0]\ndomain = { min = [0, 0, 0], max = [0.5, 0.3, 0.3] }",
        r#"{ kind = "box", min = [0.225, 0.1, 0.1], max = [0.345, 0.2, 0.2] }"#,
        r#"
[[solids]]
shape = { kind = "box", min = [0.19, 0.05, 0.05], max = [0.22, 0.25, 0.25] }
motion = [
    { t = 0.02 },
    { t = 0.12, translate = [0.05, 0, 0] },
]
"#,
    )
}

#[test]
fn a_paddle_gives_the_liquid_at_most_the_work_it_does() {
    let scene = paddle_scene();
    let mut s = Solver::new(&scene).expect("solver");
    let mass = 1000.0 * (S as f64).powi(3);
    let momentum_x =
        |s: &Solver| -> f64 { s.frame().velocities.iter().map(|v| v.x as f64).sum::<f64>() * mass };
    let energy = |s: &Solver| s.stats().kinetic_energy;
    let e0 = energy(&s);
    // The only x impulse on the block is the paddle's (zero gravity, no wall within reach):
    // its work is the impulse of each step times the paddle's speed in it.
    let mut work = 0f64;
    let mut p_prev = momentum_x(&s);
    while s.time() < 0.12 - 1e-9 {
        let t0 = s.time();
        s.step().expect("step");
        let t1 = s.time();
        let p = momentum_x(&s);
        let u = scene.solids[0].velocity_at(Vec3::ZERO, 0.5 * (t0 + t1)).x as f64;
        work += (p - p_prev) * u;
        p_prev = p;
    }
    let gained = energy(&s) - e0;
    let ratio = gained / work;
    eprintln!(
        "paddle: work {work:.4e} J, kinetic energy gained {gained:.4e} J, ratio {ratio:.3}, x \
         momentum {p_prev:.4e} kg m/s"
    );
    assert!(work > 0.0);
    // Not more than the work (up to the measure's discretisation), and most of it: the rest is
    // dissipated by viscosity and the collisions' zero restitution.
    assert!(ratio > 0.5 && ratio < 1.02, "ratio {ratio}");
}

/// A flat box spinning about the vertical axis in the middle of a square pool.
fn stirrer_scene(degrees_per_second: f64) -> Scene {
    water_scene(
        "fps = 20\ndomain = { min = [0, 0, 0], max = [0.16, 0.12, 0.16] }",
        r#"{ kind = "box", min = [0, 0, 0], max = [0.16, 0.05, 0.16] }"#,
        &format!(
            r#"
[[solids]]
shape = {{ kind = "box", min = [0.045, 0.01, 0.07], max = [0.115, 0.1, 0.09] }}
spin = {{ axis = [0, 1, 0], center = [0.08, 0, 0.08], degrees_per_second = {degrees_per_second} }}
"#
        ),
    )
}

/// A closed triangle mesh (from one of `scene::trimesh`'s generators) as a mesh solid.
fn mesh_solid(name: &str, (v, f): (Vec<Vec3>, Vec<[u32; 3]>)) -> Shape {
    let m = TriMesh::new(Path::new(name), v, f).expect("closed mesh");
    Shape::Mesh(MeshSolid::from_geometry(name, m))
}

/// The box from `min` to `max` as twelve triangles (the unit cube stretched).
fn mesh_box(min: Vec3, max: Vec3) -> Shape {
    let (v, f) = cube(Vec3::splat(0.5), 1.0, Vec3::ZERO);
    let v = v.into_iter().map(|p| min + p * (max - min)).collect();
    mesh_solid("box", (v, f))
}

/// [`stirrer_scene`] with the stirrer a triangle mesh of the same box.
fn mesh_stirrer_scene(degrees_per_second: f64) -> Scene {
    let mut scene = stirrer_scene(degrees_per_second);
    scene.solids[0].shape = mesh_box(Vec3::new(0.045, 0.01, 0.07), Vec3::new(0.115, 0.1, 0.09));
    scene
}

/// Angular momentum of the liquid about the vertical axis through the pool's centre (kg m²/s).
fn angular_momentum(s: &Solver) -> f64 {
    let f = s.frame();
    let mass = 1000.0 * (S as f64).powi(3);
    f.positions
        .iter()
        .zip(&f.velocities)
        .map(|(p, v)| {
            let r = *p - Vec3::new(0.08, 0.0, 0.08);
            (r.z * v.x - r.x * v.z) as f64 * mass
        })
        .sum()
}

/// A solver for `scene` whose initial bodies leave out the particles within half a spacing of
/// a solid (the bodies fill their boxes whatever stands in them).
fn around_solids(scene: &Scene) -> Solver {
    let mut frame = populate::initial_frame(scene).expect("bodies");
    let keep: Vec<bool> = (frame.positions.iter())
        .map(|&p| {
            scene
                .solids
                .iter()
                .all(|s| s.shape.signed_distance(p) > 0.5 * S)
        })
        .collect();
    let mut k = keep.iter();
    frame.positions.retain(|_| *k.next().unwrap_or(&false));
    let mut k = keep.iter();
    frame.velocities.retain(|_| *k.next().unwrap_or(&false));
    let mut k = keep.iter();
    frame.fluid_ids.retain(|_| *k.next().unwrap_or(&false));
    Solver::from_frame(scene, &frame).expect("solver")
}

/// Spins the stirrer of `stirrer(degrees per second)` one way and the other for half a second:
/// the liquid's angular momentum per frame (times the sense) for each.
fn spin_up(stirrer: impl Fn(f64) -> Scene) -> Vec<Vec<f64>> {
    let mut out = Vec::new();
    for sign in [1.0, -1.0] {
        let scene = stirrer(360.0 * sign);
        let mut s = around_solids(&scene);
        let mut l = Vec::new();
        for _ in 0..10 {
            s.advance_frame().expect("step");
            l.push(angular_momentum(&s) * sign);
        }
        // The liquid turning with the stirrer as one rigid body would hold ω Σ m r².
        let f = s.frame();
        let rigid: f64 = (f.positions.iter())
            .map(|p| (*p - Vec3::new(0.08, p.y, 0.08)).length_squared() as f64)
            .sum::<f64>()
            * 1000.0
            * (S as f64).powi(3)
            * std::f64::consts::TAU;
        let early = l[..5].iter().sum::<f64>() / 5.0;
        let late = l[5..].iter().sum::<f64>() / 5.0;
        eprintln!(
            "stirrer {sign:+}: L_y · sign per 0.05 s {:?}; mean of the first and second \
             quarter second {early:.2e}, {late:.2e} kg m²/s, {:.1} % of rigid rotation at the end",
            l.iter().map(|x| format!("{x:.2e}")).collect::<Vec<_>>(),
            100.0 * l[9] / rigid
        );
        // The stirrer's sense from the first frame on, and growing (the square pool's corners
        // make it uneven: measured, it rises to about 8e-4 kg m²/s by 0.2 s and levels off at
        // 6–7e-4, 1.15–1.2 times the first quarter second's mean and 3.2 times the first frame's).
        assert!(l.iter().all(|&x| x > 0.0), "{l:?}");
        assert!(late > 1.05 * early && l[9] > 2.0 * l[0], "{l:?}");
        out.push(l);
    }
    out
}

#[test]
fn a_spinning_stirrer_box_or_mesh_spins_the_liquid_up_its_way_alike() {
    // Each spins the liquid up its way (`spin_up` asserts the growth).
    let analytic = spin_up(stirrer_scene);
    let mesh = spin_up(mesh_stirrer_scene);
    for (m, a) in mesh.iter().zip(&analytic) {
        // The mesh's lining is not the box's lattice (it follows the faces in blocks), so the
        // drag differs somewhat, and frame by frame the square pool's corners make both uneven:
        // compared over the whole half second, measured 6 % and 14 % apart, the mesh ahead.
        let mean = |l: &[f64]| l.iter().sum::<f64>() / l.len() as f64;
        let gap = (mean(m) - mean(a)).abs() / mean(a);
        eprintln!(
            "mesh vs analytic stirrer over 0.5 s: {:.3e} vs {:.3e} kg m²/s",
            mean(m),
            mean(a)
        );
        assert!(gap < 0.25, "{gap}");
    }
}

/// Runs `scene` 237 steps straight, and 100 steps from a checkpoint taken at step 137: the two
/// end states and boundaries must be the same bytes.
fn resumes_to_the_same_bytes(scene: &Scene) {
    let mut a = around_solids(scene);
    for _ in 0..137 {
        a.step().expect("step");
    }
    let saved = a.state_bytes();
    for _ in 0..100 {
        a.step().expect("step");
    }
    let mut b = Solver::from_state_bytes(scene, &saved).expect("resume");
    for _ in 0..100 {
        b.step().expect("step");
    }
    assert_eq!(a.state_bytes(), b.state_bytes());
    assert_eq!(a.boundary_positions(), b.boundary_positions());
}

#[test]
fn a_run_resumed_in_the_middle_of_a_motion_is_the_same_bytes() {
    resumes_to_the_same_bytes(&stirrer_scene(180.0));
}

#[test]
fn a_run_resumed_in_the_middle_of_a_mesh_solid_motion_is_the_same_bytes() {
    resumes_to_the_same_bytes(&mesh_stirrer_scene(180.0));
}

/// A pool 0.3 × 0.08 × 0.08 m, water 6 cm deep, and a ball of radius 2.5 cm (`shape`, centred
/// at (0.07, 0.04, 0.04)) dragged 0.16 m along x through it over 0.4 s.
fn dragged_ball_scene(shape: Shape) -> Scene {
    let mut scene = water_scene(
        "fps = 50\ndomain = { min = [0, 0, 0], max = [0.3, 0.12, 0.08] }",
        r#"{ kind = "box", min = [0, 0, 0], max = [0.3, 0.06, 0.08] }"#,
        r#"
[[solids]]
shape = { kind = "sphere", center = [0.07, 0.04, 0.04], radius = 0.025 }
motion = [
    { t = 0.0 },
    { t = 0.4, translate = [0.16, 0, 0] },
]
"#,
    );
    scene.solids[0].shape = shape;
    scene.solids[0].pivot = Some(Vec3::new(0.07, 0.04, 0.04));
    scene
}

/// Drags the ball of `scene` through the pool; the shift of the liquid's centre along x from
/// the start (metres), and the deepest any particle was inside the ball at its pose (metres).
fn drag(scene: &Scene) -> (f64, f32) {
    let mut s = around_solids(scene);
    let centre = |s: &Solver| {
        let f = s.frame();
        f.positions.iter().map(|p| p.x as f64).sum::<f64>() / f.positions.len() as f64
    };
    let x0 = centre(&s);
    let mut deepest = 0f32;
    while s.time() < 0.4 - 1e-9 {
        s.advance_frame().expect("step");
        let shape = scene.solids[0].shape_at(s.time());
        for p in &s.frame().positions {
            deepest = deepest.max(-shape.signed_distance(*p));
        }
    }
    (centre(&s) - x0, deepest)
}

#[test]
fn no_particle_gets_inside_a_triangulated_ball_dragged_through_the_liquid() {
    let centre = Vec3::new(0.07, 0.04, 0.04);
    // 1280 triangles: the faces lie at most 0.4 mm inside the sphere.
    let (shift, deepest) = drag(&dragged_ball_scene(mesh_solid(
        "ball",
        icosphere(centre, 0.025, 3),
    )));
    eprintln!(
        "dragged mesh ball: liquid centre moved {shift:.3e} m; deepest inside {deepest:.2e} m"
    );
    // The ball displaces liquid to the left as it goes right.
    assert!(shift < -1e-3, "{shift}");
    assert!(
        deepest <= 1e-4,
        "a particle {deepest} m inside the moving mesh"
    );
}

#[test]
fn a_moving_scene_is_the_same_bytes_on_one_two_three_and_eight_threads() {
    let scene = stirrer_scene(360.0);
    let run = |threads: usize| {
        common::on_threads(threads, || {
            let mut s = around_solids(&scene);
            for _ in 0..60 {
                s.step().expect("step");
            }
            s.state_bytes()
        })
    };
    let one = run(1);
    for threads in [2, 3, 8] {
        assert!(run(threads) == one, "1 and {threads} threads differ");
    }
}
