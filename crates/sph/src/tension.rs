//! Surface tension and adhesion after Akinci, Akinci and Teschner (2013), "Versatile surface
//! tension and adhesion for SPH fluids"; the equations, our units and the calibration are
//! written up in `docs/surface_tension.md`.
//!
//! Three terms, each a velocity change Δv = a·dt applied beside the viscosity impulses, at the
//! positions the step starts from:
//! - cohesion between fluid particles i, j at q = r/h < 1: a_i = γ·K_ij·m̄·C(q)·r̂_ij, with
//!   Akinci's spline C(q) = 32/(π h³)·{(1−q)³q³ for q > ½; 2(1−q)³q³ − 1/64 for q ≤ ½}, which
//!   pulls beyond h/2 and pushes closer in (so it does not clump), r̂_ij pointing from i to j;
//! - curvature: a_i = −γ·K_ij·(n_i − n_j), with the surface normal
//!   n_i = h Σ_j V_j ∇W(x_i − x_j) (V_j the rest volume s³, W the smooth cubic
//!   15/(4π h³)·(1 − 3q² + 2q³), whose gradient (1 − q)·(x_j − x_i) needs no division by r).
//!   The normal is zero inside the liquid, about one long at its surface and points into the
//!   liquid, as in the paper's and SPlisHSPlasH's code; with the opposite sign the term makes a
//!   drop's l = 2 deformation grow instead of oscillate (measured);
//! - both scaled by K_ij = 2ρ0/(ρ_i + ρ_j), which strengthens them where particles are missing
//!   (the free surface) and keeps them symmetric; capped at 2 (a spray pair's would diverge);
//! - adhesion to a boundary particle k: a_i = β·γ·w_A·m_k·A(q)·r̂_ik with Akinci's
//!   A(q) = 0.007/h³·(−4q² + 6q − 2)^¼ for ½ < q ≤ 1 (0 elsewhere), applied as the
//!   displacement a·dt² in the relaxation's boundary pass (the same velocity change once the
//!   step's velocity is taken from the positions).
//!
//! γ = χ·σ/(ρ h²) in m/s² with one dimensionless χ calibrated by Rayleigh's frequency of an
//! oscillating drop ([`CHI`]); the cohesion term carries the neighbour's mass in kilograms as in
//! the paper, so the two terms keep the paper's relative weight for water. The adhesion's
//! w_A makes a boundary particle's pull, integrated over a half-space, equal to a fluid
//! particle's ([`ADHESION_WEIGHT`]): β = 1 is a wall that attracts as much as the liquid
//! itself, β = 0 one that only pushes (the relaxation's boundary pressure).
//!
//! Where the work is done, so that no pair is visited more often than the step visits it
//! anyway: the pair terms inside the viscosity sweep (`kernels`), which already visits each
//! close pair once with both particles' velocities at hand; the densities ρ_i/ρ0 and normals
//! they need come from the previous step's relaxation (its first pass sums the normal beside
//! the density, and both follow the particles through the next sort; checkpoints keep them);
//! `prepare`, a gather of its own, computes them only when those are not at hand (the first
//! step, and after particles came or went). Off (every σ = 0) none of it runs and the step is
//! the same code as without the feature.

use glam::Vec3A;
use rayon::prelude::*;

use crate::grid::{Grid, SharedMut};
use crate::kernels::{Chunk, NbrLists, chunks_of, dispatch, hide, merged_ranges, omega};
use crate::lanes::{P8, Soa, SoaPtr, Wide};
use crate::pairs::PairTable;
use crate::params::FluidParams;
use crate::particles::resize_tight;
use crate::plates::Plates;

/// The calibrated χ of γ = χ·σ/(ρ h²): the l = 2 oscillation of a free drop then has
/// Rayleigh's frequency ω² = 8σ/(ρR³) (`tests/tension.rs`, `docs/surface_tension.md`).
pub const CHI: f32 = 0.146;

/// 32/π: the cohesion spline's constant (C(r) = 32/(π h³)·c(q)).
pub const COHESION_NORM: f32 = 32.0 / std::f32::consts::PI;

/// ∫q⁴·(32/π)c(q) dq / ∫q⁴·a(q) dq for Akinci's cohesion c and adhesion a = 0.007(−4q²+6q−2)^¼:
/// the factor that makes the adhesion of a wall lattice pull a half-space of liquid as hard as
/// the liquid's own cohesion pulls on itself (a pair force's work across a plane is its
/// q⁴-moment). Computed by quadrature: 7.4574e−4·(32/π)/8.1610e−4.
pub const ADHESION_WEIGHT: f32 = 9.3078;

/// The normal's kernel constant: ∇W(x_i − x_j) = 45/(2π h⁵)·(1 − q)·(x_j − x_i) for the cubic
/// W = 15/(4π h³)·(1 − 3q² + 2q³), whose gradient needs no division by r.
const NORMAL_NORM: f32 = 45.0 / (2.0 * std::f32::consts::PI);

/// γ = χ·σ/(ρ h²) in m/s² for surface tension `sigma` (N/m), mass density `rho` (kg/m³) and
/// interaction radius `h` (m).
pub fn coefficient(sigma: f32, rho: f32, h: f32) -> f32 {
    CHI * sigma / (rho * h * h)
}

/// Per-particle state of the surface forces and their per-fluid constants.
#[derive(Default)]
pub(crate) struct Tension {
    /// Whether any pair has surface tension (else nothing here runs).
    pub on: bool,
    /// One set of coefficients for every pair.
    pub uniform: bool,
    /// ρ_i/ρ0 of each particle (fluid and boundary neighbours), cell order.
    pub rho: Vec<f32>,
    /// Each particle's outward normal n_i, cell order.
    pub normal: Soa,
    /// Per fluid: the adhesion's coefficient β·γ·w_A·m_b·0.007/h³ in m/s² (0: none).
    adhesion: Vec<f32>,
    /// The same times the step's dt², a displacement in metres (the relaxation applies it).
    pub adhesion_dt2: Vec<f32>,
    /// Per fluid: the rest volume s³ (m³) and relative mass, and its rest density.
    volume: Vec<f32>,
    mass: Vec<f32>,
    rest: Vec<f32>,
    /// Whether all fluids share mass and spacing (no per-lane weights in the gather).
    alike: bool,
    /// Per fluid: the normal's constant 45/(2π h⁴)·s³.
    pub normal_scale: Vec<f32>,
    /// Whether `rho` and `normal` hold the last relaxation's values for the current particles
    /// (in the order before this step's sort): the gather then reads only boundary neighbours.
    pub fresh: bool,
    /// Scratch of the reordering.
    scratch: Vec<f32>,
}

impl Tension {
    /// The surface forces of `fluids` with their pair table, for interaction radius `h` and
    /// boundary lattice spacing `bs`.
    pub fn new(fluids: &[FluidParams], pairs: &PairTable, h: f32, bs: f32) -> Tension {
        let rho_w = crate::solver::REFERENCE_DENSITY as f32;
        let adhesion = fluids
            .iter()
            .map(|f| {
                let rho = f.mass * rho_w;
                let gamma = coefficient(f.surface_tension, rho, h);
                let m_b = rho * bs * bs * bs;
                f.adhesion * gamma * ADHESION_WEIGHT * m_b * 0.007 / (h * h * h)
            })
            .collect();
        let f0 = fluids[0];
        Tension {
            adhesion_dt2: vec![0.0; fluids.len()],
            on: pairs.has_tension(),
            uniform: pairs.uniform_tension(),
            rho: Vec::new(),
            normal: Soa::default(),
            adhesion,
            volume: fluids.iter().map(|f| f.spacing.powi(3)).collect(),
            mass: fluids.iter().map(|f| f.mass).collect(),
            rest: fluids.iter().map(|f| f.rest_density).collect(),
            alike: fluids
                .iter()
                .all(|f| f.mass == f0.mass && f.spacing == f0.spacing),
            normal_scale: fluids
                .iter()
                .map(|f| NORMAL_NORM / (h * h * h * h) * f.spacing.powi(3))
                .collect(),
            fresh: false,
            scratch: Vec::new(),
        }
    }

    /// Takes the coefficients of `new` (the same fluids with other settings), keeping the
    /// last relaxation's densities and normals while the forces stay on.
    pub(crate) fn retune(&mut self, mut new: Tension) {
        if self.on && new.on {
            new.rho = std::mem::take(&mut self.rho);
            new.normal = std::mem::take(&mut self.normal);
            new.scratch = std::mem::take(&mut self.scratch);
            new.fresh = self.fresh;
        }
        *self = new;
    }

    /// Takes the last relaxation's densities `relaxed` (in that relaxation's order) and
    /// normals into this step's order `perm` (`new[k] = old[perm[k]]`), as ρ/ρ0; `fluid` is the
    /// new order's fluids. Leaves `fresh` false if the particles changed in between.
    pub fn reorder(&mut self, perm: &[u32], fluid: &[u16], relaxed: &[f32]) {
        let n = perm.len();
        if !self.fresh || relaxed.len() != n || self.normal.x.len() != n {
            self.fresh = false;
            return;
        }
        let rest = &self.rest;
        resize_tight(&mut self.rho, n, 0.0);
        self.rho
            .par_iter_mut()
            .zip(perm.par_iter().zip(fluid.par_iter()))
            .with_min_len(8192)
            .for_each(|(r, (&p, &f))| *r = relaxed[p as usize] / rest[f as usize]);
        for a in [&mut self.normal.x, &mut self.normal.y, &mut self.normal.z] {
            resize_tight(&mut self.scratch, n, 0.0);
            let src = &*a;
            self.scratch
                .par_iter_mut()
                .zip(perm.par_iter())
                .with_min_len(8192)
                .for_each(|(d, &p)| *d = src[p as usize]);
            std::mem::swap(a, &mut self.scratch);
        }
    }

    /// Sets [`Self::adhesion_dt2`] for a step of `dt` seconds.
    pub fn set_step(&mut self, dt: f32) {
        for (d, a) in self.adhesion_dt2.iter_mut().zip(&self.adhesion) {
            *d = a * dt * dt;
        }
    }

    /// Bytes held per particle.
    pub fn heap_bytes(&self) -> usize {
        self.rho.capacity() * 4 + self.normal.heap_bytes()
    }
}

/// Inputs of the preparation pass.
pub(crate) struct PrepareCtx<'a> {
    pub h2: f32,
    pub inv_h: f32,
    pub grid: &'a Grid,
    pub nbr: &'a NbrLists,
    pub fluid: &'a [u16],
    pub pos: SoaPtr,
    pub bgrid: &'a Grid,
    pub bpos: SoaPtr,
    pub plates: Option<&'a Plates>,
    pub near_plate: &'a [bool],
    pub wide: bool,
}

#[derive(Default)]
pub(crate) struct PrepScratch {
    fch: Vec<Chunk>,
    bch: Vec<Chunk>,
    fseen: Vec<Chunk>,
    bseen: Vec<Chunk>,
}

/// Each particle's density ratio ρ_i/ρ0 and outward normal n_i (into `t`), and the adhesion's
/// velocity change (into `ctx.vel`): a gather over every neighbour, parallel over cells, each
/// writing only its own particles' slots (the same bytes for any number of threads).
///
/// Needed only when the last relaxation's densities and normals are not at hand (`t.fresh`
/// false: the first step, and after particles came or went).
pub(crate) fn prepare(t: &mut Tension, ctx: &PrepareCtx) {
    let n = ctx.fluid.len();
    resize_tight(&mut t.rho, n, 0.0);
    for a in [&mut t.normal.x, &mut t.normal.y, &mut t.normal.z] {
        resize_tight(a, n, 0.0);
    }
    let out = Out {
        rho: SharedMut(t.rho.as_mut_ptr()),
        normal: t.normal.ptr(),
    };
    let t = &*t;
    (0..ctx.grid.cells() as u32)
        .into_par_iter()
        .with_min_len(32)
        .for_each_init(PrepScratch::default, |sc, cell| {
            // SAFETY: cells' particle ranges are disjoint, so each slot of `out` and of the
            // velocities is written by one task; positions are only read.
            if t.alike {
                dispatch!(
                    ctx.wide,
                    prepare_avx2::<true>,
                    prepare_cell::<crate::lanes::Pair, true>,
                    (t, ctx, out, cell, sc)
                )
            } else {
                dispatch!(
                    ctx.wide,
                    prepare_avx2::<false>,
                    prepare_cell::<crate::lanes::Pair, false>,
                    (t, ctx, out, cell, sc)
                )
            }
        });
}

/// Where the preparation writes.
#[derive(Clone, Copy)]
pub(crate) struct Out {
    rho: SharedMut<f32>,
    normal: SoaPtr,
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn prepare_avx2<const ALIKE: bool>(
    t: &Tension,
    c: &PrepareCtx,
    out: Out,
    cell: u32,
    sc: &mut PrepScratch,
) {
    // SAFETY: forwarded.
    unsafe { prepare_cell::<crate::lanes::Avx, ALIKE>(t, c, out, cell, sc) }
}

/// The preparation of the particles of `cell` (see [`prepare`]). `ALIKE`: every fluid has the
/// same mass and spacing, so every neighbour weighs the same.
#[inline(always)]
unsafe fn prepare_cell<W: Wide, const ALIKE: bool>(
    t: &Tension,
    c: &PrepareCtx,
    out: Out,
    cell: u32,
    sc: &mut PrepScratch,
) {
    let (pos, bpos) = (c.pos, c.bpos);
    let h2 = W::splat(c.h2);
    let inv_h = W::splat(c.inv_h);
    let zero = W::splat(0.0);
    let nc = c.nbr.get(cell);
    let PrepScratch {
        fch,
        bch,
        fseen,
        bseen,
    } = sc;
    fch.clear();
    chunks_of(nc.f, u32::MAX, fch);
    let mut br = [[0u32; 2]; 27];
    let nb = merged_ranges(c.bgrid, nc.b, &mut br);
    bch.clear();
    chunks_of(&br[..nb], u32::MAX, bch);
    let plates = c.plates.filter(|_| c.near_plate[cell as usize]);
    let (s, e) = c.grid.range(cell);
    let normal_scale = NORMAL_NORM * (c.inv_h * c.inv_h) * (c.inv_h * c.inv_h);
    for iu in s as usize..e as usize {
        // SAFETY (all accesses below): the caller's contract; every lane is in a range of this
        // cell's neighbourhood, positions are not written during the pass.
        let pi = unsafe { pos.get(iu) };
        if let Some(pl) = plates {
            unsafe {
                hide(fch, fseen, pos, pi, pl);
                hide(bch, bseen, bpos, pi, pl);
            }
        }
        let p8 = P8::<W>::splat(pi);
        let fi = c.fluid[iu] as usize;
        let (mut rho8, mut n8) = (zero, P8::<W>::splat(Vec3A::ZERO));
        // i itself is in its cell's chunks: it adds exactly 1 to the density (taken off below)
        // and nothing to the normal (d = 0).
        for ch in fch.iter() {
            let m = W::load_mask(&ch.mask);
            let d = unsafe { pos.load::<W>(ch.j as usize, m) } - p8;
            let (_, _, om) = omega(d, m, h2, inv_h);
            if ALIKE {
                rho8 += om * om;
                n8 += d.scale(om);
            } else {
                let (mut w, mut v) = ([0f32; 8], [0f32; 8]);
                for k in 0..8 {
                    if ch.bits >> k & 1 != 0 {
                        let fj = c.fluid[ch.j as usize + k] as usize;
                        w[k] = t.mass[fj] / t.mass[fi];
                        v[k] = t.volume[fj] / t.volume[fi];
                    }
                }
                rho8 += om * om * W::from_array(w);
                n8 += d.scale(om * W::from_array(v));
            }
        }
        for ch in bch.iter() {
            let m = W::load_mask(&ch.mask);
            let d = unsafe { bpos.load::<W>(ch.j as usize, m) } - p8;
            let (_, _, om) = omega(d, m, h2, inv_h);
            rho8 += om * om;
        }
        if plates.is_some() {
            fch.copy_from_slice(fseen);
            bch.copy_from_slice(bseen);
        }
        let n = n8.sum() * (normal_scale * t.volume[fi]);
        unsafe {
            *out.rho.at(iu) = (rho8.sum() - 1.0) / t.rest[fi];
            out.normal.set(iu, n);
        }
    }
}
