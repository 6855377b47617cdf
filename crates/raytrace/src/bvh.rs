//! A bounding volume hierarchy: built top-down with the binned surface area heuristic (Wald 2007,
//! 16 bins along the axis of largest centroid extent), primitive records partitioned in place so
//! every pass streams through memory, subtrees built in parallel with rayon, then written once,
//! depth first, into one array of 32-byte nodes (left child next to its parent). For traversal the tree is collapsed
//! into 128-byte four-wide nodes (each binary node with its grandchildren) that hold up to four
//! children's boxes in SIMD lanes, so two cache lines and one pass of four-wide slab arithmetic
//! decide all four and a ray waits on half as many dependent loads; the hit lanes come out of one
//! compare as a bit mask, leaves are tested as soon as their box is hit, and the hit interior
//! children are prefetched and visited nearest first.
//!
//! The hierarchy knows only primitive bounds; the caller supplies the primitive test, so the same
//! code serves the liquid's triangles and (in scenes with many) the analytic solids.

use std::mem::MaybeUninit;

use glam::{UVec4, Vec3, Vec3A, Vec4};

use crate::geometry::Ray;

/// An interior node repacked for traversal: the boxes of up to four children (the binary tree's
/// grandchildren, collapsed), lane-wise per axis, and what each child is. Halving the depth halves
/// the dependent memory loads a ray waits on.
#[derive(Debug, Clone, Copy)]
#[repr(C, align(64))]
pub struct PackedNode {
    min_x: Vec4,
    min_y: Vec4,
    min_z: Vec4,
    max_x: Vec4,
    max_y: Vec4,
    max_z: Vec4,
    /// Per child: first primitive slot (leaf) or packed node index (interior).
    child: [u32; 4],
    /// Per child: number of primitives (leaf), 0 (interior) or [`EMPTY`] (no child).
    count: [u32; 4],
}

/// Marks an unused child lane of a [`PackedNode`].
const EMPTY: u32 = u32::MAX;

/// One flattened node.
#[derive(Debug, Clone, Copy)]
#[repr(C, align(32))]
pub struct Node {
    /// Lower corner of the node's box.
    pub min: [f32; 3],
    /// Leaf: index of the first primitive slot; interior: index of the right child.
    pub index: u32,
    /// Upper corner.
    pub max: [f32; 3],
    /// Leaf: number of primitives (> 0); interior: 0.
    pub count: u32,
}

/// A built hierarchy: nodes and the primitive order of the leaves.
#[derive(Debug, Clone, Default)]
pub struct Bvh {
    /// Nodes, root first.
    pub nodes: Vec<Node>,
    /// Primitive ids in leaf order: leaf slot `i` holds primitive `order[i]`.
    pub order: Vec<u32>,
    /// The interior nodes repacked for traversal (empty when the root is a leaf).
    pub packed: Vec<PackedNode>,
}

fn pack(nodes: &[Node]) -> Vec<PackedNode> {
    let mut out = Vec::with_capacity(nodes.len() / 3 + 1);
    if nodes.first().is_none_or(|n| n.count > 0) {
        return out;
    }
    fn rec(nodes: &[Node], i: usize, out: &mut Vec<PackedNode>) -> u32 {
        let me = out.len();
        let n = &nodes[i];
        // The children, interior ones replaced by their own two children (left before right,
        // so the lanes keep the binary tree's order).
        let mut kids = [0usize; 4];
        let mut k = 0;
        for c in [i + 1, n.index as usize] {
            if nodes[c].count > 0 {
                kids[k] = c;
                k += 1;
            } else {
                kids[k] = c + 1;
                kids[k + 1] = nodes[c].index as usize;
                k += 2;
            }
        }
        let inf = f32::INFINITY;
        let mut p = PackedNode {
            min_x: Vec4::splat(inf),
            min_y: Vec4::splat(inf),
            min_z: Vec4::splat(inf),
            max_x: Vec4::splat(-inf),
            max_y: Vec4::splat(-inf),
            max_z: Vec4::splat(-inf),
            child: [0; 4],
            count: [EMPTY; 4],
        };
        for (lane, &c) in kids[..k].iter().enumerate() {
            let b = &nodes[c];
            p.min_x[lane] = b.min[0];
            p.min_y[lane] = b.min[1];
            p.min_z[lane] = b.min[2];
            p.max_x[lane] = b.max[0];
            p.max_y[lane] = b.max[1];
            p.max_z[lane] = b.max[2];
            p.count[lane] = b.count;
        }
        out.push(p);
        for (lane, &c) in kids[..k].iter().enumerate() {
            let child = if nodes[c].count > 0 {
                nodes[c].index
            } else {
                rec(nodes, c, out)
            };
            out[me].child[lane] = child;
        }
        me as u32
    }
    rec(nodes, 0, &mut out);
    out
}

const BINS: usize = 16;
const MAX_LEAF: usize = 8;
const TRAVERSAL_COST: f32 = 1.0;
const INTERSECT_COST: f32 = 1.0;
const PARALLEL_THRESHOLD: usize = 8192;
const STACK: usize = 64;

#[derive(Clone, Copy)]
struct Bounds {
    min: Vec3A,
    max: Vec3A,
}

impl Bounds {
    const EMPTY: Bounds = Bounds {
        min: Vec3A::splat(f32::INFINITY),
        max: Vec3A::splat(f32::NEG_INFINITY),
    };
    #[inline]
    fn grow(&mut self, o: &Bounds) {
        self.min = self.min.min(o.min);
        self.max = self.max.max(o.max);
    }
    #[inline]
    fn grow_point(&mut self, p: Vec3A) {
        self.min = self.min.min(p);
        self.max = self.max.max(p);
    }
    #[inline]
    fn half_area(&self) -> f32 {
        let d = (self.max - self.min).max(Vec3A::ZERO);
        d.x * d.y + d.y * d.z + d.z * d.x
    }
}

/// A primitive's box and id, partitioned in place during the build so every pass streams
/// through memory instead of gathering through an index array. Boxes are held four-wide
/// (`Vec3A`) so each min, max and centroid is one SIMD operation.
#[derive(Clone, Copy)]
struct PrimRef {
    min: Vec3A,
    max: Vec3A,
    id: u32,
}

impl PrimRef {
    #[inline(always)]
    fn centroid2(&self) -> Vec3A {
        self.min + self.max
    }
}

impl Bvh {
    /// Builds the hierarchy over primitives given by their box corners `(min, max)`.
    pub fn build(prim_bounds: &[(Vec3, Vec3)]) -> Bvh {
        if prim_bounds.is_empty() {
            return Bvh::default();
        }
        use rayon::prelude::*;
        let mut refs: Vec<PrimRef> = prim_bounds
            .par_iter()
            .enumerate()
            .map(|(i, &(min, max))| PrimRef {
                min: min.into(),
                max: max.into(),
                id: i as u32,
            })
            .collect();
        let built = build_parallel(&mut refs, 0);
        let zero = Node {
            min: [0.0; 3],
            index: 0,
            max: [0.0; 3],
            count: 0,
        };
        let mut nodes = vec![zero; built.len()];
        built.write(&mut nodes, 0);
        let order = refs.par_iter().map(|r| r.id).collect();
        let packed = pack(&nodes);
        Bvh {
            nodes,
            order,
            packed,
        }
    }

    /// Closest hit along `ray` in `(t_min, t_max)`: `prim(slot, t_max)` tests the primitive in leaf
    /// slot `slot` and returns its hit parameter if nearer than `t_max`; the nearest is kept.
    /// Returns the slot and parameter.
    #[inline]
    pub fn closest<F>(
        &self,
        ray: &Ray,
        t_min: f32,
        mut t_max: f32,
        mut prim: F,
    ) -> Option<(u32, f32)>
    where
        F: FnMut(u32, f32) -> Option<f32>,
    {
        let root = self.nodes.first()?;
        let mut best: Option<(u32, f32)> = None;
        if self.packed.is_empty() {
            // The root is a leaf.
            let inv = ray.inv_dir;
            box_entry(root, inv, ray.origin * inv, t_min, t_max)?;
            for slot in root.index..root.index + root.count {
                if let Some(t) = prim(slot, t_max) {
                    t_max = t;
                    best = Some((slot, t));
                }
            }
            return best;
        }
        // Most rays of a scene pass far from its liquid: one box test turns them away before the
        // four-wide root is loaded.
        box_entry(root, ray.inv_dir, ray.origin * ray.inv_dir, t_min, t_max)?;
        let (ox, oy, oz) = (
            Vec4::splat(ray.origin.x),
            Vec4::splat(ray.origin.y),
            Vec4::splat(ray.origin.z),
        );
        let (ix, iy, iz) = (
            Vec4::splat(ray.inv_dir.x),
            Vec4::splat(ray.inv_dir.y),
            Vec4::splat(ray.inv_dir.z),
        );
        let packed = &self.packed[..];
        // Left uninitialised: zeroing it would cost more than a short ray's whole traversal.
        let mut stack = [MaybeUninit::<(u32, f32)>::uninit(); STACK];
        let mut sp = 0usize;
        let mut index = 0u32;
        let empty = UVec4::splat(EMPTY);
        loop {
            let n = &packed[index as usize];
            let (x0, x1) = ((n.min_x - ox) * ix, (n.max_x - ox) * ix);
            let (y0, y1) = ((n.min_y - oy) * iy, (n.max_y - oy) * iy);
            let (z0, z1) = ((n.min_z - oz) * iz, (n.max_z - oz) * iz);
            let near = x0
                .min(x1)
                .max(y0.min(y1))
                .max(z0.min(z1))
                .max(Vec4::splat(t_min));
            let far = x0
                .max(x1)
                .min(y0.max(y1))
                .min(z0.max(z1))
                .min(Vec4::splat(t_max));
            let mut hits =
                near.cmple(far).bitmask() & UVec4::from_array(n.count).cmpne(empty).bitmask();
            let near = near.to_array();
            // Leaf children are tested at once; interior ones are gathered, and their nodes
            // fetched, to be visited nearest first.
            let mut inner = [(0u32, 0.0f32); 4];
            let mut m = 0usize;
            while hits != 0 {
                let lane = hits.trailing_zeros() as usize;
                hits &= hits - 1;
                let count = n.count[lane];
                let first = n.child[lane];
                if count == 0 {
                    prefetch(packed.as_ptr().wrapping_add(first as usize));
                    inner[m] = (first, near[lane]);
                    m += 1;
                } else if near[lane] <= t_max {
                    for slot in first..first + count {
                        if let Some(t) = prim(slot, t_max) {
                            t_max = t;
                            best = Some((slot, t));
                        }
                    }
                }
            }
            // Farthest first onto the stack (insertion sort of at most four), the nearest
            // walked next.
            for i in 1..m {
                let x = inner[i];
                let mut j = i;
                while j > 0 && inner[j - 1].1 < x.1 {
                    inner[j] = inner[j - 1];
                    j -= 1;
                }
                inner[j] = x;
            }
            for &(child, t_near) in &inner[..m] {
                if t_near <= t_max && sp < STACK {
                    stack[sp] = MaybeUninit::new((child, t_near));
                    sp += 1;
                }
            }
            loop {
                if sp == 0 {
                    return best;
                }
                sp -= 1;
                // SAFETY: every entry below `sp` was written when `sp` moved past it.
                let (cand, t_near) = unsafe { stack[sp].assume_init() };
                if t_near <= t_max {
                    index = cand;
                    break;
                }
            }
        }
    }

    /// Depth of the tree (1 for a single leaf); for tests and statistics.
    pub fn depth(&self) -> usize {
        fn rec(nodes: &[Node], i: usize) -> usize {
            let n = &nodes[i];
            if n.count > 0 {
                1
            } else {
                1 + rec(nodes, i + 1).max(rec(nodes, n.index as usize))
            }
        }
        if self.nodes.is_empty() {
            0
        } else {
            rec(&self.nodes, 0)
        }
    }
}

/// Hints the cache to load the line at `p` (no effect where there is no prefetch instruction).
#[inline(always)]
fn prefetch<T>(p: *const T) {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: a prefetch never faults and changes no state visible to the program, whatever the
    // address.
    unsafe {
        use std::arch::x86_64::{_MM_HINT_T0, _mm_prefetch};
        _mm_prefetch::<_MM_HINT_T0>(p.cast::<i8>());
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = p;
}

#[inline(always)]
fn box_entry(node: &Node, inv: Vec3, oinv: Vec3, t_min: f32, t_max: f32) -> Option<f32> {
    let min = Vec3::from_array(node.min);
    let max = Vec3::from_array(node.max);
    let t0 = min * inv - oinv;
    let t1 = max * inv - oinv;
    let near = t0.min(t1).max_element().max(t_min);
    let far = t0.max(t1).min_element().min(t_max);
    (near <= far).then_some(near)
}

fn node_of(b: &Bounds, index: u32, count: u32) -> Node {
    Node {
        min: b.min.to_array(),
        index,
        max: b.max.to_array(),
        count,
    }
}

/// A subtree under construction: built serially into one array (indices relative to its first
/// node), or a root whose two halves were built on different threads. Written out once at the
/// end, so no level of the parallel recursion copies its subtrees' nodes into a new array.
enum Built {
    Flat(Vec<Node>),
    Split(Node, Box<(Built, Built)>, usize),
}

impl Built {
    fn len(&self) -> usize {
        match self {
            Built::Flat(v) => v.len(),
            Built::Split(_, _, len) => *len,
        }
    }

    /// Writes the subtree into `out` (exactly its length), its first node at index `base`.
    fn write(&self, out: &mut [Node], base: u32) {
        match self {
            Built::Flat(v) => {
                for (o, n) in out.iter_mut().zip(v) {
                    *o = *n;
                    if n.count == 0 {
                        o.index += base;
                    }
                }
            }
            Built::Split(node, halves, _) => {
                let (left, right) = &**halves;
                let (head, rest) = out.split_at_mut(1);
                let (lo, ro) = rest.split_at_mut(left.len());
                let right_base = base + 1 + left.len() as u32;
                head[0] = Node {
                    index: right_base,
                    count: 0,
                    ..*node
                };
                rayon::join(|| left.write(lo, base + 1), || right.write(ro, right_base));
            }
        }
    }
}

/// Builds the subtree over `prims` (occupying leaf slots from `offset`), splitting the work
/// between threads while it is large.
fn build_parallel(prims: &mut [PrimRef], offset: usize) -> Built {
    let n = prims.len();
    if n < PARALLEL_THRESHOLD {
        // A binary tree over n primitives has fewer than 2n nodes: no reallocation.
        let mut nodes = Vec::with_capacity(2 * n);
        build_into(prims, offset, &mut nodes);
        return Built::Flat(nodes);
    }
    let (node, mid) = split_node(prims, offset);
    let Some(mid) = mid else {
        return Built::Flat(vec![node]);
    };
    let (left, right) = prims.split_at_mut(mid);
    let halves = rayon::join(
        || build_parallel(left, offset),
        || build_parallel(right, offset + mid),
    );
    let len = 1 + halves.0.len() + halves.1.len();
    Built::Split(node, Box::new(halves), len)
}

/// The node over `prims` (occupying leaf slots from `offset`) and, unless it stays a leaf, the
/// point where its primitives were partitioned into two children.
fn split_node(prims: &mut [PrimRef], offset: usize) -> (Node, Option<usize>) {
    let mut bounds = Bounds::EMPTY;
    let mut cbounds = Bounds::EMPTY;
    for p in prims.iter() {
        bounds.min = bounds.min.min(p.min);
        bounds.max = bounds.max.max(p.max);
        cbounds.grow_point(p.centroid2());
    }
    let n = prims.len();
    let leaf = node_of(&bounds, offset as u32, n as u32);
    if n <= 2 {
        return (leaf, None);
    }
    let mid = match find_split(prims, &bounds, &cbounds) {
        Some((axis, pos, cost)) => {
            if n <= MAX_LEAF && INTERSECT_COST * n as f32 <= cost {
                return (leaf, None);
            }
            let lo = cbounds.min[axis];
            let scale = BINS as f32 / (cbounds.max[axis] - lo);
            partition(prims, |p| bin_of(p.centroid2()[axis], lo, scale) < pos)
        }
        None => {
            if n <= MAX_LEAF {
                return (leaf, None);
            }
            n / 2
        }
    };
    let mid = if mid == 0 || mid == n { n / 2 } else { mid };
    (leaf, Some(mid))
}

/// Builds the subtree over `prims` serially, appending its nodes (depth first, left child next
/// to its parent) to `nodes`.
fn build_into(prims: &mut [PrimRef], offset: usize, nodes: &mut Vec<Node>) {
    let (node, mid) = split_node(prims, offset);
    let me = nodes.len();
    nodes.push(node);
    let Some(mid) = mid else {
        return;
    };
    let (left, right) = prims.split_at_mut(mid);
    build_into(left, offset, nodes);
    let right_index = nodes.len() as u32;
    build_into(right, offset + mid, nodes);
    nodes[me].index = right_index;
    nodes[me].count = 0;
}

#[inline(always)]
fn bin_of(c: f32, lo: f32, scale: f32) -> usize {
    (((c - lo) * scale) as usize).min(BINS - 1)
}

/// Best binned SAH split along the axis of largest centroid extent (centroids doubled, as
/// `min + max`): axis, first bin of the right side, and its cost.
fn find_split(prims: &[PrimRef], bounds: &Bounds, cbounds: &Bounds) -> Option<(usize, usize, f32)> {
    let extent = cbounds.max - cbounds.min;
    let axis = if extent.x >= extent.y && extent.x >= extent.z {
        0
    } else if extent.y >= extent.z {
        1
    } else {
        2
    };
    if extent[axis] <= 0.0 {
        return None;
    }
    let lo = cbounds.min[axis];
    let scale = BINS as f32 / extent[axis];
    let mut bins = [Bounds::EMPTY; BINS];
    let mut counts = [0u32; BINS];
    for p in prims {
        let i = bin_of(p.centroid2()[axis], lo, scale);
        bins[i].min = bins[i].min.min(p.min);
        bins[i].max = bins[i].max.max(p.max);
        counts[i] += 1;
    }
    let parent_area = bounds.half_area().max(1e-30);
    let mut right_area = [0.0f32; BINS];
    let mut right_count = [0u32; BINS];
    let mut acc = Bounds::EMPTY;
    let mut cnt = 0;
    for i in (1..BINS).rev() {
        acc.grow(&bins[i]);
        cnt += counts[i];
        right_area[i] = acc.half_area();
        right_count[i] = cnt;
    }
    let mut best: Option<(usize, usize, f32)> = None;
    let mut acc = Bounds::EMPTY;
    let mut cnt = 0;
    for i in 1..BINS {
        acc.grow(&bins[i - 1]);
        cnt += counts[i - 1];
        if cnt == 0 || right_count[i] == 0 {
            continue;
        }
        let cost = TRAVERSAL_COST
            + INTERSECT_COST
                * (acc.half_area() * cnt as f32 + right_area[i] * right_count[i] as f32)
                / parent_area;
        if best.is_none_or(|(_, _, c)| cost < c) {
            best = Some((axis, i, cost));
        }
    }
    best
}

fn partition(prims: &mut [PrimRef], pred: impl Fn(&PrimRef) -> bool) -> usize {
    let mut i = 0;
    let mut j = prims.len();
    while i < j {
        if pred(&prims[i]) {
            i += 1;
        } else {
            j -= 1;
            prims.swap(i, j);
        }
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::TriAccel;
    use liquidsim_scene::rng::Rng;

    #[test]
    fn closest_hit_matches_brute_force() {
        let mut rng = Rng::new(3);
        let mut tris = Vec::new();
        for _ in 0..3000 {
            let c = Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) * 4.0;
            let d = |r: &mut Rng| Vec3::new(r.next_f32(), r.next_f32(), r.next_f32()) * 0.2 - 0.1;
            tris.push(TriAccel::new(
                c + d(&mut rng),
                c + d(&mut rng),
                c + d(&mut rng),
            ));
        }
        let bounds: Vec<(Vec3, Vec3)> = tris
            .iter()
            .map(|t| {
                let (a, b, c) = (t.v0, t.v0 + t.e1, t.v0 + t.e2);
                (a.min(b).min(c), a.max(b).max(c))
            })
            .collect();
        let bvh = Bvh::build(&bounds);
        let mut sorted = bvh.order.clone();
        sorted.sort_unstable();
        assert!(sorted.iter().enumerate().all(|(i, &p)| i as u32 == p));
        assert!(bvh.depth() < 40);
        for _ in 0..2000 {
            let o = Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) * 6.0 - 1.0;
            let d = (Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) - 0.5).normalize();
            let ray = Ray::new(o, d);
            let brute = tris
                .iter()
                .enumerate()
                .filter_map(|(i, t)| t.intersect(&ray, 0.0, 100.0).map(|h| (i as u32, h.0)))
                .min_by(|a, b| a.1.total_cmp(&b.1));
            let fast = bvh
                .closest(&ray, 0.0, 100.0, |slot, tmax| {
                    tris[bvh.order[slot as usize] as usize]
                        .intersect(&ray, 0.0, tmax)
                        .map(|h| h.0)
                })
                .map(|(slot, t)| (bvh.order[slot as usize], t));
            assert_eq!(brute.map(|b| b.0), fast.map(|f| f.0));
        }
    }
}
