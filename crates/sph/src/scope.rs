//! What a scene may ask of the solver: the settings it refuses ([`problems`]) and those it
//! accepts but does not carry out ([`warnings`]). `check` and `simulate` both ask here, so they
//! never disagree.

use liquidsim_scene::Scene;

pub use crate::emit::Problem;

/// Settings the solver cannot run as written, each naming its key.
pub fn problems(scene: &Scene) -> Vec<Problem> {
    let mut out: Vec<Problem> = scene
        .fluids
        .iter()
        .enumerate()
        .filter_map(|(i, f)| crate::params::FluidParams::from_fluid(f, i).err())
        .map(|e| match e.split_once(": ") {
            Some((key, message)) => Problem {
                key: key.into(),
                message: message.into(),
            },
            None => Problem {
                key: "fluids".into(),
                message: e,
            },
        })
        .collect();
    out.extend(crate::emit::problems(scene));
    out.extend(crate::moving::problems(scene));
    out.extend(
        crate::boundary::lining_problems(scene)
            .into_iter()
            .map(|(key, message)| Problem { key, message }),
    );
    out
}

/// Settings that validate but are not simulated, each as a sentence naming the keys (none
/// today: every setting of the scene schema is simulated).
pub fn warnings(_scene: &Scene) -> Vec<String> {
    Vec::new()
}

/// Fluid particles the run will hold at simulated time `t`: the bodies present at the start,
/// those inserted by then, and what the emitters' schedules bring (the most it can be: a
/// blocked nozzle lags, and a later body leaves out where fluid is already there).
pub fn particles_at(scene: &Scene, t: f64) -> u64 {
    let bodies: u64 = scene
        .bodies
        .iter()
        .filter(|b| b.insert_at <= t)
        .filter_map(|b| {
            let f = scene.fluid_index(&b.fluid)?;
            let n = liquidsim_scene::populate::body_particle_count(b, scene.fluids[f].spacing);
            // Validation refuses a body whose file cannot be read; none is counted here.
            n.ok().map(|n| n as u64)
        })
        .sum();
    bodies + crate::emit::scheduled_particles(scene, t)
}
