//! The distributed Whitted ray tracer as an [`Integrator`]: each camera sample is traced by the
//! scalar [`Tracer`], or four samples of a pixel at a time by the four-lane path (`packet`)
//! where the render's `LanePlan` allows it, with the same bits either way.

use glam::Vec3;

use crate::camera::Camera;
use crate::integrator::{Integrator, MediumStack, PixelScratch, RayKind, Recorder, Tracer};
use crate::packet;
use crate::photon::{CausticMap, GlobalMap};
use crate::plan::LanePlan;
use crate::sampler::{pixel_rng, pixel_samples};
use crate::world::World;

/// The Whitted-style integrator of a world.
#[derive(Debug, Clone)]
pub struct Whitted<'w> {
    world: &'w World,
    plan: LanePlan,
    caustics: Option<CausticMap>,
    indirect: Option<GlobalMap>,
}

impl<'w> Whitted<'w> {
    /// The integrator for `world`, with the lane plan the world allows and, when the scene
    /// asks for caustics and has transparent objects, its caustic photon map (traced here, in
    /// parallel, the same for any number of threads).
    pub fn new(world: &'w World) -> Whitted<'w> {
        // The two maps side by side: each traces its photons in parallel, and one's serial
        // sorting overlaps the other's tracing.
        let (caustics, indirect) =
            rayon::join(|| CausticMap::build(world), || GlobalMap::build(world));
        Whitted {
            world,
            plan: LanePlan::new(world),
            caustics,
            indirect,
        }
    }

    /// The global photon map (light bounced between diffuse surfaces), if any.
    pub fn global_map(&self) -> Option<&GlobalMap> {
        self.indirect.as_ref()
    }

    /// The caustic photon map, if any.
    pub fn caustic_map(&self) -> Option<&CausticMap> {
        self.caustics.as_ref()
    }

    /// The same integrator with another lane plan (tests compare lanes against scalar).
    #[cfg(test)]
    pub(crate) fn with_plan(mut self, plan: LanePlan) -> Whitted<'w> {
        self.plan = plan;
        self
    }
}

impl Integrator for Whitted<'_> {
    fn world(&self) -> &World {
        self.world
    }

    fn fingerprint(&self) -> u64 {
        0
    }

    fn pixel<R: Recorder>(
        &self,
        camera: &Camera,
        (x, y, width): (u32, u32, u32),
        spp: u32,
        scratch: &mut PixelScratch,
        rays: &mut u64,
        rec: &mut R,
    ) -> (Vec3, bool) {
        let world = self.world;
        let mut rng = pixel_rng(world.settings.seed, x, y, width);
        // Lattice caustic estimates where several samples share a lattice cell (at the distance
        // the camera looks at).
        let footprint =
            camera.pixel_angle() * (world.camera.target - world.camera.position).length();
        let lattice = (self.caustics.as_ref()).is_some_and(|m| m.lattice_pays(footprint, spp));
        let spp = spp as usize;
        let buf = scratch;
        pixel_samples(&mut rng, spp, &mut buf.points, &mut buf.offsets);
        let mut acc = packet::Accum::default();
        let mut tracer = Tracer {
            world,
            rng: &mut rng,
            light_offset: [0.5, 0.5],
            rays: 0,
            rec,
            plan: self.plan,
            caustics: self.caustics.as_ref(),
            indirect: self.indirect.as_ref(),
            gather_rays: world.settings.gather_rays as f32 / spp as f32,
            memo: lattice.then_some(&mut buf.memo),
        };
        let mut s = 0;
        if !R::ON && self.plan.packets {
            // Four samples at a time (the same values as one by one, see `packet`).
            while s + 4 <= spp {
                let (pts, offs) = (&buf.points[s..s + 4], &buf.offsets[s..s + 4]);
                packet::primary4(&mut tracer, camera, (x, y), pts, offs, &mut acc);
                s += 4;
            }
        }
        for s in s..spp {
            let [jx, jy] = buf.points[s];
            let ray = camera.ray(x as f32 + jx, y as f32 + jy);
            tracer.light_offset = buf.offsets[s];
            let c = tracer.radiance(
                &ray,
                MediumStack::default(),
                0,
                Vec3::ONE,
                RayKind::Primary,
                None,
            );
            acc.add(s, c);
        }
        *rays += tracer.rays;
        let (sum, n) = acc.total();
        if n > 0 {
            (sum / n as f32, true)
        } else {
            (Vec3::ZERO, false)
        }
    }
}
