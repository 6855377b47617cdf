//! The caustic radiance estimate at a diffuse point (Jensen 2001, eq. 7.6 with a disc
//! kernel): E(x) ≈ Σ Φ_p / (π r²) over the photons within r of x on a surface facing the same
//! way (normals within 60°, so a corner does not leak light round it); the tracer multiplies E
//! by the Lambert BRDF ρ/π. The photons of the 27 cells around x are summed in map order.

use glam::Vec3;

use super::map::{CausticMap, bucket, cell};

impl CausticMap {
    /// Caustic irradiance (W/m² per channel) at `p` on a surface of unit normal `n`.
    #[inline]
    pub fn irradiance(&self, p: Vec3, n: Vec3) -> Vec3 {
        if p.cmplt(self.lo).any() || p.cmpgt(self.hi).any() {
            return Vec3::ZERO;
        }
        self.irradiance_near(p, n)
    }

    #[inline(never)]
    fn irradiance_near(&self, p: Vec3, n: Vec3) -> Vec3 {
        let r2 = self.radius * self.radius;
        let c = cell(p, self.inv_cell);
        let mut sum = Vec3::ZERO;
        // Two cells can share a bucket: each bucket is summed once.
        let mut seen = [usize::MAX; 27];
        let mut k = 0;
        for dz in -1..=1 {
            for dy in -1..=1 {
                for dx in -1..=1 {
                    let b = bucket([c[0] + dx, c[1] + dy, c[2] + dz], self.mask);
                    if seen[..k].contains(&b) {
                        continue;
                    }
                    seen[k] = b;
                    k += 1;
                    let (s, e) = (self.starts[b] as usize, self.starts[b + 1] as usize);
                    for ph in &self.photons[s..e] {
                        if (ph.position - p).length_squared() <= r2 && ph.normal.dot(n) > 0.5 {
                            sum += ph.power;
                        }
                    }
                }
            }
        }
        sum * (1.0 / (std::f32::consts::PI * r2))
    }
}

#[cfg(test)]
mod tests {
    use super::super::map::Photon;
    use super::*;

    #[test]
    fn a_uniform_photon_field_gives_its_irradiance() {
        // 1 W spread over a 1 m square in 200 × 200 photons: E = 1 W/m² inside.
        let n = 200;
        let mut ph = Vec::new();
        for j in 0..n {
            for i in 0..n {
                let p = Vec3::new(
                    (i as f32 + 0.5) / n as f32,
                    0.0,
                    (j as f32 + 0.5) / n as f32,
                );
                ph.push(Photon::new(p, Vec3::Y, Vec3::splat(1.0 / (n * n) as f32)));
            }
        }
        let map = CausticMap::from_photons(ph, 0.05, (n * n) as u32);
        let e = map.irradiance(Vec3::new(0.5, 0.0, 0.5), Vec3::Y);
        assert!((e.x - 1.0).abs() < 0.02, "{e}");
        // The wrong side, and far away: nothing.
        assert_eq!(
            map.irradiance(Vec3::new(0.5, 0.0, 0.5), -Vec3::Y),
            Vec3::ZERO
        );
        assert_eq!(
            map.irradiance(Vec3::new(3.0, 0.0, 0.5), Vec3::Y),
            Vec3::ZERO
        );
        assert!((map.total_power().x - 1.0).abs() < 1e-4);
    }
}
