//! Particles that come during a run: emitters (the thesis' "spray", keys `g` and `j`) and bodies
//! inserted later (insert mode, key `*`); `docs/solver.md` §13.
//!
//! # Emitters
//! A round nozzle of radius R at `position`, shooting along `direction` at `speed`. Its exit is
//! a square lattice of the fluid's spacing s clipped to the disc (K points, at least the centre).
//! The schedule is a pure function of time: an emitter that switched on at `start` has created
//! E(t) = ⌊N·(min(t, stop) − start)/Δt⌋ particles by time t (N = `particles_per_step`, Δt the
//! scene's base step, so with a fixed step exactly N a step; an adaptive step keeps the same
//! rate per second), capped by `max_particles`. A step from t to t + dt creates E(t + dt) minus
//! those created so far, at the nozzle's position at t (a triangle-wave sweep moves it between
//! `position ± offset`, starting at `position`, over one `period`), with velocity `speed` along
//! the direction.
//!
//! No overlap: the exit points are used in a fixed cycle, so a point is reused only after the
//! K − 1 others, K/rate seconds later, when the particle it shot last has travelled
//! speed·K/rate. [`problems`] refuses an emitter whose rate exceeds K·speed/s, so that distance
//! is at least s; points of one exit are s apart. A point with a particle closer than
//! [`CLEAR`]·s (fluid that fell back, a pool that rose) is skipped for that step; what a step
//! could not place waits for the next (at most K a step), so the count catches up with the
//! schedule as soon as the nozzle is clear again.
//!
//! # Bodies inserted later
//! A body with `insert_at > 0` appears at the start of the first step that begins at or after
//! that time, with its velocity. Where it overlaps fluid already there, its particles closer
//! than [`CLEAR`]·s to a present particle are left out: the new body fills the free space only,
//! so an insertion never creates the huge pressures of two particles on top of each other.

use glam::{Vec3, Vec3A};
use liquidsim_scene::{Emitter, Scene, limits, populate};

/// Distance, in the fluid's spacing, within which a present particle blocks an exit point or an
/// inserted particle.
pub const CLEAR: f32 = 0.75;

/// One emitter, resolved against its fluid.
#[derive(Debug, Clone)]
pub(crate) struct Nozzle {
    fluid: u16,
    spacing: f32,
    position: Vec3,
    direction: Vec3,
    speed: f32,
    /// Particles per second.
    rate: f64,
    start: f64,
    stop: f64,
    cap: u64,
    sweep: Option<(Vec3, f64)>,
    /// Exit points relative to the centre, in the order they are used.
    exits: Vec<Vec3>,
}

/// Emitters and later bodies of a scene, with how far each has got.
#[derive(Debug, Clone, Default)]
pub(crate) struct Arrivals {
    nozzles: Vec<Nozzle>,
    /// Particles created so far, per emitter.
    pub emitted: Vec<u64>,
    /// Bodies with `insert_at > 0`: (body index, inserted yet).
    pub later: Vec<(usize, bool)>,
}

/// Why an emitter cannot run as written, with the key that says so.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    /// The key path, e.g. `emitters[0].particles_per_step`.
    pub key: String,
    /// What is wrong and what to change.
    pub message: String,
}

fn basis(d: Vec3) -> (Vec3, Vec3) {
    let a = if d.x.abs() < 0.9 { Vec3::X } else { Vec3::Z };
    let e1 = d.cross(a).normalize();
    (e1, d.cross(e1))
}

/// The exit points of a nozzle of radius `r` for spacing `s`, in their cycle order.
fn exits(r: f32, s: f32, d: Vec3) -> Vec<Vec3> {
    let (e1, e2) = basis(d);
    let n = (r / s).floor() as i32;
    let mut pts = Vec::new();
    for j in -n..=n {
        for i in -n..=n {
            if ((i * i + j * j) as f32) * s * s <= r * r * (1.0 + 1e-5) {
                pts.push(e1 * (i as f32 * s) + e2 * (j as f32 * s));
            }
        }
    }
    // A stride coprime with K spreads consecutive particles over the exit.
    let k = pts.len();
    let mut stride = ((k as f64 * 0.618).round() as usize).max(1);
    while gcd(stride, k) != 1 {
        stride += 1;
    }
    (0..k).map(|m| pts[(m * stride) % k]).collect()
}

fn gcd(a: usize, b: usize) -> usize {
    if b == 0 { a } else { gcd(b, a % b) }
}

impl Nozzle {
    fn new(scene: &Scene, e: &Emitter) -> Option<Nozzle> {
        let fid = scene.fluid_index(&e.fluid)?;
        let s = scene.fluids[fid].spacing;
        let dir = e.direction.normalize_or_zero();
        if dir == Vec3::ZERO || s.is_nan() || s <= 0.0 {
            return None;
        }
        let r = e.radius.unwrap_or(2.0 * s);
        // Validation refuses a larger exit (`limits::check`); never built here.
        if !limits::within(limits::nozzle_points(r, s), limits::MAX_NOZZLE_POINTS) {
            return None;
        }
        let dt = scene.simulation.base_time_step();
        Some(Nozzle {
            fluid: fid as u16,
            spacing: s,
            position: e.position,
            direction: dir,
            speed: e.speed,
            rate: e.particles_per_step as f64 / dt,
            start: e.start,
            stop: e.stop.unwrap_or(f64::INFINITY),
            cap: e.max_particles.unwrap_or(u64::MAX),
            sweep: e.sweep.map(|w| (w.offset, w.period)),
            exits: exits(r, s, dir),
        })
    }

    /// Particles the schedule has created by time `t`.
    pub fn scheduled(&self, t: f64) -> u64 {
        let on = t.min(self.stop) - self.start;
        if on <= 0.0 {
            return 0;
        }
        // The small allowance keeps t = k·Δt from rounding to one particle short.
        let n = (self.rate * on + 1e-6).floor();
        (n.min(u64::MAX as f64) as u64).min(self.cap)
    }

    /// The nozzle's centre at time `t` (the sweep's triangle wave).
    pub fn centre(&self, t: f64) -> Vec3 {
        match self.sweep {
            Some((offset, period)) if period > 0.0 => {
                let phase = ((t - self.start) / period).rem_euclid(1.0);
                let u = (phase + 0.25).rem_euclid(1.0);
                let tri = 1.0 - 4.0 * (u - 0.5).abs();
                self.position + offset * tri as f32
            }
            _ => self.position,
        }
    }

    /// Largest rate the exit passes without overlap, particles per second.
    fn capacity(&self) -> f64 {
        self.exits.len() as f64 * self.speed as f64 / self.spacing as f64
    }
}

impl Arrivals {
    /// The emitters and later bodies of `scene`.
    pub fn new(scene: &Scene) -> Arrivals {
        let nozzles: Vec<Nozzle> = scene
            .emitters
            .iter()
            .filter_map(|e| Nozzle::new(scene, e))
            .collect();
        Arrivals {
            emitted: vec![0; nozzles.len()],
            nozzles,
            later: scene
                .bodies
                .iter()
                .enumerate()
                .filter(|(_, b)| b.insert_at > 0.0)
                .map(|(k, _)| (k, false))
                .collect(),
        }
    }

    /// Takes the emitters' settings of `scene` and the later bodies it adds (at the end of
    /// `bodies`), keeping what each emitter has created and which bodies are in.
    pub fn retune(&mut self, scene: &Scene) {
        let mut new = Arrivals::new(scene);
        for (e, old) in new.emitted.iter_mut().zip(&self.emitted) {
            *e = *old;
        }
        for l in new.later.iter_mut() {
            if let Some(old) = self.later.iter().find(|o| o.0 == l.0) {
                l.1 = old.1;
            }
        }
        *self = new;
    }

    /// Whether anything can still arrive.
    pub fn is_empty(&self) -> bool {
        self.nozzles.is_empty() && self.later.is_empty()
    }

    /// The particles that arrive in the step starting at `t` of length `dt`, appended to
    /// `out` (positions, velocities, fluids), given the present particles `present`.
    pub fn arrive(
        &mut self,
        scene: &Scene,
        t: f64,
        dt: f64,
        present: &[Vec3A],
        out: &mut Arrived,
    ) -> Result<(), populate::PopulateError> {
        for k in 0..self.later.len() {
            let (body, done) = self.later[k];
            if done || scene.bodies[body].insert_at > t + 1e-12 {
                continue;
            }
            self.later[k].1 = true;
            let mut frame = liquidsim_scene::ParticleFrame::default();
            populate::append_body(scene, body, &mut frame)?;
            let Some(fid) = scene.fluid_index(&scene.bodies[body].fluid) else {
                continue;
            };
            let s = scene.fluids[fid].spacing;
            let blocked = Blocked::new(present, &frame.positions, CLEAR * s);
            for ((p, v), f) in frame
                .positions
                .iter()
                .zip(&frame.velocities)
                .zip(&frame.fluid_ids)
            {
                if !blocked.near(*p) {
                    out.push(*p, *v, *f);
                }
            }
        }
        for (n, emitted) in self.nozzles.iter().zip(self.emitted.iter_mut()) {
            let due = n.scheduled(t + dt).saturating_sub(*emitted);
            if due == 0 {
                continue;
            }
            let centre = n.centre(t);
            let pts: Vec<Vec3> = n.exits.iter().map(|&o| centre + o).collect();
            let blocked = Blocked::new(present, &pts, CLEAR * n.spacing);
            let k = n.exits.len() as u64;
            let mut placed = 0u64;
            // One pass over the cycle at most: each exit point once per step.
            for m in 0..k {
                if placed == due {
                    break;
                }
                let p = pts[((*emitted + m) % k) as usize];
                if blocked.near(p) {
                    continue;
                }
                out.push(p, n.direction * n.speed, n.fluid);
                placed += 1;
            }
            *emitted += placed;
        }
        Ok(())
    }
}

/// Particles that arrived in a step.
#[derive(Debug, Default)]
pub(crate) struct Arrived {
    pub pos: Vec<Vec3>,
    pub vel: Vec<Vec3>,
    pub fluid: Vec<u16>,
}

impl Arrived {
    fn push(&mut self, p: Vec3, v: Vec3, f: u16) {
        self.pos.push(p);
        self.vel.push(v);
        self.fluid.push(f);
    }
}

/// The present particles near a set of candidate points.
struct Blocked {
    near: Vec<Vec3>,
    r2: f32,
}

impl Blocked {
    fn new(present: &[Vec3A], candidates: &[Vec3], r: f32) -> Blocked {
        use rayon::prelude::*;
        let (mut lo, mut hi) = (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY));
        for &c in candidates {
            lo = lo.min(c);
            hi = hi.max(c);
        }
        let (lo, hi) = (Vec3A::from(lo - r), Vec3A::from(hi + r));
        let near = present
            .par_iter()
            .with_min_len(4096)
            .filter(|p| p.cmpge(lo).all() && p.cmple(hi).all())
            .map(|&p| Vec3::from(p))
            .collect();
        Blocked { near, r2: r * r }
    }

    fn near(&self, p: Vec3) -> bool {
        self.near.iter().any(|q| q.distance_squared(p) < self.r2)
    }
}

/// What the emitters of `scene` cannot do as written (an overlapping exit, a direction of zero
/// length), each naming its key.
pub fn problems(scene: &Scene) -> Vec<Problem> {
    let mut out = Vec::new();
    for (k, e) in scene.emitters.iter().enumerate() {
        if e.direction.length_squared() == 0.0 {
            out.push(Problem {
                key: format!("emitters[{k}].direction"),
                message: "the direction must not be zero".into(),
            });
            continue;
        }
        if let Some(f) = scene.fluid_index(&e.fluid) {
            let s = scene.fluids[f].spacing;
            let r = e.radius.unwrap_or(2.0 * s);
            let points = limits::nozzle_points(r, s);
            if !limits::within(points, limits::MAX_NOZZLE_POINTS) {
                out.push(Problem {
                    key: format!("emitters[{k}].radius"),
                    message: format!(
                        "the exit of radius {r} m is cut from {points:.2e} lattice points of the \
                         {s} m spacing, more than the {:.0e} a nozzle has: lower the radius",
                        limits::MAX_NOZZLE_POINTS
                    ),
                });
                continue;
            }
        }
        let Some(n) = Nozzle::new(scene, e) else {
            continue;
        };
        if n.rate > n.capacity() * (1.0 + 1e-9) {
            out.push(Problem {
                key: format!("emitters[{k}].particles_per_step"),
                message: format!(
                    "{} particles per step of {} s is {:.0} particles/s, more than a nozzle of \
                     radius {} m ({} exit points at spacing {} m) passes at {} m/s without \
                     overlap ({:.0}/s): lower particles_per_step, or raise radius or speed",
                    e.particles_per_step,
                    scene.simulation.base_time_step(),
                    n.rate,
                    e.radius.unwrap_or(2.0 * n.spacing),
                    n.exits.len(),
                    n.spacing,
                    n.speed,
                    n.capacity()
                ),
            });
        }
    }
    out
}

/// Particles the emitters of `scene` will have created by time `t` (the schedule; a blocked
/// nozzle can only lag behind it).
pub fn scheduled_particles(scene: &Scene, t: f64) -> u64 {
    scene
        .emitters
        .iter()
        .filter_map(|e| Nozzle::new(scene, e))
        .map(|n| n.scheduled(t))
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exit_points_are_a_spacing_apart_on_the_disc() {
        let d = Vec3::new(0.3, 1.0, 0.2).normalize();
        let pts = exits(0.02, 0.01, d);
        assert_eq!(pts.len(), 13);
        for (a, p) in pts.iter().enumerate() {
            assert!(p.dot(d).abs() < 1e-6);
            assert!(p.length() <= 0.02 + 1e-6);
            for q in &pts[a + 1..] {
                assert!(p.distance(*q) >= 0.01 - 1e-6);
            }
        }
    }

    #[test]
    fn triangle_sweep_starts_at_the_centre() {
        let mut n = Nozzle {
            fluid: 0,
            spacing: 0.01,
            position: Vec3::ZERO,
            direction: Vec3::Y,
            speed: 1.0,
            rate: 1.0,
            start: 1.0,
            stop: f64::INFINITY,
            cap: u64::MAX,
            sweep: Some((Vec3::X, 2.0)),
            exits: vec![Vec3::ZERO],
        };
        for (t, x) in [
            (1.0, 0.0),
            (1.5, 1.0),
            (2.0, 0.0),
            (2.5, -1.0),
            (3.0, 0.0),
            (1.25, 0.5),
        ] {
            assert!((n.centre(t).x - x).abs() < 1e-6, "{t}: {}", n.centre(t).x);
        }
        n.sweep = None;
        assert_eq!(n.centre(1.5), Vec3::ZERO);
    }
}
