//! The LiquidSim renderer: a distributed ray tracer (Whitted 1980, Cook et al. 1984) with refraction,
//! Fresnel, Beer–Lambert absorption, area lights and glossy surfaces over a BVH (SPEC §3).
//! The code arrives with the rendering issue.
