//! The kinematic viscosity (`docs/solver.md` §5.1) against the analytic decay of a viscous
//! flow: a Taylor–Green cell v = A·(sin(πx/L)·cos(πy/L), −cos(πx/L)·sin(πy/L), 0) fills a box of
//! side L with free-slip walls (the walls have no viscosity term, and the flow crosses none of
//! them), and its amplitude decays as e^(−2ν(π/L)²·t).
mod common;

use std::f32::consts::PI;

use glam::Vec3;
use liquidsim_sph::Solver;

const L: f32 = 0.2;

/// The Taylor–Green velocity of unit amplitude at `p`.
fn mode(p: Vec3) -> Vec3 {
    let (a, b) = (PI * p.x / L, PI * p.y / L);
    Vec3::new(a.sin() * b.cos(), -a.cos() * b.sin(), 0.0)
}

/// The decay rate (1/s) of the cell's amplitude over 0.2 s, for kinematic viscosity `nu`.
fn decay_rate(nu: f32) -> f64 {
    let scene = common::scene(&format!(
        r#"
[simulation]
time_step = 0.0005
fps = 100
gravity = [0.0, 0.0, 0.0]
domain = {{ min = [0, 0, 0], max = [{L}, {L}, 0.05] }}

[[fluids]]
name = "water"
spacing = 0.01
speed_of_sound = 10.0
kinematic_viscosity = {nu}

[[bodies]]
fluid = "water"
shape = {{ kind = "box", min = [0, 0, 0], max = [{L}, {L}, 0.05] }}
"#
    ));
    let mut frame = Solver::new(&scene).expect("scene").frame();
    for (v, &p) in frame.velocities.iter_mut().zip(&frame.positions) {
        *v = 0.02 * mode(p);
    }
    let mut s = Solver::from_frame(&scene, &frame).expect("scene");
    // Least-squares slope of ln(amplitude) against time, the amplitude being the projection of
    // the velocities on the mode at the particles' current places.
    let (mut n, mut st, mut sy, mut stt, mut sty) = (0f64, 0f64, 0f64, 0f64, 0f64);
    for k in 1..=20 {
        let t = 0.01 * k as f64;
        s.advance_to(t).expect("step");
        let f = s.frame();
        let (mut num, mut den) = (0f64, 0f64);
        for (v, &p) in f.velocities.iter().zip(&f.positions) {
            let m = mode(p);
            num += v.dot(m) as f64;
            den += m.length_squared() as f64;
        }
        let y = (num / den).ln();
        n += 1.0;
        st += t;
        sy += y;
        stt += t * t;
        sty += t * y;
    }
    -(n * sty - st * sy) / (n * stt - st * st)
}

#[test]
fn a_taylor_green_cell_decays_at_the_viscous_rate() {
    let nu = 0.01;
    let analytic = 2.0 * nu * (PI as f64 / L as f64).powi(2);
    let rate = decay_rate(nu as f32);
    let inviscid = decay_rate(0.0);
    eprintln!("decay rate {rate:.3} 1/s (analytic {analytic:.3}), without viscosity {inviscid:.3}");
    // The method's own damping (without viscosity) adds to the viscous rate.
    assert!(
        ((rate - inviscid) / analytic - 1.0).abs() < 0.15,
        "decay rate {rate:.3} 1/s, {inviscid:.3} without viscosity: the viscosity's share \
         should be 2ν(π/L)² = {analytic:.3}"
    );
    assert!(
        inviscid < 0.3 * analytic,
        "without viscosity the cell decays at {inviscid:.3} 1/s"
    );
}

/// The small dam break with a kinematic viscosity: the same bytes on 1, 2, 3 and 8 threads and
/// with the portable kernels as with the wide ones.
#[test]
fn a_viscous_dam_break_is_the_same_bytes_on_any_threads_and_kernels() {
    let mut scene = common::small_dam(false);
    scene.fluids[0].kinematic_viscosity = 0.01;
    let run = |threads: usize, wide: bool| {
        common::on_threads(threads, || {
            let mut s = Solver::new(&scene).expect("solver");
            s.set_wide_kernels(wide);
            for _ in 0..3 {
                s.advance_frame().expect("step");
            }
            s.state_bytes()
        })
    };
    let one = run(1, true);
    for threads in [2, 3, 8] {
        assert!(run(threads, true) == one, "1 and {threads} threads differ");
    }
    assert!(
        run(2, false) == one,
        "the portable kernels differ from the wide ones"
    );
}
