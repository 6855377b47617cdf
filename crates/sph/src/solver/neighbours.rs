//! The neighbour search (`docs/solver.md` §12): the grid of the predicted positions, the
//! reordering of the particle arrays into cell order, each cell's neighbour ranges, and the
//! colour-class sweep the Gauss–Seidel phases run on.

use rayon::prelude::*;

use crate::grid::Grid;
use crate::kernels::NbrLists;

use super::*;

/// One cell's neighbour ranges when neither grid wraps: for each of its nine rows (dz, then
/// dy, from −1 to 1) the fluid cells x − 1 ..= x + 1, consecutive, as one point range (merged
/// with the previous row's where contiguous) and the boundary cells' indices. These are the
/// lists the lookup of each of the 27 cells gives, found from the buckets alone. Returns the
/// counts of fluid ranges and boundary cells written to `lf` and `lb`.
fn dense_cell(
    grid: &Grid,
    bgrid: &Grid,
    has_boundary: bool,
    c: IVec3,
    lf: &mut [[u32; 2]; 27],
    lb: &mut [u32; 27],
) -> (usize, usize) {
    let (mut nf, mut nb) = (0usize, 0usize);
    for r in 0..9 {
        let cc = c + IVec3::new(0, r % 3 - 1, r / 3 - 1);
        let [k0, k1] = grid.row_around(cc).unwrap_or([0, 0]);
        if k0 < k1 {
            let (s, e) = (grid.cell_start[k0 as usize], grid.cell_start[k1 as usize]);
            if nf > 0 && lf[nf - 1][1] == s {
                lf[nf - 1][1] = e;
            } else {
                lf[nf] = [s, e];
                nf += 1;
            }
        }
        if has_boundary {
            let [b0, b1] = bgrid.row_around(cc).unwrap_or([0, 0]);
            for k in b0..b1 {
                lb[nb] = k;
                nb += 1;
            }
        }
    }
    (nf, nb)
}

impl Solver {
    /// Builds the grid on the predicted positions, reorders the particle arrays into cell order
    /// and gathers each cell's neighbour ranges.
    pub(super) fn neighbour_search(&mut self, dt: f32) {
        let inv_h = self.inv_h;
        let n = self.p.pos.len();
        resize_tight(&mut self.ws.coords, n, IVec3::ZERO);
        self.ws
            .coords
            .par_iter_mut()
            .zip(self.p.pos.par_iter().zip(self.p.vel.par_iter()))
            .with_min_len(4096)
            .for_each(|(c, (p, v))| *c = cell_of(*p + *v * dt, inv_h));
        // Within a cell, particles in id order: the build visits them in their current order,
        // then each cell is sorted by id (the same permutation as a build in id order).
        self.ws.grid.build(&self.ws.coords, None, &mut self.ws.perm);
        self.ws.grid.sort_cells_by(&mut self.ws.perm, &self.p.id);
        let perm = &self.ws.perm;
        // The start-of-step positions are dead until the prediction sets them: their array is
        // the scratch of the reorderings of the positions and velocities.
        permute(&mut self.p.pos, perm, &mut self.p.prev);
        permute(&mut self.p.vel, perm, &mut self.p.prev);
        permute(&mut self.p.fluid, perm, &mut self.ws.scratch_u16);
        permute(&mut self.p.id, perm, &mut self.ws.scratch_u32);
        if self.tension.on {
            // The last relaxation's densities and normals follow their particles.
            self.tension.reorder(perm, &self.p.fluid, &self.p.rho);
        }
        let idx = SharedMut(self.p.index_of.as_mut_ptr());
        self.p
            .id
            .par_iter()
            .enumerate()
            .with_min_len(8192)
            .for_each(|(k, &id)| {
                // SAFETY: `id` is a permutation of 0..n, so every slot is written once.
                unsafe { *idx.at(id as usize) = k as u32 };
            });
        resize_tight(&mut self.p.rho, n, 0.0);
        self.ws.colours.build(&self.ws.grid);
        let cells = self.ws.grid.cells();
        if self.use_springs {
            resize_tight(&mut self.ws.slot_cell, n, 0);
            let sc = SharedMut(self.ws.slot_cell.as_mut_ptr());
            let grid = &self.ws.grid;
            (0..cells as u32)
                .into_par_iter()
                .with_min_len(256)
                .for_each(|c| {
                    let (s, e) = grid.range(c);
                    for k in s..e {
                        // SAFETY: cell ranges are disjoint.
                        unsafe { *sc.at(k as usize) = c };
                    }
                });
        }
        self.neighbour_cells();
        if !self.pairs.is_trivial() {
            self.mark_mixed_cells();
            let (fluids, fluid) = (&self.fluids, &self.p.fluid);
            self.ws.mass.clear();
            self.ws
                .mass
                .extend(fluid.iter().map(|&f| fluids[f as usize].mass));
        }
        if !self.plates.is_empty() {
            let (plates, h) = (&self.plates, self.h);
            self.ws.near_plate.clear();
            self.ws.near_plate.extend(
                self.ws
                    .grid
                    .cell_coord
                    .iter()
                    .map(|&c| plates.near_cell(c, h)),
            );
        }
    }

    /// Marks the cells whose neighbour ranges hold particles of more than one fluid.
    pub(super) fn mark_mixed_cells(&mut self) {
        resize_tight(&mut self.ws.mixed, self.ws.grid.cells(), false);
        let (nbr, fluid) = (&self.ws.nbr, &self.p.fluid);
        self.ws
            .mixed
            .par_iter_mut()
            .enumerate()
            .with_min_len(256)
            .for_each(|(c, mixed)| {
                let mut ranges = nbr.get(c as u32).f.iter();
                let first = ranges
                    .clone()
                    .find(|r| r[1] > r[0])
                    .map_or(0, |r| fluid[r[0] as usize]);
                *mixed = ranges.any(|r| {
                    fluid[r[0] as usize..r[1] as usize]
                        .iter()
                        .any(|&f| f != first)
                });
            });
    }

    /// Each cell's neighbour ranges: fluid point ranges merged where contiguous, boundary cells.
    pub(super) fn neighbour_cells(&mut self) {
        let cells = self.ws.grid.cells();
        let grid = &self.ws.grid;
        let bgrid = &self.boundary.grid;
        let has_boundary = self.boundary.len() > 0;
        let dense = !grid.wraps() && (!has_boundary || !bgrid.wraps());
        // Without hash wrap-around (in both grids), each 3-cell row of a neighbourhood is a
        // run of consecutive cells found from its buckets alone (`dense_cell`). Otherwise,
        // cells in runs of 64; within a run, a cell that follows its x-neighbour takes two
        // thirds of its 3×3 rows of cells from it and looks up only the new column. Either
        // way, each run lists its cells' ranges in a packed list of its own; the runs' lists
        // are then copied into the shared one.
        const RUN: usize = 64;
        let runs: Vec<NbrLists> = (0..cells.div_ceil(RUN))
            .into_par_iter()
            .map(|run| {
                let len = RUN.min(cells - run * RUN);
                let mut out = NbrLists {
                    start: Vec::with_capacity(len + 1),
                    f: Vec::with_capacity(len * 9),
                    b: Vec::with_capacity(len * 3),
                };
                out.start.push([0, 0]);
                // One cell's fluid ranges and boundary cells, at most 27 of each.
                let mut lf = [[0u32; 2]; 27];
                let mut lb = [0u32; 27];
                // Cell indices of the 3×3 rows, `NONE` where a cell is empty.
                const NONE: u32 = u32::MAX;
                let some = |k: u32| (k != NONE).then_some(k);
                let mut rows_f = [[NONE; 3]; 9];
                let mut rows_b = [[NONE; 3]; 9];
                let mut prev: Option<IVec3> = None;
                for o in 0..len {
                    let c = grid.cell_coord[run * RUN + o];
                    if dense {
                        let (nf, nb) = dense_cell(grid, bgrid, has_boundary, c, &mut lf, &mut lb);
                        out.f.extend_from_slice(&lf[..nf]);
                        out.b.extend_from_slice(&lb[..nb]);
                        out.start.push([out.f.len() as u32, out.b.len() as u32]);
                        continue;
                    }
                    let shift = prev == Some(c - IVec3::X);
                    prev = Some(c);
                    for (r, (rf, rb)) in rows_f.iter_mut().zip(rows_b.iter_mut()).enumerate() {
                        let (dy, dz) = (r as i32 % 3 - 1, r as i32 / 3 - 1);
                        if shift {
                            let cc = c + IVec3::new(1, dy, dz);
                            let kf = grid.find_after(some(rf[2]), cc).unwrap_or(NONE);
                            *rf = [rf[1], rf[2], kf];
                            if has_boundary {
                                let kb = bgrid.find_after(some(rb[2]), cc).unwrap_or(NONE);
                                *rb = [rb[1], rb[2], kb];
                            }
                        } else {
                            let (mut pf, mut pb) = (None, None);
                            for dx in -1..=1 {
                                let cc = c + IVec3::new(dx, dy, dz);
                                pf = grid.find_after(pf, cc);
                                rf[(dx + 1) as usize] = pf.unwrap_or(NONE);
                                if has_boundary {
                                    pb = bgrid.find_after(pb, cc);
                                    rb[(dx + 1) as usize] = pb.unwrap_or(NONE);
                                }
                            }
                        }
                    }
                    // Fluid ranges merged on the fly where contiguous (x-neighbours are
                    // adjacent in the dense case); rows come in increasing order unless the
                    // hash wraps, and only then are they sorted and merged again (the same
                    // maximal runs either way).
                    let (mut nf, mut nb) = (0usize, 0usize);
                    let mut ordered = true;
                    for (rf, rb) in rows_f.iter().zip(&rows_b) {
                        for &k in rf {
                            if k == NONE {
                                continue;
                            }
                            let (s, e) = grid.range(k);
                            if nf > 0 && lf[nf - 1][1] == s {
                                lf[nf - 1][1] = e;
                            } else {
                                ordered &= nf == 0 || lf[nf - 1][1] < s;
                                lf[nf] = [s, e];
                                nf += 1;
                            }
                        }
                        for &k in rb {
                            if k != NONE {
                                lb[nb] = k;
                                nb += 1;
                            }
                        }
                    }
                    if !ordered {
                        let f = &mut lf[..nf];
                        f.sort_unstable_by_key(|r| r[0]);
                        let mut m = 0usize;
                        for k in 1..nf {
                            if f[k][0] == f[m][1] {
                                f[m][1] = f[k][1];
                            } else {
                                m += 1;
                                f[m] = f[k];
                            }
                        }
                        nf = m + 1;
                    }
                    out.f.extend_from_slice(&lf[..nf]);
                    out.b.extend_from_slice(&lb[..nb]);
                    out.start.push([out.f.len() as u32, out.b.len() as u32]);
                }
                out
            })
            .collect();
        // Each run's offsets in the shared list.
        let mut at = Vec::with_capacity(runs.len() + 1);
        at.push([0u32, 0u32]);
        for r in &runs {
            let a = at[at.len() - 1];
            at.push([a[0] + r.f.len() as u32, a[1] + r.b.len() as u32]);
        }
        let total = at[runs.len()];
        let nbr = &mut self.ws.nbr;
        resize_tight(&mut nbr.start, cells + 1, [0, 0]);
        resize_tight(&mut nbr.f, total[0] as usize, [0, 0]);
        resize_tight(&mut nbr.b, total[1] as usize, 0);
        let (start, f, b) = (
            SharedMut(nbr.start.as_mut_ptr()),
            SharedMut(nbr.f.as_mut_ptr()),
            SharedMut(nbr.b.as_mut_ptr()),
        );
        runs.par_iter().enumerate().for_each(|(k, r)| {
            let a = at[k];
            // SAFETY: the runs' slices of the three arrays are disjoint and in bounds (the
            // offsets are the prefix sums of their lengths; run k's cells start at k·RUN).
            unsafe {
                for (c, s) in r.start[1..].iter().enumerate() {
                    *start.at(k * RUN + c + 1) = [s[0] + a[0], s[1] + a[1]];
                }
                std::ptr::copy_nonoverlapping(r.f.as_ptr(), f.at(a[0] as usize), r.f.len());
                std::ptr::copy_nonoverlapping(r.b.as_ptr(), b.at(a[1] as usize), r.b.len());
            }
        });
        nbr.start[0] = [0, 0];
    }

    /// [`Solver::sweep`] with the blocks of a class taken two at a time: `work(a, b, sa, sb)`
    /// gets a cell of each (the k-th of each block in its order, `b` `None` once the second
    /// block has no more), which the kernel may run interleaved, their neighbourhoods being
    /// disjoint; `sa` and `sb` are the two cells' scratch buffers.
    pub(super) fn sweep_pairs<F>(
        colours: &Colouring,
        pool: &mut Vec<Mutex<Scratch>>,
        rev: bool,
        work: F,
    ) where
        F: Fn(u32, Option<u32>, &mut Scratch, &mut Scratch) + Sync,
    {
        let threads = rayon::current_num_threads().max(1);
        if pool.len() < 2 * threads {
            pool.resize_with(2 * threads, Default::default);
        }
        let pool = &*pool;
        let slots = pool.len() / 2;
        for c in 0..8 {
            let c = if rev { 7 - c } else { c };
            let (b0, b1) = (colours.class[c] as usize, colours.class[c + 1] as usize);
            if b0 == b1 {
                continue;
            }
            (0..(b1 - b0).div_ceil(2)).into_par_iter().for_each(|m| {
                let k = rayon::current_thread_index().unwrap_or(0) % slots;
                // As in `sweep`: never contended, and reset by the kernels anyway.
                let mut sa = pool[2 * k].lock().unwrap_or_else(|e| e.into_inner());
                let mut sb = pool[2 * k + 1].lock().unwrap_or_else(|e| e.into_inner());
                let block = |b: usize| -> &[u32] {
                    if b < b1 {
                        let (s, e) = (colours.blocks[b] as usize, colours.blocks[b + 1] as usize);
                        &colours.cells[s..e]
                    } else {
                        &[]
                    }
                };
                let (x, y) = (block(b0 + 2 * m), block(b0 + 2 * m + 1));
                let at = |cells: &[u32], t: usize| -> Option<u32> {
                    if rev {
                        cells.len().checked_sub(t + 1).map(|i| cells[i])
                    } else {
                        cells.get(t).copied()
                    }
                };
                for t in 0..x.len().max(y.len()) {
                    match (at(x, t), at(y, t)) {
                        (Some(a), b) => work(a, b, &mut sa, &mut sb),
                        (None, Some(b)) => work(b, None, &mut sb, &mut sa),
                        (None, None) => {}
                    }
                }
            });
        }
    }

    /// Runs `work(cell, rev)` over all cells, colour class by colour class, in parallel over
    /// the blocks of a class, cells of a block in order. `work` may touch only particles of the
    /// cell's 3×3×3 neighbourhood. With `rev` classes, cells and (by `work`) particles go in
    /// reverse order: alternating it step by step (symmetric Gauss–Seidel) keeps the order of
    /// the in-place updates from drifting the fluid in one direction.
    pub(super) fn sweep<F>(colours: &Colouring, pool: &mut Vec<Mutex<Scratch>>, rev: bool, work: F)
    where
        F: Fn(u32, &mut Scratch) + Sync,
    {
        let threads = rayon::current_num_threads().max(1);
        if pool.len() < threads {
            pool.resize_with(threads, Default::default);
        }
        let pool = &*pool;
        for c in 0..8 {
            let c = if rev { 7 - c } else { c };
            let (b0, b1) = (colours.class[c] as usize, colours.class[c + 1] as usize);
            if b0 == b1 {
                continue;
            }
            (b0..b1).into_par_iter().for_each(|b| {
                let k = rayon::current_thread_index().unwrap_or(0) % pool.len();
                // A worker runs one block at a time, so the lock is never contended; a
                // poisoned lock only means an earlier panic, and the scratch is reset anyway.
                let mut sc = pool[k].lock().unwrap_or_else(|e| e.into_inner());
                let (s, e) = (colours.blocks[b] as usize, colours.blocks[b + 1] as usize);
                let cells = &colours.cells[s..e];
                if rev {
                    cells.iter().rev().for_each(|&cell| work(cell, &mut sc));
                } else {
                    cells.iter().for_each(|&cell| work(cell, &mut sc));
                }
            });
        }
    }
}
