//! Random and mutated scene files, seeded from the bundled scenes: reading and validation never
//! panic, and every refusal is a typed error that names where the problem is (the file's line
//! and column, or the `--set` override it came from). The CLI's `check` over the same inputs is
//! fuzzed in `crates/cli/tests/fuzz_check.rs`.

use std::path::Path;

use liquidsim_scene::{Override, SceneError, parse_scene, parse_scene_with};
use proptest::prelude::*;

#[path = "common/mutate.rs"]
mod mutate;
use mutate::{SEEDS, VALUES, apply, mutation};

/// A refusal names its place: a line and column of the file, or the override.
fn assert_located(e: &SceneError, text: &str) {
    let lines = text.lines().count().max(1) + 1;
    match e {
        SceneError::Parse { line, column, .. } => {
            assert!(*line >= 1 && *line <= lines && *column >= 1, "{e}");
        }
        SceneError::Invalid { problems, .. } => {
            assert!(!problems.is_empty());
            for p in problems {
                assert!(
                    p.set.is_some() || (p.line >= 1 && p.line <= lines && p.column >= 1),
                    "{p}"
                );
                assert!(!p.path.is_empty() && !p.reason.is_empty(), "{p}");
            }
        }
        SceneError::Override(o) => assert!(!o.reason.is_empty(), "{e}"),
        SceneError::Read { .. } => panic!("nothing is read from disk here: {e}"),
    }
    assert!(!e.to_string().is_empty());
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 3000,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn mutated_bundled_scenes_never_panic(
        seed in 0..SEEDS.len(),
        mutations in prop::collection::vec(mutation(), 1..4),
    ) {
        let mut text = SEEDS[seed].to_string();
        for m in &mutations {
            text = apply(&text, m);
        }
        if let Err(e) = parse_scene(&text, Path::new("mutated.toml")) {
            assert_located(&e, &text);
        }
    }

    #[test]
    fn random_overrides_never_panic(
        seed in 0..SEEDS.len(),
        path in "(simulation|render|mesh|camera|fluids\\[[0-3]\\]|bodies\\[[0-2]\\]|solids\\[[0-9]\\]|lights\\[0\\])(\\.[a-z_]{1,14}){0,2}",
        value in 0..VALUES.len(),
    ) {
        let arg = format!("{path}={}", VALUES[value]);
        let o = Override::parse(&arg).expect("well-formed");
        if let Err(e) = parse_scene_with(SEEDS[seed], Path::new("seed.toml"), &[o]) {
            assert_located(&e, SEEDS[seed]);
        }
    }

    #[test]
    fn random_text_never_panics(text in "\\PC{0,300}") {
        if let Err(e) = parse_scene(&text, Path::new("random.toml")) {
            assert_located(&e, &text);
        }
    }
}

/// Every bundled scene is a seed, and each one validates unmutated.
#[test]
fn the_seeds_are_every_bundled_scene_and_each_validates() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes");
    let on_disk = std::fs::read_dir(&dir)
        .expect("scenes/")
        .filter(|e| {
            e.as_ref()
                .is_ok_and(|e| e.path().extension().is_some_and(|x| x == "toml"))
        })
        .count();
    assert_eq!(on_disk, SEEDS.len(), "add the new scene to SEEDS");
    // As if each stood in scenes/, where the files their bodies name are.
    for s in SEEDS {
        assert!(parse_scene(s, &dir.join("seed.toml")).is_ok());
    }
}
