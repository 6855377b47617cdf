//! The LiquidSim solver: viscoelastic SPH after Clavet, Beaudoin and Poulin (2005), with the thesis'
//! fixed boundary particles (Algorithm 2.1), wet-friction collisions and several fluids
//! (`../shared/design/SPEC.md` §1). The code arrives with the simulation issue.
