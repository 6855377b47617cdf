//! Per-fluid solver parameters derived from the scene (`docs/solver.md` §4): rest density from
//! the fluid's own lattice (thesis eq. 2.5 summed over a cubic lattice of spacing s, self
//! excluded), and the stiffness k from a target speed of sound c by the linearisation
//! `c² = ½·k·M·ρ0 + 3/2·k^near·M_n·ρ0^near`, with the lattice sums `M = Σ(1−q)·r·r̂x²` and
//! `M_n = Σ(1−q)²·r·r̂x²`.

use liquidsim_scene::{Fluid, PressureModel};

/// Sums of the kernels over a cubic lattice of spacing `s` within radius `h` (self excluded).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LatticeSums {
    /// Σ(1−q)² (thesis eq. 2.5): the lattice's density.
    pub density: f32,
    /// Σ(1−q)³ (thesis eq. 2.7): the lattice's near density.
    pub near_density: f32,
    /// M = Σ(1−q)·r·r̂x² in metres.
    pub m: f32,
    /// M_n = Σ(1−q)²·r·r̂x² in metres.
    pub m_near: f32,
    /// M_s = Σ(1−q)·r²·r̂x²·r̂y² in m²: the shear stress the symmetric viscosity carries
    /// (`docs/solver.md` §5.1).
    pub m_shear: f32,
    /// Number of lattice neighbours closer than h.
    pub neighbours: u32,
}

/// The kernel sums of a cubic lattice of spacing `s` for interaction radius `h`.
pub fn lattice_sums(s: f32, h: f32) -> LatticeSums {
    let n = (h / s).ceil() as i32 + 1;
    let (mut d, mut dn, mut m, mut mn, mut ms, mut count) = (0f64, 0f64, 0f64, 0f64, 0f64, 0u32);
    for k in -n..=n {
        for j in -n..=n {
            for i in -n..=n {
                if i == 0 && j == 0 && k == 0 {
                    continue;
                }
                let r = (s as f64) * ((i * i + j * j + k * k) as f64).sqrt();
                let q = r / h as f64;
                if q >= 1.0 {
                    continue;
                }
                let om = 1.0 - q;
                let cx2 = (i * i) as f64 / (i * i + j * j + k * k) as f64;
                let cy2 = (j * j) as f64 / (i * i + j * j + k * k) as f64;
                ms += om * r * r * cx2 * cy2;
                d += om * om;
                dn += om * om * om;
                m += om * r * cx2;
                mn += om * om * r * cx2;
                count += 1;
            }
        }
    }
    LatticeSums {
        density: d as f32,
        near_density: dn as f32,
        m: m as f32,
        m_near: mn as f32,
        m_shear: ms as f32,
        neighbours: count,
    }
}

/// The solver's view of one fluid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FluidParams {
    /// Interaction radius h in metres.
    pub h: f32,
    /// Particle spacing s in metres.
    pub spacing: f32,
    /// Rest density ρ0 (kernel units).
    pub rest_density: f32,
    /// Stiffness k in m/s² (eq. 2.6).
    pub stiffness: f32,
    /// Near stiffness k^near in m/s² (eq. 2.8); forced to 0 in the water regime.
    pub near_stiffness: f32,
    /// Whether pressure is clamped at zero (water regime, `docs/solver.md` §4.1).
    pub clamp_pressure: bool,
    /// Linear viscosity σ in 1/s (eq. 2.11).
    pub sigma: f32,
    /// Quadratic viscosity β in 1/m (eq. 2.11).
    pub beta: f32,
    /// The symmetric viscosity's rate σ_ν = 4ν/M_s in 1/s, ν the kinematic viscosity
    /// (`docs/solver.md` §5.1): (2.11)'s linear term on every pair, approaching or not.
    pub nu_rate: f32,
    /// Surface tension σ in N/m (`tension`).
    pub surface_tension: f32,
    /// Adhesion to boundary particles, dimensionless (`tension`).
    pub adhesion: f32,
    /// Spring stiffness in 1/s² (eq. 2.15).
    pub spring_stiffness: f32,
    /// Plasticity α in 1/s (eqs. 2.13–2.14).
    pub plasticity: f32,
    /// Yield ratio γ (eq. 2.12).
    pub yield_ratio: f32,
    /// Friction μ of the fluid against solids.
    pub friction: f32,
    /// Relative particle mass m_i (eq. 2.22).
    pub mass: f32,
    /// Diffusibility Φ_i (eq. 2.23).
    pub diffusibility: f32,
    /// Repulsion ξ'_i, dimensionless (eq. 2.24).
    pub repulsion: f32,
    /// Effective speed of sound in m/s from the linearisation (for the stability number).
    pub speed_of_sound: f32,
}

impl FluidParams {
    /// Derives the solver parameters of `fluid`; an error names the setting that cannot work.
    pub fn from_fluid(fluid: &Fluid, index: usize) -> Result<Self, String> {
        let s = fluid.spacing;
        let h = fluid.h();
        if !(s > 0.0 && s.is_finite() && h > s && h.is_finite()) {
            return Err(format!(
                "fluids[{index}].interaction_radius: spacing {s} and interaction radius {h} must be finite with h > s > 0"
            ));
        }
        let sums = lattice_sums(s, h);
        let lattice_density = fluid.rest_density.unwrap_or(sums.density);
        let water = fluid.pressure == PressureModel::Water;
        let near = if water { 0.0 } else { fluid.near_stiffness };
        let c_sq_near = 1.5 * near * sums.m_near * sums.near_density;
        let stiffness = match fluid.stiffness {
            Some(k) => k,
            None => {
                let c = fluid
                    .speed_of_sound
                    .unwrap_or(Fluid::DEFAULT_SPEED_OF_SOUND);
                let k = (c * c - c_sq_near) / (0.5 * sums.m * lattice_density);
                if k.is_infinite() && k > 0.0 || (c * c).is_infinite() {
                    return Err(format!(
                        "fluids[{index}].speed_of_sound: {c} m/s asks for a stiffness beyond single \
                         precision; lower it or give stiffness"
                    ));
                }
                if k.is_nan() || k < 0.0 || !k.is_finite() {
                    return Err(format!(
                        "fluids[{index}].speed_of_sound: {c} m/s is too low for near_stiffness {near} \
                         (the near pressure alone gives a faster sound speed); raise it or give stiffness"
                    ));
                }
                k
            }
        };
        // The near pressure always pushes; with an unclamped pressure the lattice is at rest only
        // where the two balance, k(ρ−ρ0)·M + k^near·ρ^near·M_n = 0 (the pair displacements' virial
        // across a plane). Without this shift a cohesive body swells until its density has fallen
        // by ρ^near·k^near/k — a blob spreads into a film. An explicit rest_density is kept.
        let rest_density = match fluid.rest_density {
            None if !water && stiffness > 0.0 => {
                lattice_density + near / stiffness * sums.near_density * sums.m_near / sums.m
            }
            _ => lattice_density,
        };
        let c_sq = 0.5 * stiffness * sums.m * lattice_density + c_sq_near;
        Ok(FluidParams {
            h,
            spacing: s,
            rest_density,
            stiffness,
            near_stiffness: near,
            clamp_pressure: water,
            sigma: fluid.linear_viscosity,
            beta: fluid.quadratic_viscosity,
            nu_rate: if fluid.kinematic_viscosity > 0.0 {
                4.0 * fluid.kinematic_viscosity / sums.m_shear
            } else {
                0.0
            },
            surface_tension: fluid.surface_tension,
            adhesion: fluid.adhesion,
            spring_stiffness: fluid.spring_stiffness,
            plasticity: fluid.plasticity,
            yield_ratio: fluid.yield_ratio,
            friction: fluid.friction,
            mass: fluid.mass,
            diffusibility: fluid.diffusibility,
            repulsion: fluid.repulsion,
            speed_of_sound: c_sq.max(0.0).sqrt(),
        })
    }

    /// Pressure and near pressure for density `rho` and near density `rho_near` (eqs. 2.6, 2.8).
    #[inline(always)]
    pub fn pressures(&self, rho: f32, rho_near: f32) -> (f32, f32) {
        let p = self.stiffness * (rho - self.rest_density);
        if self.clamp_pressure {
            (p.max(0.0), 0.0)
        } else {
            (p, self.near_stiffness * rho_near)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lattice_density_is_the_cubic_lattice_sum() {
        let l = lattice_sums(1.0, 2.0);
        assert_eq!(l.neighbours, 26);
        assert!((l.density - 2.673).abs() < 1e-3, "{}", l.density);
        assert!((l.near_density - 1.071).abs() < 1e-3, "{}", l.near_density);
    }

    // That the stiffness gives the asked speed of sound is tested by its consequence, the
    // hydrostatic compression of a column (`tests/rest.rs`).
    #[test]
    fn water_regime_clamps_pressure_and_has_no_near_pressure() {
        let mut f = Fluid::new("w", 0.01);
        f.speed_of_sound = Some(30.0);
        f.near_stiffness = 5.0;
        let p = FluidParams::from_fluid(&f, 0).unwrap();
        assert_eq!(p.near_stiffness, 0.0);
        assert!(p.clamp_pressure);
        assert_eq!(p.pressures(p.rest_density - 0.1, 1.0), (0.0, 0.0));
        assert!(p.pressures(p.rest_density + 0.1, 1.0).0 > 0.0);
    }
}
