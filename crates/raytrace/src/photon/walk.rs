//! A specular walk: a photon, or a final-gather ray, followed through transparent surfaces to
//! the next opaque one — Fresnel reflection or refraction chosen by Russian roulette (which
//! keeps the carried power unchanged), total internal reflection, the tint of a medium on
//! entering it, Beer–Lambert absorption e^(−σd) along every segment, wrong-side liquid faces
//! skipped as the eye rays skip them. The caustic photons, the global photons and the gather
//! rays all walk this way, so they agree on what glass and liquid do to light.

use glam::Vec3;
use liquidsim_scene::rng::Rng;

use crate::geometry::Ray;
use crate::medium::{MAX_REJECTIONS, MediumStack, RAY_EPSILON, crossing};
use crate::optics::{fresnel_dielectric, glossy, reflect, refract, transmittance};
use crate::world::{HitKind, Surface, World};

/// Specular bounces a walk follows at most.
pub(crate) const MAX_BOUNCES: u32 = 32;

/// Where a walk reached an opaque surface.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Landing {
    /// The point, lifted off the surface on the side the walk came from.
    pub(crate) p_out: Vec3,
    /// The geometric normal facing the walk's side.
    pub(crate) n_face: Vec3,
    /// The shading normal facing the walk's side (the geometric one where it faces away).
    pub(crate) ns_face: Vec3,
    /// The surface's material.
    pub(crate) material: u32,
}

/// A ray being walked: where it goes, the media it is in, the power (or throughput) it
/// carries and the bounces it has made.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Walk {
    pub(crate) ray: Ray,
    pub(crate) stack: MediumStack,
    pub(crate) power: Vec3,
    /// Bounces so far (specular and mirror; the caller counts its own).
    pub(crate) bounces: u32,
    /// Whether the walk carries radiance back to where it started (a gather ray) rather than
    /// power forward (a photon): a refraction then scales it by (n₁/n₂)², as the eye rays.
    pub(crate) radiance: bool,
}

/// What the next step of a walk found.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Step {
    /// An opaque surface.
    Landed(Landing),
    /// Nothing more: the ray left the scene (its power, attenuated on the way, is kept).
    Escaped,
    /// The walk ended: bounce limit, or no power left.
    Lost,
}

impl Walk {
    /// A photon's walk along `ray` in `stack` carrying `power`.
    pub(crate) fn new(ray: Ray, stack: MediumStack, power: Vec3) -> Walk {
        Walk {
            ray,
            stack,
            power,
            bounces: 0,
            radiance: false,
        }
    }

    /// A gather ray's walk along `ray` in `stack` (throughput one).
    pub(crate) fn gather(ray: Ray, stack: MediumStack) -> Walk {
        Walk {
            radiance: true,
            ..Walk::new(ray, stack, Vec3::ONE)
        }
    }

    /// Follows the ray through transparent surfaces to the next opaque one.
    pub(crate) fn next(&mut self, world: &World, rng: &mut Rng) -> Step {
        let mut rejected = 0u32;
        let mut t_min = 0.0f32;
        while self.bounces <= MAX_BOUNCES {
            let medium = self.stack.top();
            let ray = self.ray;
            let Some(hit) = world.intersect(&ray, t_min, f32::INFINITY, false) else {
                self.power *= transmittance(world.media[medium as usize].sigma, f32::INFINITY);
                return Step::Escaped;
            };
            if let HitKind::Triangle { slot, .. } = hit.kind
                && rejected < MAX_REJECTIONS
                && world.side_seen(slot, ray.dir) != medium
            {
                rejected += 1;
                t_min = hit.t + 1e-5;
                continue;
            }
            self.power *= transmittance(world.media[medium as usize].sigma, hit.t);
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
            let Some(cr) = crossing(surface, front, self.stack) else {
                let Surface::Opaque { material } = surface else {
                    return Step::Lost;
                };
                return Step::Landed(Landing {
                    p_out,
                    n_face,
                    ns_face,
                    material,
                });
            };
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
            // Russian roulette on the Fresnel split keeps the carried power unchanged.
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
                    self.power *= m_to.tint;
                    if self.radiance {
                        let eta = n1 / n2;
                        self.power *= eta * eta;
                    }
                    self.stack = cr.after;
                    self.ray = Ray::new(p_in, d);
                }
                _ => self.ray = Ray::new(p_out, mirror(ray.dir, ns_face, n_face)),
            }
            self.bounces += 1;
            if self.power.max_element() <= 0.0 || !self.power.is_finite() {
                return Step::Lost;
            }
        }
        Step::Lost
    }

    /// Goes on from `at` as an opaque mirror's reflection, keeping `share` of the power.
    pub(crate) fn mirror_from(&mut self, at: &Landing, share: f32) {
        self.power *= share;
        self.ray = Ray::new(at.p_out, mirror(self.ray.dir, at.ns_face, at.n_face));
        self.bounces += 1;
    }
}

/// Mirror direction about the shading normal, kept above the surface.
pub(crate) fn mirror(d: Vec3, ns: Vec3, ng: Vec3) -> Vec3 {
    let r = reflect(d, ns);
    if r.dot(ng) <= 0.0 { reflect(d, ng) } else { r }
}

/// A cosine-distributed direction about the unit normal `n` (pdf cos θ / π).
#[inline]
pub(crate) fn cosine_dir(n: Vec3, r1: f32, r2: f32) -> Vec3 {
    let (a, b) = crate::optics::orthonormal_basis(n);
    let r = r1.sqrt();
    let phi = 2.0 * std::f32::consts::PI * r2;
    let z = (1.0 - r1).max(0.0).sqrt();
    (a * (r * phi.cos()) + b * (r * phi.sin()) + n * z).normalize_or(n)
}
