//! Particle generators and mesh checks shared by the integration tests.
#![allow(dead_code)]

use std::collections::HashMap;
use std::path::PathBuf;

use glam::Vec3;
use liquidsim_scene::rng::Rng;
use liquidsim_scene::{Aabb, Medium, Mesh, ParticleFrame};

/// Particles of one fluid on a lattice of spacing `s` (cell centres), kept where `keep` says,
/// each moved by up to `jitter · s` per axis.
pub fn lattice(
    min: Vec3,
    counts: [usize; 3],
    s: f32,
    jitter: f32,
    seed: u64,
    keep: impl Fn(Vec3) -> bool,
) -> Vec<Vec3> {
    let mut rng = Rng::new(seed);
    let mut out = Vec::new();
    for z in 0..counts[2] {
        for y in 0..counts[1] {
            for x in 0..counts[0] {
                let c = min + (Vec3::new(x as f32, y as f32, z as f32) + 0.5) * s;
                if keep(c) {
                    let j = Vec3::new(
                        rng.range_f32(-jitter, jitter),
                        rng.range_f32(-jitter, jitter),
                        rng.range_f32(-jitter, jitter),
                    );
                    out.push(c + j * s);
                }
            }
        }
    }
    out
}

/// A jittered sphere of particles of radius `radius` (metres) and spacing `s`.
pub fn sphere(radius: f32, s: f32, seed: u64) -> Vec<Vec3> {
    let n = (2.0 * radius / s).ceil() as usize + 2;
    let min = Vec3::splat(-(n as f32) * 0.5 * s);
    lattice(min, [n; 3], s, 0.1, seed, |c| c.length() < radius)
}

/// A frame of one fluid.
pub fn frame(positions: Vec<Vec3>) -> ParticleFrame {
    let n = positions.len();
    ParticleFrame {
        frame: 0,
        time: 0.0,
        velocities: vec![Vec3::ZERO; n],
        fluid_ids: vec![0; n],
        positions,
    }
}

/// The triangles whose region (back or front) is `medium`, oriented out of it.
pub fn region(mesh: &Mesh, medium: Medium) -> Vec<[u32; 3]> {
    mesh.triangles
        .iter()
        .zip(&mesh.sides)
        .filter_map(|(t, s)| {
            if s.back == medium {
                Some(*t)
            } else if s.front == medium {
                Some([t[0], t[2], t[1]])
            } else {
                None
            }
        })
        .collect()
}

/// Problems that keep `triangles` from being a closed, oriented 2-manifold: every undirected edge
/// must be used by exactly two triangles, once in each direction.
pub fn manifold_problems(triangles: &[[u32; 3]]) -> Vec<String> {
    let mut edges: HashMap<(u32, u32), (u32, u32)> = HashMap::new();
    let mut problems = Vec::new();
    for t in triangles {
        if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
            problems.push(format!("degenerate triangle {t:?}"));
        }
        for i in 0..3 {
            let (a, b) = (t[i], t[(i + 1) % 3]);
            let e = edges.entry((a.min(b), a.max(b))).or_default();
            if a < b {
                e.0 += 1;
            } else {
                e.1 += 1;
            }
        }
    }
    for (e, (f, b)) in edges {
        if f != 1 || b != 1 {
            problems.push(format!("edge {e:?} used {f}+{b} times"));
        }
    }
    problems.sort();
    problems.truncate(20);
    problems
}

/// Number of connected components (by shared vertices) of a triangle set.
pub fn components(triangles: &[[u32; 3]], vertex_count: usize) -> usize {
    piece_sizes(triangles, vertex_count).len()
}

/// The sizes (triangles) of the connected components (by shared vertices) of a triangle set, in
/// increasing order.
pub fn piece_sizes(triangles: &[[u32; 3]], vertex_count: usize) -> Vec<usize> {
    let mut parent: Vec<u32> = (0..vertex_count as u32).collect();
    fn find(p: &mut [u32], mut x: u32) -> u32 {
        while p[x as usize] != x {
            p[x as usize] = p[p[x as usize] as usize];
            x = p[x as usize];
        }
        x
    }
    for t in triangles {
        let a = find(&mut parent, t[0]);
        for &v in &t[1..] {
            let b = find(&mut parent, v);
            parent[b as usize] = a;
        }
    }
    let mut sizes: HashMap<u32, usize> = HashMap::new();
    for t in triangles {
        *sizes.entry(find(&mut parent, t[0])).or_default() += 1;
    }
    let mut sizes: Vec<usize> = sizes.into_values().collect();
    sizes.sort_unstable();
    sizes
}

/// Signed volume of a triangle set (positive when closed and oriented outward).
pub fn volume(mesh: &Mesh, triangles: &[[u32; 3]]) -> f64 {
    triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| mesh.positions[i as usize].as_dvec3());
            a.dot(b.cross(c)) / 6.0
        })
        .sum()
}

/// Number of triangles with (numerically) zero area.
pub fn zero_area(mesh: &Mesh) -> usize {
    mesh.triangles
        .iter()
        .filter(|t| {
            let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
            (b - a).cross(c - a).length_squared() == 0.0
        })
        .count()
}

/// Area-weighted RMS angle (degrees) between the vertical and the faces `keep` selects (by
/// centroid and unnormalised normal), and their area.
pub fn rms_tilt(mesh: &Mesh, keep: impl Fn(Vec3, Vec3) -> bool) -> (f64, f64) {
    let (mut area, mut sum) = (0.0f64, 0.0f64);
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
        let n = (b - a).cross(c - a);
        let da = 0.5 * n.length() as f64;
        if da == 0.0 || !keep((a + b + c) / 3.0, n) {
            continue;
        }
        let theta = ((n.y.abs() / n.length()).min(1.0) as f64)
            .acos()
            .to_degrees();
        area += da;
        sum += da * theta * theta;
    }
    ((sum / area).sqrt(), area)
}

/// A pool of 6 000 particles (spacing 1 cm) that our solver settled for 4 s in a closed
/// 30 × 20 cm tank, 10 cm deep (`tests/data/settled_pool.toml`; max speed 5 cm/s left).
pub fn pool() -> (ParticleFrame, Aabb) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/data/settled_pool.lsf");
    let frame = liquidsim_scene::io::read_particles(&path).unwrap();
    (frame, Aabb::new(Vec3::ZERO, Vec3::new(0.3, 0.2, 0.2)))
}

/// The pool's free surface: upward faces above half the depth, except those clipped on the side
/// walls (centroid within a cell of a wall).
pub fn pool_tilt(mesh: &Mesh, domain: Aabb) -> (f64, f64) {
    rms_tilt(mesh, |c, n| {
        let off_walls = [0, 2]
            .iter()
            .all(|&a| c[a] - domain.min[a] > 0.005 && domain.max[a] - c[a] > 0.005);
        n.y > 0.0 && c.y > 0.05 && off_walls
    })
}
