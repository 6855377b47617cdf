//! Fixed boundary particles (thesis Algorithm 2.1; `docs/solver.md` §8): solids are lined inside
//! with static particles on a regular lattice aligned with the surface, the first layer half a lattice
//! spacing below it (so a fluid lattice resting on the wall continues into the wall), ⌈2h/s_b⌉
//! layers deep. Each boundary particle has its own density — a static part from the other
//! boundary particles, precomputed here, plus its fluid neighbours each step — and its own
//! pressure; a fluid particle receives the symmetric pair displacement (§8.3). Once the
//! static densities are known, the particles deeper than [`KEEP_DEPTH_IN_H`]·h below every
//! surface are dropped: they only contributed to those densities (about 45 % of the walls'
//! particles in the bench dam break, the domain's edges and corners included).
//!
//! Lattice spacing, found by experiment (the thesis' test: a resting column, fluid number density
//! within h of a wall against the interior): the fluid spacing (s_b = s) gave the
//! same density at the wall as inside; the measured figures are in `docs/solver.md` §15.1.

use glam::{IVec3, Vec3, Vec3A};
use liquidsim_scene::limits::{self, MAX_LINING_POINTS, fit, lining_depth};
use liquidsim_scene::motion::Pose;
use liquidsim_scene::{Aabb, Scene, Shape, TriMesh};
use rayon::prelude::*;

use crate::grid::{Grid, cell_of};
use crate::kernels::NbrLists;
use crate::lanes::{Soa, SoaPtr};
use crate::plates::{Plate, Plates};

/// Default boundary lattice spacing as a fraction of the (smallest) fluid spacing.
pub const DEFAULT_BOUNDARY_SPACING: f32 = 1.0;

/// Boundary particles deeper than this many interaction radii below every surface are dropped
/// once their neighbours' static densities are known: fluid stays outside the solids (up to a
/// step's penetration before collisions, far less than the half h of margin).
pub const KEEP_DEPTH_IN_H: f32 = 1.5;

/// The owner of the boundary particles lining the domain walls (not a solid).
pub const WALLS: u32 = u32::MAX;

/// The boundary particles of a scene, sorted in their own grid (cell order), with what each
/// step computes for them.
#[derive(Debug, Default, Clone)]
pub(crate) struct Boundary {
    /// Positions in metres.
    pub pos: Vec<Vec3A>,
    /// Velocities in m/s: zero on fixed solids and the walls.
    pub vel: Vec<Vec3A>,
    /// The index of the solid each particle lines in the scene's `solids` ([`WALLS`] for the
    /// domain walls).
    pub owner: Vec<u32>,
    /// Density and near density from the other boundary particles (kernel units).
    pub static_rho: Vec<f32>,
    pub static_rho_near: Vec<f32>,
    /// `pos` as a structure of arrays.
    pub soa: Soa,
    pub grid: Grid,
    /// Each particle's pressure and near pressure at the current step (`docs/solver.md` §8.3).
    pub pressure: Vec<f32>,
    pub near_pressure: Vec<f32>,
    /// Each particle's mass: its nearest fluid's (kept only when fluids differ in mass).
    pub mass: Vec<f32>,
    /// The boundary cells the current step's fluid reaches.
    pub active: ActiveCells,
    /// The rest pose of every particle, when a solid lined with them moves.
    rest: Option<Box<RestPose>>,
    /// Per solid of the scene, whether it moves.
    moving: Vec<bool>,
}

/// Every boundary particle at its solid's rest pose, in one fixed order (the order the lining
/// sorted them in), and the current pose's positions and velocities in that order. Each step
/// writes the moving solids' particles here and sorts the whole set into the grid from this
/// order, so the boundary is a pure function of the time, however it was reached.
#[derive(Debug, Default, Clone)]
struct RestPose {
    rest: Vec<Vec3A>,
    owner: Vec<u32>,
    static_rho: Vec<f32>,
    static_rho_near: Vec<f32>,
    world: Vec<Vec3A>,
    vel: Vec<Vec3A>,
    coords: Vec<IVec3>,
    perm: Vec<u32>,
}

/// The boundary cells within one cell of fluid at the current step, and the fluid cells around
/// each.
#[derive(Debug, Default, Clone)]
pub(crate) struct ActiveCells {
    /// Per boundary cell, its place in `cells` (`u32::MAX` when not active).
    slot: Vec<u32>,
    /// The active boundary cells, in increasing order.
    pub cells: Vec<u32>,
    /// The fluid cells around active cell `cells[k]` are `fluid[fluid_start[k]..fluid_start[k +
    /// 1]]`, in (z, y, x) order.
    pub fluid_start: Vec<u32>,
    pub fluid: Vec<u32>,
}

impl ActiveCells {
    /// The boundary cells named in the fluid cells' neighbour lists `nbr` (cells of
    /// `fluid_grid`), and around each the fluid cells whose lists name it: the relation is
    /// symmetric, so these are gathered in cell order and put in (z, y, x) order, the order a
    /// search of the 3×3×3 cells around the boundary cell would find them in. `cursor` is
    /// scratch.
    pub fn gather(
        &mut self,
        boundary_cells: usize,
        nbr: &NbrLists,
        fluid_grid: &Grid,
        cursor: &mut Vec<u32>,
    ) {
        if self.slot.len() != boundary_cells {
            self.slot.clear();
            self.slot.resize(boundary_cells, u32::MAX);
        }
        self.cells.clear();
        for nc in nbr.iter() {
            for &b in nc.b {
                let slot = &mut self.slot[b as usize];
                if *slot == u32::MAX {
                    *slot = 0;
                    self.cells.push(b);
                }
            }
        }
        self.cells.sort_unstable();
        self.fluid_start.clear();
        self.fluid_start.resize(self.cells.len() + 1, 0);
        for (k, &b) in self.cells.iter().enumerate() {
            self.slot[b as usize] = k as u32;
        }
        for nc in nbr.iter() {
            for &b in nc.b {
                self.fluid_start[self.slot[b as usize] as usize + 1] += 1;
            }
        }
        for k in 0..self.cells.len() {
            self.fluid_start[k + 1] += self.fluid_start[k];
        }
        self.fluid
            .resize(self.fluid_start[self.cells.len()] as usize, 0);
        cursor.clear();
        cursor.extend_from_slice(&self.fluid_start[..self.cells.len()]);
        for (c, nc) in nbr.iter().enumerate() {
            for &b in nc.b {
                let at = &mut cursor[self.slot[b as usize] as usize];
                self.fluid[*at as usize] = c as u32;
                *at += 1;
            }
        }
        // Cell order is (z, y, x) order unless the hash wraps.
        let zyx = |&c: &u32| {
            let p = fluid_grid.cell_coord[c as usize];
            (p.z, p.y, p.x)
        };
        for w in self.fluid_start.windows(2) {
            let cells = &mut self.fluid[w[0] as usize..w[1] as usize];
            if !cells.is_sorted_by_key(zyx) {
                cells.sort_unstable_by_key(zyx);
            }
        }
    }

    /// Marks every boundary cell inactive again (after the step's boundary pass).
    pub fn release(&mut self) {
        for &b in &self.cells {
            self.slot[b as usize] = u32::MAX;
        }
    }
}

/// The lattice lining a half-space: its tangents, layer count and index ranges over `clip`.
struct HalfSpaceLattice {
    n: Vec3,
    t1: Vec3,
    t2: Vec3,
    layers: i32,
    a: (i64, i64),
    b: (i64, i64),
}

impl HalfSpaceLattice {
    fn new(point: Vec3, normal: Vec3, s: f32, depth: f32, clip: &Aabb) -> Option<Self> {
        let n = normal.normalize_or_zero();
        if n == Vec3::ZERO {
            return None;
        }
        let t1 = n.any_orthonormal_vector();
        let t2 = n.cross(t1);
        let (mut a0, mut a1, mut b0, mut b1) = (f32::MAX, f32::MIN, f32::MAX, f32::MIN);
        for c in 0..8 {
            let corner = box_corner(clip, c);
            let a = (corner - point).dot(t1);
            let b = (corner - point).dot(t2);
            a0 = a0.min(a);
            a1 = a1.max(a);
            b0 = b0.min(b);
            b1 = b1.max(b);
        }
        Some(HalfSpaceLattice {
            n,
            t1,
            t2,
            layers: (depth / s).ceil() as i32,
            a: ((a0 / s).floor() as i64, (a1 / s).ceil() as i64),
            b: ((b0 / s).floor() as i64, (b1 / s).ceil() as i64),
        })
    }
}

/// Corner `c` (0..8, bit k set: the max side on axis k) of box `b`.
pub(crate) fn box_corner(b: &Aabb, c: u32) -> Vec3 {
    b.corner(c)
}

/// The lattice lining a sphere or capsule: its anchor and index bounds (inclusive).
fn round_lattice(shape: &Shape, s: f32) -> Option<(Vec3, IVec3, IVec3)> {
    let b = shape.bounds()?;
    let anchor = match *shape {
        Shape::Sphere { center, .. } => center,
        Shape::Capsule { a, .. } => a,
        _ => b.min,
    };
    let lo = ((b.min - anchor) / s).floor().as_ivec3() - IVec3::ONE;
    let hi = ((b.max - anchor) / s).ceil().as_ivec3() + IVec3::ONE;
    Some((anchor, lo, hi))
}

/// How deep `p` lies inside `shape` (negative outside): minus the signed distance, found without
/// a search of a mesh's triangles when `p` lies outside its bounds.
fn depth_inside(shape: &Shape, p: Vec3) -> f32 {
    match shape {
        Shape::Mesh(m) if !m.bounds().contains(p) => -m.bounds().signed_distance(p),
        _ => -shape.signed_distance(p),
    }
}

/// Lattice points [`line_shape`] visits for `shape` (each is tested against the surface).
fn lining_points(shape: &Shape, s: f32, depth: f32, clip: &Aabb) -> f64 {
    let cells = |len: f32| fit(len, s).0 as f64;
    match *shape {
        Shape::Box { min, max } => {
            let size = max - min;
            cells(size.x) * cells(size.y) * cells(size.z)
        }
        Shape::HalfSpace { point, normal } => HalfSpaceLattice::new(point, normal, s, depth, clip)
            .map_or(0.0, |l| {
                l.layers.max(0) as f64 * (l.a.1 - l.a.0 + 1) as f64 * (l.b.1 - l.b.0 + 1) as f64
            }),
        Shape::Plate {
            u, v, thickness, ..
        } => cells(2.0 * u.length()) * cells(2.0 * v.length()) * cells(thickness.max(1e-6)),
        Shape::Sphere { .. } | Shape::Capsule { .. } => {
            round_lattice(shape, s).map_or(0.0, |(_, lo, hi)| {
                let c = (hi - lo + IVec3::ONE).as_dvec3();
                c.x * c.y * c.z
            })
        }
        // The blocks along the surface: its area times a slab of the depth and two blocks.
        Shape::Mesh(_) => shape.trimesh().map_or(0.0, |m| {
            let block = mesh_block(s, depth) as f64 * s as f64;
            let slab = m.area() * (depth as f64 + 2.0 * block) / (s as f64).powi(3);
            let b = m.bounds().size().as_dvec3() / s as f64 + 1.0;
            slab.min(b.x * b.y * b.z)
        }),
    }
}

/// The lattice points of a mesh's lining that lie closer than this many spacings below the
/// surface are left out. With none left out, a fluid lattice meeting a tilted face has pairs
/// closer than a spacing across it and reads 3 % dense there; 0.05 s brings faces, edges and
/// corners of a cube at any tilt within 2 % of the interior (`docs/solver.md`, mesh solids).
pub const MESH_LINING_GAP: f32 = 0.05;

/// Lattice points along a block edge of a mesh's lining: the lining depth.
fn mesh_block(s: f32, depth: f32) -> i32 {
    ((depth / s).ceil() as i32).max(1)
}

/// Lattice points lining a mesh solid, inside it, to `depth` below the surface, limited to
/// `clip`: the rule of the round shapes (a lattice of spacing `s`, here anchored half a spacing
/// inside the mesh's lower corner, keeping the points within `depth` below the surface). Only the
/// blocks of `depth` edge that a triangle's box grown by `depth` touches are visited, so the work
/// follows the surface, not the volume.
fn line_mesh(mesh: &TriMesh, s: f32, depth: f32, clip: &Aabb, out: &mut Vec<Vec3>) {
    let anchor = mesh.bounds().min + Vec3::splat(0.5 * s);
    let block = mesh_block(s, depth);
    let bs = block as f32 * s;
    let p = mesh.positions();
    let mut blocks: Vec<IVec3> = Vec::with_capacity(mesh.triangles().len() * 8);
    for t in mesh.triangles() {
        let [a, b, c] = t.map(|i| p[i as usize]);
        let lo = ((a.min(b).min(c) - Vec3::splat(depth) - anchor) / bs)
            .floor()
            .as_ivec3();
        let hi = ((a.max(b).max(c) + Vec3::splat(depth) - anchor) / bs)
            .floor()
            .as_ivec3();
        for z in lo.z..=hi.z {
            for y in lo.y..=hi.y {
                for x in lo.x..=hi.x {
                    blocks.push(IVec3::new(x, y, z));
                }
            }
        }
    }
    blocks.par_sort_unstable_by_key(|b| (b.z, b.y, b.x));
    blocks.dedup();
    let depth2 = depth * depth;
    let gap2 = (MESH_LINING_GAP * s).powi(2);
    let found: Vec<Vec<Vec3>> = blocks
        .par_iter()
        .with_min_len(16)
        .map(|&b| {
            let mut mine = Vec::new();
            for k in 0..block {
                for j in 0..block {
                    for i in 0..block {
                        let q = anchor + (b * block + IVec3::new(i, j, k)).as_vec3() * s;
                        if !clip.contains(q) {
                            continue;
                        }
                        if let Some(c) = mesh.closest_within(q, depth)
                            && !c.outside
                            && c.distance2 > gap2
                            && c.distance2 <= depth2
                        {
                            mine.push(q);
                        }
                    }
                }
            }
            mine
        })
        .collect();
    out.extend(found.into_iter().flatten());
}

/// The solids whose lining would visit more than [`MAX_LINING_POINTS`] lattice points, as the
/// key of each and a sentence (empty when the scene has no boundary particles).
pub(crate) fn lining_problems(scene: &Scene) -> Vec<(String, String)> {
    let sim = &scene.simulation;
    let Some((s, h)) = limits::boundary_spacing_and_radius(scene) else {
        return Vec::new();
    };
    if !(sim.boundary_particles && s.is_finite() && s > 0.0) {
        return Vec::new();
    }
    let depth = lining_depth(s, h);
    let dom = sim.domain;
    let clip = Aabb::new(dom.min - Vec3::splat(depth), dom.max + Vec3::splat(depth));
    let mut out = Vec::new();
    for (i, solid) in scene.solids.iter().enumerate() {
        let points = lining_points(&solid.shape, s, depth * 0.999, &clip);
        if solid.boundary_particles && !limits::within(points, MAX_LINING_POINTS) {
            out.push((
                format!("solids[{i}].boundary_particles"),
                format!(
                    "lining this {} with boundary particles of spacing {s} m visits {points:.2e} \
                     lattice points, more than the {MAX_LINING_POINTS:.0e} the solver lines a \
                     solid with: set solids[{i}].boundary_particles = false, or raise \
                     simulation.boundary_spacing",
                    solid.shape.kind()
                ),
            ));
        }
    }
    out
}

/// Lattice points lining one shape, inside it, to `depth` metres below the surface; limited to
/// `clip` (the domain grown by the depth).
fn line_shape(shape: &Shape, s: f32, depth: f32, clip: &Aabb, out: &mut Vec<Vec3>) {
    let keep = |p: Vec3| {
        let d = shape.signed_distance(p);
        d < 0.0 && d >= -depth && clip.contains(p)
    };
    match *shape {
        Shape::Box { min, max } => {
            let size = max - min;
            let (nx, sx) = fit(size.x, s);
            let (ny, sy) = fit(size.y, s);
            let (nz, sz) = fit(size.z, s);
            for k in 0..nz {
                for j in 0..ny {
                    for i in 0..nx {
                        let p = min
                            + Vec3::new(
                                (i as f32 + 0.5) * sx,
                                (j as f32 + 0.5) * sy,
                                (k as f32 + 0.5) * sz,
                            );
                        if keep(p) {
                            out.push(p);
                        }
                    }
                }
            }
        }
        Shape::HalfSpace { point, normal } => {
            let Some(l) = HalfSpaceLattice::new(point, normal, s, depth, clip) else {
                return;
            };
            let (n, t1, t2) = (l.n, l.t1, l.t2);
            for layer in 0..l.layers {
                for ib in l.b.0..=l.b.1 {
                    for ia in l.a.0..=l.a.1 {
                        let p = point + t1 * ((ia as f32 + 0.5) * s) + t2 * ((ib as f32 + 0.5) * s)
                            - n * ((layer as f32 + 0.5) * s);
                        if clip.contains(p) {
                            out.push(p);
                        }
                    }
                }
            }
        }
        Shape::Plate {
            center,
            u,
            v,
            thickness,
        } => {
            let (eu, ev, en) = liquidsim_scene::shape::plate_frame(u, v);
            let (nu, su) = fit(2.0 * u.length(), s);
            let (nv, sv) = fit(2.0 * v.length(), s);
            let (nn, sn) = fit(thickness.max(1e-6), s);
            let corner = center - eu * u.length() - ev * v.length() - en * (0.5 * thickness);
            for k in 0..nn {
                for j in 0..nv {
                    for i in 0..nu {
                        let p = corner
                            + eu * ((i as f32 + 0.5) * su)
                            + ev * ((j as f32 + 0.5) * sv)
                            + en * ((k as f32 + 0.5) * sn);
                        if clip.contains(p) {
                            out.push(p);
                        }
                    }
                }
            }
        }
        Shape::Mesh(_) => {
            if let Some(mesh) = shape.trimesh() {
                line_mesh(mesh, s, depth, clip, out);
            }
        }
        Shape::Sphere { .. } | Shape::Capsule { .. } => {
            let Some((anchor, lo, hi)) = round_lattice(shape, s) else {
                return;
            };
            for k in lo.z..=hi.z {
                for j in lo.y..=hi.y {
                    for i in lo.x..=hi.x {
                        let p = anchor + Vec3::new(i as f32, j as f32, k as f32) * s;
                        if keep(p) {
                            out.push(p);
                        }
                    }
                }
            }
        }
    }
}

/// Lattice points lining the inside-out domain box (the walls), `depth` deep.
fn line_domain(domain: &Aabb, s: f32, depth: f32, out: &mut Vec<Vec3>) {
    let size = domain.size();
    let (nx, sx) = fit(size.x, s);
    let (ny, sy) = fit(size.y, s);
    let (nz, sz) = fit(size.z, s);
    let lx = (depth / sx).ceil() as i64;
    let ly = (depth / sy).ceil() as i64;
    let lz = (depth / sz).ceil() as i64;
    for k in -lz..nz as i64 + lz {
        let kin = k >= 0 && k < nz as i64;
        for j in -ly..ny as i64 + ly {
            let jin = j >= 0 && j < ny as i64;
            for i in -lx..nx as i64 + lx {
                let iin = i >= 0 && i < nx as i64;
                if iin && jin && kin {
                    continue;
                }
                out.push(
                    domain.min
                        + Vec3::new(
                            (i as f32 + 0.5) * sx,
                            (j as f32 + 0.5) * sy,
                            (k as f32 + 0.5) * sz,
                        ),
                );
            }
        }
    }
}

/// The lattice points of a scene's lining, the owner of each (see [`Boundary::owner`]), and the
/// fixed shapes lined.
type Lining<'a> = (Vec<Vec3>, Vec<u32>, Vec<&'a Shape>);

/// The lattice points lining the scene's walls and solids, with the owner of each (see
/// [`Boundary::owner`]), and the fixed shapes lined (`moving[i]`: solid `i` moves).
///
/// A fixed solid's points inside a fixed solid lined before it, or outside the walled domain,
/// are left out. A moving solid is lined whole (it may move into the domain or past other
/// solids), and nothing is left out for its sake.
fn line_scene<'a>(scene: &'a Scene, s: f32, h: f32, moving: &[bool]) -> Result<Lining<'a>, String> {
    let sim = &scene.simulation;
    let depth = lining_depth(s, h);
    let dom = sim.domain;
    let clip = Aabb::new(dom.min - Vec3::splat(depth), dom.max + Vec3::splat(depth));
    let everywhere = Aabb::new(Vec3::splat(-f32::MAX), Vec3::splat(f32::MAX));
    let mut pts = Vec::new();
    let walls = sim.wall_boundary_particles;
    if walls {
        let points = limits::wall_lining_points(&dom, s, depth * 0.999);
        if !limits::within(points, MAX_LINING_POINTS) {
            return Err(format!(
                "simulation.wall_boundary_particles: lining the walls {depth} m deep at \
                 spacing {s} m takes {points:.2e} lattice points, more than the \
                 {MAX_LINING_POINTS:.0e} the solver lines the walls with"
            ));
        }
        line_domain(&dom, s, depth * 0.999, &mut pts);
    }
    let mut owner = vec![WALLS; pts.len()];
    if let Some((key, message)) = lining_problems(scene).into_iter().next() {
        return Err(format!("{key}: {message}"));
    }
    let mut lined: Vec<&Shape> = Vec::new();
    for (i, solid) in scene.solids.iter().enumerate() {
        if !solid.boundary_particles {
            continue;
        }
        let moves = moving.get(i).copied().unwrap_or(false);
        let mut mine = Vec::new();
        let within = if moves { &everywhere } else { &clip };
        line_shape(&solid.shape, s, depth * 0.999, within, &mut mine);
        if let Some(plate) = Plate::of(&solid.shape, h) {
            // A lining point on the mid-plane would be seen from both sides: each side
            // gets its own copy, a hair off the plane.
            let hair = 1e-3 * s;
            let n = Vec3::from(plate.normal());
            mine = mine
                .into_iter()
                .flat_map(|p| {
                    let on = plate.height(p.into()).abs() < hair;
                    let pair = if on {
                        [Some(p + n * hair), Some(p - n * hair)]
                    } else {
                        [Some(p), None]
                    };
                    pair.into_iter().flatten()
                })
                .collect();
        }
        let before = pts.len();
        if moves {
            pts.extend(mine);
        } else {
            pts.extend(mine.into_iter().filter(|&p| {
                (!walls || dom.contains(p)) && !lined.iter().any(|sh| depth_inside(sh, p) > 0.0)
            }));
            lined.push(&solid.shape);
        }
        owner.resize(owner.len() + pts.len() - before, i as u32);
        if pts.len() > 200_000_000 {
            return Err(
                "solids need more than 2·10⁸ boundary particles; raise the spacing \
                        or set boundary_particles = false on large solids"
                    .into(),
            );
        }
    }
    Ok((pts, owner, lined))
}

/// `v` reordered so that element `k` is `v[perm[k]]`.
fn gathered<T: Copy>(v: &[T], perm: &[u32]) -> Vec<T> {
    perm.iter().map(|&i| v[i as usize]).collect()
}

/// The static densities (ρ, ρ_near) of boundary particles `pos` sorted in `grid`: the kernel
/// sums over the other boundary particles of the same group, a particle of a moving solid
/// counting only those of its own solid and a fixed one only the fixed ones (so that a solid's
/// motion leaves them unchanged).
fn static_densities(
    pos: &[Vec3A],
    owner: &[u32],
    moving: &[bool],
    grid: &Grid,
    h: f32,
    plates: &Plates,
) -> (Vec<f32>, Vec<f32>) {
    let inv_h = 1.0 / h;
    let h2 = h * h;
    let group = |o: u32| match moving.get(o as usize) {
        Some(true) => o,
        _ => WALLS,
    };
    let mut static_rho = vec![0f32; pos.len()];
    let mut static_rho_near = vec![0f32; pos.len()];
    let any_moving = moving.iter().any(|&m| m);
    static_rho
        .par_iter_mut()
        .zip(static_rho_near.par_iter_mut())
        .enumerate()
        .with_min_len(1024)
        .for_each(|(b, (rho, rhon))| {
            let pb = pos[b];
            let mine = group(owner[b]);
            let c = cell_of(pb, inv_h);
            let (mut d, mut dn) = (0f32, 0f32);
            for dz in -1..=1 {
                for dy in -1..=1 {
                    for dx in -1..=1 {
                        let Some(cell) = grid.find(c + IVec3::new(dx, dy, dz)) else {
                            continue;
                        };
                        let (s0, e0) = grid.range(cell);
                        for o in s0..e0 {
                            let o = o as usize;
                            if o == b
                                || (any_moving && group(owner[o]) != mine)
                                || plates.hidden(pb, pos[o])
                            {
                                continue;
                            }
                            let r2 = (pos[o] - pb).length_squared();
                            if r2 < h2 {
                                let om = 1.0 - r2.sqrt() * inv_h;
                                d += om * om;
                                dn += om * om * om;
                            }
                        }
                    }
                }
            }
            *rho = d;
            *rhon = dn;
        });
    (static_rho, static_rho_near)
}

impl Boundary {
    /// Lines the scene's solids (and the domain walls) with boundary particles of spacing `s`,
    /// ⌈2h/s⌉ layers deep, and precomputes their static densities. Empty when switched off.
    /// `moving[i]` says whether solid `i` moves (its particles are placed at its rest pose).
    pub fn build(
        scene: &Scene,
        s: f32,
        h: f32,
        plates: &Plates,
        moving: &[bool],
    ) -> Result<Boundary, String> {
        let sim = &scene.simulation;
        if !sim.boundary_particles || s.is_nan() || s <= 0.0 || !s.is_finite() {
            return Ok(Boundary::default());
        }
        let dom = sim.domain;
        let (pts, owner, lined) = line_scene(scene, s, h, moving)?;
        let inv_h = 1.0 / h;
        let pos: Vec<Vec3A> = pts.into_iter().map(Vec3A::from).collect();
        let coords: Vec<IVec3> = pos.iter().map(|&p| cell_of(p, inv_h)).collect();
        let mut grid = Grid::default();
        let mut perm = Vec::new();
        grid.build(&coords, None, &mut perm);
        let pos = gathered(&pos, &perm);
        let owner = gathered(&owner, &perm);
        let (static_rho, static_rho_near) =
            static_densities(&pos, &owner, moving, &grid, h, plates);
        // The layers deeper than KEEP_DEPTH_IN_H·h below every surface only add to the static
        // densities (done): no fluid particle comes within h of them. Keep the rest, in order.
        // A moving solid's particles are measured in their own solid only.
        let keep_depth = KEEP_DEPTH_IN_H * h;
        let keep: Vec<bool> = pos
            .par_iter()
            .zip(owner.par_iter())
            .with_min_len(4096)
            .map(|(&pb, &o)| {
                let pb = Vec3::from(pb);
                if let Some(true) = moving.get(o as usize) {
                    return -scene.solids[o as usize].shape.signed_distance(pb) < keep_depth;
                }
                let mut depth = dom.signed_distance(pb);
                for sh in &lined {
                    depth = depth.max(depth_inside(sh, pb));
                }
                depth < keep_depth
            })
            .collect();
        let kept: Vec<u32> = (0..pos.len() as u32)
            .filter(|&k| keep[k as usize])
            .collect();
        let pos = gathered(&pos, &kept);
        let coords: Vec<IVec3> = pos.iter().map(|&p| cell_of(p, inv_h)).collect();
        grid.build(&coords, None, &mut perm);
        // Fixed walls never rebuild it; a moving solid's first sort allocates the scratch again.
        grid.release_scratch();
        let order: Vec<u32> = perm.iter().map(|&i| kept[i as usize]).collect();
        let pos = gathered(&pos, &perm);
        let mut soa = Soa::default();
        soa.fill_from(&pos);
        let n = pos.len();
        let owner = gathered(&owner, &order);
        let moves = |o: &u32| moving.get(*o as usize).copied().unwrap_or(false);
        let static_rho = gathered(&static_rho, &order);
        let static_rho_near = gathered(&static_rho_near, &order);
        let rest = owner.iter().any(moves).then(|| {
            Box::new(RestPose {
                rest: pos.clone(),
                owner: owner.clone(),
                static_rho: static_rho.clone(),
                static_rho_near: static_rho_near.clone(),
                world: pos.clone(),
                vel: vec![Vec3A::ZERO; n],
                ..Default::default()
            })
        });
        Ok(Boundary {
            pos,
            vel: vec![Vec3A::ZERO; n],
            owner,
            soa,
            static_rho,
            static_rho_near,
            grid,
            pressure: vec![0.0; n],
            near_pressure: vec![0.0; n],
            mass: Vec::new(),
            active: ActiveCells::default(),
            rest,
            moving: moving.to_vec(),
        })
    }

    /// Whether particle `b` lines a moving solid.
    #[inline]
    pub fn on_moving_solid(&self, b: usize) -> bool {
        self.moving
            .get(self.owner[b] as usize)
            .copied()
            .unwrap_or(false)
    }

    /// Whether a solid lined with boundary particles moves.
    pub fn moves(&self) -> bool {
        self.rest.is_some()
    }

    /// Moves the particles of solid `solid` to `pose` (from their rest positions), each with
    /// the velocity `velocity(world position)`. Takes effect at [`Self::sort`].
    pub fn pose_solid(&mut self, solid: u32, pose: &Pose, velocity: impl Fn(Vec3) -> Vec3) {
        let Some(r) = self.rest.as_deref_mut() else {
            return;
        };
        for k in 0..r.rest.len() {
            if r.owner[k] == solid {
                let x = pose.apply(Vec3::from(r.rest[k]));
                r.world[k] = x.into();
                r.vel[k] = velocity(x).into();
            }
        }
    }

    /// Sorts the particles at their current poses into the grid (cells of edge 1/`inv_h`), from
    /// the fixed rest order: the same poses give the same arrays.
    pub fn sort(&mut self, inv_h: f32) {
        let Some(r) = self.rest.as_deref_mut() else {
            return;
        };
        r.coords.clear();
        r.coords.extend(r.world.iter().map(|&p| cell_of(p, inv_h)));
        self.grid.build(&r.coords, None, &mut r.perm);
        let perm = &r.perm;
        for (dst, src) in [(&mut self.pos, &r.world), (&mut self.vel, &r.vel)] {
            dst.clear();
            dst.extend(perm.iter().map(|&i| src[i as usize]));
        }
        for (dst, src) in [
            (&mut self.static_rho, &r.static_rho),
            (&mut self.static_rho_near, &r.static_rho_near),
        ] {
            dst.clear();
            dst.extend(perm.iter().map(|&i| src[i as usize]));
        }
        self.owner.clear();
        self.owner.extend(perm.iter().map(|&i| r.owner[i as usize]));
        self.soa.fill_from(&self.pos);
    }

    /// Keeps a mass per particle (for fluids of different masses), 1 until the first step.
    pub fn keep_masses(&mut self) {
        self.mass = vec![1.0; self.len()];
    }

    /// Approximate heap bytes.
    pub fn heap_bytes(&self) -> usize {
        self.grid.heap_bytes() + self.len() * (16 + 16 + 4 + 12 + 4 * 4) + self.mass.capacity() * 4
    }

    /// Read-only pointers to the positions as a structure of arrays.
    pub fn soa_ptr(&self) -> SoaPtr {
        self.soa.ptr_const()
    }

    /// Number of boundary particles.
    pub fn len(&self) -> usize {
        self.pos.len()
    }
}
