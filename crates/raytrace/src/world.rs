//! The scene prepared for tracing: resolved materials and media, the liquid meshes' triangles
//! under a BVH (stored in its leaf order beside their media), the scene's bounded solids beside it
//! (tested one by one when few, else under a BVH of their own), half-spaces as infinite planes,
//! the lights ([`crate::light`]) (`docs/rendering.md` §1). It depends on nothing above it: how a
//! render traces the world (four lanes or one, photons or none) is the render driver's plan.
//!
//! Droplets (the mesh's clusters too small to mesh) are spheres among the analytic objects, after
//! the solids, under a hierarchy of their own: their surface is the interface between air and their
//! fluid's medium, so they refract, absorb and focus photons like the liquid they came from.
//!
//! Media: index 0 is air (n = 1, no absorption); fluid `i` of the scene is medium `1 + i`; each
//! transparent solid has its own medium from its material. A mesh triangle's [`FaceSides`] name the
//! media in front of and behind it, which gives the relative index of refraction at fluid–fluid
//! interfaces.

use std::sync::Arc;

use glam::Vec3;
use liquidsim_scene::{
    Checker, FaceSides, Material, Medium, Mesh, Pose, RenderSettings, Scene, Shape, Solid, TriMesh,
};

use crate::RenderError;
use crate::bvh::Bvh;
use crate::geometry::{Analytic, Plane, Ray, TriAccel, slab_hit, sphere_hit};
use crate::light::LightSource;

/// Up to this many analytic objects are tested one by one; more get their own BVH.
const SMALL_SCENE: usize = 4;

/// Index of a medium in [`World::media`]; 0 is air.
pub type MediumId = u16;

/// The optical properties of a medium.
#[derive(Debug, Clone, PartialEq)]
pub struct MediumProps {
    /// Index of refraction.
    pub ior: f32,
    /// Beer–Lambert coefficient σ = ε·c per metre and channel (eq. 3.2).
    pub sigma: Vec3,
    /// Tint multiplied into rays entering the medium.
    pub tint: Vec3,
    /// Glossy blur of surfaces bounding the medium (eq. 4.1).
    pub blur: f32,
    /// Name for ray-tree output.
    pub name: String,
}

/// A resolved surface material (Phong eq. 3.4 with Lambert diffuse and a normalised lobe).
#[derive(Debug, Clone, PartialEq)]
pub struct Mat {
    /// Name for ray-tree output.
    pub name: String,
    /// Ambient colour (multiplied by the scene's ambient light).
    pub ambient: Vec3,
    /// Diffuse albedo.
    pub diffuse: Vec3,
    /// Specular colour of the normalised Phong lobe.
    pub specular: Vec3,
    /// Phong exponent.
    pub shininess: f32,
    /// Mirror fraction (opaque materials).
    pub reflectivity: f32,
    /// Blur of mirror reflections (eq. 4.1).
    pub blur: f32,
    /// Optional checker: odd squares' colour and square size.
    pub checker: Option<Checker>,
    /// `1 / checker.size` (0 without a checker or with a size that is not positive).
    pub(crate) inv_checker: f32,
}

impl Mat {
    fn from_material(m: &Material) -> Mat {
        Mat {
            name: m.name.clone(),
            ambient: m.ambient,
            diffuse: m.diffuse,
            specular: m.specular,
            shininess: m.shininess,
            reflectivity: m.reflectivity,
            blur: m.blur,
            checker: m.checker,
            inv_checker: match m.checker {
                Some(c) if c.size > 0.0 => 1.0 / c.size,
                _ => 0.0,
            },
        }
    }

    /// Whether the local (Phong) term can be non-zero.
    pub fn has_local(&self) -> bool {
        self.diffuse != Vec3::ZERO
            || self.specular != Vec3::ZERO
            || self.ambient != Vec3::ZERO
            || self.checker.is_some_and(|c| c.color != Vec3::ZERO)
    }

    /// Diffuse albedo at `p` on a surface with geometric normal `ng`. The checker is planar: the
    /// axis along which the normal is largest is dropped and the parity of
    /// ⌊a/size⌋ + ⌊b/size⌋ over the other two picks the colour (even: `diffuse`), so a floor at
    /// y = 0 does not flicker with rounding of y.
    #[inline]
    pub fn albedo(&self, p: Vec3, ng: Vec3) -> Vec3 {
        let Some(ch) = self.checker else {
            return self.diffuse;
        };
        let inv = self.inv_checker;
        if inv == 0.0 {
            return self.diffuse;
        }
        let a = ng.abs();
        let (x, y) = if a.x >= a.y && a.x >= a.z {
            (p.y, p.z)
        } else if a.y >= a.z {
            (p.x, p.z)
        } else {
            (p.x, p.y)
        };
        let parity = (fast_floor(x * inv) + fast_floor(y * inv)) & 1;
        if parity == 0 { self.diffuse } else { ch.color }
    }
}

/// ⌊x⌋ as an integer without a libm call (targets without SSE4.1 have no rounding instruction).
#[inline(always)]
fn fast_floor(x: f32) -> i64 {
    let i = x as i64;
    if (i as f32) > x { i - 1 } else { i }
}

/// What a ray meets at a surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Surface {
    /// An opaque surface with a material.
    Opaque {
        /// Index into [`World::materials`].
        material: u32,
    },
    /// A liquid mesh face between two media.
    Interface {
        /// Medium the face normal points into.
        front: MediumId,
        /// Medium behind the face.
        back: MediumId,
    },
    /// A transparent solid: its boundary encloses `medium`; `material` adds its local term.
    Solid {
        /// Material (for the local Phong term).
        material: u32,
        /// Medium inside.
        medium: MediumId,
    },
}

/// A bounded analytic solid with its surface.
#[derive(Debug, Clone, Copy)]
pub struct Object {
    /// Geometry.
    pub shape: Analytic,
    /// Surface behaviour.
    pub surface: Surface,
}

/// A few analytic objects by shape: spheres (centre, radius, object index), axis-aligned boxes
/// (corners, index) and the indices of the rest.
#[derive(Debug, Clone, Default)]
pub(crate) struct Direct {
    pub(crate) spheres: Vec<(Vec3, f32, u32)>,
    pub(crate) boxes: Vec<(Vec3, Vec3, u32)>,
    pub(crate) others: Vec<u32>,
}

impl Direct {
    fn new(objects: &[Object]) -> Direct {
        let mut d = Direct::default();
        for (i, o) in objects.iter().enumerate() {
            let i = i as u32;
            match o.shape {
                Analytic::Sphere { center, radius } => d.spheres.push((center, radius, i)),
                Analytic::Box { min, max } => d.boxes.push((min, max, i)),
                _ => d.others.push(i),
            }
        }
        d
    }
}

/// A triangle in BVH slot order: all that shading needs of a hit on it, in one cache line (the
/// hierarchy holds the triangle itself for intersection). Its vertex normals are copied here
/// rather than looked up through the mesh's index and normal arrays: on a 1 M-triangle mesh
/// those were two more dependent cache misses a hit, 10–15 % of the `raytrace/trace/incoherent`
/// frame's time, for 64 bytes a slot (77 MB at 1 M triangles, against 24 MB before).
#[derive(Debug, Clone, Copy, Default)]
#[repr(C, align(64))]
pub struct SlotPrim {
    /// The triangle's geometric normal (the hierarchy holds the triangle itself).
    pub tri: crate::bvh::FaceNormal,
    /// Its index in the concatenated meshes.
    pub id: u32,
    /// Media on the (front, back) side of the triangle.
    pub sides: (MediumId, MediumId),
    /// The normals of its three vertices, in the triangle's vertex order.
    pub normals: [Vec3; 3],
}

/// What a ray hit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HitKind {
    /// A mesh triangle (global index) with barycentrics of its 2nd and 3rd vertex.
    Triangle {
        /// Triangle index in the concatenated meshes.
        id: u32,
        /// Its leaf slot in the BVH (index into [`World::slot_prims`]).
        slot: u32,
        /// Barycentric of vertex 1.
        u: f32,
        /// Barycentric of vertex 2.
        v: f32,
    },
    /// An analytic object.
    Object(u32),
    /// An infinite plane.
    Plane(u32),
    /// An area light (index into [`World::lights`]).
    Light(u32),
}

/// A ray hit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// Ray parameter (metres, unit direction).
    pub t: f32,
    /// What was hit.
    pub kind: HitKind,
}

/// The whole scene prepared for tracing.
#[derive(Debug, Clone)]
pub struct World {
    /// Render settings from the scene.
    pub settings: RenderSettings,
    /// Camera settings from the scene.
    pub camera: liquidsim_scene::Camera,
    /// Surface materials; 0 is the renderer's default grey diffuse.
    pub materials: Vec<Mat>,
    /// Media; 0 is air.
    pub media: Vec<MediumProps>,
    /// Lights.
    pub lights: Vec<LightSource>,
    /// Analytic objects.
    pub objects: Vec<Object>,
    /// What each analytic object is, for ray-tree output (`solids[2] sphere (glass)`).
    pub object_labels: Vec<String>,
    /// Infinite planes and their materials.
    pub planes: Vec<(Plane, u32)>,
    /// The mesh solids' triangles ([`Analytic::Mesh`] objects name them by index).
    pub solid_meshes: Vec<SolidMesh>,
    /// Mesh vertex positions (all meshes concatenated).
    pub positions: Vec<Vec3>,
    /// Mesh vertex normals.
    pub normals: Vec<Vec3>,
    /// Mesh triangles (global vertex indices).
    pub triangles: Vec<[u32; 3]>,
    /// Media on both sides of each triangle.
    pub sides: Vec<(MediumId, MediumId)>,
    /// The hierarchy over the mesh triangles. The solids stay out of it: a floor's box would
    /// otherwise enlarge every node on its way to the root, and every ray near the floor would
    /// walk that whole chain.
    pub bvh: Bvh,
    /// What shading needs of a hit on each triangle (index, sides, geometric normal), in BVH
    /// slot order; the hierarchy itself holds the triangles, four to a leaf.
    pub slot_prims: Vec<SlotPrim>,
    /// The hierarchy over the analytic objects before the droplets when there are more than a
    /// handful (else empty, and they are tested one by one).
    pub object_bvh: Bvh,
    /// The hierarchy over the droplets, `objects[droplet_base..]` (empty without droplets).
    pub droplet_bvh: Bvh,
    /// Index in [`World::objects`] of the first droplet (the number of objects without droplets).
    pub droplet_base: u32,
    /// Without an object hierarchy: the objects sorted by shape, so each kind is tested in a
    /// tight loop without dispatch.
    pub(crate) direct: Direct,
    tri_count: u32,
    /// A hash of everything that determines the image (for checkpoint validity).
    pub fingerprint: u64,
}

fn medium_of(m: Medium, fluids: usize) -> Result<MediumId, RenderError> {
    match m.fluid_index() {
        None => Ok(0),
        Some(i) if i < fluids => Ok(1 + i as MediumId),
        Some(i) => Err(RenderError::UnknownFluid { fluid: i, fluids }),
    }
}

/// A mesh solid prepared for tracing: its triangles under a hierarchy of their own (kept apart
/// from the liquid's, whose faces are interfaces between media), and the scene's mesh for the
/// normals at a hit.
#[derive(Debug, Clone)]
pub struct SolidMesh {
    /// The hierarchy holding the triangles.
    pub bvh: Bvh,
    /// The geometry (shared with the scene).
    pub mesh: Arc<TriMesh>,
    /// Whether it is shaded with interpolated vertex normals.
    pub smooth: bool,
    /// Where the triangles are in the world (a moving solid's pose at the frame's time): rays
    /// are mapped into the triangles' frame, so the hierarchy is built once for the geometry
    /// as loaded, and the triangles are not copied.
    pub pose: Pose,
}

impl SolidMesh {
    fn new(mesh: Arc<TriMesh>, smooth: bool, pose: Pose) -> SolidMesh {
        let (p, tris) = (mesh.positions(), mesh.triangles());
        let bounds: Vec<(Vec3, Vec3)> = tris
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| p[i as usize]);
                (a.min(b).min(c), a.max(b).max(c))
            })
            .collect();
        let bvh = Bvh::build(&bounds).with_triangles(|_, id| {
            let [a, b, c] = tris[id as usize].map(|i| p[i as usize]);
            TriAccel::new(a, b, c)
        });
        SolidMesh {
            bvh,
            mesh,
            smooth,
            pose,
        }
    }

    /// Nearest hit parameter in `(t_min, t_max)`. A rigid motion keeps lengths, so the hit
    /// parameter of the ray mapped into the triangles' frame is the world one.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<f32> {
        let local;
        let ray = if self.pose.is_identity() {
            ray
        } else {
            local = Ray::new(
                self.pose.inverse_apply(ray.origin),
                self.pose.inverse_apply_vector(ray.dir),
            );
            &local
        };
        self.bvh
            .closest_triangle(ray, t_min, t_max)
            .map(|(_, t, _, _)| t)
    }

    /// Geometric and shading normals (unit, outward, world frame) at the surface point `p`.
    pub fn normals_at(&self, p: Vec3) -> (Vec3, Vec3) {
        if self.pose.is_identity() {
            let (ng, ns) = self.mesh.normals_at(p);
            return (ng, if self.smooth { ns } else { ng });
        }
        let (ng, ns) = self.mesh.normals_at(self.pose.inverse_apply(p));
        let (ng, ns) = (self.pose.apply_vector(ng), self.pose.apply_vector(ns));
        (ng, if self.smooth { ns } else { ng })
    }
}

/// What the scene's solids, the preview sphere and the droplets make of the world, gathered
/// before the hierarchies are built.
struct Parts {
    materials: Vec<Mat>,
    media: Vec<MediumProps>,
    objects: Vec<Object>,
    object_labels: Vec<String>,
    planes: Vec<(Plane, u32)>,
    solid_meshes: Vec<SolidMesh>,
}

impl Parts {
    /// The default grey material, air and one medium per fluid.
    fn new(scene: &Scene) -> Parts {
        let materials = vec![Mat::from_material(&Material::diffuse(
            "default grey",
            Vec3::splat(0.8),
        ))];
        let mut media = vec![MediumProps {
            ior: 1.0,
            sigma: Vec3::ZERO,
            tint: Vec3::ONE,
            blur: 0.0,
            name: "air".into(),
        }];
        for f in &scene.fluids {
            media.push(MediumProps {
                ior: f.refractive_index,
                sigma: f.absorption(),
                tint: f.tint,
                blur: f.blur,
                name: f.name.clone(),
            });
        }
        Parts {
            materials,
            media,
            objects: Vec::new(),
            object_labels: Vec::new(),
            planes: Vec::new(),
            solid_meshes: Vec::new(),
        }
    }

    /// `solids[i]`, if visible: a plane, or an analytic object (opaque, or transparent with a
    /// medium of its own).
    fn add_solid(
        &mut self,
        scene: &Scene,
        i: usize,
        solid: &Solid,
        t: f64,
    ) -> Result<(), RenderError> {
        if !solid.visible {
            return Ok(());
        }
        let mat = match &solid.material {
            None => None,
            Some(name) => {
                Some(
                    scene
                        .material(name)
                        .ok_or_else(|| RenderError::UnknownMaterial {
                            solid: i,
                            material: name.clone(),
                        })?,
                )
            }
        };
        let mat_index = match mat {
            None => 0,
            Some(m) => {
                self.materials.push(Mat::from_material(m));
                (self.materials.len() - 1) as u32
            }
        };
        match solid.shape_at(t) {
            Shape::HalfSpace { point, normal } => {
                let n = normal.normalize_or_zero();
                if n == Vec3::ZERO {
                    return Err(RenderError::ZeroNormal { solid: i });
                }
                self.planes.push((Plane { point, normal: n }, mat_index));
            }
            ref shape => {
                let analytic = match (Analytic::from_shape(shape), shape.trimesh()) {
                    (Some(a), _) => a,
                    (None, Some(_)) => {
                        let Shape::Mesh(m) = shape else {
                            return Ok(());
                        };
                        let Some(mesh) = m.geometry.clone() else {
                            return Ok(());
                        };
                        let b = m.bounds();
                        self.solid_meshes
                            .push(SolidMesh::new(mesh, m.smooth, m.pose));
                        Analytic::Mesh {
                            index: (self.solid_meshes.len() - 1) as u32,
                            min: b.min,
                            max: b.max,
                        }
                    }
                    (None, None) => return Ok(()),
                };
                let surface = match mat {
                    Some(m) if m.transparent => {
                        self.media.push(MediumProps {
                            ior: m.refractive_index,
                            sigma: m.absorption(),
                            tint: m.tint,
                            blur: m.blur,
                            name: format!("{} (solids[{i}])", m.name),
                        });
                        Surface::Solid {
                            material: mat_index,
                            medium: (self.media.len() - 1) as MediumId,
                        }
                    }
                    _ => Surface::Opaque {
                        material: mat_index,
                    },
                };
                self.objects.push(Object {
                    shape: analytic,
                    surface,
                });
                self.object_labels.push(format!(
                    "solids[{i}] {} ({})",
                    solid.shape.kind(),
                    solid.material.as_deref().unwrap_or("default grey")
                ));
            }
        }
        Ok(())
    }

    /// The preview sphere of the first fluid, if the scene asks for one.
    fn add_preview(&mut self, scene: &Scene) -> Result<(), RenderError> {
        let Some(ps) = scene.render.preview_sphere else {
            return Ok(());
        };
        if scene.fluids.is_empty() {
            return Err(RenderError::PreviewWithoutFluid);
        }
        self.objects.push(Object {
            shape: Analytic::Sphere {
                center: ps.center,
                radius: ps.radius,
            },
            surface: Surface::Interface { front: 0, back: 1 },
        });
        self.object_labels
            .push(format!("preview sphere ({})", scene.fluids[0].name));
        Ok(())
    }

    /// The meshes' droplets, as spheres between air and their fluid, after every other object.
    fn add_droplets(&mut self, scene: &Scene, meshes: &[Mesh]) -> Result<(), RenderError> {
        let droplet_base = self.objects.len();
        for m in meshes {
            for d in &m.droplets {
                let medium = medium_of(Medium::fluid(d.fluid), scene.fluids.len())?;
                self.objects.push(Object {
                    shape: Analytic::Sphere {
                        center: d.center,
                        radius: d.radius,
                    },
                    surface: Surface::Interface {
                        front: 0,
                        back: medium,
                    },
                });
                self.object_labels.push(format!(
                    "droplet {} ({})",
                    self.objects.len() - 1 - droplet_base,
                    scene.fluids[d.fluid as usize].name
                ));
            }
        }
        Ok(())
    }
}

/// The liquid meshes concatenated: positions, unit normals, triangles in global vertex
/// indices and the media on both sides of each.
struct Soup {
    positions: Vec<Vec3>,
    normals: Vec<Vec3>,
    triangles: Vec<[u32; 3]>,
    sides: Vec<(MediumId, MediumId)>,
}

impl Soup {
    fn new(scene: &Scene, meshes: &[Mesh]) -> Result<Soup, RenderError> {
        let mut soup = Soup {
            positions: Vec::new(),
            normals: Vec::new(),
            triangles: Vec::new(),
            sides: Vec::new(),
        };
        for (k, m) in meshes.iter().enumerate() {
            if !m.is_consistent() {
                return Err(RenderError::InconsistentMesh { mesh: k });
            }
            let base = soup.positions.len() as u32;
            soup.positions.extend_from_slice(&m.positions);
            soup.normals
                .extend(m.normals.iter().map(|n| n.normalize_or_zero()));
            soup.triangles
                .extend(m.triangles.iter().map(|t| t.map(|i| i + base)));
            for s in &m.sides {
                soup.sides.push(face_media(*s, scene.fluids.len())?);
            }
        }
        Ok(soup)
    }

    /// The hierarchy over the triangles (holding the triangles themselves, four to a leaf)
    /// and, in its slot order, what shading needs of each; padded slots hold a default
    /// record no ray hits.
    fn hierarchy(&self) -> (Bvh, Vec<SlotPrim>) {
        use rayon::prelude::*;
        let (positions, triangles) = (&self.positions, &self.triangles);
        let bounds: Vec<(Vec3, Vec3)> = triangles
            .par_iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| positions[i as usize]);
                (a.min(b).min(c), a.max(b).max(c))
            })
            .collect();
        let bvh = Bvh::build(&bounds);
        let tri_accel = |id: u32| {
            let [a, b, c] = triangles[id as usize].map(|i| positions[i as usize]);
            TriAccel::new(a, b, c)
        };
        let mut slot_prims = Vec::with_capacity(bvh.order.len());
        crate::bvh::advise_huge_pages(&slot_prims);
        slot_prims.par_extend(bvh.order.par_iter().map(|&id| {
            if id == crate::bvh::PAD {
                return SlotPrim::default();
            }
            SlotPrim {
                tri: crate::bvh::FaceNormal::new(&tri_accel(id)),
                id,
                sides: self.sides[id as usize],
                normals: triangles[id as usize].map(|i| self.normals[i as usize]),
            }
        }));
        (bvh.with_triangles(|_, id| tri_accel(id)), slot_prims)
    }
}

impl World {
    /// Prepares `scene` with the liquid `meshes` (any number, possibly none) for tracing: the
    /// materials and media, the solids, the preview sphere and the droplets as analytic
    /// objects, the lights, and the meshes' triangles under their own hierarchy.
    pub fn new(scene: &Scene, meshes: &[Mesh]) -> Result<World, RenderError> {
        World::at_time(scene, meshes, 0.0)
    }

    /// [`World::new`] with every moving solid at its pose at time `t` seconds
    /// (`liquidsim_scene::motion`): a rotated box is traced as the equivalent oriented plate, so
    /// camera rays, shadow rays and photons all meet the solid where the solver put it.
    pub fn at_time(scene: &Scene, meshes: &[Mesh], t: f64) -> Result<World, RenderError> {
        let mut parts = Parts::new(scene);
        for (i, solid) in scene.solids.iter().enumerate() {
            parts.add_solid(scene, i, solid, t)?;
        }
        parts.add_preview(scene)?;
        let droplet_base = parts.objects.len();
        parts.add_droplets(scene, meshes)?;
        if parts.media.len() > MediumId::MAX as usize {
            return Err(RenderError::TooManyMedia {
                count: parts.media.len(),
                max: MediumId::MAX as usize,
            });
        }

        let lights = scene
            .lights
            .iter()
            .enumerate()
            .map(|(i, l)| LightSource::new(i, l))
            .collect::<Result<Vec<_>, _>>()?;

        let soup = Soup::new(scene, meshes)?;
        let tri_count = soup.triangles.len() as u32;
        // The hierarchy pads every leaf to four slots numbered in 32 bits: fewer than 2³⁰.
        if soup.triangles.len() + parts.objects.len() >= 1 << 30 {
            return Err(RenderError::TooManyTriangles {
                triangles: soup.triangles.len(),
                solids: parts.objects.len(),
            });
        }
        let (bvh, slot_prims) = soup.hierarchy();
        let objects = parts.objects;
        let solids = &objects[..droplet_base];
        let (object_bvh, direct) = if solids.len() > SMALL_SCENE {
            let bounds: Vec<(Vec3, Vec3)> = solids.iter().map(|o| o.shape.bounds()).collect();
            (Bvh::build(&bounds), Direct::default())
        } else {
            (Bvh::default(), Direct::new(solids))
        };
        let droplet_bounds: Vec<(Vec3, Vec3)> = objects[droplet_base..]
            .iter()
            .map(|o| o.shape.bounds())
            .collect();
        let droplet_bvh = Bvh::build(&droplet_bounds);

        let mut world = World {
            settings: scene.render.clone(),
            camera: scene.camera,
            materials: parts.materials,
            media: parts.media,
            lights,
            objects,
            object_labels: parts.object_labels,
            planes: parts.planes,
            solid_meshes: parts.solid_meshes,
            positions: soup.positions,
            normals: soup.normals,
            triangles: soup.triangles,
            sides: soup.sides,
            bvh,
            slot_prims,
            object_bvh,
            droplet_bvh,
            droplet_base: droplet_base as u32,
            direct,
            tri_count,
            fingerprint: 0,
        };
        world.fingerprint = world.compute_fingerprint(scene, t);
        Ok(world)
    }

    fn compute_fingerprint(&self, scene: &Scene, t: f64) -> u64 {
        let mut h = Fnv::default();
        if scene.solids.iter().any(Solid::has_motion) {
            // Two frames of one moving scene must not share checkpoints; a still scene's
            // fingerprint does not depend on the time.
            h.write(&t.to_le_bytes());
        }
        let text = format!(
            "{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}",
            scene.render,
            scene.camera,
            scene.lights,
            scene.solids,
            scene.materials,
            scene.fluids,
            self.planes
        );
        h.write(text.as_bytes());
        for p in &self.positions {
            for c in p.to_array() {
                h.write(&c.to_bits().to_le_bytes());
            }
        }
        for n in &self.normals {
            for c in n.to_array() {
                h.write(&c.to_bits().to_le_bytes());
            }
        }
        for t in &self.triangles {
            for i in t {
                h.write(&i.to_le_bytes());
            }
        }
        for s in &self.sides {
            h.write(&s.0.to_le_bytes());
            h.write(&s.1.to_le_bytes());
        }
        for o in &self.objects[self.droplet_base as usize..] {
            h.write(format!("{o:?}").as_bytes());
        }
        h.finish()
    }

    /// Number of mesh triangles.
    pub fn triangle_count(&self) -> usize {
        self.tri_count as usize
    }

    /// Closest hit in `(t_min, t_max)`; area lights count when `lights` is set.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32, lights: bool) -> Option<Hit> {
        // The few solids first: a near hit on them (the floor under the liquid) shortens the
        // ray before it walks the mesh's hierarchy.
        let mut best = self.intersect_objects(ray, t_min, t_max);
        let mut t_max = best.map_or(t_max, |h| h.t);
        if !self.droplet_bvh.nodes.is_empty()
            && let Some(h) = self.intersect_droplets(ray, t_min, t_max)
        {
            t_max = h.t;
            best = Some(h);
        }
        if !self.slot_prims.is_empty()
            && let Some(h) = self.intersect_triangles(ray, t_min, t_max)
        {
            t_max = h.t;
            best = Some(h);
        }
        for (i, (plane, _)) in self.planes.iter().enumerate() {
            if let Some(t) = plane.intersect(ray, t_min, t_max) {
                t_max = t;
                best = Some(Hit {
                    t,
                    kind: HitKind::Plane(i as u32),
                });
            }
        }
        if lights {
            for (i, l) in self.lights.iter().enumerate() {
                if let LightSource::Area {
                    center,
                    normal,
                    u_dual,
                    v_dual,
                    ..
                } = *l
                {
                    let denom = ray.dir.dot(normal);
                    if denom.abs() < 1e-12 {
                        continue;
                    }
                    let t = (center - ray.origin).dot(normal) / denom;
                    if t <= t_min || t >= t_max {
                        continue;
                    }
                    let d = ray.at(t) - center;
                    if d.dot(u_dual).abs() <= 1.0 && d.dot(v_dual).abs() <= 1.0 {
                        t_max = t;
                        best = Some(Hit {
                            t,
                            kind: HitKind::Light(i as u32),
                        });
                    }
                }
            }
        }
        best
    }

    /// The nearest analytic object: a handful are tested one by one (cheaper than walking a
    /// tree), more through their own hierarchy.
    #[inline]
    fn intersect_objects(&self, ray: &Ray, t_min: f32, mut t_max: f32) -> Option<Hit> {
        if !self.object_bvh.nodes.is_empty() {
            return self.intersect_object_tree(ray, t_min, t_max);
        }
        let mut best = None;
        let mut take = |hit: Option<f32>, i: u32, t_max: &mut f32| {
            if let Some(t) = hit
                && t < *t_max
            {
                *t_max = t;
                best = Some(Hit {
                    t,
                    kind: HitKind::Object(i),
                });
            }
        };
        let d = &self.direct;
        for &(center, radius, i) in &d.spheres {
            take(
                sphere_hit(ray.origin - center, ray.dir, radius, t_min),
                i,
                &mut t_max,
            );
        }
        for &(min, max, i) in &d.boxes {
            take(
                slab_hit(ray.origin, ray.inv_dir, min, max, t_min),
                i,
                &mut t_max,
            );
        }
        for &i in &d.others {
            let hit = self.intersect_object(i, ray, t_min, t_max);
            take(hit, i, &mut t_max);
        }
        best
    }

    /// The nearest analytic object through the objects' own hierarchy (scenes with many
    /// solids; kept out of line so that the few-solid path stays small).
    #[inline(never)]
    fn intersect_object_tree(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit> {
        self.closest_object_in(&self.object_bvh, 0, ray, t_min, t_max)
    }

    /// The nearest of the objects from `base` on under `bvh` (built over them).
    #[inline(always)]
    fn closest_object_in(
        &self,
        bvh: &Bvh,
        base: u32,
        ray: &Ray,
        t_min: f32,
        t_max: f32,
    ) -> Option<Hit> {
        let order = &bvh.order[..];
        let (slot, t) = bvh.closest(ray, t_min, t_max, |slot, tmax| {
            self.intersect_object(base + order[slot as usize], ray, t_min, tmax)
        })?;
        Some(Hit {
            t,
            kind: HitKind::Object(base + order[slot as usize]),
        })
    }

    /// Nearest hit parameter of analytic object `i` (a mesh solid through its triangles).
    #[inline]
    pub(crate) fn intersect_object(
        &self,
        i: u32,
        ray: &Ray,
        t_min: f32,
        t_max: f32,
    ) -> Option<f32> {
        match self.objects[i as usize].shape {
            Analytic::Mesh { index, .. } => {
                self.solid_meshes[index as usize].intersect(ray, t_min, t_max)
            }
            ref shape => shape.intersect(ray, t_min, t_max),
        }
    }

    /// The nearest droplet through the droplets' hierarchy (out of line, as the triangles').
    #[inline(never)]
    pub(crate) fn intersect_droplets(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit> {
        self.closest_object_in(&self.droplet_bvh, self.droplet_base, ray, t_min, t_max)
    }

    /// The nearest mesh triangle through the BVH (kept out of line: its register-hungry
    /// traversal would otherwise burden the solids' path at every call).
    #[inline(never)]
    pub(crate) fn intersect_triangles(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit> {
        #[cfg(feature = "ray-log")]
        crate::ray_log::record(ray, t_min, t_max);
        let (slot, t, u, v) = self.bvh.closest_triangle(ray, t_min, t_max)?;
        Some(Hit {
            t,
            kind: HitKind::Triangle {
                id: self.slot_prims[slot as usize].id,
                slot,
                u,
                v,
            },
        })
    }

    /// Geometric and shading normals (unit) at a hit point, and the hit surface.
    #[inline]
    pub fn surface_at(&self, hit: &Hit, p: Vec3) -> (Vec3, Vec3, Surface) {
        match hit.kind {
            HitKind::Triangle { slot, u, v, .. } => {
                let prim = &self.slot_prims[slot as usize];
                let ng = prim.tri.normal().normalize_or(Vec3::Y);
                let [n0, n1, n2] = prim.normals;
                let ns = ((1.0 - u - v) * n0 + u * n1 + v * n2).normalize_or(ng);
                let (front, back) = prim.sides;
                (ng, ns, Surface::Interface { front, back })
            }
            HitKind::Object(i) => {
                let o = &self.objects[i as usize];
                if let Analytic::Mesh { index, .. } = o.shape {
                    let (ng, ns) = self.solid_meshes[index as usize].normals_at(p);
                    return (ng, ns, o.surface);
                }
                let n = o.shape.normal(p);
                (n, n, o.surface)
            }
            HitKind::Plane(i) => {
                let (plane, m) = self.planes[i as usize];
                (plane.normal, plane.normal, Surface::Opaque { material: m })
            }
            HitKind::Light(i) => {
                let n = match self.lights[i as usize] {
                    LightSource::Area { normal, .. } => normal,
                    LightSource::Point { .. } => Vec3::Y,
                };
                (n, n, Surface::Opaque { material: 0 })
            }
        }
    }

    /// The media on the (front, back) side of the triangle in BVH slot `slot`.
    #[inline]
    pub fn triangle_sides(&self, slot: u32) -> (MediumId, MediumId) {
        self.slot_prims[slot as usize].sides
    }

    /// Unnormalised geometric normal of the triangle in BVH slot `slot`.
    #[inline]
    pub fn triangle_normal(&self, slot: u32) -> Vec3 {
        self.slot_prims[slot as usize].tri.normal()
    }

    /// The medium on the side of the triangle in BVH slot `slot` that a ray along `dir` meets
    /// it from (its front side's when the ray runs against the normal). A ray in another
    /// medium sees the face from the wrong side.
    #[inline]
    pub fn side_seen(&self, slot: u32, dir: Vec3) -> MediumId {
        let (front, back) = self.triangle_sides(slot);
        if dir.dot(self.triangle_normal(slot)) < 0.0 {
            front
        } else {
            back
        }
    }
}

fn face_media(s: FaceSides, fluids: usize) -> Result<(MediumId, MediumId), RenderError> {
    Ok((medium_of(s.front, fluids)?, medium_of(s.back, fluids)?))
}

/// 64-bit FNV-1a, for fingerprints and checkpoint checksums.
#[derive(Debug, Clone, Copy)]
pub struct Fnv(u64);

impl Default for Fnv {
    fn default() -> Self {
        Fnv(0xcbf2_9ce4_8422_2325)
    }
}

impl Fnv {
    /// Feeds bytes.
    pub fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= b as u64;
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
    }

    /// The hash so far.
    pub fn finish(&self) -> u64 {
        self.0
    }
}
