//! Determinism: byte-identical results for 1 and 2 threads, and a resumed run equal to an
//! uninterrupted one (springs and all state included).
mod common;

use liquidsim_sph::Solver;

fn run(scene: &liquidsim_scene::Scene, frames: u64, threads: usize) -> Vec<u8> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("pool");
    pool.install(|| {
        let mut s = Solver::new(scene).expect("solver");
        for _ in 0..frames {
            s.advance_frame().expect("step");
        }
        s.state_bytes()
    })
}

#[test]
fn same_bytes_for_one_and_two_threads() {
    for springs in [false, true] {
        let scene = common::small_dam(springs);
        let a = run(&scene, 4, 1);
        let b = run(&scene, 4, 2);
        assert!(a == b, "springs {springs}: 1 and 2 threads differ");
    }
}

#[test]
fn resume_equals_uninterrupted() {
    let scene = common::small_dam(true);
    let mut full = Solver::new(&scene).expect("solver");
    let mut frames = Vec::new();
    let mut checkpoint = Vec::new();
    for f in 1..=6 {
        full.advance_frame().expect("step");
        frames.push(full.frame());
        if f == 3 {
            checkpoint = full.state_bytes();
        }
    }
    assert!(!full.springs().is_empty(), "the scene makes springs");
    let mut resumed = Solver::load_state(&scene, &mut checkpoint.as_slice()).expect("load");
    assert_eq!(resumed.frame_index(), 3);
    for f in 4..=6 {
        resumed.advance_frame().expect("step");
        assert_eq!(
            resumed.frame(),
            frames[f - 1],
            "frame {f} differs after resume"
        );
    }
    assert_eq!(resumed.state_bytes(), full.state_bytes());
}

#[test]
fn corrupt_checkpoints_are_refused() {
    let scene = common::small_dam(false);
    let s = Solver::new(&scene).expect("solver");
    let mut bytes = s.state_bytes();
    assert!(Solver::from_state_bytes(&scene, &bytes[..bytes.len() - 10]).is_err());
    let k = bytes.len() / 2;
    bytes[k] ^= 0xff;
    assert!(Solver::from_state_bytes(&scene, &bytes).is_err());
    assert!(Solver::from_state_bytes(&scene, b"not a checkpoint").is_err());
}
