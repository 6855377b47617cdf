//! Live control of a running solver (`liquidsim view --live`): new values of the scene's
//! tunable settings taken at the next step, and the step-by-step form of
//! [`Solver::advance_frame`] that lets a caller pause, single-step or apply a change between
//! any two steps.
//!
//! A change is given as a whole new scene (the old one with some values edited, validated by
//! the caller as any scene is), so the solver derives its parameters exactly as
//! [`Solver::new`] would: a solver retuned at step N and a solver built from a checkpoint of
//! step N with the new scene take the same next step, byte for byte. That is what makes a live
//! run replayable from its recorded changes (`docs/live.md`).
//!
//! Tunable: every fluid's stiffnesses, viscosities, springs' constants, surface tension,
//! adhesion, friction, mass, diffusibility, repulsion and pressure regime; the simulation's
//! gravity, time step and its rule, wall friction; each solid's friction; the emitters'
//! settings (position, direction, speed, rate, schedule, sweep); bodies added at the end of
//! `bodies` that arrive later. Everything that fixes the particles' lattice or the boundary
//! (spacings, interaction radii, the domain, solids' shapes, fps, the solver switches, seed) is
//! [`Fixed`](crate::Fixed): changing it needs a new run.

use liquidsim_scene::Scene;

use super::Solver;
use crate::boundary::DEFAULT_BOUNDARY_SPACING;
use crate::error::SimError;
use crate::pairs::PairTable;
use crate::params::FluidParams;
use crate::tension::Tension;
use crate::timestep::{self, StepRule};

/// A setting a live change may not touch, with the key path it lives at.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{key} cannot change while the solver runs ({reason}); start a new run to change it")]
pub struct Fixed {
    /// The key path, e.g. `fluids[0].spacing`.
    pub key: String,
    /// What depends on it.
    pub reason: &'static str,
}

/// The first setting of `new` that differs from `old` and that a running solver cannot take.
pub fn fixed_change(old: &Scene, new: &Scene) -> Option<Fixed> {
    let fixed = |key: String, reason| Some(Fixed { key, reason });
    if old.fluids.len() != new.fluids.len() {
        return fixed("fluids".into(), "the particles' fluid ids");
    }
    for (i, (a, b)) in old.fluids.iter().zip(&new.fluids).enumerate() {
        if a.name != b.name {
            return fixed(format!("fluids[{i}].name"), "bodies and emitters name it");
        }
        if a.spacing != b.spacing || a.h() != b.h() {
            return fixed(
                format!("fluids[{i}].spacing"),
                "the lattice, the interaction radius and the boundary",
            );
        }
        if a.rest_density != b.rest_density {
            return fixed(
                format!("fluids[{i}].rest_density"),
                "the relaxation's stored densities",
            );
        }
    }
    let (sa, sb) = (&old.simulation, &new.simulation);
    let switches = [
        ("fps", sa.fps == sb.fps, "the output frames"),
        (
            "domain",
            sa.domain == sb.domain,
            "the walls' boundary particles",
        ),
        ("springs", sa.springs == sb.springs, "the spring store"),
        (
            "density_relaxation",
            sa.density_relaxation == sb.density_relaxation,
            "the step's phases",
        ),
        (
            "viscosity",
            sa.viscosity == sb.viscosity,
            "the step's phases",
        ),
        (
            "boundary_particles",
            sa.boundary_particles == sb.boundary_particles
                && sa.wall_boundary_particles == sb.wall_boundary_particles
                && sa.boundary_spacing == sb.boundary_spacing,
            "the boundary particles",
        ),
        ("seed", sa.seed == sb.seed, "the random stream"),
    ];
    if let Some((key, _, reason)) = switches.iter().find(|s| !s.1) {
        return fixed(format!("simulation.{key}"), reason);
    }
    if old.solids.len() != new.solids.len() {
        return fixed("solids".into(), "the boundary particles");
    }
    for (i, (a, b)) in old.solids.iter().zip(&new.solids).enumerate() {
        if a.shape != b.shape || a.boundary_particles != b.boundary_particles {
            return fixed(format!("solids[{i}].shape"), "the boundary particles");
        }
        if a.motion != b.motion || a.spin != b.spin || a.pivot != b.pivot {
            return fixed(
                format!("solids[{i}].motion"),
                "the boundary particles' path",
            );
        }
    }
    if old.emitters.len() != new.emitters.len() {
        return fixed("emitters".into(), "the particles each has created");
    }
    for (i, (a, b)) in old.emitters.iter().zip(&new.emitters).enumerate() {
        if a.fluid != b.fluid {
            return fixed(format!("emitters[{i}].fluid"), "the particles it created");
        }
    }
    if new.bodies.len() < old.bodies.len() || old.bodies[..] != new.bodies[..old.bodies.len()] {
        return fixed(
            "bodies".into(),
            "the particles already there (a body may only be added, to arrive later)",
        );
    }
    if let Some(k) = (old.bodies.len()..new.bodies.len()).find(|&k| new.bodies[k].insert_at <= 0.0)
    {
        return fixed(
            format!("bodies[{k}].insert_at"),
            "a body added to a running solver must arrive later (insert_at > 0)",
        );
    }
    None
}

impl Solver {
    /// Takes the tunable settings of `scene` (module docs) from the next step on; `scene` is the
    /// solver's scene with some values changed, validated as any scene. Refuses a change of a
    /// setting the solver cannot take while running ([`Fixed`]), leaving the solver as it was.
    pub fn retune(&mut self, old: &Scene, scene: &Scene) -> Result<(), SimError> {
        if let Some(f) = fixed_change(old, scene) {
            return Err(SimError::Scene(f.to_string()));
        }
        let fluids = scene
            .fluids
            .iter()
            .enumerate()
            .map(|(i, f)| FluidParams::from_fluid(f, i))
            .collect::<Result<Vec<_>, _>>()
            .map_err(SimError::Scene)?;
        if let Some(p) = crate::emit::problems(scene).first() {
            return Err(SimError::Scene(format!("{}: {}", p.key, p.message)));
        }
        let sim = &scene.simulation;
        let base_dt = sim.base_time_step();
        if !(base_dt > 0.0 && base_dt.is_finite()) {
            return Err(SimError::Scene(format!(
                "time step {base_dt} s must be positive"
            )));
        }
        let pairs = PairTable::new(&fluids);
        let min_s = fluids.iter().map(|f| f.spacing).fold(f32::MAX, f32::min);
        let bs = min_s * sim.boundary_spacing.unwrap_or(DEFAULT_BOUNDARY_SPACING);
        self.tension
            .retune(Tension::new(&fluids, &pairs, self.h, bs));
        // Per-particle masses and the boundary's nearest-fluid masses exist only for a
        // non-trivial pair table (as `new` builds them); the step refills them.
        if pairs.is_trivial() {
            self.boundary.mass = Vec::new();
            self.ws.mass = Vec::new();
        } else if self.boundary.mass.len() != self.boundary.len() {
            self.boundary.keep_masses();
        }
        self.pairs = pairs;
        self.fluids = fluids;
        self.gravity = sim.gravity.into();
        self.wall_friction = sim.wall_friction;
        // One collider per solid, in order; their shapes and motions are fixed while running.
        for (c, s) in self.colliders.iter_mut().zip(&scene.solids) {
            c.friction = s.friction;
        }
        self.base_dt = base_dt;
        self.step_rule = StepRule::new(sim);
        self.arrivals.retune(scene);
        self.scene = (!self.arrivals.is_empty()).then(|| Box::new(scene.clone()));
        Ok(())
    }

    /// One step towards the next output frame (time (frame + 1)/fps), of the length
    /// [`Solver::advance_frame`] would take here; returns the frame's index once it is reached.
    /// Called until it returns a frame, it gives the very bytes of `advance_frame`.
    pub fn step_in_frame(&mut self) -> Result<Option<u64>, SimError> {
        let next = self.frame + 1;
        let t = next as f64 / self.fps;
        super::in_pool(|| {
            if self.time < t - 1e-12 {
                let dt = self.next_time_step()?;
                let (_, dt) = timestep::split(t - self.time, dt);
                self.step_dt(dt)?;
            }
            Ok::<(), SimError>(())
        })?;
        if self.time < t - 1e-12 {
            return Ok(None);
        }
        if self.time < t {
            self.time = t;
        }
        self.frame = next;
        Ok(Some(next))
    }
}
