//! Every bundled scene validates, and the list of bundled scenes is the one the README and the
//! other tests name (a scene removed or renamed fails here, it is never silently skipped).
use std::path::Path;

const BUNDLED: [&str; 12] = [
    "calm_pool",
    "dam_break",
    "four_layers",
    "glass_sphere",
    "glass_sphere_absorbing",
    "green_blob",
    "honey",
    "red_fountain",
    "splishsplash_dam_break",
    "torus_drop",
    "water_drops",
    "water_surface",
];

#[test]
fn bundled_scenes_validate() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes");
    let mut found: Vec<String> = std::fs::read_dir(&dir)
        .expect("scenes/ exists")
        .filter_map(|e| {
            let path = e.expect("dir entry").path();
            (path.extension().is_some_and(|x| x == "toml")).then(|| {
                path.file_stem()
                    .unwrap_or_default()
                    .to_string_lossy()
                    .into_owned()
            })
        })
        .collect();
    found.sort();
    assert_eq!(found, BUNDLED, "the bundled scenes changed: update BUNDLED");
    for name in BUNDLED {
        let path = dir.join(format!("{name}.toml"));
        let scene = liquidsim_scene::load_scene(&path).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(scene.name, name, "{name}: the scene's name is its file's");
    }
}

/// The particle counts `check` prints, derived by hand from the scenes' bodies.
#[test]
fn dam_break_counts_its_lattice() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes");
    let scene = liquidsim_scene::load_scene(&dir.join("dam_break.toml")).expect("dam_break");
    // A 0.25 × 0.5 × 0.2 m box at 1 cm: 25 × 50 × 20 particles.
    let frame = liquidsim_scene::populate::initial_frame(&scene).expect("bodies");
    assert_eq!(frame.len(), 25 * 50 * 20);
}
