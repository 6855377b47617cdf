//! Four-lane neighbour loops (glam `Vec4`, SSE2 on x86-64) over a structure of arrays.
//!
//! A neighbour range `[s, e)` of a cell is walked in chunks of four consecutive points. Lanes
//! outside the range (the tail) or excluded (the particle itself) are never read or written:
//! they are filled with a point 2h away, so the distance test drops them. Full chunks load and
//! store four lanes at once; all lanes lie in the range, which the caller owns.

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
            a.resize(v.len(), 0.0);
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

/// Four points as three lane vectors.
#[derive(Clone, Copy)]
pub(crate) struct P4 {
    pub x: Vec4,
    pub y: Vec4,
    pub z: Vec4,
}

impl P4 {
    /// `v` in every lane.
    #[inline(always)]
    pub fn splat(v: Vec3A) -> P4 {
        P4 {
            x: Vec4::splat(v.x),
            y: Vec4::splat(v.y),
            z: Vec4::splat(v.z),
        }
    }

    /// Lane-wise difference.
    #[inline(always)]
    pub fn sub(self, o: P4) -> P4 {
        P4 {
            x: self.x - o.x,
            y: self.y - o.y,
            z: self.z - o.z,
        }
    }

    /// Lane-wise dot product.
    #[inline(always)]
    pub fn dot(self, o: P4) -> Vec4 {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// Every lane scaled by `s`.
    #[inline(always)]
    pub fn scale(self, s: Vec4) -> P4 {
        P4 {
            x: self.x * s,
            y: self.y * s,
            z: self.z * s,
        }
    }

    /// Sum of the four lanes (fixed order).
    #[inline(always)]
    pub fn sum(self) -> Vec3A {
        Vec3A::new(
            self.x.element_sum(),
            self.y.element_sum(),
            self.z.element_sum(),
        )
    }
}

impl std::ops::AddAssign for P4 {
    #[inline(always)]
    fn add_assign(&mut self, o: P4) {
        self.x += o.x;
        self.y += o.y;
        self.z += o.z;
    }
}

/// Lanes with every bit of `valid`: the chunk lies wholly in its range.
pub(crate) const FULL: u32 = 0b1111;

/// Lanes `j..j + 4` of `p` where bit k of `valid` is set, `fill` elsewhere; the slow path of
/// [`SoaPtr::load4`] for chunks at a range's end or holding the caller's own point.
///
/// # Safety
/// Lanes `0..n` (n the highest lane of `valid` + 1) must be in bounds and not written by another
/// thread during the call; a lane below n outside `valid` is the caller's own point, read and
/// replaced.
#[inline(always)]
unsafe fn load_part(p: SoaPtr, j: usize, valid: u32, fill: Vec3A) -> P4 {
    let lanes = |a: *const f32, f: f32| {
        // SAFETY: forwarded to the caller.
        unsafe {
            let a = a.add(j);
            match 32 - valid.leading_zeros() {
                4 => Vec4::from_array((a as *const [f32; 4]).read_unaligned()),
                3 => Vec4::new(*a, *a.add(1), *a.add(2), f),
                2 => Vec4::new(*a, *a.add(1), f, f),
                _ => Vec4::new(*a, f, f, f),
            }
        }
    };
    let m = BVec4A::new(
        valid & 1 != 0,
        valid & 2 != 0,
        valid & 4 != 0,
        valid & 8 != 0,
    );
    P4 {
        x: Vec4::select(m, lanes(p.x, fill.x), Vec4::splat(fill.x)),
        y: Vec4::select(m, lanes(p.y, fill.y), Vec4::splat(fill.y)),
        z: Vec4::select(m, lanes(p.z, fill.z), Vec4::splat(fill.z)),
    }
}

/// Adds `d` to lanes `j..j + 4` of `p` up to the highest lane of `valid`; lanes outside `valid`
/// must have `d` = 0.
///
/// # Safety
/// Those lanes must be in bounds and touched by no other thread during the call.
#[inline(always)]
unsafe fn add(p: *mut f32, j: usize, valid: u32, d: Vec4) {
    // SAFETY: forwarded to the caller.
    unsafe {
        let p = p.add(j);
        match 32 - valid.leading_zeros() {
            4 => {
                let q = p as *mut [f32; 4];
                q.write_unaligned((Vec4::from_array(q.read_unaligned()) + d).to_array());
            }
            3 => {
                *p += d.x;
                *p.add(1) += d.y;
                *p.add(2) += d.z;
            }
            2 => {
                *p += d.x;
                *p.add(1) += d.y;
            }
            _ => *p += d.x,
        }
    }
}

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

    /// The four points at `j..j + 4` (lanes of `valid`; `fill` elsewhere).
    ///
    /// # Safety
    /// As [`load_part`].
    #[inline(always)]
    pub unsafe fn load4(self, j: usize, valid: u32, fill: Vec3A) -> P4 {
        // SAFETY: forwarded to the caller.
        unsafe {
            if valid == FULL {
                let l = |a: *const f32| {
                    Vec4::from_array((a.add(j) as *const [f32; 4]).read_unaligned())
                };
                P4 {
                    x: l(self.x),
                    y: l(self.y),
                    z: l(self.z),
                }
            } else {
                load_part(self, j, valid, fill)
            }
        }
    }

    /// Adds `d` to the points at `j..j + 4` (lanes of `valid`).
    ///
    /// # Safety
    /// As [`add`].
    #[inline(always)]
    pub unsafe fn add4(self, j: usize, valid: u32, d: P4) {
        // SAFETY: forwarded to the caller.
        unsafe {
            add(self.x, j, valid, d.x);
            add(self.y, j, valid, d.y);
            add(self.z, j, valid, d.z);
        }
    }
}

/// Loads lanes `j..j + 4` of a plain array (lanes of `valid`, 0 elsewhere).
#[inline(always)]
pub(crate) fn load_slice(a: &[f32], j: usize, valid: u32) -> Vec4 {
    let mut v = [0f32; 4];
    if valid == FULL
        && let Some(s) = a.get(j..j + 4)
    {
        v.copy_from_slice(s);
    } else {
        for (k, x) in v.iter_mut().enumerate() {
            if valid >> k & 1 != 0 {
                *x = a.get(j + k).copied().unwrap_or(0.0);
            }
        }
    }
    Vec4::from_array(v)
}

/// Lane-wise square root (correctly rounded, as the scalar one).
#[inline(always)]
pub(crate) fn sqrt4(v: Vec4) -> Vec4 {
    Vec4::from_array(v.to_array().map(f32::sqrt))
}

/// Runs `body` with `$j` (first index, usize) and `$valid` (lanes in range) bound, for the
/// chunks of four of a cell's neighbour ranges `$ranges`: each range starts no lower than
/// `$from`, and `$skip` (if in a range) is left out of its chunk. A macro, so that the body is
/// inlined into the loops over full chunks and tails (`continue` skips to the next chunk).
macro_rules! for_chunks {
    ($ranges:expr, $from:expr, $skip:expr, |$j:ident, $valid:ident| $body:block) => {{
        let (from, skip): (u32, u32) = ($from, $skip);
        for r in $ranges {
            let mut jj = r[0].max(from);
            let end = r[1];
            while jj + 4 <= end {
                let $j = jj as usize;
                let $valid = if skip.wrapping_sub(jj) < 4 {
                    $crate::lanes::FULL & !(1 << (skip - jj))
                } else {
                    $crate::lanes::FULL
                };
                jj += 4;
                $body
            }
            if jj < end {
                let mut v: u32 = (1 << (end - jj)) - 1;
                if skip.wrapping_sub(jj) < 4 {
                    v &= !(1 << (skip - jj));
                }
                if v != 0 {
                    let $j = jj as usize;
                    let $valid = v;
                    let mut once = true;
                    while once {
                        once = false;
                        $body
                    }
                }
            }
        }
    }};
}
pub(crate) use for_chunks;
