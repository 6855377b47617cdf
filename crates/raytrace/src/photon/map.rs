//! The caustic photon map: photons in a hashed uniform grid of cells one gather radius wide
//! (Hachisuka & Jensen's hashed grid for photon lookups), so a gather disc meets at most the
//! 3 × 3 × 3 cells around its centre. The grid is built by a counting sort on the cells' hashes
//! that keeps photon order inside a cell: the same photons give the same map, and a gather
//! sums them in the same order, whatever the number of threads.

use glam::Vec3;

use crate::world::World;

/// A stored photon: where it landed, the surface's normal there and its power in watts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Photon {
    /// Position (just off the surface, on the side the photon came from).
    pub position: Vec3,
    /// Unit normal of the surface, facing the photon's side.
    pub normal: Vec3,
    /// Power per channel in watts.
    pub power: Vec3,
}

impl Photon {
    /// A photon at `position` on a surface of normal `normal` carrying `power`.
    pub fn new(position: Vec3, normal: Vec3, power: Vec3) -> Photon {
        Photon {
            position,
            normal,
            power,
        }
    }
}

/// The caustic map of a frame.
#[derive(Debug, Clone)]
pub struct CausticMap {
    /// Photons sorted by cell hash (photon order within a cell).
    pub(crate) photons: Vec<Photon>,
    /// `starts[h]..starts[h + 1]`: the photons of hash bucket `h`.
    pub(crate) starts: Vec<u32>,
    /// Bucket count minus one (a power of two minus one).
    pub(crate) mask: u64,
    /// Gather radius r (also the cell edge) in metres.
    pub(crate) radius: f32,
    /// 1 / r.
    pub(crate) inv_cell: f32,
    /// Bounds of the photons, grown by r: a gather outside finds nothing and returns at once.
    pub(crate) lo: Vec3,
    /// Upper bound, likewise.
    pub(crate) hi: Vec3,
    /// Photons emitted to build the map.
    pub emitted: u32,
}

/// The integer cell of `p`.
#[inline]
pub(crate) fn cell(p: Vec3, inv_cell: f32) -> [i64; 3] {
    let c = p * inv_cell;
    [c.x.floor() as i64, c.y.floor() as i64, c.z.floor() as i64]
}

/// The hash bucket of cell `c`.
#[inline]
pub(crate) fn bucket(c: [i64; 3], mask: u64) -> usize {
    let h = (c[0] as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15)
        ^ (c[1] as u64).wrapping_mul(0xc2b2_ae3d_27d4_eb4f)
        ^ (c[2] as u64).wrapping_mul(0x1656_67b1_9e37_79f9);
    (liquidsim_scene::rng::mix(h) & mask) as usize
}

impl CausticMap {
    /// The caustic map of `world` under its render settings, or `None` when caustics are off or
    /// the world has no transparent object or no light.
    pub fn build(world: &World) -> Option<CausticMap> {
        let s = &world.settings;
        if !s.caustics || s.photons == 0 || s.gather_radius.is_nan() || s.gather_radius <= 0.0 {
            return None;
        }
        if super::emit::targets(world).is_empty() || world.lights.is_empty() {
            return None;
        }
        let photons = super::emit::trace_photons(world, s.photons, s.seed);
        Some(CausticMap::from_photons(
            photons,
            s.gather_radius,
            s.photons,
        ))
    }

    /// The map of `photons` (emitted `emitted` in all) for gathers of radius `radius`.
    pub fn from_photons(photons: Vec<Photon>, radius: f32, emitted: u32) -> CausticMap {
        let n = photons.len();
        let buckets = n.next_power_of_two().max(1);
        let mask = buckets as u64 - 1;
        let inv_cell = 1.0 / radius;
        let keys: Vec<usize> = photons
            .iter()
            .map(|p| bucket(cell(p.position, inv_cell), mask))
            .collect();
        let mut starts = vec![0u32; buckets + 1];
        for &k in &keys {
            starts[k + 1] += 1;
        }
        for i in 0..buckets {
            starts[i + 1] += starts[i];
        }
        let mut next = starts.clone();
        let mut sorted = vec![Photon::new(Vec3::ZERO, Vec3::Y, Vec3::ZERO); n];
        let (mut lo, mut hi) = (Vec3::INFINITY, Vec3::NEG_INFINITY);
        for (p, &k) in photons.iter().zip(&keys) {
            sorted[next[k] as usize] = *p;
            next[k] += 1;
            lo = lo.min(p.position);
            hi = hi.max(p.position);
        }
        CausticMap {
            photons: sorted,
            starts,
            mask,
            radius,
            inv_cell,
            lo: lo - Vec3::splat(radius),
            hi: hi + Vec3::splat(radius),
            emitted,
        }
    }

    /// Photons stored.
    pub fn len(&self) -> usize {
        self.photons.len()
    }

    /// Whether no photon was stored.
    pub fn is_empty(&self) -> bool {
        self.photons.is_empty()
    }

    /// Bytes the map holds.
    pub fn bytes(&self) -> usize {
        self.photons.len() * std::mem::size_of::<Photon>() + self.starts.len() * 4
    }

    /// Total power of the stored photons per channel in watts.
    pub fn total_power(&self) -> Vec3 {
        self.photons
            .iter()
            .fold(glam::DVec3::ZERO, |a, p| a + p.power.as_dvec3())
            .as_vec3()
    }

    /// The stored photons (in map order).
    pub fn photons(&self) -> &[Photon] {
        &self.photons
    }
}
