//! Every bundled scene validates, and the list of bundled scenes is the one the README and the
//! other tests name (a scene removed or renamed fails here, it is never silently skipped).
use std::path::Path;

const BUNDLED: [&str; 15] = [
    "calm_pool",
    "dam_break",
    "four_layers",
    "glass_sphere",
    "glass_sphere_absorbing",
    "green_blob",
    "honey",
    "honey_over_model",
    "red_fountain",
    "showcase",
    "splishsplash_dam_break",
    "torus_drop",
    "water_drops",
    "water_surface",
    "wave_tank",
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

/// The knot of `honey_over_model` loads as a closed solid: its triangles, and a volume of tube
/// (radius 1.8 cm) along the knot's length.
#[test]
fn honey_over_model_loads_its_knot() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes");
    let scene = liquidsim_scene::load_scene(&dir.join("honey_over_model.toml")).expect("scene");
    let knot = scene.solids[0].shape.trimesh().expect("the knot is loaded");
    assert_eq!(knot.triangles().len(), 2 * 360 * 20);
    let tube = std::f64::consts::PI * 0.018f64.powi(2);
    let length = knot.volume() / tube;
    assert!((0.9..1.2).contains(&length), "knot length {length} m");
    // The translation put it 12 cm up.
    let b = knot.bounds();
    assert!((b.center().y - 0.12).abs() < 0.01, "{:?}", b);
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
