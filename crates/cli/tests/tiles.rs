//! `liquidsim render DIR --frame N --tiles K/M`: shares of one frame's tiles rendered by separate
//! processes, one after another and all at once, make the very image of a one-process render;
//! only the share that completes the set writes it, and a rerun of any share assembles an image
//! whose writer died.

use std::path::{Path, PathBuf};
use std::process::Command;

use glam::Vec3;
use liquidsim_raytrace::mesh_gen::uv_sphere;
use liquidsim_scene::FaceSides;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// A run directory of the bundled green blob with one meshed frame: a ball of its slime resting
/// on the floor (4 × 3 tiles of 32 pixels at 128×96).
fn blob_run(dir: &Path, name: &str) -> PathBuf {
    let run = dir.join(name);
    std::fs::create_dir_all(run.join("meshes")).unwrap();
    std::fs::copy(
        root().join("scenes/green_blob.toml"),
        run.join("scene.toml"),
    )
    .unwrap();
    let mesh = uv_sphere(
        Vec3::new(0.0, 0.06, 0.0),
        0.06,
        24,
        48,
        FaceSides::fluid_air(0),
    );
    liquidsim_scene::io::write_mesh(&run.join("meshes/000000.ply"), &mesh).unwrap();
    run
}

const SIZE: [&str; 4] = ["--resolution", "128x96", "--spp", "4"];

fn render(run: &Path, extra: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_liquidsim"))
        .args(["--quiet", "--threads", "1", "render"])
        .arg(run)
        .args(["--frame", "0"])
        .args(SIZE)
        .args(extra)
        .output()
        .unwrap()
}

fn tiles_on_disk(run: &Path) -> usize {
    std::fs::read_dir(run.join("tiles/000000")).map_or(0, |d| d.count())
}

#[test]
fn shares_rendered_one_after_another_and_at_once_equal_one_process() {
    let dir = tempfile::tempdir().unwrap();
    let whole = blob_run(dir.path(), "whole");
    assert!(render(&whole, &[]).status.success());
    let expected = std::fs::read(whole.join("images/000000.png")).unwrap();

    // One after another: the image appears only with the last share, which says so.
    let seq = blob_run(dir.path(), "sequential");
    let png = seq.join("images/000000.png");
    for (share, tiles) in [("3/3", 4), ("1/3", 8)] {
        let out = render(&seq, &["--tiles", share]);
        assert!(out.status.success(), "{out:?}");
        assert!(!png.exists(), "share {share} cannot have the whole image");
        assert_eq!(tiles_on_disk(&seq), tiles);
    }
    let out = render(&seq, &["--tiles", "2/3"]);
    assert!(out.status.success(), "{out:?}");
    let said = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(said.contains("assembled from 3 shares"), "{said}");
    assert_eq!(std::fs::read(&png).unwrap(), expected);
    assert_eq!(tiles_on_disk(&seq), 0, "the writer clears the tiles");

    // All at once, each share its own process: whichever finishes last writes the same bytes.
    let par = blob_run(dir.path(), "parallel");
    let children: Vec<_> = (1..=4)
        .map(|k| {
            Command::new(env!("CARGO_BIN_EXE_liquidsim"))
                .args(["--quiet", "--threads", "1", "render"])
                .arg(&par)
                .args(["--frame", "0", "--tiles", &format!("{k}/4")])
                .args(SIZE)
                .spawn()
                .unwrap()
        })
        .collect();
    for mut c in children {
        assert!(c.wait().unwrap().success());
    }
    assert_eq!(
        std::fs::read(par.join("images/000000.png")).unwrap(),
        expected
    );
    assert_eq!(tiles_on_disk(&par), 0);
}

#[test]
fn a_rerun_share_writes_the_image_its_last_share_did_not() {
    let dir = tempfile::tempdir().unwrap();
    let whole = blob_run(dir.path(), "whole");
    assert!(render(&whole, &[]).status.success());
    let expected = std::fs::read(whole.join("images/000000.png")).unwrap();
    // Every tile checkpointed but no image: the last share died between its last tile and the
    // image. Its tiles are made in a second run directory and copied over.
    let run = blob_run(dir.path(), "died");
    let other = blob_run(dir.path(), "other");
    assert!(render(&run, &["--tiles", "1/2"]).status.success());
    assert!(render(&other, &["--tiles", "2/2"]).status.success());
    assert_eq!((tiles_on_disk(&run), tiles_on_disk(&other)), (6, 6));
    for t in std::fs::read_dir(other.join("tiles/000000")).unwrap() {
        let t = t.unwrap();
        std::fs::copy(t.path(), run.join("tiles/000000").join(t.file_name())).unwrap();
    }
    assert!(!run.join("images/000000.png").exists());
    // Rerunning a share that has nothing left to render assembles the image.
    let out = render(&run, &["--tiles", "1/2"]);
    assert!(out.status.success(), "{out:?}");
    assert_eq!(
        std::fs::read(run.join("images/000000.png")).unwrap(),
        expected
    );
    assert_eq!(tiles_on_disk(&run), 0);
}

#[test]
fn bad_shares_are_invalid_input() {
    let dir = tempfile::tempdir().unwrap();
    let run = blob_run(dir.path(), "run");
    for bad in ["0/3", "4/3", "1/0", "1", "a/b", "1/2/3"] {
        let out = render(&run, &["--tiles", bad]);
        assert_eq!(out.status.code(), Some(2), "--tiles {bad}");
    }
    // --tiles splits one frame: it needs --frame.
    let out = Command::new(env!("CARGO_BIN_EXE_liquidsim"))
        .arg("render")
        .arg(&run)
        .args(["--tiles", "1/2"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(tiles_on_disk(&run), 0);
}
