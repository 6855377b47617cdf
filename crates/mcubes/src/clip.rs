//! Clipping against solids and the domain walls (thesis §4.2.1, "problém hranic"; Lorensen & Cline
//! §5.2): mirrored ghost particles keep the field full next to a wall, and the wall's signed distance
//! closes the surface flush on it.
//!
//! A moving solid arrives here already at its pose at the frame's time
//! (`liquidsim_scene::motion::shapes_at`), so the surface is clipped where the solver and the
//! renderer put the wall.
//!
//! Written up in `docs/surface.md` §5.

use glam::{DMat3, DVec3, Vec3};
use liquidsim_scene::{Aabb, Shape};

/// The mirror `x ↦ L x + t` (world coordinates) that made a ghost from its particle.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Mirror {
    /// The reflection L.
    pub l: DMat3,
    /// The translation t.
    pub t: DVec3,
}

/// The solids and the walled domain the surface is clipped against.
#[derive(Debug, Clone, Default)]
pub(crate) struct Clip {
    solids: Vec<Shape>,
    domain: Option<Aabb>,
}

impl Clip {
    /// Clipping by these solids and, when valid, the inside of this domain box.
    pub fn new(solids: &[Shape], domain: Option<Aabb>) -> Self {
        Clip {
            solids: solids.to_vec(),
            domain: domain.filter(|d| d.is_valid()),
        }
    }

    /// Whether anything clips.
    pub fn is_active(&self) -> bool {
        !self.solids.is_empty() || self.domain.is_some()
    }

    /// Signed distance to the nearest wall, positive in the free space (`INFINITY` without walls).
    pub fn distance(&self, p: Vec3) -> f32 {
        let mut d = self.domain.map_or(f32::INFINITY, |b| -b.signed_distance(p));
        for s in &self.solids {
            d = d.min(s.signed_distance(p));
        }
        d
    }

    /// The walls that can come closer than `radius` to a ball of that radius around `centre`:
    /// every other wall is at least `radius − reach` away from each point of the ball.
    pub fn near(&self, centre: Vec3, reach: f32) -> Clip {
        Clip {
            solids: self
                .solids
                .iter()
                .filter(|s| s.signed_distance(centre) < reach)
                .cloned()
                .collect(),
            domain: self.domain.filter(|b| -b.signed_distance(centre) < reach),
        }
    }

    /// Appends to `out` the mirror images of a particle at `p` in every wall closer than `radius`:
    /// across each solid, and across every combination of near domain walls (so box corners fill).
    pub fn ghosts(&self, p: Vec3, radius: f32, out: &mut Vec<(Vec3, Mirror)>) {
        if let Some(b) = self.domain
            && b.contains(p)
        {
            let mut options: [[Option<f32>; 3]; 3] = [[None; 3]; 3];
            for axis in 0..3 {
                let x = p[axis];
                options[axis][0] = Some(x);
                if x - b.min[axis] < radius {
                    options[axis][1] = Some(2.0 * b.min[axis] - x);
                }
                if b.max[axis] - x < radius {
                    options[axis][2] = Some(2.0 * b.max[axis] - x);
                }
            }
            for (ix, ox) in options[0].iter().enumerate() {
                for (iy, oy) in options[1].iter().enumerate() {
                    for (iz, oz) in options[2].iter().enumerate() {
                        let (Some(ox), Some(oy), Some(oz)) = (ox, oy, oz) else {
                            continue;
                        };
                        let q = Vec3::new(*ox, *oy, *oz);
                        if q != p {
                            // Option 0 keeps the axis, 1 and 2 reflect it in the min or max wall.
                            let flip = |i: usize, a: usize| match i {
                                0 => (1.0, 0.0),
                                1 => (-1.0, 2.0 * b.min[a] as f64),
                                _ => (-1.0, 2.0 * b.max[a] as f64),
                            };
                            let (fx, fy, fz) = (flip(ix, 0), flip(iy, 1), flip(iz, 2));
                            let l = DMat3::from_diagonal(DVec3::new(fx.0, fy.0, fz.0));
                            let t = DVec3::new(fx.1, fy.1, fz.1);
                            out.push((q, Mirror { l, t }));
                        }
                    }
                }
            }
        }
        for s in &self.solids {
            let d = s.signed_distance(p);
            if d >= 0.0 && d < radius {
                let n = s.normal(p, 1e-4 * radius);
                let q = p - 2.0 * d * n;
                // A thin plate may not hold the mirror image: then there is no wall to fill.
                if n != Vec3::ZERO && s.signed_distance(q) < 0.0 {
                    // The reflection in the tangent plane through the closest point p − d n.
                    let nd = n.as_dvec3();
                    let foot = p.as_dvec3() - d as f64 * nd;
                    let l =
                        DMat3::IDENTITY - 2.0 * DMat3::from_cols(nd * nd.x, nd * nd.y, nd * nd.z);
                    out.push((
                        q,
                        Mirror {
                            l,
                            t: 2.0 * foot.dot(nd) * nd,
                        },
                    ));
                }
            }
        }
    }
}
