//! Thin plates: particles on opposite sides of a plate thinner than h neither interact nor see
//! each other's boundary particles, and none passes through.

mod common;

use liquidsim_sph::Solver;

/// A box split at x = 0.1 m by a vertical plate 4 mm thick (h = 2 cm); water on the left,
/// optionally a shallower pool on the right.
fn split(right: bool) -> liquidsim_scene::Scene {
    let right_body = if right {
        r#"
[[bodies]]
fluid = "w"
shape = { kind = "box", min = [0.105, 0, 0], max = [0.2, 0.06, 0.05] }
"#
    } else {
        ""
    };
    common::scene(&format!(
        r#"
[simulation]
time_step = 0.0005
fps = 50
domain = {{ min = [0, 0, 0], max = [0.2, 0.2, 0.05] }}

[[fluids]]
name = "w"
spacing = 0.01
speed_of_sound = 20.0
quadratic_viscosity = 0.5
linear_viscosity = 0.2

[[bodies]]
fluid = "w"
shape = {{ kind = "box", min = [0, 0, 0], max = [0.095, 0.12, 0.05] }}
{right_body}
[[solids]]
shape = {{ kind = "plate", center = [0.1, 0.1, 0.025], u = [0, 0.1, 0], v = [0, 0, 0.025], thickness = 0.004 }}
"#
    ))
}

#[test]
fn nothing_crosses_a_plate_thinner_than_h() {
    let scene = split(true);
    let mut s = Solver::new(&scene).expect("solver");
    let left = 9 * 12 * 5;
    assert_eq!(s.particle_count(), left + 9 * 6 * 5);
    for k in 1..=20 {
        s.advance_to(0.1 * k as f64).expect("simulates");
        let f = s.frame();
        let crossed = f
            .positions
            .iter()
            .enumerate()
            .filter(|(i, p)| (*i < left) != (p.x < 0.1))
            .count();
        assert_eq!(
            crossed,
            0,
            "t = {:.1} s: {crossed} particles crossed",
            0.1 * k as f64
        );
    }
}

#[test]
fn a_particle_beside_the_plate_has_its_own_sides_density() {
    let (both, alone) = (split(true), split(false));
    let mut a = Solver::new(&both).expect("solver");
    let mut b = Solver::new(&alone).expect("solver");
    // Left particles within h of the plate, away from the walls' lining, whose boundary
    // particles beside the plate's edges see both sides.
    let f = b.frame();
    let beside: Vec<usize> = (0..f.len())
        .filter(|&i| {
            let p = f.positions[i];
            p.x > 0.08 && p.y > 0.04 && p.z > 0.015 && p.z < 0.035
        })
        .collect();
    assert!(beside.len() >= 10, "{}", beside.len());
    // After the first step the sides have met only through the walls' lining at the plate's
    // edges, which sees both: they drift apart slowly, far less than a plate that let them
    // count each other would make them.
    for (t, tol) in [(0.0005, 0.0), (0.05, 0.02)] {
        a.advance_to(t).expect("simulates");
        b.advance_to(t).expect("simulates");
        let (ra, rb) = (a.densities(), b.densities());
        let worst = beside
            .iter()
            .map(|&i| (ra[i] / rb[i] - 1.0).abs())
            .fold(0f32, f32::max);
        // Counted through the plate, a right neighbour 1 cm away would add (1 − 0.5)² = 0.25
        // to a density of 2.67: a 9 % error.
        eprintln!("t = {t} s: largest density difference beside the plate {worst:.2e}");
        assert!(worst <= tol, "t = {t} s: {worst}");
    }
}
