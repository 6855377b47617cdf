//! Behaviour on small scenes: friction on a tilted plane, energy in a closed box, mirror
//! symmetry, honey against water, the spring store's size and loud failures.
mod common;

use glam::Vec3;
use liquidsim_sph::{SimError, Solver};

/// One particle on a plane tilted by 30° about z, friction μ (boundary particles off).
fn plane_scene(mu: f32, gravity: Vec3, velocity: Vec3) -> liquidsim_scene::Scene {
    let (s, c) = (30f32.to_radians().sin(), 30f32.to_radians().cos());
    common::scene(&format!(
        r#"
[simulation]
time_step = 0.001
fps = 50
gravity = [{}, {}, {}]
boundary_particles = false
domain = {{ min = [-2, -2, -1], max = [2, 2, 1] }}

[[fluids]]
name = "f"
spacing = 0.01
friction = 1.0

[[bodies]]
fluid = "f"
velocity = [{}, {}, {}]
shape = {{ kind = "box", min = [-0.005, -0.005, -0.005], max = [0.005, 0.005, 0.005] }}

[[solids]]
shape = {{ kind = "half_space", point = [0, 0, 0], normal = [{}, {c}, 0] }}
friction = {mu}
"#,
        gravity.x, gravity.y, gravity.z, velocity.x, velocity.y, velocity.z, -s
    ))
}

#[test]
fn friction_zero_slides_and_one_sticks() {
    let th = 30f32.to_radians();
    let n = Vec3::new(-th.sin(), th.cos(), 0.0);
    let t = Vec3::new(th.cos(), th.sin(), 0.0);
    let g = Vec3::new(0.0, -9.81, 0.0);
    // μ = 0 under gravity: frictionless slide, tangential speed g·sinθ·t.
    let mut s = Solver::new(&plane_scene(0.0, g, Vec3::ZERO)).expect("solver");
    for _ in 0..10 {
        s.advance_frame().expect("step");
    }
    let f = s.frame();
    let vt = f.velocities[0].dot(t);
    let expect = 9.81 * th.sin() * s.time() as f32;
    assert!(
        (vt.abs() - expect).abs() < 0.02 * expect,
        "slide {vt} vs {expect}"
    );
    assert!(f.velocities[0].dot(n).abs() < 1e-3);
    // μ = 0, gravity into the plane, tangential launch: the tangential speed is kept.
    let v0 = t * 0.5;
    let mut s = Solver::new(&plane_scene(0.0, -9.81 * n, v0)).expect("solver");
    for _ in 0..10 {
        s.advance_frame().expect("step");
    }
    let v = s.frame().velocities[0];
    assert!((v.dot(t) - 0.5).abs() < 1e-3, "tangential speed kept: {v}");
    // μ = 1 under gravity: sticks.
    let mut s = Solver::new(&plane_scene(1.0, g, Vec3::ZERO)).expect("solver");
    let p0 = s.frame().positions[0];
    for _ in 0..10 {
        s.advance_frame().expect("step");
    }
    let f = s.frame();
    assert!(
        (f.positions[0] - p0).length() < 1e-4,
        "moved {}",
        (f.positions[0] - p0).length()
    );
    assert!(f.velocities[0].length() < 1e-3);
}

fn energy(s: &Solver, g: f64) -> f64 {
    let st = s.stats();
    let f = s.frame();
    let m = 1000.0 * 0.01f64.powi(3);
    st.kinetic_energy + f.positions.iter().map(|p| m * g * p.y as f64).sum::<f64>()
}

#[test]
fn closed_box_at_rest_gains_no_energy() {
    let scene = common::rest_column(0.01, 0.1, 0.15, 0.06, true);
    let mut s = Solver::new(&scene).expect("solver");
    let e0 = energy(&s, 9.81);
    let mut ke_max = 0f64;
    for _ in 0..25 {
        s.advance_frame().expect("step");
        let e = energy(&s, 9.81);
        ke_max = ke_max.max(s.stats().kinetic_energy);
        assert!(
            e <= e0 + 1e-4 * e0.abs(),
            "energy grew: {e0} -> {e} at t = {}",
            s.time()
        );
    }
    assert!(
        ke_max < 0.02 * e0,
        "resting column stays calm: ke {ke_max} vs {e0}"
    );
}

#[test]
fn symmetric_scene_stays_mirror_symmetric() {
    let scene = common::scene(
        r#"
[simulation]
time_step = 0.0005
fps = 25
domain = { min = [-0.2, 0, 0], max = [0.2, 0.3, 0.06] }

[[fluids]]
name = "w"
spacing = 0.01
speed_of_sound = 20.0
quadratic_viscosity = 0.5

[[bodies]]
fluid = "w"
shape = { kind = "box", min = [-0.05, 0.02, 0], max = [0.05, 0.17, 0.06] }
"#,
    );
    let mut s = Solver::new(&scene).expect("solver");
    let h = s.interaction_radius();
    for _ in 0..25 {
        s.advance_frame().expect("step");
        let f = s.frame();
        let n = f.len() as f32;
        let mean_x: f32 = f.positions.iter().map(|p| p.x).sum::<f32>() / n;
        let (lo, hi) = f
            .positions
            .iter()
            .fold((f32::MAX, f32::MIN), |(a, b), p| (a.min(p.x), b.max(p.x)));
        let left = f.positions.iter().filter(|p| p.x < 0.0).count() as f32;
        assert!(mean_x.abs() < 0.1 * h, "t {}: mean x {mean_x}", s.time());
        assert!(
            (lo + hi).abs() < 2.0 * h,
            "t {}: extent {lo}..{hi}",
            s.time()
        );
        assert!(
            (left / n - 0.5).abs() < 0.03,
            "t {}: left share {}",
            s.time(),
            left / n
        );
    }
}

fn block_height(springs: bool) -> f32 {
    let fluid = if springs {
        // Honey: cohesive, very viscous, with plastic springs (as scenes/honey.toml).
        r#"pressure = "cohesive"
stiffness = 600.0
near_stiffness = 600.0
spring_stiffness = 100000.0
plasticity = 5.0
yield_ratio = 0.2
linear_viscosity = 20.0
quadratic_viscosity = 2.0"#
    } else {
        r#"pressure = "water"
speed_of_sound = 20.0
quadratic_viscosity = 0.5"#
    };
    let scene = common::scene(&format!(
        r#"
[simulation]
time_step = 0.0005
fps = 25
springs = {springs}
domain = {{ min = [-0.25, 0, -0.1], max = [0.25, 0.3, 0.1] }}

[[fluids]]
name = "f"
spacing = 0.01
{fluid}

[[bodies]]
fluid = "f"
shape = {{ kind = "box", min = [-0.04, 0.1, -0.04], max = [0.04, 0.18, 0.04] }}
"#
    ));
    let mut s = Solver::new(&scene).expect("solver");
    for _ in 0..25 {
        s.advance_frame().expect("step");
    }
    if springs {
        let n = s.particle_count();
        let k = s.springs().len();
        assert!(k > n, "honey makes springs: {k} for {n} particles");
        let bytes = s.springs().heap_bytes();
        assert!(bytes >= k * 8, "store holds its springs");
        assert!(
            bytes <= n * 24 + k * 8 * 3,
            "store is sparse: {bytes} B for {k} springs"
        );
    }
    let f = s.frame();
    let (lo, hi) = f
        .positions
        .iter()
        .fold((f32::MAX, f32::MIN), |(a, b), p| (a.min(p.y), b.max(p.y)));
    hi - lo
}

#[test]
fn honey_block_stays_taller_than_water() {
    let honey = block_height(true);
    let water = block_height(false);
    eprintln!("after 1 s: honey {honey} m, water {water} m");
    assert!(honey > 1.5 * water, "honey {honey} vs water {water}");
}

#[test]
fn too_large_a_step_fails_loudly() {
    let scene = common::scene(
        r#"
[simulation]
time_step = 0.02
fps = 25
domain = { min = [0, 0, 0], max = [0.2, 0.4, 0.06] }

[[fluids]]
name = "w"
spacing = 0.01
speed_of_sound = 40.0

[[bodies]]
fluid = "w"
shape = { kind = "box", min = [0, 0, 0], max = [0.1, 0.2, 0.06] }
"#,
    );
    let mut s = Solver::new(&scene).expect("solver");
    assert!(s.courant_number() > 1.1);
    let mut err = None;
    for _ in 0..25 {
        if let Err(e) = s.advance_frame() {
            err = Some(e);
            break;
        }
    }
    let e = err.expect("an unstable scene must fail");
    let msg = e.to_string();
    assert!(msg.contains("frame") && msg.contains("t = "), "{msg}");
    assert!(msg.contains("time step too large"), "{msg}");
    assert!(!matches!(e, SimError::Scene(_)));
}
