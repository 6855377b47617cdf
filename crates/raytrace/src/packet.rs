//! Four pixel samples at once: their primary rays, and the direct light of those that end on an
//! opaque surface — most of a frame's samples (the floor and walls around a liquid) — are traced
//! side by side in structure-of-arrays form, four lanes per SSE instruction. Lanes that all
//! enter the same glass ball or liquid go on together below it (`glass`). Every lane computes
//! exactly what the scalar integrator computes, operation for operation (same order, same IEEE
//! results, the same random draws in the same order), so the image is the same bytes either
//! way; a lane whose sample needs more (a mirror, a light seen directly, a face seen from the
//! wrong side, lanes that part) continues in the scalar integrator from the hit found here.
//! Four lanes on one plane, box or ball with a plain material are shaded together; mixed lanes
//! are prepared one by one and lit together. Scenes with an absorbing atmosphere, more than a
//! handful of solids or area lights of more than [`MAX_CELLS`] cells take the scalar path (the
//! render driver's [`LanePlan`](crate::plan::LanePlan)).
//!
//! The tests `packets_match_scalar_*` render scenes both ways and compare every pixel's bits;
//! `four_lane_hits_are_the_scalar_hits` compares the intersection lane by lane.
//!
//! Written up in `docs/rendering.md` §9.

use glam::{BVec4A, Vec3, Vec4};

use crate::camera::Camera;
use crate::geometry::{Analytic, Ray};
use crate::integrator::{MediumStack, RAY_EPSILON, RayKind, Recorder, Tracer, gather_coin};
use crate::light::LightSource;
use crate::photon::GlobalMap;
use crate::plan::MAX_CELLS;
use crate::sampler::pair;
use crate::world::{Hit, HitKind, Surface, World};

mod glass;

/// Four 3-vectors, one per lane.
#[derive(Debug, Clone, Copy)]
struct V3 {
    x: Vec4,
    y: Vec4,
    z: Vec4,
}

impl V3 {
    #[inline(always)]
    fn splat(v: Vec3) -> V3 {
        V3 {
            x: Vec4::splat(v.x),
            y: Vec4::splat(v.y),
            z: Vec4::splat(v.z),
        }
    }
    #[inline(always)]
    fn lanes(v: [Vec3; 4]) -> V3 {
        V3 {
            x: Vec4::new(v[0].x, v[1].x, v[2].x, v[3].x),
            y: Vec4::new(v[0].y, v[1].y, v[2].y, v[3].y),
            z: Vec4::new(v[0].z, v[1].z, v[2].z, v[3].z),
        }
    }
    #[inline(always)]
    fn lane(&self, i: usize) -> Vec3 {
        Vec3::new(self.x[i], self.y[i], self.z[i])
    }
    /// As `Vec3::dot`: `(x·x') + (y·y') + (z·z')`, left to right.
    #[inline(always)]
    fn dot(self, o: V3) -> Vec4 {
        self.x * o.x + self.y * o.y + self.z * o.z
    }
    #[inline(always)]
    fn add(self, o: V3) -> V3 {
        V3 {
            x: self.x + o.x,
            y: self.y + o.y,
            z: self.z + o.z,
        }
    }
    #[inline(always)]
    fn sub(self, o: V3) -> V3 {
        V3 {
            x: self.x - o.x,
            y: self.y - o.y,
            z: self.z - o.z,
        }
    }
    #[inline(always)]
    fn mul(self, o: V3) -> V3 {
        V3 {
            x: self.x * o.x,
            y: self.y * o.y,
            z: self.z * o.z,
        }
    }
    /// As `f32 * Vec3` (and `Vec3 * f32`): every component times the lane's scalar.
    #[inline(always)]
    fn scale(self, s: Vec4) -> V3 {
        V3 {
            x: self.x * s,
            y: self.y * s,
            z: self.z * s,
        }
    }
    /// As `Vec3 / f32`.
    #[inline(always)]
    fn div(self, s: Vec4) -> V3 {
        V3 {
            x: self.x / s,
            y: self.y / s,
            z: self.z / s,
        }
    }
    #[inline(always)]
    fn neg(self) -> V3 {
        V3 {
            x: -self.x,
            y: -self.y,
            z: -self.z,
        }
    }
    /// `self` where `m` is set, else `other`.
    #[inline(always)]
    fn select(self, m: BVec4A, other: V3) -> V3 {
        V3 {
            x: Vec4::select(m, self.x, other.x),
            y: Vec4::select(m, self.y, other.y),
            z: Vec4::select(m, self.z, other.z),
        }
    }
    #[inline(always)]
    fn set_lane(&mut self, i: usize, v: Vec3) {
        self.x[i] = v.x;
        self.y[i] = v.y;
        self.z[i] = v.z;
    }
    /// As `Vec3::min` (`a < b ? a : b` per component).
    #[inline(always)]
    fn min(self, o: V3) -> V3 {
        V3 {
            x: Vec4::select(self.x.cmplt(o.x), self.x, o.x),
            y: Vec4::select(self.y.cmplt(o.y), self.y, o.y),
            z: Vec4::select(self.z.cmplt(o.z), self.z, o.z),
        }
    }
    /// As `Vec3::max` (`a > b ? a : b` per component).
    #[inline(always)]
    fn max(self, o: V3) -> V3 {
        V3 {
            x: Vec4::select(self.x.cmpgt(o.x), self.x, o.x),
            y: Vec4::select(self.y.cmpgt(o.y), self.y, o.y),
            z: Vec4::select(self.z.cmpgt(o.z), self.z, o.z),
        }
    }
}

/// Lane-wise square root (IEEE, as `f32::sqrt`).
#[inline(always)]
fn sqrt4(v: Vec4) -> Vec4 {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::{__m128, _mm_sqrt_ps};
        // SAFETY: SSE is part of the x86-64 baseline.
        Vec4::from(unsafe { _mm_sqrt_ps(__m128::from(v)) })
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        Vec4::from_array(v.to_array().map(f32::sqrt))
    }
}

/// `a > b ? a : b`, the comparison of `Vec3::max_element`.
#[inline(always)]
fn gt_max(a: Vec4, b: Vec4) -> Vec4 {
    Vec4::select(a.cmpgt(b), a, b)
}

/// `a < b ? a : b`, the comparison of `Vec3::min_element`.
#[inline(always)]
fn lt_min(a: Vec4, b: Vec4) -> Vec4 {
    Vec4::select(a.cmplt(b), a, b)
}

/// Four rays: origins, unit directions and reciprocal directions (as [`Ray::new`]).
#[derive(Debug, Clone, Copy)]
struct Ray4 {
    o: V3,
    d: V3,
    inv: V3,
}

impl Ray4 {
    #[inline(always)]
    fn new(o: V3, d: V3) -> Ray4 {
        let one = Vec4::ONE;
        Ray4 {
            o,
            d,
            inv: V3 {
                x: one / d.x,
                y: one / d.y,
                z: one / d.z,
            },
        }
    }
    #[inline(always)]
    fn ray(&self, i: usize) -> Ray {
        Ray {
            origin: self.o.lane(i),
            dir: self.d.lane(i),
            inv_dir: self.inv.lane(i),
        }
    }
}

/// What a lane's ray hit: `kind` is meaningful where `hit` is set.
struct Hits4 {
    t: Vec4,
    hit: BVec4A,
    kind: [HitKind; 4],
}

impl Hits4 {
    #[inline(always)]
    fn take(&mut self, t: Vec4, mask: BVec4A, kind: HitKind) {
        // As the scalar `take`: a hit nearer than the best so far replaces it.
        let better = mask & t.cmplt(self.t);
        let bits = better.bitmask();
        if bits != 0 {
            self.t = Vec4::select(better, t, self.t);
            self.hit |= better;
            for (i, k) in self.kind.iter_mut().enumerate() {
                if bits & (1 << i) != 0 {
                    *k = kind;
                }
            }
        }
    }
    fn get(&self, i: usize) -> Option<Hit> {
        (self.hit.bitmask() & (1 << i) != 0).then(|| Hit {
            t: self.t[i],
            kind: self.kind[i],
        })
    }
}

/// As [`World::intersect`] for four rays, each in its lane's `(t_min, t_max)`. The parts tested
/// lane by lane (capsules and plates, the mesh) are walked only for the lanes in `live` (bit k
/// for lane k): the others' hits are not wanted, and may then miss those parts.
#[inline(always)]
fn intersect4(world: &World, r: &Ray4, t_min: Vec4, t_max: Vec4, lights: bool, live: u32) -> Hits4 {
    let mut h = Hits4 {
        t: t_max,
        hit: BVec4A::splat(false),
        kind: [HitKind::Object(0); 4],
    };
    let d = &world.direct;
    for &(center, radius, i) in &d.spheres {
        // As `sphere_hit(origin − centre, dir, radius, t_min)`.
        let oc = r.o.sub(V3::splat(center));
        let b = oc.dot(r.d);
        let f = oc.sub(r.d.scale(b));
        let r2 = Vec4::splat(radius * radius);
        let disc = r2 - f.dot(f);
        let ok = !disc.cmplt(Vec4::ZERO);
        if !ok.any() {
            continue;
        }
        let c = oc.dot(oc) - r2;
        let q = -b - sqrt4(disc).copysign(b);
        let nz = q.cmpne(Vec4::ZERO);
        let t0 = Vec4::select(nz, c / q, Vec4::ZERO);
        let t1 = Vec4::select(nz, q, Vec4::ZERO);
        let le = t0.cmple(t1);
        let (a, z) = (Vec4::select(le, t0, t1), Vec4::select(le, t1, t0));
        let a_ok = a.cmpgt(t_min);
        let t = Vec4::select(a_ok, a, z);
        h.take(t, ok & (a_ok | z.cmpgt(t_min)), HitKind::Object(i));
    }
    for &(min, max, i) in &d.boxes {
        // As `slab_hit(origin, inv_dir, min, max, t_min)`.
        let t0 = V3::splat(min).sub(r.o).mul(r.inv);
        let t1 = V3::splat(max).sub(r.o).mul(r.inv);
        let lo = t0.min(t1);
        let hi = t0.max(t1);
        let near = gt_max(lo.x, gt_max(lo.y, lo.z));
        let far = lt_min(hi.x, lt_min(hi.y, hi.z));
        let ok = !near.cmpgt(far);
        let n_ok = near.cmpgt(t_min);
        let t = Vec4::select(n_ok, near, far);
        h.take(t, ok & (n_ok | far.cmpgt(t_min)), HitKind::Object(i));
    }
    let droplets = !world.droplet_bvh.nodes.is_empty();
    if !d.others.is_empty() || !world.slot_prims.is_empty() || droplets {
        for lane in (0..4).filter(|k| live & (1 << k) != 0) {
            let ray = r.ray(lane);
            let (lo, mut hi) = (t_min[lane], h.t[lane]);
            for &i in &d.others {
                if let Some(t) = world.intersect_object(i, &ray, lo, hi)
                    && t < hi
                {
                    hi = t;
                    h.take_lane(lane, t, HitKind::Object(i));
                }
            }
            if droplets && let Some(hit) = world.intersect_droplets(&ray, lo, hi) {
                hi = hit.t;
                h.take_lane(lane, hit.t, hit.kind);
            }
            if !world.slot_prims.is_empty()
                && let Some(hit) = world.intersect_triangles(&ray, lo, hi)
            {
                h.take_lane(lane, hit.t, hit.kind);
            }
        }
    }
    for (i, (plane, _)) in world.planes.iter().enumerate() {
        let n = V3::splat(plane.normal);
        let denom = r.d.dot(n);
        let t = V3::splat(plane.point).sub(r.o).dot(n) / denom;
        let ok = !denom.abs().cmplt(Vec4::splat(1e-12)) & t.cmpgt(t_min);
        h.take(t, ok, HitKind::Plane(i as u32));
    }
    if lights {
        for (i, l) in world.lights.iter().enumerate() {
            if let LightSource::Area {
                center,
                normal,
                u_dual,
                v_dual,
                ..
            } = *l
            {
                let n = V3::splat(normal);
                let denom = r.d.dot(n);
                let t = V3::splat(center).sub(r.o).dot(n) / denom;
                let ok = !denom.abs().cmplt(Vec4::splat(1e-12)) & !t.cmple(t_min) & !t.cmpge(h.t);
                if !ok.any() {
                    continue;
                }
                let dd = r.o.add(r.d.scale(t)).sub(V3::splat(center));
                let one = Vec4::ONE;
                let inside = dd.dot(V3::splat(u_dual)).abs().cmple(one)
                    & dd.dot(V3::splat(v_dual)).abs().cmple(one);
                h.take(t, ok & inside, HitKind::Light(i as u32));
            }
        }
    }
    h
}

impl Hits4 {
    #[inline(always)]
    fn take_lane(&mut self, lane: usize, t: f32, kind: HitKind) {
        self.t[lane] = t;
        self.kind[lane] = kind;
        let bits = self.hit.bitmask() | 1 << lane;
        self.hit = BVec4A::from_array(std::array::from_fn(|i| bits & (1 << i) != 0));
    }
}

/// As [`Camera::ray`] for four image points.
#[inline(always)]
fn camera4(camera: &Camera, px: Vec4, py: Vec4) -> Ray4 {
    let two = Vec4::splat(2.0);
    let one = Vec4::ONE;
    let sx = two * px * Vec4::splat(camera.inv_width) - one;
    let sy = one - two * py * Vec4::splat(camera.inv_height);
    let d = V3::splat(camera.forward)
        .add(V3::splat(camera.right).scale(sx))
        .add(V3::splat(camera.up).scale(sy));
    // `normalize`: times the reciprocal of the length.
    let d = d.scale(one / sqrt4(d.dot(d)));
    Ray4::new(V3::splat(camera.origin), d)
}

/// Colours of four lanes and which lanes have one (bit k for lane k; the others are invalid
/// samples or not traced).
type Lanes = (V3, u32);

/// A pixel's running sums of valid, finite sample colours, in four lanes: sample `s` adds to
/// lane `s mod 4`, whether it was traced in a lane group or alone, so both give the same bits.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Accum {
    sum: V3,
    n: u32,
}

impl Default for Accum {
    fn default() -> Accum {
        Accum {
            sum: V3::splat(Vec3::ZERO),
            n: 0,
        }
    }
}

impl Accum {
    /// Adds the colour of sample `s` when it is valid and finite.
    #[inline]
    pub(crate) fn add(&mut self, s: usize, c: Option<Vec3>) {
        if let Some(c) = c.filter(|c| c.is_finite()) {
            let k = s % 4;
            self.sum.set_lane(k, self.sum.lane(k) + c);
            self.n += 1;
        }
    }

    /// Adds four samples, lane `k` being sample `4i + k`.
    #[inline(always)]
    fn add4(&mut self, (c, valid): Lanes) {
        let finite = c.x.is_finite_mask() & c.y.is_finite_mask() & c.z.is_finite_mask();
        let m = valid & finite.bitmask();
        self.sum = self.sum.add(c).select(lane_mask(m), self.sum);
        self.n += m.count_ones();
    }

    /// The sum over all lanes, `(l0 + l1) + (l2 + l3)`, and the number of samples in it.
    pub(crate) fn total(&self) -> (Vec3, u32) {
        let l = |k| self.sum.lane(k);
        ((l(0) + l(1)) + (l(2) + l(3)), self.n)
    }
}

/// The lanes of a bit mask.
#[inline(always)]
fn lane_mask(bits: u32) -> BVec4A {
    BVec4A::from_array(std::array::from_fn(|k| bits & (1 << k) != 0))
}

/// Traces the primary rays of pixel `(x, y)` through its four sub-pixel points `pixel_pts`
/// (with area-light offsets `offsets`), each exactly as [`Tracer::radiance`] would for the ray
/// [`Camera::ray`] gives, into `acc`.
pub(crate) fn primary4<R: Recorder>(
    tracer: &mut Tracer<'_, R>,
    camera: &Camera,
    (x, y): (u32, u32),
    pixel_pts: &[[f32; 2]],
    offsets: &[[f32; 2]],
    acc: &mut Accum,
) {
    let world = tracer.world;
    let (fx, fy) = (Vec4::splat(x as f32), Vec4::splat(y as f32));
    let px = fx
        + Vec4::new(
            pixel_pts[0][0],
            pixel_pts[1][0],
            pixel_pts[2][0],
            pixel_pts[3][0],
        );
    let py = fy
        + Vec4::new(
            pixel_pts[0][1],
            pixel_pts[1][1],
            pixel_pts[2][1],
            pixel_pts[3][1],
        );
    let r4 = camera4(camera, px, py);
    let hits = intersect4(
        world,
        &r4,
        Vec4::ZERO,
        Vec4::splat(f32::INFINITY),
        true,
        0b1111,
    );
    let g = glass::Group {
        r4,
        live: 0b1111,
        stack: MediumStack::default(),
        depth: 0,
        weight: V3::splat(Vec3::ONE),
        kind: RayKind::Primary,
    };
    let lanes = if tracer.plan.glass_lanes && glass::crossing_together(world, &hits) {
        // All four into the same glass ball or liquid: split and refracted together (`glass`).
        glass::after4(tracer, &g, &hits, offsets)
    } else {
        shade4(tracer, &g, &hits, offsets)
    };
    acc.add4(lanes);
}

/// As [`Tracer::radiance_after`] for the lanes of `g` (in non-absorbing media) once their first
/// hits are known: lanes on plain opaque surfaces are lit together, the others traced one by
/// one.
fn shade4<R: Recorder>(
    tracer: &mut Tracer<'_, R>,
    g: &glass::Group,
    hits: &Hits4,
    offsets: &[[f32; 2]],
) -> Lanes {
    let world = tracer.world;
    // As the scalar `(ZERO + local) * atten`, the attenuation 1 in these media.
    let (zero, one) = (V3::splat(Vec3::ZERO), V3::splat(Vec3::ONE));
    let local = |c: V3| zero.add(c).mul(one);
    let mut out = (zero, 0);
    if hits.hit.bitmask() & g.live == 0 {
        // Nothing hit (the sky): the background through non-absorbing media.
        tracer.rays += u64::from(g.live.count_ones());
        return (V3::splat(world.settings.background * Vec3::ONE), g.live);
    }
    if tracer.plan.light_cells > 0 && !all_plain(world, g, hits) {
        // A lane the scalar integrator takes would draw its light jitters before the plain
        // lanes draw theirs: all four go one by one, in sample order.
        return glass::one_by_one(tracer, g, hits, offsets);
    }
    let shaded = if g.live == 0b1111 {
        uniform(world, &g.r4, hits, g.depth > 0)
    } else {
        None
    };
    let sh = match shaded {
        Some(sh) => {
            tracer.rays += 4;
            // Black lanes return their ambient term at once, as the scalar `local` does.
            out = (local(sh.base), 0b1111);
            sh
        }
        None => lane_by_lane(tracer, g, hits, offsets, &mut out),
    };
    let lit = sh.mask.bitmask();
    if lit != 0 {
        let c = direct4(tracer, &sh, &g.r4, offsets, g.stack);
        out.0 = local(c).select(sh.mask, out.0);
        out.1 |= lit;
    }
    out
}

/// A hit the four-lane shading takes for a lane of weight `w`: an opaque, non-mirror surface (a
/// faint mirror too, where this lane's weight does not trace its reflection).
#[inline(always)]
fn plain_for(world: &World, kind: HitKind, w: Vec3) -> Option<u32> {
    plain_material(world, kind).filter(|&m| {
        let refl = world.materials[m as usize].reflectivity;
        !(refl > 0.0 && (w * refl).max_element() >= world.settings.min_energy)
    })
}

/// Whether every live lane of `g` missed or hit a surface [`plain_for`] takes.
fn all_plain(world: &World, g: &glass::Group, hits: &Hits4) -> bool {
    (0..4).filter(|k| g.live & (1 << k) != 0).all(|k| {
        hits.get(k)
            .is_none_or(|h| plain_for(world, h.kind, g.weight.lane(k)).is_some())
    })
}

/// As the scalar `local` for the lanes of `sh` (area lights at the lanes' stratified `offsets`
/// when single-sample, at jittered cells otherwise; point lights; shadow rays starting in the
/// media `stack`): ambient plus direct light.
#[inline(always)]
fn direct4<R: Recorder>(
    tracer: &mut Tracer<'_, R>,
    sh: &Shade4,
    r4: &Ray4,
    offsets: &[[f32; 2]],
    stack: MediumStack,
) -> V3 {
    if tracer.plan.light_cells == 0 {
        return lights4(tracer, sh, r4, offsets, stack, &[]);
    }
    // The cells' jitters, drawn lane after lane in the order the scalar `local` of each sample
    // draws them (light after light, row after row); only scenes with such lights fill a table.
    let mut jitter = [[[0.0f32; 2]; MAX_CELLS]; 4];
    for (k, cells) in jitter.iter_mut().enumerate() {
        if sh.mask.bitmask() & (1 << k) != 0 {
            for cell in &mut cells[..tracer.plan.light_cells] {
                *cell = pair(tracer.rng);
            }
        }
    }
    lights4(tracer, sh, r4, offsets, stack, &jitter)
}

/// [`direct4`] with the lanes' cell jitters drawn (`jitter[k][cell]`; empty without
/// multi-sample lights).
///
/// This is the scalar `Tracer::local` (integrator.rs) over four lanes, kept as a second copy
/// for speed: the point lights' and area-light cells' terms and their shadow rays run in SSE
/// lanes, which a per-sample call of the scalar code cannot do (it took the glass-sphere frame
/// from 375 M to 229 M instructions). The two are pinned together bit for bit by the
/// `packets_match_scalar_*` tests (every pixel's bits and ray count, four lanes against one by
/// one, on scenes with point lights, single- and multi-cell area lights, lobes and checkers); a
/// change to either must be made to both.
#[inline(always)]
fn lights4<R: Recorder>(
    tracer: &mut Tracer<'_, R>,
    sh: &Shade4,
    r4: &Ray4,
    offsets: &[[f32; 2]],
    stack: MediumStack,
    jitter: &[[[f32; 2]; MAX_CELLS]],
) -> V3 {
    let world = tracer.world;
    let mut c = sh.base;
    let mut drawn = 0;
    for light in &world.lights {
        match *light {
            LightSource::Point {
                position,
                intensity,
            } => {
                let l = V3::splat(position).sub(sh.p);
                let d2 = l.dot(l);
                let d = sqrt4(d2);
                let ldir = l.div(d);
                let cos_i = ldir.dot(sh.ns);
                let zero = Vec4::ZERO;
                let lit = sh.mask & !ldir.dot(sh.ng).cmple(zero) & !cos_i.cmple(zero);
                if lit.any() {
                    let brdf = brdf4(world, sh, &ldir, r4);
                    let term = V3::splat(intensity).div(d2).scale(cos_i).mul(brdf);
                    light_point(tracer, sh, stack, &mut c, (ldir, d, lit, term));
                }
            }
            LightSource::Area {
                center,
                u,
                v,
                normal,
                gx,
                gy,
                sample_radiance: scale,
                inv_grid: [inv_gx, inv_gy],
                ..
            } => {
                let area = AreaPoint {
                    center,
                    u,
                    v,
                    normal,
                    scale,
                };
                if gx * gy == 1 {
                    // One sample: the stratified offset each pixel sample owns.
                    let lane = |i: usize| Vec4::from_array(std::array::from_fn(|k| offsets[k][i]));
                    area.light(tracer, sh, r4, stack, &mut c, lane(0), lane(1));
                    continue;
                }
                let (inv_gx, inv_gy) = (Vec4::splat(inv_gx), Vec4::splat(inv_gy));
                for j in 0..gy {
                    for i in 0..gx {
                        let cell = |axis: usize| {
                            Vec4::from_array(std::array::from_fn(|k| jitter[k][drawn][axis]))
                        };
                        let s = (Vec4::splat(i as f32) + cell(0)) * inv_gx;
                        let t = (Vec4::splat(j as f32) + cell(1)) * inv_gy;
                        drawn += 1;
                        area.light(tracer, sh, r4, stack, &mut c, s, t);
                    }
                }
            }
        }
    }
    if let Some(map) = tracer.caustics {
        // As the scalar `local`: Lambert × the caustic photons' irradiance, lane by lane.
        let mut lanes = [Vec3::ZERO; 4];
        for (k, lane) in lanes.iter_mut().enumerate() {
            *lane = c.lane(k);
            if sh.mask.bitmask() & (1 << k) != 0 {
                let e = map.irradiance_at(tracer.memo.as_deref_mut(), sh.p.lane(k), sh.ng.lane(k));
                *lane += sh.diffuse.lane(k) * e;
            }
        }
        c = V3::lanes(lanes);
    }
    if let Some(g) = tracer.indirect {
        // As the scalar `local`: the gather rays of each lane's point, one lane at a time.
        let rays = tracer.gather_rays;
        let casts: [u32; 4] = std::array::from_fn(|k| {
            let lit = sh.mask.bitmask() & (1 << k) != 0;
            if lit && sh.diffuse.lane(k) != Vec3::ZERO {
                GlobalMap::gather_count(rays, gather_coin(offsets[k]))
            } else {
                0
            }
        });
        if casts != [0; 4] {
            let mut lanes = [Vec3::ZERO; 4];
            for (k, lane) in lanes.iter_mut().enumerate() {
                *lane = c.lane(k);
                if casts[k] > 0 {
                    let at = (sh.p.lane(k), sh.ng.lane(k));
                    let e = g.incident(world, at, stack, casts[k], rays);
                    *lane += sh.diffuse.lane(k) * (std::f32::consts::PI * e);
                    tracer.rays += u64::from(casts[k]);
                }
            }
            c = V3::lanes(lanes);
        }
    }
    c
}

/// An area light as its points are lit from: centre, half-edges, normal and the radiance of
/// one cell's sample.
struct AreaPoint {
    center: Vec3,
    u: Vec3,
    v: Vec3,
    normal: Vec3,
    scale: Vec3,
}

impl AreaPoint {
    /// As `area_term` and its shadow ray at the cell coordinates (s, t) of each lane, added
    /// into `c`.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn light<R: Recorder>(
        &self,
        tracer: &mut Tracer<'_, R>,
        sh: &Shade4,
        r4: &Ray4,
        stack: MediumStack,
        c: &mut V3,
        s: Vec4,
        t: Vec4,
    ) {
        let (two, one) = (Vec4::splat(2.0), Vec4::ONE);
        let q = V3::splat(self.center)
            .add(V3::splat(self.u).scale(two * s - one))
            .add(V3::splat(self.v).scale(two * t - one));
        let l = q.sub(sh.p);
        let d2 = l.dot(l);
        let d = sqrt4(d2);
        let ldir = l.div(d);
        let cos_l = -ldir.dot(V3::splat(self.normal));
        let cos_i = ldir.dot(sh.ns);
        let zero = Vec4::ZERO;
        // `!(x <= 0)` rather than `x > 0`, as the scalar test (a NaN passes both).
        let lit = sh.mask & !cos_l.cmple(zero) & !cos_i.cmple(zero) & !ldir.dot(sh.ng).cmple(zero);
        if lit.any() {
            let geo = cos_l * cos_i / d2;
            let brdf = brdf4(tracer.world, sh, &ldir, r4);
            let term = V3::splat(self.scale).scale(geo).mul(brdf);
            let dist = d * Vec4::splat(1.0 - 1e-5);
            light_point(tracer, sh, stack, c, (ldir, dist, lit, term));
        }
    }
}

/// The lanes' BRDFs towards `ldir`: Lambert, plus the Phong lobes of those that have one.
#[inline(always)]
fn brdf4(world: &World, sh: &Shade4, ldir: &V3, r4: &Ray4) -> V3 {
    if sh.spec.iter().any(Option::is_some) {
        with_lobes(world, sh, ldir, r4, sh.diffuse)
    } else {
        sh.diffuse
    }
}

/// One light point's contribution to the lanes `lit` of `sh` (direction, shadow-ray length and
/// unshadowed term per lane), added into `c` where the shadow ray lets light through: 1 past
/// nothing, 0 at an opaque surface, the scalar shadow ray's transmittance through glass.
#[inline(always)]
fn light_point<R: Recorder>(
    tracer: &mut Tracer<'_, R>,
    sh: &Shade4,
    stack: MediumStack,
    c: &mut V3,
    (ldir, dist, lit, term): (V3, Vec4, BVec4A, V3),
) {
    let world = tracer.world;
    let zero = Vec4::ZERO;
    let shadow_ray = Ray4::new(sh.p, ldir);
    let lit_bits = lit.bitmask();
    let shadow = intersect4(world, &shadow_ray, zero, dist, false, lit_bits);
    let blocked = shadow.hit.bitmask() & lit_bits;
    let (mut dark, mut glass) = ([false; 4], 0u32);
    for (k, d) in dark.iter_mut().enumerate() {
        if blocked & (1 << k) != 0 {
            if opaque(world, shadow.kind[k]) {
                *d = true;
            } else {
                glass |= 1 << k;
            }
        }
    }
    if tracer.caustics.is_some() {
        // As the scalar shadow ray with caustics on: transparent surfaces stop it.
        for (k, d) in dark.iter_mut().enumerate() {
            *d |= glass & (1 << k) != 0;
        }
        glass = 0;
    }
    tracer.rays += u64::from((lit_bits & !glass).count_ones());
    let dark = BVec4A::from_array(dark);
    let t = Vec4::select(dark, Vec4::ZERO, Vec4::ONE);
    let mut tr = V3 { x: t, y: t, z: t };
    if glass != 0 {
        glass::shadow4(tracer, &shadow_ray, &shadow, glass, dist, stack, &mut tr);
    }
    // As the scalar `local`: a dark shadow adds nothing.
    let dark = tr.x.cmpeq(zero) & tr.y.cmpeq(zero) & tr.z.cmpeq(zero);
    *c = c.add(tr.mul(term)).select(lit & !dark, *c);
}

/// The diffuse BRDFs `brdf` plus the Phong lobes of the lanes that have one, towards `ldir`
/// (kept out of line: most surfaces have none).
#[inline(never)]
fn with_lobes(world: &World, sh: &Shade4, ldir: &V3, r4: &Ray4, brdf: V3) -> V3 {
    let mut lanes = [Vec3::ZERO; 4];
    for (k, lane) in lanes.iter_mut().enumerate() {
        *lane = brdf.lane(k);
        if let Some(m) = sh.spec[k] {
            let mat = &world.materials[m as usize];
            let spec_norm = (mat.shininess + 2.0) * 0.5 * std::f32::consts::FRAC_1_PI;
            let r = crate::optics::reflect(-ldir.lane(k), sh.ns.lane(k));
            let cos_a = r.dot(-r4.d.lane(k)).max(0.0);
            *lane += mat.specular * spec_norm * cos_a.powf(mat.shininess);
        }
    }
    V3::lanes(lanes)
}

/// Four shaded points awaiting their direct light: the lanes in `mask`, their points (already
/// offset off the surface), shading and geometric normals (facing the ray), Lambert BRDFs
/// ρ/π, ambient terms, and the materials of those with a Phong lobe.
struct Shade4 {
    mask: BVec4A,
    p: V3,
    ns: V3,
    ng: V3,
    diffuse: V3,
    base: V3,
    spec: [Option<u32>; 4],
}

/// The material of an opaque, non-mirror hit (`None` when the scalar integrator must take it).
#[inline(always)]
fn plain_material(world: &World, kind: HitKind) -> Option<u32> {
    let material = match kind {
        HitKind::Object(i) => match world.objects[i as usize].surface {
            Surface::Opaque { material } => material,
            _ => return None,
        },
        HitKind::Plane(i) => world.planes[i as usize].1,
        _ => return None,
    };
    let m = &world.materials[material as usize];
    // As the scalar test for tracing a mirror ray at weight 1.
    (!(m.reflectivity > 0.0 && m.reflectivity >= world.settings.min_energy)).then_some(material)
}

/// All four rays on the same plane or axis-aligned box or sphere with a plain (no mirror, no
/// lobe) material: the shading inputs in SoA, as the scalar code computes them lane by lane.
/// Below the first hit (`deep`, where the lanes' weights decide whether a faint mirror is
/// traced) only materials without any reflectivity.
#[inline(always)]
fn uniform(world: &World, r: &Ray4, hits: &Hits4, deep: bool) -> Option<Shade4> {
    if !hits.hit.all() || hits.kind.iter().any(|&k| k != hits.kind[0]) {
        return None;
    }
    let material = plain_material(world, hits.kind[0])?;
    let mat = &world.materials[material as usize];
    if mat.specular != Vec3::ZERO || (deep && mat.reflectivity != 0.0) {
        return None;
    }
    let p = r.o.add(r.d.scale(hits.t));
    let ng = match hits.kind[0] {
        HitKind::Plane(i) => V3::splat(world.planes[i as usize].0.normal),
        HitKind::Object(i) => match world.objects[i as usize].shape {
            Analytic::Box { min, max } => box_normal4(
                p.sub(V3::splat(0.5 * (min + max))),
                V3::splat(0.5 * (max - min)),
            ),
            Analytic::Sphere { center, radius } if radius > 0.0 => {
                p.sub(V3::splat(center)).scale(Vec4::splat(radius.recip()))
            }
            _ => return None,
        },
        _ => return None,
    };
    // Shading normal = geometric normal on solids: both face the ray together.
    let front = r.d.dot(ng).cmplt(Vec4::ZERO);
    let n_face = ng.select(front, ng.neg());
    let p_out = p.add(n_face.scale(Vec4::splat(RAY_EPSILON)));
    let albedo = albedo4(mat, p_out, n_face)?;
    let base = V3::splat(mat.ambient * world.settings.ambient_light);
    // A black material without a lobe is its ambient term alone.
    let z = Vec4::ZERO;
    let black = albedo.x.cmpeq(z) & albedo.y.cmpeq(z) & albedo.z.cmpeq(z);
    Some(Shade4 {
        mask: !black,
        p: p_out,
        ns: n_face,
        ng: n_face,
        diffuse: albedo.scale(Vec4::splat(std::f32::consts::FRAC_1_PI)),
        base,
        spec: [None; 4],
    })
}

/// As `box_normal`: the unit axis of the nearest face, times the sign of the local coordinate.
#[inline(always)]
fn box_normal4(local: V3, half: V3) -> V3 {
    let abs = |v: Vec4| v.abs();
    let q = V3 {
        x: -abs(half.x - abs(local.x)),
        y: -abs(half.y - abs(local.y)),
        z: -abs(half.z - abs(local.z)),
    };
    let ax = q.x.cmpge(q.y) & q.x.cmpge(q.z);
    let ay = !ax & q.y.cmpge(q.z);
    let az = !ax & !ay;
    let sign = signum4(Vec4::select(
        ax,
        local.x,
        Vec4::select(ay, local.y, local.z),
    ));
    let unit = |m: BVec4A| Vec4::select(m, Vec4::ONE, Vec4::ZERO) * sign;
    V3 {
        x: unit(ax),
        y: unit(ay),
        z: unit(az),
    }
}

/// As `f32::signum`: ±1 by the sign bit, NaN for NaN.
#[inline(always)]
fn signum4(v: Vec4) -> Vec4 {
    Vec4::select(v.cmpne(v), v, Vec4::ONE.copysign(v))
}

/// As `Mat::albedo` for four points; `None` when a checker coordinate is too large for the
/// four-lane floor (the scalar one takes it then).
#[inline(always)]
fn albedo4(mat: &crate::world::Mat, p: V3, ng: V3) -> Option<V3> {
    let (Some(ch), inv) = (mat.checker, mat.inv_checker) else {
        return Some(V3::splat(mat.diffuse));
    };
    if inv == 0.0 {
        return Some(V3::splat(mat.diffuse));
    }
    let a = V3 {
        x: ng.x.abs(),
        y: ng.y.abs(),
        z: ng.z.abs(),
    };
    let by_x = a.x.cmpge(a.y) & a.x.cmpge(a.z);
    let by_y = !by_x & a.y.cmpge(a.z);
    let x = Vec4::select(by_x, p.y, p.x);
    let y = Vec4::select(by_x | by_y, p.z, p.y);
    let inv = Vec4::splat(inv);
    let odd = odd_sum_of_floors(x * inv, y * inv)?;
    Some(V3::splat(mat.diffuse).select(!odd, V3::splat(ch.color)))
}

/// Whether ⌊a⌋ + ⌊b⌋ is odd, per lane (as `fast_floor`); `None` beyond ±2³⁰.
#[inline(always)]
fn odd_sum_of_floors(a: Vec4, b: Vec4) -> Option<BVec4A> {
    let limit = Vec4::splat(1_073_741_824.0);
    // Also refuses NaN (the comparison fails).
    if !(a.abs().cmplt(limit) & b.abs().cmplt(limit)).all() {
        return None;
    }
    Some(odd_floor_sum(a, b))
}

/// ⌊a⌋ + ⌊b⌋ odd, per lane, for |a|, |b| < 2³⁰ (as `fast_floor`: truncate, minus one where
/// that rounded up).
#[inline(always)]
fn odd_floor_sum(a: Vec4, b: Vec4) -> BVec4A {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: SSE2 is part of the x86-64 baseline; lane-wise conversions and integer arithmetic.
    unsafe {
        use std::arch::x86_64::{
            __m128, __m128i, _mm_add_epi32, _mm_and_si128, _mm_castps_si128, _mm_castsi128_ps,
            _mm_cmpeq_epi32, _mm_cmpgt_ps, _mm_cvtepi32_ps, _mm_cvttps_epi32, _mm_set1_epi32,
        };
        let floor = |x: __m128| -> __m128i {
            let i = _mm_cvttps_epi32(x);
            // −1 (all bits) where the truncation is above x.
            _mm_add_epi32(i, _mm_castps_si128(_mm_cmpgt_ps(_mm_cvtepi32_ps(i), x)))
        };
        let sum = _mm_add_epi32(floor(a.into()), floor(b.into()));
        let one = _mm_set1_epi32(1);
        // All bits (a NaN) where odd, zero where even.
        let odd = _mm_castsi128_ps(_mm_cmpeq_epi32(_mm_and_si128(sum, one), one));
        Vec4::from(odd).cmpne(Vec4::ZERO)
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        let (fa, fb) = (a.to_array(), b.to_array());
        let floor = |x: f32| {
            let i = x as i32;
            if (i as f32) > x { i - 1 } else { i }
        };
        BVec4A::from_array(std::array::from_fn(|k| {
            (floor(fa[k]) + floor(fb[k])) & 1 != 0
        }))
    }
}

/// The per-lane preparation when the lanes differ: each lane of `g` as the scalar
/// `radiance_after` and `local` would go, the lanes the four-lane path cannot finish traced by
/// the scalar integrator into `out`.
fn lane_by_lane<R: Recorder>(
    tracer: &mut Tracer<'_, R>,
    g: &glass::Group,
    hits: &Hits4,
    offsets: &[[f32; 2]],
    out: &mut Lanes,
) -> Shade4 {
    let world = tracer.world;
    let mut simple = [false; 4];
    let mut p_out = [Vec3::ZERO; 4];
    let mut ns = [Vec3::ZERO; 4];
    let mut ng = [Vec3::ZERO; 4];
    let mut diffuse = [Vec3::ZERO; 4];
    let mut base = [Vec3::ZERO; 4];
    let mut spec: [Option<u32>; 4] = [None; 4];
    for k in (0..4).filter(|k| g.live & (1 << k) != 0) {
        let ray = &g.r4.ray(k);
        let Some(hit) = hits.get(k) else {
            // A miss: the background through non-absorbing media.
            tracer.rays += 1;
            out.0.set_lane(k, world.settings.background * Vec3::ONE);
            out.1 |= 1 << k;
            continue;
        };
        let w = g.weight.lane(k);
        // A mirror that this lane's weight still traces needs the scalar integrator too.
        let Some(material) = plain_for(world, hit.kind, w) else {
            // The scalar integrator from the hit found here (as `radiance` would find it).
            tracer.light_offset = offsets[k];
            let id = tracer.rec.begin(None, g.kind, g.depth, ray, w);
            if let Some(c) = tracer.radiance_after(id, ray, Some(hit), g.stack, g.depth, w) {
                out.0.set_lane(k, c);
                out.1 |= 1 << k;
            }
            continue;
        };
        let mat = &world.materials[material as usize];
        tracer.rays += 1;
        let p = ray.at(hit.t);
        let (g, s, _) = world.surface_at(&hit, p);
        let front = ray.dir.dot(g) < 0.0;
        let n_face = if front { g } else { -g };
        let mut ns_face = if front { s } else { -s };
        if ns_face.dot(ray.dir) >= 0.0 {
            ns_face = n_face;
        }
        let po = p + n_face * RAY_EPSILON;
        base[k] = mat.ambient * world.settings.ambient_light;
        let albedo = mat.albedo(po, n_face);
        let has_spec = mat.specular != Vec3::ZERO;
        if albedo == Vec3::ZERO && !has_spec {
            out.0.set_lane(k, (Vec3::ZERO + base[k]) * Vec3::ONE);
            out.1 |= 1 << k;
            continue;
        }
        simple[k] = true;
        p_out[k] = po;
        ns[k] = ns_face;
        ng[k] = n_face;
        diffuse[k] = albedo * std::f32::consts::FRAC_1_PI;
        if has_spec {
            spec[k] = Some(material);
        }
    }
    Shade4 {
        mask: BVec4A::from_array(simple),
        p: V3::lanes(p_out),
        ns: V3::lanes(ns),
        ng: V3::lanes(ng),
        diffuse: V3::lanes(diffuse),
        base: V3::lanes(base),
        spec,
    }
}

/// Whether a shadow ray stops at this hit (an opaque surface).
#[inline(always)]
fn opaque(world: &World, kind: HitKind) -> bool {
    match kind {
        HitKind::Object(i) => matches!(world.objects[i as usize].surface, Surface::Opaque { .. }),
        HitKind::Plane(_) => true,
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;
    use crate::mesh_gen::uv_sphere;
    use crate::plan::LanePlan;
    use crate::render::{RenderJob, RenderOutcome, render_with};
    use crate::whitted::Whitted;
    use liquidsim_scene::{FaceSides, Mesh, Scene};

    /// Renders `world` with and without the four-lane path; every pixel must have the same bits
    /// and the same rays must be counted.
    fn same_both_ways(world: World, size: u32, spp: u32) {
        let plan = LanePlan::new(&world);
        assert!(plan.packets, "the scene should take the four-lane path");
        let mut job = RenderJob::from_world(&world);
        (job.width, job.height, job.supersamples) = (size, size, spp);
        let run = |plan: LanePlan| match render_with(
            &Whitted::new(&world).with_plan(plan),
            &job,
            None,
            &|_| {},
        ) {
            Ok(RenderOutcome::Complete { film, rays, .. }) => (film, rays),
            _ => panic!("render failed"),
        };
        let (fast, fast_rays) = run(plan);
        let (slow, slow_rays) = run(plan.scalar());
        assert_eq!(fast_rays, slow_rays, "rays traced");
        let mut lit = 0;
        for (i, (a, b)) in fast.pixels.iter().zip(&slow.pixels).enumerate() {
            let (a, b) = (
                a.to_array().map(f32::to_bits),
                b.to_array().map(f32::to_bits),
            );
            assert_eq!(a, b, "pixel {i}");
            lit += usize::from(a != [0; 3]);
        }
        assert!(lit > fast.pixels.len() / 2, "too few lit pixels to compare");
    }

    #[test]
    fn packets_match_scalar_on_the_glass_sphere() {
        // Clear and absorbing (Beer–Lambert inside the ball): the lanes go through it together.
        for name in ["glass_sphere.toml", "glass_sphere_absorbing.toml"] {
            let path = Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../../scenes")
                .join(name);
            let scene = liquidsim_scene::load_scene(&path).expect("bundled scene loads");
            let world = World::new(&scene, &[]).expect("world");
            assert!(
                LanePlan::new(&world).glass_lanes,
                "{name}: lanes should cross the ball together"
            );
            // 6 spp: one lane group of four, then two samples one by one.
            same_both_ways(world, 48, 6);
        }
    }

    #[test]
    fn packets_match_scalar_through_a_liquid_mesh() {
        // The glass-sphere scene with the ball as a coarse liquid mesh (smooth vertex normals,
        // so shading and geometric normals differ): lane groups cross its faces together.
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes/glass_sphere.toml");
        let mut scene = liquidsim_scene::load_scene(&path).expect("bundled scene loads");
        scene.solids.truncate(1);
        scene.fluids[0].refractive_index = 1.33;
        let ball = uv_sphere(
            Vec3::new(0.0, 0.6, 0.0),
            0.5,
            12,
            24,
            FaceSides::fluid_air(0),
        );
        let world = World::new(&scene, &[ball]).expect("world");
        assert!(LanePlan::new(&world).glass_lanes);
        same_both_ways(world, 48, 8);
    }

    #[test]
    fn blurred_glass_keeps_lanes_apart() {
        // A glossy ball draws random numbers below the first hit: lanes leaving the group at
        // different depths would draw them out of the scalar order, so they do not group.
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes/glass_sphere.toml");
        let text = std::fs::read_to_string(&path).expect("bundled scene reads");
        let text = text.replace(
            "refractive_index = 1.33",
            "refractive_index = 1.33\nblur = 0.1",
        );
        let scene = liquidsim_scene::parse_scene(&text, &path).expect("parses");
        let world = World::new(&scene, &[]).expect("world");
        let plan = LanePlan::new(&world);
        assert!(plan.packets && !plan.glass_lanes);
        same_both_ways(world, 32, 8);
    }

    /// Everything the four-lane path hands back or must reproduce: a checker, a Phong lobe, a
    /// faint and a strong mirror (a capsule, tested lane by lane), ambient light, a half-space
    /// wall and a ball (plain chalk or with a lobe), glass the shadows pass through, two area lights, a liquid
    /// mesh with its triangles.
    fn busy_scene(wall: &str, ball: &str) -> (Scene, Vec<Mesh>) {
        let text = r#"
[simulation]
frames = 1
domain = { min = [-3.0, -1.0, -3.0], max = [3.0, 3.0, 3.0] }
[[fluids]]
name = "water"
spacing = 0.05
[[materials]]
name = "floor"
diffuse = [0.3, 0.25, 0.2]
checker = { color = [0.8, 0.8, 0.7], size = 0.25 }
reflectivity = 0.005
[[materials]]
name = "plastic"
diffuse = [0.6, 0.1, 0.1]
specular = [0.4, 0.4, 0.4]
shininess = 30.0
ambient = [0.1, 0.1, 0.1]
[[materials]]
name = "chalk"
diffuse = [0.7, 0.7, 0.6]
[[materials]]
name = "mirror"
diffuse = [0.1, 0.1, 0.1]
reflectivity = 0.6
[[materials]]
name = "glass"
transparent = true
refractive_index = 1.5
diffuse = [0.0, 0.0, 0.0]
[[solids]]
shape = { kind = "box", min = [-3.0, -0.1, -3.0], max = [3.0, 0.0, 3.0] }
material = "floor"
[[solids]]
shape = { kind = "half_space", point = [0.0, 0.0, -2.0], normal = [0.0, 0.0, 1.0] }
material = "WALL"
[[solids]]
shape = { kind = "sphere", center = [1.1, 0.4, -0.6], radius = 0.4 }
material = "BALL"
[[solids]]
shape = { kind = "capsule", a = [-1.2, 0.3, 0.0], b = [-0.6, 0.3, -0.5], radius = 0.2 }
material = "mirror"
[[solids]]
shape = { kind = "sphere", center = [0.3, 0.35, 0.6], radius = 0.35 }
material = "glass"
[camera]
position = [0.0, 1.2, 3.5]
target = [0.0, 0.3, 0.0]
fov_y = 50.0
[[lights]]
kind = "area"
center = [1.0, 2.5, 0.5]
u = [0.4, 0.0, 0.0]
v = [0.0, 0.0, 0.4]
radiance = [10.0, 10.0, 10.0]
sample_density = 1.0
[[lights]]
kind = "area"
center = [-1.5, 2.0, 1.0]
u = [0.3, 0.0, 0.0]
v = [0.0, 0.0, 0.3]
radiance = [6.0, 5.0, 4.0]
sample_density = 1.0
[render]
ambient_light = [0.05, 0.05, 0.05]
background = [0.1, 0.15, 0.2]
max_depth = 6
"#;
        let text = text.replace("WALL", wall).replace("BALL", ball);
        let scene = liquidsim_scene::parse_scene(&text, Path::new("busy.toml")).expect("parses");
        let drop = uv_sphere(
            Vec3::new(-0.3, 0.25, -0.9),
            0.25,
            24,
            48,
            FaceSides::fluid_air(0),
        );
        (scene, vec![drop])
    }

    #[test]
    fn packets_match_scalar_on_a_busy_scene() {
        for (wall, ball) in [("chalk", "plastic"), ("plastic", "chalk")] {
            let (scene, meshes) = busy_scene(wall, ball);
            same_both_ways(World::new(&scene, &meshes).expect("world"), 40, 8);
        }
    }

    #[test]
    fn four_lane_hits_are_the_scalar_hits() {
        // Random rays through the busy scene (every kind of solid, a plane, two lights and a
        // mesh): each lane's first hit equals `World::intersect` to the bit.
        let (scene, meshes) = busy_scene("chalk", "plastic");
        let world = World::new(&scene, &meshes).expect("world");
        let mut rng = liquidsim_scene::rng::Rng::new(11);
        let mut u = || rng.next_f32() * 2.0 - 1.0;
        let (mut hit, mut kinds) = (0, std::collections::BTreeSet::new());
        for i in 0..2000 {
            let rays: [Ray; 4] = std::array::from_fn(|_| {
                let o = Vec3::new(2.0 * u(), 1.0 + u(), 2.0 * u());
                Ray::new(o, Vec3::new(u(), u(), u()).normalize_or(Vec3::Y))
            });
            let r4 = Ray4::new(
                V3::lanes(rays.map(|r| r.origin)),
                V3::lanes(rays.map(|r| r.dir)),
            );
            let (lo, hi, lights) = (0.01 * (i % 3) as f32, 1.0 + (i % 5) as f32, i % 2 == 0);
            let h4 = intersect4(
                &world,
                &r4,
                Vec4::splat(lo),
                Vec4::splat(hi),
                lights,
                0b1111,
            );
            for (k, ray) in rays.iter().enumerate() {
                let scalar = world.intersect(ray, lo, hi, lights);
                let lane = h4.get(k);
                assert_eq!(
                    scalar.map(|h| (h.t.to_bits(), h.kind)),
                    lane.map(|h| (h.t.to_bits(), h.kind))
                );
                if let Some(h) = scalar {
                    hit += 1;
                    kinds.insert(format!("{:?}", std::mem::discriminant(&h.kind)));
                }
            }
        }
        assert!(hit > 2000, "only {hit} hits");
        assert_eq!(kinds.len(), 4, "every kind of hit: {kinds:?}");
    }

    #[test]
    fn lane_floors_are_scalar_floors() {
        let mut rng = liquidsim_scene::rng::Rng::new(2);
        let mut x = || (rng.next_f32() * 2.0 - 1.0) * 1e3;
        let edges = [-2.0, -1.0, -0.5, -0.0, 0.0, 0.5, 1.0, 1e9, -1e9, 2.9999998];
        for i in 0..500 {
            let a: [f32; 4] = std::array::from_fn(|k| {
                if i < 3 {
                    edges[(i * 4 + k) % edges.len()]
                } else {
                    x()
                }
            });
            let b: [f32; 4] = std::array::from_fn(|_| x());
            let lanes = odd_floor_sum(Vec4::from_array(a), Vec4::from_array(b)).bitmask();
            for k in 0..4 {
                let odd = (a[k].floor() as i64 + b[k].floor() as i64) & 1 != 0;
                assert_eq!(lanes & (1 << k) != 0, odd, "{} {}", a[k], b[k]);
            }
        }
    }

    #[test]
    fn scenes_the_lanes_cannot_take_go_one_by_one() {
        // 0.64 m² × 256 per m²: 164 cells, more jitters than a lane keeps.
        let (mut scene, meshes) = busy_scene("chalk", "chalk");
        if let liquidsim_scene::Light::Area { sample_density, .. } = &mut scene.lights[0] {
            *sample_density = 256.0;
        }
        assert!(!LanePlan::new(&World::new(&scene, &meshes).expect("world")).packets);
    }

    #[test]
    fn packets_match_scalar_with_soft_shadows_and_a_point_light() {
        // The busy scene's first light sampled on a jittered grid (0.64 m² × 16 per m²: ten
        // cells, each drawing its jitter from the pixel's stream), a point light beside it.
        for (wall, ball) in [("chalk", "plastic"), ("plastic", "chalk")] {
            let (mut scene, meshes) = busy_scene(wall, ball);
            if let liquidsim_scene::Light::Area { sample_density, .. } = &mut scene.lights[0] {
                *sample_density = 16.0;
            }
            scene.lights.push(liquidsim_scene::Light::Point {
                position: Vec3::new(0.5, 1.5, 1.5),
                intensity: Vec3::splat(2.0),
            });
            let world = World::new(&scene, &meshes).expect("world");
            let plan = LanePlan::new(&world);
            assert!(plan.light_cells > 1 && !plan.glass_lanes);
            same_both_ways(world, 40, 8);
        }
    }
}
