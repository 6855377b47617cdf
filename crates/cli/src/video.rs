//! `liquidsim video`: the rendered images of a run directory (`images/NNNNNN.png`) assembled
//! into a film by ffmpeg, run as a subprocess: H.264 in MP4 by default, VP9 in WebM on request,
//! both in `yuv420p` (4:2:0 chroma, what every player decodes; odd image sizes are padded by one
//! pixel, as 4:2:0 needs even ones). The frame rate defaults to the scene's. The film is written
//! to a temporary name and renamed into place, so a stopped encode leaves no half film.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use anyhow::{Context, anyhow};
use clap::{Args, ValueEnum};

use crate::progress::Display;
use crate::rundir::{RunDir, numbered_files};
use crate::{CliError, Globals};

/// The video codec.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Codec {
    /// H.264 (libx264) in MP4: plays everywhere.
    H264,
    /// VP9 (libvpx-vp9) in WebM: smaller files for the web.
    Vp9,
}

impl Codec {
    fn extension(self) -> &'static str {
        match self {
            Codec::H264 => "mp4",
            Codec::Vp9 => "webm",
        }
    }

    fn ffmpeg_args(self) -> &'static [&'static str] {
        match self {
            Codec::H264 => &[
                "-c:v",
                "libx264",
                "-preset",
                "medium",
                "-crf",
                "18",
                "-movflags",
                "+faststart",
            ],
            Codec::Vp9 => &["-c:v", "libvpx-vp9", "-crf", "30", "-b:v", "0"],
        }
    }
}

/// The long help of `video`.
pub const ABOUT: &str = "Assemble the rendered images of a run directory (images/NNNNNN.png, \
every frame from the first to the last without gaps) into a film with ffmpeg: H.264 MP4 by \
default, yuv420p so every player opens it. ffmpeg must be installed (Debian/Ubuntu: apt-get \
install ffmpeg; Fedora: dnf install ffmpeg; macOS: brew install ffmpeg); LIQUIDSIM_FFMPEG names \
another ffmpeg binary.";

/// Arguments of `liquidsim video`.
#[derive(Debug, Args)]
pub struct VideoArgs {
    /// Run directory with rendered images.
    pub run_dir: PathBuf,
    /// The film to write (default `DIR/<scene name>.mp4`, `.webm` for VP9).
    #[arg(short, long, value_name = "OUT")]
    pub output: Option<PathBuf>,
    /// Frames per second (default: the scene's `simulation.fps`).
    #[arg(long, value_name = "F")]
    pub fps: Option<f64>,
    /// Video codec.
    #[arg(long, value_enum, default_value_t = Codec::H264)]
    pub codec: Codec,
}

/// The ffmpeg binary: `LIQUIDSIM_FFMPEG`, else `ffmpeg` on the PATH.
fn ffmpeg() -> Result<PathBuf, CliError> {
    let hint = "install it (Debian/Ubuntu: apt-get install ffmpeg; Fedora: dnf install ffmpeg; \
                macOS: brew install ffmpeg) or name the binary in LIQUIDSIM_FFMPEG";
    if let Some(p) = std::env::var_os("LIQUIDSIM_FFMPEG") {
        let p = PathBuf::from(p);
        return if p.is_file() {
            Ok(p)
        } else {
            Err(CliError::invalid(anyhow!(
                "LIQUIDSIM_FFMPEG={} is not a file: {hint}",
                p.display()
            )))
        };
    }
    std::env::var_os("PATH")
        .and_then(|paths| {
            std::env::split_paths(&paths)
                .map(|d| d.join("ffmpeg"))
                .find(|p| p.is_file())
        })
        .ok_or_else(|| {
            CliError::invalid(anyhow!(
                "ffmpeg not found on PATH: `liquidsim video` encodes with it; {hint}"
            ))
        })
}

/// Runs `liquidsim video`.
pub fn run(args: &VideoArgs, globals: Globals) -> Result<(), CliError> {
    let run = RunDir::new(&args.run_dir);
    let scene = run.load_scene().map_err(CliError::invalid)?;
    let fps = args.fps.unwrap_or(scene.simulation.fps);
    if !(fps.is_finite() && fps > 0.0) {
        return Err(CliError::invalid(anyhow!(
            "--fps {fps}: the frame rate must be a positive number"
        )));
    }
    let frames = numbered_files(&run.images_dir(), ".png");
    let (Some(&first), Some(&last)) = (frames.first(), frames.last()) else {
        return Err(CliError::invalid(anyhow!(
            "no images in {} (run `liquidsim render` first)",
            run.images_dir().display()
        )));
    };
    if frames.len() as u64 != last - first + 1 {
        let missing: Vec<String> = (first..=last)
            .filter(|n| frames.binary_search(n).is_err())
            .take(10)
            .map(|n| n.to_string())
            .collect();
        return Err(CliError::invalid(anyhow!(
            "frames {first}..{last} of {} have gaps (no image for frame {}{}); render them first",
            run.images_dir().display(),
            missing.join(", "),
            if (last - first + 1) as usize - frames.len() > missing.len() {
                ", …"
            } else {
                ""
            }
        )));
    }
    let ffmpeg = ffmpeg()?;
    let out = args.output.clone().unwrap_or_else(|| {
        run.root()
            .join(format!("{}.{}", scene.name, args.codec.extension()))
    });
    let tmp = partial_path(&out);
    let pattern = run.images_dir().join("%06d.png");
    let display = Display::standalone(globals.quiet);
    let bar = display.stage("video", frames.len() as u64);
    let mut child = Command::new(&ffmpeg)
        .args(["-hide_banner", "-loglevel", "error", "-nostats", "-y"])
        .args(["-progress", "pipe:1"])
        .args(["-framerate", &fps.to_string()])
        .args(["-start_number", &first.to_string()])
        .arg("-i")
        .arg(&pattern)
        .args(["-frames:v", &frames.len().to_string()])
        // 4:2:0 chroma needs an even width and height.
        .args([
            "-vf",
            "pad=ceil(iw/2)*2:ceil(ih/2)*2",
            "-pix_fmt",
            "yuv420p",
        ])
        .args(args.codec.ffmpeg_args())
        .arg(&tmp)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .with_context(|| format!("cannot run {}", ffmpeg.display()))?;
    if let Some(stdout) = child.stdout.take() {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            if let Some(n) = line
                .strip_prefix("frame=")
                .and_then(|n| n.trim().parse().ok())
            {
                bar.set_position(n);
            }
        }
    }
    let result = child.wait_with_output();
    let failed = |why: String| {
        let _ = std::fs::remove_file(&tmp);
        bar.abandon();
        Err(CliError::runtime(anyhow!(
            "{} could not encode {}: {why}",
            ffmpeg.display(),
            out.display()
        )))
    };
    match result {
        Ok(o) if o.status.success() => {}
        Ok(o) => return failed(String::from_utf8_lossy(&o.stderr).trim().to_string()),
        Err(e) => return failed(e.to_string()),
    }
    std::fs::rename(&tmp, &out)
        .with_context(|| format!("cannot rename {} to {}", tmp.display(), out.display()))?;
    display.finish(&bar, String::new());
    println!(
        "wrote {}: {} frames ({first}..={last}) at {fps} fps, {:?}",
        out.display(),
        frames.len(),
        args.codec
    );
    Ok(())
}

/// The temporary sibling an encode writes: `.NAME.partial.EXT` (ffmpeg picks the container by
/// the extension).
fn partial_path(out: &Path) -> PathBuf {
    let stem = out
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "video".into());
    let ext = out
        .extension()
        .map(|e| e.to_string_lossy().into_owned())
        .unwrap_or_else(|| "mp4".into());
    out.with_file_name(format!(".{stem}.partial.{ext}"))
}
