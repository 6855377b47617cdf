//! Solids on scripted paths (`motion` keyframes or a `spin`; `liquidsim_scene::motion`) in the
//! solver (`docs/solver.md` §16). A solid's pose is a pure function of the time, so the solver
//! keeps no state for it: each step places the moving solids at the step's end time — their
//! boundary particles re-posed from their rest positions, carrying the solid's velocity, and
//! their colliders at that pose — and a checkpoint's time is all a resumed run needs.
//!
//! Moving plates and half-spaces are refused ([`problems`]): a thin plate's one-sided
//! neighbour rules and a half-space's lining are built for a fixed place.

use glam::Vec3;
use liquidsim_scene::{Scene, Shape, Solid};

use crate::boundary::{Boundary, box_corner};
use crate::collide::Collider;
use crate::emit::Problem;

/// The scene's solids that move, and the time they were last placed at.
#[derive(Debug, Default, Clone)]
pub(crate) struct Movers {
    /// Every solid of the scene (empty when none moves).
    solids: Vec<Solid>,
    /// Indices in `solids` of those with a motion.
    moving: Vec<u32>,
    /// The time of the last [`Movers::place`], seconds.
    at: f64,
}

/// The moving solids the solver cannot simulate, each naming its key.
pub fn problems(scene: &Scene) -> Vec<Problem> {
    let mut out = Vec::new();
    for (i, s) in scene.solids.iter().enumerate() {
        if !s.has_motion() {
            continue;
        }
        let kind = match s.shape {
            Shape::Plate { .. } => "plate",
            Shape::HalfSpace { .. } => "half_space",
            _ => continue,
        };
        let key = if s.spin.is_some() { "spin" } else { "motion" };
        out.push(Problem {
            key: format!("solids[{i}].{key}"),
            message: format!(
                "a moving {kind} is not simulated (thin plates and half-spaces stay where the \
                 scene puts them): use a box, sphere, capsule or mesh, or remove the motion"
            ),
        });
    }
    out
}

impl Movers {
    /// The moving solids of `scene`.
    pub fn new(scene: &Scene) -> Movers {
        let moving: Vec<u32> = (0..scene.solids.len() as u32)
            .filter(|&i| scene.solids[i as usize].has_motion())
            .collect();
        Movers {
            solids: if moving.is_empty() {
                Vec::new()
            } else {
                scene.solids.clone()
            },
            moving,
            at: 0.0,
        }
    }

    /// Whether no solid moves.
    pub fn is_empty(&self) -> bool {
        self.moving.is_empty()
    }

    /// Per solid of `scene`, whether it moves.
    pub fn flags(scene: &Scene) -> Vec<bool> {
        scene.solids.iter().map(Solid::has_motion).collect()
    }

    /// Places the moving solids at time `t`: their boundary particles (then sorted into the
    /// boundary grid of cell edge 1/`inv_h`) and their colliders.
    pub fn place(
        &mut self,
        t: f64,
        boundary: &mut Boundary,
        colliders: &mut [Collider],
        inv_h: f32,
    ) {
        self.at = t;
        for &i in &self.moving {
            let solid = &self.solids[i as usize];
            let pose = solid.pose_at(t);
            if let Some(c) = colliders.get_mut(i as usize) {
                c.moving = Some((i, pose));
            }
            if boundary.moves() {
                boundary.pose_solid(i, &pose, |x| solid.velocity_at(x, t));
            }
        }
        boundary.sort(inv_h);
    }

    /// The velocity in m/s of solid `solid`'s point at `world` at the time last placed at.
    pub fn velocity(&self, solid: u32, world: Vec3) -> Vec3 {
        self.solids
            .get(solid as usize)
            .map_or(Vec3::ZERO, |s| s.velocity_at(world, self.at))
    }

    /// The largest speed in m/s of any point of a moving solid at time `t0` or `t1`. The
    /// velocity of a rigid motion is affine in the point, so over a solid it is largest at a
    /// corner of the solid's rest bounding box (moved by the pose).
    pub fn wall_speed(&self, t0: f64, t1: f64) -> f64 {
        let mut fastest = 0f32;
        for &i in &self.moving {
            let solid = &self.solids[i as usize];
            let Some(b) = solid.shape.bounds() else {
                continue;
            };
            for t in [t0, t1] {
                let pose = solid.pose_at(t);
                for c in 0..8 {
                    let v = solid.velocity_at(pose.apply(box_corner(&b, c)), t);
                    fastest = fastest.max(v.length());
                }
            }
        }
        fastest as f64
    }
}
