//! Rays and ray–primitive intersection: triangles (Möller & Trumbore 1997, edges inclusive with a
//! tiny slack so neighbouring triangles leave no cracks), infinite planes, axis-aligned and
//! oriented boxes (slabs), spheres and capsules — the solids of the scene crate's [`Shape`].
//!
//! Every test returns the nearest parameter `t` in `(t_min, t_max)`, so a ray that starts inside a
//! transparent solid finds its exit.

use glam::{Vec3, Vec3A};
use liquidsim_scene::Shape;
use liquidsim_scene::shape::plate_frame;

/// A ray with its precomputed reciprocal direction (for slab tests).
#[derive(Debug, Clone, Copy)]
pub struct Ray {
    /// Origin in metres.
    pub origin: Vec3,
    /// Unit direction.
    pub dir: Vec3,
    /// Component-wise reciprocal of `dir` (±∞ where a component is zero).
    pub inv_dir: Vec3,
}

impl Ray {
    /// A ray from `origin` along the unit direction `dir`.
    #[inline]
    pub fn new(origin: Vec3, dir: Vec3) -> Self {
        // A zero component gives ±∞, which the slab tests handle (NaNs from 0·∞ lose in min/max).
        // One four-wide division instead of three scalar ones (same values).
        Ray {
            origin,
            dir,
            inv_dir: Vec3::from(Vec3A::from(dir).recip()),
        }
    }

    /// The point at parameter `t`.
    #[inline]
    pub fn at(&self, t: f32) -> Vec3 {
        self.origin + t * self.dir
    }
}

/// A triangle prepared for Möller–Trumbore: one vertex and two edges.
#[derive(Debug, Clone, Copy, Default)]
#[repr(C)]
pub struct TriAccel {
    /// First vertex.
    pub v0: Vec3,
    /// `v1 − v0`.
    pub e1: Vec3,
    /// `v2 − v0`.
    pub e2: Vec3,
}

impl TriAccel {
    /// The triangle `a, b, c`.
    pub fn new(a: Vec3, b: Vec3, c: Vec3) -> Self {
        TriAccel {
            v0: a,
            e1: b - a,
            e2: c - a,
        }
    }

    /// Two-sided Möller–Trumbore: `(t, u, v)` with barycentrics of `v1` and `v2`.
    #[inline(always)]
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<(f32, f32, f32)> {
        const SLACK: f32 = 1e-7;
        let p = ray.dir.cross(self.e2);
        let det = self.e1.dot(p);
        if det.abs() < 1e-20 {
            return None;
        }
        let inv = 1.0 / det;
        let s = ray.origin - self.v0;
        let u = s.dot(p) * inv;
        if !(-SLACK..=1.0 + SLACK).contains(&u) {
            return None;
        }
        let q = s.cross(self.e1);
        let v = ray.dir.dot(q) * inv;
        if v < -SLACK || u + v > 1.0 + SLACK {
            return None;
        }
        let t = self.e2.dot(q) * inv;
        (t > t_min && t < t_max).then_some((t, u, v))
    }

    /// Unnormalised geometric normal (counter-clockwise front).
    #[inline]
    pub fn normal(&self) -> Vec3 {
        self.e1.cross(self.e2)
    }
}

/// An analytic solid prepared for ray tests.
#[derive(Debug, Clone, Copy)]
pub enum Analytic {
    /// A ball.
    Sphere {
        /// Centre.
        center: Vec3,
        /// Radius.
        radius: f32,
    },
    /// An axis-aligned box.
    Box {
        /// Lower corner.
        min: Vec3,
        /// Upper corner.
        max: Vec3,
    },
    /// An oriented box (a plate): centre, orthonormal frame and half extents along it.
    Oriented {
        /// Centre.
        center: Vec3,
        /// Unit axes.
        axes: [Vec3; 3],
        /// Half extents along the axes.
        half: Vec3,
    },
    /// A capsule around the segment `a`–`b`.
    Capsule {
        /// One end.
        a: Vec3,
        /// Other end.
        b: Vec3,
        /// Radius.
        radius: f32,
    },
    /// A mesh solid: its triangles live in the world ([`crate::world::World::solid_meshes`]),
    /// which intersects and shades it; here only its bounds.
    Mesh {
        /// Index into the world's solid meshes.
        index: u32,
        /// Lower corner of the bounds.
        min: Vec3,
        /// Upper corner of the bounds.
        max: Vec3,
    },
}

impl Analytic {
    /// The ray-traceable form of a bounded shape; `None` for a half-space (see [`Plane`]) and a
    /// mesh (the world holds its triangles).
    pub fn from_shape(shape: &Shape) -> Option<Analytic> {
        match *shape {
            Shape::HalfSpace { .. } | Shape::Mesh(_) => None,
            Shape::Box { min, max } => Some(Analytic::Box {
                min: min.min(max),
                max: min.max(max),
            }),
            Shape::Sphere { center, radius } => Some(Analytic::Sphere { center, radius }),
            Shape::Capsule { a, b, radius } => Some(Analytic::Capsule { a, b, radius }),
            Shape::Plate {
                center,
                u,
                v,
                thickness,
            } => {
                let (eu, ev, en) = plate_frame(u, v);
                let v_perp = v - v.dot(eu) * eu;
                Some(Analytic::Oriented {
                    center,
                    axes: [eu, ev, en],
                    half: Vec3::new(u.length(), v_perp.length(), 0.5 * thickness.abs()),
                })
            }
        }
    }

    /// Bounding box corners.
    pub fn bounds(&self) -> (Vec3, Vec3) {
        match *self {
            Analytic::Sphere { center, radius } => {
                (center - Vec3::splat(radius), center + Vec3::splat(radius))
            }
            Analytic::Box { min, max } => (min, max),
            Analytic::Oriented { center, axes, half } => {
                let ext =
                    (axes[0] * half.x).abs() + (axes[1] * half.y).abs() + (axes[2] * half.z).abs();
                (center - ext, center + ext)
            }
            Analytic::Capsule { a, b, radius } => (
                a.min(b) - Vec3::splat(radius),
                a.max(b) + Vec3::splat(radius),
            ),
            Analytic::Mesh { min, max, .. } => (min, max),
        }
    }

    /// Nearest intersection parameter in `(t_min, t_max)`.
    #[inline(always)]
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<f32> {
        let t = match *self {
            Analytic::Sphere { center, radius } => {
                sphere_hit(ray.origin - center, ray.dir, radius, t_min)?
            }
            Analytic::Box { min, max } => slab_hit(ray.origin, ray.inv_dir, min, max, t_min)?,
            Analytic::Oriented { center, axes, half } => {
                let d = ray.origin - center;
                let o = Vec3::new(d.dot(axes[0]), d.dot(axes[1]), d.dot(axes[2]));
                let dir = Vec3::new(
                    ray.dir.dot(axes[0]),
                    ray.dir.dot(axes[1]),
                    ray.dir.dot(axes[2]),
                );
                let local = Ray::new(o, dir);
                slab_hit(local.origin, local.inv_dir, -half, half, t_min)?
            }
            Analytic::Capsule { a, b, radius } => capsule_hit(ray, a, b, radius, t_min)?,
            // Intersected by the world, which holds the triangles.
            Analytic::Mesh { .. } => return None,
        };
        (t < t_max).then_some(t)
    }

    /// Outward unit normal at the surface point `p`.
    #[inline]
    pub fn normal(&self, p: Vec3) -> Vec3 {
        match *self {
            // p lies on the sphere, so dividing by the radius normalises (no square root).
            Analytic::Sphere { center, radius } if radius > 0.0 => (p - center) * radius.recip(),
            Analytic::Sphere { .. } => Vec3::Y,
            Analytic::Box { min, max } => box_normal(p - 0.5 * (min + max), 0.5 * (max - min)),
            Analytic::Oriented { center, axes, half } => {
                let d = p - center;
                let local = Vec3::new(d.dot(axes[0]), d.dot(axes[1]), d.dot(axes[2]));
                let n = box_normal(local, half);
                axes[0] * n.x + axes[1] * n.y + axes[2] * n.z
            }
            Analytic::Capsule { a, b, .. } => {
                let ab = b - a;
                let len2 = ab.length_squared();
                let t = if len2 > 0.0 {
                    ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                (p - (a + t * ab)).normalize_or(Vec3::Y)
            }
            // Shaded by the world, which holds the triangles.
            Analytic::Mesh { .. } => Vec3::Y,
        }
    }
}

/// An infinite plane: the render form of a half-space solid (kept outside the BVH).
#[derive(Debug, Clone, Copy)]
pub struct Plane {
    /// A point on the plane.
    pub point: Vec3,
    /// Unit normal pointing out of the solid.
    pub normal: Vec3,
}

impl Plane {
    /// Intersection parameter in `(t_min, t_max)`.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<f32> {
        let denom = ray.dir.dot(self.normal);
        if denom.abs() < 1e-12 {
            return None;
        }
        let t = (self.point - ray.origin).dot(self.normal) / denom;
        (t > t_min && t < t_max).then_some(t)
    }
}

/// Nearest parameter beyond `t_min` where the ray `oc + t·d` (origin relative to the centre, `d`
/// unit) meets the sphere of `radius` about the origin.
#[inline(always)]
pub(crate) fn sphere_hit(oc: Vec3, d: Vec3, radius: f32, t_min: f32) -> Option<f32> {
    let b = oc.dot(d);
    // Distance² from the centre to the line, computed stably (Haines et al., Ray Tracing Gems 7).
    let f = oc - b * d;
    let disc = radius * radius - f.length_squared();
    if disc < 0.0 {
        return None;
    }
    let c = oc.length_squared() - radius * radius;
    let q = -b - disc.sqrt().copysign(b);
    let (t0, t1) = if q != 0.0 { (c / q, q) } else { (0.0, 0.0) };
    let (t0, t1) = if t0 <= t1 { (t0, t1) } else { (t1, t0) };
    if t0 > t_min {
        Some(t0)
    } else if t1 > t_min {
        Some(t1)
    } else {
        None
    }
}

/// Nearest parameter beyond `t_min` where the ray from `o` with reciprocal direction `inv`
/// meets the surface of the box `min`–`max` (its exit when it starts inside).
#[inline(always)]
pub(crate) fn slab_hit(o: Vec3, inv: Vec3, min: Vec3, max: Vec3, t_min: f32) -> Option<f32> {
    let t0 = (min - o) * inv;
    let t1 = (max - o) * inv;
    let near = t0.min(t1).max_element();
    let far = t0.max(t1).min_element();
    if near > far {
        return None;
    }
    if near > t_min {
        Some(near)
    } else if far > t_min {
        Some(far)
    } else {
        None
    }
}

/// Normal of the face nearest to the box-local point `local` (the face the hit lies on).
#[inline]
fn box_normal(local: Vec3, half: Vec3) -> Vec3 {
    // Distance to the nearer face on each axis; no division.
    let q = -(half - local.abs()).abs();
    if q.x >= q.y && q.x >= q.z {
        Vec3::X * local.x.signum()
    } else if q.y >= q.z {
        Vec3::Y * local.y.signum()
    } else {
        Vec3::Z * local.z.signum()
    }
}

fn capsule_hit(ray: &Ray, a: Vec3, b: Vec3, radius: f32, t_min: f32) -> Option<f32> {
    let mut best = f32::INFINITY;
    let mut consider = |t: f32| {
        if t > t_min && t < best {
            best = t;
        }
    };
    let ab = b - a;
    let len = ab.length();
    let r2 = radius * radius;
    // End caps (spheres): only the parts beyond the segment's ends count.
    for (c, beyond) in [(a, -1.0f32), (b, 1.0f32)] {
        let oc = ray.origin - c;
        let bq = oc.dot(ray.dir);
        let disc = bq * bq - (oc.length_squared() - r2);
        if disc >= 0.0 {
            let s = disc.sqrt();
            for t in [-bq - s, -bq + s] {
                let p = ray.at(t);
                let along = (p - a).dot(ab);
                let ok = if len == 0.0 {
                    true
                } else if beyond < 0.0 {
                    along <= 0.0
                } else {
                    along >= len * len
                };
                if ok {
                    consider(t);
                }
            }
        }
    }
    if len > 0.0 {
        let axis = ab / len;
        let oc = ray.origin - a;
        let d_perp = ray.dir - ray.dir.dot(axis) * axis;
        let o_perp = oc - oc.dot(axis) * axis;
        let qa = d_perp.length_squared();
        if qa > 1e-12 {
            let qb = d_perp.dot(o_perp);
            let qc = o_perp.length_squared() - r2;
            let disc = qb * qb - qa * qc;
            if disc >= 0.0 {
                let s = disc.sqrt();
                for t in [(-qb - s) / qa, (-qb + s) / qa] {
                    let along = (ray.at(t) - a).dot(axis);
                    if (0.0..=len).contains(&along) {
                        consider(t);
                    }
                }
            }
        }
    }
    best.is_finite().then_some(best)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triangle_hit_and_miss() {
        let tri = TriAccel::new(Vec3::ZERO, Vec3::X, Vec3::Y);
        let r = Ray::new(Vec3::new(0.2, 0.2, 1.0), -Vec3::Z);
        let (t, u, v) = tri.intersect(&r, 0.0, 10.0).expect("hit");
        assert!((t - 1.0).abs() < 1e-6 && (u - 0.2).abs() < 1e-6 && (v - 0.2).abs() < 1e-6);
        let back = Ray::new(Vec3::new(0.2, 0.2, -1.0), Vec3::Z);
        assert!(tri.intersect(&back, 0.0, 10.0).is_some(), "two-sided");
        let miss = Ray::new(Vec3::new(0.8, 0.8, 1.0), -Vec3::Z);
        assert!(tri.intersect(&miss, 0.0, 10.0).is_none());
        assert!(tri.intersect(&r, 0.0, 0.5).is_none());
    }

    #[test]
    fn sphere_from_outside_and_inside() {
        let s = Analytic::Sphere {
            center: Vec3::ZERO,
            radius: 1.0,
        };
        let r = Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z);
        assert!((s.intersect(&r, 0.0, 100.0).unwrap() - 4.0).abs() < 1e-5);
        let inside = Ray::new(Vec3::ZERO, Vec3::X);
        assert!((s.intersect(&inside, 0.0, 100.0).unwrap() - 1.0).abs() < 1e-6);
        assert!((s.normal(Vec3::X) - Vec3::X).length() < 1e-6);
    }

    #[test]
    fn boxes_plates_capsules_planes() {
        let b = Analytic::from_shape(&Shape::Box {
            min: Vec3::ZERO,
            max: Vec3::ONE,
        })
        .unwrap();
        let r = Ray::new(Vec3::new(0.5, 3.0, 0.5), -Vec3::Y);
        let t = b.intersect(&r, 0.0, 100.0).unwrap();
        assert!((t - 2.0).abs() < 1e-6);
        assert_eq!(b.normal(r.at(t)), Vec3::Y);
        let inside = Ray::new(Vec3::splat(0.5), Vec3::X);
        assert!((b.intersect(&inside, 0.0, 100.0).unwrap() - 0.5).abs() < 1e-6);

        let plate = Analytic::from_shape(&Shape::Plate {
            center: Vec3::ZERO,
            u: Vec3::new(1.0, 1.0, 0.0),
            v: Vec3::Z,
            thickness: 0.2,
        })
        .unwrap();
        let n = Vec3::new(1.0, -1.0, 0.0).normalize();
        let r = Ray::new(-n * 3.0, n);
        let t = plate.intersect(&r, 0.0, 100.0).unwrap();
        assert!((t - 2.9).abs() < 1e-5, "t = {t}");
        assert!((plate.normal(r.at(t)).dot(n) + 1.0).abs() < 1e-5);

        let cap = Analytic::Capsule {
            a: Vec3::ZERO,
            b: Vec3::new(2.0, 0.0, 0.0),
            radius: 0.5,
        };
        let down = Ray::new(Vec3::new(1.0, 2.0, 0.0), -Vec3::Y);
        assert!((cap.intersect(&down, 0.0, 100.0).unwrap() - 1.5).abs() < 1e-5);
        let end = Ray::new(Vec3::new(5.0, 0.0, 0.0), -Vec3::X);
        assert!((cap.intersect(&end, 0.0, 100.0).unwrap() - 2.5).abs() < 1e-5);
        let from_inside = Ray::new(Vec3::new(1.0, 0.0, 0.0), Vec3::X);
        assert!((cap.intersect(&from_inside, 0.0, 100.0).unwrap() - 1.5).abs() < 1e-5);

        let floor = Plane {
            point: Vec3::ZERO,
            normal: Vec3::Y,
        };
        assert!((floor.intersect(&down, 0.0, 100.0).unwrap() - 2.0).abs() < 1e-6);
    }
}
