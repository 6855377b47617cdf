//! Light bounced between diffuse surfaces: a global photon map read by final gathering
//! (Jensen 2001, ch. 9; the precomputed irradiance of Christensen 1999).
//!
//! **Photons.** They leave every light over its whole emission (a point light uniformly over
//! the sphere, an area light from a uniform point with a cosine-distributed direction), with
//! power Φ_l / (p_l N) for a light chosen with probability p_l ∝ its power. They walk through
//! glass and liquid as the caustic photons do, and at every diffuse surface they are stored
//! and then survive by Russian roulette: a mirror's reflectivity r goes on as a mirror, a
//! diffuse bounce with probability p_d = min(max ρ, 1 − r) and power × ρ / p_d in a
//! cosine-distributed direction. The map therefore holds the *whole* irradiance of every
//! diffuse point: direct light, caustics and every number of bounces.
//!
//! **Precomputed irradiance.** The stored photons are grouped by cubic cell one gather radius
//! wide and by the axis their normal points along (six groups a cell at most); each group's
//! irradiance E is the disc estimate Σ Φ_p / (π r²) at its photons' centroid, computed once,
//! the first time a gather ray lands in the group (a pure function of the photons, so the
//! same whichever thread computes it). A lookup is then one table probe.
//!
//! **Final gathering.** At a diffuse point x of an eye path the light arriving from other
//! surfaces is estimated with `k` cosine-distributed gather rays: each walks through glass and
//! liquid to the first opaque point y and returns ρ(y)/π · E(y), the radiance y sends back
//! (an opaque mirror at y is followed with probability r); a gather ray that leaves the scene
//! returns the background (a bright sky lights the scene as it does in a path tracer). Lights
//! seen by a gather ray add nothing: their direct light at x is the shadow rays' and their
//! light through glass the caustic map's, so no path is counted twice. With cosine sampling
//! the outgoing diffuse radiance is ρ(x) times the mean of the gather values.
//!
//! Every photon and every gather ray draws from a random stream of its own (a photon's from
//! its index, a gather's from the bits of its point and direction), so the map, the image and
//! the four-lane path's lanes are the same whatever the threads.

use std::sync::OnceLock;

use glam::Vec3;
use liquidsim_scene::rng::{Rng, mix};
use rayon::slice::ParallelSliceMut;

use crate::geometry::Ray;
use crate::light::LightSource;
use crate::medium::MediumStack;
use crate::world::World;

use super::Photon;
use super::map::{CausticMap, EMPTY, cell_key, slot};
use super::walk::{Step, Walk, cosine_dir};

/// Salt of the global photons' streams.
const GLOBAL_STREAM: u64 = 0x676c6f62_616c2121;
/// Salt of the gather rays' streams.
const GATHER_STREAM: u64 = 0x67617468_65722121;

/// The global photon map with its precomputed irradiance.
#[derive(Debug, Clone)]
pub struct GlobalMap {
    /// The photons, for the disc estimates.
    map: CausticMap,
    /// Cells one radius wide: packed key, and the index in `groups` of each normal group's
    /// photons (`u32::MAX`: none).
    table: Vec<(u64, [u32; 6])>,
    /// The groups: their photons' centroid and mean normal, and the irradiance there once a
    /// gather has asked for it.
    groups: Vec<Group>,
    mask: u64,
    inv_cell: f32,
}

/// The photons of one cell facing one way.
#[derive(Debug, Clone)]
struct Group {
    centroid: Vec3,
    normal: Vec3,
    irradiance: OnceLock<Vec3>,
}

/// The normal group of unit vector `n`: the axis it points along most, and its sign.
#[inline]
fn group(n: Vec3) -> usize {
    let a = n.abs();
    let axis = if a.x >= a.y && a.x >= a.z {
        0
    } else if a.y >= a.z {
        1
    } else {
        2
    };
    2 * axis + usize::from(n[axis] < 0.0)
}

impl GlobalMap {
    /// The global map of `world` under its render settings, or `None` when indirect light is
    /// off or the world has no light.
    pub fn build(world: &World) -> Option<GlobalMap> {
        let s = &world.settings;
        if !s.indirect || s.global_photons == 0 || world.lights.is_empty() {
            return None;
        }
        if s.global_radius.is_nan() || s.global_radius <= 0.0 {
            return None;
        }
        let photons = trace_global(world, s.global_photons, s.seed);
        Some(GlobalMap::from_photons(
            photons,
            s.global_radius,
            s.global_photons,
        ))
    }

    /// The map of `photons` (emitted `emitted` in all) with disc estimates of radius `radius`.
    pub fn from_photons(photons: Vec<Photon>, radius: f32, emitted: u32) -> GlobalMap {
        let inv_cell = 1.0 / radius;
        // Photons by (cell, group), in photon order within each (the index breaks ties).
        let mut keyed: Vec<(u64, usize, usize)> = photons
            .iter()
            .enumerate()
            .map(|(i, p)| (cell_key(p.position, inv_cell), group(p.normal), i))
            .collect();
        keyed.par_sort_unstable();
        let mut runs = Vec::new();
        let mut i = 0;
        while i < keyed.len() {
            let mut j = i;
            while j < keyed.len() && keyed[j].0 == keyed[i].0 && keyed[j].1 == keyed[i].1 {
                j += 1;
            }
            runs.push((i, j));
            i = j;
        }
        // Each group's centroid and mean normal, before the photons move into the map.
        let groups: Vec<Group> = runs
            .iter()
            .map(|&(a, b)| {
                let (mut c, mut n) = (glam::DVec3::ZERO, Vec3::ZERO);
                for &(_, _, idx) in &keyed[a..b] {
                    c += photons[idx].position.as_dvec3();
                    n += photons[idx].normal;
                }
                Group {
                    centroid: (c / (b - a) as f64).as_vec3(),
                    normal: n.normalize_or(Vec3::Y),
                    irradiance: OnceLock::new(),
                }
            })
            .collect();
        let map = CausticMap::from_photons(photons, radius, emitted);
        let cells = runs
            .iter()
            .enumerate()
            .filter(|&(r, _)| r == 0 || keyed[runs[r - 1].0].0 != keyed[runs[r].0].0)
            .count();
        let size = (2 * cells).next_power_of_two().max(2);
        let mask = size as u64 - 1;
        let mut table = vec![(EMPTY, [u32::MAX; 6]); size];
        for (gi, &(a, _)) in runs.iter().enumerate() {
            let (k, g, _) = keyed[a];
            let mut s = slot(k, mask);
            while table[s].0 != EMPTY && table[s].0 != k {
                s = (s + 1) & mask as usize;
            }
            table[s].0 = k;
            table[s].1[g] = gi as u32;
        }
        GlobalMap {
            map,
            table,
            groups,
            mask,
            inv_cell,
        }
    }

    /// Irradiance (W/m² per channel) at `p` on a surface of unit normal `n`: the precomputed
    /// value of its cell and normal group, or the disc estimate where the cell has none.
    #[inline]
    pub fn irradiance(&self, p: Vec3, n: Vec3) -> Vec3 {
        let k = cell_key(p, self.inv_cell);
        let mut s = slot(k, self.mask);
        loop {
            let (ck, groups) = &self.table[s];
            if *ck == k {
                let Some(g) = self.groups.get(groups[group(n)] as usize) else {
                    break;
                };
                return *g
                    .irradiance
                    .get_or_init(|| self.map.irradiance(g.centroid, g.normal));
            }
            if *ck == EMPTY {
                break;
            }
            s = (s + 1) & self.mask as usize;
        }
        self.map.irradiance(p, n)
    }

    /// How many gather rays a diffuse hit casts for `rays` a hit on average: ⌊rays⌋, one more
    /// when `coin` (uniform in [0, 1), the sample's own) falls below the fractional part.
    #[inline(always)]
    pub fn gather_count(rays: f32, coin: f32) -> u32 {
        if rays.is_nan() || rays <= 0.0 {
            return 0;
        }
        // rays > 0, so the cast is its floor.
        let whole = rays as u32;
        whole + u32::from(coin < rays - whole as f32)
    }

    /// The radiance other surfaces send to `p` (on a surface of normal `n` facing the side the
    /// rays leave to, in the media `stack`), estimated by `count` cosine-distributed gather
    /// rays (from [`GlobalMap::gather_count`]) whose sum is divided by `rays`, the mean count:
    /// unbiased for any `rays` > 0. ρ(x) times it is the diffuse light bounced to `p`.
    #[inline]
    pub fn incident(
        &self,
        world: &World,
        (p, n): (Vec3, Vec3),
        stack: MediumStack,
        count: u32,
        rays: f32,
    ) -> Vec3 {
        if count == 0 {
            return Vec3::ZERO;
        }
        // The rays' own stream, from the bits of the point and its normal in one hash.
        let [x, y, z] = p.to_array().map(f32::to_bits);
        let [a, b, c] = n.to_array().map(f32::to_bits);
        let key = (u64::from(x) << 32 | u64::from(y))
            ^ u64::from(z) << 11
            ^ u64::from(a ^ b.rotate_left(11) ^ c.rotate_left(22)) << 29;
        let h = mix(key ^ world.settings.seed ^ GATHER_STREAM);
        self.gathers(world, p, n, stack, count, h) / rays
    }

    /// The sum of `count` gather rays from `p` drawn from the stream seeded `h`.
    #[inline(never)]
    fn gathers(
        &self,
        world: &World,
        p: Vec3,
        n: Vec3,
        stack: MediumStack,
        count: u32,
        h: u64,
    ) -> Vec3 {
        let mut rng = Rng::new(h);
        let mut sum = Vec3::ZERO;
        for _ in 0..count {
            let dir = cosine_dir(n, rng.next_f32(), rng.next_f32());
            sum += self.gather(world, Ray::new(p, dir), stack, &mut rng);
        }
        sum
    }

    /// One gather ray: the radiance arriving along `ray` from the first opaque point it
    /// reaches through glass and liquid.
    fn gather(&self, world: &World, ray: Ray, stack: MediumStack, rng: &mut Rng) -> Vec3 {
        let mut walk = Walk::gather(ray, stack);
        loop {
            match walk.next(world, rng) {
                Step::Landed(at) => {
                    let mat = &world.materials[at.material as usize];
                    let r = mat.reflectivity.clamp(0.0, 1.0);
                    if r > 0.0 && rng.next_f32() < r {
                        walk.mirror_from(&at, 1.0);
                        continue;
                    }
                    let albedo = mat.albedo(at.p_out, at.n_face);
                    if albedo == Vec3::ZERO || r >= 1.0 {
                        return Vec3::ZERO;
                    }
                    let e = self.irradiance(at.p_out, at.n_face);
                    return walk.power * albedo * e * (std::f32::consts::FRAC_1_PI / (1.0 - r));
                }
                Step::Escaped => return walk.power * world.settings.background,
                Step::Lost => return Vec3::ZERO,
            }
        }
    }

    /// Photons stored.
    pub fn len(&self) -> usize {
        self.map.len()
    }

    /// Whether no photon was stored.
    pub fn is_empty(&self) -> bool {
        self.map.is_empty()
    }

    /// Bytes the map and its precomputed irradiance hold.
    pub fn bytes(&self) -> usize {
        self.map.bytes()
            + self.table.len() * std::mem::size_of::<(u64, [u32; 6])>()
            + self.groups.len() * std::mem::size_of::<Group>()
    }

    /// Total power of the stored photons per channel in watts.
    pub fn total_power(&self) -> Vec3 {
        self.map.total_power()
    }
}

/// Traces `count` global photons of `world` (seeded by `seed`) and returns the stored ones in
/// photon order.
pub fn trace_global(world: &World, count: u32, seed: u64) -> Vec<Photon> {
    let powers: Vec<f32> = world
        .lights
        .iter()
        .map(|l| l.power().max_element().max(0.0))
        .collect();
    let total: f32 = powers.iter().sum();
    if count == 0 || total.is_nan() || total <= 0.0 {
        return Vec::new();
    }
    let mut acc = 0.0;
    let cdf: Vec<f32> = powers
        .iter()
        .map(|p| {
            acc += p / total;
            acc
        })
        .collect();
    super::in_photon_order(count, seed ^ GLOBAL_STREAM, |rng, out| {
        let x = rng.next_f32();
        let li = cdf.iter().position(|&c| x < c).unwrap_or(cdf.len() - 1);
        let prob = powers[li] / total;
        if prob <= 0.0 {
            return;
        }
        let (ray, power) = emit(&world.lights[li], rng);
        trace(world, ray, power / (prob * count as f32), rng, out);
    })
}

/// A photon's first ray and its share of the light's whole power (before dividing by the
/// light's probability and the photon count).
fn emit(light: &LightSource, rng: &mut Rng) -> (Ray, Vec3) {
    let (r1, r2) = (rng.next_f32(), rng.next_f32());
    match *light {
        LightSource::Point { position, .. } => {
            let z = 1.0 - 2.0 * r1;
            let s = (1.0 - z * z).max(0.0).sqrt();
            let phi = 2.0 * std::f32::consts::PI * r2;
            let dir = Vec3::new(s * phi.cos(), s * phi.sin(), z);
            (Ray::new(position, dir), light.power())
        }
        LightSource::Area {
            center,
            u,
            v,
            normal,
            ..
        } => {
            let (r3, r4) = (rng.next_f32(), rng.next_f32());
            let q = center + (2.0 * r3 - 1.0) * u + (2.0 * r4 - 1.0) * v;
            let dir = cosine_dir(normal, r1, r2);
            (Ray::new(q + normal * 1e-5, dir), light.power())
        }
    }
}

/// Follows one global photon, storing it at every diffuse surface it reaches.
#[inline(always)]
fn trace(world: &World, ray: Ray, power: Vec3, rng: &mut Rng, out: &mut Vec<Photon>) {
    let mut walk = Walk::new(ray, MediumStack::default(), power);
    while let Step::Landed(at) = walk.next(world, rng) {
        let mat = &world.materials[at.material as usize];
        let albedo = mat.albedo(at.p_out, at.n_face);
        if albedo != Vec3::ZERO {
            out.push(Photon::new(at.p_out, at.n_face, walk.power));
        }
        let r = mat.reflectivity.clamp(0.0, 1.0);
        let pd = albedo.max_element().clamp(0.0, 1.0 - r);
        let u = rng.next_f32();
        if u < r {
            walk.mirror_from(&at, 1.0);
        } else if u < r + pd {
            let dir = cosine_dir(at.n_face, rng.next_f32(), rng.next_f32());
            walk.power *= albedo / pd;
            walk.ray = Ray::new(at.p_out, dir);
            walk.bounces += 1;
        } else {
            return;
        }
    }
}
