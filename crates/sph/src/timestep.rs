//! The time-step rule (the thesis manual's "Simulation variable step size"): the scene's base
//! step, or with `adaptive_step` the CFL-like step cfl·h/v_max capped by the base step, and how
//! a stretch of time up to an output frame is cut into steps.
//!
//! Written up in `docs/solver.md` §11.

use liquidsim_scene::Simulation;

/// The largest distance, in fluid spacings, a moving solid's wall may travel in one step: the
/// fluid it meets is pushed out within the step, and nothing passes through a wall.
pub const WALL_TRAVEL: f64 = 0.3;

/// The step rule of a scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepRule {
    /// The base step in seconds (`simulation.time_step`, or the frame interval / `substeps`).
    pub base: f64,
    /// Whether the step follows the largest speed.
    pub adaptive: bool,
    /// The CFL number: the fraction of h the fastest particle may travel in a step.
    pub cfl: f64,
    /// The smallest step allowed, in seconds.
    pub min: f64,
}

impl StepRule {
    /// The rule of `sim`.
    pub fn new(sim: &Simulation) -> StepRule {
        StepRule {
            base: sim.base_time_step(),
            adaptive: sim.adaptive_step,
            cfl: sim.cfl,
            min: sim.min_time_step,
        }
    }

    /// The step for interaction radius `h` (m) and largest speed `v_max` (m/s); `Err` holds the
    /// step the rule asked for when it falls below the minimum (or is not finite).
    pub fn step(&self, h: f32, v_max: f32) -> Result<f64, f64> {
        if !self.adaptive {
            return Ok(self.base);
        }
        let dt = if v_max > 0.0 {
            (self.cfl * h as f64 / v_max as f64).min(self.base)
        } else {
            self.base
        };
        if dt < self.min || !dt.is_finite() {
            Err(dt)
        } else {
            Ok(dt)
        }
    }
}

impl StepRule {
    /// `dt` shortened, if need be, so that a wall moving at `wall_speed` m/s travels at most
    /// [`WALL_TRAVEL`] fluid spacings (`spacing` m) in the step; `Err` holds the step asked for
    /// when it falls below the minimum.
    pub fn limit_wall(&self, dt: f64, wall_speed: f64, spacing: f64) -> Result<f64, f64> {
        if wall_speed <= 0.0 {
            return Ok(dt);
        }
        let dt = dt.min(WALL_TRAVEL * spacing / wall_speed);
        if dt < self.min || !dt.is_finite() {
            Err(dt)
        } else {
            Ok(dt)
        }
    }
}

/// How `remaining` seconds are covered by steps no longer than `dt`: the number of steps and
/// their length (all equal, so the end is hit exactly).
pub fn split(remaining: f64, dt: f64) -> (f64, f64) {
    let n = (remaining / dt - 1e-9).ceil().max(1.0);
    (n, remaining / n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn adaptive_step_follows_the_fastest_particle_and_is_capped() {
        let r = StepRule {
            base: 1e-3,
            adaptive: true,
            cfl: 0.4,
            min: 1e-6,
        };
        assert_eq!(r.step(0.02, 0.0), Ok(1e-3));
        assert_eq!(r.step(0.02, 1.0), Ok(1e-3));
        assert!((r.step(0.02, 80.0).unwrap() - 1e-4).abs() < 1e-9);
        // Refused with the step the rule asked for: cfl·h/v = 0.4 · 0.02 / 1e5.
        let asked = r.step(0.02, 1e5).unwrap_err();
        assert!((asked - 8e-8).abs() < 1e-12, "{asked}");
        let fixed = StepRule {
            adaptive: false,
            ..r
        };
        assert_eq!(fixed.step(0.02, 1e5), Ok(1e-3));
    }

    #[test]
    fn a_fast_wall_shortens_the_step_to_a_fraction_of_a_spacing() {
        let r = StepRule {
            base: 1e-3,
            adaptive: false,
            cfl: 0.4,
            min: 1e-6,
        };
        assert_eq!(r.limit_wall(1e-3, 0.0, 0.01), Ok(1e-3));
        // 1 m/s over 0.3 · 1 cm: 3 ms, longer than the step asked for.
        assert_eq!(r.limit_wall(1e-3, 1.0, 0.01), Ok(1e-3));
        // 10 m/s: 0.3 ms, and the wall then moves exactly 0.3 spacings.
        let dt = r.limit_wall(1e-3, 10.0, 0.01).unwrap();
        assert!((dt * 10.0 - 0.3 * 0.01).abs() < 1e-15, "{dt}");
        assert!(r.limit_wall(1e-3, 1e5, 0.01).is_err());
    }

    #[test]
    fn a_stretch_is_cut_into_equal_steps_that_end_on_it() {
        let (n, dt) = split(0.01, 0.003);
        assert_eq!(n, 4.0);
        assert!((n * dt - 0.01).abs() < 1e-15);
        // A stretch of exactly k steps is not given one more.
        assert_eq!(split(0.01, 0.001).0, 10.0);
    }
}
