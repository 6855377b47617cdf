//! Solid shapes and their signed distance, shared by every stage: the solver pushes particles out
//! along the gradient (thesis §2.3.3), the mesher clips the surface against them, the renderer
//! draws them. Signed distance is negative inside the solid, positive outside, in metres.

use std::path::PathBuf;
use std::sync::Arc;

use glam::Vec3;
use serde::{Deserialize, Serialize};

use crate::motion::Pose;
use crate::trimesh::TriMesh;

/// An axis-aligned box given by its corners (metres).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Aabb {
    /// Lower corner.
    pub min: Vec3,
    /// Upper corner.
    pub max: Vec3,
}

impl Aabb {
    /// The box with these corners.
    pub fn new(min: Vec3, max: Vec3) -> Self {
        Aabb { min, max }
    }

    /// An empty box that any `grow` replaces.
    pub fn empty() -> Self {
        Aabb {
            min: Vec3::splat(f32::INFINITY),
            max: Vec3::splat(f32::NEG_INFINITY),
        }
    }

    /// Extends the box to contain `p`.
    pub fn grow(&mut self, p: Vec3) {
        self.min = self.min.min(p);
        self.max = self.max.max(p);
    }

    /// Edge lengths.
    pub fn size(&self) -> Vec3 {
        self.max - self.min
    }

    /// Centre point.
    pub fn center(&self) -> Vec3 {
        0.5 * (self.min + self.max)
    }

    /// Whether `p` lies inside or on the box.
    pub fn contains(&self, p: Vec3) -> bool {
        p.cmpge(self.min).all() && p.cmple(self.max).all()
    }

    /// Corner `i` (0..8, bit k set: the max side on axis k).
    pub fn corner(&self, i: u32) -> Vec3 {
        Vec3::new(
            if i & 1 == 0 { self.min.x } else { self.max.x },
            if i & 2 == 0 { self.min.y } else { self.max.y },
            if i & 4 == 0 { self.min.z } else { self.max.z },
        )
    }

    /// Whether the box has positive extent on every axis.
    pub fn is_valid(&self) -> bool {
        self.min.is_finite() && self.max.is_finite() && self.max.cmpgt(self.min).all()
    }

    /// Volume in m³.
    pub fn volume(&self) -> f32 {
        let s = self.size().max(Vec3::ZERO);
        s.x * s.y * s.z
    }

    /// Signed distance to the box's boundary, negative inside (exact, Quílez).
    pub fn signed_distance(&self, p: Vec3) -> f32 {
        let c = self.center();
        let half = 0.5 * self.size();
        let q = (p - c).abs() - half;
        q.max(Vec3::ZERO).length() + q.max_element().min(0.0)
    }
}

/// A closed triangle mesh as a solid, `{ kind = "mesh", path = "model.obj" }`: the file's
/// coordinates are scaled about the origin, rotated (degrees about x, then y, then z) and
/// translated. The file must hold a closed, consistently wound surface with no zero-area triangle
/// (see [`crate::trimesh`]); its geometry is loaded when the scene is ([`crate::Scene::load_solid_meshes`]).
#[derive(Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshSolid {
    /// Mesh file, OBJ or PLY, relative to the scene file's directory (an absolute path is used as
    /// is). Required.
    pub path: PathBuf,
    /// Uniform scale about the origin, dimensionless. Default 1.
    #[serde(default = "one")]
    pub scale: f32,
    /// Rotation in degrees about x, then y, then z, applied after `scale`. Default 0.
    #[serde(default)]
    pub rotate: Vec3,
    /// Translation in metres, applied last. Default 0.
    #[serde(default)]
    pub translate: Vec3,
    /// Whether the renderer shades it with interpolated vertex normals (angle-weighted) instead
    /// of each triangle's own normal. Default false.
    #[serde(default)]
    pub smooth: bool,
    /// The loaded, checked geometry (`None` until the scene's meshes are loaded: the solid is then
    /// empty).
    #[serde(skip)]
    pub geometry: Option<Arc<TriMesh>>,
    /// Where the geometry is in the world: the identity for the shape as written, a moving
    /// solid's pose once [`Shape::posed`] has placed it. The triangles stay in the file's
    /// (transformed) frame and are shared; every query maps the point into that frame.
    #[serde(skip)]
    pub pose: Pose,
}

fn one() -> f32 {
    1.0
}

impl MeshSolid {
    /// A mesh solid with the given geometry already in place (the file is not read).
    pub fn from_geometry(path: impl Into<PathBuf>, mesh: TriMesh) -> Self {
        MeshSolid {
            path: path.into(),
            scale: 1.0,
            rotate: Vec3::ZERO,
            translate: Vec3::ZERO,
            smooth: false,
            geometry: Some(Arc::new(mesh)),
            pose: Pose::IDENTITY,
        }
    }

    /// `p` in the geometry's own frame.
    #[inline]
    fn local(&self, p: Vec3) -> Vec3 {
        if self.pose.is_identity() {
            p
        } else {
            self.pose.inverse_apply(p)
        }
    }

    /// A direction of the geometry's own frame in the world.
    #[inline]
    fn world_vector(&self, v: Vec3) -> Vec3 {
        if self.pose.is_identity() {
            v
        } else {
            self.pose.apply_vector(v)
        }
    }

    /// Signed distance in metres from the world point `p`, negative inside (infinite while the
    /// geometry is not loaded).
    pub fn signed_distance(&self, p: Vec3) -> f32 {
        self.geometry
            .as_ref()
            .map_or(f32::INFINITY, |g| g.signed_distance(self.local(p)))
    }

    /// Signed distance and outward unit normal (world frame) of the nearest surface point to the
    /// world point `p`, if the surface lies within `radius` metres
    /// ([`TriMesh::distance_and_normal`] in the geometry's frame, the normal turned back).
    pub fn distance_and_normal(&self, p: Vec3, radius: f32) -> Option<(f32, Vec3)> {
        let (d, n) = self
            .geometry
            .as_ref()?
            .distance_and_normal(self.local(p), radius)?;
        Some((d, self.world_vector(n)))
    }

    /// The flat and smooth unit normals (world frame) at the surface point `p`
    /// ([`TriMesh::normals_at`] in the geometry's frame).
    pub fn normals_at(&self, p: Vec3) -> Option<(Vec3, Vec3)> {
        let (ng, ns) = self.geometry.as_ref()?.normals_at(self.local(p));
        Some((self.world_vector(ng), self.world_vector(ns)))
    }

    /// A world box holding the posed geometry: the geometry's own bounds, their eight corners
    /// moved by the pose.
    pub fn bounds(&self) -> Aabb {
        let Some(g) = self.geometry.as_ref() else {
            return Aabb::new(self.translate, self.translate);
        };
        let b = g.bounds();
        if self.pose.is_identity() {
            return b;
        }
        let mut out = Aabb::empty();
        for i in 0..8 {
            out.grow(self.pose.apply(b.corner(i)));
        }
        out
    }

    /// The vertex positions in the world (the geometry's own, moved by the pose); empty while
    /// the geometry is not loaded.
    pub fn world_positions(&self) -> Vec<Vec3> {
        self.geometry.as_ref().map_or(Vec::new(), |g| {
            g.positions().iter().map(|&p| self.pose.apply(p)).collect()
        })
    }
}

impl std::fmt::Debug for MeshSolid {
    /// The file and transform, the pose when posed, and the geometry's size (not its triangles).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let mut d = f.debug_struct("MeshSolid");
        d.field("path", &self.path)
            .field("scale", &self.scale)
            .field("rotate", &self.rotate)
            .field("translate", &self.translate)
            .field("smooth", &self.smooth);
        // Only a posed mesh shows its pose: a scene's text (which fingerprints render
        // checkpoints) stays as it was for the shapes as written.
        if !self.pose.is_identity() {
            d.field("pose", &self.pose);
        }
        d.field(
            "triangles",
            &self.geometry.as_ref().map(|g| g.triangles().len()),
        )
        .finish()
    }
}

impl PartialEq for MeshSolid {
    /// Two mesh solids are equal when they name the same file with the same transform (the
    /// geometry follows from those).
    fn eq(&self, other: &Self) -> bool {
        self.path == other.path
            && self.scale == other.scale
            && self.rotate == other.rotate
            && self.translate == other.translate
            && self.smooth == other.smooth
            && self.pose == other.pose
    }
}

/// The geometry of a solid, written in TOML as an inline table tagged by `kind`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Shape {
    /// The half-space behind an infinite plane through `point`; `normal` points out of the solid.
    HalfSpace {
        /// A point on the plane (metres).
        point: Vec3,
        /// Outward normal (normalised on use).
        normal: Vec3,
    },
    /// A solid axis-aligned box.
    Box {
        /// Lower corner (metres).
        min: Vec3,
        /// Upper corner (metres).
        max: Vec3,
    },
    /// A solid ball.
    Sphere {
        /// Centre (metres).
        center: Vec3,
        /// Radius (metres).
        radius: f32,
    },
    /// A capsule: all points within `radius` of the segment `a`–`b`.
    Capsule {
        /// One end of the axis (metres).
        a: Vec3,
        /// The other end (metres).
        b: Vec3,
        /// Radius (metres).
        radius: f32,
    },
    /// A thin rectangular plate: centre, two half-edge vectors and a thickness.
    Plate {
        /// Centre (metres).
        center: Vec3,
        /// Half of one edge as a vector (metres).
        u: Vec3,
        /// Half of the other edge as a vector (metres), perpendicular to `u`.
        v: Vec3,
        /// Full thickness along `u × v` (metres).
        thickness: f32,
    },
    /// A closed triangle mesh read from a file (see [`MeshSolid`]).
    Mesh(MeshSolid),
}

impl Shape {
    /// Signed distance from `p` to the surface, negative inside, in metres. Exact for every
    /// shape except the plate's rounded corners, where it is exact too (a box in the plate frame).
    pub fn signed_distance(&self, p: Vec3) -> f32 {
        match *self {
            Shape::HalfSpace { point, normal } => (p - point).dot(normal.normalize_or_zero()),
            Shape::Box { min, max } => Aabb { min, max }.signed_distance(p),
            Shape::Sphere { center, radius } => (p - center).length() - radius,
            Shape::Capsule { a, b, radius } => {
                let ab = b - a;
                let len2 = ab.length_squared();
                let t = if len2 > 0.0 {
                    ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                (p - (a + t * ab)).length() - radius
            }
            Shape::Plate {
                center,
                u,
                v,
                thickness,
            } => {
                let (eu, ev, en) = plate_frame(u, v);
                let d = p - center;
                let local = Vec3::new(d.dot(eu), d.dot(ev), d.dot(en));
                let half = Vec3::new(u.length(), v.length(), 0.5 * thickness);
                let q = local.abs() - half;
                q.max(Vec3::ZERO).length() + q.max_element().min(0.0)
            }
            Shape::Mesh(ref m) => m.signed_distance(p),
        }
    }

    /// The loaded triangles of a mesh solid (`None` for the analytic shapes and an unloaded mesh),
    /// in the geometry's own frame: a posed mesh ([`MeshSolid::pose`]) is queried through
    /// [`MeshSolid`]'s methods, which map the point.
    pub fn trimesh(&self) -> Option<&TriMesh> {
        match self {
            Shape::Mesh(m) => m.geometry.as_deref(),
            _ => None,
        }
    }

    /// Outward unit normal of the nearest surface point (the normalised distance gradient),
    /// estimated by central differences of step `eps` metres. Returns zero where undefined.
    pub fn normal(&self, p: Vec3, eps: f32) -> Vec3 {
        match self {
            Shape::HalfSpace { normal, .. } => return normal.normalize_or_zero(),
            Shape::Mesh(m) => {
                return m
                    .distance_and_normal(p, f32::INFINITY)
                    .map_or(Vec3::ZERO, |(_, n)| n);
            }
            _ => {}
        }
        let dx = Vec3::X * eps;
        let dy = Vec3::Y * eps;
        let dz = Vec3::Z * eps;
        Vec3::new(
            self.signed_distance(p + dx) - self.signed_distance(p - dx),
            self.signed_distance(p + dy) - self.signed_distance(p - dy),
            self.signed_distance(p + dz) - self.signed_distance(p - dz),
        )
        .normalize_or_zero()
    }

    /// Whether `p` lies inside the solid.
    pub fn contains(&self, p: Vec3) -> bool {
        self.signed_distance(p) < 0.0
    }

    /// A bounding box of the solid; half-spaces are unbounded (`None`).
    pub fn bounds(&self) -> Option<Aabb> {
        match *self {
            Shape::HalfSpace { .. } => None,
            Shape::Box { min, max } => Some(Aabb { min, max }),
            Shape::Sphere { center, radius } => Some(Aabb {
                min: center - Vec3::splat(radius),
                max: center + Vec3::splat(radius),
            }),
            Shape::Capsule { a, b, radius } => Some(Aabb {
                min: a.min(b) - Vec3::splat(radius),
                max: a.max(b) + Vec3::splat(radius),
            }),
            Shape::Plate {
                center,
                u,
                v,
                thickness,
            } => {
                let (_, _, en) = plate_frame(u, v);
                let ext = u.abs() + v.abs() + (0.5 * thickness * en).abs();
                Some(Aabb {
                    min: center - ext,
                    max: center + ext,
                })
            }
            Shape::Mesh(ref m) => Some(m.bounds()),
        }
    }

    /// Surface area in m² (for boundary particle estimates); `None` for a half-space.
    pub fn surface_area(&self) -> Option<f32> {
        use std::f32::consts::PI;
        match *self {
            Shape::HalfSpace { .. } => None,
            Shape::Box { min, max } => {
                let s = (max - min).max(Vec3::ZERO);
                Some(2.0 * (s.x * s.y + s.y * s.z + s.z * s.x))
            }
            Shape::Sphere { radius, .. } => Some(4.0 * PI * radius * radius),
            Shape::Capsule { a, b, radius } => {
                Some(4.0 * PI * radius * radius + 2.0 * PI * radius * (b - a).length())
            }
            Shape::Plate {
                u, v, thickness, ..
            } => {
                let (w, h) = (2.0 * u.length(), 2.0 * v.length());
                Some(2.0 * w * h + 2.0 * thickness * (w + h))
            }
            Shape::Mesh(ref m) => Some(m.geometry.as_ref().map_or(0.0, |g| g.area() as f32)),
        }
    }

    /// Short name of the kind, as written in TOML.
    pub fn kind(&self) -> &'static str {
        match self {
            Shape::HalfSpace { .. } => "half_space",
            Shape::Box { .. } => "box",
            Shape::Sphere { .. } => "sphere",
            Shape::Capsule { .. } => "capsule",
            Shape::Plate { .. } => "plate",
            Shape::Mesh(_) => "mesh",
        }
    }
}

/// Orthonormal frame of a plate: unit `u`, unit `v` made perpendicular to `u`, and the normal.
pub fn plate_frame(u: Vec3, v: Vec3) -> (Vec3, Vec3, Vec3) {
    let eu = u.normalize_or_zero();
    let ev = (v - v.dot(eu) * eu).normalize_or_zero();
    (eu, ev, eu.cross(ev))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_distance_and_normal() {
        let s = Shape::Sphere {
            center: Vec3::ZERO,
            radius: 1.0,
        };
        assert!((s.signed_distance(Vec3::new(2.0, 0.0, 0.0)) - 1.0).abs() < 1e-6);
        assert!((s.signed_distance(Vec3::ZERO) + 1.0).abs() < 1e-6);
        let n = s.normal(Vec3::new(0.0, 0.5, 0.0), 1e-3);
        assert!((n - Vec3::Y).length() < 1e-3);
    }

    #[test]
    fn box_distance_inside_outside_and_corner() {
        let b = Shape::Box {
            min: Vec3::ZERO,
            max: Vec3::ONE,
        };
        assert!((b.signed_distance(Vec3::splat(0.5)) + 0.5).abs() < 1e-6);
        assert!((b.signed_distance(Vec3::new(0.5, 0.5, 1.25)) - 0.25).abs() < 1e-6);
        let corner = b.signed_distance(Vec3::splat(2.0));
        assert!((corner - 3f32.sqrt()).abs() < 1e-5);
    }

    #[test]
    fn half_space_and_capsule() {
        let floor = Shape::HalfSpace {
            point: Vec3::ZERO,
            normal: Vec3::new(0.0, 2.0, 0.0),
        };
        assert!((floor.signed_distance(Vec3::new(3.0, -0.2, 1.0)) + 0.2).abs() < 1e-6);
        let c = Shape::Capsule {
            a: Vec3::ZERO,
            b: Vec3::X * 2.0,
            radius: 0.5,
        };
        assert!((c.signed_distance(Vec3::new(1.0, 1.0, 0.0)) - 0.5).abs() < 1e-6);
        assert!((c.signed_distance(Vec3::new(3.0, 0.0, 0.0)) - 0.5).abs() < 1e-6);
    }

    #[test]
    fn tilted_plate_thickness() {
        let p = Shape::Plate {
            center: Vec3::ZERO,
            u: Vec3::new(1.0, 1.0, 0.0),
            v: Vec3::Z,
            thickness: 0.1,
        };
        let n = Vec3::new(-1.0, 1.0, 0.0).normalize();
        assert!((p.signed_distance(n * 0.3) - 0.25).abs() < 1e-5);
        assert!((p.signed_distance(Vec3::ZERO) + 0.05).abs() < 1e-6);
    }
}
