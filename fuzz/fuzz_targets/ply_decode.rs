//! The PLY particle and mesh decoders never panic, and a decoded mesh is consistent.
#![no_main]
use libfuzzer_sys::fuzz_target;
use liquidsim_scene::io::ply;

fuzz_target!(|data: &[u8]| {
    if let Ok(frame) = ply::decode_particles(data) {
        assert!(frame.is_consistent());
    }
    if let Ok(mesh) = ply::decode_mesh(data) {
        assert!(mesh.is_consistent());
    }
});
