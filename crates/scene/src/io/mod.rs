//! File formats of particle frames and meshes. Every writer goes through [`atomic_write`]: the data
//! lands in a temporary file beside the target, is flushed and synced, then renamed into place, so
//! a crash or Ctrl-C never leaves a half-written file under the final name.
//!
//! - [`lsf`]: LiquidSim's own versioned, checksummed binary particle frame;
//! - [`vtk`]: legacy VTK particles (ParaView), written binary, read ASCII or binary;
//! - [`ply`]: PLY particle point clouds and tagged surface meshes (Blender, splashsurf);
//! - [`obj`]: Wavefront OBJ mesh export and geometry import.
//!
//! [`read_particles`], [`write_particles`], [`read_mesh`], [`write_mesh`] and [`read_triangles`]
//! choose the format by file extension. The byte layouts are described in `crates/scene/FORMATS.md`.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use crate::frame::ParticleFrame;
use crate::mesh::Mesh;

pub mod lsf;
pub mod obj;
pub mod ply;
pub mod vtk;

/// Why a file could not be read or written.
#[derive(Debug, thiserror::Error)]
pub enum IoError {
    /// The operating system refused.
    #[error("{}: {source}", path.display())]
    Os {
        /// The file.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// The file's content is not what its format requires.
    #[error("{}: {reason} (at byte {offset})", path.display())]
    Corrupt {
        /// The file.
        path: PathBuf,
        /// Byte offset where the problem was found.
        offset: u64,
        /// What is wrong.
        reason: String,
    },
    /// The file extension names no format we know.
    #[error("{}: unknown file format {extension:?} (expected one of {expected})", path.display())]
    UnknownFormat {
        /// The file.
        path: PathBuf,
        /// Its extension.
        extension: String,
        /// The extensions we accept.
        expected: &'static str,
    },
}

/// A problem found while decoding a text-or-binary format (VTK, PLY) from memory.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{reason} (at byte {offset})")]
pub struct ParseError {
    /// Byte offset where the problem was found.
    pub offset: u64,
    /// What is wrong.
    pub reason: String,
}

impl ParseError {
    /// A parse error at `offset`.
    pub fn new(offset: usize, reason: impl Into<String>) -> Self {
        ParseError {
            offset: offset as u64,
            reason: reason.into(),
        }
    }

    /// This error as an [`IoError::Corrupt`] of `path`.
    pub fn at(self, path: &Path) -> IoError {
        IoError::Corrupt {
            path: path.to_path_buf(),
            offset: self.offset,
            reason: self.reason,
        }
    }
}

/// Data that cannot be written: arrays of different lengths, an index out of range, a count too
/// large for the format.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("cannot write: {0}")]
pub struct InvalidData(pub String);

impl InvalidData {
    /// This error as an [`IoError::Os`] of kind `InvalidInput` for `path`.
    pub fn at(self, path: &Path) -> IoError {
        IoError::Os {
            path: path.to_path_buf(),
            source: std::io::Error::new(std::io::ErrorKind::InvalidInput, self),
        }
    }
}

/// Checks that a frame's three arrays agree in length.
pub(crate) fn check_frame(frame: &ParticleFrame) -> Result<(), InvalidData> {
    if frame.is_consistent() {
        Ok(())
    } else {
        Err(InvalidData(format!(
            "frame has {} positions, {} velocities and {} fluid ids",
            frame.positions.len(),
            frame.velocities.len(),
            frame.fluid_ids.len()
        )))
    }
}

/// Checks that a mesh's arrays agree in length and its indices are in range.
pub(crate) fn check_mesh(mesh: &Mesh) -> Result<(), InvalidData> {
    if mesh.is_consistent() {
        Ok(())
    } else {
        Err(InvalidData(format!(
            "mesh has {} positions, {} normals, {} triangles, {} side tags, or an index out of range",
            mesh.positions.len(),
            mesh.normals.len(),
            mesh.triangles.len(),
            mesh.sides.len()
        )))
    }
}

/// Reads a whole file into memory.
pub(crate) fn read_all(path: &Path) -> Result<Vec<u8>, IoError> {
    std::fs::read(path).map_err(|source| IoError::Os {
        path: path.to_path_buf(),
        source,
    })
}

/// The particle file extensions [`read_particles`] and [`write_particles`] accept.
pub const PARTICLE_EXTENSIONS: &str = "lsf, vtk, ply";
/// The mesh file extensions [`read_mesh`] accepts.
pub const MESH_READ_EXTENSIONS: &str = "ply";
/// The file extensions [`read_triangles`] accepts (closed surfaces of fluid bodies).
pub const TRIANGLE_EXTENSIONS: &str = "obj, ply";
/// The mesh file extensions [`write_mesh`] accepts.
pub const MESH_WRITE_EXTENSIONS: &str = "ply, obj";

/// The lower-cased extension of `path`, empty if it has none.
fn extension(path: &Path) -> String {
    path.extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default()
}

fn unknown(path: &Path, expected: &'static str) -> IoError {
    IoError::UnknownFormat {
        path: path.to_path_buf(),
        extension: extension(path),
        expected,
    }
}

/// Reads a particle frame, choosing the format by extension (`lsf`, `vtk`, `ply`).
pub fn read_particles(path: &Path) -> Result<ParticleFrame, IoError> {
    match extension(path).as_str() {
        "lsf" => lsf::read(path),
        "vtk" => vtk::read(path),
        "ply" => ply::read_particles(path),
        _ => Err(unknown(path, PARTICLE_EXTENSIONS)),
    }
}

/// Writes a particle frame atomically, choosing the format by extension (`lsf`, `vtk`, `ply`).
pub fn write_particles(path: &Path, frame: &ParticleFrame) -> Result<(), IoError> {
    match extension(path).as_str() {
        "lsf" => lsf::write(path, frame),
        "vtk" => vtk::write(path, frame),
        "ply" => ply::write_particles(path, frame),
        _ => Err(unknown(path, PARTICLE_EXTENSIONS)),
    }
}

/// Reads a surface mesh, choosing the format by extension (only `ply`).
pub fn read_mesh(path: &Path) -> Result<Mesh, IoError> {
    match extension(path).as_str() {
        "ply" => ply::read_mesh(path),
        _ => Err(unknown(path, MESH_READ_EXTENSIONS)),
    }
}

/// Reads bare triangle geometry (positions and vertex-index triangles, polygons split into fans)
/// from an OBJ or PLY file, choosing the format by extension.
pub fn read_triangles(path: &Path) -> Result<(Vec<glam::Vec3>, Vec<[u32; 3]>), IoError> {
    match extension(path).as_str() {
        "obj" => obj::read_triangles(path),
        "ply" => ply::read_mesh(path).map(|m| (m.positions, m.triangles)),
        _ => Err(unknown(path, TRIANGLE_EXTENSIONS)),
    }
}

/// Number of triangles [`read_triangles`] would return for the file at `path`, found without
/// reading the geometry into memory: an OBJ file is streamed and its `f` lines counted (a polygon
/// of n corners as n − 2 triangles); a PLY file's header gives its face count (polygons as one
/// each). Lets a scene's limits refuse a huge mesh before it is allocated.
pub fn count_triangles(path: &Path) -> Result<u64, IoError> {
    use std::io::{BufRead, Read};
    let os = |source| IoError::Os {
        path: path.to_path_buf(),
        source,
    };
    let file = std::fs::File::open(path).map_err(os)?;
    match extension(path).as_str() {
        "obj" => {
            let mut reader = std::io::BufReader::with_capacity(1 << 16, file);
            let mut line = Vec::new();
            let mut count = 0u64;
            loop {
                line.clear();
                if reader.read_until(b'\n', &mut line).map_err(os)? == 0 {
                    break;
                }
                let text = String::from_utf8_lossy(&line);
                let text = text.split('#').next().unwrap_or("");
                let mut words = text.split_whitespace();
                if words.next() == Some("f") {
                    count += (words.count() as u64).saturating_sub(2);
                }
            }
            Ok(count)
        }
        "ply" => {
            let mut head = Vec::new();
            file.take(1 << 20).read_to_end(&mut head).map_err(os)?;
            let header = ply::parse_header(&head).map_err(|e| e.at(path))?;
            Ok(header
                .elements
                .iter()
                .find(|e| e.name == "face")
                .map_or(0, |e| e.count))
        }
        _ => Err(unknown(path, TRIANGLE_EXTENSIONS)),
    }
}

/// Writes a surface mesh atomically, choosing the format by extension (`ply`, `obj`).
pub fn write_mesh(path: &Path, mesh: &Mesh) -> Result<(), IoError> {
    match extension(path).as_str() {
        "ply" => ply::write_mesh(path, mesh),
        "obj" => obj::write(path, mesh),
        _ => Err(unknown(path, MESH_WRITE_EXTENSIONS)),
    }
}

/// Distinguishes temporary files of concurrent writes from one process to the same target.
static TMP_COUNTER: AtomicU64 = AtomicU64::new(0);

/// Writes a file atomically: `fill` writes into a temporary sibling that is synced and renamed over
/// `path` only when `fill` succeeded. Creates missing parent directories.
pub fn atomic_write(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), IoError> {
    let os = |source| IoError::Os {
        path: path.to_path_buf(),
        source,
    };
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(os)?;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let tmp = dir.join(format!(
        ".{name}.{}.{}.tmp",
        std::process::id(),
        TMP_COUNTER.fetch_add(1, Ordering::Relaxed)
    ));
    let result = (|| {
        let file = std::fs::File::create(&tmp)?;
        let mut w = std::io::BufWriter::with_capacity(1 << 20, file);
        fill(&mut w)?;
        let file = w.into_inner().map_err(|e| e.into_error())?;
        file.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    // The directory is not synced after the rename: that would only make the rename itself
    // survive a power cut (costing up to tens of ms per frame here), while the guarantee we
    // need, that the final name never shows a partial file, already holds because the data
    // was synced before the rename.
    result.map_err(os)
}
