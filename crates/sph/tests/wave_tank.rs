//! The bundled wave tank (`scenes/wave_tank.toml`) over its first 0.76 s: the paddle's push makes
//! one steep wave that rises well above the still surface over the mesh reef and overturns
//! there, no particle gets inside the reef or the paddle, and once the paddle stops the water
//! loses mechanical energy as the crest breaks.
use std::path::Path;

use glam::Vec3;
use liquidsim_scene::Scene;
use liquidsim_sph::Solver;

/// The still water's surface, metres (the body's top).
const STILL: f32 = 0.165;
/// The reef's top, metres.
const REEF_TOP: f32 = 0.14;
/// The reef's extent along x, metres (the flat torus: centre -0.2, outer radius 0.1375).
const REEF_X: (f32, f32) = (-0.34, -0.06);

/// The bundled scene with the water's spacing 2 cm instead of 1.5 cm (0.42 times the particles,
/// so the test stays cheap).
fn scene() -> Scene {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes/wave_tank.toml");
    let mut scene = liquidsim_scene::load_scene(&path).unwrap_or_else(|e| panic!("{e}"));
    scene.fluids[0].spacing = 0.02;
    scene
}

/// Over the reef, in the middle third of the tank's width: the largest air gap (metres) with
/// liquid on the reef's top (or above it) below it and five particles or more above it, in any
/// column 1 cm wide. A crest that overturns leaves such a gap under its lip.
fn overhang(positions: &[Vec3]) -> f32 {
    let mut widest = 0f32;
    let mut x = REEF_X.0;
    while x < REEF_X.1 {
        let mut ys: Vec<f32> = (positions.iter())
            .filter(|p| p.z.abs() < 0.05 && p.x >= x && p.x < x + 0.01)
            .map(|p| p.y)
            .collect();
        ys.sort_by(f32::total_cmp);
        for (i, w) in ys.windows(2).enumerate() {
            if w[0] >= REEF_TOP - 0.01 && ys.len() - 1 - i >= 5 {
                widest = widest.max(w[1] - w[0]);
            }
        }
        x += 0.01;
    }
    widest
}

#[test]
fn the_paddle_s_wave_rises_and_overturns_over_the_reef_and_nothing_enters_a_solid() {
    let scene = scene();
    let mut s = Solver::new(&scene).expect("solver");
    let mass = 1000.0 * f64::from(scene.fluids[0].spacing).powi(3);
    let energy = |s: &Solver| {
        let potential: f64 = (s.frame().positions.iter())
            .map(|p| mass * 9.81 * f64::from(p.y))
            .sum();
        s.stats().kinetic_energy + potential
    };
    let e0 = energy(&s);
    let (paddle, reef) = (&scene.solids[0], &scene.solids[2]);
    let (mut crest, mut widest, mut deepest) = (0f32, 0f32, 0f32);
    let mut after_push = 0f64;
    while s.time() < 0.76 - 1e-9 {
        s.advance_frame().expect("step");
        let t = s.time();
        let f = s.frame();
        let paddle_at = paddle.shape_at(t);
        for p in &f.positions {
            deepest = deepest
                .max(-reef.shape.signed_distance(*p))
                .max(-paddle_at.signed_distance(*p));
        }
        // The crest: the tenth highest particle over the reef (not a drop of spray).
        let mut over: Vec<f32> = (f.positions.iter())
            .filter(|p| (REEF_X.0..REEF_X.1).contains(&p.x))
            .map(|p| p.y)
            .collect();
        over.sort_by(|a, b| b.total_cmp(a));
        if let Some(&y) = over.get(9) {
            crest = crest.max(y);
        }
        widest = widest.max(overhang(&f.positions));
        if (t - 0.52).abs() < 1e-6 {
            after_push = energy(&s) - e0;
        }
    }
    let end = energy(&s) - e0;
    eprintln!(
        "wave tank: crest over the reef {crest:.3} m ({:.1} cm above the still surface), widest \
         air gap under it {:.1} cm, deepest in a solid {deepest:.1e} m; mechanical energy \
         gained {after_push:.3} J at 0.52 s, {end:.3} J at 0.76 s",
        100.0 * (crest - STILL),
        100.0 * widest
    );
    assert!(crest - STILL > 0.08, "crest {crest}");
    assert!(
        widest > 0.02,
        "no crest overturns over the reef: widest gap {widest}"
    );
    assert!(deepest <= 1e-4, "a particle {deepest} m inside a solid");
    assert!(
        after_push > 0.0 && end < 0.95 * after_push,
        "{after_push} J, then {end} J"
    );
}
