//! Legacy VTK particles (in progress).
use std::path::Path;

use super::IoError;
use crate::frame::ParticleFrame;

fn todo(path: &Path) -> IoError {
    IoError::UnknownFormat {
        path: path.to_path_buf(),
        extension: "vtk".into(),
        expected: "lsf (vtk support is being written)",
    }
}

/// Reads legacy VTK particles.
pub fn read(path: &Path) -> Result<ParticleFrame, IoError> {
    Err(todo(path))
}

/// Writes legacy VTK particles.
pub fn write(path: &Path, _frame: &ParticleFrame) -> Result<(), IoError> {
    Err(todo(path))
}
