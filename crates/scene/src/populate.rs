//! Filling bodies with particles: the regular lattice of the fluid's spacing (cell-centred, so a box
//! of volume V holds V/s³ particles and each particle stands for s³ of fluid), optionally jittered
//! by a reproducible offset. Shared by `check` (counts) and the solver (initial state, insert mode).

use glam::Vec3;

use crate::config::{Arrangement, Body, BodyShape, Scene};
use crate::frame::ParticleFrame;
use crate::rng::Rng;

/// Positions of the particles of `body` for a fluid of spacing `spacing` (metres). `key` selects an
/// independent random stream for jitter (use the body's index).
pub fn body_positions(body: &Body, spacing: f32, seed: u64, key: u64) -> Vec<Vec3> {
    if !spacing.is_finite() || spacing <= 0.0 {
        return Vec::new();
    }
    let (lo, hi) = match body.shape {
        BodyShape::Box { min, max } => (min, max),
        BodyShape::Sphere { center, radius } => {
            (center - Vec3::splat(radius), center + Vec3::splat(radius))
        }
    };
    let counts = ((hi - lo) / spacing).floor().max(Vec3::ZERO);
    if !counts.is_finite() || counts.x * counts.y * counts.z > 2.0e9 {
        return Vec::new();
    }
    let n = counts.as_uvec3();
    // Centre the lattice in the region so the leftover gap is shared by both sides.
    let origin = 0.5 * (lo + hi) - 0.5 * spacing * (counts - Vec3::ONE);
    let mut rng = Rng::stream(seed, key);
    let jitter = match body.arrangement {
        Arrangement::Lattice => 0.0,
        Arrangement::Jittered => body.jitter * spacing,
    };
    let mut out = Vec::with_capacity((n.x as usize) * (n.y as usize) * (n.z as usize));
    for k in 0..n.z {
        for j in 0..n.y {
            for i in 0..n.x {
                let p = origin + spacing * Vec3::new(i as f32, j as f32, k as f32);
                if let BodyShape::Sphere { center, radius } = body.shape
                    && (p - center).length_squared() > radius * radius
                {
                    continue;
                }
                let p = if jitter > 0.0 {
                    p + jitter
                        * Vec3::new(
                            rng.range_f32(-1.0, 1.0),
                            rng.range_f32(-1.0, 1.0),
                            rng.range_f32(-1.0, 1.0),
                        )
                } else {
                    p
                };
                out.push(p);
            }
        }
    }
    out
}

/// Number of particles a body holds, without building them.
pub fn body_particle_count(body: &Body, spacing: f32) -> usize {
    match body.shape {
        BodyShape::Box { .. } => body_positions_count_box(body, spacing),
        BodyShape::Sphere { .. } => body_positions(body, spacing, 0, 0).len(),
    }
}

fn body_positions_count_box(body: &Body, spacing: f32) -> usize {
    let BodyShape::Box { min, max } = body.shape else {
        return 0;
    };
    if !spacing.is_finite() || spacing <= 0.0 {
        return 0;
    }
    let c = ((max - min) / spacing).floor().max(Vec3::ZERO);
    (c.x as usize) * (c.y as usize) * (c.z as usize)
}

/// The particles of every body present at time 0 (frame 0), in body order, at rest unless the
/// body has a velocity. Bodies naming an unknown fluid are skipped (validation reports them).
pub fn initial_frame(scene: &Scene) -> ParticleFrame {
    let mut frame = ParticleFrame::default();
    for (index, body) in scene.bodies.iter().enumerate() {
        if body.insert_at > 0.0 {
            continue;
        }
        append_body(scene, index, &mut frame);
    }
    frame
}

/// Appends the particles of `scene.bodies[index]` to `frame`.
pub fn append_body(scene: &Scene, index: usize, frame: &mut ParticleFrame) {
    let Some(body) = scene.bodies.get(index) else {
        return;
    };
    let Some(fid) = scene.fluid_index(&body.fluid) else {
        return;
    };
    let spacing = scene.fluids[fid].spacing;
    let pts = body_positions(body, spacing, scene.simulation.seed, index as u64);
    frame
        .velocities
        .extend(std::iter::repeat_n(body.velocity, pts.len()));
    frame
        .fluid_ids
        .extend(std::iter::repeat_n(fid as u16, pts.len()));
    frame.positions.extend(pts);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn body(shape: BodyShape, arrangement: Arrangement) -> Body {
        Body {
            fluid: "w".into(),
            shape,
            arrangement,
            jitter: 0.1,
            velocity: Vec3::ZERO,
            insert_at: 0.0,
        }
    }

    #[test]
    fn box_lattice_fills_volume() {
        let b = body(
            BodyShape::Box {
                min: Vec3::ZERO,
                max: Vec3::new(1.0, 0.5, 0.25),
            },
            Arrangement::Lattice,
        );
        let pts = body_positions(&b, 0.05, 0, 0);
        assert_eq!(pts.len(), 20 * 10 * 5);
        assert_eq!(body_particle_count(&b, 0.05), pts.len());
        let min = pts.iter().fold(Vec3::INFINITY, |a, &p| a.min(p));
        assert!((min - Vec3::splat(0.025)).abs().max_element() < 1e-5);
    }

    #[test]
    fn sphere_count_matches_volume_and_jitter_is_bounded() {
        let r = 0.5;
        let s = 0.02;
        let b = body(
            BodyShape::Sphere {
                center: Vec3::ZERO,
                radius: r,
            },
            Arrangement::Jittered,
        );
        let pts = body_positions(&b, s, 3, 1);
        let expected = 4.0 / 3.0 * std::f32::consts::PI * r * r * r / (s * s * s);
        assert!(((pts.len() as f32) / expected - 1.0).abs() < 0.01);
        assert!(
            pts.iter()
                .all(|p| p.length() < r + 0.1 * s * 3f32.sqrt() + 1e-6)
        );
        assert_eq!(pts, body_positions(&b, s, 3, 1));
        assert_ne!(pts, body_positions(&b, s, 4, 1));
    }
}
