//! The LiquidSim surface extractor: particles to a sparse scalar field to a welded triangle mesh by
//! marching cubes (Lorensen & Cline 1987), with shared interfaces between fluids (SPEC §2).
//! The code arrives with the meshing issue.
