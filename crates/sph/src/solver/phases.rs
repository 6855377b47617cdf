//! The step's phases (`docs/solver.md` §2), in the order `Solver::step_dt` runs them:
//!
//! 0. `Solver::place_solids`: the moving solids at their pose at the step's end time;
//! 1. `Solver::apply_gravity`: v += dt·g;
//! 2. the neighbour search on the predicted positions x + dt·v (`neighbours`);
//! 3. `Solver::viscosity_impulses` (Clavet Algorithm 5, thesis eqs. 2.10–2.11) with the surface
//!    forces' pair terms;
//! 4. `Solver::advance_positions`: x_prev = x, x += dt·v;
//! 5. `Solver::springs_step` (Clavet Algorithms 3–4, thesis eqs. 2.12–2.15), when on;
//! 6. `Solver::relaxation` (Clavet Algorithm 2, thesis eqs. 2.5–2.9) against the boundary
//!    particles' own pressures (thesis Algorithm 2.1, `docs/solver.md` §8.3);
//! 7. `Solver::velocities_and_collisions`: v = (x − x_prev)/dt, then collisions with wet
//!    friction (thesis eqs. 2.16–2.19);
//!
//! then the checks (non-finite values, escape, density). Phases 3 and 6 are Gauss–Seidel sweeps
//! by colour class (`Solver::sweep_pairs`, `Solver::sweep`). Without springs, phase 4 reads the
//! velocities from the viscosity's arrays and writes the predicted positions straight into the
//! relaxation's (`Solver::advance_into_sweep`), and phase 7 takes the relaxed positions from
//! there: the same values, without copying each array back and forth.

use rayon::prelude::*;

use super::*;

/// Wall-clock laps of the step's phases.
struct Clock(Instant);

impl Clock {
    fn start() -> Clock {
        Clock(Instant::now())
    }

    /// Adds the time since the last lap to `into`.
    fn lap(&mut self, into: &mut f64) {
        let now = Instant::now();
        *into += (now - self.0).as_secs_f64();
        self.0 = now;
    }
}

impl Solver {
    /// [`Self::step_dt`] on the calling thread: one step of the prediction–relaxation scheme
    /// (Clavet et al. 2005, Algorithm 1; thesis Algorithm 2.2), phase by phase.
    pub(super) fn step_dt_here(&mut self, dt: f64) -> Result<(), SimError> {
        if !self.arrivals.is_empty() {
            self.add_arrivals(dt)?;
        }
        if self.p.is_empty() {
            self.time += dt;
            self.steps += 1;
            return Ok(());
        }
        let dt32 = dt as f32;
        let mut clock = Clock::start();
        // The walls where the step ends: moving solids at their pose at t + dt.
        self.place_solids(self.time + dt);
        self.apply_gravity(dt32);
        clock.lap(&mut self.times.external);
        self.neighbour_search(dt32);
        clock.lap(&mut self.times.neighbours);
        // Without springs between them, the viscosity's velocities and the relaxation's
        // positions stay in the sweeps' arrays through the prediction (phase 7 sets every
        // velocity anew): the same values, two fewer copies of each array.
        let fused = self.use_relaxation && !self.use_springs;
        let in_sv = self.viscosity_sweep(dt32, !fused);
        clock.lap(&mut self.times.viscosity);
        if fused {
            self.advance_into_sweep(dt32, in_sv);
        } else {
            self.advance_positions(dt32);
        }
        clock.lap(&mut self.times.external);
        if self.use_springs {
            self.springs_step(dt32);
        }
        clock.lap(&mut self.times.springs);
        if fused {
            self.relax_swept(dt32, false);
        } else if self.use_relaxation {
            self.relaxation(dt32);
        }
        clock.lap(&mut self.times.relaxation);
        let (escaped, bad) = self.velocities_and_collisions_from(dt32, fused);
        self.time += dt;
        self.steps += 1;
        clock.lap(&mut self.times.collisions);
        self.check_step(dt, bad, escaped)
    }

    /// Phase 1, external forces: v += dt·g.
    pub(super) fn apply_gravity(&mut self, dt: f32) {
        let g = self.gravity * dt;
        self.p
            .vel
            .par_iter_mut()
            .with_min_len(4096)
            .for_each(|v| *v += g);
    }

    /// Phase 3, viscosity impulses and surface forces in one sweep over the pairs (the phase
    /// times count both as viscosity); nothing when neither is on.
    #[cfg(test)]
    pub(super) fn viscosity_impulses(&mut self, dt: f32) {
        self.viscosity_sweep(dt, true);
    }

    /// [`Solver::viscosity_impulses`], leaving the new velocities in `sv` alone (returning
    /// true) unless `write_back` or moving walls need them in the particles.
    fn viscosity_sweep(&mut self, dt: f32, write_back: bool) -> bool {
        let viscous = self.use_viscosity
            && self
                .fluids
                .iter()
                .any(|f| f.sigma > 0.0 || f.beta > 0.0 || f.nu_rate > 0.0);
        if !(viscous || self.tension.on) {
            return false;
        }
        self.ws.sp.fill_from(&self.p.pos);
        self.ws.sv.fill_from(&self.p.vel);
        if self.tension.on && !self.tension.fresh {
            self.surface_tension_prepare();
        }
        self.viscosity(dt, viscous);
        let moves = viscous && self.boundary.moves();
        if write_back || moves {
            self.ws.sv.write_to(&mut self.p.vel);
        }
        if moves {
            self.moving_wall_viscosity(dt);
        }
        !(write_back || moves)
    }

    /// Viscosity impulses against the boundary particles of moving solids, which carry their
    /// solid's velocity: each fluid particle takes the half impulse (2.10–2.11) of every
    /// approaching wall particle within h, as from a fluid particle that does not give way, so
    /// a moving wall drags the fluid by its viscosity. (Fixed walls have no viscosity term.)
    /// Each particle updates only itself: the same bits in any order.
    pub(super) fn moving_wall_viscosity(&mut self, dt: f32) {
        let bd = &self.boundary;
        let (grid, nbr) = (&self.ws.grid, &self.ws.nbr);
        let (fluids, fluid, pos) = (&self.fluids, &self.p.fluid, &self.p.pos);
        let vel = SharedMut(self.p.vel.as_mut_ptr());
        let (h2, inv_h, half_dt) = (self.h * self.h, self.inv_h, 0.5 * dt);
        let plates = &self.plates;
        (0..grid.cells() as u32)
            .into_par_iter()
            .with_min_len(64)
            .for_each(|c| {
                let nc = nbr.get(c);
                let (s, e) = grid.range(c);
                for i in s as usize..e as usize {
                    let fi = &fluids[fluid[i] as usize];
                    let pi = pos[i];
                    // SAFETY: cell ranges are disjoint; each task touches its cell's particles.
                    let mut vi = unsafe { *vel.at(i) };
                    for &bc in nc.b {
                        let (bs, be) = bd.grid.range(bc);
                        for b in bs as usize..be as usize {
                            let d = bd.pos[b] - pi;
                            let r2 = d.length_squared();
                            if r2 >= h2 || r2 == 0.0 || !bd.on_moving_solid(b) {
                                continue;
                            }
                            if plates.hidden(pi, bd.pos[b]) {
                                continue;
                            }
                            let r = r2.sqrt();
                            let u = (vi - bd.vel[b]).dot(d) / r;
                            if u > 0.0 {
                                let k = half_dt * (1.0 - r * inv_h) / r;
                                vi -= d * (k * u * (fi.sigma + fi.beta * u));
                            }
                        }
                    }
                    // SAFETY: as above.
                    unsafe { *vel.at(i) = vi };
                }
            });
    }

    /// Phase 4, prediction: x_prev = x, x += dt·v.
    pub(super) fn advance_positions(&mut self, dt: f32) {
        // One pass for both (a copy, then a pass of its own, read the positions twice).
        resize_tight(&mut self.p.prev, self.p.pos.len(), Vec3A::ZERO);
        self.p
            .pos
            .par_iter_mut()
            .zip(self.p.prev.par_iter_mut())
            .zip(self.p.vel.par_iter())
            .with_min_len(4096)
            .for_each(|((x, xp), v)| {
                *xp = *x;
                *x += *v * dt;
            });
    }

    /// [`Solver::advance_positions`] into the relaxation's arrays: x_prev = x, and x + dt·v
    /// (v from `sv` when `in_sv`, else the particles') into `sp` only, the particles' own
    /// positions being set from `sp` by phase 7 ([`Solver::velocities_and_collisions_from`]).
    fn advance_into_sweep(&mut self, dt: f32, in_sv: bool) {
        let n = self.p.pos.len();
        resize_tight(&mut self.p.prev, n, Vec3A::ZERO);
        let sp = &mut self.ws.sp;
        for a in [&mut sp.x, &mut sp.y, &mut sp.z] {
            resize_tight(a, n, 0.0);
        }
        let (sv, vel) = (&self.ws.sv, &self.p.vel);
        sp.x.par_iter_mut()
            .zip(sp.y.par_iter_mut())
            .zip(sp.z.par_iter_mut())
            .zip(self.p.prev.par_iter_mut())
            .zip(self.p.pos.par_iter())
            .enumerate()
            .with_min_len(4096)
            .for_each(|(i, ((((x, y), z), xp), p))| {
                let v = if in_sv {
                    Vec3A::new(sv.x[i], sv.y[i], sv.z[i])
                } else {
                    vel[i]
                };
                *xp = *p;
                let q = *p + v * dt;
                (*x, *y, *z) = (q.x, q.y, q.z);
            });
    }

    /// Phase 6, double density relaxation: the boundary particles' pressures, then the
    /// relaxation sweep over the fluid.
    pub(super) fn relaxation(&mut self, dt: f32) {
        self.ws.sp.fill_from(&self.p.pos);
        self.relax_swept(dt, true);
    }

    /// [`Solver::relaxation`] on positions already in `sp`, left there unless `write_back`
    /// ([`Solver::velocities_and_collisions_from`] then reads them).
    fn relax_swept(&mut self, dt: f32, write_back: bool) {
        self.boundary_pressures();
        self.relax(dt);
        if write_back {
            self.ws.sp.write_to(&mut self.p.pos);
        }
        // Its densities and normals serve the next step's surface forces.
        self.tension.fresh = self.tension.on;
    }

    /// The step's verdict: non-finite values, escaped particles or an exploded density are
    /// errors naming the likely cause.
    pub(super) fn check_step(&self, dt: f64, bad: usize, escaped: usize) -> Result<(), SimError> {
        let total = self.p.pos.len();
        if bad > 0 {
            return Err(SimError::NonFinite {
                frame: self.frame + 1,
                time: self.time,
                count: bad,
                total,
                cause: self.cause(dt),
            });
        }
        if escaped > 0 {
            return Err(SimError::Escaped {
                frame: self.frame + 1,
                time: self.time,
                count: escaped,
                total,
                depth: ESCAPE_DEPTH_IN_H * self.h,
                cause: self.cause(dt),
            });
        }
        if self.use_relaxation {
            let stats = self.density_error();
            if stats.0 > DENSITY_ERROR_LIMIT {
                return Err(SimError::DensityExploded {
                    frame: self.frame + 1,
                    time: self.time,
                    error: stats.0 * 100.0,
                    limit: DENSITY_ERROR_LIMIT * 100.0,
                    count: stats.1,
                    total,
                    cause: self.cause(dt),
                });
            }
        }
        Ok(())
    }

    /// The surface forces' densities and normals when the last relaxation's are not at hand
    /// (`tension`: the first step, and after particles came or went). Reads `sp`.
    pub(super) fn surface_tension_prepare(&mut self) {
        let ctx = PrepareCtx {
            h2: self.h * self.h,
            inv_h: self.inv_h,
            grid: &self.ws.grid,
            nbr: &self.ws.nbr,
            fluid: &self.p.fluid,
            pos: self.ws.sp.ptr(),
            bgrid: &self.boundary.grid,
            bpos: self.boundary.soa_ptr(),
            plates: (!self.plates.is_empty()).then_some(&self.plates),
            near_plate: &self.ws.near_plate,
            wide: self.wide,
        };
        tension::prepare(&mut self.tension, &ctx);
    }

    /// Viscosity impulses (thesis eqs. 2.10–2.11), each pair once, Gauss–Seidel by colour class
    /// (Jacobi within a chunk of eight neighbours), with the surface forces' pair terms when
    /// on (`viscous` false: those alone). Reads and writes `sp`/`sv`.
    pub(super) fn viscosity(&mut self, dt: f32, viscous: bool) {
        let ctx = ViscosityCtx {
            h2: self.h * self.h,
            inv_h: self.inv_h,
            half_dt: 0.5 * dt,
            grid: &self.ws.grid,
            nbr: &self.ws.nbr,
            fluid: &self.p.fluid,
            fluids: &self.fluids,
            pos: self.ws.sp.ptr(),
            vel: self.ws.sv.ptr(),
            rev: self.steps % 2 == 1,
            wide: self.wide,
            uniform: self.fluids.iter().all(|f| {
                f.sigma == self.fluids[0].sigma
                    && f.beta == self.fluids[0].beta
                    && f.nu_rate == self.fluids[0].nu_rate
            }),
            symmetric: self.fluids.iter().any(|f| f.nu_rate > 0.0),
            tables: (self.fluids.len() <= 8).then(|| {
                let mut t = [[0f32; 8]; 3];
                for (k, f) in self.fluids.iter().enumerate() {
                    (t[0][k], t[1][k], t[2][k]) = (f.sigma, f.beta, f.nu_rate);
                }
                t
            }),
            mixed: (!self.pairs.is_trivial()).then_some(&self.ws.mixed[..]),
            plates: (!self.plates.is_empty()).then_some(&self.plates),
            near_plate: &self.ws.near_plate,
            tension: self.tension.on.then(|| TensionLanes {
                rho: &self.tension.rho,
                normal: self.tension.normal.ptr_const(),
                dt,
                pairs: &self.pairs,
                uniform: self.tension.uniform,
                viscous,
            }),
        };
        // SAFETY: the sweep gives each task two exclusive, disjoint 3×3×3 neighbourhoods;
        // positions are only read.
        Self::sweep_pairs(
            &self.ws.colours,
            &mut self.ws.pool,
            ctx.rev,
            |a, b, sa, sb| unsafe { ctx.cells(a, b, sa, sb) },
        );
    }

    /// Phase 5, springs: plasticity (Clavet Algorithm 4) then spring displacements
    /// (Algorithm 3).
    pub(super) fn springs_step(&mut self, dt: f32) {
        let h = self.h;
        let h2 = h * h;
        let n = self.p.pos.len();
        self.springs.ensure_particles(n);
        {
            let pos = &self.p.pos;
            let id = &self.p.id;
            let index_of = &self.p.index_of;
            let fluid = &self.p.fluid;
            let fluids = &self.fluids;
            let nbr = &self.ws.nbr;
            let slot_cell = &self.ws.slot_cell;
            let plates = &self.plates;
            self.springs
                .lists_mut()
                .par_iter_mut()
                .enumerate()
                .with_min_len(256)
                .for_each(|(owner, list)| {
                    let Some(&i) = index_of.get(owner) else {
                        return;
                    };
                    let i = i as usize;
                    let fi = &fluids[fluid[i] as usize];
                    if fi.spring_stiffness <= 0.0 && fi.plasticity <= 0.0 {
                        return;
                    }
                    let cell = slot_cell[i];
                    let pi = pos[i];
                    for r in nbr.get(cell).f {
                        for j in r[0] as usize..r[1] as usize {
                            let other = id[j];
                            if other <= owner as u32 {
                                continue;
                            }
                            let r2 = (pos[j] - pi).length_squared();
                            if r2 >= h2 || plates.hidden(pi, pos[j]) {
                                continue;
                            }
                            let rl = r2.sqrt();
                            let k = match list.binary_search_by_key(&other, |s| s.other) {
                                Ok(k) => k,
                                Err(k) => {
                                    list.insert(k, Spring { other, rest: h });
                                    k
                                }
                            };
                            let fj = &fluids[fluid[j] as usize];
                            let alpha = 0.5 * (fi.plasticity + fj.plasticity);
                            let gamma = 0.5 * (fi.yield_ratio + fj.yield_ratio);
                            list[k].rest = plastic_update(list[k].rest, rl, dt, alpha, gamma);
                        }
                    }
                });
        }
        self.springs.remove_longer_than(h);
        // Displacements: sequential in (owner id, partner id) order, applied in place.
        let dt2 = dt * dt;
        let inv_h = self.inv_h;
        for (owner, list) in self.springs.lists().iter().enumerate() {
            if list.is_empty() {
                continue;
            }
            let i = self.p.index_of[owner] as usize;
            let ki = self.fluids[self.p.fluid[i] as usize].spring_stiffness;
            for s in list {
                let Some(&j) = self.p.index_of.get(s.other as usize) else {
                    continue;
                };
                let j = j as usize;
                let kj = self.fluids[self.p.fluid[j] as usize].spring_stiffness;
                let d = self.p.pos[j] - self.p.pos[i];
                let rl = d.length();
                if rl <= 0.0 {
                    continue;
                }
                let k = 0.5 * (ki + kj);
                let dd = d * (dt2 * k * (1.0 - s.rest * inv_h) * (s.rest - rl) / rl * 0.5);
                self.p.pos[i] -= dd;
                self.p.pos[j] += dd;
            }
        }
    }

    /// Density and pressure of every boundary particle near fluid (static part + fluid part).
    pub(super) fn boundary_pressures(&mut self) {
        if self.boundary.len() == 0 {
            return;
        }
        let cells = self.boundary.grid.cells();
        let active = &mut self.boundary.active;
        active.gather(cells, &self.ws.nbr, &self.ws.grid, &mut self.ws.scratch_u32);
        let ctx = BoundaryCtx {
            h2: self.h * self.h,
            inv_h: self.inv_h,
            // Near density matters only for cohesive fluids (water's near pressure is 0).
            near: self.fluids.iter().any(|f| !f.clamp_pressure),
            bp: SharedMut(self.boundary.pressure.as_mut_ptr()),
            bpn: SharedMut(self.boundary.near_pressure.as_mut_ptr()),
            bm: SharedMut(self.boundary.mass.as_mut_ptr()),
            bd: &self.boundary,
            grid: &self.ws.grid,
            pos: self.ws.sp.ptr(),
            fluid: &self.p.fluid,
            fluids: &self.fluids,
            wide: self.wide,
            masses: !self.pairs.is_trivial(),
            mass: &self.ws.mass,
            plates: (!self.plates.is_empty()).then_some(&self.plates),
        };
        let active = &self.boundary.active;
        let (start, around) = (&active.fluid_start, &active.fluid);
        active
            .cells
            .par_iter()
            .enumerate()
            .with_min_len(16)
            // SAFETY: the active boundary cells are distinct; fluid positions are only
            // read in this phase.
            .for_each_init(Default::default, |bufs, (k, &bc)| unsafe {
                let cells = &around[start[k] as usize..start[k + 1] as usize];
                ctx.cell(bc, cells, bufs)
            });
        self.boundary.active.release();
    }

    /// Double density relaxation (Clavet Algorithm 2, thesis eqs. 2.5–2.9) with boundary
    /// particles, Gauss–Seidel by colour class, on `sp`.
    pub(super) fn relax(&mut self, dt: f32) {
        if self.tension.on {
            self.tension.set_step(dt);
            for a in [
                &mut self.tension.normal.x,
                &mut self.tension.normal.y,
                &mut self.tension.normal.z,
            ] {
                resize_tight(a, self.p.pos.len(), 0.0);
            }
        }
        let bd = &self.boundary;
        let ctx = RelaxCtx {
            h2: self.h * self.h,
            inv_h: self.inv_h,
            half: 0.5 * dt * dt,
            // Near density matters only for cohesive fluids (water's near pressure is 0).
            near: self.fluids.iter().any(|f| !f.clamp_pressure),
            grid: &self.ws.grid,
            nbr: &self.ws.nbr,
            fluid: &self.p.fluid,
            fluids: &self.fluids,
            bd,
            bpos: bd.soa_ptr(),
            b_p: &bd.pressure,
            b_pn: &bd.near_pressure,
            b_m: &bd.mass,
            pos: self.ws.sp.ptr(),
            rho_out: SharedMut(self.p.rho.as_mut_ptr()),
            rev: self.steps % 2 == 1,
            wide: self.wide,
            pairs: (!self.pairs.is_trivial()).then_some(&self.pairs),
            mixed: &self.ws.mixed,
            plates: (!self.plates.is_empty()).then_some(&self.plates),
            near_plate: &self.ws.near_plate,
            normal_out: self.tension.on.then(|| TensionRelax {
                normal: self.tension.normal.ptr(),
                scale: &self.tension.normal_scale,
                adhesion: &self.tension.adhesion_dt2,
            }),
        };
        // SAFETY: the sweep gives each task an exclusive 3×3×3 neighbourhood.
        Self::sweep(
            &self.ws.colours,
            &mut self.ws.pool,
            ctx.rev,
            |cell, sc| unsafe { ctx.cell(cell, sc) },
        );
    }

    /// Phase 7, velocity from the position change, v = (x − x_prev)/dt, then collisions with
    /// wet friction (one pass over the particles); returns the number of escaped particles.
    #[cfg(test)]
    pub(super) fn velocities_and_collisions(&mut self, dt: f32) -> usize {
        self.velocities_and_collisions_from(dt, false).0
    }

    /// [`Solver::velocities_and_collisions`], the positions taken from the relaxation's
    /// arrays when `from_sp` (the step without springs), else from the particles; with the
    /// count of escaped particles, that of particles whose position or velocity is no longer
    /// finite (counted in the same pass).
    fn velocities_and_collisions_from(&mut self, dt: f32, from_sp: bool) -> (usize, usize) {
        let inv_dt = 1.0 / dt;
        let sp = &self.ws.sp;
        let domain = self.domain;
        let wall_mu = self.wall_friction;
        let colliders = &self.colliders;
        let movers = &self.movers;
        let fluids = &self.fluids;
        let fluid = &self.p.fluid;
        let plates = &self.plates;
        let plate_colliders: Vec<&Collider> = colliders
            .iter()
            .filter(|c| matches!(c.shape, liquidsim_scene::Shape::Plate { .. }))
            .collect();
        let escape = ESCAPE_DEPTH_IN_H * self.h;
        let eps = 1e-3 * self.h;
        self.p
            .pos
            .par_iter_mut()
            .zip(self.p.vel.par_iter_mut())
            .zip(self.p.prev.par_iter())
            .enumerate()
            .with_min_len(2048)
            .map(|(i, ((x, v), xp))| {
                if from_sp {
                    *x = Vec3A::new(sp.x[i], sp.y[i], sp.z[i]);
                }
                *v = (*x - *xp) * inv_dt;
                let mu_f = fluids[fluid[i] as usize].friction;
                // A step through a thin plate ends on the face it started from.
                for (p, c) in plates.iter().zip(plate_colliders.iter()) {
                    if p.crossing(*xp, *x).is_some() {
                        let side = p.height(*xp).signum();
                        let n = p.normal() * side;
                        let depth = p.half_thickness - p.height(*x) * side;
                        crate::collide::contact(x, v, n, depth.max(0.0), mu_f * c.friction, dt);
                    }
                }
                for c in colliders {
                    let mu = mu_f * c.friction;
                    match c.moving {
                        None => collide_solid(x, v, c, mu, dt, eps),
                        Some((k, _)) => {
                            let wall = |w| movers.velocity(k, w);
                            collide_moving_solid(x, v, c, wall, mu, dt, eps);
                        }
                    }
                }
                let depth = collide_domain(x, v, &domain, mu_f * wall_mu, dt);
                (
                    (depth > escape) as usize,
                    (!x.is_finite() || !v.is_finite()) as usize,
                )
            })
            .reduce(|| (0, 0), |a, b| (a.0 + b.0, a.1 + b.1))
    }

    /// Mean compression and the count of particles compressed beyond the limit.
    pub(super) fn density_error(&self) -> (f64, usize) {
        let chunk = 8192;
        let parts: Vec<(f64, usize)> = self
            .p
            .rho
            .par_chunks(chunk)
            .enumerate()
            .map(|(c, r)| {
                let mut s = 0f64;
                let mut k = 0usize;
                for (o, &rho) in r.iter().enumerate() {
                    let fp = &self.fluids[self.p.fluid[c * chunk + o] as usize];
                    let e = ((rho / fp.rest_density) as f64 - 1.0).max(0.0);
                    s += e;
                    k += (e > DENSITY_ERROR_LIMIT) as usize;
                }
                (s, k)
            })
            .collect();
        let (s, k) = parts
            .into_iter()
            .fold((0.0, 0), |(a, b), (c, d)| (a + c, b + d));
        (s / self.p.rho.len().max(1) as f64, k)
    }
}
