//! Photon mapping (Jensen 1996, "Global illumination using photon maps"; Jensen 2001,
//! "Realistic Image Synthesis Using Photon Mapping"): light that reaches diffuse surfaces by
//! other ways than a straight shadow ray.
//!
//! - Caustics ([`emit`]): photons leave the lights with their power, are aimed at the
//!   transparent objects and follow specular chains through them; they are stored where they
//!   land on a diffuse surface after at least one specular bounce (paths L S+ D): the caustic
//!   map. At every diffuse hit of an eye path the tracer adds ρ/π · E, E the photons' power per
//!   unit area inside a disc of radius `gather_radius`.
//! - Bounced light ([`global`]): photons leave the lights in all directions, bounce between
//!   diffuse surfaces by Russian roulette and are stored at every one; final-gather rays from
//!   the eye paths' diffuse hits read the map's precomputed irradiance where they land.
//! - `walk`: how photons and gather rays go through glass and liquid — Fresnel reflection or
//!   refraction chosen by Russian roulette, total internal reflection, tint on entering a
//!   medium, Beer–Lambert absorption e^(−σd) along every segment, opaque mirrors;
//! - [`map`]: photons in a hashed grid, built in photon order, so a map (and the image) is the
//!   same for any number of threads; [`gather`]: the irradiance estimate at a point.
//!
//! With caustics on, shadow rays stop at transparent surfaces (the straight shadow ray through
//! glass is not a light path; its light arrives as photons instead).
//!
//! Written up in `docs/caustics.md`.

pub mod emit;
pub mod gather;
pub mod global;
pub mod map;
pub(crate) mod walk;

pub use gather::GatherMemo;
pub use global::GlobalMap;
pub use map::CausticMap;

use glam::Vec3;
use liquidsim_scene::rng::Rng;
use rayon::prelude::*;

/// A stored photon: where it landed, the surface's normal there and its power in watts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Photon {
    /// Position (just off the surface, on the side the photon came from).
    pub position: Vec3,
    /// Unit normal of the surface, facing the photon's side.
    pub normal: Vec3,
    /// Power per channel in watts.
    pub power: Vec3,
}

impl Photon {
    /// A photon at `position` on a surface of normal `normal` carrying `power`.
    pub fn new(position: Vec3, normal: Vec3, power: Vec3) -> Photon {
        Photon {
            position,
            normal,
            power,
        }
    }
}

/// Photons traced per parallel work item (the unit whose results are concatenated in order).
const CHUNK: u32 = 4096;

/// Traces photons `0..count` in parallel, photon `i` by `one(&mut its stream, &mut stored)`
/// with its own stream `Rng::stream(seed, i)`, and returns what they stored in photon order:
/// the same photons whatever the number of threads.
fn in_photon_order(
    count: u32,
    seed: u64,
    one: impl Fn(&mut Rng, &mut Vec<Photon>) + Sync,
) -> Vec<Photon> {
    let chunks: Vec<Vec<Photon>> = (0..count.div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| {
            let mut out = Vec::new();
            for i in c * CHUNK..((c + 1) * CHUNK).min(count) {
                one(&mut Rng::stream(seed, u64::from(i)), &mut out);
            }
            out
        })
        .collect();
    chunks.concat()
}
