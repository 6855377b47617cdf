//! The caustic photon map: photons in a hashed uniform grid of cells two gather radii wide, so
//! a gather disc meets at most 2 × 2 × 2 of them (fewer lookups than radius-wide cells, which
//! meet 27, for 16 r² of photons scanned against 9 r²: the lookups cost more at the default
//! photon density); the occupied cells sit in an open-addressing table keyed by their integer
//! coordinates. The grid is built by sorting (cell key, photon index) pairs, the order of a
//! stable sort on the cell keys, which keeps photon order inside a cell: the same photons give
//! the same map, and a gather sums them in the same order, whatever the number of threads.

use glam::Vec3;
use rayon::slice::ParallelSliceMut;

use super::Photon;
use crate::world::World;

/// The caustic map of a frame.
#[derive(Debug, Clone)]
pub struct CausticMap {
    /// Photons sorted by cell (photon order within a cell).
    pub(crate) photons: Vec<Photon>,
    /// The same photons' positions and powers by component (what a gather reads, four at a
    /// time), padded with powerless photons so every cell starts at a multiple of four.
    pub(crate) soa: Soa,
    /// Open-addressing table of the occupied cells: packed cell key ([`EMPTY`] for a free
    /// slot), the cell's range in `soa`, and the normal all its photons share (`None` when
    /// they differ, and each photon's own is tested).
    pub(crate) table: Vec<Cell>,
    /// Table size minus one (a power of two minus one).
    pub(crate) mask: u64,
    /// One bit a cell over the box of the occupied cells, when that box is small enough: a
    /// gather skips the cells it marks empty without probing the table.
    pub(crate) occupied: Option<Occupancy>,
    /// Gather radius r in metres.
    pub(crate) radius: f32,
    /// 1 / (2r): cells are two radii wide, so a gather disc meets at most 2 × 2 × 2 of them.
    pub(crate) inv_cell: f32,
    /// The inverse width of the cells of lattice estimates (`docs/caustics.md`).
    pub(crate) inv_lattice: f32,
    /// Bounds of the photons, grown by r: a gather outside finds nothing and returns at once.
    pub(crate) lo: Vec3,
    /// Upper bound, likewise.
    pub(crate) hi: Vec3,
    /// Photons emitted to build the map.
    pub emitted: u32,
}

/// Photon positions and powers by component.
#[derive(Debug, Clone, Default)]
pub(crate) struct Soa {
    pub(crate) x: Vec<f32>,
    pub(crate) y: Vec<f32>,
    pub(crate) z: Vec<f32>,
    pub(crate) r: Vec<f32>,
    pub(crate) g: Vec<f32>,
    pub(crate) b: Vec<f32>,
    /// Index of each entry's photon in [`CausticMap::photons`] (`u32::MAX` for padding).
    pub(crate) index: Vec<u32>,
}

/// An occupied cell: key, range in the component arrays, and its photons' common normal.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Cell {
    pub(crate) key: u64,
    pub(crate) start: u32,
    pub(crate) end: u32,
    pub(crate) normal: Option<Vec3>,
    /// With a common normal m: the mean of m · x over the cell's photons, the offset of the
    /// plane they lie on (a lattice estimate's distance from it weights the whole cell).
    pub(crate) offset: f32,
}

/// Which cells of a box of cells hold photons, one bit a cell.
#[derive(Debug, Clone)]
pub(crate) struct Occupancy {
    /// The box's lowest cell.
    origin: [i64; 3],
    /// Its cells along each axis.
    pub(crate) dims: [u64; 3],
    bits: Vec<u64>,
}

/// The most cells an [`Occupancy`] box may have (2 MiB of bits); a map whose occupied cells
/// span more has none, and probes its table for every cell.
const OCCUPANCY_CELLS: u64 = 1 << 24;

impl Occupancy {
    /// The box of the cells `keys` (sorted or not) and their bits, or `None` when it would
    /// hold more than [`OCCUPANCY_CELLS`] cells.
    fn new(keys: impl Iterator<Item = u64> + Clone) -> Option<Occupancy> {
        let (mut lo, mut hi) = ([i64::MAX; 3], [i64::MIN; 3]);
        for k in keys.clone() {
            let c = unkey(k);
            for a in 0..3 {
                lo[a] = lo[a].min(c[a]);
                hi[a] = hi[a].max(c[a]);
            }
        }
        if lo[0] > hi[0] {
            return None;
        }
        let dims: [u64; 3] = std::array::from_fn(|a| (hi[a] - lo[a] + 1) as u64);
        let cells = dims[0]
            .checked_mul(dims[1])
            .and_then(|c| c.checked_mul(dims[2]))
            .filter(|&c| c <= OCCUPANCY_CELLS)?;
        let mut o = Occupancy {
            origin: lo,
            dims,
            bits: vec![0; cells.div_ceil(64) as usize],
        };
        for k in keys {
            let c = unkey(k);
            if let Some(b) = o.bit(c[0], c[1], c[2]) {
                o.bits[b >> 6] |= 1 << (b & 63);
            }
        }
        Some(o)
    }

    /// The offset of cell `c` from the box's lowest cell (wrapped: below it is far above any
    /// size).
    #[inline(always)]
    pub(crate) fn offset(&self, c: [i64; 3]) -> [u64; 3] {
        std::array::from_fn(|a| c[a].wrapping_sub(self.origin[a]) as u64)
    }

    /// The bit of cell `(i, j, k)`, or `None` outside the box.
    #[inline(always)]
    fn bit(&self, i: i64, j: i64, k: i64) -> Option<usize> {
        let [a, b, c] = self.offset([i, j, k]);
        let [nx, ny, nz] = self.dims;
        (a < nx && b < ny && c < nz).then(|| ((c * ny + b) * nx + a) as usize)
    }

    /// Whether the cell of bit `b` (from offsets inside the box) holds photons.
    #[inline(always)]
    pub(crate) fn get(&self, b: u64) -> bool {
        self.bits
            .get((b >> 6) as usize)
            .is_some_and(|w| (w >> (b & 63)) & 1 != 0)
    }

    /// Bytes the bits hold.
    fn bytes(&self) -> usize {
        self.bits.len() * 8
    }
}

/// The cell coordinates packed in a key by [`key`].
#[inline]
fn unkey(k: u64) -> [i64; 3] {
    let c = |s: u32| ((k >> s) & ((1 << 21) - 1)) as i64 - (1 << 20);
    [c(0), c(21), c(42)]
}

/// A free slot of the cell table.
pub(crate) const EMPTY: u64 = u64::MAX;

/// The integer cell coordinate of `x` (cells `1 / inv_cell` wide), clamped to 21 bits.
#[inline]
pub(crate) fn cell_coord(x: f32, inv_cell: f32) -> i64 {
    // ⌊t⌋ without `floor` (a library call on x86-64 without SSE4.1): truncate, then step down
    // for negative non-integers. The cast saturates, and NaN gives 0.
    let t = x * inv_cell;
    let i = t as i64;
    (i - i64::from(t < i as f32)).clamp(-(1 << 20), (1 << 20) - 1)
}

/// [`cell_coord`] of the three components of `p`: one four-lane conversion where every
/// component lies well inside the 21-bit range (the same integers), the scalar path elsewhere.
#[inline(always)]
pub(crate) fn cell_coords(p: Vec3, inv_cell: f32) -> [i64; 3] {
    near_coords(p, inv_cell).unwrap_or_else(|| {
        [
            cell_coord(p.x, inv_cell),
            cell_coord(p.y, inv_cell),
            cell_coord(p.z, inv_cell),
        ]
    })
}

/// [`cell_coord`] of the three components of `p` where every one lies within 2^20 cells of the
/// origin (one four-lane conversion), `None` where one does not or is NaN.
#[inline(always)]
pub(crate) fn near_coords(p: Vec3, inv_cell: f32) -> Option<[i64; 3]> {
    let t = glam::Vec4::new(p.x, p.y, p.z, 0.0) * inv_cell;
    // A NaN fails the comparison.
    if !t.abs().cmplt(glam::Vec4::splat((1 << 20) as f32)).all() {
        return None;
    }
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::{__m128, _mm_add_epi32, _mm_castps_si128, _mm_cmplt_ps};
        use std::arch::x86_64::{_mm_cvtepi32_ps, _mm_cvttps_epi32, _mm_storeu_si128};
        let mut out = [0i32; 4];
        // SAFETY: SSE2 is part of x86-64; the store writes the four lanes of `out`.
        unsafe {
            let t = __m128::from(t);
            // Truncate, then step down where the truncation rose above t (negative
            // non-integers): the comparison's all-ones lanes are −1.
            let i = _mm_cvttps_epi32(t);
            let below = _mm_castps_si128(_mm_cmplt_ps(t, _mm_cvtepi32_ps(i)));
            _mm_storeu_si128(out.as_mut_ptr().cast(), _mm_add_epi32(i, below));
        }
        Some([i64::from(out[0]), i64::from(out[1]), i64::from(out[2])])
    }
    #[cfg(not(target_arch = "x86_64"))]
    Some([
        cell_coord(p.x, inv_cell),
        cell_coord(p.y, inv_cell),
        cell_coord(p.z, inv_cell),
    ])
}

/// The packed key of the cell (`1 / inv_cell` wide) that holds `p`.
#[inline]
pub(crate) fn cell_key(p: Vec3, inv_cell: f32) -> u64 {
    let [i, j, k] = cell_coords(p, inv_cell);
    key(i, j, k)
}

/// The packed key of cell `(i, j, k)`.
#[inline]
pub(crate) fn key(i: i64, j: i64, k: i64) -> u64 {
    let b = |v: i64| (v + (1 << 20)) as u64;
    b(i) | b(j) << 21 | b(k) << 42
}

/// The first table slot probed for `key`.
#[inline]
pub(crate) fn slot(key: u64, mask: u64) -> usize {
    (liquidsim_scene::rng::mix(key) & mask) as usize
}

impl Soa {
    fn push(&mut self, p: Vec3, power: Vec3, index: u32) {
        self.x.push(p.x);
        self.y.push(p.y);
        self.z.push(p.z);
        self.r.push(power.x);
        self.g.push(power.y);
        self.b.push(power.z);
        self.index.push(index);
    }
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
        let inv_cell = 0.5 / radius;
        // Sorted by cell, then by photon index: photon order within a cell, whatever the
        // threads that traced them (an unstable sort of unique pairs is a stable sort by cell).
        let mut keyed: Vec<(u64, u32)> = photons
            .iter()
            .enumerate()
            .map(|(i, p)| (cell_key(p.position, inv_cell), i as u32))
            .collect();
        keyed.par_sort_unstable();
        let (mut lo, mut hi) = (Vec3::INFINITY, Vec3::NEG_INFINITY);
        for p in &photons {
            lo = lo.min(p.position);
            hi = hi.max(p.position);
        }
        let sorted: Vec<Photon> = keyed.iter().map(|&(_, i)| photons[i as usize]).collect();
        let mut soa = Soa::default();
        let mut cells: Vec<Cell> = Vec::new();
        let mut i = 0;
        while i < keyed.len() {
            let k = keyed[i].0;
            let mut j = i;
            while j < keyed.len() && keyed[j].0 == k {
                j += 1;
            }
            let n0 = sorted[i].normal;
            let uniform = sorted[i..j].iter().all(|p| p.normal == n0);
            let offset = if uniform {
                let sum: f64 = sorted[i..j]
                    .iter()
                    .map(|p| f64::from(p.position.dot(n0)))
                    .sum();
                (sum / (j - i) as f64) as f32
            } else {
                0.0
            };
            let start = soa.x.len() as u32;
            for (idx, p) in sorted.iter().enumerate().take(j).skip(i) {
                soa.push(p.position, p.power, idx as u32);
            }
            while soa.x.len() % 4 != 0 {
                // Padding: far away and powerless.
                soa.push(Vec3::splat(f32::MAX), Vec3::ZERO, u32::MAX);
            }
            cells.push(Cell {
                key: k,
                start,
                end: soa.x.len() as u32,
                normal: uniform.then_some(n0),
                offset,
            });
            i = j;
        }
        let size = (2 * cells.len()).next_power_of_two().max(2);
        let mask = size as u64 - 1;
        let free = Cell {
            key: EMPTY,
            start: 0,
            end: 0,
            normal: None,
            offset: 0.0,
        };
        let occupied = Occupancy::new(cells.iter().map(|c| c.key));
        let mut table = vec![free; size];
        for c in cells {
            let mut s = slot(c.key, mask);
            while table[s].key != EMPTY {
                s = (s + 1) & mask as usize;
            }
            table[s] = c;
        }
        CausticMap {
            photons: sorted,
            soa,
            table,
            mask,
            occupied,
            radius,
            inv_cell,
            inv_lattice: super::gather::LATTICE / radius,
            lo: lo - Vec3::splat(radius),
            hi: hi + Vec3::splat(radius),
            emitted,
        }
    }

    /// The occupied cell with key `k`, if any.
    #[inline]
    pub(crate) fn cell(&self, k: u64) -> Option<&Cell> {
        let mut s = slot(k, self.mask);
        loop {
            let c = &self.table[s];
            if c.key == k {
                return Some(c);
            }
            if c.key == EMPTY {
                return None;
            }
            s = (s + 1) & self.mask as usize;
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
        self.photons.len() * std::mem::size_of::<Photon>()
            + self.soa.x.len() * 28
            + self.table.len() * std::mem::size_of::<Cell>()
            + self.occupied.as_ref().map_or(0, Occupancy::bytes)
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
