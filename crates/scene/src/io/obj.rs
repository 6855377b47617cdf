//! Wavefront OBJ export of surface meshes, for tools that do not read PLY. OBJ has no place for
//! the per-face side tags, so it is export only; [`super::ply`] is the lossless mesh format.
//!
//! One `v x y z` and one `vn x y z` line per vertex, then `f a//a b//b c//c` per triangle (1-based
//! indices, position and normal share the index). Floats are written in Rust's shortest form that
//! reads back to the same `f32`.

use std::fmt::Write as _;
use std::path::Path;

use super::{IoError, atomic_write, check_mesh};
use crate::mesh::Mesh;

/// Encodes a mesh as OBJ text.
pub fn encode(mesh: &Mesh) -> Result<Vec<u8>, super::InvalidData> {
    check_mesh(mesh)?;
    let mut s = String::with_capacity(40 * (2 * mesh.positions.len() + mesh.triangles.len()) + 64);
    let _ = writeln!(
        s,
        "# LiquidSim surface mesh: {} vertices, {} triangles",
        mesh.positions.len(),
        mesh.triangles.len()
    );
    for p in &mesh.positions {
        let _ = writeln!(s, "v {} {} {}", p.x, p.y, p.z);
    }
    for n in &mesh.normals {
        let _ = writeln!(s, "vn {} {} {}", n.x, n.y, n.z);
    }
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| i as u64 + 1);
        let _ = writeln!(s, "f {a}//{a} {b}//{b} {c}//{c}");
    }
    Ok(s.into_bytes())
}

/// Writes a mesh as OBJ atomically.
pub fn write(path: &Path, mesh: &Mesh) -> Result<(), IoError> {
    let bytes = encode(mesh).map_err(|e| e.at(path))?;
    atomic_write(path, |w| w.write_all(&bytes))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::FaceSides;
    use glam::Vec3;

    #[test]
    fn writes_vertices_normals_faces() {
        let mesh = Mesh {
            positions: vec![Vec3::ZERO, Vec3::X, Vec3::new(0.0, 1.5, 0.0)],
            normals: vec![Vec3::Z; 3],
            triangles: vec![[0, 1, 2]],
            sides: vec![FaceSides::fluid_air(0)],
        };
        let text = String::from_utf8(encode(&mesh).unwrap()).unwrap();
        let lines: Vec<&str> = text.lines().skip(1).collect();
        assert_eq!(
            lines,
            [
                "v 0 0 0",
                "v 1 0 0",
                "v 0 1.5 0",
                "vn 0 0 1",
                "vn 0 0 1",
                "vn 0 0 1",
                "f 1//1 2//2 3//3"
            ]
        );
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("m.obj");
        write(&path, &mesh).unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), text);
    }

    #[test]
    fn refuses_out_of_range_index() {
        let mesh = Mesh {
            positions: vec![Vec3::ZERO],
            normals: vec![Vec3::Z],
            triangles: vec![[0, 0, 5]],
            sides: vec![FaceSides::fluid_air(0)],
        };
        assert!(encode(&mesh).is_err());
    }
}
