//! The four lanes of a pixel kept together through a glass ball or a liquid. Below such a
//! surface the samples of one pixel nearly always take the same path (in, out, on to the same
//! surface), so the Fresnel split, the refraction and the next intersection are computed four
//! lanes at a time for as long as every live lane crosses the same ball, or liquid faces
//! between the same two media, on the same side; a lane group that parts (different objects, a
//! light, a face to skip) continues lane by lane — lit together where it lands on plain
//! surfaces, in the scalar integrator otherwise — from the hits found here. Shadow rays of a
//! group cross a ball together too. Every lane performs the scalar integrator's operations in
//! the same order, so the bits are the scalar ones (the `packets_match_scalar_*` tests).
//!
//! Only for scenes whose trees draw no random numbers below the first hit (no glossy blur, no
//! multi-sample area light): lanes leave the group at different depths, so draws would come
//! in another order than the scalar path's sample after sample.

use glam::{Vec3, Vec4};

use super::{Hits4, Lanes, Ray4, V3, gt_max, intersect4, lane_mask, sqrt4};
use crate::geometry::Analytic;
use crate::integrator::{MAX_SHADOW_CROSSINGS, RayKind, Recorder, ShadowState, Tracer};
use crate::medium::{MediumStack, RAY_EPSILON, crossing};
use crate::optics::transmittance;
use crate::world::{Hit, HitKind, Surface, World};

/// The analytic ball of a transparent solid every lane in `live` hit: its centre, radius and
/// surface.
#[inline(always)]
fn ball_of(world: &World, hits: &Hits4, live: u32) -> Option<(Vec3, f32, Surface, u32)> {
    if hits.hit.bitmask() & live != live || live == 0 {
        return None;
    }
    let first = live.trailing_zeros() as usize;
    let HitKind::Object(i) = hits.kind[first] else {
        return None;
    };
    if (0..4).any(|k| live & (1 << k) != 0 && hits.kind[k] != HitKind::Object(i)) {
        return None;
    }
    let o = &world.objects[i as usize];
    let Analytic::Sphere { center, radius } = o.shape else {
        return None;
    };
    let Surface::Solid { material, .. } = o.surface else {
        return None;
    };
    (radius > 0.0).then_some((center, radius, o.surface, material))
}

/// Whether all four primary lanes meet the same glass ball or the liquid: a quick filter, so
/// that the floor's pixels skip [`meet4`] (sending every pixel to [`after4`] and letting it
/// fall back cost 3 % more instructions on the glass-sphere frame); the group then checks
/// everything `meet4` needs.
#[inline(always)]
pub(super) fn crossing_together(world: &World, hits: &Hits4) -> bool {
    glass_ball(world, hits, 0b1111).is_some()
        || (hits.hit.all()
            && hits
                .kind
                .iter()
                .all(|k| matches!(k, HitKind::Triangle { .. })))
}

/// [`ball_of`] when its material has no local term either (seen from outside it would light
/// the lanes one light sample each: the scalar integrator does that).
#[inline(always)]
pub(super) fn glass_ball(world: &World, hits: &Hits4, live: u32) -> Option<(Vec3, f32, Surface)> {
    let (center, radius, surface, material) = ball_of(world, hits, live)?;
    (!world.materials[material as usize].has_local()).then_some((center, radius, surface))
}

/// The ball's normal at the lanes' hits (as `ray.at(t)` and the sphere's `normal(p)`), the
/// points, and whether the lanes in `live` all meet it from outside (`Some(true)`), all from
/// inside (`Some(false)`) or some each way (`None`).
#[inline(always)]
fn ball_hit(r4: &Ray4, t: Vec4, center: Vec3, radius: f32, live: u32) -> (V3, V3, Option<bool>) {
    let p = r4.o.add(r4.d.scale(t));
    let ng = p.sub(V3::splat(center)).scale(Vec4::splat(radius.recip()));
    let front_bits = r4.d.dot(ng).cmplt(Vec4::ZERO).bitmask() & live;
    let side = if front_bits == live {
        Some(true)
    } else if front_bits == 0 {
        Some(false)
    } else {
        None
    };
    (p, ng, side)
}

/// Four rays of one pixel's samples: the lanes in `live` travel in the media `stack` at `depth`
/// with per-lane weights.
#[derive(Clone, Copy)]
pub(super) struct Group {
    pub(super) r4: Ray4,
    pub(super) live: u32,
    pub(super) stack: MediumStack,
    pub(super) depth: u32,
    pub(super) weight: V3,
    pub(super) kind: RayKind,
}

/// Where the lanes of a group cross a transparent surface together: the points, the geometric
/// and shading normals facing the rays (as `radiance_after` orients them), whether the two are
/// the same (a ball), the surface and the side the lanes meet it on.
struct Meet {
    p: V3,
    n_face: V3,
    ns_face: V3,
    smooth: bool,
    surface: Surface,
    front: bool,
}

/// The crossing of the lanes in `live`, travelling in the media `stack`, when they all meet the
/// same glass ball, or all meet liquid faces between the same two media from the side they are
/// in (no face to skip), on the same side; `None` otherwise.
#[inline(always)]
fn meet4(world: &World, r4: &Ray4, hits: &Hits4, live: u32, stack: MediumStack) -> Option<Meet> {
    if let Some((center, radius, surface)) = glass_ball(world, hits, live) {
        let (p, ng, side) = ball_hit(r4, hits.t, center, radius, live);
        let front = side?;
        // On a ball the shading normal is the geometric one, so it faces the ray with it.
        let n_face = if front { ng } else { ng.neg() };
        return Some(Meet {
            p,
            n_face,
            ns_face: n_face,
            smooth: true,
            surface,
            front,
        });
    }
    if world.slot_prims.is_empty() || hits.hit.bitmask() & live != live || live == 0 {
        return None;
    }
    let medium = stack.top();
    let p = r4.o.add(r4.d.scale(hits.t));
    let (mut ng, mut ns) = ([Vec3::ZERO; 4], [Vec3::ZERO; 4]);
    let mut sides = None;
    for k in (0..4).filter(|k| live & (1 << k) != 0) {
        let HitKind::Triangle { slot, .. } = hits.kind[k] else {
            return None;
        };
        // As the scalar test for a face seen from the wrong side: that lane skips it alone.
        let (f, b) = world.triangle_sides(slot);
        if world.side_seen(slot, r4.d.lane(k)) != medium || sides.is_some_and(|s| s != (f, b)) {
            return None;
        }
        sides = Some((f, b));
        let hit = Hit {
            t: hits.t[k],
            kind: hits.kind[k],
        };
        let (g, n, _) = world.surface_at(&hit, p.lane(k));
        (ng[k], ns[k]) = (g, n);
    }
    let (front, back) = sides?;
    let (ng, ns) = (V3::lanes(ng), V3::lanes(ns));
    let front_bits = r4.d.dot(ng).cmplt(Vec4::ZERO).bitmask() & live;
    let facing = if front_bits == live {
        true
    } else if front_bits == 0 {
        false
    } else {
        return None;
    };
    let (n_face, ns_face) = if facing {
        (ng, ns)
    } else {
        (ng.neg(), ns.neg())
    };
    // A shading normal facing away from the ray falls back to the geometric one.
    let away = ns_face.dot(r4.d).cmpge(Vec4::ZERO);
    Some(Meet {
        p,
        n_face,
        ns_face: n_face.select(away, ns_face),
        smooth: false,
        surface: Surface::Interface { front, back },
        front: facing,
    })
}

impl Group {
    /// The group of the secondary rays `r4` spawned by the lanes `live` of this one, one level
    /// deeper.
    #[inline(always)]
    fn child(&self, r4: Ray4, live: u32, stack: MediumStack, weight: V3, kind: RayKind) -> Group {
        Group {
            r4,
            live,
            stack,
            depth: self.depth + 1,
            weight,
            kind,
        }
    }
}

/// As [`Tracer::radiance`] for the lanes of `g`.
fn radiance4<R: Recorder>(tracer: &mut Tracer<'_, R>, g: &Group, offsets: &[[f32; 2]]) -> Lanes {
    let world = tracer.world;
    if g.depth >= world.settings.max_depth {
        return (V3::splat(Vec3::ZERO), 0);
    }
    let inf = Vec4::splat(f32::INFINITY);
    let hits = intersect4(world, &g.r4, Vec4::ZERO, inf, true, g.live);
    after4(tracer, g, &hits, offsets)
}

/// As [`Tracer::radiance_after`] for the lanes of `g` once their first hits are known.
pub(super) fn after4<R: Recorder>(
    tracer: &mut Tracer<'_, R>,
    g: &Group,
    hits: &Hits4,
    offsets: &[[f32; 2]],
) -> Lanes {
    let (r4, live, stack) = (&g.r4, g.live, g.stack);
    let world = tracer.world;
    let Some(m) = meet4(world, r4, hits, live, stack) else {
        if world.media[stack.top() as usize].sigma != Vec3::ZERO {
            return one_by_one(tracer, g, hits, offsets);
        }
        // Out of the ball onto the floor, say: lit together where the lanes can be.
        return super::shade4(tracer, g, hits, offsets);
    };
    let Some(cr) = crossing(m.surface, m.front, stack) else {
        return one_by_one(tracer, g, hits, offsets);
    };
    tracer.rays += u64::from(live.count_ones());
    let sigma = world.media[stack.top() as usize].sigma;
    let atten = if sigma == Vec3::ZERO {
        V3::splat(Vec3::ONE)
    } else {
        V3::lanes(std::array::from_fn(|k| transmittance(sigma, hits.t[k])))
    };
    let (n_face, ns_face) = (m.n_face, m.ns_face);
    let eps = Vec4::splat(RAY_EPSILON);
    let p_out = m.p.add(n_face.scale(eps));
    let p_in = m.p.sub(n_face.scale(eps));
    let w = g.weight.mul(atten);
    let m_to = &world.media[cr.to as usize];
    let (n1, n2) = (world.media[cr.from as usize].ior, m_to.ior);
    let eta = n1 / n2;
    let (mut t_dir, mut tir, mut cos_i) = refract4(r4.d, ns_face, eta);
    if !m.smooth {
        // A refraction that would leave on the wrong side of the face is redone about the
        // geometric normal.
        let redo = !tir & t_dir.dot(n_face).cmpge(Vec4::ZERO);
        if redo.any() {
            let (t2, tir2, cos2) = refract4(r4.d, n_face, eta);
            t_dir = t2.select(redo, t_dir);
            tir = (redo & tir2) | (!redo & tir);
            cos_i = Vec4::select(redo, cos2, cos_i);
        }
    }
    let one = Vec4::ONE;
    let f = Vec4::select(tir, one, fresnel4(cos_i, n1, n2));
    let min_energy = Vec4::splat(world.settings.min_energy);
    let mut valid = live;
    let mut color = V3::splat(Vec3::ZERO);
    // The reflected lanes: the mirror direction about the shading normal (about the geometric
    // one where that would go below the surface).
    let wf = w.scale(f);
    let reflect = max4(wf).cmpge(min_energy).bitmask() & live;
    if reflect != 0 {
        let mirror = |n: V3| r4.d.sub(n.scale(Vec4::splat(2.0) * r4.d.dot(n)));
        let mut r = mirror(ns_face);
        if !m.smooth {
            let below = r.dot(n_face).cmple(Vec4::ZERO);
            if below.any() {
                r = mirror(n_face).select(below, r);
            }
        }
        let child = g.child(Ray4::new(p_out, r), reflect, stack, wf, RayKind::Reflected);
        let (c, ok) = radiance4(tracer, &child, offsets);
        // A lane whose subtree is invalid is invalid, and traces nothing more.
        valid &= !(reflect & !ok);
        color = color.add(c.scale(f)).select(lane_mask(reflect & ok), color);
    }
    // As the scalar tracer: the tint and the radiance factor (n₁/n₂)², times 1 − F.
    let e_t = V3::splat(m_to.tint * (eta * eta)).scale(one - f);
    let we = w.mul(e_t);
    let refract = max4(we).cmpge(min_energy).bitmask() & valid & !tir.bitmask();
    if refract != 0 {
        let child = g.child(
            Ray4::new(p_in, t_dir),
            refract,
            cr.after,
            we,
            RayKind::Refracted,
        );
        let (c, ok) = radiance4(tracer, &child, offsets);
        valid &= !(refract & !ok);
        color = color.add(e_t.mul(c)).select(lane_mask(refract & ok), color);
    }
    (color.mul(atten), valid)
}

/// The lanes of `g` one by one in the scalar integrator, from the hits found.
pub(super) fn one_by_one<R: Recorder>(
    tracer: &mut Tracer<'_, R>,
    g: &Group,
    hits: &Hits4,
    offsets: &[[f32; 2]],
) -> Lanes {
    let mut out = V3::splat(Vec3::ZERO);
    let mut valid = 0;
    for k in (0..4).filter(|k| g.live & (1 << k) != 0) {
        tracer.light_offset = offsets[k];
        let ray = g.r4.ray(k);
        let w = g.weight.lane(k);
        let id = tracer.rec.begin(None, g.kind, g.depth, &ray, w);
        if let Some(c) = tracer.radiance_after(id, &ray, hits.get(k), g.stack, g.depth, w) {
            out.set_lane(k, c);
            valid |= 1 << k;
        }
    }
    (out, valid)
}

/// As `Vec3::max_element` per lane.
#[inline(always)]
fn max4(v: V3) -> Vec4 {
    gt_max(v.x, gt_max(v.y, v.z))
}

/// As `optics::refract(d, n, eta)` per lane: the direction, the lanes of total internal
/// reflection (where the direction is meaningless) and cos θᵢ = −d·n.
#[inline(always)]
fn refract4(d: V3, n: V3, eta: f32) -> (V3, glam::BVec4A, Vec4) {
    let one = Vec4::ONE;
    let cos_i = -d.dot(n);
    // `(1 − cos²).max(0)`: 0 also for a NaN, as `f32::max`.
    let x = one - cos_i * cos_i;
    let x = Vec4::select(x.cmpge(Vec4::ZERO), x, Vec4::ZERO);
    let eta4 = Vec4::splat(eta);
    let sin2_t = Vec4::splat(eta * eta) * x;
    let tir = sin2_t.cmpge(one);
    let cos_t = sqrt4(one - sin2_t);
    let t = d.scale(eta4).add(n.scale(eta4 * cos_i - cos_t));
    (t, tir, cos_i)
}

/// As `f32::clamp(0, 1)` per lane (a NaN stays NaN).
#[inline(always)]
fn clamp01(x: Vec4) -> Vec4 {
    let x = Vec4::select(x.cmplt(Vec4::ZERO), Vec4::ZERO, x);
    Vec4::select(x.cmpgt(Vec4::ONE), Vec4::ONE, x)
}

/// As `optics::fresnel_dielectric(cos_i, n1, n2)` per lane.
#[inline(always)]
fn fresnel4(cos_i: Vec4, n1: f32, n2: f32) -> Vec4 {
    let one = Vec4::ONE;
    let c = clamp01(cos_i);
    let eta = n1 / n2;
    let sin2_t = Vec4::splat(eta * eta) * (one - c * c);
    let tir = sin2_t.cmpge(one);
    let cos_t = sqrt4(one - sin2_t);
    let (a, b) = (Vec4::splat(n1), Vec4::splat(n2));
    let rs = (a * c - b * cos_t) / (a * c + b * cos_t);
    let rp = (b * c - a * cos_t) / (b * c + a * cos_t);
    let f = clamp01(Vec4::splat(0.5) * (rs * rs + rp * rp));
    Vec4::select(tir, one, f)
}

/// As [`Tracer::shadow_after`] for the lanes `lanes` of `ray` (first hits `first`, each lane up
/// to its `dist`, starting in the media `stack`): their transmittances into those lanes of `tr`.
/// While the lanes cross the same ball on the same side they go together; when they part, each
/// goes on in the scalar integrator from where it stands.
pub(super) fn shadow4<R: Recorder>(
    tracer: &mut Tracer<'_, R>,
    ray: &Ray4,
    first: &Hits4,
    lanes: u32,
    dist: Vec4,
    mut stack: MediumStack,
    tr_out: &mut V3,
) {
    let world = tracer.world;
    let one = V3::splat(Vec3::ONE);
    let mut tr = one;
    let mut t0 = Vec4::ZERO;
    let mut live = lanes;
    for crossed in 0..MAX_SHADOW_CROSSINGS {
        let found;
        let hits = if crossed == 0 {
            first
        } else {
            found = intersect4(world, ray, t0, dist, false, live);
            &found
        };
        let hit_bits = hits.hit.bitmask() & live;
        let miss = live & !hit_bits;
        let dark = (0..4)
            .filter(|&k| hit_bits & (1 << k) != 0 && super::opaque(world, hits.kind[k]))
            .fold(0u32, |m, k| m | 1 << k);
        let mut rest = hit_bits & !dark;
        let sigma = world.media[stack.top() as usize].sigma;
        let ball = ball_of(world, hits, rest).map(|(c, r, surface, _)| {
            let (p, ng, side) = ball_hit(ray, hits.t, c, r, rest);
            (p, ng, side, surface)
        });
        let crossing_together = match ball {
            Some((_, ng, Some(front), surface)) => Some((ng, front, surface)),
            _ => None,
        };
        if rest != 0 && crossing_together.is_none() {
            // The lanes part: each from its own state, this hit already found.
            for k in (0..4).filter(|k| rest & (1 << k) != 0) {
                let state = ShadowState {
                    tr: tr.lane(k),
                    t0: t0[k],
                    stack,
                    left: MAX_SHADOW_CROSSINGS - crossed,
                };
                let t = tracer.shadow_on(&ray.ray(k), dist[k], state, None, hits.get(k));
                tr_out.set_lane(k, t);
            }
            rest = 0;
        }
        tracer.rays += u64::from((miss | dark | rest).count_ones());
        for k in (0..4).filter(|k| (miss | dark) & (1 << k) != 0) {
            let t = if dark & (1 << k) != 0 {
                Vec3::ZERO
            } else if sigma == Vec3::ZERO {
                tr.lane(k)
            } else {
                tr.lane(k) * transmittance(sigma, dist[k] - t0[k])
            };
            tr_out.set_lane(k, t);
        }
        live = rest;
        let Some((ng, front, surface)) = crossing_together.filter(|_| live != 0) else {
            return;
        };
        if sigma != Vec3::ZERO {
            let seg = hits.t - t0;
            tr = tr.mul(V3::lanes(std::array::from_fn(|k| {
                transmittance(sigma, seg[k])
            })));
        }
        let Some(cr) = crossing(surface, front, stack) else {
            return;
        };
        t0 = hits.t + Vec4::splat(1e-5);
        if cr.wrong_side {
            continue;
        }
        let m_to = &world.media[cr.to as usize];
        let (n1, n2) = (world.media[cr.from as usize].ior, m_to.ior);
        let f = fresnel4(ray.d.dot(ng).abs(), n1, n2);
        tr = tr.mul(V3::splat(m_to.tint).scale(Vec4::ONE - f));
        stack = cr.after;
        // Lanes dimmed below 10⁻⁴ are dark.
        let faint = max4(tr).cmplt(Vec4::splat(1e-4)).bitmask() & live;
        for k in (0..4).filter(|k| faint & (1 << k) != 0) {
            tr_out.set_lane(k, Vec3::ZERO);
        }
        live &= !faint;
        if live == 0 {
            return;
        }
    }
    for k in (0..4).filter(|k| live & (1 << k) != 0) {
        tr_out.set_lane(k, Vec3::ZERO);
    }
}
