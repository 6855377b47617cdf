//! Solids on scripted paths: a solid's pose as one pure function of the time t, shared by the
//! solver (where the wall is and how fast it moves), the mesher (where the surface is clipped)
//! and the renderer (where the solid is drawn), so the three never disagree about a wall.
//!
//! A solid's TOML shape is its rest pose. Its pose at t is a rigid motion `p ↦ R p + T` from
//! the rest frame to the world, given either by `motion` keyframes or by a constant `spin`:
//! - keyframes hold a translation (metres) and a rotation about the solid's pivot (by default
//!   the centre of the rest shape's bounding box; the origin for a half-space). Between two
//!   keyframes the translation is interpolated linearly and the rotation by spherical linear
//!   interpolation (slerp, Shoemake 1985), which turns at a constant angular velocity the short
//!   way round (less than 180° per segment). Before the first and after the last keyframe the
//!   pose is held and the solid is at rest;
//! - a spin turns the solid at a constant rate about an axis through a centre point, starting
//!   from the rest pose at t = 0.
//!
//! The velocity of a material point is the rigid velocity `v + ω × (x − c(t))` of the same
//! interpolation: `v` the segment's constant translation rate, `ω` its constant angular velocity
//! and `c(t)` the pivot's world position, so it equals the time derivative of the pose.

use glam::{Quat, Vec3};
use serde::{Deserialize, Serialize};

use crate::config::Solid;
use crate::shape::{Aabb, MeshSolid, Shape, plate_frame};

/// A rigid motion from a solid's rest frame to the world: `p ↦ rotation · p + translation`.
/// The default is the rest pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// Unit rotation quaternion.
    pub rotation: Quat,
    /// Translation in metres, applied after the rotation.
    pub translation: Vec3,
}

impl Pose {
    /// The rest pose: no rotation, no translation.
    pub const IDENTITY: Pose = Pose {
        rotation: Quat::IDENTITY,
        translation: Vec3::ZERO,
    };

    /// A rotation by `rotation` about `pivot` followed by a translation by `translate`.
    pub fn about(pivot: Vec3, rotation: Quat, translate: Vec3) -> Pose {
        if rotation == Quat::IDENTITY {
            // Exactly the written translation: no rounding through the pivot.
            return Pose {
                rotation,
                translation: translate,
            };
        }
        Pose {
            rotation,
            translation: pivot + translate - rotation * pivot,
        }
    }

    /// Maps a rest-frame point to the world.
    pub fn apply(&self, point: Vec3) -> Vec3 {
        self.rotation * point + self.translation
    }

    /// Maps a rest-frame direction (or normal) to the world: rotation only.
    pub fn apply_vector(&self, v: Vec3) -> Vec3 {
        self.rotation * v
    }

    /// Maps a world point back to the rest frame.
    pub fn inverse_apply(&self, point: Vec3) -> Vec3 {
        self.rotation.inverse() * (point - self.translation)
    }

    /// Maps a world direction back to the rest frame.
    pub fn inverse_apply_vector(&self, v: Vec3) -> Vec3 {
        self.rotation.inverse() * v
    }

    /// Whether this is exactly the rest pose.
    pub fn is_identity(&self) -> bool {
        self.rotation == Quat::IDENTITY && self.translation == Vec3::ZERO
    }
}

impl Default for Pose {
    fn default() -> Pose {
        Pose::IDENTITY
    }
}

/// A rotation as written in TOML: axis–angle or Euler angles.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Rotation {
    /// `rotate = { axis = [x, y, z], degrees = a }`: `a` degrees right-handed about `axis`.
    AxisAngle(AxisAngle),
    /// `rotate = [rx, ry, rz]`: degrees about the world x axis first, then y, then z
    /// (extrinsic x–y–z; the matrix is `Rz · Ry · Rx`).
    Euler([f64; 3]),
}

/// A rotation by an angle about an axis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxisAngle {
    /// Rotation axis (normalised on use; must not be zero).
    pub axis: Vec3,
    /// Angle in degrees, right-handed about `axis`.
    pub degrees: f64,
}

impl Rotation {
    /// The unit quaternion of this rotation (identity for a zero axis).
    pub fn quat(&self) -> Quat {
        match *self {
            Rotation::AxisAngle(AxisAngle { axis, degrees }) => {
                let axis = axis.normalize_or_zero();
                if axis == Vec3::ZERO {
                    return Quat::IDENTITY;
                }
                Quat::from_axis_angle(axis, degrees.to_radians() as f32)
            }
            Rotation::Euler([x, y, z]) => {
                Quat::from_rotation_z(z.to_radians() as f32)
                    * Quat::from_rotation_y(y.to_radians() as f32)
                    * Quat::from_rotation_x(x.to_radians() as f32)
            }
        }
    }
}

/// One keyframe of `motion`: the pose at time `t`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Keyframe {
    /// Time in seconds (keyframes strictly increasing).
    pub t: f64,
    /// Translation from the rest pose in metres. Default zero.
    #[serde(default)]
    pub translate: Vec3,
    /// Rotation about the solid's pivot, applied before the translation. Default none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotate: Option<Rotation>,
}

impl Keyframe {
    fn quat(&self) -> Quat {
        self.rotate.map_or(Quat::IDENTITY, |r| r.quat())
    }
}

/// A constant rotation: `spin = { axis = [0, 1, 0], center = [x, y, z], degrees_per_second = w }`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spin {
    /// Rotation axis (normalised on use; must not be zero).
    pub axis: Vec3,
    /// A point on the axis in metres. Default: the solid's pivot.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub center: Option<Vec3>,
    /// Turning rate in degrees per second, right-handed about `axis`.
    pub degrees_per_second: f64,
}

/// The part of a motion that applies at one time: which keyframe segment, and where in it.
enum Segment<'a> {
    /// Before the first or after the last keyframe (or a single keyframe): the pose is held.
    Hold(&'a Keyframe),
    /// Between keyframes `a` and `b`, at fraction `s` in [0, 1).
    Between(&'a Keyframe, &'a Keyframe, f32),
}

fn segment(keys: &[Keyframe], t: f64) -> Option<Segment<'_>> {
    let first = keys.first()?;
    let last = keys.last()?;
    if t.is_nan() || t < first.t {
        return Some(Segment::Hold(first));
    }
    if t >= last.t {
        return Some(Segment::Hold(last));
    }
    // The last keyframe with a.t <= t; the search is over a short sorted list.
    let i = keys.partition_point(|k| k.t <= t).saturating_sub(1);
    let (a, b) = (&keys[i], &keys[(i + 1).min(keys.len() - 1)]);
    let span = b.t - a.t;
    if span <= 0.0 {
        return Some(Segment::Hold(b));
    }
    Some(Segment::Between(a, b, ((t - a.t) / span) as f32))
}

/// The rotation `q_b · q_a⁻¹` taken the short way round, as an angular velocity over `dt`.
fn angular_velocity(qa: Quat, qb: Quat, dt: f64) -> Vec3 {
    let mut rel = qb * qa.inverse();
    if rel.w < 0.0 {
        rel = -rel;
    }
    let (axis, angle) = rel.to_axis_angle();
    if !angle.is_finite() || angle == 0.0 {
        return Vec3::ZERO;
    }
    axis * (f64::from(angle) / dt) as f32
}

impl Solid {
    /// The point keyframe rotations turn about in the rest frame: `pivot` if given, else the
    /// centre of the rest shape's bounds (the plane's point for a half-space).
    pub fn motion_pivot(&self) -> Vec3 {
        if let Some(p) = self.pivot {
            return p;
        }
        match (&self.shape, self.shape.bounds()) {
            (_, Some(b)) => b.center(),
            (Shape::HalfSpace { point, .. }, None) => *point,
            (_, None) => Vec3::ZERO,
        }
    }

    /// Whether the solid's pose changes with time.
    pub fn is_moving(&self) -> bool {
        if let Some(s) = &self.spin {
            return s.degrees_per_second != 0.0 && s.axis.length_squared() > 0.0;
        }
        self.motion
            .windows(2)
            .any(|w| w[0].translate != w[1].translate || w[0].quat() != w[1].quat())
    }

    /// Whether the solid has any motion at all (moving, or a single keyframe that offsets it).
    pub fn has_motion(&self) -> bool {
        self.spin.is_some() || !self.motion.is_empty()
    }

    /// The pose at time `t` seconds: identity without motion.
    pub fn pose_at(&self, t: f64) -> Pose {
        if let Some(spin) = &self.spin {
            let center = spin.center.unwrap_or_else(|| self.motion_pivot());
            let axis = spin.axis.normalize_or_zero();
            if axis == Vec3::ZERO || !t.is_finite() {
                return Pose::IDENTITY;
            }
            // Reduce the angle in f64 so long runs keep f32 precision.
            let angle = (spin.degrees_per_second * t).rem_euclid(360.0).to_radians();
            let q = Quat::from_axis_angle(axis, angle as f32);
            return Pose::about(center, q, Vec3::ZERO);
        }
        let pivot = self.motion_pivot();
        match segment(&self.motion, t) {
            None => Pose::IDENTITY,
            Some(Segment::Hold(k)) => Pose::about(pivot, k.quat(), k.translate),
            Some(Segment::Between(a, b, s)) => {
                let (qa, qb) = (a.quat(), b.quat());
                let q = if qa == qb { qa } else { qa.slerp(qb, s) };
                let translate = a.translate.lerp(b.translate, s);
                Pose::about(pivot, q, translate)
            }
        }
    }

    /// The velocity in m/s at time `t` of the solid's material point now at `world_point`: the
    /// rigid velocity `v + ω × (x − c)` of the interpolation (zero while the pose is held).
    pub fn velocity_at(&self, world_point: Vec3, t: f64) -> Vec3 {
        let (linear, omega, center) = self.rigid_rates(t);
        linear + omega.cross(world_point - center)
    }

    /// Linear velocity of the pivot, angular velocity (rad/s) and the pivot's world position.
    fn rigid_rates(&self, t: f64) -> (Vec3, Vec3, Vec3) {
        if let Some(spin) = &self.spin {
            let center = spin.center.unwrap_or_else(|| self.motion_pivot());
            let omega = spin.axis.normalize_or_zero() * spin.degrees_per_second.to_radians() as f32;
            return (Vec3::ZERO, omega, center);
        }
        let pivot = self.motion_pivot();
        match segment(&self.motion, t) {
            Some(Segment::Between(a, b, s)) => {
                let dt = b.t - a.t;
                let linear = (b.translate - a.translate) / dt as f32;
                let omega = angular_velocity(a.quat(), b.quat(), dt);
                (linear, omega, pivot + a.translate.lerp(b.translate, s))
            }
            _ => (Vec3::ZERO, Vec3::ZERO, pivot),
        }
    }

    /// The solid's shape at its pose at time `t`, in world coordinates.
    pub fn shape_at(&self, t: f64) -> Shape {
        self.shape.posed(&self.pose_at(t))
    }

    /// A box holding the solid at every time in `[t0, t1]`; `None` for a half-space.
    /// Exact hull for pure translation; with rotation, the ball the rest bounds sweep about
    /// the pivot, moved along the path.
    pub fn world_bounds(&self, t0: f64, t1: f64) -> Option<Aabb> {
        let rest = self.shape.bounds()?;
        if !self.has_motion() {
            return Some(rest);
        }
        let mut out = Aabb::empty();
        if let Some(spin) = &self.spin {
            let center = spin.center.unwrap_or_else(|| self.motion_pivot());
            let r = farthest_corner(&rest, center);
            out.grow(center - Vec3::splat(r));
            out.grow(center + Vec3::splat(r));
            return Some(out);
        }
        let pivot = self.motion_pivot();
        let r = farthest_corner(&rest, pivot);
        let mut times: Vec<f64> = vec![t0, t1];
        times.extend(
            self.motion
                .iter()
                .map(|k| k.t)
                .filter(|&t| t > t0 && t < t1),
        );
        times.sort_by(f64::total_cmp);
        for w in times.windows(2) {
            let mid = 0.5 * (w[0] + w[1]);
            let (_, omega, _) = self.rigid_rates(mid);
            for &t in w {
                let pose = self.pose_at(t);
                if omega == Vec3::ZERO {
                    grow_posed_box(&mut out, &rest, &pose);
                } else {
                    let c = pose.apply(pivot);
                    out.grow(c - Vec3::splat(r));
                    out.grow(c + Vec3::splat(r));
                }
            }
        }
        Some(out)
    }
}

/// Distance from `p` to the farthest corner of `b`.
fn farthest_corner(b: &Aabb, p: Vec3) -> f32 {
    (b.min - p).abs().max((b.max - p).abs()).length()
}

/// Grows `out` by the eight corners of `b` moved by `pose`.
fn grow_posed_box(out: &mut Aabb, b: &Aabb, pose: &Pose) {
    for i in 0..8 {
        out.grow(pose.apply(b.corner(i)));
    }
}

/// World-space signed distance of `shape` at `pose`: the rest shape's distance at the point
/// mapped back into the rest frame (a rigid motion keeps distances).
pub fn posed_signed_distance(shape: &Shape, pose: &Pose, p: Vec3) -> f32 {
    shape.signed_distance(pose.inverse_apply(p))
}

impl Shape {
    /// The same solid moved by `pose`, as a world-space shape of the same kind where one exists:
    /// a rotated box becomes the equivalent plate (centre, half-edges, thickness); every other
    /// kind keeps its kind. The identity pose returns the shape unchanged, bit for bit.
    pub fn posed(&self, pose: &Pose) -> Shape {
        if pose.is_identity() {
            return self.clone();
        }
        match *self {
            Shape::HalfSpace { point, normal } => Shape::HalfSpace {
                point: pose.apply(point),
                normal: pose.apply_vector(normal),
            },
            Shape::Box { min, max } if pose.rotation == Quat::IDENTITY => Shape::Box {
                min: min + pose.translation,
                max: max + pose.translation,
            },
            Shape::Box { min, max } => {
                let half = 0.5 * (max - min);
                Shape::Plate {
                    center: pose.apply(0.5 * (min + max)),
                    u: pose.apply_vector(Vec3::X * half.x),
                    v: pose.apply_vector(Vec3::Y * half.y),
                    thickness: 2.0 * half.z,
                }
            }
            Shape::Sphere { center, radius } => Shape::Sphere {
                center: pose.apply(center),
                radius,
            },
            Shape::Capsule { a, b, radius } => Shape::Capsule {
                a: pose.apply(a),
                b: pose.apply(b),
                radius,
            },
            Shape::Plate {
                center,
                u,
                v,
                thickness,
            } => {
                // Rotate the orthogonalised frame so the posed plate keeps its exact extent.
                let (eu, ev, _) = plate_frame(u, v);
                Shape::Plate {
                    center: pose.apply(center),
                    u: pose.apply_vector(eu * u.length()),
                    v: pose.apply_vector(ev * v.length()),
                    thickness,
                }
            }
            // The triangles are shared, not copied: the posed mesh carries the pose, composed
            // after the one it already has, and maps every query into the triangles' frame.
            Shape::Mesh(ref m) => Shape::Mesh(MeshSolid {
                pose: Pose {
                    rotation: pose.rotation * m.pose.rotation,
                    translation: pose.apply(m.pose.translation),
                },
                ..m.clone()
            }),
        }
    }
}

/// Every solid's shape at its pose at time `t` (the list the mesher and renderer consume).
pub fn shapes_at(solids: &[Solid], t: f64) -> Vec<Shape> {
    solids.iter().map(|s| s.shape_at(t)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn solid(text: &str) -> Solid {
        toml::from_str(text).expect("solid parses")
    }

    fn close(a: Vec3, b: Vec3, tol: f32) -> bool {
        (a - b).length() <= tol
    }

    const SLIDER: &str = r#"
        shape = { kind = "box", min = [-0.1, -0.1, -0.1], max = [0.1, 0.1, 0.1] }
        motion = [
            { t = 0.0 },
            { t = 1.0, translate = [1.0, 0.0, 0.0], rotate = { axis = [0, 1, 0], degrees = 90 } },
            { t = 3.0, translate = [1.0, 2.0, 0.0], rotate = [0, 90, 60] },
        ]
    "#;

    #[test]
    fn interpolates_at_and_between_keyframes_and_holds_outside() {
        let s = solid(SLIDER);
        assert!(s.is_moving());
        assert_eq!(s.pose_at(-1.0), Pose::IDENTITY);
        assert_eq!(s.pose_at(0.0), Pose::IDENTITY);
        let at1 = s.pose_at(1.0);
        assert!(close(at1.translation, Vec3::X, 1e-6));
        assert!(close(at1.apply(Vec3::X), Vec3::new(1.0, 0.0, -1.0), 1e-6));
        // Half way: translation half way, rotation 45° about the pivot (the box centre).
        let half = s.pose_at(0.5);
        assert!(close(
            half.apply(Vec3::ZERO),
            Vec3::new(0.5, 0.0, 0.0),
            1e-6
        ));
        let r = std::f32::consts::FRAC_1_SQRT_2;
        assert!(close(
            half.apply_vector(Vec3::X),
            Vec3::new(r, 0.0, -r),
            1e-6
        ));
        // Euler [0, 90, 60]: 90° about y, then 60° about z.
        let end = s.pose_at(3.0);
        let expect = Quat::from_rotation_z(60f32.to_radians()) * Quat::from_rotation_y(FRAC_PI_2);
        assert!(end.rotation.abs_diff_eq(expect, 1e-6) || end.rotation.abs_diff_eq(-expect, 1e-6));
        assert_eq!(s.pose_at(10.0), end);
        assert_eq!(s.velocity_at(Vec3::ONE, 10.0), Vec3::ZERO);
        assert_eq!(s.velocity_at(Vec3::ONE, -1.0), Vec3::ZERO);
    }

    use std::f32::consts::FRAC_PI_2;

    /// Central difference of the pose moving one rest point, against `velocity_at`.
    fn check_velocity(s: &Solid, rest: Vec3, t: f64) {
        let dt = 1e-3;
        let x = s.pose_at(t).apply(rest);
        let fd =
            (s.pose_at(t + dt).apply(rest) - s.pose_at(t - dt).apply(rest)) / (2.0 * dt) as f32;
        let v = s.velocity_at(x, t);
        assert!(
            close(v, fd, 2e-3 * (1.0 + fd.length())),
            "t {t}: {v} vs {fd}"
        );
    }

    #[test]
    fn velocity_is_the_time_derivative_of_the_pose() {
        let s = solid(SLIDER);
        for t in [0.2, 0.5, 0.9, 1.3, 2.0, 2.7] {
            for rest in [
                Vec3::ZERO,
                Vec3::new(0.1, -0.1, 0.1),
                Vec3::new(-0.3, 0.2, 0.5),
            ] {
                check_velocity(&s, rest, t);
            }
        }
        let spin = solid(
            r#"
            shape = { kind = "capsule", a = [0, 0, 0], b = [1, 0, 0], radius = 0.1 }
            spin = { axis = [0, 0, 2], center = [0.2, 0.0, 0.0], degrees_per_second = 45 }
            "#,
        );
        for t in [0.0, 1.0, 7.5] {
            check_velocity(&spin, Vec3::new(1.0, 0.1, 0.0), t);
        }
    }

    #[test]
    fn inverse_apply_undoes_apply() {
        let s = solid(SLIDER);
        for t in [0.25, 1.5, 2.5] {
            let pose = s.pose_at(t);
            for p in [Vec3::new(0.3, -2.0, 1.0), Vec3::new(-5.0, 0.1, 0.0)] {
                assert!(close(pose.inverse_apply(pose.apply(p)), p, 1e-5));
                assert!(close(pose.apply(pose.inverse_apply(p)), p, 1e-5));
                let d = Vec3::new(0.2, 0.4, -0.1);
                assert!(close(
                    pose.inverse_apply_vector(pose.apply_vector(d)),
                    d,
                    1e-6
                ));
            }
        }
    }

    #[test]
    fn spin_turns_about_its_centre_at_its_rate() {
        let s = solid(
            r#"
            shape = { kind = "sphere", center = [1, 0, 0], radius = 0.1 }
            spin = { axis = [0, 1, 0], center = [0, 0, 0], degrees_per_second = 90 }
            "#,
        );
        assert!(s.is_moving());
        let c = |t: f64| s.pose_at(t).apply(Vec3::X);
        assert!(close(c(0.0), Vec3::X, 1e-6));
        assert!(close(c(1.0), -Vec3::Z, 1e-6));
        assert!(close(c(2.0), -Vec3::X, 1e-6));
        // 1000 turns later the f64 angle reduction keeps the position exact to f32 precision.
        assert!(close(c(4000.0 + 1.0), -Vec3::Z, 1e-5));
        let v = s.velocity_at(Vec3::X, 0.0);
        assert!(close(v, -Vec3::Z * FRAC_PI_2, 1e-6));
        let Shape::Sphere { center, .. } = s.shape_at(1.0) else {
            panic!("a posed sphere stays a sphere");
        };
        assert!(close(center, -Vec3::Z, 1e-6));
    }

    #[test]
    fn posed_shapes_keep_the_distance_of_the_rest_shape() {
        let s = solid(SLIDER);
        let pose = s.pose_at(2.2);
        let shapes = [
            s.shape.clone(),
            Shape::Sphere {
                center: Vec3::new(0.3, 0.0, 0.1),
                radius: 0.2,
            },
            Shape::Capsule {
                a: Vec3::ZERO,
                b: Vec3::Y,
                radius: 0.1,
            },
            Shape::Plate {
                center: Vec3::ZERO,
                u: Vec3::new(0.3, 0.1, 0.0),
                v: Vec3::new(0.0, 0.2, 0.2),
                thickness: 0.05,
            },
            Shape::HalfSpace {
                point: Vec3::Y * 0.1,
                normal: Vec3::Y,
            },
        ];
        for shape in shapes {
            let posed = shape.posed(&pose);
            for i in 0..64 {
                let f = i as f32;
                let p = Vec3::new((f * 0.37).sin(), (f * 0.71).cos(), (f * 1.3).sin()) * 1.5
                    + pose.translation;
                let want = posed_signed_distance(&shape, &pose, p);
                let got = posed.signed_distance(p);
                assert!(
                    (want - got).abs() < 1e-5,
                    "{}: {want} vs {got}",
                    shape.kind()
                );
            }
        }
        assert_eq!(s.shape.posed(&Pose::IDENTITY), s.shape);
    }

    #[test]
    fn a_posed_mesh_shares_its_triangles_and_keeps_the_distance_of_the_rest_mesh() {
        let (v, f) = crate::trimesh::cube(Vec3::new(0.2, 0.0, 0.1), 0.3, Vec3::new(10.0, 0.0, 0.0));
        let mesh = crate::TriMesh::new(std::path::Path::new("cube"), v, f).expect("closed");
        let rest = Shape::Mesh(MeshSolid::from_geometry("cube", mesh));
        let s = solid(SLIDER);
        let (a, b) = (s.pose_at(0.7), s.pose_at(2.2));
        let posed = rest.posed(&a);
        let (Shape::Mesh(r), Shape::Mesh(m)) = (&rest, &posed) else {
            panic!("a posed mesh stays a mesh");
        };
        let (Some(rg), Some(mg)) = (&r.geometry, &m.geometry) else {
            panic!("loaded");
        };
        assert!(std::sync::Arc::ptr_eq(rg, mg), "the triangles are shared");
        let bounds = posed.bounds().expect("bounded");
        for p in rg.positions() {
            assert!(bounds.contains(a.apply(*p)));
        }
        // Posed twice: the second pose after the first.
        let twice = posed.posed(&b);
        for i in 0..64 {
            let f = i as f32;
            let p = Vec3::new((f * 0.37).sin(), (f * 0.71).cos(), (f * 1.3).sin()) * 0.6;
            let want = posed_signed_distance(&rest, &a, p);
            assert!((posed.signed_distance(p) - want).abs() < 1e-5, "{p}");
            let n = posed.normal(p, 1e-4);
            let want_n = a.apply_vector(rest.normal(a.inverse_apply(p), 1e-4));
            assert!(close(n, want_n, 1e-5), "{p}: {n} vs {want_n}");
            let q = b.apply(a.apply(p));
            assert!((twice.signed_distance(q) - rest.signed_distance(p)).abs() < 1e-5);
        }
        assert_eq!(rest.posed(&Pose::IDENTITY), rest);
    }

    #[test]
    fn world_bounds_hold_the_solid_along_its_path() {
        let s = solid(SLIDER);
        let b = s.world_bounds(0.0, 3.0).expect("bounded");
        for i in 0..=300 {
            let t = f64::from(i) * 0.01;
            let rest = s.shape.bounds().expect("bounded");
            let pose = s.pose_at(t);
            let mut posed = Aabb::empty();
            grow_posed_box(&mut posed, &rest, &pose);
            assert!(b.contains(posed.min) && b.contains(posed.max), "t {t}");
        }
        let still = solid(r#"shape = { kind = "sphere", center = [1, 0, 0], radius = 0.1 }"#);
        assert!(!still.is_moving() && !still.has_motion());
        assert_eq!(still.world_bounds(0.0, 1.0), still.shape.bounds());
        assert_eq!(still.pose_at(1.0), Pose::IDENTITY);
    }
}
