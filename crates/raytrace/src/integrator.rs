//! The distributed Whitted integrator (thesis §3.2.2, §4.2.2–4.2.3; `docs/rendering.md` §4–§6).
//!
//! At every hit the colour is C = C_D + E_R·C_R + E_T·C_T (eq. 3.11): C_D is direct light by the
//! Phong model (eq. 3.4) made radiometric — Lambert diffuse ρ/π and the energy-normalised lobe
//! k_s (n+2)/(2π) cosⁿα — plus the ambient term (zero unless the scene sets ambient light); E_R, E_T
//! are the Fresnel split (mean of s and p, eqs. 3.6–3.9) at dielectric interfaces, total internal
//! reflection giving E_R = 1, and the material's reflectivity at opaque mirrors. Rays entering a
//! medium take its tint and (n₁/n₂)² (the radiance a refracted ray sees is n₂²/n₁² times what it
//! brings back out, so a floor under water looks 1/n² darker and glass in air is unchanged);
//! every segment inside a medium is attenuated by Beer–Lambert e^(−εcd) (eq. 3.2) per channel.
//! With the photon maps on (`photon`), C_D also holds the caustic light and the final gathers'
//! bounced light. Shadow rays pass through transparent surfaces, taking their Fresnel
//! transmission (our addition: it keeps the glass' shadow energy-consistent), tint and absorption.
//! Area lights are seen by reflected and refracted rays (the highlights of glass and water); an
//! opaque material with both a Phong lobe and mirror reflectivity sees a light twice, as in the
//! thesis' model — give mirrors no specular colour.
//!
//! Robustness rules of the thesis: a ray that would exceed the maximum depth invalidates its
//! sample (it is dropped from the pixel average); a ray meeting a liquid face from the side it is
//! not on (a ray inside the liquid hitting it "from outside", an artefact of interpolated normals)
//! ignores that face; a shading normal facing away from the ray falls back to the geometric one.

use glam::Vec3;
use liquidsim_scene::rng::Rng;

use crate::geometry::Ray;
use crate::light::{LightSource, area_term};
use crate::medium::{Crossing, MAX_REJECTIONS, crossing};
pub use crate::medium::{MediumStack, RAY_EPSILON};
use crate::optics::{fresnel_dielectric, glossy, reflect, refract, transmittance};
use crate::photon::{CausticMap, GatherMemo, GlobalMap};
use crate::plan::LanePlan;
use crate::sampler::pair;
use crate::world::{Hit, HitKind, Mat, MediumId, Surface, World};

/// How a render turns the camera samples of a pixel into radiance: the interface between the
/// render driver (tiles, threads, checkpoints) and a light transport algorithm. [`Whitted`]
/// is the distributed ray tracer of this module with its four-lane shortcuts.
///
/// [`Whitted`]: crate::whitted::Whitted
pub trait Integrator: Sync {
    /// The scene rendered.
    fn world(&self) -> &World;

    /// A hash of the integrator's settings beyond the world's own fingerprint (for checkpoint
    /// validity).
    fn fingerprint(&self) -> u64;

    /// Pixel `(x, y, width)` (column, row, image width) from its `spp` samples: the mean radiance
    /// of its valid samples and whether there was one. Rays traced are added to `rays`, every
    /// ray given to `rec`. The result depends on the pixel alone (its own random stream).
    #[allow(clippy::too_many_arguments)]
    fn pixel<R: Recorder>(
        &self,
        camera: &crate::camera::Camera,
        pixel: (u32, u32, u32),
        spp: u32,
        scratch: &mut PixelScratch,
        rays: &mut u64,
        rec: &mut R,
    ) -> (Vec3, bool);
}

/// Per-thread buffers a pixel's samples are drawn into.
#[derive(Debug, Default, Clone)]
pub struct PixelScratch {
    /// Sub-pixel points.
    pub(crate) points: Vec<[f32; 2]>,
    /// Area-light offsets.
    pub(crate) offsets: Vec<[f32; 2]>,
    /// The caustic estimates of the lattice cells this thread's samples met last (one render's
    /// map: a scratch lives for one tile).
    pub(crate) memo: GatherMemo,
}

/// The coin that decides a sample's extra gather ray (when fewer than one a hit are asked
/// for): from the sample's stratified light offset, which is uniform in [0, 1)² and its own,
/// scrambled so that it follows neither coordinate's strata. The gathers it decides are
/// independent of the light sample, so no estimate is biased by the pairing.
#[inline(always)]
pub(crate) fn gather_coin([s, t]: [f32; 2]) -> f32 {
    let x = s * 16.0 + t * 7.0;
    x - (x as u32) as f32
}

/// How many transparent surfaces a shadow ray passes through at most.
pub(crate) const MAX_SHADOW_CROSSINGS: u32 = 16;

/// The kind of a ray in the ray tree.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RayKind {
    /// From the eye through the view plane.
    Primary,
    /// Mirror or Fresnel reflection.
    Reflected,
    /// Refraction into the next medium.
    Refracted,
    /// Towards a light sample.
    Shadow,
}

/// What a recorded ray hit.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordedHit {
    /// Distance along the ray in metres.
    pub t: f32,
    /// Hit point.
    pub point: Vec3,
    /// Description of the object (e.g. `triangle 12`, `object 0`, `plane 1`, `light 0`).
    pub object: String,
    /// Shading normal, oriented towards the incoming ray (after the fall-back rule).
    pub shading_normal: Vec3,
    /// Geometric normal as stored (not oriented).
    pub geometric_normal: Vec3,
    /// `true` when the ray met the front (normal) side.
    pub front: bool,
    /// Media on the incoming and outgoing side, by name.
    pub media: (String, String),
}

/// One ray of a pixel's ray tree (`--trace-pixel`).
#[derive(Debug, Clone, PartialEq)]
pub struct RayRecord {
    /// Index of the parent ray in the tree, `None` for primary rays.
    pub parent: Option<usize>,
    /// Kind of ray.
    pub kind: RayKind,
    /// Recursion depth (primary = 0).
    pub depth: u32,
    /// Origin.
    pub origin: Vec3,
    /// Unit direction.
    pub dir: Vec3,
    /// Energy (throughput weight) the ray carries.
    pub energy: Vec3,
    /// The hit, if any.
    pub hit: Option<RecordedHit>,
    /// Colour returned (for shadow rays: the transmittance); `None` when the ray was invalid.
    pub color: Option<Vec3>,
    /// Number of wrong-side liquid faces skipped.
    pub rejected: u32,
}

/// Collects ray trees; compiled away when disabled.
pub trait Recorder {
    /// Whether recording is on (a constant, so the no-op recorder costs nothing).
    const ON: bool;
    /// Starts a ray, returning its id.
    fn begin(
        &mut self,
        parent: Option<usize>,
        kind: RayKind,
        depth: u32,
        ray: &Ray,
        energy: Vec3,
    ) -> usize;
    /// Records the ray's hit.
    fn hit(&mut self, id: usize, hit: RecordedHit);
    /// Records how many wrong-side liquid faces the ray skipped.
    fn rejected(&mut self, id: usize, n: u32);
    /// Records the ray's returned colour.
    fn finish(&mut self, id: usize, color: Option<Vec3>);
}

/// The recorder that records nothing.
#[derive(Debug, Default, Clone, Copy)]
pub struct NoRecord;

impl Recorder for NoRecord {
    const ON: bool = false;
    #[inline(always)]
    fn begin(&mut self, _: Option<usize>, _: RayKind, _: u32, _: &Ray, _: Vec3) -> usize {
        0
    }
    #[inline(always)]
    fn hit(&mut self, _: usize, _: RecordedHit) {}
    #[inline(always)]
    fn rejected(&mut self, _: usize, _: u32) {}
    #[inline(always)]
    fn finish(&mut self, _: usize, _: Option<Vec3>) {}
}

/// A recorder that keeps every ray.
#[derive(Debug, Default, Clone)]
pub struct TreeRecorder {
    /// The rays in the order they were started.
    pub rays: Vec<RayRecord>,
}

impl Recorder for TreeRecorder {
    const ON: bool = true;
    fn begin(
        &mut self,
        parent: Option<usize>,
        kind: RayKind,
        depth: u32,
        ray: &Ray,
        energy: Vec3,
    ) -> usize {
        self.rays.push(RayRecord {
            parent,
            kind,
            depth,
            origin: ray.origin,
            dir: ray.dir,
            energy,
            hit: None,
            color: None,
            rejected: 0,
        });
        self.rays.len() - 1
    }
    fn hit(&mut self, id: usize, hit: RecordedHit) {
        self.rays[id].hit = Some(hit);
    }
    fn rejected(&mut self, id: usize, n: u32) {
        self.rays[id].rejected = n;
    }
    fn finish(&mut self, id: usize, color: Option<Vec3>) {
        self.rays[id].color = color;
    }
}

/// A shadow ray between two crossings: its transmittance so far, the parameter it goes on from,
/// the media it is in and how many crossings it may still make.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ShadowState {
    pub(crate) tr: Vec3,
    pub(crate) t0: f32,
    pub(crate) stack: MediumStack,
    pub(crate) left: u32,
}

/// Per-sample tracing state.
pub struct Tracer<'a, R: Recorder> {
    /// The scene.
    pub world: &'a World,
    /// The pixel's random stream.
    pub rng: &'a mut Rng,
    /// This sample's stratified offset inside area-light cells.
    pub light_offset: [f32; 2],
    /// Rays traced so far (all kinds).
    pub rays: u64,
    /// Ray-tree recorder.
    pub rec: &'a mut R,
    /// What the four-lane path may do (read by `packet`).
    pub(crate) plan: LanePlan,
    /// The caustic photon map, when caustics are on: gathered at every diffuse hit, and shadow
    /// rays stop at transparent surfaces (their light arrives as photons).
    pub(crate) caustics: Option<&'a CausticMap>,
    /// The global photon map, when indirect light is on: final-gather rays from every diffuse
    /// hit read it.
    pub(crate) indirect: Option<&'a GlobalMap>,
    /// Final-gather rays per diffuse hit of this pixel's samples, on average.
    pub(crate) gather_rays: f32,
    /// The caustic estimates of the lattice cells met last, when lattice estimates pay (see
    /// [`CausticMap::lattice_pays`]); without, each hit gathers at its own point.
    pub(crate) memo: Option<&'a mut GatherMemo>,
}

#[inline]
fn max3(v: Vec3) -> f32 {
    v.max_element()
}

/// Where an eye ray met a surface, as the shading of that surface needs it.
struct SurfacePoint {
    /// The hit point.
    p: Vec3,
    /// Shading normal on the ray's side.
    ns_face: Vec3,
    /// Geometric normal on the ray's side.
    n_face: Vec3,
    /// Whether the ray hit the surface's front.
    front: bool,
    /// The ray's weight, attenuated up to the hit.
    w: Vec3,
}

impl<R: Recorder> Tracer<'_, R> {
    /// Radiance along `ray` travelling in the media `stack`; `None` when the sample is invalid
    /// (the tree reached the maximum depth).
    pub fn radiance(
        &mut self,
        ray: &Ray,
        stack: MediumStack,
        depth: u32,
        weight: Vec3,
        kind: RayKind,
        parent: Option<usize>,
    ) -> Option<Vec3> {
        let id = self.rec.begin(parent, kind, depth, ray, weight);
        if depth >= self.world.settings.max_depth {
            self.rec.finish(id, None);
            return None;
        }
        let first = self.world.intersect(ray, 0.0, f32::INFINITY, true);
        self.radiance_after(id, ray, first, stack, depth, weight)
    }

    /// The rest of [`Tracer::radiance`] for ray `id` (already begun, below the maximum depth)
    /// once its first hit `first` is known (the four-lane path finds it four rays at a time):
    /// the first face seen from the ray's medium, then what that surface sends back — a
    /// light's radiance, an opaque surface's local light and reflection, or a dielectric
    /// crossing's reflection and refraction — attenuated along the way.
    pub(crate) fn radiance_after(
        &mut self,
        id: usize,
        ray: &Ray,
        first: Option<Hit>,
        stack: MediumStack,
        depth: u32,
        weight: Vec3,
    ) -> Option<Vec3> {
        let world = self.world;
        self.rays += 1;
        let medium = stack.top();
        let sigma = world.media[medium as usize].sigma;
        let Some(hit) = self.first_seen(id, ray, first, medium) else {
            let c = world.settings.background * transmittance(sigma, f32::INFINITY);
            self.rec.finish(id, Some(c));
            return Some(c);
        };
        let atten = transmittance(sigma, hit.t);
        let p = ray.at(hit.t);
        let (ng, ns, surface) = world.surface_at(&hit, p);
        let front = ray.dir.dot(ng) < 0.0;
        let n_face = if front { ng } else { -ng };
        let mut ns_face = if front { ns } else { -ns };
        if ns_face.dot(ray.dir) >= 0.0 {
            ns_face = n_face;
        }
        let cross = crossing(surface, front, stack);
        if R::ON {
            self.record_hit(
                id,
                &hit,
                p,
                [ns_face, ng],
                front,
                cross.map(|c| (c.from, c.to)),
                medium,
            );
        }
        if let HitKind::Light(i) = hit.kind {
            let c = match world.lights[i as usize] {
                LightSource::Area { radiance, .. } if front => radiance * atten,
                _ => Vec3::ZERO,
            };
            self.rec.finish(id, Some(c));
            return Some(c);
        }
        let at = SurfacePoint {
            p,
            ns_face,
            n_face,
            front,
            w: weight * atten,
        };
        let color = match cross {
            None => {
                let Surface::Opaque { material } = surface else {
                    unreachable!("only opaque surfaces have no crossing")
                };
                self.opaque(id, ray, &at, material, stack, depth)?
            }
            Some(cr) => self.dielectric(id, ray, &at, surface, cr, stack, depth)?,
        };
        let c = color * atten;
        self.rec.finish(id, Some(c));
        Some(c)
    }

    /// The first hit from `first` on that faces the ray's medium `medium`: a mesh face seen
    /// from the wrong side (an artefact of interpolated normals) is skipped, at most
    /// [`MAX_REJECTIONS`] times.
    #[inline(always)]
    fn first_seen(
        &mut self,
        id: usize,
        ray: &Ray,
        first: Option<Hit>,
        medium: MediumId,
    ) -> Option<Hit> {
        let world = self.world;
        let mut rejected = 0u32;
        let mut next = first;
        let hit = loop {
            let Some(h) = next else {
                break None;
            };
            if let HitKind::Triangle { slot, .. } = h.kind
                && rejected < MAX_REJECTIONS
                && world.side_seen(slot, ray.dir) != medium
            {
                rejected += 1;
                next = world.intersect(ray, h.t + 1e-5, f32::INFINITY, true);
                continue;
            }
            break Some(h);
        };
        if R::ON {
            self.rec.rejected(id, rejected);
        }
        hit
    }

    /// Records ray `id`'s hit for `--trace-pixel`: the object, the normals `[shading,
    /// geometric]`, the side and the media it crosses between (`None`: it stays in `medium`).
    #[cold]
    #[allow(clippy::too_many_arguments)]
    fn record_hit(
        &mut self,
        id: usize,
        hit: &Hit,
        p: Vec3,
        [shading_normal, geometric_normal]: [Vec3; 2],
        front: bool,
        media: Option<(MediumId, MediumId)>,
        medium: MediumId,
    ) {
        let world = self.world;
        let (from, to) = media.unwrap_or((medium, medium));
        let object = match hit.kind {
            HitKind::Triangle { id, .. } => format!("mesh triangle {id}"),
            HitKind::Object(i) => world.object_labels[i as usize].clone(),
            HitKind::Plane(i) => format!("half-space plane {i}"),
            HitKind::Light(i) => format!("lights[{i}] (area)"),
        };
        self.rec.hit(
            id,
            RecordedHit {
                t: hit.t,
                point: p,
                object,
                shading_normal,
                geometric_normal,
                front,
                media: (
                    world.media[from as usize].name.clone(),
                    world.media[to as usize].name.clone(),
                ),
            },
        );
    }

    /// An opaque surface's radiance: its local light and, where it reflects, a reflected ray.
    #[inline(always)]
    fn opaque(
        &mut self,
        id: usize,
        ray: &Ray,
        at: &SurfacePoint,
        material: u32,
        stack: MediumStack,
        depth: u32,
    ) -> Option<Vec3> {
        let world = self.world;
        let p_out = at.p + at.n_face * RAY_EPSILON;
        let mat = &world.materials[material as usize];
        let mut color = self.local(p_out, at.ns_face, at.n_face, -ray.dir, mat, stack, Some(id));
        let w = at.w;
        if mat.reflectivity > 0.0 && max3(w * mat.reflectivity) >= world.settings.min_energy {
            let r = self.reflected(ray.dir, at.ns_face, at.n_face, mat.blur);
            let c = self.child(
                id,
                &Ray::new(p_out, r),
                stack,
                depth + 1,
                w * mat.reflectivity,
                RayKind::Reflected,
            )?;
            color += mat.reflectivity * c;
        }
        Some(color)
    }

    /// A crossing between two media (an interface, or a solid's surface): a solid's own local
    /// light seen from outside, then the Fresnel-weighted reflected and refracted rays (total
    /// internal reflection sends everything back).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn dielectric(
        &mut self,
        id: usize,
        ray: &Ray,
        at: &SurfacePoint,
        surface: Surface,
        cr: Crossing,
        stack: MediumStack,
        depth: u32,
    ) -> Option<Vec3> {
        let world = self.world;
        let min_energy = world.settings.min_energy;
        let (ns_face, n_face, w) = (at.ns_face, at.n_face, at.w);
        let p_out = at.p + n_face * RAY_EPSILON;
        let p_in = at.p - n_face * RAY_EPSILON;
        let mut color = Vec3::ZERO;
        if let Surface::Solid { material, .. } = surface {
            let mat = &world.materials[material as usize];
            if at.front && mat.has_local() {
                color += self.local(p_out, ns_face, n_face, -ray.dir, mat, stack, Some(id));
            }
        }
        let m_from = &world.media[cr.from as usize];
        let m_to = &world.media[cr.to as usize];
        let blur = m_from.blur.max(m_to.blur);
        let (n1, n2) = (m_from.ior, m_to.ior);
        let eta = n1 / n2;
        let mut t_dir = refract(ray.dir, ns_face, eta);
        let mut n_used = ns_face;
        if t_dir.is_some_and(|t| t.dot(n_face) >= 0.0) {
            t_dir = refract(ray.dir, n_face, eta);
            n_used = n_face;
        }
        let f = match t_dir {
            None => 1.0,
            Some(_) => fresnel_dielectric(-ray.dir.dot(n_used), n1, n2),
        };
        if max3(w * f) >= min_energy {
            let r = self.reflected(ray.dir, ns_face, n_face, blur);
            let c = self.child(
                id,
                &Ray::new(p_out, r),
                stack,
                depth + 1,
                w * f,
                RayKind::Reflected,
            )?;
            color += f * c;
        }
        if let Some(t) = t_dir {
            // Radiance crossing into a denser medium is spread over a wider cone on the
            // eye's side: the ray carries (n₁/n₂)² of it (radiance over n² is what a ray
            // keeps). A ray that leaves again gets it back, so glass in air is unchanged;
            // a floor under water looks darker by 1/n², as a path tracer shows it.
            let e_t = (m_to.tint * (eta * eta)) * (1.0 - f);
            if max3(w * e_t) >= min_energy {
                let mut tg = t;
                if blur > 0.0 {
                    let [r1, r2] = pair(self.rng);
                    let g = glossy(t, blur, r1, r2);
                    if g.dot(n_face) < 0.0 {
                        tg = g;
                    }
                }
                let c = self.child(
                    id,
                    &Ray::new(p_in, tg),
                    cr.after,
                    depth + 1,
                    w * e_t,
                    RayKind::Refracted,
                )?;
                color += e_t * c;
            }
        }
        Some(color)
    }

    /// Radiance of a secondary ray spawned by ray `id`; when that subtree is invalid (it reached
    /// the maximum depth), ray `id` is finished as invalid too and `None` passes up the tree.
    #[inline]
    fn child(
        &mut self,
        id: usize,
        ray: &Ray,
        stack: MediumStack,
        depth: u32,
        weight: Vec3,
        kind: RayKind,
    ) -> Option<Vec3> {
        let c = self.radiance(ray, stack, depth, weight, kind, Some(id));
        if c.is_none() {
            self.rec.finish(id, None);
        }
        c
    }

    /// Mirror direction about the shading normal, blurred by eq. 4.1, kept above the surface.
    #[inline]
    fn reflected(&mut self, d: Vec3, ns: Vec3, ng: Vec3, blur: f32) -> Vec3 {
        let mut r = reflect(d, ns);
        if r.dot(ng) <= 0.0 {
            r = reflect(d, ng);
        }
        if blur > 0.0 {
            let [r1, r2] = pair(self.rng);
            let g = glossy(r, blur, r1, r2);
            if g.dot(ng) > 0.0 {
                return g;
            }
        }
        r
    }

    /// Direct light (Phong eq. 3.4, radiometric) and ambient at `p` seen from direction `v`,
    /// with, when the maps are on, the caustic photons' light and the final gathers' bounced
    /// light (both Lambert).
    /// The four-lane path has a copy of this for speed (`packet::lights4`), pinned to it bit
    /// for bit by tests; change both together.
    #[allow(clippy::too_many_arguments)]
    fn local(
        &mut self,
        p: Vec3,
        ns: Vec3,
        ng: Vec3,
        v: Vec3,
        mat: &Mat,
        stack: MediumStack,
        parent: Option<usize>,
    ) -> Vec3 {
        let world = self.world;
        let mut c = mat.ambient * world.settings.ambient_light;
        let albedo = mat.albedo(p, ng);
        let has_spec = mat.specular != Vec3::ZERO;
        if albedo == Vec3::ZERO && !has_spec {
            return c;
        }
        let diffuse = albedo * std::f32::consts::FRAC_1_PI;
        let spec_norm = (mat.shininess + 2.0) * 0.5 * std::f32::consts::FRAC_1_PI;
        let brdf = |l: Vec3| -> Vec3 {
            if has_spec {
                let r = reflect(-l, ns);
                let cos_a = r.dot(v).max(0.0);
                diffuse + mat.specular * spec_norm * cos_a.powf(mat.shininess)
            } else {
                diffuse
            }
        };
        for light in &world.lights {
            // Each term's unshadowed value is formed before its shadow ray, so only it (not the
            // geometry it came from) lives across the shadow ray's traversal.
            match *light {
                LightSource::Point {
                    position,
                    intensity,
                } => {
                    let l = position - p;
                    let d2 = l.length_squared();
                    let d = d2.sqrt();
                    let ldir = l / d;
                    let cos_i = ldir.dot(ns);
                    if ldir.dot(ng) <= 0.0 || cos_i <= 0.0 {
                        continue;
                    }
                    let term = intensity / d2 * cos_i * brdf(ldir);
                    let tr = self.shadow(p, ldir, d, stack, parent);
                    // A dark shadow adds nothing (not even a NaN from a degenerate term).
                    if tr != Vec3::ZERO {
                        c += tr * term;
                    }
                }
                LightSource::Area {
                    center,
                    u,
                    v: lv,
                    normal,
                    gx,
                    gy,
                    sample_radiance: scale,
                    inv_grid: [inv_gx, inv_gy],
                    ..
                } => {
                    // The unshadowed term of the light point at cell coordinates (s, t) ∈ [0, 1)².
                    let term = |s: f32, t: f32| {
                        let q = center + (2.0 * s - 1.0) * u + (2.0 * t - 1.0) * lv;
                        area_term(q - p, normal, ns, ng, scale, &brdf)
                    };
                    if gx * gy == 1 {
                        // One sample: the stratified offset this pixel sample owns.
                        let [s, t] = self.light_offset;
                        if let Some((ldir, d, term)) = term(s, t) {
                            let tr = self.shadow(p, ldir, d * (1.0 - 1e-5), stack, parent);
                            if tr != Vec3::ZERO {
                                c += tr * term;
                            }
                        }
                        continue;
                    }
                    for j in 0..gy {
                        for i in 0..gx {
                            let off = pair(self.rng);
                            let s = (i as f32 + off[0]) * inv_gx;
                            let t = (j as f32 + off[1]) * inv_gy;
                            if let Some((ldir, d, term)) = term(s, t) {
                                let tr = self.shadow(p, ldir, d * (1.0 - 1e-5), stack, parent);
                                if tr != Vec3::ZERO {
                                    c += tr * term;
                                }
                            }
                        }
                    }
                }
            }
        }
        if let Some(map) = self.caustics {
            // Light focused through glass and liquid: Lambert × the photons' irradiance.
            c += diffuse * map.irradiance_at(self.memo.as_deref_mut(), p, ng);
        }
        if let Some(g) = self.indirect
            && albedo != Vec3::ZERO
        {
            // Light bounced from other surfaces: ρ/π × π × the gather rays' mean radiance.
            let cast = GlobalMap::gather_count(self.gather_rays, gather_coin(self.light_offset));
            if cast > 0 {
                let e = g.incident(world, (p, ng), stack, cast, self.gather_rays);
                c += diffuse * (std::f32::consts::PI * e);
                self.rays += u64::from(cast);
            }
        }
        c
    }

    /// Transmittance from `origin` along `dir` over `dist`: zero at an opaque surface, reduced by
    /// Fresnel transmission, tint and absorption through transparent ones.
    pub(crate) fn shadow(
        &mut self,
        origin: Vec3,
        dir: Vec3,
        dist: f32,
        stack: MediumStack,
        parent: Option<usize>,
    ) -> Vec3 {
        let ray = Ray::new(origin, dir);
        let first = self.world.intersect(&ray, 0.0, dist, false);
        self.shadow_after(&ray, dist, stack, parent, first)
    }

    /// [`Tracer::shadow`] along `ray` once its first hit `first` is known.
    pub(crate) fn shadow_after(
        &mut self,
        ray: &Ray,
        dist: f32,
        stack: MediumStack,
        parent: Option<usize>,
        first: Option<Hit>,
    ) -> Vec3 {
        let start = ShadowState {
            tr: Vec3::ONE,
            t0: 0.0,
            stack,
            left: MAX_SHADOW_CROSSINGS,
        };
        self.shadow_on(ray, dist, start, parent, first)
    }

    /// The rest of a shadow ray from `state`, its next hit `first` already found (from
    /// `state.t0`): [`Tracer::shadow_after`] from the start, the four-lane path when its lanes part.
    pub(crate) fn shadow_on(
        &mut self,
        ray: &Ray,
        dist: f32,
        state: ShadowState,
        parent: Option<usize>,
        first: Option<Hit>,
    ) -> Vec3 {
        let world = self.world;
        let dir = ray.dir;
        let id = self.rec.begin(parent, RayKind::Shadow, 0, ray, Vec3::ONE);
        let ShadowState {
            mut tr,
            mut t0,
            mut stack,
            left,
        } = state;
        let mut first = Some(first);
        for _ in 0..left {
            self.rays += 1;
            let sigma = world.media[stack.top() as usize].sigma;
            let hit = match first.take() {
                Some(h) => h,
                None => world.intersect(ray, t0, dist, false),
            };
            let Some(h) = hit else {
                tr *= transmittance(sigma, dist - t0);
                self.rec.finish(id, Some(tr));
                return tr;
            };
            tr *= transmittance(sigma, h.t - t0);
            let p = ray.at(h.t);
            let (ng, _, surface) = world.surface_at(&h, p);
            let front = dir.dot(ng) < 0.0;
            if R::ON && t0 == 0.0 {
                self.rec.hit(
                    id,
                    RecordedHit {
                        t: h.t,
                        point: p,
                        object: match h.kind {
                            HitKind::Object(i) => world.object_labels[i as usize].clone(),
                            k => format!("{k:?}"),
                        },
                        shading_normal: ng,
                        geometric_normal: ng,
                        front,
                        media: (String::new(), String::new()),
                    },
                );
            }
            let Some(cr) = crossing(surface, front, stack).filter(|_| self.caustics.is_none())
            else {
                // Opaque, or transparent with caustics on (light through it comes as photons).
                self.rec.finish(id, Some(Vec3::ZERO));
                return Vec3::ZERO;
            };
            t0 = h.t + 1e-5;
            if cr.wrong_side {
                continue;
            }
            let (n1, n2) = (
                world.media[cr.from as usize].ior,
                world.media[cr.to as usize].ior,
            );
            // Fresnel of the straight ray at each crossing, total internal reflection included.
            // A straight shadow ray is not a light path; through a ball this keeps the outer ring
            // of its shadow dark, as in reality (light there is bent into the central caustic), and
            // it matched Mitsuba on the penumbra (+0.9 % against +5.8 % when Fresnel is taken from
            // the less dense side, which never totally reflects).
            let f = fresnel_dielectric(dir.dot(ng).abs(), n1, n2);
            tr *= (1.0 - f) * world.media[cr.to as usize].tint;
            stack = cr.after;
            if max3(tr) < 1e-4 {
                break;
            }
        }
        self.rec.finish(id, Some(Vec3::ZERO));
        Vec3::ZERO
    }
}
