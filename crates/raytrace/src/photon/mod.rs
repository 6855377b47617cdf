//! Caustics by photon mapping (Jensen 1996, "Global illumination using photon maps"; Jensen
//! 2001, "Realistic Image Synthesis Using Photon Mapping"): photons leave the lights with their
//! power, are aimed at the transparent objects and follow specular chains through them —
//! Fresnel reflection or refraction chosen by Russian roulette, total internal reflection,
//! tint on entering a medium, Beer–Lambert absorption e^(−σd) along every segment, opaque
//! mirrors — and are stored where they land on a diffuse surface after at least one specular
//! bounce (paths L S+ D): the caustic map. At every diffuse hit of an eye path the tracer adds
//! ρ/π · E, E the photons' power per unit area inside a disc of radius `gather_radius`.
//!
//! - [`emit`]: photon origins, directions and powers, one seeded random stream per photon;
//! - [`map`]: the photons in a hashed grid of cells one gather radius wide, built in photon
//!   order, so the map (and the image) is the same for any number of threads;
//! - [`gather`]: the irradiance estimate at a point.
//!
//! With caustics on, shadow rays stop at transparent surfaces (the straight shadow ray through
//! glass is not a light path; its light arrives as photons instead).

pub mod emit;
pub mod gather;
pub mod map;

pub use map::{CausticMap, Photon};
