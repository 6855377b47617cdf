//! Collisions (Clavet §6.3, thesis eqs. 2.16–2.19): a particle found inside a solid is moved out
//! along the surface normal by its penetration depth; its velocity loses the part into the surface
//! (zero restitution) and its tangential part is scaled by (1 − μ) with μ the product of the
//! fluid's and the solid's friction. The tangential position change of the step is scaled the same
//! way, so μ = 1 really sticks (velocity and position stay consistent, v = (x − x_prev)/dt).
//! The domain box is always walled (inside out: the solid is everything outside it).
//!
//! Written up in `docs/solver.md` §7.

use std::sync::Arc;

use glam::{Vec3, Vec3A};
use liquidsim_scene::motion::Pose;
use liquidsim_scene::trimesh::TriMesh;
use liquidsim_scene::{Aabb, Shape, Solid};
use rayon::prelude::*;

/// A solid the fluid collides with.
#[derive(Debug, Clone)]
pub(crate) struct Collider {
    /// Geometry (at rest for a moving solid).
    pub shape: Shape,
    /// Friction μ of the solid.
    pub friction: f32,
    /// For a moving solid, its index in the scene's solids and its pose at the end of the
    /// current step.
    pub moving: Option<(u32, Pose)>,
    /// How far from a mesh solid's surface a particle is looked for (metres): a particle found
    /// farther inside has passed more than [`MESH_REACH_IN_H`]·h through the surface in one
    /// step, which the time step's limit on speed rules out.
    pub reach: f32,
    /// A mesh solid's cells where a particle may be inside it within reach of its surface
    /// ([`NearCells`]).
    pub near: Option<Arc<NearCells>>,
}

/// The reach of a mesh solid's collisions in interaction radii.
pub(crate) const MESH_REACH_IN_H: f32 = 1.0;

impl Collider {
    /// The collider of `solid` for a fluid of interaction radius `h`.
    pub fn new(solid: &Solid, h: f32) -> Self {
        let reach = MESH_REACH_IN_H * h;
        Collider {
            near: solid
                .shape
                .trimesh()
                .and_then(|m| NearCells::new(m, reach))
                .map(Arc::new),
            shape: solid.shape.clone(),
            friction: solid.friction,
            reach,
            moving: None,
        }
    }

    /// Whether `p` (in a mesh solid's rest frame) may be inside the solid within reach of its
    /// surface: false only where [`TriMesh::distance_and_normal`] within the reach would find
    /// nothing, or find `p` outside, and the collision would do nothing.
    #[inline]
    fn may_collide(&self, p: Vec3) -> bool {
        self.near.as_ref().is_none_or(|n| n.may_collide(p))
    }
}

/// The most cells [`NearCells`] divides a mesh solid's box into (a byte each): larger boxes
/// get larger cells.
const MAX_NEAR_CELLS: f64 = (1u64 << 20) as f64;

/// The cells of a mesh solid's box, grown by the reach (cells of half the reach, or larger
/// where the box would need more than [`MAX_NEAR_CELLS`]), each marked where a point in it may
/// lie inside the solid within reach of the surface. The signed distance changes by at most the
/// distance moved, so a cell whose centre is at signed distance s, with half-diagonal r, holds
/// only points between s − r and s + r: it is marked unless the surface is farther than the
/// reach plus r from its centre, or the centre is outside by more than r (the whole cell is
/// outside). A collision looks for the surface only from a marked cell: from the others, and
/// from outside the box, the search within reach would find nothing or find the particle
/// outside, so the results are the same; it only spares the search for the particles that
/// cannot be inside.
#[derive(Debug)]
pub(crate) struct NearCells {
    origin: Vec3,
    inv_edge: f32,
    dims: [usize; 3],
    near: Vec<bool>,
}

impl NearCells {
    /// The cells of `mesh` for collisions within `reach` metres; `None` for a box or reach
    /// that is not finite (every point is then searched).
    pub fn new(mesh: &TriMesh, reach: f32) -> Option<NearCells> {
        let b = mesh.bounds();
        if !(reach > 0.0 && reach.is_finite() && b.min.is_finite() && b.max.is_finite()) {
            return None;
        }
        // Room for the rounding of coordinates of this size: a few of their last places.
        let ulp = 8.0 * f32::EPSILON * b.min.abs().max(b.max.abs()).max_element();
        let grow = Vec3::splat(reach * 1.01 + ulp);
        let (lo, hi) = (b.min - grow, b.max + grow);
        let size = (hi - lo).as_dvec3().to_array();
        let count = |edge: f64| size.map(|e| (e / edge).ceil().max(1.0));
        let mut edge = 0.5 * reach as f64;
        while count(edge).iter().product::<f64>() > MAX_NEAR_CELLS {
            edge *= 2.0;
        }
        let dims = count(edge).map(|c| c as usize);
        let edge = edge as f32;
        let half_diagonal = 0.5 * 3f32.sqrt() * edge;
        let radius = (reach + half_diagonal) * 1.001 + ulp;
        // Outside by more than this, with room for rounding: the whole cell is outside.
        let clear = half_diagonal * 1.001 + ulp;
        let near = (0..dims[0] * dims[1] * dims[2])
            .into_par_iter()
            .with_min_len(256)
            .map(|k| {
                let at = [k % dims[0], k / dims[0] % dims[1], k / (dims[0] * dims[1])];
                let centre = lo + (Vec3::from(at.map(|a| a as f32)) + 0.5) * edge;
                mesh.closest_within(centre, radius)
                    .is_some_and(|c| !(c.outside && c.distance2 > clear * clear))
            })
            .collect();
        Some(NearCells {
            origin: lo,
            inv_edge: 1.0 / edge,
            dims,
            near,
        })
    }

    /// False only where `p` is surely not inside the solid within reach of its surface:
    /// outside the grown box, in an unmarked cell, or at a point that is not finite (near which
    /// no search finds a surface either).
    #[inline]
    pub fn may_collide(&self, p: Vec3) -> bool {
        let q = (p - self.origin) * self.inv_edge;
        if !(q.is_finite() && q.cmpge(Vec3::ZERO).all()) {
            return false;
        }
        let [dx, dy, dz] = self.dims;
        let (x, y, z) = (q.x as usize, q.y as usize, q.z as usize);
        x < dx && y < dy && z < dz && self.near[x + dx * (y + dy * z)]
    }
}

/// Applies one contact: `depth` > 0 metres along outward unit normal `n`.
#[inline]
pub(crate) fn contact(x: &mut Vec3A, v: &mut Vec3A, n: Vec3A, depth: f32, mu: f32, dt: f32) {
    *x += n * depth;
    let vn = v.dot(n);
    let vt = *v - n * vn;
    let vn = vn.max(0.0);
    *v = n * vn + vt * (1.0 - mu);
    *x -= vt * (mu * dt);
}

/// [`contact`] with a wall moving at `wall` m/s: the same rule on the velocity relative to the
/// wall, so the wall pushes the particle out (no relative speed into it) and drags it along
/// (the relative tangential speed scaled by 1 − μ, as is the tangential position change).
#[inline]
pub(crate) fn moving_contact(
    x: &mut Vec3A,
    v: &mut Vec3A,
    n: Vec3A,
    depth: f32,
    wall: Vec3A,
    mu: f32,
    dt: f32,
) {
    *x += n * depth;
    let rel = *v - wall;
    let vn = rel.dot(n);
    let vt = rel - n * vn;
    *v = wall + n * vn.max(0.0) + vt * (1.0 - mu);
    *x -= vt * (mu * dt);
}

/// Pushes `x` out of the moving solid `c` (at its pose: its rest shape's signed distance at the
/// point mapped back to the rest frame) with wall velocity `wall(x)`.
#[inline]
pub(crate) fn collide_moving_solid(
    x: &mut Vec3A,
    v: &mut Vec3A,
    c: &Collider,
    wall: impl Fn(Vec3) -> Vec3,
    mu: f32,
    dt: f32,
    eps: f32,
) {
    let Some((_, pose)) = &c.moving else {
        return;
    };
    let world = Vec3::from(*x);
    let p = pose.inverse_apply(world);
    if let Some(mesh) = c.shape.trimesh() {
        // The rest mesh's nearest point within reach, in the rest frame, turned back.
        if c.may_collide(p)
            && let Some((d, n)) = mesh.distance_and_normal(p, c.reach)
            && d < 0.0
        {
            let n = Vec3A::from(pose.apply_vector(n));
            moving_contact(x, v, n, -d, Vec3A::from(wall(world)), mu, dt);
        }
        return;
    }
    let d = c.shape.signed_distance(p);
    if d < 0.0 {
        let n = Vec3A::from(pose.apply_vector(c.shape.normal(p, eps)));
        if n != Vec3A::ZERO {
            moving_contact(x, v, n, -d, Vec3A::from(wall(world)), mu, dt);
        }
    }
}

/// The box the domain walls keep particle centres in (`docs/solver.md` §7.1). With the walls
/// lined by boundary particles of spacing `s_b` (`lined`), it is the domain shrunk by s_b/2 on
/// every side: where a fluid lattice resting on the walls has its first layer, one lattice
/// spacing from the lining's first layer. A particle clamped onto the wall plane itself would
/// sit half a spacing from a boundary particle (on an edge, from two; in a corner, from
/// three), read a density far above rest there and be thrown back out. Without a lining the
/// walls are the domain's faces. The inset never takes more than a quarter of an extent.
pub(crate) fn wall_box(domain: &Aabb, lined: bool, s_b: f32) -> Aabb {
    if !(lined && s_b > 0.0 && s_b.is_finite()) {
        return *domain;
    }
    let inset = Vec3::splat(0.5 * s_b).min(0.25 * domain.size());
    Aabb::new(domain.min + inset, domain.max - inset)
}

/// Keeps `x` inside `domain`; returns the largest penetration found (metres, 0 if none).
#[inline]
pub(crate) fn collide_domain(x: &mut Vec3A, v: &mut Vec3A, domain: &Aabb, mu: f32, dt: f32) -> f32 {
    // Most particles are inside on every axis: one test for all three (NaN coordinates fail
    // it and take the loop, which leaves them alone as before).
    let (min, max) = (Vec3A::from(domain.min), Vec3A::from(domain.max));
    if (x.cmpge(min) & x.cmple(max)).all() {
        return 0.0;
    }
    let mut worst = 0f32;
    for a in 0..3 {
        let lo = domain.min[a];
        let hi = domain.max[a];
        let mut n = Vec3A::ZERO;
        if x[a] < lo {
            n[a] = 1.0;
            let d = lo - x[a];
            worst = worst.max(d);
            contact(x, v, n, d, mu, dt);
            x[a] = lo;
        } else if x[a] > hi {
            n[a] = -1.0;
            let d = x[a] - hi;
            worst = worst.max(d);
            contact(x, v, n, d, mu, dt);
            x[a] = hi;
        }
    }
    if !(worst.is_finite()) {
        f32::INFINITY
    } else {
        worst
    }
}

/// Pushes `x` out of `c` if inside, with friction `mu` (already the product).
#[inline]
pub(crate) fn collide_solid(
    x: &mut Vec3A,
    v: &mut Vec3A,
    c: &Collider,
    mu: f32,
    dt: f32,
    eps: f32,
) {
    let p = glam::Vec3::from(*x);
    if let Some(mesh) = c.shape.trimesh() {
        // The nearest point gives depth and normal at once (no differences of distances).
        if c.may_collide(p)
            && let Some((d, n)) = mesh.distance_and_normal(p, c.reach)
            && d < 0.0
        {
            contact(x, v, Vec3A::from(n), -d, mu, dt);
        }
        return;
    }
    let d = c.shape.signed_distance(p);
    if d < 0.0 {
        let n = Vec3A::from(c.shape.normal(p, eps));
        if n != Vec3A::ZERO {
            contact(x, v, n, -d, mu, dt);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_moving_wall_pushes_out_and_drags_by_the_relative_velocity() {
        // A floor y < 0 moving up at 1 m/s and along x at 2 m/s; a particle 1 mm inside falls
        // at 1 m/s and slides at 0.5 m/s.
        let wall = Vec3A::new(2.0, 1.0, 0.0);
        let n = Vec3A::Y;
        let (mut x, mut v) = (Vec3A::new(0.0, -0.001, 0.0), Vec3A::new(0.5, -1.0, 0.0));
        moving_contact(&mut x, &mut v, n, 0.001, wall, 0.0, 0.01);
        // Out along the normal, leaving with the wall's normal speed, tangent kept (μ = 0).
        assert_eq!(x, Vec3A::ZERO);
        assert_eq!(v, Vec3A::new(0.5, 1.0, 0.0));
        // μ = 1: carried along with the wall, and its step's slide undone relative to it.
        let (mut x, mut v) = (Vec3A::new(0.0, -0.001, 0.0), Vec3A::new(0.5, -1.0, 0.0));
        moving_contact(&mut x, &mut v, n, 0.001, wall, 1.0, 0.01);
        assert_eq!(v, wall);
        assert!((x.x - 0.015).abs() < 1e-7, "{x:?}");
        // A particle leaving the wall faster than it moves keeps its speed.
        let (mut x, mut v) = (Vec3A::new(0.0, -0.001, 0.0), Vec3A::new(0.0, 3.0, 0.0));
        moving_contact(&mut x, &mut v, n, 0.001, wall, 0.0, 0.01);
        assert_eq!(v, Vec3A::new(0.0, 3.0, 0.0));
        // A fixed wall is the fixed-wall rule.
        let (mut x1, mut v1) = (Vec3A::new(0.2, -0.001, 0.0), Vec3A::new(0.5, -1.0, 0.3));
        let (mut x2, mut v2) = (x1, v1);
        moving_contact(&mut x1, &mut v1, n, 0.001, Vec3A::ZERO, 0.4, 0.01);
        contact(&mut x2, &mut v2, n, 0.001, 0.4, 0.01);
        assert_eq!((x1, v1), (x2, v2));
    }

    #[test]
    fn a_turned_box_collides_at_its_world_place() {
        // A unit box turned 90° about z around the origin: its rest x extent [0, 2] becomes
        // the world y extent [0, 2].
        let c = Collider {
            shape: Shape::Box {
                min: Vec3::new(0.0, -0.5, -0.5),
                max: Vec3::new(2.0, 0.5, 0.5),
            },
            friction: 0.0,
            reach: 1.0,
            near: None,
            moving: Some((
                0,
                Pose {
                    rotation: glam::Quat::from_rotation_z(std::f32::consts::FRAC_PI_2),
                    translation: Vec3::ZERO,
                },
            )),
        };
        let mut x = Vec3A::new(0.45, 1.0, 0.0);
        let mut v = Vec3A::ZERO;
        collide_moving_solid(&mut x, &mut v, &c, |_| Vec3::ZERO, 0.0, 0.01, 1e-4);
        assert!((x - Vec3A::new(0.5, 1.0, 0.0)).length() < 1e-5, "{x:?}");
        // Outside the turned box (inside the rest one): untouched.
        let mut x = Vec3A::new(1.5, 0.2, 0.0);
        collide_moving_solid(&mut x, &mut v, &c, |_| Vec3::ZERO, 0.0, 0.01, 1e-4);
        assert_eq!(x, Vec3A::new(1.5, 0.2, 0.0));
    }

    #[test]
    fn domain_contact_removes_inward_speed_and_scales_tangent() {
        let dom = Aabb::new(Vec3::ZERO, Vec3::ONE);
        let mut x = Vec3A::new(0.5, -0.01, 0.5);
        let mut v = Vec3A::new(1.0, -2.0, 0.0);
        collide_domain(&mut x, &mut v, &dom, 0.0, 0.01);
        assert_eq!(x.y, 0.0);
        assert_eq!(v, Vec3A::new(1.0, 0.0, 0.0));
        let mut x = Vec3A::new(0.5, -0.01, 0.5);
        let mut v = Vec3A::new(1.0, -2.0, 0.0);
        collide_domain(&mut x, &mut v, &dom, 1.0, 0.01);
        assert_eq!(v, Vec3A::ZERO);
        assert!((x.x - 0.49).abs() < 1e-6);
    }

    #[test]
    fn lined_walls_stop_a_particle_where_the_lattice_has_its_first_layer() {
        let dom = Aabb::new(Vec3::ZERO, Vec3::ONE);
        // Lined at spacing 0.1: a particle driven into a corner stops half a spacing from each
        // of the three walls, as the corner particle of a lattice resting there, and at rest.
        let walls = wall_box(&dom, true, 0.1);
        let mut x = Vec3A::new(-0.01, 0.02, 0.5);
        let mut v = Vec3A::new(-1.0, -1.0, 0.0);
        collide_domain(&mut x, &mut v, &walls, 0.0, 0.01);
        assert_eq!((x.x, x.y, x.z), (0.05, 0.05, 0.5));
        assert_eq!(v, Vec3A::ZERO);
        let mut x = Vec3A::new(1.2, -0.3, 1.01);
        let mut v = Vec3A::new(1.0, -1.0, 1.0);
        collide_domain(&mut x, &mut v, &walls, 0.0, 0.01);
        assert!((x - Vec3A::new(0.95, 0.05, 0.95)).length() < 1e-6, "{x:?}");
        // Unlined walls are the domain's faces; a thin domain keeps half its extent.
        assert_eq!(wall_box(&dom, false, 0.1), dom);
        let thin = Aabb::new(Vec3::ZERO, Vec3::new(1.0, 0.08, 1.0));
        let b = wall_box(&thin, true, 0.1);
        assert_eq!((b.min.y, b.max.y), (0.02, 0.06));
    }

    #[test]
    fn near_cells_pass_every_point_inside_within_reach_of_the_surface() {
        // An icosphere mesh and points in and around it: wherever the cells spare a point, the
        // search within reach finds nothing or finds the point outside; and they spare most
        // points, and most of those outside within reach.
        let (pos, tris) = liquidsim_scene::trimesh::icosphere(Vec3::new(0.3, -0.2, 0.1), 0.5, 2);
        let mesh = TriMesh::new(std::path::Path::new("ball.obj"), pos, tris).unwrap();
        let reach = 0.04;
        let cells = NearCells::new(&mesh, reach).unwrap();
        let (mut spared, mut spared_near, mut seed) = (0, 0, 7u32);
        let mut next = || {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (seed >> 8) as f32 / (1u32 << 24) as f32
        };
        for _ in 0..20_000 {
            let p = Vec3::new(next(), next(), next()) * 1.6 - Vec3::new(0.5, 1.0, 0.7);
            let found = mesh.distance_and_normal(p, reach);
            if !cells.may_collide(p) {
                assert!(
                    found.is_none_or(|(d, _)| d >= 0.0),
                    "{p}: inside within reach of the surface"
                );
                spared += 1;
                spared_near += usize::from(found.is_some());
            }
        }
        assert!(spared > 15_000, "only {spared} of 20 000 spared");
        assert!(
            spared_near > 100,
            "only {spared_near} outside within reach spared"
        );
        assert!(!cells.may_collide(Vec3::NAN) && !cells.may_collide(Vec3::splat(1e30)));
    }

    #[test]
    fn sphere_pushes_out_along_normal() {
        let c = Collider {
            shape: Shape::Sphere {
                center: Vec3::ZERO,
                radius: 1.0,
            },
            friction: 0.0,
            moving: None,
            reach: 1.0,
            near: None,
        };
        let mut x = Vec3A::new(0.0, 0.9, 0.0);
        let mut v = Vec3A::new(0.0, -1.0, 0.0);
        collide_solid(&mut x, &mut v, &c, 0.0, 0.01, 1e-4);
        assert!((x.y - 1.0).abs() < 1e-4);
        assert!(v.length() < 1e-3);
    }
}
