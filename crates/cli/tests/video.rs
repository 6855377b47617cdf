//! `liquidsim video`: rendered images to a film with the real ffmpeg, checked with ffprobe (codec,
//! size, frame count, frame rate, pixel format); without ffmpeg it is invalid input with an
//! install hint. The ffmpeg tests skip, saying so, where ffmpeg is not installed; `.ci/run`
//! installs it and sets `LIQUIDSIM_REQUIRE_FFMPEG`, so there they cannot skip.

use std::path::{Path, PathBuf};
use std::process::Command;

use glam::Vec3;
use liquidsim_raytrace::Film;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// A run directory of the bundled green blob with `n` rendered images of `w`×`h`, each a
/// different grey.
fn rendered_run(dir: &Path, n: u64, w: u32, h: u32) -> PathBuf {
    let run = dir.join("run");
    std::fs::create_dir_all(run.join("images")).unwrap();
    std::fs::copy(
        root().join("scenes/green_blob.toml"),
        run.join("scene.toml"),
    )
    .unwrap();
    for i in 0..n {
        let mut f = Film::new(w, h, 0, 0);
        f.pixels.fill(Vec3::splat(i as f32 / n as f32));
        f.write_png(&run.join(format!("images/{i:06}.png")))
            .unwrap();
    }
    run
}

fn video(args: &[&str], ffmpeg: Option<&str>) -> std::process::Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_liquidsim"));
    c.arg("--quiet").arg("video").args(args);
    if let Some(f) = ffmpeg {
        c.env("LIQUIDSIM_FFMPEG", f);
    }
    c.output().unwrap()
}

fn have(tool: &str) -> bool {
    let found = Command::new(tool).arg("-version").output().is_ok();
    if !found {
        // `.ci/run` sets this, so there a missing ffmpeg fails instead of skipping.
        assert!(
            std::env::var_os("LIQUIDSIM_REQUIRE_FFMPEG").is_none(),
            "{tool} is required here (LIQUIDSIM_REQUIRE_FFMPEG) but not installed"
        );
        eprintln!("SKIPPED: {tool} is not installed (apt-get install ffmpeg; .ci/run does)");
    }
    found
}

/// `key=value` lines of ffprobe about the first video stream.
fn probe(file: &Path) -> std::collections::BTreeMap<String, String> {
    let out = Command::new("ffprobe")
        .args(["-v", "error", "-select_streams", "v:0", "-count_frames"])
        .args([
            "-show_entries",
            "stream=codec_name,width,height,nb_read_frames,pix_fmt,r_frame_rate",
            "-of",
            "default=noprint_wrappers=1",
        ])
        .arg(file)
        .output()
        .unwrap();
    assert!(out.status.success(), "{out:?}");
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.split_once('='))
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

#[test]
fn h264_at_the_scene_frame_rate_and_vp9_at_another() {
    if !have("ffmpeg") || !have("ffprobe") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    // An odd size: 4:2:0 needs it padded to an even one.
    let run = rendered_run(dir.path(), 12, 63, 48);
    let r = run.to_str().unwrap();
    let out = video(&[r], None);
    assert!(out.status.success(), "{out:?}");
    let mp4 = run.join("green_blob.mp4");
    let p = probe(&mp4);
    assert_eq!(p["codec_name"], "h264");
    assert_eq!(p["pix_fmt"], "yuv420p");
    assert_eq!((p["width"].as_str(), p["height"].as_str()), ("64", "48"));
    assert_eq!(p["nb_read_frames"], "12");
    assert_eq!(p["r_frame_rate"], "24/1", "the scene's fps");
    let webm = dir.path().join("film.webm");
    let w = webm.to_str().unwrap();
    let out = video(&[r, "-o", w, "--fps", "10", "--codec", "vp9"], None);
    assert!(out.status.success(), "{out:?}");
    let p = probe(&webm);
    assert_eq!(p["codec_name"], "vp9");
    assert_eq!(p["nb_read_frames"], "12");
    assert_eq!(p["r_frame_rate"], "10/1");
    assert!(
        std::fs::read_dir(&run).unwrap().all(|e| !e
            .unwrap()
            .file_name()
            .to_string_lossy()
            .contains(".partial.")),
        "no temporary film is left"
    );
}

#[test]
fn without_ffmpeg_or_with_missing_frames_it_is_invalid_input() {
    let dir = tempfile::tempdir().unwrap();
    let run = rendered_run(dir.path(), 3, 16, 16);
    let r = run.to_str().unwrap();
    let out = video(&[r], Some("/nonexistent/ffmpeg"));
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("apt-get install ffmpeg"), "{err}");
    // A gap in the frames is named, whatever the encoder.
    std::fs::remove_file(run.join("images/000001.png")).unwrap();
    let out = video(&[r], None);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("no image for frame 1"), "{err}");
    assert_eq!(video(&[r, "--fps", "0"], None).status.code(), Some(2));
    assert!(!run.join("green_blob.mp4").exists());
}
