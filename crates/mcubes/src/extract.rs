//! Sparse block marching cubes: each block of [`BLOCK`]³ cells near particles is filled with the
//! field (particles splatted in the global sort order), labelled (outside, or which fluid), and
//! triangulated with the case table; vertices on global edges are welded across blocks by ownership
//! (an edge belongs to the block holding its lower end point).

use glam::{DVec3, Vec3};
use liquidsim_scene::{FaceSides, Medium, Mesh};
use rayon::prelude::*;

use crate::anisotropic;
use crate::clip::Clip;
use crate::kernel::Kernel;
use crate::particles::{KeyMap, ParticleSet, pack, unpack};
use crate::tables::{EDGE_AXIS, EDGE_CORNERS, case_triangles};
use crate::{BLOCK, MeshError, MeshParams};

/// Points per block edge in the scratch arrays: one margin point below for gradients, the block's
/// `BLOCK + 1` points, one margin point above for gradients.
const N: usize = BLOCK + 3;
/// Marks an edge without a vertex in the per-block lookup table.
const NONE: u32 = u32::MAX;
/// Marks a triangle corner that refers to a vertex owned by a neighbouring block.
const EXTERNAL: u32 = 1 << 31;
/// Vertices stay this fraction of an edge away from its end points, so no two coincide.
const EDGE_EPS: f32 = 1e-3;

/// A mesh fresh from extraction, with which vertices sit on walls (smoothing keeps them fixed).
pub(crate) struct Extracted {
    /// The welded, tagged mesh.
    pub mesh: Mesh,
    /// Per vertex: whether it lies on a solid or domain wall.
    pub pinned: Vec<bool>,
}

/// One block's triangles, before welding.
struct BlockOut {
    key: u64,
    /// Local ids of the edges this block owns and made vertices on, increasing.
    edge_ids: Vec<u32>,
    positions: Vec<Vec3>,
    normals: Vec<Vec3>,
    pinned: Vec<bool>,
    /// Triangle corners: a local vertex, or `EXTERNAL | index into ext`.
    triangles: Vec<[u32; 3]>,
    sides: Vec<FaceSides>,
    /// Vertices of neighbouring blocks: (which neighbour, as +x/+y/+z bits; its local edge id).
    ext: Vec<(u8, u32)>,
}

/// Per-worker scratch memory, reused across blocks.
struct Scratch {
    fields: Vec<f32>,
    total: Vec<f32>,
    clip: Vec<f32>,
    labels: Vec<u16>,
    edge_vertex: Vec<u32>,
    ranges: Vec<(u32, u32)>,
    slot_of: Vec<u16>,
}

impl Scratch {
    fn new(fluid_count: usize) -> Self {
        Scratch {
            fields: Vec::new(),
            total: vec![0.0; N * N * N],
            clip: vec![0.0; N * N * N],
            labels: vec![0; N * N * N],
            edge_vertex: vec![NONE; BLOCK * BLOCK * BLOCK * 3],
            ranges: Vec::new(),
            slot_of: vec![u16::MAX; fluid_count],
        }
    }
}

#[inline(always)]
fn at(x: usize, y: usize, z: usize) -> usize {
    (z * N + y) * N + x
}

/// Local id of the edge along `axis` from owned point (x, y, z), each in `1..=BLOCK`.
#[inline(always)]
fn edge_id(x: usize, y: usize, z: usize, axis: usize) -> u32 {
    ((((z - 1) * BLOCK + (y - 1)) * BLOCK + (x - 1)) * 3 + axis) as u32
}

const STRIDE: [usize; 3] = [1, N, N * N];

/// Extracts the welded mesh of a prepared particle set.
pub(crate) fn extract(
    set: &ParticleSet,
    params: &MeshParams,
    clip: &Clip,
) -> Result<Extracted, MeshError> {
    let blocks = candidate_blocks(set);
    let outs: Vec<BlockOut> = blocks
        .par_iter()
        .map_init(
            || Scratch::new(set.fluid_count),
            |scratch, &key| process_block(key, set, params, clip, scratch),
        )
        .flatten()
        .collect();
    Ok(weld(outs))
}

/// Blocks whose points (with margins) are within R of an occupied neighbour cell, in key order.
fn candidate_blocks(set: &ParticleSet) -> Vec<u64> {
    let (rc, reach) = (set.rc as f64, set.reach as f64);
    let b = BLOCK as f64;
    let mut keys: Vec<u64> = set
        .cells
        .par_iter()
        .flat_map_iter(|&(key, _, _)| {
            let c = unpack(key);
            let range = |i: usize| {
                let lo = c[i] as f64 * rc - reach;
                let hi = (c[i] + 1) as f64 * rc + reach;
                (
                    ((lo - b - 2.0) / b).floor() as i64,
                    ((hi + 2.0) / b).floor() as i64,
                )
            };
            let (rx, ry, rz) = (range(0), range(1), range(2));
            (rz.0..=rz.1).flat_map(move |z| {
                (ry.0..=ry.1).flat_map(move |y| (rx.0..=rx.1).map(move |x| pack(x, y, z)))
            })
        })
        .collect();
    keys.par_sort_unstable();
    keys.dedup();
    keys
}

/// Fills, labels and triangulates one block; `None` when it holds no surface: the fields of
/// the fluids whose particles reach it ([`fill`]), the wall clip and the labels ([`label`]),
/// the vertices on the edges it owns ([`Surface::vertices`]) and the triangles of its cells
/// ([`Surface::triangles`]).
fn process_block(
    key: u64,
    set: &ParticleSet,
    params: &MeshParams,
    clip: &Clip,
    s: &mut Scratch,
) -> Option<BlockOut> {
    let bk = unpack(key);
    // Global grid index of scratch point (0, 0, 0).
    let base = bk.map(|b| b * BLOCK as i64 - 1);
    let present = fill(set, base, s)?;
    let slots = present.len();
    let len = N * N * N;
    let aniso = !set.ellipsoids.is_empty();
    let iso = if aniso {
        params.iso_level * anisotropic::ISO_FACTOR
    } else {
        params.iso_level
    };
    let inner = |f: &dyn Fn(usize) -> bool| {
        (1..=BLOCK + 1).any(|z| (1..=BLOCK + 1).any(|y| (1..=BLOCK + 1).any(|x| f(at(x, y, z)))))
    };
    {
        let total: &[f32] = if slots > 1 {
            &s.total
        } else {
            &s.fields[..len]
        };
        if !inner(&|i| total[i] > iso) {
            return None;
        }
    }
    let clipped = clip_distances(set, params, clip, base, s);
    label(s, slots, iso, clipped);
    let first = s.labels[at(1, 1, 1)];
    if !inner(&|i| s.labels[i] != first) {
        return None;
    }
    let Scratch {
        fields,
        total,
        clip: clipv,
        labels,
        edge_vertex,
        ..
    } = s;
    let surface = Surface {
        labels,
        total: if slots > 1 { total } else { &fields[..len] },
        fields,
        clipv,
        iso,
        clipped,
        aniso,
        row_label: row_labels(labels),
    };
    let mut out = BlockOut {
        key,
        edge_ids: Vec::new(),
        positions: Vec::new(),
        normals: Vec::new(),
        pinned: Vec::new(),
        triangles: Vec::new(),
        sides: Vec::new(),
        ext: Vec::new(),
    };
    surface.vertices(set, base, edge_vertex, &mut out);
    surface.triangles(&present, edge_vertex, &mut out);
    for &id in &out.edge_ids {
        edge_vertex[id as usize] = NONE;
    }
    if out.triangles.is_empty() && out.positions.is_empty() {
        return None;
    }
    Some(out)
}

/// The fields of the block at `base`: gathers the cells whose particles can reach it, in key
/// order (the global summation order), splats them into one field per fluid present
/// (`s.fields`, slot k the k-th smallest fluid id) and sums the occupancy Φ = Σ_i φ_i into
/// `s.total` when there are several. The fluids present, or `None` when no particle reaches.
fn fill(set: &ParticleSet, base: [i64; 3], s: &mut Scratch) -> Option<Vec<u16>> {
    let rc = set.rc;
    // Gather the cells that can reach the block, in key order (the global summation order).
    s.ranges.clear();
    let reach = set.reach;
    let cell_lo = base.map(|g| ffloor((g as f32 - reach) / rc));
    let cell_hi = base.map(|g| ffloor(((g + N as i64 - 1) as f32 + reach) / rc));
    for cz in cell_lo[2]..=cell_hi[2] {
        for cy in cell_lo[1]..=cell_hi[1] {
            for cx in cell_lo[0]..=cell_hi[0] {
                if let Some(&ci) = set.cell_index.get(&pack(cx, cy, cz)) {
                    // Cells whose ellipsoids all miss the block add only zeros to it.
                    if let Some(bx) = set.cell_boxes.get(ci as usize) {
                        let top = base.map(|g| (g + N as i64 - 1) as f32);
                        let misses =
                            (0..3).any(|k| bx[2 * k] > top[k] || bx[2 * k + 1] < base[k] as f32);
                        if misses {
                            continue;
                        }
                    }
                    let (_, a, b) = set.cells[ci as usize];
                    s.ranges.push((a, b));
                }
            }
        }
    }
    if s.ranges.is_empty() {
        return None;
    }

    // Fluids present, in increasing id order: slot k holds the k-th smallest.
    let mut present: Vec<u16> = Vec::new();
    for &(a, b) in &s.ranges {
        for &f in &set.fluid[a as usize..b as usize] {
            if s.slot_of[f as usize] == u16::MAX {
                s.slot_of[f as usize] = 0;
                present.push(f);
            }
        }
    }
    present.sort_unstable();
    for (k, &f) in present.iter().enumerate() {
        s.slot_of[f as usize] = k as u16;
    }
    let slots = present.len();
    let len = N * N * N;
    s.fields.clear();
    // Rows are written in whole lanes; the slack takes the last row's overhang (zeros).
    s.fields.resize(len * slots + LANES, 0.0);

    splat_all(s, set, base, len);
    for &f in &present {
        s.slot_of[f as usize] = u16::MAX;
    }

    if slots > 1 {
        s.total.copy_from_slice(&s.fields[..len]);
        for k in 1..slots {
            let f = &s.fields[k * len..(k + 1) * len];
            for (t, v) in s.total.iter_mut().zip(f) {
                *t += v;
            }
        }
    }
    Some(present)
}

/// Walls near the block at `base`: the clipped distance min(d / R, 1) at every point into
/// `s.clip`; whether any wall is near.
fn clip_distances(
    set: &ParticleSet,
    params: &MeshParams,
    clip: &Clip,
    base: [i64; 3],
    s: &mut Scratch,
) -> bool {
    let h = set.h;
    let centre = set.world(base.map(|g| g)) + DVec3::splat((N - 1) as f64 * 0.5 * h);
    let half_diag = (N as f64 * h * 0.5 * 3f64.sqrt()) as f32;
    let near = clip.near(centre.as_vec3(), params.kernel_radius + half_diag);
    let clipped = near.is_active();
    if clipped {
        let inv_r = 1.0 / params.kernel_radius;
        for z in 0..N {
            for y in 0..N {
                for x in 0..N {
                    let g = [base[0] + x as i64, base[1] + y as i64, base[2] + z as i64];
                    let d = near.distance(set.world(g).as_vec3());
                    s.clip[at(x, y, z)] = (d * inv_r).min(1.0);
                }
            }
        }
    }
    clipped
}

/// The label of every point into `s.labels`: 0 outside (Φ ≤ iso, or clipped away), else 1 +
/// the slot of the fluid with the largest field (ties to the lower slot).
fn label(s: &mut Scratch, slots: usize, iso: f32, clipped: bool) {
    let len = N * N * N;
    let total: &[f32] = if slots > 1 {
        &s.total
    } else {
        &s.fields[..len]
    };
    for (i, &t) in total.iter().enumerate().take(len) {
        let inside = t > iso && (!clipped || s.clip[i] > 0.0);
        s.labels[i] = if !inside {
            0
        } else if slots == 1 {
            1
        } else {
            let mut best = 0;
            for k in 1..slots {
                if s.fields[k * len + i] > s.fields[best * len + i] {
                    best = k;
                }
            }
            best as u16 + 1
        };
    }
}

/// A row of points whose labels differ.
const MIXED: u16 = u16::MAX;

/// The label of each row of points (fixed y, z; x in 1..=BLOCK+1) that has a single one, which
/// most rows have, else [`MIXED`]: where a row and its neighbours agree, there are no edges to
/// cut and no cells to triangulate.
fn row_labels(labels: &[u16]) -> [[u16; N]; N] {
    let mut row_label = [[MIXED; N]; N];
    for (z, rows) in row_label.iter_mut().enumerate().take(BLOCK + 2).skip(1) {
        for (y, r) in rows.iter_mut().enumerate().take(BLOCK + 2).skip(1) {
            let row = &labels[at(1, y, z)..=at(BLOCK + 1, y, z)];
            if row.iter().all(|&l| l == row[0]) {
                *r = row[0];
            }
        }
    }
    row_label
}

/// A filled and labelled block, ready for its vertices and triangles.
struct Surface<'a> {
    labels: &'a [u16],
    /// The occupancy Φ.
    total: &'a [f32],
    /// One field per fluid slot.
    fields: &'a [f32],
    /// The wall clip at every point (meaningful when `clipped`).
    clipv: &'a [f32],
    iso: f32,
    clipped: bool,
    aniso: bool,
    row_label: [[u16; N]; N],
}

impl Surface<'_> {
    /// Whether row (y, z) and the rows at the offsets `pairs` share one label.
    fn quiet(&self, y: usize, z: usize, pairs: &[(usize, usize)]) -> bool {
        let l = self.row_label[z][y];
        l != MIXED
            && pairs
                .iter()
                .all(|&(dy, dz)| self.row_label[z + dz][y + dy] == l)
    }

    /// The vertices on the edges this block owns, where the label changes: on a fluid–outside
    /// edge where Φ = iso (or the wall clip), on a fluid–fluid edge where φ_a = φ_b.
    fn vertices(
        &self,
        set: &ParticleSet,
        base: [i64; 3],
        edge_vertex: &mut [u32],
        out: &mut BlockOut,
    ) {
        let (labels, total, fields, clipv) = (self.labels, self.total, self.fields, self.clipv);
        let (iso, clipped, aniso, h) = (self.iso, self.clipped, self.aniso, set.h);
        let len = N * N * N;
        // The function whose zero a vertex lies on, positive on the side of `inside`.
        let air_fn = |i: usize| {
            let g = total[i] - iso;
            if clipped { g.min(clipv[i]) } else { g }
        };
        let pair_fn = |lo: usize, hi: usize, i: usize| fields[lo * len + i] - fields[hi * len + i];
        let grad = |f: &dyn Fn(usize) -> f32, i: usize| {
            Vec3::new(
                f(i + STRIDE[0]) - f(i - STRIDE[0]),
                f(i + STRIDE[1]) - f(i - STRIDE[1]),
                f(i + STRIDE[2]) - f(i - STRIDE[2]),
            )
        };
        // Vertices on the edges this block owns.
        for z in 1..=BLOCK {
            for y in 1..=BLOCK {
                if self.quiet(y, z, &[(1, 0), (0, 1)]) {
                    continue;
                }
                for x in 1..=BLOCK {
                    let p = at(x, y, z);
                    let lp = labels[p];
                    for axis in 0..3 {
                        let q = p + STRIDE[axis];
                        let lq = labels[q];
                        if lp == lq {
                            continue;
                        }
                        let (t, normal, pinned) = if lp == 0 || lq == 0 {
                            // Anisotropic kernels make Φ − iso rise steeply inside the surface, above the
                            // wall's clip min(d / R, 1) far from the wall: there the clip would move
                            // vertices, so it takes part only on edges that reach into the wall.
                            let off_wall =
                                aniso && !(clipped && (clipv[p] <= 0.0 || clipv[q] <= 0.0));
                            let f = |i: usize| if off_wall { total[i] - iso } else { air_fn(i) };
                            let (t, n) = crossing(&f, p, q, &grad);
                            let out_end = if lp == 0 { p } else { q };
                            (t, n, clipped && clipv[out_end] <= 0.0)
                        } else {
                            let (lo, hi) = (lp.min(lq) as usize - 1, lp.max(lq) as usize - 1);
                            let f = |i: usize| pair_fn(lo, hi, i);
                            let (t, n) = crossing(&f, p, q, &grad);
                            (t, n, false)
                        };
                        let g = [base[0] + x as i64, base[1] + y as i64, base[2] + z as i64];
                        let mut pos = set.world(g);
                        pos[axis] += t as f64 * h;
                        let id = edge_id(x, y, z, axis);
                        edge_vertex[id as usize] = out.positions.len() as u32;
                        out.edge_ids.push(id);
                        out.positions.push(pos.as_vec3());
                        out.normals.push(normal);
                        out.pinned.push(pinned);
                    }
                }
            }
        }
    }

    /// The triangles of the cells this block owns (each with the fluid behind it and the
    /// medium in front), by the case table of each fluid's indicator; two fluids alone share
    /// one interface; vertices on edges other blocks own are left as external references.
    fn triangles(&self, present: &[u16], edge_vertex: &[u32], out: &mut BlockOut) {
        let labels = self.labels;
        // Triangles of the cells this block owns: (edges, fluid label behind, label in front or 0).
        let mut cell_tris: Vec<([u8; 3], u16, u16)> = Vec::new();
        let corner = |x: usize, y: usize, z: usize, c: u8| {
            at(
                x + (c & 1) as usize,
                y + (c >> 1 & 1) as usize,
                z + (c >> 2 & 1) as usize,
            )
        };
        for z in 1..=BLOCK {
            for y in 1..=BLOCK {
                if self.quiet(y, z, &[(1, 0), (0, 1), (1, 1)]) {
                    continue;
                }
                for x in 1..=BLOCK {
                    let mut ls = [0u16; 8];
                    for (c, l) in ls.iter_mut().enumerate() {
                        *l = labels[corner(x, y, z, c as u8)];
                    }
                    if ls.iter().all(|&l| l == ls[0]) {
                        continue;
                    }
                    let mut kinds: Vec<u16> = ls.to_vec();
                    kinds.sort_unstable();
                    kinds.dedup();
                    let has_out = kinds[0] == 0;
                    let fluids_here = &kinds[has_out as usize..];
                    // Two fluids alone: one shared interface, emitted from the lower fluid.
                    let interface = !has_out && fluids_here.len() == 2;
                    cell_tris.clear();
                    for (fi, &l) in fluids_here.iter().enumerate() {
                        if interface && fi > 0 {
                            break;
                        }
                        let case = ls
                            .iter()
                            .enumerate()
                            .fold(0u8, |m, (c, &lc)| m | ((lc == l) as u8) << c);
                        let front = if interface { fluids_here[1] } else { 0 };
                        for tri in case_triangles(case) {
                            cell_tris.push((*tri, l, front));
                        }
                    }
                    // Where three media meet, two fluids can still draw the very same triangle (the
                    // same three edges, opposite windings): keep one, as their interface.
                    if fluids_here.len() > 1 && !interface {
                        let norm = |t: [u8; 3]| {
                            let r = (0..3).min_by_key(|&i| t[i]).unwrap_or(0);
                            [t[r], t[(r + 1) % 3], t[(r + 2) % 3]]
                        };
                        for i in 0..cell_tris.len() {
                            for j in i + 1..cell_tris.len() {
                                let (ti, li, _) = cell_tris[i];
                                let (tj, lj, _) = cell_tris[j];
                                if lj != 0 && li != lj && norm(ti) == norm([tj[0], tj[2], tj[1]]) {
                                    cell_tris[i].2 = lj;
                                    cell_tris[j].1 = 0;
                                }
                            }
                        }
                    }
                    for &(tri, l, front) in cell_tris.iter() {
                        if l == 0 {
                            continue;
                        }
                        let back = Medium::fluid(present[l as usize - 1]);
                        let front = if front == 0 {
                            Medium::AIR
                        } else {
                            Medium::fluid(present[front as usize - 1])
                        };
                        let mut v = [0u32; 3];
                        for (k, &e) in tri.iter().enumerate() {
                            let c0 = EDGE_CORNERS[e as usize][0];
                            let axis = EDGE_AXIS[e as usize] as usize;
                            let mut px = [
                                x + (c0 & 1) as usize,
                                y + (c0 >> 1 & 1) as usize,
                                z + (c0 >> 2 & 1) as usize,
                            ];
                            if px.iter().all(|&c| c <= BLOCK) {
                                v[k] = edge_vertex[edge_id(px[0], px[1], px[2], axis) as usize];
                            } else {
                                let mut delta = 0u8;
                                for (a, c) in px.iter_mut().enumerate() {
                                    if *c == BLOCK + 1 {
                                        delta |= 1 << a;
                                        *c = 1;
                                    }
                                }
                                v[k] = EXTERNAL | out.ext.len() as u32;
                                out.ext.push((delta, edge_id(px[0], px[1], px[2], axis)));
                            }
                        }
                        out.triangles.push(v);
                        out.sides.push(FaceSides { front, back });
                    }
                }
            }
        }
    }
}

/// Central-difference gradient of a grid function at a point.
type Gradient<'a> = dyn Fn(&dyn Fn(usize) -> f32, usize) -> Vec3 + 'a;

/// Where `f` crosses zero on the edge p–q (as a fraction from p), and the unit normal there, which
/// points to where `f` decreases (out of the medium where `f` is positive).
#[inline]
fn crossing(f: &dyn Fn(usize) -> f32, p: usize, q: usize, grad: &Gradient) -> (f32, Vec3) {
    let (a, b) = (f(p), f(q));
    let t = if a != b { a / (a - b) } else { 0.5 };
    let t = t.clamp(EDGE_EPS, 1.0 - EDGE_EPS);
    let g = grad(f, p) * (1.0 - t) + grad(f, q) * t;
    let n = (-g).normalize_or_zero();
    (t, n)
}

/// `floor` without a libm call (the grid coordinates here are small).
#[inline(always)]
fn ffloor(x: f32) -> i64 {
    let i = x as i64;
    if (i as f32) > x { i - 1 } else { i }
}

/// Splats every gathered particle into its fluid's field, with AVX2 where the CPU has it (the same
/// operations in wider registers: the values are bit-identical either way).
fn splat_all(s: &mut Scratch, set: &ParticleSet, base: [i64; 3], len: usize) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            unsafe { splat_all_avx2(s, set, base, len) };
            return;
        }
    }
    splat_all_generic::<ScalarRows>(s, set, base, len);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn splat_all_avx2(s: &mut Scratch, set: &ParticleSet, base: [i64; 3], len: usize) {
    splat_all_generic::<Avx2Rows>(s, set, base, len);
}

/// How a row of kernel values is added.
pub(crate) trait Rows {
    /// Adds `out[i] += w · max(a − dx2[i], 0)³` over one padded row (lengths are whole multiples
    /// of [`LANES`]).
    fn add(out: &mut [f32], dx2: &[f32], a: f32, w: f32);
    /// Adds an ellipsoid's row `form` at global x `gx0 .. gx0 + count` to `out[..count]`; `out`
    /// reaches at least `count` rounded up to whole [`LANES`] (the points past `count` keep their
    /// values).
    fn ellipse(out: &mut [f32], count: usize, gx0: i32, form: &anisotropic::RowForm);
}

/// Portable rows.
struct ScalarRows;

impl Rows for ScalarRows {
    #[inline(always)]
    fn add(out: &mut [f32], dx2: &[f32], a: f32, w: f32) {
        for (v, &d) in out.iter_mut().zip(dx2) {
            let t = a - d;
            let t = if t > 0.0 { t } else { 0.0 };
            *v += w * (t * t * t);
        }
    }

    #[inline(always)]
    fn ellipse(out: &mut [f32], count: usize, gx0: i32, form: &anisotropic::RowForm) {
        form.add_scalar(out, count, gx0);
    }
}

/// Rows in AVX2 registers, eight points at a time (same operations, same results).
#[cfg(target_arch = "x86_64")]
struct Avx2Rows;

#[cfg(target_arch = "x86_64")]
impl Rows for Avx2Rows {
    #[inline(always)]
    fn add(out: &mut [f32], dx2: &[f32], a: f32, w: f32) {
        // SAFETY: only reached from `splat_all_avx2`, which runs when the CPU has AVX2.
        unsafe { avx2_row(out, dx2, a, w) }
    }

    #[inline(always)]
    fn ellipse(out: &mut [f32], count: usize, gx0: i32, form: &anisotropic::RowForm) {
        // SAFETY: as above.
        unsafe { avx2_ellipse_row(out, count, gx0, form) }
    }
}

/// [`anisotropic::RowForm::add_scalar`] eight points at a time: the same operations in the same
/// order on each lane, so the same values; lanes past `count` add +0.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn avx2_ellipse_row(out: &mut [f32], count: usize, gx0: i32, f: &anisotropic::RowForm) {
    use std::arch::x86_64::*;
    let chunks = count.div_ceil(LANES);
    assert!(out.len() >= chunks * LANES, "row overruns its field");
    let lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    let (c0, k, lin, mxx, w) = (
        _mm256_set1_ps(f.c0),
        _mm256_set1_ps(f.k),
        _mm256_set1_ps(f.lin),
        _mm256_set1_ps(f.mxx),
        _mm256_set1_ps(f.w),
    );
    let one = _mm256_set1_ps(1.0);
    let zero = _mm256_setzero_ps();
    let end = _mm256_set1_epi32(count as i32);
    for c in 0..chunks {
        let j = _mm256_add_epi32(_mm256_set1_epi32((c * LANES) as i32), lane);
        let dx = _mm256_sub_ps(
            _mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(gx0), j)),
            c0,
        );
        let q = _mm256_add_ps(
            k,
            _mm256_mul_ps(dx, _mm256_add_ps(lin, _mm256_mul_ps(mxx, dx))),
        );
        // max(t, 0) equals the scalar `if t > 0 { t } else { 0 }` for every non-NaN t.
        let t = _mm256_max_ps(_mm256_sub_ps(one, q), zero);
        let t = _mm256_and_ps(t, _mm256_castsi256_ps(_mm256_cmpgt_epi32(end, j)));
        let t3 = _mm256_mul_ps(_mm256_mul_ps(t, t), t);
        // SAFETY: c·8 + 8 ≤ out.len(), asserted above.
        unsafe {
            let o = out.as_mut_ptr().add(c * LANES);
            _mm256_storeu_ps(o, _mm256_add_ps(_mm256_loadu_ps(o), _mm256_mul_ps(w, t3)));
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn avx2_row(out: &mut [f32], dx2: &[f32], a: f32, w: f32) {
    use std::arch::x86_64::*;
    let n = out.len().min(dx2.len()) / LANES;
    let va = _mm256_set1_ps(a);
    let vw = _mm256_set1_ps(w);
    let zero = _mm256_setzero_ps();
    for k in 0..n {
        // SAFETY: k·8 + 8 ≤ len of both slices.
        unsafe {
            let d = _mm256_loadu_ps(dx2.as_ptr().add(k * LANES));
            let o = out.as_mut_ptr().add(k * LANES);
            // max(t, 0) equals the scalar `if t > 0 { t } else { 0 }` for every non-NaN t.
            let t = _mm256_max_ps(_mm256_sub_ps(va, d), zero);
            let t3 = _mm256_mul_ps(_mm256_mul_ps(t, t), t);
            _mm256_storeu_ps(o, _mm256_add_ps(_mm256_loadu_ps(o), _mm256_mul_ps(vw, t3)));
        }
    }
}

#[inline(always)]
fn splat_all_generic<R: Rows>(s: &mut Scratch, set: &ParticleSet, base: [i64; 3], len: usize) {
    let rc = set.rc;
    let kernel = Kernel::new(rc);
    let rc2 = rc * rc;
    if !set.ellipsoids.is_empty() {
        for &(a, b) in &s.ranges {
            for i in a as usize..b as usize {
                let slot = s.slot_of[set.fluid[i] as usize] as usize;
                let field = &mut s.fields[slot * len..];
                let e = &set.ellipsoids[i];
                if e.is_round() {
                    splat::<R>(field, base, e.c, e.w, rc, rc2, &kernel);
                } else {
                    anisotropic::splat_ellipsoid::<R>(field, base, N, e, ffloor);
                }
            }
        }
        return;
    }
    for &(a, b) in &s.ranges {
        for i in a as usize..b as usize {
            let p = set.splats[i];
            let slot = s.slot_of[set.fluid[i] as usize] as usize;
            let field = &mut s.fields[slot * len..];
            splat::<R>(field, base, p.u, p.w, rc, rc2, &kernel);
        }
    }
}

/// Width of the row loop's chunks.
const LANES: usize = 8;

/// Splats one particle of weight `w` at grid coordinates `u` into a block's field.
///
/// Every value is a function of the global grid index and the particle alone (never of the block),
/// so blocks that share a point compute it bit for bit alike; points beyond R add exactly zero.
#[inline(always)]
fn splat<R: Rows>(
    field: &mut [f32],
    base: [i64; 3],
    u: [f32; 3],
    w: f32,
    rc: f32,
    rc2: f32,
    k: &Kernel,
) {
    let lo = |a: usize| (ffloor(u[a] - rc) - base[a]).max(0) as usize;
    let hi = |a: usize| (ffloor(u[a] + rc) + 2 - base[a]).clamp(0, N as i64) as usize;
    let (x0, x1, y0, y1, z0, z1) = (lo(0), hi(0), lo(1), hi(1), lo(2), hi(2));
    if x0 >= x1 || y0 >= y1 || z0 >= z1 {
        return;
    }
    let inv = k.inv_r2();
    // dx²/R² along the particle's row, shared by all its rows, padded to whole lanes with values
    // beyond the kernel (they add exactly zero).
    let mut dx2 = [2f32; N + LANES];
    let gx0 = (base[0] + x0 as i64) as i32;
    for (j, d) in dx2[..x1 - x0].iter_mut().enumerate() {
        let dx = (gx0 + j as i32) as f32 - u[0];
        *d = dx * dx * inv;
    }
    let padded = (x1 - x0).div_ceil(LANES) * LANES;
    let dx2 = &dx2[..padded];
    for z in z0..z1 {
        let dz = (base[2] + z as i64) as f32 - u[2];
        let dz2 = dz * dz;
        if dz2 >= rc2 {
            continue;
        }
        for y in y0..y1 {
            let dy = (base[1] + y as i64) as f32 - u[1];
            let dyz2 = dy * dy + dz2;
            if dyz2 >= rc2 {
                continue;
            }
            let a = 1.0 - dyz2 * inv;
            let row = at(x0, y, z);
            R::add(&mut field[row..row + padded], dx2, a, w);
        }
    }
}

/// Welds the blocks' vertices into one indexed mesh (block order, then local order).
fn weld(outs: Vec<BlockOut>) -> Extracted {
    let mut index: KeyMap<u32> = KeyMap::default();
    index.reserve(outs.len());
    let mut offsets = Vec::with_capacity(outs.len() + 1);
    let mut total = 0u32;
    for (i, o) in outs.iter().enumerate() {
        index.insert(o.key, i as u32);
        offsets.push(total);
        total += o.positions.len() as u32;
    }
    let resolved: Vec<(Vec<[u32; 3]>, Vec<FaceSides>)> = outs
        .par_iter()
        .enumerate()
        .map(|(bi, o)| {
            let [bx, by, bz] = unpack(o.key);
            let resolve = |v: u32| -> Option<u32> {
                if v & EXTERNAL == 0 {
                    return Some(offsets[bi] + v);
                }
                let (delta, id) = o.ext[(v & !EXTERNAL) as usize];
                let nk = pack(
                    bx + (delta & 1) as i64,
                    by + (delta >> 1 & 1) as i64,
                    bz + (delta >> 2 & 1) as i64,
                );
                let owner = *index.get(&nk)? as usize;
                let pos = outs[owner].edge_ids.binary_search(&id).ok()?;
                Some(offsets[owner] + pos as u32)
            };
            let mut tris = Vec::with_capacity(o.triangles.len());
            let mut sides = Vec::with_capacity(o.triangles.len());
            for (t, side) in o.triangles.iter().zip(&o.sides) {
                // Ownership guarantees every reference resolves; a miss would be a bug, and
                // dropping the face is kinder than a panic.
                let r = [resolve(t[0]), resolve(t[1]), resolve(t[2])];
                debug_assert!(r.iter().all(Option::is_some), "unresolved vertex");
                if let [Some(a), Some(b), Some(c)] = r {
                    tris.push([a, b, c]);
                    sides.push(*side);
                }
            }
            (tris, sides)
        })
        .collect();
    let mut mesh = Mesh::default();
    let mut pinned = Vec::with_capacity(total as usize);
    mesh.positions.reserve(total as usize);
    mesh.normals.reserve(total as usize);
    for o in &outs {
        mesh.positions.extend_from_slice(&o.positions);
        mesh.normals.extend_from_slice(&o.normals);
        pinned.extend_from_slice(&o.pinned);
    }
    drop(outs);
    let ntri: usize = resolved.iter().map(|r| r.0.len()).sum();
    mesh.triangles.reserve(ntri);
    mesh.sides.reserve(ntri);
    for (t, s) in resolved {
        mesh.triangles.extend(t);
        mesh.sides.extend(s);
    }
    Extracted { mesh, pinned }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One particle of fluid 0 at `p`, spacing 1 cm, cells of 5 mm, kernel radius 2 cm.
    fn one_particle(p: Vec3) -> ParticleSet {
        let mut params = MeshParams::new(0.005, 0.02).with_spacings(vec![0.01]);
        params.anisotropic = false;
        ParticleSet::build(&[p], &[0], &params, &Clip::new(&[], None)).expect("a small grid")
    }

    fn empty_block() -> BlockOut {
        BlockOut {
            key: 0,
            edge_ids: Vec::new(),
            positions: Vec::new(),
            normals: Vec::new(),
            pinned: Vec::new(),
            triangles: Vec::new(),
            sides: Vec::new(),
            ext: Vec::new(),
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx2_ellipse_rows_are_the_scalar_rows_bit_for_bit() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            return;
        }
        let mut rng = liquidsim_scene::rng::Rng::new(9);
        for _ in 0..2000 {
            let form = anisotropic::RowForm {
                c0: rng.range_f32(-40.0, 40.0),
                k: rng.range_f32(0.0, 1.0),
                lin: rng.range_f32(-0.5, 0.5),
                mxx: rng.range_f32(0.001, 0.3),
                w: rng.range_f32(0.1, 3.0),
            };
            let count = (rng.range_f32(1.0, 30.0) as usize).min(29);
            let gx0 = rng.range_f32(-40.0, 40.0) as i32;
            let start: Vec<f32> = (0..40).map(|_| rng.range_f32(0.0, 2.0)).collect();
            let mut a = start.clone();
            let mut b = start.clone();
            form.add_scalar(&mut a, count, gx0);
            // SAFETY: the CPU has AVX2, checked above; 40 ≥ 29 rounded up to whole lanes.
            unsafe { avx2_ellipse_row(&mut b, count, gx0, &form) };
            let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&a), bits(&b), "{form:?} {count} {gx0}");
        }
    }

    #[test]
    fn fill_splats_the_fluids_that_reach_the_block_and_no_other() {
        let set = one_particle(Vec3::splat(0.1));
        let mut s = Scratch::new(set.fluid_count);
        // A block far from the particle gathers nothing.
        assert_eq!(fill(&set, [1 << 18; 3], &mut s), None);
        let len = N * N * N;
        let mut reached = 0;
        for key in candidate_blocks(&set) {
            let base = unpack(key).map(|b| b * BLOCK as i64 - 1);
            let Some(present) = fill(&set, base, &mut s) else {
                continue;
            };
            assert_eq!(present, vec![0]);
            let field = &s.fields[..len];
            assert!(field.iter().all(|&v| v >= 0.0));
            // The field peaks at the grid point nearest the particle, inside the kernel radius.
            let (i, &peak) = field
                .iter()
                .enumerate()
                .max_by(|a, b| a.1.total_cmp(b.1))
                .expect("a field");
            if peak > 0.0 {
                reached += 1;
                let (x, y, z) = (i % N, i / N % N, i / (N * N));
                let g = [base[0] + x as i64, base[1] + y as i64, base[2] + z as i64];
                let d = (set.world(g).as_vec3() - Vec3::splat(0.1))
                    .abs()
                    .max_element();
                assert!(d <= 0.5 * 0.005 + 1e-6, "peak {d} m from the particle");
            }
            // The slot table is left clean for the next block.
            assert_eq!(s.slot_of[0], u16::MAX);
        }
        assert!(reached >= 1);
    }

    #[test]
    fn label_takes_the_largest_fluid_where_the_occupancy_passes_iso_and_the_wall_allows() {
        let set = one_particle(Vec3::splat(0.1));
        let mut s = Scratch::new(set.fluid_count.max(2));
        let len = N * N * N;
        s.fields = vec![0.0; 2 * len + LANES];
        let (a, b, c, d) = (at(3, 3, 3), at(4, 3, 3), at(5, 3, 3), at(6, 3, 3));
        s.fields[a] = 1.0; // fluid slot 0 alone
        s.fields[len + b] = 1.0; // slot 1 alone
        (s.fields[c], s.fields[len + c]) = (0.4, 0.5); // both, slot 1 larger, Φ = 0.9
        (s.fields[d], s.fields[len + d]) = (0.3, 0.2); // Φ = 0.5 below iso
        for i in 0..len {
            s.total[i] = s.fields[i] + s.fields[len + i];
        }
        label(&mut s, 2, 0.6, false);
        assert_eq!(
            [s.labels[a], s.labels[b], s.labels[c], s.labels[d]],
            [1, 2, 2, 0]
        );
        assert_eq!(s.labels.iter().filter(|&&l| l != 0).count(), 3);
        // A wall through point a (clip ≤ 0) takes it out.
        s.clip.fill(1.0);
        s.clip[a] = -0.1;
        label(&mut s, 2, 0.6, true);
        assert_eq!([s.labels[a], s.labels[b], s.labels[c]], [0, 2, 2]);
    }

    #[test]
    fn one_point_inside_triangulates_as_a_closed_octahedron_around_it() {
        let set = one_particle(Vec3::splat(0.1));
        let len = N * N * N;
        let mut labels = vec![0u16; len];
        let mut total = vec![0f32; len];
        let p = at(5, 5, 5);
        labels[p] = 1;
        total[p] = 1.0;
        let clipv = vec![1f32; len];
        let surface = Surface {
            labels: &labels,
            total: &total,
            fields: &total,
            clipv: &clipv,
            iso: 0.5,
            clipped: false,
            aniso: false,
            row_label: row_labels(&labels),
        };
        let base = [0i64; 3];
        let mut edge_vertex = vec![NONE; BLOCK * BLOCK * BLOCK * 3];
        let mut out = empty_block();
        surface.vertices(&set, base, &mut edge_vertex, &mut out);
        surface.triangles(&[0], &edge_vertex, &mut out);
        // Six vertices half way along the point's six edges, eight triangles, one per cell.
        assert_eq!(out.positions.len(), 6);
        let centre = set.world([5, 5, 5]).as_vec3();
        for v in &out.positions {
            let d = (*v - centre).length();
            assert!((d - 0.5 * set.h as f32).abs() < 1e-5, "{d}");
        }
        assert_eq!(out.triangles.len(), 8);
        assert!(out.ext.is_empty());
        for s in &out.sides {
            assert_eq!((s.back, s.front), (Medium::fluid(0), Medium::AIR));
        }
        // Closed: every edge of the octahedron in exactly two triangles, in opposite directions.
        let mut edges = std::collections::BTreeMap::new();
        for t in &out.triangles {
            for k in 0..3 {
                *edges.entry((t[k], t[(k + 1) % 3])).or_insert(0) += 1;
            }
        }
        assert_eq!(edges.len(), 24);
        for (&(a, b), &n) in &edges {
            assert_eq!(n, 1);
            assert_eq!(edges.get(&(b, a)), Some(&1));
        }
        // Outward: every face normal points away from the point inside.
        for t in &out.triangles {
            let [a, b, c] = t.map(|i| out.positions[i as usize]);
            let n = (b - a).cross(c - a);
            assert!(n.dot((a + b + c) / 3.0 - centre) > 0.0);
        }
    }
}
