//! Particles prepared for the field: wall ghosts added, coordinates in grid units, sorted along a
//! hashed grid of cells of edge R (Teschner et al. 2003), and each particle's weight
//! `V_j = ρ_j^−α ρ_0^(α−1)` with `ρ_j = Σ_k W(|x_j − x_k|)` from its neighbours in that grid
//! (α = 0.8; `docs/surface.md` §1).
//!
//! The sort order is the global order in which every block sums its particles, which is what makes
//! the grid values that neighbouring blocks share bit-identical.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use glam::{DVec3, Vec3};
use rayon::prelude::*;

use crate::anisotropic::{self, Ellipsoid};
use crate::clip::{Clip, Mirror};
use crate::kernel::Kernel;
use crate::{BLOCK, MeshError, MeshParams};

/// The exponent α of the weights `V_j = ρ_j^−α ρ_0^(α−1)` (ρ_0: the rest lattice's number density):
/// α = 0 is a plain lattice normalisation (convex surfaces shrink: −6.5 % volume on a sphere of
/// radius 10 s), α = 1 is Shepard's `1/ρ_j` (the surface sits ≈ 0.065 s too far out: +1.9 %).
/// α = 0.8 keeps jittered spheres of radius 6 s to 24 s within ±0.4 % of N·s³.
pub(crate) const SHEPARD_EXPONENT: f32 = 0.8;

/// Largest grid coordinate along an axis; f32 grid coordinates keep ~1/16 cell precision there.
pub(crate) const MAX_GRID: f64 = (1u64 << 20) as f64;

/// A multiply-shift hasher for packed integer keys (the std SipHash is needlessly slow here).
#[derive(Default, Clone, Copy)]
pub(crate) struct KeyHasher(u64);

impl Hasher for KeyHasher {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(self.0 ^ b as u64);
        }
    }
    fn write_u64(&mut self, k: u64) {
        self.0 = (k ^ (k >> 31)).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    }
    fn finish(&self) -> u64 {
        self.0 ^ (self.0 >> 29)
    }
}

/// A hash map keyed by packed integer coordinates.
pub(crate) type KeyMap<V> = HashMap<u64, V, BuildHasherDefault<KeyHasher>>;

/// Packs non-negative cell coordinates (each below 2²¹) into an order-preserving key: z, then y,
/// then x.
#[inline]
pub(crate) fn pack(x: i64, y: i64, z: i64) -> u64 {
    ((z as u64) << 42) | ((y as u64) << 21) | (x as u64)
}

/// Inverse of [`pack`].
#[inline]
pub(crate) fn unpack(k: u64) -> [i64; 3] {
    let m = (1u64 << 21) - 1;
    [(k & m) as i64, ((k >> 21) & m) as i64, (k >> 42) as i64]
}

/// The particle ranges (in `splats`) of the occupied cells among the 27 around cell `key`, in key
/// order.
pub(crate) fn neighbour_ranges<'a>(
    key: u64,
    cells: &'a [(u64, u32, u32)],
    index: &'a KeyMap<u32>,
) -> impl Iterator<Item = (usize, usize)> + 'a {
    let [cx, cy, cz] = unpack(key);
    (-1..=1).flat_map(move |dz| {
        (-1..=1).flat_map(move |dy| {
            (-1..=1).filter_map(move |dx| {
                let &ci = index.get(&pack(cx + dx, cy + dy, cz + dz))?;
                let (_, s, e) = cells[ci as usize];
                Some((s as usize, e as usize))
            })
        })
    })
}

/// Lanes of the neighbour sums (partial sums added in a fixed order: thread-independent).
const LANES: usize = 8;

/// The particles of a cell's 27 neighbour cells as structure of arrays, padded to whole lanes with
/// far-away points, so the density sum vectorises.
#[derive(Default)]
struct Neighbourhood {
    x: Vec<f32>,
    y: Vec<f32>,
    z: Vec<f32>,
}

impl Neighbourhood {
    /// Collects the neighbours of cell `key` in key order.
    fn gather(
        &mut self,
        key: u64,
        cells: &[(u64, u32, u32)],
        index: &KeyMap<u32>,
        splats: &[Splat],
    ) {
        self.x.clear();
        self.y.clear();
        self.z.clear();
        for (s, e) in neighbour_ranges(key, cells, index) {
            for p in &splats[s..e] {
                self.x.push(p.u[0]);
                self.y.push(p.u[1]);
                self.z.push(p.u[2]);
            }
        }
        while !self.x.len().is_multiple_of(LANES) {
            self.x.push(1e15);
            self.y.push(1e15);
            self.z.push(1e15);
        }
    }

    /// Σ_k W(|a − x_k|) over the gathered particles.
    #[inline]
    fn density(&self, a: [f32; 3], kernel: &Kernel) -> f32 {
        let mut acc = [0f32; LANES];
        for ((xs, ys), zs) in self
            .x
            .chunks_exact(LANES)
            .zip(self.y.chunks_exact(LANES))
            .zip(self.z.chunks_exact(LANES))
        {
            for l in 0..LANES {
                let (dx, dy, dz) = (xs[l] - a[0], ys[l] - a[1], zs[l] - a[2]);
                acc[l] += kernel.w(dx * dx + dy * dy + dz * dz);
            }
        }
        acc.iter().sum()
    }
}

/// The rest lattice spacing of fluid `f` (metres): the given one, else estimated from the fluid's
/// particles, else half the kernel radius.
pub(crate) fn fluid_spacing(
    f: usize,
    params: &MeshParams,
    positions: &[Vec3],
    fluid_ids: &[u16],
) -> f32 {
    params
        .fluid_spacings
        .get(f)
        .copied()
        .filter(|s| s.is_finite() && *s > 0.0)
        .or_else(|| {
            let mine: Vec<Vec3> = positions
                .iter()
                .zip(fluid_ids)
                .filter(|&(_, &id)| id as usize == f)
                .map(|(p, _)| *p)
                .collect();
            crate::spacing::estimate_spacing(&mine)
        })
        .unwrap_or(0.5 * params.kernel_radius)
}

/// One particle as the field sums it: grid coordinates and weight.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Splat {
    /// Position in grid units relative to the grid origin.
    pub u: [f32; 3],
    /// Shepard weight V_j.
    pub w: f32,
}

/// Particles (real and ghost) sorted by neighbour cell, with their weights.
pub(crate) struct ParticleSet {
    /// World position of grid point (0, 0, 0).
    pub origin: DVec3,
    /// Cell size h in metres.
    pub h: f64,
    /// Kernel radius in grid units, also the edge of a neighbour cell.
    pub rc: f32,
    /// Particles in cell order.
    pub splats: Vec<Splat>,
    /// Fluid id of each particle in cell order.
    pub fluid: Vec<u16>,
    /// Number of fluids (largest id + 1).
    pub fluid_count: usize,
    /// Occupied cells in key order: key and particle range.
    pub cells: Vec<(u64, u32, u32)>,
    /// Cell key to index in `cells`.
    pub cell_index: KeyMap<u32>,
    /// With anisotropic kernels, each splat's ellipsoid (same order as `splats`); else empty.
    pub ellipsoids: Vec<Ellipsoid>,
    /// How far (grid units) a splat's kernel reaches from the position it is sorted by: R, or with
    /// anisotropic kernels the largest centre shift plus semi-axis.
    pub reach: f32,
    /// With anisotropic kernels, each cell's box of its ellipsoids' supports (grid units: low and
    /// high along x, y, z); else empty.
    pub cell_boxes: Vec<[f32; 6]>,
}

/// Ghosts of the particles near the clipping walls: (position, index of the real particle
/// they mirror, the mirror), in particle order.
fn ghosts(positions: &[Vec3], radius: f32, clip: &Clip) -> Vec<(Vec3, u32, Mirror)> {
    if !clip.is_active() {
        return Vec::new();
    }
    positions
        .par_iter()
        .enumerate()
        .flat_map_iter(|(i, &p)| {
            let mut g = Vec::new();
            clip.ghosts(p, radius, &mut g);
            g.into_iter().map(move |(q, m)| (q, i as u32, m))
        })
        .collect()
}

/// The grid's origin below the `total` points `pos` (particles and ghosts), with a margin so
/// that every cell and block coordinate in use stays at least 1; an error when the grid
/// would be too large.
fn grid_origin(
    total: usize,
    pos: &(impl Fn(usize) -> Vec3 + Sync),
    params: &MeshParams,
) -> Result<DVec3, MeshError> {
    let (lo, hi) = (0..total)
        .into_par_iter()
        .fold(
            || (Vec3::INFINITY, Vec3::NEG_INFINITY),
            |(lo, hi), i| (lo.min(pos(i)), hi.max(pos(i))),
        )
        .reduce(
            || (Vec3::INFINITY, Vec3::NEG_INFINITY),
            |a, b| (a.0.min(b.0), a.1.max(b.1)),
        );
    let h = params.cell_size as f64;
    let rc = params.kernel_radius / params.cell_size;
    // Anisotropic kernels reach further than R: whole blocks more, so the blocks lie on the
    // particles as they do for the isotropic field.
    let extra = if params.anisotropic {
        let cells = ((anisotropic::MAX_REACH - 1.0) * rc).ceil() as f64;
        (cells / BLOCK as f64).ceil() * BLOCK as f64
    } else {
        0.0
    };
    let margin = (rc as f64 + extra + (BLOCK + 4) as f64 * 2.0) * h;
    let origin = lo.as_dvec3() - DVec3::splat(margin);
    let cells_needed = ((hi.as_dvec3() - origin) / h).max_element() + margin / h;
    if cells_needed.is_nan() || cells_needed >= MAX_GRID {
        return Err(MeshError::GridTooLarge {
            cells: cells_needed,
            max: MAX_GRID,
        });
    }
    Ok(origin)
}

/// The runs of equal cell keys in the sorted `order`: (key, first, end) per occupied cell, and
/// each key's run.
fn cell_runs(order: &[(u64, u32)]) -> (Vec<(u64, u32, u32)>, KeyMap<u32>) {
    let mut cells: Vec<(u64, u32, u32)> = Vec::new();
    for (i, &(key, _)) in order.iter().enumerate() {
        match cells.last_mut() {
            Some(last) if last.0 == key => last.2 = i as u32 + 1,
            _ => cells.push((key, i as u32, i as u32 + 1)),
        }
    }
    let mut cell_index = KeyMap::default();
    cell_index.reserve(cells.len());
    for (ci, &(key, _, _)) in cells.iter().enumerate() {
        cell_index.insert(key, ci as u32);
    }
    (cells, cell_index)
}

impl ParticleSet {
    /// Adds ghosts, sorts and weighs the particles of a frame.
    pub fn build(
        positions: &[Vec3],
        fluid_ids: &[u16],
        params: &MeshParams,
        clip: &Clip,
    ) -> Result<ParticleSet, MeshError> {
        let ghosts = ghosts(positions, params.kernel_radius, clip);
        let total = positions.len() + ghosts.len();
        let pos = |i: usize| -> Vec3 {
            if i < positions.len() {
                positions[i]
            } else {
                ghosts[i - positions.len()].0
            }
        };
        let source = |i: usize| -> usize {
            if i < positions.len() {
                i
            } else {
                ghosts[i - positions.len()].1 as usize
            }
        };

        let h = params.cell_size as f64;
        let rc = params.kernel_radius / params.cell_size;
        let origin = grid_origin(total, &pos, params)?;
        let inv_h = 1.0 / h;
        let to_grid = |p: Vec3| -> [f32; 3] {
            let g = (p.as_dvec3() - origin) * inv_h;
            [g.x as f32, g.y as f32, g.z as f32]
        };
        let cell_of = |u: [f32; 3]| -> u64 {
            pack(
                (u[0] / rc).floor() as i64,
                (u[1] / rc).floor() as i64,
                (u[2] / rc).floor() as i64,
            )
        };
        let mut order: Vec<(u64, u32)> = (0..total)
            .into_par_iter()
            .map(|i| (cell_of(to_grid(pos(i))), i as u32))
            .collect();
        order.par_sort_unstable();

        let mut splats: Vec<Splat> = order
            .par_iter()
            .map(|&(_, i)| Splat {
                u: to_grid(pos(i as usize)),
                w: 0.0,
            })
            .collect();
        let fluid: Vec<u16> = order
            .par_iter()
            .map(|&(_, i)| fluid_ids[source(i as usize)])
            .collect();
        let fluid_count = fluid_ids
            .iter()
            .copied()
            .max()
            .map_or(0, |m| m as usize + 1);

        let (cells, cell_index) = cell_runs(&order);

        // Number density of every particle (all fluids count: a particle is at a free surface only
        // when it lacks neighbours of any kind).
        let kernel = Kernel::new(rc);
        let density: Vec<f32> = cells
            .par_iter()
            .map_init(Neighbourhood::default, |nb, &(key, start, end)| {
                nb.gather(key, &cells, &cell_index, &splats);
                (start..end)
                    .map(|i| nb.density(splats[i as usize].u, &kernel))
                    .collect::<Vec<f32>>()
            })
            .flatten_iter()
            .collect();
        // The number density of each fluid's rest lattice.
        let lattice: Vec<f32> = (0..fluid_count)
            .map(|f| {
                let spacing = fluid_spacing(f, params, positions, fluid_ids);
                kernel.lattice_sum(spacing / params.cell_size).max(1.0)
            })
            .collect();
        // Ghosts carry the weight of the particle they mirror.
        let mut sorted_pos = vec![0u32; positions.len()];
        for (k, &(_, i)) in order.iter().enumerate() {
            if (i as usize) < positions.len() {
                sorted_pos[i as usize] = k as u32;
            }
        }
        splats.par_iter_mut().enumerate().for_each(|(k, s)| {
            let i = order[k].1 as usize;
            let rho = density[sorted_pos[source(i)] as usize];
            let lat = lattice[fluid[k] as usize];
            s.w = rho.max(1.0).powf(-SHEPARD_EXPONENT) * lat.powf(SHEPARD_EXPONENT - 1.0);
        });

        let (ellipsoids, reach, cell_boxes) = if params.anisotropic {
            // A ghost's kernel is its source's seen in the ghost's mirror, in grid coordinates.
            let ghost_of = |k: usize| {
                let i = order[k].1 as usize;
                let (_, src, m) = ghosts.get(i.checked_sub(positions.len())?)?;
                let t = (m.l * origin + m.t - origin) * inv_h;
                Some((sorted_pos[*src as usize] as usize, m.l, t))
            };
            anisotropic::ellipsoids(&splats, &fluid, &cells, &cell_index, rc, ghost_of)
        } else {
            (Vec::new(), rc, Vec::new())
        };

        Ok(ParticleSet {
            origin,
            h,
            rc,
            splats,
            fluid,
            fluid_count,
            cells,
            cell_index,
            ellipsoids,
            reach,
            cell_boxes,
        })
    }

    /// World position of a grid point.
    pub fn world(&self, g: [i64; 3]) -> DVec3 {
        self.origin + DVec3::new(g[0] as f64, g[1] as f64, g[2] as f64) * self.h
    }
}
