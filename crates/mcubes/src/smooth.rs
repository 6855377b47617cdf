//! Post-processing of extracted meshes: Taubin's λ|μ smoothing (Taubin 1995, "A signal processing
//! approach to fair surface design"), which removes the staircase of the grid without the shrinkage
//! of plain Laplacian smoothing, and area-weighted vertex normals.

use glam::Vec3;
use liquidsim_scene::Mesh;
use rayon::prelude::*;

/// Taubin's shrink step.
const LAMBDA: f32 = 0.5;
/// Taubin's inflate step (pass band k = 1/λ + 1/μ ≈ 0.11).
const MU: f32 = -0.53;

/// Vertex neighbours as compressed rows: `adj[start[v]..start[v + 1]]`, sorted, unique.
fn adjacency(mesh: &Mesh) -> (Vec<u32>, Vec<u32>) {
    let mut pairs: Vec<(u32, u32)> = mesh
        .triangles
        .par_iter()
        .flat_map_iter(|t| {
            [
                (t[0], t[1]),
                (t[1], t[0]),
                (t[1], t[2]),
                (t[2], t[1]),
                (t[2], t[0]),
                (t[0], t[2]),
            ]
        })
        .collect();
    pairs.par_sort_unstable();
    pairs.dedup();
    let n = mesh.positions.len();
    let mut start = vec![0u32; n + 1];
    for &(a, _) in &pairs {
        start[a as usize + 1] += 1;
    }
    for i in 0..n {
        start[i + 1] += start[i];
    }
    let adj = pairs.into_iter().map(|(_, b)| b).collect();
    (start, adj)
}

/// Smooths vertex positions by `iterations` λ|μ pairs; `pinned` vertices (on walls) stay put.
pub(crate) fn taubin(mesh: &mut Mesh, pinned: &[bool], iterations: u32) {
    let (start, adj) = adjacency(mesh);
    let mut next = mesh.positions.clone();
    for _ in 0..iterations {
        for factor in [LAMBDA, MU] {
            let cur = &mesh.positions;
            next.par_iter_mut().enumerate().for_each(|(v, out)| {
                let (a, b) = (start[v] as usize, start[v + 1] as usize);
                if pinned.get(v).copied().unwrap_or(false) || a == b {
                    *out = cur[v];
                    return;
                }
                let mut sum = Vec3::ZERO;
                for &u in &adj[a..b] {
                    sum += cur[u as usize];
                }
                let mean = sum / (b - a) as f32;
                *out = cur[v] + factor * (mean - cur[v]);
            });
            std::mem::swap(&mut mesh.positions, &mut next);
        }
    }
}

/// Replaces the vertex normals by area-weighted face normals (each face's normal points to its
/// front).
pub(crate) fn face_normals(mesh: &mut Mesh) {
    let mut acc = vec![Vec3::ZERO; mesh.positions.len()];
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
        let n = (b - a).cross(c - a);
        for &i in t {
            acc[i as usize] += n;
        }
    }
    mesh.normals = acc.into_iter().map(|n| n.normalize_or_zero()).collect();
}
