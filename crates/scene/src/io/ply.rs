//! PLY particles and meshes (in progress).
use std::path::Path;

use super::IoError;
use crate::frame::ParticleFrame;
use crate::mesh::Mesh;

fn todo(path: &Path) -> IoError {
    IoError::UnknownFormat {
        path: path.to_path_buf(),
        extension: "ply".into(),
        expected: "lsf (ply support is being written)",
    }
}

/// Reads PLY particles.
pub fn read_particles(path: &Path) -> Result<ParticleFrame, IoError> {
    Err(todo(path))
}

/// Writes PLY particles.
pub fn write_particles(path: &Path, _frame: &ParticleFrame) -> Result<(), IoError> {
    Err(todo(path))
}

/// Reads a PLY mesh.
pub fn read_mesh(path: &Path) -> Result<Mesh, IoError> {
    Err(todo(path))
}

/// Writes a PLY mesh.
pub fn write_mesh(path: &Path, _mesh: &Mesh) -> Result<(), IoError> {
    Err(todo(path))
}
