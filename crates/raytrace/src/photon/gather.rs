//! The caustic radiance estimate at a diffuse point (Jensen 2001, eq. 7.6 with a disc
//! kernel): E(x) ≈ Σ Φ_p / (π r²) over the photons within r of x on a surface facing the same
//! way (normals within 60°, so a corner does not leak light round it); the tracer multiplies E
//! by the Lambert BRDF ρ/π. The photons of the (at most eight) cells the disc meets are summed
//! four at a time in map order, each lane into its own partial sum, the four added last.
//!
//! **Lattice estimates.** When several samples fall in one lattice cell (r/3 wide) where the
//! camera looks ([`CausticMap::lattice_pays`]: at least two on average, e.g. 512², 64 samples a
//! pixel), an eye path's diffuse hit does not gather at its own point: it takes the estimate at
//! the centre of the lattice cell that holds it, for the octahedral bin of its normal, and a
//! [`GatherMemo`] keeps the last estimates a thread computed, so the samples of a pixel and its
//! neighbours that land in one cell pay for one gather. The centre lies up to √3 r/6 off the
//! surface, where the sphere of radius r cuts the photons' plane in a disc of radius² r² − δ², δ
//! the centre's distance from that plane: the photons of a cell of one normal are weighted by
//! r² / (r² − δ²) with δ from their mean plane (others each by its own), so the estimate keeps
//! the disc's area, and the energy, of a point on the surface. A lattice estimate is a pure
//! function of the map and the cell, so the image is the same whichever thread computed it
//! first. Fewer samples a cell (the instruction bench's 96 × 72 at 4 samples) gather at each
//! point, as before.

use glam::{Vec3, Vec4};

use super::map::{CausticMap, cell_coords, key, near_coords};

/// Lattice cells per gather radius.
pub(crate) const LATTICE: f32 = 3.0;
/// Samples a lattice cell must hold on average, where the camera looks, for the lattice to be
/// used (at 512², 64 samples a pixel, the glass sphere's floor holds 15 a cell).
pub const LATTICE_SAMPLES: f32 = 2.0;
/// Octahedral normal bins along each side (odd, so the bin at the centre is centred on the pole
/// and a floor's normal, +y, is its bin's own normal).
const BINS: u32 = 15;
/// Entries of a [`GatherMemo`] (a power of two).
const MEMO: usize = 1024;
/// A free memo entry.
const FREE: u64 = u64::MAX;

/// The caustic estimates a thread computed last, by lattice cell and normal bin (direct-mapped).
/// It belongs to one map: make a new one (or [`GatherMemo::clear`] it) for another.
#[derive(Debug, Clone, Default)]
pub struct GatherMemo {
    slots: Vec<(u64, u32, Vec3)>,
    /// The bits of the last normal binned and its bin (a surface's hits share one normal).
    last_bin: Option<([u32; 3], u32)>,
}

impl GatherMemo {
    /// Forgets every estimate.
    pub fn clear(&mut self) {
        self.slots.clear();
        self.last_bin = None;
    }

    /// [`normal_bin`] of `n`, from the last call when `n` has the same bits.
    #[inline(always)]
    fn bin(&mut self, n: Vec3) -> u32 {
        let bits = n.to_array().map(f32::to_bits);
        match self.last_bin {
            Some((b, bin)) if b == bits => bin,
            _ => {
                let bin = normal_bin(n);
                self.last_bin = Some((bits, bin));
                bin
            }
        }
    }
}

/// The octahedral bin of unit vector `n` (the +y pole at the square's centre, the lower
/// hemisphere folded onto its corners): `BINS`² bins, every normal within 20° of its bin's.
#[inline]
pub(crate) fn normal_bin(n: Vec3) -> u32 {
    let l = n.x.abs() + n.y.abs() + n.z.abs();
    if l.is_nan() || l <= 0.0 {
        return 0;
    }
    let inv = 1.0 / l;
    let (mut u, mut v) = (n.x * inv, n.z * inv);
    if n.y < 0.0 {
        (u, v) = ((1.0 - v.abs()) * u.signum(), (1.0 - u.abs()) * v.signum());
    }
    let bin = |t: f32| (((t + 1.0) * 0.5 * BINS as f32) as u32).min(BINS - 1);
    bin(u) * BINS + bin(v)
}

/// The unit normal at the centre of octahedral bin `b`.
#[inline]
pub(crate) fn bin_normal(b: u32) -> Vec3 {
    let centre = |i: u32| -1.0 + (i as f32 + 0.5) * (2.0 / BINS as f32);
    let (u, v) = (centre(b / BINS), centre(b % BINS));
    let y = 1.0 - u.abs() - v.abs();
    let (x, z) = if y < 0.0 {
        ((1.0 - v.abs()) * u.signum(), (1.0 - u.abs()) * v.signum())
    } else {
        (u, v)
    };
    Vec3::new(x, y, z).normalize_or(Vec3::Y)
}

impl CausticMap {
    /// Caustic irradiance (W/m² per channel) at `p` on a surface of unit normal `n`.
    #[inline]
    pub fn irradiance(&self, p: Vec3, n: Vec3) -> Vec3 {
        if p.cmplt(self.lo).any() || p.cmpgt(self.hi).any() {
            return Vec3::ZERO;
        }
        self.irradiance_near::<false>(p, n)
    }

    /// Caustic irradiance at a diffuse hit `p` of normal `n`: the lattice estimate with a
    /// memo, the point's own without.
    #[inline(always)]
    pub fn irradiance_at(&self, memo: Option<&mut GatherMemo>, p: Vec3, n: Vec3) -> Vec3 {
        match memo {
            Some(m) => self.irradiance_lattice(m, p, n),
            None => self.irradiance(p, n),
        }
    }

    /// Whether lattice estimates pay for a render whose pixels cover `footprint` metres where
    /// the camera looks, at `spp` samples a pixel: when a lattice cell holds at least
    /// [`LATTICE_SAMPLES`] samples there (below, most lattice estimates would serve one sample
    /// and cost more than its own gather).
    pub fn lattice_pays(&self, footprint: f32, spp: u32) -> bool {
        let h = self.radius / LATTICE;
        spp as f32 * h * h >= LATTICE_SAMPLES * footprint * footprint
    }

    /// Caustic irradiance for a diffuse hit at `p` of normal `n`: the lattice estimate of the
    /// cell and normal bin that hold them, from `memo` when it has it.
    #[inline(always)]
    pub fn irradiance_lattice(&self, memo: &mut GatherMemo, p: Vec3, n: Vec3) -> Vec3 {
        if p.cmplt(self.lo).any() || p.cmpgt(self.hi).any() {
            return Vec3::ZERO;
        }
        let Some([i, j, k]) = near_coords(p, self.inv_lattice) else {
            // Beyond the lattice's 21-bit coordinates: the point's own estimate.
            return self.irradiance_near::<false>(p, n);
        };
        let (cell, bin) = (key(i, j, k), memo.bin(n));
        if memo.slots.len() != MEMO {
            memo.slots = vec![(FREE, 0, Vec3::ZERO); MEMO];
        }
        // Fibonacci hashing of the cell and bin (the slot only decides what the memo keeps).
        let slot = ((cell ^ u64::from(bin) << 56).wrapping_mul(0x9E37_79B9_7F4A_7C15) >> 54)
            as usize
            & (MEMO - 1);
        let (ck, cb, e) = memo.slots[slot];
        if ck == cell && cb == bin {
            return e;
        }
        let h = self.radius / LATTICE;
        let centre = Vec3::new(i as f32 + 0.5, j as f32 + 0.5, k as f32 + 0.5) * h;
        let disc = self.disc_cells(centre);
        // No photon's cell within reach of the centre: zero, as the gather would find.
        let e = if disc.1 == 0 {
            Vec3::ZERO
        } else {
            self.gather::<true>(centre, bin_normal(bin), disc)
        };
        memo.slots[slot] = (cell, bin, e);
        e
    }

    /// The cells a gather disc about `p` meets (one or two along each axis, cells being two
    /// radii wide; three where rounding adds one) and which of them may hold photons: bit
    /// `(dk · 3 + dj) · 3 + di` for cell `lowest + (di, dj, dk)`.
    #[inline(always)]
    fn disc_cells(&self, p: Vec3) -> ([i64; 3], u32) {
        let r = Vec3::splat(self.radius);
        let lo = cell_coords(p - r, self.inv_cell);
        let hi = cell_coords(p + r, self.inv_cell);
        let span = |a: usize| (hi[a] - lo[a]).clamp(0, 2) as u64 + 1;
        let (sx, sy, sz) = (span(0), span(1), span(2));
        let mut mask = 0u32;
        let Some(o) = &self.occupied else {
            for dk in 0..sz {
                for dj in 0..sy {
                    for di in 0..sx {
                        mask |= 1 << ((dk * 3 + dj) * 3 + di);
                    }
                }
            }
            return (lo, mask);
        };
        let ([ax, ay, az], [nx, ny, nz]) = (o.offset(lo), o.dims);
        for dk in 0..sz {
            let c = az.wrapping_add(dk);
            if c >= nz {
                continue;
            }
            for dj in 0..sy {
                let b = ay.wrapping_add(dj);
                if b >= ny {
                    continue;
                }
                let row = (c * ny + b) * nx;
                for di in 0..sx {
                    let a = ax.wrapping_add(di);
                    if a < nx && o.get(row + a) {
                        mask |= 1 << ((dk * 3 + dj) * 3 + di);
                    }
                }
            }
        }
        (lo, mask)
    }

    /// The disc estimate at `p` for normal `n`; with `SECTION`, each photon weighted by
    /// r² / (r² − δ²), δ the distance of `p` from the photon's plane (at most 0.75 r counts).
    #[inline(never)]
    fn irradiance_near<const SECTION: bool>(&self, p: Vec3, n: Vec3) -> Vec3 {
        let disc = self.disc_cells(p);
        if disc.1 == 0 {
            return Vec3::ZERO;
        }
        self.gather::<SECTION>(p, n, disc)
    }

    /// [`CausticMap::irradiance_near`] over the cells `disc` of [`CausticMap::disc_cells`]
    /// that may hold photons, in their order (z, then y, then x).
    #[inline(never)]
    fn gather<const SECTION: bool>(&self, p: Vec3, n: Vec3, (lo, mask): ([i64; 3], u32)) -> Vec3 {
        let r = self.radius;
        let r2 = r * r;
        let (px, py, pz) = (Vec4::splat(p.x), Vec4::splat(p.y), Vec4::splat(p.z));
        let r2v = Vec4::splat(r2);
        let s = &self.soa;
        // Four partial sums per channel, one per lane, added in a fixed order at the end.
        let (mut sr, mut sg, mut sb) = (Vec4::ZERO, Vec4::ZERO, Vec4::ZERO);
        let mut bits = mask;
        while bits != 0 {
            let b = i64::from(bits.trailing_zeros());
            bits &= bits - 1;
            let (i, j, k) = (lo[0] + b % 3, lo[1] + b / 3 % 3, lo[2] + b / 9);
            let Some(cell) = self.cell(key(i, j, k)) else {
                continue;
            };
            let (a, b) = (cell.start as usize, cell.end as usize);
            let m = match cell.normal {
                // One surface (a floor): the normal test once for the cell.
                Some(m) if m.dot(n) > 0.5 => m,
                Some(_) => continue,
                None => {
                    for q in a..b {
                        let idx = s.index[q];
                        if idx == u32::MAX {
                            continue;
                        }
                        let ph = &self.photons[idx as usize];
                        let d = ph.position - p;
                        if d.length_squared() <= r2 && ph.normal.dot(n) > 0.5 {
                            let w = if SECTION {
                                section(r2, d.dot(ph.normal))
                            } else {
                                1.0
                            };
                            let lane = q % 4;
                            sr[lane] += w * ph.power.x;
                            sg[lane] += w * ph.power.y;
                            sb[lane] += w * ph.power.z;
                        }
                    }
                    continue;
                }
            };
            // The cell's photons on one plane: one weight for them all.
            let wv = Vec4::splat(if SECTION {
                section(r2, p.dot(m) - cell.offset)
            } else {
                1.0
            });
            // Whole chunks of four (cells are padded to them): no bounds check inside.
            let four = |v: &[f32]| Vec4::from_slice(v);
            let pos = s.x[a..b]
                .chunks_exact(4)
                .zip(s.y[a..b].chunks_exact(4))
                .zip(s.z[a..b].chunks_exact(4));
            let pow = s.r[a..b]
                .chunks_exact(4)
                .zip(s.g[a..b].chunks_exact(4))
                .zip(s.b[a..b].chunks_exact(4));
            for (((x4, y4), z4), ((r4, g4), b4)) in pos.zip(pow) {
                let dx = four(x4) - px;
                let dy = four(y4) - py;
                let dz = four(z4) - pz;
                let inside = (dx * dx + dy * dy + dz * dz).cmple(r2v);
                let (mut pr, mut pg, mut pb) = (four(r4), four(g4), four(b4));
                if SECTION {
                    (pr, pg, pb) = (pr * wv, pg * wv, pb * wv);
                }
                sr += Vec4::select(inside, pr, Vec4::ZERO);
                sg += Vec4::select(inside, pg, Vec4::ZERO);
                sb += Vec4::select(inside, pb, Vec4::ZERO);
            }
        }
        let total = |v: Vec4| (v.x + v.y) + (v.z + v.w);
        Vec3::new(total(sr), total(sg), total(sb)) * (1.0 / (std::f32::consts::PI * r2))
    }
}

/// The weight r² / (r² − δ²) of a photon whose plane lies δ from the gather point (δ ≤ 0.75 r;
/// 1 − 0.75² = 0.4375).
#[inline(always)]
fn section(r2: f32, delta: f32) -> f32 {
    r2 / (r2 - delta * delta).max(r2 * 0.4375)
}

#[cfg(test)]
mod tests {
    use super::super::Photon;
    use super::*;

    /// 1 W spread over a 1 m square of the plane y = 0 in 200 × 200 photons, gathered over
    /// 5 cm: E = 1 W/m² inside.
    fn unit_field() -> CausticMap {
        let n = 200;
        let mut ph = Vec::new();
        for j in 0..n {
            for i in 0..n {
                let p = Vec3::new(
                    (i as f32 + 0.5) / n as f32,
                    0.0,
                    (j as f32 + 0.5) / n as f32,
                );
                ph.push(Photon::new(p, Vec3::Y, Vec3::splat(1.0 / (n * n) as f32)));
            }
        }
        CausticMap::from_photons(ph, 0.05, (n * n) as u32)
    }

    #[test]
    fn a_uniform_photon_field_gives_its_irradiance() {
        let map = unit_field();
        let e = map.irradiance(Vec3::new(0.5, 0.0, 0.5), Vec3::Y);
        assert!((e.x - 1.0).abs() < 0.02, "{e}");
        // The wrong side, and far away: nothing.
        assert_eq!(
            map.irradiance(Vec3::new(0.5, 0.0, 0.5), -Vec3::Y),
            Vec3::ZERO
        );
        assert_eq!(
            map.irradiance(Vec3::new(3.0, 0.0, 0.5), Vec3::Y),
            Vec3::ZERO
        );
        assert!((map.total_power().x - 1.0).abs() < 1e-4);
    }

    #[test]
    fn lattice_estimates_keep_the_disc_area_and_do_not_depend_on_the_memo() {
        // Lattice cells r/3 = 16.7 mm wide: the centres over the plane lie 8.3 mm above it,
        // where the plain sphere would cut a disc 2.8 % smaller; the section weight restores it.
        let map = unit_field();
        let mut memo = GatherMemo::default();
        for &(x, z) in &[(0.505, 0.505), (0.43, 0.61), (0.377, 0.52)] {
            let p = Vec3::new(x, 1e-4, z);
            let e = map.irradiance_lattice(&mut memo, p, Vec3::Y);
            assert!((e.x - 1.0).abs() < 0.02, "{e} at {p}");
            // A point of the same lattice cell gets the same bits, from a fresh memo too.
            let q = p + Vec3::new(1e-4, 0.0, -1e-4);
            let fresh = map.irradiance_lattice(&mut GatherMemo::default(), q, Vec3::Y);
            assert_eq!(
                e.to_array().map(f32::to_bits),
                fresh.to_array().map(f32::to_bits)
            );
        }
        // The wrong side finds nothing.
        let below = map.irradiance_lattice(&mut memo, Vec3::new(0.5, 1e-4, 0.5), -Vec3::Y);
        assert_eq!(below, Vec3::ZERO);
    }

    #[test]
    fn skipping_empty_cells_gives_the_same_bits() {
        // Photons in a few clusters on two planes and a slanted one, so most cells are empty;
        // the map with occupancy bits must answer every point, plain and on the lattice, with
        // the same bits as the same map probing its table for every cell.
        let mut rng = liquidsim_scene::rng::Rng::new(11);
        let mut ph = Vec::new();
        let slant = Vec3::new(1.0, 1.0, 0.0).normalize();
        for c in 0..6 {
            let centre = Vec3::new(c as f32 * 0.3 - 0.8, 0.0, (c % 3) as f32 * 0.2);
            for _ in 0..400 {
                let d = Vec3::new(rng.next_f32() - 0.5, 0.0, rng.next_f32() - 0.5) * 0.05;
                let power = Vec3::new(rng.next_f32(), 0.5, 0.25) * 1e-3;
                let (p, n) = match c % 3 {
                    0 => (centre + d, Vec3::Y),
                    1 => (centre + d + Vec3::Y * 0.5, -Vec3::Y),
                    _ => (centre + Vec3::new(d.x, -d.x, d.z), slant),
                };
                ph.push(Photon::new(p, n, power));
            }
        }
        let map = CausticMap::from_photons(ph, 0.01, 2400);
        assert!(map.occupied.is_some());
        let mut plain = map.clone();
        plain.occupied = None;
        let (mut memo_a, mut memo_b) = (GatherMemo::default(), GatherMemo::default());
        let mut lit = 0;
        for i in 0..20_000 {
            // Half the points near a photon (within 3 cm), half anywhere.
            let near = map.photons()[i % map.len()].position;
            let jitter = Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) - 0.5;
            let p = if i % 2 == 0 {
                near + jitter * 0.06
            } else {
                Vec3::new(jitter.x * 2.0, jitter.y * 0.6 + 0.25, jitter.z * 0.6 + 0.2)
            };
            let n = [Vec3::Y, -Vec3::Y, slant][i % 3];
            let bits = |v: Vec3| v.to_array().map(f32::to_bits);
            let e = map.irradiance(p, n);
            assert_eq!(bits(e), bits(plain.irradiance(p, n)), "{p} {n}");
            let l = map.irradiance_lattice(&mut memo_a, p, n);
            assert_eq!(
                bits(l),
                bits(plain.irradiance_lattice(&mut memo_b, p, n)),
                "{p} {n}"
            );
            lit += usize::from(e != Vec3::ZERO);
        }
        assert!(lit > 100, "only {lit} points found photons");
    }

    #[test]
    fn four_lane_cell_coordinates_are_the_scalar_ones() {
        let mut rng = liquidsim_scene::rng::Rng::new(3);
        let inv = 50.0;
        for i in 0..100_000 {
            let scale = [1e-3, 1.0, 100.0, 2e4, 1e6][i % 5];
            let v = (Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) - 0.5) * scale;
            let want = [v.x, v.y, v.z].map(|x| super::super::map::cell_coord(x, inv));
            assert_eq!(cell_coords(v, inv), want, "{v}");
        }
        for x in [
            f32::NAN,
            f32::INFINITY,
            -f32::INFINITY,
            -0.0,
            0.02,
            -0.02,
            20_971.5,
        ] {
            let v = Vec3::new(x, 0.5, -x);
            let want = [v.x, v.y, v.z].map(|x| super::super::map::cell_coord(x, inv));
            assert_eq!(cell_coords(v, inv), want, "{v}");
        }
    }

    #[test]
    fn normal_bins_round_trip_within_their_size() {
        // Every bin's normal falls in its own bin, the pole is exact, and a normal is within
        // 20° of its bin's (the folded lower hemisphere has the larger bins).
        for b in 0..BINS * BINS {
            assert_eq!(normal_bin(bin_normal(b)), b, "bin {b}");
        }
        assert_eq!(bin_normal(normal_bin(Vec3::Y)), Vec3::Y);
        let mut rng = liquidsim_scene::rng::Rng::new(5);
        for _ in 0..10_000 {
            let v = Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) * 2.0 - 1.0;
            let Some(n) = v.try_normalize() else { continue };
            let c = bin_normal(normal_bin(n)).dot(n);
            assert!(c > 20f32.to_radians().cos(), "{n}: cos {c}");
        }
    }
}
