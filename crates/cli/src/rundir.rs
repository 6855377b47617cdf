//! The run directory (README, "Run directory and file formats"): one folder per simulated scene
//! holding a copy of the scene it was made from, so `mesh` and `render` need only the folder and
//! a frame number.
//!
//! ```text
//! out/<scene>/scene.toml         the scene, copied at `simulate` time
//!             inputs/            copies of the mesh and particle files its bodies and solids name
//!             frames/000042.lsf  particle frames (+ .vtk/.ply exports)
//!             state/             solver checkpoint for --resume
//!             stats.csv          per-frame statistics
//!             meshes/000042.ply  surface meshes
//!             images/000042.png  rendered images (+ .exr)
//!             tiles/000042/      finished render tiles while a render is in progress
//!             claims/            who renders or rendered each frame (`cluster`, `farm`)
//!             slurm/             batch scripts and logs of `cluster submit`
//! ```
//!
//! A body read from a file (`kind = "mesh"` or `"particles"`) or a mesh solid names it relative
//! to the scene file. The copy of the scene would lose that file, so the file is copied into
//! `inputs/` as `<body index>-<file name>` (`solid<index>-<file name>` for a solid) and the copy's
//! `path` is rewritten to `inputs/<…>`, relative to
//! the copy: the run directory stays self-contained (it can be moved or shipped to other
//! machines) and later stages resolve the path from the copy itself.

use std::path::{Path, PathBuf};

use anyhow::Context;
use liquidsim_scene::Scene;

/// Paths inside one run directory.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RunDir {
    root: PathBuf,
}

impl RunDir {
    /// The run directory at `root`.
    pub fn new(root: impl Into<PathBuf>) -> Self {
        RunDir { root: root.into() }
    }

    /// The default run directory of a scene: `out/<scene name>`.
    pub fn default_for(scene: &Scene) -> Self {
        RunDir::new(Path::new("out").join(&scene.name))
    }

    /// The run directory a subcommand works on: `given` when the user named one; otherwise `cwd`
    /// when it is a run directory (holds `scene.toml`); otherwise the only run directory under
    /// `cwd/out/`. With none or several there, the error lists what was found.
    pub fn resolve(given: Option<&Path>, cwd: &Path) -> anyhow::Result<RunDir> {
        if let Some(dir) = given {
            return Ok(RunDir::new(dir));
        }
        if cwd.join("scene.toml").is_file() {
            return Ok(RunDir::new("."));
        }
        let out = Path::new("out");
        let mut found: Vec<PathBuf> = std::fs::read_dir(cwd.join(out))
            .into_iter()
            .flatten()
            .flatten()
            .filter(|e| e.path().join("scene.toml").is_file())
            .map(|e| out.join(e.file_name()))
            .collect();
        found.sort();
        match found.len() {
            1 => Ok(RunDir::new(found.remove(0))),
            0 => anyhow::bail!(
                "no run directory given, the current directory is not one (no scene.toml) and \
                 out/ holds none: run `liquidsim simulate SCENE.toml` first, or name the directory"
            ),
            _ => anyhow::bail!(
                "no run directory given and out/ holds {} of them; name one: {}",
                found.len(),
                found
                    .iter()
                    .map(|p| p.display().to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        }
    }

    /// [`RunDir::resolve`] against the process's current directory.
    pub fn resolve_here(given: Option<&Path>) -> anyhow::Result<RunDir> {
        let cwd = std::env::current_dir().unwrap_or_else(|_| PathBuf::from("."));
        RunDir::resolve(given, &cwd)
    }

    /// The directory itself.
    pub fn root(&self) -> &Path {
        &self.root
    }

    /// The copy of the scene file.
    pub fn scene_path(&self) -> PathBuf {
        self.root.join("scene.toml")
    }

    /// Folder of the copied body files (meshes, particle files) the scene copy refers to.
    pub fn inputs_dir(&self) -> PathBuf {
        self.root.join("inputs")
    }

    /// Writes the scene copy: first the body files into `inputs/`, then `scene.toml`.
    pub fn write_scene_copy(&self, copy: &SceneCopy) -> anyhow::Result<()> {
        for (source, inside) in &copy.files {
            let bytes = std::fs::read(source)
                .with_context(|| format!("cannot read body file {}", source.display()))?;
            let target = self.root.join(inside);
            liquidsim_scene::io::atomic_write(&target, |w| w.write_all(&bytes)).with_context(
                || format!("cannot copy {} into the run directory", source.display()),
            )?;
        }
        let path = self.scene_path();
        liquidsim_scene::io::atomic_write(&path, |w| w.write_all(copy.text.as_bytes()))
            .with_context(|| format!("cannot write {}", path.display()))?;
        Ok(())
    }

    /// Whether this directory holds exactly `copy`: the same scene text and the same bytes in
    /// every copied body file (so a changed mesh is not mistaken for the same scene).
    pub fn holds_scene_copy(&self, copy: &SceneCopy) -> bool {
        std::fs::read_to_string(self.scene_path()).is_ok_and(|text| text == copy.text)
            && copy.files.iter().all(|(source, inside)| {
                matches!(
                    (std::fs::read(source), std::fs::read(self.root.join(inside))),
                    (Ok(a), Ok(b)) if a == b
                )
            })
    }

    /// Folder of particle frames.
    pub fn frames_dir(&self) -> PathBuf {
        self.root.join("frames")
    }

    /// Particle frame `n` with extension `ext` (`lsf`, `vtk`, `ply`).
    pub fn frame_path(&self, n: u64, ext: &str) -> PathBuf {
        self.frames_dir().join(format!("{n:06}.{ext}"))
    }

    /// Folder of the solver checkpoint.
    pub fn state_dir(&self) -> PathBuf {
        self.root.join("state")
    }

    /// Per-frame statistics.
    pub fn stats_path(&self) -> PathBuf {
        self.root.join("stats.csv")
    }

    /// Folder of surface meshes.
    pub fn meshes_dir(&self) -> PathBuf {
        self.root.join("meshes")
    }

    /// Surface mesh of frame `n`.
    pub fn mesh_path(&self, n: u64) -> PathBuf {
        self.meshes_dir().join(format!("{n:06}.ply"))
    }

    /// Folder of rendered images.
    pub fn images_dir(&self) -> PathBuf {
        self.root.join("images")
    }

    /// Rendered image of frame `n` with extension `ext` (`png`, `exr`).
    pub fn image_path(&self, n: u64, ext: &str) -> PathBuf {
        self.images_dir().join(format!("{n:06}.{ext}"))
    }

    /// Folder of finished tiles of frame `n` while its render is in progress.
    pub fn tiles_dir(&self, n: u64) -> PathBuf {
        self.root.join("tiles").join(format!("{n:06}"))
    }

    /// Loads and validates the scene copy of this run.
    pub fn load_scene(&self) -> anyhow::Result<Scene> {
        let path = self.scene_path();
        if !path.exists() {
            anyhow::bail!(
                "{} is not a run directory: {} is missing (run `liquidsim simulate` first)",
                self.root.display(),
                path.display()
            );
        }
        liquidsim_scene::load_scene(&path)
            .with_context(|| format!("in run directory {}", self.root.display()))
    }

    /// Frame numbers that have a complete `.lsf` file, in increasing order.
    pub fn complete_frames(&self) -> Vec<u64> {
        numbered_files(&self.frames_dir(), ".lsf")
    }

    /// Frame numbers that have a mesh, in increasing order.
    pub fn meshed_frames(&self) -> Vec<u64> {
        numbered_files(&self.meshes_dir(), ".ply")
    }
}

/// What `simulate` writes as the run's scene copy: the scene text, with the paths of mesh and
/// particle bodies pointing into `inputs/`, and the files to copy there.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SceneCopy {
    /// Text of `scene.toml` in the run directory.
    pub text: String,
    /// (source file, path inside the run directory), one per distinct body file.
    pub files: Vec<(PathBuf, PathBuf)>,
}

impl SceneCopy {
    /// The copy of the scene file `file` with text `text`, parsed as `scene` (whose body paths
    /// are already resolved against the scene file's directory). A scene without file bodies
    /// is copied byte for byte.
    ///
    /// A body file already inside `run`'s `inputs/` (when the run's own copy is simulated again)
    /// keeps its place.
    pub fn new(text: &str, file: &Path, scene: &Scene, run: &RunDir) -> anyhow::Result<Self> {
        let mut files: Vec<(PathBuf, PathBuf)> = Vec::new();
        let inputs = run.inputs_dir().canonicalize().ok();
        let mut place = |source: &Path, prefix: String| -> String {
            let already = inputs.as_ref().and_then(|dir| {
                let name = source
                    .canonicalize()
                    .ok()?
                    .strip_prefix(dir)
                    .ok()?
                    .to_path_buf();
                Some(Path::new("inputs").join(name))
            });
            let inside = if let Some((_, inside)) = files.iter().find(|(s, _)| s == source) {
                inside.clone()
            } else if let Some(inside) = already {
                inside
            } else {
                let name = source
                    .file_name()
                    .map(|n| n.to_string_lossy().into_owned())
                    .unwrap_or_else(|| "body".into());
                let inside = Path::new("inputs").join(format!("{prefix}{name}"));
                files.push((source.to_path_buf(), inside.clone()));
                inside
            };
            inside.to_string_lossy().replace('\\', "/")
        };
        let mut body_paths = Vec::new();
        for (index, body) in scene.bodies.iter().enumerate() {
            if let Some(source) = body.shape.path() {
                body_paths.push((index, place(source, format!("{index}-"))));
            }
        }
        let mut solid_paths = Vec::new();
        for (index, solid) in scene.solids.iter().enumerate() {
            if let liquidsim_scene::Shape::Mesh(m) = &solid.shape {
                solid_paths.push((index, place(&m.path, format!("solid{index}-"))));
            }
        }
        let mut text = text.to_string();
        if !body_paths.is_empty() {
            text = liquidsim_scene::with_body_paths(&text, file, &body_paths)?;
        }
        if !solid_paths.is_empty() {
            text = liquidsim_scene::with_solid_paths(&text, file, &solid_paths)?;
        }
        Ok(SceneCopy { text, files })
    }
}

/// A file of a run directory that could not be read: a corrupt or foreign file is invalid input
/// (exit 2; the message names the file and the byte offset), an OS failure a runtime one.
pub fn read_failure(e: liquidsim_scene::io::IoError, what: String) -> crate::CliError {
    use liquidsim_scene::io::IoError;
    let invalid = matches!(e, IoError::Corrupt { .. } | IoError::UnknownFormat { .. });
    let e = anyhow::Error::new(e).context(what);
    if invalid {
        crate::CliError::invalid(e)
    } else {
        crate::CliError::runtime(e)
    }
}

/// Numbers `N` of the files `NNNNNN<suffix>` (six digits) in `dir`, increasing; temporary files
/// (dot-prefixed) never match, so a half-written file is never counted.
pub fn numbered_files(dir: &Path, suffix: &str) -> Vec<u64> {
    let mut out: Vec<u64> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|e| {
            let name = e.file_name();
            let stem = name.to_str()?.strip_suffix(suffix)?.to_owned();
            (stem.len() == 6 && stem.bytes().all(|b| b.is_ascii_digit()))
                .then(|| stem.parse().ok())
                .flatten()
        })
        .collect();
    out.sort_unstable();
    out
}

/// A frame selection from `--frame N` or `--frames A..B` (inclusive), resolved against what exists.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrameSelection {
    /// Every available frame.
    All,
    /// One frame.
    One(u64),
    /// An inclusive range.
    Range(u64, u64),
}

impl FrameSelection {
    /// From the two optional options (`--frame` wins if both are given; clap forbids that).
    pub fn from_options(frame: Option<u64>, frames: Option<&str>) -> anyhow::Result<Self> {
        match (frame, frames) {
            (Some(n), _) => Ok(FrameSelection::One(n)),
            (None, Some(r)) => parse_range(r),
            (None, None) => Ok(FrameSelection::All),
        }
    }

    /// The selected frames among `available` (sorted).
    pub fn pick(&self, available: &[u64]) -> Vec<u64> {
        available
            .iter()
            .copied()
            .filter(|&n| match *self {
                FrameSelection::All => true,
                FrameSelection::One(f) => n == f,
                FrameSelection::Range(a, b) => (a..=b).contains(&n),
            })
            .collect()
    }
}

impl std::fmt::Display for FrameSelection {
    /// As the user gave it: `every frame`, `frame 7`, `frames 10..20`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            FrameSelection::All => write!(f, "every frame"),
            FrameSelection::One(n) => write!(f, "frame {n}"),
            FrameSelection::Range(a, u64::MAX) => write!(f, "frames {a}.."),
            FrameSelection::Range(a, b) => write!(f, "frames {a}..{b}"),
        }
    }
}

/// Parses `A..B` (inclusive), `A..` or `..B`.
pub fn parse_range(text: &str) -> anyhow::Result<FrameSelection> {
    let Some((a, b)) = text.split_once("..") else {
        anyhow::bail!("--frames {text:?}: expected a range like 10..20 (inclusive)");
    };
    let a: u64 = if a.is_empty() {
        0
    } else {
        a.parse()
            .with_context(|| format!("--frames {text:?}: {a:?} is not a frame number"))?
    };
    let b: u64 = if b.is_empty() {
        u64::MAX
    } else {
        b.trim_start_matches('=')
            .parse()
            .with_context(|| format!("--frames {text:?}: {b:?} is not a frame number"))?
    };
    if b < a {
        anyhow::bail!("--frames {text:?}: the range is empty ({b} < {a})");
    }
    Ok(FrameSelection::Range(a, b))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_parse_inclusive() {
        assert_eq!(parse_range("3..5").ok(), Some(FrameSelection::Range(3, 5)));
        assert_eq!(parse_range("..5").ok(), Some(FrameSelection::Range(0, 5)));
        let err = |s: &str| parse_range(s).map_or_else(|e| format!("{e:#}"), |r| r.to_string());
        assert_eq!(err("5..3"), "--frames \"5..3\": the range is empty (3 < 5)");
        assert!(
            err("x..3").starts_with("--frames \"x..3\": \"x\" is not a frame number: "),
            "{}",
            err("x..3")
        );
        assert_eq!(FrameSelection::Range(2, 3).pick(&[1, 2, 3, 4]), vec![2, 3]);
        let shown = |s: &str| parse_range(s).map(|r| r.to_string()).unwrap_or_default();
        assert_eq!(shown("3..5"), "frames 3..5");
        assert_eq!(shown("7.."), "frames 7..");
        assert_eq!(FrameSelection::One(9).to_string(), "frame 9");
        assert_eq!(FrameSelection::All.to_string(), "every frame");
    }

    #[test]
    fn the_run_directory_defaults_to_cwd_then_to_the_only_one_under_out() {
        let tmp = tempfile::tempdir().unwrap();
        let cwd = tmp.path();
        let given = Path::new("elsewhere");
        assert_eq!(
            RunDir::resolve(Some(given), cwd).unwrap().root(),
            given,
            "a named directory wins"
        );
        let none = RunDir::resolve(None, cwd).unwrap_err().to_string();
        assert!(none.contains("holds none"), "{none}");
        std::fs::create_dir_all(cwd.join("out/dam_break")).unwrap();
        std::fs::write(cwd.join("out/dam_break/scene.toml"), "").unwrap();
        // A folder without a scene copy is not a run directory.
        std::fs::create_dir_all(cwd.join("out/junk")).unwrap();
        assert_eq!(
            RunDir::resolve(None, cwd).unwrap().root(),
            Path::new("out/dam_break")
        );
        std::fs::create_dir_all(cwd.join("out/honey")).unwrap();
        std::fs::write(cwd.join("out/honey/scene.toml"), "").unwrap();
        let two = RunDir::resolve(None, cwd).unwrap_err().to_string();
        assert!(
            two.contains("out/dam_break, out/honey") && two.contains("2 of them"),
            "{two}"
        );
        std::fs::write(cwd.join("scene.toml"), "").unwrap();
        assert_eq!(RunDir::resolve(None, cwd).unwrap().root(), Path::new("."));
    }

    #[test]
    fn paths_are_zero_padded() {
        let r = RunDir::new("out/x");
        assert_eq!(
            r.frame_path(42, "lsf"),
            Path::new("out/x/frames/000042.lsf")
        );
        assert_eq!(r.image_path(7, "png"), Path::new("out/x/images/000007.png"));
    }
}
