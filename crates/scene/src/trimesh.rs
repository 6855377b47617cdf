//! Closed triangle meshes as solids: the geometry queries every stage shares (closest point,
//! signed distance, inside test), so the solver, the mesher's clipping and the renderer agree
//! about where a mesh solid's surface is.
//!
//! A [`TriMesh`] is a welded triangle soup that has passed three checks: it is closed (every edge
//! shared by exactly two triangles), consistently wound (the two triangles of an edge run along it
//! in opposite directions) and not degenerate (no triangle of zero area, a positive volume).
//! Faces wound inwards throughout are turned round, so the normals always point out.
//!
//! Queries descend a bounding volume hierarchy (median splits along the longest axis, leaves of
//! up to [`LEAF_SIZE`] triangles), nearer child first, pruned by the best distance so far. The sign of
//! the distance comes from the angle-weighted pseudo-normal of the nearest feature (face, edge or
//! vertex; Bærentzen & Aanæs 2005): exact for a closed, consistently wound mesh, with no ray casts.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use glam::{Mat3, Vec3};

use crate::io::{self, IoError};
use crate::shape::Aabb;

/// Most triangles in a leaf of the hierarchy.
pub const LEAF_SIZE: usize = 4;

/// Why a triangle mesh cannot be a solid.
#[derive(Debug, thiserror::Error)]
pub enum TriMeshError {
    /// The file could not be read.
    #[error(transparent)]
    Io(#[from] IoError),
    /// The file holds no triangle.
    #[error("{}: the file holds no triangles", path.display())]
    NoTriangles {
        /// The mesh file.
        path: PathBuf,
    },
    /// Some edges are not shared by exactly two triangles.
    #[error(
        "{}: the mesh is not closed: {open_edges} of its {edges} edges are not shared by exactly \
         two triangles (e.g. the edge between vertices {} and {} belongs to {faces} triangle(s)); \
         a solid needs a closed surface",
        path.display(), example[0], example[1]
    )]
    Open {
        /// The mesh file.
        path: PathBuf,
        /// Edges not shared by exactly two triangles.
        open_edges: usize,
        /// Distinct edges.
        edges: usize,
        /// One such edge (welded vertex indices).
        example: [u32; 2],
        /// Triangles sharing it.
        faces: u32,
    },
    /// Two triangles run along a shared edge in the same direction.
    #[error(
        "{}: inconsistent winding: {count} edges are run along in the same direction by both of \
         their triangles (e.g. triangle {triangle}); every triangle must be wound the same way \
         round the solid",
        path.display()
    )]
    Winding {
        /// The mesh file.
        path: PathBuf,
        /// Edges wound the same way by both triangles.
        count: usize,
        /// One triangle at such an edge (index after welding).
        triangle: usize,
    },
    /// A triangle has (next to) no area.
    #[error(
        "{}: degenerate: {count} triangles have zero area (e.g. triangle {triangle}, area \
         {area:e} m²)",
        path.display()
    )]
    Degenerate {
        /// The mesh file.
        path: PathBuf,
        /// Zero-area triangles.
        count: usize,
        /// One of them (index in the file, after splitting polygons).
        triangle: usize,
        /// Its area.
        area: f32,
    },
    /// The surface encloses no volume.
    #[error("{}: degenerate: the surface encloses no volume ({volume:e} m³)", path.display())]
    NoVolume {
        /// The mesh file.
        path: PathBuf,
        /// The enclosed volume.
        volume: f64,
    },
}

/// Where on a triangle the nearest point lies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Feature {
    Face,
    /// Edge `i` runs from corner `i` to corner `(i + 1) % 3`.
    Edge(u8),
    Vertex(u8),
}

/// The nearest surface point of a query.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Closest {
    /// The point on the surface (metres).
    pub point: Vec3,
    /// Squared distance to it (m²).
    pub distance2: f32,
    /// Triangle it lies on.
    pub triangle: u32,
    /// Whether the query point lies outside the solid.
    pub outside: bool,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Node {
    bounds: Aabb,
    /// Leaf: first triangle; inner node: index of the second child (the first follows it).
    start: u32,
    /// Leaf: number of triangles; inner node: 0.
    count: u32,
}

/// A closed, consistently wound triangle mesh with its hierarchy and pseudo-normals.
#[derive(Debug, Clone, PartialEq)]
pub struct TriMesh {
    positions: Vec<Vec3>,
    /// Triangles in hierarchy order, wound counter-clockwise seen from outside.
    triangles: Vec<[u32; 3]>,
    face_normals: Vec<Vec3>,
    /// Per triangle and edge: the sum of the two unit normals of the edge's triangles.
    edge_normals: Vec<[Vec3; 3]>,
    /// Angle-weighted unit vertex normals.
    vertex_normals: Vec<Vec3>,
    nodes: Vec<Node>,
    volume: f64,
    area: f64,
}

/// A rotation from angles about x, then y, then z, in degrees.
pub fn rotation(degrees: Vec3) -> Mat3 {
    let r = degrees * (std::f32::consts::PI / 180.0);
    Mat3::from_rotation_z(r.z) * Mat3::from_rotation_y(r.y) * Mat3::from_rotation_x(r.x)
}

impl TriMesh {
    /// Reads a mesh file (OBJ or PLY), scales it about the origin, rotates it (degrees about x,
    /// then y, then z) and translates it, then checks it (see [`TriMesh::new`]).
    pub fn read(
        path: &Path,
        scale: f32,
        rotate: Vec3,
        translate: Vec3,
    ) -> Result<Self, TriMeshError> {
        let (positions, triangles) = io::read_triangles(path)?;
        let m = rotation(rotate);
        let positions = positions
            .iter()
            .map(|&p| m * (p * scale) + translate)
            .collect();
        Self::new(path, positions, triangles)
    }

    /// Welds bit-identical vertices and checks that the triangles bound a solid; `path` names the
    /// mesh in errors. Indices must be below `positions.len()`.
    pub fn new(
        path: &Path,
        positions: Vec<Vec3>,
        triangles: Vec<[u32; 3]>,
    ) -> Result<Self, TriMeshError> {
        let (positions, mut triangles) = weld(positions, &triangles);
        if triangles.is_empty() {
            return Err(TriMeshError::NoTriangles {
                path: path.to_path_buf(),
            });
        }
        check_areas(path, &positions, &triangles)?;
        check_topology(path, &triangles)?;
        let volume: f64 = triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| positions[i as usize].as_dvec3());
                a.dot(b.cross(c)) / 6.0
            })
            .sum();
        let diag = bounds_of(&positions).size().length() as f64;
        if volume.abs() <= 1e-9 * diag * diag * diag || volume.is_nan() {
            return Err(TriMeshError::NoVolume {
                path: path.to_path_buf(),
                volume,
            });
        }
        if volume < 0.0 {
            for t in &mut triangles {
                t.swap(1, 2);
            }
        }
        let nodes = build_hierarchy(&positions, &mut triangles);
        let mut mesh = TriMesh {
            positions,
            triangles,
            face_normals: Vec::new(),
            edge_normals: Vec::new(),
            vertex_normals: Vec::new(),
            nodes,
            volume: volume.abs(),
            area: 0.0,
        };
        mesh.pseudo_normals();
        Ok(mesh)
    }

    /// Face, edge and vertex pseudo-normals (the triangles are in their final order).
    fn pseudo_normals(&mut self) {
        let p = &self.positions;
        let mut area = 0f64;
        self.face_normals = self
            .triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| p[i as usize]);
                let n = (b - a).cross(c - a);
                area += 0.5 * n.length() as f64;
                n.normalize_or_zero()
            })
            .collect();
        self.area = area;
        let mut by_edge: HashMap<(u32, u32), u32> =
            HashMap::with_capacity(self.triangles.len() * 3);
        for (ti, t) in self.triangles.iter().enumerate() {
            for e in 0..3 {
                by_edge.insert((t[e], t[(e + 1) % 3]), ti as u32);
            }
        }
        let mut vn = vec![Vec3::ZERO; p.len()];
        self.edge_normals = Vec::with_capacity(self.triangles.len());
        for (ti, t) in self.triangles.iter().enumerate() {
            let n = self.face_normals[ti];
            let mut edges = [Vec3::ZERO; 3];
            for e in 0..3 {
                let (a, b) = (t[e], t[(e + 1) % 3]);
                let other = by_edge
                    .get(&(b, a))
                    .map_or(n, |&o| self.face_normals[o as usize]);
                edges[e] = n + other;
                // Angle at corner e.
                let c = t[(e + 2) % 3];
                let (u, w) = (p[b as usize] - p[a as usize], p[c as usize] - p[a as usize]);
                let angle = u
                    .normalize_or_zero()
                    .dot(w.normalize_or_zero())
                    .clamp(-1.0, 1.0);
                vn[a as usize] += n * angle.acos();
            }
            self.edge_normals.push(edges);
        }
        self.vertex_normals = vn.into_iter().map(Vec3::normalize_or_zero).collect();
    }

    /// Vertex positions in metres (welded).
    pub fn positions(&self) -> &[Vec3] {
        &self.positions
    }

    /// Triangles as vertex indices, counter-clockwise seen from outside.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// Angle-weighted unit vertex normals (for smooth shading).
    pub fn vertex_normals(&self) -> &[Vec3] {
        &self.vertex_normals
    }

    /// Unit normal of triangle `t`.
    pub fn face_normal(&self, t: u32) -> Vec3 {
        self.face_normals[t as usize]
    }

    /// Bounding box.
    pub fn bounds(&self) -> Aabb {
        self.nodes[0].bounds
    }

    /// Enclosed volume in m³.
    pub fn volume(&self) -> f64 {
        self.volume
    }

    /// Surface area in m².
    pub fn area(&self) -> f64 {
        self.area
    }

    /// The nearest surface point to `p`, if one lies within `radius` metres (`f32::INFINITY`
    /// searches everywhere).
    pub fn closest_within(&self, p: Vec3, radius: f32) -> Option<Closest> {
        let mut best2 = radius * radius;
        let mut best: Option<(Vec3, u32, Feature)> = None;
        let mut stack = [0u32; 64];
        let mut top = 1usize;
        while top > 0 {
            top -= 1;
            let node = &self.nodes[stack[top] as usize];
            if box_distance2(&node.bounds, p) > best2 {
                continue;
            }
            if node.count > 0 {
                let first = node.start as usize;
                for ti in first..first + node.count as usize {
                    let [a, b, c] = self.triangles[ti].map(|i| self.positions[i as usize]);
                    let (q, f) = closest_on_triangle(p, a, b, c);
                    let d2 = (p - q).length_squared();
                    if d2 <= best2 {
                        best2 = d2;
                        best = Some((q, ti as u32, f));
                    }
                }
                continue;
            }
            let first = stack[top] + 1;
            let second = node.start;
            let d1 = box_distance2(&self.nodes[first as usize].bounds, p);
            let d2 = box_distance2(&self.nodes[second as usize].bounds, p);
            // Push the farther child first so the nearer one is searched first.
            let (near, far) = if d1 <= d2 {
                (first, second)
            } else {
                (second, first)
            };
            if top + 2 <= stack.len() {
                stack[top] = far;
                stack[top + 1] = near;
                top += 2;
            }
        }
        let (point, triangle, feature) = best?;
        let normal = self.pseudo_normal(triangle, feature);
        Some(Closest {
            point,
            distance2: best2,
            triangle,
            outside: (p - point).dot(normal) >= 0.0,
        })
    }

    fn pseudo_normal(&self, t: u32, f: Feature) -> Vec3 {
        match f {
            Feature::Face => self.face_normals[t as usize],
            Feature::Edge(e) => self.edge_normals[t as usize][e as usize],
            Feature::Vertex(v) => {
                self.vertex_normals[self.triangles[t as usize][v as usize] as usize]
            }
        }
    }

    /// The nearest surface point to `p`.
    pub fn closest(&self, p: Vec3) -> Closest {
        self.closest_within(p, f32::INFINITY).unwrap_or(Closest {
            point: p,
            distance2: f32::INFINITY,
            triangle: 0,
            outside: true,
        })
    }

    /// Signed distance in metres, negative inside.
    pub fn signed_distance(&self, p: Vec3) -> f32 {
        let c = self.closest(p);
        let d = c.distance2.sqrt();
        if c.outside { d } else { -d }
    }

    /// Signed distance and the outward unit normal of the nearest surface point (the direction
    /// that moves `p` out of the solid fastest), if the surface lies within `radius` metres.
    pub fn distance_and_normal(&self, p: Vec3, radius: f32) -> Option<(f32, Vec3)> {
        let c = self.closest_within(p, radius)?;
        let d = c.distance2.sqrt();
        let away = p - c.point;
        let n = if d > 1e-7 * (1.0 + p.abs().max_element()) {
            if c.outside { away / d } else { -away / d }
        } else {
            self.face_normals[c.triangle as usize]
        };
        Some((if c.outside { d } else { -d }, n))
    }

    /// The unit normal of the triangle nearest to `p` and the angle-weighted vertex normals
    /// interpolated there (barycentric weights of the nearest point): a renderer's flat and
    /// smooth normals at a surface point.
    pub fn normals_at(&self, p: Vec3) -> (Vec3, Vec3) {
        let c = self.closest(p);
        let t = c.triangle as usize;
        let ng = self.face_normals.get(t).copied().unwrap_or(Vec3::Y);
        let Some(tri) = self.triangles.get(t) else {
            return (ng, ng);
        };
        let [a, b, cc] = tri.map(|i| self.positions[i as usize]);
        let n = (b - a).cross(cc - a);
        let n2 = n.length_squared();
        if n2 <= 0.0 {
            return (ng, ng);
        }
        let wa = (b - c.point).cross(cc - c.point).dot(n) / n2;
        let wb = (cc - c.point).cross(a - c.point).dot(n) / n2;
        let wc = 1.0 - wa - wb;
        let [na, nb, nc] = tri.map(|i| self.vertex_normals[i as usize]);
        (ng, (wa * na + wb * nb + wc * nc).normalize_or(ng))
    }

    /// Whether `p` lies inside the solid.
    pub fn contains(&self, p: Vec3) -> bool {
        !self.closest(p).outside
    }
}

/// Squared distance from `p` to the box (0 inside).
fn box_distance2(b: &Aabb, p: Vec3) -> f32 {
    let d = (b.min - p).max(p - b.max).max(Vec3::ZERO);
    d.length_squared()
}

fn bounds_of(points: &[Vec3]) -> Aabb {
    let mut b = Aabb::empty();
    for &p in points {
        b.grow(p);
    }
    b
}

/// Merges vertices at bit-identical positions; drops triangles that then repeat a vertex only
/// when all three coincide (the others are degenerate and reported as such).
fn weld(positions: Vec<Vec3>, triangles: &[[u32; 3]]) -> (Vec<Vec3>, Vec<[u32; 3]>) {
    let mut first: HashMap<[u32; 3], u32> = HashMap::with_capacity(positions.len());
    let mut unique = Vec::with_capacity(positions.len());
    let remap: Vec<u32> = positions
        .iter()
        .map(|p| {
            let bits = p.to_array().map(f32::to_bits);
            *first.entry(bits).or_insert_with(|| {
                unique.push(*p);
                unique.len() as u32 - 1
            })
        })
        .collect();
    let triangles = triangles
        .iter()
        .map(|t| t.map(|i| remap[i as usize]))
        .collect();
    (unique, triangles)
}

/// Refuses triangles of zero area (relative to the mesh's size).
fn check_areas(path: &Path, p: &[Vec3], triangles: &[[u32; 3]]) -> Result<(), TriMeshError> {
    let diag = bounds_of(p).size().length();
    let tiny = 1e-12 * diag * diag;
    let mut count = 0usize;
    let mut example = None;
    for (i, t) in triangles.iter().enumerate() {
        let [a, b, c] = t.map(|v| p[v as usize]);
        let area = 0.5 * (b - a).cross(c - a).length();
        if area <= tiny || area.is_nan() {
            count += 1;
            example.get_or_insert((i, area));
        }
    }
    match example {
        None => Ok(()),
        Some((triangle, area)) => Err(TriMeshError::Degenerate {
            path: path.to_path_buf(),
            count,
            triangle,
            area,
        }),
    }
}

/// Refuses open edges (not shared by exactly two triangles) and edges both of whose triangles run
/// the same way.
fn check_topology(path: &Path, triangles: &[[u32; 3]]) -> Result<(), TriMeshError> {
    let mut uses: HashMap<(u32, u32), (u32, u32, u32)> =
        HashMap::with_capacity(3 * triangles.len() / 2);
    for (ti, t) in triangles.iter().enumerate() {
        for e in 0..3 {
            let (u, v) = (t[e], t[(e + 1) % 3]);
            let entry = uses
                .entry((u.min(v), u.max(v)))
                .or_insert((0, 0, ti as u32));
            if u < v {
                entry.0 += 1;
            } else {
                entry.1 += 1;
            }
        }
    }
    let mut open: Vec<((u32, u32), u32)> = uses
        .iter()
        .filter(|&(_, &(f, b, _))| f + b != 2)
        .map(|(&e, &(f, b, _))| (e, f + b))
        .collect();
    if !open.is_empty() {
        open.sort_unstable();
        let ((a, b), faces) = open[0];
        return Err(TriMeshError::Open {
            path: path.to_path_buf(),
            open_edges: open.len(),
            edges: uses.len(),
            example: [a, b],
            faces,
        });
    }
    let mut same: Vec<u32> = uses
        .values()
        .filter(|&&(f, b, _)| f != 1 || b != 1)
        .map(|&(_, _, t)| t)
        .collect();
    if !same.is_empty() {
        same.sort_unstable();
        return Err(TriMeshError::Winding {
            path: path.to_path_buf(),
            count: same.len(),
            triangle: same[0] as usize,
        });
    }
    Ok(())
}

/// Builds the hierarchy, reordering `triangles` so every leaf holds a contiguous range. Nodes
/// are laid out depth first: an inner node's first child follows it.
fn build_hierarchy(p: &[Vec3], triangles: &mut [[u32; 3]]) -> Vec<Node> {
    let mut nodes = Vec::with_capacity(2 * triangles.len() / LEAF_SIZE + 1);
    build_node(p, triangles, 0, &mut nodes);
    nodes
}

/// Appends the subtree over `tris` (which start at triangle `lo`) and returns its index.
fn build_node(p: &[Vec3], tris: &mut [[u32; 3]], lo: usize, nodes: &mut Vec<Node>) -> usize {
    let centroid = |t: &[u32; 3]| p[t[0] as usize] + p[t[1] as usize] + p[t[2] as usize];
    let mut b = Aabb::empty();
    let mut cb = Aabb::empty();
    for t in tris.iter() {
        for &v in t {
            b.grow(p[v as usize]);
        }
        cb.grow(centroid(t));
    }
    let ni = nodes.len();
    nodes.push(Node {
        bounds: b,
        start: lo as u32,
        count: tris.len() as u32,
    });
    if tris.len() <= LEAF_SIZE {
        return ni;
    }
    let axis = cb.size().max_position();
    let mid = tris.len() / 2;
    tris.select_nth_unstable_by(mid, |a, b| {
        centroid(a)[axis]
            .total_cmp(&centroid(b)[axis])
            .then_with(|| a.cmp(b))
    });
    let (left, right) = tris.split_at_mut(mid);
    build_node(p, left, lo, nodes);
    let second = build_node(p, right, lo + mid, nodes);
    nodes[ni].start = second as u32;
    nodes[ni].count = 0;
    ni
}

/// The point of triangle `abc` nearest to `p` and the feature it lies on (Ericson,
/// Real-Time Collision Detection §5.1.5).
fn closest_on_triangle(p: Vec3, a: Vec3, b: Vec3, c: Vec3) -> (Vec3, Feature) {
    let ab = b - a;
    let ac = c - a;
    let ap = p - a;
    let d1 = ab.dot(ap);
    let d2 = ac.dot(ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return (a, Feature::Vertex(0));
    }
    let bp = p - b;
    let d3 = ab.dot(bp);
    let d4 = ac.dot(bp);
    if d3 >= 0.0 && d4 <= d3 {
        return (b, Feature::Vertex(1));
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return (a + ab * v, Feature::Edge(0));
    }
    let cp = p - c;
    let d5 = ab.dot(cp);
    let d6 = ac.dot(cp);
    if d6 >= 0.0 && d5 <= d6 {
        return (c, Feature::Vertex(2));
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return (a + ac * w, Feature::Edge(2));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return (b + (c - b) * w, Feature::Edge(1));
    }
    let denom = 1.0 / (va + vb + vc);
    let v = vb * denom;
    let w = vc * denom;
    (a + ab * v + ac * w, Feature::Face)
}

/// A cube of edge `e` about `c`, rotated by `rot` degrees (x, then y, then z).
pub fn cube(c: Vec3, e: f32, rot: Vec3) -> (Vec<Vec3>, Vec<[u32; 3]>) {
    let r = rotation(rot);
    let v = (0..8)
        .map(|i| {
            let u = Vec3::new((i & 1) as f32, ((i >> 1) & 1) as f32, ((i >> 2) & 1) as f32);
            c + r * ((u - Vec3::splat(0.5)) * e)
        })
        .collect();
    let f = vec![
        [0, 2, 1],
        [1, 2, 3],
        [4, 5, 6],
        [5, 7, 6],
        [0, 1, 4],
        [1, 5, 4],
        [2, 6, 3],
        [3, 6, 7],
        [0, 4, 2],
        [2, 4, 6],
        [1, 3, 5],
        [3, 7, 5],
    ];
    (v, f)
}

/// A sphere of `radius` about `center` as an icosahedron subdivided `subdivisions` times, its
/// vertices on the sphere (20·4ⁿ triangles, wound outwards): a closed mesh with a known answer,
/// for tests and benches that compare a mesh solid with the analytic sphere.
pub fn icosphere(center: Vec3, radius: f32, subdivisions: u32) -> (Vec<Vec3>, Vec<[u32; 3]>) {
    let t = (1.0 + 5f32.sqrt()) / 2.0;
    let mut v: Vec<Vec3> = [
        (-1.0, t, 0.0),
        (1.0, t, 0.0),
        (-1.0, -t, 0.0),
        (1.0, -t, 0.0),
        (0.0, -1.0, t),
        (0.0, 1.0, t),
        (0.0, -1.0, -t),
        (0.0, 1.0, -t),
        (t, 0.0, -1.0),
        (t, 0.0, 1.0),
        (-t, 0.0, -1.0),
        (-t, 0.0, 1.0),
    ]
    .iter()
    .map(|&(x, y, z)| Vec3::new(x, y, z).normalize())
    .collect();
    let mut f: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..subdivisions {
        let mut mid: HashMap<(u32, u32), u32> = HashMap::new();
        let mut split = |a: u32, b: u32, v: &mut Vec<Vec3>| {
            *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
                v.push((v[a as usize] + v[b as usize]).normalize());
                v.len() as u32 - 1
            })
        };
        let mut next = Vec::with_capacity(f.len() * 4);
        for [a, b, c] in f {
            let ab = split(a, b, &mut v);
            let bc = split(b, c, &mut v);
            let ca = split(c, a, &mut v);
            next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        f = next;
    }
    (v.into_iter().map(|p| center + p * radius).collect(), f)
}

/// The surface swept by revolving `profile` (points `(r, y)`: distance from the y axis and
/// height, metres) about the y axis in `segments` steps. A profile whose first and last points
/// lie on the axis (r = 0) closes there in a pole (a cup, a vase); any other is taken as a closed
/// loop (a torus). The triangles are wound so that [`TriMesh::new`] gets a closed surface (it
/// turns an inward one round).
pub fn revolve(profile: &[glam::Vec2], segments: u32) -> (Vec<Vec3>, Vec<[u32; 3]>) {
    let n = profile.len();
    let seg = segments.max(3);
    let poles = n >= 3 && profile[0].x == 0.0 && profile[n - 1].x == 0.0;
    let ring: Vec<glam::Vec2> = if poles {
        profile[1..n - 1].to_vec()
    } else {
        profile.to_vec()
    };
    let m = ring.len() as u32;
    let mut v = Vec::with_capacity((seg * m + 2) as usize);
    for k in 0..seg {
        let a = std::f32::consts::TAU * k as f32 / seg as f32;
        let (sin, cos) = a.sin_cos();
        for q in &ring {
            v.push(Vec3::new(q.x * cos, q.y, q.x * sin));
        }
    }
    let at = |k: u32, j: u32| (k % seg) * m + j;
    let mut f = Vec::with_capacity((2 * seg * m) as usize);
    let rows = if poles { m - 1 } else { m };
    for k in 0..seg {
        for j in 0..rows {
            let j1 = (j + 1) % m;
            let (a, b, c, d) = (at(k, j), at(k + 1, j), at(k + 1, j1), at(k, j1));
            f.extend([[a, c, b], [a, d, c]]);
        }
    }
    if poles {
        let (bottom, top) = (v.len() as u32, v.len() as u32 + 1);
        v.push(Vec3::new(0.0, profile[0].y, 0.0));
        v.push(Vec3::new(0.0, profile[n - 1].y, 0.0));
        for k in 0..seg {
            f.push([bottom, at(k, 0), at(k + 1, 0)]);
            f.push([top, at(k + 1, m - 1), at(k, m - 1)]);
        }
    }
    (v, f)
}

/// A torus about the y axis: major radius `big`, minor radius `small`, `segments` × `sides`
/// quads.
pub fn torus(
    center: Vec3,
    big: f32,
    small: f32,
    segments: u32,
    sides: u32,
) -> (Vec<Vec3>, Vec<[u32; 3]>) {
    let profile: Vec<glam::Vec2> = (0..sides.max(3))
        .map(|j| {
            let a = std::f32::consts::TAU * j as f32 / sides.max(3) as f32;
            glam::Vec2::new(big + small * a.cos(), small * a.sin())
        })
        .collect();
    let (v, f) = revolve(&profile, segments);
    (v.into_iter().map(|p| p + center).collect(), f)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube() -> (Vec<Vec3>, Vec<[u32; 3]>) {
        super::cube(Vec3::splat(0.5), 1.0, Vec3::ZERO)
    }

    #[test]
    fn cube_distances_match_the_box() {
        let (v, f) = cube();
        let m = TriMesh::new(Path::new("cube"), v, f).unwrap();
        assert!((m.volume() - 1.0).abs() < 1e-9);
        assert!((m.area() - 6.0).abs() < 1e-6);
        let b = Aabb::new(Vec3::ZERO, Vec3::ONE);
        let mut rng = crate::rng::Rng::stream(7, 0);
        for _ in 0..2000 {
            let p = Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) * 3.0 - Vec3::ONE;
            let (d, e) = (m.signed_distance(p), b.signed_distance(p));
            assert!((d - e).abs() < 1e-5, "{p}: {d} vs {e}");
            assert_eq!(m.contains(p), e < 0.0);
        }
        // On an edge and at a corner the sign comes from the edge and vertex pseudo-normals.
        assert!(m.signed_distance(Vec3::new(1.1, 1.1, 0.5)) > 0.0);
        assert!(m.signed_distance(Vec3::new(0.999, 0.999, 0.999)) < 0.0);
        let (d, n) = m
            .distance_and_normal(Vec3::new(0.5, 0.5, 0.9), 1.0)
            .unwrap();
        assert!((d + 0.1).abs() < 1e-6 && (n - Vec3::Z).length() < 1e-6);
    }

    #[test]
    fn inward_winding_is_turned_round() {
        let (v, f) = cube();
        let flipped: Vec<[u32; 3]> = f.iter().map(|&[a, b, c]| [a, c, b]).collect();
        let m = TriMesh::new(Path::new("cube"), v, flipped).unwrap();
        assert!(m.contains(Vec3::splat(0.5)));
        assert!(m.signed_distance(Vec3::splat(2.0)) > 0.0);
    }

    #[test]
    fn icosphere_is_close_to_the_sphere() {
        let (v, f) = icosphere(Vec3::new(0.1, 0.2, 0.3), 0.5, 4);
        assert_eq!(f.len(), 20 * 256);
        let m = TriMesh::new(Path::new("ico"), v, f).unwrap();
        let exact = 4.0 / 3.0 * std::f64::consts::PI * 0.125;
        assert!((m.volume() / exact - 1.0).abs() < 0.01);
        let mut rng = crate::rng::Rng::stream(3, 0);
        for _ in 0..2000 {
            let p =
                Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) * 1.6 - Vec3::splat(0.8);
            let e = (p - Vec3::new(0.1, 0.2, 0.3)).length() - 0.5;
            // Within the sagitta of the icosphere's edges (≈ r·θ²/8, θ ≈ 0.07).
            assert!((m.signed_distance(p) - e).abs() < 1.5e-3, "{p}");
        }
    }

    #[test]
    fn revolved_torus_and_cup_are_closed_with_their_volumes() {
        let (v, f) = torus(Vec3::ZERO, 0.1, 0.03, 64, 24);
        let m = TriMesh::new(Path::new("torus"), v, f).unwrap();
        let exact = 2.0 * std::f64::consts::PI.powi(2) * 0.1 * 0.03f64.powi(2);
        assert!((m.volume() / exact - 1.0).abs() < 0.02, "{}", m.volume());
        assert!(m.contains(Vec3::new(0.1, 0.0, 0.0)) && !m.contains(Vec3::ZERO));
        // A cup: outer wall up, rim, inner wall down, inner floor.
        let p = [
            (0.0, 0.0),
            (0.05, 0.0),
            (0.05, 0.1),
            (0.04, 0.1),
            (0.04, 0.01),
            (0.0, 0.01),
        ];
        let profile: Vec<glam::Vec2> = p.iter().map(|&(r, y)| glam::Vec2::new(r, y)).collect();
        let (v, f) = revolve(&profile, 48);
        let m = TriMesh::new(Path::new("cup"), v, f).unwrap();
        assert!(m.contains(Vec3::new(0.045, 0.05, 0.0)));
        assert!(!m.contains(Vec3::new(0.0, 0.05, 0.0)));
        assert!(m.signed_distance(Vec3::new(0.0, 0.05, 0.0)) > 0.035);
    }

    #[test]
    fn open_flipped_and_degenerate_meshes_are_refused() {
        let (v, f) = cube();
        let err = TriMesh::new(Path::new("box.obj"), v.clone(), f[2..].to_vec()).unwrap_err();
        let text = err.to_string();
        assert!(
            text.starts_with("box.obj: the mesh is not closed: 4 of its 17 edges"),
            "{text}"
        );
        let mut flip = f.clone();
        flip[3] = [5, 6, 7];
        let err = TriMesh::new(Path::new("box.obj"), v.clone(), flip).unwrap_err();
        assert!(
            matches!(err, TriMeshError::Winding { count: 3, .. }),
            "{err}"
        );
        let mut flat = v.clone();
        flat.iter_mut().for_each(|p| p.z = 0.0);
        let err = TriMesh::new(Path::new("box.obj"), flat, f.clone()).unwrap_err();
        assert!(matches!(err, TriMeshError::Degenerate { .. }), "{err}");
        let mut sliver = f.clone();
        sliver.push([0, 1, 1]);
        assert!(matches!(
            TriMesh::new(Path::new("box.obj"), v, sliver),
            Err(TriMeshError::Degenerate { triangle: 12, .. })
        ));
    }
}
