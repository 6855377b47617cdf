//! The bundled scenes build, keep their particles (those present plus what their emitters'
//! schedules bring), and push no particle through a wall over their first frames (release mode; the full runs are `liquidsim simulate`'s job).
//!
//! "Inside the domain" cannot fail — the collision clamps every position onto the box — so the
//! walls are tested where they can leak. A particle that crosses a domain wall in a step is
//! clamped onto the wall's plane (with lined walls, onto a plane half a boundary spacing inside
//! it, `docs/solver.md` §7.1, so there the bound below holds by construction), and one that
//! enters a solid is moved exactly onto its surface: the boundary particles are meant to keep the liquid from ever getting there (about
//! a quarter of a spacing off, measured). So after every step no particle of a water-regime
//! scene may be closer than `GAP` spacings to a domain wall or a solid. A cohesive fluid's
//! unclamped pressure draws it onto the boundary particles, so a sticky fluid does come to rest
//! on a surface (1.1 % of the honey drop at most, measured): there the bound is `COHESIVE_TOUCHING`.
use std::path::Path;

use liquidsim_sph::Solver;

/// The closest a particle may come to a wall or a solid's surface, in spacings (the bundled
/// scenes keep at least 0.06: the honey drop on its plate; the others 0.2 and more).
const GAP: f32 = 0.02;
/// The largest fraction of a cohesive scene's particles that may lie on a wall or solid.
const COHESIVE_TOUCHING: f64 = 0.02;
/// The same for a soft fluid (speed of sound below `SOFT` m/s) filling a box to its walls: its
/// lining holds it less firmly. `four_layers` (9.5 m/s, so that its stack can turn over) has at
/// most 99 of its 6 000 particles on a wall in its first two frames (measured), and up to 207
/// at 0.2 s while its light fluid lies at the bottom under the three heavier ones (the same box
/// with one fluid at 8 m/s: at most 18 in its first 0.2 s); settled, at most 9.
const SOFT_TOUCHING: f64 = 0.02;
/// Below this speed of sound (m/s) a fluid counts as soft for the wall check.
const SOFT: f32 = 10.0;

fn check(name: &str, frames: u64) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenes")
        .join(name);
    let scene = liquidsim_scene::load_scene(&path).unwrap_or_else(|e| panic!("{e}"));
    let mut s = Solver::new(&scene).unwrap_or_else(|e| panic!("{name}: {e}"));
    let n = s.particle_count();
    // The count the bodies present at the start have, derived from the scene, not the solver.
    let bodies: usize = scene
        .bodies
        .iter()
        .filter(|b| b.insert_at <= 0.0)
        .map(|b| {
            let f = scene.fluid_index(&b.fluid).expect("validated");
            liquidsim_scene::populate::body_particle_count(b, scene.fluids[f].spacing)
                .expect("validated")
        })
        .sum();
    assert_eq!(n, bodies, "{name}: particles at the start");
    let dom = scene.simulation.domain;
    let spacing = scene.min_spacing().expect("a fluid");
    let end = frames as f64 / scene.simulation.fps;
    let mut closest = f32::INFINITY;
    let mut worst_touching = 0usize;
    while s.time() < end - 1e-9 {
        s.step().unwrap_or_else(|e| panic!("{name}: {e}"));
        let f = s.frame();
        let mut touching = 0usize;
        for &p in &f.positions {
            let wall = (p - dom.min).min_element().min((dom.max - p).min_element());
            let solid = scene
                .solids
                .iter()
                .map(|sol| sol.shape.signed_distance(p))
                .fold(f32::INFINITY, f32::min);
            let gap = wall.min(solid) / spacing;
            if gap < GAP {
                touching += 1;
            } else {
                closest = closest.min(gap);
            }
        }
        worst_touching = worst_touching.max(touching);
        let cohesive = scene
            .fluids
            .iter()
            .any(|f| f.pressure == liquidsim_scene::PressureModel::Cohesive);
        let soft = scene
            .fluids
            .iter()
            .any(|f| f.speed_of_sound.is_some_and(|c| c < SOFT));
        let allowed = if cohesive {
            (COHESIVE_TOUCHING * n as f64) as usize
        } else if soft {
            (SOFT_TOUCHING * n as f64) as usize
        } else {
            0
        };
        assert!(
            touching <= allowed,
            "{name}, t = {:.4} s: {touching} particles lie on a wall or solid (closer than {GAP} \
             spacings; at most {allowed} may): they were pushed through the boundary and put \
             back by the collision",
            s.time()
        );
        // Nothing vanishes; what arrives is what the schedules say (the scene's, not the
        // solver's count).
        assert_eq!(
            s.particle_count() as u64,
            liquidsim_sph::scope::particles_at(&scene, s.time()),
            "{name}: particle count"
        );
    }
    eprintln!(
        "{name}: closest approach to a wall or solid {closest:.3} spacings; at most \
         {worst_touching} particles on one"
    );
    let st = s.stats();
    assert!(
        st.mean_density_error < 0.03,
        "{name}: density error {}",
        st.mean_density_error
    );
}

#[test]
fn dam_break() {
    check("dam_break.toml", 2);
}

#[test]
fn water_surface() {
    check("water_surface.toml", 3);
}

#[test]
fn honey() {
    check("honey.toml", 6);
}

#[test]
fn splishsplash_dam_break() {
    check("splishsplash_dam_break.toml", 1);
}

#[test]
fn green_blob() {
    check("green_blob.toml", 2);
}

#[test]
fn red_fountain() {
    check("red_fountain.toml", 2);
}

#[test]
fn four_layers() {
    check("four_layers.toml", 2);
}

/// The wall check can fail: without boundary particles the walls hold the liquid only by the
/// collision, and the dam-break column, pressed onto the floor, is found on it within 0.2 s.
#[test]
fn without_boundary_particles_the_liquid_lands_on_the_wall() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes/dam_break.toml");
    let text = std::fs::read_to_string(&path).expect("dam_break.toml");
    let text = text
        .replace(
            "adaptive_step = true",
            "adaptive_step = true\nboundary_particles = false",
        )
        .replace("spacing = 0.01", "spacing = 0.02");
    let scene = liquidsim_scene::parse_scene(&text, &path).unwrap_or_else(|e| panic!("{e}"));
    let mut s = Solver::new(&scene).unwrap_or_else(|e| panic!("{e}"));
    let floor = scene.simulation.domain.min.y;
    let mut on_floor = 0;
    while s.time() < 0.2 && on_floor == 0 {
        s.step().unwrap_or_else(|e| panic!("{e}"));
        on_floor = s
            .frame()
            .positions
            .iter()
            .filter(|p| (p.y - floor) < GAP * 0.02)
            .count();
    }
    assert!(
        on_floor > 0,
        "no particle reached the floor without boundary particles"
    );
}
