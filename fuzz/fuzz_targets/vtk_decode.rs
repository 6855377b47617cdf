//! The legacy VTK decoder never panics, and a decoded frame is consistent.
#![no_main]
use libfuzzer_sys::fuzz_target;
use liquidsim_scene::io::vtk;

fuzz_target!(|data: &[u8]| {
    if let Ok(frame) = vtk::decode(data) {
        assert!(frame.is_consistent());
    }
});
