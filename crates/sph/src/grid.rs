//! Neighbour search (`docs/solver.md` §12.1): a uniform grid of cell size h stored in a spatial
//! hash (Teschner et al. 2003) and rebuilt every step by a parallel, stable counting sort.
//!
//! The hash is modular: a cell (i, j, k) goes to bucket `(i mod A) + A·((j mod B) + B·(k mod C))`
//! with A, B, C powers of two sized each step from the occupied cells' extent and capped at about
//! twice the particle count. While the particles' extent fits, buckets are a dense, spatially
//! ordered table (x-neighbour cells are adjacent in memory); beyond it, far cells share buckets and
//! are told apart by their stored coordinates. Memory is O(particles), never O(domain volume).
//!
//! The scatter visits particles in id order, so within a cell particles are always sorted by id:
//! the order of work, hence every result, depends only on the state, not on thread count or on
//! the order of the previous step (which makes a resumed run equal an uninterrupted one).

use glam::{I64Vec3, IVec3, Vec3A};
use rayon::prelude::*;

/// A raw pointer that may be shared across threads; users guarantee disjoint access.
#[derive(Clone, Copy)]
pub(crate) struct SharedMut<T>(pub *mut T);
// SAFETY: the pointer is only dereferenced at indices that no other thread touches at the same
// time (documented at each use).
unsafe impl<T: Send> Send for SharedMut<T> {}
unsafe impl<T: Send> Sync for SharedMut<T> {}

impl<T> SharedMut<T> {
    /// Pointer to element `i`.
    ///
    /// # Safety
    /// `i` must be in bounds and no other thread may access element `i` concurrently.
    #[inline(always)]
    pub unsafe fn at(self, i: usize) -> *mut T {
        // SAFETY: forwarded to the caller.
        unsafe { self.0.add(i) }
    }
}

/// The cell containing `p` for `inv_h = 1/h`.
#[inline(always)]
pub(crate) fn cell_of(p: Vec3A, inv_h: f32) -> IVec3 {
    (p * inv_h).floor().as_ivec3()
}

/// Colour class of a cell: the parities of its 2×2×2 block's coordinates. Two cells of one class
/// in different blocks are ≥ 3 cells apart on some axis, so their 3×3×3 neighbourhoods are
/// disjoint (the blocks, of edge 2h, are ≥ 2h apart).
#[inline(always)]
pub(crate) fn colour_of(c: IVec3) -> usize {
    let b: IVec3 = c >> 1i32;
    ((b.x & 1) | ((b.y & 1) << 1) | ((b.z & 1) << 2)) as usize
}

/// The cells of a grid grouped for the parallel Gauss–Seidel sweeps: blocks of 2×2×2 cells in
/// 8 colour classes ([`colour_of`]).
#[derive(Debug, Default, Clone)]
pub(crate) struct Colouring {
    /// Cell indices ordered by class, then block (z, y, x), then cell index.
    pub cells: Vec<u32>,
    /// Cells of block k are `cells[blocks[k]..blocks[k + 1]]`.
    pub blocks: Vec<u32>,
    /// Blocks of class c are `class[c]..class[c + 1]`.
    pub class: [u32; 9],
    keys: Vec<(u64, u32)>,
}

impl Colouring {
    /// Groups the cells of `grid`.
    pub fn build(&mut self, grid: &Grid) {
        let (lo, hi) = grid
            .cell_coord
            .iter()
            .fold((IVec3::MAX, IVec3::MIN), |(a, b), &c| (a.min(c), b.max(c)));
        let lo: IVec3 = lo >> 1i32;
        let span = (hi >> 1i32).as_i64vec3() - lo.as_i64vec3();
        self.keys.clear();
        self.cells.clear();
        // Class and block coordinates packed in one integer (the common case).
        let packed = |c: IVec3| -> u64 {
            let b = ((c >> 1i32) - lo).as_u64vec3();
            (colour_of(c) as u64) << 57 | b.z << 38 | b.y << 19 | b.x
        };
        // Where the blocks' extent is not much larger than the cells' count, a counting sort
        // over the blocks' ranks orders the cells in two passes. The ranks follow the packed
        // keys' order (within a class the block coordinates all have the class's parities, so
        // halving them keeps their order), and the cells are visited in index order, which
        // breaks ties as the keys' cell index does: the same order as the sort below.
        let e: glam::U64Vec3 = (span.max(I64Vec3::ZERO).as_u64vec3() >> 1u64) + 1;
        let ranks = 8 * e.x * e.y * e.z;
        let cells = grid.cells();
        if span.max_element() < 1 << 19 && ranks <= 4 * cells as u64 + 4096 {
            let rank = |c: IVec3| -> usize {
                let b: glam::U64Vec3 = ((c >> 1i32) - lo).as_u64vec3() >> 1u64;
                ((colour_of(c) as u64 * e.z + b.z) * e.y + b.y) as usize * e.x as usize
                    + b.x as usize
            };
            let mut counts = vec![0u32; ranks as usize + 1];
            for &c in &grid.cell_coord {
                counts[rank(c) + 1] += 1;
            }
            for r in 0..ranks as usize {
                counts[r + 1] += counts[r];
            }
            self.cells.resize(cells, 0);
            for (k, &c) in grid.cell_coord.iter().enumerate() {
                let at = &mut counts[rank(c)];
                self.cells[*at as usize] = k as u32;
                *at += 1;
            }
        } else {
            if span.max_element() < 1 << 19 {
                self.keys.extend(
                    grid.cell_coord
                        .iter()
                        .enumerate()
                        .map(|(k, &c)| (packed(c), k as u32)),
                );
            } else {
                // A huge extent: rank the blocks by full coordinates first.
                let mut full: Vec<(u32, i32, i32, i32, u32)> = grid
                    .cell_coord
                    .iter()
                    .enumerate()
                    .map(|(k, &c)| {
                        let b: IVec3 = c >> 1i32;
                        (colour_of(c) as u32, b.z, b.y, b.x, k as u32)
                    })
                    .collect();
                full.sort_unstable();
                let mut rank = 0u64;
                let mut prev = None;
                for &(col, z, y, x, k) in &full {
                    if prev.is_some() && prev != Some((col, z, y, x)) {
                        rank += 1;
                    }
                    prev = Some((col, z, y, x));
                    self.keys.push(((col as u64) << 57 | rank, k));
                }
            }
            // Keys are unique (the cell index), so the unstable sort is deterministic, and the
            // same in parallel or not; a few thousand cells sort faster on one thread.
            if self.keys.len() < 1 << 14 {
                self.keys.sort_unstable();
            } else {
                self.keys.par_sort_unstable();
            }
            self.cells.extend(self.keys.iter().map(|&(_, k)| k));
        }
        // The blocks and classes: a new block where the key changes (the packed key, or the
        // huge extent's rank).
        self.blocks.clear();
        self.class = [0; 9];
        let mut prev = None;
        for (at, &k) in self.cells.iter().enumerate() {
            let key = match self.keys.get(at) {
                Some(&(key, _)) => key,
                None => packed(grid.cell_coord[k as usize]),
            };
            if prev != Some(key) {
                self.blocks.push(at as u32);
                self.class[(key >> 57) as usize + 1] = self.blocks.len() as u32;
                prev = Some(key);
            }
        }
        self.blocks.push(self.cells.len() as u32);
        // Classes without blocks start where the previous one ended.
        for c in 1..9 {
            self.class[c] = self.class[c].max(self.class[c - 1]);
        }
    }

    /// Approximate heap bytes held.
    pub fn heap_bytes(&self) -> usize {
        self.cells.capacity() * 4 + self.blocks.capacity() * 4 + self.keys.capacity() * 16
    }
}

/// A spatial hash grid over one set of points.
#[derive(Debug, Default, Clone)]
pub(crate) struct Grid {
    origin: IVec3,
    mask: [u32; 3],
    shift: [u32; 2],
    /// Cells of bucket b are `bucket_cells[b]..bucket_cells[b + 1]`.
    bucket_cells: Vec<u32>,
    /// Integer coordinates of each cell, cells in sorted order.
    pub cell_coord: Vec<IVec3>,
    /// Points of cell c are `cell_start[c]..cell_start[c + 1]` in sorted order.
    pub cell_start: Vec<u32>,
    buckets: Vec<u32>,
    hist: Vec<u32>,
    /// Whether far cells share buckets (the extent exceeds the table).
    wraps: bool,
    /// The occupied cells' extent, `hi − origin`.
    extent: IVec3,
}

impl Grid {
    #[inline(always)]
    fn bucket(&self, c: IVec3) -> u32 {
        let x = (c.x.wrapping_sub(self.origin.x) as u32) & self.mask[0];
        let y = (c.y.wrapping_sub(self.origin.y) as u32) & self.mask[1];
        let z = (c.z.wrapping_sub(self.origin.z) as u32) & self.mask[2];
        x | (y << self.shift[0]) | (z << self.shift[1])
    }

    /// Number of cells.
    pub fn cells(&self) -> usize {
        self.cell_coord.len()
    }

    /// The index of the cell with coordinates `c`, if occupied.
    #[inline]
    pub fn find(&self, c: IVec3) -> Option<u32> {
        if self.bucket_cells.is_empty() {
            return None;
        }
        let b = self.bucket(c) as usize;
        let (s, e) = (self.bucket_cells[b], self.bucket_cells[b + 1]);
        (s..e).find(|&k| self.cell_coord[k as usize] == c)
    }

    /// As [`Grid::find`], trying first the cell after `prev` (the next cell along x when the
    /// table is dense).
    #[inline]
    pub fn find_after(&self, prev: Option<u32>, c: IVec3) -> Option<u32> {
        if let Some(p) = prev
            && self.cell_coord.get(p as usize + 1) == Some(&c)
        {
            return Some(p + 1);
        }
        self.find(c)
    }

    /// Whether far cells share buckets (the occupied extent exceeds the table).
    pub fn wraps(&self) -> bool {
        self.wraps
    }

    /// The cells (x − 1 ..= x + 1, y, z) around `c` that are occupied, as a range of cell
    /// indices, when the hash does not wrap: each bucket then holds at most one cell, and the
    /// buckets of x-neighbours are adjacent, so these cells are consecutive (and their points
    /// too). The range is empty where none is occupied; `None` when the hash wraps, where
    /// [`Grid::find`] must tell the cells apart.
    #[inline(always)]
    pub fn row_around(&self, c: IVec3) -> Option<[u32; 2]> {
        if self.wraps {
            return None;
        }
        if self.bucket_cells.is_empty() {
            return Some([0, 0]);
        }
        let r = c.as_i64vec3() - self.origin.as_i64vec3();
        let e = self.extent.as_i64vec3();
        let (x0, x1) = ((r.x - 1).max(0), (r.x + 1).min(e.x));
        if r.y < 0 || r.z < 0 || r.y > e.y || r.z > e.z || x0 > x1 {
            return Some([0, 0]);
        }
        // Within the extent, the bucket of a cell is its offset from the origin.
        let at = |x: i64| (x | r.y << self.shift[0] | r.z << self.shift[1]) as usize;
        Some([self.bucket_cells[at(x0)], self.bucket_cells[at(x1) + 1]])
    }

    /// Range of points of cell `cell` in sorted order.
    #[inline(always)]
    pub fn range(&self, cell: u32) -> (u32, u32) {
        (
            self.cell_start[cell as usize],
            self.cell_start[cell as usize + 1],
        )
    }

    /// Rebuilds the grid for points in cells `coords` (indexed by current position in the
    /// arrays). `visit` lists current indices in the order the stable scatter visits them
    /// (id order); `None` visits 0..n. On return `perm[k]` is the current index of the point that
    /// goes to sorted slot `k`.
    pub fn build(&mut self, coords: &[IVec3], visit: Option<&[u32]>, perm: &mut Vec<u32>) {
        let n = coords.len();
        perm.clear();
        crate::particles::resize_tight(perm, n, 0);
        self.cell_coord.clear();
        self.cell_start.clear();
        if n == 0 {
            self.bucket_cells.clear();
            self.wraps = false;
            self.cell_start.push(0);
            return;
        }
        let (lo, hi) = coords
            .par_iter()
            .with_min_len(4096)
            .fold(
                || (IVec3::MAX, IVec3::MIN),
                |(a, b), &c| (a.min(c), b.max(c)),
            )
            .reduce(
                || (IVec3::MAX, IVec3::MIN),
                |(a, b), (c, d)| (a.min(c), b.max(d)),
            );
        self.origin = lo;
        let cap = (n.next_power_of_two() * 2).max(64) as u64;
        let mut dims = [0u64; 3];
        for a in 0..3 {
            let e = (hi[a] as i64 - lo[a] as i64 + 1).max(1) as u64;
            dims[a] = e.min(1 << 30).next_power_of_two();
        }
        while dims[0] * dims[1] * dims[2] > cap {
            let a = (0..3).max_by_key(|&a| (dims[a], a)).unwrap_or(0);
            dims[a] /= 2;
        }
        let lg = |d: u64| d.trailing_zeros();
        self.mask = [
            (dims[0] - 1) as u32,
            (dims[1] - 1) as u32,
            (dims[2] - 1) as u32,
        ];
        self.shift = [lg(dims[0]), lg(dims[0]) + lg(dims[1])];
        let t = (dims[0] * dims[1] * dims[2]) as usize;

        let mut buckets = std::mem::take(&mut self.buckets);
        buckets.clear();
        crate::particles::resize_tight(&mut buckets, n, 0);
        {
            let this = &*self;
            buckets
                .par_iter_mut()
                .with_min_len(4096)
                .zip(coords.par_iter())
                .for_each(|(b, &c)| *b = this.bucket(c));
        }
        // Counting sort over a fixed number of chunks (a function of n only; any count would
        // give the same, stable, result).
        let chunks = (n / 65_536).clamp(1, 2);
        let chunk_len = n.div_ceil(chunks);
        let mut hist = std::mem::take(&mut self.hist);
        hist.clear();
        hist.resize(chunks * t, 0);
        let visit_at = |k: usize| -> usize {
            match visit {
                Some(v) => v[k] as usize,
                None => k,
            }
        };
        hist.par_chunks_mut(t).enumerate().for_each(|(c, row)| {
            for k in c * chunk_len..((c + 1) * chunk_len).min(n) {
                row[buckets[visit_at(k)] as usize] += 1;
            }
        });
        // Buckets holding several cells (hash wrap-around, only when the extent exceeds the
        // table) are sorted by cell after the scatter; otherwise each occupied bucket is one
        // cell, and the prefix sums give the cells' starts and the buckets' cells at once.
        let wraps = (0..3).any(|a| (hi[a] as i64 - lo[a] as i64 + 1) as u64 > dims[a]);
        self.wraps = wraps;
        if !wraps {
            // Without wrap-around the extent fits the table, at most 2³⁰ a side.
            self.extent = hi - lo;
        }
        self.prefix_sums(&mut hist, t, chunks, wraps);
        let out = SharedMut(perm.as_mut_ptr());
        hist.par_chunks_mut(t).enumerate().for_each(|(c, row)| {
            for k in c * chunk_len..((c + 1) * chunk_len).min(n) {
                let i = visit_at(k);
                let b = buckets[i] as usize;
                let dst = row[b] as usize;
                row[b] += 1;
                // SAFETY: the prefix sums give every (chunk, bucket) pair a disjoint slot range
                // inside 0..n, so each `dst` is written exactly once.
                unsafe { *out.at(dst) = i as u32 };
            }
        });
        if wraps {
            self.wrapped_cells(coords, perm, &buckets, t);
        }
        let sorted = &*perm;
        self.cell_coord.par_extend(
            self.cell_start
                .par_iter()
                .map(|&k| coords[sorted[k as usize] as usize]),
        );
        self.cell_start.push(n as u32);
        self.buckets = buckets;
        self.hist = hist;
    }

    /// The counting sort's prefix sums over `hist` (`chunks` rows of `t` buckets), in place.
    /// Without hash wrap-around each occupied bucket is one cell, so the same pass lists the
    /// cells' starts and each bucket's cells; with it, [`Grid::wrapped_cells`] does after the
    /// scatter.
    fn prefix_sums(&mut self, hist: &mut [u32], t: usize, chunks: usize, wraps: bool) {
        let mut running = 0u32;
        if !wraps {
            self.bucket_cells.clear();
            self.bucket_cells.reserve_exact(t + 1);
        }
        for b in 0..t {
            if !wraps {
                self.bucket_cells.push(self.cell_start.len() as u32);
            }
            let start = running;
            for c in 0..chunks {
                let v = hist[c * t + b];
                hist[c * t + b] = running;
                running += v;
            }
            if !wraps && running > start {
                self.cell_start.push(start);
            }
        }
        if !wraps {
            self.bucket_cells.push(self.cell_start.len() as u32);
        }
    }

    /// With hash wrap-around: groups each cell within its bucket in `perm` (keeping id order),
    /// then lists the cells' starts and each bucket's cells.
    fn wrapped_cells(&mut self, coords: &[IVec3], perm: &mut [u32], buckets: &[u32], t: usize) {
        let n = perm.len();
        let mut s = 0;
        while s < n {
            let b = buckets[perm[s] as usize];
            let mut e = s + 1;
            let mut mixed = false;
            let c0 = coords[perm[s] as usize];
            while e < n && buckets[perm[e] as usize] == b {
                mixed |= coords[perm[e] as usize] != c0;
                e += 1;
            }
            if mixed {
                perm[s..e].sort_by_key(|&i| {
                    let c = coords[i as usize];
                    (c.z, c.y, c.x)
                });
            }
            s = e;
        }
        let sorted = &*perm;
        self.cell_start.par_extend(
            (0..n as u32)
                .into_par_iter()
                .with_min_len(8192)
                .filter(|&k| {
                    k == 0
                        || coords[sorted[k as usize] as usize]
                            != coords[sorted[k as usize - 1] as usize]
                }),
        );
        self.bucket_cells.clear();
        self.bucket_cells.resize(t + 1, 0);
        for &k in &self.cell_start {
            self.bucket_cells[buckets[sorted[k as usize] as usize] as usize + 1] += 1;
        }
        for b in 0..t {
            self.bucket_cells[b + 1] += self.bucket_cells[b];
        }
    }

    /// Puts the points of each cell in increasing order of `key` (distinct per point, indexed
    /// by current position): `perm` as [`Grid::build`] returned it, `perm` as a build visiting
    /// the points in `key` order would have returned it. A build in current order reads and
    /// writes its arrays nearly in sequence where one in key order jumps about them; the
    /// cells, a few points each and mostly in order already, are cheap to sort.
    pub fn sort_cells_by(&self, perm: &mut [u32], key: &[u32]) {
        let out = SharedMut(perm.as_mut_ptr());
        let cells = self.cells() as u32;
        (0..cells).into_par_iter().with_min_len(1024).for_each(|c| {
            let (s, e) = self.range(c);
            // SAFETY: the cells' ranges are disjoint and within `perm`.
            let cell =
                unsafe { std::slice::from_raw_parts_mut(out.at(s as usize), (e - s) as usize) };
            if !cell.is_sorted_by_key(|&i| key[i as usize]) {
                cell.sort_unstable_by_key(|&i| key[i as usize]);
            }
        });
    }

    /// Frees the buffers only a build uses (each point's bucket, the chunks' histograms): for a
    /// grid built once. A later build allocates them again.
    pub fn release_scratch(&mut self) {
        self.buckets = Vec::new();
        self.hist = Vec::new();
    }

    /// Approximate heap bytes held.
    pub fn heap_bytes(&self) -> usize {
        self.bucket_cells.capacity() * 4
            + self.cell_coord.capacity() * 12
            + self.cell_start.capacity() * 4
            + self.buckets.capacity() * 4
            + self.hist.capacity() * 4
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sort_groups_cells_and_keeps_id_order() {
        let pts: Vec<Vec3A> = (0..500)
            .map(|i| {
                let f = i as f32;
                Vec3A::new((f * 0.37).sin() * 5.0, (f * 0.11).cos() * 3.0, f * 0.01)
            })
            .collect();
        let coords: Vec<IVec3> = pts.iter().map(|&p| cell_of(p, 1.0)).collect();
        let mut g = Grid::default();
        let mut perm = Vec::new();
        g.build(&coords, None, &mut perm);
        let mut seen = vec![false; pts.len()];
        for c in 0..g.cells() as u32 {
            let (s, e) = g.range(c);
            for k in s..e {
                let i = perm[k as usize] as usize;
                assert_eq!(coords[i], g.cell_coord[c as usize]);
                assert!(!seen[i]);
                seen[i] = true;
                if k > s {
                    assert!(perm[k as usize - 1] < perm[k as usize]);
                }
            }
            assert_eq!(g.find(g.cell_coord[c as usize]), Some(c));
        }
        assert!(seen.iter().all(|&s| s));
        assert_eq!(g.find(IVec3::new(1000, 0, 0)), None);
        // Every coordinate of the extent: found exactly where a point lies (the empty buckets'
        // cell ranges are empty).
        let lo = coords.iter().fold(IVec3::MAX, |a, &c| a.min(c));
        let hi = coords.iter().fold(IVec3::MIN, |a, &c| a.max(c));
        for z in lo.z..=hi.z {
            for y in lo.y..=hi.y {
                for x in lo.x..=hi.x {
                    let c = IVec3::new(x, y, z);
                    let found = g.find(c).map(|k| g.cell_coord[k as usize]);
                    assert_eq!(found, coords.contains(&c).then_some(c));
                }
            }
        }
        // The rows around every coordinate of the extent and one cell beyond: the occupied
        // cells among x − 1 ..= x + 1, consecutive.
        assert!(!g.wraps());
        for z in lo.z - 1..=hi.z + 1 {
            for y in lo.y - 1..=hi.y + 1 {
                for x in lo.x - 1..=hi.x + 1 {
                    let c = IVec3::new(x, y, z);
                    let want: Vec<u32> = (-1..=1)
                        .filter_map(|dx| g.find(c + IVec3::new(dx, 0, 0)))
                        .collect();
                    let [k0, k1] = g.row_around(c).unwrap();
                    assert_eq!((k0..k1).collect::<Vec<u32>>(), want, "row around {c}");
                }
            }
        }
    }

    #[test]
    fn colours_order_cells_by_class_then_block_then_index() {
        // A dense cloud (the counting sort over block ranks) and the same with far outliers
        // (the comparison sort).
        let dense: Vec<IVec3> = (0..4000)
            .map(|i: i32| {
                let f = i as f32;
                cell_of(
                    Vec3A::new((f * 0.37).sin(), (f * 0.11).cos(), (f * 0.07).sin()) * 6.0,
                    1.0,
                )
            })
            .collect();
        let mut sparse = dense.clone();
        sparse.extend((0..50).map(|i| IVec3::new(i * 9973 - 200_000, -i * 7919, i * 31)));
        // And an extent past the packed keys' 2¹⁹ blocks (ranked by full coordinates).
        let mut huge = sparse.clone();
        huge.push(IVec3::new(3_000_000, 0, 0));
        for coords in [dense, sparse, huge] {
            let mut g = Grid::default();
            let mut perm = Vec::new();
            g.build(&coords, None, &mut perm);
            let mut col = Colouring::default();
            col.build(&g);
            let key = |k: u32| {
                let c = g.cell_coord[k as usize];
                let b: IVec3 = c >> 1i32;
                (colour_of(c), b.z, b.y, b.x)
            };
            let mut want: Vec<u32> = (0..g.cells() as u32).collect();
            want.sort_by_key(|&k| (key(k), k));
            assert_eq!(col.cells, want);
            let mut blocks = vec![];
            for (at, &k) in want.iter().enumerate() {
                if at == 0 || key(k) != key(want[at - 1]) {
                    blocks.push(at as u32);
                }
            }
            blocks.push(want.len() as u32);
            assert_eq!(col.blocks, blocks);
            for c in 0..8 {
                let (b0, b1) = (col.class[c] as usize, col.class[c + 1] as usize);
                for b in b0..b1 {
                    assert_eq!(key(col.cells[col.blocks[b] as usize]).0, c);
                }
            }
            assert_eq!(col.class[8] as usize, col.blocks.len() - 1);
        }
    }

    #[test]
    fn a_build_sorted_by_key_after_equals_the_build_visiting_in_key_order() {
        // Dense cells of several points, and far cells that share buckets (the hash wraps).
        let coords: Vec<IVec3> = (0..3000)
            .map(|i: i32| {
                let f = i as f32;
                if i % 5 == 0 {
                    IVec3::new(i * 37 % 4096, i * 11 % 977, i % 3)
                } else {
                    cell_of(
                        Vec3A::new((f * 0.37).sin(), (f * 0.11).cos(), f * 1e-3),
                        4.0,
                    )
                }
            })
            .collect();
        // A scrambled key per point (ids of points in cell order), and the order it visits.
        let key: Vec<u32> = (0..3000u32).map(|k| k * 1663 % 3000).collect();
        let mut visit = vec![0u32; key.len()];
        for (i, &k) in key.iter().enumerate() {
            visit[k as usize] = i as u32;
        }
        let (mut a, mut b) = (Grid::default(), Grid::default());
        let (mut pa, mut pb) = (Vec::new(), Vec::new());
        a.build(&coords, Some(&visit), &mut pa);
        b.build(&coords, None, &mut pb);
        assert!(a.wraps() && a.row_around(IVec3::ZERO).is_none());
        assert_ne!(pa, pb, "the visit order matters before the sort");
        b.sort_cells_by(&mut pb, &key);
        assert_eq!(pa, pb);
        assert_eq!(a.cell_start, b.cell_start);
        assert_eq!(a.cell_coord, b.cell_coord);
    }
}
