//! `liquidsim check` over random and mutated scene files seeded from the bundled scenes: it
//! never panics, and every refusal is exit code 2 with a message (never 1, never an abort).

use proptest::prelude::*;

#[path = "../../scene/tests/common/mutate.rs"]
mod mutate;
use mutate::{SEEDS, VALUES, apply, mutation};

fn check(text: &str, sets: &[String]) -> u8 {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("scene.toml");
    std::fs::write(&path, text).expect("write");
    // The files bundled scenes' bodies name stand beside them.
    let scenes = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes");
    for entry in std::fs::read_dir(&scenes).expect("scenes/").flatten() {
        let p = entry.path();
        if p.extension().is_some_and(|x| x == "obj") {
            std::fs::copy(&p, dir.path().join(entry.file_name())).expect("copy");
        }
    }
    let mut args = vec![
        "liquidsim".to_string(),
        "--quiet".into(),
        "check".into(),
        path.to_string_lossy().into_owned(),
    ];
    for s in sets {
        args.push("--set".into());
        args.push(s.clone());
    }
    liquidsim::main_with_args(args)
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 400,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn check_of_a_mutated_scene_exits_0_or_2(
        seed in 0..SEEDS.len(),
        mutations in prop::collection::vec(mutation(), 1..4),
        set in prop::option::of(("(simulation|render|mesh|fluids\\[0\\]|bodies\\[0\\])\\.[a-z_]{2,12}", 0..VALUES.len())),
    ) {
        let mut text = SEEDS[seed].to_string();
        for m in &mutations {
            text = apply(&text, m);
        }
        let sets: Vec<String> = set.map(|(k, v)| format!("{k}={}", VALUES[v])).into_iter().collect();
        let code = check(&text, &sets);
        prop_assert!(code == 0 || code == 2, "exit code {code}");
    }
}

#[test]
fn every_bundled_scene_checks_with_exit_0() {
    for s in SEEDS {
        assert_eq!(check(s, &[]), 0);
    }
}
