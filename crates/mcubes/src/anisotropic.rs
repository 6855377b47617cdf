//! Anisotropic kernels (Yu & Turk 2013, "Reconstructing surfaces of particle-based fluids using
//! anisotropic kernels"): each particle's kernel becomes an ellipsoid shaped by the weighted
//! covariance of its neighbours — flattened across a calm surface or a sheet, stretched along a
//! thin stream — centred on a smoothed position (written up in `docs/surface.md`, section 8).
//!
//! Particle `i` weighs its neighbours `j` within R (all fluids, wall ghosts included) by
//! `w_ij = 1 − (|x_i − x_j| / R)³` and takes their weighted mean `x_w` and covariance
//! `C_i = Σ w_ij (x_j − x_w)(x_j − x_w)ᵀ / Σ w_ij`, scaled to unit trace. Its kernel is shaped by the
//! w-weighted mean of its neighbours' scaled covariances, `C̄_i = Q diag(σ1 ≥ σ2 ≥ σ3) Qᵀ`, so the
//! particles under a surface share the flattening of those on it: the ratios `r_k = (σ_k / σ1)^P`
//! ([`FLATTENING`]) are clamped to `r_k ≥ 1 / K_R`, and the kernel stretched by
//! `s_k = r_k / (r1 r2 r3)^(1/3)` along the eigenvectors: `A_i = Q diag(s) Qᵀ` has determinant 1, so
//! a particle keeps the isotropic kernel's integral (and an interior particle, whose σ are equal,
//! the isotropic kernel itself). The kernel is `W(|A_i⁻¹ (x − x̄_i)|)`; a particle with at most
//! [`MIN_NEIGHBOURS`] neighbours keeps the sphere.
//!
//! The centre takes a step of diffusion towards the neighbourhood mean, `d_i = λ (x_w − x_i)`, less
//! half the weighted mean of the neighbours' own steps, `x̄_i = x_i + d_i − ½ ⟨d⟩_i`: a particle that
//! sticks out of its neighbours moves back among them, while the step every particle of a free
//! surface takes inwards (its neighbourhood is one-sided) is partly cancelled, so the surface keeps
//! most of its volume (the iso level's factor [`ISO_FACTOR`] keeps the rest). On a curved surface
//! the flattened kernels' rims stand out of it; the centre moves in along the kernel's short axis
//! by the sag ([`SAG`]), from a curvature estimated from how the neighbours' normals turn. Near
//! another fluid the covariance turns towards the round one and the step shrinks
//! ([`INTERFACE_ROUNDING`]), so two fluids meet in one interface. A nearly round mean covariance
//! gives the round kernel ([`ROUND_SNAP`]).

use glam::{DMat3, DVec3};
use rayon::prelude::*;

use crate::extract::Rows;
use crate::particles::{KeyMap, Splat, neighbour_ranges};

/// Largest ratio of an ellipsoid's longest to shortest axis (Yu & Turk's k_r).
const K_R: f64 = 8.0;
/// A particle with at most this many neighbours (itself included) keeps the spherical kernel: too
/// few points for a meaningful covariance. A calm surface has about 18 within R = 2 spacings, a
/// sheet one particle thick about 12, a bulk particle 33.
const MIN_NEIGHBOURS: u32 = 8;
/// Longest semi-axis in kernel radii: bounds the support, and so the blocks a particle reaches.
const MAX_STRETCH: f64 = 2.0;
/// Shortest semi-axis in kernel radii.
const MIN_STRETCH: f64 = 0.1;
/// Bound on how far (in kernel radii) an ellipsoid reaches from its particle: the centre moves by
/// at most λ (1 + DEBIAS) R (a weighted mean of offsets shorter than R, less half of such steps)
/// and [`MAX_SAG`] R for its rim's sag, and the support extends MAX_STRETCH R beyond it.
pub(crate) const MAX_REACH: f32 = 3.5;
const _: () = assert!(LAMBDA * (1.0 + DEBIAS) + MAX_SAG + MAX_STRETCH <= MAX_REACH as f64);
/// Weight λ of the neighbourhood mean in the centre's step.
const LAMBDA: f64 = 0.65;
/// The exponent P on the ratios of the smoothed covariance's eigenvalues: the half-ball
/// neighbourhood of a flat surface has a ratio of about 0.3, which would leave the kernels of the
/// layers under it nearly round and their caps dimpling the surface at the particle scale; raised
/// to P they flatten to [`K_R`] on the surface and most of the way beneath it (measured on the
/// settled pool, `docs/surface.md` §8).
const FLATTENING: f64 = 2.75;
/// A curvature is estimated only where the neighbours' planar weights give at least this much
/// tangential spread (Σ w f_j |e_t|² / Σ w, in R²): about 0.2 under a flat surface.
const CURVATURE_FLOOR: f64 = 0.02;
/// `|C − I/3|²` of a unit-trace covariance from which its planar weight ramps up, and where it is
/// whole (the half ball under a flat surface: about 0.06).
const PLANAR_RAMP: [f64; 2] = [0.004, 0.014];
/// The centre moves in along the kernel's short axis by `SAG κ (s_max² − s_min²) R²` (κ the
/// surface's curvature): a flattened kernel lies along its particle's tangent plane, and on a
/// convex surface its rim stands out of the surface by about κ t² / 2 at a distance t along it,
/// more the longer the rim reaches beyond the short axis. Measured on jittered spheres of radius
/// 10 s (`docs/surface.md` §8).
const SAG: f64 = 0.03;
/// Largest inward (or outward) move of a centre for its rim's sag, in kernel radii.
const MAX_SAG: f64 = 0.5;
/// A particle whose neighbours of other fluids hold a share `m` of its neighbour weights has
/// its covariance moved towards the round one by `min(INTERFACE_ROUNDING · m, 1)`, and its step
/// shortened alike: two fluids that repel each other leave a gap of up to 1.5 spacings between
/// their layers, which the flattened kernels of either side do not bridge (the two would meet in
/// short dashes of interface with air between them). From a share of 5 % on the kernel is
/// round; the layer under the one facing the other fluid has that fluid beyond R, so it keeps
/// its shape.
const INTERFACE_ROUNDING: f64 = 20.0;
/// A kernel whose mean covariance has all its eigenvalues within this ratio of the largest keeps
/// the round kernel (A = I; the exponent [`FLATTENING`] would otherwise turn the jitter of a bulk
/// particle's neighbours into ellipsoids of up to 1.3 : 1). Deep in the liquid that changes
/// nothing the surface sees (the jittered spheres' volumes move by under 0.001 %, the pool's
/// tilt by 0.002°), and a round kernel is splatted with the isotropic kernel's shared rows: the
/// mesh of a jittered sphere of 20 000 particles costs 21 % fewer instructions.
const ROUND_SNAP: f64 = 0.9;
/// Fraction of the neighbours' mean step taken back from each centre.
const DEBIAS: f64 = 0.5;
/// The anisotropic field is compared against `ISO_FACTOR · iso`: the smoothed centres of a free
/// surface still sit inside the particles they replace, and this factor (measured on a jittered
/// sphere of 100 000 particles) puts the surface back where the isotropic field has it.
pub(crate) const ISO_FACTOR: f32 = 0.55;
/// One particle's ellipsoidal kernel in grid units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Ellipsoid {
    /// Smoothed centre x̄.
    pub c: [f32; 3],
    /// The quadratic form `M = A⁻² / R²` (xx, yy, zz, xy, xz, yz): the kernel is `W` at
    /// `(x − x̄)ᵀ M (x − x̄)` in units of R².
    pub m: [f32; 6],
    /// Half extent of the support along each grid axis, `R sqrt((A²)_kk)`.
    pub e: [f32; 3],
    /// The particle's weight divided by det A.
    pub w: f32,
}

/// A kernel's shape before it is written out: centre (grid units) and axes matrix A.
#[derive(Debug, Clone, Copy)]
struct Shape {
    c: DVec3,
    a: DMat3,
}

impl Ellipsoid {
    /// Whether the kernel is the round one (axes A = I): then it is the isotropic kernel
    /// `W(|x − x̄|)` on its centre, which the field splats with the isotropic kernel's shared rows.
    #[inline(always)]
    pub fn is_round(&self) -> bool {
        let m = self.m;
        m[3] == 0.0 && m[4] == 0.0 && m[5] == 0.0 && m[0] == m[1] && m[1] == m[2]
    }
}

impl Shape {
    /// The ellipsoid of a particle of weight `w`, for a kernel radius `rc` (grid units).
    fn ellipsoid(&self, w: f32, rc: f32) -> Ellipsoid {
        let rc = rc as f64;
        let a = self.a;
        let inv = a.inverse();
        let m2 = inv * inv * (1.0 / (rc * rc));
        let a2 = a * a;
        Ellipsoid {
            c: self.c.as_vec3().to_array(),
            m: [
                m2.x_axis.x as f32,
                m2.y_axis.y as f32,
                m2.z_axis.z as f32,
                m2.y_axis.x as f32,
                m2.z_axis.x as f32,
                m2.z_axis.y as f32,
            ],
            e: [
                (rc * a2.x_axis.x.sqrt()) as f32,
                (rc * a2.y_axis.y.sqrt()) as f32,
                (rc * a2.z_axis.z.sqrt()) as f32,
            ],
            w: (w as f64 / a.determinant()) as f32,
        }
    }
}

/// The sorted particles and their neighbour cells (edge `rc`, grid units).
#[derive(Clone, Copy)]
struct Grid<'a> {
    splats: &'a [Splat],
    fluid: &'a [u16],
    cells: &'a [(u64, u32, u32)],
    index: &'a KeyMap<u32>,
    rc: f32,
}

impl Grid<'_> {
    /// Calls `f(j, w_kj)` for every splat `j` of `near` (the particles of the cells around splat
    /// `k`'s, in the global cell order) within `rc` of splat `k`, with the covariance weight
    /// `w_kj = 1 − (d / rc)³`.
    #[inline]
    fn for_neighbours(&self, k: usize, near: &[u32], mut f: impl FnMut(usize, f64)) {
        let u = self.splats[k].u;
        let inv_r2 = 1.0 / (self.rc * self.rc);
        for &j in near {
            let v = self.splats[j as usize].u;
            let (ex, ey, ez) = (v[0] - u[0], v[1] - u[1], v[2] - u[2]);
            let q = (ex * ex + ey * ey + ez * ez) * inv_r2;
            if q < 1.0 {
                let q = q as f64;
                f(j as usize, 1.0 - q * q.sqrt());
            }
        }
    }

    /// The particles of the 27 cells around cell `key`, in the global cell order.
    fn near(&self, key: u64, out: &mut Vec<u32>) {
        out.clear();
        for (a, b) in neighbour_ranges(key, self.cells, self.index) {
            out.extend(a as u32..b as u32);
        }
    }
}

/// The covariance of particle `k`'s neighbourhood scaled to unit trace (`None` with too few
/// neighbours) and its step towards the neighbourhood mean (grid units).
fn shape_of(grid: Grid, k: usize, near: &[u32]) -> (Option<DMat3>, DVec3, (DVec3, f64), f64) {
    let splats = grid.splats;
    let u = splats[k].u;
    // Weighted sums of offsets from the particle itself (small numbers, no cancellation).
    let mut count = 0u32;
    let mut sw = 0.0f64;
    let mut s1 = DVec3::ZERO;
    let mut sxx = [0.0f64; 6];
    let mut other = 0.0f64;
    let own = grid.fluid[k];
    grid.for_neighbours(k, near, |j, w| {
        if grid.fluid[j] != own {
            other += w;
        }
        let v = splats[j].u;
        let d = DVec3::new(
            (v[0] - u[0]) as f64,
            (v[1] - u[1]) as f64,
            (v[2] - u[2]) as f64,
        );
        count += 1;
        sw += w;
        s1 += w * d;
        sxx[0] += w * d.x * d.x;
        sxx[1] += w * d.y * d.y;
        sxx[2] += w * d.z * d.z;
        sxx[3] += w * d.x * d.y;
        sxx[4] += w * d.x * d.z;
        sxx[5] += w * d.y * d.z;
    });
    if count <= MIN_NEIGHBOURS || sw <= 0.0 {
        return (None, DVec3::ZERO, (DVec3::ZERO, 0.0), 0.0);
    }
    let mean = s1 / sw;
    let cov = DMat3::from_cols(
        DVec3::new(sxx[0], sxx[3], sxx[4]) / sw,
        DVec3::new(sxx[3], sxx[1], sxx[5]) / sw,
        DVec3::new(sxx[4], sxx[5], sxx[2]) / sw,
    ) - DMat3::from_cols(mean * mean.x, mean * mean.y, mean * mean.z);
    let trace = cov.x_axis.x + cov.y_axis.y + cov.z_axis.z;
    // Near another fluid the kernel turns round (see [`INTERFACE_ROUNDING`]).
    let beta = (INTERFACE_ROUNDING * other / sw).min(1.0);
    let scaled = (trace > 0.0).then(|| round_by(cov * (1.0 / trace), beta));
    let step = LAMBDA * mean * (1.0 - beta);
    let planar = scaled.map_or((DVec3::ZERO, 0.0), |c| planar_normal(c, mean));
    (scaled, step, planar, beta)
}

/// A unit-trace covariance moved towards the isotropic one by `beta` (0: unchanged, 1: round).
fn round_by(cov: DMat3, beta: f64) -> DMat3 {
    if beta > 0.0 {
        cov * (1.0 - beta) + DMat3::IDENTITY * (beta / 3.0)
    } else {
        cov
    }
}

/// The normal of a neighbourhood's (unit-trace) covariance, its least-variance axis, turned away
/// from the neighbourhood's mean offset `inward` (so outwards at a free surface), scaled by how
/// planar the neighbourhood is, and that weight: `(σ2 − σ3) / σ1`, 0 for a ball or a line and
/// about 0.7 for the half ball under a flat surface, ramped down to 0 as the covariance nears the
/// round one (`|C − I/3|²` below [`PLANAR_RAMP`]; a jittered bulk particle's is about 0.001), so
/// that the bulk needs no eigen-solver.
fn planar_normal(cov: DMat3, inward: DVec3) -> (DVec3, f64) {
    let third = 1.0 / 3.0;
    let (c0, c1, c2) = (cov.x_axis, cov.y_axis, cov.z_axis);
    let off = c0.y * c0.y + c0.z * c0.z + c1.z * c1.z;
    let dev = (c0.x - third).powi(2) + (c1.y - third).powi(2) + (c2.z - third).powi(2) + 2.0 * off;
    let ramp = (dev - PLANAR_RAMP[0]) / (PLANAR_RAMP[1] - PLANAR_RAMP[0]);
    if ramp.is_nan() || ramp <= 0.0 {
        return (DVec3::ZERO, 0.0);
    }
    let (values, vectors) = symmetric_eigen(cov);
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| values[b].total_cmp(&values[a]));
    let (s1, s2, s3) = (values[order[0]], values[order[1]], values[order[2]]);
    if s1.is_nan() || s1 <= 0.0 {
        return (DVec3::ZERO, 0.0);
    }
    let n = vectors.col(order[2]);
    let n = if n.dot(inward) > 0.0 { -n } else { n };
    let f = ((s2 - s3) / s1).clamp(0.0, 1.0) * ramp.min(1.0);
    (n * f, f)
}

/// The axes matrix `A = Q diag(s) Qᵀ` of a neighbourhood's covariance (det A = 1 unless a semi-axis
/// is clamped to [`MIN_STRETCH`] or [`MAX_STRETCH`]).
#[cfg(test)]
fn stretch(cov: DMat3) -> DMat3 {
    stretch_axes(cov).0
}

/// [`stretch`]'s `A`, with its shortest axis and `s_max² − s_min²`, how much further the
/// ellipsoid reaches along its longest axis than along its shortest (squared, in kernel radii).
fn stretch_axes(cov: DMat3) -> (DMat3, DVec3, f64) {
    let (values, vectors) = symmetric_eigen(cov);
    let top = values.max_element();
    if top.is_nan() || top <= 0.0 {
        return (DMat3::IDENTITY, DVec3::ZERO, 0.0);
    }
    if values.min_element() >= ROUND_SNAP * top {
        return (DMat3::IDENTITY, DVec3::ZERO, 0.0);
    }
    let clamped = values.map(|v| (v.max(0.0) / top).powf(FLATTENING).max(1.0 / K_R));
    let mean = (clamped.x * clamped.y * clamped.z).cbrt();
    let s = clamped.map(|v| (v / mean).clamp(MIN_STRETCH, MAX_STRETCH));
    let a = vectors * DMat3::from_diagonal(s) * vectors.transpose();
    let short = (0..3).fold(0, |m, k| if s[k] < s[m] { k } else { m });
    let spread = s.max_element().powi(2) - s.min_element().powi(2);
    ((a + a.transpose()) * 0.5, vectors.col(short), spread)
}

/// Eigenvalues and eigenvectors (the columns) of a symmetric 3×3 matrix by cyclic Jacobi rotations:
/// `m = V diag(λ) Vᵀ`, V orthonormal.
pub(crate) fn symmetric_eigen(m: DMat3) -> (DVec3, DMat3) {
    let mut a = m.to_cols_array_2d();
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _sweep in 0..12 {
        let off = a[0][1].powi(2) + a[0][2].powi(2) + a[1][2].powi(2);
        let diag = a[0][0].powi(2) + a[1][1].powi(2) + a[2][2].powi(2);
        if off <= 1e-30 * diag || off == 0.0 {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q] == 0.0 {
                continue;
            }
            // The rotation that zeroes a[p][q] (Golub & Van Loan, the symmetric Schur step).
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            for row in &mut a {
                let (akp, akq) = (row[p], row[q]);
                row[p] = c * akp - s * akq;
                row[q] = s * akp + c * akq;
            }
            let (rp, rq) = (a[p], a[q]);
            a[p] = [0, 1, 2].map(|k| c * rp[k] - s * rq[k]);
            a[q] = [0, 1, 2].map(|k| s * rp[k] + c * rq[k]);
            for row in &mut v {
                let (vp, vq) = (row[p], row[q]);
                row[p] = c * vp - s * vq;
                row[q] = s * vp + c * vq;
            }
        }
    }
    // `v` is stored as rows of the matrix whose columns are the eigenvectors.
    let vectors = DMat3::from_cols(
        DVec3::new(v[0][0], v[1][0], v[2][0]),
        DVec3::new(v[0][1], v[1][1], v[2][1]),
        DVec3::new(v[0][2], v[1][2], v[2][2]),
    );
    (DVec3::new(a[0][0], a[1][1], a[2][2]), vectors)
}

/// A box that holds nothing (low above high on every axis).
const EMPTY_BOX: [f32; 6] = [
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::INFINITY,
    f32::NEG_INFINITY,
];

/// A value of splat `k` from the particles of the cells around its own.
type PerParticle<'a, T> = dyn Fn(usize, &[u32]) -> T + Sync + 'a;

/// `f` of every splat, in sorted order, from the particles of the cells around its own.
fn per_cell<T: Send>(grid: Grid, f: &PerParticle<T>) -> Vec<T> {
    grid.cells
        .par_iter()
        .map_init(Vec::new, |near, &(key, a, b)| {
            grid.near(key, near);
            (a as usize..b as usize)
                .map(|k| f(k, near))
                .collect::<Vec<_>>()
        })
        .flatten_iter()
        .collect()
}

/// The ellipsoid of every splat (sorted order), how far from its sorted position any of them
/// reaches, and each cell's box of its ellipsoids' supports (low and high per axis; grid units). `ghost_of(k)` names a ghost's source (sorted index) and its mirror
/// `x ↦ L x + t` in grid coordinates; `None` for a real particle.
pub(crate) fn ellipsoids(
    splats: &[Splat],
    fluid: &[u16],
    cells: &[(u64, u32, u32)],
    index: &KeyMap<u32>,
    rc: f32,
    ghost_of: impl Fn(usize) -> Option<(usize, DMat3, DVec3)> + Sync,
) -> (Vec<Ellipsoid>, f32, Vec<[f32; 6]>) {
    let grid = Grid {
        splats,
        fluid,
        cells,
        index,
        rc,
    };
    // A ghost's values are its source's seen in the ghost's mirror.
    let mirror = |v: &mut [(DMat3, DVec3)]| {
        for k in 0..v.len() {
            if let Some((src, l, _)) = ghost_of(k) {
                let (a, d) = v[src];
                v[k] = (l * a * l.transpose(), l * d);
            }
        }
    };
    // Each particle's scaled covariance (`None` where it has too few neighbours), step and
    // planar normal.
    let local = per_cell(grid, &|k, near| match ghost_of(k) {
        Some(_) => (None, DVec3::ZERO, (DVec3::ZERO, 0.0), 0.0),
        None => shape_of(grid, k, near),
    });
    let beta: Vec<f64> = (0..splats.len())
        .map(|k| local[ghost_of(k).map_or(k, |g| g.0)].3)
        .collect();
    let round: Vec<bool> = (0..splats.len())
        .map(|k| local[ghost_of(k).map_or(k, |g| g.0)].0.is_none())
        .collect();
    // A round particle counts as an isotropic covariance in its neighbours' means.
    let mut local: Vec<(DMat3, DVec3, (DVec3, f64))> = local
        .into_iter()
        .map(|(c, d, g, _)| (c.unwrap_or(DMat3::IDENTITY * (1.0 / 3.0)), d, g))
        .collect();
    for k in 0..local.len() {
        if let Some((src, l, _)) = ghost_of(k) {
            let (a, d, (g, f)) = local[src];
            local[k] = (l * a * l.transpose(), l * d, (l * g, f));
        }
    }
    // The axes from the neighbours' mean covariance; the step less part of their mean step, and
    // moved in along the kernel's short axis by the sag of its rim on a curved surface.
    let mut shapes = per_cell(grid, &|k, near| {
        if ghost_of(k).is_some() {
            return (DMat3::IDENTITY, DVec3::ZERO);
        }
        let u = splats[k].u;
        let (mut sw, mut sc, mut sd) = (0.0f64, DMat3::ZERO, DVec3::ZERO);
        // Curvature sums: Σ w g_j·e, Σ w f_j e, Σ w f_j e eᵀ (e = x_j − x_k, f_j = |g_j|; the
        // last as xx, yy, zz, xy, xz, yz).
        let (mut gn, mut fe, mut fee) = (0.0f64, DVec3::ZERO, [0.0f64; 6]);
        grid.for_neighbours(k, near, |j, w| {
            sw += w;
            sc += local[j].0 * w;
            sd += w * local[j].1;
            let (g, f) = local[j].2;
            if f > 0.0 {
                let v = splats[j].u;
                let e = DVec3::new(
                    (v[0] - u[0]) as f64,
                    (v[1] - u[1]) as f64,
                    (v[2] - u[2]) as f64,
                );
                gn += w * g.dot(e);
                let we = (w * f) * e;
                fe += we;
                fee[0] += we.x * e.x;
                fee[1] += we.y * e.y;
                fee[2] += we.z * e.z;
                fee[3] += we.x * e.y;
                fee[4] += we.x * e.z;
                fee[5] += we.y * e.z;
            }
        });
        let d = local[k].1;
        if sw <= 0.0 {
            return (DMat3::IDENTITY, d);
        }
        let d = d - DEBIAS * (sd / sw);
        if round[k] {
            return (DMat3::IDENTITY, d);
        }
        let (a, short, spread) = stretch_axes(round_by(sc * (1.0 / sw), beta[k]));
        // The short axis turned outwards (against the step), and the curvature across it from
        // how the neighbours' normals turn: κ = Σ w f_j (n_j − n)·e / Σ w f_j |e − (n·e) n|².
        let n = if short.dot(d) > 0.0 { -short } else { short };
        let normal = n.x * n.x * fee[0]
            + n.y * n.y * fee[1]
            + n.z * n.z * fee[2]
            + 2.0 * (n.x * n.y * fee[3] + n.x * n.z * fee[4] + n.y * n.z * fee[5]);
        let tangential = fee[0] + fee[1] + fee[2] - normal;
        let kappa = if tangential > CURVATURE_FLOOR * sw * (rc as f64).powi(2) {
            (gn - n.dot(fe)) / tangential
        } else {
            0.0
        };
        let sag = (SAG * kappa * spread * (rc as f64).powi(2))
            .clamp(-MAX_SAG * rc as f64, MAX_SAG * rc as f64);
        (a, d - sag * n)
    });
    mirror(&mut shapes);
    let out: Vec<Ellipsoid> = shapes
        .par_iter()
        .zip(splats)
        .enumerate()
        .map(|(k, (&(a, d), p))| {
            let u = DVec3::new(p.u[0] as f64, p.u[1] as f64, p.u[2] as f64);
            let c = match ghost_of(k) {
                // The ghost's centre is its source's smoothed centre in the mirror.
                Some((src, l, t)) => {
                    let su = splats[src].u;
                    l * (DVec3::new(su[0] as f64, su[1] as f64, su[2] as f64) + shapes[src].1) + t
                }
                None => u + d,
            };
            Shape { c, a }.ellipsoid(p.w, rc)
        })
        .collect();
    let reach = out
        .iter()
        .zip(splats)
        .map(|(e, p)| {
            let shift = (0..3).fold(0f32, |m, k| m.max((e.c[k] - p.u[k]).abs()));
            shift + e.e[0].max(e.e[1]).max(e.e[2])
        })
        .fold(rc, f32::max);
    // Each cell's box of its ellipsoids' supports, so a block skips the cells that miss it.
    let boxes = cells
        .iter()
        .map(|&(_, a, b)| {
            out[a as usize..b as usize]
                .iter()
                .fold(EMPTY_BOX, |mut m: [f32; 6], e| {
                    for k in 0..3 {
                        m[2 * k] = m[2 * k].min(e.c[k] - e.e[k]);
                        m[2 * k + 1] = m[2 * k + 1].max(e.c[k] + e.e[k]);
                    }
                    m
                })
        })
        .collect();
    (out, reach, boxes)
}

/// `clamp(floor(v), lo, hi)` for `0 ≤ lo ≤ hi < 2²⁴` (NaN gives `lo`): the float is clamped
/// first, so it converts without the saturating checks of `as`.
#[inline(always)]
fn floor_clamped(v: f32, lo: i64, hi: i64) -> i64 {
    debug_assert!(0 <= lo && lo <= hi && hi < 1 << 24);
    let (lo_f, hi_f) = (lo as f32, hi as f32);
    // Written as comparisons, which compile to one min and one max; NaN fails the first.
    let c = if v > lo_f { v } else { lo_f };
    let c = if c < hi_f { c } else { hi_f };
    // SAFETY: c is finite and within [lo, hi], inside the range of i32; it is not negative, so
    // truncation is the floor.
    unsafe { c.to_int_unchecked::<i32>() as i64 }
}

/// One row of an ellipsoid's kernel: at grid x (global) the kernel is
/// `w · max(1 − (k + dx (lin + mxx dx)), 0)³` with `dx = x − c0`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct RowForm {
    pub c0: f32,
    pub k: f32,
    pub lin: f32,
    pub mxx: f32,
    pub w: f32,
}

impl RowForm {
    /// Adds the row's values at global x `gx0 .. gx0 + count` to `out[..count]`, one point at a
    /// time (the reference the vector rows match bit for bit).
    #[inline(always)]
    pub fn add_scalar(&self, out: &mut [f32], count: usize, gx0: i32) {
        for (j, v) in out[..count].iter_mut().enumerate() {
            let dx = (gx0 + j as i32) as f32 - self.c0;
            let t = 1.0 - (self.k + dx * (self.lin + self.mxx * dx));
            let t = if t > 0.0 { t } else { 0.0 };
            *v += self.w * (t * t * t);
        }
    }
}

/// Adds `w · max(1 − q(x), 0)³` of one ellipsoid to a block's field (`n`³ points, x fastest), row
/// by row along x over the rows the ellipsoid crosses; `q` is its quadratic form. Each value is a
/// function of the global grid index and the particle alone, so blocks that share a point compute
/// it alike; points outside the support add zero.
#[inline(always)]
pub(crate) fn splat_ellipsoid<R: Rows>(
    field: &mut [f32],
    base: [i64; 3],
    n: usize,
    p: &Ellipsoid,
    ffloor: impl Fn(f32) -> i64,
) {
    let c = p.c;
    let lo = |k: usize| (ffloor(c[k] - p.e[k]) - base[k]).max(0);
    let hi = |k: usize| (ffloor(c[k] + p.e[k]) + 2 - base[k]).clamp(0, n as i64);
    let (x0, x1, y0, y1, z0, z1) = (lo(0), hi(0), lo(1), hi(1), lo(2), hi(2));
    if x0 >= x1 || y0 >= y1 || z0 >= z1 {
        return;
    }
    let [mxx, myy, mzz, mxy, mxz, myz] = p.m;
    let inv_2a = 0.5 / mxx;
    // The ellipse the ellipsoid casts on the y–z plane (its form minimised over x): only its rows
    // hold points inside.
    let pyy = myy - mxy * mxy / mxx;
    let pyz = myz - mxy * mxz / mxx;
    let pzz = mzz - mxz * mxz / mxx;
    let inv_pyy = 1.0 / pyy;
    let (bx0, bx1) = (base[0] + x0, base[0] + x1);
    for z in z0..z1 {
        let dz = (base[2] + z) as f32 - c[2];
        let half = pyz * dz;
        let disc_y = half * half - pyy * (pzz * dz * dz - 1.0);
        if disc_y <= 0.0 {
            continue;
        }
        let root_y = disc_y.sqrt();
        let (by0, by1) = (base[1] + y0, base[1] + y1);
        let ya = floor_clamped(c[1] + (-half - root_y) * inv_pyy, by0, by1) - base[1];
        let yb = floor_clamped(c[1] + (-half + root_y) * inv_pyy, by0 - 2, by1 - 2) + 2 - base[1];
        for y in ya..yb {
            let dy = (base[1] + y) as f32 - c[1];
            // q(dx) = mxx dx² + lin dx + k along the row.
            let lin = 2.0 * (mxy * dy + mxz * dz);
            let k = myy * dy * dy + 2.0 * myz * dy * dz + mzz * dz * dz;
            let disc = lin * lin - 4.0 * mxx * (k - 1.0);
            if disc <= 0.0 {
                continue;
            }
            let root = disc.sqrt();
            let xa = (floor_clamped(c[0] + (-lin - root) * inv_2a, bx0, bx1) - base[0]) as usize;
            let xb = (floor_clamped(c[0] + (-lin + root) * inv_2a, bx0 - 2, bx1 - 2) + 2 - base[0])
                as usize;
            if xa >= xb {
                continue;
            }
            let row = (z as usize * n + y as usize) * n + xa;
            let gx0 = (base[0] + xa as i64) as i32;
            let form = RowForm {
                c0: c[0],
                k,
                lin,
                mxx,
                w: p.w,
            };
            R::ellipse(&mut field[row..], xb - xa, gx0, &form);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jacobi_diagonalises() {
        let m = DMat3::from_cols(
            DVec3::new(4.0, 1.0, -2.0),
            DVec3::new(1.0, 3.0, 0.5),
            DVec3::new(-2.0, 0.5, 1.0),
        );
        let (l, v) = symmetric_eigen(m);
        let back = v * DMat3::from_diagonal(l) * v.transpose();
        for (a, b) in back.to_cols_array().iter().zip(m.to_cols_array()) {
            assert!((a - b).abs() < 1e-12, "{back:?} vs {m:?}");
        }
        let vtv = v.transpose() * v;
        for (a, b) in vtv
            .to_cols_array()
            .iter()
            .zip(DMat3::IDENTITY.to_cols_array())
        {
            assert!((a - b).abs() < 1e-12);
        }
        assert!((l.x + l.y + l.z - 8.0).abs() < 1e-12);
    }

    #[test]
    fn stretch_keeps_spheres_and_flattens_planes() {
        let a = stretch(DMat3::from_diagonal(DVec3::splat(0.7)));
        for (x, y) in a
            .to_cols_array()
            .iter()
            .zip(DMat3::IDENTITY.to_cols_array())
        {
            assert!((x - y).abs() < 1e-12);
        }
        // A flat neighbourhood (variance 1, 1, 0.01 in y): flattened along y by K_R, det 1.
        let a = stretch(DMat3::from_diagonal(DVec3::new(1.0, 0.01, 1.0)));
        assert!((a.determinant() - 1.0).abs() < 1e-9);
        assert!((a.x_axis.x / a.y_axis.y - K_R).abs() < 1e-9, "{a:?}");
        // A rotated line: the long axis along (1, 1, 0), clamped to MAX_STRETCH.
        let d = DVec3::new(1.0, 1.0, 0.0).normalize();
        let line =
            DMat3::from_cols(d * d.x, d * d.y, d * d.z) + DMat3::from_diagonal(DVec3::splat(1e-3));
        let a = stretch(line);
        assert!(((a * d).length() - MAX_STRETCH).abs() < 1e-9, "{a:?}");
    }

    #[test]
    fn nearly_round_covariances_give_the_round_kernel() {
        // Eigenvalues within 0.9 of each other: the round kernel, splatted as the isotropic one.
        let near = DMat3::from_diagonal(DVec3::new(0.35, 0.33, 0.32));
        let (a, _, spread) = stretch_axes(near);
        assert_eq!(a, DMat3::IDENTITY);
        assert_eq!(spread, 0.0);
        let e = Shape {
            c: DVec3::splat(3.0),
            a,
        }
        .ellipsoid(0.7, 4.0);
        assert!(e.is_round());
        assert_eq!(e.e, [4.0; 3]);
        assert_eq!(e.w, 0.7);
        // A little further apart: an ellipsoid.
        let (a, _, _) = stretch_axes(DMat3::from_diagonal(DVec3::new(0.36, 0.33, 0.31)));
        assert!(!Shape { c: DVec3::ZERO, a }.ellipsoid(1.0, 4.0).is_round());
    }

    #[test]
    fn ellipsoid_extents_bound_the_support() {
        let d = DVec3::new(1.0, 2.0, 0.5).normalize();
        let a = stretch(
            DMat3::from_cols(d * d.x, d * d.y, d * d.z) + DMat3::from_diagonal(DVec3::splat(0.2)),
        );
        let e = Shape { c: DVec3::ZERO, a }.ellipsoid(1.0, 4.0);
        // Points on the ellipsoid's surface, x = A y with |y| = R, lie within the extents, and the
        // quadratic form is 1 there.
        for i in 0..200 {
            let t = i as f64 * 0.37;
            let y = DVec3::new(
                t.cos() * (2.0 * t).sin(),
                t.sin() * (2.0 * t).sin(),
                (2.0 * t).cos(),
            ) * 4.0;
            let x = a * y;
            for k in 0..3 {
                assert!(x[k].abs() <= e.e[k] as f64 * (1.0 + 1e-5));
            }
            let m = e.m.map(|v| v as f64);
            let q = m[0] * x.x * x.x
                + m[1] * x.y * x.y
                + m[2] * x.z * x.z
                + 2.0 * (m[3] * x.x * x.y + m[4] * x.x * x.z + m[5] * x.y * x.z);
            assert!((q - 1.0).abs() < 1e-4, "{q}");
        }
    }
}
