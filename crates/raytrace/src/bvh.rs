//! A bounding volume hierarchy: built top-down with the binned surface area heuristic (Wald 2007,
//! 16 bins on every axis), subtrees built in parallel with rayon, then flattened depth first into
//! 32-byte nodes (left child next to its parent, the right child's index stored). Traversal tests
//! both children with the precomputed reciprocal direction and descends into the nearer first.
//!
//! The hierarchy knows only primitive bounds; the caller supplies the primitive test, so one tree
//! serves the liquid's triangles and the scene's analytic solids alike.

use glam::Vec3;

use crate::geometry::Ray;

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
}

const BINS: usize = 16;
const MAX_LEAF: usize = 8;
const TRAVERSAL_COST: f32 = 1.0;
const INTERSECT_COST: f32 = 1.0;
const PARALLEL_THRESHOLD: usize = 8192;
const STACK: usize = 64;

#[derive(Clone, Copy)]
struct Bounds {
    min: Vec3,
    max: Vec3,
}

impl Bounds {
    const EMPTY: Bounds = Bounds {
        min: Vec3::splat(f32::INFINITY),
        max: Vec3::splat(f32::NEG_INFINITY),
    };
    #[inline]
    fn grow(&mut self, o: &Bounds) {
        self.min = self.min.min(o.min);
        self.max = self.max.max(o.max);
    }
    #[inline]
    fn grow_point(&mut self, p: Vec3) {
        self.min = self.min.min(p);
        self.max = self.max.max(p);
    }
    #[inline]
    fn half_area(&self) -> f32 {
        let d = (self.max - self.min).max(Vec3::ZERO);
        d.x * d.y + d.y * d.z + d.z * d.x
    }
}

struct Input<'a> {
    bounds: &'a [Bounds],
    centroids: &'a [Vec3],
}

impl Bvh {
    /// Builds the hierarchy over primitives given by their box corners `(min, max)`.
    pub fn build(prim_bounds: &[(Vec3, Vec3)]) -> Bvh {
        if prim_bounds.is_empty() {
            return Bvh::default();
        }
        use rayon::prelude::*;
        let bounds: Vec<Bounds> = prim_bounds
            .par_iter()
            .map(|&(min, max)| Bounds { min, max })
            .collect();
        let centroids: Vec<Vec3> = bounds.par_iter().map(|b| 0.5 * (b.min + b.max)).collect();
        let mut order: Vec<u32> = (0..prim_bounds.len() as u32).collect();
        let input = Input {
            bounds: &bounds,
            centroids: &centroids,
        };
        let nodes = build_subtree(&input, &mut order, 0);
        Bvh { nodes, order }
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
        if self.nodes.is_empty() {
            return None;
        }
        let inv = ray.inv_dir;
        let oinv = ray.origin * inv;
        let mut best: Option<(u32, f32)> = None;
        let mut stack = [0u32; STACK];
        let mut sp = 0usize;
        let nodes = &self.nodes[..];
        let root = &nodes[0];
        box_entry(root, inv, oinv, t_min, t_max)?;
        let mut index = 0u32;
        loop {
            let node = &nodes[index as usize];
            if node.count > 0 {
                let first = node.index;
                for slot in first..first + node.count {
                    if let Some(t) = prim(slot, t_max) {
                        t_max = t;
                        best = Some((slot, t));
                    }
                }
            } else {
                let l = index + 1;
                let r = node.index;
                let tl = box_entry(&nodes[l as usize], inv, oinv, t_min, t_max);
                let tr = box_entry(&nodes[r as usize], inv, oinv, t_min, t_max);
                match (tl, tr) {
                    (Some(a), Some(b)) => {
                        let (near, far) = if a <= b { (l, r) } else { (r, l) };
                        if sp < STACK {
                            stack[sp] = far;
                            sp += 1;
                        }
                        index = near;
                        continue;
                    }
                    (Some(_), None) => {
                        index = l;
                        continue;
                    }
                    (None, Some(_)) => {
                        index = r;
                        continue;
                    }
                    (None, None) => {}
                }
            }
            // Pop the next node whose box the ray can still reach before t_max.
            loop {
                if sp == 0 {
                    return best;
                }
                sp -= 1;
                let cand = stack[sp];
                if box_entry(&nodes[cand as usize], inv, oinv, t_min, t_max).is_some() {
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

/// Builds the subtree over `prims` (a slice of `order` starting at slot `offset`), returning its
/// nodes with indices relative to the subtree's first node.
fn build_subtree(input: &Input, prims: &mut [u32], offset: usize) -> Vec<Node> {
    let mut nodes = Vec::with_capacity(2 * prims.len() / 3 + 1);
    build_into(input, prims, offset, &mut nodes);
    nodes
}

fn build_into(input: &Input, prims: &mut [u32], offset: usize, nodes: &mut Vec<Node>) {
    let mut bounds = Bounds::EMPTY;
    let mut cbounds = Bounds::EMPTY;
    for &p in prims.iter() {
        bounds.grow(&input.bounds[p as usize]);
        cbounds.grow_point(input.centroids[p as usize]);
    }
    let n = prims.len();
    let me = nodes.len();
    nodes.push(node_of(&bounds, offset as u32, n as u32));
    if n <= 2 {
        return;
    }
    let split = find_split(input, prims, &bounds, &cbounds);
    let mid = match split {
        Some((axis, pos, cost)) => {
            let leaf_cost = INTERSECT_COST * n as f32;
            if n <= MAX_LEAF && leaf_cost <= cost {
                return;
            }
            let lo = cbounds.min[axis];
            let scale = BINS as f32 / (cbounds.max[axis] - lo);
            partition(prims, |p| {
                bin_of(input.centroids[p as usize][axis], lo, scale) < pos
            })
        }
        None => {
            if n <= MAX_LEAF {
                return;
            }
            n / 2
        }
    };
    let mid = if mid == 0 || mid == n { n / 2 } else { mid };
    let (left, right) = prims.split_at_mut(mid);
    if n >= PARALLEL_THRESHOLD {
        let (ln, rn) = rayon::join(
            || build_subtree(input, left, offset),
            || build_subtree(input, right, offset + mid),
        );
        let base = nodes.len() as u32;
        let right_base = base + ln.len() as u32;
        append_shifted(nodes, &ln, base);
        append_shifted(nodes, &rn, right_base);
        nodes[me].index = right_base;
    } else {
        build_into(input, left, offset, nodes);
        let right_index = nodes.len() as u32;
        build_into(input, right, offset + mid, nodes);
        nodes[me].index = right_index;
    }
    nodes[me].count = 0;
}

fn append_shifted(nodes: &mut Vec<Node>, sub: &[Node], base: u32) {
    nodes.extend(sub.iter().map(|n| {
        let mut n = *n;
        if n.count == 0 {
            n.index += base;
        }
        n
    }));
}

#[inline]
fn bin_of(c: f32, lo: f32, scale: f32) -> usize {
    (((c - lo) * scale) as usize).min(BINS - 1)
}

/// Best binned SAH split: axis, first bin of the right side, and its cost.
fn find_split(
    input: &Input,
    prims: &[u32],
    bounds: &Bounds,
    cbounds: &Bounds,
) -> Option<(usize, usize, f32)> {
    let extent = cbounds.max - cbounds.min;
    let mut bins = [[Bounds::EMPTY; BINS]; 3];
    let mut counts = [[0u32; BINS]; 3];
    let lo = cbounds.min;
    let scale = Vec3::new(
        if extent.x > 0.0 {
            BINS as f32 / extent.x
        } else {
            0.0
        },
        if extent.y > 0.0 {
            BINS as f32 / extent.y
        } else {
            0.0
        },
        if extent.z > 0.0 {
            BINS as f32 / extent.z
        } else {
            0.0
        },
    );
    for &p in prims {
        let c = input.centroids[p as usize];
        let b = &input.bounds[p as usize];
        for axis in 0..3 {
            let i = bin_of(c[axis], lo[axis], scale[axis]);
            bins[axis][i].grow(b);
            counts[axis][i] += 1;
        }
    }
    let parent_area = bounds.half_area().max(1e-30);
    let mut best: Option<(usize, usize, f32)> = None;
    for axis in 0..3 {
        if extent[axis] <= 0.0 {
            continue;
        }
        // Sweep from the right to get the right-side areas and counts for every split.
        let mut right_area = [0.0f32; BINS];
        let mut right_count = [0u32; BINS];
        let mut acc = Bounds::EMPTY;
        let mut cnt = 0;
        for i in (1..BINS).rev() {
            acc.grow(&bins[axis][i]);
            cnt += counts[axis][i];
            right_area[i] = acc.half_area();
            right_count[i] = cnt;
        }
        let mut acc = Bounds::EMPTY;
        let mut cnt = 0;
        for i in 1..BINS {
            acc.grow(&bins[axis][i - 1]);
            cnt += counts[axis][i - 1];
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
    }
    best
}

fn partition(prims: &mut [u32], pred: impl Fn(u32) -> bool) -> usize {
    let mut i = 0;
    let mut j = prims.len();
    while i < j {
        if pred(prims[i]) {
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
