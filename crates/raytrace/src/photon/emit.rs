//! Photon emission and tracing. Photons are aimed at the bounding spheres of the transparent
//! objects (Jensen's projection maps in their simplest form): for each (light, target) pair a
//! cone from the light point around the target is sampled uniformly, so a photon's power is
//! the light's radiance (area light) or intensity (point light) times the cone's solid angle,
//! the emitter's cosine and area, over the number of photons and the pair's probability. Every
//! photon draws from its own stream `Rng::stream(seed, index)`, so its path does not depend on
//! which thread traces it.

use glam::Vec3;
use liquidsim_scene::rng::Rng;
use rayon::prelude::*;

use crate::geometry::{Analytic, Ray};
use crate::integrator::{MediumStack, RAY_EPSILON, crossing};
use crate::light::LightSource;
use crate::optics::{fresnel_dielectric, glossy, reflect, refract, transmittance};
use crate::world::{HitKind, Surface, World};

use super::map::Photon;

/// Salt of the photon streams (kept apart from the pixels' streams of the same seed).
const PHOTON_STREAM: u64 = 0x70686f74_6f6e7321;
/// Specular bounces a photon follows at most.
const MAX_BOUNCES: u32 = 32;
/// Wrong-side liquid faces a photon skips at most (as the eye rays, see `integrator`).
const MAX_REJECTIONS: u32 = 4;
/// Photons traced per parallel work item (the unit whose results are concatenated in order).
const CHUNK: u32 = 4096;

/// A bounding sphere of the transparent objects photons are aimed at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Target {
    /// Centre.
    pub center: Vec3,
    /// Radius (enclosing the object).
    pub radius: f32,
}

/// The transparent objects of `world` as bounding spheres: one per transparent solid (and the
/// preview sphere), one around all liquid triangles.
pub fn targets(world: &World) -> Vec<Target> {
    let mut out = Vec::new();
    for o in &world.objects {
        if matches!(o.surface, Surface::Opaque { .. }) {
            continue;
        }
        let t = match o.shape {
            Analytic::Sphere { center, radius } => Target { center, radius },
            shape => {
                let (lo, hi) = shape.bounds();
                Target {
                    center: 0.5 * (lo + hi),
                    radius: 0.5 * (hi - lo).length(),
                }
            }
        };
        out.push(t);
    }
    if !world.positions.is_empty() {
        let (lo, hi) = world
            .positions
            .iter()
            .fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(lo, hi), &p| {
                (lo.min(p), hi.max(p))
            });
        out.push(Target {
            center: 0.5 * (lo + hi),
            radius: 0.5 * (hi - lo).length(),
        });
    }
    out.retain(|t| t.radius.is_finite() && t.radius > 0.0 && t.center.is_finite());
    out
}

/// A (light, target) pair and the probability a photon is emitted along it.
#[derive(Debug, Clone, Copy)]
struct Pair {
    light: usize,
    target: Target,
    cdf: f32,
    prob: f32,
}

/// The pairs with probabilities following the power each light sends towards each target,
/// estimated from the light's centre (at least 1 % of the mean, so no pair is starved).
fn pairs(world: &World, targets: &[Target]) -> Vec<Pair> {
    let mut out = Vec::new();
    for (li, l) in world.lights.iter().enumerate() {
        let origin = match *l {
            LightSource::Point { position, .. } => position,
            LightSource::Area { center, .. } => center,
        };
        let power = l.power().max_element().max(0.0);
        for t in targets {
            let (_, omega) = cone(origin, *t);
            out.push(Pair {
                light: li,
                target: *t,
                cdf: 0.0,
                prob: power * omega,
            });
        }
    }
    let mean = out.iter().map(|p| p.prob).sum::<f32>() / out.len().max(1) as f32;
    let floor = 0.01 * mean;
    for p in &mut out {
        p.prob = p.prob.max(floor);
    }
    let total: f32 = out.iter().map(|p| p.prob).sum();
    if !(total > 0.0) {
        return Vec::new();
    }
    let mut acc = 0.0;
    for p in &mut out {
        p.prob /= total;
        acc += p.prob;
        p.cdf = acc;
    }
    out
}

/// The cone from `origin` around target `t`: cosine of its half angle and its solid angle
/// (the whole sphere when `origin` lies inside the target).
fn cone(origin: Vec3, t: Target) -> (f32, f32) {
    let d2 = (t.center - origin).length_squared();
    let r2 = t.radius * t.radius;
    let cos_max = if d2 <= r2 {
        -1.0
    } else {
        (1.0 - r2 / d2).max(0.0).sqrt()
    };
    (cos_max, 2.0 * std::f32::consts::PI * (1.0 - cos_max))
}

/// A direction uniformly distributed in the cone of half-angle cosine `cos_max` around `axis`.
fn sample_cone(axis: Vec3, cos_max: f32, r1: f32, r2: f32) -> Vec3 {
    let cos_t = 1.0 - r1 * (1.0 - cos_max);
    let sin_t = (1.0 - cos_t * cos_t).max(0.0).sqrt();
    let phi = 2.0 * std::f32::consts::PI * r2;
    let (a, b) = axis.any_orthonormal_pair();
    (a * (sin_t * phi.cos()) + b * (sin_t * phi.sin()) + axis * cos_t).normalize()
}

/// Traces `count` caustic photons of `world` (seeded by `seed`) and returns the stored ones in
/// photon order.
pub fn trace_photons(world: &World, count: u32, seed: u64) -> Vec<Photon> {
    let targets = targets(world);
    let pairs = pairs(world, &targets);
    if pairs.is_empty() || count == 0 {
        return Vec::new();
    }
    let chunks: Vec<Vec<Photon>> = (0..count.div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| {
            let mut out = Vec::new();
            for i in c * CHUNK..((c + 1) * CHUNK).min(count) {
                let mut rng = Rng::stream(seed ^ PHOTON_STREAM, i as u64);
                if let Some((ray, power)) = emit(world, &pairs, count, &mut rng) {
                    trace(world, ray, power, &mut rng, &mut out);
                }
            }
            out
        })
        .collect();
    chunks.concat()
}

/// One photon's first ray and power, or `None` when it leaves the back of a one-sided light.
fn emit(world: &World, pairs: &[Pair], count: u32, rng: &mut Rng) -> Option<(Ray, Vec3)> {
    let x = rng.next_f32();
    let pair = pairs
        .iter()
        .find(|p| x < p.cdf)
        .unwrap_or(&pairs[pairs.len() - 1]);
    let scale = 1.0 / (pair.prob * count as f32);
    let (r1, r2, r3, r4) = (
        rng.next_f32(),
        rng.next_f32(),
        rng.next_f32(),
        rng.next_f32(),
    );
    match world.lights[pair.light] {
        LightSource::Point {
            position,
            intensity,
        } => {
            let (cos_max, omega) = cone(position, pair.target);
            let axis = (pair.target.center - position).normalize_or(Vec3::Y);
            let dir = sample_cone(axis, cos_max, r1, r2);
            Some((Ray::new(position, dir), intensity * (omega * scale)))
        }
        LightSource::Area {
            center,
            u,
            v,
            normal,
            area,
            radiance,
            ..
        } => {
            let q = center + (2.0 * r3 - 1.0) * u + (2.0 * r4 - 1.0) * v;
            let (cos_max, omega) = cone(q, pair.target);
            let axis = (pair.target.center - q).normalize_or(normal);
            let dir = sample_cone(axis, cos_max, r1, r2);
            let cos_l = dir.dot(normal);
            if cos_l <= 0.0 {
                return None;
            }
            Some((Ray::new(q, dir), radiance * (cos_l * area * omega * scale)))
        }
    }
}

/// Follows one photon from `ray` with `power`, storing it at each diffuse surface it reaches
/// after at least one specular bounce.
fn trace(world: &World, mut ray: Ray, mut power: Vec3, rng: &mut Rng, out: &mut Vec<Photon>) {
    let mut stack = MediumStack::default();
    let mut specular = 0u32;
    let mut rejected = 0u32;
    let mut t_min = 0.0f32;
    while specular <= MAX_BOUNCES {
        let medium = stack.top();
        let Some(hit) = world.intersect(&ray, t_min, f32::INFINITY, false) else {
            return;
        };
        if let HitKind::Triangle { slot, .. } = hit.kind
            && rejected < MAX_REJECTIONS
        {
            let front = ray.dir.dot(world.triangle_normal(slot)) < 0.0;
            let (f, b) = world.triangle_sides(slot);
            if (if front { f } else { b }) != medium {
                rejected += 1;
                t_min = hit.t + 1e-5;
                continue;
            }
        }
        power *= transmittance(world.media[medium as usize].sigma, hit.t);
        let p = ray.at(hit.t);
        let (ng, ns, surface) = world.surface_at(&hit, p);
        let front = ray.dir.dot(ng) < 0.0;
        let n_face = if front { ng } else { -ng };
        let mut ns_face = if front { ns } else { -ns };
        if ns_face.dot(ray.dir) >= 0.0 {
            ns_face = n_face;
        }
        let p_out = p + n_face * RAY_EPSILON;
        let p_in = p - n_face * RAY_EPSILON;
        rejected = 0;
        t_min = 0.0;
        match crossing(surface, front, stack) {
            None => {
                let Surface::Opaque { material } = surface else {
                    return;
                };
                let mat = &world.materials[material as usize];
                if specular > 0 && mat.albedo(p, n_face) != Vec3::ZERO {
                    out.push(Photon::new(p_out, n_face, power));
                }
                if mat.reflectivity <= 0.0 {
                    return;
                }
                // A mirror: the photon goes on with the reflected share of its power.
                power *= mat.reflectivity;
                ray = Ray::new(p_out, mirror(ray.dir, ns_face, n_face));
            }
            Some(cr) => {
                let m_from = &world.media[cr.from as usize];
                let m_to = &world.media[cr.to as usize];
                let (n1, n2) = (m_from.ior, m_to.ior);
                let blur = m_from.blur.max(m_to.blur);
                let mut t_dir = refract(ray.dir, ns_face, n1 / n2);
                let mut n_used = ns_face;
                if t_dir.is_some_and(|t| t.dot(n_face) >= 0.0) {
                    t_dir = refract(ray.dir, n_face, n1 / n2);
                    n_used = n_face;
                }
                let f = match t_dir {
                    None => 1.0,
                    Some(_) => fresnel_dielectric(-ray.dir.dot(n_used), n1, n2),
                };
                // Russian roulette on the Fresnel split keeps a photon's power unchanged.
                let choice = rng.next_f32();
                match t_dir {
                    Some(t) if choice >= f => {
                        let mut d = t;
                        if blur > 0.0 {
                            let g = glossy(t, blur, rng.next_f32(), rng.next_f32());
                            if g.dot(n_face) < 0.0 {
                                d = g;
                            }
                        }
                        power *= m_to.tint;
                        stack = cr.after;
                        ray = Ray::new(p_in, d);
                    }
                    _ => ray = Ray::new(p_out, mirror(ray.dir, ns_face, n_face)),
                }
            }
        }
        specular += 1;
        if power.max_element() <= 0.0 || !power.is_finite() {
            return;
        }
    }
}

/// Mirror direction about the shading normal, kept above the surface.
fn mirror(d: Vec3, ns: Vec3, ng: Vec3) -> Vec3 {
    let r = reflect(d, ns);
    if r.dot(ng) <= 0.0 { reflect(d, ng) } else { r }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cone_samples_stay_inside_the_cone_and_cover_its_solid_angle() {
        let t = Target {
            center: Vec3::new(0.0, 0.0, -4.0),
            radius: 1.0,
        };
        let (cos_max, omega) = cone(Vec3::ZERO, t);
        assert!((cos_max - (15.0f32 / 16.0).sqrt()).abs() < 1e-6);
        assert!((omega - 2.0 * std::f32::consts::PI * (1.0 - cos_max)).abs() < 1e-6);
        let mut rng = Rng::new(3);
        let (mut inside, n) = (0, 20_000);
        for _ in 0..n {
            let d = sample_cone(-Vec3::Z, cos_max, rng.next_f32(), rng.next_f32());
            assert!(d.dot(-Vec3::Z) >= cos_max - 1e-5);
            // Every direction of the cone meets the sphere it was built around.
            inside +=
                usize::from(crate::geometry::sphere_hit(-t.center, d, t.radius, 0.0).is_some());
        }
        assert!(inside > n * 99 / 100, "{inside} of {n}");
        // From inside a target: the whole sphere of directions.
        assert_eq!(cone(t.center, t).0, -1.0);
    }
}
