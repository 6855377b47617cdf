//! The step's phases one at a time on tiny hand-made states: two particles, or one particle and
//! a wall, each phase called on its own with the state it expects.

use std::path::Path;

use glam::Vec3;
use liquidsim_scene::{ParticleFrame, parse_scene};

use super::Solver;

const DT: f32 = 1e-3;

/// A solver of `particles` (position, velocity) of fluid 0 in a scene without boundary
/// particles; `fluid` and `extra` are appended to the fluid's and the scene's TOML.
fn solver(fluid: &str, extra: &str, particles: &[(Vec3, Vec3)]) -> Solver {
    solver_in("boundary_particles = false", fluid, extra, particles)
}

/// [`solver`] with `simulation` added to the simulation table.
fn solver_in(simulation: &str, fluid: &str, extra: &str, particles: &[(Vec3, Vec3)]) -> Solver {
    let text = format!(
        r#"
[simulation]
time_step = 0.001
fps = 50
gravity = [0, -9.81, 0]
{simulation}
domain = {{ min = [-1, -1, -1], max = [1, 1, 1] }}

[[fluids]]
name = "water"
spacing = 0.01
{fluid}
{extra}
"#
    );
    let scene = parse_scene(&text, Path::new("phases.toml")).expect("the test scene parses");
    let frame = ParticleFrame {
        frame: 0,
        time: 0.0,
        positions: particles.iter().map(|p| p.0).collect(),
        velocities: particles.iter().map(|p| p.1).collect(),
        fluid_ids: vec![0; particles.len()],
    };
    Solver::from_frame(&scene, &frame).expect("the test solver builds")
}

/// Positions and velocities in id order.
fn state(s: &Solver) -> (Vec<Vec3>, Vec<Vec3>) {
    let f = s.frame();
    (f.positions, f.velocities)
}

fn close(a: Vec3, b: Vec3, tol: f32) -> bool {
    (a - b).abs().max_element() <= tol
}

#[test]
fn gravity_adds_g_dt_to_every_velocity_and_nothing_else() {
    let mut s = solver(
        "",
        "",
        &[(Vec3::ZERO, Vec3::X), (Vec3::Y * 0.5, Vec3::ZERO)],
    );
    let (x0, _) = state(&s);
    s.apply_gravity(DT);
    let (x, v) = state(&s);
    assert_eq!(x, x0);
    let dv = -9.81 * DT;
    assert!(close(v[0], Vec3::new(1.0, dv, 0.0), 1e-7), "{:?}", v[0]);
    assert!(close(v[1], Vec3::new(0.0, dv, 0.0), 1e-7), "{:?}", v[1]);
}

#[test]
fn prediction_moves_by_v_dt_and_remembers_the_start() {
    let v = Vec3::new(1.0, -2.0, 0.5);
    let mut s = solver("", "", &[(Vec3::splat(0.1), v)]);
    s.advance_positions(DT);
    let (x, vel) = state(&s);
    assert!(close(x[0], Vec3::splat(0.1) + v * DT, 1e-7), "{:?}", x[0]);
    assert_eq!(vel[0], v);
    assert_eq!(Vec3::from(s.p.prev[0]), Vec3::splat(0.1));
}

/// Two particles h/2 apart on the x axis, approaching (or receding) at 2 m/s.
fn viscous_pair(approach: bool) -> Solver {
    let u = if approach { 1.0 } else { -1.0 };
    let h = 0.02;
    solver(
        "linear_viscosity = 200\nquadratic_viscosity = 5",
        "",
        &[
            (Vec3::new(0.0, 0.0, 0.0), Vec3::new(u, 0.3, 0.0)),
            (Vec3::new(0.5 * h, 0.0, 0.0), Vec3::new(-u, 0.3, 0.0)),
        ],
    )
}

#[test]
fn viscosity_impulse_is_symmetric_conserves_momentum_and_slows_the_approach() {
    let mut s = viscous_pair(true);
    s.neighbour_search(DT);
    s.viscosity_impulses(DT);
    let (_, v) = state(&s);
    // Momentum: the impulse is equal and opposite (equal masses).
    assert!(close(v[0] + v[1], Vec3::new(0.0, 0.6, 0.0), 1e-6), "{v:?}");
    // Symmetric, along the line of centres only.
    assert!((v[0].x + v[1].x).abs() < 1e-6, "{v:?}");
    assert_eq!((v[0].y, v[0].z), (0.3, 0.0));
    // Slower approach, not reversed: Clavet's impulse takes away part of the inward speed
    // (I = dt (1 − q)(σ u + β u²), here a fraction well below one).
    let u = v[0].x - v[1].x;
    assert!(u > 0.0 && u < 2.0 - 1e-3, "relative speed {u}");
    let q = 0.5f32;
    let expected = 2.0 - 2.0 * DT * (1.0 - q) * (200.0 * 2.0 + 5.0 * 4.0) * 0.5;
    assert!((u - expected).abs() < 1e-4, "{u} vs {expected}");
}

#[test]
fn viscosity_leaves_a_receding_pair_alone() {
    let mut s = viscous_pair(false);
    let (_, v0) = state(&s);
    s.neighbour_search(DT);
    s.viscosity_impulses(DT);
    let (_, v) = state(&s);
    assert_eq!(v, v0);
}

#[test]
fn relaxation_pushes_two_close_particles_apart_symmetrically() {
    // A rest density far below the pair's density: the pair is compressed.
    let a = Vec3::new(0.1, 0.2, 0.3);
    let b = a + Vec3::new(0.003, 0.004, 0.0);
    let mut s = solver(
        "rest_density = 0.1",
        "",
        &[(a, Vec3::ZERO), (b, Vec3::ZERO)],
    );
    s.neighbour_search(DT);
    s.advance_positions(DT);
    s.relaxation(DT);
    let (x, _) = state(&s);
    let (da, db) = (x[0] - a, x[1] - b);
    let dir = (b - a).normalize();
    // Apart along the line of centres, by equal and opposite displacements.
    assert!(da.dot(dir) < -1e-9 && db.dot(dir) > 1e-9, "{da:?} {db:?}");
    // (To the rounding of positions near 0.3 m, 3·10⁻⁸ m.)
    assert!(close(da + db, Vec3::ZERO, 1e-7), "{da:?} {db:?}");
    assert!(close(da.normalize(), -dir, 1e-5), "{da:?}");
    assert!((x[1] - x[0]).length() > (b - a).length());
}

#[test]
fn relaxation_leaves_a_pair_below_rest_density_in_water_alone() {
    let a = Vec3::new(0.1, 0.2, 0.3);
    let b = a + Vec3::new(0.015, 0.0, 0.0);
    let mut s = solver("", "", &[(a, Vec3::ZERO), (b, Vec3::ZERO)]);
    s.neighbour_search(DT);
    s.advance_positions(DT);
    s.relaxation(DT);
    let (x, _) = state(&s);
    assert_eq!(x, vec![a, b]);
}

#[test]
fn collision_with_a_half_space_moves_the_particle_out_along_the_normal() {
    let n = Vec3::new(0.0, 0.6, 0.8);
    let floor = format!(
        "[[solids]]\nshape = {{ kind = \"half_space\", point = [0, 0, 0], normal = [{}, {}, {}] }}",
        n.x, n.y, n.z
    );
    // Started on the surface, ended 2 mm inside it: v = (x − x_prev)/dt points into the solid.
    let start = Vec3::new(0.3, 0.0, 0.0);
    let mut s = solver("friction = 0", &floor, &[(start, Vec3::ZERO)]);
    s.advance_positions(DT);
    let inside = start - n * 0.002 + Vec3::X * 0.001;
    s.p.pos[0] = inside.into();
    let escaped = s.velocities_and_collisions(DT);
    assert_eq!(escaped, 0);
    let (x, v) = state(&s);
    // Out by the depth along n, the tangential part kept (no friction).
    assert!(close(x[0], start + Vec3::X * 0.001, 1e-6), "{:?}", x[0]);
    assert!(v[0].dot(n).abs() < 1e-4, "{:?}", v[0]);
    assert!(close(v[0], Vec3::X * (0.001 / DT), 1e-3), "{:?}", v[0]);
}

#[test]
fn a_sticky_wall_stops_the_tangential_slide() {
    let floor = "[[solids]]\nfriction = 1\nshape = { kind = \"half_space\", point = [0, 0, 0], normal = [0, 1, 0] }";
    let start = Vec3::new(0.3, 0.0, 0.0);
    let mut s = solver("friction = 1", floor, &[(start, Vec3::ZERO)]);
    s.advance_positions(DT);
    s.p.pos[0] = (start + Vec3::new(0.001, -0.002, 0.0)).into();
    s.velocities_and_collisions(DT);
    let (x, v) = state(&s);
    assert!(close(x[0], start, 1e-6), "{:?}", x[0]);
    assert!(close(v[0], Vec3::ZERO, 1e-3), "{:?}", v[0]);
}

#[test]
fn a_compressed_spring_pushes_the_pair_apart_symmetrically() {
    // A spring is made between neighbours at rest length h, and plasticity moves its rest
    // length towards the pair's distance in the same step; still longer than the distance, it
    // pushes the two apart, equal and opposite.
    let a = Vec3::new(0.0, 0.1, 0.0);
    let b = a + Vec3::new(0.01, 0.0, 0.0);
    let mut s = solver(
        "spring_stiffness = 5000\nplasticity = 1000",
        "",
        &[(a, Vec3::ZERO), (b, Vec3::ZERO)],
    );
    s.use_springs = true;
    s.neighbour_search(DT);
    s.advance_positions(DT);
    s.springs_step(DT);
    let (x, _) = state(&s);
    let (da, db) = (x[0] - a, x[1] - b);
    assert!(da.x < 0.0 && db.x > 0.0, "{da:?} {db:?}");
    assert!(close(da + db, Vec3::ZERO, 1e-9), "{da:?} {db:?}");
    assert_eq!(s.springs().lists().iter().map(Vec::len).sum::<usize>(), 1);
}

#[test]
fn a_moving_wall_drags_the_fluid_by_viscosity_and_a_fixed_one_does_not() {
    // A particle above a box lined with boundary particles (one particle of its top layer
    // 1.6 spacings below it, within h); the box moves up at 1 m/s (or stays), placed where the first step ends.
    let run = |motion: &str| {
        let solid = format!(
            "[[solids]]\nshape = {{ kind = \"box\", min = [-0.1, -0.2, -0.1], max = [0.1, 0, 0.1] \
             }}\n{motion}"
        );
        let mut s = solver_in(
            "wall_boundary_particles = false",
            "linear_viscosity = 100\nquadratic_viscosity = 1",
            &solid,
            &[(Vec3::new(0.005, 0.012, 0.005), Vec3::ZERO)],
        );
        s.place_solids(f64::from(DT));
        s.neighbour_search(DT);
        s.viscosity_impulses(DT);
        state(&s).1[0]
    };
    let moving = run("motion = [{ t = 0 }, { t = 1, translate = [0, 1, 0] }]");
    let fixed = run("");
    assert!(moving.y > 1e-3 && moving.y < 1.0, "{moving:?}");
    // Mostly along the wall's motion (the lattice around the particle is nearly symmetric).
    assert!(
        moving.x.abs().max(moving.z.abs()) < 0.01 * moving.y,
        "{moving:?}"
    );
    assert_eq!(fixed, Vec3::ZERO);
}
