//! The per-cell neighbour kernels of the colour sweeps — viscosity impulses (thesis eqs.
//! 2.10–2.11), boundary densities and pressures, double density relaxation (eqs. 2.5–2.9 with
//! the symmetric boundary rule of `docs/solver.md` §8.3) — written once over eight lanes
//! ([`Wide`]) and compiled twice: with AVX2 (chosen at run time) and portably. Both give the same
//! bits (see `lanes`).

use glam::Vec3A;

use crate::boundary::Boundary;
use crate::grid::{Grid, SharedMut};
use crate::lanes::{FULL, P8, SoaPtr, Wide};
use crate::pairs::{PairCoefficients, PairTable};
use crate::params::FluidParams;
use crate::plates::Plates;

/// One fluid cell's neighbour ranges ([`NbrLists::get`]).
#[derive(Clone, Copy)]
pub(crate) struct Nbr<'a> {
    /// Fluid point ranges, merged where contiguous, in increasing order.
    pub f: &'a [[u32; 2]],
    /// Boundary cells.
    pub b: &'a [u32],
}

/// Every fluid cell's neighbour ranges (up to 27 fluid point ranges, merged where contiguous,
/// and up to 27 boundary cells), packed: cell c's are `f[start[c][0]..start[c + 1][0]]`
/// and `b[start[c][1]..start[c + 1][1]]` (about nine fluid ranges a cell in a dense table).
#[derive(Default)]
pub(crate) struct NbrLists {
    pub start: Vec<[u32; 2]>,
    pub f: Vec<[u32; 2]>,
    pub b: Vec<u32>,
}

impl NbrLists {
    /// The ranges of cell `cell`.
    #[inline(always)]
    pub fn get(&self, cell: u32) -> Nbr<'_> {
        let (s, e) = (self.start[cell as usize], self.start[cell as usize + 1]);
        Nbr {
            f: &self.f[s[0] as usize..e[0] as usize],
            b: &self.b[s[1] as usize..e[1] as usize],
        }
    }

    /// Number of cells.
    pub fn len(&self) -> usize {
        self.start.len().saturating_sub(1)
    }

    /// The cells' ranges in cell order.
    pub fn iter(&self) -> impl Iterator<Item = Nbr<'_>> {
        (0..self.len() as u32).map(|c| self.get(c))
    }

    /// Approximate heap bytes held.
    pub fn heap_bytes(&self) -> usize {
        self.start.capacity() * 8 + self.f.capacity() * 8 + self.b.capacity() * 4
    }
}

/// One chunk of up to eight consecutive neighbour candidates: the first index, the lanes in
/// range as bits and as a stored mask.
#[derive(Clone, Copy)]
pub(crate) struct Chunk {
    pub j: u32,
    pub bits: u32,
    pub mask: [u32; 8],
}

/// The chunks of `ranges` in order (each range from its start, eight at a time) appended to
/// `out`; returns, if `own` lies in a range, the index of its first chunk and that range's
/// start (so `own + k` is lane (k + own − start) % 8 of chunk first + (k + own − start) / 8).
/// The chunks are the same for every particle of a cell, so each cell lists them once.
pub(crate) fn chunks_of(
    ranges: &[[u32; 2]],
    own: u32,
    out: &mut Vec<Chunk>,
) -> Option<(usize, u32)> {
    /// The stored masks of the first n lanes.
    const TAIL: [[u32; 8]; 9] = {
        let mut t = [[0u32; 8]; 9];
        let mut n = 0;
        while n <= 8 {
            let mut k = 0;
            while k < n {
                t[n][k] = u32::MAX;
                k += 1;
            }
            n += 1;
        }
        t
    };
    let mut at = None;
    for r in ranges {
        if (r[0]..r[1]).contains(&own) {
            at = Some((out.len(), r[0]));
        }
        out.extend((r[0]..r[1]).step_by(8).map(|j| {
            let n = (r[1] - j).min(8);
            Chunk {
                j,
                bits: FULL >> (8 - n),
                mask: TAIL[n as usize],
            }
        }));
    }
    at
}

/// Masks the lanes of `chunks` (positions in `src`) that a plate hides from `pi`, keeping the
/// chunks as they were in `saved` (thin plates; see `plates`).
///
/// # Safety
/// Every lane in range must be readable in `src`.
pub(crate) unsafe fn hide(
    chunks: &mut [Chunk],
    saved: &mut Vec<Chunk>,
    src: SoaPtr,
    pi: Vec3A,
    p: &Plates,
) {
    saved.clear();
    saved.extend_from_slice(chunks);
    for ch in chunks.iter_mut() {
        for k in 0..8 {
            // SAFETY: the caller's contract; lane k is in range.
            if ch.bits >> k & 1 != 0 && p.hidden(pi, unsafe { src.get(ch.j as usize + k) }) {
                ch.bits &= !(1 << k);
                ch.mask[k] = 0;
            }
        }
    }
}

/// The distance terms of eight candidates at `d = p_j − p_i` (lanes of `m`): the lanes within
/// h, the distances r and 1 − q (0 for lanes at or beyond h). The relaxation's second pass
/// recomputes them from the same positions (the same bits) rather than storing them for every
/// chunk of the first.
#[inline(always)]
pub(crate) fn omega<W: Wide>(d: P8<W>, m: W::Mask, h2: W, inv_h: W) -> (W::Mask, W, W) {
    let r2 = d.dot(d);
    let close = r2.lt(h2) & m;
    let rl = r2.sqrt();
    (close, rl, W::keep(close, W::splat(1.0) - rl * inv_h))
}

/// Per-worker scratch buffers of the colour sweeps.
#[derive(Default)]
pub(crate) struct Scratch {
    fluid_chunks: Vec<Chunk>,
    boundary_chunks: Vec<Chunk>,
    /// The chunks (indices into the cell's lists) with a lane within h of the particle.
    fluid: Vec<u32>,
    boundary: Vec<u32>,
    /// Mixed cells of several fluids: the fluids of the cell's particles, and for each of them
    /// and each fluid chunk the lanes' pair coefficients.
    cell_fluids: Vec<u16>,
    lane_coefs: Vec<LaneCoefs>,
    /// The chunks before a plate's lanes were hidden (cells near plates).
    fluid_seen: Vec<Chunk>,
    boundary_seen: Vec<Chunk>,
}

/// Whether this CPU runs the AVX2 kernels.
pub(crate) fn wide_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// Runs `$avx_fn($args)` (the kernel with the AVX2 lanes inside an AVX2 function) when `$wide`,
/// else `$portable_fn($args)` (the kernel with the portable lanes).
macro_rules! dispatch {
    ($wide:expr, $avx_fn:expr, $portable_fn:expr, ($($arg:expr),*)) => {{
        #[cfg(target_arch = "x86_64")]
        {
            // SAFETY: `wide` is only set when the CPU has AVX2 (`wide_available`); the rest is
            // the caller's contract.
            if $wide {
                unsafe { $avx_fn($($arg),*) }
            } else {
                unsafe { $portable_fn($($arg),*) }
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            // SAFETY: the caller's contract.
            unsafe { $portable_fn($($arg),*) }
        }
    }};
}
pub(crate) use dispatch;

/// Shared inputs of the viscosity sweep.
pub(crate) struct ViscosityCtx<'a> {
    pub h2: f32,
    pub inv_h: f32,
    pub half_dt: f32,
    pub grid: &'a Grid,
    pub nbr: &'a NbrLists,
    pub fluid: &'a [u16],
    pub fluids: &'a [FluidParams],
    pub pos: SoaPtr,
    pub vel: SoaPtr,
    pub rev: bool,
    pub wide: bool,
    /// Every fluid has the same σ and β (one fluid, or fluids alike in viscosity): the pair's
    /// mean is then i's own, exactly.
    pub uniform: bool,
    /// Some fluid has a kinematic viscosity (`docs/solver.md` §5.1).
    pub symmetric: bool,
    /// At most eight fluids: their σ, β and σ_ν as tables of eight lanes, from which a chunk's
    /// lanes pick their fluid's (several fluids; else each lane is looked up alone).
    pub tables: Option<[[f32; 8]; 3]>,
    /// Per cell, whether its neighbourhood holds particles of more than one fluid, where that
    /// is known (several fluids of different mass): a cell of one fluid takes the one-viscosity
    /// loop, each pair's mean being i's own.
    pub mixed: Option<&'a [bool]>,
    /// Thin plates and, per cell, whether it lies within reach of one.
    pub plates: Option<&'a Plates>,
    pub near_plate: &'a [bool],
    /// The surface forces' pair terms (`tension`), when any fluid has surface tension.
    pub tension: Option<TensionLanes<'a>>,
}

/// What the viscosity sweep needs for the surface forces' pair terms (`tension`).
pub(crate) struct TensionLanes<'a> {
    /// Each particle's ρ_i/ρ0 and outward normal (cell order).
    pub rho: &'a [f32],
    pub normal: SoaPtr,
    pub dt: f32,
    pub pairs: &'a PairTable,
    /// Every pair has the coefficients of pair (0, 0).
    pub uniform: bool,
    /// Whether the viscosity impulses act too (else only the surface forces).
    pub viscous: bool,
}

/// Pair terms of the viscosity sweep: none, surface forces with one set of coefficients, or
/// with each lane's own.
const NO_TENSION: u8 = 0;
const TENSION_UNIFORM: u8 = 1;
const TENSION_LANES: u8 = 2;

impl ViscosityCtx<'_> {
    /// Viscosity impulses of the particles of `cell` with their later neighbours, and beside
    /// them those of `other` (a cell whose 3×3×3 neighbourhood is disjoint from `cell`'s):
    /// the two cells' loops run interleaved, chunk by chunk, so that the CPU overlaps the
    /// serial dependency of one particle's velocity (each chunk's impulse changes it before
    /// the next chunk reads it) with the other cell's. Each cell's operations and their order
    /// are those it has alone, so the bytes are the same.
    ///
    /// # Safety
    /// Each cell's 3×3×3 neighbourhood must be exclusive to the caller for velocities, the two
    /// disjoint, and positions unwritten during the sweep.
    pub unsafe fn cells(&self, cell: u32, other: Option<u32>, sc: &mut Scratch, so: &mut Scratch) {
        // One viscosity (the common case) gets its own copy of the loop, free of the per-lane
        // parameter lookups that otherwise spill its registers.
        use crate::lanes::Pair;
        macro_rules! go {
            ($single:literal, $t:ident) => {
                dispatch!(
                    self.wide,
                    viscosity_avx2::<$single, $t>,
                    viscosity_cells::<Pair, $single, $t>,
                    (self, cell, other, sc, so)
                )
            };
        }
        let tension = match &self.tension {
            None => NO_TENSION,
            Some(t) if t.uniform => TENSION_UNIFORM,
            Some(_) => TENSION_LANES,
        };
        let single = self.uniform
            || self
                .mixed
                .is_some_and(|m| !m[cell as usize] && other.is_none_or(|o| !m[o as usize]));
        match (single, tension) {
            (true, NO_TENSION) => go!(true, NO_TENSION),
            (false, NO_TENSION) => go!(false, NO_TENSION),
            (true, TENSION_UNIFORM) => go!(true, TENSION_UNIFORM),
            (false, TENSION_UNIFORM) => go!(false, TENSION_UNIFORM),
            (true, _) => go!(true, TENSION_LANES),
            (false, _) => go!(false, TENSION_LANES),
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn viscosity_avx2<const SINGLE: bool, const TENSION: u8>(
    c: &ViscosityCtx,
    cell: u32,
    other: Option<u32>,
    sc: &mut Scratch,
    so: &mut Scratch,
) {
    // SAFETY: forwarded.
    unsafe { viscosity_cells::<crate::lanes::Avx, SINGLE, TENSION>(c, cell, other, sc, so) }
}

/// One cell's pass through the viscosity sweep: its chunks, its particles `s..e`, and how
/// many chunks lie wholly at or before the current particle (`first`).
struct ViscCell<'s> {
    chunks: &'s mut Vec<Chunk>,
    seen: &'s mut Vec<Chunk>,
    s: u32,
    e: u32,
    first: usize,
    plates: Option<&'s Plates>,
}

/// The surface forces' terms of one particle: its density ratio and normal in every lane,
/// and the pair coefficients when they are the same for every pair.
type TensionI<'c, W> = (&'c TensionLanes<'c>, W, P8<W>, (W, W, W));

/// One particle's state in the viscosity sweep: its index, position and fluid, and its
/// velocity in every lane, updated chunk by chunk without leaving the registers (that update
/// is the loop's one serial dependency).
struct ViscI<'c, W: Wide> {
    i: u32,
    /// i's position, splat into the lanes at each chunk (off the serial path) rather than kept
    /// in registers, which two interleaved particles' velocities need.
    pi: Vec3A,
    vi: P8<W>,
    fi: &'c FluidParams,
    ts: Option<TensionI<'c, W>>,
}

impl<'s> ViscCell<'s> {
    /// The cell's chunks, with the particles after i (in sweep order) as partners.
    fn new(c: &'s ViscosityCtx, cell: u32, sc: &'s mut Scratch) -> ViscCell<'s> {
        let Scratch {
            fluid_chunks: chunks,
            fluid_seen: seen,
            ..
        } = sc;
        chunks.clear();
        chunks_of(c.nbr.get(cell).f, u32::MAX, chunks);
        let (s, e) = c.grid.range(cell);
        // The chunks wholly at or before i are a prefix (chunks start in increasing order)
        // of length `first`, which follows i up or down the cell.
        let first = if c.rev { chunks.len() } else { 0 };
        ViscCell {
            chunks,
            seen,
            s,
            e,
            first,
            plates: c.plates.filter(|_| c.near_plate[cell as usize]),
        }
    }

    fn len(&self) -> u32 {
        self.e - self.s
    }

    /// Starts the `k`-th particle in sweep order: its state, with the chunks it takes
    /// partners from being `chunks[first..]`.
    ///
    /// # Safety
    /// [`viscosity_cells`]'s.
    #[inline(always)]
    unsafe fn begin<'c, W: Wide, const TENSION: u8>(
        &mut self,
        c: &'c ViscosityCtx,
        k: u32,
    ) -> ViscI<'c, W> {
        let chunks = &mut *self.chunks;
        let i = if c.rev { self.e - 1 - k } else { self.s + k };
        if c.rev {
            while self.first > 0 && chunks[self.first - 1].j + 7 > i {
                self.first -= 1;
            }
        } else {
            while self.first < chunks.len() && chunks[self.first].j + 7 <= i {
                self.first += 1;
            }
        }
        let iu = i as usize;
        // SAFETY (all accesses below): the caller's contract; i is in the cell.
        let pi = unsafe { c.pos.get(iu) };
        if let Some(pl) = self.plates {
            // SAFETY: the lanes of the cell's chunks are in range.
            unsafe { hide(chunks, self.seen, c.pos, pi, pl) };
        }
        let ts = if TENSION != NO_TENSION
            && let Some(t) = &c.tension
        {
            let u = t.pairs.tension(0, 0);
            Some((
                t,
                W::splat(t.rho[iu]),
                P8::<W>::splat(unsafe { t.normal.get(iu) }),
                (W::splat(u.own), W::splat(u.other), W::splat(u.cohesion)),
            ))
        } else {
            None
        };
        ViscI {
            i,
            pi,
            vi: P8::<W>::splat(unsafe { c.vel.get(iu) }),
            fi: &c.fluids[c.fluid[iu] as usize],
            ts,
        }
    }

    /// The impulses of the `k`-th particle in sweep order, with no other cell beside it.
    ///
    /// # Safety
    /// [`viscosity_cells`]'s.
    #[inline(always)]
    unsafe fn particle<W: Wide, const SINGLE: bool, const TENSION: u8>(
        &mut self,
        c: &ViscosityCtx,
        k: u32,
    ) {
        // SAFETY: forwarded.
        unsafe {
            let mut p = self.begin::<W, TENSION>(c, k);
            for ch in &self.chunks[self.first..] {
                viscosity_chunk::<W, SINGLE, TENSION>(c, &mut p, ch);
            }
            self.end(c, &p);
        }
    }

    /// Ends particle `p`: its velocity stored, the chunks a plate hid restored.
    ///
    /// # Safety
    /// [`viscosity_cells`]'s.
    #[inline(always)]
    unsafe fn end<W: Wide>(&mut self, c: &ViscosityCtx, p: &ViscI<W>) {
        // SAFETY: the caller's contract.
        unsafe { c.vel.set(p.i as usize, p.vi.first()) };
        if self.plates.is_some() {
            self.chunks.copy_from_slice(self.seen);
        }
    }
}

/// Viscosity impulses (thesis eqs. 2.10–2.11) of the particles of `cell` (and of `other`,
/// interleaved: [`ViscosityCtx::cells`]), each pair once (partners later in the arrays),
/// Jacobi within a chunk of eight, Gauss–Seidel between; with `TENSION`, the surface forces'
/// pair terms of the same pairs (`tension`).
#[inline(always)]
unsafe fn viscosity_cells<W: Wide, const SINGLE: bool, const TENSION: u8>(
    c: &ViscosityCtx,
    cell: u32,
    other: Option<u32>,
    sc: &mut Scratch,
    so: &mut Scratch,
) {
    let mut a = ViscCell::new(c, cell, sc);
    let mut b = other.map(|o| ViscCell::new(c, o, so));
    let (na, nb) = (a.len(), b.as_ref().map_or(0, ViscCell::len));
    for k in 0..na.max(nb) {
        // SAFETY (all calls below): the caller's contract; the two cells' neighbourhoods are
        // disjoint, so their particles' updates do not meet.
        unsafe {
            match b.as_mut().filter(|_| k < nb) {
                Some(b) if k < na => {
                    let mut pa = a.begin::<W, TENSION>(c, k);
                    let mut pb = b.begin::<W, TENSION>(c, k);
                    let (xa, xb) = (&a.chunks[a.first..], &b.chunks[b.first..]);
                    let n = xa.len().min(xb.len());
                    for (ca, cb) in xa[..n].iter().zip(&xb[..n]) {
                        viscosity_chunk::<W, SINGLE, TENSION>(c, &mut pa, ca);
                        viscosity_chunk::<W, SINGLE, TENSION>(c, &mut pb, cb);
                    }
                    for ch in &xa[n..] {
                        viscosity_chunk::<W, SINGLE, TENSION>(c, &mut pa, ch);
                    }
                    for ch in &xb[n..] {
                        viscosity_chunk::<W, SINGLE, TENSION>(c, &mut pb, ch);
                    }
                    a.end(c, &pa);
                    b.end(c, &pb);
                }
                Some(b) => b.particle::<W, SINGLE, TENSION>(c, k),
                None => a.particle::<W, SINGLE, TENSION>(c, k),
            }
        }
    }
}

/// The impulses between particle `p` and the partners of chunk `ch` (lanes after `p.i`).
///
/// # Safety
/// [`viscosity_cells`]'s: every lane in range, p's neighbourhood exclusive to the caller.
#[inline(always)]
unsafe fn viscosity_chunk<W: Wide, const SINGLE: bool, const TENSION: u8>(
    c: &ViscosityCtx,
    p: &mut ViscI<W>,
    ch: &Chunk,
) {
    let (pos, vel) = (c.pos, c.vel);
    let zero = W::splat(0.0);
    let one = W::splat(1.0);
    let i = p.i;
    let j = ch.j as usize;
    let (valid, m) = if ch.j > i {
        (ch.bits, W::load_mask(&ch.mask))
    } else {
        let v = ch.bits & (FULL << (i + 1 - ch.j));
        (v, W::mask(v))
    };
    // SAFETY (all accesses below): the caller's contract.
    let d = unsafe { pos.load_in::<W>(j, m, valid) } - P8::<W>::splat(p.pi);
    let r2 = d.dot(d);
    let close = r2.lt(W::splat(c.h2)) & m;
    if !W::any(close) {
        return;
    }
    let vj = unsafe { vel.load_in::<W>(j, m, valid) };
    // Everything that does not depend on vi first, off the serial path: 1/r (0 where not
    // within h or coincident) and dt/2·(1 − q)/r.
    let rl = r2.sqrt();
    let inv = W::keep(close & r2.gt(zero), one / rl);
    let k = W::splat(c.half_dt) * (one - rl * W::splat(c.inv_h)) * inv;
    let fi = p.fi;
    let (sigma, beta, nu) =
        if TENSION != NO_TENSION && c.tension.as_ref().is_some_and(|t| !t.viscous) {
            (zero, zero, zero)
        } else if SINGLE {
            (W::splat(fi.sigma), W::splat(fi.beta), W::splat(fi.nu_rate))
        } else {
            pair_viscosity::<W>(c, fi, j, valid)
        };
    // Approaching pairs only (u > 0); masked lanes add zero. Not branching on it: whether an
    // approaching pair is among the close ones is too random to predict.
    let ur = (p.vi - vj).dot(d) * inv;
    let u = ur.max(zero);
    let imp = if c.symmetric {
        // The kinematic viscosity's term acts on receding pairs too (§5.1).
        d.scale(k * u * (sigma + beta * u) + k * nu * ur)
    } else {
        d.scale(k * u * (sigma + beta * u))
    };
    if let Some((t, rho_i, n_i, uni)) = &p.ts {
        // a = dt·K_ij·[m̄·C(q)·r̂ − (n_i − n_j)], K_ij = 2/(ρ_i/ρ0 + ρ_j/ρ0): i takes own·a,
        // j takes −other·a.
        let (own, other, coh) = if TENSION == TENSION_UNIFORM {
            *uni
        } else {
            pair_tension::<W>(t.pairs, c.fluid, c.fluid[i as usize], j, valid)
        };
        let rho_j = unsafe { W::load(t.rho.as_ptr().add(j), m) };
        let n_j = unsafe { t.normal.load::<W>(j, m) };
        let q = rl * W::splat(c.inv_h);
        let oq = (one - q) * q;
        let c3 = oq * oq * oq;
        let spline = W::select(q.gt(W::splat(0.5)), c3, c3 + c3 - W::splat(1.0 / 64.0));
        // K_ij capped at 2: past it (two particles with less than one particle's rest density
        // between them, spray) the correction would grow without bound as the pair's
        // densities vanish at the edge of each other's reach.
        let kij = W::keep(
            close & r2.gt(zero),
            W::splat(2.0 * t.dt) / (*rho_i + rho_j).max(one),
        );
        let a = (d.scale(inv * coh * spline) - (*n_i - n_j)).scale(kij);
        if TENSION == TENSION_UNIFORM {
            // own = other: one combined change, as the viscosity impulse.
            let imp = imp - a.scale(own);
            unsafe { vel.store_in(j, valid, vj + imp) };
            p.vi = p.vi - imp.sum_splat();
        } else {
            unsafe { vel.store_in(j, valid, vj + imp - a.scale(other)) };
            p.vi = p.vi - imp.sum_splat() + a.scale(own).sum_splat();
        }
        return;
    }
    unsafe { vel.store_in(j, valid, vj + imp) };
    p.vi = p.vi - imp.sum_splat();
}

/// Several fluids: the viscosity coefficients σ, β and σ_ν of i (of parameters `fi`) with the
/// valid lanes of the chunk at `j`, each the mean of the pair's.
#[inline(always)]
fn pair_viscosity<W: Wide>(c: &ViscosityCtx, fi: &FluidParams, j: usize, valid: u32) -> (W, W, W) {
    if let Some([ts, tb, tn]) = &c.tables
        && j + 8 <= c.fluid.len()
    {
        // Each lane's coefficients picked from the tables by its fluid; lanes out of range
        // keep i's, as below.
        let m = W::mask(valid);
        let ids = c.fluid[j..j + 8].as_ptr();
        // SAFETY: lanes j..j + 8 are in the fluids' array (checked above).
        unsafe {
            return (
                pair_mean::<W>(ts, fi.sigma, ids, m),
                pair_mean::<W>(tb, fi.beta, ids, m),
                pair_mean::<W>(tn, fi.nu_rate, ids, m),
            );
        }
    }
    let (mut sg, mut bt, mut nu) = ([fi.sigma; 8], [fi.beta; 8], [fi.nu_rate; 8]);
    for k in 0..8 {
        if valid >> k & 1 != 0 {
            let fj = &c.fluids[c.fluid[j + k] as usize];
            sg[k] = 0.5 * (fi.sigma + fj.sigma);
            bt[k] = 0.5 * (fi.beta + fj.beta);
            nu[k] = 0.5 * (fi.nu_rate + fj.nu_rate);
        }
    }
    (W::from_array(sg), W::from_array(bt), W::from_array(nu))
}

/// The pairs' means ½(own + theirs) of one coefficient, `table` giving each fluid's, in the
/// lanes of `m` (fluids `ids`); `own` elsewhere.
///
/// # Safety
/// `ids[0..8]` must be readable.
#[inline(always)]
unsafe fn pair_mean<W: Wide>(table: &[f32; 8], own: f32, ids: *const u16, m: W::Mask) -> W {
    let own = W::splat(own);
    // SAFETY: the caller's contract.
    let theirs = unsafe { W::pick(W::from_array(*table), ids) };
    W::select(m, W::splat(0.5) * (own + theirs), own)
}

/// Several fluids: the surface-tension coefficients (i's share, j's share, cohesion) of the
/// pairs of fluid `f` with the valid lanes of the chunk at `j` (0 in the others).
#[inline(always)]
fn pair_tension<W: Wide>(
    pairs: &PairTable,
    fluid: &[u16],
    f: u16,
    j: usize,
    valid: u32,
) -> (W, W, W) {
    let (mut o, mut ot, mut ch_) = ([0f32; 8], [0f32; 8], [0f32; 8]);
    for k in 0..8 {
        if valid >> k & 1 != 0 {
            let e = pairs.tension(f, fluid[j + k]);
            (o[k], ot[k], ch_[k]) = (e.own, e.other, e.cohesion);
        }
    }
    (W::from_array(o), W::from_array(ot), W::from_array(ch_))
}

/// Merges the point ranges of the cells `cells` of `grid` where contiguous; returns the count.
#[inline(always)]
pub(crate) fn merged_ranges(grid: &Grid, cells: &[u32], out: &mut [[u32; 2]; 27]) -> usize {
    let mut n = 0;
    for &k in cells {
        let (s, e) = grid.range(k);
        if n > 0 && out[n - 1][1] == s {
            out[n - 1][1] = e;
        } else {
            out[n] = [s, e];
            n += 1;
        }
    }
    n
}

/// Shared inputs of the boundary-pressure pass.
pub(crate) struct BoundaryCtx<'a> {
    pub h2: f32,
    pub inv_h: f32,
    pub near: bool,
    pub bd: &'a Boundary,
    pub grid: &'a Grid,
    pub pos: SoaPtr,
    pub fluid: &'a [u16],
    pub fluids: &'a [FluidParams],
    pub bp: SharedMut<f32>,
    pub bpn: SharedMut<f32>,
    pub wide: bool,
    /// Fluids of different mass: a boundary particle takes the nearest fluid's mass m_b
    /// (stored in `bm`) and counts fluid neighbours by m_j/m_b.
    pub masses: bool,
    pub bm: SharedMut<f32>,
    /// Each fluid particle's mass, in cell order (when `masses`).
    pub mass: &'a [f32],
    /// Thin plates: hide the fluid on a plate's other side from its boundary particles.
    pub plates: Option<&'a Plates>,
}

impl BoundaryCtx<'_> {
    /// Density and pressure of the boundary particles of boundary cell `bc`, whose fluid
    /// neighbours are in the fluid cells `around` (those within one cell, in (z, y, x) order;
    /// `chunks` is scratch).
    ///
    /// # Safety
    /// Fluid positions must be unwritten during the pass, and `bc` handled by this call only.
    pub unsafe fn cell(&self, bc: u32, around: &[u32], bufs: &mut (Vec<Chunk>, Vec<Chunk>)) {
        // One water-like fluid (no near density, no nearest-fluid search) gets its own copy.
        use crate::lanes::Pair;
        if !self.near && self.fluids.len() == 1 && self.plates.is_none() {
            dispatch!(
                self.wide,
                boundary_avx2::<true>,
                boundary_cell::<Pair, true>,
                (self, bc, around, bufs)
            )
        } else {
            dispatch!(
                self.wide,
                boundary_avx2::<false>,
                boundary_cell::<Pair, false>,
                (self, bc, around, bufs)
            )
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn boundary_avx2<const PLAIN: bool>(
    c: &BoundaryCtx,
    bc: u32,
    around: &[u32],
    bufs: &mut (Vec<Chunk>, Vec<Chunk>),
) {
    // SAFETY: forwarded.
    unsafe { boundary_cell::<crate::lanes::Avx, PLAIN>(c, bc, around, bufs) }
}

/// Static part plus fluid part of each boundary particle's density, and its pressures from the
/// fluid of its nearest fluid neighbour.
#[inline(always)]
unsafe fn boundary_cell<W: Wide, const PLAIN: bool>(
    c: &BoundaryCtx,
    bc: u32,
    around: &[u32],
    bufs: &mut (Vec<Chunk>, Vec<Chunk>),
) {
    let (chunks, seen) = (&mut bufs.0, &mut bufs.1);
    let bd = c.bd;
    let h2 = W::splat(c.h2);
    let inv_h = W::splat(c.inv_h);
    let zero = W::splat(0.0);
    let single = c.fluids.len() == 1;
    let mut ranges = [[0u32; 2]; 27];
    let nr = merged_ranges(c.grid, around, &mut ranges);
    chunks.clear();
    chunks_of(&ranges[..nr], u32::MAX, chunks);
    let (s, e) = bd.grid.range(bc);
    let plates = if PLAIN {
        None
    } else {
        c.plates
            .filter(|p| p.near_cell(bd.grid.cell_coord[bc as usize], c.h2.sqrt()))
    };
    for b in s as usize..e as usize {
        let pb = bd.pos[b];
        let p8 = P8::<W>::splat(pb);
        if let Some(pl) = plates {
            // SAFETY: the lanes of the chunks are in range.
            unsafe { hide(chunks, seen, c.pos, pb, pl) };
        }
        let (mut rho8, mut rhon8) = (zero, zero);
        let mut nearest = (f32::MAX, 0u16);
        for ch in chunks.iter() {
            let m = W::load_mask(&ch.mask);
            // SAFETY: fluid positions are only read in this phase; lanes are in range.
            let d = unsafe { c.pos.load::<W>(ch.j as usize, m) } - p8;
            // Branch-free, as in the relaxation: chunks without a close lane add zero.
            let (close, _, om) = omega(d, m, h2, inv_h);
            // Fluids of different mass: each neighbour counts m_j (divided by the boundary
            // particle's own mass, the nearest fluid's, below).
            let om2 = if !PLAIN && c.masses {
                // SAFETY: the lanes are in range of the particle masses.
                om * om * unsafe { W::load(c.mass.as_ptr().add(ch.j as usize), m) }
            } else {
                om * om
            };
            rho8 += om2;
            if !PLAIN && c.near {
                rhon8 += om2 * om;
            }
            if !PLAIN && !single && W::any(close) {
                let (bits, r2) = (W::bits(close), d.dot(d).to_array());
                for (k, &r2k) in r2.iter().enumerate() {
                    if bits >> k & 1 != 0 && r2k < nearest.0 {
                        nearest = (r2k, c.fluid[ch.j as usize + k]);
                    }
                }
            }
        }
        let fb = &c.fluids[nearest.1 as usize];
        let (rho8, rhon8) = if !PLAIN && c.masses {
            let inv = W::splat(1.0 / fb.mass);
            (rho8 * inv, rhon8 * inv)
        } else {
            (rho8, rhon8)
        };
        let rho = bd.static_rho[b] + rho8.sum();
        let rhon = bd.static_rho_near[b] + rhon8.sum();
        let (p, pn) = fb.pressures(rho, rhon);
        // SAFETY: boundary cells are handled once each, so their point ranges are disjoint.
        unsafe {
            *c.bp.at(b) = p;
            *c.bpn.at(b) = pn;
            if !PLAIN && c.masses {
                *c.bm.at(b) = fb.mass;
            }
        }
        if plates.is_some() {
            chunks.copy_from_slice(seen);
        }
    }
}

/// Shared inputs of the relaxation sweep.
pub(crate) struct RelaxCtx<'a> {
    pub h2: f32,
    pub inv_h: f32,
    /// dt²/2.
    pub half: f32,
    pub near: bool,
    pub grid: &'a Grid,
    pub nbr: &'a NbrLists,
    pub fluid: &'a [u16],
    pub fluids: &'a [FluidParams],
    pub bd: &'a Boundary,
    pub bpos: SoaPtr,
    pub b_p: &'a [f32],
    pub b_pn: &'a [f32],
    /// Each boundary particle's mass (the nearest fluid's), used when `pairs` is set.
    pub b_m: &'a [f32],
    pub pos: SoaPtr,
    pub rho_out: SharedMut<f32>,
    pub rev: bool,
    pub wide: bool,
    /// The fluid–fluid table; `None` when it is trivial (one fluid, or fluids alike).
    pub pairs: Option<&'a PairTable>,
    /// Per cell, whether its neighbourhood holds particles of more than one fluid.
    pub mixed: &'a [bool],
    /// Thin plates and, per cell, whether it lies within reach of one.
    pub plates: Option<&'a Plates>,
    pub near_plate: &'a [bool],
    /// Surface tension (`tension`): where each particle's surface normal goes.
    pub normal_out: Option<TensionRelax<'a>>,
}

/// What the relaxation does for the surface forces (`tension`): each particle's normal from
/// the first pass's fluid neighbours, and the adhesion to boundary particles as a displacement
/// in the boundary pass.
#[derive(Clone, Copy)]
pub(crate) struct TensionRelax<'a> {
    pub normal: SoaPtr,
    /// Per fluid: the normal's constant.
    pub scale: &'a [f32],
    /// Per fluid: the adhesion's coefficient times dt² (a displacement; 0: none).
    pub adhesion: &'a [f32],
}

impl RelaxCtx<'_> {
    /// Double density relaxation of the particles of `cell`.
    ///
    /// # Safety
    /// The cell's 3×3×3 neighbourhood must be exclusive to the caller.
    pub unsafe fn cell(&self, cell: u32, sc: &mut Scratch) {
        // Water (no near pressure anywhere) gets its own copy, without the near terms, which
        // would all be zero: the same bytes, fewer instructions.
        // Several fluids: a cell whose neighbourhood holds one fluid runs the one-fluid loop
        // (with the boundary's mass-weighted pressure), a mixed one the per-lane pair terms.
        use crate::lanes::Pair;
        let mode = match self.pairs {
            None => ONE_FLUID,
            Some(_) if self.mixed[cell as usize] => MIXED,
            Some(_) => UNIFORM,
        };
        macro_rules! go {
            ($near:literal, $mode:ident, $normal:literal) => {
                dispatch!(
                    self.wide,
                    relax_avx2::<$near, $mode, $normal>,
                    relax_cell::<Pair, $near, $mode, $normal>,
                    (self, cell, sc)
                )
            };
        }
        match (self.near, mode, self.normal_out.is_some()) {
            (true, ONE_FLUID, false) => go!(true, ONE_FLUID, false),
            (true, UNIFORM, false) => go!(true, UNIFORM, false),
            (true, _, false) => go!(true, MIXED, false),
            (false, ONE_FLUID, false) => go!(false, ONE_FLUID, false),
            (false, UNIFORM, false) => go!(false, UNIFORM, false),
            (false, _, false) => go!(false, MIXED, false),
            (true, ONE_FLUID, true) => go!(true, ONE_FLUID, true),
            (true, UNIFORM, true) => go!(true, UNIFORM, true),
            (true, _, true) => go!(true, MIXED, true),
            (false, ONE_FLUID, true) => go!(false, ONE_FLUID, true),
            (false, UNIFORM, true) => go!(false, UNIFORM, true),
            (false, _, true) => go!(false, MIXED, true),
        }
    }
}

/// Relaxation modes: one fluid (or fluids alike), several fluids in a cell of one fluid, several
/// fluids mixed in the cell's neighbourhood.
const ONE_FLUID: u8 = 0;
const UNIFORM: u8 = 1;
const MIXED: u8 = 2;

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn relax_avx2<const NEAR: bool, const MODE: u8, const NORMAL: bool>(
    c: &RelaxCtx,
    cell: u32,
    sc: &mut Scratch,
) {
    // SAFETY: forwarded.
    unsafe { relax_cell::<crate::lanes::Avx, NEAR, MODE, NORMAL>(c, cell, sc) }
}

/// First relaxation pass over one chunk (number `k` of its list): adds its (near) density
/// terms and records its number in `out` if it has a lane within h. Branch-free: whether a
/// chunk has a close lane is too random to predict, so every chunk is evaluated and its number
/// written, the length advanced only if it has one.
///
/// # Safety
/// The chunk's lanes must be readable; `out` must have spare capacity for one more.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn scan<W: Wide, const NEAR: bool, const WEIGHT: bool>(
    src: SoaPtr,
    k: usize,
    ch: &Chunk,
    p8: P8<W>,
    h2: W,
    inv_h: W,
    weight: W,
    rho: &mut W,
    rhon: &mut W,
    out: &mut Vec<u32>,
) -> (P8<W>, W) {
    let m = W::load_mask(&ch.mask);
    // SAFETY: the caller's contract.
    let d = unsafe { src.load_in::<W>(ch.j as usize, m, ch.bits) } - p8;
    let (close, _, om) = omega(d, m, h2, inv_h);
    // Several fluids: a neighbour of another fluid counts φ_ij times (the pair table).
    let om2 = if WEIGHT { om * om * weight } else { om * om };
    *rho += om2;
    if NEAR {
        *rhon += om2 * om;
    }
    let len = out.len();
    debug_assert!(len < out.capacity());
    // SAFETY: the caller reserved the slot.
    unsafe {
        out.as_mut_ptr().add(len).write(k as u32);
        out.set_len(len + W::any(close) as usize);
    }
    (d, om)
}

/// 1/r where 1 − q > 0 and r > 0, else 0: the unit vectors from i are divided in the second
/// pass, for kept chunks only.
#[inline(always)]
fn inv_r<W: Wide>(om: W, r: W) -> W {
    let zero = W::splat(0.0);
    W::keep(om.gt(zero) & r.gt(zero), W::splat(1.0) / r)
}

/// The pair coefficients of one chunk's lanes for one fluid of the particle (mixed cells):
/// weight φ, other's share, repulsion, density weight, own share.
#[derive(Clone, Copy, Default)]
pub(crate) struct LaneCoefs([[f32; 8]; 5]);

impl LaneCoefs {
    /// The coefficients of fluid row `row` with the lanes' fluids `ids` (masked lanes: 0).
    fn new(row: &[PairCoefficients], ch: &Chunk, fluid: &[u16]) -> LaneCoefs {
        let mut c = LaneCoefs::default();
        for k in 0..8 {
            if ch.bits >> k & 1 == 0 {
                continue;
            }
            let e = row[fluid[ch.j as usize + k] as usize];
            c.0[0][k] = e.weight;
            c.0[1][k] = e.other_share;
            c.0[2][k] = e.repulsion;
            c.0[3][k] = e.density_weight;
            c.0[4][k] = e.own_share;
        }
        c
    }

    #[inline(always)]
    fn get<W: Wide>(&self, k: usize) -> W {
        W::from_array(self.0[k])
    }
}

/// Double density relaxation (Clavet Algorithm 2, thesis eqs. 2.5–2.9) of the particles of
/// `cell`, with the boundary particles' own pressures (`docs/solver.md` §8.3). `MODE` is
/// [`ONE_FLUID`] (one fluid), [`UNIFORM`] (several fluids, this neighbourhood holds one: boundary
/// pressures are mass-weighted, so they are divided by i's mass) or [`MIXED`] (the pair terms of
/// `docs/solver.md` §10.2, lane by lane). With `NORMAL`, the first pass also sums each
/// particle's surface normal (`tension`).
#[inline(always)]
unsafe fn relax_cell<W: Wide, const NEAR: bool, const MODE: u8, const NORMAL: bool>(
    c: &RelaxCtx,
    cell: u32,
    sc: &mut Scratch,
) {
    let pos = c.pos;
    let h2 = W::splat(c.h2);
    let inv_h = W::splat(c.inv_h);
    let half = W::splat(c.half);
    let zero = W::splat(0.0);
    let nc = c.nbr.get(cell);
    let mut branges = [[0u32; 2]; 27];
    let nbr_ = merged_ranges(&c.bd.grid, nc.b, &mut branges);
    let (s, e) = c.grid.range(cell);
    sc.fluid_chunks.clear();
    let own = chunks_of(nc.f, s, &mut sc.fluid_chunks);
    sc.boundary_chunks.clear();
    chunks_of(&branges[..nbr_], u32::MAX, &mut sc.boundary_chunks);
    let plates = c.plates.filter(|_| c.near_plate[cell as usize]);
    let Scratch {
        fluid_chunks: fch,
        boundary_chunks: bch,
        fluid,
        boundary,
        cell_fluids,
        lane_coefs,
        fluid_seen,
        boundary_seen,
    } = sc;
    if MODE == MIXED
        && let Some(t) = c.pairs
    {
        cell_lane_coefs::<W>(
            t,
            c.fluid,
            &c.fluid[s as usize..e as usize],
            fch,
            cell_fluids,
            lane_coefs,
        );
    }
    fluid.clear();
    fluid.reserve(fch.len());
    boundary.clear();
    boundary.reserve(bch.len());
    let Some((own_chunk, own_start)) = own else {
        return;
    };
    for k in 0..e - s {
        let i = if c.rev { e - 1 - k } else { s + k };
        let iu = i as usize;
        // i itself is left out of its chunk for the two passes.
        let (ik, lane) = (
            own_chunk + ((i - own_start) / 8) as usize,
            ((i - own_start) % 8) as usize,
        );
        let saved = fch[ik];
        fch[ik].bits &= !(1 << lane);
        fch[ik].mask[lane] = 0;
        let fi = c.fluid[iu];
        // This particle's fluid's coefficients: chunk k's are coefs[k].
        let coefs: &[LaneCoefs] = if MODE == MIXED {
            let slot = cell_fluids.iter().position(|&f| f == fi).unwrap_or(0);
            let n = fch.len();
            lane_coefs.get(slot * n..(slot + 1) * n).unwrap_or(&[])
        } else {
            &[]
        };
        // SAFETY (all fluid accesses below): the caller's contract (the colour classes make
        // this cell's 3×3×3 block, which holds i and every j, exclusive to this task);
        // boundary positions are never written; every lane is in a range.
        let pi = unsafe { pos.get(iu) };
        if let Some(pl) = plates {
            unsafe {
                hide(fch, fluid_seen, pos, pi, pl);
                hide(bch, boundary_seen, c.bpos, pi, pl);
            }
        }
        let p8 = P8::<W>::splat(pi);
        let (mut rho8, mut rhon8) = (zero, zero);
        let mut n8 = P8::<W>::splat(Vec3A::ZERO);
        fluid.clear();
        boundary.clear();
        for (k, ch) in fch.iter().enumerate() {
            let (d, om) = if MODE == MIXED {
                let w = coefs[k].get::<W>(3);
                unsafe {
                    scan::<W, NEAR, true>(
                        pos, k, ch, p8, h2, inv_h, w, &mut rho8, &mut rhon8, fluid,
                    )
                }
            } else {
                unsafe {
                    scan::<W, NEAR, false>(
                        pos, k, ch, p8, h2, inv_h, zero, &mut rho8, &mut rhon8, fluid,
                    )
                }
            };
            if NORMAL {
                n8 += d.scale(om);
            }
        }
        // Fluids of different mass: a boundary neighbour counts m_b/m_i in the density and
        // i takes 2·m_b/(m_i + m_b) of the pair displacement, as with a fluid neighbour.
        let mi = match c.pairs {
            Some(t) if MODE != ONE_FLUID => W::splat(t.mass(fi)),
            _ => zero,
        };
        unsafe { scan_boundary::<W, NEAR, MODE>(c, bch, p8, mi, &mut rho8, &mut rhon8, boundary) };
        let rho = rho8.sum();
        let rhon = rhon8.sum();
        let (p, pn) = c.fluids[fi as usize].pressures(rho, rhon);
        let (pv, pnv) = (W::splat(p), W::splat(pn));
        // SAFETY: as above.
        let dx = unsafe {
            push_fluid::<W, NEAR, MODE>(
                pos,
                fluid,
                fch,
                coefs,
                p8,
                [h2, inv_h, half],
                pv,
                pnv,
                p,
                pn,
            )
        };
        let dx = unsafe {
            push_boundary::<W, NEAR, MODE, NORMAL>(c, boundary, bch, fi, p8, pv, pnv, mi, dx)
        };
        if plates.is_some() {
            fch.copy_from_slice(fluid_seen);
            bch.copy_from_slice(boundary_seen);
        }
        fch[ik] = saved;
        unsafe {
            pos.set(iu, pi - dx.sum());
            *c.rho_out.at(iu) = rho;
            if NORMAL && let Some(t) = c.normal_out {
                t.normal.set(iu, n8.sum() * t.scale[fi as usize]);
            }
        }
    }
}

/// The first pass of [`relax_cell`] over i's boundary neighbours: their share of i's density
/// and near density (several fluids: weighted m_b/m_i, `mi` being i's mass), listing the chunks
/// with a lane within h in `out`.
///
/// # Safety
/// [`relax_cell`]'s: every lane in range.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn scan_boundary<W: Wide, const NEAR: bool, const MODE: u8>(
    c: &RelaxCtx,
    bch: &[Chunk],
    p8: P8<W>,
    mi: W,
    rho8: &mut W,
    rhon8: &mut W,
    out: &mut Vec<u32>,
) {
    let (h2, inv_h, zero) = (W::splat(c.h2), W::splat(c.inv_h), W::splat(0.0));
    for (k, ch) in bch.iter().enumerate() {
        if MODE == ONE_FLUID {
            unsafe { scan::<W, NEAR, false>(c.bpos, k, ch, p8, h2, inv_h, zero, rho8, rhon8, out) };
        } else {
            let m = W::load_mask(&ch.mask);
            let w = unsafe { W::load(c.b_m.as_ptr().add(ch.j as usize), m) } / mi;
            unsafe { scan::<W, NEAR, true>(c.bpos, k, ch, p8, h2, inv_h, w, rho8, rhon8, out) };
        }
    }
}

/// The coefficients of every chunk's lanes for each fluid among a cell's particles (`own`),
/// once for the cell rather than once for each particle: `lane_coefs[slot·n + k]` is chunk k's
/// for the fluid `cell_fluids[slot]`, n the number of chunks. With at most eight fluids the
/// lanes pick their coefficients from the row's eight-lane tables ([`Wide::pick`]), the same
/// values [`LaneCoefs::new`] looks up one by one.
#[inline(always)]
fn cell_lane_coefs<W: Wide>(
    t: &PairTable,
    fluid: &[u16],
    own: &[u16],
    fch: &[Chunk],
    cell_fluids: &mut Vec<u16>,
    lane_coefs: &mut Vec<LaneCoefs>,
) {
    cell_fluids.clear();
    for &f in own {
        if !cell_fluids.contains(&f) {
            cell_fluids.push(f);
        }
    }
    lane_coefs.clear();
    for &f in cell_fluids.iter() {
        let row = t.row(f);
        if row.len() > 8 {
            lane_coefs.extend(fch.iter().map(|ch| LaneCoefs::new(row, ch, fluid)));
            continue;
        }
        // The row as five tables of eight lanes, in the order of `LaneCoefs`.
        let mut tables = [[0f32; 8]; 5];
        for (k, e) in row.iter().enumerate() {
            let c = [
                e.weight,
                e.other_share,
                e.repulsion,
                e.density_weight,
                e.own_share,
            ];
            for (q, v) in c.into_iter().enumerate() {
                tables[q][k] = v;
            }
        }
        // Loops, not closures: a closure is compiled apart from the AVX2 function it is
        // called from, without its instructions.
        for ch in fch {
            let j = ch.j as usize;
            if j + 8 > fluid.len() {
                lane_coefs.push(LaneCoefs::new(row, ch, fluid));
                continue;
            }
            let (m, zero) = (W::mask(ch.bits), W::splat(0.0));
            let ids = fluid[j..j + 8].as_ptr();
            let mut c = LaneCoefs::default();
            for (out, q) in c.0.iter_mut().zip(&tables) {
                // SAFETY: lanes j..j + 8 are in the fluids' array (checked above).
                let v = unsafe { W::pick(W::from_array(*q), ids) };
                *out = W::select(m, v, zero).to_array();
            }
            lane_coefs.push(c);
        }
    }
}

/// The second pass of [`relax_cell`] over i's fluid neighbours (the chunks `fluid` lists):
/// each pair's displacement dt²/2·(P + P^near·(1 − q))(1 − q) r̂, half to j, which is moved at
/// once, and half to i, returned (several fluids: shared in inverse proportion to mass, with
/// the pair's repulsion). `[h2, inv_h, half]` are h², 1/h and dt²/2; `p`, `pn` are i's
/// pressures.
///
/// # Safety
/// [`relax_cell`]'s: every j is exclusive to this task and every lane in range.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn push_fluid<W: Wide, const NEAR: bool, const MODE: u8>(
    pos: SoaPtr,
    fluid: &[u32],
    fch: &[Chunk],
    coefs: &[LaneCoefs],
    p8: P8<W>,
    [h2, inv_h, half]: [W; 3],
    pv: W,
    pnv: W,
    p: f32,
    pn: f32,
) -> P8<W> {
    let mut dx = P8::<W>::splat(Vec3A::ZERO);
    // Repulsion acts even at zero pressure, so mixed cells always take the second pass.
    if p != 0.0 || pn != 0.0 || MODE == MIXED {
        for &k in fluid.iter() {
            let ch = &fch[k as usize];
            let (j, m) = (ch.j as usize, W::load_mask(&ch.mask));
            // i's and j's positions are those of the first pass: each j is in one chunk,
            // and the chunks are updated one after another.
            let pj = unsafe { pos.load_in::<W>(j, m, ch.bits) };
            let d = pj - p8;
            let (_, r, om) = omega(d, m, h2, inv_h);
            let p = if NEAR { pv + pnv * om } else { pv };
            if MODE == MIXED {
                // p_ij = φ_ij·p_i + ξ_ij·k_i·(1 − q), the pair displacement shared in
                // inverse proportion to mass, so m_i·Δx_i + m_j·Δx_j = 0.
                let cf = &coefs[k as usize];
                let (w, other, rep, own) = (
                    cf.get::<W>(0),
                    cf.get::<W>(1),
                    cf.get::<W>(2),
                    cf.get::<W>(4),
                );
                let p = p * w + rep * om;
                let dd = d.scale(inv_r(om, r)).scale(half * om * p);
                unsafe { pos.store_in(j, ch.bits, pj + dd.scale(other)) };
                dx += dd.scale(own);
            } else {
                let dd = d.scale(inv_r(om, r)).scale(half * om * p);
                unsafe { pos.store_in(j, ch.bits, pj + dd) };
                dx += dd;
            }
        }
    }
    dx
}

/// The second pass of [`relax_cell`] over i's boundary neighbours (the chunks `boundary`
/// lists): the walls' push with the boundary particles' own pressures (never a pull), and with
/// surface tension the adhesion's pull towards them, added to i's displacement `dx`.
///
/// # Safety
/// [`relax_cell`]'s: every lane in range.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn push_boundary<W: Wide, const NEAR: bool, const MODE: u8, const NORMAL: bool>(
    c: &RelaxCtx,
    boundary: &[u32],
    bch: &[Chunk],
    fi: u16,
    p8: P8<W>,
    pv: W,
    pnv: W,
    mi: W,
    mut dx: P8<W>,
) -> P8<W> {
    let (h2, inv_h, half, zero) = (
        W::splat(c.h2),
        W::splat(c.inv_h),
        W::splat(c.half),
        W::splat(0.0),
    );
    // Adhesion (surface tension on): the wall pulls i towards its boundary particles by
    // adh·A(q)·r̂ (`tension`), a velocity change of adh·A(q)·r̂/dt once the step ends.
    let adh = match c.normal_out {
        Some(t) if NORMAL => t.adhesion[fi as usize],
        _ => 0.0,
    };
    for &k in boundary.iter() {
        let ch = &bch[k as usize];
        let (j, m) = (ch.j as usize, W::load_mask(&ch.mask));
        let d = unsafe { c.bpos.load_in::<W>(j, m, ch.bits) } - p8;
        let (_, r, om) = omega(d, m, h2, inv_h);
        if NORMAL && adh != 0.0 {
            // A(q) ∝ (−4q² + 6q − 2)^¼ on ½ < q < 1 (0 at both ends; lanes beyond h have
            // om = 0, so q = 1 and no pull).
            let q = W::splat(1.0) - om;
            let poly = (W::splat(6.0) - W::splat(4.0) * q) * q - W::splat(2.0);
            let shell = q.gt(W::splat(0.5)) & poly.gt(zero);
            let a = W::keep(shell, poly).sqrt().sqrt();
            dx = dx - d.scale(inv_r(om, r) * a * W::splat(adh));
        }
        let bp = unsafe { W::load(c.b_p.as_ptr().add(j), m) };
        // Walls push and never pull: a cohesive fluid's negative pressure is its surface
        // tension, and letting it act on boundary particles glues the fluid to every wall
        // (a falling blob spreads into a film). Water's pressures are never negative, so
        // this changes nothing for it.
        let pb = (pv + bp).max(zero);
        let p = if NEAR {
            let bpn = unsafe { W::load(c.b_pn.as_ptr().add(j), m) };
            pb + (pnv + bpn) * om
        } else {
            pb
        };
        let dd = d.scale(inv_r(om, r)).scale(half * om * p);
        if MODE == ONE_FLUID {
            dx += dd;
        } else {
            let bm = unsafe { W::load(c.b_m.as_ptr().add(j), m) };
            dx += dd.scale((bm + bm) / (mi + bm));
        }
    }
    dx
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lanes::{Pair, Soa};

    /// Three fluids of different viscosities, masses, diffusibilities and repulsions.
    fn fluids() -> Vec<FluidParams> {
        [
            (0.5, 0.1, 0.0, 1.0),
            (3.0, 0.7, 0.25, 2.0),
            (0.0, 2.5, 1.5, 3.0),
        ]
        .iter()
        .enumerate()
        .map(|(k, &(sigma, beta, nu_rate, mass))| {
            let mut f = liquidsim_scene::Fluid::new("f", 0.01);
            f.mass = mass;
            f.diffusibility = 0.25 * k as f32;
            f.repulsion = 0.5 * k as f32;
            FluidParams {
                sigma,
                beta,
                nu_rate,
                ..FluidParams::from_fluid(&f, k).unwrap()
            }
        })
        .collect()
    }

    #[test]
    fn viscosity_tables_give_the_lookups_bits() {
        let fluids = fluids();
        let fluid: Vec<u16> = (0..24u16).map(|k| (k * 7 + k / 5) % 3).collect();
        let (grid, nbr, soa) = (Grid::default(), NbrLists::default(), Soa::default());
        let ctx = |tables: Option<[[f32; 8]; 3]>| ViscosityCtx {
            h2: 1.0,
            inv_h: 1.0,
            half_dt: 0.5,
            grid: &grid,
            nbr: &nbr,
            fluid: &fluid,
            fluids: &fluids,
            pos: soa.ptr_const(),
            vel: soa.ptr_const(),
            rev: false,
            wide: false,
            uniform: false,
            symmetric: true,
            tables,
            mixed: None,
            plates: None,
            near_plate: &[],
            tension: None,
        };
        let mut t = [[0f32; 8]; 3];
        for (k, f) in fluids.iter().enumerate() {
            (t[0][k], t[1][k], t[2][k]) = (f.sigma, f.beta, f.nu_rate);
        }
        let (with, without) = (ctx(Some(t)), ctx(None));
        let bits = |v: (Pair, Pair, Pair)| [v.0, v.1, v.2].map(|w| w.to_array().map(f32::to_bits));
        for fi in &fluids {
            for j in 0..=16 {
                for valid in [0xff, 0x0f, 0xa5, 0x80, 0] {
                    assert_eq!(
                        bits(pair_viscosity::<Pair>(&with, fi, j, valid)),
                        bits(pair_viscosity::<Pair>(&without, fi, j, valid)),
                        "chunk at {j}, lanes {valid:#x}"
                    );
                }
            }
        }
    }

    #[test]
    fn pair_coefficient_tables_give_the_lookups_bits() {
        let fluids = fluids();
        let table = PairTable::new(&fluids);
        assert!(!table.is_trivial());
        let fluid: Vec<u16> = (0..40u16).map(|k| (k * 5 + k / 3) % 3).collect();
        let mut chunks = Vec::new();
        // Ranges whose chunks end part-full, and one that runs to the end of the array.
        chunks_of(&[[0, 11], [13, 29], [30, 40]], u32::MAX, &mut chunks);
        let (mut cell_fluids, mut picked) = (Vec::new(), Vec::new());
        cell_lane_coefs::<Pair>(
            &table,
            &fluid,
            &fluid[3..9],
            &chunks,
            &mut cell_fluids,
            &mut picked,
        );
        assert_eq!(cell_fluids.len(), 3, "every fluid among the cell's");
        for (slot, &f) in cell_fluids.iter().enumerate() {
            for (k, ch) in chunks.iter().enumerate() {
                let want = LaneCoefs::new(table.row(f), ch, &fluid);
                let got = &picked[slot * chunks.len() + k];
                assert_eq!(
                    got.0.map(|l| l.map(f32::to_bits)),
                    want.0.map(|l| l.map(f32::to_bits)),
                    "fluid {f}, chunk at {}",
                    ch.j
                );
            }
        }
    }
}
