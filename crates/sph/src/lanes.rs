//! Eight-lane neighbour loops over a structure of arrays, in two implementations that give the
//! same bits: [`Avx`] (one 256-bit register, chosen at run time when the CPU has AVX2) and
//! [`Pair`] (two glam `Vec4`, SSE2 on x86-64, portable elsewhere).
//!
//! A neighbour range `[s, e)` of a cell is walked in chunks of eight consecutive points from
//! its start; a chunk's lanes outside the range (its tail) or excluded (the particle itself)
//! are masked: never read, never written, zero in loads. Both implementations do the
//! same IEEE operations lane by lane (no fused multiply-add) and reduce lanes in the same fixed
//! order ([`Wide::sum`]), so a kernel written once over [`Wide`] gives identical results with
//! either, and the wide path is a pure speed-up.
//!
//! Written up in `docs/solver.md` §12.3.

use std::ops::{Add, AddAssign, BitAnd, Div, Mul, Sub};

use glam::{BVec4A, Vec3A, Vec4};
use rayon::prelude::*;

/// Points of one set as three coordinate arrays (x, y, z).
#[derive(Debug, Default, Clone)]
pub(crate) struct Soa {
    pub x: Vec<f32>,
    pub y: Vec<f32>,
    pub z: Vec<f32>,
}

impl Soa {
    /// Copies `v` into the three arrays.
    pub fn fill_from(&mut self, v: &[Vec3A]) {
        for a in [&mut self.x, &mut self.y, &mut self.z] {
            crate::particles::resize_tight(a, v.len(), 0.0);
        }
        self.x
            .par_iter_mut()
            .zip(self.y.par_iter_mut())
            .zip(self.z.par_iter_mut())
            .zip(v.par_iter())
            .with_min_len(8192)
            .for_each(|(((x, y), z), p)| {
                (*x, *y, *z) = (p.x, p.y, p.z);
            });
    }

    /// Writes the points back into `v` (of the same length).
    pub fn write_to(&self, v: &mut [Vec3A]) {
        v.par_iter_mut()
            .zip(self.x.par_iter())
            .zip(self.y.par_iter())
            .zip(self.z.par_iter())
            .with_min_len(8192)
            .for_each(|(((p, &x), &y), &z)| *p = Vec3A::new(x, y, z));
    }

    /// Raw pointers for shared access in the colour sweeps.
    pub fn ptr(&mut self) -> SoaPtr {
        SoaPtr {
            x: self.x.as_mut_ptr(),
            y: self.y.as_mut_ptr(),
            z: self.z.as_mut_ptr(),
        }
    }

    /// Raw pointers for reading only (never written through).
    pub fn ptr_const(&self) -> SoaPtr {
        SoaPtr {
            x: self.x.as_ptr() as *mut f32,
            y: self.y.as_ptr() as *mut f32,
            z: self.z.as_ptr() as *mut f32,
        }
    }

    /// Heap bytes held.
    pub fn heap_bytes(&self) -> usize {
        (self.x.capacity() + self.y.capacity() + self.z.capacity()) * 4
    }
}

/// Raw pointers into a [`Soa`] that may be shared across threads; users guarantee that no
/// element is written by one thread while another reads or writes it.
#[derive(Clone, Copy)]
pub(crate) struct SoaPtr {
    x: *mut f32,
    y: *mut f32,
    z: *mut f32,
}
// SAFETY: the pointers are only dereferenced at indices no other thread touches at the same time
// (documented at each use).
unsafe impl Send for SoaPtr {}
unsafe impl Sync for SoaPtr {}

impl SoaPtr {
    /// The point at `j`.
    ///
    /// # Safety
    /// `j` must be in bounds and not written by another thread during the call.
    #[inline(always)]
    pub unsafe fn get(self, j: usize) -> Vec3A {
        // SAFETY: forwarded to the caller.
        unsafe { Vec3A::new(*self.x.add(j), *self.y.add(j), *self.z.add(j)) }
    }

    /// Sets the point at `j`.
    ///
    /// # Safety
    /// `j` must be in bounds and touched by no other thread during the call.
    #[inline(always)]
    pub unsafe fn set(self, j: usize, v: Vec3A) {
        // SAFETY: forwarded to the caller.
        unsafe {
            *self.x.add(j) = v.x;
            *self.y.add(j) = v.y;
            *self.z.add(j) = v.z;
        }
    }

    /// The eight points at `j..j + 8` (lanes of `m`, zero elsewhere).
    ///
    /// # Safety
    /// The lanes of `m` must be in bounds and not written by another thread during the call.
    #[inline(always)]
    pub unsafe fn load<W: Wide>(self, j: usize, m: W::Mask) -> P8<W> {
        // SAFETY: forwarded to the caller.
        unsafe {
            P8 {
                x: W::load(self.x.add(j), m),
                y: W::load(self.y.add(j), m),
                z: W::load(self.z.add(j), m),
            }
        }
    }

    /// [`SoaPtr::load`] for a chunk whose lanes in range are `bits`: all eight (the common
    /// case in the bulk) read with plain loads, which a masked load only slows down.
    ///
    /// # Safety
    /// [`SoaPtr::load`]'s, `m` being the mask of `bits`.
    #[inline(always)]
    pub unsafe fn load_in<W: Wide>(self, j: usize, m: W::Mask, bits: u32) -> P8<W> {
        // SAFETY: forwarded to the caller; with every lane in range all eight are readable.
        unsafe {
            if bits == FULL {
                P8 {
                    x: W::load_all(self.x.add(j)),
                    y: W::load_all(self.y.add(j)),
                    z: W::load_all(self.z.add(j)),
                }
            } else {
                self.load(j, m)
            }
        }
    }

    /// Stores `v` into the points of `j..j + 8` whose lanes are set in `bits`: all eight with
    /// plain vector stores, a partial chunk lane by lane. A masked store (`vmaskmovps`) is a
    /// microcoded sequence of about a dozen cycles on the AMD EPYC, slower than either; the
    /// bytes written are the same.
    ///
    /// # Safety
    /// The lanes of `bits` must be in bounds and touched by no other thread during the call.
    #[inline(always)]
    pub unsafe fn store_in<W: Wide>(self, j: usize, bits: u32, v: P8<W>) {
        // SAFETY: forwarded to the caller; with every lane in range all eight are writable.
        unsafe {
            if bits == FULL {
                W::store_all(self.x.add(j), v.x);
                W::store_all(self.y.add(j), v.y);
                W::store_all(self.z.add(j), v.z);
            } else {
                let (x, y, z) = (v.x.to_array(), v.y.to_array(), v.z.to_array());
                let mut b = bits;
                while b != 0 {
                    let k = b.trailing_zeros() as usize;
                    *self.x.add(j + k) = x[k];
                    *self.y.add(j + k) = y[k];
                    *self.z.add(j + k) = z[k];
                    b &= b - 1;
                }
            }
        }
    }
}

/// Eight f32 lanes. Every operation is the IEEE single-precision one, lane by lane, so the
/// implementations agree bit for bit.
pub(crate) trait Wide:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + AddAssign
{
    /// A lane mask.
    type Mask: Copy + BitAnd<Output = Self::Mask>;
    /// `v` in every lane.
    fn splat(v: f32) -> Self;
    /// Lane-wise correctly rounded square root.
    fn sqrt(self) -> Self;
    /// Lane-wise maximum (x86 `maxps` semantics: `o` where equal or unordered).
    fn max(self, o: Self) -> Self;
    /// Lanes where `self < o`.
    fn lt(self, o: Self) -> Self::Mask;
    /// Lanes where `self > o`.
    fn gt(self, o: Self) -> Self::Mask;
    /// `a` in the lanes of `m`, `b` elsewhere.
    fn select(m: Self::Mask, a: Self, b: Self) -> Self;
    /// `a` in the lanes of `m`, +0 elsewhere: `select(m, a, 0)` in one bitwise and.
    fn keep(m: Self::Mask, a: Self) -> Self;
    /// The mask of lanes k with bit k of `bits` set.
    fn mask(bits: u32) -> Self::Mask;
    /// The mask stored as eight lanes (each all bits set or clear).
    fn load_mask(lanes: &[u32; 8]) -> Self::Mask;
    /// Bit k set where lane k of `m` is.
    fn bits(m: Self::Mask) -> u32;
    /// Whether any lane of `m` is set.
    #[inline(always)]
    fn any(m: Self::Mask) -> bool {
        Self::bits(m) != 0
    }
    /// Lanes `p[0..8]` of `m`, zero elsewhere.
    ///
    /// # Safety
    /// The lanes of `m` must be readable; the others are not touched.
    unsafe fn load(p: *const f32, m: Self::Mask) -> Self;
    /// All eight lanes `p[0..8]`.
    ///
    /// # Safety
    /// All eight must be readable.
    unsafe fn load_all(p: *const f32) -> Self {
        // SAFETY: forwarded to the caller.
        unsafe { Self::load(p, Self::mask(FULL)) }
    }
    /// Writes all eight lanes to `p[0..8]` (a partial chunk is written lane by lane:
    /// [`SoaPtr::store_in`]).
    ///
    /// # Safety
    /// All eight must be writable.
    unsafe fn store_all(p: *mut f32, v: Self);
    /// Lane k is lane `ids[k] % 8` of `table`: eight entries of a table of eight picked by
    /// eight small indices (several fluids' coefficients by the lanes' fluids).
    ///
    /// # Safety
    /// `ids[0..8]` must be readable.
    unsafe fn pick(table: Self, ids: *const u16) -> Self;
    /// The lanes as an array.
    fn to_array(self) -> [f32; 8];
    /// Lanes from an array.
    fn from_array(a: [f32; 8]) -> Self;
    /// Sum of the lanes in a fixed order: with a_k = l_k + l_(k+4), (a0 + a2) + (a1 + a3).
    fn sum(self) -> f32;
    /// [`Wide::sum`] in every lane (all lanes hold the same value: float addition commutes).
    fn sum_splat(self) -> Self;
    /// Lane 0.
    #[inline(always)]
    fn first(self) -> f32 {
        self.to_array()[0]
    }
}

/// Eight lanes as two glam `Vec4` (the portable implementation).
#[derive(Clone, Copy)]
pub(crate) struct Pair(Vec4, Vec4);

/// Mask of a [`Pair`].
#[derive(Clone, Copy)]
pub(crate) struct PairMask(BVec4A, BVec4A);

impl BitAnd for PairMask {
    type Output = PairMask;
    #[inline(always)]
    fn bitand(self, o: PairMask) -> PairMask {
        PairMask(self.0 & o.0, self.1 & o.1)
    }
}

macro_rules! pair_op {
    ($tr:ident, $f:ident, $op:tt) => {
        impl $tr for Pair {
            type Output = Pair;
            #[inline(always)]
            fn $f(self, o: Pair) -> Pair {
                Pair(self.0 $op o.0, self.1 $op o.1)
            }
        }
    };
}
pair_op!(Add, add, +);
pair_op!(Sub, sub, -);
pair_op!(Mul, mul, *);
pair_op!(Div, div, /);

impl AddAssign for Pair {
    #[inline(always)]
    fn add_assign(&mut self, o: Pair) {
        *self = *self + o;
    }
}

impl Wide for Pair {
    type Mask = PairMask;
    #[inline(always)]
    fn splat(v: f32) -> Pair {
        Pair(Vec4::splat(v), Vec4::splat(v))
    }
    #[inline(always)]
    fn sqrt(self) -> Pair {
        Pair(
            Vec4::from_array(self.0.to_array().map(f32::sqrt)),
            Vec4::from_array(self.1.to_array().map(f32::sqrt)),
        )
    }
    #[inline(always)]
    fn max(self, o: Pair) -> Pair {
        Pair(self.0.max(o.0), self.1.max(o.1))
    }
    #[inline(always)]
    fn lt(self, o: Pair) -> PairMask {
        PairMask(self.0.cmplt(o.0), self.1.cmplt(o.1))
    }
    #[inline(always)]
    fn gt(self, o: Pair) -> PairMask {
        PairMask(self.0.cmpgt(o.0), self.1.cmpgt(o.1))
    }
    #[inline(always)]
    fn select(m: PairMask, a: Pair, b: Pair) -> Pair {
        Pair(Vec4::select(m.0, a.0, b.0), Vec4::select(m.1, a.1, b.1))
    }
    #[inline(always)]
    fn keep(m: PairMask, a: Pair) -> Pair {
        Self::select(m, a, Self::splat(0.0))
    }
    #[inline(always)]
    fn mask(bits: u32) -> PairMask {
        let b = |k: u32| bits >> k & 1 != 0;
        PairMask(
            BVec4A::new(b(0), b(1), b(2), b(3)),
            BVec4A::new(b(4), b(5), b(6), b(7)),
        )
    }
    #[inline(always)]
    fn load_mask(l: &[u32; 8]) -> PairMask {
        PairMask(
            BVec4A::new(l[0] != 0, l[1] != 0, l[2] != 0, l[3] != 0),
            BVec4A::new(l[4] != 0, l[5] != 0, l[6] != 0, l[7] != 0),
        )
    }
    #[inline(always)]
    fn bits(m: PairMask) -> u32 {
        m.0.bitmask() | m.1.bitmask() << 4
    }
    #[inline(always)]
    unsafe fn load(p: *const f32, m: PairMask) -> Pair {
        let bits = Self::bits(m);
        let mut a = [0f32; 8];
        // SAFETY: only the lanes of `m` are read (the caller's contract).
        unsafe {
            if bits == 0xff {
                a = (p as *const [f32; 8]).read_unaligned();
            } else {
                for (k, x) in a.iter_mut().enumerate() {
                    if bits >> k & 1 != 0 {
                        *x = *p.add(k);
                    }
                }
            }
        }
        Self::from_array(a)
    }
    #[inline(always)]
    unsafe fn store_all(p: *mut f32, v: Pair) {
        // SAFETY: all eight lanes are writable (the caller's contract).
        unsafe { (p as *mut [f32; 8]).write_unaligned(v.to_array()) }
    }
    #[inline(always)]
    unsafe fn pick(table: Pair, ids: *const u16) -> Pair {
        // SAFETY: the caller's contract.
        let ids = unsafe { (ids as *const [u16; 8]).read_unaligned() };
        let t = table.to_array();
        Pair::from_array(ids.map(|k| t[k as usize % 8]))
    }
    #[inline(always)]
    fn to_array(self) -> [f32; 8] {
        let (a, b) = (self.0.to_array(), self.1.to_array());
        [a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]]
    }
    #[inline(always)]
    fn from_array(a: [f32; 8]) -> Pair {
        Pair(
            Vec4::new(a[0], a[1], a[2], a[3]),
            Vec4::new(a[4], a[5], a[6], a[7]),
        )
    }
    #[inline(always)]
    fn sum(self) -> f32 {
        let a = (self.0 + self.1).to_array();
        (a[0] + a[2]) + (a[1] + a[3])
    }
    #[inline(always)]
    fn sum_splat(self) -> Pair {
        Self::splat(self.sum())
    }
}

#[cfg(target_arch = "x86_64")]
pub(crate) use avx::Avx;

#[cfg(target_arch = "x86_64")]
mod avx {
    //! The AVX2 lanes. Their methods execute AVX2 instructions: they may only run inside
    //! functions compiled with `#[target_feature(enable = "avx2")]`, called after
    //! `is_x86_feature_detected!("avx2")` (the kernels' dispatch does both). They are
    //! `#[inline(always)]` so that they, and the intrinsics they call, inline into such a
    //! function.
    use std::arch::x86_64::*;
    use std::ops::{Add, AddAssign, BitAnd, Div, Mul, Sub};

    use super::Wide;

    /// Eight lanes in one AVX register.
    #[derive(Clone, Copy)]
    pub(crate) struct Avx(__m256);

    /// Mask of an [`Avx`] (all bits set in the lanes that are).
    #[derive(Clone, Copy)]
    pub(crate) struct AvxMask(__m256);

    impl BitAnd for AvxMask {
        type Output = AvxMask;
        #[inline(always)]
        fn bitand(self, o: AvxMask) -> AvxMask {
            // SAFETY: AVX is enabled where this runs (module docs).
            AvxMask(unsafe { _mm256_and_ps(self.0, o.0) })
        }
    }

    macro_rules! avx_op {
        ($tr:ident, $f:ident, $intr:ident) => {
            impl $tr for Avx {
                type Output = Avx;
                #[inline(always)]
                fn $f(self, o: Avx) -> Avx {
                    // SAFETY: AVX is enabled where this runs (module docs).
                    Avx(unsafe { $intr(self.0, o.0) })
                }
            }
        };
    }
    avx_op!(Add, add, _mm256_add_ps);
    avx_op!(Sub, sub, _mm256_sub_ps);
    avx_op!(Mul, mul, _mm256_mul_ps);
    avx_op!(Div, div, _mm256_div_ps);

    impl AddAssign for Avx {
        #[inline(always)]
        fn add_assign(&mut self, o: Avx) {
            *self = *self + o;
        }
    }

    // SAFETY (every block below): AVX2 is enabled where these run (module docs); masked loads
    // touch only the lanes of their mask, full loads and stores all eight, as the caller
    // vouches for.
    impl Wide for Avx {
        type Mask = AvxMask;
        #[inline(always)]
        fn splat(v: f32) -> Avx {
            Avx(unsafe { _mm256_set1_ps(v) })
        }
        #[inline(always)]
        fn sqrt(self) -> Avx {
            Avx(unsafe { _mm256_sqrt_ps(self.0) })
        }
        #[inline(always)]
        fn max(self, o: Avx) -> Avx {
            Avx(unsafe { _mm256_max_ps(self.0, o.0) })
        }
        #[inline(always)]
        fn lt(self, o: Avx) -> AvxMask {
            AvxMask(unsafe { _mm256_cmp_ps::<_CMP_LT_OQ>(self.0, o.0) })
        }
        #[inline(always)]
        fn gt(self, o: Avx) -> AvxMask {
            AvxMask(unsafe { _mm256_cmp_ps::<_CMP_GT_OQ>(self.0, o.0) })
        }
        #[inline(always)]
        fn select(m: AvxMask, a: Avx, b: Avx) -> Avx {
            Avx(unsafe { _mm256_blendv_ps(b.0, a.0, m.0) })
        }
        #[inline(always)]
        fn keep(m: AvxMask, a: Avx) -> Avx {
            Avx(unsafe { _mm256_and_ps(m.0, a.0) })
        }
        #[inline(always)]
        fn mask(bits: u32) -> AvxMask {
            unsafe {
                let lanes = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
                let b = _mm256_and_si256(_mm256_set1_epi32(bits as i32), lanes);
                AvxMask(_mm256_castsi256_ps(_mm256_cmpeq_epi32(b, lanes)))
            }
        }
        #[inline(always)]
        fn load_mask(l: &[u32; 8]) -> AvxMask {
            AvxMask(unsafe { _mm256_loadu_ps(l.as_ptr() as *const f32) })
        }
        #[inline(always)]
        fn bits(m: AvxMask) -> u32 {
            unsafe { _mm256_movemask_ps(m.0) as u32 }
        }
        #[inline(always)]
        unsafe fn load(p: *const f32, m: AvxMask) -> Avx {
            Avx(unsafe { _mm256_maskload_ps(p, _mm256_castps_si256(m.0)) })
        }
        #[inline(always)]
        unsafe fn load_all(p: *const f32) -> Avx {
            Avx(unsafe { _mm256_loadu_ps(p) })
        }
        #[inline(always)]
        unsafe fn store_all(p: *mut f32, v: Avx) {
            unsafe { _mm256_storeu_ps(p, v.0) }
        }
        #[inline(always)]
        unsafe fn pick(table: Avx, ids: *const u16) -> Avx {
            unsafe {
                let k = _mm256_cvtepu16_epi32(_mm_loadu_si128(ids as *const __m128i));
                Avx(_mm256_permutevar8x32_ps(table.0, k))
            }
        }
        #[inline(always)]
        fn to_array(self) -> [f32; 8] {
            let mut a = [0f32; 8];
            unsafe { _mm256_storeu_ps(a.as_mut_ptr(), self.0) };
            a
        }
        #[inline(always)]
        fn from_array(a: [f32; 8]) -> Avx {
            Avx(unsafe { _mm256_loadu_ps(a.as_ptr()) })
        }
        #[inline(always)]
        fn sum(self) -> f32 {
            unsafe {
                let a = _mm_add_ps(
                    _mm256_castps256_ps128(self.0),
                    _mm256_extractf128_ps::<1>(self.0),
                );
                // (a0 + a2, a1 + a3), then their sum.
                let b = _mm_add_ps(a, _mm_movehl_ps(a, a));
                _mm_cvtss_f32(_mm_add_ss(b, _mm_shuffle_ps::<0b01>(b, b)))
            }
        }
        #[inline(always)]
        fn sum_splat(self) -> Avx {
            unsafe {
                // Lane k and k + 4: a_k; then (a0 + a2, a1 + a3) in lanes 0 and 1 (their
                // mirror images in 2 and 3); then their sum everywhere.
                let v = self.0;
                let a = _mm256_add_ps(v, _mm256_permute2f128_ps::<0x01>(v, v));
                let b = _mm256_add_ps(a, _mm256_permute_ps::<0b01_00_11_10>(a));
                Avx(_mm256_add_ps(b, _mm256_permute_ps::<0b10_11_00_01>(b)))
            }
        }
        #[inline(always)]
        fn first(self) -> f32 {
            unsafe { _mm256_cvtss_f32(self.0) }
        }
    }
}

/// Eight points as three lane vectors.
#[derive(Clone, Copy)]
pub(crate) struct P8<W> {
    pub x: W,
    pub y: W,
    pub z: W,
}

impl<W: Wide> P8<W> {
    /// `v` in every lane.
    #[inline(always)]
    pub fn splat(v: Vec3A) -> P8<W> {
        P8 {
            x: W::splat(v.x),
            y: W::splat(v.y),
            z: W::splat(v.z),
        }
    }

    /// Lane-wise dot product.
    #[inline(always)]
    pub fn dot(self, o: P8<W>) -> W {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// Every lane scaled by `s`.
    #[inline(always)]
    pub fn scale(self, s: W) -> P8<W> {
        P8 {
            x: self.x * s,
            y: self.y * s,
            z: self.z * s,
        }
    }

    /// [`Wide::sum_splat`] per coordinate.
    #[inline(always)]
    pub fn sum_splat(self) -> P8<W> {
        P8 {
            x: self.x.sum_splat(),
            y: self.y.sum_splat(),
            z: self.z.sum_splat(),
        }
    }

    /// Lane 0 as a point.
    #[inline(always)]
    pub fn first(self) -> Vec3A {
        Vec3A::new(self.x.first(), self.y.first(), self.z.first())
    }

    /// Sum of the eight lanes ([`Wide::sum`] per coordinate).
    #[inline(always)]
    pub fn sum(self) -> Vec3A {
        Vec3A::new(self.x.sum(), self.y.sum(), self.z.sum())
    }
}

impl<W: Wide> Sub for P8<W> {
    type Output = P8<W>;
    #[inline(always)]
    fn sub(self, o: P8<W>) -> P8<W> {
        P8 {
            x: self.x - o.x,
            y: self.y - o.y,
            z: self.z - o.z,
        }
    }
}

impl<W: Wide> Add for P8<W> {
    type Output = P8<W>;
    #[inline(always)]
    fn add(self, o: P8<W>) -> P8<W> {
        P8 {
            x: self.x + o.x,
            y: self.y + o.y,
            z: self.z + o.z,
        }
    }
}

impl<W: Wide> AddAssign for P8<W> {
    #[inline(always)]
    fn add_assign(&mut self, o: P8<W>) {
        *self = *self + o;
    }
}

/// Lanes with every bit of a chunk's `valid`: the chunk lies wholly in its range.
pub(crate) const FULL: u32 = 0xff;

#[cfg(test)]
mod tests {
    use super::*;

    /// Eight lanes picked by `ids` with the lanes `W`.
    fn picked<W: Wide>(table: [f32; 8], ids: &[u16; 8]) -> [f32; 8] {
        // SAFETY: `ids` holds eight.
        unsafe { W::pick(W::from_array(table), ids.as_ptr()) }.to_array()
    }

    #[test]
    fn pick_takes_each_lane_from_the_table_by_its_index() {
        let table = [0.5, -1.0, 2.25, f32::MAX, 0.0, -0.0, 7.0, 1e-30];
        let mut seed = 12345u32;
        for _ in 0..200 {
            let ids: [u16; 8] = std::array::from_fn(|_| {
                seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
                (seed >> 24) as u16 % 8
            });
            let want = ids.map(|k| table[k as usize].to_bits());
            assert_eq!(picked::<Pair>(table, &ids).map(f32::to_bits), want);
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU has AVX2, which the lanes need.
                let avx = unsafe { picked_avx(table, &ids) };
                assert_eq!(avx.map(f32::to_bits), want);
            }
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn picked_avx(table: [f32; 8], ids: &[u16; 8]) -> [f32; 8] {
        picked::<Avx>(table, ids)
    }
}
